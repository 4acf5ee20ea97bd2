//! One FMU instance in safe Rust: the state machine, get/set through the variables table,
//! initialization, fmi2DoStep and the FMU state. The `extern "C"` layer ([`super::exports`])
//! only checks pointers, turns C arrays into slices and calls these methods, so everything
//! here can be unit-tested (and fuzzed) without a C host.
//!
//! Every public method that answers an fmi2 call first checks the state machine
//! ([`super::machine`]), then its arguments, and logs the reason of any fmi2Error through the
//! host's logger (errors are always logged; everything else only in the categories the host
//! switched on).

use std::sync::OnceLock;

use crate::error::ModelError;
use crate::io::{Inputs, Outputs};
use crate::model::Simulation;
use crate::params::Parameters;
use crate::variables::{by_value_reference, Access, Causality, Value, VarType, Variable, VARIABLES};

use super::fmu_state::{self, FmuState};
use super::machine::{illegal_call_message, Function, MachineState};
use super::model_description::LOG_CATEGORIES;
use super::raw::{fmi2DoStepStatus, fmi2LastSuccessfulTime, fmi2PendingStatus, fmi2Status, fmi2StatusKind, fmi2Terminated};

use fmi2Status::{fmi2Error, fmi2Fatal, fmi2OK, fmi2Warning};

/// The host's logger, as the FMI layer wraps it: (status, category, message).
pub type LogFn = Box<dyn Fn(fmi2Status, &str, &str)>;

/// Relative tolerance of the communication-point check in fmi2DoStep: the host's
/// `currentCommunicationPoint` must be within 1e-9·max(1 s, |t|) of the FMU's own time t
/// (far below any step a host would take, far above the round-off of summing steps).
pub const TIME_TOLERANCE: f64 = 1e-9;

/// A provisional simulation built in Initialization Mode to answer fmi2GetReal of outputs
/// (the static equilibrium under the parameters and inputs set so far), kept with its key.
struct Provisional {
    parameters: Parameters,
    inputs: Inputs,
    simulation: Result<Simulation, ModelError>,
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

/// The table's row for a value reference, in O(1) (an index built once from the table).
fn variable(vr: u32) -> Option<&'static Variable> {
    static INDEX: OnceLock<Vec<Option<&'static Variable>>> = OnceLock::new();
    let index = INDEX.get_or_init(|| {
        let len = VARIABLES.iter().map(|v| v.value_reference as usize + 1).max().unwrap_or(0);
        let mut index = vec![None; len];
        for v in VARIABLES {
            index[v.value_reference as usize] = by_value_reference(v.value_reference);
        }
        index
    });
    index.get(vr as usize).copied().flatten()
}

/// Parameters at the table's start values.
pub fn start_parameters() -> Parameters {
    let mut p = Parameters::default();
    for v in VARIABLES {
        if let (Access::Parameter { set, .. }, Some(start)) = (v.access, v.start) {
            set(&mut p, start).expect("every start value of the table is accepted");
        }
    }
    p
}

/// Inputs at the table's start values.
pub fn start_inputs() -> Inputs {
    let mut i = Inputs::default();
    for v in VARIABLES {
        if let (Access::Input { set, .. }, Some(start)) = (v.access, v.start) {
            set(&mut i, start.as_f64());
        }
    }
    i
}

/// One FMU instance.
pub struct Instance {
    name: String,
    logger: Option<LogFn>,
    /// Debug logging switched on, per entry of [`LOG_CATEGORIES`].
    categories: [bool; LOG_CATEGORIES.len()],
    machine: MachineState,
    parameters: Parameters,
    inputs: Inputs,
    /// Experiment start time from fmi2SetupExperiment [s]; the model's own clock starts at 0.
    start_time: f64,
    simulation: Option<Simulation>,
    provisional: Option<Provisional>,
    /// Contact lost at the last communication point (for logEvents).
    contact_lost: bool,
}

const LOG_ERROR: &str = "logStatusError";
const LOG_WARNING: &str = "logStatusWarning";
const LOG_CALLS: &str = "logCalls";
const LOG_EVENTS: &str = "logEvents";

