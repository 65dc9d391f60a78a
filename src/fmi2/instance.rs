//! One FMU instance: the state machine, the variables, stepping and logging, in safe Rust.
//!
//! The entry points of [`super::functions`] check pointers and call the methods here. An
//! [`Instance`] holds what the host gave it (name, callbacks, the bundle's table and GUID) and
//! a [`Simulation`]: everything an FMU state (FMI 2.0.4 §2.1.8) has to capture, so that
//! fmi2GetFMUstate is a clone of it and fmi2SetFMUstate a clone back.

use std::ffi::CString;

use crate::bearing::{Bearing, StepError};
use crate::model::scales::Scales;
use crate::model::{ParameterError, Parameters, SolverControls};

use super::types::{fmi2CallbackFunctions, fmi2Status};
use super::variables::{
    Causality, Input, LOG_CATEGORIES, Output, Param, Quantity, Scalar, ShellOutput, StationOutput,
    VarType, Variable, VariableTable, fmu_name_of_field, station_position,
};

/// Marks a live [`Instance`]; cleared when it is freed (see [`super::ffi::instance_of`]).
pub const INSTANCE_MAGIC: u64 = 0x5348_4252_4e47_4649; // "SHBRNGFI"

/// The states of the Co-Simulation state machine (FMI 2.0.4 §4.2.4) this FMU can be in.
/// `stepInProgress` and `stepCanceled` never occur: steps are synchronous.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Phase {
    /// After fmi2Instantiate or fmi2Reset.
    Instantiated,
    /// Between fmi2EnterInitializationMode and fmi2ExitInitializationMode.
    InitializationMode,
    /// Ready for fmi2DoStep.
    StepComplete,
    /// fmi2DoStep returned fmi2Discard; the last good state is kept.
    StepFailed,
    /// After fmi2Terminate.
    Terminated,
    /// A function returned fmi2Error.
    Error,
}

/// Bit masks of [`Phase`]s, for the state checks of each entry point.
pub mod mask {
    /// Instantiated.
    pub const INSTANTIATED: u32 = 1;
    /// Initialization mode.
    pub const INITIALIZATION_MODE: u32 = 2;
    /// stepComplete.
    pub const STEP_COMPLETE: u32 = 4;
    /// stepFailed.
    pub const STEP_FAILED: u32 = 8;
    /// Terminated.
    pub const TERMINATED: u32 = 16;
    /// Error.
    pub const ERROR: u32 = 32;
    /// Every state.
    pub const ANY: u32 = 63;
    /// Where values may be read (fmi2GetReal and friends).
    pub const GET: u32 = INITIALIZATION_MODE | STEP_COMPLETE | STEP_FAILED | TERMINATED | ERROR;
    /// Where values may be written (fmi2SetReal and friends).
    pub const SET: u32 = INSTANTIATED | INITIALIZATION_MODE | STEP_COMPLETE;
    /// Where the status getters answer.
    pub const STATUS: u32 = STEP_COMPLETE | STEP_FAILED | TERMINATED;
}

impl Phase {
    /// Its bit in [`mask`].
    pub fn bit(self) -> u32 {
        match self {
            Phase::Instantiated => mask::INSTANTIATED,
            Phase::InitializationMode => mask::INITIALIZATION_MODE,
            Phase::StepComplete => mask::STEP_COMPLETE,
            Phase::StepFailed => mask::STEP_FAILED,
            Phase::Terminated => mask::TERMINATED,
            Phase::Error => mask::ERROR,
        }
    }

    /// Its name in the standard's state machine.
    pub fn describe(self) -> &'static str {
        match self {
            Phase::Instantiated => "Instantiated",
            Phase::InitializationMode => "Initialization Mode",
            Phase::StepComplete => "stepComplete",
            Phase::StepFailed => "stepFailed (after fmi2Discard)",
            Phase::Terminated => "Terminated",
            Phase::Error => {
                "Error (after fmi2Error: call fmi2Reset, fmi2SetFMUstate or fmi2FreeInstance)"
            }
        }
    }

    /// The tag of the serialized form.
    pub fn tag(self) -> u8 {
        match self {
            Phase::Instantiated => 0,
            Phase::InitializationMode => 1,
            Phase::StepComplete => 2,
            Phase::StepFailed => 3,
            Phase::Terminated => 4,
            Phase::Error => 5,
        }
    }

    /// The phase of a tag.
    pub fn from_tag(tag: u8) -> Option<Phase> {
        Some(match tag {
            0 => Phase::Instantiated,
            1 => Phase::InitializationMode,
            2 => Phase::StepComplete,
            3 => Phase::StepFailed,
            4 => Phase::Terminated,
            5 => Phase::Error,
            _ => return None,
        })
    }
}

/// A log category of [`LOG_CATEGORIES`], by position.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Category {
    /// logStatusError (always on).
    Error = 0,
    /// logStatusDiscard (always on).
    Discard = 1,
    /// logStatusWarning.
    Warning = 2,
    /// logEvents.
    Events = 3,
    /// logSteps.
    Steps = 4,
    /// logCalls.
    Calls = 5,
}

