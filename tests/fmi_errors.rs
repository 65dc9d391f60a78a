//! Every entry point called wrongly: in a wrong state, with null pointers, with unknown value
//! references, and with bad values. Each call gives a clear status and, where there is an
//! instance to log through, a message naming what was wrong; none crashes the host.

mod fmi_common;

use std::ffi::CString;
use std::ptr::{null, null_mut};

use fmi_common::{Fmu, Instance, Log, Status, callbacks};
use shell_bearing::fmi2::types::*;

/// Asserts `status` is fmi2Error and the last problem logged contains every one of `words`.
fn assert_error(inst: &Instance, status: Status, words: &[&str]) {
    assert_eq!(
        status,
        Status::fmi2Error,
        "{words:?}: {:?}",
        inst.messages()
    );
    let record = inst.last_problem().expect("an error was logged");
    assert_eq!(record.status, Status::fmi2Error);
    assert_eq!(record.category, "logStatusError");
    for w in words {
        assert!(
            record.message.contains(w),
            "{w:?} not in {:?}",
            record.message
        );
    }
}

/// fmi2Reset from the error state, asserting it works.
fn recover(inst: &Instance) {
    assert_eq!(unsafe { (inst.api().fmi2Reset)(inst.c) }, Status::fmi2OK);
    inst.clear_log();
}

/// [`recover`], then initialise again (start 0, no stop time).
fn restart(inst: &Instance) {
    recover(inst);
    inst.initialize(0.0, None);
}

#[test]
fn a_null_instance_is_refused_by_every_function() {
    let fmu = Fmu::unpack("null-instance", 4, 21);
    let a = &fmu.api;
    let c = null_mut();
    let mut r = 0.0;
    let mut i = 0;
    let mut b = 0;
    let mut s: fmi2String = null();
    let mut st: fmi2FMUstate = null_mut();
    let mut size = 0usize;
    let mut status = Status::fmi2OK;
    let vr = 0u32;
    let e = Status::fmi2Error;
    unsafe {
        assert_eq!((a.fmi2SetDebugLogging)(c, 1, 0, null()), e);
        assert_eq!((a.fmi2SetupExperiment)(c, 0, 0.0, 0.0, 0, 0.0), e);
        assert_eq!((a.fmi2EnterInitializationMode)(c), e);
        assert_eq!((a.fmi2ExitInitializationMode)(c), e);
        assert_eq!((a.fmi2Terminate)(c), e);
        assert_eq!((a.fmi2Reset)(c), e);
        assert_eq!((a.fmi2GetReal)(c, &vr, 1, &mut r), e);
        assert_eq!((a.fmi2GetInteger)(c, &vr, 1, &mut i), e);
        assert_eq!((a.fmi2GetBoolean)(c, &vr, 1, &mut b), e);
        assert_eq!((a.fmi2GetString)(c, &vr, 1, &mut s), e);
        assert_eq!((a.fmi2SetReal)(c, &vr, 1, &r), e);
        assert_eq!((a.fmi2SetInteger)(c, &vr, 1, &i), e);
        assert_eq!((a.fmi2SetBoolean)(c, &vr, 1, &b), e);
        assert_eq!((a.fmi2SetString)(c, &vr, 1, &s), e);
        assert_eq!((a.fmi2GetFMUstate)(c, &mut st), e);
        assert_eq!((a.fmi2SetFMUstate)(c, st), e);
        assert_eq!((a.fmi2FreeFMUstate)(c, &mut st), e);
        assert_eq!((a.fmi2SerializedFMUstateSize)(c, st, &mut size), e);
        assert_eq!((a.fmi2SerializeFMUstate)(c, st, null_mut(), 0), e);
        assert_eq!((a.fmi2DeSerializeFMUstate)(c, null(), 0, &mut st), e);
        assert_eq!(
            (a.fmi2GetDirectionalDerivative)(c, null(), 0, null(), 0, null(), null_mut()),
            e
        );
        assert_eq!(
            (a.fmi2SetRealInputDerivatives)(c, null(), 0, null(), null()),
            e
        );
        assert_eq!(
            (a.fmi2GetRealOutputDerivatives)(c, null(), 0, null(), null_mut()),
            e
        );
        assert_eq!((a.fmi2DoStep)(c, 0.0, 1e-4, 1), e);
        assert_eq!((a.fmi2CancelStep)(c), e);
        assert_eq!((a.fmi2GetStatus)(c, FMI2_DO_STEP_STATUS, &mut status), e);
        assert_eq!(
            (a.fmi2GetRealStatus)(c, FMI2_LAST_SUCCESSFUL_TIME, &mut r),
            e
        );
        assert_eq!((a.fmi2GetIntegerStatus)(c, FMI2_DO_STEP_STATUS, &mut i), e);
        assert_eq!((a.fmi2GetBooleanStatus)(c, FMI2_TERMINATED, &mut b), e);
        assert_eq!((a.fmi2GetStringStatus)(c, FMI2_PENDING_STATUS, &mut s), e);
        (a.fmi2FreeInstance)(c);
    }
    assert!(st.is_null());
}

