//! The adapter through the `fmi2::Model` trait, as the FMI layer drives it.

use fmi2::{InstanceContext, Logger, Model, ModelError, StepOutcome};
use turbulence::standard::low_altitude;
use turbulence_fmu::{start, vr, Turbulence};

const OUTPUTS: [u32; 7] = [
    vr::WIND_NORTH,
    vr::WIND_EAST,
    vr::WIND_DOWN,
    vr::TURBULENCE_U,
    vr::TURBULENCE_V,
    vr::TURBULENCE_W,
    vr::GUST_SPEED,
];

fn instance() -> (Turbulence, Logger) {
    let ctx = InstanceContext {
        instance_name: "t".into(),
        resource_dir: None,
    };
    let log = Logger::default();
    (Turbulence::instantiate(&ctx, &log).unwrap(), log)
}

fn moderate(seed: i32) -> (Turbulence, Logger) {
    let (mut m, log) = instance();
    m.set_integer(vr::TURBULENCE_INTENSITY, 2, &log).unwrap();
    m.set_integer(vr::TURBULENCE_SEED, seed, &log).unwrap();
    (m, log)
}

fn outputs(m: &Turbulence) -> Vec<f64> {
    OUTPUTS.iter().map(|&v| m.get_real(v).unwrap()).collect()
}

/// `n` steps of `h` from `t0`, with the heading turning; the outputs after each.
fn fly(m: &mut Turbulence, log: &Logger, t0: f64, h: f64, n: usize) -> Vec<Vec<f64>> {
    (0..n)
        .map(|k| {
            let t = t0 + k as f64 * h;
            m.set_real(vr::HEADING, 0.01 * t, log).unwrap();
            assert_eq!(m.do_step(t, h, log), StepOutcome::Complete);
            outputs(m)
        })
        .collect()
}

fn bits(rows: &[Vec<f64>]) -> Vec<u64> {
    rows.iter().flatten().map(|x| x.to_bits()).collect()
}

#[test]
fn by_default_every_output_is_exactly_zero() {
    let (mut m, log) = instance();
    m.enter_initialization(&log).unwrap();
    assert!(outputs(&m).iter().all(|x| x.to_bits() == 0));
    m.exit_initialization(&log).unwrap();
    for row in fly(&mut m, &log, 0.0, 0.01, 300) {
        assert!(row.iter().all(|x| x.to_bits() == 0), "{row:?}");
    }
}

#[test]
fn default_lengths_are_the_standards_at_200_ft() {
    let p = low_altitude(200.0 * 0.3048, 1.0).unwrap();
    for (start, want) in [
        (start::TURBULENCE_LENGTH_U, p.length_m[0]),
        (start::TURBULENCE_LENGTH_V, p.length_m[1]),
        (start::TURBULENCE_LENGTH_W, p.length_m[2]),
    ] {
        assert!((start - want).abs() < 1e-12 * want, "{start} vs {want}");
    }
    assert_eq!(start::TURBULENCE_ALTITUDE, 60.96);
}

#[test]
fn applied_parameters_show_the_standards_values() {
    // Moderate at 200 ft (hand values: crates/turbulence/tests/standard_values.rs).
    let (mut m, log) = moderate(1);
    m.enter_initialization(&log).unwrap();
    let got: Vec<f64> = (vr::TURBULENCE_APPLIED_SIGMA_U..=vr::TURBULENCE_APPLIED_LENGTH_W)
        .map(|v| m.get_real(v).unwrap())
        .collect();
    let want = [
        2.371_660_887_8,
        2.371_660_887_8,
        1.543_333_333_3,
        221.219_559_857_9,
        221.219_559_857_9,
        60.96,
    ];
    for (g, w) in got.iter().zip(want) {
        assert!((g - w).abs() < 1e-9 * w, "{g} vs {w}");
    }
    // Custom: the parameters as set.
    m.set_integer(vr::TURBULENCE_INTENSITY, 0, &log).unwrap();
    m.set_real(vr::TURBULENCE_SIGMA_V, 0.8, &log).unwrap();
    assert_eq!(m.get_real(vr::TURBULENCE_APPLIED_SIGMA_V).unwrap(), 0.8);
}