/// Why a call failed: the status to return and the message to log.
#[derive(Debug, Clone, PartialEq)]
pub struct Failure {
    /// fmi2Error (or worse).
    pub status: fmi2Status,
    /// What was expected and what was found.
    pub message: String,
}

impl Failure {
    /// An fmi2Error with `message`.
    pub fn error(message: impl Into<String>) -> Failure {
        Failure {
            status: fmi2Status::fmi2Error,
            message: message.into(),
        }
    }
}

/// The result of an entry point's body.
pub type Outcome = Result<fmi2Status, Failure>;

/// A step that could not be completed.
#[derive(Debug, Clone, PartialEq)]
pub struct StepFailure {
    /// fmi2LastSuccessfulTime \[s\].
    pub last_successful_time: f64,
    /// The logged reason.
    pub reason: String,
}

/// Everything an FMU state captures: the phase, the values of the parameters and inputs,
/// the experiment's times, the bearing, and the record of a failed step.
#[derive(Debug, Clone)]
pub struct Simulation {
    /// The state machine's state.
    pub phase: Phase,
    /// Current values of the parameters and inputs, by value reference (outputs hold their
    /// start value or a placeholder and are never read from here).
    pub values: Vec<Scalar>,
    /// fmi2SetupExperiment's startTime \[s\].
    pub start_time: f64,
    /// fmi2SetupExperiment's stopTime, if defined \[s\].
    pub stop_time: Option<f64>,
    /// The current communication point \[s\].
    pub time: f64,
    /// The bearing, once built (at fmi2ExitInitializationMode, or when an output is read in
    /// Initialization Mode).
    pub bearing: Option<Bearing>,
    /// Set when fmi2DoStep returned fmi2Discard.
    pub failure: Option<StepFailure>,
    /// `film_alarm` as last reported in logEvents.
    pub film_alarm: bool,
}

impl Simulation {
    /// The instantiated state with every start value.
    pub fn new(table: &VariableTable) -> Simulation {
        Simulation {
            phase: Phase::Instantiated,
            values: table
                .variables()
                .iter()
                .map(|v| {
                    v.start.unwrap_or(match v.var_type {
                        VarType::Real => Scalar::Real(0.0),
                        VarType::Integer => Scalar::Integer(0),
                        VarType::Boolean => Scalar::Boolean(false),
                    })
                })
                .collect(),
            start_time: 0.0,
            stop_time: None,
            time: 0.0,
            bearing: None,
            failure: None,
            film_alarm: false,
        }
    }
}

/// One FMU instance (the target of an `fmi2Component`).
pub struct Instance {
    /// [`INSTANCE_MAGIC`] while alive.
    pub magic: u64,
    name: CString,
    callbacks: fmi2CallbackFunctions,
    logging_at_instantiation: bool,
    categories: [bool; LOG_CATEGORIES.len()],
    table: VariableTable,
    guid: String,
    /// The simulation proper.
    pub sim: Simulation,
    /// Output values of the current bearing state, by value reference; `None` when stale.
    outputs: Option<Vec<Scalar>>,
    /// Addresses of the FMU states this instance made and has not freed.
    pub states: std::collections::HashSet<usize>,
}

/// Replaces every '%' by "%%" (and NUL by "\0"), so a printf-style logger prints the text
/// literally.
pub fn escape_for_printf(message: &str) -> String {
    let mut out = String::with_capacity(message.len() + 8);
    for ch in message.chars() {
        match ch {
            '%' => out.push_str("%%"),
            '\0' => out.push_str("\\0"),
            c => out.push(c),
        }
    }
    out
}

fn cstring(text: &str) -> CString {
    CString::new(text.replace('\0', "\\0")).expect("NULs replaced")
}

impl Instance {
    /// A new instance in the Instantiated state.
    pub fn new(
        name: &str,
        callbacks: fmi2CallbackFunctions,
        logging_on: bool,
        table: VariableTable,
        guid: String,
    ) -> Instance {
        let sim = Simulation::new(&table);
        Instance {
            magic: INSTANCE_MAGIC,
            name: cstring(name),
            callbacks,
            logging_at_instantiation: logging_on,
            categories: Self::initial_categories(logging_on),
            table,
            guid,
            sim,
            outputs: None,
            states: Default::default(),
        }
    }

    /// Errors, discards and warnings are on; the debug categories follow `loggingOn`.
    fn initial_categories(logging_on: bool) -> [bool; LOG_CATEGORIES.len()] {
        let mut on = [logging_on; LOG_CATEGORIES.len()];
        on[Category::Error as usize] = true;
        on[Category::Discard as usize] = true;
        on[Category::Warning as usize] = true;
        on
    }

    /// The variable table of this bundle.
    pub fn table(&self) -> &VariableTable {
        &self.table
    }

