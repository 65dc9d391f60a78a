//! Several instances in one process, in different threads at once: each gives exactly the
//! results it gives alone (no global state, nothing shared between instances).

mod fmi_common;

use fmi_common::{Fmu, Instance};

/// 2.5 ms (625 internal steps) of a configuration; returns the fingerprint of every
/// communication point.
fn run(inst: &Instance, load_y: f64) -> Vec<Vec<u64>> {
    assert_eq!(inst.set_real("load_y", load_y), fmi_common::Status::fmi2OK);
    inst.initialize(0.0, None);
    inst.run(0.0, 1e-4, 25)
}

#[test]
fn two_instances_in_parallel_threads_match_each_run_alone() {
    let fmu = Fmu::unpack("parallel", 4, 21);
    let loads = [91.1925, 45.0];
    let alone: Vec<Vec<Vec<u64>>> = loads
        .iter()
        .map(|&l| run(&fmu.instantiate("alone", false), l))
        .collect();
    assert_ne!(
        alone[0], alone[1],
        "the two configurations must differ to detect cross-talk"
    );

    let a = fmu.instantiate("thread-a", true);
    let b = fmu.instantiate("thread-b", true);
    let ((ra, a), (rb, b)) = std::thread::scope(|s| {
        let ta = s.spawn(move || (run(&a, loads[0]), a));
        let tb = s.spawn(move || (run(&b, loads[1]), b));
        (ta.join().unwrap(), tb.join().unwrap())
    });
    assert!(
        ra == alone[0],
        "instance A in a thread differs from A alone"
    );
    assert!(
        rb == alone[1],
        "instance B in a thread differs from B alone"
    );
    // Each instance logged under its own name only.
    assert!(a.messages().iter().all(|r| r.instance == "thread-a"));
    assert!(b.messages().iter().all(|r| r.instance == "thread-b"));
    assert!(!a.messages().is_empty());
}
