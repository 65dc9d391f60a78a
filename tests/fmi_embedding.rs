//! The FMU inside a rotor model (issue 10's checks), through the C ABI:
//! - the SI design gives the run of the paper's groups, and a mix of the two is refused;
//! - gravity adds the journal's weight to the load;
//! - the start from equilibrium: outputs at t = 0 are the analysis's equilibrium, constant
//!   inputs leave it there, a sudden 1.5× load from it runs;
//! - the synchronous coefficients are the analysis's;
//! - the motion-driven variant driven by a force-driven run's journal motion gives back that
//!   run's film force;
//! - its directional derivatives against central finite differences of its outputs.

mod fmi_common;

use fmi_common::{Fmu, Instance, Status};
use shell_bearing::Parameters;
use shell_bearing::analysis::{Equilibrium, OperatingPoint, rotation_rate};

const DT: f64 = 4e-6;
const C: f64 = 1e-5;

fn exit(inst: &Instance) -> Status {
    unsafe {
        assert_eq!(
            (inst.api().fmi2SetupExperiment)(inst.c, 0, 0.0, 0.0, 0, 0.0),
            Status::fmi2OK
        );
        assert_eq!(
            (inst.api().fmi2EnterInitializationMode)(inst.c),
            Status::fmi2OK
        );
        (inst.api().fmi2ExitInitializationMode)(inst.c)
    }
}

fn steps(inst: &Instance, from: f64, h: f64, n: usize) {
    for k in 0..n {
        let t = from + k as f64 * h;
        assert_eq!(
            inst.step(t, h),
            Status::fmi2OK,
            "at {t}: {:?}",
            inst.messages()
        );
    }
}

#[test]
fn the_si_design_runs_as_the_papers_groups_and_a_mix_is_refused() {
    let fmu = Fmu::unpack("design", 4, 21);
    let groups = fmu.instantiate("groups", false);
    assert_eq!(exit(&groups), Status::fmi2OK);
    steps(&groups, 0.0, 4e-5, 25);
    let si = fmu.instantiate("si", false);
    assert_eq!(si.set_integer("design", 1), Status::fmi2OK);
    assert_eq!(exit(&si), Status::fmi2OK, "{:?}", si.messages());
    steps(&si, 0.0, 4e-5, 25);
    // The groups follow from the SI design to round-off: the runs agree closely.
    for name in ["x", "y", "force_x", "force_y", "min_film"] {
        let (a, b) = (si.real(name), groups.real(name));
        assert!(
            (a - b).abs() <= 1e-9 * b.abs().max(1e-6),
            "{name}: {a} vs {b}"
        );
    }
    // A changed SI quantity moves the run: twice the viscosity is twice Λ and σ.
    let viscous = fmu.instantiate("viscous", false);
    assert_eq!(viscous.set_integer("design", 1), Status::fmi2OK);
    assert_eq!(
        viscous.set_real("gas_viscosity", 2.0 * 1.688_75e-5),
        Status::fmi2OK
    );
    assert_eq!(exit(&viscous), Status::fmi2OK);
    let doubled = fmu.instantiate("doubled", false);
    assert_eq!(
        doubled.set_reals(&[("Lambda", 38.0), ("sigma", 2.0)]),
        Status::fmi2OK
    );
    assert_eq!(exit(&doubled), Status::fmi2OK);
    steps(&viscous, 0.0, 4e-5, 10);
    steps(&doubled, 0.0, 4e-5, 10);
    let (a, b) = (viscous.real("y"), doubled.real("y"));
    assert!((a - b).abs() <= 1e-9 * b.abs(), "{a} vs {b}");
    // A group set while the SI design is on, or an SI quantity with the groups: refused.
    let mixed = fmu.instantiate("mixed", false);
    assert_eq!(mixed.set_integer("design", 1), Status::fmi2OK);
    assert_eq!(mixed.set_real("Lambda", 20.0), Status::fmi2OK);
    assert_eq!(exit(&mixed), Status::fmi2Error);
    let message = mixed.last_problem().unwrap().message;
    assert!(
        message.contains("`Lambda`") && message.contains("`design` = 1"),
        "{message}"
    );
    let mixed = fmu.instantiate("mixed-2", false);
    assert_eq!(mixed.set_real("gas_viscosity", 2e-5), Status::fmi2OK);
    assert_eq!(exit(&mixed), Status::fmi2Error);
    let message = mixed.last_problem().unwrap().message;
    assert!(
        message.contains("`gas_viscosity`") && message.contains("`design` = 0"),
        "{message}"
    );
}

