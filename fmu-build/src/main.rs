//! Builds the FMUs of the registry (`wheelrail::fmus`): `target/fmu/WheelRail.fmu` and every
//! other FMU of `wheelrail::fmus::FMUS`, all from the one shared library.
//!
//! ```text
//! cargo run --release -p fmu-build                                  # build every FMU of FMUS
//! cargo run --release -p fmu-build -- --wheels N                    # build WheelRail<N>.fmu (2…8 wheels)
//! cargo run --release -p fmu-build -- --write-model-description     # regenerate modelDescription/
//! cargo run --release -p fmu-build -- --check-model-description     # exit 1 if a copy is stale
//! ```
//!
//! Building: (1) `cargo build --release -p wheelrail -p fmu-build --lib` (its JSON messages name
//! the cdylib); (2) the library's debug information stripped once (`objcopy --strip-debug`);
//! (3) for each FMU, its modelDescription.xml and documentation/index.html from its own table
//! (through the wheelrail library itself, so they cannot drift from the binary) and the same
//! stripped library as `binaries/linux64/<modelIdentifier>.so` (fmi2Instantiate picks the FMU
//! by the GUID its host passes); (4) a zip with deflate, `/` separators, entries in a fixed
//! order and a fixed timestamp (1980-01-01 00:00), so two builds of the same source give the
//! same bytes.
//!
//! The committed copies of the model descriptions are `modelDescription/modelDescription.xml`
//! (WheelRail) and `modelDescription/<modelIdentifier>.xml` for every other FMU of `FMUS`
//! ([`wheelrail::fmus::committed_model_description`]).

use std::io::{BufRead, BufReader, Write};
use std::path::{Path, PathBuf};
use std::process::{Command, ExitCode, Stdio};

use wheelrail::fmi::AnyFmu;
use wheelrail::fmus::{self, committed_model_description};
use zip::write::SimpleFileOptions;
use zip::{CompressionMethod, DateTime, ZipWriter};

const USAGE: &str = "usage: fmu-build [--wheels N | --write-model-description | --check-model-description]";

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
/// would otherwise make up most of each FMU and carry this machine's paths. Without objcopy the
/// library is packaged as built, with a warning.
fn stripped(library: &Path, out_dir: &Path) -> Result<Vec<u8>, String> {
    let copy = out_dir.join("libwheelrail.stripped.so");
    let status = Command::new("objcopy").arg("--strip-debug").arg(library).arg(&copy).status();
    match status {
        Ok(s) if s.success() => std::fs::read(&copy).map_err(|e| format!("{}: {e}", copy.display())),
        _ => {
            eprintln!("warning: objcopy (binutils) not available; packaging the library with its debug information");
            std::fs::read(library).map_err(|e| format!("{}: {e}", library.display()))
        }
    }
}

/// The archive's entries for `fmu`, in their fixed order: (name, bytes, unix mode).
fn entries(fmu: &dyn AnyFmu, library: &[u8]) -> [(String, Vec<u8>, u32); 3] {
    let id = fmu.identity().model_identifier;
    [
        ("modelDescription.xml".into(), fmu.model_description_xml().into_bytes(), 0o644),
        (format!("binaries/linux64/{id}.so"), library.to_vec(), 0o755),
        ("documentation/index.html".into(), fmu.documentation_html().into_bytes(), 0o644),
    ]
}

fn write_fmu(path: &Path, fmu: &dyn AnyFmu, library: &[u8]) -> Result<(), String> {
    let file = std::fs::File::create(path).map_err(|e| format!("{}: {e}", path.display()))?;
    let mut zip = ZipWriter::new(file);
    let options = SimpleFileOptions::default()
        .compression_method(CompressionMethod::Deflated)
        .last_modified_time(DateTime::default())
        .unix_permissions(0o644);
    for (name, bytes, mode) in entries(fmu, library) {
        zip.start_file(name, options.unix_permissions(mode)).map_err(|e| e.to_string())?;
        zip.write_all(&bytes).map_err(|e| e.to_string())?;
    }
    zip.finish().map_err(|e| e.to_string())?;
    Ok(())
}

/// Whether the committed copy of `fmu`'s model description is what its table generates.
fn committed_is_current(fmu: &dyn AnyFmu) -> Result<bool, String> {
    let path = workspace_root().join(committed_model_description(fmu.identity().model_identifier));
    let committed = std::fs::read_to_string(&path).map_err(|e| format!("{}: {e}", path.display()))?;
    Ok(committed == fmu.model_description_xml())
}

