//! `MainRotor`: construction from the UH-60A data and the per-instant evaluation.
//!
//! Conventions (tested in `tests/rotor_conventions.rs`):
//! - shaft axes: the body axes turned 3 deg nose-down about y (GenHel ITHSH = -3 deg: the
//!   shaft, and the thrust, lean forward); x forward, y right, z down along the shaft;
//! - psi_b from the tail boom, counter-clockwise seen from above: the advancing blade is on the
//!   right at psi_b = 90 deg;
//! - blade pitch
//!   `theta = theta0 + twist(r) + theta1c cos(psi_b + d_sp) + theta1s sin(psi_b + d_sp) - tan(delta3) beta`
//!   with `d_sp = RotorConfig::swashplate_phase_rad`, 0 by default: the inputs are the blade pitch
//!   harmonics of the contract, the mixer (`crate::mixer`) having applied GenHel's swashplate
//!   phase DELSP = -9.7 deg already. Setting d_sp = DELSP makes the rotor take J-GenHel's
//!   swashplate cyclic directly (same psi_b convention); delta3 = 0 on the UH-60A main rotor;
//! - flap beta positive up; multi-blade coordinates
//!   `beta0 = sum beta_k / 4`, `beta1c = sum beta_k cos psi_k / 2`, `beta1s = sum beta_k sin psi_k / 2`,
//!   `betad = sum (-1)^k beta_k / 4`; beta1c > 0 is the disk tilted forward (low at the nose,
//!   psi = 180 deg), beta1s > 0 tilted to the left (low on the retreating side).

use std::cell::RefCell;
use std::f64::consts::{FRAC_PI_2, TAU};
use std::sync::Arc;

use super::blade::{BladeElements, BladeGeometry};
use super::element::{element_loads, ElementAir, ElementLoads, ElementSection, SectionModel};
use super::flap::{
    blade_acceleration, flap_acceleration, inertial_hub_loads, BladeFrame, BladeMass, FlapStops,
    HubMotion,
};
use super::inflow::{DiskFlow, InflowForcing, PittPeters, WakeCurvature};
use super::lanes::{element_loads4, neg, ElementSection4, F4, V4};
use super::{RotorInputs, RotorOutput, RotorState};
use crate::airfoil::RotorAirfoils;
use crate::data::{self, DataError};
use crate::loads::{Loads, Vec3};
use crate::morphing::{BladeKind, BladeProperties, MorphingBlade};
use crate::units::{DEG_TO_RAD, FT_TO_M};

/// Fixed geometry of the main rotor installation.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RotorGeometry {
    /// Fuselage station of the hub centre, in (positive aft).
    pub hub_fs_in: f64,
    /// Buttline of the hub centre, in (positive right).
    pub hub_bl_in: f64,
    /// Waterline of the hub centre, in (positive up).
    pub hub_wl_in: f64,
    /// Forward tilt of the shaft, rad (positive: thrust leans forward).
    pub shaft_forward_tilt_rad: f64,
    /// Nominal rotor speed, rad/s (UH-60A: 27, 258 rpm).
    pub omega_nominal_rad_per_s: f64,
    /// Radius of the baseline (unmorphed) blade, m (26.83 ft).
    pub baseline_radius_m: f64,
    /// Number of blades (4; the rotor state holds exactly four).
    pub number_of_blades: usize,
}

/// Where the blade's mass properties come from.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum BladeMassModel {
    /// The project's variable-span blade at the current radius (the default).
    Morphing,
    /// Uniform mass per unit length from the hinge to the tip (closed-form checks).
    Uniform {
        /// Mass per unit length, kg/m.
        mass_per_m: f64,
    },
}

