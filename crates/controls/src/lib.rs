//! The named control axes, the pilot's sticks and the rigid-body state, declared once for the
//! vehicle, its trim and the controller: an [`Axes`] value per controlled axis (roll, pitch,
//! heave, yaw), a [`Sticks`] value per pilot control (lateral, longitudinal, collective, pedal,
//! throttle) and the indices and names of the rigid-body states ([`body`]), in place of
//! positional arrays whose order each crate would otherwise restate.

mod axes;
pub mod body;
mod sticks;

pub use axes::{Axes, Axis};
pub use sticks::{Stick, Sticks};
