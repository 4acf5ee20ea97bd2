//! `WheelRail4.fmu` and its N-wheel variants: N wheels on one rail ([`crate::simulation::Simulation`]
//! with `wheels.count` = N, SPEC §7.1) behind the same FMI layer and the same table design as
//! `WheelRail.fmu`.
//!
//! The table: every parameter of `WheelRail.fmu` except `flat.depth` (shared by every wheel,
//! same names and value references), then per wheel i = 1 … N the rows written once as
//! templates below — parameters `wheel[i].offset`, `wheel[i].flat.depth`; inputs
//! `wheel[i].staticLoad`, `wheel[i].bogieDisplacement`, `wheel[i].bogieVelocity`,
//! `wheel[i].railIrregularity`; outputs `wheel[i].contactForce` … `wheel[i].contactLost` — and
//! the shared input `speed` and output `distance`. A per-wheel row's value reference is
//! `1000·i + k`, k the value reference of the same quantity in `WheelRail.fmu` (so
//! `wheel[2].contactForce` is 2200; `wheel[i].offset`, which has no single-wheel counterpart,
//! has k = 50).
//!
//! **Input extrapolation** (SPEC §10, four wheels with `vehicle.model` = 1 none): the layer's
//! Boolean parameter `coupling.extrapolateInputs` (value reference 90, false by default) makes
//! each communication step carry the bogie points above the wheels through the step as the
//! bogie frames of `vehicle.*` would move under the wheels' own suspension forces, instead of
//! holding `wheel[i].bogieDisplacement` and `wheel[i].bogieVelocity` at the values the host set
//! ([`extrapolated_advance`]). It needs nothing from the host (no input derivatives), so a Jacobi
//! master (libcosim's and ecos' fixed step) gets it too.

use crate::fmi::adapter::{DefaultExperiment, Dependency, FmuModel, Identity, StepError};
use crate::fmi::fmu::Fmu;
use crate::fmi::table::{
    indexed_name, indexed_value_reference, leak, real_row, with_access, Access, Causality, Row, Value, VarType, Variability, Variable,
    VariableInfo, Variables,
};
use crate::fmus::wheelrail::{
    step_error, track_advance_ramped, track_dependencies, track_partial, track_warning, WheelRail, TRACK_CAPABILITIES, WHEELRAIL,
};
use crate::fmus::wheelrail::{ENUM_TYPES, UNITS, VARIABLES, VEHICLE_MODEL, VEHICLE_UNITS, VEHICLE_VARIABLES};
use crate::io::{Inputs, Outputs, MAX_DISPLACEMENT, MAX_VELOCITY};
use crate::params::vehicle::VehicleParameters;
use crate::params::{default_support_count, Parameters, VehicleModel, DEFAULT_OFFSETS};
use crate::simulation::{Simulation, SimulationState};

/// What `coupling.extrapolateInputs` does (the layer's parameter's description).
const EXTRAPOLATION: &str = "Extrapolate the bogie inputs through each communication step (vehicle.model = 1 none; co-simulation \
     with Vehicle.fmu): inside the step the bogie point above wheel i starts from wheel[i].bogieDisplacement and \
     wheel[i].bogieVelocity as set and moves as the bogie frames of vehicle.bogieMass, vehicle.bogiePitchInertia and \
     vehicle.wheelbase would under the wheels' own suspension forces (their accelerance, integrated with every internal \
     step), instead of being held; the outputs stay those at the inputs as set. false: held (FMI's default)";

/// The accelerance of the half coach's bogie points (SPEC §7.3) [1/kg]: `a[i][j]` is the
/// downward acceleration [m/s²] of the bogie point above wheel i per newton [N] pushed down at
/// wheel j's: each bogie frame (wheels 1, 2 and 3, 4) free, of mass m and pitch inertia I, its
/// wheels at ±b/2 (b the wheelbase), so 1/m + (b/2)²/I on the diagonal and 1/m − (b/2)²/I
/// between a bogie's two wheels. The secondary suspension is left out: over a communication
/// step (ms) it moves the bogie frames far less than the primary forces do.
pub fn bogie_accelerance(car: &VehicleParameters) -> [[f64; crate::vehicle::WHEELS]; crate::vehicle::WHEELS] {
    let half = 0.5 * car.wheelbase;
    let (same, other) =
        (1.0 / car.bogie_mass + half * half / car.bogie_pitch_inertia, 1.0 / car.bogie_mass - half * half / car.bogie_pitch_inertia);
    std::array::from_fn(|i| {
        std::array::from_fn(|j| {
            if i == j {
                same
            } else if i / 2 == j / 2 {
                other
            } else {
                0.0
            }
        })
    })
}

