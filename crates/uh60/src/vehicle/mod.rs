//! The assembled vehicle: rigid body + main rotor + tail rotor + fuselage + empennage + engine,
//! with the mixer; the state vector, its derivative and the outputs, and a fixed-step RK4.
//!
//! State vector (the study's eq. 2 with the rotor azimuth and the individual blades), SI:
//! `[u v w p q r phi theta psi x_north y_east z_down | psi_rotor beta_1..4 beta_dot_1..4
//!   lambda0 lambda1s lambda1c | Omega chi_f Q_e]`, laid out once in [`crate::state`].
//!
//! Position and altitude: the NED origin is at the reference altitude `Environment::altitude_m`,
//! so the altitude is `altitude_m - down_m`, and ISA is evaluated there.
//!
//! Hub-motion terms: the blade flap equations need the hub's angular and linear acceleration,
//! which depend on the loads the rotor itself produces. Solving that algebraic loop at every
//! evaluation would cost a second rotor pass; GenHel instead feeds the previous evaluation's body
//! accelerations. The pure `derivatives` therefore takes an [`AccelEstimate`] argument; `step`
//! updates it from each stage's derivative; the trim passes the steady value (zero angular
//! acceleration, 1 g specific force, zero rotor-speed rate: exact at a trim point), and the
//! linearisation closes the loop (`crate::linearize`: the body accelerations and the rotor-speed
//! rate the rotor sees are those of the same evaluation).
//!
//! Mass: the gross weight includes the main-rotor blades; the rotor's hub loads carry the blade
//! inertial and gravity loads (the contract of `crate::rotor`), so the 6-DOF body is the airframe
//! alone: `m = m_gross - N_b m_blade(R)` with the airframe inertias (blades excluded, as GenHel).

use crate::data::DataError;
use crate::empennage::Empennage;
use crate::engine::{Engine, EngineState};
use crate::fuselage::Fuselage;
use crate::interference::Interference;
use crate::loads::{Loads, Vec3};
use crate::mass::{MassProperties, PROJECT_AIRFRAME_ESTIMATES};
use crate::mixer::Mixer;
pub use crate::morphing::BladeKind;
use crate::rigid_body::{BodyState, RigidBody};
use crate::rotor::{MainRotor, RotorInputs, RotorOutput, RotorState};
use crate::state;
use crate::tail_rotor::TailRotor;
use crate::units::{G0_M_PER_S2, HP_TO_W, SLUG_FT2_TO_KG_M2};
use crate::Sticks;
use serde::Deserialize;

mod stages;

/// Default integration step, s: a rotor azimuth step of 11.6 deg at 27 rad/s, from the
/// convergence study in `docs/airframe.md` (`tests/vehicle_step_convergence.rs`).
pub const DEFAULT_STEP_S: f64 = 0.0075;

/// Where the main rotor sits and how it turns (what the assembly needs of its geometry).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RotorLayout {
    /// Fuselage station of the hub centre, in (positive aft).
    pub hub_fs_in: f64,
    /// Buttline of the hub centre, in (positive right).
    pub hub_bl_in: f64,
    /// Waterline of the hub centre, in (positive up).
    pub hub_wl_in: f64,
    /// Nominal rotor speed Omega, rad/s (UH-60A: 27, 258 rpm).
    pub omega_nominal_rad_per_s: f64,
    /// Radius of the baseline (unmorphed) blade, m (26.83 ft); a non-finite radius input falls
    /// back to it.
    pub baseline_radius_m: f64,
    /// Smallest radius R_span of the morphing range, m (22.8 ft); inputs below are clamped.
    pub radius_min_m: f64,
    /// Largest radius R_span of the morphing range, m (31.5 ft); inputs above are clamped.
    pub radius_max_m: f64,
    /// Number of blades (4).
    pub number_of_blades: usize,
    /// Up flap-stop angle, rad (positive): [`VehicleOutputs::flap_stop_hit`] is raised at or
    /// beyond it.
    pub flap_stop_up_rad: f64,
    /// Down flap-stop angle, rad (negative): [`VehicleOutputs::flap_stop_hit`] is raised at or
    /// below it.
    pub flap_stop_down_rad: f64,
}

impl RotorLayout {
    /// The rotor has one radius (the baseline blade): no span range.
    #[must_use]
    pub fn is_fixed_span(&self) -> bool {
        self.radius_min_m == self.radius_max_m
    }
}

