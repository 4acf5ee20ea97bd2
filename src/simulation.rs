//! The whole system: parameters → static equilibrium → steps.
//!
//! [`Simulation`] couples the linear track (condensed to the N contact points by a
//! [`TrackIntegrator`]), the wheels on their primary suspensions and the Hertz contacts, which
//! are solved together, exactly, in every internal step.

use serde::{Deserialize, Serialize};

use crate::clock::{substeps, Clock};
use crate::contact::{hertz_compression, solve_contacts};
use crate::error::{ModelError, ParameterError};
use crate::flat::WheelFlat;
use crate::integrators::convolution::ContinuousTrack;
use crate::integrators::modal::ModalNewmark;
use crate::integrators::newmark::Newmark;
use crate::integrators::sparse::SparseNewmark;
use crate::integrators::truncated::{TruncatedModal, CUTOFF as TRUNCATION_CUTOFF};
use crate::integrators::two_rails::{Combination, TwoRails};
use crate::integrators::{dof as dof_observation, Observation, TrackIntegrator};
pub use crate::integrators::{Integrator, TrackState};
use crate::io::{Inputs, Outputs, WheelInputs};
use crate::irregularity::{TrackIrregularity, TrackProfiles};
use crate::params::complete::CompleteParameters;
use crate::params::{Parameters, TrackModel, VehicleModel, MAX_WHEELS};
use crate::track::{ContactWindow, PointVector, Track};
use crate::vehicle::on_track::{CoachOnWheelsets, VehicleOnWheels, VehicleOnWheelsState};
use crate::vehicle::wheel::{SuspensionInput, Wheel, WheelPrediction, WheelState};
use crate::vehicle::wheelset::{Wheelset, WheelsetPrediction};
use crate::vehicle::{static_wheel_loads, CarOnWheels, WHEELS as CAR_WHEELS};

/// ∂P_i/∂(input of wheel j) of a suspension force (see
/// [`Simulation::suspension_force_partials`]).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct SuspensionPartials {
    /// ∂P_i/∂z_b,j [N/m].
    pub bogie_displacement: f64,
    /// ∂P_i/∂ż_b,j [N·s/m].
    pub bogie_velocity: f64,
    /// ∂P_i/∂Q_j [1].
    pub static_load: f64,
}

/// How a run is computed (not physics: every choice gives the same results to round-off
/// or truncation level, which the tests measure).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Options {
    /// Which integrator advances the track.
    pub integrator: Integrator,
    /// Moving contacts: number of bays wheel 1 crosses, from its own bay on, before the track
    /// window shifts back by one bay (1 in normal use; more lets a test run a long track with
    /// no shifting at all).
    pub contact_bays: usize,
    /// Whether every rail seat's force into the ground is observed
    /// ([`Simulation::support_ground_forces`], the CLI's `--supports`).
    pub support_forces: bool,
}

impl Default for Options {
    fn default() -> Self {
        Self { integrator: Integrator::Auto, contact_bays: 1, support_forces: false }
    }
}

/// What changes during a run for one wheel.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct WheelRun {
    pub wheel: WheelState,
    /// Contact force F_c [N].
    pub contact_force: f64,
    /// Hertz deflection δ [m].
    pub contact_deflection: f64,
    /// Irregularity at the contact, ε + r [m].
    pub irregularity: f64,
}

impl WheelRun {
    /// Whether every value is finite: what a run hands out (its static equilibrium, every
    /// step) and what [`Simulation::restore_state`] takes back.
    pub fn is_finite(&self) -> bool {
        [
            self.wheel.displacement,
            self.wheel.velocity,
            self.wheel.acceleration,
            self.contact_force,
            self.contact_deflection,
            self.irregularity,
        ]
        .iter()
        .all(|x| x.is_finite())
    }
}

/// Everything that changes during a run: enough to continue it bit for bit.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SimulationState {
    pub clock: Clock,
    /// Each wheel's state (N entries).
    pub wheels: Vec<WheelRun>,
    /// Rolled distance s of wheel 1 [m].
    pub distance: f64,
    /// Inputs of the last step (or of the start).
    pub inputs: Inputs,
    /// Moving contacts: bays the track window has shifted by so far.
    pub shifts: u64,
    pub track: TrackState,
    /// The car's bodies and wheels (`vehicle.model = 2`; None without a car). The wheels'
    /// entries of `wheels` mirror its wheel coordinates.
    #[serde(default)]
    pub car: Option<VehicleOnWheelsState>,
}

/// One run of the model: N wheels on one track.
#[derive(Debug)]
pub struct Simulation {
    params: Parameters,
    track: Track,
    integrator: Box<dyn TrackIntegrator>,
    scheme: Newmark,
    /// Number of wheels N.
    count: usize,
    wheels: Vec<Wheel>,
    flats: Vec<WheelFlat>,
    /// The rail's random vertical irregularity r(x), x along the rail from wheel 1's start
    /// (none on the complete track, whose rails are in `rails`).
    rail: TrackIrregularity,
    /// The complete track's wheelsets and rails (None: one rail).
    rails: Option<Rails>,
    /// Offset of each wheel behind wheel 1 [m].
    offsets: Vec<f64>,
    /// Contact position of each wheel at the start, x_i(0) [m] along the track window.
    origins: Vec<f64>,
    /// Static flexibility between the contacts f₀ (N × N, row-major) [m/N].
    static_flexibility: Vec<f64>,
    /// The vehicle on the wheels (`vehicle.model = 2`), stepped with the track: the half coach
    /// on one rail's four wheels, the whole coach on the complete track's four wheelsets.
    car: Option<VehicleOnWheels>,
    /// Support whose block is reported, per wheel (stationary contacts).
    reported_supports: Vec<usize>,
    /// Index of the total ground force's observation.
    ground_observation: usize,
    /// Index of the first rail seat's ground observation, when they are observed.
    support_observations: Option<usize>,
    /// Moving contacts: wheel 1 runs from this position [m] (its bay's left support) ...
    contact_range_start: f64,
    /// ... until it reaches this one, where the window shifts back by a bay [m].
    contact_range_end: f64,
    /// Each wheel's last load Q [N] and its (Q/k_H)^{2/3} [m] (see `hertz_compression_of`).
    hertz_memo: std::cell::Cell<[(f64, f64); MAX_WHEELS]>,
    /// Each wheel's suspension input for the inputs of the state (without a car; the car's
    /// bodies drive the suspensions otherwise), kept for the outputs: measured (four moving
    /// wheels, 10⁵ calls, best of 10), `contact_outputs` took 117 ns recomputing them.
    suspensions: [SuspensionInput; MAX_WHEELS],
    state: SimulationState,
}

/// Per-step working arrays, on the stack (no allocation in a step).
struct Work {
    free: [f64; MAX_WHEELS],
    rail_free: [f64; MAX_WHEELS],
    flexibility: [f64; MAX_WHEELS * MAX_WHEELS],
    forces: [f64; MAX_WHEELS],
    deflections: [f64; MAX_WHEELS],
    predictions: [Option<WheelPrediction>; MAX_WHEELS],
    wheelsets: [Option<WheelsetPrediction>; MAX_WHEELS / 2],
    contacts: [PointVector; MAX_WHEELS],
}

/// Which integrator a run's track gets.
enum Choice {
    Modal,
    Truncated,
    Sparse,
}

/// What every half track's integrator is built from: the contacts (one per wheel on a rail),
/// the moving contacts' window, the observations and the extra DOFs a truncated modal
/// integrator keeps exactly.
struct HalfTrack<'a> {
    contacts: &'a [PointVector],
    window: Option<&'a ContactWindow>,
    observed: &'a [Observation],
    extra: &'a [usize],
    scheme: Newmark,
    cutoff: f64,
}

