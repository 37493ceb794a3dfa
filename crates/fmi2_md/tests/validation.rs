//! One test per validation rule: a minimal valid table, changed in one place.

use fmi2_md::{Initial, MdError, ModelDescription, ValidationError as E};

const HEADER: &str = r#"
[model]
modelName = "Demo"
modelIdentifier = "Demo"
crate = "demo"
description = "A demo model"
logCategories = [ { name = "logAll", description = "everything" } ]

[defaultExperiment]
startTime = 0.0
stopTime = 1.0

[[units]]
name = "m"
baseUnit = { m = 1 }
displayUnits = [ { name = "ft", factor = 3.280839895013123 } ]
"#;

const PARAM: &str = r#"
[[variables]]
name = "p.length"
vr = 1
type = "Real"
causality = "parameter"
variability = "fixed"
start = 1.0
unit = "m"
displayUnit = "ft"
min = 0.0
max = 2.0
description = "a length"
"#;

const OUTPUT: &str = r#"
[[variables]]
name = "y.length"
vr = 2
type = "Real"
causality = "output"
unit = "m"
description = "an output"
"#;

const INPUT: &str = r#"
[[variables]]
name = "u"
vr = 3
type = "Real"
causality = "input"
start = 0.0
description = "an input"
"#;

/// [`INPUT`] with `line` after its causality.
fn input_with(line: &str) -> String {
    INPUT.replace(
        "causality = \"input\"",
        &format!("causality = \"input\"\n{line}"),
    )
}

fn parse(text: &str) -> Result<ModelDescription, MdError> {
    ModelDescription::from_toml_str(text, "test.toml")
}

fn errors(text: &str) -> Vec<E> {
    match parse(text) {
        Err(MdError::Invalid { errors, .. }) => errors,
        other => panic!("expected validation errors, got {other:?}"),
    }
}

/// Asserts that the table `$text` is refused, one of its errors matching `$pattern`.
macro_rules! assert_refused {
    ($text:expr, $($pattern:tt)+) => {{
        let errors = errors(&$text);
        assert!(errors.iter().any(|e| matches!(e, $($pattern)+)), "{errors:?}");
    }};
}

fn with(vars: &[&str]) -> String {
    let mut s = HEADER.to_owned();
    for v in vars {
        s.push_str(v);
    }
    s
}

#[test]
fn the_minimal_table_is_valid() {
    let md = parse(&with(&[PARAM, OUTPUT])).unwrap();
    assert_eq!(md.variables.len(), 2);
    // Defaults from the FMI 2.0 table: an output without variability is continuous and
    // calculated; a parameter is exact.
    assert_eq!(md.variables[1].initial, Some(Initial::Calculated));
    assert_eq!(md.variables[0].initial, Some(Initial::Exact));
}

#[test]
fn duplicate_value_reference_across_types() {
    let dup = OUTPUT.replace("vr = 2", "vr = 1");
    assert_refused!(
        with(&[PARAM, &dup]),
        E::DuplicateValueReference { vr: 1, .. }
    );
    // The same number on another base type is refused too: FMI 3.0 needs value references
    // unique across types, and the table writes both versions.
    let int = r#"
[[variables]]
name = "n"
vr = 1
type = "Integer"
causality = "parameter"
variability = "fixed"
start = 3
description = "a count"
"#;
    assert_refused!(
        with(&[PARAM, int]),
        E::DuplicateValueReference {
            vr: 1,
            ty: "Integer",
            ..
        }
    );
    parse(&with(&[PARAM, &int.replace("vr = 1", "vr = 7")])).unwrap();
}

#[test]
fn value_reference_zero_is_reserved_for_time() {
    let zero = OUTPUT.replace("vr = 2", "vr = 0");
    assert_refused!(
        with(&[PARAM, &zero]),
        E::ReservedValueReference { vr: 0, .. }
    );
}

#[test]
fn duplicate_names() {
    let dup = OUTPUT.replace("y.length", "p.length");
    assert!(errors(&with(&[PARAM, &dup])).contains(&E::DuplicateName("p.length".into())));
}

#[test]
fn names_that_collide_as_rust_constants() {
    let other = OUTPUT.replace("y.length", "p_length");
    assert_refused!(with(&[PARAM, &other]), E::IdentifierCollision { .. });
}

#[test]
fn bad_names() {
    let bad = OUTPUT.replace("y.length", "y length");
    assert!(errors(&with(&[&bad])).contains(&E::BadName("y length".into())));
    let bad_id =
        with(&[OUTPUT]).replace("modelIdentifier = \"Demo\"", "modelIdentifier = \"De-mo\"");
    assert!(errors(&bad_id).contains(&E::BadModelIdentifier("De-mo".into())));
}

#[test]
fn illegal_causality_variability() {
    // FMI 2.0 2.2.7: a parameter cannot be continuous, an input cannot be fixed.
    let p = PARAM.replace("variability = \"fixed\"", "variability = \"continuous\"");
    assert_refused!(
        with(&[&p]),
        E::IllegalCombination {
            causality: "parameter",
            variability: "continuous",
            ..
        }
    );
    let input = input_with("variability = \"fixed\"");
    assert_refused!(
        with(&[&input]),
        E::IllegalCombination {
            causality: "input",
            ..
        }
    );
}

#[test]
fn continuous_only_for_real() {
    let b = r#"
[[variables]]
name = "flag"
vr = 1
type = "Boolean"
causality = "output"
description = "a flag"
"#;
    assert!(errors(&with(&[b])).contains(&E::ContinuousNotReal {
        name: "flag".into()
    }));
}

