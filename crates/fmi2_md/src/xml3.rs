//! The FMI 3.0 `modelDescription.xml` from the same validated table as the FMI 2.0 one
//! ([`crate::xml`]): the same variables, value references, units, log categories and default
//! experiment, so the two FMUs of a model cannot disagree.
//!
//! What FMI 3.0 changes, and how the table maps onto it:
//! - the base types are elements of their own: `Real` -> `Float64`, `Integer` -> `Int32`,
//!   `Boolean` and `String` keep their names (a String's start value is a `<Start value>` child);
//! - the GUID is the `instantiationToken`;
//! - exactly one independent variable is required: `time`, value reference
//!   [`crate::TIME_VALUE_REFERENCE`] (0, which the table may not use), read by
//!   `fmi3GetFloat64` as the FMU's current time;
//! - `ModelStructure` lists `Output` and `InitialUnknown` by value reference (FMI 2.0: by index),
//!   with dependencies as value references.

use crate::error::MdError;
use crate::model::{ModelDescription, ScalarVariable, Value, VarType};
use crate::xml::{
    common_sections, flag, root_element, type_attributes, unknown_element, variable_attributes, Xml,
};
use quick_xml::events::BytesStart;

/// The FMI 3.0 element name of a base type.
#[must_use]
pub fn element_name(ty: VarType) -> &'static str {
    match ty {
        VarType::Real => "Float64",
        VarType::Integer => "Int32",
        VarType::Boolean => "Boolean",
        VarType::String => "String",
    }
}

/// The complete FMI 3.0 `modelDescription.xml` (UTF-8).
///
/// # Errors
/// [`MdError::Xml`] if the writer fails (it writes to memory, so only on a writer bug).
pub fn model_description_xml(md: &ModelDescription) -> Result<String, MdError> {
    let mut x = Xml::new();
    let m = &md.model;
    let root = root_element(&mut x, md, "3.0", "instantiationToken")?;
    x.start(root)?;

    let mut cs = BytesStart::new("CoSimulation");
    cs.push_attribute(("modelIdentifier", m.model_identifier.as_str()));
    cs.push_attribute(("needsExecutionTool", "false"));
    cs.push_attribute(("canBeInstantiatedOnlyOncePerProcess", "false"));
    cs.push_attribute(("canGetAndSetFMUState", flag(m.can_get_and_set_fmu_state)));
    cs.push_attribute(("canSerializeFMUState", flag(m.can_serialize_fmu_state)));
    cs.push_attribute((
        "canHandleVariableCommunicationStepSize",
        flag(m.can_handle_variable_communication_step_size),
    ));
    // No event mode, no intermediate update, no early return: the FMU steps from
    // communication point to communication point, as its FMI 2.0 twin.
    cs.push_attribute(("hasEventMode", "false"));
    cs.push_attribute(("providesIntermediateUpdate", "false"));
    cs.push_attribute(("mightReturnEarlyFromDoStep", "false"));
    x.empty(cs)?;

    common_sections(&mut x, md)?;

    x.start(BytesStart::new("ModelVariables"))?;
    let mut time = BytesStart::new("Float64");
    let time_vr = crate::TIME_VALUE_REFERENCE.to_string();
    time.push_attribute(("name", "time"));
    time.push_attribute(("valueReference", time_vr.as_str()));
    time.push_attribute(("description", "Simulation time"));
    time.push_attribute(("causality", "independent"));
    time.push_attribute(("variability", "continuous"));
    if md.units.iter().any(|u| u.name == "s") {
        time.push_attribute(("unit", "s"));
    }
    x.empty(time)?;
    for v in &md.variables {
        variable(&mut x, v)?;
    }
    x.end("ModelVariables")?;

    x.start(BytesStart::new("ModelStructure"))?;
    for (_, v) in md.outputs() {
        unknown(&mut x, md, "Output", v, v.dependencies.as_deref())?;
    }
    for (_, v) in md.initial_unknowns() {
        // As in FMI 2.0: no dependencies attribute, an initial unknown may depend on every
        // parameter and input.
        unknown(&mut x, md, "InitialUnknown", v, None)?;
    }
    x.end("ModelStructure")?;
    x.end("fmiModelDescription")?;
    x.finish()
}

fn variable(x: &mut Xml, v: &ScalarVariable) -> Result<(), MdError> {
    let mut e = BytesStart::new(element_name(v.ty));
    variable_attributes(&mut e, v);
    type_attributes(&mut e, v);
    match &v.start {
        // FMI 3.0 gives a String its start value as a child element.
        Some(Value::String(s)) => {
            x.start(e)?;
            let mut start = BytesStart::new("Start");
            start.push_attribute(("value", s.as_str()));
            x.empty(start)?;
            x.end(element_name(v.ty))
        }
        Some(other) => {
            let s = other.to_string();
            e.push_attribute(("start", s.as_str()));
            x.empty(e)
        }
        None => x.empty(e),
    }
}

fn unknown(
    x: &mut Xml,
    md: &ModelDescription,
    element: &str,
    v: &ScalarVariable,
    dependencies: Option<&[String]>,
) -> Result<(), MdError> {
    let key = ("valueReference", v.vr.to_string());
    unknown_element(x, element, key, dependencies, |n| {
        md.variable(n).map(|d| d.vr.to_string())
    })
}
