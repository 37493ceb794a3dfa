//! One attempt at a condition from a given start: the rigid-body and engine stages in passes
//! until both hold, and what the attempt leaves (the result, or the limits that stopped it).

use super::limit::{Angle, Control, Stop, TrimLimit, BODY_RESIDUAL_NAMES};
use super::model::{self, Atmosphere, FlightModel, FlightState, Inputs, CONTROL_TRAVEL_PCT};
use super::newton::{NewtonOptions, NewtonReport, Outcome};
use super::options::TrimOptions;
use super::periodic::Orbit;
use super::request::{LateralConstraint, TrimError, TrimRequest, TrimResult};
use super::setup::{self, unknown, Setup, RESIDUALS};
use super::{body, engine};
use crate::Sticks;

/// Where an attempt starts: the body-stage unknowns, the state (rotor and engine) and inputs.
#[derive(Debug, Clone)]
pub struct Start {
    /// [lat, long, coll, ped, phi or beta, theta].
    pub x: Vec<f64>,
    pub base: FlightState,
    pub inputs: Inputs,
    /// Whether the unknown [`unknown::PHI_OR_BETA`] is the sideslip (zero bank) rather than phi.
    pub zero_bank: bool,
}

impl Start {
    /// The options' starting guess with the model's engine guess at nominal rotor speed.
    pub fn cold<M: FlightModel + ?Sized>(model: &M, req: &TrimRequest, opts: &TrimOptions) -> Self {
        let (engine_guess, throttle_guess) = model.engine_guess();
        let mut base = FlightState {
            engine: engine_guess,
            ..FlightState::default()
        };
        base.engine[model::OMEGA] = model.nominal_rotor_speed_rad_per_s();
        let inputs = Inputs {
            sticks: Sticks::from_flight(opts.initial_sticks_pct, throttle_guess),
            radius_m: req.radius_m,
        };
        let mut x = vec![0.0; unknown::LEN];
        x[unknown::STICKS].copy_from_slice(&inputs.sticks.flight());
        x[unknown::PHI_OR_BETA] = opts.initial_phi_or_beta_rad;
        x[unknown::THETA] = opts.initial_theta_rad;
        Self {
            x,
            base,
            inputs,
            zero_bank: lateral_unknown(req, opts).0,
        }
    }
}

/// Whether the fifth unknown is the sideslip (zero bank), the sideslip otherwise, and the note
/// when a zero-bank request at low speed is trimmed at zero sideslip.
pub(super) fn lateral_unknown(
    req: &TrimRequest,
    opts: &TrimOptions,
) -> (bool, f64, Option<&'static str>) {
    match req.lateral {
        LateralConstraint::Sideslip { sideslip_rad } => (false, sideslip_rad, None),
        LateralConstraint::ZeroBank
            if req.airspeed_m_per_s < opts.min_airspeed_for_zero_bank_m_per_s =>
        {
            (
                false,
                0.0,
                Some("zero bank requested at low speed: trimmed at zero sideslip instead"),
            )
        }
        LateralConstraint::ZeroBank => (true, 0.0, None),
    }
}

/// What an attempt leaves.
#[derive(Debug, Clone)]
pub struct Attempt {
    pub request: TrimRequest,
    zero_bank: bool,
    sideslip_rad: f64,
    /// Body-stage unknowns and inputs at the end.
    pub x: Vec<f64>,
    pub inputs: Inputs,
    /// The final evaluation with everything in place.
    pub orbit: Orbit,
    /// The last rigid-body Newton solve (outcome `Converged` if the final evaluation holds).
    pub body: NewtonReport,
    pub iterations: usize,
    /// Notes for the result's message.
    pub notes: Vec<String>,
}

impl Attempt {
    /// True if the rigid-body accelerations are zeroed (the engine may still be short of power).
    pub fn body_converged(&self) -> bool {
        self.body.outcome == Outcome::Converged
    }

    /// A start at this attempt's point (its periodic rotor and engine states).
    pub fn start(&self) -> Start {
        Start {
            x: self.x.clone(),
            base: self.orbit.start,
            inputs: self.inputs,
            zero_bank: self.zero_bank,
        }
    }
}

