//! One FMU instance in safe Rust, for any model ([`Instance`]`<M: FmuModel>`): the state
//! machine, get/set through the model's variables table, initialization, fmi2DoStep and the
//! FMU state. The `extern "C"` layer ([`super::exports`]) only checks pointers, turns C arrays
//! into slices and calls these methods through the type-erased [`DynInstance`] (it does not
//! know which model an instance runs), so everything here can be unit-tested (and fuzzed)
//! without a C host.
//!
//! Every public method that answers an fmi2 call first checks the state machine
//! ([`super::machine`]), then its arguments, and logs the reason of any fmi2Error through the
//! host's logger (errors are always logged; everything else only in the categories the host
//! switched on).

use std::any::Any;

use super::adapter::{FmuModel, StepError};
use super::fmu::{Fmu, EXTRAPOLATE_INPUTS};
use super::fmu_state::{self, FmuState};
use super::machine::{illegal_call_message, Function, MachineState};
use super::model_description::LOG_CATEGORIES;
use super::raw::{fmi2DoStepStatus, fmi2LastSuccessfulTime, fmi2PendingStatus, fmi2Status, fmi2StatusKind, fmi2Terminated};
use super::table::{Access, Causality, Row, Value, VarType, Variability, Variable};

use fmi2Status::{fmi2Error, fmi2Fatal, fmi2OK, fmi2Warning};

/// The host's logger, as the FMI layer wraps it: (status, category, message).
pub type LogFn = Box<dyn Fn(fmi2Status, &str, &str)>;

/// Relative tolerance of the communication-point check in fmi2DoStep: the host's
/// `currentCommunicationPoint` must be within 1e-9·max(1 s, |t|) of the FMU's own time t
/// (far below any step a host would take, far above the round-off of summing steps).
pub const TIME_TOLERANCE: f64 = 1e-9;

/// A provisional simulation built in Initialization Mode to answer fmi2GetReal of outputs
/// (the static equilibrium under the parameters and inputs set so far), kept with its key.
struct Provisional<M: FmuModel> {
    parameters: M::Parameters,
    inputs: M::Inputs,
    simulation: Result<M::Simulation, String>,
}

/// Which fmi2Get/Set family a call belongs to.
#[derive(Clone, Copy, PartialEq, Eq)]
enum Family {
    Real,
    Integer,
    Boolean,
}

impl Family {
    fn accepts(self, ty: VarType) -> bool {
        matches!(
            (self, ty),
            (Family::Real, VarType::Real)
                | (Family::Integer, VarType::Integer)
                | (Family::Integer, VarType::Enumeration(_))
                | (Family::Boolean, VarType::Boolean)
        )
    }
}

fn type_name(ty: VarType) -> &'static str {
    match ty {
        VarType::Real => "Real",
        VarType::Integer => "Integer",
        VarType::Boolean => "Boolean",
        VarType::Enumeration(_) => "Enumeration",
    }
}

/// One FMU instance of the model `M`.
pub struct Instance<M: FmuModel> {
    fmu: &'static Fmu<M>,
    name: String,
    logger: Option<LogFn>,
    /// Debug logging switched on, per entry of [`LOG_CATEGORIES`].
    categories: [bool; LOG_CATEGORIES.len()],
    machine: MachineState,
    parameters: M::Parameters,
    inputs: M::Inputs,
    /// Experiment start time from fmi2SetupExperiment [s]; the model's own clock starts at 0.
    start_time: f64,
    simulation: Option<M::Simulation>,
    provisional: Option<Provisional<M>>,
    /// What logEvents watches, at the last communication point (e.g. contact lost).
    watched: M::Watched,
    /// The value references of the last fmi2Get call, checked, and their rows.
    resolved: Resolved<M>,
    /// The outputs an fmi2Get call reads, computed once per call (only the variables read
    /// are current).
    outputs: M::Outputs,
    /// First derivatives of inputs set by fmi2SetRealInputDerivatives for the next step: (row
    /// position, rate in the input's unit per second). Cleared by every fmi2DoStep.
    input_rates: Vec<(usize, f64)>,
    /// The layer's parameter [`super::fmu::EXTRAPOLATE_INPUTS`]: the model extrapolates the
    /// inputs through each step without input derivatives ([`FmuModel::advance_extrapolated`]).
    extrapolate_inputs: bool,
    /// Whether the model's warning ([`FmuModel::warning`]) has been logged.
    warned: bool,
    /// Whether the warning is to be asked for after the next step: the inputs changed since it
    /// was last asked (it depends on nothing else that changes).
    warning_due: bool,
}

/// The value references of the last fmi2Get call, once checked, with their rows' access
/// functions: a host asks for the same list at every communication point, and the list is then
/// compared, not looked up and checked again. Lists of up to [`RESOLVED`] references are kept,
/// in room reserved at instantiation (no call allocates); longer ones are checked at every
/// call. Measured (WheelRail4.fmu moving, fmi2DoStep and fmi2GetReal of its 36
/// Real outputs through the exported functions, as `examples/fmu_timing.rs` does, best of 6
/// runs of 8 rounds of 1 s each): 2.23 µs a step checking every call, 2.07 µs with the list
/// kept.
///
/// A kept list is read in the order of its rows' access functions, each value written to its
/// place in the caller's array: the rows of one member of every wheel share one function, so
/// that the indirect calls repeat their target and are predicted. The functions are copied
/// here, so that the read does not visit the table's rows. Measured (WheelsetTrack.fmu moving,
/// fmi2GetReal of its 77 Real outputs after a step): the order alone, 1.33–1.51 µs a call in
/// the caller's order against 1.12–1.28 µs sorted (300 calls a step for 3000 steps, three runs
/// each); the copies, 1.08–1.15 µs through the rows against 0.89–1.01 µs from the copies (50
/// calls a step for 2000 steps, five alternating runs each, the suspension forces of
/// `Simulation::write_contact_outputs_with` computed once in both).
struct Resolved<M: FmuModel> {
    family: Option<Family>,
    len: usize,
    value_references: [u32; RESOLVED],
    /// The rows' access functions and indices with each one's place in the caller's list, in
    /// the order they are read (room for [`RESOLVED`] reserved at instantiation).
    order: Vec<(Access<M>, usize, usize)>,
    /// Whether one of them is an output.
    outputs: bool,
}

/// The longest list [`Resolved`] keeps: every output of the eight-wheel variant, twice over.
const RESOLVED: usize = 128;

impl<M: FmuModel> Default for Resolved<M> {
    fn default() -> Self {
        Resolved { family: None, len: 0, value_references: [0; RESOLVED], order: Vec::with_capacity(RESOLVED), outputs: false }
    }
}

impl<M: FmuModel> Resolved<M> {
    fn holds(&self, family: Family, value_references: &[u32]) -> bool {
        self.family == Some(family) && self.value_references[..self.len] == *value_references
    }
}

