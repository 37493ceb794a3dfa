//! Trim: stick positions and attitudes for which the rotor is in its periodic steady state and
//! the revolution-averaged rigid-body accelerations vanish.
//!
//! [`newton`] is a general damped Newton solver with a numerical Jacobian (no vehicle
//! knowledge); the vehicle trim built on it follows.

pub mod newton {
    //! Damped Newton iteration with a forward-difference Jacobian, per-unknown step limits and a
    //! backtracking line search on the scaled residual norm.

    use nalgebra::{DMatrix, DVector};

    /// Settings of [`solve`]; every vector has one entry per unknown (or per residual).
    #[derive(Debug, Clone, PartialEq)]
    pub struct NewtonOptions {
        pub max_iterations: usize,
        /// Convergence when every |residual_i / residual_scale_i| is below this.
        pub tolerance: f64,
        /// Forward-difference step per unknown.
        pub jacobian_step: Vec<f64>,
        /// Largest change of each unknown in one iteration (the step is scaled down as a whole).
        pub max_step: Vec<f64>,
        /// Residual i is divided by this before norms are taken (makes units comparable).
        pub residual_scale: Vec<f64>,
        /// Lower and upper bounds of each unknown (the iterate is clamped).
        pub lower: Vec<f64>,
        pub upper: Vec<f64>,
        /// Halvings of the step tried before a step that does not reduce the norm is accepted.
        pub line_search_halvings: usize,
    }

    /// Why the iteration stopped.
    #[derive(Debug, Clone, PartialEq, Eq)]
    pub enum Outcome {
        Converged,
        MaxIterations,
        /// The Jacobian was singular: the unknowns do not control the residuals independently.
        SingularJacobian,
        /// A residual evaluation was not finite.
        NonFinite,
    }

    /// Result of [`solve`].
    #[derive(Debug, Clone, PartialEq)]
    pub struct NewtonReport {
        pub x: Vec<f64>,
        pub residual: Vec<f64>,
        /// Max-norm of the scaled residual.
        pub scaled_norm: f64,
        pub iterations: usize,
        pub outcome: Outcome,
    }

    impl NewtonReport {
        pub fn converged(&self) -> bool {
            self.outcome == Outcome::Converged
        }
    }

    fn scaled_norm(r: &[f64], scale: &[f64]) -> f64 {
        r.iter()
            .zip(scale)
            .map(|(ri, si)| (ri / si).abs())
            .fold(
                0.0,
                |a: f64, b| if b.is_nan() { f64::NAN } else { a.max(b) },
            )
    }

    /// Solves f(x) = 0 from `x0`. `f` writes the residual and may fail with its own error.
    pub fn solve<E>(
        mut f: impl FnMut(&[f64], &mut [f64]) -> Result<(), E>,
        x0: &[f64],
        opts: &NewtonOptions,
    ) -> Result<NewtonReport, E> {
        let n = x0.len();
        let m = opts.residual_scale.len();
        let clamp = |x: &mut [f64]| {
            for ((xi, lo), hi) in x.iter_mut().zip(&opts.lower).zip(&opts.upper).take(n) {
                *xi = xi.clamp(*lo, *hi);
            }
        };
        let mut x = x0.to_vec();
        clamp(&mut x);
        let mut r = vec![0.0; m];
        f(&x, &mut r)?;
        let mut norm = scaled_norm(&r, &opts.residual_scale);
        let report = |x: &[f64], r: &[f64], norm: f64, it: usize, outcome| NewtonReport {
            x: x.to_vec(),
            residual: r.to_vec(),
            scaled_norm: norm,
            iterations: it,
            outcome,
        };
        let mut r_pert = vec![0.0; m];
        let mut x_try = vec![0.0; n];
        for it in 0..opts.max_iterations {
            if !norm.is_finite() {
                return Ok(report(&x, &r, norm, it, Outcome::NonFinite));
            }
            if norm < opts.tolerance {
                return Ok(report(&x, &r, norm, it, Outcome::Converged));
            }
            // Jacobian of the scaled residual, by forward differences (stepping away from a bound).
            let mut jac = DMatrix::zeros(m, n);
            for j in 0..n {
                x_try.copy_from_slice(&x);
                let h = if x[j] + opts.jacobian_step[j] > opts.upper[j] {
                    -opts.jacobian_step[j]
                } else {
                    opts.jacobian_step[j]
                };
                x_try[j] += h;
                f(&x_try, &mut r_pert)?;
                for i in 0..m {
                    jac[(i, j)] = (r_pert[i] - r[i]) / h / opts.residual_scale[i];
                }
            }
            let rhs =
                DVector::from_iterator(m, r.iter().zip(&opts.residual_scale).map(|(a, s)| -a / s));
            let dx = if m == n {
                jac.clone().lu().solve(&rhs)
            } else {
                jac.clone().svd(true, true).solve(&rhs, 1e-12).ok()
            };
            let Some(mut dx) = dx.filter(|d| d.iter().all(|v| v.is_finite())) else {
                return Ok(report(&x, &r, norm, it, Outcome::SingularJacobian));
            };
            // Step limit: scale the whole step so no unknown moves more than its max_step.
            let ratio = (0..n)
                .map(|j| dx[j].abs() / opts.max_step[j])
                .fold(0.0, f64::max);
            if ratio > 1.0 {
                dx /= ratio;
            }
            // Backtracking: halve until the scaled norm decreases.
            let mut alpha = 1.0;
            let mut accepted = false;
            for _ in 0..=opts.line_search_halvings {
                for j in 0..n {
                    x_try[j] = x[j] + alpha * dx[j];
                }
                clamp(&mut x_try);
                f(&x_try, &mut r_pert)?;
                let trial = scaled_norm(&r_pert, &opts.residual_scale);
                if trial.is_finite() && trial < norm {
                    accepted = true;
                    break;
                }
                alpha *= 0.5;
            }
            if !accepted {
                // Take the smallest step anyway: a local maximum of the norm is not a solution, and
                // the iteration limit bounds the cost.
                if !scaled_norm(&r_pert, &opts.residual_scale).is_finite() {
                    return Ok(report(&x, &r, norm, it + 1, Outcome::NonFinite));
                }
            }
            x.copy_from_slice(&x_try);
            r.copy_from_slice(&r_pert);
            norm = scaled_norm(&r, &opts.residual_scale);
        }
        let outcome = if norm < opts.tolerance {
            Outcome::Converged
        } else {
            Outcome::MaxIterations
        };
        Ok(report(&x, &r, norm, opts.max_iterations, outcome))
    }
}

