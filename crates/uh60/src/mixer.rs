//! Mixing unit: pilot stick percentages to blade pitch controls.
//!
//! Stick convention (J-GenHel's, kept): every axis 0..100 %, 50 % centred.
//! - lateral: 0 % full left, 100 % full right;
//! - longitudinal: 0 % full forward, 100 % full aft;
//! - collective: 0 % bottom, 100 % top;
//! - pedal: 0 % full left, 100 % full right.
//!
//! Blade-pitch convention of the project: `theta = theta0 + twist + theta1c cos(psi_b) +
//! theta1s sin(psi_b)`, `psi_b` from the tail boom in the direction of rotation (counter-clockwise
//! seen from above, so `psi_b = 90 deg` is the advancing, starboard side). J-GenHel writes the pitch
//! as `theta1c_jg cos(psi_b + DELSP) + theta1s_jg sin(psi_b + DELSP)` with the swashplate phase
//! `DELSP = -9.7 deg` and the same `psi_b` (checked below), so
//! `theta1c = theta1c_jg cos DELSP + theta1s_jg sin DELSP`,
//! `theta1s = theta1s_jg cos DELSP - theta1c_jg sin DELSP`.
//!
//! Known answers that fix the signs (tests in `tests/airframe_mixer.rs`): aft stick raises
//! theta1s (maximum pitch on the advancing side, maximum flap 90 deg later over the nose: disk
//! and nose up), right stick lowers theta1c (maximum pitch over the nose, maximum flap on the
//! retreating left side: disk tilts right), right pedal lowers the tail-rotor pitch (less thrust to
//! starboard, nose right); with all sticks centred the cyclic has the signs of a low-speed trim
//! (theta1s < 0, theta1c > 0), as the study's 40 kt trim.
//! The tail-rotor pitch returned is the mixer output before the tail rotor's own +5 deg bias and
//! its delta3 coupling (both in `crate::tail_rotor`), as the CR-166309 range 0.1..29.9 deg is.

use crate::data::{DataError, UH60A_GENHEL_PARAMETERS};
use crate::units::DEG_TO_RAD;
use crate::Sticks;
use serde::Deserialize;

/// Blade pitch controls, rad, in the project convention.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct PitchControls {
    /// Main-rotor collective pitch theta0, rad (positive: more pitch, more thrust).
    pub theta0_rad: f64,
    /// Main-rotor longitudinal cyclic theta1s, the `sin(psi_b)` harmonic, rad (positive: most
    /// pitch on the advancing side, the disk tilting aft; raised by aft stick).
    pub theta1s_rad: f64,
    /// Main-rotor lateral cyclic theta1c, the `cos(psi_b)` harmonic, rad (positive: most pitch
    /// over the tail, the disk tilting left; lowered by right stick).
    pub theta1c_rad: f64,
    /// Tail-rotor collective from the mixer (before the tail rotor's bias and delta3), rad.
    pub theta0_tr_rad: f64,
}

#[derive(Deserialize)]
struct Affine {
    m_deg_per_pct: [[f64; 4]; 4],
    b_deg: [f64; 4],
}
#[derive(Deserialize)]
struct Controls {
    jgenhel_mixer_affine_equivalent: Affine,
}
#[derive(Deserialize)]
struct MainRotorPhase {
    swashplate_phase_angle_deg: f64,
}
#[derive(Deserialize)]
struct File {
    controls: Controls,
    main_rotor: MainRotorPhase,
}

/// The linear mixing unit.
#[derive(Debug, Clone, PartialEq)]
pub struct Mixer {
    /// `[theta1c_jg, theta1s_jg, theta0, theta_tr]_deg = m * [lat, lon, coll, ped]_pct + b`.
    m_deg_per_pct: [[f64; 4]; 4],
    b_deg: [f64; 4],
    swashplate_phase_rad: f64,
}

impl Mixer {
    /// The J-GenHel mixer (its affine equivalent) with the GenHel swashplate phase, both read from
    /// the shipped `uh60a_genhel_parameters.toml`.
    ///
    /// # Errors
    /// [`DataError::Invalid`] when that file does not parse into the mixer's tables.
    pub fn uh60a() -> Result<Self, DataError> {
        let f: File = toml::from_str(UH60A_GENHEL_PARAMETERS).map_err(|e| DataError::Invalid {
            file: "uh60a_genhel_parameters.toml",
            reason: e.to_string(),
        })?;
        let a = f.controls.jgenhel_mixer_affine_equivalent;
        Ok(Self {
            m_deg_per_pct: a.m_deg_per_pct,
            b_deg: a.b_deg,
            swashplate_phase_rad: f.main_rotor.swashplate_phase_angle_deg * DEG_TO_RAD,
        })
    }

    /// J-GenHel's own outputs `[theta1c_jg, theta1s_jg, theta0, theta_tr]` in degrees (swashplate
    /// phase not applied), for checks against J-GenHel and CR-166309 ranges. The throttle of
    /// `s` does not reach the blades.
    #[must_use]
    pub fn jgenhel_deg(&self, s: &Sticks) -> [f64; 4] {
        let u = s.flight();
        let mut y = self.b_deg;
        for (yi, row) in y.iter_mut().zip(self.m_deg_per_pct.iter()) {
            *yi += row.iter().zip(u.iter()).map(|(m, x)| m * x).sum::<f64>();
        }
        y
    }

    /// Blade pitch controls in the project convention (swashplate phase applied).
    #[must_use]
    pub fn pitch(&self, s: &Sticks) -> PitchControls {
        let [c_jg, s_jg, theta0, theta_tr] = self.jgenhel_deg(s);
        let (sd, cd) = self.swashplate_phase_rad.sin_cos();
        PitchControls {
            theta0_rad: theta0 * DEG_TO_RAD,
            theta1c_rad: (c_jg * cd + s_jg * sd) * DEG_TO_RAD,
            theta1s_rad: (s_jg * cd - c_jg * sd) * DEG_TO_RAD,
            theta0_tr_rad: theta_tr * DEG_TO_RAD,
        }
    }
}
