//! What can go wrong when building or running the controller.

/// Errors of the controller library.
#[derive(Debug, thiserror::Error)]
pub enum FcsError {
    #[error("inversion model: {0}")]
    Model(#[from] lti::LtiError),
    #[error("inversion model: {0}")]
    ModelContent(String),
    #[error(
        "inversion model: the 4x4 control matrix [C_i A^(k_i-1) B1r] is singular (reciprocal condition {rcond:e}); the axes cannot be inverted"
    )]
    SingularInversion { rcond: f64 },
    #[error("inversion model: the outer-loop matrix B_TRC is singular (gravity {0} m/s^2)")]
    SingularOuterLoop(f64),
    #[error("{name} = {value} is not valid: {reason}")]
    Parameter {
        name: &'static str,
        value: f64,
        reason: &'static str,
    },
    #[error("heave compensator {0} unknown (1 = PI, 2 = PII)")]
    HeaveCompensator(i32),
    #[error("input {name} = {value} is not finite")]
    NonFiniteInput { name: &'static str, value: f64 },
    #[error("step size {0} s is not positive and finite")]
    StepSize(f64),
}
