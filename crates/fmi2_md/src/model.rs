//! The validated model description: what the generators read.

use serde::Deserialize;
use std::fmt;

/// FMI 2.0 base type of a scalar variable.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Deserialize)]
pub enum VarType {
    Real,
    Integer,
    Boolean,
    String,
}

/// FMI 2.0 causality.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Deserialize)]
#[serde(rename_all = "camelCase")]
pub enum Causality {
    Parameter,
    CalculatedParameter,
    Input,
    Output,
    Local,
    Independent,
}

/// FMI 2.0 variability.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Deserialize)]
#[serde(rename_all = "camelCase")]
pub enum Variability {
    Constant,
    Fixed,
    Tunable,
    Discrete,
    Continuous,
}

/// FMI 2.0 `initial` attribute.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Deserialize)]
#[serde(rename_all = "camelCase")]
pub enum Initial {
    Exact,
    Approx,
    Calculated,
}

impl VarType {
    /// The XML element name (`Real`, `Integer`, ...), also the `fmi2::VarType` variant.
    #[must_use]
    pub fn as_str(self) -> &'static str {
        match self {
            VarType::Real => "Real",
            VarType::Integer => "Integer",
            VarType::Boolean => "Boolean",
            VarType::String => "String",
        }
    }
}

impl Causality {
    /// The XML attribute value.
    #[must_use]
    pub fn as_str(self) -> &'static str {
        match self {
            Causality::Parameter => "parameter",
            Causality::CalculatedParameter => "calculatedParameter",
            Causality::Input => "input",
            Causality::Output => "output",
            Causality::Local => "local",
            Causality::Independent => "independent",
        }
    }

    /// The `fmi2::Causality` variant name.
    #[must_use]
    pub fn rust_variant(self) -> &'static str {
        match self {
            Causality::Parameter => "Parameter",
            Causality::CalculatedParameter => "CalculatedParameter",
            Causality::Input => "Input",
            Causality::Output => "Output",
            Causality::Local => "Local",
            Causality::Independent => "Independent",
        }
    }
}

impl Variability {
    /// The XML attribute value.
    #[must_use]
    pub fn as_str(self) -> &'static str {
        match self {
            Variability::Constant => "constant",
            Variability::Fixed => "fixed",
            Variability::Tunable => "tunable",
            Variability::Discrete => "discrete",
            Variability::Continuous => "continuous",
        }
    }

    /// The `fmi2::Variability` variant name.
    #[must_use]
    pub fn rust_variant(self) -> &'static str {
        match self {
            Variability::Constant => "Constant",
            Variability::Fixed => "Fixed",
            Variability::Tunable => "Tunable",
            Variability::Discrete => "Discrete",
            Variability::Continuous => "Continuous",
        }
    }
}

impl Initial {
    /// The XML attribute value.
    #[must_use]
    pub fn as_str(self) -> &'static str {
        match self {
            Initial::Exact => "exact",
            Initial::Approx => "approx",
            Initial::Calculated => "calculated",
        }
    }

    /// The `fmi2::Initial` variant name.
    #[must_use]
    pub fn rust_variant(self) -> &'static str {
        match self {
            Initial::Exact => "Exact",
            Initial::Approx => "Approx",
            Initial::Calculated => "Calculated",
        }
    }
}

/// A typed value (start, min, max).
#[derive(Debug, Clone, PartialEq)]
pub enum Value {
    Real(f64),
    Integer(i32),
    Boolean(bool),
    String(String),
}

impl fmt::Display for Value {
    /// The XML attribute text: shortest round-trip decimal for reals, `true`/`false` for booleans.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Value::Real(x) => write!(f, "{x}"),
            Value::Integer(i) => write!(f, "{i}"),
            Value::Boolean(b) => write!(f, "{b}"),
            Value::String(s) => f.write_str(s),
        }
    }
}

/// Model attributes and the CoSimulation capability flags.
#[derive(Debug, Clone, PartialEq)]
pub struct ModelInfo {
    pub model_name: String,
    pub model_identifier: String,
    /// Cargo package that builds this FMU's cdylib.
    pub crate_name: String,
    pub description: String,
    pub author: Option<String>,
    pub version: Option<String>,
    pub generation_tool: Option<String>,
    pub can_handle_variable_communication_step_size: bool,
    pub can_get_and_set_fmu_state: bool,
    pub can_serialize_fmu_state: bool,
    pub log_categories: Vec<LogCategory>,
}

/// One `LogCategories/Category`.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LogCategory {
    pub name: String,
    pub description: String,
}

/// `DefaultExperiment`.
#[derive(Debug, Clone, Copy, PartialEq, Default, Deserialize)]
#[serde(deny_unknown_fields, rename_all = "camelCase")]
pub struct DefaultExperiment {
    pub start_time: Option<f64>,
    pub stop_time: Option<f64>,
    pub tolerance: Option<f64>,
    pub step_size: Option<f64>,
}