impl Instance {
    /// A new instance in state Instantiated, with parameters and inputs at their start values.
    pub fn new(name: &str, logger: Option<LogFn>, logging_on: bool) -> Self {
        Instance {
            name: name.to_owned(),
            logger,
            categories: [logging_on; LOG_CATEGORIES.len()],
            machine: MachineState::Instantiated,
            parameters: start_parameters(),
            inputs: start_inputs(),
            start_time: 0.0,
            simulation: None,
            provisional: None,
            contact_lost: false,
        }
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
    pub fn parameters(&self) -> &Parameters {
        &self.parameters
    }

    /// The inputs as stored (used by the next fmi2DoStep).
    pub fn inputs(&self) -> &Inputs {
        &self.inputs
    }

    /// The running simulation (after fmi2ExitInitializationMode).
    pub fn simulation(&self) -> Option<&Simulation> {
        self.simulation.as_ref()
    }

    /// The FMU's time: start time plus the model's elapsed time [s].
    pub fn time(&self) -> f64 {
        self.start_time + self.simulation.as_ref().map_or(0.0, Simulation::time)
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
        if let Err(e) = self.parameters.validate() {
            self.transition(MachineState::Error);
            return self.refuse(f, e);
        }
        let simulation = match self.provisional.take() {
            Some(p) if p.parameters == self.parameters && p.inputs == self.inputs => p.simulation,
            _ => Simulation::new(&self.parameters, &self.inputs),
        };
        match simulation {
            Ok(simulation) => {
                self.contact_lost = simulation.contact_lost();
                self.simulation = Some(simulation);
                self.transition(MachineState::StepComplete);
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
        self.parameters = start_parameters();
        self.inputs = start_inputs();
        self.start_time = 0.0;
        self.simulation = None;
        self.provisional = None;
        self.contact_lost = false;
        self.transition(MachineState::Instantiated);
        fmi2OK
    }

    // ---- get/set ---------------------------------------------------------------------------

    fn lookup(&self, f: Function, vr: u32, family: Family) -> Result<&'static Variable, fmi2Status> {
        let Some(v) = variable(vr) else {
            return Err(self.refuse(f, format!("unknown value reference {vr}")));
        };
        if !family.accepts(v.ty) {
            return Err(self.refuse(f, format!("variable {} (value reference {vr}) is of type {}", v.name, type_name(v.ty))));
        }
        Ok(v)
    }

    /// The outputs now: of the running simulation, or in Initialization Mode of a provisional
    /// one (the static equilibrium the simulation will start from).
    fn outputs(&mut self, f: Function) -> Result<Outputs, fmi2Status> {
        if let Some(sim) = &self.simulation {
            return Ok(sim.outputs());
        }
        if self.machine != MachineState::InitializationMode {
            return Err(
                self.refuse(f, format!("outputs are not available in state {} (no simulation: initialization failed)", self.machine))
            );
        }
        let fresh = matches!(&self.provisional, Some(p) if p.parameters == self.parameters && p.inputs == self.inputs);
        if !fresh {
            let simulation =
                self.parameters.validate().map_err(ModelError::from).and_then(|()| Simulation::new(&self.parameters, &self.inputs));
            self.provisional = Some(Provisional { parameters: self.parameters, inputs: self.inputs, simulation });
        }
        match &self.provisional.as_ref().expect("just built").simulation {
            Ok(sim) => Ok(sim.outputs()),
            Err(e) => Err(self.refuse(f, format!("outputs cannot be computed in Initialization Mode: {e}"))),
        }
    }

    /// Checks every value reference first (so nothing is written on failure), then writes
    /// `convert(value)` for each into `out`. The outputs are computed once per call.
    fn get<T>(&mut self, f: Function, family: Family, vrs: &[u32], out: &mut [T], convert: fn(Value) -> T) -> fmi2Status {
        if let Err(s) = self.enter(f) {
            return s;
        }
        self.trace(|| format!("{}(vr={vrs:?})", f.name()));
        let mut needs_outputs = false;
        for &vr in vrs {
            match self.lookup(f, vr, family) {
                Ok(v) => needs_outputs |= matches!(v.access, Access::Output { .. }),
                Err(s) => return s,
            }
        }
        let outputs = if needs_outputs {
            match self.outputs(f) {
                Ok(o) => o,
                Err(s) => return s,
            }
        } else {
            Outputs::default()
        };
        for (o, &vr) in out.iter_mut().zip(vrs) {
            let v = variable(vr).expect("checked above");
            *o = convert(match v.access {
                Access::Parameter { get, .. } => get(&self.parameters),
                Access::Input { get, .. } => Value::Real(get(&self.inputs)),
                Access::Output { get } => get(&outputs),
            });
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
        let mut parameters = self.parameters;
        let mut inputs = self.inputs;
        let mut inputs_changed = false;
        for (&vr, &value) in vrs.iter().zip(values) {
            let value = convert(value);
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
                    if let Err(e) = set(&mut parameters, value) {
                        return self.refuse(f, e);
                    }
                }
                Access::Input { set, .. } => {
                    if let Err(reason) = check_range(v, value) {
                        return self.refuse(f, reason);
                    }
                    set(&mut inputs, value.as_f64());
                    inputs_changed = true;
                }
            }
        }
        if inputs_changed {
            if let Err(e) = inputs.validate(1) {
                return self.refuse(f, e);
            }
        }
        self.parameters = parameters;
        self.inputs = inputs;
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
    /// (parameters beyond what the arithmetic carries) returns fmi2Error and moves to Error. `noSetFMUStatePriorToCurrentPoint` is
    /// ignored.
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
        let inputs = self.inputs;
        let sim = self.simulation.as_mut().expect("StepComplete has a simulation");
        if let Err(e) = sim.advance(step, &inputs) {
            if matches!(e, ModelError::NonFinite { .. }) {
                // The step ran and overflowed: nothing to continue from (FMI 2.0: Error state).
                self.transition(MachineState::Error);
            }
            return self.fail_step(e);
        }
        let lost = sim.contact_lost();
        if lost != self.contact_lost {
            let t = self.time();
            self.event(|| if lost { format!("contact lost at t = {t} s") } else { format!("contact regained at t = {t} s") });
            self.contact_lost = lost;
        }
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
    pub fn save(&self) -> FmuState {
        FmuState {
            machine: self.machine,
            parameters: self.parameters,
            inputs: self.inputs,
            start_time: self.start_time,
            simulation: self.simulation.as_ref().map(Simulation::save_state),
            contact_lost: self.contact_lost,
        }
    }

    /// fmi2SetFMUstate: back to a saved state (its machine state included). Refused, with the
    /// instance unchanged, when the physics cannot take the saved state.
    pub fn restore(&mut self, state: &FmuState) -> fmi2Status {
        let f = Function::SetFMUstate;
        if let Err(s) = self.enter(f) {
            return s;
        }
        self.trace(|| format!("fmi2SetFMUstate(state {} at t = {} s)", state.machine, state.start_time));
        if state.machine == MachineState::Fatal {
            return self.refuse(f, "a state saved in Fatal cannot be restored");
        }
        let replacement = match &state.simulation {
            None => Some(None),
            Some(saved) => match self.simulation.as_mut() {
                Some(sim) if *sim.parameters() == state.parameters => {
                    if let Err(e) = sim.restore_state(saved) {
                        return self.refuse(f, e);
                    }
                    None
                }
                _ => {
                    let built = Simulation::new(&state.parameters, &saved.inputs).and_then(|mut sim| {
                        sim.restore_state(saved)?;
                        Ok(sim)
                    });
                    match built {
                        Ok(sim) => Some(Some(sim)),
                        Err(e) => return self.refuse(f, e),
                    }
                }
            },
        };
        if let Some(simulation) = replacement {
            self.simulation = simulation;
        }
        self.parameters = state.parameters;
        self.inputs = state.inputs;
        self.start_time = state.start_time;
        self.contact_lost = state.contact_lost;
        self.transition(state.machine);
        fmi2OK
    }

    /// fmi2DeSerializeFMUstate: reads a blob written by [`fmu_state::serialize`]. The instance
    /// is not changed; a blob of another FMU, another parameter set, or a truncated or
    /// corrupted one is refused with the reason.
    pub fn deserialize(&self, bytes: &[u8]) -> Result<FmuState, fmi2Status> {
        let f = Function::DeSerializeFMUstate;
        self.enter(f)?;
        self.trace(|| format!("fmi2DeSerializeFMUstate({} bytes)", bytes.len()));
        fmu_state::deserialize(bytes, &self.parameters).map_err(|e| self.refuse(f, e))
    }

    /// Warns (fmi2Warning, logStatusWarning) without changing anything.
    pub fn warn(&self, function: Function, message: impl std::fmt::Display) -> fmi2Status {
        self.log(fmi2Warning, LOG_WARNING, &format!("{}: {}", function.name(), message));
        fmi2Warning
    }
}

/// Finite and inside the table's [min, max]; the message reads like the physics' errors.
fn check_range(v: &Variable, value: Value) -> Result<(), String> {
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
