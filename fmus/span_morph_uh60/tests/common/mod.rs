//! A momentum-theory test double of the main rotor, so that the adapter's mapping, refusals,
//! discards and state replay are tested without the blade-element rotor (the shipped FMU flies
//! the library's rotor; these tests are about the adapter, not the physics).

#![allow(dead_code)]

use fmi2::{InstanceContext, Logger, Model, StepOutcome};
use span_morph_uh60::{Plant, Uh60Fmu};
use uh60::data::DataError;
use uh60::loads::Loads;
use uh60::rotor::{RotorInputs, RotorOutput, RotorState};
use uh60::units::{DEG_TO_RAD, FT_TO_M};
use uh60::vehicle::{RotorLayout, RotorModel};
use uh60::Vec3;

/// Uniform-inflow rotor: C_T = (a sigma / 2)(theta_0 / 3 + theta_tw / 4 + lambda / 2), thrust
/// along the shaft, a first-order lag of lambda0 towards momentum theory, flapping held at zero.
pub struct MomentumRotor;

const SIGMA: f64 = 0.0821;
const A: f64 = 5.73;
const TWIST: f64 = -18.0 * DEG_TO_RAD;
const TILT: f64 = 3.0 * DEG_TO_RAD;

impl RotorModel for MomentumRotor {
    fn layout(&self) -> RotorLayout {
        RotorLayout {
            hub_fs_in: 341.25,
            hub_bl_in: 0.0,
            hub_wl_in: 315.0,
            omega_nominal_rad_per_s: 27.0,
            baseline_radius_m: 26.83 * FT_TO_M,
            radius_min_m: 22.8 * FT_TO_M,
            radius_max_m: 31.5 * FT_TO_M,
            number_of_blades: 4,
            flap_stop_up_rad: 20.0 * DEG_TO_RAD,
            flap_stop_down_rad: -20.0 * DEG_TO_RAD,
        }
    }
    fn evaluate(&self, x: &RotorState, u: &RotorInputs) -> RotorOutput {
        let r = u.radius_m;
        let omega = u.omega_rad_per_s;
        let tip = omega * r;
        let shaft_z = Vec3::new(-TILT.sin(), 0.0, TILT.cos());
        let v = u.hub_velocity_body_m_per_s;
        let mu_z = v.dot(&shaft_z) / tip;
        let mu = (v - shaft_z * v.dot(&shaft_z)).norm() / tip;
        let lam = mu_z - x.lambda[0];
        let ct = A * SIGMA / 2.0 * (u.theta0_rad / 3.0 + TWIST / 4.0 + lam / 2.0);
        let area = std::f64::consts::PI * r * r;
        let thrust = ct * u.rho_kg_per_m3 * area * tip * tip;
        let vt = (mu * mu + lam * lam).sqrt();
        let mut out = RotorOutput::default();
        out.state_dot.psi = omega;
        out.state_dot.lambda[0] = omega * 1.8408 * (ct - 2.0 * x.lambda[0] * vt);
        out.hub_loads_body = Loads {
            force_n: -shaft_z * thrust,
            moment_nm: Vec3::zeros(),
        };
        out.thrust_n = thrust;
        out.power_induced_w = thrust * x.lambda[0] * tip;
        out.power_profile_w = SIGMA * 0.01 / 8.0 * u.rho_kg_per_m3 * area * tip.powi(3);
        out.power_total_w = out.power_induced_w + out.power_profile_w;
        out.torque_nm = out.power_total_w / omega;
        out.ct = ct;
        // Multi-blade coordinates from the blades, as the library's rotor reports them.
        let m = uh60::mbc::to_mbc(x.psi, &x.beta);
        (out.beta0_rad, out.beta1s_rad, out.beta1c_rad, out.betad_rad) = (m[0], m[1], m[2], m[3]);
        out.wake_skew_rad = mu.atan2(x.lambda[0] - mu_z);
        out.induced_velocity_m_per_s = x.lambda[0] * tip;
        out
    }
    fn polar_inertia_kg_m2(&self, radius_m: f64) -> f64 {
        4.0 * 116.5 * radius_m * radius_m / 3.0
    }
    fn blade_mass_kg(&self, _radius_m: f64) -> f64 {
        116.5
    }
}

impl Plant for MomentumRotor {
    fn build() -> Result<Self, DataError> {
        Ok(Self)
    }
}

pub type Fmu = Uh60Fmu<MomentumRotor>;

pub fn instance() -> (Fmu, Logger) {
    let ctx = InstanceContext {
        instance_name: "v".into(),
        resource_dir: None,
    };
    let log = Logger::default();
    (Fmu::instantiate(&ctx, &log).unwrap(), log)
}

/// An untrimmed instance, initialised (trim needs the library's vehicle trim).
pub fn untrimmed_running() -> (Fmu, Logger) {
    let (mut m, log) = instance();
    m.set_boolean(span_morph_uh60::vr::TRIM_ENABLED, false, &log)
        .unwrap();
    m.setup_experiment(0.0, None, &log).unwrap();
    m.enter_initialization(&log).unwrap();
    m.exit_initialization(&log).unwrap();
    (m, log)
}

/// Steps `n` times by `h` from `t0`, requiring every step to complete; returns the end time.
pub fn run(m: &mut Fmu, log: &Logger, t0: f64, h: f64, n: usize) -> f64 {
    let mut t = t0;
    for _ in 0..n {
        assert_eq!(m.do_step(t, h, log), StepOutcome::Complete, "at t = {t}");
        t += h;
    }
    t
}

/// Every Real output, in `VARIABLES` order.
pub fn real_outputs(m: &Fmu) -> Vec<f64> {
    span_morph_uh60::VARIABLES
        .iter()
        .filter(|v| v.causality == fmi2::Causality::Output && v.ty == fmi2::VarType::Real)
        .map(|v| m.get_real(v.vr).unwrap())
        .collect()
}
