//! The initial point of a run: the library's trim at the trim parameters, or the untrimmed start
//! from the `initial.*` parameters; and that point in the wind of the wind inputs.
//!
//! Wind at exit-initialisation: the trim is solved in still air, `trim.airspeed` being the speed
//! through the air mass; in a uniform wind W the same air-relative flight is the same
//! equilibrium (every load depends on the body velocity less the wind; the rigid-body equations
//! in the air-relative velocity are those of still air), so the start in the wind is the trim
//! with `C_nb W` added to the body velocity: same controls, attitudes and air loads, ground
//! velocity = air velocity + W. The untrimmed start takes `initial.u/v/w` as the body velocity
//! over the ground, as the state is, whatever the wind.

use crate::settings::{InputValues, Parameters};
use uh60::rotor::RotorState;
use uh60::trim::{trim, LateralConstraint, TrimOptions, TrimRequest};
use uh60::vehicle::{RotorModel, Vehicle, VehicleState};
use uh60::Sticks;
use uh60::Vec3;

/// What the trim found (published as the `trim.*` outputs).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct TrimInfo {
    /// The trim sticks, %.
    pub sticks_pct: Sticks,
    pub phi_rad: f64,
    pub theta_rad: f64,
    /// Body velocities and rates at trim `[u v w p q r]` (m/s, rad/s): with the attitudes, the
    /// operating point a scheduled controller takes its increments from.
    pub body: [f64; 6],
    /// Rotor radius at trim (after the span-range clamp).
    pub radius_m: f64,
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
    /// Whether `state`'s body velocity is relative to the air (the trim's) rather than to the
    /// ground (the untrimmed start's).
    pub air_relative: bool,
}

impl InitialPoint {
    /// The state the run starts from in the wind `wind_ned_m_per_s` (air velocity over the
    /// ground): an air-relative point gets the wind added to its body velocity.
    #[must_use]
    pub fn state_in_wind(&self, wind_ned_m_per_s: Vec3) -> VehicleState {
        let mut x = self.state;
        if self.air_relative && wind_ned_m_per_s != Vec3::zeros() {
            let v = x.body.velocity_body_m_per_s() + x.body.ned_to_body() * wind_ned_m_per_s;
            (x.body.u, x.body.v, x.body.w) = (v.x, v.y, v.z);
        }
        x
    }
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
        air_relative: false,
    }
}

/// The trimmed start: the library's trim at the trim parameters. `Err` only when the request is
/// invalid; a trim that does not converge is returned with `trim.converged == false` and the
/// reason (condition and limit, one line) as its message.
pub fn trimmed<R: RotorModel>(
    vehicle: &Vehicle<R>,
    p: &Parameters,
    radius_m: f64,
) -> Result<InitialPoint, String> {
    library_trim(vehicle, p, radius_m)
}

fn library_trim<R: RotorModel>(
    vehicle: &Vehicle<R>,
    p: &Parameters,
    radius_m: f64,
) -> Result<InitialPoint, String> {
    let request = TrimRequest {
        airspeed_m_per_s: p.airspeed_m_per_s,
        flight_path_angle_rad: p.flight_path_angle_rad,
        lateral: LateralConstraint::Sideslip {
            sideslip_rad: p.sideslip_rad,
        },
        heading_rad: p.heading_rad,
        turn_rate_rad_per_s: p.turn_rate_rad_per_s,
        altitude_m: p.altitude_m,
        temperature_offset_k: p.temperature_offset_k,
        radius_m,
    };
    let options = TrimOptions::default();
    let result = trim(vehicle, &request, &options).map_err(|e| e.to_string())?;
    let mut state = result.state.to_vehicle_state();
    // The run starts at the origin of its NED frame (altitude trim.altitude).
    state.body.north_m = 0.0;
    state.body.east_m = 0.0;
    state.body.down_m = 0.0;
    let r = &result.residual;
    let linear = r[..3]
        .iter()
        .map(|a| a.abs() / options.linear_tolerance_m_per_s2);
    let angular = r[3..6]
        .iter()
        .map(|a| a.abs() / options.angular_tolerance_rad_per_s2);
    let residual =
        linear.chain(angular).fold(
            0.0,
            |m: f64, x| {
                if x.is_nan() {
                    f64::INFINITY
                } else {
                    m.max(x)
                }
            },
        );
    let u = &result.inputs;
    let sticks_pct = u.sticks;
    Ok(InitialPoint {
        state,
        inputs: InputValues {
            sticks: u.sticks,
            radius_m,
        },
        trim: TrimInfo {
            sticks_pct,
            phi_rad: result.phi_rad,
            theta_rad: result.theta_rad,
            body: {
                let b = &state.body;
                [b.u, b.v, b.w, b.p, b.q, b.r]
            },
            radius_m,
            // Finite in the published outputs and the state bytes: a non-finite residual is
            // reported as the largest number.
            residual: if residual.is_finite() {
                residual
            } else {
                f64::MAX
            },
            iterations: i32::try_from(result.iterations).unwrap_or(i32::MAX),
            converged: result.converged,
        },
        // Where there is no trim, the message is the reason: the condition in display units and
        // the limit that stops it (what fmi2ExitInitializationMode reports).
        message: match result.ensure_converged() {
            Ok(_) => result.message.clone(),
            Err(e) => e.to_string(),
        },
        air_relative: true,
    })
}
