//! Files the packer generates into an FMU's `resources/` (beside those copied from
//! `fmus/<crate>/resources/`). The hook exists so that an FMU whose resources are computed at pack
//! time (the controller's linear model JSON, written from the vehicle's linearisation) gets them
//! here without changing the packing code.

use crate::PackError;
use fmi2_md::ModelDescription;
use std::path::Path;

/// A generated file: path below `resources/` (with `/`) and its bytes.
pub type GeneratedResource = (String, Vec<u8>);

/// The generated resources of one FMU: the controller's inversion models; none for the others.
///
/// # Errors
/// A generator fails (a trim that does not converge, a linearisation error).
pub fn generated_resources(
    md: &ModelDescription,
    _workspace_root: &Path,
) -> Result<Vec<GeneratedResource>, PackError> {
    match md.model.model_identifier.as_str() {
        "DynamicInversionFCS" => inversion_models(),
        _ => Ok(Vec::new()),
    }
}

/// The DynamicInversionFCS default inversion models: the vehicle (18,300 lb study configuration)
/// trimmed in level flight at 200 ft, ISA, R_span = 26.8 ft, at 40 kt and in hover, linearised and
/// reduced to the controller's 8 states (`uh60::linearize`).
fn inversion_models() -> Result<Vec<GeneratedResource>, PackError> {
    use uh60::linearize::{linearize, LinearizeOptions};
    use uh60::trim::{trim, TrimOptions, TrimRequest};
    use uh60::units::{FT_TO_M, KT_TO_M_PER_S};
    use uh60::vehicle::{Vehicle, VehicleConfig};

    let fail = |what: &str, e: String| PackError::Resource {
        what: what.into(),
        message: e,
    };
    let vehicle = Vehicle::new(&VehicleConfig::study())
        .map_err(|e| fail("DynamicInversionFCS inversion models", e.to_string()))?;
    let mut out = Vec::new();
    for (file, airspeed_kt) in [("inversion_40kt.json", 40.0), ("inversion_hover.json", 0.0)] {
        let req = TrimRequest::level(airspeed_kt * KT_TO_M_PER_S, 200.0 * FT_TO_M, 26.8 * FT_TO_M);
        let res =
            trim(&vehicle, &req, &TrimOptions::default()).map_err(|e| fail(file, e.to_string()))?;
        let lin = linearize(&vehicle, &res, &LinearizeOptions::default())
            .map_err(|e| fail(file, e.to_string()))?;
        let json = lin
            .reduced
            .to_json()
            .map_err(|e| fail(file, e.to_string()))?;
        out.push((file.to_owned(), json.into_bytes()));
    }
    Ok(out)
}
