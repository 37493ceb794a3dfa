//! Where each Real variable lives: one table from value reference to field, used by get, set and
//! the FMU-state image alike.

use crate::{start, vr, Settings};
use fcs::Inputs;

/// The Real parameter with value reference `r` (all of them live in the gains and options).
pub(crate) fn tuning_mut<'a>(
    g: &'a mut fcs::Gains,
    o: &'a mut fcs::Options,
    r: u32,
) -> Option<&'a mut f64> {
    let f = &mut g.filters;
    Some(match r {
        vr::ROLL_KP => &mut g.roll.kp,
        vr::ROLL_KD => &mut g.roll.kd,
        vr::ROLL_KI => &mut g.roll.ki,
        vr::PITCH_KP => &mut g.pitch.kp,
        vr::PITCH_KD => &mut g.pitch.kd,
        vr::PITCH_KI => &mut g.pitch.ki,
        vr::HEAVE_PI_KP => &mut g.heave_pi.kp,
        vr::HEAVE_PI_KI => &mut g.heave_pi.ki,
        vr::HEAVE_PII_KP => &mut g.heave_pii.kp,
        vr::HEAVE_PII_KI => &mut g.heave_pii.ki,
        vr::HEAVE_PII_KII => &mut g.heave_pii.kii,
        vr::YAW_KP => &mut g.yaw.kp,
        vr::YAW_KI => &mut g.yaw.ki,
        vr::YAW_HEADING_GAIN => &mut g.yaw_heading_gain_per_s,
        vr::GROUND_SPEED_KP => &mut g.ground_speed.kp,
        vr::GROUND_SPEED_KI => &mut g.ground_speed.ki,
        vr::GOVERNOR_KP => &mut g.governor.kp_pct_per_rad_per_s,
        vr::GOVERNOR_KI => &mut g.governor.ki_pct_per_rad,
        vr::GOVERNOR_KC => &mut g.governor.kc,
        vr::FILTER_ROLL_OMEGA_N => &mut f.roll.omega_n_rad_per_s,
        vr::FILTER_ROLL_ZETA => &mut f.roll.zeta,
        vr::FILTER_PITCH_OMEGA_N => &mut f.pitch.omega_n_rad_per_s,
        vr::FILTER_PITCH_ZETA => &mut f.pitch.zeta,
        vr::FILTER_HEAVE_TAU => &mut f.heave_tau_s,
        vr::FILTER_YAW_TAU => &mut f.yaw_tau_s,
        vr::FILTER_GROUND_SPEED_TAU => &mut f.ground_speed_tau_s,
        vr::OUTER_LOOP_GRAVITY => &mut g.gravity_m_per_s2,
        vr::GOVERNOR_OMEGA_REF => &mut o.omega_ref_rad_per_s,
        vr::LIMITS_STICK_MIN => &mut o.stick_min_pct,
        vr::LIMITS_STICK_MAX => &mut o.stick_max_pct,
        vr::HEALTH_SATURATION_TIME => &mut o.health.saturation_time_s,
        vr::HEALTH_ATTITUDE_ERROR => &mut o.health.attitude_error_rad,
        vr::HEALTH_VERTICAL_SPEED_ERROR => &mut o.health.vertical_speed_error_m_per_s,
        vr::HEALTH_YAW_RATE_ERROR => &mut o.health.yaw_rate_error_rad_per_s,
        vr::HEALTH_GROUND_SPEED_ERROR => &mut o.health.ground_speed_error_m_per_s,
        vr::HEALTH_AIRSPEED_MARGIN => &mut o.health.airspeed_margin_m_per_s,
        vr::HEALTH_RADIUS_MARGIN => &mut o.health.radius_margin_m,
        _ => return None,
    })
}

/// The Real parameter with value reference `r`.
pub(crate) fn parameter_mut(s: &mut Settings, r: u32) -> Option<&mut f64> {
    tuning_mut(&mut s.gains, &mut s.options, r)
}

/// The value of the Real parameter `r` (no copy of the settings' text).
pub(crate) fn parameter(s: &Settings, r: u32) -> Option<f64> {
    let (mut g, mut o) = (s.gains, s.options);
    tuning_mut(&mut g, &mut o, r).map(|x| *x)
}

