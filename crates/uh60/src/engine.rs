//! Propulsion: a 3-state engine and rotor-speed model after Padfield (Helicopter Flight Dynamics,
//! 2nd ed., sec. 3.2.6): rotor speed Omega, fuel flow chi_f and engine torque Q_e.
//!
//! - Fuel metering: `tau_f dchi_f/dt = chi_cmd(throttle) - chi_f`, `chi_cmd` linear in throttle
//!   between the HMU limits (65..785 lb/h per engine, TM-100991 Table C.1), `tau_f` = metering-valve
//!   lag + transport delay (0.030 + 0.015 s, Table C.1).
//! - Engine (gas-generator) lag: `tau_e(chi_f) dQ_e/dt = K3 (chi_f - chi_0) / Omega - Q_e`,
//!   `tau_e = tau_0 + tau_1 / chi_f` (the NG time constant falls with power roughly as 1/fuel flow). The
//!   steady engine delivers a power `K3 (chi_f - chi_0)` (a free power turbine: at a given gas state
//!   the delivered power is nearly independent of its speed near the design point), and its time
//!   constant is the NG-mode time constant of TM-100991, which falls with power.
//! - Rotor speed: `d(I Omega)/dt = Q_e - Q_MR - g_TR Q_TR - Q_acc`, with
//!   `I = I_blades(R) + I_drive` following the span (so a span change at constant angular momentum
//!   changes Omega: `I dOmega/dt = sum Q - (dI/dR) R_dot Omega`).
//!
//! K3, chi_0, tau_0 and tau_1 are fitted (least squares) at construction to the
//! three GenHel + T700 trims of NASA TM-100991 (Table B.1: power and fuel flow; Figs. B1/B3/B5: NG
//! time constants); the fit and its residuals are in `docs/engine_fit.md`. Q_e is the torque of
//! both engines referred to the main-rotor shaft. The RPM governor is not here: the throttle is an
//! input and the controller closes the loop.

use crate::data::{DataError, ENGINE_T700_BALLIN_TM100991};
use crate::state::engine;
use crate::units::{HP_TO_W, LB_TO_KG};
use serde::Deserialize;

/// Engine states.
#[derive(Debug, Clone, Copy, PartialEq, Default, serde::Serialize, serde::Deserialize)]
pub struct EngineState {
    /// Main-rotor speed, rad/s.
    pub omega_rad_per_s: f64,
    /// Fuel flow of both engines, kg/s.
    pub fuel_flow_kg_per_s: f64,
    /// Torque of both engines referred to the main-rotor shaft, N m.
    pub engine_torque_nm: f64,
}

/// Time derivative of [`EngineState`].
pub type EngineStateDot = EngineState;

impl EngineState {
    /// The states as a flat block, in the order of [`crate::state::engine`].
    #[must_use]
    pub fn to_array(&self) -> [f64; engine::LEN] {
        let mut e = [0.0; engine::LEN];
        e[engine::OMEGA] = self.omega_rad_per_s;
        e[engine::FUEL_FLOW] = self.fuel_flow_kg_per_s;
        e[engine::ENGINE_TORQUE] = self.engine_torque_nm;
        e
    }
    /// The states from a flat block in the order of [`crate::state::engine`] (the inverse of
    /// [`Self::to_array`]).
    #[must_use]
    pub fn from_array(e: &[f64; engine::LEN]) -> Self {
        Self {
            omega_rad_per_s: e[engine::OMEGA],
            fuel_flow_kg_per_s: e[engine::FUEL_FLOW],
            engine_torque_nm: e[engine::ENGINE_TORQUE],
        }
    }
}

#[derive(Deserialize)]
struct TableB1 {
    horsepower_per_engine: Vec<f64>,
    fuel_flow_per_engine_lb_per_h: Vec<f64>,
}
#[derive(Deserialize)]
struct Linear2 {
    ng_time_constant_s: Vec<f64>,
}
#[derive(Deserialize)]
struct TableC1 {
    metering_valve_lag_s: f64,
    fuel_transport_delay_s: f64,
    fuel_flow_limits_lb_per_h: [f64; 2],
}
#[derive(Deserialize)]
struct File {
    trim_conditions_table_b1: TableB1,
    linear_2dof: Linear2,
    fuel_control_table_c1: TableC1,
}

