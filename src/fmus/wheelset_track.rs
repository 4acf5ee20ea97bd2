//! `WheelsetTrack.fmu`: four wheelsets on the complete track (SPEC §9,
//! [`crate::simulation::Simulation::complete`]) behind the same FMI layer and the same table
//! design as the other track FMUs.
//!
//! The table:
//! - every parameter of `WheelRail.fmu` that the complete track uses (same names, value
//!   references and ranges; not `wheel.mass`, replaced by `wheelset.mass`, not `flat.depth`,
//!   per wheel here, not `vehicle.*`), read and written through `WheelRail.fmu`'s own rows;
//! - the complete track's own: `sleeper.type` (80), `sleeper.tieBarStiffness` (81),
//!   `sleeper.mass` (82), `sleeper.rollInertia` (83), `wheelset.mass` (84),
//!   `wheelset.rollInertia` (85), `suspension.lateralSemiSpacing` (86), `irregularity.crossLevel` (87),
//!   `slab.width` (88), `slab.torsionalStiffness` (89);
//! - per wheelset i and side, every per-wheel input and output of `WheelRail4.fmu`, named
//!   `wheelset[i].left.…` and `wheelset[i].right.…`, with the value reference of wheel
//!   w = 2(i − 1) + 1 (left) or + 2 (right) of the N-wheel table, 1000·w + k (so
//!   `wheelset[2].right.contactForce` is 4200), the same rule as `Coach.fmu`'s, so the pair
//!   connects name to name; `wheelset[i].left.flat.depth` and `.right.flat.depth` (1000·w + 19);
//! - per wheelset `wheelset[i].offset` (1000·w_left + 50), and the outputs
//!   `wheelset[i].displacement` (+ 60) and `wheelset[i].roll` (+ 61);
//! - `speed`, `distance`, `groundForce` (both rails together).

use crate::fmi::adapter::{DefaultExperiment, Dependency, DependencyKind, FmuModel, Identity, StepError};
use crate::fmi::fmu::Fmu;
use crate::fmi::table::{
    indexed_value_reference, leak, real_row, with_access, Access, Causality, EnumItem, EnumType, Row, Unit, Value, VarType, Variability,
    Variable, VariableInfo, Variables,
};
use crate::fmus::coach::{body_parameter_rows, WithCoach};
use crate::fmus::wheelrail::{
    step_error, track_advance_ramped, track_dependencies, track_partial, ENUM_TYPES, TRACK_CAPABILITIES, UNITS, VARIABLES, VEHICLE_MODEL,
    VEHICLE_UNITS, VEHICLE_VARIABLES,
};
use crate::fmus::wheelrail4::WheelRailN;
use crate::io::{Inputs, Outputs};
use crate::irregularity::HALF_GAUGE;
use crate::params::complete::{CompleteParameters, SleeperType, MAX_WHEELSETS};
use crate::simulation::{Options, Simulation, SimulationState};

/// Wheelsets on the complete track as an FMU.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct WheelsetTrack {
    /// Number of wheelsets N (1 … 4).
    pub wheelsets: usize,
}

/// `WheelsetTrack.fmu`: the coach's four wheelsets (SPEC §9).
pub static WHEELSET_TRACK: Fmu<WheelsetTrack> = Fmu::new(WheelsetTrack { wheelsets: MAX_WHEELSETS });

/// `sleeper.type`.
pub static SLEEPER_TYPE: EnumType = EnumType {
    name: "SleeperType",
    items: &[
        EnumItem { name: "biBlock", value: 1, description: "two blocks, each on its own layers, tied by a bar (sleeper.tieBarStiffness)" },
        EnumItem { name: "monoblock", value: 2, description: "one rigid sleeper with bounce and roll (sleeper.mass, sleeper.rollInertia)" },
    ],
};

/// The shared rows of `WheelRail.fmu` this FMU leaves out.
const NOT_SHARED: &[&str] = &["wheel.mass", "flat.depth"];