/// What the assembly needs of a main-rotor model (the contract of `crate::rotor`).
pub trait RotorModel {
    /// Hub position, rotor speed and span range.
    fn layout(&self) -> RotorLayout;
    /// Pure evaluation: state derivative and loads (see `crate::rotor`).
    fn evaluate(&self, x: &RotorState, u: &RotorInputs) -> RotorOutput;
    /// Polar inertia of all blades about the shaft at a span, kg m^2.
    fn polar_inertia_kg_m2(&self, radius_m: f64) -> f64;
    /// Rate of that inertia while the span changes at `radius_dot_m_per_s`, kg m^2/s (the drive
    /// train's `-dJ/dt Omega` torque): by default a central difference over 1 mm of span times the
    /// span rate, zero at a fixed span.
    fn polar_inertia_rate_kg_m2_per_s(&self, radius_m: f64, radius_dot_m_per_s: f64) -> f64 {
        const DR_M: f64 = 1e-3;
        if radius_dot_m_per_s != 0.0 {
            (self.polar_inertia_kg_m2(radius_m + DR_M) - self.polar_inertia_kg_m2(radius_m - DR_M))
                / (2.0 * DR_M)
                * radius_dot_m_per_s
        } else {
            0.0
        }
    }
    /// Mass of one blade at a span, kg.
    fn blade_mass_kg(&self, radius_m: f64) -> f64;
}

/// Which components contribute loads (a test configuration can switch them off).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Components {
    /// Main-rotor hub loads (when false the rotor is not evaluated, its azimuth still turns at
    /// Omega and its wash on the airframe is zero).
    pub main_rotor: bool,
    /// Tail-rotor loads and torque.
    pub tail_rotor: bool,
    /// Fuselage aerodynamic loads.
    pub fuselage: bool,
    /// Stabilator and fin loads.
    pub empennage: bool,
    /// Integrate rotor speed, fuel flow and engine torque; when false they are held constant.
    pub engine: bool,
}

impl Default for Components {
    fn default() -> Self {
        Self {
            main_rotor: true,
            tail_rotor: true,
            fuselage: true,
            empennage: true,
            engine: true,
        }
    }
}

/// Configuration of one vehicle.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct VehicleConfig {
    /// Gross mass including the main-rotor blades, kg.
    pub gross_weight_kg: f64,
    /// CG fuselage station, in (positive aft).
    pub cg_fs_in: f64,
    /// CG waterline, in (positive up).
    pub cg_wl_in: f64,
    /// CG buttline, in (positive right).
    pub cg_bl_in: f64,
    /// Airframe roll inertia Ixx about the CG, body axes (main-rotor blades excluded), kg m^2.
    pub ixx_kg_m2: f64,
    /// Airframe pitch inertia Iyy about the CG (blades excluded), kg m^2.
    pub iyy_kg_m2: f64,
    /// Airframe yaw inertia Izz about the CG (blades excluded), kg m^2.
    pub izz_kg_m2: f64,
    /// Airframe product of inertia Ixz = integral of x z dm about the CG (blades excluded),
    /// kg m^2 (see [`RigidBody::new`]).
    pub ixz_kg_m2: f64,
    /// Drive-train polar inertia other than the main-rotor blades, referred to the rotor, kg m^2.
    pub drivetrain_inertia_kg_m2: f64,
    /// Accessory and transmission-loss power, W.
    pub accessory_power_w: f64,
    /// Load switches.
    pub components: Components,
    /// The main-rotor blade [`Vehicle::new`] builds the rotor with (a rotor given to
    /// [`Vehicle::with_rotor`] flies its own).
    pub blade: BladeKind,
    /// Keller's static wake curvature in the inflow of the main rotor [`Vehicle::new`] builds,
    /// K_R = [`crate::rotor::inflow::KELLER_HOVER_KR`] (false: plain Pitt-Peters, the default; a
    /// rotor given to [`Vehicle::with_rotor`] keeps its own inflow).
    pub wake_curvature: bool,
}

#[derive(Deserialize)]
struct Drivetrain {
    non_blade_inertia_ref_main_rotor_slug_ft2: f64,
    accessory_power_hp: f64,
}
#[derive(Deserialize)]
struct Estimates {
    drivetrain: Drivetrain,
}

