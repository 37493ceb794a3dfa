//! The XML parses back and matches the table; the Rust codegen and the XML agree for every
//! table in `modelDescription/`; the SpanActuator table keeps the published interface.

use fmi2_md::codegen::{parse_generated_variables, rust_source};
use fmi2_md::xml::model_description_xml;
use fmi2_md::{Causality, Initial, ModelDescription, Value};
use std::path::PathBuf;

fn tables() -> Vec<PathBuf> {
    let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../modelDescription");
    let mut v: Vec<PathBuf> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "toml"))
        .collect();
    v.sort();
    assert!(!v.is_empty(), "no tables in {}", dir.display());
    v
}

fn children<'a>(n: roxmltree::Node<'a, 'a>, tag: &str) -> Vec<roxmltree::Node<'a, 'a>> {
    n.children().filter(|c| c.has_tag_name(tag)).collect()
}

#[test]
fn xml_parses_back_and_matches_every_table() {
    for path in tables() {
        let md = ModelDescription::from_path(&path).unwrap();
        let xml = model_description_xml(&md).unwrap();
        let doc = roxmltree::Document::parse(&xml).unwrap();
        let root = doc.root_element();
        assert_eq!(root.tag_name().name(), "fmiModelDescription");
        assert_eq!(root.attribute("fmiVersion"), Some("2.0"));
        assert_eq!(root.attribute("guid"), Some(md.guid.as_str()));
        assert_eq!(
            root.attribute("variableNamingConvention"),
            Some("structured")
        );
        assert_eq!(root.attribute("numberOfEventIndicators"), Some("0"));
        assert!(root.attribute("generationDateAndTime").is_none());

        let cs = children(root, "CoSimulation");
        assert_eq!(cs.len(), 1);
        assert_eq!(
            cs[0].attribute("modelIdentifier"),
            Some(md.model.model_identifier.as_str())
        );
        assert_eq!(
            cs[0].attribute("canNotUseMemoryManagementFunctions"),
            Some("true")
        );
        assert_eq!(cs[0].attribute("needsExecutionTool"), Some("false"));

        let units: Vec<&str> = children(children(root, "UnitDefinitions")[0], "Unit")
            .iter()
            .filter_map(|u| u.attribute("name"))
            .collect();
        let vars = children(children(root, "ModelVariables")[0], "ScalarVariable");
        assert_eq!(vars.len(), md.variables.len());
        for (x, v) in vars.iter().zip(&md.variables) {
            assert_eq!(x.attribute("name"), Some(v.name.as_str()));
            assert_eq!(
                x.attribute("valueReference"),
                Some(v.vr.to_string().as_str())
            );
            assert_eq!(x.attribute("causality"), Some(v.causality.as_str()));
            assert_eq!(x.attribute("variability"), Some(v.variability.as_str()));
            assert_eq!(x.attribute("initial"), v.initial.map(Initial::as_str));
            assert!(x.attribute("description").is_some_and(|d| !d.is_empty()));
            let ty = x.first_element_child().unwrap();
            assert_eq!(ty.tag_name().name(), v.ty.as_str());
            let start = v.start.as_ref().map(ToString::to_string);
            assert_eq!(ty.attribute("start"), start.as_deref());
            if let (Some(Value::Real(s)), Some(text)) = (&v.start, ty.attribute("start")) {
                // Shortest round-trip decimal: the XML value reads back to the same f64.
                assert_eq!(text.parse::<f64>().unwrap(), *s);
            }
            if let Some(u) = ty.attribute("unit") {
                assert!(units.contains(&u), "{u} not defined");
            }
        }

        let ms = children(root, "ModelStructure")[0];
        let outputs: Vec<usize> = children(children(ms, "Outputs")[0], "Unknown")
            .iter()
            .map(|u| u.attribute("index").unwrap().parse().unwrap())
            .collect();
        let expected: Vec<usize> = md
            .variables
            .iter()
            .enumerate()
            .filter(|(_, v)| v.causality == Causality::Output)
            .map(|(i, _)| i + 1)
            .collect();
        assert_eq!(outputs, expected, "Outputs = exactly the outputs");
        for u in children(children(ms, "Outputs")[0], "Unknown") {
            let v = &md.variables[u.attribute("index").unwrap().parse::<usize>().unwrap() - 1];
            if v.dependencies.as_ref().is_some_and(Vec::is_empty) {
                assert_eq!(u.attribute("dependencies"), Some(""));
            }
        }
        let initial: Vec<usize> = children(ms, "InitialUnknowns")
            .first()
            .map(|n| {
                children(*n, "Unknown")
                    .iter()
                    .map(|u| u.attribute("index").unwrap().parse().unwrap())
                    .collect()
            })
            .unwrap_or_default();
        // FMI 2.0 2.2.8 (CS): outputs with initial approx/calculated, and calculated parameters.
        let required: Vec<usize> = md
            .variables
            .iter()
            .enumerate()
            .filter(|(_, v)| {
                (v.causality == Causality::Output && v.initial != Some(Initial::Exact))
                    || v.causality == Causality::CalculatedParameter
            })
            .map(|(i, _)| i + 1)
            .collect();
        assert_eq!(initial, required);
    }
}

