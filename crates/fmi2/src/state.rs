//! The FMI 2.0 Co-Simulation state machine and the per-function permission table.
//!
//! As in the Reference FMUs' `fmi2Functions.c`, each function has a bit mask of the states it may
//! be called in; [`Function::allows`] is checked before anything else on every entry point.
//! The masks follow the standard's table (FMI 2.0.4, section 4.2.4) with these project choices:
//! - the layer never returns fmi2Pending, so `StepInProgress` and `StepCanceled` never occur;
//! - the status queries are also allowed in `Error` (they only read the truthful step status);
//! - `fmi2GetFMUstate` is refused in `Error` (a state taken there is of no use), while the other
//!   FMU-state functions stay allowed there, so that a master can restart from a state saved earlier
//!   as FMI 2.0 section 2.1.3 describes;
//! - `Fatal` is entered only when fmi2Reset cannot rebuild the model; then only fmi2FreeInstance.

/// Where an instance is in the Co-Simulation state machine.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum State {
    /// After fmi2Instantiate or fmi2Reset: start values may be set (initial exact or approx),
    /// fmi2SetupExperiment called.
    Instantiated,
    /// Between fmi2EnterInitializationMode and fmi2ExitInitializationMode: exact variables and
    /// inputs still writable.
    InitializationMode,
    /// After initialisation and after every step that reached its end: the normal stepping state.
    StepComplete,
    /// After a step that returned fmi2Discard (the model stopped early).
    StepFailed,
    /// After fmi2Terminate: reads, status queries, FMU-state functions, fmi2Reset,
    /// fmi2FreeInstance.
    Terminated,
    /// After a model error or a panic: recoverable by fmi2Reset or by restoring a saved FMU state.
    Error,
    /// fmi2Reset could not rebuild the model: only fmi2FreeInstance is allowed.
    Fatal,
}

impl State {
    /// Every state an instance can be in.
    pub const ALL: [State; 7] = [
        State::Instantiated,
        State::InitializationMode,
        State::StepComplete,
        State::StepFailed,
        State::Terminated,
        State::Error,
        State::Fatal,
    ];

    const fn bit(self) -> u8 {
        1 << (self as u8)
    }

    /// The state's name as used in log messages.
    #[must_use]
    pub fn name(self) -> &'static str {
        match self {
            State::Instantiated => "Instantiated",
            State::InitializationMode => "InitializationMode",
            State::StepComplete => "StepComplete",
            State::StepFailed => "StepFailed",
            State::Terminated => "Terminated",
            State::Error => "Error",
            State::Fatal => "Fatal",
        }
    }

    /// Code used in the serialized FMU state.
    #[must_use]
    pub fn code(self) -> u8 {
        self as u8
    }

    /// Inverse of [`State::code`].
    #[must_use]
    pub fn from_code(code: u8) -> Option<State> {
        Self::ALL.into_iter().find(|s| s.code() == code)
    }
}

/// The C API an instance was created through. Both drive the same [`State`] machine (FMI 3.0's
/// Step Mode is `StepComplete`, its Step Discarded `StepFailed`); the version names the
/// functions and types in log messages.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Api {
    /// `fmi2Instantiate`.
    Fmi2,
    /// `fmi3InstantiateCoSimulation`.
    Fmi3,
}

impl Api {
    /// The name of a base type in this API's accessors (`Real` is FMI 3.0's `Float64`).
    #[must_use]
    pub fn type_name(self, ty: crate::variables::VarType) -> &'static str {
        use crate::variables::VarType;
        match (self, ty) {
            (Api::Fmi2, VarType::Real) => "Real",
            (Api::Fmi2, VarType::Integer) => "Integer",
            (Api::Fmi3, VarType::Real) => "Float64",
            (Api::Fmi3, VarType::Integer) => "Int32",
            (_, VarType::Boolean) => "Boolean",
            (_, VarType::String) => "String",
        }
    }
}

const I: u8 = State::Instantiated.bit();
const INIT: u8 = State::InitializationMode.bit();
const SC: u8 = State::StepComplete.bit();
const SF: u8 = State::StepFailed.bit();
const T: u8 = State::Terminated.bit();
const E: u8 = State::Error.bit();
const FA: u8 = State::Fatal.bit();

