//! The bearing behind the FMU: the mapping between the FMU's variables in SI
//! (docs/interface.md) and the dimensionless [`Bearing`], implementing the generic layer's
//! [`Model`] (after the Reference-FMUs, where each model's `model.c` sits beside the generic
//! `fmi2Functions.c`).
//!
//! - [`bundle`]: the bundle's configuration (N, K, coupling), the resources, the unpacked
//!   archive;
//! - [`variables`]: the variable table and what each variable stands for;
//! - [`docs`]: the variable tables of docs/interface.md;
//! - [`layout`]: the variables as FMI 3.0 declares them (arrays sized by the structural
//!   parameters `shells` and `stations`);
//! - `outputs`: the outputs of a bearing state in SI;
//! - this module: parameters in, the start, steps, the motion-driven coupling, the FMU state.
//!
//! Two couplings share everything but the journal (docs/interface.md §5): the force-driven
//! `ShellBearing` takes the load and owns the journal's mass; the motion-driven
//! `ShellBearingMotion` takes the journal's position and velocity and gives the film force.

mod ahead;
pub mod bundle;
pub mod docs;
pub mod layout;
mod outputs;
pub mod variables;

use std::path::Path;
use std::sync::Arc;

use crate::analysis::{Equilibrium, OperatingPoint};
use crate::bearing::{Bearing, JournalPath, StepError, TimeFormat};
use crate::codec::{CodecError, Reader, Writer};
use crate::fmi::Status;
use crate::fmi::variables::{Layout, Scalar, Variable};
use crate::fmi::{Experiment, Log, Model, ModelInfo, StepClock, StepOutcome};
use crate::model::design::{Design, GROUPS, SHARED};
use crate::model::parameters::{Kind, Scaling, format_number};
use crate::model::scales::Scales;
use crate::model::{ParameterError, Parameters};

use ahead::{Ahead, InputValues, Journal};
use bundle::{BundleConfig, Coupling};
use variables::{Coefficient, Input, Output, Quantity, Switch, model_info};

/// The most internal steps one communication step may need (fixed steps: the step size over
/// `dt`): a longer step is refused at once rather than left to run for hours.
pub const MAX_INTERNAL_STEPS: f64 = 1e6;

/// What is fixed for an instance: the bundle and its variables.
#[derive(Debug)]
struct Bundle {
    config: BundleConfig,
    info: ModelInfo,
    quantities: Vec<Quantity>,
    /// The value reference of each [`Input`] (by its index), looked up once: the inputs are
    /// read at every step.
    inputs: [Option<usize>; Input::ALL.len()],
    /// Where the journal's position and velocity outputs sit (the force-driven variant).
    journal: Option<Journal>,
}

impl Bundle {
    fn new(config: BundleConfig, info: ModelInfo, quantities: Vec<Quantity>) -> Self {
        let inputs =
            Input::ALL.map(|input| quantities.iter().position(|q| *q == Quantity::Input(input)));
        let journal = Journal::of(&quantities);
        Bundle {
            config,
            info,
            quantities,
            inputs,
            journal,
        }
    }

    fn vr(&self, quantity: Quantity) -> Option<usize> {
        match quantity {
            Quantity::Input(input) => self.inputs[input as usize],
            _ => self.quantities.iter().position(|q| *q == quantity),
        }
    }

    fn motion(&self) -> bool {
        self.config.coupling == Coupling::Motion
    }
}

/// The synchronous coefficients in SI: K \[N/m\] and C \[N·s/m\].
type CoefficientsSi = ([[f64; 2]; 2], [[f64; 2]; 2]);

/// The bearing as an FMU model: the bundle's variables and, once initialised, the bearing.
#[derive(Debug, Clone)]
pub struct BearingModel {
    bundle: Arc<Bundle>,
    bearing: Option<Bearing>,
    /// `film_alarm` as last reported under logEvents.
    film_alarm: bool,
    /// kxx … cyy about the equilibrium at the initial inputs (`None`: no equilibrium there).
    coefficients: Option<CoefficientsSi>,
    /// Motion-driven: whether the inputs were set since the last step (the film force then
    /// answers them through the coefficients).
    inputs_fresh: bool,
    /// What the inputs are converted with, fixed at initialisation (zero before).
    reference: Reference,
    /// The internal step that passed the last communication point, if one did
    /// (`output_interpolation` = 1; the bearing is then at its end).
    ahead: Option<Box<Ahead>>,
    /// The communication point the outputs are for (dimensionless time): the bearing's
    /// time, or a time inside `ahead`.
    at: f64,
    /// The inputs of the last step (NaN before the first), to tell whether they changed.
    last_inputs: InputValues,
    /// Where each film station lies on the bearing's mesh, found at the first evaluation
    /// (the mesh is fixed once the bearing is made; emptied when it is made again).
    stations: std::cell::OnceCell<Vec<(usize, f64)>>,
}

/// What the steps need of the parameters, which are fixed once initialised: computed once
/// rather than from every parameter value at every step.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
struct Reference {
    /// Λ_ref, the bearing number at `speed_ref`.
    bearing_number: f64,
    /// The journal's weight \[N\] (the design's mass times gravity).
    weight: [f64; 2],
    /// `output_interpolation` = 1.
    interpolate: bool,
}

impl Reference {
    fn new(params: &Parameters, design: &Design, interpolate: bool) -> Self {
        Reference {
            bearing_number: params.bearing_number,
            weight: design.weight(),
            interpolate,
        }
    }
}