/// One communication step of `step` [s] with the bogie points extrapolated through it: every
/// internal step Δt (the step split as [`Simulation::substeps`] splits it) first moves the
/// bogie points by their accelerance A ([`bogie_accelerance`]) under the wheels' suspension
/// forces P at the step's start, v_b += A (Q − P) Δt, z_b += v_b Δt (symplectic Euler, the new
/// motion then held over the internal step, as Newmark takes its loads at a step's end), from
/// the inputs as set at the communication point, kept inside the inputs' ranges. A refused
/// first internal step changes nothing; a later one cannot be refused for its inputs, and any
/// other failure (a run gone non-finite) leaves it broken.
pub fn extrapolated_advance(simulation: &mut Simulation, step: f64, inputs: &Inputs) -> Result<(), StepError> {
    let (steps, h) = simulation.substeps(step).map_err(step_error)?;
    let accelerance = bogie_accelerance(&simulation.parameters().vehicle.car);
    let mut current = *inputs;
    for k in 0..steps {
        let forces: [f64; crate::vehicle::WHEELS] = std::array::from_fn(|i| simulation.suspension_force_with(i, &current));
        for (i, row) in accelerance.iter().enumerate() {
            let acceleration: f64 = row.iter().zip(&forces).enumerate().map(|(j, (a, p))| a * (current.wheels[j].static_load - p)).sum();
            // Kept inside the inputs' ranges: a step the host's inputs allow is never refused
            // for its extrapolation (a diverging coupled run still shows, in its forces).
            let wheel = &mut current.wheels[i];
            wheel.bogie_velocity = (wheel.bogie_velocity + acceleration * h).clamp(-MAX_VELOCITY, MAX_VELOCITY);
            wheel.bogie_displacement = (wheel.bogie_displacement + wheel.bogie_velocity * h).clamp(-MAX_DISPLACEMENT, MAX_DISPLACEMENT);
        }
        match simulation.advance(h, &current) {
            Ok(()) => {}
            Err(e) if k == 0 => return Err(step_error(e)),
            Err(e) => return Err(StepError::Broken(format!("with the bogie points extrapolated through the step: {e}"))),
        }
    }
    Ok(())
}

/// N wheels on one rail as an FMU.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct WheelRailN {
    /// Number of wheels N (2 … 8).
    pub wheels: usize,
}

/// `WheelRail4.fmu`: the four-wheel coach side of SPEC §7.1.
pub static WHEELRAIL4: Fmu<WheelRailN> = Fmu::new(WheelRailN { wheels: 4 });
/// The other wheel counts, built on request (`fmu-build --wheels N`).
pub static WHEELRAIL2: Fmu<WheelRailN> = Fmu::new(WheelRailN { wheels: 2 });
pub static WHEELRAIL3: Fmu<WheelRailN> = Fmu::new(WheelRailN { wheels: 3 });
pub static WHEELRAIL5: Fmu<WheelRailN> = Fmu::new(WheelRailN { wheels: 5 });
pub static WHEELRAIL6: Fmu<WheelRailN> = Fmu::new(WheelRailN { wheels: 6 });
pub static WHEELRAIL7: Fmu<WheelRailN> = Fmu::new(WheelRailN { wheels: 7 });
pub static WHEELRAIL8: Fmu<WheelRailN> = Fmu::new(WheelRailN { wheels: 8 });

/// A shared row of `WheelRail.fmu`'s table, for this FMU (the same access functions: both
/// models run the same parameter, input and output structs).
fn shared(row: &Row<WheelRail>) -> Row<WheelRailN> {
    let access = match row.access {
        Access::Parameter { get, set } => Access::Parameter { get, set },
        Access::Input { get, set } => Access::Input { get, set },
        Access::Output { get } => Access::Output { get },
    };
    with_access(row.info(), access)
}

