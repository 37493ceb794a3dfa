//! `modelDescription.xml` from the validated table, written with quick-xml's event writer
//! (attribute values escaped by the writer). No generation date is written, so the same table
//! always gives byte-identical XML.

use crate::error::MdError;
use crate::model::{ModelDescription, ScalarVariable};
use quick_xml::events::{BytesDecl, BytesEnd, BytesStart, Event};
use quick_xml::Writer;

pub(crate) struct Xml {
    pub(crate) w: Writer<Vec<u8>>,
}

impl Xml {
    pub(crate) fn new() -> Self {
        Xml {
            w: Writer::new_with_indent(Vec::new(), b' ', 2),
        }
    }
    pub(crate) fn finish(self) -> Result<String, MdError> {
        let mut bytes = self.w.into_inner();
        bytes.push(b'\n');
        String::from_utf8(bytes).map_err(|e| MdError::Xml(e.to_string()))
    }
    pub(crate) fn event(&mut self, e: Event<'_>) -> Result<(), MdError> {
        self.w
            .write_event(e)
            .map_err(|e| MdError::Xml(e.to_string()))
    }
    pub(crate) fn start(&mut self, e: BytesStart<'_>) -> Result<(), MdError> {
        self.event(Event::Start(e))
    }
    pub(crate) fn empty(&mut self, e: BytesStart<'_>) -> Result<(), MdError> {
        self.event(Event::Empty(e))
    }
    pub(crate) fn end(&mut self, name: &str) -> Result<(), MdError> {
        self.event(Event::End(BytesEnd::new(name)))
    }
}

pub(crate) fn flag(b: bool) -> &'static str {
    if b {
        "true"
    } else {
        "false"
    }
}

/// The complete `modelDescription.xml` (UTF-8).
///
/// # Errors
/// [`MdError::Xml`] if the writer fails (it writes to memory, so only on a writer bug).
pub fn model_description_xml(md: &ModelDescription) -> Result<String, MdError> {
    let mut x = Xml::new();
    let m = &md.model;
    let mut root = root_element(&mut x, md, "2.0", "guid")?;
    root.push_attribute(("numberOfEventIndicators", "0"));
    x.start(root)?;

    let mut cs = BytesStart::new("CoSimulation");
    cs.push_attribute(("modelIdentifier", m.model_identifier.as_str()));
    cs.push_attribute(("needsExecutionTool", "false"));
    cs.push_attribute((
        "canHandleVariableCommunicationStepSize",
        flag(m.can_handle_variable_communication_step_size),
    ));
    cs.push_attribute(("canInterpolateInputs", "false"));
    cs.push_attribute(("maxOutputDerivativeOrder", "0"));
    cs.push_attribute(("canRunAsynchronuously", "false"));
    cs.push_attribute(("canBeInstantiatedOnlyOncePerProcess", "false"));
    cs.push_attribute(("canNotUseMemoryManagementFunctions", "true"));
    cs.push_attribute(("canGetAndSetFMUstate", flag(m.can_get_and_set_fmu_state)));
    cs.push_attribute(("canSerializeFMUstate", flag(m.can_serialize_fmu_state)));
    cs.push_attribute(("providesDirectionalDerivative", "false"));
    x.empty(cs)?;

    common_sections(&mut x, md)?;

    x.start(BytesStart::new("ModelVariables"))?;
    for (i, v) in md.variables.iter().enumerate() {
        scalar_variable(&mut x, i + 1, v)?;
    }
    x.end("ModelVariables")?;

    x.start(BytesStart::new("ModelStructure"))?;
    let outputs: Vec<_> = md.outputs().collect();
    if !outputs.is_empty() {
        x.start(BytesStart::new("Outputs"))?;
        for (index, v) in outputs {
            unknown(&mut x, md, index, v.dependencies.as_deref())?;
        }
        x.end("Outputs")?;
    }
    let initial: Vec<_> = md.initial_unknowns().collect();
    if !initial.is_empty() {
        x.start(BytesStart::new("InitialUnknowns"))?;
        for (index, _) in initial {
            // No dependencies attribute: an initial unknown may depend on every known
            // (parameters and inputs), which is the truth for outputs computed at initialisation.
            unknown(&mut x, md, index, None)?;
        }
        x.end("InitialUnknowns")?;
    }
    x.end("ModelStructure")?;
    x.end("fmiModelDescription")?;

    x.finish()
}

