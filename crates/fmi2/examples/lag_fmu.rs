//! A complete FMU binary built on the layer (a first-order lag), used by the export test.
#[path = "../tests/common/model.rs"]
#[allow(dead_code)]
mod model;

fmi2::export_fmu!(model::Lag);
