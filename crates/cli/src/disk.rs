//! `spanmorph disk`: trim at one condition, then sample the main-rotor disk (azimuth x radius) at
//! the trimmed state and write the fields the report plots as SI CSV.

use std::io::Write;
use std::path::PathBuf;

use clap::Args;
use nalgebra::Vector3;
use serde::Serialize;
use uh60::trim::{trim, TrimOptions};
use uh60::vehicle::{AccelEstimate, Environment, Vehicle, VehicleConfig};

use crate::condition::ConditionArgs;
use crate::table::{print_table, write_csv, TrimRowSi};
use crate::{create, CliError, Config};

/// Options of the `disk` subcommand.
#[derive(Debug, Clone, Args)]
pub struct DiskArgs {
    #[command(flatten)]
    pub condition: ConditionArgs,
    /// The disk CSV ('-' for standard output).
    #[arg(long)]
    pub csv: PathBuf,
    /// Also write the trim row (SI CSV) to this file.
    #[arg(long)]
    pub trim_csv: Option<PathBuf>,
    /// Azimuth samples over a revolution (psi = 0 over the tail).
    #[arg(long, default_value_t = 72)]
    pub n_psi: usize,
    /// Radial samples, root cut-out to tip.
    #[arg(long, default_value_t = 40)]
    pub n_r: usize,
}

/// One CSV row: SI, units in the column names.
#[derive(Debug, Serialize)]
struct DiskRow {
    psi_rad: f64,
    r_over_r: f64,
    r_m: f64,
    inflow_angle_rad: f64,
    alpha_rad: f64,
    induced_drag_n_per_m: f64,
    profile_drag_n_per_m: f64,
}

/// The study vehicle as a concrete type: the disk sampler needs the `MainRotor`, not the trait.
fn vehicle(config: Config) -> Result<Vehicle, CliError> {
    let cfg = match config {
        Config::Study => VehicleConfig::study(),
        Config::Genhel16400 => VehicleConfig::genhel_16400(),
    };
    Vehicle::new(&cfg).map_err(|e| CliError::Model(e.to_string()))
}

/// Trim, sample, write. The trim table goes to `out`.
pub fn run(args: &DiskArgs, config: Config, out: &mut impl Write) -> Result<(), CliError> {
    if args.n_psi < 4 || args.n_r < 2 {
        return Err(CliError::Range(
            "disk needs --n-psi >= 4 and --n-r >= 2".into(),
        ));
    }
    let veh = vehicle(config)?;
    let req = args.condition.request();
    let res = trim(&veh, &req, &TrimOptions::default())?;
    let rows = [TrimRowSi::from_result(&res)];
    print_table(out, &rows)?;
    if let Some(p) = &args.trim_csv {
        write_csv(create(p)?, &rows, false)?;
    }
    res.ensure_converged()?;

    let x = res.vehicle_state();
    let env = Environment {
        altitude_m: req.altitude_m,
        temperature_offset_k: req.temperature_offset_k,
        wind_ned_m_per_s: Vector3::zeros(),
    };
    // The revolution-averaged accelerations the trim converged on (steady flight: ~0 and 1 g).
    let acc = AccelEstimate {
        omega_dot_body_rad_per_s2: Vector3::from(res.observed.omega_dot_body_rad_per_s2),
        specific_force_body_m_per_s2: Vector3::from(res.observed.specific_force_body_m_per_s2),
        rotor_omega_dot_rad_per_s2: 0.0,
    };
    let u = veh.main_rotor_inputs(&x, &res.vehicle_controls(), &env, &acc);
    let samples = veh
        .main_rotor()
        .sample_disk(&x.rotor, &u, args.n_psi, args.n_r);
    let mut w = csv::Writer::from_writer(create(&args.csv)?);
    for s in &samples {
        w.serialize(DiskRow {
            psi_rad: s.psi_rad,
            r_over_r: s.r_over_r,
            r_m: s.r_over_r * u.radius_m,
            inflow_angle_rad: s.inflow_angle_rad,
            alpha_rad: s.alpha_rad,
            induced_drag_n_per_m: s.induced_drag_n_per_m,
            profile_drag_n_per_m: s.profile_drag_n_per_m,
        })?;
    }
    w.flush()?;
    writeln!(
        out,
        "disk: {} x {} samples (psi x r) at rotor speed {:.6} rad/s, R {:.5} m",
        args.n_psi, args.n_r, u.omega_rad_per_s, u.radius_m
    )?;
    Ok(())
}
