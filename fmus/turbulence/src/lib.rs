//! Turbulence FMU: a thin adapter from the FMI variables to the `turbulence` library.
//!
//! Variables, value references and the GUID come from `modelDescription/Turbulence.toml`
//! (generated into `model_description.rs` by `build.rs`). Behaviour (also in the FMU's
//! `documentation/index.html` and `docs/turbulence.md`):
//! - fmi2ExitInitializationMode resolves the intensities and lengths (the standard's for
//!   `turbulence.intensity` 1-3) and draws the filter states from their stationary distribution
//!   with the seed; in initialisation mode the outputs preview exactly that start. The
//!   turbulence is ramped in over `turbulence.rampTime` (the outputs start from calm).
//! - Each fmi2DoStep advances the field by `airspeed * h` (the inputs held over the step) and
//!   publishes the wind at the step's end, turned to north/east with the heading of the step.
//!   The outputs have no direct feed-through (`dependencies=""`).
//! - Refused with fmi2Error and a logged reason: non-finite values, a negative sigma, airspeed,
//!   altitude or wind speed, a zero or negative length, an intensity or axis out of range.

mod settings;
mod state;

pub use settings::{Inputs, Settings};

use fmi2::{InstanceContext, Logger, Model, ModelError, StepOutcome, Variable};
use turbulence::{DrydenParameters, Field, Sample};

include!(concat!(env!("OUT_DIR"), "/model_description.rs"));

/// The published outputs, in value-reference order from `wind.north`.
pub(crate) const N_OUTPUTS: usize = 7;

/// The field after fmi2ExitInitializationMode, with what it last published.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct Running {
    pub field: Field,
    pub published: [f64; N_OUTPUTS],
}

/// One FMU instance.
#[derive(Debug)]
pub struct Turbulence {
    settings: Settings,
    inputs: Inputs,
    /// `None` until fmi2ExitInitializationMode.
    running: Option<Running>,
}

fn published(sample: &Sample, gust_speed: f64) -> [f64; N_OUTPUTS] {
    let [n, e, d] = sample.wind_ned_m_per_s;
    let [u, v, w] = sample.track_m_per_s;
    [n, e, d, u, v, w, gust_speed + 0.0]
}

impl Turbulence {
    /// The field at the start from the current parameters (what initialisation mode shows and
    /// where stepping begins).
    fn start_field(&self) -> Result<Field, ModelError> {
        Field::start(
            self.settings.dryden()?,
            self.settings.gust()?,
            self.settings.seed,
        )
        .ramped_in(self.settings.ramp_s)
        .map_err(ModelError::error)
    }

    fn publish(&self, field: &Field) -> Result<[f64; N_OUTPUTS], ModelError> {
        let sample = field
            .sample(self.inputs.heading_rad)
            .map_err(ModelError::error)?;
        Ok(published(
            &sample,
            field.gust().speed_at(field.gust_distance_m()),
        ))
    }

    fn output(&self, i: usize) -> Result<f64, ModelError> {
        match &self.running {
            Some(r) => Ok(r.published[i]),
            None => Ok(self.publish(&self.start_field()?)?[i]),
        }
    }

    fn applied(&self) -> Result<DrydenParameters, ModelError> {
        match &self.running {
            Some(r) => Ok(*r.field.parameters()),
            None => self.settings.dryden(),
        }
    }
}

impl Model for Turbulence {
    const MODEL_IDENTIFIER: &'static str = MODEL_IDENTIFIER;
    const GUID: &'static str = GUID;
    const VARIABLES: &'static [Variable] = VARIABLES;

    fn instantiate(_ctx: &InstanceContext, _log: &Logger) -> Result<Self, ModelError> {
        Ok(Self {
            settings: Settings::from_start_values(),
            inputs: Inputs::from_start_values(),
            running: None,
        })
    }

