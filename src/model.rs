//! The whole system: parameters → static equilibrium → steps.
//!
//! [`Simulation`] couples the linear track (condensed to the contact point), the wheel on its
//! primary suspension and the Hertz contact, which is solved exactly in every internal step.

use serde::{Deserialize, Serialize};

use crate::contact::{hertz_compression, solve_contact};
use crate::continuous::{ContinuousState, ContinuousTrack};
use crate::error::{ModelError, ParameterError};
use crate::flat::WheelFlat;
use crate::io::{Inputs, Outputs};
use crate::modal::{ModalNewmark, ModalState};
use crate::newmark::{ContactBay, Newmark, PhysicalState, SparseNewmark};
use crate::params::{Parameters, TrackModel};
use crate::track::Track;
use crate::wheel::{SuspensionInput, Wheel, WheelState};

/// Largest number of internal steps one call to [`Simulation::advance`] may take.
pub const MAX_STEPS_PER_CALL: u64 = 100_000_000;

/// How a run is computed (not physics: every choice gives the same results to round-off
/// or truncation level, which the tests measure).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Options {
    /// Which integrator advances the track.
    pub integrator: Integrator,
    /// Moving contact: number of bays, from the central one on, the contact crosses before
    /// the track window shifts back by one bay (1 in normal use; more lets a test run a long
    /// track with no shifting at all).
    pub contact_bays: usize,
}

/// Which integrator advances the track.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum Integrator {
    /// Modal for average acceleration (γ = ½, β = ¼), sparse otherwise.
    Auto,
    /// Sparse-Cholesky Newmark (the reference; any γ, β).
    Sparse,
    /// Modal trapezoidal (average acceleration only).
    Modal,
    /// Convolution with the impulse response: the continuous track's (`track.model` = 2), which
    /// uses it whatever integrator is asked for.
    Convolution,
}

#[derive(Debug)]
enum TrackSolver {
    Sparse(Box<SparseNewmark>),
    Modal(Box<ModalNewmark>),
    Continuous(Box<ContinuousTrack>),
}

/// Time counted in whole steps: t = origin + steps·step, so it never drifts [s].
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Clock {
    /// Time at which the current step size took over [s].
    pub origin: f64,
    /// Current internal step size [s] (0 before the first step).
    pub step: f64,
    /// Internal steps of this size since `origin`.
    pub steps: u64,
    /// Internal steps taken in all.
    pub total_steps: u64,
}

impl Clock {
    /// Current time [s].
    pub fn time(&self) -> f64 {
        self.origin + self.steps as f64 * self.step
    }

    fn advance(&mut self, step: f64, steps: u64) {
        if step.to_bits() != self.step.to_bits() {
            self.origin = self.time();
            self.step = step;
            self.steps = 0;
        }
        self.steps += steps;
        self.total_steps += steps;
    }
}

/// The track part of a saved state.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub enum TrackState {
    Physical(PhysicalState),
    Modal(ModalState),
    Continuous(ContinuousState),
}

/// Everything that changes during a run: enough to continue it bit for bit.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SimulationState {
    pub clock: Clock,
    pub wheel: WheelState,
    /// Contact force F_c [N].
    pub contact_force: f64,
    /// Hertz deflection δ [m].
    pub contact_deflection: f64,
    /// Rolled distance s [m].
    pub distance: f64,
    /// Irregularity at the contact, ε + r [m].
    pub irregularity: f64,
    /// Inputs of the last step (or of the start).
    pub inputs: Inputs,
    /// Moving contact: bays the track window has shifted by so far.
    pub shifts: u64,
    pub track: TrackState,
}

/// One run of the wheel–rail model.
#[derive(Debug)]
pub struct Simulation {
    params: Parameters,
    track: Track,
    solver: TrackSolver,
    scheme: Newmark,
    wheel: Wheel,
    flat: WheelFlat,
    /// Static flexibility of the track at the contact f₀ [m/N].
    static_flexibility: f64,
    /// Support whose block is reported.
    reported_support: usize,
    /// Moving contact: the window shifts when the contact reaches this position [m].
    contact_range_end: f64,
    state: SimulationState,
}

impl Simulation {
    /// A run in static equilibrium under `inputs.static_load`, with the default integrator.
    pub fn new(params: &Parameters, inputs: &Inputs) -> Result<Self, ModelError> {
        Self::with_integrator(params, inputs, Integrator::Auto)
    }

    /// A run in static equilibrium with a chosen integrator.
    pub fn with_integrator(params: &Parameters, inputs: &Inputs, integrator: Integrator) -> Result<Self, ModelError> {
        Self::with_options(params, inputs, Options { integrator, contact_bays: 1 })
    }

