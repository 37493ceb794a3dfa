//! Atmospheric turbulence and gusts as plain Rust (no FMI): Dryden turbulence after MIL-F-8785C
//! (equivalently MIL-HDBK-1797's Dryden form), the standard's intensities and scale lengths, and
//! the discrete 1-cosine gust, driven by a seeded, platform-independent white noise.
//!
//! - [`standard`]: sigma and L for light / moderate / severe turbulence at an altitude;
//! - [`dryden`]: the shaping filters, advanced exactly over any distance;
//! - [`gust`]: the 1-cosine gust over the distance flown into it;
//! - [`noise`]: the seeded generator and its state;
//! - [`spectrum`]: the closed-form spectra and autocorrelations (what the field must reproduce);
//! - [`Field`]: all of it over time, as the FMU flies it, with an optional ramp-in.
//!
//! Frames: u is the air velocity along the heading, v to the right of it, w down (the along-track
//! frame of the low-altitude model, taken with the aircraft's heading); the outputs rotate u and v
//! to north and east and add the gust, giving the air velocity over the ground (the wind) in NED.

pub mod dryden;
mod error;
pub mod gust;
pub mod noise;
pub mod spectrum;
pub mod standard;

pub use dryden::{DrydenParameters, DrydenState, Transitions};
pub use error::TurbulenceError;
pub use gust::{Gust, GustAxis};
pub use noise::{Noise, NoiseParts};
pub use standard::{mil_f_8785c, Intensity};

/// The field's values at one instant.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Sample {
    /// Turbulence along the heading, to its right, down, m/s.
    pub track_m_per_s: [f64; 3],
    /// Turbulence plus gust, north, east, down, m/s.
    pub wind_ned_m_per_s: [f64; 3],
}

/// The ramp-in factor `(1 - cos(pi t / T)) / 2` of the turbulence at `elapsed_s` into a ramp of
/// `ramp_s` (1 from `T` on, and always for `T = 0`): zero with zero slope at the start, one with
/// zero slope at its end, so the wind starts from calm without a step in it or in its rate.
#[must_use]
pub fn ramp_in_factor(elapsed_s: f64, ramp_s: f64) -> f64 {
    if elapsed_s >= ramp_s {
        1.0
    } else {
        0.5 * (1.0 - libm::cos(std::f64::consts::PI * elapsed_s.max(0.0) / ramp_s))
    }
}

/// Everything that evolves: the filter states, the distance into the gust, the generator, the
/// time flown.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FieldParts {
    /// The five scaled Dryden filter states.
    pub state: DrydenState,
    /// Distance flown into the gust since its start time, m (0 before it).
    pub gust_distance_m: f64,
    /// The generator's position: what the remaining draws are.
    pub noise: NoiseParts,
    /// Time flown since the start (the sum of the steps), s.
    pub elapsed_s: f64,
}

/// Turbulence and a gust flown through over time.
#[derive(Debug, Clone, PartialEq)]
pub struct Field {
    params: DrydenParameters,
    gust: Gust,
    state: DrydenState,
    gust_distance_m: f64,
    noise: Noise,
    /// Ramp-in time of the turbulence, s (0: none).
    ramp_s: f64,
    /// Time flown since the start, s.
    elapsed_s: f64,
    /// The last step's transitions (a pure function of the parameters and the distance).
    transitions: Transitions,
}

/// `x` with a negative zero made positive (a zero output is +0.0, bit for bit).
fn positive_zero(x: f64) -> f64 {
    x + 0.0
}

fn checked_airspeed(v: f64) -> Result<f64, TurbulenceError> {
    if v.is_finite() && v >= 0.0 {
        Ok(v)
    } else {
        Err(TurbulenceError::Airspeed(v))
    }
}

impl Field {
    /// The field at its start: the filter states drawn from their stationary distribution (the
    /// first five numbers of the seed's sequence), outside the gust, without a ramp-in.
    #[must_use]
    pub fn start(params: DrydenParameters, gust: Gust, seed: i32) -> Self {
        let mut noise = Noise::from_seed(seed);
        let state = DrydenState::stationary(noise.normals());
        Self {
            transitions: Transitions::new(&params, 0.0),
            params,
            gust,
            state,
            gust_distance_m: 0.0,
            noise,
            ramp_s: 0.0,
            elapsed_s: 0.0,
        }
    }

