//! `Vehicle.fmu`: the half coach of SPEC §7.3 alone ([`crate::vehicle::CoachRun`] around
//! [`crate::vehicle::VehicleBodies`]), to co-simulate with `WheelRail4.fmu`, connected name to
//! name: its inputs `wheel[i].suspensionForce` from the wheels' outputs of that name, its
//! outputs `wheel[i].bogieDisplacement`, `wheel[i].bogieVelocity`, `wheel[i].staticLoad` to
//! the wheels' inputs of those names.
//!
//! **Force and gravity convention**: `wheel[i].suspensionForce` is the total force P_i of
//! static load and primary suspension on wheel i, downward positive, exactly WheelRail4's
//! output (P_i = Q_i at rest); the bodies feel Q_i − P_i at the bogie points and move from
//! static equilibrium (gravity and preloads cancel). `wheel[i].staticLoad` is Q_i, the
//! wheel's share of the coach plus its own weight (61 128.5625 N with the defaults, bit for
//! bit the monolithic car's static load). At rest, WheelRail4 fed these loads reports
//! P_i = Q_i, this FMU then keeps every body at 0: the coupled pair at rest is the monolithic
//! car at rest.
//!
//! **Coupling at coarse steps** (SPEC §10): `wheel[i].couplingStiffness` [N/m] and
//! `wheel[i].couplingDamping` [N·s/m] (value references 1000·i + 70, 71) are the interface
//! Jacobian ∂P_i/∂z_b, ∂P_i/∂v_b, integrated implicitly inside each communication step (0, the
//! default: plain Jacobi); the suspension forces accept input derivatives (they ramp through a
//! step) and every output has its first derivative (`fmi2GetRealOutputDerivatives`).
//!
//! The table: the `vehicle.*` parameters of the four-wheel table (same names, value
//! references 61–69, descriptions), `wheel.mass` and `solver.*` of `WheelRail.fmu` (1, 22–24);
//! per wheel i the rows `1000·i + k` with k the single-wheel number of the same quantity
//! (`suspensionForce` 205, `staticLoad` 101, `bogieDisplacement` 102, `bogieVelocity` 103);
//! the `carBody.*` and `bogie[j].*` outputs of the four-wheel table (220–233).

use crate::fmi::adapter::{Capabilities, DefaultExperiment, FmuModel, Identity, StepError};
use crate::fmi::fmu::Fmu;
use crate::fmi::table::{indexed_name, indexed_value_reference, real_row, with_access, Access, Causality, Row, Value, Variable, Variables};
use crate::fmus::wheelrail::{step_error, VARIABLES, VEHICLE_VARIABLES};
use crate::vehicle::{CoachInputs, CoachOutputs, CoachParameters, CoachRun, CoachState, MAX_SUSPENSION_FORCE, WHEELS};

/// The per-wheel numbers k (value reference 1000·i + k) of the interface Jacobian's parameters.
const COUPLING_STIFFNESS: u32 = 70;
const COUPLING_DAMPING: u32 = 71;

/// The half coach as an FMU.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Vehicle;

/// `Vehicle.fmu` (modelIdentifier `Vehicle`).
pub static VEHICLE: Fmu<Vehicle> = Fmu::new(Vehicle);

/// Every unit the table uses.
const UNITS: &[crate::fmi::table::Unit] = &[
    crate::fmi::table::Unit { name: "kg", kg: 1, m: 0, s: 0, m_half: false },
    crate::fmi::table::Unit { name: "kg.m2", kg: 1, m: 2, s: 0, m_half: false },
    crate::fmi::table::Unit { name: "m", kg: 0, m: 1, s: 0, m_half: false },
    crate::fmi::table::Unit { name: "s", kg: 0, m: 0, s: 1, m_half: false },
    crate::fmi::table::Unit { name: "m/s", kg: 0, m: 1, s: -1, m_half: false },
    crate::fmi::table::Unit { name: "m/s2", kg: 0, m: 1, s: -2, m_half: false },
    crate::fmi::table::Unit { name: "N", kg: 1, m: 1, s: -2, m_half: false },
    crate::fmi::table::Unit { name: "N/m", kg: 1, m: 0, s: -2, m_half: false },
    crate::fmi::table::Unit { name: "N.s/m", kg: 1, m: 0, s: -1, m_half: false },
    crate::fmi::table::Unit { name: "rad", kg: 0, m: 0, s: 0, m_half: false },
    crate::fmi::table::Unit { name: "1", kg: 0, m: 0, s: 0, m_half: false },
];

