//! The Dryden shaping filters as a random field over the distance flown (frozen turbulence:
//! the field moves past the aircraft at its airspeed, Taylor's hypothesis), advanced exactly.
//!
//! Spectra (one-sided over the spatial frequency Omega, rad/m, each integrating to sigma^2):
//! `Phi_u = sigma_u^2 (2 L_u / pi) / (1 + (L_u Omega)^2)`,
//! `Phi_v = sigma_v^2 (L_v / pi) (1 + 3 (L_v Omega)^2) / (1 + (L_v Omega)^2)^2`, `Phi_w` alike;
//! over time at airspeed V, `Phi(omega) = Phi(Omega = omega / V) / V` ([`crate::spectrum`]).
//! Their shaping filters over the distance x, driven by white noise: u first order
//! `1 / (1 + L s)`, v and w second order with the zero, `(1 + sqrt(3) L s) / (1 + L s)^2`.
//!
//! States, scaled so that each is a unit-variance process (stationary covariance I):
//! - u: `z`, `dz = -z dx / L + sqrt(2 / L) dW`, `u = sigma_u z`;
//! - v (and w): `(z1, z2)` with `dz1 = z2 dx / L`, `dz2 = (-z1 - 2 z2) dx / L + 2 dW / sqrt(L)`,
//!   `v = sigma_v (z1 / 2 + sqrt(3) z2 / 2)`.
//!   (The controllable form of the filter, `x1'' + 2 x1' / L + x1 / L^2 = noise`,
//!   `v ~ x1 / L^2 + sqrt(3) x1' / L`, scaled by its stationary standard deviations.)
//!
//! Exact discretisation over a distance d, with `s = d / L` (no approximation in d: the sampled
//! field has exactly the Dryden statistics, whatever the step and the airspeed):
//! - u: `z <- a z + sqrt(1 - a^2) n`, `a = exp(-s)`;
//! - v: `z <- F z + C n`, `F = exp(-s) [[1 + s, s], [-s, 1 - s]]` (the matrix exponential; the
//!   pole is double), `C` the Cholesky factor of `Q = I - F F^T` (the stationary covariance I
//!   is kept), `n` two independent standard normal numbers.
//!
//! The autocorrelations follow: `R_u(x) = sigma_u^2 exp(-x / L)`,
//! `R_v(x) = sigma_v^2 exp(-x / L) (1 - x / (2 L))`.

use crate::error::TurbulenceError;

/// Intensities and scale lengths of the three components (along-track u, lateral v, vertical w).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DrydenParameters {
    /// Standard deviations, m/s.
    pub sigma_m_per_s: [f64; 3],
    /// Scale lengths (MIL-F-8785C convention, see [`crate::standard`]), m.
    pub length_m: [f64; 3],
}

const AXES: [char; 3] = ['u', 'v', 'w'];

impl DrydenParameters {
    /// Checked parameters.
    ///
    /// # Errors
    /// A sigma that is negative or not finite; a length that is not positive or not finite.
    pub fn new(sigma_m_per_s: [f64; 3], length_m: [f64; 3]) -> Result<Self, TurbulenceError> {
        for i in 0..3 {
            let s = sigma_m_per_s[i];
            if !s.is_finite() || s < 0.0 {
                return Err(TurbulenceError::Sigma {
                    axis: AXES[i],
                    value: s,
                });
            }
            let l = length_m[i];
            if !l.is_finite() || l <= 0.0 {
                return Err(TurbulenceError::Length {
                    axis: AXES[i],
                    value: l,
                });
            }
        }
        Ok(Self {
            sigma_m_per_s,
            length_m,
        })
    }
}

/// `1 - exp(-t) (1 + t + t^2 / 2)` (the regularised incomplete gamma function P(3, t)) without
/// the cancellation of the direct form at small t.
fn gamma_p3(t: f64) -> f64 {
    if t < 1.0 {
        // exp(-t) * sum_{k >= 3} t^k / k!: 25 terms reach rounding for t < 1.
        let mut term = t * t * t / 6.0;
        let mut sum = 0.0;
        for k in 4..30 {
            sum += term;
            term *= t / f64::from(k);
        }
        libm::exp(-t) * sum
    } else {
        1.0 - libm::exp(-t) * (1.0 + t + 0.5 * t * t)
    }
}