/// SI base-unit exponents of a unit (FMI 2.0 `BaseUnit`), plus factor and offset to SI.
#[derive(Debug, Clone, Copy, PartialEq, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BaseUnit {
    pub kg: Option<i32>,
    pub m: Option<i32>,
    pub s: Option<i32>,
    #[serde(rename = "A")]
    pub a: Option<i32>,
    #[serde(rename = "K")]
    pub k: Option<i32>,
    pub mol: Option<i32>,
    pub cd: Option<i32>,
    pub rad: Option<i32>,
    pub factor: Option<f64>,
    pub offset: Option<f64>,
}

impl BaseUnit {
    /// The non-absent exponents as XML attribute (name, value) pairs, in the standard's order.
    #[must_use]
    pub fn exponents(&self) -> Vec<(&'static str, i32)> {
        [
            ("kg", self.kg),
            ("m", self.m),
            ("s", self.s),
            ("A", self.a),
            ("K", self.k),
            ("mol", self.mol),
            ("cd", self.cd),
            ("rad", self.rad),
        ]
        .into_iter()
        .filter_map(|(n, e)| e.filter(|&e| e != 0).map(|e| (n, e)))
        .collect()
    }
}

/// `DisplayUnit`: value_display = factor * value_unit + offset.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DisplayUnit {
    pub name: String,
    #[serde(default = "one")]
    pub factor: f64,
    #[serde(default)]
    pub offset: f64,
}

fn one() -> f64 {
    1.0
}

/// `UnitDefinitions/Unit`.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields, rename_all = "camelCase")]
pub struct Unit {
    pub name: String,
    #[serde(default)]
    pub base_unit: BaseUnit,
    #[serde(default)]
    pub display_units: Vec<DisplayUnit>,
}

/// One validated `ScalarVariable`.
#[derive(Debug, Clone, PartialEq)]
pub struct ScalarVariable {
    pub name: String,
    pub vr: u32,
    pub ty: VarType,
    pub causality: Causality,
    pub variability: Variability,
    /// `initial` as written in the XML: `None` where the standard forbids the attribute (inputs).
    pub initial: Option<Initial>,
    pub start: Option<Value>,
    pub unit: Option<String>,
    pub display_unit: Option<String>,
    pub min: Option<Value>,
    pub max: Option<Value>,
    pub description: String,
    /// For outputs: the inputs this output depends on directly; `Some(vec![])` = no direct
    /// feed-through (`dependencies=""`), `None` = attribute omitted (depends on all inputs).
    pub dependencies: Option<Vec<String>>,
}

impl ScalarVariable {
    /// `initial` as the FMU layer sees it: never absent. Inputs hold their start value until set,
    /// so they behave as `exact`.
    #[must_use]
    pub fn resolved_initial(&self) -> Initial {
        self.initial.unwrap_or(Initial::Exact)
    }
}

/// A parsed and validated `modelDescription/<id>.toml`.
#[derive(Debug, Clone, PartialEq)]
pub struct ModelDescription {
    pub model: ModelInfo,
    pub default_experiment: Option<DefaultExperiment>,
    pub units: Vec<Unit>,
    /// In declaration order; this is also the order of `ModelVariables` (1-based indices).
    pub variables: Vec<ScalarVariable>,
    /// `{xxxxxxxx-xxxx-8xxx-yxxx-xxxxxxxxxxxx}` derived from the TOML bytes.
    pub guid: String,
}

impl ModelDescription {
    /// The 1-based `ModelVariables` index of a variable by name.
    #[must_use]
    pub fn index_of(&self, name: &str) -> Option<usize> {
        self.variables
            .iter()
            .position(|v| v.name == name)
            .map(|i| i + 1)
    }

    /// A variable by name.
    #[must_use]
    pub fn variable(&self, name: &str) -> Option<&ScalarVariable> {
        self.variables.iter().find(|v| v.name == name)
    }

    /// The variables listed under `ModelStructure/Outputs`: exactly the outputs, in order.
    pub fn outputs(&self) -> impl Iterator<Item = (usize, &ScalarVariable)> {
        self.variables
            .iter()
            .enumerate()
            .filter(|(_, v)| v.causality == Causality::Output)
            .map(|(i, v)| (i + 1, v))
    }

    /// `ModelStructure/InitialUnknowns` for Co-Simulation (FMI 2.0 section 2.2.8): outputs with
    /// initial approx or calculated, and calculated parameters.
    pub fn initial_unknowns(&self) -> impl Iterator<Item = (usize, &ScalarVariable)> {
        self.variables
            .iter()
            .enumerate()
            .filter(|(_, v)| match v.causality {
                Causality::Output => {
                    matches!(v.resolved_initial(), Initial::Approx | Initial::Calculated)
                }
                Causality::CalculatedParameter => true,
                _ => false,
            })
            .map(|(i, v)| (i + 1, v))
    }
}