/// The per-side member names of wheel k (0-based), with the side.
fn side_name(k: usize, member: &str) -> &'static str {
    let side = if k.is_multiple_of(2) { "left" } else { "right" };
    leak(format!("wheelset[{}].{side}.{member}", k / 2 + 1))
}

/// Which wheel of which wheelset k (0-based) is, in words.
fn side_words(k: usize) -> String {
    let side = if k.is_multiple_of(2) { "left" } else { "right" };
    format!("wheelset {}'s {side} wheel", k / 2 + 1)
}

/// The wheelset-level row of wheelset i (0-based) for the per-element number `k`.
fn wheelset_value_reference(i: usize, k: u32) -> u32 {
    indexed_value_reference(2 * i, k)
}

/// A parameter row of `WheelRail.fmu` (`VARIABLES[k]`) for this FMU: read and written on the
/// complete track's rail through the row's own functions (the row's index here is k).
fn shared_parameter(k: usize) -> Row<WheelsetTrack> {
    let row = &VARIABLES[k];
    let access = Access::Parameter {
        get: |p: &CompleteParameters, k| match VARIABLES[k].access {
            Access::Parameter { get, .. } => get(&p.rail, VARIABLES[k].index),
            _ => unreachable!("a parameter row"),
        },
        set: |p: &mut CompleteParameters, k, v| match VARIABLES[k].access {
            Access::Parameter { set, .. } => set(&mut p.rail, VARIABLES[k].index, v),
            _ => unreachable!("a parameter row"),
        },
    };
    Variable { index: k, ..with_access(row.info(), access) }
}

macro_rules! complete_real {
    ($name:literal, $vr:literal, $unit:literal, $default:expr, $min:expr, $desc:literal, $($field:ident).+) => {
        with_access(
            Variable {
                start: Some(Value::Real($default)),
                min: Some($min),
                ..real_row($name, $vr, 0, Causality::Parameter, $unit, $desc.to_string())
            },
            Access::Parameter {
                get: |p: &CompleteParameters, _| Value::Real(p.$($field).+),
                set: |p: &mut CompleteParameters, _, v| p.$($field).+ = v.as_f64(),
            },
        )
    };
}

impl WithCoach for CompleteParameters {
    fn coach(&self) -> &crate::params::coach::WholeCoachParameters {
        &self.coach
    }
    fn coach_mut(&mut self) -> &mut crate::params::coach::WholeCoachParameters {
        &mut self.coach
    }
}

/// `vehicle.model` of `WheelRail4.fmu` (its row `VEHICLE_VARIABLES[k]`), read and written on the
/// complete track's rail.
fn vehicle_model_parameter(k: usize) -> Row<WheelsetTrack> {
    let access = Access::Parameter {
        get: |p: &CompleteParameters, k| match VEHICLE_VARIABLES[k].access {
            Access::Parameter { get, .. } => get(&p.rail, VEHICLE_VARIABLES[k].index),
            _ => unreachable!("a parameter row"),
        },
        set: |p: &mut CompleteParameters, k, v| match VEHICLE_VARIABLES[k].access {
            Access::Parameter { set, .. } => set(&mut p.rail, VEHICLE_VARIABLES[k].index, v),
            _ => unreachable!("a parameter row"),
        },
    };
    Variable {
        index: k,
        description:
            "Vehicle above the wheelsets: 1 none (the wheelset[i].left/right.bogie* and .staticLoad inputs drive the suspensions), \
                      2 car (the whole coach of vehicle.* on the four wheelsets, bounce, pitch and roll, integrated with the track; the \
                      static loads come from its statics and those inputs are ignored)",
        ..with_access(VEHICLE_VARIABLES[k].info(), access)
    }
}

/// A built-in coach's output row of its own (the rolls): `name`, value reference, unit,
/// description and the value.
fn coach_output(
    name: &'static str,
    value_reference: u32,
    unit: &'static str,
    description: &str,
    get: fn(&Outputs, usize) -> Value,
) -> Row<WheelsetTrack> {
    with_access(real_row(name, value_reference, 0, Causality::Output, unit, description.to_string()), Access::Output { get })
}