    /// This field with its turbulence (not the gust, which has its own start) scaled by
    /// [`ramp_in_factor`] over the first `ramp_s` seconds: an aircraft trimmed in calm air then
    /// flies into the turbulence instead of meeting its stationary value as a step at t = 0.
    /// The series is the unramped one, multiplied: the same from `ramp_s` on.
    ///
    /// # Errors
    /// A negative or non-finite `ramp_s`.
    pub fn ramped_in(mut self, ramp_s: f64) -> Result<Self, TurbulenceError> {
        if !ramp_s.is_finite() || ramp_s < 0.0 {
            return Err(TurbulenceError::RampTime(ramp_s));
        }
        self.ramp_s = ramp_s;
        Ok(self)
    }

    /// The ramp-in time, s (0: none).
    #[must_use]
    pub fn ramp_s(&self) -> f64 {
        self.ramp_s
    }

    /// The Dryden intensities and scale lengths the field was started with.
    #[must_use]
    pub fn parameters(&self) -> &DrydenParameters {
        &self.params
    }

    /// The 1-cosine gust the field was started with.
    #[must_use]
    pub fn gust(&self) -> &Gust {
        &self.gust
    }

    /// Advances over the communication step `[t, t + h]` flown at `airspeed_m_per_s` (held over
    /// the step): the field by the distance `V h`, the gust by the part of it after its start.
    /// Five normal numbers are drawn per step whatever the airspeed (the sequence depends on the
    /// number of steps only).
    ///
    /// # Errors
    /// A negative or non-finite airspeed, a non-finite t or an h that is not finite and
    /// positive; nothing changes.
    pub fn step(
        &mut self,
        t_s: f64,
        h_s: f64,
        airspeed_m_per_s: f64,
    ) -> Result<(), TurbulenceError> {
        if !t_s.is_finite() || !h_s.is_finite() || h_s <= 0.0 {
            return Err(TurbulenceError::Step { t: t_s, h: h_s });
        }
        let v = checked_airspeed(airspeed_m_per_s)?;
        let n = self.noise.normals();
        let distance_m = v * h_s;
        if distance_m != self.transitions.distance_m() {
            self.transitions = Transitions::new(&self.params, distance_m);
        }
        self.state.advance(&self.transitions, n);
        self.gust_distance_m += self.gust.distance_in_step(t_s, h_s, v);
        self.elapsed_s += h_s;
        Ok(())
    }

    /// The values now, with the along-track frame at `heading_rad` (from north towards east).
    ///
    /// # Errors
    /// A non-finite heading.
    pub fn sample(&self, heading_rad: f64) -> Result<Sample, TurbulenceError> {
        if !heading_rad.is_finite() {
            return Err(TurbulenceError::Heading(heading_rad));
        }
        let ramp = ramp_in_factor(self.elapsed_s, self.ramp_s);
        let [u, v, w] = self.state.components(&self.params).map(|x| ramp * x);
        let (s, c) = libm::sincos(heading_rad);
        let g = self.gust.ned_at(self.gust_distance_m);
        let wind = [u * c - v * s + g[0], u * s + v * c + g[1], w + g[2]];
        Ok(Sample {
            track_m_per_s: [u, v, w].map(positive_zero),
            wind_ned_m_per_s: wind.map(positive_zero),
        })
    }

    /// Distance flown into the gust so far, m.
    #[must_use]
    pub fn gust_distance_m(&self) -> f64 {
        self.gust_distance_m
    }

    /// The evolving part of the field, to save as FMU state (the parameters and gust are not in
    /// it).
    #[must_use]
    pub fn to_parts(&self) -> FieldParts {
        FieldParts {
            state: self.state,
            gust_distance_m: self.gust_distance_m,
            noise: self.noise.to_parts(),
            elapsed_s: self.elapsed_s,
        }
    }

    /// The field from saved parts and the parameters, gust and ramp-in time it was saved with:
    /// continues exactly where [`Field::to_parts`] left off.
    ///
    /// # Errors
    /// A negative or non-finite `ramp_s`.
    pub fn from_parts(
        params: DrydenParameters,
        gust: Gust,
        ramp_s: f64,
        parts: &FieldParts,
    ) -> Result<Self, TurbulenceError> {
        Self {
            transitions: Transitions::new(&params, 0.0),
            params,
            gust,
            state: parts.state,
            gust_distance_m: parts.gust_distance_m,
            noise: Noise::from_parts(&parts.noise),
            ramp_s: 0.0,
            elapsed_s: parts.elapsed_s,
        }
        .ramped_in(ramp_s)
    }
}
