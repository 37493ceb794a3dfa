//! Empennage: the all-moving horizontal stabilator with its incidence schedule, and the vertical
//! fin; each with its own local flow angle, lift/drag tables with stall (GenHel CLTAIL/CDTAIL,
//! -90..90 deg), dynamic-pressure ratio and the interference of the fuselage and main rotor.
//!
//! Local air velocity (GenHel, as resolved in J-GenHel), from the CG air velocity (u, v, w):
//! - stabilator: `u_h = u sqrt(eta_h) + EKX_h v_i`, `v_h = v`,
//!   `w_h = (w - u eps) sqrt(eta_h) - EKZ_h v_i`, then `+ omega x r_h`;
//! - fin: `u_f = u sqrt(eta_f) + EKX_h v_i`, `v_f = v - u sigma`, `w_f = w sqrt(eta_f) - EKZ_h v_i`,
//!   then `+ omega x r_f` (the fin sits in the stabilator's wash);
//!
//! with `eta_h(alpha_wf)`, `eps(alpha_wf)`, `eta_f(psi_wf)`, `sigma(psi_wf)` the tables of
//! [`crate::interference`]. Stabilator angle of attack `atan2(w_h, u_h) + i_s` (incidence positive
//! trailing edge down); fin angle `atan2(v_f, u_f)` (positive lift pushes to port, the GenHel fin
//! table has c_l = -0.06 at zero angle: a side force to starboard that unloads the tail rotor).
//! Lift is perpendicular to the local flow in the surface's plane of symmetry, drag along it,
//! `q = rho |V|^2 / 2`. Reverse flow (|angle| > 90 deg) mirrors the tables (`c_l(180 - a) = -c_l(a)`).
//!
//! Stabilator schedule (J-GenHel `stabSched.jl`, TM-85890 fig. 10), static:
//! `i = 42 + S_coll + S_V + 0.16 q_deg_per_s + S_ay`, clamped to -8..39 deg, with
//! `PR50 = clamp(Veq - 30, 0, 50)`, `C1 = clamp(70 - coll, 0, 20)`, `C2 = clamp(50 - coll, 0, 50)`,
//! `S_coll = -PR50 (0.003286 (C1 + C2) + 0.67)`, `S_V = -0.1119 clamp(Veq - 80, 0, 67)`,
//! `S_ay = -0.0433 clamp(Veq - 30, 0, 30) clamp(a_y, -0.13, 0.13)` (Veq in kt, coll in %, a_y in g).
//! The (Veq - 30) of the lateral-acceleration term is clamped at 0 as in TM-85890 (\[DDRL\]); J-GenHel
//! lets it go negative below 30 kt, which reverses the sign of that term.

use crate::data::{DataError, EMPENNAGE_AERO_GENHEL, UH60A_GENHEL_PARAMETERS};
use crate::interference::{Interference, Table1, WashState};
use crate::loads::{Loads, Vec3};
use crate::units::{DEG_TO_RAD, FT_TO_M, RAD_TO_DEG};
use serde::Deserialize;

#[derive(Deserialize)]
struct AeroRow {
    alpha_deg: f64,
    stabilator_cl_jgenhel: f64,
    stabilator_cd: f64,
    fin_cl: f64,
    fin_cd: f64,
}

#[derive(Deserialize)]
struct Point {
    fs: f64,
    wl: f64,
    bl: f64,
}
#[derive(Deserialize)]
struct Limits {
    min: f64,
    max: f64,
}
#[derive(Deserialize)]
struct Schedule {
    bias_deg: f64,
    pitch_rate_gain_deg_per_deg_per_s: f64,
    coll_gain: f64,
    coll_offset: f64,
    airspeed_gain_deg_per_kt: f64,
    lateral_accel_gain: f64,
    lateral_accel_limit_g: f64,
}
#[derive(Deserialize)]
struct StabToml {
    area_ft2: f64,
    aero_center_in: Point,
    incidence_limits_deg: Limits,
    schedule_jgenhel: Schedule,
}
#[derive(Deserialize)]
struct FinToml {
    area_ft2: f64,
    aero_center_in: Point,
}
#[derive(Deserialize)]
struct File {
    stabilator: StabToml,
    vertical_fin: FinToml,
}

