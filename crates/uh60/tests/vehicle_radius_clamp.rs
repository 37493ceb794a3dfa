//! The span input is clamped to the morphing range, with a flag only for real excursions.

use uh60::vehicle::{Vehicle, VehicleConfig};

#[test]
fn a_limit_given_in_another_conversion_is_not_a_clamp() {
    let vehicle = Vehicle::new(&VehicleConfig::study()).expect("vehicle data");
    // 22.8 ft and 31.5 ft written in metres by hand (as the actuator FMU declares them) differ from
    // the library's ft-to-m product in the last bit; that is round-off, not an out-of-range input.
    let (lo, _, flagged) = vehicle.clamp_radius(6.949_44, 0.0);
    assert!(!flagged);
    assert!((lo - 6.949_44).abs() < 1e-12);
    let (hi, _, flagged) = vehicle.clamp_radius(9.601_2, 0.0);
    assert!(!flagged);
    assert!((hi - 9.601_2).abs() < 1e-12);
}

#[test]
fn a_real_excursion_is_clamped_and_flagged() {
    let vehicle = Vehicle::new(&VehicleConfig::study()).expect("vehicle data");
    // 1 mm beyond either limit is a real command outside the mechanism's travel.
    let (lo, rate, flagged) = vehicle.clamp_radius(6.949_44 - 1e-3, -0.1);
    assert!(flagged);
    assert!((lo - 6.949_44).abs() < 1e-12);
    assert_eq!(rate, 0.0, "no further retraction at the stop");
    let (hi, rate, flagged) = vehicle.clamp_radius(9.601_2 + 1e-3, 0.1);
    assert!(flagged);
    assert!((hi - 9.601_2).abs() < 1e-12);
    assert_eq!(rate, 0.0, "no further extension at the stop");
    let (mid, rate, flagged) = vehicle.clamp_radius(8.0, 0.05);
    assert!(!flagged);
    assert_eq!((mid, rate), (8.0, 0.05));
}
