//! Refused parameters and inputs.

/// Why a turbulence or gust setting, or a step's input, was refused.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum TurbulenceError {
    /// An RMS intensity sigma that is negative or not finite ([`crate::DrydenParameters::new`]).
    #[error("sigma {axis} = {value} m/s refused: must be finite and not negative")]
    Sigma {
        /// The component, `'u'`, `'v'` or `'w'` (along the heading, to its right, down).
        axis: char,
        /// The refused intensity, m/s.
        value: f64,
    },
    /// A scale length L that is zero, negative or not finite.
    #[error("scale length {axis} = {value} m refused: must be finite and positive")]
    Length {
        /// The component, `'u'`, `'v'` or `'w'`.
        axis: char,
        /// The refused scale length L, m.
        value: f64,
    },
    /// A height above ground (m) that is negative or not finite, given to the standard's
    /// intensities and lengths.
    #[error("altitude {0} m refused: must be finite and not negative (height above ground)")]
    Altitude(f64),
    /// A wind speed at 20 ft W20 (m/s) that is negative or not finite (low-altitude model).
    #[error("wind speed at 20 ft {0} m/s refused: must be finite and not negative")]
    WindAt20ft(f64),
    /// A gust peak velocity A (m/s) that is NaN or infinite (any sign is allowed: it gives the
    /// direction along the axis).
    #[error("gust amplitude {0} m/s refused: not finite")]
    GustAmplitude(f64),
    /// A whole gust length L = 2 d_m (m) that is zero, negative or not finite.
    #[error("gust length {0} m refused: must be finite and positive")]
    GustLength(f64),
    /// A gust start time (s) that is NaN or infinite.
    #[error("gust start time {0} s refused: not finite")]
    GustStart(f64),
    /// A ramp-in time (s) that is negative or not finite.
    #[error("ramp-in time {0} s refused: must be finite and not negative")]
    RampTime(f64),
    /// The FMU's `gust.axis` Integer is not 1, 2 or 3.
    #[error("gust axis {0} refused: 1 = north, 2 = east, 3 = down")]
    GustAxis(i32),
    /// The airspeed a step is flown at (m/s) is negative or not finite.
    #[error("airspeed {0} m/s refused: must be finite and not negative")]
    Airspeed(f64),
    /// The heading a sample is taken at (rad) is NaN or infinite.
    #[error("heading {0} rad refused: not finite")]
    Heading(f64),
    /// A communication step whose start time is not finite or whose size is not finite and positive.
    #[error("step from t = {t} s of h = {h} s refused: must be finite, h positive")]
    Step {
        /// The step's start time, s.
        t: f64,
        /// The step size, s.
        h: f64,
    },
}