/// Stabilator incidence schedule constants.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StabilatorSchedule {
    /// Incidence at low speed and no pitch rate, deg (J-GenHel `stabSched`: 42).
    pub bias_deg: f64,
    /// Incidence per pitch rate, deg per deg/s (0.16).
    pub pitch_rate_gain: f64,
    /// Collective term's gain: S_coll = -PR50 (coll_gain (C1 + C2) + coll_offset), deg per (kt %)
    /// (0.003286).
    pub coll_gain: f64,
    /// Collective term's offset, deg per kt of PR50 (0.67).
    pub coll_offset: f64,
    /// Incidence per kt of equivalent airspeed above 80 kt (up to 147 kt), deg/kt (-0.1119).
    pub airspeed_gain_deg_per_kt: f64,
    /// Incidence per g of lateral specific force per kt above 30 kt (up to 60 kt), deg/(g kt)
    /// (-0.0433).
    pub lateral_accel_gain: f64,
    /// Clamp of the lateral specific force in that term, g (0.13).
    pub lateral_accel_limit_g: f64,
    /// Lowest incidence, deg (-8, trailing edge up).
    pub min_deg: f64,
    /// Highest incidence, deg (39, trailing edge down).
    pub max_deg: f64,
}

impl StabilatorSchedule {
    /// Incidence (deg, trailing edge down positive) vs equivalent airspeed (kt), collective (%),
    /// pitch rate (deg/s) and lateral specific force (g).
    #[must_use]
    pub fn incidence_deg(
        &self,
        veq_kt: f64,
        collective_pct: f64,
        q_deg_per_s: f64,
        ay_g: f64,
    ) -> f64 {
        let pr50 = (veq_kt - 30.0).clamp(0.0, 50.0);
        let c1 = (70.0 - collective_pct).clamp(0.0, 20.0);
        let c2 = (50.0 - collective_pct).clamp(0.0, 50.0);
        let s_coll = -pr50 * (self.coll_gain * (c1 + c2) + self.coll_offset);
        let s_v = self.airspeed_gain_deg_per_kt * (veq_kt - 80.0).clamp(0.0, 67.0);
        let s_ay = self.lateral_accel_gain
            * (veq_kt - 30.0).clamp(0.0, 30.0)
            * ay_g.clamp(-self.lateral_accel_limit_g, self.lateral_accel_limit_g);
        (self.bias_deg + s_coll + s_v + self.pitch_rate_gain * q_deg_per_s + s_ay)
            .clamp(self.min_deg, self.max_deg)
    }
}

/// One lifting surface: area, position and c_l / c_d tables.
#[derive(Debug, Clone, PartialEq)]
pub struct Surface {
    /// Planform area, m^2 (stabilator 45 ft^2, fin 32.3 ft^2).
    pub area_m2: f64,
    /// Fuselage station of the aerodynamic centre, in (positive aft).
    pub fs_in: f64,
    /// Buttline of the aerodynamic centre, in (positive right).
    pub bl_in: f64,
    /// Waterline of the aerodynamic centre, in (positive up).
    pub wl_in: f64,
    cl: Table1,
    cd: Table1,
}

impl Surface {
    /// c_l, c_d at a flow angle in degrees (any value; mirrored beyond +-90).
    #[must_use]
    pub fn coefficients(&self, angle_deg: f64) -> (f64, f64) {
        let a = (angle_deg + 180.0).rem_euclid(360.0) - 180.0;
        if a > 90.0 {
            (-self.cl.eval(180.0 - a), self.cd.eval(180.0 - a))
        } else if a < -90.0 {
            (-self.cl.eval(-180.0 - a), self.cd.eval(-180.0 - a))
        } else {
            (self.cl.eval(a), self.cd.eval(a))
        }
    }
}

