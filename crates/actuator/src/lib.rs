//! The span-morphing mechanism as plain Rust (no FMI): the radius command profile and an
//! actuator that follows a command with rate and position limits.
//!
//! Exactness: the actuator moves to the command evaluated at the step's end time and only limits
//! the change over the step, so whenever the rate limit is not active the actual radius equals the
//! (position-clamped) analytic profile exactly; there is no integration error to accumulate.

mod actuator;
mod error;
mod profile;

pub use actuator::{Actuator, Limits, StepReport};
pub use error::ActuatorError;
pub use profile::{Profile, Shape};
