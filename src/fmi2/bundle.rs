//! The bundle: how N and K reach the binary, and the unpacked layout of ShellBearing.fmu.
//!
//! FMI 2.0 has no structural parameters, so the number of shells N and of film stations K are
//! chosen when the FMU is bundled (`fmu/bundle.sh --shells N --stations K`). The bundler writes
//! them to `resources/shell_bearing.cfg`; fmi2Instantiate reads that file through
//! `fmuResourceLocation` (FMI 2.0.4 §2.1.5: a `file:` URI of the unzipped `resources/`). With
//! no resource location, or none holding the file, the defaults 4 and 21 apply (a library
//! linked straight from C). Whatever N and K are, the GUID computed from them must equal the
//! one the host passes, so a binary never runs against the wrong modelDescription.xml.

use std::fs;
use std::io;
use std::path::{Path, PathBuf};

use super::model_description::{MODEL_IDENTIFIER, to_xml};
use super::variables::{DEFAULT_SHELLS, DEFAULT_STATIONS, VariableTable};

/// The file in `resources/` that carries N and K.
pub const CONFIG_FILE: &str = "shell_bearing.cfg";

/// N and K of one bundle.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct BundleSize {
    /// N, shells.
    pub shells: usize,
    /// K, film stations a shell.
    pub stations: usize,
}

impl Default for BundleSize {
    /// 4 shells, 21 stations (INTERFACE.md).
    fn default() -> Self {
        BundleSize {
            shells: DEFAULT_SHELLS,
            stations: DEFAULT_STATIONS,
        }
    }
}

impl BundleSize {
    /// The text of `resources/shell_bearing.cfg`.
    pub fn to_config(&self) -> String {
        format!(
            "# ShellBearing bundle: the binary reads N and K from here at fmi2Instantiate.\n\
             shells = {}\nstations = {}\n",
            self.shells, self.stations
        )
    }

    /// Parses `resources/shell_bearing.cfg`: `key = value` lines, `#` comments, keys `shells`
    /// and `stations` (both required), sizes checked by [`VariableTable::check_size`].
    pub fn from_config(text: &str) -> Result<BundleSize, String> {
        let (mut shells, mut stations) = (None, None);
        for (number, line) in text.lines().enumerate() {
            let line = line.trim();
            if line.is_empty() || line.starts_with('#') {
                continue;
            }
            let Some((key, value)) = line.split_once('=') else {
                return Err(format!(
                    "line {}: expected `key = value`, found `{line}`",
                    number + 1
                ));
            };
            let value: usize = value
                .trim()
                .parse()
                .map_err(|_| format!("line {}: `{}` is not a count", number + 1, value.trim()))?;
            match key.trim() {
                "shells" => shells = Some(value),
                "stations" => stations = Some(value),
                other => return Err(format!("line {}: unknown key `{other}`", number + 1)),
            }
        }
        let size = BundleSize {
            shells: shells.ok_or("`shells` missing")?,
            stations: stations.ok_or("`stations` missing")?,
        };
        VariableTable::check_size(size.shells, size.stations)?;
        Ok(size)
    }

    /// N and K for an instance whose host passed `resource_location` (None: no location).
    /// `Ok(None)` means no configuration was found and the defaults apply.
    pub fn from_resource_location(
        resource_location: Option<&str>,
    ) -> Result<Option<BundleSize>, String> {
        let Some(location) = resource_location.filter(|l| !l.is_empty()) else {
            return Ok(None);
        };
        let dir = path_of_file_uri(location)?;
        let file = dir.join(CONFIG_FILE);
        match fs::read_to_string(&file) {
            Ok(text) => BundleSize::from_config(&text)
                .map(Some)
                .map_err(|e| format!("{}: {e}", file.display())),
            Err(e) if e.kind() == io::ErrorKind::NotFound => Ok(None),
            Err(e) => Err(format!("cannot read {}: {e}", file.display())),
        }
    }
}

