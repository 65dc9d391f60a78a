//! The variable table: every FMU variable declared once, here (INTERFACE.md).
//!
//! modelDescription.xml (FMI 2.0.4 §2.2.7, `ModelVariables`; §2.2.8, `ModelStructure`) is
//! generated from this table, the getters and setters of [`super::instance`] dispatch on it,
//! and a test parses the generated XML back and compares it with it. The value reference of a
//! variable is its index in the table (unique over all types), so the order below is part of
//! the interface of one bundle; the GUID (see [`super::model_description::guid`]) changes
//! whenever the list does.
//!
//! The per-shell variables depend on the number of shells N and of film stations K, fixed
//! when the FMU is bundled (see [`super::bundle`]).

use crate::model::scales::Scales;
use crate::model::{Geometry, Parameters};

/// The FMI base type of a variable (the child element of `ScalarVariable`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum VarType {
    /// `<Real>`.
    Real,
    /// `<Integer>`.
    Integer,
    /// `<Boolean>`.
    Boolean,
}

/// A value of one of the three base types used by this FMU.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Scalar {
    /// An `fmi2Real`.
    Real(f64),
    /// An `fmi2Integer`.
    Integer(i32),
    /// An `fmi2Boolean`.
    Boolean(bool),
}

impl Scalar {
    /// The base type of the value.
    pub fn var_type(&self) -> VarType {
        match self {
            Scalar::Real(_) => VarType::Real,
            Scalar::Integer(_) => VarType::Integer,
            Scalar::Boolean(_) => VarType::Boolean,
        }
    }

    /// The value as written in a `start` attribute (Rust's shortest round-trip form for reals).
    pub fn to_xml(&self) -> String {
        match self {
            Scalar::Real(v) => format!("{v:?}"),
            Scalar::Integer(v) => v.to_string(),
            Scalar::Boolean(v) => v.to_string(),
        }
    }
}

/// `causality` (FMI 2.0.4 §2.2.7).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Causality {
    /// Set by the user before initialisation.
    Parameter,
    /// Set by the host before each step.
    Input,
    /// Computed by the FMU.
    Output,
}

impl Causality {
    /// The attribute value.
    pub fn as_str(&self) -> &'static str {
        match self {
            Causality::Parameter => "parameter",
            Causality::Input => "input",
            Causality::Output => "output",
        }
    }
}

/// `variability` (FMI 2.0.4 §2.2.7).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Variability {
    /// Never changes.
    Constant,
    /// Fixed after initialisation.
    Fixed,
    /// Changes only at communication points (Integer and Boolean outputs).
    Discrete,
    /// May change at any time.
    Continuous,
}

impl Variability {
    /// The attribute value.
    pub fn as_str(&self) -> &'static str {
        match self {
            Variability::Constant => "constant",
            Variability::Fixed => "fixed",
            Variability::Discrete => "discrete",
            Variability::Continuous => "continuous",
        }
    }
}

/// `initial` (FMI 2.0.4 §2.2.7); `None` where the standard forbids the attribute (inputs).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Initial {
    /// The start value is the value.
    Exact,
    /// Computed from the other variables during initialisation.
    Calculated,
}

impl Initial {
    /// The attribute value.
    pub fn as_str(&self) -> &'static str {
        match self {
            Initial::Exact => "exact",
            Initial::Calculated => "calculated",
        }
    }
}