impl HalfTrack<'_> {
    /// The integrator `choice` of `track` (its step Δt [s] sets the truncation's ω_c = cutoff/Δt).
    fn integrator(&self, choice: &Choice, track: &Track, time_step: f64) -> Result<Box<dyn TrackIntegrator>, ModelError> {
        Ok(match choice {
            Choice::Modal => Box::new(ModalNewmark::new(track, self.contacts, self.observed)?),
            Choice::Truncated => {
                Box::new(TruncatedModal::new(track, self.contacts, self.window, self.observed, self.extra, self.cutoff / time_step)?)
            }
            Choice::Sparse => {
                let mut sparse = SparseNewmark::new(track, self.contacts.to_vec(), self.observed, self.scheme)?;
                if let Some(window) = self.window {
                    sparse.allow_moving_contacts(window.clone())?;
                }
                Box::new(sparse)
            }
        })
    }
}

/// What the complete track (two rails) adds to a run.
#[derive(Debug)]
struct Rails {
    /// Each wheelset's halves ([`Wheelset`]).
    wheelsets: Vec<Wheelset>,
    /// Both rails' irregularities.
    profiles: TrackProfiles,
    /// The complete track's parameters.
    parameters: CompleteParameters,
}

impl Simulation {
    /// A run in static equilibrium under the inputs' static loads, with the default integrator.
    pub fn new(params: &Parameters, inputs: &Inputs) -> Result<Self, ModelError> {
        Self::with_integrator(params, inputs, Integrator::Auto)
    }

    /// A run in static equilibrium with a chosen integrator.
    pub fn with_integrator(params: &Parameters, inputs: &Inputs, integrator: Integrator) -> Result<Self, ModelError> {
        Self::with_options(params, inputs, Options { integrator, ..Options::default() })
    }

    /// A run in static equilibrium with chosen [`Options`].
    pub fn with_options(params: &Parameters, inputs: &Inputs, options: Options) -> Result<Self, ModelError> {
        Self::with_truncation(params, inputs, options, TRUNCATION_CUTOFF)
    }

    /// A run with chosen [`Options`] whose truncated modal integrator (when one is used) keeps
    /// the modes up to ω_c = `cutoff`/Δt (the default is [`crate::integrators::truncated::CUTOFF`]); for
    /// measuring the truncation against the exact integrators.
    pub fn with_truncation(params: &Parameters, inputs: &Inputs, options: Options, cutoff: f64) -> Result<Self, ModelError> {
        params.validate()?;
        Self::build(params, None, inputs, options, cutoff)
    }

    /// A run of the complete track (SPEC §9): N wheelsets on two rails, wheelset i's left wheel
    /// the run's wheel 2i, its right wheel 2i + 1, in static equilibrium under the inputs'
    /// static loads ([`crate::params::complete`] for how the two rails are computed).
    pub fn complete(params: &CompleteParameters, inputs: &Inputs, options: Options) -> Result<Self, ModelError> {
        params.validate()?;
        Self::build(&params.rail, Some(params), inputs, options, TRUNCATION_CUTOFF)
    }

    fn build(
        params: &Parameters,
        complete: Option<&CompleteParameters>,
        inputs: &Inputs,
        options: Options,
        cutoff: f64,
    ) -> Result<Self, ModelError> {
        let Options { integrator, contact_bays, support_forces } = options;
        let count = params.wheel_count();
        inputs.validate(count)?;
        let scheme = Newmark { gamma: params.solver.newmark_gamma, beta: params.solver.newmark_beta };
        let halves = complete.map(|c| (c.symmetric_half(), c.antisymmetric_half()));
        let track = match &halves {
            Some((symmetric, _)) => Track::new(symmetric),
            None => Track::new(params),
        };
        // Wheels per half track: each wheelset is one contact of each half.
        let per_rail = if complete.is_some() { count / 2 } else { count };
        let step = count / per_rail;
        let moving = params.contact.moving;
        let first = params.leading_support().min(track.support_count - 2);
        let x_leading = track.support_position(first) + params.contact.position * track.support_spacing;
        let offsets: Vec<f64> = (0..count).map(|i| params.wheel_values(i).offset).collect();
        let origins: Vec<f64> = offsets.iter().map(|o| x_leading - o).collect();
        let contacts: Vec<PointVector> = origins.iter().map(|&x| track.point_vector(x)).collect();
        let reported_supports: Vec<usize> = origins.iter().map(|&x| track.nearest_support(x)).collect();
        // Observed: each wheel's block, then (with ballast masses) the ballast mass under it, the
        // total ground force's sum, and on request every rail seat's lowest body.
        let rail_supports: Vec<usize> = reported_supports.iter().step_by(step).copied().collect();
        let mut observed: Vec<Observation> = rail_supports.iter().map(|&j| dof_observation(track.block_dof(j))).collect();
        if track.has_ballast_masses() {
            observed.extend(rail_supports.iter().map(|&j| dof_observation(track.ballast_dof(j))));
        }
        let rail_ground = observed.len();
        observed.push(track.ground_observation());
        let rail_support_observations = observed.len();
        if support_forces {
            let proper = track.absorbing_bays..track.support_count - track.absorbing_bays;
            observed.extend(proper.map(|j| dof_observation(track.lowest_dof(j))));
        }
        // The run's observations of the two rails: each wheel's own rail, both for the ground,
        // the left rail's seats.
        let mut combinations = Vec::new();
        let side = |k: usize| if k.is_multiple_of(2) { 1.0 } else { -1.0 };
        let blocks = 0..count;
        combinations.extend(blocks.clone().map(|k| Combination { index: k / 2, symmetric: 1.0, antisymmetric: side(k) }));
        if track.has_ballast_masses() {
            combinations.extend(blocks.map(|k| Combination { index: per_rail + k / 2, symmetric: 1.0, antisymmetric: side(k) }));
        }
        let ground_observation = combinations.len();
        combinations.push(Combination { index: rail_ground, symmetric: 2.0, antisymmetric: 0.0 });
        let support_observations = combinations.len();
        combinations.extend((rail_support_observations..observed.len()).map(|index| Combination {
            index,
            symmetric: 1.0,
            antisymmetric: 1.0,
        }));
        let (ground_observation, support_observations) =
            if complete.is_some() { (ground_observation, support_observations) } else { (rail_ground, rail_support_observations) };
        let bays = contact_bays.clamp(1, track.support_count - 1 - first);
        let contact_range_end = track.support_position(first + bays);
        let track_support_first = track.support_position(first);
        let average = scheme.is_average_acceleration();
        let needs_average = |name: &str| -> Result<(), ModelError> {
            if average {
                return Ok(());
            }
            Err(ParameterError::Unsupported {
                name: "solver.newmarkBeta",
                value: params.solver.newmark_beta,
                reason: format!("the {name} integrator needs average acceleration (gamma 1/2, beta 1/4)"),
            }
            .into())
        };
        let choice = match integrator {
            Integrator::Auto if !average => Choice::Sparse,
            Integrator::Auto if per_rail == 1 && !moving => Choice::Modal,
            Integrator::Auto => Choice::Truncated,
            Integrator::Modal if moving => {
                return Err(ParameterError::Unsupported {
                    name: "contact.moving",
                    value: 1.0,
                    reason: "the modal integrator is for stationary contacts; moving contacts use the truncated modal or the sparse one"
                        .into(),
                }
                .into());
            }
            Integrator::Modal => {
                needs_average("modal")?;
                Choice::Modal
            }
            Integrator::Truncated => {
                needs_average("truncated modal")?;
                Choice::Truncated
            }
            Integrator::Sparse => Choice::Sparse,
            Integrator::Convolution if params.track.model == TrackModel::Discrete => {
                return Err(ParameterError::Unsupported {
                    name: "track.model",
                    value: 1.0,
                    reason: "the convolution integrator is the continuous track's (track.model = 2)".into(),
                }
                .into());
            }
            Integrator::Convolution => Choice::Sparse,
        };
        // Moving contacts: the rail DOFs the contacts can touch before the window shifts, and
        // the blocks nearest them (whose motion is reported).
        let window = moving.then(|| {
            let mut dofs = Vec::new();
            let l = track.element_length;
            let last_element = track.element_count() - 1;
            for &o in &offsets {
                // Two elements before the range too: the forces of the step before a shift land
                // there, one bay behind where they were.
                let from = ((track.support_position(first) - o) / l - 2.0).floor().max(0.0) as usize;
                let to = (((contact_range_end - o) / l).floor() as usize + 1).min(last_element);
                dofs.extend(2 * from..2 * (to + 1) + 2);
            }
            dofs.sort_unstable();
            dofs.dedup();
            ContactWindow { dofs, groups: track.bay_groups() }
        });
        let mut extra = Vec::new();
        if moving && matches!(choice, Choice::Truncated) {
            for &o in &offsets {
                let (from, to) = (track_support_first - o, contact_range_end - o);
                let samples = 4 * bays + 1;
                for s in 0..=samples {
                    let x = from + (to - from) * s as f64 / samples as f64;
                    let j = track.nearest_support(x);
                    extra.push(track.block_dof(j));
                    if track.has_ballast_masses() {
                        extra.push(track.ballast_dof(j));
                    }
                }
            }
            extra.sort_unstable();
            extra.dedup();
        }
        let rail_contacts: Vec<PointVector> = contacts.iter().step_by(step).copied().collect();
        let half = HalfTrack { contacts: &rail_contacts, window: window.as_ref(), observed: &observed, extra: &extra, scheme, cutoff };
        let integrator: Box<dyn TrackIntegrator> = if params.track.model == TrackModel::Continuous {
            Box::new(ContinuousTrack::new(params)?)
        } else if let Some((_, (antisymmetric, ties))) = &halves {
            let antisymmetric_track = Track::with_ties(antisymmetric, *ties);
            let symmetric = half.integrator(&choice, &track, params.solver.time_step)?;
            let antisymmetric = half.integrator(&choice, &antisymmetric_track, params.solver.time_step)?;
            Box::new(TwoRails::new(symmetric, antisymmetric, per_rail, track.dof_count(), combinations))
        } else {
            half.integrator(&choice, &track, params.solver.time_step)?
        };
        let static_flexibility = integrator.static_flexibility();
        let wheels = (0..count).map(|i| wheels_of(params, i)).collect();
        let flats = (0..count)
            .map(|i| {
                let mut p = *params;
                p.flat = params.wheel_values(i).flat;
                WheelFlat::new(&p)
            })
            .collect();
        let (rail, rails) = match complete {
            None => (TrackIrregularity::new(&params.irregularity)?, None),
            Some(c) => {
                let wheelsets = (0..per_rail)
                    .map(|i| {
                        let w = params.wheel_values(2 * i);
                        Wheelset::new(
                            c.wheelset.mass,
                            c.wheelset.roll_inertia,
                            c.half_gauge(),
                            w.suspension_stiffness,
                            w.suspension_damping,
                            c.lateral_semi_spacing,
                        )
                    })
                    .collect();
                (
                    TrackIrregularity::none(),
                    Some(Rails { wheelsets, profiles: TrackProfiles::new(&params.irregularity, c.cross_level)?, parameters: *c }),
                )
            }
        };
        let car = match (params.vehicle.model, &rails) {
            (VehicleModel::None, _) => None,
            (VehicleModel::Car, None) => {
                let car_wheels: [Wheel; CAR_WHEELS] = std::array::from_fn(|i| wheels_of(params, i));
                Some(VehicleOnWheels::Car(Box::new(CarOnWheels::new(&params.vehicle.car, car_wheels, car_static_loads(params), scheme)?)))
            }
            (VehicleModel::Car, Some(rails)) => {
                let wheelsets = rails.wheelsets.as_slice().try_into().map_err(|_| ModelError::State {
                    reason: format!("the whole coach runs on {CAR_WHEELS} wheelsets; the run has {}", rails.wheelsets.len()),
                })?;
                let coach = CoachOnWheelsets::new(&rails.parameters.whole_coach(), wheelsets, rails.parameters.half_gauge(), scheme)?;
                Some(VehicleOnWheels::Coach(Box::new(coach)))
            }
        };
        let placeholder = SimulationState {
            clock: Clock { origin: 0.0, step: 0.0, steps: 0, total_steps: 0 },
            wheels: vec![WheelRun::default(); count],
            distance: 0.0,
            inputs: *inputs,
            shifts: 0,
            track: integrator.state(),
            car: None,
        };
        let mut simulation = Self {
            params: *params,
            track,
            integrator,
            scheme,
            count,
            wheels,
            flats,
            rail,
            rails,
            offsets,
            origins,
            static_flexibility,
            car,
            reported_supports,
            ground_observation,
            support_observations: support_forces.then_some(support_observations),
            contact_range_start: track_support_first,
            contact_range_end,
            hertz_memo: std::cell::Cell::new([(f64::NAN, 0.0); MAX_WHEELS]),
            suspensions: [SuspensionInput::default(); MAX_WHEELS],
            state: placeholder,
        };
        simulation.set_static(inputs)?;
        Ok(simulation)
    }