    /// The GUID this instance was made for.
    pub fn guid(&self) -> &str {
        &self.guid
    }

    /// The current state.
    pub fn phase(&self) -> Phase {
        self.sim.phase
    }

    /// Moves to `phase`.
    pub fn set_phase(&mut self, phase: Phase) {
        self.sim.phase = phase;
    }

    /// Sends `message` to the host's logger under `category`, if that category is on
    /// (logStatusError always is). '%' is escaped for printf.
    pub fn log(&self, status: fmi2Status, category: Category, message: &str) {
        if !self.categories[category as usize] {
            return;
        }
        let Some(logger) = self.callbacks.logger else {
            return;
        };
        let text = cstring(&escape_for_printf(message));
        let category_name = cstring(LOG_CATEGORIES[category as usize].0);
        // SAFETY: the host's logger, called with valid NUL-terminated strings that outlive the
        // call and a format without conversions (every '%' is doubled), so no variadic
        // argument is read.
        unsafe {
            logger(
                self.callbacks.component_environment,
                self.name.as_ptr(),
                status,
                category_name.as_ptr(),
                text.as_ptr(),
            )
        };
    }

    /// fmi2SetDebugLogging (FMI 2.0.4 §2.1.5): with no categories, every category follows
    /// `on` (logStatusError stays on); otherwise the named ones do.
    pub fn set_debug_logging(&mut self, on: bool, categories: &[&str]) -> Outcome {
        if categories.is_empty() {
            self.categories = [on; LOG_CATEGORIES.len()];
        } else {
            let mut indices = Vec::with_capacity(categories.len());
            for name in categories {
                let Some(i) = LOG_CATEGORIES.iter().position(|(n, _)| n == name) else {
                    let known: Vec<&str> = LOG_CATEGORIES.iter().map(|(n, _)| *n).collect();
                    return Err(Failure::error(format!(
                        "unknown log category `{name}`; the categories are {}",
                        known.join(", ")
                    )));
                };
                indices.push(i);
            }
            for i in indices {
                self.categories[i] = on;
            }
        }
        // Errors, and the reasons a step was discarded (INTERFACE.md: a discard comes "with
        // a logged reason"), cannot be switched off.
        self.categories[Category::Error as usize] = true;
        self.categories[Category::Discard as usize] = true;
        Ok(fmi2Status::fmi2OK)
    }

    /// fmi2Reset (FMI 2.0.4 §2.1.6): back to the state after fmi2Instantiate, every variable
    /// at its start value, logging as at instantiation. Saved FMU states stay valid.
    pub fn reset(&mut self) -> Outcome {
        self.sim = Simulation::new(&self.table);
        self.outputs = None;
        self.categories = Self::initial_categories(self.logging_at_instantiation);
        Ok(fmi2Status::fmi2OK)
    }

    /// fmi2SetupExperiment (FMI 2.0.4 §2.1.6). The tolerance is ignored: the solver's
    /// tolerance is the parameter `newton_tolerance`.
    pub fn setup_experiment(&mut self, start: f64, stop: Option<f64>) -> Outcome {
        if !start.is_finite() {
            return Err(Failure::error(format!(
                "startTime = {start} is not allowed: expected a finite number"
            )));
        }
        if let Some(stop) = stop.filter(|&stop| !(stop.is_finite() && stop >= start)) {
            return Err(Failure::error(format!(
                "stopTime = {stop} is not allowed: expected a finite number >= startTime = {start}"
            )));
        }
        self.sim.start_time = start;
        self.sim.stop_time = stop;
        self.sim.time = start;
        Ok(fmi2Status::fmi2OK)
    }

    /// fmi2EnterInitializationMode.
    pub fn enter_initialization_mode(&mut self) -> Outcome {
        self.sim.phase = Phase::InitializationMode;
        Ok(fmi2Status::fmi2OK)
    }

    /// fmi2ExitInitializationMode: builds the bearing from the parameters (fmi2Error naming
    /// the first invalid one) and moves to stepComplete.
    pub fn exit_initialization_mode(&mut self) -> Outcome {
        self.ensure_bearing()?;
        self.sim.phase = Phase::StepComplete;
        self.sim.time = self.sim.start_time;
        let alarm = self.current_film_alarm();
        self.sim.film_alarm = alarm;
        if alarm {
            self.log(
                fmi2Status::fmi2OK,
                Category::Events,
                "film_alarm raised at the initial state",
            );
        }
        Ok(fmi2Status::fmi2OK)
    }

    /// fmi2Terminate.
    pub fn terminate(&mut self) -> Outcome {
        self.sim.phase = Phase::Terminated;
        Ok(fmi2Status::fmi2OK)
    }

    fn real(&self, param: Param) -> f64 {
        match self.sim.values[self.table.parameter_vr(param) as usize] {
            Scalar::Real(v) => v,
            other => unreachable!("{param:?} is a Real, found {other:?}"),
        }
    }

