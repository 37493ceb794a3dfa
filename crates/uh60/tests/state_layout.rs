//! The one layout of the vehicle state (`uh60::state`): its names, ranges, the vector round trip
//! of `VehicleState`, the trim's flat state and the linear model agree, and the document prints it.

use uh60::linearize::{from_linear_state, to_linear_state, STATE_NAMES};
use uh60::state::{self, body, engine, inflow, linear, rotor};
use uh60::trim::model::FlightState;
use uh60::vehicle::VehicleState;

/// Distinct values, one per state.
fn distinct() -> [f64; state::LEN] {
    std::array::from_fn(|i| 1.0 + i as f64)
}

#[test]
fn ranges_tile_each_vector_in_order() {
    let sim: Vec<usize> = [state::BODY, state::ROTOR, state::ENGINE]
        .into_iter()
        .flatten()
        .collect();
    assert_eq!(sim, (0..state::LEN).collect::<Vec<_>>());
    let rotor_block: Vec<usize> = std::iter::once(state::PSI_ROTOR)
        .chain(state::BETA)
        .chain(state::BETA_DOT)
        .chain(state::LAMBDA)
        .collect();
    assert_eq!(rotor_block, state::ROTOR.collect::<Vec<_>>());
    let lin: Vec<usize> = [
        linear::BODY,
        linear::FLAP,
        linear::FLAP_RATE,
        linear::INFLOW,
        linear::ENGINE,
    ]
    .into_iter()
    .flatten()
    .collect();
    assert_eq!(lin, (0..linear::LEN).collect::<Vec<_>>());
    assert_eq!(state::LEN, 27);
    assert_eq!(linear::LEN, 26);
}

#[test]
fn names_agree_between_the_blocks_and_the_vectors() {
    assert_eq!(VehicleState::NAMES, state::NAMES);
    assert_eq!(STATE_NAMES, linear::NAMES);
    assert_eq!(state::NAMES[state::BODY], body::NAMES);
    assert_eq!(linear::NAMES[linear::BODY], body::NAMES);
    assert_eq!(state::NAMES[state::ENGINE], engine::NAMES);
    assert_eq!(linear::NAMES[linear::ENGINE], engine::NAMES);
    assert_eq!(state::NAMES[state::ROTOR], rotor::NAMES);
    assert_eq!(state::NAMES[state::PSI_ROTOR], "psi_rotor");
    assert_eq!(
        state::NAMES[state::BETA],
        ["beta_1", "beta_2", "beta_3", "beta_4"]
    );
    // The inflow has the same names in both vectors.
    assert_eq!(
        state::NAMES[state::LAMBDA],
        linear::NAMES[linear::INFLOW],
        "inflow"
    );
    assert_eq!(
        state::NAMES[state::LAMBDA.start + inflow::LAMBDA1C],
        "lambda1c"
    );
    assert_eq!(
        linear::NAMES[linear::FLAP],
        ["beta0", "beta1s", "beta1c", "betad"]
    );
    assert_eq!(state::NAMES[state::ENGINE.start + engine::OMEGA], "omega");
    assert_eq!(linear::NAMES[linear::OMEGA], "omega");
    // Every name once in each vector.
    for names in [&state::NAMES[..], &linear::NAMES[..]] {
        let mut sorted = names.to_vec();
        sorted.sort_unstable();
        sorted.dedup();
        assert_eq!(sorted.len(), names.len());
    }
    assert_eq!(state::UNITS[state::BODY], body::UNITS);
    assert_eq!(state::UNITS[state::ENGINE], engine::UNITS);
}

#[test]
fn the_vector_round_trip_puts_each_field_at_its_index() {
    let v = distinct();
    let x = VehicleState::from_slice(&v);
    assert_eq!(x.to_vec(), v);
    let at = |i: usize| v[i];
    assert_eq!(x.body.u, at(state::BODY.start + body::U));
    assert_eq!(x.body.theta, at(state::BODY.start + body::THETA));
    assert_eq!(x.body.down_m, at(state::BODY.start + body::DOWN));
    assert_eq!(x.rotor.psi, at(state::PSI_ROTOR));
    assert_eq!(x.rotor.beta[3], at(state::BETA.start + 3));
    assert_eq!(x.rotor.beta_dot[0], at(state::BETA_DOT.start));
    assert_eq!(
        x.rotor.lambda[inflow::LAMBDA1S],
        at(state::LAMBDA.start + 1)
    );
    assert_eq!(
        x.engine.omega_rad_per_s,
        at(state::ENGINE.start + engine::OMEGA)
    );
    assert_eq!(
        x.engine.fuel_flow_kg_per_s,
        at(state::ENGINE.start + engine::FUEL_FLOW)
    );
    assert_eq!(
        x.engine.engine_torque_nm,
        at(state::ENGINE.start + engine::ENGINE_TORQUE)
    );
    assert!(VehicleState::try_from_slice(&v[..state::LEN - 1]).is_none());

    // The trim's flat state holds the same blocks.
    let flat = FlightState::from_vehicle_state(&x);
    assert_eq!(flat.body[..], v[state::BODY]);
    assert_eq!(flat.engine[..], v[state::ENGINE]);
    assert_eq!(flat.to_vehicle_state(), x);

    // The linear vector: the body and engine blocks as they are, the inflow too, the flapping
    // back from its multi-blade coordinates to round-off.
    let l = to_linear_state(&flat);
    assert_eq!(l[linear::BODY], v[state::BODY]);
    assert_eq!(l[linear::INFLOW], v[state::LAMBDA]);
    assert_eq!(l[linear::ENGINE], v[state::ENGINE]);
    let back = from_linear_state(&l, flat.rotor.psi);
    for (a, b) in back.rotor.beta.iter().zip(&flat.rotor.beta) {
        // Four blade angles of a few rad through a 4 x 4 transform and back: round-off.
        assert!((a - b).abs() < 1e-12, "{a} vs {b}");
    }
}

#[test]
fn the_structure_document_prints_the_layout() {
    let doc = include_str!("../docs/structure.md");
    let tables = state::markdown_tables();
    assert!(
        doc.contains(&tables),
        "crates/uh60/docs/structure.md does not hold the layout of uh60::state; paste:\n{tables}"
    );
}
