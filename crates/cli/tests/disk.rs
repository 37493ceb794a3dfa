//! `spanmorph disk` end to end: the CSV's columns and grid, and the induced-drag torque over the
//! disk against the rotor's own induced power at a hover trim.

use std::collections::HashMap;
use std::process::Command;

fn spanmorph(args: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_spanmorph"))
        .args(args)
        .output()
        .expect("the binary runs")
}

fn column(header: &[String], rows: &[Vec<f64>], name: &str) -> Vec<f64> {
    let k = header
        .iter()
        .position(|h| h == name)
        .unwrap_or_else(|| panic!("column {name} in {header:?}"));
    rows.iter().map(|r| r[k]).collect()
}

#[test]
fn hover_disk_csv_has_the_fields_and_its_induced_torque_is_the_induced_power() {
    let dir = std::env::temp_dir().join(format!("spanmorph-disk-test-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let disk = dir.join("disk.csv");
    let trim = dir.join("trim.csv");
    let (n_psi, n_r) = (36, 64);
    let out = spanmorph(&[
        "disk",
        "--airspeed-kt",
        "0",
        "--csv",
        disk.to_str().unwrap(),
        "--trim-csv",
        trim.to_str().unwrap(),
        "--n-psi",
        &n_psi.to_string(),
        "--n-r",
        &n_r.to_string(),
    ]);
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert!(
        out.status.success(),
        "{stdout} {}",
        String::from_utf8_lossy(&out.stderr)
    );
    // The rotor speed the disk was sampled at, from the summary line.
    let omega: f64 = stdout
        .split("rotor speed ")
        .nth(1)
        .and_then(|s| s.split_whitespace().next())
        .and_then(|s| s.parse().ok())
        .unwrap_or_else(|| panic!("rotor speed in {stdout}"));

    let mut rd = csv::Reader::from_path(&disk).unwrap();
    let header: Vec<String> = rd.headers().unwrap().iter().map(String::from).collect();
    assert_eq!(
        header,
        [
            "psi_rad",
            "r_over_r",
            "r_m",
            "inflow_angle_rad",
            "alpha_rad",
            "induced_drag_n_per_m",
            "profile_drag_n_per_m"
        ]
    );
    let rows: Vec<Vec<f64>> = rd
        .records()
        .map(|r| r.unwrap().iter().map(|v| v.parse().unwrap()).collect())
        .collect();
    assert_eq!(rows.len(), n_psi * n_r);
    assert!(rows.iter().flatten().all(|v| v.is_finite()));
    let psi = column(&header, &rows, "psi_rad");
    let r_m = column(&header, &rows, "r_m");
    let d_i = column(&header, &rows, "induced_drag_n_per_m");
    // Grid: azimuth-major, psi from 0 in equal steps, radius increasing to the tip (26.8 ft).
    for j in 0..n_psi {
        let p = psi[j * n_r];
        assert!((p - std::f64::consts::TAU * j as f64 / n_psi as f64).abs() < 1e-12);
        assert!((1..n_r).all(|i| r_m[j * n_r + i] > r_m[j * n_r + i - 1]));
        assert!((r_m[j * n_r + n_r - 1] - 8.16864).abs() < 1e-9);
    }

    // P_i = Omega * N_b * mean over psi of int D_i r dr (trapezoid on the uniform radial grid).
    let mut torque = 0.0;
    for j in 0..n_psi {
        for i in 1..n_r {
            let (a, b) = (j * n_r + i - 1, j * n_r + i);
            torque += 0.5 * (r_m[b] - r_m[a]) * (r_m[a] * d_i[a] + r_m[b] * d_i[b]);
        }
    }
    let p_disk = omega * 4.0 * torque / n_psi as f64;

    let mut tr = csv::Reader::from_path(&trim).unwrap();
    let th: HashMap<String, usize> = tr
        .headers()
        .unwrap()
        .iter()
        .enumerate()
        .map(|(i, h)| (h.to_string(), i))
        .collect();
    let rec = tr.records().next().unwrap().unwrap();
    let p_rotor: f64 = rec[th["power_induced_w"]].parse().unwrap();
    eprintln!("induced power: disk {p_disk:.0} W, rotor {p_rotor:.0} W");
    // In hover the in-plane lift component times Omega r is the lift times the inflow, which is
    // the rotor's induced power (lift x v_i). 2 %, as in uh60's rotor_disk test: the sampled
    // lift stops abruptly at the tip-loss radius (trapezoid across the step) and the rotor's
    // own sums use 20 elements. Only in hover: in forward flight the in-plane lift also carries
    // the propulsive power (freestream through the tilted disk), which is not induced power.
    assert!(
        (p_disk - p_rotor).abs() / p_rotor < 2e-2,
        "disk {p_disk} W vs rotor {p_rotor} W"
    );
    std::fs::remove_dir_all(&dir).unwrap();
}