/// Modelling choices of the main rotor.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RotorConfig {
    /// Blade elements per blade (default from the convergence study in `docs/rotor.md`).
    pub elements_per_blade: usize,
    /// Tip-loss factor B: no lift outboard of B R (CR-166309 BTLMR = 0.97; 1 = none, as J-GenHel).
    pub tip_loss_factor: f64,
    /// Phase added to psi_b in the cyclic pitch, rad: 0 when the inputs are blade pitch
    /// harmonics (the contract; the mixer applies DELSP), GenHel's DELSP for swashplate cyclic.
    pub swashplate_phase_rad: f64,
    /// Pitch-flap coupling tan(delta3).
    pub delta3_tan: f64,
    /// How the section coefficients are obtained (default: GenHel's tables).
    pub section_model: SectionModel,
    /// The spanwise aerodynamic layout (default: the morphing blade).
    pub geometry: BladeGeometry,
    /// Where the blade mass properties come from (default: the morphing blade at the current
    /// radius).
    pub mass_model: BladeMassModel,
    /// Flap stop angles and contact stiffness (default: +25 / -10 deg, estimates; see
    /// [`FlapStops`]).
    pub flap_stops: FlapStops,
    /// Integrate the Pitt-Peters states (false: lambda_dot = 0, inflow frozen at the state).
    pub inflow_dynamics: bool,
    /// Keller's static wake curvature with this K_R in the inflow (`None`: plain Pitt-Peters;
    /// [`super::inflow::KELLER_HOVER_KR`] is Keller's theoretical value; see `inflow.rs`).
    pub wake_curvature_kr: Option<f64>,
    /// Flap hinge offset other than the data's 1.25 ft (closed-form checks with
    /// [`BladeMassModel::Uniform`]; the morphing blade's integrals are about the data's hinge).
    pub hinge_offset_override_m: Option<f64>,
}

/// Default elements per blade (convergence study, `docs/rotor.md`).
pub const DEFAULT_ELEMENTS_PER_BLADE: usize = 20;

#[derive(serde::Deserialize)]
struct ParamsFile {
    main_rotor: Mr,
}

#[derive(serde::Deserialize)]
struct Mr {
    number_of_blades: usize,
    radius_ft: f64,
    omega_nominal_rad_per_s: f64,
    shaft_tilt_forward_deg: f64,
    swashplate_phase_angle_deg: f64,
    delta3_deg: f64,
    tip_loss_factor_cr166309: f64,
    hub_location_in: HubLocation,
}

#[derive(serde::Deserialize)]
struct HubLocation {
    fs: f64,
    wl: f64,
    bl: f64,
}

/// The UH-60A main rotor with the project's variable-span blade or the UH-60A baseline blade
/// ([`BladeKind`], chosen when it is built).
#[derive(Debug, Clone)]
pub struct MainRotor {
    config: RotorConfig,
    genhel_swashplate_phase_rad: f64,
    geometry: RotorGeometry,
    blade: MorphingBlade,
    airfoils: RotorAirfoils,
    inflow: PittPeters,
    sin_tilt: f64,
    cos_tilt: f64,
    /// Element layout and mass properties at the last radius evaluated: both depend only on the
    /// radius once the rotor is built, and the radius is constant over most of a flight, so they
    /// are computed again only when it changes (the layout is ~1/6 of an evaluation).
    radius_cache: RefCell<Option<RadiusCache>>,
}

/// What `MainRotor::prepare` derives from the radius alone.
#[derive(Debug, Clone)]
struct RadiusCache {
    radius_m: f64,
    /// Shared with each evaluation's `Prepared` (a few kB: not copied per evaluation).
    elements: Arc<BladeElements>,
    props: BladeProperties,
}

impl MainRotor {
    /// The UH-60A main rotor with the variable-span blade from the shipped data (converted to SI
    /// once, here).
    pub fn uh60a() -> Result<Self, DataError> {
        Self::uh60a_with_blade(BladeKind::Morphing)
    }

