//! The control law: one evaluation gives the sticks and the rates of the controller's own states
//! (filters and integrators) from those states and the inputs. The FMU uses [`Controller::step`]
//! (outputs from the inputs at the step's start, then filters advanced exactly and integrators
//! by the error held over the step); analyses can integrate [`Controller::evaluate`] in continuous
//! time together with a plant.
//!
//! Sign conventions: body axes x forward, y right, z down (w positive down); `V_Z` is inertial and
//! positive up (rate of climb). With `V_Z = u sin(theta) - v sin(phi) cos(theta) - w cos(phi)
//! cos(theta)` and the small terms `u' sin(theta)` and the `v` terms dropped (as in the paper),
//! `V_Z' = u theta' cos(theta) - w' cos(theta) cos(phi)`, so the body-axis heave pseudo-command is
//! `nu_w = (-nu_VZ + u theta' cos(theta)) / (cos(theta) cos(phi))`. (The paper's form
//! `(nu_VZ + u theta' cos(theta)) / (...)` is the same law written for `V_Z` positive down.)
//! Attitude rates `phi'`, `theta'` (for the derivative terms and `theta'` above) are the inversion
//! model's prediction `C_i A_r dx`, the same model the inversion uses.
//!
//! Anti-windup is conditional integration: an integrator stops while its contribution to the
//! sticks (through the column of `M^-1` of its axis) would drive a stick already at a limit
//! further out; the outer-loop integrators stop while the lateral or longitudinal stick is at a
//! limit; the governor's integrator stops while the throttle is at a limit and the error pushes out.

use controls::{Axes, Axis, Sticks};
use nalgebra::{Vector2, Vector4};

use crate::compensator::{integrate_once, integrate_twice};
use crate::filters::{FirstOrderFilter, SecondOrderFilter};
use crate::gains::{Gains, HeaveCompensator, Options};
use crate::governor::throttle_pct;
use crate::health::{HealthMonitor, HealthReport};
use std::borrow::Cow;

use crate::inversion::{heading_frame_velocity, idx, InversionModel, OperatingPoint, Vector8};
use crate::outer_loop::attitude_commands;
use crate::schedule::{Coverage, ModelSchedule};
use crate::FcsError;

/// The vehicle's measured states (SI; the FMU's inputs of the same names).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Measurements {
    /// Body-axis velocity u (x forward), m/s (`body.u`).
    pub u_m_per_s: f64,
    /// Body-axis velocity v (y right), m/s.
    pub v_m_per_s: f64,
    /// Body-axis velocity w (z down), m/s.
    pub w_m_per_s: f64,
    /// Roll rate p, rad/s (positive right wing down).
    pub p_rad_per_s: f64,
    /// Pitch rate q, rad/s (positive nose up).
    pub q_rad_per_s: f64,
    /// Yaw rate r, rad/s (positive nose right).
    pub r_rad_per_s: f64,
    /// Roll attitude phi (Euler 3-2-1), rad.
    pub phi_rad: f64,
    /// Pitch attitude theta (Euler 3-2-1), rad.
    pub theta_rad: f64,
    /// Heading psi, rad (from north towards east; any branch: the heading hold wraps the error).
    pub psi_rad: f64,
    /// Ground speed in the heading frame along the heading, m/s.
    pub ground_speed_longitudinal_m_per_s: f64,
    /// Ground speed to the right of the heading, m/s.
    pub ground_speed_lateral_m_per_s: f64,
    /// Vertical ground speed V_Z, m/s (positive up: rate of climb).
    pub ground_speed_vertical_m_per_s: f64,
    /// Altitude, m (positive up; checked for finiteness, not used by the law).
    pub altitude_m: f64,
    /// Main-rotor speed Omega, rad/s (the governor's feedback).
    pub omega_rad_per_s: f64,
    /// Main-rotor radius R_span, m (the morphing feed-forward's input and a scheduling
    /// variable).
    pub radius_m: f64,
    /// True airspeed (the scheduling variable of a scheduled inversion).
    pub airspeed_m_per_s: f64,
}

impl Measurements {
    /// The measurements of a reduced-model plant at total state `x` ([u v w p q r phi theta]),
    /// as the vehicle publishes them: heading-frame ground speeds from the rigid-body kinematics,
    /// heading zero; altitude, rotor speed and radius are not states of that plant and are given.
    #[must_use]
    pub fn of_reduced_state(
        x: &Vector8,
        altitude_m: f64,
        omega_rad_per_s: f64,
        radius_m: f64,
    ) -> Self {
        let (vx, vy, vz) =
            heading_frame_velocity(x[idx::U], x[idx::V], x[idx::W], x[idx::PHI], x[idx::THETA]);
        Measurements {
            u_m_per_s: x[idx::U],
            v_m_per_s: x[idx::V],
            w_m_per_s: x[idx::W],
            p_rad_per_s: x[idx::P],
            q_rad_per_s: x[idx::Q],
            r_rad_per_s: x[idx::R],
            phi_rad: x[idx::PHI],
            theta_rad: x[idx::THETA],
            psi_rad: 0.0,
            ground_speed_longitudinal_m_per_s: vx,
            ground_speed_lateral_m_per_s: vy,
            ground_speed_vertical_m_per_s: vz,
            altitude_m,
            omega_rad_per_s,
            radius_m,
            // No wind in a reduced-model plant: the airspeed is the body speed.
            airspeed_m_per_s: (x[idx::U].powi(2) + x[idx::V].powi(2) + x[idx::W].powi(2)).sqrt(),
        }
    }
}

