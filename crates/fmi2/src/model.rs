//! The one trait a model implements; the layer (state machine, C ABI, logging, FMU state) does
//! everything else. See `export_fmu!` for how an FMU crate turns an implementation into a cdylib.
//!
//! Contract:
//! - The layer has already checked the state machine, NULL pointers, the value reference (it exists
//!   in `VARIABLES` with this type) and the causality/variability rules for writes before calling
//!   `get_*` / `set_*`. The model checks values (NaN, range) and returns `Err(reason)`; the layer
//!   turns that into fmi2Error (or the status carried by [`ModelError`]) and logs the reason.
//! - The model never sees the C boundary; it may panic only by bug, and the layer turns a panic
//!   into fmi2Error and the Error state.
//! - FMU state is the model's own byte image (`save_state` / `restore_state`); the layer frames it
//!   with its own state, a version, a length and a checksum.

use crate::logging::Logger;
use crate::variables::Variable;
use std::path::PathBuf;

/// What `fmi2Instantiate` hands the model.
#[derive(Debug, Clone)]
pub struct InstanceContext {
    /// `instanceName` as the master passed it; every log message carries it.
    pub instance_name: String,
    /// Local folder of the unzipped `resources/`, if the master gave a usable location.
    /// `None` when the location was NULL, empty, not a file URI, or the folder does not exist.
    pub resource_dir: Option<PathBuf>,
}

/// A model's refusal, with the status the layer should return.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ModelError {
    /// fmi2Warning: the call succeeded but something was adjusted (e.g. a clamped value).
    #[error("{0}")]
    Warning(String),
    /// fmi2Discard: the call could not be completed, the instance is still usable.
    #[error("{0}")]
    Discard(String),
    /// fmi2Error: the call failed; the layer enters the Error state where the standard says so.
    #[error("{0}")]
    Error(String),
}

impl ModelError {
    /// The refusal's text, whatever its status.
    #[must_use]
    pub fn message(&self) -> &str {
        match self {
            ModelError::Warning(m) | ModelError::Discard(m) | ModelError::Error(m) => m,
        }
    }

    /// fmi2Error with the text of `e` (for `map_err` of a library's error).
    pub fn error(e: impl std::fmt::Display) -> Self {
        ModelError::Error(e.to_string())
    }

    /// `value` if it is finite, else fmi2Error "`name` = `value` refused: not finite".
    ///
    /// # Errors
    /// That refusal, for NaN and the infinities.
    pub fn finite(name: &str, value: f64) -> Result<f64, ModelError> {
        if value.is_finite() {
            Ok(value)
        } else {
            Err(ModelError::Error(format!(
                "{name} = {value} refused: not finite"
            )))
        }
    }
}

impl From<String> for ModelError {
    fn from(m: String) -> Self {
        ModelError::Error(m)
    }
}

impl From<&str> for ModelError {
    fn from(m: &str) -> Self {
        ModelError::Error(m.to_owned())
    }
}

/// Outcome of one communication step.
#[derive(Debug, Clone, PartialEq)]
pub enum StepOutcome {
    /// The step reached `t + h`.
    Complete,
    /// The step stopped early at `last_successful_time` (the model's state is the one at that
    /// time); the layer returns fmi2Discard and reports the time through the status functions.
    /// `terminate` asks the master to stop the simulation (fmi2Terminated status true).
    Discard {
        /// Time the model's state is at, s (between t and t + h).
        last_successful_time: f64,
        /// Why the step stopped, logged with the fmi2Discard.
        reason: String,
        /// True: the model cannot go on (`fmi2Terminated` reads true); false: the master may retry
        /// with a smaller step.
        terminate: bool,
    },
    /// Unrecoverable: fmi2Error, the instance enters the Error state.
    Error(String),
}

