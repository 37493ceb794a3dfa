//! Parameter and input values as the master set them, each checked finite on the way in, and the
//! library objects built from them (vehicle configuration, environment, trim request).

use crate::{start, vr};
use fmi2::ModelError;
use uh60::units::IN_TO_M;
use uh60::vehicle::{BladeKind, Controls, Environment, VehicleConfig};
use uh60::Sticks;
use uh60::Vec3;

/// The wind inputs (air velocity over the ground at the c.g., north-east-down), as last set by
/// the master. Kept apart from the pilot inputs: the trim replaces those, never the wind.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct WindInput {
    pub ned_m_per_s: [f64; 3],
}

impl WindInput {
    #[must_use]
    pub fn from_start_values() -> Self {
        Self {
            ned_m_per_s: [start::WIND_NORTH, start::WIND_EAST, start::WIND_DOWN],
        }
    }

    #[must_use]
    pub fn ned(&self) -> Vec3 {
        Vec3::from(self.ned_m_per_s)
    }
}

/// The five pilot inputs and the radius, as last set by the master.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct InputValues {
    pub sticks: Sticks,
    pub radius_m: f64,
}

impl InputValues {
    /// Vehicle controls at a radius and radius rate (already clamped by the caller).
    #[must_use]
    pub fn controls(&self, radius_m: f64, radius_dot_m_per_s: f64) -> Controls {
        Controls {
            sticks: self.sticks,
            radius_m,
            radius_dot_m_per_s,
        }
    }

    pub(crate) fn as_array(&self) -> [f64; 6] {
        let [lateral, longitudinal, collective, pedal, throttle] = self.sticks.into_array();
        [
            lateral,
            longitudinal,
            collective,
            pedal,
            throttle,
            self.radius_m,
        ]
    }

    pub(crate) fn from_array(a: &[f64; 6]) -> Self {
        Self {
            sticks: Sticks::from_array(std::array::from_fn(|k| a[k])),
            radius_m: a[5],
        }
    }
}

/// Untrimmed start values (`initial.*`), used when `trim.enabled` is false.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct InitialValues {
    pub u_m_per_s: f64,
    pub v_m_per_s: f64,
    pub w_m_per_s: f64,
    pub p_rad_per_s: f64,
    pub q_rad_per_s: f64,
    pub r_rad_per_s: f64,
    pub phi_rad: f64,
    pub theta_rad: f64,
    pub omega_rad_per_s: f64,
    pub beta0_rad: f64,
    pub lambda0: f64,
    pub fuel_flow_kg_per_s: f64,
    pub engine_torque_nm: f64,
}

/// Every parameter (the fixed part of an experiment).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Parameters {
    pub airspeed_m_per_s: f64,
    pub flight_path_angle_rad: f64,
    pub heading_rad: f64,
    pub sideslip_rad: f64,
    pub turn_rate_rad_per_s: f64,
    pub altitude_m: f64,
    pub trim_radius_m: f64,
    pub gross_weight_kg: f64,
    pub cg_station_m: f64,
    pub cg_waterline_m: f64,
    pub cg_buttline_m: f64,
    pub temperature_offset_k: f64,
    pub sub_step_s: f64,
    pub trim_enabled: bool,
    /// Integrate the engine and rotor speed (false: held, an ideal governor).
    pub engine_enabled: bool,
    /// The main-rotor blade (`rotor.blade`).
    pub blade: BladeKind,
    /// Keller's static wake curvature in the main rotor's inflow (`rotor.wakeCurvature`).
    pub wake_curvature: bool,
    pub initial: InitialValues,
}

/// Number of Real parameters (the state bytes store them in `Parameters::reals` order).
pub const N_REAL_PARAMETERS: usize = 25;