    /// The UH-60A main rotor with the blade of the given kind.
    pub fn uh60a_with_blade(kind: BladeKind) -> Result<Self, DataError> {
        let p: ParamsFile =
            toml::from_str(data::UH60A_GENHEL_PARAMETERS).map_err(|e| DataError::Invalid {
                file: "uh60a_genhel_parameters.toml",
                reason: e.to_string(),
            })?;
        let mr = p.main_rotor;
        if mr.number_of_blades != 4 {
            return Err(DataError::Invalid {
                file: "uh60a_genhel_parameters.toml",
                reason: "the rotor state holds exactly 4 blades".into(),
            });
        }
        let geometry = RotorGeometry {
            hub_fs_in: mr.hub_location_in.fs,
            hub_bl_in: mr.hub_location_in.bl,
            hub_wl_in: mr.hub_location_in.wl,
            shaft_forward_tilt_rad: mr.shaft_tilt_forward_deg * DEG_TO_RAD,
            omega_nominal_rad_per_s: mr.omega_nominal_rad_per_s,
            baseline_radius_m: mr.radius_ft * FT_TO_M,
            number_of_blades: mr.number_of_blades,
        };
        let config = RotorConfig {
            elements_per_blade: DEFAULT_ELEMENTS_PER_BLADE,
            tip_loss_factor: mr.tip_loss_factor_cr166309,
            swashplate_phase_rad: 0.0,
            delta3_tan: (mr.delta3_deg * DEG_TO_RAD).tan(),
            section_model: SectionModel::GenHelTables,
            geometry: BladeGeometry::Morphing,
            mass_model: BladeMassModel::Morphing,
            flap_stops: FlapStops {
                // Estimates (no UH-60A source): see docs/rotor.md.
                up_rad: 25.0 * DEG_TO_RAD,
                down_rad: -10.0 * DEG_TO_RAD,
                stiffness_per_inertia: (4.0 * mr.omega_nominal_rad_per_s).powi(2),
                damping_ratio: 0.3,
            },
            inflow_dynamics: true,
            wake_curvature_kr: None,
            hinge_offset_override_m: None,
        };
        let blade = MorphingBlade::uh60a_of(kind)?;
        let airfoils = RotorAirfoils::genhel()?;
        let mut rotor = Self::from_parts(config, geometry, blade, airfoils);
        rotor.genhel_swashplate_phase_rad = mr.swashplate_phase_angle_deg * DEG_TO_RAD;
        Ok(rotor)
    }

    fn from_parts(
        config: RotorConfig,
        geometry: RotorGeometry,
        blade: MorphingBlade,
        airfoils: RotorAirfoils,
    ) -> Self {
        let (sin_tilt, cos_tilt) = geometry.shaft_forward_tilt_rad.sin_cos();
        Self {
            config,
            genhel_swashplate_phase_rad: 0.0,
            geometry,
            blade,
            airfoils,
            inflow: PittPeters,
            sin_tilt,
            cos_tilt,
            radius_cache: RefCell::new(None),
        }
    }

    /// The same rotor with other modelling choices.
    #[must_use]
    pub fn with_config(&self, config: RotorConfig) -> Self {
        let mut r = Self::from_parts(
            config,
            self.geometry,
            self.blade.clone(),
            self.airfoils.clone(),
        );
        r.genhel_swashplate_phase_rad = self.genhel_swashplate_phase_rad;
        r
    }

    /// The same rotor with Keller's static wake curvature in its inflow at his theoretical
    /// K_R ([`super::inflow::KELLER_HOVER_KR`]) when `on`, plain Pitt-Peters when not.
    #[must_use]
    pub fn with_wake_curvature(&self, on: bool) -> Self {
        self.with_config(RotorConfig {
            wake_curvature_kr: on.then_some(super::inflow::KELLER_HOVER_KR),
            ..self.config
        })
    }

    /// GenHel's swashplate phase DELSP (rad, -9.7 deg) from the data.
    #[must_use]
    pub fn genhel_swashplate_phase_rad(&self) -> f64 {
        self.genhel_swashplate_phase_rad
    }

    /// The modelling choices the rotor was built with.
    #[must_use]
    pub fn config(&self) -> &RotorConfig {
        &self.config
    }

    /// The fixed installation geometry (hub position, shaft tilt, nominal speed, baseline radius).
    #[must_use]
    pub fn geometry(&self) -> RotorGeometry {
        self.geometry
    }

    /// The blade design (the variable-span blade or the baseline blade).
    #[must_use]
    pub fn morphing_blade(&self) -> &MorphingBlade {
        &self.blade
    }

    /// Which blade the rotor flies.
    #[must_use]
    pub fn blade_kind(&self) -> BladeKind {
        self.blade.kind()
    }

