//! What can go wrong when building or running the controller.

/// Errors of the controller library.
#[derive(Debug, thiserror::Error)]
pub enum FcsError {
    /// The linear model (JSON) does not parse or is not consistent, or lacks a named state or
    /// input group (from `lti`).
    #[error("inversion model: {0}")]
    Model(#[from] lti::LtiError),
    /// The model or schedule holds something the controller cannot use (wrong state count, a
    /// missing control input, non-finite numbers, a bad schedule grid); the text says what.
    #[error("inversion model: {0}")]
    ModelContent(String),
    /// The control matrix M of the inversion is singular or too badly conditioned.
    #[error(
        "inversion model: the 4x4 control matrix [C_i A^(k_i-1) B1r] is singular (reciprocal condition {rcond:e}); the axes cannot be inverted"
    )]
    SingularInversion {
        /// Its reciprocal condition number (smallest over largest singular value): at or below
        /// [`crate::inversion::MIN_RCOND`] or NaN, unless the inverse failed past that check.
        rcond: f64,
    },
    /// The outer-loop matrix B_TRC = [[0 -g],[g 0]] is singular, at the gravity given (m/s^2).
    /// Not raised by this library today: [`crate::Gains::validate`] refuses a gravity that is
    /// not positive.
    #[error("inversion model: the outer-loop matrix B_TRC is singular (gravity {0} m/s^2)")]
    SingularOuterLoop(f64),
    /// A gain, constant or option is not usable.
    #[error("{name} = {value} is not valid: {reason}")]
    Parameter {
        /// The FMU parameter name (e.g. `filters.heave.tau`).
        name: &'static str,
        /// The value refused.
        value: f64,
        /// What it must be.
        reason: &'static str,
    },
    /// A heave-compensator code other than 1 (PI) or 2 (PII).
    #[error("heave compensator {0} unknown (1 = PI, 2 = PII)")]
    HeaveCompensator(i32),
    /// An input of the law is not finite.
    #[error("input {name} = {value} is not finite")]
    NonFiniteInput {
        /// The FMU input name (e.g. `body.u`).
        name: &'static str,
        /// The value refused.
        value: f64,
    },
    /// A step size (s) that is not positive and finite.
    #[error("step size {0} s is not positive and finite")]
    StepSize(f64),
}