    /// A run in static equilibrium with chosen [`Options`].
    pub fn with_options(params: &Parameters, inputs: &Inputs, options: Options) -> Result<Self, ModelError> {
        let Options { integrator, contact_bays } = options;
        params.validate()?;
        inputs.validate()?;
        let scheme = Newmark { gamma: params.solver.newmark_gamma, beta: params.solver.newmark_beta };
        let track = Track::new(params);
        let x_contact = track.contact_position(params.contact.position);
        let contact = track.point_vector(x_contact);
        let reported_support = track.nearest_support(x_contact);
        let block_dof = track.block_dof(reported_support);
        let moving = params.contact.moving;
        let use_modal = match integrator {
            Integrator::Auto => scheme.is_average_acceleration() && !moving,
            Integrator::Modal if moving => {
                return Err(ParameterError::Unsupported {
                    name: "contact.moving",
                    value: 1.0,
                    reason: "the modal integrator is for a stationary contact; the moving contact uses the sparse one".into(),
                }
                .into());
            }
            Integrator::Modal => {
                if !scheme.is_average_acceleration() {
                    return Err(ParameterError::Unsupported {
                        name: "solver.newmarkBeta",
                        value: params.solver.newmark_beta,
                        reason: "the modal integrator needs average acceleration (gamma 1/2, beta 1/4)".into(),
                    }
                    .into());
                }
                true
            }
            Integrator::Sparse => false,
            Integrator::Convolution if params.track.model == TrackModel::Discrete => {
                return Err(ParameterError::Unsupported {
                    name: "track.model",
                    value: 1.0,
                    reason: "the convolution integrator is the continuous track's (track.model = 2)".into(),
                }
                .into());
            }
            Integrator::Convolution => false,
        };
        let solver = if params.track.model == TrackModel::Continuous {
            TrackSolver::Continuous(Box::new(ContinuousTrack::new(params)?))
        } else if use_modal {
            TrackSolver::Modal(Box::new(ModalNewmark::new(&track, &contact, &[block_dof])?))
        } else {
            let mut sparse = SparseNewmark::new(&track, contact, scheme)?;
            if moving {
                let left = track.support_node(track.central_support());
                let bays = contact_bays.clamp(1, track.support_count - 1 - track.central_support());
                sparse.allow_moving_contact(ContactBay {
                    first_dof: 2 * left,
                    count: 2 * (bays * track.elements_per_bay + 1),
                    shift_dofs: 2 * track.elements_per_bay,
                    first_block: track.block_dof(0),
                })?;
            }
            TrackSolver::Sparse(Box::new(sparse))
        };
        let static_flexibility = match &solver {
            TrackSolver::Sparse(s) => s.static_flexibility(),
            TrackSolver::Modal(m) => m.static_flexibility(),
            TrackSolver::Continuous(c) => c.static_flexibility(),
        };
        let wheel = Wheel { mass: params.wheel.mass, stiffness: params.suspension.stiffness, damping: params.suspension.damping };
        let flat = WheelFlat::new(params);
        let placeholder = SimulationState {
            clock: Clock { origin: 0.0, step: 0.0, steps: 0, total_steps: 0 },
            wheel: WheelState::default(),
            contact_force: 0.0,
            contact_deflection: 0.0,
            distance: 0.0,
            irregularity: 0.0,
            inputs: *inputs,
            shifts: 0,
            track: TrackState::Physical(PhysicalState { displacement: vec![], velocity: vec![], acceleration: vec![] }),
        };
        let mut simulation = Self {
            params: *params,
            track,
            solver,
            scheme,
            wheel,
            flat,
            static_flexibility,
            reported_support,
            contact_range_end: 0.0,
            state: placeholder,
        };
        let bays = contact_bays.clamp(1, simulation.track.support_count - 1 - simulation.track.central_support());
        simulation.contact_range_end = simulation.track.support_position(simulation.track.central_support() + bays);
        simulation.set_static(inputs);
        Ok(simulation)
    }

