//! What trim and linearisation need from a flight model, in flat form so that the algorithms
//! do not depend on how the vehicle assembles its components. The vehicle implements
//! [`FlightModel`] by converting to and from its own state and control types.

use serde::{Deserialize, Serialize};

use crate::rotor::RotorState;
use crate::Sticks;
use crate::Vec3;

use crate::state::body::LEN as BODY_LEN;
/// The rigid-body layout of [`FlightState::body`] (body-axis velocities m/s, rates rad/s, Euler
/// 3-2-1 angles rad, flat-earth position north / east / down m), declared in [`crate::state`].
pub use crate::state::body::{
    DOWN, EAST, NAMES as BODY_NAMES, NORTH, P, PHI, PSI, Q, R, THETA, U, V, W,
};
/// The engine layout of [`FlightState::engine`] (rotor speed Omega rad/s, fuel flow chi_f kg/s,
/// engine torque Q_e N m), declared in [`crate::state`].
pub use crate::state::engine::{
    ENGINE_TORQUE, FUEL_FLOW, LEN as ENGINE_LEN, NAMES as ENGINE_NAMES, OMEGA,
};

/// The full vehicle state in flat form.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct FlightState {
    /// Rigid-body states in the order of [`BODY_NAMES`] (indices [`U`] ... [`DOWN`]).
    pub body: [f64; BODY_LEN],
    /// Main-rotor states: azimuth, individual blade flap angles and rates, Pitt-Peters inflow.
    pub rotor: RotorState,
    /// Engine states in the order of [`ENGINE_NAMES`]: Omega (rad/s), fuel flow chi_f (kg/s),
    /// engine torque Q_e referred to the main rotor (N m).
    pub engine: [f64; ENGINE_LEN],
}

/// Travel of every pilot control (sticks, pedals, throttle), % from stop to stop.
pub const CONTROL_TRAVEL_PCT: (f64, f64) = (0.0, 100.0);

/// Pilot controls (percent of travel) and the morphing input.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Inputs {
    /// Stick positions and throttle, % of travel (directions in `crate::mixer`).
    #[serde(flatten)]
    pub sticks: Sticks,
    /// Main-rotor radius R_span, m (held: the trim is steady, its rate is zero).
    pub radius_m: f64,
}

/// Atmosphere of the trim point.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct Atmosphere {
    /// Altitude of the NED origin, m; ISA is evaluated at this altitude less `down`.
    pub altitude_m: f64,
    /// ISA temperature offset, K.
    pub temperature_offset_k: f64,
}

/// Accelerations the rotor takes as inputs: the body's (hub-motion terms of the flap
/// equations) and the rotor-speed rate (blade inertial loads, Pitt-Peters scale rate
/// `Omega_dot / Omega`). The trim holds them at their steady values; the linearisation
/// perturbs them and closes the loop with the values the evaluation implies.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct HubAcceleration {
    /// Body angular acceleration (dp/dt, dq/dt, dr/dt), body axes, rad/s^2 (zero in trim).
    pub omega_dot_body_rad_per_s2: Vec3,
    /// Specific force (non-gravitational force over mass) at the CG, body axes, m/s^2 (the force
    /// balancing gravity in trim).
    pub specific_force_body_m_per_s2: Vec3,
    /// Rotor-speed rate, rad/s^2 (the state derivative `Omega_dot` of the same evaluation
    /// once the loop is closed).
    pub rotor_omega_dot_rad_per_s2: f64,
}

/// Quantities reported with a trim point (averaged over a revolution).
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct Observed {
    /// Main-rotor collective pitch theta0, rad.
    pub theta0_rad: f64,
    /// Main-rotor longitudinal cyclic theta1s (sin psi_b coefficient), rad.
    pub theta1s_rad: f64,
    /// Main-rotor lateral cyclic theta1c (cos psi_b coefficient), rad.
    pub theta1c_rad: f64,
    /// Tail-rotor collective from the mixer (before its bias and delta3), rad.
    pub theta0_tr_rad: f64,
    /// Main-rotor thrust along the shaft, N (positive up).
    pub thrust_n: f64,
    /// Main-rotor aerodynamic shaft torque, N m (positive opposes rotation).
    pub torque_nm: f64,
    /// Main-rotor induced power, W.
    pub power_induced_w: f64,
    /// Main-rotor profile power, W.
    pub power_profile_w: f64,
    /// Main-rotor total shaft power Q Omega, W.
    pub power_total_w: f64,
    /// Tail-rotor thrust, N (positive to starboard along the canted shaft).
    pub tail_thrust_n: f64,
    /// Tail-rotor shaft power, W.
    pub tail_power_w: f64,
    /// Shaft power the drive train demands (main + tail rotor + accessories), W.
    pub load_power_w: f64,
    /// The body accelerations this evaluation implies, in the form the model takes them back
    /// as [`HubAcceleration`]: angular acceleration (rad/s^2) and specific force at the CG
    /// (m/s^2), body axes. Linearisation closes this loop (see `crate::linearize`), with the
    /// rotor-speed rate taken from the state derivative (`engine[OMEGA]`).
    pub omega_dot_body_rad_per_s2: [f64; 3],
    /// Specific force at the CG, body axes, m/s^2 (the second half of the loop above).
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
    fn engine_guess(&self) -> ([f64; ENGINE_LEN], f64);

    /// Engine states and throttle (%) expected at rotor speed `omega` delivering
    /// `load_power_w`: the start of the engine-equilibrium iteration.
    fn engine_for_load(&self, omega_rad_per_s: f64, load_power_w: f64) -> ([f64; ENGINE_LEN], f64) {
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
