//! The sliding section's radial motion while the span changes (`rotor/flap.rs`, module doc):
//! the Coriolis torque on the hub against the drive train's `dJ/dt Omega`, the flap equation's
//! `d/dt(I beta_dot)` term, and the sliding elements' radial velocity in the air. Each check
//! compares the rotor with the span moving against the same rotor at a constant span, with the
//! expected difference from the mass model (`morphing.rs`) or the element layout.

use uh60::loads::Vec3;
use uh60::rotor::isolated::steady_inputs;
use uh60::rotor::{BladeElements, MainRotor, RotorInputs, RotorState, SectionModel};
use uh60::units::FT_TO_M;
use uh60::vehicle::{
    AccelEstimate, Components, Controls, Environment, RotorModel, Vehicle, VehicleConfig,
    VehicleState,
};
use uh60::Sticks;

/// The 30 s morph's mean span rate, 4 ft / 30 s, m/s.
const R_DOT_30S: f64 = 4.0 * FT_TO_M / 30.0;

/// A rotor in vacuum (no aerodynamic load) and free fall (no weight) at constant Omega.
fn vacuum_inputs(rotor: &MainRotor, radius_m: f64, radius_dot_m_per_s: f64) -> RotorInputs {
    let mut u = steady_inputs(rotor, [0.0; 3], 0.1, 0.0, 0.0, radius_m);
    u.rho_kg_per_m3 = 0.0;
    u.hub_specific_force_body_m_per_s2 = Vec3::zeros();
    u.radius_dot_m_per_s = radius_dot_m_per_s;
    u
}

/// Component of a body-axes hub vector (moment or force) along the shaft's down axis (the shaft
/// tilted forward).
fn about_shaft_down(rotor: &MainRotor, m: &Vec3) -> f64 {
    let (s, c) = rotor.geometry().shaft_forward_tilt_rad.sin_cos();
    -s * m.x + c * m.z
}

#[test]
fn coriolis_torque_on_the_hub_is_the_drive_trains_dj_dt_omega() {
    let rotor = MainRotor::uh60a().unwrap();
    let omega = rotor.geometry().omega_nominal_rad_per_s;
    for radius_ft in [23.5, 26.83, 30.8] {
        let r = radius_ft * FT_TO_M;
        for r_dot in [R_DOT_30S, -R_DOT_30S, 0.5 * R_DOT_30S] {
            let out = rotor.evaluate(&RotorState::default(), &vacuum_inputs(&rotor, r, r_dot));
            // The drive train's -dJ/dt Omega (a central difference of J(R) over 1 mm, J from
            // the mass model): the hub must feel the same torque, opposing the rotation while
            // extending (a moment about the shaft's down axis, as the spin-up reaction J Omega_dot).
            let dj_dt = rotor.polar_inertia_rate_kg_m2_per_s(r, r_dot);
            let expected = dj_dt * omega;
            let m = about_shaft_down(&rotor, &out.hub_loads_body.moment_nm);
            eprintln!(
                "R {radius_ft} ft, R_dot {r_dot:+.4} m/s: {m:.2} N m vs dJ/dt Omega {expected:.2}"
            );
            // 1e-9: J(R) is quadratic, so the central difference is exact but for round-off
            // (eps J / h ~ 2e-9 kg m^2/m against dJ/dR ~ 3e3 kg m^2/m); the kinematics sum four
            // blades of a few hundred terms each (round-off ~1e-13 relative).
            assert!(
                (m - expected).abs() < 1e-9 * expected.abs(),
                "{m} vs {expected}"
            );
            assert!(m * r_dot > 0.0, "opposes the rotation while extending");
            // The four Coriolis forces cancel: no hub force (1e-9 of one blade's m_sl 2 R_dot
            // Omega, round-off of the sum) and no aerodynamic torque in vacuum.
            let one_blade = rotor.blade_properties(r).sliding_mass_kg * 2.0 * r_dot.abs() * omega;
            assert!(out.hub_loads_body.force_n.norm() < 1e-9 * one_blade);
            assert_eq!(out.torque_nm, 0.0);
        }
    }
}

