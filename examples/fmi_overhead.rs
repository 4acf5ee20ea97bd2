//! Measures what the FMI layer adds to a step: fmi2DoStep (+ fmi2GetReal of every Real
//! output) through the exported C functions, against `Simulation::advance` (+ `outputs`) on
//! the same parameters. `cargo run --release --example fmi_overhead [steps]`.

use std::ffi::CString;
use std::ptr;
use std::time::Instant;

use wheelrail::fmi::exports::*;
use wheelrail::fmi::raw::*;
use wheelrail::variables::{outputs, VarType};
use wheelrail::{Inputs, Parameters, Simulation};

fn main() {
    let steps: usize = std::env::args().nth(1).map(|s| s.parse().unwrap()).unwrap_or(200_000);
    let h = 1e-4;
    let vrs: Vec<u32> = outputs().filter(|v| v.ty == VarType::Real).map(|v| v.value_reference).collect();
    let mut values = vec![0.0; vrs.len()];

    let mut sim = Simulation::new(&Parameters::default(), &Inputs::default()).unwrap();
    let inputs = Inputs::default();
    let t0 = Instant::now();
    let mut sum = 0.0;
    for _ in 0..steps {
        sim.advance(h, &inputs).unwrap();
        sum += sim.outputs().contact_force;
    }
    let library = t0.elapsed().as_secs_f64() / steps as f64;

    let callbacks = fmi2CallbackFunctions {
        logger: None,
        allocateMemory: None,
        freeMemory: None,
        stepFinished: None,
        componentEnvironment: ptr::null_mut(),
    };
    let name = CString::new("overhead").unwrap();
    let guid = CString::new(wheelrail::fmi::guid()).unwrap();
    let mut fmu_sum = 0.0;
    let (fmu, do_step_only) = unsafe {
        let c = fmi2Instantiate(name.as_ptr(), fmi2CoSimulation, guid.as_ptr(), ptr::null(), &callbacks, 0, 0);
        assert_eq!(fmi2EnterInitializationMode(c), fmi2Status::fmi2OK);
        assert_eq!(fmi2ExitInitializationMode(c), fmi2Status::fmi2OK);
        let mut t = 0.0;
        let t0 = Instant::now();
        for _ in 0..steps {
            assert_eq!(fmi2DoStep(c, t, h, 1), fmi2Status::fmi2OK);
            t += h;
            fmi2GetReal(c, vrs.as_ptr(), vrs.len(), values.as_mut_ptr());
            fmu_sum += values[0];
        }
        let with_get = t0.elapsed().as_secs_f64() / steps as f64;
        let t0 = Instant::now();
        for _ in 0..steps {
            assert_eq!(fmi2DoStep(c, t, h, 1), fmi2Status::fmi2OK);
            t += h;
        }
        let only = t0.elapsed().as_secs_f64() / steps as f64;
        fmi2FreeInstance(c);
        (with_get, only)
    };
    assert_eq!(sum.to_bits(), fmu_sum.to_bits(), "the FMU computes what the library computes");
    println!("{steps} steps of {h} s, default parameters");
    println!("library  advance + outputs        : {:8.3} us/step", library * 1e6);
    println!("FMU      fmi2DoStep + fmi2GetReal : {:8.3} us/step ({} outputs)", fmu * 1e6, vrs.len());
    println!("FMU      fmi2DoStep alone         : {:8.3} us/step", do_step_only * 1e6);
    println!("overhead of the FMI layer         : {:8.3} us/step", (fmu - library) * 1e6);
}
