//! Yaw damping N_r and pedal power N_ped at the trimmed 0, 80 and 160 kt points (16,000 lb, sea
//! level, the reduced-model validation conditions): where the yaw-rate and pedal derivatives come
//! from, and what they become with J-GenHel's treatment of the tail-rotor inflow.
//!
//! Checks against independent numbers:
//! - the model's tail-rotor thrust derivatives dT/dr and dT/dped (finite differences of the whole
//!   vehicle evaluation) against closed-form blade-element momentum theory (Bailey's thrust
//!   expansion, uniform momentum inflow, delta3 on the thrust) for the same rotor, with the rotor
//!   data typed in from `data/uh60a_genhel_parameters.toml` and the operating point (C_T, blade
//!   pitch, tip speed, advance ratio) read from the trim;
//! - the pedal gearing against J-GenHel's mixer chain (its constants multiplied out here);
//! - the yaw and roll moments of the tail rotor about the CG against `T cos(cant) x arm`.
//!
//! Then the breakdown: yaw acceleration per yaw rate from each component (single evaluation,
//! flap and inflow held) and the reduced model's N_r, and the closed-form thrust derivatives with
//! the tail-rotor inflow held at trim (J-GenHel's 8-state models truncate its tail-rotor inflow
//! state: `ModRed8.jl` residualises states 13-31 only, state 37 is the tail-rotor inflow).
//! Run with `--nocapture` to see the table (`docs/airframe.md`, "Yaw damping against J-GenHel").

use std::f64::consts::PI;
use uh60::linearize::{linearize, LinearizeOptions};
use uh60::trim::{trim, LateralConstraint, TrimOptions, TrimRequest, TrimResult};
use uh60::units::{DEG_TO_RAD, FT_TO_M, IN_TO_M, KT_TO_M_PER_S, LBF_TO_N};
use uh60::vehicle::{AccelEstimate, Controls, Environment, Vehicle, VehicleConfig, VehicleState};
use uh60::Sticks;
use uh60::Vec3;

// Tail-rotor data, `data/uh60a_genhel_parameters.toml` [tail_rotor] (J-GenHel / TM-85890).
const NB: f64 = 4.0;
const RADIUS_M: f64 = 5.5 * FT_TO_M;
const CHORD_M: f64 = 0.81 * FT_TO_M;
const LIFT_SLOPE_PER_RAD: f64 = 5.73;
const TIP_LOSS: f64 = 0.92;
const TWIST_RAD: f64 = -17.2 * DEG_TO_RAD;
/// DELTTR * TD3TR: blade pitch falls by this many degrees per pound of thrust.
const DELTA3_DEG_PER_LB: f64 = 0.001455 * 0.700_207_5;
const CANT_RAD: f64 = 20.0 * DEG_TO_RAD;
const GEAR_TR_TO_MR: f64 = 4.6156;
const HUB_FS_IN: f64 = 732.0;
const HUB_WL_IN: f64 = 324.7;
/// J-GenHel 16,000 lb CG (`[mass_properties]` genhel_16000).
const CG_FS_IN: f64 = 358.0;
const CG_WL_IN: f64 = 248.2;
/// J-GenHel's pedal chain `[controls.jgenhel_mixer]`: PERC2IN * LNKGAIN * MIXGAIN * TRGAIN.
const JG_PEDAL_DEG_PER_PCT: f64 = 0.0538 * 0.3780 * 1.6043 * -9.142;
const GENHEL_RADIUS_FT: f64 = 26.83;

/// Tail-rotor operating point from the trim.
struct OperatingPoint {
    ct: f64,
    /// Blade root pitch seen by the blades (bias and delta3 included), rad.
    theta_rad: f64,
    mu2: f64,
    /// rho A (Omega R)^2 times the fin blockage, N per unit C_T.
    force_scale_n: f64,
}

/// Closed-form thrust derivatives `dC_T/d(mu_z)`, `dC_T/d(mu^2)` and `dC_T/d(theta_a)`
/// (theta_a: mixer + bias).
#[derive(Debug, Clone, Copy)]
struct CtDerivatives {
    mu_z: f64,
    mu2: f64,
    theta_a: f64,
}

