//! The rigid-body state of a steady flight condition: velocities from airspeed, flight-path
//! angle and sideslip; rates from the turn rate (steady coordinated-or-not turn, Euler rates
//! phi_dot = theta_dot = 0).

use crate::Vec3;

use super::model::*;
use crate::state::body::LEN as BODY_LEN;

/// Angle of attack for which the velocity (airspeed V, sideslip beta) at attitude (phi, theta)
/// climbs at flight-path angle gamma:
/// `sin gamma = cos beta (sin theta cos alpha - cos phi cos theta sin alpha) - sin beta sin phi cos theta`.
/// Returns `None` if no such alpha exists.
pub fn angle_of_attack_rad(gamma: f64, beta: f64, phi: f64, theta: f64) -> Option<f64> {
    let k = (gamma.sin() + beta.sin() * phi.sin() * theta.cos()) / beta.cos();
    let (a, b) = (theta.sin(), phi.cos() * theta.cos());
    let r = a.hypot(b);
    if r == 0.0 || (k / r).abs() > 1.0 {
        return None;
    }
    Some((k / r).acos() - b.atan2(a))
}

/// Body state of the condition (position: the NED origin, at the reference altitude), in the
/// order of [`BODY_NAMES`]: airspeed in m/s, angles in rad, turn rate (Euler psi_dot) in rad/s.
/// `None` if no angle of attack gives the flight-path angle at that attitude (see
/// [`angle_of_attack_rad`]); at zero airspeed the velocities are zero.
pub fn body_state(
    airspeed_m_per_s: f64,
    gamma_rad: f64,
    beta_rad: f64,
    phi_rad: f64,
    theta_rad: f64,
    heading_rad: f64,
    turn_rate_rad_per_s: f64,
) -> Option<[f64; BODY_LEN]> {
    let mut b = [0.0; BODY_LEN];
    if airspeed_m_per_s > 0.0 {
        let alpha = angle_of_attack_rad(gamma_rad, beta_rad, phi_rad, theta_rad)?;
        b[U] = airspeed_m_per_s * alpha.cos() * beta_rad.cos();
        b[V] = airspeed_m_per_s * beta_rad.sin();
        b[W] = airspeed_m_per_s * alpha.sin() * beta_rad.cos();
    }
    let (sf, cf) = phi_rad.sin_cos();
    let (st, ct) = theta_rad.sin_cos();
    b[P] = -turn_rate_rad_per_s * st;
    b[Q] = turn_rate_rad_per_s * sf * ct;
    b[R] = turn_rate_rad_per_s * cf * ct;
    b[PHI] = phi_rad;
    b[THETA] = theta_rad;
    b[PSI] = heading_rad;
    // The NED origin is at the reference altitude (the vehicle's convention), so the trim
    // point sits at down = 0 and the altitude travels in the atmosphere.
    b[DOWN] = 0.0;
    Some(b)
}

/// Steady hub accelerations: no angular acceleration; specific force = omega x V - g (body);
/// rotor speed constant (the periodic orbit freezes it, and at trim its rate is zero).
pub fn steady_acceleration(body: &[f64; BODY_LEN], g_m_per_s2: f64) -> HubAcceleration {
    let v = Vec3::new(body[U], body[V], body[W]);
    let w = Vec3::new(body[P], body[Q], body[R]);
    let (sf, cf) = body[PHI].sin_cos();
    let (st, ct) = body[THETA].sin_cos();
    let g_body = g_m_per_s2 * Vec3::new(-st, sf * ct, cf * ct);
    HubAcceleration {
        omega_dot_body_rad_per_s2: Vec3::zeros(),
        specific_force_body_m_per_s2: w.cross(&v) - g_body,
        rotor_omega_dot_rad_per_s2: 0.0,
    }
}
