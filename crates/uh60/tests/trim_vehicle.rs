//! Trim of the assembled vehicle: convergence from hover to 150 kt and over the span range, the
//! study's calibration point and GenHel's TM-85890 Table 4 sweep. The differences from the
//! references are printed (run with `--nocapture`) and reported, not tuned away; the assertions are
//! convergence, the residual, and the signs the specification states.

use uh60::genhel_sticks::{GenhelSticks, SticksIn};
use uh60::rotor::MainRotor;
use uh60::trim::{trim, LateralConstraint, TrimOptions, TrimRequest, TrimResult};
use uh60::units::{FT_TO_M, HP_TO_W, KT_TO_M_PER_S, RAD_TO_DEG};
use uh60::vehicle::{Vehicle, VehicleConfig};

fn vehicle(config: &VehicleConfig) -> Vehicle<MainRotor> {
    Vehicle::new(config).expect("vehicle data")
}

fn level(kt: f64, radius_ft: f64, altitude_ft: f64) -> TrimRequest {
    TrimRequest::level(
        kt * KT_TO_M_PER_S,
        altitude_ft * FT_TO_M,
        radius_ft * FT_TO_M,
    )
}

fn print_row(label: &str, r: &TrimResult) {
    let o = &r.observed;
    eprintln!(
        "{label:>10}: lat {:6.2} lon {:6.2} col {:6.2} ped {:6.2} tht {:6.2} % | th0 {:6.2} th1s {:6.2} th1c {:6.2} th0TR {:6.2} phi {:6.2} theta {:6.2} deg | Pi {:7.1} Pp {:7.1} Ptot {:7.1} Ptr {:6.1} hp | res {:.1e} {:.1e} | it {} conv {} {}",
        r.inputs.sticks.lateral, r.inputs.sticks.longitudinal, r.inputs.sticks.collective, r.inputs.sticks.pedal,
        r.inputs.sticks.throttle, o.theta0_rad * RAD_TO_DEG, o.theta1s_rad * RAD_TO_DEG,
        o.theta1c_rad * RAD_TO_DEG, o.theta0_tr_rad * RAD_TO_DEG, r.phi_rad * RAD_TO_DEG,
        r.theta_rad * RAD_TO_DEG, o.power_induced_w / HP_TO_W, o.power_profile_w / HP_TO_W,
        o.power_total_w / HP_TO_W, o.tail_power_w / HP_TO_W,
        r.residual[..3].iter().fold(0.0_f64, |a, b| a.max(b.abs())),
        r.residual[3..6].iter().fold(0.0_f64, |a, b| a.max(b.abs())),
        r.iterations, r.converged, r.message
    );
}

fn assert_trimmed(r: &TrimResult) {
    assert!(r.converged, "{}", r.message);
    // The trim's own tolerance: 1e-3 m/s^2 (1e-4 g) and 1e-3 rad/s^2.
    for a in &r.residual[..3] {
        assert!(a.abs() < 1e-3);
    }
    for a in &r.residual[3..6] {
        assert!(a.abs() < 1e-3);
    }
}

#[test]
fn hover_40_and_80_kt_converge() {
    let v = vehicle(&VehicleConfig::study());
    for kt in [0.0, 40.0, 80.0] {
        let r = trim(&v, &level(kt, 26.8, 200.0), &TrimOptions::default()).unwrap();
        print_row(&format!("{kt} kt"), &r);
        assert_trimmed(&r);
    }
}

/// The study's calibration point (scenarios.md): 40 kt, 18,300 lb, R = 26.8 ft.
#[test]
fn calibration_point_40_kt() {
    let v = vehicle(&VehicleConfig::study());
    let r = trim(&v, &level(40.0, 26.8, 0.0), &TrimOptions::default()).unwrap();
    print_row("40 kt", &r);
    assert_trimmed(&r);
    let o = &r.observed;
    let rows = [
        ("theta0 deg", o.theta0_rad * RAD_TO_DEG, 15.6),
        ("theta1s deg", o.theta1s_rad * RAD_TO_DEG, -3.38),
        ("theta1c deg", o.theta1c_rad * RAD_TO_DEG, 1.74),
        ("theta0TR deg", o.theta0_tr_rad * RAD_TO_DEG, 13.80),
        ("phi deg", r.phi_rad * RAD_TO_DEG, -1.12),
        ("theta deg", r.theta_rad * RAD_TO_DEG, 2.35),
        ("P induced hp", o.power_induced_w / HP_TO_W, 853.9),
        ("P profile hp", o.power_profile_w / HP_TO_W, 340.7),
        ("P total hp", o.power_total_w / HP_TO_W, 1194.6),
    ];
    eprintln!(
        "{:>14} {:>9} {:>9} {:>9}",
        "quantity", "model", "paper", "diff"
    );
    for (n, m, p) in rows {
        eprintln!("{n:>14} {m:9.2} {p:9.2} {:9.2}", m - p);
    }
    // The specification's sign convention check: the 40 kt trim has theta1s < 0, theta1c > 0.
    assert!(o.theta1s_rad < 0.0 && o.theta1c_rad > 0.0);
}