/// A co-simulation model. Implemented by each FMU crate (a thin adapter over a physics library).
pub trait Model: Send + Sized + 'static {
    /// `modelIdentifier` from the model description (generated).
    const MODEL_IDENTIFIER: &'static str;
    /// GUID from the model description (generated); fmi2Instantiate refuses any other.
    const GUID: &'static str;
    /// All scalar variables (generated from `modelDescription/<id>.toml`).
    const VARIABLES: &'static [Variable];

    /// Build an instance with every variable at its start value. Also used by fmi2Reset.
    fn instantiate(ctx: &InstanceContext, log: &Logger) -> Result<Self, ModelError>;

    /// fmi2GetReal of one variable (value reference `vr` already checked to be a Real).
    fn get_real(&self, vr: u32) -> Result<f64, ModelError>;
    /// fmi2SetReal of one variable the standard lets the master write now; `Err` refuses the value
    /// (the variable keeps its old one).
    fn set_real(&mut self, vr: u32, value: f64, log: &Logger) -> Result<(), ModelError>;

    /// fmi2GetInteger of one variable. Default: refuse (for a model without Integer variables).
    fn get_integer(&self, vr: u32) -> Result<i32, ModelError> {
        Err(ModelError::Error(format!(
            "no Integer variable with value reference {vr}"
        )))
    }
    /// fmi2SetInteger of one variable. Default: refuse.
    fn set_integer(&mut self, vr: u32, _value: i32, _log: &Logger) -> Result<(), ModelError> {
        Err(ModelError::Error(format!(
            "no Integer variable with value reference {vr}"
        )))
    }
    /// fmi2GetBoolean of one variable. Default: refuse.
    fn get_boolean(&self, vr: u32) -> Result<bool, ModelError> {
        Err(ModelError::Error(format!(
            "no Boolean variable with value reference {vr}"
        )))
    }
    /// fmi2SetBoolean of one variable. Default: refuse.
    fn set_boolean(&mut self, vr: u32, _value: bool, _log: &Logger) -> Result<(), ModelError> {
        Err(ModelError::Error(format!(
            "no Boolean variable with value reference {vr}"
        )))
    }
    /// fmi2GetString of one variable. Default: refuse.
    fn get_string(&self, vr: u32) -> Result<String, ModelError> {
        Err(ModelError::Error(format!(
            "no String variable with value reference {vr}"
        )))
    }
    /// fmi2SetString of one variable. Default: refuse.
    fn set_string(&mut self, vr: u32, _value: &str, _log: &Logger) -> Result<(), ModelError> {
        Err(ModelError::Error(format!(
            "no String variable with value reference {vr}"
        )))
    }

    /// fmi2SetupExperiment: start time and optional stop time. Default: accept.
    fn setup_experiment(
        &mut self,
        _start_time: f64,
        _stop_time: Option<f64>,
        _log: &Logger,
    ) -> Result<(), ModelError> {
        Ok(())
    }

    /// fmi2EnterInitializationMode. Default: nothing to do.
    fn enter_initialization(&mut self, _log: &Logger) -> Result<(), ModelError> {
        Ok(())
    }

    /// fmi2ExitInitializationMode: compute the initial state (the vehicle trims here).
    fn exit_initialization(&mut self, log: &Logger) -> Result<(), ModelError>;

    /// fmi2Terminate: the simulation is over (outputs stay readable). Default: nothing to do.
    fn terminate(&mut self, _log: &Logger) -> Result<(), ModelError> {
        Ok(())
    }

    /// Advance from `t` to `t + h` (h > 0, already checked by the layer).
    fn do_step(&mut self, t: f64, h: f64, log: &Logger) -> StepOutcome;

    /// The model's complete state as bytes: every variable value (parameters included) and every
    /// internal state, enough to replay bit-identically
    /// from here in a freshly instantiated instance (same resources) in another process.
    fn save_state(&self) -> Vec<u8>;
    /// Restore from `save_state` bytes; refuse bytes that do not decode.
    fn restore_state(&mut self, bytes: &[u8]) -> Result<(), ModelError>;
}