#[test]
fn coriolis_impulse_of_a_whole_morph_is_omega_delta_j() {
    // Angular-momentum bookkeeping: over a whole smooth (cosine) morph at constant Omega the
    // hub's Coriolis torque integrates to Omega (J_end - J_start), J at the two spans from the
    // mass model. Simpson's rule over the profile R(t) = R0 + (R1 - R0)(1 - cos(pi t / T)) / 2
    // with its rate. Prints the mean and peak torques of the 30 / 60 / 90 s morphs.
    let rotor = MainRotor::uh60a().unwrap();
    let omega = rotor.geometry().omega_nominal_rad_per_s;
    let r0 = 26.8 * FT_TO_M;
    for (to_ft, label) in [(22.8, "retract"), (31.5, "extend")] {
        let r1 = to_ft * FT_TO_M;
        for duration_s in [30.0, 60.0, 90.0] {
            let n = 200;
            let torque = |k: usize| {
                let phase = std::f64::consts::PI * k as f64 / n as f64;
                let r = r0 + (r1 - r0) * 0.5 * (1.0 - phase.cos());
                let r_dot = (r1 - r0) * 0.5 * std::f64::consts::PI / duration_s * phase.sin();
                let out = rotor.evaluate(&RotorState::default(), &vacuum_inputs(&rotor, r, r_dot));
                about_shaft_down(&rotor, &out.hub_loads_body.moment_nm)
            };
            let dt = duration_s / n as f64;
            let mut impulse = 0.0;
            let mut peak: f64 = 0.0;
            for k in 0..=n {
                let w = if k == 0 || k == n {
                    1.0
                } else if k % 2 == 1 {
                    4.0
                } else {
                    2.0
                };
                let m = torque(k);
                peak = if m.abs() > peak.abs() { m } else { peak };
                impulse += w * m * dt / 3.0;
            }
            let expected = omega * (rotor.polar_inertia_kg_m2(r1) - rotor.polar_inertia_kg_m2(r0));
            eprintln!(
                "{label} {duration_s} s: mean {:.0} N m, peak {peak:.0} N m (impulse {impulse:.1} vs {expected:.1} N m s)",
                impulse / duration_s
            );
            // 1e-6: Simpson's rule on 200 intervals of a smooth integrand (a sine times a
            // linear function of the cosine) errs by ~(pi / 200)^4 / 180 ~ 3e-10 of it; the
            // torques themselves are exact to round-off (test above).
            assert!(
                (impulse - expected).abs() < 1e-6 * expected.abs(),
                "{impulse} vs {expected}"
            );
        }
    }
}

#[test]
fn flap_equation_carries_the_rate_of_the_flap_inertia() {
    // d/dt(I beta_dot) = ...: beta_ddot gains -I_dot (beta_dot - omega_h . e_t) / I with
    // I_dot = dI/dR R_dot (the Coriolis force of the sliding mass on the flapping blade and in
    // the turning shaft frame). Blade k at psi_b = k pi/2 from the tail: e_t = (0, 1, 0),
    // (1, 0, 0), (0, -1, 0), (-1, 0, 0) in shaft axes.
    let rotor = MainRotor::uh60a().unwrap();
    let r = 25.0 * FT_TO_M;
    let (p, q) = (0.05, -0.08);
    let x = RotorState {
        beta_dot: [0.3, -0.2, 0.1, 0.4],
        ..Default::default()
    };
    let h = 1e-3;
    let flap_i = |r: f64| rotor.blade_properties(r).flap_inertia_kg_m2;
    let i_beta = flap_i(r);
    let ct = rotor.geometry().shaft_forward_tilt_rad.cos();
    for r_dot in [R_DOT_30S, -2.0 * R_DOT_30S] {
        let mut u = vacuum_inputs(&rotor, r, 0.0);
        u.omega_body_rad_per_s = Vec3::new(p, q, 0.0);
        let still = rotor.evaluate(&x, &u);
        u.radius_dot_m_per_s = r_dot;
        let moving = rotor.evaluate(&x, &u);
        let i_dot = (flap_i(r + h) - flap_i(r - h)) / (2.0 * h) * r_dot;
        // Body rates in shaft axes: x_h = cos(tilt) p (r = 0), y_h = q.
        let w_t = [q, ct * p, -q, -ct * p];
        for (k, w_t) in w_t.iter().enumerate() {
            let extra = moving.state_dot.beta_dot[k] - still.state_dot.beta_dot[k];
            let expected = -i_dot * (x.beta_dot[k] - w_t) / i_beta;
            eprintln!("blade {k}: {extra:.6e} vs {expected:.6e} rad/s^2");
            // 1e-9: I(R) is quadratic (exact central difference); the difference of two flap
            // accelerations of ~1e0 rad/s^2 leaves ~1e-15 of round-off against ~1e-3.
            assert!(
                (extra - expected).abs() < 1e-9 * expected.abs(),
                "blade {k}: {extra} vs {expected}"
            );
        }
    }
}

