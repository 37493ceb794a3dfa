//! The binary end to end: one-line errors with a non-zero status, and a trim written as SI CSV.

use std::process::Command;

fn spanmorph(args: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_spanmorph"))
        .args(args)
        .output()
        .expect("the binary runs")
}

#[test]
fn a_bad_range_is_one_line_and_status_1() {
    let out = spanmorph(&["sweep", "--airspeed", "0:10"]);
    assert_eq!(out.status.code(), Some(1));
    let err = String::from_utf8(out.stderr).unwrap();
    assert_eq!(err.lines().count(), 1, "{err}");
    assert!(err.contains("start:stop:step"), "{err}");
}

#[test]
fn hover_trim_writes_si_csv() {
    let dir = std::env::temp_dir().join(format!("spanmorph-cli-test-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let csv = dir.join("hover.csv");
    let out = spanmorph(&["trim", "--airspeed-kt", "0", "--csv", csv.to_str().unwrap()]);
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert!(
        out.status.success(),
        "{stdout} {}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert!(stdout.contains("yes"), "converged column: {stdout}");
    let text = std::fs::read_to_string(&csv).unwrap();
    let header = text.lines().next().unwrap();
    assert!(header.starts_with("airspeed_m_per_s,radius_m,"), "{header}");
    assert!(header.contains("power_total_w"));
    let row: Vec<&str> = text.lines().nth(1).unwrap().split(',').collect();
    // 26.8 ft = 8.16864 m exactly; the file is SI.
    assert!((row[1].parse::<f64>().unwrap() - 8.16864).abs() < 1e-9);
    std::fs::remove_dir_all(&dir).unwrap();
}
