//! Blade-element aerodynamics: the forces on one element from its velocity relative to the air.
//!
//! Velocities are in the flapped blade axes: `u_t` along the direction of rotation (positive
//! for the normal, leading-edge-first flow), `u_n` along the blade normal (positive when the
//! blade moves up relative to the air, i.e. for air flowing down through the disk), `u_r` along
//! the blade (positive outward). GenHel's yawed-flow treatment (CR-166309, J-GenHel) is used: the
//! section sees `alpha_y` from U_T, U_P and the sweep angle gamma, the forces scale with the total
//! velocity, and the lift is divided by cos(gamma).

use crate::airfoil::{yawed_flow_alpha_deg_from_tan, RotorAirfoils};

/// How the section coefficients are obtained.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum SectionModel {
    /// GenHel's SC1095 / SC1094R8 tables with the yawed-flow map (the default).
    GenHelTables,
    /// c_l = a alpha, c_d = cd0, no stall, no Mach effect (for closed-form checks).
    LinearLift {
        /// Lift-curve slope a, 1/rad.
        lift_slope_per_rad: f64,
        /// Constant profile drag coefficient.
        cd0: f64,
    },
}

/// Section data of one element at one instant.
#[derive(Debug, Clone, Copy)]
pub struct ElementSection {
    /// tan of the section pitch (collective + cyclic + twist).
    pub tan_theta: f64,
    /// Chord, m.
    pub chord_m: f64,
    /// Spanwise width, m.
    pub dr_m: f64,
    /// Share of the element's span that produces lift (tip loss), 0..1.
    pub lift_fraction: f64,
    /// Share of SC1094R8 in the section (0 = SC1095, 1 = SC1094R8).
    pub w_sc1094r8: f64,
}

/// Air data seen by the element.
#[derive(Debug, Clone, Copy)]
pub struct ElementAir {
    /// Air density, kg/m^3.
    pub rho_kg_per_m3: f64,
    /// Speed of sound, m/s.
    pub speed_of_sound_m_per_s: f64,
}

/// Forces on one element (N), in the flapped blade axes, and the quantities behind them.
#[derive(Debug, Clone, Copy, Default)]
pub struct ElementLoads {
    /// Force along the blade normal (up), N.
    pub f_normal_n: f64,
    /// Force opposing the rotation (drag direction for normal flow), N.
    pub f_drag_n: f64,
    /// Force along the blade (outward), N.
    pub f_radial_n: f64,
    /// Lift part of `f_normal_n` (N): it times the induced velocity is the induced power.
    pub lift_normal_n: f64,
    /// Lift part of `f_drag_n` (N): the induced drag of the element.
    pub lift_drag_n: f64,
    /// Drag part of `f_drag_n` (N): the profile drag of the element.
    pub profile_drag_n: f64,
    /// Section angle of attack alpha_y (GenHel's yawed-flow angle), rad.
    pub alpha_rad: f64,
    /// In-plane and normal velocity of the element relative to the air (see the module doc).
    pub u_t: f64,
    /// Normal velocity, m/s (positive for air flowing down through the disk).
    pub u_n: f64,
    /// Section lift coefficient used.
    pub cl: f64,
    /// Section drag coefficient used.
    pub cd: f64,
    /// Section Mach number sqrt(u_t^2 + u_n^2) / a (the radial flow excluded).
    pub mach: f64,
}

impl ElementLoads {
    /// Inflow angle atan2(U_P, U_T), rad (positive for air flowing down through the disk).
    #[must_use]
    pub fn inflow_angle_rad(&self) -> f64 {
        self.u_n.atan2(self.u_t)
    }
}

/// Smallest |cos gamma| used (GenHel divides the lift by it; pure radial flow would divide by 0).
pub(crate) const COS_GAMMA_MIN: f64 = 0.05;