impl VehicleConfig {
    fn from_mass(m: Result<MassProperties, DataError>, blade: BladeKind) -> Self {
        // The embedded data files are part of the build and tested; a parse failure here is a
        // build defect, caught by the test suite, not a run-time condition.
        let m = m.expect("embedded mass data");
        let e: Estimates = toml::from_str(PROJECT_AIRFRAME_ESTIMATES).expect("embedded estimates");
        Self {
            gross_weight_kg: m.gross_mass_kg,
            cg_fs_in: m.cg_fs_in,
            cg_wl_in: m.cg_wl_in,
            cg_bl_in: m.cg_bl_in,
            ixx_kg_m2: m.ixx_kg_m2,
            iyy_kg_m2: m.iyy_kg_m2,
            izz_kg_m2: m.izz_kg_m2,
            ixz_kg_m2: m.ixz_kg_m2,
            drivetrain_inertia_kg_m2: e.drivetrain.non_blade_inertia_ref_main_rotor_slug_ft2
                * SLUG_FT2_TO_KG_M2,
            accessory_power_w: e.drivetrain.accessory_power_hp * HP_TO_W,
            components: Components::default(),
            blade,
            wake_curvature: false,
        }
    }
    /// The study: 18,300 lb at the GenHel CG (project estimate, `data/project_airframe_estimates.toml`),
    /// the variable-span blade.
    #[must_use]
    pub fn study() -> Self {
        Self::from_mass(MassProperties::study_18300(), BladeKind::Morphing)
    }
    /// TM-85890 Table 1: 16,400 lb, CG FS 360.4 / WL 247.2, GenHel's aircraft: the UH-60A
    /// baseline blade.
    #[must_use]
    pub fn genhel_16400() -> Self {
        Self::from_mass(MassProperties::tm85890_16400(), BladeKind::Baseline)
    }
    /// J-GenHel: 16,000 lb, CG FS 358.0 / WL 248.2, the UH-60A baseline blade.
    #[must_use]
    pub fn genhel_16000() -> Self {
        Self::from_mass(MassProperties::genhel_16000(), BladeKind::Baseline)
    }
}

/// The air the vehicle flies in.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Environment {
    /// Altitude of the NED origin (start / reference), m; ISA is evaluated at `altitude_m - down_m`.
    pub altitude_m: f64,
    /// ISA temperature offset, K.
    pub temperature_offset_k: f64,
    /// Wind (air velocity over the ground), NED, m/s.
    pub wind_ned_m_per_s: Vec3,
}

impl Environment {
    /// Sea-level standard day, no wind.
    #[must_use]
    pub fn sea_level() -> Self {
        Self {
            altitude_m: 0.0,
            temperature_offset_k: 0.0,
            wind_ned_m_per_s: Vec3::zeros(),
        }
    }
}

/// Pilot / controller inputs.
#[derive(Debug, Clone, Copy, PartialEq, Default, serde::Serialize, serde::Deserialize)]
pub struct Controls {
    /// Stick positions and throttle, % (see `crate::mixer` for the directions, `crate::engine`
    /// for the throttle).
    #[serde(flatten)]
    pub sticks: Sticks,
    /// Morphing input: main-rotor radius R_span, m (clamped to the span range inside, see
    /// [`Vehicle::clamp_radius`]).
    pub radius_m: f64,
    /// Rate of the radius input, m/s (positive extending; zeroed where it would drive a clamped
    /// radius further out of range).
    pub radius_dot_m_per_s: f64,
}

/// The full state.
#[derive(Debug, Clone, Copy, PartialEq, Default, serde::Serialize, serde::Deserialize)]
pub struct VehicleState {
    /// Rigid-body states: body velocities, rates, Euler angles, NED position (the first 12).
    pub body: BodyState,
    /// Main-rotor states: azimuth, blade flap angles and rates, Pitt-Peters inflow (the next 12).
    pub rotor: RotorState,
    /// Engine and drive-train states: rotor speed Omega, fuel flow chi_f, engine torque Q_e (the
    /// last 3).
    pub engine: EngineState,
}

impl VehicleState {
    /// Number of scalar states ([`state::LEN`]).
    pub const LEN: usize = state::LEN;
    /// State names, in vector order (SI units: [`state::UNITS`]); the layout is [`crate::state`].
    pub const NAMES: [&'static str; Self::LEN] = state::NAMES;

    /// The state as a flat vector, in the order of [`crate::state`].
    #[must_use]
    pub fn to_vec(&self) -> [f64; Self::LEN] {
        let r = &self.rotor;
        let mut x = [0.0; Self::LEN];
        x[state::BODY].copy_from_slice(&self.body.to_array());
        x[state::PSI_ROTOR] = r.psi;
        x[state::BETA].copy_from_slice(&r.beta);
        x[state::BETA_DOT].copy_from_slice(&r.beta_dot);
        x[state::LAMBDA].copy_from_slice(&r.lambda);
        x[state::ENGINE].copy_from_slice(&self.engine.to_array());
        x
    }

    /// The state from a flat vector of at least [`Self::LEN`] values.
    ///
    /// # Panics
    /// If `x` has fewer than [`Self::LEN`] values (use [`Self::try_from_slice`] to get an error).
    #[must_use]
    pub fn from_slice(x: &[f64]) -> Self {
        Self::try_from_slice(x).expect("state vector shorter than VehicleState::LEN")
    }

    /// The state from a flat vector; `None` if it has fewer than [`Self::LEN`] values.
    #[must_use]
    pub fn try_from_slice(x: &[f64]) -> Option<Self> {
        let x: &[f64; Self::LEN] = x.get(..Self::LEN)?.try_into().ok()?;
        let block = |r: std::ops::Range<usize>| &x[r];
        Some(Self {
            body: BodyState::from_array(block(state::BODY).try_into().ok()?),
            rotor: RotorState {
                psi: x[state::PSI_ROTOR],
                beta: block(state::BETA).try_into().ok()?,
                beta_dot: block(state::BETA_DOT).try_into().ok()?,
                lambda: block(state::LAMBDA).try_into().ok()?,
            },
            engine: EngineState::from_array(block(state::ENGINE).try_into().ok()?),
        })
    }
}

/// Body accelerations the rotor's hub-motion terms need (GenHel uses the previous evaluation's);
/// zero angular and 1 g specific force in steady flight (trim).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AccelEstimate {
    /// Body angular acceleration (dp/dt, dq/dt, dr/dt), body axes, rad/s^2.
    pub omega_dot_body_rad_per_s2: Vec3,
    /// Specific force (non-gravitational force over mass) at the CG, body axes, m/s^2.
    pub specific_force_body_m_per_s2: Vec3,
    /// Rotor-speed rate, rad/s^2 (an extension of the contract: the rotor takes it as an input).
    pub rotor_omega_dot_rad_per_s2: f64,
}

