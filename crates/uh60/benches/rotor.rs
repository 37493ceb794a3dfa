//! `MainRotor::evaluate` cost (the simulation's hot path): hover and 40 kt, default elements.

// `criterion_group!` defines `pub fn benches` without a doc comment.
#![allow(missing_docs)]

use criterion::{black_box, criterion_group, criterion_main, Criterion};
use uh60::rotor::isolated::steady_inputs;
use uh60::rotor::{BladeElements, BladeGeometry, MainRotor, RotorState};

fn bench_evaluate(c: &mut Criterion) {
    let rotor = MainRotor::uh60a().expect("rotor data");
    let radius = rotor.geometry().baseline_radius_m;
    let x = RotorState {
        psi: 0.3,
        beta: [0.06, 0.03, 0.05, 0.07],
        beta_dot: [0.1, -0.2, 0.05, 0.0],
        lambda: [0.04, 0.001, 0.02],
    };
    let hover = steady_inputs(&rotor, [0.0; 3], 0.29, 0.0, 0.0, radius);
    let cruise = steady_inputs(&rotor, [20.6, 0.0, 1.0], 0.27, -0.059, 0.030, radius);
    c.bench_function("evaluate hover", |b| {
        b.iter(|| rotor.evaluate(black_box(&x), black_box(&hover)))
    });
    c.bench_function("evaluate 40 kt", |b| {
        b.iter(|| rotor.evaluate(black_box(&x), black_box(&cruise)))
    });
    let blade = rotor.morphing_blade();
    c.bench_function("element layout", |b| {
        b.iter(|| {
            BladeElements::layout(
                black_box(20),
                blade.hinge_m(),
                black_box(radius),
                0.97,
                BladeGeometry::Morphing,
                blade,
            )
        })
    });
}

criterion_group!(benches, bench_evaluate);
criterion_main!(benches);
