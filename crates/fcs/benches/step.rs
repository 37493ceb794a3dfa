//! One discrete controller step (outer loop on, PII): the FMU's per-step cost.

// `criterion_group!` defines `pub fn benches` without a doc comment.
#![allow(missing_docs)]

use criterion::{black_box, criterion_group, criterion_main, Criterion};
use fcs::{Controller, Gains, Inputs, InversionModel, Options};
use lti::{DMatrix, InputGroup, LinearModel, OperatingPoint, Signal};

fn model() -> InversionModel {
    let names = ["u", "v", "w", "p", "q", "r", "phi", "theta"];
    let states = names.iter().map(|n| Signal::new(*n, "-")).collect();
    // A diagonally dominant coupled model with kinematic attitude rows.
    let mut a = DMatrix::from_fn(
        8,
        8,
        |i, j| if i == j { -0.5 } else { 0.01 * (i + j) as f64 },
    );
    a[(6, 3)] = 1.0;
    a[(7, 4)] = 1.0;
    let mut b = DMatrix::from_fn(8, 4, |i, j| 0.002 * (i as f64 - j as f64));
    for (row, col, v) in [(3, 0, 0.17), (4, 1, -0.045), (2, 2, -0.25), (5, 3, 0.05)] {
        b[(row, col)] = v;
    }
    for j in 0..4 {
        b[(6, j)] = 0.0;
        b[(7, j)] = 0.0;
    }
    let op = OperatingPoint {
        description: "bench".into(),
        conditions: Default::default(),
        state_trim: vec![20.6, 0.0, 0.5, 0.0, 0.0, 0.0, -0.02, 0.04],
        output_trim: vec![],
    };
    let lm = LinearModel::new(states, vec![], a, DMatrix::zeros(0, 8), op)
        .unwrap()
        .with_input_group(InputGroup {
            name: "controls".into(),
            inputs: ["delta_lat", "delta_long", "delta_coll", "delta_ped"]
                .iter()
                .map(|n| Signal::new(*n, "%"))
                .collect(),
            trim: vec![50.0; 4],
            b,
            d: DMatrix::zeros(0, 4),
        })
        .unwrap()
        .with_input_group(InputGroup {
            name: "radius".into(),
            inputs: vec![Signal::new("R_span", "m")],
            trim: vec![8.16864],
            b: DMatrix::from_element(8, 1, -0.1),
            d: DMatrix::zeros(0, 1),
        })
        .unwrap();
    InversionModel::from_linear_model(&lm).unwrap()
}

fn bench(c: &mut Criterion) {
    let mut ctl = Controller::new(model(), Gains::default(), Options::default()).unwrap();
    let mut inputs = Inputs::default();
    let m = &mut inputs.measurements;
    m.u_m_per_s = 20.7;
    m.w_m_per_s = 0.52;
    m.phi_rad = -0.018;
    m.theta_rad = 0.041;
    m.ground_speed_longitudinal_m_per_s = 20.6;
    m.omega_rad_per_s = 26.9;
    m.radius_m = 8.0;
    inputs.trim.collective = 55.0;
    inputs.trim.throttle = 60.0;
    inputs.commands.ground_speed_longitudinal_m_per_s = 1.0;
    c.bench_function("controller step (outer loop, PII)", |b| {
        b.iter(|| ctl.step(black_box(&inputs), black_box(0.01)).unwrap())
    });
}

criterion_group!(benches, bench);
criterion_main!(benches);
