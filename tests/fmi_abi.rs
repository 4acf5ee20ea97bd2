//! The FMI 2.0 C interface, called in-process through the exported `extern "C"` functions as
//! a C host would: signatures against the header types (at compile time), the exported
//! symbols of the cdylib (`nm -D`), life cycle, illegal call orders, NULL pointers, GUID and
//! type checks, FMU states and their serialized form, several instances, panics. Every test
//! that drives an instance runs for every FMU of the registry (`fmi_host::fmus::cases`).

mod fmi_host;

use std::ffi::{c_char, c_void, CStr, CString};
use std::ptr;
use std::sync::Mutex;

use wheelrail::exports::*;
use wheelrail::fmi::raw::*;
use wheelrail::fmi::table::{Causality, Value, VarType};

use fmi2Status::{fmi2Error, fmi2Fatal, fmi2OK};

/// Every exported function assigned to the header's function type: a signature that drifts
/// from fmi2FunctionTypes.h does not compile.
#[allow(dead_code)]
const SIGNATURES: () = {
    let _: fmi2GetTypesPlatformTYPE = fmi2GetTypesPlatform;
    let _: fmi2GetVersionTYPE = fmi2GetVersion;
    let _: fmi2SetDebugLoggingTYPE = fmi2SetDebugLogging;
    let _: fmi2InstantiateTYPE = fmi2Instantiate;
    let _: fmi2FreeInstanceTYPE = fmi2FreeInstance;
    let _: fmi2SetupExperimentTYPE = fmi2SetupExperiment;
    let _: fmi2EnterInitializationModeTYPE = fmi2EnterInitializationMode;
    let _: fmi2ExitInitializationModeTYPE = fmi2ExitInitializationMode;
    let _: fmi2TerminateTYPE = fmi2Terminate;
    let _: fmi2ResetTYPE = fmi2Reset;
    let _: fmi2GetRealTYPE = fmi2GetReal;
    let _: fmi2GetIntegerTYPE = fmi2GetInteger;
    let _: fmi2GetBooleanTYPE = fmi2GetBoolean;
    let _: fmi2GetStringTYPE = fmi2GetString;
    let _: fmi2SetRealTYPE = fmi2SetReal;
    let _: fmi2SetIntegerTYPE = fmi2SetInteger;
    let _: fmi2SetBooleanTYPE = fmi2SetBoolean;
    let _: fmi2SetStringTYPE = fmi2SetString;
    let _: fmi2GetFMUstateTYPE = fmi2GetFMUstate;
    let _: fmi2SetFMUstateTYPE = fmi2SetFMUstate;
    let _: fmi2FreeFMUstateTYPE = fmi2FreeFMUstate;
    let _: fmi2SerializedFMUstateSizeTYPE = fmi2SerializedFMUstateSize;
    let _: fmi2SerializeFMUstateTYPE = fmi2SerializeFMUstate;
    let _: fmi2DeSerializeFMUstateTYPE = fmi2DeSerializeFMUstate;
    let _: fmi2GetDirectionalDerivativeTYPE = fmi2GetDirectionalDerivative;
    let _: fmi2SetRealInputDerivativesTYPE = fmi2SetRealInputDerivatives;
    let _: fmi2GetRealOutputDerivativesTYPE = fmi2GetRealOutputDerivatives;
    let _: fmi2DoStepTYPE = fmi2DoStep;
    let _: fmi2CancelStepTYPE = fmi2CancelStep;
    let _: fmi2GetStatusTYPE = fmi2GetStatus;
    let _: fmi2GetRealStatusTYPE = fmi2GetRealStatus;
    let _: fmi2GetIntegerStatusTYPE = fmi2GetIntegerStatus;
    let _: fmi2GetBooleanStatusTYPE = fmi2GetBooleanStatus;
    let _: fmi2GetStringStatusTYPE = fmi2GetStringStatus;
};

