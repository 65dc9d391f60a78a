//! The inputs every answer shares, the design and operating point they resolve to, and the
//! checks and messages of every input (the rules are in the [module above](super)).
//!
//! An input not given takes the default the FMU takes: the paper's design at the reference
//! scales, the design file's `load_x`, `load_y` and `speed` if it names them, otherwise the
//! FMU's default load (91.1925 N along the load line, l = 120 for the paper's design) and
//! speed (9500 rad/s, Λ = 19 for the paper's design), in SI whatever the design's scales.

use std::path::PathBuf;

use serde::Serialize;

use crate::analysis::{AnalysisError, EquilibriumError, OperatingPoint, liftoff::speed_of};
use crate::model::Parameters;
use crate::model::design::{Design, DesignFile};
use crate::model::finite_film::FilmModel;
use crate::model::parameters::{Bound, MAX_AXIAL_CELLS, Range, format_number};

/// Where the design comes from; without one, the paper's design at the reference scales.
#[derive(Debug, Clone, PartialEq)]
pub enum DesignSource {
    /// A design file (TOML; the FMU's parameter names in SI, docs/interface.md).
    File(PathBuf),
    /// A design file's table already parsed: the same keys and values
    /// ([`DesignFile::from_table`]).
    Table(toml::Table),
}

/// The design, the load and the speed, as the command line's shared options give them (the
/// field names are the options' and the JSON's).
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Inputs {
    /// The design; `None` is the paper's at the reference scales.
    pub design: Option<DesignSource>,
    /// The load along the load line in the paper's units l (the paper's design only).
    pub load: Option<f64>,
    /// The external load along the load line \[N\]; the design's weight m·g is added.
    pub load_newton: Option<f64>,
    /// The bearing number Λ (the paper's design only).
    pub lambda: Option<f64>,
    /// The shaft speed \[rad/s\].
    pub speed: Option<f64>,
    /// The film on the shells; `None`: the design's (`film_model`, the long film unless the
    /// design file names it).
    pub film: Option<FilmModel>,
    /// The finite film's cells across the axial length; `None`: the design's (16 unless the
    /// design file names it).
    pub axial_cells: Option<i64>,
}

/// The film an answer is for (docs/model.md §10): flattened into every answer.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct FilmSetup {
    /// `long` (the paper's infinitely long film) or `finite` (side leakage).
    pub film_model: &'static str,
    /// The finite film's cells across the axial length (the parameter's value, unused by
    /// the long film).
    pub axial_cells: usize,
    /// d/(2R_j), the bearing's length over its diameter.
    pub length_ratio: f64,
}

/// Every key an [`InputError`] names that is an input of [`Inputs`] or of a question's
/// options (the command line's flags are these, with `-` for `_`).
pub const KEYS: &[&str] = &[
    "design",
    "load",
    "load_newton",
    "lambda",
    "speed",
    "vary",
    "from",
    "to",
    "newtons",
    "frequencies",
    "speeds",
    "loads",
    "points",
    "coast_down",
    "film",
    "axial_cells",
    "tilt",
];

/// An input outside its range, or not allowed with the others: which, its value, and what
/// is expected.
#[derive(Debug, Clone, PartialEq)]
pub struct InputError {
    /// The input: one of [`KEYS`], or a key of the design file.
    pub key: &'static str,
    /// Its value as given, with its unit; empty where the input's presence is the problem.
    pub value: String,
    /// What is wrong and what is expected; other inputs are named as `` `key` ``.
    pub problem: String,
    /// The value is the design file's (`key` is a key of the file, not an input).
    pub in_design_file: bool,
}

impl InputError {
    /// An error for `key` = `value` (`unit` appended).
    pub(crate) fn new(key: &'static str, value: f64, unit: &str, problem: String) -> Self {
        let unit = if unit.is_empty() {
            String::new()
        } else {
            format!(" {unit}")
        };
        InputError {
            key,
            value: format!("{}{unit}", format_number(value)),
            problem,
            in_design_file: false,
        }
    }

    /// An error about `key` itself (given where it may not be, or with another).
    pub(crate) fn about(key: &'static str, problem: String) -> Self {
        InputError {
            key,
            value: String::new(),
            problem,
            in_design_file: false,
        }
    }

