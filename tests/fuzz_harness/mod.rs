//! A fuzzer of the FMI 2.0 C API, shared by the bounded, seeded run of the test command
//! (`tests/fuzz_c_api.rs`) and the libFuzzer target (`fuzz/fuzz_targets/c_api.rs`).
//!
//! It drives the exported `extern "C"` fmi2 functions in-process as a (misbehaving) host
//! would: random call sequences in legal and illegal orders on a few instances, random value
//! references (valid and not) and values (NaN, ±inf, huge, negative, subnormal, −0), random
//! `nvr` (0, mismatched, absurd), NULL pointers wherever the API takes a pointer, random step
//! sizes and communication points (matching and not), FMU-state handles that are NULL, freed,
//! another instance's or garbage, fmi2FreeFMUstate twice on the same handle variable, random
//! bytes and mutated valid blobs to fmi2DeSerializeFMUstate, fmi2Reset at any point, and
//! instances created and freed while others run.
//!
//! After every call it checks the status against a reference model of the instance kept
//! here: the Co-Simulation state machine transcribed from the FMI 2.0.4 standard (§4.2.4,
//! independently of `src/fmi/machine.rs`), plus what the FMU documents for refused calls
//! (they return fmi2Error and leave the instance as it was; a failed
//! fmi2ExitInitializationMode goes to Error, as does a step that became non-finite, dropping the
//! run). A call that is illegal in the model's state must
//! return fmi2Error; a legal one must return the status its arguments call for (fmi2OK, or
//! fmi2Error for a bad argument), or either where only the physics can tell. Never fmi2Fatal
//! (a caught panic), fmi2Warning, fmi2Discard or fmi2Pending. Besides the status it checks that
//! every fmi2Error was logged through the host's logger with the instance's name, that a refused
//! fmi2Get* wrote nothing, that fmi2Get* returns exactly what was set, that the FMU's time moves
//! by exactly the accepted steps and not at all on a refused one, that outputs stay finite, and
//! that a state fmi2GetFMUstate hands out right after fmi2ExitInitializationMode (accepted or
//! refused) or after a step that became non-finite is taken back by fmi2SetFMUstate.
//!
//! Periodically, and at the end, a legal sequence (reset or instantiate → small track →
//! setup → initialize → 50 steps) must reproduce, bit for bit, a reference run of the model
//! through its adapter alone (`AnyFmu::run_direct`, for WheelRail `wheelrail::Simulation`'s
//! own run), on a fuzzed instance and on a fresh one; where the FMU interpolates inputs, with
//! input derivatives 0 set before every other step.
//!
//! The three derivative functions are predicted from what the FMU declares (its identity's
//! capabilities, and `AnyFmu::dependencies` for fmi2GetDirectionalDerivative), never from its
//! name: where not declared, refused; where declared, accepted exactly when the call is legal,
//! no array is NULL with a count > 0, every value reference is of the right kind (a continuous
//! Real input, a Real output; knowns Real inputs), every order is 1, every derivative or seed
//! finite, and, for the two getters, a simulation exists (not in Initialization Mode, not in
//! Error). The input derivatives are modelled, not only set to 0: the next accepted fmi2DoStep
//! ramps the inputs through it (value + rate · H) and clears them, a step whose ramp ends outside
//! an input's [min, max] is refused and keeps them, and fmi2Reset and fmi2SetFMUstate clear
//! them; fmi2Get of an input still returns the value set. Accepted getters return finite values
//! (nominal parameters), write nothing past the count (and a refused one nothing at all), and a
//! directional derivative is exactly 0 for an unknown declaring no dependency on a seeded known
//! and changes sign with the seed (where a nonlinear dependency's input sits on a bound of its
//! range the layer may refuse it, having no finite slope: see `directional_derivative`).
//!
//! A fuzzer drives one FMU of the registry (`Fuzzer::new(case, …)`); the bounded run fuzzes
//! each in turn, and the FMU's test profile (`tests/fmi_host/fmus.rs`) gives its small track,
//! its cheaper integrator and the values that count as nominal. A case with a track design
//! (tracks/NAME.toml) sets the design's values as start values in the host's preamble, before the
//! small track (which keeps its own absorbing bays), and in the legal check's reference; the
//! nominal variations of a parameter the design gives are the design value's.
//!
//! Randomness comes from a [`Source`]: a seeded generator ([`SplitMix64`]) or the fuzzer's
//! bytes ([`ByteSource`], which ends the run when exhausted).

#![allow(dead_code, clippy::too_many_lines)]

use std::cell::{Cell, RefCell};
use std::collections::{HashMap, HashSet};
use std::ffi::{c_char, c_void, CStr, CString};
use std::ptr;
use std::sync::{Mutex, OnceLock};

use wheelrail::exports::*;
use wheelrail::fmi::adapter::DependencyKind;
use wheelrail::fmi::raw::*;
use wheelrail::fmi::table::{Causality, Value, VarType, Variability, VariableInfo as Variable};

#[path = "../fmi_host/fmus.rs"]
pub mod fmus;
use fmus::Case;

use fmi2Status::{fmi2Error, fmi2OK};

// ---- randomness ------------------------------------------------------------------------------

/// Where the fuzzer's choices come from.
pub trait Source {
    fn byte(&mut self) -> u8;
    /// True once a byte source has run dry (the run then ends).
    fn exhausted(&self) -> bool {
        false
    }
}

/// SplitMix64: a small, fast, well-mixed seeded generator (no dependency).
pub struct SplitMix64 {
    state: u64,
    buffer: u64,
    left: u32,
}

impl SplitMix64 {
    pub fn new(seed: u64) -> Self {
        SplitMix64 { state: seed, buffer: 0, left: 0 }
    }
    fn next_u64(&mut self) -> u64 {
        self.state = self.state.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = self.state;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        z ^ (z >> 31)
    }
}

impl Source for SplitMix64 {
    fn byte(&mut self) -> u8 {
        if self.left == 0 {
            self.buffer = self.next_u64();
            self.left = 8;
        }
        let b = self.buffer as u8;
        self.buffer >>= 8;
        self.left -= 1;
        b
    }
}

/// The fuzzer's input, read byte by byte; zeros once exhausted.
pub struct ByteSource<'a> {
    data: &'a [u8],
    position: usize,
}

impl<'a> ByteSource<'a> {
    pub fn new(data: &'a [u8]) -> Self {
        ByteSource { data, position: 0 }
    }
}

impl Source for ByteSource<'_> {
    fn byte(&mut self) -> u8 {
        let b = self.data.get(self.position).copied().unwrap_or(0);
        self.position += 1;
        b
    }
    fn exhausted(&self) -> bool {
        self.position > self.data.len()
    }
}

/// Drawing helpers on any source.
struct Draw<'s, S: Source>(&'s mut S);

impl<S: Source> Draw<'_, S> {
    fn u64(&mut self) -> u64 {
        (0..8).fold(0u64, |acc, _| (acc << 8) | u64::from(self.0.byte()))
    }
    /// Uniform-ish in 0..n (n ≥ 1), using as few bytes as n needs.
    fn below(&mut self, n: usize) -> usize {
        if n <= 1 {
            return 0;
        }
        if n <= 256 {
            return usize::from(self.0.byte()) % n;
        }
        if n <= 65_536 {
            return (usize::from(self.0.byte()) << 8 | usize::from(self.0.byte())) % n;
        }
        (self.u64() % n as u64) as usize
    }
    /// True with probability about `p` percent.
    fn percent(&mut self, p: u8) -> bool {
        self.below(100) < usize::from(p)
    }
    fn pick<T: Copy>(&mut self, items: &[T]) -> T {
        items[self.below(items.len())]
    }
    fn unit(&mut self) -> f64 {
        (self.u64() >> 11) as f64 / (1u64 << 53) as f64
    }
}

/// Real values no host should send (and a few it may).
const SPECIAL_REALS: [f64; 18] = [
    f64::NAN,
    -f64::NAN,
    f64::INFINITY,
    f64::NEG_INFINITY,
    0.0,
    -0.0,
    f64::MIN_POSITIVE,
    5e-324,
    -5e-324,
    f64::MAX,
    -f64::MAX,
    1e300,
    -1e300,
    1e-300,
    -1.0,
    1e9,
    -1e9,
    1e-9,
];

const SPECIAL_INTEGERS: [i32; 12] = [i32::MIN, i32::MAX, -1, 0, 1, 2, 3, 7, 65, 2001, -2000, 1 << 20];

/// Value references that name no variable of WheelRail (each FMU's table keeps those that
/// name none of its variables).
const INVALID_VRS: [u32; 10] = [0, 33, 99, 105, 199, 211, 299, 1000, u32::MAX, u32::MAX - 1];

// ---- the variables, from the table (the same data as modelDescription.xml) ----------------------

/// The FMU being fuzzed: its variables and what its profile says.
struct Table {
    case: Case,
    parameters: Vec<&'static Variable>,
    inputs: Vec<&'static Variable>,
    outputs: Vec<&'static Variable>,
    all: Vec<&'static Variable>,
    /// The parameter holding the internal time step.
    vr_time_step: u32,
    /// The case's design values (empty without a design), set after every instantiation and
    /// reset, before the small track: Reals and Integers (the Enumeration `track.support` too).
    design_reals: Vec<(u32, Value)>,
    design_integers: Vec<(u32, Value)>,
    /// The small track (Integer parameters), set after every instantiation and reset.
    tiny: Vec<(u32, i32)>,
    /// The cheaper integrator (Real parameters) most instances get.
    cheap: Vec<(u32, f64)>,
    /// Every Real output.
    real_outputs: Vec<u32>,
    /// Every Real input (the knowns fmi2GetDirectionalDerivative takes).
    real_inputs: Vec<u32>,
    /// The continuous Real inputs (those fmi2SetRealInputDerivatives takes).
    continuous_inputs: Vec<u32>,
    /// What the FMU declares beyond inputs held over a step (its identity's capabilities):
    /// fmi2SetRealInputDerivatives (`canInterpolateInputs`) and fmi2GetRealOutputDerivatives
    /// (`maxOutputDerivativeOrder` 1).
    interpolates_inputs: bool,
    output_derivatives: bool,
    /// The declared direct dependencies (`AnyFmu::dependencies`), as (output, input) value
    /// references, each with whether it is nonlinear (`dependenciesKind="dependent"`);
    /// fmi2GetDirectionalDerivative is provided when there is one. Only looked up (never
    /// iterated: the run may not depend on hash order).
    dependencies: HashMap<(u32, u32), bool>,
    /// The Real outputs that declare a dependency.
    dependent_outputs: Vec<u32>,
    /// Value references that name no variable of this FMU.
    invalid_vrs: Vec<u32>,
    /// The legal check's step [s] (the default internal step).
    dt: f64,
    /// The legal check's reference (see [`reference_outputs`]).
    reference: OnceLock<Vec<Vec<u64>>>,
}

thread_local! {
    /// The FMU the fuzzer on this thread drives (set by `Fuzzer::new`).
    static CURRENT: Cell<Option<&'static Table>> = const { Cell::new(None) };
}

/// The table of the FMU the fuzzer on this thread drives.
fn table() -> &'static Table {
    CURRENT.with(Cell::get).expect("a Fuzzer sets the FMU it drives")
}

/// The table of `case`, built once per process.
fn table_of(case: Case) -> &'static Table {
    static TABLES: Mutex<Vec<&'static Table>> = Mutex::new(Vec::new());
    let mut tables = TABLES.lock().unwrap();
    let design_of = |c: &Case| c.design.map(|d| d.name);
    if let Some(t) = tables.iter().find(|t| t.case.id() == case.id() && design_of(&t.case) == design_of(&case)) {
        return t;
    }
    let design: Vec<(u32, Value)> = case.design_values().into_iter().map(|(n, v)| (case.vr(n), v)).collect();
    let (design_integers, design_reals) = design.into_iter().partition(|(_, v)| matches!(v, Value::Integer(_)));
    let variables = case.variables();
    let of = |c: Causality| variables.iter().filter(|v| v.causality == c).collect::<Vec<_>>();
    let profile = case.profile;
    let vr_time_step = case.vr(profile.time_step);
    // Dependencies are indexed by position in the FMU's variables.
    let dependencies: Vec<((u32, u32), bool)> = case
        .fmu
        .dependencies()
        .iter()
        .enumerate()
        .flat_map(|(row, inputs)| {
            inputs.iter().map(move |&(input, kind)| {
                ((variables[row].value_reference, variables[input].value_reference), kind == DependencyKind::Dependent)
            })
        })
        .collect();
    let dependent_outputs: Vec<u32> =
        case.real_outputs().into_iter().filter(|&vr| dependencies.iter().any(|&((output, _), _)| output == vr)).collect();
    let table: &'static Table = Box::leak(Box::new(Table {
        case,
        parameters: of(Causality::Parameter),
        inputs: of(Causality::Input),
        outputs: of(Causality::Output),
        all: variables.iter().collect(),
        vr_time_step,
        design_reals,
        design_integers,
        tiny: profile.tiny.iter().map(|&(n, v)| (case.vr(n), v)).collect(),
        cheap: profile.cheap.iter().map(|&(n, v)| (case.vr(n), v)).collect(),
        real_outputs: case.real_outputs(),
        real_inputs: variables
            .iter()
            .filter(|v| v.causality == Causality::Input && v.ty == VarType::Real)
            .map(|v| v.value_reference)
            .collect(),
        continuous_inputs: variables
            .iter()
            .filter(|v| v.causality == Causality::Input && v.ty == VarType::Real && v.variability == Variability::Continuous)
            .map(|v| v.value_reference)
            .collect(),
        interpolates_inputs: case.fmu.identity().capabilities.interpolates_inputs,
        output_derivatives: case.fmu.identity().capabilities.output_derivatives,
        dependencies: dependencies.iter().copied().collect(),
        dependent_outputs,
        invalid_vrs: INVALID_VRS.iter().copied().filter(|&vr| variables.iter().all(|v| v.value_reference != vr)).collect(),
        dt: case.variable(profile.time_step).start.unwrap().as_f64(),
        reference: OnceLock::new(),
    }));
    tables.push(table);
    table
}

impl Table {
    /// Whether fmi2GetDirectionalDerivative is provided (some output declares a dependency).
    fn directional(&self) -> bool {
        !self.dependencies.is_empty()
    }
}

fn variable(vr: u32) -> Option<&'static Variable> {
    table().all.iter().copied().find(|v| v.value_reference == vr)
}

/// Which fmi2Get/Set family a call is.
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
enum Family {
    Real,
    Integer,
    Boolean,
}

fn family_accepts(family: Family, ty: VarType) -> bool {
    matches!(
        (family, ty),
        (Family::Real, VarType::Real)
            | (Family::Integer, VarType::Integer)
            | (Family::Integer, VarType::Enumeration(_))
            | (Family::Boolean, VarType::Boolean)
    )
}

// Every fuzzed instance uses its FMU's small track (the profile's `tiny`: instantiation then
// costs microseconds, not the default track's 40 ms eigendecomposition), and most the cheaper
// integrator (the profile's `cheap`, for `cheap_percent` of the instances; WheelRail: the
// sparse Newmark integrator, whose building takes ~20 µs against ~0.5 ms for the modal
// integrator's eigendecomposition even on the small track). The rest keep the defaults.

/// Steps of the legal check run.
pub const CHECK_STEPS: usize = 50;