fn solidity() -> f64 {
    NB * CHORD_M / (PI * RADIUS_M)
}

/// Bailey's thrust factors `(B^2/2 + mu^2/4, B^3/3 + B mu^2/2)`.
fn bailey(mu2: f64) -> (f64, f64, f64) {
    let b = TIP_LOSS;
    (
        b * b / 2.0 + mu2 / 4.0,
        b.powi(3) / 3.0 + b * mu2 / 2.0,
        b.powi(4) / 4.0 + b * b * mu2 / 4.0,
    )
}

/// Uniform momentum inflow solved with the thrust (the model's formulation: inflow residualised)
/// and with the inflow held (J-GenHel's reduced models; its delta3 pitch still follows the
/// steady-state thrust of its inner iteration, `GenHel.jl`, tail-rotor section).
fn closed_form(op: &OperatingPoint) -> (CtDerivatives, CtDerivatives, f64, f64) {
    let g = LIFT_SLOPE_PER_RAD * solidity() / 2.0;
    let (bt31, bt32, bt33) = bailey(op.mu2);
    // Bailey: C_T = g (lambda bt31 + theta bt32 + tw bt33) gives lambda; momentum gives lambda_i.
    let lambda = (op.ct / g - op.theta_rad * bt32 - TWIST_RAD * bt33) / bt31;
    let v = (op.mu2 + lambda * lambda).sqrt();
    let lambda_i = op.ct / (2.0 * v);
    let kc = DELTA3_DEG_PER_LB * DEG_TO_RAD / LBF_TO_N * op.force_scale_n;
    // Momentum C_T = 2 lambda_i V: dC_T = M d(lambda_i) + P d(mu_z) + Q d(mu^2).
    let p = 2.0 * lambda_i * lambda / v;
    let m = 2.0 * v - p;
    let q = lambda_i / v;
    // Bailey: dC_T = g [bt31 (d mu_z - d lambda_i) + bt32 (d theta_a - kc dC_T) + e d(mu^2)].
    let e = lambda / 4.0 + op.theta_rad * TIP_LOSS / 2.0 + TWIST_RAD * TIP_LOSS.powi(2) / 4.0;
    let den = 1.0 + g * bt31 / m + g * bt32 * kc;
    let steady = CtDerivatives {
        mu_z: g * bt31 * (1.0 + p / m) / den,
        mu2: (g * e + g * bt31 * q / m) / den,
        theta_a: g * bt32 / den,
    };
    // Inflow held; the delta3 pitch follows the steady thrust.
    let held = CtDerivatives {
        mu_z: g * bt31 - g * bt32 * kc * steady.mu_z,
        mu2: g * e - g * bt32 * kc * steady.mu2,
        theta_a: g * bt32 - g * bt32 * kc * steady.theta_a,
    };
    (steady, held, lambda, lambda_i)
}

/// Air velocity of the tail-rotor hub at the trim (body axes), built as GenHel builds it (and the
/// vehicle: `TailRotor::inflow_velocity_m_per_s`): the CG air velocity with the fin q ratio on u and
/// w and the sidewash / downwash angles, plus the main-rotor wash at the fuselage (GenHel's EKXF /
/// EKZF factors times the rotor's induced velocity) and the rotation term. The tables are the
/// interference module's; nothing of the tail rotor's own code is used.
fn hub_air_velocity(v: &Vehicle, x: &VehicleState, o: &uh60::vehicle::VehicleOutputs) -> Vec3 {
    let b = &x.body;
    let v_air = Vec3::new(b.u, b.v, b.w);
    let i = v.interference();
    let (alpha_wf, psi_wf) = uh60::fuselage::alpha_psi_deg(v_air);
    let eta = i.fin_q_ratio.eval(psi_wf).max(0.0).sqrt();
    let sigma = i.fin_sidewash_deg.eval(psi_wf) * DEG_TO_RAD;
    let eps = i.stab_downwash_deg.eval(alpha_wf) * DEG_TO_RAD;
    let wash = i.wash(o.wake_skew_rad, o.beta1c_rad, o.induced_velocity_m_per_s);
    let r_tr = Vec3::new(
        -(HUB_FS_IN - CG_FS_IN) * IN_TO_M,
        0.0,
        -(HUB_WL_IN - CG_WL_IN) * IN_TO_M,
    );
    Vec3::new(
        v_air.x * eta,
        (v_air.y - v_air.x * sigma) * eta,
        (v_air.z - v_air.x * eps) * eta,
    ) + wash
        .fuselage
        .velocity_increment_m_per_s(wash.induced_velocity_m_per_s)
        + Vec3::new(b.p, b.q, b.r).cross(&r_tr)
}

