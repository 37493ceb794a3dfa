//! 6-DOF kinematics against closed forms: free fall, a steady coordinated turn, and torque-free
//! rotation (angular momentum and energy conserved).

use uh60::loads::Loads;
use uh60::rigid_body::{BodyState, RigidBody};
use uh60::Vec3;

const G: f64 = 9.80665;

fn body() -> RigidBody {
    // GenHel airframe inertias (slug ft^2 -> kg m^2) and a 7,000 kg mass.
    let k = uh60::units::SLUG_FT2_TO_KG_M2;
    RigidBody::new(7000.0, 4659.0 * k, 38512.0 * k, 36796.0 * k, 1882.0 * k).unwrap()
}

fn to_arr(x: &BodyState) -> [f64; 12] {
    [
        x.u, x.v, x.w, x.p, x.q, x.r, x.phi, x.theta, x.psi, x.north_m, x.east_m, x.down_m,
    ]
}
fn from_arr(a: &[f64; 12]) -> BodyState {
    BodyState {
        u: a[0],
        v: a[1],
        w: a[2],
        p: a[3],
        q: a[4],
        r: a[5],
        phi: a[6],
        theta: a[7],
        psi: a[8],
        north_m: a[9],
        east_m: a[10],
        down_m: a[11],
    }
}

/// Plain RK4 on the rigid body with body-fixed loads.
fn integrate(rb: &RigidBody, x0: BodyState, loads: &Loads, dt: f64, n: usize) -> BodyState {
    let f = |x: &[f64; 12]| to_arr(&rb.derivatives(&from_arr(x), loads, G).0);
    let mut x = to_arr(&x0);
    for _ in 0..n {
        let k1 = f(&x);
        let mut t = x;
        (0..12).for_each(|i| t[i] = x[i] + dt / 2.0 * k1[i]);
        let k2 = f(&t);
        (0..12).for_each(|i| t[i] = x[i] + dt / 2.0 * k2[i]);
        let k3 = f(&t);
        (0..12).for_each(|i| t[i] = x[i] + dt * k3[i]);
        let k4 = f(&t);
        (0..12).for_each(|i| x[i] += dt / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]));
    }
    from_arr(&x)
}

#[test]
fn free_fall_from_a_pitched_attitude() {
    // No loads: the CG falls at g along NED down whatever the attitude; RK4 is exact for the
    // quadratic, so only rounding separates the result from z = z0 + v0 t + g t^2 / 2.
    let rb = body();
    let theta = 0.3f64;
    let x0 = BodyState {
        u: 10.0 * theta.cos(),
        w: 10.0 * theta.sin(),
        theta,
        ..Default::default()
    };
    // Body velocity (10 cos th, 0, 10 sin th) at pitch th is 10 m/s north, 0 down.
    let t = 3.0;
    let x = integrate(&rb, x0, &Loads::default(), 0.01, 300);
    assert!((x.down_m - 0.5 * G * t * t).abs() < 1e-9, "{}", x.down_m);
    assert!((x.north_m - 10.0 * t).abs() < 1e-9);
    assert!(x.east_m.abs() < 1e-12 && x.theta == theta && x.q == 0.0);
    // Velocity in NED: (10, 0, g t).
    let v_ned = x.ned_to_body().transpose() * x.velocity_body_m_per_s();
    assert!((v_ned - Vec3::new(10.0, 0.0, G * t)).norm() < 1e-9);
}

#[test]
fn steady_coordinated_turn() {
    // Level turn at V = 50 m/s, bank 30 deg: psi_dot = g tan(phi) / V, radius V^2 / (g tan phi),
    // body rates q = psi_dot sin(phi), r = psi_dot cos(phi). The loads that hold it are
    // F = m (omega x V) - m g_body and M = omega x (I omega) (constant in body axes).
    let rb = body();
    let (v, phi) = (50.0, 30f64.to_radians());
    let psi_dot = G * phi.tan() / v;
    let radius = v * v / (G * phi.tan());
    let x0 = BodyState {
        u: v,
        phi,
        q: psi_dot * phi.sin(),
        r: psi_dot * phi.cos(),
        ..Default::default()
    };
    let omega = x0.omega_body_rad_per_s();
    let g_body = x0.ned_to_body() * Vec3::new(0.0, 0.0, G);
    let loads = Loads {
        force_n: rb.mass_kg * (omega.cross(&x0.velocity_body_m_per_s()) - g_body),
        moment_nm: omega.cross(&(rb.inertia_kg_m2 * omega)),
    };
    // A quarter turn: heading pi/2, position (R, R) from the start (turning right from north).
    let t_quarter = std::f64::consts::FRAC_PI_2 / psi_dot;
    let n = 2000;
    let x = integrate(&rb, x0, &loads, t_quarter / n as f64, n);
    // RK4 with 2000 steps: errors ~1e-10 of the radius; 1e-6 relative is ample and still tight.
    assert!(
        (x.psi - std::f64::consts::FRAC_PI_2).abs() < 1e-9,
        "psi {}",
        x.psi
    );
    assert!(
        (x.north_m - radius).abs() < 1e-6 * radius,
        "north {} vs {radius}",
        x.north_m
    );
    assert!(
        (x.east_m - radius).abs() < 1e-6 * radius,
        "east {}",
        x.east_m
    );
    assert!(x.down_m.abs() < 1e-6 * radius);
    assert!((x.phi - phi).abs() < 1e-9 && x.theta.abs() < 1e-9);
    assert!((x.u - v).abs() < 1e-9 && x.v.abs() < 1e-9 && x.w.abs() < 1e-9);
    // The load factor of the turn is 1 / cos(phi).
    assert!((-loads.force_n.z / rb.mass_kg / G - 1.0 / phi.cos()).abs() < 1e-12);
}

#[test]
fn torque_free_rotation_conserves_momentum_and_energy() {
    let rb = body();
    let x0 = BodyState {
        p: 0.5,
        q: -0.2,
        r: 0.3,
        ..Default::default()
    };
    // No gravity effect on rotation; angular momentum is conserved in the inertial frame.
    let h_inertial =
        |x: &BodyState| x.ned_to_body().transpose() * (rb.inertia_kg_m2 * x.omega_body_rad_per_s());
    let energy = |x: &BodyState| {
        0.5 * x
            .omega_body_rad_per_s()
            .dot(&(rb.inertia_kg_m2 * x.omega_body_rad_per_s()))
    };
    let x = integrate(&rb, x0, &Loads::default(), 0.001, 3000);
    // RK4 at 1 ms: drift ~1e-12 relative over 3 s; the Ixz coupling makes p, q, r all vary.
    assert!((h_inertial(&x) - h_inertial(&x0)).norm() < 1e-8 * h_inertial(&x0).norm());
    assert!((energy(&x) - energy(&x0)).abs() < 1e-8 * energy(&x0));
    assert!(
        (x.q - x0.q).abs() > 1e-2,
        "the test must exercise the gyroscopic coupling"
    );
}