const ALL_34: [&str; 34] = [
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

#[test]
fn the_cdylib_exports_all_34_functions() {
    // The cdylib sits next to the test binary's deps/ directory (same profile).
    let exe = std::env::current_exe().unwrap();
    let profile_dir = exe.parent().unwrap().parent().unwrap();
    let library = profile_dir.join("libwheelrail.so");
    assert!(library.exists(), "{} not built (cargo builds the cdylib with the library)", library.display());
    let out = std::process::Command::new("nm").args(["-D", "--defined-only"]).arg(&library).output().expect("nm (binutils) is installed");
    assert!(out.status.success(), "nm failed: {}", String::from_utf8_lossy(&out.stderr));
    let text = String::from_utf8_lossy(&out.stdout);
    let exported: Vec<&str> = text
        .lines()
        .filter_map(|l| {
            let mut f = l.split_whitespace();
            let (_addr, kind, name) = (f.next()?, f.next()?, f.next()?);
            (kind == "T").then_some(name)
        })
        .collect();
    for name in ALL_34 {
        assert!(exported.contains(&name), "{name} is not exported by {}", library.display());
    }
    let fmi2: Vec<&&str> = exported.iter().filter(|n| n.starts_with("fmi2")).collect();
    assert_eq!(fmi2.len(), 34, "exactly the 34 Co-Simulation functions: {fmi2:?}");
}

// ---- a tiny C host -------------------------------------------------------------------------

use fmi_host::fmus::{cases, Case};
use fmi_host::{callbacks, Sink};

/// One FMU instance driven through the C functions, with its log.
struct Host {
    case: Case,
    c: fmi2Component,
    sink: Box<Sink>,
    _callbacks: Box<fmi2CallbackFunctions>,
    time: f64,
}

impl Host {
    fn try_new(name: &str, fmu_type: fmi2Type, guid: &CStr, logging: bool) -> (fmi2Component, Box<Sink>, Box<fmi2CallbackFunctions>) {
        let sink: Box<Sink> = Box::default();
        let cb = Box::new(callbacks(&sink));
        let name = CString::new(name).unwrap();
        let c =
            unsafe { fmi2Instantiate(name.as_ptr(), fmu_type, guid.as_ptr(), ptr::null(), &*cb, fmi2False, fmi2Boolean::from(logging)) };
        (c, sink, cb)
    }

    /// Instantiated, with the FMU's small, fast configuration.
    fn new(case: Case, name: &str) -> Host {
        let (c, sink, cb) = Host::try_new(name, fmi2CoSimulation, &case.guid(), false);
        assert!(!c.is_null(), "{case:?}: {:?}", sink.lock().unwrap());
        let h = Host { case, c, sink, _callbacks: cb, time: 0.0 };
        assert_eq!(h.set_int(case.profile.small), fmi2OK, "{:?}", h.messages());
        h
    }

    fn initialized(case: Case, name: &str) -> Host {
        let h = Host::new(case, name);
        unsafe {
            assert_eq!(fmi2SetupExperiment(h.c, fmi2False, 0.0, 0.0, fmi2True, 0.02), fmi2OK);
            assert_eq!(fmi2EnterInitializationMode(h.c), fmi2OK);
            assert_eq!(fmi2ExitInitializationMode(h.c), fmi2OK, "{:?}", h.messages());
        }
        h
    }

    fn vr(&self, name: &str) -> u32 {
        self.case.vr(name)
    }

    fn set_real(&self, values: &[(&str, f64)]) -> fmi2Status {
        let vrs: Vec<u32> = values.iter().map(|(n, _)| self.vr(n)).collect();
        let xs: Vec<f64> = values.iter().map(|(_, x)| *x).collect();
        unsafe { fmi2SetReal(self.c, vrs.as_ptr(), vrs.len(), xs.as_ptr()) }
    }

    fn set_int(&self, values: &[(&str, i32)]) -> fmi2Status {
        let vrs: Vec<u32> = values.iter().map(|(n, _)| self.vr(n)).collect();
        let xs: Vec<i32> = values.iter().map(|(_, x)| *x).collect();
        unsafe { fmi2SetInteger(self.c, vrs.as_ptr(), vrs.len(), xs.as_ptr()) }
    }

    fn real(&self, name: &str) -> f64 {
        let mut x = f64::NAN;
        assert_eq!(unsafe { fmi2GetReal(self.c, &self.vr(name), 1, &mut x) }, fmi2OK, "{:?}", self.messages());
        x
    }

    /// Every Real output (bits) and every Boolean output.
    fn outputs(&self) -> (Vec<u64>, Vec<i32>) {
        let vrs = self.case.real_outputs();
        let mut xs = vec![0.0; vrs.len()];
        assert_eq!(unsafe { fmi2GetReal(self.c, vrs.as_ptr(), vrs.len(), xs.as_mut_ptr()) }, fmi2OK);
        let bools = self.case.boolean_outputs();
        let mut bs = vec![-1; bools.len()];
        assert_eq!(unsafe { fmi2GetBoolean(self.c, bools.as_ptr(), bools.len(), bs.as_mut_ptr()) }, fmi2OK);
        (xs.iter().map(|x| x.to_bits()).collect(), bs)
    }

    fn step(&mut self, h: f64) -> fmi2Status {
        let s = unsafe { fmi2DoStep(self.c, self.time, h, fmi2False) };
        if s == fmi2OK {
            self.time += h;
        }
        s
    }

    fn run(&mut self, steps: usize, h: f64) -> Vec<(Vec<u64>, Vec<i32>)> {
        (0..steps)
            .map(|_| {
                assert_eq!(self.step(h), fmi2OK, "{:?}", self.messages());
                self.outputs()
            })
            .collect()
    }

    fn messages(&self) -> Vec<(String, fmi2Status, String, String)> {
        self.sink.lock().unwrap().clone()
    }

    fn last(&self) -> String {
        self.sink.lock().unwrap().last().map(|m| m.3.clone()).unwrap_or_default()
    }

    fn clear(&self) {
        self.sink.lock().unwrap().clear();
    }

    fn get_state(&self) -> fmi2FMUstate {
        let mut s: fmi2FMUstate = ptr::null_mut();
        assert_eq!(unsafe { fmi2GetFMUstate(self.c, &mut s) }, fmi2OK);
        assert!(!s.is_null());
        s
    }

    fn serialize(&self, s: fmi2FMUstate) -> Vec<u8> {
        let mut size = 0usize;
        assert_eq!(unsafe { fmi2SerializedFMUstateSize(self.c, s, &mut size) }, fmi2OK);
        let mut bytes = vec![0u8; size];
        assert_eq!(unsafe { fmi2SerializeFMUstate(self.c, s, bytes.as_mut_ptr().cast(), size) }, fmi2OK);
        bytes
    }

    fn deserialize(&self, bytes: &[u8]) -> (fmi2Status, fmi2FMUstate) {
        let mut s: fmi2FMUstate = ptr::null_mut();
        let status = unsafe { fmi2DeSerializeFMUstate(self.c, bytes.as_ptr().cast(), bytes.len(), &mut s) };
        (status, s)
    }
}

impl Drop for Host {
    fn drop(&mut self) {
        unsafe { fmi2FreeInstance(self.c) };
    }
}

/// The small configuration as settings of `run_direct`.
fn small_settings(case: Case) -> Vec<(&'static str, Value)> {
    case.profile.small.iter().map(|&(n, v)| (n, Value::Integer(v))).collect()
}

// ---- tests ---------------------------------------------------------------------------------

#[test]
fn inquiry_functions() {
    unsafe {
        assert_eq!(CStr::from_ptr(fmi2GetTypesPlatform()).to_str().unwrap(), "default");
        assert_eq!(CStr::from_ptr(fmi2GetVersion()).to_str().unwrap(), "2.0");
    }
}

/// Every output as the C interface reports it: Real bits and Booleans.
fn bits(row: &[Value]) -> (Vec<u64>, Vec<i32>) {
    let reals = row.iter().filter_map(|v| if let Value::Real(x) = v { Some(x.to_bits()) } else { None }).collect();
    let bools = row.iter().filter_map(|v| if let Value::Boolean(b) = v { Some(i32::from(*b)) } else { None }).collect();
    (reals, bools)
}

#[test]
fn a_run_through_the_c_interface_equals_the_library_run() {
    for case in cases() {
        let mut h = Host::initialized(case, "run");
        assert_eq!(h.set_real(case.profile.other_inputs), fmi2OK);
        let fmu = h.run(120, 1e-4);
        // The model through its adapter alone: built under the start inputs, then stepped
        // with the other inputs, as the host above did.
        let after: Vec<(&str, Value)> = case.profile.other_inputs.iter().map(|&(n, x)| (n, Value::Real(x))).collect();
        let direct = case.fmu.run_direct(&small_settings(case), &after, 1e-4, 120).unwrap();
        let library: Vec<(Vec<u64>, Vec<i32>)> = direct[1..].iter().map(|row| bits(row)).collect();
        assert_eq!(fmu, library, "{case:?}: every output, every step, bit for bit");
        let mut t = 0.0;
        assert_eq!(unsafe { fmi2GetRealStatus(h.c, fmi2LastSuccessfulTime, &mut t) }, fmi2OK);
        assert!((t - 0.012).abs() < 1e-12, "{t}");
        let mut terminated = 7;
        assert_eq!(unsafe { fmi2GetBooleanStatus(h.c, fmi2Terminated, &mut terminated) }, fmi2OK);
        assert_eq!(terminated, fmi2False);
        assert!(h.messages().is_empty(), "logging off and no error: the logger is not called: {:?}", h.messages());
        assert_eq!(unsafe { fmi2Terminate(h.c) }, fmi2OK);
    }
}

#[test]
fn every_fmu_has_its_own_guid_and_instantiates_by_it() {
    let all = cases();
    let mut guids: Vec<&str> = all.iter().map(|c| c.fmu.guid()).collect();
    guids.sort();
    guids.dedup();
    assert_eq!(guids.len(), all.len(), "one GUID per FMU");
    for case in all {
        let (c, sink, _cb) = Host::try_new("by guid", fmi2CoSimulation, &case.guid(), false);
        assert!(!c.is_null(), "{case:?}: {:?}", sink.lock().unwrap());
        // The instance is of this FMU's model: it answers for this FMU's inputs, with their
        // start values.
        let inputs: Vec<u32> = case.of(Causality::Input).map(|v| v.value_reference).collect();
        let mut x = vec![0.0; inputs.len()];
        unsafe {
            assert_eq!(fmi2EnterInitializationMode(c), fmi2OK);
            assert_eq!(fmi2GetReal(c, inputs.as_ptr(), inputs.len(), x.as_mut_ptr()), fmi2OK, "{:?}", sink.lock().unwrap());
            fmi2FreeInstance(c);
        }
        let starts: Vec<f64> = case.of(Causality::Input).map(|v| v.start.unwrap().as_f64()).collect();
        assert_eq!(x, starts, "{case:?}: the inputs' start values");
    }
}

#[test]
fn instantiate_refuses_a_wrong_guid_type_or_missing_arguments() {
    let wrong = CString::new("{00000000-0000-0000-0000-000000000000}").unwrap();
    let (c, sink, _cb) = Host::try_new("bad guid", fmi2CoSimulation, &wrong, false);
    assert!(c.is_null());
    let log = sink.lock().unwrap().clone();
    assert_eq!(log.len(), 1);
    assert_eq!(log[0].0, "bad guid");
    assert_eq!(log[0].1, fmi2Error);
    assert!(log[0].3.contains("does not match this FMU's GUID"), "{}", log[0].3);
    for case in cases() {
        assert!(log[0].3.contains(case.fmu.guid()), "the message names the GUIDs served: {}", log[0].3);
    }

    for case in cases() {
        let guid = case.guid();
        let (c, sink, _cb) = Host::try_new("model exchange", fmi2ModelExchange, &guid, false);
        assert!(c.is_null());
        assert!(sink.lock().unwrap()[0].3.contains("Co-Simulation"));

        let sink: Sink = Mutex::default();
        let cb = callbacks(&sink);
        unsafe {
            assert!(fmi2Instantiate(ptr::null(), fmi2CoSimulation, guid.as_ptr(), ptr::null(), &cb, 0, 0).is_null());
            assert!(sink.lock().unwrap().last().unwrap().3.contains("instanceName is NULL"));
            let name = CString::new("x").unwrap();
            assert!(fmi2Instantiate(name.as_ptr(), fmi2CoSimulation, ptr::null(), ptr::null(), &cb, 0, 0).is_null());
            assert!(fmi2Instantiate(name.as_ptr(), fmi2CoSimulation, guid.as_ptr(), ptr::null(), ptr::null(), 0, 0).is_null());
            // A NULL logger is tolerated (nothing can be logged).
            let quiet = fmi2CallbackFunctions { logger: None, ..cb };
            let c = fmi2Instantiate(name.as_ptr(), fmi2CoSimulation, guid.as_ptr(), ptr::null(), &quiet, 0, 1);
            assert!(!c.is_null());
            assert_eq!(fmi2DoStep(c, 0.0, 1e-4, 0), fmi2Error);
            fmi2FreeInstance(c);
        }
    }
}

/// The exports remember, per thread, the component last found live (so that a step does
/// not lock the registry of instances); freeing one, from this thread or another, must end
/// that.
#[test]
fn a_component_used_then_freed_is_refused_on_this_thread_and_others() {
    let mut x = 0.0;
    for case in cases() {
        let vr = case.real_outputs()[0];
        // Freed here, right after a call that found it live.
        let here = Host::initialized(case, "used then freed");
        let c = here.c;
        unsafe { assert_eq!(fmi2GetReal(c, &vr, 1, &mut x), fmi2OK) };
        drop(here);
        unsafe { assert_eq!(fmi2GetReal(c, &vr, 1, &mut x), fmi2Error, "{case:?}") };
        // Used here, freed on another thread (the host's own drop is then a no-op).
        let there = Host::initialized(case, "freed elsewhere");
        let address = there.c as usize;
        unsafe { assert_eq!(fmi2GetReal(there.c, &vr, 1, &mut x), fmi2OK) };
        std::thread::spawn(move || unsafe { fmi2FreeInstance(address as fmi2Component) }).join().unwrap();
        unsafe { assert_eq!(fmi2GetReal(there.c, &vr, 1, &mut x), fmi2Error, "{case:?}") };
    }
}

#[test]
fn a_null_or_freed_component_is_refused_by_every_function() {
    let mut vr = 0u32;
    let mut x = 0.0;
    let mut i = 0;
    let mut s: *const c_char = ptr::null();
    let mut st: fmi2FMUstate = ptr::null_mut();
    let mut size = 0usize;
    let mut status = fmi2OK;
    let freed: Vec<fmi2Component> = cases()
        .into_iter()
        .map(|case| {
            let h = Host::new(case, "freed");
            h.c
        })
        .collect(); // dropped: freed
    let foreign = (&mut x as *mut f64).cast::<c_void>();
    for c in [vec![ptr::null_mut(), foreign], freed].concat() {
        vr += 1;
        unsafe {
            fmi2FreeInstance(c); // no-op, no crash
            assert_eq!(fmi2SetDebugLogging(c, 1, 0, ptr::null()), fmi2Error);
            assert_eq!(fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0), fmi2Error);
            assert_eq!(fmi2EnterInitializationMode(c), fmi2Error);
            assert_eq!(fmi2ExitInitializationMode(c), fmi2Error);
            assert_eq!(fmi2Terminate(c), fmi2Error);
            assert_eq!(fmi2Reset(c), fmi2Error);
            assert_eq!(fmi2GetReal(c, &vr, 1, &mut x), fmi2Error);
            assert_eq!(fmi2GetInteger(c, &vr, 1, &mut i), fmi2Error);
            assert_eq!(fmi2GetBoolean(c, &vr, 1, &mut i), fmi2Error);
            assert_eq!(fmi2GetString(c, &vr, 1, &mut s), fmi2Error);
            assert_eq!(fmi2SetReal(c, &vr, 1, &x), fmi2Error);
            assert_eq!(fmi2SetInteger(c, &vr, 1, &i), fmi2Error);
            assert_eq!(fmi2SetBoolean(c, &vr, 1, &i), fmi2Error);
            assert_eq!(fmi2SetString(c, &vr, 1, &s), fmi2Error);
            assert_eq!(fmi2GetFMUstate(c, &mut st), fmi2Error);
            assert_eq!(fmi2SetFMUstate(c, st), fmi2Error);
            assert_eq!(fmi2FreeFMUstate(c, &mut st), fmi2Error);
            assert_eq!(fmi2SerializedFMUstateSize(c, st, &mut size), fmi2Error);
            assert_eq!(fmi2SerializeFMUstate(c, st, ptr::null_mut(), 0), fmi2Error);
            assert_eq!(fmi2DeSerializeFMUstate(c, ptr::null(), 0, &mut st), fmi2Error);
            assert_eq!(fmi2GetDirectionalDerivative(c, &vr, 1, &vr, 1, &x, &mut x), fmi2Error);
            assert_eq!(fmi2SetRealInputDerivatives(c, &vr, 1, &i, &x), fmi2Error);
            assert_eq!(fmi2GetRealOutputDerivatives(c, &vr, 1, &i, &mut x), fmi2Error);
            assert_eq!(fmi2DoStep(c, 0.0, 1e-4, 0), fmi2Error);
            assert_eq!(fmi2CancelStep(c), fmi2Error);
            assert_eq!(fmi2GetStatus(c, fmi2DoStepStatus, &mut status), fmi2Error);
            assert_eq!(fmi2GetRealStatus(c, fmi2LastSuccessfulTime, &mut x), fmi2Error);
            assert_eq!(fmi2GetIntegerStatus(c, 0, &mut i), fmi2Error);
            assert_eq!(fmi2GetBooleanStatus(c, fmi2Terminated, &mut i), fmi2Error);
            assert_eq!(fmi2GetStringStatus(c, fmi2PendingStatus, &mut s), fmi2Error);
        }
    }
}