/// The vehicle's trim state (published by the vehicle), the operating point of a scheduled
/// inversion: increments are taken from the condition actually trimmed (weight, c.g., altitude).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct TrimState {
    /// Body-axis velocity u at trim, m/s (`trim.body.u`).
    pub u_m_per_s: f64,
    /// Body-axis velocity v at trim, m/s.
    pub v_m_per_s: f64,
    /// Body-axis velocity w at trim, m/s (positive down).
    pub w_m_per_s: f64,
    /// Roll rate p at trim, rad/s.
    pub p_rad_per_s: f64,
    /// Pitch rate q at trim, rad/s.
    pub q_rad_per_s: f64,
    /// Yaw rate r at trim, rad/s.
    pub r_rad_per_s: f64,
    /// Roll attitude phi at trim, rad.
    pub phi_rad: f64,
    /// Pitch attitude theta at trim, rad.
    pub theta_rad: f64,
    /// Rotor radius R_span at trim, m.
    pub radius_m: f64,
}

impl TrimState {
    /// The operating point with these states and `sticks` (canonical state order).
    #[must_use]
    pub fn operating_point(&self, sticks: &Sticks) -> OperatingPoint {
        OperatingPoint {
            x_trim: Vector8::from_column_slice(&[
                self.u_m_per_s,
                self.v_m_per_s,
                self.w_m_per_s,
                self.p_rad_per_s,
                self.q_rad_per_s,
                self.r_rad_per_s,
                self.phi_rad,
                self.theta_rad,
            ]),
            radius_trim_m: self.radius_m,
            controls_trim_pct: sticks.flight_vector(),
        }
    }
}

/// Pilot commands, all increments from trim (zero = hold the trim condition).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Commands {
    /// Ground-speed command along the heading, m/s (used when the outer loop is on).
    pub ground_speed_longitudinal_m_per_s: f64,
    /// Ground-speed command to the right of the heading, m/s (outer loop on).
    pub ground_speed_lateral_m_per_s: f64,
    /// Vertical-speed command V_Z, m/s (positive up).
    pub vertical_speed_m_per_s: f64,
    /// Yaw-rate command, rad/s (positive nose right; non-zero releases the heading hold).
    pub yaw_rate_rad_per_s: f64,
    /// Roll-attitude command, rad (used when the outer loop is off).
    pub phi_rad: f64,
    /// Pitch-attitude command, rad (positive nose up; used when the outer loop is off).
    pub theta_rad: f64,
}

/// Everything the law reads at one instant.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Inputs {
    /// The vehicle's measured states.
    pub measurements: Measurements,
    /// Trim sticks published by the vehicle (%).
    pub trim: Sticks,
    /// Used by a scheduled inversion only (a fixed model carries its own operating point).
    pub trim_state: TrimState,
    /// The pilot's commands (increments from trim).
    pub commands: Commands,
}

/// Smallest `cos(theta) cos(phi)` the heave conversion divides by (cos 84 deg).
pub const MIN_HEAVE_PROJECTION: f64 = 0.1;

/// Number of controller states (filters and integrators).
pub const N_STATES: usize = 16;

/// The controller's dynamic states; also used for their rates.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct ControllerState {
    /// `[r, r']` of the roll filter (dphi reference, rad, and its rate, rad/s).
    pub roll_ref: Vector2<f64>,
    /// `[r, r']` of the pitch filter (dtheta reference, rad, and its rate, rad/s).
    pub pitch_ref: Vector2<f64>,
    /// Heave filter reference dV_Z, m/s (positive up).
    pub heave_ref: f64,
    /// Yaw filter reference dr, rad/s.
    pub yaw_ref: f64,
    /// Outer-loop filter reference dV_X (along the heading), m/s.
    pub vx_ref: f64,
    /// Outer-loop filter reference dV_Y (to the right), m/s.
    pub vy_ref: f64,
    /// Integral of the roll error, rad s.
    pub roll_int: f64,
    /// Integral of the pitch error, rad s.
    pub pitch_int: f64,
    /// Integral of the V_Z error, m (positive up).
    pub heave_int1: f64,
    /// Second integral of the V_Z error, m s (PII only).
    pub heave_int2: f64,
    /// Integral of the yaw-rate error, rad.
    pub yaw_int: f64,
    /// Integral of the V_X error, m.
    pub vx_int: f64,
    /// Integral of the V_Y error, m.
    pub vy_int: f64,
    /// Integral of the rotor-speed error `Omega_ref - Omega`, rad.
    pub governor_int: f64,
}

impl ControllerState {
    /// The states as a flat array, in the order of the fields (roll `[r, r']`, pitch `[r, r']`,
    /// heave, yaw, V_X, V_Y references, then the integrals down to the governor's).
    #[must_use]
    pub fn to_array(&self) -> [f64; N_STATES] {
        [
            self.roll_ref[0],
            self.roll_ref[1],
            self.pitch_ref[0],
            self.pitch_ref[1],
            self.heave_ref,
            self.yaw_ref,
            self.vx_ref,
            self.vy_ref,
            self.roll_int,
            self.pitch_int,
            self.heave_int1,
            self.heave_int2,
            self.yaw_int,
            self.vx_int,
            self.vy_int,
            self.governor_int,
        ]
    }

    /// The states from a flat array in the order of [`Self::to_array`].
    #[must_use]
    pub fn from_array(a: &[f64; N_STATES]) -> Self {
        Self {
            roll_ref: Vector2::new(a[0], a[1]),
            pitch_ref: Vector2::new(a[2], a[3]),
            heave_ref: a[4],
            yaw_ref: a[5],
            vx_ref: a[6],
            vy_ref: a[7],
            roll_int: a[8],
            pitch_int: a[9],
            heave_int1: a[10],
            heave_int2: a[11],
            yaw_int: a[12],
            vx_int: a[13],
            vy_int: a[14],
            governor_int: a[15],
        }
    }
}