/// The parameters of INTERFACE.md, plus the solver controls it invites.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Param {
    /// `Lambda`: Λ at `speed_ref` → [`Parameters::bearing_number`] (with the speed input).
    Lambda,
    /// `sigma` → [`Parameters::squeeze_number`].
    Sigma,
    /// `Gamma` → [`Parameters::journal_coefficient`].
    Gamma,
    /// `r` → [`Parameters::flexural_rigidity`].
    FlexuralRigidity,
    /// `kappa` → [`Parameters::curvature`].
    Kappa,
    /// `R` → [`Parameters::shell_length`].
    ShellLength,
    /// `c3` → [`Parameters::spring_stiffness`].
    C3,
    /// `s` → [`Parameters::step_height`].
    StepHeight,
    /// `cM` → [`Parameters::mean_clearance`].
    MeanClearance,
    /// `theta1` → [`Parameters::first_pivot_angle`].
    Theta1,
    /// `alpha_over_beta` → [`Parameters::alpha_over_beta`].
    AlphaOverBeta,
    /// `gamma_fraction` → [`Parameters::gamma_fraction`].
    GammaFraction,
    /// `shell_arc` → [`Parameters::shell_arc`].
    ShellArc,
    /// `clearance_scale`, c.
    ClearanceScale,
    /// `length_scale`, B.
    LengthScale,
    /// `ambient_pressure`, p_a.
    AmbientPressure,
    /// `frequency_scale`, ν.
    FrequencyScale,
    /// `axial_length`, d.
    AxialLength,
    /// `speed_ref`, ω_ref.
    SpeedRef,
    /// `intervals` → [`Parameters::intervals`].
    Intervals,
    /// `dt` → [`Parameters::time_step`].
    Dt,
    /// `implicitness` → [`Parameters::implicitness`].
    Implicitness,
    /// `min_film_limit`: the film below which `film_alarm` is raised.
    MinFilmLimit,
    /// `x0` → [`Parameters::initial_position`]`[0]`.
    X0,
    /// `y0` → [`Parameters::initial_position`]`[1]`.
    Y0,
    /// `vx0` → [`Parameters::initial_velocity`]`[0]`.
    Vx0,
    /// `vy0` → [`Parameters::initial_velocity`]`[1]`.
    Vy0,
    /// `mesh_grading` → [`Parameters::mesh_grading`].
    MeshGrading,
    /// `newton_tolerance` → `solver.newton_tolerance`.
    NewtonTolerance,
    /// `max_newton_iterations` → `solver.max_newton_iterations`.
    MaxNewtonIterations,
    /// `max_active_set_passes` → `solver.max_active_set_passes`.
    MaxActiveSetPasses,
    /// `max_step_cuts` → `solver.max_step_cuts`.
    MaxStepCuts,
    /// `contact_tolerance` → `solver.contact_tolerance`.
    ContactTolerance,
}

/// The inputs of INTERFACE.md.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Input {
    /// `speed`, ω \[rad/s\].
    Speed,
    /// `load_x` \[N\].
    LoadX,
    /// `load_y` \[N\].
    LoadY,
}

/// The bearing-wide outputs of INTERFACE.md.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Output {
    /// `x` \[m\].
    X,
    /// `y` \[m\].
    Y,
    /// `vx` \[m/s\].
    Vx,
    /// `vy` \[m/s\].
    Vy,
    /// `force_x` \[N\].
    ForceX,
    /// `force_y` \[N\].
    ForceY,
    /// `min_film` \[m\].
    MinFilm,
    /// `min_film_shell` (from 1).
    MinFilmShell,
    /// `min_film_angle` \[rad\].
    MinFilmAngle,
    /// `film_alarm`.
    FilmAlarm,
    /// `internal_steps`.
    InternalSteps,
    /// `newton_iterations`.
    NewtonIterations,
}

/// The per-shell outputs `shell[i].…` of INTERFACE.md.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ShellOutput {
    /// `force_x` \[N\].
    ForceX,
    /// `force_y` \[N\].
    ForceY,
    /// `min_film` \[m\].
    MinFilm,
    /// `f0` \[N\].
    F0,
    /// `f1` \[N\].
    F1,
    /// `f2` \[N\].
    F2,
    /// `f3` \[N\].
    F3,
    /// `spring_gap`, g₁ \[m\].
    SpringGap,
    /// `shell_gap`, g₃ \[m\].
    ShellGap,
    /// `spring_contact`.
    SpringContact,
    /// `shell_contact`.
    ShellContact,
}

/// The per-station outputs `shell[i].p[k]`, `.h[k]`, `.angle[k]`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum StationOutput {
    /// `p[k]` \[Pa\], absolute.
    Pressure,
    /// `h[k]` \[m\].
    Film,
    /// `angle[k]` \[rad\].
    Angle,
}