#[test]
fn null_arrays_are_refused_with_a_reason_and_nvr_zero_is_a_no_op() {
    for case in cases() {
        let h = Host::initialized(case, "nulls");
        let input = case.first_input();
        let speed = input.value_reference;
        let mut x = 0.0;
        unsafe {
            assert_eq!(fmi2GetReal(h.c, ptr::null(), 1, &mut x), fmi2Error);
            assert!(h.last().contains("vr (with nvr > 0) is NULL"), "{}", h.last());
            assert_eq!(fmi2GetReal(h.c, &speed, 1, ptr::null_mut()), fmi2Error);
            assert!(h.last().contains("value (with nvr > 0) is NULL"));
            assert_eq!(fmi2SetReal(h.c, &speed, 1, ptr::null()), fmi2Error);
            assert_eq!(fmi2SetInteger(h.c, ptr::null(), 2, ptr::null()), fmi2Error);
            assert_eq!(fmi2GetBoolean(h.c, &speed, 1, ptr::null_mut()), fmi2Error);
            assert_eq!(fmi2GetReal(h.c, ptr::null(), 0, ptr::null_mut()), fmi2OK);
            assert_eq!(fmi2SetReal(h.c, ptr::null(), 0, ptr::null()), fmi2OK);
            assert_eq!(fmi2GetString(h.c, ptr::null(), 0, ptr::null_mut()), fmi2OK);
            assert_eq!(fmi2SetDebugLogging(h.c, 1, 2, ptr::null()), fmi2Error);
            let null_name: [fmi2String; 1] = [ptr::null()];
            assert_eq!(fmi2SetDebugLogging(h.c, 1, 1, null_name.as_ptr()), fmi2Error);
            assert_eq!(fmi2GetFMUstate(h.c, ptr::null_mut()), fmi2Error);
            assert_eq!(fmi2SetFMUstate(h.c, ptr::null_mut()), fmi2Error);
            assert_eq!(fmi2SerializedFMUstateSize(h.c, ptr::null_mut(), ptr::null_mut()), fmi2Error);
            assert_eq!(fmi2DeSerializeFMUstate(h.c, ptr::null(), 10, &mut ptr::null_mut()), fmi2Error);
            assert_eq!(fmi2DeSerializeFMUstate(h.c, [0i8; 4].as_ptr(), 4, ptr::null_mut()), fmi2Error);
            assert_eq!(fmi2GetRealStatus(h.c, fmi2LastSuccessfulTime, ptr::null_mut()), fmi2Error);
        }
        // Nothing of that changed the instance.
        assert_eq!(h.real(input.name), input.start.unwrap().as_f64());
    }
}

