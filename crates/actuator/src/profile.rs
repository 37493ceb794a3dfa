//! The radius command profile R(t) = R0 + (R1 - R0) f(s), s = clamp((t - t0) / T, 0, 1).

use crate::error::{finite, positive, ActuatorError};
use std::f64::consts::PI;

/// Communication points are sums of step sizes and drift by ulps from the nominal times (ecos
/// accumulates `t += h`), so a time within this relative distance of a corner of the profile
/// (t0, t0 + T) is taken as that corner; otherwise masters disagree on which side of a corner
/// they are (a linear ramp's rate jumps there, a step profile's radius jumps). Same relative
/// tolerance as the FMI layer's communication-point check.
const CORNER_REL_TOL: f64 = 1e-9;

/// Ramp shape f(s).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Shape {
    /// f = s: constant rate (R1 - R0) / T.
    Linear,
    /// f = (1 - cos(pi s)) / 2: zero rate at both ends (C1 blend), peak rate pi/2 times the mean.
    Smooth,
}

impl TryFrom<i32> for Shape {
    type Error = ActuatorError;
    /// The FMU's Integer encoding: 1 = linear, 2 = smooth.
    fn try_from(code: i32) -> Result<Self, ActuatorError> {
        match code {
            1 => Ok(Shape::Linear),
            2 => Ok(Shape::Smooth),
            other => Err(ActuatorError::UnknownShape(other)),
        }
    }
}

impl From<Shape> for i32 {
    fn from(shape: Shape) -> i32 {
        match shape {
            Shape::Linear => 1,
            Shape::Smooth => 2,
        }
    }
}

/// A validated radius command profile.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Profile {
    initial_radius_m: f64,
    target_radius_m: f64,
    start_time_s: f64,
    duration_s: f64,
    shape: Shape,
}

impl Profile {
    /// # Errors
    /// Non-finite values, non-positive radii, a negative duration.
    pub fn new(
        initial_radius_m: f64,
        target_radius_m: f64,
        start_time_s: f64,
        duration_s: f64,
        shape: Shape,
    ) -> Result<Self, ActuatorError> {
        positive("profile.initialRadius", initial_radius_m)?;
        positive("profile.targetRadius", target_radius_m)?;
        finite("profile.startTime", start_time_s)?;
        if finite("profile.duration", duration_s)? < 0.0 {
            return Err(ActuatorError::NegativeDuration(duration_s));
        }
        Ok(Self {
            initial_radius_m,
            target_radius_m,
            start_time_s,
            duration_s,
            shape,
        })
    }

    /// The ramp shape f(s) of the profile.
    #[must_use]
    pub fn shape(&self) -> Shape {
        self.shape
    }

    /// `t_s`, or the corner (t0 + T, else t0) it is within round-off of.
    fn snap(&self, t_s: f64) -> f64 {
        let tol = CORNER_REL_TOL * t_s.abs().max(1.0);
        let end_s = self.start_time_s + self.duration_s;
        if (t_s - end_s).abs() <= tol {
            end_s
        } else if (t_s - self.start_time_s).abs() <= tol {
            self.start_time_s
        } else {
            t_s
        }
    }

    /// Normalised progress s in [0, 1]; a zero duration is a step at t0 (s = 1 from t0 on).
    fn progress(&self, t_s: f64) -> f64 {
        let t_s = self.snap(t_s);
        if self.duration_s == 0.0 {
            return if t_s >= self.start_time_s { 1.0 } else { 0.0 };
        }
        ((t_s - self.start_time_s) / self.duration_s).clamp(0.0, 1.0)
    }

    /// Commanded radius R(t).
    #[must_use]
    pub fn radius_m(&self, t_s: f64) -> f64 {
        let s = self.progress(t_s);
        let f = match self.shape {
            Shape::Linear => s,
            Shape::Smooth => 0.5 * (1.0 - (PI * s).cos()),
        };
        // Written so that s = 1 gives R1 exactly (R0 + (R1 - R0) may differ from R1 by an ulp).
        if s >= 1.0 {
            self.target_radius_m
        } else {
            self.initial_radius_m + (self.target_radius_m - self.initial_radius_m) * f
        }
    }

