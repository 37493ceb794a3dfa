//! One FMU instance: the model, the state machine, time, and the master's callbacks.
//!
//! Everything here is safe Rust on slices; `ffi` turns the C arguments into them.

use crate::logging::{LogCategory, Logger};
use crate::model::{InstanceContext, Model, ModelError, StepOutcome};
use crate::snapshot::{self, LayerState};
use crate::state::{Api, Function, State};
use crate::types::fmi2Status;
use crate::variables::{Causality, Initial, VarType, Variability, Variable, VariableIndex};
use std::ffi::CString;

/// An FMU instance; `fmi2Component` is a `Box<Instance<M>>`.
pub struct Instance<M: Model> {
    pub(crate) model: M,
    pub(crate) state: State,
    /// The communication point the next fmi2DoStep must start from.
    pub(crate) time: f64,
    pub(crate) start_time: f64,
    pub(crate) last_successful_time: f64,
    /// The model asked the master to stop (fmi2GetBooleanStatus(fmi2Terminated)).
    pub(crate) terminated: bool,
    pub(crate) ctx: InstanceContext,
    pub(crate) guid: String,
    pub(crate) resource_location: Option<String>,
    pub(crate) logger: Logger,
    /// The C API the instance was made through (names in log messages, FMI 3.0's `time`).
    pub(crate) api: Api,
    pub(crate) variables: VariableIndex,
    /// Backing store of the pointers fmi2GetString returns: valid until the next call.
    pub(crate) strings: Vec<CString>,
}

/// Two reals are the same communication point if they differ by no more than this: drifting sums
/// such as 0.1 + 0.2 are off by a few ulps, a real gap by far more.
#[must_use]
pub fn same_time(a: f64, b: f64) -> bool {
    let scale = a.abs().max(b.abs());
    (a - b).abs() <= 1e-9 * scale.max(1.0) + 4.0 * f64::EPSILON * scale
}

impl<M: Model> Instance<M> {
    pub(crate) fn new(
        model: M,
        ctx: InstanceContext,
        guid: String,
        resource_location: Option<String>,
        api: Api,
        logger: Logger,
        variables: VariableIndex,
    ) -> Self {
        Instance {
            model,
            state: State::Instantiated,
            time: 0.0,
            start_time: 0.0,
            last_successful_time: 0.0,
            terminated: false,
            ctx,
            guid,
            resource_location,
            api,
            logger,
            variables,
            strings: Vec::new(),
        }
    }

    /// The current state of the state machine.
    #[must_use]
    pub fn state(&self) -> State {
        self.state
    }

    /// The model (for tests and benches that inspect it).
    #[must_use]
    pub fn model(&self) -> &M {
        &self.model
    }

    /// The context the model was instantiated with.
    #[must_use]
    pub fn context(&self) -> &InstanceContext {
        &self.ctx
    }

    /// The GUID given to fmi2Instantiate.
    #[must_use]
    pub fn guid(&self) -> &str {
        &self.guid
    }

    /// The resource location given to fmi2Instantiate, as given.
    #[must_use]
    pub fn resource_location(&self) -> Option<&str> {
        self.resource_location.as_deref()
    }

