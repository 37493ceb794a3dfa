//! What trim and linearisation need from a flight model, in flat form so that the algorithms
//! do not depend on how the vehicle assembles its components. The vehicle implements
//! [`FlightModel`] by converting to and from its own state and control types.

use serde::{Deserialize, Serialize};

use crate::rotor::RotorState;
use crate::Sticks;
use crate::Vec3;

/// Rigid-body state layout: body-axis velocities (m/s), rates (rad/s), Euler 3-2-1 angles
/// (rad), flat-earth position north / east / down (m).
pub const BODY_NAMES: [&str; 12] = [
    "u", "v", "w", "p", "q", "r", "phi", "theta", "psi", "x_north", "y_east", "z_down",
];
pub const U: usize = 0;
pub const V: usize = 1;
pub const W: usize = 2;
pub const P: usize = 3;
pub const Q: usize = 4;
pub const R: usize = 5;
pub const PHI: usize = 6;
pub const THETA: usize = 7;
pub const PSI: usize = 8;
pub const NORTH: usize = 9;
pub const EAST: usize = 10;
pub const DOWN: usize = 11;

/// Engine state layout: rotor speed Omega (rad/s), fuel flow chi_f, engine torque Q_e (N m).
pub const ENGINE_NAMES: [&str; 3] = ["omega", "chi_f", "q_e"];
pub const OMEGA: usize = 0;

/// The full vehicle state in flat form.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct FlightState {
    pub body: [f64; 12],
    pub rotor: RotorState,
    pub engine: [f64; 3],
}

/// Travel of every pilot control (sticks, pedals, throttle), % from stop to stop.
pub const CONTROL_TRAVEL_PCT: (f64, f64) = (0.0, 100.0);

/// Pilot controls (percent of travel) and the morphing input.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Inputs {
    #[serde(flatten)]
    pub sticks: Sticks,
    pub radius_m: f64,
}

/// Atmosphere of the trim point.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct Atmosphere {
    pub altitude_m: f64,
    pub temperature_offset_k: f64,
}

/// Accelerations the rotor takes as inputs: the body's (hub-motion terms of the flap
/// equations) and the rotor-speed rate (blade inertial loads, Pitt-Peters scale rate
/// `Omega_dot / Omega`). The trim holds them at their steady values; the linearisation
/// perturbs them and closes the loop with the values the evaluation implies.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct HubAcceleration {
    pub omega_dot_body_rad_per_s2: Vec3,
    pub specific_force_body_m_per_s2: Vec3,
    /// Rotor-speed rate, rad/s^2 (the state derivative `Omega_dot` of the same evaluation
    /// once the loop is closed).
    pub rotor_omega_dot_rad_per_s2: f64,
}

/// Quantities reported with a trim point (averaged over a revolution).
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct Observed {
    pub theta0_rad: f64,
    pub theta1s_rad: f64,
    pub theta1c_rad: f64,
    pub theta0_tr_rad: f64,
    pub thrust_n: f64,
    pub torque_nm: f64,
    pub power_induced_w: f64,
    pub power_profile_w: f64,
    pub power_total_w: f64,
    pub tail_thrust_n: f64,
    pub tail_power_w: f64,
    /// Shaft power the drive train demands (main + tail rotor + accessories), W.
    pub load_power_w: f64,
    /// The body accelerations this evaluation implies, in the form the model takes them back
    /// as [`HubAcceleration`]: angular acceleration (rad/s^2) and specific force at the CG
    /// (m/s^2), body axes. Linearisation closes this loop (see `crate::linearize`), with the
    /// rotor-speed rate taken from the state derivative (`engine[OMEGA]`).
    pub omega_dot_body_rad_per_s2: [f64; 3],
    pub specific_force_body_m_per_s2: [f64; 3],
    /// True if the model clamped the radius input at any sample.
    pub radius_clamped: bool,
    /// True if a blade was on a flap stop at any sample.
    #[serde(default)]
    pub flap_stop_hit: bool,
}

impl Observed {
    /// Adds `w * o` (the flags are or-ed).
    pub fn accumulate(&mut self, o: &Observed, w: f64) {
        self.theta0_rad += w * o.theta0_rad;
        self.theta1s_rad += w * o.theta1s_rad;
        self.theta1c_rad += w * o.theta1c_rad;
        self.theta0_tr_rad += w * o.theta0_tr_rad;
        self.thrust_n += w * o.thrust_n;
        self.torque_nm += w * o.torque_nm;
        self.power_induced_w += w * o.power_induced_w;
        self.power_profile_w += w * o.power_profile_w;
        self.power_total_w += w * o.power_total_w;
        self.tail_thrust_n += w * o.tail_thrust_n;
        self.tail_power_w += w * o.tail_power_w;
        self.load_power_w += w * o.load_power_w;
        for i in 0..3 {
            self.omega_dot_body_rad_per_s2[i] += w * o.omega_dot_body_rad_per_s2[i];
            self.specific_force_body_m_per_s2[i] += w * o.specific_force_body_m_per_s2[i];
        }
        self.radius_clamped |= o.radius_clamped;
        self.flap_stop_hit |= o.flap_stop_hit;
    }
}

/// A flight model that can be trimmed and linearised.
pub trait FlightModel {
    /// dx/dt and the observed quantities at (x, u); pure.
    fn derivatives(
        &self,
        x: &FlightState,
        u: &Inputs,
        atmosphere: &Atmosphere,
        acceleration: &HubAcceleration,
    ) -> (FlightState, Observed);

    /// Rotor speed at which the vehicle is trimmed, rad/s.
    fn nominal_rotor_speed_rad_per_s(&self) -> f64;

    /// Starting guess of the engine states (at nominal rotor speed) and the throttle, %.
    fn engine_guess(&self) -> ([f64; 3], f64);

    /// Engine states and throttle (%) expected at rotor speed `omega` delivering
    /// `load_power_w`: the start of the engine-equilibrium iteration.
    fn engine_for_load(&self, omega_rad_per_s: f64, load_power_w: f64) -> ([f64; 3], f64) {
        let _ = (omega_rad_per_s, load_power_w);
        self.engine_guess()
    }

    /// Shaft power the engines give at full throttle in this atmosphere, W (`None`: the model
    /// does not say; the trim then reports a power limit without the number).
    fn power_available_w(&self, atmosphere: &Atmosphere) -> Option<f64> {
        let _ = atmosphere;
        None
    }

    /// Gravitational acceleration the model uses, m/s^2.
    fn gravity_m_per_s2(&self) -> f64 {
        crate::units::G0_M_PER_S2
    }

    /// Scalar descriptions of the configuration for the operating point (SI keys).
    fn describe(&self) -> Vec<(String, f64)> {
        Vec::new()
    }
}
