//! Rotor-disk fields over azimuth x radius (for the report's disk plots): inflow angle, angle of
//! attack, induced and profile drag per unit span, at a given state and inputs.
//!
//! The flapping at an arbitrary azimuth is rebuilt from the multi-blade coordinates of the state
//! (coning and first harmonics; the differential mode has no meaning between the blades), the
//! inflow from the Pitt-Peters states. Not a hot path: it allocates its result.

use super::blade::MAX_ELEMENTS;
use super::flap::BladeFrame;
use super::main_rotor::MainRotor;
use super::{BladeGeometry, RotorInputs, RotorState};

/// One point of the disk.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct DiskSample {
    /// Blade azimuth psi_b of the point, rad (from the tail boom, in the direction of rotation).
    pub psi_rad: f64,
    /// Radial position r / R (R the current radius).
    pub r_over_r: f64,
    /// atan2(U_P, U_T), rad: positive for air flowing down through the disk.
    pub inflow_angle_rad: f64,
    /// Section angle of attack alpha_y (GenHel's yawed-flow angle), rad.
    pub alpha_rad: f64,
    /// Induced drag (in-plane component of the lift, opposing rotation), N/m.
    pub induced_drag_n_per_m: f64,
    /// Profile drag (in-plane component of the drag), N/m.
    pub profile_drag_n_per_m: f64,
    /// Normal force (up), N/m.
    pub normal_force_n_per_m: f64,
    /// Section Mach number sqrt(U_T^2 + U_P^2) / a (the radial flow excluded).
    pub mach: f64,
}

impl MainRotor {
    /// Sample the disk at `n_psi` azimuths (0..2 pi) and `n_r` radii (root cut-out .. tip,
    /// at most [`MAX_ELEMENTS`]).
    #[must_use]
    pub fn sample_disk(
        &self,
        x: &RotorState,
        u: &RotorInputs,
        n_psi: usize,
        n_r: usize,
    ) -> Vec<DiskSample> {
        let n_r = n_r.clamp(2, MAX_ELEMENTS);
        let mut pre = self.prepare(u);
        let out = self.evaluate(x, u);
        let om = u.omega_rad_per_s;
        // Elements of unit width at the sample radii.
        let blade = self.morphing_blade();
        let r0 = blade.root_cutout_m();
        let radius = pre.radius_m;
        let e = self.hinge_m();
        let b_r = self.config().tip_loss_factor * radius;
        let el = std::sync::Arc::make_mut(&mut pre.elements);
        el.n = n_r;
        for i in 0..n_r {
            let r = r0 + (radius - r0) * i as f64 / (n_r - 1) as f64;
            el.r_m[i] = r;
            el.s_m[i] = r - e;
            el.dr_m[i] = 1.0;
            el.lift_fraction[i] = if r <= b_r { 1.0 } else { 0.0 };
            el.sliding_share[i] = if r > blade.junction_m() { 1.0 } else { 0.0 };
            match self.config().geometry {
                BladeGeometry::Morphing => {
                    let s = blade.section(r, radius);
                    el.chord_m[i] = s.chord_m;
                    el.twist_rad[i] = s.twist_rad;
                    el.tan_twist[i] = s.twist_rad.tan();
                    el.w_sc1094r8[i] = s.w_sc1094r8;
                }
                BladeGeometry::Uniform { chord_m } => {
                    el.chord_m[i] = chord_m;
                    el.twist_rad[i] = 0.0;
                    el.tan_twist[i] = 0.0;
                    el.w_sc1094r8[i] = 0.0;
                }
            }
        }
        let mut samples = Vec::with_capacity(n_psi * n_r);
        for j in 0..n_psi {
            let psi = std::f64::consts::TAU * j as f64 / n_psi as f64;
            let (sp, cp) = psi.sin_cos();
            let beta = out.beta0_rad + out.beta1c_rad * cp + out.beta1s_rad * sp;
            let beta_dot = out.beta0_dot
                + (out.beta1c_dot + om * out.beta1s_rad) * cp
                + (out.beta1s_dot - om * out.beta1c_rad) * sp;
            let sc_beta = beta.sin_cos();
            let f = BladeFrame::from_sin_cos((sp, cp), sc_beta);
            let (vb0, vb1) = MainRotor::blade_velocity(&pre, &f, sc_beta.1, beta_dot);
            let theta_b = self.blade_pitch(u, psi, (sp, cp), beta);
            let lam_h = x.lambda[1] * sp + x.lambda[2] * cp;
            for i in 0..n_r {
                let r = self.element(
                    &pre,
                    &f,
                    &vb0,
                    &vb1,
                    theta_b.tan(),
                    x.lambda[0],
                    lam_h,
                    sc_beta,
                    i,
                );
                samples.push(DiskSample {
                    psi_rad: psi,
                    r_over_r: pre.elements.r_m[i] / radius,
                    inflow_angle_rad: r.inflow_angle_rad(),
                    alpha_rad: r.alpha_rad,
                    induced_drag_n_per_m: r.lift_drag_n,
                    profile_drag_n_per_m: r.profile_drag_n,
                    normal_force_n_per_m: r.f_normal_n,
                    mach: r.mach,
                });
            }
        }
        samples
    }
}
