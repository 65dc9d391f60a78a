//! The generic layer with a model that is not a bearing: an integrator y' = gain·u. Checks
//! the state machine, the checks of every get and set, the clock far from t = 0, discards,
//! FMU states and the panic boundary, all without the bearing.

// The panic boundary is tested through the raw handle, as the entry points use it.
#![allow(unsafe_code)]

use std::path::Path;

use crate::codec::{CodecError, Reader, Writer};

use crate::fmi::ffi::{instance_of, with_instance};
use crate::fmi::model::NoLog;
use crate::fmi::variables::{Causality, Scalar, VarType, Variability, Variable, VariableTable};
use crate::fmi::{Experiment, Log, Model, ModelInfo, Status, StepClock, StepOutcome};

use super::instance::{Instance, Phase, TIME_ULPS, mask, ulp};
use super::state::{deserialize, serialize};
use super::types::{fmi2CallbackFunctions, fmi2Component};

/// y' = gain·u, y(0) = 0; `doubled` = 2·gain (a calculated parameter); `steps` counts steps.
/// A gain of 13 makes a step discard; a gain of 666 panics in a step; u = 1e308 overflows y.
#[derive(Debug, Clone)]
struct Integrator {
    info: std::sync::Arc<ModelInfo>,
    y: Option<f64>,
    steps: i32,
    /// The `wanted` of every evaluation, for the test of the instance's cache.
    evaluations: std::sync::Arc<std::sync::Mutex<Vec<Option<Vec<u32>>>>>,
}

const GAIN: u32 = 0;
const U: u32 = 1;
const Y: u32 = 2;
const DOUBLED: u32 = 3;
const STEPS: u32 = 4;

impl Model for Integrator {
    fn instantiate(_: Option<&Path>, _: &dyn Log) -> Result<Self, String> {
        let mut table = VariableTable::default();
        let real = Some(Scalar::Real(1.0));
        for v in [
            Variable::new(
                "gain",
                VarType::Real,
                Causality::Parameter,
                Variability::Fixed,
                real,
                "1",
                "",
            ),
            Variable::new(
                "u",
                VarType::Real,
                Causality::Input,
                Variability::Continuous,
                real,
                "1",
                "",
            ),
            Variable::new(
                "y",
                VarType::Real,
                Causality::Output,
                Variability::Continuous,
                None,
                "1",
                "",
            ),
            Variable::new(
                "doubled",
                VarType::Real,
                Causality::CalculatedParameter,
                Variability::Fixed,
                None,
                "1",
                "",
            ),
            Variable::new(
                "steps",
                VarType::Integer,
                Causality::Output,
                Variability::Discrete,
                None,
                "",
                "",
            ),
        ] {
            table.push(v);
        }
        Ok(Integrator {
            info: std::sync::Arc::new(ModelInfo {
                model_name: "Integrator".into(),
                model_identifier: "Integrator".into(),
                description: "y' = gain u".into(),
                variables: table,
                units: vec![],
                categories: vec![("logSteps", "steps")],
                default_experiment: (0.0, 1.0, 0.1),
                provides_directional_derivative: false,
                output_dependencies: None,
            }),
            y: None,
            steps: 0,
            evaluations: Default::default(),
        })
    }

    fn info(&self) -> &ModelInfo {
        &self.info
    }

    fn check_value(&self, v: &Variable, value: Scalar) -> Result<(), String> {
        match value {
            Scalar::Real(x) if v.value_reference == GAIN && x < 0.0 => {
                Err(format!("`gain` = {x} is not allowed: expected >= 0"))
            }
            _ => Ok(()),
        }
    }

    fn parameters_changed(&mut self) {
        self.y = None;
    }

    fn initialize(&mut self, _: &[Scalar], _: &Experiment, _: &dyn Log) -> Result<(), String> {
        self.y.get_or_insert(0.0);
        Ok(())
    }