    /// Number of wheels N.
    pub fn wheel_count(&self) -> usize {
        self.count
    }

    /// Irregularity under wheel i at wheel 1's rolled distance s [m]: its flat at its own
    /// rolled distance s − offset_i, the rail's irregularity where it is, r(s − offset_i) (what
    /// wheel 1 saw offset_i earlier), plus the `railIrregularity` input.
    fn irregularity(&self, i: usize, distance: f64, input: &WheelInputs) -> f64 {
        let own = distance - self.offsets[i];
        let rail = match &self.rails {
            None => self.rail.at(own),
            Some(rails) if i.is_multiple_of(2) => rails.profiles.left_at(own),
            Some(rails) => rails.profiles.right_at(own),
        };
        self.flats[i].irregularity(own) + rail + input.rail_irregularity
    }

    /// Wheel i's own rail's DOF `dof` of the half track's numbering, as the integrator numbers
    /// it (the complete track's right rail follows the left, [`TwoRails`]).
    fn sided(&self, i: usize, dof: usize) -> usize {
        if self.rails.is_some() && i % 2 == 1 {
            dof + self.track.dof_count()
        } else {
            dof
        }
    }

    /// Wheel i's static displacement through its suspension when the contact forces are `forces`
    /// [N] and the inputs `inputs` (its bogie point, its reference, the loads): the half
    /// track's z_b + z̄ + (Q − F)/k_r; a wheelset's couples its two wheels.
    fn hanging(&self, i: usize, inputs: &Inputs, forces: &[f64]) -> f64 {
        let input = &inputs.wheels[i];
        let suspension = self.suspension_input(i, inputs);
        match &self.rails {
            None => {
                input.bogie_displacement
                    + suspension.reference
                    + (input.static_load - forces[i]) / self.wheels[i].stiffness.max(f64::MIN_POSITIVE)
            }
            Some(rails) => {
                let (l, r) = (i & !1, i | 1);
                let wheelset = &rails.wheelsets[i / 2];
                let (same, other) = wheelset.static_compliance();
                let (own, partner) = if i == l { (l, r) } else { (r, l) };
                let bogie = wheelset.bogie_offsets(inputs.wheels[l].bogie_displacement, inputs.wheels[r].bogie_displacement);
                bogie[i - l]
                    + suspension.reference
                    + same * (inputs.wheels[own].static_load - forces[own])
                    + other * (inputs.wheels[partner].static_load - forces[partner])
            }
        }
    }

    /// The inputs as the wheels feel them: with the car (`vehicle.model = 2`), the static
    /// loads are the coach's ([`car_static_loads`]) and the bogie points are the car's, so the
    /// `wheel[i].staticLoad`, `bogieDisplacement` and `bogieVelocity` inputs are ignored (set
    /// to Q_i and 0 here); without a car, `inputs` themselves.
    fn effective_inputs(&self, inputs: &Inputs) -> Inputs {
        let mut effective = *inputs;
        if let Some(car) = &self.car {
            for (wheel, load) in effective.wheels.iter_mut().zip(car.static_loads()).take(car.wheel_count()) {
                wheel.static_load = load;
                wheel.bogie_displacement = 0.0;
                wheel.bogie_velocity = 0.0;
            }
        }
        effective
    }

