//! Inversion models scheduled over the flight condition: the vehicle's 8-state reduced models on a
//! grid of airspeed x rotor radius, interpolated bilinearly in flight.
//!
//! What is interpolated is the plant (`A`, `B1`, `B2`), not its inverse: the inversion of the
//! interpolated plant is the model of the condition between the grid points, and an inverse of
//! interpolated inverses has no such meaning. Every grid point's inversion is checked when the
//! schedule is read (conditioning of `M`); an interpolated `M` that cannot be inverted (not met
//! on the shipped grid) falls back to the nearest grid point's plant.
//!
//! The operating point (trim state, radius, sticks) is not interpolated: it is the vehicle's own
//! trim at the condition actually flown (weight, c.g., altitude), given as inputs. The grid
//! models' own trims serve only as the condition they were made at.
//!
//! File format (`inversion_schedule.json`): `{"format_version": 1, "description": ...,
//! "airspeed_m_per_s": [...], "radius_m": [...], "models": [...]}` with one `lti::LinearModel`
//! (8-state reduced) per grid point, airspeed-major (`models[i * n_radius + j]` at airspeed `i`,
//! radius `j`); both axes strictly increasing, at least one point each.

use lti::LinearModel;
use serde::{Deserialize, Serialize};

use crate::inversion::{InversionModel, OperatingPoint, PlantMatrices};

use crate::FcsError;

/// Version of the schedule file layout.
pub const FORMAT_VERSION: u32 = 1;

/// The schedule file.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ScheduleFile {
    /// Layout version; [`FORMAT_VERSION`] is the one read.
    pub format_version: u32,
    /// How the schedule was made (for logs).
    pub description: String,
    /// Airspeed axis of the grid, m/s (true airspeed, strictly increasing).
    pub airspeed_m_per_s: Vec<f64>,
    /// Rotor-radius axis R_span of the grid, m (strictly increasing).
    pub radius_m: Vec<f64>,
    /// One 8-state reduced model per grid point, airspeed-major (`models[i * n_radius + j]`).
    pub models: Vec<LinearModel>,
    /// The radius range the schedule is designed to fly, m, where it is wider than the radius
    /// axis: the plant is held at the axis ends beyond them, and within this range that hold is
    /// the design (health code 3 is for radii beyond it). Absent: the axis ends.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub served_radius_m: Option<(f64, f64)>,
}

impl ScheduleFile {
    /// The file as JSON text (the format [`ModelSchedule::from_json`] reads).
    ///
    /// # Errors
    /// [`FcsError::ModelContent`] if serialisation fails (a model holds a number JSON cannot
    /// write).
    pub fn to_json(&self) -> Result<String, FcsError> {
        serde_json::to_string(self).map_err(|e| FcsError::ModelContent(e.to_string()))
    }
}

/// Position of `x` on a strictly increasing axis: the lower index and the fraction towards the
/// next point, with `x` held at the axis ends.
fn locate(axis: &[f64], x: f64) -> (usize, f64) {
    let n = axis.len();
    if n == 1 || x <= axis[0] {
        return (0, 0.0);
    }
    if x >= axis[n - 1] {
        return (n - 2, 1.0);
    }
    // First point above x; x lies in [axis[k - 1], axis[k]).
    let k = axis.partition_point(|&a| a <= x);
    let (a0, a1) = (axis[k - 1], axis[k]);
    (k - 1, (x - a0) / (a1 - a0))
}

/// A measured condition and the ranges a model covers.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Coverage {
    /// The measured true airspeed, m/s.
    pub airspeed_m_per_s: f64,
    /// Airspeeds the model covers, m/s (low, high; infinite ends where one model serves all).
    pub airspeed_range_m_per_s: (f64, f64),
    /// The measured rotor radius R_span, m.
    pub radius_m: f64,
    /// Radii the model serves, m (low, high; the served range where the schedule states one).
    pub radius_range_m: (f64, f64),
}

fn outside(x: f64, (lo, hi): (f64, f64)) -> f64 {
    (lo - x).max(x - hi).max(0.0)
}

