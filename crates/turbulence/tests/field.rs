//! The field's mechanics: exactness of the discretisation, the seeded sequence, the state
//! round trip, zero intensity, the frozen field at zero airspeed, the heading rotation and the
//! 1-cosine gust against its formula.

use turbulence::dryden::{first_order_transition, second_order_transition, SECOND_ORDER_OUTPUT};
use turbulence::spectrum::transverse_autocorrelation;
use turbulence::{ramp_in_factor, DrydenParameters, Field, Gust, GustAxis, TurbulenceError};

type M2 = [[f64; 2]; 2];

fn mul(a: &M2, b: &M2) -> M2 {
    let mut c = [[0.0; 2]; 2];
    for i in 0..2 {
        for j in 0..2 {
            c[i][j] = a[i][0] * b[0][j] + a[i][1] * b[1][j];
        }
    }
    c
}

fn transpose(a: &M2) -> M2 {
    [[a[0][0], a[1][0]], [a[0][1], a[1][1]]]
}

/// Noise covariance `C C^T` of a transition.
fn covariance(s: f64) -> M2 {
    let (_, c) = second_order_transition(s);
    mul(&c, &transpose(&c))
}

fn params() -> DrydenParameters {
    DrydenParameters::new([1.5, 1.0, 0.7], [200.0, 120.0, 60.0]).unwrap()
}

fn no_gust() -> Gust {
    Gust::new(0.0, 100.0, 0.0, GustAxis::Down).unwrap()
}

fn series(field: &mut Field, n: usize, h: f64, v: f64) -> Vec<[f64; 3]> {
    (0..n)
        .map(|k| {
            field.step(k as f64 * h, h, v).unwrap();
            field.sample(0.3).unwrap().wind_ned_m_per_s
        })
        .collect()
}

#[test]
fn transitions_keep_unit_variance_at_every_step_length() {
    // Stationarity: F F^T + C C^T = I (and a^2 + b^2 = 1) from tiny to huge steps; 1e-12
    // absolute is rounding of unit-size quantities.
    for s in [1e-9, 1e-6, 1e-3, 0.05, 0.5, 1.0, 3.0, 30.0, 800.0] {
        let (a, b) = first_order_transition(s);
        assert!((a * a + b * b - 1.0).abs() < 1e-12, "s {s}");
        let (f, _) = second_order_transition(s);
        let ff = mul(&f, &transpose(&f));
        let q = covariance(s);
        for i in 0..2 {
            for j in 0..2 {
                let id = if i == j { 1.0 } else { 0.0 };
                assert!((ff[i][j] + q[i][j] - id).abs() < 1e-12, "s {s} [{i}][{j}]");
            }
        }
    }
}

#[test]
fn one_long_step_is_two_short_ones() {
    // Exact discretisation (Chapman-Kolmogorov): F(2s) = F(s)^2 and
    // Q(2s) = F(s) Q(s) F(s)^T + Q(s). Relative 1e-12 (rounding) on the elements' scale.
    for s in [1e-4, 0.01, 0.3, 2.0] {
        let (f1, _) = second_order_transition(s);
        let (f2, _) = second_order_transition(2.0 * s);
        let q1 = covariance(s);
        let q2 = covariance(2.0 * s);
        let ff = mul(&f1, &f1);
        let fqf = mul(&mul(&f1, &q1), &transpose(&f1));
        let scale = q2[1][1];
        for i in 0..2 {
            for j in 0..2 {
                assert!((ff[i][j] - f2[i][j]).abs() < 1e-12, "F s {s}");
                assert!(
                    (fqf[i][j] + q1[i][j] - q2[i][j]).abs() < 1e-12 * scale.max(1e-300),
                    "Q s {s} [{i}][{j}]: {} vs {}",
                    fqf[i][j] + q1[i][j],
                    q2[i][j]
                );
            }
        }
        let (a1, _) = first_order_transition(s);
        let (a2, _) = first_order_transition(2.0 * s);
        assert!((a1 * a1 - a2).abs() < 1e-15);
    }
}

