//! Linearisation of the vehicle about a trim point, revolution-averaged.
//!
//! [`jacobian`] holds the general part: central-difference Jacobians of a periodic system
//! evaluated at azimuth samples of its periodic orbit and averaged. The vehicle-specific part
//! (multi-blade coordinates, the state and output lists, the 8-state reduction) follows.

pub mod jacobian {
    //! Averaged Jacobians of `xdot = f(psi_j, x, u)`, `y = g(psi_j, x, u)` about a periodic orbit.

    use nalgebra::DMatrix;

    /// Jacobians of the state derivative (A, B) and the outputs (C, D).
    #[derive(Debug, Clone, PartialEq)]
    pub struct Jacobians {
        /// d(xdot)/dx, n x n (n states).
        pub a: DMatrix<f64>,
        /// d(xdot)/du, n x m (m inputs).
        pub b: DMatrix<f64>,
        /// dy/dx, q x n (q outputs).
        pub c: DMatrix<f64>,
        /// dy/du, q x m.
        pub d: DMatrix<f64>,
    }

    /// Problem sizes and perturbation steps.
    #[derive(Debug, Clone, PartialEq)]
    pub struct Perturbation<'a> {
        /// Central-difference step of each state.
        pub state_step: &'a [f64],
        /// Central-difference step of each input.
        pub input_step: &'a [f64],
        /// Number of outputs `y` the model writes (the rows of C and D).
        pub n_outputs: usize,
        /// Number of equally spaced azimuth samples over the period.
        pub samples: usize,
    }

    /// Averages the central-difference Jacobians over `samples` points of the periodic orbit.
    /// `orbit(j, x)` writes the orbit state at sample j; `f(j, x, u, xdot, y)` evaluates the model.
    /// The state and input counts are the lengths of the steps in `p`; every sample weighs
    /// `1 / samples`.
    ///
    /// # Errors
    /// The first error `f` returns; no Jacobian is returned then.
    ///
    /// # Panics
    /// If `u_ref` is shorter than `p.input_step`.
    pub fn averaged<E>(
        p: &Perturbation<'_>,
        u_ref: &[f64],
        mut orbit: impl FnMut(usize, &mut [f64]),
        mut f: impl FnMut(usize, &[f64], &[f64], &mut [f64], &mut [f64]) -> Result<(), E>,
    ) -> Result<Jacobians, E> {
        let (n, m, q) = (p.state_step.len(), p.input_step.len(), p.n_outputs);
        let mut out = Jacobians {
            a: DMatrix::zeros(n, n),
            b: DMatrix::zeros(n, m),
            c: DMatrix::zeros(q, n),
            d: DMatrix::zeros(q, m),
        };
        let mut x0 = vec![0.0; n];
        let mut x = vec![0.0; n];
        let mut u = u_ref.to_vec();
        let (mut fp, mut fm) = (vec![0.0; n], vec![0.0; n]);
        let (mut yp, mut ym) = (vec![0.0; q], vec![0.0; q]);
        let weight = 1.0 / p.samples as f64;
        for j in 0..p.samples {
            orbit(j, &mut x0);
            for k in 0..n {
                let h = p.state_step[k];
                x.copy_from_slice(&x0);
                x[k] = x0[k] + h;
                f(j, &x, &u, &mut fp, &mut yp)?;
                x[k] = x0[k] - h;
                f(j, &x, &u, &mut fm, &mut ym)?;
                for i in 0..n {
                    out.a[(i, k)] += weight * (fp[i] - fm[i]) / (2.0 * h);
                }
                for i in 0..q {
                    out.c[(i, k)] += weight * (yp[i] - ym[i]) / (2.0 * h);
                }
            }
            for k in 0..m {
                let h = p.input_step[k];
                u[k] = u_ref[k] + h;
                f(j, &x0, &u, &mut fp, &mut yp)?;
                u[k] = u_ref[k] - h;
                f(j, &x0, &u, &mut fm, &mut ym)?;
                u[k] = u_ref[k];
                for i in 0..n {
                    out.b[(i, k)] += weight * (fp[i] - fm[i]) / (2.0 * h);
                }
                for i in 0..q {
                    out.d[(i, k)] += weight * (yp[i] - ym[i]) / (2.0 * h);
                }
            }
        }
        Ok(out)
    }
}