pub mod model {
    //! What trim and linearisation need from a flight model, in flat form so that the algorithms
    //! do not depend on how the vehicle assembles its components. The vehicle implements
    //! [`FlightModel`] by converting to and from its own state and control types.

    use serde::{Deserialize, Serialize};

    use crate::rotor::RotorState;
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

    /// Pilot controls (percent of travel) and the morphing input.
    #[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
    pub struct Inputs {
        pub lateral_pct: f64,
        pub longitudinal_pct: f64,
        pub collective_pct: f64,
        pub pedal_pct: f64,
        pub throttle_pct: f64,
        pub radius_m: f64,
    }

    impl Inputs {
        /// `[lateral, longitudinal, collective, pedal, throttle]`, %.
        pub fn sticks(&self) -> [f64; 5] {
            [
                self.lateral_pct,
                self.longitudinal_pct,
                self.collective_pct,
                self.pedal_pct,
                self.throttle_pct,
            ]
        }

        pub fn with_sticks(mut self, s: &[f64; 5]) -> Self {
            self.lateral_pct = s[0];
            self.longitudinal_pct = s[1];
            self.collective_pct = s[2];
            self.pedal_pct = s[3];
            self.throttle_pct = s[4];
            self
        }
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

        /// Gravitational acceleration the model uses, m/s^2.
        fn gravity_m_per_s2(&self) -> f64 {
            crate::units::G0_M_PER_S2
        }

        /// Scalar descriptions of the configuration for the operating point (SI keys).
        fn describe(&self) -> Vec<(String, f64)> {
            Vec::new()
        }
    }
}

pub mod condition {
    //! The rigid-body state of a steady flight condition: velocities from airspeed, flight-path
    //! angle and sideslip; rates from the turn rate (steady coordinated-or-not turn, Euler rates
    //! phi_dot = theta_dot = 0).

    use crate::Vec3;

    use super::model::*;

    /// Angle of attack for which the velocity (airspeed V, sideslip beta) at attitude (phi, theta)
    /// climbs at flight-path angle gamma:
    /// `sin gamma = cos beta (sin theta cos alpha - cos phi cos theta sin alpha) - sin beta sin phi cos theta`.
    /// Returns `None` if no such alpha exists.
    pub fn angle_of_attack_rad(gamma: f64, beta: f64, phi: f64, theta: f64) -> Option<f64> {
        let k = (gamma.sin() + beta.sin() * phi.sin() * theta.cos()) / beta.cos();
        let (a, b) = (theta.sin(), phi.cos() * theta.cos());
        let r = a.hypot(b);
        if r == 0.0 || (k / r).abs() > 1.0 {
            return None;
        }
        Some((k / r).acos() - b.atan2(a))
    }

