//! SpanMorphUH60 FMU: a thin adapter from the FMI variables to the `uh60` vehicle library.
//!
//! Variables, value references and the GUID come from `modelDescription/SpanMorphUH60.toml`
//! (generated into `model_description.rs` by `build.rs`). Module by job: [`settings`] (parameters
//! and inputs as set), [`initial`] (trim or untrimmed start), [`stepping`] (sub-stepping and the
//! discard checks), [`outputs`] (the published values), [`state`] (FMU-state bytes).
//!
//! Behaviour at the FMI boundary (also in the FMU's `documentation/index.html`):
//! - In initialisation mode the outputs show the initial point of the current parameters: with
//!   `trim.enabled` the library's trim (computed on the first read and reused by
//!   fmi2ExitInitializationMode while the parameters stay the same), so a controller can take
//!   its trim from `trim.*` before the run starts.
//! - fmi2ExitInitializationMode with `trim.enabled`: trims, sets the five control inputs and
//!   `rotor.radius` to the trim values (a master that drives them overrides them at its next
//!   set), and starts from the trimmed state; a trim that does not converge is fmi2Error with the
//!   residual in the log.
//! - Wind inputs (`wind.north/east/down`, air velocity over the ground at the c.g.): held over
//!   each communication step, seen by every component and the air data. At
//!   fmi2ExitInitializationMode the trim (solved in still air at `trim.airspeed` through the air)
//!   starts in the wind set then: same controls, attitudes and air loads, ground velocity = air
//!   velocity + wind ([`initial`]).
//! - Inputs: NaN or infinite values are refused (fmi2Error), nothing changes.

pub mod initial;
pub mod outputs;
pub mod plant;
pub mod settings;
pub mod state;
pub mod stepping;

pub use initial::{InitialPoint, TrimInfo};
pub use plant::{Plant, HARD_FLAP_STOP_MARGIN_RAD};

use fmi2::{InstanceContext, Logger, Model, ModelError, StepOutcome, Variable};
use settings::{InputValues, Parameters, WindInput};
use std::cell::RefCell;
use stepping::{Running, StepEnd};
use uh60::vehicle::{Environment, Vehicle, VehicleConfig};

include!(concat!(env!("OUT_DIR"), "/model_description.rs"));

/// The initial point of a set of parameters, with the vehicle built for them.
struct Prepared<R> {
    /// Parameters (and, when untrimmed, inputs) this was computed from.
    key: (Parameters, Option<InputValues>),
    vehicle: Vehicle<R>,
    point: InitialPoint,
    /// The start in `wind` (recomputed alone when only the wind changes: the trim does not).
    running: Running,
    wind: WindInput,
    /// The trim radius was outside the span range and clamped.
    radius_clamped: bool,
}

/// A run after fmi2ExitInitializationMode.
struct Run<R> {
    vehicle: Vehicle<R>,
    env: Environment,
    trim: TrimInfo,
    running: Running,
}

/// One FMU instance over the rotor model `R`.
pub struct Uh60Fmu<R> {
    params: Parameters,
    inputs: InputValues,
    wind: WindInput,
    start_time_s: f64,
    /// Initialisation-mode preview, computed on the first output read (the model's getters take
    /// `&self`); reused by fmi2ExitInitializationMode while its key matches.
    prepared: RefCell<Option<Prepared<R>>>,
    run: Option<Run<R>>,
}

impl<R: Plant> Uh60Fmu<R> {
    fn key(&self) -> (Parameters, Option<InputValues>) {
        // A trimmed start does not depend on the inputs (they are replaced by the trim's).
        let inputs = (!self.params.trim_enabled).then_some(self.inputs);
        (self.params, inputs)
    }

    fn build_vehicle(params: &Parameters) -> Result<Vehicle<R>, ModelError> {
        Self::build_vehicle_with(&params.vehicle_config())
    }

    fn build_vehicle_with(config: &VehicleConfig) -> Result<Vehicle<R>, ModelError> {
        let rotor =
            R::build(config.blade).map_err(|e| ModelError::Error(format!("rotor data: {e}")))?;
        let rotor = rotor
            .with_wake_curvature(config.wake_curvature)
            .map_err(ModelError::Error)?;
        Vehicle::with_rotor(config, rotor)
            .map_err(|e| ModelError::Error(format!("vehicle configuration: {e}")))
    }

    fn prepare(&self) -> Result<Prepared<R>, ModelError> {
        let p = &self.params;
        let vehicle = Self::build_vehicle(p)?;
        let (radius_m, _, radius_clamped) = vehicle.clamp_radius(p.trim_radius_m, 0.0);
        let point = if p.trim_enabled && p.engine_enabled {
            initial::trimmed(&vehicle, p, radius_m).map_err(ModelError::Error)?
        } else if p.trim_enabled {
            let with_engine = Self::build_vehicle_with(&p.trim_config())?;
            initial::trimmed(&with_engine, p, radius_m).map_err(ModelError::Error)?
        } else {
            initial::untrimmed(p, &self.inputs)
        };
        let running = Self::start_in(&vehicle, p, &point, &self.wind);
        Ok(Prepared {
            key: self.key(),
            vehicle,
            point,
            running,
            wind: self.wind,
            radius_clamped,
        })
    }

