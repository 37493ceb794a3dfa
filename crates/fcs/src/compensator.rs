//! Integrator states of the compensators, with reset and the exact update for an error held over
//! the step (zero-order hold): `I1+ = I1 + e h`, `I2+ = I2 + I1 h + e h^2 / 2`.
//!
//! The compensator laws themselves are one line each and live with their axis in
//! [`crate::controller`]: `nu = r^(k) + K_P e + K_D e' + K_I I1 (+ K_II I2)`.

/// Single integrator of an error.
#[must_use]
pub fn integrate_once(i1: f64, rate: f64, h_s: f64) -> f64 {
    i1 + rate * h_s
}

/// Double integrator `(I1, I2)` with `I1' = rate`, `I2' = I1`, exact for `rate` held over `h_s`.
#[must_use]
pub fn integrate_twice(i1: f64, i2: f64, rate1: f64, rate2_enabled: bool, h_s: f64) -> (f64, f64) {
    let i1_next = i1 + rate1 * h_s;
    let i2_next = if rate2_enabled {
        i2 + i1 * h_s + 0.5 * rate1 * h_s * h_s
    } else {
        i2
    };
    (i1_next, i2_next)
}
