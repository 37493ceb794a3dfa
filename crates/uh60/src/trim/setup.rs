//! The unknowns of the rigid-body stage, [lat, long, coll, ped, phi or beta, theta], turned into
//! the flight state and the rotor's periodic orbit that the residuals are taken from.

use super::condition;
use super::model::{Atmosphere, FlightModel, FlightState, Inputs};
use super::periodic::{self, Orbit, PeriodicOptions};
use super::request::TrimRequest;
use crate::Sticks;

/// Unknowns of the rigid-body stage: [lat, long, coll, ped, phi or beta, theta].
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
        if self.zero_bank {
            (0.0, x[5], x[4])
        } else {
            (x[4], x[5], self.sideslip_rad)
        }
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
            sticks: Sticks::from_flight([x[0], x[1], x[2], x[3]], inputs.sticks.throttle),
            ..*inputs
        };
        Ok(periodic::solve(self.model, &s, &u, &self.atm, &acc, opts))
    }
}