impl WheelsetTrack {
    /// The built-in whole coach's rows (`vehicle.model` = 2, SPEC §9): `vehicle.model` (60) and
    /// the body parameters with `Coach.fmu`'s names and numbers (61–69, 72–74), the outputs
    /// `carBody.*` and `bogie[j].*` of `WheelRail4.fmu` (220–233) and the rolls of `Coach.fmu`
    /// (`carBody.roll` 223, `carBody.rollAcceleration` 225, `bogie[j].roll` 233 + j).
    fn coach_rows() -> Vec<Row<WheelsetTrack>> {
        let model = VEHICLE_VARIABLES.iter().position(|v| v.name == "vehicle.model").expect("WheelRail4's vehicle.model row");
        let mut rows = vec![vehicle_model_parameter(model)];
        let start = CompleteParameters::default().coach;
        rows.extend(
            body_parameter_rows::<WheelsetTrack>(&start).into_iter().map(|row| Variable { variability: Variability::Fixed, ..row }),
        );
        for row in VEHICLE_VARIABLES.iter().filter(|v| v.causality == Causality::Output) {
            if let Access::Output { get } = row.access {
                let description =
                    row.description.replace("(wheels 1 and 2)", "(wheelsets 1 and 2)").replace("(wheels 3 and 4)", "(wheelsets 3 and 4)");
                rows.push(Variable {
                    description: leak(description.replace("without a car", "without the coach")),
                    ..with_access(row.info(), Access::Output { get })
                });
            }
        }
        rows.extend([
            coach_output(
                "carBody.roll",
                223,
                "rad",
                "Car body roll from static equilibrium, positive when the left side goes down [rad] (0 without the coach)",
                |o, _| Value::Real(o.car_body.roll),
            ),
            coach_output("carBody.rollAcceleration", 225, "rad/s2", "Car body roll acceleration [rad/s2] (0 without the coach)", |o, _| {
                Value::Real(o.car_body.roll_acceleration)
            }),
            coach_output(
                "bogie[1].roll",
                234,
                "rad",
                "Roll of bogie 1's frame, positive when the left side goes down [rad] (0 without the coach)",
                |o, _| Value::Real(o.bogies[0].roll),
            ),
            coach_output(
                "bogie[2].roll",
                235,
                "rad",
                "Roll of bogie 2's frame, positive when the left side goes down [rad] (0 without the coach)",
                |o, _| Value::Real(o.bogies[1].roll),
            ),
        ]);
        rows
    }

