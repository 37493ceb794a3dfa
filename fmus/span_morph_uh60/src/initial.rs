//! The initial point of a run: the library's trim at the trim parameters, or the untrimmed start
//! from the `initial.*` parameters.

use crate::settings::{InputValues, Parameters};
use uh60::rotor::RotorState;
use uh60::vehicle::{RotorModel, Vehicle, VehicleState};

/// What the trim found (published as the `trim.*` outputs).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct TrimInfo {
    /// Lateral, longitudinal, collective, pedal, throttle, %.
    pub sticks_pct: [f64; 5],
    pub phi_rad: f64,
    pub theta_rad: f64,
    /// Largest revolution-averaged acceleration residual over its tolerance (< 1 converged).
    pub residual: f64,
    pub iterations: i32,
    pub converged: bool,
}

/// Where a run starts.
#[derive(Debug, Clone, PartialEq)]
pub struct InitialPoint {
    pub state: VehicleState,
    /// The inputs the run starts with (the trim controls when trimmed).
    pub inputs: InputValues,
    pub trim: TrimInfo,
    /// The library's account of the trim (empty when untrimmed), for the log.
    pub message: String,
}

/// The untrimmed start: body from `initial.*`, heading from `trim.heading`, every blade at the
/// initial coning with zero rate, uniform inflow only, position at the origin.
#[must_use]
pub fn untrimmed(p: &Parameters, inputs: &InputValues) -> InitialPoint {
    let i = &p.initial;
    let mut x = VehicleState::default();
    let b = &mut x.body;
    b.u = i.u_m_per_s;
    b.v = i.v_m_per_s;
    b.w = i.w_m_per_s;
    b.p = i.p_rad_per_s;
    b.q = i.q_rad_per_s;
    b.r = i.r_rad_per_s;
    b.phi = i.phi_rad;
    b.theta = i.theta_rad;
    b.psi = p.heading_rad;
    x.rotor = RotorState {
        psi: 0.0,
        beta: [i.beta0_rad; 4],
        beta_dot: [0.0; 4],
        lambda: [i.lambda0, 0.0, 0.0],
    };
    x.engine.omega_rad_per_s = i.omega_rad_per_s;
    x.engine.fuel_flow_kg_per_s = i.fuel_flow_kg_per_s;
    x.engine.engine_torque_nm = i.engine_torque_nm;
    InitialPoint {
        state: x,
        inputs: *inputs,
        trim: TrimInfo::default(),
        message: String::new(),
    }
}

/// The trimmed start: the library's trim at the trim parameters. `Err` only when the request is
/// invalid; a trim that does not converge is returned with `trim.converged == false`.
pub fn trimmed<R: RotorModel>(
    vehicle: &Vehicle<R>,
    p: &Parameters,
    radius_m: f64,
) -> Result<InitialPoint, String> {
    library_trim(vehicle, p, radius_m)
}

fn library_trim<R: RotorModel>(
    _vehicle: &Vehicle<R>,
    _p: &Parameters,
    _radius_m: f64,
) -> Result<InitialPoint, String> {
    Err("the vehicle trim is not available in this build".into())
}