/// Loads of one surface and its local flow.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct SurfaceOutput {
    /// Force at the surface's aerodynamic centre (no moment), body axes.
    pub force_n: Vec3,
    /// Local angle of attack (incidence included), deg.
    pub angle_deg: f64,
    /// Local dynamic pressure (wash and interference factors included), Pa.
    pub dynamic_pressure_pa: f64,
    /// Lift coefficient at `angle_deg`.
    pub cl: f64,
    /// Drag coefficient at `angle_deg`.
    pub cd: f64,
}

/// Stabilator + fin.
#[derive(Debug, Clone, PartialEq)]
pub struct Empennage {
    /// The all-moving horizontal tail (NACA 0014, incidence from `schedule`).
    pub stabilator: Surface,
    /// The vertical fin: its lift is a side force, its angle the local sideslip.
    pub fin: Surface,
    /// The stabilator's incidence schedule (TM-85890 fig. 10 constants, as J-GenHel codes them).
    pub schedule: StabilatorSchedule,
}

/// Both surfaces' outputs.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct EmpennageOutput {
    /// Stabilator loads and flow.
    pub stabilator: SurfaceOutput,
    /// Fin loads and flow (its angle is the local sideslip).
    pub fin: SurfaceOutput,
    /// The stabilator incidence the evaluation used, deg (trailing edge down positive).
    pub stabilator_incidence_deg: f64,
}

impl Empennage {
    /// GenHel stabilator and fin.
    pub fn uh60a() -> Result<Self, DataError> {
        const F: &str = "empennage_aero_genhel.csv";
        let mut rows: Vec<AeroRow> = Vec::new();
        for r in csv::Reader::from_reader(EMPENNAGE_AERO_GENHEL.as_bytes()).deserialize() {
            rows.push(r.map_err(|e| DataError::Invalid {
                file: F,
                reason: e.to_string(),
            })?);
        }
        let f: File = toml::from_str(UH60A_GENHEL_PARAMETERS).map_err(|e| DataError::Invalid {
            file: "uh60a_genhel_parameters.toml",
            reason: e.to_string(),
        })?;
        let x: Vec<f64> = rows.iter().map(|r| r.alpha_deg).collect();
        let col = |g: fn(&AeroRow) -> f64| Table1::new(F, x.clone(), rows.iter().map(g).collect());
        let a2 = FT_TO_M * FT_TO_M;
        let s = f.stabilator;
        let k = s.schedule_jgenhel;
        Ok(Self {
            stabilator: Surface {
                area_m2: s.area_ft2 * a2,
                fs_in: s.aero_center_in.fs,
                bl_in: s.aero_center_in.bl,
                wl_in: s.aero_center_in.wl,
                cl: col(|r| r.stabilator_cl_jgenhel)?,
                cd: col(|r| r.stabilator_cd)?,
            },
            fin: Surface {
                area_m2: f.vertical_fin.area_ft2 * a2,
                fs_in: f.vertical_fin.aero_center_in.fs,
                bl_in: f.vertical_fin.aero_center_in.bl,
                wl_in: f.vertical_fin.aero_center_in.wl,
                cl: col(|r| r.fin_cl)?,
                cd: col(|r| r.fin_cd)?,
            },
            schedule: StabilatorSchedule {
                bias_deg: k.bias_deg,
                pitch_rate_gain: k.pitch_rate_gain_deg_per_deg_per_s,
                coll_gain: k.coll_gain,
                coll_offset: k.coll_offset,
                airspeed_gain_deg_per_kt: k.airspeed_gain_deg_per_kt,
                lateral_accel_gain: k.lateral_accel_gain,
                lateral_accel_limit_g: k.lateral_accel_limit_g,
                min_deg: s.incidence_limits_deg.min,
                max_deg: s.incidence_limits_deg.max,
            },
        })
    }