/// The Real input with value reference `r`.
pub(crate) fn input_mut(i: &mut Inputs, r: u32) -> Option<&mut f64> {
    let m = &mut i.measurements;
    let t = &mut i.trim;
    let ts = &mut i.trim_state;
    let c = &mut i.commands;
    Some(match r {
        vr::BODY_U => &mut m.u_m_per_s,
        vr::BODY_V => &mut m.v_m_per_s,
        vr::BODY_W => &mut m.w_m_per_s,
        vr::BODY_P => &mut m.p_rad_per_s,
        vr::BODY_Q => &mut m.q_rad_per_s,
        vr::BODY_R => &mut m.r_rad_per_s,
        vr::EULER_PHI => &mut m.phi_rad,
        vr::EULER_THETA => &mut m.theta_rad,
        vr::EULER_PSI => &mut m.psi_rad,
        vr::GROUND_SPEED_LONGITUDINAL => &mut m.ground_speed_longitudinal_m_per_s,
        vr::GROUND_SPEED_LATERAL => &mut m.ground_speed_lateral_m_per_s,
        vr::GROUND_SPEED_VERTICAL => &mut m.ground_speed_vertical_m_per_s,
        vr::ALTITUDE => &mut m.altitude_m,
        vr::ROTOR_OMEGA => &mut m.omega_rad_per_s,
        vr::ROTOR_RADIUS => &mut m.radius_m,
        vr::AIRSPEED => &mut m.airspeed_m_per_s,
        vr::TRIM_BODY_U => &mut ts.u_m_per_s,
        vr::TRIM_BODY_V => &mut ts.v_m_per_s,
        vr::TRIM_BODY_W => &mut ts.w_m_per_s,
        vr::TRIM_BODY_P => &mut ts.p_rad_per_s,
        vr::TRIM_BODY_Q => &mut ts.q_rad_per_s,
        vr::TRIM_BODY_R => &mut ts.r_rad_per_s,
        vr::TRIM_PHI => &mut ts.phi_rad,
        vr::TRIM_THETA => &mut ts.theta_rad,
        vr::TRIM_ROTOR_RADIUS => &mut ts.radius_m,
        vr::TRIM_STICK_LATERAL => &mut t.lateral,
        vr::TRIM_STICK_LONGITUDINAL => &mut t.longitudinal,
        vr::TRIM_STICK_COLLECTIVE => &mut t.collective,
        vr::TRIM_PEDAL => &mut t.pedal,
        vr::TRIM_THROTTLE => &mut t.throttle,
        vr::COMMAND_GROUND_SPEED_LONGITUDINAL => &mut c.ground_speed_longitudinal_m_per_s,
        vr::COMMAND_GROUND_SPEED_LATERAL => &mut c.ground_speed_lateral_m_per_s,
        vr::COMMAND_VERTICAL_SPEED => &mut c.vertical_speed_m_per_s,
        vr::COMMAND_YAW_RATE => &mut c.yaw_rate_rad_per_s,
        vr::COMMAND_PHI => &mut c.phi_rad,
        vr::COMMAND_THETA => &mut c.theta_rad,
        _ => return None,
    })
}

/// Value references of every Real parameter and input, in table order (the state image order).
pub(crate) fn real_writables() -> impl Iterator<Item = u32> {
    crate::VARIABLES.iter().filter_map(|v| {
        (v.ty == fmi2::VarType::Real
            && matches!(
                v.causality,
                fmi2::Causality::Parameter | fmi2::Causality::Input
            ))
        .then_some(v.vr)
    })
}

/// Settings and inputs at the start values of the model description.
pub(crate) fn start_values() -> (Settings, Inputs) {
    let mut s = Settings {
        gains: fcs::Gains::default(),
        options: fcs::Options::default(),
        heave_compensator: start::HEAVE_COMPENSATOR,
        model_inversion: start::MODEL_INVERSION,
        model_file: start::MODEL_FILE.to_owned(),
    };
    s.options.outer_loop = start::OUTER_LOOP_ENABLED;
    s.options.anti_windup = start::ANTI_WINDUP_ENABLED;
    let mut i = Inputs::default();
    for v in crate::VARIABLES {
        if v.ty != fmi2::VarType::Real {
            continue;
        }
        let Some(value) = start_real(v.vr) else {
            continue;
        };
        if let Some(x) = parameter_mut(&mut s, v.vr) {
            *x = value;
        } else if let Some(x) = input_mut(&mut i, v.vr) {
            *x = value;
        }
    }
    (s, i)
}