    fn count(&self, param: Param) -> usize {
        match self.sim.values[self.table.parameter_vr(param) as usize] {
            // Negative counts are refused by the setter.
            Scalar::Integer(v) => v.max(0) as usize,
            other => unreachable!("{param:?} is an Integer, found {other:?}"),
        }
    }

    fn input(&self, input: Input) -> f64 {
        let index = self
            .table
            .variables()
            .iter()
            .position(|v| v.quantity == Quantity::Input(input))
            .expect("every input is in the table");
        match self.sim.values[index] {
            Scalar::Real(v) => v,
            other => unreachable!("{input:?} is a Real, found {other:?}"),
        }
    }

    /// The SI scales of the current parameter values.
    pub fn scales(&self) -> Scales {
        Scales {
            clearance: self.real(Param::ClearanceScale),
            length: self.real(Param::LengthScale),
            ambient_pressure: self.real(Param::AmbientPressure),
            frequency: self.real(Param::FrequencyScale),
            axial_length: self.real(Param::AxialLength),
            speed_ref: self.real(Param::SpeedRef),
        }
    }

    /// (l_x, l_y) of the load inputs, and Λ at the speed input.
    fn dimensionless_inputs(&self, scales: &Scales) -> ([f64; 2], f64) {
        let gamma = self.real(Param::Gamma);
        (
            [
                scales.load_from_si(self.input(Input::LoadX), gamma),
                scales.load_from_si(self.input(Input::LoadY), gamma),
            ],
            scales.bearing_number(self.real(Param::Lambda), self.input(Input::Speed)),
        )
    }

    /// The dimensionless [`Parameters`] of the current values (MODEL.md §6 conversions).
    pub fn parameters(&self) -> Result<Parameters, Failure> {
        let scales = self.scales();
        if let Err((name, value)) = scales.validate() {
            let fmu = match name {
                "clearance" => "clearance_scale",
                "length" => "length_scale",
                "frequency" => "frequency_scale",
                other => other,
            };
            return Err(Failure::error(format!(
                "parameter `{fmu}` = {value} is not allowed: expected a finite number > 0"
            )));
        }
        let limit = self.real(Param::MinFilmLimit);
        if limit < 0.0 {
            return Err(Failure::error(format!(
                "parameter `min_film_limit` = {limit} m is not allowed: expected a number >= 0"
            )));
        }
        let (load, bearing_number) = self.dimensionless_inputs(&scales);
        Ok(Parameters {
            shells: self.table.shells(),
            intervals: self.count(Param::Intervals),
            bearing_number,
            squeeze_number: self.real(Param::Sigma),
            journal_coefficient: self.real(Param::Gamma),
            flexural_rigidity: self.real(Param::FlexuralRigidity),
            curvature: self.real(Param::Kappa),
            shell_length: self.real(Param::ShellLength),
            spring_stiffness: self.real(Param::C3),
            step_height: self.real(Param::StepHeight),
            mean_clearance: self.real(Param::MeanClearance),
            first_pivot_angle: self.real(Param::Theta1),
            alpha_over_beta: self.real(Param::AlphaOverBeta),
            gamma_fraction: self.real(Param::GammaFraction),
            shell_arc: Some(self.real(Param::ShellArc)),
            load,
            time_step: self.real(Param::Dt),
            implicitness: self.real(Param::Implicitness),
            initial_position: [
                scales.length_from_si(self.real(Param::X0)),
                scales.length_from_si(self.real(Param::Y0)),
            ],
            initial_velocity: [
                scales.velocity_from_si(self.real(Param::Vx0)),
                scales.velocity_from_si(self.real(Param::Vy0)),
            ],
            mesh_grading: self.real(Param::MeshGrading),
            solver: SolverControls {
                newton_tolerance: self.real(Param::NewtonTolerance),
                max_newton_iterations: self.count(Param::MaxNewtonIterations),
                max_active_set_passes: self.count(Param::MaxActiveSetPasses),
                max_step_cuts: self.count(Param::MaxStepCuts),
                contact_tolerance: self.real(Param::ContactTolerance),
                ..SolverControls::default()
            },
        })
    }

    /// Builds the bearing if there is none yet.
    fn ensure_bearing(&mut self) -> Result<(), Failure> {
        if self.sim.bearing.is_none() {
            let params = self.parameters()?;
            let bearing = Bearing::new(params).map_err(|e| parameter_failure(&e))?;
            self.sim.bearing = Some(bearing);
            self.outputs = None;
        }
        Ok(())
    }

    /// The variable of `vr`, checked to be of type `var_type`.
    fn variable(&self, vr: u32, var_type: VarType) -> Result<&Variable, Failure> {
        let Some(v) = self.table.get(vr) else {
            return Err(Failure::error(format!(
                "value reference {vr} is not a variable of this FMU (valid: 0 to {})",
                self.table.variables().len() - 1
            )));
        };
        if v.var_type != var_type {
            let article = |t: VarType| if t == VarType::Integer { "an" } else { "a" };
            return Err(Failure::error(format!(
                "value reference {vr} is `{}`, {} {:?}, not {} {var_type:?}",
                v.name,
                article(v.var_type),
                v.var_type,
                article(var_type)
            )));
        }
        Ok(v)
    }

