//! The controller closed around the nonlinear vehicle library (no FMI): trim at 40 kt, build
//! the controller on the vehicle's own 8-state linearisation, then fly a radius retraction
//! 26.8 -> 22.8 ft (smooth ramp over 60 s from t = 30 s) with PI and with PII heave control,
//! and print the altitude loss, the worst ground-speed errors, the heading change and the
//! saturation count.
//!
//! `cargo run --release -p dynamic_inversion_fcs --example vehicle_closed_loop [-- DURATION_S [TARGET_FT [K_PSI]]]`
//! (defaults 180 s, 22.8 ft, the default heading gain; 31.5 ft is the extension case, K_PSI = 0
//! the pure PI yaw axis).

use fcs::inversion::heading_frame_velocity;
use fcs::{
    Commands, Controller, Gains, HeaveCompensator, Inputs, InversionModel, Measurements, Options,
};
use uh60::linearize::{linearize, LinearizeOptions};
use uh60::trim::{trim, TrimOptions, TrimRequest};
use uh60::units::{FT_TO_M, KT_TO_M_PER_S};
use uh60::vehicle::{AccelEstimate, Controls, Environment, Vehicle, VehicleConfig};

fn radius_m(t: f64, target_ft: f64) -> (f64, f64) {
    let (r0, r1, t0, dur) = (26.8 * FT_TO_M, target_ft * FT_TO_M, 30.0, 60.0);
    let s = ((t - t0) / dur).clamp(0.0, 1.0);
    let f = 0.5 * (1.0 - (std::f64::consts::PI * s).cos());
    let rate = if (0.0..1.0).contains(&s) && t > t0 {
        (r1 - r0) * 0.5 * std::f64::consts::PI * (std::f64::consts::PI * s).sin() / dur
    } else {
        0.0
    };
    (r0 + (r1 - r0) * f, rate)
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let duration_s: f64 = std::env::args().nth(1).map_or(Ok(180.0), |a| a.parse())?;
    let target_ft: f64 = std::env::args().nth(2).map_or(Ok(22.8), |a| a.parse())?;
    let gains = Gains {
        yaw_heading_gain_per_s: std::env::args()
            .nth(3)
            .map_or(Ok(Gains::default().yaw_heading_gain_per_s), |a| a.parse())?,
        ..Gains::default()
    };
    let vehicle = Vehicle::new(&VehicleConfig::study())?;
    let req = TrimRequest::level(40.0 * KT_TO_M_PER_S, 200.0 * FT_TO_M, 26.8 * FT_TO_M);
    let res = trim(&vehicle, &req, &TrimOptions::default())?;
    res.ensure_converged()?;
    let lin = linearize(&vehicle, &res, &LinearizeOptions::default())?;
    let model = InversionModel::from_linear_model(&lin.reduced)?;
    let trim_sticks = res.inputs.sticks;
    let env = Environment {
        altitude_m: req.altitude_m,
        ..Environment::sea_level()
    };
    for heave in [HeaveCompensator::Pi, HeaveCompensator::Pii] {
        let options = Options {
            heave,
            ..Options::default()
        };
        let mut c = Controller::new(model.clone(), gains, options)?;
        let mut x = res.state.to_vehicle_state();
        let mut acc = AccelEstimate::steady(&x.body);
        let h0 = -x.body.down_m;
        let psi0 = x.body.psi;
        let mut worst_dpsi = 0.0f64;
        let (vx0, vy0, _) =
            heading_frame_velocity(x.body.u, x.body.v, x.body.w, x.body.phi, x.body.theta);
        let h = 0.01;
        let sub = 3;
        let mut t = 0.0;
        let (mut worst_dh, mut t_worst, mut worst_vx, mut worst_vy) = (0.0f64, 0.0, 0.0f64, 0.0f64);
        let mut saturations = 0;
        let mut radius_now = res.inputs.radius_m;
        while t < duration_s - 1e-9 {
            let b = &x.body;
            let (vx, vy, vz) = heading_frame_velocity(b.u, b.v, b.w, b.phi, b.theta);
            // The heading-frame ground speeds from the body velocity and attitude (no wind).
            let inputs = Inputs {
                measurements: Measurements {
                    u_m_per_s: b.u,
                    v_m_per_s: b.v,
                    w_m_per_s: b.w,
                    p_rad_per_s: b.p,
                    q_rad_per_s: b.q,
                    r_rad_per_s: b.r,
                    phi_rad: b.phi,
                    theta_rad: b.theta,
                    psi_rad: b.psi,
                    ground_speed_longitudinal_m_per_s: vx,
                    ground_speed_lateral_m_per_s: vy,
                    ground_speed_vertical_m_per_s: vz,
                    altitude_m: env.altitude_m - b.down_m,
                    omega_rad_per_s: x.engine.omega_rad_per_s,
                    radius_m: radius_now,
                    airspeed_m_per_s: (b.u * b.u + b.v * b.v + b.w * b.w).sqrt(),
                },
                trim: trim_sticks,
                commands: Commands::default(),
                ..Inputs::default()
            };
            let report = c.step(&inputs, h)?;
            saturations += report.saturation_began.iter().filter(|&(_, s)| s).count();
            let (r, rdot) = radius_m(t + h / 2.0, target_ft);
            let u = Controls {
                sticks: report.output.sticks_pct,
                radius_m: r,
                radius_dot_m_per_s: rdot,
            };
            let out = vehicle.step_n(&mut x, &u, &env, &mut acc, h / sub as f64, sub);
            radius_now = out.radius_m;
            t += h;
            let dh = -x.body.down_m - h0;
            if dh.abs() > worst_dh.abs() {
                worst_dh = dh;
                t_worst = t;
            }
            let (vx, vy, _) =
                heading_frame_velocity(x.body.u, x.body.v, x.body.w, x.body.phi, x.body.theta);
            worst_vx = worst_vx.max((vx - vx0).abs());
            worst_vy = worst_vy.max((vy - vy0).abs());
            worst_dpsi = worst_dpsi.max(fcs::wrap_pi(x.body.psi - psi0).abs());
            if !(x.body.u.is_finite() && x.body.down_m.is_finite()) {
                return Err(format!("{heave:?}: diverged at t = {t} s").into());
            }
        }
        let final_dh = -x.body.down_m - h0;
        println!(
            "{heave:?}: largest altitude change {worst_dh:.3} m at {t_worst:.1} s, final {final_dh:.3} m; worst |dV_X| {worst_vx:.3} m/s, |dV_Y| {worst_vy:.3} m/s; heading change worst {:.3} deg, final {:.3} deg; rotor speed {:.3} rad/s; saturation episodes {saturations}",
            worst_dpsi.to_degrees(),
            fcs::wrap_pi(x.body.psi - psi0).to_degrees(),
            x.engine.omega_rad_per_s
        );
    }
    Ok(())
}
