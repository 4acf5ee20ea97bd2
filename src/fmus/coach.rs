//! `Coach.fmu`: the whole coach of SPEC §9 alone, its car body and two bogie frames with
//! bounce, pitch and roll ([`crate::vehicle::coach::WholeCoachRun`] around
//! [`crate::vehicle::coach::WholeCoachBodies`]), to co-simulate with `WheelsetTrack.fmu`
//! (four wheelsets on the complete track), connected name to name: its inputs
//! `wheelset[i].left.suspensionForce` / `wheelset[i].right.suspensionForce` from the wheels'
//! outputs of that name, its outputs `…bogieDisplacement`, `…bogieVelocity`, `…staticLoad` to
//! the wheels' inputs of those names (i = 1…4, wheelset 1 leading; left is +y, the side whose
//! going down is positive roll).
//!
//! **Force and gravity convention** (Vehicle.fmu's): `…suspensionForce` is the total force P of
//! static load and primary suspension on the wheel, downward positive (P = Q at rest); the
//! bogie frames feel Q − P at the bogie points and the bodies move from static equilibrium
//! (gravity and preloads cancel). `…staticLoad` is Q, the wheel's share of the coach plus its
//! own weight, wheelset.mass g / 2 (61 128.5625 N with the defaults, bit for bit the half
//! coach's). At rest, a wheel model fed these loads reports P = Q, this FMU then keeps every
//! body at 0.
//!
//! **Coupling at coarse steps** (SPEC §10): `wheelset[i].left.couplingStiffness` [N/m] and
//! `…couplingDamping` [N·s/m] (and right) are the interface Jacobian ∂P/∂z_b, ∂P/∂v_b at each
//! bogie point, integrated implicitly inside each communication step, anchored at the previous
//! communication point (0, the default: plain Jacobi); the suspension forces accept input
//! derivatives and every output has its first derivative (`fmi2GetRealOutputDerivatives`).
//!
//! The table. Value references of the per-side rows: 1000·w + k with w = 2(i − 1) + side + 1
//! (`wheelset[1].left` 1, `wheelset[1].right` 2, … `wheelset[4].right` 8) and k Vehicle.fmu's
//! number for the same quantity (`suspensionForce` 205, `staticLoad` 101, `bogieDisplacement`
//! 102, `bogieVelocity` 103, `couplingStiffness` 70, `couplingDamping` 71), the rule
//! `WheelsetTrack.fmu` follows too. The `vehicle.*` names Vehicle.fmu has keep its numbers
//! (61–69; here the whole coach's values), `solver.*` WheelRail.fmu's (22–24); new names get new
//! numbers: `vehicle.carBodyRollInertia` 72, `vehicle.bogieRollInertia` 73,
//! `vehicle.secondaryLateralSemiSpacing` 74; `suspension.lateralSemiSpacing` 86 and
//! `wheelset.mass` 84 are WheelsetTrack.fmu's numbers. Outputs: `carBody.displacement`,
//! `.acceleration`, `.pitch` 220–222 and `bogie[j].displacement`, `.pitch` 230–233 as
//! Vehicle.fmu; `carBody.roll` 223, `carBody.pitchAcceleration` 224, `carBody.rollAcceleration`
//! 225, `bogie[j].roll` 233 + j.
//! The primary suspension's stiffness and damping are not parameters here: the bodies do not
//! need them (the static loads follow from the lever rule).

use crate::fmi::adapter::{Capabilities, DefaultExperiment, FmuModel, Identity, StepError};
use crate::fmi::fmu::Fmu;
use crate::fmi::table::{leak, real_row, with_access, Access, Causality, Row, Unit, Value, Variable, Variables};
use crate::fmus::vehicle::{bodies_model, BogiePointRows};
use crate::fmus::wheelrail::{step_error, VARIABLES};
use crate::vehicle::coach::{
    WholeCoachInputs, WholeCoachOutputs, WholeCoachParameters, WholeCoachRun, WholeCoachRunParameters, WholeCoachState, COACH_WHEELS, LEFT,
};

/// The whole coach as an FMU.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Coach;

