//! What a model gives the FMI layer: the [`FmuModel`] trait.
//!
//! The layer knows nothing of physics. A model adapter (outside `src/fmi/`, e.g.
//! `src/fmus/wheelrail.rs`) implements [`FmuModel`] for a simulation of its own: the FMU's
//! identity ([`Identity`]), its variables table ([`Variables`]), and how to build, advance,
//! save and restore the simulation from the parameter and input structs that table reads and
//! writes. Everything FMI — the state machine, get/set with their checks, initialization,
//! fmi2DoStep's time checks, FMU states and their byte format, logging, the XML, the
//! `extern "C"` functions — is the layer's, written once for every model.
//!
//! The adapter is the translation: it turns the physics' errors into the text the layer logs
//! ([`StepError`] says whether a failed step left the instance as it was), and says which
//! changes of the simulation are worth a `logEvents` message ([`FmuModel::watched`]).
//!
//! The trait's methods take `&self`, so one adapter type can stand for several FMUs (e.g.
//! one per wheel count); each registered FMU is a value of it wrapped in [`super::fmu::Fmu`].

use std::fmt::Debug;

use serde::de::DeserializeOwned;
use serde::Serialize;

use super::table::{VariableInfo, Variables};

/// What makes an FMU itself: its names, its description, and its default experiment.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Identity {
    /// `modelIdentifier`: the FMU's library is `binaries/linux64/<modelIdentifier>.so`, and the
    /// FMU file `<modelIdentifier>.fmu`.
    pub model_identifier: &'static str,
    /// `modelName`.
    pub model_name: &'static str,
    /// The `description` attribute of `<fmiModelDescription>`.
    pub description: &'static str,
    /// Where the table lives, named in the generated XML's header comment.
    pub table_source: &'static str,
    /// What the FMU computes, for the documentation page (HTML, completes "FMI 2.0
    /// Co-Simulation FMU (modelIdentifier …): ").
    pub documentation: &'static str,
    /// Description of the `logEvents` log category (state-machine transitions and the
    /// model's own events).
    pub log_events: &'static str,
    /// `<DefaultExperiment>`: start time, stop time and step size [s].
    pub default_experiment: DefaultExperiment,
    /// What the FMU offers beyond inputs held over a step (`<CoSimulation>`'s flags).
    pub capabilities: Capabilities,
}

/// What a model offers beyond inputs held over a step; the layer writes it into
/// `<CoSimulation>` and serves the matching functions. Directional derivatives need no flag:
/// they are provided when some output declares a dependency ([`FmuModel::dependencies`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct Capabilities {
    /// `canInterpolateInputs="true"`: `fmi2SetRealInputDerivatives` (order 1) makes the inputs
    /// ramp through the next step ([`FmuModel::advance_ramped`]).
    pub interpolates_inputs: bool,
    /// `maxOutputDerivativeOrder="1"`: [`FmuModel::output_rates`] gives the first time
    /// derivative of every Real output (`fmi2GetRealOutputDerivatives`).
    pub output_derivatives: bool,
}

/// How an output depends on an input it declares (`dependenciesKind` of FMI 2.0 §2.2.8).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum DependencyKind {
    /// Linearly, with a constant factor (`constant`).
    Constant,
    /// Linearly, with a factor fixed after initialization (a parameter's; `fixed`).
    Fixed,
    /// Any other way (`dependent`).
    Dependent,
}

impl DependencyKind {
    /// The attribute value.
    pub fn name(self) -> &'static str {
        match self {
            DependencyKind::Constant => "constant",
            DependencyKind::Fixed => "fixed",
            DependencyKind::Dependent => "dependent",
        }
    }
}

/// A direct dependency of an output on an input: setting the input changes the output at once,
/// before any step (direct feedthrough).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Dependency {
    /// The input's name in the table.
    pub input: &'static str,
    pub kind: DependencyKind,
}