/// Internal signals, for plotting (increments from trim unless said otherwise).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Signals {
    /// Inner-loop commands into the filters (roll: dphi, pitch: dtheta, heave: dV_Z, yaw: dr;
    /// from the outer loop or the pilot for phi and theta).
    pub inner_command: Axes<f64>,
    /// Filter references (dphi, dtheta, dV_Z, dr).
    pub reference: Axes<f64>,
    /// Errors `reference - measured` (phi, theta, V_Z, r).
    pub error: Axes<f64>,
    /// Pseudo-commands of the inversion (nu_phi, nu_theta, nu_w, nu_r: heave on the body axis).
    pub pseudo_command: Axes<f64>,
    /// The heave pseudo-command in V_Z, `nu_VZ`, before its conversion to `nu_w`.
    pub pseudo_command_vertical_speed: f64,
    /// Outer loop references and errors `[V_X, V_Y]`.
    pub ground_speed_reference: [f64; 2],
    /// Outer-loop errors `reference - measured` of `[dV_X, dV_Y]`, m/s (zero with the outer loop
    /// off).
    pub ground_speed_error: [f64; 2],
    /// Rotor-speed error `Omega_ref - Omega`.
    pub omega_error_rad_per_s: f64,
    /// Unlimited sticks (%).
    pub unlimited_pct: Sticks,
}

/// The law's output at one instant.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Output {
    /// The sticks (%), within the limits.
    pub sticks_pct: Sticks,
    /// Which of them is at a limit.
    pub saturated: Sticks<bool>,
    /// Internal signals of this evaluation.
    pub signals: Signals,
}

/// One evaluation of the law.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Evaluation {
    /// The sticks, their saturation and the internal signals.
    pub output: Output,
    /// Rates of the controller states (filters: their state equations; integrators: the error,
    /// or zero while anti-windup holds them).
    pub rates: ControllerState,
    /// Commands into the filters `[phi, theta, V_Z, r, V_X, V_Y]` (held over a discrete step).
    pub filter_commands: [f64; 6],
    /// Whether the second heave integral runs (PII and not held by anti-windup).
    pub heave_int2_enabled: bool,
}

/// What a discrete step reports besides the output.
#[derive(Debug, Clone, PartialEq)]
pub struct StepReport {
    /// The output of the step (from the inputs at its start).
    pub output: Output,
    /// Sticks whose saturation episode began at this step (report once per episode).
    pub saturation_began: Sticks<bool>,
    /// Sticks whose saturation episode ended at this step.
    pub saturation_ended: Sticks<bool>,
    /// The health after this step's output.
    pub health: HealthReport,
}

/// Heading hold of the yaw axis: the heading held while the pilot's yaw-rate command is zero.
/// A discrete state (captured, never integrated), so it lives beside the continuous states.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct HeadingHold {
    /// Heading to hold (rad).
    pub psi_hold_rad: f64,
    /// Whether `psi_hold_rad` holds a captured heading (false until the first step with a zero
    /// yaw-rate command, and while the pilot commands a yaw rate).
    pub engaged: bool,
}

/// `angle` wrapped into [-pi, pi) (a heading error the short way round).
#[must_use]
pub fn wrap_pi(angle_rad: f64) -> f64 {
    use std::f64::consts::{PI, TAU};
    (angle_rad + PI).rem_euclid(TAU) - PI
}

/// Where the inversion model comes from.
#[derive(Debug, Clone, PartialEq)]
pub enum ModelSource {
    /// One model, with its own operating point, whatever the condition (the study's design).
    Fixed(Box<InversionModel>),
    /// Models over airspeed x radius, interpolated at the measured airspeed and radius, about the
    /// vehicle's trim state ([`Inputs::trim_state`]).
    Scheduled(ModelSchedule),
}

impl From<InversionModel> for ModelSource {
    fn from(m: InversionModel) -> Self {
        Self::Fixed(Box::new(m))
    }
}

impl From<ModelSchedule> for ModelSource {
    fn from(s: ModelSchedule) -> Self {
        Self::Scheduled(s)
    }
}

impl ModelSource {
    /// The model the law uses for `inputs`.
    #[must_use]
    pub fn model_for(&self, inputs: &Inputs) -> Cow<'_, InversionModel> {
        match self {
            Self::Fixed(m) => Cow::Borrowed(m),
            Self::Scheduled(s) => {
                let m = &inputs.measurements;
                let op = inputs.trim_state.operating_point(&inputs.trim);
                Cow::Owned(s.model_at(m.airspeed_m_per_s, m.radius_m, &op))
            }
        }
    }

    /// Where the measured condition lies in what the model covers: the schedule's grid, or for a
    /// fixed model its own trim airspeed and radius.
    #[must_use]
    pub fn coverage(&self, m: &Measurements) -> Coverage {
        match self {
            Self::Scheduled(s) => s.coverage(m.airspeed_m_per_s, m.radius_m),
            Self::Fixed(model) => {
                let x = &model.x_trim;
                let v0 = (x[idx::U].powi(2) + x[idx::V].powi(2) + x[idx::W].powi(2)).sqrt();
                Coverage {
                    airspeed_m_per_s: m.airspeed_m_per_s,
                    airspeed_range_m_per_s: (v0, v0),
                    radius_m: m.radius_m,
                    // A fixed model is the study's design over the whole span range.
                    radius_range_m: (f64::NEG_INFINITY, f64::INFINITY),
                }
            }
        }
    }

    /// A one-line description for logs.
    #[must_use]
    pub fn describe(&self) -> String {
        match self {
            Self::Fixed(m) => format!("fixed model ({})", m.description),
            Self::Scheduled(s) => format!(
                "scheduled over {} airspeeds x {} radii ({})",
                s.airspeeds_m_per_s().len(),
                s.radii_m().len(),
                s.description()
            ),
        }
    }
}

