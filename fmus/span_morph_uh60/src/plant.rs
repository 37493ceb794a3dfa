//! Which main-rotor model the FMU flies. The vehicle library is generic over its rotor
//! (`uh60::vehicle::RotorModel`); the FMU builds one through [`Plant`]. [`Uh60Rotor`] is the
//! shipped one: the library's blade-element [`MainRotor`] seen through the assembly's contract.

use uh60::data::DataError;
use uh60::rotor::{MainRotor, RotorInputs, RotorOutput, RotorState};
use uh60::vehicle::{RotorLayout, RotorModel};

/// A main-rotor model the FMU can build from the project's data.
pub trait Plant: RotorModel + Send + 'static + Sized {
    /// The rotor from the embedded data.
    fn build() -> Result<Self, DataError>;

    /// Flap angles (down, up), rad, beyond which a blade has hit its stop hard and a step is
    /// discarded. Default: the layout's stop angle, both ways, plus a margin.
    fn hard_flap_limits_rad(&self) -> (f64, f64) {
        let s = self.layout().flap_stop_rad + HARD_FLAP_STOP_MARGIN_RAD;
        (-s, s)
    }
}

/// How far a blade may go through its stop before the hit is "hard": the rotor models the stop
/// as a stiff spring (`uh60::rotor::FlapStops`), whose normal contact stays within about a
/// degree; beyond this margin the rigid-blade model is no longer representative.
pub const HARD_FLAP_STOP_MARGIN_RAD: f64 = 2.0 * std::f64::consts::PI / 180.0;

/// The UH-60A blade-element main rotor with the project's variable-span blade.
#[derive(Debug, Clone)]
pub struct Uh60Rotor {
    rotor: MainRotor,
    layout: RotorLayout,
}

impl Uh60Rotor {
    /// The library's rotor.
    #[must_use]
    pub fn main_rotor(&self) -> &MainRotor {
        &self.rotor
    }
}

impl RotorModel for Uh60Rotor {
    fn layout(&self) -> RotorLayout {
        self.layout
    }
    fn evaluate(&self, x: &RotorState, u: &RotorInputs) -> RotorOutput {
        self.rotor.evaluate(x, u)
    }
    fn polar_inertia_kg_m2(&self, radius_m: f64) -> f64 {
        self.rotor.polar_inertia_kg_m2(radius_m)
    }
    fn blade_mass_kg(&self, radius_m: f64) -> f64 {
        self.rotor.blade_properties(radius_m).mass_kg
    }
}

impl Plant for Uh60Rotor {
    fn build() -> Result<Self, DataError> {
        let rotor = MainRotor::uh60a()?;
        let g = rotor.geometry();
        let (radius_min_m, radius_max_m) = rotor.radius_range_m();
        let stops = rotor.config().flap_stops;
        let layout = RotorLayout {
            hub_fs_in: g.hub_fs_in,
            hub_bl_in: g.hub_bl_in,
            hub_wl_in: g.hub_wl_in,
            omega_nominal_rad_per_s: g.omega_nominal_rad_per_s,
            baseline_radius_m: g.baseline_radius_m,
            radius_min_m,
            radius_max_m,
            number_of_blades: g.number_of_blades,
            // The assembly's flag is symmetric; the larger (up) stop is the one it can flag.
            flap_stop_rad: stops.up_rad,
        };
        Ok(Self { rotor, layout })
    }

    fn hard_flap_limits_rad(&self) -> (f64, f64) {
        let s = self.rotor.config().flap_stops;
        (
            s.down_rad - HARD_FLAP_STOP_MARGIN_RAD,
            s.up_rad + HARD_FLAP_STOP_MARGIN_RAD,
        )
    }
}