use crate::Sticks;
use lti::{InputGroup, LinearModel, LtiError, Mode, ModeNaming, OperatingPoint, Signal};

use crate::mbc;
use crate::state::{body, linear};
use crate::trim::model::{FlightModel, FlightState, HubAcceleration, Inputs, Observed, OMEGA};
use crate::trim::{condition, periodic, TrimResult};
use crate::Vec3;

/// States of the full linear model (the state vector of the specification, flapping in
/// multi-blade coordinates), laid out in [`crate::state::linear`].
pub const STATE_NAMES: [&str; linear::LEN] = linear::NAMES;
const STATE_UNITS: [&str; linear::LEN] = linear::UNITS;
pub use crate::state::linear::{ENGINE, FLAP, FLAP_RATE, INFLOW};

/// Pilot inputs u1 (the sticks and the throttle, %, in the canonical order of [`Sticks`]), the
/// `"controls"` input group of the full model.
pub const CONTROL_NAMES: [&str; 5] = ["lat", "long", "coll", "ped", "tht"];
/// The morphing input u2 (rotor radius R_span, m), the full model's input group of that name.
pub const RADIUS_NAME: &str = "radius";

/// Outputs of the full model. The first four are the controller's inner-loop outputs.
pub const OUTPUT_NAMES: [&str; 19] = [
    "phi",
    "theta",
    "v_z_up",
    "r",
    "v_x_heading",
    "v_y_heading",
    "altitude",
    "psi",
    "p",
    "q",
    "u",
    "v",
    "w",
    "thrust",
    "torque",
    "power_total",
    "theta0",
    "theta1s",
    "theta1c",
];
const OUTPUT_UNITS: [&str; 19] = [
    "rad", "rad", "m/s", "rad/s", "m/s", "m/s", "m", "rad", "rad/s", "rad/s", "m/s", "m/s", "m/s",
    "N", "N m", "W", "rad", "rad", "rad",
];
/// States, inputs and outputs of the controller's quasi-steady model.
pub const REDUCED_STATES: [&str; body::REDUCED_LEN] = body::REDUCED_NAMES;
/// Inputs of the controller's quasi-steady model: the four flight controls (no throttle), %.
pub const REDUCED_CONTROLS: [&str; 4] = ["lat", "long", "coll", "ped"];
/// Outputs of the controller's quasi-steady model: the inner-loop outputs (phi, theta, vertical
/// speed up, yaw rate r) and the ground speeds along and across the heading of the outer loop.
pub const REDUCED_OUTPUTS: [&str; 6] =
    ["phi", "theta", "v_z_up", "r", "v_x_heading", "v_y_heading"];

/// Settings of [`linearize`].
#[derive(Debug, Clone, PartialEq)]
pub struct LinearizeOptions {
    /// Azimuth samples per revolution of the periodic orbit (the Jacobian is averaged over them).
    pub azimuth_samples: usize,
    /// RK4 steps per revolution when the orbit is integrated between the samples (rounded down
    /// to a multiple of `azimuth_samples`, at least one step per sample).
    pub steps_per_revolution: usize,
}

impl Default for LinearizeOptions {
    fn default() -> Self {
        Self {
            azimuth_samples: 12,
            steps_per_revolution: 72,
        }
    }
}

/// Full and reduced models with the full model's eigen-analysis.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Linearization {
    /// The 26-state model ([`STATE_NAMES`], [`OUTPUT_NAMES`]) with the input groups
    /// `"controls"` ([`CONTROL_NAMES`]) and [`RADIUS_NAME`], about the revolution means.
    pub full: LinearModel,
    /// The controller's 8-state model of [`reduce_for_controller`].
    pub reduced: LinearModel,
    /// Eigenvalues and mode shapes of the full model, named (`lti::LinearModel::modes`).
    pub modes: Vec<Mode>,
}

