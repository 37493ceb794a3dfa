//! Main-rotor airfoil section data (SC1095, SC1094R8) and GenHel's look-up procedure.
//!
//! Two tables per section, both from GenHel (J-GenHel `GHRotorData.mat`, see `data/README.md`):
//! c_l, c_d on alpha -32..32 deg (2 deg) x Mach 0..1 (0.1), and a Mach-independent table on
//! alpha -180..180 deg (2 deg). Both grids are uniform, so a look-up is index arithmetic: no
//! search, no allocation.
//!
//! GenHel's procedure (CR-166309, as coded in J-GenHel):
//! 1. the yawed-flow angle of attack `alpha_y` (formed by the caller, see
//!    [`yawed_flow_alpha_deg`]) and the sweep cosine `cos_gamma = |U_T| / sqrt(U_T^2 + U_R^2)`;
//! 2. a "transformed" angle `alpha_trans` from `alpha_y`, `cos_gamma` and ACL1..ACL4
//!    ([`YawedFlowMap::transformed_alpha_deg`]): it stretches the attached-flow range of the
//!    section towards larger angles as the flow is yawed;
//! 3. c_l from the (alpha, Mach) table at `alpha_trans` if |alpha_trans| <= 32 deg, else from the
//!    +-180 deg table; c_d the same with `alpha_y`;
//! 4. Mach clamped to 0..1 and alpha clamped to the table in the (alpha, Mach) table; the blade
//!    drag increment DCDMR added to every c_d.

use crate::data::{self, DataError};

const MACH_ALPHA_MIN_DEG: f64 = -32.0;
const MACH_ALPHA_STEP_DEG: f64 = 2.0;
const MACH_N_ALPHA: usize = 33;
const MACH_STEP: f64 = 0.1;
const MACH_N_MACH: usize = 11;
const FULL_ALPHA_MIN_DEG: f64 = -180.0;
const FULL_ALPHA_STEP_DEG: f64 = 2.0;
const FULL_N_ALPHA: usize = 181;

type MachTable = [f64; MACH_N_ALPHA * MACH_N_MACH];
type FullTable = [f64; FULL_N_ALPHA];

/// Lift and drag coefficient of a section.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct SectionCoefficients {
    /// Section lift coefficient c_l, normal to the (yawed) relative wind.
    pub cl: f64,
    /// Section drag coefficient c_d along the relative wind, DCDMR included.
    pub cd: f64,
}

/// The two GenHel tables of one airfoil section.
#[derive(Debug, Clone)]
pub struct Airfoil {
    name: &'static str,
    /// c_l, c_d at [mach_index * MACH_N_ALPHA + alpha_index]. Fixed-size, so that the index
    /// arithmetic of a look-up (clamped to the grid) needs no bounds check.
    cl_mach: Box<MachTable>,
    cd_mach: Box<MachTable>,
    /// c_l, c_d at the alpha index of the +-180 deg table.
    cl_full: Box<FullTable>,
    cd_full: Box<FullTable>,
}

#[derive(serde::Deserialize)]
struct MachRow {
    alpha_deg: f64,
    mach: f64,
    cl: f64,
    cd: f64,
}

#[derive(serde::Deserialize)]
struct FullRow {
    alpha_deg: f64,
    cl: f64,
    cd: f64,
}

fn invalid(file: &'static str, reason: impl Into<String>) -> DataError {
    DataError::Invalid {
        file,
        reason: reason.into(),
    }
}

/// Index and fraction of `x` on a uniform grid of spacing 1 / `inv_step` (clamped to the grid).
#[inline]
fn grid_position(x: f64, x_min: f64, inv_step: f64, n: usize) -> (usize, f64) {
    let s = ((x - x_min) * inv_step).clamp(0.0, (n - 1) as f64);
    // s is in [0, n-1] (NaN gives 0 either way); the last cell is used for s = n-1. Through i64:
    // the saturating f64 -> usize cast costs several times the single conversion to i64, and
    // this runs a few times per blade element.
    let i = ((s as i64) as usize).min(n - 2);
    (i, s - i as f64)
}

