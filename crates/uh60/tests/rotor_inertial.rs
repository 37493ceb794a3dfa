//! Blade inertial loads on the hub and the flap stops, with the aerodynamics switched off
//! (air density 0) so that closed forms apply.

use uh60::loads::Vec3;
use uh60::rotor::isolated::steady_inputs;
use uh60::rotor::{MainRotor, RotorState};
use uh60::units::G0_M_PER_S2;

#[test]
fn hub_carries_blade_weight_and_rotor_acceleration_reaction() {
    let rotor = MainRotor::uh60a().unwrap();
    let radius = rotor.geometry().baseline_radius_m;
    let mut u = steady_inputs(&rotor, [0.0; 3], 0.0, 0.0, 0.0, radius);
    u.rho_kg_per_m3 = 0.0;
    u.omega_dot_rad_per_s2 = 1.5;
    let x = RotorState::default();
    let out = rotor.evaluate(&x, &u);
    let p = rotor.blade_properties(radius);
    // Weight: released from rest at beta = 0 the blades start to flap down, so along the shaft
    // the hub feels (m - S^2/I) g per blade (the pivoted-rod reaction; m g / 4 for a uniform rod
    // on a central pivot), in the disk plane (no lag hinge) the full m g; centrifugal forces
    // cancel. Shaft tilted by i: body force x = 4 g s c S^2/I, z = 4 g (m s^2 + (m - S^2/I) c^2).
    let (s, c) = rotor.geometry().shaft_forward_tilt_rad.sin_cos();
    let k = p.first_moment_kg_m.powi(2) / p.flap_inertia_kg_m2;
    let g = G0_M_PER_S2;
    let fx = 4.0 * g * s * c * k;
    let fz = 4.0 * g * (p.mass_kg * s * s + (p.mass_kg - k) * c * c);
    let f = out.hub_loads_body.force_n;
    assert!((f.x - fx).abs() < 1e-9 * fz, "{f:?} vs {fx}, {fz}");
    assert!(
        (f.z - fz).abs() < 1e-9 * fz && f.y.abs() < 1e-9 * fz,
        "{f:?} vs {fx}, {fz}"
    );
    // Spin-up: the blades resist Omega_dot with J Omega_dot about the shaft (a moment on the hub
    // about the shaft's down axis, i.e. nose-right yaw before the tilt), J from the mass
    // integrals of the morphing blade (an independent path: morphing.rs vs the kinematics).
    let j = rotor.polar_inertia_kg_m2(radius);
    let m = out.hub_loads_body.moment_nm;
    let m_shaft_down = -s * m.x + c * m.z;
    assert!((m_shaft_down - j * u.omega_dot_rad_per_s2).abs() < 1e-9 * j);
    assert_eq!(out.torque_nm, 0.0);
}

#[test]
fn flap_stop_engages_beyond_its_angle_and_is_flagged() {
    let rotor = MainRotor::uh60a().unwrap();
    let radius = rotor.geometry().baseline_radius_m;
    let mut u = steady_inputs(&rotor, [0.0; 3], 0.0, 0.0, 0.0, radius);
    u.rho_kg_per_m3 = 0.0;
    u.hub_specific_force_body_m_per_s2 = Vec3::zeros();
    let stops = rotor.config().flap_stops;
    let free = {
        let mut c = *rotor.config();
        c.flap_stops.up_rad = 1.5;
        c.flap_stops.down_rad = -1.5;
        rotor.with_config(c)
    };
    for &(beta, sign) in &[(stops.up_rad + 0.02, -1.0), (stops.down_rad - 0.02, 1.0)] {
        let x = RotorState {
            beta: [beta, 0.0, 0.0, 0.0],
            ..Default::default()
        };
        let with = rotor.evaluate(&x, &u);
        let without = free.evaluate(&x, &u);
        assert!(with.flap_stop_hit && !without.flap_stop_hit);
        // The stop pushes the blade back: extra acceleration k * 0.02 / I = 0.02 (4 Omega)^2.
        let extra = with.state_dot.beta_dot[0] - without.state_dot.beta_dot[0];
        let expected = sign * 0.02 * stops.stiffness_per_inertia;
        assert!((extra - expected).abs() < 1e-9 * expected.abs());
    }
    let x = RotorState::default();
    assert!(!rotor.evaluate(&x, &u).flap_stop_hit);
}
