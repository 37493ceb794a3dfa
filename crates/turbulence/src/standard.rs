//! The standard's turbulence intensities and scale lengths (MIL-F-8785C section 3.7, the same
//! numbers as MIL-HDBK-1797's Dryden form), as functions of the altitude above ground.
//!
//! The standard states them in ft and ft/s; these functions take and return metres:
//! - low altitude, h <= 1000 ft (h clipped at 10 ft below, where the formulas end):
//!   `L_w = h`, `L_u = L_v = h / (0.177 + 0.000823 h)^1.2`,
//!   `sigma_w = 0.1 W20`, `sigma_u = sigma_v = sigma_w / (0.177 + 0.000823 h)^0.4`,
//!   with W20 the wind speed at 20 ft (15, 30, 45 kt for light, moderate, severe);
//! - medium/high altitude, h >= 2000 ft: `L_u = L_v = L_w = 1750 ft` and
//!   `sigma_u = sigma_v = sigma_w` from the probability-of-exceedance curves of Figure 7
//!   (light 1e-2, moderate 1e-3, severe 1e-5), linearly interpolated between the tabulated
//!   altitudes;
//! - in between, each sigma and each length linearly in altitude from its low-altitude value at
//!   1000 ft to its medium/high-altitude value at 2000 ft (at 1000 ft the low-altitude values are
//!   already isotropic: `0.177 + 0.000823 * 1000 = 1`).
//!
//! Length convention: MIL-F-8785C's (the v and w spectra written with `L_v`, `L_w`).
//! MIL-HDBK-1797 writes the same spectra with `2 L_v`, `2 L_w`: its low-altitude `L_w = h / 2`
//! and `L_v = L_u / 2` describe the same turbulence as the lengths here.

use crate::error::TurbulenceError;
use crate::DrydenParameters;

const FT_TO_M: f64 = 0.3048;
const KT_TO_M_PER_S: f64 = 1852.0 / 3600.0;

/// Lowest altitude of the low-altitude formulas, ft.
pub const LOW_ALTITUDE_FLOOR_FT: f64 = 10.0;
/// Upper end of the low-altitude model and lower end of the medium/high-altitude model, ft.
pub const LOW_ALTITUDE_TOP_FT: f64 = 1000.0;
/// Lower end of the medium/high-altitude model, ft (between 1000 and 2000 ft sigma and L are
/// interpolated linearly in altitude).
pub const MEDIUM_ALTITUDE_BOTTOM_FT: f64 = 2000.0;
/// Medium/high-altitude scale length, ft (section 3.7.2.1).
pub const HIGH_ALTITUDE_LENGTH_FT: f64 = 1750.0;

/// The standard's qualitative intensities.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Intensity {
    /// Probability of exceedance 1e-2 at medium/high altitude, W20 = 15 kt at low altitude.
    Light,
    /// Probability of exceedance 1e-3 at medium/high altitude, W20 = 30 kt at low altitude.
    Moderate,
    /// Probability of exceedance 1e-5 at medium/high altitude, W20 = 45 kt at low altitude.
    Severe,
}

impl Intensity {
    /// Wind speed at 20 ft of the low-altitude model (Figure 11's reference values), m/s.
    #[must_use]
    pub fn wind_at_20ft_m_per_s(self) -> f64 {
        let kt = match self {
            Intensity::Light => 15.0,
            Intensity::Moderate => 30.0,
            Intensity::Severe => 45.0,
        };
        kt * KT_TO_M_PER_S
    }

    /// Row of [`EXCEEDANCE_SIGMA_FT_PER_S`] (probability of exceedance 1e-2, 1e-3, 1e-5).
    fn exceedance_row(self) -> usize {
        match self {
            Intensity::Light => 2,
            Intensity::Moderate => 3,
            Intensity::Severe => 5,
        }
    }
}

/// Altitudes of Figure 7's curves, ft.
pub const EXCEEDANCE_ALTITUDES_FT: [f64; 12] = [
    500.0, 1750.0, 3750.0, 7500.0, 15000.0, 25000.0, 35000.0, 45000.0, 55000.0, 65000.0, 75000.0,
    80000.0,
];