impl Airfoil {
    /// Parse the two CSV tables and check that they lie on the expected uniform grids.
    pub fn from_csv(
        name: &'static str,
        mach_file: &'static str,
        mach_csv: &str,
        full_file: &'static str,
        full_csv: &str,
    ) -> Result<Self, DataError> {
        let mut cl_mach = Box::new([f64::NAN; MACH_N_ALPHA * MACH_N_MACH]);
        let mut cd_mach = Box::new([f64::NAN; MACH_N_ALPHA * MACH_N_MACH]);
        let mut reader = csv::Reader::from_reader(mach_csv.as_bytes());
        for row in reader.deserialize::<MachRow>() {
            let row = row.map_err(|e| invalid(mach_file, e.to_string()))?;
            let ia = (row.alpha_deg - MACH_ALPHA_MIN_DEG) / MACH_ALPHA_STEP_DEG;
            let im = row.mach / MACH_STEP;
            if (ia - ia.round()).abs() > 1e-9 || (im - im.round()).abs() > 1e-9 {
                return Err(invalid(
                    mach_file,
                    "point off the uniform (alpha, Mach) grid",
                ));
            }
            let (ia, im) = (ia.round(), im.round());
            if ia < 0.0 || ia >= MACH_N_ALPHA as f64 || im < 0.0 || im >= MACH_N_MACH as f64 {
                return Err(invalid(
                    mach_file,
                    "point outside the -32..32 deg x 0..1 grid",
                ));
            }
            let k = im as usize * MACH_N_ALPHA + ia as usize;
            cl_mach[k] = row.cl;
            cd_mach[k] = row.cd;
        }
        if cl_mach.iter().chain(cd_mach.iter()).any(|v| !v.is_finite()) {
            return Err(invalid(mach_file, "incomplete (alpha, Mach) grid"));
        }
        let mut cl_full = Box::new([f64::NAN; FULL_N_ALPHA]);
        let mut cd_full = Box::new([f64::NAN; FULL_N_ALPHA]);
        let mut reader = csv::Reader::from_reader(full_csv.as_bytes());
        for row in reader.deserialize::<FullRow>() {
            let row = row.map_err(|e| invalid(full_file, e.to_string()))?;
            let ia = (row.alpha_deg - FULL_ALPHA_MIN_DEG) / FULL_ALPHA_STEP_DEG;
            if (ia - ia.round()).abs() > 1e-9 || ia < -0.5 || ia > (FULL_N_ALPHA as f64) - 0.5 {
                return Err(invalid(full_file, "point off the -180..180 deg grid"));
            }
            cl_full[ia.round() as usize] = row.cl;
            cd_full[ia.round() as usize] = row.cd;
        }
        if cl_full.iter().chain(cd_full.iter()).any(|v| !v.is_finite()) {
            return Err(invalid(full_file, "incomplete -180..180 deg table"));
        }
        Ok(Self {
            name,
            cl_mach,
            cd_mach,
            cl_full,
            cd_full,
        })
    }

    /// SC1095, GenHel tables.
    pub fn sc1095() -> Result<Self, DataError> {
        Self::from_csv(
            "SC1095",
            "airfoil_sc1095_genhel_alpha32_mach.csv",
            data::AIRFOIL_SC1095_GENHEL_ALPHA32_MACH,
            "airfoil_sc1095_genhel_alpha180.csv",
            data::AIRFOIL_SC1095_GENHEL_ALPHA180,
        )
    }

    /// SC1094R8, GenHel tables.
    pub fn sc1094r8() -> Result<Self, DataError> {
        Self::from_csv(
            "SC1094R8",
            "airfoil_sc1094r8_genhel_alpha32_mach.csv",
            data::AIRFOIL_SC1094R8_GENHEL_ALPHA32_MACH,
            "airfoil_sc1094r8_genhel_alpha180.csv",
            data::AIRFOIL_SC1094R8_GENHEL_ALPHA180,
        )
    }

