//! The blade-element loads of the four blades at once: blade k in lane k of a 4-wide vector.
//!
//! The four blades of the rotor see the same element layout at every instant, so the element loop
//! of [`super::MainRotor::evaluate`] runs once over the element index with all four blades side by
//! side (SIMD where the target has it: two 2-wide SSE2 halves on baseline x86-64). The formulas are
//! those of [`super::element::element_loads`] and [`crate::airfoil::atan2_fast`], operation for
//! operation, so each lane equals the scalar result bit for bit (tested below); only the section
//! look-up stays scalar, one call per lane.

use wide::{f64x4, CmpEq, CmpGt, CmpLt};

use super::element::{ElementAir, SectionModel, COS_GAMMA_MIN};
use crate::airfoil::RotorAirfoils;
use crate::loads::Vec3;

/// Four values, one per blade.
pub(crate) type F4 = f64x4;

/// A vector per blade: the x, y and z components of the four blades.
#[derive(Debug, Clone, Copy)]
pub(crate) struct V4 {
    pub x: F4,
    pub y: F4,
    pub z: F4,
}

impl V4 {
    pub const ZERO: Self = Self {
        x: F4::ZERO,
        y: F4::ZERO,
        z: F4::ZERO,
    };

    /// Blade k's vector in lane k.
    #[inline]
    pub fn from_blades(v: [Vec3; 4]) -> Self {
        Self {
            x: F4::from([v[0].x, v[1].x, v[2].x, v[3].x]),
            y: F4::from([v[0].y, v[1].y, v[2].y, v[3].y]),
            z: F4::from([v[0].z, v[1].z, v[2].z, v[3].z]),
        }
    }

    /// Blade k's vector.
    #[inline]
    pub fn blade(&self, k: usize) -> Vec3 {
        Vec3::new(
            self.x.as_array_ref()[k],
            self.y.as_array_ref()[k],
            self.z.as_array_ref()[k],
        )
    }

    #[inline]
    pub fn dot(&self, o: &Self) -> F4 {
        self.x * o.x + self.y * o.y + self.z * o.z
    }

    #[inline]
    pub fn cross(&self, o: &Self) -> Self {
        Self {
            x: self.y * o.z - self.z * o.y,
            y: self.z * o.x - self.x * o.z,
            z: self.x * o.y - self.y * o.x,
        }
    }

    #[inline]
    pub fn scale(&self, s: F4) -> Self {
        Self {
            x: self.x * s,
            y: self.y * s,
            z: self.z * s,
        }
    }

    #[inline]
    pub fn add(&self, o: &Self) -> Self {
        Self {
            x: self.x + o.x,
            y: self.y + o.y,
            z: self.z + o.z,
        }
    }

    #[inline]
    pub fn sub(&self, o: &Self) -> Self {
        Self {
            x: self.x - o.x,
            y: self.y - o.y,
            z: self.z - o.z,
        }
    }
}

/// [`crate::airfoil::atan2_fast`] in four lanes (same operations, same results; a lane with
/// y = x = 0 takes libm's atan2 as the scalar function does).
#[inline]
pub(crate) fn atan2_fast4(y: F4, x: F4) -> F4 {
    use std::f64::consts::{FRAC_PI_2, FRAC_PI_6, PI};
    const TAN_15_DEG: f64 = 0.267_949_192_431_122_7;
    const SQRT3: f64 = 1.732_050_807_568_877_2;
    let (ax, ay) = (x.abs(), y.abs());
    let swap = ay.cmp_gt(ax);
    let num = swap.blend(ax, ay);
    let den = swap.blend(ay, ax);
    let reduce = num.cmp_gt(den * F4::splat(TAN_15_DEG));
    let t = reduce.blend(
        (F4::splat(SQRT3) * num - den) / (num + F4::splat(SQRT3) * den),
        num / den,
    );
    let base = reduce.blend(F4::splat(FRAC_PI_6), F4::ZERO);
    let t2 = t * t;
    let one = F4::ONE;
    let series = t
        * (one
            - t2 * (F4::splat(1.0 / 3.0)
                - t2 * (F4::splat(1.0 / 5.0)
                    - t2 * (F4::splat(1.0 / 7.0)
                        - t2 * (F4::splat(1.0 / 9.0) - t2 / F4::splat(11.0))))));
    let mut a = base + series;
    a = swap.blend(F4::splat(FRAC_PI_2) - a, a);
    // x = -0 gives the same angle either way (pi - pi/2 is pi/2 exactly), so a compare will do.
    a = x.cmp_lt(F4::ZERO).blend(F4::splat(PI) - a, a);
    // a >= +0 here: the sign of y is the sign of the result (as the scalar -a).
    let mut r = a.copysign(y);
    let both_zero = ax.cmp_eq(F4::ZERO) & ay.cmp_eq(F4::ZERO);
    if both_zero.any() {
        let (ya, xa, mut ra) = (y.to_array(), x.to_array(), r.to_array());
        for k in 0..4 {
            if xa[k] == 0.0 && ya[k] == 0.0 {
                ra[k] = ya[k].atan2(xa[k]);
            }
        }
        r = F4::from(ra);
    }
    r
}