    /// The complete track's own parameters.
    fn complete_rows() -> Vec<Row<WheelsetTrack>> {
        let d = CompleteParameters::default();
        let fixed = |mut row: Row<WheelsetTrack>| {
            row.variability = Variability::Fixed;
            row
        };
        vec![
            Variable {
                name: "sleeper.type",
                value_reference: 80,
                index: 0,
                ty: VarType::Enumeration(&SLEEPER_TYPE),
                causality: Causality::Parameter,
                variability: Variability::Fixed,
                unit: None,
                start: Some(Value::Integer(1)),
                min: None,
                max: None,
                description: "What joins a support's two rail seats: 1 bi-block (two blocks tied by a bar), 2 monoblock (a rigid sleeper with bounce and roll)",
                access: Access::Parameter {
                    get: |p: &CompleteParameters, _| Value::Integer(p.sleeper.kind as i32),
                    set: |p: &mut CompleteParameters, _, v| {
                        p.sleeper.kind = if v.as_f64() == 2.0 { SleeperType::Monoblock } else { SleeperType::BiBlock };
                    },
                },
            },
            fixed(complete_real!("sleeper.tieBarStiffness", 81, "N/m", d.sleeper.tie_bar_stiffness, 0.0,
                "Bi-block tie bar as a shear spring between the two blocks k_t [N/m] (0: independent blocks)", sleeper.tie_bar_stiffness)),
            fixed(complete_real!("sleeper.mass", 82, "kg", d.sleeper.mass, f64::MIN_POSITIVE,
                "Monoblock sleeper mass m_s [kg]; each rail seat carries m_s/2 in place of block.mass", sleeper.mass)),
            fixed(complete_real!("sleeper.rollInertia", 83, "kg.m2", d.sleeper.roll_inertia, f64::MIN_POSITIVE,
                "Monoblock sleeper roll inertia about its centre I_s [kg.m2] (default: a uniform 2.6 m sleeper, m_s L^2/12)", sleeper.roll_inertia)),
            fixed(complete_real!("wheelset.mass", 84, "kg", d.wheelset.mass, f64::MIN_POSITIVE,
                "Wheelset mass m, both wheels and the axle [kg]", wheelset.mass)),
            fixed(complete_real!("wheelset.rollInertia", 85, "kg.m2", d.wheelset.roll_inertia, f64::MIN_POSITIVE,
                "Wheelset roll inertia about its centre I [kg.m2] (the Manchester benchmark's ratio I/m = 0.62 m2)", wheelset.roll_inertia)),
            fixed(complete_real!("slab.width", 88, "m", d.slab.width, 1.5,
                "Slab track: width B of the slab under both rails [m]; its roll inertia and its bending in roll scale by B^2/(12 b^2)", slab.width)),
            fixed(complete_real!("slab.torsionalStiffness", 89, "N.m2", d.slab.torsional_stiffness, 0.0,
                "Slab track: torsional stiffness G J of the slab under both rails [N.m2] (default: the 2.8 m x 0.3 m concrete slab)",
                slab.torsional_stiffness)),
            fixed(complete_real!("suspension.lateralSemiSpacing", 86, "m", d.lateral_semi_spacing, 0.05,
                "Lateral semi-spacing a of the primary suspensions, each at +-a from the track centre [m] (the wheels run at +-0.75 m)",
                lateral_semi_spacing)),
            Variable {
                name: "irregularity.crossLevel",
                value_reference: 87,
                index: 0,
                ty: VarType::Boolean,
                causality: Causality::Parameter,
                variability: Variability::Fixed,
                unit: None,
                start: Some(Value::Boolean(true)),
                min: None,
                max: None,
                description: "Whether the rails carry the German cross-level spectrum besides the vertical profile (left z_v + b theta, right z_v - b theta; German spectra only)",
                access: Access::Parameter {
                    get: |p: &CompleteParameters, _| Value::Boolean(p.cross_level),
                    set: |p: &mut CompleteParameters, _, v| p.cross_level = v.as_f64() != 0.0,
                },
            },
        ]
    }