    /// Section name.
    #[must_use]
    pub fn name(&self) -> &'static str {
        self.name
    }

    #[inline]
    fn mach_position(mach: f64) -> (usize, f64) {
        grid_position(mach, 0.0, 1.0 / MACH_STEP, MACH_N_MACH)
    }

    #[inline]
    fn bilinear(table: &MachTable, alpha_deg: f64, mach: f64) -> f64 {
        Self::bilinear_at(table, alpha_deg, Self::mach_position(mach))
    }

    #[inline]
    fn bilinear_at(table: &MachTable, alpha_deg: f64, (im, fm): (usize, f64)) -> f64 {
        let (ia, fa) = grid_position(
            alpha_deg,
            MACH_ALPHA_MIN_DEG,
            1.0 / MACH_ALPHA_STEP_DEG,
            MACH_N_ALPHA,
        );
        let k0 = im * MACH_N_ALPHA + ia;
        let k1 = k0 + MACH_N_ALPHA;
        let lo = table[k0] + fa * (table[k0 + 1] - table[k0]);
        let hi = table[k1] + fa * (table[k1 + 1] - table[k1]);
        lo + fm * (hi - lo)
    }

    #[inline]
    fn linear(table: &FullTable, alpha_deg: f64) -> f64 {
        let (i, f) = grid_position(
            alpha_deg,
            FULL_ALPHA_MIN_DEG,
            1.0 / FULL_ALPHA_STEP_DEG,
            FULL_N_ALPHA,
        );
        table[i] + f * (table[i + 1] - table[i])
    }

    /// c_l from the (alpha, Mach) table; alpha clamped to +-32 deg, Mach to 0..1.
    #[must_use]
    pub fn cl_mach_table(&self, alpha_deg: f64, mach: f64) -> f64 {
        Self::bilinear(&self.cl_mach, alpha_deg, mach)
    }

    /// c_d from the (alpha, Mach) table (no DCDMR).
    #[must_use]
    pub fn cd_mach_table(&self, alpha_deg: f64, mach: f64) -> f64 {
        Self::bilinear(&self.cd_mach, alpha_deg, mach)
    }

    /// c_l from the +-180 deg table.
    #[must_use]
    pub fn cl_full_table(&self, alpha_deg: f64) -> f64 {
        Self::linear(&self.cl_full, alpha_deg)
    }

    /// c_d from the +-180 deg table (no DCDMR).
    #[must_use]
    pub fn cd_full_table(&self, alpha_deg: f64) -> f64 {
        Self::linear(&self.cd_full, alpha_deg)
    }

    /// GenHel's section look-up: c_l at the transformed angle, c_d at the yawed-flow angle,
    /// table switch at |alpha| = `map.switch_deg`, DCDMR added to c_d.
    #[inline(always)]
    #[must_use]
    pub fn coefficients(
        &self,
        alpha_y_deg: f64,
        cos_gamma: f64,
        mach: f64,
        map: &YawedFlowMap,
    ) -> SectionCoefficients {
        let alpha_t = map.transformed_alpha_deg(alpha_y_deg, cos_gamma);
        let m = Self::mach_position(mach);
        let cl = if alpha_t.abs() <= map.switch_deg {
            Self::bilinear_at(&self.cl_mach, alpha_t, m)
        } else {
            self.cl_full_table(alpha_t)
        };
        let cd = if alpha_y_deg.abs() <= map.switch_deg {
            Self::bilinear_at(&self.cd_mach, alpha_y_deg, m)
        } else {
            self.cd_full_table(alpha_y_deg)
        };
        SectionCoefficients {
            cl,
            cd: cd + map.dcd,
        }
    }
}

