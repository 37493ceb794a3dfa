//! The model's FMU-state bytes: a fixed-size little-endian image of every parameter, the input,
//! the experiment start and the actuator state. The FMI layer adds its own framing (version,
//! length, checksum); this format still checks its own version and length so that bytes from
//! another model or version are refused rather than misread.

use crate::{Running, Settings};
use actuator::Actuator;

const VERSION: u8 = 1;
/// version + 8 f64 settings + i32 shape + bool + f64 start + bool running + 3 f64 + 2 bool.
const LEN: usize = 1 + 8 * 8 + 4 + 1 + 8 + 1 + 3 * 8 + 2;

#[derive(Debug, thiserror::Error)]
pub(crate) enum StateError {
    #[error("SpanActuator state: expected {LEN} bytes, got {0}")]
    Length(usize),
    #[error("SpanActuator state: unknown format version {0}")]
    Version(u8),
    #[error("SpanActuator state: the number at byte {0} is not finite")]
    NonFinite(usize),
    #[error("SpanActuator state: byte {0} is not a boolean")]
    Flag(usize),
    #[error("SpanActuator state: {0}")]
    Invalid(#[from] actuator::ActuatorError),
}

pub(crate) fn encode(settings: &Settings, start_s: f64, running: Option<&Running>) -> Vec<u8> {
    let mut b = Vec::with_capacity(LEN);
    b.push(VERSION);
    for x in [
        settings.initial_radius_m,
        settings.target_radius_m,
        settings.start_time_s,
        settings.duration_s,
        settings.rate_limit_m_per_s,
        settings.min_radius_m,
        settings.max_radius_m,
        settings.command_radius_m,
    ] {
        b.extend_from_slice(&x.to_le_bytes());
    }
    b.extend_from_slice(&settings.shape.to_le_bytes());
    b.push(u8::from(settings.use_external));
    // Fixed size whether running or not: an idle actuator writes zeros.
    b.extend_from_slice(&start_s.to_le_bytes());
    b.push(u8::from(running.is_some()));
    let (r, v, c, k, q) = running.map_or((0.0, 0.0, 0.0, false, false), |r| r.actuator.to_parts());
    for x in [r, v, c] {
        b.extend_from_slice(&x.to_le_bytes());
    }
    b.push(u8::from(k));
    b.push(u8::from(q));
    debug_assert_eq!(b.len(), LEN);
    b
}

struct Reader<'a> {
    bytes: &'a [u8],
    at: usize,
}

impl Reader<'_> {
    fn take<const N: usize>(&mut self) -> [u8; N] {
        let mut a = [0u8; N];
        a.copy_from_slice(&self.bytes[self.at..self.at + N]);
        self.at += N;
        a
    }
    fn f64(&mut self) -> f64 {
        f64::from_le_bytes(self.take())
    }
    fn flag(&mut self) -> Result<bool, StateError> {
        let at = self.at;
        match self.take::<1>()[0] {
            0 => Ok(false),
            1 => Ok(true),
            _ => Err(StateError::Flag(at)),
        }
    }
}

pub(crate) fn decode(bytes: &[u8]) -> Result<(Settings, f64, Option<Running>), StateError> {
    if bytes.len() != LEN {
        return Err(StateError::Length(bytes.len()));
    }
    if bytes[0] != VERSION {
        return Err(StateError::Version(bytes[0]));
    }
    let mut r = Reader { bytes, at: 1 };
    let mut f = [0.0; 8];
    for x in &mut f {
        *x = r.f64();
        if !x.is_finite() {
            return Err(StateError::NonFinite(r.at - 8));
        }
    }
    let shape = i32::from_le_bytes(r.take());
    let use_external = r.flag()?;
    let settings = Settings {
        initial_radius_m: f[0],
        target_radius_m: f[1],
        start_time_s: f[2],
        duration_s: f[3],
        rate_limit_m_per_s: f[4],
        min_radius_m: f[5],
        max_radius_m: f[6],
        command_radius_m: f[7],
        shape,
        use_external,
    };
    let start_s = r.f64();
    if !start_s.is_finite() {
        return Err(StateError::NonFinite(r.at - 8));
    }
    let is_running = r.flag()?;
    let (radius, rate, command) = (r.f64(), r.f64(), r.f64());
    let (clamping, limited) = (r.flag()?, r.flag()?);
    let running = if is_running {
        Some(Running {
            profile: settings.profile()?,
            limits: settings.limits()?,
            actuator: Actuator::from_parts(radius, rate, command, clamping, limited)?,
        })
    } else {
        None
    };
    Ok((settings, start_s, running))
}
