//! Errors of the physics library (no FMI type in here; the FMI layer translates).

use thiserror::Error;

/// A parameter the model cannot compute with.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum ParameterError {
    /// A value outside its allowed range (or not finite).
    #[error("parameter {name} = {value} is out of range: allowed {range}")]
    OutOfRange { name: &'static str, value: f64, range: String },
    /// A mesh setting that breaks a structural constraint.
    #[error("parameter {name} = {value} is invalid: {reason}")]
    Mesh { name: &'static str, value: f64, reason: String },
    /// A combination of options that is not available.
    #[error("parameter {name} = {value}: {reason}")]
    Unsupported { name: &'static str, value: f64, reason: String },
}

/// An input the model refuses in a step (the state is left unchanged).
#[derive(Debug, Clone, PartialEq, Error)]
pub enum InputError {
    #[error("input {name} = {value} is out of range: allowed {range}")]
    OutOfRange { name: String, value: f64, range: &'static str },
}

/// Anything the model can refuse.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum ModelError {
    #[error(transparent)]
    Parameter(#[from] ParameterError),
    #[error(transparent)]
    Input(#[from] InputError),
    /// A communication interval that is not a positive finite number of seconds.
    #[error("step size {interval} s is invalid: it must be finite and > 0")]
    BadInterval { interval: f64 },
    /// A communication interval needing more internal steps than the model accepts at once.
    #[error("step size {interval} s needs {steps} internal steps; at most {max} per call")]
    TooManySteps { interval: f64, steps: f64, max: u64 },
    /// The factorisation of the track's effective matrix failed.
    #[error("the track's effective matrix is not positive definite (time step {time_step} s)")]
    Factorisation { time_step: f64 },
    /// The static equilibrium a run starts from is not finite: a parameter set inside the
    /// table's ranges that the arithmetic cannot carry (e.g. a rail bending stiffness E·I near
    /// f64::MIN_POSITIVE, whose static flexibility overflows). Refused at construction.
    #[error("the static equilibrium is not finite (wheel {wheel}: displacement {displacement} m, static flexibility {flexibility} m/N): the parameters are beyond what the model can compute")]
    StaticNonFinite { wheel: usize, displacement: f64, flexibility: f64 },
    /// A saved state that does not fit this model.
    #[error("saved state refused: {reason}")]
    State { reason: String },
    /// The run became non-finite: a parameter set inside the table's ranges that the
    /// arithmetic cannot carry (e.g. a stiffness, damping or mass near f64::MAX or f64::MIN_POSITIVE).
    /// The simulation cannot go on; restore a saved state or start again.
    #[error("the run became non-finite in the step ending at t = {time} s (contact force {contact_force} N): the parameters are beyond what the model can compute; restore a saved state or reset")]
    NonFinite { time: f64, contact_force: f64 },
}
