//! The FMI 2.0 C interface, called in-process through the exported `extern "C"` functions as
//! a C host would: signatures against the header types (at compile time), the exported
//! symbols of the cdylib (`nm -D`), life cycle, illegal call orders, NULL pointers, GUID and
//! type checks, FMU states and their serialized form, several instances, panics.

mod fmi_host;

use std::ffi::{c_char, c_void, CStr, CString};
use std::ptr;
use std::sync::Mutex;

use wheelrail::fmi::exports::*;
use wheelrail::fmi::raw::*;
use wheelrail::variables::{outputs, VarType};
use wheelrail::{Inputs, Parameters, Simulation};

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

use fmi_host::{callbacks, guid, vr, Sink};

/// One FMU instance driven through the C functions, with its log.
struct Host {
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

    /// Instantiated, with a small fast track (6 supports, 2 elements per bay).
    fn new(name: &str) -> Host {
        let (c, sink, cb) = Host::try_new(name, fmi2CoSimulation, &guid(), false);
        assert!(!c.is_null(), "{:?}", sink.lock().unwrap());
        let h = Host { c, sink, _callbacks: cb, time: 0.0 };
        assert_eq!(h.set_int(&[("track.supportCount", 6), ("track.elementsPerBay", 2)]), fmi2OK);
        h
    }

    fn initialized(name: &str) -> Host {
        let h = Host::new(name);
        unsafe {
            assert_eq!(fmi2SetupExperiment(h.c, fmi2False, 0.0, 0.0, fmi2True, 0.02), fmi2OK);
            assert_eq!(fmi2EnterInitializationMode(h.c), fmi2OK);
            assert_eq!(fmi2ExitInitializationMode(h.c), fmi2OK, "{:?}", h.messages());
        }
        h
    }

    fn set_real(&self, values: &[(&str, f64)]) -> fmi2Status {
        let vrs: Vec<u32> = values.iter().map(|(n, _)| vr(n)).collect();
        let xs: Vec<f64> = values.iter().map(|(_, x)| *x).collect();
        unsafe { fmi2SetReal(self.c, vrs.as_ptr(), vrs.len(), xs.as_ptr()) }
    }

    fn set_int(&self, values: &[(&str, i32)]) -> fmi2Status {
        let vrs: Vec<u32> = values.iter().map(|(n, _)| vr(n)).collect();
        let xs: Vec<i32> = values.iter().map(|(_, x)| *x).collect();
        unsafe { fmi2SetInteger(self.c, vrs.as_ptr(), vrs.len(), xs.as_ptr()) }
    }

    fn real(&self, name: &str) -> f64 {
        let mut x = f64::NAN;
        assert_eq!(unsafe { fmi2GetReal(self.c, &vr(name), 1, &mut x) }, fmi2OK, "{:?}", self.messages());
        x
    }

    /// Every Real output (bits) and contactLost.
    fn outputs(&self) -> (Vec<u64>, i32) {
        let vrs: Vec<u32> = outputs().filter(|v| v.ty == VarType::Real).map(|v| v.value_reference).collect();
        let mut xs = vec![0.0; vrs.len()];
        assert_eq!(unsafe { fmi2GetReal(self.c, vrs.as_ptr(), vrs.len(), xs.as_mut_ptr()) }, fmi2OK);
        let mut lost = -1;
        assert_eq!(unsafe { fmi2GetBoolean(self.c, &vr("contactLost"), 1, &mut lost) }, fmi2OK);
        (xs.iter().map(|x| x.to_bits()).collect(), lost)
    }

    fn step(&mut self, h: f64) -> fmi2Status {
        let s = unsafe { fmi2DoStep(self.c, self.time, h, fmi2False) };
        if s == fmi2OK {
            self.time += h;
        }
        s
    }