    /// Log `message` for `f` as an error and return fmi2Error; the state is unchanged: the layer
    /// refused before touching the model.
    /// The function's C name in the API this instance was made through.
    pub(crate) fn fname(&self, f: Function) -> &'static str {
        f.name_in(self.api)
    }

    pub(crate) fn refuse(&self, f: Function, message: &str) -> fmi2Status {
        self.logger.error(&format!("{}: {message}", self.fname(f)));
        fmi2Status::Error
    }

    /// Log a model's refusal and map it to its status; an error moves the instance to Error.
    pub(crate) fn model_error(&mut self, f: Function, e: ModelError) -> fmi2Status {
        match e {
            ModelError::Warning(m) => {
                self.logger.warning(&format!("{}: {m}", self.fname(f)));
                fmi2Status::Warning
            }
            ModelError::Discard(m) => {
                self.logger.warning(&format!("{}: {m}", self.fname(f)));
                fmi2Status::Discard
            }
            ModelError::Error(m) => {
                self.state = State::Error;
                self.logger.error(&format!(
                    "{}: {m} (the instance is now in the Error state)",
                    self.fname(f)
                ));
                fmi2Status::Error
            }
        }
    }

    fn unit_result(&mut self, f: Function, r: Result<(), ModelError>) -> fmi2Status {
        match r {
            Ok(()) => fmi2Status::Ok,
            Err(e) => self.model_error(f, e),
        }
    }

    pub(crate) fn set_debug_logging(
        &mut self,
        logging_on: bool,
        categories: Option<&[&str]>,
    ) -> fmi2Status {
        let f = Function::SetDebugLogging;
        match categories {
            None => self.logger.set_all(logging_on),
            Some(names) => {
                let mut parsed = Vec::with_capacity(names.len());
                for name in names {
                    match LogCategory::from_name(name) {
                        Some(c) => parsed.push(c),
                        None => {
                            let known: Vec<_> = LogCategory::ALL.iter().map(|c| c.name()).collect();
                            return self.refuse(
                                f,
                                &format!(
                                    "unknown log category '{name}' (known: {})",
                                    known.join(", ")
                                ),
                            );
                        }
                    }
                }
                // FMI 2.0, 2.1.5: with loggingOn and nCategories > 0 "only debug messages
                // according to the categories argument shall be output": the list replaces the
                // enabled set. With loggingOn false the listed categories are switched off.
                if logging_on {
                    self.logger.set_all(false);
                }
                for c in parsed {
                    self.logger.set_enabled(c, logging_on);
                }
            }
        }
        fmi2Status::Ok
    }

    pub(crate) fn setup_experiment(
        &mut self,
        start_time: f64,
        stop_time: Option<f64>,
    ) -> fmi2Status {
        let f = Function::SetupExperiment;
        if !start_time.is_finite() {
            return self.refuse(f, &format!("start time {start_time} is not finite"));
        }
        if let Some(stop) = stop_time {
            if !(stop.is_finite() && stop >= start_time) {
                return self.refuse(
                    f,
                    &format!("stop time {stop} is not a finite time >= start time {start_time}"),
                );
            }
        }
        let r = self
            .model
            .setup_experiment(start_time, stop_time, &self.logger);
        let status = self.unit_result(f, r);
        if status <= fmi2Status::Warning {
            self.start_time = start_time;
            self.time = start_time;
            self.last_successful_time = start_time;
        }
        status
    }

    pub(crate) fn enter_initialization_mode(&mut self) -> fmi2Status {
        let r = self.model.enter_initialization(&self.logger);
        let status = self.unit_result(Function::EnterInitializationMode, r);
        if status <= fmi2Status::Warning {
            self.state = State::InitializationMode;
        }
        status
    }

    pub(crate) fn exit_initialization_mode(&mut self) -> fmi2Status {
        let r = self.model.exit_initialization(&self.logger);
        let status = self.unit_result(Function::ExitInitializationMode, r);
        if status <= fmi2Status::Warning {
            self.state = State::StepComplete;
            self.last_successful_time = self.time;
        }
        status
    }

    pub(crate) fn terminate(&mut self) -> fmi2Status {
        let r = self.model.terminate(&self.logger);
        let status = self.unit_result(Function::Terminate, r);
        if status <= fmi2Status::Warning {
            self.state = State::Terminated;
        }
        status
    }

    /// Rebuild the model from its start values. If that fails the instance is unusable (Fatal).
    pub(crate) fn reset(&mut self) -> fmi2Status {
        let f = Function::Reset;
        let built = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
            M::instantiate(&self.ctx, &self.logger)
        }));
        let reason = match built {
            Ok(Ok(model)) => {
                self.model = model;
                self.state = State::Instantiated;
                self.time = 0.0;
                self.start_time = 0.0;
                self.last_successful_time = 0.0;
                self.terminated = false;
                return fmi2Status::Ok;
            }
            Ok(Err(e)) => e.message().to_owned(),
            Err(payload) => format!("panic: {}", panic_text(payload.as_ref())),
        };
        self.state = State::Fatal;
        self.logger.error(&format!(
            "{}: the model could not be rebuilt ({reason}); the instance is in the Fatal state, \
             only {} is allowed",
            self.fname(f),
            self.fname(Function::FreeInstance)
        ));
        fmi2Status::Fatal
    }

    /// The variable of type `ty` with value reference `vr`, or a refusal naming it.
    fn lookup(&self, f: Function, ty: VarType, vr: u32) -> Result<&'static Variable, fmi2Status> {
        self.variables.get(ty, vr).ok_or_else(|| {
            let others: Vec<String> = M::VARIABLES
                .iter()
                .filter(|v| v.vr == vr)
                .map(|v| format!("'{}' is {}", v.name, self.api.type_name(v.ty)))
                .collect();
            let hint = if others.is_empty() {
                String::new()
            } else {
                format!(" (with that value reference: {})", others.join(", "))
            };
            self.refuse(
                f,
                &format!(
                    "no {} variable has value reference {vr}{hint}",
                    self.api.type_name(ty)
                ),
            )
        })
    }

    /// Check every value reference before touching the model, so that a refusal changes nothing.
    /// FMI 3.0's independent variable `time`, which the layer (not the model) answers: the
    /// checks let it through, and fmi3GetFloat64's getter returns the instance's time for it.
    fn is_time(&self, ty: VarType, vr: u32) -> bool {
        self.api == Api::Fmi3 && ty == VarType::Real && vr == crate::fmi3::TIME_VALUE_REFERENCE
    }

    fn check_reads(&self, f: Function, ty: VarType, vrs: &[u32]) -> Result<(), fmi2Status> {
        for &vr in vrs {
            if self.is_time(ty, vr) {
                continue;
            }
            self.lookup(f, ty, vr)?;
        }
        Ok(())
    }

    fn check_writes(&self, f: Function, ty: VarType, vrs: &[u32]) -> Result<(), fmi2Status> {
        for &vr in vrs {
            if self.is_time(ty, vr) {
                return Err(self.refuse(
                    f,
                    &format!("'time' (value reference {vr}) is the independent variable: it is never set"),
                ));
            }
            let var = self.lookup(f, ty, vr)?;
            if let Err(why) = check_write(var, self.state) {
                return Err(self.refuse(
                    f,
                    &format!("'{}' (value reference {vr}) {}", var.name, why.explain(var)),
                ));
            }
        }
        Ok(())
    }

    /// Read `vrs` into `out` with `get`; the worst status wins.
    pub(crate) fn get_values<T>(
        &mut self,
        f: Function,
        ty: VarType,
        vrs: &[u32],
        out: &mut [T],
        get: impl Fn(&M, u32) -> Result<T, ModelError>,
    ) -> fmi2Status {
        if let Err(s) = self.check_reads(f, ty, vrs) {
            return s;
        }
        let mut worst = fmi2Status::Ok;
        for (&vr, slot) in vrs.iter().zip(out.iter_mut()) {
            match get(&self.model, vr) {
                Ok(v) => *slot = v,
                Err(e) => {
                    let s = self.model_error(f, e);
                    worst = worst.max(s);
                    if s > fmi2Status::Warning {
                        return worst;
                    }
                }
            }
        }
        worst
    }

    /// fmi2GetString: the returned pointers are into `self.strings`, valid until the next call.
    pub(crate) fn get_strings(
        &mut self,
        vrs: &[u32],
        out: &mut [*const std::ffi::c_char],
    ) -> fmi2Status {
        let f = Function::GetString;
        if let Err(s) = self.check_reads(f, VarType::String, vrs) {
            return s;
        }
        self.strings.clear();
        let mut worst = fmi2Status::Ok;
        for &vr in vrs {
            match self.model.get_string(vr) {
                Ok(v) => self.strings.push(crate::logging::to_c_string(&v)),
                Err(e) => {
                    let s = self.model_error(f, e);
                    worst = worst.max(s);
                    if s > fmi2Status::Warning {
                        return worst;
                    }
                    self.strings.push(CString::default());
                }
            }
        }
        for (slot, s) in out.iter_mut().zip(&self.strings) {
            *slot = s.as_ptr();
        }
        worst
    }

    /// Write `values` to `vrs` with `set`, after checking every write is allowed.
    pub(crate) fn set_values<T: Copy>(
        &mut self,
        f: Function,
        ty: VarType,
        vrs: &[u32],
        values: &[T],
        set: impl Fn(&mut M, u32, T, &Logger) -> Result<(), ModelError>,
    ) -> fmi2Status {
        if let Err(s) = self.check_writes(f, ty, vrs) {
            return s;
        }
        let mut worst = fmi2Status::Ok;
        for (&vr, &v) in vrs.iter().zip(values) {
            if let Err(e) = set(&mut self.model, vr, v, &self.logger) {
                let s = self.model_error(f, e);
                worst = worst.max(s);
                if s > fmi2Status::Warning {
                    return worst;
                }
            }
        }
        worst
    }

    pub(crate) fn do_step(&mut self, t: f64, h: f64) -> fmi2Status {
        let f = Function::DoStep;
        if !(h.is_finite() && h > 0.0) {
            return self.refuse(
                f,
                &format!("communication step size {h} must be finite and > 0"),
            );
        }
        if !t.is_finite() || !same_time(t, self.time) {
            return self.refuse(
                f,
                &format!(
                    "communication point {t} is not the FMU's current time {} (difference {:e})",
                    self.time,
                    t - self.time
                ),
            );
        }
        match self.model.do_step(t, h, &self.logger) {
            StepOutcome::Complete => {
                self.time = t + h;
                self.last_successful_time = self.time;
                fmi2Status::Ok
            }
            StepOutcome::Discard {
                last_successful_time,
                reason,
                terminate,
            } => {
                let tol = 1e-9 * t.abs().max(1.0);
                if !(last_successful_time.is_finite()
                    && last_successful_time >= t - tol
                    && last_successful_time <= t + h + tol)
                {
                    return self.model_error(
                        f,
                        ModelError::Error(format!(
                            "the model stopped at {last_successful_time}, outside the step \
                             [{t}, {}] ({reason})",
                            t + h
                        )),
                    );
                }
                self.time = last_successful_time;
                self.last_successful_time = last_successful_time;
                self.terminated = terminate;
                self.state = State::StepFailed;
                self.logger.warning(&format!(
                    "{}: step from {t} by {h} stopped at {last_successful_time}: {reason}{}",
                    self.fname(f),
                    if terminate {
                        " (the model asks to terminate)"
                    } else {
                        ""
                    }
                ));
                fmi2Status::Discard
            }
            StepOutcome::Error(m) => self.model_error(f, ModelError::Error(m)),
        }
    }

    /// The layer's part of the state, for fmi2GetFMUstate.
    pub(crate) fn layer_state(&self) -> LayerState {
        LayerState {
            state: self.state,
            terminated: self.terminated,
            time: self.time,
            start_time: self.start_time,
            last_successful_time: self.last_successful_time,
        }
    }

    /// Write the complete byte image of this instance into `out` (cleared first).
    pub(crate) fn save_image(&self, out: &mut Vec<u8>) {
        out.clear();
        let payload = self.model.save_state();
        snapshot::encode(
            M::MODEL_IDENTIFIER,
            M::GUID,
            &self.layer_state(),
            &payload,
            out,
        );
    }

    /// Restore from an image (fmi2SetFMUstate).
    pub(crate) fn restore_image(&mut self, image: &[u8]) -> fmi2Status {
        let f = Function::SetFmuState;
        let (layer, payload) = match snapshot::decode(image, M::MODEL_IDENTIFIER, M::GUID) {
            Ok(x) => x,
            Err(e) => return self.refuse(f, &e.to_string()),
        };
        if let Err(e) = self.model.restore_state(payload) {
            // The model may be half restored: nothing it holds can be trusted any more.
            let m = e.message().to_owned();
            return self.model_error(
                f,
                ModelError::Error(format!("the model refused the state: {m}")),
            );
        }
        self.state = layer.state;
        self.terminated = layer.terminated;
        self.time = layer.time;
        self.start_time = layer.start_time;
        self.last_successful_time = layer.last_successful_time;
        fmi2Status::Ok
    }
}

