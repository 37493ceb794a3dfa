//! The main-rotor blade: the variable-span (telescoping) blade, geometry and mass as functions of
//! the current rotor radius `R_span`, or the UH-60A baseline blade ([`BladeKind`]).
//!
//! The baseline blade is the design's fixed-span limit, built from the same data by the same
//! code: GenHel's constant 1.73 ft chord from the root cut-out to the tip, GenHel's twist table,
//! the Davis (CR-166155) mass distribution without the morphing hardware, and one radius, GenHel's
//! 26.83 ft (its radius range is that single point: [`MorphingBlade::clamp_radius`] returns it for
//! any request and the vehicle takes a fixed-span rotor's radius input as not used, see
//! `crate::vehicle::Vehicle::clamp_radius`).
//!
//! Design (data: `data/project_morphing_blade.toml`, reasoning: `docs/morphing_blade.md`):
//! an inboard fixed section (a sleeve, chord 1.85 ft) from the root to the junction at 14.5 ft,
//! and one rigid sliding section (the baseline 1.73 ft chord outer blade with its swept tip)
//! that telescopes out of the sleeve. The sliding section runs on a helical track whose lead is
//! the linear twist rate, so the twist stays continuous at the junction, the twist rate is kept
//! on the whole exposed sliding part and the tip washout grows with span.
//!
//! Mass: the baseline blade's spanwise distribution (Davis, NASA CR-166155) with the part
//! outboard of the junction moving with the sliding section, plus the morphing hardware (about
//! 36 % of the blade). All integrals are kept about the flap hinge in two groups, fixed and
//! moving, so that the properties at any radius are a shift formula: O(1), no allocation.

use crate::data::{self, DataError};
use crate::units::{FT_TO_M, LB_TO_KG};

const PROJECT_MORPHING_BLADE: &str = include_str!("../data/project_morphing_blade.toml");
const FILE: &str = "project_morphing_blade.toml";
const PARAMS_FILE: &str = "uh60a_genhel_parameters.toml";
const DAVIS_FILE: &str = "blade_mass_stiffness_davis_cr166155_segments.csv";
const TWIST_FILE: &str = "main_rotor_twist_genhel.csv";

/// Which main-rotor blade a rotor is built with.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub enum BladeKind {
    /// The UH-60A baseline blade (GenHel's): 1.73 ft chord, GenHel twist, the Davis mass
    /// distribution (118.9 kg, M_beta 86.9 slug ft, I_beta 1514 slug ft^2), fixed 26.83 ft radius.
    Baseline,
    /// The project's variable-span blade, 22.8 to 31.5 ft (`docs/morphing_blade.md`).
    #[default]
    Morphing,
}

impl BladeKind {
    /// Both kinds, in the order of their FMI values.
    pub const ALL: [Self; 2] = [Self::Baseline, Self::Morphing];

    /// The value of the vehicle FMU's `rotor.blade` parameter (1 baseline, 2 morphing).
    #[must_use]
    pub const fn fmi_value(self) -> i32 {
        match self {
            Self::Baseline => 1,
            Self::Morphing => 2,
        }
    }

    /// The kind of an FMI `rotor.blade` value; `None` for any other value.
    #[must_use]
    pub fn from_fmi_value(value: i32) -> Option<Self> {
        Self::ALL.into_iter().find(|k| k.fmi_value() == value)
    }

    /// Short name as the command line takes it (`baseline`, `morphing`).
    #[must_use]
    pub const fn name(self) -> &'static str {
        match self {
            Self::Baseline => "baseline",
            Self::Morphing => "morphing",
        }
    }

    /// Name for reports.
    #[must_use]
    pub const fn description(self) -> &'static str {
        match self {
            Self::Baseline => "UH-60A baseline blade (GenHel: 1.73 ft chord, Davis mass, 26.83 ft)",
            Self::Morphing => {
                "variable-span blade (22.8-31.5 ft, 1.85 ft inboard sleeve, +36 % mass)"
            }
        }
    }
}

