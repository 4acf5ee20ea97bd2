//! WheelRail: the vertical wheel–rail contact force under a wheel flat.
//!
//! A 2D model after "A numerical model, based on FEM, for obtaining the vertical wheel-rail
//! contact force": a wheel on its primary suspension rolling (in time) over a bi-block half
//! track (UIC 54 rail as beam elements on discrete pad–block–ballast supports), with a Hertz
//! contact that can lose contact and a rounded wheel flat, integrated with Newmark's method.
//!
//! The physics ([`model::Simulation`] and the modules it uses) knows nothing of FMI; the FMI
//! 2.0 Co-Simulation layer lives in [`fmi`] and translates, for every FMU of [`fmus`] (one
//! model adapter each).

pub mod banded;
pub mod contact;
pub mod continuous;
pub mod docs;
pub mod error;
pub mod flat;
pub mod fmi;
pub mod fmus;
pub mod integrator;
pub mod io;
pub mod irregularity;
pub mod modal;
pub mod model;
pub mod newmark;
pub mod params;
pub mod receptance;
pub mod track;
pub mod truncated;
pub mod variables;
pub mod vehicle;
pub mod wheel;

pub use error::{InputError, ModelError, ParameterError};
pub use io::{Inputs, Outputs};
pub use model::{Integrator, Options, Simulation, SimulationState};
pub use params::Parameters;
