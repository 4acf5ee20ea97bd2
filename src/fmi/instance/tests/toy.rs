//! The layer with a model of its own: a stand-in for the several-wheel FMUs, with a wheel
//! count chosen per FMU and per-wheel rows generated from templates (value reference
//! `1000·(w + 1) + k` written in each template). Each "wheel" is a mass on a spring pushed by
//! its own input force, integrated with a fixed internal step; the physics does not matter,
//! the plumbing does: that the index reaches the access functions, that two FMUs of one adapter
//! type get their own tables and GUIDs, that fmi2Instantiate's choice by GUID, FMU states and
//! their blobs keep the FMUs apart.

use serde::{Deserialize, Serialize};

use super::*;
use crate::fmi::adapter::{DefaultExperiment, Identity};
use crate::fmi::fmu::{select, AnyFmu, Fmu};
use crate::fmi::table::{indexed_name, leak, Access, Row, Unit, Variability, Variables};

const MAX_WHEELS: usize = 8;
/// Internal step [s].
const DT: f64 = 1e-3;

/// A toy model with `wheels` wheels.
pub struct Toy {
    pub wheels: usize,
}

pub static TOY2: Fmu<Toy> = Fmu::new(Toy { wheels: 2 });
pub static TOY3: Fmu<Toy> = Fmu::new(Toy { wheels: 3 });

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ToyParameters {
    /// Spring stiffness, shared [N/m].
    pub stiffness: f64,
    /// Mass of each wheel [kg].
    pub mass: [f64; MAX_WHEELS],
}

impl Default for ToyParameters {
    fn default() -> Self {
        ToyParameters { stiffness: 1.0e4, mass: [10.0; MAX_WHEELS] }
    }
}

#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct ToyInputs {
    /// Force on each wheel [N].
    pub force: [f64; MAX_WHEELS],
}

#[derive(Default)]
pub struct ToyOutputs {
    pub position: [f64; MAX_WHEELS],
    pub moving: bool,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ToyState {
    pub steps: u64,
    pub position: [f64; MAX_WHEELS],
    pub velocity: [f64; MAX_WHEELS],
}

pub struct ToySimulation {
    parameters: ToyParameters,
    state: ToyState,
}

const UNITS: &[Unit] = &[
    Unit { name: "kg", kg: 1, m: 0, s: 0, m_half: false },
    Unit { name: "m", kg: 0, m: 1, s: 0, m_half: false },
    Unit { name: "N", kg: 1, m: 1, s: -2, m_half: false },
    Unit { name: "N/m", kg: 1, m: 0, s: -2, m_half: false },
];

fn real(
    name: &'static str,
    value_reference: u32,
    index: usize,
    causality: Causality,
    unit: &'static str,
    start: Option<f64>,
    access: Access<Toy>,
) -> Row<Toy> {
    Variable {
        name,
        value_reference,
        index,
        ty: VarType::Real,
        causality,
        variability: if causality == Causality::Parameter { Variability::Fixed } else { Variability::Continuous },
        unit: Some(unit),
        start: start.map(Value::Real),
        min: (causality != Causality::Output).then_some(if causality == Causality::Input { -1e6 } else { 0.0 }),
        max: (causality == Causality::Input).then_some(1e6),
        description: leak(format!("{name} (toy)")),
        access,
    }
}

impl FmuModel for Toy {
    type Parameters = ToyParameters;
    type Inputs = ToyInputs;
    type Outputs = ToyOutputs;
    type Simulation = ToySimulation;
    type State = ToyState;
    type Watched = bool;

    fn identity(&self) -> Identity {
        Identity {
            model_identifier: leak(format!("Toy{}", self.wheels)),
            model_name: leak(format!("Toy{}", self.wheels)),
            description: "masses on springs (a test of the FMI layer)",
            table_source: "src/fmi/instance/tests/toy.rs",
            documentation: "masses on springs.",
            log_events: "State-machine transitions, start and end of motion",
            default_experiment: DefaultExperiment { start_time: 0.0, stop_time: 1.0, step_size: DT },
            capabilities: Default::default(),
        }
    }

