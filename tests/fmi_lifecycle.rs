//! The whole FMI 2.0 life cycle through the shared library, as an importer drives it, and the
//! paper's case (l = 120 at the default scales) for 0.04 s checked against a force balance
//! and the Rust library itself.

mod fmi_common;

use fmi_common::{Api, Fmu, Status};
use shell_bearing::fmi2::types::*;
use shell_bearing::model::scales::Scales;
use shell_bearing::{Bearing, Parameters};
use std::ffi::CStr;

#[test]
fn every_function_resolves_and_reports_the_standard() {
    let fmu = Fmu::unpack("resolve", 4, 21);
    assert_eq!(Api::NAMES.len(), 34);
    let platform = unsafe { CStr::from_ptr((fmu.api.fmi2GetTypesPlatform)()) };
    let version = unsafe { CStr::from_ptr((fmu.api.fmi2GetVersion)()) };
    assert_eq!(platform.to_str(), Ok("default"));
    assert_eq!(version.to_str(), Ok("2.0"));
}

/// The paper's case for 0.04 s (10000 internal steps of Δt = 0.002, in 1000 communication
/// steps of the default 40 µs): the shaft is steady (docs/model.md §9), and then the film force
/// balances the load: Γ·F + l = 0, in SI force_y + load_y = 0. Tolerance 0.5 % of the load
/// (the figure; the run gets within 1e-6).
#[test]
fn papers_case_for_40_ms_balances_the_load() {
    let fmu = Fmu::unpack("paper", 4, 21);
    let inst = fmu.instantiate("paper", false);
    inst.initialize(0.0, Some(0.08));
    // Initial state: shaft at rest at the origin, pressure ambient, no film force.
    assert_eq!(
        inst.reals(&["x", "y", "vx", "vy", "force_x", "force_y"]),
        vec![0.0; 6]
    );
    assert_eq!(inst.real("shell[2].p[5]"), 101325.0);
    let h = 4e-5;
    let n: usize = 1000;
    for k in 0..n {
        assert_eq!(
            inst.step(k as f64 * h, h),
            Status::fmi2OK,
            "{:?}",
            inst.messages()
        );
    }
    // Every communication point was landed on exactly: 10 internal steps each.
    assert_eq!(inst.integer("internal_steps"), (10 * n) as i32);
    assert!(inst.integer("newton_iterations") >= 1);
    let [fx, fy, lx, ly, vx, vy] =
        inst.reals(&["force_x", "force_y", "load_x", "load_y", "vx", "vy"])[..]
    else {
        unreachable!()
    };
    let load = lx.hypot(ly);
    assert_eq!(ly, 91.1925);
    let imbalance = (fx + lx).hypot(fy + ly) / load;
    assert!(
        imbalance < 0.005,
        "force balance off by {:.3e} of the load",
        imbalance
    );
    // Steady: velocities below 1e-4 in units of c·ν (5e-4 m/s).
    let scale = 1e-5 * 500.0;
    assert!(
        vx.abs() < 1e-4 * scale && vy.abs() < 1e-4 * scale,
        "vx {vx} vy {vy}"
    );

    // Shells 2 and 3 (under the load) carry almost all of it (docs/model.md §9).
    let carried = inst.real("shell[2].force_y") + inst.real("shell[3].force_y");
    assert!(carried / fy > 0.9, "shells 2, 3 carry {carried} of {fy} N");

    // The totals are the sums over the shells; min_film is the least shell minimum.
    let shells: i32 = 4;
    let sum = |what: &str| -> f64 {
        (1..=shells)
            .map(|i| inst.real(&format!("shell[{i}].{what}")))
            .sum()
    };
    assert!((sum("force_x") - fx).abs() <= 1e-12 * load);
    assert!((sum("force_y") - fy).abs() <= 1e-12 * load);
    let least = (1..=shells)
        .map(|i| inst.real(&format!("shell[{i}].min_film")))
        .fold(f64::INFINITY, f64::min);
    assert_eq!(inst.real("min_film"), least);
    let at = inst.integer("min_film_shell");
    assert!((1..=shells).contains(&at));
    assert_eq!(inst.real(&format!("shell[{at}].min_film")), least);
    assert_eq!(
        inst.boolean("film_alarm"),
        least < inst.real("min_film_limit")
    );
    // The pressure at the edges is ambient (boundary condition of eq. (1)).
    for i in 1..=shells {
        for k in [1, 21] {
            let p = inst.real(&format!("shell[{i}].p[{k}]"));
            assert!(
                (p - 101325.0).abs() < 1e-6 * 101325.0,
                "shell {i} station {k}: {p} Pa"
            );
        }
    }

    // The same run through the Rust library directly, converted with the scales of
    // docs/model.md §8: the FMU adds nothing but units.
    let scales = Scales::default();
    let mut bearing = Bearing::new(Parameters::paper(scales.load_from_si(91.1925, 40.0))).unwrap();
    for k in 1..=n {
        bearing
            .advance_to(scales.time_from_si(k as f64 * h))
            .unwrap();
    }
    let shaft = bearing.shaft();
    let [x, y] = inst.reals(&["x", "y"])[..] else {
        unreachable!()
    };
    assert!(
        (x - scales.length_to_si(shaft.x)).abs() <= 1e-12 * x.abs().max(1e-9),
        "{x}"
    );
    assert!(
        (y - scales.length_to_si(shaft.y)).abs() <= 1e-12 * y.abs().max(1e-9),
        "{y}"
    );
    assert!((fy - scales.force_to_si(bearing.film_force()[1])).abs() <= 1e-12 * load);

    unsafe {
        assert_eq!((fmu.api.fmi2Terminate)(inst.c), Status::fmi2OK);
        // Values stay readable after fmi2Terminate.
        assert_eq!(inst.real("force_y"), fy);
    }
}

