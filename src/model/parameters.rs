//! Every parameter of a bearing run, declared once (docs/model.md §8, docs/interface.md).
//!
//! `parameter_table!` below is the one declaration of each parameter: its field of
//! [`Parameters`] with its default, its symbol, unit, allowed range and description, and its
//! FMU name. From it follow the struct and its [`Default`] (the paper's case of section 4 at
//! l = 120, docs/model.md §9), the validation of [`Parameters::validate`], the table
//! [`PARAMETERS`] that the FMU's variable list, the bearing's snapshot and the docs' tables
//! are made from, and the name of the FMU variable in every [`ParameterError`].
//!
//! Values are in the paper's dimensionless units except the SI scales, which are in SI
//! (docs/model.md §8). A parameter whose FMU value is in SI while the Rust value is
//! dimensionless (`initial_x` in units of the clearance c, `x0` in metres) says so by its
//! [`Scaling`].

use std::f64::consts::PI;
use std::fmt;

use super::asperity::AsperityContact;
use super::scales::Scales;

/// How a parameter's value is stored: all are carried as `f64` by the table.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Kind {
    /// A real number.
    Real,
    /// A count (FMI Integer).
    Count,
    /// true/false (1/0).
    Flag,
    /// One of the named choices, by index (FMI Integer).
    Choice(&'static [&'static str]),
}

/// How the FMU's SI value of a parameter follows from the Rust value: FMU value = factor ×
/// Rust value, the factor from the SI scales (docs/model.md §8).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Scaling {
    /// The same number on both sides.
    Same,
    /// A length in units of the clearance c; metres in the FMU.
    Clearance,
    /// A velocity in units of c·ν; m/s in the FMU.
    Velocity,
}

impl Scaling {
    /// The factor from the Rust value to the FMU value.
    pub fn factor(self, scales: &Scales) -> f64 {
        match self {
            Scaling::Same => 1.0,
            Scaling::Clearance => scales.clearance,
            Scaling::Velocity => scales.clearance * scales.frequency,
        }
    }

    /// The FMU's unit for a Rust value in `unit`.
    pub fn si_unit(self, unit: &'static str) -> &'static str {
        match self {
            Scaling::Same => unit,
            Scaling::Clearance => "m",
            Scaling::Velocity => "m/s",
        }
    }
}

/// One end of a [`Range`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Bound {
    /// The value may equal it.
    Closed(f64),
    /// The value must differ from it.
    Open(f64),
}

/// The values a parameter may take (always finite).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Range {
    /// The lower end.
    pub min: Bound,
    /// The upper end.
    pub max: Bound,
}

impl Range {
    /// [min, max].
    pub const fn closed(min: f64, max: f64) -> Range {
        Range {
            min: Bound::Closed(min),
            max: Bound::Closed(max),
        }
    }

    /// (min, max].
    pub const fn above(min: f64, max: f64) -> Range {
        Range {
            min: Bound::Open(min),
            max: Bound::Closed(max),
        }
    }

    /// (min, max).
    pub const fn open(min: f64, max: f64) -> Range {
        Range {
            min: Bound::Open(min),
            max: Bound::Open(max),
        }
    }

    /// Whether `value` is finite and inside.
    pub fn contains(&self, value: f64) -> bool {
        let low = match self.min {
            Bound::Closed(m) => value >= m,
            Bound::Open(m) => value > m,
        };
        let high = match self.max {
            Bound::Closed(m) => value <= m,
            Bound::Open(m) => value < m,
        };
        value.is_finite() && low && high
    }

    /// The range in interval notation, scaled by `factor` (for the FMU's units).
    pub fn describe(&self, factor: f64) -> String {
        let (open, low) = match self.min {
            Bound::Closed(m) => ('[', m),
            Bound::Open(m) => ('(', m),
        };
        let (close, high) = match self.max {
            Bound::Closed(m) => (']', m),
            Bound::Open(m) => (')', m),
        };
        format!(
            "{open}{}, {}{close}",
            format_number(low * factor),
            format_number(high * factor)
        )
    }
}

/// A number as the docs write it: shortest round-trip form, exponent for large and small.
pub fn format_number(v: f64) -> String {
    if v != 0.0 && (v.abs() >= 1e5 || v.abs() < 1e-3) {
        format!("{v:e}")
    } else {
        format!("{v}")
    }
}

