//! One communication step: fixed RK4 sub-steps of the library's vehicle (a partial last one), the
//! radius ramped linearly across the step, and the checks that end a step with fmi2Discard.
//!
//! Radius rate: a master gives the radius only at communication points, so the rotor sees the
//! radius moving linearly from its value at the previous point to the new one, at the constant rate
//! `(R_new - R_prev) / h` (both clamped to the span range first). Each sub-step uses the radius at
//! its midpoint, which keeps the ramp second-order accurate inside the step.

use crate::initial::TrimInfo;
use crate::outputs::Published;
use crate::plant::Plant;
use crate::settings::InputValues;
use uh60::vehicle::{
    AccelEstimate, Controls, Environment, Evaluation, RotorModel, Vehicle, VehicleState,
};

/// Rotor speed below this fraction of nominal is a collapse (no recovery in the model's range).
pub const ROTOR_SPEED_COLLAPSE_RATIO: f64 = 0.5;
/// Rotor speed above this fraction of nominal is a runaway overspeed.
pub const ROTOR_SPEED_OVERSPEED_RATIO: f64 = 1.5;
/// Pitch attitude limit: the Euler 3-2-1 kinematics are singular at 90 deg.
pub const MAX_PITCH_ATTITUDE_RAD: f64 = 85.0 * std::f64::consts::PI / 180.0;

/// The running vehicle between communication points.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Running {
    pub state: VehicleState,
    pub acc: AccelEstimate,
    /// Clamped radius at the current communication point, m.
    pub radius_m: f64,
    /// Whether the radius input was clamped at the last communication point.
    pub clamped: bool,
    pub published: Published,
}

/// How a communication step ended.
#[derive(Debug, Clone, PartialEq)]
pub enum StepEnd {
    Complete {
        clamp_began: bool,
        clamp_ended: bool,
    },
    /// Stopped after `elapsed_s`; the state is the one at that time.
    Discard { elapsed_s: f64, reason: String },
}

/// Number of sub-steps for a communication step `h` with nominal sub-step `dt`: full sub-steps
/// and one partial last one; a step within round-off of a multiple of `dt` takes no sliver.
#[must_use]
pub fn sub_step_count(h: f64, dt: f64) -> usize {
    let n = (h / dt - 1e-9).ceil();
    if n < 1.0 {
        1
    } else {
        n as usize
    }
}

/// Why a state is beyond what the model represents, if it is.
#[must_use]
pub fn out_of_bounds<R: Plant>(vehicle: &Vehicle<R>, x: &VehicleState) -> Option<String> {
    if let Some(i) = x.to_vec().iter().position(|v| !v.is_finite()) {
        return Some(format!("state {} is not finite", VehicleState::NAMES[i]));
    }
    let layout = vehicle.rotor_layout();
    let omega = x.engine.omega_rad_per_s;
    let nominal = layout.omega_nominal_rad_per_s;
    if omega < ROTOR_SPEED_COLLAPSE_RATIO * nominal {
        return Some(format!(
            "rotor speed collapsed to {omega:.3} rad/s ({:.0} % of nominal)",
            100.0 * omega / nominal
        ));
    }
    if omega > ROTOR_SPEED_OVERSPEED_RATIO * nominal {
        return Some(format!(
            "rotor overspeed {omega:.3} rad/s ({:.0} % of nominal)",
            100.0 * omega / nominal
        ));
    }
    let (down, up) = vehicle.main_rotor().hard_flap_limits_rad();
    if let Some(k) = x.rotor.beta.iter().position(|b| *b < down || *b > up) {
        return Some(format!(
            "blade {} hit its flap stop hard: beta = {:.2} deg (limits {:.2} to {:.2} deg)",
            k + 1,
            x.rotor.beta[k].to_degrees(),
            down.to_degrees(),
            up.to_degrees()
        ));
    }
    if x.body.theta.abs() > MAX_PITCH_ATTITUDE_RAD {
        return Some(format!(
            "pitch attitude {:.1} deg beyond the Euler-angle range",
            x.body.theta.to_degrees()
        ));
    }
    None
}

impl Running {
    /// Starts at `state` with the steady acceleration estimate, publishing the outputs there.
    #[must_use]
    pub fn start<R: RotorModel>(
        vehicle: &Vehicle<R>,
        env: &Environment,
        state: VehicleState,
        inputs: &InputValues,
        trim: &TrimInfo,
    ) -> Self {
        let (radius_m, _, clamped) = vehicle.clamp_radius(inputs.radius_m, 0.0);
        let acc = AccelEstimate::steady(&state.body);
        let (_, out) = vehicle.derivatives(&state, &inputs.controls(radius_m, 0.0), env, &acc);
        let mut published = Published::default();
        published.fill(&state, &out, trim);
        published.radius_clamped = clamped;
        Self {
            state,
            acc,
            radius_m,
            clamped,
            published,
        }
    }

    /// Advances by `h` seconds with sub-step `dt`. On a discard the state, the radius and the
    /// outputs are those at the end of the last good sub-step.
    pub fn step<R: Plant>(
        &mut self,
        vehicle: &Vehicle<R>,
        env: &Environment,
        inputs: &InputValues,
        trim: &TrimInfo,
        h: f64,
        dt: f64,
    ) -> StepEnd {
        let (radius_end_m, _, clamped) = vehicle.clamp_radius(inputs.radius_m, 0.0);
        let radius_start_m = self.radius_m;
        let rate = (radius_end_m - radius_start_m) / h;
        let n = sub_step_count(h, dt);
        let mut elapsed = 0.0;
        // The end evaluation of a sub-step is the next sub-step's first stage when the controls are
        // the same (the radius is not moving): 4 evaluations instead of 5.
        let mut last: Option<(Controls, Evaluation)> = None;
        for k in 0..n {
            let dt_k = if k + 1 == n { h - elapsed } else { dt };
            let controls = inputs.controls(radius_start_m + rate * (elapsed + 0.5 * dt_k), rate);
            let (x0, acc0) = (self.state, self.acc);
            let first = match last {
                Some((c, e)) if c == controls => e,
                _ => vehicle.evaluate(&self.state, &controls, env, &mut self.acc),
            };
            let end =
                vehicle.step_from(&mut self.state, &first, &controls, env, &mut self.acc, dt_k);
            last = Some((controls, end));
            let out = end.outputs;
            if let Some(reason) = out_of_bounds(vehicle, &self.state) {
                self.state = x0;
                self.acc = acc0;
                self.radius_m = radius_start_m + rate * elapsed;
                return StepEnd::Discard {
                    elapsed_s: elapsed,
                    reason,
                };
            }
            elapsed += dt_k;
            // Published after every good sub-step, so a discard reports the state it keeps. The
            // library evaluates the end-of-sub-step outputs at the sub-step's (midpoint) radius;
            // the published radius is the one at the end of the sub-step.
            self.published.fill(&self.state, &out, trim);
            self.published
                .set_radius(radius_start_m + rate * elapsed, rate);
            self.published.radius_clamped = clamped;
        }
        self.radius_m = radius_end_m;
        self.published.set_radius(radius_end_m, rate);
        let began = clamped && !self.clamped;
        let ended = !clamped && self.clamped;
        self.clamped = clamped;
        StepEnd::Complete {
            clamp_began: began,
            clamp_ended: ended,
        }
    }
}