impl Coverage {
    /// How far the airspeed lies outside the covered range (0 inside).
    #[must_use]
    pub fn airspeed_outside_m_per_s(&self) -> f64 {
        outside(self.airspeed_m_per_s, self.airspeed_range_m_per_s)
    }
    /// How far the radius lies outside the covered range (0 inside).
    #[must_use]
    pub fn radius_outside_m(&self) -> f64 {
        outside(self.radius_m, self.radius_range_m)
    }
}

/// The schedule, read and checked.
#[derive(Debug, Clone, PartialEq)]
pub struct ModelSchedule {
    airspeed_m_per_s: Vec<f64>,
    radius_m: Vec<f64>,
    /// Grid models (airspeed-major), each with its own operating point.
    models: Vec<InversionModel>,
    description: String,
    served_radius_m: Option<(f64, f64)>,
}

fn content(msg: String) -> FcsError {
    FcsError::ModelContent(msg)
}

fn check_axis(name: &str, axis: &[f64]) -> Result<(), FcsError> {
    if axis.is_empty() {
        return Err(content(format!("schedule axis {name} is empty")));
    }
    if axis.iter().any(|v| !v.is_finite()) {
        return Err(content(format!(
            "schedule axis {name} holds non-finite values"
        )));
    }
    if axis.windows(2).any(|w| w[1] <= w[0]) {
        return Err(content(format!(
            "schedule axis {name} must increase strictly"
        )));
    }
    Ok(())
}

impl ModelSchedule {
    /// Reads a schedule file's text.
    ///
    /// # Errors
    /// [`FcsError::ModelContent`] if the text is not a schedule file, or as
    /// [`ModelSchedule::from_file`].
    pub fn from_json(text: &str) -> Result<Self, FcsError> {
        let file: ScheduleFile =
            serde_json::from_str(text).map_err(|e| content(format!("schedule file: {e}")))?;
        Self::from_file(&file)
    }

    /// Checks the grid and builds (and checks) every grid point's inversion.
    ///
    /// # Errors
    /// [`FcsError::ModelContent`] for an unknown format version, an empty, non-finite or not
    /// strictly increasing axis, a served radius range that is not finite or does not hold the
    /// radius axis, a model count other than the grid's, or a grid model whose inversion fails
    /// (the message names the point and the reason).
    pub fn from_file(file: &ScheduleFile) -> Result<Self, FcsError> {
        if file.format_version != FORMAT_VERSION {
            return Err(content(format!(
                "schedule format version {} unknown (expected {FORMAT_VERSION})",
                file.format_version
            )));
        }
        check_axis("airspeed_m_per_s", &file.airspeed_m_per_s)?;
        check_axis("radius_m", &file.radius_m)?;
        if let Some((lo, hi)) = file.served_radius_m {
            let (a0, a1) = (file.radius_m[0], file.radius_m[file.radius_m.len() - 1]);
            if !(lo.is_finite() && hi.is_finite() && lo <= a0 && hi >= a1) {
                return Err(content(format!(
                    "schedule served_radius_m ({lo}, {hi}) must be finite and hold the radius axis \
                     ({a0}-{a1} m)"
                )));
            }
        }
        let n = file.airspeed_m_per_s.len() * file.radius_m.len();
        if file.models.len() != n {
            return Err(content(format!(
                "schedule has {} models for a grid of {n} points",
                file.models.len()
            )));
        }
        let models = file
            .models
            .iter()
            .enumerate()
            .map(|(k, m)| {
                InversionModel::from_linear_model(m).map_err(|e| {
                    let (i, j) = (k / file.radius_m.len(), k % file.radius_m.len());
                    content(format!(
                        "schedule point {k} (airspeed {} m/s, radius {} m): {e}",
                        file.airspeed_m_per_s[i], file.radius_m[j]
                    ))
                })
            })
            .collect::<Result<Vec<_>, _>>()?;
        Ok(Self {
            airspeed_m_per_s: file.airspeed_m_per_s.clone(),
            radius_m: file.radius_m.clone(),
            models,
            description: file.description.clone(),
            served_radius_m: file.served_radius_m,
        })
    }

