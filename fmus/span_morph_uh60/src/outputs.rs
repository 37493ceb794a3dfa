//! The published output values: one array of every Real output (in the model description's
//! order, found by value reference through [`slot`]) plus the Boolean and Integer outputs, filled
//! from the vehicle state, the library's outputs and the trim. Kept as plain numbers so that the FMU state stores exactly what
//! a master reads (a restored state reads back bit-identically without re-evaluating the model).

use crate::initial::TrimInfo;
use crate::vr;
use uh60::vehicle::{VehicleOutputs, VehicleState};

const fn is_real_output_variable(v: &fmi2::Variable) -> bool {
    matches!(v.ty, fmi2::VarType::Real) && matches!(v.causality, fmi2::Causality::Output)
}

/// Number of Real outputs (counted in the model description at compile time).
pub const N_REAL_OUTPUTS: usize = {
    let mut n = 0;
    let mut i = 0;
    while i < crate::VARIABLES.len() {
        if is_real_output_variable(&crate::VARIABLES[i]) {
            n += 1;
        }
        i += 1;
    }
    n
};

/// One past the largest value reference of the model.
const VR_END: usize = {
    let mut end = 0;
    let mut i = 0;
    while i < crate::VARIABLES.len() {
        let vr = crate::VARIABLES[i].vr as usize;
        if vr + 1 > end {
            end = vr + 1;
        }
        i += 1;
    }
    end
};

/// Slot of each value reference in [`Published::reals`] (`u16::MAX`: not a Real output).
const SLOTS: [u16; VR_END] = {
    let mut slots = [u16::MAX; VR_END];
    let mut k = 0;
    let mut i = 0;
    while i < crate::VARIABLES.len() {
        let v = &crate::VARIABLES[i];
        if is_real_output_variable(v) {
            slots[v.vr as usize] = k;
            k += 1;
        }
        i += 1;
    }
    slots
};

/// The slot of a Real output in [`Published::reals`].
#[must_use]
pub fn slot(vr: u32) -> Option<usize> {
    match SLOTS.get(vr as usize) {
        Some(&s) if s != u16::MAX => Some(usize::from(s)),
        _ => None,
    }
}

/// Whether `vr` is one of the Real outputs.
#[must_use]
pub fn is_real_output(vr: u32) -> bool {
    slot(vr).is_some()
}

/// Every output value at one instant.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Published {
    pub reals: [f64; N_REAL_OUTPUTS],
    pub trim_converged: bool,
    pub trim_iterations: i32,
    pub radius_clamped: bool,
    pub flap_stop_hit: bool,
}

impl Default for Published {
    fn default() -> Self {
        Self {
            reals: [0.0; N_REAL_OUTPUTS],
            trim_converged: false,
            trim_iterations: 0,
            radius_clamped: false,
            flap_stop_hit: false,
        }
    }
}

impl Published {
    /// The Real output with this value reference, if it is one.
    #[must_use]
    pub fn real(&self, vr: u32) -> Option<f64> {
        slot(vr).map(|i| self.reals[i])
    }

    fn put(&mut self, vr: u32, value: f64) {
        // Every caller passes a Real output's value reference (checked by the tests over VARIABLES).
        if let Some(i) = slot(vr) {
            self.reals[i] = value;
        }
    }

