//! include/shell_bearing.h is what cbindgen makes of the exported functions, byte for byte.
//!
//! The header is committed so that C and C++ users need no Rust tooling; this test
//! regenerates it with the cbindgen library and fails on any difference (a drift between the
//! Rust signatures and the published header). To regenerate after changing an entry point:
//!
//! ```sh
//! SHELL_BEARING_BLESS=1 cargo test --release --test header
//! ```

use std::path::Path;

fn generate() -> String {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let config =
        cbindgen::Config::from_file(root.join("cbindgen.toml")).expect("cbindgen.toml parses");
    let bindings = cbindgen::generate_with_config(root, config).expect("cbindgen generates");
    let mut bytes = Vec::new();
    bindings.write(&mut bytes);
    String::from_utf8(bytes).expect("the header is UTF-8")
}

#[test]
fn committed_header_matches_cbindgen() {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("include/shell_bearing.h");
    let fresh = generate();
    if std::env::var_os("SHELL_BEARING_BLESS").is_some() {
        std::fs::write(&path, &fresh).expect("write include/shell_bearing.h");
        return;
    }
    let committed = std::fs::read_to_string(&path).unwrap_or_default();
    if committed != fresh {
        let line = committed
            .lines()
            .zip(fresh.lines())
            .position(|(a, b)| a != b)
            .map_or(committed.lines().count().min(fresh.lines().count()), |l| l);
        panic!(
            "include/shell_bearing.h differs from what cbindgen generates (first at line {}):\n\
             committed: {:?}\ngenerated: {:?}\n\
             Regenerate with: SHELL_BEARING_BLESS=1 cargo test --release --test header",
            line + 1,
            committed.lines().nth(line),
            fresh.lines().nth(line)
        );
    }
}

#[test]
fn header_declares_all_34_functions() {
    let header = generate();
    let names = [
        "fmi2GetTypesPlatform",
        "fmi2GetVersion",
        "fmi2SetDebugLogging",
        "fmi2Instantiate",
        "fmi2FreeInstance",
        "fmi2SetupExperiment",
        "fmi2EnterInitializationMode",
        "fmi2ExitInitializationMode",
        "fmi2Terminate",
        "fmi2Reset",
        "fmi2GetReal",
        "fmi2GetInteger",
        "fmi2GetBoolean",
        "fmi2GetString",
        "fmi2SetReal",
        "fmi2SetInteger",
        "fmi2SetBoolean",
        "fmi2SetString",
        "fmi2GetFMUstate",
        "fmi2SetFMUstate",
        "fmi2FreeFMUstate",
        "fmi2SerializedFMUstateSize",
        "fmi2SerializeFMUstate",
        "fmi2DeSerializeFMUstate",
        "fmi2GetDirectionalDerivative",
        "fmi2SetRealInputDerivatives",
        "fmi2GetRealOutputDerivatives",
        "fmi2DoStep",
        "fmi2CancelStep",
        "fmi2GetStatus",
        "fmi2GetRealStatus",
        "fmi2GetIntegerStatus",
        "fmi2GetBooleanStatus",
        "fmi2GetStringStatus",
    ];
    assert_eq!(names.len(), 34);
    for name in names {
        let declared =
            header.contains(&format!(" {name}(")) || header.contains(&format!("*{name}("));
        assert!(declared, "{name} is not declared");
    }
    // Nothing but the 34 functions is declared: every top-level declaration `type name(...);`
    // names one of them.
    let mut declared: Vec<&str> = header
        .lines()
        .filter(|l| {
            l.ends_with(");")
                && !l.starts_with(|c: char| c.is_whitespace() || c == '#' || c == '/')
                && !l.starts_with("typedef")
        })
        .filter_map(|l| l.split('(').next()?.rsplit([' ', '*']).next())
        .collect();
    declared.sort_unstable();
    let mut expected = names.to_vec();
    expected.sort_unstable();
    assert_eq!(declared, expected);
}
