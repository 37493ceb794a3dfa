//! Eigenvalues (real Schur form), eigenvectors (inverse iteration) and modal characteristics.

use nalgebra::{Complex, DMatrix, DVector};
use serde::{Deserialize, Serialize};

use crate::{modes, LinearModel, LtiError, ModeNaming};

/// One eigenvalue (for a complex pair: the member with positive imaginary part) and what it means.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Mode {
    /// Re(lambda), 1/s (negative: stable).
    pub eigenvalue_re: f64,
    /// Im(lambda), rad/s (positive for a complex pair, of which only this member is listed; 0 for a
    /// real root).
    pub eigenvalue_im: f64,
    /// |lambda|, rad/s.
    pub natural_frequency_rad_per_s: f64,
    /// -Re(lambda)/|lambda| (1 for a stable real root, negative if unstable; 0 for lambda = 0).
    pub damping_ratio: f64,
    /// Real roots only: -1/Re(lambda), s (negative: unstable, its magnitude the e-folding time).
    pub time_constant_s: Option<f64>,
    /// Oscillatory roots only: 2 pi / Im(lambda), s.
    pub period_s: Option<f64>,
    /// Participation factor of each state in this mode, |w_k v_k| / sum_k |w_k v_k|
    /// (v right, w left eigenvector): dimensionless and independent of state scaling.
    pub participation: Vec<f64>,
    /// Heuristic name from the participating states (see [`crate::name_mode`]).
    pub name: String,
}

type C64 = Complex<f64>;

/// Solves (M - mu I) x = b repeatedly (inverse iteration) and returns the normalised vector.
fn inverse_iteration(m: &DMatrix<f64>, lambda: C64) -> DVector<C64> {
    let n = m.nrows();
    // Shift slightly off the eigenvalue so the factorisation is not exactly singular; the
    // iteration then converges to the eigenvector in one or two solves.
    let mu = lambda + C64::new(1e-10 * (1.0 + lambda.norm()), 1e-10 * (1.0 + lambda.norm()));
    let mut shifted: DMatrix<C64> = m.map(|x| C64::new(x, 0.0));
    for i in 0..n {
        shifted[(i, i)] -= mu;
    }
    let lu = shifted.lu();
    // A start vector with no special structure so it is not orthogonal to the eigenvector.
    let mut v = DVector::from_fn(n, |i, _| {
        C64::new(1.0 + 0.37 * i as f64, 0.11 * (i % 3) as f64)
    });
    for _ in 0..4 {
        match lu.solve(&v) {
            Some(x) => {
                let norm = x.norm();
                if !norm.is_finite() || norm == 0.0 {
                    break;
                }
                v = x / C64::new(norm, 0.0);
            }
            None => break,
        }
    }
    v
}

/// Eigen-analysis of A with named modes, complex pairs reported once, sorted by |lambda|.
pub fn eigen_analysis(
    a: &DMatrix<f64>,
    state_names: &[&str],
    naming: &ModeNaming,
) -> Result<Vec<Mode>, LtiError> {
    let n = a.nrows();
    if a.ncols() != n || state_names.len() != n {
        return Err(LtiError::Dimension {
            matrix: "A (eigen-analysis)".into(),
            rows: a.nrows(),
            cols: a.ncols(),
            expected_rows: state_names.len(),
            expected_cols: state_names.len(),
        });
    }
    if n == 0 {
        return Ok(Vec::new());
    }
    let schur = nalgebra::linalg::Schur::try_new(a.clone(), 1e-14, 10_000)
        .ok_or_else(|| LtiError::Eigen("Schur decomposition did not converge".into()))?;
    let lambdas = schur.complex_eigenvalues();
    let at = a.transpose();
    let neutral_threshold = 1e-8 * a.amax().max(1.0);
    let mut modes = Vec::new();
    for lambda in lambdas.iter().copied() {
        // Report each complex pair once, by its upper member.
        if lambda.im < -1e-12 * (1.0 + lambda.norm()) {
            continue;
        }
        let lambda = if lambda.im.abs() <= 1e-12 * (1.0 + lambda.norm()) {
            C64::new(lambda.re, 0.0)
        } else {
            lambda
        };
        let v = inverse_iteration(a, lambda);
        let w = inverse_iteration(&at, lambda);
        let raw: Vec<f64> = (0..n).map(|k| (w[k] * v[k]).norm()).collect();
        let sum: f64 = raw.iter().sum();
        let participation = if sum > 0.0 && sum.is_finite() {
            raw.iter().map(|x| x / sum).collect()
        } else {
            vec![0.0; n]
        };
        let wn = lambda.norm();
        let oscillatory = lambda.im != 0.0;
        // Roots at zero to working precision come from kinematic integrators (heading, position)
        // or from repeated neutral roots whose participation is not defined: name them as such.
        let name = if lambda.norm() < neutral_threshold {
            "neutral (heading / position)".to_string()
        } else {
            modes::name_mode(lambda.re, lambda.im, &participation, state_names, naming)
        };
        modes.push(Mode {
            eigenvalue_re: lambda.re,
            eigenvalue_im: lambda.im,
            natural_frequency_rad_per_s: wn,
            damping_ratio: if wn > 0.0 { -lambda.re / wn } else { 0.0 },
            time_constant_s: (!oscillatory && lambda.re != 0.0).then(|| -1.0 / lambda.re),
            period_s: oscillatory.then(|| 2.0 * std::f64::consts::PI / lambda.im),
            participation,
            name,
        });
    }
    modes.sort_by(|x, y| {
        x.natural_frequency_rad_per_s
            .total_cmp(&y.natural_frequency_rad_per_s)
    });
    Ok(modes)
}

