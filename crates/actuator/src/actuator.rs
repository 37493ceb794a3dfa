//! The actuator: follows a radius command with a rate limit and position limits.

use crate::error::{finite, positive, ActuatorError};

/// Rate and position limits of the mechanism.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Limits {
    rate_m_per_s: f64,
    min_radius_m: f64,
    max_radius_m: f64,
}

impl Limits {
    /// # Errors
    /// Non-finite or non-positive values, min above max.
    pub fn new(
        rate_m_per_s: f64,
        min_radius_m: f64,
        max_radius_m: f64,
    ) -> Result<Self, ActuatorError> {
        positive("limits.rate", rate_m_per_s)?;
        positive("limits.minRadius", min_radius_m)?;
        positive("limits.maxRadius", max_radius_m)?;
        if min_radius_m > max_radius_m {
            return Err(ActuatorError::InvertedLimits {
                min_m: min_radius_m,
                max_m: max_radius_m,
            });
        }
        Ok(Self {
            rate_m_per_s,
            min_radius_m,
            max_radius_m,
        })
    }

    /// The rate limit of the radius, m/s (positive).
    #[must_use]
    pub fn rate_m_per_s(&self) -> f64 {
        self.rate_m_per_s
    }

    /// The command inside the position limits, and whether it had to be clamped.
    #[must_use]
    pub fn clamp(&self, command_m: f64) -> (f64, bool) {
        let r = command_m.clamp(self.min_radius_m, self.max_radius_m);
        (r, r != command_m)
    }
}

/// What changed in a step, for the caller to log (the actuator itself never logs).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct StepReport {
    /// The command went outside the position limits (first step of such an episode only).
    pub clamp_began: bool,
    /// The rate limit became active in this step.
    pub rate_limit_began: bool,
    /// The rate limit stopped being active in this step.
    pub rate_limit_ended: bool,
}

/// The actuator's state.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Actuator {
    radius_m: f64,
    rate_m_per_s: f64,
    command_m: f64,
    /// The command is currently outside the position limits (one warning per episode).
    clamping: bool,
    /// The rate limit was active in the last step.
    rate_limited: bool,
}

impl Actuator {
    /// An actuator at rest on the (clamped) initial command, moving at the (limited) command rate.
    ///
    /// # Errors
    /// A non-finite command or command rate.
    pub fn new(
        command_m: f64,
        command_rate_m_per_s: f64,
        limits: &Limits,
    ) -> Result<(Self, StepReport), ActuatorError> {
        finite("radius command", command_m)?;
        finite("radius command rate", command_rate_m_per_s)?;
        let (radius_m, clamped) = limits.clamp(command_m);
        let rate = if clamped {
            0.0
        } else {
            command_rate_m_per_s.clamp(-limits.rate_m_per_s, limits.rate_m_per_s)
        };
        let actuator = Self {
            radius_m,
            rate_m_per_s: rate,
            command_m,
            clamping: clamped,
            rate_limited: false,
        };
        let report = StepReport {
            clamp_began: clamped,
            ..StepReport::default()
        };
        Ok((actuator, report))
    }

    /// Actual radius.
    #[must_use]
    pub fn radius_m(&self) -> f64 {
        self.radius_m
    }

    /// Rate of the actual radius at the end of the last step: the command rate while tracking,
    /// +-limits.rate while rate-limited, 0 at a position limit.
    #[must_use]
    pub fn rate_m_per_s(&self) -> f64 {
        self.rate_m_per_s
    }

    /// The command (before the limits) at the end of the last step.
    #[must_use]
    pub fn command_m(&self) -> f64 {
        self.command_m
    }

    /// The rate limit was active in the last step.
    #[must_use]
    pub fn is_rate_limited(&self) -> bool {
        self.rate_limited
    }

