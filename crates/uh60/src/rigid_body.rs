//! Six-degree-of-freedom rigid body about the centre of gravity, flat earth.
//!
//! Body axes: x forward, y right, z down. Euler angles 3-2-1 (yaw psi, pitch theta, roll phi).
//! Inertial frame: north, east, down (NED), non-rotating flat earth. The translational velocity
//! (u, v, w) is the inertial velocity of the CG resolved in body axes (air-relative velocity is
//! this minus the wind). Products of inertia: `Ixz = integral of x z dm`, so the inertia tensor is
//! `[[Ixx, 0, -Ixz], [0, Iyy, 0], [-Ixz, 0, Izz]]` (a plane of symmetry x-z is assumed).
//! The Euler kinematics are singular at theta = +-90 deg; helicopter flight here stays far from it.

use crate::loads::{Loads, Vec3};
use crate::state::body;
use nalgebra::Matrix3;

/// Rigid-body states. Velocities in m/s, rates in rad/s, angles in rad, positions in m.
#[derive(Debug, Clone, Copy, PartialEq, Default, serde::Serialize, serde::Deserialize)]
pub struct BodyState {
    /// Body-axis inertial velocity of the CG, m/s.
    pub u: f64,
    /// Body-axis inertial velocity of the CG, y (right), m/s.
    pub v: f64,
    /// Body-axis inertial velocity of the CG, z (down), m/s.
    pub w: f64,
    /// Body-axis angular rates, rad/s.
    pub p: f64,
    /// Pitch rate (body y), rad/s, positive nose up.
    pub q: f64,
    /// Yaw rate (body z), rad/s, positive nose right.
    pub r: f64,
    /// Euler angles 3-2-1, rad.
    pub phi: f64,
    /// Pitch attitude, rad, positive nose up.
    pub theta: f64,
    /// Heading, rad, from north towards east.
    pub psi: f64,
    /// Flat-earth position of the CG, m (down positive: altitude = -down_m).
    pub north_m: f64,
    /// Flat-earth position of the CG, east, m.
    pub east_m: f64,
    /// Flat-earth position of the CG, down, m.
    pub down_m: f64,
}

/// Time derivative of [`BodyState`], same layout.
pub type BodyStateDot = BodyState;

impl BodyState {
    /// The states as a flat block, in the order of [`crate::state::body`].
    #[must_use]
    pub fn to_array(&self) -> [f64; body::LEN] {
        let mut b = [0.0; body::LEN];
        b[body::U] = self.u;
        b[body::V] = self.v;
        b[body::W] = self.w;
        b[body::P] = self.p;
        b[body::Q] = self.q;
        b[body::R] = self.r;
        b[body::PHI] = self.phi;
        b[body::THETA] = self.theta;
        b[body::PSI] = self.psi;
        b[body::NORTH] = self.north_m;
        b[body::EAST] = self.east_m;
        b[body::DOWN] = self.down_m;
        b
    }
    /// The states from a flat block in the order of [`crate::state::body`] (the inverse of
    /// [`Self::to_array`]).
    #[must_use]
    pub fn from_array(b: &[f64; body::LEN]) -> Self {
        Self {
            u: b[body::U],
            v: b[body::V],
            w: b[body::W],
            p: b[body::P],
            q: b[body::Q],
            r: b[body::R],
            phi: b[body::PHI],
            theta: b[body::THETA],
            psi: b[body::PSI],
            north_m: b[body::NORTH],
            east_m: b[body::EAST],
            down_m: b[body::DOWN],
        }
    }
    /// Body-axis velocity vector (u, v, w), m/s.
    #[must_use]
    pub fn velocity_body_m_per_s(&self) -> Vec3 {
        Vec3::new(self.u, self.v, self.w)
    }
    /// Body-axis angular velocity (p, q, r), rad/s.
    #[must_use]
    pub fn omega_body_rad_per_s(&self) -> Vec3 {
        Vec3::new(self.p, self.q, self.r)
    }
    /// Direction-cosine matrix from NED to body axes (3-2-1 rotation).
    #[must_use]
    pub fn ned_to_body(&self) -> Matrix3<f64> {
        ned_to_body(self.phi, self.theta, self.psi)
    }
}

