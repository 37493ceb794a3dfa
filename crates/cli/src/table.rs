//! Trim tables: one row per trim point, SI in files (or the paper's units when asked), the
//! paper's units on screen.

use std::io::Write;

use serde::Serialize;
use uh60::trim::TrimResult;
use uh60::units::{FT_TO_M, HP_TO_W, KT_TO_M_PER_S, LBF_TO_N, RAD_TO_DEG};

use crate::CliError;

/// One trim point in SI.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct TrimRowSi {
    pub airspeed_m_per_s: f64,
    pub radius_m: f64,
    pub lateral_pct: f64,
    pub longitudinal_pct: f64,
    pub collective_pct: f64,
    pub pedal_pct: f64,
    pub throttle_pct: f64,
    pub theta0_rad: f64,
    pub theta1s_rad: f64,
    pub theta1c_rad: f64,
    pub theta0_tr_rad: f64,
    pub phi_rad: f64,
    pub theta_rad: f64,
    pub sideslip_rad: f64,
    pub thrust_n: f64,
    pub power_induced_w: f64,
    pub power_profile_w: f64,
    pub power_total_w: f64,
    pub tail_power_w: f64,
    pub residual_linear_max_m_per_s2: f64,
    pub residual_angular_max_rad_per_s2: f64,
    pub iterations: usize,
    pub converged: bool,
    pub message: String,
}

/// One trim point in the paper's units (kt, ft, deg, hp, lbf).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct TrimRowPaper {
    pub airspeed_kt: f64,
    pub radius_ft: f64,
    pub lateral_pct: f64,
    pub longitudinal_pct: f64,
    pub collective_pct: f64,
    pub pedal_pct: f64,
    pub throttle_pct: f64,
    pub theta0_deg: f64,
    pub theta1s_deg: f64,
    pub theta1c_deg: f64,
    pub theta0_tr_deg: f64,
    pub phi_deg: f64,
    pub theta_deg: f64,
    pub sideslip_deg: f64,
    pub thrust_lbf: f64,
    pub power_induced_hp: f64,
    pub power_profile_hp: f64,
    pub power_total_hp: f64,
    pub tail_power_hp: f64,
    pub residual_linear_max_m_per_s2: f64,
    pub residual_angular_max_rad_per_s2: f64,
    pub iterations: usize,
    pub converged: bool,
    pub message: String,
}

fn max_abs(v: &[f64]) -> f64 {
    v.iter().fold(0.0, |a: f64, b| a.max(b.abs()))
}

impl TrimRowSi {
    pub fn from_result(r: &TrimResult) -> Self {
        let o = &r.observed;
        Self {
            airspeed_m_per_s: r.request.airspeed_m_per_s,
            radius_m: r.inputs.radius_m,
            lateral_pct: r.inputs.sticks.lateral,
            longitudinal_pct: r.inputs.sticks.longitudinal,
            collective_pct: r.inputs.sticks.collective,
            pedal_pct: r.inputs.sticks.pedal,
            throttle_pct: r.inputs.sticks.throttle,
            theta0_rad: o.theta0_rad,
            theta1s_rad: o.theta1s_rad,
            theta1c_rad: o.theta1c_rad,
            theta0_tr_rad: o.theta0_tr_rad,
            phi_rad: r.phi_rad,
            theta_rad: r.theta_rad,
            sideslip_rad: r.sideslip_rad,
            thrust_n: o.thrust_n,
            power_induced_w: o.power_induced_w,
            power_profile_w: o.power_profile_w,
            power_total_w: o.power_total_w,
            tail_power_w: o.tail_power_w,
            residual_linear_max_m_per_s2: max_abs(&r.residual[..3]),
            residual_angular_max_rad_per_s2: max_abs(&r.residual[3..6]),
            iterations: r.iterations,
            converged: r.converged,
            message: r.message.clone(),
        }
    }

