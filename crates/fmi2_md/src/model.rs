//! The validated model description: what the generators read.

use serde::Deserialize;
use std::fmt;

/// FMI 2.0 base type of a scalar variable.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Deserialize)]
pub enum VarType {
    /// 64-bit floating point (`fmi2Real`, a C `double`).
    Real,
    /// 32-bit signed integer (`fmi2Integer`), also used for enumerated settings.
    Integer,
    /// `fmi2Boolean`: a C `int`, 0 false, 1 true.
    Boolean,
    /// Text (`fmi2String`), UTF-8 without interior NUL.
    String,
}

/// FMI 2.0 causality.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Deserialize)]
#[serde(rename_all = "camelCase")]
pub enum Causality {
    /// Set before initialisation (fixed) or between steps (tunable); needs a start value.
    Parameter,
    /// Computed from parameters during initialisation.
    CalculatedParameter,
    /// Set by the master at each communication point; needs a start value.
    Input,
    /// Read by the master; what the FMU publishes.
    Output,
    /// Internal, readable but not part of the interface.
    Local,
    /// The independent variable (time); refused by validation: masters supply time.
    Independent,
}

/// FMI 2.0 variability.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Deserialize)]
#[serde(rename_all = "camelCase")]
pub enum Variability {
    /// Never changes (not even by the master).
    Constant,
    /// Fixed after initialisation.
    Fixed,
    /// Changeable between steps: the FMU takes the new value at the next step.
    Tunable,
    /// Changes only at communication points (Integer, Boolean, String; or a piecewise-constant
    /// Real).
    Discrete,
    /// A Real that changes continuously in time (FMI 2.0's default variability).
    Continuous,
}

/// FMI 2.0 `initial` attribute.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Deserialize)]
#[serde(rename_all = "camelCase")]
pub enum Initial {
    /// The start value is the value at initialisation, settable by the master.
    Exact,
    /// The start value is a guess the FMU may change during initialisation.
    Approx,
    /// The FMU computes the value during initialisation; no start value.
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
    /// A Real value (start, min or max of a Real).
    Real(f64),
    /// An Integer value.
    Integer(i32),
    /// A Boolean value.
    Boolean(bool),
    /// A String value.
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
    /// `modelName`: the model's human-readable name.
    pub model_name: String,
    /// `modelIdentifier`: a C identifier, the name of the shared library
    /// (`binaries/<platform>/<id>.so`) a master loads.
    pub model_identifier: String,
    /// Cargo package that builds this FMU's cdylib.
    pub crate_name: String,
    /// `description` of the FMU (one line).
    pub description: String,
    /// `author`, omitted from the XML when absent.
    pub author: Option<String>,
    /// `version` of the model, omitted from the XML when absent.
    pub version: Option<String>,
    /// `generationTool`, omitted from the XML when absent.
    pub generation_tool: Option<String>,
    /// `generationDateAndTime` (xs:dateTime), omitted from the XML when absent. Not part of the
    /// table: the packer stamps it from the commit it packs, so the same commit gives the same
    /// bytes.
    pub generation_date_and_time: Option<String>,
    /// `CoSimulation canHandleVariableCommunicationStepSize` (default false).
    pub can_handle_variable_communication_step_size: bool,
    /// `CoSimulation canGetAndSetFMUstate` (default false).
    pub can_get_and_set_fmu_state: bool,
    /// `CoSimulation canSerializeFMUstate` (default false).
    pub can_serialize_fmu_state: bool,
    /// `LogCategories`, in declaration order (the names a master passes to `fmi2SetDebugLogging`).
    pub log_categories: Vec<LogCategory>,
}

/// One `LogCategories/Category`.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LogCategory {
    /// The category's name, e.g. `logStatusError`.
    pub name: String,
    /// What the category logs.
    pub description: String,
}