    /// fmi2GetReal, fmi2GetInteger, fmi2GetBoolean (FMI 2.0.4 §2.1.7): the values of `vrs`,
    /// which must all be of `var_type`.
    pub fn get(&mut self, vrs: &[u32], var_type: VarType) -> Result<Vec<Scalar>, Failure> {
        let mut needs_outputs = false;
        for &vr in vrs {
            let v = self.variable(vr, var_type)?;
            needs_outputs |= v.causality == Causality::Output;
        }
        if needs_outputs {
            self.ensure_outputs()?;
        }
        Ok(vrs
            .iter()
            .map(|&vr| {
                let v = &self.table.variables()[vr as usize];
                if v.causality == Causality::Output {
                    self.outputs.as_ref().expect("computed above")[vr as usize]
                } else {
                    self.sim.values[vr as usize]
                }
            })
            .collect())
    }

    /// fmi2SetReal, fmi2SetInteger, fmi2SetBoolean (FMI 2.0.4 §2.1.7): checks every value
    /// first, then sets them all (nothing is set if one is refused).
    pub fn set(&mut self, vrs: &[u32], values: &[Scalar]) -> Outcome {
        let mut parameters_changed = false;
        for (&vr, value) in vrs.iter().zip(values) {
            let v = self.variable(vr, value.var_type())?;
            match v.causality {
                Causality::Output => {
                    return Err(Failure::error(format!(
                        "`{}` (value reference {vr}) is an output and cannot be set",
                        v.name
                    )));
                }
                Causality::Parameter if self.sim.phase == Phase::StepComplete => {
                    return Err(Failure::error(format!(
                        "`{}` is a fixed parameter: set it before fmi2ExitInitializationMode",
                        v.name
                    )));
                }
                Causality::Parameter => parameters_changed = true,
                Causality::Input => {}
            }
            check_value(v, *value)?;
        }
        for (&vr, value) in vrs.iter().zip(values) {
            self.sim.values[vr as usize] = *value;
        }
        if parameters_changed {
            // Built lazily in Initialization Mode from the old values: build it again.
            self.sim.bearing = None;
            self.outputs = None;
        }
        Ok(fmi2Status::fmi2OK)
    }

    fn current_film_alarm(&self) -> bool {
        match &self.sim.bearing {
            Some(b) => {
                self.scales().length_to_si(b.min_film().value) < self.real(Param::MinFilmLimit)
            }
            None => false,
        }
    }

    /// fmi2DoStep (FMI 2.0.4 §4.2.2, INTERFACE.md): applies the inputs, advances by internal
    /// steps of `dt` landing on `current + step`, and returns fmi2OK, or fmi2Discard with the
    /// reason logged when the bearing cannot complete the step (the last accepted internal
    /// step is kept and reported by fmi2GetRealStatus(fmi2LastSuccessfulTime)).
    pub fn do_step(&mut self, current: f64, step: f64) -> Outcome {
        if !(step.is_finite() && step > 0.0) {
            return Err(Failure::error(format!(
                "communicationStepSize = {step} s is not allowed: expected a finite number > 0"
            )));
        }
        let now = self.sim.time;
        let tolerance = 1e-12 + 1e-9 * now.abs().max(step);
        if !current.is_finite() || (current - now).abs() > tolerance {
            return Err(Failure::error(format!(
                "currentCommunicationPoint = {current} s is not the FMU's time {now} s \
                 (the end of the last step)"
            )));
        }
        let target = current + step;
        if let Some(stop) = self
            .sim
            .stop_time
            .filter(|&stop| target > stop + 1e-12 + 1e-9 * stop.abs())
        {
            return Err(Failure::error(format!(
                "a step to {target} s passes the stopTime {stop} s of fmi2SetupExperiment"
            )));
        }
        let scales = self.scales();
        let (load, bearing_number) = self.dimensionless_inputs(&scales);
        let start_time = self.sim.start_time;
        let contact_changes_before;
        let result = {
            let bearing = self.sim.bearing.as_mut().expect("built at initialisation");
            bearing.set_load(load).map_err(|e| parameter_failure(&e))?;
            bearing
                .set_bearing_number(bearing_number)
                .map_err(|e| parameter_failure(&e))?;
            contact_changes_before = bearing.contact_changes();
            let resolution = clock_resolution(target, start_time, &scales);
            bearing.advance_to_within(scales.time_from_si(target - start_time), resolution)
        };
        self.outputs = None;
        let bearing = self.sim.bearing.as_ref().expect("built at initialisation");
        match result {
            Ok(report) => {
                self.sim.time = target;
                let changes = bearing.contact_changes() - contact_changes_before;
                if changes > 0 {
                    self.log(
                        fmi2Status::fmi2OK,
                        Category::Events,
                        &format!("{changes} contact mode change(s) in the step to {target} s"),
                    );
                }
                self.log(
                    fmi2Status::fmi2OK,
                    Category::Steps,
                    &format!(
                        "step to {target} s: {} internal steps in all, last dt = {}, {} Newton \
                         iterations, {} step cuts",
                        bearing.steps(),
                        report.dt,
                        report.newton_iterations,
                        report.step_cuts
                    ),
                );
                let alarm = self.current_film_alarm();
                if alarm != self.sim.film_alarm {
                    self.sim.film_alarm = alarm;
                    self.log(
                        fmi2Status::fmi2OK,
                        Category::Events,
                        &format!(
                            "film_alarm {} at {target} s (min_film {} m, limit {} m)",
                            if alarm { "raised" } else { "cleared" },
                            scales.length_to_si(bearing.min_film().value),
                            self.real(Param::MinFilmLimit)
                        ),
                    );
                }
                Ok(fmi2Status::fmi2OK)
            }
            Err(error) => {
                let reached = start_time + scales.time_to_si(bearing.time());
                let reason = describe_step_error(&error, &scales, start_time);
                let message = format!(
                    "the step from {current} s to {target} s could not be completed: {reason}; \
                     the state of {reached} s (the last accepted internal step) is kept"
                );
                self.sim.failure = Some(StepFailure {
                    last_successful_time: reached,
                    reason: reason.clone(),
                });
                self.sim.phase = Phase::StepFailed;
                self.log(
                    fmi2Status::fmi2Discard,
                    Category::Discard,
                    &format!("fmi2DoStep: {message}"),
                );
                Ok(fmi2Status::fmi2Discard)
            }
        }
    }