impl Parameters {
    #[must_use]
    pub fn from_start_values() -> Self {
        Self {
            airspeed_m_per_s: start::TRIM_AIRSPEED,
            flight_path_angle_rad: start::TRIM_FLIGHT_PATH_ANGLE,
            heading_rad: start::TRIM_HEADING,
            sideslip_rad: start::TRIM_SIDESLIP,
            turn_rate_rad_per_s: start::TRIM_TURN_RATE,
            altitude_m: start::TRIM_ALTITUDE,
            trim_radius_m: start::TRIM_RADIUS,
            gross_weight_kg: start::MASS_GROSS_WEIGHT,
            cg_station_m: start::MASS_CG_STATION,
            cg_waterline_m: start::MASS_CG_WATERLINE,
            cg_buttline_m: start::MASS_CG_BUTTLINE,
            temperature_offset_k: start::ENVIRONMENT_TEMPERATURE_OFFSET,
            sub_step_s: start::INTEGRATION_SUB_STEP,
            trim_enabled: start::TRIM_ENABLED,
            engine_enabled: start::ENGINE_ENABLED,
            blade: BladeKind::from_fmi_value(start::ROTOR_BLADE)
                .expect("rotor.blade's start value is a blade kind (tested)"),
            wake_curvature: start::ROTOR_WAKE_CURVATURE,
            initial: InitialValues {
                u_m_per_s: start::INITIAL_U,
                v_m_per_s: start::INITIAL_V,
                w_m_per_s: start::INITIAL_W,
                p_rad_per_s: start::INITIAL_P,
                q_rad_per_s: start::INITIAL_Q,
                r_rad_per_s: start::INITIAL_R,
                phi_rad: start::INITIAL_PHI,
                theta_rad: start::INITIAL_THETA,
                omega_rad_per_s: start::INITIAL_OMEGA,
                beta0_rad: start::INITIAL_BETA0,
                lambda0: start::INITIAL_LAMBDA0,
                fuel_flow_kg_per_s: start::INITIAL_FUEL_FLOW,
                engine_torque_nm: start::INITIAL_ENGINE_TORQUE,
            },
        }
    }

    /// Checks a Real parameter's value before it is set (every Real parameter names its field
    /// in the table): finite; positive for the weight, the sub-step and the trim radius; a
    /// non-negative airspeed.
    ///
    /// # Errors
    /// The refusal, naming the parameter; nothing changes.
    pub fn check_real(vr: u32, value: f64) -> Result<(), ModelError> {
        if !value.is_finite() {
            return Err(ModelError::Error(format!(
                "{} = {value} refused: not finite",
                crate::name_of(vr)
            )));
        }
        let positive = matches!(
            vr,
            vr::MASS_GROSS_WEIGHT | vr::INTEGRATION_SUB_STEP | vr::TRIM_RADIUS
        );
        if positive && value <= 0.0 {
            return Err(ModelError::Error(format!(
                "{} = {value} refused: must be positive",
                crate::name_of(vr)
            )));
        }
        if vr == vr::TRIM_AIRSPEED && value < 0.0 {
            return Err(ModelError::Error(format!(
                "trim.airspeed = {value} refused: must not be negative"
            )));
        }
        Ok(())
    }

    /// Sets `rotor.blade`; a value that names no blade is refused with the accepted values and
    /// nothing changes.
    pub fn set_blade(&mut self, value: i32) -> Result<(), ModelError> {
        let kind = BladeKind::from_fmi_value(value).ok_or_else(|| {
            ModelError::Error(format!(
                "rotor.blade = {value} refused: 1 (UH-60A baseline blade) or 2 (variable-span blade)"
            ))
        })?;
        self.blade = kind;
        Ok(())
    }

    /// The Real parameters in a fixed order (state bytes).
    pub(crate) fn reals(&self) -> [f64; N_REAL_PARAMETERS] {
        let i = &self.initial;
        [
            self.airspeed_m_per_s,
            self.flight_path_angle_rad,
            self.heading_rad,
            self.sideslip_rad,
            self.turn_rate_rad_per_s,
            self.altitude_m,
            self.trim_radius_m,
            self.gross_weight_kg,
            self.cg_station_m,
            self.cg_waterline_m,
            self.cg_buttline_m,
            self.temperature_offset_k,
            i.u_m_per_s,
            i.v_m_per_s,
            i.w_m_per_s,
            i.p_rad_per_s,
            i.q_rad_per_s,
            i.r_rad_per_s,
            i.phi_rad,
            i.theta_rad,
            i.omega_rad_per_s,
            i.beta0_rad,
            i.lambda0,
            i.fuel_flow_kg_per_s,
            i.engine_torque_nm,
        ]
    }

