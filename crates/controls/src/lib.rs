//! The named control axes and the pilot's sticks, declared once for the vehicle, its trim and
//! the controller: an [`Axes`] value per controlled axis (roll, pitch, heave, yaw) and a
//! [`Sticks`] value per pilot control (lateral, longitudinal, collective, pedal, throttle), in
//! place of positional arrays whose order each crate would otherwise restate.

mod axes;
mod sticks;

pub use axes::{Axes, Axis};
pub use sticks::{Stick, Sticks};
