//! What is asked of the trim and what it answers: the flight condition, the trimmed point, the
//! errors.

use serde::{Deserialize, Serialize};

use super::limit::{self, TrimLimit};
use super::model::{FlightState, Inputs, Observed};
use crate::units::{DEG_TO_RAD, KT_TO_M_PER_S, LB_TO_KG, M_TO_FT};

/// How the lateral degree of freedom is fixed.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub enum LateralConstraint {
    /// Sideslip given; the bank angle phi is an unknown.
    Sideslip {
        /// The sideslip angle, rad (positive: air from the right, `v = V sin beta`).
        sideslip_rad: f64,
    },
    /// Bank angle zero; the sideslip is an unknown (below `min_airspeed_for_zero_bank_m_per_s`
    /// sideslip is meaningless and the trim uses zero sideslip instead, saying so).
    ZeroBank,
}

/// A steady flight condition to trim for. The vehicle configuration (gross weight, CG) is
/// the model's: build the model from the configuration wanted.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct TrimRequest {
    /// True airspeed along the flight path, m/s.
    pub airspeed_m_per_s: f64,
    /// Climb angle of the air-relative velocity, rad (positive up).
    pub flight_path_angle_rad: f64,
    /// How the lateral degree of freedom is fixed (given sideslip, or zero bank).
    pub lateral: LateralConstraint,
    /// Heading psi of the trim point, rad (from north towards east).
    pub heading_rad: f64,
    /// Steady turn rate (Euler psi_dot), rad/s; 0 for straight flight.
    pub turn_rate_rad_per_s: f64,
    /// Altitude of the trim point, m (the NED origin; ISA is evaluated there).
    pub altitude_m: f64,
    /// ISA temperature offset, K.
    pub temperature_offset_k: f64,
    /// Main-rotor radius R_span of the trim point, m (must be positive; the vehicle clamps it
    /// to its span range).
    pub radius_m: f64,
}

impl TrimRequest {
    /// Straight and level flight at zero sideslip, heading north, ISA: airspeed in m/s,
    /// altitude in m, rotor radius in m.
    pub fn level(airspeed_m_per_s: f64, altitude_m: f64, radius_m: f64) -> Self {
        Self {
            airspeed_m_per_s,
            flight_path_angle_rad: 0.0,
            lateral: LateralConstraint::Sideslip { sideslip_rad: 0.0 },
            heading_rad: 0.0,
            turn_rate_rad_per_s: 0.0,
            altitude_m,
            temperature_offset_k: 0.0,
            radius_m,
        }
    }
}

impl TrimRequest {
    /// The condition in display units, e.g. "80 kt, 16,000 lb, 200 ft, ISA +0 K, R 22.8 ft"
    /// (climb, sideslip or zero bank and turn rate when not zero).
    pub fn describe(&self, gross_weight_kg: Option<f64>) -> String {
        let mut s = format!("{:.1} kt", self.airspeed_m_per_s / KT_TO_M_PER_S);
        if let Some(kg) = gross_weight_kg {
            s.push_str(&format!(", {} lb", thousands(kg / LB_TO_KG)));
        }
        s.push_str(&format!(
            ", {} ft, ISA {:+.0} K, R {:.1} ft",
            thousands(self.altitude_m * M_TO_FT),
            self.temperature_offset_k,
            self.radius_m * M_TO_FT
        ));
        let deg = |rad: f64| rad / DEG_TO_RAD;
        if self.flight_path_angle_rad != 0.0 {
            s.push_str(&format!(
                ", climb {:.1} deg",
                deg(self.flight_path_angle_rad)
            ));
        }
        match self.lateral {
            LateralConstraint::ZeroBank => s.push_str(", zero bank"),
            LateralConstraint::Sideslip { sideslip_rad } if sideslip_rad != 0.0 => {
                s.push_str(&format!(", sideslip {:.1} deg", deg(sideslip_rad)));
            }
            LateralConstraint::Sideslip { .. } => {}
        }
        if self.turn_rate_rad_per_s != 0.0 {
            s.push_str(&format!(
                ", turn {:.1} deg/s",
                deg(self.turn_rate_rad_per_s)
            ));
        }
        s
    }
}

