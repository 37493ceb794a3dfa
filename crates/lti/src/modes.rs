//! Mode naming by the participation of named states: a documented heuristic, not a proof.
//!
//! States are recognised by name (see [`StateRole::from_name`]). The states' participation
//! factors are summed per family: rigid body, flapping, inflow, rotor speed / engine. The mode
//! takes the name of the family with the largest share, refined within it:
//! - flapping: coning (beta0), differential (betad), cyclic (beta1s, beta1c): regressing if the
//!   frequency is below the rotor speed (when known), progressive above it;
//! - rigid body, oscillatory: longitudinal (u w q theta) or lateral (v p r phi) by the larger share;
//!   longitudinal with u + theta dominating w + q: phugoid, otherwise pitch (short period);
//!   lateral with v + r dominating p + phi: Dutch roll, otherwise lateral phugoid / roll oscillation;
//! - rigid body, real: the single largest state: w heave, p roll subsidence, q pitch subsidence,
//!   r yaw subsidence, u surge, v sideslip; lateral roots slower than 0.3 rad/s with phi or r
//!   leading are the spiral; a mode of the heading and position states (kinematic integrators)
//!   with less than 5 % rigid-body participation is "neutral".
//!   A second family holding more than 30 % is added in parentheses, e.g. "flap regressing (body)".

use serde::{Deserialize, Serialize};

/// What a state is, from its name.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum StateRole {
    /// Forward (body x) velocity `u`.
    U,
    /// Lateral (body y) velocity `v`.
    V,
    /// Vertical (body z) velocity `w`.
    W,
    /// Roll rate `p`.
    P,
    /// Pitch rate `q`.
    Q,
    /// Yaw rate `r`.
    R,
    /// Roll attitude `phi`.
    Phi,
    /// Pitch attitude `theta`.
    Theta,
    /// Heading and inertial position: kinematic integrators, neutrally stable.
    Neutral,
    /// Collective flapping `beta0` (coning), and its rate.
    Coning,
    /// Cyclic flapping `beta1s`, `beta1c` (multi-blade coordinates), and their rates.
    Cyclic,
    /// Differential flapping `betad` of the four-bladed rotor, and its rate.
    Differential,
    /// Dynamic-inflow states `lambda0`, `lambda1s`, `lambda1c` (Pitt-Peters).
    Inflow,
    /// Rotor speed `omega`.
    RotorSpeed,
    /// Engine states: fuel flow `chi_f`, engine torque `q_e` (the pitch rate is `q` alone), `fuel`,
    /// `engine`.
    Engine,
    /// Any name not recognised: its participation forms the family "other".
    Other,
}

impl StateRole {
    /// Recognises the project's state names (`u`, `p`, `phi`, `beta1s_dot`, `lambda0`, `omega`, ...).
    pub fn from_name(name: &str) -> Self {
        let n = name.to_ascii_lowercase();
        let base = n.split(['_', '[']).next().unwrap_or("");
        match base {
            "u" => Self::U,
            "v" => Self::V,
            "w" => Self::W,
            "p" => Self::P,
            "q" if n == "q" || n.starts_with("q_radps") || n.starts_with("q_rad") => Self::Q,
            "r" => Self::R,
            "phi" => Self::Phi,
            "theta" => Self::Theta,
            "psi" | "x" | "y" | "z" | "north" | "east" | "down" => Self::Neutral,
            "beta0" => Self::Coning,
            "beta1s" | "beta1c" => Self::Cyclic,
            "betad" => Self::Differential,
            "lambda0" | "lambda1s" | "lambda1c" | "lambda" => Self::Inflow,
            "omega" => Self::RotorSpeed,
            "chi" | "q" | "fuel" | "engine" => Self::Engine,
            _ => Self::Other,
        }
    }
}

/// Extra knowledge for naming.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct ModeNaming {
    /// Rotor speed, rad/s: separates regressing from progressive flap modes.
    pub rotor_speed_rad_per_s: Option<f64>,
}

#[derive(Default)]
struct Shares {
    long_slow: f64, // u + theta
    long_fast: f64, // w + q
    lat_slow: f64,  // v + phi
    lat_fast: f64,  // p + r
    dutch: f64,     // v + r
    roll: f64,      // p + phi
    neutral: f64,
    coning: f64,
    cyclic: f64,
    differential: f64,
    inflow: f64,
    rotor_speed: f64,
    engine: f64,
    other: f64,
    per_role: Vec<(StateRole, f64)>,
}

/// Names one mode from its eigenvalue and the participation of each named state.
pub fn name_mode(
    re: f64,
    im: f64,
    participation: &[f64],
    state_names: &[&str],
    naming: &ModeNaming,
) -> String {
    let mut s = Shares::default();
    for (name, &p) in state_names.iter().zip(participation) {
        let role = StateRole::from_name(name);
        use StateRole::*;
        match role {
            U | Theta => s.long_slow += p,
            W | Q => s.long_fast += p,
            V | Phi => s.lat_slow += p,
            P | R => s.lat_fast += p,
            Neutral => s.neutral += p,
            Coning => s.coning += p,
            Cyclic => s.cyclic += p,
            Differential => s.differential += p,
            Inflow => s.inflow += p,
            RotorSpeed => s.rotor_speed += p,
            Engine => s.engine += p,
            Other => s.other += p,
        }
        if matches!(role, V | R) {
            s.dutch += p;
        }
        if matches!(role, P | Phi) {
            s.roll += p;
        }
        s.per_role.push((role, p));
    }
    let body = s.long_slow + s.long_fast + s.lat_slow + s.lat_fast + s.neutral;
    let flap = s.coning + s.cyclic + s.differential;
    let drive = s.rotor_speed + s.engine;
    let families = [
        ("body", body),
        ("flap", flap),
        ("inflow", s.inflow),
        ("rpm", drive),
        ("other", s.other),
    ];
    let (first, first_share) = families
        .iter()
        .copied()
        .max_by(|a, b| a.1.total_cmp(&b.1))
        .unwrap_or(("other", 0.0));
    let base = match first {
        "body" => body_name(re, im, &s),
        "flap" => flap_name(im, &s, naming),
        "inflow" => "inflow".to_string(),
        "rpm" => {
            if s.rotor_speed >= s.engine {
                "rotor speed (RPM)".to_string()
            } else {
                "engine".to_string()
            }
        }
        _ => "unnamed".to_string(),
    };
    let second = families
        .iter()
        .copied()
        .filter(|f| f.0 != first)
        .max_by(|a, b| a.1.total_cmp(&b.1));
    match second {
        Some((name, share)) if share > 0.3 && first_share > 0.0 => format!("{base} ({name})"),
        _ => base,
    }
}