/// Why [`linearize`] returned no model.
#[derive(Debug, thiserror::Error)]
pub enum LinearizeError {
    /// The trim result given is not a converged trim point; the text says why.
    #[error("the trim point did not converge: {0}")]
    NotTrimmed(String),
    /// Building, reducing or analysing the linear model failed (e.g. a singular residualised
    /// block or the acceleration loop without a solution).
    #[error(transparent)]
    Lti(#[from] LtiError),
}

/// The linear state vector of a flight state (flapping in multi-blade coordinates at its azimuth),
/// in the order of [`STATE_NAMES`].
pub fn to_linear_state(x: &FlightState) -> [f64; linear::LEN] {
    let mut v = [0.0; linear::LEN];
    v[linear::BODY].copy_from_slice(&x.body);
    let (m, m_dot) = mbc::blades_to_mbc(
        x.rotor.psi,
        x.engine[OMEGA],
        &x.rotor.beta,
        &x.rotor.beta_dot,
    );
    v[linear::FLAP].copy_from_slice(&m);
    v[linear::FLAP_RATE].copy_from_slice(&m_dot);
    v[linear::INFLOW].copy_from_slice(&x.rotor.lambda);
    v[linear::ENGINE].copy_from_slice(&x.engine);
    v
}

/// The flight state of a linear state vector at rotor azimuth `psi_rad` (the inverse of
/// [`to_linear_state`]).
///
/// # Panics
/// If `v` has other than [`linear::LEN`] values.
pub fn from_linear_state(v: &[f64], psi_rad: f64) -> FlightState {
    assert_eq!(v.len(), linear::LEN, "linear state of {} values", v.len());
    let mut x = FlightState::default();
    x.body.copy_from_slice(&v[linear::BODY]);
    x.engine.copy_from_slice(&v[linear::ENGINE]);
    let m: [f64; linear::MBC] = std::array::from_fn(|i| v[linear::FLAP.start + i]);
    let m_dot: [f64; linear::MBC] = std::array::from_fn(|i| v[linear::FLAP_RATE.start + i]);
    let (beta, beta_dot) = mbc::mbc_to_blades(psi_rad, x.engine[OMEGA], &m, &m_dot);
    x.rotor.psi = psi_rad;
    x.rotor.beta = beta;
    x.rotor.beta_dot = beta_dot;
    x.rotor.lambda.copy_from_slice(&v[linear::INFLOW]);
    x
}

/// d/dt of the linear state vector from a flight state and its derivative (the multi-blade
/// rates and accelerations from the blades', at the state's azimuth and rotor speed).
pub fn linear_derivative(x: &FlightState, x_dot: &FlightState) -> [f64; linear::LEN] {
    let mut v = [0.0; linear::LEN];
    v[linear::BODY].copy_from_slice(&x_dot.body);
    let (psi, omega, omega_dot) = (x.rotor.psi, x.engine[OMEGA], x_dot.engine[OMEGA]);
    // d/dt of the multi-blade angles uses the blade rates the model returns (= the state's).
    let (_, m_dot) = mbc::blades_to_mbc(psi, omega, &x.rotor.beta, &x_dot.rotor.beta);
    let m_ddot = mbc::mbc_second_derivative(
        psi,
        omega,
        omega_dot,
        &x.rotor.beta,
        &x_dot.rotor.beta,
        &x_dot.rotor.beta_dot,
    );
    v[linear::FLAP].copy_from_slice(&m_dot);
    v[linear::FLAP_RATE].copy_from_slice(&m_ddot);
    v[linear::INFLOW].copy_from_slice(&x_dot.rotor.lambda);
    v[linear::ENGINE].copy_from_slice(&x_dot.engine);
    v
}

/// The outputs of [`OUTPUT_NAMES`] from a state, its derivative and the model's observations;
/// the altitude is that of the NED origin (`reference_altitude_m`) minus `down`. Writes them
/// into `y` in the units of the full model (rad, m/s, rad/s, m, N, N m, W).
///
/// # Panics
/// If `y` does not have exactly `OUTPUT_NAMES.len()` values.
pub fn outputs(
    x: &FlightState,
    x_dot: &FlightState,
    o: &Observed,
    reference_altitude_m: f64,
    y: &mut [f64],
) {
    use body::{DOWN, EAST, NORTH, P, PHI, PSI, Q, R, THETA, U, V, W};
    let (sp, cp) = x.body[PSI].sin_cos();
    let (n_dot, e_dot) = (x_dot.body[NORTH], x_dot.body[EAST]);
    let b = &x.body;
    let vals = [
        b[PHI],
        b[THETA],
        -x_dot.body[DOWN],
        b[R],
        cp * n_dot + sp * e_dot,
        -sp * n_dot + cp * e_dot,
        reference_altitude_m - b[DOWN],
        b[PSI],
        b[P],
        b[Q],
        b[U],
        b[V],
        b[W],
        o.thrust_n,
        o.torque_nm,
        o.power_total_w,
        o.theta0_rad,
        o.theta1s_rad,
        o.theta1c_rad,
    ];
    y.copy_from_slice(&vals);
}

/// Central-difference step of each linear state (scaled to its trim magnitude where it has one).
fn state_steps(x0: &[f64; linear::LEN]) -> [f64; linear::LEN] {
    let mut h = [0.0; linear::LEN];
    h[body::VELOCITY].fill(0.05); // m/s
    h[body::RATES].fill(1e-3); // rad/s
    h[body::ATTITUDE].fill(1e-3); // rad
    h[body::POSITION].fill(1.0); // m
    h[linear::FLAP].fill(1e-4); // rad
    h[linear::FLAP_RATE].fill(1e-3); // rad/s
    h[linear::INFLOW].fill(1e-5); // inflow ratio
    for i in linear::ENGINE {
        h[i] = if i == linear::OMEGA {
            1e-3 * x0[i].abs().max(1.0) // rad/s
        } else {
            1e-4 * x0[i].abs().max(1e-3)
        };
    }
    h
}

/// The inputs of the perturbation ([`linearize`]): the six real inputs, then the seven
/// components of the acceleration estimate the rotor takes, treated as inputs so that the
/// acceleration loop can be closed ([`close_acceleration_loop`]).
mod perturbation {
    use std::ops::Range;

