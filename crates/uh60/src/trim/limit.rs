//! Why a condition has no trim: the physical limit the trim ran into (power, a control at its
//! stop, an attitude bound, the flap stops, a rotor that does not settle), found at the last
//! iterate, with the numbers and a one-line human account.

use std::fmt;

use serde::{Deserialize, Serialize};

use super::newton::Outcome;

/// A pilot control.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum Control {
    /// Lateral cyclic stick (0 % full left, 100 % full right).
    Lateral,
    /// Longitudinal cyclic stick (0 % full forward, 100 % full aft).
    Longitudinal,
    /// Collective (0 % bottom, 100 % top).
    Collective,
    /// Pedals (0 % full left, 100 % full right).
    Pedal,
    /// Throttle (0 % idle, 100 % full throttle).
    Throttle,
}

impl Control {
    /// The four sticks in the order of the trim's unknowns.
    pub const STICKS: [Control; 4] = [
        Control::Lateral,
        Control::Longitudinal,
        Control::Collective,
        Control::Pedal,
    ];

    fn name(self) -> &'static str {
        match self {
            Control::Lateral => "lateral stick",
            Control::Longitudinal => "longitudinal stick",
            Control::Collective => "collective",
            Control::Pedal => "pedals",
            Control::Throttle => "throttle",
        }
    }

    /// The name of the stop at the low (0 %) or high (100 %) end of the travel (the mixer's
    /// conventions: 0 % is full left, full forward, bottom, full left pedal).
    fn stop_name(self, stop: Stop) -> &'static str {
        match (self, stop) {
            (Control::Lateral | Control::Pedal, Stop::Low) => "full-left stop",
            (Control::Lateral | Control::Pedal, Stop::High) => "full-right stop",
            (Control::Longitudinal, Stop::Low) => "full-forward stop",
            (Control::Longitudinal, Stop::High) => "full-aft stop",
            (Control::Collective, Stop::Low) => "bottom stop",
            (Control::Collective, Stop::High) => "top stop",
            (Control::Throttle, Stop::Low) => "idle stop",
            (Control::Throttle, Stop::High) => "full-throttle stop",
        }
    }
}

/// Which end of a travel.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum Stop {
    /// The 0 % end.
    Low,
    /// The 100 % end.
    High,
}

/// An attitude unknown of the trim.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum Angle {
    /// The bank angle phi (the lateral unknown when the sideslip is given).
    Phi,
    /// The pitch attitude theta.
    Theta,
    /// The sideslip (the lateral unknown of a zero-bank trim).
    Sideslip,
}

impl Angle {
    fn name(self) -> &'static str {
        match self {
            Angle::Phi => "bank angle",
            Angle::Theta => "pitch attitude",
            Angle::Sideslip => "sideslip",
        }
    }
}

/// Names of the six rigid-body residuals (revolution-averaged accelerations).
pub const BODY_RESIDUAL_NAMES: [&str; 6] = ["u_dot", "v_dot", "w_dot", "p_dot", "q_dot", "r_dot"];

/// What stops a trim.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub enum TrimLimit {
    /// The engines at full throttle cannot supply the shaft power the drive train needs (main
    /// and tail rotor, accessories) at nominal rotor speed.
    Power {
        /// Shaft power the drive train needs at the last iterate, W.
        required_w: f64,
        /// `None` when the model does not say what its engines can give.
        available_w: Option<f64>,
    },
    /// A control at a stop of its travel while the equilibrium needs it further.
    ControlStop {
        /// The control at its stop.
        control: Control,
        /// Which end of its travel.
        stop: Stop,
        /// Where it is, % (at the stop).
        value_pct: f64,
        /// Where the last Newton step (the local linear model) would put it, %.
        wanted_pct: f64,
    },
    /// An attitude (or the sideslip) at the trim's bound (`TrimOptions::angle_bound_rad`).
    AttitudeBound {
        /// The attitude unknown at its bound.
        angle: Angle,
        /// Its value there, rad (+- the bound).
        value_rad: f64,
    },
    /// Blades on their flap stops over the trim orbit.
    FlapStop,
    /// The rotor did not settle to a periodic orbit: no steady rotor state at this condition.
    RotorNotPeriodic {
        /// Revolutions integrated before giving up (`PeriodicOptions::max_revolutions`).
        revolutions: usize,
        /// Change of the rotor state over the last revolution (blade angles and rates / Omega,
        /// rad; inflow states), against `PeriodicOptions::tolerance`.
        defect: f64,
    },
    /// Level flight ends before the requested airspeed: continuation from hover found no
    /// equilibrium beyond `airspeed_m_per_s`, and there the aircraft is near a limit (within
    /// [`NEAR_LIMIT_FRACTION`] of its power or of the collective's top stop). Named where the
    /// attempt at the requested airspeed, far past the last equilibrium, stops without reaching
    /// a limit at its own iterate.
    LevelFlightEnds {
        /// The farthest airspeed with an equilibrium (of the trim curve from hover), m/s.
        airspeed_m_per_s: f64,
        /// The collective there, %.
        collective_pct: f64,
        /// The last airspeed the whole trim (rigid body and engine) converged at, m/s.
        powered_airspeed_m_per_s: f64,
        /// The shaft power the drive train needs at `powered_airspeed_m_per_s`, W.
        power_required_w: f64,
        /// What the engines give at full throttle, W (`None`: the model does not say).
        power_available_w: Option<f64>,
    },
    /// The solver stopped without reaching any of the limits above (kept so that a failure is
    /// never hidden; the trim's reach work aims to leave it unused).
    Solver {
        /// Why the Newton iteration stopped.
        outcome: Outcome,
        /// Newton iterations taken.
        iterations: usize,
        /// Largest rigid-body residual over its tolerance, and its name.
        scaled_residual: f64,
        /// Name of that residual (one of [`BODY_RESIDUAL_NAMES`], or "engine rates" when the
        /// body converged and the engine did not).
        residual: String,
    },
}

