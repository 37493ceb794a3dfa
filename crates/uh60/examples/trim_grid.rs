//! Trims the level-flight grid (airspeed x gross weight x radius) from a cold start, as the
//! vehicle FMU does at initialisation, and prints one line per point: outcome, iterations, time,
//! the trim and a bit-exact fingerprint of the result (for before / after comparisons).
//!
//! `cargo run --release -p uh60 --example trim_grid -- [altitude_ft] [isa_offset_k] [weight_lb,...]
//! [radius_ft,...] [airspeed_kt,...]` (defaults: 200 ft, ISA, the whole grid).

use std::cell::Cell;
use std::time::Instant;

use uh60::rotor::MainRotor;
use uh60::trim::model::{Atmosphere, FlightModel, FlightState, HubAcceleration, Inputs, Observed};
use uh60::trim::{trim, TrimOptions, TrimRequest};
use uh60::units::{FT_TO_M, KT_TO_M_PER_S, LB_TO_KG, RAD_TO_DEG};
use uh60::vehicle::{Vehicle, VehicleConfig};

/// The vehicle, counting its derivative evaluations (the trim's cost, whatever the machine load).
struct Counting<'a>(&'a Vehicle<MainRotor>, Cell<usize>);

impl FlightModel for Counting<'_> {
    fn derivatives(
        &self,
        x: &FlightState,
        u: &Inputs,
        atmosphere: &Atmosphere,
        acceleration: &HubAcceleration,
    ) -> (FlightState, Observed) {
        self.1.set(self.1.get() + 1);
        FlightModel::derivatives(self.0, x, u, atmosphere, acceleration)
    }
    fn nominal_rotor_speed_rad_per_s(&self) -> f64 {
        self.0.nominal_rotor_speed_rad_per_s()
    }
    fn engine_guess(&self) -> ([f64; 3], f64) {
        self.0.engine_guess()
    }
    fn engine_for_load(&self, omega_rad_per_s: f64, load_power_w: f64) -> ([f64; 3], f64) {
        self.0.engine_for_load(omega_rad_per_s, load_power_w)
    }
    fn power_available_w(&self, atmosphere: &Atmosphere) -> Option<f64> {
        self.0.power_available_w(atmosphere)
    }
    fn describe(&self) -> Vec<(String, f64)> {
        self.0.describe()
    }
}

fn main() {
    let args: Vec<Vec<f64>> = std::env::args()
        .skip(1)
        .map(|a| {
            a.split(',')
                .map(|v| v.parse().expect("comma-separated numbers"))
                .collect()
        })
        .collect();
    let arg = |i: usize, default: &[f64]| args.get(i).cloned().unwrap_or(default.to_vec());
    let altitude_ft = arg(0, &[200.0])[0];
    let isa_k = arg(1, &[0.0])[0];
    let weights = arg(2, &[14_000.0, 16_000.0, 18_300.0, 20_000.0, 22_000.0]);
    let radii = arg(3, &[22.8, 26.8, 31.5]);
    let speeds: Vec<f64> = arg(
        4,
        &(0..=14).map(|i| 10.0 * f64::from(i)).collect::<Vec<_>>(),
    );
    let mut counts = (0, 0);
    for &lb in &weights {
        let mut config = VehicleConfig::study();
        config.gross_weight_kg = lb * LB_TO_KG;
        let vehicle = Vehicle::new(&config).expect("vehicle data");
        let v = Counting(&vehicle, Cell::new(0));
        for &radius_ft in &radii {
            for &kt in &speeds {
                let mut req = TrimRequest::level(
                    kt * KT_TO_M_PER_S,
                    altitude_ft * FT_TO_M,
                    radius_ft * FT_TO_M,
                );
                req.temperature_offset_k = isa_k;
                v.1.set(0);
                let t0 = Instant::now();
                let r = trim(&v, &req, &TrimOptions::default());
                let dt = t0.elapsed().as_secs_f64();
                match r {
                    Ok(r) => {
                        let evals = v.1.get();
                        counts.0 += usize::from(r.converged);
                        counts.1 += 1;
                        let mut h: u64 = 0xcbf2_9ce4_8422_2325;
                        let u = &r.inputs;
                        for x in [
                            u.sticks.lateral,
                            u.sticks.longitudinal,
                            u.sticks.collective,
                            u.sticks.pedal,
                            u.sticks.throttle,
                            r.phi_rad,
                            r.theta_rad,
                        ]
                        .iter()
                        .chain(&r.residual)
                        .chain(&r.state.rotor.beta)
                        .chain(&r.state.rotor.lambda)
                        .chain(&r.state.engine)
                        {
                            h = (h ^ x.to_bits()).wrapping_mul(0x0100_0000_01b3);
                        }
                        println!(
                            "{lb:6.0} {radius_ft:4.1} {kt:5.0} | {} it {:3} {evals:8} evals {dt:6.3} s | lat {:6.2} lon {:6.2} col {:6.2} ped {:6.2} thr {:6.2} phi {:6.2} th {:6.2} | {h:016x} | {}",
                            if r.converged { "ok  " } else { "FAIL" },
                            r.iterations,
                            u.sticks.lateral,
                            u.sticks.longitudinal,
                            u.sticks.collective,
                            u.sticks.pedal,
                            u.sticks.throttle,
                            r.phi_rad * RAD_TO_DEG,
                            r.theta_rad * RAD_TO_DEG,
                            r.message
                        );
                    }
                    Err(e) => {
                        counts.1 += 1;
                        println!("{lb:6.0} {radius_ft:4.1} {kt:5.0} | ERR  {dt:6.3} s | {e}");
                    }
                }
            }
        }
    }
    println!("converged {} of {}", counts.0, counts.1);
}