    /// Suspension reference of every wheel for the loads `inputs`: z̄_i = Σ_j f₀_ij Q_j +
    /// (Q_i/k_H)^{2/3} [m], the rail deflection under all the loads together plus the Hertz
    /// compression, so that at constant loads every static contact force is its own load.
    fn suspension_input(&self, i: usize, inputs: &Inputs) -> SuspensionInput {
        let n = self.count;
        let own = &inputs.wheels[i];
        let mut deflection = 0.0;
        for j in 0..n {
            deflection += self.static_flexibility[i * n + j] * inputs.wheels[j].static_load;
        }
        SuspensionInput {
            load: own.static_load,
            reference: deflection + self.hertz_compression_of(i, own.static_load),
            bogie_displacement: own.bogie_displacement,
            bogie_velocity: own.bogie_velocity,
        }
    }

    /// (Q/k_H)^{2/3} [m] for wheel i's load Q [N], remembered per wheel: the load is constant
    /// for most runs, and the power costs more than the rest of a one-wheel step's bookkeeping.
    fn hertz_compression_of(&self, i: usize, load: f64) -> f64 {
        let mut memo = self.hertz_memo.get();
        if memo[i].0.to_bits() != load.to_bits() {
            memo[i] = (load, hertz_compression(self.params.contact.hertz_constant, load));
            self.hertz_memo.set(memo);
        }
        memo[i].1
    }

    /// Static equilibrium under `inputs` at t = 0, s = 0.
    ///
    /// With the car, under its own static loads (the inputs' static loads and bogie motion are
    /// ignored): each primary suspension's reference is the wheel's static displacement under
    /// all the loads, the bodies sit at 0. On a perfect track that is the exact rest of the
    /// whole system: every contact force is Q_i and nothing moves. An irregularity (flat, rail)
    /// under a wheel at t = 0 moves that wheel as for a fixed bogie and the bodies start from
    /// 0, so the coach then starts with a small transient (not its static equilibrium).
    ///
    /// Refused ([`ModelError::StaticNonFinite`]) when the equilibrium is not finite: parameters
    /// inside every range can still be beyond what the arithmetic carries (a rail bending
    /// stiffness E·I near f64::MIN_POSITIVE leaves the rail between the supports without
    /// stiffness, and its static flexibility overflows), and such a run could neither step nor
    /// hand out a state that [`Simulation::restore_state`] takes back.
    fn set_static(&mut self, inputs: &Inputs) -> Result<(), ModelError> {
        let n = self.count;
        let requested = *inputs;
        let inputs = &self.effective_inputs(inputs);
        let start: Vec<PointVector> = self.origins.iter().map(|&x| self.track.point_vector(x)).collect();
        self.integrator.set_contacts(&start);
        let irregularities: Vec<f64> = (0..n).map(|i| self.irregularity(i, 0.0, &inputs.wheels[i])).collect();
        let loads = self.static_contact_forces(inputs, &irregularities);
        self.integrator.set_static(&loads);
        let hertz = self.params.contact.hertz_constant;
        self.state.wheels = (0..n)
            .map(|i| {
                let rail = self.integrator.rail_displacement(i);
                let wheel = if loads[i] > 0.0 {
                    rail + hertz_compression(hertz, loads[i]) + irregularities[i]
                } else {
                    // In the air: hanging on the suspension, P = 0.
                    self.hanging(i, inputs, &loads)
                };
                WheelRun {
                    wheel: WheelState { displacement: wheel, velocity: 0.0, acceleration: 0.0 },
                    contact_force: loads[i],
                    contact_deflection: wheel - rail - irregularities[i],
                    irregularity: irregularities[i],
                }
            })
            .collect();
        let references: Vec<f64> = (0..n).map(|i| self.suspension_input(i, inputs).reference).collect();
        let displacements: Vec<f64> = self.state.wheels.iter().map(|w| w.wheel.displacement).collect();
        // Checked before the car takes the wheels' displacements and references.
        let finite = |i: usize| {
            self.state.wheels[i].is_finite()
                && self.static_flexibility[i * n..(i + 1) * n].iter().all(|f| f.is_finite())
                && (self.car.is_none() || references[i].is_finite())
        };
        if let Some(i) = (0..n).find(|&i| !finite(i)) {
            return Err(ModelError::StaticNonFinite {
                wheel: i + 1,
                displacement: self.state.wheels[i].wheel.displacement,
                flexibility: self.static_flexibility[i * n + i],
            });
        }
        if let Some(car) = self.car.as_mut() {
            car.place(&references, &displacements);
        }
        self.state.clock = Clock { origin: 0.0, step: 0.0, steps: 0, total_steps: 0 };
        self.state.distance = 0.0;
        self.state.inputs = requested;
        self.state.shifts = 0;
        self.state.track = self.integrator.state();
        self.refresh_suspensions();
        Ok(())
    }

    /// The suspension inputs of the state's inputs, for the outputs.
    fn refresh_suspensions(&mut self) {
        for i in 0..self.count {
            self.suspensions[i] = self.suspension_input(i, &self.state.inputs);
        }
    }

    /// Contact forces of the static equilibrium under `inputs` [N]: with the bogie points at
    /// z_b,i and irregularities ε_i + r_i under the wheels at the start, the forces balance
    /// the suspensions, F_i = Q_i − k_i (Σ_j f₀_ij (F_j − Q_j) + (F_i/k_H)^{2/3} − (Q_i/k_H)^{2/3}
    /// \+ ε_i + r_i − z_b,i); with z_b = ε + r = 0 they are the loads exactly. The balance is the
    /// stationarity of a convex potential, so Gauss–Seidel over the wheels, each solved by
    /// bisection (its residual is increasing in F_i), converges; F_i = 0 when even that leaves
    /// wheel i clear of the rail.
    fn static_contact_forces(&self, inputs: &Inputs, irregularities: &[f64]) -> Vec<f64> {
        let n = self.count;
        let loads: Vec<f64> = inputs.wheels[..n].iter().map(|w| w.static_load).collect();
        let offsets: Vec<f64> = (0..n).map(|i| irregularities[i] - inputs.wheels[i].bogie_displacement).collect();
        if offsets.iter().all(|&o| o == 0.0) {
            return loads;
        }
        let hertz = self.params.contact.hertz_constant;
        let f0 = &self.static_flexibility;
        let mut forces = loads.clone();
        if let Some(rails) = &self.rails {
            return self.wheelset_static_contact_forces(rails, inputs, irregularities, forces);
        }
        for _sweep in 0..200 {
            let mut change: f64 = 0.0;
            for i in 0..n {
                let load = loads[i];
                let k = self.wheels[i].stiffness;
                let others: f64 = (0..n).filter(|&j| j != i).map(|j| f0[i * n + j] * (forces[j] - loads[j])).sum();
                let f0ii = f0[i * n + i];
                let residual = |f: f64| {
                    f - load + k * (f0ii * (f - load) + others + hertz_compression(hertz, f) - hertz_compression(hertz, load) + offsets[i])
                };
                let solved = if residual(0.0) >= 0.0 {
                    0.0
                } else {
                    let mut high = load.max(1.0);
                    while residual(high) < 0.0 {
                        high *= 2.0;
                    }
                    bisect(residual, 0.0, high)
                };
                change = change.max((solved - forces[i]).abs());
                forces[i] = solved;
            }
            if n == 1 || change <= 1e-12 * loads.iter().fold(1.0, |a: f64, &b| a.max(b)) {
                break;
            }
        }
        forces
    }