/// Direction-cosine matrix from NED to body axes for Euler angles 3-2-1.
#[must_use]
pub fn ned_to_body(phi: f64, theta: f64, psi: f64) -> Matrix3<f64> {
    let (sf, cf) = phi.sin_cos();
    let (st, ct) = theta.sin_cos();
    let (sp, cp) = psi.sin_cos();
    Matrix3::new(
        ct * cp,
        ct * sp,
        -st,
        sf * st * cp - cf * sp,
        sf * st * sp + cf * cp,
        sf * ct,
        cf * st * cp + sf * sp,
        cf * st * sp - sf * cp,
        cf * ct,
    )
}

/// Mass and inertia of the body that the 6-DOF equations move.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RigidBody {
    /// Mass, kg.
    pub mass_kg: f64,
    /// Inertia matrix about the CG in body axes, kg m^2: [[Ixx, 0, -Ixz], [0, Iyy, 0], [-Ixz, 0,
    /// Izz]].
    pub inertia_kg_m2: Matrix3<f64>,
    inertia_inv: Matrix3<f64>,
}

/// Inertia tensor is not positive definite.
#[derive(Debug, Clone, Copy, PartialEq, thiserror::Error)]
#[error("inertia tensor is singular or not positive definite")]
pub struct InertiaError;

impl RigidBody {
    /// A rigid body from mass and the principal-plane inertias (`ixz` = integral of x z dm).
    pub fn new(
        mass_kg: f64,
        ixx_kg_m2: f64,
        iyy_kg_m2: f64,
        izz_kg_m2: f64,
        ixz_kg_m2: f64,
    ) -> Result<Self, InertiaError> {
        let inertia = Matrix3::new(
            ixx_kg_m2, 0.0, -ixz_kg_m2, 0.0, iyy_kg_m2, 0.0, -ixz_kg_m2, 0.0, izz_kg_m2,
        );
        if mass_kg <= 0.0
            || ixx_kg_m2 <= 0.0
            || iyy_kg_m2 <= 0.0
            || ixx_kg_m2 * izz_kg_m2 <= ixz_kg_m2 * ixz_kg_m2
        {
            return Err(InertiaError);
        }
        let inertia_inv = inertia.try_inverse().ok_or(InertiaError)?;
        Ok(Self {
            mass_kg,
            inertia_kg_m2: inertia,
            inertia_inv,
        })
    }

    /// State derivative under `loads` (about the CG, body axes, gravity excluded) and gravity
    /// `g_m_per_s2` along NED down. Returns the derivative and the specific force (non-gravity
    /// force over mass, body axes), which is what an accelerometer at the CG reads.
    #[must_use]
    pub fn derivatives(
        &self,
        x: &BodyState,
        loads: &Loads,
        g_m_per_s2: f64,
    ) -> (BodyStateDot, Vec3) {
        let vel = x.velocity_body_m_per_s();
        let omega = x.omega_body_rad_per_s();
        let c_nb = x.ned_to_body();
        let gravity_body = c_nb * Vec3::new(0.0, 0.0, g_m_per_s2);
        let specific_force = loads.force_n / self.mass_kg;
        let vel_dot = specific_force + gravity_body - omega.cross(&vel);
        let omega_dot =
            self.inertia_inv * (loads.moment_nm - omega.cross(&(self.inertia_kg_m2 * omega)));
        let (sf, cf) = x.phi.sin_cos();
        let (st, ct) = x.theta.sin_cos();
        let phi_dot = x.p + (x.q * sf + x.r * cf) * st / ct;
        let theta_dot = x.q * cf - x.r * sf;
        let psi_dot = (x.q * sf + x.r * cf) / ct;
        let pos_dot = c_nb.transpose() * vel;
        (
            BodyStateDot {
                u: vel_dot.x,
                v: vel_dot.y,
                w: vel_dot.z,
                p: omega_dot.x,
                q: omega_dot.y,
                r: omega_dot.z,
                phi: phi_dot,
                theta: theta_dot,
                psi: psi_dot,
                north_m: pos_dot.x,
                east_m: pos_dot.y,
                down_m: pos_dot.z,
            },
            specific_force,
        )
    }
}
