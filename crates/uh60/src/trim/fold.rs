//! Across a fold of the trim curve in airspeed: the rigid-body stage with the collective given
//! and the airspeed unknown (in the collective's place [`unknown::COLLECTIVE`]: [lat, long, V, ped,
//! phi or beta, theta]). Where the curve of
//! collective against airspeed turns back (the trim's Jacobian is singular there, and continuation
//! in airspeed stops), the airspeed as a function of the collective stays regular.

use std::cell::RefCell;

use super::attempt::{self, Attempt, Start};
use super::body;
use super::model::FlightModel;
use super::newton::{self, Outcome};
use super::options::TrimOptions;
use super::request::{TrimError, TrimRequest};
use super::setup::{unknown, Setup, RESIDUALS};

/// A converged point of the collective walk: its airspeed and the start it gives.
pub struct FoldPoint {
    pub airspeed_m_per_s: f64,
    pub start: Start,
}

/// Solves the rigid-body stage of `req` (its airspeed only a starting guess) at `collective_pct`
/// from `from`. `None` if the solve does not converge.
pub fn solve_at_collective<M: FlightModel + ?Sized>(
    model: &M,
    req: &TrimRequest,
    from: &FoldPoint,
    collective_pct: f64,
    airspeed_max_m_per_s: f64,
    opts: &TrimOptions,
) -> Result<(Option<FoldPoint>, usize), TrimError> {
    let mut nopts = body::options(opts);
    const AIRSPEED: usize = unknown::COLLECTIVE;
    nopts.jacobian_step[AIRSPEED] = opts.fold_airspeed_jacobian_step_m_per_s;
    nopts.max_step[AIRSPEED] = opts.fold_max_airspeed_step_m_per_s;
    nopts.lower[AIRSPEED] = 0.0;
    nopts.upper[AIRSPEED] = airspeed_max_m_per_s;
    let s = &from.start;
    let mut x0 = s.x.clone();
    x0[AIRSPEED] = from.airspeed_m_per_s;
    let with_collective = |xv: &[f64]| {
        let mut x = xv.to_vec();
        x[unknown::COLLECTIVE] = collective_pct;
        x
    };
    let warm = RefCell::new(s.base);
    let residual = |xv: &[f64], r: &mut [f64]| -> Result<(), String> {
        let at = TrimRequest {
            airspeed_m_per_s: xv[AIRSPEED],
            ..*req
        };
        let setup = Setup {
            model,
            req: &at,
            atm: attempt::atmosphere(&at),
            zero_bank: s.zero_bank,
            sideslip_rad: attempt::lateral_unknown(req, opts).1,
        };
        let start = *warm.borrow();
        let orbit = setup.orbit(&with_collective(xv), &start, &s.inputs, &opts.periodic)?;
        if orbit.start.rotor.beta.iter().all(|b| b.is_finite()) {
            warm.borrow_mut().rotor = orbit.start.rotor;
        }
        r.copy_from_slice(&orbit.body_dot[RESIDUALS]);
        Ok(())
    };
    let rep = newton::solve(residual, &x0, &nopts).map_err(TrimError::InvalidRequest)?;
    let iterations = rep.iterations;
    if rep.outcome != Outcome::Converged {
        return Ok((None, iterations));
    }
    let mut inputs = s.inputs;
    inputs.sticks.collective = collective_pct;
    Ok((
        Some(FoldPoint {
            airspeed_m_per_s: rep.x[AIRSPEED],
            start: Start {
                x: with_collective(&rep.x),
                base: warm.into_inner(),
                inputs,
                zero_bank: s.zero_bank,
            },
        }),
        iterations,
    ))
}

/// Walks the collective up from the converged attempt `seed` (the end of a branch in airspeed)
/// until the airspeed passes `req`'s from below; returns the point there (or the last converged
/// one, with `false`, when the collective reaches its stop or the walk stops converging) and the
/// Newton iterations spent.
pub fn walk<M: FlightModel + ?Sized>(
    model: &M,
    req: &TrimRequest,
    seed: &Attempt,
    opts: &TrimOptions,
) -> Result<(FoldPoint, bool, usize), TrimError> {
    let target = req.airspeed_m_per_s;
    let top = super::model::CONTROL_TRAVEL_PCT.1;
    let vmax = target
        + opts.fold_airspeed_margin_steps
            * opts
                .continuation_step_m_per_s
                .max(opts.fold_max_airspeed_step_m_per_s);
    let mut point = FoldPoint {
        airspeed_m_per_s: seed.request.airspeed_m_per_s,
        start: seed.start(),
    };
    let mut collective = seed.inputs.sticks.collective;
    let mut dc = opts.fold_collective_step_pct;
    let mut spent = 0;
    while dc >= opts.fold_min_collective_step_pct && collective < top {
        let next = (collective + dc).min(top);
        let (p, it) = solve_at_collective(model, req, &point, next, vmax, opts)?;
        spent += it;
        match p {
            Some(p) => {
                let crossed = point.airspeed_m_per_s < target && p.airspeed_m_per_s >= target;
                collective = next;
                point = p;
                if crossed {
                    return Ok((point, true, spent));
                }
            }
            None => dc *= 0.5,
        }
    }
    Ok((point, false, spent))
}
