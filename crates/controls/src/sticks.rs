//! The pilot's controls: the four flight controls and the throttle.
//!
//! Convention (J-GenHel's, kept; see `uh60::mixer` for the blade pitch they give): every control
//! in % of its travel from stop to stop, 50 % centred:
//! - lateral: 0 % full left, 100 % full right;
//! - longitudinal: 0 % full forward, 100 % full aft;
//! - collective: 0 % bottom, 100 % top;
//! - pedal: 0 % full left, 100 % full right;
//! - throttle: % of the fuel-control range (`uh60::engine`).
//!
//! The throttle is part of the type because the vehicle flies it as its fifth control: the trim
//! solves for it, the controller's governor sets it, and both limit and report it as the sticks.

use nalgebra::Vector4;
use serde::{Deserialize, Serialize};

/// One pilot control, in the canonical order (lateral, longitudinal, collective, pedal,
/// throttle; the first four are the inversion's controls, in the order of its matrices' rows).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Stick {
    /// Lateral cyclic (0 % full left).
    Lateral,
    /// Longitudinal cyclic (0 % full forward).
    Longitudinal,
    /// Collective (0 % bottom).
    Collective,
    /// Pedals (0 % full left).
    Pedal,
    /// Throttle (% of the fuel-control range).
    Throttle,
}

impl Stick {
    /// Every control, in the canonical order.
    pub const ALL: [Stick; 5] = [
        Stick::Lateral,
        Stick::Longitudinal,
        Stick::Collective,
        Stick::Pedal,
        Stick::Throttle,
    ];
    /// The four flight controls (the rows of the inversion), in order.
    pub const FLIGHT: [Stick; 4] = [
        Stick::Lateral,
        Stick::Longitudinal,
        Stick::Collective,
        Stick::Pedal,
    ];

    /// Position in the canonical order.
    #[must_use]
    pub const fn index(self) -> usize {
        self as usize
    }

    /// Lower-case name (`"lateral"` ...).
    #[must_use]
    pub const fn name(self) -> &'static str {
        match self {
            Stick::Lateral => "lateral",
            Stick::Longitudinal => "longitudinal",
            Stick::Collective => "collective",
            Stick::Pedal => "pedal",
            Stick::Throttle => "throttle",
        }
    }
}

/// One value per pilot control. `Sticks<f64>` (the default) holds positions in % of travel; the
/// serialised names keep the `_pct` unit.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Hash, Serialize, Deserialize)]
pub struct Sticks<T = f64> {
    /// Lateral cyclic.
    #[serde(rename = "lateral_pct")]
    pub lateral: T,
    /// Longitudinal cyclic.
    #[serde(rename = "longitudinal_pct")]
    pub longitudinal: T,
    /// Collective.
    #[serde(rename = "collective_pct")]
    pub collective: T,
    /// Pedals.
    #[serde(rename = "pedal_pct")]
    pub pedal: T,
    /// Throttle.
    #[serde(rename = "throttle_pct")]
    pub throttle: T,
}

impl<T> Sticks<T> {
    /// From the five values, in the canonical order.
    #[must_use]
    pub const fn new(lateral: T, longitudinal: T, collective: T, pedal: T, throttle: T) -> Self {
        Self {
            lateral,
            longitudinal,
            collective,
            pedal,
            throttle,
        }
    }

    /// From `[lateral, longitudinal, collective, pedal, throttle]`.
    #[must_use]
    pub fn from_array([lateral, longitudinal, collective, pedal, throttle]: [T; 5]) -> Self {
        Self::new(lateral, longitudinal, collective, pedal, throttle)
    }

    /// `[lateral, longitudinal, collective, pedal, throttle]`.
    #[must_use]
    pub fn into_array(self) -> [T; 5] {
        [
            self.lateral,
            self.longitudinal,
            self.collective,
            self.pedal,
            self.throttle,
        ]
    }

