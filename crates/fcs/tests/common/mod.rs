//! Test plants: the reduced linear model itself as the plant, closed with the controller and
//! integrated with RK4 in continuous time (or stepped with the discrete law).
#![allow(dead_code)]

use fcs::inversion::{idx, Matrix8, Vector8, STATE_NAMES};
use fcs::{Commands, Controller, ControllerState, Inputs, Measurements, Sticks, N_STATES};
use lti::{DMatrix, InputGroup, LinearModel, OperatingPoint, Signal};
use nalgebra::SMatrix;

pub const G: f64 = 9.80665;
pub const OMEGA_REF: f64 = 27.0;

/// A plant description: matrices in canonical order and the trim.
#[derive(Clone)]
pub struct Plant {
    pub a: Matrix8,
    pub b1: SMatrix<f64, 8, 4>,
    pub b2: Vector8,
    pub x0: Vector8,
    pub radius0_m: f64,
}

impl Plant {
    /// The plant as an `lti::LinearModel` (what the controller loads).
    pub fn linear_model(&self) -> LinearModel {
        let states = STATE_NAMES
            .iter()
            .zip(["m/s", "m/s", "m/s", "rad/s", "rad/s", "rad/s", "rad", "rad"])
            .map(|(n, u)| Signal::new(*n, u))
            .collect();
        let a = DMatrix::from_fn(8, 8, |i, j| self.a[(i, j)]);
        let op = OperatingPoint {
            description: "test plant".into(),
            conditions: Default::default(),
            state_trim: self.x0.iter().copied().collect(),
            output_trim: vec![],
        };
        LinearModel::new(states, vec![], a, DMatrix::zeros(0, 8), op)
            .unwrap()
            .with_input_group(InputGroup {
                name: "controls".into(),
                inputs: ["delta_lat", "delta_long", "delta_coll", "delta_ped"]
                    .iter()
                    .map(|n| Signal::new(*n, "%"))
                    .collect(),
                trim: vec![50.0, 50.0, 50.0, 50.0],
                b: DMatrix::from_fn(8, 4, |i, j| self.b1[(i, j)]),
                d: DMatrix::zeros(0, 4),
            })
            .unwrap()
            .with_input_group(InputGroup {
                name: "radius".into(),
                inputs: vec![Signal::new("R_span", "m")],
                trim: vec![self.radius0_m],
                b: DMatrix::from_fn(8, 1, |i, _| self.b2[i]),
                d: DMatrix::zeros(0, 1),
            })
            .unwrap()
    }
}

/// Rigid-body kinematic rows (phi' and theta' linearised about phi0, theta0; gravity in the
/// force rows) shared by both plants.
fn kinematics(a: &mut Matrix8, x0: &Vector8) {
    let (phi0, theta0) = (x0[idx::PHI], x0[idx::THETA]);
    let t = theta0.tan();
    a[(idx::PHI, idx::P)] = 1.0;
    a[(idx::PHI, idx::Q)] = phi0.sin() * t;
    a[(idx::PHI, idx::R)] = phi0.cos() * t;
    a[(idx::THETA, idx::Q)] = phi0.cos();
    a[(idx::THETA, idx::R)] = -phi0.sin();
    a[(idx::U, idx::THETA)] = -G * theta0.cos();
    a[(idx::V, idx::PHI)] = G * phi0.cos() * theta0.cos();
    a[(idx::W, idx::THETA)] = -G * theta0.sin();
}