/// The address of an access function (the key [`Resolved`] orders a list by).
fn access_key<M: FmuModel>(access: &Access<M>) -> usize {
    match *access {
        Access::Parameter { get, .. } => get as usize,
        Access::Input { get, .. } => get as usize,
        Access::Output { get } => get as usize,
    }
}

const LOG_ERROR: &str = "logStatusError";
const LOG_WARNING: &str = "logStatusWarning";
const LOG_CALLS: &str = "logCalls";
const LOG_EVENTS: &str = "logEvents";

impl<M: FmuModel> Instance<M> {
    /// A new instance of `fmu` in state Instantiated, with parameters and inputs at their
    /// start values.
    pub fn new(fmu: &'static Fmu<M>, name: &str, logger: Option<LogFn>, logging_on: bool) -> Self {
        Instance {
            fmu,
            name: name.to_owned(),
            logger,
            categories: [logging_on; LOG_CATEGORIES.len()],
            machine: MachineState::Instantiated,
            parameters: fmu.variables().start_parameters(),
            inputs: fmu.variables().start_inputs(),
            start_time: 0.0,
            simulation: None,
            provisional: None,
            watched: M::Watched::default(),
            resolved: Resolved::default(),
            outputs: M::Outputs::default(),
            input_rates: Vec::new(),
            extrapolate_inputs: false,
            warned: false,
            warning_due: true,
        }
    }