#[test]
fn the_start_from_equilibrium_is_the_analysis_equilibrium_and_stays() {
    let fmu = Fmu::unpack("equilibrium", 4, 21);
    let inst = fmu.instantiate("equilibrium", false);
    assert_eq!(inst.set_integer("initial_state", 1), Status::fmi2OK);
    assert_eq!(exit(&inst), Status::fmi2OK, "{:?}", inst.messages());
    let params = Parameters::default();
    let eq = Equilibrium::solve(&params, OperatingPoint::of(&params)).unwrap();
    let (x0, y0) = (inst.real("x"), inst.real("y"));
    assert!(
        (x0 - C * eq.x()).abs() < 1e-12 * C,
        "x {x0} vs {}",
        C * eq.x()
    );
    assert!(
        (y0 - C * eq.y()).abs() < 1e-12 * C,
        "y {y0} vs {}",
        C * eq.y()
    );
    let film = C * eq.min_film().value;
    assert!((inst.real("min_film") - film).abs() < 1e-12 * film);
    assert!((inst.real("force_y") + inst.real("load_y")).abs() < 1e-6 * inst.real("load_y"));
    // 10 ms of constant inputs: the journal moves less than 1e-6 c.
    steps(&inst, 0.0, 4e-5, 250);
    let moved = (inst.real("x") - x0).hypot(inst.real("y") - y0);
    assert!(moved < 1e-6 * C, "moved {moved} m");
    // A sudden 1.5× load applied at the equilibrium runs (5 ms).
    assert_eq!(inst.set_real("load_y", 1.5 * 91.1925), Status::fmi2OK);
    steps(&inst, 0.01, 4e-5, 125);
    assert!(inst.real("y") > y0);
}

#[test]
fn gravity_adds_the_journals_weight_to_the_load() {
    let fmu = Fmu::unpack("gravity", 4, 21);
    let inst = fmu.instantiate("gravity", false);
    assert_eq!(inst.set_integer("initial_state", 1), Status::fmi2OK);
    assert_eq!(inst.set_real("gravity_y", 9.81), Status::fmi2OK);
    assert_eq!(exit(&inst), Status::fmi2OK, "{:?}", inst.messages());
    // The mass Γ = 40 implies at the reference scales: p_a B d/(Γ c ν²) = 0.303975 kg.
    let weight = 0.303_975 * 9.81;
    let total = 91.1925 + weight;
    assert!(
        (inst.real("force_y") + total).abs() < 1e-6 * total,
        "{}",
        inst.real("force_y")
    );
}

