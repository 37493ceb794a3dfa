//! The directions the study reports for span morphing at 40 kt (spec/scenarios.md, "What the
//! physics must show"), from trims of the assembled vehicle at 22.8, 26.83 and 31.5 ft
//! (18,300 lb, 200 ft, ISA). Directions only: the numbers are compared with the study's
//! calibration point in docs/airframe.md, not asserted here.

use uh60::trim::{trim, TrimOptions, TrimRequest, TrimResult};
use uh60::units::{FT_TO_M, G0_M_PER_S2, KT_TO_M_PER_S};
use uh60::vehicle::{Vehicle, VehicleConfig};

fn trim_at(v: &Vehicle, radius_ft: f64) -> TrimResult {
    let req = TrimRequest::level(40.0 * KT_TO_M_PER_S, 61.0, radius_ft * FT_TO_M);
    let r = trim(v, &req, &TrimOptions::default()).unwrap();
    assert!(r.converged, "trim at {radius_ft} ft: {}", r.message);
    r
}

fn coning(r: &TrimResult) -> f64 {
    r.state.rotor.beta.iter().sum::<f64>() / 4.0
}

#[test]
fn retraction_and_extension_trends_at_40_kt() {
    let v = Vehicle::new(&VehicleConfig::study()).unwrap();
    let base = trim_at(&v, 26.83);
    let ret = trim_at(&v, 22.8);
    let ext = trim_at(&v, 31.5);
    let (b, r, e) = (&base.observed, &ret.observed, &ext.observed);
    let w = v.config().gross_weight_kg * G0_M_PER_S2;
    // Thrust stays near weight (within the fuselage and stabilator vertical loads, 3 %).
    for o in [b, r, e] {
        assert!(
            (o.thrust_n / w - 1.0).abs() < 0.03,
            "T/W {}",
            o.thrust_n / w
        );
    }
    // Retraction: collective up, coning up, tail-rotor collective and main-rotor torque up,
    // induced power up, profile power down, total power up.
    assert!(r.theta0_rad > b.theta0_rad);
    assert!(coning(&ret) > coning(&base));
    assert!(r.theta0_tr_rad > b.theta0_tr_rad);
    assert!(r.torque_nm > b.torque_nm);
    assert!(r.power_induced_w > b.power_induced_w);
    assert!(r.power_profile_w < b.power_profile_w);
    assert!(r.power_total_w > b.power_total_w);
    // Extension: induced power down, profile power up strongly, total power up more than for
    // retraction; collective down (first); coning down.
    assert!(e.power_induced_w < b.power_induced_w);
    assert!(e.power_profile_w - b.power_profile_w > b.power_induced_w - e.power_induced_w);
    assert!(e.power_total_w - b.power_total_w > r.power_total_w - b.power_total_w);
    assert!(e.theta0_rad < b.theta0_rad);
    assert!(coning(&ext) < coning(&base));
    // Attitude and cyclic change in opposite senses for retraction and extension.
    let opposite = |x_ret: f64, x_base: f64, x_ext: f64| (x_ret - x_base) * (x_ext - x_base) < 0.0;
    assert!(opposite(ret.theta_rad, base.theta_rad, ext.theta_rad));
    assert!(opposite(ret.phi_rad, base.phi_rad, ext.phi_rad));
    assert!(opposite(r.theta1s_rad, b.theta1s_rad, e.theta1s_rad));
    assert!(opposite(r.theta1c_rad, b.theta1c_rad, e.theta1c_rad));
}
