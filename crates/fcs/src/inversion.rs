//! The inner-loop inversion model, precomputed once from the 8-state reduced linear model.
//!
//! State order (canonical, whatever the file's order): `x_r = [u v w p q r phi theta]`
//! (m/s, rad/s, rad), controls `u1r = [lat long coll ped]` (%), `u2 = R_span` (m).
//! Controlled variables and relative degrees: phi (k = 2), theta (k = 2), w (k = 1, the body
//! axis image of V_Z), r (k = 1). Row i of the control matrix is `C_i A^(k_i - 1) B1r`, of the
//! free response `C_i A^(k_i) x`, of the morphing feed-forward `C_i A^(k_i - 1) B2r`. The law
//! `du1 = M^-1 (nu - N dx - F du2)` is evaluated as `M^-1 nu - (M^-1 N) dx - (M^-1 F) du2` with
//! the products formed here, so a step is three small matrix-vector products.

use controls::Axis;
use lti::LinearModel;
use nalgebra::{Matrix2, Matrix4, SMatrix, SVector, Vector2, Vector4};

use crate::FcsError;

/// Number of reduced states.
const N: usize = controls::body::REDUCED_LEN;
/// A vector over the reduced states (canonical order, [`STATE_NAMES`]).
pub type Vector8 = SVector<f64, N>;
/// A matrix over the reduced states (e.g. the plant's `A`).
pub type Matrix8 = SMatrix<f64, N, N>;
/// One row per controlled axis (roll, pitch, heave, yaw) over the reduced states.
pub type Matrix4x8 = SMatrix<f64, 4, N>;

/// Canonical state names, in order: the first states of the vehicle's rigid-body block
/// ([`controls::body::REDUCED_NAMES`]), as the vehicle's linear model names them.
pub const STATE_NAMES: [&str; controls::body::REDUCED_LEN] = controls::body::REDUCED_NAMES;
/// Index of each state in the canonical order: those of the vehicle's rigid-body block
/// ([`controls::body`]), whose first [`controls::body::REDUCED_LEN`] states the reduced model
/// keeps in the same order.
pub mod idx {
    pub use controls::body::{P, PHI, Q, R, THETA, U, V, W};
}

/// Accepted names of each control input (the vehicle's names first), in u1r order.
const CONTROL_NAMES: [&[&str]; 4] = [
    &["delta_lat", "stick.lateral", "lat"],
    &["delta_long", "stick.longitudinal", "long"],
    &["delta_coll", "stick.collective", "coll"],
    &["delta_ped", "pedal", "ped"],
];

/// Name of the input group holding the pilot controls (u1) and the rotor radius (u2).
pub const CONTROLS_GROUP: &str = "controls";
/// Name of the input group holding the rotor radius R_span (u2, m): exactly one input.
pub const RADIUS_GROUP: &str = "radius";

/// Body velocity in the heading frame (x along the heading, y right, z down) for attitude
/// `phi`, `theta`: `V_h = R_y(theta) R_x(phi) v_body`. Returns `(V_X, V_Y, V_Z up)`.
#[must_use]
pub fn heading_frame_velocity(u: f64, v: f64, w: f64, phi: f64, theta: f64) -> (f64, f64, f64) {
    let (sp, cp) = phi.sin_cos();
    let (st, ct) = theta.sin_cos();
    let vx = ct * u + st * sp * v + st * cp * w;
    let vy = cp * v - sp * w;
    let vz_down = -st * u + ct * sp * v + ct * cp * w;
    (vx, vy, -vz_down)
}

/// Smallest reciprocal condition number of the control matrix `M` accepted for an inversion.
pub const MIN_RCOND: f64 = 1e-12;

/// The reduced plant's matrices in the canonical order: `x_r' = A dx + B1 du1r + B2 du2`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PlantMatrices {
    /// `A`: state derivatives per state increment (canonical order).
    pub a: Matrix8,
    /// `B1`: state derivatives per flight-control increment (lat, long, coll, ped), per %.
    pub b1: SMatrix<f64, 8, 4>,
    /// `B2`: state derivatives per rotor-radius increment, per m.
    pub b2: Vector8,
}

