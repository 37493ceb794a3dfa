//! Reach of the trim over the level-flight grid (issue 10): every point either trims or is refused
//! with a physical limit, never with a bare solver failure, and the limits are what the numbers
//! say (a power limit has the required power above the available; a control stop has the control
//! at its stop). A few points in the default run (the known hard cases); the whole grid, airspeed
//! 0-140 kt x 14,000-22,000 lb x 22.8 / 26.8 / 31.5 ft, and the altitude / temperature corners
//! under `SPANMORPH_LONG=1`.

use uh60::rotor::MainRotor;
use uh60::trim::limit::{Control, Stop};
use uh60::trim::{trim, TrimError, TrimLimit, TrimOptions, TrimRequest, TrimResult};
use uh60::units::{FT_TO_M, KT_TO_M_PER_S, LB_TO_KG};
use uh60::vehicle::{Vehicle, VehicleConfig};

fn vehicle(lb: f64) -> Vehicle<MainRotor> {
    let mut config = VehicleConfig::study();
    config.gross_weight_kg = lb * LB_TO_KG;
    Vehicle::new(&config).expect("vehicle data")
}

fn at(v: &Vehicle<MainRotor>, kt: f64, radius_ft: f64, altitude_ft: f64, isa_k: f64) -> TrimResult {
    let mut req = TrimRequest::level(
        kt * KT_TO_M_PER_S,
        altitude_ft * FT_TO_M,
        radius_ft * FT_TO_M,
    );
    req.temperature_offset_k = isa_k;
    trim(v, &req, &TrimOptions::default()).expect("valid request")
}

/// A trim, or a refusal whose every limit is physical and consistent with the last iterate.
fn check(r: &TrimResult, what: &str) {
    if r.converged {
        assert!(r.limits.is_empty(), "{what}: {:?}", r.limits);
        return;
    }
    assert!(
        !r.limits.is_empty(),
        "{what}: refused without a limit: {}",
        r.message
    );
    for l in &r.limits {
        assert!(l.is_physical(), "{what}: {}", r.message);
        match l {
            TrimLimit::Power {
                required_w,
                available_w,
            } => {
                let a = available_w.expect("the vehicle says what its engines give");
                assert!(*required_w > a, "{what}: {}", r.message);
                // The throttle is at its stop when the power is short.
                assert!(r.inputs.sticks.throttle >= 100.0 - 1e-9, "{what}");
            }
            TrimLimit::ControlStop {
                stop, value_pct, ..
            } => {
                let at_stop = match stop {
                    Stop::Low => *value_pct <= 1e-9,
                    Stop::High => *value_pct >= 100.0 - 1e-9,
                };
                assert!(at_stop, "{what}: {}", r.message);
            }
            TrimLimit::LevelFlightEnds {
                airspeed_m_per_s,
                collective_pct,
                power_required_w,
                power_available_w,
                ..
            } => {
                // The curve ends short of the request, near power or the collective's stop.
                assert!(*airspeed_m_per_s < r.request.airspeed_m_per_s, "{what}");
                let power_fraction = power_available_w.map_or(0.0, |a| power_required_w / a);
                assert!(
                    power_fraction >= 0.9 || *collective_pct >= 90.0,
                    "{what}: {}",
                    r.message
                );
            }
            _ => {}
        }
    }
    // The one-line reason names the condition in display units.
    let e = r.ensure_converged().expect_err("not converged");
    let line = e.to_string();
    assert!(matches!(e, TrimError::NoTrim { .. }), "{line}");
    assert!(
        line.contains(" kt, ") && line.contains(" lb, ") && line.contains(" ft"),
        "{line}"
    );
    assert!(!line.contains('\n'), "{line}");
}

/// The example: 80 kt, 16,000 lb, 22.8 ft stopped at MaxIterations from the default start
/// although the trim exists (`spanmorph trim` finds it at 18,300 lb). It trims, to the tolerance.
#[test]
fn trims_80_kt_16000_lb_short_rotor() {
    let r = at(&vehicle(16_000.0), 80.0, 22.8, 200.0, 0.0);
    assert!(r.converged, "{}", r.message);
    check(&r, "80 kt 16,000 lb 22.8 ft");
    let o = TrimOptions::default();
    for a in &r.residual[..3] {
        assert!(a.abs() < o.linear_tolerance_m_per_s2);
    }
    for a in &r.residual[3..6] {
        assert!(a.abs() < o.angular_tolerance_rad_per_s2);
    }
}