impl AccelEstimate {
    /// Steady flight at attitude (phi, theta): zero angular acceleration, the specific force that
    /// balances gravity (1 g up along the NED vertical, in body axes).
    #[must_use]
    pub fn steady(body: &BodyState) -> Self {
        let g_body = body.ned_to_body() * Vec3::new(0.0, 0.0, G0_M_PER_S2);
        Self {
            omega_dot_body_rad_per_s2: Vec3::zeros(),
            specific_force_body_m_per_s2: -g_body,
            rotor_omega_dot_rad_per_s2: 0.0,
        }
    }
}

/// The vehicle evaluated at one state and one set of controls.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Evaluation {
    /// dx/dt in the order of [`VehicleState::to_vec`].
    pub state_dot: [f64; VehicleState::LEN],
    /// The outputs at the same (x, u).
    pub outputs: VehicleOutputs,
}

/// Loads of each component about the CG, body axes.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct LoadBreakdown {
    /// Main-rotor hub loads (aerodynamic and blade inertial, blade weight included) referred to
    /// the CG.
    pub main_rotor: Loads,
    /// Tail-rotor thrust and torque referred to the CG.
    pub tail_rotor: Loads,
    /// Fuselage aerodynamic loads referred to the CG.
    pub fuselage: Loads,
    /// Stabilator aerodynamic loads about the CG.
    pub stabilator: Loads,
    /// Vertical-fin aerodynamic loads about the CG.
    pub fin: Loads,
    /// Gravity on the airframe (blade weight is in the main-rotor hub loads).
    pub gravity: Loads,
    /// Sum of all the above.
    pub total: Loads,
}