/// `<DefaultExperiment>` [s].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DefaultExperiment {
    pub start_time: f64,
    pub stop_time: f64,
    pub step_size: f64,
}

/// Why a step failed.
#[derive(Debug, Clone, PartialEq)]
pub enum StepError {
    /// Refused before anything changed (an input or a step size the model cannot take): the
    /// instance stays exactly as it was and the host may go on.
    Refused(String),
    /// The step ran and left nothing to continue from (e.g. it became non-finite): the
    /// instance goes to the Error state.
    Broken(String),
}

/// A model behind the FMI layer.
///
/// Contract the layer relies on:
/// - `build` starts a run from parameters the adapter validated (`validate_parameters`) and
///   inputs it validated (`validate_inputs`); `advance` holds `inputs` over `step` seconds and,
///   when it returns [`StepError::Refused`], changes nothing.
/// - `save` / `restore` / `rebuild` round-trip a run bit for bit; `restore` refuses a state
///   that does not fit (and then changes nothing).
/// - `time` is the run's own time from 0 at `build`; the layer adds the experiment's start.
/// - `outputs` may read the current `inputs` only for an output that declares them
///   ([`FmuModel::dependencies`]); every other output is a function of the run alone.
pub trait FmuModel: Sized + Send + Sync + 'static {
    /// Every parameter (fixed after initialization). `Default` plus the table's start values
    /// give the FMU's start values.
    type Parameters: Clone + PartialEq + Default + Debug + Serialize + DeserializeOwned + 'static;
    /// Every input, held constant over a communication step.
    type Inputs: Clone + PartialEq + Default + Debug + Serialize + DeserializeOwned + 'static;
    /// Everything the table's output rows read.
    type Outputs: Default + 'static;
    /// One run.
    type Simulation: 'static;
    /// What `save` keeps of a run: enough to continue it bit for bit.
    type State: Clone + PartialEq + Debug + Serialize + DeserializeOwned + 'static;
    /// The part of a run that `logEvents` reports changes of (e.g. contact lost or not),
    /// compared at every communication point.
    type Watched: Copy + PartialEq + Debug + Default + Serialize + DeserializeOwned + 'static;

    /// The FMU's identity. Called once per process.
    fn identity(&self) -> Identity;
    /// The FMU's variables table. Called once per process.
    fn variables(&self) -> Variables<Self>;

    /// Refuses a parameter set the model cannot compute with, with the reason (which names
    /// the parameter).
    fn validate_parameters(&self, parameters: &Self::Parameters) -> Result<(), String>;
    /// Refuses inputs the model cannot take, with the reason (which names the input).
    fn validate_inputs(&self, inputs: &Self::Inputs) -> Result<(), String>;

    /// A run at t = 0 (its static start) under `inputs`.
    fn build(&self, parameters: &Self::Parameters, inputs: &Self::Inputs) -> Result<Self::Simulation, String>;
    /// A run built for `parameters` and continued from `state`.
    fn rebuild(&self, parameters: &Self::Parameters, state: &Self::State) -> Result<Self::Simulation, String>;
    /// The parameters a run was built with.
    fn parameters_of<'s>(&self, simulation: &'s Self::Simulation) -> &'s Self::Parameters;

    /// Advances `simulation` by `step` [s] with `inputs` held constant.
    fn advance(&self, simulation: &mut Self::Simulation, step: f64, inputs: &Self::Inputs) -> Result<(), StepError>;
    /// The run's own time since `build` [s].
    fn time(&self, simulation: &Self::Simulation) -> f64;
    /// The outputs now, written over `out`: in place, since the outputs of a model of many
    /// wheels are large and a host reads them at every communication point (measured, the
    /// four-wheel model: returning its 704-byte outputs by value cost two copies of them per
    /// fmi2GetReal). `inputs` are the inputs now (set since the last step, perhaps), for the
    /// outputs with a direct dependency on them.
    fn outputs(&self, simulation: &Self::Simulation, inputs: &Self::Inputs, out: &mut Self::Outputs);

    /// Advances `simulation` by `step` [s] with the inputs ramping linearly from `start` (at
    /// the step's beginning) to `end` (at its end); only called when
    /// [`Capabilities::interpolates_inputs`] and some input derivative is non-zero. Refused
    /// steps change nothing, as for [`FmuModel::advance`].
    fn advance_ramped(
        &self,
        simulation: &mut Self::Simulation,
        step: f64,
        start: &Self::Inputs,
        end: &Self::Inputs,
    ) -> Result<(), StepError> {
        let _ = end;
        self.advance(simulation, step, start)
    }

    /// The first time derivative of every Real output now, written over `out` in the outputs'
    /// own layout (each field holds the rate of the quantity it holds in [`FmuModel::outputs`];
    /// units per second). Only called when [`Capabilities::output_derivatives`].
    fn output_rates(&self, simulation: &Self::Simulation, inputs: &Self::Inputs, out: &mut Self::Outputs) {
        let _ = (simulation, inputs, out);
    }

    /// The inputs `output` (a row of the table) depends on directly, for `<ModelStructure>` and
    /// `fmi2GetDirectionalDerivative`. None by default: outputs change only in a step.
    fn dependencies(&self, output: &VariableInfo) -> Vec<Dependency> {
        let _ = output;
        Vec::new()
    }

    /// The exact partial derivative ∂output/∂input now (units of output per unit of input), for
    /// one of the output's declared dependencies.
    fn partial_derivative(&self, simulation: &Self::Simulation, inputs: &Self::Inputs, output: &VariableInfo, input: &VariableInfo) -> f64 {
        let _ = (simulation, inputs, output, input);
        0.0
    }

    /// What this model's own extrapolation of its inputs through a step does, if it has one
    /// ([`FmuModel::advance_extrapolated`]): the description of the layer's Boolean parameter
    /// [`super::fmu::EXTRAPOLATE_INPUTS`], which the layer then adds to the FMU's variables (off
    /// by default; None, the default: no such parameter).
    fn input_extrapolation(&self) -> Option<&'static str> {
        None
    }

    /// Advances `simulation` by `step` [s] from `inputs`, the values the host set for t_n,
    /// extrapolated through the step as the model's own interface model of its partner says
    /// (only called with [`FmuModel::input_extrapolation`] switched on by the host and no input
    /// derivatives set for the step). The outputs afterwards are still read at `inputs`, the
    /// values set: only the step sees the extrapolation. Refused steps change nothing, as for
    /// [`FmuModel::advance`].
    fn advance_extrapolated(&self, simulation: &mut Self::Simulation, step: f64, inputs: &Self::Inputs) -> Result<(), StepError> {
        self.advance(simulation, step, inputs)
    }

    /// A warning about the run as parameterised and driven now (e.g. a time step too coarse
    /// for what the inputs ask), if any. The layer asks after initialization and after every
    /// step until it has logged one, and logs it once (status fmi2Warning, category
    /// `logStatusWarning`, whatever the debug-logging settings). Must be cheap.
    fn warning(&self, simulation: &Self::Simulation, inputs: &Self::Inputs) -> Option<String> {
        let _ = (simulation, inputs);
        None
    }

    /// What `logEvents` watches, now (cheap: read at every communication point).
    fn watched(&self, simulation: &Self::Simulation) -> Self::Watched;
    /// The `logEvents` message for a change of the watched part at `time` [s], if any.
    fn event(&self, before: Self::Watched, now: Self::Watched, time: f64) -> Option<String>;

    /// A copy of everything that changes during the run.
    fn save(&self, simulation: &Self::Simulation) -> Self::State;
    /// Continues `simulation` (of the same parameters) from `state`.
    fn restore(&self, simulation: &mut Self::Simulation, state: &Self::State) -> Result<(), String>;
}