    /// Static equilibrium under `inputs` at t = 0, s = 0.
    fn set_static(&mut self, inputs: &Inputs) {
        let start = self.track.point_vector(self.contact_origin());
        if let TrackSolver::Sparse(s) = &mut self.solver {
            if self.params.contact.moving {
                s.set_contact(start);
            }
        }
        let irregularity = self.flat.irregularity(0.0) + inputs.rail_irregularity;
        let load = self.static_contact_force(inputs, irregularity);
        match &mut self.solver {
            TrackSolver::Sparse(s) => s.set_static(load),
            TrackSolver::Modal(m) => m.set_static(load),
            TrackSolver::Continuous(c) => c.set_static(load),
        }
        let hertz = self.params.contact.hertz_constant;
        let rail = self.rail_displacement();
        let wheel = if load > 0.0 {
            rail + hertz_compression(hertz, load) + irregularity
        } else {
            // In the air: hanging on the suspension, P = 0.
            let reference = self.suspension_reference(inputs.static_load);
            inputs.bogie_displacement + reference + inputs.static_load / self.params.suspension.stiffness.max(f64::MIN_POSITIVE)
        };
        self.state.clock = Clock { origin: 0.0, step: 0.0, steps: 0, total_steps: 0 };
        self.state.wheel = WheelState { displacement: wheel, velocity: 0.0, acceleration: 0.0 };
        self.state.contact_force = load;
        self.state.contact_deflection = wheel - rail - irregularity;
        self.state.distance = 0.0;
        self.state.irregularity = irregularity;
        self.state.inputs = *inputs;
        self.state.shifts = 0;
        self.state.track = self.track_state();
    }