/// Times in seconds from the start of the experiment, for messages.
struct Seconds {
    start_time: f64,
    scales: Scales,
}

impl TimeFormat for Seconds {
    fn time(&self, t: f64) -> String {
        format!("{} s", self.start_time + self.scales.time_to_si(t))
    }
    fn duration(&self, dt: f64) -> String {
        format!("{} s", self.scales.time_to_si(dt))
    }
}

/// A [`ParameterError`] in the FMU's names and units.
pub fn describe_parameter_error(e: &ParameterError, params: &Parameters) -> String {
    let spec = e.parameter;
    let scales = params.scales();
    let generic = e.expected == spec.expected(1.0);
    match (spec.fmu_name, spec.name) {
        (Some(fmu), _) => {
            let factor = spec.scaling.factor(&scales);
            let expected = if generic {
                spec.expected(factor)
            } else {
                e.expected.clone()
            };
            let unit = match variables::fmi_unit(spec.fmu_unit()) {
                "1" => String::new(),
                unit => format!(" {unit}"),
            };
            format!(
                "parameter `{fmu}` = {}{unit} is not allowed: expected {expected} (`{}` of \
                 the library's parameters)",
                format_number(e.value * factor),
                spec.name
            )
        }
        (None, name @ ("load_x" | "load_y")) => {
            let newtons = |l: f64| scales.load_to_si(l, params.journal_coefficient);
            let range = match (spec.range.min, spec.range.max) {
                (
                    crate::model::parameters::Bound::Closed(a),
                    crate::model::parameters::Bound::Closed(b),
                ) => format!("[{}, {}] N", newtons(a), newtons(b)),
                _ => spec.expected(1.0),
            };
            format!(
                "input `{name}` = {} N (the journal's weight included) is not allowed: \
                 expected a number in {range}",
                newtons(e.value)
            )
        }
        (None, name) => format!("invalid parameters: {e} (`{name}` is not an FMU variable)"),
    }
}

impl BearingModel {
    fn value(&self, values: &[Scalar], quantity: Quantity) -> Option<f64> {
        self.bundle.vr(quantity).map(|vr| values[vr].as_f64())
    }

    fn input(&self, values: &[Scalar], input: Input) -> f64 {
        self.value(values, Quantity::Input(input))
            .expect("the input is in this variant's table")
    }

    fn switch(&self, values: &[Scalar], switch: Switch) -> i64 {
        self.value(values, Quantity::Switch(switch))
            .expect("both switches are in every table") as i64
    }

    /// Whether the FMU parameter of the table field `name` differs from its start value.
    fn parameter_changed(&self, values: &[Scalar], name: &str) -> bool {
        let variables = self.bundle.info.variables.variables();
        self.bundle
            .quantities
            .iter()
            .enumerate()
            .any(|(vr, q)| match q {
                Quantity::Parameter(spec) if spec.name == name => variables[vr]
                    .start
                    .is_some_and(|start| start.as_f64() != values[vr].as_f64()),
                _ => false,
            })
    }

