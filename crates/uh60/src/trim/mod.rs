//! Trim: stick positions and attitudes for which the rotor is in its periodic steady state and
//! the revolution-averaged rigid-body accelerations vanish, or the physical limit that stops it.
//!
//! [`newton`] is a general damped Newton solver with a numerical Jacobian (no vehicle
//! knowledge); [`model`] is what the trim needs of a flight model, [`condition`] the rigid-body
//! state of a steady flight condition, [`periodic`] the rotor's periodic orbit. The vehicle trim
//! built on them is [`trim`]: an attempt (`attempt`: the rigid-body stage `body` and the engine
//! stage `engine` over the unknowns of `setup`) from the starting guess, continuation in airspeed
//! (`continuation`) when that does not zero the body accelerations, and the limits of
//! [`limit`] where no trim exists, with the settings of [`TrimOptions`].

mod attempt;
mod body;
pub mod condition;
mod continuation;
mod engine;
mod fold;
pub mod limit;
pub mod model;
pub mod newton;
mod options;
pub mod periodic;
mod request;
mod setup;
mod vehicle_model;

pub use limit::TrimLimit;
pub use options::TrimOptions;
pub use request::{LateralConstraint, TrimError, TrimRequest, TrimResult};

use self::attempt::Start;
use self::model::FlightModel;

/// Trims `model` for `req`: Newton on the revolution-averaged body accelerations over
/// (lat, long, coll, ped, phi or beta, theta), the rotor on its periodic orbit at each evaluation;
/// then the engine states and throttle for equilibrium at nominal rotor speed; repeated until
/// both hold. If the body accelerations are not zeroed from the starting guess, the trim walks in
/// airspeed from hover to the request (`TrimOptions::continuation_step_m_per_s`). Non-convergence
/// is reported in the result (`converged = false`, `limits`, `message`).
///
/// # Errors
/// [`TrimError::InvalidRequest`] when the request is refused (airspeed negative or not finite,
/// radius not positive), when no angle of attack gives the requested flight-path angle at an
/// iterate's attitude, or when `opts.max_passes` is zero.
pub fn trim<M: FlightModel + ?Sized>(
    model: &M,
    req: &TrimRequest,
    opts: &TrimOptions,
) -> Result<TrimResult, TrimError> {
    validate(req)?;
    let direct = attempt::run(model, req, &Start::cold(model, req, opts), opts)?;
    if direct.body_converged() || opts.continuation_step_m_per_s <= 0.0 {
        return Ok(attempt::result(direct, model, opts, 0, Vec::new()));
    }
    let c = continuation::run(model, req, opts, direct)?;
    let notes = if c.note.is_empty() {
        Vec::new()
    } else {
        vec![c.note]
    };
    let mut r = attempt::result(c.attempt, model, opts, c.iterations, notes);
    if let Some(end) = c.branch_end {
        name_the_end_of_level_flight(&mut r, model, &end);
    }
    Ok(r)
}

/// A refusal at an airspeed past the end of the trim curve whose only limit is the solver's:
/// the end of level flight is the limit when power or the collective is near its own there.
fn name_the_end_of_level_flight<M: FlightModel + ?Sized>(
    r: &mut TrimResult,
    model: &M,
    end: &continuation::BranchEnd,
) {
    if !matches!(r.limits.as_slice(), [TrimLimit::Solver { .. }]) {
        return;
    }
    let available = model.power_available_w(&attempt::atmosphere(&r.request));
    if let Some(l) = TrimLimit::level_flight_ends(end.end, end.powered, available) {
        // The solver's account stays in the message, after the limit.
        r.message = format!("{}; {l}", r.message);
        r.limits = vec![l];
    }
}

/// Refuses a request the condition cannot be built from.
fn validate(req: &TrimRequest) -> Result<(), TrimError> {
    if req.airspeed_m_per_s.is_nan()
        || req.airspeed_m_per_s < 0.0
        || !req.airspeed_m_per_s.is_finite()
    {
        return Err(TrimError::InvalidRequest(format!(
            "airspeed {} m/s",
            req.airspeed_m_per_s
        )));
    }
    if req.radius_m.is_nan() || req.radius_m <= 0.0 {
        return Err(TrimError::InvalidRequest(format!(
            "radius {} m",
            req.radius_m
        )));
    }
    Ok(())
}