/// What describes one parameter, from its declaration in `parameter_table!`.
#[derive(Debug, Clone, Copy)]
pub struct SpecInfo {
    /// The field of its struct ([`Parameters`] or [`super::design::Design`]).
    pub name: &'static str,
    /// The FMU variable, if the FMU exposes it (the number of shells is fixed by the bundle
    /// and some controls are for Rust users only).
    pub fmu_name: Option<&'static str>,
    /// The paper's symbol.
    pub symbol: &'static str,
    /// What it is, one sentence, with the paper's equation where there is one.
    pub description: &'static str,
    /// The kind of value.
    pub kind: Kind,
    /// The unit of the Rust value: "1" (dimensionless), "rad", "c" (units of the clearance
    /// scale), "c·ν", or an SI unit for the scales and the SI design.
    pub unit: &'static str,
    /// How the FMU's value follows from the Rust value.
    pub scaling: Scaling,
    /// The allowed values (Rust units).
    pub range: Range,
}

/// One parameter of a struct `T`: its description and how to read and write the field.
#[derive(Debug, Clone, Copy)]
pub struct ParameterSpec<T: 'static = Parameters> {
    /// What describes it.
    pub info: SpecInfo,
    /// Reads the field as a number.
    pub get: fn(&T) -> f64,
    /// Writes the field from a number (counts and flags are rounded, choices indexed).
    pub set: fn(&mut T, f64),
}

/// A spec reads as its description: `spec.name`, `spec.range`, `spec.expected(..)`.
impl<T> std::ops::Deref for ParameterSpec<T> {
    type Target = SpecInfo;
    fn deref(&self) -> &SpecInfo {
        &self.info
    }
}

/// Two specs are the same parameter when they name the same field.
impl PartialEq for SpecInfo {
    fn eq(&self, other: &Self) -> bool {
        self.name == other.name
    }
}

impl<T> PartialEq for ParameterSpec<T> {
    fn eq(&self, other: &Self) -> bool {
        self.info == other.info
    }
}

impl SpecInfo {
    /// The unit of the FMU's value.
    pub fn fmu_unit(&self) -> &'static str {
        self.scaling.si_unit(self.unit)
    }

    /// "a number in (0, 1e3]" or "an integer from 3 to 64", for error messages, in the
    /// units given by `factor` (1 for Rust units).
    pub fn expected(&self, factor: f64) -> String {
        let ends = |r: &Range| match (r.min, r.max) {
            (Bound::Closed(a) | Bound::Open(a), Bound::Closed(b) | Bound::Open(b)) => (a, b),
        };
        match self.kind {
            Kind::Real => format!("a number in {}", self.range.describe(factor)),
            Kind::Count => {
                let (a, b) = ends(&self.range);
                format!("an integer from {a} to {b}")
            }
            Kind::Flag => "0 (false) or 1 (true)".into(),
            Kind::Choice(names) => {
                let listed: Vec<String> = names
                    .iter()
                    .enumerate()
                    .map(|(i, n)| format!("{i} ({n})"))
                    .collect();
                format!("one of {}", listed.join(", "))
            }
        }
    }
}

/// The conversions between a field's type and the table's `f64`.
pub trait ParameterValue: Copy {
    /// The kind of the type.
    const KIND: Kind;
    /// As a number.
    fn to_number(self) -> f64;
    /// From a number (out-of-range numbers are caught by validation, which sees the number).
    fn from_number(v: f64) -> Self;
}

impl ParameterValue for f64 {
    const KIND: Kind = Kind::Real;
    fn to_number(self) -> f64 {
        self
    }
    fn from_number(v: f64) -> Self {
        v
    }
}

impl ParameterValue for usize {
    const KIND: Kind = Kind::Count;
    fn to_number(self) -> f64 {
        self as f64
    }
    fn from_number(v: f64) -> Self {
        // Saturating: NaN and negatives give 0, which no count's range admits.
        v.round() as usize
    }
}

impl ParameterValue for bool {
    const KIND: Kind = Kind::Flag;
    fn to_number(self) -> f64 {
        f64::from(u8::from(self))
    }
    fn from_number(v: f64) -> Self {
        v != 0.0
    }
}

/// `None` is carried as NaN.
impl ParameterValue for Option<f64> {
    const KIND: Kind = Kind::Real;
    fn to_number(self) -> f64 {
        self.unwrap_or(f64::NAN)
    }
    fn from_number(v: f64) -> Self {
        (!v.is_nan()).then_some(v)
    }
}

/// The linear solver of the Newton step.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum LinearSolver {
    /// The paper's method: banded LU of each shell's block and the Schur complement.
    #[default]
    BandedSchur,
    /// One dense LU (nalgebra) of the whole Jacobian: the baseline that shows what the
    /// structure is worth. Much slower; for benchmarks and checks.
    Dense,
}