/// The start value of a Real parameter or input (from the model description).
fn start_real(r: u32) -> Option<f64> {
    Some(match r {
        vr::BODY_U => start::BODY_U,
        vr::BODY_V => start::BODY_V,
        vr::BODY_W => start::BODY_W,
        vr::BODY_P => start::BODY_P,
        vr::BODY_Q => start::BODY_Q,
        vr::BODY_R => start::BODY_R,
        vr::EULER_PHI => start::EULER_PHI,
        vr::EULER_THETA => start::EULER_THETA,
        vr::EULER_PSI => start::EULER_PSI,
        vr::GROUND_SPEED_LONGITUDINAL => start::GROUND_SPEED_LONGITUDINAL,
        vr::GROUND_SPEED_LATERAL => start::GROUND_SPEED_LATERAL,
        vr::GROUND_SPEED_VERTICAL => start::GROUND_SPEED_VERTICAL,
        vr::ALTITUDE => start::ALTITUDE,
        vr::ROTOR_OMEGA => start::ROTOR_OMEGA,
        vr::ROTOR_RADIUS => start::ROTOR_RADIUS,
        vr::AIRSPEED => start::AIRSPEED,
        vr::TRIM_BODY_U => start::TRIM_BODY_U,
        vr::TRIM_BODY_V => start::TRIM_BODY_V,
        vr::TRIM_BODY_W => start::TRIM_BODY_W,
        vr::TRIM_BODY_P => start::TRIM_BODY_P,
        vr::TRIM_BODY_Q => start::TRIM_BODY_Q,
        vr::TRIM_BODY_R => start::TRIM_BODY_R,
        vr::TRIM_PHI => start::TRIM_PHI,
        vr::TRIM_THETA => start::TRIM_THETA,
        vr::TRIM_ROTOR_RADIUS => start::TRIM_ROTOR_RADIUS,
        vr::TRIM_STICK_LATERAL => start::TRIM_STICK_LATERAL,
        vr::TRIM_STICK_LONGITUDINAL => start::TRIM_STICK_LONGITUDINAL,
        vr::TRIM_STICK_COLLECTIVE => start::TRIM_STICK_COLLECTIVE,
        vr::TRIM_PEDAL => start::TRIM_PEDAL,
        vr::TRIM_THROTTLE => start::TRIM_THROTTLE,
        vr::COMMAND_GROUND_SPEED_LONGITUDINAL => start::COMMAND_GROUND_SPEED_LONGITUDINAL,
        vr::COMMAND_GROUND_SPEED_LATERAL => start::COMMAND_GROUND_SPEED_LATERAL,
        vr::COMMAND_VERTICAL_SPEED => start::COMMAND_VERTICAL_SPEED,
        vr::COMMAND_YAW_RATE => start::COMMAND_YAW_RATE,
        vr::COMMAND_PHI => start::COMMAND_PHI,
        vr::COMMAND_THETA => start::COMMAND_THETA,
        vr::ROLL_KP => start::ROLL_KP,
        vr::ROLL_KD => start::ROLL_KD,
        vr::ROLL_KI => start::ROLL_KI,
        vr::PITCH_KP => start::PITCH_KP,
        vr::PITCH_KD => start::PITCH_KD,
        vr::PITCH_KI => start::PITCH_KI,
        vr::HEAVE_PI_KP => start::HEAVE_PI_KP,
        vr::HEAVE_PI_KI => start::HEAVE_PI_KI,
        vr::HEAVE_PII_KP => start::HEAVE_PII_KP,
        vr::HEAVE_PII_KI => start::HEAVE_PII_KI,
        vr::HEAVE_PII_KII => start::HEAVE_PII_KII,
        vr::YAW_KP => start::YAW_KP,
        vr::YAW_KI => start::YAW_KI,
        vr::YAW_HEADING_GAIN => start::YAW_HEADING_GAIN,
        vr::GROUND_SPEED_KP => start::GROUND_SPEED_KP,
        vr::GROUND_SPEED_KI => start::GROUND_SPEED_KI,
        vr::GOVERNOR_KP => start::GOVERNOR_KP,
        vr::GOVERNOR_KI => start::GOVERNOR_KI,
        vr::GOVERNOR_KC => start::GOVERNOR_KC,
        vr::FILTER_ROLL_OMEGA_N => start::FILTER_ROLL_OMEGA_N,
        vr::FILTER_ROLL_ZETA => start::FILTER_ROLL_ZETA,
        vr::FILTER_PITCH_OMEGA_N => start::FILTER_PITCH_OMEGA_N,
        vr::FILTER_PITCH_ZETA => start::FILTER_PITCH_ZETA,
        vr::FILTER_HEAVE_TAU => start::FILTER_HEAVE_TAU,
        vr::FILTER_YAW_TAU => start::FILTER_YAW_TAU,
        vr::FILTER_GROUND_SPEED_TAU => start::FILTER_GROUND_SPEED_TAU,
        vr::OUTER_LOOP_GRAVITY => start::OUTER_LOOP_GRAVITY,
        vr::GOVERNOR_OMEGA_REF => start::GOVERNOR_OMEGA_REF,
        vr::LIMITS_STICK_MIN => start::LIMITS_STICK_MIN,
        vr::LIMITS_STICK_MAX => start::LIMITS_STICK_MAX,
        vr::HEALTH_SATURATION_TIME => start::HEALTH_SATURATION_TIME,
        vr::HEALTH_ATTITUDE_ERROR => start::HEALTH_ATTITUDE_ERROR,
        vr::HEALTH_VERTICAL_SPEED_ERROR => start::HEALTH_VERTICAL_SPEED_ERROR,
        vr::HEALTH_YAW_RATE_ERROR => start::HEALTH_YAW_RATE_ERROR,
        vr::HEALTH_GROUND_SPEED_ERROR => start::HEALTH_GROUND_SPEED_ERROR,
        vr::HEALTH_AIRSPEED_MARGIN => start::HEALTH_AIRSPEED_MARGIN,
        vr::HEALTH_RADIUS_MARGIN => start::HEALTH_RADIUS_MARGIN,
        _ => return None,
    })
}
