//! Closed-loop linear analysis: the controller (built on its own inversion model) closed around
//! a plant given as another 8-state reduced model, e.g. the vehicle linearised at another rotor
//! radius. The closed-loop matrix is the central-difference Jacobian of
//! `[plant dx; controller states]` about the plant's trim with the controller states at zero,
//! so the controller's small nonlinearities (the `cos(theta) cos(phi)` heave scaling, the
//! heading-frame ground speeds) enter linearised. The governor is left out (the reduced plant has
//! no rotor-speed state), and so are the states an option switches off (outer loop, PII).

use nalgebra::{Complex, DMatrix};

use crate::controller::{Controller, ControllerState, HeadingHold, Inputs, Measurements, N_STATES};
use crate::gains::HeaveCompensator;
use crate::inversion::{InversionModel, Vector8};
use crate::FcsError;
use controls::Sticks;

/// The closed-loop matrix and the names of its states.
#[derive(Debug, Clone, PartialEq)]
pub struct ClosedLoop {
    /// The closed-loop system matrix, n x n (the plant's 8 states, then the controller's).
    pub a: DMatrix<f64>,
    /// Names of its states: the plant's `u v w p q r phi theta`, then the controller states in
    /// the loop (`roll_ref`, `roll_ref_rate`, ... as [`crate::ControllerState`] names them).
    pub states: Vec<&'static str>,
}

const CONTROLLER_STATE_NAMES: [&str; N_STATES] = [
    "roll_ref",
    "roll_ref_rate",
    "pitch_ref",
    "pitch_ref_rate",
    "heave_ref",
    "yaw_ref",
    "vx_ref",
    "vy_ref",
    "roll_int",
    "pitch_int",
    "heave_int1",
    "heave_int2",
    "yaw_int",
    "vx_int",
    "vy_int",
    "governor_int",
];

/// Controller states in the closed loop for these options.
fn active_states(c: &Controller) -> Vec<usize> {
    let o = c.options();
    (0..N_STATES)
        .filter(|&i| match CONTROLLER_STATE_NAMES[i] {
            "governor_int" => false,
            "vx_ref" | "vy_ref" | "vx_int" | "vy_int" => o.outer_loop,
            "heave_int2" => o.heave == HeaveCompensator::Pii,
            _ => true,
        })
        .collect()
}

fn measurements(plant: &InversionModel, dx: &Vector8) -> Measurements {
    // Rotor speed is not a state of the reduced plant: the governor is left out of the closed loop.
    Measurements::of_reduced_state(&(plant.x_trim + dx), 0.0, 0.0, plant.radius_trim_m)
}

/// The closed loop of `controller` around `plant` (sticks unlimited: a small-perturbation
/// analysis). The plant's trim sticks are its model's control trim.
#[must_use]
pub fn closed_loop(controller: &Controller, plant: &InversionModel) -> ClosedLoop {
    let active = active_states(controller);
    let n = 8 + active.len();
    let trim = plant.controls_trim_pct;
    // Limits opened so that the linearisation never sees a clamp.
    let mut c = controller.clone();
    let mut opts = *c.options();
    opts.stick_min_pct = -1e9;
    opts.stick_max_pct = 1e9;
    opts.anti_windup = false;
    // Accepted by construction: the gains were validated when `controller` was built.
    let _ = c.set_tuning(*controller.gains(), opts);
    let f = |z: &[f64]| -> Vec<f64> {
        let dx = Vector8::from_column_slice(&z[..8]);
        let mut s = [0.0; N_STATES];
        for (k, &i) in active.iter().enumerate() {
            s[i] = z[8 + k];
        }
        let mut inputs = Inputs {
            measurements: measurements(plant, &dx),
            ..Inputs::default()
        };
        inputs.trim = Sticks::from_flight(trim.into(), 0.0);
        let ev = c.evaluate(&ControllerState::from_array(&s), &inputs);
        let du = ev.output.sticks_pct.flight_vector() - trim;
        let xdot = plant.a * dx + plant.b1 * du;
        let rates = ev.rates.to_array();
        xdot.iter()
            .copied()
            .chain(active.iter().map(|&i| rates[i]))
            .collect()
    };
    let base = vec![0.0; n];
    let mut a = DMatrix::zeros(n, n);
    for j in 0..n {
        // Steps of 1e-6 in SI units: the law is linear but for cos/sin terms of the attitude,
        // so the central difference's truncation error is ~1e-12 relative.
        let h = 1e-6;
        let mut zp = base.clone();
        let mut zm = base.clone();
        zp[j] += h;
        zm[j] -= h;
        let (fp, fm) = (f(&zp), f(&zm));
        for i in 0..n {
            a[(i, j)] = (fp[i] - fm[i]) / (2.0 * h);
        }
    }
    let mut states: Vec<&'static str> = crate::inversion::STATE_NAMES.to_vec();
    states.extend(active.iter().map(|&i| CONTROLLER_STATE_NAMES[i]));
    ClosedLoop { a, states }
}

