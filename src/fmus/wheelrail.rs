//! `WheelRail.fmu`: the single-wheel model ([`crate::simulation::Simulation`]) behind the FMI
//! layer: the FMU's identity, its variables table ([`VARIABLES`], also the CLI's), and the
//! physics' calls and errors in the layer's terms.
//!
//! The table gives name, value reference, type, causality, variability, unit, start, range,
//! description and access functions of every variable, in the one table design of the FMI
//! layer ([`crate::fmi::table`]). The FMI layer generates `modelDescription.xml` from it and
//! answers get/set through it; the CLI uses it for `--set NAME=VALUE`, the CSV header and
//! `wheelrail variables`. Value references are written here by hand and never derived from
//! order, so reordering rows changes nothing a host sees.
//!
//! Every access function takes the row's index (the wheel, 0-based) as its second argument;
//! this single-wheel table has index 0 in every row and the functions do not read it.

use crate::error::ModelError;
use crate::fmi::adapter::{Capabilities, DefaultExperiment, Dependency, DependencyKind, FmuModel, Identity, StepError};
use crate::fmi::fmu::Fmu;
pub use crate::fmi::table::{Causality, EnumItem, EnumType, Unit, Value, VarType, Variability};
use crate::fmi::table::{VariableInfo, Variables};
use crate::io::{Inputs, Outputs};
use crate::irregularity::Spectrum;
use crate::params::Parameters;
use crate::params::{BeamTheory, FlatInput, FlatShape, TrackModel, TrackSupport, VehicleModel};
use crate::simulation::{Simulation, SimulationState};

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
    table_source: "src/fmus/wheelrail.rs",
    documentation: "the vertical wheel&ndash;rail contact force under a wheel flat. Displacements are positive downward, \
                    units are SI.",
    log_events: "State-machine transitions, loss and recovery of wheel-rail contact",
    // SPEC: one pass of the paper case.
    default_experiment: DefaultExperiment { start_time: 0.0, stop_time: 0.02, step_size: 1e-4 },
    capabilities: TRACK_CAPABILITIES,
};

/// What the track FMUs offer beyond held inputs: every input ramps through a step with its
/// derivative ([`Simulation::advance_ramped`]); no output derivatives (the rail's and the
/// blocks' rates are not at hand in every integrator).
pub const TRACK_CAPABILITIES: Capabilities = Capabilities { interpolates_inputs: true, output_derivatives: false };

/// The `k` (value reference modulo 1000, the single-wheel number) of a suspension force output.
const SUSPENSION_FORCE: u32 = 205;
/// The `k` of the inputs a suspension force depends on: static load, bogie displacement and
/// velocity.
const STATIC_LOAD: u32 = 101;
const BOGIE_DISPLACEMENT: u32 = 102;
const BOGIE_VELOCITY: u32 = 103;

/// The direct dependencies of a track FMU's output (SPEC §10): wheel i's suspension force
/// P_i = Q_i − k_r (z_w − z_b − z̄) − c_r (ż_w − ż_b) on its bogie point's displacement and
/// velocity (factors k_r, c_r: fixed) and on every wheel's static load (through the
/// suspension reference z̄_i; dependent, for the Hertz compression of its own). `name(j, k)`
/// is the name of wheel j's input of number k. Every other output changes only in a step.
pub(crate) fn track_dependencies(output: &VariableInfo, wheels: usize, name: impl Fn(usize, u32) -> &'static str) -> Vec<Dependency> {
    if output.value_reference % 1000 != SUSPENSION_FORCE {
        return Vec::new();
    }
    let i = output.index;
    let mut dependencies = vec![
        Dependency { input: name(i, BOGIE_DISPLACEMENT), kind: DependencyKind::Fixed },
        Dependency { input: name(i, BOGIE_VELOCITY), kind: DependencyKind::Fixed },
    ];
    for j in 0..wheels {
        let kind = if j == i { DependencyKind::Dependent } else { DependencyKind::Fixed };
        dependencies.push(Dependency { input: name(j, STATIC_LOAD), kind });
    }
    dependencies
}

/// ∂output/∂input for a dependency of [`track_dependencies`], exact
/// ([`Simulation::suspension_force_partials`]).
pub(crate) fn track_partial(simulation: &Simulation, inputs: &Inputs, output: &VariableInfo, input: &VariableInfo) -> f64 {
    let partials = simulation.suspension_force_partials(output.index, input.index, inputs);
    match input.value_reference % 1000 {
        BOGIE_DISPLACEMENT => partials.bogie_displacement,
        BOGIE_VELOCITY => partials.bogie_velocity,
        STATIC_LOAD => partials.static_load,
        _ => 0.0,
    }
}