/// Mass properties of one blade (about the flap hinge unless named otherwise).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct BladeProperties {
    /// Mass of one blade with its morphing hardware, kg (the same at every span: the sliding
    /// section only moves).
    pub mass_kg: f64,
    /// First mass moment about the flap hinge (M_beta), kg m.
    pub first_moment_kg_m: f64,
    /// Flap inertia about the flap hinge (I_beta), kg m^2.
    pub flap_inertia_kg_m2: f64,
    /// Polar inertia of one blade about the shaft, kg m^2.
    pub polar_inertia_kg_m2: f64,
    /// Mass of the parts that move with the span (the sliding section with its hidden extension
    /// and root shoe), kg; zero for the baseline blade. They slide along the blade at R_dot.
    pub sliding_mass_kg: f64,
    /// First mass moment of those parts about the flap hinge at this span, kg m (their share of
    /// [`Self::first_moment_kg_m`]; d/dR of the flap inertia is twice it).
    pub sliding_first_moment_kg_m: f64,
}

/// Chord, built-in twist and airfoil mix of the blade section at one radius.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SectionGeometry {
    /// Local chord, m.
    pub chord_m: f64,
    /// Built-in twist, rad (zero at the root, as GenHel's collective reference).
    pub twist_rad: f64,
    /// Share of SC1094R8 in the section (0 = SC1095, 1 = SC1094R8; blended in transitions).
    pub w_sc1094r8: f64,
}

/// Mass, first and second moment about the hinge of a group of blade parts.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
struct MassGroup {
    m: f64,
    s: f64,
    i: f64,
}

impl MassGroup {
    fn add_strip(&mut self, hinge: f64, a: f64, b: f64, mu: f64) {
        if b <= a {
            return;
        }
        let (xa, xb) = (a - hinge, b - hinge);
        self.m += mu * (b - a);
        self.s += mu * (xb * xb - xa * xa) / 2.0;
        self.i += mu * (xb.powi(3) - xa.powi(3)) / 3.0;
    }

    fn add_point(&mut self, hinge: f64, r: f64, m: f64) {
        let x = r - hinge;
        self.m += m;
        self.s += m * x;
        self.i += m * x * x;
    }

    /// The same parts moved outboard by `d` (m).
    fn shifted(self, d: f64) -> Self {
        Self {
            m: self.m,
            s: self.s + self.m * d,
            i: self.i + 2.0 * d * self.s + d * d * self.m,
        }
    }

    fn plus(self, o: Self) -> Self {
        Self {
            m: self.m + o.m,
            s: self.s + o.s,
            i: self.i + o.i,
        }
    }

    fn properties(self, hinge: f64) -> BladeProperties {
        BladeProperties {
            mass_kg: self.m,
            first_moment_kg_m: self.s,
            flap_inertia_kg_m2: self.i,
            polar_inertia_kg_m2: self.i + 2.0 * hinge * self.s + hinge * hinge * self.m,
            sliding_mass_kg: 0.0,
            sliding_first_moment_kg_m: 0.0,
        }
    }
}

#[derive(serde::Deserialize)]
struct DesignFile {
    span: SpanSection,
    layout: LayoutSection,
    mass: MassSection,
}

#[derive(serde::Deserialize)]
struct SpanSection {
    radius_min_ft: f64,
    radius_max_ft: f64,
}

#[derive(serde::Deserialize)]
struct LayoutSection {
    junction_radius_ft: f64,
    fixed_section_chord_ft: f64,
    sliding_section_chord_ft: f64,
    sliding_section_length_ft: f64,
    minimum_engagement_ft: f64,
    linear_twist_from_x_seg: f64,
    linear_twist_to_x_seg: f64,
}

#[derive(serde::Deserialize)]
struct MassSection {
    hidden_extension_kg_per_m: f64,
    sleeve_reinforcement_kg_per_m: f64,
    sleeve_reinforcement_from_m: f64,
    junction_hardware_kg: f64,
    sliding_root_shoe_kg: f64,
    actuator_kg: f64,
    actuator_radius_m: f64,
}

#[derive(serde::Deserialize)]
struct ParamsFile {
    main_rotor: ParamsMainRotor,
}