    /// The SC1095 / SC1094R8 tables and the yawed-flow constants.
    #[must_use]
    pub fn airfoils(&self) -> &RotorAirfoils {
        &self.airfoils
    }

    /// Radius range of the blade, m (one point for the baseline blade).
    #[must_use]
    pub fn radius_range_m(&self) -> (f64, f64) {
        self.blade.radius_range_m()
    }

    /// Flap hinge offset in use, m.
    #[must_use]
    pub fn hinge_m(&self) -> f64 {
        self.config
            .hinge_offset_override_m
            .unwrap_or_else(|| self.blade.hinge_m())
    }

    /// Mass properties of one blade at rotor radius `radius_m` (clamped to the range).
    #[must_use]
    pub fn blade_properties(&self, radius_m: f64) -> BladeProperties {
        match self.config.mass_model {
            BladeMassModel::Morphing => self.blade.properties(radius_m),
            BladeMassModel::Uniform { mass_per_m } => {
                let (r, _) = self.blade.clamp_radius(radius_m);
                let e = self.hinge_m();
                let l = r - e;
                let m = mass_per_m * l;
                let s = mass_per_m * l * l / 2.0;
                let i = mass_per_m * l * l * l / 3.0;
                // No sliding section: this model's radius rate moves no mass.
                BladeProperties {
                    mass_kg: m,
                    first_moment_kg_m: s,
                    flap_inertia_kg_m2: i,
                    polar_inertia_kg_m2: i + 2.0 * e * s + e * e * m,
                    sliding_mass_kg: 0.0,
                    sliding_first_moment_kg_m: 0.0,
                }
            }
        }
    }

    /// Polar inertia of all blades about the shaft, kg m^2 (hub and drive train excluded).
    #[must_use]
    pub fn polar_inertia_kg_m2(&self, radius_m: f64) -> f64 {
        self.geometry.number_of_blades as f64 * self.blade_properties(radius_m).polar_inertia_kg_m2
    }

    /// Body vector -> shaft axes.
    #[inline]
    fn to_shaft(&self, v: &Vec3) -> Vec3 {
        Vec3::new(
            self.cos_tilt * v.x + self.sin_tilt * v.z,
            v.y,
            -self.sin_tilt * v.x + self.cos_tilt * v.z,
        )
    }

    /// Shaft vector -> body axes.
    #[inline]
    fn to_body(&self, v: &Vec3) -> Vec3 {
        Vec3::new(
            self.cos_tilt * v.x - self.sin_tilt * v.z,
            v.y,
            self.sin_tilt * v.x + self.cos_tilt * v.z,
        )
    }

    /// Cyclic + collective pitch of a blade at azimuth psi (rad), without twist, given
    /// (sin psi, cos psi) (used directly when there is no swashplate phase, the default).
    #[inline]
    pub(crate) fn blade_pitch(
        &self,
        u: &RotorInputs,
        psi: f64,
        (sp, cp): (f64, f64),
        beta: f64,
    ) -> f64 {
        let d = self.config.swashplate_phase_rad;
        let (sa, ca) = if d == 0.0 {
            (sp, cp)
        } else {
            (psi + d).sin_cos()
        };
        u.theta0_rad + u.theta1c_rad * ca + u.theta1s_rad * sa - self.config.delta3_tan * beta
    }

    /// Element layout and blade mass properties at `radius_m` (already clamped), from the cache
    /// when the radius is the last one evaluated (bit-identical: the same function of the same
    /// inputs, the configuration being fixed at construction).
    fn radius_dependent(&self, radius_m: f64) -> (Arc<BladeElements>, BladeProperties) {
        let mut cache = self.radius_cache.borrow_mut();
        if let Some(c) = cache.as_ref() {
            if c.radius_m.to_bits() == radius_m.to_bits() {
                return (Arc::clone(&c.elements), c.props);
            }
        }
        let elements = Arc::new(BladeElements::layout(
            self.config.elements_per_blade,
            self.hinge_m(),
            radius_m,
            self.config.tip_loss_factor,
            self.config.geometry,
            &self.blade,
        ));
        let props = self.blade_properties(radius_m);
        *cache = Some(RadiusCache {
            radius_m,
            elements: Arc::clone(&elements),
            props,
        });
        (elements, props)
    }

