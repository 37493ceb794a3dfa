//! DynamicInversionFCS FMU: a thin adapter from the FMI variables to the `fcs` crate.
//!
//! Variables, value references and the GUID come from `modelDescription/DynamicInversionFCS.toml`
//! (generated into `model_description.rs` by `build.rs`). The controller is a discrete-time law:
//! fmi2DoStep(t, h) computes the sticks from the inputs at `t` (the outputs then hold them), and
//! advances the filters and integrators to `t + h`; the outputs have no direct feed-through.
//! The inversion model is read at fmi2ExitInitializationMode, chosen by `model.inversion`: the
//! schedule over airspeed and radius (default), the study's fixed 40 kt or hover model (all in
//! `resources/`), or the fixed model in `model.file`.

mod state;
mod variables;

use std::path::{Path, PathBuf};

use fcs::{
    Controller, FcsError, HealthCode, HeaveCompensator, Inputs, InversionModel, ModelSchedule,
    ModelSource, Output,
};
use fmi2::{InstanceContext, Logger, Model, ModelError, StepOutcome, Variable};

include!(concat!(env!("OUT_DIR"), "/model_description.rs"));

/// The schedule over airspeed and radius, below `resources/`.
pub const SCHEDULE_FILE: &str = "inversion_schedule.json";
/// The study's fixed models, below `resources/`.
pub const STUDY_40KT_FILE: &str = "inversion_40kt.json";
pub const STUDY_HOVER_FILE: &str = "inversion_hover.json";

/// The inversion model a run uses: the Integer parameter `model.inversion`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ModelChoice {
    Scheduled = 1,
    Study40kt = 2,
    StudyHover = 3,
    File = 4,
}

impl TryFrom<i32> for ModelChoice {
    type Error = ModelError;
    fn try_from(v: i32) -> Result<Self, ModelError> {
        Ok(match v {
            1 => Self::Scheduled,
            2 => Self::Study40kt,
            3 => Self::StudyHover,
            4 => Self::File,
            other => {
                return Err(ModelError::Error(format!(
                    "model.inversion = {other} unknown (1 = scheduled, 2 = study 40 kt, 3 = study hover, 4 = model.file)"
                )))
            }
        })
    }
}

use fcs::health::STICK_NAMES;

/// Parameter values as the master set them.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct Settings {
    pub gains: fcs::Gains,
    pub options: fcs::Options,
    pub heave_compensator: i32,
    pub model_inversion: i32,
    pub model_file: String,
}

/// The running controller, built at the end of initialisation.
#[derive(Debug, Clone)]
pub(crate) struct Running {
    pub controller: Controller,
    /// The model (or schedule) file's text (kept so that a saved FMU state is self-contained).
    pub model_json: String,
    /// The outputs held since the last step.
    pub output: Output,
}

/// One FMU instance.
#[derive(Debug)]
pub struct DynamicInversionFcs {
    settings: Settings,
    inputs: Inputs,
    /// Which of [`TRIM_STATE_INPUTS`] the master has set.
    trim_state_given: [bool; 9],
    resource_dir: Option<PathBuf>,
    running: Option<Running>,
}

/// Options with the structural choices resolved from the parameters.
pub(crate) fn options_of(s: &Settings) -> Result<fcs::Options, ModelError> {
    let heave = HeaveCompensator::try_from(s.heave_compensator).map_err(ModelError::error)?;
    Ok(fcs::Options { heave, ..s.options })
}

/// Builds the controller from a model (or schedule) file's text, as `model.inversion` says.
pub(crate) fn build_controller(s: &Settings, json: &str) -> Result<Controller, FcsError> {
    let source: ModelSource = if s.model_inversion == ModelChoice::Scheduled as i32 {
        ModelSchedule::from_json(json)?.into()
    } else {
        InversionModel::from_json(json)?.into()
    };
    let heave = HeaveCompensator::try_from(s.heave_compensator)?;
    Controller::new(source, s.gains, fcs::Options { heave, ..s.options })
}

/// The trim-state inputs, in table order.
pub const TRIM_STATE_INPUTS: [u32; 9] = [
    vr::TRIM_BODY_U,
    vr::TRIM_BODY_V,
    vr::TRIM_BODY_W,
    vr::TRIM_BODY_P,
    vr::TRIM_BODY_Q,
    vr::TRIM_BODY_R,
    vr::TRIM_PHI,
    vr::TRIM_THETA,
    vr::TRIM_ROTOR_RADIUS,
];

