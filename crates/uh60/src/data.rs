//! The UH-60A data the library ships, embedded at build time. Every number keeps its source:
//! see `data/README.md` (copied with the data; source tags per line in each file).
//! Files added by this project (the morphing-blade design, fitted constants) say so in their header.

/// `data/airfoil_naca0012_jgenhel_alpha0to360_re.csv`
pub const AIRFOIL_NACA0012_JGENHEL_ALPHA0TO360_RE: &str =
    include_str!("../data/airfoil_naca0012_jgenhel_alpha0to360_re.csv");
/// `data/airfoil_sc1094r8_coordinates.csv`
pub const AIRFOIL_SC1094R8_COORDINATES: &str =
    include_str!("../data/airfoil_sc1094r8_coordinates.csv");
/// `data/airfoil_sc1094r8_genhel_alpha180.csv`
pub const AIRFOIL_SC1094R8_GENHEL_ALPHA180: &str =
    include_str!("../data/airfoil_sc1094r8_genhel_alpha180.csv");
/// `data/airfoil_sc1094r8_genhel_alpha32_mach.csv`
pub const AIRFOIL_SC1094R8_GENHEL_ALPHA32_MACH: &str =
    include_str!("../data/airfoil_sc1094r8_genhel_alpha32_mach.csv");
/// `data/airfoil_sc1095_coordinates.csv`
pub const AIRFOIL_SC1095_COORDINATES: &str = include_str!("../data/airfoil_sc1095_coordinates.csv");
/// `data/airfoil_sc1095_cr166309_mscsimdocs_alpha180.csv`
pub const AIRFOIL_SC1095_CR166309_MSCSIMDOCS_ALPHA180: &str =
    include_str!("../data/airfoil_sc1095_cr166309_mscsimdocs_alpha180.csv");
/// `data/airfoil_sc1095_cr166309_mscsimdocs_alpha32_mach.csv`
pub const AIRFOIL_SC1095_CR166309_MSCSIMDOCS_ALPHA32_MACH: &str =
    include_str!("../data/airfoil_sc1095_cr166309_mscsimdocs_alpha32_mach.csv");
/// `data/airfoil_sc1095_genhel_alpha180.csv`
pub const AIRFOIL_SC1095_GENHEL_ALPHA180: &str =
    include_str!("../data/airfoil_sc1095_genhel_alpha180.csv");
/// `data/airfoil_sc1095_genhel_alpha32_mach.csv`
pub const AIRFOIL_SC1095_GENHEL_ALPHA32_MACH: &str =
    include_str!("../data/airfoil_sc1095_genhel_alpha32_mach.csv");
/// `data/airfoil_sc1095_tm86719_hicks_collins.csv`
pub const AIRFOIL_SC1095_TM86719_HICKS_COLLINS: &str =
    include_str!("../data/airfoil_sc1095_tm86719_hicks_collins.csv");
/// `data/airfoil_sc1095_xfoil_cm_estimate.csv`
pub const AIRFOIL_SC1095_XFOIL_CM_ESTIMATE: &str =
    include_str!("../data/airfoil_sc1095_xfoil_cm_estimate.csv");
/// `data/blade_frequencies_fanplot_bowen_davies.csv`
pub const BLADE_FREQUENCIES_FANPLOT_BOWEN_DAVIES: &str =
    include_str!("../data/blade_frequencies_fanplot_bowen_davies.csv");
/// `data/blade_lifting_line_dymore_yeo.csv`
pub const BLADE_LIFTING_LINE_DYMORE_YEO: &str =
    include_str!("../data/blade_lifting_line_dymore_yeo.csv");
/// `data/blade_mass_stiffness_davis_cr166155_segments.csv`
pub const BLADE_MASS_STIFFNESS_DAVIS_CR166155_SEGMENTS: &str =
    include_str!("../data/blade_mass_stiffness_davis_cr166155_segments.csv");
/// `data/blade_structural_davis_yeo_extra.toml`
pub const BLADE_STRUCTURAL_DAVIS_YEO_EXTRA: &str =
    include_str!("../data/blade_structural_davis_yeo_extra.toml");
/// `data/blade_structural_dymore_yeo_stations.csv`
pub const BLADE_STRUCTURAL_DYMORE_YEO_STATIONS: &str =
    include_str!("../data/blade_structural_dymore_yeo_stations.csv");
