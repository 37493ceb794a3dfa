//! The vehicle model the command line trims: the uh60 vehicle assembly in a chosen configuration.

use uh60::trim::model::FlightModel;

use crate::{CliError, Config};

/// Builds the flight model for `config`.
pub fn build(config: Config) -> Result<Box<dyn FlightModel>, CliError> {
    Err(CliError::Model(format!(
        "the vehicle assembly is not part of this build yet (configuration {config:?})"
    )))
}