    /// fmi2GetRealStatus(fmi2LastSuccessfulTime): the end of the last completed step, or of
    /// the last accepted internal step of a discarded one.
    pub fn last_successful_time(&self) -> f64 {
        match &self.sim.failure {
            Some(f) => f.last_successful_time,
            None => self.sim.time,
        }
    }

    /// fmi2GetBooleanStatus(fmi2Terminated): true once a step was discarded (the bearing
    /// cannot go on from there).
    pub fn terminated(&self) -> bool {
        self.sim.failure.is_some()
    }

    /// Replaces the simulation (fmi2SetFMUstate, fmi2DeSerializeFMUstate).
    pub fn restore(&mut self, sim: Simulation) {
        self.sim = sim;
        self.outputs = None;
    }

    fn ensure_outputs(&mut self) -> Result<(), Failure> {
        self.ensure_bearing()?;
        if self.outputs.is_none() {
            self.outputs = Some(self.evaluate_outputs());
        }
        Ok(())
    }

    /// Every output of the current bearing state, in SI, by value reference.
    fn evaluate_outputs(&self) -> Vec<Scalar> {
        let bearing = self.sim.bearing.as_ref().expect("built by ensure_bearing");
        let scales = self.scales();
        let shaft = bearing.shaft();
        let force = bearing.film_force();
        let min = bearing.min_film();
        let limit = self.real(Param::MinFilmLimit);
        let last = bearing.last_step();
        let shell_length = bearing.parameters().shell_length;
        let stations = self.table.stations();
        let shells: Vec<ShellSnapshot> = (0..bearing.shells())
            .map(|i| {
                let view = bearing.shell(i);
                let xs: Vec<f64> = (0..stations)
                    .map(|k| station_position(shell_length, stations, k))
                    .collect();
                ShellSnapshot {
                    force: view.film_force(),
                    min_film: view.min_film().value,
                    forces: view.forces(),
                    spring_gap: view.spring_gap(),
                    shell_gap: view.shell_gap(),
                    spring_contact: view.spring_contact(),
                    shell_contact: view.shell_contact(),
                    pressure: xs.iter().map(|&x| view.pressure_at(x)).collect(),
                    film: xs.iter().map(|&x| view.film_at(x)).collect(),
                    angle: xs.iter().map(|&x| view.angle_at(x)).collect(),
                }
            })
            .collect();
        let count = |n: u64| Scalar::Integer(n.min(i32::MAX as u64) as i32);
        self.table
            .variables()
            .iter()
            .map(|v| match v.quantity {
                Quantity::Parameter(_) | Quantity::Input(_) => {
                    self.sim.values[v.value_reference as usize]
                }
                Quantity::Output(o) => match o {
                    Output::X => Scalar::Real(scales.length_to_si(shaft.x)),
                    Output::Y => Scalar::Real(scales.length_to_si(shaft.y)),
                    Output::Vx => Scalar::Real(scales.velocity_to_si(shaft.u)),
                    Output::Vy => Scalar::Real(scales.velocity_to_si(shaft.v)),
                    Output::ForceX => Scalar::Real(scales.force_to_si(force[0])),
                    Output::ForceY => Scalar::Real(scales.force_to_si(force[1])),
                    Output::MinFilm => Scalar::Real(scales.length_to_si(min.value)),
                    Output::MinFilmShell => count(min.shell as u64 + 1),
                    Output::MinFilmAngle => Scalar::Real(min.angle),
                    Output::FilmAlarm => Scalar::Boolean(scales.length_to_si(min.value) < limit),
                    Output::InternalSteps => count(bearing.steps()),
                    Output::NewtonIterations => count(last.newton_iterations as u64),
                },
                Quantity::Shell(i, o) => {
                    let s = &shells[i];
                    match o {
                        ShellOutput::ForceX => Scalar::Real(scales.force_to_si(s.force[0])),
                        ShellOutput::ForceY => Scalar::Real(scales.force_to_si(s.force[1])),
                        ShellOutput::MinFilm => Scalar::Real(scales.length_to_si(s.min_film)),
                        ShellOutput::F0 => Scalar::Real(scales.force_to_si(s.forces.f0)),
                        ShellOutput::F1 => Scalar::Real(scales.force_to_si(s.forces.f1)),
                        ShellOutput::F2 => Scalar::Real(scales.force_to_si(s.forces.f2)),
                        ShellOutput::F3 => Scalar::Real(scales.force_to_si(s.forces.f3)),
                        ShellOutput::SpringGap => Scalar::Real(scales.length_to_si(s.spring_gap)),
                        ShellOutput::ShellGap => Scalar::Real(scales.length_to_si(s.shell_gap)),
                        ShellOutput::SpringContact => Scalar::Boolean(s.spring_contact),
                        ShellOutput::ShellContact => Scalar::Boolean(s.shell_contact),
                    }
                }
                Quantity::Station(i, k, o) => {
                    let s = &shells[i];
                    Scalar::Real(match o {
                        StationOutput::Pressure => scales.pressure_to_si(s.pressure[k]),
                        StationOutput::Film => scales.length_to_si(s.film[k]),
                        StationOutput::Angle => s.angle[k],
                    })
                }
            })
            .collect()
    }
}