/// The XML declaration, written, and the root element `fmiModelDescription` of FMI
/// `fmi_version`, not yet written: the version, the model name, the GUID under `token` (FMI 2.0
/// `guid`, FMI 3.0 `instantiationToken`), the descriptive attributes and the naming convention.
pub(crate) fn root_element(
    x: &mut Xml,
    md: &ModelDescription,
    fmi_version: &str,
    token: &str,
) -> Result<BytesStart<'static>, MdError> {
    x.event(Event::Decl(BytesDecl::new("1.0", Some("UTF-8"), None)))?;
    let m = &md.model;
    let mut root = BytesStart::new("fmiModelDescription");
    root.push_attribute(("fmiVersion", fmi_version));
    root.push_attribute(("modelName", m.model_name.as_str()));
    root.push_attribute((token, md.guid.as_str()));
    info_attributes(&mut root, m);
    root.push_attribute(("variableNamingConvention", "structured"));
    Ok(root)
}

/// The attributes of a variable that FMI 2.0 (`ScalarVariable`) and FMI 3.0 (the type's element)
/// write alike: name, value reference, description, causality, variability, initial.
pub(crate) fn variable_attributes(e: &mut BytesStart<'_>, v: &ScalarVariable) {
    let vr = v.vr.to_string();
    e.push_attribute(("name", v.name.as_str()));
    e.push_attribute(("valueReference", vr.as_str()));
    e.push_attribute(("description", v.description.as_str()));
    e.push_attribute(("causality", v.causality.as_str()));
    e.push_attribute(("variability", v.variability.as_str()));
    if let Some(i) = v.initial {
        e.push_attribute(("initial", i.as_str()));
    }
}

/// The attributes of a variable's type that FMI 2.0 (the type's child element) and FMI 3.0 (the
/// type's element) write alike: unit, display unit, min, max.
pub(crate) fn type_attributes(t: &mut BytesStart<'_>, v: &ScalarVariable) {
    if let Some(u) = &v.unit {
        t.push_attribute(("unit", u.as_str()));
    }
    if let Some(d) = &v.display_unit {
        t.push_attribute(("displayUnit", d.as_str()));
    }
    for (name, value) in [("min", &v.min), ("max", &v.max)] {
        if let Some(s) = value.as_ref().map(ToString::to_string) {
            t.push_attribute((name, s.as_str()));
        }
    }
}

/// An `Unknown` (FMI 2.0) or `Output` / `InitialUnknown` (FMI 3.0) element: `key` (`index` or
/// `valueReference`) and the dependencies, each written by `id` (a variable found by name).
pub(crate) fn unknown_element(
    x: &mut Xml,
    element: &str,
    key: (&str, String),
    dependencies: Option<&[String]>,
    id: impl Fn(&str) -> Option<String>,
) -> Result<(), MdError> {
    let mut e = BytesStart::new(element);
    e.push_attribute((key.0, key.1.as_str()));
    let deps = dependencies.map(|d| d.iter().filter_map(|n| id(n)).collect::<Vec<_>>().join(" "));
    if let Some(d) = &deps {
        e.push_attribute(("dependencies", d.as_str()));
    }
    x.empty(e)
}

/// The root's descriptive attributes, alike in FMI 2.0 and 3.0.
pub(crate) fn info_attributes(root: &mut BytesStart<'_>, m: &crate::model::ModelInfo) {
    root.push_attribute(("description", m.description.as_str()));
    if let Some(a) = &m.author {
        root.push_attribute(("author", a.as_str()));
    }
    if let Some(v) = &m.version {
        root.push_attribute(("version", v.as_str()));
    }
    if let Some(g) = &m.generation_tool {
        root.push_attribute(("generationTool", g.as_str()));
    }
    if let Some(d) = &m.generation_date_and_time {
        root.push_attribute(("generationDateAndTime", d.as_str()));
    }
}

