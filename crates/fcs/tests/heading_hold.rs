//! Heading hold of the yaw axis on the reduced linear cruise model as the plant (level trim,
//! phi0 = theta0 = 0, so psi' = r to first order), with a constant yaw-moment disturbance `d`
//! (rad/s^2) added to r'.
//!
//! With the inversion exact the yaw axis is `r' = nu_r + d`, `psi' = r`, and with the pilot's
//! yaw-rate command zero `nu_r = K_P e_r + K_I int e_r`, `e_r = K_psi (psi_hold - psi) - r`.
//! Eliminating: `(s^3 + K_P s^2 + (K_I + K_P K_psi) s + K_I K_psi) psi = s D(s)`. For a step
//! `d` the final heading is 0 for `K_psi > 0`, and `d / K_I` for `K_psi = 0` (the pure PI:
//! `K_I int e_r = -d` with `int e_r = -(psi - psi_hold)`). Routh: stable for
//! `0 < K_psi < K_P K_I / (K_I - K_P^2)` (when `K_I > K_P^2`).

mod common;

use common::*;
use fcs::inversion::{idx, Vector8};
use fcs::{
    Commands, Controller, ControllerState, Gains, HeadingHold, InversionModel, Options, N_STATES,
};
use nalgebra::{Complex, DMatrix, Matrix3};

const D_YAW: f64 = 0.02;

fn controller(p: &Plant, heading_gain: f64) -> Controller {
    let model = InversionModel::from_linear_model(&p.linear_model()).unwrap();
    let gains = Gains {
        yaw_heading_gain_per_s: heading_gain,
        ..Gains::default()
    };
    let options = Options {
        outer_loop: false,
        ..Options::default()
    };
    Controller::new(model, gains, options).unwrap()
}

/// Closed-loop state: plant increments, controller states, heading (rad).
type Z = (Vector8, [f64; N_STATES], f64);

fn rate(p: &Plant, c: &Controller, z: &Z) -> Z {
    let (dx, s, psi) = z;
    let l = Loop {
        dx: *dx,
        dh_m: 0.0,
        ctrl: ControllerState::from_array(s),
    };
    let mut inp = inputs(p, &l, Commands::default(), p.radius0_m);
    inp.measurements.psi_rad = *psi;
    let hold = HeadingHold {
        psi_hold_rad: 0.0,
        engaged: true,
    };
    let ev = c.evaluate_with_heading(&l.ctrl, &hold, &inp);
    let mut xdot = plant_rate(p, dx, &ev.output.sticks_pct, p.radius0_m, 0.0);
    xdot[idx::R] += D_YAW;
    let x = p.x0 + dx;
    let (phi, theta) = (x[idx::PHI], x[idx::THETA]);
    let psi_dot = (x[idx::Q] * phi.sin() + x[idx::R] * phi.cos()) / theta.cos();
    (xdot, ev.rates.to_array(), psi_dot)
}

fn axpy(z: &Z, k: &Z, h: f64) -> Z {
    let mut s = z.1;
    for (a, b) in s.iter_mut().zip(&k.1) {
        *a += h * b;
    }
    (z.0 + k.0 * h, s, z.2 + h * k.2)
}

/// Heading (rad) after `t_end_s` from trim with psi_hold = 0; RK4, h = 5 ms.
fn final_heading(heading_gain: f64, t_end_s: f64) -> f64 {
    let p = cruise_plant();
    let c = controller(&p, heading_gain);
    let h = 5e-3;
    let mut z: Z = (Vector8::zeros(), [0.0; N_STATES], 0.0);
    for _ in 0..(t_end_s / h).round() as usize {
        let k1 = rate(&p, &c, &z);
        let k2 = rate(&p, &c, &axpy(&z, &k1, h / 2.0));
        let k3 = rate(&p, &c, &axpy(&z, &k2, h / 2.0));
        let k4 = rate(&p, &c, &axpy(&z, &k3, h));
        let mut out = z;
        for (k, w) in [(k1, 1.0), (k2, 2.0), (k3, 2.0), (k4, 1.0)] {
            out = axpy(&out, &k, h * w / 6.0);
        }
        z = out;
    }
    z.2
}