#[test]
fn the_coefficient_outputs_are_the_analysis_synchronous_coefficients() {
    let fmu = Fmu::unpack("coefficients", 4, 21);
    let inst = fmu.instantiate("coefficients", false);
    assert_eq!(exit(&inst), Status::fmi2OK);
    assert!(inst.boolean("coefficients_valid"));
    let params = Parameters::default();
    let eq = Equilibrium::solve(&params, OperatingPoint::of(&params)).unwrap();
    let c = eq
        .coefficients(&[rotation_rate(&params, params.bearing_number)])
        .unwrap()[0];
    let axes = ["x", "y"];
    for i in 0..2 {
        for j in 0..2 {
            let k = inst.real(&format!("k{}{}", axes[i], axes[j]));
            let d = inst.real(&format!("c{}{}", axes[i], axes[j]));
            assert!((k - c.stiffness_si[i][j]).abs() <= 1e-9 * c.stiffness_si[i][j].abs());
            assert!((d - c.damping_si[i][j]).abs() <= 1e-9 * c.damping_si[i][j].abs());
        }
    }
    // At zero speed the asperities carry the journal: the coefficients are those of the
    // equilibrium on the asperities at zero whirl frequency (tests/start_stop.rs checks
    // them against finite differences of equilibria).
    let still = fmu.instantiate("still", false);
    assert_eq!(still.set_real("speed", 0.0), Status::fmi2OK);
    assert_eq!(exit(&still), Status::fmi2OK);
    assert!(still.boolean("coefficients_valid"));
    let rest = Equilibrium::solve(
        &params,
        OperatingPoint {
            bearing_number: 0.0,
            ..OperatingPoint::of(&params)
        },
    )
    .unwrap();
    let c = rest.coefficients(&[0.0]).unwrap()[0];
    for i in 0..2 {
        for j in 0..2 {
            let k = still.real(&format!("k{}{}", axes[i], axes[j]));
            let d = still.real(&format!("c{}{}", axes[i], axes[j]));
            assert!((k - c.stiffness_si[i][j]).abs() <= 1e-9 * c.stiffness_si[i][j].abs());
            assert!((d - c.damping_si[i][j]).abs() <= 1e-9 * c.damping_si[i][j].abs());
        }
    }
    assert!(still.real("kyy") > 0.0 && still.real("kxx") > 0.0);
    // Without asperity contact there is no equilibrium at zero speed: the coefficients say
    // so and are zero.
    let smooth = fmu.instantiate("smooth", false);
    assert_eq!(smooth.set_real("roughness", 0.0), Status::fmi2OK);
    assert_eq!(smooth.set_real("speed", 0.0), Status::fmi2OK);
    assert_eq!(exit(&smooth), Status::fmi2OK);
    assert!(!smooth.boolean("coefficients_valid"));
    assert_eq!(smooth.real("kxx"), 0.0);
}

/// The force-driven run of the paper's start-up, every `every` internal steps: (t, x, y, vx,
/// vy, force_x, force_y) at each communication point.
fn force_run(h: f64, n: usize) -> Vec<[f64; 7]> {
    let fmu = Fmu::unpack("force-run", 4, 21);
    let inst = fmu.instantiate("force-run", false);
    assert_eq!(exit(&inst), Status::fmi2OK);
    let read = |t: f64| {
        let v = inst.reals(&["x", "y", "vx", "vy", "force_x", "force_y"]);
        [t, v[0], v[1], v[2], v[3], v[4], v[5]]
    };
    let mut out = vec![read(0.0)];
    for k in 0..n {
        let t = k as f64 * h;
        assert_eq!(inst.step(t, h), Status::fmi2OK);
        out.push(read(t + h));
    }
    out
}

/// The motion-driven variant fed the journal motion of `run`; the velocity input of each step
/// is `velocity(k)`. Its film force at each communication point (read before the next inputs
/// are set).
fn motion_run(run: &[[f64; 7]], h: f64, velocity: impl Fn(usize) -> [f64; 2]) -> Vec<[f64; 2]> {
    let fmu = Fmu::unpack_motion("motion-run");
    let inst = fmu.instantiate("motion-run", false);
    assert_eq!(exit(&inst), Status::fmi2OK, "{:?}", inst.messages());
    let mut out = vec![[inst.real("force_x"), inst.real("force_y")]];
    for (k, point) in run[..run.len() - 1].iter().enumerate() {
        let v = velocity(k);
        let set = [("x", point[1]), ("y", point[2]), ("vx", v[0]), ("vy", v[1])];
        assert_eq!(inst.set_reals(&set), Status::fmi2OK);
        assert_eq!(
            inst.step(point[0], h),
            Status::fmi2OK,
            "{:?}",
            inst.messages()
        );
        out.push([inst.real("force_x"), inst.real("force_y")]);
    }
    out
}