/// A host without a logger (a null `logger` in its callbacks) gets the same statuses, and
/// nothing is called through the null pointer: not when instantiation fails, not on wrong
/// calls, not on a discarded step, with every category switched on.
#[test]
fn a_null_logger_is_never_called() {
    let fmu = Fmu::unpack("no-logger", 4, 21);
    let a = &fmu.api;
    let log = Log::default();
    let cb = fmi2CallbackFunctions {
        logger: None,
        ..callbacks(&log)
    };
    let name = CString::new("silent").unwrap();
    let wrong_guid = CString::new("{00000000-0000-0000-0000-000000000000}").unwrap();
    unsafe {
        let c = (a.fmi2Instantiate)(
            name.as_ptr(),
            FMI2_CO_SIMULATION,
            wrong_guid.as_ptr(),
            fmu.resources.as_ptr(),
            &cb,
            FMI2_FALSE,
            FMI2_TRUE,
        );
        assert!(c.is_null());
        let c = (a.fmi2Instantiate)(
            name.as_ptr(),
            FMI2_CO_SIMULATION,
            fmu.guid.as_ptr(),
            fmu.resources.as_ptr(),
            &cb,
            FMI2_FALSE,
            FMI2_TRUE,
        );
        assert!(!c.is_null());
        assert_eq!((a.fmi2DoStep)(c, 0.0, 1e-4, FMI2_TRUE), Status::fmi2Error);
        assert_eq!((a.fmi2Reset)(c), Status::fmi2OK);
        let load_y = fmu.vr("load_y");
        assert_eq!((a.fmi2SetReal)(c, &load_y, 1, &1e4), Status::fmi2OK);
        assert_eq!(
            (a.fmi2SetupExperiment)(c, 0, 0.0, 0.0, 0, 0.0),
            Status::fmi2OK
        );
        assert_eq!((a.fmi2EnterInitializationMode)(c), Status::fmi2OK);
        assert_eq!((a.fmi2ExitInitializationMode)(c), Status::fmi2OK);
        assert_eq!((a.fmi2DoStep)(c, 0.0, 0.08, FMI2_TRUE), Status::fmi2Discard);
        (a.fmi2FreeInstance)(c);
    }
    assert!(log.lock().unwrap().is_empty());
}

