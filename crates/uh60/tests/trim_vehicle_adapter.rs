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
    // One set of names (`uh60::state`) for the vehicle's vector and the flat state.
    for (i, n) in BODY_NAMES.iter().enumerate() {
        assert_eq!(flat.body[i], by_name(n), "{n}");
    }
    for (i, n) in ENGINE_NAMES.iter().enumerate() {
        assert_eq!(flat.engine[i], by_name(n), "{n}");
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
