//! The build-script entry point: `fmi2_md::build::generate("../../modelDescription/X.toml")`.

use crate::codegen::rust_source;
use crate::error::MdError;
use crate::model::ModelDescription;
use std::path::{Path, PathBuf};

/// Validates the table at `toml_path` (relative to the crate's manifest directory or absolute),
/// writes `$OUT_DIR/model_description.rs`, and tells cargo to rerun when the table changes.
/// Returns the path written.
///
/// # Errors
/// Any [`MdError`]: the build fails with every violated rule listed.
pub fn generate(toml_path: impl AsRef<Path>) -> Result<PathBuf, MdError> {
    let manifest =
        std::env::var_os("CARGO_MANIFEST_DIR").ok_or(MdError::MissingEnv("CARGO_MANIFEST_DIR"))?;
    let out_dir = std::env::var_os("OUT_DIR").ok_or(MdError::MissingEnv("OUT_DIR"))?;
    let path = Path::new(&manifest).join(toml_path.as_ref());
    println!("cargo:rerun-if-changed={}", path.display());
    let md = ModelDescription::from_path(&path)?;
    let origin = format!("modelDescription/{}.toml", md.model.model_identifier);
    let out = Path::new(&out_dir).join("model_description.rs");
    std::fs::write(&out, rust_source(&md, &origin)).map_err(|source| MdError::Write {
        path: out.clone(),
        source,
    })?;
    Ok(out)
}
