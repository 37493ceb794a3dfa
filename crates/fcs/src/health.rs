//! The controller's health: whether it is still flying the aircraft as designed, and if not why.
//!
//! Three conditions, checked every step in this order of precedence (the first that holds is
//! reported): a condition outside what the inversion model covers (the schedule's grid, or a fixed
//! model's own airspeed, beyond a margin), a stick or the throttle held at its limit for longer
//! than a time, a tracking error beyond its bound (attitude, vertical speed, yaw rate, ground
//! speed). The monitor only reports: the law does not change when the health does.

use crate::controller::Output;
use crate::schedule::Coverage;
use crate::FcsError;
use controls::Sticks;
use serde::{Deserialize, Serialize};

/// Bounds of the health checks (SI).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct HealthLimits {
    /// A stick (or the throttle) at its limit for longer than this (s).
    pub saturation_time_s: f64,
    /// |phi error| or |theta error| beyond this (rad).
    pub attitude_error_rad: f64,
    /// |V_Z error| beyond this (m/s).
    pub vertical_speed_error_m_per_s: f64,
    /// |r error| beyond this (rad/s).
    pub yaw_rate_error_rad_per_s: f64,
    /// |V_X error| or |V_Y error| beyond this (m/s; outer loop on).
    pub ground_speed_error_m_per_s: f64,
    /// Measured airspeed this far outside the model's coverage (m/s).
    pub airspeed_margin_m_per_s: f64,
    /// Measured radius this far outside the model's coverage (m).
    pub radius_margin_m: f64,
}

impl Default for HealthLimits {
    /// Bounds well beyond what a healthy flight shows (the study's morphs: attitude errors below
    /// 1 deg, vertical speed errors below 0.5 m/s), tight enough to name a departure early:
    /// 3 s of saturation, 10 deg, 5 m/s (about 1000 ft/min), 10 deg/s, 10 kt, 10 kt, 0.1 ft.
    fn default() -> Self {
        Self {
            saturation_time_s: 3.0,
            attitude_error_rad: 10f64.to_radians(),
            vertical_speed_error_m_per_s: 5.0,
            yaw_rate_error_rad_per_s: 10f64.to_radians(),
            ground_speed_error_m_per_s: 10.0 * 1852.0 / 3600.0,
            airspeed_margin_m_per_s: 10.0 * 1852.0 / 3600.0,
            radius_margin_m: 0.1 * 0.3048,
        }
    }
}

impl HealthLimits {
    /// Checks that every bound is positive and finite.
    ///
    /// # Errors
    /// [`FcsError::Parameter`] naming the first bound (by its FMU parameter name) that is not.
    pub fn validate(&self) -> Result<(), FcsError> {
        for (name, v) in [
            ("health.saturationTime", self.saturation_time_s),
            ("health.attitudeError", self.attitude_error_rad),
            (
                "health.verticalSpeedError",
                self.vertical_speed_error_m_per_s,
            ),
            ("health.yawRateError", self.yaw_rate_error_rad_per_s),
            ("health.groundSpeedError", self.ground_speed_error_m_per_s),
            ("health.airspeedMargin", self.airspeed_margin_m_per_s),
            ("health.radiusMargin", self.radius_margin_m),
        ] {
            if !(v.is_finite() && v > 0.0) {
                return Err(FcsError::Parameter {
                    name,
                    value: v,
                    reason: "must be positive and finite",
                });
            }
        }
        Ok(())
    }
}

/// What the health output says (the FMU's Integer `health.code`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum HealthCode {
    /// 0: healthy.
    #[default]
    Ok = 0,
    /// 1: a stick or the throttle held at its limit beyond [`HealthLimits::saturation_time_s`].
    StickSaturation = 1,
    /// 2: a tracking error (attitude, vertical speed, yaw rate, or ground speed with the outer
    /// loop on) beyond its bound.
    TrackingError = 2,
    /// 3: the measured airspeed or radius outside what the inversion model covers, beyond its
    /// margin.
    OutsideModel = 3,
}

/// The sticks' names as the controller publishes them (its output variables).
pub const STICK_NAMES: Sticks<&str> = Sticks::new(
    "stick.lateral",
    "stick.longitudinal",
    "stick.collective",
    "pedal",
    "throttle",
);