/// The state an axis controls and whether its relative degree is 2: phi, theta (k = 2),
/// w (the body-axis image of V_Z), r (k = 1).
const fn controlled_state(axis: Axis) -> (usize, bool) {
    match axis {
        Axis::Roll => (idx::PHI, true),
        Axis::Pitch => (idx::THETA, true),
        Axis::Heave => (idx::W, false),
        Axis::Yaw => (idx::R, false),
    }
}

impl PlantMatrices {
    fn is_finite(&self) -> bool {
        self.a
            .iter()
            .chain(self.b1.iter())
            .chain(self.b2.iter())
            .all(|v| v.is_finite())
    }

    /// `M`: rows `C_i A^(k_i - 1) B1r`.
    #[must_use]
    pub fn control_matrix(&self) -> Matrix4<f64> {
        let ab1 = self.a * self.b1;
        let mut m = Matrix4::<f64>::zeros();
        for axis in Axis::ALL {
            let (i, k2) = controlled_state(axis);
            m.set_row(axis.index(), &if k2 { ab1.row(i) } else { self.b1.row(i) });
        }
        m
    }

    /// `N`: rows `C_i A^(k_i)`.
    fn free_response_matrix(&self) -> Matrix4x8 {
        let a2 = self.a * self.a;
        let mut n = Matrix4x8::zeros();
        for axis in Axis::ALL {
            let (i, k2) = controlled_state(axis);
            n.set_row(axis.index(), &if k2 { a2.row(i) } else { self.a.row(i) });
        }
        n
    }

    /// `F`: `C_i A^(k_i - 1) B2r`.
    fn feed_forward_vector(&self) -> Vector4<f64> {
        let ab2 = self.a * self.b2;
        Vector4::from_fn(|row, _| {
            let (i, k2) = controlled_state(Axis::ALL[row]);
            if k2 {
                ab2[i]
            } else {
                self.b2[i]
            }
        })
    }

    /// `(1 - s) self + s other`, entry by entry.
    #[must_use]
    pub fn lerp(&self, other: &Self, s: f64) -> Self {
        Self {
            a: self.a * (1.0 - s) + other.a * s,
            b1: self.b1 * (1.0 - s) + other.b1 * s,
            b2: self.b2 * (1.0 - s) + other.b2 * s,
        }
    }
}

/// Where the increments are taken from: trim state (canonical order), radius and controls.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct OperatingPoint {
    /// Trim state `[u v w p q r phi theta]` (m/s, rad/s, rad).
    pub x_trim: Vector8,
    /// Trim rotor radius R_span, m.
    pub radius_trim_m: f64,
    /// Trim flight controls (lat, long, coll, ped), %.
    pub controls_trim_pct: Vector4<f64>,
}

impl OperatingPoint {
    fn is_finite(&self) -> bool {
        self.x_trim
            .iter()
            .chain(self.controls_trim_pct.iter())
            .all(|v| v.is_finite())
            && self.radius_trim_m.is_finite()
    }

    /// Trim ground speeds in the heading frame (V_Z positive up).
    #[must_use]
    pub fn ground_speeds_m_per_s(&self) -> (f64, f64, f64) {
        use idx::*;
        let x = &self.x_trim;
        heading_frame_velocity(x[U], x[V], x[W], x[PHI], x[THETA])
    }
}

/// The precomputed inversion and everything else the law needs from the model.
#[derive(Debug, Clone, PartialEq)]
pub struct InversionModel {
    /// The plant's `A` (see [`PlantMatrices::a`]).
    pub a: Matrix8,
    /// The plant's `B1`, per % of each flight control.
    pub b1: SMatrix<f64, 8, 4>,
    /// The plant's `B2`, per m of rotor radius.
    pub b2: Vector8,
    /// `M^-1`: flight-control increments (%) per pseudo-command (rows lat, long, coll, ped;
    /// columns roll, pitch, heave, yaw).
    pub m_inv: Matrix4<f64>,
    /// `M^-1 N`: flight-control increments per state increment (the free-response cancellation).
    pub m_inv_n: Matrix4x8,
    /// `M^-1 F`: flight-control increments per m of radius increment (the morphing
    /// feed-forward).
    pub m_inv_f: Vector4<f64>,
    /// Rows `C_i A` of phi and theta: the model's prediction of phi' and theta' (valid as the
    /// attitudes have relative degree 2, `C_i B1r = 0`).
    pub attitude_rate_rows: SMatrix<f64, 2, 8>,
    /// `[[X_u X_v],[Y_u Y_v]]`.
    pub a_trc: Matrix2<f64>,
    /// Trim state (canonical order): m/s, rad/s, rad.
    pub x_trim: Vector8,
    /// Trim rotor radius R_span, m.
    pub radius_trim_m: f64,
    /// Trim flight controls (lat, long, coll, ped), %.
    pub controls_trim_pct: Vector4<f64>,
    /// Trim ground speeds in the heading frame (V_Z positive up).
    pub ground_speed_trim_m_per_s: (f64, f64, f64),
    /// The model's operating-point description (for logs; empty for a re-trimmed or
    /// interpolated model).
    pub description: String,
}