/// The controller: model, constants, filters (with their discretisation) and states.
#[derive(Debug, Clone)]
pub struct Controller {
    source: ModelSource,
    gains: Gains,
    options: Options,
    roll_filter: SecondOrderFilter,
    pitch_filter: SecondOrderFilter,
    heave_filter: FirstOrderFilter,
    yaw_filter: FirstOrderFilter,
    vx_filter: FirstOrderFilter,
    vy_filter: FirstOrderFilter,
    state: ControllerState,
    heading: HeadingHold,
    saturated: Sticks<bool>,
    health: HealthMonitor,
}

fn check_finite(name: &'static str, value: f64) -> Result<(), FcsError> {
    if value.is_finite() {
        Ok(())
    } else {
        Err(FcsError::NonFiniteInput { name, value })
    }
}

impl Inputs {
    /// Refuses non-finite inputs, naming the first one.
    ///
    /// # Errors
    /// [`FcsError::NonFiniteInput`] with the FMU name of the first input that is not finite.
    pub fn validate(&self) -> Result<(), FcsError> {
        let m = &self.measurements;
        let t = &self.trim;
        let ts = &self.trim_state;
        let c = &self.commands;
        for (name, v) in [
            ("body.u", m.u_m_per_s),
            ("body.v", m.v_m_per_s),
            ("body.w", m.w_m_per_s),
            ("body.p", m.p_rad_per_s),
            ("body.q", m.q_rad_per_s),
            ("body.r", m.r_rad_per_s),
            ("euler.phi", m.phi_rad),
            ("euler.theta", m.theta_rad),
            ("euler.psi", m.psi_rad),
            (
                "groundSpeed.longitudinal",
                m.ground_speed_longitudinal_m_per_s,
            ),
            ("groundSpeed.lateral", m.ground_speed_lateral_m_per_s),
            ("groundSpeed.vertical", m.ground_speed_vertical_m_per_s),
            ("altitude", m.altitude_m),
            ("rotor.omega", m.omega_rad_per_s),
            ("rotor.radius", m.radius_m),
            ("airspeed", m.airspeed_m_per_s),
            ("trim.stick.lateral", t.lateral),
            ("trim.stick.longitudinal", t.longitudinal),
            ("trim.stick.collective", t.collective),
            ("trim.pedal", t.pedal),
            ("trim.throttle", t.throttle),
            ("trim.body.u", ts.u_m_per_s),
            ("trim.body.v", ts.v_m_per_s),
            ("trim.body.w", ts.w_m_per_s),
            ("trim.body.p", ts.p_rad_per_s),
            ("trim.body.q", ts.q_rad_per_s),
            ("trim.body.r", ts.r_rad_per_s),
            ("trim.phi", ts.phi_rad),
            ("trim.theta", ts.theta_rad),
            ("trim.rotor.radius", ts.radius_m),
            (
                "command.groundSpeed.longitudinal",
                c.ground_speed_longitudinal_m_per_s,
            ),
            (
                "command.groundSpeed.lateral",
                c.ground_speed_lateral_m_per_s,
            ),
            ("command.verticalSpeed", c.vertical_speed_m_per_s),
            ("command.yawRate", c.yaw_rate_rad_per_s),
            ("command.phi", c.phi_rad),
            ("command.theta", c.theta_rad),
        ] {
            check_finite(name, v)?;
        }
        Ok(())
    }
}

/// Whether an integrator whose flight-stick sensitivity is `column * push` may run: not while
/// it drives a stick beyond a limit further out.
fn may_integrate(column: &Vector4<f64>, push: f64, raw: &Sticks, min: f64, max: f64) -> bool {
    let raw = raw.flight();
    (0..4).all(|j| {
        let d = column[j] * push;
        !((raw[j] > max && d > 0.0) || (raw[j] < min && d < 0.0))
    })
}

/// The measured state as increments from the model's operating point.
struct Increments {
    /// `x - x_trim` (canonical state order).
    dx: Vector8,
    /// `R_span - R_trim`, m.
    du2_m: f64,
    /// Heading-frame ground speeds less the trim's (V_Z positive up), m/s.
    dvx: f64,
    dvy: f64,
    dvz: f64,
}

impl Increments {
    fn of(model: &InversionModel, m: &Measurements) -> Self {
        let x = Vector8::from_column_slice(&[
            m.u_m_per_s,
            m.v_m_per_s,
            m.w_m_per_s,
            m.p_rad_per_s,
            m.q_rad_per_s,
            m.r_rad_per_s,
            m.phi_rad,
            m.theta_rad,
        ]);
        let (vx0, vy0, vz0) = model.ground_speed_trim_m_per_s;
        Self {
            dx: x - model.x_trim,
            du2_m: m.radius_m - model.radius_trim_m,
            dvx: m.ground_speed_longitudinal_m_per_s - vx0,
            dvy: m.ground_speed_lateral_m_per_s - vy0,
            dvz: m.ground_speed_vertical_m_per_s - vz0,
        }
    }
}