#[derive(serde::Deserialize)]
struct ParamsMainRotor {
    radius_ft: f64,
    chord_ft: f64,
    flap_hinge_offset_ft: f64,
    spar_length_hinge_to_first_aero_section_ft: f64,
    airfoil_layout: AirfoilLayout,
}

#[derive(serde::Deserialize)]
struct AirfoilLayout {
    #[serde(rename = "r_over_R")]
    r_over_r: Vec<f64>,
    section: Vec<String>,
}

#[derive(serde::Deserialize)]
struct DavisRow {
    r_start_m: f64,
    r_end_m: f64,
    mass_kg_per_m: f64,
}

#[derive(serde::Deserialize)]
struct TwistRow {
    x_seg: f64,
    twist_deg_jgenhel: f64,
}

fn invalid(file: &'static str, reason: impl Into<String>) -> DataError {
    DataError::Invalid {
        file,
        reason: reason.into(),
    }
}

/// The variable-span blade, or the baseline blade as its fixed-span limit ([`BladeKind`]).
/// Construct once; every query is O(1) or O(stations) and allocates nothing.
#[derive(Debug, Clone)]
pub struct MorphingBlade {
    kind: BladeKind,
    hinge_m: f64,
    root_cutout_m: f64,
    baseline_radius_m: f64,
    radius_min_m: f64,
    radius_max_m: f64,
    junction_m: f64,
    chord_fixed_m: f64,
    chord_sliding_m: f64,
    sliding_length_m: f64,
    /// GenHel twist table (deg) on the uniform grid x_seg = k * twist_step.
    twist_table_deg: Vec<f64>,
    twist_step: f64,
    twist_rate_rad_per_m: f64,
    /// Airfoil layout stations (r/R at the baseline span) and SC1094R8 share there.
    layout_x: Vec<f64>,
    layout_w: Vec<f64>,
    fixed: MassGroup,
    moving: MassGroup,
    baseline: MassGroup,
}

/// Linear interpolation in (xs, ys), clamped at the ends. xs ascending.
fn interp_clamped(xs: &[f64], ys: &[f64], x: f64) -> f64 {
    if x <= xs[0] {
        return ys[0];
    }
    for k in 1..xs.len() {
        if x <= xs[k] {
            let f = (x - xs[k - 1]) / (xs[k] - xs[k - 1]);
            return ys[k - 1] + f * (ys[k] - ys[k - 1]);
        }
    }
    ys[ys.len() - 1]
}

impl MorphingBlade {
    /// The project's variable-span design on the UH-60A baseline data.
    pub fn uh60a() -> Result<Self, DataError> {
        Self::uh60a_of(BladeKind::Morphing)
    }

    /// The UH-60A baseline blade (GenHel's chord, twist and radius, Davis's mass distribution).
    pub fn uh60a_baseline() -> Result<Self, DataError> {
        Self::uh60a_of(BladeKind::Baseline)
    }

    /// The blade of the given kind from the shipped data.
    pub fn uh60a_of(kind: BladeKind) -> Result<Self, DataError> {
        let blade = Self::variable_span()?;
        Ok(match kind {
            BladeKind::Morphing => blade,
            BladeKind::Baseline => blade.fixed_at_baseline()?,
        })
    }

    /// The baseline blade from the variable-span one: the whole blade is the fixed section (the
    /// junction at the tip), with GenHel's chord, the Davis distribution alone (no morphing
    /// hardware), and the single radius of GenHel's data.
    fn fixed_at_baseline(self) -> Result<Self, DataError> {
        let params: ParamsFile = toml::from_str(data::UH60A_GENHEL_PARAMETERS)
            .map_err(|e| invalid(PARAMS_FILE, e.to_string()))?;
        let chord_m = params.main_rotor.chord_ft * FT_TO_M;
        let r0 = self.baseline_radius_m;
        Ok(Self {
            kind: BladeKind::Baseline,
            radius_min_m: r0,
            radius_max_m: r0,
            junction_m: r0,
            chord_fixed_m: chord_m,
            chord_sliding_m: chord_m,
            sliding_length_m: 0.0,
            fixed: self.baseline,
            moving: MassGroup::default(),
            ..self
        })
    }