    /// Commanded rate dR/dt, the derivative from the right (the direction a step goes). Zero
    /// outside the ramp and for a step profile (whose infinite rate the actuator limits).
    #[must_use]
    pub fn rate_m_per_s(&self, t_s: f64) -> f64 {
        let elapsed = self.snap(t_s) - self.start_time_s;
        if self.duration_s == 0.0 || elapsed < 0.0 || elapsed >= self.duration_s {
            return 0.0;
        }
        let mean = (self.target_radius_m - self.initial_radius_m) / self.duration_s;
        let rate = match self.shape {
            Shape::Linear => mean,
            Shape::Smooth => mean * 0.5 * PI * (PI * elapsed / self.duration_s).sin(),
        };
        // + 0.0 turns the -0.0 of sin(0) into 0.0.
        rate + 0.0
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const FT: f64 = 0.3048;

    fn retract(shape: Shape) -> Profile {
        Profile::new(26.8 * FT, 22.8 * FT, 30.0, 60.0, shape).unwrap()
    }

    #[test]
    fn linear_values_at_known_points() {
        let p = retract(Shape::Linear);
        // Closed form: R0 before t0, R1 after t0 + T, midpoint at t0 + T/2.
        assert_eq!(p.radius_m(0.0), 26.8 * FT);
        assert_eq!(p.radius_m(30.0), 26.8 * FT);
        assert_eq!(p.radius_m(90.0), 22.8 * FT);
        assert_eq!(p.radius_m(500.0), 22.8 * FT);
        // 1e-12 m: a few ulps of the arithmetic (R ~ 8 m, ulp ~ 1.8e-15 m).
        assert!((p.radius_m(60.0) - 24.8 * FT).abs() < 1e-12);
        assert!((p.radius_m(45.0) - 25.8 * FT).abs() < 1e-12);
        assert!((p.rate_m_per_s(50.0) - (-4.0 * FT / 60.0)).abs() < 1e-15);
        assert_eq!(p.rate_m_per_s(29.9), 0.0);
        assert_eq!(p.rate_m_per_s(90.0), 0.0);
    }

    #[test]
    fn smooth_values_and_peak_rate() {
        let p = retract(Shape::Smooth);
        assert_eq!(p.radius_m(30.0), 26.8 * FT);
        assert_eq!(p.radius_m(90.0), 22.8 * FT);
        // s = 1/2: f = 1/2; s = 1/3: f = (1 - cos(pi/3))/2 = 1/4.
        assert!((p.radius_m(60.0) - 24.8 * FT).abs() < 1e-12);
        assert!((p.radius_m(50.0) - (26.8 - 1.0) * FT).abs() < 1e-12);
        // Peak rate pi/2 times the mean rate, at mid-ramp; zero rate at both ends (C1).
        let mean = -4.0 * FT / 60.0;
        assert!((p.rate_m_per_s(60.0) - PI / 2.0 * mean).abs() < 1e-15);
        assert!(p.rate_m_per_s(30.0).abs() < 1e-15);
        assert!(p.rate_m_per_s(90.0 - 1e-9).abs() < 1e-10);
    }

    #[test]
    fn rate_is_the_derivative_of_the_radius() {
        // Central difference of R(t) against the analytic rate; h = 1e-4 s gives a truncation
        // error ~ R''' h^2 / 6 ~ 1e-12 m/s, round-off ~ 1e-15 m / 1e-4 s = 1e-11 m/s.
        for shape in [Shape::Linear, Shape::Smooth] {
            let p = retract(shape);
            for t in [31.0, 45.0, 60.0, 77.7, 89.0] {
                let h = 1e-4;
                let fd = (p.radius_m(t + h) - p.radius_m(t - h)) / (2.0 * h);
                assert!((fd - p.rate_m_per_s(t)).abs() < 1e-9, "{shape:?} t={t}");
            }
        }
    }

    #[test]
    fn times_within_round_off_of_a_corner_are_the_corner() {
        // 1200 additions of 0.05 s land within ~1e-13 s of 60 s, on either side.
        let p = Profile::new(8.0, 9.0, 30.0, 30.0, Shape::Linear).unwrap();
        let slope = 1.0 / 30.0;
        assert_eq!(p.rate_m_per_s(60.0 - 1e-13), 0.0);
        assert_eq!(p.rate_m_per_s(60.0 + 1e-13), 0.0);
        assert_eq!(p.rate_m_per_s(30.0 - 1e-13), slope);
        assert_eq!(p.radius_m(60.0 - 1e-13), 9.0);
        // Well away from a corner nothing is snapped: 1e-6 s before the end the ramp still runs.
        assert_eq!(p.rate_m_per_s(60.0 - 1e-6), slope);
        assert!((p.radius_m(60.0 - 1e-6) - (9.0 - slope * 1e-6)).abs() < 1e-12);
        let step = Profile::new(8.0, 7.0, 10.0, 0.0, Shape::Linear).unwrap();
        assert_eq!(step.radius_m(10.0 - 1e-14), 7.0);
        // No negative zero in the output.
        let smooth = Profile::new(8.0, 7.0, 10.0, 5.0, Shape::Smooth).unwrap();
        assert!(smooth.rate_m_per_s(10.0).is_sign_positive());
    }

    #[test]
    fn zero_duration_is_a_step() {
        let p = Profile::new(8.0, 7.0, 10.0, 0.0, Shape::Smooth).unwrap();
        assert_eq!(p.radius_m(9.999), 8.0);
        assert_eq!(p.radius_m(10.0), 7.0);
        assert_eq!(p.rate_m_per_s(10.0), 0.0);
    }

    #[test]
    fn refuses_bad_parameters() {
        assert!(matches!(
            Profile::new(f64::NAN, 7.0, 0.0, 1.0, Shape::Linear),
            Err(ActuatorError::NonFinite { .. })
        ));
        assert!(matches!(
            Profile::new(8.0, 7.0, f64::INFINITY, 1.0, Shape::Linear),
            Err(ActuatorError::NonFinite { .. })
        ));
        assert!(matches!(
            Profile::new(8.0, -7.0, 0.0, 1.0, Shape::Linear),
            Err(ActuatorError::NotPositive { .. })
        ));
        assert_eq!(
            Profile::new(8.0, 7.0, 0.0, -1.0, Shape::Linear),
            Err(ActuatorError::NegativeDuration(-1.0))
        );
        assert_eq!(Shape::try_from(3), Err(ActuatorError::UnknownShape(3)));
        assert_eq!(Shape::try_from(1), Ok(Shape::Linear));
        assert_eq!(i32::from(Shape::Smooth), 2);
    }
}
