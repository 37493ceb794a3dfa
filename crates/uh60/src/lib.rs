//! Nonlinear flight dynamics of a span-morphing UH-60A Black Hawk, GenHel class.
//!
//! Plain Rust, no FMI: the FMU crates and the command line are thin layers over this library.
//! SI units inside (m, s, kg, N, rad); data files are in the sources' US customary units and are
//! converted once at load time (see [`units`]).

pub mod data;
pub mod loads;
pub mod units;

// Main rotor stack.
pub mod airfoil;
pub mod morphing;
pub mod rotor;

// Airframe, propulsion, controls and their assembly.
pub mod atmosphere;
pub mod empennage;
pub mod engine;
pub mod fuselage;
pub mod genhel_sticks;
pub mod interference;
pub mod mass;
pub mod mixer;
pub mod rigid_body;
pub mod state;
pub mod tail_rotor;
pub mod vehicle;

// Trim, linearisation and multi-blade coordinates.
pub mod linearize;
pub mod mbc;
pub mod trim;
pub mod validation;

// Test doubles for this crate's and the FMU crates' tests.
#[cfg(feature = "test-support")]
pub mod test_support;

pub use controls::{Stick, Sticks};
pub use loads::{Loads, Vec3};
