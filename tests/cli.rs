//! The `shell-bearing` command: every subcommand's --json carries the keys docs/analysis.md
//! promises, with the values of the library it calls (`shell_bearing::analysis`), in SI.

use std::process::Command;

use serde_json::Value;
use shell_bearing::Parameters;
use shell_bearing::analysis::{Equilibrium, OperatingPoint};
use shell_bearing::model::finite_film::FilmModel;

fn run(args: &[&str]) -> Value {
    let out = Command::new(env!("CARGO_BIN_EXE_shell-bearing"))
        .args(args)
        .output()
        .expect("run shell-bearing");
    assert!(
        out.status.success(),
        "shell-bearing {args:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_slice(&out.stdout).expect("one JSON object")
}

fn has(v: &Value, keys: &[&str]) {
    for k in keys {
        assert!(v.get(k).is_some(), "key {k} missing in {v}");
    }
}

#[test]
fn equilibrium_in_si_is_the_librarys() {
    let v = run(&["equilibrium", "--json"]);
    has(
        &v,
        &[
            "x",
            "y",
            "min_film",
            "min_film_shell",
            "shell_load_fraction",
            "force_residual",
            "contacts",
        ],
    );
    let p = Parameters::default();
    let eq = Equilibrium::solve(&p, OperatingPoint::of(&p)).unwrap();
    assert!((v["x"].as_f64().unwrap() - 1e-5 * eq.x()).abs() < 1e-15);
    assert!((v["y"].as_f64().unwrap() - 1e-5 * eq.y()).abs() < 1e-15);
    assert_eq!(v["min_film_shell"], 3);
    assert_eq!(v["contacts"].as_array().unwrap().len(), 8);
    // --load-newton 91.1925 N is l = 120; --speed 9500 rad/s is Λ = 19.
    let w = run(&[
        "equilibrium",
        "--json",
        "--load-newton",
        "91.1925",
        "--speed",
        "9500",
    ]);
    assert!((w["y"].as_f64().unwrap() - v["y"].as_f64().unwrap()).abs() < 1e-14);
}

#[test]
fn stability_threshold_coefficients_and_map_answer_with_their_keys() {
    let v = run(&["stability", "--json", "--load", "65"]);
    has(
        &v,
        &[
            "stable",
            "growth_rate",
            "frequency",
            "whirl_ratio",
            "eigenvalues",
        ],
    );
    assert_eq!(v["stable"], false);
    assert_eq!(v["eigenvalues"].as_array().unwrap().len(), 10);

    let v = run(&[
        "threshold",
        "--json",
        "--vary",
        "load",
        "--from",
        "60",
        "--to",
        "80",
    ]);
    has(&v, &["parameter", "threshold", "whirl_ratio"]);
    assert_eq!(v["parameter"], "load");
    let t = v["threshold"].as_f64().unwrap();
    assert!((60.0..80.0).contains(&t), "{t}");

    let ross = std::env::temp_dir().join(format!("shell_bearing_ross_{}.csv", std::process::id()));
    let v = run(&[
        "coefficients",
        "--json",
        "--frequencies",
        "50,150",
        "--ross",
        ross.to_str().unwrap(),
    ]);
    has(
        &v,
        &[
            "frequency_hz",
            "kxx",
            "kxy",
            "kyx",
            "kyy",
            "cxx",
            "cxy",
            "cyx",
            "cyy",
            "frame",
        ],
    );
    assert_eq!(v["kxx"].as_array().unwrap().len(), 2);
    let table = std::fs::read_to_string(&ross).unwrap();
    let header = table.lines().find(|l| !l.starts_with('#')).unwrap();
    assert_eq!(header, "frequency,kxx,kxy,kyx,kyy,cxx,cxy,cyx,cyy");
    // ROSS's frame is ours rotated by π (both turn from +x towards +y): K and C unchanged,
    // the cross-coupled terms included.
    let row: Vec<f64> = table
        .lines()
        .filter(|l| !l.starts_with('#'))
        .nth(1)
        .unwrap()
        .split(',')
        .map(|x| x.parse().unwrap())
        .collect();
    let kxx = v["kxx"][0].as_f64().unwrap();
    let kxy = v["kxy"][0].as_f64().unwrap();
    assert!((row[0] - 2.0 * std::f64::consts::PI * 50.0).abs() < 1e-9);
    assert!((row[1] - kxx).abs() <= 1e-9 * kxx.abs());
    assert!((row[2] - kxy).abs() <= 1e-9 * kxy.abs());
    let _ = std::fs::remove_file(&ross);

    let out = std::env::temp_dir().join(format!("shell_bearing_map_{}", std::process::id()));
    let v = run(&[
        "map",
        "--json",
        "--loads",
        "60:120:3",
        "--speeds",
        "8000:10000:2",
        "--out",
        out.to_str().unwrap(),
    ]);
    has(&v, &["grid", "points", "thresholds"]);
    let points = v["points"].as_array().unwrap();
    assert_eq!(points.len(), 6);
    for p in points {
        has(p, &["stable", "growth_rate", "min_film"]);
    }
    for file in ["map.json", "map.csv", "map.svg"] {
        assert!(out.join(file).exists(), "{file}");
    }
    let _ = std::fs::remove_dir_all(&out);
}

#[test]
fn bad_options_fail_with_a_message() {
    let out = Command::new(env!("CARGO_BIN_EXE_shell-bearing"))
        .args(["equilibrium", "--load", "100", "--load-newton", "50"])
        .output()
        .unwrap();
    assert!(!out.status.success());
    assert!(String::from_utf8_lossy(&out.stderr).contains("cannot be used with"));
    let out = Command::new(env!("CARGO_BIN_EXE_shell-bearing"))
        .args(["map", "--loads", "1:2"])
        .output()
        .unwrap();
    assert!(!out.status.success());
    assert!(String::from_utf8_lossy(&out.stderr).contains("FROM:TO:COUNT"));
}

#[test]
fn liftoff_is_the_librarys_and_reports_the_curve_and_the_touchdown() {
    let v = run(&[
        "liftoff",
        "--json",
        "--load-newton",
        "91.1925",
        "--points",
        "11",
        "--coast-down",
        "0.02",
    ]);
    has(
        &v,
        &[
            "liftoff_speed",
            "touchdown_speed",
            "speeds",
            "contact_force",
            "contact_share",
            "min_film",
            "friction_torque",
        ],
    );
    let p = Parameters::default();
    let options = shell_bearing::analysis::LiftoffOptions {
        points: 11,
        ..Default::default()
    };
    let found = shell_bearing::analysis::liftoff(&p, [0.0, 120.0], 19.0, &options).unwrap();
    let speed = v["liftoff_speed"].as_f64().unwrap();
    assert!((speed - found.speed).abs() <= 1e-9 * found.speed, "{speed}");
    // At rest the asperities carry the whole load; at the top speed nothing touches.
    let force = v["contact_force"].as_array().unwrap();
    assert_eq!(force.len(), 11);
    assert!((force[0].as_f64().unwrap() - 91.1925).abs() < 1e-6);
    assert_eq!(force[10].as_f64().unwrap(), 0.0);
    assert_eq!(v["speeds"][10].as_f64().unwrap(), 9500.0);
    // A 20 ms coast-down from twice the lift-off speed touches down below it.
    let touchdown = v["touchdown_speed"].as_f64().unwrap();
    assert!(touchdown > 0.0 && touchdown < speed, "{touchdown}");
}

/// Runs `shell-bearing` expecting it to fail; its message.
fn fails(args: &[&str]) -> String {
    let out = Command::new(env!("CARGO_BIN_EXE_shell-bearing"))
        .args(args)
        .output()
        .expect("run shell-bearing");
    assert!(!out.status.success(), "shell-bearing {args:?} succeeded");
    assert_eq!(out.status.code(), Some(1), "shell-bearing {args:?}");
    String::from_utf8_lossy(&out.stderr).into_owned()
}

fn text(args: &[&str]) -> String {
    let out = Command::new(env!("CARGO_BIN_EXE_shell-bearing"))
        .args(args)
        .output()
        .expect("run shell-bearing");
    assert!(out.status.success(), "shell-bearing {args:?}");
    String::from_utf8_lossy(&out.stdout).into_owned()
}

const REFERENCE: &str = concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/examples/designs/reference.toml"
);