    /// Wheelset i's (0-based) own rows: its offset, its wheels' flats, its bounce and roll.
    fn wheelset_rows(&self, i: usize) -> Vec<Row<WheelsetTrack>> {
        let n = i + 1;
        let defaults = CompleteParameters::with_wheelsets(self.wheelsets);
        let mut rows = vec![with_access(
            Variable {
                start: Some(Value::Real(defaults.rail.wheels.sites[2 * i].offset)),
                min: Some(0.0),
                ..real_row(
                    leak(format!("wheelset[{n}].offset")),
                    wheelset_value_reference(i, 50),
                    i,
                    Causality::Parameter,
                    "m",
                    format!("Distance of wheelset {n} behind wheelset 1 along the direction of travel [m] (wheelset 1: 0; increasing)"),
                )
            },
            Access::Parameter {
                get: |p: &CompleteParameters, i| Value::Real(p.rail.wheels.sites[2 * i].offset),
                set: |p: &mut CompleteParameters, i, v| {
                    p.rail.wheels.sites[2 * i].offset = v.as_f64();
                    p.rail.wheels.sites[2 * i + 1].offset = v.as_f64();
                    // The offsets' rows make the set an N-wheelset one.
                    p.rail.wheels.count = p.rail.wheels.count.max(2 * i as i32 + 2);
                },
            },
        )];
        for k in [2 * i, 2 * i + 1] {
            rows.push(with_access(
                Variable {
                    start: Some(Value::Real(defaults.rail.wheel_values(k).flat.depth)),
                    min: Some(0.0),
                    ..real_row(
                        side_name(k, "flat.depth"),
                        indexed_value_reference(k, 19),
                        k,
                        Causality::Parameter,
                        "m",
                        format!("Rounded flat depth d of {} [m] (0 = a round wheel)", side_words(k)),
                    )
                },
                Access::Parameter {
                    get: |p: &CompleteParameters, k| Value::Real(p.rail.wheel_values(k).flat.depth),
                    set: |p: &mut CompleteParameters, k, v| p.rail.wheels.sites[k].flat_depth = Some(v.as_f64()),
                },
            ));
        }
        rows.push(with_access(
            real_row(
                leak(format!("wheelset[{n}].displacement")),
                wheelset_value_reference(i, 60),
                i,
                Causality::Output,
                "m",
                format!("Bounce z of wheelset {n}, the mean of its wheels' displacements, downward positive [m]"),
            ),
            Access::Output {
                get: |o: &Outputs, i| Value::Real(0.5 * (o.wheels[2 * i].wheel_displacement + o.wheels[2 * i + 1].wheel_displacement)),
            },
        ));
        rows.push(with_access(
            real_row(
                leak(format!("wheelset[{n}].roll")),
                wheelset_value_reference(i, 61),
                i,
                Causality::Output,
                "rad",
                format!("Roll phi of wheelset {n}, positive when its left wheel is lower: (z_left - z_right)/(2 b), b = 0.75 m [rad]"),
            ),
            Access::Output {
                get: |o: &Outputs, i| {
                    Value::Real((o.wheels[2 * i].wheel_displacement - o.wheels[2 * i + 1].wheel_displacement) / (2.0 * HALF_GAUGE))
                },
            },
        ));
        rows
    }

    /// Every wheel's inputs and outputs: the N-wheel table's, renamed by wheelset and side.
    fn side_rows(&self) -> Vec<Row<WheelsetTrack>> {
        let wheels = WheelRailN { wheels: 2 * self.wheelsets }.variables();
        let mut rows = Vec::new();
        for row in wheels.rows() {
            let Some(rest) = row.name.strip_prefix("wheel[") else { continue };
            let access = match row.access {
                Access::Input { get, set } => Access::Input { get, set },
                Access::Output { get } => Access::Output { get },
                Access::Parameter { .. } => continue,
            };
            let member = &rest[rest.find("].").expect("an indexed name") + 2..];
            let k = row.index;
            let description = match member {
                "bogieDisplacement" => format!(
                    "Vertical displacement of the bogie point at {}'s primary suspension (+-suspension.lateralSemiSpacing), downward positive [m]",
                    side_words(k)
                ),
                "bogieVelocity" => format!("Vertical velocity of the bogie point at {}'s primary suspension, downward positive [m/s]", side_words(k)),
                "suspensionForce" => format!(
                    "Force P of static load and primary suspension on {}'s side of the wheelset, in its spring at +-lateralSemiSpacing, downward positive [N]",
                    side_words(k)
                ),
                _ => row.description.replace(&format!("wheel {}", k + 1), &side_words(k)),
            };
            rows.push(Variable { name: side_name(k, member), description: leak(description), ..with_access(row.info(), access) });
        }
        rows
    }
}

impl FmuModel for WheelsetTrack {
    type Parameters = CompleteParameters;
    type Inputs = Inputs;
    type Outputs = Outputs;
    type Simulation = Simulation;
    type State = SimulationState;
    /// Whether each wheel is in the air (bit k: wheel k, left wheels even).
    type Watched = u8;

