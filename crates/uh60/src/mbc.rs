//! Multi-blade coordinates (Coleman transform) for the four-blade main rotor.
//!
//! Blade k (k = 0..3) sits at `psi_k = psi + k pi/2` (`psi`: azimuth of blade 0, from the tail
//! boom, in the direction of rotation; see [`crate::rotor`]). With N = 4:
//! ```text
//! beta0  = 1/N sum beta_k            beta1c = 2/N sum beta_k cos psi_k
//! betad  = 1/N sum beta_k (-1)^k     beta1s = 2/N sum beta_k sin psi_k
//! beta_k = beta0 + beta1c cos psi_k + beta1s sin psi_k + betad (-1)^k
//! ```
//! Because `psi` advances at `Omega`, the multi-blade rates are not the transforms of the blade
//! rates: `d(beta1c)/dt = T_1c(beta_dot) - Omega beta1s`, `d(beta1s)/dt = T_1s(beta_dot) + Omega beta1c`,
//! and the second derivatives carry Coriolis (2 Omega), centripetal (Omega^2) and rotor
//! acceleration (Omega_dot) terms. Multi-blade vectors are ordered `[beta0, beta1s, beta1c, betad]`
//! as in the state list of the specification.

use std::f64::consts::FRAC_PI_2;

/// Number of blades the transform is written for.
pub const NUMBER_OF_BLADES: usize = 4;

/// Indices into a multi-blade vector.
pub const BETA0: usize = 0;
/// beta1s, the sin psi_k coefficient (lateral tilt of the disk; positive: blades up on the
/// advancing side, psi = 90 deg on the right, so the disk tilts left).
pub const BETA1S: usize = 1;
/// beta1c, the cos psi_k coefficient (longitudinal tilt; positive: blades up over the tail, so the
/// disk tilts forward; GenHel's A1F = -beta1c).
pub const BETA1C: usize = 2;
/// betad, the differential (reactionless) mode (-1)^k of the four-bladed rotor.
pub const BETAD: usize = 3;

/// Azimuth of blade k, rad.
pub fn blade_azimuth_rad(psi_rad: f64, k: usize) -> f64 {
    psi_rad + k as f64 * FRAC_PI_2
}

/// Individual-blade values -> multi-blade `[b0, b1s, b1c, bd]` (no rate terms: a plain transform).
pub fn to_mbc(psi_rad: f64, blade: &[f64; 4]) -> [f64; 4] {
    let mut m = [0.0; 4];
    for (k, &b) in blade.iter().enumerate() {
        let (s, c) = blade_azimuth_rad(psi_rad, k).sin_cos();
        let sign = if k % 2 == 0 { 1.0 } else { -1.0 };
        m[BETA0] += b / 4.0;
        m[BETA1S] += b * s / 2.0;
        m[BETA1C] += b * c / 2.0;
        m[BETAD] += b * sign / 4.0;
    }
    m
}

/// Multi-blade `[b0, b1s, b1c, bd]` -> individual-blade values (inverse of [`to_mbc`]).
pub fn from_mbc(psi_rad: f64, m: &[f64; 4]) -> [f64; 4] {
    let mut blade = [0.0; 4];
    for (k, b) in blade.iter_mut().enumerate() {
        let (s, c) = blade_azimuth_rad(psi_rad, k).sin_cos();
        let sign = if k % 2 == 0 { 1.0 } else { -1.0 };
        *b = m[BETA0] + m[BETA1C] * c + m[BETA1S] * s + m[BETAD] * sign;
    }
    blade
}

/// Blade angles and rates -> multi-blade coordinates and their time derivatives.
pub fn blades_to_mbc(
    psi_rad: f64,
    omega_rad_per_s: f64,
    beta: &[f64; 4],
    beta_dot: &[f64; 4],
) -> ([f64; 4], [f64; 4]) {
    let x = to_mbc(psi_rad, beta);
    let mut x_dot = to_mbc(psi_rad, beta_dot);
    x_dot[BETA1C] -= omega_rad_per_s * x[BETA1S];
    x_dot[BETA1S] += omega_rad_per_s * x[BETA1C];
    (x, x_dot)
}

/// Multi-blade coordinates and their time derivatives -> blade angles and rates.
pub fn mbc_to_blades(
    psi_rad: f64,
    omega_rad_per_s: f64,
    x: &[f64; 4],
    x_dot: &[f64; 4],
) -> ([f64; 4], [f64; 4]) {
    let beta = from_mbc(psi_rad, x);
    let mut rotating = *x_dot;
    rotating[BETA1C] += omega_rad_per_s * x[BETA1S];
    rotating[BETA1S] -= omega_rad_per_s * x[BETA1C];
    (beta, from_mbc(psi_rad, &rotating))
}

/// Second time derivative of the multi-blade coordinates from the blades' angles, rates and
/// accelerations, with rotor speed `Omega` and its rate `Omega_dot`.
pub fn mbc_second_derivative(
    psi_rad: f64,
    omega_rad_per_s: f64,
    omega_dot_rad_per_s2: f64,
    beta: &[f64; 4],
    beta_dot: &[f64; 4],
    beta_ddot: &[f64; 4],
) -> [f64; 4] {
    let t_b = to_mbc(psi_rad, beta);
    let t_bd = to_mbc(psi_rad, beta_dot);
    let mut m = to_mbc(psi_rad, beta_ddot);
    let (w, w_dot) = (omega_rad_per_s, omega_dot_rad_per_s2);
    m[BETA1C] += -2.0 * w * t_bd[BETA1S] - w * w * t_b[BETA1C] - w_dot * t_b[BETA1S];
    m[BETA1S] += 2.0 * w * t_bd[BETA1C] - w * w * t_b[BETA1S] + w_dot * t_b[BETA1C];
    m
}

