//! Hover: the steady Pitt-Peters inflow of the full rotor against momentum theory, and the
//! power balance.

use std::f64::consts::PI;

use uh60::rotor::isolated::{run_and_average, steady_inputs};
use uh60::rotor::{MainRotor, RotorState};

#[test]
fn hover_inflow_matches_momentum_theory_with_the_rotors_own_thrust() {
    let rotor = MainRotor::uh60a().unwrap();
    let radius = rotor.geometry().baseline_radius_m;
    for &theta0_deg in &[12.0_f64, 17.0] {
        let u = steady_inputs(&rotor, [0.0; 3], theta0_deg.to_radians(), 0.0, 0.0, radius);
        let mut x = RotorState {
            lambda: [0.05, 0.0, 0.0],
            beta: [0.05; 4],
            ..Default::default()
        };
        let avg = run_and_average(&rotor, &mut x, &u, 90, 25, 2);
        let omega_r = u.omega_rad_per_s * radius;
        let area = PI * radius * radius;
        let ct = avg.thrust_n / (u.rho_kg_per_m3 * area * omega_r * omega_r);
        let lambda_mt = (ct / 2.0).sqrt();
        let v_mt = (avg.thrust_n / (2.0 * u.rho_kg_per_m3 * area)).sqrt();
        let v = avg.lambda[0] * omega_r;
        eprintln!(
            "theta0 {theta0_deg}: T {:.0} N, C_T {ct:.5}, lambda0 {:.5} (momentum {lambda_mt:.5}), v {v:.2} m/s (momentum {v_mt:.2}), beta0 {:.2} deg, P {:.0} kW (induced {:.0}, profile {:.0}), FM {:.3}",
            avg.thrust_n,
            avg.lambda[0],
            avg.beta0_rad.to_degrees(),
            avg.power_total_w / 1e3,
            avg.power_induced_w / 1e3,
            avg.power_profile_w / 1e3,
            avg.thrust_n * v_mt / avg.power_total_w
        );
        // 0.3 %: the state is forced by the instantaneous thrust, which carries a small
        // 1/rev-per-blade ripple (gravity has an in-plane component in the tilted shaft axes)
        // and the settling residual after 25 revolutions.
        assert!((avg.lambda[0] - lambda_mt).abs() / lambda_mt < 3e-3);
        assert!((v - v_mt).abs() / v_mt < 3e-3);
        // Harmonic states vanish in hover (axisymmetric loading) up to the tilt-gravity ripple.
        assert!(avg.lambda[1].abs() < 1e-3 * avg.lambda[0]);
        // Power balance in hover: Q Omega = induced + profile exactly in the blade-element sums
        // (no climb or propulsive work); 0.5 % for the flapping work of the ripple.
        let split = avg.power_induced_w + avg.power_profile_w;
        assert!((avg.power_total_w - split).abs() / avg.power_total_w < 5e-3);
        // Induced power of the blade elements vs T v (the momentum value with the rotor's own
        // inflow): the elements see lambda0 only, tip loss removes lift near the tip, so the
        // two agree to the tip-loss share of the loading: 5 %.
        assert!((avg.power_induced_w - avg.thrust_n * v).abs() / (avg.thrust_n * v) < 5e-2);
    }
}
