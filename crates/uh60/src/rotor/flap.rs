//! Rigid-blade kinematics on an offset flap hinge with the full hub motion, the flap equation
//! and the blade's inertial loads on the hub.
//!
//! Shaft (hub) axes: x forward, y right, z down along the shaft; the frame turns with the body
//! at rates `omega_h`. Blade unit vectors at azimuth psi_b (from the tail, counter-clockwise from
//! above) and flap beta (up):
//! `e_r = (-cos psi, sin psi, 0)`, `e_t = (sin psi, cos psi, 0)` (direction of rotation),
//! `e_u = (0, 0, -1)` (up), blade axis `e_b = cos beta e_r + sin beta e_u`,
//! blade normal `e_n = -sin beta e_r + cos beta e_u`. The rotor turns at Omega about e_u.
//!
//! A point at distance s from the hinge is at `p(s) = e e_r + s e_b`; its specific acceleration
//! (inertial acceleration minus gravity) is affine in s: `A(s) = a0 + s a1`. With the blade's
//! mass m, first moment S and flap inertia I about the hinge, the flap equation (moments about
//! the hinge axis -e_t) is
//!
//! `I beta_ddot = M_aero + M_stop - S a0.e_n - I a1'.e_n`      (a1 = a1' + beta_ddot e_n)
//!
//! and the blade's inertial load on the hub is `F = -(m a0 + S a1)`,
//! `M = -(e e_r x (m a0 + S a1) + e_b x (S a0 + I a1))` about the hub centre.
//! In hover without body motion this gives the classical
//! `I beta_ddot = M_aero - S (e Omega^2 sin beta + g cos beta) - I Omega^2 sin beta cos beta`,
//! nu_beta^2 = 1 + e S / I.
//!
//! While the span changes, the sliding section (mass m_sl, first moment S_sl about the hinge)
//! moves outward along the blade at R_dot: its points are at `p(s) + d e_b` with `d_dot = R_dot`,
//! and each of them has the extra acceleration
//!
//! `c = 2 R_dot (beta_dot e_n + Omega cos beta e_t + omega_h x e_b)`   (+ R_ddot e_b, left out)
//!
//! (the Coriolis acceleration of the radial motion in the turning blade: `d e_b/dt` in the shaft
//! frame is `beta_dot e_n + Omega cos beta e_t`, and the shaft frame turns at omega_h), the same
//! for every point of the section. It adds `- S_sl c.e_n = - 2 S_sl R_dot (beta_dot - omega_h.e_t)`
//! to the flap equation (the `-I_dot beta_dot` of `d/dt(I beta_dot)`, with
//! `I_dot = 2 S_sl R_dot`, and the Coriolis of the sliding mass in the turning shaft frame) and
//! `-(m_sl c)`, `-(e e_r x m_sl c + e_b x S_sl c)` to the hub loads: about the shaft the in-plane
//! part `2 R_dot Omega cos beta (e m_sl + S_sl cos beta)` per blade, which is `dJ/dt Omega` (J
//! the blade's polar inertia, `dJ/dR = 2 (e m_sl + S_sl)` unflapped) and opposes the rotation
//! while extending. `R_ddot e_b` acts along the blade: no flap moment, and over the four blades
//! its hub force cancels (the actuator's smooth profile gives at most 0.007 m/s^2, 30 s morph).

use crate::loads::Vec3;

/// Hub motion in shaft axes.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HubMotion {
    /// Body angular rate in shaft axes, rad/s.
    pub omega_h: Vec3,
    /// Body angular acceleration in shaft axes, rad/s^2.
    pub omega_dot_h: Vec3,
    /// Specific force of the hub (acceleration - gravity) in shaft axes, m/s^2.
    pub specific_force_h: Vec3,
    /// Rotor speed and acceleration.
    pub omega_rotor: f64,
    /// Rotor speed Omega, rad/s.
    pub omega_rotor_dot: f64,
}

