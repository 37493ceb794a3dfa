//! The study's pitch-attitude mechanism: at 40 kt the main-rotor wake on the stabilator depends on
//! the span. The body is held at 40 kt, level (a wind-tunnel run): the rotor states run to their
//! periodic state, the collective is set for revolution-averaged thrust = weight, and the
//! stabilator's revolution-averaged vertical force and pitching moment are compared across spans.

use uh60::units::{FT_TO_M, G0_M_PER_S2, KT_TO_M_PER_S};
use uh60::vehicle::{
    AccelEstimate, Controls, Environment, Vehicle, VehicleConfig, VehicleState, DEFAULT_STEP_S,
};
use uh60::Sticks;

struct Averages {
    thrust_n: f64,
    stab_fz_n: f64,
    stab_my_nm: f64,
    chi_rad: f64,
    vi_m_per_s: f64,
}

/// Hold the body, fly the rotor for `revs` revolutions, average over the last one.
fn wind_tunnel(v: &Vehicle, x: &mut VehicleState, u: &Controls, revs: usize) -> Averages {
    let env = Environment::sea_level();
    let body = x.body;
    let engine = x.engine;
    let mut acc = AccelEstimate::steady(&body);
    let per_rev = (std::f64::consts::TAU / 27.0 / DEFAULT_STEP_S).round() as usize;
    let dt = std::f64::consts::TAU / 27.0 / per_rev as f64;
    let mut a = Averages {
        thrust_n: 0.0,
        stab_fz_n: 0.0,
        stab_my_nm: 0.0,
        chi_rad: 0.0,
        vi_m_per_s: 0.0,
    };
    for rev in 0..revs {
        for _ in 0..per_rev {
            let out = v.step(x, u, &env, &mut acc, dt);
            x.body = body;
            x.engine = engine;
            acc = AccelEstimate::steady(&body);
            if rev + 1 == revs {
                let k = 1.0 / per_rev as f64;
                a.thrust_n += k * out.thrust_n;
                a.stab_fz_n += k * out.loads.stabilator.force_n.z;
                a.stab_my_nm += k * out.loads.stabilator.moment_nm.y;
                a.chi_rad += k * out.wake_skew_rad;
                a.vi_m_per_s += k * out.induced_velocity_m_per_s;
            }
        }
    }
    a
}

#[test]
fn stabilator_load_changes_with_span_at_40_kt() {
    let v = Vehicle::new(&VehicleConfig::study()).unwrap();
    let weight = v.config().gross_weight_kg * G0_M_PER_S2;
    let mut results = Vec::new();
    for radius_ft in [22.8, 26.83, 31.5] {
        let mut x = VehicleState::default();
        x.body.u = 40.0 * KT_TO_M_PER_S;
        x.engine.omega_rad_per_s = 27.0;
        x.rotor.lambda[0] = 0.03;
        x.rotor.beta = [0.05; 4];
        let mut u = Controls {
            sticks: Sticks::new(50.0, 45.0, 50.0, 50.0, 50.0),
            radius_m: radius_ft * FT_TO_M,
            radius_dot_m_per_s: 0.0,
        };
        // Secant on the collective for averaged thrust = weight.
        let mut c0 = 40.0;
        u.sticks.collective = c0;
        let mut t0 = wind_tunnel(&v, &mut x, &u, 8).thrust_n - weight;
        let mut c1 = 60.0;
        u.sticks.collective = c1;
        let mut a = wind_tunnel(&v, &mut x, &u, 8);
        let mut t1 = a.thrust_n - weight;
        for _ in 0..6 {
            if t1.abs() < 1e-3 * weight {
                break;
            }
            let c2 = c1 - t1 * (c1 - c0) / (t1 - t0);
            (c0, t0) = (c1, t1);
            c1 = c2;
            u.sticks.collective = c1;
            a = wind_tunnel(&v, &mut x, &u, 6);
            t1 = a.thrust_n - weight;
        }
        // Printed for the report (`-- --nocapture`).
        println!(
            "R {radius_ft} ft: collective {c1:.1} %, T/W {:.3}, chi {:.1} deg, v_i {:.2} m/s, stabilator F_z {:.0} N, M_y {:.0} N m",
            a.thrust_n / weight,
            a.chi_rad.to_degrees(),
            a.vi_m_per_s,
            a.stab_fz_n,
            a.stab_my_nm
        );
        assert!((a.thrust_n / weight - 1.0).abs() < 5e-3);
        results.push(a);
    }
    let (ret, base, ext) = (&results[0], &results[1], &results[2]);
    // A shorter rotor at the same thrust: larger induced velocity, smaller wake skew.
    assert!(ret.vi_m_per_s > base.vi_m_per_s && base.vi_m_per_s > ext.vi_m_per_s);
    assert!(ret.chi_rad < base.chi_rad && base.chi_rad < ext.chi_rad);
    // Retraction lowers the stabilator upload (F_z grows, body z down) and pitches the nose up
    // (M_y grows); extension does the opposite: the sense the study gives for the attitude change.
    // (The schedule's collective term moves the incidence by only 0.6 deg between these cases.)
    assert!(ret.stab_fz_n > base.stab_fz_n && ext.stab_fz_n < base.stab_fz_n);
    assert!(ret.stab_my_nm > base.stab_my_nm && ext.stab_my_nm < base.stab_my_nm);
}
