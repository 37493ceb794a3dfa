//! The rules of FMI 2.0 section 2.2 (and the project's conventions) applied to a parsed table.
//! Every problem is collected, so one build shows all of them.

use crate::error::ValidationError as E;
use crate::model::{
    Causality, Initial, ModelDescription, ModelInfo, ScalarVariable, Unit, Value, VarType,
    Variability,
};
use crate::naming::{const_ident, is_c_identifier, is_structured_name};
use crate::schema::{RawFile, RawVariable};
use std::collections::{HashMap, HashSet};

pub(crate) fn validate(raw: RawFile, guid: String) -> Result<ModelDescription, Vec<E>> {
    let mut errors = Vec::new();
    let m = raw.model;
    if !is_c_identifier(&m.model_identifier) {
        errors.push(E::BadModelIdentifier(m.model_identifier.clone()));
    }
    let mut seen = HashSet::new();
    for c in &m.log_categories {
        if !seen.insert(c.name.as_str()) {
            errors.push(E::DuplicateLogCategory(c.name.clone()));
        }
    }
    if let Some(x) = &raw.default_experiment {
        check_experiment(x, &mut errors);
    }
    check_units(&raw.units, &mut errors);
    if raw.variables.is_empty() {
        errors.push(E::NoVariables);
    }

    let variables: Vec<ScalarVariable> = raw
        .variables
        .into_iter()
        .filter_map(|v| check_variable(v, &raw.units, &mut errors))
        .collect();
    check_uniqueness(&variables, &mut errors);
    check_dependencies(&variables, &mut errors);

    if !errors.is_empty() {
        return Err(errors);
    }
    Ok(ModelDescription {
        model: ModelInfo {
            model_name: m.model_name,
            model_identifier: m.model_identifier,
            crate_name: m.crate_name,
            description: m.description,
            author: m.author,
            version: m.version,
            generation_tool: m.generation_tool,
            generation_date_and_time: None,
            can_handle_variable_communication_step_size: m
                .can_handle_variable_communication_step_size,
            can_get_and_set_fmu_state: m.can_get_and_set_fmu_state,
            can_serialize_fmu_state: m.can_serialize_fmu_state,
            log_categories: m.log_categories,
        },
        default_experiment: raw.default_experiment,
        units: raw.units,
        variables,
        guid,
    })
}

fn check_experiment(x: &crate::model::DefaultExperiment, errors: &mut Vec<E>) {
    let all = [x.start_time, x.stop_time, x.tolerance, x.step_size];
    if all.iter().flatten().any(|v| !v.is_finite()) {
        errors.push(E::BadExperiment("values must be finite".into()));
    }
    if let (Some(a), Some(b)) = (x.start_time, x.stop_time) {
        if b < a {
            errors.push(E::BadExperiment(format!("stopTime {b} < startTime {a}")));
        }
    }
    if x.step_size.is_some_and(|h| h <= 0.0) {
        errors.push(E::BadExperiment("stepSize must be positive".into()));
    }
    if x.tolerance.is_some_and(|t| t <= 0.0) {
        errors.push(E::BadExperiment("tolerance must be positive".into()));
    }
}

fn check_units(units: &[Unit], errors: &mut Vec<E>) {
    let mut names = HashSet::new();
    for u in units {
        if !names.insert(u.name.as_str()) {
            errors.push(E::DuplicateUnit(u.name.clone()));
        }
        let mut display = HashSet::new();
        for d in &u.display_units {
            if !display.insert(d.name.as_str()) {
                errors.push(E::DuplicateDisplayUnit {
                    unit: u.name.clone(),
                    display_unit: d.name.clone(),
                });
            }
            if !d.factor.is_finite() || d.factor == 0.0 || !d.offset.is_finite() {
                errors.push(E::BadDisplayFactor {
                    unit: u.name.clone(),
                    display_unit: d.name.clone(),
                });
            }
        }
    }
}

/// FMI 2.0 table of legal causality/variability combinations (section 2.2.7).
fn legal_combination(c: Causality, v: Variability) -> bool {
    use Causality as C;
    use Variability as V;
    match v {
        V::Constant => matches!(c, C::Output | C::Local),
        V::Fixed | V::Tunable => matches!(c, C::Parameter | C::CalculatedParameter | C::Local),
        V::Discrete => matches!(c, C::Input | C::Output | C::Local),
        V::Continuous => matches!(c, C::Input | C::Output | C::Local | C::Independent),
    }
}