/// `Coach.fmu` (modelIdentifier `Coach`).
pub static COACH: Fmu<Coach> = Fmu::new(Coach);

/// Every unit the table uses.
const UNITS: &[Unit] = &[
    Unit { name: "kg", kg: 1, m: 0, s: 0, m_half: false },
    Unit { name: "kg.m2", kg: 1, m: 2, s: 0, m_half: false },
    Unit { name: "m", kg: 0, m: 1, s: 0, m_half: false },
    Unit { name: "s", kg: 0, m: 0, s: 1, m_half: false },
    Unit { name: "m/s", kg: 0, m: 1, s: -1, m_half: false },
    Unit { name: "m/s2", kg: 0, m: 1, s: -2, m_half: false },
    Unit { name: "N", kg: 1, m: 1, s: -2, m_half: false },
    Unit { name: "N/m", kg: 1, m: 0, s: -2, m_half: false },
    Unit { name: "N.s/m", kg: 1, m: 0, s: -1, m_half: false },
    Unit { name: "rad", kg: 0, m: 0, s: 0, m_half: false },
    Unit { name: "rad/s2", kg: 0, m: 0, s: -2, m_half: false },
    Unit { name: "1", kg: 0, m: 0, s: 0, m_half: false },
];

/// The structured name of bogie point k's (k = 2i + side, 0-based) `member`:
/// `wheelset[i + 1].left.member` or `…right.member`.
fn side_name(k: usize, member: &str) -> &'static str {
    leak(format!("wheelset[{}].{}.{member}", k / 2 + 1, side(k)))
}

/// `left` or `right`.
fn side(k: usize) -> &'static str {
    if k % 2 == LEFT {
        "left"
    } else {
        "right"
    }
}

type ParameterGet = fn(&WholeCoachRunParameters, usize) -> Value;
type ParameterSet = fn(&mut WholeCoachRunParameters, usize, Value);
type OutputGet = fn(&WholeCoachOutputs, usize) -> Value;

macro_rules! parameter {
    ($name:literal, $vr:literal, $unit:literal, $description:literal, $($field:ident).+) => {
        (
            $name,
            $vr,
            $unit,
            $description,
            (|p: &WholeCoachRunParameters, _| Value::Real(p.$($field).+)) as ParameterGet,
            (|p: &mut WholeCoachRunParameters, _, v: Value| p.$($field).+ = v.as_f64()) as ParameterSet,
        )
    };
}

macro_rules! output {
    ($name:literal, $vr:literal, $unit:literal, $description:literal, $($field:tt)+) => {
        ($name, $vr, $unit, $description, (|o: &WholeCoachOutputs, _| Value::Real(o.$($field)+)) as OutputGet)
    };
}

/// One of the whole coach's body parameters (`vehicle.*`, the bodies and the secondary
/// suspension), on [`WholeCoachParameters`]: the rows `Coach.fmu` and `WheelsetTrack.fmu`
/// (its built-in coach) both have, with the same names and value references.
pub(crate) struct BodyParameter {
    pub name: &'static str,
    pub value_reference: u32,
    pub unit: &'static str,
    pub description: &'static str,
    pub get: fn(&WholeCoachParameters) -> f64,
    pub set: fn(&mut WholeCoachParameters, f64),
}

macro_rules! body_parameter {
    ($name:literal, $vr:literal, $unit:literal, $description:literal, $field:ident) => {
        BodyParameter {
            name: $name,
            value_reference: $vr,
            unit: $unit,
            description: $description,
            get: |p| p.$field,
            set: |p, v| p.$field = v,
        }
    };
}

