//! The model-description source of truth of the spanmorph FMUs.
//!
//! Each FMU's variables, units, log categories, default experiment and model attributes live in one
//! reviewed TOML table, `modelDescription/<modelIdentifier>.toml`. This crate parses and validates
//! that table ([`ModelDescription::from_toml_str`]), derives the GUID from a SHA-256 of the file's
//! bytes ([`guid`]), generates the Rust tables an FMU crate compiles in ([`codegen`], used from
//! `build.rs` through [`build`]) and writes `modelDescription.xml` for FMI 2.0 ([`xml`]) and FMI 3.0 ([`xml3`]), used by the
//! packer.
//! `ModelStructure` and the GUID are derived, never written by hand, so they cannot drift from the
//! variables.

pub mod build;
pub mod codegen;
#[cfg(feature = "drift-check")]
pub mod drift;
mod error;
pub mod guid;
mod model;
pub mod naming;
mod schema;
mod validate;
pub mod xml;
pub mod xml3;

/// Value reference of FMI 3.0's independent variable `time` (every FMI 3.0 model description
/// declares exactly one); no variable of a table may use it.
pub const TIME_VALUE_REFERENCE: u32 = 0;

pub use error::{MdError, ValidationError};
pub use model::{
    BaseUnit, Causality, DefaultExperiment, DisplayUnit, Initial, LogCategory, ModelDescription,
    ModelInfo, ScalarVariable, Unit, Value, VarType, Variability,
};

use std::path::Path;

impl ModelDescription {
    /// Parses and validates a table; `origin` names it in error messages (usually the path).
    ///
    /// # Errors
    /// [`MdError::Parse`] for TOML or schema errors (unknown keys included),
    /// [`MdError::Invalid`] with every violated rule.
    pub fn from_toml_str(text: &str, origin: &str) -> Result<Self, MdError> {
        let raw: schema::RawFile = toml::from_str(text).map_err(|e| MdError::Parse {
            origin: origin.to_owned(),
            source: Box::new(e),
        })?;
        validate::validate(raw, guid::guid_from_bytes(text.as_bytes())).map_err(|errors| {
            MdError::Invalid {
                origin: origin.to_owned(),
                errors,
            }
        })
    }

    /// Reads, parses and validates `modelDescription/<id>.toml`.
    ///
    /// # Errors
    /// [`MdError::Io`] when the file cannot be read, otherwise as [`Self::from_toml_str`].
    pub fn from_path(path: impl AsRef<Path>) -> Result<Self, MdError> {
        let path = path.as_ref();
        let text = std::fs::read_to_string(path).map_err(|source| MdError::Io {
            path: path.to_owned(),
            source,
        })?;
        Self::from_toml_str(&text, &path.display().to_string())
    }
}