impl ClosedLoop {
    /// Eigenvalues (real Schur form), sorted by real part then imaginary part.
    #[must_use]
    pub fn eigenvalues(&self) -> Vec<Complex<f64>> {
        let mut ev: Vec<Complex<f64>> = self.a.complex_eigenvalues().iter().copied().collect();
        ev.sort_by(|x, y| x.re.total_cmp(&y.re).then(x.im.total_cmp(&y.im)));
        ev
    }
}

// Command response: the controller as a linear system of its own, closed around a plant given as
// any `lti::LinearModel` (the vehicle's full 26-state linearisation or the 8-state reduced one),
// from the pilot's commands to the plant's outputs.

/// The measurements the law reads, in the order of [`LinearController`]'s measurement inputs,
/// named as the vehicle's linear model names its states and outputs.
pub const MEASUREMENT_NAMES: [&str; 14] = [
    "u",
    "v",
    "w",
    "p",
    "q",
    "r",
    "phi",
    "theta",
    "psi",
    "v_x_heading",
    "v_y_heading",
    "v_z_up",
    "altitude",
    "omega",
];

/// The pilot commands, increments from trim, in the order of the command inputs.
pub const COMMAND_NAMES: [&str; 6] = [
    "command.groundSpeed.longitudinal",
    "command.groundSpeed.lateral",
    "command.verticalSpeed",
    "command.yawRate",
    "command.phi",
    "command.theta",
];
const COMMAND_UNITS: [&str; 6] = ["m/s", "m/s", "m/s", "rad/s", "rad", "rad"];

/// The controller's outputs: the sticks and the throttle (%), named as the vehicle's linear
/// model names its control inputs.
pub const STICK_NAMES: [&str; 5] = ["lat", "long", "coll", "ped", "tht"];

/// Name of the closed loop's input group.
pub const COMMANDS_GROUP: &str = "commands";

/// The control law linearised about an operating point: `x_c' = A x_c + B_m dm + B_c c`,
/// `du = C x_c + D_m dm + D_c c` with `dm` the measurement increments ([`MEASUREMENT_NAMES`]),
/// `c` the commands ([`COMMAND_NAMES`]) and `du` the stick and throttle increments
/// ([`STICK_NAMES`]). Sticks unlimited and anti-windup off: a small-perturbation model.
#[derive(Debug, Clone, PartialEq)]
pub struct LinearController {
    /// Names of the controller states `x_c` (those of [`closed_loop`] plus `governor_int`).
    pub states: Vec<&'static str>,
    /// `A`, n_c x n_c.
    pub a: DMatrix<f64>,
    /// `B_m`, n_c x 14: from the measurement increments (SI units of [`MEASUREMENT_NAMES`]).
    pub b_meas: DMatrix<f64>,
    /// `B_c`, n_c x 6: from the commands (units of [`COMMAND_NAMES`]: m/s, rad/s, rad).
    pub b_cmd: DMatrix<f64>,
    /// `C`, 5 x n_c: stick and throttle increments (%) from the controller states.
    pub c: DMatrix<f64>,
    /// `D_m`, 5 x 14: stick and throttle increments (%) from the measurement increments.
    pub d_meas: DMatrix<f64>,
    /// `D_c`, 5 x 6: stick and throttle increments (%) from the commands.
    pub d_cmd: DMatrix<f64>,
}