    fn model(&self) -> &'static M {
        self.fmu.model()
    }

    /// The FMU this instance is of.
    pub fn fmu(&self) -> &'static Fmu<M> {
        self.fmu
    }

    /// Instance name given to fmi2Instantiate.
    pub fn name(&self) -> &str {
        &self.name
    }

    /// Current state of the state machine.
    pub fn machine_state(&self) -> MachineState {
        self.machine
    }

    /// The parameters as set so far (or fixed, after initialization).
    pub fn parameters(&self) -> &M::Parameters {
        &self.parameters
    }

    /// The inputs as stored (used by the next fmi2DoStep).
    pub fn inputs(&self) -> &M::Inputs {
        &self.inputs
    }

    /// Whether the model extrapolates its inputs through each step
    /// ([`super::fmu::EXTRAPOLATE_INPUTS`]).
    pub fn extrapolates_inputs(&self) -> bool {
        self.extrapolate_inputs
    }

    /// The running simulation (after fmi2ExitInitializationMode).
    pub fn simulation(&self) -> Option<&M::Simulation> {
        self.simulation.as_ref()
    }

    /// The FMU's time: start time plus the model's elapsed time [s].
    pub fn time(&self) -> f64 {
        self.start_time + self.simulation.as_ref().map_or(0.0, |sim| self.model().time(sim))
    }

    fn category_on(&self, category: &str) -> bool {
        LOG_CATEGORIES.iter().zip(self.categories).any(|((name, _), on)| on && *name == category)
    }

    /// Sends a message to the host's logger: always for fmi2Error and fmi2Fatal, otherwise only
    /// when the host switched the category on.
    pub fn log(&self, status: fmi2Status, category: &str, message: &str) {
        if let Some(logger) = &self.logger {
            if status >= fmi2Error || self.category_on(category) {
                logger(status, category, message);
            }
        }
    }

    /// Logs `<function>: <reason>` as an error and returns fmi2Error (the instance unchanged).
    pub fn refuse(&self, function: Function, reason: impl std::fmt::Display) -> fmi2Status {
        self.log(fmi2Error, LOG_ERROR, &format!("{}: {}", function.name(), reason));
        fmi2Error
    }

    /// Logs a panic caught in `function` and moves the instance to Fatal.
    pub fn fatal(&mut self, function: Function, message: &str) -> fmi2Status {
        self.machine = MachineState::Fatal;
        self.log(fmi2Fatal, LOG_ERROR, &format!("{}: internal error (panic): {}", function.name(), message));
        fmi2Fatal
    }

    fn trace(&self, message: impl FnOnce() -> String) {
        if self.category_on(LOG_CALLS) {
            self.log(fmi2OK, LOG_CALLS, &message());
        }
    }

    fn event(&self, message: impl FnOnce() -> String) {
        if self.category_on(LOG_EVENTS) {
            self.log(fmi2OK, LOG_EVENTS, &message());
        }
    }

    fn transition(&mut self, to: MachineState) {
        if self.machine != to {
            let from = self.machine;
            self.event(|| format!("state {from} -> {to}"));
        }
        self.machine = to;
    }

    /// The state-machine check on entry of every fmi2 function.
    pub fn enter(&self, function: Function) -> Result<(), fmi2Status> {
        if function.is_legal_in(self.machine) {
            Ok(())
        } else {
            let mut message = illegal_call_message(function, self.machine);
            if function == Function::CancelStep {
                message.push_str(" (fmi2DoStep is synchronous: no step is ever in progress)");
            }
            self.log(fmi2Error, LOG_ERROR, &message);
            Err(fmi2Error)
        }
    }

    /// fmi2Error for a function this FMU does not provide.
    pub fn unsupported(&self, function: Function, reason: &str) -> fmi2Status {
        if let Err(s) = self.enter(function) {
            return s;
        }
        self.refuse(function, format!("not provided by this FMU: {reason}"))
    }

    // ---- logging ---------------------------------------------------------------------------

    /// fmi2SetDebugLogging: with no categories, `on` applies to all; otherwise to those listed.
    pub fn set_debug_logging(&mut self, on: bool, categories: &[&str]) -> fmi2Status {
        let f = Function::SetDebugLogging;
        if let Err(s) = self.enter(f) {
            return s;
        }
        let mut flags = self.categories;
        if categories.is_empty() {
            flags = [on; LOG_CATEGORIES.len()];
        }
        for category in categories {
            match LOG_CATEGORIES.iter().position(|(name, _)| name == category) {
                Some(i) => flags[i] = on,
                None => {
                    let known: Vec<&str> = LOG_CATEGORIES.iter().map(|(n, _)| *n).collect();
                    return self.refuse(f, format!("unknown log category \"{category}\"; known: {}", known.join(", ")));
                }
            }
        }
        self.categories = flags;
        self.trace(|| format!("fmi2SetDebugLogging(loggingOn={on}, categories={categories:?})"));
        fmi2OK
    }

    // ---- life cycle ------------------------------------------------------------------------

    /// fmi2SetupExperiment. The tolerance is not used (fixed-step Newmark); the stop time is not
    /// enforced (the model can run past it).
    pub fn setup_experiment(&mut self, tolerance: Option<f64>, start_time: f64, stop_time: Option<f64>) -> fmi2Status {
        let f = Function::SetupExperiment;
        if let Err(s) = self.enter(f) {
            return s;
        }
        self.trace(|| format!("fmi2SetupExperiment(tolerance={tolerance:?}, startTime={start_time}, stopTime={stop_time:?})"));
        if !start_time.is_finite() {
            return self.refuse(f, format!("startTime = {start_time} is not finite"));
        }
        if let Some(stop) = stop_time {
            if !stop.is_finite() || stop < start_time {
                return self.refuse(f, format!("stopTime = {stop} must be finite and >= startTime = {start_time}"));
            }
        }
        self.start_time = start_time;
        fmi2OK
    }

    pub fn enter_initialization_mode(&mut self) -> fmi2Status {
        if let Err(s) = self.enter(Function::EnterInitializationMode) {
            return s;
        }
        self.trace(|| "fmi2EnterInitializationMode()".into());
        self.transition(MachineState::InitializationMode);
        fmi2OK
    }

    /// fmi2ExitInitializationMode: validates the parameters and builds the simulation (static
    /// equilibrium under the inputs set so far). A parameter set the physics refuses is logged
    /// with the physics' own message and moves the instance to Error.
    pub fn exit_initialization_mode(&mut self) -> fmi2Status {
        let f = Function::ExitInitializationMode;
        if let Err(s) = self.enter(f) {
            return s;
        }
        self.trace(|| "fmi2ExitInitializationMode()".into());
        if let Err(e) = self.model().validate_parameters(&self.parameters) {
            self.transition(MachineState::Error);
            return self.refuse(f, e);
        }
        let simulation = match self.provisional.take() {
            Some(p) if p.parameters == self.parameters && p.inputs == self.inputs => p.simulation,
            _ => self.model().build(&self.parameters, &self.inputs),
        };
        match simulation {
            Ok(simulation) => {
                self.watched = self.model().watched(&simulation);
                self.simulation = Some(simulation);
                self.transition(MachineState::StepComplete);
                self.check_warning();
                fmi2OK
            }
            Err(e) => {
                self.transition(MachineState::Error);
                self.refuse(f, e)
            }
        }
    }

    pub fn terminate(&mut self) -> fmi2Status {
        if let Err(s) = self.enter(Function::Terminate) {
            return s;
        }
        self.trace(|| "fmi2Terminate()".into());
        self.transition(MachineState::Terminated);
        fmi2OK
    }

    /// fmi2Reset: back to the state right after fmi2Instantiate (parameters and inputs at their
    /// start values, no simulation); the logging settings are kept.
    pub fn reset(&mut self) -> fmi2Status {
        if let Err(s) = self.enter(Function::Reset) {
            return s;
        }
        self.trace(|| "fmi2Reset()".into());
        self.parameters = self.fmu.variables().start_parameters();
        self.inputs = self.fmu.variables().start_inputs();
        self.start_time = 0.0;
        self.simulation = None;
        self.provisional = None;
        self.watched = M::Watched::default();
        self.input_rates.clear();
        self.extrapolate_inputs = false;
        self.warned = false;
        self.warning_due = true;
        self.transition(MachineState::Instantiated);
        fmi2OK
    }

    // ---- get/set ---------------------------------------------------------------------------

    fn lookup(&self, f: Function, vr: u32, family: Family) -> Result<&'static Row<M>, fmi2Status> {
        let Some(v) = self.fmu.variables().by_value_reference(vr) else {
            return Err(self.refuse(f, format!("unknown value reference {vr}")));
        };
        if !family.accepts(v.ty) {
            return Err(self.refuse(f, format!("variable {} (value reference {vr}) is of type {}", v.name, type_name(v.ty))));
        }
        Ok(v)
    }

    /// The outputs now, into `self.outputs`: of the running simulation, or in Initialization
    /// Mode of a provisional one (the static equilibrium the simulation will start from).
    fn outputs(&mut self, f: Function) -> Result<(), fmi2Status> {
        let model = self.model();
        if let Some(sim) = &self.simulation {
            model.outputs(sim, &self.inputs, &mut self.outputs);
            return Ok(());
        }
        if self.machine != MachineState::InitializationMode {
            return Err(self.refuse(
                f,
                format!(
                    "outputs are not available in state {} (no simulation: initialization failed or a step became non-finite)",
                    self.machine
                ),
            ));
        }
        let fresh = matches!(&self.provisional, Some(p) if p.parameters == self.parameters && p.inputs == self.inputs);
        if !fresh {
            let simulation = model.validate_parameters(&self.parameters).and_then(|()| model.build(&self.parameters, &self.inputs));
            self.provisional = Some(Provisional { parameters: self.parameters.clone(), inputs: self.inputs.clone(), simulation });
        }
        match &self.provisional.as_ref().expect("just built").simulation {
            Ok(sim) => {
                model.outputs(sim, &self.inputs, &mut self.outputs);
                Ok(())
            }
            Err(e) => Err(self.refuse(f, format!("outputs cannot be computed in Initialization Mode: {e}"))),
        }
    }

    /// Checks every value reference first (so nothing is written on failure), then writes
    /// `convert(value)` for each into `out`. The outputs are computed once per call.
    fn get<T>(&mut self, f: Function, family: Family, vrs: &[u32], out: &mut [T], convert: impl Fn(Value) -> T) -> fmi2Status {
        if let Err(s) = self.enter(f) {
            return s;
        }
        self.trace(|| format!("{}(vr={vrs:?})", f.name()));
        if vrs.iter().any(|&vr| self.fmu.is_extrapolate_inputs(vr)) {
            return self.get_with_layer(f, family, vrs, out, convert);
        }
        let table = self.fmu.variables();
        // Whether the list is (now) kept, checked.
        let mut kept = self.resolved.holds(family, vrs);
        let mut needs_outputs = kept && self.resolved.outputs;
        if !kept {
            self.resolved.family = None;
            for &vr in vrs {
                match self.lookup(f, vr, family) {
                    Ok(v) => needs_outputs |= matches!(v.access, Access::Output { .. }),
                    Err(s) => return s,
                }
            }
            if vrs.len() <= RESOLVED {
                let r = &mut self.resolved;
                r.order.clear();
                for (i, &vr) in vrs.iter().enumerate() {
                    r.value_references[i] = vr;
                    let row = table.by_value_reference(vr).expect("checked above");
                    r.order.push((row.access, row.index, i));
                }
                r.order.sort_by_key(|(access, index, _)| (access_key(access), *index));
                (r.family, r.len, r.outputs) = (Some(family), vrs.len(), needs_outputs);
                kept = true;
            }
        }
        if needs_outputs {
            if let Err(s) = self.outputs(f) {
                return s;
            }
        }
        let value = |access: Access<M>, index: usize| match access {
            Access::Parameter { get, .. } => get(&self.parameters, index),
            Access::Input { get, .. } => Value::Real(get(&self.inputs, index)),
            Access::Output { get } => get(&self.outputs, index),
        };
        if kept {
            for &(access, index, i) in &self.resolved.order {
                out[i] = convert(value(access, index));
            }
        } else {
            for (o, &vr) in out.iter_mut().zip(vrs) {
                let row = table.by_value_reference(vr).expect("checked above");
                *o = convert(value(row.access, row.index));
            }
        }
        fmi2OK
    }

    /// [`Self::get`] of a list holding the layer's own parameter: checked and read one by one
    /// (never kept: hosts read parameters rarely).
    fn get_with_layer<T>(&mut self, f: Function, family: Family, vrs: &[u32], out: &mut [T], convert: impl Fn(Value) -> T) -> fmi2Status {
        let mut needs_outputs = false;
        for &vr in vrs {
            if self.fmu.is_extrapolate_inputs(vr) {
                if family != Family::Boolean {
                    return self.refuse(f, format!("variable {EXTRAPOLATE_INPUTS} (value reference {vr}) is of type Boolean"));
                }
                continue;
            }
            match self.lookup(f, vr, family) {
                Ok(v) => needs_outputs |= matches!(v.access, Access::Output { .. }),
                Err(s) => return s,
            }
        }
        if needs_outputs {
            if let Err(s) = self.outputs(f) {
                return s;
            }
        }
        let table = self.fmu.variables();
        for (o, &vr) in out.iter_mut().zip(vrs) {
            let value = match table.by_value_reference(vr) {
                None => Value::Boolean(self.extrapolate_inputs),
                Some(v) => match v.access {
                    Access::Parameter { get, .. } => get(&self.parameters, v.index),
                    Access::Input { get, .. } => Value::Real(get(&self.inputs, v.index)),
                    Access::Output { get } => get(&self.outputs, v.index),
                },
            };
            *o = convert(value);
        }
        fmi2OK
    }

    /// fmi2GetReal. Nothing is written unless every value reference is valid.
    pub fn get_real(&mut self, vrs: &[u32], out: &mut [f64]) -> fmi2Status {
        self.get(Function::GetReal, Family::Real, vrs, out, Value::as_f64)
    }

    /// fmi2GetInteger (Integer and Enumeration variables).
    pub fn get_integer(&mut self, vrs: &[u32], out: &mut [i32]) -> fmi2Status {
        self.get(Function::GetInteger, Family::Integer, vrs, out, |v| match v {
            Value::Integer(i) => i,
            other => other.as_f64() as i32,
        })
    }

    /// fmi2GetBoolean (as fmi2Boolean: 1 true, 0 false).
    pub fn get_boolean(&mut self, vrs: &[u32], out: &mut [i32]) -> fmi2Status {
        self.get(Function::GetBoolean, Family::Boolean, vrs, out, |v| i32::from(v.as_f64() != 0.0))
    }

    /// fmi2GetString: the model has no String variable, so any value reference is unknown.
    pub fn get_string(&mut self, vrs: &[u32]) -> fmi2Status {
        let f = Function::GetString;
        if let Err(s) = self.enter(f) {
            return s;
        }
        match vrs.first() {
            None => fmi2OK,
            Some(vr) => self.refuse(f, format!("unknown value reference {vr} (the model has no String variable)")),
        }
    }

    /// fmi2SetString: no String variable.
    pub fn set_string(&mut self, vrs: &[u32]) -> fmi2Status {
        let f = Function::SetString;
        if let Err(s) = self.enter(f) {
            return s;
        }
        match vrs.first() {
            None => fmi2OK,
            Some(vr) => self.refuse(f, format!("unknown value reference {vr} (the model has no String variable)")),
        }
    }

    /// Applies a batch of values atomically: all are checked first, then all are stored.
    fn set<T: Copy + std::fmt::Debug>(
        &mut self,
        f: Function,
        family: Family,
        vrs: &[u32],
        values: &[T],
        convert: fn(T) -> Value,
    ) -> fmi2Status {
        if let Err(s) = self.enter(f) {
            return s;
        }
        self.trace(|| format!("{}(vr={vrs:?}, value={values:?})", f.name()));
        let mut parameters = None;
        let mut inputs = None;
        let mut extrapolate_inputs = None;
        for (&vr, &value) in vrs.iter().zip(values) {
            let value = convert(value);
            if self.fmu.is_extrapolate_inputs(vr) {
                if family != Family::Boolean {
                    return self.refuse(f, format!("variable {EXTRAPOLATE_INPUTS} (value reference {vr}) is of type Boolean"));
                }
                if !matches!(self.machine, MachineState::Instantiated | MachineState::InitializationMode) {
                    return self.refuse(
                        f,
                        format!(
                            "parameter {EXTRAPOLATE_INPUTS} has variability fixed: it can only be set before fmi2ExitInitializationMode (state {})",
                            self.machine
                        ),
                    );
                }
                extrapolate_inputs = Some(value.as_f64() != 0.0);
                continue;
            }
            let v = match self.lookup(f, vr, family) {
                Ok(v) => v,
                Err(s) => return s,
            };
            match v.access {
                Access::Output { .. } => return self.refuse(f, format!("{} is an output and cannot be set", v.name)),
                Access::Parameter { set, .. } => {
                    if !matches!(self.machine, MachineState::Instantiated | MachineState::InitializationMode) {
                        return self.refuse(
                            f,
                            format!(
                                "parameter {} has variability fixed: it can only be set before fmi2ExitInitializationMode (state {})",
                                v.name, self.machine
                            ),
                        );
                    }
                    if let Err(reason) = check_range(v, value) {
                        return self.refuse(f, reason);
                    }
                    match v.coerce(value) {
                        Ok(value) => set(parameters.get_or_insert_with(|| self.parameters.clone()), v.index, value),
                        Err(e) => return self.refuse(f, e),
                    }
                }
                Access::Input { set, .. } => {
                    if let Err(reason) = check_range(v, value) {
                        return self.refuse(f, reason);
                    }
                    set(inputs.get_or_insert_with(|| self.inputs.clone()), v.index, value.as_f64());
                }
            }
        }
        if let Some(inputs) = &inputs {
            if let Err(e) = self.model().validate_inputs(inputs) {
                return self.refuse(f, e);
            }
        }
        if let Some(parameters) = parameters {
            self.parameters = parameters;
        }
        if let Some(extrapolate) = extrapolate_inputs {
            self.extrapolate_inputs = extrapolate;
        }
        if let Some(inputs) = inputs {
            self.inputs = inputs;
            self.warning_due = true;
        }
        fmi2OK
    }

    /// fmi2SetReal. A value that is not finite or outside the variable's [min, max] is refused
    /// and nothing of the batch is stored; parameters only before fmi2ExitInitializationMode.
    pub fn set_real(&mut self, vrs: &[u32], values: &[f64]) -> fmi2Status {
        self.set(Function::SetReal, Family::Real, vrs, values, Value::Real)
    }

    /// fmi2SetInteger (Integer and Enumeration variables).
    pub fn set_integer(&mut self, vrs: &[u32], values: &[i32]) -> fmi2Status {
        self.set(Function::SetInteger, Family::Integer, vrs, values, Value::Integer)
    }

    /// fmi2SetBoolean (any non-zero fmi2Boolean is true).
    pub fn set_boolean(&mut self, vrs: &[u32], values: &[i32]) -> fmi2Status {
        self.set(Function::SetBoolean, Family::Boolean, vrs, values, |b| Value::Boolean(b != 0))
    }

    // ---- stepping --------------------------------------------------------------------------

    fn fail_step(&mut self, reason: impl std::fmt::Display) -> fmi2Status {
        self.refuse(Function::DoStep, reason)
    }

    /// fmi2DoStep: advances the simulation by `step` [s] with the stored inputs held constant.
    /// `current_communication_point` must match the FMU's time (see [`TIME_TOLERANCE`]); a step
    /// that is not > 0, a mismatching time or an input the physics refuses returns fmi2Error
    /// and leaves the instance exactly as it was (still StepComplete: the host may correct the
    /// call, or restore a saved FMU state, and go on). A step whose run became non-finite
    /// (parameters beyond what the arithmetic carries) returns fmi2Error and moves to Error,
    /// dropping the run (no outputs are read from it; a state saved then has none).
    /// `noSetFMUStatePriorToCurrentPoint` is ignored. With [`EXTRAPOLATE_INPUTS`] on and no
    /// input derivatives set for the step, the model extrapolates the inputs through it
    /// ([`FmuModel::advance_extrapolated`]); the stored inputs stay the values set.
    pub fn do_step(&mut self, current_communication_point: f64, step: f64) -> fmi2Status {
        if let Err(s) = self.enter(Function::DoStep) {
            return s;
        }
        self.trace(|| format!("fmi2DoStep(currentCommunicationPoint={current_communication_point}, communicationStepSize={step})"));
        if !step.is_finite() || step <= 0.0 {
            return self.fail_step(format!("communicationStepSize = {step} s must be finite and > 0"));
        }
        let time = self.time();
        let tolerance = TIME_TOLERANCE * time.abs().max(1.0);
        if !current_communication_point.is_finite() || (current_communication_point - time).abs() > tolerance {
            return self.fail_step(format!(
                "currentCommunicationPoint = {current_communication_point} s does not match the FMU's time {time} s (tolerance {tolerance:e} s)"
            ));
        }
        let model = self.model();
        let end = match self.ramp_end(step) {
            Ok(end) => end,
            Err(reason) => return self.fail_step(reason),
        };
        let sim = self.simulation.as_mut().expect("StepComplete has a simulation");
        let result = match &end {
            None if self.extrapolate_inputs => model.advance_extrapolated(sim, step, &self.inputs),
            None => model.advance(sim, step, &self.inputs),
            Some(end) => model.advance_ramped(sim, step, &self.inputs, end),
        };
        match result {
            Ok(()) => {
                // The inputs now are where their ramps took them (a direct feedthrough reads
                // them; the next step holds them unless the host sets others).
                if let Some(end) = end {
                    self.inputs = end;
                }
                self.input_rates.clear();
            }
            Err(StepError::Refused(reason)) => return self.fail_step(reason),
            Err(StepError::Broken(reason)) => {
                // The step ran and overflowed: nothing to continue from (FMI 2.0: Error state).
                // The run is dropped, as after a failed initialization: fmi2GetFMUstate is
                // legal in Error, and a state holding a non-finite run is one fmi2SetFMUstate
                // would refuse.
                self.simulation = None;
                self.transition(MachineState::Error);
                return self.fail_step(reason);
            }
        }
        let sim = self.simulation.as_ref().expect("the step succeeded");
        let now = model.watched(sim);
        if now != self.watched {
            let before = std::mem::replace(&mut self.watched, now);
            let t = self.time();
            if let Some(message) = model.event(before, now, t) {
                self.event(|| message);
            }
        }
        self.check_warning();
        fmi2OK
    }

    /// The inputs at the end of a step of `step` [s] with the input derivatives set for it, or
    /// None when none is (the inputs are held). Refused when a ramped input would leave its
    /// range or the model refuses the end values.
    fn ramp_end(&self, step: f64) -> Result<Option<M::Inputs>, String> {
        if self.input_rates.iter().all(|&(_, rate)| rate == 0.0) {
            return Ok(None);
        }
        let rows = self.fmu.variables().rows();
        let mut end = self.inputs.clone();
        for &(position, rate) in self.input_rates.iter().filter(|&&(_, rate)| rate != 0.0) {
            let v = &rows[position];
            let Access::Input { get, set } = v.access else { unreachable!("only inputs have rates") };
            let value = get(&self.inputs, v.index) + rate * step;
            check_range(v, Value::Real(value)).map_err(|e| format!("with its derivative {rate} over the step, {e}"))?;
            set(&mut end, v.index, value);
        }
        self.model().validate_inputs(&end).map_err(|e| format!("at the end of the step, with the input derivatives: {e}"))?;
        Ok(Some(end))
    }

    /// Logs the model's warning about the run, once per run (asked only when the inputs
    /// changed since it was last asked).
    fn check_warning(&mut self) {
        if self.warned || !self.warning_due {
            return;
        }
        let Some(sim) = &self.simulation else { return };
        self.warning_due = false;
        if let Some(message) = self.model().warning(sim, &self.inputs) {
            self.warned = true;
            if let Some(logger) = &self.logger {
                logger(fmi2Warning, LOG_WARNING, &message);
            }
        }
    }

    // ---- derivatives -----------------------------------------------------------------------

    /// The Real row `vr` of a derivative call, refused unless `accepts` it (`kind`, e.g. "an
    /// input", names it in the reason) and, for a call with orders, unless its order is 1 (`orders` says why).
    fn derivative_row(
        &self,
        f: Function,
        vr: u32,
        order: Option<(i32, &str)>,
        accepts: impl Fn(&Row<M>) -> bool,
        kind: &str,
    ) -> Result<&'static Row<M>, fmi2Status> {
        let v = self.lookup(f, vr, Family::Real)?;
        if !accepts(v) {
            return Err(self.refuse(f, format!("{} is not {kind}", v.name)));
        }
        match order {
            Some((order, why)) if order != 1 => Err(self.refuse(f, format!("{}: derivative order {order}: {why}", v.name))),
            _ => Ok(v),
        }
    }

    /// fmi2SetRealInputDerivatives: the first derivatives [unit/s] of continuous Real inputs for
    /// the next fmi2DoStep, which then ramps each input linearly from its value through the
    /// step (`canInterpolateInputs`) and leaves it at the ramp's end; the derivatives hold for
    /// that one step. Order 1 only.
    pub fn set_real_input_derivatives(&mut self, vrs: &[u32], orders: &[i32], values: &[f64]) -> fmi2Status {
        let f = Function::SetRealInputDerivatives;
        if let Err(s) = self.enter(f) {
            return s;
        }
        self.trace(|| format!("{}(vr={vrs:?}, order={orders:?}, value={values:?})", f.name()));
        if !self.fmu.identity().capabilities.interpolates_inputs {
            return self.refuse(f, "not provided by this FMU: canInterpolateInputs=\"false\": inputs are held constant over a step");
        }
        let table = self.fmu.variables();
        let mut rates = Vec::with_capacity(vrs.len());
        for ((&vr, &order), &value) in vrs.iter().zip(orders).zip(values) {
            let continuous_input = |v: &Row<M>| matches!(v.access, Access::Input { .. }) && v.variability == Variability::Continuous;
            let v = match self.derivative_row(
                f,
                vr,
                Some((order, "only order 1 (a linear ramp through the step) is provided")),
                continuous_input,
                "a continuous input",
            ) {
                Ok(v) => v,
                Err(s) => return s,
            };
            if !value.is_finite() {
                return self.refuse(f, format!("{}: derivative {value} is not finite", v.name));
            }
            rates.push((table.position(vr).expect("looked up") - 1, value));
        }
        for (position, rate) in rates {
            match self.input_rates.iter_mut().find(|(p, _)| *p == position) {
                Some(entry) => entry.1 = rate,
                None => self.input_rates.push((position, rate)),
            }
        }
        fmi2OK
    }

    /// fmi2GetRealOutputDerivatives (order 1, `maxOutputDerivativeOrder="1"`): the first time
    /// derivative of Real outputs now [unit/s]. Nothing is written unless every request is valid.
    pub fn get_real_output_derivatives(&mut self, vrs: &[u32], orders: &[i32], out: &mut [f64]) -> fmi2Status {
        let f = Function::GetRealOutputDerivatives;
        if let Err(s) = self.enter(f) {
            return s;
        }
        self.trace(|| format!("{}(vr={vrs:?}, order={orders:?})", f.name()));
        if !self.fmu.identity().capabilities.output_derivatives {
            return self.refuse(f, "not provided by this FMU: maxOutputDerivativeOrder=\"0\"");
        }
        let mut rows = Vec::with_capacity(vrs.len());
        for (&vr, &order) in vrs.iter().zip(orders) {
            match self.derivative_row(f, vr, Some((order, "maxOutputDerivativeOrder is 1")), real_output, "a Real output") {
                Ok(v) => rows.push(v),
                Err(s) => return s,
            }
        }
        let Some(sim) = &self.simulation else {
            return self.refuse(f, format!("output derivatives are not available in state {} (no simulation)", self.machine));
        };
        let mut rates = M::Outputs::default();
        self.model().output_rates(sim, &self.inputs, &mut rates);
        for (o, v) in out.iter_mut().zip(rows) {
            let Access::Output { get } = v.access else { unreachable!("checked above") };
            *o = get(&rates, v.index).as_f64();
        }
        fmi2OK
    }

    /// fmi2GetDirectionalDerivative: dvUnknown = J dvKnown with J_ij = ∂unknown_i/∂known_j, the
    /// unknowns outputs and the knowns inputs; exact for each declared dependency
    /// ([`FmuModel::partial_derivative`]), 0 for an input an output does not depend on.
    pub fn get_directional_derivative(&mut self, unknowns: &[u32], knowns: &[u32], seed: &[f64], out: &mut [f64]) -> fmi2Status {
        let f = Function::GetDirectionalDerivative;
        if let Err(s) = self.enter(f) {
            return s;
        }
        self.trace(|| format!("{}(vUnknown_ref={unknowns:?}, vKnown_ref={knowns:?}, dvKnown={seed:?})", f.name()));
        if !self.fmu.provides_directional_derivative() {
            return self.refuse(f, "not provided by this FMU: providesDirectionalDerivative=\"false\"");
        }
        let table = self.fmu.variables();
        let mut outputs = Vec::with_capacity(unknowns.len());
        for &vr in unknowns {
            if let Err(s) = self.derivative_row(f, vr, None, real_output, "a Real output") {
                return s;
            }
            outputs.push(table.position(vr).expect("looked up") - 1);
        }
        let mut inputs = Vec::with_capacity(knowns.len());
        for (&vr, &dv) in knowns.iter().zip(seed) {
            let v = match self.derivative_row(f, vr, None, |v| matches!(v.access, Access::Input { .. }), "an input") {
                Ok(v) => v,
                Err(s) => return s,
            };
            if !dv.is_finite() {
                return self.refuse(f, format!("dvKnown {dv} for {} is not finite", v.name));
            }
            inputs.push((table.position(vr).expect("looked up") - 1, dv));
        }
        let Some(sim) = self.simulation.as_ref() else {
            return self.refuse(f, format!("derivatives are not available in state {} (no simulation)", self.machine));
        };
        let (model, rows, dependencies) = (self.model(), table.rows(), self.fmu.dependencies());
        let mut results = Vec::with_capacity(outputs.len());
        for &output in &outputs {
            let mut sum = 0.0;
            for &(input, dv) in &inputs {
                if dv != 0.0 && dependencies[output].iter().any(|&(j, _)| j == input) {
                    let partial = model.partial_derivative(sim, &self.inputs, &rows[output].info(), &rows[input].info());
                    if !partial.is_finite() {
                        // E.g. the Hertz compression's slope at a static load of 0: unbounded.
                        return self.refuse(
                            f,
                            format!("d{}/d{} = {partial} here: no finite derivative at these inputs", rows[output].name, rows[input].name),
                        );
                    }
                    sum += partial * dv;
                }
            }
            results.push(sum);
        }
        out[..results.len()].copy_from_slice(&results);
        fmi2OK
    }

    // ---- status ----------------------------------------------------------------------------

    /// fmi2GetStatus: fmi2DoStepStatus and fmi2PendingStatus only exist after a step returned
    /// fmi2Pending, which this synchronous FMU never does.
    pub fn get_status(&self, kind: fmi2StatusKind) -> Result<fmi2Status, fmi2Status> {
        let f = Function::GetStatus;
        self.enter(f)?;
        Err(match kind {
            k if k == fmi2DoStepStatus || k == fmi2PendingStatus => {
                self.refuse(f, "no asynchronous step: fmi2DoStep never returns fmi2Pending")
            }
            k => self.refuse(f, format!("status kind {k} is not an fmi2Status kind")),
        })
    }

    /// fmi2GetRealStatus(fmi2LastSuccessfulTime): the FMU's time [s].
    pub fn get_real_status(&self, kind: fmi2StatusKind) -> Result<f64, fmi2Status> {
        let f = Function::GetRealStatus;
        self.enter(f)?;
        if kind == fmi2LastSuccessfulTime {
            Ok(self.time())
        } else {
            Err(self.refuse(f, format!("status kind {kind} is not a Real status kind (only fmi2LastSuccessfulTime)")))
        }
    }

    /// fmi2GetIntegerStatus: FMI 2.0 defines no Integer status kind.
    pub fn get_integer_status(&self, kind: fmi2StatusKind) -> Result<i32, fmi2Status> {
        let f = Function::GetIntegerStatus;
        self.enter(f)?;
        Err(self.refuse(f, format!("status kind {kind}: FMI 2.0 defines no Integer status kind")))
    }

    /// fmi2GetBooleanStatus(fmi2Terminated): false, the FMU never asks to stop.
    pub fn get_boolean_status(&self, kind: fmi2StatusKind) -> Result<bool, fmi2Status> {
        let f = Function::GetBooleanStatus;
        self.enter(f)?;
        if kind == fmi2Terminated {
            Ok(false)
        } else {
            Err(self.refuse(f, format!("status kind {kind} is not a Boolean status kind (only fmi2Terminated)")))
        }
    }

    /// fmi2GetStringStatus(fmi2PendingStatus): never pending.
    pub fn get_string_status(&self, kind: fmi2StatusKind) -> Result<(), fmi2Status> {
        let f = Function::GetStringStatus;
        self.enter(f)?;
        Err(self.refuse(f, format!("status kind {kind}: no asynchronous step is ever pending")))
    }

    // ---- FMU state -------------------------------------------------------------------------

    /// A copy of the instance's state (the content behind an `fmi2FMUstate`).
    pub fn save_state(&self) -> FmuState<M> {
        FmuState {
            machine: self.machine,
            parameters: self.parameters.clone(),
            inputs: self.inputs.clone(),
            start_time: self.start_time,
            simulation: self.simulation.as_ref().map(|sim| self.model().save(sim)),
            watched: self.watched,
            extrapolate_inputs: self.extrapolate_inputs,
        }
    }

    /// fmi2SetFMUstate: back to a saved state (its machine state included). Refused, with the
    /// instance unchanged, when the physics cannot take the saved state.
    pub fn restore_state(&mut self, state: &FmuState<M>) -> fmi2Status {
        let f = Function::SetFMUstate;
        if let Err(s) = self.enter(f) {
            return s;
        }
        self.trace(|| format!("fmi2SetFMUstate(state {} at t = {} s)", state.machine, state.start_time));
        if state.machine == MachineState::Fatal {
            return self.refuse(f, "a state saved in Fatal cannot be restored");
        }
        let model = self.model();
        let replacement = match &state.simulation {
            None => Some(None),
            Some(saved) => match self.simulation.as_mut() {
                Some(sim) if *model.parameters_of(sim) == state.parameters => {
                    if let Err(e) = model.restore(sim, saved) {
                        return self.refuse(f, e);
                    }
                    None
                }
                _ => match model.rebuild(&state.parameters, saved) {
                    Ok(sim) => Some(Some(sim)),
                    Err(e) => return self.refuse(f, e),
                },
            },
        };
        if let Some(simulation) = replacement {
            self.simulation = simulation;
        }
        self.parameters = state.parameters.clone();
        self.inputs = state.inputs.clone();
        self.start_time = state.start_time;
        self.watched = state.watched;
        self.extrapolate_inputs = state.extrapolate_inputs;
        self.input_rates.clear();
        self.warning_due = true;
        self.transition(state.machine);
        fmi2OK
    }

    /// fmi2DeSerializeFMUstate: reads a blob written by [`fmu_state::serialize`]. The instance
    /// is not changed; a blob of another FMU, another parameter set, or a truncated or
    /// corrupted one is refused with the reason.
    pub fn deserialize_state(&self, bytes: &[u8]) -> Result<FmuState<M>, fmi2Status> {
        let f = Function::DeSerializeFMUstate;
        self.enter(f)?;
        self.trace(|| format!("fmi2DeSerializeFMUstate({} bytes)", bytes.len()));
        fmu_state::deserialize(self.fmu, bytes, &self.parameters, self.extrapolate_inputs).map_err(|e| self.refuse(f, e))
    }

    /// Warns (fmi2Warning, logStatusWarning) without changing anything.
    pub fn warn(&self, function: Function, message: impl std::fmt::Display) -> fmi2Status {
        self.log(fmi2Warning, LOG_WARNING, &format!("{}: {}", function.name(), message));
        fmi2Warning
    }
}