/// fmi2Reset brings the instance back to the instantiated state with every start value: a
/// reused instance runs exactly like a fresh one, even after parameters and inputs changed.
#[test]
fn a_reset_instance_runs_like_a_fresh_one() {
    let fmu = Fmu::unpack("reset", 4, 21);
    let fresh = fmu.instantiate("fresh", false);
    fresh.initialize(0.0, None);
    let expected = fresh.run(0.0, 1e-4, 20);

    let reused = fmu.instantiate("reused", false);
    assert_eq!(reused.set_real("Lambda", 10.0), Status::fmi2OK);
    assert_eq!(reused.set_real("load_y", 50.0), Status::fmi2OK);
    reused.initialize(0.0, None);
    let other = reused.run(0.0, 1e-4, 5);
    assert_ne!(other[4], expected[4]);
    unsafe {
        assert_eq!((fmu.api.fmi2Terminate)(reused.c), Status::fmi2OK);
        assert_eq!((fmu.api.fmi2Reset)(reused.c), Status::fmi2OK);
    }
    assert_eq!(reused.real_param("Lambda"), 19.0);
    reused.initialize(0.0, None);
    assert_eq!(reused.run(0.0, 1e-4, 20), expected);
}

/// The outputs are evaluated as they are read, each from what it needs: read one at a time
/// (the fingerprint: every output by its own call), all Reals in one call, or a few, after
/// the same steps, every value is the same to the bit; and a read after a step is of the new
/// state, not the last one read (the shaft moves every step of the start-up).
#[test]
fn outputs_read_one_at_a_time_or_together_are_the_same() {
    let fmu = Fmu::unpack("lazy", 4, 21);
    let reals: Vec<&str> = fmu
        .names
        .iter()
        .filter(|n| fmu.causality[*n] == "output" && fmu.types[*n] == "Real")
        .map(String::as_str)
        .collect();
    let (one, all, few) = (
        fmu.instantiate("one", false),
        fmu.instantiate("all", false),
        fmu.instantiate("few", false),
    );
    for inst in [&one, &all, &few] {
        inst.initialize(0.0, None);
    }
    let mut last_y = f64::NAN;
    for k in 0..20 {
        let t = k as f64 * 1e-4;
        for inst in [&one, &all, &few] {
            assert_eq!(inst.step(t, 1e-4), Status::fmi2OK);
        }
        // `few` reads y alone, then force_x with y again, then everything.
        let y = few.real("y");
        assert_ne!(y, last_y, "step {k}: y is the last step's");
        last_y = y;
        assert_eq!(few.reals(&["force_x", "y"])[1].to_bits(), y.to_bits());
        let together = all.reals(&reals);
        let fingerprint = one.fingerprint();
        assert_eq!(fingerprint, few.fingerprint(), "step {k}");
        let singly: Vec<u64> = reals.iter().map(|n| one.real(n).to_bits()).collect();
        let together: Vec<u64> = together.iter().map(|v| v.to_bits()).collect();
        assert_eq!(singly, together, "step {k}");
    }
}

