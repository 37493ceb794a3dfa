//! Mass properties of the airframe (everything but the main-rotor blades).
//!
//! GenHel convention, kept here: the rigid-body inertias exclude the four main-rotor blades, which
//! are separate bodies in the rotor model (their inertial loads come through the hub). The gross
//! weight includes the blades; the airframe mass moved by the 6-DOF equations is the gross mass
//! minus the blade mass at the current span (see `crate::vehicle`).
//! Sets: GenHel (J-GenHel, 16,000 lb), TM-85890 Table 1 (16,400 lb) and the study weight
//! (18,300 lb, a project estimate: `data/project_airframe_estimates.toml`).

use crate::data::{DataError, UH60A_GENHEL_PARAMETERS};
use crate::units::{IN_TO_M, LB_TO_KG, SLUG_FT2_TO_KG_M2};
use serde::Deserialize;

/// `data/project_airframe_estimates.toml` (project estimates with their reasoning).
pub const PROJECT_AIRFRAME_ESTIMATES: &str =
    include_str!("../data/project_airframe_estimates.toml");

/// Gross weight, CG and airframe inertias, SI.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MassProperties {
    /// Gross mass including the main-rotor blades, kg.
    pub gross_mass_kg: f64,
    /// CG station (aft positive), waterline (up positive) and buttline, inches.
    pub cg_fs_in: f64,
    /// CG waterline, in (positive up).
    pub cg_wl_in: f64,
    /// CG buttline, in (positive right).
    pub cg_bl_in: f64,
    /// Airframe inertias about the CG, blades excluded, kg m^2 (`ixz` = integral of x z dm).
    pub ixx_kg_m2: f64,
    /// Airframe pitch inertia about the CG, blades excluded, kg m^2.
    pub iyy_kg_m2: f64,
    /// Airframe yaw inertia about the CG, blades excluded, kg m^2.
    pub izz_kg_m2: f64,
    /// Airframe product of inertia `ixz` = integral of x z dm (body x forward, z down), kg m^2.
    pub ixz_kg_m2: f64,
}

#[derive(Deserialize)]
struct Cg {
    fs: f64,
    wl: f64,
    #[serde(default)]
    bl: f64,
}

#[derive(Deserialize)]
struct MassSet {
    gross_weight_lb: f64,
    cg_in: Cg,
    ixx_slug_ft2: f64,
    iyy_slug_ft2: f64,
    izz_slug_ft2: f64,
    ixz_slug_ft2: f64,
}

#[derive(Deserialize)]
struct MassFile {
    mass_properties: std::collections::BTreeMap<String, toml::Value>,
}

fn load(file: &'static str, text: &str, key: &str) -> Result<MassProperties, DataError> {
    let err = |reason: String| DataError::Invalid { file, reason };
    let f: MassFile = toml::from_str(text).map_err(|e| err(e.to_string()))?;
    let v = f
        .mass_properties
        .get(key)
        .ok_or_else(|| err(format!("missing [mass_properties.{key}]")))?;
    let s: MassSet = v
        .clone()
        .try_into()
        .map_err(|e: toml::de::Error| err(e.to_string()))?;
    Ok(MassProperties {
        gross_mass_kg: s.gross_weight_lb * LB_TO_KG,
        cg_fs_in: s.cg_in.fs,
        cg_wl_in: s.cg_in.wl,
        cg_bl_in: s.cg_in.bl,
        ixx_kg_m2: s.ixx_slug_ft2 * SLUG_FT2_TO_KG_M2,
        iyy_kg_m2: s.iyy_slug_ft2 * SLUG_FT2_TO_KG_M2,
        izz_kg_m2: s.izz_slug_ft2 * SLUG_FT2_TO_KG_M2,
        ixz_kg_m2: s.ixz_slug_ft2 * SLUG_FT2_TO_KG_M2,
    })
}

impl MassProperties {
    /// GenHel (J-GenHel) set: 16,000 lb, CG FS 358.0 / WL 248.2.
    pub fn genhel_16000() -> Result<Self, DataError> {
        load(
            "uh60a_genhel_parameters.toml",
            UH60A_GENHEL_PARAMETERS,
            "jgenhel",
        )
    }
    /// NASA TM-85890 Table 1 set: 16,400 lb, CG FS 360.4 / WL 247.2.
    pub fn tm85890_16400() -> Result<Self, DataError> {
        load(
            "uh60a_genhel_parameters.toml",
            UH60A_GENHEL_PARAMETERS,
            "tm85890_table1",
        )
    }
    /// The study weight, 18,300 lb (project estimate, reasoning in the data file).
    pub fn study_18300() -> Result<Self, DataError> {
        load(
            "project_airframe_estimates.toml",
            PROJECT_AIRFRAME_ESTIMATES,
            "study_18300",
        )
    }

    /// Position of a fuselage station point relative to the CG, body axes, m
    /// (x = -(FS - FS_cg), y = BL - BL_cg, z = -(WL - WL_cg); FS aft positive, WL up positive,
    /// BL right positive).
    #[must_use]
    pub fn station_to_body_m(&self, fs_in: f64, bl_in: f64, wl_in: f64) -> crate::Vec3 {
        crate::Vec3::new(
            -(fs_in - self.cg_fs_in) * IN_TO_M,
            (bl_in - self.cg_bl_in) * IN_TO_M,
            -(wl_in - self.cg_wl_in) * IN_TO_M,
        )
    }
}
