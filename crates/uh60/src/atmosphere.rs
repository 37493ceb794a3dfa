//! International Standard Atmosphere (ISO 2533) with a temperature offset.
//!
//! Troposphere (lapse rate 6.5 K/km) to 11 km and the isothermal lower stratosphere to 20 km;
//! altitudes outside 0..20 km are clamped (the vehicle never flies there, a clamp is safer than
//! an error in a hot path). A temperature offset `dT` shifts the temperature at a given
//! *pressure* altitude: pressure follows the standard profile, density follows `p / (R T)`.
//!
//! GenHel (J-GenHel) uses a sea-level speed of sound of 1135 ft/s; this module uses the ISA value
//! (340.294 m/s = 1116.4 ft/s) so that Mach numbers are physical.

/// Sea-level standard temperature, K.
pub const T0_K: f64 = 288.15;
/// Sea-level standard pressure, Pa.
pub const P0_PA: f64 = 101_325.0;
/// Specific gas constant of dry air, J/(kg K).
pub const R_AIR_J_PER_KG_K: f64 = 287.052_87;
/// Ratio of specific heats of air.
pub const GAMMA_AIR: f64 = 1.4;
/// Tropospheric lapse rate, K/m.
pub const LAPSE_K_PER_M: f64 = 0.0065;
/// Tropopause altitude, m.
pub const TROPOPAUSE_M: f64 = 11_000.0;
/// Highest altitude modelled, m.
pub const CEILING_M: f64 = 20_000.0;
const G0: f64 = crate::units::G0_M_PER_S2;

/// Air properties at one altitude.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AirState {
    /// Static temperature, K (ISA plus the offset).
    pub temperature_k: f64,
    /// Static pressure, Pa.
    pub pressure_pa: f64,
    /// Density, kg/m^3.
    pub density_kg_per_m3: f64,
    /// Speed of sound sqrt(gamma R T), m/s.
    pub speed_of_sound_m_per_s: f64,
}

/// ISA properties at geopotential altitude `altitude_m` with temperature offset `dt_k`.
#[must_use]
pub fn isa(altitude_m: f64, dt_k: f64) -> AirState {
    let h = altitude_m.clamp(0.0, CEILING_M);
    let exponent = G0 / (LAPSE_K_PER_M * R_AIR_J_PER_KG_K);
    let (t_std, p) = if h <= TROPOPAUSE_M {
        let t = T0_K - LAPSE_K_PER_M * h;
        (t, P0_PA * (t / T0_K).powf(exponent))
    } else {
        let t11 = T0_K - LAPSE_K_PER_M * TROPOPAUSE_M;
        let p11 = P0_PA * (t11 / T0_K).powf(exponent);
        (
            t11,
            p11 * (-(G0 / (R_AIR_J_PER_KG_K * t11)) * (h - TROPOPAUSE_M)).exp(),
        )
    };
    let t = t_std + dt_k;
    AirState {
        temperature_k: t,
        pressure_pa: p,
        density_kg_per_m3: p / (R_AIR_J_PER_KG_K * t),
        speed_of_sound_m_per_s: (GAMMA_AIR * R_AIR_J_PER_KG_K * t).sqrt(),
    }
}

/// Sea-level standard density, kg/m^3 (1.225).
#[must_use]
pub fn rho_sea_level_kg_per_m3() -> f64 {
    isa(0.0, 0.0).density_kg_per_m3
}