    fn get_real(&self, vr: u32) -> Result<f64, ModelError> {
        if (vr::WIND_NORTH..=vr::GUST_SPEED).contains(&vr) {
            return self.output((vr - vr::WIND_NORTH) as usize);
        }
        if (vr::TURBULENCE_APPLIED_SIGMA_U..=vr::TURBULENCE_APPLIED_LENGTH_W).contains(&vr) {
            let p = self.applied()?;
            let i = (vr - vr::TURBULENCE_APPLIED_SIGMA_U) as usize;
            return Ok(if i < 3 {
                p.sigma_m_per_s[i]
            } else {
                p.length_m[i - 3]
            });
        }
        self.real_field(vr)
            .ok_or_else(|| ModelError::Error(format!("no Real variable with value reference {vr}")))
    }

    fn set_real(&mut self, vr: u32, value: f64, _log: &Logger) -> Result<(), ModelError> {
        if matches!(vr, vr::AIRSPEED | vr::HEADING) {
            Inputs::check_real(vr, value)?;
        } else {
            Settings::check_real(vr, value)?;
        }
        self.write_real(vr, value)
    }

    fn get_integer(&self, vr: u32) -> Result<i32, ModelError> {
        self.integer_field(vr)
            .ok_or_else(|| format!("no Integer variable with value reference {vr}").into())
    }

    fn set_integer(&mut self, vr: u32, value: i32, _log: &Logger) -> Result<(), ModelError> {
        Settings::check_integer(vr, value)?;
        self.write_integer(vr, value)
    }

    fn exit_initialization(&mut self, log: &Logger) -> Result<(), ModelError> {
        let field = self.start_field()?;
        let p = field.parameters();
        log.event(&format!(
            "Dryden turbulence, seed {}: sigma u {:.4} v {:.4} w {:.4} m/s, L u {:.2} v {:.2} w {:.2} m, ramped in over {} s; gust {} m/s over {} m from t = {} s",
            self.settings.seed,
            p.sigma_m_per_s[0],
            p.sigma_m_per_s[1],
            p.sigma_m_per_s[2],
            p.length_m[0],
            p.length_m[1],
            p.length_m[2],
            self.settings.ramp_s,
            self.settings.gust_amplitude_m_per_s,
            self.settings.gust_length_m,
            self.settings.gust_start_time_s,
        ));
        let published = self.publish(&field)?;
        self.running = Some(Running { field, published });
        Ok(())
    }

    fn do_step(&mut self, t: f64, h: f64, log: &Logger) -> StepOutcome {
        let Some(mut r) = self.running.take() else {
            return StepOutcome::Error("fmi2DoStep before initialisation".into());
        };
        let before = r.field.gust_distance_m();
        let stepped = r
            .field
            .step(t, h, self.inputs.airspeed_m_per_s)
            .map_err(ModelError::error)
            .and_then(|()| self.publish(&r.field));
        let outcome = match stepped {
            Ok(p) => {
                r.published = p;
                let (after, length) = (r.field.gust_distance_m(), r.field.gust().length_m);
                if r.field.gust().amplitude_m_per_s != 0.0 {
                    if before <= 0.0 && after > 0.0 {
                        log.event(&format!("t = {} s: gust entered", t + h));
                    }
                    if before < length && after >= length {
                        log.event(&format!("t = {} s: gust left", t + h));
                    }
                }
                StepOutcome::Complete
            }
            Err(e) => StepOutcome::Error(e.to_string()),
        };
        self.running = Some(r);
        outcome
    }

    fn save_state(&self) -> Vec<u8> {
        state::encode(&self.settings, &self.inputs, self.running.as_ref())
    }

    fn restore_state(&mut self, bytes: &[u8]) -> Result<(), ModelError> {
        (self.settings, self.inputs, self.running) =
            state::decode(bytes).map_err(ModelError::error)?;
        Ok(())
    }
}

field_accessors!(Turbulence);
fmi2::export_fmu!(Turbulence);