#[test]
fn the_second_order_autocorrelation_is_drydens() {
    // E[v(x) v(0)] / sigma^2 = c^T F(x / L) c with the output weights c, against the closed form
    // exp(-r) (1 - r / 2) computed independently (spectrum.rs); rounding only.
    let c = SECOND_ORDER_OUTPUT;
    for r in [0.0, 0.1, 0.5, 1.0, 2.0, 5.0] {
        let (f, _) = second_order_transition(r);
        let got =
            c[0] * (f[0][0] * c[0] + f[0][1] * c[1]) + c[1] * (f[1][0] * c[0] + f[1][1] * c[1]);
        let want = transverse_autocorrelation(r * 80.0, 1.0, 80.0);
        assert!((got - want).abs() < 1e-14, "r {r}: {got} vs {want}");
    }
}

#[test]
fn same_seed_same_series_other_seed_another() {
    let mut a = Field::start(params(), no_gust(), 7);
    let mut b = Field::start(params(), no_gust(), 7);
    let mut c = Field::start(params(), no_gust(), 8);
    let (sa, sb, sc) = (
        series(&mut a, 500, 0.01, 25.0),
        series(&mut b, 500, 0.01, 25.0),
        series(&mut c, 500, 0.01, 25.0),
    );
    assert!(sa
        .iter()
        .flatten()
        .zip(sb.iter().flatten())
        .all(|(x, y)| x.to_bits() == y.to_bits()));
    // Another seed: every sample differs.
    assert!(sa
        .iter()
        .flatten()
        .zip(sc.iter().flatten())
        .all(|(x, y)| x != y));
}

#[test]
fn negative_seeds_are_seeds_too() {
    let mut a = Field::start(params(), no_gust(), -1);
    let mut b = Field::start(params(), no_gust(), i32::MAX);
    assert_ne!(series(&mut a, 3, 0.01, 25.0), series(&mut b, 3, 0.01, 25.0));
}

#[test]
fn restored_parts_replay_bit_for_bit() {
    let mut a = Field::start(params(), no_gust(), 99);
    series(&mut a, 333, 0.02, 30.0);
    let saved = a.to_parts();
    let rest = series(&mut a, 400, 0.02, 30.0);
    let mut b = Field::from_parts(params(), no_gust(), 0.0, &saved).unwrap();
    let replay = series(&mut b, 400, 0.02, 30.0);
    assert!(rest
        .iter()
        .flatten()
        .zip(replay.iter().flatten())
        .all(|(x, y)| x.to_bits() == y.to_bits()));
}

#[test]
fn a_ramp_in_scales_the_same_series_from_calm_to_whole() {
    // Steps of 0.01 s at 30 m/s over a 5 s ramp: the ramped series is the unramped one times
    // (1 - cos(pi t / 5)) / 2 at the end of each step, to rounding (1e-13 m/s: the heading rotation
    // of the scaled components and the time summed step by step).
    let (h, ramp_s) = (0.01, 5.0);
    let mut plain = Field::start(params(), no_gust(), 21);
    let mut ramped = Field::start(params(), no_gust(), 21)
        .ramped_in(ramp_s)
        .unwrap();
    assert_eq!(ramped.sample(0.3).unwrap().wind_ned_m_per_s, [0.0; 3]);
    let a = series(&mut plain, 1000, h, 30.0);
    let b = series(&mut ramped, 1000, h, 30.0);
    for (k, (x, y)) in a.iter().zip(&b).enumerate() {
        let t = (k + 1) as f64 * h;
        let f = 0.5 * (1.0 - (std::f64::consts::PI * t / ramp_s).cos());
        let f = if t >= ramp_s - 1e-9 { 1.0 } else { f };
        for i in 0..3 {
            assert!((y[i] - f * x[i]).abs() <= 1e-13, "t {t} axis {i}");
        }
    }
    // From the ramp's end on, bit for bit the unramped series.
    assert!(a[500..].iter().zip(&b[500..]).all(|(x, y)| x == y));
}

