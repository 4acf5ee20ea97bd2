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

/// How a table reads and writes a per-point parameter of model `M` (`Access::Parameter`'s pair).
pub(crate) type ParameterAccess<M> = (fn(&<M as FmuModel>::Parameters, usize) -> Value, fn(&mut <M as FmuModel>::Parameters, usize, Value));
/// How a table reads and writes a per-point input of model `M` (`Access::Input`'s pair).
pub(crate) type InputAccess<M> = (fn(&<M as FmuModel>::Inputs, usize) -> f64, fn(&mut <M as FmuModel>::Inputs, usize, f64));

/// The per-bogie-point rows of a co-simulated coach's table (Vehicle.fmu's four wheels,
/// Coach.fmu's eight): for each point k (0-based) the interface Jacobian's parameters
/// `couplingStiffness` [N/m] and `couplingDamping` [N·s/m] (value references 1000·(k + 1) + 70,
/// 71), then every point's input `suspensionForce` [N] (205), then each point's outputs
/// `staticLoad` [N], `bogieDisplacement` [m], `bogieVelocity` [m/s] (101–103).
pub(crate) struct BogiePointRows<M: FmuModel> {
    /// Number of bogie points.
    pub points: usize,
    /// The structured name of point k's `member`.
    pub name: fn(usize, &str) -> &'static str,
    /// Point k's wheel in words, for the descriptions ("wheel 1").
    pub wheel: fn(usize) -> String,
    /// The wheel's own weight in words, for the static load's description.
    pub own_weight: &'static str,
    pub coupling_stiffness: ParameterAccess<M>,
    pub coupling_damping: ParameterAccess<M>,
    pub suspension_force: InputAccess<M>,
    pub static_load: fn(&M::Outputs, usize) -> Value,
    pub bogie_displacement: fn(&M::Outputs, usize) -> Value,
    pub bogie_velocity: fn(&M::Outputs, usize) -> Value,
}

impl<M: FmuModel> BogiePointRows<M> {
    /// The rows, the suspension forces starting at `rest` [N] (the static loads).
    pub(crate) fn rows(&self, rest: &[f64]) -> Vec<Row<M>> {
        let mut rows = Vec::new();
        let (name, wheel) = (self.name, self.wheel);
        let couplings = [
            (
                "couplingStiffness",
                COUPLING_STIFFNESS,
                "N/m",
                "Interface Jacobian dP/dz_b of {wheel}'s suspension force [N/m]: inside a communication step the bogie frame \
                 feels P = P_n + couplingStiffness (z_b - z_b,prev) + couplingDamping (v_b - v_b,prev), integrated implicitly, \
                 anchored at the bogie motion of the previous communication point (which a Jacobi master's P_n was computed \
                 from); 0: plain Jacobi, the force held; the track FMU's primary stiffness k_r, from its directional derivative",
                self.coupling_stiffness,
            ),
            (
                "couplingDamping",
                COUPLING_DAMPING,
                "N.s/m",
                "Interface Jacobian dP/dv_b of {wheel}'s suspension force [N.s/m] (see couplingStiffness; the track FMU's \
                 primary damping c_r)",
                self.coupling_damping,
            ),
        ];
        for k in 0..self.points {
            for (member, number, unit, description, (get, set)) in couplings {
                let description = description.replace("{wheel}", &wheel(k));
                let row = real_row(name(k, member), indexed_value_reference(k, number), k, Causality::Parameter, unit, description);
                rows.push(with_access(Variable { start: Some(Value::Real(0.0)), min: Some(0.0), ..row }, Access::Parameter { get, set }));
            }
        }
        let (get, set) = self.suspension_force;
        for (k, &rest) in rest.iter().enumerate().take(self.points) {
            let (force, load) = (name(k, "suspensionForce"), name(k, "staticLoad"));
            let description = format!(
                "Total force P of static load and primary suspension on {}, downward positive [N], the wheel model's {force} \
                 (= {load} at rest; the bogie frame feels staticLoad - P)",
                wheel(k)
            );
            let input = real_row(force, indexed_value_reference(k, 205), k, Causality::Input, "N", description);
            rows.push(with_access(
                Variable { start: Some(Value::Real(rest)), min: Some(-MAX_SUSPENSION_FORCE), max: Some(MAX_SUSPENSION_FORCE), ..input },
                Access::Input { get, set },
            ));
        }
        for k in 0..self.points {
            let outputs = [
                (
                    "staticLoad",
                    101,
                    "N",
                    format!(
                        "Static load Q of {} on the rail, its share of the coach plus its own weight {} [N] (constant)",
                        wheel(k),
                        self.own_weight
                    ),
                    self.static_load,
                ),
                (
                    "bogieDisplacement",
                    102,
                    "m",
                    format!("Displacement of the bogie point above {} from static equilibrium, downward positive [m]", wheel(k)),
                    self.bogie_displacement,
                ),
                (
                    "bogieVelocity",
                    103,
                    "m/s",
                    format!("Velocity of the bogie point above {}, downward positive [m/s]", wheel(k)),
                    self.bogie_velocity,
                ),
            ];
            for (member, number, unit, description, get) in outputs {
                rows.push(with_access(
                    real_row(name(k, member), indexed_value_reference(k, number), k, Causality::Output, unit, description),
                    Access::Output { get },
                ));
            }
        }
        rows
    }
}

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
        let points = BogiePointRows::<Vehicle> {
            points: WHEELS,
            name: |w, member| indexed_name("wheel", w, member),
            wheel: |w| format!("wheel {}", w + 1),
            own_weight: "wheel.mass g",
            coupling_stiffness: (|p, w| Value::Real(p.coupling.stiffness[w]), |p, w, v| p.coupling.stiffness[w] = v.as_f64()),
            coupling_damping: (|p, w| Value::Real(p.coupling.damping[w]), |p, w, v| p.coupling.damping[w] = v.as_f64()),
            suspension_force: (|i, w| i.suspension_forces[w], |i, w, v| i.suspension_forces[w] = v),
            static_load: |o, w| Value::Real(o.static_load[w]),
            bogie_displacement: |o, w| Value::Real(o.bogie_displacement[w]),
            bogie_velocity: |o, w| Value::Real(o.bogie_velocity[w]),
        };
        rows.extend(points.rows(&CoachInputs::default().suspension_forces));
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