/// What the outer loop hands the inner loop.
struct OuterLoop {
    /// Attitude commands into the roll and pitch filters, rad.
    phi_cmd: f64,
    theta_cmd: f64,
    /// Ground-speed errors `[V_X, V_Y]`, m/s.
    error: [f64; 2],
}

/// What the inner loop hands the sticks and the anti-windup.
struct InnerLoop {
    /// Errors `reference - measured` (phi, theta, V_Z, r).
    error: Axes<f64>,
    /// Pseudo-commands of the inversion (heave: `nu_w`, body axis).
    nu: Axes<f64>,
    /// The heave pseudo-command in V_Z.
    nu_vz: f64,
    /// `1 / (cos theta cos phi)`, limited: `nu_VZ` to `nu_w`.
    heave_scale: f64,
    /// Integral gain of the heave compensator in use.
    heave_ki: f64,
    /// Flight-stick increments from the inversion (lateral, longitudinal, collective, pedal).
    du1: Vector4<f64>,
}

/// The heave axis's pseudo-commands.
struct HeaveCommand {
    /// Integral gain of the compensator in use.
    ki: f64,
    /// On V_Z (positive up), and its body-axis image `nu_w`.
    nu_vz: f64,
    nu_w: f64,
    /// `1 / (cos theta cos phi)`, limited.
    scale: f64,
}

/// The sticks after the governor, before and after their limits.
struct StickStage {
    raw_pct: Sticks,
    limited_pct: Sticks,
    saturated: Sticks<bool>,
    /// Rotor-speed error `Omega_ref - Omega`, rad/s.
    e_omega: f64,
}

impl Controller {
    /// A controller with every integrator at zero and every filter at the trim (zero increment).
    ///
    /// # Errors
    /// [`FcsError::Parameter`] when a gain or option is not usable (see [`Gains::validate`],
    /// [`Options::validate`]).
    pub fn new(
        model: impl Into<ModelSource>,
        gains: Gains,
        options: Options,
    ) -> Result<Self, FcsError> {
        gains.validate()?;
        options.validate()?;
        let f = gains.filters;
        Ok(Self {
            source: model.into(),
            gains,
            options,
            roll_filter: SecondOrderFilter::new(f.roll),
            pitch_filter: SecondOrderFilter::new(f.pitch),
            heave_filter: FirstOrderFilter::new(f.heave_tau_s),
            yaw_filter: FirstOrderFilter::new(f.yaw_tau_s),
            vx_filter: FirstOrderFilter::new(f.ground_speed_tau_s),
            vy_filter: FirstOrderFilter::new(f.ground_speed_tau_s),
            state: ControllerState::default(),
            heading: HeadingHold::default(),
            saturated: Sticks::default(),
            health: HealthMonitor::default(),
        })
    }

    /// New gains, filter constants and limits while running; the states are kept (a filter's
    /// state is its reference and rate, valid for any constants). The heave compensator and
    /// the outer-loop switch are structural and stay as built.
    ///
    /// # Errors
    /// [`FcsError::Parameter`] as [`Controller::new`]; the controller is unchanged then.
    pub fn set_tuning(&mut self, gains: Gains, options: Options) -> Result<(), FcsError> {
        gains.validate()?;
        options.validate()?;
        let f = gains.filters;
        self.roll_filter = SecondOrderFilter::new(f.roll);
        self.pitch_filter = SecondOrderFilter::new(f.pitch);
        self.heave_filter = FirstOrderFilter::new(f.heave_tau_s);
        self.yaw_filter = FirstOrderFilter::new(f.yaw_tau_s);
        self.vx_filter = FirstOrderFilter::new(f.ground_speed_tau_s);
        self.vy_filter = FirstOrderFilter::new(f.ground_speed_tau_s);
        self.gains = gains;
        self.options = Options {
            heave: self.options.heave,
            outer_loop: self.options.outer_loop,
            ..options
        };
        Ok(())
    }

    /// Integrators and filters back to zero, saturation episodes closed, heading released (the
    /// next step with a zero yaw-rate command captures it again).
    pub fn reset(&mut self) {
        self.state = ControllerState::default();
        self.heading = HeadingHold::default();
        self.saturated = Sticks::default();
        self.health = HealthMonitor::default();
    }

    /// Where the inversion model comes from.
    #[must_use]
    pub fn source(&self) -> &ModelSource {
        &self.source
    }
    /// The fixed model, if the controller has one.
    #[must_use]
    pub fn model(&self) -> Option<&InversionModel> {
        match &self.source {
            ModelSource::Fixed(m) => Some(m),
            ModelSource::Scheduled(_) => None,
        }
    }
    /// The gains and constants in force.
    #[must_use]
    pub fn gains(&self) -> &Gains {
        &self.gains
    }
    /// The options and limits in force.
    #[must_use]
    pub fn options(&self) -> &Options {
        &self.options
    }
    /// The filter and integrator states.
    #[must_use]
    pub fn state(&self) -> &ControllerState {
        &self.state
    }
    /// Which sticks are in a saturation episode.
    #[must_use]
    pub fn saturated(&self) -> Sticks<bool> {
        self.saturated
    }
    /// The heading hold (captured heading and whether it is engaged).
    #[must_use]
    pub fn heading_hold(&self) -> HeadingHold {
        self.heading
    }
    /// The health checks' memory.
    #[must_use]
    pub fn health(&self) -> HealthMonitor {
        self.health
    }
    /// Restores the health checks' memory (e.g. from an FMU state image).
    pub fn set_health(&mut self, health: HealthMonitor) {
        self.health = health;
    }
    /// Restores the heading hold (e.g. from an FMU state image).
    pub fn set_heading_hold(&mut self, heading: HeadingHold) {
        self.heading = heading;
    }
    /// The heading hold in force for `inputs`: released while the pilot commands a yaw rate,
    /// captured at the measured heading when the command is zero and it was not engaged
    /// (initialisation, or the command just returned to zero).
    #[must_use]
    pub fn heading_hold_for(&self, inputs: &Inputs) -> HeadingHold {
        if inputs.commands.yaw_rate_rad_per_s != 0.0 {
            HeadingHold::default()
        } else if self.heading.engaged {
            self.heading
        } else {
            HeadingHold {
                psi_hold_rad: inputs.measurements.psi_rad,
                engaged: true,
            }
        }
    }