#[test]
fn pure_pi_keeps_the_analytic_heading_offset() {
    let g = Gains::default();
    let expected = D_YAW / g.yaw.ki;
    let psi = final_heading(0.0, 60.0);
    // The PI poles -0.5 +- 2.45j have decayed by exp(-30) after 60 s; what is left is the
    // neglected second-order kinematics (phi, theta stay at trim to round-off), so 1e-9 rad
    // on an offset of 3.2e-3 rad.
    assert!(
        (psi - expected).abs() < 1e-9,
        "psi = {psi} rad, analytic {expected} rad"
    );
}

#[test]
fn heading_hold_removes_the_heading_offset() {
    let psi = final_heading(0.5, 60.0);
    // Slowest yaw poles (K_psi = 0.5) are -0.26 +- 2.54j (the pole test checks them): after
    // 60 s the transient is below exp(-0.26 * 60) ~ 2e-7 of its start (~3e-3 rad), so 1e-8 rad.
    assert!(psi.abs() < 1e-8, "psi = {psi} rad with heading hold");
}

/// Roots of s^3 + a2 s^2 + a1 s + a0 (companion-matrix eigenvalues).
fn cubic_roots(a2: f64, a1: f64, a0: f64) -> Vec<Complex<f64>> {
    let m = Matrix3::new(-a2, -a1, -a0, 1.0, 0.0, 0.0, 0.0, 1.0, 0.0);
    m.complex_eigenvalues().iter().copied().collect()
}

/// Eigenvalues of the full closed loop (plant, all controller states, heading), by central
/// differences about trim.
fn closed_loop_eigenvalues(heading_gain: f64) -> Vec<Complex<f64>> {
    let p = cruise_plant();
    let c = controller(&p, heading_gain);
    let n = 8 + N_STATES + 1;
    let unpack = |v: &[f64]| -> Z {
        let mut s = [0.0; N_STATES];
        s.copy_from_slice(&v[8..8 + N_STATES]);
        (Vector8::from_column_slice(&v[..8]), s, v[n - 1])
    };
    let pack = |z: &Z| -> Vec<f64> {
        z.0.iter()
            .chain(z.1.iter())
            .copied()
            .chain(std::iter::once(z.2))
            .collect()
    };
    let base = pack(&rate(&p, &c, &unpack(&vec![0.0; n])));
    let mut a = DMatrix::zeros(n, n);
    let h = 1e-6;
    for j in 0..n {
        let mut zp = vec![0.0; n];
        let mut zm = vec![0.0; n];
        zp[j] = h;
        zm[j] = -h;
        let (fp, fm) = (
            pack(&rate(&p, &c, &unpack(&zp))),
            pack(&rate(&p, &c, &unpack(&zm))),
        );
        for i in 0..n {
            a[(i, j)] = (fp[i] - fm[i]) / (2.0 * h);
        }
    }
    // The disturbance is a constant and drops out of the Jacobian.
    assert!(base.iter().all(|x| x.is_finite()));
    a.complex_eigenvalues().iter().copied().collect()
}

#[test]
fn yaw_poles_match_the_characteristic_polynomial_and_the_stability_bound() {
    let g = Gains::default();
    let (kp, ki) = (g.yaw.kp, g.yaw.ki);
    let bound = kp * ki / (ki - kp * kp);
    for k_psi in [0.25, 0.5, 1.0, 1.3] {
        let predicted = cubic_roots(kp, ki + kp * k_psi, ki * k_psi);
        let eig = closed_loop_eigenvalues(k_psi);
        for r in &predicted {
            let nearest = eig
                .iter()
                .map(|e| (e - r).norm())
                .fold(f64::INFINITY, f64::min);
            // Central differences of a linear law (sin/cos only in the kinematics) with
            // h = 1e-6: Jacobian entries good to ~1e-9, eigenvalues of distinct roots likewise;
            // 1e-6 leaves margin.
            assert!(
                nearest < 1e-6,
                "K_psi = {k_psi}: root {r} not found, {nearest}"
            );
        }
        let stable = predicted.iter().all(|r| r.re < 0.0);
        assert_eq!(stable, k_psi < bound, "K_psi = {k_psi}, bound {bound}");
    }
}