    /// Empennage loads. `v_air_cg_body`: CG velocity relative to the air (body axes);
    /// `omega_body`: body rates; `r_stab_m`, `r_fin_m`: positions relative to the CG;
    /// `wash`: main-rotor wash state; `incidence_deg`: stabilator incidence.
    #[allow(clippy::too_many_arguments)]
    #[must_use]
    pub fn evaluate(
        &self,
        interference: &Interference,
        v_air_cg_body: Vec3,
        omega_body: Vec3,
        r_stab_m: Vec3,
        r_fin_m: Vec3,
        wash: &WashState,
        incidence_deg: f64,
        rho_kg_per_m3: f64,
    ) -> EmpennageOutput {
        let (alpha_wf, psi_wf) = crate::fuselage::alpha_psi_deg(v_air_cg_body);
        let (u, v, w) = (v_air_cg_body.x, v_air_cg_body.y, v_air_cg_body.z);
        let vi = wash.induced_velocity_m_per_s;
        let dwash = wash.stabilator.velocity_increment_m_per_s(vi);

        let eta_h = interference.stab_q_ratio.eval(alpha_wf).max(0.0).sqrt();
        let eps = interference.stab_downwash_deg.eval(alpha_wf) * DEG_TO_RAD;
        let v_h =
            Vec3::new(u * eta_h, v, (w - u * eps) * eta_h) + dwash + omega_body.cross(&r_stab_m);
        let alpha_flow = v_h.z.atan2(v_h.x);
        let angle_h = alpha_flow * RAD_TO_DEG + incidence_deg;
        let (cl_h, cd_h) = self.stabilator.coefficients(angle_h);
        let q_h = 0.5 * rho_kg_per_m3 * v_h.norm_squared();
        let lift_dir_h = Vec3::new(alpha_flow.sin(), 0.0, -alpha_flow.cos());
        let f_h = q_h * self.stabilator.area_m2 * (cl_h * lift_dir_h - cd_h * unit(v_h));

        let eta_f = interference.fin_q_ratio.eval(psi_wf).max(0.0).sqrt();
        let sigma = interference.fin_sidewash_deg.eval(psi_wf) * DEG_TO_RAD;
        let v_f =
            Vec3::new(u * eta_f, v - u * sigma, w * eta_f) + dwash + omega_body.cross(&r_fin_m);
        let beta_flow = v_f.y.atan2(v_f.x);
        let angle_f = beta_flow * RAD_TO_DEG;
        let (cl_f, cd_f) = self.fin.coefficients(angle_f);
        let q_f = 0.5 * rho_kg_per_m3 * v_f.norm_squared();
        let lift_dir_f = Vec3::new(beta_flow.sin(), -beta_flow.cos(), 0.0);
        let f_f = q_f * self.fin.area_m2 * (cl_f * lift_dir_f - cd_f * unit(v_f));

        EmpennageOutput {
            stabilator: SurfaceOutput {
                force_n: f_h,
                angle_deg: angle_h,
                dynamic_pressure_pa: q_h,
                cl: cl_h,
                cd: cd_h,
            },
            fin: SurfaceOutput {
                force_n: f_f,
                angle_deg: angle_f,
                dynamic_pressure_pa: q_f,
                cl: cl_f,
                cd: cd_f,
            },
            stabilator_incidence_deg: incidence_deg,
        }
    }

    /// Moments about the CG of the two surface forces.
    #[must_use]
    pub fn loads_about_cg(out: &EmpennageOutput, r_stab_m: Vec3, r_fin_m: Vec3) -> (Loads, Loads) {
        (
            Loads {
                force_n: out.stabilator.force_n,
                moment_nm: r_stab_m.cross(&out.stabilator.force_n),
            },
            Loads {
                force_n: out.fin.force_n,
                moment_nm: r_fin_m.cross(&out.fin.force_n),
            },
        )
    }
}

fn unit(v: Vec3) -> Vec3 {
    let n = v.norm();
    if n > 1e-9 {
        v / n
    } else {
        Vec3::zeros()
    }
}