    fn identity(&self) -> Identity {
        Identity {
            model_identifier: "WheelsetTrack",
            model_name: "WheelsetTrack",
            description: "Four wheelsets with bounce and roll on the complete track: two UIC 54 rails on bi-block or monoblock sleepers, \
                 a Hertz contact and a flat per wheel, every contact solved together every Newmark step",
            table_source: "src/fmus/wheelset_track.rs",
            documentation: "the vertical wheel&ndash;rail contact forces of both wheels of four wheelsets on two rails (wheelset 1 \
                 leads; left and right in the direction of travel). Displacements are positive downward, units are SI.",
            log_events: "State-machine transitions, loss and recovery of each wheel's contact",
            default_experiment: DefaultExperiment { start_time: 0.0, stop_time: 0.02, step_size: 1e-4 },
            capabilities: TRACK_CAPABILITIES,
        }
    }

    fn variables(&self) -> Variables<Self> {
        let defaults = CompleteParameters::with_wheelsets(self.wheelsets);
        let mut rows: Vec<Row<WheelsetTrack>> = Vec::new();
        for (k, row) in VARIABLES.iter().enumerate() {
            if NOT_SHARED.contains(&row.name) {
                continue;
            }
            match row.causality {
                Causality::Parameter => {
                    let mut shared = shared_parameter(k);
                    if row.name == "track.supportCount" {
                        shared.start = Some(Value::Integer(defaults.rail.track.support_count));
                    }
                    rows.push(shared);
                }
                Causality::Input if row.name == "speed" => {
                    if let Access::Input { get, set } = row.access {
                        rows.push(with_access(row.info(), Access::Input { get, set }));
                    }
                }
                Causality::Output if row.name == "distance" || row.name == "groundForce" => {
                    if let Access::Output { get } = row.access {
                        let mut shared = with_access(row.info(), Access::Output { get });
                        if row.name == "groundForce" {
                            shared.description = "Total force the track passes into the ground under both rails, every rail seat's lowest layer, downward positive [N]";
                        }
                        rows.push(shared);
                    }
                }
                _ => {}
            }
        }
        rows.extend(Self::complete_rows());
        for i in 0..self.wheelsets {
            rows.extend(self.wheelset_rows(i));
        }
        rows.extend(self.side_rows());
        if self.wheelsets == crate::params::coach::WHEELSETS {
            rows.extend(Self::coach_rows());
        }
        let units: Vec<Unit> = UNITS
            .iter()
            .chain(VEHICLE_UNITS.iter().filter(|u| !UNITS.iter().any(|v| v.name == u.name)))
            .copied()
            .chain([Unit { name: "rad/s2", kg: 0, m: 0, s: -2, m_half: false }])
            .collect();
        let enum_types: Vec<&EnumType> = ENUM_TYPES.iter().copied().chain([&SLEEPER_TYPE, &VEHICLE_MODEL]).collect();
        // Built once per process (see crate::fmi::fmu::Fmu), like the generated names.
        Variables::new(rows, Box::leak(units.into_boxed_slice()), Box::leak(enum_types.into_boxed_slice()))
    }

    fn validate_parameters(&self, parameters: &CompleteParameters) -> Result<(), String> {
        if parameters.wheelset_count() != self.wheelsets {
            return Err(format!("this FMU has {} wheelsets; the parameter set has {}", self.wheelsets, parameters.wheelset_count()));
        }
        parameters.validate().map_err(|e| e.to_string())
    }

    fn validate_inputs(&self, inputs: &Inputs) -> Result<(), String> {
        inputs.validate(2 * self.wheelsets).map_err(|e| e.to_string())
    }

    fn build(&self, parameters: &CompleteParameters, inputs: &Inputs) -> Result<Simulation, String> {
        Simulation::complete(parameters, inputs, Options::default()).map_err(|e| e.to_string())
    }

    fn rebuild(&self, parameters: &CompleteParameters, state: &SimulationState) -> Result<Simulation, String> {
        let mut simulation = self.build(parameters, &state.inputs)?;
        simulation.restore_state(state).map_err(|e| e.to_string())?;
        Ok(simulation)
    }