    /// The same error about the design file's value of its key.
    pub(crate) fn of_design_file(self) -> Self {
        InputError {
            in_design_file: true,
            ..self
        }
    }

    /// The message, with every input written by `name` (`` `speed` `` for [`Display`]; the
    /// command line writes `--speed`).
    ///
    /// [`Display`]: std::fmt::Display
    pub fn render(&self, name: impl Fn(&str) -> String) -> String {
        let mut problem = self.problem.clone();
        for key in KEYS {
            problem = problem.replace(&format!("`{key}`"), &name(key));
        }
        let key = if self.in_design_file {
            format!("the design file's `{}`", self.key)
        } else {
            name(self.key)
        };
        if self.value.is_empty() {
            format!("{key} {problem}")
        } else {
            format!("{key} = {} {problem}", self.value)
        }
    }
}

impl std::fmt::Display for InputError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{}", self.render(|key| format!("`{key}`")))
    }
}

impl std::error::Error for InputError {}

/// The operating point an answer is at, in the paper's units and in SI.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Operating {
    /// (l_x, l_y), the load on the journal in the paper's units, the weight included.
    pub load: [f64; 2],
    /// The external load along the load line \[N\], signed (the weight not included): what
    /// `load_newton` and a design file's `load_y` give.
    pub load_newton: f64,
    /// The journal's weight m·g (x, y) \[N\], added to the external load.
    pub weight_newton: [f64; 2],
    /// Λ.
    pub bearing_number: f64,
    /// The shaft speed \[rad/s\].
    pub speed: f64,
}

/// The units of [`Operating`]'s keys, for an answer's [`Units`](super::Units).
pub const OPERATING_UNITS: &[(&str, &str)] = &[
    ("load", "l (the paper's units, the weight included)"),
    ("load_newton", "N (external, the weight not included)"),
    ("weight_newton", "N"),
    ("speed", "rad/s"),
];

/// A design at an operating point: what [`Inputs`] resolve to.
#[derive(Debug, Clone, PartialEq)]
pub struct Setup {
    /// The bearing (its `bearing_number` is Λ_ref, at `speed_ref`).
    pub params: Parameters,
    /// Its SI design (its weight is added to loads in newtons).
    pub design: Design,
    /// The load and bearing number.
    pub point: OperatingPoint,
    /// Whether the design came from a design file (loads and speeds are then given in SI
    /// only).
    pub design_file: bool,
}

/// The FMU's default external load \[N\]: the paper's l = 120 at the reference scales.
pub fn reference_load_newton() -> f64 {
    let p = Parameters::default();
    p.scales().load_to_si(p.load_y, p.journal_coefficient)
}

/// The FMU's default speed \[rad/s\]: the reference design's `speed_ref`.
pub fn reference_speed() -> f64 {
    Parameters::default().speed_ref
}

/// The upper end of `range`.
fn upper(range: Range) -> f64 {
    match range.max {
        Bound::Closed(v) | Bound::Open(v) => v,
    }
}

/// `v` to 7 significant digits, for a message.
pub(crate) fn rounded(v: f64) -> f64 {
    format!("{v:.6e}").parse().unwrap_or(v)
}

/// `range` mapped by v → factor·v + offset (factor > 0), its ends to 7 significant digits
/// (they are for messages).
fn mapped(range: Range, factor: f64, offset: f64) -> Range {
    let map = |b: Bound| match b {
        Bound::Closed(v) => Bound::Closed(rounded(factor * v + offset)),
        Bound::Open(v) => Bound::Open(rounded(factor * v + offset)),
    };
    Range {
        min: map(range.min),
        max: map(range.max),
    }
}