    /// Body state of the condition (position: the NED origin, at the reference altitude).
    pub fn body_state(
        airspeed_m_per_s: f64,
        gamma_rad: f64,
        beta_rad: f64,
        phi_rad: f64,
        theta_rad: f64,
        heading_rad: f64,
        turn_rate_rad_per_s: f64,
    ) -> Option<[f64; 12]> {
        let mut b = [0.0; 12];
        if airspeed_m_per_s > 0.0 {
            let alpha = angle_of_attack_rad(gamma_rad, beta_rad, phi_rad, theta_rad)?;
            b[U] = airspeed_m_per_s * alpha.cos() * beta_rad.cos();
            b[V] = airspeed_m_per_s * beta_rad.sin();
            b[W] = airspeed_m_per_s * alpha.sin() * beta_rad.cos();
        }
        let (sf, cf) = phi_rad.sin_cos();
        let (st, ct) = theta_rad.sin_cos();
        b[P] = -turn_rate_rad_per_s * st;
        b[Q] = turn_rate_rad_per_s * sf * ct;
        b[R] = turn_rate_rad_per_s * cf * ct;
        b[PHI] = phi_rad;
        b[THETA] = theta_rad;
        b[PSI] = heading_rad;
        // The NED origin is at the reference altitude (the vehicle's convention), so the trim
        // point sits at down = 0 and the altitude travels in the atmosphere.
        b[DOWN] = 0.0;
        Some(b)
    }

    /// Steady hub accelerations: no angular acceleration; specific force = omega x V - g (body);
    /// rotor speed constant (the periodic orbit freezes it, and at trim its rate is zero).
    pub fn steady_acceleration(body: &[f64; 12], g_m_per_s2: f64) -> HubAcceleration {
        let v = Vec3::new(body[U], body[V], body[W]);
        let w = Vec3::new(body[P], body[Q], body[R]);
        let (sf, cf) = body[PHI].sin_cos();
        let (st, ct) = body[THETA].sin_cos();
        let g_body = g_m_per_s2 * Vec3::new(-st, sf * ct, cf * ct);
        HubAcceleration {
            omega_dot_body_rad_per_s2: Vec3::zeros(),
            specific_force_body_m_per_s2: w.cross(&v) - g_body,
            rotor_omega_dot_rad_per_s2: 0.0,
        }
    }
}

pub mod periodic {
    //! The rotor's periodic steady state with the body (and rotor speed) frozen: fixed-step RK4
    //! on the rotor states (azimuth, flap, inflow), revolution by revolution, until the state at
    //! psi = 0 repeats; then revolution averages of the body and engine derivatives.

    use crate::rotor::RotorState;

    use super::model::*;

    /// Settings of the periodic solution.
    #[derive(Debug, Clone, Copy, PartialEq)]
    pub struct PeriodicOptions {
        pub steps_per_revolution: usize,
        pub max_revolutions: usize,
        /// Largest change over a revolution of any blade angle (rad), blade rate / Omega (rad)
        /// and inflow state (-) for the orbit to count as periodic.
        pub tolerance: f64,
    }

    impl Default for PeriodicOptions {
        fn default() -> Self {
            Self {
                steps_per_revolution: 72,
                max_revolutions: 60,
                tolerance: 1e-7,
            }
        }
    }

    /// A converged (or not) periodic orbit and its averages.
    #[derive(Debug, Clone, PartialEq)]
    pub struct Orbit {
        /// State at psi = 0 at the start of the last revolution.
        pub start: FlightState,
        /// Revolution averages of the body and engine derivatives.
        pub body_dot: [f64; 12],
        pub engine_dot: [f64; 3],
        pub observed: Observed,
        pub revolutions: usize,
        /// Change over the last revolution (the periodicity measure).
        pub defect: f64,
        pub periodic: bool,
    }

    fn axpy(x: &RotorState, k: &RotorState, h: f64) -> RotorState {
        let mut y = *x;
        y.psi += h * k.psi;
        for i in 0..4 {
            y.beta[i] += h * k.beta[i];
            y.beta_dot[i] += h * k.beta_dot[i];
        }
        for i in 0..3 {
            y.lambda[i] += h * k.lambda[i];
        }
        y
    }

    fn defect(a: &RotorState, b: &RotorState, omega: f64) -> f64 {
        let mut d: f64 = 0.0;
        for i in 0..4 {
            d = d.max((a.beta[i] - b.beta[i]).abs());
            d = d.max((a.beta_dot[i] - b.beta_dot[i]).abs() / omega);
        }
        for i in 0..3 {
            d = d.max((a.lambda[i] - b.lambda[i]).abs());
        }
        d
    }

    /// One RK4 step of the rotor states only; returns the first-stage derivative and outputs.
    pub fn rotor_step<M: FlightModel + ?Sized>(
        model: &M,
        x: &mut FlightState,
        u: &Inputs,
        atm: &Atmosphere,
        acc: &HubAcceleration,
        dt: f64,
    ) -> (FlightState, Observed) {
        let stage = |r: RotorState| {
            let mut s = *x;
            s.rotor = r;
            model.derivatives(&s, u, atm, acc)
        };
        let (k1, obs) = stage(x.rotor);
        let (k2, _) = stage(axpy(&x.rotor, &k1.rotor, 0.5 * dt));
        let (k3, _) = stage(axpy(&x.rotor, &k2.rotor, 0.5 * dt));
        let (k4, _) = stage(axpy(&x.rotor, &k3.rotor, dt));
        let mut r = x.rotor;
        r = axpy(&r, &k1.rotor, dt / 6.0);
        r = axpy(&r, &k2.rotor, dt / 3.0);
        r = axpy(&r, &k3.rotor, dt / 3.0);
        r = axpy(&r, &k4.rotor, dt / 6.0);
        x.rotor = r;
        (k1, obs)
    }

