//! Linear time-invariant state-space models shared by the vehicle (which produces them by
//! linearisation) and the controller (which inverts them); nothing here knows about helicopters
//! except the mode-naming heuristic, which works on state names only.
//!
//! ```text
//! dx/dt = A x + sum_g B_g u_g
//!     y = C x + sum_g D_g u_g
//! ```
//! Every input group `g` (for example the pilot controls and the rotor radius) has its own B and D.
//! All quantities are perturbations about the [`OperatingPoint`] stored with the model.

mod eigen;
mod error;
mod matrix_serde;
mod model;
mod modes;
mod reduce;

pub use eigen::{eigen_analysis, Mode};
pub use error::LtiError;
pub use model::{InputGroup, LinearModel, OperatingPoint, Signal, FORMAT_VERSION};
pub use modes::{name_mode, ModeNaming, StateRole};
pub use nalgebra::{DMatrix, DVector};
