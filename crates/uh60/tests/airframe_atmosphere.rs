//! ISA against the standard table: U.S. Standard Atmosphere 1976 (identical to ISA below
//! 32 km), tabulated by geometric altitude z; the model takes geopotential altitude
//! H = r0 z / (r0 + z), r0 = 6,356,766 m (the standard's definition).

use uh60::atmosphere::isa;

/// Relative tolerance 1e-4: one unit in the fifth significant figure the table prints (rounding,
/// and the 1976 standard's gas constant 8.31432 J/(mol K) against the value used here).
const REL_TOL: f64 = 1e-4;

fn close(a: f64, b: f64) -> bool {
    ((a - b) / b).abs() < REL_TOL
}

#[test]
fn isa_matches_standard_table() {
    // geometric altitude m, T K, p Pa, rho kg/m^3, a m/s
    let table = [
        (0.0, 288.15, 101_325.0, 1.2250, 340.29),
        (1000.0, 281.65, 89_876.0, 1.1117, 336.43),
        (3000.0, 268.66, 70_121.0, 0.90925, 328.58),
        (5000.0, 255.68, 54_048.0, 0.73643, 320.55),
        (11_000.0, 216.77, 22_700.0, 0.36480, 295.15),
        (15_000.0, 216.65, 12_111.0, 0.19476, 295.07),
    ];
    const R0_M: f64 = 6_356_766.0;
    for (z, t, p, rho, a) in table {
        let h = R0_M * z / (R0_M + z);
        let s = isa(h, 0.0);
        assert!(close(s.temperature_k, t), "T at {h} m: {}", s.temperature_k);
        assert!(close(s.pressure_pa, p), "p at {h} m: {}", s.pressure_pa);
        assert!(
            close(s.density_kg_per_m3, rho),
            "rho at {h} m: {}",
            s.density_kg_per_m3
        );
        // The table gives a to 5 figures, 0.01 m/s: allow one unit in the last digit.
        assert!(
            (s.speed_of_sound_m_per_s - a).abs() < 0.011,
            "a at {h} m: {}",
            s.speed_of_sound_m_per_s
        );
    }
}

#[test]
fn temperature_offset_keeps_pressure_and_lowers_density() {
    let std = isa(0.0, 0.0);
    let hot = isa(0.0, 15.0);
    assert_eq!(std.pressure_pa, hot.pressure_pa);
    // rho = p / (R T): 101325 / (287.05287 * 303.15) = 1.16438 (hand computation).
    assert!((hot.density_kg_per_m3 - 1.16438).abs() < 1e-5);
    // ISA sea-level speed of sound is 1116.4 ft/s (GenHel uses 1135 ft/s).
    assert!((std.speed_of_sound_m_per_s / 0.3048 - 1116.45).abs() < 0.05);
}
