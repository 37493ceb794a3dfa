//! Where each variable lives is declared in the table (`field` in
//! `modelDescription/DynamicInversionFCS.toml`) and generated into `field_accessors!`; this module
//! builds the model at its start values through those places and lists the values the FMU-state
//! image carries.

use crate::{start, start_boolean, start_integer, start_real, DynamicInversionFcs, Settings};
use fmi2::{Causality, VarType};
use std::path::PathBuf;

/// Value references of every Real parameter and input, in table order (the state image order).
pub(crate) fn real_writables() -> impl Iterator<Item = u32> {
    crate::VARIABLES.iter().filter_map(|v| {
        (v.ty == VarType::Real && matches!(v.causality, Causality::Parameter | Causality::Input))
            .then_some(v.vr)
    })
}

impl DynamicInversionFcs {
    /// The model with every variable that names a field at its start value (the gains, options
    /// and inputs the table does not list keep the library's defaults).
    pub(crate) fn at_start_values(resource_dir: Option<PathBuf>) -> Self {
        let mut m = Self {
            settings: Settings {
                gains: fcs::Gains::default(),
                options: fcs::Options::default(),
                heave_compensator: start::HEAVE_COMPENSATOR,
                model_inversion: start::MODEL_INVERSION,
                model_file: start::MODEL_FILE.to_owned(),
            },
            inputs: fcs::Inputs::default(),
            trim_state_given: [false; 9],
            resource_dir,
            running: None,
        };
        for v in crate::VARIABLES {
            match v.ty {
                VarType::Real => {
                    if let (Some(x), Some(p)) = (start_real(v.vr), m.real_field_mut(v.vr)) {
                        *p = x;
                    }
                }
                VarType::Integer => {
                    if let (Some(x), Some(p)) = (start_integer(v.vr), m.integer_field_mut(v.vr)) {
                        *p = x;
                    }
                }
                VarType::Boolean => {
                    if let (Some(x), Some(p)) = (start_boolean(v.vr), m.boolean_field_mut(v.vr)) {
                        *p = x;
                    }
                }
                VarType::String => {}
            }
        }
        m
    }
}
