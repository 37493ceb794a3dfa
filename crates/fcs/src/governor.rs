//! RPM governor: throttle from a PI on the rotor-speed error plus collective feed-forward,
//! `throttle = trim + K_P e + K_I int e + K_C (collective - trim collective)`,
//! `e = Omega_ref - Omega` (rad/s), throttle and collective in %.

use crate::gains::GovernorGains;

/// Unlimited throttle (%).
#[must_use]
pub fn throttle_pct(
    g: &GovernorGains,
    trim_throttle_pct: f64,
    error_rad_per_s: f64,
    integral_rad: f64,
    delta_collective_pct: f64,
) -> f64 {
    trim_throttle_pct
        + g.kp_pct_per_rad_per_s * error_rad_per_s
        + g.ki_pct_per_rad * integral_rad
        + g.kc * delta_collective_pct
}
