//! The engine stage: throttle, fuel flow and engine torque for which the revolution-averaged
//! engine rates vanish at nominal rotor speed, on the fixed periodic orbit of the body stage.

use super::condition;
use super::model::{
    FlightModel, FlightState, Inputs, CONTROL_TRAVEL_PCT, ENGINE_LEN, ENGINE_TORQUE, FUEL_FLOW,
    OMEGA,
};
use super::newton::{self, NewtonOptions, NewtonReport};
use super::options::TrimOptions;
use super::periodic;
use super::request::TrimError;
use super::setup::Setup;

/// The stage's unknowns: the engine block with the throttle in the place of the rotor speed,
/// which is held at nominal.
const THROTTLE: usize = OMEGA;

/// Solves for `[throttle %, chi_f, Q_e]` (indices [`THROTTLE`], [`FUEL_FLOW`], [`ENGINE_TORQUE`])
/// at the unknowns `x` of the body stage; `base` holds the periodic rotor start.
pub fn solve<M: FlightModel + ?Sized>(
    setup: &Setup<'_, M>,
    x: &[f64],
    base: &FlightState,
    inputs: &Inputs,
    omega: f64,
    opts: &TrimOptions,
) -> Result<NewtonReport, TrimError> {
    let model = setup.model;
    let orbit = setup
        .orbit(x, base, inputs, &opts.periodic)
        .map_err(TrimError::InvalidRequest)?;
    let samples = periodic::samples(
        model,
        &orbit.start,
        inputs,
        &setup.atm,
        &condition::steady_acceleration(&orbit.start.body, model.gravity_m_per_s2()),
        opts.periodic.steps_per_revolution,
        opts.periodic.steps_per_revolution,
    );
    let acc = condition::steady_acceleration(&orbit.start.body, model.gravity_m_per_s2());
    let (mut e_guess, tht_guess) = model.engine_for_load(omega, orbit.observed.load_power_w);
    e_guess[OMEGA] = omega;
    let floor = opts.engine_scale_floor;
    let scale: Vec<f64> = (0..ENGINE_LEN)
        .map(|i| opts.engine_relative_tolerance_per_s * e_guess[i].abs().max(floor))
        .collect();
    let engine = |e: &[f64], r: &mut [f64]| -> Result<(), String> {
        let u = Inputs {
            sticks: inputs.sticks.with_throttle(e[THROTTLE]),
            ..*inputs
        };
        r.fill(0.0);
        let w = 1.0 / samples.len() as f64;
        for s in &samples {
            let mut s = *s;
            s.engine[FUEL_FLOW] = e[FUEL_FLOW];
            s.engine[ENGINE_TORQUE] = e[ENGINE_TORQUE];
            let (d, _) = model.derivatives(&s, &u, &setup.atm, &acc);
            for (ri, di) in r.iter_mut().zip(&d.engine) {
                *ri += w * di;
            }
        }
        Ok(())
    };
    let mut e0 = e_guess;
    e0[THROTTLE] = tht_guess;
    let rel = opts.engine_jacobian_relative_step;
    let max_rel = opts.engine_max_relative_step;
    let per_unknown = |throttle: f64, fuel_flow: f64, torque: f64| {
        let mut v = vec![0.0; ENGINE_LEN];
        v[THROTTLE] = throttle;
        v[FUEL_FLOW] = fuel_flow;
        v[ENGINE_TORQUE] = torque;
        v
    };
    let engine_opts = NewtonOptions {
        max_iterations: opts.engine_max_iterations,
        tolerance: 1.0,
        jacobian_step: per_unknown(
            opts.throttle_jacobian_step_pct,
            rel * e0[FUEL_FLOW].abs().max(floor),
            rel * e0[ENGINE_TORQUE].abs().max(floor),
        ),
        max_step: per_unknown(
            opts.max_throttle_step_pct,
            max_rel * e0[FUEL_FLOW].abs().max(floor),
            max_rel
                * e0[ENGINE_TORQUE]
                    .abs()
                    .max(opts.engine_torque_step_floor_nm),
        ),
        residual_scale: scale,
        lower: per_unknown(CONTROL_TRAVEL_PCT.0, f64::NEG_INFINITY, f64::NEG_INFINITY),
        upper: per_unknown(CONTROL_TRAVEL_PCT.1, f64::INFINITY, f64::INFINITY),
        line_search_halvings: opts.line_search_halvings,
        // Nearly linear, from the engine's own steady state: it converges or hits the throttle
        // stop within its few iterations.
        stall_window: 0,
        stall_factor: 1.0,
    };
    newton::solve(engine, &e0, &engine_opts).map_err(TrimError::InvalidRequest)
}

/// Puts the stage's solution into the inputs (the throttle) and the state (fuel flow, torque).
pub fn apply(e: &[f64], inputs: &mut Inputs, base: &mut FlightState) {
    inputs.sticks.throttle = e[THROTTLE];
    base.engine[FUEL_FLOW] = e[FUEL_FLOW];
    base.engine[ENGINE_TORQUE] = e[ENGINE_TORQUE];
}