/// What a variable stands for; shells and stations are indexed from 0 here.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Quantity {
    /// A parameter.
    Parameter(Param),
    /// An input.
    Input(Input),
    /// A bearing-wide output.
    Output(Output),
    /// An output of one shell.
    Shell(usize, ShellOutput),
    /// An output at one film station of one shell.
    Station(usize, usize, StationOutput),
}

/// One row of the table: a `ScalarVariable` of modelDescription.xml.
#[derive(Debug, Clone, PartialEq)]
pub struct Variable {
    /// The structured name (`shell[2].p[7]`).
    pub name: String,
    /// The value reference (= index in the table).
    pub value_reference: u32,
    /// What it stands for.
    pub quantity: Quantity,
    /// Real, Integer or Boolean.
    pub var_type: VarType,
    /// Parameter, input or output.
    pub causality: Causality,
    /// Constant, fixed, discrete or continuous.
    pub variability: Variability,
    /// The `initial` attribute, where one is allowed.
    pub initial: Option<Initial>,
    /// The start value, where one is required.
    pub start: Option<Scalar>,
    /// The unit (a `UnitDefinitions` entry), for reals.
    pub unit: Option<&'static str>,
    /// The description.
    pub description: String,
}

/// A unit of [`UNITS`]: its name and SI base-unit exponents (kg, m, s, rad).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct UnitDef {
    /// The name used in `unit="…"`.
    pub name: &'static str,
    /// Exponent of kg.
    pub kg: i32,
    /// Exponent of m.
    pub m: i32,
    /// Exponent of s.
    pub s: i32,
    /// Exponent of rad.
    pub rad: i32,
}

/// Every unit used by the table (FMI 2.0.4 §2.2.2, `UnitDefinitions`). "1" is dimensionless.
pub const UNITS: &[UnitDef] = &[
    UnitDef {
        name: "1",
        kg: 0,
        m: 0,
        s: 0,
        rad: 0,
    },
    UnitDef {
        name: "m",
        kg: 0,
        m: 1,
        s: 0,
        rad: 0,
    },
    UnitDef {
        name: "m/s",
        kg: 0,
        m: 1,
        s: -1,
        rad: 0,
    },
    UnitDef {
        name: "N",
        kg: 1,
        m: 1,
        s: -2,
        rad: 0,
    },
    UnitDef {
        name: "Pa",
        kg: 1,
        m: -1,
        s: -2,
        rad: 0,
    },
    UnitDef {
        name: "Hz",
        kg: 0,
        m: 0,
        s: -1,
        rad: 0,
    },
    UnitDef {
        name: "rad",
        kg: 0,
        m: 0,
        s: 0,
        rad: 1,
    },
    UnitDef {
        name: "rad/s",
        kg: 0,
        m: 0,
        s: -1,
        rad: 1,
    },
];

/// The log categories declared in `LogCategories` (FMI 2.0.4 §2.2.4), in order.
pub const LOG_CATEGORIES: &[(&str, &str)] = &[
    (
        "logStatusError",
        "Errors: wrong calls, bad arguments, invalid parameters (always on)",
    ),
    (
        "logStatusDiscard",
        "Steps that could not be completed, and why (always on)",
    ),
    ("logStatusWarning", "Warnings"),
    (
        "logEvents",
        "Film alarm raised or cleared, contact modes changed",
    ),
    (
        "logSteps",
        "One line per fmi2DoStep: internal steps, Newton iterations",
    ),
    ("logCalls", "Every FMI function call"),
];

/// The default number of shells N (INTERFACE.md).
pub const DEFAULT_SHELLS: usize = 4;
/// The default number of film stations per shell K (INTERFACE.md).
pub const DEFAULT_STATIONS: usize = 21;
/// The smallest N a bundle accepts: the default `shell_arc` 2π/N must stay below 0.99π.
pub const MIN_SHELLS: usize = 3;
/// The largest N (the limit of [`Parameters::validate`]).
pub const MAX_SHELLS: usize = 64;
/// The smallest K: one station at each edge.
pub const MIN_STATIONS: usize = 2;
/// The largest K.
pub const MAX_STATIONS: usize = 10_000;

/// The whole variable list of one bundle (N shells, K stations).
#[derive(Debug, Clone, PartialEq)]
pub struct VariableTable {
    shells: usize,
    stations: usize,
    variables: Vec<Variable>,
}