/// The reference: the model through its adapter alone with the case's design on the small
/// track, start inputs, CHECK_STEPS steps of Δt: the bits of every Real output after each step.
fn reference_outputs(t: &'static Table) -> &'static [Vec<u64>] {
    t.reference.get_or_init(|| {
        let mut settings = t.case.design_values();
        settings.extend(t.case.profile.tiny.iter().map(|&(n, v)| (n, Value::Integer(v))));
        let rows = t.case.fmu.run_direct(&settings, &[], t.dt, CHECK_STEPS).expect("the small track runs");
        rows[1..]
            .iter()
            .map(|row| row.iter().filter_map(|v| if let Value::Real(x) = v { Some(x.to_bits()) } else { None }).collect())
            .collect()
    })
}

// ---- the reference state machine (FMI 2.0.4 §4.2.4, Co-Simulation) ---------------------------

/// States of the standard's Co-Simulation state machine that a synchronous FMU can be in
/// (StepInProgress needs an asynchronous fmi2DoStep; StepFailed and StepCanceled follow a
/// step that returned fmi2Discard or was canceled, which this FMU's steps never are).
#[derive(Clone, Copy, PartialEq, Eq, Debug, Hash)]
enum St {
    Instantiated,
    InitializationMode,
    StepComplete,
    Terminated,
    Error,
    Fatal,
}

/// The functions, for the table below and the statistics.
#[derive(Clone, Copy, PartialEq, Eq, Debug, Hash)]
enum F {
    GetTypesPlatform,
    GetVersion,
    SetDebugLogging,
    Instantiate,
    FreeInstance,
    SetupExperiment,
    EnterInitializationMode,
    ExitInitializationMode,
    Terminate,
    Reset,
    GetReal,
    GetInteger,
    GetBoolean,
    GetString,
    SetReal,
    SetInteger,
    SetBoolean,
    SetString,
    GetFMUstate,
    SetFMUstate,
    FreeFMUstate,
    SerializedFMUstateSize,
    SerializeFMUstate,
    DeSerializeFMUstate,
    GetDirectionalDerivative,
    SetRealInputDerivatives,
    GetRealOutputDerivatives,
    DoStep,
    CancelStep,
    GetStatus,
    GetRealStatus,
    GetIntegerStatus,
    GetBooleanStatus,
    GetStringStatus,
}

const ALL_FUNCTIONS: [F; 34] = [
    F::GetTypesPlatform,
    F::GetVersion,
    F::SetDebugLogging,
    F::Instantiate,
    F::FreeInstance,
    F::SetupExperiment,
    F::EnterInitializationMode,
    F::ExitInitializationMode,
    F::Terminate,
    F::Reset,
    F::GetReal,
    F::GetInteger,
    F::GetBoolean,
    F::GetString,
    F::SetReal,
    F::SetInteger,
    F::SetBoolean,
    F::SetString,
    F::GetFMUstate,
    F::SetFMUstate,
    F::FreeFMUstate,
    F::SerializedFMUstateSize,
    F::SerializeFMUstate,
    F::DeSerializeFMUstate,
    F::GetDirectionalDerivative,
    F::SetRealInputDerivatives,
    F::GetRealOutputDerivatives,
    F::DoStep,
    F::CancelStep,
    F::GetStatus,
    F::GetRealStatus,
    F::GetIntegerStatus,
    F::GetBooleanStatus,
    F::GetStringStatus,
];

/// Whether the standard allows `f` in state `s`. Transcribed from the table of FMI 2.0.4
/// §4.2.4 (columns instantiated, initialization mode, stepComplete, stepFailed, stepCanceled,
/// terminated, error, fatal); stepInProgress, stepFailed and stepCanceled are unreachable here.
fn legal(f: F, s: St) -> bool {
    use St::*;
    match f {
        F::GetTypesPlatform | F::GetVersion => true,
        // fmi2FreeInstance: the standard excludes Fatal; the FMU allows it (documented) so a
        // host can always release the memory. It returns nothing, so there is nothing to check.
        F::FreeInstance => true,
        F::Instantiate => false,
        F::SetDebugLogging | F::Reset => s != Fatal,
        F::SetupExperiment | F::EnterInitializationMode => s == Instantiated,
        F::ExitInitializationMode => s == InitializationMode,
        F::Terminate => s == StepComplete,
        F::GetReal | F::GetInteger | F::GetBoolean | F::GetString | F::GetDirectionalDerivative => {
            matches!(s, InitializationMode | StepComplete | Terminated | Error)
        }
        F::SetReal | F::SetInteger | F::SetBoolean | F::SetString | F::SetRealInputDerivatives => {
            matches!(s, Instantiated | InitializationMode | StepComplete)
        }
        F::GetFMUstate | F::SetFMUstate | F::FreeFMUstate | F::SerializedFMUstateSize | F::SerializeFMUstate | F::DeSerializeFMUstate => {
            s != Fatal
        }
        F::GetRealOutputDerivatives => matches!(s, StepComplete | Terminated | Error),
        F::DoStep => s == StepComplete,
        F::CancelStep => false, // only in StepInProgress
        F::GetStatus | F::GetRealStatus | F::GetIntegerStatus | F::GetBooleanStatus | F::GetStringStatus => {
            matches!(s, StepComplete | Terminated)
        }
    }
}

/// What a call must return.
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
enum Expect {
    Ok,
    Error,
    /// fmi2OK or fmi2Error: only the physics can tell (e.g. wild but in-range parameters).
    Either,
}

// ---- the host side of one instance -----------------------------------------------------------

/// What the logger saw for one instance.
#[derive(Default)]
struct Sink {
    /// Instance name as the FMU should report it.
    name: String,
    errors: u64,
    messages: u64,
    last: String,
    problems: Vec<String>,
}

unsafe extern "C" fn logger(
    env: fmi2ComponentEnvironment,
    name: fmi2String,
    status: fmi2Status,
    category: fmi2String,
    format: fmi2String,
    message: fmi2String,
) {
    let text = |p: *const c_char| {
        if p.is_null() {
            None
        } else {
            Some(unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned())
        }
    };
    let sink = unsafe { &*(env as *const RefCell<Sink>) };
    let mut sink = sink.borrow_mut();
    sink.messages += 1;
    let (name, category, format, message) = (text(name), text(category), text(format), text(message));
    if format.as_deref() != Some("%s") {
        sink.problems.push(format!("logger called with format {format:?}"));
    }
    if name.as_deref() != Some(sink.name.as_str()) {
        let expected = sink.name.clone();
        sink.problems.push(format!("logger called with instance name {name:?}, not {expected:?}"));
    }
    let known = ["logStatusError", "logStatusWarning", "logCalls", "logEvents"];
    if !category.as_deref().is_some_and(|c| known.contains(&c)) {
        sink.problems.push(format!("logger called with category {category:?}"));
    }
    if !matches!(status, fmi2Status::fmi2OK | fmi2Status::fmi2Warning | fmi2Status::fmi2Error | fmi2Status::fmi2Fatal) {
        sink.problems.push(format!("logger called with status {status:?}"));
    }
    if status >= fmi2Error {
        sink.errors += 1;
        if message.as_deref().is_none_or(str::is_empty) {
            sink.problems.push("an error was logged without a message".into());
        }
    }
    sink.last = message.unwrap_or_default();
}

fn callbacks(sink: &RefCell<Sink>, with_logger: bool) -> fmi2CallbackFunctions {
    type Fixed = unsafe extern "C" fn(fmi2ComponentEnvironment, fmi2String, fmi2Status, fmi2String, fmi2String, fmi2String);
    let fixed: Fixed = logger;
    fmi2CallbackFunctions {
        // The logger is declared with the six arguments the FMU always passes ("%s", message)
        // instead of `...` (Rust cannot define variadic functions); identical on the x86-64 and
        // AArch64 C ABIs. See tests/fmi_abi.rs.
        logger:
            with_logger.then(|| unsafe {
                std::mem::transmute::<
                    Fixed,
                    unsafe extern "C" fn(fmi2ComponentEnvironment, fmi2String, fmi2Status, fmi2String, fmi2String, ...),
                >(fixed)
            }),
        allocateMemory: None,
        freeMemory: None,
        stepFinished: None,
        componentEnvironment: sink as *const RefCell<Sink> as *mut c_void,
    }
}

/// The model of one instance: what the FMU must hold if it behaves as documented.
#[derive(Clone, Debug)]
struct Model {
    state: St,
    /// Parameter values as the FMU must hold them, parallel to `table().parameters`.
    parameters: Vec<Value>,
    /// Input values, parallel to `table().inputs`.
    inputs: Vec<f64>,
    start_time: f64,
    /// The FMU's time as last read with fmi2GetRealStatus (or known from initialization) [s].
    time: f64,
    /// The host's own time, summed t += H as many hosts do [s].
    host_time: f64,
    /// Every parameter is a start value or one of a few moderate variations (and the track
    /// small): initialization and steps must succeed and outputs stay finite.
    nominal: bool,
    /// A simulation exists (after a successful fmi2ExitInitializationMode).
    simulated: bool,
    /// Input derivatives set for the next step [unit/s], parallel to `table().inputs` (0: none):
    /// the next accepted fmi2DoStep ramps the inputs by them and clears them, as do fmi2Reset
    /// and fmi2SetFMUstate.
    rates: Vec<f64>,
}

impl Model {
    fn fresh() -> Model {
        Model {
            state: St::Instantiated,
            parameters: table().parameters.iter().map(|v| v.start.unwrap()).collect(),
            inputs: table().inputs.iter().map(|v| v.start.unwrap().as_f64()).collect(),
            start_time: 0.0,
            time: 0.0,
            host_time: 0.0,
            nominal: true,
            simulated: false,
            rates: vec![0.0; table().inputs.len()],
        }
    }

    /// Whether some input derivative is set (the next step ramps).
    fn ramps(&self) -> bool {
        self.rates.iter().any(|&r| r != 0.0)
    }

    /// Whether the inputs, ramped by their derivatives through a step of `h` [s], end inside
    /// their [min, max]: the FMU's own arithmetic (value + rate · h) and check.
    fn ramp_in_range(&self, h: f64) -> bool {
        table().inputs.iter().zip(&self.inputs).zip(&self.rates).all(|((v, &u), &rate)| {
            let end = u + rate * h;
            end.is_finite() && !v.min.is_some_and(|min| end < min) && !v.max.is_some_and(|max| end > max)
        })
    }

    fn time_step(&self) -> f64 {
        let i = table().parameters.iter().position(|v| v.value_reference == table().vr_time_step).unwrap();
        self.parameters[i].as_f64()
    }

    fn parameter_bits(&self) -> Vec<(u8, u64)> {
        self.parameters
            .iter()
            .map(|v| match v {
                Value::Real(x) => (0, x.to_bits()),
                Value::Integer(i) => (1, *i as u32 as u64),
                Value::Boolean(b) => (2, u64::from(*b)),
            })
            .collect()
    }
}

/// One live instance and what the host keeps about it.
struct Inst {
    c: fmi2Component,
    sink: Box<RefCell<Sink>>,
    _callbacks: Box<fmi2CallbackFunctions>,
    has_logger: bool,
    /// The cheaper integrator (the profile's `cheap`) applied after every instantiation and reset.
    sparse: bool,
    model: Model,
    /// Host variables holding fmi2FMUstate handles (NULL or not).
    slots: Vec<fmi2FMUstate>,
    /// Handles of this instance that the FMU must consider alive, with the model each holds
    /// (None: a forged blob the FMU accepted, content unknown).
    live_states: Handles,
    /// Blobs serialized from this instance, with the model they hold.
    blobs: Vec<(Vec<u8>, Model)>,
}

/// The FMU states an instance holds, in the order they were made. (A `HashMap` here made the
/// run depend on its random iteration order: the same seed picked different handles.)
#[derive(Default)]
struct Handles(Vec<(usize, Option<Model>)>);

impl Handles {
    fn get(&self, h: &usize) -> Option<&Option<Model>> {
        self.0.iter().find(|(k, _)| k == h).map(|(_, m)| m)
    }
    fn insert(&mut self, h: usize, content: Option<Model>) {
        match self.0.iter_mut().find(|(k, _)| *k == h) {
            Some(entry) => entry.1 = content,
            None => self.0.push((h, content)),
        }
    }
    fn remove(&mut self, h: &usize) {
        self.0.retain(|(k, _)| k != h);
    }
    fn keys(&self) -> impl Iterator<Item = &usize> + '_ {
        self.0.iter().map(|(k, _)| k)
    }
    fn len(&self) -> usize {
        self.0.len()
    }
}

/// Which `fmi2Component` a call goes to.
#[derive(Clone, Copy)]
enum Target {
    Live(usize),
    /// NULL, a freed instance, or a pointer no fmi2Instantiate returned.
    Bad(fmi2Component),
}

/// Call and outcome counts of a run.
#[derive(Debug, Clone)]
pub struct Stats {
    pub sequences: u64,
    pub calls: u64,
    pub checks: u64,
    pub instances_created: u64,
    /// Calls by function (index of ALL_FUNCTIONS) and status (OK … Pending).
    pub outcomes: [[u64; 6]; 34],
    /// Calls started in each model state (Instantiated … Fatal).
    pub states_visited: [u64; 6],
    /// Observations that are not failures (e.g. wild parameters giving non-finite outputs).
    pub notes: HashMap<String, u64>,
    /// FNV-1a digest of the sequence of (function, status) of the checked calls.
    pub digest: u64,
    /// Accepted fmi2DoStep calls whose inputs ramped (input derivatives set), and steps the
    /// model expected refused because a ramp left an input's range.
    pub ramped_steps: u64,
    pub ramps_refused: u64,
}

impl Default for Stats {
    fn default() -> Self {
        Stats {
            sequences: 0,
            calls: 0,
            checks: 0,
            instances_created: 0,
            outcomes: [[0; 6]; 34],
            states_visited: [0; 6],
            notes: HashMap::new(),
            digest: 0xcbf2_9ce4_8422_2325,
            ramped_steps: 0,
            ramps_refused: 0,
        }
    }
}

impl Stats {
    /// The calls of the function called `name` (e.g. "fmi2DoStep") by status (OK … Pending).
    ///
    /// # Panics
    /// When no fmi2 function has that name.
    pub fn outcome(&self, name: &str) -> [u64; 6] {
        let f = ALL_FUNCTIONS.iter().position(|f| format!("fmi2{f:?}") == name).unwrap_or_else(|| panic!("no function {name}"));
        self.outcomes[f]
    }

    pub fn summary(&self) -> String {
        let mut s = format!(
            "{} sequences, {} fmi2 calls, {} legal check runs, {} instances created; digest {:016x}\n",
            self.sequences, self.calls, self.checks, self.instances_created, self.digest
        );
        s.push_str("calls by function: OK / Warning / Discard / Error / Fatal / Pending\n");
        for (f, c) in ALL_FUNCTIONS.iter().zip(&self.outcomes) {
            let name = format!("fmi2{f:?}");
            s.push_str(&format!("  {name:32} {:>8} {:>3} {:>3} {:>8} {:>3} {:>3}\n", c[0], c[1], c[2], c[3], c[4], c[5]));
        }
        s.push_str(&format!("ramped steps accepted {}, refused for a ramp out of range {}\n", self.ramped_steps, self.ramps_refused));
        let names = ["Instantiated", "InitializationMode", "StepComplete", "Terminated", "Error", "Fatal"];
        let states: Vec<String> = names.iter().zip(self.states_visited).map(|(n, c)| format!("{n} {c}")).collect();
        s.push_str(&format!("sequence calls begun per model state: {}\n", states.join(", ")));
        let mut notes: Vec<_> = self.notes.iter().collect();
        notes.sort();
        for (n, c) in notes {
            s.push_str(&format!("note: {n}: {c}\n"));
        }
        s
    }
}

/// The fuzzer: a few instances, their models, and the checks.
pub struct Fuzzer<S: Source> {
    source: S,
    pool: Vec<Inst>,
    /// Pointers of freed instances (for calls on a stale fmi2Component).
    dead: Vec<fmi2Component>,
    /// Addresses of FMU states freed (directly or with their instance): stale copies.
    stale_states: Vec<fmi2FMUstate>,
    /// Memory no fmi2Instantiate/fmi2GetFMUstate returned (a "garbage" pointer).
    garbage: Box<[u64; 16]>,
    /// Failures found (the run stops at the first when `stop_at_first`).
    pub failures: Vec<String>,
    pub stop_at_first: bool,
    pub stats: Stats,
    /// The last calls, for a failure's report.
    trace: Vec<String>,
    trace_on: bool,
    max_instances: usize,
}

const TRACE_LEN: usize = 40;