    /// The dimensionless [`Parameters`] and the SI design of the FMU's values (docs/model.md
    /// §8 conversions; the groups from the design if `design` = 1), checking that the
    /// parameters given are of one kind. Not yet validated.
    pub(crate) fn parameters(&self, values: &[Scalar]) -> Result<(Parameters, Design), String> {
        let mut params = Parameters {
            shells: self.bundle.config.shells,
            ..Parameters::default()
        };
        let mut design = Design::default();
        let mut changed_groups = Vec::new();
        let mut changed_design = Vec::new();
        let mut scaled = Vec::new();
        for (vr, q) in self.bundle.quantities.iter().enumerate() {
            let v = values[vr].as_f64();
            let start = self.bundle.info.variables.variables()[vr].start;
            let changed = start.is_some_and(|s| s.as_f64() != v);
            match q {
                Quantity::Parameter(spec) => {
                    // A choice's table conversion takes any number; only its indices are valid.
                    if let Kind::Choice(names) = spec.kind
                        && !(v >= 0.0 && v.fract() == 0.0 && (v as usize) < names.len())
                    {
                        let name = spec.fmu_name.unwrap_or(spec.name);
                        let choices: Vec<String> = names
                            .iter()
                            .enumerate()
                            .map(|(k, n)| format!("{k} ({n})"))
                            .collect();
                        return Err(format!(
                            "parameter `{name}` = {v} is not allowed: expected {}",
                            choices.join(" or ")
                        ));
                    }
                    if changed && GROUPS.contains(&spec.name) {
                        changed_groups.push(spec.fmu_name.unwrap_or(spec.name));
                    }
                    // The scales first: the SI values of the others are converted with them.
                    if spec.scaling == Scaling::Same {
                        (spec.set)(&mut params, v);
                    } else {
                        scaled.push((*spec, v));
                    }
                }
                Quantity::Design(spec) => {
                    if changed && !SHARED.contains(&spec.name) {
                        changed_design.push(spec.fmu_name.unwrap_or(spec.name));
                    }
                    (spec.set)(&mut design, v);
                }
                _ => {}
            }
        }
        let scales = params.scales();
        for (spec, v) in scaled {
            (spec.set)(&mut params, v / spec.scaling.factor(&scales));
        }
        match self.switch(values, Switch::Design) {
            0 => {
                if let Some(name) = changed_design.first() {
                    return Err(format!(
                        "parameter `{name}` is a quantity of the SI design, but `design` = 0 \
                         (the paper's groups): set `design` = 1 to give the bearing in SI, or \
                         leave `{name}` at its start value"
                    ));
                }
                params.journal_radius = design.journal_radius;
                // The journal's mass the groups imply, for its weight.
                // m = p_a B d/(Γ c ν²).
                design.journal_mass = scales.force_unit()
                    / (params.journal_coefficient * scales.clearance * scales.frequency.powi(2));
            }
            1 => {
                if let Some(name) = changed_groups.first() {
                    return Err(format!(
                        "parameter `{name}` is one of the paper's groups, but `design` = 1 (the \
                         SI design): the groups follow from the SI quantities; set `design` = \
                         0 to give the groups, or leave `{name}` at its start value"
                    ));
                }
                design.validate().map_err(|e| {
                    let unit = variables::fmi_unit(e.parameter.unit);
                    format!(
                        "parameter `{}` = {} {unit} is not allowed: expected {}",
                        e.parameter.name,
                        format_number(e.value),
                        e.expected
                    )
                })?;
                params = design.groups(&params);
            }
            other => {
                return Err(format!(
                    "parameter `design` = {other} is not allowed: expected 0 (the paper's \
                     groups) or 1 (the SI design)"
                ));
            }
        }
        match self.switch(values, Switch::OutputInterpolation) {
            0 => {}
            1 if self.bundle.motion() => {
                return Err(
                    "parameter `output_interpolation` = 1 is not available in the \
                            motion-driven variant, whose inputs move the journal at every step: \
                            expected 0"
                        .into(),
                );
            }
            1 if params.step_control != crate::model::system::StepControl::Adaptive => {
                return Err(
                    "parameter `output_interpolation` = 1 needs adaptive internal \
                            steps: set step_control = 1 too, or output_interpolation = 0"
                        .into(),
                );
            }
            1 => {}
            other => {
                return Err(format!(
                    "parameter `output_interpolation` = {other} is not allowed: expected 0 \
                     (every communication point ends an internal step) or 1 (interpolated \
                     between internal steps)"
                ));
            }
        }
        if !matches!(self.switch(values, Switch::InitialState), 0 | 1) {
            return Err(format!(
                "parameter `initial_state` = {} is not allowed: expected 0 (at rest at x0, y0) \
                 or 1 (the static equilibrium at the initial inputs)",
                self.switch(values, Switch::InitialState)
            ));
        }
        [params.tilt_x, params.tilt_y] = self.tilt(values, &scales);
        if self.bundle.motion() {
            // The film starts about the journal's input position.
            params.initial_x = scales.length_from_si(self.input(values, Input::X));
            params.initial_y = scales.length_from_si(self.input(values, Input::Y));
            params.initial_u = scales.velocity_from_si(self.input(values, Input::Vx));
            params.initial_v = scales.velocity_from_si(self.input(values, Input::Vy));
            params.load_x = 0.0;
            params.load_y = 0.0;
        } else {
            [params.load_x, params.load_y] = self.load(values, &params, design.weight());
        }
        Ok((params, design))
    }

    /// The dimensionless load of the force-driven variant: the inputs plus the journal's
    /// weight, l = W·Γ/(p_a B d).
    fn load(&self, values: &[Scalar], params: &Parameters, weight: [f64; 2]) -> [f64; 2] {
        let scales = params.scales();
        let gamma = params.journal_coefficient;
        [
            scales.load_from_si(self.input(values, Input::LoadX) + weight[0], gamma),
            scales.load_from_si(self.input(values, Input::LoadY) + weight[1], gamma),
        ]
    }

    /// The journal's tilt of the inputs in the model's units, τ = ψ·B/c.
    fn tilt(&self, values: &[Scalar], scales: &Scales) -> [f64; 2] {
        [Input::TiltX, Input::TiltY].map(|input| scales.tilt_from_si(self.input(values, input)))
    }

    /// Validates the parameters; the message names the FMU variable in its units.
    fn validate(params: &Parameters) -> Result<(), String> {
        params
            .validate()
            .map_err(|e| describe_parameter_error(&e, params))
    }

    fn film_alarm(bearing: &Bearing) -> bool {
        bearing.parameters().film_alarm(bearing.min_film().value)
    }

    /// Logs under logEvents a change of `film_alarm` at the communication point, `at`
    /// seconds, `bearing` the bearing there or, inside a step past it, at that step's end:
    /// the alarm as the outputs have it ([`Ahead::min_film`] inside such a step).
    fn log_film_alarm(&mut self, bearing: &Bearing, at: f64, log: &dyn Log) {
        let min = match &self.ahead {
            Some(ahead) => ahead.min_film(bearing, self.at).0,
            None => bearing.min_film(),
        };
        let params = bearing.parameters();
        let alarm = params.film_alarm(min.value);
        if alarm != self.film_alarm {
            self.film_alarm = alarm;
            let scales = params.scales();
            log.log(
                Status::Ok,
                "logEvents",
                &format!(
                    "film_alarm {} at {at} s (min_film {} m, limit {} m)",
                    if alarm { "raised" } else { "cleared" },
                    scales.length_to_si(min.value),
                    params.min_film_limit
                ),
            );
        }
    }

    /// Λ(ω) = Λ·ω/ω_ref at the speed input.
    fn bearing_number(&self, values: &[Scalar], lambda_ref: f64, scales: &Scales) -> f64 {
        scales.bearing_number(lambda_ref, self.input(values, Input::Speed))
    }