    /// The value of every control through `f`.
    #[must_use]
    pub fn map<U>(self, mut f: impl FnMut(T) -> U) -> Sticks<U> {
        Sticks::new(
            f(self.lateral),
            f(self.longitudinal),
            f(self.collective),
            f(self.pedal),
            f(self.throttle),
        )
    }

    /// Control by control pairs of `self` and `other`.
    #[must_use]
    pub fn zip<U>(self, other: Sticks<U>) -> Sticks<(T, U)> {
        Sticks::new(
            (self.lateral, other.lateral),
            (self.longitudinal, other.longitudinal),
            (self.collective, other.collective),
            (self.pedal, other.pedal),
            (self.throttle, other.throttle),
        )
    }

    /// The value of `stick`.
    #[must_use]
    pub fn get(&self, stick: Stick) -> &T {
        match stick {
            Stick::Lateral => &self.lateral,
            Stick::Longitudinal => &self.longitudinal,
            Stick::Collective => &self.collective,
            Stick::Pedal => &self.pedal,
            Stick::Throttle => &self.throttle,
        }
    }

    /// The value of `stick`, to change.
    pub fn get_mut(&mut self, stick: Stick) -> &mut T {
        match stick {
            Stick::Lateral => &mut self.lateral,
            Stick::Longitudinal => &mut self.longitudinal,
            Stick::Collective => &mut self.collective,
            Stick::Pedal => &mut self.pedal,
            Stick::Throttle => &mut self.throttle,
        }
    }
}

impl<T: Copy> Sticks<T> {
    /// The same value on every control.
    #[must_use]
    pub const fn splat(value: T) -> Self {
        Self::new(value, value, value, value, value)
    }

    /// `(stick, value)` in the canonical order.
    pub fn iter(&self) -> impl Iterator<Item = (Stick, T)> + '_ {
        Stick::ALL.into_iter().map(move |s| (s, *self.get(s)))
    }

    /// The four flight controls with `throttle`.
    #[must_use]
    pub fn from_flight([lateral, longitudinal, collective, pedal]: [T; 4], throttle: T) -> Self {
        Self::new(lateral, longitudinal, collective, pedal, throttle)
    }

    /// `[lateral, longitudinal, collective, pedal]`: the four flight controls.
    #[must_use]
    pub fn flight(&self) -> [T; 4] {
        [self.lateral, self.longitudinal, self.collective, self.pedal]
    }

    /// `self` with the throttle replaced.
    #[must_use]
    pub fn with_throttle(self, throttle: T) -> Self {
        Self { throttle, ..self }
    }
}

impl Sticks<f64> {
    /// The four flight controls as a vector (the inversion's control vector `u1r`).
    #[must_use]
    pub fn flight_vector(&self) -> Vector4<f64> {
        Vector4::from(self.flight())
    }
}

impl<T> std::ops::Index<Stick> for Sticks<T> {
    type Output = T;
    fn index(&self, stick: Stick) -> &T {
        self.get(stick)
    }
}

impl<T> std::ops::IndexMut<Stick> for Sticks<T> {
    fn index_mut(&mut self, stick: Stick) -> &mut T {
        self.get_mut(stick)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn arrays_names_and_flight_controls_keep_the_canonical_order() {
        let s = Sticks::new(1.0, 2.0, 3.0, 4.0, 5.0);
        assert_eq!(s.into_array(), [1.0, 2.0, 3.0, 4.0, 5.0]);
        assert_eq!(Sticks::from_array(s.into_array()), s);
        for stick in Stick::ALL {
            assert_eq!(s[stick], s.into_array()[stick.index()]);
        }
        assert_eq!(s.flight(), [1.0, 2.0, 3.0, 4.0]);
        assert_eq!(Sticks::from_flight(s.flight(), 5.0), s);
        assert_eq!(s.flight_vector(), Vector4::new(1.0, 2.0, 3.0, 4.0));
        let names: Vec<_> = s.iter().map(|(stick, _)| stick.name()).collect();
        assert_eq!(
            names,
            ["lateral", "longitudinal", "collective", "pedal", "throttle"]
        );
    }
}