/// The whole coach's body parameters, in the order of the tables.
pub(crate) static BODY_PARAMETERS: [BodyParameter; 12] = [
    body_parameter!("vehicle.carBodyMass", 61, "kg", "Car body mass m_c, the whole car body [kg]", car_body_mass),
    body_parameter!(
        "vehicle.carBodyPitchInertia",
        62,
        "kg.m2",
        "Car body pitch moment of inertia about its centre J_c [kg.m2]",
        car_body_pitch_inertia
    ),
    body_parameter!(
        "vehicle.carBodyRollInertia",
        72,
        "kg.m2",
        "Car body roll moment of inertia about its centre I_c [kg.m2] (SPEC 9: the Manchester benchmark's, scaled by mass)",
        car_body_roll_inertia
    ),
    body_parameter!("vehicle.bogieMass", 63, "kg", "Bogie frame mass m_b, each bogie [kg]", bogie_mass),
    body_parameter!(
        "vehicle.bogiePitchInertia",
        64,
        "kg.m2",
        "Bogie frame pitch moment of inertia about its centre J_b, each bogie [kg.m2]",
        bogie_pitch_inertia
    ),
    body_parameter!(
        "vehicle.bogieRollInertia",
        73,
        "kg.m2",
        "Bogie frame roll moment of inertia about its centre I_b, each bogie [kg.m2]",
        bogie_roll_inertia
    ),
    body_parameter!(
        "vehicle.secondaryStiffness",
        65,
        "N/m",
        "Secondary suspension stiffness k_s at each side of each bogie, between the bogie frame and the car body [N/m]",
        secondary_stiffness
    ),
    body_parameter!(
        "vehicle.secondaryDamping",
        66,
        "N.s/m",
        "Secondary suspension damping c_s at each side of each bogie [N.s/m]",
        secondary_damping
    ),
    body_parameter!(
        "vehicle.secondaryLateralSemiSpacing",
        74,
        "m",
        "Lateral semi-spacing s of the secondary suspensions, at +s (left) and -s (right) of the centre line [m]",
        secondary_lateral_semi_spacing
    ),
    body_parameter!(
        "vehicle.bogieSpacing",
        67,
        "m",
        "Distance L between the bogie centres [m]; the wheelsets sit 0, b, L, L + b behind wheelset 1",
        bogie_spacing
    ),
    body_parameter!(
        "vehicle.wheelbase",
        68,
        "m",
        "Bogie wheelbase b, distance between a bogie's two wheelsets [m]; less than vehicle.bogieSpacing",
        wheelbase
    ),
    body_parameter!(
        "vehicle.gravity",
        69,
        "m/s2",
        "Gravitational acceleration g [m/s2]: the static wheel loads are g (wheelset.mass/2 + m_b/4 + m_c/8) for the symmetric coach",
        gravity
    ),
];

/// A parameter set that holds the whole coach's bodies ([`WholeCoachParameters`]): `Coach.fmu`'s
/// and `WheelsetTrack.fmu`'s (its built-in coach).
pub(crate) trait WithCoach {
    fn coach(&self) -> &WholeCoachParameters;
    fn coach_mut(&mut self) -> &mut WholeCoachParameters;
}

impl WithCoach for WholeCoachRunParameters {
    fn coach(&self) -> &WholeCoachParameters {
        &self.coach
    }
    fn coach_mut(&mut self) -> &mut WholeCoachParameters {
        &mut self.coach
    }
}

/// The rows of [`BODY_PARAMETERS`] for the table of `M`, their start values `start`'s (row k is
/// `BODY_PARAMETERS[k]`, its index k).
pub(crate) fn body_parameter_rows<M: FmuModel>(start: &WholeCoachParameters) -> Vec<Row<M>>
where
    M::Parameters: WithCoach,
{
    BODY_PARAMETERS
        .iter()
        .enumerate()
        .map(|(k, parameter)| {
            let row = real_row(
                parameter.name,
                parameter.value_reference,
                k,
                Causality::Parameter,
                parameter.unit,
                parameter.description.to_string(),
            );
            let access = Access::Parameter {
                get: |p: &M::Parameters, k| Value::Real((BODY_PARAMETERS[k].get)(p.coach())),
                set: |p: &mut M::Parameters, k, v| (BODY_PARAMETERS[k].set)(p.coach_mut(), v.as_f64()),
            };
            with_access(Variable { start: Some(Value::Real((parameter.get)(start))), min: Some(0.0), ..row }, access)
        })
        .collect()
}