/// Controller states of the linear controller: those of [`closed_loop`] plus the governor's.
fn linear_controller_states(c: &Controller) -> Vec<usize> {
    let mut s = active_states(c);
    s.push(CONTROLLER_STATE_NAMES.len() - 1);
    s
}

/// The measurements `trim + dm`; the radius is held at `radius_m`.
fn perturbed_measurements(trim: &Measurements, dm: &[f64]) -> Measurements {
    let f = [
        trim.u_m_per_s,
        trim.v_m_per_s,
        trim.w_m_per_s,
        trim.p_rad_per_s,
        trim.q_rad_per_s,
        trim.r_rad_per_s,
        trim.phi_rad,
        trim.theta_rad,
        trim.psi_rad,
        trim.ground_speed_longitudinal_m_per_s,
        trim.ground_speed_lateral_m_per_s,
        trim.ground_speed_vertical_m_per_s,
        trim.altitude_m,
        trim.omega_rad_per_s,
    ];
    let v: Vec<f64> = f.iter().zip(dm).map(|(a, b)| a + b).collect();
    Measurements {
        u_m_per_s: v[0],
        v_m_per_s: v[1],
        w_m_per_s: v[2],
        p_rad_per_s: v[3],
        q_rad_per_s: v[4],
        r_rad_per_s: v[5],
        phi_rad: v[6],
        theta_rad: v[7],
        psi_rad: v[8],
        ground_speed_longitudinal_m_per_s: v[9],
        ground_speed_lateral_m_per_s: v[10],
        ground_speed_vertical_m_per_s: v[11],
        altitude_m: v[12],
        omega_rad_per_s: v[13],
        radius_m: trim.radius_m,
        // The scheduling variable is held at trim: at the operating point the increments are
        // zero, so the model's change with airspeed does not enter the linearisation.
        airspeed_m_per_s: trim.airspeed_m_per_s,
    }
}

fn commands_of(c: &[f64]) -> crate::controller::Commands {
    crate::controller::Commands {
        ground_speed_longitudinal_m_per_s: c[0],
        ground_speed_lateral_m_per_s: c[1],
        vertical_speed_m_per_s: c[2],
        yaw_rate_rad_per_s: c[3],
        phi_rad: c[4],
        theta_rad: c[5],
    }
}

/// The law of `controller` linearised about `operating_point` (its measurements and trim
/// sticks; its commands are ignored: the linearisation is about zero commands). With
/// `heading_hold` the heading hold is engaged on the operating point's heading (as in flight
/// while the yaw-rate command is zero); without, it is off (as while a yaw rate is commanded).
#[must_use]
pub fn linear_controller(
    controller: &Controller,
    operating_point: &Inputs,
    heading_hold: bool,
) -> LinearController {
    let states = linear_controller_states(controller);
    let (ns, nm, nc, nu) = (
        states.len(),
        MEASUREMENT_NAMES.len(),
        COMMAND_NAMES.len(),
        STICK_NAMES.len(),
    );
    let c = unlimited(controller);
    let heading = HeadingHold {
        psi_hold_rad: operating_point.measurements.psi_rad,
        engaged: heading_hold,
    };
    let f = |z: &[f64]| -> Vec<f64> {
        let mut s = [0.0; N_STATES];
        for (k, &i) in states.iter().enumerate() {
            s[i] = z[k];
        }
        let inputs = Inputs {
            measurements: perturbed_measurements(&operating_point.measurements, &z[ns..ns + nm]),
            trim: operating_point.trim,
            trim_state: operating_point.trim_state,
            commands: commands_of(&z[ns + nm..]),
        };
        let ev = c.evaluate_with_heading(&ControllerState::from_array(&s), &heading, &inputs);
        let trim_sticks = operating_point.trim.into_array();
        let sticks = ev.output.sticks_pct.into_array();
        let rates = ev.rates.to_array();
        states
            .iter()
            .map(|&i| rates[i])
            .chain((0..nu).map(|j| sticks[j] - trim_sticks[j]))
            .collect()
    };
    let jac = central_jacobian(f, ns + nm + nc, ns + nu);
    LinearController {
        states: states.iter().map(|&i| CONTROLLER_STATE_NAMES[i]).collect(),
        a: jac.view((0, 0), (ns, ns)).into_owned(),
        b_meas: jac.view((0, ns), (ns, nm)).into_owned(),
        b_cmd: jac.view((0, ns + nm), (ns, nc)).into_owned(),
        c: jac.view((ns, 0), (nu, ns)).into_owned(),
        d_meas: jac.view((ns, ns), (nu, nm)).into_owned(),
        d_cmd: jac.view((ns, ns + nm), (nu, nc)).into_owned(),
    }
}