fn content(msg: String) -> FcsError {
    FcsError::ModelContent(msg)
}

impl InversionModel {
    /// Reads a model JSON (the `lti::LinearModel` format) and precomputes the inversion.
    ///
    /// # Errors
    /// [`FcsError::Model`] if the text is not a valid linear model, else as
    /// [`InversionModel::from_linear_model`].
    pub fn from_json(text: &str) -> Result<Self, FcsError> {
        Self::from_linear_model(&LinearModel::from_json(text)?)
    }

    /// Precomputes the inversion from the 8-state reduced model (states in any order, found by
    /// name; controls by the names of [`CONTROLS_GROUP`], or by position when it has four).
    ///
    /// # Errors
    /// [`FcsError::Model`] if the model is not consistent or lacks a state or input group;
    /// [`FcsError::ModelContent`] if it has other than 8 states, a control is missing, the radius
    /// group has other than one input, or the operating point has no state trim; then as
    /// [`InversionModel::from_parts`].
    pub fn from_linear_model(model: &LinearModel) -> Result<Self, FcsError> {
        model.validate()?;
        if model.n_states() != 8 {
            return Err(content(format!(
                "expected the 8-state reduced model [u v w p q r phi theta], found {} states",
                model.n_states()
            )));
        }
        let map: Vec<usize> = STATE_NAMES
            .iter()
            .map(|n| model.state_index(n))
            .collect::<Result<_, _>>()?;
        let controls = model.input_group(CONTROLS_GROUP)?;
        let cols: Vec<usize> = CONTROL_NAMES
            .iter()
            .enumerate()
            .map(|(k, names)| {
                controls
                    .inputs
                    .iter()
                    .position(|s| names.contains(&s.name.as_str()))
                    .or(if controls.inputs.len() == 4 {
                        Some(k)
                    } else {
                        None
                    })
                    .ok_or_else(|| {
                        content(format!(
                            "input group '{CONTROLS_GROUP}' has no input named {}",
                            names.join(" or ")
                        ))
                    })
            })
            .collect::<Result<_, _>>()?;
        let radius = model.input_group(RADIUS_GROUP)?;
        if radius.inputs.len() != 1 {
            return Err(content(format!(
                "input group '{RADIUS_GROUP}' must hold exactly one input (R_span), found {}",
                radius.inputs.len()
            )));
        }

        let plant = PlantMatrices {
            a: Matrix8::from_fn(|i, j| model.a[(map[i], map[j])]),
            b1: SMatrix::<f64, 8, 4>::from_fn(|i, j| controls.b[(map[i], cols[j])]),
            b2: Vector8::from_fn(|i, _| radius.b[(map[i], 0)]),
        };
        let op = &model.operating_point;
        if op.state_trim.len() != 8 {
            return Err(content(
                "the operating point has no state trim (u, w, theta ... at trim are needed)".into(),
            ));
        }
        let trim = OperatingPoint {
            x_trim: Vector8::from_fn(|i, _| op.state_trim[map[i]]),
            radius_trim_m: radius.trim[0],
            controls_trim_pct: Vector4::from_fn(|j, _| controls.trim[cols[j]]),
        };
        Self::from_parts(&plant, &trim, op.description.clone())
    }