/// fmi2Instantiate returns null and says why for every bad argument.
#[test]
fn bad_instantiation_arguments_return_null_with_a_reason() {
    let fmu = Fmu::unpack("instantiate", 4, 21);
    let log = Log::default();
    let cb = callbacks(&log);
    let name = CString::new("bad").unwrap();
    let try_with = |name: fmi2String,
                    kind: fmi2Type,
                    guid: fmi2String,
                    resources: fmi2String,
                    cb: *const fmi2CallbackFunctions| {
        log.lock().unwrap().clear();
        let c = unsafe { (fmu.api.fmi2Instantiate)(name, kind, guid, resources, cb, 0, 0) };
        assert!(c.is_null());
        log.lock()
            .unwrap()
            .last()
            .map(|r| r.message.clone())
            .unwrap_or_default()
    };
    let wrong_guid = CString::new("{00000000-0000-0000-0000-000000000000}").unwrap();
    let m = try_with(
        name.as_ptr(),
        FMI2_CO_SIMULATION,
        wrong_guid.as_ptr(),
        fmu.resources.as_ptr(),
        &cb,
    );
    assert!(
        m.contains("is not the GUID") && m.contains("4 shells"),
        "{m}"
    );
    let m = try_with(
        name.as_ptr(),
        FMI2_MODEL_EXCHANGE,
        fmu.guid.as_ptr(),
        fmu.resources.as_ptr(),
        &cb,
    );
    assert!(m.contains("Co-Simulation"), "{m}");
    let m = try_with(
        name.as_ptr(),
        7,
        fmu.guid.as_ptr(),
        fmu.resources.as_ptr(),
        &cb,
    );
    assert!(m.contains("fmuType = 7"), "{m}");
    let m = try_with(
        null(),
        FMI2_CO_SIMULATION,
        fmu.guid.as_ptr(),
        fmu.resources.as_ptr(),
        &cb,
    );
    assert!(m.contains("instanceName"), "{m}");
    let m = try_with(
        name.as_ptr(),
        FMI2_CO_SIMULATION,
        null(),
        fmu.resources.as_ptr(),
        &cb,
    );
    assert!(m.contains("fmuGUID"), "{m}");
    let http = CString::new("http://example.invalid/resources").unwrap();
    let m = try_with(
        name.as_ptr(),
        FMI2_CO_SIMULATION,
        fmu.guid.as_ptr(),
        http.as_ptr(),
        &cb,
    );
    assert!(m.contains("not a file: URI"), "{m}");
    // Without callbacks nothing can be logged, and nothing is instantiated.
    try_with(
        name.as_ptr(),
        FMI2_CO_SIMULATION,
        fmu.guid.as_ptr(),
        fmu.resources.as_ptr(),
        null(),
    );
    // The GUID of a 3-shell bundle against the resources of a 4-shell one.
    let small = Fmu::unpack("instantiate-small", 3, 11);
    let m = try_with(
        name.as_ptr(),
        FMI2_CO_SIMULATION,
        small.guid.as_ptr(),
        fmu.resources.as_ptr(),
        &cb,
    );
    assert!(m.contains("is not the GUID"), "{m}");
    // A damaged configuration file is reported with its path.
    std::fs::write(
        fmu.dir.join("resources/shell_bearing.cfg"),
        "shells = four\n",
    )
    .unwrap();
    let m = try_with(
        name.as_ptr(),
        FMI2_CO_SIMULATION,
        fmu.guid.as_ptr(),
        fmu.resources.as_ptr(),
        &cb,
    );
    assert!(
        m.contains("shell_bearing.cfg") && m.contains("not a count"),
        "{m}"
    );
    // No resource location at all: the defaults 4 and 21 apply, and the GUID matches.
    std::fs::remove_file(fmu.dir.join("resources/shell_bearing.cfg")).unwrap();
    let c = unsafe {
        (fmu.api.fmi2Instantiate)(
            name.as_ptr(),
            FMI2_CO_SIMULATION,
            fmu.guid.as_ptr(),
            null(),
            &cb,
            0,
            0,
        )
    };
    assert!(!c.is_null());
    unsafe { (fmu.api.fmi2FreeInstance)(c) };
}

#[test]
fn calls_in_the_wrong_state_are_errors_that_name_the_state() {
    let fmu = Fmu::unpack("states", 4, 21);
    let inst = fmu.instantiate("states", false);
    let a = &fmu.api;
    let mut r = 0.0;
    let vr = fmu.vr("x");
    unsafe {
        assert_error(
            &inst,
            (a.fmi2DoStep)(inst.c, 0.0, 1e-4, 1),
            &["fmi2DoStep", "Instantiated"],
        );
        // In the error state only reset, restore, free and the getters lead on.
        assert_error(&inst, (a.fmi2DoStep)(inst.c, 0.0, 1e-4, 1), &["Error"]);
        recover(&inst);
        assert_error(
            &inst,
            (a.fmi2GetReal)(inst.c, &vr, 1, &mut r),
            &["fmi2GetReal", "Instantiated"],
        );
        recover(&inst);
        assert_error(
            &inst,
            (a.fmi2ExitInitializationMode)(inst.c),
            &["Instantiated"],
        );
        recover(&inst);
        assert_error(&inst, (a.fmi2Terminate)(inst.c), &["fmi2Terminate"]);
        recover(&inst);
        assert_error(
            &inst,
            (a.fmi2GetRealStatus)(inst.c, FMI2_LAST_SUCCESSFUL_TIME, &mut r),
            &["Instantiated"],
        );
        restart(&inst);
        assert_error(
            &inst,
            (a.fmi2SetupExperiment)(inst.c, 0, 0.0, 0.0, 0, 0.0),
            &["stepComplete"],
        );
        restart(&inst);
        assert_error(
            &inst,
            (a.fmi2EnterInitializationMode)(inst.c),
            &["stepComplete"],
        );
        restart(&inst);
        assert_error(
            &inst,
            inst.set_real("Lambda", 10.0),
            &["fixed parameter", "Lambda"],
        );
        restart(&inst);
        assert_error(&inst, (a.fmi2CancelStep)(inst.c), &["no step is pending"]);
        restart(&inst);
        assert_eq!((a.fmi2Terminate)(inst.c), Status::fmi2OK);
        assert_error(&inst, (a.fmi2DoStep)(inst.c, 0.0, 1e-4, 1), &["Terminated"]);
        recover(&inst);
        // After all that, a full run works.
        inst.initialize(0.0, None);
        assert_eq!(inst.step(0.0, 1e-4), Status::fmi2OK);
    }
}