/// Everything a user or a controller reads.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct VehicleOutputs {
    // Main rotor.
    /// Main-rotor aerodynamic thrust along the shaft, N (positive up).
    pub thrust_n: f64,
    /// Main-rotor aerodynamic shaft torque the drive train supplies, N m (positive opposes
    /// rotation).
    pub torque_nm: f64,
    /// Main-rotor induced power (from the inflow through the disk), W.
    pub power_induced_w: f64,
    /// Main-rotor profile power (section drag), W.
    pub power_profile_w: f64,
    /// Main-rotor total shaft power Q Omega, W.
    pub power_total_w: f64,
    /// Main-rotor thrust coefficient C_T = T / (rho pi R^2 (Omega R)^2) at the current radius.
    pub ct: f64,
    /// Radius R_span the rotor used (the input after [`Vehicle::clamp_radius`]), m.
    pub radius_m: f64,
    /// Radius rate the rotor used (after the clamp), m/s.
    pub radius_dot_m_per_s: f64,
    /// Main-rotor wake skew angle chi, rad (0 in hover, towards 90 deg edgewise).
    pub wake_skew_rad: f64,
    /// Main-rotor uniform induced velocity lambda0 Omega R at the disk, m/s (positive down
    /// through the disk; 0 with the main rotor switched off).
    pub induced_velocity_m_per_s: f64,
    // Tail rotor.
    /// Tail-rotor thrust (after the fin blockage), N (positive to starboard along the canted
    /// shaft).
    pub tail_rotor_thrust_n: f64,
    /// Tail-rotor shaft torque at the tail-rotor shaft, N m.
    pub tail_rotor_torque_nm: f64,
    /// Tail-rotor shaft power, W.
    pub tail_rotor_power_w: f64,
    /// Tail-rotor blade collective seen by the blades (bias and delta3 included), rad.
    pub tail_rotor_blade_pitch_rad: f64,
    // Controls.
    /// Main-rotor collective pitch theta0 from the mixer, rad (see [`crate::mixer::PitchControls`]).
    pub theta0_rad: f64,
    /// Main-rotor longitudinal cyclic theta1s (sin psi_b coefficient), rad (raised by aft stick).
    pub theta1s_rad: f64,
    /// Main-rotor lateral cyclic theta1c (cos psi_b coefficient), rad (lowered by right stick).
    pub theta1c_rad: f64,
    /// Tail-rotor collective from the mixer, rad.
    pub theta0_tr_rad: f64,
    /// Stabilator incidence from its schedule, rad (trailing edge down positive).
    pub stabilator_incidence_rad: f64,
    // Flapping (multi-blade coordinates) and inflow.
    /// Coning beta0, the mean of the four flap angles, rad (positive up).
    pub beta0_rad: f64,
    /// beta1s, the sin psi_b flapping coefficient, rad (positive: up on the advancing side, disk
    /// tilted left).
    pub beta1s_rad: f64,
    /// beta1c, the cos psi_b flapping coefficient, rad (positive: up over the tail, disk tilted
    /// forward).
    pub beta1c_rad: f64,
    /// Differential (reactionless) flapping betad, the (-1)^k mode, rad.
    pub betad_rad: f64,
    /// d(beta0)/dt, rad/s.
    pub beta0_dot_rad_per_s: f64,
    /// d(beta1s)/dt, rad/s (the multi-blade rate, see [`crate::mbc`]).
    pub beta1s_dot_rad_per_s: f64,
    /// d(beta1c)/dt, rad/s (the multi-blade rate).
    pub beta1c_dot_rad_per_s: f64,
    /// d(betad)/dt, rad/s.
    pub betad_dot_rad_per_s: f64,
    /// Pitt-Peters uniform inflow lambda0, normalised by Omega R_span (positive down through
    /// the disk).
    pub lambda0: f64,
    /// Pitt-Peters sin psi_b inflow harmonic lambda1s, normalised by Omega R_span.
    pub lambda1s: f64,
    /// Pitt-Peters cos psi_b inflow harmonic lambda1c, normalised by Omega R_span.
    pub lambda1c: f64,
    // Air data at the CG.
    /// True airspeed at the CG (body velocity less the wind), m/s.
    pub airspeed_m_per_s: f64,
    /// Angle of attack `atan2(w_air, u_air)` at the CG, rad (positive: air from below).
    pub alpha_rad: f64,
    /// Sideslip angle `asin(v_air / V)` at the CG, rad (positive: air from the right; 0 below
    /// 1e-9 m/s).
    pub beta_rad: f64,
    /// Air density at the current altitude (ISA plus the offset), kg/m^3.
    pub density_kg_per_m3: f64,
    // Motion.
    /// Normal load factor `-f_z / g` (1 in level flight).
    pub load_factor: f64,
    /// Ground speed along the heading (the horizontal NED velocity turned by psi), m/s.
    pub ground_speed_longitudinal_m_per_s: f64,
    /// Ground speed to the right of the heading, m/s.
    pub ground_speed_lateral_m_per_s: f64,
    /// Vertical ground speed, m/s (positive up: rate of climb).
    pub vertical_speed_up_m_per_s: f64,
    /// Altitude `Environment::altitude_m - down_m`, m (positive up).
    pub altitude_m: f64,
    /// Specific force (non-gravitational force over mass) at the CG, body axes, m/s^2 (about
    /// (0, 0, -g) in level flight: what an accelerometer reads).
    pub specific_force_body_m_per_s2: Vec3,
    /// Body angular acceleration (dp/dt, dq/dt, dr/dt), body axes, rad/s^2.
    pub omega_dot_body_rad_per_s2: Vec3,
    // Propulsion.
    /// Main-rotor speed Omega, rad/s.
    pub rotor_speed_rad_per_s: f64,
    /// Main-rotor acceleration dOmega/dt, rad/s^2 (0 with the engine switched off).
    pub rotor_speed_dot_rad_per_s2: f64,
    /// Engine torque Q_e of both engines referred to the main-rotor shaft, N m.
    pub engine_torque_nm: f64,
    /// Engine power Q_e Omega, W.
    pub engine_power_w: f64,
    /// Fuel flow chi_f of both engines, kg/s.
    pub fuel_flow_kg_per_s: f64,
    /// Torque the drive train demands at the main-rotor shaft (MR + TR + accessories), N m.
    pub load_torque_nm: f64,
    /// Rigid-body mass: gross less the main-rotor blades at the current radius, kg.
    pub airframe_mass_kg: f64,
    // Loads and flags.
    /// Loads of each component about the CG, body axes.
    pub loads: LoadBreakdown,
    /// The radius input was outside the span range by more than round-off (or not finite) and
    /// was clamped (the caller logs).
    pub radius_clamped: bool,
    /// A blade is on a flap stop (at or beyond [`RotorLayout::flap_stop_up_rad`] or
    /// [`RotorLayout::flap_stop_down_rad`]).
    pub flap_stop_hit: bool,
}

