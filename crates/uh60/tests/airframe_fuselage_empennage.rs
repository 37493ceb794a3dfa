//! Fuselage and empennage loads at table points against hand computations from the GenHel table
//! values (typed here from the CSV rows, ft^2 / ft^3, converted with 1 ft = 0.3048 m), and the
//! stabilator schedule end points (TM-85890 fig. 10 / J-GenHel stabSched constants).

use uh60::empennage::Empennage;
use uh60::fuselage::Fuselage;
use uh60::interference::{Interference, WashState};
use uh60::Vec3;

const FT2: f64 = 0.3048 * 0.3048;
const FT3: f64 = FT2 * 0.3048;
/// Relative tolerance: the hand computation and the model do the same arithmetic in a different
/// order; only rounding separates them.
const TOL: f64 = 1e-9;

fn close(a: f64, b: f64, scale: f64) -> bool {
    (a - b).abs() <= TOL * scale.abs().max(1.0)
}

#[test]
fn fuselage_pitch_plane_table_point() {
    let f = Fuselage::uh60a().unwrap();
    let (v, a) = (50.0, 10f64.to_radians());
    let rho = 1.225;
    let q = 0.5 * rho * v * v;
    // Row alpha = 10: D/q 27.58 ft^2, L/q 20 ft^2, M/q 100 ft^3; psi = 0 increments all 0.
    let (d, l, m) = (27.58 * FT2 * q, 20.0 * FT2 * q, 100.0 * FT3 * q);
    let out = f.evaluate(Vec3::new(v * a.cos(), 0.0, v * a.sin()), rho);
    let fx = -d * a.cos() + l * a.sin();
    let fz = -d * a.sin() - l * a.cos();
    let ld = out.loads_at_reference;
    assert!((out.alpha_wf_deg - 10.0).abs() < 1e-9);
    assert!(
        close(ld.force_n.x, fx, d) && close(ld.force_n.z, fz, d),
        "{:?}",
        ld.force_n
    );
    assert!(close(ld.force_n.y, 0.0, d));
    assert!(
        close(ld.moment_nm.y, m, m)
            && close(ld.moment_nm.x, 0.0, m)
            && close(ld.moment_nm.z, 0.0, m)
    );
}

#[test]
fn fuselage_sideslip_table_point() {
    let f = Fuselage::uh60a().unwrap();
    let v = 40.0;
    let beta = -10f64.to_radians(); // psi_wf = +10 deg
    let rho = 1.225;
    let q = 0.5 * rho * v * v;
    // alpha = 0 row: D 23.58, L 1, M -90; psi = 10 row: Y 23, R 0, N 180, dD 4, dL 5, dM 20.
    let d = (23.58 + 4.0) * FT2 * q;
    let l = (1.0 + 5.0) * FT2 * q;
    let y = 23.0 * FT2 * q;
    let m = (-90.0 + 20.0) * FT3 * q;
    let n = 180.0 * FT3 * q;
    let out = f.evaluate(Vec3::new(v * beta.cos(), v * beta.sin(), 0.0), rho);
    assert!((out.psi_wf_deg - 10.0).abs() < 1e-9);
    let ld = out.loads_at_reference;
    // Wind axes at alpha = 0: x_w along the velocity, drag along -x_w; the side force Y acts along
    // (-sin beta, cos beta, 0) (GenHel's wind y axis with the -Y sign); lift along -z.
    assert!(close(ld.force_n.x, -d * beta.cos() - y * beta.sin(), d));
    assert!(close(ld.force_n.y, -d * beta.sin() + y * beta.cos(), d));
    assert!(close(ld.force_n.z, -l, d));
    // Moments q [R, -M, N] through the same wind axes; at alpha = 0 and R = 0 that is
    // (-M sin beta, M cos beta, N): the pitching moment acts about the wind y axis.
    let mx = -m * beta.sin();
    let my = m * beta.cos();
    assert!(close(ld.moment_nm.x, mx, n), "{} vs {mx}", ld.moment_nm.x);
    assert!(close(ld.moment_nm.y, my, n));
    assert!(close(ld.moment_nm.z, n, n));
    // A sideslip to the left (beta < 0) gives a restoring side force to the right.
    assert!(ld.force_n.y > 0.0);
}