/// `controller` with the stick limits opened and anti-windup off.
fn unlimited(controller: &Controller) -> Controller {
    let mut c = controller.clone();
    let mut opts = *c.options();
    opts.stick_min_pct = -1e9;
    opts.stick_max_pct = 1e9;
    opts.anti_windup = false;
    // Accepted by construction: the gains were validated when `controller` was built.
    let _ = c.set_tuning(*controller.gains(), opts);
    c
}

/// Central-difference Jacobian of `f: R^n -> R^m` at zero. Steps of 1e-6 in SI units: the law is
/// linear but for cos/sin terms of the attitude (truncation error ~1e-12 relative).
fn central_jacobian(f: impl Fn(&[f64]) -> Vec<f64>, n: usize, m: usize) -> DMatrix<f64> {
    let h = 1e-6;
    let mut jac = DMatrix::zeros(m, n);
    for j in 0..n {
        let (mut zp, mut zm) = (vec![0.0; n], vec![0.0; n]);
        zp[j] = h;
        zm[j] = -h;
        let (fp, fm) = (f(&zp), f(&zm));
        for i in 0..m {
            jac[(i, j)] = (fp[i] - fm[i]) / (2.0 * h);
        }
    }
    jac
}

/// Where each measurement comes from in a plant model: a row of its outputs (C and the controls'
/// D), a state, or nowhere (held at its trim value, e.g. the rotor speed of the reduced model).
struct MeasurementMap {
    /// n_meas x n_states.
    c: DMatrix<f64>,
    /// n_meas x n_controls.
    d: DMatrix<f64>,
    trim: [f64; 14],
}

fn measurement_map(plant: &lti::LinearModel, controls: &lti::InputGroup) -> MeasurementMap {
    let (n, nu) = (plant.n_states(), controls.inputs.len());
    let op = &plant.operating_point;
    let mut map = MeasurementMap {
        c: DMatrix::zeros(MEASUREMENT_NAMES.len(), n),
        d: DMatrix::zeros(MEASUREMENT_NAMES.len(), nu),
        trim: [0.0; 14],
    };
    for (i, name) in MEASUREMENT_NAMES.iter().enumerate() {
        if let Ok(k) = plant.output_index(name) {
            map.c.set_row(i, &plant.c.row(k));
            map.d.set_row(i, &controls.d.row(k));
            map.trim[i] = op.output_trim.get(k).copied().unwrap_or(0.0);
        } else if let Ok(k) = plant.state_index(name) {
            map.c[(i, k)] = 1.0;
            map.trim[i] = op.state_trim.get(k).copied().unwrap_or(0.0);
        } else if let Some(j) = ["v_x_heading", "v_y_heading", "v_z_up"]
            .iter()
            .position(|g| g == name)
        {
            // A plant without ground-speed outputs: the rigid-body kinematics of its states.
            if let Some((row, value)) = kinematic_ground_speed(plant, j) {
                map.c.set_row(i, &row.transpose());
                map.trim[i] = value;
            }
        } else {
            // Not in this plant: held at the condition's value where it has one.
            let key = match *name {
                "altitude" => "altitude_m",
                "omega" => "omega_rad_per_s",
                _ => "",
            };
            map.trim[i] = op.conditions.get(key).copied().unwrap_or(0.0);
        }
    }
    map
}