/// Fin lift-curve slope per rad, `empennage_aero_genhel.csv` fin_cl: (0.16 - (-0.28)) / 10 deg,
/// linear from -5 to +5 deg, and its drag there (0.018 at 0 deg).
const FIN_LIFT_SLOPE_PER_RAD: f64 = 0.044 / DEG_TO_RAD;
const FIN_CD0: f64 = 0.018;
const FIN_AREA_M2: f64 = 32.3 * FT_TO_M * FT_TO_M;
const FIN_FS_IN: f64 = 695.0;

/// Fin air velocity (body axes) as GenHel builds it: u and w through the fin q ratio, the
/// sidewash on v, the main-rotor wash at the stabilator.
fn fin_air_velocity(v: &Vehicle, x: &VehicleState, o: &uh60::vehicle::VehicleOutputs) -> Vec3 {
    let b = &x.body;
    let v_air = Vec3::new(b.u, b.v, b.w);
    let i = v.interference();
    let (_, psi_wf) = uh60::fuselage::alpha_psi_deg(v_air);
    let eta = i.fin_q_ratio.eval(psi_wf).max(0.0).sqrt();
    let sigma = i.fin_sidewash_deg.eval(psi_wf) * DEG_TO_RAD;
    let wash = i.wash(o.wake_skew_rad, o.beta1c_rad, o.induced_velocity_m_per_s);
    Vec3::new(v_air.x * eta, v_air.y - v_air.x * sigma, v_air.z * eta)
        + wash
            .stabilator
            .velocity_increment_m_per_s(wash.induced_velocity_m_per_s)
}

fn env_for(t: &TrimResult) -> Environment {
    Environment {
        altitude_m: t.request.altitude_m,
        ..Environment::sea_level()
    }
}

/// Central difference of `f` over the yaw rate (`dr` rad/s) and the pedal (`dp` %).
fn central<F: Fn(&VehicleState, &Controls) -> f64>(
    f: F,
    x: &VehicleState,
    u: &Controls,
    dr: f64,
    dp: f64,
) -> (f64, f64) {
    let (mut xp, mut xm) = (*x, *x);
    xp.body.r += dr;
    xm.body.r -= dr;
    let (mut up, mut um) = (*u, *u);
    up.sticks.pedal += dp;
    um.sticks.pedal -= dp;
    (
        (f(&xp, u) - f(&xm, u)) / (2.0 * dr),
        (f(x, &up) - f(x, &um)) / (2.0 * dp),
    )
}

fn trims(v: &Vehicle) -> Vec<(f64, TrimResult)> {
    let mut out = Vec::new();
    let mut opts = TrimOptions::default();
    for kt in [0.0, 40.0, 80.0, 120.0, 160.0] {
        let req = |zero_bank: bool| {
            let mut r = TrimRequest::level(kt * KT_TO_M_PER_S, 0.0, GENHEL_RADIUS_FT * FT_TO_M);
            if zero_bank {
                r.lateral = LateralConstraint::ZeroBank;
            }
            r
        };
        let mut t = trim(v, &req(kt >= 60.0), &opts).unwrap();
        if !t.converged && kt >= 60.0 {
            // The validation report's fallback at 160 kt: zero sideslip, bank trimmed.
            t = trim(v, &req(false), &opts).unwrap();
        }
        assert!(t.converged, "{kt} kt: {}", t.message);
        opts.initial_sticks_pct = t.inputs.sticks.flight();
        opts.initial_theta_rad = t.theta_rad;
        if kt != 40.0 && kt != 120.0 {
            out.push((kt, t));
        }
    }
    out
}