#[test]
fn sliding_elements_move_radially_in_the_air() {
    // Drag only (lift slope 0, c_d 0.01), no inflow, hover, no weight, blade 0 flapped up by
    // beta: its elements' radial drag q c_d (-U_R) has the vertical component
    // -sin(beta) along the shaft's down axis. At a constant span U_R = 0 on the flapped blade in
    // hover; with R_dot the sliding elements see U_R = R_dot (an element across the junction
    // its sliding share of it), the fixed ones none. Nothing else changes along the shaft: the
    // Coriolis acceleration of the sliding mass is in the disk plane and does not move the flap.
    let base = MainRotor::uh60a().unwrap();
    let cfg = {
        let mut c = *base.config();
        c.section_model = SectionModel::LinearLift {
            lift_slope_per_rad: 0.0,
            cd0: 0.01,
        };
        c.inflow_dynamics = false;
        c
    };
    let rotor = base.with_config(cfg);
    let r = 27.5 * FT_TO_M;
    let beta = 0.1;
    let x = RotorState {
        beta: [beta, 0.0, 0.0, 0.0],
        ..Default::default()
    };
    let mut u = steady_inputs(&rotor, [0.0; 3], 0.1, 0.0, 0.0, r);
    u.hub_specific_force_body_m_per_s2 = Vec3::zeros();
    let still = rotor.evaluate(&x, &u);
    // A probe rate, well above the morphs' 0.04 m/s, to lift the change above round-off.
    let r_dot = 0.5;
    u.radius_dot_m_per_s = r_dot;
    let moving = rotor.evaluate(&x, &u);
    let el = BladeElements::layout(
        cfg.elements_per_blade,
        rotor.hinge_m(),
        r,
        cfg.tip_loss_factor,
        cfg.geometry,
        rotor.morphing_blade(),
    );
    let junction = rotor.morphing_blade().junction_m();
    let (sb, cb) = f64::sin_cos(beta);
    let omega = u.omega_rad_per_s;
    let mut expected = 0.0;
    let mut sliding = 0;
    let mut inner = rotor.morphing_blade().root_cutout_m();
    for i in 0..el.n {
        let outer = inner + el.dr_m[i];
        if outer <= junction {
            assert_eq!(el.sliding_share[i], 0.0, "fixed section element {i}");
        } else if inner >= junction {
            assert_eq!(el.sliding_share[i], 1.0, "sliding section element {i}");
            sliding += 1;
        } else {
            let share = (outer - junction) / el.dr_m[i];
            assert!(
                (el.sliding_share[i] - share).abs() < 1e-12,
                "element {i} across the junction"
            );
        }
        let u_r = r_dot * el.sliding_share[i];
        let u_t = omega * (rotor.hinge_m() + el.s_m[i] * cb);
        let u_tot = (u_t * u_t + u_r * u_r).sqrt();
        let f_radial = -0.5 * u.rho_kg_per_m3 * el.chord_m[i] * el.dr_m[i] * u_tot * 0.01 * u_r;
        expected += -sb * f_radial;
        inner = outer;
    }
    assert!(sliding > el.n / 2, "most of the span slides at 27.5 ft");
    let change = about_shaft_down(&rotor, &moving.hub_loads_body.force_n)
        - about_shaft_down(&rotor, &still.hub_loads_body.force_n);
    eprintln!("shaft force change {change:.6e} N vs {expected:.6e} N");
    // 1e-6: the force along the shaft holds the flapped blade's centrifugal and inertial
    // ~4e4 N, so the difference of two evaluations carries ~1e-11 N of round-off against the
    // ~3e-2 N expected; the element midpoint bounds above are only used to classify elements.
    assert!(
        (change - expected).abs() < 1e-6 * expected.abs(),
        "{change} vs {expected}"
    );
    assert!(
        expected > 0.0,
        "the outward-moving blade feels the air push it inward and down"
    );
}