impl WheelRailN {
    /// This FMU's rows typed as the single-wheel table's (both models run the same parameter,
    /// input and output structs): the CLI's table for `--wheels N`, so that it reads and
    /// writes the same names as the FMU.
    pub fn single_wheel_typed_rows(&self) -> Vec<crate::fmus::wheelrail::Variable> {
        self.variables()
            .rows()
            .iter()
            .map(|row| {
                let access = match row.access {
                    Access::Parameter { get, set } => Access::Parameter { get, set },
                    Access::Input { get, set } => Access::Input { get, set },
                    Access::Output { get } => Access::Output { get },
                };
                with_access(row.info(), access)
            })
            .collect()
    }

    /// The per-wheel rows of wheel `w` (0-based).
    fn wheel_rows(&self, w: usize) -> Vec<Row<WheelRailN>> {
        let n = w + 1;
        let name = |member: &str| indexed_name("wheel", w, member);
        let mut rows = Vec::new();
        // Parameters.
        let offset = DEFAULT_OFFSETS[w];
        rows.push(with_access(
            Variable {
                start: Some(Value::Real(offset)),
                min: Some(0.0),
                ..real_row(
                    name("offset"),
                    indexed_value_reference(w, 50),
                    w,
                    Causality::Parameter,
                    "m",
                    format!("Distance of wheel {n} behind wheel 1 along the direction of travel [m] (wheel 1: 0; increasing)"),
                )
            },
            Access::Parameter {
                get: |p: &Parameters, w| Value::Real(p.wheels.sites[w].offset),
                set: |p: &mut Parameters, w, v| {
                    p.wheels.sites[w].offset = v.as_f64();
                    // The offsets' rows make the set an N-wheel one.
                    p.wheels.count = p.wheels.count.max(w as i32 + 1);
                },
            },
        ));
        let depth = if w == 0 { Parameters::default().flat.depth } else { 0.0 };
        rows.push(with_access(
            Variable {
                start: Some(Value::Real(depth)),
                min: Some(0.0),
                ..real_row(
                    name("flat.depth"),
                    indexed_value_reference(w, 19),
                    w,
                    Causality::Parameter,
                    "m",
                    format!("Rounded flat depth d of wheel {n} [m] (0 = a round wheel); its flat reaches its contact at its own rolled distance flat.startDistance"),
                )
            },
            Access::Parameter {
                get: |p: &Parameters, w| Value::Real(p.wheel_values(w).flat.depth),
                set: |p: &mut Parameters, w, v| p.wheels.sites[w].flat_depth = Some(v.as_f64()),
            },
        ));
        // Inputs.
        type InputGet = fn(&Inputs, usize) -> f64;
        type InputSet = fn(&mut Inputs, usize, f64);
        /// Member, value-reference offset, unit, start, min, max, description, get, set.
        type InputTemplate = (&'static str, u32, &'static str, f64, f64, f64, String, InputGet, InputSet);
        let inputs: [InputTemplate; 4] = [
            (
                "staticLoad",
                101,
                "N",
                61128.6,
                0.0,
                1.0e7,
                format!("Static load Q of wheel {n} on the rail, wheel weight included [N]"),
                |i, w| i.wheels[w].static_load,
                |i, w, v| i.wheels[w].static_load = v,
            ),
            (
                "bogieDisplacement",
                102,
                "m",
                0.0,
                -1.0,
                1.0,
                format!("Vertical displacement z_b of the bogie point above wheel {n}, downward positive [m]"),
                |i, w| i.wheels[w].bogie_displacement,
                |i, w, v| i.wheels[w].bogie_displacement = v,
            ),
            (
                "bogieVelocity",
                103,
                "m/s",
                0.0,
                -100.0,
                100.0,
                format!("Vertical velocity of the bogie point above wheel {n}, downward positive [m/s]"),
                |i, w| i.wheels[w].bogie_velocity,
                |i, w, v| i.wheels[w].bogie_velocity = v,
            ),
            (
                "railIrregularity",
                104,
                "m",
                0.0,
                -1.0,
                1.0,
                format!("External irregularity r at wheel {n}'s contact, positive = dip [m]"),
                |i, w| i.wheels[w].rail_irregularity,
                |i, w, v| i.wheels[w].rail_irregularity = v,
            ),
        ];
        for (member, k, unit, start, min, max, description, get, set) in inputs {
            let row = real_row(name(member), indexed_value_reference(w, k), w, Causality::Input, unit, description);
            rows.push(with_access(
                Variable { start: Some(Value::Real(start)), min: Some(min), max: Some(max), ..row },
                Access::Input { get, set },
            ));
        }
        // Outputs.
        type OutputGet = fn(&Outputs, usize) -> Value;
        let outputs: [(&str, u32, &str, String, OutputGet); 7] = [
            ("contactForce", 200, "N", format!("Vertical contact force F_c of wheel {n}, compression positive [N]"), |o, w| {
                Value::Real(o.wheels[w].contact_force)
            }),
            (
                "wheelDisplacement",
                201,
                "m",
                format!("Displacement z_w of wheel {n}, downward positive from the unloaded touching position [m]"),
                |o, w| Value::Real(o.wheels[w].wheel_displacement),
            ),
            ("railDisplacement", 202, "m", format!("Rail displacement under wheel {n}, downward positive [m]"), |o, w| {
                Value::Real(o.wheels[w].rail_displacement)
            }),
            ("contactDeflection", 203, "m", format!("Hertz deflection delta of wheel {n}, negative while separated [m]"), |o, w| {
                Value::Real(o.wheels[w].contact_deflection)
            }),
            ("wheelVelocity", 204, "m/s", format!("Vertical velocity of wheel {n}, downward positive [m/s]"), |o, w| {
                Value::Real(o.wheels[w].wheel_velocity)
            }),
            (
                "suspensionForce",
                205,
                "N",
                format!("Force P of static load and primary suspension on wheel {n}, downward positive [N]"),
                |o, w| Value::Real(o.wheels[w].suspension_force),
            ),
            (
                "irregularity",
                208,
                "m",
                format!("Irregularity seen at wheel {n}'s contact now: its flat plus its railIrregularity [m]"),
                |o, w| Value::Real(o.wheels[w].irregularity),
            ),
        ];
        for (member, k, unit, description, get) in outputs {
            rows.push(with_access(
                real_row(name(member), indexed_value_reference(w, k), w, Causality::Output, unit, description),
                Access::Output { get },
            ));
        }
        rows.push(Variable {
            name: name("contactLost"),
            value_reference: indexed_value_reference(w, 210),
            index: w,
            ty: VarType::Boolean,
            causality: Causality::Output,
            variability: Variability::Discrete,
            unit: None,
            start: None,
            min: None,
            max: None,
            description: leak(format!("True while wheel {n} is in the air (contact force zero)")),
            access: Access::Output { get: |o: &Outputs, w| Value::Boolean(o.wheels[w].contact_lost) },
        });
        rows
    }
}