/// The flapped blade's frame.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BladeFrame {
    /// Radial unit vector of the unflapped blade (shaft plane, outward).
    pub e_r: Vec3,
    /// Tangential unit vector in the direction of rotation.
    pub e_t: Vec3,
    /// Unit vector along the flapped blade (outward, tilted up by beta).
    pub e_b: Vec3,
    /// Unit normal of the flapped blade (up, perpendicular to `e_b` and `e_t`).
    pub e_n: Vec3,
}

impl BladeFrame {
    /// The frame at blade azimuth `psi` (rad, from the tail boom in the direction of rotation) and
    /// flap angle `beta` (rad, positive up), in shaft axes (x forward, y right, z down the shaft).
    #[inline]
    #[must_use]
    pub fn new(psi: f64, beta: f64) -> Self {
        Self::from_sin_cos(psi.sin_cos(), beta.sin_cos())
    }

    /// The frame from (sin psi_b, cos psi_b) and (sin beta, cos beta).
    #[inline]
    #[must_use]
    pub fn from_sin_cos((sp, cp): (f64, f64), (sb, cb): (f64, f64)) -> Self {
        Self {
            e_r: Vec3::new(-cp, sp, 0.0),
            e_t: Vec3::new(sp, cp, 0.0),
            e_b: Vec3::new(-cb * cp, cb * sp, -sb),
            e_n: Vec3::new(sb * cp, -sb * sp, -cb),
        }
    }
}

/// Mass data of one blade about its hinge.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BladeMass {
    /// Blade mass, kg.
    pub mass_kg: f64,
    /// First mass moment about the flap hinge S_beta, kg m.
    pub s_kg_m: f64,
    /// Flap inertia about the flap hinge I_beta, kg m^2.
    pub i_kg_m2: f64,
    /// Flap-hinge offset from the shaft, m.
    pub hinge_m: f64,
    /// Mass of the parts sliding with the span, kg (zero for a fixed-span blade).
    pub sliding_mass_kg: f64,
    /// First moment of the sliding parts about the flap hinge, kg m.
    pub sliding_s_kg_m: f64,
}

/// Specific-acceleration coefficients of the blade points: A(s) = a0 + s (a1_rest + beta_ddot e_n).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BladeAcceleration {
    /// Acceleration (specific force, gravity removed) of the hinge point, m/s^2, shaft axes.
    pub a0: Vec3,
    /// Acceleration per metre along the blade, without the flap acceleration term, 1/s^2.
    pub a1_rest: Vec3,
    /// Extra acceleration of every point of the sliding section while the span changes (the
    /// Coriolis acceleration of its radial motion, module doc), m/s^2; `None` at a constant span.
    pub sliding: Option<Vec3>,
}

/// Acceleration coefficients of a blade at (psi, beta, beta_dot) with the hub motion, the span
/// changing at `radius_dot_m_per_s` (the sliding section's radial velocity along the blade).
#[inline]
#[must_use]
pub fn blade_acceleration(
    f: &BladeFrame,
    beta: f64,
    beta_dot: f64,
    hinge_m: f64,
    radius_dot_m_per_s: f64,
    hub: &HubMotion,
) -> BladeAcceleration {
    let (sb, cb) = beta.sin_cos();
    let om = hub.omega_rotor;
    let omd = hub.omega_rotor_dot;
    let w = hub.omega_h;
    let wd = hub.omega_dot_h;
    // Motion relative to the shaft frame.
    let p0 = f.e_r * hinge_m;
    let p1 = f.e_b;
    let v0 = f.e_t * (hinge_m * om);
    let v1 = f.e_n * beta_dot + f.e_t * (om * cb);
    let a0_rel = (f.e_t * omd - f.e_r * (om * om)) * hinge_m;
    let a1_rel = f.e_b * (-beta_dot * beta_dot) + f.e_t * (omd * cb - 2.0 * om * beta_dot * sb)
        - f.e_r * (om * om * cb);
    // Transport terms of the turning, accelerating shaft frame.
    let a0 =
        hub.specific_force_h + a0_rel + w.cross(&v0) * 2.0 + wd.cross(&p0) + w.cross(&w.cross(&p0));
    let a1_rest = a1_rel + w.cross(&v1) * 2.0 + wd.cross(&p1) + w.cross(&w.cross(&p1));
    // The sliding section's radial velocity R_dot e_b: 2 R_dot (d e_b/dt + omega_h x e_b).
    let sliding =
        (radius_dot_m_per_s != 0.0).then(|| (v1 + w.cross(&f.e_b)) * (2.0 * radius_dot_m_per_s));
    BladeAcceleration {
        a0,
        a1_rest,
        sliding,
    }
}

