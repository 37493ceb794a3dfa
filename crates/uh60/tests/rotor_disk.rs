//! Disk fields: consistency with the rotor's own loads, and the reverse-flow region.

use std::f64::consts::FRAC_PI_2;

use uh60::rotor::isolated::{run_and_average, steady_inputs};
use uh60::rotor::{MainRotor, RotorState};
use uh60::units::KT_TO_M_PER_S;

#[test]
fn disk_integrals_reproduce_thrust_and_torque_in_hover() {
    let rotor = MainRotor::uh60a().unwrap();
    let radius = rotor.geometry().baseline_radius_m;
    let u = steady_inputs(&rotor, [0.0; 3], 16.5_f64.to_radians(), 0.0, 0.0, radius);
    let mut x = RotorState {
        lambda: [0.055, 0.0, 0.0],
        beta: [0.05; 4],
        ..Default::default()
    };
    let avg = run_and_average(&rotor, &mut x, &u, 90, 20, 1);
    let (n_psi, n_r) = (36, 64);
    let disk = rotor.sample_disk(&x, &u, n_psi, n_r);
    assert_eq!(disk.len(), n_psi * n_r);
    // Trapezoidal integration over the span (uniform radial samples), mean over azimuth, x 4.
    let r0 = rotor.morphing_blade().root_cutout_m();
    let dr = (radius - r0) / (n_r - 1) as f64;
    let (mut t, mut q) = (0.0, 0.0);
    for j in 0..n_psi {
        for i in 0..n_r {
            let s = &disk[j * n_r + i];
            let w = if i == 0 || i == n_r - 1 { 0.5 } else { 1.0 };
            let r = s.r_over_r * radius;
            t += w * dr * s.normal_force_n_per_m;
            q += w * dr * r * (s.induced_drag_n_per_m + s.profile_drag_n_per_m);
        }
    }
    let t = 4.0 * t / n_psi as f64;
    let q = 4.0 * q / n_psi as f64;
    eprintln!(
        "disk: T {t:.0} N (rotor {:.0}), Q {q:.0} N m (rotor {:.0})",
        avg.thrust_n, avg.torque_nm
    );
    // 2 %: the sampled lift stops abruptly at 0.97 R (trapezoid across the step, 64 points) and
    // the rotor's own sums use 20 elements (0.3 % from converged, docs/rotor.md); coning cos
    // factors are in both.
    assert!((t - avg.thrust_n).abs() / avg.thrust_n < 2e-2);
    assert!((q - avg.torque_nm).abs() / avg.torque_nm < 2e-2);
}

#[test]
fn reverse_flow_region_is_the_closed_form_circle() {
    // 150 kt: the retreating blade meets the air from its trailing edge where
    // U_T = Omega r + V cos(tilt) sin(psi) < 0, i.e. inside r/R < mu sin(-psi) on the
    // retreating side. Check at psi = 270 deg: |alpha| > 90 deg inboard of mu, < 90 outboard.
    let rotor = MainRotor::uh60a().unwrap();
    let radius = rotor.geometry().baseline_radius_m;
    let v = 150.0 * KT_TO_M_PER_S;
    let u = steady_inputs(&rotor, [v, 0.0, 0.0], 0.2, -0.12, 0.03, radius);
    let x = RotorState {
        lambda: [0.01, 0.0, 0.01],
        ..Default::default()
    };
    let disk = rotor.sample_disk(&x, &u, 4, 64);
    let mu = v * rotor.geometry().shaft_forward_tilt_rad.cos() / (u.omega_rad_per_s * radius);
    let mut inside = 0;
    for s in disk
        .iter()
        .filter(|s| (s.psi_rad - 3.0 * FRAC_PI_2).abs() < 1e-9)
    {
        // Stay 0.02 R away from the boundary (flapping and U_P move it slightly).
        if s.r_over_r < mu - 0.02 {
            assert!(
                s.alpha_rad.abs() > FRAC_PI_2,
                "r/R {}: alpha {}",
                s.r_over_r,
                s.alpha_rad
            );
            assert!(s.alpha_rad.is_finite() && s.normal_force_n_per_m.is_finite());
            inside += 1;
        } else if s.r_over_r > mu + 0.02 {
            assert!(s.alpha_rad.abs() < FRAC_PI_2);
        }
    }
    assert!(inside > 10, "mu = {mu}: reverse-flow samples {inside}");
    // And no reverse flow on the advancing side.
    assert!(disk
        .iter()
        .filter(|s| (s.psi_rad - FRAC_PI_2).abs() < 1e-9)
        .all(|s| s.alpha_rad.abs() < FRAC_PI_2));
}