    /// The inputs applied to the bearing for the next step.
    fn apply_inputs(&self, values: &[Scalar], bearing: &mut Bearing) -> Result<(), String> {
        // The bearing's parameters are the initial ones but for the load and Λ, which the
        // inputs set, and whose references are kept in `self.reference`.
        let scales = bearing.parameters().scales();
        let tilt = self.tilt(values, &scales);
        bearing.set_tilt(tilt).map_err(|e| {
            format!(
                "input `tilt_x` = {} rad, `tilt_y` = {} rad: {e}",
                self.input(values, Input::TiltX),
                self.input(values, Input::TiltY)
            )
        })?;
        if !self.bundle.motion() {
            let load = self.load(values, bearing.parameters(), self.reference.weight);
            bearing
                .set_load(load)
                .map_err(|e| describe_parameter_error(&e, bearing.parameters()))?;
        }
        let lambda = self.bearing_number(values, self.reference.bearing_number, &scales);
        bearing.set_bearing_number(lambda).map_err(|e| {
            format!(
                "input `speed` = {} rad/s gives the bearing number Lambda = {lambda}: {}",
                self.input(values, Input::Speed),
                e.expected
            )
        })
    }

    /// The journal's position \[m\] and velocity \[m/s\] of the motion inputs.
    fn journal_inputs(&self, values: &[Scalar]) -> ([f64; 2], [f64; 2]) {
        (
            [self.input(values, Input::X), self.input(values, Input::Y)],
            [self.input(values, Input::Vx), self.input(values, Input::Vy)],
        )
    }

    /// The bearing at the start, and the equilibrium at the initial inputs if there is one.
    fn start(
        &self,
        values: &[Scalar],
        params: &Parameters,
    ) -> Result<(Bearing, Result<Equilibrium, String>), String> {
        let scales = params.scales();
        let lambda = self.bearing_number(values, params.bearing_number, &scales);
        let point = OperatingPoint {
            load: params.load(),
            bearing_number: lambda,
        };
        let equilibrium = if self.bundle.motion() {
            let position = [params.initial_x, params.initial_y];
            held_equilibrium(params, point, position)
        } else {
            Equilibrium::solve(params, point)
        }
        .map_err(|e| e.to_string());
        let mut bearing = match (self.switch(values, Switch::InitialState), &equilibrium) {
            (1, Ok(eq)) => eq
                .bearing()
                .map_err(|e| format!("the equilibrium cannot start the run: {e}"))?,
            (1, Err(e)) => {
                return Err(format!(
                    "initial_state = 1 asks for the static equilibrium at the initial inputs, \
                     but there is none: {e}"
                ));
            }
            _ => Bearing::new(params.clone()).map_err(|e| describe_parameter_error(&e, params))?,
        };
        if self.bundle.motion() {
            // The journal's velocity at the start is the input's; the film's journal is at
            // the input position.
            let p = bearing.parameters();
            let path = JournalPath::hold(0.0, [p.initial_x, p.initial_y]);
            bearing
                .set_journal_path(Some(path))
                .map_err(|e| e.to_string())?;
        }
        Ok((bearing, equilibrium))
    }

    /// The synchronous coefficients in SI of `equilibrium` at the speed input.
    fn synchronous(
        &self,
        values: &[Scalar],
        equilibrium: &Equilibrium,
        scales: &Scales,
    ) -> Result<CoefficientsSi, String> {
        let whirl = self.input(values, Input::Speed) / scales.frequency;
        let c = equilibrium
            .coefficients(&[whirl])
            .map_err(|e| e.to_string())?[0];
        Ok((c.stiffness_si, c.damping_si))
    }

    /// The motion variant's correction of the film force for inputs set since the last step:
    /// −K (x − x_film) − C (v − v_film), linear in the inputs (docs/interface.md §5).
    fn feedthrough(&self, values: &[Scalar], bearing: &Bearing) -> [f64; 2] {
        if !(self.bundle.motion() && self.inputs_fresh) {
            return [0.0; 2];
        }
        let Some((k, c)) = self.coefficients else {
            return [0.0; 2];
        };
        let scales = bearing.parameters().scales();
        let shaft = bearing.shaft();
        let (x, v) = self.journal_inputs(values);
        let dx = [
            x[0] - scales.length_to_si(shaft.x),
            x[1] - scales.length_to_si(shaft.y),
        ];
        // Referred to the film's journal: where it is and how fast it moves at the end of the
        // last step (the path's velocity, the squeeze velocity the film has).
        let dv = [
            v[0] - scales.velocity_to_si(shaft.u),
            v[1] - scales.velocity_to_si(shaft.v),
        ];
        let row =
            |i: usize| -(k[i][0] * dx[0] + k[i][1] * dx[1] + c[i][0] * dv[0] + c[i][1] * dv[1]);
        [row(0), row(1)]
    }
}

impl BearingModel {
    /// The model of a bundle, not initialised.
    fn of(config: BundleConfig) -> BearingModel {
        let (info, quantities) = model_info(&config);
        BearingModel {
            bundle: Arc::new(Bundle::new(config, info, quantities)),
            bearing: None,
            film_alarm: false,
            coefficients: None,
            inputs_fresh: false,
            reference: Reference::default(),
            ahead: None,
            at: 0.0,
            last_inputs: [f64::NAN; Input::ALL.len()],
            stations: Default::default(),
        }
    }
}