    /// [`Self::static_contact_forces`] for wheelsets: the same balance, with each wheelset's two
    /// wheels coupled through its suspensions ([`Wheelset::static_compliance`] W):
    /// Σ_j (W_ij + f₀_ij)(F_j − Q_j) + (F_i/k_H)^{2/3} − (Q_i/k_H)^{2/3} + ε_i − z_b,i = 0, z_b,i
    /// the bogie points as wheel i feels them ([`Wheelset::bogie_offsets`]). Again the
    /// stationarity of a convex potential, solved by Gauss–Seidel with bisection per wheel.
    fn wheelset_static_contact_forces(&self, rails: &Rails, inputs: &Inputs, irregularities: &[f64], mut forces: Vec<f64>) -> Vec<f64> {
        let n = self.count;
        let loads: Vec<f64> = inputs.wheels[..n].iter().map(|w| w.static_load).collect();
        let mut compliance = vec![0.0; n * n];
        let mut offsets = vec![0.0; n];
        for (k, wheelset) in rails.wheelsets.iter().enumerate() {
            let (l, r) = (2 * k, 2 * k + 1);
            let (same, other) = wheelset.static_compliance();
            compliance[l * n + l] = same;
            compliance[r * n + r] = same;
            compliance[l * n + r] = other;
            compliance[r * n + l] = other;
            let bogie = wheelset.bogie_offsets(inputs.wheels[l].bogie_displacement, inputs.wheels[r].bogie_displacement);
            offsets[l] = irregularities[l] - bogie[0];
            offsets[r] = irregularities[r] - bogie[1];
        }
        let hertz = self.params.contact.hertz_constant;
        let f0 = &self.static_flexibility;
        let scale = loads.iter().fold(1.0, |a: f64, &b| a.max(b));
        for _sweep in 0..500 {
            let mut change: f64 = 0.0;
            for i in 0..n {
                let load = loads[i];
                let others: f64 =
                    (0..n).filter(|&j| j != i).map(|j| (f0[i * n + j] + compliance[i * n + j]) * (forces[j] - loads[j])).sum();
                let own = f0[i * n + i] + compliance[i * n + i];
                let residual =
                    |f: f64| own * (f - load) + others + hertz_compression(hertz, f) - hertz_compression(hertz, load) + offsets[i];
                let solved = if residual(0.0) >= 0.0 {
                    0.0
                } else {
                    let mut high = load.max(1.0);
                    while residual(high) < 0.0 {
                        high *= 2.0;
                    }
                    bisect(residual, 0.0, high)
                };
                change = change.max((solved - forces[i]).abs());
                forces[i] = solved;
            }
            if change <= 1e-12 * scale {
                break;
            }
        }
        forces
    }

    /// Wheel 1's contact position now [m] along the track window: x₁(0) + s − shifts·a for
    /// moving contacts, x₁(0) for stationary ones.
    pub fn contact_position(&self) -> f64 {
        self.contact_position_of(0)
    }

    /// Wheel i's contact position now [m] along the track window.
    pub fn contact_position_of(&self, i: usize) -> f64 {
        if self.params.contact.moving {
            self.origins[i] + self.state.distance - self.state.shifts as f64 * self.track.support_spacing
        } else {
            self.origins[i]
        }
    }

    /// The parameters of this run.
    pub fn parameters(&self) -> &Parameters {
        &self.params
    }

    /// The complete track's parameters (None on one rail).
    pub fn complete_parameters(&self) -> Option<&CompleteParameters> {
        self.rails.as_ref().map(|rails| &rails.parameters)
    }

    /// The assembled track.
    pub fn track(&self) -> &Track {
        &self.track
    }

    /// Static flexibility of the track at wheel 1's contact f₀ [m/N].
    pub fn static_flexibility(&self) -> f64 {
        self.static_flexibility[0]
    }

    /// Static flexibility between the contacts, f₀_ij (N × N, row-major) [m/N].
    pub fn static_flexibility_matrix(&self) -> &[f64] {
        &self.static_flexibility
    }

    /// Wheel 1's suspension reference z̄(Q) = Q f₀ + (Q/k_H)^{2/3} [m] when every wheel carries
    /// the load Q.
    pub fn suspension_reference(&self, load: f64) -> f64 {
        let n = self.count;
        let sum: f64 = self.static_flexibility[..n].iter().sum();
        load * sum + hertz_compression(self.params.contact.hertz_constant, load)
    }

    /// Current time [s].
    pub fn time(&self) -> f64 {
        self.state.clock.time()
    }

    /// Internal steps taken so far.
    pub fn total_steps(&self) -> u64 {
        self.state.clock.total_steps
    }

    /// Number of track DOFs.
    pub fn dof_count(&self) -> usize {
        self.track.dof_count()
    }

    /// Which integrator runs, and how many modes (modal), DOFs (sparse) or taps it advances.
    pub fn integrator(&self) -> (Integrator, usize) {
        self.integrator.kind()
    }

    /// Factorisations made so far (one per distinct internal step size).
    pub fn factorisations(&self) -> usize {
        self.integrator.factorisations()
    }

    /// Number of internal steps and their size for a communication interval H [s]:
    /// n = ceil(H/Δt), h = H/n; an H within round-off of a whole number n of steps is n steps
    /// of exactly Δt.
    ///
    /// The round-off allowed is that of the current time t as well as of H: a host computes H
    /// as a difference of communication points, t_{k+1} − t_k (fmpy: (k+1)·H − k·H), which is
    /// off from its nominal value by about ε·|t|, not ε·H. Without that allowance fmpy's
    /// `output_interval = Δt` would be split into two half steps whenever the difference came
    /// out one ulp long, and each distinct h would be a new factorisation.
    pub fn substeps(&self, interval: f64) -> Result<(u64, f64), ModelError> {
        substeps(self.time(), interval, self.params.solver.time_step)
    }

    /// Advances the run by the communication interval `interval` [s] with `inputs` held
    /// constant. A bad input or interval is refused before anything changes; a run that
    /// becomes non-finite returns [`ModelError::NonFinite`] after the step (it cannot go on).
    pub fn advance(&mut self, interval: f64, inputs: &Inputs) -> Result<(), ModelError> {
        self.advance_between(interval, inputs, None)
    }

    /// Advances by `interval` [s] with the inputs ramping linearly from `start` at the
    /// interval's beginning to `end` at its end (FMI input derivatives, order 1): each internal
    /// step sees the inputs at its own end time, and the rolled distance is the integral of the
    /// ramped speed. With `end` equal to `start` this is [`Self::advance`], bit for bit.
    pub fn advance_ramped(&mut self, interval: f64, start: &Inputs, end: &Inputs) -> Result<(), ModelError> {
        self.advance_between(interval, start, Some(end).filter(|end| *end != start))
    }