    /// Per-instant quantities shared by `evaluate` and the disk sampler.
    pub(crate) fn prepare(&self, u: &RotorInputs) -> Prepared {
        let (radius_m, radius_clamped) = self.blade.clamp_radius(u.radius_m);
        let (elements, props) = self.radius_dependent(radius_m);
        let mass = BladeMass {
            mass_kg: props.mass_kg,
            s_kg_m: props.first_moment_kg_m,
            i_kg_m2: props.flap_inertia_kg_m2,
            hinge_m: self.hinge_m(),
            sliding_mass_kg: props.sliding_mass_kg,
            sliding_s_kg_m: props.sliding_first_moment_kg_m,
        };
        // Normalisations need a turning rotor; a stopped rotor is evaluated as barely turning.
        let omega = u.omega_rad_per_s;
        let omega_norm = omega.abs().max(1e-3);
        let hub = HubMotion {
            omega_h: self.to_shaft(&u.omega_body_rad_per_s),
            omega_dot_h: self.to_shaft(&u.omega_dot_body_rad_per_s2),
            specific_force_h: self.to_shaft(&u.hub_specific_force_body_m_per_s2),
            omega_rotor: omega,
            omega_rotor_dot: u.omega_dot_rad_per_s2,
        };
        let v_hub_h = self.to_shaft(&u.hub_velocity_body_m_per_s);
        Prepared {
            radius_m,
            // A radius held at a limit does not move.
            radius_dot_m_per_s: if radius_clamped {
                0.0
            } else {
                u.radius_dot_m_per_s
            },
            radius_clamped,
            elements,
            mass,
            hub,
            v_hub_h,
            omega_r: omega_norm * radius_m,
            inv_radius_per_m: 1.0 / radius_m,
            air: ElementAir {
                rho_kg_per_m3: u.rho_kg_per_m3,
                speed_of_sound_m_per_s: u.speed_of_sound_m_per_s,
            },
        }
    }

    /// Loads of one blade element at distance `s` from the hinge, given the blade's velocity
    /// coefficients (the velocity of a blade point relative to the air is `vb0 + s vb1`): the
    /// one-blade form of the element loop of [`Self::evaluate`], for the disk sampler (whose
    /// integrals `tests/rotor_disk.rs` checks against `evaluate`).
    #[inline]
    #[allow(clippy::too_many_arguments)]
    pub(crate) fn element(
        &self,
        pre: &Prepared,
        f: &BladeFrame,
        vb0: &Vec3,
        vb1: &Vec3,
        tan_theta_b: f64,
        lambda0: f64,
        lambda_harmonic: f64,
        (sb, cb): (f64, f64),
        i: usize,
    ) -> ElementLoads {
        let el = &pre.elements;
        let s = el.s_m[i];
        let lam = lambda0 + el.r_m[i] * pre.inv_radius_per_m * lambda_harmonic;
        let v_i = pre.omega_r * lam;
        // The air moves down through the disk at v_i: relative to it the blade moves up.
        let v = vb0 + vb1 * s;
        let u_t = v.dot(&f.e_t);
        let u_n = v.dot(&f.e_n) + v_i * cb;
        let mut u_r = v.dot(&f.e_b) + v_i * sb;
        if let Some(slide) = pre.sliding_velocity_m_per_s(i) {
            u_r += slide;
        }
        let sec = ElementSection {
            // tan(theta_b + twist) by the addition theorem.
            tan_theta: (tan_theta_b + el.tan_twist[i]) / (1.0 - tan_theta_b * el.tan_twist[i]),
            chord_m: el.chord_m[i],
            dr_m: el.dr_m[i],
            lift_fraction: el.lift_fraction[i],
            w_sc1094r8: el.w_sc1094r8[i],
        };
        element_loads(
            u_t,
            u_n,
            u_r,
            &sec,
            &pre.air,
            self.config.section_model,
            &self.airfoils,
        )
    }

