//! The controller's inversion models, made from the vehicle's own trim and linearisation: the
//! study's fixed models (40 kt and hover) and the schedule over airspeed. Used by the packer (which
//! ships them as the controller's resources) and by `spanmorph robustness` (which closes the loop
//! with them over the envelope), so both see the same models.
//!
//! The schedule's grid: airspeed 0-140 kt in 10 kt steps (the envelope the controller is specified
//! for) x radius 26.8 and 31.5 ft, the study's weight (18,300 lb), 200 ft, ISA. Weight, c.g.,
//! altitude and temperature are not axes: the controller takes its operating point from the
//! vehicle's own trim, and `spanmorph robustness --schedule` shows what the remaining model error
//! does to the closed loop over the envelope.
//!
//! Radius is an axis on the extension side only, by measurement. Extended, the 26.8 ft model
//! leaves a lateral-directional mode of the full plant unstable under the heading hold at
//! 100 kt / 31.5 ft (+0.014 1/s at 2.19 rad/s; the flights of the extension diverge there at
//! 100-120 kt); with the 31.5 ft models every extension radius is stable (largest real part
//! -0.097 or less, 0-140 kt). Retracted, the 22.8 ft model of the stall edge (18,300 lb, 80 kt:
//! profile power 1,553 hp against 353 hp at 70 kt; its control matrix conditioned 19 against 5-6
//! at the neighbouring points) makes the 80 kt retraction to 22.8 ft at 16,000 lb limit-cycle,
//! collective and throttle from stop to stop; with the 26.8 ft model it flies that retraction with
//! a 5.6 ft height loss. Below 26.8 ft the schedule holds the 26.8 ft models (the study's design:
//! the span change a disturbance met by the morphing feed-forward and the integrators).

use fcs::schedule::{ScheduleFile, FORMAT_VERSION};
use lti::LinearModel;
use uh60::linearize::{linearize, LinearizeOptions};
use uh60::trim::{trim, TrimOptions, TrimRequest};
use uh60::units::{FT_TO_M, KT_TO_M_PER_S};
use uh60::vehicle::{Vehicle, VehicleConfig};

/// Schedule airspeeds, kt.
pub const AIRSPEEDS_KT: [f64; 15] = [
    0.0, 10.0, 20.0, 30.0, 40.0, 50.0, 60.0, 70.0, 80.0, 90.0, 100.0, 110.0, 120.0, 130.0, 140.0,
];
/// Schedule radii, ft.
pub const RADII_FT: [f64; 2] = [26.8, 31.5];
/// The radius range the schedule flies, ft: the vehicle's span range (the 26.8 ft models held
/// below 26.8 ft).
pub const SERVED_RADIUS_FT: (f64, f64) = (22.8, 31.5);
/// Altitude of every model, ft (ISA).
pub const ALTITUDE_FT: f64 = 200.0;
/// The study's fixed models: file name and airspeed (kt), at 26.8 ft.
pub const STUDY_MODELS: [(&str, f64); 2] =
    [("inversion_40kt.json", 40.0), ("inversion_hover.json", 0.0)];
/// Radius of the study's fixed models, ft.
pub const STUDY_RADIUS_FT: f64 = 26.8;

/// The study configuration (18,300 lb).
///
/// # Errors
/// The vehicle data cannot be read.
pub fn study_vehicle() -> Result<Vehicle, String> {
    Vehicle::new(&VehicleConfig::study()).map_err(|e| format!("vehicle: {e}"))
}

/// The vehicle trimmed in level flight at the condition and linearised; the 8-state reduced model.
///
/// # Errors
/// The trim does not converge or the linearisation fails (the message says which).
pub fn linearised(
    vehicle: &Vehicle,
    airspeed_m_per_s: f64,
    altitude_m: f64,
    radius_m: f64,
) -> Result<LinearModel, String> {
    let req = TrimRequest::level(airspeed_m_per_s, altitude_m, radius_m);
    let res = trim(vehicle, &req, &TrimOptions::default()).map_err(|e| e.to_string())?;
    res.ensure_converged().map_err(|e| e.to_string())?;
    let lin = linearize(vehicle, &res, &LinearizeOptions::default()).map_err(|e| e.to_string())?;
    Ok(lin.reduced)
}

/// The study's fixed models (file name, model).
///
/// # Errors
/// A trim or linearisation fails.
pub fn study_models() -> Result<Vec<(&'static str, LinearModel)>, String> {
    let vehicle = study_vehicle()?;
    STUDY_MODELS
        .iter()
        .map(|&(file, kt)| {
            linearised(
                &vehicle,
                kt * KT_TO_M_PER_S,
                ALTITUDE_FT * FT_TO_M,
                STUDY_RADIUS_FT * FT_TO_M,
            )
            .map(|m| (file, m))
            .map_err(|e| format!("{file}: {e}"))
        })
        .collect()
}