/// The operating point of a scheduled inversion: the vehicle's trim outputs when they are
/// connected (all of them set), otherwise the measurements at initialisation (the vehicle starts
/// trimmed), with a warning. Some but not all of them set is an error naming the missing ones.
fn settle_trim_state(
    inputs: &mut Inputs,
    given: &[bool; 9],
    log: &Logger,
) -> Result<(), ModelError> {
    let n_given = given.iter().filter(|&&g| g).count();
    if n_given == given.len() {
        let r = inputs.trim_state.radius_m;
        if r > 0.0 {
            return Ok(());
        }
        return Err(ModelError::Error(format!(
            "trim.rotor.radius = {r} m is not a rotor radius"
        )));
    }
    if n_given > 0 {
        let missing: Vec<&str> = TRIM_STATE_INPUTS
            .iter()
            .zip(given)
            .filter(|(_, &g)| !g)
            .map(|(&r, _)| VARIABLES.iter().find(|v| v.vr == r).map_or("?", |v| v.name))
            .collect();
        return Err(ModelError::Error(format!(
            "model.inversion = 1 (scheduled) takes its operating point from the vehicle's trim outputs, but {} not connected",
            missing.join(", ")
        )));
    }
    let m = &inputs.measurements;
    inputs.trim_state = fcs::TrimState {
        u_m_per_s: m.u_m_per_s,
        v_m_per_s: m.v_m_per_s,
        w_m_per_s: m.w_m_per_s,
        p_rad_per_s: m.p_rad_per_s,
        q_rad_per_s: m.q_rad_per_s,
        r_rad_per_s: m.r_rad_per_s,
        phi_rad: m.phi_rad,
        theta_rad: m.theta_rad,
        radius_m: m.radius_m,
    };
    // An event, not a warning: flying about the state it starts in is a supported use (a master
    // that connects only the feedback), and a normal run logs no warnings.
    log.event(
        "trim.body.*, trim.phi, trim.theta, trim.rotor.radius not connected: the scheduled inversion takes its operating point from the measurements at initialisation (connect the vehicle's trim outputs to use its trim)",
    );
    Ok(())
}

impl DynamicInversionFcs {
    /// Where the model file is: the shipped resource of `model.inversion` 1-3; for 4,
    /// `model.file` as given when absolute or when it exists relative to the resources folder,
    /// otherwise relative to the working directory.
    fn model_path(&self) -> Result<PathBuf, ModelError> {
        let shipped = match ModelChoice::try_from(self.settings.model_inversion)? {
            ModelChoice::Scheduled => Some(SCHEDULE_FILE),
            ModelChoice::Study40kt => Some(STUDY_40KT_FILE),
            ModelChoice::StudyHover => Some(STUDY_HOVER_FILE),
            ModelChoice::File => None,
        };
        if let Some(name) = shipped {
            return match &self.resource_dir {
                Some(dir) => Ok(dir.join(name)),
                None => Err(ModelError::Error(format!(
                    "model.inversion = {} needs resources/{name}, and the FMU has no resources folder",
                    self.settings.model_inversion
                ))),
            };
        }
        let file = self.settings.model_file.trim();
        if file.is_empty() {
            return Err(ModelError::Error(
                "model.inversion = 4 (a fixed model from model.file) but model.file is empty"
                    .into(),
            ));
        }
        let p = Path::new(file);
        if p.is_absolute() {
            return Ok(p.to_owned());
        }
        Ok(match &self.resource_dir {
            Some(dir) if dir.join(p).is_file() => dir.join(p),
            _ => p.to_owned(),
        })
    }

    /// The outputs before initialisation: the trim sticks (zero increments), no signals.
    fn idle_output(&self) -> Output {
        Output {
            sticks_pct: self.inputs.trim,
            ..Output::default()
        }
    }

    fn output(&self) -> Output {
        self.running
            .as_ref()
            .map_or_else(|| self.idle_output(), |r| r.output)
    }

    /// Healthy until the first step says otherwise.
    fn health_code(&self) -> HealthCode {
        self.running
            .as_ref()
            .map_or(HealthCode::Ok, |r| r.controller.health().code)
    }
}