/// MIL-F-8785C Figure 7, medium/high-altitude turbulence intensity (ft/s) at
/// [`EXCEEDANCE_ALTITUDES_FT`], one row per probability of exceedance: 1e-1, 2e-2, 1e-2 (light),
/// 1e-3 (moderate), 1e-4, 1e-5 (severe), 1e-6 (the curves as tabulated for simulation, e.g. in
/// NASA CR-1998-206937).
pub const EXCEEDANCE_SIGMA_FT_PER_S: [[f64; 12]; 7] = [
    [3.2, 2.2, 1.5, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
    [4.2, 3.6, 3.3, 1.6, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
    [6.6, 6.9, 7.4, 6.7, 4.6, 2.7, 0.4, 0.0, 0.0, 0.0, 0.0, 0.0],
    [8.6, 9.6, 10.6, 10.1, 8.0, 6.6, 5.0, 4.2, 2.7, 0.0, 0.0, 0.0],
    [
        11.8, 13.0, 16.0, 15.1, 11.6, 9.7, 8.1, 8.2, 7.9, 4.9, 3.2, 2.1,
    ],
    [
        15.6, 17.6, 23.0, 23.6, 22.1, 20.0, 16.0, 15.1, 12.1, 7.9, 6.2, 5.1,
    ],
    [
        18.7, 21.5, 28.4, 30.2, 30.7, 31.0, 25.2, 23.1, 17.5, 10.7, 8.4, 7.2,
    ],
];

fn checked_altitude_ft(altitude_m: f64) -> Result<f64, TurbulenceError> {
    if !altitude_m.is_finite() || altitude_m < 0.0 {
        return Err(TurbulenceError::Altitude(altitude_m));
    }
    Ok(altitude_m / FT_TO_M)
}

/// Low-altitude model at `altitude_m` above ground (clipped to 10 .. 1000 ft) with the wind
/// speed `wind_at_20ft_m_per_s` at 20 ft.
///
/// # Errors
/// A negative or non-finite altitude or wind speed.
pub fn low_altitude(
    altitude_m: f64,
    wind_at_20ft_m_per_s: f64,
) -> Result<DrydenParameters, TurbulenceError> {
    let h = checked_altitude_ft(altitude_m)?.clamp(LOW_ALTITUDE_FLOOR_FT, LOW_ALTITUDE_TOP_FT);
    if !wind_at_20ft_m_per_s.is_finite() || wind_at_20ft_m_per_s < 0.0 {
        return Err(TurbulenceError::WindAt20ft(wind_at_20ft_m_per_s));
    }
    let k = 0.177 + 0.000823 * h;
    let length_u_ft = h / libm::pow(k, 1.2);
    let sigma_w = 0.1 * wind_at_20ft_m_per_s;
    let sigma_u = sigma_w / libm::pow(k, 0.4);
    DrydenParameters::new(
        [sigma_u, sigma_u, sigma_w],
        [length_u_ft * FT_TO_M, length_u_ft * FT_TO_M, h * FT_TO_M],
    )
}

/// Figure 7's intensity at `altitude_ft` (linear between tabulated altitudes, the end values
/// beyond them), m/s.
#[must_use]
pub fn exceedance_sigma_m_per_s(intensity: Intensity, altitude_ft: f64) -> f64 {
    let row = &EXCEEDANCE_SIGMA_FT_PER_S[intensity.exceedance_row()];
    let h = &EXCEEDANCE_ALTITUDES_FT;
    let ft = if altitude_ft <= h[0] {
        row[0]
    } else if altitude_ft >= h[h.len() - 1] {
        row[row.len() - 1]
    } else {
        let i = h.partition_point(|&a| a <= altitude_ft) - 1;
        let f = (altitude_ft - h[i]) / (h[i + 1] - h[i]);
        row[i] + f * (row[i + 1] - row[i])
    };
    ft * FT_TO_M
}

/// Medium/high-altitude model at `altitude_m` (meant for 2000 ft and above).
///
/// # Errors
/// A negative or non-finite altitude.
pub fn medium_high_altitude(
    altitude_m: f64,
    intensity: Intensity,
) -> Result<DrydenParameters, TurbulenceError> {
    let h = checked_altitude_ft(altitude_m)?;
    let sigma = exceedance_sigma_m_per_s(intensity, h);
    let length = HIGH_ALTITUDE_LENGTH_FT * FT_TO_M;
    DrydenParameters::new([sigma; 3], [length; 3])
}

/// The standard's parameters for `intensity` at `altitude_m` above ground: the low-altitude,
/// the interpolated or the medium/high-altitude model. `wind_at_20ft_m_per_s` replaces the
/// intensity's reference W20 (15 / 30 / 45 kt) of the low-altitude model when given.
///
/// # Errors
/// A negative or non-finite altitude or wind speed.
pub fn mil_f_8785c(
    intensity: Intensity,
    altitude_m: f64,
    wind_at_20ft_m_per_s: Option<f64>,
) -> Result<DrydenParameters, TurbulenceError> {
    let w20 = wind_at_20ft_m_per_s.unwrap_or_else(|| intensity.wind_at_20ft_m_per_s());
    let h = checked_altitude_ft(altitude_m)?;
    if h <= LOW_ALTITUDE_TOP_FT {
        return low_altitude(altitude_m, w20);
    }
    if h >= MEDIUM_ALTITUDE_BOTTOM_FT {
        return medium_high_altitude(altitude_m, intensity);
    }
    let low = low_altitude(LOW_ALTITUDE_TOP_FT * FT_TO_M, w20)?;
    let high = medium_high_altitude(MEDIUM_ALTITUDE_BOTTOM_FT * FT_TO_M, intensity)?;
    let f = (h - LOW_ALTITUDE_TOP_FT) / (MEDIUM_ALTITUDE_BOTTOM_FT - LOW_ALTITUDE_TOP_FT);
    let mix = |a: [f64; 3], b: [f64; 3]| [0, 1, 2].map(|i| a[i] + f * (b[i] - a[i]));
    DrydenParameters::new(
        mix(low.sigma_m_per_s, high.sigma_m_per_s),
        mix(low.length_m, high.length_m),
    )
}