#[test]
fn illegal_call_orders_are_refused_and_logged() {
    for case in cases() {
        let mut h = Host::new(case, "order");
        let input = case.first_input();
        let expect = |h: &Host, status: fmi2Status, message: &str| {
            assert_eq!(status, fmi2Error, "{message}");
            assert_eq!(h.last(), message);
            assert_eq!(h.messages().last().unwrap().1, fmi2Error);
            assert_eq!(h.messages().last().unwrap().2, "logStatusError");
        };
        unsafe {
            expect(&h, fmi2DoStep(h.c, 0.0, 1e-4, 0), "illegal call sequence: fmi2DoStep in state Instantiated");
            expect(&h, fmi2ExitInitializationMode(h.c), "illegal call sequence: fmi2ExitInitializationMode in state Instantiated");
            expect(&h, fmi2Terminate(h.c), "illegal call sequence: fmi2Terminate in state Instantiated");
            let mut x = 0.0;
            expect(&h, fmi2GetReal(h.c, &input.value_reference, 1, &mut x), "illegal call sequence: fmi2GetReal in state Instantiated");
            assert_eq!(fmi2EnterInitializationMode(h.c), fmi2OK);
            expect(&h, fmi2EnterInitializationMode(h.c), "illegal call sequence: fmi2EnterInitializationMode in state InitializationMode");
            expect(
                &h,
                fmi2SetupExperiment(h.c, 0, 0.0, 0.0, 0, 0.0),
                "illegal call sequence: fmi2SetupExperiment in state InitializationMode",
            );
            expect(&h, fmi2DoStep(h.c, 0.0, 1e-4, 0), "illegal call sequence: fmi2DoStep in state InitializationMode");
            assert_eq!(fmi2ExitInitializationMode(h.c), fmi2OK);
            expect(&h, fmi2ExitInitializationMode(h.c), "illegal call sequence: fmi2ExitInitializationMode in state StepComplete");
            assert!(
                fmi2CancelStep(h.c) == fmi2Error && h.last().starts_with("illegal call sequence: fmi2CancelStep in state StepComplete")
            );
            // The refused calls changed nothing: the run goes on.
            assert_eq!(h.step(1e-4), fmi2OK);
            assert_eq!(fmi2Terminate(h.c), fmi2OK);
            expect(&h, fmi2DoStep(h.c, h.time, 1e-4, 0), "illegal call sequence: fmi2DoStep in state Terminated");
            expect(
                &h,
                h.set_real(&[(input.name, input.start.unwrap().as_f64())]),
                "illegal call sequence: fmi2SetReal in state Terminated",
            );
            assert!(h.real(case.first_output().name).is_finite(), "outputs readable after terminate");
            assert_eq!(fmi2Reset(h.c), fmi2OK);
            expect(&h, fmi2DoStep(h.c, 0.0, 1e-4, 0), "illegal call sequence: fmi2DoStep in state Instantiated");
        }
    }
}

