//! The assembled vehicle as a [`FlightModel`]: conversions between the flat state and the
//! vehicle's own types; no physics here.

use super::model::{
    Atmosphere, FlightModel, FlightState, HubAcceleration, Inputs, Observed, ENGINE_LEN,
};
use crate::engine::EngineState;
use crate::rigid_body::BodyState;
use crate::vehicle::{AccelEstimate, Controls, Environment, RotorModel, Vehicle, VehicleState};
use crate::Vec3;

fn to_vehicle(x: &FlightState) -> VehicleState {
    VehicleState {
        body: BodyState::from_array(&x.body),
        rotor: x.rotor,
        engine: EngineState::from_array(&x.engine),
    }
}

fn from_vehicle(x: &VehicleState) -> FlightState {
    FlightState {
        body: x.body.to_array(),
        rotor: x.rotor,
        engine: x.engine.to_array(),
    }
}

impl FlightState {
    /// The vehicle's own state type.
    pub fn to_vehicle_state(&self) -> VehicleState {
        to_vehicle(self)
    }

    /// The flat state of the vehicle's own state type (the inverse of
    /// [`Self::to_vehicle_state`]).
    pub fn from_vehicle_state(x: &VehicleState) -> Self {
        from_vehicle(x)
    }
}

impl Inputs {
    /// The vehicle's control type (radius rate zero: trim is steady).
    pub fn to_controls(&self) -> Controls {
        Controls {
            sticks: self.sticks,
            radius_m: self.radius_m,
            radius_dot_m_per_s: 0.0,
        }
    }
}

impl<R: RotorModel> FlightModel for Vehicle<R> {
    fn derivatives(
        &self,
        x: &FlightState,
        u: &Inputs,
        atmosphere: &Atmosphere,
        acceleration: &HubAcceleration,
    ) -> (FlightState, Observed) {
        let env = Environment {
            altitude_m: atmosphere.altitude_m,
            temperature_offset_k: atmosphere.temperature_offset_k,
            wind_ned_m_per_s: Vec3::zeros(),
        };
        let acc = AccelEstimate {
            omega_dot_body_rad_per_s2: acceleration.omega_dot_body_rad_per_s2,
            specific_force_body_m_per_s2: acceleration.specific_force_body_m_per_s2,
            rotor_omega_dot_rad_per_s2: acceleration.rotor_omega_dot_rad_per_s2,
        };
        let (dx, o) = Vehicle::derivatives(self, &to_vehicle(x), &u.to_controls(), &env, &acc);
        let observed = Observed {
            theta0_rad: o.theta0_rad,
            theta1s_rad: o.theta1s_rad,
            theta1c_rad: o.theta1c_rad,
            theta0_tr_rad: o.theta0_tr_rad,
            thrust_n: o.thrust_n,
            torque_nm: o.torque_nm,
            power_induced_w: o.power_induced_w,
            power_profile_w: o.power_profile_w,
            power_total_w: o.power_total_w,
            tail_thrust_n: o.tail_rotor_thrust_n,
            tail_power_w: o.tail_rotor_power_w,
            load_power_w: o.load_torque_nm * o.rotor_speed_rad_per_s,
            omega_dot_body_rad_per_s2: o.omega_dot_body_rad_per_s2.into(),
            specific_force_body_m_per_s2: o.specific_force_body_m_per_s2.into(),
            radius_clamped: o.radius_clamped,
            flap_stop_hit: o.flap_stop_hit,
        };
        (from_vehicle(&dx), observed)
    }

    fn nominal_rotor_speed_rad_per_s(&self) -> f64 {
        self.rotor_layout().omega_nominal_rad_per_s
    }

    fn engine_guess(&self) -> ([f64; ENGINE_LEN], f64) {
        // About the study's 40 kt power (1,200 hp main rotor plus tail rotor and accessories).
        self.engine_for_load(
            self.nominal_rotor_speed_rad_per_s(),
            1400.0 * crate::units::HP_TO_W,
        )
    }

    fn engine_for_load(&self, omega_rad_per_s: f64, load_power_w: f64) -> ([f64; ENGINE_LEN], f64) {
        let e = self.engine().steady_state(omega_rad_per_s, load_power_w);
        (
            e.to_array(),
            self.engine().throttle_for_power_pct(load_power_w),
        )
    }

    fn power_available_w(&self, _atmosphere: &Atmosphere) -> Option<f64> {
        // The engine model has no altitude or temperature lapse: its full-throttle power is the
        // same in every atmosphere.
        let e = self.engine();
        Some(e.steady_power_w(e.fuel_max_kg_per_s))
    }

    fn describe(&self) -> Vec<(String, f64)> {
        let c = self.config();
        vec![
            ("gross_weight_kg".into(), c.gross_weight_kg),
            ("cg_fs_in".into(), c.cg_fs_in),
            ("cg_wl_in".into(), c.cg_wl_in),
        ]
    }
}
