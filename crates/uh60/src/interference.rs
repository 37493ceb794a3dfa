//! Aerodynamic interference: main-rotor wash on the fuselage and the stabilator (GenHel EK
//! factors), dynamic-pressure ratios, fuselage downwash at the stabilator and sidewash at the fin;
//! and the linear look-up tables the airframe modules share.
//!
//! Rotor wash (GenHel, CR-166309; as resolved in J-GenHel): with `v_i = lambda0 Omega R` the
//! uniform induced velocity of the main rotor (positive down through the disk), the air velocity
//! relative to a component gains `+EKX v_i` along body x and `-EKZ v_i` along body z (the body
//! moves "up" through the descending wash). The factors are tables of the wake skew angle
//! `chi = wake skew + A1F` (deg, clamped to 0..100) and the longitudinal flapping
//! `A1F = -beta1c` (deg, GenHel sign: positive = disk tilted aft; clamped to +-6).
//! With a smaller rotor, `v_i` grows and `chi` falls at a given speed: the stabilator sits deeper in
//! the wash and its download changes, which is the study's pitch-attitude mechanism.

use crate::data::{
    DataError, INTERFERENCE_EMPENNAGE_FACTORS_GENHEL, INTERFERENCE_ROTOR_WASH_GENHEL,
};
use crate::units::RAD_TO_DEG;
use serde::Deserialize;

/// A piecewise-linear table y(x), x increasing; clamped at the ends.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Table1 {
    x: Vec<f64>,
    y: Vec<f64>,
}

impl Table1 {
    /// A table from points; `x` must increase strictly and have at least two points.
    pub fn new(file: &'static str, x: Vec<f64>, y: Vec<f64>) -> Result<Self, DataError> {
        if x.len() < 2 || x.len() != y.len() || x.windows(2).any(|w| w[1] <= w[0]) {
            return Err(DataError::Invalid {
                file,
                reason: "table abscissa must increase and have two or more points".into(),
            });
        }
        Ok(Self { x, y })
    }

    /// Linear interpolation, clamped at the ends.
    #[must_use]
    pub fn eval(&self, x: f64) -> f64 {
        let n = self.x.len();
        if x <= self.x[0] {
            return self.y[0];
        }
        if x >= self.x[n - 1] {
            return self.y[n - 1];
        }
        let i = self
            .x
            .partition_point(|&xi| xi <= x)
            .saturating_sub(1)
            .min(n - 2);
        let t = (x - self.x[i]) / (self.x[i + 1] - self.x[i]);
        self.y[i] + t * (self.y[i + 1] - self.y[i])
    }
}

/// A bilinear table z(x, y) on a rectangular grid; clamped at the edges.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Table2 {
    x: Vec<f64>,
    y: Vec<f64>,
    /// Row-major, `z[iy * nx + ix]`.
    z: Vec<f64>,
}

impl Table2 {
    fn locate(v: &[f64], x: f64) -> (usize, f64) {
        let n = v.len();
        if x <= v[0] {
            return (0, 0.0);
        }
        if x >= v[n - 1] {
            return (n - 2, 1.0);
        }
        let i = v
            .partition_point(|&vi| vi <= x)
            .saturating_sub(1)
            .min(n - 2);
        (i, (x - v[i]) / (v[i + 1] - v[i]))
    }

    /// Bilinear interpolation, clamped at the edges.
    #[must_use]
    pub fn eval(&self, x: f64, y: f64) -> f64 {
        let nx = self.x.len();
        let (ix, tx) = Self::locate(&self.x, x);
        let (iy, ty) = Self::locate(&self.y, y);
        let z = |i: usize, j: usize| self.z[j * nx + i];
        let z0 = z(ix, iy) + tx * (z(ix + 1, iy) - z(ix, iy));
        let z1 = z(ix, iy + 1) + tx * (z(ix + 1, iy + 1) - z(ix, iy + 1));
        z0 + ty * (z1 - z0)
    }
}

#[derive(Deserialize)]
struct WashRow {
    wake_skew_chi_deg: f64,
    long_flapping_a1f_deg: f64,
    ekxwf_fuselage_inplane: f64,
    ekzwf_fuselage_downwash: f64,
    ekxh1_stabilator_inplane: f64,
    ekzh1_stabilator_downwash: f64,
}

#[derive(Deserialize)]
struct FactorRow {
    table: String,
    x_deg: f64,
    value_jgenhel: Option<f64>,
}

/// EK factors of one component.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct WashFactors {
    /// EKX: the share of the main rotor's induced velocity added along body x at the component
    /// (dimensionless).
    pub ekx: f64,
    /// EKZ: the share of the induced velocity subtracted along body z (the wash blows down:
    /// positive EKZ immerses the component).
    pub ekz: f64,
}

/// Rotor-wash and empennage interference data (GenHel tables, J-GenHel reading).
#[derive(Debug, Clone, PartialEq)]
pub struct Interference {
    ekx_fus: Table2,
    ekz_fus: Table2,
    ekx_stab: Table2,
    ekz_stab: Table2,
    /// q ratio at the stabilator vs fuselage alpha (deg).
    pub stab_q_ratio: Table1,
    /// q ratio at the fin vs psi_wf = -beta (deg).
    pub fin_q_ratio: Table1,
    /// Fuselage downwash at the stabilator, deg, vs fuselage alpha (deg).
    pub stab_downwash_deg: Table1,
    /// Sidewash at the fin, deg, vs psi_wf (deg).
    pub fin_sidewash_deg: Table1,
}