impl Model for BearingModel {
    fn instantiate(resources: Option<&Path>, log: &dyn Log) -> Result<Self, String> {
        let (config, warning) = BundleConfig::from_resources(resources)?;
        if let Some(warning) = warning {
            log.warning(&warning);
        }
        Ok(BearingModel::of(config))
    }

    fn info(&self) -> &ModelInfo {
        &self.bundle.info
    }

    fn layout(&self) -> Layout {
        let bundle = &self.bundle;
        layout::layout(&bundle.config, &bundle.info, &bundle.quantities)
    }

    /// A bundle of `shells` × `stations` of the same coupling (FMI 3.0's structural
    /// parameters), as if bundled so.
    fn configure(&self, structural: &[u64]) -> Result<Self, String> {
        let [shells, stations] = structural else {
            return Err(format!(
                "expected the two structural parameters shells and stations, got {}",
                structural.len()
            ));
        };
        let config = BundleConfig {
            shells: usize::try_from(*shells).unwrap_or(usize::MAX),
            stations: usize::try_from(*stations).unwrap_or(usize::MAX),
            ..self.bundle.config
        };
        config.check()?;
        Ok(BearingModel::of(config))
    }

    fn check_value(&self, variable: &Variable, value: Scalar) -> Result<(), String> {
        match (
            self.bundle.quantities[variable.value_reference as usize],
            value,
        ) {
            (Quantity::Input(Input::Speed), Scalar::Real(x)) if x < 0.0 => Err(format!(
                "`speed` = {x} rad/s is not allowed: expected a number >= 0 (the model has \
                 the journal turning one way, from the leading to the trailing edge)"
            )),
            (Quantity::Parameter(_), Scalar::Integer(n)) if n < 0 => Err(format!(
                "`{}` = {n} is not allowed: expected an integer >= 0",
                variable.name
            )),
            _ => Ok(()),
        }
    }

    fn parameters_changed(&mut self) {
        self.bearing = None;
    }

    fn inputs_changed(&mut self) {
        self.inputs_fresh = true;
    }

    fn initialize(
        &mut self,
        values: &[Scalar],
        experiment: &Experiment,
        log: &dyn Log,
    ) -> Result<(), String> {
        if self.bearing.is_some() {
            return Ok(());
        }
        let (mut params, design) = self.parameters(values)?;
        // fmi2SetupExperiment's tolerance serves the adaptive steps when the host defines one
        // and the `tolerance` parameter was left at its start value (docs/interface.md §4).
        if let Some(tolerance) = experiment.tolerance
            && !self.parameter_changed(values, "tolerance")
        {
            let spec = Parameters::spec("tolerance");
            if spec.range.contains(tolerance) {
                params.tolerance = tolerance;
            } else {
                log.warning(&format!(
                    "fmi2SetupExperiment's tolerance {tolerance} is outside the range {} of \
                     the parameter `tolerance`: its value {} is used",
                    spec.range.describe(1.0),
                    format_number(params.tolerance)
                ));
            }
        }
        Self::validate(&params)?;
        let (mut bearing, equilibrium) = self.start(values, &params)?;
        self.reference = Reference::new(
            &params,
            &design,
            self.switch(values, Switch::OutputInterpolation) == 1,
        );
        self.ahead = None;
        self.last_inputs = [f64::NAN; Input::ALL.len()];
        self.apply_inputs(values, &mut bearing)?;
        self.coefficients = match &equilibrium {
            Ok(eq) => match self.synchronous(values, eq, &params.scales()) {
                Ok(c) => Some(c),
                Err(e) => {
                    log.warning(&format!(
                        "kxx ... cyy are 0 (coefficients_valid false): {e}"
                    ));
                    None
                }
            },
            Err(e) => {
                log.warning(&format!(
                    "kxx ... cyy are 0 (coefficients_valid false): no equilibrium at the \
                     initial inputs: {e}"
                ));
                None
            }
        };
        if self.bundle.motion() {
            self.inputs_fresh = false;
        }
        self.film_alarm = Self::film_alarm(&bearing);
        if self.film_alarm {
            log.log(
                Status::Ok,
                "logEvents",
                "film_alarm raised at the initial state",
            );
        }
        self.bearing = Some(bearing);
        self.stations = Default::default();
        Ok(())
    }

    fn evaluate(&self, values: &[Scalar], wanted: Option<&[u32]>, out: &mut [Scalar]) {
        let bearing = self
            .bearing
            .as_ref()
            .expect("initialised before evaluation");
        match &self.ahead {
            Some(ahead) => ahead.interpolate(
                &self.bundle.quantities,
                self.bundle.journal,
                bearing,
                self.at,
                out,
            ),
            None => self.evaluate_bearing(bearing, values, wanted, out),
        }
    }

    /// The shaft's state and the counters; the forces on the journal; the film's minimum;
    /// the friction; the moments; the coefficients; then each shell's outputs, and each
    /// shell's stations.
    fn evaluation_group(&self, vr: u32) -> u32 {
        let shells = self.bundle.config.shells as u32;
        match self.bundle.quantities.get(vr as usize) {
            Some(Quantity::Output(o)) => match outputs::Source::of(*o) {
                outputs::Source::State => 0,
                outputs::Source::Forces => 1,
                outputs::Source::MinFilm => 2,
                outputs::Source::Friction => 3,
                outputs::Source::Moments => 4,
            },
            Some(Quantity::Coefficient(_)) => 5,
            Some(Quantity::Shell(i, _)) => 6 + *i as u32,
            Some(Quantity::Station(i, _, _)) => 6 + shells + *i as u32,
            _ => 0,
        }
    }

