//! FMU state (FMI 2.0.4 §2.1.8): get/set, serialize/deserialize. Restoring a state and
//! stepping again reproduces the original run bit for bit, in the same instance, in another
//! instance, and in another process; damaged or foreign buffers give fmi2Error, never a crash.

mod fmi_common;

use fmi_common::{Fmu, Status};
use shell_bearing::fmi2::types::fmi2FMUstate;

const H: f64 = 1e-4;

#[test]
fn set_state_reproduces_the_run_bit_for_bit() {
    let fmu = Fmu::unpack("state", 4, 21);
    let inst = fmu.instantiate("state", false);
    inst.initialize(0.0, None);
    inst.run(0.0, H, 10);
    let saved = inst.get_state();
    let first = inst.run(10.0 * H, H, 15);
    // Change an input after the save: restoring must bring the saved input back too.
    assert_eq!(inst.set_real("load_y", 10.0), Status::fmi2OK);
    inst.run(25.0 * H, H, 3);
    unsafe {
        assert_eq!((fmu.api.fmi2SetFMUstate)(inst.c, saved), Status::fmi2OK);
    }
    assert_eq!(inst.real("load_y"), 91.1925);
    let again = inst.run(10.0 * H, H, 15);
    assert!(again == first, "the run after fmi2SetFMUstate differs");

    // fmi2GetFMUstate into an existing state overwrites it.
    let mut slot = saved;
    unsafe {
        assert_eq!((fmu.api.fmi2GetFMUstate)(inst.c, &mut slot), Status::fmi2OK);
    }
    assert_eq!(slot, saved);
    unsafe {
        assert_eq!(
            (fmu.api.fmi2FreeFMUstate)(inst.c, &mut slot),
            Status::fmi2OK
        );
    }
    assert!(slot.is_null());
}

#[test]
fn a_deserialized_state_runs_on_in_another_instance() {
    let fmu = Fmu::unpack("serialize", 4, 21);
    let a = fmu.instantiate("a", false);
    a.initialize(0.0, None);
    a.run(0.0, H, 10);
    let saved = a.get_state();
    let bytes = a.serialize(saved);
    let expected = a.run(10.0 * H, H, 15);

    let b = fmu.instantiate("b", false);
    let (status, state) = b.deserialize(&bytes);
    assert_eq!(status, Status::fmi2OK, "{:?}", b.messages());
    unsafe {
        assert_eq!((fmu.api.fmi2SetFMUstate)(b.c, state), Status::fmi2OK);
    }
    assert!(b.run(10.0 * H, H, 15) == expected);
    // Serializing the deserialized state gives the same bytes.
    assert_eq!(b.serialize(state), bytes);
}

/// The child half of the cross-process test: deserializes the state in the file named by
/// SHELL_BEARING_STATE_IN, runs 15 steps and writes the fingerprints to
/// SHELL_BEARING_STATE_OUT.
fn child(input: &str, output: &str) {
    let bytes = std::fs::read(input).unwrap();
    let fmu = Fmu::unpack("child", 4, 21);
    let inst = fmu.instantiate("child", false);
    let (status, state) = inst.deserialize(&bytes);
    assert_eq!(status, Status::fmi2OK, "{:?}", inst.messages());
    unsafe {
        assert_eq!((fmu.api.fmi2SetFMUstate)(inst.c, state), Status::fmi2OK);
    }
    let run = inst.run(10.0 * H, H, 15);
    let text: Vec<String> = run
        .iter()
        .map(|f| {
            f.iter()
                .map(|v| format!("{v:016x}"))
                .collect::<Vec<_>>()
                .join(" ")
        })
        .collect();
    std::fs::write(output, text.join("\n")).unwrap();
}

