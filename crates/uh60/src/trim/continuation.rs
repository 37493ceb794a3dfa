//! Continuation in airspeed: when the attempt from the starting guess does not zero the body
//! accelerations, trim the hover (where the guess is good) and walk to the requested airspeed,
//! each step starting from the last converged point; near a limit the step is halved. The result
//! is always at the requested condition: the intermediate airspeeds are only starts.

use std::cell::Cell;

use super::attempt::{self, Attempt, Start};
use super::fold;
use super::model::FlightModel;
use super::options::TrimOptions;
use super::request::{TrimError, TrimRequest};
use crate::units::KT_TO_M_PER_S;

/// The target's attempt after continuation, the Newton iterations spent on the way, a note and,
/// when the walk ended before the target, where the trim curve ended.
pub struct Continued {
    pub attempt: Attempt,
    pub iterations: usize,
    pub note: String,
    pub branch_end: Option<BranchEnd>,
}

/// Where continuation from hover stopped short of the target.
#[derive(Debug, Clone, Copy)]
pub struct BranchEnd {
    /// The farthest equilibrium (in airspeed, then in collective across a fold): airspeed m/s,
    /// collective %.
    pub end: (f64, f64),
    /// The farthest point the walk in airspeed converged at: airspeed m/s, the load power
    /// the drive train needs there, W.
    pub powered: (f64, f64),
}

/// Walks from hover to `req`'s airspeed; `direct` is the failed attempt from the guess, returned
/// unchanged if no walk can start (the request is a hover, or the hover does not trim either).
pub fn run<M: FlightModel + ?Sized>(
    model: &M,
    req: &TrimRequest,
    opts: &TrimOptions,
    direct: Attempt,
) -> Result<Continued, TrimError> {
    let target = req.airspeed_m_per_s;
    let at = |v: f64| TrimRequest {
        airspeed_m_per_s: v,
        ..*req
    };
    if target <= 0.0 {
        return Ok(Continued {
            attempt: direct,
            iterations: 0,
            note: String::new(),
            branch_end: None,
        });
    }
    let hover = at(0.0);
    let hovering = attempt::run(model, &hover, &Start::cold(model, &hover, opts), opts)?;
    if !hovering.body_converged() {
        return Ok(Continued {
            iterations: hovering.iterations,
            attempt: direct,
            note: "continuation in airspeed could not start: the hover does not trim either".into(),
            branch_end: None,
        });
    }
    let spent = Cell::new(direct.iterations + hovering.iterations);
    let steps = Cell::new(0);
    let mut run = |v: f64, from: &Start| -> Result<Attempt, TrimError> {
        let a = attempt::run(model, &at(v), from, opts)?;
        spent.set(spent.get() + a.iterations);
        steps.set(steps.get() + 1);
        Ok(a)
    };
    let (reached, seed, failed_at_target) = walk(&mut run, hovering, 0.0, target, opts)?;
    let from_kt = seed.request.airspeed_m_per_s / KT_TO_M_PER_S;
    let seed_end = (seed.request.airspeed_m_per_s, seed.inputs.sticks.collective);
    let powered = (
        seed.request.airspeed_m_per_s,
        seed.orbit.observed.load_power_w,
    );
    let mut across = false;
    let mut fold_end: Option<(f64, f64)> = None;
    let attempt = if reached {
        seed
    } else {
        // The branch ends before the target (a fold of the trim curve): walk in collective.
        let (point, crossed, it) = fold::walk(model, req, &seed, opts)?;
        spent.set(spent.get() + it);
        if crossed || point.airspeed_m_per_s != seed.request.airspeed_m_per_s {
            // Converged there, or stopped by what stopped the walk (the collective's stop).
            let a = run(target, &point.start)?;
            across = a.body_converged();
            fold_end = Some((point.airspeed_m_per_s, point.start.inputs.sticks.collective));
            a
        } else {
            match failed_at_target {
                Some(a) => a,
                None => run(target, &seed.start())?,
            }
        }
    };
    let steps = steps.get();
    let branch_end = (!attempt.body_converged()).then(|| BranchEnd {
        end: fold_end.unwrap_or(seed_end),
        powered,
    });
    let note = if across {
        format!(
            "reached by continuation in airspeed from hover to {from_kt:.1} kt, then in collective ({steps} steps)"
        )
    } else if attempt.body_converged() {
        format!("reached by continuation in airspeed from hover ({steps} steps)")
    } else {
        let mut n =
            format!("continuation in airspeed from hover converged as near as {from_kt:.1} kt");
        if let Some((v, c)) = fold_end {
            n.push_str(&format!(
                ", in collective up to {c:.1} % at {:.1} kt",
                v / KT_TO_M_PER_S
            ));
        }
        n.push_str(&format!(" ({steps} steps)"));
        n
    };
    Ok(Continued {
        iterations: spent.get() - attempt.iterations,
        attempt,
        note,
        branch_end,
    })
}

/// Walks from the converged attempt `seed` at airspeed `from` to `to` (up or down) in steps of
/// `continuation_step_m_per_s`, halving a step that fails down to the smallest. Returns whether
/// `to` was reached, the last converged attempt (at `to` if reached) and the last failed attempt
/// at `to` if it came from that last converged one.
fn walk(
    run: &mut impl FnMut(f64, &Start) -> Result<Attempt, TrimError>,
    mut seed: Attempt,
    from: f64,
    to: f64,
    opts: &TrimOptions,
) -> Result<(bool, Attempt, Option<Attempt>), TrimError> {
    let sign = if to >= from { 1.0 } else { -1.0 };
    let (mut v, mut dv) = (from, opts.continuation_step_m_per_s);
    let mut failed_at_to: Option<Attempt> = None;
    while sign * (to - v) > 0.0 && dv >= opts.continuation_min_step_m_per_s {
        let next = if sign * (to - (v + sign * dv)) <= 0.0 {
            to
        } else {
            v + sign * dv
        };
        let a = run(next, &seed.start())?;
        if a.body_converged() {
            (v, seed) = (next, a);
            failed_at_to = None;
        } else {
            if next == to {
                failed_at_to = Some(a);
            }
            dv *= 0.5;
        }
    }
    Ok((sign * (to - v) <= 0.0, seed, failed_at_to))
}