#[test]
fn stabilator_schedule_end_points() {
    let s = Empennage::uh60a().unwrap().schedule;
    // Hover: 42 deg bias, clamped to the 39 deg trailing-edge-down limit.
    assert!((s.incidence_deg(0.0, 50.0, 0.0, 0.0) - 39.0).abs() < 1e-12);
    // 80 kt, 50 % collective: 42 - 50 (0.003286 * 20 + 0.67) = 5.2140 deg.
    assert!((s.incidence_deg(80.0, 50.0, 0.0, 0.0) - 5.2140).abs() < 1e-4);
    // 150 kt, 30 %: 42 - 50 (0.003286 * 40 + 0.67) - 0.1119 * 67 = -5.5693 deg.
    assert!((s.incidence_deg(150.0, 30.0, 0.0, 0.0) + 5.5693).abs() < 1e-4);
    // 200 kt, 0 %: 42 - 50 (0.003286 * 70 + 0.67) - 7.4973 = -10.497 -> clamped to -8 deg.
    assert!((s.incidence_deg(200.0, 0.0, 0.0, 0.0) + 8.0).abs() < 1e-12);
    // Pitch rate 5 deg/s at 80 kt adds 0.16 * 5 = 0.8 deg; 0.1 g lateral at 80 kt adds
    // -0.0433 * 30 * 0.1 = -0.1299 deg.
    assert!((s.incidence_deg(80.0, 50.0, 5.0, 0.0) - 6.0140).abs() < 1e-4);
    assert!((s.incidence_deg(80.0, 50.0, 0.0, 0.1) - 5.0841).abs() < 1e-4);
}

#[test]
fn stabilator_and_fin_table_points() {
    let e = Empennage::uh60a().unwrap();
    let i = Interference::uh60a().unwrap();
    let rho = 1.225;
    let v = 60.0;
    let no_wash = WashState::default();
    // alpha_wf = 0: q ratio 0.76, downwash 0.45 deg (tables), applied as w - u eps (GenHel), so
    // the local flow angle is atan(-eps). Incidence 10.45 deg puts the stabilator at
    // 10.45 + atan(-eps) deg, just above 10 deg (|atan x| < |x|): c_l and c_d interpolated by
    // hand between the 10 deg (0.71, 0.04) and 15 deg (0.93, 0.19) rows.
    let eps = 0.45f64.to_radians();
    let out = e.evaluate(
        &i,
        Vec3::new(v, 0.0, 0.0),
        Vec3::zeros(),
        Vec3::new(-10.0, 0.0, 0.0),
        Vec3::new(-10.0, 0.0, -1.0),
        &no_wash,
        10.45,
        rho,
    );
    let uh = v * 0.76f64.sqrt();
    let wh = -v * eps * 0.76f64.sqrt();
    let qh = 0.5 * rho * (uh * uh + wh * wh);
    let s = 45.0 * FT2;
    let af = (-eps).atan();
    let angle = 10.45 + af.to_degrees();
    assert!(angle > 10.0);
    let t = (angle - 10.0) / 5.0;
    let (cl, cd) = (0.71 + t * (0.93 - 0.71), 0.04 + t * (0.19 - 0.04));
    let fx = qh * s * (cl * af.sin() - cd * af.cos());
    let fz = qh * s * (-cl * af.cos() - cd * af.sin());
    assert!((out.stabilator.angle_deg - angle).abs() < 1e-9);
    assert!(
        close(out.stabilator.force_n.x, fx, qh * s) && close(out.stabilator.force_n.z, fz, qh * s),
        "{:?} vs {fx} {fz}, cl {} {cl}",
        out.stabilator.force_n,
        out.stabilator.cl
    );
    // Fin at psi_wf = 0: q ratio 0.62, sidewash 0, flow angle 0: c_l -0.06, c_d 0.018; the
    // negative c_l is a side force to starboard.
    let qf = 0.5 * rho * v * v * 0.62;
    let sf = 32.3 * FT2;
    assert!(
        close(out.fin.force_n.y, qf * sf * 0.06, qf * sf),
        "{}",
        out.fin.force_n.y
    );
    assert!(close(out.fin.force_n.x, -qf * sf * 0.018, qf * sf));
}

#[test]
fn rotor_wash_loads_the_stabilator_down() {
    // Low speed, wake on the tail (chi 40 deg, A1F 0: EKZ_h 1.98): a download, and a larger one
    // for a larger induced velocity (a retracted rotor): the pitch-attitude mechanism of the study.
    let e = Empennage::uh60a().unwrap();
    let i = Interference::uh60a().unwrap();
    let wash = |vi: f64| {
        let mut w = i.wash(40f64.to_radians(), 0.0, vi);
        w.induced_velocity_m_per_s = vi;
        w
    };
    let f = |vi: f64| {
        e.evaluate(
            &i,
            Vec3::new(20.0, 0.0, 0.0),
            Vec3::zeros(),
            Vec3::new(-10.0, 0.0, 0.0),
            Vec3::new(-10.0, 0.0, -1.0),
            &wash(vi),
            0.0,
            1.225,
        )
        .stabilator
        .force_n
        .z
    };
    assert!((i.wash(40f64.to_radians(), 0.0, 1.0).stabilator.ekz - 1.98).abs() < 1e-12);
    assert!(f(10.0) > 0.0 && f(12.0) > f(10.0));
}
