//! The vehicle's state vector, declared once: the blocks (rigid body, main rotor, engine), the
//! index and range of every state in the simulation's vector ([`VehicleState::to_vec`]) and in the
//! linear model's ([`linear`]), with the names and units. Everything that indexes a flat state
//! (the RK4, the trim's flat state, the linearisation, the controller's reduced model through
//! [`body`]) takes its indices from here; `docs/structure.md` prints the table and a test keeps
//! it equal to this module.
//!
//! The simulation's vector is `[body | rotor | engine]` with the blades individually (and the
//! rotor azimuth); the linear model's is `[body | flap MBC | flap MBC rates | inflow | engine]`,
//! the blades in multi-blade coordinates at the azimuth of the periodic orbit (`crate::mbc`).
//!
//! [`VehicleState::to_vec`]: crate::vehicle::VehicleState::to_vec

use std::ops::Range;

pub use controls::body;

/// The main-rotor block of the simulation's vector, indices within the block: the azimuth of
/// blade 1, the four flap angles, the four flap rates, the three Pitt-Peters inflow states.
pub mod rotor {
    use std::ops::Range;

    /// Number of blades whose flap angle and rate are states.
    pub const BLADES: usize = 4;
    /// Azimuth psi of blade 1, rad (wrapped to [0, 2 pi) after each RK4 step).
    pub const PSI: usize = 0;
    /// Flap angle beta of each blade about its hinge, rad (positive up).
    pub const BETA: Range<usize> = PSI + 1..PSI + 1 + BLADES;
    /// Flap rate of each blade, rad/s.
    pub const BETA_DOT: Range<usize> = BETA.end..BETA.end + BLADES;
    /// Pitt-Peters inflow lambda0, lambda1s, lambda1c ([`super::inflow`]), normalised by
    /// Omega R_span.
    pub const LAMBDA: Range<usize> = BETA_DOT.end..BETA_DOT.end + super::inflow::LEN;
    /// Number of states of the block.
    pub const LEN: usize = LAMBDA.end;
    /// Names, in block order.
    pub const NAMES: [&str; LEN] = [
        "psi_rotor",
        "beta_1",
        "beta_2",
        "beta_3",
        "beta_4",
        "beta_dot_1",
        "beta_dot_2",
        "beta_dot_3",
        "beta_dot_4",
        "lambda0",
        "lambda1s",
        "lambda1c",
    ];
    /// Units, in block order (the inflow is a ratio).
    pub const UNITS: [&str; LEN] = [
        "rad", "rad", "rad", "rad", "rad", "rad/s", "rad/s", "rad/s", "rad/s", "1", "1", "1",
    ];
}

/// The three Pitt-Peters inflow states (in [`crate::rotor::RotorState::lambda`] and both
/// vectors), normalised by Omega R_span.
pub mod inflow {
    /// Uniform inflow lambda0 (positive down through the disk).
    pub const LAMBDA0: usize = 0;
    /// sin psi_b harmonic lambda1s.
    pub const LAMBDA1S: usize = 1;
    /// cos psi_b harmonic lambda1c.
    pub const LAMBDA1C: usize = 2;
    /// Number of inflow states.
    pub const LEN: usize = 3;
}

/// The engine and drive-train block, indices within the block (and in
/// [`crate::trim::model::FlightState::engine`]).
pub mod engine {
    /// Main-rotor speed Omega, rad/s.
    pub const OMEGA: usize = 0;
    /// Fuel flow chi_f of both engines, kg/s.
    pub const FUEL_FLOW: usize = 1;
    /// Torque Q_e of both engines referred to the main-rotor shaft, N m.
    pub const ENGINE_TORQUE: usize = 2;
    /// Number of states of the block.
    pub const LEN: usize = 3;
    /// Names, in block order.
    pub const NAMES: [&str; LEN] = ["omega", "chi_f", "q_e"];
    /// Units, in block order.
    pub const UNITS: [&str; LEN] = ["rad/s", "kg/s", "N m"];
}

// The simulation's vector: [body | rotor | engine].

/// The rigid-body block ([`body`]).
pub const BODY: Range<usize> = 0..body::LEN;
/// The main-rotor block ([`rotor`]).
pub const ROTOR: Range<usize> = BODY.end..BODY.end + rotor::LEN;
/// The engine block ([`engine`]).
pub const ENGINE: Range<usize> = ROTOR.end..ROTOR.end + engine::LEN;
/// Number of scalar states.
pub const LEN: usize = ENGINE.end;
/// The rotor azimuth (wrapped to [0, 2 pi) after each RK4 step).
pub const PSI_ROTOR: usize = ROTOR.start + rotor::PSI;
/// The blade flap angles.
pub const BETA: Range<usize> = shift(rotor::BETA, ROTOR.start);
/// The blade flap rates.
pub const BETA_DOT: Range<usize> = shift(rotor::BETA_DOT, ROTOR.start);
/// The inflow states.
pub const LAMBDA: Range<usize> = shift(rotor::LAMBDA, ROTOR.start);
/// Names of the simulation's states, in vector order.
pub const NAMES: [&str; LEN] = concat(&[&body::NAMES, &rotor::NAMES, &engine::NAMES]);
/// Units, in vector order (SI).
pub const UNITS: [&str; LEN] = concat(&[&body::UNITS, &rotor::UNITS, &engine::UNITS]);