    /// The sticks and the throttle, % (the canonical order of `Sticks`).
    pub const STICKS: Range<usize> = 0..5;
    /// The rotor radius R_span, m.
    pub const RADIUS: usize = STICKS.end;
    /// The six real inputs.
    pub const REAL: Range<usize> = 0..RADIUS + 1;
    /// Body angular acceleration, rad/s^2.
    pub const OMEGA_DOT: Range<usize> = REAL.end..REAL.end + 3;
    /// Specific force at the c.g., m/s^2.
    pub const SPECIFIC_FORCE: Range<usize> = OMEGA_DOT.end..OMEGA_DOT.end + 3;
    /// Rotor-speed rate, rad/s^2.
    pub const ROTOR_OMEGA_DOT: usize = SPECIFIC_FORCE.end;
    /// Number of perturbed inputs.
    pub const LEN: usize = ROTOR_OMEGA_DOT + 1;
    /// The acceleration estimate: also the extra outputs, the accelerations the evaluation
    /// implies, in the same order after the model's outputs.
    pub const ACCELERATIONS: Range<usize> = OMEGA_DOT.start..LEN;
    /// The extra output of input `i` of [`ACCELERATIONS`], after `n_outputs` model outputs.
    pub const fn implied(i: usize, n_outputs: usize) -> usize {
        n_outputs + i - ACCELERATIONS.start
    }
    /// Their central-difference steps: 0.1 % of stick travel, 1 mm of radius, 1e-3 rad/s^2,
    /// 1e-2 m/s^2, 1e-3 rad/s^2.
    pub const STEPS: [f64; LEN] = [
        0.1, 0.1, 0.1, 0.1, 0.1, 1e-3, 1e-3, 1e-3, 1e-3, 1e-2, 1e-2, 1e-2, 1e-3,
    ];
}

/// Three consecutive values from `v` (a vector's components).
fn vec3(v: &[f64]) -> Vec3 {
    Vec3::new(v[0], v[1], v[2])
}

/// Linearises `model` about a converged trim point: revolution-averaged Jacobians in
/// multi-blade coordinates, the 8-state reduction, and the full model's modes.
///
/// The rotor's periodic orbit is sampled at `opts.azimuth_samples` azimuths, the Jacobians are
/// averaged over them and the acceleration loop of the hub-motion terms is closed (see
/// `close_acceleration_loop`); the operating point holds the revolution means of the states
/// and outputs and the trim request's conditions.
///
/// # Errors
/// [`LinearizeError::NotTrimmed`] if `trim` did not converge; [`LinearizeError::Lti`] if the
/// acceleration loop, the model, its reduction or its eigen-analysis cannot be formed.
pub fn linearize<M: FlightModel + ?Sized>(
    model: &M,
    trim: &TrimResult,
    opts: &LinearizeOptions,
) -> Result<Linearization, LinearizeError> {
    trim.ensure_converged()
        .map_err(|e| LinearizeError::NotTrimmed(e.to_string()))?;
    let atm = crate::trim::model::Atmosphere {
        altitude_m: trim.request.altitude_m,
        temperature_offset_k: trim.request.temperature_offset_k,
    };
    let acc = condition::steady_acceleration(&trim.state.body, model.gravity_m_per_s2());
    let orbit = periodic::samples(
        model,
        &trim.state,
        &trim.inputs,
        &atm,
        &acc,
        opts.steps_per_revolution,
        opts.azimuth_samples,
    );
    let linear_orbit: Vec<[f64; linear::LEN]> = orbit.iter().map(to_linear_state).collect();
    // Inputs of the perturbation ([`perturbation`]).
    let mut u_ref = [0.0; perturbation::LEN];
    u_ref[perturbation::STICKS].copy_from_slice(&trim.inputs.sticks.into_array());
    u_ref[perturbation::RADIUS] = trim.inputs.radius_m;
    u_ref[perturbation::OMEGA_DOT].copy_from_slice(acc.omega_dot_body_rad_per_s2.as_slice());
    u_ref[perturbation::SPECIFIC_FORCE]
        .copy_from_slice(acc.specific_force_body_m_per_s2.as_slice());
    u_ref[perturbation::ROTOR_OMEGA_DOT] = acc.rotor_omega_dot_rad_per_s2;
    let state_step = state_steps(&linear_orbit[0]);
    let input_step = perturbation::STEPS;
    let n_y = OUTPUT_NAMES.len();
    let p = jacobian::Perturbation {
        state_step: &state_step,
        input_step: &input_step,
        n_outputs: n_y + ACCELERATIONS,
        samples: orbit.len(),
    };
    let f =
        |j: usize, xl: &[f64], u: &[f64], xd: &mut [f64], y: &mut [f64]| -> Result<(), LtiError> {
            let x = from_linear_state(xl, orbit[j].rotor.psi);
            let inputs = Inputs {
                sticks: Sticks::from_array(std::array::from_fn(|k| {
                    u[perturbation::STICKS.start + k]
                })),
                radius_m: u[perturbation::RADIUS],
            };
            let a = HubAcceleration {
                omega_dot_body_rad_per_s2: vec3(&u[perturbation::OMEGA_DOT]),
                specific_force_body_m_per_s2: vec3(&u[perturbation::SPECIFIC_FORCE]),
                rotor_omega_dot_rad_per_s2: u[perturbation::ROTOR_OMEGA_DOT],
            };
            let (dx, obs) = model.derivatives(&x, &inputs, &atm, &a);
            xd.copy_from_slice(&linear_derivative(&x, &dx));
            outputs(&x, &dx, &obs, atm.altitude_m, &mut y[..n_y]);
            let implied = |r: std::ops::Range<usize>| {
                perturbation::implied(r.start, n_y)..perturbation::implied(r.end, n_y)
            };
            y[implied(perturbation::OMEGA_DOT)].copy_from_slice(&obs.omega_dot_body_rad_per_s2);
            y[implied(perturbation::SPECIFIC_FORCE)]
                .copy_from_slice(&obs.specific_force_body_m_per_s2);
            y[perturbation::implied(perturbation::ROTOR_OMEGA_DOT, n_y)] = dx.engine[OMEGA];
            Ok(())
        };
    let raw = jacobian::averaged(&p, &u_ref, |j, x| x.copy_from_slice(&linear_orbit[j]), f)?;
    let jac = close_acceleration_loop(&raw, n_y)?;
    let u_ref = &u_ref[perturbation::REAL];

    // Operating point: revolution means of the states and outputs.
    let mut state_trim = vec![0.0; linear::LEN];
    let mut output_trim = vec![0.0; OUTPUT_NAMES.len()];
    let mut y = vec![0.0; OUTPUT_NAMES.len()];
    let w = 1.0 / orbit.len() as f64;
    for (x, xl) in orbit.iter().zip(&linear_orbit) {
        let (dx, obs) = model.derivatives(x, &trim.inputs, &atm, &acc);
        outputs(x, &dx, &obs, atm.altitude_m, &mut y);
        for i in 0..linear::LEN {
            state_trim[i] += w * xl[i];
        }
        for i in 0..y.len() {
            output_trim[i] += w * y[i];
        }
    }
    let r = &trim.request;
    let mut conditions: std::collections::BTreeMap<String, f64> = [
        ("airspeed_m_per_s", r.airspeed_m_per_s),
        ("flight_path_angle_rad", r.flight_path_angle_rad),
        ("heading_rad", r.heading_rad),
        ("turn_rate_rad_per_s", r.turn_rate_rad_per_s),
        ("altitude_m", r.altitude_m),
        ("temperature_offset_k", r.temperature_offset_k),
        ("radius_m", r.radius_m),
        ("sideslip_rad", trim.sideslip_rad),
        ("omega_rad_per_s", trim.state.engine[OMEGA]),
    ]
    .into_iter()
    .map(|(k, v)| (k.to_string(), v))
    .collect();
    conditions.extend(model.describe());
    let op = OperatingPoint {
        description: format!(
            "trim at {:.1} kt, flight path {:.1} deg, radius {:.2} ft, altitude {:.0} ft; revolution-averaged, {} azimuth samples",
            r.airspeed_m_per_s / crate::units::KT_TO_M_PER_S,
            r.flight_path_angle_rad.to_degrees(),
            r.radius_m * crate::units::M_TO_FT,
            r.altitude_m * crate::units::M_TO_FT,
            orbit.len()
        ),
        conditions,
        state_trim,
        output_trim,
    };
    let sig = |n: &[&str], u: &[&str]| -> Vec<Signal> {
        n.iter().zip(u).map(|(a, b)| Signal::new(*a, *b)).collect()
    };
    let full = LinearModel::new(
        sig(&STATE_NAMES, &STATE_UNITS),
        sig(&OUTPUT_NAMES, &OUTPUT_UNITS),
        jac.a,
        jac.c,
        op,
    )?
    .with_input_group(InputGroup {
        name: "controls".into(),
        inputs: sig(&CONTROL_NAMES, &["%"; 5]),
        trim: u_ref[perturbation::STICKS].to_vec(),
        b: jac
            .b
            .columns(perturbation::STICKS.start, perturbation::STICKS.len())
            .into_owned(),
        d: jac
            .d
            .columns(perturbation::STICKS.start, perturbation::STICKS.len())
            .into_owned(),
    })?
    .with_input_group(InputGroup {
        name: RADIUS_NAME.into(),
        inputs: sig(&[RADIUS_NAME], &["m"]),
        trim: vec![u_ref[perturbation::RADIUS]],
        b: jac.b.columns(perturbation::RADIUS, 1).into_owned(),
        d: jac.d.columns(perturbation::RADIUS, 1).into_owned(),
    })?;
    let reduced = reduce_for_controller(&full)?;
    let naming = ModeNaming {
        rotor_speed_rad_per_s: Some(trim.state.engine[OMEGA]),
    };
    let modes = full.modes(&naming)?;
    Ok(Linearization {
        full,
        reduced,
        modes,
    })
}

/// Number of acceleration components the rotor takes as inputs and the evaluation implies:
/// body angular acceleration (3), specific force at the CG (3), rotor-speed rate (1).
const ACCELERATIONS: usize = perturbation::ACCELERATIONS.end - perturbation::ACCELERATIONS.start;

/// Closes the acceleration loop of the averaged Jacobians.
///
/// The model takes an acceleration estimate `a` (body angular acceleration, specific force,
/// rotor-speed rate) as an input and its evaluation implies one, `a_out = H_x x + H_u u + H_a a`
/// (the last component is the state derivative `Omega_dot` itself); the simulation feeds `a_out`
/// back (lagged by a fraction of a step), so its dynamics are those of the fixed point
/// `a = (I - H_a)^-1 (H_x x + H_u u)`. With `xdot = F_x x + F_u u + F_a a` and
/// `y = C_x x + D_u u + D_a a` this gives `A = F_x + F_a K_x`, `B = F_u + F_a K_u`,
/// `C = C_x + D_a K_x`, `D = D_u + D_a K_u`, `K = (I - H_a)^-1 [H_x H_u]`. Without it the linear
/// model would miss the rotor's response to the body's angular and linear acceleration and the
/// blades' reaction to a change of rotor speed (`J_blades Omega_dot` about the shaft: a yaw
/// moment on the airframe).
///
/// The lagged iteration of the simulation converges to this fixed point because the spectral
/// radius of `H_a` is well below one: the hub-motion terms enter the flap accelerations, which act
/// on the body only through the hub loads' blade-inertia part, a small fraction of the airframe's
/// mass and inertia. The rotor-speed rate does not feed back on itself: the drive-train torque
/// balance holds the rotor's aerodynamic torque and the inertia `J Omega_dot` apart, and the
/// aerodynamic torque depends on the states, not on the flap accelerations, so the `Omega_dot`
/// row of `H_a` vanishes and the loop is block triangular (`docs/trim_linearize.md` gives the
/// figures).
fn close_acceleration_loop(
    raw: &jacobian::Jacobians,
    n_y: usize,
) -> Result<jacobian::Jacobians, LtiError> {
    const NA: usize = ACCELERATIONS;
    let (n, m) = (raw.a.nrows(), raw.b.ncols() - NA);
    let f_a = raw.b.columns(m, NA);
    let d_a = raw.d.view((0, m), (n_y, NA));
    let h_x = raw.c.rows(n_y, NA);
    let h_u = raw.d.view((n_y, 0), (NA, m));
    let h_a = raw.d.view((n_y, m), (NA, NA));
    let i_minus = nalgebra::DMatrix::<f64>::identity(NA, NA) - h_a;
    let mut rhs = nalgebra::DMatrix::<f64>::zeros(NA, n + m);
    rhs.columns_mut(0, n).copy_from(&h_x);
    rhs.columns_mut(n, m).copy_from(&h_u);
    let k = i_minus
        .lu()
        .solve(&rhs)
        .ok_or(LtiError::SingularResidualBlock)?;
    let (k_x, k_u) = (k.columns(0, n), k.columns(n, m));
    Ok(jacobian::Jacobians {
        a: &raw.a + f_a * k_x,
        b: raw.b.columns(0, m) + f_a * k_u,
        c: raw.c.rows(0, n_y) + d_a * k_x,
        d: raw.d.view((0, 0), (n_y, m)) + d_a * k_u,
    })
}

/// The controller's 8-state model: rotor (flap, inflow) residualised; heading, position,
/// propulsion states and the throttle truncated (held at trim). Its states are
/// [`REDUCED_STATES`], its inputs [`REDUCED_CONTROLS`], its outputs [`REDUCED_OUTPUTS`].
///
/// # Errors
/// An [`LtiError`] if `full` lacks a named state, input or output, or the residualised rotor
/// block is singular.
pub fn reduce_for_controller(full: &LinearModel) -> Result<LinearModel, LtiError> {
    let residualise: Vec<&str> = STATE_NAMES[linear::FLAP.start..linear::ENGINE.start].to_vec();
    let truncate: Vec<&str> = body::NAMES[body::PSI..]
        .iter()
        .copied()
        .chain(STATE_NAMES[linear::ENGINE].iter().copied())
        .collect();
    let mut reduced = full
        .select_inputs("controls", &REDUCED_CONTROLS)?
        .select_outputs(&REDUCED_OUTPUTS)?
        .reduce(&REDUCED_STATES, &residualise, &truncate)?;
    reduced
        .operating_point
        .description
        .push_str("; 8-state quasi-steady reduction (rotor residualised, propulsion truncated)");
    Ok(reduced)
}
