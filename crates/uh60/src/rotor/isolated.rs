//! The rotor on its own, on a hub that moves as prescribed (constant inputs): a fixed-step RK4
//! integrator and revolution averages. Used by the convergence study, the validation tests and
//! the benchmark; the vehicle has its own integrator.

use std::f64::consts::TAU;

use super::main_rotor::wrap_azimuth;
use super::{MainRotor, RotorInputs, RotorOutput, RotorState};

/// x + h dx, componentwise.
#[must_use]
pub fn add_scaled(x: &RotorState, dx: &RotorState, h: f64) -> RotorState {
    let mut y = *x;
    y.psi += h * dx.psi;
    for k in 0..4 {
        y.beta[k] += h * dx.beta[k];
        y.beta_dot[k] += h * dx.beta_dot[k];
    }
    for i in 0..3 {
        y.lambda[i] += h * dx.lambda[i];
    }
    y
}

/// One RK4 step of `dt` seconds at constant inputs; returns the outputs at the step start.
pub fn step_rk4(rotor: &MainRotor, x: &mut RotorState, u: &RotorInputs, dt: f64) -> RotorOutput {
    let o1 = rotor.evaluate(x, u);
    let k1 = o1.state_dot;
    let k2 = rotor.evaluate(&add_scaled(x, &k1, 0.5 * dt), u).state_dot;
    let k3 = rotor.evaluate(&add_scaled(x, &k2, 0.5 * dt), u).state_dot;
    let k4 = rotor.evaluate(&add_scaled(x, &k3, dt), u).state_dot;
    let mut y = *x;
    y.psi += dt / 6.0 * (k1.psi + 2.0 * k2.psi + 2.0 * k3.psi + k4.psi);
    for k in 0..4 {
        y.beta[k] += dt / 6.0 * (k1.beta[k] + 2.0 * k2.beta[k] + 2.0 * k3.beta[k] + k4.beta[k]);
        y.beta_dot[k] += dt / 6.0
            * (k1.beta_dot[k] + 2.0 * k2.beta_dot[k] + 2.0 * k3.beta_dot[k] + k4.beta_dot[k]);
    }
    for i in 0..3 {
        y.lambda[i] +=
            dt / 6.0 * (k1.lambda[i] + 2.0 * k2.lambda[i] + 2.0 * k3.lambda[i] + k4.lambda[i]);
    }
    y.psi = wrap_azimuth(y.psi);
    *x = y;
    o1
}

/// Outputs averaged over whole revolutions.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct RevolutionAverage {
    /// Mean thrust along the shaft (positive up), N.
    pub thrust_n: f64,
    /// Mean aerodynamic shaft torque (positive opposes rotation), N m.
    pub torque_nm: f64,
    /// Mean induced power, W.
    pub power_induced_w: f64,
    /// Mean profile power, W.
    pub power_profile_w: f64,
    /// Mean total shaft power Q Omega, W.
    pub power_total_w: f64,
    /// Mean coning beta0, rad.
    pub beta0_rad: f64,
    /// Mean beta1s (sin psi_b coefficient), rad.
    pub beta1s_rad: f64,
    /// Mean beta1c (cos psi_b coefficient), rad.
    pub beta1c_rad: f64,
    /// Mean Pitt-Peters states [lambda0, lambda1s, lambda1c] (normalised by Omega R).
    pub lambda: [f64; 3],
    /// Mean hub force (aerodynamic + blade inertial), body axes, N.
    pub hub_force_body_n: [f64; 3],
    /// Mean hub moment about the hub centre, body axes, N m.
    pub hub_moment_body_nm: [f64; 3],
}

/// Run `settle_revs` revolutions, then average `avg_revs` revolutions, with `steps_per_rev`
/// RK4 steps per revolution. `x` is left at the end state.
pub fn run_and_average(
    rotor: &MainRotor,
    x: &mut RotorState,
    u: &RotorInputs,
    steps_per_rev: usize,
    settle_revs: usize,
    avg_revs: usize,
) -> RevolutionAverage {
    let dt = TAU / u.omega_rad_per_s / steps_per_rev as f64;
    for _ in 0..settle_revs * steps_per_rev {
        step_rk4(rotor, x, u, dt);
    }
    let n = avg_revs * steps_per_rev;
    let mut a = RevolutionAverage::default();
    for _ in 0..n {
        let o = step_rk4(rotor, x, u, dt);
        a.thrust_n += o.thrust_n;
        a.torque_nm += o.torque_nm;
        a.power_induced_w += o.power_induced_w;
        a.power_profile_w += o.power_profile_w;
        a.power_total_w += o.power_total_w;
        a.beta0_rad += o.beta0_rad;
        a.beta1s_rad += o.beta1s_rad;
        a.beta1c_rad += o.beta1c_rad;
        for i in 0..3 {
            a.hub_force_body_n[i] += o.hub_loads_body.force_n[i];
            a.hub_moment_body_nm[i] += o.hub_loads_body.moment_nm[i];
        }
    }
    let s = 1.0 / n as f64;
    a.thrust_n *= s;
    a.torque_nm *= s;
    a.power_induced_w *= s;
    a.power_profile_w *= s;
    a.power_total_w *= s;
    a.beta0_rad *= s;
    a.beta1s_rad *= s;
    a.beta1c_rad *= s;
    for i in 0..3 {
        a.hub_force_body_n[i] *= s;
        a.hub_moment_body_nm[i] *= s;
    }
    a.lambda = x.lambda;
    a
}

/// Inputs for a rotor in steady flight at body velocity `v_body` (m/s), 1 g, sea level ISA.
#[must_use]
pub fn steady_inputs(
    rotor: &MainRotor,
    v_body_m_per_s: [f64; 3],
    theta0_rad: f64,
    theta1s_rad: f64,
    theta1c_rad: f64,
    radius_m: f64,
) -> RotorInputs {
    use crate::loads::Vec3;
    RotorInputs {
        hub_velocity_body_m_per_s: Vec3::new(
            v_body_m_per_s[0],
            v_body_m_per_s[1],
            v_body_m_per_s[2],
        ),
        omega_body_rad_per_s: Vec3::zeros(),
        omega_dot_body_rad_per_s2: Vec3::zeros(),
        hub_specific_force_body_m_per_s2: Vec3::new(0.0, 0.0, -crate::units::G0_M_PER_S2),
        theta0_rad,
        theta1s_rad,
        theta1c_rad,
        omega_rad_per_s: rotor.geometry().omega_nominal_rad_per_s,
        omega_dot_rad_per_s2: 0.0,
        radius_m,
        radius_dot_m_per_s: 0.0,
        rho_kg_per_m3: 1.225,
        speed_of_sound_m_per_s: 340.294,
    }
}
