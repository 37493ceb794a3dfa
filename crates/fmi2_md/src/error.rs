//! Errors of reading and validating a model-description table.

use std::path::PathBuf;

/// Why a model-description table could not be used.
#[derive(Debug, thiserror::Error)]
pub enum MdError {
    #[error("cannot read {path}: {source}")]
    Io {
        path: PathBuf,
        source: std::io::Error,
    },
    #[error("cannot write {path}: {source}")]
    Write {
        path: PathBuf,
        source: std::io::Error,
    },
    #[error("{origin}: not a valid model-description table: {source}")]
    Parse {
        origin: String,
        source: Box<toml::de::Error>,
    },
    #[error("{origin}: {} problem(s):\n  {}", .errors.len(), join(.errors))]
    Invalid {
        origin: String,
        errors: Vec<ValidationError>,
    },
    #[error(
        "environment variable {0} is not set (fmi2_md::build runs only inside a build script)"
    )]
    MissingEnv(&'static str),
    #[error("cannot write modelDescription.xml: {0}")]
    Xml(String),
}

fn join(errors: &[ValidationError]) -> String {
    errors
        .iter()
        .map(ToString::to_string)
        .collect::<Vec<_>>()
        .join("\n  ")
}

/// One violated rule of the table (FMI 2.0 section 2.2 and the project's conventions).
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ValidationError {
    #[error("modelIdentifier `{0}` is not a C identifier")]
    BadModelIdentifier(String),
    #[error("variable name `{0}` is not a structured name (identifiers joined by `.`)")]
    BadName(String),
    #[error("variable name `{0}` is used twice")]
    DuplicateName(String),
    #[error("`{second}` reuses {ty} value reference {vr} of `{first}`")]
    DuplicateValueReference {
        ty: &'static str,
        vr: u32,
        first: String,
        second: String,
    },
    #[error("`{a}` and `{b}` both map to the Rust constant `{ident}`")]
    IdentifierCollision { a: String, b: String, ident: String },
    #[error(
        "`{name}`: causality {causality} with variability {variability} is not allowed by FMI 2.0"
    )]
    IllegalCombination {
        name: String,
        causality: &'static str,
        variability: &'static str,
    },
    #[error("`{name}`: variability continuous is allowed only for Real variables")]
    ContinuousNotReal { name: String },
    #[error("`{name}`: initial {initial} is not allowed for causality {causality}, variability {variability}")]
    IllegalInitial {
        name: String,
        initial: &'static str,
        causality: &'static str,
        variability: &'static str,
    },
    #[error(
        "`{name}`: causality independent is not supported (masters supply time; leave `time` out)"
    )]
    IndependentUnsupported { name: String },
    #[error("`{name}`: a start value is required (input, parameter, or initial exact/approx)")]
    MissingStart { name: String },
    #[error("`{name}`: a start value is not allowed (initial calculated or independent)")]
    UnexpectedStart { name: String },
    #[error("`{name}`: `{field}` must be a {ty} value")]
    WrongValueType {
        name: String,
        field: &'static str,
        ty: &'static str,
    },
    #[error("`{name}`: `{field}` is not finite")]
    NonFinite { name: String, field: &'static str },
    #[error("`{name}`: `{field}` applies only to Real (and min/max to Integer) variables")]
    AttributeNotApplicable { name: String, field: &'static str },
    #[error("`{name}`: unit `{unit}` is not defined in [[units]]")]
    UnknownUnit { name: String, unit: String },
    #[error("`{name}`: display unit `{display_unit}` is not a display unit of `{unit}`")]
    UnknownDisplayUnit {
        name: String,
        unit: String,
        display_unit: String,
    },
    #[error("`{name}`: a displayUnit needs a unit")]
    DisplayUnitWithoutUnit { name: String },
    #[error("`{name}`: min {min} > max {max}")]
    MinAboveMax {
        name: String,
        min: String,
        max: String,
    },
    #[error("`{name}`: start {start} is outside [{min}, {max}]")]
    StartOutOfRange {
        name: String,
        start: String,
        min: String,
        max: String,
    },
    #[error("`{name}`: description is empty")]
    EmptyDescription { name: String },
    #[error("`{name}`: dependencies are declared only on outputs")]
    DependenciesOnNonOutput { name: String },
    #[error("`{name}`: dependency `{dependency}` is not an input of this model")]
    BadDependency { name: String, dependency: String },
    #[error("unit `{0}` is defined twice")]
    DuplicateUnit(String),
    #[error("unit `{unit}`: display unit `{display_unit}` is defined twice")]
    DuplicateDisplayUnit { unit: String, display_unit: String },
    #[error("unit `{unit}`: factor of display unit `{display_unit}` must be finite and non-zero")]
    BadDisplayFactor { unit: String, display_unit: String },
    #[error("log category `{0}` is declared twice")]
    DuplicateLogCategory(String),
    #[error("defaultExperiment: {0}")]
    BadExperiment(String),
    #[error("the table declares no variables")]
    NoVariables,
}