/// 130 kt at 31.5 ft: the long rotor's profile power needs more than full throttle gives.
#[test]
fn power_limit_at_130_kt_long_rotor() {
    let r = at(&vehicle(16_000.0), 130.0, 31.5, 200.0, 0.0);
    assert!(!r.converged);
    check(&r, "130 kt 16,000 lb 31.5 ft");
    assert!(
        r.limits
            .iter()
            .any(|l| matches!(l, TrimLimit::Power { .. })),
        "{}",
        r.message
    );
}

/// Hover at 22,000 lb, 10,000 ft, ISA +20 K on the short rotor: the collective reaches its top
/// stop before the rotor lifts the weight.
#[test]
fn collective_stop_in_a_hot_high_heavy_hover() {
    let r = at(&vehicle(22_000.0), 0.0, 22.8, 10_000.0, 20.0);
    assert!(!r.converged);
    check(&r, "hover 22,000 lb 10,000 ft ISA+20 22.8 ft");
    assert!(
        r.limits.iter().any(|l| matches!(
            l,
            TrimLimit::ControlStop {
                control: Control::Collective,
                stop: Stop::High,
                ..
            }
        )),
        "{}",
        r.message
    );
}

/// 140 kt, 20,000 lb on the short rotor: the attempt at 140 kt stalls far from any equilibrium;
/// the trim curve from hover ends near 60 kt with the collective at its top stop, and that is the
/// limit named (before: "no equilibrium found and no control, power or rotor limit reached").
#[test]
fn level_flight_ends_at_the_collective_stop_heavy_short_rotor() {
    let r = at(&vehicle(20_000.0), 140.0, 22.8, 200.0, 0.0);
    assert!(!r.converged);
    check(&r, "140 kt 20,000 lb 22.8 ft");
    match r.limits.as_slice() {
        [TrimLimit::LevelFlightEnds {
            airspeed_m_per_s,
            collective_pct,
            ..
        }] => {
            // The grid's 60 kt point at this weight and radius trims (docs/results.md), 80 kt
            // does not: the end lies between.
            let kt = airspeed_m_per_s / KT_TO_M_PER_S;
            assert!((60.0..80.0).contains(&kt), "{kt} kt: {}", r.message);
            assert!(*collective_pct >= 90.0, "{}", r.message);
        }
        other => panic!("{other:?}: {}", r.message),
    }
    let line = r.ensure_converged().expect_err("refused").to_string();
    assert!(line.contains("level flight ends near"), "{line}");
    assert!(line.contains("the collective's top stop"), "{line}");
}

fn long() -> bool {
    std::env::var_os("SPANMORPH_LONG").is_some_and(|v| v == "1")
}

/// The whole grid: each point trims or is refused with a physical limit; at 26.8 ft (the
/// baseline) every point from 16,000 to 20,000 lb trims.
#[test]
fn whole_grid_trims_or_names_the_limit() {
    if !long() {
        eprintln!("whole grid skipped (SPANMORPH_LONG=1 runs it)");
        return;
    }
    let mut refused = Vec::new();
    for lb in [14_000.0, 16_000.0, 18_300.0, 20_000.0, 22_000.0] {
        let v = vehicle(lb);
        for radius_ft in [22.8, 26.8, 31.5] {
            for k in 0..=14 {
                let kt = 10.0 * f64::from(k);
                let r = at(&v, kt, radius_ft, 200.0, 0.0);
                let what = format!("{kt} kt {lb} lb {radius_ft} ft");
                eprintln!("{what}: {} {}", r.converged, r.message);
                check(&r, &what);
                if radius_ft == 26.8 && (16_000.0..=20_000.0).contains(&lb) {
                    assert!(r.converged, "{what}: {}", r.message);
                }
                if !r.converged {
                    refused.push(what);
                }
            }
        }
    }
    eprintln!("refused: {}: {refused:?}", refused.len());
}

/// The altitude and temperature corners at the baseline radius and the extremes of weight.
#[test]
fn corners_trim_or_name_the_limit() {
    if !long() {
        eprintln!("corners skipped (SPANMORPH_LONG=1 runs them)");
        return;
    }
    for lb in [14_000.0, 22_000.0] {
        let v = vehicle(lb);
        for (altitude_ft, isa_k) in [
            (0.0, -20.0),
            (0.0, 20.0),
            (10_000.0, -20.0),
            (10_000.0, 20.0),
        ] {
            for radius_ft in [22.8, 26.8, 31.5] {
                for kt in [0.0, 40.0, 80.0, 120.0] {
                    let r = at(&v, kt, radius_ft, altitude_ft, isa_k);
                    let what =
                        format!("{kt} kt {lb} lb {radius_ft} ft {altitude_ft} ft ISA{isa_k:+}");
                    eprintln!("{what}: {} {}", r.converged, r.message);
                    check(&r, &what);
                }
            }
        }
    }
}