#[test]
fn the_ramp_in_factor_starts_and_ends_flat() {
    // Zero value and slope at t = 0, one and zero slope at t = T (the 1-cosine's ends); half way
    // one half; no ramp (T = 0) is one from the start.
    let ramp = 8.0;
    let slope = |t: f64| (ramp_in_factor(t + 1e-6, ramp) - ramp_in_factor(t - 1e-6, ramp)) / 2e-6;
    assert_eq!(ramp_in_factor(0.0, ramp), 0.0);
    assert!(slope(1e-6).abs() < 1e-6 && slope(ramp - 1e-6).abs() < 1e-6);
    assert!((ramp_in_factor(4.0, ramp) - 0.5).abs() < 1e-15);
    assert_eq!(ramp_in_factor(ramp, ramp), 1.0);
    assert_eq!(ramp_in_factor(0.0, 0.0), 1.0);
}

#[test]
fn a_ramp_in_time_is_checked_and_restored_with_the_parts() {
    for bad in [-1.0, f64::NAN, f64::INFINITY] {
        let refused = Field::start(params(), no_gust(), 1).ramped_in(bad);
        assert!(
            matches!(refused, Err(TurbulenceError::RampTime(_))),
            "{bad}"
        );
    }
    let mut a = Field::start(params(), no_gust(), 4).ramped_in(3.0).unwrap();
    series(&mut a, 100, 0.01, 30.0); // 1 s into the 3 s ramp
    let saved = a.to_parts();
    let rest = series(&mut a, 400, 0.01, 30.0);
    let mut b = Field::from_parts(params(), no_gust(), 3.0, &saved).unwrap();
    assert_eq!(series(&mut b, 400, 0.01, 30.0), rest);
}

#[test]
fn zero_intensity_gives_exactly_zero() {
    let quiet = DrydenParameters::new([0.0; 3], [100.0; 3]).unwrap();
    let mut f = Field::start(quiet, no_gust(), 3);
    for (k, heading) in [0.0, 1.0, -2.5, 3.0].iter().cycle().take(200).enumerate() {
        f.step(k as f64 * 0.01, 0.01, 20.0).unwrap();
        let s = f.sample(*heading).unwrap();
        for x in s.wind_ned_m_per_s.iter().chain(&s.track_m_per_s) {
            assert_eq!(x.to_bits(), 0.0f64.to_bits(), "not +0.0");
        }
    }
}

#[test]
fn at_zero_airspeed_the_field_is_frozen() {
    let mut f = Field::start(params(), no_gust(), 5);
    let before = f.sample(0.0).unwrap();
    for k in 0..50 {
        f.step(k as f64 * 0.1, 0.1, 0.0).unwrap();
    }
    assert_eq!(f.sample(0.0).unwrap(), before);
}

#[test]
fn heading_rotates_track_components_to_north_and_east() {
    let mut f = Field::start(params(), no_gust(), 11);
    f.step(0.0, 0.5, 20.0).unwrap();
    let s0 = f.sample(0.0).unwrap();
    let [u, v, w] = s0.track_m_per_s;
    assert_eq!(s0.wind_ned_m_per_s, [u, v, w]);
    // Heading east (90 deg): along-track is east, right of it is south.
    let s90 = f.sample(std::f64::consts::FRAC_PI_2).unwrap();
    let n = s90.wind_ned_m_per_s;
    assert!((n[0] + v).abs() < 1e-15 && (n[1] - u).abs() < 1e-15 && n[2] == w);
    assert_eq!(s90.track_m_per_s, s0.track_m_per_s);
}

