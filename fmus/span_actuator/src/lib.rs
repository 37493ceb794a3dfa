//! SpanActuator FMU: a thin adapter from the FMI variables to the `actuator` crate.
//!
//! Variables, value references and the GUID come from `modelDescription/SpanActuator.toml`
//! (generated into `model_description.rs` by `build.rs`).

mod state;

use actuator::{Actuator, ActuatorError, Limits, Profile, Shape, StepReport};
use fmi2::{InstanceContext, Logger, Model, ModelError, StepOutcome, Variable};

include!(concat!(env!("OUT_DIR"), "/model_description.rs"));

/// Parameter and input values as the master set them (validated individually as finite).
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Settings {
    pub initial_radius_m: f64,
    pub target_radius_m: f64,
    pub start_time_s: f64,
    pub duration_s: f64,
    pub shape: i32,
    pub rate_limit_m_per_s: f64,
    pub min_radius_m: f64,
    pub max_radius_m: f64,
    pub use_external: bool,
    pub command_radius_m: f64,
}

impl Settings {
    fn from_start_values() -> Self {
        Self {
            initial_radius_m: start::PROFILE_INITIAL_RADIUS,
            target_radius_m: start::PROFILE_TARGET_RADIUS,
            start_time_s: start::PROFILE_START_TIME,
            duration_s: start::PROFILE_DURATION,
            shape: start::PROFILE_SHAPE,
            rate_limit_m_per_s: start::LIMITS_RATE,
            min_radius_m: start::LIMITS_MIN_RADIUS,
            max_radius_m: start::LIMITS_MAX_RADIUS,
            use_external: start::COMMAND_USE_EXTERNAL,
            command_radius_m: start::COMMAND_RADIUS,
        }
    }

    fn profile(&self) -> Result<Profile, ActuatorError> {
        Profile::new(
            self.initial_radius_m,
            self.target_radius_m,
            self.start_time_s,
            self.duration_s,
            Shape::try_from(self.shape)?,
        )
    }

    fn limits(&self) -> Result<Limits, ActuatorError> {
        Limits::new(
            self.rate_limit_m_per_s,
            self.min_radius_m,
            self.max_radius_m,
        )
    }
}

/// The running mechanism, built at the end of initialisation.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Running {
    pub profile: Profile,
    pub limits: Limits,
    pub actuator: Actuator,
}

/// One FMU instance.
#[derive(Debug)]
pub struct SpanActuator {
    settings: Settings,
    /// Experiment start time (fmi2SetupExperiment); the initial outputs are its values.
    experiment_start_s: f64,
    /// `None` until fmi2ExitInitializationMode.
    running: Option<Running>,
}

impl SpanActuator {
    /// The command (profile or external) and its rate at time `t_s`.
    fn command_at(&self, profile: &Profile, t_s: f64) -> (f64, f64) {
        if self.settings.use_external {
            (self.settings.command_radius_m, 0.0)
        } else {
            (profile.radius_m(t_s), profile.rate_m_per_s(t_s))
        }
    }

    /// The state at the experiment start from the current parameters and input (what the
    /// outputs show in initialisation mode, and where stepping begins).
    fn initial_state(&self) -> Result<(Running, StepReport), ActuatorError> {
        let profile = self.settings.profile()?;
        let limits = self.settings.limits()?;
        let (command_m, rate) = self.command_at(&profile, self.experiment_start_s);
        let (actuator, report) = Actuator::new(command_m, rate, &limits)?;
        Ok((
            Running {
                profile,
                limits,
                actuator,
            },
            report,
        ))
    }

    fn current(&self) -> Result<Running, ModelError> {
        match self.running {
            Some(r) => Ok(r),
            None => self
                .initial_state()
                .map(|(r, _)| r)
                .map_err(ModelError::error),
        }
    }
}

fn log_report(report: StepReport, r: &Running, t_s: f64, log: &Logger) {
    if report.clamp_began {
        log.warning(&format!(
            "t = {t_s} s: radius command {} m outside the position limits, clamped",
            r.actuator.command_m()
        ));
    }
    if report.rate_limit_began {
        log.event(&format!(
            "t = {t_s} s: rate limit {} m/s reached",
            r.limits.rate_m_per_s()
        ));
    }
    if report.rate_limit_ended {
        log.event(&format!("t = {t_s} s: rate limit released"));
    }
}