    /// Integrates from `x` (its rotor azimuth is reset to 0) to the periodic steady state.
    pub fn solve<M: FlightModel + ?Sized>(
        model: &M,
        x: &FlightState,
        u: &Inputs,
        atm: &Atmosphere,
        acc: &HubAcceleration,
        opts: &PeriodicOptions,
    ) -> Orbit {
        let omega = x.engine[OMEGA];
        let n = opts.steps_per_revolution;
        let dpsi = 2.0 * std::f64::consts::PI / n as f64;
        let dt = dpsi / omega;
        let mut s = *x;
        s.rotor.psi = 0.0;
        let mut orbit = Orbit {
            start: s,
            body_dot: [0.0; 12],
            engine_dot: [0.0; 3],
            observed: Observed::default(),
            revolutions: 0,
            defect: f64::INFINITY,
            periodic: false,
        };
        let w = 1.0 / n as f64;
        for rev in 1..=opts.max_revolutions {
            let start = s;
            let mut body_dot = [0.0; 12];
            let mut engine_dot = [0.0; 3];
            let mut observed = Observed::default();
            for j in 0..n {
                let (k1, obs) = rotor_step(model, &mut s, u, atm, acc, dt);
                // Snap the azimuth to the grid so it does not drift over many revolutions.
                s.rotor.psi = ((j + 1) % n) as f64 * dpsi;
                for (acc, k) in body_dot.iter_mut().zip(&k1.body) {
                    *acc += w * k;
                }
                for (acc, k) in engine_dot.iter_mut().zip(&k1.engine) {
                    *acc += w * k;
                }
                observed.accumulate(&obs, w);
            }
            let d = defect(&start.rotor, &s.rotor, omega);
            orbit = Orbit {
                start,
                body_dot,
                engine_dot,
                observed,
                revolutions: rev,
                defect: d,
                periodic: d < opts.tolerance,
            };
            if orbit.periodic || !d.is_finite() {
                break;
            }
        }
        orbit
    }

    /// `count` equally spaced states of one revolution from a periodic start state (psi = 0).
    pub fn samples<M: FlightModel + ?Sized>(
        model: &M,
        start: &FlightState,
        u: &Inputs,
        atm: &Atmosphere,
        acc: &HubAcceleration,
        steps_per_revolution: usize,
        count: usize,
    ) -> Vec<FlightState> {
        let steps_per_sample = (steps_per_revolution / count).max(1);
        let n = steps_per_sample * count;
        let dpsi = 2.0 * std::f64::consts::PI / n as f64;
        let dt = dpsi / start.engine[OMEGA];
        let mut s = *start;
        s.rotor.psi = 0.0;
        let mut out = Vec::with_capacity(count);
        for j in 0..n {
            if j % steps_per_sample == 0 {
                out.push(s);
            }
            rotor_step(model, &mut s, u, atm, acc, dt);
            s.rotor.psi = ((j + 1) % n) as f64 * dpsi;
        }
        out
    }
}

use serde::{Deserialize, Serialize};

use self::model::{Atmosphere, FlightModel, FlightState, Inputs, Observed};
use self::newton::{NewtonOptions, Outcome};
use self::periodic::{Orbit, PeriodicOptions};

/// How the lateral degree of freedom is fixed.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub enum LateralConstraint {
    /// Sideslip given; the bank angle phi is an unknown.
    Sideslip { sideslip_rad: f64 },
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
    pub lateral: LateralConstraint,
    pub heading_rad: f64,
    /// Steady turn rate (Euler psi_dot), rad/s; 0 for straight flight.
    pub turn_rate_rad_per_s: f64,
    pub altitude_m: f64,
    pub temperature_offset_k: f64,
    pub radius_m: f64,
}