    fn do_step(&mut self, values: &[Scalar], clock: &StepClock, log: &dyn Log) -> StepOutcome {
        let mut bearing = self.bearing.take().expect("initialised before stepping");
        let outcome = self.step_bearing(&mut bearing, values, clock, log);
        self.bearing = Some(bearing);
        outcome
    }

    fn directional_derivative(
        &mut self,
        _values: &[Scalar],
        unknowns: &[u32],
        knowns: &[u32],
        seed: &[f64],
        out: &mut [f64],
    ) -> Result<(), String> {
        if !self.bundle.motion() {
            return Err(
                "directional derivatives are not provided by this force-driven FMU \
                 (providesDirectionalDerivative = false: its outputs do not depend on its \
                 inputs at a communication point); the motion-driven variant \
                 ShellBearingMotion provides them"
                    .into(),
            );
        }
        let (k, c) = self.coefficients.unwrap_or_default();
        let q = &self.bundle.quantities;
        let name = |vr: u32| {
            self.bundle.info.variables.variables()[vr as usize]
                .name
                .clone()
        };
        for (o, &unknown) in out.iter_mut().zip(unknowns) {
            let row = match q[unknown as usize] {
                Quantity::Output(Output::ForceX) => 0,
                Quantity::Output(Output::ForceY) => 1,
                _ => {
                    return Err(format!(
                        "`{}` is not an unknown with a directional derivative: they are \
                         force_x and force_y",
                        name(unknown)
                    ));
                }
            };
            let mut sum = 0.0;
            for (&known, &dv) in knowns.iter().zip(seed) {
                let partial = match q[known as usize] {
                    Quantity::Input(Input::X) => -k[row][0],
                    Quantity::Input(Input::Y) => -k[row][1],
                    Quantity::Input(Input::Vx) => -c[row][0],
                    Quantity::Input(Input::Vy) => -c[row][1],
                    _ => {
                        return Err(format!(
                            "`{}` is not a known of the directional derivatives: they are x, \
                             y, vx and vy",
                            name(known)
                        ));
                    }
                };
                sum += partial * dv;
            }
            *o = sum;
        }
        Ok(())
    }

    fn encode(&self, w: &mut Writer) {
        w.flag(self.film_alarm);
        w.flag(self.coefficients.is_some());
        let (k, c) = self.coefficients.unwrap_or_default();
        for v in k.iter().chain(&c).flatten() {
            w.f64(*v);
        }
        w.flag(self.inputs_fresh);
        w.f64(self.reference.bearing_number);
        w.f64(self.reference.weight[0]);
        w.f64(self.reference.weight[1]);
        w.flag(self.reference.interpolate);
        w.f64(self.at);
        w.f64s(&self.last_inputs);
        w.flag(self.ahead.is_some());
        if let Some(ahead) = &self.ahead {
            ahead.encode(w);
        }
        w.flag(self.bearing.is_some());
        if let Some(bearing) = &self.bearing {
            bearing.encode(w);
        }
    }

    fn decode(&self, r: &mut Reader) -> Result<Self, CodecError> {
        let film_alarm = r.flag()?;
        let valid = r.flag()?;
        let mut m = [[[0.0; 2]; 2]; 2];
        for v in m.iter_mut().flatten().flatten() {
            *v = r.f64()?;
        }
        let inputs_fresh = r.flag()?;
        let reference = Reference {
            bearing_number: r.f64()?,
            weight: [r.f64()?, r.f64()?],
            interpolate: r.flag()?,
        };
        let at = r.f64()?;
        let last_inputs: InputValues = r
            .f64s(Input::ALL.len(), "the last inputs")?
            .try_into()
            .expect("the count was checked");
        let ahead = if r.flag()? {
            let ahead = Ahead::decode(r, self.bundle.info.variables.variables())?;
            if !(ahead.span[0] <= at && at <= ahead.span[1]) {
                return Err(CodecError::Invalid(format!(
                    "the communication point {at} lies outside the step past it, {:?}",
                    ahead.span
                )));
            }
            Some(Box::new(ahead))
        } else {
            None
        };
        if m.iter().flatten().flatten().any(|v| !v.is_finite()) {
            return Err(CodecError::Invalid("non-finite coefficients".into()));
        }
        if !(reference.bearing_number >= 0.0 && reference.bearing_number.is_finite())
            || reference.weight.iter().any(|w| !w.is_finite())
        {
            return Err(CodecError::Invalid(
                "a non-finite or negative reference bearing number or weight".into(),
            ));
        }
        let bearing = if r.flag()? {
            let bearing = Bearing::decode(r)?;
            if bearing.shells() != self.bundle.config.shells {
                return Err(CodecError::Invalid(format!(
                    "the bearing has {} shells; this bundle has {}",
                    bearing.shells(),
                    self.bundle.config.shells
                )));
            }
            Some(bearing)
        } else {
            None
        };
        if let Some(ahead) = &ahead {
            let consistent = ahead.start.shells() == self.bundle.config.shells
                && ahead.start.time() == ahead.span[0]
                && bearing.as_ref().is_some_and(|b| {
                    b.time() == ahead.span[1] && b.mesh().nodes == ahead.start.mesh().nodes
                });
            if !consistent {
                return Err(CodecError::Invalid(
                    "the step past the communication point does not fit the bearing".into(),
                ));
            }
        }
        Ok(BearingModel {
            bundle: Arc::clone(&self.bundle),
            bearing,
            film_alarm,
            coefficients: valid.then_some((m[0], m[1])),
            inputs_fresh,
            reference,
            ahead,
            at,
            last_inputs,
            stations: Default::default(),
        })
    }
}