/// Least-squares straight line `y = a + b x` and its residuals.
#[derive(Debug, Clone, PartialEq)]
pub struct LineFit {
    /// Intercept: y at x = 0, in y's unit.
    pub a: f64,
    /// Slope: y per unit of x.
    pub b: f64,
    /// `y_i - (a + b x_i)` at the data points.
    pub residuals: Vec<f64>,
}

/// Least-squares straight line through `(x_i, y_i)`; `None` if the x values coincide.
#[must_use]
pub fn fit_line(x: &[f64], y: &[f64]) -> Option<LineFit> {
    let n = x.len() as f64;
    if x.len() < 2 || x.len() != y.len() {
        return None;
    }
    let mx = x.iter().sum::<f64>() / n;
    let my = y.iter().sum::<f64>() / n;
    let sxx: f64 = x.iter().map(|xi| (xi - mx) * (xi - mx)).sum();
    if sxx <= 0.0 {
        return None;
    }
    let sxy: f64 = x.iter().zip(y).map(|(xi, yi)| (xi - mx) * (yi - my)).sum();
    let b = sxy / sxx;
    let a = my - b * mx;
    let residuals = x.iter().zip(y).map(|(xi, yi)| yi - (a + b * xi)).collect();
    Some(LineFit { a, b, residuals })
}

/// The fitted engine.
#[derive(Debug, Clone, PartialEq)]
pub struct Engine {
    /// Engines sharing the load (2 T700-GE-700), as a float for the per-engine scalings.
    pub number_of_engines: f64,
    /// Power per fuel flow, W per (kg/s), both engines together.
    pub k3_w_per_kg_per_s: f64,
    /// Fuel flow at zero power (both engines), kg/s.
    pub chi0_kg_per_s: f64,
    /// Engine lag `tau_e = tau0 + tau1 / chi_f` (chi_f both engines, kg/s), s and s kg/s.
    pub tau_e0_s: f64,
    /// tau_1 of the engine lag, s kg/s.
    pub tau_e1_s_kg_per_s: f64,
    /// Fuel metering lag, s.
    pub tau_f_s: f64,
    /// Fuel flow at 0 % and 100 % throttle (both engines), kg/s.
    pub fuel_min_kg_per_s: f64,
    /// Fuel flow at 100 % throttle (both engines), kg/s (785 lb/h per engine, TM-100991 Table C.1).
    pub fuel_max_kg_per_s: f64,
    /// Power fit (hp vs lb/h per engine) and NG time-constant fit (s vs h/lb, the reciprocal of
    /// the fuel flow per engine), for reporting.
    pub power_fit_hp: LineFit,
    /// The NG time-constant fit, `tau_e = a + b / chi_f` per engine (s vs h/lb).
    pub tau_fit_s: LineFit,
}

const LB_PER_H_TO_KG_PER_S: f64 = LB_TO_KG / 3600.0;

impl Engine {
    /// Two T700-GE-700 engines fitted to NASA TM-100991.
    pub fn t700_pair() -> Result<Self, DataError> {
        let bad = |reason: String| DataError::Invalid {
            file: "engine_t700_ballin_tm100991.toml",
            reason,
        };
        let f: File =
            toml::from_str(ENGINE_T700_BALLIN_TM100991).map_err(|e| bad(e.to_string()))?;
        let wf = &f.trim_conditions_table_b1.fuel_flow_per_engine_lb_per_h;
        let hp = &f.trim_conditions_table_b1.horsepower_per_engine;
        let tau = &f.linear_2dof.ng_time_constant_s;
        let power_fit_hp = fit_line(wf, hp).ok_or_else(|| bad("power vs fuel flow fit".into()))?;
        let inv_wf: Vec<f64> = wf.iter().map(|w| 1.0 / w).collect();
        let tau_fit_s = fit_line(&inv_wf, tau).ok_or_else(|| bad("time constant fit".into()))?;
        let n = 2.0;
        // P = a + b wf per engine (hp, lb/h) -> P_total = K3 (chi - chi0), chi total in kg/s.
        let k3 = power_fit_hp.b * HP_TO_W / LB_PER_H_TO_KG_PER_S;
        let chi0_per_engine_lb_h = -power_fit_hp.a / power_fit_hp.b;
        let c = &f.fuel_control_table_c1;
        Ok(Self {
            number_of_engines: n,
            k3_w_per_kg_per_s: k3,
            chi0_kg_per_s: n * chi0_per_engine_lb_h * LB_PER_H_TO_KG_PER_S,
            tau_e0_s: tau_fit_s.a,
            // 1 / wf_per_engine = n LB_PER_H_TO_KG_PER_S / chi_total.
            tau_e1_s_kg_per_s: tau_fit_s.b * n * LB_PER_H_TO_KG_PER_S,
            tau_f_s: c.metering_valve_lag_s + c.fuel_transport_delay_s,
            fuel_min_kg_per_s: n * c.fuel_flow_limits_lb_per_h[0] * LB_PER_H_TO_KG_PER_S,
            fuel_max_kg_per_s: n * c.fuel_flow_limits_lb_per_h[1] * LB_PER_H_TO_KG_PER_S,
            power_fit_hp,
            tau_fit_s,
        })
    }