#[test]
fn inputs_out_of_range_fail_naming_the_flag_its_value_and_range() {
    let grid = ["--loads", "60:70:2", "--speeds", "9000:9500:1", "--out"];
    let out = std::env::temp_dir().join(format!("shell_bearing_refused_{}", std::process::id()));
    let out = out.to_str().unwrap();
    let cases: &[(&[&str], &[&str])] = &[
        (
            &["equilibrium", "--speed", "-100"],
            &["--speed = -100 rad/s is not allowed", "[0, 5e5] rad/s"],
        ),
        (
            &["liftoff", "--coast-down", "-1"],
            &["--coast-down = -1 s is not allowed", "≥ 0 s"],
        ),
        (
            &["liftoff", "--points", "1"],
            &["--points = 1 is not allowed", "≥ 2"],
        ),
        (
            &["stability", "--lambda", "0"],
            &[
                "--lambda = 0 is not allowed",
                "(0, 1000]",
                "no film stability",
            ],
        ),
        (
            &["stability", "--speed", "0"],
            &["--speed = 0 rad/s", "(0, 5e5] rad/s"],
        ),
        (
            &["equilibrium", "--load", "-2e6"],
            &["--load = -2e6 is not allowed", "[-1e6, 1e6]"],
        ),
        (
            &[
                "map", "--load", "50", grid[0], grid[1], grid[2], grid[3], grid[4], out,
            ],
            &["--load = 50 is not used", "--loads"],
        ),
        (
            &[
                "map", "--speed", "9000", grid[0], grid[1], grid[2], grid[3], grid[4], out,
            ],
            &["--speed = 9000 rad/s is not used", "--speeds"],
        ),
        (
            &[
                "threshold",
                "--vary",
                "speed",
                "--from",
                "5000",
                "--to",
                "9000",
                "--newtons",
            ],
            &["--newtons applies to a varied load", "rad/s"],
        ),
        (
            &[
                "threshold",
                "--vary",
                "load",
                "--from",
                "100",
                "--to",
                "120",
            ],
            &[
                "--from = 100 and --to = 120 do not bracket",
                "decays at 100",
            ],
        ),
        (
            &["coefficients", "--speeds", "-5"],
            &["--speeds = -5 rad/s is not allowed", "[0, 5e5] rad/s"],
        ),
        (
            &["equilibrium", "--design", REFERENCE, "--load", "120"],
            &[
                "--load = 120 cannot be used with a design file",
                "--load-newton",
            ],
        ),
        (
            &["equilibrium", "--design", REFERENCE, "--lambda", "19"],
            &["--lambda = 19 cannot be used with a design file", "--speed"],
        ),
    ];
    for (args, pieces) in cases {
        let message = fails(args);
        for piece in *pieces {
            assert!(
                message.contains(piece),
                "{args:?}: `{piece}` not in {message}"
            );
        }
    }
    // An unwritable ROSS table names its path.
    let file = std::env::temp_dir().join(format!("shell_bearing_file_{}", std::process::id()));
    std::fs::write(&file, "not a folder").unwrap();
    let ross = file.join("ross.csv");
    let message = fails(&["coefficients", "--ross", ross.to_str().unwrap()]);
    assert!(message.contains(ross.to_str().unwrap()), "{message}");
    let _ = std::fs::remove_file(&file);
}

