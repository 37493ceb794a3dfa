//! Blade elements at the current radius: positions, widths, chord, twist and airfoil share,
//! structure-of-arrays on the stack (no allocation), recomputed at every evaluation because
//! the radius may change during a run.
//!
//! Spacing as GenHel (J-GenHel `rseg`): N segments of equal annulus area between the root
//! cut-out r0 = e + SPAR and the tip R; the outer edge of segment i (1..N) is at
//! r_i = sqrt(r0^2 + i (R^2 - r0^2) / N). Each element's control point is the radius that halves
//! its annulus area, sqrt((r_{i-1}^2 + r_i^2) / 2).

use crate::morphing::MorphingBlade;

/// Largest number of elements per blade.
pub const MAX_ELEMENTS: usize = 64;

/// Spanwise aerodynamic layout of the blade.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum BladeGeometry {
    /// The project's variable-span blade (`crate::morphing`).
    Morphing,
    /// Constant chord, no twist, one airfoil mix (for closed-form checks).
    Uniform {
        /// Chord of the whole blade, m.
        chord_m: f64,
    },
}

/// Elements of one blade (all blades are identical).
#[derive(Debug, Clone, Copy)]
pub struct BladeElements {
    /// Number of elements in use (1..=[`MAX_ELEMENTS`]); the arrays beyond it are unused.
    pub n: usize,
    /// Control-point radius from the shaft, m.
    pub r_m: [f64; MAX_ELEMENTS],
    /// Distance of the control point from the flap hinge along the blade, m.
    pub s_m: [f64; MAX_ELEMENTS],
    /// Spanwise width of each element, m.
    pub dr_m: [f64; MAX_ELEMENTS],
    /// Chord at each control point, m.
    pub chord_m: [f64; MAX_ELEMENTS],
    /// Built-in twist at each control point, rad (zero at the root: GenHel's collective reference).
    pub twist_rad: [f64; MAX_ELEMENTS],
    /// tan(twist), so that tan(theta_b + twist) needs no tan per element.
    pub tan_twist: [f64; MAX_ELEMENTS],
    /// Share of SC1094R8 in each element's section (0 = SC1095, 1 = SC1094R8).
    pub w_sc1094r8: [f64; MAX_ELEMENTS],
    /// Share of the element's span inboard of the tip-loss radius B R.
    pub lift_fraction: [f64; MAX_ELEMENTS],
    /// Share of the element's span on the sliding section (outboard of the junction), whose
    /// material moves along the blade at R_dot while the span changes (0 on the fixed section and
    /// everywhere on the baseline blade, 1 outboard of the junction).
    pub sliding_share: [f64; MAX_ELEMENTS],
}

impl BladeElements {
    /// Layout at rotor radius `radius_m` (already clamped).
    #[must_use]
    pub fn layout(
        n: usize,
        hinge_m: f64,
        radius_m: f64,
        tip_loss_factor: f64,
        geometry: BladeGeometry,
        blade: &MorphingBlade,
    ) -> Self {
        let n = n.clamp(1, MAX_ELEMENTS);
        let mut el = Self {
            n,
            r_m: [0.0; MAX_ELEMENTS],
            s_m: [0.0; MAX_ELEMENTS],
            dr_m: [0.0; MAX_ELEMENTS],
            chord_m: [0.0; MAX_ELEMENTS],
            twist_rad: [0.0; MAX_ELEMENTS],
            tan_twist: [0.0; MAX_ELEMENTS],
            w_sc1094r8: [0.0; MAX_ELEMENTS],
            lift_fraction: [0.0; MAX_ELEMENTS],
            sliding_share: [0.0; MAX_ELEMENTS],
        };
        let r0 = blade.root_cutout_m();
        let e = hinge_m;
        let area_step = (radius_m * radius_m - r0 * r0) / n as f64;
        let r_lift = tip_loss_factor * radius_m;
        let junction = blade.junction_m();
        let mut inner = r0;
        for i in 0..n {
            let outer = (r0 * r0 + (i + 1) as f64 * area_step).sqrt();
            let rc = (0.5 * (inner * inner + outer * outer)).sqrt();
            let dr = outer - inner;
            el.r_m[i] = rc;
            el.s_m[i] = rc - e;
            el.dr_m[i] = dr;
            el.lift_fraction[i] = ((r_lift - inner) / dr).clamp(0.0, 1.0);
            // The material's motion is the blade's, whatever the aerodynamic layout.
            el.sliding_share[i] = ((outer - junction) / dr).clamp(0.0, 1.0);
            match geometry {
                BladeGeometry::Morphing => {
                    let sec = blade.section(rc, radius_m);
                    el.chord_m[i] = blade.mean_chord_m(inner, outer);
                    el.twist_rad[i] = sec.twist_rad;
                    el.tan_twist[i] = sec.twist_rad.tan();
                    el.w_sc1094r8[i] = sec.w_sc1094r8;
                }
                BladeGeometry::Uniform { chord_m } => {
                    el.chord_m[i] = chord_m;
                }
            }
            inner = outer;
        }
        el
    }

    /// Blade area (m^2) of one blade: sum of chord x width.
    #[must_use]
    pub fn area_m2(&self) -> f64 {
        (0..self.n).map(|i| self.chord_m[i] * self.dr_m[i]).sum()
    }
}
