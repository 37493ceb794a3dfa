//! The compiled table and GUID agree with the modelDescription.xml the packer writes.

use fmi2::Model;
use span_actuator::SpanActuator;

#[test]
fn compiled_variables_match_the_packed_xml() {
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../modelDescription/SpanActuator.toml"
    );
    fmi2_md::drift::check_compiled_table(
        path,
        SpanActuator::GUID,
        SpanActuator::MODEL_IDENTIFIER,
        SpanActuator::VARIABLES,
    )
    .unwrap();
}

#[test]
fn a_disagreement_is_named() {
    // The check must be able to fail: a table whose second variable has another value reference,
    // or a wrong GUID, is refused with the culprit named.
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../modelDescription/SpanActuator.toml"
    );
    let mut vars = SpanActuator::VARIABLES.to_vec();
    vars[1].vr += 100;
    let err = fmi2_md::drift::check_compiled_table(
        path,
        SpanActuator::GUID,
        SpanActuator::MODEL_IDENTIFIER,
        &vars,
    )
    .unwrap_err();
    assert!(err.contains(vars[1].name), "{err}");
    let err = fmi2_md::drift::check_compiled_table(
        path,
        "{00000000-0000-0000-0000-000000000000}",
        SpanActuator::MODEL_IDENTIFIER,
        SpanActuator::VARIABLES,
    )
    .unwrap_err();
    assert!(err.contains("guid"), "{err}");
}
