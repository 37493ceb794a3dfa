//! Flight-condition arguments (paper units on the command line) and sweep ranges.

use clap::Args;
use uh60::trim::{LateralConstraint, TrimRequest};
use uh60::units::{DEG_TO_RAD, FT_TO_M, KT_TO_M_PER_S};

use crate::CliError;

/// The steady flight condition, in the paper's units.
#[derive(Debug, Clone, Args)]
pub struct ConditionArgs {
    /// True airspeed, kt.
    #[arg(long, default_value_t = 40.0)]
    pub airspeed_kt: f64,
    /// Rotor radius R_span, ft (22.8 to 31.5).
    #[arg(long, default_value_t = 26.8)]
    pub radius_ft: f64,
    /// Pressure altitude (ISA), ft.
    #[arg(long, default_value_t = 200.0)]
    pub altitude_ft: f64,
    /// ISA temperature offset, K.
    #[arg(long, default_value_t = 0.0)]
    pub temperature_offset_k: f64,
    /// Flight-path (climb) angle, deg.
    #[arg(long, default_value_t = 0.0)]
    pub flight_path_deg: f64,
    /// Sideslip, deg (the bank angle is then trimmed).
    #[arg(long, default_value_t = 0.0, conflicts_with = "zero_bank")]
    pub sideslip_deg: f64,
    /// Trim at zero bank angle (the sideslip is then trimmed).
    #[arg(long)]
    pub zero_bank: bool,
    /// Heading, deg.
    #[arg(long, default_value_t = 0.0)]
    pub heading_deg: f64,
    /// Steady turn rate, deg/s.
    #[arg(long, default_value_t = 0.0)]
    pub turn_rate_deg_per_s: f64,
}

impl ConditionArgs {
    /// The trim request in SI.
    pub fn request(&self) -> TrimRequest {
        TrimRequest {
            airspeed_m_per_s: self.airspeed_kt * KT_TO_M_PER_S,
            flight_path_angle_rad: self.flight_path_deg * DEG_TO_RAD,
            lateral: if self.zero_bank {
                LateralConstraint::ZeroBank
            } else {
                LateralConstraint::Sideslip {
                    sideslip_rad: self.sideslip_deg * DEG_TO_RAD,
                }
            },
            heading_rad: self.heading_deg * DEG_TO_RAD,
            turn_rate_rad_per_s: self.turn_rate_deg_per_s * DEG_TO_RAD,
            altitude_m: self.altitude_ft * FT_TO_M,
            temperature_offset_k: self.temperature_offset_k,
            radius_m: self.radius_ft * FT_TO_M,
        }
    }
}

/// `start:stop:step`, inclusive of `stop` (to within a thousandth of a step).
pub fn parse_range(text: &str) -> Result<Vec<f64>, CliError> {
    let bad = |why: &str| CliError::Range(format!("'{text}': {why} (expected start:stop:step)"));
    let parts: Vec<&str> = text.split(':').collect();
    if parts.len() != 3 {
        return Err(bad("three fields needed"));
    }
    let num = |s: &str| s.trim().parse::<f64>().map_err(|_| bad("not a number"));
    let (start, stop, step) = (num(parts[0])?, num(parts[1])?, num(parts[2])?);
    if !(step.is_finite() && step > 0.0) {
        return Err(bad("step must be positive"));
    }
    if stop < start {
        return Err(bad("stop below start"));
    }
    let n = ((stop - start) / step + 1e-3).floor() as usize;
    if n > 10_000 {
        return Err(bad("more than 10000 points"));
    }
    Ok((0..=n).map(|i| start + i as f64 * step).collect())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ranges_are_inclusive_and_checked() {
        assert_eq!(parse_range("0:150:10").unwrap().len(), 16);
        let r = parse_range("22.8:31.5:0.1").unwrap();
        assert_eq!(r.len(), 88);
        assert!((r[87] - 31.5).abs() < 1e-9);
        assert!(parse_range("0:10").is_err());
        assert!(parse_range("0:10:0").is_err());
        assert!(parse_range("10:0:1").is_err());
        assert!(parse_range("a:1:1").is_err());
    }

    #[test]
    fn condition_converts_to_si() {
        let c = ConditionArgs {
            airspeed_kt: 40.0,
            radius_ft: 26.8,
            altitude_ft: 200.0,
            temperature_offset_k: 0.0,
            flight_path_deg: 0.0,
            sideslip_deg: 0.0,
            zero_bank: false,
            heading_deg: 90.0,
            turn_rate_deg_per_s: 0.0,
        };
        let r = c.request();
        // 1 kt = 1852/3600 m/s, 1 ft = 0.3048 m exactly.
        assert!((r.airspeed_m_per_s - 20.5778).abs() < 1e-4);
        assert!((r.radius_m - 8.16864).abs() < 1e-9);
        assert!((r.heading_rad - std::f64::consts::FRAC_PI_2).abs() < 1e-12);
    }
}