/// The track FMUs' warning (SPEC §10): a wheel flat spanning fewer than
/// [`crate::flat::MIN_STEPS_ACROSS_FLAT`] internal steps at the current speed, with the step
/// that would fit.
pub(crate) fn track_warning(simulation: &Simulation, inputs: &Inputs) -> Option<String> {
    let p = simulation.parameters();
    crate::flat::check_time_step(p, inputs.speed, p.solver.time_step).map(|shortfall| shortfall.to_string())
}

/// [`FmuModel::advance_ramped`] of the track FMUs, with the physics' errors in the layer's terms.
pub(crate) fn track_advance_ramped(simulation: &mut Simulation, step: f64, start: &Inputs, end: &Inputs) -> Result<(), StepError> {
    simulation.advance_ramped(step, start, end).map_err(step_error)
}

/// The layer's reading of a failed step of the physics.
pub(crate) fn step_error(e: ModelError) -> StepError {
    match e {
        // The step ran and overflowed: nothing to continue from.
        ModelError::NonFinite { .. } => StepError::Broken(e.to_string()),
        // Refused before anything changed.
        _ => StepError::Refused(e.to_string()),
    }
}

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
        simulation.advance(step, inputs).map_err(step_error)
    }

    fn advance_ramped(&self, simulation: &mut Simulation, step: f64, start: &Inputs, end: &Inputs) -> Result<(), StepError> {
        track_advance_ramped(simulation, step, start, end)
    }

    fn dependencies(&self, output: &VariableInfo) -> Vec<Dependency> {
        let names = |_: usize, k: u32| match k {
            STATIC_LOAD => "staticLoad",
            BOGIE_DISPLACEMENT => "bogieDisplacement",
            _ => "bogieVelocity",
        };
        track_dependencies(output, 1, names)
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
        simulation.write_outputs(out);
        simulation.write_suspension_forces(inputs, out);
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

// --- the variables table ---------------------------------------------------------------

/// A row of this table.
pub type Variable = crate::fmi::table::Row<WheelRail>;
/// How a row of this table is read and written.
pub type Access = crate::fmi::table::Access<WheelRail>;

/// Every unit the table uses.
pub const UNITS: &[Unit] = &[
    Unit { name: "kg", kg: 1, m: 0, s: 0, m_half: false },
    Unit { name: "m", kg: 0, m: 1, s: 0, m_half: false },
    Unit { name: "s", kg: 0, m: 0, s: 1, m_half: false },
    Unit { name: "m/s", kg: 0, m: 1, s: -1, m_half: false },
    Unit { name: "N", kg: 1, m: 1, s: -2, m_half: false },
    Unit { name: "N/m", kg: 1, m: 0, s: -2, m_half: false },
    Unit { name: "N.s/m", kg: 1, m: 0, s: -1, m_half: false },
    Unit { name: "kg/m", kg: 1, m: -1, s: 0, m_half: false },
    Unit { name: "kg/m3", kg: 1, m: -3, s: 0, m_half: false },
    Unit { name: "Pa", kg: 1, m: -1, s: -2, m_half: false },
    Unit { name: "m4", kg: 0, m: 4, s: 0, m_half: false },
    Unit { name: "N.m2", kg: 1, m: 3, s: -2, m_half: false },
    // N/m^1.5 = kg·m^-0.5·s^-2: exponent of m is -1 + 1/2.
    Unit { name: "N/m1.5", kg: 1, m: -1, s: -2, m_half: true },
    Unit { name: "1", kg: 0, m: 0, s: 0, m_half: false },
];

pub static TRACK_SUPPORT: EnumType = EnumType {
    name: "TrackSupport",
    items: &[
        EnumItem { name: "discrete", value: 1, description: "a block (bi-block's block, monoblock's half sleeper) under each rail seat" },
        EnumItem { name: "slab", value: 2, description: "a slab: a beam under the rail on a bearing at each rail seat" },
    ],
};
pub static TRACK_MODEL: EnumType = EnumType {
    name: "TrackModel",
    items: &[
        EnumItem { name: "discrete", value: 1, description: "finite-element rail on discrete supports" },
        EnumItem { name: "continuous", value: 2, description: "infinite Euler beam on continuous layers (analytical)" },
    ],
};
pub static BEAM_THEORY: EnumType = EnumType {
    name: "BeamTheory",
    items: &[
        EnumItem { name: "euler", value: 1, description: "Euler-Bernoulli beam" },
        EnumItem { name: "timoshenko", value: 2, description: "Timoshenko beam (shear and rotary inertia)" },
    ],
};
pub static FLAT_SHAPE: EnumType = EnumType {
    name: "FlatShape",
    items: &[
        EnumItem { name: "rounded", value: 1, description: "rounded flat d/2 (1 - cos 2 pi u / l)" },
        EnumItem { name: "new", value: 2, description: "new flat: straight chord of length l" },
    ],
};
pub static FLAT_INPUT: EnumType = EnumType {
    name: "FlatInput",
    items: &[
        EnumItem { name: "profile", value: 1, description: "the flat's profile in the Hertz spring" },
        EnumItem { name: "trajectory", value: 2, description: "wheel-centre trajectory over the flat on a rigid rail" },
    ],
};
pub static IRREGULARITY_SPECTRUM: EnumType = EnumType {
    name: "IrregularitySpectrum",
    items: &[
        EnumItem { name: "none", value: 1, description: "no track irregularity (perfect rail)" },
        EnumItem { name: "germanLow", value: 2, description: "German low interference spectrum" },
        EnumItem { name: "germanHigh", value: 3, description: "German high interference spectrum" },
        EnumItem { name: "fra", value: 4, description: "US FRA spectrum of class irregularity.fraClass" },
    ],
};

pub static VEHICLE_MODEL: EnumType = EnumType {
    name: "VehicleModel",
    items: &[
        EnumItem { name: "none", value: 1, description: "no vehicle: the bogie-side inputs drive the primary suspensions" },
        EnumItem { name: "car", value: 2, description: "the half coach (car body, two bogie frames) on the four wheels" },
    ],
};

/// The units the vehicle rows ([`VEHICLE_VARIABLES`]) add to [`UNITS`]. `rad` is declared
/// dimensionless (the table's units carry kg, m and s exponents only).
pub const VEHICLE_UNITS: &[Unit] = &[
    Unit { name: "kg.m2", kg: 1, m: 2, s: 0, m_half: false },
    Unit { name: "m/s2", kg: 0, m: 1, s: -2, m_half: false },
    Unit { name: "rad", kg: 0, m: 0, s: 0, m_half: false },
];

/// Every enumeration type the table uses.
pub const ENUM_TYPES: &[&EnumType] = &[&TRACK_MODEL, &BEAM_THEORY, &FLAT_SHAPE, &FLAT_INPUT, &IRREGULARITY_SPECTRUM, &TRACK_SUPPORT];

/// A coerced Integer or Enumeration value (see [`crate::fmi::table::Variable::coerce`]).
fn integer(v: Value) -> i32 {
    match v {
        Value::Integer(i) => i,
        other => other.as_f64() as i32,
    }
}

macro_rules! real_parameter {
    ($name:literal, $vr:literal, $unit:literal, $default:expr, $min:expr, $max:expr, $desc:literal, $($field:ident).+) => {
        Variable {
            name: $name,
            value_reference: $vr,
            index: 0,
            ty: VarType::Real,
            causality: Causality::Parameter,
            variability: Variability::Fixed,
            unit: Some($unit),
            start: Some(Value::Real($default)),
            min: $min,
            max: $max,
            description: $desc,
            access: Access::Parameter { get: |p, _| Value::Real(p.$($field).+), set: |p, _, v| p.$($field).+ = v.as_f64() },
        }
    };
}

macro_rules! real_output {
    ($name:literal, $vr:literal, $unit:literal, $desc:literal, $field:ident) => {
        Variable {
            name: $name,
            value_reference: $vr,
            index: 0,
            ty: VarType::Real,
            causality: Causality::Output,
            variability: Variability::Continuous,
            unit: Some($unit),
            start: None,
            min: None,
            max: None,
            description: $desc,
            access: Access::Output { get: |o, _| Value::Real(o.$field) },
        }
    };
}

macro_rules! real_input {
    ($name:literal, $vr:literal, $unit:literal, $start:expr, $min:expr, $max:expr, $desc:literal, $field:ident) => {
        Variable {
            name: $name,
            value_reference: $vr,
            index: 0,
            ty: VarType::Real,
            causality: Causality::Input,
            variability: Variability::Continuous,
            unit: Some($unit),
            start: Some(Value::Real($start)),
            min: Some($min),
            max: Some($max),
            description: $desc,
            access: Access::Input { get: |i, _| i.$field, set: |i, _, v| i.$field = v },
        }
    };
}

macro_rules! integer_parameter {
    ($name:literal, $vr:literal, $default:literal, $min:literal, $max:literal, $desc:literal, $($field:ident).+) => {
        Variable {
            name: $name,
            value_reference: $vr,
            index: 0,
            ty: VarType::Integer,
            causality: Causality::Parameter,
            variability: Variability::Fixed,
            unit: None,
            start: Some(Value::Integer($default)),
            min: Some($min),
            max: Some($max),
            description: $desc,
            access: Access::Parameter { get: |p, _| Value::Integer(p.$($field).+), set: |p, _, v| p.$($field).+ = integer(v) },
        }
    };
}

macro_rules! enum_parameter {
    ($name:literal, $vr:literal, $ty:ident, $desc:literal, $($field:ident).+, $enum:ident { $($value:literal => $variant:ident),+ }) => {
        Variable {
            name: $name,
            value_reference: $vr,
            index: 0,
            ty: VarType::Enumeration(&$ty),
            causality: Causality::Parameter,
            variability: Variability::Fixed,
            unit: None,
            start: Some(Value::Integer(1)),
            min: None,
            max: None,
            description: $desc,
            access: Access::Parameter {
                get: |p, _| Value::Integer(p.$($field).+ as i32),
                set: |p, _, v| {
                    p.$($field).+ = match integer(v) {
                        $($value => $enum::$variant,)+
                        other => unreachable!("{} = {other}: the layer coerces to an item of {} first", $name, $ty.name),
                    }
                },
            },
        }
    };
}

const POS: Option<f64> = Some(0.0);

/// The table. Value references: parameters 1–99, inputs 100–199, outputs 200–299.
pub static VARIABLES: &[Variable] = &[
    // --- parameters -------------------------------------------------------------------
    real_parameter!("wheel.mass", 1, "kg", 311.0, POS, None, "Unsprung wheel mass m_w [kg]", wheel.mass),
    real_parameter!("wheel.radius", 2, "m", 0.39, POS, None,
        "Wheel rolling radius R_w [m]; sets the flat's recurrence 2 pi R_w. Changing it does not change contact.hertzConstant", wheel.radius),
    real_parameter!("suspension.stiffness", 3, "N/m", 2.21e6, POS, None, "Primary suspension stiffness k_r [N/m]", suspension.stiffness),
    real_parameter!("suspension.damping", 4, "N.s/m", 165.96e3, POS, None, "Primary suspension damping c_r [N.s/m]", suspension.damping),
    real_parameter!("rail.massPerLength", 5, "kg/m", 54.4, POS, None, "Rail mass per length m (UIC 54) [kg/m]", rail.mass_per_length),
    real_parameter!("rail.youngsModulus", 6, "Pa", 210e9, POS, None, "Rail Young's modulus E [Pa]", rail.youngs_modulus),
    real_parameter!("rail.poissonRatio", 7, "1", 0.3, Some(-1.0), Some(0.5), "Rail Poisson's ratio nu [1] (Timoshenko shear modulus G = E/(2(1+nu)))", rail.poisson_ratio),
    real_parameter!("rail.secondMomentOfArea", 8, "m4", 2.346e-5, POS, None, "Rail second moment of area, vertical bending, I [m4]", rail.second_moment_of_area),
    real_parameter!("pad.stiffness", 9, "N/m", 115.2e6, POS, None, "Rail pad stiffness k_p [N/m]", pad.stiffness),
    real_parameter!("pad.damping", 10, "N.s/m", 9e3, POS, None, "Rail pad damping c_p [N.s/m]", pad.damping),
    real_parameter!("block.mass", 11, "kg", 94.8, POS, None, "Concrete block mass m_b (one block of the bi-block sleeper) [kg]", block.mass),
    real_parameter!("ballast.stiffness", 12, "N/m", 17.58e6, POS, None, "Under-block layer stiffness k_b per rail seat [N/m] (slab track: the bearing under the slab)", ballast.stiffness),
    real_parameter!("ballast.damping", 13, "N.s/m", 8e3, POS, None, "Under-block layer damping c_b per rail seat [N.s/m] (slab track: the bearing under the slab)", ballast.damping),
    real_parameter!("ballast.mass", 39, "kg", 0.0, POS, None,
        "Ballast mass under each rail seat m_bl [kg], on the subgrade (0 = no such layer: the ballast layer stands on the ground)", ballast.mass),
    real_parameter!("ballast.shearStiffness", 40, "N/m", 0.0, POS, None,
        "Shear stiffness k_w between neighbouring ballast masses [N/m] (with ballast.mass > 0)", ballast.shear_stiffness),
    real_parameter!("ballast.shearDamping", 41, "N.s/m", 0.0, POS, None,
        "Shear damping c_w between neighbouring ballast masses [N.s/m] (with ballast.mass > 0)", ballast.shear_damping),
    real_parameter!("subgrade.stiffness", 42, "N/m", 0.0, POS, None,
        "Subgrade stiffness k_f under each ballast mass [N/m] (> 0 with ballast.mass > 0; unused without)", subgrade.stiffness),
    real_parameter!("subgrade.damping", 43, "N.s/m", 0.0, POS, None,
        "Subgrade damping c_f under each ballast mass [N.s/m] (with ballast.mass > 0)", subgrade.damping),
    enum_parameter!("track.support", 44, TRACK_SUPPORT, "What the rail pads sit on: 1 a block per rail seat, 2 a slab (a beam under the rail on a bearing per rail seat)",
        track.support, TrackSupport { 1 => Discrete, 2 => Slab }),
    real_parameter!("slab.massPerLength", 45, "kg/m", 1050.0, POS, None,
        "Slab mass per length under one rail m'_s [kg/m] (track.support = slab)", slab.mass_per_length),
    real_parameter!("slab.bendingStiffness", 46, "N.m2", 1.071e8, POS, None,
        "Slab bending stiffness under one rail E_s I_s [N.m2] (track.support = slab)", slab.bending_stiffness),
    real_parameter!("slab.length", 47, "m", 0.0, POS, None,
        "Length of one slab [m], a whole number of bays, free joints at bay boundaries (0 = continuous; moving contacts need 0)", slab.length),
    real_parameter!("track.supportSpacing", 14, "m", 0.6, Some(0.05), Some(5.0), "Support (sleeper) spacing a [m]", track.support_spacing),
    integer_parameter!("track.supportCount", 15, 16, 4.0, 2000.0,
        "Number of supports N of the track proper, where the wheel runs; track.absorbingBays more are added beyond each end, and the rail is (N + 2 absorbingBays) a long with half a bay beyond each end support [1]", track.support_count),
    integer_parameter!("track.elementsPerBay", 16, 4, 2.0, 64.0,
        "Rail beam elements per bay; even, so each support sits on a node [1]", track.elements_per_bay),
    integer_parameter!("track.absorbingBays", 32, 12, 0.0, 200.0,
        "Absorbing supports added beyond each end, with damping ramping up so waves leaving the track do not come back to the wheel; 0 = plain free ends [1]", track.absorbing_bays),
    real_parameter!("contact.hertzConstant", 17, "N/m1.5", 9.0e10, POS, Some(crate::params::MAX_HERTZ_CONSTANT),
        "Hertz constant k_H in F = k_H delta^1.5 [N/m1.5]; default from Hertz theory for R_w = 0.39 m on a 0.30 m rail head, not recomputed when wheel.radius changes", contact.hertz_constant),
    real_parameter!("contact.position", 18, "1", 0.5, Some(0.0), Some(1.0),
        "Contact point in the central bay as a fraction of the bay from its support: 0 above a support, 0.5 mid-span [1]", contact.position),
    real_parameter!("flat.depth", 19, "m", 0.2e-3, POS, None, "Rounded flat depth d [m] (0 = no flat; unused for the new flat, whose depth follows from its length)", flat.depth),
    real_parameter!("flat.length", 20, "m", 25e-3, POS, None, "Flat length l along the tread [m]", flat.length),
    real_parameter!("flat.startDistance", 21, "m", 0.1, POS, None, "Rolled distance s0 at which the flat's leading edge first reaches the contact [m]", flat.start_distance),
    real_parameter!("solver.timeStep", 22, "s", 1e-4, Some(1e-8), Some(1e-2), "Largest internal Newmark time step dt [s]", solver.time_step),
    real_parameter!("solver.newmarkGamma", 23, "1", 0.5, Some(0.5), Some(1.0), "Newmark gamma [1] (1/2: no numerical damping)", solver.newmark_gamma),
    real_parameter!("solver.newmarkBeta", 24, "1", 0.25, Some(0.25), Some(0.5), "Newmark beta [1] (1/4 with gamma 1/2: average acceleration)", solver.newmark_beta),
    real_parameter!("rail.density", 25, "kg/m3", 7850.0, POS, None, "Rail steel density [kg/m3] (Timoshenko shear area A = massPerLength / density)", rail.density),
    real_parameter!("rail.shearFactor", 26, "1", 0.4, POS, Some(1.0), "Timoshenko shear factor kappa [1]", rail.shear_factor),
    enum_parameter!("rail.beam", 27, BEAM_THEORY, "Rail beam theory: 1 Euler-Bernoulli, 2 Timoshenko",
        rail.beam, BeamTheory { 1 => Euler, 2 => Timoshenko }),
    enum_parameter!("track.model", 28, TRACK_MODEL, "Track model: 1 discrete FE, 2 continuous analytical",
        track.model, TrackModel { 1 => Discrete, 2 => Continuous }),
    Variable {
        name: "contact.moving",
        value_reference: 29,
        index: 0,
        ty: VarType::Boolean,
        causality: Causality::Parameter,
        variability: Variability::Fixed,
        unit: None,
        start: Some(Value::Boolean(false)),
        min: None,
        max: None,
        description: "Whether the contact point travels along the rail at the wheel's speed (endless track)",
        access: Access::Parameter { get: |p, _| Value::Boolean(p.contact.moving), set: |p, _, v| p.contact.moving = v.as_f64() != 0.0 },
    },
    enum_parameter!("flat.shape", 30, FLAT_SHAPE, "Flat shape: 1 rounded, 2 new (chord; flat.depth unused)",
        flat.shape, FlatShape { 1 => Rounded, 2 => New }),
    enum_parameter!("flat.input", 31, FLAT_INPUT, "How the flat enters the contact: 1 profile, 2 wheel-centre trajectory",
        flat.input, FlatInput { 1 => Profile, 2 => Trajectory }),
    enum_parameter!("irregularity.spectrum", 33, IRREGULARITY_SPECTRUM,
        "Spectrum of the random vertical track irregularity, one-sided in m2/(rad/m): 1 none, 2 German low interference, 3 German high interference, 4 US FRA class irregularity.fraClass",
        irregularity.spectrum, Spectrum { 1 => None, 2 => GermanLow, 3 => GermanHigh, 4 => Fra }),
    integer_parameter!("irregularity.fraClass", 34, 6, 1.0, 6.0,
        "US FRA track class of the irregularity spectrum, 1 (worst) to 6 (best) [1]; used when irregularity.spectrum = fra", irregularity.fra_class),
    Variable {
        name: "irregularity.seed",
        value_reference: 35,
        index: 0,
        ty: VarType::Integer,
        causality: Causality::Parameter,
        variability: Variability::Fixed,
        unit: None,
        start: Some(Value::Integer(1)),
        min: None,
        max: None,
        description: "Seed of the irregularity's random phases, any Integer [1]; the same seed gives the same rail bit for bit",
        access: Access::Parameter {
            get: |p, _| Value::Integer(p.irregularity.seed),
            set: |p, _, v| p.irregularity.seed = integer(v),
        },
    },
    real_parameter!("irregularity.minWavelength", 36, "m", 1.0, POS, None,
        "Shortest wavelength of the track irregularity lambda_min [m]; below irregularity.maxWavelength", irregularity.min_wavelength),
    real_parameter!("irregularity.maxWavelength", 37, "m", 120.0, POS, None,
        "Longest wavelength of the track irregularity lambda_max [m]", irregularity.max_wavelength),
    real_parameter!("irregularity.scale", 38, "1", 1.0, POS, None,
        "Factor on the track irregularity's amplitude [1] (variance times its square; 0 = none)", irregularity.scale),
    // --- inputs ----------------------------------------------------------------------
    real_input!("speed", 100, "m/s", 18.0, 0.0, 150.0, "Train speed v [m/s]", speed),
    real_input!("staticLoad", 101, "N", 61128.6, 0.0, 1.0e7, "Static wheel load Q on the rail, wheel weight included [N]", static_load),
    real_input!("bogieDisplacement", 102, "m", 0.0, -1.0, 1.0, "Bogie vertical displacement z_b, downward positive [m]", bogie_displacement),
    real_input!("bogieVelocity", 103, "m/s", 0.0, -100.0, 100.0, "Bogie vertical velocity, downward positive [m/s]", bogie_velocity),
    real_input!("railIrregularity", 104, "m", 0.0, -1.0, 1.0, "External irregularity r at the contact, positive = dip [m]", rail_irregularity),
    // --- outputs ---------------------------------------------------------------------
    real_output!("contactForce", 200, "N", "Vertical wheel-rail contact force F_c, compression positive [N]", contact_force),
    real_output!("wheelDisplacement", 201, "m", "Wheel displacement z_w, downward positive from the unloaded touching position [m]", wheel_displacement),
    real_output!("railDisplacement", 202, "m", "Rail displacement under the wheel, downward positive [m]", rail_displacement),
    real_output!("contactDeflection", 203, "m", "Hertz deflection delta, negative while separated [m]", contact_deflection),
    real_output!("wheelVelocity", 204, "m/s", "Wheel vertical velocity, downward positive [m/s]", wheel_velocity),
    real_output!("suspensionForce", 205, "N", "Force P of static load and primary suspension on the wheel, downward positive [N]", suspension_force),
    real_output!("blockDisplacement", 206, "m", "Displacement of the block nearest the contact, downward positive [m]", block_displacement),
    real_output!("ballastForce", 207, "N", "Force from the block nearest the contact into the ground, compression positive [N]", ballast_force),
    real_output!("irregularity", 208, "m", "Irregularity seen at the contact now, flat plus railIrregularity [m]", irregularity),
    real_output!("distance", 209, "m", "Rolled distance s [m]", distance),
    Variable {
        name: "contactLost",
        value_reference: 210,
        index: 0,
        ty: VarType::Boolean,
        causality: Causality::Output,
        variability: Variability::Discrete,
        unit: None,
        start: None,
        min: None,
        max: None,
        description: "True while the wheel is in the air (contact force zero)",
        access: Access::Output { get: |o, _| Value::Boolean(o.contact_lost) },
    },
    real_output!("groundForce", 211, "N", "Total force the track passes into the ground: every rail seat's lowest layer, compression positive [N]", ground_force),
];

macro_rules! vehicle_output {
    ($name:literal, $vr:literal, $unit:literal, $desc:literal, |$o:ident| $value:expr) => {
        Variable {
            name: $name,
            value_reference: $vr,
            index: 0,
            ty: VarType::Real,
            causality: Causality::Output,
            variability: Variability::Continuous,
            unit: Some($unit),
            start: None,
            min: None,
            max: None,
            description: $desc,
            access: Access::Output { get: |$o, _| Value::Real($value) },
        }
    };
}

/// The vehicle's rows (SPEC §7.3): `vehicle.model`, the half coach's `vehicle.*` parameters
/// and the `carBody.*` / `bogie[j].*` outputs. They belong to the four-wheel table
/// ([`crate::fmus::wheelrail4`]) and the CLI's `--set`, not to the single-wheel
/// `WheelRail.fmu` (a car needs four wheels). Value references: parameters 60–69, outputs
/// 220–233; `Vehicle.fmu` uses the same numbers for the same quantities.
pub static VEHICLE_VARIABLES: &[Variable] = &[
    enum_parameter!("vehicle.model", 60, VEHICLE_MODEL,
        "Vehicle above the wheels: 1 none (the wheel[i].bogie* and wheel[i].staticLoad inputs drive the suspensions), 2 car (the half coach of vehicle.* on the four wheels, integrated with the track; the static loads come from its statics and those inputs are ignored)",
        vehicle.model, VehicleModel { 1 => None, 2 => Car }),
    real_parameter!(
        "vehicle.carBodyMass",
        61,
        "kg",
        20_881.0,
        POS,
        None,
        "Car body mass m_c, the half on this rail [kg]",
        vehicle.car.car_body_mass
    ),
    real_parameter!(
        "vehicle.carBodyPitchInertia",
        62,
        "kg.m2",
        1.0e6,
        POS,
        None,
        "Car body pitch moment of inertia about its centre J_c, the half on this rail [kg.m2]",
        vehicle.car.car_body_pitch_inertia
    ),
    real_parameter!(
        "vehicle.bogieMass",
        63,
        "kg",
        1_400.0,
        POS,
        None,
        "Bogie frame mass m_b, each bogie, the half on this rail [kg]",
        vehicle.car.bogie_mass
    ),
    real_parameter!(
        "vehicle.bogiePitchInertia",
        64,
        "kg.m2",
        1_400.0,
        POS,
        None,
        "Bogie frame pitch moment of inertia about its centre J_b, each bogie, the half on this rail [kg.m2]",
        vehicle.car.bogie_pitch_inertia
    ),
    real_parameter!(
        "vehicle.secondaryStiffness",
        65,
        "N/m",
        0.41e6,
        POS,
        None,
        "Secondary suspension stiffness k_s between each bogie centre and the car body, the half on this rail [N/m]",
        vehicle.car.secondary_stiffness
    ),
    real_parameter!(
        "vehicle.secondaryDamping",
        66,
        "N.s/m",
        26.0e3,
        POS,
        None,
        "Secondary suspension damping c_s, each bogie, the half on this rail [N.s/m]",
        vehicle.car.secondary_damping
    ),
    real_parameter!(
        "vehicle.bogieSpacing",
        67,
        "m",
        19.0,
        POS,
        None,
        "Distance L between the bogie centres [m]; the wheels sit at offsets 0, b, L, L + b",
        vehicle.car.bogie_spacing
    ),
    real_parameter!(
        "vehicle.wheelbase",
        68,
        "m",
        2.5,
        POS,
        None,
        "Bogie wheelbase b, distance between a bogie's two wheels [m]; less than vehicle.bogieSpacing",
        vehicle.car.wheelbase
    ),
    real_parameter!(
        "vehicle.gravity",
        69,
        "m/s2",
        9.81,
        POS,
        None,
        "Gravitational acceleration g [m/s2]: the static wheel loads are g (m_w + m_b/2 + m_c/4) for the symmetric coach",
        vehicle.car.gravity
    ),
    vehicle_output!(
        "carBody.displacement",
        220,
        "m",
        "Car body centre displacement from static equilibrium, downward positive [m] (0 without a car)",
        |o| o.car_body.displacement
    ),
    vehicle_output!(
        "carBody.acceleration",
        221,
        "m/s2",
        "Car body centre vertical acceleration, downward positive [m/s2] (0 without a car)",
        |o| o.car_body.acceleration
    ),
    vehicle_output!(
        "carBody.pitch",
        222,
        "rad",
        "Car body pitch from static equilibrium, positive when the rear goes down [rad] (0 without a car)",
        |o| o.car_body.pitch
    ),
    vehicle_output!(
        "bogie[1].displacement",
        230,
        "m",
        "Bounce of bogie 1's frame centre (wheels 1 and 2) from static equilibrium, downward positive [m] (0 without a car)",
        |o| o.bogies[0].displacement
    ),
    vehicle_output!(
        "bogie[1].pitch",
        231,
        "rad",
        "Pitch of bogie 1's frame, positive when the rear goes down [rad] (0 without a car)",
        |o| o.bogies[0].pitch
    ),
    vehicle_output!(
        "bogie[2].displacement",
        232,
        "m",
        "Bounce of bogie 2's frame centre (wheels 3 and 4) from static equilibrium, downward positive [m] (0 without a car)",
        |o| o.bogies[1].displacement
    ),
    vehicle_output!(
        "bogie[2].pitch",
        233,
        "rad",
        "Pitch of bogie 2's frame, positive when the rear goes down [rad] (0 without a car)",
        |o| o.bogies[1].pitch
    ),
];

/// The row with this name: the single-wheel table's, else a vehicle row
/// ([`VEHICLE_VARIABLES`], for the CLI's `--set vehicle.model=2`).
pub fn by_name(name: &str) -> Option<&'static Variable> {
    VARIABLES.iter().chain(VEHICLE_VARIABLES).find(|v| v.name == name)
}

/// The row with this value reference.
pub fn by_value_reference(value_reference: u32) -> Option<&'static Variable> {
    VARIABLES.iter().find(|v| v.value_reference == value_reference)
}

/// The outputs, in table order (the CSV column order).
pub fn outputs() -> impl Iterator<Item = &'static Variable> {
    VARIABLES.iter().filter(|v| v.causality == Causality::Output)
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

    #[test]
    fn markdown_has_a_row_per_variable() {
        let md = crate::fmi::docs::markdown_of(VARIABLES);
        assert_eq!(md.lines().count(), VARIABLES.len() + 2);
        for v in VARIABLES {
            assert!(md.contains(&format!("| {} |", v.name)), "{} missing", v.name);
        }
    }
}