impl FmuModel for WheelRailN {
    type Parameters = Parameters;
    type Inputs = Inputs;
    type Outputs = Outputs;
    type Simulation = Simulation;
    type State = SimulationState;
    /// Whether each wheel is in the air (bit i: wheel i + 1).
    type Watched = u8;

    fn identity(&self) -> Identity {
        let n = self.wheels;
        Identity {
            model_identifier: leak(format!("WheelRail{n}")),
            model_name: leak(format!("WheelRail{n}")),
            description: leak(format!(
                "{n} wheels on one rail: each on its primary suspension with its own Hertz contact and flat, coupled through \
                 the UIC 54 rail on discrete pad-block-ballast supports, the contacts solved together every Newmark step"
            )),
            table_source: "src/fmus/wheelrail4.rs",
            documentation: leak(format!(
                "the vertical wheel&ndash;rail contact forces of {n} wheels on one rail (wheel 1 leads; the others follow at \
                 their offsets). Displacements are positive downward, units are SI."
            )),
            log_events: "State-machine transitions, loss and recovery of each wheel's contact",
            default_experiment: DefaultExperiment { start_time: 0.0, stop_time: 0.02, step_size: 1e-4 },
            capabilities: TRACK_CAPABILITIES,
        }
    }

    fn variables(&self) -> Variables<Self> {
        let supports = default_support_count(DEFAULT_OFFSETS[self.wheels - 1], Parameters::default().track.support_spacing);
        let mut rows: Vec<Row<WheelRailN>> = Vec::new();
        for row in VARIABLES.iter() {
            if row.name == "flat.depth" {
                continue;
            }
            let mut row = shared(row);
            if row.name == "track.supportCount" {
                // A track proper long enough for the whole train of wheels.
                row.start = Some(Value::Integer(supports));
            }
            if row.causality == Causality::Output && row.name != "distance" && row.name != "groundForce" {
                continue;
            }
            if row.causality == Causality::Input && row.name != "speed" {
                continue;
            }
            rows.push(row);
        }
        for w in 0..self.wheels {
            rows.extend(self.wheel_rows(w));
        }
        if self.wheels == crate::vehicle::WHEELS {
            // The car (SPEC §7.3) runs on four wheels: vehicle.*, carBody.*, bogie[j].*.
            rows.extend(VEHICLE_VARIABLES.iter().map(shared));
            let units: Vec<_> = UNITS.iter().chain(VEHICLE_UNITS).copied().collect();
            let enum_types: Vec<_> = ENUM_TYPES.iter().copied().chain([&VEHICLE_MODEL]).collect();
            // Built once per process (see crate::fmi::fmu::Fmu), like the generated names.
            return Variables::new(rows, Box::leak(units.into_boxed_slice()), Box::leak(enum_types.into_boxed_slice()));
        }
        Variables::new(rows, UNITS, ENUM_TYPES)
    }

