//! The 34 `extern "C"` functions of the FMI 2.0 Co-Simulation API: the only `unsafe` code of
//! the crate.
//!
//! One library serves every FMU of the registry ([`crate::fmus::FMUS`]): fmi2Instantiate picks
//! the FMU whose GUID the host passes (see [`super::fmu::select`]) and makes an instance of
//! its model; every other function drives that instance through [`DynInstance`], without
//! knowing which model it runs.
//!
//! Each function: (1) returns fmi2Error at once for a NULL or unknown `fmi2Component` (there
//! is no logger to tell; an unknown pointer is one that fmi2Instantiate did not return or that
//! was already freed, so a double fmi2FreeInstance is harmless); (2) turns the C arrays into
//! slices after checking their pointers against the lengths (`nvr = 0` needs no pointer);
//! (3) calls the safe [`Instance`] method, which checks the state machine and does the work;
//! all inside `catch_unwind`, so a panic becomes fmi2Fatal with its message logged, never an
//! unwind into the host.
//!
//! `fmi2FMUstate` handles are boxed [`SavedState`]s owned by their instance: the instance keeps
//! the set of handles it gave out, so a handle of another instance, or one already freed, is
//! refused instead of dereferenced. fmi2FreeFMUstate sets the caller's handle to NULL after
//! freeing it, and ignores a NULL handle; fmi2FreeInstance frees the handles still alive.
//!
//! # Safety
//! The host must honour the FMI 2.0 contract: arrays at least `nvr` (or `size`) long, strings
//! NUL-terminated, no concurrent calls on one instance. Everything else is checked.

#![allow(non_snake_case, clippy::missing_safety_doc)]
#![deny(unsafe_op_in_unsafe_fn)]

use std::cell::Cell;
use std::collections::{BTreeSet, HashSet};
use std::ffi::{c_char, CStr, CString};
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::ptr;
use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::Mutex;

use crate::fmi::fmu::select;
use crate::fmi::instance::{DynInstance, LogFn, SavedState};
use crate::fmi::machine::Function;
use crate::fmi::raw::*;

use fmi2Status::{fmi2Error, fmi2Fatal, fmi2OK};

/// What an `fmi2Component` points to.
struct Component {
    instance: Box<dyn DynInstance>,
    /// Addresses of the `SavedState` boxes this instance handed out and has not freed.
    states: HashSet<usize>,
}

/// Addresses of the live components (so a stale or foreign pointer is refused).
static LIVE: Mutex<BTreeSet<usize>> = Mutex::new(BTreeSet::new());

fn live() -> std::sync::MutexGuard<'static, BTreeSet<usize>> {
    LIVE.lock().unwrap_or_else(|poisoned| poisoned.into_inner())
}

/// How many instances have been freed: a thread's last check of a component ([`CHECKED`])
/// holds while this is unchanged.
static FREES: AtomicU64 = AtomicU64::new(0);

thread_local! {
    /// The component this thread last found live, and [`FREES`] then.
    static CHECKED: Cell<(usize, u64)> = const { Cell::new((0, u64::MAX)) };
}

/// Whether `c` is a live component: looked up in [`LIVE`] unless this thread found it live
/// since the last fmi2FreeInstance (a host calls one instance from one thread, call after
/// call). Measured (WheelRail4.fmu moving, fmi2DoStep and fmi2GetReal of every output, median
/// of 10 alternating runs of the best of 4 rounds of 1 s): the lock and the look-up at every
/// call took 3 % of the step.
fn is_live(c: fmi2Component) -> bool {
    let address = c as usize;
    let frees = FREES.load(Ordering::Acquire);
    if c.is_null() {
        return false;
    }
    if CHECKED.with(Cell::get) == (address, frees) {
        return true;
    }
    let live = live().contains(&address);
    if live {
        CHECKED.with(|checked| checked.set((address, frees)));
    }
    live
}

thread_local! {
    static INJECT_PANIC: Cell<bool> = const { Cell::new(false) };
}

/// Test seam: the next guarded fmi2 call on this thread panics inside its body (to test that
/// a panic becomes fmi2Fatal). Not part of the FMI interface.
#[doc(hidden)]
pub fn inject_panic_for_tests() {
    INJECT_PANIC.with(|p| p.set(true));
}