    fn parameters_of<'s>(&self, simulation: &'s Simulation) -> &'s CompleteParameters {
        simulation.complete_parameters().expect("this FMU builds complete tracks only")
    }

    fn advance(&self, simulation: &mut Simulation, step: f64, inputs: &Inputs) -> Result<(), StepError> {
        simulation.advance(step, inputs).map_err(step_error)
    }

    fn advance_ramped(&self, simulation: &mut Simulation, step: f64, start: &Inputs, end: &Inputs) -> Result<(), StepError> {
        track_advance_ramped(simulation, step, start, end)
    }

    fn dependencies(&self, output: &VariableInfo) -> Vec<Dependency> {
        let names = |j: usize, k: u32| {
            let member = match k % 1000 {
                101 => "staticLoad",
                102 => "bogieDisplacement",
                _ => "bogieVelocity",
            };
            side_name(j, member)
        };
        // A side's spring feels both wheels' Hertz compression (through the wheelset's roll): its
        // dependency on the other wheel's load is nonlinear as on its own.
        let partner = side_name(output.index ^ 1, "staticLoad");
        let mut dependencies = track_dependencies(output, 2 * self.wheelsets, names);
        for dependency in dependencies.iter_mut().filter(|d| d.input == partner) {
            dependency.kind = DependencyKind::Dependent;
        }
        dependencies
    }

    fn partial_derivative(&self, simulation: &Simulation, inputs: &Inputs, output: &VariableInfo, input: &VariableInfo) -> f64 {
        track_partial(simulation, inputs, output, input)
    }

    fn warning(&self, simulation: &Simulation, inputs: &Inputs) -> Option<String> {
        // Any wheel's flat: the half track's check on each wheel's own depth.
        let p = simulation.parameters();
        (0..simulation.wheel_count()).find_map(|k| {
            let mut one = *p;
            one.flat = p.wheel_values(k).flat;
            crate::flat::check_time_step(&one, inputs.speed, p.solver.time_step).map(|shortfall| format!("{}: {shortfall}", side_words(k)))
        })
    }

    fn time(&self, simulation: &Simulation) -> f64 {
        simulation.time()
    }

    fn outputs(&self, simulation: &Simulation, inputs: &Inputs, out: &mut Outputs) {
        simulation.write_contact_outputs_with(inputs, out);
    }

    fn watched(&self, simulation: &Simulation) -> u8 {
        simulation.contacts_lost()
    }

    fn event(&self, before: u8, now: u8, time: f64) -> Option<String> {
        let changes: Vec<String> = (0..2 * self.wheelsets)
            .filter(|k| (before ^ now) & (1 << k) != 0)
            .map(|k| {
                if now & (1 << k) != 0 {
                    format!("{} lost contact", side_words(k))
                } else {
                    format!("{} regained contact", side_words(k))
                }
            })
            .collect();
        (!changes.is_empty()).then(|| format!("{} at t = {time} s", changes.join(", ")))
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

    #[test]
    fn the_start_values_are_the_library_defaults() {
        let v = WHEELSET_TRACK.variables();
        assert_eq!(v.start_parameters(), CompleteParameters::with_wheelsets(4));
        assert_eq!(v.start_inputs(), Inputs::default());
    }

    #[test]
    fn per_side_value_references_follow_the_wheel_numbers() {
        let v = WHEELSET_TRACK.variables();
        assert_eq!(v.by_name("wheelset[2].right.contactForce").unwrap().value_reference, 4200);
        assert_eq!(v.by_name("wheelset[1].left.staticLoad").unwrap().value_reference, 1101);
        assert_eq!(v.by_name("wheelset[4].right.suspensionForce").unwrap().value_reference, 8205);
        assert_eq!(v.by_name("wheelset[3].offset").unwrap().value_reference, 5050);
        assert_eq!(v.by_name("wheelset[1].roll").unwrap().value_reference, 1061);
        assert!(v.by_name("wheel.mass").is_none() && v.by_name("wheel[1].contactForce").is_none());
        assert!(v.by_name("pad.stiffness").is_some() && v.by_name("sleeper.type").is_some());
    }
}