    /// Advance by `h_s` to the command `command_m` (the command's value at the step's end time)
    /// whose rate there is `command_rate_m_per_s`. The radius moves to the clamped command
    /// if it is within `limits.rate * h_s`, otherwise by exactly that much towards it.
    /// On error the state is untouched.
    ///
    /// # Errors
    /// Non-finite command or rate, a step size that is not positive and finite.
    pub fn step(
        &mut self,
        command_m: f64,
        command_rate_m_per_s: f64,
        h_s: f64,
        limits: &Limits,
    ) -> Result<StepReport, ActuatorError> {
        finite("radius command", command_m)?;
        finite("radius command rate", command_rate_m_per_s)?;
        if !(h_s.is_finite() && h_s > 0.0) {
            return Err(ActuatorError::BadStep(h_s));
        }
        let (target_m, clamped) = limits.clamp(command_m);
        let max_change_m = limits.rate_m_per_s * h_s;
        let delta_m = target_m - self.radius_m;
        let limited = delta_m.abs() > max_change_m;
        if limited {
            self.radius_m += max_change_m.copysign(delta_m);
            self.rate_m_per_s = limits.rate_m_per_s.copysign(delta_m);
        } else {
            // Exact: the clamped command itself, no accumulated increments.
            self.radius_m = target_m;
            self.rate_m_per_s = if clamped {
                0.0
            } else {
                command_rate_m_per_s.clamp(-limits.rate_m_per_s, limits.rate_m_per_s)
            };
        }
        let report = StepReport {
            clamp_began: clamped && !self.clamping,
            rate_limit_began: limited && !self.rate_limited,
            rate_limit_ended: !limited && self.rate_limited,
        };
        self.command_m = command_m;
        self.clamping = clamped;
        self.rate_limited = limited;
        Ok(report)
    }

    /// The state as plain numbers (for FMU state serialisation): radius, rate, command,
    /// clamping, rate-limited.
    #[must_use]
    pub fn to_parts(&self) -> (f64, f64, f64, bool, bool) {
        (
            self.radius_m,
            self.rate_m_per_s,
            self.command_m,
            self.clamping,
            self.rate_limited,
        )
    }

