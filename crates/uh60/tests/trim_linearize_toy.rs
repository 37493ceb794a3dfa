//! Trim and linearisation on a toy helicopter whose trim and Jacobian are known in closed form:
//! four individually integrated blades (spring-damper flapping forced by the blade pitch, with
//! gyroscopic terms), a thrust that tilts with the multi-blade flapping, a uniform-inflow
//! momentum law, a yaw moment from the pedal, and a three-state engine. It has the structure of
//! the vehicle (periodic individual blades, body frozen during the rotor solution) with none of
//! its detail, so the answers below come from the toy's equations, not from the code under test.

use std::f64::consts::PI;

use uh60::linearize::{linearize, LinearizeOptions};
use uh60::trim::model::*;
use uh60::trim::{trim, TrimOptions, TrimRequest};

const M: f64 = 8000.0;
const G: f64 = 9.80665;
const IXX: f64 = 10_000.0;
const IYY: f64 = 50_000.0;
const IZZ: f64 = 40_000.0;
const OMEGA0: f64 = 27.0;
const RADIUS: f64 = 8.18;
const RHO: f64 = 1.225;
const GAMMA: f64 = 8.0;
const NU2: f64 = 1.08;
const K_T: f64 = 5e5; // N/rad
const K_W: f64 = 2000.0; // N/(m/s)
const H_HUB: f64 = 2.0; // m
const K_HUB: f64 = 5e4; // N m/rad
const M0: f64 = 2e4; // N m, nose-up pitching moment to be trimmed
const C_P: f64 = 2e4;
const C_Q: f64 = 4e4;
const C_R: f64 = 3e4;
const K_PED: f64 = 2000.0; // N m / %
const Q0: f64 = 5000.0; // N m
const J: f64 = 1e4; // kg m^2
const K_E: f64 = 1e5; // N m per fuel unit

struct Toy;

fn mixer(u: &Inputs) -> (f64, f64, f64) {
    (
        0.05 + 0.25 * u.sticks.collective / 100.0,
        0.4 * (u.sticks.longitudinal - 50.0) / 100.0,
        0.3 * (u.sticks.lateral - 50.0) / 100.0,
    )
}

fn area() -> f64 {
    PI * RADIUS * RADIUS
}

