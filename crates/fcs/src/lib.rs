//! Model-following dynamic-inversion flight controller of the span-morphing UH-60A.
//!
//! ```text
//! pilot -> outer loop (TRC / position hold on V_X, V_Y) -> dphi_cmd, dtheta_cmd --+
//! pilot -> dV_Z_cmd, r_cmd ---------------------------------------------------------+
//!   inner loop: command filters -> pseudo-commands (PID / PI / PII) -> inversion of the
//!   8-state reduced model (+ morphing feed-forward) -> du1r = [lat long coll ped]
//! RPM governor (PI on Omega + collective feed-forward) -> throttle
//! ```
//! Everything is an increment from the trim point the inversion model was linearised at; the
//! trim sticks are inputs (the vehicle publishes them). Modules: [`filters`] (command filters,
//! exact discretisation), [`compensator`] (integrators), [`inversion`] (the precomputed model),
//! [`outer_loop`], [`governor`], [`controller`] (the law, continuous and discrete), [`gains`].

pub mod analysis;
pub mod compensator;
pub mod controller;
mod error;
pub mod filters;
pub mod gains;
pub mod governor;
pub mod health;
pub mod inversion;
pub mod outer_loop;
pub mod schedule;

pub use controller::{
    wrap_pi, Commands, Controller, ControllerState, Evaluation, HeadingHold, Inputs, Measurements,
    ModelSource, Output, Signals, TrimState, N_STATES,
};
pub use controls::{Axes, Axis, Stick, Sticks};
pub use error::FcsError;
pub use gains::{Gains, HeaveCompensator, Options};
pub use health::{HealthCode, HealthLimits, HealthMonitor, HealthReport};
pub use inversion::{InversionModel, OperatingPoint, PlantMatrices};
pub use schedule::{ModelSchedule, ScheduleFile};
