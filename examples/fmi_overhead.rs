//! Measures what the FMI layer adds to a step: fmi2DoStep (+ fmi2GetReal of every Real
//! output) through the exported C functions, against `Simulation::advance` (+ `outputs`) on
//! the same parameters. Each variant runs in several alternating rounds and the fastest round
//! is reported (the machine is shared, so the minimum is the least disturbed figure).
//! `cargo run --release --example fmi_overhead [steps per round] [rounds]`.

use std::ffi::CString;
use std::ptr;
use std::time::Instant;

use wheelrail::fmi::exports::*;
use wheelrail::fmi::raw::*;
use wheelrail::fmus::wheelrail::WHEELRAIL;
use wheelrail::variables::{outputs, VarType};
use wheelrail::{Inputs, Parameters, Simulation};

const H: f64 = 1e-4;

fn main() {
    let mut args = std::env::args().skip(1);
    let steps: usize = args.next().map(|s| s.parse().unwrap()).unwrap_or(100_000);
    let rounds: usize = args.next().map(|s| s.parse().unwrap()).unwrap_or(5);
    let vrs: Vec<u32> = outputs().filter(|v| v.ty == VarType::Real).map(|v| v.value_reference).collect();
    let mut values = vec![0.0; vrs.len()];
    let inputs = Inputs::default();
    let mut sim = Simulation::new(&Parameters::default(), &inputs).unwrap();

    let callbacks = fmi2CallbackFunctions {
        logger: None,
        allocateMemory: None,
        freeMemory: None,
        stepFinished: None,
        componentEnvironment: ptr::null_mut(),
    };
    let name = CString::new("overhead").unwrap();
    let guid = CString::new(WHEELRAIL.guid()).unwrap();
    let c = unsafe { fmi2Instantiate(name.as_ptr(), fmi2CoSimulation, guid.as_ptr(), ptr::null(), &callbacks, 0, 0) };
    unsafe {
        assert_eq!(fmi2EnterInitializationMode(c), fmi2Status::fmi2OK);
        assert_eq!(fmi2ExitInitializationMode(c), fmi2Status::fmi2OK);
    }
    let mut t = 0.0;
    let (mut library, mut fmu, mut do_step) = (f64::MAX, f64::MAX, f64::MAX);
    let (mut lib_sum, mut fmu_sum) = (0.0, 0.0);
    for _ in 0..rounds {
        let t0 = Instant::now();
        for _ in 0..steps {
            sim.advance(H, &inputs).unwrap();
            lib_sum += sim.outputs().contact_force;
        }
        library = library.min(t0.elapsed().as_secs_f64() / steps as f64);
        unsafe {
            let t0 = Instant::now();
            for _ in 0..steps {
                assert_eq!(fmi2DoStep(c, t, H, 1), fmi2Status::fmi2OK);
                t += H;
                fmi2GetReal(c, vrs.as_ptr(), vrs.len(), values.as_mut_ptr());
                fmu_sum += values[0];
            }
            fmu = fmu.min(t0.elapsed().as_secs_f64() / steps as f64);
            let t0 = Instant::now();
            for _ in 0..steps {
                assert_eq!(fmi2DoStep(c, t, H, 1), fmi2Status::fmi2OK);
                t += H;
            }
            do_step = do_step.min(t0.elapsed().as_secs_f64() / steps as f64);
            // Keep the library run level with the FMU's (which took twice the steps).
            for _ in 0..steps {
                sim.advance(H, &inputs).unwrap();
            }
        }
    }
    unsafe { fmi2FreeInstance(c) };
    assert!(lib_sum.is_finite() && fmu_sum.is_finite());
    println!("{rounds} rounds of {steps} steps of {H} s, default parameters, fastest round");
    println!("library  advance + outputs        : {:8.3} us/step", library * 1e6);
    println!("FMU      fmi2DoStep + fmi2GetReal : {:8.3} us/step ({} outputs)", fmu * 1e6, vrs.len());
    println!("FMU      fmi2DoStep alone         : {:8.3} us/step", do_step * 1e6);
    println!("added by the FMI layer            : {:8.3} us/step", (fmu - library) * 1e6);
}