/// The [`FmuModel`] methods every co-simulated coach's adapter shares (`Vehicle.fmu`'s and
/// `Coach.fmu`'s): its run `$run` (a [`crate::vehicle::BodiesRun`] at the coach's size, with its
/// `new`, `outputs` and `output_rates`) is built, advanced, read, saved and restored, the
/// physics' errors turned into the layer's text; no events.
macro_rules! bodies_model {
    ($run:ty) => {
        fn validate_parameters(&self, parameters: &Self::Parameters) -> Result<(), String> {
            parameters.validate().map_err(|e| e.to_string())
        }

        fn validate_inputs(&self, inputs: &Self::Inputs) -> Result<(), String> {
            inputs.validate().map_err(|e| e.to_string())
        }

        fn build(&self, parameters: &Self::Parameters, inputs: &Self::Inputs) -> Result<$run, String> {
            <$run>::new(parameters, inputs).map_err(|e| e.to_string())
        }

        fn rebuild(&self, parameters: &Self::Parameters, state: &Self::State) -> Result<$run, String> {
            let mut run = <$run>::new(parameters, &state.inputs).map_err(|e| e.to_string())?;
            run.restore_state(state).map_err(|e| e.to_string())?;
            Ok(run)
        }

        fn parameters_of<'s>(&self, simulation: &'s $run) -> &'s Self::Parameters {
            simulation.parameters()
        }

        fn advance(&self, simulation: &mut $run, step: f64, inputs: &Self::Inputs) -> Result<(), StepError> {
            simulation.advance(step, inputs).map_err(step_error)
        }

        fn advance_ramped(&self, simulation: &mut $run, step: f64, start: &Self::Inputs, end: &Self::Inputs) -> Result<(), StepError> {
            simulation.advance_ramped(step, start, end).map_err(step_error)
        }

        fn time(&self, simulation: &$run) -> f64 {
            simulation.time()
        }

        fn outputs(&self, simulation: &$run, _inputs: &Self::Inputs, out: &mut Self::Outputs) {
            *out = simulation.outputs();
        }

        fn output_rates(&self, simulation: &$run, _inputs: &Self::Inputs, out: &mut Self::Outputs) {
            *out = simulation.output_rates();
        }

        fn watched(&self, _simulation: &$run) {}

        fn event(&self, _before: (), _now: (), _time: f64) -> Option<String> {
            None
        }

        fn save(&self, simulation: &$run) -> Self::State {
            simulation.save_state()
        }

        fn restore(&self, simulation: &mut $run, state: &Self::State) -> Result<(), String> {
            simulation.restore_state(state).map_err(|e| e.to_string())
        }
    };
}
pub(crate) use bodies_model;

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

    bodies_model!(CoachRun);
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