#[cfg(test)]
mod tests {
    use super::*;

    const TOL: f64 = 1e-12; // round-off on O(1) trigonometric sums

    #[test]
    fn round_trip_at_any_azimuth() {
        let blades = [0.07, -0.02, 0.11, 0.03];
        for i in 0..13 {
            let psi = 0.3 + i as f64 * 0.517;
            let back = from_mbc(psi, &to_mbc(psi, &blades));
            for k in 0..4 {
                assert!((back[k] - blades[k]).abs() < TOL);
            }
            let (b, bd) = (blades, [0.5, -1.0, 0.25, 2.0]);
            let (x, xd) = blades_to_mbc(psi, 27.0, &b, &bd);
            let (b2, bd2) = mbc_to_blades(psi, 27.0, &x, &xd);
            for k in 0..4 {
                assert!((b2[k] - b[k]).abs() < TOL && (bd2[k] - bd[k]).abs() < 1e-10);
            }
        }
    }

    /// A steady tip-path plane (each blade beta_k = a0 + a1c cos psi_k + a1s sin psi_k, turning at
    /// Omega) is constant in multi-blade coordinates: the rates are exactly zero although every
    /// blade is moving (known answer).
    #[test]
    fn steady_tip_path_plane_is_constant() {
        let (a0, a1s, a1c, omega) = (0.06, -0.01, 0.04, 27.0);
        for i in 0..10 {
            let psi = i as f64 * 0.7;
            let mut beta = [0.0; 4];
            let mut beta_dot = [0.0; 4];
            let mut beta_ddot = [0.0; 4];
            for k in 0..4 {
                let (s, c) = blade_azimuth_rad(psi, k).sin_cos();
                beta[k] = a0 + a1c * c + a1s * s;
                beta_dot[k] = omega * (-a1c * s + a1s * c);
                beta_ddot[k] = -omega * omega * (a1c * c + a1s * s);
            }
            let (x, xd) = blades_to_mbc(psi, omega, &beta, &beta_dot);
            let xdd = mbc_second_derivative(psi, omega, 0.0, &beta, &beta_dot, &beta_ddot);
            let want = [a0, a1s, a1c, 0.0];
            for j in 0..4 {
                assert!((x[j] - want[j]).abs() < TOL);
                assert!(xd[j].abs() < 1e-10 && xdd[j].abs() < 1e-9, "{xd:?} {xdd:?}");
            }
        }
    }

    /// Rates and accelerations agree with central differences of the plain transform along an
    /// arbitrary blade motion with a varying rotor speed (psi(t) = Omega0 t + a t^2 / 2).
    #[test]
    fn rates_match_finite_differences() {
        let (omega0, acc) = (27.0, 3.0);
        let psi_of = |t: f64| omega0 * t + 0.5 * acc * t * t;
        let blade = |t: f64| -> [f64; 4] {
            let mut b = [0.0; 4];
            for (k, v) in b.iter_mut().enumerate() {
                let kf = k as f64;
                *v = 0.05 * (1.3 * t + kf).sin() + 0.02 * kf * t * t + 0.01 * (40.0 * t).cos();
            }
            b
        };
        let t = 0.37;
        let h = 1e-4;
        let d1 = |f: &dyn Fn(f64) -> [f64; 4]| -> [f64; 4] {
            let (p, m) = (f(t + h), f(t - h));
            std::array::from_fn(|k| (p[k] - m[k]) / (2.0 * h))
        };
        let d2 = |f: &dyn Fn(f64) -> [f64; 4]| -> [f64; 4] {
            let (p, c, m) = (f(t + h), f(t), f(t - h));
            std::array::from_fn(|k| (p[k] - 2.0 * c[k] + m[k]) / (h * h))
        };
        let mbc_of = |s: f64| to_mbc(psi_of(s), &blade(s));
        let (beta, beta_dot, beta_ddot) = (blade(t), d1(&blade), d2(&blade));
        let omega = omega0 + acc * t;
        let (_, xd) = blades_to_mbc(psi_of(t), omega, &beta, &beta_dot);
        let xdd = mbc_second_derivative(psi_of(t), omega, acc, &beta, &beta_dot, &beta_ddot);
        let (fd1, fd2) = (d1(&mbc_of), d2(&mbc_of));
        for j in 0..4 {
            // Central differences with h = 1e-4 s: O(h^2 * 40^3) ~ 1e-4 relative truncation in
            // the rate and O(h^2 f'''') plus round-off eps/h^2 ~ 1e-8 / 1e-8 in the acceleration.
            assert!((xd[j] - fd1[j]).abs() < 1e-5 * (1.0 + fd1[j].abs()), "{j}");
            assert!(
                (xdd[j] - fd2[j]).abs() < 2e-3 * (1.0 + fd2[j].abs()),
                "{j} {} {}",
                xdd[j],
                fd2[j]
            );
        }
    }
}