    /// Restores states (e.g. from an FMU state image).
    pub fn set_state(&mut self, state: ControllerState, saturated: Sticks<bool>) {
        self.state = state;
        self.saturated = saturated;
    }

    /// The law for controller state `s` and `inputs` with the controller's own heading hold
    /// (no validation, no side effects).
    #[must_use]
    pub fn evaluate(&self, s: &ControllerState, inputs: &Inputs) -> Evaluation {
        self.evaluate_with_heading(s, &self.heading, inputs)
    }

    /// The law for controller state `s`, heading hold `heading` and `inputs`.
    #[must_use]
    pub fn evaluate_with_heading(
        &self,
        s: &ControllerState,
        heading: &HeadingHold,
        inputs: &Inputs,
    ) -> Evaluation {
        let model = self.source.model_for(inputs);
        self.law(&model, s, heading, inputs)
    }

    /// The law with the inversion model `model`: the outer loop's attitude commands, the inner
    /// loop's inversion, the sticks with the governor and their limits, then the integrator rates
    /// the limits allow.
    fn law(
        &self,
        model: &InversionModel,
        s: &ControllerState,
        heading: &HeadingHold,
        inputs: &Inputs,
    ) -> Evaluation {
        let c = &inputs.commands;
        let inc = Increments::of(model, &inputs.measurements);
        let mut rates = ControllerState::default();
        let outer = self.outer_loop(model, s, c, &inc, &mut rates);
        let inner = self.inner_loop(model, s, heading, inputs, &inc, &outer, &mut rates);
        let sticks = self.sticks_and_governor(&inputs.trim, &inputs.measurements, s, &inner.du1);
        let heave_int2_enabled = self.anti_windup(model, s, &inner, &sticks, &mut rates);
        let inner_command = Axes::new(
            outer.phi_cmd,
            outer.theta_cmd,
            c.vertical_speed_m_per_s,
            c.yaw_rate_rad_per_s,
        );
        Evaluation {
            output: Output {
                sticks_pct: sticks.limited_pct,
                saturated: sticks.saturated,
                signals: Signals {
                    inner_command,
                    reference: Axes::new(s.roll_ref[0], s.pitch_ref[0], s.heave_ref, s.yaw_ref),
                    error: inner.error,
                    pseudo_command: inner.nu,
                    pseudo_command_vertical_speed: inner.nu_vz,
                    ground_speed_reference: [s.vx_ref, s.vy_ref],
                    ground_speed_error: outer.error,
                    omega_error_rad_per_s: sticks.e_omega,
                    unlimited_pct: sticks.raw_pct,
                },
            },
            rates,
            heave_int2_enabled,
            filter_commands: [
                outer.phi_cmd,
                outer.theta_cmd,
                c.vertical_speed_m_per_s,
                c.yaw_rate_rad_per_s,
                c.ground_speed_longitudinal_m_per_s,
                c.ground_speed_lateral_m_per_s,
            ],
        }
    }

    /// Outer loop: ground-speed references and errors -> attitude commands (the inversion of the
    /// translational dynamics in `outer_loop`), or the pilot's attitudes when it is off. Sets the
    /// ground-speed filter and integrator rates.
    fn outer_loop(
        &self,
        model: &InversionModel,
        s: &ControllerState,
        c: &Commands,
        inc: &Increments,
        rates: &mut ControllerState,
    ) -> OuterLoop {
        if !self.options.outer_loop {
            return OuterLoop {
                phi_cmd: c.phi_rad,
                theta_cmd: c.theta_rad,
                error: [0.0, 0.0],
            };
        }
        let g = &self.gains;
        rates.vx_ref = self
            .vx_filter
            .derivative(s.vx_ref, c.ground_speed_longitudinal_m_per_s);
        rates.vy_ref = self
            .vy_filter
            .derivative(s.vy_ref, c.ground_speed_lateral_m_per_s);
        let ex = s.vx_ref - inc.dvx;
        let ey = s.vy_ref - inc.dvy;
        let gs = &g.ground_speed;
        let nu = Vector2::new(
            rates.vx_ref + gs.kp * ex + gs.ki * s.vx_int,
            rates.vy_ref + gs.kp * ey + gs.ki * s.vy_int,
        );
        let att = attitude_commands(
            &model.a_trc,
            g.gravity_m_per_s2,
            &nu,
            &Vector2::new(inc.dvx, inc.dvy),
        );
        rates.vx_int = ex;
        rates.vy_int = ey;
        OuterLoop {
            phi_cmd: att[0],
            theta_cmd: att[1],
            error: [ex, ey],
        }
    }