impl LinearModel {
    /// Eigen-analysis of this model's A matrix (see [`eigen_analysis`]).
    pub fn modes(&self, naming: &ModeNaming) -> Result<Vec<Mode>, LtiError> {
        let names: Vec<&str> = self.states.iter().map(|s| s.name.as_str()).collect();
        eigen_analysis(&self.a, &names, naming)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn naming() -> ModeNaming {
        ModeNaming::default()
    }

    /// [[0, 1], [-wn^2, -2 zeta wn]] has lambda = -zeta wn +- i wn sqrt(1 - zeta^2).
    #[test]
    fn second_order_system_has_its_closed_form_eigenvalues() {
        let (wn, zeta) = (3.0_f64, 0.2_f64);
        let a = DMatrix::from_row_slice(2, 2, &[0.0, 1.0, -wn * wn, -2.0 * zeta * wn]);
        let modes = eigen_analysis(&a, &["x", "x_dot"], &naming()).unwrap();
        assert_eq!(modes.len(), 1, "a complex pair is reported once");
        let m = &modes[0];
        // Round-off of a 2x2 Schur step: 1e-12.
        assert!((m.eigenvalue_re + zeta * wn).abs() < 1e-12);
        assert!((m.eigenvalue_im - wn * (1.0 - zeta * zeta).sqrt()).abs() < 1e-12);
        assert!((m.natural_frequency_rad_per_s - wn).abs() < 1e-12);
        assert!((m.damping_ratio - zeta).abs() < 1e-12);
        assert!(m.time_constant_s.is_none());
    }

    /// Upper-triangular A: eigenvalues are the diagonal; the right eigenvector of lambda = -1 is e1,
    /// the left one of lambda = -5 is e3, so the participation of those states is 1.
    #[test]
    fn triangular_system_eigenvalues_and_participation() {
        let a = DMatrix::from_row_slice(3, 3, &[-1.0, 2.0, 0.5, 0.0, -3.0, 1.0, 0.0, 0.0, -5.0]);
        let modes = eigen_analysis(&a, &["a", "b", "c"], &naming()).unwrap();
        let res: Vec<f64> = modes.iter().map(|m| m.eigenvalue_re).collect();
        for (got, want) in res.iter().zip([-1.0, -3.0, -5.0]) {
            assert!((got - want).abs() < 1e-10, "{res:?}");
        }
        assert!((modes[0].participation[0] - 1.0).abs() < 1e-8);
        assert!((modes[2].participation[2] - 1.0).abs() < 1e-8);
        assert!((modes[0].time_constant_s.unwrap() - 1.0).abs() < 1e-10);
        for m in &modes {
            assert!((m.participation.iter().sum::<f64>() - 1.0).abs() < 1e-12);
        }
    }

    /// Participation factors do not depend on the units of the states: scaling x2 by 1000
    /// (A -> S A S^-1) leaves them unchanged.
    #[test]
    fn participation_is_scale_invariant() {
        let a = DMatrix::from_row_slice(2, 2, &[-1.0, 0.3, 0.7, -4.0]);
        let s = DMatrix::from_diagonal(&DVector::from_row_slice(&[1.0, 1000.0]));
        let s_inv = DMatrix::from_diagonal(&DVector::from_row_slice(&[1.0, 1e-3]));
        let a2 = &s * &a * &s_inv;
        let m1 = eigen_analysis(&a, &["x", "y"], &naming()).unwrap();
        let m2 = eigen_analysis(&a2, &["x", "y"], &naming()).unwrap();
        for (p, q) in m1.iter().zip(&m2) {
            for (x, y) in p.participation.iter().zip(&q.participation) {
                assert!((x - y).abs() < 1e-9);
            }
        }
    }
}