#[test]
fn null_pointers_are_named() {
    let fmu = Fmu::unpack("pointers", 4, 21);
    let inst = fmu.instantiate("pointers", false);
    inst.initialize(0.0, None);
    let a = &fmu.api;
    let vr = fmu.vr("x");
    let mut r = 0.0;
    unsafe {
        assert_error(
            &inst,
            (a.fmi2GetReal)(inst.c, null(), 1, &mut r),
            &["`vr`", "null"],
        );
        restart(&inst);
        assert_error(
            &inst,
            (a.fmi2GetReal)(inst.c, &vr, 1, null_mut()),
            &["`value`", "null"],
        );
        restart(&inst);
        // nvr = 0 needs no arrays.
        assert_eq!(
            (a.fmi2GetReal)(inst.c, null(), 0, null_mut()),
            Status::fmi2OK
        );
        assert_eq!((a.fmi2SetReal)(inst.c, null(), 0, null()), Status::fmi2OK);
        assert_error(&inst, (a.fmi2SetReal)(inst.c, &vr, 1, null()), &["`value`"]);
        recover(&inst);
        assert_error(
            &inst,
            (a.fmi2GetFMUstate)(inst.c, null_mut()),
            &["`FMUstate`"],
        );
        recover(&inst);
        assert_error(
            &inst,
            (a.fmi2SetFMUstate)(inst.c, null_mut()),
            &["`FMUstate`"],
        );
        recover(&inst);
        let state = inst.get_state();
        assert_error(
            &inst,
            (a.fmi2SerializedFMUstateSize)(inst.c, state, null_mut()),
            &["`size`"],
        );
        recover(&inst);
        assert_error(
            &inst,
            (a.fmi2SerializeFMUstate)(inst.c, state, null_mut(), 100_000),
            &["`serializedState`"],
        );
        recover(&inst);
        let mut out: fmi2FMUstate = null_mut();
        assert_error(
            &inst,
            (a.fmi2DeSerializeFMUstate)(inst.c, null(), 10, &mut out),
            &["`serializedState`"],
        );
        recover(&inst);
        // "If a null pointer is provided, the call is ignored" (FMI 2.0.4 §2.1.8), whether
        // it is `FMUstate` or `*FMUstate`: fmi2OK, no message, and the instance stays usable.
        inst.clear_log();
        assert_eq!((a.fmi2FreeFMUstate)(inst.c, null_mut()), Status::fmi2OK);
        let mut none: fmi2FMUstate = null_mut();
        assert_eq!((a.fmi2FreeFMUstate)(inst.c, &mut none), Status::fmi2OK);
        assert!(inst.last_problem().is_none(), "{:?}", inst.messages());
        // Still Instantiated (after the recover above), not in the error state.
        assert_eq!(
            (a.fmi2SetupExperiment)(inst.c, 0, 0.0, 0.0, 0, 0.0),
            Status::fmi2OK
        );
        assert_error(
            &inst,
            (a.fmi2SetDebugLogging)(inst.c, 1, 2, null()),
            &["`categories`"],
        );
        recover(&inst);
        let bad = [null::<std::ffi::c_char>()];
        assert_error(
            &inst,
            (a.fmi2SetDebugLogging)(inst.c, 1, 1, bad.as_ptr()),
            &["`categories[0]`"],
        );
        restart(&inst);
        assert_eq!(inst.step(0.0, 1e-4), Status::fmi2OK);
        assert_error(
            &inst,
            (a.fmi2GetRealStatus)(inst.c, FMI2_LAST_SUCCESSFUL_TIME, null_mut()),
            &["`value`"],
        );
        restart(&inst);
        let mut b = 0;
        assert_error(
            &inst,
            (a.fmi2GetBooleanStatus)(inst.c, FMI2_TERMINATED, null_mut()),
            &["`value`"],
        );
        restart(&inst);
        assert_eq!(
            (a.fmi2GetBooleanStatus)(inst.c, FMI2_TERMINATED, &mut b),
            Status::fmi2OK
        );
        assert_eq!(b, FMI2_FALSE);
    }
}

