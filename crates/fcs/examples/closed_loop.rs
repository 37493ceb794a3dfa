//! Closed-loop eigenvalues of the controller built on one inversion model, closed around plants
//! given as other reduced models (e.g. the vehicle linearised at other rotor radii):
//!
//! `cargo run -p fcs --example closed_loop -- CONTROLLER.json PLANT.json [PLANT.json ...]`
//!
//! Prints, per plant, the closed-loop eigenvalues (outer loop on, PII) and the largest real part.

use fcs::analysis::closed_loop;
use fcs::{Controller, Gains, InversionModel, Options};

fn load(path: &str) -> Result<InversionModel, String> {
    let text = std::fs::read_to_string(path).map_err(|e| format!("{path}: {e}"))?;
    InversionModel::from_json(&text).map_err(|e| format!("{path}: {e}"))
}

fn run() -> Result<(), String> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let (ctl, plants) = args
        .split_first()
        .ok_or("usage: closed_loop CONTROLLER.json PLANT.json [PLANT.json ...]")?;
    let model = load(ctl)?;
    for outer_loop in [false, true] {
        let options = Options {
            outer_loop,
            ..Options::default()
        };
        let c =
            Controller::new(model.clone(), Gains::default(), options).map_err(|e| e.to_string())?;
        println!("outer loop {}", if outer_loop { "on" } else { "off" });
        for p in plants {
            let plant = load(p)?;
            let ev = closed_loop(&c, &plant).eigenvalues();
            let worst = ev.iter().map(|e| e.re).fold(f64::NEG_INFINITY, f64::max);
            println!("  plant {p}: max Re = {worst:.5} 1/s");
            let list: Vec<String> = ev
                .iter()
                .filter(|e| e.im >= 0.0)
                .map(|e| {
                    if e.im == 0.0 {
                        format!("{:.4}", e.re)
                    } else {
                        format!("{:.4}+-{:.4}i", e.re, e.im)
                    }
                })
                .collect();
            println!("    {}", list.join(", "));
        }
    }
    Ok(())
}

fn main() {
    if let Err(e) = run() {
        eprintln!("closed_loop: {e}");
        std::process::exit(1);
    }
}
