//! The rigid-body stage: Newton on the six revolution-averaged body accelerations over the four
//! sticks, phi (or the sideslip) and theta, the rotor on its periodic orbit at every evaluation.

use std::cell::RefCell;

use super::model::{FlightModel, FlightState, Inputs, CONTROL_TRAVEL_PCT};
use super::newton::{self, NewtonOptions, NewtonReport};
use super::options::TrimOptions;
use super::request::TrimError;
use super::setup::{Setup, RESIDUALS};

/// Newton settings of the stage; the residuals are scaled by their tolerances, so convergence is
/// a scaled max-norm below 1.
pub fn options(opts: &TrimOptions) -> NewtonOptions {
    let (s, a) = (opts.stick_jacobian_step_pct, opts.angle_jacobian_step_rad);
    let (ms, ma) = (opts.max_stick_step_pct, opts.max_angle_step_rad);
    let (lo, hi) = CONTROL_TRAVEL_PCT;
    let b = opts.angle_bound_rad;
    NewtonOptions {
        max_iterations: opts.max_iterations,
        tolerance: 1.0,
        jacobian_step: vec![s, s, s, s, a, a],
        max_step: vec![ms, ms, ms, ms, ma, ma],
        residual_scale: vec![
            opts.linear_tolerance_m_per_s2,
            opts.linear_tolerance_m_per_s2,
            opts.linear_tolerance_m_per_s2,
            opts.angular_tolerance_rad_per_s2,
            opts.angular_tolerance_rad_per_s2,
            opts.angular_tolerance_rad_per_s2,
        ],
        lower: vec![lo, lo, lo, lo, -b, -b],
        upper: vec![hi, hi, hi, hi, b, b],
        line_search_halvings: opts.line_search_halvings,
        stall_window: opts.stall_window,
        stall_factor: opts.stall_factor,
    }
}

/// What one solve of the stage leaves.
pub struct BodySolve {
    pub report: NewtonReport,
    /// The state the last evaluation started from (its periodic rotor state).
    pub base: FlightState,
    /// The first evaluation whose rotor did not become periodic, if any.
    pub not_periodic: Option<String>,
}

/// Solves the stage from the unknowns `x` and the state `base` (engine and rotor start).
pub fn solve<M: FlightModel + ?Sized>(
    setup: &Setup<'_, M>,
    x: &[f64],
    base: FlightState,
    inputs: &Inputs,
    opts: &TrimOptions,
    body_opts: &NewtonOptions,
) -> Result<BodySolve, TrimError> {
    // Warm start: each evaluation begins from the last periodic rotor state.
    let warm = RefCell::new(base);
    let mut fail: Option<String> = None;
    let body = |xv: &[f64], r: &mut [f64]| -> Result<(), String> {
        let start = *warm.borrow();
        let orbit = setup.orbit(xv, &start, inputs, &opts.periodic)?;
        if orbit.start.rotor.beta.iter().all(|b| b.is_finite()) {
            warm.borrow_mut().rotor = orbit.start.rotor;
        }
        r.copy_from_slice(&orbit.body_dot[RESIDUALS]);
        if !orbit.periodic {
            fail.get_or_insert_with(|| {
                format!(
                    "rotor not periodic after {} revolutions (defect {:.2e})",
                    orbit.revolutions, orbit.defect
                )
            });
        }
        Ok(())
    };
    let report = newton::solve(body, x, body_opts).map_err(TrimError::InvalidRequest)?;
    Ok(BodySolve {
        report,
        base: warm.into_inner(),
        not_periodic: fail,
    })
}