#[test]
fn unknown_and_mistyped_value_references_are_named() {
    let fmu = Fmu::unpack("references", 4, 21);
    let inst = fmu.instantiate("references", false);
    inst.initialize(0.0, None);
    let a = &fmu.api;
    let mut r = 0.0;
    let mut i = 0;
    let mut s: fmi2String = null();
    unsafe {
        let unknown = 999_999u32;
        assert_error(
            &inst,
            (a.fmi2GetReal)(inst.c, &unknown, 1, &mut r),
            &["value reference 999999", "not a variable"],
        );
        restart(&inst);
        let alarm = fmu.vr("film_alarm");
        assert_error(
            &inst,
            (a.fmi2GetReal)(inst.c, &alarm, 1, &mut r),
            &["film_alarm", "Boolean", "not a Real"],
        );
        restart(&inst);
        let x = fmu.vr("x");
        assert_error(
            &inst,
            (a.fmi2GetInteger)(inst.c, &x, 1, &mut i),
            &["`x`", "not an Integer"],
        );
        restart(&inst);
        assert_error(
            &inst,
            (a.fmi2GetString)(inst.c, &x, 1, &mut s),
            &["not a String variable"],
        );
        restart(&inst);
        assert_error(&inst, inst.set_real("x", 1.0), &["`x`", "is an output"]);
        restart(&inst);
        let one = FMI2_TRUE;
        assert_error(
            &inst,
            (a.fmi2SetBoolean)(inst.c, &alarm, 1, &one),
            &["film_alarm", "output"],
        );
        recover(&inst);
        // A batch with one bad reference sets nothing.
        let vrs = [fmu.vr("load_y"), unknown];
        let values = [1.0, 2.0];
        assert_error(
            &inst,
            (a.fmi2SetReal)(inst.c, vrs.as_ptr(), 2, values.as_ptr()),
            &["999999"],
        );
        restart(&inst);
        assert_eq!(inst.real("load_y"), 91.1925);
    }
}

