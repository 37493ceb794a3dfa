//! Refused parameter sets and commands.

/// Why a profile, a set of limits or a command was refused.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ActuatorError {
    /// A parameter or an input (`name`, as the FMU variable is called) is NaN or infinite.
    #[error("{name} = {value} is not finite")]
    NonFinite {
        /// The FMU variable's name, e.g. `profile.targetRadius`.
        name: &'static str,
        /// The refused value (m, s or m/s, as the variable is).
        value: f64,
    },
    /// A radius or the rate limit (`name`) is zero or negative: radii in m, the rate in m/s.
    #[error("{name} = {value} must be positive")]
    NotPositive {
        /// The FMU variable's name, e.g. `limits.rate`.
        name: &'static str,
        /// The refused value (m or m/s).
        value: f64,
    },
    /// The profile's ramp duration T (s) is negative; T = 0 is a step.
    #[error("profile.duration = {0} s must not be negative")]
    NegativeDuration(f64),
    /// The FMU's `profile.shape` Integer is neither 1 (linear) nor 2 (smooth).
    #[error("profile.shape = {0} is not 1 (linear) or 2 (smooth)")]
    UnknownShape(i32),
    /// The lower position limit is above the upper one (both in m of rotor radius).
    #[error("limits.minRadius = {min_m} m exceeds limits.maxRadius = {max_m} m")]
    InvertedLimits {
        /// `limits.minRadius`, m.
        min_m: f64,
        /// `limits.maxRadius`, m.
        max_m: f64,
    },
    /// A communication step size h (s) that is zero, negative or not finite.
    #[error("step size {0} s must be positive and finite")]
    BadStep(f64),
}

/// Refuses NaN and infinities with the variable's name.
pub(crate) fn finite(name: &'static str, value: f64) -> Result<f64, ActuatorError> {
    if value.is_finite() {
        Ok(value)
    } else {
        Err(ActuatorError::NonFinite { name, value })
    }
}

/// Refuses non-finite and non-positive values.
pub(crate) fn positive(name: &'static str, value: f64) -> Result<f64, ActuatorError> {
    if finite(name, value)? > 0.0 {
        Ok(value)
    } else {
        Err(ActuatorError::NotPositive { name, value })
    }
}