/// FMI 2.0 table of allowed `initial` values and the default, per combination (section 2.2.7).
/// `None` means the attribute must be absent (inputs, independent).
fn initial_rule(c: Causality, v: Variability) -> Option<(&'static [Initial], Initial)> {
    use Causality as C;
    use Initial as I;
    use Variability as V;
    match (c, v) {
        (_, V::Constant) => Some((&[I::Exact], I::Exact)),
        (C::Parameter, _) => Some((&[I::Exact], I::Exact)),
        (C::CalculatedParameter, _) | (C::Local, V::Fixed | V::Tunable) => {
            Some((&[I::Approx, I::Calculated], I::Calculated))
        }
        (C::Output | C::Local, _) => Some((&[I::Exact, I::Approx, I::Calculated], I::Calculated)),
        (C::Input | C::Independent, _) => None,
    }
}

fn check_variable(raw: RawVariable, units: &[Unit], errors: &mut Vec<E>) -> Option<ScalarVariable> {
    let n0 = errors.len();
    let name = raw.name.clone();
    let variability = raw.variability.unwrap_or(Variability::Continuous);
    if !is_structured_name(&name) {
        errors.push(E::BadName(name.clone()));
    }
    if raw.description.trim().is_empty() {
        errors.push(E::EmptyDescription { name: name.clone() });
    }
    if raw.causality == Causality::Independent {
        errors.push(E::IndependentUnsupported { name: name.clone() });
    }
    if !legal_combination(raw.causality, variability) {
        errors.push(E::IllegalCombination {
            name: name.clone(),
            causality: raw.causality.as_str(),
            variability: variability.as_str(),
        });
    }
    if variability == Variability::Continuous && raw.ty != VarType::Real {
        errors.push(E::ContinuousNotReal { name: name.clone() });
    }
    let initial = match (initial_rule(raw.causality, variability), raw.initial) {
        (Some((allowed, _)), Some(i)) if !allowed.contains(&i) => {
            errors.push(illegal_initial(&name, i, raw.causality, variability));
            None
        }
        (None, Some(i)) => {
            errors.push(illegal_initial(&name, i, raw.causality, variability));
            None
        }
        (Some(_), Some(i)) => Some(i),
        (Some((_, default)), None) => Some(default),
        (None, None) => None,
    };

    // Start is required for inputs, parameters and exact/approx; forbidden on calculated.
    let needs_start = match raw.causality {
        Causality::Input => true,
        Causality::Independent => false,
        _ => matches!(initial, Some(Initial::Exact | Initial::Approx)),
    };
    let forbids_start = raw.causality == Causality::Independent
        || (raw.causality != Causality::Input && initial == Some(Initial::Calculated));
    let has_start = raw.start.is_some();
    let start = typed(&name, "start", raw.start, raw.ty, errors);
    if needs_start && !has_start {
        errors.push(E::MissingStart { name: name.clone() });
    }
    if forbids_start && has_start {
        errors.push(E::UnexpectedStart { name: name.clone() });
    }

    let numeric = matches!(raw.ty, VarType::Real | VarType::Integer);
    let min = typed(&name, "min", raw.min, raw.ty, errors);
    let max = typed(&name, "max", raw.max, raw.ty, errors);
    if !numeric && (min.is_some() || max.is_some()) {
        errors.push(E::AttributeNotApplicable {
            name: name.clone(),
            field: "min/max",
        });
    }
    check_range(&name, start.as_ref(), min.as_ref(), max.as_ref(), errors);

    if raw.ty != VarType::Real && (raw.unit.is_some() || raw.display_unit.is_some()) {
        errors.push(E::AttributeNotApplicable {
            name: name.clone(),
            field: "unit/displayUnit",
        });
    }
    match (&raw.unit, &raw.display_unit) {
        (None, Some(_)) => errors.push(E::DisplayUnitWithoutUnit { name: name.clone() }),
        (Some(u), d) => match units.iter().find(|x| &x.name == u) {
            None => errors.push(E::UnknownUnit {
                name: name.clone(),
                unit: u.clone(),
            }),
            Some(unit) => {
                if let Some(d) = d {
                    if !unit.display_units.iter().any(|x| &x.name == d) {
                        errors.push(E::UnknownDisplayUnit {
                            name: name.clone(),
                            unit: u.clone(),
                            display_unit: d.clone(),
                        });
                    }
                }
            }
        },
        (None, None) => {}
    }
    if raw.dependencies.is_some() && raw.causality != Causality::Output {
        errors.push(E::DependenciesOnNonOutput { name: name.clone() });
    }
    if let Some(f) = &raw.field {
        if !crate::naming::is_field_path(f) {
            errors.push(E::BadField {
                name: name.clone(),
                field: f.clone(),
            });
        } else if raw.ty == VarType::String {
            errors.push(E::FieldOnString { name: name.clone() });
        }
    }

    (errors.len() == n0).then_some(ScalarVariable {
        name,
        vr: raw.vr,
        ty: raw.ty,
        causality: raw.causality,
        variability,
        initial,
        start,
        unit: raw.unit,
        display_unit: raw.display_unit,
        min,
        max,
        description: raw.description,
        dependencies: raw.dependencies,
        field: raw.field,
    })
}