    /// Fills every output from the state `x`, the library's outputs `o` at that state, and the trim.
    pub fn fill(&mut self, x: &VehicleState, o: &VehicleOutputs, trim: &TrimInfo) {
        let b = &x.body;
        let r = &x.rotor;
        for (vr, v) in [
            (vr::BODY_U, b.u),
            (vr::BODY_V, b.v),
            (vr::BODY_W, b.w),
            (vr::BODY_P, b.p),
            (vr::BODY_Q, b.q),
            (vr::BODY_R, b.r),
            (vr::EULER_PHI, b.phi),
            (vr::EULER_THETA, b.theta),
            (vr::EULER_PSI, b.psi),
            (vr::POSITION_NORTH, b.north_m),
            (vr::POSITION_EAST, b.east_m),
            (vr::POSITION_DOWN, b.down_m),
            (vr::ALTITUDE, o.altitude_m),
            (
                vr::GROUND_SPEED_LONGITUDINAL,
                o.ground_speed_longitudinal_m_per_s,
            ),
            (vr::GROUND_SPEED_LATERAL, o.ground_speed_lateral_m_per_s),
            (vr::GROUND_SPEED_VERTICAL, o.vertical_speed_up_m_per_s),
            (vr::AIR_SPEED, o.airspeed_m_per_s),
            (vr::AIR_ALPHA, o.alpha_rad),
            (vr::AIR_BETA, o.beta_rad),
            (vr::AIR_DENSITY, o.density_kg_per_m3),
            (vr::LOAD_FACTOR, o.load_factor),
            (vr::BODY_SPECIFIC_FORCE_X, o.specific_force_body_m_per_s2.x),
            (vr::BODY_SPECIFIC_FORCE_Y, o.specific_force_body_m_per_s2.y),
            (vr::BODY_SPECIFIC_FORCE_Z, o.specific_force_body_m_per_s2.z),
            (vr::BODY_P_DOT, o.omega_dot_body_rad_per_s2.x),
            (vr::BODY_Q_DOT, o.omega_dot_body_rad_per_s2.y),
            (vr::BODY_R_DOT, o.omega_dot_body_rad_per_s2.z),
            (vr::ROTOR_OMEGA, x.engine.omega_rad_per_s),
            (vr::ROTOR_OMEGA_DOT, o.rotor_speed_dot_rad_per_s2),
            (vr::ROTOR_AZIMUTH, r.psi),
            (vr::ROTOR_RADIUS_ACTUAL, o.radius_m),
            (vr::ROTOR_RADIUS_RATE, o.radius_dot_m_per_s),
            (vr::ROTOR_THRUST, o.thrust_n),
            (vr::ROTOR_TORQUE, o.torque_nm),
            (vr::ROTOR_POWER_INDUCED, o.power_induced_w),
            (vr::ROTOR_POWER_PROFILE, o.power_profile_w),
            (vr::ROTOR_POWER_TOTAL, o.power_total_w),
            (vr::ROTOR_CT, o.ct),
            (vr::ROTOR_THETA0, o.theta0_rad),
            (vr::ROTOR_THETA1S, o.theta1s_rad),
            (vr::ROTOR_THETA1C, o.theta1c_rad),
            (vr::ROTOR_BETA0, o.beta0_rad),
            (vr::ROTOR_BETA1S, o.beta1s_rad),
            (vr::ROTOR_BETA1C, o.beta1c_rad),
            (vr::ROTOR_BETAD, o.betad_rad),
            (vr::ROTOR_BETA0_DOT, o.beta0_dot_rad_per_s),
            (vr::ROTOR_BETA1S_DOT, o.beta1s_dot_rad_per_s),
            (vr::ROTOR_BETA1C_DOT, o.beta1c_dot_rad_per_s),
            (vr::ROTOR_BETAD_DOT, o.betad_dot_rad_per_s),
            (vr::ROTOR_BLADE1_BETA, r.beta[0]),
            (vr::ROTOR_BLADE2_BETA, r.beta[1]),
            (vr::ROTOR_BLADE3_BETA, r.beta[2]),
            (vr::ROTOR_BLADE4_BETA, r.beta[3]),
            (vr::ROTOR_BLADE1_BETA_DOT, r.beta_dot[0]),
            (vr::ROTOR_BLADE2_BETA_DOT, r.beta_dot[1]),
            (vr::ROTOR_BLADE3_BETA_DOT, r.beta_dot[2]),
            (vr::ROTOR_BLADE4_BETA_DOT, r.beta_dot[3]),
            (vr::ROTOR_LAMBDA0, r.lambda[0]),
            (vr::ROTOR_LAMBDA1S, r.lambda[1]),
            (vr::ROTOR_LAMBDA1C, r.lambda[2]),
            (vr::ROTOR_INDUCED_VELOCITY, o.induced_velocity_m_per_s),
            (vr::ROTOR_WAKE_SKEW, o.wake_skew_rad),
            (vr::TAIL_ROTOR_THETA0, o.theta0_tr_rad),
            (vr::TAIL_ROTOR_BLADE_PITCH, o.tail_rotor_blade_pitch_rad),
            (vr::TAIL_ROTOR_THRUST, o.tail_rotor_thrust_n),
            (vr::TAIL_ROTOR_TORQUE, o.tail_rotor_torque_nm),
            (vr::TAIL_ROTOR_POWER, o.tail_rotor_power_w),
            (vr::STABILATOR_INCIDENCE, o.stabilator_incidence_rad),
            (vr::ENGINE_TORQUE, x.engine.engine_torque_nm),
            (vr::ENGINE_POWER, o.engine_power_w),
            (vr::ENGINE_FUEL_FLOW, x.engine.fuel_flow_kg_per_s),
            (vr::DRIVETRAIN_LOAD_TORQUE, o.load_torque_nm),
            (vr::MASS_AIRFRAME, o.airframe_mass_kg),
        ] {
            self.put(vr, v);
        }
        self.radius_clamped = o.radius_clamped;
        self.flap_stop_hit = o.flap_stop_hit;
        self.fill_trim(trim);
    }

    /// The radius and radius rate the rotor uses at this instant.
    pub fn set_radius(&mut self, radius_m: f64, rate_m_per_s: f64) {
        self.put(vr::ROTOR_RADIUS_ACTUAL, radius_m);
        self.put(vr::ROTOR_RADIUS_RATE, rate_m_per_s);
    }

    /// The trim outputs alone (they change only when the FMU trims).
    pub fn fill_trim(&mut self, t: &TrimInfo) {
        for (vr, v) in [
            (vr::TRIM_STICK_LATERAL, t.sticks_pct.lateral),
            (vr::TRIM_STICK_LONGITUDINAL, t.sticks_pct.longitudinal),
            (vr::TRIM_STICK_COLLECTIVE, t.sticks_pct.collective),
            (vr::TRIM_PEDAL, t.sticks_pct.pedal),
            (vr::TRIM_THROTTLE, t.sticks_pct.throttle),
            (vr::TRIM_PHI, t.phi_rad),
            (vr::TRIM_THETA, t.theta_rad),
            (vr::TRIM_BODY_U, t.body[0]),
            (vr::TRIM_BODY_V, t.body[1]),
            (vr::TRIM_BODY_W, t.body[2]),
            (vr::TRIM_BODY_P, t.body[3]),
            (vr::TRIM_BODY_Q, t.body[4]),
            (vr::TRIM_BODY_R, t.body[5]),
            (vr::TRIM_ROTOR_RADIUS, t.radius_m),
            (vr::TRIM_RESIDUAL, t.residual),
        ] {
            self.put(vr, v);
        }
        self.trim_converged = t.converged;
        self.trim_iterations = t.iterations;
    }
}