/// The metadata of the shared row `name` (of the four-wheel or the single-wheel table).
fn shared_info(name: &str) -> Variable<()> {
    let row = VEHICLE_VARIABLES.iter().chain(VARIABLES).find(|v| v.name == name).unwrap_or_else(|| panic!("no shared row {name}"));
    let mut info = row.info();
    info.description = info.description.trim_end_matches(" (0 without a car)");
    info
}

type ParameterGet = fn(&CoachParameters, usize) -> Value;
type ParameterSet = fn(&mut CoachParameters, usize, Value);

macro_rules! parameter {
    ($name:literal, $($field:ident).+) => {
        (
            $name,
            (|p: &CoachParameters, _| Value::Real(p.$($field).+)) as ParameterGet,
            (|p: &mut CoachParameters, _, v: Value| p.$($field).+ = v.as_f64()) as ParameterSet,
        )
    };
}

type OutputGet = fn(&CoachOutputs, usize) -> Value;

impl Vehicle {
    fn rows(&self) -> Vec<Row<Vehicle>> {
        let mut rows = Vec::new();
        let parameters: [(&str, ParameterGet, ParameterSet); 13] = [
            parameter!("vehicle.carBodyMass", vehicle.car_body_mass),
            parameter!("vehicle.carBodyPitchInertia", vehicle.car_body_pitch_inertia),
            parameter!("vehicle.bogieMass", vehicle.bogie_mass),
            parameter!("vehicle.bogiePitchInertia", vehicle.bogie_pitch_inertia),
            parameter!("vehicle.secondaryStiffness", vehicle.secondary_stiffness),
            parameter!("vehicle.secondaryDamping", vehicle.secondary_damping),
            parameter!("vehicle.bogieSpacing", vehicle.bogie_spacing),
            parameter!("vehicle.wheelbase", vehicle.wheelbase),
            parameter!("vehicle.gravity", vehicle.gravity),
            parameter!("wheel.mass", wheel.mass),
            parameter!("solver.timeStep", solver.time_step),
            parameter!("solver.newmarkGamma", solver.newmark_gamma),
            parameter!("solver.newmarkBeta", solver.newmark_beta),
        ];
        for (name, get, set) in parameters {
            let mut info = shared_info(name);
            if name == "wheel.mass" {
                info.description = "Wheel mass m_w [kg], each wheel; it enters the static loads wheel[i].staticLoad only";
            }
            if name == "solver.timeStep" {
                info.description =
                    "Largest internal Newmark time step of the bodies dt [s]; a communication step is split into equal steps no longer";
            }
            rows.push(with_access(info, Access::Parameter { get, set }));
        }
        let couplings: [(&str, u32, &str, &str, ParameterGet, ParameterSet); 2] = [
            (
                "couplingStiffness",
                COUPLING_STIFFNESS,
                "N/m",
                "Interface Jacobian dP/dz_b of wheel {n}'s suspension force [N/m]: inside a communication step the bogie frame \
                 feels P = P_n + couplingStiffness (z_b - z_b,prev) + couplingDamping (v_b - v_b,prev), integrated implicitly, \
                 anchored at the bogie motion of the previous communication point (which a Jacobi master's P_n was computed \
                 from); 0: plain Jacobi, the force held; the track FMU's primary stiffness k_r, from its directional derivative",
                |p, w| Value::Real(p.coupling.stiffness[w]),
                |p, w, v| p.coupling.stiffness[w] = v.as_f64(),
            ),
            (
                "couplingDamping",
                COUPLING_DAMPING,
                "N.s/m",
                "Interface Jacobian dP/dv_b of wheel {n}'s suspension force [N.s/m] (see couplingStiffness; the track FMU's \
                 primary damping c_r)",
                |p, w| Value::Real(p.coupling.damping[w]),
                |p, w, v| p.coupling.damping[w] = v.as_f64(),
            ),
        ];
        for w in 0..WHEELS {
            for (member, k, unit, description, get, set) in couplings {
                let description = description.replace("{n}", &(w + 1).to_string());
                let row =
                    real_row(indexed_name("wheel", w, member), indexed_value_reference(w, k), w, Causality::Parameter, unit, description);
                rows.push(with_access(Variable { start: Some(Value::Real(0.0)), min: Some(0.0), ..row }, Access::Parameter { get, set }));
            }
        }
        let rest = CoachInputs::default().suspension_forces;
        for (w, rest) in rest.into_iter().enumerate() {
            let n = w + 1;
            let name = |member: &str| indexed_name("wheel", w, member);
            let input = real_row(
                name("suspensionForce"),
                indexed_value_reference(w, 205),
                w,
                Causality::Input,
                "N",
                format!(
                    "Total force P of static load and primary suspension on wheel {n}, downward positive [N], the wheel model's \
                     wheel[{n}].suspensionForce (= wheel[{n}].staticLoad at rest; the bogie frame feels staticLoad - P)"
                ),
            );
            rows.push(with_access(
                Variable { start: Some(Value::Real(rest)), min: Some(-MAX_SUSPENSION_FORCE), max: Some(MAX_SUSPENSION_FORCE), ..input },
                Access::Input {
                    get: |i: &CoachInputs, w| i.suspension_forces[w],
                    set: |i: &mut CoachInputs, w, v| i.suspension_forces[w] = v,
                },
            ));
        }
        for w in 0..WHEELS {
            let n = w + 1;
            let name = |member: &str| indexed_name("wheel", w, member);
            let outputs: [(&str, u32, &str, String, OutputGet); 3] = [
                (
                    "staticLoad",
                    101,
                    "N",
                    format!(
                        "Static load Q of wheel {n} on the rail, its share of the coach plus its own weight wheel.mass g [N] (constant)"
                    ),
                    |o, w| Value::Real(o.static_load[w]),
                ),
                (
                    "bogieDisplacement",
                    102,
                    "m",
                    format!("Displacement of the bogie point above wheel {n} from static equilibrium, downward positive [m]"),
                    |o, w| Value::Real(o.bogie_displacement[w]),
                ),
                ("bogieVelocity", 103, "m/s", format!("Velocity of the bogie point above wheel {n}, downward positive [m/s]"), |o, w| {
                    Value::Real(o.bogie_velocity[w])
                }),
            ];
            for (member, k, unit, description, get) in outputs {
                rows.push(with_access(
                    real_row(name(member), indexed_value_reference(w, k), w, Causality::Output, unit, description),
                    Access::Output { get },
                ));
            }
        }
        let outputs: [(&str, OutputGet); 7] = [
            ("carBody.displacement", |o, _| Value::Real(o.car_body.displacement)),
            ("carBody.acceleration", |o, _| Value::Real(o.car_body.acceleration)),
            ("carBody.pitch", |o, _| Value::Real(o.car_body.pitch)),
            ("bogie[1].displacement", |o, _| Value::Real(o.bogies[0].displacement)),
            ("bogie[1].pitch", |o, _| Value::Real(o.bogies[0].pitch)),
            ("bogie[2].displacement", |o, _| Value::Real(o.bogies[1].displacement)),
            ("bogie[2].pitch", |o, _| Value::Real(o.bogies[1].pitch)),
        ];
        for (name, get) in outputs {
            rows.push(with_access(shared_info(name), Access::Output { get }));
        }
        rows
    }
}

