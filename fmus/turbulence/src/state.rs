//! The model's FMU-state bytes: a fixed-size little-endian image of every parameter, the inputs
//! and, when running, the field (filter states, distance into the gust, time flown, the
//! generator's key, stream and position) and the published outputs. The FMI layer frames it (version, length,
//! checksum); this format still checks its own version and length so that bytes from another
//! model or version are refused rather than misread.

use crate::settings::{Inputs, Settings, N_REAL_PARAMETERS};
use crate::{Running, N_OUTPUTS};
use fmi2::payload::{ImageError, PayloadError, PayloadReader, PayloadWriter};
use turbulence::{DrydenState, Field, FieldParts, NoiseParts};

const VERSION: u8 = 2;
/// f64 values: parameters, 2 inputs, 5 filter states, gust distance, time flown, published
/// outputs.
const N_F64: usize = N_REAL_PARAMETERS + 2 + 5 + 1 + 1 + N_OUTPUTS;
/// version + f64 values + 3 i32 (seed, intensity, axis) + running flag + key (32) + stream (u64)
/// + word position (u128).
const LEN: usize = 1 + 8 * N_F64 + 3 * 4 + 1 + 32 + 8 + 16;

#[derive(Debug, thiserror::Error)]
pub(crate) enum StateError {
    #[error("Turbulence state: {0}")]
    Image(#[from] ImageError),
    #[error("Turbulence state: {0}")]
    Payload(#[from] PayloadError),
    #[error("Turbulence state: {0}")]
    Invalid(String),
}

pub(crate) fn encode(settings: &Settings, inputs: &Inputs, running: Option<&Running>) -> Vec<u8> {
    let mut w = PayloadWriter::with_capacity(LEN);
    w.u8(VERSION);
    w.f64s(&settings.reals());
    w.f64s(&[inputs.airspeed_m_per_s, inputs.heading_rad]);
    for i in [settings.seed, settings.intensity, settings.gust_axis] {
        w.i32(i);
    }
    w.flag(running.is_some());
    // Fixed size whether running or not: an idle instance writes zeros.
    let (parts, published) = running.map_or(
        (
            FieldParts {
                state: DrydenState::default(),
                gust_distance_m: 0.0,
                noise: NoiseParts {
                    key: [0; 32],
                    stream: 0,
                    word_pos: 0,
                },
                elapsed_s: 0.0,
            },
            [0.0; N_OUTPUTS],
        ),
        |r| (r.field.to_parts(), r.published),
    );
    w.f64s(&parts.state.0);
    w.f64(parts.gust_distance_m);
    w.f64(parts.elapsed_s);
    w.f64s(&published);
    w.bytes(&parts.noise.key);
    w.u64(parts.noise.stream);
    w.u128(parts.noise.word_pos);
    debug_assert_eq!(w.len(), LEN);
    w.into_bytes()
}

pub(crate) fn decode(bytes: &[u8]) -> Result<(Settings, Inputs, Option<Running>), StateError> {
    let mut r = PayloadReader::fixed_image(bytes, LEN, VERSION)?;
    let mut reals = [0.0; N_REAL_PARAMETERS];
    r.fill(&mut reals)?;
    let mut inputs = [0.0; 2];
    r.fill(&mut inputs)?;
    let ints = [r.i32()?, r.i32()?, r.i32()?];
    let is_running = r.flag()?;
    let mut z = [0.0; 5];
    r.fill(&mut z)?;
    let gust_distance_m = r.f64()?;
    let elapsed_s = r.f64()?;
    let mut published = [0.0; N_OUTPUTS];
    r.fill(&mut published)?;
    let noise = NoiseParts {
        key: r.array()?,
        stream: r.u64()?,
        word_pos: r.u128()?,
    };
    let settings = Settings::from_parts(&reals, ints);
    let inputs = Inputs {
        airspeed_m_per_s: inputs[0],
        heading_rad: inputs[1],
    };
    // Settings the setters would refuse are refused here too, running or not.
    let invalid = |e: fmi2::ModelError| StateError::Invalid(e.to_string());
    let dryden = settings.dryden().map_err(invalid)?;
    let gust = settings.gust().map_err(invalid)?;
    if !(settings.ramp_s >= 0.0 && settings.ramp_s.is_finite()) {
        return Err(StateError::Invalid(format!(
            "ramp-in time {} s is negative or not finite",
            settings.ramp_s
        )));
    }
    if inputs.airspeed_m_per_s < 0.0 {
        return Err(StateError::Invalid(format!(
            "airspeed {} m/s is negative",
            inputs.airspeed_m_per_s
        )));
    }
    let running = if is_running {
        let parts = FieldParts {
            state: DrydenState(z),
            gust_distance_m,
            noise,
            elapsed_s,
        };
        let field = Field::from_parts(dryden, gust, settings.ramp_s, &parts)
            .map_err(|e| StateError::Invalid(e.to_string()))?;
        Some(Running { field, published })
    } else {
        None
    };
    Ok((settings, inputs, running))
}