/// The FMU name, type, unit, start and description of every parameter, in table order.
fn parameter_rows(shells: usize) -> Vec<(Param, &'static str, Scalar, &'static str, &'static str)> {
    use Param::*;
    use Scalar::{Integer as I, Real as F};
    let p = Parameters {
        shells,
        ..Parameters::default()
    };
    let s = Scales::default();
    vec![
        (
            Lambda,
            "Lambda",
            F(p.bearing_number),
            "1",
            "Bearing number at speed_ref, 6 mu U B/(p_a c^2) (eq. (1))",
        ),
        (
            Sigma,
            "sigma",
            F(p.squeeze_number),
            "1",
            "Squeeze number 12 mu B^2 nu/(p_a c^2) (eq. (1))",
        ),
        (
            Gamma,
            "Gamma",
            F(p.journal_coefficient),
            "1",
            "Journal coefficient p_a B/(M c nu^2) (eqs. (3), (4))",
        ),
        (
            FlexuralRigidity,
            "r",
            F(p.flexural_rigidity),
            "1",
            "Shell flexural rigidity E I c/(p_a d B^4) (eq. (2))",
        ),
        (
            Kappa,
            "kappa",
            F(p.curvature),
            "1",
            "Shell curvature B/R_P (eq. (2))",
        ),
        (ShellLength, "R", F(p.shell_length), "1", "Shell length L/B"),
        (
            C3,
            "c3",
            F(p.spring_stiffness),
            "1",
            "Spring stiffness k c/(p_a B d)",
        ),
        (
            StepHeight,
            "s",
            F(p.step_height),
            "1",
            "Step height S/c (eq. (12))",
        ),
        (
            MeanClearance,
            "cM",
            F(p.mean_clearance),
            "1",
            "Mean clearance (D.C. + S)/(2c) (eq. (8))",
        ),
        (
            Theta1,
            "theta1",
            F(p.first_pivot_angle),
            "rad",
            "Pivot angle of spring 1, from the load line",
        ),
        (
            AlphaOverBeta,
            "alpha_over_beta",
            F(p.alpha_over_beta),
            "1",
            "Ratio of the spring arm angles alpha/beta",
        ),
        (
            GammaFraction,
            "gamma_fraction",
            F(p.gamma_fraction),
            "1",
            "gamma/(gamma + delta): share of the shell arc ahead of the spring arm",
        ),
        (
            ShellArc,
            "shell_arc",
            F(p.arc()),
            "rad",
            "Angle subtended by one shell, gamma + delta (default 2 pi/N)",
        ),
        (
            ClearanceScale,
            "clearance_scale",
            F(s.clearance),
            "m",
            "Clearance scale c",
        ),
        (
            LengthScale,
            "length_scale",
            F(s.length),
            "m",
            "Length scale B",
        ),
        (
            AmbientPressure,
            "ambient_pressure",
            F(s.ambient_pressure),
            "Pa",
            "Ambient pressure p_a",
        ),
        (
            FrequencyScale,
            "frequency_scale",
            F(s.frequency),
            "Hz",
            "Frequency scale nu: time is in units of 1/nu",
        ),
        (
            AxialLength,
            "axial_length",
            F(s.axial_length),
            "m",
            "Axial length d of the bearing",
        ),
        (
            SpeedRef,
            "speed_ref",
            F(s.speed_ref),
            "rad/s",
            "Shaft speed at which Lambda holds",
        ),
        (
            Intervals,
            "intervals",
            I(p.intervals as i32),
            "",
            "Mesh intervals a shell, J",
        ),
        (
            Dt,
            "dt",
            F(p.time_step),
            "1",
            "Internal time step, dimensionless (in units of 1/nu)",
        ),
        (
            Implicitness,
            "implicitness",
            F(p.implicitness),
            "1",
            "Time weight of the theta-method (0.5 Crank-Nicolson, 1 backward Euler)",
        ),
        (
            MinFilmLimit,
            "min_film_limit",
            F(5e-6),
            "m",
            "Film thickness below which film_alarm is raised",
        ),
        (
            X0,
            "x0",
            F(s.length_to_si(p.initial_position[0])),
            "m",
            "Initial shaft centre, x",
        ),
        (
            Y0,
            "y0",
            F(s.length_to_si(p.initial_position[1])),
            "m",
            "Initial shaft centre, y (along the load)",
        ),
        (
            Vx0,
            "vx0",
            F(s.velocity_to_si(p.initial_velocity[0])),
            "m/s",
            "Initial shaft velocity, x",
        ),
        (
            Vy0,
            "vy0",
            F(s.velocity_to_si(p.initial_velocity[1])),
            "m/s",
            "Initial shaft velocity, y",
        ),
        (
            MeshGrading,
            "mesh_grading",
            F(p.mesh_grading),
            "1",
            "Ratio of the first to the last mesh interval (clustering to the trailing edge)",
        ),
        (
            NewtonTolerance,
            "newton_tolerance",
            F(p.solver.newton_tolerance),
            "1",
            "Newton stops when the largest relative update is below this",
        ),
        (
            MaxNewtonIterations,
            "max_newton_iterations",
            I(p.solver.max_newton_iterations as i32),
            "",
            "Newton iterations allowed per solve before the step is cut",
        ),
        (
            MaxActiveSetPasses,
            "max_active_set_passes",
            I(p.solver.max_active_set_passes as i32),
            "",
            "Contact-mode passes per step before the step is cut",
        ),
        (
            MaxStepCuts,
            "max_step_cuts",
            I(p.solver.max_step_cuts as i32),
            "",
            "Halvings of a failing step before it is given up",
        ),
        (
            ContactTolerance,
            "contact_tolerance",
            F(p.solver.contact_tolerance),
            "1",
            "Tolerance on contact forces and gaps of the active set (dimensionless)",
        ),
    ]
}

