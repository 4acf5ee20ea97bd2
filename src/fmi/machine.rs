//! The FMI 2.0 Co-Simulation state machine, as data: for every fmi2 function, the instance
//! states in which a call is legal (FMI 2.0.4 §4.2.4, the table of the Co-Simulation state
//! machine). Every exported function checks its row on entry; a call outside its row returns
//! fmi2Error and logs "illegal call sequence: <function> in state <state>".
//!
//! Two states of the standard are never entered by this FMU but are kept so the table reads
//! like the standard's: `StepFailed` (entered when fmi2DoStep returns fmi2Discard, which this
//! FMU never does) and `StepCanceled` (after fmi2CancelStep, which needs an asynchronous step).
//! `StepInProgress` is left out altogether: fmi2DoStep is synchronous, so a step is never in
//! progress when the host gets control back, and fmi2CancelStep is therefore never legal.
//!
//! Departures from the standard's table, each on purpose:
//! - `fmi2FreeInstance` is also legal in `Fatal`, so a host can always release the memory.
//! - A refused call (illegal in the current state, a bad argument, a refused value, a
//!   refused fmi2DoStep) returns fmi2Error and leaves the instance exactly as it was, state
//!   included, so the host may fix the call and go on (or, as FMI 2.0 §2.1.3 has it, restore
//!   a saved FMU state with fmi2SetFMUstate). The exceptions are a failed
//!   fmi2ExitInitializationMode, which leaves no simulation to step, and an fmi2DoStep whose
//!   run became non-finite (extreme parameters), which leaves none to continue (the run is
//!   dropped): the instance goes to `Error`, from which fmi2Reset, fmi2SetFMUstate or
//!   fmi2FreeInstance go on.

use serde::{Deserialize, Serialize};

/// State of one FMU instance.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum MachineState {
    Instantiated,
    InitializationMode,
    StepComplete,
    StepFailed,
    StepCanceled,
    Terminated,
    Error,
    Fatal,
}

impl MachineState {
    /// Every state, in the order of the standard's table.
    pub const ALL: [MachineState; 8] = [
        MachineState::Instantiated,
        MachineState::InitializationMode,
        MachineState::StepComplete,
        MachineState::StepFailed,
        MachineState::StepCanceled,
        MachineState::Terminated,
        MachineState::Error,
        MachineState::Fatal,
    ];

    pub fn name(self) -> &'static str {
        match self {
            MachineState::Instantiated => "Instantiated",
            MachineState::InitializationMode => "InitializationMode",
            MachineState::StepComplete => "StepComplete",
            MachineState::StepFailed => "StepFailed",
            MachineState::StepCanceled => "StepCanceled",
            MachineState::Terminated => "Terminated",
            MachineState::Error => "Error",
            MachineState::Fatal => "Fatal",
        }
    }
}