/// Trim converges at the ends of the span range.
#[test]
fn span_range_ends_converge() {
    let v = vehicle(&VehicleConfig::study());
    for radius_ft in [22.8, 31.5] {
        let r = trim(&v, &level(40.0, radius_ft, 200.0), &TrimOptions::default()).unwrap();
        print_row(&format!("R {radius_ft}"), &r);
        assert_trimmed(&r);
    }
}

/// GenHel's TM-85890 Table 4 (16,400 lb, level flight; sea level assumed). Stick inches to percent
/// by `uh60::genhel_sticks` (J-GenHel's travel; cyclic and pedal from centre, collective from the
/// bottom).
#[test]
fn genhel_table4_sweep() {
    let v = vehicle(&VehicleConfig::genhel_16400());
    let sticks = GenhelSticks::uh60a().unwrap();
    let table = uh60::data::TRIM_GENHEL_TM85890_TABLE4;
    let mut rdr = csv::Reader::from_reader(table.as_bytes());
    eprintln!(
        "{:>5} | {:>17} | {:>17} | {:>17} | {:>17} | {:>17} | {:>17}",
        "kt", "lat % (m/G/d)", "lon %", "col %", "ped %", "theta deg", "phi deg"
    );
    let mut previous: Option<TrimResult> = None;
    for rec in rdr.records() {
        let rec = rec.unwrap();
        let f = |i: usize| rec[i].parse::<f64>().unwrap();
        let (kt, lon_in, lat_in, col_in, ped_in, theta_deg, phi_deg) =
            (f(0), f(1), f(3), f(4), f(5), f(6), f(7));
        let mut req = level(kt, 26.83, 0.0);
        if kt >= 60.0 {
            req.lateral = LateralConstraint::ZeroBank;
        }
        let mut opts = TrimOptions::default();
        if let Some(p) = &previous {
            opts.initial_sticks_pct = p.inputs.sticks.flight();
            opts.initial_theta_rad = p.theta_rad;
        }
        let r = trim(&v, &req, &opts).unwrap();
        let g = sticks.to_pct(&SticksIn {
            lateral_in: lat_in,
            longitudinal_in: lon_in,
            collective_in: col_in,
            pedal_in: ped_in,
        });
        let genhel = [
            g.lateral,
            g.longitudinal,
            g.collective,
            g.pedal,
            theta_deg,
            phi_deg,
        ];
        let model = [
            r.inputs.sticks.lateral,
            r.inputs.sticks.longitudinal,
            r.inputs.sticks.collective,
            r.inputs.sticks.pedal,
            r.theta_rad * RAD_TO_DEG,
            r.phi_rad * RAD_TO_DEG,
        ];
        let cells: Vec<String> = model
            .iter()
            .zip(&genhel)
            .map(|(m, g)| format!("{m:5.1} {g:5.1} {:+5.1}", m - g))
            .collect();
        eprintln!("{kt:5.0} | {} | conv {}", cells.join(" | "), r.converged);
        assert_trimmed(&r);
        previous = Some(r);
    }
}

/// Hover to 150 kt in 10 kt steps (release build recommended: `cargo test --release -- --ignored`).
#[test]
#[ignore = "about 16 trims; run in release"]
fn airspeed_sweep_to_150_kt() {
    let v = vehicle(&VehicleConfig::study());
    let mut previous: Option<TrimResult> = None;
    for i in 0..=15 {
        let kt = 10.0 * i as f64;
        let mut opts = TrimOptions::default();
        if let Some(p) = &previous {
            opts.initial_sticks_pct = p.inputs.sticks.flight();
            opts.initial_theta_rad = p.theta_rad;
            opts.initial_phi_or_beta_rad = p.phi_rad;
        }
        let r = trim(&v, &level(kt, 26.8, 200.0), &opts).unwrap();
        print_row(&format!("{kt} kt"), &r);
        assert_trimmed(&r);
        previous = Some(r);
    }
}