impl BearingModel {
    /// The value of every input (0 for one this variant does not have).
    fn input_values(&self, values: &[Scalar]) -> InputValues {
        let mut out = [0.0; Input::ALL.len()];
        for (v, vr) in out.iter_mut().zip(&self.bundle.inputs) {
            if let Some(vr) = vr {
                *v = values[*vr].as_f64();
            }
        }
        out
    }

    /// Steps `bearing` towards `target` as [`Bearing::advance_to_within`] does, but for the
    /// step that would land on it: that one is taken as long as the controller asks, and if
    /// it ends past `target` it is kept in `self.ahead` with the outputs at both its ends
    /// (`output_interpolation` = 1). A failure of that step falls back to landing on
    /// `target`.
    fn advance_past(
        &mut self,
        bearing: &mut Bearing,
        target: f64,
        resolution: f64,
        values: &[Scalar],
        inputs: InputValues,
    ) -> Result<crate::bearing::StepReport, StepError> {
        let mut last = crate::bearing::StepReport::default();
        loop {
            let remaining = target - bearing.time();
            if remaining <= resolution {
                bearing.advance_to_within(target, resolution)?;
                return Ok(last);
            }
            let step = bearing.next_step();
            if step < remaining {
                last = bearing.step_towards(target)?;
                continue;
            }
            // Without the solver's work space: formed again only if the bearing goes back.
            let start = Box::new(bearing.detached());
            let t0 = bearing.time();
            match bearing.step_towards(t0 + step) {
                Ok(report) => {
                    last = report;
                    if bearing.time() <= target + resolution {
                        // Shortened (rejected, a contact change, a first step): on.
                        continue;
                    }
                    let mut ends = [values.to_vec(), values.to_vec()];
                    self.evaluate_bearing(&start, values, None, &mut ends[0]);
                    self.evaluate_bearing(bearing, values, None, &mut ends[1]);
                    self.ahead = Some(Box::new(Ahead {
                        span: [t0, bearing.time()],
                        start,
                        inputs,
                        ends,
                    }));
                    return Ok(last);
                }
                Err(_) => {
                    *bearing = start.attached();
                    return bearing.advance_to_within(target, resolution);
                }
            }
        }
    }

    /// Every computed variable of `bearing` (the outputs in SI, the coefficients, the motion
    /// variant's feedthrough) into `out`.
    fn evaluate_bearing(
        &self,
        bearing: &Bearing,
        values: &[Scalar],
        wanted: Option<&[u32]>,
        out: &mut [Scalar],
    ) {
        let quantities = &self.bundle.quantities;
        let stations = self.bundle.config.stations;
        let located = self.stations.get_or_init(|| {
            let length = bearing.parameters().shell_length;
            (0..stations)
                .map(|k| {
                    bearing
                        .mesh()
                        .locate(variables::station_position(length, stations, k))
                })
                .collect()
        });
        outputs::evaluate(
            bearing,
            quantities,
            stations,
            located,
            self.reference.bearing_number,
            wanted,
            out,
        );
        let correction = std::cell::OnceCell::new();
        let correction = || *correction.get_or_init(|| self.feedthrough(values, bearing));
        let visit = |vr: usize| {
            let slot = &mut out[vr];
            match &quantities[vr] {
                Quantity::Output(Output::ForceX) => {
                    *slot = Scalar::Real(slot.as_f64() + correction()[0])
                }
                Quantity::Output(Output::ForceY) => {
                    *slot = Scalar::Real(slot.as_f64() + correction()[1])
                }
                Quantity::Coefficient(c) => {
                    let (k, d) = self.coefficients.unwrap_or_default();
                    *slot = match *c {
                        Coefficient::Stiffness(i, j) => Scalar::Real(k[i][j]),
                        Coefficient::Damping(i, j) => Scalar::Real(d[i][j]),
                        Coefficient::Valid => Scalar::Boolean(self.coefficients.is_some()),
                    }
                }
                _ => {}
            }
        };
        outputs::each_wanted(wanted, quantities.len(), visit);
    }