/// How near a limit the end of level flight must be to name it (power required over power
/// available, or collective over its travel): within 10 %. Further from both, the end of the
/// trim curve is not explained by a limit and the refusal stays a solver failure.
pub const NEAR_LIMIT_FRACTION: f64 = 0.9;

/// A control stop's message gives the linear estimate of the control the equilibrium needs when
/// it is within this of the stop, %; beyond, half the travel away, the estimate says only
/// "further" and is not printed.
const LINEAR_ESTIMATE_SHOWN_WITHIN_PCT: f64 = 50.0;

impl TrimLimit {
    /// The end of level flight at `end` (the farthest equilibrium: airspeed, collective %) and
    /// `powered` (the farthest whole trim: airspeed, load power W), if either power or the
    /// collective is within [`NEAR_LIMIT_FRACTION`] of its limit; else `None`.
    #[must_use]
    pub fn level_flight_ends(
        end: (f64, f64),
        powered: (f64, f64),
        power_available_w: Option<f64>,
    ) -> Option<Self> {
        let (airspeed_m_per_s, collective_pct) = end;
        let (powered_airspeed_m_per_s, power_required_w) = powered;
        let (_, top) = super::model::CONTROL_TRAVEL_PCT;
        let power_fraction = power_available_w.map_or(0.0, |a| power_required_w / a);
        let near =
            power_fraction >= NEAR_LIMIT_FRACTION || collective_pct / top >= NEAR_LIMIT_FRACTION;
        near.then_some(TrimLimit::LevelFlightEnds {
            airspeed_m_per_s,
            collective_pct,
            powered_airspeed_m_per_s,
            power_required_w,
            power_available_w,
        })
    }

    /// True for a limit of the aircraft (power, stops, rotor), false for a solver failure.
    pub fn is_physical(&self) -> bool {
        !matches!(self, TrimLimit::Solver { .. })
    }
}

fn power(f: &mut fmt::Formatter<'_>, w: f64) -> fmt::Result {
    write!(f, "{:.0} kW ({:.0} hp)", w / 1e3, w / crate::units::HP_TO_W)
}

impl fmt::Display for TrimLimit {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            TrimLimit::Power {
                required_w,
                available_w,
            } => {
                write!(f, "power: the drive train needs ")?;
                power(f, *required_w)?;
                match available_w {
                    Some(a) => {
                        write!(f, ", the engines at full throttle give ")?;
                        power(f, *a)
                    }
                    None => write!(f, ", more than the engines at full throttle give"),
                }
            }
            TrimLimit::ControlStop {
                control,
                stop,
                value_pct,
                wanted_pct,
            } => {
                write!(
                    f,
                    "{} at its {} ({value_pct:.1} %)",
                    control.name(),
                    control.stop_name(*stop)
                )?;
                // A linear estimate far outside the travel says only "further".
                if (wanted_pct - value_pct).abs() <= LINEAR_ESTIMATE_SHOWN_WITHIN_PCT {
                    write!(
                        f,
                        ": the equilibrium needs {wanted_pct:.1} % (linear estimate)"
                    )
                } else {
                    write!(f, ": the equilibrium needs it further")
                }
            }
            TrimLimit::AttitudeBound { angle, value_rad } => write!(
                f,
                "{} at the trim's bound ({:.1} deg)",
                angle.name(),
                value_rad.to_degrees()
            ),
            TrimLimit::LevelFlightEnds {
                airspeed_m_per_s,
                collective_pct,
                powered_airspeed_m_per_s,
                power_required_w,
                power_available_w,
            } => {
                let kt = crate::units::KT_TO_M_PER_S;
                let (_, top) = super::model::CONTROL_TRAVEL_PCT;
                let power_fraction = power_available_w.map_or(0.0, |a| power_required_w / a);
                let nearer = if power_fraction > collective_pct / top {
                    "power"
                } else {
                    "the collective's top stop"
                };
                write!(
                    f,
                    "level flight ends near {:.1} kt, at {nearer}: the trim curve from hover has no equilibrium beyond it (collective {collective_pct:.1} % there); at {:.1} kt the drive train needs ",
                    airspeed_m_per_s / kt,
                    powered_airspeed_m_per_s / kt
                )?;
                power(f, *power_required_w)?;
                if let Some(a) = power_available_w {
                    write!(f, " of the engines' ")?;
                    power(f, *a)?;
                }
                Ok(())
            }
            TrimLimit::FlapStop => write!(f, "blades on their flap stops"),
            TrimLimit::RotorNotPeriodic {
                revolutions,
                defect,
            } => write!(
                f,
                "rotor not periodic after {revolutions} revolutions (change over the last {defect:.1e}): no steady rotor state"
            ),
            TrimLimit::Solver {
                outcome,
                iterations,
                scaled_residual,
                residual,
            } => write!(
                f,
                "no equilibrium found and no control, power or rotor limit reached (solver {outcome:?} after {iterations} iterations, {residual} {scaled_residual:.1} times its tolerance)"
            ),
        }
    }
}

/// The limits as one line ("; " between them).
pub fn describe(limits: &[TrimLimit]) -> String {
    limits
        .iter()
        .map(ToString::to_string)
        .collect::<Vec<_>>()
        .join("; ")
}