/// The resolution of the bearing's (dimensionless) clock at the communication point `target`
/// \[s\]: a few ulps of the SI times the host passes, in units of 1/ν. At 1000 s an ulp is
/// 1.1e-13 s, 5.7e-11 in units of 1/ν at 500 Hz: far more than the 1e-9·dt (2e-12) that
/// [`Bearing::advance_to`] takes for round-off near t = 0, and when the run starts late
/// (start time 1000 s) the bearing's own clock is still small. Passed to
/// [`Bearing::advance_to_within`], so that no communication step ends with a sliver of an
/// internal step.
fn clock_resolution(target: f64, start_time: f64, scales: &Scales) -> f64 {
    16.0 * f64::EPSILON * scales.time_from_si(target.abs() + start_time.abs())
}

/// The per-shell values behind the `shell[i].…` outputs (dimensionless).
struct ShellSnapshot {
    force: [f64; 2],
    min_film: f64,
    forces: crate::bearing::ShellForces,
    spring_gap: f64,
    shell_gap: f64,
    spring_contact: bool,
    shell_contact: bool,
    pressure: Vec<f64>,
    film: Vec<f64>,
    angle: Vec<f64>,
}

/// Checks a value about to be set: reals finite, `speed` >= 0, counts >= 0.
fn check_value(v: &Variable, value: Scalar) -> Result<(), Failure> {
    match value {
        Scalar::Real(x) if !x.is_finite() => Err(Failure::error(format!(
            "`{}` = {x} is not allowed: expected a finite number",
            v.name
        ))),
        Scalar::Real(x) if v.quantity == Quantity::Input(Input::Speed) && x < 0.0 => {
            Err(Failure::error(format!(
                "`speed` = {x} rad/s is not allowed: expected a number >= 0 (the model has \
                 the journal turning one way, from the leading to the trailing edge)"
            )))
        }
        Scalar::Integer(n) if n < 0 => Err(Failure::error(format!(
            "`{}` = {n} is not allowed: expected an integer >= 0",
            v.name
        ))),
        _ => Ok(()),
    }
}

/// A [`ParameterError`] in the FMU's names.
fn parameter_failure(e: &ParameterError) -> Failure {
    match fmu_name_of_field(e.name) {
        Some(fmu) => Failure::error(format!(
            "invalid parameters: {e} (FMU variable `{fmu}`; values are dimensionless there, \
             converted with the scales)"
        )),
        None => Failure::error(format!("invalid parameters: {e}")),
    }
}