/// The assembled vehicle over a main-rotor model `R` (the blade-element [`MainRotor`] unless a
/// test supplies another).
#[derive(Debug, Clone)]
pub struct Vehicle<R = MainRotor> {
    config: VehicleConfig,
    rotor: R,
    layout: RotorLayout,
    tail_rotor: TailRotor,
    fuselage: Fuselage,
    empennage: Empennage,
    interference: Interference,
    engine: Engine,
    mixer: Mixer,
    airframe: RigidBody,
    mass: MassProperties,
    r_hub_m: Vec3,
    r_tail_rotor_m: Vec3,
    r_fuselage_m: Vec3,
    r_stabilator_m: Vec3,
    r_fin_m: Vec3,
}

impl<R: RotorModel> Vehicle<R> {
    /// A vehicle around the given rotor model, with the UH-60A tail rotor, fuselage, empennage,
    /// interference, T700 engine pair and mixer from the shipped data.
    ///
    /// # Errors
    /// [`DataError::Invalid`] when the mass or inertias of `config` do not make a rigid body
    /// (mass not positive, inertia tensor not positive definite), or a [`DataError`] when a
    /// component's shipped data does not load.
    pub fn with_rotor(config: &VehicleConfig, rotor: R) -> Result<Self, DataError> {
        let layout = rotor.layout();
        let mass = MassProperties {
            gross_mass_kg: config.gross_weight_kg,
            cg_fs_in: config.cg_fs_in,
            cg_wl_in: config.cg_wl_in,
            cg_bl_in: config.cg_bl_in,
            ixx_kg_m2: config.ixx_kg_m2,
            iyy_kg_m2: config.iyy_kg_m2,
            izz_kg_m2: config.izz_kg_m2,
            ixz_kg_m2: config.ixz_kg_m2,
        };
        let airframe = RigidBody::new(
            config.gross_weight_kg,
            config.ixx_kg_m2,
            config.iyy_kg_m2,
            config.izz_kg_m2,
            config.ixz_kg_m2,
        )
        .map_err(|e| DataError::Invalid {
            file: "VehicleConfig",
            reason: e.to_string(),
        })?;
        let tail_rotor = TailRotor::uh60a()?;
        let fuselage = Fuselage::uh60a()?;
        let empennage = Empennage::uh60a()?;
        let r_hub_m = mass.station_to_body_m(layout.hub_fs_in, layout.hub_bl_in, layout.hub_wl_in);
        let r_tail_rotor_m = mass.station_to_body_m(
            tail_rotor.hub_fs_in,
            tail_rotor.hub_bl_in,
            tail_rotor.hub_wl_in,
        );
        let r_fuselage_m = mass.station_to_body_m(
            fuselage.reference_fs_in,
            fuselage.reference_bl_in,
            fuselage.reference_wl_in,
        );
        let s = &empennage.stabilator;
        let r_stabilator_m = mass.station_to_body_m(s.fs_in, s.bl_in, s.wl_in);
        let f = &empennage.fin;
        let r_fin_m = mass.station_to_body_m(f.fs_in, f.bl_in, f.wl_in);
        Ok(Self {
            config: *config,
            rotor,
            layout,
            tail_rotor,
            fuselage,
            empennage,
            interference: Interference::uh60a()?,
            engine: Engine::t700_pair()?,
            mixer: Mixer::uh60a()?,
            airframe,
            mass,
            r_hub_m,
            r_tail_rotor_m,
            r_fuselage_m,
            r_stabilator_m,
            r_fin_m,
        })
    }

    /// The main rotor.
    pub fn main_rotor(&self) -> &R {
        &self.rotor
    }
    /// The tail rotor.
    pub fn tail_rotor(&self) -> &TailRotor {
        &self.tail_rotor
    }
    /// The fuselage aerodynamics.
    pub fn fuselage(&self) -> &Fuselage {
        &self.fuselage
    }
    /// The stabilator, its schedule and the fin.
    pub fn empennage(&self) -> &Empennage {
        &self.empennage
    }
    /// The main-rotor wash and airframe interference tables.
    pub fn interference(&self) -> &Interference {
        &self.interference
    }
    /// The engine and drive-train model.
    pub fn engine(&self) -> &Engine {
        &self.engine
    }
    /// The mixing unit from sticks to blade pitch.
    pub fn mixer(&self) -> &Mixer {
        &self.mixer
    }
    /// The configuration this vehicle was built with.
    pub fn config(&self) -> &VehicleConfig {
        &self.config
    }
    /// Gross weight, CG and airframe inertias this vehicle was built with.
    pub fn mass_properties(&self) -> &MassProperties {
        &self.mass
    }
    /// Hub position, rotor speed, span range and flap stops of the main rotor.
    pub fn rotor_layout(&self) -> &RotorLayout {
        &self.layout
    }
    /// Main-rotor hub relative to the CG, body axes, m.
    pub fn hub_position_m(&self) -> Vec3 {
        self.r_hub_m
    }