/// Ground speed `j` (0 V_X, 1 V_Y, 2 V_Z up) of the heading frame from a plant's states u, v, w,
/// phi, theta: its row of C (central differences of the kinematics at trim) and trim value.
fn kinematic_ground_speed(
    plant: &lti::LinearModel,
    j: usize,
) -> Option<(nalgebra::DVector<f64>, f64)> {
    let names = ["u", "v", "w", "phi", "theta"];
    let idx: Vec<usize> = names
        .iter()
        .map(|n| plant.state_index(n).ok())
        .collect::<Option<_>>()?;
    let trim = &plant.operating_point.state_trim;
    let x0: Vec<f64> = idx
        .iter()
        .map(|&k| trim.get(k).copied().unwrap_or(0.0))
        .collect();
    let g = |x: &[f64]| -> f64 {
        let (vx, vy, vz) = crate::inversion::heading_frame_velocity(x[0], x[1], x[2], x[3], x[4]);
        [vx, vy, vz][j]
    };
    let mut row = nalgebra::DVector::zeros(plant.n_states());
    let h = 1e-6;
    for (m, &k) in idx.iter().enumerate() {
        let (mut xp, mut xm) = (x0.clone(), x0.clone());
        xp[m] += h;
        xm[m] -= h;
        row[k] = (g(&xp) - g(&xm)) / (2.0 * h);
    }
    Some((row, g(&x0)))
}

/// Column of each stick in the plant's control group (`None`: the plant has no such input, e.g.
/// the throttle of the reduced model; the controller's output there goes nowhere).
fn stick_columns(controls: &lti::InputGroup) -> Result<Vec<Option<usize>>, FcsError> {
    // Accepted names of each stick (as the inversion model accepts them), in STICK_NAMES order.
    const ALIASES: [&[&str]; 5] = [
        &["lat", "delta_lat", "stick.lateral"],
        &["long", "delta_long", "stick.longitudinal"],
        &["coll", "delta_coll", "stick.collective"],
        &["ped", "delta_ped", "pedal"],
        &["tht", "throttle"],
    ];
    let cols: Vec<Option<usize>> = ALIASES
        .iter()
        .map(|names| {
            controls
                .inputs
                .iter()
                .position(|s| names.contains(&s.name.as_str()))
        })
        .collect();
    if let Some(j) = cols[..4].iter().position(Option::is_none) {
        return Err(FcsError::ModelContent(format!(
            "plant input group '{}' has no input named {}",
            controls.name, STICK_NAMES[j]
        )));
    }
    Ok(cols)
}

/// The operating point the controller is linearised about: the plant's trim measurements and
/// control trims, the radius of the plant's condition, zero commands.
fn plant_operating_point(
    plant: &lti::LinearModel,
    controls: &lti::InputGroup,
    cols: &[Option<usize>],
    map: &MeasurementMap,
) -> Inputs {
    let t = map.trim;
    let stick = |j: usize| cols[j].map_or(0.0, |k| controls.trim[k]);
    let radius = plant
        .operating_point
        .conditions
        .get("radius_m")
        .copied()
        .unwrap_or(0.0);
    let at_zero = Measurements {
        radius_m: radius,
        ..Measurements::default()
    };
    let measurements = perturbed_measurements(&at_zero, &t);
    let m = &measurements;
    let trim_state = crate::controller::TrimState {
        u_m_per_s: m.u_m_per_s,
        v_m_per_s: m.v_m_per_s,
        w_m_per_s: m.w_m_per_s,
        p_rad_per_s: m.p_rad_per_s,
        q_rad_per_s: m.q_rad_per_s,
        r_rad_per_s: m.r_rad_per_s,
        phi_rad: m.phi_rad,
        theta_rad: m.theta_rad,
        radius_m: radius,
    };
    let measurements = Measurements {
        airspeed_m_per_s: (m.u_m_per_s.powi(2) + m.v_m_per_s.powi(2) + m.w_m_per_s.powi(2)).sqrt(),
        ..measurements
    };
    Inputs {
        measurements,
        trim_state,
        trim: Sticks::from_array(std::array::from_fn(stick)),
        commands: crate::controller::Commands::default(),
    }
}

