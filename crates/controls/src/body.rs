//! The rigid-body block of the vehicle's state, declared once for the vehicle, its trim, its
//! linearisation and the controller: the index of each state, its name (as the linear models
//! name it) and its unit. Body axes x forward, y right, z down; Euler angles 3-2-1; flat-earth
//! north / east / down position of the c.g. from the NED origin.
//!
//! The controller's quasi-steady model keeps the first [`REDUCED_LEN`] of these states, in the
//! same order ([`REDUCED_NAMES`]), so one set of indices serves both.

use std::ops::Range;

/// Body-axis velocity u (x forward), m/s.
pub const U: usize = 0;
/// Body-axis velocity v (y right), m/s.
pub const V: usize = 1;
/// Body-axis velocity w (z down), m/s.
pub const W: usize = 2;
/// Roll rate p, rad/s (positive right wing down).
pub const P: usize = 3;
/// Pitch rate q, rad/s (positive nose up).
pub const Q: usize = 4;
/// Yaw rate r, rad/s (positive nose right).
pub const R: usize = 5;
/// Roll attitude phi, rad (positive right wing down).
pub const PHI: usize = 6;
/// Pitch attitude theta, rad (positive nose up).
pub const THETA: usize = 7;
/// Heading psi, rad (from north towards east).
pub const PSI: usize = 8;
/// Position north of the NED origin, m.
pub const NORTH: usize = 9;
/// Position east of the NED origin, m.
pub const EAST: usize = 10;
/// Position below the NED origin, m (altitude = reference altitude - down).
pub const DOWN: usize = 11;
/// Number of rigid-body states.
pub const LEN: usize = 12;

/// The body-axis velocity (u, v, w), m/s.
pub const VELOCITY: Range<usize> = U..W + 1;
/// The body-axis angular rates (p, q, r), rad/s.
pub const RATES: Range<usize> = P..R + 1;
/// The Euler angles (phi, theta, psi), rad.
pub const ATTITUDE: Range<usize> = PHI..PSI + 1;
/// The NED position (north, east, down), m.
pub const POSITION: Range<usize> = NORTH..DOWN + 1;

/// Names, in the order of the indices above.
pub const NAMES: [&str; LEN] = [
    "u", "v", "w", "p", "q", "r", "phi", "theta", "psi", "x_north", "y_east", "z_down",
];
/// SI units, in the same order.
pub const UNITS: [&str; LEN] = [
    "m/s", "m/s", "m/s", "rad/s", "rad/s", "rad/s", "rad", "rad", "rad", "m", "m", "m",
];

/// States of the controller's quasi-steady model: u v w p q r phi theta, the first ones of the
/// block (heading and position do not enter the inner loop).
pub const REDUCED_LEN: usize = THETA + 1;
/// Their names.
pub const REDUCED_NAMES: [&str; REDUCED_LEN] = prefix(&NAMES);

const fn prefix<const N: usize>(names: &[&'static str; LEN]) -> [&'static str; N] {
    let mut out = [""; N];
    let mut i = 0;
    while i < N {
        out[i] = names[i];
        i += 1;
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ranges_cover_the_block_in_order() {
        let all: Vec<usize> = [VELOCITY, RATES, ATTITUDE, POSITION]
            .into_iter()
            .flatten()
            .collect();
        assert_eq!(all, (0..LEN).collect::<Vec<_>>());
        assert_eq!(
            REDUCED_NAMES,
            ["u", "v", "w", "p", "q", "r", "phi", "theta"]
        );
        assert_eq!(NAMES[PSI], "psi");
        assert_eq!(NAMES[DOWN], "z_down");
    }
}
