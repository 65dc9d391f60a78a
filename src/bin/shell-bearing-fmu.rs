//! `shell-bearing-fmu`: writes the unpacked ShellBearing FMU (modelDescription.xml,
//! resources/shell_bearing.cfg, binaries/linux64/ShellBearing.so) into a directory.
//! `fmu/bundle.sh` runs it and zips the directory into ShellBearing.fmu.
//!
//! ```text
//! shell-bearing-fmu --dir DIR [--shells N] [--stations K] [--library PATH]
//! shell-bearing-fmu --model-description [--shells N] [--stations K]   (XML to stdout)
//! ```

use std::path::PathBuf;
use std::process::ExitCode;

use shell_bearing::fmi2::bundle::{BundleSize, write_unpacked};
use shell_bearing::fmi2::model_description::to_xml;
use shell_bearing::fmi2::variables::VariableTable;

const USAGE: &str = "usage: shell-bearing-fmu --dir DIR [--shells N] [--stations K] [--library PATH]\n\
                     \x20      shell-bearing-fmu --model-description [--shells N] [--stations K]";

fn run() -> Result<(), String> {
    let mut size = BundleSize::default();
    let (mut dir, mut library, mut print_xml) = (None, None, false);
    let mut args = std::env::args().skip(1);
    while let Some(arg) = args.next() {
        let mut value = |name: &str| args.next().ok_or(format!("{name} needs a value\n{USAGE}"));
        let count = |name: &str, text: String| {
            text.parse::<usize>()
                .map_err(|_| format!("{name} {text}: not a count"))
        };
        match arg.as_str() {
            "--shells" => size.shells = count("--shells", value("--shells")?)?,
            "--stations" => size.stations = count("--stations", value("--stations")?)?,
            "--dir" => dir = Some(PathBuf::from(value("--dir")?)),
            "--library" => library = Some(PathBuf::from(value("--library")?)),
            "--model-description" => print_xml = true,
            "-h" | "--help" => {
                println!("{USAGE}");
                return Ok(());
            }
            other => return Err(format!("unknown argument {other}\n{USAGE}")),
        }
    }
    VariableTable::check_size(size.shells, size.stations)?;
    if print_xml {
        print!(
            "{}",
            to_xml(&VariableTable::new(size.shells, size.stations))
        );
        return Ok(());
    }
    let dir = dir.ok_or(format!("--dir is required\n{USAGE}"))?;
    write_unpacked(&dir, size, library.as_deref())
        .map_err(|e| format!("cannot write the FMU into {}: {e}", dir.display()))
}

fn main() -> ExitCode {
    match run() {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("shell-bearing-fmu: {e}");
            ExitCode::FAILURE
        }
    }
}