/// The health checks' memory: how long each stick has been at its limit.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct HealthMonitor {
    /// Time each stick (and the throttle) has been at its limit without a break, s (0 when not
    /// at a limit).
    pub saturated_for_s: Sticks,
    /// The code of the last update.
    pub code: HealthCode,
}

/// One step's verdict.
#[derive(Debug, Clone, PartialEq)]
pub struct HealthReport {
    /// The verdict of this step (the first condition that holds, in the module's order).
    pub code: HealthCode,
    /// Why, in one line (empty when healthy).
    pub reason: String,
    /// The code changed at this step.
    pub changed: bool,
}

fn beyond(value: f64, bound: f64) -> bool {
    value.abs() > bound
}

impl HealthMonitor {
    /// Updates with the step's output (held over `h_s`) and the model coverage of the measured
    /// condition.
    pub fn update(
        &mut self,
        limits: &HealthLimits,
        output: &Output,
        coverage: &Coverage,
        outer_loop: bool,
        h_s: f64,
    ) -> HealthReport {
        self.saturated_for_s =
            self.saturated_for_s
                .zip(output.saturated)
                .map(|(t, sat)| if sat { t + h_s } else { 0.0 });
        let (code, reason) = self.verdict(limits, output, coverage, outer_loop);
        let changed = code != self.code;
        self.code = code;
        HealthReport {
            code,
            reason,
            changed,
        }
    }

    fn verdict(
        &self,
        limits: &HealthLimits,
        output: &Output,
        coverage: &Coverage,
        outer_loop: bool,
    ) -> (HealthCode, String) {
        if coverage.airspeed_outside_m_per_s() > limits.airspeed_margin_m_per_s {
            let (lo, hi) = coverage.airspeed_range_m_per_s;
            return (
                HealthCode::OutsideModel,
                format!(
                    "airspeed {:.1} kt outside the inversion model's {:.1}-{:.1} kt (margin {:.1} kt)",
                    coverage.airspeed_m_per_s / KT,
                    lo / KT,
                    hi / KT,
                    limits.airspeed_margin_m_per_s / KT
                ),
            );
        }
        if coverage.radius_outside_m() > limits.radius_margin_m {
            let (lo, hi) = coverage.radius_range_m;
            return (
                HealthCode::OutsideModel,
                format!(
                    "rotor radius {:.2} ft outside the inversion model's {:.2}-{:.2} ft",
                    coverage.radius_m / FT,
                    lo / FT,
                    hi / FT
                ),
            );
        }
        if let Some((stick, t)) = self
            .saturated_for_s
            .iter()
            .find(|&(_, t)| t > limits.saturation_time_s)
        {
            return (
                HealthCode::StickSaturation,
                format!(
                    "{} held at its limit for {t:.2} s (unlimited {:.1} %)",
                    STICK_NAMES[stick], output.signals.unlimited_pct[stick]
                ),
            );
        }
        let e = &output.signals.error;
        let gs = &output.signals.ground_speed_error;
        let checks = [
            (
                "roll attitude",
                e.roll,
                limits.attitude_error_rad,
                1.0f64.to_degrees(),
                "deg",
            ),
            (
                "pitch attitude",
                e.pitch,
                limits.attitude_error_rad,
                1.0f64.to_degrees(),
                "deg",
            ),
            (
                "vertical speed",
                e.heave,
                limits.vertical_speed_error_m_per_s,
                1.0 / FT,
                "ft/s",
            ),
            (
                "yaw rate",
                e.yaw,
                limits.yaw_rate_error_rad_per_s,
                1.0f64.to_degrees(),
                "deg/s",
            ),
        ];
        for (what, err, bound, to_display, unit) in checks {
            if beyond(err, bound) {
                return (
                    HealthCode::TrackingError,
                    format!(
                        "{what} error {:.2} {unit} beyond {:.2} {unit}",
                        err * to_display,
                        bound * to_display
                    ),
                );
            }
        }
        if outer_loop {
            for (what, err) in [("longitudinal", gs[0]), ("lateral", gs[1])] {
                if beyond(err, limits.ground_speed_error_m_per_s) {
                    return (
                        HealthCode::TrackingError,
                        format!(
                            "{what} ground-speed error {:.2} kt beyond {:.2} kt",
                            err / KT,
                            limits.ground_speed_error_m_per_s / KT
                        ),
                    );
                }
            }
        }
        (HealthCode::Ok, String::new())
    }
}

const KT: f64 = 1852.0 / 3600.0;
const FT: f64 = 0.3048;
