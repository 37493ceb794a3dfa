//! Tail rotor: closed-form Bailey-type rotor (NACA Report 716) with uniform inflow.
//!
//! Thrust coefficient (tip loss B, advance ratio mu in the disk plane, inflow ratio
//! `lambda = mu_z - lambda_i` positive against the thrust):
//! `C_T = (a sigma / 2) [lambda (B^2/2 + mu^2/4) + theta (B^3/3 + B mu^2/2) + theta_tw (B^4/4 + B^2 mu^2/4)]`
//! and momentum `C_T = 2 lambda_i sqrt(mu^2 + lambda^2)`, solved for `lambda_i` with a fixed
//! number of Newton iterations (no allocation, no unbounded loop). The torque coefficient is
//! Bailey's, with the profile drag `c_d = d0 + d1 alpha + d2 alpha^2` and the Lock-number terms as in
//! GenHel (CR-166309; J-GenHel was read to see how the coefficients are combined).
//!
//! Pitch: `theta = theta_mixer + bias (5 deg) - k_delta3 T`, where the pitch-flap coupling
//! (delta3 = 35 deg) reduces the pitch with the thrust-proportional coning
//! (`k_delta3 = DELTTR tan delta3` deg per lb, GenHel). The coupling is solved together with the
//! inflow (it is linear in C_T). The fin blockage factor scales the thrust:
//! `f = 0.9 + 0.1 (V/30 kt)^2` below 30 kt, 1 above (J-GenHel BVTTR).
//!
//! Geometry: hub at FS 732.0, WL 324.7, BL 0 (choice and reason in
//! `data/project_airframe_estimates.toml`). The shaft is canted so that the thrust points to
//! starboard and 20 deg up: body force `T (0, cos 20, -sin 20)`.

use crate::data::{DataError, UH60A_GENHEL_PARAMETERS};
use crate::interference::{Interference, WashState};
use crate::loads::{Loads, Vec3};
use crate::units::{DEG_TO_RAD, FT_TO_M, KT_TO_M_PER_S, LBF_TO_N, SLUG_FT2_TO_KG_M2};
use nalgebra::Matrix3;
use serde::Deserialize;
use std::f64::consts::PI;

/// Most Newton iterations on the uniform inflow (4 to 6 reach rounding in hover and forward
/// flight; the loop stops there).
const INFLOW_ITERATIONS: usize = 12;

#[derive(Deserialize)]
struct FinBlockage {
    factor_at_hover: f64,
    factor_above: f64,
    blend_speed_kt: f64,
}
#[derive(Deserialize)]
struct HubIn {
    fs: f64,
    wl: f64,
}
#[derive(Deserialize)]
struct TrToml {
    number_of_blades: usize,
    radius_ft: f64,
    chord_ft: f64,
    omega_nominal_rad_per_s: f64,
    gear_ratio_tr_to_mr: f64,
    twist_deg: f64,
    lift_curve_slope_per_rad: f64,
    tip_loss_factor: f64,
    flap_inertia_slug_ft2: f64,
    delta3_tan: f64,
    coning_change_per_thrust_deg_per_lb: f64,
    pitch_bias_deg: f64,
    profile_drag_d0: f64,
    profile_drag_d1: f64,
    profile_drag_d2: f64,
    cant_angle_deg: f64,
    fin_blockage: FinBlockage,
    hub_location_in: HubIn,
}
#[derive(Deserialize)]
struct File {
    tail_rotor: TrToml,
}

