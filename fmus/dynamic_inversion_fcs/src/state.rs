//! The model's FMU-state bytes (little-endian): every Real parameter and input in table order,
//! the Integer, Boolean and String parameters, then, when running, the model file's text, the
//! controller states, the saturation episodes, the heading hold, the health monitor and the held
//! outputs. The FMI layer adds its own
//! framing (version, length, checksum); this format still checks its own version, lengths and
//! values so that bytes from another model or version are refused rather than misread. Keeping
//! the model text makes the image self-contained: a restore does not depend on the file still
//! being there or unchanged.

use fcs::{
    Axes, ControllerState, HeadingHold, HealthCode, HealthMonitor, Output, Signals, Sticks,
    N_STATES,
};
use fmi2::payload::{PayloadError, PayloadReader, PayloadWriter};

use crate::variables::real_writables;
use crate::{build_controller, DynamicInversionFcs, Running, Settings};

const VERSION: u8 = 3;

#[derive(Debug, thiserror::Error)]
pub(crate) enum StateError {
    #[error("DynamicInversionFCS state: unknown format version {0}")]
    Version(u8),
    #[error("DynamicInversionFCS state: {0}")]
    Payload(#[from] PayloadError),
    #[error("DynamicInversionFCS state: byte {0} is not a health code")]
    Health(usize),
    #[error("DynamicInversionFCS state: {0}")]
    Choice(String),
    #[error("DynamicInversionFCS state: {0}")]
    Invalid(#[from] fcs::FcsError),
}

/// The pseudo-commands in the image's order `[nu_phi, nu_theta, nu_VZ, nu_w, nu_r]`.
fn pseudo_commands(s: &Signals) -> [f64; 5] {
    let nu = &s.pseudo_command;
    [
        nu.roll,
        nu.pitch,
        s.pseudo_command_vertical_speed,
        nu.heave,
        nu.yaw,
    ]
}

fn signal_values(s: &Signals) -> impl Iterator<Item = f64> {
    s.inner_command
        .into_array()
        .into_iter()
        .chain(s.reference.into_array())
        .chain(s.error.into_array())
        .chain(pseudo_commands(s))
        .chain(s.ground_speed_reference)
        .chain(s.ground_speed_error)
        .chain(std::iter::once(s.omega_error_rad_per_s))
        .chain(s.unlimited_pct.into_array())
}

/// Number of f64 in [`Signals`].
const N_SIGNALS: usize = 4 + 4 + 4 + 5 + 2 + 2 + 1 + 5;

/// [`Signals`] from the image's values (the order of [`signal_values`]).
fn signals_from(v: &[f64; N_SIGNALS]) -> Signals {
    let four = |at: usize| Axes::from_array(std::array::from_fn(|k| v[at + k]));
    Signals {
        inner_command: four(0),
        reference: four(4),
        error: four(8),
        pseudo_command: Axes::new(v[12], v[13], v[15], v[16]),
        pseudo_command_vertical_speed: v[14],
        ground_speed_reference: [v[17], v[18]],
        ground_speed_error: [v[19], v[20]],
        omega_error_rad_per_s: v[21],
        unlimited_pct: Sticks::from_array(std::array::from_fn(|k| v[22 + k])),
    }
}

pub(crate) fn encode(m: &DynamicInversionFcs) -> Vec<u8> {
    let mut w = PayloadWriter::with_capacity(1024);
    w.u8(VERSION);
    for r in real_writables() {
        w.f64(m.real_field(r).unwrap_or(f64::NAN));
    }
    w.i32(m.settings.heave_compensator);
    w.i32(m.settings.model_inversion);
    w.flag(m.settings.options.outer_loop);
    w.flag(m.settings.options.anti_windup);
    w.text(&m.settings.model_file);
    for g in m.trim_state_given {
        w.flag(g);
    }
    w.flag(m.running.is_some());
    if let Some(run) = &m.running {
        w.text(&run.model_json);
        for x in run.controller.state().to_array() {
            w.f64(x);
        }
        for b in run.controller.saturated().into_array() {
            w.flag(b);
        }
        let hold = run.controller.heading_hold();
        w.f64(hold.psi_hold_rad);
        w.flag(hold.engaged);
        let health = run.controller.health();
        for t in health.saturated_for_s.into_array() {
            w.f64(t);
        }
        w.u8(health.code as u8);
        let o = &run.output;
        for x in o.sticks_pct.into_array() {
            w.f64(x);
        }
        for b in o.saturated.into_array() {
            w.flag(b);
        }
        for x in signal_values(&o.signals) {
            w.f64(x);
        }
    }
    w.into_bytes()
}

/// What a state image holds: settings, inputs, which trim-state inputs were set, the run.
pub(crate) type Decoded = (Settings, fcs::Inputs, [bool; 9], Option<Running>);

pub(crate) fn decode(bytes: &[u8]) -> Result<Decoded, StateError> {
    let mut r = PayloadReader::new(bytes);
    let version = r.u8()?;
    if version != VERSION {
        return Err(StateError::Version(version));
    }
    let mut at = DynamicInversionFcs::at_start_values(None);
    for vr in real_writables() {
        let x = r.f64()?;
        if let Some(p) = at.real_field_mut(vr) {
            *p = x;
        }
    }
    let (mut s, i) = (at.settings, at.inputs);
    s.heave_compensator = r.i32()?;
    fcs::HeaveCompensator::try_from(s.heave_compensator)?;
    s.model_inversion = r.i32()?;
    crate::ModelChoice::try_from(s.model_inversion)
        .map_err(|e| StateError::Choice(e.to_string()))?;
    s.options.outer_loop = r.flag()?;
    s.options.anti_windup = r.flag()?;
    s.model_file = r.text()?;
    let mut given = [false; 9];
    for g in &mut given {
        *g = r.flag()?;
    }
    let running = if r.flag()? {
        let model_json = r.text()?;
        let mut controller = build_controller(&s, &model_json)?;
        let mut a = [0.0; N_STATES];
        for x in &mut a {
            *x = r.f64()?;
        }
        let mut saturated = [false; 5];
        for b in &mut saturated {
            *b = r.flag()?;
        }
        controller.set_state(
            ControllerState::from_array(&a),
            Sticks::from_array(saturated),
        );
        let psi_hold_rad = r.f64()?;
        let engaged = r.flag()?;
        controller.set_heading_hold(HeadingHold {
            psi_hold_rad,
            engaged,
        });
        let mut health = HealthMonitor::default();
        let mut saturated_for_s = [0.0; 5];
        for t in &mut saturated_for_s {
            *t = r.f64()?;
        }
        health.saturated_for_s = Sticks::from_array(saturated_for_s);
        let at = r.position();
        health.code = match r.u8()? {
            0 => HealthCode::Ok,
            1 => HealthCode::StickSaturation,
            2 => HealthCode::TrackingError,
            3 => HealthCode::OutsideModel,
            _ => return Err(StateError::Health(at)),
        };
        controller.set_health(health);
        let mut sticks_pct = [0.0; 5];
        for x in &mut sticks_pct {
            *x = r.f64()?;
        }
        let mut saturated = [false; 5];
        for b in &mut saturated {
            *b = r.flag()?;
        }
        let mut v = [0.0; N_SIGNALS];
        for x in &mut v {
            *x = r.f64()?;
        }
        let output = Output {
            sticks_pct: Sticks::from_array(sticks_pct),
            saturated: Sticks::from_array(saturated),
            signals: signals_from(&v),
        };
        Some(Running {
            controller,
            model_json,
            output,
        })
    } else {
        None
    };
    r.finish()?;
    Ok((s, i, given, running))
}