impl TrimRequest {
    /// Straight and level flight at zero sideslip.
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

/// Settings of [`trim`].
#[derive(Debug, Clone, PartialEq)]
pub struct TrimOptions {
    pub periodic: PeriodicOptions,
    pub max_iterations: usize,
    /// Convergence: every revolution-averaged linear acceleration below this, m/s^2 ...
    pub linear_tolerance_m_per_s2: f64,
    /// ... and every angular acceleration below this, rad/s^2.
    pub angular_tolerance_rad_per_s2: f64,
    /// Engine equilibrium: each engine state's rate below this fraction of its value per second.
    pub engine_relative_tolerance_per_s: f64,
    pub min_airspeed_for_zero_bank_m_per_s: f64,
    /// Starting guess: sticks (lat, long, coll, ped, %) and attitudes / sideslip (rad).
    pub initial_sticks_pct: [f64; 4],
    pub initial_phi_or_beta_rad: f64,
    pub initial_theta_rad: f64,
}

impl Default for TrimOptions {
    fn default() -> Self {
        Self {
            periodic: PeriodicOptions::default(),
            max_iterations: 30,
            linear_tolerance_m_per_s2: 1e-3,
            angular_tolerance_rad_per_s2: 1e-3,
            engine_relative_tolerance_per_s: 1e-5,
            min_airspeed_for_zero_bank_m_per_s: 5.0,
            initial_sticks_pct: [50.0, 50.0, 50.0, 50.0],
            initial_phi_or_beta_rad: 0.0,
            initial_theta_rad: 0.0,
        }
    }
}

/// A trimmed (or failed) flight condition.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct TrimResult {
    pub request: TrimRequest,
    /// Sticks and throttle at trim, %, with the radius.
    pub inputs: Inputs,
    pub phi_rad: f64,
    pub theta_rad: f64,
    pub sideslip_rad: f64,
    /// The full state with the rotor on its periodic orbit at psi = 0.
    pub state: FlightState,
    /// Revolution-averaged [u_dot v_dot w_dot (m/s^2), p_dot q_dot r_dot (rad/s^2),
    /// Omega_dot (rad/s^2), chi_f_dot, Q_e_dot (per s)].
    pub residual: [f64; 9],
    /// Revolution averages of the observed quantities.
    pub observed: Observed,
    pub iterations: usize,
    /// Rotor revolutions of the last periodic solution and its defect.
    pub rotor_revolutions: usize,
    pub rotor_defect: f64,
    pub converged: bool,
    /// Why it did not converge, or notes (e.g. zero-bank request in hover).
    pub message: String,
}

/// Errors of the trim that are not a failure to converge (which is reported in the result).
#[derive(Debug, thiserror::Error)]
pub enum TrimError {
    #[error("invalid trim request: {0}")]
    InvalidRequest(String),
    #[error("trim did not converge: {0}")]
    NotConverged(String),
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
    pub fn ensure_converged(&self) -> Result<&Self, TrimError> {
        if self.converged {
            Ok(self)
        } else {
            Err(TrimError::NotConverged(self.message.clone()))
        }
    }
}

/// Unknowns of the rigid-body stage: [lat, long, coll, ped, phi or beta, theta].
struct Setup<'a, M: FlightModel + ?Sized> {
    model: &'a M,
    req: &'a TrimRequest,
    atm: Atmosphere,
    zero_bank: bool,
    sideslip_rad: f64,
}

impl<M: FlightModel + ?Sized> Setup<'_, M> {
    /// (phi, theta, beta) for the unknown vector.
    fn attitude(&self, x: &[f64]) -> (f64, f64, f64) {
        if self.zero_bank {
            (0.0, x[5], x[4])
        } else {
            (x[4], x[5], self.sideslip_rad)
        }
    }

    fn state(&self, x: &[f64], base: &FlightState) -> Result<FlightState, String> {
        let (phi, theta, beta) = self.attitude(x);
        let r = self.req;
        let body = condition::body_state(
            r.airspeed_m_per_s,
            r.flight_path_angle_rad,
            beta,
            phi,
            theta,
            r.heading_rad,
            r.turn_rate_rad_per_s,
        )
        .ok_or_else(|| {
            format!(
                "no angle of attack gives flight-path angle {:.2} deg at phi {:.2}, theta {:.2} deg",
                r.flight_path_angle_rad.to_degrees(),
                phi.to_degrees(),
                theta.to_degrees()
            )
        })?;
        let mut s = *base;
        s.body = body;
        Ok(s)
    }

    fn orbit(
        &self,
        x: &[f64],
        base: &FlightState,
        inputs: &Inputs,
        opts: &PeriodicOptions,
    ) -> Result<Orbit, String> {
        let s = self.state(x, base)?;
        let acc = condition::steady_acceleration(&s.body, self.model.gravity_m_per_s2());
        let u = Inputs {
            lateral_pct: x[0],
            longitudinal_pct: x[1],
            collective_pct: x[2],
            pedal_pct: x[3],
            ..*inputs
        };
        Ok(periodic::solve(self.model, &s, &u, &self.atm, &acc, opts))
    }
}