/// Tail-rotor parameters, SI.
#[derive(Debug, Clone, PartialEq)]
pub struct TailRotor {
    /// Number of blades (4).
    pub number_of_blades: usize,
    /// Radius, m (5.5 ft).
    pub radius_m: f64,
    /// Blade chord, m (0.81 ft).
    pub chord_m: f64,
    /// Nominal tail-rotor speed, rad/s (124.62, 1191 rpm).
    pub omega_nominal_rad_per_s: f64,
    /// Tail-rotor speed over main-rotor speed.
    pub gear_ratio: f64,
    /// Linear twist, rad, tip minus root (-17.2 deg, J-GenHel).
    pub twist_rad: f64,
    /// Lift-curve slope a, 1/rad (5.73).
    pub lift_curve_slope_per_rad: f64,
    /// Tip-loss factor B (0.92): no lift outboard of B R.
    pub tip_loss_factor: f64,
    /// Flap inertia of one blade, kg m^2 (3.10 slug ft^2; enters Bailey's Lock-number terms).
    pub flap_inertia_kg_m2: f64,
    /// Pitch reduction per thrust from delta3 coupling, rad/N.
    pub delta3_pitch_per_thrust_rad_per_n: f64,
    /// Pitch added to the mixer's tail-rotor collective, rad (BIASTR, 5 deg).
    pub pitch_bias_rad: f64,
    /// Profile drag c_d = d0 + d1 alpha + d2 alpha^2: d0 (0.0087).
    pub d0: f64,
    /// d1, 1/rad (-0.0216).
    pub d1: f64,
    /// d2, 1/rad^2 (0.4).
    pub d2: f64,
    /// Cant of the shaft, rad (20 deg): the thrust points to starboard and that much up.
    pub cant_rad: f64,
    /// Fin blockage factor at hover (0.9): the fraction of the thrust left by the fin's blockage.
    pub blockage_hover: f64,
    /// Fin blockage factor at and above the blend speed (1.0).
    pub blockage_above: f64,
    /// Speed at which the blockage reaches `blockage_above`, m/s (30 kt); quadratic in speed below.
    pub blockage_speed_m_per_s: f64,
    /// Hub station (FS, BL, WL), inches.
    pub hub_fs_in: f64,
    /// Hub buttline, in (0; GenHel's -14 in is not used, see `data/README.md`).
    pub hub_bl_in: f64,
    /// Hub waterline, in (324.7, positive up).
    pub hub_wl_in: f64,
    /// Body-to-shaft rotation: shaft z axis is opposite the thrust.
    body_to_shaft: Matrix3<f64>,
    /// Lock number over air density, m^3/kg.
    lock_per_density: f64,
    bailey: [[f64; 3]; 16],
}

/// One tail-rotor evaluation.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct TailRotorOutput {
    /// Thrust (after blockage), N, positive to starboard/up along the canted shaft.
    pub thrust_n: f64,
    /// Shaft torque the drive train supplies, N m.
    pub torque_nm: f64,
    /// Shaft power, W.
    pub power_w: f64,
    /// Blade collective actually seen (bias and delta3 included), rad.
    pub theta_rad: f64,
    /// Induced inflow ratio lambda_i and the inflow ratio lambda.
    pub lambda_i: f64,
    /// Inflow ratio lambda = mu_z - lambda_i, positive against the thrust.
    pub lambda: f64,
    /// Thrust coefficient C_T = T / (rho pi R^2 (Omega R)^2), before the blockage.
    pub ct: f64,
    /// Fin blockage factor applied to the thrust (0.9 at hover to 1 at 30 kt and above).
    pub blockage: f64,
    /// Force and torque reaction on the airframe, body axes, about the tail-rotor hub.
    pub loads_at_hub: Loads,
}