/// The FMU name of the parameter or input behind a [`Parameters`] field (the `name` of a
/// [`crate::ParameterError`]), so that errors speak the user's language.
pub fn fmu_name_of_field(field: &str) -> Option<&'static str> {
    Some(match field {
        "shells" => "(bundle) shells",
        "intervals" => "intervals",
        "bearing_number" => "Lambda (with speed)",
        "squeeze_number" => "sigma",
        "journal_coefficient" => "Gamma",
        "flexural_rigidity" => "r",
        "curvature" => "kappa",
        "shell_length" => "R",
        "spring_stiffness" => "c3",
        "step_height" => "s",
        "mean_clearance" => "cM",
        "first_pivot_angle" => "theta1",
        "alpha_over_beta" => "alpha_over_beta",
        "gamma_fraction" => "gamma_fraction",
        "shell_arc" => "shell_arc",
        "load.x" => "load_x",
        "load.y" => "load_y",
        "time_step" => "dt",
        "implicitness" => "implicitness",
        "initial_position.x" => "x0",
        "initial_position.y" => "y0",
        "initial_velocity.x" => "vx0",
        "initial_velocity.y" => "vy0",
        "mesh_grading" => "mesh_grading",
        "solver.newton_tolerance" => "newton_tolerance",
        "solver.max_newton_iterations" => "max_newton_iterations",
        "solver.max_active_set_passes" => "max_active_set_passes",
        "solver.max_step_cuts" => "max_step_cuts",
        "solver.contact_tolerance" => "contact_tolerance",
        _ => return None,
    })
}