impl std::fmt::Display for MachineState {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

/// The 34 functions of the FMI 2.0 Co-Simulation API (common and CS-specific).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Function {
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

/// One row of the table.
#[derive(Debug, Clone, Copy)]
pub struct Legal {
    pub function: Function,
    /// The exported C name.
    pub name: &'static str,
    /// States in which the call is legal.
    pub states: &'static [MachineState],
}

use MachineState::*;

const ANY: &[MachineState] = &[Instantiated, InitializationMode, StepComplete, StepFailed, StepCanceled, Terminated, Error, Fatal];
const ANY_BUT_FATAL: &[MachineState] = &[Instantiated, InitializationMode, StepComplete, StepFailed, StepCanceled, Terminated, Error];
const GETTERS: &[MachineState] = &[InitializationMode, StepComplete, StepFailed, StepCanceled, Terminated, Error];
const SETTERS: &[MachineState] = &[Instantiated, InitializationMode, StepComplete];
const STATUS: &[MachineState] = &[StepComplete, StepFailed, Terminated];
const AFTER_STEP: &[MachineState] = &[StepComplete, StepFailed, StepCanceled, Terminated, Error];

/// The state machine. Indexed by `Function as usize` (a test checks the order).
pub static TABLE: [Legal; 34] = [
    Legal { function: Function::GetTypesPlatform, name: "fmi2GetTypesPlatform", states: ANY },
    Legal { function: Function::GetVersion, name: "fmi2GetVersion", states: ANY },
    Legal { function: Function::SetDebugLogging, name: "fmi2SetDebugLogging", states: ANY_BUT_FATAL },
    // Legal only when the instance does not exist yet; never checked against a state.
    Legal { function: Function::Instantiate, name: "fmi2Instantiate", states: &[] },
    Legal { function: Function::FreeInstance, name: "fmi2FreeInstance", states: ANY },
    Legal { function: Function::SetupExperiment, name: "fmi2SetupExperiment", states: &[Instantiated] },
    Legal { function: Function::EnterInitializationMode, name: "fmi2EnterInitializationMode", states: &[Instantiated] },
    Legal { function: Function::ExitInitializationMode, name: "fmi2ExitInitializationMode", states: &[InitializationMode] },
    Legal { function: Function::Terminate, name: "fmi2Terminate", states: &[StepComplete, StepFailed] },
    Legal { function: Function::Reset, name: "fmi2Reset", states: ANY_BUT_FATAL },
    Legal { function: Function::GetReal, name: "fmi2GetReal", states: GETTERS },
    Legal { function: Function::GetInteger, name: "fmi2GetInteger", states: GETTERS },
    Legal { function: Function::GetBoolean, name: "fmi2GetBoolean", states: GETTERS },
    Legal { function: Function::GetString, name: "fmi2GetString", states: GETTERS },
    Legal { function: Function::SetReal, name: "fmi2SetReal", states: SETTERS },
    Legal { function: Function::SetInteger, name: "fmi2SetInteger", states: SETTERS },
    Legal { function: Function::SetBoolean, name: "fmi2SetBoolean", states: SETTERS },
    Legal { function: Function::SetString, name: "fmi2SetString", states: SETTERS },
    Legal { function: Function::GetFMUstate, name: "fmi2GetFMUstate", states: ANY_BUT_FATAL },
    Legal { function: Function::SetFMUstate, name: "fmi2SetFMUstate", states: ANY_BUT_FATAL },
    Legal { function: Function::FreeFMUstate, name: "fmi2FreeFMUstate", states: ANY_BUT_FATAL },
    Legal { function: Function::SerializedFMUstateSize, name: "fmi2SerializedFMUstateSize", states: ANY_BUT_FATAL },
    Legal { function: Function::SerializeFMUstate, name: "fmi2SerializeFMUstate", states: ANY_BUT_FATAL },
    Legal { function: Function::DeSerializeFMUstate, name: "fmi2DeSerializeFMUstate", states: ANY_BUT_FATAL },
    Legal { function: Function::GetDirectionalDerivative, name: "fmi2GetDirectionalDerivative", states: GETTERS },
    Legal {
        function: Function::SetRealInputDerivatives,
        name: "fmi2SetRealInputDerivatives",
        states: &[Instantiated, InitializationMode, StepComplete],
    },
    Legal { function: Function::GetRealOutputDerivatives, name: "fmi2GetRealOutputDerivatives", states: AFTER_STEP },
    Legal { function: Function::DoStep, name: "fmi2DoStep", states: &[StepComplete] },
    // Legal only in StepInProgress, which a synchronous FMU never is in.
    Legal { function: Function::CancelStep, name: "fmi2CancelStep", states: &[] },
    Legal { function: Function::GetStatus, name: "fmi2GetStatus", states: STATUS },
    Legal { function: Function::GetRealStatus, name: "fmi2GetRealStatus", states: STATUS },
    Legal { function: Function::GetIntegerStatus, name: "fmi2GetIntegerStatus", states: STATUS },
    Legal { function: Function::GetBooleanStatus, name: "fmi2GetBooleanStatus", states: STATUS },
    Legal { function: Function::GetStringStatus, name: "fmi2GetStringStatus", states: STATUS },
];

impl Function {
    /// This function's row.
    pub fn row(self) -> &'static Legal {
        &TABLE[self as usize]
    }

