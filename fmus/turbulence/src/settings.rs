//! Parameter and input values as the master set them, each checked on the way in, and the
//! library objects built from them (the Dryden parameters in use and the gust).

use crate::{name_of, start, vr};
use fmi2::ModelError;
use turbulence::standard::mil_f_8785c;
use turbulence::{DrydenParameters, Gust, GustAxis, Intensity};

/// Every parameter.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Settings {
    pub seed: i32,
    /// 0 custom, 1 light, 2 moderate, 3 severe.
    pub intensity: i32,
    pub altitude_m: f64,
    /// 0: the intensity's reference W20.
    pub wind_at_20ft_m_per_s: f64,
    pub sigma_m_per_s: [f64; 3],
    pub length_m: [f64; 3],
    pub gust_amplitude_m_per_s: f64,
    pub gust_length_m: f64,
    pub gust_start_time_s: f64,
    pub gust_axis: i32,
    /// Ramp-in time of the turbulence, s (0: none).
    pub ramp_s: f64,
}

/// The two inputs, as last set.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Inputs {
    pub airspeed_m_per_s: f64,
    pub heading_rad: f64,
}

/// Number of Real parameters (the state bytes store them in [`Settings::reals`] order).
pub const N_REAL_PARAMETERS: usize = 12;

fn refuse(vr: u32, value: f64, why: &str) -> ModelError {
    ModelError::Error(format!("{} = {value} refused: {why}", name_of(vr)))
}

impl Settings {
    #[must_use]
    pub fn from_start_values() -> Self {
        Self {
            seed: start::TURBULENCE_SEED,
            intensity: start::TURBULENCE_INTENSITY,
            altitude_m: start::TURBULENCE_ALTITUDE,
            wind_at_20ft_m_per_s: start::TURBULENCE_WIND_AT20FT,
            sigma_m_per_s: [
                start::TURBULENCE_SIGMA_U,
                start::TURBULENCE_SIGMA_V,
                start::TURBULENCE_SIGMA_W,
            ],
            length_m: [
                start::TURBULENCE_LENGTH_U,
                start::TURBULENCE_LENGTH_V,
                start::TURBULENCE_LENGTH_W,
            ],
            gust_amplitude_m_per_s: start::GUST_AMPLITUDE,
            gust_length_m: start::GUST_LENGTH,
            gust_start_time_s: start::GUST_START_TIME,
            gust_axis: start::GUST_AXIS,
            ramp_s: start::TURBULENCE_RAMP_TIME,
        }
    }

    /// Checks a Real parameter's value before it is set (every Real parameter names its field
    /// in the table): finite, and not negative or positive where the physics needs it.
    ///
    /// # Errors
    /// The refusal, naming the variable; nothing changes.
    pub fn check_real(vr: u32, value: f64) -> Result<(), ModelError> {
        if !value.is_finite() {
            return Err(refuse(vr, value, "not finite"));
        }
        match vr {
            vr::TURBULENCE_SIGMA_U
            | vr::TURBULENCE_SIGMA_V
            | vr::TURBULENCE_SIGMA_W
            | vr::TURBULENCE_ALTITUDE
            | vr::TURBULENCE_WIND_AT20FT
            | vr::TURBULENCE_RAMP_TIME
                if value < 0.0 =>
            {
                Err(refuse(vr, value, "must not be negative"))
            }
            vr::TURBULENCE_LENGTH_U
            | vr::TURBULENCE_LENGTH_V
            | vr::TURBULENCE_LENGTH_W
            | vr::GUST_LENGTH
                if value <= 0.0 =>
            {
                Err(refuse(vr, value, "must be positive"))
            }
            _ => Ok(()),
        }
    }