impl VariableTable {
    /// The table of a bundle with `shells` shells and `stations` film stations per shell.
    /// Panics if either is outside [`MIN_SHELLS`]..=[`MAX_SHELLS`],
    /// [`MIN_STATIONS`]..=[`MAX_STATIONS`] (callers check with [`VariableTable::check_size`]).
    pub fn new(shells: usize, stations: usize) -> VariableTable {
        Self::check_size(shells, stations).expect("bundle size checked by the caller");
        let mut table = VariableTable {
            shells,
            stations,
            variables: Vec::new(),
        };
        let mut add = |name: String,
                       quantity: Quantity,
                       var_type: VarType,
                       causality: Causality,
                       variability: Variability,
                       start: Option<Scalar>,
                       unit: &'static str,
                       description: String| {
            let initial = match (causality, variability) {
                (Causality::Input, _) => None,
                (_, Variability::Constant) | (Causality::Parameter, _) => Some(Initial::Exact),
                _ => Some(Initial::Calculated),
            };
            let value_reference = table.variables.len() as u32;
            table.variables.push(Variable {
                name,
                value_reference,
                quantity,
                var_type,
                causality,
                variability,
                initial,
                start,
                unit: if var_type == VarType::Real {
                    Some(unit)
                } else {
                    None
                },
                description,
            });
        };

        for (param, name, start, unit, description) in parameter_rows(shells) {
            add(
                name.into(),
                Quantity::Parameter(param),
                start.var_type(),
                Causality::Parameter,
                Variability::Fixed,
                Some(start),
                unit,
                description.into(),
            );
        }

        let scales = Scales::default();
        let defaults = Parameters::default();
        let inputs = [
            (
                Input::Speed,
                "speed",
                9500.0,
                "rad/s",
                "Shaft speed omega; Lambda scales with omega/speed_ref",
            ),
            (
                Input::LoadX,
                "load_x",
                0.0,
                "N",
                "External load on the journal, x component",
            ),
            (
                Input::LoadY,
                "load_y",
                // 91.1925 N, l = 120 at the default scales (MODEL.md §6).
                91.1925,
                "N",
                "External load on the journal, y component (along the load line)",
            ),
        ];
        debug_assert!(
            (scales.load_to_si(defaults.load[1], defaults.journal_coefficient) - 91.1925).abs()
                < 1e-9
        );
        for (input, name, start, unit, description) in inputs {
            add(
                name.into(),
                Quantity::Input(input),
                VarType::Real,
                Causality::Input,
                Variability::Continuous,
                Some(Scalar::Real(start)),
                unit,
                description.into(),
            );
        }

        use Output as O;
        let outputs: [(O, &str, VarType, &str, &str); 12] = [
            (
                O::X,
                "x",
                VarType::Real,
                "m",
                "Shaft centre, x (perpendicular to the load line)",
            ),
            (
                O::Y,
                "y",
                VarType::Real,
                "m",
                "Shaft centre, y (along the load line)",
            ),
            (
                O::Vx,
                "vx",
                VarType::Real,
                "m/s",
                "Shaft centre velocity, x",
            ),
            (
                O::Vy,
                "vy",
                VarType::Real,
                "m/s",
                "Shaft centre velocity, y",
            ),
            (
                O::ForceX,
                "force_x",
                VarType::Real,
                "N",
                "Film force on the journal summed over the shells, x",
            ),
            (
                O::ForceY,
                "force_y",
                VarType::Real,
                "N",
                "Film force on the journal summed over the shells, y",
            ),
            (
                O::MinFilm,
                "min_film",
                VarType::Real,
                "m",
                "Smallest film thickness over all shells (at mesh nodes)",
            ),
            (
                O::MinFilmShell,
                "min_film_shell",
                VarType::Integer,
                "",
                "The shell (from 1) where min_film is",
            ),
            (
                O::MinFilmAngle,
                "min_film_angle",
                VarType::Real,
                "rad",
                "The angle theta where min_film is",
            ),
            (
                O::FilmAlarm,
                "film_alarm",
                VarType::Boolean,
                "",
                "min_film < min_film_limit",
            ),
            (
                O::InternalSteps,
                "internal_steps",
                VarType::Integer,
                "",
                "Internal time steps taken since initialisation",
            ),
            (
                O::NewtonIterations,
                "newton_iterations",
                VarType::Integer,
                "",
                "Newton iterations of the last internal step",
            ),
        ];
        for (output, name, var_type, unit, description) in outputs {
            let variability = if var_type == VarType::Real {
                Variability::Continuous
            } else {
                Variability::Discrete
            };
            add(
                name.into(),
                Quantity::Output(output),
                var_type,
                Causality::Output,
                variability,
                None,
                unit,
                description.into(),
            );
        }

        // Station angles are constants (INTERFACE.md); their start is θ at the default
        // parameters of this bundle.
        let geometry_params = Parameters {
            shells,
            ..Parameters::default()
        };
        let geometry = Geometry::new(&geometry_params);
        use ShellOutput as S;
        let shell_outputs: [(S, &str, VarType, &str, &str); 11] = [
            (
                S::ForceX,
                "force_x",
                VarType::Real,
                "N",
                "film force on the journal, x",
            ),
            (
                S::ForceY,
                "force_y",
                VarType::Real,
                "N",
                "film force on the journal, y",
            ),
            (
                S::MinFilm,
                "min_film",
                VarType::Real,
                "m",
                "smallest film (at mesh nodes)",
            ),
            (
                S::F0,
                "f0",
                VarType::Real,
                "N",
                "force f0 on the leading edge (eq. (11))",
            ),
            (
                S::F1,
                "f1",
                VarType::Real,
                "N",
                "force f1 of the spring's leading arm on the shell",
            ),
            (
                S::F2,
                "f2",
                VarType::Real,
                "N",
                "force f2 of the spring's trailing arm on the previous shell",
            ),
            (
                S::F3,
                "f3",
                VarType::Real,
                "N",
                "force f3 of the previous shell on this one at the overlap",
            ),
            (
                S::SpringGap,
                "spring_gap",
                VarType::Real,
                "m",
                "gap g1 between the spring and the shell",
            ),
            (
                S::ShellGap,
                "shell_gap",
                VarType::Real,
                "m",
                "gap g3 between the shell and the previous shell",
            ),
            (
                S::SpringContact,
                "spring_contact",
                VarType::Boolean,
                "",
                "the spring touches the shell (g1 = 0 mode)",
            ),
            (
                S::ShellContact,
                "shell_contact",
                VarType::Boolean,
                "",
                "the shell touches the previous shell (g3 = 0 mode)",
            ),
        ];
        for shell in 0..shells {
            for (output, name, var_type, unit, description) in shell_outputs {
                let variability = if var_type == VarType::Real {
                    Variability::Continuous
                } else {
                    Variability::Discrete
                };
                add(
                    format!("shell[{}].{name}", shell + 1),
                    Quantity::Shell(shell, output),
                    var_type,
                    Causality::Output,
                    variability,
                    None,
                    unit,
                    format!("Shell {}: {description}", shell + 1),
                );
            }
            for (output, name, unit, description) in [
                (StationOutput::Pressure, "p", "Pa", "absolute film pressure"),
                (StationOutput::Film, "h", "m", "film thickness"),
                (StationOutput::Angle, "angle", "rad", "angle theta"),
            ] {
                for station in 0..stations {
                    let x = station_position(geometry_params.shell_length, stations, station);
                    let (variability, start) = if output == StationOutput::Angle {
                        (
                            Variability::Constant,
                            Some(Scalar::Real(geometry.angle(shell, x))),
                        )
                    } else {
                        (Variability::Continuous, None)
                    };
                    add(
                        format!("shell[{}].{name}[{}]", shell + 1, station + 1),
                        Quantity::Station(shell, station, output),
                        VarType::Real,
                        Causality::Output,
                        variability,
                        start,
                        unit,
                        format!(
                            "Shell {}: {description} at station {} of {stations} (x = {}/{} R)",
                            shell + 1,
                            station + 1,
                            station,
                            stations - 1
                        ),
                    );
                }
            }
        }
        table
    }