#[test]
fn derivatives_are_served_as_declared_and_refused_with_a_reason_otherwise() {
    for case in cases() {
        let h = Host::initialized(case, "derivatives");
        let (v, order) = (case.first_output().value_reference, 1);
        let input = case.first_input().value_reference;
        let capabilities = case.fmu.identity().capabilities;
        let directional = case.fmu.dependencies().iter().any(|d| !d.is_empty());
        let mut x = 0.0;
        let mut status = fmi2OK;
        unsafe {
            // An output against an input: served (0 where no dependency is declared), or refused.
            let (seed, mut out) = (1.0, f64::NAN);
            let served = fmi2GetDirectionalDerivative(h.c, &v, 1, &input, 1, &seed, &mut out);
            if directional {
                assert_eq!((served, out), (fmi2OK, 0.0), "{case:?}");
                // Unknown and known the wrong way round.
                assert_eq!(fmi2GetDirectionalDerivative(h.c, &input, 1, &v, 1, &seed, &mut out), fmi2Error);
                assert!(h.last().contains("not a Real output"), "{}", h.last());
            } else {
                assert_eq!(served, fmi2Error);
                assert!(h.last().contains("not provided"), "{}", h.last());
            }
            let zero = 0.0;
            if capabilities.interpolates_inputs {
                assert_eq!(fmi2SetRealInputDerivatives(h.c, &input, 1, &order, &zero), fmi2OK);
                assert_eq!(fmi2SetRealInputDerivatives(h.c, &input, 1, &2, &zero), fmi2Error);
                assert!(h.last().contains("only order 1"), "{}", h.last());
                assert_eq!(fmi2SetRealInputDerivatives(h.c, &v, 1, &order, &zero), fmi2Error);
                assert!(h.last().contains("not a continuous input"), "{}", h.last());
            } else {
                assert_eq!(fmi2SetRealInputDerivatives(h.c, &input, 1, &order, &x), fmi2Error);
                assert!(h.last().contains("not provided"));
            }
            if capabilities.output_derivatives {
                assert_eq!(fmi2GetRealOutputDerivatives(h.c, &v, 1, &order, &mut x), fmi2OK);
                assert!(x.is_finite());
                assert_eq!(fmi2GetRealOutputDerivatives(h.c, &v, 1, &2, &mut x), fmi2Error);
            } else {
                assert_eq!(fmi2GetRealOutputDerivatives(h.c, &v, 1, &order, &mut x), fmi2Error);
                assert!(h.last().contains("not provided"));
            }
            assert_eq!(fmi2GetStatus(h.c, fmi2DoStepStatus, &mut status), fmi2Error);
            assert!(h.last().contains("asynchronous"));
            assert_eq!(fmi2GetIntegerStatus(h.c, 0, &mut 0), fmi2Error);
        }
    }
}

#[test]
fn refused_steps_and_inputs_change_nothing() {
    for case in cases() {
        let mut h = Host::initialized(case, "refusals");
        h.run(5, 1e-4);
        let before = h.outputs();
        unsafe {
            assert_eq!(fmi2DoStep(h.c, 0.0, 1e-4, 0), fmi2Error);
            assert!(h.last().contains("does not match the FMU's time"), "{}", h.last());
            assert_eq!(fmi2DoStep(h.c, h.time, 0.0, 0), fmi2Error);
            assert_eq!(fmi2DoStep(h.c, h.time, -1e-4, 0), fmi2Error);
            assert_eq!(fmi2DoStep(h.c, h.time, f64::NAN, 0), fmi2Error);
            assert_eq!(fmi2DoStep(h.c, f64::INFINITY, 1e-4, 0), fmi2Error);
        }
        // Every input below its minimum (or not finite, where it has none), and not a number.
        for input in case.of(Causality::Input) {
            let below = input.min.map_or(f64::NEG_INFINITY, |min| min - 3.0);
            assert_eq!(h.set_real(&[(input.name, below)]), fmi2Error);
            assert!(h.last().contains(input.name), "{}", h.last());
            assert_eq!(h.set_real(&[(input.name, f64::NAN)]), fmi2Error);
            assert_eq!(h.real(input.name), input.start.unwrap().as_f64());
        }
        assert_eq!(h.outputs(), before);

        let mut reference = Host::initialized(case, "reference");
        reference.run(5, 1e-4);
        assert_eq!(h.run(20, 1e-4), reference.run(20, 1e-4), "the refused calls left no trace");
    }
}