/// GenHel's yawed-flow constants: ACL1..ACL4 (deg), the table switch angle and DCDMR.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct YawedFlowMap {
    /// ACL1..ACL4, deg: the corners of the transformed-angle map (UH-60A: 11, 172, -5, -172;
    /// `data/uh60a_genhel_parameters.toml`).
    pub acl_deg: [f64; 4],
    /// |alpha| at and below which the (alpha, Mach) tables are used, deg (UH-60A: 32); above it the
    /// +-180 deg table.
    pub switch_deg: f64,
    /// DCDMR, the blade drag increment added to every section c_d (UH-60A: 0.002).
    pub dcd: f64,
}

#[derive(serde::Deserialize)]
struct ParamsFile {
    main_rotor: MainRotorSection,
}

#[derive(serde::Deserialize)]
struct MainRotorSection {
    blade_drag_increment_dcd: f64,
    transformed_aoa_map_jgenhel: AoaMap,
}

#[derive(serde::Deserialize)]
struct AoaMap {
    acl1_deg: f64,
    acl2_deg: f64,
    acl3_deg: f64,
    acl4_deg: f64,
    table_switch_abs_alpha_deg: f64,
}

impl YawedFlowMap {
    /// The GenHel constants from `uh60a_genhel_parameters.toml`.
    pub fn genhel() -> Result<Self, DataError> {
        let p: ParamsFile = toml::from_str(data::UH60A_GENHEL_PARAMETERS)
            .map_err(|e| invalid("uh60a_genhel_parameters.toml", e.to_string()))?;
        let m = p.main_rotor.transformed_aoa_map_jgenhel;
        Ok(Self {
            acl_deg: [m.acl1_deg, m.acl2_deg, m.acl3_deg, m.acl4_deg],
            switch_deg: m.table_switch_abs_alpha_deg,
            dcd: p.main_rotor.blade_drag_increment_dcd,
        })
    }

    /// GenHel's transformed angle of attack (deg) from the yawed-flow angle `alpha_y_deg`
    /// (-180..180) and `cos_gamma` in [0, 1]. Identity for unyawed flow (cos_gamma = 1).
    #[must_use]
    pub fn transformed_alpha_deg(&self, alpha_y_deg: f64, cos_gamma: f64) -> f64 {
        let [a1, a2, a3, a4] = self.acl_deg;
        let cg = cos_gamma;
        let a0 = cg * alpha_y_deg;
        if alpha_y_deg >= 90.0 {
            let high = 180.0 + (alpha_y_deg - 180.0) * cg;
            if high < a2 {
                ((1.0 - a2 / 90.0) * high + a2 * (1.0 - cg)) / (2.0 - a2 / 90.0 - cg)
            } else {
                high
            }
        } else if alpha_y_deg < -90.0 {
            let low = (alpha_y_deg + 180.0) * cg - 180.0;
            if low > a4 {
                ((1.0 + a4 / 90.0) * low + a4 * (1.0 - cg)) / (2.0 + a4 / 90.0 - cg)
            } else {
                low
            }
        } else if a0 > a1 {
            ((1.0 - a1 / 90.0) * a0 - a1 * (1.0 - cg)) / (-a1 / 90.0 + cg)
        } else if a0 < a3 {
            ((1.0 + a3 / 90.0) * a0 - a3 * (1.0 - cg)) / (a3 / 90.0 + cg)
        } else {
            a0
        }
    }
}