    fn advance_between(&mut self, interval: f64, inputs: &Inputs, ramp: Option<&Inputs>) -> Result<(), ModelError> {
        let n = self.count;
        inputs.validate(n)?;
        if let Some(end) = ramp {
            end.validate(n)?;
        }
        let (steps, h) = self.substeps(interval)?;
        self.integrator.prepare(h)?;
        if let Some(car) = self.car.as_mut() {
            car.prepare(h)?;
        }
        // The suspension inputs of the last step, unless its loads or bogie points changed.
        let same = |a: &WheelInputs, b: &WheelInputs| {
            [(a.static_load, b.static_load), (a.bogie_displacement, b.bogie_displacement), (a.bogie_velocity, b.bogie_velocity)]
                .iter()
                .all(|(x, y)| x.to_bits() == y.to_bits())
        };
        let mut suspensions = self.suspensions;
        if !(0..n).all(|i| same(&inputs.wheels[i], &self.state.inputs.wheels[i])) {
            for (i, suspension) in suspensions.iter_mut().enumerate().take(n) {
                *suspension = self.suspension_input(i, inputs);
            }
        }
        let hertz = self.params.contact.hertz_constant;
        let start_distance = self.state.distance;
        let moving = self.params.contact.moving;
        let spacing = self.track.support_spacing;
        let bay_end = self.contact_range_end;
        let mut shifts = self.state.shifts;
        let unit = PointVector { entries: [(0, 0.0); 4] };
        let mut work = Work {
            free: [0.0; MAX_WHEELS],
            rail_free: [0.0; MAX_WHEELS],
            flexibility: [0.0; MAX_WHEELS * MAX_WHEELS],
            forces: [0.0; MAX_WHEELS],
            deflections: [0.0; MAX_WHEELS],
            predictions: [None; MAX_WHEELS],
            wheelsets: [None; MAX_WHEELS / 2],
            contacts: [unit; MAX_WHEELS],
        };
        let mut wheels: [WheelRun; MAX_WHEELS] = [WheelRun::default(); MAX_WHEELS];
        wheels[..n].copy_from_slice(&self.state.wheels);
        for (i, wheel) in wheels[..n].iter().enumerate() {
            work.forces[i] = wheel.contact_force;
            work.deflections[i] = wheel.contact_deflection;
        }
        // The inputs of the current internal step (ramped: at its end time).
        let mut current = *inputs;
        let mut previous_distance = start_distance;
        for k in 1..=steps {
            let distance = match ramp {
                None => start_distance + inputs.speed * (h * k as f64),
                Some(end) => {
                    let (tau, fraction) = (h * k as f64, k as f64 / steps as f64);
                    current = if k == steps { *end } else { inputs.lerp(end, fraction) };
                    for (i, suspension) in suspensions.iter_mut().enumerate().take(n) {
                        *suspension = self.suspension_input(i, &current);
                    }
                    start_distance + inputs.speed * tau + (end.speed - inputs.speed) * tau * tau / (2.0 * interval)
                }
            };
            if moving {
                // Wheel 1 has crossed its bay: the window shifts back by one bay (repeatedly at
                // high speed), carrying the state with the forces at their previous places.
                let previous = if ramp.is_none() { distance - inputs.speed * h } else { previous_distance };
                while self.origins[0] + distance - shifts as f64 * spacing >= bay_end {
                    let at: [PointVector; MAX_WHEELS] = std::array::from_fn(|i| {
                        if i < n {
                            self.track.point_vector(self.origins[i] + previous - shifts as f64 * spacing)
                        } else {
                            unit
                        }
                    });
                    let back: [PointVector; MAX_WHEELS] = std::array::from_fn(|i| {
                        if i < n {
                            self.track.point_vector(self.origins[i] + previous - (shifts + 1) as f64 * spacing)
                        } else {
                            unit
                        }
                    });
                    self.integrator.shift_one_bay(&work.forces[..n], &at[..n], &back[..n]);
                    shifts += 1;
                }
                let paired = self.rails.is_some();
                for i in 0..n {
                    // Both wheels of a wheelset stand at the same place along the rails.
                    work.contacts[i] = if paired && i % 2 == 1 {
                        work.contacts[i - 1]
                    } else {
                        self.track.point_vector(self.origins[i] + distance - shifts as f64 * spacing)
                    };
                }
                self.integrator.set_contacts(&work.contacts[..n]);
            }
            // Free response of wheels and rail, then the N contacts together, then the step's end.
            self.integrator.predict(&work.forces[..n], &mut work.rail_free[..n], &mut work.flexibility[..n * n]);
            previous_distance = distance;
            for (i, wheel) in wheels[..n].iter_mut().enumerate() {
                wheel.irregularity = self.irregularity(i, distance, &current.wheels[i]);
            }
            if let Some(car) = self.car.as_mut() {
                // The car's wheels: their free displacement and the n × n flexibility through
                // wheels and bodies, added to the rail's.
                let mut free = [0.0; MAX_WHEELS];
                car.predict(&mut free, &mut work.flexibility[..n * n]);
                for i in 0..n {
                    work.free[i] = free[i] - work.rail_free[i] - wheels[i].irregularity;
                }
            } else if let Some(rails) = &self.rails {
                // Each wheelset's two wheels, coupled through its roll.
                for (k, wheelset) in rails.wheelsets.iter().enumerate() {
                    let (l, r) = (2 * k, 2 * k + 1);
                    let prediction =
                        wheelset.predict(&wheels[l].wheel, &wheels[r].wheel, (&suspensions[l], &suspensions[r]), h, self.scheme);
                    let [free_l, free_r] = prediction.free();
                    let (same, other) = prediction.flexibility();
                    work.free[l] = free_l - work.rail_free[l] - wheels[l].irregularity;
                    work.free[r] = free_r - work.rail_free[r] - wheels[r].irregularity;
                    work.flexibility[l * n + l] += same;
                    work.flexibility[r * n + r] += same;
                    work.flexibility[l * n + r] += other;
                    work.flexibility[r * n + l] += other;
                    work.wheelsets[k] = Some(prediction);
                }
            } else {
                for i in 0..n {
                    let prediction = self.wheels[i].predict(&wheels[i].wheel, &suspensions[i], h, self.scheme);
                    work.free[i] = prediction.free - work.rail_free[i] - wheels[i].irregularity;
                    work.flexibility[i * n + i] += prediction.flexibility;
                    work.predictions[i] = Some(prediction);
                }
            }
            solve_contacts(hertz, &work.free[..n], &work.flexibility[..n * n], &mut work.forces[..n], &mut work.deflections[..n]);
            self.integrator.correct(&work.forces[..n]);
            if let Some(car) = self.car.as_mut() {
                car.correct(&work.forces[..n]);
                let states = car.wheel_states();
                for (wheel, state) in wheels[..n].iter_mut().zip(states) {
                    wheel.wheel = state;
                }
            } else if self.rails.is_some() {
                for k in 0..n / 2 {
                    let prediction = work.wheelsets[k].as_ref().expect("predicted above");
                    let [left, right] = Wheelset::correct(prediction, [work.forces[2 * k], work.forces[2 * k + 1]], h, self.scheme);
                    wheels[2 * k].wheel = left;
                    wheels[2 * k + 1].wheel = right;
                }
            } else {
                for (i, wheel) in wheels[..n].iter_mut().enumerate() {
                    let prediction = work.predictions[i].as_ref().expect("predicted above");
                    wheel.wheel = Wheel::correct(prediction, work.forces[i], h, self.scheme);
                }
            }
            for (i, wheel) in wheels[..n].iter_mut().enumerate() {
                wheel.contact_force = work.forces[i];
                wheel.contact_deflection = work.deflections[i];
            }
        }
        self.state.clock.advance(h, steps);
        self.state.distance = match ramp {
            None => start_distance + inputs.speed * (h * steps as f64),
            Some(_) => previous_distance,
        };
        self.state.wheels.copy_from_slice(&wheels[..n]);
        self.state.inputs = current;
        self.state.shifts = shifts;
        self.suspensions = suspensions;
        // A run that overflowed is reported, not carried on silently (the track's state has
        // moved with it, so the caller cannot continue from here). What is checked is what
        // `restore_state` checks, so that every state a successful step leaves is taken back.
        let car_finite = self.car.as_ref().is_none_or(|car| car.state().is_finite());
        for w in &wheels[..n] {
            if !(w.is_finite() && car_finite) {
                return Err(ModelError::NonFinite { time: self.time(), contact_force: w.contact_force });
            }
        }
        Ok(())
    }

    /// The force of the ballast layer under the block reported for wheel i on what is below
    /// it (the ground, or the ballast mass) [N], from the block's motion `block` (m, m/s).
    fn ballast_force(&self, i: usize, block: (f64, f64)) -> f64 {
        let (k, c) = (self.params.ballast.stiffness, self.params.ballast.damping);
        if !self.track.has_ballast_masses() {
            return k * block.0 + c * block.1;
        }
        let below = if self.params.contact.moving {
            let dof = self.track.ballast_dof(self.track.nearest_support(self.contact_position_of(i)));
            self.integrator.dof_motion(self.sided(i, dof))
        } else {
            None
        };
        let (u, v) = below.unwrap_or_else(|| self.integrator.observed_motion(self.count + i));
        k * (block.0 - u) + c * (block.1 - v)
    }

    /// The total force the track passes into the ground now (SPEC §8.2): every rail seat's
    /// lowest layer, absorbing supports included without their extra damping [N].
    pub fn ground_force(&self) -> f64 {
        if let Some(force) = self.integrator.ground_force() {
            return force;
        }
        let (u, v) = self.integrator.observed_motion(self.ground_observation);
        self.track.ground_stiffness * u + self.track.ground_damping * v
    }