#[test]
fn invalid_parameters_fail_exit_initialization_with_the_models_reason() {
    for case in cases() {
        let h = Host::new(case, "bad parameters");
        let (name, value) = case.profile.refused_at_initialization;
        assert_eq!(h.set_real(&[(name, value)]), fmi2OK, "in range of the table; the model refuses it");
        unsafe {
            assert_eq!(fmi2EnterInitializationMode(h.c), fmi2OK);
            assert_eq!(fmi2ExitInitializationMode(h.c), fmi2Error);
        }
        let mut settings = small_settings(case);
        settings.push((name, Value::Real(value)));
        let reason = case.fmu.run_direct(&settings, &[], 1e-4, 0).unwrap_err();
        assert!(reason.contains(name), "{reason}");
        assert_eq!(h.last(), format!("fmi2ExitInitializationMode: {reason}"));
        let bounded =
            case.of(Causality::Parameter).find(|v| v.ty == VarType::Real && v.min.is_some()).expect("a Real parameter with a minimum");
        let below = bounded.min.unwrap() - 1.0;
        assert_eq!(h.set_real(&[(bounded.name, below)]), fmi2Error, "Error state: only reset, free, get, FMU state");
        unsafe { assert_eq!(fmi2Reset(h.c), fmi2OK) };
        assert_eq!(h.set_real(&[(bounded.name, below)]), fmi2Error);
        assert!(h.last().contains(&format!("{} = {below} is out of range", bounded.name)), "{}", h.last());
    }
}

#[test]
fn fmu_states_restore_bit_for_bit_and_handles_are_checked() {
    for case in cases() {
        let mut h = Host::initialized(case, "states");
        h.run(40, 1e-4);
        let saved_time = h.time;
        let mut state = h.get_state();
        let continued = h.run(60, 1e-4);

        assert_eq!(unsafe { fmi2SetFMUstate(h.c, state) }, fmi2OK);
        h.time = saved_time;
        assert_eq!(h.run(60, 1e-4), continued, "restore reproduces the run");

        // fmi2GetFMUstate on an existing handle reuses it.
        let again = state;
        assert_eq!(unsafe { fmi2GetFMUstate(h.c, &mut state) }, fmi2OK);
        assert_eq!(state, again);

        // Another instance's handle (of this FMU or any other), and a freed one, are refused.
        for other_case in cases() {
            let other = Host::initialized(other_case, "other");
            assert_eq!(unsafe { fmi2SetFMUstate(other.c, state) }, fmi2Error);
            assert!(other.last().contains("not an FMU state of this instance"));
        }
        let copy = state;
        assert_eq!(unsafe { fmi2FreeFMUstate(h.c, &mut state) }, fmi2OK);
        assert!(state.is_null(), "the handle is set to NULL after freeing");
        assert_eq!(unsafe { fmi2FreeFMUstate(h.c, &mut state) }, fmi2OK, "freeing NULL is a no-op");
        assert_eq!(unsafe { fmi2FreeFMUstate(h.c, ptr::null_mut()) }, fmi2OK);
        let mut stale = copy;
        assert_eq!(unsafe { fmi2FreeFMUstate(h.c, &mut stale) }, fmi2Error, "double free refused, not performed");
        assert_eq!(unsafe { fmi2SetFMUstate(h.c, copy) }, fmi2Error);

        // A state taken before initialization goes back to Instantiated.
        let fresh = Host::new(case, "pre-init");
        let early = fresh.get_state();
        unsafe {
            assert_eq!(fmi2EnterInitializationMode(fresh.c), fmi2OK);
            assert_eq!(fmi2ExitInitializationMode(fresh.c), fmi2OK);
            assert_eq!(fmi2SetFMUstate(fresh.c, early), fmi2OK);
            assert_eq!(fmi2DoStep(fresh.c, 0.0, 1e-4, 0), fmi2Error, "back in Instantiated");
            assert_eq!(fmi2EnterInitializationMode(fresh.c), fmi2OK);
        }
        // States still alive are freed with the instance (no leak, no crash).
        let _leaked = h.get_state();
    }
}

/// Every state an instance hands out is one it takes back, whatever in-range parameters it
/// was given: each Real parameter of the table at extremes the fuzzer sends, on the fuzzer's
/// small track (each run on the
/// default integrator and on the profile's cheaper one, or on the cheaper one only where the
/// fuzzer uses no other), a state saved right after fmi2ExitInitializationMode (accepted, or
/// refused: Error) and after every step, also one that became non-finite (Error), must be
/// restored by fmi2SetFMUstate. Such parameters once gave an accepted initialization whose
/// state was refused (WheelRail4, rail.youngsModulus = f64::MIN_POSITIVE), and a broken step
/// a state in Error that was refused.
#[test]
fn every_state_an_instance_hands_out_is_taken_back_whatever_the_parameters() {
    const EXTREMES: [f64; 8] = [0.0, 5e-324, f64::MIN_POSITIVE, 1e-300, 1e-30, 1e30, 1e300, f64::MAX];
    let (mut refused_initializations, mut broken_steps) = (0, 0);
    for case in cases() {
        let integrators: &[bool] = if case.profile.cheap_percent >= 100 { &[true] } else { &[false, true] };
        for parameter in case.of(Causality::Parameter).filter(|v| v.ty == VarType::Real) {
            for (&value, &cheap) in EXTREMES.iter().flat_map(|x| integrators.iter().map(move |c| (x, c))) {
                let mut h = Host::new(case, "extreme");
                assert_eq!(h.set_int(case.profile.tiny), fmi2OK);
                if cheap {
                    assert_eq!(h.set_real(case.profile.cheap), fmi2OK);
                }
                if h.set_real(&[(parameter.name, value)]) != fmi2OK {
                    continue; // outside the table's range
                }
                let what = format!("{case:?}, {} = {value:e}, cheap integrator {cheap}", parameter.name);
                let taken_back = |h: &Host, when: &str| {
                    let mut state = h.get_state();
                    assert_eq!(unsafe { fmi2SetFMUstate(h.c, state) }, fmi2OK, "{what}, {when}: {}", h.last());
                    assert_eq!(unsafe { fmi2FreeFMUstate(h.c, &mut state) }, fmi2OK);
                };
                let initialized = unsafe {
                    assert_eq!(fmi2EnterInitializationMode(h.c), fmi2OK);
                    fmi2ExitInitializationMode(h.c)
                };
                taken_back(&h, "after initialization");
                if initialized != fmi2OK {
                    refused_initializations += 1;
                    continue;
                }
                for k in 0..20 {
                    let status = h.step(1e-4);
                    taken_back(&h, &format!("after step {k} ({status:?})"));
                    if status != fmi2OK {
                        if h.last().contains("non-finite") {
                            // The broken run is dropped: no NaN outputs for the host.
                            broken_steps += 1;
                            let mut x = 0.0;
                            assert_eq!(unsafe { fmi2GetReal(h.c, &case.first_output().value_reference, 1, &mut x) }, fmi2Error, "{what}");
                        }
                        break;
                    }
                }
            }
        }
    }
    // The extremes reach what the test is about: refused initializations and broken steps.
    assert!(refused_initializations > 0 && broken_steps > 0, "{refused_initializations} refused, {broken_steps} broken");
}