    /// Radius clamped to the span range, its (possibly zeroed) rate, and whether it was clamped.
    /// A fixed-span rotor (the baseline blade: range of one point) has no radius input: any finite
    /// request flies its one radius at rate zero and is not a clamp (the FMU and the command line
    /// say so where a radius is given).
    #[must_use]
    pub fn clamp_radius(&self, radius_m: f64, radius_dot_m_per_s: f64) -> (f64, f64, bool) {
        let (lo, hi) = (self.layout.radius_min_m, self.layout.radius_max_m);
        if !radius_m.is_finite() {
            return (self.layout.baseline_radius_m, 0.0, true);
        }
        if self.layout.is_fixed_span() {
            return (lo, 0.0, false);
        }
        // A radius within round-off of a limit (22.8 ft converted to metres by a master or a data
        // file differs from this library's conversion in the last bit) is that limit, not a
        // clamp worth a warning.
        const ROUND_OFF_M: f64 = 1e-9;
        if radius_m < lo {
            (lo, radius_dot_m_per_s.max(0.0), radius_m < lo - ROUND_OFF_M)
        } else if radius_m > hi {
            (hi, radius_dot_m_per_s.min(0.0), radius_m > hi + ROUND_OFF_M)
        } else {
            (radius_m, radius_dot_m_per_s, false)
        }
    }

    /// Airframe mass (gross less the blades) at a span, kg.
    #[must_use]
    pub fn airframe_mass_kg(&self, radius_m: f64) -> f64 {
        self.config.gross_weight_kg
            - self.layout.number_of_blades as f64 * self.rotor.blade_mass_kg(radius_m)
    }

    /// Rotor + drive-train polar inertia at a span, kg m^2.
    #[must_use]
    pub fn drive_inertia_kg_m2(&self, radius_m: f64) -> f64 {
        self.rotor.polar_inertia_kg_m2(radius_m) + self.config.drivetrain_inertia_kg_m2
    }

    /// The main rotor's inputs at (x, u), as [`Self::derivatives`] builds them (for sampling the
    /// rotor disk at a trimmed state).
    #[must_use]
    pub fn main_rotor_inputs(
        &self,
        x: &VehicleState,
        u: &Controls,
        env: &Environment,
        acc: &AccelEstimate,
    ) -> RotorInputs {
        let air = self.air_data(&x.body, env);
        self.rotor_inputs(x, acc, &air, &self.control_setting(u))
    }

    /// One fixed RK4 step of `dt` seconds; updates `acc` from the derivative at the end of the
    /// step and returns the outputs there. The rotor azimuth is wrapped to [0, 2 pi).
    /// Five evaluations: the four RK4 stages and one at the end for the outputs.
    pub fn step(
        &self,
        x: &mut VehicleState,
        u: &Controls,
        env: &Environment,
        acc: &mut AccelEstimate,
        dt: f64,
    ) -> VehicleOutputs {
        let first = self.evaluate(x, u, env, acc);
        self.step_from(x, &first, u, env, acc, dt).outputs
    }

    /// The derivative and the outputs at (x, u), with `acc` updated from them: the first stage of
    /// [`Self::step_from`].
    pub fn evaluate(
        &self,
        x: &VehicleState,
        u: &Controls,
        env: &Environment,
        acc: &mut AccelEstimate,
    ) -> Evaluation {
        let (k, outputs) = self.derivatives(x, u, env, acc);
        acc.update_from(&outputs);
        Evaluation {
            state_dot: k.to_vec(),
            outputs,
        }
    }

    /// One RK4 step of `dt` seconds from `first`, the evaluation at (x, u) that `acc` was last
    /// updated from: [`Self::evaluate`] or the previous step's end evaluation when the controls
    /// have not changed (first-same-as-last: 4 evaluations per step instead of 5; the first stage
    /// then sees the acceleration estimate of one evaluation earlier, as in [`Self::step_n`]).
    /// Returns the evaluation at the end of the step, `acc` updated from it.
    pub fn step_from(
        &self,
        x: &mut VehicleState,
        first: &Evaluation,
        u: &Controls,
        env: &Environment,
        acc: &mut AccelEstimate,
        dt: f64,
    ) -> Evaluation {
        self.rk4_from(x, &first.state_dot, u, env, acc, dt);
        self.evaluate(x, u, env, acc)
    }