    /// The exported C name, e.g. `fmi2DoStep`.
    pub fn name(self) -> &'static str {
        self.row().name
    }

    /// Whether a call is legal in `state`.
    pub fn is_legal_in(self, state: MachineState) -> bool {
        self.row().states.contains(&state)
    }
}

/// The message logged for an illegal call.
pub fn illegal_call_message(function: Function, state: MachineState) -> String {
    format!("illegal call sequence: {} in state {}", function.name(), state)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn table_is_indexed_by_function() {
        for (i, row) in TABLE.iter().enumerate() {
            assert_eq!(row.function as usize, i, "{} is out of place", row.name);
        }
        let mut names: Vec<&str> = TABLE.iter().map(|r| r.name).collect();
        names.sort();
        names.dedup();
        assert_eq!(names.len(), 34);
    }

    /// The standard's table transcribed independently of `TABLE`, one line per function:
    /// columns Instantiated, InitializationMode, StepComplete, StepFailed, StepCanceled,
    /// Terminated, Error, Fatal ('x' = legal).
    const STANDARD: &[(&str, &str)] = &[
        ("fmi2GetTypesPlatform", "xxxxxxxx"),
        ("fmi2GetVersion", "xxxxxxxx"),
        ("fmi2SetDebugLogging", "xxxxxxx."),
        ("fmi2Instantiate", "........"),
        ("fmi2FreeInstance", "xxxxxxxx"),
        ("fmi2SetupExperiment", "x......."),
        ("fmi2EnterInitializationMode", "x......."),
        ("fmi2ExitInitializationMode", ".x......"),
        ("fmi2Terminate", "..xx...."),
        ("fmi2Reset", "xxxxxxx."),
        ("fmi2GetReal", ".xxxxxx."),
        ("fmi2GetInteger", ".xxxxxx."),
        ("fmi2GetBoolean", ".xxxxxx."),
        ("fmi2GetString", ".xxxxxx."),
        ("fmi2SetReal", "xxx....."),
        ("fmi2SetInteger", "xxx....."),
        ("fmi2SetBoolean", "xxx....."),
        ("fmi2SetString", "xxx....."),
        ("fmi2GetFMUstate", "xxxxxxx."),
        ("fmi2SetFMUstate", "xxxxxxx."),
        ("fmi2FreeFMUstate", "xxxxxxx."),
        ("fmi2SerializedFMUstateSize", "xxxxxxx."),
        ("fmi2SerializeFMUstate", "xxxxxxx."),
        ("fmi2DeSerializeFMUstate", "xxxxxxx."),
        ("fmi2GetDirectionalDerivative", ".xxxxxx."),
        ("fmi2SetRealInputDerivatives", "xxx....."),
        ("fmi2GetRealOutputDerivatives", "..xxxxx."),
        ("fmi2DoStep", "..x....."),
        ("fmi2CancelStep", "........"),
        ("fmi2GetStatus", "..xx.x.."),
        ("fmi2GetRealStatus", "..xx.x.."),
        ("fmi2GetIntegerStatus", "..xx.x.."),
        ("fmi2GetBooleanStatus", "..xx.x.."),
        ("fmi2GetStringStatus", "..xx.x.."),
    ];

    #[test]
    fn table_matches_the_standard_call_by_call() {
        assert_eq!(STANDARD.len(), TABLE.len());
        for (row, (name, marks)) in TABLE.iter().zip(STANDARD) {
            assert_eq!(row.name, *name);
            for (state, mark) in MachineState::ALL.iter().zip(marks.chars()) {
                assert_eq!(row.function.is_legal_in(*state), mark == 'x', "{name} in {state}");
            }
        }
    }

    #[test]
    fn illegal_message_names_function_and_state() {
        assert_eq!(
            illegal_call_message(Function::DoStep, MachineState::Instantiated),
            "illegal call sequence: fmi2DoStep in state Instantiated"
        );
    }
}