/// Trims `model` for `req`: Newton on the revolution-averaged body accelerations over
/// (lat, long, coll, ped, phi or beta, theta), the rotor on its periodic orbit at each evaluation;
/// then the engine states and throttle for equilibrium at nominal rotor speed; repeated until
/// both hold. Non-convergence is reported in the result (`converged = false`, `message`).
pub fn trim<M: FlightModel + ?Sized>(
    model: &M,
    req: &TrimRequest,
    opts: &TrimOptions,
) -> Result<TrimResult, TrimError> {
    if req.airspeed_m_per_s.is_nan()
        || req.airspeed_m_per_s < 0.0
        || !req.airspeed_m_per_s.is_finite()
    {
        return Err(TrimError::InvalidRequest(format!(
            "airspeed {} m/s",
            req.airspeed_m_per_s
        )));
    }
    if req.radius_m.is_nan() || req.radius_m <= 0.0 {
        return Err(TrimError::InvalidRequest(format!(
            "radius {} m",
            req.radius_m
        )));
    }
    let mut message = String::new();
    let (zero_bank, sideslip_rad) = match req.lateral {
        LateralConstraint::Sideslip { sideslip_rad } => (false, sideslip_rad),
        LateralConstraint::ZeroBank
            if req.airspeed_m_per_s < opts.min_airspeed_for_zero_bank_m_per_s =>
        {
            message
                .push_str("zero bank requested at low speed: trimmed at zero sideslip instead; ");
            (false, 0.0)
        }
        LateralConstraint::ZeroBank => (true, 0.0),
    };
    let setup = Setup {
        model,
        req,
        atm: Atmosphere {
            altitude_m: req.altitude_m,
            temperature_offset_k: req.temperature_offset_k,
        },
        zero_bank,
        sideslip_rad,
    };
    let omega = model.nominal_rotor_speed_rad_per_s();
    let (engine_guess, throttle_guess) = model.engine_guess();
    let mut base = FlightState {
        engine: engine_guess,
        ..FlightState::default()
    };
    base.engine[model::OMEGA] = omega;
    let mut inputs = Inputs {
        lateral_pct: opts.initial_sticks_pct[0],
        longitudinal_pct: opts.initial_sticks_pct[1],
        collective_pct: opts.initial_sticks_pct[2],
        pedal_pct: opts.initial_sticks_pct[3],
        throttle_pct: throttle_guess,
        radius_m: req.radius_m,
    };
    let mut x = vec![
        inputs.lateral_pct,
        inputs.longitudinal_pct,
        inputs.collective_pct,
        inputs.pedal_pct,
        opts.initial_phi_or_beta_rad,
        opts.initial_theta_rad,
    ];
    let body_opts = NewtonOptions {
        max_iterations: opts.max_iterations,
        tolerance: 1.0,
        jacobian_step: vec![0.1, 0.1, 0.1, 0.1, 1e-3, 1e-3],
        max_step: vec![10.0, 10.0, 10.0, 10.0, 0.1, 0.1],
        residual_scale: vec![
            opts.linear_tolerance_m_per_s2,
            opts.linear_tolerance_m_per_s2,
            opts.linear_tolerance_m_per_s2,
            opts.angular_tolerance_rad_per_s2,
            opts.angular_tolerance_rad_per_s2,
            opts.angular_tolerance_rad_per_s2,
        ],
        lower: vec![0.0, 0.0, 0.0, 0.0, -1.0, -1.0],
        upper: vec![100.0, 100.0, 100.0, 100.0, 1.0, 1.0],
        line_search_halvings: 6,
    };
    let mut iterations = 0;
    let mut last: Option<(Orbit, newton::NewtonReport)> = None;
    // The engine does not act on the body with the rotor speed frozen, but its torque reaction
    // might in a given model: alternate the two stages until both hold (normally twice).
    for _outer in 0..3 {
        // Warm start: each evaluation begins from the last periodic rotor state.
        let warm = std::cell::RefCell::new(base);
        let mut fail: Option<String> = None;
        let body = |xv: &[f64], r: &mut [f64]| -> Result<(), String> {
            let start = *warm.borrow();
            let orbit = setup.orbit(xv, &start, &inputs, &opts.periodic)?;
            if orbit.start.rotor.beta.iter().all(|b| b.is_finite()) {
                warm.borrow_mut().rotor = orbit.start.rotor;
            }
            r.copy_from_slice(&orbit.body_dot[..6]);
            if !orbit.periodic {
                fail.get_or_insert_with(|| {
                    format!(
                        "rotor not periodic after {} revolutions (defect {:.2e})",
                        orbit.revolutions, orbit.defect
                    )
                });
            }
            Ok(())
        };
        let rep = newton::solve(body, &x, &body_opts).map_err(TrimError::InvalidRequest)?;
        iterations += rep.iterations;
        x.clone_from(&rep.x);
        base = *warm.borrow();
        inputs.lateral_pct = x[0];
        inputs.longitudinal_pct = x[1];
        inputs.collective_pct = x[2];
        inputs.pedal_pct = x[3];

        // Engine stage on the fixed orbit: unknowns [throttle, chi_f, Q_e].
        let orbit = setup
            .orbit(&x, &base, &inputs, &opts.periodic)
            .map_err(TrimError::InvalidRequest)?;
        let samples = periodic::samples(
            model,
            &orbit.start,
            &inputs,
            &setup.atm,
            &condition::steady_acceleration(&orbit.start.body, model.gravity_m_per_s2()),
            opts.periodic.steps_per_revolution,
            opts.periodic.steps_per_revolution,
        );
        let acc = condition::steady_acceleration(&orbit.start.body, model.gravity_m_per_s2());
        let (mut e_guess, tht_guess) = model.engine_for_load(omega, orbit.observed.load_power_w);
        e_guess[model::OMEGA] = omega;
        let scale: Vec<f64> = (0..3)
            .map(|i| opts.engine_relative_tolerance_per_s * e_guess[i].abs().max(1e-3))
            .collect();
        let engine = |e: &[f64], r: &mut [f64]| -> Result<(), String> {
            let u = Inputs {
                throttle_pct: e[0],
                ..inputs
            };
            r.fill(0.0);
            let w = 1.0 / samples.len() as f64;
            for s in &samples {
                let mut s = *s;
                s.engine[1] = e[1];
                s.engine[2] = e[2];
                let (d, _) = model.derivatives(&s, &u, &setup.atm, &acc);
                for (ri, di) in r.iter_mut().zip(&d.engine) {
                    *ri += w * di;
                }
            }
            Ok(())
        };
        let e0 = [tht_guess, e_guess[1], e_guess[2]];
        let engine_opts = NewtonOptions {
            max_iterations: 20,
            tolerance: 1.0,
            jacobian_step: vec![
                0.05,
                1e-4 * e0[1].abs().max(1e-3),
                1e-4 * e0[2].abs().max(1e-3),
            ],
            max_step: vec![
                20.0,
                0.5 * e0[1].abs().max(1e-3),
                0.5 * e0[2].abs().max(1.0),
            ],
            residual_scale: scale,
            lower: vec![0.0, f64::NEG_INFINITY, f64::NEG_INFINITY],
            upper: vec![100.0, f64::INFINITY, f64::INFINITY],
            line_search_halvings: 6,
        };
        let erep = newton::solve(engine, &e0, &engine_opts).map_err(TrimError::InvalidRequest)?;
        inputs.throttle_pct = erep.x[0];
        base.engine[1] = erep.x[1];
        base.engine[2] = erep.x[2];

        // Final evaluation with everything in place.
        let orbit = setup
            .orbit(&x, &base, &inputs, &opts.periodic)
            .map_err(TrimError::InvalidRequest)?;
        let body_ok = (0..6).all(|i| (orbit.body_dot[i] / body_opts.residual_scale[i]).abs() < 1.0);
        let engine_ok = erep.converged();
        let mut rep = rep;
        if let Some(f) = fail.take() {
            if !orbit.periodic {
                message.push_str(&f);
                message.push_str("; ");
            }
        }
        rep.outcome = if body_ok {
            Outcome::Converged
        } else {
            rep.outcome
        };
        last = Some((orbit, rep));
        if body_ok && engine_ok {
            break;
        }
    }
    let (orbit, rep) = last.expect("the outer loop runs at least once");
    let (phi, theta, beta) = setup.attitude(&x);
    let mut residual = [0.0; 9];
    residual[..6].copy_from_slice(&orbit.body_dot[..6]);
    residual[6..].copy_from_slice(&orbit.engine_dot);
    let body_ok = rep.outcome == Outcome::Converged;
    let engine_ok = (0..3).all(|i| {
        orbit.engine_dot[i].abs()
            < opts.engine_relative_tolerance_per_s * orbit.start.engine[i].abs().max(1e-3)
    });
    let converged = body_ok && engine_ok && orbit.periodic;
    if !body_ok {
        message.push_str(&format!(
            "rigid-body accelerations not zeroed ({:?} after {} iterations, largest scaled residual {:.3e}); ",
            rep.outcome, iterations, rep.scaled_norm
        ));
    }
    if !orbit.periodic {
        message.push_str(&format!(
            "rotor orbit not periodic (defect {:.2e}); ",
            orbit.defect
        ));
    }
    if !engine_ok {
        if inputs.throttle_pct >= 100.0 - 1e-9 {
            message.push_str(&format!(
                "engine not in equilibrium: full throttle cannot supply the {:.0} kW the drive train needs; ",
                orbit.observed.load_power_w / 1e3
            ));
        } else {
            message.push_str("engine not in equilibrium; ");
        }
    }
    let mut state = orbit.start;
    state.rotor.psi = 0.0;
    Ok(TrimResult {
        request: *req,
        inputs,
        phi_rad: phi,
        theta_rad: theta,
        sideslip_rad: beta,
        state,
        residual,
        observed: orbit.observed,
        iterations,
        rotor_revolutions: orbit.revolutions,
        rotor_defect: orbit.defect,
        converged,
        message: message.trim_end_matches("; ").to_string(),
    })
}

