//! A small test model: a first-order lag `x' = (u - x) / tau`, output `y = gain * x`, with a few
//! variables of every type and switches that make a step discard, fail or panic on demand.

use fmi2::{
    Causality, Initial, InstanceContext, Logger, Model, ModelError, StepOutcome, VarType,
    Variability, Variable,
};
use std::cell::Cell;

pub const GUID: &str = "{5f1b3c1e-7a2d-4c1b-9e1f-lag000000001}";

pub mod vr {
    // Real
    pub const U: u32 = 0;
    pub const Y: u32 = 1;
    pub const TAU: u32 = 2;
    pub const GAIN: u32 = 3;
    pub const RATE: u32 = 4;
    pub const TWO: u32 = 5;
    pub const X: u32 = 6;
    pub const Y0: u32 = 7;
    // Integer
    pub const MODE: u32 = 0;
    pub const STEPS: u32 = 1;
    pub const FAIL_AT: u32 = 2;
    // Boolean
    pub const PANIC_ON_STEP: u32 = 0;
    pub const SATURATED: u32 = 1;
    pub const TERMINATE_ON_DISCARD: u32 = 2;
    pub const ERROR_ON_STEP: u32 = 3;
    // String
    pub const LABEL: u32 = 0;
    pub const STATUS: u32 = 1;
}

const fn var(
    name: &'static str,
    vr: u32,
    ty: VarType,
    causality: Causality,
    variability: Variability,
    initial: Initial,
) -> Variable {
    Variable {
        name,
        vr,
        ty,
        causality,
        variability,
        initial,
    }
}

use Causality as C;
use Initial as I;
use VarType as T;
use Variability as V;

pub static VARIABLES: &[Variable] = &[
    var("u", vr::U, T::Real, C::Input, V::Continuous, I::Exact),
    var("y", vr::Y, T::Real, C::Output, V::Continuous, I::Calculated),
    var("tau", vr::TAU, T::Real, C::Parameter, V::Fixed, I::Exact),
    var(
        "gain",
        vr::GAIN,
        T::Real,
        C::Parameter,
        V::Tunable,
        I::Exact,
    ),
    var(
        "rate",
        vr::RATE,
        T::Real,
        C::CalculatedParameter,
        V::Fixed,
        I::Calculated,
    ),
    var("two", vr::TWO, T::Real, C::Local, V::Constant, I::Exact),
    var("x", vr::X, T::Real, C::Local, V::Continuous, I::Calculated),
    var("y0", vr::Y0, T::Real, C::Parameter, V::Fixed, I::Exact),
    var(
        "mode",
        vr::MODE,
        T::Integer,
        C::Parameter,
        V::Tunable,
        I::Exact,
    ),
    var(
        "steps",
        vr::STEPS,
        T::Integer,
        C::Output,
        V::Discrete,
        I::Calculated,
    ),
    var(
        "failAt",
        vr::FAIL_AT,
        T::Integer,
        C::Parameter,
        V::Tunable,
        I::Exact,
    ),
    var(
        "panicOnStep",
        vr::PANIC_ON_STEP,
        T::Boolean,
        C::Input,
        V::Discrete,
        I::Exact,
    ),
    var(
        "saturated",
        vr::SATURATED,
        T::Boolean,
        C::Output,
        V::Discrete,
        I::Calculated,
    ),
    var(
        "terminateOnDiscard",
        vr::TERMINATE_ON_DISCARD,
        T::Boolean,
        C::Parameter,
        V::Tunable,
        I::Exact,
    ),
    var(
        "errorOnStep",
        vr::ERROR_ON_STEP,
        T::Boolean,
        C::Parameter,
        V::Tunable,
        I::Exact,
    ),
    var(
        "label",
        vr::LABEL,
        T::String,
        C::Parameter,
        V::Tunable,
        I::Exact,
    ),
    var(
        "status",
        vr::STATUS,
        T::String,
        C::Output,
        V::Discrete,
        I::Calculated,
    ),
];

thread_local! {
    /// Makes `Lag::instantiate` fail (on this thread), to drive fmi2Reset into Fatal.
    pub static FAIL_INSTANTIATE: Cell<bool> = const { Cell::new(false) };
}