impl Inputs {
    /// The design and operating point, every input checked.
    pub fn resolve(&self) -> Result<Setup, super::AnswerError> {
        one_of(self.load, "load", self.load_newton, "load_newton")?;
        one_of(self.lambda, "lambda", self.speed, "speed")?;
        let (mut params, design, file) = match &self.design {
            None => {
                let params = Parameters::default();
                (params.clone(), Design::of(&params), None)
            }
            Some(source) => {
                let file = match source {
                    DesignSource::File(path) => DesignFile::read(path)?,
                    DesignSource::Table(table) => DesignFile::from_table(table)?,
                };
                (file.parameters.clone(), file.design.clone(), Some(file))
            }
        };
        if let Some(film) = self.film {
            params.film_model = film;
        }
        if let Some(cells) = self.axial_cells {
            let allowed = 2..=MAX_AXIAL_CELLS as i64;
            if !allowed.contains(&cells) {
                return Err(InputError::new(
                    "axial_cells",
                    cells as f64,
                    "",
                    format!(
                        "is not allowed: expected an integer from 2 to {MAX_AXIAL_CELLS}, the \
                         finite volumes across the axial length"
                    ),
                )
                .into());
            }
            if params.film_model == FilmModel::Long {
                // The long film has no width: cells across it would be silently unused.
                return Err(InputError::new(
                    "axial_cells",
                    cells as f64,
                    "",
                    "is not used by the long film, which has no width: give `film` finite \
                     with it (or a design file's film_model = 1), or leave it out"
                        .into(),
                )
                .into());
            }
            params.axial_cells = cells as usize;
        }
        let mut setup = Setup {
            point: OperatingPoint::of(&params),
            params,
            design,
            design_file: file.is_some(),
        };
        if let Some(l) = self.load {
            setup.in_si("load", l, "", "`load_newton` in newtons")?;
        }
        if let Some(lambda) = self.lambda {
            setup.in_si("lambda", lambda, "", "`speed` in rad/s")?;
        }
        let (file_load, file_speed) = file.map_or((None, None), |f| (f.load, f.speed));
        setup.point.load = match (self.load, self.load_newton, file_load) {
            (Some(l), _, _) => [0.0, setup.check_load("load", l)?],
            (None, Some(w), _) => setup.check_load_newton("load_newton", w)?,
            (None, None, Some(w)) => {
                setup
                    .check_load_newton("load_y", w[1])
                    .map_err(InputError::of_design_file)?;
                setup.load_of_newtons(w)
            }
            (None, None, None) if setup.design_file => {
                setup.load_of_newtons([0.0, reference_load_newton()])
            }
            (None, None, None) => Parameters::default().load(),
        };
        setup.point.bearing_number = match (self.lambda, self.speed, file_speed) {
            (Some(lambda), _, _) => setup.check_lambda("lambda", lambda)?,
            (None, Some(speed), _) => setup.check_speed("speed", speed)?,
            (None, None, Some(speed)) => setup
                .check_speed("speed", speed)
                .map_err(InputError::of_design_file)?,
            (None, None, None) => setup.lambda_of_speed(reference_speed()),
        };
        Ok(setup)
    }

    /// Refuses a load given as the operating point where the question lays out its own
    /// loads (`instead` says how).
    pub(crate) fn no_load(&self, instead: &str) -> Result<(), InputError> {
        not_given(
            [
                ("load", self.load, ""),
                ("load_newton", self.load_newton, "N"),
            ],
            instead,
        )
    }

    /// Refuses a speed given as the operating point where the question lays out its own
    /// speeds (`instead` says how).
    pub(crate) fn no_speed(&self, instead: &str) -> Result<(), InputError> {
        not_given(
            [("lambda", self.lambda, ""), ("speed", self.speed, "rad/s")],
            instead,
        )
    }
}

