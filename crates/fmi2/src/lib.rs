//! The generic FMI 2.0 Co-Simulation layer shared by every spanmorph FMU.
//!
//! A model implements [`Model`]; the FMU crate invokes `export_fmu!` to get the 34 C entry points.

pub mod logging;
pub mod model;
pub mod variables;

pub use logging::{LogCategory, Logger};
pub use model::{InstanceContext, Model, ModelError, StepOutcome};
pub use variables::{Causality, Initial, VarType, Variable, Variability};
