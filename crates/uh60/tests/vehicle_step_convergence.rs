//! Convergence of the vehicle integration step (rotor azimuth step per RK4 step).
//!
//! From a hover state with the rotor in equilibrium (coning and inflow solved, engine at its
//! steady state), a 2 % aft longitudinal and 2 % right lateral stick step is flown for 3 s.
//! Reference: 1 deg azimuth per step. The table in docs/airframe.md comes from this test
//! (`cargo test --release -p uh60 --test vehicle_step_convergence -- --nocapture`).

use uh60::units::{DEG_TO_RAD, FT_TO_M, RAD_TO_DEG};
use uh60::vehicle::{
    AccelEstimate, Controls, Environment, Vehicle, VehicleConfig, VehicleState, DEFAULT_STEP_S,
};
use uh60::Sticks;

fn controls(lat: f64, lon: f64) -> Controls {
    Controls {
        sticks: Sticks::new(lat, lon, 45.0, 40.0, 0.0),
        radius_m: 26.83 * FT_TO_M,
        radius_dot_m_per_s: 0.0,
    }
}

/// Hover with coning and lambda0 in equilibrium and the engine at the steady state of the load.
fn initial(v: &Vehicle, env: &Environment) -> (VehicleState, f64) {
    let mut x = VehicleState::default();
    x.engine.omega_rad_per_s = 27.0;
    let u = controls(50.0, 50.0);
    let acc = AccelEstimate::steady(&x.body);
    let res = |x: &mut VehicleState, b: f64, l: f64| {
        x.rotor.beta = [b; 4];
        x.rotor.lambda[0] = l;
        let (dx, _) = v.derivatives(x, &u, env, &acc);
        [
            dx.rotor.beta_dot.iter().sum::<f64>() / 4.0,
            dx.rotor.lambda[0],
        ]
    };
    let (mut b, mut l) = (0.05, 0.06);
    for _ in 0..30 {
        let r = res(&mut x, b, l);
        let h = 1e-6;
        let rb = res(&mut x, b + h, l);
        let rl = res(&mut x, b, l + h);
        let j = [
            [(rb[0] - r[0]) / h, (rl[0] - r[0]) / h],
            [(rb[1] - r[1]) / h, (rl[1] - r[1]) / h],
        ];
        let det = j[0][0] * j[1][1] - j[0][1] * j[1][0];
        b -= (j[1][1] * r[0] - j[0][1] * r[1]) / det;
        l -= (-j[1][0] * r[0] + j[0][0] * r[1]) / det;
    }
    x.rotor.beta = [b; 4];
    x.rotor.lambda[0] = l;
    let (_, out) = v.derivatives(&x, &u, env, &acc);
    let power = out.load_torque_nm * 27.0;
    x.engine = v.engine().steady_state(27.0, power);
    (x, v.engine().throttle_for_power_pct(power))
}

fn run(v: &Vehicle, az_deg: f64, t_end: f64) -> VehicleState {
    let env = Environment::sea_level();
    let (mut x, throttle) = initial(v, &env);
    let mut u = controls(52.0, 52.0);
    u.sticks.throttle = throttle;
    let mut acc = AccelEstimate::steady(&x.body);
    let dt = az_deg * DEG_TO_RAD / 27.0;
    let n = (t_end / dt).round() as usize;
    let dt = t_end / n as f64;
    v.step_n(&mut x, &u, &env, &mut acc, dt, n);
    x
}

/// Errors against the reference: velocities (m/s), rates (deg/s), attitudes (deg), coning and
/// the first-harmonic flapping of the individual blades (deg, max over blades), rotor speed (rad/s).
fn errors(x: &VehicleState, r: &VehicleState) -> [f64; 5] {
    let b = &x.body;
    let c = &r.body;
    let vel = [(b.u - c.u), (b.v - c.v), (b.w - c.w)]
        .iter()
        .fold(0.0f64, |m, e| m.max(e.abs()));
    let rate = [(b.p - c.p), (b.q - c.q), (b.r - c.r)]
        .iter()
        .fold(0.0f64, |m, e| m.max(e.abs()))
        * RAD_TO_DEG;
    let att = [(b.phi - c.phi), (b.theta - c.theta), (b.psi - c.psi)]
        .iter()
        .fold(0.0f64, |m, e| m.max(e.abs()))
        * RAD_TO_DEG;
    // Blade flap compared at the same time (same azimuth of blade 0 at t_end in both runs).
    let flap = (0..4)
        .map(|k| (x.rotor.beta[k] - r.rotor.beta[k]).abs())
        .fold(0.0, f64::max)
        * RAD_TO_DEG;
    let om = (x.engine.omega_rad_per_s - r.engine.omega_rad_per_s).abs();
    [vel, rate, att, flap, om]
}

#[test]
fn default_step_is_converged() {
    let v = Vehicle::new(&VehicleConfig::study()).unwrap();
    let t_end = 3.0;
    let reference = run(&v, 1.0, t_end);
    let az_default = DEFAULT_STEP_S * 27.0 * RAD_TO_DEG;
    let e = errors(&run(&v, az_default, t_end), &reference);
    // Tolerances: below what a controller or a plot can see after 3 s of an untrimmed free
    // response (the response itself: 3.4 m/s, 40 deg/s, 74 deg (yaw), 2 deg of flap,
    // 0.43 rad/s): 2 mm/s, 0.01 deg/s, 0.01 deg, 0.001 deg of blade flap, 1e-4 rad/s.
    assert!(
        e[0] < 2e-3 && e[1] < 1e-2 && e[2] < 1e-2 && e[3] < 1e-3 && e[4] < 1e-4,
        "{e:?}"
    );
}

/// The table of docs/airframe.md; slow in a debug build, so run on request:
/// `cargo test --release -p uh60 --test vehicle_step_convergence -- --ignored --nocapture`.
#[test]
#[ignore]
fn convergence_table() {
    let v = Vehicle::new(&VehicleConfig::study()).unwrap();
    let t_end = 3.0;
    let reference = run(&v, 1.0, t_end);
    let (x0, _) = initial(&v, &Environment::sea_level());
    println!(
        "response (reference - initial): {:?}",
        errors(&reference, &x0)
    );
    println!("az step deg | dt s | vel m/s | rate deg/s | att deg | flap deg | Omega rad/s");
    let mut last_att = 0.0;
    for az in [5.0, 10.0, 12.0, 15.0, 20.0, 30.0] {
        let e = errors(&run(&v, az, t_end), &reference);
        println!(
            "{az} | {:.5} | {:.2e} | {:.2e} | {:.2e} | {:.2e} | {:.2e}",
            az * DEG_TO_RAD / 27.0,
            e[0],
            e[1],
            e[2],
            e[3],
            e[4]
        );
        // Converging: the attitude error grows with the step.
        assert!(e[2] > last_att, "attitude error not monotonic at {az} deg");
        last_att = e[2];
    }
}