impl TailRotor {
    /// Air velocity at the tail-rotor hub relative to the blades, body axes, m/s (the input of
    /// [`Self::evaluate`]): the air at the c.g. `v_air_cg_body` in the fin's dynamic-pressure ratio
    /// and sidewash and the fuselage downwash (GenHel's tail rotor sits in the fin's flow field),
    /// the main-rotor wash at the fuselage, and the body rotation about the c.g. with the hub at
    /// `r_hub_m`.
    #[must_use]
    pub fn inflow_velocity_m_per_s(
        interference: &Interference,
        wash: &WashState,
        v_air_cg_body: Vec3,
        omega_body: Vec3,
        r_hub_m: Vec3,
    ) -> Vec3 {
        let (alpha_wf, psi_wf) = crate::fuselage::alpha_psi_deg(v_air_cg_body);
        let eta = interference.fin_q_ratio.eval(psi_wf).max(0.0).sqrt();
        let sigma = interference.fin_sidewash_deg.eval(psi_wf) * DEG_TO_RAD;
        let eps = interference.stab_downwash_deg.eval(alpha_wf) * DEG_TO_RAD;
        let v = v_air_cg_body;
        Vec3::new(
            v.x * eta,
            (v.y - v.x * sigma) * eta,
            (v.z - v.x * eps) * eta,
        ) + wash
            .fuselage
            .velocity_increment_m_per_s(wash.induced_velocity_m_per_s)
            + omega_body.cross(&r_hub_m)
    }

    /// UH-60A tail rotor from the GenHel parameter file.
    pub fn uh60a() -> Result<Self, DataError> {
        let f: File = toml::from_str(UH60A_GENHEL_PARAMETERS).map_err(|e| DataError::Invalid {
            file: "uh60a_genhel_parameters.toml",
            reason: e.to_string(),
        })?;
        let t = f.tail_rotor;
        let cant_rad = t.cant_angle_deg * DEG_TO_RAD;
        let gam = PI / 2.0 - cant_rad;
        let (sg, cg) = gam.sin_cos();
        Ok(Self {
            number_of_blades: t.number_of_blades,
            radius_m: t.radius_ft * FT_TO_M,
            chord_m: t.chord_ft * FT_TO_M,
            omega_nominal_rad_per_s: t.omega_nominal_rad_per_s,
            gear_ratio: t.gear_ratio_tr_to_mr,
            twist_rad: t.twist_deg * DEG_TO_RAD,
            lift_curve_slope_per_rad: t.lift_curve_slope_per_rad,
            tip_loss_factor: t.tip_loss_factor,
            flap_inertia_kg_m2: t.flap_inertia_slug_ft2 * SLUG_FT2_TO_KG_M2,
            delta3_pitch_per_thrust_rad_per_n: t.coning_change_per_thrust_deg_per_lb
                * t.delta3_tan
                * DEG_TO_RAD
                / LBF_TO_N,
            pitch_bias_rad: t.pitch_bias_deg * DEG_TO_RAD,
            d0: t.profile_drag_d0,
            d1: t.profile_drag_d1,
            d2: t.profile_drag_d2,
            cant_rad,
            blockage_hover: t.fin_blockage.factor_at_hover,
            blockage_above: t.fin_blockage.factor_above,
            blockage_speed_m_per_s: t.fin_blockage.blend_speed_kt * KT_TO_M_PER_S,
            hub_fs_in: t.hub_location_in.fs,
            hub_bl_in: 0.0,
            hub_wl_in: t.hub_location_in.wl,
            body_to_shaft: Matrix3::new(1.0, 0.0, 0.0, 0.0, cg, sg, 0.0, -sg, cg),
            lock_per_density: t.lift_curve_slope_per_rad
                * (t.chord_ft * FT_TO_M)
                * (t.radius_ft * FT_TO_M).powi(4)
                / (t.flap_inertia_slug_ft2 * SLUG_FT2_TO_KG_M2),
            bailey: bailey_coefficients(t.tip_loss_factor),
        })
    }

    /// Solidity `Nb c / (pi R)`.
    #[must_use]
    pub fn solidity(&self) -> f64 {
        self.number_of_blades as f64 * self.chord_m / (PI * self.radius_m)
    }

    /// Unit thrust direction in body axes.
    #[must_use]
    pub fn thrust_direction_body(&self) -> Vec3 {
        self.body_to_shaft.transpose() * Vec3::new(0.0, 0.0, -1.0)
    }