fn output_real(o: &Output, r: u32) -> Option<f64> {
    let s = &o.signals;
    Some(match r {
        vr::STICK_LATERAL => o.sticks_pct.lateral,
        vr::STICK_LONGITUDINAL => o.sticks_pct.longitudinal,
        vr::STICK_COLLECTIVE => o.sticks_pct.collective,
        vr::PEDAL => o.sticks_pct.pedal,
        vr::THROTTLE => o.sticks_pct.throttle,
        vr::REFERENCE_PHI => s.reference.roll,
        vr::REFERENCE_THETA => s.reference.pitch,
        vr::REFERENCE_VERTICAL_SPEED => s.reference.heave,
        vr::REFERENCE_YAW_RATE => s.reference.yaw,
        vr::REFERENCE_GROUND_SPEED_LONGITUDINAL => s.ground_speed_reference[0],
        vr::REFERENCE_GROUND_SPEED_LATERAL => s.ground_speed_reference[1],
        vr::ERROR_PHI => s.error.roll,
        vr::ERROR_THETA => s.error.pitch,
        vr::ERROR_VERTICAL_SPEED => s.error.heave,
        vr::ERROR_YAW_RATE => s.error.yaw,
        vr::ERROR_GROUND_SPEED_LONGITUDINAL => s.ground_speed_error[0],
        vr::ERROR_GROUND_SPEED_LATERAL => s.ground_speed_error[1],
        vr::ERROR_ROTOR_SPEED => s.omega_error_rad_per_s,
        vr::PSEUDO_COMMAND_PHI => s.pseudo_command.roll,
        vr::PSEUDO_COMMAND_THETA => s.pseudo_command.pitch,
        vr::PSEUDO_COMMAND_VERTICAL_SPEED => s.pseudo_command_vertical_speed,
        vr::PSEUDO_COMMAND_W => s.pseudo_command.heave,
        vr::PSEUDO_COMMAND_YAW_RATE => s.pseudo_command.yaw,
        vr::OUTER_LOOP_PHI_COMMAND => s.inner_command.roll,
        vr::OUTER_LOOP_THETA_COMMAND => s.inner_command.pitch,
        _ => return None,
    })
}

impl Model for DynamicInversionFcs {
    const MODEL_IDENTIFIER: &'static str = MODEL_IDENTIFIER;
    const GUID: &'static str = GUID;
    const VARIABLES: &'static [Variable] = VARIABLES;

    fn instantiate(ctx: &InstanceContext, _log: &Logger) -> Result<Self, ModelError> {
        Ok(Self::at_start_values(ctx.resource_dir.clone()))
    }

    fn get_real(&self, r: u32) -> Result<f64, ModelError> {
        if let Some(x) = self.real_field(r) {
            return Ok(x);
        }
        output_real(&self.output(), r)
            .ok_or_else(|| format!("no Real variable with value reference {r}").into())
    }

    fn set_real(&mut self, r: u32, value: f64, log: &Logger) -> Result<(), ModelError> {
        let name = name_of(r);
        let value = ModelError::finite(name, value)?;
        let input = VARIABLES
            .iter()
            .any(|v| v.vr == r && v.causality == fmi2::Causality::Input);
        let place = self
            .real_field_mut(r)
            .ok_or_else(|| format!("Real value reference {r} cannot be set"))?;
        let old = std::mem::replace(place, value);
        if input {
            if let Some(k) = TRIM_STATE_INPUTS.iter().position(|&t| t == r) {
                self.trim_state_given[k] = true;
            }
            return Ok(());
        }
        if let Some(run) = &mut self.running {
            // Tunable while running: validated as a whole, refused (and nothing changed) if the
            // new set is unusable.
            let s = &self.settings;
            if let Err(e) = run.controller.set_tuning(s.gains, s.options) {
                if let Some(p) = self.real_field_mut(r) {
                    *p = old;
                }
                return Err(ModelError::error(e));
            }
            log.debug(&format!("{name} = {value} applied from the next step"));
        }
        Ok(())
    }

    fn get_integer(&self, r: u32) -> Result<i32, ModelError> {
        if let Some(x) = self.integer_field(r) {
            return Ok(x);
        }
        match r {
            vr::HEALTH_CODE => Ok(self.health_code() as i32),
            other => Err(format!("no Integer variable with value reference {other}").into()),
        }
    }

    fn set_integer(&mut self, r: u32, value: i32, _log: &Logger) -> Result<(), ModelError> {
        match r {
            vr::HEAVE_COMPENSATOR => {
                HeaveCompensator::try_from(value).map_err(ModelError::error)?;
            }
            vr::MODEL_INVERSION => {
                ModelChoice::try_from(value)?;
            }
            _ => {}
        }
        self.write_integer(r, value)
    }