    /// `n` RK4 steps of `dt` seconds with the controls held, returning the outputs at the end.
    /// Each step's first stage reuses the previous step's end-of-step evaluation (4 evaluations
    /// per step, plus one): the only difference from `n` calls of [`Self::step`] is that this
    /// first stage sees the acceleration estimate of one evaluation earlier.
    pub fn step_n(
        &self,
        x: &mut VehicleState,
        u: &Controls,
        env: &Environment,
        acc: &mut AccelEstimate,
        dt: f64,
        n: usize,
    ) -> VehicleOutputs {
        let mut e = self.evaluate(x, u, env, acc);
        for _ in 0..n {
            e = self.step_from(x, &e, u, env, acc, dt);
        }
        e.outputs
    }

    /// Advance `x` by one RK4 step given its first stage `k1`. `acc` enters as the estimate
    /// from the `k1` evaluation; each later stage takes the estimate of the stage before it (the
    /// lag of GenHel's previous-evaluation scheme shrinks to a fraction of the step), and `acc`
    /// leaves as the estimate of the last stage.
    fn rk4_from(
        &self,
        x: &mut VehicleState,
        k1: &[f64; VehicleState::LEN],
        u: &Controls,
        env: &Environment,
        acc: &mut AccelEstimate,
        dt: f64,
    ) {
        const N: usize = VehicleState::LEN;
        let x0 = x.to_vec();
        let mut eval = |xs: &[f64; N]| {
            let (k, o) = self.derivatives(&VehicleState::from_slice(xs), u, env, acc);
            acc.update_from(&o);
            k.to_vec()
        };
        let add = |a: &[f64; N], k: &[f64; N], h: f64| {
            let mut y = *a;
            for (yi, ki) in y.iter_mut().zip(k) {
                *yi += h * ki;
            }
            y
        };
        let k2 = eval(&add(&x0, k1, dt / 2.0));
        let k3 = eval(&add(&x0, &k2, dt / 2.0));
        let k4 = eval(&add(&x0, &k3, dt));
        let mut x1 = x0;
        for i in 0..N {
            x1[i] += dt / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
        }
        x1[state::PSI_ROTOR] = x1[state::PSI_ROTOR].rem_euclid(std::f64::consts::TAU);
        *x = VehicleState::from_slice(&x1);
    }
}

impl AccelEstimate {
    /// Take the body and rotor-speed accelerations of an evaluation.
    pub fn update_from(&mut self, out: &VehicleOutputs) {
        self.omega_dot_body_rad_per_s2 = out.omega_dot_body_rad_per_s2;
        self.specific_force_body_m_per_s2 = out.specific_force_body_m_per_s2;
        self.rotor_omega_dot_rad_per_s2 = out.rotor_speed_dot_rad_per_s2;
    }
}

impl RotorModel for MainRotor {
    fn layout(&self) -> RotorLayout {
        let g = self.geometry();
        let (radius_min_m, radius_max_m) = self.radius_range_m();
        RotorLayout {
            hub_fs_in: g.hub_fs_in,
            hub_bl_in: g.hub_bl_in,
            hub_wl_in: g.hub_wl_in,
            omega_nominal_rad_per_s: g.omega_nominal_rad_per_s,
            baseline_radius_m: g.baseline_radius_m,
            radius_min_m,
            radius_max_m,
            number_of_blades: g.number_of_blades,
            flap_stop_up_rad: self.config().flap_stops.up_rad,
            flap_stop_down_rad: self.config().flap_stops.down_rad,
        }
    }
    fn evaluate(&self, x: &RotorState, u: &RotorInputs) -> RotorOutput {
        MainRotor::evaluate(self, x, u)
    }
    fn polar_inertia_kg_m2(&self, radius_m: f64) -> f64 {
        MainRotor::polar_inertia_kg_m2(self, radius_m)
    }
    fn blade_mass_kg(&self, radius_m: f64) -> f64 {
        self.blade_properties(radius_m).mass_kg
    }
}

impl Vehicle<MainRotor> {
    /// The UH-60A with its blade-element main rotor (`MainRotor::uh60a`).
    ///
    /// # Errors
    /// As [`Vehicle::with_rotor`], and a [`DataError`] when the main rotor's shipped data does
    /// not load.
    pub fn new(config: &VehicleConfig) -> Result<Self, DataError> {
        let rotor = MainRotor::uh60a_with_blade(config.blade)?;
        Self::with_rotor(config, rotor.with_wake_curvature(config.wake_curvature))
    }
}