/// Why the standard forbids a write (FMI 2.0.4 section 4.2.4, the table of fmi2SetXXX).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum WriteRefusal {
    /// The variable is the independent variable (time).
    Independent,
    /// Outputs are computed by the model (an `approx` one takes a guess before initialisation).
    Output,
    /// Calculated parameters are computed during initialisation (an `approx` one takes a guess
    /// before it).
    CalculatedParameter,
    /// Constants never change.
    Constant,
    /// Settable in some state, not in this one (e.g. a fixed parameter after initialisation).
    NotInState(State),
}

impl WriteRefusal {
    /// The reason, as a phrase following the variable's name.
    #[must_use]
    pub fn explain(self, var: &Variable) -> String {
        let kind = describe(var);
        match self {
            WriteRefusal::Independent => format!("is {kind}: it is never set"),
            WriteRefusal::Output => format!("is {kind}: outputs cannot be set"),
            WriteRefusal::CalculatedParameter => {
                format!("is {kind}: calculated parameters cannot be set")
            }
            WriteRefusal::Constant => format!("is {kind}: constants cannot be set"),
            WriteRefusal::NotInState(s) => {
                format!("is {kind}: it cannot be set in state {}", s.name())
            }
        }
    }
}

/// Whether the standard lets a master write `var` in `state`. Allocates nothing: it runs on
/// every fmi2SetXXX.
///
/// # Errors
/// The [`WriteRefusal`] when the write is forbidden.
pub fn check_write(var: &Variable, state: State) -> Result<(), WriteRefusal> {
    // Approx outputs and calculated parameters may take an iteration guess before initialisation.
    let guess = state == State::Instantiated && var.initial == Initial::Approx;
    match var.causality {
        Causality::Independent => return Err(WriteRefusal::Independent),
        Causality::Output if !guess => return Err(WriteRefusal::Output),
        Causality::CalculatedParameter if !guess => return Err(WriteRefusal::CalculatedParameter),
        _ => {}
    }
    if var.variability == Variability::Constant {
        return Err(WriteRefusal::Constant);
    }
    let allowed = match state {
        // Before initialisation: start values (exact) and iteration guesses (approx).
        State::Instantiated => matches!(var.initial, Initial::Exact | Initial::Approx),
        State::InitializationMode => {
            var.initial == Initial::Exact || var.causality == Causality::Input
        }
        State::StepComplete => {
            var.causality == Causality::Input
                || (var.causality == Causality::Parameter
                    && var.variability == Variability::Tunable)
        }
        _ => false,
    };
    if allowed {
        Ok(())
    } else {
        Err(WriteRefusal::NotInState(state))
    }
}

fn describe(var: &Variable) -> String {
    let variability = match var.variability {
        Variability::Constant => "constant",
        Variability::Fixed => "fixed",
        Variability::Tunable => "tunable",
        Variability::Discrete => "discrete",
        Variability::Continuous => "continuous",
    };
    let causality = match var.causality {
        Causality::Parameter => "parameter",
        Causality::CalculatedParameter => "calculated parameter",
        Causality::Input => "input",
        Causality::Output => "output",
        Causality::Local => "local variable",
        Causality::Independent => "independent variable",
    };
    let initial = match var.initial {
        Initial::Exact => "exact",
        Initial::Approx => "approx",
        Initial::Calculated => "calculated",
    };
    let article = if variability.starts_with(['a', 'e', 'i', 'o', 'u']) {
        "an"
    } else {
        "a"
    };
    format!("{article} {variability} {causality} (initial {initial})")
}

/// The message of a caught panic.
pub(crate) fn panic_text(payload: &(dyn std::any::Any + Send)) -> String {
    if let Some(s) = payload.downcast_ref::<&str>() {
        (*s).to_owned()
    } else if let Some(s) = payload.downcast_ref::<String>() {
        s.clone()
    } else {
        "unknown panic payload".to_owned()
    }
}