/// Runs the stages at `req` from `start`.
pub fn run<M: FlightModel + ?Sized>(
    model: &M,
    req: &TrimRequest,
    start: &Start,
    opts: &TrimOptions,
) -> Result<Attempt, TrimError> {
    let (zero_bank, sideslip_rad, note) = lateral_unknown(req, opts);
    let mut notes: Vec<String> = note.map(str::to_string).into_iter().collect();
    let setup = Setup {
        model,
        req,
        atm: atmosphere(req),
        zero_bank,
        sideslip_rad,
    };
    let omega = model.nominal_rotor_speed_rad_per_s();
    let mut x = start.x.clone();
    if start.zero_bank != zero_bank {
        // The fifth unknown changes meaning (phi <-> sideslip): start it level.
        x[unknown::PHI_OR_BETA] = 0.0;
    }
    let mut base = start.base;
    let mut inputs = Inputs {
        radius_m: req.radius_m,
        ..start.inputs
    };
    let body_opts = body::options(opts);
    let mut iterations = 0;
    let mut last: Option<(Orbit, NewtonReport)> = None;
    // The engine does not act on the body with the rotor speed frozen, but its torque reaction
    // might in a given model: alternate the two stages until both hold (normally twice).
    for _pass in 0..opts.max_passes {
        let solved = body::solve(&setup, &x, base, &inputs, opts, &body_opts)?;
        let mut rep = solved.report;
        iterations += rep.iterations;
        x.clone_from(&rep.x);
        base = solved.base;
        inputs.sticks = Sticks::from_flight(setup::flight_sticks(&x), inputs.sticks.throttle);

        let erep = engine::solve(&setup, &x, &base, &inputs, omega, opts)?;
        engine::apply(&erep.x, &mut inputs, &mut base);

        // Final evaluation with everything in place.
        let orbit = setup
            .orbit(&x, &base, &inputs, &opts.periodic)
            .map_err(TrimError::InvalidRequest)?;
        let body_ok = scaled_residuals(&orbit, &body_opts).all(|r| r < 1.0);
        let engine_ok = erep.converged();
        if let Some(f) = solved.not_periodic {
            if !orbit.periodic {
                notes.push(f);
            }
        }
        if body_ok {
            rep.outcome = Outcome::Converged;
        }
        last = Some((orbit, rep));
        // Both hold, or the body stage failed: another pass would only repeat its iteration.
        if engine_ok || !body_ok {
            break;
        }
    }
    let (orbit, body) = last.ok_or_else(|| {
        TrimError::InvalidRequest("max_passes is zero: the trim made no pass".into())
    })?;
    Ok(Attempt {
        request: *req,
        zero_bank,
        sideslip_rad,
        x,
        inputs,
        orbit,
        body,
        iterations,
        notes,
    })
}

pub(super) fn atmosphere(req: &TrimRequest) -> Atmosphere {
    Atmosphere {
        altitude_m: req.altitude_m,
        temperature_offset_k: req.temperature_offset_k,
    }
}

/// The limits that stop the attempt at its last iterate (empty if it is a trim).
pub fn limits<M: FlightModel + ?Sized>(
    a: &Attempt,
    model: &M,
    opts: &TrimOptions,
) -> Vec<TrimLimit> {
    let mut out = Vec::new();
    let body_ok = a.body_converged();
    if !body_ok {
        out.extend(stops(a, &body::options(opts), opts.bound_tolerance));
        if a.orbit.observed.flap_stop_hit {
            out.push(TrimLimit::FlapStop);
        }
    }
    if !a.orbit.periodic {
        out.push(TrimLimit::RotorNotPeriodic {
            revolutions: a.orbit.revolutions,
            defect: a.orbit.defect,
        });
    }
    if !engine_in_equilibrium(a, opts) {
        let (lo, hi) = CONTROL_TRAVEL_PCT;
        let throttle = a.inputs.sticks.throttle;
        if throttle >= hi - opts.bound_tolerance {
            out.push(TrimLimit::Power {
                required_w: a.orbit.observed.load_power_w,
                available_w: model.power_available_w(&atmosphere(&a.request)),
            });
        } else if throttle <= lo + opts.bound_tolerance {
            out.push(TrimLimit::ControlStop {
                control: Control::Throttle,
                stop: Stop::Low,
                value_pct: throttle,
                wanted_pct: throttle,
            });
        }
    }
    let converged = body_ok && engine_in_equilibrium(a, opts) && a.orbit.periodic;
    if !converged && out.is_empty() {
        let scaled: Vec<f64> = scaled_residuals(&a.orbit, &body::options(opts)).collect();
        let (worst, value) =
            scaled
                .iter()
                .enumerate()
                .fold((0, 0.0), |m, (i, v)| if *v > m.1 { (i, *v) } else { m });
        out.push(TrimLimit::Solver {
            outcome: if body_ok {
                Outcome::MaxIterations
            } else {
                a.body.outcome
            },
            iterations: a.iterations,
            scaled_residual: value,
            residual: if body_ok {
                "engine rates".into()
            } else {
                BODY_RESIDUAL_NAMES[worst].into()
            },
        });
    }
    out
}