/// Trims and linearises every grid point (one thread per core) and fills a point without a trim
/// from the nearest radius that has one at its airspeed (the description lists them).
///
/// # Errors
/// No radius trims at some airspeed.
pub fn schedule() -> Result<ScheduleFile, String> {
    study_vehicle()?;
    let points: Vec<(usize, usize)> = (0..AIRSPEEDS_KT.len())
        .flat_map(|i| (0..RADII_FT.len()).map(move |j| (i, j)))
        .collect();
    let threads = std::thread::available_parallelism().map_or(1, usize::from);
    let chunk = points.len().div_ceil(threads);
    let solved: Vec<Result<LinearModel, String>> = std::thread::scope(|scope| {
        let handles: Vec<_> = points
            .chunks(chunk)
            .map(|part| {
                let n = part.len();
                // One vehicle per thread: it caches per-radius data and is not shared.
                let handle = scope.spawn(move || {
                    let vehicle = match study_vehicle() {
                        Ok(v) => v,
                        Err(e) => return vec![Err(e); part.len()],
                    };
                    part.iter()
                        .map(|&(i, j)| {
                            linearised(
                                &vehicle,
                                AIRSPEEDS_KT[i] * KT_TO_M_PER_S,
                                ALTITUDE_FT * FT_TO_M,
                                RADII_FT[j] * FT_TO_M,
                            )
                        })
                        .collect::<Vec<_>>()
                });
                (n, handle)
            })
            .collect();
        handles
            .into_iter()
            .flat_map(|(n, h)| {
                h.join()
                    .unwrap_or_else(|_| vec![Err("a trim thread panicked".into()); n])
            })
            .collect()
    });
    let (models, filled) = fill_from_nearest_radius(solved)?;
    let mut description = format!(
        "level flight, 18300 lb, {ALTITUDE_FT} ft ISA, airspeed {AIRSPEEDS_KT:?} kt x radius {RADII_FT:?} ft"
    );
    if !filled.is_empty() {
        description.push_str("; no trim (model of the nearest trimmed radius): ");
        description.push_str(&filled.join(", "));
    }
    Ok(ScheduleFile {
        format_version: FORMAT_VERSION,
        description,
        airspeed_m_per_s: AIRSPEEDS_KT.iter().map(|v| v * KT_TO_M_PER_S).collect(),
        radius_m: RADII_FT.iter().map(|r| r * FT_TO_M).collect(),
        models,
        // Below 26.8 ft the 26.8 ft models are held by design (the 22.8 ft ones make the 80 kt
        // retraction limit-cycle, docs/controller.md), so the schedule serves the whole span.
        served_radius_m: Some((SERVED_RADIUS_FT.0 * FT_TO_M, SERVED_RADIUS_FT.1 * FT_TO_M)),
    })
}

/// Each failed point takes the model of the nearest radius (in ft) that trimmed at its airspeed.
fn fill_from_nearest_radius(
    solved: Vec<Result<LinearModel, String>>,
) -> Result<(Vec<LinearModel>, Vec<String>), String> {
    let nr = RADII_FT.len();
    let mut models = Vec::with_capacity(solved.len());
    let mut filled = Vec::new();
    for (i, row) in solved.chunks(nr).enumerate() {
        for j in 0..nr {
            let donor = (0..nr)
                .filter(|&k| row[k].is_ok())
                .min_by(|&a, &b| {
                    let d = |k: usize| (RADII_FT[k] - RADII_FT[j]).abs();
                    d(a).total_cmp(&d(b))
                })
                .ok_or_else(|| {
                    let why = row[j].as_ref().err().cloned().unwrap_or_default();
                    format!(
                        "no radius trims at {} kt (at {} ft: {why})",
                        AIRSPEEDS_KT[i], RADII_FT[j]
                    )
                })?;
            if donor != j {
                filled.push(format!(
                    "{} kt {} ft (from {} ft)",
                    AIRSPEEDS_KT[i], RADII_FT[j], RADII_FT[donor]
                ));
            }
            if let Ok(m) = &row[donor] {
                models.push(m.clone());
            }
        }
    }
    Ok((models, filled))
}

/// A key of everything the models depend on besides the code that makes them (the grids).
#[must_use]
pub fn grid_key() -> String {
    format!("{AIRSPEEDS_KT:?}{RADII_FT:?}{ALTITUDE_FT}{STUDY_MODELS:?}{STUDY_RADIUS_FT}{FORMAT_VERSION}")
}
