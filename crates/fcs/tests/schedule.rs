//! The inversion-model schedule: the grid points reproduce their own models exactly, between them
//! the plant is the bilinear blend (checked entry by entry against the blend computed here), the
//! ends hold, the operating point is the one given, and malformed files are refused by reason.

mod common;

use common::{cruise_plant, hover_plant, Plant};
use fcs::inversion::Vector8;
use fcs::schedule::{ScheduleFile, FORMAT_VERSION};
use fcs::{InversionModel, ModelSchedule, OperatingPoint};
use nalgebra::Vector4;

const V1: f64 = 20.0;

/// Two airspeeds (hover, cruise) x two radii (the second radius with 1.2 times the control
/// power), so that every corner differs.
fn file() -> ScheduleFile {
    let stronger = |p: Plant| Plant {
        b1: p.b1 * 1.2,
        ..p
    };
    ScheduleFile {
        format_version: FORMAT_VERSION,
        description: "test".into(),
        airspeed_m_per_s: vec![0.0, V1],
        radius_m: vec![7.0, 9.0],
        models: vec![
            hover_plant().linear_model(),
            stronger(hover_plant()).linear_model(),
            cruise_plant().linear_model(),
            stronger(cruise_plant()).linear_model(),
        ],
        served_radius_m: None,
    }
}

fn trim() -> OperatingPoint {
    OperatingPoint {
        x_trim: Vector8::from_column_slice(&[19.0, 0.1, 0.8, 0.0, 0.0, 0.0, -0.02, 0.03]),
        radius_trim_m: 8.1,
        controls_trim_pct: Vector4::new(48.0, 52.0, 45.0, 55.0),
    }
}

#[test]
fn grid_points_reproduce_their_models_bit_for_bit() {
    let s = ModelSchedule::from_file(&file()).unwrap();
    for (k, (v, r)) in [(0.0, 7.0), (0.0, 9.0), (V1, 7.0), (V1, 9.0)]
        .iter()
        .enumerate()
    {
        let own = InversionModel::from_linear_model(&file().models[k]).unwrap();
        let at = s.model_at(*v, *r, &trim());
        assert_eq!(at.a, own.a, "point {k}");
        assert_eq!(at.m_inv, own.m_inv, "point {k}");
        assert_eq!(at.m_inv_n, own.m_inv_n, "point {k}");
        assert_eq!(at.m_inv_f, own.m_inv_f, "point {k}");
        // The operating point is the one given, not the grid model's.
        assert_eq!(at.x_trim, trim().x_trim);
        assert_eq!(at.controls_trim_pct, trim().controls_trim_pct);
        assert_eq!(at.radius_trim_m, trim().radius_trim_m);
    }
}

#[test]
fn between_grid_points_the_plant_is_the_bilinear_blend() {
    let s = ModelSchedule::from_file(&file()).unwrap();
    let m: Vec<InversionModel> = file()
        .models
        .iter()
        .map(|lm| InversionModel::from_linear_model(lm).unwrap())
        .collect();
    // A quarter of the way in airspeed, three quarters in radius.
    let (fs, ft) = (0.25, 0.75);
    let plant = s.plant_at(fs * V1, 7.0 + ft * 2.0);
    for i in 0..8 {
        for j in 0..8 {
            let want = (1.0 - fs) * ((1.0 - ft) * m[0].a[(i, j)] + ft * m[1].a[(i, j)])
                + fs * ((1.0 - ft) * m[2].a[(i, j)] + ft * m[3].a[(i, j)]);
            assert!(
                (plant.a[(i, j)] - want).abs() <= 1e-12 * (1.0 + want.abs()),
                "a[{i},{j}]"
            );
        }
        for j in 0..4 {
            let want = (1.0 - fs) * ((1.0 - ft) * m[0].b1[(i, j)] + ft * m[1].b1[(i, j)])
                + fs * ((1.0 - ft) * m[2].b1[(i, j)] + ft * m[3].b1[(i, j)]);
            assert!(
                (plant.b1[(i, j)] - want).abs() <= 1e-12 * (1.0 + want.abs()),
                "b1[{i},{j}]"
            );
        }
    }
    // The inversion is that of the blend: M^-1 M = I for the blend's own M.
    let model = s.model_at(fs * V1, 7.0 + ft * 2.0, &trim());
    let identity = model.m_inv * plant.control_matrix();
    assert!((identity - nalgebra::Matrix4::identity()).norm() < 1e-10);
}

