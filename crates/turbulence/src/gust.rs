//! The discrete gust of MIL-F-8785C section 3.7.4 (MIL-HDBK-1797 alike): the 1-cosine shape
//! over the distance flown into it.
//!
//! The standard's build-up is `v = (v_m / 2) (1 - cos(pi x / d_m))` for `0 <= x <= d_m`; the
//! full gust here builds up over `d_m` and decays symmetrically over the next `d_m`:
//! `v(x) = (A / 2) (1 - cos(2 pi x / L))` for `0 <= x <= L`, 0 elsewhere, with
//! **`L = 2 d_m` the whole length** (`gust.length`), the peak `A` at `x = L / 2`. The distance
//! `x` is flown through the air mass from `gust.startTime` on (the gust is frozen in the air
//! like the turbulence): `x = integral of V dt`, so at constant airspeed V the gust lasts
//! `L / V` seconds.

use crate::error::TurbulenceError;

/// Which NED axis the gust blows along (its amplitude's sign gives the direction).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum GustAxis {
    /// Along north (code 1).
    North,
    /// Along east (code 2).
    East,
    /// Along down (code 3): a positive amplitude blows downward.
    Down,
}

impl GustAxis {
    /// From the FMU's Integer: 1 = north, 2 = east, 3 = down.
    ///
    /// # Errors
    /// Any other number.
    pub fn from_code(code: i32) -> Result<Self, TurbulenceError> {
        match code {
            1 => Ok(GustAxis::North),
            2 => Ok(GustAxis::East),
            3 => Ok(GustAxis::Down),
            other => Err(TurbulenceError::GustAxis(other)),
        }
    }

    /// Index in a north-east-down vector.
    #[must_use]
    pub fn index(self) -> usize {
        match self {
            GustAxis::North => 0,
            GustAxis::East => 1,
            GustAxis::Down => 2,
        }
    }
}

/// One 1-cosine gust.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Gust {
    /// Peak air velocity along the axis, m/s (0: no gust).
    pub amplitude_m_per_s: f64,
    /// Whole length, build-up and decay, m (twice the standard's `d_m`).
    pub length_m: f64,
    /// Time at which the aircraft enters the gust, s.
    pub start_time_s: f64,
    /// The NED axis the gust blows along.
    pub axis: GustAxis,
}

impl Gust {
    /// A checked gust.
    ///
    /// # Errors
    /// A non-finite amplitude or start time, a length that is not finite and positive.
    pub fn new(
        amplitude_m_per_s: f64,
        length_m: f64,
        start_time_s: f64,
        axis: GustAxis,
    ) -> Result<Self, TurbulenceError> {
        if !amplitude_m_per_s.is_finite() {
            return Err(TurbulenceError::GustAmplitude(amplitude_m_per_s));
        }
        if !length_m.is_finite() || length_m <= 0.0 {
            return Err(TurbulenceError::GustLength(length_m));
        }
        if !start_time_s.is_finite() {
            return Err(TurbulenceError::GustStart(start_time_s));
        }
        Ok(Self {
            amplitude_m_per_s,
            length_m,
            start_time_s,
            axis,
        })
    }

    /// The gust's speed after flying `distance_m` into it, m/s.
    #[must_use]
    pub fn speed_at(&self, distance_m: f64) -> f64 {
        if distance_m <= 0.0 || distance_m >= self.length_m {
            return 0.0;
        }
        let phase = 2.0 * std::f64::consts::PI * distance_m / self.length_m;
        0.5 * self.amplitude_m_per_s * (1.0 - libm::cos(phase))
    }

    /// The gust as a north-east-down air velocity after `distance_m` into it, m/s.
    #[must_use]
    pub fn ned_at(&self, distance_m: f64) -> [f64; 3] {
        let mut v = [0.0; 3];
        v[self.axis.index()] = self.speed_at(distance_m);
        v
    }

    /// Distance flown into the gust over the step `[t, t + h]` at airspeed `v`: the part of the
    /// step after the start time.
    #[must_use]
    pub fn distance_in_step(&self, t_s: f64, h_s: f64, airspeed_m_per_s: f64) -> f64 {
        let end = t_s + h_s;
        if end <= self.start_time_s {
            0.0
        } else {
            airspeed_m_per_s * (end - t_s.max(self.start_time_s))
        }
    }
}