/// The body accelerations of `orbit` over their tolerances, in the order of [`RESIDUALS`].
fn scaled_residuals<'a>(
    orbit: &'a Orbit,
    body_opts: &'a NewtonOptions,
) -> impl Iterator<Item = f64> + 'a {
    orbit.body_dot[RESIDUALS]
        .iter()
        .zip(&body_opts.residual_scale)
        .map(|(d, s)| (d / s).abs())
}

/// Controls and angles at their bounds where the last Newton step points beyond them.
fn stops(a: &Attempt, body_opts: &NewtonOptions, tolerance: f64) -> Vec<TrimLimit> {
    let Some(target) = &a.body.newton_target else {
        return Vec::new();
    };
    let mut out = Vec::new();
    for (j, &wanted) in target.iter().enumerate().take(unknown::LEN) {
        let (lo, hi) = (body_opts.lower[j], body_opts.upper[j]);
        let stop = if a.x[j] <= lo + tolerance && wanted < lo {
            Stop::Low
        } else if a.x[j] >= hi - tolerance && wanted > hi {
            Stop::High
        } else {
            continue;
        };
        out.push(if unknown::STICKS.contains(&j) {
            TrimLimit::ControlStop {
                control: Control::STICKS[j],
                stop,
                value_pct: a.x[j],
                wanted_pct: wanted,
            }
        } else {
            let angle = match (j == unknown::PHI_OR_BETA, a.zero_bank) {
                (true, true) => Angle::Sideslip,
                (true, false) => Angle::Phi,
                (false, _) => Angle::Theta,
            };
            TrimLimit::AttitudeBound {
                angle,
                value_rad: a.x[j],
            }
        });
    }
    out
}

/// The engine rates against their tolerance, on the final orbit.
fn engine_in_equilibrium(a: &Attempt, opts: &TrimOptions) -> bool {
    (0..model::ENGINE_LEN).all(|i| {
        a.orbit.engine_dot[i].abs()
            < opts.engine_relative_tolerance_per_s
                * a.orbit.start.engine[i].abs().max(opts.engine_scale_floor)
    })
}

/// The trim result of an attempt, with its limits and the notes of how it was reached.
pub fn result<M: FlightModel + ?Sized>(
    a: Attempt,
    model: &M,
    opts: &TrimOptions,
    extra_iterations: usize,
    mut notes: Vec<String>,
) -> TrimResult {
    let limits = limits(&a, model, opts);
    let (phi, theta, beta) = setup::attitude(&a.x, a.zero_bank, a.sideslip_rad);
    let mut residual = [0.0; RESIDUALS.end + model::ENGINE_LEN];
    residual[RESIDUALS].copy_from_slice(&a.orbit.body_dot[RESIDUALS]);
    residual[RESIDUALS.end..].copy_from_slice(&a.orbit.engine_dot);
    let converged = limits.is_empty();
    let mut lines = a.notes.clone();
    lines.append(&mut notes);
    lines.extend(limits.iter().map(ToString::to_string));
    let mut state = a.orbit.start;
    state.rotor.psi = 0.0;
    let gross_weight_kg = model
        .describe()
        .iter()
        .find(|(k, _)| k == "gross_weight_kg")
        .map(|(_, v)| *v);
    TrimResult {
        request: a.request,
        inputs: a.inputs,
        phi_rad: phi,
        theta_rad: theta,
        sideslip_rad: beta,
        state,
        residual,
        observed: a.orbit.observed,
        iterations: a.iterations + extra_iterations,
        rotor_revolutions: a.orbit.revolutions,
        rotor_defect: a.orbit.defect,
        converged,
        limits,
        gross_weight_kg,
        message: lines.join("; "),
    }
}