    fn run(&mut self, steps: usize, h: f64) -> Vec<(Vec<u64>, i32)> {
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

fn small_parameters() -> Parameters {
    let mut p = Parameters::default();
    p.track.support_count = 6;
    p.track.elements_per_bay = 2;
    p
}

// ---- tests ---------------------------------------------------------------------------------

#[test]
fn inquiry_functions() {
    unsafe {
        assert_eq!(CStr::from_ptr(fmi2GetTypesPlatform()).to_str().unwrap(), "default");
        assert_eq!(CStr::from_ptr(fmi2GetVersion()).to_str().unwrap(), "2.0");
    }
}

#[test]
fn a_run_through_the_c_interface_equals_the_library_run() {
    let mut h = Host::initialized("run");
    assert_eq!(h.set_real(&[("speed", 20.0), ("staticLoad", 55_000.0)]), fmi2OK);
    let fmu: Vec<f64> = (0..120)
        .map(|_| {
            assert_eq!(h.step(1e-4), fmi2OK);
            h.real("contactForce")
        })
        .collect();
    let mut inputs = Inputs { speed: 20.0, ..Inputs::default() };
    inputs.static_load = 55_000.0;
    let mut sim = Simulation::new(&small_parameters(), &Inputs::default()).unwrap();
    let lib: Vec<f64> = (0..120)
        .map(|_| {
            sim.advance(1e-4, &inputs).unwrap();
            sim.outputs().contact_force
        })
        .collect();
    assert_eq!(fmu.iter().map(|x| x.to_bits()).collect::<Vec<_>>(), lib.iter().map(|x| x.to_bits()).collect::<Vec<_>>());
    let mut t = 0.0;
    assert_eq!(unsafe { fmi2GetRealStatus(h.c, fmi2LastSuccessfulTime, &mut t) }, fmi2OK);
    assert!((t - 0.012).abs() < 1e-12, "{t}");
    let mut terminated = 7;
    assert_eq!(unsafe { fmi2GetBooleanStatus(h.c, fmi2Terminated, &mut terminated) }, fmi2OK);
    assert_eq!(terminated, fmi2False);
    assert!(h.messages().is_empty(), "logging off and no error: the logger is not called: {:?}", h.messages());
    assert_eq!(unsafe { fmi2Terminate(h.c) }, fmi2OK);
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

    let (c, sink, _cb) = Host::try_new("model exchange", fmi2ModelExchange, &guid(), false);
    assert!(c.is_null());
    assert!(sink.lock().unwrap()[0].3.contains("Co-Simulation"));

    let sink: Sink = Mutex::default();
    let cb = callbacks(&sink);
    unsafe {
        assert!(fmi2Instantiate(ptr::null(), fmi2CoSimulation, guid().as_ptr(), ptr::null(), &cb, 0, 0).is_null());
        assert!(sink.lock().unwrap().last().unwrap().3.contains("instanceName is NULL"));
        let name = CString::new("x").unwrap();
        assert!(fmi2Instantiate(name.as_ptr(), fmi2CoSimulation, ptr::null(), ptr::null(), &cb, 0, 0).is_null());
        assert!(fmi2Instantiate(name.as_ptr(), fmi2CoSimulation, guid().as_ptr(), ptr::null(), ptr::null(), 0, 0).is_null());
        // A NULL logger is tolerated (nothing can be logged).
        let quiet = fmi2CallbackFunctions { logger: None, ..cb };
        let c = fmi2Instantiate(name.as_ptr(), fmi2CoSimulation, guid().as_ptr(), ptr::null(), &quiet, 0, 1);
        assert!(!c.is_null());
        assert_eq!(fmi2DoStep(c, 0.0, 1e-4, 0), fmi2Error);
        fmi2FreeInstance(c);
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
    let freed = {
        let h = Host::new("freed");
        h.c
    }; // dropped: freed
    let foreign = (&mut x as *mut f64).cast::<c_void>();
    for c in [ptr::null_mut(), freed, foreign] {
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
    let h = Host::initialized("nulls");
    let speed = vr("speed");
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
    assert_eq!(h.real("speed"), 18.0);
}

#[test]
fn illegal_call_orders_are_refused_and_logged() {
    let mut h = Host::new("order");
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
        expect(&h, fmi2GetReal(h.c, &vr("speed"), 1, &mut x), "illegal call sequence: fmi2GetReal in state Instantiated");
        assert_eq!(fmi2EnterInitializationMode(h.c), fmi2OK);
        expect(&h, fmi2EnterInitializationMode(h.c), "illegal call sequence: fmi2EnterInitializationMode in state InitializationMode");
        expect(&h, fmi2SetupExperiment(h.c, 0, 0.0, 0.0, 0, 0.0), "illegal call sequence: fmi2SetupExperiment in state InitializationMode");
        expect(&h, fmi2DoStep(h.c, 0.0, 1e-4, 0), "illegal call sequence: fmi2DoStep in state InitializationMode");
        assert_eq!(fmi2ExitInitializationMode(h.c), fmi2OK);
        expect(&h, fmi2ExitInitializationMode(h.c), "illegal call sequence: fmi2ExitInitializationMode in state StepComplete");
        assert!(fmi2CancelStep(h.c) == fmi2Error && h.last().starts_with("illegal call sequence: fmi2CancelStep in state StepComplete"));
        // The refused calls changed nothing: the run goes on.
        assert_eq!(h.step(1e-4), fmi2OK);
        assert_eq!(fmi2Terminate(h.c), fmi2OK);
        expect(&h, fmi2DoStep(h.c, h.time, 1e-4, 0), "illegal call sequence: fmi2DoStep in state Terminated");
        expect(&h, h.set_real(&[("speed", 20.0)]), "illegal call sequence: fmi2SetReal in state Terminated");
        assert!(h.real("contactForce") > 0.0, "outputs readable after terminate");
        assert_eq!(fmi2Reset(h.c), fmi2OK);
        expect(&h, fmi2DoStep(h.c, 0.0, 1e-4, 0), "illegal call sequence: fmi2DoStep in state Instantiated");
    }
}

#[test]
fn unsupported_functions_return_error_with_a_reason() {
    let h = Host::initialized("unsupported");
    let (v, order) = (vr("contactForce"), 1);
    let mut x = 0.0;
    let mut status = fmi2OK;
    unsafe {
        assert_eq!(fmi2GetDirectionalDerivative(h.c, &v, 1, &v, 1, &x, &mut x), fmi2Error);
        assert!(h.last().contains("not provided"), "{}", h.last());
        assert_eq!(fmi2SetRealInputDerivatives(h.c, &vr("speed"), 1, &order, &x), fmi2Error);
        assert!(h.last().contains("not provided"));
        assert_eq!(fmi2GetRealOutputDerivatives(h.c, &v, 1, &order, &mut x), fmi2Error);
        assert!(h.last().contains("not provided"));
        assert_eq!(fmi2GetStatus(h.c, fmi2DoStepStatus, &mut status), fmi2Error);
        assert!(h.last().contains("asynchronous"));
        assert_eq!(fmi2GetIntegerStatus(h.c, 0, &mut 0), fmi2Error);
    }
}

#[test]
fn refused_steps_and_inputs_change_nothing() {
    let mut h = Host::initialized("refusals");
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
    assert_eq!(h.set_real(&[("speed", -3.0)]), fmi2Error);
    assert!(h.last().contains("speed"));
    assert_eq!(h.set_real(&[("staticLoad", f64::NAN)]), fmi2Error);
    assert_eq!(h.outputs(), before);
    assert_eq!(h.real("speed"), 18.0);

    let mut reference = Host::initialized("reference");
    reference.run(5, 1e-4);
    assert_eq!(h.run(20, 1e-4), reference.run(20, 1e-4), "the refused calls left no trace");
}

#[test]
fn invalid_parameters_fail_exit_initialization_with_the_physics_reason() {
    let h = Host::new("bad parameters");
    assert_eq!(h.set_real(&[("pad.stiffness", 0.0)]), fmi2OK, "in range of the table; the physics refuses it");
    unsafe {
        assert_eq!(fmi2EnterInitializationMode(h.c), fmi2OK);
        assert_eq!(fmi2ExitInitializationMode(h.c), fmi2Error);
    }
    let mut p = small_parameters();
    p.pad.stiffness = 0.0;
    assert_eq!(h.last(), format!("fmi2ExitInitializationMode: {}", p.validate().unwrap_err()));
    assert_eq!(h.set_real(&[("wheel.mass", -1.0)]), fmi2Error, "Error state: only reset, free, get, FMU state");
    unsafe { assert_eq!(fmi2Reset(h.c), fmi2OK) };
    assert_eq!(h.set_real(&[("wheel.mass", -1.0)]), fmi2Error);
    assert!(h.last().contains("wheel.mass = -1 is out of range"), "{}", h.last());
}

#[test]
fn fmu_states_restore_bit_for_bit_and_handles_are_checked() {
    let mut h = Host::initialized("states");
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

    // Another instance's handle, and a freed one, are refused.
    let other = Host::initialized("other");
    assert_eq!(unsafe { fmi2SetFMUstate(other.c, state) }, fmi2Error);
    assert!(other.last().contains("not an FMU state of this instance"));
    let copy = state;
    assert_eq!(unsafe { fmi2FreeFMUstate(h.c, &mut state) }, fmi2OK);
    assert!(state.is_null(), "the handle is set to NULL after freeing");
    assert_eq!(unsafe { fmi2FreeFMUstate(h.c, &mut state) }, fmi2OK, "freeing NULL is a no-op");
    assert_eq!(unsafe { fmi2FreeFMUstate(h.c, ptr::null_mut()) }, fmi2OK);
    let mut stale = copy;
    assert_eq!(unsafe { fmi2FreeFMUstate(h.c, &mut stale) }, fmi2Error, "double free refused, not performed");
    assert_eq!(unsafe { fmi2SetFMUstate(h.c, copy) }, fmi2Error);

    // A state taken before initialization goes back to Instantiated.
    let fresh = Host::new("pre-init");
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

#[test]
fn serialized_states_move_between_instances_and_bad_blobs_are_refused() {
    let mut a = Host::initialized("a");
    a.run(70, 1e-4);
    let state = a.get_state();
    let blob = a.serialize(state);
    assert_eq!(a.serialize(state), blob, "deterministic");
    let t = a.time;
    let rest = a.run(50, 1e-4);

    let mut b = Host::initialized("b");
    b.run(3, 1e-4);
    let (status, restored) = b.deserialize(&blob);
    assert_eq!(status, fmi2OK, "{:?}", b.messages());
    assert_eq!(unsafe { fmi2SetFMUstate(b.c, restored) }, fmi2OK);
    b.time = t;
    assert_eq!(b.run(50, 1e-4), rest, "the second instance continues identically");

    // Into a fresh, uninitialized instance with the same parameters: it builds the simulation.
    let mut fresh = Host::new("fresh");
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
    let c = Host::initialized("c");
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
    let d = Host::new("other parameters");
    assert_eq!(d.set_real(&[("flat.depth", 0.3e-3)]), fmi2OK);
    let (status, _) = d.deserialize(&blob);
    assert_eq!(status, fmi2Error);
    assert!(d.last().contains("different parameter set"));
}

#[test]
fn interleaved_instances_equal_their_separate_runs() {
    let run_alone = |load: f64| {
        let mut h = Host::initialized("alone");
        assert_eq!(h.set_real(&[("staticLoad", load)]), fmi2OK);
        h.run(80, 1e-4)
    };
    let (alone_a, alone_b) = (run_alone(61_128.6), run_alone(40_000.0));
    assert_ne!(alone_a, alone_b);
    let mut a = Host::initialized("A");
    let mut b = Host::initialized("B");
    assert_eq!(b.set_real(&[("staticLoad", 40_000.0)]), fmi2OK);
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

#[test]
fn instances_on_several_threads_are_independent() {
    let runs: Vec<Vec<(Vec<u64>, i32)>> = std::thread::scope(|s| {
        let handles: Vec<_> = (0..3)
            .map(|_| {
                s.spawn(|| {
                    let mut h = Host::initialized("thread");
                    h.run(60, 1e-4)
                })
            })
            .collect();
        handles.into_iter().map(|h| h.join().unwrap()).collect()
    });
    assert!(runs.windows(2).all(|w| w[0] == w[1]));
}

#[test]
fn logging_is_called_only_when_switched_on_or_for_errors() {
    let (c, sink, _cb) = Host::try_new("logging", fmi2CoSimulation, &guid(), true);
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
        assert_eq!(fmi2ExitInitializationMode(c), fmi2OK);
        assert!(sink.lock().unwrap().is_empty());
        assert_eq!(fmi2SetDebugLogging(c, fmi2True, 1, cats.as_ptr()), fmi2OK);
        let mut x = 0.0;
        assert_eq!(fmi2GetReal(c, &vr("speed"), 1, &mut x), fmi2OK);
        assert_eq!(sink.lock().unwrap().last().unwrap().2, "logCalls");
        let bad = [c"noSuchCategory".as_ptr()];
        assert_eq!(fmi2SetDebugLogging(c, fmi2True, 1, bad.as_ptr()), fmi2Error);
        assert!(sink.lock().unwrap().last().unwrap().3.contains("unknown log category"));
        fmi2FreeInstance(c);
    }
}

#[test]
fn a_panic_becomes_fatal_with_its_message_logged() {
    let h = Host::initialized("panic");
    inject_panic_for_tests();
    let mut x = 0.0;
    assert_eq!(unsafe { fmi2GetReal(h.c, &vr("speed"), 1, &mut x) }, fmi2Fatal);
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

#[test]
fn the_start_time_offsets_the_fmu_clock() {
    let h = Host::new("start time");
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
    assert!((h.real("distance") - 18.0 * 2e-4).abs() < 1e-15, "the rolled distance starts at the start time");
    let bad = Host::new("bad start");
    unsafe {
        assert_eq!(fmi2SetupExperiment(bad.c, fmi2False, 0.0, f64::NAN, fmi2False, 0.0), fmi2Error);
        assert_eq!(fmi2SetupExperiment(bad.c, fmi2False, 0.0, 1.0, fmi2True, 0.5), fmi2Error);
        assert!(bad.last().contains("stopTime"));
    }
}