impl FlightModel for Toy {
    fn derivatives(
        &self,
        x: &FlightState,
        u: &Inputs,
        _a: &Atmosphere,
        _acc: &HubAcceleration,
    ) -> (FlightState, Observed) {
        let b = &x.body;
        let omega = x.engine[OMEGA];
        let (theta0, theta1s, theta1c) = mixer(u);
        let lambda0 = x.rotor.lambda[0];
        let (p, q, r) = (b[P], b[Q], b[R]);
        let mut d = FlightState::default();
        // Blades.
        let mut beta1s = 0.0;
        let mut beta1c = 0.0;
        let beta0_dot = x.rotor.beta_dot.iter().sum::<f64>() / 4.0;
        for k in 0..4 {
            let psi_k = x.rotor.psi + k as f64 * PI / 2.0;
            let (s, c) = psi_k.sin_cos();
            let th = theta0 + theta1c * c + theta1s * s;
            let beta = x.rotor.beta[k];
            let beta_dot = x.rotor.beta_dot[k];
            d.rotor.beta[k] = beta_dot;
            d.rotor.beta_dot[k] = -NU2 * omega * omega * beta - GAMMA * omega / 8.0 * beta_dot
                + GAMMA * omega * omega / 8.0 * (th - 4.0 / 3.0 * lambda0)
                + 2.0 * omega * (p * c - q * s);
            beta1s += beta * s / 2.0;
            beta1c += beta * c / 2.0;
        }
        d.rotor.psi = omega;
        // Coning rate reduces the blade angle of attack (couples coning, inflow and heave).
        let thrust = K_T * (theta0 - lambda0 - 2.0 / 3.0 * beta0_dot / omega) + K_W * b[W];
        let ct = thrust / (RHO * area() * (omega * RADIUS).powi(2));
        d.rotor.lambda = [
            100.0 * (ct - 2.0 * lambda0 * lambda0.abs()),
            -10.0 * x.rotor.lambda[1],
            -10.0 * x.rotor.lambda[2],
        ];
        let q_rotor = thrust * lambda0 * RADIUS / 0.75 + Q0;
        // Body.
        let (fx, fy, fz) = (thrust * beta1c, -thrust * beta1s, -thrust);
        let l = -(H_HUB * thrust + K_HUB) * beta1s - C_P * p;
        let mm = -(H_HUB * thrust + K_HUB) * beta1c + M0 - C_Q * q;
        let n = q_rotor - K_PED * (u.sticks.pedal - 50.0) - C_R * r;
        let (sf, cf) = b[PHI].sin_cos();
        let (st, ct_) = b[THETA].sin_cos();
        let (sp, cp) = b[PSI].sin_cos();
        let (uu, v, w) = (b[U], b[V], b[W]);
        d.body[U] = fx / M - G * st - (q * w - r * v);
        d.body[V] = fy / M + G * sf * ct_ - (r * uu - p * w);
        d.body[W] = fz / M + G * cf * ct_ - (p * v - q * uu);
        d.body[P] = (l - (IZZ - IYY) * q * r) / IXX;
        d.body[Q] = (mm - (IXX - IZZ) * p * r) / IYY;
        d.body[R] = (n - (IYY - IXX) * p * q) / IZZ;
        d.body[PHI] = p + (q * sf + r * cf) * st / ct_;
        d.body[THETA] = q * cf - r * sf;
        d.body[PSI] = (q * sf + r * cf) / ct_;
        // Body to NED (3-2-1).
        let vn = ct_ * cp * uu + (sf * st * cp - cf * sp) * v + (cf * st * cp + sf * sp) * w;
        let ve = ct_ * sp * uu + (sf * st * sp + cf * cp) * v + (cf * st * sp - sf * cp) * w;
        let vd = -st * uu + sf * ct_ * v + cf * ct_ * w;
        d.body[NORTH] = vn;
        d.body[EAST] = ve;
        d.body[DOWN] = vd;
        // Engine.
        d.engine = [
            (x.engine[2] - q_rotor) / J,
            (0.01 * u.sticks.throttle - x.engine[1]) / 0.5,
            (K_E * x.engine[1] - x.engine[2]) / 0.2,
        ];
        let obs = Observed {
            theta0_rad: theta0,
            theta1s_rad: theta1s,
            theta1c_rad: theta1c,
            thrust_n: thrust,
            torque_nm: q_rotor,
            power_total_w: q_rotor * omega,
            ..Observed::default()
        };
        (d, obs)
    }
    fn nominal_rotor_speed_rad_per_s(&self) -> f64 {
        OMEGA0
    }
    fn engine_guess(&self) -> ([f64; 3], f64) {
        ([OMEGA0, 0.4, 4e4], 40.0)
    }
    fn gravity_m_per_s2(&self) -> f64 {
        G
    }
}

/// The toy's hover trim from its equations (independent of the solver).
struct HoverTrim {
    thrust: f64,
    beta1c: f64,
    theta: f64,
    lambda0: f64,
    coll: f64,
    long: f64,
    lat: f64,
    ped: f64,
    tht: f64,
}

fn hover_closed_form() -> HoverTrim {
    // beta1c = M0 / (h T + K), T = m g cos theta, tan theta = beta1c: fixed point (contraction).
    let mut beta1c = 0.0;
    let mut thrust = M * G;
    for _ in 0..100 {
        beta1c = M0 / (H_HUB * thrust + K_HUB);
        thrust = M * G / (1.0 + beta1c * beta1c).sqrt();
    }
    let theta = beta1c.atan();
    let ct = thrust / (RHO * area() * (OMEGA0 * RADIUS).powi(2));
    let lambda0 = (ct / 2.0).sqrt();
    let theta0 = thrust / K_T + lambda0;
    // Harmonic balance of the flap equation with beta1s = 0.
    let theta1c = 8.0 * (NU2 - 1.0) * beta1c / GAMMA;
    let theta1s = -beta1c;
    let q_rotor = thrust * lambda0 * RADIUS / 0.75 + Q0;
    HoverTrim {
        thrust,
        beta1c,
        theta,
        lambda0,
        coll: (theta0 - 0.05) / 0.25 * 100.0,
        long: 50.0 + theta1s / 0.4 * 100.0,
        lat: 50.0 + theta1c / 0.3 * 100.0,
        ped: 50.0 + q_rotor / K_PED,
        tht: 100.0 * q_rotor / K_E,
    }
}