/// atan2 to within 3e-9 rad, about twice as fast as libm's (one per blade element per
/// evaluation): reduction to |t| <= tan(15 deg) with atan(t) = 30 deg + atan((sqrt3 t - 1)/(t + sqrt3))
/// and the odd series to t^11 (remainder below |t|^13/13 = 2.8e-9).
#[inline]
#[must_use]
pub fn atan2_fast(y: f64, x: f64) -> f64 {
    use std::f64::consts::{FRAC_PI_2, FRAC_PI_6, PI};
    const TAN_15_DEG: f64 = 0.267_949_192_431_122_7;
    const SQRT3: f64 = 1.732_050_807_568_877_2;
    let (ax, ay) = (x.abs(), y.abs());
    if ax == 0.0 && ay == 0.0 {
        return y.atan2(x);
    }
    let swap = ay > ax;
    let (num, den) = if swap { (ax, ay) } else { (ay, ax) };
    // t = num / den in [0, 1]; above tan(15 deg) the reduced argument (sqrt3 t - 1) / (t + sqrt3)
    // is formed from num and den directly: one division either way.
    let (t, base) = if num > TAN_15_DEG * den {
        ((SQRT3 * num - den) / (num + SQRT3 * den), FRAC_PI_6)
    } else {
        (num / den, 0.0)
    };
    let t2 = t * t;
    let series = t
        * (1.0
            - t2 * (1.0 / 3.0
                - t2 * (1.0 / 5.0 - t2 * (1.0 / 7.0 - t2 * (1.0 / 9.0 - t2 / 11.0)))));
    let mut a = base + series;
    if swap {
        a = FRAC_PI_2 - a;
    }
    if x.is_sign_negative() {
        a = PI - a;
    }
    if y.is_sign_negative() {
        -a
    } else {
        a
    }
}

/// GenHel's yawed-flow angle of attack (deg, -180..180):
/// `alpha_y = atan2((U_T tan(theta) + U_up) |cos gamma|, U_T - U_up tan(theta) cos^2 gamma)`,
/// where `u_up` is the upward air velocity through the section (positive raises alpha) and
/// `cos_gamma = |U_T| / sqrt(U_T^2 + U_R^2)`. Equal to theta + atan2(u_up, u_t) for unyawed flow.
#[inline]
#[must_use]
pub fn yawed_flow_alpha_deg(u_t: f64, u_up: f64, theta_rad: f64, cos_gamma: f64) -> f64 {
    yawed_flow_alpha_deg_from_tan(u_t, u_up, theta_rad.tan(), cos_gamma)
}

/// [`yawed_flow_alpha_deg`] with tan(theta) given (the rotor forms it from per-blade and
/// per-element parts).
#[inline]
#[must_use]
pub fn yawed_flow_alpha_deg_from_tan(u_t: f64, u_up: f64, tt: f64, cos_gamma: f64) -> f64 {
    atan2_fast(
        (u_t * tt + u_up) * cos_gamma,
        u_t - u_up * tt * cos_gamma * cos_gamma,
    )
    .to_degrees()
}

/// The two sections of the main-rotor blade.
#[derive(Debug, Clone)]
pub struct RotorAirfoils {
    /// The SC1095 section (inboard of 0.49 R and outboard of 0.82 R on the baseline blade).
    pub sc1095: Airfoil,
    /// The SC1094R8 section (0.49-0.82 R on the baseline blade; elements blend the two by their
    /// SC1094R8 share).
    pub sc1094r8: Airfoil,
    /// GenHel's yawed-flow constants shared by both sections.
    pub map: YawedFlowMap,
}

impl RotorAirfoils {
    /// GenHel's SC1095 and SC1094R8 tables and yawed-flow constants.
    pub fn genhel() -> Result<Self, DataError> {
        Ok(Self {
            sc1095: Airfoil::sc1095()?,
            sc1094r8: Airfoil::sc1094r8()?,
            map: YawedFlowMap::genhel()?,
        })
    }