impl Coach {
    fn rows(&self) -> Vec<Row<Coach>> {
        let mut rows = Vec::new();
        let start = WholeCoachRunParameters::default();
        rows.extend(body_parameter_rows::<Coach>(&start.coach));
        let parameters: [(&str, u32, &str, &str, ParameterGet, ParameterSet); 2] = [
            parameter!(
                "suspension.lateralSemiSpacing",
                86,
                "m",
                "Lateral semi-spacing a of the primary suspensions, the bogie points at +a (left) and -a (right) [m]",
                coach.primary_lateral_semi_spacing
            ),
            parameter!(
                "wheelset.mass",
                84,
                "kg",
                "Wheelset mass, both wheels [kg]; it enters the static loads only (each wheel's own weight wheelset.mass g / 2)",
                coach.wheelset_mass
            ),
        ];
        for (name, value_reference, unit, description, get, set) in parameters {
            let row = real_row(name, value_reference, 0, Causality::Parameter, unit, description.to_string());
            let row = Variable { start: Some(get(&start, 0)), min: Some(0.0), ..row };
            rows.push(with_access(row, Access::Parameter { get, set }));
        }
        let solver: [(&str, ParameterGet, ParameterSet); 3] = [
            ("solver.timeStep", |p, _| Value::Real(p.solver.time_step), |p, _, v| p.solver.time_step = v.as_f64()),
            ("solver.newmarkGamma", |p, _| Value::Real(p.solver.newmark_gamma), |p, _, v| p.solver.newmark_gamma = v.as_f64()),
            ("solver.newmarkBeta", |p, _| Value::Real(p.solver.newmark_beta), |p, _, v| p.solver.newmark_beta = v.as_f64()),
        ];
        for (name, get, set) in solver {
            let mut info = VARIABLES.iter().find(|v| v.name == name).unwrap_or_else(|| panic!("no shared row {name}")).info();
            if name == "solver.timeStep" {
                info.description =
                    "Largest internal Newmark time step of the bodies dt [s]; a communication step is split into equal steps no longer";
            }
            rows.push(with_access(info, Access::Parameter { get, set }));
        }
        let points = BogiePointRows::<Coach> {
            points: COACH_WHEELS,
            name: side_name,
            wheel: |k| format!("wheelset {}'s {} wheel", k / 2 + 1, side(k)),
            own_weight: "wheelset.mass g / 2",
            coupling_stiffness: (|p, k| Value::Real(p.coupling.stiffness[k]), |p, k, v| p.coupling.stiffness[k] = v.as_f64()),
            coupling_damping: (|p, k| Value::Real(p.coupling.damping[k]), |p, k, v| p.coupling.damping[k] = v.as_f64()),
            suspension_force: (|i, k| i.suspension_forces[k], |i, k, v| i.suspension_forces[k] = v),
            static_load: |o, k| Value::Real(o.static_load[k]),
            bogie_displacement: |o, k| Value::Real(o.bogie_displacement[k]),
            bogie_velocity: |o, k| Value::Real(o.bogie_velocity[k]),
        };
        rows.extend(points.rows(&WholeCoachInputs::default().suspension_forces));
        let outputs: [(&str, u32, &str, &str, OutputGet); 12] = [
            output!(
                "carBody.displacement",
                220,
                "m",
                "Car body centre displacement from static equilibrium, downward positive [m]",
                car_body.displacement
            ),
            output!(
                "carBody.acceleration",
                221,
                "m/s2",
                "Car body centre vertical acceleration, downward positive [m/s2]",
                car_body.acceleration
            ),
            output!(
                "carBody.pitch",
                222,
                "rad",
                "Car body pitch from static equilibrium, positive when the rear goes down [rad]",
                car_body.pitch
            ),
            output!(
                "carBody.roll",
                223,
                "rad",
                "Car body roll from static equilibrium, positive when the left side goes down [rad]",
                car_body.roll
            ),
            output!("carBody.pitchAcceleration", 224, "rad/s2", "Car body pitch acceleration [rad/s2]", car_body.pitch_acceleration),
            output!("carBody.rollAcceleration", 225, "rad/s2", "Car body roll acceleration [rad/s2]", car_body.roll_acceleration),
            output!(
                "bogie[1].displacement",
                230,
                "m",
                "Bounce of bogie 1's frame centre (wheelsets 1 and 2) from static equilibrium, downward positive [m]",
                bogies[0].displacement
            ),
            output!("bogie[1].pitch", 231, "rad", "Pitch of bogie 1's frame, positive when the rear goes down [rad]", bogies[0].pitch),
            output!("bogie[1].roll", 234, "rad", "Roll of bogie 1's frame, positive when the left side goes down [rad]", bogies[0].roll),
            output!(
                "bogie[2].displacement",
                232,
                "m",
                "Bounce of bogie 2's frame centre (wheelsets 3 and 4) from static equilibrium, downward positive [m]",
                bogies[1].displacement
            ),
            output!("bogie[2].pitch", 233, "rad", "Pitch of bogie 2's frame, positive when the rear goes down [rad]", bogies[1].pitch),
            output!("bogie[2].roll", 235, "rad", "Roll of bogie 2's frame, positive when the left side goes down [rad]", bogies[1].roll),
        ];
        for (name, value_reference, unit, description, get) in outputs {
            let row = real_row(name, value_reference, 0, Causality::Output, unit, description.to_string());
            rows.push(with_access(row, Access::Output { get }));
        }
        rows
    }
}

