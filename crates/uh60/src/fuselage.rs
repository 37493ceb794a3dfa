//! Fuselage aerodynamics from the GenHel wind-tunnel tables.
//!
//! Tables (J-GenHel `H60fuselage.mat`, CR-166309): D/q, L/q, M/q vs the fuselage angle of attack
//! alpha_wf, and Y/q, R/q, N/q and the increments dD/q (vs |psi|), dL/q (vs psi), dM/q (vs |psi|)
//! vs the wind-tunnel yaw angle `psi_wf = -beta_wf`; areas in ft^2, volumes in ft^3 in the file,
//! converted to m^2 / m^3 here. Loads are about the fuselage reference point FS 345.5, WL 234.0;
//! the vehicle refers them to the CG.
//!
//! Angles (GenHel): `alpha_wf = atan(w / |u|)`, `beta_wf = atan(v / sqrt(u^2 + w^2))`, from the
//! air velocity of the reference point relative to the local air (rotor wash included).
//! Wind-axis resolution: drag opposes the velocity, lift is perpendicular to it in the x-z plane,
//! side force along the wind y axis; `F = T_bw (-q) [D, Y, L]`, `M = T_bw q [R, -M, N]` with
//! `T_bw = [[ca cb, ca sb, -sa], [sb, -cb, 0], [sa cb, sa sb, ca]]` (`ca = u / sqrt(u^2+w^2)`).

use crate::data::{DataError, FUSELAGE_AERO_VS_ALPHA_GENHEL, FUSELAGE_AERO_VS_SIDESLIP_GENHEL};
use crate::interference::Table1;
use crate::loads::{Loads, Vec3};
use crate::units::{FT_TO_M, RAD_TO_DEG};
use nalgebra::Matrix3;
use serde::Deserialize;

#[derive(Deserialize)]
struct AlphaRow {
    alpha_wf_deg: f64,
    drag_over_q_ft2: f64,
    lift_over_q_ft2: f64,
    pitch_moment_over_q_ft3: f64,
}

#[derive(Deserialize)]
struct PsiRow {
    psi_wf_deg: f64,
    side_force_over_q_ft2: f64,
    roll_moment_over_q_ft3: f64,
    yaw_moment_over_q_ft3: f64,
    delta_drag_over_q_ft2: f64,
    delta_lift_over_q_ft2: f64,
    delta_pitch_moment_over_q_ft3: f64,
}

/// Fuselage load tables in SI (m^2, m^3) vs degrees.
#[derive(Debug, Clone, PartialEq)]
pub struct Fuselage {
    drag_m2: Table1,
    lift_m2: Table1,
    pitch_m3: Table1,
    side_m2: Table1,
    roll_m3: Table1,
    yaw_m3: Table1,
    delta_drag_m2: Table1,
    delta_lift_m2: Table1,
    delta_pitch_m3: Table1,
    /// Aerodynamic reference point (FS, BL, WL), inches.
    pub reference_fs_in: f64,
    /// Buttline of the reference point, in (0: the plane of symmetry).
    pub reference_bl_in: f64,
    /// Waterline of the reference point, in (234.0, positive up).
    pub reference_wl_in: f64,
}

/// Fuselage loads and the angles they were looked up at.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct FuselageOutput {
    /// About the fuselage reference point, body axes.
    pub loads_at_reference: Loads,
    /// GenHel's fuselage angle of attack alpha_wf = atan(w / |u|), deg.
    pub alpha_wf_deg: f64,
    /// GenHel's wind-tunnel yaw angle psi_wf = -beta_wf, deg (positive with the nose right of the
    /// wind).
    pub psi_wf_deg: f64,
    /// Dynamic pressure of the reference point's air velocity (rotor wash included), Pa.
    pub dynamic_pressure_pa: f64,
}

#[derive(Deserialize)]
struct RefPoint {
    fs: f64,
    wl: f64,
    bl: f64,
}
#[derive(Deserialize)]
struct FusToml {
    aero_reference_point_in: RefPoint,
}
#[derive(Deserialize)]
struct File {
    fuselage: FusToml,
}

fn csv_err(file: &'static str) -> impl Fn(csv::Error) -> DataError {
    move |e| DataError::Invalid {
        file,
        reason: e.to_string(),
    }
}