    /// The run's start from `point` in `wind`.
    fn start_in(
        vehicle: &Vehicle<R>,
        p: &Parameters,
        point: &InitialPoint,
        wind: &WindInput,
    ) -> Running {
        let state = point.state_in_wind(wind.ned());
        Running::start(
            vehicle,
            &p.environment(wind),
            state,
            &point.inputs,
            &point.trim,
        )
    }

    /// The preview for the current key and wind, computed if missing or stale.
    fn with_prepared<T>(&self, f: impl FnOnce(&Prepared<R>) -> T) -> Result<T, ModelError> {
        let mut cell = self.prepared.borrow_mut();
        if cell.as_ref().is_none_or(|p| p.key != self.key()) {
            *cell = Some(self.prepare()?);
        }
        let p = cell.as_mut().expect("just filled");
        if p.wind != self.wind {
            p.running = Self::start_in(&p.vehicle, &self.params, &p.point, &self.wind);
            p.wind = self.wind;
        }
        Ok(f(p))
    }

    /// `f` of the published outputs (by reference: a master reads tens of values per step, and a
    /// copy of the whole set per value was most of fmi2GetReal's cost).
    fn with_published<T>(&self, f: impl FnOnce(&outputs::Published) -> T) -> Result<T, ModelError> {
        match &self.run {
            Some(run) => Ok(f(&run.running.published)),
            None => self.with_prepared(|p| f(&p.running.published)),
        }
    }
}

impl<R: Plant> Model for Uh60Fmu<R> {
    const MODEL_IDENTIFIER: &'static str = MODEL_IDENTIFIER;
    const GUID: &'static str = GUID;
    const VARIABLES: &'static [Variable] = VARIABLES;

    fn instantiate(_ctx: &InstanceContext, _log: &Logger) -> Result<Self, ModelError> {
        // Build once to fail at instantiation (with a message) if the embedded data is broken.
        let params = Parameters::from_start_values();
        Self::build_vehicle(&params)?;
        Ok(Self {
            params,
            inputs: InputValues::from_start_values(),
            wind: WindInput::from_start_values(),
            start_time_s: 0.0,
            prepared: RefCell::new(None),
            run: None,
        })
    }

    fn get_real(&self, vr: u32) -> Result<f64, ModelError> {
        // Outputs first: one contiguous range of value references, the reads of every step.
        if outputs::is_real_output(vr) {
            if let Some(v) = self.with_published(|p| p.real(vr))? {
                return Ok(v);
            }
        }
        self.real_field(vr)
            .ok_or_else(|| ModelError::Error(format!("no Real variable with value reference {vr}")))
    }

    fn set_real(&mut self, vr: u32, value: f64, _log: &Logger) -> Result<(), ModelError> {
        let input = VARIABLES
            .iter()
            .any(|v| v.vr == vr && v.causality == fmi2::Causality::Input);
        if input {
            settings::check_input(vr, value)?;
        } else {
            Parameters::check_real(vr, value)?;
        }
        self.write_real(vr, value)
    }

    fn get_integer(&self, vr: u32) -> Result<i32, ModelError> {
        match vr {
            vr::TRIM_ITERATIONS => self.with_published(|p| p.trim_iterations),
            vr::ROTOR_BLADE => Ok(self.params.blade.fmi_value()),
            other => Err(format!("no Integer variable with value reference {other}").into()),
        }
    }

    fn set_integer(&mut self, vr: u32, value: i32, _log: &Logger) -> Result<(), ModelError> {
        match vr {
            vr::ROTOR_BLADE => self.params.set_blade(value),
            other => Err(format!("Integer value reference {other} cannot be set").into()),
        }
    }

    fn get_boolean(&self, vr: u32) -> Result<bool, ModelError> {
        if let Some(b) = self.boolean_field(vr) {
            return Ok(b);
        }
        match vr {
            vr::TRIM_CONVERGED => self.with_published(|p| p.trim_converged),
            vr::ROTOR_RADIUS_CLAMPED => self.with_published(|p| p.radius_clamped),
            vr::ROTOR_FLAP_STOP_HIT => self.with_published(|p| p.flap_stop_hit),
            other => Err(format!("no Boolean variable with value reference {other}").into()),
        }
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
        if !start_time.is_finite() {
            return Err(format!("start time {start_time} refused: not finite").into());
        }
        self.start_time_s = start_time;
        Ok(())
    }