/// canHandleVariableCommunicationStepSize: steps of any length land exactly on their end
/// (internal steps of dt, the last shortened), and the state after 1 ms does not depend on
/// how the millisecond was cut into communication steps beyond round-off of the internal
/// steps' lengths.
#[test]
fn variable_communication_steps_land_on_each_point() {
    let fmu = Fmu::unpack("variable", 4, 21);
    let a = fmu.instantiate("a", false);
    a.initialize(0.0, None);
    // 1 ms in one step: 250 internal steps of 4 µs.
    assert_eq!(a.step(0.0, 1e-3), Status::fmi2OK);
    assert_eq!(a.integer("internal_steps"), 250);

    let b = fmu.instantiate("b", false);
    b.initialize(0.0, None);
    // 1 ms as 10 µs + 1 µs + 989 µs: 3 + 1 + 248 internal steps (the last of each shortened).
    let mut t = 0.0;
    for h in [1e-5, 1e-6, 9.89e-4] {
        assert_eq!(b.step(t, h), Status::fmi2OK);
        t += h;
    }
    assert_eq!(b.integer("internal_steps"), 3 + 1 + 248);
    let (ya, yb) = (a.real("y"), b.real("y"));
    // Different step sequences are different discretisations: agree to the time error of
    // the θ-method over a few uneven steps (well below 1 % of the displacement).
    assert!((ya - yb).abs() < 1e-2 * ya.abs(), "{ya} vs {yb}");
    // A start time other than 0 shifts the clock only.
    let c = fmu.instantiate("c", false);
    c.initialize(10.0, None);
    assert_eq!(c.step(10.0, 1e-3), Status::fmi2OK);
    assert_eq!(c.integer("internal_steps"), 250);
    assert!((c.real("y") - ya).abs() <= 1e-9 * ya.abs());
    assert_eq!(c.last_successful_time(), 10.001);
}

/// A bundle of other size runs too: 3 shells, 11 stations.
#[test]
fn a_three_shell_bundle_instantiates_and_steps() {
    let fmu = Fmu::unpack("three", 3, 11);
    assert!(fmu.vrs.contains_key("shell[3].p[11]"));
    assert!(!fmu.vrs.contains_key("shell[4].p[1]"));
    let inst = fmu.instantiate("three", false);
    inst.initialize(0.0, None);
    assert_eq!(
        inst.step(0.0, 2e-4),
        Status::fmi2OK,
        "{:?}",
        inst.messages()
    );
    assert_eq!(inst.integer("internal_steps"), 50);
    let fy: f64 = (1..=3)
        .map(|i| inst.real(&format!("shell[{i}].force_y")))
        .sum();
    assert!((fy - inst.real("force_y")).abs() <= 1e-12 * inst.real("load_y"));
    let _ = FMI2_TRUE;
}

trait ParamRead {
    fn real_param(&self, name: &str) -> f64;
}

impl ParamRead for fmi_common::Instance<'_> {
    /// A parameter read in Initialization Mode (fmi2GetReal is not allowed in Instantiated).
    fn real_param(&self, name: &str) -> f64 {
        unsafe {
            assert_eq!(
                (self.api().fmi2EnterInitializationMode)(self.c),
                Status::fmi2OK
            );
        }
        let v = self.real(name);
        unsafe {
            assert_eq!((self.api().fmi2Reset)(self.c), Status::fmi2OK);
        }
        v
    }
}