#[test]
fn serialized_states_move_between_instances_and_bad_blobs_are_refused() {
    for case in cases() {
        let mut a = Host::initialized(case, "a");
        a.run(70, 1e-4);
        let state = a.get_state();
        let blob = a.serialize(state);
        assert_eq!(a.serialize(state), blob, "deterministic");
        let t = a.time;
        let rest = a.run(50, 1e-4);

        let mut b = Host::initialized(case, "b");
        b.run(3, 1e-4);
        let (status, restored) = b.deserialize(&blob);
        assert_eq!(status, fmi2OK, "{:?}", b.messages());
        assert_eq!(unsafe { fmi2SetFMUstate(b.c, restored) }, fmi2OK);
        b.time = t;
        assert_eq!(b.run(50, 1e-4), rest, "the second instance continues identically");

        // Into a fresh, uninitialized instance with the same parameters: it builds the simulation.
        let mut fresh = Host::new(case, "fresh");
        let (status, restored) = fresh.deserialize(&blob);
        assert_eq!(status, fmi2OK);
        assert_eq!(unsafe { fmi2SetFMUstate(fresh.c, restored) }, fmi2OK, "{:?}", fresh.messages());
        fresh.time = t;
        assert_eq!(fresh.run(50, 1e-4), rest);

        // Too small a buffer.
        let mut small = vec![0u8; blob.len() - 1];
        assert_eq!(unsafe { fmi2SerializeFMUstate(a.c, state, small.as_mut_ptr().cast(), small.len()) }, fmi2Error);
        assert!(a.last().contains("smaller"));

        // Bad blobs: refused with a reason, the instance unchanged.
        let c = Host::initialized(case, "c");
        let before = c.outputs();
        let mut flipped_crc = blob.clone();
        flipped_crc[53] ^= 1;
        let mut flipped_payload = blob.clone();
        let mid = blob.len() / 2;
        flipped_payload[mid] ^= 0x40;
        let mut other_version = blob.clone();
        other_version[8] = 9;
        let cases: Vec<(&str, Vec<u8>, &str)> = vec![
            ("empty", vec![], "truncated"),
            ("header only", blob[..20].to_vec(), "truncated"),
            ("one byte short", blob[..blob.len() - 1].to_vec(), "truncated or padded"),
            ("one byte more", [blob.clone(), vec![0]].concat(), "truncated or padded"),
            ("not ours", b"certainly not a WheelRail state, but long enough for a header".to_vec(), "bad magic"),
            ("crc", flipped_crc, "corrupted"),
            ("payload", flipped_payload, "corrupted"),
            ("version", other_version, "format version 9"),
        ];
        for (what, bytes, reason) in cases {
            c.clear();
            let (status, s) = c.deserialize(&bytes);
            assert_eq!(status, fmi2Error, "{what}");
            assert!(s.is_null(), "{what}: no handle made");
            assert!(c.last().contains(reason), "{what}: {}", c.last());
            assert_eq!(c.outputs(), before, "{what}: instance unchanged");
        }

        // Other parameters: refused.
        let d = Host::new(case, "other parameters");
        assert_eq!(d.set_real(&[case.profile.other_parameter]), fmi2OK);
        let (status, _) = d.deserialize(&blob);
        assert_eq!(status, fmi2Error);
        assert!(d.last().contains("different parameter set"));

        // A blob of every other FMU: foreign.
        for other_case in fmi_host::fmus::cases().into_iter().filter(|o| o.id() != case.id()) {
            let e = Host::new(other_case, "foreign");
            let (status, _) = e.deserialize(&blob);
            assert_eq!(status, fmi2Error);
            assert!(e.last().contains("another FMU"), "{}", e.last());
        }
    }
}

#[test]
fn interleaved_instances_equal_their_separate_runs() {
    for case in cases() {
        let run_alone = |other: bool| {
            let mut h = Host::initialized(case, "alone");
            if other {
                assert_eq!(h.set_real(case.profile.other_inputs), fmi2OK);
            }
            h.run(80, 1e-4)
        };
        let (alone_a, alone_b) = (run_alone(false), run_alone(true));
        assert_ne!(alone_a, alone_b);
        let mut a = Host::initialized(case, "A");
        let mut b = Host::initialized(case, "B");
        assert_eq!(b.set_real(case.profile.other_inputs), fmi2OK);
        let (mut ta, mut tb) = (vec![], vec![]);
        for _ in 0..80 {
            ta.extend(a.run(1, 1e-4));
            tb.extend(b.run(1, 1e-4));
        }
        assert_eq!(ta, alone_a);
        assert_eq!(tb, alone_b);
        drop(a);
        b.run(3, 1e-4);
    }
}

#[test]
fn instances_on_several_threads_are_independent() {
    for case in cases() {
        let runs: Vec<Vec<(Vec<u64>, Vec<i32>)>> = std::thread::scope(|s| {
            let handles: Vec<_> = (0..3)
                .map(|_| {
                    s.spawn(move || {
                        let mut h = Host::initialized(case, "thread");
                        h.run(60, 1e-4)
                    })
                })
                .collect();
            handles.into_iter().map(|h| h.join().unwrap()).collect()
        });
        assert!(runs.windows(2).all(|w| w[0] == w[1]));
    }
}

#[test]
fn logging_is_called_only_when_switched_on_or_for_errors() {
    for case in cases() {
        let (c, sink, _cb) = Host::try_new("logging", fmi2CoSimulation, &case.guid(), true);
        assert!(!c.is_null());
        unsafe {
            assert_eq!(fmi2EnterInitializationMode(c), fmi2OK);
            let log = sink.lock().unwrap().clone();
            assert!(log.iter().any(|m| m.2 == "logCalls" && m.3 == "fmi2EnterInitializationMode()"), "{log:?}");
            assert!(log.iter().any(|m| m.2 == "logEvents" && m.3.contains("Instantiated -> InitializationMode")), "{log:?}");
            assert!(log.iter().all(|m| m.0 == "logging"));
            let cats = [c"logCalls".as_ptr()];
            assert_eq!(fmi2SetDebugLogging(c, fmi2False, 0, ptr::null()), fmi2OK);
            sink.lock().unwrap().clear();
            let small: Vec<u32> = case.profile.small.iter().map(|(n, _)| case.vr(n)).collect();
            let values: Vec<i32> = case.profile.small.iter().map(|(_, v)| *v).collect();
            assert_eq!(fmi2SetInteger(c, small.as_ptr(), small.len(), values.as_ptr()), fmi2OK);
            assert_eq!(fmi2ExitInitializationMode(c), fmi2OK);
            assert!(sink.lock().unwrap().is_empty());
            assert_eq!(fmi2SetDebugLogging(c, fmi2True, 1, cats.as_ptr()), fmi2OK);
            let mut x = 0.0;
            assert_eq!(fmi2GetReal(c, &case.first_input().value_reference, 1, &mut x), fmi2OK);
            assert_eq!(sink.lock().unwrap().last().unwrap().2, "logCalls");
            let bad = [c"noSuchCategory".as_ptr()];
            assert_eq!(fmi2SetDebugLogging(c, fmi2True, 1, bad.as_ptr()), fmi2Error);
            assert!(sink.lock().unwrap().last().unwrap().3.contains("unknown log category"));
            fmi2FreeInstance(c);
        }
    }
}