/// `UnitDefinitions`, `LogCategories` and `DefaultExperiment`: written alike by FMI 2.0 and 3.0
/// (both define a display unit as value_display = factor * value_unit + offset).
pub(crate) fn common_sections(x: &mut Xml, md: &ModelDescription) -> Result<(), MdError> {
    let m = &md.model;
    if !md.units.is_empty() {
        x.start(BytesStart::new("UnitDefinitions"))?;
        for u in &md.units {
            let mut e = BytesStart::new("Unit");
            e.push_attribute(("name", u.name.as_str()));
            x.start(e)?;
            let mut b = BytesStart::new("BaseUnit");
            let exps: Vec<(&str, String)> = u
                .base_unit
                .exponents()
                .into_iter()
                .map(|(n, v)| (n, v.to_string()))
                .collect();
            for (n, v) in &exps {
                b.push_attribute((*n, v.as_str()));
            }
            let factor = u.base_unit.factor.map(|f| f.to_string());
            if let Some(f) = &factor {
                b.push_attribute(("factor", f.as_str()));
            }
            let offset = u.base_unit.offset.map(|f| f.to_string());
            if let Some(o) = &offset {
                b.push_attribute(("offset", o.as_str()));
            }
            x.empty(b)?;
            for d in &u.display_units {
                let mut e = BytesStart::new("DisplayUnit");
                let (f, o) = (d.factor.to_string(), d.offset.to_string());
                e.push_attribute(("name", d.name.as_str()));
                e.push_attribute(("factor", f.as_str()));
                e.push_attribute(("offset", o.as_str()));
                x.empty(e)?;
            }
            x.end("Unit")?;
        }
        x.end("UnitDefinitions")?;
    }

    if !m.log_categories.is_empty() {
        x.start(BytesStart::new("LogCategories"))?;
        for c in &m.log_categories {
            let mut e = BytesStart::new("Category");
            e.push_attribute(("name", c.name.as_str()));
            e.push_attribute(("description", c.description.as_str()));
            x.empty(e)?;
        }
        x.end("LogCategories")?;
    }

    if let Some(d) = &md.default_experiment {
        let mut e = BytesStart::new("DefaultExperiment");
        let fields = [
            ("startTime", d.start_time),
            ("stopTime", d.stop_time),
            ("tolerance", d.tolerance),
            ("stepSize", d.step_size),
        ];
        let texts: Vec<(&str, String)> = fields
            .iter()
            .filter_map(|(n, v)| v.map(|v| (*n, v.to_string())))
            .collect();
        for (n, v) in &texts {
            e.push_attribute((*n, v.as_str()));
        }
        x.empty(e)?;
    }

    Ok(())
}

fn scalar_variable(x: &mut Xml, index: usize, v: &ScalarVariable) -> Result<(), MdError> {
    x.event(Event::Comment(quick_xml::events::BytesText::new(&format!(
        " index {index} "
    ))))?;
    let mut e = BytesStart::new("ScalarVariable");
    variable_attributes(&mut e, v);
    x.start(e)?;
    let mut t = BytesStart::new(v.ty.as_str());
    type_attributes(&mut t, v);
    if let Some(s) = v.start.as_ref().map(ToString::to_string) {
        t.push_attribute(("start", s.as_str()));
    }
    x.empty(t)?;
    x.end("ScalarVariable")
}

fn unknown(
    x: &mut Xml,
    md: &ModelDescription,
    index: usize,
    dependencies: Option<&[String]>,
) -> Result<(), MdError> {
    unknown_element(
        x,
        "Unknown",
        ("index", index.to_string()),
        dependencies,
        |n| md.index_of(n).map(|i| i.to_string()),
    )
}