    /// The variable-span design (`data/project_morphing_blade.toml`).
    fn variable_span() -> Result<Self, DataError> {
        let design: DesignFile =
            toml::from_str(PROJECT_MORPHING_BLADE).map_err(|e| invalid(FILE, e.to_string()))?;
        let params: ParamsFile = toml::from_str(data::UH60A_GENHEL_PARAMETERS)
            .map_err(|e| invalid(PARAMS_FILE, e.to_string()))?;
        let mr = params.main_rotor;
        let hinge_m = mr.flap_hinge_offset_ft * FT_TO_M;
        let baseline_radius_m = mr.radius_ft * FT_TO_M;
        let root_cutout_m =
            (mr.flap_hinge_offset_ft + mr.spar_length_hinge_to_first_aero_section_ft) * FT_TO_M;
        let l = &design.layout;
        let junction_m = l.junction_radius_ft * FT_TO_M;
        let sliding_length_m = l.sliding_section_length_ft * FT_TO_M;
        let radius_min_m = design.span.radius_min_ft * FT_TO_M;
        let radius_max_m = design.span.radius_max_ft * FT_TO_M;

        // Geometric consistency of the design: the sliding section must stay engaged at full
        // extension and its inner end must clear the root cut-out when fully retracted.
        let engagement = sliding_length_m - (radius_max_m - junction_m);
        if engagement + 1e-9 < l.minimum_engagement_ft * FT_TO_M {
            return Err(invalid(
                FILE,
                "sliding section too short for the engagement",
            ));
        }
        if radius_min_m - sliding_length_m < root_cutout_m {
            return Err(invalid(
                FILE,
                "retracted sliding section hits the root cut-out",
            ));
        }

        // Twist table (uniform x_seg grid).
        let mut xs = Vec::new();
        let mut twist_table_deg = Vec::new();
        for row in csv::Reader::from_reader(data::MAIN_ROTOR_TWIST_GENHEL.as_bytes())
            .deserialize::<TwistRow>()
        {
            let row = row.map_err(|e| invalid(TWIST_FILE, e.to_string()))?;
            xs.push(row.x_seg);
            twist_table_deg.push(row.twist_deg_jgenhel);
        }
        if xs.len() < 3 || xs[0] != 0.0 {
            return Err(invalid(TWIST_FILE, "table must start at x_seg = 0"));
        }
        let twist_step = xs[1] - xs[0];
        if xs
            .iter()
            .enumerate()
            .any(|(k, x)| (x - k as f64 * twist_step).abs() > 1e-9)
        {
            return Err(invalid(TWIST_FILE, "x_seg grid is not uniform"));
        }
        // Least-squares slope of the linear part (deg per unit x_seg).
        let pts: Vec<(f64, f64)> = xs
            .iter()
            .zip(&twist_table_deg)
            .filter(|(x, _)| {
                **x >= l.linear_twist_from_x_seg - 1e-9 && **x <= l.linear_twist_to_x_seg + 1e-9
            })
            .map(|(x, t)| (*x, *t))
            .collect();
        let n = pts.len() as f64;
        let mx = pts.iter().map(|p| p.0).sum::<f64>() / n;
        let my = pts.iter().map(|p| p.1).sum::<f64>() / n;
        let sxy: f64 = pts.iter().map(|p| (p.0 - mx) * (p.1 - my)).sum();
        let sxx: f64 = pts.iter().map(|p| (p.0 - mx) * (p.0 - mx)).sum();
        let slope_deg_per_x = sxy / sxx;
        let twist_rate_rad_per_m = slope_deg_per_x.to_radians() / baseline_radius_m;

        // Airfoil layout: SC1094R8 share 1 at stations whose section is SC1094R8 (with or
        // without tab), 0 otherwise, linear in between (the transition zones).
        let lay = &mr.airfoil_layout;
        if lay.r_over_r.len() != lay.section.len() || lay.r_over_r.is_empty() {
            return Err(invalid(
                PARAMS_FILE,
                "airfoil_layout lists differ in length",
            ));
        }
        let layout_x = lay.r_over_r.clone();
        let layout_w = lay
            .section
            .iter()
            .map(|s| if s.starts_with("SC1094R8") { 1.0 } else { 0.0 })
            .collect();

        // Mass groups.
        let mut fixed = MassGroup::default();
        let mut moving = MassGroup::default();
        let mut baseline = MassGroup::default();
        for row in
            csv::Reader::from_reader(data::BLADE_MASS_STIFFNESS_DAVIS_CR166155_SEGMENTS.as_bytes())
                .deserialize::<DavisRow>()
        {
            let row = row.map_err(|e| invalid(DAVIS_FILE, e.to_string()))?;
            let (a, b, mu) = (row.r_start_m, row.r_end_m, row.mass_kg_per_m);
            baseline.add_strip(hinge_m, a, b, mu);
            fixed.add_strip(hinge_m, a, b.min(junction_m), mu);
            moving.add_strip(hinge_m, a.max(junction_m), b, mu);
        }
        let ms = &design.mass;
        let sliding_inner_at_baseline = baseline_radius_m - sliding_length_m;
        moving.add_strip(
            hinge_m,
            sliding_inner_at_baseline,
            junction_m,
            ms.hidden_extension_kg_per_m,
        );
        moving.add_point(hinge_m, sliding_inner_at_baseline, ms.sliding_root_shoe_kg);
        fixed.add_strip(
            hinge_m,
            ms.sleeve_reinforcement_from_m,
            junction_m,
            ms.sleeve_reinforcement_kg_per_m,
        );
        fixed.add_point(hinge_m, junction_m, ms.junction_hardware_kg);
        fixed.add_point(hinge_m, ms.actuator_radius_m, ms.actuator_kg);

        Ok(Self {
            kind: BladeKind::Morphing,
            hinge_m,
            root_cutout_m,
            baseline_radius_m,
            radius_min_m,
            radius_max_m,
            junction_m,
            chord_fixed_m: l.fixed_section_chord_ft * FT_TO_M,
            chord_sliding_m: l.sliding_section_chord_ft * FT_TO_M,
            sliding_length_m,
            twist_table_deg,
            twist_step,
            twist_rate_rad_per_m,
            layout_x,
            layout_w,
            fixed,
            moving,
            baseline,
        })
    }

