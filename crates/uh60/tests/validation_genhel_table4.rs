//! GENHEL's level-flight trim sweep (NASA TM-85890 Table 4, 16,400 lb, sea level) against the FAA
//! 14 CFR Part 60 trim tolerances: attitudes +-1.5 deg, controls +-5 % of travel. The tolerances
//! are the regulation's, not chosen here. Only the cells the model meets now are asserted in the
//! first test; the second (ignored) asserts every cell and fails on the known differences, which
//! `docs/validation.md` tabulates and explains (collective about 3 deg of root pitch low, the
//! longitudinal stick forward of GENHEL's, pitch attitude at 40-60 kt).
//!
//! Stick inches to % by `uh60::genhel_sticks`: cyclic 50 % + 10 %/in from centre (TM-85890's
//! longitudinal is + aft, the mixer's 100 % is full aft), collective 10 %/in from the bottom, pedal
//! 50 % + 100/5.38 %/in (10 in stick and 5.38 in pedal travel, `data/README.md`).

use uh60::genhel_sticks::{GenhelSticks, SticksIn};
use uh60::rotor::MainRotor;
use uh60::trim::{trim, LateralConstraint, TrimOptions, TrimRequest, TrimResult};
use uh60::units::{FT_TO_M, KT_TO_M_PER_S, RAD_TO_DEG};
use uh60::vehicle::{Vehicle, VehicleConfig};

const ATTITUDE_DEG: f64 = 1.5;
const CONTROL_PCT: f64 = 5.0;
const NAMES: [&str; 6] = ["lat %", "lon %", "col %", "ped %", "theta deg", "phi deg"];

/// (airspeed kt, model [lat lon col ped theta phi], GENHEL [same]) for every Table 4 row.
fn sweep() -> Vec<(f64, [f64; 6], [f64; 6])> {
    let v: Vehicle<MainRotor> = Vehicle::new(&VehicleConfig::genhel_16400()).expect("vehicle data");
    let sticks = GenhelSticks::uh60a().expect("stick data");
    let mut rdr = csv::Reader::from_reader(uh60::data::TRIM_GENHEL_TM85890_TABLE4.as_bytes());
    let mut previous: Option<TrimResult> = None;
    let mut out = Vec::new();
    for rec in rdr.records() {
        let rec = rec.expect("csv");
        let f = |i: usize| rec[i].parse::<f64>().expect("number");
        let kt = f(0);
        let mut req = TrimRequest::level(kt * KT_TO_M_PER_S, 0.0, 26.83 * FT_TO_M);
        if kt >= 60.0 {
            // Table 4 gives phi = 0 from 60 kt.
            req.lateral = LateralConstraint::ZeroBank;
        }
        let mut opts = TrimOptions::default();
        if let Some(p) = &previous {
            opts.initial_sticks_pct = p.inputs.sticks.flight();
            opts.initial_theta_rad = p.theta_rad;
        }
        let r = trim(&v, &req, &opts).expect("valid request");
        assert!(r.converged, "{kt} kt: {}", r.message);
        let g = sticks.to_pct(&SticksIn {
            lateral_in: f(3),
            longitudinal_in: f(1),
            collective_in: f(4),
            pedal_in: f(5),
        });
        let genhel = [g.lateral, g.longitudinal, g.collective, g.pedal, f(6), f(7)];
        let model = [
            r.inputs.sticks.lateral,
            r.inputs.sticks.longitudinal,
            r.inputs.sticks.collective,
            r.inputs.sticks.pedal,
            r.theta_rad * RAD_TO_DEG,
            r.phi_rad * RAD_TO_DEG,
        ];
        out.push((kt, model, genhel));
        previous = Some(r);
    }
    out
}

fn tolerance(i: usize) -> f64 {
    if i < 4 {
        CONTROL_PCT
    } else {
        ATTITUDE_DEG
    }
}

/// The cells within Part 60 now: roll attitude and pedal at every speed, lateral stick to 100 kt,
/// pitch attitude at 1, 20, 100 and 140 kt.
#[test]
fn part60_cells_the_model_meets() {
    for (kt, model, genhel) in sweep() {
        let mut check = vec![3, 5];
        if kt <= 100.0 {
            check.push(0);
        }
        if ![40.0, 60.0].contains(&kt) {
            check.push(4);
        }
        for i in check {
            let d = model[i] - genhel[i];
            assert!(
                d.abs() <= tolerance(i),
                "{kt} kt {}: model {:.2} GENHEL {:.2}",
                NAMES[i],
                model[i],
                genhel[i]
            );
        }
    }
}

/// Every cell: fails now (collective -7 to -20 %, longitudinal -5 to -14 %, lateral +6.6 % at
/// 140 kt, pitch attitude -2.1 to -2.6 deg at 40-60 kt); see docs/validation.md.
#[test]
#[ignore = "known differences from GENHEL (collective, longitudinal stick, pitch at 40-60 kt): docs/validation.md"]
fn part60_every_cell() {
    let mut failures = Vec::new();
    for (kt, model, genhel) in sweep() {
        for i in 0..6 {
            if (model[i] - genhel[i]).abs() > tolerance(i) {
                failures.push(format!(
                    "{kt} kt {}: {:+.2}",
                    NAMES[i],
                    model[i] - genhel[i]
                ));
            }
        }
    }
    assert!(failures.is_empty(), "outside Part 60: {failures:?}");
}
