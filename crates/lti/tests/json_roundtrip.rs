//! `lti::LinearModel` through JSON and back: an exact round trip (rows written as rows), refused
//! dimensions and format versions, input and output selection.

use lti::{DMatrix, InputGroup, LinearModel, LtiError, OperatingPoint, Signal};

fn model() -> LinearModel {
    let mut op = OperatingPoint {
        description: "test point".into(),
        state_trim: vec![1.0, 2.0],
        output_trim: vec![3.0],
        ..Default::default()
    };
    op.conditions.insert("airspeed_m_per_s".into(), 20.6);
    LinearModel::new(
        vec![Signal::new("u", "m/s"), Signal::new("q", "rad/s")],
        vec![Signal::new("theta", "rad")],
        DMatrix::from_row_slice(2, 2, &[-0.02, 0.5, 0.01, -1.2]),
        DMatrix::from_row_slice(1, 2, &[0.0, 1.0]),
        op,
    )
    .unwrap()
    .with_input_group(InputGroup {
        name: "controls".into(),
        inputs: vec![Signal::new("long", "%"), Signal::new("coll", "%")],
        trim: vec![50.0, 40.0],
        b: DMatrix::from_row_slice(2, 2, &[0.1, 0.2, 0.3, 0.4]),
        d: DMatrix::zeros(1, 2),
    })
    .unwrap()
    .with_input_group(InputGroup {
        name: "radius".into(),
        inputs: vec![Signal::new("radius", "m")],
        trim: vec![8.17],
        b: DMatrix::from_row_slice(2, 1, &[0.7, -0.1]),
        d: DMatrix::zeros(1, 1),
    })
    .unwrap()
}

#[test]
fn json_round_trip_is_exact() {
    let m = model();
    let text = m.to_json().unwrap();
    let back = LinearModel::from_json(&text).unwrap();
    assert_eq!(m, back);
    // Rows are written as rows: the first row of A appears literally.
    let v: serde_json::Value = serde_json::from_str(&text).unwrap();
    assert_eq!(v["a"][0][1].as_f64(), Some(0.5));
}

#[test]
fn wrong_dimensions_and_versions_are_rejected() {
    let mut m = model();
    m.input_groups[0].b = DMatrix::zeros(3, 2);
    assert!(matches!(m.validate(), Err(LtiError::Dimension { .. })));
    let mut m = model();
    m.format_version = 99;
    let text = serde_json::to_string(&m).unwrap();
    assert!(matches!(
        LinearModel::from_json(&text),
        Err(LtiError::FormatVersion { .. })
    ));
}

#[test]
fn input_and_output_selection() {
    let m = model().select_inputs("controls", &["coll"]).unwrap();
    let g = m.input_group("controls").unwrap();
    assert_eq!(g.inputs.len(), 1);
    assert_eq!(g.b[(1, 0)], 0.4);
    assert_eq!(g.trim, vec![40.0]);
    let m = model().select_outputs(&[]).unwrap();
    assert_eq!(m.c.nrows(), 0);
    let back = LinearModel::from_json(&m.to_json().unwrap()).unwrap();
    assert_eq!(back.c.ncols(), 2, "an empty C keeps its column count");
    assert_eq!(model().a_by_name("q", "u").unwrap(), 0.01);
}
