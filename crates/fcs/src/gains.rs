//! Every gain and constant of the control law, as tunable parameters. `Default` is the paper's
//! design (the tables of the specification's controller chapter).

use serde::{Deserialize, Serialize};

use crate::health::HealthLimits;
use crate::FcsError;

/// PID gains of an attitude axis (relative degree 2): nu = r'' + K_P e + K_D e' + K_I int e.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct PidGains {
    /// 1/s^2.
    pub kp: f64,
    /// 1/s.
    pub kd: f64,
    /// 1/s^3.
    pub ki: f64,
}

/// PI gains of a relative-degree-1 axis: nu = r' + K_P e + K_I int e.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct PiGains {
    /// 1/s.
    pub kp: f64,
    /// 1/s^2.
    pub ki: f64,
}

/// PII gains of the heave axis: K(s) = K_P + K_I/s + K_II/s^2.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct PiiGains {
    /// 1/s.
    pub kp: f64,
    /// 1/s^2.
    pub ki: f64,
    /// 1/s^3.
    pub kii: f64,
}

/// RPM governor: throttle = trim + K_P e + K_I int e + K_C (collective - trim collective).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct GovernorGains {
    /// %/(rad/s).
    pub kp_pct_per_rad_per_s: f64,
    /// %/rad.
    pub ki_pct_per_rad: f64,
    /// % throttle per % collective.
    pub kc: f64,
}

/// A second-order command filter r''= omega_n^2 (c - r) - 2 zeta omega_n r'.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct SecondOrderConstants {
    /// Natural frequency omega_n, rad/s (positive).
    pub omega_n_rad_per_s: f64,
    /// Damping ratio zeta (positive).
    pub zeta: f64,
}

/// Command-filter constants of every axis.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct FilterConstants {
    /// Roll-attitude filter (default omega_n 2.5 rad/s, zeta 0.8).
    pub roll: SecondOrderConstants,
    /// Pitch-attitude filter (as roll).
    pub pitch: SecondOrderConstants,
    /// Time constant of the first-order vertical-speed filter, s (default 2).
    pub heave_tau_s: f64,
    /// Time constant of the first-order yaw-rate filter, s (default 0.4).
    pub yaw_tau_s: f64,
    /// Outer loop, both ground speeds.
    pub ground_speed_tau_s: f64,
}

/// All gains and constants.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Gains {
    /// Roll-attitude PID (on the phi error, rad).
    pub roll: PidGains,
    /// Pitch-attitude PID (on the theta error, rad).
    pub pitch: PidGains,
    /// Heave PI on the V_Z error (m/s), used with [`HeaveCompensator::Pi`].
    pub heave_pi: PiGains,
    /// Heave PII on the V_Z error, used with [`HeaveCompensator::Pii`] (the paper's choice
    /// during morphing).
    pub heave_pii: PiiGains,
    /// Yaw-rate PI (on the r error, rad/s).
    pub yaw: PiGains,
    /// Heading hold K_psi (1/s): the yaw-rate reference gains `K_psi * wrap(psi_hold - psi)`
    /// while the pilot's yaw-rate command is zero. Zero gives the paper's pure PI on yaw rate.
    #[serde(default = "default_heading_gain")]
    pub yaw_heading_gain_per_s: f64,
    /// Outer loop on V_X and V_Y (the same gains on both).
    pub ground_speed: PiGains,
    /// RPM governor on the rotor-speed error.
    pub governor: GovernorGains,
    /// Command-filter constants of every axis.
    pub filters: FilterConstants,
    /// g in B_TRC = [[0 -g],[g 0]].
    pub gravity_m_per_s2: f64,
}

/// Default heading-hold gain (1/s). With the ideal inversion the yaw axis is
/// `s^3 + K_P s^2 + (K_I + K_P K_psi) s + K_I K_psi`; for the paper's K_P = 1, K_I = 6.25 it is
/// stable for K_psi < K_P K_I / (K_I - K_P^2) = 1.19 1/s. 0.5 1/s (a fifth of the yaw filter's
/// 1/0.4 s, 0.42 of the bound) puts the heading pole at -0.48 1/s (time constant 2.1 s) and
/// moves the rate poles from the pure PI's -0.50 +- 2.45j to -0.26 +- 2.54j (see
/// docs/controller.md).
pub const DEFAULT_HEADING_GAIN_PER_S: f64 = 0.5;

fn default_heading_gain() -> f64 {
    DEFAULT_HEADING_GAIN_PER_S
}

impl Default for Gains {
    fn default() -> Self {
        let attitude = PidGains {
            kp: 10.0,
            kd: 5.75,
            ki: 4.6875,
        };
        let second = SecondOrderConstants {
            omega_n_rad_per_s: 2.5,
            zeta: 0.8,
        };
        Self {
            roll: attitude,
            pitch: attitude,
            heave_pi: PiGains { kp: 1.0, ki: 0.25 },
            heave_pii: PiiGains {
                kp: 1.1,
                ki: 0.35,
                kii: 0.025,
            },
            yaw: PiGains { kp: 1.0, ki: 6.25 },
            yaw_heading_gain_per_s: DEFAULT_HEADING_GAIN_PER_S,
            ground_speed: PiGains { kp: 0.8, ki: 0.16 },
            governor: GovernorGains {
                kp_pct_per_rad_per_s: 3.0,
                ki_pct_per_rad: 5.0,
                kc: 1.2,
            },
            filters: FilterConstants {
                roll: second,
                pitch: second,
                heave_tau_s: 2.0,
                yaw_tau_s: 0.4,
                ground_speed_tau_s: 2.5,
            },
            gravity_m_per_s2: 9.80665,
        }
    }
}