    pub(crate) fn from_reals(
        a: &[f64; N_REAL_PARAMETERS],
        sub_step_s: f64,
        trim_enabled: bool,
        engine_enabled: bool,
        blade: BladeKind,
        wake_curvature: bool,
    ) -> Self {
        Self {
            airspeed_m_per_s: a[0],
            flight_path_angle_rad: a[1],
            heading_rad: a[2],
            sideslip_rad: a[3],
            turn_rate_rad_per_s: a[4],
            altitude_m: a[5],
            trim_radius_m: a[6],
            gross_weight_kg: a[7],
            cg_station_m: a[8],
            cg_waterline_m: a[9],
            cg_buttline_m: a[10],
            temperature_offset_k: a[11],
            sub_step_s,
            trim_enabled,
            engine_enabled,
            blade,
            wake_curvature,
            initial: InitialValues {
                u_m_per_s: a[12],
                v_m_per_s: a[13],
                w_m_per_s: a[14],
                p_rad_per_s: a[15],
                q_rad_per_s: a[16],
                r_rad_per_s: a[17],
                phi_rad: a[18],
                theta_rad: a[19],
                omega_rad_per_s: a[20],
                beta0_rad: a[21],
                lambda0: a[22],
                fuel_flow_kg_per_s: a[23],
                engine_torque_nm: a[24],
            },
        }
    }

    /// The study configuration with this gross weight, CG, blade and inflow (inertias of the
    /// study set),
    /// with the engine integrated or held as `engine.enabled` says.
    #[must_use]
    pub fn vehicle_config(&self) -> VehicleConfig {
        let mut c = self.trim_config();
        c.components.engine = self.engine_enabled;
        c
    }

    /// The configuration the trim uses: always with the engine, so that the trim finds the
    /// throttle and engine equilibrium whether or not the run integrates them.
    #[must_use]
    pub fn trim_config(&self) -> VehicleConfig {
        let mut c = VehicleConfig::study();
        c.gross_weight_kg = self.gross_weight_kg;
        c.cg_fs_in = self.cg_station_m / IN_TO_M;
        c.cg_wl_in = self.cg_waterline_m / IN_TO_M;
        c.cg_bl_in = self.cg_buttline_m / IN_TO_M;
        c.blade = self.blade;
        c.wake_curvature = self.wake_curvature;
        c
    }

    /// The air at the trim altitude (the NED origin) with the temperature offset, in `wind`.
    #[must_use]
    pub fn environment(&self, wind: &WindInput) -> Environment {
        Environment {
            altitude_m: self.altitude_m,
            temperature_offset_k: self.temperature_offset_k,
            wind_ned_m_per_s: wind.ned(),
        }
    }
}

impl InputValues {
    #[must_use]
    pub fn from_start_values() -> Self {
        Self {
            sticks: Sticks::new(
                start::STICK_LATERAL,
                start::STICK_LONGITUDINAL,
                start::STICK_COLLECTIVE,
                start::PEDAL,
                start::THROTTLE,
            ),
            radius_m: start::ROTOR_RADIUS,
        }
    }
}

/// Checks an input's value (a stick, the radius, the wind) before it is set: a NaN or infinite
/// value is refused and nothing changes.
///
/// # Errors
/// The refusal, naming the input.
pub fn check_input(vr: u32, value: f64) -> Result<(), ModelError> {
    if value.is_finite() {
        Ok(())
    } else {
        Err(ModelError::Error(format!(
            "input {} = {value} refused: not finite (state unchanged)",
            crate::name_of(vr)
        )))
    }
}