#[test]
fn a_panic_becomes_fatal_with_its_message_logged() {
    for case in cases() {
        let h = Host::initialized(case, "panic");
        inject_panic_for_tests();
        let mut x = 0.0;
        assert_eq!(unsafe { fmi2GetReal(h.c, &case.first_input().value_reference, 1, &mut x) }, fmi2Fatal);
        let last = h.messages().last().unwrap().clone();
        assert_eq!(last.1, fmi2Fatal);
        assert!(last.3.contains("panic injected for a test in fmi2GetReal"), "{}", last.3);
        unsafe {
            assert_eq!(fmi2DoStep(h.c, 0.0, 1e-4, 0), fmi2Error);
            assert_eq!(h.last(), "illegal call sequence: fmi2DoStep in state Fatal");
            assert_eq!(fmi2Reset(h.c), fmi2Error);
        }
        // fmi2FreeInstance (in Drop) still releases it.
    }
}

#[test]
fn the_start_time_offsets_the_fmu_clock() {
    for case in cases() {
        let h = Host::new(case, "start time");
        unsafe {
            assert_eq!(fmi2SetupExperiment(h.c, fmi2True, 1e-6, 1.5, fmi2False, 0.0), fmi2OK);
            assert_eq!(fmi2EnterInitializationMode(h.c), fmi2OK);
            assert_eq!(fmi2ExitInitializationMode(h.c), fmi2OK);
            assert_eq!(fmi2DoStep(h.c, 0.0, 1e-4, 0), fmi2Error);
            assert_eq!(fmi2DoStep(h.c, 1.5, 1e-4, 0), fmi2OK);
            let mut t = 0.0;
            assert_eq!(fmi2GetRealStatus(h.c, fmi2LastSuccessfulTime, &mut t), fmi2OK);
            assert_eq!(t, 1.5 + 1e-4);
            assert_eq!(fmi2DoStep(h.c, 1.5 + 1e-4, 1e-4, 0), fmi2OK);
        }
        if let Some(signals) = &case.profile.long_run_signals {
            let speed = case.variable(signals.speed).start.unwrap().as_f64();
            assert!((h.real(signals.distance) - speed * 2e-4).abs() < 1e-15, "the rolled distance starts at the start time");
        }
        let bad = Host::new(case, "bad start");
        unsafe {
            assert_eq!(fmi2SetupExperiment(bad.c, fmi2False, 0.0, f64::NAN, fmi2False, 0.0), fmi2Error);
            assert_eq!(fmi2SetupExperiment(bad.c, fmi2False, 0.0, 1.0, fmi2True, 0.5), fmi2Error);
            assert!(bad.last().contains("stopTime"));
        }
    }
}

/// The instance keeps the last fmi2Get list of value references once checked: the same list
/// again reads the current values, a list differing in one reference is checked anew (an
/// unknown one is refused and nothing is written), the same numbers through another fmi2Get
/// family are checked for that family, and a list longer than the kept size is served too.
#[test]
fn a_kept_list_of_value_references_is_checked_again_when_it_changes() {
    for case in cases() {
        let mut h = Host::initialized(case, "kept list");
        let vrs = case.real_outputs();
        let read = |h: &Host, vrs: &[u32]| -> (fmi2Status, Vec<f64>) {
            let mut xs = vec![-7.0; vrs.len()];
            let s = unsafe { fmi2GetReal(h.c, vrs.as_ptr(), vrs.len(), xs.as_mut_ptr()) };
            (s, xs)
        };
        assert_eq!(read(&h, &vrs).0, fmi2OK);
        h.run(3, 1e-4);
        let (s, again) = read(&h, &vrs);
        assert_eq!(s, fmi2OK);
        // The kept list reads the values now: each the same as read on its own.
        for (vr, x) in vrs.iter().zip(&again) {
            let (s, alone) = read(&h, std::slice::from_ref(vr));
            assert_eq!((s, alone[0].to_bits()), (fmi2OK, x.to_bits()), "{case:?}: value reference {vr}");
        }
        let (s, reversed) = read(&h, &vrs.iter().rev().copied().collect::<Vec<_>>());
        assert_eq!(s, fmi2OK);
        assert!(reversed.iter().rev().zip(&again).all(|(a, b)| a.to_bits() == b.to_bits()));
        // One reference changed to an unknown one: refused, nothing written.
        let mut bad = vrs.clone();
        *bad.last_mut().unwrap() = u32::MAX - 1;
        let (s, xs) = read(&h, &bad);
        assert_eq!(s, fmi2Error);
        assert!(h.last().contains("unknown value reference"), "{}", h.last());
        assert!(xs.iter().all(|&x| x == -7.0));
        // The same numbers as Integers: refused (they are Real variables).
        let mut ints = vec![-7; vrs.len()];
        assert_eq!(unsafe { fmi2GetInteger(h.c, vrs.as_ptr(), vrs.len(), ints.as_mut_ptr()) }, fmi2Error);
        assert!(ints.iter().all(|&x| x == -7));
        // And the list is still served, then a list too long to keep (every output, 5 times).
        let (s, xs) = read(&h, &vrs);
        assert_eq!((s, &xs), (fmi2OK, &again));
        let long: Vec<u32> = vrs.iter().cycle().take(5 * vrs.len().max(30)).copied().collect();
        let (s, xs) = read(&h, &long);
        assert_eq!(s, fmi2OK);
        assert!(
            long.len() > 128
                && xs
                    .iter()
                    .zip(vrs.iter().cycle())
                    .all(|(x, vr)| x.to_bits() == again[vrs.iter().position(|v| v == vr).unwrap()].to_bits())
        );
    }
}
