//! The drift check every FMU crate runs in its tests: the variable table and GUID compiled into the
//! binary agree, entry by entry, with the `modelDescription.xml` the packer writes from the same
//! TOML table. (Both come from one source, so this guards the generators, not the table.)

use crate::xml::model_description_xml;
use crate::ModelDescription;
use fmi2::{Causality, Initial, VarType, Variability, Variable};
use std::path::Path;

/// Compares the compiled `guid`, `model_identifier` and `variables` with the XML generated from the
/// table at `toml_path`; the error names the first disagreement.
///
/// # Errors
/// A one-line description of the first mismatch (or of a table that does not parse).
pub fn check_compiled_table(
    toml_path: impl AsRef<Path>,
    guid: &str,
    model_identifier: &str,
    variables: &[Variable],
) -> Result<(), String> {
    let md = ModelDescription::from_path(toml_path).map_err(|e| e.to_string())?;
    let xml = model_description_xml(&md).map_err(|e| e.to_string())?;
    let doc = roxmltree::Document::parse(&xml).map_err(|e| e.to_string())?;
    let root = doc.root_element();
    expect("guid", root.attribute("guid"), guid)?;
    let cs = root
        .children()
        .find(|n| n.has_tag_name("CoSimulation"))
        .ok_or("no CoSimulation element")?;
    expect(
        "modelIdentifier",
        cs.attribute("modelIdentifier"),
        model_identifier,
    )?;

    let xml_vars: Vec<_> = doc
        .descendants()
        .filter(|n| n.has_tag_name("ScalarVariable"))
        .collect();
    if xml_vars.len() != variables.len() {
        return Err(format!(
            "{} variables in the XML, {} compiled",
            xml_vars.len(),
            variables.len()
        ));
    }
    for (x, v) in xml_vars.iter().zip(variables) {
        let what = |attr: &str| format!("{} of {}", attr, v.name);
        expect(&what("name"), x.attribute("name"), v.name)?;
        expect(
            &what("valueReference"),
            x.attribute("valueReference"),
            &v.vr.to_string(),
        )?;
        let ty = x
            .first_element_child()
            .map(|c| c.tag_name().name())
            .unwrap_or_default();
        expect(&what("type"), Some(ty), type_name(v.ty))?;
        expect(
            &what("causality"),
            x.attribute("causality"),
            causality_name(v.causality),
        )?;
        expect(
            &what("variability"),
            x.attribute("variability"),
            variability_name(v.variability),
        )?;
        // Inputs carry no initial attribute in the XML; the layer treats them as exact.
        let initial = x.attribute("initial");
        if v.causality == Causality::Input {
            if initial.is_some() {
                return Err(format!("{}: present on an input", what("initial")));
            }
        } else {
            expect(&what("initial"), initial, initial_name(v.initial))?;
        }
    }
    Ok(())
}

fn expect(what: &str, found: Option<&str>, compiled: &str) -> Result<(), String> {
    match found {
        Some(f) if f == compiled => Ok(()),
        other => Err(format!(
            "{what}: XML has {other:?}, the binary has {compiled:?}"
        )),
    }
}

fn type_name(t: VarType) -> &'static str {
    match t {
        VarType::Real => "Real",
        VarType::Integer => "Integer",
        VarType::Boolean => "Boolean",
        VarType::String => "String",
    }
}

fn causality_name(c: Causality) -> &'static str {
    match c {
        Causality::Parameter => "parameter",
        Causality::CalculatedParameter => "calculatedParameter",
        Causality::Input => "input",
        Causality::Output => "output",
        Causality::Local => "local",
        Causality::Independent => "independent",
    }
}

fn variability_name(v: Variability) -> &'static str {
    match v {
        Variability::Constant => "constant",
        Variability::Fixed => "fixed",
        Variability::Tunable => "tunable",
        Variability::Discrete => "discrete",
        Variability::Continuous => "continuous",
    }
}

fn initial_name(i: Initial) -> &'static str {
    match i {
        Initial::Exact => "exact",
        Initial::Approx => "approx",
        Initial::Calculated => "calculated",
    }
}