/// Flap acceleration from the hinge moments (aerodynamic and stop), rad/s^2.
#[inline]
#[must_use]
pub fn flap_acceleration(
    f: &BladeFrame,
    acc: &BladeAcceleration,
    mass: &BladeMass,
    hinge_moment_nm: f64,
) -> f64 {
    let moment =
        hinge_moment_nm - mass.s_kg_m * acc.a0.dot(&f.e_n) - mass.i_kg_m2 * acc.a1_rest.dot(&f.e_n);
    match acc.sliding {
        None => moment / mass.i_kg_m2,
        Some(c) => (moment - mass.sliding_s_kg_m * c.dot(&f.e_n)) / mass.i_kg_m2,
    }
}

/// Inertial force and moment (about the hub centre) of the blade on the hub, shaft axes.
#[inline]
#[must_use]
pub fn inertial_hub_loads(
    f: &BladeFrame,
    acc: &BladeAcceleration,
    mass: &BladeMass,
    beta_ddot: f64,
) -> (Vec3, Vec3) {
    let a1 = acc.a1_rest + f.e_n * beta_ddot;
    let mut lin = acc.a0 * mass.mass_kg + a1 * mass.s_kg_m;
    let mut ang = acc.a0 * mass.s_kg_m + a1 * mass.i_kg_m2;
    if let Some(c) = acc.sliding {
        lin += c * mass.sliding_mass_kg;
        ang += c * mass.sliding_s_kg_m;
    }
    let force = -lin;
    let moment = -((f.e_r * mass.hinge_m).cross(&lin) + f.e_b.cross(&ang));
    (force, moment)
}

/// Flap stops: a stiff spring and damper acting beyond the stop angles.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FlapStops {
    /// Upper stop angle, rad, positive up (default 25 deg: an estimate, no UH-60A source;
    /// docs/rotor.md).
    pub up_rad: f64,
    /// Lower stop angle, rad (default -10 deg, an estimate as the upper one).
    pub down_rad: f64,
    /// Spring stiffness per unit flap inertia (rad/s)^2 and damping ratio of the stop contact.
    pub stiffness_per_inertia: f64,
    /// Damping ratio of the stop contact (default 0.3; the default stiffness is (4
    /// Omega_nominal)^2).
    pub damping_ratio: f64,
}