    fn variables(&self) -> Variables<Self> {
        let mut rows = vec![real(
            "stiffness",
            1,
            0,
            Causality::Parameter,
            "N/m",
            Some(1.0e4),
            Access::Parameter { get: |p, _| Value::Real(p.stiffness), set: |p, _, v| p.stiffness = v.as_f64() },
        )];
        for w in 0..self.wheels {
            // Value references: 1000·(wheel number) + 1 mass, + 100 force, + 200 position.
            let base = 1000 * (w as u32 + 1);
            rows.push(real(
                indexed_name("wheel", w, "mass"),
                base + 1,
                w,
                Causality::Parameter,
                "kg",
                Some(10.0),
                Access::Parameter { get: |p, w| Value::Real(p.mass[w]), set: |p, w, v| p.mass[w] = v.as_f64() },
            ));
            rows.push(real(
                indexed_name("wheel", w, "force"),
                base + 100,
                w,
                Causality::Input,
                "N",
                Some(0.0),
                Access::Input { get: |i, w| i.force[w], set: |i, w, x| i.force[w] = x },
            ));
            rows.push(real(
                indexed_name("wheel", w, "position"),
                base + 200,
                w,
                Causality::Output,
                "m",
                None,
                Access::Output { get: |o, w| Value::Real(o.position[w]) },
            ));
        }
        rows.push(Variable {
            name: "moving",
            value_reference: 300,
            index: 0,
            ty: VarType::Boolean,
            causality: Causality::Output,
            variability: Variability::Discrete,
            unit: None,
            start: None,
            min: None,
            max: None,
            description: "Whether any wheel moves",
            access: Access::Output { get: |o, _| Value::Boolean(o.moving) },
        });
        Variables::new(rows, UNITS, &[])
    }

    fn validate_parameters(&self, p: &ToyParameters) -> Result<(), String> {
        match p.mass[..self.wheels].iter().position(|&m| m <= 0.0) {
            Some(w) => Err(format!("parameter wheel[{}].mass = {} must be > 0", w + 1, p.mass[w])),
            None => Ok(()),
        }
    }

    fn validate_inputs(&self, i: &ToyInputs) -> Result<(), String> {
        match i.force.iter().position(|f| !f.is_finite()) {
            Some(w) => Err(format!("input wheel[{}].force is not finite", w + 1)),
            None => Ok(()),
        }
    }

    fn build(&self, p: &ToyParameters, i: &ToyInputs) -> Result<ToySimulation, String> {
        // Static start: x = F / k.
        let mut position = [0.0; MAX_WHEELS];
        for (x, force) in position.iter_mut().zip(&i.force).take(self.wheels) {
            *x = force / p.stiffness;
        }
        Ok(ToySimulation { parameters: p.clone(), state: ToyState { steps: 0, position, velocity: [0.0; MAX_WHEELS] } })
    }

    fn rebuild(&self, p: &ToyParameters, state: &ToyState) -> Result<ToySimulation, String> {
        let mut sim = self.build(p, &ToyInputs::default())?;
        self.restore(&mut sim, state)?;
        Ok(sim)
    }

    fn parameters_of<'s>(&self, sim: &'s ToySimulation) -> &'s ToyParameters {
        &sim.parameters
    }

    fn advance(&self, sim: &mut ToySimulation, step: f64, i: &ToyInputs) -> Result<(), StepError> {
        let n = (step / DT).round().max(1.0) as u64;
        let s = &mut sim.state;
        for _ in 0..n {
            for w in 0..self.wheels {
                let a = (i.force[w] - sim.parameters.stiffness * s.position[w]) / sim.parameters.mass[w];
                s.velocity[w] += DT * a;
                s.position[w] += DT * s.velocity[w];
            }
        }
        s.steps += n;
        Ok(())
    }

    fn time(&self, sim: &ToySimulation) -> f64 {
        sim.state.steps as f64 * DT
    }

    fn outputs(&self, sim: &ToySimulation, _inputs: &ToyInputs, out: &mut ToyOutputs) {
        *out = ToyOutputs { position: sim.state.position, moving: self.watched(sim) };
    }

    fn watched(&self, sim: &ToySimulation) -> bool {
        sim.state.velocity.iter().any(|v| v.abs() > 1e-9)
    }

    fn event(&self, _: bool, moving: bool, time: f64) -> Option<String> {
        Some(format!("{} at t = {time} s", if moving { "moving" } else { "at rest" }))
    }

    fn save(&self, sim: &ToySimulation) -> ToyState {
        sim.state.clone()
    }

    fn restore(&self, sim: &mut ToySimulation, state: &ToyState) -> Result<(), String> {
        if state.position.iter().chain(&state.velocity).all(|x| x.is_finite()) {
            sim.state = state.clone();
            Ok(())
        } else {
            Err("non-finite state".into())
        }
    }
}