    /// Rebuilds a state from [`Self::to_parts`].
    ///
    /// # Errors
    /// Non-finite numbers.
    pub fn from_parts(
        radius_m: f64,
        rate_m_per_s: f64,
        command_m: f64,
        clamping: bool,
        rate_limited: bool,
    ) -> Result<Self, ActuatorError> {
        Ok(Self {
            radius_m: finite("radius", radius_m)?,
            rate_m_per_s: finite("radius rate", rate_m_per_s)?,
            command_m: finite("radius command", command_m)?,
            clamping,
            rate_limited,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::profile::{Profile, Shape};

    const FT: f64 = 0.3048;

    fn limits() -> Limits {
        Limits::new(0.1, 22.8 * FT, 31.5 * FT).unwrap()
    }

    /// Steps the actuator along a profile with a fixed step from 0 to `t_end`.
    fn run(p: &Profile, l: &Limits, h: f64, n: usize) -> Vec<(f64, Actuator)> {
        let (mut a, _) = Actuator::new(p.radius_m(0.0), p.rate_m_per_s(0.0), l).unwrap();
        let mut out = Vec::with_capacity(n);
        for k in 1..=n {
            #[allow(clippy::cast_precision_loss)]
            let t = k as f64 * h;
            a.step(p.radius_m(t), p.rate_m_per_s(t), h, l).unwrap();
            out.push((t, a));
        }
        out
    }

    #[test]
    fn follows_a_slow_profile_exactly() {
        // Smooth retract 26.8 -> 22.8 ft over 60 s: peak rate pi/2 * 4 ft / 60 s = 0.032 m/s,
        // below the 0.1 m/s limit, so the output must be the analytic profile bit for bit.
        let p = Profile::new(26.8 * FT, 22.8 * FT, 30.0, 60.0, Shape::Smooth).unwrap();
        let l = limits();
        for (t, a) in run(&p, &l, 0.01, 12_000) {
            assert_eq!(a.radius_m(), p.radius_m(t), "t = {t}");
            assert_eq!(a.rate_m_per_s(), p.rate_m_per_s(t));
            assert!(!a.is_rate_limited());
        }
    }

    #[test]
    fn rate_limits_a_step_command() {
        // Step 26.8 -> 22.8 ft at t = 1 s: the radius falls at exactly 0.1 m/s, so it needs
        // 4 ft * 0.3048 / 0.1 = 12.192 s; with h = 0.5 s that is 24 full steps and a partial one.
        let p = Profile::new(26.8 * FT, 22.8 * FT, 1.0, 0.0, Shape::Linear).unwrap();
        let l = limits();
        let trace = run(&p, &l, 0.5, 40);
        let (mut began, mut ended) = (0, 0);
        let (mut a, _) = Actuator::new(p.radius_m(0.0), 0.0, &l).unwrap();
        for k in 1..=40 {
            let t = f64::from(k) * 0.5;
            let r = a.step(p.radius_m(t), p.rate_m_per_s(t), 0.5, &l).unwrap();
            began += usize::from(r.rate_limit_began);
            ended += usize::from(r.rate_limit_ended);
        }
        assert_eq!((began, ended), (1, 1));
        // The command is evaluated at each step's end time, so the step (0.5, 1.0] already sees
        // the new command: at t = 1 + 0.5 k the radius is R0 - 0.05 (k + 1) while k + 1 <= 24
        // (24 * 0.05 = 1.2 m < 1.2192 m). 1e-12 m: at most 24 additions of 0.05 m.
        for (t, a) in &trace {
            let k = ((t - 1.0) / 0.5).round();
            if (0.0..=23.0).contains(&k) {
                let expected = 26.8 * FT - 0.05 * (k + 1.0);
                assert!((a.radius_m() - expected).abs() < 1e-12, "t = {t}");
                assert_eq!(a.rate_m_per_s(), -0.1);
            }
        }
        // After 12.192 s of travel it sits on the target exactly, rate 0.
        let (_, last) = trace.last().unwrap();
        assert_eq!(last.radius_m(), 22.8 * FT);
        assert_eq!(last.rate_m_per_s(), 0.0);
    }

    #[test]
    fn clamps_commands_outside_the_position_limits() {
        let l = limits();
        let (mut a, r0) = Actuator::new(8.0, 0.0, &l).unwrap();
        assert!(!r0.clamp_began);
        // 40 ft is above the 31.5 ft limit: after enough time the radius rests on the limit.
        let mut warnings = 0;
        for _ in 0..100 {
            warnings += usize::from(a.step(40.0 * FT, 0.0, 0.5, &l).unwrap().clamp_began);
        }
        assert_eq!(a.radius_m(), 31.5 * FT);
        assert_eq!(a.rate_m_per_s(), 0.0);
        assert_eq!(warnings, 1, "one warning per episode");
        // Back inside, then out again: a second episode, a second warning.
        a.step(9.0, 0.0, 100.0, &l).unwrap();
        assert_eq!(a.radius_m(), 9.0);
        assert!(a.step(1.0, 0.0, 1.0, &l).unwrap().clamp_began);
        // Initial command outside the limits starts clamped.
        let (b, r) = Actuator::new(5.0, 0.0, &l).unwrap();
        assert!(r.clamp_began);
        assert_eq!(b.radius_m(), 22.8 * FT);
    }

    #[test]
    fn refuses_bad_input_and_keeps_state() {
        let l = limits();
        let (mut a, _) = Actuator::new(8.0, 0.0, &l).unwrap();
        let before = a;
        assert!(a.step(f64::NAN, 0.0, 0.1, &l).is_err());
        assert!(a.step(8.1, f64::INFINITY, 0.1, &l).is_err());
        assert_eq!(a.step(8.1, 0.0, 0.0, &l), Err(ActuatorError::BadStep(0.0)));
        assert!(a.step(8.1, 0.0, -1.0, &l).is_err());
        assert_eq!(a, before);
        assert!(Actuator::new(f64::NAN, 0.0, &l).is_err());
    }

    #[test]
    fn limits_are_validated() {
        assert!(Limits::new(0.0, 7.0, 9.0).is_err());
        assert!(Limits::new(f64::NAN, 7.0, 9.0).is_err());
        assert_eq!(
            Limits::new(0.1, 9.0, 7.0),
            Err(ActuatorError::InvertedLimits {
                min_m: 9.0,
                max_m: 7.0
            })
        );
    }

    #[test]
    fn parts_round_trip() {
        let l = limits();
        let (mut a, _) = Actuator::new(8.0, 0.0, &l).unwrap();
        a.step(7.0, 0.0, 1.0, &l).unwrap();
        let (r, v, c, k, q) = a.to_parts();
        assert_eq!(Actuator::from_parts(r, v, c, k, q).unwrap(), a);
    }
}