    /// Fin blockage factor at airspeed `airspeed_m_per_s`.
    #[must_use]
    pub fn blockage(&self, airspeed_m_per_s: f64) -> f64 {
        if airspeed_m_per_s < self.blockage_speed_m_per_s {
            let x = airspeed_m_per_s / self.blockage_speed_m_per_s;
            (self.blockage_above - self.blockage_hover) * x * x + self.blockage_hover
        } else {
            self.blockage_above
        }
    }

    /// Tail-rotor loads. `velocity_body_m_per_s`: air velocity of the hub relative to the
    /// local air (body axes, interference included); `omega_rad_per_s`: tail-rotor speed;
    /// `theta_mixer_rad`: collective from the mixer; `airspeed_m_per_s` sets the blockage.
    #[must_use]
    pub fn evaluate(
        &self,
        velocity_body_m_per_s: Vec3,
        omega_rad_per_s: f64,
        theta_mixer_rad: f64,
        rho_kg_per_m3: f64,
        airspeed_m_per_s: f64,
    ) -> TailRotorOutput {
        let omega = omega_rad_per_s.max(1e-3);
        let vt = self.body_to_shaft * velocity_body_m_per_s;
        let tip_speed = omega * self.radius_m;
        let mu_x = vt.x / tip_speed;
        let mu_y = vt.y / tip_speed;
        let mu_z = vt.z / tip_speed;
        let mu2 = mu_x * mu_x + mu_y * mu_y;
        let b = self.tip_loss_factor;
        let (b2, b3, b4) = (b * b, b * b * b, b * b * b * b);
        let bt31 = b2 / 2.0 + 0.25 * mu2;
        let bt32 = b3 / 3.0 + b / 2.0 * mu2;
        let bt33 = b4 / 4.0 + b2 / 4.0 * mu2;
        let g = self.lift_curve_slope_per_rad * self.solidity() / 2.0;
        let area = PI * self.radius_m * self.radius_m;
        let force_scale = rho_kg_per_m3 * area * tip_speed * tip_speed;
        let blockage = self.blockage(airspeed_m_per_s);
        // theta = theta_a - kc * C_T, the delta3 coupling on the (blocked) thrust.
        let theta_a = theta_mixer_rad + self.pitch_bias_rad;
        let kc = self.delta3_pitch_per_thrust_rad_per_n * force_scale * blockage;
        let d = 1.0 + g * bt32 * kc;
        let n = g * (mu_z * bt31 + theta_a * bt32 + self.twist_rad * bt33);
        let c = g * bt31;
        // Solve h(x) = 2 d x sqrt(mu^2 + (mu_z - x)^2) + c x - n = 0 for x = lambda_i.
        let mut x = (n.abs() / (2.0 * d)).sqrt().copysign(n).clamp(-0.2, 0.2);
        for _ in 0..INFLOW_ITERATIONS {
            let lam = mu_z - x;
            let vp = (mu2 + lam * lam).sqrt().max(1e-9);
            let h = 2.0 * d * x * vp + c * x - n;
            // d(vp)/dx = -lam / vp since d(lam)/dx = -1.
            let dh = 2.0 * d * (vp - x * lam / vp) + c;
            let step = if dh.abs() > 1e-9 { h / dh } else { 0.0 };
            x -= step.clamp(-0.05, 0.05);
            // Quadratic convergence: stop once the update is at rounding level.
            if step.abs() < 1e-14 {
                break;
            }
        }
        let lambda_i = x;
        let lambda = mu_z - lambda_i;
        let ct = (n - c * lambda_i) / d;
        let theta = theta_a - kc * ct;
        let thrust_n = ct * force_scale * blockage;
        let cq = self.torque_coefficient(lambda, theta, mu2, rho_kg_per_m3);
        let torque_nm = cq * force_scale * self.radius_m;
        let dir = self.thrust_direction_body();
        let torque_axis = self.body_to_shaft.transpose() * Vec3::new(0.0, 0.0, -1.0);
        TailRotorOutput {
            thrust_n,
            torque_nm,
            power_w: torque_nm * omega,
            theta_rad: theta,
            lambda_i,
            lambda,
            ct,
            blockage,
            loads_at_hub: Loads {
                force_n: dir * thrust_n,
                moment_nm: torque_axis * torque_nm,
            },
        }
    }

