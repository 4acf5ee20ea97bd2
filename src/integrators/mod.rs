//! What every track integrator does, so that [`crate::simulation::Simulation`]'s step loop reads
//! like SPEC §2.6 and a new integrator is a new file implementing [`TrackIntegrator`].
//!
//! The linear track M ü + C u̇ + K u = Σ φ_i F_i is advanced one step at a time with the N
//! contact forces F_i unknown until the contacts are solved, so each step is split in two:
//!
//! 1. [`TrackIntegrator::predict`]: the rail displacement at each contact that the step would
//!    end with if the contact forces at its end were zero (w_free), and the step's flexibility
//!    matrix G at the contacts, so that w_i = w_free,i + Σ_j G_ij F_j for the unknown F;
//! 2. the caller solves the N Hertz laws together ([`crate::contact::solve_contacts`]);
//! 3. [`TrackIntegrator::correct`] completes the step with the solved forces.
//!
//! Moving contacts ([`TrackIntegrator::set_contacts`], [`TrackIntegrator::shift_one_bay`])
//! are placed by the caller, which knows the track's geometry.

use serde::de::DeserializeOwned;
use serde::{Deserialize, Serialize};

use crate::error::ModelError;
use crate::track::PointVector;

pub mod convolution;
pub mod modal;
pub mod newmark;
pub mod sparse;
pub mod truncated;
pub mod two_rails;

/// A linear observation of the track's state: Σ w_d u_d over its (DOF, weight) pairs, and
/// the same of the velocity (a block's motion is one pair of weight 1; the total ground force
/// is every rail seat's lowest body, [`crate::track::Track::ground_observation`]).
pub type Observation = Vec<(usize, f64)>;

/// The observation of one DOF.
pub fn dof(d: usize) -> Observation {
    vec![(d, 1.0)]
}

/// Which integrator advances the track.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum Integrator {
    /// For average acceleration (γ = ½, β = ¼): modal for one stationary contact (the paper's
    /// case, exact), truncated modal for moving contacts and for several wheels; sparse for
    /// any other Newmark scheme.
    Auto,
    /// Sparse-Cholesky Newmark (the reference; any γ, β; stationary or moving contacts).
    Sparse,
    /// Modal trapezoidal (average acceleration, stationary contacts; every mode, exact).
    Modal,
    /// Truncated modal trapezoidal with a residual-flexibility correction (average
    /// acceleration; stationary or moving contacts; measured against the sparse one in
    /// tests/truncated.rs).
    Truncated,
    /// Convolution with the impulse response: the continuous track's (`track.model` = 2), which
    /// uses it whatever integrator is asked for.
    Convolution,
}

/// The track part of a saved state: which integrator saved it, and that integrator's own
/// state in its own serialised form. Each integrator owns its state type and converts it
/// here ([`TrackState::encode`], [`TrackState::decode`]), so no file names every
/// integrator's state.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct TrackState {
    integrator: Integrator,
    bytes: Vec<u8>,
}

impl TrackState {
    /// The state `state` of an integrator of kind `integrator`.
    pub fn encode<S: Serialize>(integrator: Integrator, state: &S) -> Self {
        let bytes = bincode::serde::encode_to_vec(state, bincode::config::standard())
            .expect("an integrator's state is plain numbers, which always serialise");
        Self { integrator, bytes }
    }

    /// The state as the integrator of kind `integrator` saved it; refused when another kind
    /// saved it or the bytes do not decode as `S`.
    pub fn decode<S: DeserializeOwned>(&self, integrator: Integrator) -> Result<S, ModelError> {
        if self.integrator != integrator {
            return Err(ModelError::State {
                reason: format!("the state is of another integrator ({:?}, expected {integrator:?})", self.integrator),
            });
        }
        match bincode::serde::decode_from_slice(&self.bytes, bincode::config::standard()) {
            Ok((state, read)) if read == self.bytes.len() => Ok(state),
            _ => Err(ModelError::State { reason: format!("the {integrator:?} integrator's state does not decode") }),
        }
    }

    /// Which integrator saved this state.
    pub fn integrator(&self) -> Integrator {
        self.integrator
    }
}

/// A time integrator of the linear track with N contacts (see the module docs).
pub trait TrackIntegrator: std::fmt::Debug + Send {
    /// Makes h [s] the step size of the following steps, factorising when h is new.
    fn prepare(&mut self, h: f64) -> Result<(), ModelError>;

    /// First half of a step: writes w_free [m] (N values) and G [m/N] (N × N, row-major).
    /// `previous` are the contact forces at the start of the step [N].
    fn predict(&mut self, previous: &[f64], free: &mut [f64], flexibility: &mut [f64]);

    /// Second half of the step with the solved contact forces [N].
    fn correct(&mut self, forces: &[f64]);

    /// Static equilibrium under the contact loads `loads` [N] at rest.
    fn set_static(&mut self, loads: &[f64]);

    /// Static flexibility f₀_ij = φ_iᵀK⁻¹φ_j between the contacts at their start positions
    /// (N × N, row-major) [m/N].
    fn static_flexibility(&self) -> Vec<f64>;

    /// Rail displacement under contact i now [m].
    fn rail_displacement(&self, contact: usize) -> f64;

    /// Displacement [m] and velocity [m/s] of the i-th observation given at construction (the
    /// block nearest each stationary contact, the ground observation, …).
    fn observed_motion(&self, i: usize) -> (f64, f64);

    /// Displacement [m] and velocity [m/s] of any DOF, for integrators that keep the physical
    /// state (moving contacts report the block nearest where the contact is now).
    fn dof_motion(&self, _dof: usize) -> Option<(f64, f64)> {
        None
    }

    /// Moves the contacts to new shape-function vectors inside the contact window; false when
    /// this integrator's contacts are stationary.
    fn set_contacts(&mut self, _contacts: &[PointVector]) -> bool {
        false
    }

    /// Shifts the track state one bay back, the contact forces `forces` [N] moving from `at`
    /// to `back` (one bay behind) with it.
    fn shift_one_bay(&mut self, _forces: &[f64], _at: &[PointVector], _back: &[PointVector]) {}

    /// The total force into the ground now [N], for a track that computes it itself (the
    /// continuous one); None where the caller observes it ([`crate::track::Track::ground_observation`]).
    fn ground_force(&self) -> Option<f64> {
        None
    }

    /// A copy of the state.
    fn state(&self) -> TrackState;

    /// Replaces the state (kind and sizes checked; nothing changes on refusal).
    fn set_state(&mut self, state: &TrackState) -> Result<(), ModelError>;

    /// Factorisations (or per-step-size preparations) made so far.
    fn factorisations(&self) -> usize;

    /// Which integrator this is, and how many modes, DOFs or taps it advances.
    fn kind(&self) -> (Integrator, usize);
}