/// Far from time zero the host's times carry more round-off than the bearing's own
/// tolerance for it (an ulp of 1000 s is 1.1e-13 s, 5.7e-11 in units of 1/ν): every
/// communication step must still be whole internal steps of dt, with no extra sliver of a
/// step for the round-off, and the motion must not depend on where the clock started.
#[test]
fn communication_points_far_from_time_zero_take_whole_internal_steps() {
    let fmu = Fmu::unpack("late", 4, 21);
    let h = 4e-5; // ten internal steps of 4 µs
    let n: i32 = 200;
    let run = |start: f64| {
        let inst = fmu.instantiate("late", false);
        inst.initialize(start, None);
        let mut t = start;
        for _ in 0..n {
            assert_eq!(inst.step(t, h), Status::fmi2OK, "{:?}", inst.messages());
            t += h;
        }
        (inst.integer("internal_steps"), inst.real("y"))
    };
    let (_, y0) = run(0.0);
    for start in [1e3, 3e4, 1e5] {
        let (steps, y) = run(start);
        assert_eq!(steps, 10 * n, "start {start} s");
        // The host's step lengths differ from h by the round-off of t at `start` (at most
        // 1.5e-11 s of 4e-5 s at 1e5 s): the motion agrees to well within 1e-6.
        assert!(
            (y - y0).abs() <= 1e-6 * y0.abs(),
            "start {start} s: y {y} vs {y0}"
        );
    }
}

/// Every kind of output at scales, inputs and initial conditions other than the defaults,
/// against the Rust library run on the dimensionless parameters worked out by hand from
/// docs/model.md §8 (not with the crate's `Scales`): c = 20 µm, B = 20 mm, p_a = 2 bar,
/// ν = 1 kHz, d = 50 mm, speed_ref = 8000 rad/s. Then a unit force is p_a·B·d = 200 N, a
/// unit velocity c·ν = 0.02 m/s, a unit time 1 ms; the loads (25, 500) N are
/// l = W·Γ/(d·p_a·B) = (5, 100), the speed 6000 rad/s is Λ = 19·6000/8000 = 14.25, and the
/// initial state x0 = 1 µm, vy0 = 2 mm/s is x = 0.05, v = 0.1.
#[test]
fn outputs_at_other_scales_are_the_librarys_in_si() {
    let fmu = Fmu::unpack("scales", 4, 21);
    let inst = fmu.instantiate("scales", false);
    for (name, value) in [
        ("clearance_scale", 2e-5),
        ("length_scale", 0.02),
        ("ambient_pressure", 2e5),
        ("frequency_scale", 1000.0),
        ("axial_length", 0.05),
        ("speed_ref", 8000.0),
        ("x0", 1e-6),
        ("vy0", 2e-3),
        ("speed", 6000.0),
        ("load_x", 25.0),
        ("load_y", 500.0),
    ] {
        assert_eq!(inst.set_real(name, value), Status::fmi2OK, "{name}");
    }
    inst.initialize(0.0, None);
    let (c, nu, pa, force_unit) = (2e-5, 1000.0, 2e5, 200.0);
    let mut bearing = Bearing::new(Parameters {
        load_x: 5.0,
        load_y: 100.0,
        bearing_number: 14.25,
        initial_x: 0.05,
        initial_v: 0.1,
        ..Parameters::default()
    })
    .unwrap();
    let h = 1e-4;
    for k in 0..10 {
        assert_eq!(
            inst.step(k as f64 * h, h),
            Status::fmi2OK,
            "{:?}",
            inst.messages()
        );
        bearing.advance_to((k + 1) as f64 * h * nu).unwrap();
    }
    // 1 ms is 1.0 in units of 1/ν: 500 internal steps of dt = 0.002.
    assert_eq!(inst.integer("internal_steps"), 500);
    assert_eq!(bearing.steps(), 500);
    // Agreement to 1e-9 of each quantity's scale (the two runs' step lengths differ by
    // round-off of the time conversion only).
    let check = |name: &str, expected: f64, scale: f64| {
        let got = inst.real(name);
        assert!(
            (got - expected).abs() <= 1e-9 * scale,
            "{name}: FMU {got}, library in SI {expected}"
        );
    };
    let shaft = bearing.shaft();
    check("x", c * shaft.x, c);
    check("y", c * shaft.y, c);
    check("vx", c * nu * shaft.u, c * nu);
    check("vy", c * nu * shaft.v, c * nu);
    let force = bearing.film_force();
    check("force_x", force_unit * force[0], 500.0);
    check("force_y", force_unit * force[1], 500.0);
    let min = bearing.min_film();
    check("min_film", c * min.value, c);
    check("min_film_angle", min.angle, 1.0);
    assert_eq!(inst.integer("min_film_shell"), min.shell as i32 + 1);
    for i in 0..4 {
        let shell = bearing.shell(i);
        let name = |what: &str| format!("shell[{}].{what}", i + 1);
        let [fx, fy] = shell.film_force();
        check(&name("force_x"), force_unit * fx, 500.0);
        check(&name("force_y"), force_unit * fy, 500.0);
        check(&name("min_film"), c * shell.min_film().value, c);
        let f = shell.forces();
        for (what, value) in [("f0", f.f0), ("f1", f.f1), ("f2", f.f2), ("f3", f.f3)] {
            check(&name(what), force_unit * value, 500.0);
        }
        check(&name("spring_gap"), c * shell.spring_gap(), c);
        check(&name("shell_gap"), c * shell.shell_gap(), c);
        assert_eq!(
            inst.boolean(&name("spring_contact")),
            shell.spring_contact()
        );
        assert_eq!(inst.boolean(&name("shell_contact")), shell.shell_contact());
        // Stations evenly spaced from x = 0 to x = R = 3.
        for k in [1usize, 8, 21] {
            let x = 3.0 * (k - 1) as f64 / 20.0;
            check(&name(&format!("p[{k}]")), pa * shell.pressure_at(x), pa);
            check(&name(&format!("h[{k}]")), c * shell.film_at(x), c);
            check(&name(&format!("angle[{k}]")), shell.angle_at(x), 1.0);
        }
    }
}