    /// Bailey's torque coefficient (profile drag polynomial and Lock-number flapping terms).
    fn torque_coefficient(&self, lam: f64, th: f64, mu2: f64, rho: f64) -> f64 {
        let lock = rho * self.lock_per_density;
        let g2 = lock * lock;
        let k = |i: usize| {
            let [k0, k1, k2] = self.bailey[i];
            k0 + (k1 + k2 * g2) * mu2
        };
        let tw = self.twist_rad;
        let a = self.lift_curve_slope_per_rad;
        let (d0, d1, d2) = (self.d0, self.d1, self.d2);
        0.5 * self.solidity()
            * ((d2 * k(10) - a * k(0)) * lam * lam
                + (d2 * k(11) - a * k(1)) * th * lam
                + (d2 * k(12) - a * k(2)) * tw * lam
                + (d2 * k(13) - a * k(3)) * th * th
                + (d2 * k(14) - a * k(4)) * tw * th
                + (d2 * k(15) - a * k(5)) * tw * tw
                + d0 * k(6)
                + d1 * (k(7) * lam + k(8) * th + k(9) * tw))
    }
}

/// Bailey's torque-expansion coefficients `[k0, k1, k2]` (`k0 + (k1 + k2 gamma^2) mu^2`, gamma the
/// Lock number) for tip-loss factor `b`, in the order BT41..BT46, BT51..BT54, BT55..BT510 of
/// GenHel.
fn bailey_coefficients(b: f64) -> [[f64; 3]; 16] {
    let bp = |k: i32| b.powi(k);
    [
        [bp(2) / 2.0, 1.25, bp(2) / 1296.0],
        [bp(3) / 3.0, 8.0 / 3.0 * b, bp(9) / 864.0],
        [bp(4) / 4.0, 2.0 * bp(2), bp(10) / 1080.0],
        [0.0, 8.0 / 9.0 * bp(2), bp(10) / 2304.0],
        [0.0, 4.0 / 3.0 * bp(3), bp(11) / 1440.0],
        [0.0, bp(4) / 2.0, bp(12) / 3600.0],
        [0.25, 0.25, 0.0],
        [1.0 / 3.0, 0.0, 0.0],
        [0.25, 0.25, 0.0],
        [0.2, 1.0 / 6.0, 0.0],
        [
            0.5,
            -0.25 + 1.0 / bp(2) + 0.5 / bp(4),
            bp(4) / 162.0 - bp(5) / 81.0 + bp(6) / 144.0,
        ],
        [
            2.0 / 3.0,
            4.0 / 3.0 / b * (1.0 + 1.0 / bp(2)),
            bp(5) / 108.0 - bp(6) / 54.0 + bp(7) / 96.0,
        ],
        [
            0.5,
            1.0 + 1.0 / bp(2),
            bp(6) / 135.0 * (1.0 - 2.0 * b) + bp(8) / 120.0,
        ],
        [
            0.25,
            0.25 + 8.0 / 9.0 / bp(2),
            bp(6) / 288.0 - bp(7) / 144.0 + bp(8) / 256.0,
        ],
        [
            0.4,
            1.0 / 3.0 + 4.0 / 3.0 / b,
            bp(7) / 180.0 - bp(8) / 90.0 + bp(9) / 160.0,
        ],
        [
            1.0 / 6.0,
            0.625,
            bp(8) / 450.0 - bp(9) / 225.0 + bp(10) / 400.0,
        ],
    ]
}