    /// Checks a bundle size; the message says what is allowed.
    pub fn check_size(shells: usize, stations: usize) -> Result<(), String> {
        if !(MIN_SHELLS..=MAX_SHELLS).contains(&shells) {
            return Err(format!(
                "shells = {shells} is not allowed: expected {MIN_SHELLS} to {MAX_SHELLS}"
            ));
        }
        if !(MIN_STATIONS..=MAX_STATIONS).contains(&stations) {
            return Err(format!(
                "stations = {stations} is not allowed: expected {MIN_STATIONS} to {MAX_STATIONS}"
            ));
        }
        Ok(())
    }

    /// N.
    pub fn shells(&self) -> usize {
        self.shells
    }

    /// K.
    pub fn stations(&self) -> usize {
        self.stations
    }

    /// Every variable, in value-reference order.
    pub fn variables(&self) -> &[Variable] {
        &self.variables
    }

    /// The variable with value reference `vr`, if any.
    pub fn get(&self, vr: u32) -> Option<&Variable> {
        self.variables.get(vr as usize)
    }

    /// The variable called `name`, if any.
    pub fn by_name(&self, name: &str) -> Option<&Variable> {
        self.variables.iter().find(|v| v.name == name)
    }

    /// The value reference of a parameter (every parameter is in every table).
    pub fn parameter_vr(&self, param: Param) -> u32 {
        self.variables
            .iter()
            .position(|v| v.quantity == Quantity::Parameter(param))
            .expect("every parameter is in the table") as u32
    }
}