/// The closed loop of `controller` around `plant` as a linear model from the pilot's commands
/// (input group [`COMMANDS_GROUP`], [`COMMAND_NAMES`]) to the plant's outputs; its states are the
/// plant's followed by the controller's (prefixed `fcs.`). The plant's control group `controls`
/// must hold `lat long coll ped` (and may hold `tht`); measurements the plant does not have are
/// held at trim. The plant's own D from the controls enters through the measurements
/// (`du = C_k x_c + D_m (C_m x + D_um du) + D_c c` is solved for `du`).
///
/// # Errors
/// [`FcsError::Model`] if `plant` is not a consistent linear model or has no `controls` group;
/// [`FcsError::ModelContent`] if that group lacks one of the four flight controls or the
/// direct feed-through loop `I - E D_m D_um` is singular.
pub fn command_response(
    controller: &Controller,
    plant: &lti::LinearModel,
    heading_hold: bool,
) -> Result<lti::LinearModel, FcsError> {
    plant.validate()?;
    let controls = plant.input_group(crate::inversion::CONTROLS_GROUP)?;
    let cols = stick_columns(controls)?;
    let map = measurement_map(plant, controls);
    let op = plant_operating_point(plant, controls, &cols, &map);
    let k = linear_controller(controller, &op, heading_hold);

    // Plant inputs from the controller's five outputs: E (n_controls x 5) picks the columns.
    let (n, nk, nu) = (plant.n_states(), k.states.len(), controls.inputs.len());
    let mut e = DMatrix::zeros(nu, STICK_NAMES.len());
    for (j, c) in cols.iter().enumerate() {
        if let Some(c) = c {
            e[(*c, j)] = 1.0;
        }
    }
    // du = (I - E D_m D_um)^-1 E (C_k x_c + D_m C_m x + D_c c).
    let loop_gain = DMatrix::identity(nu, nu) - &e * &k.d_meas * &map.d;
    let solve = loop_gain.lu().try_inverse().ok_or_else(|| {
        FcsError::ModelContent("the controller's direct feed-through loop is singular".into())
    })?;
    let g = &solve * &e;
    let du_x = &g * &k.d_meas * &map.c; // nu x n
    let du_k = &g * &k.c; // nu x nk
    let du_c = &g * &k.d_cmd; // nu x 6
    let m_x = &map.c + &map.d * &du_x; // measurements from x
    let m_k = &map.d * &du_k;
    let m_c = &map.d * &du_c;

    let mut a = DMatrix::zeros(n + nk, n + nk);
    a.view_mut((0, 0), (n, n))
        .copy_from(&(&plant.a + &controls.b * &du_x));
    a.view_mut((0, n), (n, nk))
        .copy_from(&(&controls.b * &du_k));
    a.view_mut((n, 0), (nk, n)).copy_from(&(&k.b_meas * &m_x));
    a.view_mut((n, n), (nk, nk))
        .copy_from(&(&k.a + &k.b_meas * &m_k));
    let mut b = DMatrix::zeros(n + nk, COMMAND_NAMES.len());
    b.view_mut((0, 0), (n, COMMAND_NAMES.len()))
        .copy_from(&(&controls.b * &du_c));
    b.view_mut((n, 0), (nk, COMMAND_NAMES.len()))
        .copy_from(&(&k.b_cmd + &k.b_meas * &m_c));
    let mut c = DMatrix::zeros(plant.n_outputs(), n + nk);
    c.view_mut((0, 0), (plant.n_outputs(), n))
        .copy_from(&(&plant.c + &controls.d * &du_x));
    c.view_mut((0, n), (plant.n_outputs(), nk))
        .copy_from(&(&controls.d * &du_k));
    let d = &controls.d * &du_c;

    let mut states = plant.states.clone();
    states.extend(
        k.states
            .iter()
            .map(|s| lti::Signal::new(format!("fcs.{s}"), "")),
    );
    let mut point = plant.operating_point.clone();
    point.state_trim.extend(std::iter::repeat_n(0.0, nk));
    point.description = format!(
        "{}; closed by the controller (inversion model: {}){}",
        point.description,
        controller.source().describe(),
        if heading_hold {
            ", heading hold engaged"
        } else {
            ""
        }
    );
    let model = lti::LinearModel::new(states, plant.outputs.clone(), a, c, point)?;
    Ok(model.with_input_group(lti::InputGroup {
        name: COMMANDS_GROUP.into(),
        inputs: COMMAND_NAMES
            .iter()
            .zip(COMMAND_UNITS)
            .map(|(n, u)| lti::Signal::new(*n, u))
            .collect(),
        trim: vec![0.0; COMMAND_NAMES.len()],
        b,
        d,
    })?)
}