impl Model for SpanActuator {
    const MODEL_IDENTIFIER: &'static str = MODEL_IDENTIFIER;
    const GUID: &'static str = GUID;
    const VARIABLES: &'static [Variable] = VARIABLES;

    fn instantiate(_ctx: &InstanceContext, _log: &Logger) -> Result<Self, ModelError> {
        Ok(Self {
            settings: Settings::from_start_values(),
            experiment_start_s: 0.0,
            running: None,
        })
    }

    fn get_real(&self, vr: u32) -> Result<f64, ModelError> {
        if let Some(x) = self.real_field(vr) {
            return Ok(x);
        }
        let a = self.current()?.actuator;
        Ok(match vr {
            vr::ROTOR_RADIUS => a.radius_m(),
            vr::ROTOR_RADIUS_RATE => a.rate_m_per_s(),
            vr::PROFILE_COMMANDED_RADIUS => a.command_m(),
            other => return Err(format!("no Real variable with value reference {other}").into()),
        })
    }

    fn set_real(&mut self, vr: u32, value: f64, _log: &Logger) -> Result<(), ModelError> {
        let value = ModelError::finite(name_of(vr), value)?;
        if vr == vr::LIMITS_RATE {
            // Tunable: while running, the new limit applies from the next step on.
            let s = &self.settings;
            if let Some(r) = &mut self.running {
                r.limits = Limits::new(value, s.min_radius_m, s.max_radius_m)
                    .map_err(ModelError::error)?;
            }
        }
        self.write_real(vr, value)
    }

    fn get_integer(&self, vr: u32) -> Result<i32, ModelError> {
        self.integer_field(vr)
            .ok_or_else(|| format!("no Integer variable with value reference {vr}").into())
    }

    fn set_integer(&mut self, vr: u32, value: i32, _log: &Logger) -> Result<(), ModelError> {
        if vr == vr::PROFILE_SHAPE {
            Shape::try_from(value).map_err(ModelError::error)?;
        }
        self.write_integer(vr, value)
    }

    fn get_boolean(&self, vr: u32) -> Result<bool, ModelError> {
        self.boolean_field(vr)
            .ok_or_else(|| format!("no Boolean variable with value reference {vr}").into())
    }

    fn set_boolean(&mut self, vr: u32, value: bool, _log: &Logger) -> Result<(), ModelError> {
        self.write_boolean(vr, value)
    }

    fn setup_experiment(
        &mut self,
        start_time: f64,
        _stop_time: Option<f64>,
        _log: &Logger,
    ) -> Result<(), ModelError> {
        self.experiment_start_s = ModelError::finite("start time", start_time)?;
        Ok(())
    }

    fn exit_initialization(&mut self, log: &Logger) -> Result<(), ModelError> {
        let (running, report) = self.initial_state().map_err(ModelError::error)?;
        log_report(report, &running, self.experiment_start_s, log);
        log.debug(&format!(
            "initialised: radius {} m at t = {} s",
            running.actuator.radius_m(),
            self.experiment_start_s
        ));
        self.running = Some(running);
        Ok(())
    }

    fn do_step(&mut self, t: f64, h: f64, log: &Logger) -> StepOutcome {
        let Some(mut r) = self.running else {
            return StepOutcome::Error("fmi2DoStep before initialisation".into());
        };
        let t_end = t + h;
        let (command_m, command_rate) = if self.settings.use_external {
            // The external command's rate is its mean over the step (only samples are known).
            let c = self.settings.command_radius_m;
            (c, (c - r.actuator.command_m()) / h)
        } else {
            self.command_at(&r.profile, t_end)
        };
        match r.actuator.step(command_m, command_rate, h, &r.limits) {
            Ok(report) => {
                log_report(report, &r, t_end, log);
                self.running = Some(r);
                StepOutcome::Complete
            }
            Err(e) => StepOutcome::Error(e.to_string()),
        }
    }

    fn save_state(&self) -> Vec<u8> {
        state::encode(
            &self.settings,
            self.experiment_start_s,
            self.running.as_ref(),
        )
    }

    fn restore_state(&mut self, bytes: &[u8]) -> Result<(), ModelError> {
        (self.settings, self.experiment_start_s, self.running) =
            state::decode(bytes).map_err(ModelError::error)?;
        Ok(())
    }
}

field_accessors!(SpanActuator);
fmi2::export_fmu!(SpanActuator);