    /// Velocity coefficients of blade points relative to the air (without induced velocity):
    /// v(s) = vb0 + s vb1.
    #[inline]
    pub(crate) fn blade_velocity(
        pre: &Prepared,
        f: &BladeFrame,
        cos_beta: f64,
        beta_dot: f64,
    ) -> (Vec3, Vec3) {
        let e = pre.mass.hinge_m;
        let om = pre.hub.omega_rotor;
        let w = pre.hub.omega_h;
        let cb = cos_beta;
        let vb0 = pre.v_hub_h + w.cross(&(f.e_r * e)) + f.e_t * (om * e);
        let vb1 = w.cross(&f.e_b) + f.e_t * (om * cb) + f.e_n * beta_dot;
        (vb0, vb1)
    }

    /// State derivative and outputs at (state, inputs). Pure; allocates nothing.
    #[must_use]
    pub fn evaluate(&self, x: &RotorState, u: &RotorInputs) -> RotorOutput {
        let pre = self.prepare(u);
        let e = pre.mass.hinge_m;
        let n = pre.elements.n;
        let mut f_total = Vec3::zeros();
        let mut m_total = Vec3::zeros();
        let mut f_aero = Vec3::zeros();
        let mut m_aero = Vec3::zeros();
        let mut stop_hit = false;
        let mut dx = RotorState {
            psi: u.omega_rad_per_s,
            ..RotorState::default()
        };
        let sc_psi = blade_azimuth_sin_cos(x.psi);
        // Per-blade kinematics, then the element loop with the four blades in the lanes.
        let mut frames = [BladeFrame::new(0.0, 0.0); 4];
        let mut vb = [(Vec3::zeros(), Vec3::zeros()); 4];
        let (mut tan_theta_b, mut lam_h, mut sb, mut cb) = ([0.0; 4], [0.0; 4], [0.0; 4], [0.0; 4]);
        for (k, &(sp, cp)) in sc_psi.iter().enumerate() {
            let psi = x.psi + k as f64 * FRAC_PI_2;
            let beta = x.beta[k];
            let sc_beta = beta.sin_cos();
            frames[k] = BladeFrame::from_sin_cos((sp, cp), sc_beta);
            vb[k] = Self::blade_velocity(&pre, &frames[k], sc_beta.1, x.beta_dot[k]);
            tan_theta_b[k] = self.blade_pitch(u, psi, (sp, cp), beta).tan();
            lam_h[k] = x.lambda[1] * sp + x.lambda[2] * cp;
            (sb[k], cb[k]) = sc_beta;
        }
        let lanes = |v: fn(&BladeFrame) -> Vec3| V4::from_blades(frames.each_ref().map(v));
        let (e_r, e_t, e_b, e_n) = (
            lanes(|f| f.e_r),
            lanes(|f| f.e_t),
            lanes(|f| f.e_b),
            lanes(|f| f.e_n),
        );
        let vb0 = V4::from_blades(vb.map(|v| v.0));
        let vb1 = V4::from_blades(vb.map(|v| v.1));
        let (tan_theta_b, lam_h) = (F4::from(tan_theta_b), F4::from(lam_h));
        let (sb, cb) = (F4::from(sb), F4::from(cb));
        let sp = F4::from(sc_psi.map(|v| v.0));
        let cp = F4::from(sc_psi.map(|v| v.1));
        let e4 = F4::splat(e);
        let hinge_arm = e_r.scale(e4);
        let el = &*pre.elements;
        let mut fb = V4::ZERO;
        let mut mb = V4::ZERO;
        let mut hinge_moment = F4::ZERO;
        let (mut p_ind4, mut p_prof4) = (F4::ZERO, F4::ZERO);
        let (mut tm_s, mut tm_c) = (F4::ZERO, F4::ZERO);
        for i in 0..n {
            let s = F4::splat(el.s_m[i]);
            let lam = F4::splat(x.lambda[0]) + F4::splat(el.r_m[i] * pre.inv_radius_per_m) * lam_h;
            let v_i = F4::splat(pre.omega_r) * lam;
            // The air moves down through the disk at v_i: relative to it the blade moves up.
            let v = vb0.add(&vb1.scale(s));
            let u_t = v.dot(&e_t);
            let u_n = v.dot(&e_n) + v_i * cb;
            let mut u_r = v.dot(&e_b) + v_i * sb;
            if let Some(slide) = pre.sliding_velocity_m_per_s(i) {
                u_r += F4::splat(slide);
            }
            let tw = F4::splat(el.tan_twist[i]);
            let sec = ElementSection4 {
                // tan(theta_b + twist) by the addition theorem.
                tan_theta: (tan_theta_b + tw) / (F4::ONE - tan_theta_b * tw),
                chord_m: el.chord_m[i],
                dr_m: el.dr_m[i],
                lift_fraction: el.lift_fraction[i],
                w_sc1094r8: el.w_sc1094r8[i],
            };
            let l = element_loads4(
                u_t,
                u_n,
                u_r,
                &sec,
                &pre.air,
                self.config.section_model,
                &self.airfoils,
            );
            let fv = e_n
                .scale(l.f_normal_n)
                .sub(&e_t.scale(l.f_drag_n))
                .add(&e_b.scale(l.f_radial_n));
            let pos = hinge_arm.add(&e_b.scale(s));
            fb = fb.add(&fv);
            mb = mb.add(&pos.cross(&fv));
            hinge_moment += s * l.f_normal_n;
            p_ind4 += l.lift_normal_n * v_i * cb;
            p_prof4 += l.profile_drag_n * u_t;
            // Disk loading harmonics: upward force times its in-plane arm.
            let up = neg(fv.z);
            let arm = e4 + s * cb;
            tm_s += up * arm * sp;
            tm_c += up * arm * cp;
        }
        let hinge_moment = hinge_moment.to_array();
        for k in 0..4 {
            let (f, beta, beta_dot) = (&frames[k], x.beta[k], x.beta_dot[k]);
            let acc = blade_acceleration(f, beta, beta_dot, e, pre.radius_dot_m_per_s, &pre.hub);
            let (m_stop, hit) = self
                .config
                .flap_stops
                .moment_nm(beta, beta_dot, pre.mass.i_kg_m2);
            stop_hit |= hit;
            let beta_ddot = flap_acceleration(f, &acc, &pre.mass, hinge_moment[k] + m_stop);
            let (fi, mi) = inertial_hub_loads(f, &acc, &pre.mass, beta_ddot);
            let (fb_k, mb_k) = (fb.blade(k), mb.blade(k));
            f_aero += fb_k;
            m_aero += mb_k;
            f_total += fb_k + fi;
            m_total += mb_k + mi;
            dx.beta[k] = beta_dot;
            dx.beta_dot[k] = beta_ddot;
        }
        let p_ind = p_ind4.reduce_add();
        let p_prof = p_prof4.reduce_add();
        let thrust_moment_s = tm_s.reduce_add();
        let thrust_moment_c = tm_c.reduce_add();

        // Multi-blade coordinates.
        let om = u.omega_rad_per_s;
        let mut mbc = [0.0; 8];
        for (k, &(sp, cp)) in sc_psi.iter().enumerate() {
            let sign = if k % 2 == 0 { 1.0 } else { -1.0 };
            let (b, bd) = (x.beta[k], x.beta_dot[k]);
            mbc[0] += b / 4.0;
            mbc[1] += b * sp / 2.0;
            mbc[2] += b * cp / 2.0;
            mbc[3] += sign * b / 4.0;
            mbc[4] += bd / 4.0;
            mbc[5] += (bd * sp + b * om * cp) / 2.0;
            mbc[6] += (bd * cp - b * om * sp) / 2.0;
            mbc[7] += sign * bd / 4.0;
        }

        // Inflow.
        let r = pre.radius_m;
        let omega = u.omega_rad_per_s.abs().max(1e-3);
        let norm = u.rho_kg_per_m3 * std::f64::consts::PI * r * r * pre.omega_r * pre.omega_r;
        let thrust_n = -f_aero.z;
        let forcing = InflowForcing {
            ct: thrust_n / norm,
            c1s: thrust_moment_s / (norm * r),
            c1c: thrust_moment_c / (norm * r),
        };
        let flow = DiskFlow {
            mu_x: pre.v_hub_h.x / pre.omega_r,
            mu_y: pre.v_hub_h.y / pre.omega_r,
            mu_z: pre.v_hub_h.z / pre.omega_r,
        };
        let scale_rate = u.omega_dot_rad_per_s2 / omega + u.radius_dot_m_per_s / r;
        // The tip-path plane's rates for the wake curvature: the shaft's rate minus the disk's
        // tilt rate relative to it (beta1s > 0 tilts it left, beta1c > 0 forward).
        let curvature = self.config.wake_curvature_kr.map(|kr| WakeCurvature {
            kr,
            p_tpp: (pre.hub.omega_h.x - mbc[5]) / omega,
            q_tpp: (pre.hub.omega_h.y - mbc[6]) / omega,
        });
        let rates = self.inflow.rates_with_curvature(
            &x.lambda,
            &forcing,
            &flow,
            omega,
            scale_rate,
            curvature.as_ref(),
        );
        if self.config.inflow_dynamics {
            dx.lambda = rates.lambda_dot;
        }

        let torque_nm = m_aero.z;
        let power_total_w = torque_nm * om;
        RotorOutput {
            state_dot: dx,
            hub_loads_body: Loads {
                force_n: self.to_body(&f_total),
                moment_nm: self.to_body(&m_total),
            },
            thrust_n,
            torque_nm,
            power_induced_w: p_ind,
            power_profile_w: p_prof,
            power_total_w,
            beta0_rad: mbc[0],
            beta1s_rad: mbc[1],
            beta1c_rad: mbc[2],
            betad_rad: mbc[3],
            beta0_dot: mbc[4],
            beta1s_dot: mbc[5],
            beta1c_dot: mbc[6],
            betad_dot: mbc[7],
            wake_skew_rad: rates.wake_skew_rad,
            induced_velocity_m_per_s: x.lambda[0] * pre.omega_r,
            ct: forcing.ct,
            c1s: forcing.c1s,
            c1c: forcing.c1c,
            power_remainder_w: power_total_w - p_ind - p_prof,
            radius_clamped: pre.radius_clamped,
            radius_used_m: pre.radius_m,
            flap_stop_hit: stop_hit,
        }
    }
}