/// The first-order filter's transition over `s = d / L`: `(a, sqrt(1 - a^2))`.
#[must_use]
pub fn first_order_transition(s: f64) -> (f64, f64) {
    let a = libm::exp(-s);
    // 1 - a^2 = -expm1(-2 s), exact to rounding also for small s.
    (a, libm::sqrt(-libm::expm1(-2.0 * s)))
}

/// A 2x2 matrix, row-major.
pub type Matrix2 = [[f64; 2]; 2];

/// The second-order filter's transition over `s = d / L`: `F` and the lower Cholesky factor `C`
/// of the noise covariance `I - F F^T`.
#[must_use]
pub fn second_order_transition(s: f64) -> (Matrix2, Matrix2) {
    let e = libm::exp(-s);
    let f = [[e * (1.0 + s), e * s], [-e * s, e * (1.0 - s)]];
    let t = 2.0 * s;
    let e2 = libm::exp(-t);
    let q11 = gamma_p3(t);
    let q12 = 2.0 * s * s * e2;
    // 1 - exp(-t) (1 - t + t^2 / 2): every term positive at small t (no cancellation).
    let q22 = -libm::expm1(-t) + e2 * (t - 0.5 * t * t);
    let c11 = libm::sqrt(q11);
    let (c21, c22) = if c11 > 0.0 {
        let c21 = q12 / c11;
        (c21, libm::sqrt((q22 - c21 * c21).max(0.0)))
    } else {
        // s = 0 (or below the range where s^3 is representable): no noise enters z1.
        (0.0, libm::sqrt(q22.max(0.0)))
    };
    (f, [[c11, 0.0], [c21, c22]])
}

/// Weights of the two scaled states in the v and w components (unit variance: 1/4 + 3/4).
pub const SECOND_ORDER_OUTPUT: [f64; 2] = [0.5, 0.866_025_403_784_438_6];

/// Number of standard normal numbers one advance draws (u: 1, v: 2, w: 2).
pub const NORMALS_PER_ADVANCE: usize = 5;

/// The scaled filter states: `[z_u, z_v1, z_v2, z_w1, z_w2]`, each of unit variance.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct DrydenState(pub [f64; 5]);

/// The three components' transitions over one distance (a master steps at a fixed step and
/// often a nearly fixed airspeed: the field keeps the last one and reuses it for the same
/// distance).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Transitions {
    distance_m: f64,
    u: (f64, f64),
    vw: [(Matrix2, Matrix2); 2],
}

impl Transitions {
    /// The transitions of the three filters over `distance_m` flown through the frozen field (m,
    /// not negative): each filter advances by the distance over its scale length.
    #[must_use]
    pub fn new(params: &DrydenParameters, distance_m: f64) -> Self {
        let l = params.length_m;
        Self {
            distance_m,
            u: first_order_transition(distance_m / l[0]),
            vw: [
                second_order_transition(distance_m / l[1]),
                second_order_transition(distance_m / l[2]),
            ],
        }
    }

    /// The distance these transitions advance the filters by, m.
    #[must_use]
    pub fn distance_m(&self) -> f64 {
        self.distance_m
    }
}

impl DrydenState {
    /// A state drawn from the stationary distribution (so the series is stationary from the
    /// start): the five numbers themselves.
    #[must_use]
    pub fn stationary(normals: [f64; NORMALS_PER_ADVANCE]) -> Self {
        Self(normals)
    }

    /// Advances the field by the transitions' distance with the five standard normal numbers
    /// of this advance (u, v1, v2, w1, w2).
    pub fn advance(&mut self, tr: &Transitions, n: [f64; NORMALS_PER_ADVANCE]) {
        let z = &mut self.0;
        let (a, b) = tr.u;
        z[0] = a * z[0] + b * n[0];
        for (&(f, c), i) in tr.vw.iter().zip([1, 3]) {
            let (z1, z2) = (z[i], z[i + 1]);
            z[i] = f[0][0] * z1 + f[0][1] * z2 + c[0][0] * n[i];
            z[i + 1] = f[1][0] * z1 + f[1][1] * z2 + c[1][0] * n[i] + c[1][1] * n[i + 1];
        }
    }

    /// The components (u along track, v to the right, w down), m/s.
    #[must_use]
    pub fn components(&self, params: &DrydenParameters) -> [f64; 3] {
        let z = &self.0;
        let [p, q] = SECOND_ORDER_OUTPUT;
        let s = params.sigma_m_per_s;
        [
            s[0] * z[0],
            s[1] * (p * z[1] + q * z[2]),
            s[2] * (p * z[3] + q * z[4]),
        ]
    }
}
