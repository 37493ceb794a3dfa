//! DynamicInversionFCS FMU: a thin adapter from the FMI variables to the `fcs` crate.
//!
//! Variables, value references and the GUID come from `modelDescription/DynamicInversionFCS.toml`
//! (generated into `model_description.rs` by `build.rs`). The controller is a discrete-time law:
//! fmi2DoStep(t, h) computes the sticks from the inputs at `t` (the outputs then hold them), and
//! advances the filters and integrators to `t + h`; the outputs have no direct feed-through.
//! The inversion model is read at fmi2ExitInitializationMode from `model.file` (empty: the
//! default in `resources/`).

mod state;
mod variables;

use std::path::{Path, PathBuf};

use fcs::{Controller, FcsError, HeaveCompensator, Inputs, InversionModel, Output};
use fmi2::{InstanceContext, Logger, Model, ModelError, StepOutcome, Variable};

include!(concat!(env!("OUT_DIR"), "/model_description.rs"));

/// The model file used when `model.file` is empty, below `resources/`.
pub const DEFAULT_MODEL_FILE: &str = "inversion_40kt.json";

/// Names of the five sticks, in output order (for log lines).
const STICK_NAMES: [&str; 5] = [
    "stick.lateral",
    "stick.longitudinal",
    "stick.collective",
    "pedal",
    "throttle",
];

/// Parameter values as the master set them.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct Settings {
    pub gains: fcs::Gains,
    pub options: fcs::Options,
    pub heave_compensator: i32,
    pub model_file: String,
}

/// The running controller, built at the end of initialisation.
#[derive(Debug, Clone)]
pub(crate) struct Running {
    pub controller: Controller,
    /// The model file's text (kept so that a saved FMU state is self-contained).
    pub model_json: String,
    /// The outputs held since the last step.
    pub output: Output,
}

/// One FMU instance.
#[derive(Debug)]
pub struct DynamicInversionFcs {
    settings: Settings,
    inputs: Inputs,
    resource_dir: Option<PathBuf>,
    running: Option<Running>,
}

fn error(e: FcsError) -> ModelError {
    ModelError::Error(e.to_string())
}

fn finite(name: &str, value: f64) -> Result<f64, ModelError> {
    if value.is_finite() {
        Ok(value)
    } else {
        Err(ModelError::Error(format!(
            "{name} = {value} refused: not finite"
        )))
    }
}

/// Options with the structural choices resolved from the parameters.
pub(crate) fn options_of(s: &Settings) -> Result<fcs::Options, ModelError> {
    let heave = HeaveCompensator::try_from(s.heave_compensator).map_err(error)?;
    Ok(fcs::Options { heave, ..s.options })
}

/// Builds the controller from a model file's text.
pub(crate) fn build_controller(s: &Settings, json: &str) -> Result<Controller, FcsError> {
    let model = InversionModel::from_json(json)?;
    let heave = HeaveCompensator::try_from(s.heave_compensator)?;
    Controller::new(model, s.gains, fcs::Options { heave, ..s.options })
}

impl DynamicInversionFcs {
    /// Where the model file is: `model.file` as given when absolute or when it exists relative to
    /// the resources folder; otherwise relative to the working directory. Empty: the default.
    fn model_path(&self) -> Result<PathBuf, ModelError> {
        let file = self.settings.model_file.trim();
        if file.is_empty() {
            return match &self.resource_dir {
                Some(dir) => Ok(dir.join(DEFAULT_MODEL_FILE)),
                None => Err(ModelError::Error(format!(
                    "model.file is empty and the FMU has no resources folder to hold the default {DEFAULT_MODEL_FILE}"
                ))),
            };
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
        let t = &self.inputs.trim;
        Output {
            sticks_pct: [
                t.lateral_pct,
                t.longitudinal_pct,
                t.collective_pct,
                t.pedal_pct,
                t.throttle_pct,
            ],
            ..Output::default()
        }
    }

    fn output(&self) -> Output {
        self.running
            .as_ref()
            .map_or_else(|| self.idle_output(), |r| r.output)
    }
}

fn output_real(o: &Output, r: u32) -> Option<f64> {
    let s = &o.signals;
    Some(match r {
        vr::STICK_LATERAL => o.sticks_pct[0],
        vr::STICK_LONGITUDINAL => o.sticks_pct[1],
        vr::STICK_COLLECTIVE => o.sticks_pct[2],
        vr::PEDAL => o.sticks_pct[3],
        vr::THROTTLE => o.sticks_pct[4],
        vr::REFERENCE_PHI => s.reference[0],
        vr::REFERENCE_THETA => s.reference[1],
        vr::REFERENCE_VERTICAL_SPEED => s.reference[2],
        vr::REFERENCE_YAW_RATE => s.reference[3],
        vr::REFERENCE_GROUND_SPEED_LONGITUDINAL => s.ground_speed_reference[0],
        vr::REFERENCE_GROUND_SPEED_LATERAL => s.ground_speed_reference[1],
        vr::ERROR_PHI => s.error[0],
        vr::ERROR_THETA => s.error[1],
        vr::ERROR_VERTICAL_SPEED => s.error[2],
        vr::ERROR_YAW_RATE => s.error[3],
        vr::ERROR_GROUND_SPEED_LONGITUDINAL => s.ground_speed_error[0],
        vr::ERROR_GROUND_SPEED_LATERAL => s.ground_speed_error[1],
        vr::ERROR_ROTOR_SPEED => s.omega_error_rad_per_s,
        vr::PSEUDO_COMMAND_PHI => s.pseudo_command[0],
        vr::PSEUDO_COMMAND_THETA => s.pseudo_command[1],
        vr::PSEUDO_COMMAND_VERTICAL_SPEED => s.pseudo_command[2],
        vr::PSEUDO_COMMAND_W => s.pseudo_command[3],
        vr::PSEUDO_COMMAND_YAW_RATE => s.pseudo_command[4],
        vr::OUTER_LOOP_PHI_COMMAND => s.inner_command[0],
        vr::OUTER_LOOP_THETA_COMMAND => s.inner_command[1],
        _ => return None,
    })
}

impl Model for DynamicInversionFcs {
    const MODEL_IDENTIFIER: &'static str = MODEL_IDENTIFIER;
    const GUID: &'static str = GUID;
    const VARIABLES: &'static [Variable] = VARIABLES;

