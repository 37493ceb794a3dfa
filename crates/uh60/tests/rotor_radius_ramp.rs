//! The radius changing during a run: finite outputs, clamping, and the inflow normalisation.

use uh60::rotor::isolated::{run_and_average, steady_inputs, step_rk4};
use uh60::rotor::{MainRotor, RotorState};
use uh60::units::FT_TO_M;

fn settled_hover(rotor: &MainRotor) -> (RotorState, uh60::rotor::RotorInputs) {
    let radius = rotor.geometry().baseline_radius_m;
    let u = steady_inputs(rotor, [0.0; 3], 16.5_f64.to_radians(), 0.0, 0.0, radius);
    let mut x = RotorState {
        lambda: [0.055, 0.0, 0.0],
        beta: [0.05; 4],
        ..Default::default()
    };
    run_and_average(rotor, &mut x, &u, 90, 20, 1);
    (x, u)
}

#[test]
fn fast_retraction_keeps_the_dimensional_inflow_continuous() {
    // Retract 26.83 -> 22.8 ft in 20 ms (a fifth of the inflow time constant M / (2 V_T Omega)
    // ~ 0.18 s): the aerodynamic part of the inflow dynamics can move v = lambda Omega R only a
    // little, while lambda itself must rise by R0/R1 = 1.18 through the normalisation term.
    let rotor = MainRotor::uh60a().unwrap();
    let (mut x, mut u) = settled_hover(&rotor);
    let r0 = u.radius_m;
    let r1 = 22.8 * FT_TO_M;
    let t_ramp: f64 = 0.02;
    let dt = 0.0005;
    let v_before = x.lambda[0] * u.omega_rad_per_s * r0;
    let lambda_before = x.lambda[0];
    let steps = (t_ramp / dt).round() as usize;
    for k in 0..steps {
        let t = k as f64 * dt;
        u.radius_m = r0 + (r1 - r0) * t / t_ramp;
        u.radius_dot_m_per_s = (r1 - r0) / t_ramp;
        let o = step_rk4(&rotor, &mut x, &u, dt);
        assert!(o.thrust_n.is_finite() && o.hub_loads_body.moment_nm.norm().is_finite());
    }
    u.radius_m = r1;
    let v_after = x.lambda[0] * u.omega_rad_per_s * r1;
    let growth = x.lambda[0] / lambda_before;
    eprintln!(
        "v {v_before:.3} -> {v_after:.3} m/s, lambda0 x {growth:.4} (R0/R1 = {:.4})",
        r0 / r1
    );
    // v within 2 %: the aerodynamic imbalance after a 15 % loss of disk area (under 20 % of
    // the forcing) acting for 20 ms against a 0.18 s time constant moves v by ~2 % at most;
    // lambda grows by R0/R1 to the same 2 % (without the term it would not grow at all, and v
    // would drop by 15 %).
    assert!((v_after - v_before).abs() / v_before < 2e-2);
    assert!((growth - r0 / r1).abs() / (r0 / r1) < 2e-2);
}

#[test]
fn full_retraction_and_extension_run_stays_finite_and_flags_clamping() {
    let rotor = MainRotor::uh60a().unwrap();
    let (mut x, mut u) = settled_hover(&rotor);
    let r0 = u.radius_m;
    let (rmin, rmax) = rotor.radius_range_m();
    let dt = 0.004;
    // 26.83 -> 22.8 ft in 2 s, then -> 31.5 ft in 3 s, then a commanded 33 ft (clamped).
    let mut t = 0.0;
    let mut clamped_seen = false;
    while t < 6.0 {
        let (r, rd) = if t < 2.0 {
            (r0 + (rmin - r0) * t / 2.0, (rmin - r0) / 2.0)
        } else if t < 5.0 {
            (rmin + (rmax - rmin) * (t - 2.0) / 3.0, (rmax - rmin) / 3.0)
        } else {
            (33.0 * FT_TO_M, 0.0)
        };
        u.radius_m = r;
        u.radius_dot_m_per_s = rd;
        let o = step_rk4(&rotor, &mut x, &u, dt);
        assert!(o.thrust_n.is_finite() && o.torque_nm.is_finite());
        assert!(x.lambda.iter().all(|l| l.is_finite()));
        assert!(x.beta.iter().all(|b| b.is_finite() && b.abs() < 0.5));
        if o.radius_clamped {
            clamped_seen = true;
            assert!((o.radius_used_m - rmax).abs() < 1e-12);
        }
        t += dt;
    }
    assert!(clamped_seen);
}