impl FmuModel for Coach {
    type Parameters = WholeCoachRunParameters;
    type Inputs = WholeCoachInputs;
    type Outputs = WholeCoachOutputs;
    type Simulation = WholeCoachRun;
    type State = WholeCoachState;
    /// Nothing to report as an event.
    type Watched = ();

    fn identity(&self) -> Identity {
        Identity {
            model_identifier: "Coach",
            model_name: "Coach",
            description: "Whole coach over both rails: car body and two bogie frames (bounce, pitch and roll) on the secondary \
                          suspension at each bogie side, driven by the eight primary suspension forces of four wheelsets \
                          (co-simulation partner of WheelsetTrack)",
            table_source: "src/fmus/coach.rs",
            documentation: "the whole coach above four wheelsets: car body and two bogie frames with bounce, pitch and roll on \
                            the secondary suspension at each bogie side, driven by the eight wheels' suspension forces, driving \
                            the eight bogie points. Displacements are positive downward from static equilibrium, roll positive \
                            when the left side goes down, units are SI.",
            log_events: "State-machine transitions",
            default_experiment: DefaultExperiment { start_time: 0.0, stop_time: 0.02, step_size: 1e-4 },
            capabilities: Capabilities { interpolates_inputs: true, output_derivatives: true },
        }
    }

    fn variables(&self) -> Variables<Self> {
        Variables::new(self.rows(), UNITS, &[])
    }

    bodies_model!(WholeCoachRun);
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_start_values_are_the_library_coach() {
        assert_eq!(COACH.variables().start_parameters(), WholeCoachRunParameters::default());
        assert_eq!(COACH.variables().start_inputs(), WholeCoachInputs::default());
    }

    #[test]
    fn per_side_value_references_follow_the_rule() {
        let v = COACH.variables();
        for (name, vr) in [
            ("wheelset[1].left.suspensionForce", 1205),
            ("wheelset[1].right.suspensionForce", 2205),
            ("wheelset[2].left.staticLoad", 3101),
            ("wheelset[3].right.bogieDisplacement", 6102),
            ("wheelset[4].right.bogieVelocity", 8103),
            ("wheelset[4].left.couplingStiffness", 7070),
            ("wheelset[2].right.couplingDamping", 4071),
            ("vehicle.carBodyMass", 61),
            ("carBody.acceleration", 221),
            ("bogie[2].roll", 235),
        ] {
            assert_eq!(v.by_name(name).unwrap_or_else(|| panic!("{name}")).value_reference, vr, "{name}");
        }
        // Every Real row has a unit, and every description carries it.
        for row in v.rows() {
            let unit = row.unit.unwrap_or_else(|| panic!("{} has no unit", row.name));
            assert!(row.description.contains(&format!("[{unit}]")), "{}: {}", row.name, row.description);
        }
    }
}