    /// Which blade this is.
    #[must_use]
    pub fn kind(&self) -> BladeKind {
        self.kind
    }

    /// Radius range (m) of the design (one point for the baseline blade).
    #[must_use]
    pub fn radius_range_m(&self) -> (f64, f64) {
        (self.radius_min_m, self.radius_max_m)
    }

    /// Baseline (GenHel) radius, m.
    #[must_use]
    pub fn baseline_radius_m(&self) -> f64 {
        self.baseline_radius_m
    }

    /// Flap hinge offset, m.
    #[must_use]
    pub fn hinge_m(&self) -> f64 {
        self.hinge_m
    }

    /// Start of the aerodynamic blade (GenHel e + SPAR), m.
    #[must_use]
    pub fn root_cutout_m(&self) -> f64 {
        self.root_cutout_m
    }

    /// Junction of fixed and sliding section, m.
    #[must_use]
    pub fn junction_m(&self) -> f64 {
        self.junction_m
    }

    /// Length of the sliding section, m.
    #[must_use]
    pub fn sliding_length_m(&self) -> f64 {
        self.sliding_length_m
    }

    /// Linear twist rate of the blade (and of the sliding section), rad/m (negative: washout).
    #[must_use]
    pub fn twist_rate_rad_per_m(&self) -> f64 {
        self.twist_rate_rad_per_m
    }

    /// The radius clamped to the design range, and whether it had to be clamped.
    #[must_use]
    pub fn clamp_radius(&self, radius_m: f64) -> (f64, bool) {
        if !radius_m.is_finite() {
            return (self.baseline_radius_m, true);
        }
        let c = radius_m.clamp(self.radius_min_m, self.radius_max_m);
        (c, c != radius_m)
    }

