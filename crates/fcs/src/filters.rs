//! Command filters: the reference model each axis follows.
//!
//! Each filter is a small linear system driven by the command `c`. Its state is the reference
//! and (2nd order) the reference rate; the highest derivative comes from the state equation, so
//! the filter supplies `r, r', r''` (2nd order) or `r, r'` (1st order) to the pseudo-command.
//! For a step of size `h` with the command held (zero-order hold) the update is the exact
//! solution `x+ = e^(A h) x + (int_0^h e^(A s) ds) B c`, obtained from the exponential of the
//! augmented matrix `[[A B],[0 0]] h`; so the discrete samples equal the continuous response.

use nalgebra::{Matrix2, Matrix3, Vector2};

use crate::gains::SecondOrderConstants;

/// `r'' = omega_n^2 (c - r) - 2 zeta omega_n r'`, state `[r, r']`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SecondOrderFilter {
    omega_n_rad_per_s: f64,
    zeta: f64,
    /// Discretisation for `h_s`; recomputed when the step changes.
    h_s: f64,
    phi: Matrix2<f64>,
    gamma: Vector2<f64>,
}

impl SecondOrderFilter {
    /// A filter with the constants `c` (natural frequency, damping); its discretisation is
    /// formed at the first [`Self::advance`].
    #[must_use]
    pub fn new(c: SecondOrderConstants) -> Self {
        Self {
            omega_n_rad_per_s: c.omega_n_rad_per_s,
            zeta: c.zeta,
            h_s: f64::NAN,
            phi: Matrix2::identity(),
            gamma: Vector2::zeros(),
        }
    }

    fn a(&self) -> Matrix2<f64> {
        let w = self.omega_n_rad_per_s;
        Matrix2::new(0.0, 1.0, -w * w, -2.0 * self.zeta * w)
    }

    /// `r''` for the state `[r, r']` and command `c`.
    #[must_use]
    pub fn second_derivative(&self, x: &Vector2<f64>, c: f64) -> f64 {
        let w = self.omega_n_rad_per_s;
        w * w * (c - x[0]) - 2.0 * self.zeta * w * x[1]
    }

    /// `d/dt [r, r']`.
    #[must_use]
    pub fn derivative(&self, x: &Vector2<f64>, c: f64) -> Vector2<f64> {
        Vector2::new(x[1], self.second_derivative(x, c))
    }

    /// Advances the state over `h_s` with `c` held (exact).
    pub fn advance(&mut self, x: &mut Vector2<f64>, c: f64, h_s: f64) {
        if h_s != self.h_s {
            let a = self.a();
            let w = self.omega_n_rad_per_s;
            let mut m = Matrix3::zeros();
            m.fixed_view_mut::<2, 2>(0, 0).copy_from(&(a * h_s));
            m[(1, 2)] = w * w * h_s;
            let e = m.exp();
            self.phi = e.fixed_view::<2, 2>(0, 0).into_owned();
            self.gamma = e.fixed_view::<2, 1>(0, 2).into_owned();
            self.h_s = h_s;
        }
        *x = self.phi * *x + self.gamma * c;
    }
}

/// `r' = (c - r) / tau`, state `r`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FirstOrderFilter {
    tau_s: f64,
    h_s: f64,
    decay: f64,
}

impl FirstOrderFilter {
    /// A filter with time constant `tau_s`, s.
    #[must_use]
    pub fn new(tau_s: f64) -> Self {
        Self {
            tau_s,
            h_s: f64::NAN,
            decay: 1.0,
        }
    }

    /// `r'` for the reference `r` and command `c`.
    #[must_use]
    pub fn derivative(&self, r: f64, c: f64) -> f64 {
        (c - r) / self.tau_s
    }

    /// Advances `r` over `h_s` with `c` held (exact: `r+ = c + (r - c) e^(-h/tau)`).
    pub fn advance(&mut self, r: &mut f64, c: f64, h_s: f64) {
        if h_s != self.h_s {
            self.decay = (-h_s / self.tau_s).exp();
            self.h_s = h_s;
        }
        *r = c + (*r - c) * self.decay;
    }
}
