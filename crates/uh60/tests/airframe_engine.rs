//! The fitted engine against the NASA TM-100991 (Ballin 1988) numbers it was fitted to.
//! Tolerances are the fit quality stated in docs/engine_fit.md.

use uh60::engine::{Engine, EngineState};
use uh60::units::{HP_TO_W, LB_TO_KG};

const LBH: f64 = LB_TO_KG / 3600.0;
/// TM-100991 Table B.1: fuel flow per engine (lb/h), power per engine (hp); Figs. B1/B3/B5:
/// NG time constant (s), for hover, 80 kt, 80 kt descent.
const WF_LB_H: [f64; 3] = [476.3, 349.3, 267.7];
const HP: [f64; 3] = [911.1, 552.6, 302.6];
const TAU_NG_S: [f64; 3] = [0.371, 0.448, 0.551];

#[test]
fn steady_power_at_the_three_trims() {
    let e = Engine::t700_pair().unwrap();
    for (wf, hp) in WF_LB_H.iter().zip(HP) {
        let p = e.steady_power_w(2.0 * wf * LBH) / HP_TO_W / 2.0;
        // Fit quality stated in docs/engine_fit.md: a straight line through the three trims,
        // residuals within 8 hp per engine (0.9 % of hover power).
        assert!(
            (p - hp).abs() < 8.0,
            "power at {wf} lb/h: {p} hp vs {hp} hp"
        );
    }
    // Engine torque at the power-turbine shaft (Table B.1: 229.0, 138.9, 76.06 ft lbf per engine
    // at NP 20,895 rpm), from the model's main-rotor-shaft torque of both engines at
    // Omega = 27.0 * 20895 / 20900 rad/s. Tolerance: the 8 hp power residual at 20,895 rpm,
    // 8 * 550 / 2188.1 = 2.0 ft lbf.
    let q_pt = [229.0, 138.9, 76.06];
    let np_rad_s = 20_895.0 * std::f64::consts::TAU / 60.0;
    let omega_mr = 27.0 * 20_895.0 / 20_900.0;
    for (wf, q) in WF_LB_H.iter().zip(q_pt) {
        let chi = 2.0 * wf * LBH;
        let q_mr = e.steady_power_w(chi) / omega_mr;
        let q_model_ft_lbf = q_mr / 2.0 / (np_rad_s / omega_mr) / uh60::units::FT_LBF_TO_N_M;
        assert!(
            (q_model_ft_lbf - q).abs() < 2.0,
            "PT torque at {wf} lb/h: {q_model_ft_lbf} vs {q}"
        );
    }
}

#[test]
fn engine_lag_is_the_ng_time_constant() {
    let e = Engine::t700_pair().unwrap();
    for (wf, tau) in WF_LB_H.iter().zip(TAU_NG_S) {
        let chi = 2.0 * wf * LBH;
        // Eigenvalue of the torque state from a numerical derivative of the model itself
        // (rotor speed fixed by a huge inertia).
        let x = EngineState {
            omega_rad_per_s: 27.0,
            fuel_flow_kg_per_s: chi,
            engine_torque_nm: 50_000.0,
        };
        let mut x2 = x;
        x2.engine_torque_nm += 1.0;
        let d1 = e.derivatives(&x, 50.0, 0.0, 1e12, 0.0).engine_torque_nm;
        let d2 = e.derivatives(&x2, 50.0, 0.0, 1e12, 0.0).engine_torque_nm;
        let tau_model = -1.0 / (d2 - d1);
        // Stated fit quality: tau = tau0 + tau1 / fuel flow, residuals within 0.005 s.
        assert!(
            (tau_model - tau).abs() < 0.005,
            "tau at {wf} lb/h: {tau_model} vs {tau}"
        );
    }
}

#[test]
fn rotor_speed_balance_and_throttle_inverse() {
    let e = Engine::t700_pair().unwrap();
    // Hover trim of TM-100991: main-rotor torque 32,865 ft lbf at 27.0 rad/s.
    let omega = 27.0;
    let power = 2.0 * 911.1 * HP_TO_W;
    let x = e.steady_state(omega, power);
    let thr = e.throttle_for_power_pct(power);
    assert!((0.0..=100.0).contains(&thr));
    assert!((e.fuel_command_kg_per_s(thr) - x.fuel_flow_kg_per_s).abs() < 1e-12);
    let d = e.derivatives(&x, thr, power / omega, 10_000.0, 0.0);
    assert!(d.omega_rad_per_s.abs() < 1e-9);
    assert!(d.fuel_flow_kg_per_s.abs() < 1e-9);
    assert!(d.engine_torque_nm.abs() < 1e-6);
    // A 10 % larger load decelerates the rotor at dQ / I (closed form).
    let d = e.derivatives(&x, thr, 1.1 * power / omega, 10_000.0, 0.0);
    assert!((d.omega_rad_per_s + 0.1 * power / omega / 10_000.0).abs() < 1e-9);
    // Growing inertia at constant angular momentum: I dOmega/dt = -dI/dt Omega.
    let d = e.derivatives(&x, thr, power / omega, 10_000.0, 100.0);
    assert!((d.omega_rad_per_s + 100.0 * omega / 10_000.0).abs() < 1e-9);
}