#[test]
fn initialisation_previews_the_start_the_run_takes() {
    // Without a ramp-in the start is the stationary draw.
    let (mut m, log) = moderate(42);
    m.set_real(vr::TURBULENCE_RAMP_TIME, 0.0, &log).unwrap();
    m.enter_initialization(&log).unwrap();
    let preview = outputs(&m);
    assert!(preview[..6].iter().all(|x| *x != 0.0));
    m.exit_initialization(&log).unwrap();
    assert_eq!(bits(&[preview]), bits(&[outputs(&m)]));
}

#[test]
fn by_default_the_turbulence_ramps_in_from_calm() {
    // The default ramp-in (10 s): calm at the start and in the preview, then the stationary
    // series scaled by (1 - cos(pi t / T)) / 2, and the unramped one from T on (bit for bit).
    assert_eq!(start::TURBULENCE_RAMP_TIME, 10.0);
    let (mut ramped, log) = moderate(42);
    ramped.enter_initialization(&log).unwrap();
    assert!(outputs(&ramped).iter().all(|x| *x == 0.0));
    ramped.exit_initialization(&log).unwrap();
    assert!(outputs(&ramped).iter().all(|x| *x == 0.0));
    let (mut plain, _) = moderate(42);
    plain.set_real(vr::TURBULENCE_RAMP_TIME, 0.0, &log).unwrap();
    plain.exit_initialization(&log).unwrap();
    let (a, b) = (
        fly(&mut ramped, &log, 0.0, 0.05, 400),
        fly(&mut plain, &log, 0.0, 0.05, 400),
    );
    let quarter = 0.5 * (1.0 - (std::f64::consts::PI * 0.25).cos()); // t = 2.5 s (row 49)
    for i in 0..6 {
        assert!((a[49][i] - quarter * b[49][i]).abs() < 1e-12, "axis {i}");
    }
    assert_eq!(bits(&a[200..]), bits(&b[200..]));
    assert!(ramped
        .set_real(vr::TURBULENCE_RAMP_TIME, -1.0, &log)
        .is_err());
}

#[test]
fn same_seed_same_series_another_seed_another() {
    let run = |seed| {
        let (mut m, log) = moderate(seed);
        m.exit_initialization(&log).unwrap();
        fly(&mut m, &log, 0.0, 0.02, 400)
    };
    assert_eq!(bits(&run(5)), bits(&run(5)));
    // Another seed: every turbulence output differs (the gust output is 0 in both).
    let (a, b) = (run(5), run(6));
    for (ra, rb) in a.iter().zip(&b) {
        assert!(ra[..6].iter().zip(&rb[..6]).all(|(x, y)| x != y));
    }
}

#[test]
fn saved_state_replays_bit_for_bit_in_a_fresh_instance() {
    let (mut m, log) = moderate(9);
    m.set_real(vr::GUST_AMPLITUDE, 4.0, &log).unwrap();
    m.set_real(vr::GUST_START_TIME, 1.0, &log).unwrap();
    m.set_real(vr::GUST_LENGTH, 60.0, &log).unwrap();
    m.exit_initialization(&log).unwrap();
    fly(&mut m, &log, 0.0, 0.05, 30);
    // Mid-gust (x = 0.5 s * 20.58 m/s = 10 m of 60 m).
    let saved = m.save_state();
    let rest = fly(&mut m, &log, 1.5, 0.05, 100);
    let (mut fresh, log2) = instance();
    fresh.restore_state(&saved).unwrap();
    assert_eq!(bits(&fly(&mut fresh, &log2, 1.5, 0.05, 100)), bits(&rest));
    // Damaged bytes: refused, the instance unchanged.
    let mut bad = saved.clone();
    bad[0] = 99;
    assert!(fresh.restore_state(&bad).is_err());
    assert!(fresh.restore_state(&saved[..saved.len() - 1]).is_err());
}