/// x_k = R·k/(K−1), the arclength of station k (from 0) of K, evenly spaced from the leading
/// edge x = 0 to the trailing edge x = R.
pub fn station_position(shell_length: f64, stations: usize, station: usize) -> f64 {
    if station + 1 == stations {
        shell_length
    } else {
        shell_length * station as f64 / (stations - 1) as f64
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn default_table_has_every_interface_name_once() {
        let t = VariableTable::new(4, 21);
        let names: Vec<&str> = t.variables().iter().map(|v| v.name.as_str()).collect();
        let mut sorted = names.clone();
        sorted.sort();
        sorted.dedup();
        assert_eq!(sorted.len(), names.len(), "duplicate names");
        for name in [
            "Lambda",
            "sigma",
            "Gamma",
            "r",
            "kappa",
            "R",
            "c3",
            "s",
            "cM",
            "theta1",
            "alpha_over_beta",
            "gamma_fraction",
            "shell_arc",
            "clearance_scale",
            "length_scale",
            "ambient_pressure",
            "frequency_scale",
            "axial_length",
            "speed_ref",
            "intervals",
            "dt",
            "implicitness",
            "min_film_limit",
            "x0",
            "y0",
            "vx0",
            "vy0",
            "speed",
            "load_x",
            "load_y",
            "x",
            "y",
            "vx",
            "vy",
            "force_x",
            "force_y",
            "min_film",
            "min_film_shell",
            "min_film_angle",
            "film_alarm",
            "internal_steps",
            "newton_iterations",
            "shell[1].force_x",
            "shell[4].force_y",
            "shell[3].min_film",
            "shell[1].p[1]",
            "shell[4].p[21]",
            "shell[2].h[11]",
            "shell[4].angle[21]",
            "shell[1].f0",
            "shell[1].f3",
            "shell[2].spring_gap",
            "shell[2].shell_gap",
            "shell[3].spring_contact",
            "shell[3].shell_contact",
        ] {
            assert!(t.by_name(name).is_some(), "{name} missing");
        }
        assert!(t.by_name("shell[5].f0").is_none());
        assert!(t.by_name("shell[1].p[22]").is_none());
        // 33 parameters, 3 inputs, 12 outputs, per shell 11 + 3K.
        assert_eq!(t.variables().len(), 33 + 3 + 12 + 4 * (11 + 3 * 21));
        for (i, v) in t.variables().iter().enumerate() {
            assert_eq!(v.value_reference as usize, i);
            if let Some(start) = v.start {
                assert_eq!(start.var_type(), v.var_type, "{}", v.name);
            }
        }
    }

    #[test]
    fn station_angles_run_from_leading_to_trailing_edge() {
        let t = VariableTable::new(4, 21);
        let g = Geometry::new(&Parameters::default());
        let first = t.by_name("shell[2].angle[1]").unwrap().start;
        let last = t.by_name("shell[2].angle[21]").unwrap().start;
        assert_eq!(first, Some(Scalar::Real(g.angle(1, 0.0))));
        let Some(Scalar::Real(last)) = last else {
            panic!("angle start missing")
        };
        assert!((last - g.trailing_edge_angle(1)).abs() < 1e-12);
    }

    #[test]
    fn sizes_outside_the_range_are_refused_with_the_range() {
        assert!(
            VariableTable::check_size(2, 21)
                .unwrap_err()
                .contains("3 to 64")
        );
        assert!(
            VariableTable::check_size(4, 1)
                .unwrap_err()
                .contains("stations = 1")
        );
        assert!(VariableTable::check_size(3, 11).is_ok());
    }
}