#[test]
fn bad_values_are_refused_with_the_value_and_the_range() {
    let fmu = Fmu::unpack("values", 4, 21);
    let inst = fmu.instantiate("values", false);
    let a = &fmu.api;
    inst.initialize(0.0, Some(0.001));
    for (name, value, words) in [
        ("load_y", f64::NAN, vec!["`load_y` = NaN", "finite"]),
        ("load_x", f64::INFINITY, vec!["`load_x` = inf"]),
        ("speed", f64::NEG_INFINITY, vec!["`speed` = -inf"]),
        ("speed", -1.0, vec!["`speed` = -1", ">= 0"]),
    ] {
        assert_error(&inst, inst.set_real(name, value), &words);
        recover(&inst);
        inst.initialize(0.0, Some(0.001));
    }
    for (t, h, words) in [
        (0.0, 0.0, vec!["communicationStepSize = 0", "> 0"]),
        (0.0, -1e-4, vec!["communicationStepSize = -0.0001"]),
        (0.0, f64::NAN, vec!["communicationStepSize = NaN"]),
        (
            0.5,
            1e-4,
            vec!["currentCommunicationPoint = 0.5", "FMU's time 0"],
        ),
        (0.0, 0.002, vec!["passes the stopTime 0.001"]),
    ] {
        assert_error(&inst, inst.step(t, h), &words);
        recover(&inst);
        inst.initialize(0.0, Some(0.001));
    }
    unsafe {
        let n: fmi2Integer = -3;
        let vr = fmu.vr("intervals");
        recover(&inst);
        assert_error(
            &inst,
            (a.fmi2SetInteger)(inst.c, &vr, 1, &n),
            &["`intervals` = -3"],
        );
        recover(&inst);
        // Parameters out of the model's range are refused at initialisation, by FMU name.
        assert_eq!(inst.set_real("cM", 1.0), Status::fmi2OK);
        assert_eq!((a.fmi2EnterInitializationMode)(inst.c), Status::fmi2OK);
        assert_error(
            &inst,
            (a.fmi2ExitInitializationMode)(inst.c),
            &["`cM`", "mean_clearance"],
        );
        recover(&inst);
        assert_eq!(inst.set_real("frequency_scale", -5.0), Status::fmi2OK);
        assert_eq!((a.fmi2EnterInitializationMode)(inst.c), Status::fmi2OK);
        assert_error(
            &inst,
            (a.fmi2ExitInitializationMode)(inst.c),
            &["`frequency_scale` = -5"],
        );
        recover(&inst);
        // A read in Initialization Mode builds the model; when it cannot, the read is an
        // error, and so is the next one (no value that was never computed is returned).
        assert_eq!(inst.set_real("cM", 1.0), Status::fmi2OK);
        assert_eq!((a.fmi2EnterInitializationMode)(inst.c), Status::fmi2OK);
        let x = fmu.vr("x");
        let mut value = f64::NAN;
        for _ in 0..2 {
            assert_error(
                &inst,
                (a.fmi2GetReal)(inst.c, &x, 1, &mut value),
                &["`cM`", "mean_clearance"],
            );
        }
        recover(&inst);
    }
}

/// A step the bearing cannot complete returns fmi2Discard with the reason, keeps the last
/// good state, and the status getters answer.
fn assert_discard(inst: &Instance, t: f64, h: f64) -> f64 {
    let status = inst.step(t, h);
    assert_eq!(status, Status::fmi2Discard, "{:?}", inst.messages());
    let record = inst.last_problem().unwrap();
    assert_eq!(record.category, "logStatusDiscard");
    assert!(
        record.message.contains("film collapsed"),
        "{}",
        record.message
    );
    let reached = inst.last_successful_time();
    assert!(reached >= t && reached < t + h, "{reached}");
    // The message gives the time of the state kept, and the start of the internal step that
    // failed, which is no later (the failed step may have been cut and its first parts
    // accepted; the film did not collapse at that start).
    let number_after = |text: &str| -> f64 {
        let at = record.message.find(text).unwrap_or_else(|| {
            panic!("{text:?} not in {:?}", record.message);
        });
        let rest = &record.message[at + text.len()..];
        rest[..rest.find(' ').unwrap()].parse().unwrap()
    };
    assert_eq!(number_after("the state of "), reached);
    let began = number_after("in the internal step that began at t = ");
    assert!(t <= began && began <= reached, "{began} vs {reached}");
    assert!(inst.terminated());
    // The outputs of the last good state stay readable, and are finite.
    for v in inst.reals(&["x", "y", "force_y", "min_film"]) {
        assert!(v.is_finite());
    }
    assert!(inst.real("min_film") > 0.0);
    reached
}

#[test]
fn a_load_far_beyond_capacity_is_discarded_with_the_reason() {
    let fmu = Fmu::unpack("overload", 4, 21);
    let inst = fmu.instantiate("overload", false);
    inst.initialize(0.0, None);
    assert_eq!(inst.step(0.0, 1e-4), Status::fmi2OK);
    // 10 kN on a bearing whose paper load is 91 N.
    assert_eq!(inst.set_real("load_y", 1e4), Status::fmi2OK);
    let reached = assert_discard(&inst, 1e-4, 0.08);
    assert!(reached > 1e-4);
    // No further step from stepFailed.
    assert_error(&inst, inst.step(reached, 1e-4), &["stepFailed"]);
    unsafe {
        assert_eq!((fmu.api.fmi2Reset)(inst.c), Status::fmi2OK);
    }
}