    /// The inversion of `plant` about the operating point `trim`. Refuses non-finite numbers and
    /// a singular control matrix (reciprocal condition at or below 1e-12).
    ///
    /// # Errors
    /// [`FcsError::ModelContent`] for non-finite numbers in `plant` or `trim`;
    /// [`FcsError::SingularInversion`] when the control matrix is singular or too badly
    /// conditioned.
    pub fn from_parts(
        plant: &PlantMatrices,
        trim: &OperatingPoint,
        description: String,
    ) -> Result<Self, FcsError> {
        if !(plant.is_finite() && trim.is_finite()) {
            return Err(content("the model holds non-finite numbers".into()));
        }
        let m = plant.control_matrix();
        let sv = m.singular_values();
        let rcond = sv.min() / sv.max();
        // NaN (a non-finite matrix) also fails this test.
        if rcond.is_nan() || rcond <= MIN_RCOND {
            return Err(FcsError::SingularInversion { rcond });
        }
        Self::invert(plant, m, trim, description).ok_or(FcsError::SingularInversion { rcond })
    }

    /// As [`InversionModel::from_parts`] without the conditioning check (for models interpolated
    /// between checked grid points; `None` when the control matrix cannot be inverted).
    #[must_use]
    pub fn from_parts_unchecked(
        plant: &PlantMatrices,
        trim: &OperatingPoint,
        description: String,
    ) -> Option<Self> {
        Self::invert(plant, plant.control_matrix(), trim, description)
    }

    fn invert(
        plant: &PlantMatrices,
        m: Matrix4<f64>,
        trim: &OperatingPoint,
        description: String,
    ) -> Option<Self> {
        use idx::*;
        let PlantMatrices { a, b1, b2 } = *plant;
        let m_inv = m.try_inverse()?;
        let n = plant.free_response_matrix();
        let f = plant.feed_forward_vector();
        let mut attitude_rate_rows = SMatrix::<f64, 2, 8>::zeros();
        attitude_rate_rows.set_row(0, &a.row(PHI));
        attitude_rate_rows.set_row(1, &a.row(THETA));
        let a_trc = Matrix2::new(a[(U, U)], a[(U, V)], a[(V, U)], a[(V, V)]);
        Some(Self {
            a,
            b1,
            b2,
            m_inv,
            m_inv_n: m_inv * n,
            m_inv_f: m_inv * f,
            attitude_rate_rows,
            a_trc,
            x_trim: trim.x_trim,
            radius_trim_m: trim.radius_trim_m,
            controls_trim_pct: trim.controls_trim_pct,
            ground_speed_trim_m_per_s: trim.ground_speeds_m_per_s(),
            description,
        })
    }

    /// This model's inversion about another operating point.
    #[must_use]
    pub fn with_trim(&self, trim: &OperatingPoint) -> Self {
        Self {
            x_trim: trim.x_trim,
            radius_trim_m: trim.radius_trim_m,
            controls_trim_pct: trim.controls_trim_pct,
            ground_speed_trim_m_per_s: trim.ground_speeds_m_per_s(),
            description: String::new(),
            ..self.clone()
        }
    }

    /// The plant matrices of this model.
    #[must_use]
    pub fn plant(&self) -> PlantMatrices {
        PlantMatrices {
            a: self.a,
            b1: self.b1,
            b2: self.b2,
        }
    }

    /// The operating point of this model.
    #[must_use]
    pub fn trim(&self) -> OperatingPoint {
        OperatingPoint {
            x_trim: self.x_trim,
            radius_trim_m: self.radius_trim_m,
            controls_trim_pct: self.controls_trim_pct,
        }
    }

    /// `du1 = M^-1 (nu - N dx - F du2)`, with `nu = [nu_phi, nu_theta, nu_w, nu_r]`.
    #[must_use]
    pub fn controls(&self, nu: &Vector4<f64>, dx: &Vector8, du2_m: f64) -> Vector4<f64> {
        self.m_inv * nu - self.m_inv_n * dx - self.m_inv_f * du2_m
    }

    /// Column `axis` of `M^-1`: the flight-stick increments (lateral, longitudinal, collective,
    /// pedal) per unit pseudo-command of that axis.
    #[must_use]
    pub fn stick_sensitivity(&self, axis: Axis) -> Vector4<f64> {
        self.m_inv.column(axis.index()).into_owned()
    }

    /// The model's `[phi', theta']` for the state perturbation `dx`.
    #[must_use]
    pub fn attitude_rates(&self, dx: &Vector8) -> Vector2<f64> {
        self.attitude_rate_rows * dx
    }
}
