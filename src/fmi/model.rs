//! What the generic FMI layer asks of a model: the one trait between the standard's
//! machinery (this module's siblings and the two fronts, [`crate::fmi2`] and
//! [`crate::fmi3`]) and a model's mapping (for this crate, [`crate::fmu`]).
//!
//! After the Modelica Reference-FMUs, whose `fmi2Functions.c` serves every model through the
//! narrow interface of `model.h`: the generic layer owns the state machine, the checks of
//! pointers, value references, types and causalities, the values of parameters and inputs,
//! the clock, logging and FMU states; the model owns what the variables mean.

use std::path::Path;

use crate::codec::{CodecError, Reader, Writer};

use super::variables::{Layout, Scalar, UnitDef, Variable, VariableTable};

/// The status of a message or a call, in both versions' order of severity (fmi2Status and
/// fmi3Status share these values; FMI 2.0's fmi2Pending is never returned).
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Status {
    /// All well.
    Ok = 0,
    /// Things are not quite right, but the computation can continue.
    Warning = 1,
    /// The step could not be completed; the last good state is kept.
    Discard = 2,
    /// The instance cannot continue unless reset or restored from a saved state.
    Error = 3,
    /// The instance is beyond repair.
    Fatal = 4,
}

/// Everything modelDescription.xml says of a model (FMI 2.0.4 §2.2), fixed for an instance;
/// the variables are the flat table of scalars (FMI 3.0's arrays are a [`Layout`] over it).
#[derive(Debug, Clone, PartialEq)]
pub struct ModelInfo {
    /// `modelName`.
    pub model_name: String,
    /// `modelIdentifier` of `<CoSimulation>`: the shared library's name.
    pub model_identifier: String,
    /// `description`.
    pub description: String,
    /// The variables, in value-reference order.
    pub variables: VariableTable,
    /// Every unit the variables use.
    pub units: Vec<UnitDef>,
    /// The model's own log categories (name, description), after the generic ones.
    pub categories: Vec<(&'static str, &'static str)>,
    /// `DefaultExperiment`: start, stop and step size \[s\].
    pub default_experiment: (f64, f64, f64),
    /// `providesDirectionalDerivative`.
    pub provides_directional_derivative: bool,
    /// `<ModelStructure><Outputs>`: the inputs each output depends on, where the model
    /// declares them (`None`: dependencies unspecified, as FMI allows).
    pub output_dependencies: Option<Vec<(u32, Vec<u32>)>>,
}

/// The experiment of fmi2SetupExperiment (FMI 2.0.4 §2.1.6) or fmi3EnterInitializationMode
/// (FMI 3.0 §2.3.3).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Experiment {
    /// `startTime` \[s\].
    pub start_time: f64,
    /// `stopTime`, if defined \[s\].
    pub stop_time: Option<f64>,
    /// `tolerance`, if defined.
    pub tolerance: Option<f64>,
}

impl Default for Experiment {
    fn default() -> Self {
        Experiment {
            start_time: 0.0,
            stop_time: None,
            tolerance: None,
        }
    }
}

/// One communication step, in time relative to the start of the experiment: the model's
/// clock starts at 0 whatever `startTime` is, so that no resolution is lost far from t = 0.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StepClock {
    /// `startTime` \[s\] (for messages).
    pub start_time: f64,
    /// Seconds since `startTime` at the start of the step (the exact sum of the steps).
    pub from: f64,
    /// `communicationStepSize` \[s\].
    pub step: f64,
    /// Seconds since `startTime` at the end of the step.
    pub to: f64,
}

/// How a model's step ended.
#[derive(Debug, Clone, PartialEq)]
pub enum StepOutcome {
    /// The communication point was reached.
    Done,
    /// The step could not be completed (fmi2Discard, fmi3Discard): why, and the seconds since
    /// `startTime` of the last state the model holds.
    Discard {
        /// The reason, logged under logStatusDiscard.
        reason: String,
        /// Where the model stands, relative to `startTime` \[s\].
        reached: f64,
    },
    /// A wrong call (fmi2Error, fmi3Error), with the message.
    Error(String),
}

/// The host's logger as a model sees it.
pub trait Log {
    /// Sends `message` under the model's category `category` (one of
    /// [`ModelInfo::categories`]) with `status`, if that category is on.
    fn log(&self, status: Status, category: &str, message: &str);

    /// Whether messages under `category` reach the host: a model may skip composing a
    /// message no one reads.
    fn enabled(&self, category: &str) -> bool;

    /// A warning (logStatusWarning, always on).
    fn warning(&self, message: &str);
}

/// A model behind the generic FMI Co-Simulation layer (FMI 2.0 and FMI 3.0).
pub trait Model: Clone {
    /// The model for fmi2Instantiate or fmi3InstantiateCoSimulation, from the unzipped
    /// `resources/` directory if the host gave one. Warnings (a resource location that holds
    /// nothing, say) go to `log`.
    fn instantiate(resources: Option<&Path>, log: &dyn Log) -> Result<Self, String>;