/// Internal steps of 20 ms of the paper's start-up with adaptive steps, the experiment's
/// tolerance (`None`: not defined) and, if given, the `tolerance` parameter; and the warnings.
fn adaptive_steps(
    fmu: &Fmu,
    experiment: Option<f64>,
    parameter: Option<f64>,
) -> (i32, Vec<String>) {
    let inst = fmu.instantiate("tolerance", false);
    assert_eq!(inst.set_integer("step_control", 1), Status::fmi2OK);
    if let Some(t) = parameter {
        assert_eq!(inst.set_real("tolerance", t), Status::fmi2OK);
    }
    let a = inst.api();
    unsafe {
        let (defined, value) = match experiment {
            Some(t) => (FMI2_TRUE, t),
            None => (FMI2_FALSE, 0.0),
        };
        assert_eq!(
            (a.fmi2SetupExperiment)(inst.c, defined, value, 0.0, FMI2_FALSE, 0.0),
            Status::fmi2OK,
            "{:?}",
            inst.messages()
        );
        assert_eq!((a.fmi2EnterInitializationMode)(inst.c), Status::fmi2OK);
        assert_eq!(
            (a.fmi2ExitInitializationMode)(inst.c),
            Status::fmi2OK,
            "{:?}",
            inst.messages()
        );
    }
    for k in 0..50 {
        assert_eq!(inst.step(k as f64 * 4e-4, 4e-4), Status::fmi2OK);
    }
    let warnings = inst
        .messages()
        .into_iter()
        .filter(|m| m.category == "logStatusWarning")
        .map(|m| m.message)
        .collect();
    (inst.integer("internal_steps"), warnings)
}

#[test]
fn setup_experiments_tolerance_serves_the_adaptive_steps_unless_the_parameter_is_set() {
    let fmu = Fmu::unpack("tolerance", 4, 21);
    let (default, _) = adaptive_steps(&fmu, None, None);
    // A tighter tolerance from fmi2SetupExperiment takes more steps, exactly as many as the
    // parameter set to it.
    let (tight, _) = adaptive_steps(&fmu, Some(1e-5), None);
    let (tight_parameter, _) = adaptive_steps(&fmu, None, Some(1e-5));
    assert!(
        tight > default,
        "{tight} steps at 1e-5, {default} at the default"
    );
    assert_eq!(tight, tight_parameter);
    // The parameter, once set, wins over the experiment's.
    let (explicit, _) = adaptive_steps(&fmu, Some(1e-5), Some(1e-2));
    let (loose, _) = adaptive_steps(&fmu, None, Some(1e-2));
    assert_eq!(explicit, loose);
    // A tolerance outside the parameter's range [1e-10, 0.1] is not used, and a warning says
    // so (fmi2SetupExperiment itself refuses one that is not a positive number).
    let (wide, warnings) = adaptive_steps(&fmu, Some(0.5), None);
    assert_eq!(wide, default);
    assert!(
        warnings.iter().any(|w| w.contains("tolerance 0.5")),
        "{warnings:?}"
    );
}