/// `DefaultExperiment`.
#[derive(Debug, Clone, Copy, PartialEq, Default, Deserialize)]
#[serde(deny_unknown_fields, rename_all = "camelCase")]
pub struct DefaultExperiment {
    /// `startTime`, s.
    pub start_time: Option<f64>,
    /// `stopTime`, s.
    pub stop_time: Option<f64>,
    /// `tolerance` of the master's integration (relative).
    pub tolerance: Option<f64>,
    /// `stepSize`, s: the communication step the model is meant to be run at.
    pub step_size: Option<f64>,
}

/// SI base-unit exponents of a unit (FMI 2.0 `BaseUnit`), plus factor and offset to SI.
#[derive(Debug, Clone, Copy, PartialEq, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BaseUnit {
    /// Exponent of kilogram.
    pub kg: Option<i32>,
    /// Exponent of metre.
    pub m: Option<i32>,
    /// Exponent of second.
    pub s: Option<i32>,
    /// Exponent of ampere (`A` in the table and the XML).
    #[serde(rename = "A")]
    pub a: Option<i32>,
    /// Exponent of kelvin (`K`).
    #[serde(rename = "K")]
    pub k: Option<i32>,
    /// Exponent of mole.
    pub mol: Option<i32>,
    /// Exponent of candela.
    pub cd: Option<i32>,
    /// Exponent of radian (FMI 2.0 counts the angle as a base unit, so `rad` and `1` differ).
    pub rad: Option<i32>,
    /// `factor`: value in SI = factor * value in this unit + offset (absent: 1).
    pub factor: Option<f64>,
    /// `offset`: see `factor` (absent: 0).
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
    /// The display unit's name, e.g. `deg` or `ft`.
    pub name: String,
    /// Display value per unit value (default 1).
    #[serde(default = "one")]
    pub factor: f64,
    /// Display value at unit value zero (default 0).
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
    /// The unit's name as variables cite it, e.g. `m/s`, `rad`.
    pub name: String,
    /// Its SI base-unit exponents, factor and offset (default: all absent, a dimensionless unit).
    #[serde(default)]
    pub base_unit: BaseUnit,
    /// The display units a variable of this unit may name (default none).
    #[serde(default)]
    pub display_units: Vec<DisplayUnit>,
}

/// One validated `ScalarVariable`.
#[derive(Debug, Clone, PartialEq)]
pub struct ScalarVariable {
    /// Structured name, e.g. `rotor.beta1c`; also gives the generated Rust constant
    /// ([`crate::naming::const_ident`]).
    pub name: String,
    /// Value reference, unique within its type.
    pub vr: u32,
    /// Base type.
    pub ty: VarType,
    /// Causality.
    pub causality: Causality,
    /// Variability (the table's default: continuous).
    pub variability: Variability,
    /// `initial` as written in the XML: `None` where the standard forbids the attribute (inputs).
    pub initial: Option<Initial>,
    /// `start` (present exactly where FMI 2.0 requires or allows it; validated against the type and
    /// `[min, max]`).
    pub start: Option<Value>,
    /// Name of a `[[units]]` entry (Real only).
    pub unit: Option<String>,
    /// One of the unit's display units (Real only).
    pub display_unit: Option<String>,
    /// Lower bound (Real and Integer).
    pub min: Option<Value>,
    /// Upper bound (Real and Integer).
    pub max: Option<Value>,
    /// What the variable is, its sign and frame; never empty.
    pub description: String,
    /// For outputs: the inputs this output depends on directly; `Some(vec![])` = no direct
    /// feed-through (`dependencies=""`), `None` = attribute omitted (depends on all inputs).
    pub dependencies: Option<Vec<String>>,
    /// The Rust place (relative to the FMU's model struct) that holds the value, e.g.
    /// `settings.profile.duration_s`: the generated accessors read and write it.
    pub field: Option<String>,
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
    /// The `fmiModelDescription` attributes and capability flags.
    pub model: ModelInfo,
    /// `DefaultExperiment`, if the table has one.
    pub default_experiment: Option<DefaultExperiment>,
    /// `UnitDefinitions`, in declaration order.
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
