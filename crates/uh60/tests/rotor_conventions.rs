//! Sign conventions with known answers: rotation direction, cyclic pitch -> tip-path plane
//! tilt and hub moments, torque reaction.

use uh60::rotor::isolated::{run_and_average, steady_inputs, RevolutionAverage};
use uh60::rotor::{MainRotor, RotorState};

fn trimmed_hover(rotor: &MainRotor, theta1s_deg: f64, theta1c_deg: f64) -> RevolutionAverage {
    let radius = rotor.geometry().baseline_radius_m;
    let u = steady_inputs(
        rotor,
        [0.0; 3],
        16.0_f64.to_radians(),
        theta1s_deg.to_radians(),
        theta1c_deg.to_radians(),
        radius,
    );
    let mut x = RotorState {
        lambda: [0.055, 0.0, 0.0],
        beta: [0.05; 4],
        ..Default::default()
    };
    run_and_average(rotor, &mut x, &u, 90, 20, 1)
}

fn without_swashplate_phase() -> MainRotor {
    // The default: inputs are blade pitch harmonics (the mixer applies DELSP).
    let r = MainRotor::uh60a().unwrap();
    assert_eq!(r.config().swashplate_phase_rad, 0.0);
    r
}

fn with_genhel_swashplate_phase() -> MainRotor {
    // Inputs taken as J-GenHel's swashplate cyclic, DELSP applied in the rotor.
    let r = MainRotor::uh60a().unwrap();
    let mut c = *r.config();
    c.swashplate_phase_rad = r.genhel_swashplate_phase_rad();
    r.with_config(c)
}

#[test]
fn forward_cyclic_tilts_the_disk_forward_and_pitches_nose_down() {
    let mut off_axis = Vec::new();
    for rotor in [without_swashplate_phase(), with_genhel_swashplate_phase()] {
        let base = trimmed_hover(&rotor, 0.0, 0.0);
        let fwd = trimmed_hover(&rotor, -2.0, 0.0);
        let d_b1c = fwd.beta1c_rad - base.beta1c_rad;
        let d_b1s = fwd.beta1s_rad - base.beta1s_rad;
        let d_my = fwd.hub_moment_body_nm[1] - base.hub_moment_body_nm[1];
        eprintln!(
            "phase {:.1} deg: d beta1c {:.3} deg, d beta1s {:.3} deg, d M_y {:.0} N m",
            rotor.config().swashplate_phase_rad.to_degrees(),
            d_b1c.to_degrees(),
            d_b1s.to_degrees(),
            d_my
        );
        // Tip-path plane forward (low at the nose), mostly longitudinal, nose-down hub moment.
        assert!(d_b1c > 0.0);
        assert!(d_b1c.abs() > 3.0 * d_b1s.abs());
        assert!(d_my < 0.0);
        // Thrust vector leans forward: hub force x increases.
        assert!(fwd.hub_force_body_n[0] > base.hub_force_body_n[0]);
        off_axis.push(d_b1s.abs());
    }
    // What the swashplate phase is for: the hinge offset makes the flap respond less than
    // 90 deg after the pitch, so pure longitudinal cyclic also tilts the disk sideways; the
    // GenHel phase (-9.7 deg, applied as psi_b + DELSP) must reduce that off-axis flapping.
    assert!(off_axis[1] < off_axis[0], "{off_axis:?}");
}

#[test]
fn right_lateral_cyclic_tilts_the_disk_right_and_rolls_right() {
    // theta1c > 0 raises the pitch over the tail; the flap peaks about 90 deg later, on the
    // advancing (right) side: the disk tilts left. Right stick is theta1c < 0.
    let rotor = without_swashplate_phase();
    let base = trimmed_hover(&rotor, 0.0, 0.0);
    let right = trimmed_hover(&rotor, 0.0, -2.0);
    let d_b1s = right.beta1s_rad - base.beta1s_rad;
    let d_b1c = right.beta1c_rad - base.beta1c_rad;
    let d_mx = right.hub_moment_body_nm[0] - base.hub_moment_body_nm[0];
    eprintln!(
        "d beta1s {:.3} deg, d beta1c {:.3} deg, d M_x {:.0} N m",
        d_b1s.to_degrees(),
        d_b1c.to_degrees(),
        d_mx
    );
    assert!(d_b1s < 0.0, "disk low on the right (beta1s < 0)");
    assert!(d_b1s.abs() > 3.0 * d_b1c.abs());
    assert!(d_mx > 0.0, "right roll moment");
    assert!(right.hub_force_body_n[1] > base.hub_force_body_n[1]);
}

