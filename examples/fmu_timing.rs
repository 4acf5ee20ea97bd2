//! Issue 9's speed targets through the FMU, as a host drives it: 1 s of simulated time at
//! Δt = 0.1 ms, i.e. 10 000 calls of fmi2DoStep(H = 0.1 ms) each followed by fmi2GetReal of
//! every Real output, through the exported C functions of the library that
//! `target/fmu/*.fmu` packs. Cases: WheelRail.fmu stationary and moving (`contact.moving`),
//! WheelRail4.fmu stationary and moving, WheelsetTrack.fmu (four wheelsets on the complete
//! track) stationary and moving, and one wheelset on the library alone; set-up is fmi2Instantiate to the end of
//! fmi2ExitInitializationMode. Each case is also run on the library alone, as the FMU's
//! adapter drives it (`Simulation::advance` and the outputs the FMU reports), so what the FMI
//! layer adds shows per case. The cases run in turn, round after round, and the best round
//! of each is kept, so the ratios printed at the end are measured in one run.
//!
//! `cargo run --release --example fmu_timing [rounds]` (default 7; `scripts/bench.sh` runs it).

use std::ffi::CString;
use std::ptr;
use std::time::Instant;

use wheelrail::exports::*;
use wheelrail::fmi::raw::*;
use wheelrail::fmi::table::{Causality, VarType};
use wheelrail::fmus::by_model_identifier;
use wheelrail::params::complete::CompleteParameters;
use wheelrail::{Inputs, Options, Outputs, Parameters, Simulation};

const H: f64 = 1e-4;
const STEPS: usize = 10_000;

struct Case {
    name: &'static str,
    model: &'static str,
    wheels: usize,
    moving: bool,
    /// Wheelsets on the complete track (0: one rail).
    wheelsets: usize,
    setup: f64,
    run: f64,
    library: f64,
}

/// The same run on the library: the FMU's defaults, its outputs (WheelRail4.fmu reports no
/// block motion, see `Simulation::contact_outputs`).
fn library_round(case: &mut Case) {
    let inputs = Inputs::default();
    let mut simulation = if case.wheelsets > 0 {
        let mut parameters = CompleteParameters::with_wheelsets(case.wheelsets);
        parameters.rail.contact.moving = case.moving;
        Simulation::complete(&parameters, &inputs, Options::default()).unwrap()
    } else {
        let mut parameters = Parameters::with_wheels(case.wheels);
        parameters.contact.moving = case.moving;
        Simulation::new(&parameters, &inputs).unwrap()
    };
    let mut peak: f64 = 0.0;
    let mut outputs = Outputs::default();
    let t0 = Instant::now();
    for _ in 0..STEPS {
        simulation.advance(H, &inputs).unwrap();
        if case.wheels == 1 {
            simulation.write_outputs(&mut outputs);
        } else {
            simulation.write_contact_outputs(&mut outputs);
        }
        peak = peak.max(std::hint::black_box(&outputs).wheels[0].contact_force);
    }
    case.library = case.library.min(t0.elapsed().as_secs_f64());
    assert!(peak.is_finite() && peak > 0.0);
}

/// One round: instantiate, initialize, then 1 s of steps with every Real output read.
fn round(case: &mut Case) {
    let fmu = by_model_identifier(case.model).expect("a served FMU");
    let variables = fmu.variables();
    let outputs: Vec<u32> =
        variables.iter().filter(|v| v.causality == Causality::Output && v.ty == VarType::Real).map(|v| v.value_reference).collect();
    let moving = variables.iter().find(|v| v.name == "contact.moving").expect("contact.moving").value_reference;
    let mut values = vec![0.0; outputs.len()];
    let callbacks = fmi2CallbackFunctions {
        logger: None,
        allocateMemory: None,
        freeMemory: None,
        stepFinished: None,
        componentEnvironment: ptr::null_mut(),
    };
    let name = CString::new("timing").unwrap();
    let guid = CString::new(fmu.guid()).unwrap();
    let ok = fmi2Status::fmi2OK;
    unsafe {
        let t0 = Instant::now();
        let c = fmi2Instantiate(name.as_ptr(), fmi2CoSimulation, guid.as_ptr(), ptr::null(), &callbacks, 0, 0);
        assert!(!c.is_null());
        assert_eq!(fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0), ok);
        assert_eq!(fmi2EnterInitializationMode(c), ok);
        assert_eq!(fmi2SetBoolean(c, &moving, 1, &i32::from(case.moving)), ok);
        assert_eq!(fmi2ExitInitializationMode(c), ok);
        case.setup = case.setup.min(t0.elapsed().as_secs_f64());
        let mut peak: f64 = 0.0;
        let t1 = Instant::now();
        for k in 0..STEPS {
            assert_eq!(fmi2DoStep(c, k as f64 * H, H, 1), ok);
            assert_eq!(fmi2GetReal(c, outputs.as_ptr(), outputs.len(), values.as_mut_ptr()), ok);
            peak = peak.max(values[0]);
        }
        case.run = case.run.min(t1.elapsed().as_secs_f64());
        assert!(peak.is_finite() && peak > 0.0);
        fmi2FreeInstance(c);
    }
}

