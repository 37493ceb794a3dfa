//! The model's FMU-state bytes: a fixed-size little-endian image of the parameters, the inputs
//! (pilot and wind), the experiment start, and (when running) the vehicle state, the acceleration
//! estimate, the radius, the trim and every published output. The FMI layer frames it (version, length,
//! checksum); this format still checks its own version and length so that bytes from another
//! model or version are refused rather than misread.

use crate::initial::TrimInfo;
use crate::outputs::{Published, N_REAL_OUTPUTS};
use crate::settings::{InputValues, Parameters, WindInput, N_REAL_PARAMETERS};
use crate::stepping::Running;
use fmi2::payload::{ImageError, PayloadError, PayloadReader, PayloadWriter};
use uh60::vehicle::{AccelEstimate, BladeKind, VehicleState};
use uh60::Sticks;
use uh60::Vec3;

/// 2: the wind inputs added after the pilot inputs; 3: the trim's body velocities, rates and
/// radius; 4: the blade (`rotor.blade`) and the wake-curvature switch.
const VERSION: u8 = 4;
const N_F64: usize = N_REAL_PARAMETERS + 1 // sub-step
    + 6 // inputs
    + 3 // wind inputs
    + 1 // start time
    + VehicleState::LEN
    + 7 // acceleration estimate
    + 1 // radius
    + 8 // trim: sticks, phi, theta, residual
    + 7 // trim: body velocities and rates, radius
    + N_REAL_OUTPUTS;
/// version + f64 values + flags (trim enabled, engine enabled, wake curvature, running,
/// clamped, trim converged, published converged / clamped / flap stop) + three i32 (trim
/// iterations, published iterations, blade).
pub const LEN: usize = 1 + 8 * N_F64 + 9 + 3 * 4;

#[derive(Debug, thiserror::Error)]
pub enum StateError {
    #[error("SpanMorphUH60 state: {0}")]
    Image(#[from] ImageError),
    #[error("SpanMorphUH60 state: {0}")]
    Payload(#[from] PayloadError),
    #[error("SpanMorphUH60 state: rotor.blade {0} names no blade")]
    Blade(i32),
}

/// What the bytes hold.
#[derive(Debug, Clone, PartialEq)]
pub struct Image {
    pub params: Parameters,
    pub inputs: InputValues,
    pub wind: WindInput,
    pub start_time_s: f64,
    /// The running vehicle and its trim, if initialised.
    pub running: Option<(Running, TrimInfo)>,
}

pub fn encode(image: &Image) -> Vec<u8> {
    let mut w = PayloadWriter::with_capacity(LEN);
    w.u8(VERSION);
    w.f64s(&image.params.reals());
    w.f64(image.params.sub_step_s);
    w.f64s(&image.inputs.as_array());
    w.f64s(&image.wind.ned_m_per_s);
    w.f64(image.start_time_s);
    // Fixed size whether running or not: an instance that has not started writes zeros.
    let (r, t) = image
        .running
        .unwrap_or((idle_running(), TrimInfo::default()));
    w.f64s(&r.state.to_vec());
    w.f64s(r.acc.omega_dot_body_rad_per_s2.as_slice());
    w.f64s(r.acc.specific_force_body_m_per_s2.as_slice());
    w.f64(r.acc.rotor_omega_dot_rad_per_s2);
    w.f64(r.radius_m);
    w.f64s(&t.sticks_pct.into_array());
    w.f64s(&[t.phi_rad, t.theta_rad, t.residual]);
    w.f64s(&t.body);
    w.f64(t.radius_m);
    w.f64s(&r.published.reals);
    w.flag(image.params.trim_enabled);
    w.flag(image.params.engine_enabled);
    w.flag(image.params.wake_curvature);
    w.flag(image.running.is_some());
    w.flag(r.clamped);
    w.flag(t.converged);
    w.flag(r.published.trim_converged);
    w.flag(r.published.radius_clamped);
    w.flag(r.published.flap_stop_hit);
    w.i32(t.iterations);
    w.i32(r.published.trim_iterations);
    w.i32(image.params.blade.fmi_value());
    debug_assert_eq!(w.len(), LEN);
    w.into_bytes()
}

fn idle_running() -> Running {
    Running {
        state: VehicleState::default(),
        acc: AccelEstimate {
            omega_dot_body_rad_per_s2: Vec3::zeros(),
            specific_force_body_m_per_s2: Vec3::zeros(),
            rotor_omega_dot_rad_per_s2: 0.0,
        },
        radius_m: 0.0,
        clamped: false,
        published: Published::default(),
    }
}

fn vec3(r: &mut PayloadReader) -> Result<Vec3, PayloadError> {
    Ok(Vec3::new(r.f64()?, r.f64()?, r.f64()?))
}

pub fn decode(bytes: &[u8]) -> Result<Image, StateError> {
    let mut r = PayloadReader::fixed_image(bytes, LEN, VERSION)?;
    // Every stored number but the published outputs is finite (a state that is not ends its
    // step first), so a non-finite one is a corrupt image.
    let mut p = [0.0; N_REAL_PARAMETERS];
    r.fill(&mut p)?;
    let sub_step_s = r.f64()?;
    let mut inputs = [0.0; 6];
    r.fill(&mut inputs)?;
    let mut wind = WindInput::default();
    r.fill(&mut wind.ned_m_per_s)?;
    let start_time_s = r.f64()?;
    let mut x = [0.0; VehicleState::LEN];
    r.fill(&mut x)?;
    let acc = AccelEstimate {
        omega_dot_body_rad_per_s2: vec3(&mut r)?,
        specific_force_body_m_per_s2: vec3(&mut r)?,
        rotor_omega_dot_rad_per_s2: r.f64()?,
    };
    let radius_m = r.f64()?;
    let mut trim = TrimInfo::default();
    let mut sticks_pct = [0.0; 5];
    r.fill(&mut sticks_pct)?;
    trim.sticks_pct = Sticks::from_array(sticks_pct);
    trim.phi_rad = r.f64()?;
    trim.theta_rad = r.f64()?;
    trim.residual = r.f64()?;
    r.fill(&mut trim.body)?;
    trim.radius_m = r.f64()?;
    let mut published = Published::default();
    // Published outputs of a legal state may be infinite or NaN.
    r.fill_any(&mut published.reals)?;
    let trim_enabled = r.flag()?;
    let engine_enabled = r.flag()?;
    let wake_curvature = r.flag()?;
    let is_running = r.flag()?;
    let clamped = r.flag()?;
    trim.converged = r.flag()?;
    published.trim_converged = r.flag()?;
    published.radius_clamped = r.flag()?;
    published.flap_stop_hit = r.flag()?;
    trim.iterations = r.i32()?;
    published.trim_iterations = r.i32()?;
    let blade_value = r.i32()?;
    let blade = BladeKind::from_fmi_value(blade_value).ok_or(StateError::Blade(blade_value))?;
    let running = is_running.then(|| {
        (
            Running {
                state: VehicleState::from_slice(&x),
                acc,
                radius_m,
                clamped,
                published,
            },
            trim,
        )
    });
    Ok(Image {
        params: Parameters::from_reals(
            &p,
            sub_step_s,
            trim_enabled,
            engine_enabled,
            blade,
            wake_curvature,
        ),
        inputs: InputValues::from_array(&inputs),
        wind,
        start_time_s,
        running,
    })
}
