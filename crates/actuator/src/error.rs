//! Refused parameter sets and commands.

/// Why a profile, a set of limits or a command was refused.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ActuatorError {
    #[error("{name} = {value} is not finite")]
    NonFinite { name: &'static str, value: f64 },
    #[error("{name} = {value} must be positive")]
    NotPositive { name: &'static str, value: f64 },
    #[error("profile.duration = {0} s must not be negative")]
    NegativeDuration(f64),
    #[error("profile.shape = {0} is not 1 (linear) or 2 (smooth)")]
    UnknownShape(i32),
    #[error("limits.minRadius = {min_m} m exceeds limits.maxRadius = {max_m} m")]
    InvertedLimits { min_m: f64, max_m: f64 },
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