fn main() {
    let rounds: usize = std::env::args().nth(1).and_then(|s| s.parse().ok()).unwrap_or(7);
    let case = |name, model, wheels, moving, wheelsets| Case {
        name,
        model,
        wheels,
        moving,
        wheelsets,
        setup: f64::MAX,
        run: f64::MAX,
        library: f64::MAX,
    };
    let mut cases = [
        case("WheelRail.fmu stationary", "WheelRail", 1, false, 0),
        case("WheelRail.fmu moving", "WheelRail", 1, true, 0),
        case("WheelRail4.fmu stationary", "WheelRail4", 4, false, 0),
        case("WheelRail4.fmu moving", "WheelRail4", 4, true, 0),
        case("WheelsetTrack.fmu stationary", "WheelsetTrack", 8, false, 4),
        case("WheelsetTrack.fmu moving", "WheelsetTrack", 8, true, 4),
        // (WheelsetTrack.fmu has four wheelsets: one wheelset on the library alone.)
        case("one wheelset stationary (library)", "", 2, false, 1),
        case("one wheelset moving (library)", "", 2, true, 1),
    ];
    for _ in 0..rounds {
        for case in cases.iter_mut() {
            if !case.model.is_empty() {
                round(case);
            }
            library_round(case);
        }
    }
    let load = std::fs::read_to_string("/proc/loadavg").unwrap_or_default();
    println!("# best of {rounds} rounds; load average {}", load.split_whitespace().take(3).collect::<Vec<_>>().join(" "));
    println!("case,setup_ms,run_ms_per_simulated_s,us_per_step,library_us_per_step,fmi_layer_us_per_step");
    for c in &cases {
        let per_step = |t: f64| t / STEPS as f64 * 1e6;
        if c.model.is_empty() {
            println!("{},,{:.2},,{:.3},", c.name, c.library * 1e3, per_step(c.library));
            continue;
        }
        println!(
            "{},{:.1},{:.2},{:.3},{:.3},{:.3}",
            c.name,
            c.setup * 1e3,
            c.run * 1e3,
            per_step(c.run),
            per_step(c.library),
            per_step(c.run - c.library)
        );
    }
    let ms = |i: usize| cases[i].run * 1e3;
    println!("# issue 9's targets, through the FMU, in this run:");
    println!("#   1 wheel moving: {:.2} ms per simulated s (target <= 10)", ms(1));
    println!("#   1 wheel moving / stationary: {:.2} (target <= 2.5)", ms(1) / ms(0));
    println!("#   4 wheels moving: {:.2} ms per simulated s (target <= 20)", ms(3));
    println!("#   4 wheels set-up: {:.0} ms stationary, {:.0} ms moving (target <= 300)", cases[2].setup * 1e3, cases[3].setup * 1e3);
    println!("# issue 21's targets, through the FMU, in this run:");
    println!("#   4 wheelsets moving on the complete track: {:.2} ms per simulated s (target <= 50)", ms(5));
    println!("#   4 wheelsets set-up: {:.0} ms stationary, {:.0} ms moving (target <= 500)", cases[4].setup * 1e3, cases[5].setup * 1e3);
    println!("#   4 wheelsets moving / WheelRail4.fmu moving: {:.2}", ms(5) / ms(3));
}