impl Fuselage {
    /// GenHel fuselage tables.
    pub fn uh60a() -> Result<Self, DataError> {
        const FA: &str = "fuselage_aero_vs_alpha_genhel.csv";
        const FP: &str = "fuselage_aero_vs_sideslip_genhel.csv";
        let a2 = FT_TO_M * FT_TO_M;
        let a3 = a2 * FT_TO_M;
        let mut ar: Vec<AlphaRow> = Vec::new();
        for r in csv::Reader::from_reader(FUSELAGE_AERO_VS_ALPHA_GENHEL.as_bytes()).deserialize() {
            ar.push(r.map_err(csv_err(FA))?);
        }
        let mut pr: Vec<PsiRow> = Vec::new();
        for r in csv::Reader::from_reader(FUSELAGE_AERO_VS_SIDESLIP_GENHEL.as_bytes()).deserialize()
        {
            pr.push(r.map_err(csv_err(FP))?);
        }
        let ta = |f: fn(&AlphaRow) -> f64, k: f64| {
            Table1::new(
                FA,
                ar.iter().map(|r| r.alpha_wf_deg).collect(),
                ar.iter().map(|r| f(r) * k).collect(),
            )
        };
        let tp = |f: fn(&PsiRow) -> f64, k: f64| {
            Table1::new(
                FP,
                pr.iter().map(|r| r.psi_wf_deg).collect(),
                pr.iter().map(|r| f(r) * k).collect(),
            )
        };
        let file: File = toml::from_str(crate::data::UH60A_GENHEL_PARAMETERS).map_err(|e| {
            DataError::Invalid {
                file: "uh60a_genhel_parameters.toml",
                reason: e.to_string(),
            }
        })?;
        let rp = file.fuselage.aero_reference_point_in;
        Ok(Self {
            drag_m2: ta(|r| r.drag_over_q_ft2, a2)?,
            lift_m2: ta(|r| r.lift_over_q_ft2, a2)?,
            pitch_m3: ta(|r| r.pitch_moment_over_q_ft3, a3)?,
            side_m2: tp(|r| r.side_force_over_q_ft2, a2)?,
            roll_m3: tp(|r| r.roll_moment_over_q_ft3, a3)?,
            yaw_m3: tp(|r| r.yaw_moment_over_q_ft3, a3)?,
            delta_drag_m2: tp(|r| r.delta_drag_over_q_ft2, a2)?,
            delta_lift_m2: tp(|r| r.delta_lift_over_q_ft2, a2)?,
            delta_pitch_m3: tp(|r| r.delta_pitch_moment_over_q_ft3, a3)?,
            reference_fs_in: rp.fs,
            reference_bl_in: rp.bl,
            reference_wl_in: rp.wl,
        })
    }

    /// Table coefficients `[D, Y, L]/q` (m^2) and `[R, M, N]/q` (m^3) at alpha_wf, psi_wf (deg).
    #[must_use]
    pub fn coefficients(&self, alpha_deg: f64, psi_deg: f64) -> ([f64; 3], [f64; 3]) {
        let apsi = psi_deg.abs();
        (
            [
                self.drag_m2.eval(alpha_deg) + self.delta_drag_m2.eval(apsi),
                self.side_m2.eval(psi_deg),
                self.lift_m2.eval(alpha_deg) + self.delta_lift_m2.eval(psi_deg),
            ],
            [
                self.roll_m3.eval(psi_deg),
                self.pitch_m3.eval(alpha_deg) + self.delta_pitch_m3.eval(apsi),
                self.yaw_m3.eval(psi_deg),
            ],
        )
    }

    /// Loads about the reference point for the air velocity `v_air_body_m_per_s` of that point
    /// relative to the local air (body axes) and density `rho`.
    #[must_use]
    pub fn evaluate(&self, v_air_body_m_per_s: Vec3, rho_kg_per_m3: f64) -> FuselageOutput {
        let (u, v, w) = (
            v_air_body_m_per_s.x,
            v_air_body_m_per_s.y,
            v_air_body_m_per_s.z,
        );
        let vxz2 = (u * u + w * w).max(1e-12);
        let vxz = vxz2.sqrt();
        let alpha = (w / u.abs().max(1e-6)).atan();
        let beta = (v / vxz).atan();
        let (sb, cb) = beta.sin_cos();
        let (ca, sa) = (u / vxz, w / vxz);
        let q = 0.5 * rho_kg_per_m3 * (vxz2 + v * v);
        let alpha_deg = alpha * RAD_TO_DEG;
        let psi_deg = -beta * RAD_TO_DEG;
        let ([d, y, l], [rr, m, n]) = self.coefficients(alpha_deg, psi_deg);
        let t_bw = Matrix3::new(ca * cb, ca * sb, -sa, sb, -cb, 0.0, sa * cb, sa * sb, ca);
        let force = t_bw * Vec3::new(-q * d, -q * y, -q * l);
        let moment = t_bw * Vec3::new(q * rr, -q * m, q * n);
        FuselageOutput {
            loads_at_reference: Loads {
                force_n: force,
                moment_nm: moment,
            },
            alpha_wf_deg: alpha_deg,
            psi_wf_deg: psi_deg,
            dynamic_pressure_pa: q,
        }
    }
}

/// Fuselage angle of attack and yaw angle (deg) of a velocity, GenHel definitions.
#[must_use]
pub fn alpha_psi_deg(v_air_body_m_per_s: Vec3) -> (f64, f64) {
    let (u, v, w) = (
        v_air_body_m_per_s.x,
        v_air_body_m_per_s.y,
        v_air_body_m_per_s.z,
    );
    let vxz = (u * u + w * w).max(1e-12).sqrt();
    (
        (w / u.abs().max(1e-6)).atan() * RAD_TO_DEG,
        -(v / vxz).atan() * RAD_TO_DEG,
    )
}