#[test]
fn hover_trim_matches_the_closed_form() {
    let want = hover_closed_form();
    let res = trim(
        &Toy,
        &TrimRequest::level(0.0, 0.0, RADIUS),
        &TrimOptions::default(),
    )
    .unwrap();
    assert!(res.converged, "{}", res.message);
    // The residual tolerance (1e-3 m/s^2, 1e-3 rad/s^2) bounds the stick error through the toy's
    // control power: 1e-3 rad/s^2 * Iyy / ((hT+K) * 0.4/100 per %) ~ 1e-3 %; allow 0.01 %.
    assert!(
        (res.inputs.sticks.collective - want.coll).abs() < 0.01,
        "{} vs {}",
        res.inputs.sticks.collective,
        want.coll
    );
    assert!(
        (res.inputs.sticks.longitudinal - want.long).abs() < 0.01,
        "{} vs {}",
        res.inputs.sticks.longitudinal,
        want.long
    );
    assert!(
        (res.inputs.sticks.lateral - want.lat).abs() < 0.01,
        "{} vs {}",
        res.inputs.sticks.lateral,
        want.lat
    );
    assert!(
        (res.inputs.sticks.pedal - want.ped).abs() < 0.01,
        "{} vs {}",
        res.inputs.sticks.pedal,
        want.ped
    );
    // Engine equilibrium to 1e-5 relative per second on states of order 1: 0.01 % throttle.
    assert!(
        (res.inputs.sticks.throttle - want.tht).abs() < 0.01,
        "{} vs {}",
        res.inputs.sticks.throttle,
        want.tht
    );
    // 1e-3 m/s^2 of u_dot is 1e-4 rad of theta.
    assert!(
        (res.theta_rad - want.theta).abs() < 2e-4,
        "{} vs {}",
        res.theta_rad,
        want.theta
    );
    assert!(res.phi_rad.abs() < 2e-4);
    assert!((res.observed.thrust_n - want.thrust).abs() < 1e-3 * want.thrust);
    assert!((res.state.rotor.lambda[0] - want.lambda0).abs() < 1e-5);
    let (m, _) = uh60::mbc::blades_to_mbc(
        0.0,
        OMEGA0,
        &res.state.rotor.beta,
        &res.state.rotor.beta_dot,
    );
    assert!((m[uh60::mbc::BETA1C] - want.beta1c).abs() < 1e-4, "{m:?}");
    for r in &res.residual[..6] {
        assert!(r.abs() < 1e-3);
    }
}

#[test]
fn non_convergence_is_reported() {
    // A 1 rad/s turn at 20 m/s needs a load factor of 2.3: more thrust than full collective
    // gives (K_T * (0.3 - lambda0) ~ 1.2e5 N < 2.3 m g = 1.8e5 N). The toy cannot trim.
    let mut req = TrimRequest::level(20.0, 0.0, RADIUS);
    req.turn_rate_rad_per_s = 1.0;
    let res = trim(
        &Toy,
        &req,
        &TrimOptions {
            max_iterations: 5,
            ..TrimOptions::default()
        },
    );
    match res {
        Ok(r) => assert!(!r.converged && !r.message.is_empty(), "{r:?}"),
        Err(e) => assert!(!e.to_string().is_empty()),
    }
}