fn panic_message(payload: &(dyn std::any::Any + Send)) -> String {
    if let Some(s) = payload.downcast_ref::<&str>() {
        (*s).to_owned()
    } else if let Some(s) = payload.downcast_ref::<String>() {
        s.clone()
    } else {
        "panic with a non-string payload".to_owned()
    }
}

fn c_string(s: &str) -> CString {
    CString::new(s.replace('\0', " ")).expect("NUL bytes replaced")
}

/// Wraps the host's logger: always called as `logger(env, name, status, category, "%s", text)`.
fn make_logger(callbacks: &fmi2CallbackFunctions, name: &str) -> Option<LogFn> {
    let logger = callbacks.logger?;
    let env = callbacks.componentEnvironment;
    let name = c_string(name);
    Some(Box::new(move |status, category, message| {
        let category = c_string(category);
        let message = c_string(message);
        // SAFETY: the host gave us this function pointer for exactly this call.
        unsafe { logger(env, name.as_ptr(), status, category.as_ptr(), c"%s".as_ptr(), message.as_ptr()) }
    }))
}

/// Runs `body` on a live component, catching panics.
fn guarded(c: fmi2Component, function: Function, body: impl FnOnce(&mut Component) -> fmi2Status) -> fmi2Status {
    if !is_live(c) {
        return fmi2Error;
    }
    let component = c as *mut Component;
    let result = catch_unwind(AssertUnwindSafe(|| {
        if INJECT_PANIC.with(|p| p.replace(false)) {
            panic!("panic injected for a test in {}", function.name());
        }
        // SAFETY: `c` is a live component (fmi2Instantiate made it and nothing freed it), and
        // FMI forbids concurrent calls on one instance.
        body(unsafe { &mut *component })
    }));
    match result {
        Ok(status) => status,
        Err(payload) => {
            let message = panic_message(payload.as_ref());
            // SAFETY: as above; the body's borrow ended with the unwind.
            let component = unsafe { &mut *component };
            let _ = catch_unwind(AssertUnwindSafe(|| component.instance.fatal(function, &message)));
            fmi2Fatal
        }
    }
}

/// `n` elements at `p`, or None when `p` is NULL with `n > 0` or `n` is absurd.
unsafe fn slice_in<'a, T>(p: *const T, n: usize) -> Option<&'a [T]> {
    if n == 0 {
        return Some(&[]);
    }
    if p.is_null() || n > isize::MAX as usize / std::mem::size_of::<T>().max(1) {
        return None;
    }
    // SAFETY: non-NULL, and the host promises `n` valid elements.
    Some(unsafe { std::slice::from_raw_parts(p, n) })
}

unsafe fn slice_out<'a, T>(p: *mut T, n: usize) -> Option<&'a mut [T]> {
    if n == 0 {
        return Some(&mut []);
    }
    if p.is_null() || n > isize::MAX as usize / std::mem::size_of::<T>().max(1) {
        return None;
    }
    // SAFETY: non-NULL, and the host promises `n` writable elements.
    Some(unsafe { std::slice::from_raw_parts_mut(p, n) })
}

fn null(instance: &dyn DynInstance, function: Function, what: &str) -> fmi2Status {
    instance.refuse(function, &format!("{what} is NULL"))
}

/// Logs `<function>: <reason>` as an error through `logger` (before any instance exists).
fn refuse_without_instance(logger: &Option<LogFn>, function: Function, reason: &str) {
    if let Some(logger) = logger {
        logger(fmi2Error, "logStatusError", &format!("{}: {reason}", function.name()));
    }
}

// ---- inquiry -------------------------------------------------------------------------------