#[test]
fn the_motion_variant_driven_by_a_force_run_gives_back_its_film_force() {
    // One internal step a communication step: the journal's path between the nodes is the
    // force run's when the velocity input is the chord velocity (x_{n+1} − x_n)/h, and the
    // film sees the same positions at every node.
    let run = force_run(DT, 400);
    let motion = motion_run(&run, DT, |k| {
        [
            (run[k + 1][1] - run[k][1]) / DT,
            (run[k + 1][2] - run[k][2]) / DT,
        ]
    });
    let scale = run.iter().map(|r| r[6].abs()).fold(0.0, f64::max);
    let worst = run
        .iter()
        .zip(&motion)
        .map(|(r, m)| (r[5] - m[0]).abs().max((r[6] - m[1]).abs()))
        .fold(0.0, f64::max);
    eprintln!(
        "communication step = internal step: worst force difference {worst:e} N of {scale} N"
    );
    assert!(worst <= 1e-6 * scale, "{worst} N of {scale} N");

    // Ten internal steps a communication step, the force run's own velocities: the journal
    // moves on a straight line over each step where the force run's curves; the difference
    // is of the order of h² times the acceleration.
    let h = 10.0 * DT;
    let run = force_run(h, 40);
    let motion = motion_run(&run, h, |k| [run[k][3], run[k][4]]);
    let scale = run.iter().map(|r| r[6].abs()).fold(0.0, f64::max);
    let worst = run
        .iter()
        .zip(&motion)
        .map(|(r, m)| (r[5] - m[0]).abs().max((r[6] - m[1]).abs()))
        .fold(0.0, f64::max);
    eprintln!(
        "communication step = 10 internal steps: worst force difference {worst:e} N of {scale} N"
    );
    assert!(worst <= 0.05 * scale, "{worst} N of {scale} N");
}

/// Initialises a motion-driven instance with its journal held where the force-driven
/// bearing's equilibrium has it, the film in equilibrium about it; returns (x, y) \[m\].
fn start_at_the_equilibrium(inst: &Instance) -> (f64, f64) {
    let params = Parameters::default();
    let eq = Equilibrium::solve(&params, OperatingPoint::of(&params)).unwrap();
    let (x, y) = (C * eq.x(), C * eq.y());
    assert_eq!(inst.set_reals(&[("x", x), ("y", y)]), Status::fmi2OK);
    assert_eq!(inst.set_integer("initial_state", 1), Status::fmi2OK);
    assert_eq!(exit(inst), Status::fmi2OK, "{:?}", inst.messages());
    (x, y)
}

#[test]
fn directional_derivatives_match_central_differences_through_the_c_abi() {
    let fmu = Fmu::unpack_motion("derivatives");
    let inst = fmu.instantiate("derivatives", false);
    let (x, y) = start_at_the_equilibrium(&inst);
    steps(&inst, 0.0, 4e-5, 5);
    let unknowns = [fmu.vr("force_x"), fmu.vr("force_y")];
    let base = [("x", x), ("y", y), ("vx", 0.0), ("vy", 0.0)];
    for (i, (name, _)) in base.iter().enumerate() {
        let known = fmu.vr(name);
        let mut analytic = [0.0; 2];
        let seed = 1.0;
        let s = unsafe {
            (inst.api().fmi2GetDirectionalDerivative)(
                inst.c,
                unknowns.as_ptr(),
                2,
                &known,
                1,
                &seed,
                analytic.as_mut_ptr(),
            )
        };
        assert_eq!(s, Status::fmi2OK, "{:?}", inst.messages());
        let delta = if i < 2 { 1e-8 } else { 1e-4 };
        let force_at = |offset: f64| {
            let mut set = base;
            set[i].1 += offset;
            assert_eq!(inst.set_reals(&set), Status::fmi2OK);
            inst.reals(&["force_x", "force_y"])
        };
        let (plus, minus) = (force_at(delta), force_at(-delta));
        for o in 0..2 {
            let numeric = (plus[o] - minus[o]) / (2.0 * delta);
            assert!(
                (numeric - analytic[o]).abs() <= 1e-6 * analytic[o].abs().max(1.0),
                "d force_{o} / d {name}: {numeric} vs {}",
                analytic[o]
            );
        }
    }
    // The stiffness the derivatives give is the synchronous one the FMU reports.
    let mut d = [0.0; 1];
    let known = fmu.vr("x");
    let s = unsafe {
        (inst.api().fmi2GetDirectionalDerivative)(
            inst.c,
            &unknowns[0],
            1,
            &known,
            1,
            &1.0,
            d.as_mut_ptr(),
        )
    };
    assert_eq!(s, Status::fmi2OK);
    assert!((d[0] + inst.real("kxx")).abs() <= 1e-12 * inst.real("kxx").abs());
}

