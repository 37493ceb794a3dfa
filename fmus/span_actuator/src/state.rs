//! The model's FMU-state bytes: a fixed-size little-endian image of every parameter, the input,
//! the experiment start and the actuator state. The FMI layer adds its own framing (version,
//! length, checksum); this format still checks its own version and length so that bytes from
//! another model or version are refused rather than misread.

use crate::{Running, Settings};
use actuator::Actuator;
use fmi2::payload::{ImageError, PayloadError, PayloadReader, PayloadWriter};

const VERSION: u8 = 1;
/// version + 8 f64 settings + i32 shape + bool + f64 start + bool running + 3 f64 + 2 bool.
const LEN: usize = 1 + 8 * 8 + 4 + 1 + 8 + 1 + 3 * 8 + 2;

#[derive(Debug, thiserror::Error)]
pub(crate) enum StateError {
    #[error("SpanActuator state: {0}")]
    Image(#[from] ImageError),
    #[error("SpanActuator state: {0}")]
    Payload(#[from] PayloadError),
    #[error("SpanActuator state: {0}")]
    Invalid(#[from] actuator::ActuatorError),
}

pub(crate) fn encode(settings: &Settings, start_s: f64, running: Option<&Running>) -> Vec<u8> {
    let mut w = PayloadWriter::with_capacity(LEN);
    w.u8(VERSION);
    w.f64s(&[
        settings.initial_radius_m,
        settings.target_radius_m,
        settings.start_time_s,
        settings.duration_s,
        settings.rate_limit_m_per_s,
        settings.min_radius_m,
        settings.max_radius_m,
        settings.command_radius_m,
    ]);
    w.i32(settings.shape);
    w.flag(settings.use_external);
    // Fixed size whether running or not: an idle actuator writes zeros.
    w.f64(start_s);
    w.flag(running.is_some());
    let (r, v, c, k, q) = running.map_or((0.0, 0.0, 0.0, false, false), |r| r.actuator.to_parts());
    w.f64s(&[r, v, c]);
    w.flag(k);
    w.flag(q);
    debug_assert_eq!(w.len(), LEN);
    w.into_bytes()
}

pub(crate) fn decode(bytes: &[u8]) -> Result<(Settings, f64, Option<Running>), StateError> {
    let mut r = PayloadReader::fixed_image(bytes, LEN, VERSION)?;
    let mut f = [0.0; 8];
    r.fill(&mut f)?;
    let shape = r.i32()?;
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
    let start_s = r.f64()?;
    let is_running = r.flag()?;
    // The actuator's own parts are checked by `Actuator::from_parts`.
    let (radius, rate, command) = (r.f64_any()?, r.f64_any()?, r.f64_any()?);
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
