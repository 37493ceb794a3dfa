//! The compiled table and GUID agree with the modelDescription.xml the packer writes.

use fmi2::{Causality, VarType};
use fmi2_md::xml::model_description_xml;
use fmi2_md::ModelDescription;
use span_morph_uh60::{GUID, MODEL_IDENTIFIER, VARIABLES};

#[test]
fn compiled_variables_match_the_packed_xml() {
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../modelDescription/SpanMorphUH60.toml"
    );
    fmi2_md::drift::check_compiled_table(path, GUID, MODEL_IDENTIFIER, VARIABLES).unwrap();
}

#[test]
fn outputs_declare_no_direct_feed_through() {
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../modelDescription/SpanMorphUH60.toml"
    );
    let md = ModelDescription::from_path(path).unwrap();
    let xml = model_description_xml(&md).unwrap();
    let doc = roxmltree::Document::parse(&xml).unwrap();
    let outputs = doc
        .descendants()
        .find(|n| n.has_tag_name("Outputs"))
        .unwrap();
    let unknowns: Vec<_> = outputs
        .children()
        .filter(|n| n.has_tag_name("Unknown"))
        .collect();
    let n_outputs = VARIABLES
        .iter()
        .filter(|v| v.causality == Causality::Output)
        .count();
    assert_eq!(unknowns.len(), n_outputs);
    for u in unknowns {
        assert_eq!(
            u.attribute("dependencies"),
            Some(""),
            "{:?}",
            u.attribute("index")
        );
    }
}

#[test]
fn the_names_every_user_looks_for_exist_with_si_types() {
    // docs/spec fmi.md, "Names every user will look for" (vehicle).
    let inputs = [
        "stick.lateral",
        "stick.longitudinal",
        "stick.collective",
        "pedal",
        "throttle",
        "rotor.radius",
    ];
    let parameters = [
        "trim.airspeed",
        "trim.flightPathAngle",
        "trim.heading",
        "trim.altitude",
        "trim.radius",
        "mass.grossWeight",
    ];
    let outputs = [
        "body.u",
        "body.v",
        "body.w",
        "body.p",
        "body.q",
        "body.r",
        "euler.phi",
        "euler.theta",
        "euler.psi",
        "position.north",
        "position.east",
        "altitude",
        "groundSpeed.longitudinal",
        "groundSpeed.lateral",
        "groundSpeed.vertical",
        "rotor.omega",
        "rotor.thrust",
        "rotor.torque",
        "rotor.power.induced",
        "rotor.power.profile",
        "rotor.power.total",
        "rotor.beta0",
        "rotor.beta1s",
        "rotor.beta1c",
        "rotor.theta0",
        "rotor.theta1s",
        "rotor.theta1c",
        "tailRotor.theta0",
        "trim.converged",
        "trim.stick.lateral",
        "trim.stick.longitudinal",
        "trim.stick.collective",
        "trim.pedal",
        "trim.throttle",
    ];
    let find = |n: &str| {
        VARIABLES
            .iter()
            .find(|v| v.name == n)
            .unwrap_or_else(|| panic!("{n}"))
    };
    for n in inputs {
        assert_eq!(find(n).causality, Causality::Input, "{n}");
    }
    for n in parameters {
        assert_eq!(find(n).causality, Causality::Parameter, "{n}");
    }
    for n in outputs {
        assert_eq!(find(n).causality, Causality::Output, "{n}");
    }
    assert_eq!(find("trim.converged").ty, VarType::Boolean);
    // Units: the generated XML declares them; spot-check the SI unit of a few.
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../modelDescription/SpanMorphUH60.toml"
    );
    let xml = model_description_xml(&ModelDescription::from_path(path).unwrap()).unwrap();
    let doc = roxmltree::Document::parse(&xml).unwrap();
    for (name, unit) in [
        ("mass.grossWeight", "kg"),
        ("rotor.thrust", "N"),
        ("rotor.torque", "N.m"),
        ("rotor.power.total", "W"),
        ("rotor.omega", "rad/s"),
        ("euler.theta", "rad"),
        ("groundSpeed.vertical", "m/s"),
        ("altitude", "m"),
    ] {
        let sv = doc
            .descendants()
            .find(|n| n.has_tag_name("ScalarVariable") && n.attribute("name") == Some(name))
            .unwrap();
        assert_eq!(
            sv.first_element_child().unwrap().attribute("unit"),
            Some(unit),
            "{name}"
        );
    }
}

#[test]
fn default_sub_step_is_the_library_default() {
    assert_eq!(
        span_morph_uh60::start::INTEGRATION_SUB_STEP,
        uh60::vehicle::DEFAULT_STEP_S
    );
}
