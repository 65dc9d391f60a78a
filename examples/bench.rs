//! The solver benchmark of docs/performance.md, single-threaded:
//!
//! ```text
//! cargo run --release --example bench -- [--json] [--repeats 3]
//! ```
//!
//! For the paper's case at l = 120 it measures, as the median of several repeats:
//! - steps per second over the first 5000 steps from the origin (the transient, contacts
//!   changing) and over 5000 steps at the steady state, for J = 20, 40, 80, 160;
//! - Newton iterations, Jacobian factorisations and active-set retries per step;
//! - the share of time in residual and Jacobian assembly, the banded factorisation, the
//!   banded substitutions and the Schur complement (J = 40, transient);
//! - the same steps solved with one dense LU of the whole Jacobian (nalgebra) instead of
//!   the banded/Schur method, at J = 20 and 40: their ratio shows what the structure pays;
//! - N = 3, 4, 6, 8 shells at J = 40, to show how the cost grows with N;
//! - real time (`--realtime-only` runs this section alone): wall seconds per simulated
//!   second, with adaptive steps at the default tolerance and with the paper's fixed steps,
//!   for the l = 120 start-up (80 ms), one second at rest, the l = 65 orbit (80 ms) and the
//!   FMU at 40 µs and 10 µs communication steps (the default experiment, 80 ms, called
//!   through the exported `fmi2*` functions as an importer calls them, each run in a
//!   process of its own, as an importer's, whose heap has not grown before), each with
//!   its error against a fixed-step reference of Δt = 0.0005 (a quarter of the paper's);
//!   `--tolerance T` sets the adaptive steps' tolerance (default 1e-3, the parameter's);
//! - accuracy per cost (`--accuracy-only` runs this section alone): for the paper's upwind
//!   Couette flux and the second-order one at J = 10..160, the steady pressure's error on the
//!   linear slider against the shooting reference of tests/support/reynolds_reference.rs (in
//!   % of the peak gauge pressure), the l = 120 equilibrium's distance from a J = 320
//!   second-order one, the l = 65 orbit's late amplitude (adaptive steps at 1e-4) and the
//!   fixed steps per second of the transient;
//! - the analysis layer (src/analysis), each answer beside the transient it replaces: the
//!   equilibrium at l = 120, the least damped eigenvalues at l = 65, the threshold load at
//!   Λ = 19, K and C at 50 frequencies, and a 20 × 20 map of load × speed on 2 cores
//!   (`--analysis-only` runs this section alone);
//! - the finite-length film (`--finite-only` runs this section alone): fixed steps of the
//!   first tenth of the start-up with 8, 16 and 32 axial cells against the long film's on
//!   the same steps, where the time of a step goes, and the equilibrium, stability and
//!   threshold against the long film's.
//!
//! Times are wall-clock on whatever machine runs it; compare ratios from one run.

use clap::Parser;
use serde_json::{Map, Value, json};
use shell_bearing::analysis::{
    Equilibrium, OperatingPoint, ThresholdOptions, Varied, stability_map, threshold,
};
use shell_bearing::model::reynolds::CouetteScheme;
use shell_bearing::model::system::StepControl;
use shell_bearing::model::{LinearSolver, Mesh};
use shell_bearing::{Bearing, JournalPath, Parameters, Shaft};
use std::time::Instant;

#[path = "../tests/support/reynolds_reference.rs"]
mod reynolds_reference;
#[path = "../tests/support/slider.rs"]
mod slider;

#[derive(Parser, Debug)]
#[command(about = "Benchmark the bearing solver")]
struct Args {
    /// Print one JSON object instead of the tables.
    #[arg(long)]
    json: bool,
    /// Repeats of each measurement; the median is reported.
    #[arg(long, default_value_t = 3)]
    repeats: usize,
    /// Steps per measurement (the transient's first steps, or steps at rest).
    #[arg(long, default_value_t = 5000)]
    steps: usize,
    /// Steps measured for the dense-LU baseline (it is slow), and for the banded solver on
    /// the same steps.
    #[arg(long, default_value_t = 500)]
    dense_steps: usize,
    /// Run the analysis section only.
    #[arg(long)]
    analysis_only: bool,
    /// Run the real-time section only.
    #[arg(long)]
    realtime_only: bool,
    /// Run the accuracy-per-cost section only.
    #[arg(long)]
    accuracy_only: bool,
    /// Run the finite-length film's section only.
    #[arg(long)]
    finite_only: bool,
    /// The real-time section's tolerance for adaptive steps (default: the parameter's
    /// default).
    #[arg(long)]
    tolerance: Option<f64>,
    /// Internal: run one FMU case of the real-time section from this unpacked FMU and print
    /// its result as JSON (the section runs each FMU case in a process of its own, as an
    /// importer's, whose allocator has not grown its heap before).
    #[arg(long, hide = true)]
    fmu_dir: Option<std::path::PathBuf>,
    /// Internal: the case's communication step [s].
    #[arg(long, hide = true)]
    fmu_step: Option<f64>,
    /// Internal: the case's tolerance, for adaptive steps.
    #[arg(long, hide = true)]
    fmu_tolerance: Option<f64>,
    /// Internal: with `output_interpolation` = 1.
    #[arg(long, hide = true)]
    fmu_interpolate: bool,
    /// Internal: reading every Real output after each step.
    #[arg(long, hide = true)]
    fmu_every_output: bool,
}

/// Counts over a run.
#[derive(Debug, Clone, Copy, Default)]
struct Run {
    seconds: f64,
    steps: usize,
    newton: usize,
    linearisations: usize,
    retries: usize,
}

impl Run {
    fn per_second(&self) -> f64 {
        self.steps as f64 / self.seconds
    }
    fn per_step(&self, count: usize) -> f64 {
        count as f64 / self.steps as f64
    }
}