    /// Each rail seat's force into the ground, from the first support of the track proper
    /// (`support[k].groundForce`) [N]; empty unless the run was built with
    /// [`Options::support_forces`].
    pub fn support_ground_forces(&self) -> Vec<f64> {
        let Some(first) = self.support_observations else { return Vec::new() };
        let supports = self.track.support_count - 2 * self.track.absorbing_bays;
        (0..supports)
            .map(|k| {
                let (u, v) = self.integrator.observed_motion(first + k);
                self.track.ground_stiffness * u + self.track.ground_damping * v
            })
            .collect()
    }

    /// Displacement [m] and velocity [m/s] of the block reported for wheel i.
    fn block_motion(&self, i: usize) -> (f64, f64) {
        if self.params.contact.moving {
            let dof = self.track.block_dof(self.track.nearest_support(self.contact_position_of(i)));
            if let Some(motion) = self.integrator.dof_motion(self.sided(i, dof)) {
                return motion;
            }
        }
        self.integrator.observed_motion(i)
    }

    /// Whether wheel 1 is off the rail now (δ ≤ 0): `outputs().wheels[0].contact_lost` without
    /// the cost of the other outputs.
    pub fn contact_lost(&self) -> bool {
        self.state.wheels[0].contact_deflection <= 0.0
    }

    /// Which wheels are off the rail now: bit i set while wheel i + 1 is in the air.
    pub fn contacts_lost(&self) -> u8 {
        self.state.wheels.iter().enumerate().fold(0, |bits, (i, w)| bits | (u8::from(w.contact_deflection <= 0.0) << i))
    }

    /// Every output of SPEC §5 (per wheel, §7.1) for the current state.
    pub fn outputs(&self) -> Outputs {
        let mut outputs = Outputs::default();
        self.write_outputs(&mut outputs);
        outputs
    }

    /// [`Self::outputs`] written over `out` (the wheels beyond N are left as they are).
    pub fn write_outputs(&self, out: &mut Outputs) {
        self.outputs_with(true, out);
        self.suspension_forces_into(&self.suspensions, out);
    }

    /// The outputs without each wheel's block displacement and ballast force (left at 0), for
    /// a caller that does not report them (WheelRail4.fmu): they are the one output that takes
    /// a pass over the track's modes per wheel, 0.59 of the 3.54 µs of a four-wheel moving step
    /// (measured, the library's step, best of 15 rounds of 1 s).
    pub fn contact_outputs(&self) -> Outputs {
        let mut outputs = Outputs::default();
        self.write_contact_outputs(&mut outputs);
        outputs
    }

    /// [`Self::contact_outputs`] written over `out` (the wheels beyond N are left as they are).
    pub fn write_contact_outputs(&self, out: &mut Outputs) {
        self.outputs_with(false, out);
        self.suspension_forces_into(&self.suspensions, out);
    }

    /// [`Self::write_contact_outputs`] with the suspension forces of the inputs `inputs` set
    /// now ([`Self::write_suspension_forces`]), each computed once: what `WheelRail4.fmu` and
    /// `WheelsetTrack.fmu` report. Measured (four moving wheelsets, fmi2GetReal of the FMU's
    /// 77 Real outputs after a step, 50 calls a step for 2000 steps, five alternating runs
    /// each), together with the FMI layer's sorted read (`fmi::instance`'s `Resolved`, about
    /// 0.2 µs of it alone): 1.13–1.80 µs a call computing each wheelset's forces twice per wheel
    /// and then again with the inputs, 0.81–1.31 µs computing them once.
    pub fn write_contact_outputs_with(&self, inputs: &Inputs, out: &mut Outputs) {
        self.outputs_with(false, out);
        self.write_suspension_forces(inputs, out);
    }

    /// Every output but the suspension forces (left as they are).
    fn outputs_with(&self, blocks: bool, outputs: &mut Outputs) {
        let s = &self.state;
        outputs.distance = s.distance;
        outputs.ground_force = self.ground_force();
        (outputs.car_body, outputs.bogies) = self.car.as_ref().map(VehicleOnWheels::body_outputs).unwrap_or_default();
        for (i, (run, out)) in s.wheels.iter().zip(outputs.wheels.iter_mut()).enumerate() {
            let (block_displacement, block_velocity) = if blocks { self.block_motion(i) } else { (0.0, 0.0) };
            out.contact_force = run.contact_force;
            out.wheel_displacement = run.wheel.displacement;
            out.rail_displacement = self.integrator.rail_displacement(i);
            out.contact_deflection = run.contact_deflection;
            out.wheel_velocity = run.wheel.velocity;
            out.block_displacement = block_displacement;
            out.ballast_force = if blocks { self.ballast_force(i, (block_displacement, block_velocity)) } else { 0.0 };
            out.irregularity = run.irregularity;
            out.contact_lost = run.contact_deflection <= 0.0;
        }
    }

    /// Wheel i's suspension force P_i [N] (its `suspensionForce` output) with the inputs
    /// `inputs` set now, before the next step: P = Q − k_r (z_w − z_b − z̄(Q)) − c_r (ż_w − ż_b)
    /// with the wheel where it is and the bogie point and loads of `inputs` (a direct
    /// feedthrough). Equal to the step's own value while the inputs are those the last step
    /// used; with the car (`vehicle.model = 2`) the car's, which ignore these inputs.
    pub fn suspension_force_with(&self, i: usize, inputs: &Inputs) -> f64 {
        if let Some(car) = &self.car {
            return car.suspension_forces()[i];
        }
        let wheel = &self.state.wheels[i].wheel;
        let n = self.count;
        let same = |a: &WheelInputs, b: &WheelInputs| {
            a.static_load == b.static_load && a.bogie_displacement == b.bogie_displacement && a.bogie_velocity == b.bogie_velocity
        };
        if (0..n).all(|j| same(&inputs.wheels[j], &self.state.inputs.wheels[j])) {
            self.suspension_force_of(i, &self.suspensions)
        } else if self.rails.is_some() {
            let mut suspensions = self.suspensions;
            for (j, suspension) in suspensions.iter_mut().enumerate().take(n) {
                *suspension = self.suspension_input(j, inputs);
            }
            self.suspension_force_of(i, &suspensions)
        } else {
            self.wheels[i].suspension_force(wheel, &self.suspension_input(i, inputs))
        }
    }

    /// Every wheel's [`Self::suspension_force_with`] into `out`, the inputs compared once and
    /// each wheelset's two sides computed together (WheelsetTrack.fmu's outputs: eight wheels
    /// called one by one compared the inputs 64 times and computed every wheelset twice).
    pub fn write_suspension_forces(&self, inputs: &Inputs, out: &mut Outputs) {
        let n = self.count;
        if self.car.is_some() {
            return self.suspension_forces_into(&self.suspensions, out);
        }
        let same = |a: &WheelInputs, b: &WheelInputs| {
            a.static_load == b.static_load && a.bogie_displacement == b.bogie_displacement && a.bogie_velocity == b.bogie_velocity
        };
        let mut fresh = self.suspensions;
        if !(0..n).all(|j| same(&inputs.wheels[j], &self.state.inputs.wheels[j])) {
            for (j, suspension) in fresh.iter_mut().enumerate().take(n) {
                *suspension = self.suspension_input(j, inputs);
            }
        }
        self.suspension_forces_into(&fresh, out);
    }

    /// Every wheel's suspension force with the wheels where they are and the suspension inputs
    /// `fresh` into `out` (the car's, which ignores them, with the car): each wheelset's two
    /// sides computed together.
    fn suspension_forces_into(&self, fresh: &[SuspensionInput; MAX_WHEELS], out: &mut Outputs) {
        let n = self.count;
        if let Some(car) = &self.car {
            for (o, force) in out.wheels.iter_mut().zip(car.suspension_forces()).take(n) {
                o.suspension_force = force;
            }
            return;
        }
        let wheels = &self.state.wheels;
        match &self.rails {
            None => {
                for i in 0..n {
                    out.wheels[i].suspension_force = self.wheels[i].suspension_force(&wheels[i].wheel, &fresh[i]);
                }
            }
            Some(rails) => {
                for (k, wheelset) in rails.wheelsets.iter().enumerate() {
                    let (l, r) = (2 * k, 2 * k + 1);
                    let [left, right] = wheelset.suspension_forces(&wheels[l].wheel, &wheels[r].wheel, (&fresh[l], &fresh[r]));
                    out.wheels[l].suspension_force = left;
                    out.wheels[r].suspension_force = right;
                }
            }
        }
    }

