//! Builds `target/fmu/WheelRail.fmu`.
//!
//! ```text
//! cargo run --release -p fmu-build                                  # build the FMU
//! cargo run --release -p fmu-build -- --write-model-description     # regenerate modelDescription/
//! cargo run --release -p fmu-build -- --check-model-description     # exit 1 if it is stale
//! ```
//!
//! Building the FMU: (1) `cargo build --release -p wheelrail -p fmu-build --lib` (its JSON
//! messages name the cdylib); (2) modelDescription.xml and documentation/index.html from the variables table
//! (through the wheelrail library itself, so they cannot drift from the binary); (3) the
//! library's debug information stripped (`objcopy --strip-debug`); (4) a zip
//! with deflate, `/` separators, entries in a fixed order and a fixed timestamp
//! (1980-01-01 00:00), so two builds of the same source give the same bytes.

use std::io::{BufRead, BufReader, Write};
use std::path::{Path, PathBuf};
use std::process::{Command, ExitCode, Stdio};

use zip::write::SimpleFileOptions;
use zip::{CompressionMethod, DateTime, ZipWriter};

const COMMITTED: &str = "modelDescription/modelDescription.xml";

fn workspace_root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).parent().expect("fmu-build sits in the workspace").to_path_buf()
}

fn target_dir() -> PathBuf {
    std::env::var_os("CARGO_TARGET_DIR").map(PathBuf::from).unwrap_or_else(|| workspace_root().join("target"))
}

/// Builds the cdylib in release and returns its path.
fn build_library() -> Result<PathBuf, String> {
    let cargo = std::env::var_os("CARGO").unwrap_or_else(|| "cargo".into());
    let mut child = Command::new(cargo)
        .current_dir(workspace_root())
        // `-p fmu-build` too, so that cargo unifies dependency features exactly as for the
        // `cargo run -p fmu-build` that runs us: otherwise the two builds disagree on a shared
        // dependency's features and rebuild wheelrail, alternately, on every run.
        .args(["build", "--release", "-p", "wheelrail", "-p", "fmu-build", "--lib", "--message-format=json-render-diagnostics"])
        .stdout(Stdio::piped())
        .spawn()
        .map_err(|e| format!("cannot run cargo: {e}"))?;
    let mut cdylib = None;
    for line in BufReader::new(child.stdout.take().expect("piped")).lines() {
        let line = line.map_err(|e| e.to_string())?;
        let Ok(message) = serde_json::from_str::<serde_json::Value>(&line) else { continue };
        if message["reason"] != "compiler-artifact" || message["target"]["name"] != "wheelrail" {
            continue;
        }
        let kinds = message["target"]["kind"].as_array().cloned().unwrap_or_default();
        if !kinds.iter().any(|k| k == "cdylib") {
            continue;
        }
        for file in message["filenames"].as_array().cloned().unwrap_or_default() {
            if let Some(file) = file.as_str() {
                if file.ends_with(".so") {
                    cdylib = Some(PathBuf::from(file));
                }
            }
        }
    }
    let status = child.wait().map_err(|e| e.to_string())?;
    if !status.success() {
        return Err(format!("cargo build failed ({status})"));
    }
    cdylib.ok_or_else(|| "cargo build did not report the wheelrail cdylib (.so)".into())
}

/// The library without its debug information (`objcopy --strip-debug`, deterministic), which
/// would otherwise make up most of the FMU and carry this machine's paths. Without objcopy the
/// library is packaged as built, with a warning.
fn stripped(library: &Path, out_dir: &Path) -> Result<Vec<u8>, String> {
    let copy = out_dir.join("WheelRail.so");
    let status = Command::new("objcopy").arg("--strip-debug").arg(library).arg(&copy).status();
    match status {
        Ok(s) if s.success() => std::fs::read(&copy).map_err(|e| format!("{}: {e}", copy.display())),
        _ => {
            eprintln!("warning: objcopy (binutils) not available; packaging the library with its debug information");
            std::fs::read(library).map_err(|e| format!("{}: {e}", library.display()))
        }
    }
}

