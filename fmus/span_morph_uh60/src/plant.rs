//! Which main-rotor model the FMU flies: the vehicle library is generic over its rotor
//! (`uh60::vehicle::RotorModel`); the FMU builds one through [`Plant`].

use uh60::data::DataError;
use uh60::vehicle::RotorModel;

/// A main-rotor model the FMU can build from the project's data.
pub trait Plant: RotorModel + Send + 'static + Sized {
    /// The rotor from the embedded data.
    fn build() -> Result<Self, DataError>;
}
