//! Forces and moments, the common currency between components.

use nalgebra::Vector3;

/// A 3-vector of f64 (body axes unless a name says otherwise).
pub type Vec3 = Vector3<f64>;

/// A force (N) and a moment (N m), in body axes (x forward, y right, z down), about the CG
/// unless the producing function documents another reference point.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Loads {
    /// Force, N, body axes.
    pub force_n: Vec3,
    /// Moment, N m, body axes, about the CG unless stated (positive by the right-hand rule: roll
    /// right, pitch nose up, yaw nose right).
    pub moment_nm: Vec3,
}

impl Loads {
    /// The same loads referred to a point `offset_m` away: a force F applied at position `r_m`
    /// (relative to the CG) gives the moment `M + r x F` about the CG.
    #[must_use]
    pub fn applied_at(self, r_m: Vec3) -> Loads {
        Loads {
            force_n: self.force_n,
            moment_nm: self.moment_nm + r_m.cross(&self.force_n),
        }
    }
}

impl std::ops::Add for Loads {
    type Output = Loads;
    fn add(self, o: Loads) -> Loads {
        Loads {
            force_n: self.force_n + o.force_n,
            moment_nm: self.moment_nm + o.moment_nm,
        }
    }
}

impl std::ops::AddAssign for Loads {
    fn add_assign(&mut self, o: Loads) {
        self.force_n += o.force_n;
        self.moment_nm += o.moment_nm;
    }
}
