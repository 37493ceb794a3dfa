//! The compiled table and GUID agree with the modelDescription.xml the packer writes.

use dynamic_inversion_fcs::DynamicInversionFcs;
use fmi2::{Causality, Initial, Model, VarType, Variability};
use fmi2_md::xml::model_description_xml;
use fmi2_md::ModelDescription;

#[test]
fn compiled_variables_match_the_packed_xml() {
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../modelDescription/DynamicInversionFCS.toml"
    );
    let md = ModelDescription::from_path(path).unwrap();
    let xml = model_description_xml(&md).unwrap();
    let doc = roxmltree::Document::parse(&xml).unwrap();
    let root = doc.root_element();
    assert_eq!(root.attribute("guid"), Some(DynamicInversionFcs::GUID));
    let cs = root
        .children()
        .find(|n| n.has_tag_name("CoSimulation"))
        .unwrap();
    assert_eq!(
        cs.attribute("modelIdentifier"),
        Some(DynamicInversionFcs::MODEL_IDENTIFIER)
    );

    let xml_vars: Vec<_> = doc
        .descendants()
        .filter(|n| n.has_tag_name("ScalarVariable"))
        .collect();
    assert_eq!(xml_vars.len(), DynamicInversionFcs::VARIABLES.len());
    for (x, v) in xml_vars.iter().zip(DynamicInversionFcs::VARIABLES) {
        assert_eq!(x.attribute("name"), Some(v.name));
        assert_eq!(
            x.attribute("valueReference"),
            Some(v.vr.to_string().as_str())
        );
        let ty = match v.ty {
            VarType::Real => "Real",
            VarType::Integer => "Integer",
            VarType::Boolean => "Boolean",
            VarType::String => "String",
        };
        assert_eq!(x.first_element_child().unwrap().tag_name().name(), ty);
        let causality = match v.causality {
            Causality::Parameter => "parameter",
            Causality::CalculatedParameter => "calculatedParameter",
            Causality::Input => "input",
            Causality::Output => "output",
            Causality::Local => "local",
            Causality::Independent => "independent",
        };
        assert_eq!(x.attribute("causality"), Some(causality), "{}", v.name);
        let variability = match v.variability {
            Variability::Constant => "constant",
            Variability::Fixed => "fixed",
            Variability::Tunable => "tunable",
            Variability::Discrete => "discrete",
            Variability::Continuous => "continuous",
        };
        assert_eq!(x.attribute("variability"), Some(variability), "{}", v.name);
        let initial = match v.initial {
            Initial::Exact => "exact",
            Initial::Approx => "approx",
            Initial::Calculated => "calculated",
        };
        // Inputs carry no initial attribute in the XML; the layer treats them as exact.
        let expected = if v.causality == Causality::Input {
            None
        } else {
            Some(initial)
        };
        assert_eq!(x.attribute("initial"), expected, "{}", v.name);
    }
}
