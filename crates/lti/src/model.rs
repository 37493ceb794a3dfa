//! The state-space model type and its (de)serialisation.

use std::collections::BTreeMap;

use nalgebra::DMatrix;
use serde::{Deserialize, Serialize};

use crate::LtiError;

/// Version of the JSON layout written by [`LinearModel::to_json`]; bumped on incompatible changes.
pub const FORMAT_VERSION: u32 = 1;

/// A named signal (state, input or output) with its unit (SI, e.g. `m/s`, `rad`, `%`).
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
pub struct Signal {
    /// The project's name of the signal (`u`, `beta1s`, `lambda0`, `coll_pct`), matched by
    /// [`crate::StateRole::from_name`] and by the name look-ups.
    pub name: String,
    /// Its unit as text (SI: `m/s`, `rad`, `rad/s`, `%`); informative only, no conversion reads it.
    pub unit: String,
}

impl Signal {
    /// A signal from its name and unit text.
    pub fn new(name: impl Into<String>, unit: impl Into<String>) -> Self {
        Self {
            name: name.into(),
            unit: unit.into(),
        }
    }
}

/// One group of inputs with its own B and D matrices and trim values.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct InputGroup {
    /// Group name, e.g. `controls` (u1) or `radius` (u2).
    pub name: String,
    /// The group's inputs in column order of `b` and `d`.
    pub inputs: Vec<Signal>,
    /// Input values at the operating point, one per input.
    pub trim: Vec<f64>,
    /// n_states x n_inputs.
    #[serde(with = "crate::matrix_serde")]
    pub b: DMatrix<f64>,
    /// n_outputs x n_inputs.
    #[serde(with = "crate::matrix_serde")]
    pub d: DMatrix<f64>,
}

/// Where the model was linearised.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct OperatingPoint {
    /// Free text, e.g. "level flight 40 kt, 18300 lb, R 26.8 ft".
    pub description: String,
    /// Scalar conditions with SI units in the key, e.g. `airspeed_m_per_s`, `radius_m`.
    pub conditions: BTreeMap<String, f64>,
    /// State values at the operating point, one per state.
    pub state_trim: Vec<f64>,
    /// Output values at the operating point, one per output.
    pub output_trim: Vec<f64>,
}

/// A continuous-time linear state-space model about an operating point.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct LinearModel {
    /// [`FORMAT_VERSION`] of the layout the model was written in; [`LinearModel::from_json`]
    /// refuses any other.
    pub format_version: u32,
    /// The states in the order of the rows and columns of `a` (and of the rows of each group's
    /// `b`).
    pub states: Vec<Signal>,
    /// The outputs in the order of the rows of `c` (and of each group's `d`); may be empty.
    pub outputs: Vec<Signal>,
    /// n_states x n_states.
    #[serde(with = "crate::matrix_serde")]
    pub a: DMatrix<f64>,
    /// n_outputs x n_states.
    #[serde(with = "crate::matrix_serde")]
    pub c: DMatrix<f64>,
    /// The input groups (B, D and trim of each); the model's inputs are their concatenation.
    pub input_groups: Vec<InputGroup>,
    /// Where the model was linearised: conditions and trim values.
    pub operating_point: OperatingPoint,
}

fn check(m: &DMatrix<f64>, what: String, rows: usize, cols: usize) -> Result<(), LtiError> {
    if m.nrows() != rows || m.ncols() != cols {
        return Err(LtiError::Dimension {
            matrix: what,
            rows: m.nrows(),
            cols: m.ncols(),
            expected_rows: rows,
            expected_cols: cols,
        });
    }
    Ok(())
}

impl LinearModel {
    /// A model with no input groups; add them with [`LinearModel::with_input_group`].
    pub fn new(
        states: Vec<Signal>,
        outputs: Vec<Signal>,
        a: DMatrix<f64>,
        c: DMatrix<f64>,
        operating_point: OperatingPoint,
    ) -> Result<Self, LtiError> {
        let model = Self {
            format_version: FORMAT_VERSION,
            states,
            outputs,
            a,
            c,
            input_groups: Vec::new(),
            operating_point,
        };
        model.validate()?;
        Ok(model)
    }

    /// Adds an input group (B, D and trim values); checks the dimensions.
    pub fn with_input_group(mut self, group: InputGroup) -> Result<Self, LtiError> {
        self.input_groups.push(group);
        self.validate()?;
        Ok(self)
    }

    /// Number of states n (rows of A).
    pub fn n_states(&self) -> usize {
        self.states.len()
    }

    /// Number of outputs p (rows of C).
    pub fn n_outputs(&self) -> usize {
        self.outputs.len()
    }

