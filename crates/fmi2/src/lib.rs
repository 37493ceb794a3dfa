//! The generic FMI 2.0 Co-Simulation layer shared by every spanmorph FMU.
//!
//! The design follows the Modelica Reference FMUs (`src/fmi2Functions.c`, BSD-2-Clause): one
//! shared implementation of the C API with a permission mask per function, and a small per-model
//! part. Here the per-model part is an implementation of [`Model`].
//!
//! # How a model uses the layer
//! An FMU crate (`crate-type = ["cdylib", "rlib"]`) implements [`Model`] for its adapter type,
//! with `VARIABLES` generated from its variable table, and invokes the export macro once:
//! ```ignore
//! pub struct Actuator { /* ... */ }
//! impl fmi2::Model for Actuator { /* MODEL_IDENTIFIER, GUID, VARIABLES, instantiate, ... */ }
//! fmi2::export_fmu!(Actuator);
//! ```
//! The macro defines the 34 common and Co-Simulation functions (`fmi2GetVersion` ...
//! `fmi2GetStringStatus`) as `#[no_mangle] extern "C"` symbols, each forwarding to the generic
//! function of the same name in [`ffi`]. Before the model is called the layer has checked the
//! state, the pointers, the value references (they exist in `VARIABLES` with that type) and the
//! write permission; it catches every panic (fmi2Error, instance to the Error state).
//! `examples/lag_fmu.rs` is a complete FMU built this way.
//!
//! # State machine and permission table
//! States ([`State`]): `Instantiated` -> (fmi2EnterInitializationMode) `InitializationMode` ->
//! (fmi2ExitInitializationMode) `StepComplete` -> (fmi2DoStep returning fmi2Discard)
//! `StepFailed`; fmi2Terminate -> `Terminated`; fmi2Reset -> `Instantiated`; a model error or a
//! panic -> `Error`; a failed fmi2Reset -> `Fatal`. Each function is allowed in these states
//! (anything else: fmi2Error and a `logStatusError` line naming the function and the state):
//!
//! | function | Inst | Init | StepComplete | StepFailed | Terminated | Error | Fatal |
//! |---|---|---|---|---|---|---|---|
//! | GetTypesPlatform, GetVersion | (no instance needed) |||||||
//! | Instantiate | (creates an instance) |||||||
//! | FreeInstance | x | x | x | x | x | x | x |
//! | SetDebugLogging, Reset | x | x | x | x | x | x | |
//! | SetupExperiment, EnterInitializationMode | x | | | | | | |
//! | ExitInitializationMode | | x | | | | | |
//! | Terminate | | | x | x | | | |
//! | GetReal/Integer/Boolean/String | | x | x | x | x | x | |
//! | SetReal/Integer/Boolean/String | x | x | x | | | | |
//! | GetFMUstate | x | x | x | x | x | | |
//! | SetFMUstate, FreeFMUstate, SerializedFMUstateSize, SerializeFMUstate, DeSerializeFMUstate | x | x | x | x | x | x | |
//! | GetDirectionalDerivative | | x | x | x | x | x | |
//! | SetRealInputDerivatives | x | x | x | | | | |
//! | GetRealOutputDerivatives | | | x | x | x | x | |
//! | DoStep | | | x | | | | |
//! | CancelStep | (never: no step is ever pending) |||||||
//! | GetStatus, GetReal/Integer/Boolean/StringStatus | | | x | x | x | x | |
//!
//! Directional and input/output derivatives and fmi2CancelStep are not provided: where allowed
//! they return fmi2Error with a log line. fmi2GetStatus and the status kinds other than
//! `fmi2LastSuccessfulTime` (Real) and `fmi2Terminated` (Boolean) return fmi2Discard.
//!
//! Which variables a master may set (FMI 2.0.4 section 4.2.4), checked by
//! [`instance::check_write`]: in `Instantiated` non-constant variables with `initial` exact or
//! approx; in `InitializationMode` non-constant variables with `initial` exact, and inputs; in
//! `StepComplete` inputs and tunable parameters. Outputs and calculated parameters (except an
//! approx iteration guess before initialisation), locals that are not exact, constants and the
//! independent variable: never. Refused writes change nothing (all value references of a call are
//! checked before the first is written).
//!
//! Errors found by the layer (state, NULL, value reference, write permission, step size,
//! communication point) return fmi2Error and leave the state unchanged: the model was not
//! touched. Errors from the model ([`ModelError::Error`], [`StepOutcome::Error`], a panic) move
//! the instance to `Error`. After an error a master may restore a state saved earlier with
//! fmi2SetFMUstate (FMI 2.0 section 2.1.3), reset, or free the instance.
//!
//! # fmi2DoStep
//! The communication point must equal the instance's time within
//! `1e-9 * max(1, |t|) + 4 ulp` ([`instance::same_time`]): sums such as 0.1 + 0.2 drift by ulps.
//! The step size must be finite and positive; the model receives the master's point and step.
//! On [`StepOutcome::Discard`] the layer returns fmi2Discard, enters `StepFailed`, and reports
//! the model's time through fmi2GetRealStatus(fmi2LastSuccessfulTime) and the terminate request
//! through fmi2GetBooleanStatus(fmi2Terminated).
//!
//! # FMU state
//! fmi2GetFMUstate stores an owned byte image (layer state + the model's `save_state` bytes); the
//! same image is what fmi2SerializeFMUstate writes ([`snapshot`]), little-endian:
//!
//! | offset | size | field |
//! |---|---|---|
//! | 0 | 8 | magic `FMI2SNAP` |
//! | 8 | 2 | format version, `1` |
//! | 10 | 2 + a | model identifier: length `a` (u16), UTF-8 bytes |
//! | 12+a | 2 + g | GUID: length `g` (u16), UTF-8 bytes |
//! | h=14+a+g | 1 | layer state code ([`State::code`]) |
//! | h+1 | 1 | flags: bit 0 = the model asked to terminate |
//! | h+2 | 24 | time, start time, last successful time (3 x f64) |
//! | h+26 | 8 | payload length `n` (u64) |
//! | h+34 | n | payload: the model's `save_state()` bytes |
//! | h+34+n | 4 | CRC-32 (IEEE) of every byte before it |
//!
//! De-serialisation refuses truncated, corrupt (checksum), other-version and other-model
//! (identifier or GUID) bytes with a log line; a de-serialised state restores into a fresh
//! instance, in this process or another. The logging settings are not part of the state.
//!
//! # Logging
//! Categories ([`LogCategory`]): `logStatusError` (every fmi2Error/fmi2Fatal the layer returns is
//! explained here), `logStatusWarning` (warnings and discards), `logEvents` (model events: trim
//! results, saturation), `logAll` (verbose: one line per call, naming the function and the
//! state; free when off). Errors and warnings are on from fmi2Instantiate;
//! events and verbose follow `loggingOn`. fmi2SetDebugLogging with `nCategories == 0` switches
//! every category; with a list, the listed ones; an unknown name is an error. Every call passes
//! the master's `componentEnvironment` and the instance name, with `"%s"` as the format.
//!
//! Instances share nothing (no global mutable state) and may be driven from different threads.
//!
//! # Testing a model through the layer
//! `tests/common/mod.rs` drives any [`Model`] through the [`ffi`] functions exactly as a master
//! does, with the `fmi2-test-logger` crate (in `crates/fmi2/test-logger`) as the logger: a real
//! C-variadic `fmi2CallbackLogger`, compiled from C because stable Rust cannot define one, that
//! formats with `vsnprintf` and collects the messages. `tests/export.rs` loads the example FMU
//! binary with dlopen and checks that exactly the 34 functions are exported.

pub mod ffi;
pub mod fmi3;
pub mod instance;
pub mod logging;
pub mod model;
pub mod payload;
pub mod resource;
pub mod snapshot;
pub mod state;
pub mod types;
pub mod variables;

mod export;

pub use instance::Instance;
pub use logging::{LogCategory, Logger};
pub use model::{InstanceContext, Model, ModelError, StepOutcome};
pub use snapshot::SnapshotError;
pub use state::{Function, State};
pub use variables::{Causality, Initial, VarType, Variability, Variable};