    /// The airspeed axis, m/s.
    #[must_use]
    pub fn airspeeds_m_per_s(&self) -> &[f64] {
        &self.airspeed_m_per_s
    }
    /// The rotor-radius axis, m.
    #[must_use]
    pub fn radii_m(&self) -> &[f64] {
        &self.radius_m
    }
    /// The file's description.
    #[must_use]
    pub fn description(&self) -> &str {
        &self.description
    }
    /// The grid model at airspeed index `i`, radius index `j`.
    ///
    /// # Panics
    /// If `i * n_radius + j` is beyond the grid (`j` is not checked against its axis alone:
    /// keep both indices within their axes).
    #[must_use]
    pub fn grid_model(&self, i: usize, j: usize) -> &InversionModel {
        &self.models[i * self.radius_m.len() + j]
    }

    /// Where `(airspeed, radius)` lies in the grid.
    #[must_use]
    pub fn coverage(&self, airspeed_m_per_s: f64, radius_m: f64) -> Coverage {
        // A one-point axis is not scheduled on: its one model serves the whole range (as the
        // study's fixed model serves the whole span range).
        let ends = |axis: &[f64]| match axis {
            [_] => (f64::NEG_INFINITY, f64::INFINITY),
            _ => (axis[0], axis[axis.len() - 1]),
        };
        Coverage {
            airspeed_m_per_s,
            airspeed_range_m_per_s: ends(&self.airspeed_m_per_s),
            radius_m,
            radius_range_m: self.served_radius_m.unwrap_or_else(|| ends(&self.radius_m)),
        }
    }

    /// The plant at `(airspeed, radius)`: bilinear between the four surrounding grid points, held
    /// at the grid's ends.
    #[must_use]
    pub fn plant_at(&self, airspeed_m_per_s: f64, radius_m: f64) -> PlantMatrices {
        let (i, s) = locate(&self.airspeed_m_per_s, airspeed_m_per_s);
        let (j, t) = locate(&self.radius_m, radius_m);
        let at = |i: usize, j: usize| {
            let i = i.min(self.airspeed_m_per_s.len() - 1);
            let j = j.min(self.radius_m.len() - 1);
            self.grid_model(i, j).plant()
        };
        let lo = at(i, j).lerp(&at(i, j + 1), t);
        let hi = at(i + 1, j).lerp(&at(i + 1, j + 1), t);
        lo.lerp(&hi, s)
    }

    /// The nearest grid point's model (the fallback; its inversion was checked at load).
    fn nearest(&self, airspeed_m_per_s: f64, radius_m: f64) -> &InversionModel {
        let nearest = |axis: &[f64], x: f64| {
            let (k, f) = locate(axis, x);
            if f > 0.5 {
                k + 1
            } else {
                k
            }
        };
        let i = nearest(&self.airspeed_m_per_s, airspeed_m_per_s);
        let j = nearest(&self.radius_m, radius_m);
        self.grid_model(i, j)
    }

    /// The inversion at `(airspeed, radius)` about the operating point `trim`.
    #[must_use]
    pub fn model_at(
        &self,
        airspeed_m_per_s: f64,
        radius_m: f64,
        trim: &OperatingPoint,
    ) -> InversionModel {
        let plant = self.plant_at(airspeed_m_per_s, radius_m);
        InversionModel::from_parts_unchecked(&plant, trim, String::new())
            .unwrap_or_else(|| self.nearest(airspeed_m_per_s, radius_m).with_trim(trim))
    }
}

#[cfg(test)]
mod tests {
    use super::locate;

    #[test]
    fn locate_holds_at_the_ends_and_interpolates_inside() {
        let axis = [0.0, 10.0, 30.0];
        assert_eq!(locate(&axis, -5.0), (0, 0.0));
        assert_eq!(locate(&axis, 0.0), (0, 0.0));
        assert_eq!(locate(&axis, 5.0), (0, 0.5));
        assert_eq!(locate(&axis, 10.0), (1, 0.0));
        assert_eq!(locate(&axis, 20.0), (1, 0.5));
        assert_eq!(locate(&axis, 30.0), (1, 1.0));
        assert_eq!(locate(&axis, 99.0), (1, 1.0));
        assert_eq!(locate(&[7.0], 3.0), (0, 0.0));
    }
}