#[test]
fn codegen_and_xml_agree_for_every_table() {
    for path in tables() {
        let md = ModelDescription::from_path(&path).unwrap();
        let rust = rust_source(&md, "test");
        assert!(rust.contains(&format!("pub const GUID: &str = {:?};", md.guid)));
        let generated = parse_generated_variables(&rust);
        let xml = model_description_xml(&md).unwrap();
        let doc = roxmltree::Document::parse(&xml).unwrap();
        let from_xml: Vec<(String, u32, String, String)> = doc
            .descendants()
            .filter(|n| n.has_tag_name("ScalarVariable"))
            .map(|n| {
                (
                    n.attribute("name").unwrap().to_owned(),
                    n.attribute("valueReference").unwrap().parse().unwrap(),
                    n.first_element_child()
                        .unwrap()
                        .tag_name()
                        .name()
                        .to_owned(),
                    n.attribute("causality").unwrap().to_owned(),
                )
            })
            .collect();
        let from_rust: Vec<(String, u32, String, String)> = generated
            .into_iter()
            .map(|(n, vr, ty, c, _, _)| {
                // Rust variant `CalculatedParameter` <-> XML `calculatedParameter`.
                let mut c = c;
                c[..1].make_ascii_lowercase();
                (n, vr, ty, c)
            })
            .collect();
        assert_eq!(from_rust, from_xml, "{}", path.display());
    }
}

#[test]
fn span_actuator_keeps_its_published_interface() {
    // The interface users and the Python suite rely on (names, types, causality, SI starts;
    // 26.8 ft, 22.8 ft, 31.5 ft converted with 0.3048 m/ft).
    let path =
        PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../modelDescription/SpanActuator.toml");
    let md = ModelDescription::from_path(path).unwrap();
    let ft = 0.3048;
    let expect: [(&str, &str, &str, &str, Option<Value>); 13] = [
        (
            "profile.initialRadius",
            "Real",
            "parameter",
            "fixed",
            Some(Value::Real(26.8 * ft)),
        ),
        (
            "profile.targetRadius",
            "Real",
            "parameter",
            "fixed",
            Some(Value::Real(22.8 * ft)),
        ),
        (
            "profile.startTime",
            "Real",
            "parameter",
            "fixed",
            Some(Value::Real(30.0)),
        ),
        (
            "profile.duration",
            "Real",
            "parameter",
            "fixed",
            Some(Value::Real(60.0)),
        ),
        (
            "profile.shape",
            "Integer",
            "parameter",
            "fixed",
            Some(Value::Integer(2)),
        ),
        (
            "limits.rate",
            "Real",
            "parameter",
            "tunable",
            Some(Value::Real(0.1)),
        ),
        (
            "limits.minRadius",
            "Real",
            "parameter",
            "fixed",
            Some(Value::Real(22.8 * ft)),
        ),
        (
            "limits.maxRadius",
            "Real",
            "parameter",
            "fixed",
            Some(Value::Real(31.5 * ft)),
        ),
        (
            "command.useExternal",
            "Boolean",
            "parameter",
            "fixed",
            Some(Value::Boolean(false)),
        ),
        (
            "command.radius",
            "Real",
            "input",
            "continuous",
            Some(Value::Real(26.8 * ft)),
        ),
        ("rotor.radius", "Real", "output", "continuous", None),
        ("rotor.radiusRate", "Real", "output", "continuous", None),
        (
            "profile.commandedRadius",
            "Real",
            "output",
            "continuous",
            None,
        ),
    ];
    assert_eq!(md.variables.len(), expect.len());
    for (name, ty, causality, variability, start) in expect {
        let v = md
            .variable(name)
            .unwrap_or_else(|| panic!("{name} missing"));
        assert_eq!(v.ty.as_str(), ty, "{name}");
        assert_eq!(v.causality.as_str(), causality, "{name}");
        assert_eq!(v.variability.as_str(), variability, "{name}");
        match (&v.start, &start) {
            // 1e-12 m: the table stores the decimal metres, the test multiplies feet.
            (Some(Value::Real(a)), Some(Value::Real(b))) => {
                assert!((a - b).abs() < 1e-12, "{name}")
            }
            (a, b) => assert_eq!(a, b, "{name}"),
        }
        if ty == "Real" {
            assert!(v.unit.is_some(), "{name} has no unit");
        }
        if v.causality == Causality::Output {
            assert_eq!(
                v.dependencies.as_deref(),
                Some(&[][..]),
                "{name}: no feed-through"
            );
        }
    }
}