    fn instantiate(ctx: &InstanceContext, _log: &Logger) -> Result<Self, ModelError> {
        let (settings, inputs) = variables::start_values();
        Ok(Self {
            settings,
            inputs,
            resource_dir: ctx.resource_dir.clone(),
            running: None,
        })
    }

    fn get_real(&self, r: u32) -> Result<f64, ModelError> {
        if let Some(x) = variables::parameter(&self.settings, r) {
            return Ok(x);
        }
        let mut i = self.inputs;
        if let Some(x) = variables::input_mut(&mut i, r) {
            return Ok(*x);
        }
        output_real(&self.output(), r)
            .ok_or_else(|| format!("no Real variable with value reference {r}").into())
    }

    fn set_real(&mut self, r: u32, value: f64, log: &Logger) -> Result<(), ModelError> {
        let name = VARIABLES.iter().find(|v| v.vr == r).map_or("?", |v| v.name);
        let value = finite(name, value)?;
        if let Some(x) = variables::input_mut(&mut self.inputs, r) {
            *x = value;
            return Ok(());
        }
        let mut next = self.settings.clone();
        let Some(x) = variables::parameter_mut(&mut next, r) else {
            return Err(format!("Real value reference {r} cannot be set").into());
        };
        *x = value;
        if let Some(run) = &mut self.running {
            // Tunable while running: validated as a whole, refused (and nothing changed) if the
            // new set is unusable.
            run.controller
                .set_tuning(next.gains, next.options)
                .map_err(error)?;
            log.debug(&format!("{name} = {value} applied from the next step"));
        }
        self.settings = next;
        Ok(())
    }

    fn get_integer(&self, r: u32) -> Result<i32, ModelError> {
        match r {
            vr::HEAVE_COMPENSATOR => Ok(self.settings.heave_compensator),
            other => Err(format!("no Integer variable with value reference {other}").into()),
        }
    }

    fn set_integer(&mut self, r: u32, value: i32, _log: &Logger) -> Result<(), ModelError> {
        match r {
            vr::HEAVE_COMPENSATOR => {
                HeaveCompensator::try_from(value).map_err(error)?;
                self.settings.heave_compensator = value;
                Ok(())
            }
            other => Err(format!("Integer value reference {other} cannot be set").into()),
        }
    }

    fn get_boolean(&self, r: u32) -> Result<bool, ModelError> {
        let o = self.output();
        Ok(match r {
            vr::OUTER_LOOP_ENABLED => self.settings.options.outer_loop,
            vr::ANTI_WINDUP_ENABLED => self.settings.options.anti_windup,
            vr::SATURATED_LATERAL => o.saturated[0],
            vr::SATURATED_LONGITUDINAL => o.saturated[1],
            vr::SATURATED_COLLECTIVE => o.saturated[2],
            vr::SATURATED_PEDAL => o.saturated[3],
            vr::SATURATED_THROTTLE => o.saturated[4],
            other => return Err(format!("no Boolean variable with value reference {other}").into()),
        })
    }

    fn set_boolean(&mut self, r: u32, value: bool, _log: &Logger) -> Result<(), ModelError> {
        match r {
            vr::OUTER_LOOP_ENABLED => self.settings.options.outer_loop = value,
            vr::ANTI_WINDUP_ENABLED => self.settings.options.anti_windup = value,
            other => return Err(format!("Boolean value reference {other} cannot be set").into()),
        }
        Ok(())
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
        // Integrators and filters start at zero: the controller is new at every initialisation.
        let output = controller.output(&self.inputs).map_err(error)?;
        log.event(&format!(
            "inversion model loaded from '{}' ({}); heave {:?}, outer loop {}",
            path.display(),
            controller.model().description,
            controller.options().heave,
            if controller.options().outer_loop {
                "on"
            } else {
                "off"
            },
        ));
        let model = controller.model();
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
        for (j, name) in STICK_NAMES.iter().enumerate() {
            if report.saturation_began[j] {
                log.event(&format!(
                    "t = {t} s: {name} saturated (unlimited {:.3} %, limited to {:.3} %)",
                    report.output.signals.unlimited_pct[j], report.output.sticks_pct[j]
                ));
            }
            if report.saturation_ended[j] {
                log.event(&format!("t = {t} s: {name} back within its limits"));
            }
        }
        StepOutcome::Complete
    }

    fn save_state(&self) -> Vec<u8> {
        state::encode(self)
    }

    fn restore_state(&mut self, bytes: &[u8]) -> Result<(), ModelError> {
        let (settings, inputs, running) =
            state::decode(bytes).map_err(|e| ModelError::Error(e.to_string()))?;
        self.settings = settings;
        self.inputs = inputs;
        self.running = running;
        Ok(())
    }
}

fmi2::export_fmu!(DynamicInversionFcs);