/// An integer with thousands separators ("16,000").
fn thousands(x: f64) -> String {
    let n = x.round();
    let digits = format!("{:.0}", n.abs());
    let mut out = String::new();
    for (i, c) in digits.chars().enumerate() {
        if i > 0 && (digits.len() - i) % 3 == 0 {
            out.push(',');
        }
        out.push(c);
    }
    if n < 0.0 {
        format!("-{out}")
    } else {
        out
    }
}

/// A trimmed (or failed) flight condition.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct TrimResult {
    /// The condition asked for.
    pub request: TrimRequest,
    /// Sticks and throttle at trim, %, with the radius.
    pub inputs: Inputs,
    /// Bank angle phi at trim, rad (positive right wing down; 0 for a zero-bank trim).
    pub phi_rad: f64,
    /// Pitch attitude theta at trim, rad (positive nose up).
    pub theta_rad: f64,
    /// Sideslip at trim, rad (the requested one, or the unknown of a zero-bank trim).
    pub sideslip_rad: f64,
    /// The full state with the rotor on its periodic orbit at psi = 0.
    pub state: FlightState,
    /// Revolution-averaged [u_dot v_dot w_dot (m/s^2), p_dot q_dot r_dot (rad/s^2),
    /// Omega_dot (rad/s^2), chi_f_dot, Q_e_dot (per s)].
    pub residual: [f64; 9],
    /// Revolution averages of the observed quantities.
    pub observed: Observed,
    /// Newton iterations taken, continuation included.
    pub iterations: usize,
    /// Rotor revolutions of the last periodic solution and its defect.
    pub rotor_revolutions: usize,
    /// Change of the rotor state over the last revolution of that solution (see
    /// [`crate::trim::periodic::Orbit::defect`]).
    pub rotor_defect: f64,
    /// True when the body accelerations and the engine rates are within tolerance and the
    /// rotor is periodic (then `limits` is empty).
    pub converged: bool,
    /// What stops the trim where it did not converge (empty when it converged).
    #[serde(default)]
    pub limits: Vec<TrimLimit>,
    /// The model's gross weight, kg, if it says (for the account of the condition).
    #[serde(default)]
    pub gross_weight_kg: Option<f64>,
    /// Notes (how the trim was reached, a zero-bank request in hover) and the limits, one line.
    pub message: String,
}

/// Errors of the trim. A failure to converge is reported in the result; `ensure_converged`
/// turns it into [`TrimError::NoTrim`].
#[derive(Debug, thiserror::Error)]
pub enum TrimError {
    /// The request cannot be trimmed for: airspeed negative or not finite, radius not positive,
    /// no angle of attack giving the flight-path angle at an iterate's attitude, or no trim pass
    /// allowed (`TrimOptions::max_passes` zero); the text says which.
    #[error("invalid trim request: {0}")]
    InvalidRequest(String),
    /// No trim at the condition, and why.
    #[error("no trim at {condition}: {}", limit::describe(limits))]
    NoTrim {
        /// The requested condition in display units (kt, lb, ft).
        condition: String,
        /// What stops the trim there.
        limits: Vec<TrimLimit>,
    },
}

impl TrimResult {
    /// The trimmed state in the vehicle's own type (rotor on its periodic orbit at psi = 0).
    pub fn vehicle_state(&self) -> crate::vehicle::VehicleState {
        self.state.to_vehicle_state()
    }

    /// The trim controls in the vehicle's own type (radius rate zero).
    pub fn vehicle_controls(&self) -> crate::vehicle::Controls {
        self.inputs.to_controls()
    }

    /// The result, or the reason it is not a trim.
    ///
    /// # Errors
    /// [`TrimError::NoTrim`] with the condition and the limits when the trim did not converge.
    pub fn ensure_converged(&self) -> Result<&Self, TrimError> {
        if self.converged {
            Ok(self)
        } else {
            Err(TrimError::NoTrim {
                condition: self.request.describe(self.gross_weight_kg),
                limits: self.limits.clone(),
            })
        }
    }
}