    /// Contact force of the static equilibrium under `inputs` [N]: with the bogie at z_b and an
    /// irregularity ε + r under the wheel at the start, the force F balances the suspension,
    /// F = Q − k_r (f₀(F − Q) + (F/k_H)^{2/3} − (Q/k_H)^{2/3} + ε + r − z_b); with z_b = ε + r = 0
    /// it is Q exactly. The left side minus the right is increasing in F, so bisection on a
    /// bracket finds it; 0 when even F = 0 leaves the wheel clear of the rail.
    fn static_contact_force(&self, inputs: &Inputs, irregularity: f64) -> f64 {
        let load = inputs.static_load;
        let offset = irregularity - inputs.bogie_displacement;
        if offset == 0.0 {
            return load;
        }
        let hertz = self.params.contact.hertz_constant;
        let k = self.params.suspension.stiffness;
        let f0 = self.static_flexibility;
        let residual = |f: f64| f - load + k * (f0 * (f - load) + hertz_compression(hertz, f) - hertz_compression(hertz, load) + offset);
        if residual(0.0) >= 0.0 {
            return 0.0;
        }
        let mut high = load.max(1.0);
        while residual(high) < 0.0 {
            high *= 2.0;
        }
        let mut low = 0.0;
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

    /// Contact position at the start, x_c(0) [m] along the track window.
    fn contact_origin(&self) -> f64 {
        self.track.contact_position(self.params.contact.position)
    }

    /// Contact position now [m] along the track window: x_c(0) + s − shifts·a for a moving
    /// contact, x_c(0) for a stationary one.
    pub fn contact_position(&self) -> f64 {
        let origin = self.contact_origin();
        if self.params.contact.moving {
            origin + self.state.distance - self.state.shifts as f64 * self.track.support_spacing
        } else {
            origin
        }
    }

    /// The parameters of this run.
    pub fn parameters(&self) -> &Parameters {
        &self.params
    }

    /// The assembled track.
    pub fn track(&self) -> &Track {
        &self.track
    }

    /// Static flexibility of the track at the contact f₀ [m/N].
    pub fn static_flexibility(&self) -> f64 {
        self.static_flexibility
    }

    /// Suspension reference z̄(Q) = Q f₀ + (Q/k_H)^{2/3} [m].
    pub fn suspension_reference(&self, load: f64) -> f64 {
        load * self.static_flexibility + hertz_compression(self.params.contact.hertz_constant, load)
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

    /// Which integrator runs, and how many modes (modal) or DOFs (sparse) it advances.
    pub fn integrator(&self) -> (Integrator, usize) {
        match &self.solver {
            TrackSolver::Sparse(_) => (Integrator::Sparse, self.track.dof_count()),
            TrackSolver::Modal(m) => (Integrator::Modal, m.mode_count()),
            TrackSolver::Continuous(c) => (Integrator::Convolution, c.tap_count()),
        }
    }

    /// Factorisations made so far (one per distinct internal step size).
    pub fn factorisations(&self) -> usize {
        match &self.solver {
            TrackSolver::Sparse(s) => s.factorisations(),
            TrackSolver::Modal(m) => m.factorisations(),
            TrackSolver::Continuous(c) => c.factorisations(),
        }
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
        if !interval.is_finite() || interval <= 0.0 {
            return Err(ModelError::BadInterval { interval });
        }
        let time_step = self.params.solver.time_step;
        let ratio = interval / time_step;
        let nearest = ratio.round().max(1.0);
        let slack = 8.0 * f64::EPSILON * (self.time().abs() + interval);
        let (steps, snapped) = if (interval - nearest * time_step).abs() <= slack {
            (nearest, true)
        } else {
            // A ratio within round-off of an integer is that integer (H = 3Δt is 3 steps).
            ((ratio * (1.0 - 4.0 * f64::EPSILON)).ceil().max(1.0), false)
        };
        if steps > MAX_STEPS_PER_CALL as f64 {
            return Err(ModelError::TooManySteps { interval, steps, max: MAX_STEPS_PER_CALL });
        }
        let steps = steps as u64;
        Ok((steps, if snapped { time_step } else { interval / steps as f64 }))
    }

    /// Advances the run by the communication interval `interval` [s] with `inputs` held
    /// constant. A bad input or interval is refused before anything changes; a run that
    /// becomes non-finite returns [`ModelError::NonFinite`] after the step (it cannot go on).
    pub fn advance(&mut self, interval: f64, inputs: &Inputs) -> Result<(), ModelError> {
        inputs.validate()?;
        let (steps, h) = self.substeps(interval)?;
        match &mut self.solver {
            TrackSolver::Sparse(s) => s.prepare(h)?,
            TrackSolver::Modal(m) => m.prepare(h)?,
            TrackSolver::Continuous(c) => c.prepare(h)?,
        }
        let suspension = SuspensionInput {
            load: inputs.static_load,
            reference: self.suspension_reference(inputs.static_load),
            bogie_displacement: inputs.bogie_displacement,
            bogie_velocity: inputs.bogie_velocity,
        };
        let hertz = self.params.contact.hertz_constant;
        let start_distance = self.state.distance;
        let mut force = self.state.contact_force;
        let mut deflection = self.state.contact_deflection;
        let mut wheel = self.state.wheel;
        let mut irregularity = self.state.irregularity;
        let moving = self.params.contact.moving;
        let origin = self.contact_origin();
        let spacing = self.track.support_spacing;
        let bay_end = self.contact_range_end;
        let mut shifts = self.state.shifts;
        for k in 1..=steps {
            let distance = start_distance + inputs.speed * (h * k as f64);
            irregularity = self.flat.irregularity(distance) + inputs.rail_irregularity;
            if moving {
                if let TrackSolver::Sparse(s) = &mut self.solver {
                    let mut x = origin + distance - shifts as f64 * spacing;
                    while x >= bay_end {
                        // The state is at the start of this step: its load sits at the previous
                        // position, which moves one bay back with the window.
                        let previous = distance - inputs.speed * h;
                        let back = origin + previous - (shifts + 1) as f64 * spacing;
                        s.shift_one_bay(force, &self.track.point_vector(back));
                        shifts += 1;
                        x = origin + distance - shifts as f64 * spacing;
                    }
                    s.set_contact(self.track.point_vector(x));
                }
            }
            let prediction = self.wheel.predict(&wheel, &suspension, h, self.scheme);
            let (rail_free, rail_flexibility) = match &mut self.solver {
                TrackSolver::Sparse(s) => s.predict(),
                TrackSolver::Modal(m) => m.predict(force),
                TrackSolver::Continuous(c) => c.predict(force),
            };
            let free = prediction.free - rail_free - irregularity;
            let flexibility = prediction.flexibility + rail_flexibility;
            (force, deflection) = solve_contact(hertz, free, flexibility, deflection);
            match &mut self.solver {
                TrackSolver::Sparse(s) => s.correct(force),
                TrackSolver::Modal(m) => m.correct(force),
                TrackSolver::Continuous(c) => c.correct(force),
            }
            wheel = Wheel::correct(&prediction, force, h, self.scheme);
        }
        self.state.clock.advance(h, steps);
        self.state.distance = start_distance + inputs.speed * (h * steps as f64);
        self.state.wheel = wheel;
        self.state.contact_force = force;
        self.state.contact_deflection = deflection;
        self.state.irregularity = irregularity;
        self.state.inputs = *inputs;
        self.state.shifts = shifts;
        // A run that overflowed is reported, not carried on silently (the track's state has
        // moved with it, so the caller cannot continue from here).
        if !(force.is_finite() && deflection.is_finite() && wheel.displacement.is_finite() && wheel.velocity.is_finite()) {
            return Err(ModelError::NonFinite { time: self.time(), contact_force: force });
        }
        Ok(())
    }

    /// Rail displacement under the wheel [m].
    fn rail_displacement(&self) -> f64 {
        match &self.solver {
            TrackSolver::Sparse(s) => s.contact().dot(&s.state().displacement),
            TrackSolver::Modal(m) => m.contact_displacement(),
            TrackSolver::Continuous(c) => c.contact_displacement(),
        }
    }

    /// Displacement [m] and velocity [m/s] of the reported block.
    fn block_motion(&self) -> (f64, f64) {
        match &self.solver {
            TrackSolver::Sparse(s) => {
                let support =
                    if self.params.contact.moving { self.track.nearest_support(self.contact_position()) } else { self.reported_support };
                let dof = self.track.block_dof(support);
                (s.state().displacement[dof], s.state().velocity[dof])
            }
            TrackSolver::Modal(m) => m.observed(0),
            // The block layer directly under the wheel (see crate::continuous).
            TrackSolver::Continuous(c) => c.block_motion(),
        }
    }

    /// Whether the wheel is off the rail now (δ ≤ 0): `outputs().contact_lost` without the
    /// cost of the other outputs.
    pub fn contact_lost(&self) -> bool {
        self.state.contact_deflection <= 0.0
    }

    /// Every output of SPEC §5 for the current state.
    pub fn outputs(&self) -> Outputs {
        let s = &self.state;
        let inputs = &s.inputs;
        let suspension = SuspensionInput {
            load: inputs.static_load,
            reference: self.suspension_reference(inputs.static_load),
            bogie_displacement: inputs.bogie_displacement,
            bogie_velocity: inputs.bogie_velocity,
        };
        let (block_displacement, block_velocity) = self.block_motion();
        Outputs {
            contact_force: s.contact_force,
            wheel_displacement: s.wheel.displacement,
            rail_displacement: self.rail_displacement(),
            contact_deflection: s.contact_deflection,
            wheel_velocity: s.wheel.velocity,
            suspension_force: self.wheel.suspension_force(&s.wheel, &suspension),
            block_displacement,
            ballast_force: self.params.ballast.stiffness * block_displacement + self.params.ballast.damping * block_velocity,
            irregularity: s.irregularity,
            distance: s.distance,
            contact_lost: self.contact_lost(),
        }
    }

    fn track_state(&self) -> TrackState {
        match &self.solver {
            TrackSolver::Sparse(s) => TrackState::Physical(s.state().clone()),
            TrackSolver::Modal(m) => TrackState::Modal(m.state().clone()),
            TrackSolver::Continuous(c) => TrackState::Continuous(c.state()),
        }
    }

    /// A copy of everything that changes during the run.
    pub fn save_state(&self) -> SimulationState {
        let mut state = self.state.clone();
        state.track = self.track_state();
        state
    }

    /// Continues from a saved state of a run with the same parameters and integrator.
    /// A state that does not fit is refused and nothing changes.
    pub fn restore_state(&mut self, state: &SimulationState) -> Result<(), ModelError> {
        let finite = [
            state.clock.origin,
            state.clock.step,
            state.wheel.displacement,
            state.wheel.velocity,
            state.wheel.acceleration,
            state.contact_force,
            state.contact_deflection,
            state.distance,
            state.irregularity,
        ]
        .iter()
        .all(|x| x.is_finite());
        if !finite || state.inputs.validate().is_err() {
            return Err(ModelError::State { reason: "non-finite or out-of-range values".into() });
        }
        let x = self.contact_origin() + state.distance - state.shifts as f64 * self.track.support_spacing;
        if self.params.contact.moving && !(self.track.support_position(self.track.central_support()) <= x && x <= self.contact_range_end) {
            return Err(ModelError::State { reason: "the moving contact lies outside its bay".into() });
        }
        let moved = self.track.point_vector(x);
        match (&mut self.solver, &state.track) {
            (TrackSolver::Sparse(s), TrackState::Physical(p)) => {
                s.set_state(p)?;
                if self.params.contact.moving {
                    s.set_contact(moved);
                }
            }
            (TrackSolver::Modal(m), TrackState::Modal(q)) => m.set_state(q)?,
            (TrackSolver::Continuous(c), TrackState::Continuous(q)) => c.set_state(q)?,
            _ => return Err(ModelError::State { reason: "the state is of another integrator".into() }),
        }
        self.state = state.clone();
        Ok(())
    }

    /// Back to static equilibrium at t = 0 under `inputs`.
    pub fn reset(&mut self, inputs: &Inputs) -> Result<(), ModelError> {
        inputs.validate()?;
        self.set_static(inputs);
        Ok(())
    }
}