/// Exact negation (a sign flip, as the scalar `-x`; the crate's `Neg` is 0 - x, which loses the
/// sign of a zero).
#[inline]
pub(crate) fn neg(x: F4) -> F4 {
    x ^ F4::splat(-0.0)
}

/// Section data of one element shared by the four blades; the pitch differs per blade.
#[derive(Debug, Clone, Copy)]
pub(crate) struct ElementSection4 {
    pub tan_theta: F4,
    pub chord_m: f64,
    pub dr_m: f64,
    pub lift_fraction: f64,
    pub w_sc1094r8: f64,
}

/// The parts of [`super::element::ElementLoads`] the rotor sums, per blade.
#[derive(Debug, Clone, Copy)]
pub(crate) struct ElementLoads4 {
    pub f_normal_n: F4,
    pub f_drag_n: F4,
    pub f_radial_n: F4,
    pub lift_normal_n: F4,
    pub profile_drag_n: F4,
}

/// [`super::element::element_loads`] for the four blades.
#[inline]
pub(crate) fn element_loads4(
    u_t: F4,
    u_n: F4,
    u_r: F4,
    sec: &ElementSection4,
    air: &ElementAir,
    model: SectionModel,
    airfoils: &RotorAirfoils,
) -> ElementLoads4 {
    let u_p = neg(u_n);
    let u_rg = neg(u_r);
    let v_tr = (u_t * u_t + u_r * u_r).sqrt();
    let cos_gamma = v_tr
        .cmp_gt(F4::splat(1e-9))
        .blend((u_t.abs() / v_tr).max(F4::splat(COS_GAMMA_MIN)), F4::ONE);
    // yawed_flow_alpha_deg_from_tan, lane-wise.
    let tt = sec.tan_theta;
    let alpha_y_deg = atan2_fast4(
        (u_t * tt + u_p) * cos_gamma,
        u_t - u_p * tt * cos_gamma * cos_gamma,
    ) * F4::splat(1f64.to_degrees());
    let v_section = (u_t * u_t + u_n * u_n).sqrt();
    let mach = v_section / F4::splat(air.speed_of_sound_m_per_s);
    let (alpha, cg, m) = (
        alpha_y_deg.as_array_ref(),
        cos_gamma.as_array_ref(),
        mach.as_array_ref(),
    );
    let (mut cl, mut cd) = ([0.0; 4], [0.0; 4]);
    for k in 0..4 {
        (cl[k], cd[k]) = match model {
            SectionModel::GenHelTables => {
                let c = airfoils.coefficients(sec.w_sc1094r8, alpha[k], cg[k], m[k]);
                (c.cl, c.cd)
            }
            SectionModel::LinearLift {
                lift_slope_per_rad,
                cd0,
            } => (lift_slope_per_rad * alpha[k].to_radians(), cd0),
        };
    }
    let (cl, cd) = (F4::from(cl), F4::from(cd));
    let cl_eff = cl * F4::splat(sec.lift_fraction);
    let u_tot = (u_t * u_t + u_n * u_n + u_r * u_r).sqrt();
    let q = F4::splat(0.5 * air.rho_kg_per_m3 * sec.chord_m * sec.dr_m) * u_tot;
    let lift_normal = q * cl_eff * u_t / cos_gamma;
    let lift_drag = neg(q) * cl_eff * u_p * cos_gamma;
    let profile_drag = q * cd * u_t;
    // As the scalar `element_loads`: where cos gamma is held at its floor the radial lift keeps
    // the lift perpendicular to the velocity (`element::radial_lift_held_cos_gamma`).
    let genhel_radial = u_t
        .abs()
        .cmp_gt(F4::splat(1e-6))
        .blend(neg(cl_eff) * u_p * cos_gamma / u_t, F4::ZERO);
    let held = v_tr.cmp_gt(F4::splat(1e-9)) & (u_t.abs() / v_tr).cmp_lt(F4::splat(COS_GAMMA_MIN));
    let radial_lift = held.blend(
        neg(cl_eff) * u_p * u_t * (F4::ONE / cos_gamma - cos_gamma) / (u_rg * u_rg),
        genhel_radial,
    );
    ElementLoads4 {
        f_normal_n: lift_normal + q * cd * u_p,
        f_drag_n: profile_drag + lift_drag,
        f_radial_n: q * (cd + radial_lift) * u_rg,
        lift_normal_n: lift_normal,
        profile_drag_n: profile_drag,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::airfoil::atan2_fast;
    use crate::rotor::element::{element_loads, ElementSection};

    /// A deterministic spread of values (no random-number dependency): a low-discrepancy sequence.
    fn spread(i: usize, lo: f64, hi: f64) -> f64 {
        let g = 0.618_033_988_749_894_9 * (i as f64 + 1.0);
        lo + (hi - lo) * (g - g.floor())
    }

    #[test]
    fn atan2_lanes_equal_the_scalar_function_bit_for_bit() {
        let specials = [0.0, -0.0, 1.0, -1.0, 0.267_949_192_431_122_7, 1e-300, -3.5];
        let mut checked = 0;
        for i in 0..4000 {
            let y = F4::from([
                spread(i, -5.0, 5.0),
                spread(i + 7, -1e-3, 1e-3),
                specials[i % specials.len()],
                spread(i + 3, -200.0, 200.0),
            ]);
            let x = F4::from([
                spread(i + 11, -5.0, 5.0),
                specials[(i / 7) % specials.len()],
                specials[(i / 3) % specials.len()],
                spread(i + 5, -1.0, 1.0),
            ]);
            let r = atan2_fast4(y, x).to_array();
            #[allow(clippy::needless_range_loop)] // k indexes three arrays
            for k in 0..4 {
                let (yk, xk) = (y.to_array()[k], x.to_array()[k]);
                let s = atan2_fast(yk, xk);
                // Equal values; a zero result may differ only in its sign when y = -0.
                assert!(
                    r[k].to_bits() == s.to_bits() || (r[k] == 0.0 && s == 0.0),
                    "atan2({yk}, {xk}): lanes {} scalar {s}",
                    r[k]
                );
                checked += 1;
            }
        }
        assert_eq!(checked, 16_000);
    }

    #[test]
    fn element_loads_lanes_equal_the_scalar_loads_bit_for_bit() {
        let airfoils = RotorAirfoils::genhel().unwrap();
        let air = ElementAir {
            rho_kg_per_m3: 1.2,
            speed_of_sound_m_per_s: 340.0,
        };
        let models = [
            SectionModel::GenHelTables,
            SectionModel::LinearLift {
                lift_slope_per_rad: 5.7,
                cd0: 0.01,
            },
        ];
        for i in 0..3000 {
            let model = models[i % 2];
            let lane = |j: usize, lo: f64, hi: f64| {
                F4::from([0, 1, 2, 3].map(|k| spread(4 * i + k + j * 9973, lo, hi)))
            };
            // Normal, reverse and radial flow, small and large inflow, stalled pitch.
            let u_t = lane(0, -80.0, 240.0);
            let u_n = lane(1, -40.0, 40.0);
            let u_r = lane(2, -90.0, 90.0);
            let tan_theta = lane(3, -0.3, 0.6);
            let sec4 = ElementSection4 {
                tan_theta,
                chord_m: spread(i, 0.4, 0.7),
                dr_m: spread(i + 1, 0.1, 0.5),
                lift_fraction: if i % 5 == 0 { 0.4 } else { 1.0 },
                w_sc1094r8: [0.0, 1.0, 0.3][i % 3],
            };
            let l4 = element_loads4(u_t, u_n, u_r, &sec4, &air, model, &airfoils);
            for k in 0..4 {
                let sec = ElementSection {
                    tan_theta: tan_theta.to_array()[k],
                    chord_m: sec4.chord_m,
                    dr_m: sec4.dr_m,
                    lift_fraction: sec4.lift_fraction,
                    w_sc1094r8: sec4.w_sc1094r8,
                };
                let (ut, un, ur) = (u_t.to_array()[k], u_n.to_array()[k], u_r.to_array()[k]);
                let l = element_loads(ut, un, ur, &sec, &air, model, &airfoils);
                let pairs = [
                    (l4.f_normal_n, l.f_normal_n),
                    (l4.f_drag_n, l.f_drag_n),
                    (l4.f_radial_n, l.f_radial_n),
                    (l4.lift_normal_n, l.lift_normal_n),
                    (l4.profile_drag_n, l.profile_drag_n),
                ];
                for (a, b) in pairs {
                    assert_eq!(
                        a.to_array()[k].to_bits(),
                        b.to_bits(),
                        "u = ({ut}, {un}, {ur}): lanes {} scalar {b}",
                        a.to_array()[k]
                    );
                }
            }
        }
    }
}
