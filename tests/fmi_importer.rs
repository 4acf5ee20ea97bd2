//! The built FMUs (`target/fmu/<modelIdentifier>.fmu`, every FMU of the registry) loaded by
//! another importer: rust-fmi's `fmi` crate (jondo2010/rust-fmi, FMI 2.0 Co-Simulation), which
//! unzips each, parses its modelDescription.xml with `fmi-schema`, loads
//! `binaries/linux64/<modelIdentifier>.so` with libloading and calls the fmi2 functions through
//! its bindgen bindings. Each runs its default experiment's step for 200 communication steps
//! with every parameter and input at its start value (WheelRail: the paper case, 0.02 s), and
//! every Real output of every step must equal, bit for bit, the model's own run through its
//! adapter (`AnyFmu::run_direct`; for WheelRail that is `Simulation`'s run, see
//! `src/fmus/wheelrail.rs`). WheelRail's peak must be the paper case's.
//!
//! The FMUs are built by `cargo run --release -p fmu-build` (scripts/test.sh does it before
//! `cargo test`); a missing FMU fails the test. `WHEELRAIL_FMU_DIR` names another directory
//! holding them.

mod fmi_host;

use std::path::PathBuf;

use fmi::fmi2::import::Fmi2Import;
use fmi::fmi2::instance::{CoSimulation, Common};
use fmi::traits::FmiImport;
use fmi_host::fmus::{cases, Case};
use wheelrail::fmi::table::Value;

/// Number of communication steps.
const STEPS: usize = 200;

fn fmu_path(case: Case) -> PathBuf {
    let file = format!("{}.fmu", case.id());
    if let Some(dir) = std::env::var_os("WHEELRAIL_FMU_DIR") {
        return PathBuf::from(dir).join(file);
    }
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR"));
    let target = std::env::var_os("CARGO_TARGET_DIR").map(PathBuf::from).unwrap_or_else(|| root.join("target"));
    let target = if target.is_absolute() { target } else { root.join(target) };
    target.join("fmu").join(file)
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

/// Every Real output [bits] after initialization and after each communication step, through rust-fmi.
fn outputs_through_rust_fmi(case: Case, fmu: &std::path::Path, step: f64) -> Vec<Vec<u64>> {
    let import: Fmi2Import = fmi::import::from_path(fmu).unwrap_or_else(|e| panic!("rust-fmi cannot import {}: {e}", fmu.display()));
    let md = import.model_description();
    assert_eq!(md.fmi_version, "2.0");
    assert_eq!(md.co_simulation.as_ref().expect("a Co-Simulation FMU").model_identifier, case.id());
    let names: Vec<&str> = case
        .of(wheelrail::fmi::table::Causality::Output)
        .filter(|v| v.ty == wheelrail::fmi::table::VarType::Real)
        .map(|v| v.name)
        .collect();
    let vrs: Vec<u32> = names.iter().map(|n| value_reference(&import, n)).collect();

    let mut instance = import.instantiate_cs("wheelrail", false, false).expect("fmi2Instantiate through rust-fmi");
    assert_eq!(Common::get_version(&instance), "2.0");
    assert_eq!(instance.get_types_platform(), "default");
    Common::setup_experiment(&mut instance, None, 0.0, Some(step * STEPS as f64)).expect("fmi2SetupExperiment");
    Common::enter_initialization_mode(&mut instance).expect("fmi2EnterInitializationMode");
    Common::exit_initialization_mode(&mut instance).expect("fmi2ExitInitializationMode");

    let mut values = vec![0.0; vrs.len()];
    instance.get_real(&vrs, &mut values).expect("fmi2GetReal at the start");
    let mut rows = vec![values.iter().map(|x| x.to_bits()).collect()];
    for n in 0..STEPS {
        // The communication point is counted in whole steps, as a host that does not accumulate
        // round-off would (the FMU accepts any point within 1e-9 s of its own time).
        instance.do_step(n as f64 * step, step, true).unwrap_or_else(|e| panic!("fmi2DoStep {n}: {e}"));
        instance.get_real(&vrs, &mut values).expect("fmi2GetReal");
        rows.push(values.iter().map(|x| x.to_bits()).collect());
    }
    Common::terminate(&mut instance).expect("fmi2Terminate");
    rows
}

#[test]
fn rust_fmi_runs_every_fmu_like_the_library() {
    for case in cases() {
        let fmu = fmu_path(case);
        assert!(fmu.is_file(), "{} does not exist: build it with `cargo run --release -p fmu-build` (scripts/test.sh does)", fmu.display());
        let step = case.fmu.identity().default_experiment.step_size;
        let through_fmu = outputs_through_rust_fmi(case, &fmu, step);
        let through_library: Vec<Vec<u64>> = case
            .fmu
            .run_direct(&[], &[], step, STEPS)
            .unwrap()
            .iter()
            .map(|row| row.iter().filter_map(|v| if let Value::Real(x) = v { Some(x.to_bits()) } else { None }).collect())
            .collect();
        assert_eq!(through_fmu.len(), STEPS + 1);

        // Same code, same inputs, same step sizes: equal bit for bit, step by step.
        for (n, (a, b)) in through_fmu.iter().zip(&through_library).enumerate() {
            assert_eq!(
                a,
                b,
                "{case:?}: outputs after step {n}: FMU via rust-fmi against the library \
                 (is {} older than the source? rebuild it with `cargo run --release -p fmu-build`)",
                fmu.display()
            );
        }

        if case.id() == "WheelRail" {
            let force = case.real_outputs().iter().position(|&vr| vr == case.vr("contactForce")).unwrap();
            let peak = through_fmu.iter().map(|row| f64::from_bits(row[force])).fold(f64::MIN, f64::max);
            // SPEC §4: the paper case at the default dt = 0.1 ms peaks at about 147.4 kN.
            assert!((peak - 147.4e3).abs() < 0.5e3, "peak contact force {peak} N, expected about 147.4 kN");
            println!("rust-fmi: {case:?} peak contact force {peak:.1} N, {STEPS} steps of {step} s");
        } else {
            println!("rust-fmi: {case:?} equals the library, {STEPS} steps of {step} s");
        }
    }
}