impl FmuModel for Vehicle {
    type Parameters = CoachParameters;
    type Inputs = CoachInputs;
    type Outputs = CoachOutputs;
    type Simulation = CoachRun;
    type State = CoachState;
    /// Nothing to report as an event.
    type Watched = ();

    fn identity(&self) -> Identity {
        Identity {
            model_identifier: "Vehicle",
            model_name: "Vehicle",
            description: "Half coach over one rail, vertical plane: car body and two bogie frames (bounce and pitch) on the \
                          secondary suspension, driven by the four wheels' primary suspension forces (co-simulation partner of \
                          WheelRail4)",
            table_source: "src/fmus/vehicle.rs",
            documentation: "the half coach above four wheels: car body and two bogie frames on the secondary suspension, \
                            driven by the wheels' suspension forces, driving the wheels' bogie points. Displacements are \
                            positive downward from static equilibrium, units are SI.",
            log_events: "State-machine transitions",
            default_experiment: DefaultExperiment { start_time: 0.0, stop_time: 0.02, step_size: 1e-4 },
            capabilities: Capabilities { interpolates_inputs: true, output_derivatives: true },
        }
    }

    fn variables(&self) -> Variables<Self> {
        Variables::new(self.rows(), UNITS, &[])
    }

    fn validate_parameters(&self, parameters: &CoachParameters) -> Result<(), String> {
        parameters.validate().map_err(|e| e.to_string())
    }