/// Builds the library once and packs it into each of `fmus`.
fn build(fmus: &[&dyn AnyFmu]) -> Result<(), String> {
    let library = build_library()?;
    let out_dir = target_dir().join("fmu");
    std::fs::create_dir_all(&out_dir).map_err(|e| e.to_string())?;
    let bytes = stripped(&library, &out_dir)?;
    for fmu in fmus {
        let id = fmu.identity().model_identifier;
        let path = out_dir.join(format!("{id}.fmu"));
        write_fmu(&path, *fmu, &bytes)?;
        println!("wrote {} (GUID {}, library {})", path.display(), fmu.guid(), library.display());
        if !fmus::FMUS.iter().any(|f| f.identity().model_identifier == id) {
            continue; // a variant built on request has no committed copy
        }
        match committed_is_current(*fmu) {
            Ok(true) => {}
            Ok(false) => eprintln!(
                "warning: {} is stale; run `cargo run -p fmu-build -- --write-model-description` and commit it",
                committed_model_description(id)
            ),
            Err(e) => eprintln!("warning: {e}"),
        }
    }
    Ok(())
}

/// The N-wheel FMU, `WheelRail<N>` (N = 2…8).
fn wheels(text: Option<&String>) -> Result<&'static dyn AnyFmu, String> {
    let n: usize = text
        .and_then(|t| t.parse().ok())
        .filter(|n| (2..=8).contains(n))
        .ok_or_else(|| format!("--wheels needs a number of wheels from 2 to 8 (one wheel is WheelRail.fmu, the default build); {USAGE}"))?;
    let id = format!("WheelRail{n}");
    fmus::by_model_identifier(&id).ok_or_else(|| {
        let served: Vec<&str> = fmus::all().map(|f| f.identity().model_identifier).collect();
        format!("{id} is not served by this library (src/fmus/mod.rs registers {})", served.join(", "))
    })
}

fn run() -> Result<(), String> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    match args.first().map(String::as_str) {
        Some("--write-model-description") => {
            for fmu in fmus::FMUS {
                let path = workspace_root().join(committed_model_description(fmu.identity().model_identifier));
                std::fs::create_dir_all(path.parent().expect("has a parent")).map_err(|e| e.to_string())?;
                std::fs::write(&path, fmu.model_description_xml()).map_err(|e| e.to_string())?;
                println!("wrote {} (GUID {})", path.display(), fmu.guid());
            }
            Ok(())
        }
        Some("--check-model-description") => {
            let mut stale = Vec::new();
            for fmu in fmus::FMUS {
                let path = committed_model_description(fmu.identity().model_identifier);
                if committed_is_current(*fmu)? {
                    println!("{path} is up to date");
                } else {
                    stale.push(path);
                }
            }
            if stale.is_empty() {
                Ok(())
            } else {
                Err(format!(
                    "{} differ(s) from the variables table; run `cargo run -p fmu-build -- --write-model-description`",
                    stale.join(", ")
                ))
            }
        }
        Some("--wheels") if args.len() == 2 => build(&[wheels(args.get(1))?]),
        None => build(fmus::FMUS),
        Some(other) => Err(format!("unknown argument {other}; {USAGE}")),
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
    fn every_fmu_is_deterministic_and_laid_out_as_fmi_requires() {
        let dir = std::env::temp_dir().join(format!("fmu-build-test-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let library = b"\x7fELF not really a library".to_vec();
        for fmu in fmus::FMUS {
            let id = fmu.identity().model_identifier;
            let (a, b) = (dir.join(format!("{id}-a.fmu")), dir.join(format!("{id}-b.fmu")));
            write_fmu(&a, *fmu, &library).unwrap();
            write_fmu(&b, *fmu, &library).unwrap();
            let bytes = std::fs::read(&a).unwrap();
            assert_eq!(bytes, std::fs::read(&b).unwrap(), "{id}: two builds of the same table are identical");

            let mut zip = zip::ZipArchive::new(std::io::Cursor::new(bytes)).unwrap();
            let names: Vec<String> = zip.file_names().map(str::to_owned).collect();
            assert_eq!(names.len(), 3);
            let binary = format!("binaries/linux64/{id}.so");
            for name in ["modelDescription.xml", binary.as_str(), "documentation/index.html"] {
                assert!(names.iter().any(|n| n == name), "{name} in {names:?}");
            }
            let mut xml = String::new();
            let mut entry = zip.by_name("modelDescription.xml").unwrap();
            assert_eq!(entry.compression(), CompressionMethod::Deflated);
            entry.read_to_string(&mut xml).unwrap();
            assert_eq!(xml, fmu.model_description_xml());
            drop(entry);
            let mut so = Vec::new();
            zip.by_name(&binary).unwrap().read_to_end(&mut so).unwrap();
            assert_eq!(so, library, "{id}: the one shared library");
        }
        std::fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn wheels_takes_two_to_eight() {
        for bad in [None, Some("1"), Some("9"), Some("four"), Some("0")] {
            let arg = bad.map(String::from);
            let e = wheels(arg.as_ref()).err().expect("refused");
            assert!(e.contains("from 2 to 8"), "{e}");
        }
        for n in 2..=8 {
            let arg = Some(n.to_string());
            match wheels(arg.as_ref()) {
                Ok(fmu) => assert_eq!(fmu.identity().model_identifier, format!("WheelRail{n}")),
                Err(e) => assert!(e.contains(&format!("WheelRail{n} is not served")), "{e}"),
            }
        }
    }
}