#[test]
fn drive_train_and_airframe_share_the_coriolis_torque() {
    // In the vehicle: the span's rate slows the rotor by dJ/dt Omega / J_total (the drive
    // train) and gives the airframe the reaction of the same torque through the hub loads, so
    // that the rotor's angular momentum and the airframe's yaw moment stay in balance with the
    // engine's torque. Rotor and engine only, at rest, unflapped, Omega 27 rad/s, 25 ft.
    let mut cfg = VehicleConfig::study();
    cfg.components = Components {
        main_rotor: true,
        tail_rotor: false,
        fuselage: false,
        empennage: false,
        engine: true,
    };
    let v = Vehicle::new(&cfg).unwrap();
    let mut x = VehicleState::default();
    x.engine.omega_rad_per_s = 27.0;
    x.engine.engine_torque_nm = 3.0e4;
    x.engine.fuel_flow_kg_per_s = 0.05;
    let r = 25.0 * FT_TO_M;
    let env = Environment::sea_level();
    let acc = AccelEstimate::steady(&x.body);
    let controls = |r_dot: f64| Controls {
        sticks: Sticks::new(50.0, 50.0, 50.0, 50.0, 50.0),
        radius_m: r,
        radius_dot_m_per_s: r_dot,
    };
    let (_, still) = v.derivatives(&x, &controls(0.0), &env, &acc);
    let rotor = v.main_rotor();
    for r_dot in [R_DOT_30S, -R_DOT_30S] {
        let (_, moving) = v.derivatives(&x, &controls(r_dot), &env, &acc);
        let torque = rotor.polar_inertia_rate_kg_m2_per_s(r, r_dot) * x.engine.omega_rad_per_s;
        // The rotor's loads on the airframe, about the hub (the breakdown's are about the c.g.):
        // the sliding elements' radial flow changes the blades' radial forces by ~0.5 N, which
        // with cyclic pitch no longer cancel, and their moment arm to the c.g. would add ~0.2
        // N m of yaw that is not the Coriolis torque.
        let hub = v.hub_position_m();
        let about_hub = |l: &uh60::loads::Loads| l.moment_nm - hub.cross(&l.force_n);
        let yaw = about_shaft_down(rotor, &about_hub(&moving.loads.main_rotor))
            - about_shaft_down(rotor, &about_hub(&still.loads.main_rotor));
        let spin = (moving.rotor_speed_dot_rad_per_s2 - still.rotor_speed_dot_rad_per_s2)
            * v.drive_inertia_kg_m2(r);
        eprintln!("R_dot {r_dot:+.4}: airframe {yaw:.2} N m, drive train {spin:.2} N m, dJ/dt Omega {torque:.2}");
        // 1e-5: the radial flow changes the sections' dynamic pressure and sweep only to second
        // order, (U_R / U_T)^2 < 1e-7 on the sliding section (U_T > 119 m/s outboard of the
        // junction), of an aerodynamic torque ~3e4 N m: < 1e-5 of dJ/dt Omega ~ 2.9e3 N m.
        assert!(
            (yaw - torque).abs() < 1e-5 * torque.abs(),
            "{yaw} vs {torque}"
        );
        assert!(
            (spin + torque).abs() < 1e-5 * torque.abs(),
            "{spin} vs {torque}"
        );
    }
}