#[test]
fn illegal_initial() {
    // A parameter is exact only; an input has no initial attribute at all.
    let p = PARAM.replace(
        "variability = \"fixed\"",
        "variability = \"fixed\"\ninitial = \"calculated\"",
    );
    assert_refused!(
        with(&[&p]),
        E::IllegalInitial {
            initial: "calculated",
            ..
        }
    );
    let input = input_with("initial = \"exact\"");
    assert_refused!(
        with(&[&input]),
        E::IllegalInitial {
            causality: "input",
            ..
        }
    );
}

#[test]
fn start_required_and_forbidden() {
    let p = PARAM.replace("start = 1.0\n", "");
    assert!(errors(&with(&[&p])).contains(&E::MissingStart {
        name: "p.length".into()
    }));
    let input = INPUT.replace("start = 0.0\n", "");
    assert!(errors(&with(&[&input])).contains(&E::MissingStart { name: "u".into() }));
    let approx = OUTPUT.replace(
        "causality = \"output\"",
        "causality = \"output\"\ninitial = \"approx\"",
    );
    assert!(errors(&with(&[&approx])).contains(&E::MissingStart {
        name: "y.length".into()
    }));
    let calc = OUTPUT.replace("unit = \"m\"", "unit = \"m\"\nstart = 1.0");
    assert!(errors(&with(&[&calc])).contains(&E::UnexpectedStart {
        name: "y.length".into()
    }));
}

#[test]
fn units_must_exist_and_display_units_belong_to_them() {
    let p = PARAM.replace("unit = \"m\"", "unit = \"kg\"");
    assert!(errors(&with(&[&p])).contains(&E::UnknownUnit {
        name: "p.length".into(),
        unit: "kg".into()
    }));
    let p = PARAM.replace("displayUnit = \"ft\"", "displayUnit = \"deg\"");
    assert_refused!(with(&[&p]), E::UnknownDisplayUnit { .. });
    let p = PARAM.replace("unit = \"m\"\n", "");
    assert!(errors(&with(&[&p])).contains(&E::DisplayUnitWithoutUnit {
        name: "p.length".into()
    }));
    let dup_unit = with(&[PARAM]).replacen("[[units]]", "[[units]]\nname = \"m\"\n[[units]]", 1);
    assert!(errors(&dup_unit).contains(&E::DuplicateUnit("m".into())));
}

#[test]
fn start_within_min_max() {
    let p = PARAM.replace("start = 1.0", "start = 3.0");
    assert_refused!(with(&[&p]), E::StartOutOfRange { .. });
    let p = PARAM
        .replace("min = 0.0", "min = 5.0")
        .replace("start = 1.0", "start = 5.0");
    assert_refused!(with(&[&p]), E::MinAboveMax { .. });
    // On the bounds is inside.
    let p = PARAM.replace("start = 1.0", "start = 2.0");
    parse(&with(&[&p])).unwrap();
}

#[test]
fn typed_values() {
    let p = PARAM.replace("start = 1.0", "start = true");
    assert_refused!(with(&[&p]), E::WrongValueType { field: "start", .. });
    let p = PARAM.replace("start = 1.0", "start = nan");
    assert_refused!(with(&[&p]), E::NonFinite { field: "start", .. });
    // An integer written for a Real is accepted.
    let p = PARAM.replace("start = 1.0", "start = 1");
    parse(&with(&[&p])).unwrap();
}

#[test]
fn descriptions_and_dependencies() {
    let p = PARAM.replace("description = \"a length\"", "description = \" \"");
    assert!(errors(&with(&[&p])).contains(&E::EmptyDescription {
        name: "p.length".into()
    }));
    let o = OUTPUT.replace(
        "unit = \"m\"",
        "unit = \"m\"\ndependencies = [\"p.length\"]",
    );
    assert_refused!(with(&[PARAM, &o]), E::BadDependency { .. });
    let p = PARAM.replace("max = 2.0", "max = 2.0\ndependencies = []");
    assert!(errors(&with(&[&p])).contains(&E::DependenciesOnNonOutput {
        name: "p.length".into()
    }));
}

#[test]
fn unknown_keys_and_bad_experiment() {
    let typo = PARAM.replace("displayUnit", "displayunit");
    assert!(matches!(parse(&with(&[&typo])), Err(MdError::Parse { .. })));
    let bad = with(&[PARAM]).replace("stopTime = 1.0", "stopTime = -1.0");
    assert_refused!(bad, E::BadExperiment(_));
    assert!(errors(HEADER).contains(&E::NoVariables));
}

#[test]
fn independent_is_refused() {
    let t = r#"
[[variables]]
name = "time"
vr = 9
type = "Real"
causality = "independent"
description = "time"
"#;
    assert!(errors(&with(&[t])).contains(&E::IndependentUnsupported {
        name: "time".into()
    }));
}

#[test]
fn every_problem_is_reported_at_once() {
    let p = PARAM
        .replace("start = 1.0", "start = 3.0")
        .replace("unit = \"m\"", "unit = \"kg\"");
    let e = errors(&with(&[&p]));
    assert!(e.len() >= 2, "{e:?}");
    let msg = parse(&with(&[&p])).unwrap_err().to_string();
    assert!(msg.contains("test.toml") && msg.contains("kg"), "{msg}");
}

#[test]
fn guid_follows_the_bytes() {
    let a = parse(&with(&[PARAM, OUTPUT])).unwrap();
    let b = parse(&with(&[PARAM, OUTPUT])).unwrap();
    assert_eq!(a.guid, b.guid);
    let changed = parse(&with(&[PARAM, &OUTPUT.replace("vr = 2", "vr = 7")])).unwrap();
    assert_ne!(a.guid, changed.guid);
    assert!(a.guid.starts_with('{') && a.guid.ends_with('}') && a.guid.len() == 38);
}
