//! The vehicle model the command line trims: the uh60 vehicle assembly in a chosen configuration.

use uh60::trim::model::FlightModel;
use uh60::vehicle::{Vehicle, VehicleConfig};

use crate::{CliError, Config};

/// Builds the flight model for `config`.
pub fn build(config: Config) -> Result<Box<dyn FlightModel>, CliError> {
    let cfg = match config {
        Config::Study => VehicleConfig::study(),
        Config::Genhel16400 => VehicleConfig::genhel_16400(),
    };
    let vehicle = Vehicle::new(&cfg).map_err(|e| CliError::Model(e.to_string()))?;
    Ok(Box::new(vehicle))
}