    /// What modelDescription.xml says of this instance's model (the flat table of scalars).
    fn info(&self) -> &ModelInfo;

    /// The variables as FMI 3.0 declares them: arrays over the flat table whose dimensions are
    /// structural parameters (or fixed), and scalars. By default every variable of the flat
    /// table is a scalar of its own and there are no structural parameters.
    fn layout(&self) -> Layout {
        Layout::scalars(self.info())
    }

    /// The model for new values of the structural parameters of [`Model::layout`] (in its
    /// order), set in Configuration Mode: built anew, with its own flat table. Called by
    /// fmi3ExitConfigurationMode and when an FMU state of other sizes is restored.
    fn configure(&self, structural: &[u64]) -> Result<Self, String> {
        let _ = structural;
        Err("this model has no structural parameters".into())
    }

    /// Checks a value about to be set (the generic layer has checked its type and
    /// causality, and that reals are finite).
    fn check_value(&self, variable: &Variable, value: Scalar) -> Result<(), String>;

    /// The parameters changed (in Instantiated or Initialization Mode): anything built from
    /// them is stale.
    fn parameters_changed(&mut self);

    /// Inputs were set (at the current communication point, before the next step).
    fn inputs_changed(&mut self) {}

    /// Builds the model from the parameter and input values (`values`, by value reference),
    /// if it is not built yet. Called in Initialization Mode, at the latest by
    /// fmi2ExitInitializationMode.
    fn initialize(
        &mut self,
        values: &[Scalar],
        experiment: &Experiment,
        log: &dyn Log,
    ) -> Result<(), String>;

    /// Writes the values of the computed variables (outputs and calculated parameters)
    /// `wanted` (every one when `None`; each at most once, not current, and computed) into
    /// `out`, by value reference; it may write other computed variables too, and leaves the
    /// other entries alone. Called after [`Model::initialize`], with the values current
    /// (fmi2GetReal and its kin ask only for what they read, so that an importer pays for
    /// the outputs it reads).
    fn evaluate(&self, values: &[Scalar], wanted: Option<&[u32]>, out: &mut [Scalar]);

    /// The evaluation group of computed variable `vr`: a read that needs one variable of a
    /// group has [`Model::evaluate`] evaluate every variable of it, and keeps them all, so
    /// that variables that share their work (a shell's outputs, say) are evaluated together
    /// however they are read. Groups depend on the variable table alone (they are taken
    /// once, at the first read) and are small numbers (below 4 times the number of
    /// variables). By default every computed variable is in one group: the first read after
    /// a change evaluates them all.
    fn evaluation_group(&self, vr: u32) -> u32 {
        let _ = vr;
        0
    }

    /// Advances by one communication step with the current input values.
    fn do_step(&mut self, values: &[Scalar], clock: &StepClock, log: &dyn Log) -> StepOutcome;

    /// fmi2GetDirectionalDerivative (FMI 2.0.4 §2.1.9), fmi3GetDirectionalDerivative (FMI 3.0
    /// §2.2.11): `out` = ∂unknowns/∂knowns · `seed`, by elements of the flat table. The
    /// generic layer has checked the lengths and that the references exist.
    fn directional_derivative(
        &mut self,
        values: &[Scalar],
        unknowns: &[u32],
        knowns: &[u32],
        seed: &[f64],
        out: &mut [f64],
    ) -> Result<(), String> {
        let _ = (values, unknowns, knowns, seed, out);
        Err("directional derivatives are not provided by this FMU \
             (providesDirectionalDerivative = false)"
            .into())
    }

    /// fmi3GetAdjointDerivative (FMI 3.0 §2.2.11): `out` = `seed`ᵀ · ∂unknowns/∂knowns, one
    /// entry per known. By default from [`Model::directional_derivative`], one known at a
    /// time (exact for any model whose derivatives are exact).
    fn adjoint_derivative(
        &mut self,
        values: &[Scalar],
        unknowns: &[u32],
        knowns: &[u32],
        seed: &[f64],
        out: &mut [f64],
    ) -> Result<(), String> {
        let mut column = vec![0.0; unknowns.len()];
        for (slot, &known) in out.iter_mut().zip(knowns) {
            self.directional_derivative(values, unknowns, &[known], &[1.0], &mut column)?;
            *slot = column.iter().zip(seed).map(|(d, s)| d * s).sum();
        }
        Ok(())
    }

    /// Writes the model's state (for fmi2SerializeFMUstate, fmi3SerializeFMUState).
    fn encode(&self, w: &mut Writer);

    /// Reads a state written by [`Model::encode`] into a copy of `self` (which has this
    /// instance's configuration).
    fn decode(&self, r: &mut Reader) -> Result<Self, CodecError>;
}

/// A log that drops everything, for the unit tests of both fronts.
#[cfg(test)]
pub(crate) struct NoLog;

#[cfg(test)]
impl Log for NoLog {
    fn log(&self, _: Status, _: &str, _: &str) {}
    fn enabled(&self, _: &str) -> bool {
        false
    }
    fn warning(&self, _: &str) {}
}
