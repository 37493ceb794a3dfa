//! The flat state used by trim and linearisation maps every vehicle state to its namesake.

use uh60::trim::model::{FlightState, Inputs, BODY_NAMES, ENGINE_NAMES};
use uh60::vehicle::VehicleState;
use uh60::Sticks;

#[test]
fn flat_state_round_trips_through_the_vehicle_state_by_name() {
    let values: Vec<f64> = (0..VehicleState::LEN).map(|i| 1.0 + i as f64).collect();
    let v = VehicleState::from_slice(&values);
    let flat = FlightState::from_vehicle_state(&v);
    let by_name = |n: &str| values[VehicleState::NAMES.iter().position(|m| *m == n).unwrap()];
    // The vehicle calls the positions north / east / down and the engine states
    // omega / fuel_flow / engine_torque.
    let vehicle_body = [
        "u", "v", "w", "p", "q", "r", "phi", "theta", "psi", "north", "east", "down",
    ];
    for (i, n) in vehicle_body.iter().enumerate() {
        assert_eq!(flat.body[i], by_name(n), "{} / {n}", BODY_NAMES[i]);
    }
    for (i, n) in ["omega", "fuel_flow", "engine_torque"].iter().enumerate() {
        assert_eq!(flat.engine[i], by_name(n), "{} / {n}", ENGINE_NAMES[i]);
    }
    assert_eq!(flat.rotor.psi, by_name("psi_rotor"));
    assert_eq!(flat.rotor.beta[2], by_name("beta_3"));
    assert_eq!(flat.rotor.beta_dot[0], by_name("beta_dot_1"));
    assert_eq!(flat.rotor.lambda[2], by_name("lambda1c"));
    assert_eq!(flat.to_vehicle_state(), v);
}

#[test]
fn inputs_map_to_vehicle_controls() {
    let u = Inputs {
        sticks: Sticks::new(1.0, 2.0, 3.0, 4.0, 5.0),
        radius_m: 8.0,
    };
    let c = u.to_controls();
    assert_eq!(c.sticks.into_array(), [1.0, 2.0, 3.0, 4.0, 5.0]);
    assert_eq!(c.radius_m, 8.0);
    assert_eq!(c.radius_dot_m_per_s, 0.0, "trim is steady");
}