impl LinearSolver {
    /// The names of the choices, by index.
    pub const NAMES: &'static [&'static str] = &["banded_schur", "dense"];
}

impl ParameterValue for LinearSolver {
    const KIND: Kind = Kind::Choice(LinearSolver::NAMES);
    fn to_number(self) -> f64 {
        match self {
            LinearSolver::BandedSchur => 0.0,
            LinearSolver::Dense => 1.0,
        }
    }
    fn from_number(v: f64) -> Self {
        if v == 1.0 {
            LinearSolver::Dense
        } else {
            LinearSolver::BandedSchur
        }
    }
}

/// Declares [`Parameters`], its [`Default`] and [`PARAMETERS`] from one line group per
/// parameter: `field: type = default, fmu name, symbol, unit, scaling, range, description`.
/// Declares a struct, its [`Default`] and its table of [`ParameterSpec`]s from one line group
/// per parameter: `field: type = default, fmu name, symbol, unit, scaling, range, description`.
macro_rules! parameter_table {
    (
        $(#[doc = $struct_doc:literal])*
        struct $name:ident, table $table:ident, default $default_doc:literal;
        $(
            $field:ident: $ty:ty = $default:expr,
            $fmu:expr, $symbol:literal, $unit:literal, $scaling:ident, $range:expr,
            $description:literal;
        )*
    ) => {
        $(#[doc = $struct_doc])*
        #[derive(Debug, Clone, PartialEq)]
        pub struct $name {
            $(
                #[doc = $description]
                #[doc = ""]
                #[doc = concat!("Symbol ", $symbol, ", unit ", $unit, ".")]
                pub $field: $ty,
            )*
        }

        impl Default for $name {
            #[doc = $default_doc]
            fn default() -> Self {
                $name { $($field: $default,)* }
            }
        }

        /// The table of every field, in declaration order (the order of the FMU's
        /// parameters and of the snapshot).
        pub const $table: &[ParameterSpec<$name>] = &[$(
            ParameterSpec {
                info: SpecInfo {
                    name: stringify!($field),
                    fmu_name: $fmu,
                    symbol: $symbol,
                    description: $description,
                    kind: <$ty as ParameterValue>::KIND,
                    unit: $unit,
                    scaling: Scaling::$scaling,
                    range: $range,
                },
                get: |p| ParameterValue::to_number(p.$field),
                set: |p, v| p.$field = ParameterValue::from_number(v),
            },
        )*];
    };
}

pub(crate) use parameter_table;

/// The largest number of shells: the active set keys a mode by one bit a contact in 64.
pub const MAX_SHELLS: usize = 64;
/// The smallest: the default arc 2π/N of a shell must stay below 0.99π.
pub const MIN_SHELLS: usize = 3;
/// The largest number of mesh intervals a shell. Above it the beam rows' round-off (terms of
/// size r/Δx³ that cancel) lifts the floor of Newton's updates past what the convergence test
/// accepts at the default tolerance: at J = 2000 the paper's case stalls at a scaled update
/// of 1.2e-7 in its 34th step, at 4000 in its 3rd. 1000 runs (tests/fmi_robustness.rs).
pub const MAX_INTERVALS: usize = 1000;
/// The most axial cells of the finite film: a shell block's band grows with them, its
/// factorisation's work with their square.
pub const MAX_AXIAL_CELLS: usize = 128;

parameter_table! {
    /// Everything that defines a bearing run (see the [module docs](self)). Each field's
    /// allowed range and unit are in [`PARAMETERS`] and in docs/interface.md.
    struct Parameters, table PARAMETERS,
        default "The paper's case (section 4) with l = 120 at the reference scales.";
    shells: usize = 4, None, "N", "1", Same,
        Range::closed(MIN_SHELLS as f64, MAX_SHELLS as f64),
        "N, the number of shells and springs (section 2); fixed when an FMU is bundled.";
    intervals: usize = 40, Some("intervals"), "J", "1", Same,
        Range::closed(4.0, MAX_INTERVALS as f64),
        "J, the mesh intervals on each shell (section 3; the paper uses 40).";
    bearing_number: f64 = 19.0, Some("Lambda"), "Λ", "1", Same, Range::closed(0.0, 1e3),
        "Λ = 6μUB/(p_a c²), the bearing number at the reference speed speed_ref (eq. (1)).";
    squeeze_number: f64 = 1.0, Some("sigma"), "σ", "1", Same, Range::closed(1e-3, 1e3),
        "σ = 12μB²ν/(p_a c²), the squeeze number (eq. (1)).";
    journal_coefficient: f64 = 40.0, Some("Gamma"), "Γ", "1", Same, Range::closed(1e-3, 1e5),
        "Γ = p_a B/(M c ν²), the journal coefficient of eqs. (3)-(4).";
    flexural_rigidity: f64 = 1.0, Some("r"), "r", "1", Same, Range::closed(1e-4, 1e4),
        "r = EIc/(p_a d B⁴), the flexural rigidity of a shell (eq. (2)).";
    curvature: f64 = 0.5, Some("kappa"), "κ", "1", Same, Range::closed(0.0, 10.0),
        "κ = B/R_P, the curvature of a shell, used in the beam equation (2) only.";
    shell_length: f64 = 3.0, Some("R"), "R", "1", Same, Range::closed(0.1, 100.0),
        "R = L/B, the arclength of a shell: the mesh runs from x = 0 to x = R.";
    spring_stiffness: f64 = 4.2, Some("c3"), "c₃", "1", Same, Range::closed(1e-3, 1e6),
        "c₃ = kc/(p_a B d), the spring stiffness (Hooke's law after eq. (5)).";
    step_height: f64 = 4.0, Some("s"), "s", "1", Same, Range::closed(0.0, 100.0),
        "s = S/c, the step height built into each overlap (eq. (12)).";
    mean_clearance: f64 = 4.0, Some("cM"), "c_M", "1", Same, Range::above(0.0, 1e3),
        "c_M = (D.C. + S)/(2c), the mean clearance (eq. (8)); more than s/2.";
    first_pivot_angle: f64 = 0.79, Some("theta1"), "θ¹", "rad", Same,
        Range::closed(-2.0 * PI, 2.0 * PI),
        "θ¹, the angle of the pivot of spring 1 from the load line.";
    alpha_over_beta: f64 = 0.43, Some("alpha_over_beta"), "α/β", "1", Same,
        Range::closed(0.01, 100.0),
        "α/β, the ratio of the angles of the spring's arms (paper: 0.43).";
    gamma_fraction: f64 = 0.44, Some("gamma_fraction"), "γ/(γ+δ)", "1", Same,
        Range::closed(0.05, 0.95),
        "γ/(γ+δ), the share of the shell arc ahead of the leading spring arm (paper: 0.44).";
    shell_arc: Option<f64> = None, Some("shell_arc"), "γ+δ", "rad", Same,
        Range::open(0.05, 0.99 * PI),
        "γ+δ, the angle a shell subtends; `None` (the FMU's default) is 2π/N, shells tiling the circle.";
    load_x: f64 = 0.0, None, "l_x", "1", Same, Range::closed(-1e6, 1e6),
        "l_x, the external load across the load line (eq. (3); the FMU's input load_x).";
    load_y: f64 = 120.0, None, "l", "1", Same, Range::closed(-1e6, 1e6),
        "l = W_L/(M c ν²), the external load along the load line (eq. (4); the FMU's input load_y).";
    time_step: f64 = 0.002, Some("dt"), "Δt", "1", Same, Range::closed(1e-6, 10.0),
        "Δt, the internal time step in units of 1/ν (paper: 0.002).";
    implicitness: f64 = 0.5, Some("implicitness"), "θ", "1", Same, Range::closed(0.5, 1.0),
        "The weight θ of the θ-method in scheme (15) and eqs. (16)-(17): 0.5 Crank-Nicolson, 1 backward Euler.";
    initial_x: f64 = 0.0, Some("x0"), "x_S(0)", "c", Clearance, Range::closed(-1e3, 1e3),
        "x_S at t = 0: the shaft centre's initial position across the load line.";
    initial_y: f64 = 0.0, Some("y0"), "y_S(0)", "c", Clearance, Range::closed(-1e3, 1e3),
        "y_S at t = 0: the shaft centre's initial position along the load line.";
    initial_u: f64 = 0.0, Some("vx0"), "u_S(0)", "c·ν", Velocity, Range::closed(-1e6, 1e6),
        "u_S = dx_S/dt at t = 0: the shaft centre's initial velocity across the load line.";
    initial_v: f64 = 0.0, Some("vy0"), "v_S(0)", "c·ν", Velocity, Range::closed(-1e6, 1e6),
        "v_S = dy_S/dt at t = 0: the shaft centre's initial velocity along the load line.";
    mesh_grading: f64 = 4.0, Some("mesh_grading"), "", "1", Same, Range::closed(1.0, 100.0),
        "The ratio of the first mesh interval (leading edge) to the last (trailing edge): the mesh clusters where the pressure has its boundary layer.";
    min_film_limit: f64 = 5e-6, Some("min_film_limit"), "", "m", Same,
        Range::closed(0.0, 1e-2),
        "The film thickness below which the film alarm is raised: 5 µm, the accepted minimum, whatever the scales (in metres, not in units of c, so that a choice of scale moves no alarm).";
    clearance_scale: f64 = 1e-5, Some("clearance_scale"), "c", "m", Same,
        Range::closed(1e-7, 1e-2),
        "c, the clearance scale: positions, films, gaps and deflections are in units of c.";
    length_scale: f64 = 0.01, Some("length_scale"), "B", "m", Same, Range::closed(1e-4, 10.0),
        "B, the length scale: arclength on a shell is in units of B.";
    ambient_pressure: f64 = 101_325.0, Some("ambient_pressure"), "p_a", "Pa", Same,
        Range::closed(1e2, 1e8),
        "p_a, the ambient pressure: pressure is in units of p_a.";
    frequency_scale: f64 = 500.0, Some("frequency_scale"), "ν", "Hz", Same,
        Range::closed(1e-2, 1e7),
        "ν, the frequency scale: time is in units of 1/ν.";
    axial_length: f64 = 0.03, Some("axial_length"), "d", "m", Same, Range::closed(1e-4, 10.0),
        "d, the axial length of the bearing: forces per unit axial length times d give newtons.";
    speed_ref: f64 = 9500.0, Some("speed_ref"), "ω_ref", "rad/s", Same,
        Range::closed(1e-3, 1e7),
        "ω_ref, the shaft speed at which the bearing number Λ holds.";
    journal_radius: f64 = 0.02, None, "R_j", "m", Same, Range::closed(1e-4, 10.0),
        "R_j, the journal's radius: the lever of the friction torque (the FMU's design quantity journal_radius, used with either design).";
    roughness: f64 = 3e-7, Some("roughness"), "σ_s", "m", Same, Range::closed(0.0, 1e-4),
        "σ_s = (σ₁² + σ₂²)^½, the composite RMS roughness of journal and shell: asperities touch where the film is thinner than 4σ_s (Greenwood–Williamson, docs/start-stop.md); 0 turns asperity contact off.";
    asperity_density: f64 = 2.5e9, Some("asperity_density"), "n", "1/m²", Same,
        Range::closed(0.0, 1e16),
        "n, the asperity summits per unit area (Greenwood–Williamson).";
    asperity_radius: f64 = 5e-5, Some("asperity_radius"), "β", "m", Same,
        Range::closed(1e-9, 1.0),
        "β, the radius of curvature of the asperity summits (Greenwood–Williamson).";
    contact_modulus: f64 = 4.5e9, Some("contact_modulus"), "E'", "Pa", Same,
        Range::closed(0.0, 1e13),
        "E' = [(1 − ν₁²)/E₁ + (1 − ν₂²)/E₂]⁻¹, the composite elastic modulus of the journal and the shell's surface (a polymer coating by default).";
    friction_coefficient: f64 = 0.2, Some("friction_coefficient"), "μ_f", "1", Same,
        Range::closed(0.0, 2.0),
        "μ_f, the Coulomb friction coefficient between the journal and the shells where asperities touch.";
    newton_tolerance: f64 = 1e-10, Some("newton_tolerance"), "", "1", Same,
        Range::closed(1e-14, 1e-3),
        "Newton stops when the largest update, relative to the unknown (or to 1 where the unknown is smaller), is below this.";
    max_newton_iterations: usize = 12, Some("max_newton_iterations"), "", "1", Same,
        Range::closed(1.0, 100.0),
        "Newton iterations allowed per solve before the step is cut.";
    max_active_set_passes: usize = 8, Some("max_active_set_passes"), "", "1", Same,
        Range::closed(1.0, 100.0),
        "Contact-mode sets tried per step (the active-set loop) before the step is cut.";
    max_step_cuts: usize = 10, Some("max_step_cuts"), "", "1", Same, Range::closed(0.0, 40.0),
        "How many times a failing step may be halved before it is given up.";
    contact_tolerance: f64 = 1e-9, Some("contact_tolerance"), "", "1", Same,
        Range::closed(0.0, 1e-3),
        "A closed contact whose force is below −tolerance opens; an open one whose gap is below −tolerance closes.";
    steady_velocity: f64 = 1e-4, None, "", "c·ν", Same, Range::above(0.0, 1.0),
        "The shaft is steady when both velocity components are below this (the paper's \"zero to four decimal places\").";
    reuse_jacobian: bool = true, None, "", "1", Same, Range::closed(0.0, 1.0),
        "Carry the factorised Jacobian over from step to step and iteration to iteration while Newton contracts by at least max_contraction (modified Newton); otherwise form it at every iteration.";
    max_contraction: f64 = 0.2, None, "", "1", Same, Range::open(0.0, 1.0),
        "With reuse_jacobian: renew the Jacobian when an update shrinks by less than this factor against the one before.";
    linear_solver: LinearSolver = LinearSolver::BandedSchur, None, "", "1", Same,
        Range::closed(0.0, 1.0),
        "How each Newton step's linear system is solved: the paper's banded Schur method, or one dense LU (the benchmark's baseline).";
    step_control: super::system::StepControl = super::system::StepControl::Fixed,
        Some("step_control"), "", "1", Same, Range::closed(0.0, 1.0),
        "How the internal steps are chosen: fixed (every step dt, the paper's method) or adaptive (steps error-controlled at `tolerance`, at most dt_max, contact changes located at a step's end, equal steps landing on each communication point).";
    tolerance: f64 = 1e-3, Some("tolerance"), "", "1", Same, Range::closed(1e-10, 1e-1),
        "Adaptive steps: the local error allowed in one step, relative and absolute: |error| ≤ tolerance·(1 + |value|) for every film storage σph and the shaft's position and velocity.";
    max_time_step: f64 = 0.1, Some("dt_max"), "", "1", Same, Range::closed(1e-6, 100.0),
        "Adaptive steps: the longest internal step, in units of 1/ν (dt bounds the first step and the first after the load or the speed changes, which have no error estimate).";
    couette_scheme: super::reynolds::CouetteScheme = super::reynolds::CouetteScheme::Upwind,
        Some("couette_scheme"), "", "1", Same, Range::closed(0.0, 1.0),
        "The Couette flux Λph of scheme (15) through an interval: upwind (the paper's, first order in the mesh) or second_order (the mean of its two nodes; not monotone where ΛΔx/(ph²) > 2).";
    film_model: super::finite_film::FilmModel = super::finite_film::FilmModel::Long,
        Some("film_model"), "", "1", Same, Range::closed(0.0, 1.0),
        "The film on each shell: long (the paper's infinitely long film, eq. (1) in x alone) or finite (eq. (1) in x and across the axial length d, the pressure ambient at the sides: side leakage; docs/model.md §10).";
    axial_cells: usize = 16, Some("axial_cells"), "M", "1", Same,
        Range::closed(2.0, MAX_AXIAL_CELLS as f64),
        "M, the finite volumes across the axial length (film_model = finite), graded towards the sides.";
    axial_grading: f64 = 4.0, Some("axial_grading"), "", "1", Same, Range::closed(1.0, 100.0),
        "How much finer the axial mesh is at the sides than in the middle (film_model = finite), where the pressure falls to ambient in a boundary layer: the middle interval over the outer ones as the axial cells grow (3.43 at 16 cells for 4).";
    tilt_x: f64 = 0.0, None, "τ_x", "1", Same, Range::closed(-1e3, 1e3),
        "τ_x = ψ_x B/c, the journal's tilt about the x axis as the film change per unit z (film_model = finite; the FMU's input tilt_x in rad).";
    tilt_y: f64 = 0.0, None, "τ_y", "1", Same, Range::closed(-1e3, 1e3),
        "τ_y = ψ_y B/c, the journal's tilt about the y axis (film_model = finite; the FMU's input tilt_y in rad).";
}

/// A parameter outside the range the model accepts.
#[derive(Debug, Clone, PartialEq)]
pub struct ParameterError {
    /// The parameter (its field, FMU name, unit and scaling).
    pub parameter: &'static SpecInfo,
    /// The value given, as a number in Rust units (counts and choices converted).
    pub value: f64,
    /// What was expected, in Rust units.
    pub expected: String,
}

impl ParameterError {
    /// The field of [`Parameters`].
    pub fn name(&self) -> &'static str {
        self.parameter.name
    }

    /// An error for `name` (a field in [`PARAMETERS`]) with `value` and `expected`.
    pub fn new(name: &str, value: f64, expected: impl Into<String>) -> ParameterError {
        ParameterError {
            parameter: &Parameters::spec(name).info,
            value,
            expected: expected.into(),
        }
    }
}

impl fmt::Display for ParameterError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "parameter `{}` = {} is not allowed: expected {}",
            self.parameter.name,
            format_number(self.value),
            self.expected
        )
    }
}

