//! Pack a fixture FMU and system, then inspect the archives as a master would.

use fmi2_md::{ModelDescription, Value};
use pack::fmu::{write_fmu, FmiVersion, FmuSources};
use pack::ssp::write_ssp;
use pack::system::parse_system;
use pack::PackError;
use std::collections::BTreeSet;
use std::io::Read;
use std::path::{Path, PathBuf};

fn fixtures() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("tests/fixtures")
}

fn demo() -> ModelDescription {
    ModelDescription::from_path(fixtures().join("Demo.toml")).unwrap()
}

/// A fresh scratch folder per test, removed when the guard drops.
struct Scratch(PathBuf);

impl Drop for Scratch {
    fn drop(&mut self) {
        let _ = std::fs::remove_dir_all(&self.0);
    }
}

impl std::ops::Deref for Scratch {
    type Target = Path;
    fn deref(&self) -> &Path {
        &self.0
    }
}

fn scratch(name: &str) -> Scratch {
    let d = std::env::temp_dir().join(format!("pack-test-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    Scratch(d)
}

/// Stands in for the cdylib: not a library, but it carries the GUID as a real one does.
fn fake_so() -> Vec<u8> {
    let mut b = b"\x7fELF not really a library ".to_vec();
    b.extend_from_slice(demo().guid.as_bytes());
    b
}

fn pack_demo(dir: &Path) -> PathBuf {
    pack_demo_as(dir, FmiVersion::V2)
}

fn pack_demo_as(dir: &Path, version: FmiVersion) -> PathBuf {
    let binary = dir.join("libdemo.so");
    std::fs::write(&binary, fake_so()).unwrap();
    let src = FmuSources {
        md: demo(),
        binary,
        crate_dir: fixtures().join("fmus/demo"),
        cache_dir: std::env::temp_dir().join("spanmorph-pack-fixture-cache"),
    };
    write_fmu(&src, &dir.join("dist"), version).unwrap().path
}

fn entries(path: &Path) -> (BTreeSet<String>, zip::ZipArchive<std::fs::File>) {
    let z = zip::ZipArchive::new(std::fs::File::open(path).unwrap()).unwrap();
    let names = z.file_names().map(str::to_owned).collect();
    (names, z)
}

fn read(z: &mut zip::ZipArchive<std::fs::File>, name: &str) -> Vec<u8> {
    let mut f = z.by_name(name).unwrap();
    let mut b = Vec::new();
    f.read_to_end(&mut b).unwrap();
    b
}

#[test]
fn fmu_layout_and_contents() {
    let dir = scratch("fmu");
    let path = pack_demo(&dir);
    assert_eq!(path, dir.join("dist/Demo.fmu"));
    let (names, mut z) = entries(&path);
    let expected: BTreeSet<String> = [
        "modelDescription.xml",
        "binaries/linux64/Demo.so",
        "resources/tables/table.csv",
        "documentation/index.html",
        "documentation/licenses/license.txt",
        "documentation/licenses/THIRD-PARTY-NOTICES.md",
    ]
    .into_iter()
    .map(str::to_owned)
    .collect();
    assert_eq!(names, expected);
    assert_eq!(read(&mut z, "binaries/linux64/Demo.so"), fake_so());
    assert_eq!(read(&mut z, "resources/tables/table.csv"), b"x,y\n0,1\n");
    let licence = read(&mut z, "documentation/licenses/license.txt");
    assert!(licence.starts_with(b"MIT License"));

    let xml = String::from_utf8(read(&mut z, "modelDescription.xml")).unwrap();
    let doc = roxmltree::Document::parse(&xml).unwrap();
    let md = demo();
    assert_eq!(doc.root_element().attribute("guid"), Some(md.guid.as_str()));
    assert_eq!(
        doc.root_element().attribute("description"),
        Some("Demo gain <with> & characters to escape")
    );
    let out = doc
        .descendants()
        .find(|n| n.has_tag_name("Outputs"))
        .unwrap()
        .first_element_child()
        .unwrap();
    // y is variable 4 and depends directly on u, variable 3.
    assert_eq!(out.attribute("index"), Some("4"));
    assert_eq!(out.attribute("dependencies"), Some("3"));

    let html = String::from_utf8(read(&mut z, "documentation/index.html")).unwrap();
    let page = roxmltree::Document::parse(&html).unwrap();
    let cells: Vec<&str> = page
        .descendants()
        .filter(|n| n.has_tag_name("td"))
        .filter_map(|n| n.text())
        .collect();
    for v in &md.variables {
        assert!(
            cells.contains(&v.name.as_str()),
            "{} missing from the table",
            v.name
        );
        assert!(cells.contains(&v.description.as_str()));
    }
    assert!(cells.contains(&"ft"), "display unit column");
    assert!(
        page.descendants().any(|n| n.has_tag_name("em")),
        "fragment kept"
    );
}

#[test]
fn fmi3_archive_beside_the_fmi2_one() {
    let dir = scratch("fmu3");
    let path = pack_demo_as(&dir, FmiVersion::V3);
    assert_eq!(path, dir.join("dist/fmi3/Demo.fmu"));
    let (names, mut z) = entries(&path);
    assert!(names.contains("binaries/x86_64-linux/Demo.so"), "{names:?}");
    assert!(!names.iter().any(|n| n.starts_with("binaries/linux64")));
    assert_eq!(read(&mut z, "binaries/x86_64-linux/Demo.so"), fake_so());
    let xml = String::from_utf8(read(&mut z, "modelDescription.xml")).unwrap();
    let doc = roxmltree::Document::parse(&xml).unwrap();
    let root = doc.root_element();
    let md = demo();
    assert_eq!(root.attribute("fmiVersion"), Some("3.0"));
    assert_eq!(root.attribute("instantiationToken"), Some(md.guid.as_str()));
    // FMI 3.0 (section 2.4.7): exactly one independent variable.
    let independent: Vec<_> = doc
        .descendants()
        .filter(|n| n.attribute("causality") == Some("independent"))
        .collect();
    assert_eq!(independent.len(), 1);
    assert_eq!(independent[0].attribute("name"), Some("time"));
    assert_eq!(independent[0].attribute("valueReference"), Some("0"));
    // ModelStructure by value reference: y (vr 4) depends directly on u (vr 3).
    let y = md.variable("y").unwrap();
    let u = md.variable("u").unwrap();
    let out = doc
        .descendants()
        .find(|n| n.has_tag_name("Output"))
        .unwrap();
    assert_eq!(
        out.attribute("valueReference"),
        Some(y.vr.to_string().as_str())
    );
    assert_eq!(
        out.attribute("dependencies"),
        Some(u.vr.to_string().as_str())
    );
    let html = String::from_utf8(read(&mut z, "documentation/index.html")).unwrap();
    assert!(html.contains("FMI 3.0 Co-Simulation, binaries/x86_64-linux"));
}

#[test]
fn packing_is_reproducible() {
    let (da, db) = (scratch("rep-a"), scratch("rep-b"));
    let a = std::fs::read(pack_demo(&da)).unwrap();
    let b = std::fs::read(pack_demo(&db)).unwrap();
    assert_eq!(a, b);
}

#[test]
fn missing_binary_is_a_clear_error() {
    let dir = scratch("missing");
    let src = FmuSources {
        md: demo(),
        binary: dir.join("libnothing.so"),
        crate_dir: fixtures().join("fmus/demo"),
        cache_dir: std::env::temp_dir().join("spanmorph-pack-fixture-cache"),
    };
    let e = write_fmu(&src, &dir, FmiVersion::V2).unwrap_err();
    assert!(matches!(e, PackError::MissingBinary { .. }));
    assert!(e.to_string().contains("libnothing.so"));
}

#[test]
fn a_binary_without_the_tables_guid_is_refused() {
    let dir = scratch("stale");
    let binary = dir.join("libdemo.so");
    std::fs::write(
        &binary,
        b"\x7fELF built from another table {00000000-0000-8000-8000-000000000000}",
    )
    .unwrap();
    let src = FmuSources {
        md: demo(),
        binary,
        crate_dir: fixtures().join("fmus/demo"),
        cache_dir: std::env::temp_dir().join("spanmorph-pack-fixture-cache"),
    };
    assert!(matches!(
        write_fmu(&src, &dir, FmiVersion::V2),
        Err(PackError::StaleBinary { .. })
    ));
}

const SYSTEM: &str = r#"
connections = ["a.y -> b.u"]
[system]
name = "Chain"
description = "two demos in a chain"
[defaultExperiment]
startTime = 0.0
stopTime = 2.0
stepSize = 0.01
[[components]]
name = "a"
fmu = "Demo"
[[components]]
name = "b"
fmu = "Demo"
[[parameterSets]]
name = "double"
description = "gain 2 on a, mode 3 on b"
values = { "a.gain" = 2, "b.mode" = 3 }
[[parameterSets]]
name = "half"
description = "gain 0.5 on a"
values = { "a.gain" = 0.5 }
"#;

#[test]
fn ssp_layout_references_and_parameter_sets() {
    let dir = scratch("ssp");
    pack_demo(&dir);
    let sys = parse_system(SYSTEM, "chain.toml", &[demo()]).unwrap();
    let summary = write_ssp(&sys, &dir.join("dist"), &dir.join("dist")).unwrap();
    let (names, mut z) = entries(&summary.path);
    assert!(names.contains("SystemStructure.ssd"));
    assert!(names.iter().all(|n| !n.contains('\\')));
    let ssd = String::from_utf8(read(&mut z, "SystemStructure.ssd")).unwrap();
    // Literal prefixes: two masters match the text `ssd:`, not the namespace.
    assert!(ssd.contains("<ssd:SystemStructureDescription") && ssd.contains("xmlns:ssc="));
    let doc = roxmltree::Document::parse(&ssd).unwrap();
    let root = doc.root_element();
    assert_eq!(root.attribute("version"), Some("1.0"));
    let systems: Vec<_> = root.children().filter(|n| n.is_element()).collect();
    assert_eq!(systems[0].tag_name().name(), "System");
    assert_eq!(
        systems
            .iter()
            .filter(|n| n.tag_name().name() == "System")
            .count(),
        1
    );

    let components: Vec<_> = doc
        .descendants()
        .filter(|n| n.tag_name().name() == "Component")
        .collect();
    assert_eq!(components.len(), 2);
    for c in &components {
        assert_eq!(c.attribute("type"), Some("application/x-fmu-sharedlibrary"));
        let source = c.attribute("source").unwrap();
        assert!(names.contains(source), "{source} not in the archive");
        for b in c
            .descendants()
            .filter(|n| n.tag_name().name() == "ParameterBinding")
        {
            let s = b.attribute("source").unwrap();
            assert!(names.contains(s), "{s} not in the archive");
        }
        let connectors: BTreeSet<&str> = c
            .descendants()
            .filter(|n| n.tag_name().name() == "Connector")
            .filter_map(|n| n.attribute("name"))
            .collect();
        // Only connected or parameterised connectors: a has y (connected) and gain; b has u
        // (connected) and mode.
        let want: BTreeSet<&str> = match c.attribute("name") {
            Some("a") => ["gain", "y"].into(),
            _ => ["mode", "u"].into(),
        };
        assert_eq!(connectors, want);
    }
    let integer_connector = doc
        .descendants()
        .find(|n| n.attribute("name") == Some("mode") && n.tag_name().name() == "Connector")
        .unwrap();
    assert_eq!(
        integer_connector
            .first_element_child()
            .unwrap()
            .tag_name()
            .name(),
        "Integer"
    );
    let conn = doc
        .descendants()
        .find(|n| n.tag_name().name() == "Connection")
        .unwrap();
    assert_eq!(
        (
            conn.attribute("startElement"),
            conn.attribute("startConnector"),
            conn.attribute("endElement"),
            conn.attribute("endConnector")
        ),
        (Some("a"), Some("y"), Some("b"), Some("u"))
    );

    // The .ssv of set `double` for component a: one Real gain = 2.
    let ssv = String::from_utf8(read(&mut z, "resources/double.a.ssv")).unwrap();
    let sdoc = roxmltree::Document::parse(&ssv).unwrap();
    assert_eq!(sdoc.root_element().tag_name().name(), "ParameterSet");
    assert_eq!(sdoc.root_element().attribute("name"), Some("double"));
    let p = sdoc
        .descendants()
        .find(|n| n.tag_name().name() == "Parameter")
        .unwrap();
    assert_eq!(p.attribute("name"), Some("gain"));
    let real = p.first_element_child().unwrap();
    assert_eq!(real.tag_name().name(), "Real");
    assert_eq!(real.attribute("value"), Some("2"));
    assert!(names.contains("resources/double.b.ssv"));
    assert!(names.contains("resources/half.a.ssv"));
    assert!(!names.contains("resources/half.b.ssv"));

    // One binding per component: the default SSD binds the first set, the variant `half.ssd`
    // the second (b has no values in it, so no binding); nothing else differs.
    let bindings = |ssd: &str| -> Vec<(String, String)> {
        let doc = roxmltree::Document::parse(ssd).unwrap();
        doc.descendants()
            .filter(|n| n.tag_name().name() == "ParameterBinding")
            .map(|b| {
                let comp = b
                    .ancestors()
                    .find(|a| a.tag_name().name() == "Component")
                    .unwrap();
                let name = comp.attribute("name").unwrap().to_owned();
                (name, b.attribute("source").unwrap().to_owned())
            })
            .collect()
    };
    let pair = |c: &str, s: &str| (c.to_owned(), s.to_owned());
    assert_eq!(
        bindings(&ssd),
        [
            pair("a", "resources/double.a.ssv"),
            pair("b", "resources/double.b.ssv")
        ]
    );
    assert!(names.contains("half.ssd") && !names.contains("double.ssd"));
    let variant = String::from_utf8(read(&mut z, "half.ssd")).unwrap();
    assert_eq!(bindings(&variant), [pair("a", "resources/half.a.ssv")]);
    assert!(variant.contains(r#"description="gain 0.5 on a""#));

    // OMSimulator's annotation: a fixed-step master with the system's step, last in ssd:System.
    let system = root
        .children()
        .find(|n| n.tag_name().name() == "System")
        .unwrap();
    let last = system.children().rev().find(|n| n.is_element()).unwrap();
    assert_eq!(last.tag_name().name(), "Annotations");
    let master = last
        .descendants()
        .find(|n| n.tag_name().name() == "FixedStepMaster")
        .unwrap();
    assert_eq!(master.tag_name().namespace(), Some(pack::ssp::NS_OMS));
    assert_eq!(master.attribute("stepSize"), Some("0.01"));
    let annotation = last.first_element_child().unwrap();
    assert_eq!(annotation.attribute("type"), Some("org.openmodelica"));
    assert_eq!(
        read(&mut z, "resources/Demo.fmu"),
        std::fs::read(dir.join("dist/Demo.fmu")).unwrap()
    );
}

fn system_error(text: &str) -> String {
    match parse_system(text, "bad.toml", &[demo()]) {
        Err(e @ (PackError::System { .. } | PackError::SystemParse { .. })) => e.to_string(),
        other => panic!("expected a system error, got {other:?}"),
    }
}

#[test]
fn invalid_systems_are_refused() {
    let unknown = SYSTEM.replace("a.y -> b.u", "a.z -> b.u");
    assert!(system_error(&unknown).contains("unknown connector"));
    let reversed = SYSTEM.replace("a.y -> b.u", "b.u -> a.y");
    assert!(system_error(&reversed).contains("not an output"));
    let no_component = SYSTEM.replace("a.y -> b.u", "c.y -> b.u");
    assert!(system_error(&no_component).contains("no component `c`"));
    let bad_type = SYSTEM.replace("\"b.mode\" = 3", "\"b.mode\" = 3.5");
    assert!(system_error(&bad_type).contains("Integer"));
    let output_value = SYSTEM.replace("\"b.mode\" = 3", "\"b.y\" = 3.0");
    assert!(system_error(&output_value).contains("not a parameter or input"));
    let no_fmu = SYSTEM.replace(
        "fmu = \"Demo\"\n[[components]]",
        "fmu = \"Nope\"\n[[components]]",
    );
    assert!(system_error(&no_fmu).contains("no FMU `Nope`"));
    let typo = SYSTEM.replace(
        "[[parameterSets]]\nname = \"half\"",
        "[[parameterSet]]\nname = \"half\"",
    );
    system_error(&typo);
}

#[test]
fn span_actuator_demo_system_has_the_two_study_sets() {
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("..");
    let md = ModelDescription::from_path(root.join("modelDescription/SpanActuator.toml")).unwrap();
    let sys =
        pack::system::load_system(&root.join("systems/SpanActuatorDemo.toml"), &[md]).unwrap();
    assert_eq!(sys.name, "SpanActuatorDemo");
    let ft = 0.3048;
    // (set, R0 ft, R1 ft, t0 s, T s) from the task: retract 26.8 -> 22.8 ft over 60 s from 30 s,
    // extend 26.8 -> 31.5 ft over 30 s.
    for (name, r0, r1, t0, dur) in [
        ("retract60", 26.8, 22.8, 30.0, 60.0),
        ("extend30", 26.8, 31.5, 30.0, 30.0),
    ] {
        let set = sys.parameter_sets.iter().find(|s| s.name == name).unwrap();
        let values = &set.values["actuator"];
        let get = |n: &str| match values.iter().find(|(k, _)| k == n).map(|(_, v)| v) {
            Some(Value::Real(x)) => *x,
            other => panic!("{name}: {n} = {other:?}"),
        };
        // 1e-9 m: the table holds the metres to 5-6 decimals, exact for these values.
        assert!((get("profile.initialRadius") - r0 * ft).abs() < 1e-9);
        assert!((get("profile.targetRadius") - r1 * ft).abs() < 1e-9);
        assert_eq!(get("profile.startTime"), t0);
        assert_eq!(get("profile.duration"), dur);
    }
    assert_eq!(
        sys.parameter_sets[0].name, "retract60",
        "libcosim's default is the first set"
    );
}

#[test]
fn the_stamp_fills_version_tool_and_commit_time_but_keeps_a_tables_own() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("..");
    let stamp = pack::stamp::Stamp::for_checkout(&root);
    assert_eq!(stamp.version, env!("CARGO_PKG_VERSION"));
    assert_eq!(stamp.tool, format!("spanmorph pack {}", stamp.version));
    let md = demo();
    let stamped = stamp.apply(&md);
    assert_eq!(
        stamped.model.version.as_deref(),
        md.model.version.as_deref().or(Some(stamp.version.as_str()))
    );
    assert_eq!(stamped.model.generation_date_and_time, stamp.date_and_time);
    let xml = fmi2_md::xml::model_description_xml(&stamped).unwrap();
    let doc = roxmltree::Document::parse(&xml).unwrap();
    let when = doc.root_element().attribute("generationDateAndTime");
    assert_eq!(when, stamp.date_and_time.as_deref());
    if let Some(t) = when {
        // xs:dateTime in UTC: 2026-12-17T04:37:16Z.
        let b = t.as_bytes();
        assert!(
            t.len() == 20 && b[4] == b'-' && b[10] == b'T' && t.ends_with('Z'),
            "{t}"
        );
    }
    // Outside a checkout there is no commit: no date, the rest stamped.
    let elsewhere = pack::stamp::Stamp::for_checkout(Path::new("/"));
    assert_eq!(elsewhere.date_and_time, None);
}
