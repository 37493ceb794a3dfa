//! Convergence of the rotor with the number of blade elements and the integration azimuth step
//! (RK4, inputs held constant): thrust, torque and flapping at hover and 40 kt, 18,300 lb class
//! loading. The full table (docs/rotor.md) comes from the ignored `convergence_table` test:
//! `cargo test --release -p uh60 --test rotor_convergence -- --ignored --nocapture`.

use uh60::rotor::isolated::{run_and_average, steady_inputs, RevolutionAverage};
use uh60::rotor::{MainRotor, RotorInputs, RotorState};

fn case(rotor: &MainRotor, forward: bool) -> RotorInputs {
    let r = rotor.geometry().baseline_radius_m;
    if forward {
        // 40 kt, shaft-level flight path, cyclic near the study's trim.
        steady_inputs(
            rotor,
            [20.6, 0.0, 0.0],
            15.0_f64.to_radians(),
            -0.059,
            0.030,
            r,
        )
    } else {
        steady_inputs(rotor, [0.0; 3], 16.5_f64.to_radians(), 0.0, 0.0, r)
    }
}

fn run(n: usize, steps_per_rev: usize, forward: bool) -> RevolutionAverage {
    let base = MainRotor::uh60a().unwrap();
    let mut c = *base.config();
    c.elements_per_blade = n;
    let rotor = base.with_config(c);
    let u = case(&rotor, forward);
    let mut x = RotorState {
        lambda: [0.05, 0.0, if forward { 0.03 } else { 0.0 }],
        beta: [0.05; 4],
        ..Default::default()
    };
    run_and_average(&rotor, &mut x, &u, steps_per_rev, 16, 2)
}

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs()
}

#[test]
fn default_elements_and_a_10_deg_step_are_converged() {
    let default_n = MainRotor::uh60a().unwrap().config().elements_per_blade;
    for forward in [false, true] {
        // Reference: 40 elements, 2 deg azimuth step (0.05 % from the N = 60 limit, table).
        let reference = run(40, 180, forward);
        let used = run(default_n, 36, forward);
        // Thrust and torque to 1 %, flapping to 0.05 deg: well inside what a trim or a
        // manoeuvre comparison with the study resolves (the study prints 0.01 deg / 0.1 hp).
        assert!(rel(used.thrust_n, reference.thrust_n) < 1e-2, "thrust");
        assert!(rel(used.torque_nm, reference.torque_nm) < 1e-2, "torque");
        let d = 0.05_f64.to_radians();
        assert!((used.beta0_rad - reference.beta0_rad).abs() < d);
        assert!((used.beta1c_rad - reference.beta1c_rad).abs() < d);
        assert!((used.beta1s_rad - reference.beta1s_rad).abs() < d);
    }
}

#[test]
#[ignore = "prints the convergence table for docs/rotor.md (run in release)"]
fn convergence_table() {
    for forward in [false, true] {
        let name = if forward { "40 kt" } else { "hover" };
        let reference = run(60, 360, forward);
        println!("## {name}: reference N = 60, 1 deg step: T {:.1} N, Q {:.1} N m, beta0 {:.3}, beta1c {:.3}, beta1s {:.3} deg",
            reference.thrust_n, reference.torque_nm, reference.beta0_rad.to_degrees(),
            reference.beta1c_rad.to_degrees(), reference.beta1s_rad.to_degrees());
        println!("| N | step deg | dT % | dQ % | d beta0 deg | d beta1c deg | d beta1s deg |");
        println!("|---|---|---|---|---|---|---|");
        let row = |n: usize, spr: usize| {
            let a = run(n, spr, forward);
            println!(
                "| {n} | {:.1} | {:+.3} | {:+.3} | {:+.4} | {:+.4} | {:+.4} |",
                360.0 / spr as f64,
                100.0 * (a.thrust_n - reference.thrust_n) / reference.thrust_n,
                100.0 * (a.torque_nm - reference.torque_nm) / reference.torque_nm,
                (a.beta0_rad - reference.beta0_rad).to_degrees(),
                (a.beta1c_rad - reference.beta1c_rad).to_degrees(),
                (a.beta1s_rad - reference.beta1s_rad).to_degrees()
            );
        };
        for n in [5, 8, 10, 12, 15, 20, 30, 40] {
            row(n, 360);
        }
        for spr in [180, 72, 36, 24, 18] {
            row(15, spr);
        }
    }
}
