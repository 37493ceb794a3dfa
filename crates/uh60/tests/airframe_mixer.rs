//! Mixer end points and sign conventions.
//! References: CR-166309 pitch ranges (via mscsim-docs, in data/README.md) and the J-GenHel map
//! values (data/uh60a_genhel_parameters.toml, `[controls.jgenhel_mixer_affine_equivalent]`,
//! derived there from J-GenHel's matrix chain).

use uh60::mixer::Mixer;
use uh60::units::RAD_TO_DEG;
use uh60::Sticks;

fn stick(lat: f64, lon: f64, coll: f64, ped: f64) -> Sticks {
    Sticks::new(lat, lon, coll, ped, 0.0)
}

#[test]
fn collective_and_tail_rotor_ranges_match_cr166309() {
    let m = Mixer::uh60a().unwrap();
    let lo = m.pitch(&stick(50.0, 50.0, 0.0, 50.0)).theta0_rad * RAD_TO_DEG;
    let hi = m.pitch(&stick(50.0, 50.0, 100.0, 50.0)).theta0_rad * RAD_TO_DEG;
    // CR-166309: 9.9..25.9 deg. The J-GenHel map gives 10.11..25.75: the two sources differ by
    // up to 0.21 deg, so 0.25 deg is the tolerance.
    assert!((lo - 9.9).abs() < 0.25, "collective low {lo}");
    assert!((hi - 25.9).abs() < 0.25, "collective high {hi}");
    // J-GenHel map values, to their printed 0.01 deg.
    assert!((lo - 10.11).abs() < 0.01 && (hi - 25.75).abs() < 0.01);
    // Tail rotor: CR-166309 0.1 (right pedal) .. 29.9 deg (left pedal); J-GenHel 0.07 .. 29.90.
    let tr_left = m.pitch(&stick(50.0, 50.0, 50.0, 0.0)).theta0_tr_rad * RAD_TO_DEG;
    let tr_right = m.pitch(&stick(50.0, 50.0, 50.0, 100.0)).theta0_tr_rad * RAD_TO_DEG;
    assert!(
        (tr_left - 29.9).abs() < 0.05,
        "tail rotor at full left pedal {tr_left}"
    );
    assert!(
        (tr_right - 0.1).abs() < 0.05,
        "tail rotor at full right pedal {tr_right}"
    );
}

#[test]
fn longitudinal_span_and_jgenhel_values() {
    let m = Mixer::uh60a().unwrap();
    let fwd = m.jgenhel_deg(&stick(50.0, 0.0, 50.0, 50.0));
    let aft = m.jgenhel_deg(&stick(50.0, 100.0, 50.0, 50.0));
    // J-GenHel map: theta1s -16.94 at 0 %, +12.67 at 100 % (0.01 deg printed).
    assert!((fwd[1] + 16.94).abs() < 0.01 && (aft[1] - 12.67).abs() < 0.01);
    // Longitudinal span 29.6 deg (J-GenHel) vs 28.8 deg (CR-166309, -12.3..16.5): the J-GenHel
    // value is the map's own; 0.05 deg = its printed precision.
    assert!((aft[1] - fwd[1] - 29.6).abs() < 0.05);
    // At the centre the J-GenHel outputs are the listed all-50 % values.
    let c = m.jgenhel_deg(&stick(50.0, 50.0, 50.0, 50.0));
    let expect = [1.2742, -2.1306, 17.9291, 14.9846];
    for (a, b) in c.iter().zip(expect) {
        assert!((a - b).abs() < 1e-3, "{a} vs {b}");
    }
}

#[test]
fn sign_conventions() {
    let m = Mixer::uh60a().unwrap();
    let c = m.pitch(&stick(50.0, 50.0, 50.0, 50.0));
    // Forward stick gives theta1s more negative (nose-down disk tilt).
    let fwd = m.pitch(&stick(50.0, 40.0, 50.0, 50.0));
    assert!(fwd.theta1s_rad < c.theta1s_rad);
    // Right stick: theta1c decreases (maximum pitch over the nose, maximum flap on the left:
    // disk tilts right).
    let right = m.pitch(&stick(60.0, 50.0, 50.0, 50.0));
    assert!(right.theta1c_rad < c.theta1c_rad);
    // Right pedal: less tail-rotor pitch (less thrust to starboard: nose right).
    let rp = m.pitch(&stick(50.0, 50.0, 50.0, 60.0));
    assert!(rp.theta0_tr_rad < c.theta0_tr_rad);
    // Centred sticks: cyclic of a low-speed trim, theta1s < 0 and theta1c > 0, as the study's 40 kt
    // trim (-3.38, +1.74 deg).
    assert!(c.theta1s_rad < 0.0 && c.theta1c_rad > 0.0);
}

#[test]
fn swashplate_phase_rotates_the_cyclic() {
    // With theta_jg = c cos(psi + d) + s sin(psi + d), d = -9.7 deg, the blade pitch at
    // psi = 0 is c cos d + s sin d, and at psi = 90 deg it is s cos d - c sin d: evaluate J-GenHel's
    // expression directly at the two azimuths (independent of the conversion formula).
    let m = Mixer::uh60a().unwrap();
    let st = stick(30.0, 70.0, 40.0, 50.0);
    let [c_jg, s_jg, _, _] = m.jgenhel_deg(&st);
    let d = -9.7f64.to_radians();
    let pitch_at = |psi: f64| c_jg * (psi + d).cos() + s_jg * (psi + d).sin();
    let p = m.pitch(&st);
    assert!((p.theta1c_rad * RAD_TO_DEG - pitch_at(0.0)).abs() < 1e-12);
    assert!((p.theta1s_rad * RAD_TO_DEG - pitch_at(std::f64::consts::FRAC_PI_2)).abs() < 1e-12);
}
