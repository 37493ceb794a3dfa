//! The trim's settings: convergence tolerances, the starting guess and every solver setting,
//! each with its unit and the reason for its default.

use super::periodic::PeriodicOptions;
use crate::units::KT_TO_M_PER_S;

/// Settings of [`trim`](super::trim). `TrimOptions::default()` is what every caller uses unless it
/// warm-starts from a neighbouring trim (the `initial_*` fields).
#[derive(Debug, Clone, PartialEq)]
pub struct TrimOptions {
    /// The rotor's periodic solution at each evaluation (steps per revolution, revolutions,
    /// periodicity tolerance).
    pub periodic: PeriodicOptions,
    /// Newton iterations of the rigid-body stage in one pass. 30: a trim from the default start
    /// takes 2-7; the limit bounds the cost of a point that has no equilibrium.
    pub max_iterations: usize,
    /// Convergence: every revolution-averaged linear acceleration below this, m/s^2 (1e-3:
    /// 1e-4 g, far below what a pilot or a controller notices over a minute) ...
    pub linear_tolerance_m_per_s2: f64,
    /// ... and every angular acceleration below this, rad/s^2 (1e-3: 0.06 deg/s^2).
    pub angular_tolerance_rad_per_s2: f64,
    /// Engine equilibrium: each engine state's rate below this fraction of its value per second
    /// (1e-5 /s: the rotor speed drifts by 0.001 % in a second).
    pub engine_relative_tolerance_per_s: f64,
    /// Below this airspeed (m/s) a zero-bank request is trimmed at zero sideslip instead: the
    /// sideslip angle loses its meaning as the airspeed goes to zero. 5 m/s (10 kt).
    pub min_airspeed_for_zero_bank_m_per_s: f64,
    /// Starting guess: sticks (lat, long, coll, ped, %); 50 % is mid travel.
    pub initial_sticks_pct: [f64; 4],
    /// Starting guess of phi (or of the sideslip for a zero-bank trim) and theta, rad.
    pub initial_phi_or_beta_rad: f64,
    /// Starting guess of the pitch attitude theta, rad.
    pub initial_theta_rad: f64,
    /// Forward-difference step of the stick unknowns in the rigid-body Jacobian, % of travel.
    /// 0.1 %: large against the periodic orbit's noise (tolerance 1e-7 rad), small against the
    /// curvature of the trim over the stick travel.
    pub stick_jacobian_step_pct: f64,
    /// Forward-difference step of the attitude (and sideslip) unknowns, rad. 1e-3 rad (0.06 deg),
    /// for the same reasons as the stick step.
    pub angle_jacobian_step_rad: f64,
    /// Largest stick change in one Newton iteration, % (the whole step is scaled down to it).
    /// 10 %: the response of the rotor is far from linear over larger moves.
    pub max_stick_step_pct: f64,
    /// Largest attitude (or sideslip) change in one Newton iteration, rad (0.1 rad, 5.7 deg).
    pub max_angle_step_rad: f64,
    /// Bound of the attitude (and sideslip) unknowns, rad: the iterate stays in +-this. 1 rad
    /// (57 deg) is far outside any steady flight and keeps the trigonometry of the condition
    /// away from its singularities.
    pub angle_bound_rad: f64,
    /// Halvings of a Newton step tried before a step that does not reduce the residual is taken
    /// anyway (6: down to 1/64 of the step).
    pub line_search_halvings: usize,
    /// Stall test of the rigid-body stage: it stops when its scaled residual is not below
    /// `stall_factor` times its value `stall_window` iterations earlier (0: never), so that a start
    /// that does not lead to the trim hands over to continuation quickly. A converging Newton
    /// iteration divides the residual by far more than 2 in 4 iterations; a start caught on a
    /// stop or in the stalled-rotor region crawls (measured: 1-20 % in 4 iterations).
    pub stall_window: usize,
    /// The factor of that stall test (0.5: the residual must halve in `stall_window` iterations).
    pub stall_factor: f64,
    /// Airspeed step of the continuation from hover, m/s (0: no continuation). 20 kt: from a
    /// converged neighbour 20 kt away the trim converges in 2-3 iterations across the speed
    /// range (10 kt steps take as many).
    pub continuation_step_m_per_s: f64,
    /// Smallest continuation step after halvings near a limit, m/s (2.5 kt).
    pub continuation_min_step_m_per_s: f64,
    /// Where the walk in airspeed ends short of the request (a fold of the trim curve: measured at
    /// R 22.8 ft, 18,300 lb, the low-collective branch ends near 87.5 kt and a high-collective,
    /// stalled-rotor branch runs from about 80 kt up), the trim walks in collective instead,
    /// solving for the airspeed, until the airspeed passes the request. Collective step, % (2.5 %:
    /// 2-3 Newton iterations per step across the fold).
    pub fold_collective_step_pct: f64,
    /// Smallest collective step after halvings, % (0.3 %).
    pub fold_min_collective_step_pct: f64,
    /// Forward-difference step of the airspeed unknown of the collective walk, m/s (0.05 m/s,
    /// 0.1 kt: the stick step's share of the trim's range), and its largest change in one Newton
    /// iteration, m/s (2.5 m/s, 5 kt).
    pub fold_airspeed_jacobian_step_m_per_s: f64,
    /// Largest airspeed change in one Newton iteration of the collective walk, m/s (see the
    /// field above).
    pub fold_max_airspeed_step_m_per_s: f64,
    /// Passes of rigid-body stage then engine stage. The engine does not act on the body with the
    /// rotor speed frozen, but its torque reaction might in a given model: 3 passes, where 1 or 2
    /// suffice for the vehicle.
    pub max_passes: usize,
    /// Newton iterations of the engine stage (throttle, fuel flow, engine torque). 20: the stage
    /// is nearly linear and starts from the engine's own steady state; it takes 1-3.
    pub engine_max_iterations: usize,
    /// Forward-difference step of the throttle in the engine Jacobian, % (0.05 %).
    pub throttle_jacobian_step_pct: f64,
    /// Forward-difference step of fuel flow and engine torque, relative to their starting values
    /// (1e-4).
    pub engine_jacobian_relative_step: f64,
    /// Largest throttle change in one engine-stage iteration, % (20 %).
    pub max_throttle_step_pct: f64,
    /// Largest change of fuel flow and engine torque in one iteration, relative to their starting
    /// values (0.5).
    pub engine_max_relative_step: f64,
    /// Floor of an engine state's magnitude where it sets a scale (tolerances, steps), in each
    /// state's SI unit (rad/s, kg/s, N m). 1e-3: the trimmed states are far above it (Omega
    /// ~27 rad/s, fuel flow ~0.1 kg/s, torque ~5e4 N m); it only guards against a zero state.
    pub engine_scale_floor: f64,
    /// Floor of the engine torque's largest step, N m (1 N m: against a zero starting torque).
    pub engine_torque_step_floor_nm: f64,
    /// An unknown within this of its bound is on it when the limits are named (a control at its
    /// stop, an attitude at [`Self::angle_bound_rad`], the throttle at full or idle), in the
    /// unknown's unit (% or rad). 1e-9: the Newton iteration clamps an iterate to the bound
    /// exactly; this absorbs only round-off, far below any step.
    pub bound_tolerance: f64,
    /// The collective walk across a fold bounds its airspeed unknown at the request plus this many
    /// of the larger of [`Self::continuation_step_m_per_s`] and
    /// [`Self::fold_max_airspeed_step_m_per_s`]. 2: room for the last step to pass the request,
    /// and a bound on a walk that runs away in airspeed.
    pub fold_airspeed_margin_steps: f64,
}