    fn evaluate(&self, values: &[Scalar], wanted: Option<&[u32]>, out: &mut [Scalar]) {
        self.evaluations
            .lock()
            .unwrap()
            .push(wanted.map(<[u32]>::to_vec));
        out[Y as usize] = Scalar::Real(self.y.unwrap_or(0.0));
        out[DOUBLED as usize] = Scalar::Real(2.0 * values[GAIN as usize].as_f64());
        out[STEPS as usize] = Scalar::Integer(self.steps);
    }

    /// y and the step count (the state) in one group, `doubled` in another.
    fn evaluation_group(&self, vr: u32) -> u32 {
        u32::from(vr == DOUBLED)
    }

    fn do_step(&mut self, values: &[Scalar], clock: &StepClock, log: &dyn Log) -> StepOutcome {
        let gain = values[GAIN as usize].as_f64();
        if gain == 666.0 {
            panic!("a model bug");
        }
        if gain == 13.0 {
            return StepOutcome::Discard {
                reason: "unlucky".into(),
                reached: clock.from,
            };
        }
        *self.y.as_mut().expect("initialised") += gain * values[U as usize].as_f64() * clock.step;
        self.steps += 1;
        log.log(Status::Ok, "logSteps", "100% done");
        StepOutcome::Done
    }

    fn encode(&self, w: &mut Writer) {
        w.flag(self.y.is_some());
        w.f64(self.y.unwrap_or(0.0));
        w.u32(self.steps as u32);
    }

    fn decode(&self, r: &mut Reader) -> Result<Self, CodecError> {
        let some = r.flag()?;
        let y = r.f64()?;
        Ok(Integrator {
            info: self.info.clone(),
            y: some.then_some(y),
            steps: r.u32()? as i32,
            evaluations: self.evaluations.clone(),
        })
    }
}

pub(super) fn callbacks() -> fmi2CallbackFunctions {
    fmi2CallbackFunctions {
        logger: None,
        allocate_memory: None,
        free_memory: None,
        step_finished: None,
        component_environment: std::ptr::null_mut(),
    }
}

fn instance() -> Instance<Integrator> {
    let model = Integrator::instantiate(None, &NoLog).unwrap();
    Instance::new("test", callbacks(), true, model, "{guid}".into())
}

fn started(start: f64) -> Instance<Integrator> {
    let mut inst = instance();
    inst.setup_experiment(None, start, None).unwrap();
    inst.enter_initialization_mode().unwrap();
    inst.exit_initialization_mode().unwrap();
    inst
}

fn real(inst: &mut Instance<Integrator>, vr: u32) -> f64 {
    inst.get(&[vr], VarType::Real).unwrap()[0].as_f64()
}

#[test]
fn values_are_checked_by_type_causality_and_phase() {
    let mut inst = instance();
    let e = inst.set(&[Y], &[Scalar::Real(1.0)]).unwrap_err();
    assert!(e.message.contains("is an output"), "{}", e.message);
    let e = inst.set(&[DOUBLED], &[Scalar::Real(1.0)]).unwrap_err();
    assert!(e.message.contains("calculated parameter"), "{}", e.message);
    let e = inst.set(&[GAIN], &[Scalar::Integer(1)]).unwrap_err();
    assert!(e.message.contains("not an Integer"), "{}", e.message);
    let e = inst.set(&[99], &[Scalar::Real(1.0)]).unwrap_err();
    assert!(e.message.contains("value reference 99"), "{}", e.message);
    // The model's own check, and nothing set when one value of a batch is refused.
    let e = inst
        .set(&[U, GAIN], &[Scalar::Real(5.0), Scalar::Real(-1.0)])
        .unwrap_err();
    assert!(e.message.contains("`gain` = -1"), "{}", e.message);
    let e = inst.set(&[U], &[Scalar::Real(f64::NAN)]).unwrap_err();
    assert!(e.message.contains("finite"), "{}", e.message);
    inst.set(&[GAIN], &[Scalar::Real(3.0)]).unwrap();
    inst.setup_experiment(None, 0.0, None).unwrap();
    inst.enter_initialization_mode().unwrap();
    assert_eq!(real(&mut inst, DOUBLED), 6.0);
    inst.exit_initialization_mode().unwrap();
    let e = inst.set(&[GAIN], &[Scalar::Real(1.0)]).unwrap_err();
    assert!(e.message.contains("fixed parameter"), "{}", e.message);
    inst.set(&[U], &[Scalar::Real(2.0)]).unwrap();
    assert_eq!(inst.do_step(0.0, 0.5), Ok(Status::Ok));
    assert_eq!(real(&mut inst, Y), 3.0);
    assert_eq!(
        inst.get(&[STEPS], VarType::Integer).unwrap(),
        vec![Scalar::Integer(1)]
    );
}