/// A [`StepError`] in SI time and the FMU's numbering (shells from 1). The error's `time` is
/// where the failed internal step began; that step may have been cut and its first parts
/// accepted (the state kept is then later), so the text says "in the internal step that
/// began at", never "at".
fn describe_step_error(e: &StepError, scales: &Scales, start: f64) -> String {
    let t = |time: f64| start + scales.time_to_si(time);
    match e {
        StepError::InvalidStep { dt } => {
            format!("the internal step {dt} is not a finite positive number")
        }
        StepError::NewtonFailed {
            time,
            dt,
            iterations,
            reason,
        } => format!(
            "Newton's method did not converge in the internal step that began at t = {} s, \
             even with the step cut to {} s ({iterations} iterations: {reason})",
            t(*time),
            scales.time_to_si(*dt)
        ),
        StepError::NoFeasibleContacts { time, dt } => format!(
            "no contact modes satisfy every inequality in the internal step that began at \
             t = {} s (smallest step {} s)",
            t(*time),
            scales.time_to_si(*dt)
        ),
        StepError::FilmCollapsed { time, shell, x } => format!(
            "the film collapsed on shell {} at x = {x} in the internal step that began at \
             t = {} s (the journal touches the shell; the load may be beyond the bearing's \
             capacity or the speed too low)",
            shell + 1,
            t(*time)
        ),
    }
}

/// An instance of the default bundle with no logger, for the unit tests of this layer.
#[cfg(test)]
pub(crate) fn test_instance() -> Instance {
    let callbacks = fmi2CallbackFunctions {
        logger: None,
        allocate_memory: None,
        free_memory: None,
        step_finished: None,
        component_environment: std::ptr::null_mut(),
    };
    let table = VariableTable::new(4, 21);
    let guid = super::model_description::guid(&table);
    Instance::new("test", callbacks, false, table, guid)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn instance() -> Instance {
        test_instance()
    }

    #[test]
    fn default_values_give_the_papers_parameters() {
        let inst = instance();
        let p = inst.parameters().unwrap();
        let paper = Parameters::default();
        assert!((p.load[1] - 120.0).abs() < 1e-12, "{}", p.load[1]);
        assert_eq!(p.load[0], 0.0);
        assert_eq!(p.bearing_number, paper.bearing_number);
        let p = Parameters {
            load: paper.load,
            shell_arc: None,
            ..p
        };
        // shell_arc is given explicitly as 2π/4; equal to the default's arc.
        assert_eq!(p, paper);
        assert_eq!(inst.parameters().unwrap().arc(), paper.arc());
    }

    #[test]
    fn setters_refuse_bad_values_and_set_nothing() {
        let mut inst = instance();
        let t = inst.table().clone();
        let speed = t.by_name("speed").unwrap().value_reference;
        let load_y = t.by_name("load_y").unwrap().value_reference;
        let x = t.by_name("x").unwrap().value_reference;
        let lambda = t.by_name("Lambda").unwrap().value_reference;
        let e = inst
            .set(
                &[speed, load_y],
                &[Scalar::Real(1.0), Scalar::Real(f64::NAN)],
            )
            .unwrap_err();
        assert!(e.message.contains("`load_y` = NaN"), "{}", e.message);
        assert_eq!(inst.sim.values[speed as usize], Scalar::Real(9500.0));
        let e = inst.set(&[speed], &[Scalar::Real(-1.0)]).unwrap_err();
        assert!(e.message.contains(">= 0"), "{}", e.message);
        let e = inst.set(&[x], &[Scalar::Real(1.0)]).unwrap_err();
        assert!(e.message.contains("is an output"), "{}", e.message);
        let e = inst.set(&[99_999], &[Scalar::Real(1.0)]).unwrap_err();
        assert!(e.message.contains("value reference 99999"), "{}", e.message);
        let e = inst.set(&[lambda], &[Scalar::Integer(1)]).unwrap_err();
        assert!(e.message.contains("not an Integer"), "{}", e.message);
        inst.set_phase(Phase::StepComplete);
        let e = inst.set(&[lambda], &[Scalar::Real(1.0)]).unwrap_err();
        assert!(e.message.contains("fixed parameter"), "{}", e.message);
        assert_eq!(
            inst.set(&[speed], &[Scalar::Real(0.0)]),
            Ok(fmi2Status::fmi2OK)
        );
    }

    #[test]
    fn invalid_scale_names_the_fmu_variable() {
        let mut inst = instance();
        let vr = inst
            .table()
            .by_name("frequency_scale")
            .unwrap()
            .value_reference;
        inst.set(&[vr], &[Scalar::Real(0.0)]).unwrap();
        let e = inst.parameters().unwrap_err();
        assert!(e.message.contains("`frequency_scale` = 0"), "{}", e.message);
    }

    #[test]
    fn percent_is_doubled_for_printf() {
        assert_eq!(escape_for_printf("5% of 100%d\0"), "5%% of 100%%d\\0");
    }

    #[test]
    fn unknown_log_category_is_refused_by_name() {
        let mut inst = instance();
        let e = inst.set_debug_logging(true, &["logNope"]).unwrap_err();
        assert!(e.message.contains("`logNope`") && e.message.contains("logCalls"));
        assert!(
            inst.set_debug_logging(true, &["logCalls", "logSteps"])
                .is_ok()
        );
    }
}
