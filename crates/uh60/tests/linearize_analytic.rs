//! The revolution-averaged numerical linearisation on a system whose Jacobian is known in closed
//! form, with a 4/rev periodic part that the averaging must remove.

use std::convert::Infallible;
use std::f64::consts::PI;

use nalgebra::DMatrix;
use uh60::linearize::jacobian::{averaged, Perturbation};

const SAMPLES: usize = 12;

fn psi(j: usize) -> f64 {
    2.0 * PI * j as f64 / SAMPLES as f64
}

/// xdot = (A0 + A1 cos 4psi) x + (B0 + B1 sin 4psi) u + 0.5 h x0^2 e0,  y = C x + D u + x1 u0.
/// Orbit: x*(psi) = xbar + a cos(4 psi). Averaged Jacobian: A0 + h xbar0 (row 0, column 0),
/// B0, C + (row 0, column 1: u0*), D + (row 0, column 0: xbar1).
#[test]
fn averaged_jacobian_equals_the_closed_form_mean() {
    let a0 = DMatrix::from_row_slice(3, 3, &[-1.0, 2.0, 0.0, 0.5, -3.0, 1.0, 0.0, -0.4, -0.2]);
    let a1 = DMatrix::from_row_slice(3, 3, &[0.3, 0.0, 0.1, 0.0, 0.7, 0.0, 0.2, 0.0, -0.5]);
    let b0 = DMatrix::from_row_slice(3, 2, &[1.0, 0.0, 0.0, 2.0, 0.5, -1.0]);
    let b1 = DMatrix::from_row_slice(3, 2, &[0.4, 0.1, 0.0, 0.3, 0.2, 0.0]);
    let c = DMatrix::from_row_slice(1, 3, &[0.0, 1.0, 1.0]);
    let d = DMatrix::from_row_slice(1, 2, &[0.1, 0.0]);
    let h = 0.8;
    let xbar = [0.2, -0.3, 0.1];
    let amp = [0.05, 0.02, -0.04];
    let u_ref = [0.6, -0.1];

    let f = |j: usize, x: &[f64], u: &[f64], xd: &mut [f64], y: &mut [f64]| {
        let c4 = (4.0 * psi(j)).cos();
        let s4 = (4.0 * psi(j)).sin();
        for i in 0..3 {
            xd[i] = (0..3)
                .map(|k| (a0[(i, k)] + a1[(i, k)] * c4) * x[k])
                .sum::<f64>()
                + (0..2)
                    .map(|k| (b0[(i, k)] + b1[(i, k)] * s4) * u[k])
                    .sum::<f64>();
        }
        xd[0] += 0.5 * h * x[0] * x[0];
        y[0] = (0..3).map(|k| c[(0, k)] * x[k]).sum::<f64>()
            + (0..2).map(|k| d[(0, k)] * u[k]).sum::<f64>()
            + x[1] * u[0];
        Ok::<(), Infallible>(())
    };
    let orbit = |j: usize, x: &mut [f64]| {
        for i in 0..3 {
            x[i] = xbar[i] + amp[i] * (4.0 * psi(j)).cos();
        }
    };
    let p = Perturbation {
        state_step: &[1e-4; 3],
        input_step: &[1e-4; 2],
        n_outputs: 1,
        samples: SAMPLES,
    };
    let jac = averaged(&p, &u_ref, orbit, f).unwrap();

    let mut a_want = a0.clone();
    a_want[(0, 0)] += h * xbar[0]; // mean of h x0*(psi): the cosine part averages out
    let mut c_want = c.clone();
    c_want[(0, 1)] += u_ref[0];
    let mut d_want = d.clone();
    d_want[(0, 0)] += xbar[1];
    // Central differences are exact for the quadratic terms up to round-off (eps/h ~ 1e-12);
    // the 12-sample mean of cos 4psi and sin 4psi is zero to round-off.
    let tol = 1e-9;
    assert!((&jac.a - &a_want).amax() < tol, "A {}", jac.a);
    assert!((&jac.b - &b0).amax() < tol, "B {}", jac.b);
    assert!((&jac.c - &c_want).amax() < tol, "C {}", jac.c);
    assert!((&jac.d - &d_want).amax() < tol, "D {}", jac.d);
    // Without averaging (one sample at psi = 0) the periodic term would remain: the test can fail.
    let one = Perturbation {
        samples: 1,
        ..p.clone()
    };
    let jac1 = averaged(&one, &u_ref, orbit, f).unwrap();
    assert!((&jac1.a - &a_want).amax() > 0.1);
}
