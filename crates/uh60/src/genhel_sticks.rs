//! GenHel's stick positions in inches and the project's percent, one conversion for every
//! comparison with GenHel (TM-85890 Table 4) and J-GenHel.
//!
//! Travel from J-GenHel's `perc2in` (`[controls.jgenhel_mixer]` of the data file): 10 in of
//! cyclic and collective and 5.38 in of pedal are 100 %. TM-85890 measures the cyclic and the
//! pedal from centre (its longitudinal stick positive aft, as the mixer's 100 % is full aft) and
//! the collective from the bottom, so centre is 50 % on the cyclic and pedal axes and the bottom is
//! 0 % on the collective. TM-85890's own collective rigging (`[controls.tm85890_rigging_secondary]`)
//! gives the root blade pitch for the collective inches, the second reading of Table 4 in degrees.

use serde::Deserialize;

use crate::data::{DataError, UH60A_GENHEL_PARAMETERS};
use crate::Sticks;

/// Stick positions in GenHel's inches: cyclic and pedal from centre, collective from the bottom.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SticksIn {
    /// Lateral cyclic from centre, in (positive right; 10 in of travel).
    pub lateral_in: f64,
    /// Positive aft (TM-85890's sign).
    pub longitudinal_in: f64,
    /// Collective from the bottom of its travel, in (10 in of travel).
    pub collective_in: f64,
    /// Pedal from centre, in (positive right pedal; 5.38 in of travel).
    pub pedal_in: f64,
}

#[derive(Deserialize)]
struct JgenhelMixer {
    perc2in_diag: [f64; 4],
}
#[derive(Deserialize)]
struct Tm85890Rigging {
    c5_collective_root_pitch_at_bottom_rad: f64,
    c6_collective_rad_per_in: f64,
}
#[derive(Deserialize)]
struct Controls {
    jgenhel_mixer: JgenhelMixer,
    tm85890_rigging_secondary: Tm85890Rigging,
}
#[derive(Deserialize)]
struct File {
    controls: Controls,
}

/// The conversion, with the travel and rigging of the data file.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GenhelSticks {
    /// Inches per percent, [lateral, longitudinal, collective, pedal].
    in_per_pct: [f64; 4],
    collective_root_pitch_at_bottom_rad: f64,
    collective_rad_per_in: f64,
}

/// Percent at the origin of GenHel's inches: centre for the cyclic and pedal, bottom for the
/// collective.
const ORIGIN_PCT: [f64; 4] = [50.0, 50.0, 0.0, 50.0];

impl GenhelSticks {
    /// The UH-60A's travel and TM-85890's collective rigging.
    pub fn uh60a() -> Result<Self, DataError> {
        let f: File = toml::from_str(UH60A_GENHEL_PARAMETERS).map_err(|e| DataError::Invalid {
            file: "uh60a_genhel_parameters.toml",
            reason: e.to_string(),
        })?;
        let r = f.controls.tm85890_rigging_secondary;
        Ok(Self {
            in_per_pct: f.controls.jgenhel_mixer.perc2in_diag,
            collective_root_pitch_at_bottom_rad: r.c5_collective_root_pitch_at_bottom_rad,
            collective_rad_per_in: r.c6_collective_rad_per_in,
        })
    }

    /// GenHel's inches to the project's percent (throttle 0: GenHel's stick table has none, and
    /// the mixer does not read it).
    #[must_use]
    pub fn to_pct(&self, s: &SticksIn) -> Sticks {
        let inches = [s.lateral_in, s.longitudinal_in, s.collective_in, s.pedal_in];
        let p: [f64; 4] = std::array::from_fn(|i| ORIGIN_PCT[i] + inches[i] / self.in_per_pct[i]);
        Sticks::from_flight(p, 0.0)
    }

    /// The project's percent to GenHel's inches.
    #[must_use]
    pub fn to_inches(&self, s: &Sticks) -> SticksIn {
        let pct = s.flight();
        let i: [f64; 4] = std::array::from_fn(|k| (pct[k] - ORIGIN_PCT[k]) * self.in_per_pct[k]);
        SticksIn {
            lateral_in: i[0],
            longitudinal_in: i[1],
            collective_in: i[2],
            pedal_in: i[3],
        }
    }

    /// Root blade pitch (twist zero) for GenHel's collective inches through TM-85890's own
    /// rigging, `C5 + C6 x inches`, rad.
    #[must_use]
    pub fn tm85890_root_collective_rad(&self, collective_in: f64) -> f64 {
        self.collective_root_pitch_at_bottom_rad + self.collective_rad_per_in * collective_in
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn full_travel_is_ten_inches_of_stick_and_5_38_of_pedal() {
        let g = GenhelSticks::uh60a().unwrap();
        let full = g.to_pct(&SticksIn {
            lateral_in: 5.0,
            longitudinal_in: -5.0,
            collective_in: 10.0,
            pedal_in: 2.69,
        });
        assert!((full.lateral - 100.0).abs() < 1e-12);
        assert!(full.longitudinal.abs() < 1e-12);
        assert!((full.collective - 100.0).abs() < 1e-12);
        assert!((full.pedal - 100.0).abs() < 1e-12);
        let centre = g.to_inches(&Sticks::new(50.0, 50.0, 0.0, 50.0, 0.0));
        assert_eq!(
            [
                centre.lateral_in,
                centre.longitudinal_in,
                centre.collective_in,
                centre.pedal_in
            ],
            [0.0; 4]
        );
    }

    #[test]
    fn the_two_directions_are_inverse() {
        let g = GenhelSticks::uh60a().unwrap();
        let s = SticksIn {
            lateral_in: 0.33,
            longitudinal_in: -1.26,
            collective_in: 5.719,
            pedal_in: 0.41,
        };
        let back = g.to_inches(&g.to_pct(&s));
        for (a, b) in [
            (back.lateral_in, s.lateral_in),
            (back.longitudinal_in, s.longitudinal_in),
            (back.collective_in, s.collective_in),
            (back.pedal_in, s.pedal_in),
        ] {
            assert!((a - b).abs() < 1e-12, "{a} vs {b}");
        }
    }

    #[test]
    fn tm85890_collective_gain_agrees_with_the_mixer_within_its_travel() {
        // TM-85890: C6 = 0.02792 rad/in = 1.600 deg/in; the mixer (J-GenHel): 0.15636 deg/% x
        // 10 %/in = 1.564 deg/in. Independent sources of one gain: they agree to 2.3 %, which
        // is what makes 10 in the collective's travel (a wrong travel would be a factor off).
        let g = GenhelSticks::uh60a().unwrap();
        let tm_deg_per_in =
            (g.tm85890_root_collective_rad(1.0) - g.tm85890_root_collective_rad(0.0)).to_degrees();
        let mixer = crate::mixer::Mixer::uh60a().unwrap();
        let theta0 = |collective_pct| {
            mixer.jgenhel_deg(&Sticks::new(50.0, 50.0, collective_pct, 50.0, 0.0))[2]
        };
        let mixer_deg_per_in = theta0(10.0) - theta0(0.0);
        assert!((tm_deg_per_in - 1.600).abs() < 1e-3, "{tm_deg_per_in}");
        assert!(
            (tm_deg_per_in - mixer_deg_per_in).abs() / mixer_deg_per_in < 0.025,
            "TM {tm_deg_per_in} deg/in, mixer {mixer_deg_per_in} deg/in"
        );
    }
}