/// A read evaluates only the evaluation groups of the computed variables it reads that are
/// not current, once: the model is asked for exactly those groups' variables; a read of half
/// the computed variables or more evaluates them all; a step, a set and a reset make every
/// value stale again.
#[test]
fn reads_evaluate_what_they_read_once_per_state() {
    let mut inst = started(0.0);
    let evaluations = inst.sim.model.evaluations.clone();
    let asked = || std::mem::take(&mut *evaluations.lock().unwrap());
    // exit_initialization_mode checked every computed value.
    assert_eq!(asked(), vec![None]);
    inst.set(&[U], &[Scalar::Real(2.0)]).unwrap();
    assert_eq!(inst.do_step(0.0, 0.5), Ok(Status::Ok));
    assert!(asked().is_empty(), "a step evaluates nothing itself");
    // y brings its group: y and the step count, not `doubled`.
    assert_eq!(real(&mut inst, Y), 1.0);
    assert_eq!(asked(), vec![Some(vec![Y, STEPS])]);
    assert_eq!(real(&mut inst, Y), 1.0);
    assert_eq!(
        inst.get(&[STEPS], VarType::Integer).unwrap(),
        vec![Scalar::Integer(1)]
    );
    assert!(asked().is_empty(), "y and steps are current");
    // A batch asks for what is stale in it, and not for parameters or inputs.
    let got = inst.get(&[Y, STEPS], VarType::Integer);
    assert!(got.is_err(), "y is not an Integer");
    assert_eq!(
        inst.get(&[U, DOUBLED], VarType::Real).unwrap(),
        vec![Scalar::Real(2.0), Scalar::Real(2.0)]
    );
    assert_eq!(asked(), vec![Some(vec![DOUBLED])]);
    // A set of an input: stale (y does not depend on u, but the cache does not know that).
    inst.set(&[U], &[Scalar::Real(4.0)]).unwrap();
    assert_eq!(real(&mut inst, Y), 1.0);
    assert_eq!(asked(), vec![Some(vec![Y, STEPS])]);
    // A step: the new values, not the kept ones; two of the three computed variables in one
    // read: all of them at once, and then nothing more.
    assert_eq!(inst.do_step(0.5, 0.5), Ok(Status::Ok));
    assert_eq!(
        inst.get(&[DOUBLED, Y], VarType::Real).unwrap(),
        vec![Scalar::Real(2.0), Scalar::Real(3.0)]
    );
    assert_eq!(asked(), vec![None]);
    assert_eq!(
        inst.get(&[STEPS], VarType::Integer).unwrap(),
        vec![Scalar::Integer(2)]
    );
    assert!(asked().is_empty());
    // A reset: the start values again.
    inst.reset().unwrap();
    inst.setup_experiment(None, 0.0, None).unwrap();
    inst.enter_initialization_mode().unwrap();
    assert_eq!(real(&mut inst, Y), 0.0);
}