fn flap_name(im: f64, s: &Shares, naming: &ModeNaming) -> String {
    if s.coning >= s.cyclic && s.coning >= s.differential {
        "flap coning".into()
    } else if s.differential >= s.cyclic {
        "flap differential".into()
    } else {
        match naming.rotor_speed_rad_per_s {
            Some(omega) if im.abs() < omega => "flap regressing".into(),
            Some(_) => "flap progressive".into(),
            None => "flap cyclic".into(),
        }
    }
}

fn body_name(re: f64, im: f64, s: &Shares) -> String {
    let wn = re.hypot(im);
    let rigid = s.long_slow + s.long_fast + s.lat_slow + s.lat_fast;
    // Heading and position integrate the motion of every slow mode (the spiral turns the heading,
    // heave changes the altitude): they name a mode only when the rigid-body states hardly take part.
    if s.neutral > rigid && rigid < 0.05 {
        return "neutral (heading / position)".into();
    }
    let longitudinal = s.long_slow + s.long_fast >= s.lat_slow + s.lat_fast;
    if im != 0.0 {
        return if longitudinal {
            if s.long_slow > s.long_fast {
                "phugoid".into()
            } else {
                "pitch (short period)".into()
            }
        } else if s.dutch > s.roll {
            "Dutch roll".into()
        } else if s.lat_slow > s.lat_fast {
            "lateral phugoid".into()
        } else {
            "roll oscillation".into()
        };
    }
    // Real root: the single most participating rigid-body state.
    use StateRole::*;
    let lead = s
        .per_role
        .iter()
        .filter(|(r, _)| matches!(r, U | V | W | P | Q | R | Phi | Theta))
        .max_by(|a, b| a.1.total_cmp(&b.1))
        .map(|x| x.0);
    match lead {
        Some(Phi | R) if wn < 0.3 => "spiral".into(),
        Some(W) => "heave".into(),
        Some(P) | Some(Phi) => "roll subsidence".into(),
        Some(Q) | Some(Theta) => "pitch subsidence".into(),
        Some(R) => "yaw subsidence".into(),
        Some(U) => "surge".into(),
        Some(V) => "sideslip".into(),
        _ => "unnamed".into(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn roles_from_names() {
        assert_eq!(StateRole::from_name("beta1s_dot"), StateRole::Cyclic);
        assert_eq!(StateRole::from_name("betad"), StateRole::Differential);
        assert_eq!(StateRole::from_name("q"), StateRole::Q);
        assert_eq!(StateRole::from_name("q_e"), StateRole::Engine);
        assert_eq!(StateRole::from_name("chi_f"), StateRole::Engine);
        assert_eq!(StateRole::from_name("omega"), StateRole::RotorSpeed);
        assert_eq!(StateRole::from_name("z_down"), StateRole::Neutral);
        assert_eq!(StateRole::from_name("lambda1c"), StateRole::Inflow);
    }

    #[test]
    fn names_follow_the_leading_states() {
        let names = [
            "u", "w", "q", "theta", "v", "p", "r", "phi", "beta1s", "beta1c", "beta0",
        ];
        let one = |i: usize| {
            let mut p = vec![0.0; names.len()];
            p[i] = 1.0;
            p
        };
        let n = ModeNaming {
            rotor_speed_rad_per_s: Some(27.0),
        };
        assert_eq!(name_mode(-0.5, 0.0, &one(1), &names, &n), "heave");
        assert_eq!(name_mode(-3.0, 0.0, &one(5), &names, &n), "roll subsidence");
        assert_eq!(name_mode(-0.05, 0.0, &one(7), &names, &n), "spiral");
        assert_eq!(
            name_mode(-10.0, 12.0, &one(8), &names, &n),
            "flap regressing"
        );
        assert_eq!(
            name_mode(-10.0, 50.0, &one(9), &names, &n),
            "flap progressive"
        );
        assert_eq!(name_mode(-10.0, 28.0, &one(10), &names, &n), "flap coning");
        let mut phugoid = vec![0.0; names.len()];
        phugoid[0] = 0.5;
        phugoid[3] = 0.4;
        phugoid[1] = 0.1;
        assert_eq!(name_mode(0.05, 0.3, &phugoid, &names, &n), "phugoid");
        let mut dutch = vec![0.0; names.len()];
        dutch[4] = 0.4;
        dutch[6] = 0.4;
        dutch[7] = 0.2;
        assert_eq!(name_mode(-0.2, 1.5, &dutch, &names, &n), "Dutch roll");
        let mut coupled = vec![0.0; names.len()];
        coupled[8] = 0.6;
        coupled[5] = 0.4;
        assert_eq!(
            name_mode(-8.0, 10.0, &coupled, &names, &n),
            "flap regressing (body)"
        );
    }
}