/// Times `steps` steps of `bearing` (consumed).
fn time_steps(mut bearing: Bearing, steps: usize) -> Run {
    let mut run = Run::default();
    let start = Instant::now();
    for _ in 0..steps {
        let report = bearing.step().expect("benchmark step failed");
        run.newton += report.newton_iterations;
        run.linearisations += report.linearisations;
        run.retries += report.active_set_passes - 1;
        run.steps += 1;
    }
    run.seconds = start.elapsed().as_secs_f64();
    run
}

/// `steps` steps of a bearing of `params` with the profiling clock on: the wall time \[s\]
/// and the parts of it the profile names, with their seconds.
fn profiled_steps(params: Parameters, steps: usize) -> (f64, [(&'static str, f64); 5]) {
    let mut profiled = Bearing::new(params).unwrap();
    profiled.set_profiling(true);
    let start = Instant::now();
    for _ in 0..steps {
        profiled.step().expect("profiled step failed");
    }
    let total = start.elapsed().as_secs_f64();
    let p = profiled.profile().expect("profiling is on");
    let parts = [
        ("residual", p.residual.as_secs_f64()),
        ("jacobian_assembly", p.jacobian.as_secs_f64()),
        ("banded_factorisation", p.bordered.band_factor.as_secs_f64()),
        ("banded_solves", p.bordered.band_solve.as_secs_f64()),
        ("schur_complement", p.bordered.schur.as_secs_f64()),
    ];
    (total, parts)
}

/// The median run of `repeats`, by time.
fn median(repeats: usize, mut once: impl FnMut() -> Run) -> Run {
    let mut runs: Vec<Run> = (0..repeats.max(1)).map(|_| once()).collect();
    runs.sort_by(|a, b| a.seconds.total_cmp(&b.seconds));
    runs[runs.len() / 2]
}

fn paper(intervals: usize, shells: usize) -> Parameters {
    Parameters {
        intervals,
        shells,
        ..Parameters::paper(120.0)
    }
}

/// The median wall time of `repeats` runs of `f` \[s\].
fn median_seconds(repeats: usize, mut f: impl FnMut()) -> f64 {
    let mut times: Vec<f64> = (0..repeats.max(1))
        .map(|_| {
            let start = Instant::now();
            f();
            start.elapsed().as_secs_f64()
        })
        .collect();
    times.sort_by(f64::total_cmp);
    times[times.len() / 2]
}

/// Seconds per step of the paper's case at `load` from the origin, over `steps` steps.
fn seconds_per_step(load: f64, steps: usize) -> f64 {
    let mut bearing = Bearing::new(Parameters::paper(load)).unwrap();
    let start = Instant::now();
    for _ in 0..steps {
        bearing.step().expect("benchmark step failed");
    }
    start.elapsed().as_secs_f64() / steps as f64
}

/// The analysis section: each answer timed beside the transient it replaces. Returns the
/// JSON object and the lines of the table.
fn analysis_section(repeats: usize) -> (Value, Vec<String>) {
    let params = Parameters::paper(120.0);
    let at = |l: f64| OperatingPoint::along_load_line(&params, l);
    let mut lines = Vec::new();
    // Equilibrium at l = 120 against stepping to the steady state (6869 steps).
    let equilibrium = median_seconds(repeats, || {
        Equilibrium::solve(&params, at(120.0)).unwrap();
    });
    let to_steady = median_seconds(1, || {
        let mut bearing = Bearing::new(Parameters::paper(120.0)).unwrap();
        while !bearing.is_steady() {
            bearing.step().unwrap();
        }
    });
    lines.push(format!(
        "equilibrium, l = 120              {:>9.2} ms   (transient to steady, 6869 steps: {:.2} s)",
        1e3 * equilibrium,
        to_steady
    ));
    // Least damped eigenvalues at l = 65 against 200 000 steps at l = 68 (timed over 20 000
    // and scaled).
    let eq65 = Equilibrium::solve(&params, at(65.0)).unwrap();
    let eigen = median_seconds(repeats, || {
        eq65.stability().unwrap();
    });
    let per_step = seconds_per_step(68.0, 20_000);
    let long_run = 200_000.0 * per_step;
    lines.push(format!(
        "least damped eigenvalues, l = 65  {:>9.2} ms   (200 000 steps at l = 68: {:.1} s, from 20 000 timed)",
        1e3 * eigen,
        long_run
    ));
    // The threshold at Λ = 19 against two such runs (l = 68 and 69) that still leave it open.
    let mut found = None;
    let thresh = median_seconds(repeats, || {
        found = Some(
            threshold(
                &params,
                at(65.0),
                Varied::Load,
                60.0,
                75.0,
                &ThresholdOptions::default(),
            )
            .unwrap(),
        );
    });
    let found = found.unwrap();
    lines.push(format!(
        "threshold at Λ = 19 (l = {:.3})   {:>9.2} ms   (two transients of 200 000 steps: {:.1} s)",
        found.threshold,
        1e3 * thresh,
        2.0 * long_run
    ));
    // K and C at 50 frequencies against the driven journal of the coefficient test: two
    // runs of 2.0 + 4 periods a frequency.
    let eq120 = Equilibrium::solve(&params, at(120.0)).unwrap();
    let frequencies: Vec<f64> = (1..=50).map(|k| 0.8 * k as f64).collect();
    let coefficients = median_seconds(repeats, || {
        eq120.coefficients(&frequencies).unwrap();
    });
    let driven_steps: f64 = frequencies
        .iter()
        .map(|w| 2.0 * (2.0 + 4.0 * 2.0 * std::f64::consts::PI / w) / 0.002)
        .sum();
    let driven_per_step = {
        let mut bearing = eq120.bearing().unwrap();
        let start = Instant::now();
        for k in 0..2000 {
            let t0 = bearing.time();
            let x = |t: f64| [eq120.x() + 1e-3 * (6.0 * t).sin(), eq120.y()];
            bearing
                .set_journal_path(Some(JournalPath {
                    start_time: t0,
                    start: x(t0),
                    end_time: t0 + 0.002,
                    end: x(t0 + 0.002),
                }))
                .unwrap();
            bearing.step().unwrap();
            let _ = k;
        }
        start.elapsed().as_secs_f64() / 2000.0
    };
    lines.push(format!(
        "K, C at 50 frequencies, l = 120   {:>9.2} ms   (driven journal, {:.0} steps: {:.1} s)",
        1e3 * coefficients,
        driven_steps,
        driven_steps * driven_per_step
    ));
    // A 20 × 20 map on 2 cores against 400 transients of 200 000 steps.
    let loads: Vec<f64> = (0..20).map(|k| 40.0 + 6.0 * k as f64).collect();
    let lambdas: Vec<f64> = (0..20).map(|k| 10.0 + 1.0 * k as f64).collect();
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(2)
        .build()
        .unwrap();
    let start = Instant::now();
    let map = pool.install(|| stability_map(&params, [0.0, 1.0], &loads, &lambdas));
    let map_seconds = start.elapsed().as_secs_f64();
    let failed = map.points.iter().filter(|p| p.error.is_some()).count();
    lines.push(format!(
        "map 20 × 20 (l 40..154, Λ 10..29), 2 cores {:>6.2} s    (400 transients of 200 000 steps: {:.0} s on one core; {failed} points without an equilibrium)",
        map_seconds,
        400.0 * long_run
    ));
    let json = json!({
        "equilibrium_l120_seconds": equilibrium,
        "transient_to_steady_l120_seconds": to_steady,
        "eigenvalues_l65_seconds": eigen,
        "transient_200000_steps_l68_seconds": long_run,
        "threshold_lambda19_seconds": thresh,
        "threshold_lambda19_load": found.threshold,
        "threshold_lambda19_whirl_ratio": found.whirl_ratio,
        "coefficients_50_frequencies_seconds": coefficients,
        "driven_journal_50_frequencies_seconds": driven_steps * driven_per_step,
        "map_20x20_two_cores_seconds": map_seconds,
        "map_points_without_equilibrium": failed,
    });
    (json, lines)
}

/// The time between the samples that errors are measured at: the FMU's default
/// communication step, 40 µs = 0.02 time units.
const SAMPLE: f64 = 0.02;
/// The reference's step: a quarter of the paper's.
const REFERENCE_STEP: f64 = 0.0005;
/// 80 ms at ν = 500 Hz.
const RUN: f64 = 40.0;

/// (x_S, y_S) every [`SAMPLE`] from t = 0 to `end` of fixed steps of `dt` at `load` from the
/// origin.
fn fixed_samples(load: f64, end: f64, dt: f64) -> Vec<(f64, f64)> {
    let mut bearing = Bearing::new(Parameters {
        time_step: dt,
        ..Parameters::paper(load)
    })
    .unwrap();
    let count = (end / SAMPLE).round() as usize;
    let mut out = vec![(0.0, 0.0)];
    for k in 1..=count {
        bearing
            .advance_to(k as f64 * SAMPLE)
            .expect("reference step");
        let s = bearing.shaft();
        out.push((s.x, s.y));
    }
    out
}

/// The shaft's position at `t` on `path` ([`Shaft::on_path`]).
fn interpolate(path: &[(f64, Shaft)], t: f64) -> (f64, f64) {
    let s = Shaft::on_path(path, t);
    (s.x, s.y)
}

/// The largest distance between `samples` and `reference` (both every [`SAMPLE`]).
fn largest_distance(samples: &[(f64, f64)], reference: &[(f64, f64)]) -> f64 {
    samples
        .iter()
        .zip(reference)
        .map(|(a, b)| ((a.0 - b.0).powi(2) + (a.1 - b.1).powi(2)).sqrt())
        .fold(0.0, f64::max)
}

/// A Rust run: its wall seconds, the bearing at its end, its path (t, shaft) step by step.
type RustRun = (f64, Bearing, Vec<(f64, Shaft)>);
/// An FMU run: its wall seconds, its internal steps, (x, y) in units of c every 40 µs.
type FmuRun = (f64, u64, Vec<(f64, f64)>);

/// One case of the real-time section.
#[derive(Debug, Clone)]
struct RealTime {
    name: &'static str,
    stepping: &'static str,
    /// Wall seconds of the run.
    wall: f64,
    /// Simulated seconds.
    simulated: f64,
    steps: u64,
    /// Largest distance of the shaft from the reference's, in units of c.
    error: f64,
}

impl RealTime {
    fn ratio(&self) -> f64 {
        self.wall / self.simulated
    }
}

/// A Rust run of `params` from `bearing` over `span`, one `step_towards` (adaptive) or
/// `step` (fixed) at a time, recording the path.
fn rust_run(mut bearing: Bearing, span: f64) -> RustRun {
    let end = bearing.time() + span;
    let adaptive = bearing.parameters().step_control == StepControl::Adaptive;
    let mut path = Vec::with_capacity(if adaptive { 4096 } else { 1 << 16 });
    path.push((bearing.time(), bearing.shaft()));
    let start = Instant::now();
    while bearing.time() < end {
        if adaptive {
            bearing.step_towards(end).expect("adaptive step");
        } else {
            bearing
                .advance_to((bearing.time() + bearing.parameters().time_step).min(end))
                .expect("fixed step");
        }
        path.push((bearing.time(), bearing.shaft()));
    }
    (start.elapsed().as_secs_f64(), bearing, path)
}

/// One FMU case of the real-time section.
struct FmuCase {
    /// The communication step [s].
    step: f64,
    /// Adaptive steps at this tolerance; fixed steps when `None`.
    tolerance: Option<f64>,
    /// `output_interpolation` = 1.
    interpolate: bool,
    /// Every Real output read after each step, not only x and y.
    every_output: bool,
}

/// [`fmu_run`] in a process of its own (this benchmark again, with the hidden `--fmu-*`
/// arguments): the allocator starts from nothing, as in an importer that loads the FMU,
/// not from the heap the benchmark's earlier sections have grown.
fn fmu_run_in_process(dir: &std::path::Path, case: &FmuCase) -> FmuRun {
    let mut command = std::process::Command::new(std::env::current_exe().expect("this program"));
    command
        .arg("--fmu-dir")
        .arg(dir)
        .arg("--fmu-step")
        .arg(case.step.to_string());
    if let Some(tolerance) = case.tolerance {
        command.arg("--fmu-tolerance").arg(tolerance.to_string());
    }
    if case.interpolate {
        command.arg("--fmu-interpolate");
    }
    if case.every_output {
        command.arg("--fmu-every-output");
    }
    let output = command.output().expect("the FMU case's process");
    assert!(
        output.status.success(),
        "the FMU case failed: {}",
        String::from_utf8_lossy(&output.stderr)
    );
    let result: Value = serde_json::from_slice(&output.stdout).expect("the FMU case's JSON");
    let samples = result["samples"]
        .as_array()
        .expect("samples")
        .iter()
        .map(|p| (p[0].as_f64().unwrap(), p[1].as_f64().unwrap()))
        .collect();
    (
        result["wall"].as_f64().expect("wall"),
        result["steps"].as_u64().expect("steps"),
        samples,
    )
}

/// The FMU of the default bundle, instantiated in-process through the exported C functions:
/// the default experiment (0 to 80 ms, the inputs at their start values) in communication
/// steps of the case's `step` seconds, reading x and y after each (with `every_output`,
/// every Real output in the same call, as an importer that records them all does; the FMU
/// evaluates an output only when it is read). Returns (wall seconds of the steps, internal
/// steps, (x, y) in units of c every 40 µs).
fn fmu_run(dir: &std::path::Path, case: &FmuCase) -> FmuRun {
    let &FmuCase {
        step,
        tolerance: adaptive,
        interpolate,
        every_output,
    } = case;
    use shell_bearing::fmi2::functions::*;
    use shell_bearing::fmi2::model_description::from_xml;
    use shell_bearing::fmi2::resources::file_uri_of_path;
    use shell_bearing::fmi2::types::*;
    use std::ffi::CString;
    let md = from_xml(&std::fs::read_to_string(dir.join("modelDescription.xml")).unwrap())
        .expect("modelDescription.xml");
    let vr = |name: &str| {
        md.model_variables
            .variables
            .iter()
            .find(|v| v.name == name)
            .unwrap_or_else(|| panic!("no variable {name}"))
            .value_reference
    };
    let (guid, resources) = (
        CString::new(md.guid.clone()).unwrap(),
        CString::new(file_uri_of_path(&dir.join("resources"))).unwrap(),
    );
    let callbacks = fmi2CallbackFunctions {
        logger: None,
        allocate_memory: None,
        free_memory: None,
        step_finished: None,
        component_environment: std::ptr::null_mut(),
    };
    let name = CString::new("bench").unwrap();
    // x and y first: the samples are the first two values read.
    let mut outputs = vec![vr("x"), vr("y")];
    if every_output {
        outputs.extend(
            md.model_variables
                .variables
                .iter()
                .filter(|v| {
                    v.causality == "output" && v.real.is_some() && v.name != "x" && v.name != "y"
                })
                .map(|v| v.value_reference),
        );
    }
    let steps_vr = vr("internal_steps");
    let stop = RUN / 500.0;
    let count = (stop / step).round() as usize;
    let every = (SAMPLE / 500.0 / step).round() as usize;
    let mut samples = vec![(0.0, 0.0)];
    // SAFETY: the FMI 2.0 calling sequence of a Co-Simulation importer, with valid
    // NUL-terminated strings, callbacks and buffers that outlive each call.
    unsafe {
        let c = fmi2Instantiate(
            name.as_ptr(),
            FMI2_CO_SIMULATION,
            guid.as_ptr(),
            resources.as_ptr(),
            &callbacks,
            FMI2_FALSE,
            FMI2_FALSE,
        );
        assert!(!c.is_null(), "fmi2Instantiate failed");
        if let Some(tolerance) = adaptive {
            let control = vr("step_control");
            assert_eq!(fmi2SetInteger(c, &control, 1, &1), fmi2Status::fmi2OK);
            let tolerance_vr = vr("tolerance");
            assert_eq!(
                fmi2SetReal(c, &tolerance_vr, 1, &tolerance),
                fmi2Status::fmi2OK
            );
        }
        if interpolate {
            let switch = vr("output_interpolation");
            assert_eq!(fmi2SetInteger(c, &switch, 1, &1), fmi2Status::fmi2OK);
        }
        assert_eq!(
            fmi2SetupExperiment(c, FMI2_FALSE, 0.0, 0.0, FMI2_TRUE, stop),
            fmi2Status::fmi2OK
        );
        assert_eq!(fmi2EnterInitializationMode(c), fmi2Status::fmi2OK);
        assert_eq!(fmi2ExitInitializationMode(c), fmi2Status::fmi2OK);
        let mut values = vec![0.0; outputs.len()];
        let start = Instant::now();
        for k in 0..count {
            let status = fmi2DoStep(c, k as f64 * step, step, FMI2_TRUE);
            assert_eq!(
                status,
                fmi2Status::fmi2OK,
                "fmi2DoStep at {}",
                k as f64 * step
            );
            assert_eq!(
                fmi2GetReal(c, outputs.as_ptr(), outputs.len(), values.as_mut_ptr()),
                fmi2Status::fmi2OK
            );
            if (k + 1) % every == 0 {
                samples.push((values[0] / 1e-5, values[1] / 1e-5));
            }
        }
        let wall = start.elapsed().as_secs_f64();
        let mut steps = 0;
        assert_eq!(
            fmi2GetInteger(c, &steps_vr, 1, &mut steps),
            fmi2Status::fmi2OK
        );
        fmi2Terminate(c);
        fmi2FreeInstance(c);
        (wall, steps as u64, samples)
    }
}

/// The real-time section: every case with adaptive steps (the default tolerance) and with
/// the paper's fixed steps. Returns the JSON object and the lines of the table.
fn realtime_section(repeats: usize, tolerance: f64) -> (Value, Vec<String>) {
    let reference_120 = fixed_samples(120.0, RUN, REFERENCE_STEP);
    let reference_65 = fixed_samples(65.0, RUN, REFERENCE_STEP);
    let params = |load: f64, stepping: StepControl| Parameters {
        step_control: stepping,
        tolerance,
        ..Parameters::paper(load)
    };
    let mut cases = Vec::new();
    for (stepping, label) in [
        (StepControl::Adaptive, "adaptive"),
        (StepControl::Fixed, "fixed"),
    ] {
        // The two transients.
        for (name, load, reference) in [
            ("l = 120 start-up, 80 ms", 120.0, &reference_120),
            ("l = 65 orbit, 80 ms", 65.0, &reference_65),
        ] {
            let mut runs: Vec<RustRun> = (0..repeats.max(1))
                .map(|_| rust_run(Bearing::new(params(load, stepping)).unwrap(), RUN))
                .collect();
            runs.sort_by(|a, b| a.0.total_cmp(&b.0));
            let (wall, bearing, path) = runs.swap_remove(runs.len() / 2);
            let samples: Vec<(f64, f64)> = (0..reference.len())
                .map(|k| interpolate(&path, k as f64 * SAMPLE))
                .collect();
            cases.push(RealTime {
                name,
                stepping: label,
                wall,
                simulated: RUN / 500.0,
                steps: bearing.steps(),
                error: largest_distance(&samples, reference),
            });
        }
        // One second at rest, after the start-up: its error is the distance from the rest
        // of the discrete equations, which the fixed steps reach to 1e-12.
        let mut settled = Bearing::new(params(120.0, stepping)).unwrap();
        settled.advance_to(RUN).unwrap();
        let rest = *reference_120.last().unwrap();
        let mut runs: Vec<RustRun> = (0..repeats.max(1))
            .map(|_| rust_run(settled.clone(), 500.0))
            .collect();
        runs.sort_by(|a, b| a.0.total_cmp(&b.0));
        let (wall, bearing, path) = runs.swap_remove(runs.len() / 2);
        let error = path
            .iter()
            .map(|(_, s)| ((s.x - rest.0).powi(2) + (s.y - rest.1).powi(2)).sqrt())
            .fold(0.0, f64::max);
        cases.push(RealTime {
            name: "1 s at rest (l = 120)",
            stepping: label,
            wall,
            simulated: 1.0,
            steps: bearing.steps() - settled.steps(),
            error,
        });
    }
    // The FMU.
    let dir = std::env::temp_dir().join(format!("shell_bearing_bench_{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    shell_bearing::fmu::bundle::write_unpacked(
        &dir,
        shell_bearing::fmu::bundle::BundleConfig::default(),
        None,
        None,
    )
    .expect("an unpacked FMU");
    for (adaptive, interpolate, every_output, label) in [
        (true, false, false, "adaptive"),
        (true, false, true, "adaptive, every output"),
        (true, true, false, "adaptive, interpolated"),
        (false, false, false, "fixed"),
    ] {
        for (name, step) in [
            ("FMU, 40 µs communication steps", 4e-5),
            ("FMU, 10 µs communication steps", 1e-5),
        ] {
            let mut runs: Vec<FmuRun> = (0..repeats.max(1))
                .map(|_| {
                    fmu_run_in_process(
                        &dir,
                        &FmuCase {
                            step,
                            tolerance: adaptive.then_some(tolerance),
                            interpolate,
                            every_output,
                        },
                    )
                })
                .collect();
            runs.sort_by(|a, b| a.0.total_cmp(&b.0));
            let (wall, steps, samples) = runs.swap_remove(runs.len() / 2);
            cases.push(RealTime {
                name,
                stepping: label,
                wall,
                simulated: RUN / 500.0,
                steps,
                error: largest_distance(&samples, &reference_120),
            });
        }
    }
    let _ = std::fs::remove_dir_all(&dir);
    // The paper's fixed steps against the same reference, for scale.
    let mut lines = vec![format!(
        "{:<34} {:<22} {:>12} {:>10} {:>8} {:>12}",
        "case", "steps", "wall s/sim s", "wall s", "steps", "error [c]"
    )];
    let mut json = Vec::new();
    for c in &cases {
        lines.push(format!(
            "{:<34} {:<22} {:>12.3} {:>10.4} {:>8} {:>12.2e}",
            c.name,
            c.stepping,
            c.ratio(),
            c.wall,
            c.steps,
            c.error
        ));
        json.push(json!({
            "case": c.name,
            "stepping": c.stepping,
            "wall_seconds_per_simulated_second": c.ratio(),
            "wall_seconds": c.wall,
            "simulated_seconds": c.simulated,
            "internal_steps": c.steps,
            "largest_position_error_c": c.error,
        }));
    }
    (
        json!({
            "reference_step": REFERENCE_STEP,
            "tolerance": tolerance,
            "cases": json,
        }),
        lines,
    )
}

/// The finite-length film's section: fixed steps of the first tenth of the l = 120 start-up
/// (J = 40) with 8, 16 and 32 axial cells against the long film's on the same steps, where a
/// step's time goes at 16 cells, and the equilibrium, the least damped eigenvalues and the
/// threshold against the long film's. Returns the JSON and the lines.
fn finite_section(repeats: usize, steps: usize) -> (Value, Vec<String>) {
    use shell_bearing::model::finite_film::FilmModel;
    let finite = |cells: usize| Parameters {
        film_model: FilmModel::Finite,
        axial_cells: cells,
        ..paper(40, 4)
    };
    let mut lines = vec![format!(
        "{:<22} {:>12} {:>12} {:>14} {:>18}",
        "film (J = 40)", "steps/s", "µs a step", "× the long's", "Newton/step, fact."
    )];
    let mut json = Vec::new();
    // The finite film's steps are some 20 times the long film's: a tenth of the steps, the
    // long film's over the same ones (the start-up's first steps take more iterations than
    // its later ones, so both films step through the same part of it).
    let finite_steps = (steps / 10).max(50);
    // A tenth of the start-up is a few hundredths of a second of the long film: ten times
    // the repeats for a median as steady as the finite film's.
    let long = median(10 * repeats, || {
        time_steps(Bearing::new(paper(40, 4)).unwrap(), finite_steps)
    });
    let long_step = long.seconds / long.steps as f64;
    let mut rows = vec![("long".to_string(), long)];
    for cells in [8, 16, 32] {
        let run = median(repeats, || {
            time_steps(Bearing::new(finite(cells)).unwrap(), finite_steps)
        });
        rows.push((format!("finite, {cells} cells"), run));
    }
    for (name, run) in &rows {
        let step = run.seconds / run.steps as f64;
        lines.push(format!(
            "{name:<22} {:>12.0} {:>12.1} {:>14.1} {:>12.2}, {:.3}",
            run.per_second(),
            1e6 * step,
            step / long_step,
            run.per_step(run.newton),
            run.per_step(run.linearisations)
        ));
        json.push(json!({
            "film": name,
            "steps_per_second": run.per_second(),
            "ratio_to_long": step / long_step,
            "newton_per_step": run.per_step(run.newton),
            "factorisations_per_step": run.per_step(run.linearisations),
        }));
    }
    // Where a step of 16 cells goes.
    let (total, parts) = profiled_steps(finite(16), finite_steps);
    let mut shares = Map::new();
    let mut share_line = String::from("a step of 16 cells:");
    for (name, seconds) in parts {
        shares.insert(name.into(), json!(seconds / total));
        share_line.push_str(&format!(" {name} {:.0} %,", 100.0 * seconds / total));
    }
    share_line.pop();
    lines.push(share_line);
    // The analyses at l = 120 (threshold: in load between l = 10 and 120 at Λ = 19).
    let mut analyses = Vec::new();
    for (name, params) in [("long", paper(40, 4)), ("finite, 16 cells", finite(16))] {
        let point = OperatingPoint::of(&params);
        let equilibrium = median_seconds(repeats, || {
            Equilibrium::solve(&params, point).unwrap();
        });
        let eq = Equilibrium::solve(&params, point).unwrap();
        let stability = median_seconds(repeats, || {
            eq.stability().unwrap();
        });
        let threshold_seconds = median_seconds(repeats, || {
            threshold(
                &params,
                point,
                Varied::Load,
                10.0,
                120.0,
                &ThresholdOptions::default(),
            )
            .unwrap();
        });
        lines.push(format!(
            "{name:<22} equilibrium {:.1} ms, stability {:.1} ms, threshold {:.2} s",
            1e3 * equilibrium,
            1e3 * stability,
            threshold_seconds
        ));
        analyses.push(json!({
            "film": name,
            "equilibrium_seconds": equilibrium,
            "stability_seconds": stability,
            "threshold_seconds": threshold_seconds,
        }));
    }
    (
        json!({ "steps": json, "time_shares_16_cells": shares, "analyses": analyses }),
        lines,
    )
}

/// The accuracy-per-cost section: each scheme at each J. Returns the JSON and the lines.
fn accuracy_section(repeats: usize) -> (Value, Vec<String>) {
    let reference = reynolds_reference::steady_reynolds(19.0, 3.0, &slider::slider);
    let peak = (0..=3000)
        .map(|k| reference.pressure_at(3.0 * k as f64 / 3000.0) - 1.0)
        .fold(0.0, f64::max);
    let params = |scheme: CouetteScheme, intervals: usize| Parameters {
        couette_scheme: scheme,
        intervals,
        ..Parameters::paper(120.0)
    };
    let at = |p: &Parameters| OperatingPoint::along_load_line(p, 120.0);
    let fine = params(CouetteScheme::SecondOrder, 320);
    let rest = Equilibrium::solve(&fine, at(&fine)).expect("the J = 320 equilibrium");
    let mut lines = vec![format!(
        "{:<13} {:>4} {:>16} {:>22} {:>20} {:>16}",
        "scheme",
        "J",
        "slider error %",
        "equilibrium error [c]",
        "l = 65 late ampl.",
        "transient st/s"
    )];
    let mut json = Vec::new();
    for (scheme, name) in [
        (CouetteScheme::Upwind, "upwind"),
        (CouetteScheme::SecondOrder, "second_order"),
    ] {
        for intervals in [10, 20, 40, 80, 160] {
            let mesh = Mesh::new(intervals, 3.0, 0.44, 4.0);
            let p = slider::steady(&mesh, scheme);
            let slider_error = 100.0
                * mesh.nodes.iter().zip(&p).fold(0.0f64, |m, (&x, &pj)| {
                    m.max((pj - reference.pressure_at(x)).abs())
                })
                / peak;
            let case = params(scheme, intervals);
            let equilibrium = Equilibrium::solve(&case, at(&case))
                .map(|e| ((e.x() - rest.x()).powi(2) + (e.y() - rest.y()).powi(2)).sqrt())
                .ok();
            let mut orbit = Bearing::new(Parameters {
                step_control: StepControl::Adaptive,
                tolerance: 1e-4,
                load_y: 65.0,
                ..case.clone()
            })
            .unwrap();
            let mut path = vec![(0.0, orbit.shaft())];
            let mut failed = false;
            while orbit.time() < RUN && !failed {
                failed = orbit.step_towards(RUN).is_err();
                path.push((orbit.time(), orbit.shaft()));
            }
            let late = (!failed).then(|| {
                let samples: Vec<(f64, f64)> = (15001..=20000)
                    .map(|k| interpolate(&path, 0.002 * k as f64))
                    .collect();
                let n = samples.len() as f64;
                let (mx, my) = samples
                    .iter()
                    .fold((0.0, 0.0), |(a, b), q| (a + q.0 / n, b + q.1 / n));
                samples
                    .iter()
                    .map(|q| ((q.0 - mx).powi(2) + (q.1 - my).powi(2)).sqrt())
                    .fold(0.0, f64::max)
            });
            let speed = median(repeats, || {
                time_steps(Bearing::new(case.clone()).unwrap(), 2000)
            })
            .per_second();
            let show = |v: Option<f64>, digits: usize| {
                v.map_or("failed".to_string(), |v| format!("{v:.digits$e}"))
            };
            lines.push(format!(
                "{name:<13} {intervals:>4} {slider_error:>16.4} {:>22} {:>20} {speed:>16.0}",
                show(equilibrium, 2),
                late.map_or("failed".to_string(), |v| format!("{v:.4}")),
            ));
            json.push(json!({
                "scheme": name,
                "intervals": intervals,
                "slider_error_percent_of_peak": slider_error,
                "equilibrium_l120_distance_from_j320_c": equilibrium,
                "orbit_l65_late_amplitude": late,
                "transient_steps_per_second": speed,
            }));
        }
    }
    (json!({ "cases": json }), lines)
}

fn main() {
    let args = Args::parse();
    if let Some(dir) = &args.fmu_dir {
        let step = args.fmu_step.expect("--fmu-step with --fmu-dir");
        let (wall, steps, samples) = fmu_run(
            dir,
            &FmuCase {
                step,
                tolerance: args.fmu_tolerance,
                interpolate: args.fmu_interpolate,
                every_output: args.fmu_every_output,
            },
        );
        println!(
            "{}",
            json!({ "wall": wall, "steps": steps, "samples": samples })
        );
        return;
    }
    if args.realtime_only {
        let (json, lines) = realtime_section(
            args.repeats,
            args.tolerance.unwrap_or(Parameters::default().tolerance),
        );
        if args.json {
            println!("{}", json!({ "realtime": json }));
        } else {
            println!(
                "Real time (one core), median of {} repeats; errors: the largest distance of \
                 the shaft centre from a fixed-step run of Δt = {REFERENCE_STEP}, in units of c:",
                args.repeats
            );
            for line in lines {
                println!("  {line}");
            }
        }
        return;
    }
    if args.accuracy_only {
        let (json, lines) = accuracy_section(args.repeats);
        if args.json {
            println!("{}", json!({ "accuracy": json }));
        } else {
            println!(
                "Accuracy per cost of the two Couette fluxes, median of {} repeats:",
                args.repeats
            );
            for line in lines {
                println!("  {line}");
            }
        }
        return;
    }
    if args.finite_only {
        let (json, lines) = finite_section(args.repeats, args.steps);
        if args.json {
            println!("{}", json!({ "finite": json }));
        } else {
            println!(
                "The finite-length film against the long film, median of {} repeats:",
                args.repeats
            );
            for line in lines {
                println!("  {line}");
            }
        }
        return;
    }
    if args.analysis_only {
        let (json, lines) = analysis_section(args.repeats);
        if args.json {
            println!("{}", json!({ "analysis": json }));
        } else {
            println!(
                "Analysis (J = 40, one core unless said), median of {} repeats:",
                args.repeats
            );
            for line in lines {
                println!("  {line}");
            }
        }
        return;
    }
    let mut transient = Map::new();
    let mut steady = Map::new();
    let mut newton = Map::new();
    let mut factorisations = Map::new();
    let mut retries = Map::new();
    let mut rows = Vec::new();
    for intervals in [20, 40, 80, 160] {
        let params = paper(intervals, 4);
        let from_origin = median(args.repeats, || {
            time_steps(Bearing::new(params.clone()).unwrap(), args.steps)
        });
        // At rest: step well past the settling (about 7000 steps) first.
        let mut settled = Bearing::new(params.clone()).unwrap();
        for _ in 0..12000 {
            settled.step().expect("settling failed");
        }
        let at_rest = median(args.repeats, || time_steps(settled.clone(), args.steps));
        let key = intervals.to_string();
        transient.insert(key.clone(), json!(from_origin.per_second()));
        steady.insert(key.clone(), json!(at_rest.per_second()));
        newton.insert(
            key.clone(),
            json!({"transient": from_origin.per_step(from_origin.newton), "steady": at_rest.per_step(at_rest.newton)}),
        );
        factorisations.insert(
            key.clone(),
            json!({"transient": from_origin.per_step(from_origin.linearisations), "steady": at_rest.per_step(at_rest.linearisations)}),
        );
        retries.insert(key, json!(from_origin.per_step(from_origin.retries)));
        rows.push((intervals, from_origin, at_rest));
    }

    // Where the time goes: J = 40, the transient.
    let (total, parts) = profiled_steps(paper(40, 4), args.steps);
    let accounted: f64 = parts.iter().map(|(_, s)| s).sum();
    let mut shares = Map::new();
    for (name, seconds) in parts {
        shares.insert(name.into(), json!(seconds / total));
    }
    shares.insert("other".into(), json!((total - accounted) / total));

    // The dense baseline on the same first steps, with the same Newton (factorisation
    // carried over) and with full Newton (a factorisation every iteration) for both.
    let mut dense_ratio = Map::new();
    let mut dense_ratio_full = Map::new();
    let mut dense_rows = Vec::new();
    for intervals in [20, 40] {
        for reuse in [true, false] {
            let mut params = paper(intervals, 4);
            params.reuse_jacobian = reuse;
            // Full Newton with dense LU takes 0.1 s a step at J = 40: a fifth of the steps.
            let steps = if reuse {
                args.dense_steps
            } else {
                args.dense_steps / 5
            };
            let banded = median(args.repeats, || {
                time_steps(Bearing::new(params.clone()).unwrap(), steps)
            });
            params.linear_solver = LinearSolver::Dense;
            let dense = median(1, || {
                time_steps(Bearing::new(params.clone()).unwrap(), steps)
            });
            let ratio = dense.seconds / banded.seconds;
            let table = if reuse {
                &mut dense_ratio
            } else {
                &mut dense_ratio_full
            };
            table.insert(intervals.to_string(), json!(ratio));
            dense_rows.push((intervals, reuse, steps, banded, dense, ratio));
        }
    }

    // Cost against the number of shells.
    let mut by_shells = Map::new();
    let mut shell_rows = Vec::new();
    for shells in [3, 4, 6, 8] {
        let params = paper(40, shells);
        let run = median(args.repeats, || {
            let mut bearing = Bearing::new(params.clone()).unwrap();
            let mut run = Run::default();
            let start = Instant::now();
            for _ in 0..args.steps {
                match bearing.step() {
                    Ok(report) => {
                        run.newton += report.newton_iterations;
                        run.linearisations += report.linearisations;
                        run.steps += 1;
                    }
                    Err(_) => break,
                }
            }
            run.seconds = start.elapsed().as_secs_f64();
            run
        });
        by_shells.insert(shells.to_string(), json!(run.per_second()));
        shell_rows.push((shells, run));
    }

    let (analysis, analysis_lines) = analysis_section(args.repeats);
    let (realtime, realtime_lines) = realtime_section(
        args.repeats,
        args.tolerance.unwrap_or(Parameters::default().tolerance),
    );
    let (accuracy, accuracy_lines) = accuracy_section(args.repeats);
    let (finite, finite_lines) = finite_section(args.repeats, args.steps);
    if args.json {
        let summary = json!({
            "finite": finite,
            "analysis": analysis,
            "realtime": realtime,
            "accuracy": accuracy,
            "case": "paper, l = 120",
            "repeats": args.repeats,
            "steps": args.steps,
            "steps_per_second": {"transient": transient, "steady": steady},
            "newton_per_step": newton,
            "factorisations_per_step": factorisations,
            "active_set_retries_per_step": retries,
            "time_shares_j40_transient": shares,
            "dense_steps": args.dense_steps,
            "dense_ratio": dense_ratio,
            "dense_ratio_full_newton": dense_ratio_full,
            "steps_per_second_by_shells_j40_transient": by_shells,
        });
        println!("{summary}");
        return;
    }
    println!(
        "Paper's case at l = 120, median of {} repeats of {} steps",
        args.repeats, args.steps
    );
    println!();
    println!(
        "   J | transient steps/s | steady steps/s | Newton/step (tr., st.) | factorisations/step (tr., st.) | retries/step"
    );
    for (j, tr, st) in &rows {
        println!(
            "{j:>4} | {:>17.0} | {:>14.0} | {:>10.2}, {:>10.2} | {:>14.4}, {:>14.4} | {:.4}",
            tr.per_second(),
            st.per_second(),
            tr.per_step(tr.newton),
            st.per_step(st.newton),
            tr.per_step(tr.linearisations),
            st.per_step(st.linearisations),
            tr.per_step(tr.retries)
        );
    }
    let base = rows[1].1.per_second();
    println!(
        "time per step against J = 40 (transient): {}",
        rows.iter()
            .map(|(j, tr, _)| format!("J = {j}: {:.2}", base / tr.per_second()))
            .collect::<Vec<_>>()
            .join(", ")
    );
    println!();
    println!("Where the time goes (J = 40, transient, {total:.3} s):");
    for (name, share) in &shares {
        println!(
            "  {name:<22} {:>5.1} %",
            100.0 * share.as_f64().unwrap_or(0.0)
        );
    }
    println!();
    println!("Dense LU of the whole Jacobian against banded LU + Schur, on the first steps:");
    for (j, reuse, steps, banded, dense, ratio) in &dense_rows {
        let newton = if *reuse {
            "factorisation carried over"
        } else {
            "full Newton"
        };
        println!(
            "  J = {j}, {newton}, {steps} steps: banded {:.4} s, dense {:.3} s: dense/banded = {ratio:.0}",
            banded.seconds, dense.seconds
        );
    }
    println!();
    println!(
        "Analysis (J = 40, one core unless said), median of {} repeats:",
        args.repeats
    );
    for line in &analysis_lines {
        println!("  {line}");
    }
    println!();
    println!(
        "Real time (one core), median of {} repeats; errors: the largest distance of the \
         shaft centre from a fixed-step run of Δt = {REFERENCE_STEP}, in units of c:",
        args.repeats
    );
    for line in &realtime_lines {
        println!("  {line}");
    }
    println!();
    println!(
        "Accuracy per cost of the two Couette fluxes, median of {} repeats:",
        args.repeats
    );
    for line in &accuracy_lines {
        println!("  {line}");
    }
    println!();
    println!("The finite-length film against the long film:");
    for line in &finite_lines {
        println!("  {line}");
    }
    println!();
    println!("Shells (J = 40, first {} steps):", args.steps);
    for (n, run) in &shell_rows {
        println!(
            "  N = {n}: {:.0} steps/s over {} steps, {:.2} Newton/step",
            run.per_second(),
            run.steps,
            run.per_step(run.newton)
        );
    }
}