/// The gust formula, written out: (A / 2) (1 - cos(2 pi x / L)) inside, 0 outside.
fn one_minus_cosine(a: f64, l: f64, x: f64) -> f64 {
    if x <= 0.0 || x >= l {
        0.0
    } else {
        0.5 * a * (1.0 - (2.0 * std::f64::consts::PI * x / l).cos())
    }
}

#[test]
fn the_gust_follows_its_formula_over_time() {
    // Quiet turbulence, a 3 m/s upward gust (down axis, negative) 150 m long from t = 2 s, flown
    // at 25 m/s: it lasts 6 s. Samples every 0.05 s against the formula at x = V (t - 2);
    // 1e-12 m/s: the distance is a sum of steps (rounding) and libm's cosine.
    let quiet = DrydenParameters::new([0.0; 3], [100.0; 3]).unwrap();
    let gust = Gust::new(-3.0, 150.0, 2.0, GustAxis::Down).unwrap();
    let mut f = Field::start(quiet, gust, 1);
    let (h, v) = (0.05, 25.0);
    let mut peak: f64 = 0.0;
    for k in 0..200 {
        let t = k as f64 * h;
        f.step(t, h, v).unwrap();
        let end = t + h;
        let want = one_minus_cosine(-3.0, 150.0, v * (end - 2.0));
        let got = f.sample(0.7).unwrap().wind_ned_m_per_s;
        assert!(
            (got[2] - want).abs() < 1e-12,
            "t {end}: {} vs {want}",
            got[2]
        );
        assert_eq!((got[0], got[1]), (0.0, 0.0));
        peak = peak.min(got[2]);
    }
    // The peak is the amplitude, reached at x = L / 2 (t = 5 s, a sample time).
    assert!((peak + 3.0).abs() < 1e-12, "peak {peak}");
}

#[test]
fn a_gust_starting_inside_a_step_counts_only_the_part_after_its_start() {
    let quiet = DrydenParameters::new([0.0; 3], [100.0; 3]).unwrap();
    let gust = Gust::new(2.0, 40.0, 0.25, GustAxis::North).unwrap();
    let mut f = Field::start(quiet, gust, 1);
    f.step(0.0, 1.0, 10.0).unwrap();
    // 0.75 s after the start at 10 m/s: x = 7.5 m.
    assert!((f.gust_distance_m() - 7.5).abs() < 1e-15);
    let got = f.sample(0.0).unwrap().wind_ned_m_per_s;
    assert!((got[0] - one_minus_cosine(2.0, 40.0, 7.5)).abs() < 1e-14);
    assert_eq!(got[1], 0.0);
}

#[test]
fn gust_axes_and_refusals() {
    assert_eq!(GustAxis::from_code(2), Ok(GustAxis::East));
    assert_eq!(GustAxis::from_code(0), Err(TurbulenceError::GustAxis(0)));
    assert_eq!(GustAxis::from_code(4), Err(TurbulenceError::GustAxis(4)));
    assert_eq!(
        Gust::new(1.0, 0.0, 0.0, GustAxis::Down),
        Err(TurbulenceError::GustLength(0.0))
    );
    assert!(Gust::new(f64::NAN, 1.0, 0.0, GustAxis::Down).is_err());
    assert!(Gust::new(1.0, 1.0, f64::INFINITY, GustAxis::Down).is_err());
}

#[test]
fn bad_step_inputs_are_refused_and_change_nothing() {
    let mut f = Field::start(params(), no_gust(), 5);
    let before = f.clone();
    assert_eq!(f.step(0.0, 0.1, -1.0), Err(TurbulenceError::Airspeed(-1.0)));
    assert!(f.step(0.0, 0.1, f64::NAN).is_err());
    assert!(f.step(0.0, 0.0, 10.0).is_err());
    assert!(f.step(f64::NAN, 0.1, 10.0).is_err());
    assert_eq!(f, before);
    assert_eq!(
        f.sample(f64::INFINITY),
        Err(TurbulenceError::Heading(f64::INFINITY))
    );
}
