//! The FMI 2.0 Co-Simulation layer: it translates between an FMI host and the physics
//! ([`crate::model::Simulation`]), which knows nothing of FMI.
//!
//! - [`raw`]: the C types of the standard headers (no logic).
//! - [`machine`]: the state machine as a table (which call is legal in which state).
//! - [`instance`]: one FMU instance in safe Rust: get/set through the variables table,
//!   initialization, fmi2DoStep, FMU states. Unit-testable without a C host.
//! - [`fmu_state`]: the saved state and its versioned, checksummed byte format.
//! - [`model_description`]: `modelDescription.xml`, the GUID and the FMU's HTML
//!   documentation, all generated from [`crate::variables::VARIABLES`].
//! - [`exports`]: the 34 `#[no_mangle] extern "C"` functions, the only `unsafe` code.

pub mod exports;
pub mod fmu_state;
pub mod instance;
pub mod machine;
pub mod model_description;
pub mod raw;

pub use model_description::{guid, model_description_xml, MODEL_IDENTIFIER};