    /// Fuel-flow command (kg/s, both engines) for a throttle setting (%; clamped to 0..100).
    #[must_use]
    pub fn fuel_command_kg_per_s(&self, throttle_pct: f64) -> f64 {
        let t = throttle_pct.clamp(0.0, 100.0) / 100.0;
        self.fuel_min_kg_per_s + t * (self.fuel_max_kg_per_s - self.fuel_min_kg_per_s)
    }

    /// Throttle (%) whose steady fuel flow delivers `power_w` (unclamped: outside 0..100 means
    /// the power is outside the fuel-control range).
    #[must_use]
    pub fn throttle_for_power_pct(&self, power_w: f64) -> f64 {
        let chi = self.chi0_kg_per_s + power_w / self.k3_w_per_kg_per_s;
        100.0 * (chi - self.fuel_min_kg_per_s) / (self.fuel_max_kg_per_s - self.fuel_min_kg_per_s)
    }

    /// Steady engine power (W) at a fuel flow (kg/s, both engines); never negative.
    #[must_use]
    pub fn steady_power_w(&self, fuel_flow_kg_per_s: f64) -> f64 {
        (self.k3_w_per_kg_per_s * (fuel_flow_kg_per_s - self.chi0_kg_per_s)).max(0.0)
    }

    /// Engine lag at a fuel flow (kg/s, both engines), s; kept above the fuel-metering lag.
    #[must_use]
    pub fn tau_e_s(&self, fuel_flow_kg_per_s: f64) -> f64 {
        let chi = fuel_flow_kg_per_s.max(self.fuel_min_kg_per_s);
        (self.tau_e0_s + self.tau_e1_s_kg_per_s / chi).max(self.tau_f_s)
    }

    /// Steady state at rotor speed `omega` and shaft power `power_w` (fuel flow and torque).
    #[must_use]
    pub fn steady_state(&self, omega_rad_per_s: f64, power_w: f64) -> EngineState {
        EngineState {
            omega_rad_per_s,
            fuel_flow_kg_per_s: self.chi0_kg_per_s + power_w / self.k3_w_per_kg_per_s,
            engine_torque_nm: power_w / omega_rad_per_s,
        }
    }

    /// State derivative. `load_torque_nm`: main rotor + geared tail rotor + accessories at the
    /// main-rotor shaft; `inertia_kg_m2`, `inertia_rate_kg_m2_per_s`: rotor + drive-train polar
    /// inertia and its rate (span morphing).
    #[must_use]
    pub fn derivatives(
        &self,
        x: &EngineState,
        throttle_pct: f64,
        load_torque_nm: f64,
        inertia_kg_m2: f64,
        inertia_rate_kg_m2_per_s: f64,
    ) -> EngineStateDot {
        let omega = x.omega_rad_per_s.max(1.0);
        let chi_dot =
            (self.fuel_command_kg_per_s(throttle_pct) - x.fuel_flow_kg_per_s) / self.tau_f_s;
        let q_ss = self.steady_power_w(x.fuel_flow_kg_per_s) / omega;
        let q_dot = (q_ss - x.engine_torque_nm) / self.tau_e_s(x.fuel_flow_kg_per_s);
        let omega_dot =
            (x.engine_torque_nm - load_torque_nm - inertia_rate_kg_m2_per_s * x.omega_rad_per_s)
                / inertia_kg_m2;
        EngineStateDot {
            omega_rad_per_s: omega_dot,
            fuel_flow_kg_per_s: chi_dot,
            engine_torque_nm: q_dot,
        }
    }
}