/// A made-up helicopter-like model at 40 kt, level attitude (theta0 = phi0 = 0): speed, flap
/// and control cross-coupling of realistic sign and size.
pub fn cruise_plant() -> Plant {
    let u0 = 20.6;
    let x0 = Vector8::from_column_slice(&[u0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]);
    let mut a = Matrix8::zeros();
    kinematics(&mut a, &x0);
    use idx::*;
    // Force rows (1/s) and the velocity-axis rotation terms.
    a[(U, U)] = -0.02;
    a[(U, W)] = 0.03;
    a[(U, Q)] = 0.4;
    a[(V, V)] = -0.05;
    a[(V, P)] = -0.3;
    a[(V, R)] = -u0;
    a[(W, U)] = -0.06;
    a[(W, W)] = -0.7;
    a[(W, Q)] = u0;
    // Moment rows: damping, speed stability, roll/pitch cross-coupling from flapping.
    a[(P, V)] = -0.06;
    a[(P, W)] = 0.01;
    a[(P, P)] = -3.5;
    a[(P, Q)] = -1.9;
    a[(P, R)] = 0.3;
    a[(Q, U)] = 0.012;
    a[(Q, W)] = 0.015;
    a[(Q, P)] = 0.6;
    a[(Q, Q)] = -1.1;
    a[(R, V)] = 0.03;
    a[(R, P)] = -0.25;
    a[(R, R)] = -0.6;
    let mut b1 = SMatrix::<f64, 8, 4>::zeros();
    // Columns: lat, long, coll, ped (per %).
    b1[(U, 1)] = -0.08;
    b1[(U, 2)] = 0.03;
    b1[(V, 0)] = 0.05;
    b1[(V, 3)] = -0.04;
    b1[(W, 2)] = -0.25;
    b1[(W, 1)] = 0.02;
    b1[(P, 0)] = 0.17;
    b1[(P, 1)] = 0.02;
    b1[(P, 2)] = 0.015;
    b1[(P, 3)] = -0.07;
    b1[(Q, 0)] = -0.01;
    b1[(Q, 1)] = -0.045;
    b1[(Q, 2)] = 0.012;
    b1[(R, 0)] = 0.01;
    b1[(R, 2)] = 0.03;
    b1[(R, 3)] = 0.05;
    // Radius: a longer rotor lifts (w' < 0) and yaws the nose through torque.
    let mut b2 = Vector8::zeros();
    b2[W] = -1.2;
    b2[U] = 0.05;
    b2[Q] = 0.08;
    b2[R] = -0.15;
    Plant {
        a,
        b1,
        b2,
        x0,
        radius0_m: 8.16864,
    }
}

/// A hover model in the manner of J-GenHel's UH-60A (rate damping and control power from its
/// published derivative tables, `jgenhel_rate_derivatives.csv` and `jgenhel_control_power.csv`
/// at 0 kt), trimmed nose-up and rolled left as a hovering UH-60A is.
pub fn hover_plant() -> Plant {
    let x0 = Vector8::from_column_slice(&[0.0, 0.0, 0.0, 0.0, 0.0, 0.0, -0.03, 0.08]);
    let mut a = Matrix8::zeros();
    kinematics(&mut a, &x0);
    use idx::*;
    a[(U, U)] = -0.015;
    a[(V, V)] = -0.047;
    a[(W, W)] = -0.275;
    a[(P, P)] = -6.00;
    a[(P, Q)] = -1.89;
    a[(P, R)] = 0.65;
    a[(Q, P)] = 0.63;
    a[(Q, Q)] = -0.80;
    a[(Q, R)] = -0.52;
    a[(R, P)] = -0.24;
    a[(R, Q)] = -0.41;
    a[(R, R)] = -0.75;
    a[(P, V)] = -0.085;
    a[(R, V)] = 0.027;
    a[(Q, U)] = 0.0016;
    let mut b1 = SMatrix::<f64, 8, 4>::zeros();
    b1[(P, 0)] = 0.169;
    b1[(Q, 1)] = 0.038;
    b1[(R, 3)] = 0.046;
    b1[(P, 3)] = -0.072;
    b1[(W, 2)] = -0.3;
    b1[(R, 2)] = 0.035;
    b1[(U, 1)] = -0.06;
    b1[(V, 0)] = 0.06;
    let mut b2 = Vector8::zeros();
    b2[W] = -1.5;
    b2[R] = -0.2;
    Plant {
        a,
        b1,
        b2,
        x0,
        radius0_m: 8.16864,
    }
}

