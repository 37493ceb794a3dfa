//! The TOML file as written (before validation). Unknown keys are errors, so a typo cannot pass.

use crate::model::{
    Causality, DefaultExperiment, Initial, LogCategory, Unit, VarType, Variability,
};
use serde::Deserialize;

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields, rename_all = "camelCase")]
pub(crate) struct RawFile {
    pub model: RawModel,
    pub default_experiment: Option<DefaultExperiment>,
    #[serde(default)]
    pub units: Vec<Unit>,
    #[serde(default)]
    pub variables: Vec<RawVariable>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields, rename_all = "camelCase")]
pub(crate) struct RawModel {
    pub model_name: String,
    pub model_identifier: String,
    #[serde(rename = "crate")]
    pub crate_name: String,
    pub description: String,
    pub author: Option<String>,
    pub version: Option<String>,
    pub generation_tool: Option<String>,
    #[serde(default)]
    pub can_handle_variable_communication_step_size: bool,
    #[serde(default, rename = "canGetAndSetFMUstate")]
    pub can_get_and_set_fmu_state: bool,
    #[serde(default, rename = "canSerializeFMUstate")]
    pub can_serialize_fmu_state: bool,
    #[serde(default)]
    pub log_categories: Vec<LogCategory>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields, rename_all = "camelCase")]
pub(crate) struct RawVariable {
    pub name: String,
    pub vr: u32,
    #[serde(rename = "type")]
    pub ty: VarType,
    pub causality: Causality,
    /// FMI 2.0 default: continuous.
    pub variability: Option<Variability>,
    pub initial: Option<Initial>,
    pub start: Option<toml::Value>,
    pub unit: Option<String>,
    pub display_unit: Option<String>,
    pub min: Option<toml::Value>,
    pub max: Option<toml::Value>,
    pub description: String,
    pub dependencies: Option<Vec<String>>,
    /// The Rust place the FMU crate keeps the value in, relative to the model (`self`).
    pub field: Option<String>,
}
