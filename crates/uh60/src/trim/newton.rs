//! Damped Newton iteration with a forward-difference Jacobian, per-unknown step limits and a
//! backtracking line search on the scaled residual norm, stopping early when it stalls.

use nalgebra::{DMatrix, DVector};
use serde::{Deserialize, Serialize};

/// Singular values of the scaled Jacobian at or below this are dropped from the least-squares step
/// of a non-square system (residuals scaled by their tolerances are of order 1 near the solution,
/// so 1e-12 leaves out only directions the residuals do not see).
const SVD_EPS: f64 = 1e-12;

/// Settings of [`solve`]; every vector has one entry per unknown (or per residual).
#[derive(Debug, Clone, PartialEq)]
pub struct NewtonOptions {
    /// Newton iterations before stopping as [`Outcome::MaxIterations`].
    pub max_iterations: usize,
    /// Convergence when every |residual_i / residual_scale_i| is below this.
    pub tolerance: f64,
    /// Forward-difference step per unknown.
    pub jacobian_step: Vec<f64>,
    /// Largest change of each unknown in one iteration (the step is scaled down as a whole).
    pub max_step: Vec<f64>,
    /// Residual i is divided by this before norms are taken (makes units comparable).
    pub residual_scale: Vec<f64>,
    /// Lower bound of each unknown (the iterate is clamped to it).
    pub lower: Vec<f64>,
    /// Upper bound of each unknown (the iterate is clamped to it; the Jacobian steps backwards
    /// where a forward step would cross it).
    pub upper: Vec<f64>,
    /// Halvings of the step tried before a step that does not reduce the norm is accepted.
    pub line_search_halvings: usize,
    /// Stop as [`Outcome::Stalled`] when the scaled norm is not below `stall_factor` times its
    /// value `stall_window` iterations earlier (`stall_window` 0: never).
    pub stall_window: usize,
    /// Fraction the scaled norm must fall below over `stall_window` iterations.
    pub stall_factor: f64,
}

/// Why the iteration stopped.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum Outcome {
    /// Every scaled residual below the tolerance.
    Converged,
    /// The iteration limit was reached first.
    MaxIterations,
    /// The Jacobian was singular: the unknowns do not control the residuals independently.
    SingularJacobian,
    /// A residual evaluation was not finite.
    NonFinite,
    /// The norm stopped falling (see [`NewtonOptions::stall_window`]): the iteration is caught
    /// in a region where the local model does not lead to a root (a bound, a fold, a cycle).
    Stalled,
}

/// Result of [`solve`].
#[derive(Debug, Clone, PartialEq)]
pub struct NewtonReport {
    /// The last iterate (within the bounds).
    pub x: Vec<f64>,
    /// The residual at `x`, unscaled.
    pub residual: Vec<f64>,
    /// Max-norm of the scaled residual.
    pub scaled_norm: f64,
    /// Iterations taken.
    pub iterations: usize,
    /// Why the iteration stopped.
    pub outcome: Outcome,
    /// Where the last full Newton step pointed, before the step limit and the bounds (what the
    /// local linear model asks of each unknown), if a Jacobian was formed.
    pub newton_target: Option<Vec<f64>>,
}

impl NewtonReport {
    /// True if the outcome is [`Outcome::Converged`].
    pub fn converged(&self) -> bool {
        self.outcome == Outcome::Converged
    }
}

fn scaled_norm(r: &[f64], scale: &[f64]) -> f64 {
    r.iter()
        .zip(scale)
        .map(|(ri, si)| (ri / si).abs())
        .fold(
            0.0,
            |a: f64, b| if b.is_nan() { f64::NAN } else { a.max(b) },
        )
}