/// The linear model's vector (`crate::linearize`): the body, the flapping in multi-blade
/// coordinates (beta0, beta1s, beta1c, betad) and their rates, the inflow, the engine.
pub mod linear {
    use super::{body, concat, engine, inflow};
    use std::ops::Range;

    /// Number of flap multi-blade coordinates.
    pub const MBC: usize = 4;
    /// The rigid-body block.
    pub const BODY: Range<usize> = 0..body::LEN;
    /// beta0, beta1s, beta1c, betad, rad.
    pub const FLAP: Range<usize> = BODY.end..BODY.end + MBC;
    /// Their rates, rad/s.
    pub const FLAP_RATE: Range<usize> = FLAP.end..FLAP.end + MBC;
    /// lambda0, lambda1s, lambda1c.
    pub const INFLOW: Range<usize> = FLAP_RATE.end..FLAP_RATE.end + inflow::LEN;
    /// Omega, chi_f, Q_e: the last ones.
    pub const ENGINE: Range<usize> = INFLOW.end..INFLOW.end + engine::LEN;
    /// Number of linear states.
    pub const LEN: usize = ENGINE.end;
    /// Rotor speed Omega.
    pub const OMEGA: usize = ENGINE.start + engine::OMEGA;
    const ROTOR_NAMES: [&str; 11] = [
        "beta0",
        "beta1s",
        "beta1c",
        "betad",
        "beta0_dot",
        "beta1s_dot",
        "beta1c_dot",
        "betad_dot",
        "lambda0",
        "lambda1s",
        "lambda1c",
    ];
    const ROTOR_UNITS: [&str; 11] = [
        "rad", "rad", "rad", "rad", "rad/s", "rad/s", "rad/s", "rad/s", "1", "1", "1",
    ];
    /// Names of the linear states, in vector order.
    pub const NAMES: [&str; LEN] = concat(&[&body::NAMES, &ROTOR_NAMES, &engine::NAMES]);
    /// Units, in vector order.
    pub const UNITS: [&str; LEN] = concat(&[&body::UNITS, &ROTOR_UNITS, &engine::UNITS]);
}

const fn shift(r: Range<usize>, by: usize) -> Range<usize> {
    r.start + by..r.end + by
}

/// The blocks' names end to end; a length that does not add up fails the build.
const fn concat<const N: usize>(blocks: &[&[&'static str]]) -> [&'static str; N] {
    let mut out = [""; N];
    let mut k = 0;
    let mut i = 0;
    while i < blocks.len() {
        let mut j = 0;
        while j < blocks[i].len() {
            out[k] = blocks[i][j];
            k += 1;
            j += 1;
        }
        i += 1;
    }
    assert!(k == N, "the blocks do not fill the vector");
    out
}

/// The two vectors as Markdown tables (index, block, name, unit), as `crates/uh60/docs/structure.md`
/// prints them (a test keeps the document equal to this).
#[must_use]
pub fn markdown_tables() -> String {
    fn table(blocks: &[(&str, Range<usize>)], names: &[&str], units: &[&str]) -> String {
        let mut s = String::from("| index | block | name | unit |\n|---:|---|---|---|\n");
        for (block, range) in blocks {
            for i in range.clone() {
                s.push_str(&format!(
                    "| {i} | {block} | `{}` | {} |\n",
                    names[i], units[i]
                ));
            }
        }
        s
    }
    let simulation = table(
        &[
            ("body", BODY),
            ("rotor: azimuth", PSI_ROTOR..PSI_ROTOR + 1),
            ("rotor: flap", BETA),
            ("rotor: flap rate", BETA_DOT),
            ("rotor: inflow", LAMBDA),
            ("engine", ENGINE),
        ],
        &NAMES,
        &UNITS,
    );
    let linear = table(
        &[
            ("body", linear::BODY),
            ("flap (MBC)", linear::FLAP),
            ("flap rate (MBC)", linear::FLAP_RATE),
            ("inflow", linear::INFLOW),
            ("engine", linear::ENGINE),
        ],
        &linear::NAMES,
        &linear::UNITS,
    );
    format!(
        "Simulation state (`VehicleState::to_vec`, {LEN} states):\n\n{simulation}\n\
         Linear model state (`linearize::STATE_NAMES`, {} states):\n\n{linear}",
        linear::LEN
    )
}