type ToyInstance = super::super::Instance<Toy>;

fn toy(fmu: &'static Fmu<Toy>) -> (ToyInstance, Log) {
    let log: Log = Rc::default();
    let sink = log.clone();
    let logger: LogFn = Box::new(move |s, c, m| sink.borrow_mut().push((s, c.to_owned(), m.to_owned())));
    (ToyInstance::new(fmu, "toy", Some(logger), true), log)
}

fn vr_of(fmu: &Fmu<Toy>, name: &str) -> u32 {
    fmu.variables().by_name(name).unwrap_or_else(|| panic!("no {name}")).value_reference
}

#[test]
fn per_wheel_rows_come_from_templates_with_written_value_references() {
    let names: Vec<&str> = TOY3.variables().rows().iter().map(|v| v.name).collect();
    assert_eq!(
        names,
        [
            "stiffness",
            "wheel[1].mass",
            "wheel[1].force",
            "wheel[1].position",
            "wheel[2].mass",
            "wheel[2].force",
            "wheel[2].position",
            "wheel[3].mass",
            "wheel[3].force",
            "wheel[3].position",
            "moving"
        ]
    );
    for (w, name) in ["wheel[1].position", "wheel[2].position", "wheel[3].position"].iter().enumerate() {
        let row = TOY3.variables().by_name(name).unwrap();
        assert_eq!(row.value_reference, 1000 * (w as u32 + 1) + 200);
        assert_eq!(row.index, w);
        assert_eq!(TOY3.variables().by_value_reference(row.value_reference).unwrap().name, *name);
    }
    assert_eq!(TOY2.variables().rows().len(), 8);
    assert!(TOY2.variables().by_name("wheel[3].mass").is_none());
    let xml = TOY3.model_description_xml();
    assert!(xml.contains(r#"<ScalarVariable name="wheel[2].force" valueReference="2100""#), "{xml}");
    assert!(xml.contains("Generated from the variables table src/fmi/instance/tests/toy.rs"));
    assert!(xml.contains(r#"modelIdentifier="Toy3""#));
    assert_ne!(TOY2.guid(), TOY3.guid(), "one adapter type, two FMUs, two GUIDs");
}

#[test]
#[should_panic(expected = "share value reference 7")]
fn a_table_with_a_repeated_value_reference_is_refused() {
    let row = |name| real(name, 7, 0, Causality::Output, "m", None, Access::Output { get: |o, w| Value::Real(o.position[w]) });
    let _ = Variables::<Toy>::new([row("a"), row("b")], UNITS, &[]);
}

#[test]
fn the_index_reaches_every_access_function() {
    let (mut inst, log) = toy(&TOY3);
    let mass2 = vr_of(&TOY3, "wheel[2].mass");
    assert_eq!(inst.set_real(&[mass2], &[4.0]), fmi2OK);
    assert_eq!(inst.parameters().mass[..3], [10.0, 4.0, 10.0]);
    assert_eq!(inst.enter_initialization_mode(), fmi2OK);
    let force3 = vr_of(&TOY3, "wheel[3].force");
    assert_eq!(inst.set_real(&[force3], &[100.0]), fmi2OK);
    assert_eq!(inst.inputs().force[..3], [0.0, 0.0, 100.0]);
    let positions: Vec<u32> = (1..=3).map(|w| vr_of(&TOY3, &format!("wheel[{w}].position"))).collect();
    let mut x = [f64::NAN; 3];
    assert_eq!(inst.get_real(&positions, &mut x), fmi2OK);
    assert_eq!(x, [0.0, 0.0, 0.01], "the static start, wheel by wheel");
    assert_eq!(inst.exit_initialization_mode(), fmi2OK);
    let force1 = vr_of(&TOY3, "wheel[1].force");
    assert_eq!(inst.set_real(&[force1], &[50.0]), fmi2OK);
    assert_eq!(inst.do_step(0.0, 0.01), fmi2OK, "{:?}", log.borrow());
    assert_eq!(inst.get_real(&positions, &mut x), fmi2OK);
    assert!(x[0] > 0.0 && x[1] == 0.0 && x[2] == 0.01, "only wheel 1 moved: {x:?}");
    assert!(log.borrow().iter().any(|(_, c, m)| c == "logEvents" && m.starts_with("moving at t = ")), "{:?}", log.borrow());
    let mut moving = [7];
    assert_eq!(inst.get_boolean(&[300], &mut moving), fmi2OK);
    assert_eq!(moving, [1]);
    let mut mass = [0.0];
    assert_eq!(inst.get_real(&[mass2], &mut mass), fmi2OK);
    assert_eq!(mass, [4.0]);
}

#[test]
fn instantiate_picks_the_fmu_of_the_guid() {
    let registry: [&'static dyn AnyFmu; 3] = [&WHEELRAIL, &TOY2, &TOY3];
    for fmu in registry {
        let picked = select(&registry, fmu.guid()).unwrap();
        assert_eq!(picked.identity().model_identifier, fmu.identity().model_identifier);
        let mut inst = picked.instantiate("picked", None, false);
        let first = picked.variables()[0].value_reference;
        assert_eq!(inst.enter_initialization_mode(), fmi2OK);
        assert_eq!(inst.get_real(&[first], &mut [0.0]), fmi2OK);
    }
    let e = select(&registry, "{nope}").err().unwrap();
    assert!(e.starts_with("GUID {nope} does not match this FMU's GUID: this library serves WheelRail {"), "{e}");
    assert!(e.contains(&format!("Toy2 {}", TOY2.guid())) && e.contains(&format!("Toy3 {}", TOY3.guid())), "{e}");
    let one: [&'static dyn AnyFmu; 1] = [&WHEELRAIL];
    assert_eq!(
        select(&one, "{nope}").err().unwrap(),
        format!("GUID {{nope}} does not match this FMU's GUID {}: the modelDescription.xml belongs to another build", WHEELRAIL.guid())
    );
}

#[test]
fn states_and_blobs_stay_with_their_fmu() {
    let (mut a, _) = toy(&TOY3);
    assert_eq!(a.set_real(&[vr_of(&TOY3, "wheel[2].force")], &[30.0]), fmi2OK);
    assert_eq!(a.enter_initialization_mode(), fmi2OK);
    assert_eq!(a.exit_initialization_mode(), fmi2OK);
    assert_eq!(a.set_real(&[vr_of(&TOY3, "wheel[2].force")], &[60.0]), fmi2OK);
    assert_eq!(a.do_step(0.0, 0.02), fmi2OK);
    let saved = DynInstance::save(&a);
    let blob = DynInstance::serialize(&a, &saved).unwrap();
    assert_eq!(a.do_step(0.02, 0.03), fmi2OK);
    let after = a.save_state();

    // Into a fresh instance of the same FMU: the same run.
    let (mut b, log_b) = toy(&TOY3);
    let state = DynInstance::deserialize(&b, &blob).unwrap();
    assert_eq!(DynInstance::restore(&mut b, &state), fmi2OK, "{:?}", log_b.borrow());
    assert_eq!(b.do_step(0.02, 0.03), fmi2OK);
    assert_eq!(b.save_state(), after);

    // The same adapter type with another wheel count is another FMU: its blob is foreign.
    let (c, log_c) = toy(&TOY2);
    assert!(DynInstance::deserialize(&c, &blob).is_err());
    assert!(log_c.borrow().last().unwrap().2.contains("another FMU"), "{:?}", log_c.borrow());
    // A state of another model is refused, not misread.
    let (mut wheel, log_w) = instance();
    assert_eq!(DynInstance::restore(&mut wheel, &saved), fmi2Error);
    assert!(last_message(&log_w).contains("not an FMU state of this FMU"), "{}", last_message(&log_w));
    assert!(DynInstance::serialize(&wheel, &saved).is_err());
}