    fn get_boolean(&self, r: u32) -> Result<bool, ModelError> {
        if let Some(b) = self.boolean_field(r) {
            return Ok(b);
        }
        let o = self.output();
        Ok(match r {
            vr::SATURATED_LATERAL => o.saturated.lateral,
            vr::SATURATED_LONGITUDINAL => o.saturated.longitudinal,
            vr::SATURATED_COLLECTIVE => o.saturated.collective,
            vr::SATURATED_PEDAL => o.saturated.pedal,
            vr::SATURATED_THROTTLE => o.saturated.throttle,
            vr::HEALTH_OK => self.health_code() == HealthCode::Ok,
            other => return Err(format!("no Boolean variable with value reference {other}").into()),
        })
    }

    fn set_boolean(&mut self, r: u32, value: bool, _log: &Logger) -> Result<(), ModelError> {
        self.write_boolean(r, value)
    }

    fn get_string(&self, r: u32) -> Result<String, ModelError> {
        match r {
            vr::MODEL_FILE => Ok(self.settings.model_file.clone()),
            other => Err(format!("no String variable with value reference {other}").into()),
        }
    }

    fn set_string(&mut self, r: u32, value: &str, _log: &Logger) -> Result<(), ModelError> {
        match r {
            vr::MODEL_FILE => {
                self.settings.model_file = value.to_owned();
                Ok(())
            }
            other => Err(format!("String value reference {other} cannot be set").into()),
        }
    }

    fn exit_initialization(&mut self, log: &Logger) -> Result<(), ModelError> {
        options_of(&self.settings)?;
        let choice = ModelChoice::try_from(self.settings.model_inversion)?;
        let path = self.model_path()?;
        let json = std::fs::read_to_string(&path).map_err(|e| {
            ModelError::Error(format!(
                "inversion model file '{}' cannot be read: {e}",
                path.display()
            ))
        })?;
        let controller = build_controller(&self.settings, &json).map_err(|e| {
            ModelError::Error(format!(
                "inversion model file '{}' is not usable: {e}",
                path.display()
            ))
        })?;
        if choice == ModelChoice::Scheduled {
            settle_trim_state(&mut self.inputs, &self.trim_state_given, log)?;
        }
        // Integrators and filters start at zero: the controller is new at every initialisation.
        let output = controller.output(&self.inputs).map_err(ModelError::error)?;
        log.event(&format!(
            "inversion from '{}': {}; heave {:?}, outer loop {}",
            path.display(),
            controller.source().describe(),
            controller.options().heave,
            if controller.options().outer_loop {
                "on"
            } else {
                "off"
            },
        ));
        let model = controller.source().model_for(&self.inputs);
        let (vx0, vy0, vz0) = model.ground_speed_trim_m_per_s;
        log.debug(&format!(
            "initialised: trim state [u v w p q r phi theta] = {:?}, radius {} m, ground speeds ({vx0}, {vy0}, {vz0}) m/s; sticks {:?} %",
            model.x_trim.as_slice(),
            model.radius_trim_m,
            output.sticks_pct
        ));
        self.running = Some(Running {
            controller,
            model_json: json,
            output,
        });
        Ok(())
    }

    fn do_step(&mut self, t: f64, h: f64, log: &Logger) -> StepOutcome {
        let Some(run) = &mut self.running else {
            return StepOutcome::Error("fmi2DoStep before initialisation".into());
        };
        let report = match run.controller.step(&self.inputs, h) {
            Ok(r) => r,
            Err(e) => return StepOutcome::Error(format!("t = {t} s: {e}")),
        };
        run.output = report.output;
        let health = &report.health;
        if health.changed {
            if health.code == HealthCode::Ok {
                log.event(&format!("t = {t} s: health back to normal"));
            } else {
                log.warning(&format!(
                    "t = {t} s: health code {}: {}",
                    health.code as i32, health.reason
                ));
            }
        }
        for (stick, name) in STICK_NAMES.iter() {
            if report.saturation_began[stick] {
                log.event(&format!(
                    "t = {t} s: {name} saturated (unlimited {:.3} %, limited to {:.3} %)",
                    report.output.signals.unlimited_pct[stick], report.output.sticks_pct[stick]
                ));
            }
            if report.saturation_ended[stick] {
                log.event(&format!("t = {t} s: {name} back within its limits"));
            }
        }
        StepOutcome::Complete
    }

    fn save_state(&self) -> Vec<u8> {
        state::encode(self)
    }

    fn restore_state(&mut self, bytes: &[u8]) -> Result<(), ModelError> {
        (
            self.settings,
            self.inputs,
            self.trim_state_given,
            self.running,
        ) = state::decode(bytes).map_err(ModelError::error)?;
        Ok(())
    }
}

field_accessors!(DynamicInversionFcs);
fmi2::export_fmu!(DynamicInversionFcs);