#[test]
fn discard_reasons_are_logged_even_with_logging_switched_off() {
    let fmu = Fmu::unpack("quietdiscard", 4, 21);
    let inst = fmu.instantiate("quietdiscard", false);
    // No asperity contact (roughness 0) and no speed: nothing carries the load.
    assert_eq!(inst.set_real("roughness", 0.0), Status::fmi2OK);
    assert_eq!(inst.set_real("speed", 0.0), Status::fmi2OK);
    inst.initialize(0.0, None);
    unsafe {
        assert_eq!(
            (fmu.api.fmi2SetDebugLogging)(inst.c, 0, 0, null()),
            Status::fmi2OK
        );
    }
    // assert_discard checks the logStatusDiscard record and its reason.
    assert_discard(&inst, 0.0, 0.001);
}

#[test]
fn speed_zero_without_asperity_contact_collapses_the_film() {
    let fmu = Fmu::unpack("speed0", 4, 21);
    let inst = fmu.instantiate("speed0", false);
    assert_eq!(inst.set_real("roughness", 0.0), Status::fmi2OK);
    assert_eq!(inst.set_real("speed", 0.0), Status::fmi2OK);
    inst.initialize(0.0, None);
    // With the asperity contact off only the squeeze film holds the shaft up: it collapses
    // within a millisecond (with contact the journal lands on the shells instead:
    // tests/start_stop.rs).
    let reached = assert_discard(&inst, 0.0, 0.001);
    assert!(reached > 0.0);
    // fmi2Terminate is allowed from stepFailed.
    unsafe {
        assert_eq!((fmu.api.fmi2Terminate)(inst.c), Status::fmi2OK);
    }
}

#[test]
fn functions_not_provided_say_so() {
    let fmu = Fmu::unpack("absent", 4, 21);
    let inst = fmu.instantiate("absent", false);
    inst.initialize(0.0, None);
    let a = &fmu.api;
    let vr = fmu.vr("x");
    let known = fmu.vr("load_y");
    let (dv, mut out) = (1.0, 0.0);
    let order = 1;
    unsafe {
        assert_error(
            &inst,
            (a.fmi2GetDirectionalDerivative)(inst.c, &vr, 1, &known, 1, &dv, &mut out),
            &["providesDirectionalDerivative = false"],
        );
        restart(&inst);
        assert_error(
            &inst,
            (a.fmi2SetRealInputDerivatives)(inst.c, &known, 1, &order, &dv),
            &["canInterpolateInputs = false"],
        );
        restart(&inst);
        assert_error(
            &inst,
            (a.fmi2GetRealOutputDerivatives)(inst.c, &vr, 1, &order, &mut out),
            &["maxOutputDerivativeOrder = 0"],
        );
        restart(&inst);
        // Status kinds the FMU cannot answer give fmi2Discard (FMI 2.0.4 §4.2.3).
        let mut status = Status::fmi2OK;
        let mut i = 0;
        let mut s: fmi2String = null();
        let mut r = 0.0;
        assert_eq!(
            (a.fmi2GetStatus)(inst.c, FMI2_DO_STEP_STATUS, &mut status),
            Status::fmi2Discard
        );
        assert_eq!(
            (a.fmi2GetIntegerStatus)(inst.c, FMI2_DO_STEP_STATUS, &mut i),
            Status::fmi2Discard
        );
        assert_eq!(
            (a.fmi2GetStringStatus)(inst.c, FMI2_PENDING_STATUS, &mut s),
            Status::fmi2Discard
        );
        assert_eq!(
            (a.fmi2GetRealStatus)(inst.c, FMI2_TERMINATED, &mut r),
            Status::fmi2Discard
        );
        // ... and leave the instance usable.
        assert_eq!(inst.step(0.0, 1e-4), Status::fmi2OK);
    }
}