    pub fn paper(&self) -> TrimRowPaper {
        let d = RAD_TO_DEG;
        let hp = 1.0 / HP_TO_W;
        TrimRowPaper {
            airspeed_kt: self.airspeed_m_per_s / KT_TO_M_PER_S,
            radius_ft: self.radius_m / FT_TO_M,
            lateral_pct: self.lateral_pct,
            longitudinal_pct: self.longitudinal_pct,
            collective_pct: self.collective_pct,
            pedal_pct: self.pedal_pct,
            throttle_pct: self.throttle_pct,
            theta0_deg: self.theta0_rad * d,
            theta1s_deg: self.theta1s_rad * d,
            theta1c_deg: self.theta1c_rad * d,
            theta0_tr_deg: self.theta0_tr_rad * d,
            phi_deg: self.phi_rad * d,
            theta_deg: self.theta_rad * d,
            sideslip_deg: self.sideslip_rad * d,
            thrust_lbf: self.thrust_n / LBF_TO_N,
            power_induced_hp: self.power_induced_w * hp,
            power_profile_hp: self.power_profile_w * hp,
            power_total_hp: self.power_total_w * hp,
            tail_power_hp: self.tail_power_w * hp,
            residual_linear_max_m_per_s2: self.residual_linear_max_m_per_s2,
            residual_angular_max_rad_per_s2: self.residual_angular_max_rad_per_s2,
            iterations: self.iterations,
            converged: self.converged,
            message: self.message.clone(),
        }
    }
}

/// The screen table, paper units.
pub fn print_table(out: &mut impl Write, rows: &[TrimRowSi]) -> std::io::Result<()> {
    writeln!(
        out,
        "{:>6} {:>6} | {:>6} {:>6} {:>6} {:>6} {:>6} | {:>6} {:>6} {:>6} {:>6} | {:>6} {:>6} | {:>7} {:>7} {:>7} {:>6} | {:>9} {:>9} | conv",
        "V kt", "R ft", "lat%", "lon%", "col%", "ped%", "thr%", "th0", "th1s", "th1c", "th0TR", "phi", "theta",
        "Pi hp", "Pp hp", "Ptot hp", "Ptr hp", "res m/s2", "res r/s2"
    )?;
    for r in rows {
        let p = r.paper();
        writeln!(
            out,
            "{:>6.1} {:>6.2} | {:>6.2} {:>6.2} {:>6.2} {:>6.2} {:>6.2} | {:>6.2} {:>6.2} {:>6.2} {:>6.2} | {:>6.2} {:>6.2} | {:>7.1} {:>7.1} {:>7.1} {:>6.1} | {:>9.2e} {:>9.2e} | {}",
            p.airspeed_kt, p.radius_ft, p.lateral_pct, p.longitudinal_pct, p.collective_pct, p.pedal_pct,
            p.throttle_pct, p.theta0_deg, p.theta1s_deg, p.theta1c_deg, p.theta0_tr_deg, p.phi_deg, p.theta_deg,
            p.power_induced_hp, p.power_profile_hp, p.power_total_hp, p.tail_power_hp,
            p.residual_linear_max_m_per_s2, p.residual_angular_max_rad_per_s2,
            conv_column(p.converged, &p.message)
        )?;
    }
    Ok(())
}

/// "yes" or "NO", with the trim's message: how a converged point was reached, and where the
/// request was changed (a zero-bank request below the zero-bank speed is trimmed at zero sideslip)
/// the change, so that no row silently answers another question than the one asked.
fn conv_column(converged: bool, message: &str) -> String {
    match (converged, message.is_empty()) {
        (true, true) => "yes".to_string(),
        (true, false) => format!("yes: {message}"),
        (false, _) => format!("NO: {message}"),
    }
}

/// Writes the rows as CSV (SI, or the paper's units).
pub fn write_csv(out: impl Write, rows: &[TrimRowSi], paper_units: bool) -> Result<(), CliError> {
    let mut w = csv::Writer::from_writer(out);
    for r in rows {
        if paper_units {
            w.serialize(r.paper())?;
        } else {
            w.serialize(r)?;
        }
    }
    w.flush()?;
    Ok(())
}

/// Writes the rows as a JSON array (SI, or the paper's units).
pub fn write_json(out: impl Write, rows: &[TrimRowSi], paper_units: bool) -> Result<(), CliError> {
    if paper_units {
        let p: Vec<TrimRowPaper> = rows.iter().map(TrimRowSi::paper).collect();
        serde_json::to_writer_pretty(out, &p)?;
    } else {
        serde_json::to_writer_pretty(out, rows)?;
    }
    Ok(())
}
