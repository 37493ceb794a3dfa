//! FMI 3.0 Co-Simulation beside FMI 2.0, from the same [`Model`](crate::Model) and the same
//! instance, state machine, logging and FMU-state image: `export_fmu!` exports both APIs from one
//! binary, so one `.so` serves the FMI 2.0 `.fmu` (`binaries/linux64/`) and the FMI 3.0 one
//! (`binaries/x86_64-linux/`).
//!
//! How FMI 3.0's calls map onto the layer:
//!
//! | FMI 3.0 | layer |
//! |---|---|
//! | fmi3InstantiateCoSimulation | as fmi2Instantiate (instantiationToken = GUID; resourcePath is a folder path) |
//! | fmi3EnterInitializationMode(tolerance, start, stop) | fmi2SetupExperiment + fmi2EnterInitializationMode |
//! | fmi3ExitInitializationMode | to Step Mode (`StepComplete`): no event mode |
//! | fmi3GetFloat64 / Int32 / Boolean / String, fmi3Set... | the Real / Integer / Boolean / String accessors, the FMI 2.0 write rules; `nValues` must equal `nValueReferences` (all scalars) |
//! | `time` (value reference [`TIME_VALUE_REFERENCE`]) | the instance's current time, read-only |
//! | fmi3DoStep | fmi2DoStep; a discard enters Step Discarded (`StepFailed`) and reports `terminateSimulation` and `lastSuccessfulTime` |
//! | FMU-state functions | the same image, format and checks as FMI 2.0 |
//! | everything else (Model Exchange, Scheduled Execution, event mode, clocks, configuration mode, intermediate update, derivatives, other types) | fmi3Error with a log line |
//!
//! The permission masks are FMI 2.0's ([`Function::mask`](crate::Function::mask)), stricter than
//! FMI 3.0 in places (no reads in Instantiated).

mod export;
pub mod ffi;
pub mod types;

/// Value reference of the independent variable `time` that every FMI 3.0 model description
/// declares (the model-description generator writes it; tables may not use it).
pub const TIME_VALUE_REFERENCE: u32 = 0;