/// `data/empennage_aero_genhel.csv`
pub const EMPENNAGE_AERO_GENHEL: &str = include_str!("../data/empennage_aero_genhel.csv");
/// `data/engine_t700_ballin_tm100991.toml`
pub const ENGINE_T700_BALLIN_TM100991: &str =
    include_str!("../data/engine_t700_ballin_tm100991.toml");
/// `data/fuselage_aero_vs_alpha_genhel.csv`
pub const FUSELAGE_AERO_VS_ALPHA_GENHEL: &str =
    include_str!("../data/fuselage_aero_vs_alpha_genhel.csv");
/// `data/fuselage_aero_vs_sideslip_genhel.csv`
pub const FUSELAGE_AERO_VS_SIDESLIP_GENHEL: &str =
    include_str!("../data/fuselage_aero_vs_sideslip_genhel.csv");
/// `data/fuselage_regression_tm85890_secondary.toml`
pub const FUSELAGE_REGRESSION_TM85890_SECONDARY: &str =
    include_str!("../data/fuselage_regression_tm85890_secondary.toml");
/// `data/hover_ct_cp_over_sigma_uh60_wt_unsourced.csv`
pub const HOVER_CT_CP_OVER_SIGMA_UH60_WT_UNSOURCED: &str =
    include_str!("../data/hover_ct_cp_over_sigma_uh60_wt_unsourced.csv");
/// `data/hover_derivatives_tm85890_secondary.csv`
pub const HOVER_DERIVATIVES_TM85890_SECONDARY: &str =
    include_str!("../data/hover_derivatives_tm85890_secondary.csv");
/// `data/interference_empennage_factors_genhel.csv`
pub const INTERFERENCE_EMPENNAGE_FACTORS_GENHEL: &str =
    include_str!("../data/interference_empennage_factors_genhel.csv");
/// `data/interference_rotor_wash_genhel.csv`
pub const INTERFERENCE_ROTOR_WASH_GENHEL: &str =
    include_str!("../data/interference_rotor_wash_genhel.csv");
/// `data/jgenhel_80kt_lateral_doublet_response.csv`
pub const JGENHEL_80KT_LATERAL_DOUBLET_RESPONSE: &str =
    include_str!("../data/jgenhel_80kt_lateral_doublet_response.csv");
/// `data/jgenhel_80kt_trim_state.csv`
pub const JGENHEL_80KT_TRIM_STATE: &str = include_str!("../data/jgenhel_80kt_trim_state.csv");
/// `data/jgenhel_control_power.csv`
pub const JGENHEL_CONTROL_POWER: &str = include_str!("../data/jgenhel_control_power.csv");
/// `data/jgenhel_rate_derivatives.csv`
pub const JGENHEL_RATE_DERIVATIVES: &str = include_str!("../data/jgenhel_rate_derivatives.csv");
/// `data/main_rotor_twist_genhel.csv`
pub const MAIN_ROTOR_TWIST_GENHEL: &str = include_str!("../data/main_rotor_twist_genhel.csv");
/// `data/padfield_fallback_datasets_heroes.toml`
pub const PADFIELD_FALLBACK_DATASETS_HEROES: &str =
    include_str!("../data/padfield_fallback_datasets_heroes.toml");
/// `data/span_morphing_reference.toml`
pub const SPAN_MORPHING_REFERENCE: &str = include_str!("../data/span_morphing_reference.toml");
/// `data/trim_genhel_tm85890_table4.csv`
pub const TRIM_GENHEL_TM85890_TABLE4: &str = include_str!("../data/trim_genhel_tm85890_table4.csv");
/// `data/uh60a_genhel_parameters.toml`
pub const UH60A_GENHEL_PARAMETERS: &str = include_str!("../data/uh60a_genhel_parameters.toml");

/// A data file that does not parse or lacks a value the model needs.
#[derive(Debug, thiserror::Error)]
pub enum DataError {
    /// The embedded file `file` (under `crates/uh60/data/`) does not parse, or a value is missing,
    /// non-finite or out of its physical range.
    #[error("data file {file}: {reason}")]
    Invalid {
        /// The file's name, e.g. `uh60a_genhel_parameters.toml`.
        file: &'static str,
        /// What is wrong, naming the field or row.
        reason: String,
    },
}