fn illegal_initial(name: &str, i: Initial, c: Causality, v: Variability) -> E {
    E::IllegalInitial {
        name: name.to_owned(),
        initial: i.as_str(),
        causality: c.as_str(),
        variability: v.as_str(),
    }
}

/// Converts a TOML value to the variable's type (an integer is accepted for a Real).
fn typed(
    name: &str,
    field: &'static str,
    value: Option<toml::Value>,
    ty: VarType,
    errors: &mut Vec<E>,
) -> Option<Value> {
    let value = value?;
    let converted = match (ty, &value) {
        (VarType::Real, toml::Value::Float(x)) => Some(Value::Real(*x)),
        #[allow(clippy::cast_precision_loss)] // TOML integers written for reals are small
        (VarType::Real, toml::Value::Integer(i)) => Some(Value::Real(*i as f64)),
        (VarType::Integer, toml::Value::Integer(i)) => i32::try_from(*i).ok().map(Value::Integer),
        (VarType::Boolean, toml::Value::Boolean(b)) => Some(Value::Boolean(*b)),
        (VarType::String, toml::Value::String(s)) => Some(Value::String(s.clone())),
        _ => None,
    };
    match converted {
        Some(Value::Real(x)) if !x.is_finite() => {
            errors.push(E::NonFinite {
                name: name.to_owned(),
                field,
            });
            None
        }
        Some(v) => Some(v),
        None => {
            errors.push(E::WrongValueType {
                name: name.to_owned(),
                field,
                ty: ty.as_str(),
            });
            None
        }
    }
}

fn as_f64(v: &Value) -> Option<f64> {
    match v {
        Value::Real(x) => Some(*x),
        Value::Integer(i) => Some(f64::from(*i)),
        _ => None,
    }
}

fn check_range(
    name: &str,
    start: Option<&Value>,
    min: Option<&Value>,
    max: Option<&Value>,
    errors: &mut Vec<E>,
) {
    let (s, lo, hi) = (
        start.and_then(as_f64),
        min.and_then(as_f64),
        max.and_then(as_f64),
    );
    if let (Some(lo), Some(hi)) = (lo, hi) {
        if lo > hi {
            errors.push(E::MinAboveMax {
                name: name.to_owned(),
                min: lo.to_string(),
                max: hi.to_string(),
            });
            return;
        }
    }
    if let Some(s) = s {
        if lo.is_some_and(|lo| s < lo) || hi.is_some_and(|hi| s > hi) {
            errors.push(E::StartOutOfRange {
                name: name.to_owned(),
                start: s.to_string(),
                min: lo.map_or("-inf".into(), |x| x.to_string()),
                max: hi.map_or("inf".into(), |x| x.to_string()),
            });
        }
    }
}

fn check_uniqueness(vars: &[ScalarVariable], errors: &mut Vec<E>) {
    let mut names = HashSet::new();
    // Unique across base types, as FMI 3.0 requires (the same table writes both versions).
    let mut vrs: HashMap<u32, &str> = HashMap::new();
    let mut idents: HashMap<String, &str> = HashMap::new();
    for v in vars {
        if !names.insert(v.name.as_str()) {
            errors.push(E::DuplicateName(v.name.clone()));
            continue;
        }
        if v.vr == crate::TIME_VALUE_REFERENCE {
            errors.push(E::ReservedValueReference {
                name: v.name.clone(),
                vr: v.vr,
            });
        }
        if let Some(first) = vrs.insert(v.vr, &v.name) {
            errors.push(E::DuplicateValueReference {
                ty: v.ty.as_str(),
                vr: v.vr,
                first: first.to_owned(),
                second: v.name.clone(),
            });
        }
        let ident = const_ident(&v.name);
        if let Some(a) = idents.insert(ident.clone(), &v.name) {
            errors.push(E::IdentifierCollision {
                a: a.to_owned(),
                b: v.name.clone(),
                ident,
            });
        }
    }
}

fn check_dependencies(vars: &[ScalarVariable], errors: &mut Vec<E>) {
    for v in vars {
        for d in v.dependencies.iter().flatten() {
            let ok = vars
                .iter()
                .any(|x| &x.name == d && x.causality == Causality::Input);
            if !ok {
                errors.push(E::BadDependency {
                    name: v.name.clone(),
                    dependency: d.clone(),
                });
            }
        }
    }
}
