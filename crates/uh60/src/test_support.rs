//! Test doubles for the crates' tests (feature `test-support`; not part of the model).
//!
//! [`MomentumRotor`] stands in for the blade-element main rotor where a test is about the
//! assembly or an adapter, not the rotor's physics: uniform inflow, thrust along the shaft.

use crate::loads::Loads;
use crate::rotor::{RotorInputs, RotorOutput, RotorState};
use crate::units::{DEG_TO_RAD, FT_TO_M};
use crate::vehicle::{RotorLayout, RotorModel};
use crate::Vec3;

/// Uniform-inflow rotor: C_T = (a sigma / 2)(theta_0 / 3 + theta_tw / 4 + lambda / 2), thrust
/// along the shaft (3 deg forward tilt), a first-order lag of lambda0 towards momentum theory
/// (Pitt-Peters' apparent-mass constant), flapping held where the state has it. The hub loads
/// carry no blade weight: with `blade_mass_kg` above zero the airframe is that much lighter.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MomentumRotor {
    /// Mass of one blade, kg (the polar inertia stays the UH-60A blades').
    pub blade_mass_kg: f64,
}

/// Solidity, lift-curve slope (1/rad), linear twist and shaft tilt of the double.
pub const SIGMA: f64 = 0.0821;
/// Lift-curve slope of the double, 1/rad.
pub const LIFT_SLOPE_PER_RAD: f64 = 5.73;
/// Linear twist of the double, rad (tip minus root, negative: washout).
pub const TWIST_RAD: f64 = -18.0 * DEG_TO_RAD;
/// Forward shaft tilt of the double, rad.
pub const SHAFT_TILT_RAD: f64 = 3.0 * DEG_TO_RAD;
/// The UH-60A blade, kg.
const UH60A_BLADE_KG: f64 = 116.5;

impl Default for MomentumRotor {
    /// Blades of the UH-60A's mass.
    fn default() -> Self {
        Self {
            blade_mass_kg: UH60A_BLADE_KG,
        }
    }
}

impl MomentumRotor {
    /// Massless blades: the airframe carries the whole gross weight.
    #[must_use]
    pub fn massless_blades() -> Self {
        Self { blade_mass_kg: 0.0 }
    }
}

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
        // Shaft down axis in body axes.
        let shaft_z = Vec3::new(-SHAFT_TILT_RAD.sin(), 0.0, SHAFT_TILT_RAD.cos());
        let v = u.hub_velocity_body_m_per_s;
        let mu_z = v.dot(&shaft_z) / tip;
        let mu = (v - shaft_z * v.dot(&shaft_z)).norm() / tip;
        let lam = mu_z - x.lambda[0];
        let ct =
            LIFT_SLOPE_PER_RAD * SIGMA / 2.0 * (u.theta0_rad / 3.0 + TWIST_RAD / 4.0 + lam / 2.0);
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
        let m = crate::mbc::to_mbc(x.psi, &x.beta);
        (out.beta0_rad, out.beta1s_rad, out.beta1c_rad, out.betad_rad) = (m[0], m[1], m[2], m[3]);
        out.wake_skew_rad = mu.atan2(x.lambda[0] - mu_z);
        out.induced_velocity_m_per_s = x.lambda[0] * tip;
        out
    }

    fn polar_inertia_kg_m2(&self, radius_m: f64) -> f64 {
        // Four uniform blades of the UH-60A's mass, scaled with R^2.
        4.0 * UH60A_BLADE_KG * radius_m * radius_m / 3.0
    }

    fn blade_mass_kg(&self, _radius_m: f64) -> f64 {
        self.blade_mass_kg
    }
}