impl std::error::Error for ParameterError {}

impl Parameters {
    /// The fields that are SI scales (docs/model.md §8).
    pub const SCALES: [&'static str; 6] = [
        "clearance_scale",
        "length_scale",
        "ambient_pressure",
        "frequency_scale",
        "axial_length",
        "speed_ref",
    ];

    /// The paper's case with dimensionless load `l` along the line θ = 0.
    pub fn paper(load: f64) -> Self {
        Parameters {
            load_y: load,
            ..Parameters::default()
        }
    }

    /// The entry of [`PARAMETERS`] for field `name`. Panics for a name that is not a field.
    pub fn spec(name: &str) -> &'static ParameterSpec {
        PARAMETERS
            .iter()
            .find(|p| p.name == name)
            .unwrap_or_else(|| panic!("`{name}` is not a parameter"))
    }

    /// The entry of [`PARAMETERS`] whose FMU variable is `fmu_name`.
    pub fn by_fmu_name(fmu_name: &str) -> Option<&'static ParameterSpec> {
        PARAMETERS.iter().find(|p| p.fmu_name == Some(fmu_name))
    }

    /// (l_x, l_y).
    pub fn load(&self) -> [f64; 2] {
        [self.load_x, self.load_y]
    }

    /// (τ_x, τ_y), the journal's tilt in the model's units.
    pub fn tilt(&self) -> [f64; 2] {
        [self.tilt_x, self.tilt_y]
    }

    /// ζ = d/(2B): half the axial length in units of B, the finite film's half width.
    pub fn half_width(&self) -> f64 {
        0.5 * self.axial_length / self.length_scale
    }

    /// d/(2R_j), the bearing's length over its diameter.
    pub fn length_ratio(&self) -> f64 {
        0.5 * self.axial_length / self.journal_radius
    }

    /// The asperity contact law in the model's units (docs/start-stop.md §1): roughness
    /// σ_s/c, and the pressure coefficient K = (4/3) E' n β^½ σ_s^{3/2} in units of p_a.
    pub fn asperity_contact(&self) -> AsperityContact {
        AsperityContact {
            roughness: self.roughness / self.clearance_scale,
            pressure: 4.0 / 3.0
                * self.contact_modulus
                * self.asperity_density
                * self.asperity_radius.sqrt()
                * self.roughness.powf(1.5)
                / self.ambient_pressure,
        }
    }

    /// The SI scales.
    pub fn scales(&self) -> Scales {
        Scales {
            clearance: self.clearance_scale,
            length: self.length_scale,
            ambient_pressure: self.ambient_pressure,
            frequency: self.frequency_scale,
            axial_length: self.axial_length,
            speed_ref: self.speed_ref,
        }
    }

    /// Whether a film `min_film` thick (in units of c) is below `min_film_limit` (in
    /// metres): the film alarm. The limit is physical, so the comparison is made in SI.
    pub fn film_alarm(&self, min_film: f64) -> bool {
        self.scales().length_to_si(min_film) < self.min_film_limit
    }

    /// γ + δ, the angle one shell subtends.
    pub fn arc(&self) -> f64 {
        self.shell_arc
            .unwrap_or(2.0 * PI / self.shells.max(1) as f64)
    }

    /// Checks every field against its range in [`PARAMETERS`], then the rules that join
    /// several; the first violation is reported.
    pub fn validate(&self) -> Result<(), ParameterError> {
        // The SI scales first: the FMU states every other error in SI units made with them.
        let scales = PARAMETERS.iter().filter(|p| Self::SCALES.contains(&p.name));
        let others = PARAMETERS
            .iter()
            .filter(|p| !Self::SCALES.contains(&p.name));
        for spec in scales.chain(others) {
            let value = (spec.get)(self);
            // `shell_arc` = None (NaN in the table) means the default 2π/N.
            let value = if spec.name == "shell_arc" && value.is_nan() {
                self.arc()
            } else {
                value
            };
            let whole = match spec.kind {
                Kind::Real => true,
                Kind::Count | Kind::Flag | Kind::Choice(_) => value.fract() == 0.0,
            };
            let allowed = match spec.kind {
                Kind::Choice(names) => value >= 0.0 && (value as usize) < names.len(),
                _ => spec.range.contains(value),
            };
            if !(whole && allowed) {
                return Err(ParameterError {
                    parameter: &spec.info,
                    value,
                    expected: spec.expected(1.0),
                });
            }
        }
        if self.mean_clearance <= 0.5 * self.step_height {
            return Err(ParameterError::new(
                "mean_clearance",
                self.mean_clearance,
                format!(
                    "a number > step_height/2 = {} (the unloaded film c_M − s/2 at a trailing \
                     edge must be positive)",
                    0.5 * self.step_height
                ),
            ));
        }
        // x' = R γ/(γ+δ) must be a mesh node with at least two intervals on either side.
        let lead =
            super::mesh::contact_node(self.intervals, self.gamma_fraction, self.mesh_grading);
        if lead < 2 || self.intervals - lead.min(self.intervals) < 2 {
            return Err(ParameterError::new(
                "intervals",
                self.intervals as f64,
                format!(
                    "enough intervals for the spring contact x' = {} to be a mesh node with \
                     at least 2 intervals on either side (gamma_fraction = {})",
                    self.shell_length * self.gamma_fraction,
                    self.gamma_fraction
                ),
            ));
        }
        // The initial film must be positive everywhere; checked with the geometry by the
        // bearing, which knows the angles.
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn paper_defaults_are_valid() {
        assert_eq!(Parameters::default().validate(), Ok(()));
    }

    #[test]
    fn every_field_is_in_the_table_once_and_round_trips_through_it() {
        let mut names: Vec<&str> = PARAMETERS.iter().map(|p| p.name).collect();
        names.sort_unstable();
        names.dedup();
        assert_eq!(names.len(), PARAMETERS.len());
        let fmu: Vec<&str> = PARAMETERS.iter().filter_map(|p| p.fmu_name).collect();
        let mut sorted = fmu.clone();
        sorted.sort_unstable();
        sorted.dedup();
        assert_eq!(sorted.len(), fmu.len(), "an FMU name used twice");
        let defaults = Parameters::default();
        let mut copy = Parameters::default();
        for spec in PARAMETERS {
            (spec.set)(&mut copy, (spec.get)(&defaults));
        }
        assert_eq!(copy, defaults);
    }

    #[test]
    fn errors_name_the_parameter_its_value_and_range() {
        let p = Parameters {
            shells: 1,
            ..Parameters::default()
        };
        let e = p.validate().unwrap_err();
        assert_eq!(e.name(), "shells");
        assert_eq!(e.value, 1.0);
        assert!(e.to_string().contains("from 3 to 64"), "{e}");

        let p = Parameters {
            time_step: 0.0,
            ..Parameters::default()
        };
        assert_eq!(p.validate().unwrap_err().name(), "time_step");

        let p = Parameters {
            squeeze_number: f64::NAN,
            ..Parameters::default()
        };
        assert_eq!(p.validate().unwrap_err().name(), "squeeze_number");

        let p = Parameters {
            intervals: 5,
            ..Parameters::default()
        };
        let e = p.validate().unwrap_err();
        assert_eq!(e.name(), "intervals");
        assert!(e.to_string().contains("mesh node"), "{e}");

        let p = Parameters {
            load_x: f64::INFINITY,
            ..Parameters::default()
        };
        assert_eq!(p.validate().unwrap_err().name(), "load_x");

        let p = Parameters {
            mean_clearance: 2.0,
            ..Parameters::default()
        };
        assert_eq!(p.validate().unwrap_err().name(), "mean_clearance");
    }

    /// The alarm is at 5 µm whatever the clearance scale: 6 µm is above it, 4 µm below, at
    /// c = 10 µm (0.6 and 0.4 in units of c) and at c = 20 µm (0.3 and 0.2).
    #[test]
    fn the_film_alarm_is_at_five_micrometres_whatever_the_scales() {
        for c in [1e-5, 2e-5] {
            let p = Parameters {
                clearance_scale: c,
                ..Parameters::default()
            };
            assert!(!p.film_alarm(6e-6 / c), "c = {c}");
            assert!(p.film_alarm(4e-6 / c), "c = {c}");
        }
    }

    #[test]
    fn ranges_describe_their_ends() {
        assert_eq!(Range::above(0.0, 1e3).describe(1.0), "(0, 1000]");
        assert_eq!(Range::closed(1e-7, 1e-2).describe(1.0), "[1e-7, 0.01]");
        assert!(Range::open(0.0, 1.0).contains(0.5));
        assert!(!Range::open(0.0, 1.0).contains(1.0));
        assert!(!Range::closed(0.0, 1.0).contains(f64::NAN));
    }
}