    /// Coefficients of a section that is `w_sc1094r8` SC1094R8 (0..1, blended in the layout's
    /// transition zones) and the rest SC1095.
    #[inline]
    #[must_use]
    pub fn coefficients(
        &self,
        w_sc1094r8: f64,
        alpha_y_deg: f64,
        cos_gamma: f64,
        mach: f64,
    ) -> SectionCoefficients {
        if w_sc1094r8 <= 0.0 {
            self.sc1095
                .coefficients(alpha_y_deg, cos_gamma, mach, &self.map)
        } else if w_sc1094r8 >= 1.0 {
            self.sc1094r8
                .coefficients(alpha_y_deg, cos_gamma, mach, &self.map)
        } else {
            let a = self
                .sc1095
                .coefficients(alpha_y_deg, cos_gamma, mach, &self.map);
            let b = self
                .sc1094r8
                .coefficients(alpha_y_deg, cos_gamma, mach, &self.map);
            SectionCoefficients {
                cl: a.cl + w_sc1094r8 * (b.cl - a.cl),
                cd: a.cd + w_sc1094r8 * (b.cd - a.cd),
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn tables_load_and_reproduce_grid_points() {
        let a = Airfoil::sc1095().unwrap();
        // First row of the file: alpha -32, Mach 0: cl -0.9675, cd 0.7014 (exact grid point).
        assert!((a.cl_mach_table(-32.0, 0.0) + 0.9675).abs() < 1e-12);
        assert!((a.cd_mach_table(-32.0, 0.0) - 0.7014).abs() < 1e-12);
        // +-180 table: alpha -178 -> cl 0.195, cd 0.035.
        assert!((a.cl_full_table(-178.0) - 0.195).abs() < 1e-12);
        assert!((a.cd_full_table(-178.0) - 0.035).abs() < 1e-12);
        // Midpoint interpolation is the mean of the neighbours.
        let mid = a.cl_full_table(-179.0);
        assert!((mid - 0.5 * (0.0 + 0.195)).abs() < 1e-12);
        let b = Airfoil::sc1094r8().unwrap();
        assert!((b.cd_mach_table(-28.0, 0.0) - 0.5807).abs() < 1e-12);
    }

    #[test]
    fn fast_atan2_matches_libm_everywhere() {
        let mut worst: f64 = 0.0;
        for i in 0..2000 {
            for j in 0..50 {
                let a = -3.2 + 6.4 * i as f64 / 1999.0;
                let r = 1e-3 * 10f64.powf(j as f64 / 8.0);
                let (y, x) = (r * a.sin(), r * a.cos());
                worst = worst.max((atan2_fast(y, x) - y.atan2(x)).abs());
            }
        }
        for &(y, x) in &[
            (0.0, 1.0),
            (0.0, -1.0),
            (1.0, 0.0),
            (-1.0, 0.0),
            (-0.0, -1.0),
            (0.0, 0.0),
        ] {
            worst = worst.max((atan2_fast(y, x) - f64::atan2(y, x)).abs());
        }
        assert!(worst < 3e-9, "worst {worst}");
    }

    #[test]
    fn mach_and_alpha_are_clamped() {
        let a = Airfoil::sc1095().unwrap();
        assert_eq!(a.cl_mach_table(5.0, 1.4), a.cl_mach_table(5.0, 1.0));
        assert_eq!(a.cl_mach_table(40.0, 0.3), a.cl_mach_table(32.0, 0.3));
    }

    #[test]
    fn transformed_alpha_is_identity_in_unyawed_flow() {
        let m = YawedFlowMap::genhel().unwrap();
        for &a in &[
            -179.0, -120.0, -60.0, -8.0, 0.0, 4.0, 15.0, 80.0, 150.0, 179.0,
        ] {
            let t = m.transformed_alpha_deg(a, 1.0);
            assert!((t - a).abs() < 1e-9, "alpha {a} -> {t}");
        }
    }

    #[test]
    fn yawed_flow_alpha_reduces_to_pitch_plus_inflow_angle() {
        let (ut, up, th) = (0.6_f64, -0.05_f64, 0.12_f64);
        let a = yawed_flow_alpha_deg(ut, up, th, 1.0);
        let expected = (th + up.atan2(ut)).to_degrees();
        assert!((a - expected).abs() < 1e-9);
        // Reverse flow: U_T < 0 gives an angle near +-180 deg.
        let r = yawed_flow_alpha_deg(-0.2, 0.0, 0.1, 1.0);
        assert!(r.abs() > 170.0);
    }

    #[test]
    fn dcdmr_is_added() {
        let f = RotorAirfoils::genhel().unwrap();
        let c = f.coefficients(0.0, 2.0, 1.0, 0.4);
        let raw = f.sc1095.cd_mach_table(2.0, 0.4);
        assert!((c.cd - raw - 0.002).abs() < 1e-12);
    }
}
