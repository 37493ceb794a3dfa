//! Closed-loop linear analysis: the controller (built on its own inversion model) closed around
//! a plant given as another 8-state reduced model, e.g. the vehicle linearised at another rotor
//! radius. The closed-loop matrix is the central-difference Jacobian of
//! `[plant dx; controller states]` about the plant's trim with the controller states at zero,
//! so the controller's small nonlinearities (the `cos(theta) cos(phi)` heave scaling, the
//! heading-frame ground speeds) enter linearised. The governor is left out (the reduced plant has
//! no rotor-speed state), and so are the states an option switches off (outer loop, PII).

use nalgebra::{Complex, DMatrix};

use crate::controller::{Controller, ControllerState, Inputs, Measurements, N_STATES};
use crate::gains::HeaveCompensator;
use crate::inversion::{InversionModel, Vector8};

/// The closed-loop matrix and the names of its states.
#[derive(Debug, Clone, PartialEq)]
pub struct ClosedLoop {
    pub a: DMatrix<f64>,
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
        inputs.trim.lateral_pct = trim[0];
        inputs.trim.longitudinal_pct = trim[1];
        inputs.trim.collective_pct = trim[2];
        inputs.trim.pedal_pct = trim[3];
        let ev = c.evaluate(&ControllerState::from_array(&s), &inputs);
        let st = ev.output.sticks_pct;
        let du = nalgebra::Vector4::new(
            st[0] - trim[0],
            st[1] - trim[1],
            st[2] - trim[2],
            st[3] - trim[3],
        );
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