mod vehicle_model {
    //! The assembled vehicle as a [`FlightModel`]: conversions between the flat state and the
    //! vehicle's own types; no physics here.

    use super::model::{Atmosphere, FlightModel, FlightState, HubAcceleration, Inputs, Observed};
    use crate::engine::EngineState;
    use crate::rigid_body::BodyState;
    use crate::vehicle::{AccelEstimate, Controls, Environment, RotorModel, Vehicle, VehicleState};
    use crate::Vec3;

    fn to_vehicle(x: &FlightState) -> VehicleState {
        let b = &x.body;
        VehicleState {
            body: BodyState {
                u: b[0],
                v: b[1],
                w: b[2],
                p: b[3],
                q: b[4],
                r: b[5],
                phi: b[6],
                theta: b[7],
                psi: b[8],
                north_m: b[9],
                east_m: b[10],
                down_m: b[11],
            },
            rotor: x.rotor,
            engine: EngineState {
                omega_rad_per_s: x.engine[0],
                fuel_flow_kg_per_s: x.engine[1],
                engine_torque_nm: x.engine[2],
            },
        }
    }

    fn from_vehicle(x: &VehicleState) -> FlightState {
        let b = &x.body;
        FlightState {
            body: [
                b.u, b.v, b.w, b.p, b.q, b.r, b.phi, b.theta, b.psi, b.north_m, b.east_m, b.down_m,
            ],
            rotor: x.rotor,
            engine: [
                x.engine.omega_rad_per_s,
                x.engine.fuel_flow_kg_per_s,
                x.engine.engine_torque_nm,
            ],
        }
    }