/// (sin, cos) of the four blades' azimuths psi + k pi/2 from one sin_cos: a quarter turn swaps
/// and negates them, exactly.
#[inline]
#[must_use]
pub(crate) fn blade_azimuth_sin_cos(psi: f64) -> [(f64, f64); 4] {
    let (s, c) = psi.sin_cos();
    [(s, c), (c, -s), (-s, -c), (-c, s)]
}

/// Wrap an azimuth into [0, 2 pi).
#[inline]
#[must_use]
pub fn wrap_azimuth(psi: f64) -> f64 {
    let w = psi.rem_euclid(TAU);
    if w >= TAU {
        0.0
    } else {
        w
    }
}

/// Per-instant data of an evaluation.
#[derive(Debug, Clone)]
pub(crate) struct Prepared {
    pub radius_m: f64,
    /// Rate of the radius, m/s: the sliding section's velocity along the blade.
    pub radius_dot_m_per_s: f64,
    pub radius_clamped: bool,
    pub elements: Arc<BladeElements>,
    pub mass: BladeMass,
    pub hub: HubMotion,
    pub v_hub_h: Vec3,
    pub omega_r: f64,
    /// 1 / radius_m (the induced-velocity distribution is linear in r / R).
    pub inv_radius_per_m: f64,
    pub air: ElementAir,
}

impl Prepared {
    /// Radial velocity (m/s, outward along the blade) of element `i`'s material while the span
    /// changes: R_dot on the sliding section, zero on the fixed one, R_dot times the sliding share
    /// of an element across the junction; `None` at a constant span (the loads are then those of
    /// a fixed blade, bit for bit).
    #[inline]
    pub fn sliding_velocity_m_per_s(&self, i: usize) -> Option<f64> {
        (self.radius_dot_m_per_s != 0.0)
            .then(|| self.radius_dot_m_per_s * self.elements.sliding_share[i])
    }
}