/// Refuses the first of `inputs` (key, value, unit) that is given.
fn not_given(
    inputs: [(&'static str, Option<f64>, &str); 2],
    instead: &str,
) -> Result<(), InputError> {
    match inputs.iter().find(|(_, value, _)| value.is_some()) {
        Some(&(key, Some(value), unit)) => Err(InputError::new(
            key,
            value,
            unit,
            format!("is not used here: {instead}; leave it out"),
        )),
        _ => Ok(()),
    }
}

/// Refuses `a` and `b` both given.
fn one_of(
    a: Option<f64>,
    a_key: &'static str,
    b: Option<f64>,
    b_key: &str,
) -> Result<(), InputError> {
    match (a, b) {
        (Some(_), Some(_)) => Err(InputError::about(
            a_key,
            format!("and `{b_key}` cannot both be given: they are the same input in two units"),
        )),
        _ => Ok(()),
    }
}

impl Setup {
    /// The film the answer is for.
    pub fn film(&self) -> FilmSetup {
        FilmSetup {
            film_model: FilmModel::NAMES[match self.params.film_model {
                FilmModel::Long => 0,
                FilmModel::Finite => 1,
            }],
            axial_cells: self.params.axial_cells,
            length_ratio: self.params.length_ratio(),
        }
    }

    /// The journal's weight m·g (x, y) \[N\].
    pub fn weight(&self) -> [f64; 2] {
        self.design.weight()
    }

    /// The load on the journal (l_x, l_y) of an external load `w` \[N\] with the weight
    /// added: l = (W + m·g)·Γ/(p_a B d).
    pub fn load_of_newtons(&self, w: [f64; 2]) -> [f64; 2] {
        let s = self.params.scales();
        let gamma = self.params.journal_coefficient;
        let weight = self.weight();
        [
            s.load_from_si(w[0] + weight[0], gamma),
            s.load_from_si(w[1] + weight[1], gamma),
        ]
    }

    /// The external load \[N\] of a load on the journal `l` (the weight taken off).
    pub fn newtons_of_load(&self, l: [f64; 2]) -> [f64; 2] {
        let s = self.params.scales();
        let gamma = self.params.journal_coefficient;
        let weight = self.weight();
        [
            s.load_to_si(l[0], gamma) - weight[0],
            s.load_to_si(l[1], gamma) - weight[1],
        ]
    }

    /// Λ at `speed` rad/s: Λ = Λ_ref·ω/ω_ref.
    pub fn lambda_of_speed(&self, speed: f64) -> f64 {
        self.params
            .scales()
            .bearing_number(self.params.bearing_number, speed)
    }

    /// The speed \[rad/s\] of a bearing number.
    pub fn speed_of_lambda(&self, lambda: f64) -> f64 {
        speed_of(&self.params, lambda)
    }

    /// An analysis error as an answer's: an equilibrium not found is told in both units.
    pub(crate) fn explain(&self, e: impl Into<AnalysisError>) -> super::AnswerError {
        match e.into() {
            AnalysisError::Equilibrium(EquilibriumError::NotFound { point, reason }) => {
                super::AnswerError::NoEquilibrium {
                    at: self.operating_at(point),
                    reason,
                }
            }
            other => super::AnswerError::Analysis(other),
        }
    }

    /// The operating point `point` in both units.
    pub fn operating_at(&self, point: OperatingPoint) -> Operating {
        Operating {
            load: point.load,
            load_newton: self.newtons_of_load(point.load)[1],
            weight_newton: self.weight(),
            bearing_number: point.bearing_number,
            speed: self.speed_of_lambda(point.bearing_number),
        }
    }

    /// The resolved operating point in both units.
    pub fn operating(&self) -> Operating {
        self.operating_at(self.point)
    }

    /// Refuses a value in the paper's units with a design file (`instead` names the input in
    /// SI).
    pub(crate) fn in_si(
        &self,
        key: &'static str,
        value: f64,
        unit: &str,
        instead: &str,
    ) -> Result<(), InputError> {
        if self.design_file {
            return Err(InputError::new(
                key,
                value,
                unit,
                format!(
                    "cannot be used with a design file: the paper's l and Λ are groups made \
                     with the design's scales (clearance_scale, length_scale, frequency_scale, \
                     speed_ref), so one number names a different load or speed for each choice \
                     of them; give {instead}"
                ),
            ));
        }
        Ok(())
    }

    /// l_y of a signed load `l` along the load line in the paper's units, checked.
    pub(crate) fn check_load(&self, key: &'static str, l: f64) -> Result<f64, InputError> {
        let range = Parameters::spec("load_y").range;
        if range.contains(l) {
            Ok(l)
        } else {
            Err(InputError::new(
                key,
                l,
                "",
                format!(
                    "is not allowed: expected a number in {} (the load along the load line in \
                     the paper's units l; negative: towards θ = π)",
                    range.describe(1.0)
                ),
            ))
        }
    }

    /// The load on the journal of a signed external load `w` \[N\] along the load line, the
    /// weight added, checked.
    pub(crate) fn check_load_newton(
        &self,
        key: &'static str,
        w: f64,
    ) -> Result<[f64; 2], InputError> {
        let l = self.load_of_newtons([0.0, w]);
        let range = Parameters::spec("load_y").range;
        if w.is_finite() && range.contains(l[1]) {
            return Ok(l);
        }
        let s = self.params.scales();
        let newtons = mapped(
            range,
            s.load_to_si(1.0, self.params.journal_coefficient),
            -self.weight()[1],
        );
        Err(InputError::new(
            key,
            w,
            "N",
            format!(
                "is not allowed: expected a number in {} N (the external load along the load \
                 line; negative: towards θ = π)",
                newtons.describe(1.0)
            ),
        ))
    }

    /// Λ, checked.
    pub(crate) fn check_lambda(&self, key: &'static str, lambda: f64) -> Result<f64, InputError> {
        let range = Parameters::spec("bearing_number").range;
        if range.contains(lambda) {
            Ok(lambda)
        } else {
            Err(InputError::new(
                key,
                lambda,
                "",
                format!(
                    "is not allowed: expected a bearing number in {}",
                    range.describe(1.0)
                ),
            ))
        }
    }

    /// The speeds \[rad/s\] the bearing numbers' range allows (its ends rounded, for
    /// messages).
    pub(crate) fn speed_range(&self) -> Range {
        let range = Parameters::spec("bearing_number").range;
        mapped(range, self.speed_of_lambda(1.0), 0.0)
    }

    /// The highest speed \[rad/s\] the bearing numbers' range allows.
    pub(crate) fn max_speed(&self) -> f64 {
        upper(self.speed_range())
    }

    /// Λ at `speed` rad/s, checked.
    pub(crate) fn check_speed(&self, key: &'static str, speed: f64) -> Result<f64, InputError> {
        let lambda = self.lambda_of_speed(speed);
        if speed.is_finite() && Parameters::spec("bearing_number").range.contains(lambda) {
            Ok(lambda)
        } else {
            let range = self.speed_range();
            Err(InputError::new(
                key,
                speed,
                "rad/s",
                format!(
                    "is not allowed: expected a shaft speed in {} rad/s (Λ in {})",
                    range.describe(1.0),
                    Parameters::spec("bearing_number").range.describe(1.0)
                ),
            ))
        }
    }

    /// Λ at `speed` rad/s for a question that needs the shaft turning (the film's
    /// stability), checked.
    pub(crate) fn check_turning_speed(
        &self,
        key: &'static str,
        speed: f64,
    ) -> Result<f64, InputError> {
        let lambda = self.check_speed(key, speed)?;
        if lambda > 0.0 {
            Ok(lambda)
        } else {
            Err(InputError::new(key, speed, "rad/s", self.at_rest(false)))
        }
    }

    /// Refuses an operating point at rest for a question about the film's stability,
    /// naming the input that set it.
    pub(crate) fn turning(&self, inputs: &Inputs) -> Result<(), InputError> {
        let lambda = self.point.bearing_number;
        if lambda > 0.0 {
            return Ok(());
        }
        Err(match inputs.lambda {
            Some(_) => InputError::new("lambda", lambda, "", self.at_rest(true)),
            None => InputError::new(
                "speed",
                self.speed_of_lambda(lambda),
                "rad/s",
                self.at_rest(false),
            ),
        })
    }

    /// Why a question about the film's stability refuses a shaft at rest.
    fn at_rest(&self, as_lambda: bool) -> String {
        let expected = if as_lambda {
            format!(
                "a bearing number in (0, {}]",
                format_number(upper(Parameters::spec("bearing_number").range))
            )
        } else {
            format!(
                "a shaft speed in (0, {}] rad/s",
                format_number(self.max_speed())
            )
        };
        format!(
            "is not allowed here: expected {expected}; at rest the journal sits on the \
             asperities, no film is dragged in, and there is no film stability to answer"
        )
    }

    /// The loads on the journal along the load line for external loads `newtons` \[N\] (the
    /// weight added): a line in the paper's units only if the weight has no component across
    /// it.
    pub(crate) fn line_of_newtons(
        &self,
        key: &'static str,
        newtons: &[f64],
    ) -> Result<Vec<f64>, InputError> {
        let weight = self.weight();
        if weight[0] != 0.0 {
            return Err(InputError::about(
                key,
                format!(
                    "in newtons cannot be varied along the load line: the design's weight has a \
                     component across it (gravity_x = {} m/s², {} N), so the loads on the journal \
                     are not on one line through the origin; give gravity along the load line \
                     (gravity_y) only",
                    format_number(self.design.gravity_x),
                    format_number(weight[0])
                ),
            ));
        }
        newtons
            .iter()
            .map(|&w| self.check_load_newton(key, w).map(|l| l[1]))
            .collect()
    }
}