/// The radial lift coefficient (the lift's radial force over q U_R) where cos gamma is held at
/// [`COS_GAMMA_MIN`]: nearly radial flow, at the edge of the reverse-flow circle.
///
/// GenHel's `-cl U_P cos(gamma) / U_T` is the radial part that keeps the lift perpendicular to the
/// section's velocity while cos(gamma) = |U_T| / V_TR (the lift's force . velocity is then zero).
/// With cos(gamma) held at its floor the same expression grows as 1 / U_T without bound: an
/// element that lands within a few mm/s of U_T = 0 in one evaluation gave hub loads of MN and MN m
/// for that evaluation and an impulse in the body rates (an intermittent roll jolt of tens of
/// deg/s in forward flight where the reverse-flow circle reaches the blade elements, 120 kt at
/// 31.5 ft). Here the radial part is the one that keeps the lift perpendicular to the velocity
/// with the held cos(gamma), `-cl U_P U_T (1 / cos(gamma) - cos(gamma)) / U_R^2`: it equals
/// GenHel's where the floor begins (|U_T| = COS_GAMMA_MIN V_TR), goes to zero with U_T, and is
/// bounded by about |cl U_P| / V_TR.
#[inline]
pub(crate) fn radial_lift_held_cos_gamma(
    cl_eff: f64,
    u_t: f64,
    u_p: f64,
    u_rg: f64,
    cos_gamma: f64,
) -> f64 {
    -cl_eff * u_p * u_t * (1.0 / cos_gamma - cos_gamma) / (u_rg * u_rg)
}