fn write_fmu(path: &Path, library: &[u8]) -> Result<(), String> {
    let file = std::fs::File::create(path).map_err(|e| format!("{}: {e}", path.display()))?;
    let mut zip = ZipWriter::new(file);
    let options = SimpleFileOptions::default()
        .compression_method(CompressionMethod::Deflated)
        .last_modified_time(DateTime::default())
        .unix_permissions(0o644);
    let entries: [(&str, Vec<u8>, u32); 3] = [
        ("modelDescription.xml", wheelrail::fmi::model_description_xml().into_bytes(), 0o644),
        ("binaries/linux64/WheelRail.so", library.to_vec(), 0o755),
        ("documentation/index.html", wheelrail::fmi::model_description::documentation_html().into_bytes(), 0o644),
    ];
    for (name, bytes, mode) in entries {
        zip.start_file(name, options.unix_permissions(mode)).map_err(|e| e.to_string())?;
        zip.write_all(&bytes).map_err(|e| e.to_string())?;
    }
    zip.finish().map_err(|e| e.to_string())?;
    Ok(())
}

fn committed_is_current() -> Result<bool, String> {
    let path = workspace_root().join(COMMITTED);
    let committed = std::fs::read_to_string(&path).map_err(|e| format!("{}: {e}", path.display()))?;
    Ok(committed == wheelrail::fmi::model_description_xml())
}

fn run() -> Result<(), String> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    match args.first().map(String::as_str) {
        Some("--write-model-description") => {
            let path = workspace_root().join(COMMITTED);
            std::fs::create_dir_all(path.parent().expect("has a parent")).map_err(|e| e.to_string())?;
            std::fs::write(&path, wheelrail::fmi::model_description_xml()).map_err(|e| e.to_string())?;
            println!("wrote {} (GUID {})", path.display(), wheelrail::fmi::guid());
            Ok(())
        }
        Some("--check-model-description") => {
            if committed_is_current()? {
                println!("{COMMITTED} is up to date");
                Ok(())
            } else {
                Err(format!("{COMMITTED} differs from the variables table; run `cargo run -p fmu-build -- --write-model-description`"))
            }
        }
        None => {
            let library = build_library()?;
            let out_dir = target_dir().join("fmu");
            std::fs::create_dir_all(&out_dir).map_err(|e| e.to_string())?;
            let bytes = stripped(&library, &out_dir)?;
            let fmu = out_dir.join("WheelRail.fmu");
            write_fmu(&fmu, &bytes)?;
            println!("wrote {} (GUID {}, library {})", fmu.display(), wheelrail::fmi::guid(), library.display());
            match committed_is_current() {
                Ok(true) => {}
                Ok(false) => {
                    eprintln!("warning: {COMMITTED} is stale; run `cargo run -p fmu-build -- --write-model-description` and commit it")
                }
                Err(e) => eprintln!("warning: {e}"),
            }
            Ok(())
        }
        Some(other) => Err(format!("unknown argument {other}; usage: fmu-build [--write-model-description | --check-model-description]")),
    }
}

fn main() -> ExitCode {
    match run() {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("fmu-build: {e}");
            ExitCode::FAILURE
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::io::Read;

    #[test]
    fn the_fmu_is_deterministic_and_laid_out_as_fmi_requires() {
        let dir = std::env::temp_dir().join(format!("fmu-build-test-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let (a, b) = (dir.join("a.fmu"), dir.join("b.fmu"));
        let library = b"\x7fELF not really a library".to_vec();
        write_fmu(&a, &library).unwrap();
        write_fmu(&b, &library).unwrap();
        let bytes = std::fs::read(&a).unwrap();
        assert_eq!(bytes, std::fs::read(&b).unwrap(), "two builds of the same table are identical");

        let mut zip = zip::ZipArchive::new(std::io::Cursor::new(bytes)).unwrap();
        let names: Vec<String> = zip.file_names().map(str::to_owned).collect();
        assert_eq!(names.len(), 3);
        for name in ["modelDescription.xml", "binaries/linux64/WheelRail.so", "documentation/index.html"] {
            assert!(names.iter().any(|n| n == name), "{name} in {names:?}");
        }
        let mut xml = String::new();
        let mut entry = zip.by_name("modelDescription.xml").unwrap();
        assert_eq!(entry.compression(), CompressionMethod::Deflated);
        entry.read_to_string(&mut xml).unwrap();
        assert_eq!(xml, wheelrail::fmi::model_description_xml());
        drop(entry);
        let mut so = Vec::new();
        zip.by_name("binaries/linux64/WheelRail.so").unwrap().read_to_end(&mut so).unwrap();
        assert_eq!(so, library);
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