#[test]
fn logging_follows_the_categories_and_prints_percent_literally() {
    let fmu = Fmu::unpack("logging", 4, 21);
    let inst = fmu.instantiate("logging", false);
    let a = &fmu.api;
    inst.initialize(0.0, None);
    assert_eq!(inst.step(0.0, 1e-4), Status::fmi2OK);
    // Logging off at instantiation: no debug categories.
    assert!(
        inst.messages()
            .iter()
            .all(|r| r.category != "logCalls" && r.category != "logSteps")
    );
    let names = [
        CString::new("logCalls").unwrap(),
        CString::new("logSteps").unwrap(),
    ];
    let ptrs: Vec<fmi2String> = names.iter().map(|n| n.as_ptr()).collect();
    unsafe {
        assert_eq!(
            (a.fmi2SetDebugLogging)(inst.c, 1, 2, ptrs.as_ptr()),
            Status::fmi2OK
        );
    }
    assert_eq!(inst.step(1e-4, 1e-4), Status::fmi2OK);
    let log = inst.messages();
    assert!(
        log.iter()
            .any(|r| r.category == "logCalls" && r.message == "fmi2DoStep")
    );
    assert!(
        log.iter()
            .any(|r| r.category == "logSteps" && r.message.contains("internal steps"))
    );
    // All off: errors still come through (logStatusError cannot be switched off).
    unsafe {
        assert_eq!(
            (a.fmi2SetDebugLogging)(inst.c, 0, 0, null()),
            Status::fmi2OK
        );
    }
    inst.clear_log();
    assert_eq!(inst.step(2e-4, 1e-4), Status::fmi2OK);
    assert!(inst.messages().is_empty(), "{:?}", inst.messages());
    // A message holding '%' arrives as a printf format that prints it literally (the test
    // logger panics on any conversion but "%%").
    let odd = CString::new("100%d%s%%n").unwrap();
    let odd_ptr = [odd.as_ptr()];
    unsafe {
        assert_error(
            &inst,
            (a.fmi2SetDebugLogging)(inst.c, 1, 1, odd_ptr.as_ptr()),
            &["`100%d%s%%n`", "logCalls"],
        );
    }
}

/// A value just past the upper end of `range` (or below the lower end when the upper one is
/// out of reach), in Rust units.
fn outside(range: &shell_bearing::model::parameters::Range) -> f64 {
    use shell_bearing::model::parameters::Bound;
    match (range.min, range.max) {
        (_, Bound::Closed(hi) | Bound::Open(hi)) if hi.abs() < 1e300 => hi + 1.0 + hi.abs(),
        (Bound::Closed(lo) | Bound::Open(lo), _) => lo - 1.0 - lo.abs(),
    }
}

#[test]
fn every_parameter_out_of_range_is_refused_by_its_fmu_name() {
    // For each FMU parameter of the table (the paper's groups with `design` = 0, the SI design
    // with `design` = 1): set it just outside its range, alone, and initialise. The refusal
    // must name the FMU variable the user set, not the Rust field.
    use shell_bearing::model::PARAMETERS;
    use shell_bearing::model::design::DESIGN;
    use shell_bearing::model::parameters::Kind;
    let fmu = Fmu::unpack("ranges", 4, 21);
    let inst = fmu.instantiate("ranges", false);
    let scales = shell_bearing::Parameters::default().scales();
    let a = &fmu.api;
    let mut checked = 0;
    let cases = PARAMETERS
        .iter()
        .filter_map(|spec| {
            let name = spec.fmu_name?;
            let factor = spec.scaling.factor(&scales);
            Some((name, spec.kind, outside(&spec.range) * factor, 0))
        })
        .chain(DESIGN.iter().filter_map(|spec| {
            let name = spec.fmu_name?;
            Some((name, spec.kind, outside(&spec.range), 1))
        }));
    for (name, kind, value, design) in cases {
        let status = match kind {
            Kind::Real => inst.set_real(name, value),
            Kind::Count | Kind::Choice(_) => inst.set_integer(name, value as i32),
            // true/false cannot be outside their range.
            Kind::Flag => continue,
        };
        assert_eq!(
            status,
            Status::fmi2OK,
            "{name} = {value}: {:?}",
            inst.messages()
        );
        assert_eq!(inst.set_integer("design", design), Status::fmi2OK);
        unsafe {
            assert_eq!((a.fmi2EnterInitializationMode)(inst.c), Status::fmi2OK);
            assert_error(
                &inst,
                (a.fmi2ExitInitializationMode)(inst.c),
                &[&format!("`{name}`"), "not allowed"],
            );
        }
        recover(&inst);
        checked += 1;
    }
    // Every real, count and choice parameter of both tables.
    assert!(checked > 45, "{checked}");
}
