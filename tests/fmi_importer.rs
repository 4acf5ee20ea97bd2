//! The built FMU (`target/fmu/WheelRail.fmu`) loaded by another importer: rust-fmi's `fmi` crate
//! (jondo2010/rust-fmi, FMI 2.0 Co-Simulation), which unzips it, parses its modelDescription.xml
//! with `fmi-schema`, loads `binaries/linux64/WheelRail.so` with libloading and calls the fmi2
//! functions through its bindgen bindings. It runs the paper case (defaults, 200 communication
//! steps of 0.1 ms) and compares every step's contact force, and the peak, with the library's own
//! `Simulation` driven the same way.
//!
//! The FMU is built by `cargo run --release -p fmu-build` (scripts/test.sh does it before
//! `cargo test`). When it is absent this test says so on stderr and returns without checking
//! anything; `WHEELRAIL_FMU` names another FMU file.

use std::path::PathBuf;

use fmi::fmi2::import::Fmi2Import;
use fmi::fmi2::instance::{CoSimulation, Common};
use fmi::traits::FmiImport;
use wheelrail::{Inputs, Parameters, Simulation};

/// Communication step of the paper case [s] (= the default solver.timeStep).
const STEP: f64 = 1e-4;
/// Number of communication steps (0.02 s).
const STEPS: usize = 200;

fn fmu_path() -> PathBuf {
    if let Some(path) = std::env::var_os("WHEELRAIL_FMU") {
        return PathBuf::from(path);
    }
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR"));
    let target = std::env::var_os("CARGO_TARGET_DIR").map(PathBuf::from).unwrap_or_else(|| root.join("target"));
    let target = if target.is_absolute() { target } else { root.join(target) };
    target.join("fmu").join("WheelRail.fmu")
}

/// Value reference of the variable called `name` in the FMU's own modelDescription.xml, as the
/// importer parsed it.
fn value_reference(import: &Fmi2Import, name: &str) -> u32 {
    import
        .model_description()
        .model_variables
        .variables
        .iter()
        .find(|v| v.name == name)
        .unwrap_or_else(|| panic!("{name} is not in the FMU's modelDescription.xml"))
        .value_reference
}

/// Contact force [N] after each of the paper case's communication steps, through rust-fmi.
fn contact_forces_through_rust_fmi(fmu: &std::path::Path) -> Vec<f64> {
    let import: Fmi2Import = fmi::import::from_path(fmu).unwrap_or_else(|e| panic!("rust-fmi cannot import {}: {e}", fmu.display()));
    let md = import.model_description();
    assert_eq!(md.fmi_version, "2.0");
    assert_eq!(md.co_simulation.as_ref().expect("a Co-Simulation FMU").model_identifier, "WheelRail");
    let contact_force = value_reference(&import, "contactForce");

    let mut instance = import.instantiate_cs("wheelrail", false, false).expect("fmi2Instantiate through rust-fmi");
    assert_eq!(Common::get_version(&instance), "2.0");
    assert_eq!(instance.get_types_platform(), "default");
    Common::setup_experiment(&mut instance, None, 0.0, Some(STEP * STEPS as f64)).expect("fmi2SetupExperiment");
    Common::enter_initialization_mode(&mut instance).expect("fmi2EnterInitializationMode");
    Common::exit_initialization_mode(&mut instance).expect("fmi2ExitInitializationMode");

    let mut value = [0.0];
    instance.get_real(&[contact_force], &mut value).expect("fmi2GetReal at the start");
    let mut forces = vec![value[0]];
    for n in 0..STEPS {
        // The communication point is counted in whole steps, as a host that does not accumulate
        // round-off would (the FMU accepts any point within 1e-9 s of its own time).
        instance.do_step(n as f64 * STEP, STEP, true).unwrap_or_else(|e| panic!("fmi2DoStep {n}: {e}"));
        instance.get_real(&[contact_force], &mut value).expect("fmi2GetReal");
        forces.push(value[0]);
    }
    Common::terminate(&mut instance).expect("fmi2Terminate");
    forces
}

/// The same run through the library: static equilibrium, then `advance(STEP)` STEPS times.
fn contact_forces_through_library() -> Vec<f64> {
    let params = Parameters::default();
    let inputs = Inputs::default();
    let mut sim = Simulation::new(&params, &inputs).expect("paper case");
    let mut forces = vec![sim.outputs().contact_force];
    for _ in 0..STEPS {
        sim.advance(STEP, &inputs).expect("step");
        forces.push(sim.outputs().contact_force);
    }
    forces
}

#[test]
fn rust_fmi_runs_the_paper_case_like_the_library() {
    let fmu = fmu_path();
    assert!(fmu.is_file(), "{} does not exist: build it with `cargo run --release -p fmu-build` (scripts/test.sh does)", fmu.display());
    let through_fmu = contact_forces_through_rust_fmi(&fmu);
    let through_library = contact_forces_through_library();
    assert_eq!(through_fmu.len(), STEPS + 1);

    // Same code, same inputs, same step sizes: equal bit for bit, step by step.
    for (n, (a, b)) in through_fmu.iter().zip(&through_library).enumerate() {
        assert_eq!(
            a.to_bits(),
            b.to_bits(),
            "contact force after step {n}: FMU via rust-fmi {a} N, library {b} N \
             (is {} older than the source? rebuild it with `cargo run --release -p fmu-build`)",
            fmu.display()
        );
    }

    let peak = |f: &[f64]| f.iter().cloned().fold(f64::MIN, f64::max);
    let (peak_fmu, peak_library) = (peak(&through_fmu), peak(&through_library));
    assert_eq!(peak_fmu, peak_library);
    // SPEC §4: the paper case at the default dt = 0.1 ms peaks at about 147.4 kN.
    assert!((peak_fmu - 147.4e3).abs() < 0.5e3, "peak contact force {peak_fmu} N, expected about 147.4 kN");
    println!("rust-fmi: peak contact force {:.1} N (library {:.1} N), {STEPS} steps of {STEP} s", peak_fmu, peak_library);
}
