//! Outer loop (translational rate command / position hold): inversion of the 2x2 translational
//! model `d/dt [dV_X dV_Y] = A_TRC [dV_X dV_Y] + B_TRC [dphi dtheta]`, `B_TRC = [[0 -g],[g 0]]`
//! (a nose-down pitch accelerates forward, a right roll accelerates right), `C_TRC = I`.

use nalgebra::{Matrix2, Vector2};

/// `[dphi_cmd, dtheta_cmd] = B_TRC^-1 (nu - A_TRC dV)` for pseudo-commands
/// `nu = [nu_VX, nu_VY]` (m/s^2) and ground-speed increments `dv` (m/s).
#[must_use]
pub fn attitude_commands(
    a_trc: &Matrix2<f64>,
    gravity_m_per_s2: f64,
    nu: &Vector2<f64>,
    dv_m_per_s: &Vector2<f64>,
) -> Vector2<f64> {
    let rhs = nu - a_trc * dv_m_per_s;
    // B_TRC^-1 = [[0 1/g],[-1/g 0]]: dphi = rhs_Y / g, dtheta = -rhs_X / g.
    Vector2::new(rhs[1] / gravity_m_per_s2, -rhs[0] / gravity_m_per_s2)
}
