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
    let radial_lift = if u_t.abs() > 1e-6 {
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