    /// Inner loop: the four axes' references (filters), errors and compensators give the
    /// pseudo-commands, which the inversion turns into flight-stick increments. Sets the
    /// reference filters' rates.
    #[allow(clippy::too_many_arguments)]
    fn inner_loop(
        &self,
        model: &InversionModel,
        s: &ControllerState,
        heading: &HeadingHold,
        inputs: &Inputs,
        inc: &Increments,
        outer: &OuterLoop,
        rates: &mut ControllerState,
    ) -> InnerLoop {
        let m = &inputs.measurements;
        let c = &inputs.commands;
        let g = &self.gains;
        let dx = &inc.dx;
        let att_rates = model.attitude_rates(dx);
        rates.roll_ref = self.roll_filter.derivative(&s.roll_ref, outer.phi_cmd);
        rates.pitch_ref = self.pitch_filter.derivative(&s.pitch_ref, outer.theta_cmd);
        rates.heave_ref = self
            .heave_filter
            .derivative(s.heave_ref, c.vertical_speed_m_per_s);
        rates.yaw_ref = self.yaw_filter.derivative(s.yaw_ref, c.yaw_rate_rad_per_s);
        let e_phi = s.roll_ref[0] - dx[idx::PHI];
        let e_theta = s.pitch_ref[0] - dx[idx::THETA];
        let e_vz = s.heave_ref - inc.dvz;
        // Heading hold: with the pilot's yaw-rate command zero, the rate reference gains
        // K_psi (psi_hold - psi), so a steady e_r = 0 (whatever the integral holds) forces
        // psi = psi_hold. K_psi = 0 is the paper's pure PI on yaw rate.
        let heading_rate = if heading.engaged && c.yaw_rate_rad_per_s == 0.0 {
            g.yaw_heading_gain_per_s * wrap_pi(heading.psi_hold_rad - m.psi_rad)
        } else {
            0.0
        };
        let e_r = s.yaw_ref + heading_rate - dx[idx::R];
        let nu_phi = rates.roll_ref[1]
            + g.roll.kp * e_phi
            + g.roll.kd * (s.roll_ref[1] - att_rates[0])
            + g.roll.ki * s.roll_int;
        let nu_theta = rates.pitch_ref[1]
            + g.pitch.kp * e_theta
            + g.pitch.kd * (s.pitch_ref[1] - att_rates[1])
            + g.pitch.ki * s.pitch_int;
        // theta' at trim is zero, so the model's increment is theta' itself.
        let heave = self.heave_pseudo_command(s, rates.heave_ref, e_vz, m, att_rates[1]);
        let nu_r = rates.yaw_ref + g.yaw.kp * e_r + g.yaw.ki * s.yaw_int;
        let nu = Axes::new(nu_phi, nu_theta, heave.nu_w, nu_r);
        InnerLoop {
            error: Axes::new(e_phi, e_theta, e_vz, e_r),
            nu,
            nu_vz: heave.nu_vz,
            heave_scale: heave.scale,
            heave_ki: heave.ki,
            du1: model.controls(&nu.into(), dx, inc.du2_m),
        }
    }

    /// Heave: the compensator (PI or PII) on the V_Z error gives `nu_VZ`, converted to the body
    /// axis the inversion controls, `nu_w = (-nu_VZ + u theta' cos(theta)) / (cos(theta)
    /// cos(phi))` (the module's sign conventions), with the model's `theta'`.
    fn heave_pseudo_command(
        &self,
        s: &ControllerState,
        heave_ref_rate: f64,
        e_vz: f64,
        m: &Measurements,
        theta_dot: f64,
    ) -> HeaveCommand {
        let g = &self.gains;
        let (ki, nu_vz) = match self.options.heave {
            HeaveCompensator::Pi => {
                let k = &g.heave_pi;
                (k.ki, heave_ref_rate + k.kp * e_vz + k.ki * s.heave_int1)
            }
            HeaveCompensator::Pii => {
                let k = &g.heave_pii;
                (
                    k.ki,
                    heave_ref_rate + k.kp * e_vz + k.ki * s.heave_int1 + k.kii * s.heave_int2,
                )
            }
        };
        let (cos_theta, cos_phi) = (m.theta_rad.cos(), m.phi_rad.cos());
        // Beyond 84 deg of combined bank and pitch the conversion is held at its value there
        // (the body w axis no longer reaches V_Z; an unbounded gain would only saturate sticks).
        let scale = 1.0 / (cos_theta * cos_phi).max(MIN_HEAVE_PROJECTION);
        HeaveCommand {
            ki,
            nu_vz,
            nu_w: (-nu_vz + m.u_m_per_s * theta_dot * cos_theta) * scale,
            scale,
        }
    }

    /// Sticks: trim plus the inversion's increments; the throttle from the governor, which
    /// anticipates the collective actually applied (after its limit); every stick limited.
    fn sticks_and_governor(
        &self,
        trim: &Sticks,
        m: &Measurements,
        s: &ControllerState,
        du1: &Vector4<f64>,
    ) -> StickStage {
        let o = &self.options;
        let (lo, hi) = (o.stick_min_pct, o.stick_max_pct);
        let trim_flight = trim.flight();
        let flight = Sticks::from_flight(std::array::from_fn(|j| trim_flight[j] + du1[j]), 0.0);
        let coll_applied = flight.collective.clamp(lo, hi);
        let e_omega = o.omega_ref_rad_per_s - m.omega_rad_per_s;
        let raw_pct = flight.with_throttle(throttle_pct(
            &self.gains.governor,
            trim.throttle,
            e_omega,
            s.governor_int,
            coll_applied - trim.collective,
        ));
        StickStage {
            raw_pct,
            limited_pct: raw_pct.map(|x| x.clamp(lo, hi)),
            saturated: raw_pct.map(|x| x > hi || x < lo),
            e_omega,
        }
    }