#[test]
fn the_gust_through_the_fmu_follows_its_formula() {
    let (mut m, log) = instance();
    m.set_real(vr::GUST_AMPLITUDE, 5.0, &log).unwrap();
    m.set_real(vr::GUST_LENGTH, 80.0, &log).unwrap();
    m.set_real(vr::GUST_START_TIME, 0.5, &log).unwrap();
    m.set_integer(vr::GUST_AXIS, 2, &log).unwrap();
    m.set_real(vr::AIRSPEED, 16.0, &log).unwrap();
    m.exit_initialization(&log).unwrap();
    for k in 0..100 {
        let t = k as f64 * 0.1;
        assert_eq!(m.do_step(t, 0.1, &log), StepOutcome::Complete);
        let x = 16.0 * (t + 0.1 - 0.5);
        let want = if x > 0.0 && x < 80.0 {
            2.5 * (1.0 - (2.0 * std::f64::consts::PI * x / 80.0).cos())
        } else {
            0.0
        };
        // Rounding of the summed distance only.
        assert!((m.get_real(vr::WIND_EAST).unwrap() - want).abs() < 1e-12);
        assert!((m.get_real(vr::GUST_SPEED).unwrap() - want).abs() < 1e-12);
        assert_eq!(m.get_real(vr::WIND_NORTH).unwrap(), 0.0);
    }
}

fn refused(r: Result<(), ModelError>, name: &str) {
    match r {
        Err(ModelError::Error(m)) => assert!(m.contains(name), "{m}"),
        other => panic!("{name}: {other:?}"),
    }
}

#[test]
fn misuse_is_refused_with_the_variable_named_and_nothing_changes() {
    let (mut m, log) = instance();
    refused(
        m.set_real(vr::TURBULENCE_SIGMA_U, -0.1, &log),
        "turbulence.sigma.u",
    );
    refused(
        m.set_real(vr::TURBULENCE_LENGTH_W, 0.0, &log),
        "turbulence.length.w",
    );
    refused(
        m.set_real(vr::TURBULENCE_LENGTH_V, -5.0, &log),
        "turbulence.length.v",
    );
    refused(
        m.set_real(vr::TURBULENCE_ALTITUDE, f64::INFINITY, &log),
        "turbulence.altitude",
    );
    refused(
        m.set_real(vr::TURBULENCE_ALTITUDE, -1.0, &log),
        "turbulence.altitude",
    );
    refused(
        m.set_real(vr::TURBULENCE_WIND_AT20FT, -1.0, &log),
        "turbulence.windAt20ft",
    );
    refused(m.set_real(vr::GUST_LENGTH, 0.0, &log), "gust.length");
    refused(
        m.set_real(vr::GUST_AMPLITUDE, f64::NAN, &log),
        "gust.amplitude",
    );
    refused(
        m.set_integer(vr::TURBULENCE_INTENSITY, 4, &log),
        "turbulence.intensity",
    );
    refused(m.set_integer(vr::GUST_AXIS, 0, &log), "gust.axis");
    m.exit_initialization(&log).unwrap();
    fly(&mut m, &log, 0.0, 0.01, 3);
    let before = m.save_state();
    refused(m.set_real(vr::AIRSPEED, f64::NAN, &log), "airspeed");
    refused(m.set_real(vr::AIRSPEED, -2.0, &log), "airspeed");
    refused(m.set_real(vr::HEADING, f64::NEG_INFINITY, &log), "heading");
    assert_eq!(m.save_state(), before);
    assert_eq!(m.get_real(vr::TURBULENCE_SIGMA_U).unwrap(), 0.0);
    assert_eq!(
        m.get_real(vr::TURBULENCE_LENGTH_W).unwrap(),
        start::TURBULENCE_LENGTH_W
    );
}

#[test]
fn step_before_initialisation_is_an_error() {
    let (mut m, log) = instance();
    assert!(matches!(m.do_step(0.0, 0.1, &log), StepOutcome::Error(_)));
}