    fn step_bearing(
        &mut self,
        bearing: &mut Bearing,
        values: &[Scalar],
        clock: &StepClock,
        log: &dyn Log,
    ) -> StepOutcome {
        let inputs = self.input_values(values);
        let scales = bearing.parameters().scales();
        let target = scales.time_from_si(clock.to);
        // The clock is relative to the start of the experiment: its resolution is a few
        // ulps of the elapsed time, however large startTime is.
        let resolution = 16.0 * f64::EPSILON * target.abs();
        if let Some(ahead) = self.ahead.take() {
            if ahead.inputs == inputs && target <= ahead.span[1] {
                // Still inside the internal step past the last communication point.
                self.at = target;
                self.ahead = Some(ahead);
                self.log_film_alarm(bearing, clock.start_time + clock.to, log);
                return StepOutcome::Done;
            }
            if ahead.inputs != inputs {
                // An input changed inside that step: back to its start, and on to this
                // communication point with the inputs it was taken with.
                *bearing = ahead.start.attached();
                let from = scales.time_from_si(clock.from);
                if let Err(error) = bearing.advance_to_within(from, resolution) {
                    return StepOutcome::Discard {
                        reason: describe_step_error(&error, clock.start_time, &scales),
                        reached: scales.time_to_si(bearing.time()),
                    };
                }
            }
            // Otherwise the bearing is at that step's end, before this communication point.
        }
        if let Err(e) = self.apply_inputs(values, bearing) {
            return StepOutcome::Error(e);
        }
        let dt = bearing.parameters().time_step;
        let needed = (target - bearing.time()) / dt;
        if needed > MAX_INTERNAL_STEPS {
            return StepOutcome::Error(format!(
                "communicationStepSize = {} s needs {needed:.0} internal steps of dt = {} s, \
                 more than the limit of {MAX_INTERNAL_STEPS:e} a communication step",
                clock.step,
                scales.time_to_si(dt)
            ));
        }
        if self.bundle.motion() {
            // The journal moves on a straight line from where the film has it to where the
            // inputs put it at the end of the step, x + v·H (docs/interface.md §5).
            let (x, v) = self.journal_inputs(values);
            let shaft = bearing.shaft();
            let path = JournalPath {
                start_time: bearing.time(),
                start: [shaft.x, shaft.y],
                end_time: target,
                end: [
                    scales.length_from_si(x[0] + v[0] * clock.step),
                    scales.length_from_si(x[1] + v[1] * clock.step),
                ],
            };
            if let Err(e) = bearing.set_journal_path(Some(path)) {
                return StepOutcome::Error(format!("the journal's motion: {e}"));
            }
            self.inputs_fresh = false;
        }
        let before = bearing.contact_changes();
        let result = if self.reference.interpolate && inputs == self.last_inputs {
            self.advance_past(bearing, target, resolution, values, inputs)
        } else {
            bearing.advance_to_within(target, resolution)
        };
        self.last_inputs = inputs;
        self.at = target;
        let at = clock.start_time + clock.to;
        match result {
            Ok(report) => {
                if !bearing.state().iter().all(|v| v.is_finite()) {
                    return StepOutcome::Discard {
                        reason: "the bearing's state is no longer finite".into(),
                        reached: clock.from,
                    };
                }
                let changes = bearing.contact_changes() - before;
                if changes > 0 {
                    log.log(
                        Status::Ok,
                        "logEvents",
                        &format!("{changes} contact mode change(s) in the step to {at} s"),
                    );
                }
                if log.enabled("logSteps") {
                    log.log(
                        Status::Ok,
                        "logSteps",
                        &format!(
                            "step to {at} s: {} internal steps in all, last dt = {}, {} Newton \
                             iterations, {} step cuts",
                            bearing.steps(),
                            report.dt,
                            report.newton_iterations,
                            report.step_cuts
                        ),
                    );
                }
                self.log_film_alarm(bearing, at, log);
                StepOutcome::Done
            }
            Err(error) => StepOutcome::Discard {
                reason: describe_step_error(&error, clock.start_time, &scales),
                reached: scales.time_to_si(bearing.time()),
            },
        }
    }
}

/// The film and shells in equilibrium about a journal held at `position`: directly, or, if
/// Newton cannot reach it from the unloaded bearing, from the journal held at the housing
/// centre moved there ([`Equilibrium::with_journal_at`] with that guess).
fn held_equilibrium(
    params: &Parameters,
    point: OperatingPoint,
    position: [f64; 2],
) -> Result<Equilibrium, crate::analysis::EquilibriumError> {
    let direct = Equilibrium::with_journal_at(params, point, position, None);
    if direct.is_ok() {
        return direct;
    }
    // The unloaded start must have its films where the journal is: at the centre.
    let centred = Parameters {
        initial_x: 0.0,
        initial_y: 0.0,
        ..params.clone()
    };
    let centre = Equilibrium::with_journal_at(&centred, point, [0.0; 2], None)?;
    Equilibrium::with_journal_at(params, point, position, Some(&centre))
}

/// A [`StepError`] in seconds from the start of the experiment.
fn describe_step_error(error: &StepError, start_time: f64, scales: &Scales) -> String {
    error.render(&Seconds {
        start_time,
        scales: *scales,
    })
}

/// Test support for the state formats of both FMI fronts: takes `inst`, instantiated and
/// configured, into an internal step past the communication point with its coefficients, so
/// that every optional field of the model's state is there; the number of the table's
/// variables.
#[cfg(test)]
pub(crate) fn into_step_ahead(inst: &mut crate::fmi::instance::Instance<BearingModel>) -> usize {
    use crate::fmi::variables::{Scalar, VarType};
    let table = &inst.template().info().variables;
    let variables = table.variables().len();
    let switches = [table.vr("step_control"), table.vr("output_interpolation")];
    let valid = table.vr("coefficients_valid");
    inst.set(&switches, &[Scalar::Integer(1), Scalar::Integer(1)])
        .unwrap();
    inst.setup_experiment(None, 0.0, None).unwrap();
    inst.enter_initialization_mode().unwrap();
    inst.exit_initialization_mode().unwrap();
    inst.do_step(0.0, 1e-5).unwrap();
    inst.do_step(1e-5, 1e-6).unwrap();
    let coefficients = inst.get(&[valid], VarType::Boolean).unwrap();
    assert_eq!(coefficients, [Scalar::Boolean(true)]);
    variables
}
