//! Span morphing at the calibration condition (40 kt, 18,300 lb, sea-level standard at 200 ft):
//! trims at R_span = 22.8 ... 31.5 ft show the directions `spec/scenarios.md` lists. The
//! assertions are directions only (signs of differences against the 26.8 ft baseline); the
//! numbers are in `docs/validation.md`.

use uh60::rotor::MainRotor;
use uh60::trim::{trim, TrimOptions, TrimRequest, TrimResult};
use uh60::units::{FT_TO_M, KT_TO_M_PER_S};
use uh60::vehicle::{Vehicle, VehicleConfig};

fn trim_at(v: &Vehicle<MainRotor>, radius_ft: f64) -> TrimResult {
    let req = TrimRequest::level(40.0 * KT_TO_M_PER_S, 200.0 * FT_TO_M, radius_ft * FT_TO_M);
    let r = trim(v, &req, &TrimOptions::default()).expect("valid request");
    assert!(r.converged, "R = {radius_ft} ft: {}", r.message);
    r
}

/// Coning at psi = 0 on the periodic orbit (mean of the four blades: the multi-blade beta0).
fn coning_rad(r: &TrimResult) -> f64 {
    r.vehicle_state().rotor.beta.iter().sum::<f64>() / 4.0
}

#[test]
fn retraction_and_extension_directions() {
    let v = Vehicle::new(&VehicleConfig::study()).expect("vehicle data");
    let radii_ft = [22.8, 24.8, 26.8, 28.8, 30.3, 31.5];
    let t: Vec<TrimResult> = radii_ft.iter().map(|&r| trim_at(&v, r)).collect();
    let (ret, base, ext) = (&t[0], &t[2], &t[5]);
    let o = |r: &TrimResult| r.observed;
    let (or, ob, oe) = (o(ret), o(base), o(ext));

    // Retraction (22.8 ft vs 26.8 ft): less disk area and tip speed need more collective and
    // coning, more torque (so more tail-rotor collective), more induced power, less profile power.
    assert!(or.theta0_rad > ob.theta0_rad, "retraction: collective up");
    assert!(coning_rad(ret) > coning_rad(base), "retraction: coning up");
    assert!(
        or.theta0_tr_rad > ob.theta0_tr_rad,
        "retraction: tail-rotor collective up"
    );
    assert!(or.torque_nm > ob.torque_nm, "retraction: torque up");
    assert!(
        or.power_induced_w > ob.power_induced_w,
        "retraction: induced up"
    );
    assert!(
        or.power_profile_w < ob.power_profile_w,
        "retraction: profile down"
    );
    assert!(or.power_total_w > ob.power_total_w, "retraction: total up");

    // Extension (31.5 ft vs 26.8 ft): induced down, profile up by more than induced falls (so the
    // total rises), and by more than retraction raises the total; coning down.
    assert!(
        oe.power_induced_w < ob.power_induced_w,
        "extension: induced down"
    );
    let d_profile = oe.power_profile_w - ob.power_profile_w;
    let d_induced = ob.power_induced_w - oe.power_induced_w;
    assert!(d_profile > d_induced, "extension: profile up strongly");
    assert!(
        oe.power_total_w - ob.power_total_w > or.power_total_w - ob.power_total_w,
        "extension: total up more than for retraction"
    );
    assert!(coning_rad(ext) < coning_rad(base), "extension: coning down");

    // Collective first down then up with extension: an interior minimum between 26.8 and 31.5 ft.
    let theta0: Vec<f64> = t[2..].iter().map(|r| r.observed.theta0_rad).collect();
    let (i_min, _) = theta0
        .iter()
        .enumerate()
        .min_by(|a, b| a.1.total_cmp(b.1))
        .expect("non-empty");
    assert!(
        i_min > 0 && i_min < theta0.len() - 1,
        "extension: collective minimum inside (26.8, 31.5) ft, got {theta0:?}"
    );
    // Monotone collective and power trends on the retraction side.
    assert!(t[0].observed.theta0_rad > t[1].observed.theta0_rad);
    assert!(t[1].observed.theta0_rad > t[2].observed.theta0_rad);
    assert!(t[0].observed.power_induced_w > t[1].observed.power_induced_w);
}