pub fn trim_sticks() -> Sticks {
    Sticks::new(50.0, 50.0, 50.0, 50.0, 60.0)
}

/// Plant + controller state for the continuous closed loop.
#[derive(Clone, Copy)]
pub struct Loop {
    pub dx: Vector8,
    /// Altitude increment (m), integrated from the measured V_Z.
    pub dh_m: f64,
    pub ctrl: ControllerState,
}

/// Measurements of the linear plant as the vehicle publishes them: total states and the
/// heading-frame ground speeds from the rigid-body kinematics.
pub fn measure(p: &Plant, dx: &Vector8, dh_m: f64, radius_m: f64) -> Measurements {
    Measurements::of_reduced_state(&(p.x0 + dx), 61.0 + dh_m, OMEGA_REF, radius_m)
}

pub fn inputs(p: &Plant, l: &Loop, commands: Commands, radius_m: f64) -> Inputs {
    Inputs {
        measurements: measure(p, &l.dx, l.dh_m, radius_m),
        trim: trim_sticks(),
        commands,
        ..Inputs::default()
    }
}

/// Plant increment rate for the (limited) sticks and an extra body-w disturbance (m/s^2).
pub fn plant_rate(p: &Plant, dx: &Vector8, sticks: &Sticks, radius_m: f64, dw: f64) -> Vector8 {
    let du = sticks.flight_vector() - trim_sticks().flight_vector();
    let mut r = p.a * dx + p.b1 * du + p.b2 * (radius_m - p.radius0_m);
    r[idx::W] += dw;
    r
}

fn rate(p: &Plant, c: &Controller, l: &Loop, commands: Commands, radius_m: f64, dw: f64) -> Loop {
    let inp = inputs(p, l, commands, radius_m);
    let ev = c.evaluate(&l.ctrl, &inp);
    Loop {
        dx: plant_rate(p, &l.dx, &ev.output.sticks_pct, radius_m, dw),
        dh_m: inp.measurements.ground_speed_vertical_m_per_s,
        ctrl: ev.rates,
    }
}

fn axpy(l: &Loop, k: &Loop, h: f64) -> Loop {
    let a = l.ctrl.to_array();
    let b = k.ctrl.to_array();
    let mut c = [0.0; N_STATES];
    for i in 0..N_STATES {
        c[i] = a[i] + h * b[i];
    }
    Loop {
        dx: l.dx + k.dx * h,
        dh_m: l.dh_m + h * k.dh_m,
        ctrl: ControllerState::from_array(&c),
    }
}

/// One RK4 step of the continuous closed loop; commands, radius and disturbance are functions
/// of time.
pub fn rk4_step(
    p: &Plant,
    c: &Controller,
    l: &Loop,
    t: f64,
    h: f64,
    env: &dyn Fn(f64) -> (Commands, f64, f64),
) -> Loop {
    let f = |tt: f64, s: &Loop| {
        let (cmd, r, dw) = env(tt);
        rate(p, c, s, cmd, r, dw)
    };
    let k1 = f(t, l);
    let k2 = f(t + h / 2.0, &axpy(l, &k1, h / 2.0));
    let k3 = f(t + h / 2.0, &axpy(l, &k2, h / 2.0));
    let k4 = f(t + h, &axpy(l, &k3, h));
    let mut out = *l;
    for (k, w) in [(k1, 1.0), (k2, 2.0), (k3, 2.0), (k4, 1.0)] {
        out = axpy(&out, &k, h * w / 6.0);
    }
    out
}

/// 2nd-order filter unit-step response (underdamped), closed form.
pub fn second_order_step(omega_n: f64, zeta: f64, t: f64) -> f64 {
    let wd = omega_n * (1.0 - zeta * zeta).sqrt();
    1.0 - (-zeta * omega_n * t).exp()
        * ((wd * t).cos() + zeta / (1.0 - zeta * zeta).sqrt() * (wd * t).sin())
}

/// 1st-order unit-step response, closed form.
pub fn first_order_step(tau: f64, t: f64) -> f64 {
    1.0 - (-t / tau).exp()
}