#[test]
fn linearisation_matches_the_toy_equations() {
    let res = trim(
        &Toy,
        &TrimRequest::level(0.0, 0.0, RADIUS),
        &TrimOptions::default(),
    )
    .unwrap();
    let lin = linearize(&Toy, &res, &LinearizeOptions::default()).unwrap();
    let a = |r: &str, c: &str| lin.full.a_by_name(r, c).unwrap();
    let w = OMEGA0;
    let t = res.observed.thrust_n;
    let close = |got: f64, want: f64, what: &str| {
        // Central differences on a model that is linear in the flap states: round-off and the
        // periodic-orbit tolerance only, 1e-4 relative (plus 1e-6 absolute for zero entries).
        assert!(
            (got - want).abs() < 1e-4 * want.abs() + 1e-6,
            "{what}: {got} vs {want}"
        );
    };
    // Multi-blade flap equations (Coriolis, centrifugal and aerodynamic terms).
    close(a("beta1c_dot", "beta1s_dot"), -2.0 * w, "Coriolis 1c");
    close(a("beta1s_dot", "beta1c_dot"), 2.0 * w, "Coriolis 1s");
    close(
        a("beta1c_dot", "beta1c"),
        -(NU2 - 1.0) * w * w,
        "1c stiffness",
    );
    close(
        a("beta1c_dot", "beta1s"),
        -GAMMA * w * w / 8.0,
        "1c aero coupling",
    );
    close(
        a("beta1s_dot", "beta1c"),
        GAMMA * w * w / 8.0,
        "1s aero coupling",
    );
    close(
        a("beta1c_dot", "beta1c_dot"),
        -GAMMA * w / 8.0,
        "1c damping",
    );
    close(
        a("betad_dot", "betad"),
        -NU2 * w * w,
        "differential stiffness",
    );
    close(a("beta0_dot", "beta0"), -NU2 * w * w, "coning stiffness");
    close(
        a("beta0_dot", "lambda0"),
        -GAMMA * w * w / 8.0 * 4.0 / 3.0,
        "inflow on coning",
    );
    close(a("beta1c_dot", "p"), 2.0 * w, "gyroscopic p");
    close(a("beta1s_dot", "q"), -2.0 * w, "gyroscopic q");
    close(a("beta1c", "beta1c_dot"), 1.0, "kinematics");
    // Body.
    close(
        a("q", "beta1c"),
        -(H_HUB * t + K_HUB) / IYY,
        "pitch moment from tilt",
    );
    close(a("u", "beta1c"), t / M, "thrust tilt");
    close(a("u", "theta"), -G * res.theta_rad.cos(), "gravity");
    close(a("w", "w"), -K_W / M, "heave damping");
    close(a("omega", "q_e"), 1.0 / J, "drive train");
    let b = lin.full.input_group("controls").unwrap();
    close(
        b.b[(lin.full.state_index("beta1c_dot").unwrap(), 0)],
        GAMMA * w * w / 8.0 * 0.3 / 100.0,
        "lateral cyclic",
    );

    // Reduced model: pitch damping = direct damping + quasi-steady flap lag from the gyroscopic
    // forcing, solved from the toy's harmonic-balance matrix.
    let k = nalgebra::Matrix2::new(
        (NU2 - 1.0) * w * w,
        GAMMA * w * w / 8.0,
        -GAMMA * w * w / 8.0,
        (NU2 - 1.0) * w * w,
    );
    let dbeta_dq = k
        .lu()
        .solve(&nalgebra::Vector2::new(0.0, -2.0 * w))
        .unwrap();
    let m_q = -C_Q / IYY - (H_HUB * t + K_HUB) / IYY * dbeta_dq[0];
    close(
        lin.reduced.a_by_name("q", "q").unwrap(),
        m_q,
        "reduced pitch damping",
    );
    assert_eq!(lin.reduced.n_states(), 8);
    assert_eq!(lin.reduced.input_group("controls").unwrap().inputs.len(), 4);
    assert_eq!(lin.reduced.c.nrows(), 6);

    // The differential flap mode is uncoupled: lambda = -gamma Omega/16 +- i Omega sqrt(nu^2 - gamma^2/256).
    let (re, im) = (-GAMMA * w / 16.0, w * (NU2 - GAMMA * GAMMA / 256.0).sqrt());
    let m = lin
        .modes
        .iter()
        .find(|m| m.name.starts_with("flap differential"))
        .unwrap_or_else(|| {
            panic!(
                "no differential flap mode in {:#?}",
                lin.modes
                    .iter()
                    .map(|m| (m.eigenvalue_re, m.eigenvalue_im, m.name.clone()))
                    .collect::<Vec<_>>()
            )
        });
    close(m.eigenvalue_re, re, "differential mode re");
    close(m.eigenvalue_im, im, "differential mode im");
    assert!(lin
        .modes
        .iter()
        .any(|m| m.name.starts_with("flap regressing")));
    assert!(lin
        .modes
        .iter()
        .any(|m| m.name.starts_with("flap progressive")));
    assert!(lin
        .modes
        .iter()
        .any(|m| m.name.starts_with("rotor speed") || m.name.starts_with("engine")));
    // JSON round trip of the whole linearisation.
    let text = lin.full.to_json().unwrap();
    assert_eq!(lti::LinearModel::from_json(&text).unwrap(), lin.full);
}