    fn validate_parameters(&self, parameters: &Parameters) -> Result<(), String> {
        if parameters.wheel_count() != self.wheels {
            return Err(format!("this FMU has {} wheels; the parameter set has {}", self.wheels, parameters.wheel_count()));
        }
        parameters.validate().map_err(|e| e.to_string())
    }

    fn validate_inputs(&self, inputs: &Inputs) -> Result<(), String> {
        inputs.validate(self.wheels).map_err(|e| e.to_string())
    }

    fn build(&self, parameters: &Parameters, inputs: &Inputs) -> Result<Simulation, String> {
        WheelRail.build(parameters, inputs)
    }

    fn rebuild(&self, parameters: &Parameters, state: &SimulationState) -> Result<Simulation, String> {
        WheelRail.rebuild(parameters, state)
    }

    fn parameters_of<'s>(&self, simulation: &'s Simulation) -> &'s Parameters {
        simulation.parameters()
    }

    fn advance(&self, simulation: &mut Simulation, step: f64, inputs: &Inputs) -> Result<(), StepError> {
        WheelRail.advance(simulation, step, inputs)
    }

    fn advance_ramped(&self, simulation: &mut Simulation, step: f64, start: &Inputs, end: &Inputs) -> Result<(), StepError> {
        track_advance_ramped(simulation, step, start, end)
    }

    /// Four wheels only: the bogie frames of `vehicle.*` are the half coach's.
    fn input_extrapolation(&self) -> Option<&'static str> {
        (self.wheels == crate::vehicle::WHEELS).then_some(EXTRAPOLATION)
    }

    /// The bogie inputs extrapolated ([`extrapolated_advance`]); with the car inside
    /// (`vehicle.model` = 2) the bogie inputs are not used and the step is [`FmuModel::advance`].
    fn advance_extrapolated(&self, simulation: &mut Simulation, step: f64, inputs: &Inputs) -> Result<(), StepError> {
        if simulation.parameters().vehicle.model != VehicleModel::None {
            return self.advance(simulation, step, inputs);
        }
        self.validate_inputs(inputs).map_err(StepError::Refused)?;
        extrapolated_advance(simulation, step, inputs)
    }

    fn dependencies(&self, output: &VariableInfo) -> Vec<Dependency> {
        let names = |j: usize, k: u32| {
            let member = match k % 1000 {
                101 => "staticLoad",
                102 => "bogieDisplacement",
                _ => "bogieVelocity",
            };
            indexed_name("wheel", j, member)
        };
        track_dependencies(output, self.wheels, names)
    }

    fn partial_derivative(&self, simulation: &Simulation, inputs: &Inputs, output: &VariableInfo, input: &VariableInfo) -> f64 {
        track_partial(simulation, inputs, output, input)
    }

    fn warning(&self, simulation: &Simulation, inputs: &Inputs) -> Option<String> {
        track_warning(simulation, inputs)
    }

    fn time(&self, simulation: &Simulation) -> f64 {
        simulation.time()
    }

    fn outputs(&self, simulation: &Simulation, inputs: &Inputs, out: &mut Outputs) {
        // (This FMU reports no block displacement or ballast force.)
        simulation.write_contact_outputs_with(inputs, out);
    }

    fn watched(&self, simulation: &Simulation) -> u8 {
        simulation.contacts_lost()
    }

    fn event(&self, before: u8, now: u8, time: f64) -> Option<String> {
        let changes: Vec<String> = (0..self.wheels)
            .filter(|i| (before ^ now) & (1 << i) != 0)
            .map(
                |i| if now & (1 << i) != 0 { format!("wheel {} lost contact", i + 1) } else { format!("wheel {} regained contact", i + 1) },
            )
            .collect();
        (!changes.is_empty()).then(|| format!("{} at t = {time} s", changes.join(", ")))
    }

    fn save(&self, simulation: &Simulation) -> SimulationState {
        simulation.save_state()
    }

    fn restore(&self, simulation: &mut Simulation, state: &SimulationState) -> Result<(), String> {
        WHEELRAIL.model().restore(simulation, state)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_start_values_are_the_library_coach() {
        for fmu in [&WHEELRAIL2, &WHEELRAIL4, &WHEELRAIL8] {
            let n = fmu.model().wheels;
            assert_eq!(fmu.variables().start_parameters(), Parameters::with_wheels(n), "{n} wheels");
            assert_eq!(fmu.variables().start_inputs(), Inputs::default());
        }
    }

    #[test]
    fn the_bogie_accelerance_is_the_free_bogie_frames() {
        let car = VehicleParameters::default();
        let a = bogie_accelerance(&car);
        let (m, i, half) = (car.bogie_mass, car.bogie_pitch_inertia, car.wheelbase / 2.0);
        assert_eq!((m, i, half), (1400.0, 1400.0, 1.25));
        assert!((a[0][0] - (1.0 / m + half * half / i)).abs() < 1e-18 && (a[0][1] - (1.0 / m - half * half / i)).abs() < 1e-18);
        // Symmetric, two blocks of one bogie each: a force on bogie 1 does not move bogie 2.
        for (r, row) in a.iter().enumerate() {
            for (c, &value) in row.iter().enumerate() {
                assert_eq!(value, a[c][r]);
                assert_eq!(value == 0.0, r / 2 != c / 2, "a[{r}][{c}] = {value}");
            }
        }
        // A force pushed down at wheel 1 alone accelerates its point down, pitches the other up.
        assert!(a[0][0] > 0.0 && a[1][0] < 0.0);
    }

    /// The layer's parameter: on the four-wheel FMU only, last, Boolean, off by default; set
    /// before initialization only; at rest nothing moves with it.
    #[test]
    fn the_track_extrapolates_its_bogie_inputs_on_request() {
        use crate::fmi::fmu::{AnyFmu, EXTRAPOLATE_INPUTS, EXTRAPOLATE_INPUTS_VALUE_REFERENCE as VR};
        use crate::fmi::instance::Instance;
        use crate::fmi::raw::fmi2Status::{fmi2Error, fmi2OK};
        let rows = AnyFmu::variables(&WHEELRAIL4);
        let last = rows.last().unwrap();
        assert_eq!(
            (last.name, last.value_reference, last.ty, last.start),
            (EXTRAPOLATE_INPUTS, VR, VarType::Boolean, Some(Value::Boolean(false)))
        );
        assert!(AnyFmu::variables(&WHEELRAIL2).iter().all(|v| v.name != EXTRAPOLATE_INPUTS));
        assert!(WHEELRAIL4.model_description_xml().contains("name=\"coupling.extrapolateInputs\" valueReference=\"90\""));

        let mut instance = Instance::new(&WHEELRAIL4, "extrapolated", None, false);
        assert_eq!(instance.set_real(&[VR], &[1.0]), fmi2Error, "a Boolean");
        assert_eq!(instance.setup_experiment(None, 0.0, None), fmi2OK);
        assert_eq!(instance.enter_initialization_mode(), fmi2OK);
        let mut flag = [7];
        assert_eq!(instance.get_boolean(&[VR], &mut flag), fmi2OK);
        assert_eq!(flag, [0]);
        assert_eq!(instance.set_boolean(&[VR], &[1]), fmi2OK);
        assert!(instance.extrapolates_inputs());
        // Standing, round wheels, a perfect track.
        let table = WHEELRAIL4.variables();
        let vr = |name: &str| table.by_name(name).unwrap().value_reference;
        assert_eq!(instance.set_real(&[vr("speed"), vr("wheel[1].flat.depth")], &[0.0, 0.0]), fmi2OK);
        assert_eq!(instance.exit_initialization_mode(), fmi2OK);
        assert_eq!(instance.set_boolean(&[VR], &[0]), fmi2Error, "fixed after initialization");
        let forces: Vec<u32> = (1..=4)
            .map(|i| WHEELRAIL4.variables().by_name(indexed_name("wheel", i - 1, "contactForce")).unwrap().value_reference)
            .collect();
        let mut before = [0.0; 4];
        assert_eq!(instance.get_real(&forces, &mut before), fmi2OK);
        for k in 0..200 {
            assert_eq!(instance.do_step(k as f64 * 1e-3, 1e-3), fmi2OK);
        }
        let mut after = [0.0; 4];
        assert_eq!(instance.get_real(&forces, &mut after), fmi2OK);
        for (b, a) in before.iter().zip(after) {
            assert!((a - 61_128.6).abs() < 1e-6 * 61_128.6 && (a - b).abs() < 1e-9 * 61_128.6, "{b} -> {a}");
        }
        let mut flag = [0];
        assert_eq!(instance.get_boolean(&[VR], &mut flag), fmi2OK);
        assert_eq!(flag, [1]);
        assert_eq!(instance.reset(), fmi2OK);
        assert!(!instance.extrapolates_inputs());
    }

    /// A bogie point set moving down at 10 mm/s from static equilibrium: held, it pushes the wheel
    /// through its damper at that velocity all step long; extrapolated, the suspension force its
    /// motion raises pushes the bogie frame back up and it slows within the step (c_r over the
    /// frames' accelerance: a time constant of about 3 ms), so the wheel is pushed down less.
    #[test]
    fn an_extrapolated_step_moves_the_bogie_points() {
        let parameters = Parameters::with_wheels(4);
        let mut inputs = Inputs::default();
        let mut held = WheelRail.build(&parameters, &inputs).unwrap();
        let mut extrapolated = WheelRail.build(&parameters, &inputs).unwrap();
        inputs.wheels[0].bogie_velocity = 0.01;
        WHEELRAIL4.model().advance(&mut held, 1e-3, &inputs).unwrap();
        WHEELRAIL4.model().advance_extrapolated(&mut extrapolated, 1e-3, &inputs).unwrap();
        let (p_held, p_extrapolated) = (held.suspension_force_with(0, &inputs), extrapolated.suspension_force_with(0, &inputs));
        assert!(p_held != p_extrapolated, "{p_held} {p_extrapolated}");
        let down = |run: &Simulation| run.save_state().wheels[0].wheel.displacement;
        assert!(0.0 < down(&extrapolated) && down(&extrapolated) < down(&held), "{} {}", down(&extrapolated), down(&held));
    }

    #[test]
    fn per_wheel_value_references_follow_the_template() {
        let v = WHEELRAIL4.variables();
        assert_eq!(v.by_name("wheel[2].contactForce").unwrap().value_reference, 2200);
        assert_eq!(v.by_name("wheel[4].staticLoad").unwrap().value_reference, 4101);
        assert_eq!(v.by_name("wheel[1].offset").unwrap().value_reference, 1050);
        assert_eq!(v.by_name("speed").unwrap().value_reference, 100);
        assert!(v.by_name("flat.depth").is_none() && v.by_name("contactForce").is_none());
    }
}