    /// Checks that every matrix and trim vector has the size its names imply.
    pub fn validate(&self) -> Result<(), LtiError> {
        let (n, p) = (self.n_states(), self.n_outputs());
        check(&self.a, "A".into(), n, n)?;
        check(&self.c, "C".into(), p, n)?;
        for g in &self.input_groups {
            let m = g.inputs.len();
            check(&g.b, format!("B[{}]", g.name), n, m)?;
            check(&g.d, format!("D[{}]", g.name), p, m)?;
            if g.trim.len() != m {
                return Err(LtiError::Dimension {
                    matrix: format!("trim[{}]", g.name),
                    rows: g.trim.len(),
                    cols: 1,
                    expected_rows: m,
                    expected_cols: 1,
                });
            }
        }
        let op = &self.operating_point;
        for (what, len, expected) in [
            ("state_trim", op.state_trim.len(), n),
            ("output_trim", op.output_trim.len(), p),
        ] {
            // Empty trim vectors are allowed: a model built from matrices alone has none.
            if len != 0 && len != expected {
                return Err(LtiError::Dimension {
                    matrix: what.into(),
                    rows: len,
                    cols: 1,
                    expected_rows: expected,
                    expected_cols: 1,
                });
            }
        }
        Ok(())
    }

    /// Index of the state called `name`.
    pub fn state_index(&self, name: &str) -> Result<usize, LtiError> {
        index_of(&self.states, name, "state")
    }

    /// Index of the output called `name`.
    pub fn output_index(&self, name: &str) -> Result<usize, LtiError> {
        index_of(&self.outputs, name, "output")
    }

    /// The input group called `name`.
    pub fn input_group(&self, name: &str) -> Result<&InputGroup, LtiError> {
        self.input_groups
            .iter()
            .find(|g| g.name == name)
            .ok_or_else(|| LtiError::UnknownName {
                kind: "input group",
                name: name.into(),
            })
    }

    /// A(i, j) by state names: d(d state_i / dt) / d state_j.
    pub fn a_by_name(&self, row: &str, col: &str) -> Result<f64, LtiError> {
        Ok(self.a[(self.state_index(row)?, self.state_index(col)?)])
    }

    /// Keeps only the named inputs of one group (the others are truncated: held at trim).
    pub fn select_inputs(&self, group: &str, keep: &[&str]) -> Result<Self, LtiError> {
        let mut out = self.clone();
        let g = out
            .input_groups
            .iter_mut()
            .find(|g| g.name == group)
            .ok_or_else(|| LtiError::UnknownName {
                kind: "input group",
                name: group.into(),
            })?;
        let idx = keep
            .iter()
            .map(|k| index_of(&g.inputs, k, "input"))
            .collect::<Result<Vec<_>, _>>()?;
        g.b = g.b.select_columns(idx.iter());
        g.d = g.d.select_columns(idx.iter());
        g.trim = idx.iter().map(|&i| g.trim[i]).collect();
        g.inputs = idx.iter().map(|&i| g.inputs[i].clone()).collect();
        Ok(out)
    }

    /// Keeps only the named outputs.
    pub fn select_outputs(&self, keep: &[&str]) -> Result<Self, LtiError> {
        let idx = keep
            .iter()
            .map(|k| self.output_index(k))
            .collect::<Result<Vec<_>, _>>()?;
        let mut out = self.clone();
        out.c = self.c.select_rows(idx.iter());
        for g in &mut out.input_groups {
            g.d = g.d.select_rows(idx.iter());
        }
        out.outputs = idx.iter().map(|&i| self.outputs[i].clone()).collect();
        if !self.operating_point.output_trim.is_empty() {
            out.operating_point.output_trim = idx
                .iter()
                .map(|&i| self.operating_point.output_trim[i])
                .collect();
        }
        Ok(out)
    }

    /// Pretty-printed JSON in the layout of [`FORMAT_VERSION`]; matrices are written row by row and
    /// floats round-trip exactly.
    pub fn to_json(&self) -> Result<String, LtiError> {
        Ok(serde_json::to_string_pretty(self)?)
    }

    /// Reads a model and checks its format version and dimensions.
    pub fn from_json(text: &str) -> Result<Self, LtiError> {
        let model: Self = serde_json::from_str(text)?;
        if model.format_version != FORMAT_VERSION {
            return Err(LtiError::FormatVersion {
                found: model.format_version,
                supported: FORMAT_VERSION,
            });
        }
        model.validate()?;
        Ok(model)
    }
}

pub(crate) fn index_of(list: &[Signal], name: &str, kind: &'static str) -> Result<usize, LtiError> {
    list.iter()
        .position(|s| s.name == name)
        .ok_or_else(|| LtiError::UnknownName {
            kind,
            name: name.into(),
        })
}