/// The path of a `file:` URI (`file:///p`, `file://localhost/p`, `file:/p`), percent-decoded.
/// A plain absolute path is accepted too, as some hosts pass one.
pub fn path_of_file_uri(uri: &str) -> Result<PathBuf, String> {
    let rest = if let Some(rest) = uri.strip_prefix("file://") {
        // The authority runs to the next '/': empty or `localhost` (any case, RFC 8089).
        let (host, path) = rest.split_at(rest.find('/').unwrap_or(rest.len()));
        if !(host.is_empty() || host.eq_ignore_ascii_case("localhost")) || path.is_empty() {
            return Err(format!(
                "resource location `{uri}` names a remote host or no path; only local file: \
                 URIs with an absolute path are read"
            ));
        }
        path
    } else if let Some(rest) = uri.strip_prefix("file:") {
        rest
    } else if uri.starts_with('/') {
        uri
    } else {
        return Err(format!(
            "resource location `{uri}` is not a file: URI (FMI 2.0.4 §2.1.5)"
        ));
    };
    let bytes = rest.as_bytes();
    let mut out = Vec::with_capacity(bytes.len());
    let mut i = 0;
    while i < bytes.len() {
        if bytes[i] == b'%' {
            let hex = bytes
                .get(i + 1..i + 3)
                .and_then(|h| std::str::from_utf8(h).ok())
                .and_then(|h| u8::from_str_radix(h, 16).ok())
                .ok_or_else(|| format!("resource location `{uri}` has a bad %-escape"))?;
            out.push(hex);
            i += 3;
        } else {
            out.push(bytes[i]);
            i += 1;
        }
    }
    let text = String::from_utf8(out)
        .map_err(|_| format!("resource location `{uri}` is not UTF-8 once decoded"))?;
    Ok(PathBuf::from(text))
}

/// A `file:` URI for a local absolute path, percent-encoding what a URI path may not hold.
pub fn file_uri_of_path(path: &Path) -> String {
    let mut uri = String::from("file://");
    for b in path.to_string_lossy().bytes() {
        if b.is_ascii_alphanumeric() || b"/-_.~".contains(&b) {
            uri.push(b as char);
        } else {
            uri.push_str(&format!("%{b:02X}"));
        }
    }
    uri
}

/// Writes the unpacked FMU into `dir`: `modelDescription.xml`, `resources/shell_bearing.cfg`,
/// and, if `library` is given, `binaries/linux64/ShellBearing.so` copied from it. Zipping
/// `dir` gives ShellBearing.fmu (fmu/bundle.sh).
pub fn write_unpacked(dir: &Path, size: BundleSize, library: Option<&Path>) -> io::Result<()> {
    VariableTable::check_size(size.shells, size.stations)
        .map_err(|e| io::Error::new(io::ErrorKind::InvalidInput, e))?;
    let table = VariableTable::new(size.shells, size.stations);
    fs::create_dir_all(dir.join("resources"))?;
    fs::write(dir.join("modelDescription.xml"), to_xml(&table))?;
    fs::write(dir.join("resources").join(CONFIG_FILE), size.to_config())?;
    if let Some(library) = library {
        let binaries = dir.join("binaries").join("linux64");
        fs::create_dir_all(&binaries)?;
        fs::copy(library, binaries.join(format!("{MODEL_IDENTIFIER}.so")))?;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn config_round_trips_and_rejects_nonsense() {
        let size = BundleSize {
            shells: 3,
            stations: 11,
        };
        assert_eq!(BundleSize::from_config(&size.to_config()), Ok(size));
        assert!(
            BundleSize::from_config("shells = 4\n")
                .unwrap_err()
                .contains("stations")
        );
        assert!(BundleSize::from_config("shells = x\nstations = 3").is_err());
        assert!(
            BundleSize::from_config("shells = 2\nstations = 3")
                .unwrap_err()
                .contains("3 to 64")
        );
        assert!(
            BundleSize::from_config("colour = 4")
                .unwrap_err()
                .contains("unknown key")
        );
    }

    #[test]
    fn file_uris_decode() {
        for uri in [
            "file:///tmp/a%20b/res",
            "file://localhost/tmp/a%20b/res",
            "file:/tmp/a%20b/res",
        ] {
            assert_eq!(
                path_of_file_uri(uri),
                Ok(PathBuf::from("/tmp/a b/res")),
                "{uri}"
            );
        }
        assert!(path_of_file_uri("http://x/y").is_err());
        assert!(path_of_file_uri("file://server/share").is_err());
        // `localhost` is the whole authority, in any case; a host that merely starts with it
        // is another host.
        assert_eq!(
            path_of_file_uri("file://LOCALHOST/tmp/r"),
            Ok(PathBuf::from("/tmp/r"))
        );
        assert!(path_of_file_uri("file://localhost.example.org/tmp/r").is_err());
        assert!(path_of_file_uri("file://localhostfoo/r").is_err());
        assert!(path_of_file_uri("file://localhost").is_err());
        assert!(path_of_file_uri("file:///bad%zz").is_err());
        let p = Path::new("/tmp/odd dir/100%/r");
        assert_eq!(path_of_file_uri(&file_uri_of_path(p)), Ok(p.to_path_buf()));
    }
}