    fn validate_inputs(&self, inputs: &CoachInputs) -> Result<(), String> {
        inputs.validate().map_err(|e| e.to_string())
    }

    fn build(&self, parameters: &CoachParameters, inputs: &CoachInputs) -> Result<CoachRun, String> {
        CoachRun::new(parameters, inputs).map_err(|e| e.to_string())
    }

    fn rebuild(&self, parameters: &CoachParameters, state: &CoachState) -> Result<CoachRun, String> {
        let mut run = CoachRun::new(parameters, &state.inputs).map_err(|e| e.to_string())?;
        run.restore_state(state).map_err(|e| e.to_string())?;
        Ok(run)
    }

    fn parameters_of<'s>(&self, simulation: &'s CoachRun) -> &'s CoachParameters {
        simulation.parameters()
    }

    fn advance(&self, simulation: &mut CoachRun, step: f64, inputs: &CoachInputs) -> Result<(), StepError> {
        simulation.advance(step, inputs).map_err(step_error)
    }

    fn advance_ramped(&self, simulation: &mut CoachRun, step: f64, start: &CoachInputs, end: &CoachInputs) -> Result<(), StepError> {
        simulation.advance_ramped(step, start, end).map_err(step_error)
    }

    fn time(&self, simulation: &CoachRun) -> f64 {
        simulation.time()
    }

    fn outputs(&self, simulation: &CoachRun, _inputs: &CoachInputs, out: &mut CoachOutputs) {
        *out = simulation.outputs();
    }

    fn output_rates(&self, simulation: &CoachRun, _inputs: &CoachInputs, out: &mut CoachOutputs) {
        *out = simulation.output_rates();
    }

    fn watched(&self, _simulation: &CoachRun) {}

    fn event(&self, _before: (), _now: (), _time: f64) -> Option<String> {
        None
    }

    fn save(&self, simulation: &CoachRun) -> CoachState {
        simulation.save_state()
    }

    fn restore(&self, simulation: &mut CoachRun, state: &CoachState) -> Result<(), String> {
        simulation.restore_state(state).map_err(|e| e.to_string())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_start_values_are_the_library_coach() {
        assert_eq!(VEHICLE.variables().start_parameters(), CoachParameters::default());
        assert_eq!(VEHICLE.variables().start_inputs(), CoachInputs::default());
    }

    #[test]
    fn value_references_follow_the_shared_tables() {
        let v = VEHICLE.variables();
        assert_eq!(v.by_name("wheel[2].suspensionForce").unwrap().value_reference, 2205);
        assert_eq!(v.by_name("wheel[4].bogieDisplacement").unwrap().value_reference, 4102);
        assert_eq!(v.by_name("vehicle.carBodyMass").unwrap().value_reference, 61);
        assert_eq!(v.by_name("carBody.acceleration").unwrap().value_reference, 221);
    }

    /// At rest with the start inputs (the static loads), nothing moves over 1 s.
    #[test]
    fn at_rest_nothing_moves() {
        let mut run = CoachRun::new(&CoachParameters::default(), &CoachInputs::default()).unwrap();
        run.advance(1.0, &CoachInputs::default()).unwrap();
        let o = run.outputs();
        assert_eq!(o.car_body.displacement, 0.0);
        assert_eq!(o.bogie_displacement, [0.0; 4]);
        assert_eq!(o.static_load, CoachInputs::default().suspension_forces);
    }
}
