//! Unit conversions used at load time and at the boundaries. Exact definitions.

/// International foot, m per ft.
pub const FT_TO_M: f64 = 0.3048;
/// ft per m.
pub const M_TO_FT: f64 = 1.0 / FT_TO_M;
/// m per inch.
pub const IN_TO_M: f64 = 0.0254;
/// N per pound-force (lb x standard gravity).
pub const LBF_TO_N: f64 = 4.448_221_615_260_5;
/// kg per pound (avoirdupois).
pub const LB_TO_KG: f64 = 0.453_592_37;
/// 1 slug = 1 lbf s^2 / ft.
pub const SLUG_TO_KG: f64 = LBF_TO_N / FT_TO_M;
/// kg m^2 per slug ft^2 (moments of inertia).
pub const SLUG_FT2_TO_KG_M2: f64 = SLUG_TO_KG * FT_TO_M * FT_TO_M;
/// kg/m^3 per slug/ft^3 (air density).
pub const SLUG_PER_FT3_TO_KG_PER_M3: f64 = SLUG_TO_KG / (FT_TO_M * FT_TO_M * FT_TO_M);
/// m/s per knot (international nautical mile, 1852 m).
pub const KT_TO_M_PER_S: f64 = 1852.0 / 3600.0;
/// rad per deg.
pub const DEG_TO_RAD: f64 = std::f64::consts::PI / 180.0;
/// deg per rad.
pub const RAD_TO_DEG: f64 = 180.0 / std::f64::consts::PI;
/// W per mechanical horsepower (550 ft lbf/s).
pub const HP_TO_W: f64 = 745.699_871_582_270_2;
/// N m per ft lbf (torques, moments).
pub const FT_LBF_TO_N_M: f64 = FT_TO_M * LBF_TO_N;
/// Standard gravity.
pub const G0_M_PER_S2: f64 = 9.806_65;