#[no_mangle]
pub unsafe extern "C" fn fmi2GetTypesPlatform() -> *const c_char {
    c"default".as_ptr()
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetVersion() -> *const c_char {
    c"2.0".as_ptr()
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SetDebugLogging(
    c: fmi2Component,
    loggingOn: fmi2Boolean,
    nCategories: usize,
    categories: *const fmi2String,
) -> fmi2Status {
    let f = Function::SetDebugLogging;
    guarded(c, f, |comp| {
        let inst = comp.instance.as_mut();
        // SAFETY: length checked against the pointer by slice_in.
        let Some(raw) = (unsafe { slice_in(categories, nCategories) }) else {
            return null(inst, f, "categories (with nCategories > 0)");
        };
        let mut names = Vec::with_capacity(raw.len());
        for &p in raw {
            if p.is_null() {
                return null(inst, f, "a category name");
            }
            // SAFETY: a non-NULL, NUL-terminated string from the host.
            match unsafe { CStr::from_ptr(p) }.to_str() {
                Ok(s) => names.push(s),
                Err(_) => return inst.refuse(f, "a category name is not UTF-8"),
            }
        }
        inst.set_debug_logging(loggingOn != fmi2False, &names)
    })
}

// ---- creation and destruction ----------------------------------------------------------------

#[no_mangle]
pub unsafe extern "C" fn fmi2Instantiate(
    instanceName: fmi2String,
    fmuType: fmi2Type,
    fmuGUID: fmi2String,
    fmuResourceLocation: fmi2String,
    functions: *const fmi2CallbackFunctions,
    visible: fmi2Boolean,
    loggingOn: fmi2Boolean,
) -> fmi2Component {
    let _ = (fmuResourceLocation, visible);
    let result = catch_unwind(AssertUnwindSafe(|| {
        if functions.is_null() {
            return ptr::null_mut();
        }
        // SAFETY: non-NULL pointer to the host's callback struct; copied at once.
        let callbacks = unsafe { *functions };
        let name = if instanceName.is_null() {
            None
        } else {
            // SAFETY: non-NULL, NUL-terminated string from the host.
            Some(unsafe { CStr::from_ptr(instanceName) }.to_string_lossy().into_owned())
        };
        let name_or_empty = name.as_deref().unwrap_or("");
        let logger = make_logger(&callbacks, name_or_empty);
        let f = Function::Instantiate;
        if name.is_none() {
            refuse_without_instance(&logger, f, "instanceName is NULL");
            return ptr::null_mut();
        }
        if fmuType != fmi2CoSimulation {
            let reason = format!("fmuType = {fmuType}: this FMU provides Co-Simulation (1) only, not Model Exchange");
            refuse_without_instance(&logger, f, &reason);
            return ptr::null_mut();
        }
        if fmuGUID.is_null() {
            refuse_without_instance(&logger, f, "fmuGUID is NULL");
            return ptr::null_mut();
        }
        // SAFETY: non-NULL, NUL-terminated string from the host.
        let given = unsafe { CStr::from_ptr(fmuGUID) }.to_string_lossy();
        let fmu = match select(crate::fmus::FMUS, &given) {
            Ok(fmu) => fmu,
            Err(reason) => {
                refuse_without_instance(&logger, f, &reason);
                return ptr::null_mut();
            }
        };
        let instance = fmu.instantiate(name_or_empty, logger, loggingOn != fmi2False);
        let component = Box::into_raw(Box::new(Component { instance, states: HashSet::new() }));
        live().insert(component as usize);
        component.cast()
    }));
    result.unwrap_or(ptr::null_mut())
}

#[no_mangle]
pub unsafe extern "C" fn fmi2FreeInstance(c: fmi2Component) {
    {
        let mut live = live();
        if c.is_null() || !live.remove(&(c as usize)) {
            return;
        }
        // Every thread's check of a component expires (while the set is still locked, so
        // that no check can pass against the set as it was).
        FREES.fetch_add(1, Ordering::Release);
    }
    let _ = catch_unwind(AssertUnwindSafe(|| {
        // SAFETY: `c` was live (made by Box::into_raw in fmi2Instantiate) and is now unlisted,
        // so nothing else can reach it.
        let component = unsafe { Box::from_raw(c as *mut Component) };
        for state in &component.states {
            // SAFETY: every listed address is a live Box<SavedState> of this instance.
            drop(unsafe { Box::from_raw(*state as *mut SavedState) });
        }
        drop(component);
    }));
}

// ---- initialization, termination, reset ------------------------------------------------------

#[no_mangle]
pub unsafe extern "C" fn fmi2SetupExperiment(
    c: fmi2Component,
    toleranceDefined: fmi2Boolean,
    tolerance: fmi2Real,
    startTime: fmi2Real,
    stopTimeDefined: fmi2Boolean,
    stopTime: fmi2Real,
) -> fmi2Status {
    guarded(c, Function::SetupExperiment, |comp| {
        comp.instance.setup_experiment(
            (toleranceDefined != fmi2False).then_some(tolerance),
            startTime,
            (stopTimeDefined != fmi2False).then_some(stopTime),
        )
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2EnterInitializationMode(c: fmi2Component) -> fmi2Status {
    guarded(c, Function::EnterInitializationMode, |comp| comp.instance.enter_initialization_mode())
}

#[no_mangle]
pub unsafe extern "C" fn fmi2ExitInitializationMode(c: fmi2Component) -> fmi2Status {
    guarded(c, Function::ExitInitializationMode, |comp| comp.instance.exit_initialization_mode())
}

#[no_mangle]
pub unsafe extern "C" fn fmi2Terminate(c: fmi2Component) -> fmi2Status {
    guarded(c, Function::Terminate, |comp| comp.instance.terminate())
}

#[no_mangle]
pub unsafe extern "C" fn fmi2Reset(c: fmi2Component) -> fmi2Status {
    guarded(c, Function::Reset, |comp| comp.instance.reset())
}

// ---- get and set -----------------------------------------------------------------------------

macro_rules! getter {
    ($name:ident, $function:ident, $ty:ty, $method:ident) => {
        #[no_mangle]
        pub unsafe extern "C" fn $name(c: fmi2Component, vr: *const fmi2ValueReference, nvr: usize, value: *mut $ty) -> fmi2Status {
            let f = Function::$function;
            guarded(c, f, |comp| {
                let inst = comp.instance.as_mut();
                // SAFETY: lengths checked against the pointers by slice_in/slice_out.
                let Some(vrs) = (unsafe { slice_in(vr, nvr) }) else { return null(inst, f, "vr (with nvr > 0)") };
                let Some(out) = (unsafe { slice_out(value, nvr) }) else { return null(inst, f, "value (with nvr > 0)") };
                inst.$method(vrs, out)
            })
        }
    };
}

macro_rules! setter {
    ($name:ident, $function:ident, $ty:ty, $method:ident) => {
        #[no_mangle]
        pub unsafe extern "C" fn $name(c: fmi2Component, vr: *const fmi2ValueReference, nvr: usize, value: *const $ty) -> fmi2Status {
            let f = Function::$function;
            guarded(c, f, |comp| {
                let inst = comp.instance.as_mut();
                // SAFETY: lengths checked against the pointers by slice_in.
                let Some(vrs) = (unsafe { slice_in(vr, nvr) }) else { return null(inst, f, "vr (with nvr > 0)") };
                let Some(values) = (unsafe { slice_in(value, nvr) }) else { return null(inst, f, "value (with nvr > 0)") };
                inst.$method(vrs, values)
            })
        }
    };
}

getter!(fmi2GetReal, GetReal, fmi2Real, get_real);
getter!(fmi2GetInteger, GetInteger, fmi2Integer, get_integer);
getter!(fmi2GetBoolean, GetBoolean, fmi2Boolean, get_boolean);
setter!(fmi2SetReal, SetReal, fmi2Real, set_real);
setter!(fmi2SetInteger, SetInteger, fmi2Integer, set_integer);
setter!(fmi2SetBoolean, SetBoolean, fmi2Boolean, set_boolean);

#[no_mangle]
pub unsafe extern "C" fn fmi2GetString(c: fmi2Component, vr: *const fmi2ValueReference, nvr: usize, value: *mut fmi2String) -> fmi2Status {
    let f = Function::GetString;
    guarded(c, f, |comp| {
        let inst = comp.instance.as_mut();
        // SAFETY: lengths checked against the pointers.
        let Some(vrs) = (unsafe { slice_in(vr, nvr) }) else { return null(inst, f, "vr (with nvr > 0)") };
        if (unsafe { slice_out(value, nvr) }).is_none() {
            return null(inst, f, "value (with nvr > 0)");
        }
        inst.get_string(vrs)
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SetString(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2String,
) -> fmi2Status {
    let f = Function::SetString;
    guarded(c, f, |comp| {
        let inst = comp.instance.as_mut();
        // SAFETY: lengths checked against the pointers.
        let Some(vrs) = (unsafe { slice_in(vr, nvr) }) else { return null(inst, f, "vr (with nvr > 0)") };
        if (unsafe { slice_in(value, nvr) }).is_none() {
            return null(inst, f, "value (with nvr > 0)");
        }
        inst.set_string(vrs)
    })
}

// ---- FMU state -------------------------------------------------------------------------------

/// The state behind a handle, if this instance gave it out and has not freed it.
fn own_state(comp: &Component, handle: fmi2FMUstate) -> Option<&SavedState> {
    if handle.is_null() || !comp.states.contains(&(handle as usize)) {
        return None;
    }
    // SAFETY: a listed handle is a live Box<SavedState> owned by this instance.
    Some(unsafe { &*(handle as *const SavedState) })
}

/// Stores `state` behind `*handle`: a new box when `*handle` is NULL, in place when it is a
/// handle of this instance (FMI 2.0: "fmi2GetFMUstate typically reuses the memory").
unsafe fn put_state(comp: &mut Component, f: Function, handle: *mut fmi2FMUstate, state: SavedState) -> fmi2Status {
    // SAFETY: `handle` was checked non-NULL by the caller.
    let existing = unsafe { *handle };
    if existing.is_null() {
        let boxed = Box::into_raw(Box::new(state));
        comp.states.insert(boxed as usize);
        // SAFETY: as above.
        unsafe { *handle = boxed.cast() };
        fmi2OK
    } else if comp.states.contains(&(existing as usize)) {
        // SAFETY: a listed handle is a live Box<SavedState> owned by this instance.
        unsafe { *(existing as *mut SavedState) = state };
        fmi2OK
    } else {
        comp.instance.refuse(f, "*FMUstate is neither NULL nor an FMU state of this instance")
    }
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetFMUstate(c: fmi2Component, FMUstate: *mut fmi2FMUstate) -> fmi2Status {
    let f = Function::GetFMUstate;
    guarded(c, f, |comp| {
        if FMUstate.is_null() {
            return null(comp.instance.as_ref(), f, "FMUstate");
        }
        if let Err(s) = comp.instance.enter(f) {
            return s;
        }
        let state = comp.instance.save();
        // SAFETY: FMUstate is non-NULL.
        unsafe { put_state(comp, f, FMUstate, state) }
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SetFMUstate(c: fmi2Component, FMUstate: fmi2FMUstate) -> fmi2Status {
    let f = Function::SetFMUstate;
    guarded(c, f, |comp| {
        if FMUstate.is_null() {
            return null(comp.instance.as_ref(), f, "FMUstate");
        }
        if own_state(comp, FMUstate).is_none() {
            if let Err(s) = comp.instance.enter(f) {
                return s;
            }
            return comp.instance.refuse(f, "not an FMU state of this instance (already freed, or from another instance)");
        }
        // SAFETY: listed (checked just above), so a live Box<SavedState> of this instance;
        // restoring reads it and does not free or replace it.
        let state = unsafe { &*(FMUstate as *const SavedState) };
        comp.instance.restore(state)
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2FreeFMUstate(c: fmi2Component, FMUstate: *mut fmi2FMUstate) -> fmi2Status {
    let f = Function::FreeFMUstate;
    guarded(c, f, |comp| {
        if let Err(s) = comp.instance.enter(f) {
            return s;
        }
        if FMUstate.is_null() {
            return fmi2OK;
        }
        // SAFETY: non-NULL pointer to the host's handle variable.
        let handle = unsafe { *FMUstate };
        if handle.is_null() {
            return fmi2OK;
        }
        if !comp.states.remove(&(handle as usize)) {
            return comp.instance.refuse(f, "not an FMU state of this instance (already freed, or from another instance)");
        }
        // SAFETY: it was listed, so it is a live Box<SavedState> of this instance; now unlisted.
        drop(unsafe { Box::from_raw(handle as *mut SavedState) });
        // SAFETY: as above.
        unsafe { *FMUstate = ptr::null_mut() };
        fmi2OK
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SerializedFMUstateSize(c: fmi2Component, FMUstate: fmi2FMUstate, size: *mut usize) -> fmi2Status {
    let f = Function::SerializedFMUstateSize;
    guarded(c, f, |comp| {
        if size.is_null() {
            return null(comp.instance.as_ref(), f, "size");
        }
        if let Err(s) = comp.instance.enter(f) {
            return s;
        }
        let Some(state) = own_state(comp, FMUstate) else {
            return comp.instance.refuse(f, "not an FMU state of this instance");
        };
        let n = match comp.instance.serialize(state) {
            Ok(bytes) => bytes.len(),
            Err(reason) => return comp.instance.refuse(f, &reason),
        };
        // SAFETY: non-NULL.
        unsafe { *size = n };
        fmi2OK
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SerializeFMUstate(
    c: fmi2Component,
    FMUstate: fmi2FMUstate,
    serializedState: *mut fmi2Byte,
    size: usize,
) -> fmi2Status {
    let f = Function::SerializeFMUstate;
    guarded(c, f, |comp| {
        if let Err(s) = comp.instance.enter(f) {
            return s;
        }
        let Some(state) = own_state(comp, FMUstate) else {
            return comp.instance.refuse(f, "not an FMU state of this instance");
        };
        let bytes = match comp.instance.serialize(state) {
            Ok(bytes) => bytes,
            Err(reason) => return comp.instance.refuse(f, &reason),
        };
        if size < bytes.len() {
            return comp
                .instance
                .refuse(f, &format!("buffer of {size} bytes is smaller than the {} bytes of fmi2SerializedFMUstateSize", bytes.len()));
        }
        // SAFETY: length checked against the pointer.
        let Some(out) = (unsafe { slice_out(serializedState.cast::<u8>(), size) }) else {
            return null(comp.instance.as_ref(), f, "serializedState");
        };
        out[..bytes.len()].copy_from_slice(&bytes);
        fmi2OK
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2DeSerializeFMUstate(
    c: fmi2Component,
    serializedState: *const fmi2Byte,
    size: usize,
    FMUstate: *mut fmi2FMUstate,
) -> fmi2Status {
    let f = Function::DeSerializeFMUstate;
    guarded(c, f, |comp| {
        if FMUstate.is_null() {
            return null(comp.instance.as_ref(), f, "FMUstate");
        }
        // SAFETY: length checked against the pointer.
        let Some(bytes) = (unsafe { slice_in(serializedState.cast::<u8>(), size) }) else {
            return null(comp.instance.as_ref(), f, "serializedState (with size > 0)");
        };
        let state = match comp.instance.deserialize(bytes) {
            Ok(state) => state,
            Err(s) => return s,
        };
        // SAFETY: FMUstate is non-NULL.
        unsafe { put_state(comp, f, FMUstate, state) }
    })
}

// ---- derivatives -------------------------------------------------------------------------------

#[no_mangle]
pub unsafe extern "C" fn fmi2GetDirectionalDerivative(
    c: fmi2Component,
    vUnknown_ref: *const fmi2ValueReference,
    nUnknown: usize,
    vKnown_ref: *const fmi2ValueReference,
    nKnown: usize,
    dvKnown: *const fmi2Real,
    dvUnknown: *mut fmi2Real,
) -> fmi2Status {
    let f = Function::GetDirectionalDerivative;
    guarded(c, f, |comp| {
        let inst = comp.instance.as_mut();
        // SAFETY: lengths checked against the pointers by slice_in/slice_out.
        let Some(unknowns) = (unsafe { slice_in(vUnknown_ref, nUnknown) }) else {
            return null(inst, f, "vUnknown_ref (with nUnknown > 0)");
        };
        let Some(knowns) = (unsafe { slice_in(vKnown_ref, nKnown) }) else { return null(inst, f, "vKnown_ref (with nKnown > 0)") };
        let Some(seed) = (unsafe { slice_in(dvKnown, nKnown) }) else { return null(inst, f, "dvKnown (with nKnown > 0)") };
        let Some(out) = (unsafe { slice_out(dvUnknown, nUnknown) }) else { return null(inst, f, "dvUnknown (with nUnknown > 0)") };
        inst.get_directional_derivative(unknowns, knowns, seed, out)
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SetRealInputDerivatives(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    order: *const fmi2Integer,
    value: *const fmi2Real,
) -> fmi2Status {
    let f = Function::SetRealInputDerivatives;
    guarded(c, f, |comp| {
        let inst = comp.instance.as_mut();
        // SAFETY: lengths checked against the pointers by slice_in.
        let Some(vrs) = (unsafe { slice_in(vr, nvr) }) else { return null(inst, f, "vr (with nvr > 0)") };
        let Some(orders) = (unsafe { slice_in(order, nvr) }) else { return null(inst, f, "order (with nvr > 0)") };
        let Some(values) = (unsafe { slice_in(value, nvr) }) else { return null(inst, f, "value (with nvr > 0)") };
        inst.set_real_input_derivatives(vrs, orders, values)
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetRealOutputDerivatives(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    order: *const fmi2Integer,
    value: *mut fmi2Real,
) -> fmi2Status {
    let f = Function::GetRealOutputDerivatives;
    guarded(c, f, |comp| {
        let inst = comp.instance.as_mut();
        // SAFETY: lengths checked against the pointers by slice_in/slice_out.
        let Some(vrs) = (unsafe { slice_in(vr, nvr) }) else { return null(inst, f, "vr (with nvr > 0)") };
        let Some(orders) = (unsafe { slice_in(order, nvr) }) else { return null(inst, f, "order (with nvr > 0)") };
        let Some(out) = (unsafe { slice_out(value, nvr) }) else { return null(inst, f, "value (with nvr > 0)") };
        inst.get_real_output_derivatives(vrs, orders, out)
    })
}

// ---- stepping ----------------------------------------------------------------------------------

#[no_mangle]
pub unsafe extern "C" fn fmi2DoStep(
    c: fmi2Component,
    currentCommunicationPoint: fmi2Real,
    communicationStepSize: fmi2Real,
    noSetFMUStatePriorToCurrentPoint: fmi2Boolean,
) -> fmi2Status {
    let _ = noSetFMUStatePriorToCurrentPoint;
    guarded(c, Function::DoStep, |comp| comp.instance.do_step(currentCommunicationPoint, communicationStepSize))
}

#[no_mangle]
pub unsafe extern "C" fn fmi2CancelStep(c: fmi2Component) -> fmi2Status {
    guarded(c, Function::CancelStep, |comp| match comp.instance.enter(Function::CancelStep) {
        Ok(()) => fmi2OK,
        Err(s) => s,
    })
}

// ---- status ------------------------------------------------------------------------------------

macro_rules! status_getter {
    ($name:ident, $function:ident, $ty:ty, $method:ident, $convert:expr) => {
        #[no_mangle]
        pub unsafe extern "C" fn $name(c: fmi2Component, s: fmi2StatusKind, value: *mut $ty) -> fmi2Status {
            let f = Function::$function;
            guarded(c, f, |comp| {
                if value.is_null() {
                    return null(comp.instance.as_ref(), f, "value");
                }
                match comp.instance.$method(s) {
                    Ok(v) => {
                        // SAFETY: non-NULL pointer to the host's variable.
                        unsafe { *value = $convert(v) };
                        fmi2OK
                    }
                    Err(status) => status,
                }
            })
        }
    };
}

status_getter!(fmi2GetStatus, GetStatus, fmi2Status, get_status, |v| v);
status_getter!(fmi2GetRealStatus, GetRealStatus, fmi2Real, get_real_status, |v| v);
status_getter!(fmi2GetIntegerStatus, GetIntegerStatus, fmi2Integer, get_integer_status, |v| v);
status_getter!(fmi2GetBooleanStatus, GetBooleanStatus, fmi2Boolean, get_boolean_status, |v: bool| fmi2Boolean::from(v));

#[no_mangle]
pub unsafe extern "C" fn fmi2GetStringStatus(c: fmi2Component, s: fmi2StatusKind, value: *mut fmi2String) -> fmi2Status {
    let f = Function::GetStringStatus;
    guarded(c, f, |comp| {
        if value.is_null() {
            return null(comp.instance.as_ref(), f, "value");
        }
        match comp.instance.get_string_status(s) {
            Ok(()) => fmi2OK,
            Err(status) => status,
        }
    })
}