    /// Wheel i's suspension force [N] with the wheels where they are and the suspension inputs
    /// `suspensions`: its own spring's on one rail, its side's of its wheelset on two.
    fn suspension_force_of(&self, i: usize, suspensions: &[SuspensionInput; MAX_WHEELS]) -> f64 {
        let wheels = &self.state.wheels;
        match &self.rails {
            None => self.wheels[i].suspension_force(&wheels[i].wheel, &suspensions[i]),
            Some(rails) => {
                let (l, r) = (i & !1, i | 1);
                let forces =
                    rails.wheelsets[i / 2].suspension_forces(&wheels[l].wheel, &wheels[r].wheel, (&suspensions[l], &suspensions[r]));
                forces[i - l]
            }
        }
    }

    /// The exact partial derivatives of wheel i's suspension force P_i (see
    /// [`Self::suspension_force_with`]) now: with respect to its bogie displacement [N/m]
    /// (k_r), its bogie velocity [N·s/m] (c_r), and wheel j's static load [1]
    /// (δ_ij + k_r ∂z̄_i/∂Q_j, z̄_i = Σ_j f₀_ij Q_j + (Q_i/k_H)^{2/3}). All 0 with the car, whose
    /// suspensions do not see these inputs.
    pub fn suspension_force_partials(&self, i: usize, j: usize, inputs: &Inputs) -> SuspensionPartials {
        if self.car.is_some() {
            return SuspensionPartials::default();
        }
        let wheel = &self.wheels[i];
        let n = self.count;
        // ∂z̄_m/∂Q_j [m/N].
        let reference = |m: usize| {
            let mut r = self.static_flexibility[m * n + j];
            if m == j {
                let load = inputs.wheels[m].static_load;
                r += 2.0 / 3.0 * self.hertz_compression_of(m, load) / load;
            }
            r
        };
        if let Some(rails) = &self.rails {
            // P_i = P_s ± P_a/ρ, each half's load and reference the halves of the sides'.
            let (l, r) = (i & !1, i | 1);
            let wheelset = &rails.wheelsets[i / 2];
            let (in_l, in_r) = (f64::from(u8::from(j == l)), f64::from(u8::from(j == r)));
            let (rs, ra) = crate::vehicle::wheelset::halves(reference(l), reference(r));
            let symmetric = 0.5 * (in_l + in_r) + wheelset.symmetric.stiffness * rs;
            let antisymmetric = (0.5 * (in_l - in_r) + wheelset.antisymmetric.stiffness * ra) / wheelset.lever;
            let sign = if i == l { 1.0 } else { -1.0 };
            return SuspensionPartials {
                bogie_displacement: if i == j { wheel.stiffness } else { 0.0 },
                bogie_velocity: if i == j { wheel.damping } else { 0.0 },
                static_load: symmetric + sign * antisymmetric,
            };
        }
        let reference = reference(i);
        SuspensionPartials {
            bogie_displacement: if i == j { wheel.stiffness } else { 0.0 },
            bogie_velocity: if i == j { wheel.damping } else { 0.0 },
            static_load: f64::from(u8::from(i == j)) + wheel.stiffness * reference,
        }
    }

    /// The support whose block is reported for stationary wheel i.
    pub fn reported_support(&self, i: usize) -> usize {
        self.reported_supports[i]
    }

    /// A copy of everything that changes during the run.
    pub fn save_state(&self) -> SimulationState {
        let mut state = self.state.clone();
        state.track = self.integrator.state();
        state.car = self.car.as_ref().map(VehicleOnWheels::state);
        state
    }

    /// Continues from a saved state of a run with the same parameters and integrator.
    /// A state that does not fit is refused and nothing changes.
    pub fn restore_state(&mut self, state: &SimulationState) -> Result<(), ModelError> {
        let finite = state.wheels.iter().all(WheelRun::is_finite)
            && [state.clock.origin, state.clock.step, state.distance].iter().all(|x| x.is_finite());
        if state.wheels.len() != self.count {
            return Err(ModelError::State { reason: format!("the state has {} wheels, the model {}", state.wheels.len(), self.count) });
        }
        if !finite || state.inputs.validate(self.count).is_err() {
            return Err(ModelError::State { reason: "non-finite or out-of-range values".into() });
        }
        let spacing = self.track.support_spacing;
        let x = self.origins[0] + state.distance - state.shifts as f64 * spacing;
        if self.params.contact.moving && !(self.contact_range_start <= x && x <= self.contact_range_end) {
            return Err(ModelError::State { reason: "the moving contact lies outside its bay".into() });
        }
        match (&self.car, &state.car) {
            (None, None) => {}
            (Some(car), Some(saved)) => {
                if !saved.is_finite() {
                    return Err(ModelError::State { reason: "the car's state is not finite".into() });
                }
                if matches!(car, VehicleOnWheels::Car(_)) != matches!(saved, VehicleOnWheelsState::Car(_)) {
                    return Err(ModelError::State { reason: "the state is of the other vehicle (half coach or whole coach)".into() });
                }
            }
            (Some(_), None) => {
                return Err(ModelError::State { reason: "the state has no car; the model has one (vehicle.model = 2)".into() })
            }
            (None, Some(_)) => {
                return Err(ModelError::State { reason: "the state has a car; the model has none (vehicle.model = 1)".into() })
            }
        }
        self.integrator.set_state(&state.track)?;
        if let (Some(car), Some(saved)) = (self.car.as_mut(), &state.car) {
            car.set_state(saved).expect("checked finite and of this vehicle above");
        }
        if self.params.contact.moving {
            let moved: Vec<PointVector> =
                self.origins.iter().map(|o| self.track.point_vector(o + state.distance - state.shifts as f64 * spacing)).collect();
            self.integrator.set_contacts(&moved);
        }
        self.state = state.clone();
        self.refresh_suspensions();
        Ok(())
    }

    /// Back to static equilibrium at t = 0 under `inputs` (refused as at construction when
    /// it is not finite, and the run then cannot go on).
    pub fn reset(&mut self, inputs: &Inputs) -> Result<(), ModelError> {
        inputs.validate(self.count)?;
        self.set_static(inputs)
    }
}

/// The root of the increasing `residual` between `low` (< 0) and `high` (≥ 0), to the last bit.
fn bisect(residual: impl Fn(f64) -> f64, mut low: f64, mut high: f64) -> f64 {
    for _ in 0..200 {
        let mid = 0.5 * (low + high);
        if mid <= low || mid >= high {
            break;
        }
        if residual(mid) < 0.0 {
            low = mid;
        } else {
            high = mid;
        }
    }
    0.5 * (low + high)
}

/// Wheel i's mass and primary suspension.
fn wheels_of(params: &Parameters, i: usize) -> Wheel {
    let w = params.wheel_values(i);
    Wheel { mass: w.mass, stiffness: w.suspension_stiffness, damping: w.suspension_damping }
}

/// The car's static wheel loads Q_i [N]: the coach's share of car body and bogie frames by the
/// lever rule ([`static_wheel_loads`] with no wheel mass) plus wheel i's own weight m_w,i g.
/// With the defaults, 9.81 × (311 + 700 + 5 220.25) = 61 128.5625 N on every wheel.
pub fn car_static_loads(params: &Parameters) -> [f64; CAR_WHEELS] {
    let bodies = static_wheel_loads(&params.vehicle.car, 0.0);
    std::array::from_fn(|i| bodies[i] + params.wheel_values(i).mass * params.vehicle.car.gravity)
}