/// Solves f(x) = 0 from `x0`. `f` writes the residual and may fail with its own error.
///
/// There may be more residuals than unknowns (least squares by SVD; square systems by LU). A
/// failure to converge is not an error: it is the report's [`Outcome`].
///
/// # Errors
/// The first error `f` returns.
///
/// # Panics
/// If `jacobian_step`, `max_step` or `upper` has fewer entries than `x0` (`residual_scale` sets
/// the number of residuals `f` writes).
pub fn solve<E>(
    mut f: impl FnMut(&[f64], &mut [f64]) -> Result<(), E>,
    x0: &[f64],
    opts: &NewtonOptions,
) -> Result<NewtonReport, E> {
    let n = x0.len();
    let m = opts.residual_scale.len();
    let clamp = |x: &mut [f64]| {
        for ((xi, lo), hi) in x.iter_mut().zip(&opts.lower).zip(&opts.upper).take(n) {
            *xi = xi.clamp(*lo, *hi);
        }
    };
    let mut x = x0.to_vec();
    clamp(&mut x);
    let mut r = vec![0.0; m];
    f(&x, &mut r)?;
    let mut norm = scaled_norm(&r, &opts.residual_scale);
    let mut newton_step: Option<Vec<f64>> = None;
    let report = |x: &[f64], r: &[f64], norm: f64, it: usize, outcome, step: &Option<Vec<f64>>| {
        NewtonReport {
            x: x.to_vec(),
            residual: r.to_vec(),
            scaled_norm: norm,
            iterations: it,
            outcome,
            newton_target: step.clone(),
        }
    };
    let mut history: Vec<f64> = Vec::with_capacity(opts.max_iterations + 1);
    let mut r_pert = vec![0.0; m];
    let mut x_try = vec![0.0; n];
    for it in 0..opts.max_iterations {
        if !norm.is_finite() {
            return Ok(report(&x, &r, norm, it, Outcome::NonFinite, &newton_step));
        }
        if norm < opts.tolerance {
            return Ok(report(&x, &r, norm, it, Outcome::Converged, &newton_step));
        }
        history.push(norm);
        if opts.stall_window > 0
            && it >= opts.stall_window
            && norm > opts.stall_factor * history[it - opts.stall_window]
        {
            return Ok(report(&x, &r, norm, it, Outcome::Stalled, &newton_step));
        }
        // Jacobian of the scaled residual, by forward differences (stepping away from a bound).
        let mut jac = DMatrix::zeros(m, n);
        for j in 0..n {
            x_try.copy_from_slice(&x);
            let h = if x[j] + opts.jacobian_step[j] > opts.upper[j] {
                -opts.jacobian_step[j]
            } else {
                opts.jacobian_step[j]
            };
            x_try[j] += h;
            f(&x_try, &mut r_pert)?;
            for i in 0..m {
                jac[(i, j)] = (r_pert[i] - r[i]) / h / opts.residual_scale[i];
            }
        }
        let rhs =
            DVector::from_iterator(m, r.iter().zip(&opts.residual_scale).map(|(a, s)| -a / s));
        let dx = if m == n {
            jac.clone().lu().solve(&rhs)
        } else {
            jac.clone().svd(true, true).solve(&rhs, SVD_EPS).ok()
        };
        let Some(mut dx) = dx.filter(|d| d.iter().all(|v| v.is_finite())) else {
            return Ok(report(
                &x,
                &r,
                norm,
                it,
                Outcome::SingularJacobian,
                &newton_step,
            ));
        };
        newton_step = Some(x.iter().zip(dx.iter()).map(|(a, d)| a + d).collect());
        // Step limit: scale the whole step so no unknown moves more than its max_step.
        let ratio = (0..n)
            .map(|j| dx[j].abs() / opts.max_step[j])
            .fold(0.0, f64::max);
        if ratio > 1.0 {
            dx /= ratio;
        }
        // Backtracking: halve until the scaled norm decreases.
        let mut alpha = 1.0;
        let mut accepted = false;
        for _ in 0..=opts.line_search_halvings {
            for j in 0..n {
                x_try[j] = x[j] + alpha * dx[j];
            }
            clamp(&mut x_try);
            f(&x_try, &mut r_pert)?;
            let trial = scaled_norm(&r_pert, &opts.residual_scale);
            if trial.is_finite() && trial < norm {
                accepted = true;
                break;
            }
            alpha *= 0.5;
        }
        if !accepted {
            // Take the smallest step anyway: a local maximum of the norm is not a solution, and
            // the iteration limit bounds the cost.
            if !scaled_norm(&r_pert, &opts.residual_scale).is_finite() {
                return Ok(report(
                    &x,
                    &r,
                    norm,
                    it + 1,
                    Outcome::NonFinite,
                    &newton_step,
                ));
            }
        }
        x.copy_from_slice(&x_try);
        r.copy_from_slice(&r_pert);
        norm = scaled_norm(&r, &opts.residual_scale);
    }
    let outcome = if norm < opts.tolerance {
        Outcome::Converged
    } else {
        Outcome::MaxIterations
    };
    Ok(report(
        &x,
        &r,
        norm,
        opts.max_iterations,
        outcome,
        &newton_step,
    ))
}
