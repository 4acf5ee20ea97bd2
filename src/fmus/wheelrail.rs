//! `WheelRail.fmu`: the single-wheel model ([`crate::model::Simulation`]) behind the FMI
//! layer. Its variables table is [`crate::variables::VARIABLES`] (also the CLI's); this file
//! is the translation: the FMU's identity, and the physics' calls and errors in the layer's
//! terms.

use crate::error::ModelError;
use crate::fmi::adapter::{DefaultExperiment, FmuModel, Identity, StepError};
use crate::fmi::fmu::Fmu;
use crate::fmi::table::Variables;
use crate::io::{Inputs, Outputs};
use crate::model::{Simulation, SimulationState};
use crate::params::Parameters;
use crate::variables::{ENUM_TYPES, UNITS, VARIABLES};

/// The single-wheel model as an FMU.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct WheelRail;

/// `WheelRail.fmu` (modelIdentifier `WheelRail`).
pub static WHEELRAIL: Fmu<WheelRail> = Fmu::new(WheelRail);

/// The identity of `WheelRail.fmu`.
pub const IDENTITY: Identity = Identity {
    model_identifier: "WheelRail",
    model_name: "WheelRail",
    description: "Vertical wheel-rail contact force under a wheel flat: wheel on its primary suspension, Hertz contact, \
                  UIC 54 rail as beam elements on discrete pad-block-ballast supports, Newmark time stepping",
    table_source: "src/variables.rs",
    documentation: "the vertical wheel&ndash;rail contact force under a wheel flat. Displacements are positive downward, \
                    units are SI.",
    log_events: "State-machine transitions, loss and recovery of wheel-rail contact",
    // SPEC: one pass of the paper case.
    default_experiment: DefaultExperiment { start_time: 0.0, stop_time: 0.02, step_size: 1e-4 },
};

impl FmuModel for WheelRail {
    type Parameters = Parameters;
    type Inputs = Inputs;
    type Outputs = Outputs;
    type Simulation = Simulation;
    type State = SimulationState;
    /// Whether the wheel is in the air.
    type Watched = bool;

    fn identity(&self) -> Identity {
        IDENTITY
    }

    fn variables(&self) -> Variables<Self> {
        Variables::new(VARIABLES.iter().copied(), UNITS, ENUM_TYPES)
    }

    fn validate_parameters(&self, parameters: &Parameters) -> Result<(), String> {
        parameters.validate().map_err(|e| e.to_string())
    }

    fn validate_inputs(&self, inputs: &Inputs) -> Result<(), String> {
        inputs.validate(1).map_err(|e| e.to_string())
    }

    fn build(&self, parameters: &Parameters, inputs: &Inputs) -> Result<Simulation, String> {
        Simulation::new(parameters, inputs).map_err(|e| e.to_string())
    }

    fn rebuild(&self, parameters: &Parameters, state: &SimulationState) -> Result<Simulation, String> {
        let mut simulation = Simulation::new(parameters, &state.inputs).map_err(|e| e.to_string())?;
        simulation.restore_state(state).map_err(|e| e.to_string())?;
        Ok(simulation)
    }

    fn parameters_of<'s>(&self, simulation: &'s Simulation) -> &'s Parameters {
        simulation.parameters()
    }

    fn advance(&self, simulation: &mut Simulation, step: f64, inputs: &Inputs) -> Result<(), StepError> {
        simulation.advance(step, inputs).map_err(|e| match e {
            // The step ran and overflowed: nothing to continue from.
            ModelError::NonFinite { .. } => StepError::Broken(e.to_string()),
            // Refused before anything changed.
            _ => StepError::Refused(e.to_string()),
        })
    }

    fn time(&self, simulation: &Simulation) -> f64 {
        simulation.time()
    }

    fn outputs(&self, simulation: &Simulation, out: &mut Outputs) {
        simulation.write_outputs(out);
    }

    fn watched(&self, simulation: &Simulation) -> bool {
        simulation.contact_lost()
    }

    fn event(&self, _before: bool, contact_lost: bool, time: f64) -> Option<String> {
        Some(if contact_lost { format!("contact lost at t = {time} s") } else { format!("contact regained at t = {time} s") })
    }

    fn save(&self, simulation: &Simulation) -> SimulationState {
        simulation.save_state()
    }

    fn restore(&self, simulation: &mut Simulation, state: &SimulationState) -> Result<(), String> {
        simulation.restore_state(state).map_err(|e| e.to_string())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fmi::fmu::AnyFmu;
    use crate::fmi::table::Value;

    /// The adapter's direct run (the tests' reference for the C interface) is the physics'
    /// own run, bit for bit: the translation adds nothing.
    #[test]
    fn the_direct_run_is_the_simulations_run() {
        let settings = [
            ("track.supportCount", Value::Integer(6)),
            ("track.elementsPerBay", Value::Integer(2)),
            ("speed", Value::Real(20.0)),
            ("staticLoad", Value::Real(55_000.0)),
        ];
        let direct = WHEELRAIL.run_direct(&settings, &[], 1e-4, 80).unwrap();
        let mut p = Parameters::default();
        p.track.support_count = 6;
        p.track.elements_per_bay = 2;
        let mut inputs = Inputs { speed: 20.0, ..Inputs::default() };
        inputs.static_load = 55_000.0;
        let mut sim = Simulation::new(&p, &inputs).unwrap();
        for (n, row) in direct.iter().enumerate() {
            if n > 0 {
                sim.advance(1e-4, &inputs).unwrap();
            }
            let o = sim.outputs();
            let expected = [
                o.contact_force,
                o.wheel_displacement,
                o.rail_displacement,
                o.contact_deflection,
                o.wheel_velocity,
                o.suspension_force,
                o.block_displacement,
                o.ballast_force,
                o.irregularity,
                o.distance,
            ];
            for (k, x) in expected.iter().enumerate() {
                assert_eq!(row[k], Value::Real(*x), "output {k} after {n} steps");
            }
            assert_eq!(row[10], Value::Boolean(o.contact_lost));
        }
    }

    #[test]
    fn the_start_values_are_the_physics_defaults() {
        assert_eq!(WHEELRAIL.variables().start_parameters(), Parameters::default());
        assert_eq!(WHEELRAIL.variables().start_inputs(), Inputs::default());
    }
}