#[test]
fn outside_the_grid_the_ends_hold_and_coverage_says_how_far() {
    let s = ModelSchedule::from_file(&file()).unwrap();
    assert_eq!(s.plant_at(-5.0, 7.0), s.plant_at(0.0, 7.0));
    assert_eq!(s.plant_at(V1 + 30.0, 12.0), s.plant_at(V1, 9.0));
    let c = s.coverage(V1 + 3.0, 6.5);
    assert!((c.airspeed_outside_m_per_s() - 3.0).abs() < 1e-12);
    assert!((c.radius_outside_m() - 0.5).abs() < 1e-12);
    assert_eq!(s.coverage(V1 / 2.0, 8.0).airspeed_outside_m_per_s(), 0.0);
}

#[test]
fn a_one_point_axis_is_not_scheduled_on() {
    let mut f = file();
    f.radius_m = vec![8.0];
    f.models = vec![f.models[0].clone(), f.models[2].clone()];
    let s = ModelSchedule::from_file(&f).unwrap();
    assert_eq!(s.plant_at(5.0, 6.0), s.plant_at(5.0, 10.0));
    assert_eq!(s.coverage(5.0, 1.0).radius_outside_m(), 0.0);
}

#[test]
fn a_served_radius_range_wider_than_the_axis_is_inside_coverage() {
    // The shipped schedule holds its 26.8 ft models below 26.8 ft by design: a radius there is
    // served (health stays ok), one beyond the served range is outside by its distance.
    let mut f = file();
    f.served_radius_m = Some((6.0, 9.5));
    let s = ModelSchedule::from_file(&f).unwrap();
    assert_eq!(s.plant_at(5.0, 6.5), s.plant_at(5.0, 7.0));
    assert_eq!(s.coverage(5.0, 6.5).radius_outside_m(), 0.0);
    assert!((s.coverage(5.0, 5.75).radius_outside_m() - 0.25).abs() < 1e-12);
    assert!((s.coverage(5.0, 9.75).radius_outside_m() - 0.25).abs() < 1e-12);
    // Narrower than the axis, or not finite: refused.
    for bad in [(7.5, 9.5), (6.0, 8.5), (f64::NAN, 9.5)] {
        f.served_radius_m = Some(bad);
        let e = ModelSchedule::from_file(&f).unwrap_err().to_string();
        assert!(e.contains("served_radius_m"), "{e}");
    }
}

/// A change to a valid schedule file.
type Edit = Box<dyn Fn(&mut ScheduleFile)>;

#[test]
fn malformed_schedules_are_refused_by_reason() {
    let cases: Vec<(Edit, &str)> = vec![
        (Box::new(|f| f.format_version = 99), "version"),
        (Box::new(|f| f.airspeed_m_per_s = vec![V1, 0.0]), "increase"),
        (Box::new(|f| f.radius_m.clear()), "empty"),
        (Box::new(|f| f.airspeed_m_per_s[1] = f64::NAN), "non-finite"),
        (
            Box::new(|f| f.models.pop().map(|_| ()).unwrap()),
            "3 models for a grid of 4",
        ),
        (
            Box::new(|f| f.models[3].input_groups[0].b.fill(0.0)),
            "point 3 (airspeed 20 m/s, radius 9 m)",
        ),
    ];
    for (edit, reason) in cases {
        let mut f = file();
        edit(&mut f);
        let e = ModelSchedule::from_file(&f).unwrap_err().to_string();
        assert!(e.contains(reason), "{reason}: {e}");
    }
    let e = ModelSchedule::from_json("{").unwrap_err().to_string();
    assert!(e.contains("schedule file"), "{e}");
    // And the file round-trips through its JSON.
    let text = file().to_json().unwrap();
    assert_eq!(
        ModelSchedule::from_json(&text).unwrap(),
        ModelSchedule::from_file(&file()).unwrap()
    );
}