    /// Integrator rates with conditional integration (the module's anti-windup): an integrator
    /// runs only while its push on the sticks would not drive a stick at its limit further out.
    /// Returns whether the second heave integral runs.
    fn anti_windup(
        &self,
        model: &InversionModel,
        s: &ControllerState,
        inner: &InnerLoop,
        sticks: &StickStage,
        rates: &mut ControllerState,
    ) -> bool {
        let g = &self.gains;
        let o = &self.options;
        let aw = o.anti_windup;
        let (lo, hi) = (o.stick_min_pct, o.stick_max_pct);
        let raw = &sticks.raw_pct;
        let e = &inner.error;
        let allow =
            |column: Vector4<f64>, push: f64| !aw || may_integrate(&column, push, raw, lo, hi);
        let held = |runs: bool, rate: f64| if runs { rate } else { 0.0 };
        rates.roll_int = held(
            allow(model.stick_sensitivity(Axis::Roll), g.roll.ki * e.roll),
            e.roll,
        );
        rates.pitch_int = held(
            allow(model.stick_sensitivity(Axis::Pitch), g.pitch.ki * e.pitch),
            e.pitch,
        );
        // nu_w = -nu_VZ * heave_scale + ...: the heave column seen from nu_VZ has the minus sign.
        let heave_col = -model.stick_sensitivity(Axis::Heave) * inner.heave_scale;
        rates.heave_int1 = held(allow(heave_col, inner.heave_ki * e.heave), e.heave);
        let heave_int2_enabled =
            o.heave == HeaveCompensator::Pii && allow(heave_col, g.heave_pii.kii * s.heave_int1);
        rates.heave_int2 = held(heave_int2_enabled, s.heave_int1);
        rates.yaw_int = held(
            allow(model.stick_sensitivity(Axis::Yaw), g.yaw.ki * e.yaw),
            e.yaw,
        );
        // The attitude commands reach the sticks through the lateral and longitudinal stick.
        if aw && (sticks.saturated.lateral || sticks.saturated.longitudinal) {
            rates.vx_int = 0.0;
            rates.vy_int = 0.0;
        }
        let gov_push = g.governor.ki_pct_per_rad * sticks.e_omega;
        let throttle = raw.throttle;
        let gov_blocked =
            aw && ((throttle > hi && gov_push > 0.0) || (throttle < lo && gov_push < 0.0));
        rates.governor_int = held(!gov_blocked, sticks.e_omega);
        heave_int2_enabled
    }

    /// The output for the current state and `inputs`, without advancing (initialisation).
    ///
    /// # Errors
    /// [`FcsError::NonFiniteInput`] when an input is not finite.
    pub fn output(&self, inputs: &Inputs) -> Result<Output, FcsError> {
        inputs.validate()?;
        let heading = self.heading_hold_for(inputs);
        Ok(self
            .evaluate_with_heading(&self.state, &heading, inputs)
            .output)
    }

    /// One discrete step of `h_s`: the output from the inputs at the step's start (held over the
    /// step), then the filters advanced exactly with their commands held, the integrators by
    /// the error held (exact for a held error). Returns the output with the saturation episodes
    /// that began or ended and the health after the step.
    ///
    /// # Errors
    /// [`FcsError::StepSize`] when `h_s` is not positive and finite, [`FcsError::NonFiniteInput`]
    /// when an input is not finite; the controller is unchanged then.
    pub fn step(&mut self, inputs: &Inputs, h_s: f64) -> Result<StepReport, FcsError> {
        if !(h_s.is_finite() && h_s > 0.0) {
            return Err(FcsError::StepSize(h_s));
        }
        inputs.validate()?;
        self.heading = self.heading_hold_for(inputs);
        let ev = self.evaluate(&self.state, inputs);
        let r = &ev.rates;
        let fc = ev.filter_commands;
        let mut s = self.state;
        self.roll_filter.advance(&mut s.roll_ref, fc[0], h_s);
        self.pitch_filter.advance(&mut s.pitch_ref, fc[1], h_s);
        self.heave_filter.advance(&mut s.heave_ref, fc[2], h_s);
        self.yaw_filter.advance(&mut s.yaw_ref, fc[3], h_s);
        if self.options.outer_loop {
            self.vx_filter.advance(&mut s.vx_ref, fc[4], h_s);
            self.vy_filter.advance(&mut s.vy_ref, fc[5], h_s);
        }
        s.roll_int = integrate_once(s.roll_int, r.roll_int, h_s);
        s.pitch_int = integrate_once(s.pitch_int, r.pitch_int, h_s);
        (s.heave_int1, s.heave_int2) = integrate_twice(
            s.heave_int1,
            s.heave_int2,
            r.heave_int1,
            ev.heave_int2_enabled,
            h_s,
        );
        s.yaw_int = integrate_once(s.yaw_int, r.yaw_int, h_s);
        s.vx_int = integrate_once(s.vx_int, r.vx_int, h_s);
        s.vy_int = integrate_once(s.vy_int, r.vy_int, h_s);
        s.governor_int = integrate_once(s.governor_int, r.governor_int, h_s);
        self.state = s;

        let sat = ev.output.saturated;
        let coverage = self.source.coverage(&inputs.measurements);
        let health = self.health.update(
            &self.options.health,
            &ev.output,
            &coverage,
            self.options.outer_loop,
            h_s,
        );
        let report = StepReport {
            output: ev.output,
            saturation_began: sat.zip(self.saturated).map(|(now, before)| now && !before),
            saturation_ended: sat.zip(self.saturated).map(|(now, before)| !now && before),
            health,
        };
        self.saturated = sat;
        Ok(report)
    }
}