/// The 34 FMI 2.0 common and Co-Simulation functions.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Function {
    /// `fmi2GetTypesPlatform`.
    GetTypesPlatform,
    /// `fmi2GetVersion`.
    GetVersion,
    /// `fmi2SetDebugLogging`.
    SetDebugLogging,
    /// `fmi2Instantiate`: creates the instance; no state before it.
    Instantiate,
    /// `fmi2FreeInstance`: allowed in every state.
    FreeInstance,
    /// `fmi2SetupExperiment`.
    SetupExperiment,
    /// `fmi2EnterInitializationMode`.
    EnterInitializationMode,
    /// `fmi2ExitInitializationMode`.
    ExitInitializationMode,
    /// `fmi2Terminate`.
    Terminate,
    /// `fmi2Reset`: back to Instantiated with the start values.
    Reset,
    /// `fmi2GetReal`.
    GetReal,
    /// `fmi2GetInteger`.
    GetInteger,
    /// `fmi2GetBoolean`.
    GetBoolean,
    /// `fmi2GetString`.
    GetString,
    /// `fmi2SetReal`.
    SetReal,
    /// `fmi2SetInteger`.
    SetInteger,
    /// `fmi2SetBoolean`.
    SetBoolean,
    /// `fmi2SetString`.
    SetString,
    /// `fmi2GetFMUstate`: refused in Error.
    GetFmuState,
    /// `fmi2SetFMUstate`.
    SetFmuState,
    /// `fmi2FreeFMUstate`.
    FreeFmuState,
    /// `fmi2SerializedFMUstateSize`.
    SerializedFmuStateSize,
    /// `fmi2SerializeFMUstate`.
    SerializeFmuState,
    /// `fmi2DeSerializeFMUstate`.
    DeSerializeFmuState,
    /// `fmi2GetDirectionalDerivative`: always refused (not provided).
    GetDirectionalDerivative,
    /// `fmi2SetRealInputDerivatives`: always refused (canInterpolateInputs false).
    SetRealInputDerivatives,
    /// `fmi2GetRealOutputDerivatives`: always refused (maxOutputDerivativeOrder 0).
    GetRealOutputDerivatives,
    /// `fmi2DoStep`: StepComplete, or StepFailed after a discard.
    DoStep,
    /// `fmi2CancelStep`: allowed in no state: no step is ever pending.
    CancelStep,
    /// `fmi2GetStatus`.
    GetStatus,
    /// `fmi2GetRealStatus`.
    GetRealStatus,
    /// `fmi2GetIntegerStatus`.
    GetIntegerStatus,
    /// `fmi2GetBooleanStatus`.
    GetBooleanStatus,
    /// `fmi2GetStringStatus`.
    GetStringStatus,
}

impl Function {
    /// All 34 functions.
    pub const ALL: [Function; 34] = [
        Function::GetTypesPlatform,
        Function::GetVersion,
        Function::SetDebugLogging,
        Function::Instantiate,
        Function::FreeInstance,
        Function::SetupExperiment,
        Function::EnterInitializationMode,
        Function::ExitInitializationMode,
        Function::Terminate,
        Function::Reset,
        Function::GetReal,
        Function::GetInteger,
        Function::GetBoolean,
        Function::GetString,
        Function::SetReal,
        Function::SetInteger,
        Function::SetBoolean,
        Function::SetString,
        Function::GetFmuState,
        Function::SetFmuState,
        Function::FreeFmuState,
        Function::SerializedFmuStateSize,
        Function::SerializeFmuState,
        Function::DeSerializeFmuState,
        Function::GetDirectionalDerivative,
        Function::SetRealInputDerivatives,
        Function::GetRealOutputDerivatives,
        Function::DoStep,
        Function::CancelStep,
        Function::GetStatus,
        Function::GetRealStatus,
        Function::GetIntegerStatus,
        Function::GetBooleanStatus,
        Function::GetStringStatus,
    ];

