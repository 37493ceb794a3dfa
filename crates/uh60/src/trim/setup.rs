//! The unknowns of the rigid-body stage, [lat, long, coll, ped, phi or beta, theta], turned into
//! the flight state and the rotor's periodic orbit that the residuals are taken from.

use super::condition;
use super::model::{Atmosphere, FlightModel, FlightState, Inputs};
use super::periodic::{self, Orbit, PeriodicOptions};
use super::request::TrimRequest;
use crate::Sticks;

/// The unknowns of the rigid-body stage, in order: the four flight sticks (the canonical order of
/// [`Sticks::flight`]), the bank angle phi (the sideslip beta for a zero-bank trim), the pitch
/// attitude theta; its residuals are the six body accelerations [`RESIDUALS`].
pub(super) mod unknown {
    use crate::Stick;
    use std::ops::Range;

    /// The four flight sticks, %.
    pub const STICKS: Range<usize> = 0..4;
    /// The collective, % (the fold walk trades it for the airspeed).
    pub const COLLECTIVE: usize = Stick::Collective.index();
    /// phi, or the sideslip for a zero-bank trim, rad.
    pub const PHI_OR_BETA: usize = STICKS.end;
    /// theta, rad.
    pub const THETA: usize = PHI_OR_BETA + 1;
    /// Number of unknowns.
    pub const LEN: usize = THETA + 1;
}

/// The body accelerations the rigid-body stage zeroes: u_dot v_dot w_dot p_dot q_dot r_dot, in
/// the state's order (`crate::state::body`).
pub(super) const RESIDUALS: std::ops::Range<usize> =
    crate::state::body::VELOCITY.start..crate::state::body::RATES.end;

/// The sticks of the unknown vector `x`.
pub(super) fn flight_sticks(x: &[f64]) -> [f64; 4] {
    std::array::from_fn(|i| x[unknown::STICKS.start + i])
}

/// Unknowns of the rigid-body stage ([`unknown`]).
pub(super) struct Setup<'a, M: FlightModel + ?Sized> {
    pub model: &'a M,
    pub req: &'a TrimRequest,
    pub atm: Atmosphere,
    pub zero_bank: bool,
    pub sideslip_rad: f64,
}

impl<M: FlightModel + ?Sized> Setup<'_, M> {
    /// (phi, theta, beta) for the unknown vector.
    pub fn attitude(&self, x: &[f64]) -> (f64, f64, f64) {
        attitude(x, self.zero_bank, self.sideslip_rad)
    }

    fn state(&self, x: &[f64], base: &FlightState) -> Result<FlightState, String> {
        let (phi, theta, beta) = self.attitude(x);
        let r = self.req;
        let body = condition::body_state(
            r.airspeed_m_per_s,
            r.flight_path_angle_rad,
            beta,
            phi,
            theta,
            r.heading_rad,
            r.turn_rate_rad_per_s,
        )
        .ok_or_else(|| {
            format!(
                "no angle of attack gives flight-path angle {:.2} deg at phi {:.2}, theta {:.2} deg",
                r.flight_path_angle_rad.to_degrees(),
                phi.to_degrees(),
                theta.to_degrees()
            )
        })?;
        let mut s = *base;
        s.body = body;
        Ok(s)
    }

    pub fn orbit(
        &self,
        x: &[f64],
        base: &FlightState,
        inputs: &Inputs,
        opts: &PeriodicOptions,
    ) -> Result<Orbit, String> {
        let s = self.state(x, base)?;
        let acc = condition::steady_acceleration(&s.body, self.model.gravity_m_per_s2());
        let u = Inputs {
            sticks: Sticks::from_flight(flight_sticks(x), inputs.sticks.throttle),
            ..*inputs
        };
        Ok(periodic::solve(self.model, &s, &u, &self.atm, &acc, opts))
    }
}

/// (phi, theta, beta) of the unknowns `x`: the fifth is the sideslip for a zero-bank trim (phi
/// zero), else phi (the sideslip is the request's).
pub(super) fn attitude(x: &[f64], zero_bank: bool, sideslip_rad: f64) -> (f64, f64, f64) {
    let (fifth, theta) = (x[unknown::PHI_OR_BETA], x[unknown::THETA]);
    if zero_bank {
        (0.0, theta, fifth)
    } else {
        (fifth, theta, sideslip_rad)
    }
}
