//! The rotor's periodic steady state with the body (and rotor speed) frozen: fixed-step RK4
//! on the rotor states (azimuth, flap, inflow), revolution by revolution, until the state at
//! psi = 0 repeats; then revolution averages of the body and engine derivatives.

use crate::rotor::RotorState;
use crate::state::{body, engine};

use super::model::*;

/// Settings of the periodic solution.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PeriodicOptions {
    /// RK4 steps per revolution. 72 (5 deg): the rotor's revolution averages are converged in the
    /// azimuth step up to 20 deg and RK4 is stable on the flap stops' spring to about 40 deg
    /// (`crates/uh60/docs/rotor.md`); 5 deg leaves a margin for both.
    pub steps_per_revolution: usize,
    /// Revolutions integrated before the orbit is declared not periodic. 60: a warm-started
    /// evaluation needs one or two, a cold start some ten; the limit bounds the cost of an orbit
    /// that does not settle.
    pub max_revolutions: usize,
    /// Largest change over a revolution of any blade angle (rad), blade rate / Omega (rad)
    /// and inflow state (-) for the orbit to count as periodic. 1e-7: the averaged
    /// accelerations then carry errors far below the trim tolerance.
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
    pub body_dot: [f64; body::LEN],
    /// Revolution averages of the engine derivatives (Omega_dot rad/s^2, chi_f_dot kg/s^2,
    /// Q_e_dot N m/s).
    pub engine_dot: [f64; engine::LEN],
    /// Revolution averages of the observed quantities over the last revolution.
    pub observed: Observed,
    /// Revolutions integrated.
    pub revolutions: usize,
    /// Change over the last revolution (the periodicity measure).
    pub defect: f64,
    /// The defect is below [`PeriodicOptions::tolerance`].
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

/// One RK4 step of `dt` seconds of the rotor states only (body and engine frozen); returns the
/// first-stage derivative and outputs.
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

/// Integrates from `x` (its rotor azimuth is reset to 0) to the periodic steady state, at most
/// `opts.max_revolutions` revolutions at the rotor speed of `x`. Not settling is no error: the
/// orbit says so (`periodic` false; stopped early when the defect is not finite).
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
        body_dot: [0.0; body::LEN],
        engine_dot: [0.0; engine::LEN],
        observed: Observed::default(),
        revolutions: 0,
        defect: f64::INFINITY,
        periodic: false,
    };
    let w = 1.0 / n as f64;
    for rev in 1..=opts.max_revolutions {
        let start = s;
        let mut body_dot = [0.0; body::LEN];
        let mut engine_dot = [0.0; engine::LEN];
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

/// `count` equally spaced states of one revolution from a periodic start state (psi = 0),
/// integrated with `steps_per_revolution` RK4 steps (rounded down to a multiple of `count`, at
/// least one per sample).
///
/// # Panics
/// If `count` is zero.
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