#[test]
fn a_negative_load_is_answered_and_printed_with_its_sign() {
    let v = run(&["equilibrium", "--json", "--load", "-65"]);
    assert_eq!(v["load"][1].as_f64().unwrap(), -65.0);
    assert!(v["load_newton"].as_f64().unwrap() < 0.0);
    assert!(v["y"].as_f64().unwrap() < 0.0);
    let summary = text(&["equilibrium", "--load-newton", "-50"]);
    assert!(
        summary.contains("(-50.000000 N, towards θ = π"),
        "{summary}"
    );
}

#[test]
fn the_threshold_in_newtons_prints_its_bracket_in_newtons_and_the_side_its_signs_say() {
    let args = [
        "threshold",
        "--vary",
        "load",
        "--from",
        "40",
        "--to",
        "80",
        "--newtons",
    ];
    let v = run(&[&args[..], &["--json"]].concat());
    let t = v["threshold"].as_f64().unwrap();
    let bracket: Vec<f64> = v["bracket"]
        .as_array()
        .unwrap()
        .iter()
        .map(|b| b.as_f64().unwrap())
        .collect();
    assert!(40.0 < bracket[0] && bracket[0] < t && t < bracket[1] && bracket[1] < 80.0);
    assert_eq!(v["units"]["bracket"], v["units"]["threshold"]);
    assert_eq!(v["converged"], true);
    assert_eq!(v["stable_above"], true);
    let summary = text(&args);
    assert!(
        summary.contains(" N (below it the bearing is unstable, above it stable)"),
        "{summary}"
    );
    assert!(
        summary.contains(&format!("[{:.6}, {:.6}] N", bracket[0], bracket[1])),
        "{summary}"
    );
}