impl Default for TrimOptions {
    fn default() -> Self {
        Self {
            periodic: PeriodicOptions::default(),
            max_iterations: 30,
            linear_tolerance_m_per_s2: 1e-3,
            angular_tolerance_rad_per_s2: 1e-3,
            engine_relative_tolerance_per_s: 1e-5,
            min_airspeed_for_zero_bank_m_per_s: 5.0,
            initial_sticks_pct: [50.0, 50.0, 50.0, 50.0],
            initial_phi_or_beta_rad: 0.0,
            initial_theta_rad: 0.0,
            stick_jacobian_step_pct: 0.1,
            angle_jacobian_step_rad: 1e-3,
            max_stick_step_pct: 10.0,
            max_angle_step_rad: 0.1,
            angle_bound_rad: 1.0,
            line_search_halvings: 6,
            stall_window: 4,
            stall_factor: 0.5,
            continuation_step_m_per_s: 20.0 * KT_TO_M_PER_S,
            continuation_min_step_m_per_s: 2.5 * KT_TO_M_PER_S,
            fold_collective_step_pct: 2.5,
            fold_min_collective_step_pct: 0.3,
            fold_airspeed_jacobian_step_m_per_s: 0.05,
            fold_max_airspeed_step_m_per_s: 2.5,
            max_passes: 3,
            engine_max_iterations: 20,
            throttle_jacobian_step_pct: 0.05,
            engine_jacobian_relative_step: 1e-4,
            max_throttle_step_pct: 20.0,
            engine_max_relative_step: 0.5,
            engine_scale_floor: 1e-3,
            engine_torque_step_floor_nm: 1.0,
            bound_tolerance: 1e-9,
            fold_airspeed_margin_steps: 2.0,
        }
    }
}