    fn exit_initialization(&mut self, log: &Logger) -> Result<(), ModelError> {
        let cached = self.prepared.get_mut().take();
        let mut prepared = match cached {
            Some(p) if p.key == self.key() => p,
            _ => self.prepare()?,
        };
        if prepared.wind != self.wind {
            prepared.running =
                Self::start_in(&prepared.vehicle, &self.params, &prepared.point, &self.wind);
        }
        let Prepared {
            vehicle,
            point,
            running,
            radius_clamped,
            ..
        } = prepared;
        if vehicle.rotor_layout().is_fixed_span() {
            log.event(&format!(
                "rotor.blade = {}: the {}; trim.radius and rotor.radius are not used (R {:.4} m)",
                self.params.blade.fmi_value(),
                self.params.blade.description(),
                running.radius_m
            ));
        }
        if radius_clamped {
            log.warning(&format!(
                "trim.radius = {} m outside the span range: clamped to {} m",
                self.params.trim_radius_m, running.radius_m
            ));
        }
        if self.params.trim_enabled {
            let t = &point.trim;
            let [wn, we, wd] = self.wind.ned_m_per_s;
            let wind = if self.wind == WindInput::default() {
                String::new()
            } else {
                format!(" through the air in a wind N {wn:.2} E {we:.2} D {wd:.2} m/s")
            };
            let summary_iterate = format!(
                "sticks lat {:.3} lon {:.3} coll {:.3} ped {:.3} % throttle {:.3} %, phi {:.3} deg, theta {:.3} deg, residual {:.3e} (tolerance 1), {} iterations",
                t.sticks_pct.lateral,
                t.sticks_pct.longitudinal,
                t.sticks_pct.collective,
                t.sticks_pct.pedal,
                t.sticks_pct.throttle,
                t.phi_rad.to_degrees(),
                t.theta_rad.to_degrees(),
                t.residual,
                t.iterations,
            );
            let summary = format!(
                "trim at {:.2} m/s{wind}, gamma {:.2} deg, R {:.4} m: {summary_iterate}{}{}",
                self.params.airspeed_m_per_s,
                self.params.flight_path_angle_rad.to_degrees(),
                running.radius_m,
                if point.message.is_empty() { "" } else { ": " },
                point.message,
            );
            if !t.converged {
                return Err(ModelError::Error(format!(
                    "{} (last iterate: {summary_iterate})",
                    point.message
                )));
            }
            log.event(&summary);
            self.inputs = point.inputs;
        }
        self.run = Some(Run {
            env: self.params.environment(&self.wind),
            trim: point.trim,
            vehicle,
            running,
        });
        Ok(())
    }

    fn do_step(&mut self, t: f64, h: f64, log: &Logger) -> StepOutcome {
        let Some(run) = &mut self.run else {
            return StepOutcome::Error("fmi2DoStep before initialisation".into());
        };
        // The wind as set for this step, held over it.
        run.env.wind_ned_m_per_s = self.wind.ned();
        match run.running.step(
            &run.vehicle,
            &run.env,
            &self.inputs,
            &run.trim,
            h,
            self.params.sub_step_s,
        ) {
            StepEnd::Complete {
                clamp_began,
                clamp_ended,
            } => {
                if clamp_began {
                    log.warning(&format!(
                        "t = {} s: rotor.radius = {} m outside the span range, clamped to {} m",
                        t + h,
                        self.inputs.radius_m,
                        run.running.radius_m
                    ));
                }
                if clamp_ended {
                    log.event(&format!(
                        "t = {} s: rotor.radius back inside the span range",
                        t + h
                    ));
                }
                StepOutcome::Complete
            }
            StepEnd::Discard { elapsed_s, reason } => StepOutcome::Discard {
                last_successful_time: t + elapsed_s,
                reason: format!("t = {} s: {reason}", t + elapsed_s),
                terminate: true,
            },
        }
    }

    fn save_state(&self) -> Vec<u8> {
        state::encode(&state::Image {
            params: self.params,
            inputs: self.inputs,
            wind: self.wind,
            start_time_s: self.start_time_s,
            running: self.run.as_ref().map(|r| (r.running, r.trim)),
        })
    }

    fn restore_state(&mut self, bytes: &[u8]) -> Result<(), ModelError> {
        let image = state::decode(bytes).map_err(ModelError::error)?;
        let run = match image.running {
            Some((running, trim)) => {
                // Rebuilt from the parameters (the vehicle is a pure function of them), unless
                // the current one was built from the same configuration.
                let same = self
                    .run
                    .as_ref()
                    .is_some_and(|r| r.vehicle.config() == &image.params.vehicle_config());
                // Built before anything changes, so a failure leaves the instance as it was.
                let vehicle = match self.run.take() {
                    Some(r) if same => r.vehicle,
                    previous => {
                        let built = Self::build_vehicle(&image.params);
                        self.run = previous;
                        built?
                    }
                };
                Some(Run {
                    vehicle,
                    env: image.params.environment(&image.wind),
                    trim,
                    running,
                })
            }
            None => None,
        };
        self.params = image.params;
        self.inputs = image.inputs;
        self.wind = image.wind;
        self.start_time_s = image.start_time_s;
        self.run = run;
        *self.prepared.get_mut() = None;
        Ok(())
    }
}

/// The shipped FMU: the vehicle with the library's blade-element main rotor.
pub type SpanMorphUH60 = Uh60Fmu<uh60::rotor::MainRotor>;

field_accessors!(impl<R> Uh60Fmu<R>);
fmi2::export_fmu!(SpanMorphUH60);