/// The lag. Values are public so that tests can compare against closed-form results.
#[derive(Debug, Clone, PartialEq)]
pub struct Lag {
    pub u: f64,
    pub x: f64,
    pub tau: f64,
    pub gain: f64,
    pub y0: f64,
    pub mode: i32,
    pub steps: i32,
    pub fail_at: i32,
    pub panic_on_step: bool,
    pub terminate_on_discard: bool,
    pub error_on_step: bool,
    pub label: String,
}

impl Lag {
    fn start() -> Self {
        Lag {
            u: 0.0,
            x: 0.0,
            tau: 0.5,
            gain: 1.0,
            y0: 0.0,
            mode: 1,
            steps: 0,
            fail_at: 0,
            panic_on_step: false,
            terminate_on_discard: false,
            error_on_step: false,
            label: "lag".to_owned(),
        }
    }

    /// Exact solution of the lag over `h` with constant `u`.
    fn advance(&mut self, h: f64) {
        self.x = self.u + (self.x - self.u) * (-h / self.tau).exp();
    }
}

impl Model for Lag {
    const MODEL_IDENTIFIER: &'static str = "Lag";
    const GUID: &'static str = GUID;
    const VARIABLES: &'static [Variable] = VARIABLES;

    fn instantiate(_ctx: &InstanceContext, _log: &Logger) -> Result<Self, ModelError> {
        if FAIL_INSTANTIATE.with(Cell::get) {
            return Err(ModelError::Error("instantiation failure requested".into()));
        }
        Ok(Lag::start())
    }

    fn get_real(&self, vr: u32) -> Result<f64, ModelError> {
        Ok(match vr {
            vr::U => self.u,
            vr::Y => self.gain * self.x,
            vr::TAU => self.tau,
            vr::GAIN => self.gain,
            vr::RATE => 1.0 / self.tau,
            vr::TWO => 2.0,
            vr::X => self.x,
            vr::Y0 => self.y0,
            _ => return Err(format!("Real {vr}").into()),
        })
    }

    fn set_real(&mut self, vr: u32, value: f64, _log: &Logger) -> Result<(), ModelError> {
        if !value.is_finite() {
            return Err(ModelError::Error(format!(
                "value {value} for Real {vr} is not finite"
            )));
        }
        match vr {
            vr::U => self.u = value,
            vr::TAU if value <= 0.0 => {
                return Err(ModelError::Discard(format!("tau = {value} must be > 0")))
            }
            vr::TAU => self.tau = value,
            vr::GAIN => self.gain = value,
            vr::Y0 => self.y0 = value,
            _ => return Err(format!("Real {vr} is not settable").into()),
        }
        Ok(())
    }

    fn get_integer(&self, vr: u32) -> Result<i32, ModelError> {
        match vr {
            vr::MODE => Ok(self.mode),
            vr::STEPS => Ok(self.steps),
            vr::FAIL_AT => Ok(self.fail_at),
            _ => Err(format!("Integer {vr}").into()),
        }
    }

    fn set_integer(&mut self, vr: u32, value: i32, log: &Logger) -> Result<(), ModelError> {
        match vr {
            vr::MODE if !(1..=2).contains(&value) => {
                self.mode = value.clamp(1, 2);
                log.warning("mode clamped");
                return Err(ModelError::Warning(format!(
                    "mode {value} clamped to {}",
                    self.mode
                )));
            }
            vr::MODE => self.mode = value,
            vr::FAIL_AT => self.fail_at = value,
            _ => return Err(format!("Integer {vr} is not settable").into()),
        }
        Ok(())
    }

    fn get_boolean(&self, vr: u32) -> Result<bool, ModelError> {
        match vr {
            vr::PANIC_ON_STEP => Ok(self.panic_on_step),
            vr::SATURATED => Ok(self.x.abs() > 10.0),
            vr::TERMINATE_ON_DISCARD => Ok(self.terminate_on_discard),
            vr::ERROR_ON_STEP => Ok(self.error_on_step),
            _ => Err(format!("Boolean {vr}").into()),
        }
    }

    fn set_boolean(&mut self, vr: u32, value: bool, _log: &Logger) -> Result<(), ModelError> {
        match vr {
            vr::PANIC_ON_STEP => self.panic_on_step = value,
            vr::TERMINATE_ON_DISCARD => self.terminate_on_discard = value,
            vr::ERROR_ON_STEP => self.error_on_step = value,
            _ => return Err(format!("Boolean {vr} is not settable").into()),
        }
        Ok(())
    }