impl FlapStops {
    /// Stop moment (N m) and whether a stop is engaged.
    #[inline]
    #[must_use]
    pub fn moment_nm(&self, beta: f64, beta_dot: f64, i_beta: f64) -> (f64, bool) {
        let over = if beta > self.up_rad {
            beta - self.up_rad
        } else if beta < self.down_rad {
            beta - self.down_rad
        } else {
            return (0.0, false);
        };
        let k = self.stiffness_per_inertia * i_beta;
        let c = 2.0 * self.damping_ratio * (self.stiffness_per_inertia.sqrt()) * i_beta;
        (-k * over - c * beta_dot, true)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn hover_flap_equation_is_classical() {
        // Independent closed form (module doc): I bdd = -S (e W^2 sin b + g cos b) - I W^2 sin b cos b.
        let (om, e, g) = (27.0, 0.381, 9.80665);
        let mass = BladeMass {
            mass_kg: 120.0,
            s_kg_m: 390.0,
            i_kg_m2: 2050.0,
            hinge_m: e,
            sliding_mass_kg: 0.0,
            sliding_s_kg_m: 0.0,
        };
        let hub = HubMotion {
            omega_h: Vec3::zeros(),
            omega_dot_h: Vec3::zeros(),
            specific_force_h: Vec3::new(0.0, 0.0, -g),
            omega_rotor: om,
            omega_rotor_dot: 0.0,
        };
        for &(psi, beta) in &[(0.3, 0.05), (2.0, -0.02), (4.5, 0.1)] {
            let f = BladeFrame::new(psi, beta);
            let acc = blade_acceleration(&f, beta, 0.0, e, 0.0, &hub);
            let bdd = flap_acceleration(&f, &acc, &mass, 0.0);
            let expected = (-mass.s_kg_m * (e * om * om * beta.sin() + g * beta.cos())
                - mass.i_kg_m2 * om * om * beta.sin() * beta.cos())
                / mass.i_kg_m2;
            assert!((bdd - expected).abs() < 1e-9 * expected.abs().max(1.0));
        }
    }

    #[test]
    fn centrifugal_force_of_an_unflapped_blade() {
        // Hub force at beta = 0 in hover without gravity: m (e + S/m) Omega^2 outward along e_r.
        let om = 27.0;
        let mass = BladeMass {
            mass_kg: 120.0,
            s_kg_m: 390.0,
            i_kg_m2: 2050.0,
            hinge_m: 0.381,
            sliding_mass_kg: 0.0,
            sliding_s_kg_m: 0.0,
        };
        let hub = HubMotion {
            omega_h: Vec3::zeros(),
            omega_dot_h: Vec3::zeros(),
            specific_force_h: Vec3::zeros(),
            omega_rotor: om,
            omega_rotor_dot: 0.0,
        };
        let f = BladeFrame::new(1.0, 0.0);
        let acc = blade_acceleration(&f, 0.0, 0.0, mass.hinge_m, 0.0, &hub);
        let bdd = flap_acceleration(&f, &acc, &mass, 0.0);
        let (force, _) = inertial_hub_loads(&f, &acc, &mass, bdd);
        let cf = (mass.mass_kg * mass.hinge_m + mass.s_kg_m) * om * om;
        assert!((force - f.e_r * cf).norm() < 1e-6 * cf);
    }

    #[test]
    fn body_rates_give_gyroscopic_flap_forcing() {
        // Closed form for e = 0, beta = 0 (Padfield, Helicopter Flight Dynamics, ch. 3, rotor
        // turning counter-clockwise from above, psi from the tail):
        // beta_ddot = 2 Omega (p cos psi - q sin psi).
        let om = 27.0;
        let q = 0.2;
        let mass = BladeMass {
            mass_kg: 120.0,
            s_kg_m: 390.0,
            i_kg_m2: 2050.0,
            hinge_m: 0.0,
            sliding_mass_kg: 0.0,
            sliding_s_kg_m: 0.0,
        };
        let p = -0.15;
        let hub = HubMotion {
            omega_h: Vec3::new(p, q, 0.0),
            omega_dot_h: Vec3::zeros(),
            specific_force_h: Vec3::zeros(),
            omega_rotor: om,
            omega_rotor_dot: 0.0,
        };
        for &psi in &[0.0, 1.0, 2.5, 4.0] {
            let f = BladeFrame::new(psi, 0.0);
            let acc = blade_acceleration(&f, 0.0, 0.0, 0.0, 0.0, &hub);
            let bdd = flap_acceleration(&f, &acc, &mass, 0.0);
            let expected = 2.0 * om * (p * f64::cos(psi) - q * f64::sin(psi));
            assert!(
                (bdd - expected).abs() < 1e-9,
                "psi {psi}: {bdd} vs {expected}"
            );
        }
    }
}