    /// The C name, e.g. `fmi2DoStep`.
    #[must_use]
    pub fn name(self) -> &'static str {
        match self {
            Function::GetTypesPlatform => "fmi2GetTypesPlatform",
            Function::GetVersion => "fmi2GetVersion",
            Function::SetDebugLogging => "fmi2SetDebugLogging",
            Function::Instantiate => "fmi2Instantiate",
            Function::FreeInstance => "fmi2FreeInstance",
            Function::SetupExperiment => "fmi2SetupExperiment",
            Function::EnterInitializationMode => "fmi2EnterInitializationMode",
            Function::ExitInitializationMode => "fmi2ExitInitializationMode",
            Function::Terminate => "fmi2Terminate",
            Function::Reset => "fmi2Reset",
            Function::GetReal => "fmi2GetReal",
            Function::GetInteger => "fmi2GetInteger",
            Function::GetBoolean => "fmi2GetBoolean",
            Function::GetString => "fmi2GetString",
            Function::SetReal => "fmi2SetReal",
            Function::SetInteger => "fmi2SetInteger",
            Function::SetBoolean => "fmi2SetBoolean",
            Function::SetString => "fmi2SetString",
            Function::GetFmuState => "fmi2GetFMUstate",
            Function::SetFmuState => "fmi2SetFMUstate",
            Function::FreeFmuState => "fmi2FreeFMUstate",
            Function::SerializedFmuStateSize => "fmi2SerializedFMUstateSize",
            Function::SerializeFmuState => "fmi2SerializeFMUstate",
            Function::DeSerializeFmuState => "fmi2DeSerializeFMUstate",
            Function::GetDirectionalDerivative => "fmi2GetDirectionalDerivative",
            Function::SetRealInputDerivatives => "fmi2SetRealInputDerivatives",
            Function::GetRealOutputDerivatives => "fmi2GetRealOutputDerivatives",
            Function::DoStep => "fmi2DoStep",
            Function::CancelStep => "fmi2CancelStep",
            Function::GetStatus => "fmi2GetStatus",
            Function::GetRealStatus => "fmi2GetRealStatus",
            Function::GetIntegerStatus => "fmi2GetIntegerStatus",
            Function::GetBooleanStatus => "fmi2GetBooleanStatus",
            Function::GetStringStatus => "fmi2GetStringStatus",
        }
    }

    /// The C name in the API an instance was made through: FMI 3.0 folds fmi2SetupExperiment
    /// into fmi3EnterInitializationMode and renames the typed accessors (`Real` -> `Float64`,
    /// `Integer` -> `Int32`) and the FMU-state functions. Functions FMI 3.0 does not have
    /// (the fmi2 status queries, fmi2CancelStep, fmi2GetTypesPlatform) keep their FMI 2.0 names.
    #[must_use]
    pub fn name_in(self, api: Api) -> &'static str {
        if api == Api::Fmi2 {
            return self.name();
        }
        match self {
            Function::SetDebugLogging => "fmi3SetDebugLogging",
            Function::GetVersion => "fmi3GetVersion",
            Function::Instantiate => "fmi3InstantiateCoSimulation",
            Function::FreeInstance => "fmi3FreeInstance",
            Function::SetupExperiment | Function::EnterInitializationMode => {
                "fmi3EnterInitializationMode"
            }
            Function::ExitInitializationMode => "fmi3ExitInitializationMode",
            Function::Terminate => "fmi3Terminate",
            Function::Reset => "fmi3Reset",
            Function::GetReal => "fmi3GetFloat64",
            Function::GetInteger => "fmi3GetInt32",
            Function::GetBoolean => "fmi3GetBoolean",
            Function::GetString => "fmi3GetString",
            Function::SetReal => "fmi3SetFloat64",
            Function::SetInteger => "fmi3SetInt32",
            Function::SetBoolean => "fmi3SetBoolean",
            Function::SetString => "fmi3SetString",
            Function::GetFmuState => "fmi3GetFMUState",
            Function::SetFmuState => "fmi3SetFMUState",
            Function::FreeFmuState => "fmi3FreeFMUState",
            Function::SerializedFmuStateSize => "fmi3SerializedFMUStateSize",
            Function::SerializeFmuState => "fmi3SerializeFMUState",
            Function::DeSerializeFmuState => "fmi3DeserializeFMUState",
            Function::GetDirectionalDerivative => "fmi3GetDirectionalDerivative",
            Function::GetRealOutputDerivatives => "fmi3GetOutputDerivatives",
            Function::DoStep => "fmi3DoStep",
            other => other.name(),
        }
    }

    /// Bit mask of the instance states this function may be called in. `GetTypesPlatform`,
    /// `GetVersion` and `Instantiate` need no instance; their mask covers every instance state.
    #[must_use]
    pub const fn mask(self) -> u8 {
        match self {
            Function::GetTypesPlatform | Function::GetVersion | Function::Instantiate => {
                I | INIT | SC | SF | T | E | FA
            }
            Function::FreeInstance => I | INIT | SC | SF | T | E | FA,
            Function::SetDebugLogging | Function::Reset => I | INIT | SC | SF | T | E,
            Function::SetupExperiment | Function::EnterInitializationMode => I,
            Function::ExitInitializationMode => INIT,
            Function::Terminate => SC | SF,
            Function::GetReal
            | Function::GetInteger
            | Function::GetBoolean
            | Function::GetString
            | Function::GetDirectionalDerivative => INIT | SC | SF | T | E,
            Function::SetReal
            | Function::SetInteger
            | Function::SetBoolean
            | Function::SetString
            | Function::SetRealInputDerivatives => I | INIT | SC,
            Function::GetFmuState => I | INIT | SC | SF | T,
            Function::SetFmuState
            | Function::FreeFmuState
            | Function::SerializedFmuStateSize
            | Function::SerializeFmuState
            | Function::DeSerializeFmuState => I | INIT | SC | SF | T | E,
            Function::GetRealOutputDerivatives => SC | SF | T | E,
            Function::DoStep => SC,
            // The layer never returns fmi2Pending: there is never a step in progress to cancel.
            Function::CancelStep => 0,
            Function::GetStatus
            | Function::GetRealStatus
            | Function::GetIntegerStatus
            | Function::GetBooleanStatus
            | Function::GetStringStatus => SC | SF | T | E,
        }
    }

    /// Whether this function may be called in `state`.
    #[must_use]
    pub const fn allows(self, state: State) -> bool {
        self.mask() & state.bit() != 0
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_are_unique_and_there_are_34() {
        let mut names: Vec<_> = Function::ALL.iter().map(|f| f.name()).collect();
        names.sort_unstable();
        names.dedup();
        assert_eq!(names.len(), 34);
    }

    #[test]
    fn state_codes_round_trip() {
        for s in State::ALL {
            assert_eq!(State::from_code(s.code()), Some(s));
        }
        assert_eq!(State::from_code(200), None);
    }
}
