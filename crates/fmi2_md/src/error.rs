//! Errors of reading and validating a model-description table.

use std::path::PathBuf;

/// Why a model-description table could not be used.
#[derive(Debug, thiserror::Error)]
pub enum MdError {
    /// The table (`modelDescription/<id>.toml`) could not be read.
    #[error("cannot read {path}: {source}")]
    Io {
        /// The file that was read.
        path: PathBuf,
        /// The operating system's reason.
        source: std::io::Error,
    },
    /// A generated file (Rust tables, modelDescription.xml) could not be written.
    #[error("cannot write {path}: {source}")]
    Write {
        /// The file that was written.
        path: PathBuf,
        /// The operating system's reason.
        source: std::io::Error,
    },
    /// The text is not TOML or does not have the table's layout (unknown key, wrong type).
    #[error("{origin}: not a valid model-description table: {source}")]
    Parse {
        /// Where the text came from (a path, or a name given by the caller).
        origin: String,
        /// The TOML parser's reason, with line and column.
        source: Box<toml::de::Error>,
    },
    /// The table parsed but breaks rules of FMI 2.0 or of the project: every violation is listed.
    #[error("{origin}: {} problem(s):\n  {}", .errors.len(), join(.errors))]
    Invalid {
        /// Where the table came from.
        origin: String,
        /// Every violated rule, in the order the table declares the items.
        errors: Vec<ValidationError>,
    },
    /// A variable Cargo sets for build scripts (`CARGO_MANIFEST_DIR`, `OUT_DIR`) is missing:
    /// [`crate::build`] was called outside a build script.
    #[error(
        "environment variable {0} is not set (fmi2_md::build runs only inside a build script)"
    )]
    MissingEnv(&'static str),
    /// The XML writer failed or produced text that is not UTF-8.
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
///
/// `name` fields hold the variable's structured name (`rotor.beta1c`) as the table declares it.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ValidationError {
    /// `modelIdentifier` is not a C identifier (it prefixes the exported symbols and names the
    /// binary).
    #[error("modelIdentifier `{0}` is not a C identifier")]
    BadModelIdentifier(String),
    /// A variable name is not C identifiers joined by `.` (FMI 2.0 structured naming).
    #[error("variable name `{0}` is not a structured name (identifiers joined by `.`)")]
    BadName(String),
    /// Two variables share a name.
    #[error("variable name `{0}` is used twice")]
    DuplicateName(String),
    /// Two variables share a value reference. FMI 2.0 allows that only for aliases of one type,
    /// which the project does not declare; FMI 3.0 requires value references unique across all
    /// types, and the same table writes both descriptions.
    #[error("`{second}` ({ty}) reuses value reference {vr} of `{first}`")]
    DuplicateValueReference {
        /// The second variable's type: `Real`, `Integer`, `Boolean` or `String`.
        ty: &'static str,
        /// The shared value reference.
        vr: u32,
        /// The variable declared first.
        first: String,
        /// The variable that reuses it.
        second: String,
    },
    /// A variable uses the value reference the FMI 3.0 description gives the independent
    /// variable `time` ([`crate::TIME_VALUE_REFERENCE`]).
    #[error(
        "`{name}` uses value reference {vr}, reserved for FMI 3.0's independent variable `time`"
    )]
    ReservedValueReference {
        /// The variable.
        name: String,
        /// Its value reference.
        vr: u32,
    },
    /// Two names give the same generated Rust constant ([`crate::naming::const_ident`]:
    /// `a.bC` and `a_b.c` both give `A_B_C`).
    #[error("`{a}` and `{b}` both map to the Rust constant `{ident}`")]
    IdentifierCollision {
        /// The variable declared first.
        a: String,
        /// The variable declared later.
        b: String,
        /// The constant both would generate.
        ident: String,
    },
    /// A causality and variability pair that FMI 2.0's table (section 2.2.7) forbids.
    #[error(
        "`{name}`: causality {causality} with variability {variability} is not allowed by FMI 2.0"
    )]
    IllegalCombination {
        /// The variable.
        name: String,
        /// Its causality as written in the XML (`input`, `output`, ...).
        causality: &'static str,
        /// Its variability as written in the XML (`fixed`, `continuous`, ...).
        variability: &'static str,
    },
    /// Variability `continuous` on an Integer, Boolean or String variable.
    #[error("`{name}`: variability continuous is allowed only for Real variables")]
    ContinuousNotReal {
        /// The variable.
        name: String,
    },
    /// An `initial` that FMI 2.0 does not allow for the variable's causality and variability.
    #[error("`{name}`: initial {initial} is not allowed for causality {causality}, variability {variability}")]
    IllegalInitial {
        /// The variable.
        name: String,
        /// The declared `initial` (`exact`, `approx`, `calculated`).
        initial: &'static str,
        /// Its causality.
        causality: &'static str,
        /// Its variability.
        variability: &'static str,
    },
    /// Causality `independent`: the layer takes time from the master, so no variable declares it.
    #[error(
        "`{name}`: causality independent is not supported (masters supply time; leave `time` out)"
    )]
    IndependentUnsupported {
        /// The variable.
        name: String,
    },
    /// An input, a parameter, or a variable with initial exact or approx, declared without a
    /// start value.
    #[error("`{name}`: a start value is required (input, parameter, or initial exact/approx)")]
    MissingStart {
        /// The variable.
        name: String,
    },
    /// A start value on a variable whose initial is `calculated` (inputs excepted).
    #[error("`{name}`: a start value is not allowed (initial calculated or independent)")]
    UnexpectedStart {
        /// The variable.
        name: String,
    },
    /// A value attribute (`start`, `min`, `max`) whose TOML type does not fit the variable's type
    /// (e.g. a string start on a Real).
    #[error("`{name}`: `{field}` must be a {ty} value")]
    WrongValueType {
        /// The variable.
        name: String,
        /// The attribute: `start`, `min` or `max`.
        field: &'static str,
        /// The variable's type: `Real`, `Integer`, `Boolean` or `String`.
        ty: &'static str,
    },
    /// A Real attribute that is NaN or infinite.
    #[error("`{name}`: `{field}` is not finite")]
    NonFinite {
        /// The variable.
        name: String,
        /// The attribute.
        field: &'static str,
    },
    /// `unit` or `displayUnit` on a non-Real, or `min` / `max` on a Boolean or String.
    #[error("`{name}`: `{field}` applies only to Real (and min/max to Integer) variables")]
    AttributeNotApplicable {
        /// The variable.
        name: String,
        /// `min/max` or `unit/displayUnit`.
        field: &'static str,
    },
    /// A variable's `field` is not a Rust place (snake-case identifiers joined by `.`, optionally
    /// indexed by a literal).
    #[error(
        "`{name}`: field `{field}` is not a Rust place such as `settings.limits.rate_m_per_s`"
    )]
    BadField {
        /// The variable.
        name: String,
        /// The field as written.
        field: String,
    },
    /// A String variable names a `field`: strings are copied in and out by the model's own
    /// accessors, not through a place.
    #[error("`{name}`: a String variable cannot name a `field`")]
    FieldOnString {
        /// The variable.
        name: String,
    },
    /// A variable's unit has no `[[units]]` entry in the table.
    #[error("`{name}`: unit `{unit}` is not defined in [[units]]")]
    UnknownUnit {
        /// The variable.
        name: String,
        /// The unit it names.
        unit: String,
    },
    /// A variable's display unit is not one of its unit's display units.
    #[error("`{name}`: display unit `{display_unit}` is not a display unit of `{unit}`")]
    UnknownDisplayUnit {
        /// The variable.
        name: String,
        /// Its unit.
        unit: String,
        /// The display unit it names.
        display_unit: String,
    },
    /// A display unit on a variable without a unit.
    #[error("`{name}`: a displayUnit needs a unit")]
    DisplayUnitWithoutUnit {
        /// The variable.
        name: String,
    },
    /// The declared range is empty.
    #[error("`{name}`: min {min} > max {max}")]
    MinAboveMax {
        /// The variable.
        name: String,
        /// `min`, as a number.
        min: String,
        /// `max`, as a number.
        max: String,
    },
    /// The start value lies outside the declared `[min, max]`.
    #[error("`{name}`: start {start} is outside [{min}, {max}]")]
    StartOutOfRange {
        /// The variable.
        name: String,
        /// `start`, as a number.
        start: String,
        /// `min` (`-inf` when none is declared).
        min: String,
        /// `max` (`inf` when none is declared).
        max: String,
    },
    /// Every variable must say what it is: an empty or blank description.
    #[error("`{name}`: description is empty")]
    EmptyDescription {
        /// The variable.
        name: String,
    },
    /// `dependencies` on a variable that is not an output (FMI 2.0 lists them under
    /// `ModelStructure/Outputs`).
    #[error("`{name}`: dependencies are declared only on outputs")]
    DependenciesOnNonOutput {
        /// The variable.
        name: String,
    },
    /// An output depends on a name that is not an input of the model.
    #[error("`{name}`: dependency `{dependency}` is not an input of this model")]
    BadDependency {
        /// The output.
        name: String,
        /// The name it lists.
        dependency: String,
    },
    /// Two `[[units]]` entries share a name.
    #[error("unit `{0}` is defined twice")]
    DuplicateUnit(String),
    /// One unit lists a display unit name twice.
    #[error("unit `{unit}`: display unit `{display_unit}` is defined twice")]
    DuplicateDisplayUnit {
        /// The unit.
        unit: String,
        /// The repeated display unit.
        display_unit: String,
    },
    /// A display unit's `factor` is zero, NaN or infinite (the conversion must be invertible).
    #[error("unit `{unit}`: factor of display unit `{display_unit}` must be finite and non-zero")]
    BadDisplayFactor {
        /// The unit.
        unit: String,
        /// The display unit.
        display_unit: String,
    },
    /// A log category name appears twice.
    #[error("log category `{0}` is declared twice")]
    DuplicateLogCategory(String),
    /// `[defaultExperiment]` with a non-finite value, a stop before the start, or a step size or
    /// tolerance that is not positive; the text says which.
    #[error("defaultExperiment: {0}")]
    BadExperiment(String),
    /// The table has no `[[variables]]`.
    #[error("the table declares no variables")]
    NoVariables,
}