/// A saved FMU state of some model: the content behind an `fmi2FMUstate` handle, its type
/// (an [`FmuState`]`<M>`) known only to the instance that made it.
pub struct SavedState(Box<dyn Any>);

impl std::fmt::Debug for SavedState {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str("SavedState")
    }
}

/// An instance of any model, as the `extern "C"` functions drive it: the fmi2 calls, with
/// FMU states type-erased ([`SavedState`]). Implemented once, for every `Instance<M>`.
pub trait DynInstance {
    fn name(&self) -> &str;
    fn machine_state(&self) -> MachineState;
    /// The FMU's time [s].
    fn time(&self) -> f64;
    /// The state-machine check on entry of every fmi2 function.
    fn enter(&self, function: Function) -> Result<(), fmi2Status>;
    /// Logs `<function>: <reason>` as an error and returns fmi2Error.
    fn refuse(&self, function: Function, reason: &str) -> fmi2Status;
    /// Logs a panic caught in `function` and moves the instance to Fatal.
    fn fatal(&mut self, function: Function, message: &str) -> fmi2Status;
    fn unsupported(&self, function: Function, reason: &str) -> fmi2Status;
    fn set_debug_logging(&mut self, on: bool, categories: &[&str]) -> fmi2Status;
    fn setup_experiment(&mut self, tolerance: Option<f64>, start_time: f64, stop_time: Option<f64>) -> fmi2Status;
    fn enter_initialization_mode(&mut self) -> fmi2Status;
    fn exit_initialization_mode(&mut self) -> fmi2Status;
    fn terminate(&mut self) -> fmi2Status;
    fn reset(&mut self) -> fmi2Status;
    fn get_real(&mut self, vrs: &[u32], out: &mut [f64]) -> fmi2Status;
    fn get_integer(&mut self, vrs: &[u32], out: &mut [i32]) -> fmi2Status;
    fn get_boolean(&mut self, vrs: &[u32], out: &mut [i32]) -> fmi2Status;
    fn get_string(&mut self, vrs: &[u32]) -> fmi2Status;
    fn set_real(&mut self, vrs: &[u32], values: &[f64]) -> fmi2Status;
    fn set_integer(&mut self, vrs: &[u32], values: &[i32]) -> fmi2Status;
    fn set_boolean(&mut self, vrs: &[u32], values: &[i32]) -> fmi2Status;
    fn set_string(&mut self, vrs: &[u32]) -> fmi2Status;
    fn do_step(&mut self, current_communication_point: f64, step: f64) -> fmi2Status;
    fn set_real_input_derivatives(&mut self, vrs: &[u32], orders: &[i32], values: &[f64]) -> fmi2Status;
    fn get_real_output_derivatives(&mut self, vrs: &[u32], orders: &[i32], out: &mut [f64]) -> fmi2Status;
    fn get_directional_derivative(&mut self, unknowns: &[u32], knowns: &[u32], seed: &[f64], out: &mut [f64]) -> fmi2Status;
    fn get_status(&self, kind: fmi2StatusKind) -> Result<fmi2Status, fmi2Status>;
    fn get_real_status(&self, kind: fmi2StatusKind) -> Result<f64, fmi2Status>;
    fn get_integer_status(&self, kind: fmi2StatusKind) -> Result<i32, fmi2Status>;
    fn get_boolean_status(&self, kind: fmi2StatusKind) -> Result<bool, fmi2Status>;
    fn get_string_status(&self, kind: fmi2StatusKind) -> Result<(), fmi2Status>;
    /// A copy of the instance's state.
    fn save(&self) -> SavedState;
    /// fmi2SetFMUstate (a state of another model is refused).
    fn restore(&mut self, state: &SavedState) -> fmi2Status;
    /// The state's bytes (see [`fmu_state`]), or why there are none (a state of another model).
    fn serialize(&self, state: &SavedState) -> Result<Vec<u8>, String>;
    /// fmi2DeSerializeFMUstate: the instance is not changed.
    fn deserialize(&self, bytes: &[u8]) -> Result<SavedState, fmi2Status>;
}

