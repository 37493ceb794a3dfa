//! The four controlled axes of the helicopter: roll, pitch, heave, yaw.

use nalgebra::Vector4;
use serde::{Deserialize, Serialize};

/// One controlled axis, in the canonical order (the order of every `Axes` array and of the rows
/// and columns of the inversion's 4 x 4 matrices).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Axis {
    /// About the body x axis (attitude phi).
    Roll,
    /// About the body y axis (attitude theta).
    Pitch,
    /// Along the vertical (V_Z; the body w axis in the inversion).
    Heave,
    /// About the body z axis (yaw rate r).
    Yaw,
}

impl Axis {
    /// Every axis, in the canonical order.
    pub const ALL: [Axis; 4] = [Axis::Roll, Axis::Pitch, Axis::Heave, Axis::Yaw];

    /// Position in the canonical order (row or column of a matrix indexed by axis).
    #[must_use]
    pub const fn index(self) -> usize {
        self as usize
    }

    /// Lower-case name (`"roll"` ...).
    #[must_use]
    pub const fn name(self) -> &'static str {
        match self {
            Axis::Roll => "roll",
            Axis::Pitch => "pitch",
            Axis::Heave => "heave",
            Axis::Yaw => "yaw",
        }
    }
}

/// One value per controlled axis.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Hash, Serialize, Deserialize)]
pub struct Axes<T> {
    /// The roll axis's value.
    pub roll: T,
    /// The pitch axis's value.
    pub pitch: T,
    /// The heave axis's value.
    pub heave: T,
    /// The yaw axis's value.
    pub yaw: T,
}

impl<T> Axes<T> {
    /// From the four values, in the canonical order.
    #[must_use]
    pub const fn new(roll: T, pitch: T, heave: T, yaw: T) -> Self {
        Self {
            roll,
            pitch,
            heave,
            yaw,
        }
    }

    /// From `[roll, pitch, heave, yaw]`.
    #[must_use]
    pub fn from_array([roll, pitch, heave, yaw]: [T; 4]) -> Self {
        Self::new(roll, pitch, heave, yaw)
    }

    /// `[roll, pitch, heave, yaw]`.
    #[must_use]
    pub fn into_array(self) -> [T; 4] {
        [self.roll, self.pitch, self.heave, self.yaw]
    }

    /// The value of every axis through `f`.
    #[must_use]
    pub fn map<U>(self, mut f: impl FnMut(T) -> U) -> Axes<U> {
        Axes::new(f(self.roll), f(self.pitch), f(self.heave), f(self.yaw))
    }

    /// The value of every axis through `f(axis, value)`.
    #[must_use]
    pub fn map_with_axis<U>(self, mut f: impl FnMut(Axis, T) -> U) -> Axes<U> {
        Axes::new(
            f(Axis::Roll, self.roll),
            f(Axis::Pitch, self.pitch),
            f(Axis::Heave, self.heave),
            f(Axis::Yaw, self.yaw),
        )
    }

    /// Axis by axis pairs of `self` and `other`.
    #[must_use]
    pub fn zip<U>(self, other: Axes<U>) -> Axes<(T, U)> {
        Axes::new(
            (self.roll, other.roll),
            (self.pitch, other.pitch),
            (self.heave, other.heave),
            (self.yaw, other.yaw),
        )
    }

    /// The value of `axis`.
    #[must_use]
    pub fn get(&self, axis: Axis) -> &T {
        match axis {
            Axis::Roll => &self.roll,
            Axis::Pitch => &self.pitch,
            Axis::Heave => &self.heave,
            Axis::Yaw => &self.yaw,
        }
    }
}

impl<T: Copy> Axes<T> {
    /// The same value on every axis.
    #[must_use]
    pub const fn splat(value: T) -> Self {
        Self::new(value, value, value, value)
    }

    /// `(axis, value)` in the canonical order.
    pub fn iter(&self) -> impl Iterator<Item = (Axis, T)> + '_ {
        Axis::ALL.into_iter().map(move |a| (a, *self.get(a)))
    }
}

impl<T> std::ops::Index<Axis> for Axes<T> {
    type Output = T;
    fn index(&self, axis: Axis) -> &T {
        self.get(axis)
    }
}

impl From<Axes<f64>> for Vector4<f64> {
    fn from(a: Axes<f64>) -> Self {
        Vector4::new(a.roll, a.pitch, a.heave, a.yaw)
    }
}

impl From<Vector4<f64>> for Axes<f64> {
    fn from(v: Vector4<f64>) -> Self {
        Axes::new(v[0], v[1], v[2], v[3])
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn arrays_vectors_and_indices_keep_the_canonical_order() {
        let a = Axes::new(1.0, 2.0, 3.0, 4.0);
        assert_eq!(a.into_array(), [1.0, 2.0, 3.0, 4.0]);
        assert_eq!(Axes::from_array([1.0, 2.0, 3.0, 4.0]), a);
        let v: Vector4<f64> = a.into();
        for axis in Axis::ALL {
            assert_eq!(v[axis.index()], a[axis]);
        }
        assert_eq!(Axes::from(v), a);
        assert_eq!(a.map(|x| 2.0 * x).into_array(), [2.0, 4.0, 6.0, 8.0]);
        let names: Vec<_> = a.iter().map(|(axis, _)| axis.name()).collect();
        assert_eq!(names, ["roll", "pitch", "heave", "yaw"]);
    }
}