impl<S: Source> Fuzzer<S> {
    /// A fuzzer of the FMU of `case` (on this thread, until the next `Fuzzer::new`).
    pub fn new(case: Case, source: S) -> Self {
        CURRENT.with(|c| c.set(Some(table_of(case))));
        Fuzzer {
            source,
            pool: Vec::new(),
            dead: Vec::new(),
            stale_states: Vec::new(),
            garbage: Box::new([0xdead_beef; 16]),
            failures: Vec::new(),
            stop_at_first: false,
            stats: Stats::default(),
            trace: Vec::new(),
            trace_on: true,
            max_instances: 3,
        }
    }

    fn d(&mut self) -> Draw<'_, S> {
        Draw(&mut self.source)
    }

    pub fn exhausted(&self) -> bool {
        self.source.exhausted()
    }

    fn note(&mut self, what: &str) {
        *self.stats.notes.entry(what.to_owned()).or_default() += 1;
    }

    fn log_call(&mut self, text: impl FnOnce() -> String) {
        if self.trace_on {
            if self.trace.len() == TRACE_LEN {
                self.trace.remove(0);
            }
            self.trace.push(text());
        }
    }

    fn fail(&mut self, message: String) {
        let report = format!("{message}\n  last calls (oldest first):\n    {}", self.trace.join("\n    "));
        if self.stop_at_first {
            panic!("fuzz failure: {report}");
        }
        if self.failures.len() < 20 {
            self.failures.push(report);
        }
    }

    fn count(&mut self, f: F, status: fmi2Status) {
        self.stats.calls += 1;
        self.stats.outcomes[f as usize][(status as usize).min(5)] += 1;
        // FNV-1a over (function, status), call by call: two runs agree only if they made the
        // same calls with the same outcomes in the same order.
        for byte in [f as u8, status as u8] {
            self.stats.digest = (self.stats.digest ^ u64::from(byte)).wrapping_mul(0x0100_0000_01b3);
        }
    }

    /// Checks a status against the expectation, and that errors were logged.
    fn check(&mut self, target: Target, f: F, status: fmi2Status, expect: Expect, errors_before: u64, context: &str) {
        self.count(f, status);
        let ok = match expect {
            Expect::Ok => status == fmi2OK,
            Expect::Error => status == fmi2Error,
            Expect::Either => status == fmi2OK || status == fmi2Error,
        };
        if !ok {
            let state = match target {
                Target::Live(i) => format!("{:?}", self.pool[i].model.state),
                Target::Bad(_) => "no instance".into(),
            };
            let last = match target {
                Target::Live(i) => self.pool[i].sink.borrow().last.clone(),
                Target::Bad(_) => String::new(),
            };
            self.fail(format!("fmi2{f:?} returned {status:?}, expected {expect:?} (model state {state}; {context}); last log: {last}"));
        }
        if let Target::Live(i) = target {
            let inst = &self.pool[i];
            let problems: Vec<String> = inst.sink.borrow_mut().problems.drain(..).collect();
            let errors = inst.sink.borrow().errors;
            if status >= fmi2Error && inst.has_logger && errors == errors_before {
                self.fail(format!("fmi2{f:?} returned {status:?} without logging a reason"));
            }
            for p in problems {
                self.fail(p);
            }
            if status == fmi2Status::fmi2Fatal {
                self.pool[i].model.state = St::Fatal;
            }
        }
    }

    fn errors(&self, target: Target) -> u64 {
        match target {
            Target::Live(i) => self.pool[i].sink.borrow().errors,
            Target::Bad(_) => 0,
        }
    }

    fn c(&self, target: Target) -> fmi2Component {
        match target {
            Target::Live(i) => self.pool[i].c,
            Target::Bad(c) => c,
        }
    }

    fn model(&self, target: Target) -> Option<&Model> {
        match target {
            Target::Live(i) => Some(&self.pool[i].model),
            Target::Bad(_) => None,
        }
    }

    /// Expect for a call of `f` on `target`: Error when there is no instance or the call is
    /// illegal in the model's state, else `legal_expect`.
    fn gate(&self, target: Target, f: F, legal_expect: Expect) -> Expect {
        match self.model(target) {
            Some(m) if legal(f, m.state) => legal_expect,
            _ => Expect::Error,
        }
    }

    // ---- instances -----------------------------------------------------------------------

    /// fmi2Instantiate with random (sometimes bad) arguments; a new instance joins the pool
    /// (and gets the small track) when there is room, else it is freed at once.
    fn instantiate(&mut self, chaos: bool) -> Option<usize> {
        let guid = CString::new(table().case.fmu.guid()).unwrap();
        let wrong_guid = CString::new("{00000000-0000-0000-0000-000000000000}").unwrap();
        let names: [&[u8]; 6] = [b"fuzz", b"", b"instance \xff\xfe not utf-8", b"a", b"fuzz 2", b"%s%n%s"];
        let name_bytes = names[self.d().below(names.len())];
        let name = CString::new(name_bytes).unwrap();
        let null_name = chaos && self.d().percent(10);
        let fmu_type = if chaos && self.d().percent(10) { self.d().pick(&[0, 2, -1, i32::MAX]) } else { fmi2CoSimulation };
        let guid_choice = if chaos { self.d().below(12) } else { 0 };
        let guid_ptr = match guid_choice {
            10 => wrong_guid.as_ptr(),
            11 => ptr::null(),
            _ => guid.as_ptr(),
        };
        let null_functions = chaos && self.d().percent(5);
        let has_logger = !self.d().percent(10);
        let logging_on = self.d().percent(10);
        // A NULL instanceName is reported (and refused) under the name "".
        let reported = if null_name { String::new() } else { String::from_utf8_lossy(name_bytes).into_owned() };
        let sink = Box::new(RefCell::new(Sink { name: reported, ..Sink::default() }));
        let cb = Box::new(callbacks(&sink, has_logger));
        let resources = c"file:///nowhere";
        let c = unsafe {
            fmi2Instantiate(
                if null_name { ptr::null() } else { name.as_ptr() },
                fmu_type,
                guid_ptr,
                if self.d().percent(50) { resources.as_ptr() } else { ptr::null() },
                if null_functions { ptr::null() } else { &*cb },
                fmi2Boolean::from(self.d().percent(50)),
                fmi2Boolean::from(logging_on),
            )
        };
        self.stats.calls += 1;
        let should_work = !null_name && fmu_type == fmi2CoSimulation && guid_choice < 10 && !null_functions;
        self.log_call(|| {
            format!("fmi2Instantiate(name={null_name}, type={fmu_type}, guid={guid_choice}, functions null={null_functions}) -> {c:?}")
        });
        let status = if c.is_null() { fmi2Error } else { fmi2OK };
        self.stats.outcomes[F::Instantiate as usize][status as usize] += 1;
        if c.is_null() == should_work {
            self.fail(format!("fmi2Instantiate returned {c:?}; expected {}", if should_work { "an instance" } else { "NULL" }));
        }
        let problems: Vec<String> = sink.borrow_mut().problems.drain(..).collect();
        for p in problems {
            self.fail(p);
        }
        if !should_work && has_logger && !null_functions && sink.borrow().errors == 0 {
            self.fail("fmi2Instantiate refused without logging a reason".into());
        }
        if c.is_null() {
            return None;
        }
        self.stats.instances_created += 1;
        if self.pool.iter().any(|i| i.c == c) {
            self.fail("fmi2Instantiate returned the pointer of a live instance".into());
        }
        let sparse = self.d().percent(table().case.profile.cheap_percent);
        let inst = Inst {
            c,
            sink,
            _callbacks: cb,
            has_logger,
            sparse,
            model: Model::fresh(),
            slots: vec![ptr::null_mut(); 3],
            live_states: Handles::default(),
            blobs: Vec::new(),
        };
        if self.pool.len() >= self.max_instances {
            unsafe { fmi2FreeInstance(c) };
            self.push_dead(c);
            return None;
        }
        self.pool.push(inst);
        let i = self.pool.len() - 1;
        self.small_track(i);
        Some(i)
    }

    /// The host's usual preamble: the case's design values, the small track and the instance's
    /// Newmark profile (legal in Instantiated).
    fn small_track(&mut self, i: usize) {
        let t = table();
        if !t.design_integers.is_empty() {
            self.preset(i, F::SetInteger, &t.design_integers, "design");
        }
        if !t.design_reals.is_empty() {
            self.preset(i, F::SetReal, &t.design_reals, "design");
        }
        // (An FMU without a mesh gets an empty fmi2SetInteger, nvr = 0.)
        let tiny: Vec<(u32, Value)> = t.tiny.iter().map(|&(vr, v)| (vr, Value::Integer(v))).collect();
        self.preset(i, F::SetInteger, &tiny, "small track");
        if self.pool[i].sparse && !t.cheap.is_empty() {
            let cheap: Vec<(u32, Value)> = t.cheap.iter().map(|&(vr, x)| (vr, Value::Real(x))).collect();
            self.preset(i, F::SetReal, &cheap, "sparse profile");
        }
    }

    /// One fmi2SetInteger or fmi2SetReal (`f`) of parameter values of the host's preamble on
    /// instance `i`, checked, and kept in its model when accepted.
    fn preset(&mut self, i: usize, f: F, values: &[(u32, Value)], what: &str) {
        let t = table();
        let integer = f == F::SetInteger;
        let vrs: Vec<u32> = values.iter().map(|&(vr, _)| vr).collect();
        let target = Target::Live(i);
        let before = self.errors(target);
        let status = if integer {
            let xs: Vec<i32> =
                values.iter().map(|&(_, v)| if let Value::Integer(k) = v { k } else { unreachable!("{what}: {v:?}") }).collect();
            unsafe { fmi2SetInteger(self.pool[i].c, vrs.as_ptr(), vrs.len(), xs.as_ptr()) }
        } else {
            let xs: Vec<f64> = values.iter().map(|&(_, v)| v.as_f64()).collect();
            unsafe { fmi2SetReal(self.pool[i].c, vrs.as_ptr(), vrs.len(), xs.as_ptr()) }
        };
        self.log_call(|| format!("fmi2{f:?}({what})"));
        let expect = self.gate(target, f, Expect::Ok);
        self.check(target, f, status, expect, before, what);
        if status == fmi2OK {
            for &(vr, value) in values {
                let k = t.parameters.iter().position(|v| v.value_reference == vr).unwrap();
                self.pool[i].model.parameters[k] = value;
            }
        }
    }

    fn free_instance(&mut self, i: usize) {
        let inst = self.pool.remove(i);
        unsafe { fmi2FreeInstance(inst.c) };
        self.stats.calls += 1;
        self.stats.outcomes[F::FreeInstance as usize][0] += 1;
        self.log_call(|| "fmi2FreeInstance".into());
        self.push_dead(inst.c);
        for &h in inst.live_states.keys() {
            self.push_stale(h as fmi2FMUstate);
        }
    }

    fn push_dead(&mut self, c: fmi2Component) {
        self.dead.push(c);
        if self.dead.len() > 8 {
            self.dead.remove(0);
        }
    }

    fn push_stale(&mut self, h: fmi2FMUstate) {
        self.stale_states.push(h);
        if self.stale_states.len() > 16 {
            self.stale_states.remove(0);
        }
    }

    /// A host that lost track of FMU states (overwrote the only variable holding one) still
    /// owns them; it frees the ones it no longer references once there are many.
    fn release_lost_states(&mut self, i: usize) {
        if self.pool[i].live_states.len() <= 12 || self.pool[i].model.state == St::Fatal {
            return;
        }
        let referenced: HashSet<usize> = self.pool[i].slots.iter().map(|&h| h as usize).collect();
        let lost: Vec<usize> = self.pool[i].live_states.keys().copied().filter(|h| !referenced.contains(h)).collect();
        let target = Target::Live(i);
        for h in lost {
            let mut handle = h as fmi2FMUstate;
            let before = self.errors(target);
            let status = unsafe { fmi2FreeFMUstate(self.pool[i].c, &mut handle) };
            self.log_call(|| format!("fmi2FreeFMUstate({h:#x}) (lost handle) -> {status:?}"));
            self.check(target, F::FreeFMUstate, status, Expect::Ok, before, "free a lost handle");
            if !handle.is_null() {
                self.fail("fmi2FreeFMUstate did not set the handle to NULL".into());
            }
            self.pool[i].live_states.remove(&h);
            self.push_stale(h as fmi2FMUstate);
        }
    }

    /// A component for the next call: mostly instance `i`, sometimes another, NULL, a freed
    /// one or garbage.
    fn target(&mut self, i: usize) -> Target {
        match self.d().below(100) {
            0..=89 => Target::Live(i),
            90..=93 if self.pool.len() > 1 => Target::Live({
                let n = self.pool.len();
                self.d().below(n)
            }),
            94..=95 => Target::Bad(ptr::null_mut()),
            96..=97 if !self.dead.is_empty() => {
                // The draw must not depend on where the allocator put things (the same seed must
                // make the same calls): a freed pointer that a live instance now has is
                // replaced by the garbage pointer (refused alike) rather than filtered out.
                let n = self.dead.len();
                let k = self.d().below(n);
                let c = self.dead[k];
                if self.pool.iter().any(|inst| inst.c == c) {
                    Target::Bad(self.garbage.as_mut_ptr().cast())
                } else {
                    Target::Bad(c)
                }
            }
            96..=97 => Target::Bad(ptr::null_mut()),
            _ => Target::Bad(self.garbage.as_mut_ptr().cast()),
        }
    }

    // ---- one run ---------------------------------------------------------------------------

    /// One sequence: a handful of calls on one instance (created if needed), legal-biased or
    /// random. Returns false once the source is exhausted.
    pub fn sequence(&mut self) -> bool {
        if self.exhausted() {
            return false;
        }
        self.stats.sequences += 1;
        let start = self.d().below(100);
        let i = if self.pool.is_empty() || start < 2 {
            if self.pool.len() >= self.max_instances {
                let n = self.pool.len();
                let victim = self.d().below(n);
                self.free_instance(victim);
            }
            match self.instantiate(start == 1) {
                Some(i) => i,
                None => return !self.exhausted(),
            }
        } else {
            let n = self.pool.len();
            self.d().below(n)
        };
        if (2..25).contains(&start) {
            self.reset(i);
        }
        self.release_lost_states(i);
        let length = 1 + self.d().below(24);
        let mut i = i;
        for _ in 0..length {
            if self.exhausted() || i >= self.pool.len() {
                break;
            }
            let guided = self.d().percent(55);
            let state = self.pool[i].model.state;
            self.stats.states_visited[state as usize] += 1;
            let f = if guided { self.guided(i) } else { ALL_FUNCTIONS[self.d().below(ALL_FUNCTIONS.len())] };
            self.call(i, f, guided);
            if self.failures.len() >= 20 {
                return false;
            }
            // A freed instance leaves the pool: go on with another one.
            if i >= self.pool.len() {
                if self.pool.is_empty() {
                    break;
                }
                i = self.pool.len() - 1;
            }
        }
        !self.exhausted()
    }

    /// The next call a well-behaved host would make in the model's state.
    fn guided(&mut self, i: usize) -> F {
        let r = self.d().below(100);
        match self.pool[i].model.state {
            St::Instantiated => match r {
                0..=2 if table().interpolates_inputs => F::SetRealInputDerivatives,
                0..=29 => F::SetReal,
                30..=44 => F::SetupExperiment,
                45..=54 => F::GetFMUstate,
                _ => F::EnterInitializationMode,
            },
            St::InitializationMode => match r {
                0..=2 if table().interpolates_inputs => F::SetRealInputDerivatives,
                0..=24 => F::SetReal,
                25..=39 => F::GetReal,
                40..=44 => F::GetFMUstate,
                _ => F::ExitInitializationMode,
            },
            St::StepComplete => match r {
                0..=44 => F::DoStep,
                45..=49 if table().interpolates_inputs => F::SetRealInputDerivatives,
                45..=54 => F::SetReal,
                55..=58 => self.derivative_getter().unwrap_or(F::GetReal),
                59..=64 => F::GetReal,
                65..=71 => F::GetFMUstate,
                72..=78 => F::SetFMUstate,
                79..=82 => F::SerializeFMUstate,
                83..=86 => F::DeSerializeFMUstate,
                87..=89 => F::FreeFMUstate,
                90..=94 => F::GetRealStatus,
                95..=97 => F::Terminate,
                _ => F::Reset,
            },
            St::Terminated => match r {
                0..=4 => self.derivative_getter().unwrap_or(F::GetReal),
                5..=29 => F::GetReal,
                30..=49 => F::SetFMUstate,
                50..=59 => F::GetFMUstate,
                60..=69 => F::GetBooleanStatus,
                _ => F::Reset,
            },
            St::Error => match r {
                0..=29 => F::SetFMUstate,
                30..=39 => F::GetReal,
                _ => F::Reset,
            },
            St::Fatal => F::FreeInstance,
        }
    }

    /// fmi2GetDirectionalDerivative or fmi2GetRealOutputDerivatives, of those the FMU provides.
    fn derivative_getter(&mut self) -> Option<F> {
        let t = table();
        match (t.directional(), t.output_derivatives) {
            (true, true) => Some(if self.d().percent(50) { F::GetDirectionalDerivative } else { F::GetRealOutputDerivatives }),
            (true, false) => Some(F::GetDirectionalDerivative),
            (false, true) => Some(F::GetRealOutputDerivatives),
            (false, false) => None,
        }
    }

    fn reset(&mut self, i: usize) {
        let target = Target::Live(i);
        let before = self.errors(target);
        let status = unsafe { fmi2Reset(self.pool[i].c) };
        self.log_call(|| format!("fmi2Reset -> {status:?}"));
        let expect = self.gate(target, F::Reset, Expect::Ok);
        self.check(target, F::Reset, status, expect, before, "reset");
        if status == fmi2OK {
            let m = &mut self.pool[i].model;
            *m = Model::fresh();
            self.small_track(i);
        }
    }

    /// One call of `f` with random arguments.
    fn call(&mut self, i: usize, f: F, guided: bool) {
        match f {
            F::GetTypesPlatform => {
                let s = unsafe { CStr::from_ptr(fmi2GetTypesPlatform()) };
                self.count(F::GetTypesPlatform, fmi2OK);
                if s.to_bytes() != b"default" {
                    self.fail(format!("fmi2GetTypesPlatform returned {s:?}"));
                }
            }
            F::GetVersion => {
                let s = unsafe { CStr::from_ptr(fmi2GetVersion()) };
                self.count(F::GetVersion, fmi2OK);
                if s.to_bytes() != b"2.0" {
                    self.fail(format!("fmi2GetVersion returned {s:?}"));
                }
            }
            F::Instantiate => {
                self.instantiate(true);
            }
            F::FreeInstance => {
                if self.d().percent(30) || self.pool[i].model.state == St::Fatal {
                    self.free_instance(i);
                } else {
                    // On NULL, a freed or a garbage pointer: a no-op.
                    let target = self.target(i);
                    if let Target::Bad(c) = target {
                        unsafe { fmi2FreeInstance(c) };
                        self.stats.calls += 1;
                        self.log_call(|| format!("fmi2FreeInstance({c:?}) (not an instance)"));
                    }
                }
            }
            F::SetDebugLogging => self.set_debug_logging(i),
            F::SetupExperiment => self.setup_experiment(i, guided),
            F::EnterInitializationMode => self.simple(i, F::EnterInitializationMode),
            F::ExitInitializationMode => self.simple(i, F::ExitInitializationMode),
            F::Terminate => self.simple(i, F::Terminate),
            F::Reset => {
                let target = self.target(i);
                match target {
                    Target::Live(j) => self.reset(j),
                    Target::Bad(c) => {
                        let status = unsafe { fmi2Reset(c) };
                        self.check(target, F::Reset, status, Expect::Error, 0, "reset of no instance");
                    }
                }
            }
            F::GetReal => self.get(i, Family::Real, guided),
            F::GetInteger => self.get(i, Family::Integer, guided),
            F::GetBoolean => self.get(i, Family::Boolean, guided),
            F::SetReal => self.set(i, Family::Real, guided),
            F::SetInteger => self.set(i, Family::Integer, guided),
            F::SetBoolean => self.set(i, Family::Boolean, guided),
            F::GetString | F::SetString => self.strings(i, f),
            F::GetFMUstate => self.get_fmu_state(i, guided),
            F::SetFMUstate => self.set_fmu_state(i, guided),
            F::FreeFMUstate => self.free_fmu_state(i, guided),
            F::SerializedFMUstateSize | F::SerializeFMUstate => self.serialize(i, guided),
            F::DeSerializeFMUstate => self.deserialize(i, guided),
            F::SetRealInputDerivatives => self.set_input_derivatives(i, guided),
            F::GetRealOutputDerivatives => self.get_output_derivatives(i, guided),
            F::GetDirectionalDerivative => self.directional_derivative(i, guided),
            F::DoStep => self.do_step(i, guided),
            F::CancelStep => {
                let target = self.target(i);
                let before = self.errors(target);
                let status = unsafe { fmi2CancelStep(self.c(target)) };
                self.log_call(|| format!("fmi2CancelStep -> {status:?}"));
                self.check(target, F::CancelStep, status, Expect::Error, before, "cancel");
            }
            F::GetStatus | F::GetRealStatus | F::GetIntegerStatus | F::GetBooleanStatus | F::GetStringStatus => self.status(i, f, guided),
        }
    }

    fn set_debug_logging(&mut self, i: usize) {
        let target = self.target(i);
        let known = [c"logStatusError", c"logStatusWarning", c"logCalls", c"logEvents"];
        let unknown = c"noSuchCategory";
        let not_utf8 = CString::new(b"log\xffCalls".to_vec()).unwrap();
        let n = self.d().below(4);
        let mut names: Vec<fmi2String> = Vec::new();
        let mut valid = true;
        for _ in 0..n {
            match self.d().below(10) {
                0 => {
                    names.push(ptr::null());
                    valid = false;
                }
                1 => {
                    names.push(unknown.as_ptr());
                    valid = false;
                }
                2 => {
                    names.push(not_utf8.as_ptr());
                    valid = false;
                }
                _ => names.push(known[self.d().below(4)].as_ptr()),
            }
        }
        let null_array = n > 0 && self.d().percent(10);
        if null_array {
            valid = false;
        }
        let on = self.d().percent(20);
        let before = self.errors(target);
        let status = unsafe {
            fmi2SetDebugLogging(self.c(target), fmi2Boolean::from(on), n, if null_array || n == 0 { ptr::null() } else { names.as_ptr() })
        };
        self.log_call(|| format!("fmi2SetDebugLogging(on={on}, n={n}, null={null_array}, valid={valid}) -> {status:?}"));
        let expect = self.gate(target, F::SetDebugLogging, if valid { Expect::Ok } else { Expect::Error });
        self.check(target, F::SetDebugLogging, status, expect, before, "debug logging");
    }

    fn setup_experiment(&mut self, i: usize, guided: bool) {
        let target = if guided { Target::Live(i) } else { self.target(i) };
        let starts = [0.0, 0.0, 1.5, -3.0, 1e6, 0.25];
        let start = if guided || self.d().percent(70) { self.d().pick(&starts) } else { self.d().pick(&SPECIAL_REALS) };
        let tolerance_defined = self.d().percent(50);
        let tolerance = self.d().pick(&SPECIAL_REALS);
        let stop_defined = self.d().percent(50);
        let stop = if self.d().percent(60) { start + 10.0 } else { self.d().pick(&SPECIAL_REALS) };
        let before = self.errors(target);
        let status = unsafe {
            fmi2SetupExperiment(
                self.c(target),
                fmi2Boolean::from(tolerance_defined),
                tolerance,
                start,
                fmi2Boolean::from(stop_defined),
                stop,
            )
        };
        self.log_call(|| format!("fmi2SetupExperiment(start={start}, stop defined={stop_defined} {stop}) -> {status:?}"));
        let valid = start.is_finite() && (!stop_defined || (stop.is_finite() && stop >= start));
        let expect = self.gate(target, F::SetupExperiment, if valid { Expect::Ok } else { Expect::Error });
        self.check(target, F::SetupExperiment, status, expect, before, "setup experiment");
        if let (Target::Live(j), fmi2OK) = (target, status) {
            let m = &mut self.pool[j].model;
            m.start_time = start;
            m.time = start;
            m.host_time = start;
        }
    }

    /// fmi2EnterInitializationMode, fmi2ExitInitializationMode, fmi2Terminate.
    fn simple(&mut self, i: usize, f: F) {
        let target = self.target(i);
        let c = self.c(target);
        let before = self.errors(target);
        let status = unsafe {
            match f {
                F::EnterInitializationMode => fmi2EnterInitializationMode(c),
                F::ExitInitializationMode => fmi2ExitInitializationMode(c),
                _ => fmi2Terminate(c),
            }
        };
        self.log_call(|| format!("fmi2{f:?} -> {status:?}"));
        let nominal = self.model(target).is_some_and(|m| m.nominal);
        let legal_expect = match f {
            F::ExitInitializationMode if !nominal => Expect::Either,
            _ => Expect::Ok,
        };
        let expect = self.gate(target, f, legal_expect);
        self.check(target, f, status, expect, before, "life cycle");
        let Target::Live(j) = target else { return };
        if expect == Expect::Error {
            return;
        }
        let m = &mut self.pool[j].model;
        match (f, status) {
            (F::EnterInitializationMode, fmi2OK) => m.state = St::InitializationMode,
            (F::ExitInitializationMode, fmi2OK) => {
                m.state = St::StepComplete;
                m.simulated = true;
                // The FMU's time is start time + the model's elapsed time (0.0).
                m.time = m.start_time + 0.0;
                m.host_time = m.start_time;
                self.expect_time(j, "after initialization");
                if self.pool[j].model.nominal {
                    self.outputs_finite(j, "after initialization");
                }
            }
            (F::ExitInitializationMode, _) => {
                m.state = St::Error;
                m.simulated = false;
            }
            (F::Terminate, fmi2OK) => m.state = St::Terminated,
            _ => {}
        }
        if f == F::ExitInitializationMode && status != fmi2Status::fmi2Fatal {
            // Whatever the parameters the model accepted (or refused), the state right after
            // initialization is one the instance takes back.
            self.state_taken_back(j, &format!("after fmi2ExitInitializationMode -> {status:?}"));
        }
    }

    /// The FMU's time must be the model's (bit for bit).
    fn expect_time(&mut self, i: usize, context: &str) {
        let c = self.pool[i].c;
        let mut t = f64::NAN;
        let status = unsafe { fmi2GetRealStatus(c, fmi2LastSuccessfulTime, &mut t) };
        self.count(F::GetRealStatus, status);
        let expected = self.pool[i].model.time;
        if status != fmi2OK || t.to_bits() != expected.to_bits() {
            self.fail(format!("fmi2GetRealStatus(fmi2LastSuccessfulTime) {context}: {status:?}, t = {t:e}, expected {expected:e}"));
        }
    }

    /// Every Real output finite, contactLost 0 or 1.
    fn outputs_finite(&mut self, i: usize, context: &str) {
        let t = table();
        let vrs: Vec<u32> = t.outputs.iter().filter(|v| v.ty == VarType::Real).map(|v| v.value_reference).collect();
        let mut values = vec![f64::NAN; vrs.len()];
        let c = self.pool[i].c;
        let status = unsafe { fmi2GetReal(c, vrs.as_ptr(), vrs.len(), values.as_mut_ptr()) };
        self.count(F::GetReal, status);
        if status != fmi2OK || values.iter().any(|x| !x.is_finite()) {
            let names: Vec<String> =
                t.outputs.iter().filter(|v| v.ty == VarType::Real).zip(&values).map(|(v, x)| format!("{}={x:e}", v.name)).collect();
            let model = format!("{:?}", self.pool[i].model);
            self.fail(format!("outputs {context}: {status:?}, {}; model {model}", names.join(", ")));
        }
    }

    // ---- get and set ---------------------------------------------------------------------

    /// A value reference for family `family`: mostly of that family, sometimes any, sometimes none.
    fn pick_vr(&mut self, family: Family, settable: bool) -> u32 {
        let t = table();
        let r = self.d().below(100);
        if r < 8 {
            return if self.d().percent(70) { self.d().pick(&t.invalid_vrs) } else { self.d().u64() as u32 };
        }
        if r < 16 {
            return t.all[self.d().below(t.all.len())].value_reference;
        }
        let pool: Vec<&'static Variable> =
            t.all.iter().copied().filter(|v| family_accepts(family, v.ty) && (!settable || v.causality != Causality::Output)).collect();
        if pool.is_empty() {
            return t.all[self.d().below(t.all.len())].value_reference;
        }
        pool[self.d().below(pool.len())].value_reference
    }

    /// nvr: the intended count, or a mismatch; arrays are always at least `len` long, so a
    /// smaller nvr is memory-safe; a larger one is replaced by 0 or an absurd count (with a
    /// pointer that is then never read: the FMU refuses the count before touching memory).
    fn pick_nvr(&mut self, intended: usize) -> (usize, bool) {
        match self.d().below(100) {
            0..=84 => (intended, false),
            85..=89 => (0, false),
            90..=94 => (intended.saturating_sub(1), false),
            _ => (self.d().pick(&[usize::MAX, isize::MAX as usize, 1 << 62, usize::MAX / 8 + 1]), true),
        }
    }

    fn get(&mut self, i: usize, family: Family, guided: bool) {
        let target = if guided { Target::Live(i) } else { self.target(i) };
        let n = 1 + self.d().below(6);
        let vrs: Vec<u32> = (0..n).map(|_| self.pick_vr(family, false)).collect();
        let (nvr, absurd) = if guided { (n, false) } else { self.pick_nvr(n) };
        let null_vr = !guided && self.d().percent(4);
        let null_value = !guided && self.d().percent(4);
        const SENTINEL: u64 = 0x7ff8_dead_beef_0001;
        let mut reals = vec![f64::from_bits(SENTINEL); n];
        let mut ints = vec![i32::MIN + 7; n];
        let c = self.c(target);
        let vr_ptr = if null_vr { ptr::null() } else { vrs.as_ptr() };
        let before = self.errors(target);
        let status = unsafe {
            match family {
                Family::Real => fmi2GetReal(c, vr_ptr, nvr, if null_value { ptr::null_mut() } else { reals.as_mut_ptr() }),
                Family::Integer => fmi2GetInteger(c, vr_ptr, nvr, if null_value { ptr::null_mut() } else { ints.as_mut_ptr() }),
                Family::Boolean => fmi2GetBoolean(c, vr_ptr, nvr, if null_value { ptr::null_mut() } else { ints.as_mut_ptr() }),
            }
        };
        let f = match family {
            Family::Real => F::GetReal,
            Family::Integer => F::GetInteger,
            Family::Boolean => F::GetBoolean,
        };
        self.log_call(|| {
            format!("fmi2{f:?}(vr={:?}, nvr={nvr}, null vr={null_vr}, null value={null_value}) -> {status:?}", &vrs[..nvr.min(n)])
        });
        let Some(m) = self.model(target).cloned() else {
            self.check(target, f, status, Expect::Error, before, "get on no instance");
            return;
        };
        // What the FMU must answer, variable by variable.
        let used = &vrs[..nvr.min(n)];
        let mut expect = if absurd || (nvr > 0 && (null_vr || null_value)) { Expect::Error } else { Expect::Ok };
        let mut outputs_involved = false;
        for &vr in used {
            match variable(vr) {
                Some(v) if family_accepts(family, v.ty) => outputs_involved |= v.causality == Causality::Output,
                _ => expect = Expect::Error,
            }
        }
        if expect == Expect::Ok && outputs_involved {
            expect = match m.state {
                St::StepComplete | St::Terminated => Expect::Ok,
                St::InitializationMode if m.nominal => Expect::Ok,
                // A provisional simulation (initialization mode) or none (Error) may fail.
                _ if m.simulated => Expect::Ok,
                _ => Expect::Either,
            };
        }
        let expect = self.gate(target, f, expect);
        self.check(target, f, status, expect, before, "get");
        let untouched = reals.iter().all(|x| x.to_bits() == SENTINEL) && ints.iter().all(|&x| x == i32::MIN + 7);
        if status != fmi2OK {
            if !untouched {
                self.fail(format!("a refused fmi2{f:?} wrote values"));
            }
            return;
        }
        if nvr == 0 && !untouched {
            self.fail(format!("fmi2{f:?} with nvr = 0 wrote values"));
        }
        // Values: parameters and inputs exactly as set; outputs finite for nominal parameters.
        let t = table();
        for (k, &vr) in used.iter().enumerate() {
            let v = variable(vr).unwrap();
            let got = match family {
                Family::Real => Value::Real(reals[k]),
                Family::Integer => Value::Integer(ints[k]),
                Family::Boolean => Value::Boolean(ints[k] != 0),
            };
            if family == Family::Boolean && ints[k] != 0 && ints[k] != 1 {
                self.fail(format!("fmi2GetBoolean returned {} for {}", ints[k], v.name));
            }
            let expected = match v.causality {
                Causality::Parameter => {
                    let p = t.parameters.iter().position(|p| p.value_reference == vr).unwrap();
                    Some(m.parameters[p])
                }
                Causality::Input => {
                    let p = t.inputs.iter().position(|p| p.value_reference == vr).unwrap();
                    Some(Value::Real(m.inputs[p]))
                }
                Causality::Output => None,
            };
            match expected {
                Some(e) => {
                    let same = match (e, got) {
                        (Value::Real(a), Value::Real(b)) => a.to_bits() == b.to_bits(),
                        (a, b) => a == b,
                    };
                    if !same {
                        self.fail(format!("fmi2{f:?}({}) returned {got:?}, but {e:?} was set", v.name));
                    }
                }
                None => {
                    if let Value::Real(x) = got {
                        if !x.is_finite() {
                            if m.nominal {
                                self.fail(format!("output {} = {x} with nominal parameters", v.name));
                            } else {
                                self.note("non-finite output with wild (in-range) parameters");
                            }
                        }
                    }
                }
            }
        }
    }

    /// A value for variable `v`: nominal (the start value or a moderate variation that keeps
    /// the run cheap and well-posed) or wild. Returns (value, nominal).
    fn pick_value(&mut self, v: &'static Variable, family: Family, guided: bool, current: Option<Value>) -> (Value, bool) {
        let wild = !guided && self.d().percent(30);
        match family {
            Family::Real => {
                if wild {
                    let x = if self.d().percent(70) { self.d().pick(&SPECIAL_REALS) } else { f64::from_bits(self.d().u64()) };
                    return (Value::Real(x), false);
                }
                // A value the case's design gives is this instance's start.
                let designed = table().design_reals.iter().find(|(vr, _)| *vr == v.value_reference).map(|&(_, x)| x);
                let start = designed.or(v.start).map_or(1.0, Value::as_f64);
                let profile = table().case.profile;
                let x = match (v.causality, nominal(profile.nominal_reals, v.name)) {
                    (Causality::Input, Some(values)) => self.d().pick(values),
                    (Causality::Input, None) => self.d().pick(&[0.0, -0.01, 0.01, 1e-4, -1e-3, 1.0, -1.0]),
                    // The instance's integrator profile (another pair may be unstable: refused).
                    _ if profile.cheap.iter().any(|(n, _)| *n == v.name) => current.map_or(start, Value::as_f64),
                    (_, Some(values)) => self.d().pick(values),
                    _ => start * self.d().pick(&[1.0, 0.8, 1.25]),
                };
                // Out-of-range variations are not nominal (the FMU must refuse them).
                (Value::Real(x), true)
            }
            Family::Integer => {
                if wild {
                    return (Value::Integer(self.d().pick(&SPECIAL_INTEGERS)), false);
                }
                match v.ty {
                    // Non-default items (continuous track, Timoshenko rail, new flat, trajectory
                    // input) now and then: they are slower to build or step. Every item is
                    // drawn; nominal are those the profile lists for the variable (every item
                    // when it lists none).
                    VarType::Enumeration(e) => {
                        let item = if self.d().percent(80) { 0 } else { self.d().below(e.items.len()) };
                        let value = e.items[item].value;
                        let listed = nominal(table().case.profile.nominal_integers, v.name);
                        // With a design, an item the profile does not list is nominal only as
                        // the table's start or the design's own value: a design describes a
                        // track for the default model, which another item may not carry (the
                        // analytical track of WheelRail, track.model = 2, has the paper's two
                        // support layers only; a floating slab has three).
                        let t = table();
                        let designed = t.design_integers.iter().any(|&(vr, d)| vr == v.value_reference && d == Value::Integer(value));
                        let plain = t.case.design.is_none() || v.start == Some(Value::Integer(value)) || designed;
                        (Value::Integer(value), listed.map_or(plain, |values| values.contains(&value)))
                    }
                    _ => {
                        let profile = table().case.profile;
                        let values = nominal(profile.nominal_integers, v.name).unwrap_or(profile.other_integers);
                        (Value::Integer(self.d().pick(values)), true)
                    }
                }
            }
            Family::Boolean => (Value::Boolean(self.d().percent(50)), !wild),
        }
    }

    fn set(&mut self, i: usize, family: Family, guided: bool) {
        let target = if guided { Target::Live(i) } else { self.target(i) };
        let n = 1 + self.d().below(4);
        let t = table();
        let mut vrs = Vec::with_capacity(n);
        let mut values = Vec::with_capacity(n);
        let mut nominal = Vec::with_capacity(n);
        for _ in 0..n {
            let vr = if guided {
                // A well-behaved host sets inputs, and parameters before initialization.
                let state = self.model(target).map_or(St::Instantiated, |m| m.state);
                let pool: Vec<&Variable> = if state == St::StepComplete || family != Family::Real || self.d().percent(50) {
                    t.all.iter().copied().filter(|v| family_accepts(family, v.ty) && v.causality == Causality::Input).collect()
                } else {
                    t.parameters.iter().copied().filter(|v| family_accepts(family, v.ty)).collect()
                };
                if pool.is_empty() {
                    self.pick_vr(family, true)
                } else {
                    pool[self.d().below(pool.len())].value_reference
                }
            } else {
                self.pick_vr(family, true)
            };
            let (value, is_nominal) = match variable(vr) {
                Some(v) if family_accepts(family, v.ty) => {
                    let current =
                        self.model(target).and_then(|m| t.parameters.iter().position(|p| p.value_reference == vr).map(|k| m.parameters[k]));
                    self.pick_value(v, family, guided, current)
                }
                _ => match family {
                    Family::Real => (Value::Real(self.d().pick(&SPECIAL_REALS)), false),
                    Family::Integer => (Value::Integer(self.d().pick(&SPECIAL_INTEGERS)), false),
                    Family::Boolean => (Value::Boolean(true), false),
                },
            };
            vrs.push(vr);
            values.push(value);
            nominal.push(is_nominal);
        }
        let (nvr, absurd) = if guided { (n, false) } else { self.pick_nvr(n) };
        let null_vr = !guided && self.d().percent(4);
        let null_value = !guided && self.d().percent(4);
        let reals: Vec<f64> = values.iter().map(|v| v.as_f64()).collect();
        let ints: Vec<i32> = values
            .iter()
            .map(|v| match v {
                Value::Integer(i) => *i,
                Value::Boolean(b) => {
                    if *b {
                        // Any non-zero fmi2Boolean is true.
                        if self.source.byte().is_multiple_of(2) {
                            1
                        } else {
                            -5
                        }
                    } else {
                        0
                    }
                }
                Value::Real(x) => *x as i32,
            })
            .collect();
        let c = self.c(target);
        let vr_ptr = if null_vr { ptr::null() } else { vrs.as_ptr() };
        let before = self.errors(target);
        let status = unsafe {
            match family {
                Family::Real => fmi2SetReal(c, vr_ptr, nvr, if null_value { ptr::null() } else { reals.as_ptr() }),
                Family::Integer => fmi2SetInteger(c, vr_ptr, nvr, if null_value { ptr::null() } else { ints.as_ptr() }),
                Family::Boolean => fmi2SetBoolean(c, vr_ptr, nvr, if null_value { ptr::null() } else { ints.as_ptr() }),
            }
        };
        let f = match family {
            Family::Real => F::SetReal,
            Family::Integer => F::SetInteger,
            Family::Boolean => F::SetBoolean,
        };
        let used = nvr.min(n);
        self.log_call(|| {
            format!("fmi2{f:?}(vr={:?}, values={:?}, nvr={nvr}, nulls={null_vr},{null_value}) -> {status:?}", &vrs[..used], &values[..used])
        });
        let Some(m) = self.model(target).cloned() else {
            self.check(target, f, status, Expect::Error, before, "set on no instance");
            return;
        };
        let mut expect = if absurd || (nvr > 0 && (null_vr || null_value)) { Expect::Error } else { Expect::Ok };
        for k in 0..used {
            let Some(v) = variable(vrs[k]) else {
                expect = Expect::Error;
                continue;
            };
            let value = values[k];
            let x = value.as_f64();
            let refused = !family_accepts(family, v.ty)
                || v.causality == Causality::Output
                || (v.causality == Causality::Parameter && !matches!(m.state, St::Instantiated | St::InitializationMode))
                || !x.is_finite()
                || v.min.is_some_and(|min| x < min)
                || v.max.is_some_and(|max| x > max)
                || matches!(v.ty, VarType::Enumeration(e) if !e.items.iter().any(|it| f64::from(it.value) == x));
            if refused {
                expect = Expect::Error;
            }
        }
        let expect = self.gate(target, f, expect);
        self.check(target, f, status, expect, before, "set");
        let Target::Live(j) = target else { return };
        if status != fmi2OK {
            return;
        }
        let model = &mut self.pool[j].model;
        for k in 0..used {
            let v = variable(vrs[k]).unwrap();
            match v.causality {
                Causality::Parameter => {
                    let p = t.parameters.iter().position(|p| p.value_reference == vrs[k]).unwrap();
                    model.parameters[p] = values[k];
                    if !nominal[k] {
                        model.nominal = false;
                    }
                }
                Causality::Input => {
                    let p = t.inputs.iter().position(|p| p.value_reference == vrs[k]).unwrap();
                    model.inputs[p] = values[k].as_f64();
                }
                Causality::Output => unreachable!(),
            }
        }
    }

    fn strings(&mut self, i: usize, f: F) {
        let target = self.target(i);
        let n = self.d().below(3);
        let vrs: Vec<u32> = (0..n).map(|_| self.pick_vr(Family::Real, false)).collect();
        let null_vr = self.d().percent(20);
        let null_value = self.d().percent(20);
        let text = c"text";
        let mut out: Vec<fmi2String> = vec![ptr::null(); n];
        let input: Vec<fmi2String> = vec![text.as_ptr(); n];
        let c = self.c(target);
        let before = self.errors(target);
        let vr_ptr = if null_vr { ptr::null() } else { vrs.as_ptr() };
        let status = unsafe {
            if f == F::GetString {
                fmi2GetString(c, vr_ptr, n, if null_value { ptr::null_mut() } else { out.as_mut_ptr() })
            } else {
                fmi2SetString(c, vr_ptr, n, if null_value { ptr::null() } else { input.as_ptr() })
            }
        };
        self.log_call(|| format!("fmi2{f:?}(nvr={n}, nulls={null_vr},{null_value}) -> {status:?}"));
        // The model has no String variable: only nvr = 0 succeeds.
        let expect = self.gate(target, f, if n == 0 { Expect::Ok } else { Expect::Error });
        self.check(target, f, status, expect, before, "strings");
    }

    fn status(&mut self, i: usize, f: F, guided: bool) {
        let target = if guided { Target::Live(i) } else { self.target(i) };
        let kind = if guided {
            if f == F::GetRealStatus {
                fmi2LastSuccessfulTime
            } else {
                fmi2Terminated
            }
        } else {
            self.d().pick(&[0, 1, 2, 3, 4, -1, i32::MAX])
        };
        let null = !guided && self.d().percent(10);
        let c = self.c(target);
        let mut st = fmi2OK;
        let mut x = f64::NAN;
        let mut b = -7;
        let mut s: fmi2String = ptr::null();
        let before = self.errors(target);
        let status = unsafe {
            match f {
                F::GetStatus => fmi2GetStatus(c, kind, if null { ptr::null_mut() } else { &mut st }),
                F::GetRealStatus => fmi2GetRealStatus(c, kind, if null { ptr::null_mut() } else { &mut x }),
                F::GetIntegerStatus => fmi2GetIntegerStatus(c, kind, if null { ptr::null_mut() } else { &mut b }),
                F::GetBooleanStatus => fmi2GetBooleanStatus(c, kind, if null { ptr::null_mut() } else { &mut b }),
                _ => fmi2GetStringStatus(c, kind, if null { ptr::null_mut() } else { &mut s }),
            }
        };
        self.log_call(|| format!("fmi2{f:?}(kind={kind}, null={null}) -> {status:?}"));
        // Defined kinds: fmi2LastSuccessfulTime (Real) and fmi2Terminated (Boolean). The
        // others exist only for asynchronous steps, which this FMU does not have.
        let answered = !null
            && match f {
                F::GetRealStatus => kind == fmi2LastSuccessfulTime,
                F::GetBooleanStatus => kind == fmi2Terminated,
                _ => false,
            };
        let expect = self.gate(target, f, if answered { Expect::Ok } else { Expect::Error });
        self.check(target, f, status, expect, before, "status");
        if status == fmi2OK {
            if let Target::Live(j) = target {
                let expected = self.pool[j].model.time;
                if f == F::GetRealStatus && x.to_bits() != expected.to_bits() {
                    self.fail(format!("fmi2LastSuccessfulTime = {x:e}, the model's time is {expected:e}"));
                }
                if f == F::GetBooleanStatus && b != fmi2False {
                    self.fail(format!("fmi2Terminated = {b}: this FMU never asks to stop"));
                }
            }
        }
    }

    // ---- derivatives -----------------------------------------------------------------------

    /// A value reference for a derivative call: one of `wanted` (the variables the call is
    /// about), or, unguided, now and then any variable or one naming none.
    fn pick_vr_of(&mut self, wanted: &[u32], guided: bool) -> u32 {
        let t = table();
        let r = if guided { 99 } else { self.d().below(100) };
        if r < 8 {
            return if self.d().percent(70) { self.d().pick(&t.invalid_vrs) } else { self.d().u64() as u32 };
        }
        if r < 20 || wanted.is_empty() {
            return t.all[self.d().below(t.all.len())].value_reference;
        }
        wanted[self.d().below(wanted.len())]
    }

    /// A derivative order: 1 (the only one provided), or, unguided, now and then another.
    fn pick_order(&mut self, guided: bool) -> i32 {
        if guided || self.d().percent(75) {
            1
        } else {
            self.d().pick(&[2, 2, 2, 0, -1, 3, i32::MAX, i32::MIN])
        }
    }

    /// An input derivative for `vr` [unit/s]: mostly 0 (no ramp) or a change of a fraction of
    /// the input's range over ten default steps, now and then all of it (a step then ends
    /// outside the range: refused); unguided, sometimes a special or random value.
    fn pick_rate(&mut self, vr: u32, guided: bool) -> f64 {
        if !guided && self.d().percent(30) {
            return if self.d().percent(70) { self.d().pick(&SPECIAL_REALS) } else { f64::from_bits(self.d().u64()) };
        }
        if self.d().percent(40) {
            return self.d().pick(&[0.0, -0.0]);
        }
        let span = variable(vr).and_then(|v| Some(v.max? - v.min?)).filter(|s| s.is_finite() && *s > 0.0).unwrap_or(1.0);
        let fraction = self.d().pick(&[1e-4, -1e-4, 1e-2, -1e-2, 0.1, -0.1, 0.1, -0.1, 1e-2, -1e-2, 1.0, -1.0]);
        span * fraction / (10.0 * table().dt)
    }

    /// nvr for an array of `n`: as [`Fuzzer::pick_nvr`] unguided, else `n`.
    fn pick_count(&mut self, n: usize, guided: bool) -> (usize, bool) {
        if guided {
            (n, false)
        } else {
            self.pick_nvr(n)
        }
    }

    /// fmi2SetRealInputDerivatives: accepted, when the FMU interpolates inputs and the call is
    /// legal, exactly when every entry is a continuous Real input with order 1 and a finite
    /// derivative; the derivatives then hold for the next step (the model ramps it). A refused
    /// call stores none of them (a later step would show it: a stored derivative may take an
    /// input out of its range).
    fn set_input_derivatives(&mut self, i: usize, guided: bool) {
        let t = table();
        let target = if guided { Target::Live(i) } else { self.target(i) };
        let n = if !guided && self.d().percent(10) { 0 } else { 1 + self.d().below(4) };
        let mut vrs = Vec::with_capacity(n);
        let mut orders = Vec::with_capacity(n);
        let mut rates = Vec::with_capacity(n);
        for _ in 0..n {
            let vr = self.pick_vr_of(&t.continuous_inputs, guided);
            vrs.push(vr);
            orders.push(self.pick_order(guided));
            rates.push(self.pick_rate(vr, guided));
        }
        let (nvr, absurd) = self.pick_count(n, guided);
        let null_vr = !guided && self.d().percent(4);
        let null_order = !guided && self.d().percent(4);
        let null_value = !guided && self.d().percent(4);
        let c = self.c(target);
        let before = self.errors(target);
        let status = unsafe {
            fmi2SetRealInputDerivatives(
                c,
                if null_vr { ptr::null() } else { vrs.as_ptr() },
                nvr,
                if null_order { ptr::null() } else { orders.as_ptr() },
                if null_value { ptr::null() } else { rates.as_ptr() },
            )
        };
        let used = nvr.min(n);
        self.log_call(|| {
            format!(
                "fmi2SetRealInputDerivatives(vr={:?}, order={:?}, value={:?}, nvr={nvr}, nulls={null_vr},{null_order},{null_value}) -> {status:?}",
                &vrs[..used],
                &orders[..used],
                &rates[..used]
            )
        });
        let mut valid = t.interpolates_inputs && !absurd && !(nvr > 0 && (null_vr || null_order || null_value));
        for k in 0..used {
            valid &= t.continuous_inputs.contains(&vrs[k]) && orders[k] == 1 && rates[k].is_finite();
        }
        let expect = self.gate(target, F::SetRealInputDerivatives, if valid { Expect::Ok } else { Expect::Error });
        self.check(target, F::SetRealInputDerivatives, status, expect, before, "input derivatives");
        let Target::Live(j) = target else { return };
        if status != fmi2OK {
            return;
        }
        // In order: a value reference given twice keeps its last derivative.
        for k in 0..used {
            let p = t.inputs.iter().position(|v| v.value_reference == vrs[k]).unwrap();
            self.pool[j].model.rates[p] = rates[k];
        }
    }

    /// fmi2GetRealOutputDerivatives: accepted, when the FMU gives output derivatives and the
    /// call is legal, exactly when every entry is a Real output with order 1 and a simulation
    /// exists (not in Error after a failed initialization or a broken step); the values are
    /// then finite (for nominal parameters), the same for a value reference asked twice, and
    /// nothing is written past nvr. A refused call writes nothing.
    fn get_output_derivatives(&mut self, i: usize, guided: bool) {
        let t = table();
        let target = if guided { Target::Live(i) } else { self.target(i) };
        let n = if !guided && self.d().percent(10) { 0 } else { 1 + self.d().below(6) };
        let mut vrs = Vec::with_capacity(n);
        let mut orders = Vec::with_capacity(n);
        for _ in 0..n {
            vrs.push(self.pick_vr_of(&t.real_outputs, guided));
            orders.push(self.pick_order(guided));
        }
        let (nvr, absurd) = self.pick_count(n, guided);
        let null_vr = !guided && self.d().percent(4);
        let null_order = !guided && self.d().percent(4);
        let null_value = !guided && self.d().percent(4);
        const SENTINEL: u64 = 0x7ff8_dead_beef_0002;
        let mut out = vec![f64::from_bits(SENTINEL); n];
        let c = self.c(target);
        let before = self.errors(target);
        let status = unsafe {
            fmi2GetRealOutputDerivatives(
                c,
                if null_vr { ptr::null() } else { vrs.as_ptr() },
                nvr,
                if null_order { ptr::null() } else { orders.as_ptr() },
                if null_value { ptr::null_mut() } else { out.as_mut_ptr() },
            )
        };
        let used = nvr.min(n);
        self.log_call(|| {
            format!(
                "fmi2GetRealOutputDerivatives(vr={:?}, order={:?}, nvr={nvr}, nulls={null_vr},{null_order},{null_value}) -> {status:?}",
                &vrs[..used],
                &orders[..used]
            )
        });
        let simulated = self.model(target).is_some_and(|m| m.simulated);
        let mut valid = t.output_derivatives && simulated && !absurd && !(nvr > 0 && (null_vr || null_order || null_value));
        for k in 0..used {
            valid &= t.real_outputs.contains(&vrs[k]) && orders[k] == 1;
        }
        let expect = self.gate(target, F::GetRealOutputDerivatives, if valid { Expect::Ok } else { Expect::Error });
        self.check(target, F::GetRealOutputDerivatives, status, expect, before, "output derivatives");
        let written = out.iter().position(|x| x.to_bits() != SENTINEL);
        if status != fmi2OK {
            if written.is_some() {
                self.fail("a refused fmi2GetRealOutputDerivatives wrote values".into());
            }
            return;
        }
        if out[used..].iter().any(|x| x.to_bits() != SENTINEL) {
            self.fail(format!("fmi2GetRealOutputDerivatives wrote past nvr = {nvr}"));
        }
        let nominal = self.model(target).is_some_and(|m| m.nominal);
        for k in 0..used {
            let name = variable(vrs[k]).map_or("?", |v| v.name);
            if !out[k].is_finite() {
                if nominal {
                    self.fail(format!("fmi2GetRealOutputDerivatives: d{name}/dt = {} with nominal parameters", out[k]));
                } else {
                    self.note("non-finite output derivative with wild (in-range) parameters");
                }
            }
            if let Some(first) = vrs[..k].iter().position(|&vr| vr == vrs[k]) {
                if out[first].to_bits() != out[k].to_bits() {
                    self.fail(format!("fmi2GetRealOutputDerivatives: d{name}/dt asked twice in one call: {} and {}", out[first], out[k]));
                }
            }
        }
    }

    /// fmi2GetDirectionalDerivative: accepted, when the FMU provides it (some output declares a
    /// dependency) and the call is legal, exactly when every unknown is a Real output, every
    /// known a Real input with a finite seed, and a simulation exists (not in Initialization
    /// Mode, not in Error). The result is finite (nominal parameters, moderate seeds), exactly
    /// 0 for an unknown that declares no dependency on a known with a non-zero seed, and a
    /// negated seed gives the negated result (J·(−v) = −(J·v): the sum of exactly negated
    /// products). A refused call writes nothing.
    fn directional_derivative(&mut self, i: usize, guided: bool) {
        let t = table();
        let target = if guided { Target::Live(i) } else { self.target(i) };
        let nu = if !guided && self.d().percent(10) { 0 } else { 1 + self.d().below(4) };
        let nk = if !guided && self.d().percent(10) { 0 } else { 1 + self.d().below(4) };
        let prefer = if !t.dependent_outputs.is_empty() && self.d().percent(60) { &t.dependent_outputs } else { &t.real_outputs };
        let unknowns: Vec<u32> = (0..nu).map(|_| self.pick_vr_of(prefer, guided)).collect();
        let knowns: Vec<u32> = (0..nk).map(|_| self.pick_vr_of(&t.real_inputs, guided)).collect();
        let moderate = [1.0, -1.0, 0.5, 2.0, 1e-3, -1e3, 0.0];
        let seed: Vec<f64> = (0..nk)
            .map(|_| {
                if !guided && self.d().percent(25) {
                    if self.d().percent(70) {
                        self.d().pick(&SPECIAL_REALS)
                    } else {
                        f64::from_bits(self.d().u64())
                    }
                } else {
                    self.d().pick(&moderate)
                }
            })
            .collect();
        let (nu_passed, absurd_u) = self.pick_count(nu, guided);
        let (nk_passed, absurd_k) = self.pick_count(nk, guided);
        let nulls: [bool; 4] = std::array::from_fn(|_| !guided && self.d().percent(3));
        const SENTINEL: u64 = 0x7ff8_dead_beef_0003;
        let mut out = vec![f64::from_bits(SENTINEL); nu];
        let c = self.c(target);
        let before = self.errors(target);
        let call = |c: fmi2Component, seed: &[f64], out: &mut [f64]| unsafe {
            fmi2GetDirectionalDerivative(
                c,
                if nulls[0] { ptr::null() } else { unknowns.as_ptr() },
                nu_passed,
                if nulls[1] { ptr::null() } else { knowns.as_ptr() },
                nk_passed,
                if nulls[2] { ptr::null() } else { seed.as_ptr() },
                if nulls[3] { ptr::null_mut() } else { out.as_mut_ptr() },
            )
        };
        let status = call(c, &seed, &mut out);
        let (used_u, used_k) = (nu_passed.min(nu), nk_passed.min(nk));
        self.log_call(|| {
            format!(
                "fmi2GetDirectionalDerivative(unknowns={:?}, knowns={:?}, dv={:?}, n={nu_passed},{nk_passed}, nulls={nulls:?}) -> {status:?}",
                &unknowns[..used_u],
                &knowns[..used_k],
                &seed[..used_k]
            )
        });
        let simulated = self.model(target).is_some_and(|m| m.simulated);
        let null_refused = (nu_passed > 0 && (nulls[0] || nulls[3])) || (nk_passed > 0 && (nulls[1] || nulls[2]));
        let mut valid = t.directional() && simulated && !absurd_u && !absurd_k && !null_refused;
        for &vr in &unknowns[..used_u] {
            valid &= t.real_outputs.contains(&vr);
        }
        for k in 0..used_k {
            valid &= t.real_inputs.contains(&knowns[k]) && seed[k].is_finite();
        }
        // A nonlinear dependency on an input at a bound of its range may have no finite slope
        // there (the track FMUs: ∂suspensionForce/∂staticLoad at staticLoad = 0, where the
        // Hertz compression's slope ~ Q^(-1/3) is unbounded): the layer refuses it.
        let inputs_now = self.model(target).map(|m| m.inputs.clone()).unwrap_or_default();
        let at_bound = |m: usize| {
            let Some(p) = t.inputs.iter().position(|v| v.value_reference == knowns[m]) else { return false };
            let (Some(v), Some(&x)) = (t.inputs.get(p), inputs_now.get(p)) else { return false };
            v.min == Some(x) || v.max == Some(x)
        };
        let singular = (0..used_u).any(|k| {
            (0..used_k).any(|m| seed[m] != 0.0 && t.dependencies.get(&(unknowns[k], knowns[m])).copied().unwrap_or(false) && at_bound(m))
        });
        let expect = match (valid, singular) {
            (false, _) => Expect::Error,
            (true, false) => Expect::Ok,
            (true, true) => Expect::Either,
        };
        let expect = self.gate(target, F::GetDirectionalDerivative, expect);
        self.check(target, F::GetDirectionalDerivative, status, expect, before, "directional derivative");
        let written = out.iter().position(|x| x.to_bits() != SENTINEL);
        if status != fmi2OK {
            if written.is_some() {
                self.fail("a refused fmi2GetDirectionalDerivative wrote values".into());
            }
            return;
        }
        if out[used_u..].iter().any(|x| x.to_bits() != SENTINEL) {
            self.fail(format!("fmi2GetDirectionalDerivative wrote past nUnknown = {nu_passed}"));
        }
        let nominal = self.model(target).is_some_and(|m| m.nominal);
        let moderate_seed = seed[..used_k].iter().all(|x| x.abs() <= 1e3);
        for k in 0..used_u {
            let name = variable(unknowns[k]).map_or("?", |v| v.name);
            let seeded = |m: usize| seed[m] != 0.0 && t.dependencies.contains_key(&(unknowns[k], knowns[m]));
            if !(0..used_k).any(seeded) && out[k] != 0.0 {
                self.fail(format!("fmi2GetDirectionalDerivative: d{name} = {} though it declares no dependency on a known seeded", out[k]));
            }
            if !out[k].is_finite() {
                if nominal && moderate_seed {
                    self.fail(format!("fmi2GetDirectionalDerivative: d{name} = {} with nominal parameters and seeds", out[k]));
                } else {
                    self.note("non-finite directional derivative (wild parameters or seed)");
                }
            }
        }
        // The negated seed, now and then (and on every guided call): the negated result.
        if guided || self.d().percent(25) {
            let negated: Vec<f64> = seed.iter().map(|x| -x).collect();
            let mut again = vec![f64::from_bits(SENTINEL); nu];
            let status = call(c, &negated, &mut again);
            self.count(F::GetDirectionalDerivative, status);
            let mismatch = (0..used_u).find(|&k| out[k].is_finite() && again[k] != -out[k]);
            if status != fmi2OK || mismatch.is_some() {
                let k = mismatch.unwrap_or(0);
                self.fail(format!(
                    "fmi2GetDirectionalDerivative with the seed negated: {status:?}, {:?} for {:?}",
                    again.get(k),
                    out.get(k).map(|x| -x)
                ));
            }
        }
    }

    // ---- stepping --------------------------------------------------------------------------

    fn do_step(&mut self, i: usize, guided: bool) {
        let target = if guided { Target::Live(i) } else { self.target(i) };
        let Some(m) = self.model(target).cloned() else {
            let status = unsafe { fmi2DoStep(self.c(target), 0.0, 1e-4, fmi2False) };
            self.log_call(|| format!("fmi2DoStep on no instance -> {status:?}"));
            self.check(target, F::DoStep, status, Expect::Error, 0, "step of no instance");
            return;
        };
        let dt = m.time_step();
        let wild_h = !guided && self.d().percent(25);
        let h = if wild_h {
            match self.d().below(6) {
                0 => self.d().pick(&SPECIAL_REALS),
                1 => dt * (1.0 + 1e-9),                       // just over one step: two sub-steps
                2 => dt * self.d().unit(),                    // a fraction of a step: a new sub-step size
                3 => 1e5 * self.d().pick(&[1.0, 10.0, 1e10]), // far too many sub-steps
                4 => 5e-324,
                _ => f64::from_bits(self.d().u64()),
            }
        } else {
            dt * (1 + self.d().below(10)) as f64
        };
        // Legal but slow (10^4 to 2·10^8 sub-steps): sent as a step far too long instead.
        let h = if h.is_finite() && h / dt > 1e4 && h / dt <= 2e8 { dt * 1e9 } else { h };
        let t = m.time;
        let wild_t = !guided && self.d().percent(25);
        let cp = if wild_t {
            match self.d().below(8) {
                0 => self.d().pick(&SPECIAL_REALS),
                1 => t + 1e-6 * t.abs().max(1.0),     // off by far more than round-off
                2 => t - h,                           // a step repeated
                3 => t + h,                           // a step skipped
                4 => f64::from_bits(t.to_bits() + 1), // one ulp: accepted
                5 => t + 1e-12 * t.abs().max(1.0),    // far inside the tolerance
                6 => t + 3e-9 * t.abs().max(1.0),     // just outside
                _ => f64::from_bits(self.d().u64()),
            }
        } else if self.d().percent(50) {
            m.host_time // the host's own sum
        } else {
            t
        };
        let no_set_prior = fmi2Boolean::from(self.d().percent(50));
        let before = self.errors(target);
        let status = unsafe { fmi2DoStep(self.c(target), cp, h, no_set_prior) };
        self.log_call(|| format!("fmi2DoStep(cp={cp:e}, H={h:e}) at t={t:e}, dt={dt:e} -> {status:?}"));
        // Expectation: the documented tolerance is 1e-9·max(1 s, |t|); a communication point
        // well inside it must be accepted, one well outside refused, in between either.
        let scale = t.abs().max(1.0);
        let deviation = (cp - t).abs();
        let time_ok = if !cp.is_finite() || deviation > 2e-9 * scale {
            Expect::Error
        } else if deviation <= 0.5e-9 * scale {
            Expect::Ok
        } else {
            Expect::Either
        };
        // Refused: not a step, or more than MAX_STEPS_PER_CALL (1e8) sub-steps.
        let h_ok = if !h.is_finite() || h <= 0.0 || h / dt > 2e8 {
            Expect::Error
        } else if h / dt > 5e7 || !m.nominal || h < 1e-3 * dt {
            Expect::Either
        } else {
            Expect::Ok
        };
        // Input derivatives set for this step: the inputs ramp through it, and a ramp that ends
        // outside an input's [min, max] is refused (after the checks of H and the time, which
        // refuse alike, before the model runs).
        let ramp_ok = !m.ramps() || m.ramp_in_range(h);
        let legal_expect = match (time_ok, h_ok) {
            (Expect::Error, _) | (_, Expect::Error) => Expect::Error,
            _ if !ramp_ok => Expect::Error,
            (Expect::Ok, Expect::Ok) => Expect::Ok,
            _ => Expect::Either,
        };
        if !ramp_ok && time_ok != Expect::Error && h_ok != Expect::Error && legal(F::DoStep, m.state) {
            self.stats.ramps_refused += 1;
        }
        let expect = self.gate(target, F::DoStep, legal_expect);
        self.check(target, F::DoStep, status, expect, before, &format!("cp - t = {:e}, H/dt = {:e}", cp - t, h / dt));
        let Target::Live(j) = target else { return };
        if self.pool[j].model.state != St::StepComplete {
            return;
        }
        if status != fmi2OK {
            if expect == Expect::Either {
                // Either refused (state and time unchanged) or run and overflowed (wild
                // parameters; documented: the instance goes to Error). fmi2GetRealStatus, legal
                // in StepComplete only, tells which.
                let mut now = f64::NAN;
                let s = unsafe { fmi2GetRealStatus(self.pool[j].c, fmi2LastSuccessfulTime, &mut now) };
                self.count(F::GetRealStatus, s);
                if s == fmi2Error {
                    self.note("fmi2DoStep with wild parameters became non-finite: state Error");
                    // Documented: the run is dropped as after a failed initialization (so
                    // outputs read in Error may be refused, which the standard allows there).
                    let model = &mut self.pool[j].model;
                    model.state = St::Error;
                    model.simulated = false;
                    self.state_taken_back(j, "after a step that became non-finite");
                    return;
                }
            }
            // A refused step leaves the time exactly as it was.
            self.expect_time(j, "after a refused step");
            return;
        }
        // The FMU's time moved by H (to the round-off of whole steps).
        let mut now = f64::NAN;
        let s = unsafe { fmi2GetRealStatus(self.pool[j].c, fmi2LastSuccessfulTime, &mut now) };
        self.count(F::GetRealStatus, s);
        let expected = t + h;
        let off = (now - expected).abs();
        if s != fmi2OK || off.is_nan() || off > 1e-12 * (t.abs() + h).max(1.0) {
            self.fail(format!(
                "after fmi2DoStep(H = {h:e}) from t = {t:e}: fmi2LastSuccessfulTime = {now:e} ({s:?}), expected {expected:e}"
            ));
        }
        let model = &mut self.pool[j].model;
        model.time = now;
        model.host_time = cp + h;
        // The derivatives held for this step only; the inputs are where their ramps took them,
        // u + rate·H (the layer's arithmetic).
        if model.ramps() {
            self.stats.ramped_steps += 1;
            for (u, &rate) in model.inputs.iter_mut().zip(&model.rates) {
                if rate != 0.0 {
                    *u += rate * h;
                }
            }
        }
        model.rates.fill(0.0);
        if model.nominal {
            // Also after a sub-step far below Δt.
            self.outputs_finite(j, &format!("after fmi2DoStep(H = {h:e})"));
        }
    }

    // ---- FMU states ------------------------------------------------------------------------

    /// A state the FMU hands out now must be taken back by the same instance (fmi2GetFMUstate,
    /// fmi2SetFMUstate and fmi2FreeFMUstate are legal in every state but Fatal); the instance's
    /// model is unchanged by the round trip.
    fn state_taken_back(&mut self, j: usize, context: &str) {
        let c = self.pool[j].c;
        let mut h: fmi2FMUstate = ptr::null_mut();
        let get = unsafe { fmi2GetFMUstate(c, &mut h) };
        self.count(F::GetFMUstate, get);
        let set = if get == fmi2OK { unsafe { fmi2SetFMUstate(c, h) } } else { fmi2Error };
        self.count(F::SetFMUstate, set);
        let free = unsafe { fmi2FreeFMUstate(c, &mut h) };
        self.count(F::FreeFMUstate, free);
        if set == fmi2OK {
            // fmi2SetFMUstate clears the input derivatives set for the next step.
            self.pool[j].model.rates.fill(0.0);
        }
        if (get, set, free) != (fmi2OK, fmi2OK, fmi2OK) {
            let last = self.pool[j].sink.borrow().last.clone();
            self.fail(format!("{context}: fmi2GetFMUstate {get:?}, fmi2SetFMUstate {set:?}, fmi2FreeFMUstate {free:?}; last log: {last}"));
        }
    }

    /// A handle value to pass: a slot's, a stale copy, another instance's, garbage or NULL.
    fn pick_handle(&mut self, i: usize) -> fmi2FMUstate {
        match self.d().below(100) {
            0..=69 => {
                let n = self.pool[i].slots.len();
                let k = self.d().below(n);
                self.pool[i].slots[k]
            }
            70..=79 if !self.stale_states.is_empty() => {
                let n = self.stale_states.len();
                let k = self.d().below(n);
                let h = self.stale_states[k];
                // An address the allocator has given to a newer state is no longer stale: the
                // garbage pointer stands in (refused alike), so the run does not depend on
                // where the allocator put things.
                if self.pool.iter().any(|inst| inst.live_states.get(&(h as usize)).is_some()) {
                    self.garbage.as_mut_ptr().cast()
                } else {
                    h
                }
            }
            80..=87 if self.pool.len() > 1 => {
                let n = self.pool.len();
                let j = self.d().below(n);
                let handles: Vec<usize> = self.pool[j].live_states.keys().copied().collect();
                if handles.is_empty() {
                    ptr::null_mut()
                } else {
                    handles[self.d().below(handles.len())] as fmi2FMUstate
                }
            }
            88..=93 => self.garbage.as_mut_ptr().cast(),
            _ => ptr::null_mut(),
        }
    }

    /// What handle `h` is to instance `i`: Some(content) when alive and its own.
    fn own(&self, i: usize, h: fmi2FMUstate) -> Option<Option<Model>> {
        self.pool[i].live_states.get(&(h as usize)).cloned()
    }

    fn get_fmu_state(&mut self, i: usize, guided: bool) {
        let target = if guided { Target::Live(i) } else { self.target(i) };
        let Target::Live(j) = target else {
            let mut h: fmi2FMUstate = ptr::null_mut();
            let status = unsafe { fmi2GetFMUstate(self.c(target), &mut h) };
            self.check(target, F::GetFMUstate, status, Expect::Error, 0, "no instance");
            return;
        };
        let slot = {
            let n = self.pool[j].slots.len();
            self.d().below(n)
        };
        let null_pointer = !guided && self.d().percent(5);
        // The handle variable: its slot's value, or (a host bug) something else.
        let mut handle = if guided || self.d().percent(80) { self.pool[j].slots[slot] } else { self.pick_handle(j) };
        let given = handle;
        let before = self.errors(target);
        let status = unsafe { fmi2GetFMUstate(self.pool[j].c, if null_pointer { ptr::null_mut() } else { &mut handle }) };
        self.log_call(|| format!("fmi2GetFMUstate(*h={given:?}, null={null_pointer}) -> {status:?}, h={handle:?}"));
        let own = given.is_null() || self.own(j, given).is_some();
        let expect = self.gate(target, F::GetFMUstate, if !null_pointer && own { Expect::Ok } else { Expect::Error });
        self.check(target, F::GetFMUstate, status, expect, before, "get FMU state");
        if status != fmi2OK {
            if handle != given {
                self.fail("a refused fmi2GetFMUstate changed the handle".into());
            }
            return;
        }
        if !given.is_null() && handle != given {
            self.fail("fmi2GetFMUstate on an existing handle did not reuse it".into());
        }
        if handle.is_null() {
            self.fail("fmi2GetFMUstate returned fmi2OK and a NULL handle".into());
            return;
        }
        let model = self.pool[j].model.clone();
        self.pool[j].live_states.insert(handle as usize, Some(model));
        // The host overwrote its slot variable (a handle held only there is then leaked to
        // the host, but still owned by the instance, which frees it with itself).
        self.pool[j].slots[slot] = handle;
    }

    fn set_fmu_state(&mut self, i: usize, guided: bool) {
        let target = if guided { Target::Live(i) } else { self.target(i) };
        let Target::Live(j) = target else {
            let h = self.pick_handle(i);
            let status = unsafe { fmi2SetFMUstate(self.c(target), h) };
            self.check(target, F::SetFMUstate, status, Expect::Error, 0, "no instance");
            return;
        };
        let h = if guided {
            let live: Vec<usize> = self.pool[j].live_states.keys().copied().collect();
            if live.is_empty() {
                ptr::null_mut()
            } else {
                live[self.d().below(live.len())] as fmi2FMUstate
            }
        } else {
            self.pick_handle(j)
        };
        let own = self.own(j, h);
        let before = self.errors(target);
        let status = unsafe { fmi2SetFMUstate(self.pool[j].c, h) };
        self.log_call(|| format!("fmi2SetFMUstate({h:?}, own={}) -> {status:?}", own.is_some()));
        let legal_expect = match &own {
            Some(Some(_)) => Expect::Ok,
            Some(None) => Expect::Either, // forged content
            None => Expect::Error,
        };
        let expect = self.gate(target, F::SetFMUstate, legal_expect);
        self.check(target, F::SetFMUstate, status, expect, before, "set FMU state");
        if status != fmi2OK || expect == Expect::Error {
            return;
        }
        match own.unwrap() {
            Some(model) => {
                // The restored state has no input derivatives (fmi2SetFMUstate clears them).
                self.pool[j].model = Model { rates: vec![0.0; model.rates.len()], ..model };
                if self.pool[j].model.state == St::StepComplete {
                    self.expect_time(j, "after fmi2SetFMUstate");
                }
            }
            None => self.after_forged_state(j),
        }
    }

    /// The instance holds a state restored from a forged blob the FMU accepted: poke it a
    /// little (any status but Fatal), then reset, which must work from any state but Fatal.
    fn after_forged_state(&mut self, j: usize) {
        self.note("forged blob accepted and restored");
        let c = self.pool[j].c;
        for k in 0..3 {
            let mut t = 0.0;
            let s = unsafe { fmi2GetRealStatus(c, fmi2LastSuccessfulTime, &mut t) };
            self.count(F::GetRealStatus, s);
            let s2 = unsafe { fmi2DoStep(c, t, 1e-4 * f64::from(k + 1), fmi2False) };
            self.count(F::DoStep, s2);
            let vr = table().real_outputs[0];
            let mut x = 0.0;
            let s3 = unsafe { fmi2GetReal(c, &vr, 1, &mut x) };
            self.count(F::GetReal, s3);
            for s in [s, s2, s3] {
                if s != fmi2OK && s != fmi2Error {
                    self.fail(format!("after restoring a forged state: status {s:?}"));
                }
            }
        }
        let status = unsafe { fmi2Reset(c) };
        self.count(F::Reset, status);
        if status != fmi2OK {
            self.fail(format!("fmi2Reset after restoring a forged state returned {status:?}"));
        }
        self.pool[j].model = Model::fresh();
        self.small_track(j);
    }

    fn free_fmu_state(&mut self, i: usize, guided: bool) {
        let target = if guided { Target::Live(i) } else { self.target(i) };
        let Target::Live(j) = target else {
            let mut h = self.pick_handle(i);
            let status = unsafe { fmi2FreeFMUstate(self.c(target), &mut h) };
            self.check(target, F::FreeFMUstate, status, Expect::Error, 0, "no instance");
            return;
        };
        let slot = {
            let n = self.pool[j].slots.len();
            self.d().below(n)
        };
        let from_slot = guided || self.d().percent(75);
        let mut handle = if from_slot { self.pool[j].slots[slot] } else { self.pick_handle(j) };
        let given = handle;
        let null_pointer = !guided && self.d().percent(5);
        let own = self.own(j, given).is_some();
        let before = self.errors(target);
        let status = unsafe { fmi2FreeFMUstate(self.pool[j].c, if null_pointer { ptr::null_mut() } else { &mut handle }) };
        self.log_call(|| format!("fmi2FreeFMUstate(*h={given:?}, own={own}, null={null_pointer}) -> {status:?}"));
        // NULL pointer or NULL handle: ignored (fmi2OK). Own: freed, the variable set to NULL.
        let legal_expect = if null_pointer || given.is_null() || own { Expect::Ok } else { Expect::Error };
        let expect = self.gate(target, F::FreeFMUstate, legal_expect);
        self.check(target, F::FreeFMUstate, status, expect, before, "free FMU state");
        if status != fmi2OK || null_pointer || given.is_null() {
            if handle != given {
                self.fail("fmi2FreeFMUstate changed a handle it did not free".into());
            }
            return;
        }
        if !handle.is_null() {
            self.fail("fmi2FreeFMUstate did not set the handle to NULL".into());
        }
        self.pool[j].live_states.remove(&(given as usize));
        for s in &mut self.pool[j].slots {
            if *s == given {
                *s = ptr::null_mut();
            }
        }
        self.push_stale(given);
        // The double free the API invites: the same host variable again (now NULL: a no-op),
        // and a stale copy of the handle (refused, unless the allocator has already given
        // the address to a newer state of this instance, which it cannot have here).
        if self.d().percent(50) {
            let before = self.errors(target);
            let status = unsafe { fmi2FreeFMUstate(self.pool[j].c, &mut handle) };
            self.check(target, F::FreeFMUstate, status, Expect::Ok, before, "second free of the same variable");
            let mut stale = given;
            let before = self.errors(target);
            let status = unsafe { fmi2FreeFMUstate(self.pool[j].c, &mut stale) };
            self.check(target, F::FreeFMUstate, status, Expect::Error, before, "free of a stale copy");
            if stale != given {
                self.fail("a refused fmi2FreeFMUstate changed the stale copy".into());
            }
        }
    }

    fn serialize(&mut self, i: usize, guided: bool) {
        let target = if guided { Target::Live(i) } else { self.target(i) };
        let Target::Live(j) = target else {
            let mut size = 0usize;
            let h = self.pick_handle(i);
            let status = unsafe { fmi2SerializedFMUstateSize(self.c(target), h, &mut size) };
            self.check(target, F::SerializedFMUstateSize, status, Expect::Error, 0, "no instance");
            return;
        };
        let h = if guided || self.d().percent(60) {
            let live: Vec<usize> = self.pool[j].live_states.keys().copied().collect();
            if live.is_empty() {
                ptr::null_mut()
            } else {
                live[self.d().below(live.len())] as fmi2FMUstate
            }
        } else {
            self.pick_handle(j)
        };
        let own = self.own(j, h);
        let null_size = !guided && self.d().percent(5);
        let mut size = usize::MAX;
        let c = self.pool[j].c;
        let before = self.errors(target);
        let status = unsafe { fmi2SerializedFMUstateSize(c, h, if null_size { ptr::null_mut() } else { &mut size }) };
        self.log_call(|| format!("fmi2SerializedFMUstateSize({h:?}, own={}) -> {status:?} {size}", own.is_some()));
        let expect = self.gate(target, F::SerializedFMUstateSize, if own.is_some() && !null_size { Expect::Ok } else { Expect::Error });
        self.check(target, F::SerializedFMUstateSize, status, expect, before, "size");
        // Serialize with the right size, a bigger one, a smaller one, or a NULL buffer.
        let exact = if status == fmi2OK { size } else { 64 };
        let (given, capacity, null_buffer) = match if guided { 0 } else { self.d().below(6) } {
            0 | 1 => (exact, exact, false),
            2 => (exact + 13, exact + 13, false),
            3 => (exact.saturating_sub(1), exact, false),
            4 => (0, exact, false),
            _ => (exact, exact, true),
        };
        let mut buffer = vec![0xa5u8; capacity];
        let before = self.errors(target);
        let status = unsafe { fmi2SerializeFMUstate(c, h, if null_buffer { ptr::null_mut() } else { buffer.as_mut_ptr().cast() }, given) };
        self.log_call(|| format!("fmi2SerializeFMUstate({h:?}, size={given}/{exact}, null={null_buffer}) -> {status:?}"));
        let fits = given >= exact && given > 0 && !null_buffer && size != usize::MAX;
        let expect = self.gate(target, F::SerializeFMUstate, if own.is_some() && fits { Expect::Ok } else { Expect::Error });
        self.check(target, F::SerializeFMUstate, status, expect, before, "serialize");
        if status == fmi2OK {
            if let Some(Some(model)) = own {
                buffer.truncate(exact);
                let blobs = &mut self.pool[j].blobs;
                if blobs.len() >= 4 {
                    blobs.remove(0);
                }
                blobs.push((buffer, model));
            }
        }
    }

    fn deserialize(&mut self, i: usize, guided: bool) {
        let target = if guided { Target::Live(i) } else { self.target(i) };
        let Target::Live(j) = target else {
            let mut h: fmi2FMUstate = ptr::null_mut();
            let status = unsafe { fmi2DeSerializeFMUstate(self.c(target), ptr::null(), 0, &mut h) };
            self.check(target, F::DeSerializeFMUstate, status, Expect::Error, 0, "no instance");
            return;
        };
        // A blob: one of this or another instance's, mutated or not, or random bytes.
        let others: Vec<(Vec<u8>, Model)> = self.pool.iter().flat_map(|p| p.blobs.iter().cloned()).collect();
        let (mut bytes, mut content) = if !others.is_empty() && (guided || self.d().percent(80)) {
            let (b, m) = others[self.d().below(others.len())].clone();
            (b, Some(m))
        } else {
            let n = self.d().pick(&[0usize, 1, 8, 55, 56, 57, 200, 1000]);
            ((0..n).map(|_| self.source.byte()).collect(), None)
        };
        let mut forged = false;
        if !guided && content.is_some() && self.d().percent(60) {
            let original = bytes.clone();
            forged = self.mutate(&mut bytes);
            if bytes != original {
                content = None;
            } else {
                forged = false;
            }
        }
        let null_bytes = !guided && self.d().percent(4);
        let null_pointer = !guided && self.d().percent(4);
        let slot = {
            let n = self.pool[j].slots.len();
            self.d().below(n)
        };
        let mut handle = if guided || self.d().percent(85) { self.pool[j].slots[slot] } else { self.pick_handle(j) };
        let given = handle;
        let size = if null_bytes && self.d().percent(50) { 0 } else { bytes.len() };
        let before = self.errors(target);
        let status = unsafe {
            fmi2DeSerializeFMUstate(
                self.pool[j].c,
                if null_bytes { ptr::null() } else { bytes.as_ptr().cast() },
                size,
                if null_pointer { ptr::null_mut() } else { &mut handle },
            )
        };
        self.log_call(|| {
            format!(
                "fmi2DeSerializeFMUstate({} bytes, known={}, forged={forged}, *h={given:?}) -> {status:?}",
                bytes.len(),
                content.is_some()
            )
        });
        let handle_ok = given.is_null() || self.own(j, given).is_some();
        let current = self.pool[j].model.parameter_bits();
        let legal_expect = if null_pointer || null_bytes || !handle_ok {
            Expect::Error
        } else {
            match &content {
                // A blob of this FMU: accepted exactly when saved with the current parameters.
                Some(m) if m.parameter_bits() == current => Expect::Ok,
                Some(_) => Expect::Error,
                // Mutated with a valid checksum: the decoder decides.
                None if forged => Expect::Either,
                None => Expect::Error,
            }
        };
        let expect = self.gate(target, F::DeSerializeFMUstate, legal_expect);
        self.check(target, F::DeSerializeFMUstate, status, expect, before, "deserialize");
        if status != fmi2OK {
            if handle != given {
                self.fail("a refused fmi2DeSerializeFMUstate changed the handle".into());
            }
            return;
        }
        if forged {
            self.note("forged blob accepted by fmi2DeSerializeFMUstate");
        }
        if handle.is_null() || (!given.is_null() && handle != given) {
            self.fail(format!("fmi2DeSerializeFMUstate returned handle {handle:?} for {given:?}"));
            return;
        }
        self.pool[j].live_states.insert(handle as usize, content);
        self.pool[j].slots[slot] = handle;
    }

    /// Mutates a valid blob; returns true when the checksum was recomputed (so the decoder,
    /// not the CRC, must catch the damage).
    fn mutate(&mut self, bytes: &mut Vec<u8>) -> bool {
        let mut recrc = false;
        for _ in 0..1 + self.d().below(3) {
            let n = bytes.len();
            if n == 0 {
                break;
            }
            match self.d().below(9) {
                0 => {
                    let k = self.d().below(n);
                    bytes[k] ^= 1 << self.d().below(8);
                }
                1 => {
                    let k = self.d().below(n);
                    bytes[k] = self.source.byte();
                }
                2 => {
                    let k = self.d().below(n);
                    bytes.truncate(k);
                }
                3 => {
                    let extra = 1 + self.d().below(16);
                    bytes.extend((0..extra).map(|_| self.source.byte()));
                }
                4 if bytes.len() >= 52 => {
                    // A payload length that lies.
                    let len = self.d().pick(&[0u64, 1, u64::MAX, (n as u64).wrapping_mul(3), 1 << 40]);
                    bytes[44..52].copy_from_slice(&len.to_le_bytes());
                }
                _ if bytes.len() > 56 => {
                    // Payload damage with a valid checksum: a byte, a run, or an f64-sized field.
                    let k = 56 + self.d().below(bytes.len() - 56);
                    match self.d().below(3) {
                        0 => bytes[k] = self.source.byte(),
                        1 => {
                            let end = (k + 8).min(bytes.len());
                            let x = self.d().pick(&SPECIAL_REALS).to_le_bytes();
                            bytes[k..end].copy_from_slice(&x[..end - k]);
                        }
                        _ => {
                            let end = (k + 1 + self.d().below(16)).min(bytes.len());
                            for b in &mut bytes[k..end] {
                                *b = 0xff;
                            }
                        }
                    }
                    recrc = true;
                }
                _ => {}
            }
        }
        if recrc && bytes.len() >= 56 {
            let payload_len = (bytes.len() - 56) as u64;
            bytes[44..52].copy_from_slice(&payload_len.to_le_bytes());
            let mut crc_input = bytes[..52].to_vec();
            crc_input.extend_from_slice(&bytes[56..]);
            let checksum = crc32(&crc_input);
            bytes[52..56].copy_from_slice(&checksum.to_le_bytes());
        }
        recrc
    }

    // ---- the legal check -------------------------------------------------------------------

    /// A legal sequence on instance `i` (reset first) or, with `i = None`, on a fresh instance:
    /// small track → setup → initialize → CHECK_STEPS steps of Δt; the contact forces must
    /// be the reference run's, bit for bit, and the FMU's time n·Δt.
    pub fn legal_check(&mut self, i: Option<usize>) {
        self.stats.checks += 1;
        let (c, owned) = match i {
            Some(i) if i < self.pool.len() && self.pool[i].model.state != St::Fatal => {
                let c = self.pool[i].c;
                if unsafe { fmi2Reset(c) } != fmi2OK {
                    self.fail("legal check: fmi2Reset failed".into());
                    return;
                }
                self.pool[i].model = Model::fresh();
                (c, None)
            }
            _ => {
                let sink = Box::new(RefCell::new(Sink { name: "check".into(), ..Sink::default() }));
                let cb = Box::new(callbacks(&sink, true));
                let guid = CString::new(table().case.fmu.guid()).unwrap();
                let c = unsafe { fmi2Instantiate(c"check".as_ptr(), fmi2CoSimulation, guid.as_ptr(), ptr::null(), &*cb, 0, 0) };
                if c.is_null() {
                    self.fail("legal check: fmi2Instantiate failed".into());
                    return;
                }
                (c, Some((sink, cb)))
            }
        };
        let t = table();
        let mut ok = true;
        for values in [&t.design_integers, &t.design_reals] {
            let vrs: Vec<u32> = values.iter().map(|&(vr, _)| vr).collect();
            let status = match values.first() {
                None => continue,
                Some((_, Value::Integer(_))) => {
                    let xs: Vec<i32> = values.iter().map(|&(_, v)| v.as_f64() as i32).collect();
                    unsafe { fmi2SetInteger(c, vrs.as_ptr(), vrs.len(), xs.as_ptr()) }
                }
                Some(_) => {
                    let xs: Vec<f64> = values.iter().map(|&(_, v)| v.as_f64()).collect();
                    unsafe { fmi2SetReal(c, vrs.as_ptr(), vrs.len(), xs.as_ptr()) }
                }
            };
            ok &= status == fmi2OK;
            self.stats.calls += 1;
        }
        let vrs: Vec<u32> = t.tiny.iter().map(|&(vr, _)| vr).collect();
        let values: Vec<i32> = t.tiny.iter().map(|&(_, v)| v).collect();
        ok &= unsafe { fmi2SetInteger(c, vrs.as_ptr(), vrs.len(), values.as_ptr()) } == fmi2OK;
        ok &= unsafe { fmi2SetupExperiment(c, fmi2False, 0.0, 0.0, fmi2False, 0.0) } == fmi2OK;
        ok &= unsafe { fmi2EnterInitializationMode(c) } == fmi2OK;
        ok &= unsafe { fmi2ExitInitializationMode(c) } == fmi2OK;
        self.stats.calls += 4;
        if !ok {
            self.fail("legal check: initialization failed".into());
        }
        let dt = t.dt;
        let reference = reference_outputs(t);
        let mut host_time = 0.0;
        let mut values = vec![f64::NAN; t.real_outputs.len()];
        // Input derivatives 0 (and −0) before every other step, where the FMU interpolates
        // inputs: no ramp, the same run bit for bit.
        let inputs = &t.continuous_inputs;
        let orders = vec![1; inputs.len()];
        for (k, expected) in reference.iter().enumerate() {
            if t.interpolates_inputs && k % 2 == 1 {
                let zeros = vec![if k % 4 == 1 { 0.0 } else { -0.0 }; inputs.len()];
                let status = unsafe { fmi2SetRealInputDerivatives(c, inputs.as_ptr(), inputs.len(), orders.as_ptr(), zeros.as_ptr()) };
                self.stats.calls += 1;
                if status != fmi2OK {
                    self.fail(format!("legal check, step {}: fmi2SetRealInputDerivatives of zeros returned {status:?}", k + 1));
                }
            }
            let status = unsafe { fmi2DoStep(c, host_time, dt, fmi2True) };
            host_time += dt;
            let status2 = unsafe { fmi2GetReal(c, t.real_outputs.as_ptr(), t.real_outputs.len(), values.as_mut_ptr()) };
            self.stats.calls += 2;
            let differs = values.iter().zip(expected).position(|(x, e)| x.to_bits() != *e);
            if status != fmi2OK || status2 != fmi2OK || differs.is_some() {
                let j = differs.unwrap_or(0);
                let name = t.outputs.iter().filter(|v| v.ty == VarType::Real).nth(j).map_or("?", |v| v.name);
                self.fail(format!(
                    "legal check, step {}: {status:?}/{status2:?}, {name} {}, reference {}",
                    k + 1,
                    values[j],
                    f64::from_bits(expected[j])
                ));
                break;
            }
        }
        let mut time = f64::NAN;
        unsafe { fmi2GetRealStatus(c, fmi2LastSuccessfulTime, &mut time) };
        self.stats.calls += 1;
        if time.to_bits() != (CHECK_STEPS as f64 * dt).to_bits() {
            self.fail(format!("legal check: time {time:e} is not {} · Δt", CHECK_STEPS));
        }
        match i {
            Some(i) if owned.is_none() => {
                // The instance goes on being fuzzed from StepComplete.
                let m = &mut self.pool[i].model;
                m.parameters = Model::fresh().parameters;
                let tiny = t.tiny.iter().map(|&(vr, v)| (vr, Value::Integer(v)));
                for (vr, value) in t.design_integers.iter().chain(&t.design_reals).copied().chain(tiny) {
                    let k = t.parameters.iter().position(|v| v.value_reference == vr).unwrap();
                    m.parameters[k] = value;
                }
                m.state = St::StepComplete;
                m.simulated = true;
                m.time = time;
                m.host_time = host_time;
            }
            _ => unsafe { fmi2FreeInstance(c) },
        }
    }

    /// Legal checks on every live instance and on a fresh one.
    pub fn check_all(&mut self) {
        for i in 0..self.pool.len() {
            self.legal_check(Some(i));
        }
        self.legal_check(None);
    }

    pub fn pool_len(&self) -> usize {
        self.pool.len()
    }
}