#[test]
fn pedal_gearing_is_jgenhel_mixer_chain() {
    let v = Vehicle::new(&VehicleConfig::genhel_16000()).unwrap();
    let stick = |ped: f64| Sticks::new(50.0, 50.0, 50.0, ped, 0.0);
    let d = (v.mixer().pitch(&stick(60.0)).theta0_tr_rad
        - v.mixer().pitch(&stick(40.0)).theta0_tr_rad)
        / 20.0
        / DEG_TO_RAD;
    // The mixer's affine table is the chain rounded to 5 digits: 1e-4 relative.
    assert!(
        ((d - JG_PEDAL_DEG_PER_PCT) / JG_PEDAL_DEG_PER_PCT).abs() < 1e-4,
        "{d} vs {JG_PEDAL_DEG_PER_PCT} deg/%"
    );
}

#[test]
fn yaw_derivatives_breakdown() {
    let cfg = VehicleConfig::genhel_16000();
    let v = Vehicle::new(&cfg).unwrap();
    // Rotor speed held (J-GenHel has no rotor-speed state and feeds its rotor Omega_dot = 0):
    // the same trim linearised without the rotor-speed-rate reaction.
    let mut cfg_held_rpm = cfg;
    cfg_held_rpm.components.engine = false;
    let v_held_rpm = Vehicle::new(&cfg_held_rpm).unwrap();
    let x_tr = -(HUB_FS_IN - CG_FS_IN) * IN_TO_M;
    let z_tr = -(HUB_WL_IN - CG_WL_IN) * IN_TO_M;
    let (ixx, izz, ixz) = (cfg.ixx_kg_m2, cfg.izz_kg_m2, cfg.ixz_kg_m2);
    let det = ixx * izz - ixz * ixz;
    // Yaw acceleration of a roll and a yaw moment (rigid airframe, blades excluded).
    let rdot = |l: f64, n: f64| (ixz * l + ixx * n) / det;
    let dped_rad = JG_PEDAL_DEG_PER_PCT * DEG_TO_RAD;
    println!(
        "kt | dT/dr model, closed, held N s | dT/dped model, closed, held N/% | lambda_i | \
         rdot/r: TR, fin, MR, fus, total(eval), reduced | N_ped: TR(eval), reduced | \
         rotor speed held N_r, N_ped | + TR inflow held N_r, N_ped"
    );
    for (kt, t) in trims(&v) {
        let x = t.vehicle_state();
        let u = t.vehicle_controls();
        let env = env_for(&t);
        let eval = |x: &VehicleState, u: &Controls| {
            let mut acc = AccelEstimate::steady(&x.body);
            v.evaluate(x, u, &env, &mut acc).outputs
        };
        let o = eval(&x, &u);
        let (dr, dp) = (1e-3, 0.05);
        let (dt_dr, dt_dped) = central(|x, u| eval(x, u).tail_rotor_thrust_n, &x, &u, dr, dp);
        let comp = |pick: fn(&uh60::vehicle::LoadBreakdown) -> uh60::Vec3| {
            central(
                move |x, u| {
                    let m = pick(&eval(x, u).loads);
                    rdot(m.x, m.z)
                },
                &x,
                &u,
                dr,
                dp,
            )
        };
        let (tr_r, tr_ped) = comp(|l| l.tail_rotor.moment_nm);
        let (fin_r, _) = comp(|l| l.fin.moment_nm);
        let (mr_r, _) = comp(|l| l.main_rotor.moment_nm);
        let (fus_r, _) = comp(|l| l.fuselage.moment_nm);
        let (fin_n_r, _) = central(|x, u| eval(x, u).loads.fin.moment_nm.z, &x, &u, dr, dp);
        let (tot_r, _) = central(
            |x, u| eval(x, u).omega_dot_body_rad_per_s2.z,
            &x,
            &u,
            dr,
            dp,
        );

        // Operating point from the trim.
        let omega_tr = o.rotor_speed_rad_per_s * GEAR_TR_TO_MR;
        let tip = omega_tr * RADIUS_M;
        let rho = o.density_kg_per_m3;
        let airspeed_kt = o.airspeed_m_per_s / KT_TO_M_PER_S;
        let blockage = if airspeed_kt < 30.0 {
            0.1 * (airspeed_kt / 30.0).powi(2) + 0.9
        } else {
            1.0
        };
        let force_scale_n = rho * PI * RADIUS_M * RADIUS_M * tip * tip * blockage;
        // Shaft axes: x aft-to-fore as the body, z along the canted shaft opposite the thrust
        // (thrust to starboard and up by the cant).
        let vh = hub_air_velocity(&v, &x, &o);
        let (sc, cc) = CANT_RAD.sin_cos();
        let v_inplane_y = sc * vh.y + cc * vh.z;
        let v_axial = -cc * vh.y + sc * vh.z;
        let op = OperatingPoint {
            ct: o.tail_rotor_thrust_n / force_scale_n,
            theta_rad: o.tail_rotor_blade_pitch_rad,
            mu2: (vh.x.powi(2) + v_inplane_y.powi(2)) / tip.powi(2),
            force_scale_n,
        };
        let mu_z = v_axial / tip;
        let (steady, held, lambda, lambda_i) = closed_form(&op);
        // The trim's thrust and pitch with Bailey's expansion and momentum give the axial inflow;
        // it must equal the hub's own axial velocity (1e-4 of the tip speed: the closed-form
        // tail rotor and the model agree at the operating point, not only in its slopes).
        assert!(
            (lambda + lambda_i - mu_z).abs() < 1e-4,
            "{kt} kt: mu_z {mu_z} from the hub velocity, {} from the thrust",
            lambda + lambda_i
        );
        // Yaw rate moves the hub sideways by x_tr r: cos(cant) of it along the shaft, sin(cant)
        // in the disk plane, where it adds to the in-plane main-rotor wash (first order in mu^2).
        let dmuz_dr = -cc * x_tr / tip;
        let dmu2_dr = 2.0 * (v_inplane_y / tip) * (sc * x_tr / tip);
        let per_r = |d: &CtDerivatives| (d.mu_z * dmuz_dr + d.mu2 * dmu2_dr) * op.force_scale_n;
        let cf_dr = per_r(&steady);
        let held_dr = per_r(&held);
        let cf_dped = steady.theta_a * dped_rad * op.force_scale_n;
        let held_dped = held.theta_a * dped_rad * op.force_scale_n;

        let lin = linearize(&v, &t, &LinearizeOptions::default()).unwrap();
        let red = &lin.reduced;
        let n_r = red.a_by_name("r", "r").unwrap();
        let n_r_full = lin.full.a_by_name("r", "r").unwrap();
        let l_r = red.a_by_name("p", "r").unwrap();
        // Yaw acceleration split into the part of the rolling moment (through I_xz) and of the
        // yawing moment: [L; N] = I [pdot; rdot] per unit r.
        let split = |pdot: f64, rdot_: f64| {
            let l = ixx * pdot - ixz * rdot_;
            let n = izz * rdot_ - ixz * pdot;
            (ixz * l / det, ixx * n / det)
        };
        let (model_l_part, model_n_part) = split(l_r, n_r);
        let jg = uh60::data::JGENHEL_RATE_DERIVATIVES
            .lines()
            .filter_map(|line| {
                let f: Vec<&str> = line.split(',').collect();
                (f.len() == 5 && f[0].parse::<f64>().ok() == Some(kt))
                    .then(|| (f[1].to_string(), f[4].parse::<f64>().unwrap()))
            })
            .collect::<Vec<_>>();
        let jg_of = |row: &str| jg.iter().find(|(r, _)| r == row).map(|(_, x)| *x).unwrap();
        let (jg_l_part, jg_n_part) = split(jg_of("pdot"), jg_of("rdot"));
        let j_blades = v
            .main_rotor()
            .polar_inertia_kg_m2(GENHEL_RADIUS_FT * FT_TO_M);
        let b = &red.input_group("controls").unwrap().b;
        let n_ped = b[(red.state_index("r").unwrap(), 3)];
        let lin_rpm = linearize(&v_held_rpm, &t, &LinearizeOptions::default()).unwrap();
        let red_rpm = &lin_rpm.reduced;
        let n_r_rpm = red_rpm.a_by_name("r", "r").unwrap();
        let n_ped_rpm =
            red_rpm.input_group("controls").unwrap().b[(red_rpm.state_index("r").unwrap(), 3)];
        // J-GenHel-like: rotor speed held and the tail rotor's thrust derivative with its inflow
        // held; the extra tail-rotor moment scaled as the reduction scales the evaluation's yaw
        // acceleration (the blades' yaw inertia joins the airframe's).
        let k = n_r_rpm / tot_r;
        let n_r_held = n_r_rpm + k * tr_r * (held_dr / dt_dr - 1.0);
        let n_ped_held = n_ped_rpm + k * tr_ped * (held_dped / dt_dped - 1.0);
        println!(
            "{kt:.0} | {dt_dr:.0}, {cf_dr:.0}, {held_dr:.0} | {dt_dped:.1}, {cf_dped:.1}, \
             {held_dped:.1} | {lambda_i:.4} | {tr_r:.3}, {fin_r:.3}, {mr_r:.3}, {fus_r:.3}, \
             {tot_r:.3}, {n_r:.3} | {tr_ped:.4}, {n_ped:.4} | rpm held {n_r_rpm:.3}, \
             {n_ped_rpm:.4} | held-inflow {n_r_held:.3}, {n_ped_held:.4}"
        );
        println!(
            "   full-model N_r {n_r_full:.3}; reduced/evaluation {:.3}, I_zz/(I_zz + J_blades) \
             {:.3}; N_r from L (I_xz) and from N: model {model_l_part:.3} + {model_n_part:.3}, \
             J-GenHel {jg_l_part:.3} + {jg_n_part:.3}",
            n_r / tot_r,
            izz / (izz + j_blades)
        );
        println!(
            "   C_T {:.5}, theta {:.2} deg, mu^2 {:.4}, hub v {:.2} {:.2} {:.2} m/s, T {:.0} N, \
             Omega_TR {omega_tr:.2} rad/s",
            op.ct,
            op.theta_rad / DEG_TO_RAD,
            op.mu2,
            vh.x,
            vh.y,
            vh.z,
            o.tail_rotor_thrust_n
        );
        // The model's derivatives are the closed form's: 2 % (in-plane velocity approximated
        // above, finite-difference steps; the solution itself is converged to rounding).
        assert!(
            ((dt_dr - cf_dr) / cf_dr).abs() < 0.02,
            "{kt} kt dT/dr {dt_dr} vs {cf_dr}"
        );
        assert!(
            ((dt_dped - cf_dped) / cf_dped).abs() < 0.02,
            "{kt} kt dT/dped {dt_dped} vs {cf_dped}"
        );
        // The tail rotor's yaw and roll acceleration per thrust: thrust T (0, cos c, -sin c)
        // at (x_tr, 0, z_tr) gives N = x_tr T cos c, L = -z_tr T cos c; the shaft torque adds
        // its own share (rotor torque changes with thrust), bounded here at 10 %.
        let per_thrust = rdot(-z_tr * CANT_RAD.cos(), x_tr * CANT_RAD.cos());
        assert!(
            ((tr_r - per_thrust * dt_dr) / (per_thrust * dt_dr)).abs() < 0.10,
            "{kt} kt TR rdot/r {tr_r} vs thrust-only {}",
            per_thrust * dt_dr
        );
        if kt > 0.0 {
            // Fin: side force -q S (a + c_d0) beta with beta = v_f / u_f, and r x_f of side
            // velocity, so dN/dr = -(rho/2) |V_f|^2 / u_f S (a + c_d0) x_f^2. 5 %: the fin's
            // angle at trim is within the table's linear range; c_d changes with angle.
            let vf = fin_air_velocity(&v, &x, &o);
            let x_f = -(FIN_FS_IN - CG_FS_IN) * IN_TO_M;
            let expected = -0.5 * rho * vf.norm_squared() / vf.x
                * FIN_AREA_M2
                * (FIN_LIFT_SLOPE_PER_RAD + FIN_CD0)
                * x_f
                * x_f;
            println!("   fin dN/dr {fin_n_r:.0} N m s, closed form {expected:.0}");
            assert!(
                ((fin_n_r - expected) / expected).abs() < 0.05,
                "{kt} kt fin dN/dr {fin_n_r} vs {expected}"
            );
        }
    }
}