fn positive(name: &'static str, value: f64) -> Result<(), FcsError> {
    if value.is_finite() && value > 0.0 {
        Ok(())
    } else {
        Err(FcsError::Parameter {
            name,
            value,
            reason: "must be positive and finite",
        })
    }
}

fn finite(name: &'static str, value: f64) -> Result<(), FcsError> {
    if value.is_finite() {
        Ok(())
    } else {
        Err(FcsError::Parameter {
            name,
            value,
            reason: "must be finite",
        })
    }
}

impl Gains {
    /// Checks that every constant is usable: filter constants and gravity positive, gains finite.
    ///
    /// # Errors
    /// [`FcsError::Parameter`] naming the first constant (by its FMU parameter name) that is not.
    pub fn validate(&self) -> Result<(), FcsError> {
        let f = &self.filters;
        positive("filters.roll.omega_n", f.roll.omega_n_rad_per_s)?;
        positive("filters.roll.zeta", f.roll.zeta)?;
        positive("filters.pitch.omega_n", f.pitch.omega_n_rad_per_s)?;
        positive("filters.pitch.zeta", f.pitch.zeta)?;
        positive("filters.heave.tau", f.heave_tau_s)?;
        positive("filters.yaw.tau", f.yaw_tau_s)?;
        positive("filters.groundSpeed.tau", f.ground_speed_tau_s)?;
        positive("gravity", self.gravity_m_per_s2)?;
        for (name, v) in [
            ("roll.kp", self.roll.kp),
            ("roll.kd", self.roll.kd),
            ("roll.ki", self.roll.ki),
            ("pitch.kp", self.pitch.kp),
            ("pitch.kd", self.pitch.kd),
            ("pitch.ki", self.pitch.ki),
            ("heave.pi.kp", self.heave_pi.kp),
            ("heave.pi.ki", self.heave_pi.ki),
            ("heave.pii.kp", self.heave_pii.kp),
            ("heave.pii.ki", self.heave_pii.ki),
            ("heave.pii.kii", self.heave_pii.kii),
            ("yaw.kp", self.yaw.kp),
            ("yaw.ki", self.yaw.ki),
            ("yaw.headingGain", self.yaw_heading_gain_per_s),
            ("groundSpeed.kp", self.ground_speed.kp),
            ("groundSpeed.ki", self.ground_speed.ki),
            ("governor.kp", self.governor.kp_pct_per_rad_per_s),
            ("governor.ki", self.governor.ki_pct_per_rad),
            ("governor.kc", self.governor.kc),
        ] {
            finite(name, v)?;
        }
        Ok(())
    }
}

/// The heave compensator: PI, or PII (the paper's choice during morphing).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum HeaveCompensator {
    /// PI on the V_Z error (FMU value 1).
    Pi,
    /// PII on the V_Z error (FMU value 2, the default).
    Pii,
}

impl TryFrom<i32> for HeaveCompensator {
    type Error = FcsError;
    /// 1 = PI, 2 = PII (the FMU's Integer parameter `heave.compensator`).
    fn try_from(v: i32) -> Result<Self, FcsError> {
        match v {
            1 => Ok(Self::Pi),
            2 => Ok(Self::Pii),
            other => Err(FcsError::HeaveCompensator(other)),
        }
    }
}

impl From<HeaveCompensator> for i32 {
    fn from(h: HeaveCompensator) -> i32 {
        match h {
            HeaveCompensator::Pi => 1,
            HeaveCompensator::Pii => 2,
        }
    }
}

/// Structural options and references.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Options {
    /// The heave compensator (structural: kept by [`crate::Controller::set_tuning`]).
    pub heave: HeaveCompensator,
    /// true: the outer loop (TRC / position hold) makes the roll and pitch commands from the
    /// ground-speed commands; false: the pilot's attitude commands go to the inner loop.
    pub outer_loop: bool,
    /// Conditional integration while a stick or the throttle is at its limit.
    pub anti_windup: bool,
    /// Rotor-speed reference of the governor (UH-60A nominal 27.0 rad/s, 258 rpm).
    pub omega_ref_rad_per_s: f64,
    /// Lower limit of every stick and the throttle, % (default 0).
    pub stick_min_pct: f64,
    /// Upper limit of every stick and the throttle, % (default 100; above `stick_min_pct`).
    pub stick_max_pct: f64,
    /// Bounds of the health output.
    pub health: HealthLimits,
}

impl Default for Options {
    fn default() -> Self {
        Self {
            heave: HeaveCompensator::Pii,
            outer_loop: true,
            anti_windup: true,
            omega_ref_rad_per_s: 27.0,
            stick_min_pct: 0.0,
            stick_max_pct: 100.0,
            health: HealthLimits::default(),
        }
    }
}

impl Options {
    /// Checks the options: rotor-speed reference positive, stick limits finite and ordered,
    /// health bounds positive.
    ///
    /// # Errors
    /// [`FcsError::Parameter`] naming the first option (by its FMU parameter name) that is not
    /// usable.
    pub fn validate(&self) -> Result<(), FcsError> {
        positive("governor.omegaRef", self.omega_ref_rad_per_s)?;
        finite("limits.stickMin", self.stick_min_pct)?;
        finite("limits.stickMax", self.stick_max_pct)?;
        self.health.validate()?;
        if self.stick_max_pct <= self.stick_min_pct {
            return Err(FcsError::Parameter {
                name: "limits.stickMax",
                value: self.stick_max_pct,
                reason: "must be above limits.stickMin",
            });
        }
        Ok(())
    }
}