    fn get_string(&self, vr: u32) -> Result<String, ModelError> {
        match vr {
            vr::LABEL => Ok(self.label.clone()),
            vr::STATUS => Ok(format!("{} after {} steps", self.label, self.steps)),
            _ => Err(format!("String {vr}").into()),
        }
    }

    fn set_string(&mut self, vr: u32, value: &str, _log: &Logger) -> Result<(), ModelError> {
        match vr {
            vr::LABEL => self.label = value.to_owned(),
            _ => return Err(format!("String {vr} is not settable").into()),
        }
        Ok(())
    }

    fn exit_initialization(&mut self, log: &Logger) -> Result<(), ModelError> {
        self.x = self.y0;
        log.event(&format!("initialised at x = {}", self.x));
        Ok(())
    }

    fn do_step(&mut self, t: f64, h: f64, _log: &Logger) -> StepOutcome {
        assert!(!self.panic_on_step, "panic requested by panicOnStep");
        if self.error_on_step {
            return StepOutcome::Error("error requested by errorOnStep".into());
        }
        if self.fail_at != 0 && self.steps + 1 == self.fail_at {
            // Take half the step, then stop.
            self.advance(0.5 * h);
            self.steps += 1;
            return StepOutcome::Discard {
                last_successful_time: t + 0.5 * h,
                reason: "failAt reached".into(),
                terminate: self.terminate_on_discard,
            };
        }
        self.advance(h);
        self.steps += 1;
        StepOutcome::Complete
    }

    fn save_state(&self) -> Vec<u8> {
        let mut b = Vec::with_capacity(64);
        for v in [self.u, self.x, self.tau, self.gain, self.y0] {
            b.extend_from_slice(&v.to_le_bytes());
        }
        for v in [self.mode, self.steps, self.fail_at] {
            b.extend_from_slice(&v.to_le_bytes());
        }
        for v in [
            self.panic_on_step,
            self.terminate_on_discard,
            self.error_on_step,
        ] {
            b.push(u8::from(v));
        }
        b.extend_from_slice(self.label.as_bytes());
        b
    }

    fn restore_state(&mut self, bytes: &[u8]) -> Result<(), ModelError> {
        const FIXED: usize = 5 * 8 + 3 * 4 + 3;
        if bytes.len() < FIXED {
            return Err("state too short".into());
        }
        let f =
            |i: usize| f64::from_le_bytes(bytes[i * 8..i * 8 + 8].try_into().unwrap_or_default());
        let n = |i: usize| {
            let o = 40 + i * 4;
            i32::from_le_bytes(bytes[o..o + 4].try_into().unwrap_or_default())
        };
        let label = String::from_utf8(bytes[FIXED..].to_vec()).map_err(|_| "label not UTF-8")?;
        *self = Lag {
            u: f(0),
            x: f(1),
            tau: f(2),
            gain: f(3),
            y0: f(4),
            mode: n(0),
            steps: n(1),
            fail_at: n(2),
            panic_on_step: bytes[52] != 0,
            terminate_on_discard: bytes[53] != 0,
            error_on_step: bytes[54] != 0,
            label,
        };
        Ok(())
    }
}

/// The same model under another identifier and GUID, to test that states do not cross models.
#[derive(Debug)]
pub struct OtherLag(pub Lag);

impl Model for OtherLag {
    const MODEL_IDENTIFIER: &'static str = "OtherLag";
    const GUID: &'static str = "{other-guid}";
    const VARIABLES: &'static [Variable] = VARIABLES;

    fn instantiate(ctx: &InstanceContext, log: &Logger) -> Result<Self, ModelError> {
        Lag::instantiate(ctx, log).map(OtherLag)
    }
    fn get_real(&self, vr: u32) -> Result<f64, ModelError> {
        self.0.get_real(vr)
    }
    fn set_real(&mut self, vr: u32, value: f64, log: &Logger) -> Result<(), ModelError> {
        self.0.set_real(vr, value, log)
    }
    fn exit_initialization(&mut self, log: &Logger) -> Result<(), ModelError> {
        self.0.exit_initialization(log)
    }
    fn do_step(&mut self, t: f64, h: f64, log: &Logger) -> StepOutcome {
        self.0.do_step(t, h, log)
    }
    fn save_state(&self) -> Vec<u8> {
        self.0.save_state()
    }
    fn restore_state(&mut self, bytes: &[u8]) -> Result<(), ModelError> {
        self.0.restore_state(bytes)
    }
}