/// Loads on one element.
#[inline]
#[must_use]
pub fn element_loads(
    u_t: f64,
    u_n: f64,
    u_r: f64,
    sec: &ElementSection,
    air: &ElementAir,
    model: SectionModel,
    airfoils: &RotorAirfoils,
) -> ElementLoads {
    // GenHel's signs: U_P positive for air flowing up through the section, U_R for outward air.
    let u_p = -u_n;
    let u_rg = -u_r;
    let v_tr = (u_t * u_t + u_r * u_r).sqrt();
    let cos_gamma = if v_tr > 1e-9 {
        (u_t.abs() / v_tr).max(COS_GAMMA_MIN)
    } else {
        1.0
    };
    let alpha_y_deg = yawed_flow_alpha_deg_from_tan(u_t, u_p, sec.tan_theta, cos_gamma);
    let v_section = (u_t * u_t + u_n * u_n).sqrt();
    let mach = v_section / air.speed_of_sound_m_per_s;
    let (cl, cd) = match model {
        SectionModel::GenHelTables => {
            let c = airfoils.coefficients(sec.w_sc1094r8, alpha_y_deg, cos_gamma, mach);
            (c.cl, c.cd)
        }
        SectionModel::LinearLift {
            lift_slope_per_rad,
            cd0,
        } => (lift_slope_per_rad * alpha_y_deg.to_radians(), cd0),
    };
    let cl_eff = cl * sec.lift_fraction;
    let u_tot = (u_t * u_t + u_n * u_n + u_r * u_r).sqrt();
    let q = 0.5 * air.rho_kg_per_m3 * sec.chord_m * sec.dr_m * u_tot;
    let lift_normal = q * cl_eff * u_t / cos_gamma;
    let lift_drag = -q * cl_eff * u_p * cos_gamma;
    let profile_drag = q * cd * u_t;
    let radial_lift = if v_tr > 1e-9 && u_t.abs() / v_tr < COS_GAMMA_MIN {
        radial_lift_held_cos_gamma(cl_eff, u_t, u_p, u_rg, cos_gamma)
    } else if u_t.abs() > 1e-6 {
        -cl_eff * u_p * cos_gamma / u_t
    } else {
        0.0
    };
    ElementLoads {
        f_normal_n: lift_normal + q * cd * u_p,
        f_drag_n: profile_drag + lift_drag,
        f_radial_n: q * (cd + radial_lift) * u_rg,
        lift_normal_n: lift_normal,
        lift_drag_n: lift_drag,
        profile_drag_n: profile_drag,
        alpha_rad: alpha_y_deg.to_radians(),
        u_t,
        u_n,
        cl,
        cd,
        mach,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const SEC: ElementSection = ElementSection {
        tan_theta: 0.2,
        chord_m: 0.53,
        dr_m: 0.2,
        lift_fraction: 1.0,
        w_sc1094r8: 0.0,
    };
    const AIR: ElementAir = ElementAir {
        rho_kg_per_m3: 1.225,
        speed_of_sound_m_per_s: 340.3,
    };

    /// An element at the edge of the reverse-flow circle: mostly radial flow (U_R 40 m/s), a
    /// little up-flow, U_T through zero.
    fn at(u_t: f64) -> (ElementLoads, f64) {
        let airfoils = RotorAirfoils::genhel().unwrap();
        let (u_n, u_r) = (-3.0, 40.0);
        let l = element_loads(
            u_t,
            u_n,
            u_r,
            &SEC,
            &AIR,
            SectionModel::GenHelTables,
            &airfoils,
        );
        let u_tot = (u_t * u_t + u_n * u_n + u_r * u_r).sqrt();
        (l, 0.5 * AIR.rho_kg_per_m3 * SEC.chord_m * SEC.dr_m * u_tot)
    }

    /// The lift's radial part: the radial force less the profile drag's.
    fn radial_lift_n(l: &ElementLoads, q: f64) -> f64 {
        l.f_radial_n - q * l.cd * -40.0
    }

    #[test]
    fn the_lift_stays_perpendicular_to_the_velocity_through_u_t_zero() {
        // Closed form: the lift's force (drag-wise, normal, radial) . (U_T, U_P, U_R) = 0, with
        // U_P = -u_n and U_R = -u_r (GenHel's signs), on both sides of the cos(gamma) floor.
        for u_t in [5.0, 2.5, 2.0, 1.9, 0.5, 1e-3, 1e-5, -1e-5, -0.5, -2.5] {
            let (l, q) = at(u_t);
            let (u_p, u_rg) = (3.0, -40.0);
            let f = [l.lift_drag_n, l.lift_normal_n, radial_lift_n(&l, q)];
            let v = [u_t, u_p, u_rg];
            let dot: f64 = f.iter().zip(&v).map(|(a, b)| a * b).sum();
            let scale = f.iter().map(|x| x * x).sum::<f64>().sqrt() * 40.1;
            // Round-off of the few products above (1e-12 of the force times the speed).
            assert!(
                dot.abs() <= 1e-12 * scale,
                "U_T {u_t}: F.V {dot:e} of {scale:e}"
            );
        }
    }

    #[test]
    fn radial_lift_is_bounded_and_continuous_at_the_reverse_flow_edge() {
        // The bound of the held-cos(gamma) form: |radial lift| <= q |cl| U_P / V_TR * |U_R| (times
        // 1 / (1 - COS_GAMMA_MIN^2) for V_TR^2 against U_R^2). Before, 1 / U_T: at U_T = 1e-5 m/s
        // the element carried some 40 kN radially.
        for u_t in [0.1, 1e-3, 1e-5, 1e-8, 0.0, -1e-8, -1e-5, -0.1] {
            let (l, q) = at(u_t);
            let v_tr = (u_t * u_t + 1600.0f64).sqrt();
            let bound = q * l.cl.abs() * 3.0 / v_tr * 40.0 / (1.0 - COS_GAMMA_MIN.powi(2));
            let r = radial_lift_n(&l, q);
            assert!(
                r.abs() <= bound * (1.0 + 1e-12),
                "U_T {u_t}: {r} N beyond {bound} N"
            );
        }
        // Continuous where the floor begins (|U_T| = 0.05 V_TR = 2.0025 m/s): GenHel's form just
        // outside and the held form just inside differ by what the 2 mm/s between them moves.
        let edge = COS_GAMMA_MIN * 40.0 / (1.0 - COS_GAMMA_MIN.powi(2)).sqrt();
        let (outside, q_o) = at(edge + 1e-3);
        let (inside, q_i) = at(edge - 1e-3);
        let (ro, ri) = (radial_lift_n(&outside, q_o), radial_lift_n(&inside, q_i));
        assert!(
            (ro - ri).abs() <= 1e-2 * ro.abs().max(1.0),
            "{ro} N outside, {ri} N inside"
        );
    }
}