    impl FlightState {
        /// The vehicle's own state type.
        pub fn to_vehicle_state(&self) -> VehicleState {
            to_vehicle(self)
        }

        pub fn from_vehicle_state(x: &VehicleState) -> Self {
            from_vehicle(x)
        }
    }

    impl Inputs {
        /// The vehicle's control type (radius rate zero: trim is steady).
        pub fn to_controls(&self) -> Controls {
            Controls {
                lateral_pct: self.lateral_pct,
                longitudinal_pct: self.longitudinal_pct,
                collective_pct: self.collective_pct,
                pedal_pct: self.pedal_pct,
                throttle_pct: self.throttle_pct,
                radius_m: self.radius_m,
                radius_dot_m_per_s: 0.0,
            }
        }
    }

    impl<R: RotorModel> FlightModel for Vehicle<R> {
        fn derivatives(
            &self,
            x: &FlightState,
            u: &Inputs,
            atmosphere: &Atmosphere,
            acceleration: &HubAcceleration,
        ) -> (FlightState, Observed) {
            let env = Environment {
                altitude_m: atmosphere.altitude_m,
                temperature_offset_k: atmosphere.temperature_offset_k,
                wind_ned_m_per_s: Vec3::zeros(),
            };
            let acc = AccelEstimate {
                omega_dot_body_rad_per_s2: acceleration.omega_dot_body_rad_per_s2,
                specific_force_body_m_per_s2: acceleration.specific_force_body_m_per_s2,
                rotor_omega_dot_rad_per_s2: acceleration.rotor_omega_dot_rad_per_s2,
            };
            let (dx, o) = Vehicle::derivatives(self, &to_vehicle(x), &u.to_controls(), &env, &acc);
            let observed = Observed {
                theta0_rad: o.theta0_rad,
                theta1s_rad: o.theta1s_rad,
                theta1c_rad: o.theta1c_rad,
                theta0_tr_rad: o.theta0_tr_rad,
                thrust_n: o.thrust_n,
                torque_nm: o.torque_nm,
                power_induced_w: o.power_induced_w,
                power_profile_w: o.power_profile_w,
                power_total_w: o.power_total_w,
                tail_thrust_n: o.tail_rotor_thrust_n,
                tail_power_w: o.tail_rotor_power_w,
                load_power_w: o.load_torque_nm * o.rotor_speed_rad_per_s,
                omega_dot_body_rad_per_s2: o.omega_dot_body_rad_per_s2.into(),
                specific_force_body_m_per_s2: o.specific_force_body_m_per_s2.into(),
                radius_clamped: o.radius_clamped,
            };
            (from_vehicle(&dx), observed)
        }

        fn nominal_rotor_speed_rad_per_s(&self) -> f64 {
            self.rotor_layout().omega_nominal_rad_per_s
        }

        fn engine_guess(&self) -> ([f64; 3], f64) {
            // About the study's 40 kt power (1,200 hp main rotor plus tail rotor and accessories).
            self.engine_for_load(
                self.nominal_rotor_speed_rad_per_s(),
                1400.0 * crate::units::HP_TO_W,
            )
        }

        fn engine_for_load(&self, omega_rad_per_s: f64, load_power_w: f64) -> ([f64; 3], f64) {
            let e = self.engine().steady_state(omega_rad_per_s, load_power_w);
            (
                [e.omega_rad_per_s, e.fuel_flow_kg_per_s, e.engine_torque_nm],
                self.engine().throttle_for_power_pct(load_power_w),
            )
        }

        fn describe(&self) -> Vec<(String, f64)> {
            let c = self.config();
            vec![
                ("gross_weight_kg".into(), c.gross_weight_kg),
                ("cg_fs_in".into(), c.cg_fs_in),
                ("cg_wl_in".into(), c.cg_wl_in),
            ]
        }
    }
}