#[test]
fn the_clock_keeps_whole_steps_far_from_time_zero() {
    // At t = 1e10 s an ulp is 1.9e-6 s: a host adding 4e-5 s each step lands on rounded
    // times, but the FMU's elapsed time is the exact sum of the steps.
    for start in [0.0, -5.0, 1e6, 1e10, 1e12] {
        let mut inst = started(start);
        let h = 4e-5;
        let mut t = start;
        for _ in 0..2500 {
            assert_eq!(inst.do_step(t, h), Ok(Status::Ok), "start {start}");
            t += h;
        }
        let elapsed = inst.sim.clock.seconds();
        assert!(
            (elapsed - 0.1).abs() < 1e-15,
            "start {start}: elapsed {elapsed}"
        );
        // The model integrated every step (2500 of them, none lost or repeated).
        let steps = inst.get(&[STEPS], VarType::Integer).unwrap()[0];
        assert_eq!(steps, Scalar::Integer(2500), "start {start}");
    }
    // A host computing t0 + n h is accepted too.
    let mut inst = started(1e6);
    for n in 0..100 {
        let t = 1e6 + n as f64 * 4e-5;
        assert_eq!(inst.do_step(t, 4e-5), Ok(Status::Ok));
    }
}

#[test]
fn a_wrong_communication_point_is_refused_at_the_resolution_of_the_time() {
    let mut inst = started(1e6);
    inst.do_step(1e6, 4e-4).unwrap();
    let t = 1e6 + 4e-4;
    // 5e-4 s off at 1e6 s: refused (the old tolerance of 1e-9·t accepted up to 1 ms).
    let e = inst.do_step(t + 5e-4, 4e-5).unwrap_err();
    assert!(
        e.message.contains("currentCommunicationPoint"),
        "{}",
        e.message
    );
    // A few ulps off is round-off, accepted; more than TIME_ULPS ulps is not.
    let mut inst = started(1e6);
    inst.do_step(1e6, 4e-4).unwrap();
    assert!(inst.do_step(t + 3.0 * ulp(t), 4e-5).is_ok());
    let mut inst = started(1e6);
    inst.do_step(1e6, 4e-4).unwrap();
    assert!(inst.do_step(t + 4.0 * TIME_ULPS * ulp(t), 4e-5).is_err());
}

#[test]
fn stop_time_and_step_size_are_checked() {
    let mut inst = instance();
    inst.setup_experiment(None, 10.0, Some(10.5)).unwrap();
    inst.enter_initialization_mode().unwrap();
    inst.exit_initialization_mode().unwrap();
    for h in [0.0, -1.0, f64::NAN, f64::INFINITY] {
        assert!(inst.do_step(10.0, h).is_err(), "{h}");
    }
    assert!(
        inst.do_step(10.0, 0.6)
            .unwrap_err()
            .message
            .contains("stopTime")
    );
    assert_eq!(inst.do_step(10.0, 0.5), Ok(Status::Ok));
    assert!(instance().setup_experiment(Some(-1.0), 0.0, None).is_err());
    assert!(instance().setup_experiment(None, 1.0, Some(0.5)).is_err());
}

#[test]
fn a_discard_keeps_the_state_and_says_where() {
    let mut inst = instance();
    inst.set(&[GAIN], &[Scalar::Real(13.0)]).unwrap();
    inst.setup_experiment(None, 2.0, None).unwrap();
    inst.enter_initialization_mode().unwrap();
    inst.exit_initialization_mode().unwrap();
    assert_eq!(inst.do_step(2.0, 0.1), Ok(Status::Discard));
    assert_eq!(inst.phase(), Phase::StepFailed);
    assert!(inst.terminated());
    assert_eq!(inst.last_successful_time(), 2.0);
}

