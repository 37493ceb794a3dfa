//! Files the packer generates into an FMU's `resources/` (beside those copied from
//! `fmus/<crate>/resources/`). The hook exists so that an FMU whose resources are computed at pack
//! time (the controller's linear model JSON, written from the vehicle's linearisation) gets them
//! here without changing the packing code.

use crate::PackError;
use fmi2_md::ModelDescription;
use std::path::Path;

/// A generated file: path below `resources/` (with `/`) and its bytes.
pub type GeneratedResource = (String, Vec<u8>);

/// The generated resources of one FMU. None of the current FMUs has any.
///
/// # Errors
/// A generator fails (none can yet).
pub fn generated_resources(
    md: &ModelDescription,
    _workspace_root: &Path,
) -> Result<Vec<GeneratedResource>, PackError> {
    // Dispatch on md.model.model_identifier here ("DynamicInversionFCS" => its linear model
    // JSON) once a generator exists.
    let _ = md;
    Ok(Vec::new())
}