    /// Baseline GenHel twist (rad) at radius r of the baseline blade (x_seg = (r - e)/R0).
    fn baseline_twist_rad(&self, r_m: f64) -> f64 {
        let x = ((r_m - self.hinge_m) / self.baseline_radius_m).max(0.0);
        let n = self.twist_table_deg.len();
        let s = (x / self.twist_step).min((n - 1) as f64);
        let i = (s as usize).min(n - 2);
        let f = s - i as f64;
        let t = &self.twist_table_deg;
        (t[i] + f * (t[i + 1] - t[i])).to_radians()
    }

    /// Section at radius `r_m` when the rotor radius is `radius_m` (already clamped).
    #[must_use]
    pub fn section(&self, r_m: f64, radius_m: f64) -> SectionGeometry {
        let dr = radius_m - self.baseline_radius_m;
        if r_m <= self.junction_m {
            return SectionGeometry {
                chord_m: self.chord_fixed_m,
                twist_rad: self.baseline_twist_rad(r_m),
                w_sc1094r8: interp_clamped(
                    &self.layout_x,
                    &self.layout_w,
                    r_m / self.baseline_radius_m,
                ),
            };
        }
        // Station of this material point on the sliding section at the baseline span.
        let r0 = r_m - dr;
        let (twist0, w) = if r0 >= self.junction_m {
            (
                self.baseline_twist_rad(r0),
                interp_clamped(&self.layout_x, &self.layout_w, r0 / self.baseline_radius_m),
            )
        } else {
            // Hidden at the baseline span: the linear twist and the section at the junction
            // continue inward.
            (
                self.baseline_twist_rad(self.junction_m)
                    + self.twist_rate_rad_per_m * (r0 - self.junction_m),
                interp_clamped(
                    &self.layout_x,
                    &self.layout_w,
                    self.junction_m / self.baseline_radius_m,
                ),
            )
        };
        SectionGeometry {
            chord_m: self.chord_sliding_m,
            // The helical track turns the sliding section by rate x extension.
            twist_rad: twist0 + self.twist_rate_rad_per_m * dr,
            w_sc1094r8: w,
        }
    }

    /// Mean chord over the span [a, b] (m): exact across the fixed / sliding junction, so that
    /// an element straddling it carries the right area.
    #[must_use]
    pub fn mean_chord_m(&self, a: f64, b: f64) -> f64 {
        let j = self.junction_m;
        if b <= j {
            self.chord_fixed_m
        } else if a >= j {
            self.chord_sliding_m
        } else {
            (self.chord_fixed_m * (j - a) + self.chord_sliding_m * (b - j)) / (b - a)
        }
    }

    /// Mass properties of one morphing blade at rotor radius `radius_m` (clamped inside).
    #[must_use]
    pub fn properties(&self, radius_m: f64) -> BladeProperties {
        let (r, _) = self.clamp_radius(radius_m);
        let moving = self.moving.shifted(r - self.baseline_radius_m);
        BladeProperties {
            sliding_mass_kg: moving.m,
            sliding_first_moment_kg_m: moving.s,
            ..self.fixed.plus(moving).properties(self.hinge_m)
        }
    }

    /// Mass properties of the baseline (non-morphing) blade: the integrals of the Davis table.
    #[must_use]
    pub fn baseline_properties(&self) -> BladeProperties {
        self.baseline.properties(self.hinge_m)
    }

    /// Mass added by the morphing hardware, kg (independent of radius; zero for the baseline
    /// blade).
    #[must_use]
    pub fn added_mass_kg(&self) -> f64 {
        self.fixed.m + self.moving.m - self.baseline.m
    }
}

/// GenHel's blade weight (lb) for comparison with the Davis integral.
pub const GENHEL_BLADE_WEIGHT_LB: f64 = 256.9;

/// GenHel's blade weight in kg.
#[must_use]
pub fn genhel_blade_mass_kg() -> f64 {
    GENHEL_BLADE_WEIGHT_LB * LB_TO_KG
}