/// Interference state of one instant (inputs to the component models).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct WashState {
    /// Skew angle used for the EK tables (wake skew + A1F), deg, clamped.
    pub chi_deg: f64,
    /// GenHel longitudinal flapping A1F = -beta1c, deg, clamped.
    pub a1f_deg: f64,
    /// EK factors at the fuselage.
    pub fuselage: WashFactors,
    /// EK factors at the stabilator.
    pub stabilator: WashFactors,
    /// Main-rotor uniform induced velocity, m/s.
    pub induced_velocity_m_per_s: f64,
}

fn err(file: &'static str) -> impl Fn(csv::Error) -> DataError {
    move |e| DataError::Invalid {
        file,
        reason: e.to_string(),
    }
}

impl Interference {
    /// The GenHel interference tables.
    pub fn uh60a() -> Result<Self, DataError> {
        const WASH: &str = "interference_rotor_wash_genhel.csv";
        const FACT: &str = "interference_empennage_factors_genhel.csv";
        let mut rows = Vec::new();
        for r in csv::Reader::from_reader(INTERFERENCE_ROTOR_WASH_GENHEL.as_bytes()).deserialize() {
            let r: WashRow = r.map_err(err(WASH))?;
            rows.push(r);
        }
        let mut chi: Vec<f64> = rows.iter().map(|r| r.wake_skew_chi_deg).collect();
        chi.sort_by(f64::total_cmp);
        chi.dedup();
        let mut a1f: Vec<f64> = rows.iter().map(|r| r.long_flapping_a1f_deg).collect();
        a1f.sort_by(f64::total_cmp);
        a1f.dedup();
        if chi.len() * a1f.len() != rows.len() || chi.len() < 2 || a1f.len() < 2 {
            return Err(DataError::Invalid {
                file: WASH,
                reason: "not a full chi x A1F grid".into(),
            });
        }
        let grid = |f: &dyn Fn(&WashRow) -> f64| -> Result<Table2, DataError> {
            let mut z = vec![f64::NAN; chi.len() * a1f.len()];
            for r in &rows {
                let ix = chi.iter().position(|&c| c == r.wake_skew_chi_deg);
                let iy = a1f.iter().position(|&c| c == r.long_flapping_a1f_deg);
                if let (Some(ix), Some(iy)) = (ix, iy) {
                    z[iy * chi.len() + ix] = f(r);
                }
            }
            if z.iter().any(|v| v.is_nan()) {
                return Err(DataError::Invalid {
                    file: WASH,
                    reason: "grid has holes".into(),
                });
            }
            Ok(Table2 {
                x: chi.clone(),
                y: a1f.clone(),
                z,
            })
        };
        let ekx_fus = grid(&|r| r.ekxwf_fuselage_inplane)?;
        let ekz_fus = grid(&|r| r.ekzwf_fuselage_downwash)?;
        let ekx_stab = grid(&|r| r.ekxh1_stabilator_inplane)?;
        let ekz_stab = grid(&|r| r.ekzh1_stabilator_downwash)?;

        let mut factors: Vec<FactorRow> = Vec::new();
        for r in
            csv::Reader::from_reader(INTERFERENCE_EMPENNAGE_FACTORS_GENHEL.as_bytes()).deserialize()
        {
            factors.push(r.map_err(err(FACT))?);
        }
        // Blank J-GenHel cells are points J-GenHel does not list: interpolate across them.
        let table = |name: &str| -> Result<Table1, DataError> {
            let (x, y): (Vec<f64>, Vec<f64>) = factors
                .iter()
                .filter(|r| r.table == name)
                .filter_map(|r| r.value_jgenhel.map(|v| (r.x_deg, v)))
                .unzip();
            Table1::new(FACT, x, y)
        };
        Ok(Self {
            ekx_fus,
            ekz_fus,
            ekx_stab,
            ekz_stab,
            stab_q_ratio: table("stabilator_q_ratio_vs_alpha")?,
            fin_q_ratio: table("fin_q_ratio_vs_psi")?,
            stab_downwash_deg: table("stabilator_downwash_eps_deg_vs_alpha")?,
            fin_sidewash_deg: table("fin_sidewash_sigma_deg_vs_psi")?,
        })
    }

    /// EK factors for the main-rotor wake skew (rad), lateral-cosine flapping beta1c (rad, project
    /// convention: positive = disk tilted forward) and induced velocity (m/s).
    #[must_use]
    pub fn wash(
        &self,
        wake_skew_rad: f64,
        beta1c_rad: f64,
        induced_velocity_m_per_s: f64,
    ) -> WashState {
        let a1f_raw = -beta1c_rad * RAD_TO_DEG;
        let chi_deg = (wake_skew_rad * RAD_TO_DEG + a1f_raw).clamp(0.0, 100.0);
        let a1f_deg = a1f_raw.clamp(-6.0, 6.0);
        WashState {
            chi_deg,
            a1f_deg,
            fuselage: WashFactors {
                ekx: self.ekx_fus.eval(chi_deg, a1f_deg),
                ekz: self.ekz_fus.eval(chi_deg, a1f_deg),
            },
            stabilator: WashFactors {
                ekx: self.ekx_stab.eval(chi_deg, a1f_deg),
                ekz: self.ekz_stab.eval(chi_deg, a1f_deg),
            },
            induced_velocity_m_per_s,
        }
    }
}

impl WashFactors {
    /// Velocity increment (body axes, m/s) this wash adds to the air velocity relative to the
    /// component.
    #[must_use]
    pub fn velocity_increment_m_per_s(&self, induced_velocity_m_per_s: f64) -> crate::Vec3 {
        crate::Vec3::new(
            self.ekx * induced_velocity_m_per_s,
            0.0,
            -self.ekz * induced_velocity_m_per_s,
        )
    }
}