#[test]
fn the_start_is_json_and_the_film_alarm_is_five_micrometres_whatever_the_scales() {
    let v = run(&["equilibrium", "--json"]);
    assert_eq!(
        v["start"],
        serde_json::json!({"method": "load_continuation", "steps": 3})
    );
    // The reference design with twice the clearance scale: the same film, the same alarm
    // limit, the same default load in newtons.
    let text = std::fs::read_to_string(REFERENCE)
        .unwrap()
        .replace("clearance_scale = 1e-5", "clearance_scale = 2e-5")
        .lines()
        .filter(|l| !l.starts_with("load_") && !l.starts_with("speed ="))
        .collect::<Vec<_>>()
        .join("\n");
    let path = std::env::temp_dir().join(format!("shell_bearing_c20_{}.toml", std::process::id()));
    std::fs::write(&path, text).unwrap();
    let w = run(&["equilibrium", "--json", "--design", path.to_str().unwrap()]);
    let _ = std::fs::remove_file(&path);
    for key in ["min_film", "y", "load_newton", "speed", "min_film_limit"] {
        let (a, b) = (v[key].as_f64().unwrap(), w[key].as_f64().unwrap());
        assert!((a - b).abs() <= 1e-9 * a.abs(), "{key}: {a} against {b}");
    }
    assert_eq!(w["min_film_limit"].as_f64().unwrap(), 5e-6);
    assert_eq!(w["film_alarm"], false);
}

#[test]
fn the_finite_film_is_chosen_on_every_subcommand_and_named_in_the_json() {
    // --film finite --axial-cells 6: the library's finite film (film_model = 1) at the same
    // point, and the JSON says which film with its cells and the bearing's L/D.
    let v = run(&[
        "equilibrium",
        "--film",
        "finite",
        "--axial-cells",
        "6",
        "--json",
    ]);
    assert_eq!(v["film_model"], "finite");
    assert_eq!(v["axial_cells"], 6);
    assert_eq!(v["length_ratio"], 0.75);
    let p = Parameters {
        film_model: FilmModel::Finite,
        axial_cells: 6,
        ..Parameters::default()
    };
    let eq = Equilibrium::solve(&p, OperatingPoint::of(&p)).unwrap();
    assert!((v["y"].as_f64().unwrap() - 1e-5 * eq.y()).abs() < 1e-15);
    let long = run(&["equilibrium", "--json"]);
    assert_eq!(long["film_model"], "long");
    assert!(v["y"].as_f64().unwrap() > long["y"].as_f64().unwrap());
    for args in [
        &[
            "stability",
            "--film",
            "finite",
            "--axial-cells",
            "4",
            "--json",
        ][..],
        &[
            "coefficients",
            "--film",
            "finite",
            "--axial-cells",
            "4",
            "--json",
        ],
        &[
            "liftoff",
            "--film",
            "finite",
            "--axial-cells",
            "4",
            "--points",
            "5",
            "--coast-down",
            "0",
            "--json",
        ],
    ] {
        let v = run(args);
        assert_eq!(v["film_model"], "finite", "{args:?}");
        assert_eq!(v["axial_cells"], 4, "{args:?}");
    }
    // The tilt table: 4 × 4, the moments' own stiffness positive.
    let v = run(&[
        "coefficients",
        "--film",
        "finite",
        "--axial-cells",
        "6",
        "--frequencies",
        "50",
        "--tilt",
        "--json",
    ]);
    let k = &v["tilt"]["stiffness"][0];
    assert_eq!(k.as_array().unwrap().len(), 4);
    assert!(
        k[2][2].as_f64().unwrap() > 0.0 && k[3][3].as_f64().unwrap() > 0.0,
        "{k}"
    );
    // The force block is the 2 × 2 K.
    assert_eq!(k[0][0], v["kxx"][0]);
    let message = fails(&["coefficients", "--frequencies", "50", "--tilt"]);
    assert!(
        message.contains("--tilt") && message.contains("--film"),
        "{message}"
    );
    let message = fails(&["equilibrium", "--film", "finite", "--axial-cells", "200"]);
    assert!(
        message.contains("--axial-cells = 200") && message.contains("from 2 to 128"),
        "{message}"
    );
    // Axial cells on the long film would be unused: refused, not ignored.
    let message = fails(&["equilibrium", "--axial-cells", "8"]);
    assert!(
        message.contains("--axial-cells = 8 is not used by the long film")
            && message.contains("--film finite"),
        "{message}"
    );
}
