//! Closed-loop eigenvalues: with the controller's own model as the plant the inversion places
//! the designed poles (command filters and compensator error dynamics) exactly; what remains are
//! the zero dynamics of the uncontrolled speeds.

mod common;

use common::*;
use fcs::analysis::closed_loop;
use fcs::{Controller, Gains, InversionModel, Options};
use nalgebra::Complex;

fn designed() -> Vec<Complex<f64>> {
    let c = |re: f64, im: f64| Complex::new(re, im);
    // Roll and pitch: filter s^2 + 4 s + 6.25 -> -2 +- 1.5i; error (s + 0.75)(s + 2.5)^2.
    // Heave PII: filter -1/2; error (s + 0.1)(s + 0.5)^2. Yaw: filter -1/0.4; error
    // s^2 + s + 6.25 -> -0.5 +- sqrt(6) i.
    let mut v = Vec::new();
    for _ in 0..2 {
        v.extend([
            c(-2.0, 1.5),
            c(-2.0, -1.5),
            c(-0.75, 0.0),
            c(-2.5, 0.0),
            c(-2.5, 0.0),
        ]);
    }
    v.extend([c(-0.5, 0.0), c(-0.1, 0.0), c(-0.5, 0.0), c(-0.5, 0.0)]);
    let s6 = 6.0f64.sqrt();
    v.extend([c(-2.5, 0.0), c(-0.5, s6), c(-0.5, -s6)]);
    v
}

#[test]
fn own_model_as_plant_gives_the_designed_poles() {
    let p = cruise_plant();
    let model = InversionModel::from_linear_model(&p.linear_model()).unwrap();
    let opts = Options {
        outer_loop: false,
        ..Options::default()
    };
    let c = Controller::new(model.clone(), Gains::default(), opts).unwrap();
    let cl = closed_loop(&c, &model);
    assert_eq!(cl.a.nrows(), 8 + 11);
    let mut ev = cl.eigenvalues();
    println!("{ev:?}");
    // Match each designed pole to the nearest unused closed-loop eigenvalue. Tolerance 1e-4:
    // the designed set has repeated roots (-2.5 five times: two double roll/pitch roots and the
    // yaw filter; -0.5 three times), and a matrix error eps splits an m-fold root by about
    // eps^(1/m); the central-difference Jacobian is exact to ~1e-10, so the splits are up to
    // ~1e-4 (observed 7.5e-5) while the simple roots agree to 1e-8.
    for d in designed() {
        let (k, dist) = ev
            .iter()
            .enumerate()
            .map(|(k, e)| (k, (e - d).norm()))
            .min_by(|a, b| a.1.total_cmp(&b.1))
            .unwrap();
        assert!(
            dist < 1e-4,
            "designed pole {d} not found (nearest at {dist})"
        );
        ev.remove(k);
    }
    // Two left: the zero dynamics (u, v with the attitudes, V_Z and r held), stable here.
    assert_eq!(ev.len(), 2);
    assert!(ev.iter().all(|e| e.re < 0.0), "{ev:?}");
}