    /// Checks an Integer parameter's value before it is set: the intensity and gust axis codes.
    ///
    /// # Errors
    /// An unknown code, with the codes listed; nothing changes.
    pub fn check_integer(vr: u32, value: i32) -> Result<(), ModelError> {
        match vr {
            vr::TURBULENCE_INTENSITY => intensity_of(value).map(|_| ()),
            vr::GUST_AXIS => GustAxis::from_code(value).map(|_| ()).map_err(|_| {
                ModelError::Error(format!(
                    "gust.axis = {value} refused: 1 = north, 2 = east, 3 = down"
                ))
            }),
            _ => Ok(()),
        }
    }

    /// The intensities and lengths in use: the standard's for intensity 1-3, the custom ones
    /// for 0.
    ///
    /// # Errors
    /// Values the library refuses (the setters keep them out; a decoded state could not).
    pub fn dryden(&self) -> Result<DrydenParameters, ModelError> {
        let wind = (self.wind_at_20ft_m_per_s > 0.0).then_some(self.wind_at_20ft_m_per_s);
        let p = match intensity_of(self.intensity)? {
            Some(level) => mil_f_8785c(level, self.altitude_m, wind),
            None => DrydenParameters::new(self.sigma_m_per_s, self.length_m),
        };
        p.map_err(ModelError::error)
    }

    /// The gust.
    ///
    /// # Errors
    /// As [`Self::dryden`].
    pub fn gust(&self) -> Result<Gust, ModelError> {
        GustAxis::from_code(self.gust_axis)
            .and_then(|axis| {
                Gust::new(
                    self.gust_amplitude_m_per_s,
                    self.gust_length_m,
                    self.gust_start_time_s,
                    axis,
                )
            })
            .map_err(ModelError::error)
    }

    /// The Real parameters in a fixed order (state bytes).
    pub(crate) fn reals(&self) -> [f64; N_REAL_PARAMETERS] {
        let [su, sv, sw] = self.sigma_m_per_s;
        let [lu, lv, lw] = self.length_m;
        [
            self.altitude_m,
            self.wind_at_20ft_m_per_s,
            su,
            sv,
            sw,
            lu,
            lv,
            lw,
            self.gust_amplitude_m_per_s,
            self.gust_length_m,
            self.gust_start_time_s,
            self.ramp_s,
        ]
    }

    pub(crate) fn from_parts(a: &[f64; N_REAL_PARAMETERS], ints: [i32; 3]) -> Self {
        Self {
            seed: ints[0],
            intensity: ints[1],
            altitude_m: a[0],
            wind_at_20ft_m_per_s: a[1],
            sigma_m_per_s: [a[2], a[3], a[4]],
            length_m: [a[5], a[6], a[7]],
            gust_amplitude_m_per_s: a[8],
            gust_length_m: a[9],
            gust_start_time_s: a[10],
            gust_axis: ints[2],
            ramp_s: a[11],
        }
    }
}

/// `None` for 0 (custom), the level for 1-3.
fn intensity_of(code: i32) -> Result<Option<Intensity>, ModelError> {
    match code {
        0 => Ok(None),
        1 => Ok(Some(Intensity::Light)),
        2 => Ok(Some(Intensity::Moderate)),
        3 => Ok(Some(Intensity::Severe)),
        other => Err(ModelError::Error(format!(
            "turbulence.intensity = {other} refused: 0 = custom, 1 = light, 2 = moderate, 3 = severe"
        ))),
    }
}

impl Inputs {
    #[must_use]
    pub fn from_start_values() -> Self {
        Self {
            airspeed_m_per_s: start::AIRSPEED,
            heading_rad: start::HEADING,
        }
    }

    /// Checks an input's value before it is set: finite, and a non-negative airspeed.
    ///
    /// # Errors
    /// The refusal, naming the input; nothing changes.
    pub fn check_real(vr: u32, value: f64) -> Result<(), ModelError> {
        if !value.is_finite() {
            return Err(refuse(vr, value, "not finite (state unchanged)"));
        }
        if vr == vr::AIRSPEED && value < 0.0 {
            return Err(refuse(vr, value, "must not be negative (state unchanged)"));
        }
        Ok(())
    }
}