impl<S: Source> Drop for Fuzzer<S> {
    fn drop(&mut self) {
        while !self.pool.is_empty() {
            self.free_instance(0);
        }
    }
}

/// The nominal values `entries` give for the variable `name`: by its full name, or by an
/// entry `.member` that `name` ends with (every wheel's `wheel[i].member`).
fn nominal<T>(entries: &'static [(&'static str, &'static [T])], name: &str) -> Option<&'static [T]> {
    entries.iter().find(|(key, _)| *key == name || (key.starts_with('.') && name.ends_with(key))).map(|(_, values)| *values)
}

/// CRC-32 (IEEE, reflected), as the blob format uses (crc32fast's).
fn crc32(bytes: &[u8]) -> u32 {
    static TABLE: OnceLock<[u32; 256]> = OnceLock::new();
    let table = TABLE.get_or_init(|| {
        let mut t = [0u32; 256];
        for (i, entry) in t.iter_mut().enumerate() {
            let mut c = i as u32;
            for _ in 0..8 {
                c = if c & 1 != 0 { 0xedb8_8320 ^ (c >> 1) } else { c >> 1 };
            }
            *entry = c;
        }
        t
    });
    let mut crc = !0u32;
    for &b in bytes {
        crc = table[((crc ^ u32::from(b)) & 0xff) as usize] ^ (crc >> 8);
    }
    !crc
}

/// A seeded run of `sequences` sequences on the FMU of `case`, with a legal check every
/// `check_every` sequences and on every instance at the end. Returns the statistics and the
/// failures.
pub fn run_seeded(case: Case, seed: u64, sequences: u64, check_every: u64) -> (Stats, Vec<String>) {
    let mut fuzzer = Fuzzer::new(case, SplitMix64::new(seed));
    for k in 0..sequences {
        if !fuzzer.sequence() {
            break;
        }
        if check_every > 0 && (k + 1) % check_every == 0 {
            let n = fuzzer.pool_len();
            if n > 0 {
                let i = (k as usize / check_every as usize) % n;
                fuzzer.legal_check(Some(i));
            }
        }
        if fuzzer.failures.len() >= 20 {
            break;
        }
    }
    fuzzer.check_all();
    let stats = fuzzer.stats.clone();
    let failures = std::mem::take(&mut fuzzer.failures);
    (stats, failures)
}

/// One libFuzzer input: its first byte picks the FMU of the registry (or one of the track
/// designs its profile names for the fuzzer), the rest make calls until they run out, then the
/// legal checks; panics at the first failure (libFuzzer reports it as a crash with the input).
pub fn run_bytes(data: &[u8]) {
    let cases: Vec<Case> = fmus::cases().into_iter().chain(fmus::design_cases(|d| d.fuzz)).collect();
    let (first, rest) = data.split_first().map_or((0, data), |(b, rest)| (*b, rest));
    let case = cases[usize::from(first) % cases.len()];
    let mut fuzzer = Fuzzer::new(case, ByteSource::new(rest));
    fuzzer.stop_at_first = true;
    while fuzzer.sequence() {}
    fuzzer.check_all();
}