#[test]
fn a_value_that_is_not_finite_is_an_error_not_an_ok() {
    let mut inst = started(0.0);
    inst.set(&[U], &[Scalar::Real(1e308)]).unwrap();
    inst.do_step(0.0, 1.0).unwrap();
    inst.do_step(1.0, 1.0).unwrap();
    let e = inst.get(&[Y], VarType::Real).unwrap_err();
    assert!(e.message.contains("`y`") && e.message.contains("not finite"));
    // The other values are still readable.
    assert!(inst.get(&[STEPS], VarType::Integer).is_ok());
}

#[test]
fn fmu_states_round_trip_and_foreign_ones_are_refused() {
    let mut inst = started(0.25);
    inst.set(&[U], &[Scalar::Real(4.0)]).unwrap();
    inst.do_step(0.25, 0.5).unwrap();
    let bytes = serialize(&inst.sim, inst.guid());
    let back = deserialize(&bytes, inst.template(), inst.guid()).unwrap();
    assert_eq!(serialize(&back, inst.guid()), bytes);
    assert_eq!(back.model.y, Some(2.0));
    assert_eq!(back.clock, inst.sim.clock);
    let e = deserialize(&bytes, inst.template(), "{other}").unwrap_err();
    assert!(e.to_string().contains("GUID"), "{e}");
    for i in [0, 9, 13, 30, bytes.len() / 2, bytes.len() - 1] {
        let mut bad = bytes.clone();
        bad[i] ^= 0x40;
        assert!(
            deserialize(&bad, inst.template(), inst.guid()).is_err(),
            "{i}"
        );
    }
}

#[test]
fn a_panic_becomes_an_error_and_the_error_state() {
    let mut inst = instance();
    inst.set(&[GAIN], &[Scalar::Real(666.0)]).unwrap();
    inst.setup_experiment(None, 0.0, None).unwrap();
    inst.enter_initialization_mode().unwrap();
    inst.exit_initialization_mode().unwrap();
    let c: fmi2Component = Box::into_raw(Box::new(inst)).cast();
    // SAFETY: a live Instance<Integrator> made by Box::into_raw just above.
    let status = unsafe {
        with_instance::<Integrator>(c, "fmi2DoStep", mask::STEP_COMPLETE, |i| {
            i.do_step(0.0, 0.1)
        })
    };
    assert_eq!(status, Status::Error);
    // SAFETY: still live.
    let phase = unsafe { instance_of::<Integrator>(c) }.unwrap().phase();
    assert_eq!(phase, Phase::Error);
    // The error state allows only what the mask says.
    // SAFETY: still live.
    let status = unsafe {
        with_instance::<Integrator>(c, "fmi2DoStep", mask::STEP_COMPLETE, |_| Ok(Status::Ok))
    };
    assert_eq!(status, Status::Error);
    // SAFETY: still live.
    let status = unsafe { with_instance::<Integrator>(c, "fmi2Reset", mask::ANY, |i| i.reset()) };
    assert_eq!(status, Status::Ok);
    // A null or misaligned handle is refused without being dereferenced.
    // SAFETY: a null pointer is allowed by instance_of's contract.
    assert!(unsafe { instance_of::<Integrator>(std::ptr::null_mut()) }.is_none());
    let misaligned = (c as usize + 1) as fmi2Component;
    // SAFETY: a misaligned pointer is refused before it is dereferenced.
    assert!(unsafe { instance_of::<Integrator>(misaligned) }.is_none());
    // SAFETY: made by Box::into_raw above, not used afterwards.
    drop(unsafe { Box::from_raw(c as *mut Instance<Integrator>) });
}

#[test]
fn unknown_log_categories_are_refused_by_name() {
    let mut inst = instance();
    let e = inst.set_debug_logging(true, &["logNope"]).unwrap_err();
    assert!(e.message.contains("`logNope`") && e.message.contains("logSteps"));
    assert!(
        inst.set_debug_logging(false, &["logCalls", "logSteps"])
            .is_ok()
    );
    assert_eq!(
        super::instance::escape_for_printf("5% of 100%d\0"),
        "5%% of 100%%d\\0"
    );
}
