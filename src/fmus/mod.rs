//! The FMUs this library serves: one model adapter each (an implementation of
//! [`crate::fmi::adapter::FmuModel`]), behind the one FMI layer of [`crate::fmi`].
//!
//! ## Adding an FMU
//! A new FMU is a new table and a new model behind the same layer, never a copy of the layer:
//! 1. Write its adapter, e.g. `src/fmus/wheelrail4.rs`: a type implementing `FmuModel` (its
//!    identity, its variables table — per-wheel rows from templates, value references written
//!    in the template — and build / advance / outputs / save / restore of its simulation),
//!    and a `static` [`Fmu`](crate::fmi::fmu::Fmu) of it.
//! 2. Add that static to [`FMUS`] (built by `cargo run -p fmu-build` and tested by every
//!    parametrised test) or to [`VARIANTS`] (served by the library, built on request, e.g.
//!    `fmu-build --wheels 6`).
//! 3. `cargo run -p fmu-build -- --write-model-description` writes its committed copy,
//!    `modelDescription/<modelIdentifier>.xml`; commit it.
//! 4. Give the tests its small, fast configuration: a profile in `tests/fmi_host/fmus.rs`
//!    and an entry in `tests/python/fmus.py` (a test fails while one is missing).

pub mod coach;
pub mod design;
pub mod vehicle;
pub mod wheelrail;
pub mod wheelrail4;
pub mod wheelset_track;

use crate::fmi::fmu::AnyFmu;

/// The FMUs `cargo run -p fmu-build` builds (each as `target/fmu/<modelIdentifier>.fmu`) and
/// every parametrised test runs. The first is the single-wheel `WheelRail.fmu`.
pub static FMUS: &[&dyn AnyFmu] =
    &[&wheelrail::WHEELRAIL, &wheelrail4::WHEELRAIL4, &vehicle::VEHICLE, &coach::COACH, &wheelset_track::WHEELSET_TRACK];

/// FMUs the library serves too but `fmu-build` writes only on request (`--wheels N`).
pub static VARIANTS: &[&dyn AnyFmu] = &[
    &wheelrail4::WHEELRAIL2,
    &wheelrail4::WHEELRAIL3,
    &wheelrail4::WHEELRAIL5,
    &wheelrail4::WHEELRAIL6,
    &wheelrail4::WHEELRAIL7,
    &wheelrail4::WHEELRAIL8,
];

/// Every FMU the library serves: [`FMUS`], then [`VARIANTS`].
pub fn all() -> impl Iterator<Item = &'static dyn AnyFmu> {
    FMUS.iter().chain(VARIANTS).copied()
}

/// The served FMU with this `modelIdentifier`.
pub fn by_model_identifier(model_identifier: &str) -> Option<&'static dyn AnyFmu> {
    all().find(|fmu| fmu.identity().model_identifier == model_identifier)
}

/// Where the committed copy of an FMU's `modelDescription.xml` lives, relative to the
/// repository root: `modelDescription/modelDescription.xml` for `WheelRail` (as it always has),
/// `modelDescription/<modelIdentifier>.xml` for every other FMU. `fmu-build
/// --write-model-description` writes them; `tests/model_description.rs` fails when one is stale.
pub fn committed_model_description(model_identifier: &str) -> String {
    if model_identifier == "WheelRail" {
        "modelDescription/modelDescription.xml".into()
    } else {
        format!("modelDescription/{model_identifier}.xml")
    }
}