const FOREIGN_STATE: &str = "not an FMU state of this FMU";

impl<M: FmuModel> DynInstance for Instance<M> {
    fn name(&self) -> &str {
        Instance::name(self)
    }
    fn machine_state(&self) -> MachineState {
        Instance::machine_state(self)
    }
    fn time(&self) -> f64 {
        Instance::time(self)
    }
    fn enter(&self, function: Function) -> Result<(), fmi2Status> {
        Instance::enter(self, function)
    }
    fn refuse(&self, function: Function, reason: &str) -> fmi2Status {
        Instance::refuse(self, function, reason)
    }
    fn fatal(&mut self, function: Function, message: &str) -> fmi2Status {
        Instance::fatal(self, function, message)
    }
    fn unsupported(&self, function: Function, reason: &str) -> fmi2Status {
        Instance::unsupported(self, function, reason)
    }
    fn set_debug_logging(&mut self, on: bool, categories: &[&str]) -> fmi2Status {
        Instance::set_debug_logging(self, on, categories)
    }
    fn setup_experiment(&mut self, tolerance: Option<f64>, start_time: f64, stop_time: Option<f64>) -> fmi2Status {
        Instance::setup_experiment(self, tolerance, start_time, stop_time)
    }
    fn enter_initialization_mode(&mut self) -> fmi2Status {
        Instance::enter_initialization_mode(self)
    }
    fn exit_initialization_mode(&mut self) -> fmi2Status {
        Instance::exit_initialization_mode(self)
    }
    fn terminate(&mut self) -> fmi2Status {
        Instance::terminate(self)
    }
    fn reset(&mut self) -> fmi2Status {
        Instance::reset(self)
    }
    fn get_real(&mut self, vrs: &[u32], out: &mut [f64]) -> fmi2Status {
        Instance::get_real(self, vrs, out)
    }
    fn get_integer(&mut self, vrs: &[u32], out: &mut [i32]) -> fmi2Status {
        Instance::get_integer(self, vrs, out)
    }
    fn get_boolean(&mut self, vrs: &[u32], out: &mut [i32]) -> fmi2Status {
        Instance::get_boolean(self, vrs, out)
    }
    fn get_string(&mut self, vrs: &[u32]) -> fmi2Status {
        Instance::get_string(self, vrs)
    }
    fn set_real(&mut self, vrs: &[u32], values: &[f64]) -> fmi2Status {
        Instance::set_real(self, vrs, values)
    }
    fn set_integer(&mut self, vrs: &[u32], values: &[i32]) -> fmi2Status {
        Instance::set_integer(self, vrs, values)
    }
    fn set_boolean(&mut self, vrs: &[u32], values: &[i32]) -> fmi2Status {
        Instance::set_boolean(self, vrs, values)
    }
    fn set_string(&mut self, vrs: &[u32]) -> fmi2Status {
        Instance::set_string(self, vrs)
    }
    fn do_step(&mut self, current_communication_point: f64, step: f64) -> fmi2Status {
        Instance::do_step(self, current_communication_point, step)
    }
    fn set_real_input_derivatives(&mut self, vrs: &[u32], orders: &[i32], values: &[f64]) -> fmi2Status {
        Instance::set_real_input_derivatives(self, vrs, orders, values)
    }
    fn get_real_output_derivatives(&mut self, vrs: &[u32], orders: &[i32], out: &mut [f64]) -> fmi2Status {
        Instance::get_real_output_derivatives(self, vrs, orders, out)
    }
    fn get_directional_derivative(&mut self, unknowns: &[u32], knowns: &[u32], seed: &[f64], out: &mut [f64]) -> fmi2Status {
        Instance::get_directional_derivative(self, unknowns, knowns, seed, out)
    }
    fn get_status(&self, kind: fmi2StatusKind) -> Result<fmi2Status, fmi2Status> {
        Instance::get_status(self, kind)
    }
    fn get_real_status(&self, kind: fmi2StatusKind) -> Result<f64, fmi2Status> {
        Instance::get_real_status(self, kind)
    }
    fn get_integer_status(&self, kind: fmi2StatusKind) -> Result<i32, fmi2Status> {
        Instance::get_integer_status(self, kind)
    }
    fn get_boolean_status(&self, kind: fmi2StatusKind) -> Result<bool, fmi2Status> {
        Instance::get_boolean_status(self, kind)
    }
    fn get_string_status(&self, kind: fmi2StatusKind) -> Result<(), fmi2Status> {
        Instance::get_string_status(self, kind)
    }
    fn save(&self) -> SavedState {
        SavedState(Box::new(self.save_state()))
    }
    fn restore(&mut self, state: &SavedState) -> fmi2Status {
        match state.0.downcast_ref::<FmuState<M>>() {
            Some(state) => self.restore_state(state),
            None => {
                if let Err(s) = Instance::enter(self, Function::SetFMUstate) {
                    return s;
                }
                Instance::refuse(self, Function::SetFMUstate, FOREIGN_STATE)
            }
        }
    }
    fn serialize(&self, state: &SavedState) -> Result<Vec<u8>, String> {
        match state.0.downcast_ref::<FmuState<M>>() {
            Some(state) => Ok(fmu_state::serialize(self.fmu, state)),
            None => Err(FOREIGN_STATE.into()),
        }
    }
    fn deserialize(&self, bytes: &[u8]) -> Result<SavedState, fmi2Status> {
        self.deserialize_state(bytes).map(|state| SavedState(Box::new(state)))
    }
}

/// Finite and inside the table's [min, max]; the message reads like the physics' errors.
/// Whether a row is a Real output (what output derivatives and directional derivatives take).
fn real_output<M: FmuModel>(v: &Row<M>) -> bool {
    matches!(v.access, Access::Output { .. }) && v.ty == VarType::Real
}

fn check_range<A>(v: &Variable<A>, value: Value) -> Result<(), String> {
    let x = value.as_f64();
    let kind = if v.causality == Causality::Input { "input" } else { "parameter" };
    let unit = v.unit.map(|u| format!(" {u}")).unwrap_or_default();
    if !x.is_finite() {
        return Err(format!("{kind} {} = {x} is not finite", v.name));
    }
    let below = v.min.is_some_and(|min| x < min);
    let above = v.max.is_some_and(|max| x > max);
    if below || above {
        let min = v.min.map_or("-inf".to_string(), |m| m.to_string());
        let max = v.max.map_or("inf".to_string(), |m| m.to_string());
        return Err(format!("{kind} {} = {x} is out of range: allowed [{min}, {max}]{unit}", v.name));
    }
    Ok(())
}

#[cfg(test)]
mod tests;