/// Serializes a state, starts this test executable again as a child process (running this
/// same test, which then takes the child's part), and compares the child's run with its own.
#[test]
fn a_state_serialized_in_one_process_runs_on_in_another() {
    if let (Ok(input), Ok(output)) = (
        std::env::var("SHELL_BEARING_STATE_IN"),
        std::env::var("SHELL_BEARING_STATE_OUT"),
    ) {
        return child(&input, &output);
    }
    let fmu = Fmu::unpack("parent", 4, 21);
    let inst = fmu.instantiate("parent", false);
    inst.initialize(0.0, None);
    inst.run(0.0, H, 10);
    let bytes = inst.serialize(inst.get_state());
    let expected = inst.run(10.0 * H, H, 15);

    let dir = std::env::temp_dir().join(format!("shell_bearing_xproc_{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let (input, output) = (dir.join("state.bin"), dir.join("run.txt"));
    std::fs::write(&input, &bytes).unwrap();
    let child = std::process::Command::new(std::env::current_exe().unwrap())
        .args([
            "--exact",
            "a_state_serialized_in_one_process_runs_on_in_another",
            "--test-threads=1",
        ])
        .env("SHELL_BEARING_STATE_IN", &input)
        .env("SHELL_BEARING_STATE_OUT", &output)
        .output()
        .expect("start the child process");
    assert!(
        child.status.success(),
        "the child process failed:\n{}\n{}",
        String::from_utf8_lossy(&child.stdout),
        String::from_utf8_lossy(&child.stderr)
    );
    let text = std::fs::read_to_string(&output).expect("the child wrote its run");
    let got: Vec<Vec<u64>> = text
        .lines()
        .map(|l| {
            l.split(' ')
                .map(|v| u64::from_str_radix(v, 16).unwrap())
                .collect()
        })
        .collect();
    let _ = std::fs::remove_dir_all(&dir);
    assert_eq!(got.len(), expected.len());
    assert!(got == expected, "the run in the child process differs");
}

#[test]
fn damaged_truncated_foreign_and_mismatched_buffers_are_refused() {
    let fmu = Fmu::unpack("damaged", 4, 21);
    let inst = fmu.instantiate("damaged", false);
    inst.initialize(0.0, None);
    inst.run(0.0, H, 3);
    let good_state = inst.get_state();
    let bytes = inst.serialize(good_state);
    let after = inst.run(3.0 * H, H, 2);

    let refuse = |buffer: &[u8], what: &str, expect: &str| {
        inst.clear_log();
        let (status, state) = inst.deserialize(buffer);
        assert_eq!(status, Status::fmi2Error, "{what} accepted");
        assert!(state.is_null(), "{what}: a state was returned");
        let message = inst.last_problem().expect("a message").message;
        assert!(message.contains(expect), "{what}: {message}");
        // fmi2Error moved the instance to the error state; a good saved state brings it back.
        unsafe {
            assert_eq!(
                (fmu.api.fmi2SetFMUstate)(inst.c, good_state),
                Status::fmi2OK
            );
        }
    };
    refuse(&bytes[..bytes.len() / 2], "half a buffer", "declares");
    refuse(&bytes[..10], "10 bytes", "too few");
    refuse(&[0x5a; 4096], "a foreign buffer", "magic");
    let mut version = bytes.clone();
    version[8] = 99;
    refuse(&version, "another version", "version 99");
    for at in [20, 100, bytes.len() / 3, bytes.len() - 200, bytes.len() - 1] {
        let mut flipped = bytes.clone();
        flipped[at] ^= 0x01;
        refuse(&flipped, &format!("a bit flipped at byte {at}"), "checksum");
    }
    // A state of a 3-shell bundle is not a state of this 4-shell one.
    let other = Fmu::unpack("damaged-other", 3, 11);
    let small = other.instantiate("other", false);
    small.initialize(0.0, None);
    let foreign = small.serialize(small.get_state());
    refuse(&foreign, "a 3-shell state", "GUID");
    // A buffer too small to serialize into is refused with the size needed.
    let mut tiny = [0u8; 8];
    inst.clear_log();
    let s =
        unsafe { (fmu.api.fmi2SerializeFMUstate)(inst.c, good_state, tiny.as_mut_ptr().cast(), 8) };
    assert_eq!(s, Status::fmi2Error);
    assert!(inst.last_problem().unwrap().message.contains("too small"));
    unsafe {
        assert_eq!(
            (fmu.api.fmi2SetFMUstate)(inst.c, good_state),
            Status::fmi2OK
        );
    }
    // After all that the instance runs on exactly as before.
    assert!(inst.run(3.0 * H, H, 2) == after);
}

#[test]
fn states_are_checked_against_the_instance_that_made_them() {
    let fmu = Fmu::unpack("owner", 4, 21);
    let a = fmu.instantiate("a", false);
    let b = fmu.instantiate("b", false);
    let state = a.get_state();
    // B did not make it.
    unsafe {
        assert_eq!((fmu.api.fmi2SetFMUstate)(b.c, state), Status::fmi2Error);
        assert!(
            b.last_problem()
                .unwrap()
                .message
                .contains("not an FMU state of this instance")
        );
        let mut bogus: fmi2FMUstate = 0x1000 as fmi2FMUstate;
        assert_eq!(
            (fmu.api.fmi2FreeFMUstate)(b.c, &mut bogus),
            Status::fmi2Error
        );
        // Freeing twice: the second time the pointer is no longer a state.
        let mut copy = state;
        let mut slot = state;
        assert_eq!((fmu.api.fmi2FreeFMUstate)(a.c, &mut slot), Status::fmi2OK);
        assert_eq!(
            (fmu.api.fmi2FreeFMUstate)(a.c, &mut copy),
            Status::fmi2Error
        );
        // A null *FMUstate is fine.
        let mut null: fmi2FMUstate = std::ptr::null_mut();
        assert_eq!((fmu.api.fmi2FreeFMUstate)(b.c, &mut null), Status::fmi2OK);
    }
    // States still held when the instance is freed are freed with it (valgrind checks that
    // nothing leaks in the C++ harness).
    let _left = b.get_state();
}