#[test]
fn rotor_turns_counter_clockwise_seen_from_above() {
    let rotor = MainRotor::uh60a().unwrap();
    let radius = rotor.geometry().baseline_radius_m;
    // 40 kt forward: the advancing blade (higher Mach) is on the right, at psi_b = 90 deg.
    let u = steady_inputs(&rotor, [20.6, 0.0, 0.0], 0.27, -0.03, 0.02, radius);
    let x = RotorState {
        lambda: [0.03, 0.0, 0.03],
        ..Default::default()
    };
    let disk = rotor.sample_disk(&x, &u, 4, 10);
    let tip = |psi_deg: f64| {
        disk.iter()
            .find(|s| (s.psi_rad.to_degrees() - psi_deg).abs() < 1e-6 && s.r_over_r > 0.999)
            .unwrap()
            .mach
    };
    let v_tip = u.omega_rad_per_s * radius;
    assert!(tip(90.0) > tip(270.0));
    // Closed form at the tip: U_T = Omega R +- V cos(tilt), Mach = U_T / a (1 % for U_P).
    let a = u.speed_of_sound_m_per_s;
    let tilt = rotor.geometry().shaft_forward_tilt_rad;
    assert!((tip(90.0) - (v_tip + 20.6 * tilt.cos()) / a).abs() / tip(90.0) < 1e-2);
    assert!((tip(270.0) - (v_tip - 20.6 * tilt.cos()) / a).abs() / tip(270.0) < 1e-2);
    // Drag torque opposes the CCW rotation: positive torque, and its reaction on the hub is a
    // nose-right yaw moment (body z down).
    let out = rotor.evaluate(&x, &u);
    assert!(out.torque_nm > 0.0);
    assert!(out.hub_loads_body.moment_nm.z > 0.0);
    assert!(out.state_dot.psi > 0.0);
}

#[test]
fn multi_blade_coordinates_recover_a_known_flapping_pattern() {
    let rotor = MainRotor::uh60a().unwrap();
    let radius = rotor.geometry().baseline_radius_m;
    let u = steady_inputs(&rotor, [0.0; 3], 0.25, 0.0, 0.0, radius);
    let om = u.omega_rad_per_s;
    let (b0, b1c, b1s, bd) = (0.05, 0.02, -0.015, 0.004);
    for &psi in &[0.0, 0.4, 2.2] {
        // Blades following a pattern whose MBC coordinates are constant in time.
        let mut x = RotorState {
            psi,
            ..Default::default()
        };
        for k in 0..4 {
            let p = psi + k as f64 * std::f64::consts::FRAC_PI_2;
            let sign = if k % 2 == 0 { 1.0 } else { -1.0 };
            x.beta[k] = b0 + b1c * p.cos() + b1s * p.sin() + bd * sign;
            x.beta_dot[k] = om * (-b1c * p.sin() + b1s * p.cos());
        }
        let o = rotor.evaluate(&x, &u);
        let tol = 1e-12;
        assert!((o.beta0_rad - b0).abs() < tol && (o.beta1c_rad - b1c).abs() < tol);
        assert!((o.beta1s_rad - b1s).abs() < tol && (o.betad_rad - bd).abs() < tol);
        assert!(o.beta0_dot.abs() < tol && o.beta1c_dot.abs() < tol);
        assert!(o.beta1s_dot.abs() < tol && o.betad_dot.abs() < tol);
    }
}