#[test]
fn fresh_inputs_equal_to_the_films_journal_leave_the_film_force_as_it_is() {
    // The feedthrough F − K(x − x_film) − C(v − v_film) refers to the journal the film has at
    // the end of the last step: its position, and its velocity along the step's path (from
    // where the film had it to x + vx·H: (x_end − x_start)/H). Inputs set to exactly that
    // state must give the film force read before they were set, to round-off; inputs off it
    // by δv must give −C·δv more.
    let fmu = Fmu::unpack_motion("reference");
    let inst = fmu.instantiate("reference", false);
    let (x, y) = start_at_the_equilibrium(&inst);
    // One step whose inputs are off the film's journal: set 0.1 µm across it, moving at
    // 2 mm/s, so that the path runs from (x, y) to (x + 1e-7 + 2e-3·H, y).
    let h = 4e-5;
    let (x0, vx0) = (x + 1e-7, 2e-3);
    assert_eq!(
        inst.set_reals(&[("x", x0), ("y", y), ("vx", vx0), ("vy", 0.0)]),
        Status::fmi2OK
    );
    assert_eq!(inst.step(0.0, h), Status::fmi2OK);
    let film = inst.reals(&["force_x", "force_y"]);
    let end = x0 + vx0 * h;
    let path_velocity = (end - x) / h;
    assert_eq!(
        inst.set_reals(&[("x", end), ("y", y), ("vx", path_velocity), ("vy", 0.0)]),
        Status::fmi2OK
    );
    let same = inst.reals(&["force_x", "force_y"]);
    for i in 0..2 {
        assert!(
            (same[i] - film[i]).abs() <= 1e-9 * film[i].abs().max(1.0),
            "force {i}: {} after the step, {} with the film's journal as inputs",
            film[i],
            same[i]
        );
    }
    let dv = 1e-3;
    assert_eq!(
        inst.set_reals(&[("x", end), ("y", y), ("vx", path_velocity + dv)]),
        Status::fmi2OK
    );
    let moved = inst.reals(&["force_x", "force_y"]);
    let (cxx, cyx) = (inst.real("cxx"), inst.real("cyx"));
    assert!((moved[0] - (film[0] - cxx * dv)).abs() <= 1e-9 * film[0].abs().max(1.0));
    assert!((moved[1] - (film[1] - cyx * dv)).abs() <= 1e-9 * film[1].abs().max(1.0));
    // A read that names a force twice, first after the inputs are set again, gets it with
    // the feedthrough added once: the same bits.
    assert_eq!(
        inst.set_reals(&[("x", end), ("y", y), ("vx", path_velocity + dv)]),
        Status::fmi2OK
    );
    let twice = inst.reals(&["force_x", "force_x", "force_y"]);
    assert_eq!(
        twice.iter().map(|f| f.to_bits()).collect::<Vec<_>>(),
        [moved[0], moved[0], moved[1]].map(f64::to_bits)
    );
}
