//! The one body stepper of both co-simulated coaches: N body DOFs (the half coach's six, the
//! whole coach's nine) driven at W bogie points (four wheels, or eight: four wheelsets × two
//! sides) by the primary suspension forces, with the interface Jacobian of SPEC §10, inputs
//! ramped through a communication step and exact output rates.
//!
//! Pure physics, no FMI. The half coach ([`super::VehicleBodies`], [`super::CoachRun`]) and the
//! whole coach ([`super::coach::WholeCoachBodies`], [`super::coach::WholeCoachRun`]) are this
//! code at their sizes; each only builds its matrices ([`BodyMatrices`]) and names its outputs.
//!
//! # The equations
//!
//! M ẍ + C ẋ + K x = B (Q − P): x [m, rad] the body coordinates from static equilibrium, Q_k [N]
//! the static wheel loads, P_k [N] the wheel models' suspension forces (downward on wheel k), B
//! the bogie-point matrix (N×W) whose transpose gives the bogie points' displacements Bᵀx [m].
//! With the interface Jacobian k_c, c_c [N/m, N·s/m] per bogie point the force inside a
//! communication step is P(t) = P_n + k_c (z_bp(t) − z_bp,a) + c_c (ż_bp(t) − ż_bp,a), anchored
//! at the bogie motion (z_bp,a, ż_bp,a) that P_n was computed from, integrated implicitly: the
//! step's matrices are K + B K_c Bᵀ and C + B C_c Bᵀ.
//!
//! # Time integration
//!
//! Newmark (γ, β) in acceleration form, the loads at the end of each step: S ẍ_{n+1} =
//! B g_{n+1} − C ṽ − K x̃ with S = M + γhC + βh²K. Per distinct h, S is factorised once and S⁻¹B,
//! S⁻¹C, S⁻¹K kept ([`Gains`]), so a step is three small mat-vecs and allocates nothing.

use nalgebra::{Cholesky, SMatrix, SVector};
use serde::{Deserialize, Serialize};

use crate::clock::{substeps, Clock};
use crate::error::{InputError, ModelError, ParameterError};
use crate::integrators::newmark::{Newmark, StepCache};
use crate::params::non_negative;
use crate::params::vehicle::WHEELS;

use super::BODY_DOFS;

// --- the body matrices --------------------------------------------------------------------

/// The N-DOF body system M ẍ + C ẋ + K x = B f, with f_k [N] the downward forces at the W bogie
/// points. Rows and columns carry the units of x (m or rad), so an entry of K is in N/m, N/rad
/// or N·m/rad, of C likewise per second, of M in kg or kg·m².
#[derive(Debug, Clone, PartialEq)]
pub struct BodyMatrices<const N: usize, const W: usize> {
    /// Mass matrix M (diagonal) [kg, kg·m²].
    pub mass: SMatrix<f64, N, N>,
    /// Damping matrix C of the secondary suspension [N·s/m, N·s/rad, N·m·s/rad].
    pub damping: SMatrix<f64, N, N>,
    /// Stiffness matrix K of the secondary suspension [N/m, N/rad, N·m/rad].
    pub stiffness: SMatrix<f64, N, N>,
    /// Bogie-point matrix B (N×W) [1 or m]: B f are the generalized forces [N, N·m] of downward
    /// forces f [N] at the bogie points, and Bᵀ x the displacements [m] of those points.
    pub wheel_points: SMatrix<f64, N, W>,
}

impl<const N: usize, const W: usize> BodyMatrices<N, W> {
    /// Displacements (or velocities, accelerations) of the bogie points, Bᵀ x [m] (m/s, m/s²).
    pub fn bogie_points(&self, x: &SVector<f64, N>) -> [f64; W] {
        (self.wheel_points.transpose() * x).into()
    }

    /// Kinetic plus secondary-suspension strain energy ½ẋᵀMẋ + ½xᵀKx [J] of a body state
    /// (displacement x, velocity ẋ).
    pub fn energy(&self, x: &SVector<f64, N>, velocity: &SVector<f64, N>) -> f64 {
        0.5 * velocity.dot(&(self.mass * velocity)) + 0.5 * x.dot(&(self.stiffness * x))
    }
}

// --- Newmark in acceleration form ----------------------------------------------------------

/// Newmark's correction of a step of h [s] from the predictors x̃, ṽ and the end-of-step
/// acceleration ẍ: x = x̃ + βh² ẍ, ẋ = ṽ + γh ẍ.
pub(super) fn corrected<const N: usize>(
    predicted: (SVector<f64, N>, SVector<f64, N>),
    acceleration: &SVector<f64, N>,
    h: f64,
    scheme: Newmark,
) -> (SVector<f64, N>, SVector<f64, N>) {
    let (x, v) = predicted;
    (x + acceleration * (scheme.beta * h * h), v + acceleration * (scheme.gamma * h))
}

/// Newmark predictors of a step of size h [s]: x̃ = x + h ẋ + h²(½ − β) ẍ, ṽ = ẋ + h(1 − γ) ẍ.
pub(super) fn predictors<const N: usize>(
    x: &SVector<f64, N>,
    velocity: &SVector<f64, N>,
    acceleration: &SVector<f64, N>,
    h: f64,
    scheme: Newmark,
) -> (SVector<f64, N>, SVector<f64, N>) {
    (x + velocity * h + acceleration * (h * h * (0.5 - scheme.beta)), velocity + acceleration * (h * (1.0 - scheme.gamma)))
}

/// One step size's Newmark map of M ü + C u̇ + K u = L g (L: N×W, loads g held over the step):
/// the end-of-step acceleration is ü = S⁻¹L g − S⁻¹C ṽ − S⁻¹K ũ with S = M + γhC + βh²K,
/// the three matrices formed once (Cholesky solves of S) so that a step is three mat-vecs.
#[derive(Debug, Clone)]
pub(super) struct Gains<const N: usize, const W: usize> {
    /// Step size h [s].
    pub(super) h: f64,
    /// S⁻¹L [1/kg, 1/(kg·m)].
    pub(super) load: SMatrix<f64, N, W>,
    /// S⁻¹C [1/s].
    pub(super) damping: SMatrix<f64, N, N>,
    /// S⁻¹K [1/s²].
    pub(super) stiffness: SMatrix<f64, N, N>,
}

impl<const N: usize, const W: usize> Gains<N, W> {
    pub(super) fn new(
        mass: &SMatrix<f64, N, N>,
        damping: &SMatrix<f64, N, N>,
        stiffness: &SMatrix<f64, N, N>,
        load: &SMatrix<f64, N, W>,
        h: f64,
        scheme: Newmark,
    ) -> Result<Self, ModelError> {
        let matrix = mass + damping * (scheme.gamma * h) + stiffness * (scheme.beta * h * h);
        let effective = Cholesky::new(matrix).ok_or(ModelError::Factorisation { time_step: h })?;
        let gains = Self { h, load: effective.solve(load), damping: effective.solve(damping), stiffness: effective.solve(stiffness) };
        if gains.load.iter().chain(gains.damping.iter()).chain(gains.stiffness.iter()).all(|g| g.is_finite()) {
            Ok(gains)
        } else {
            Err(ModelError::Factorisation { time_step: h })
        }
    }

    /// End-of-step acceleration under the loads `g` from the predictors ũ, ṽ.
    pub(super) fn acceleration(&self, g: &SVector<f64, W>, displacement: &SVector<f64, N>, velocity: &SVector<f64, N>) -> SVector<f64, N> {
        self.load * g - self.damping * velocity - self.stiffness * displacement
    }
}

pub(super) fn check_step(h: f64) -> Result<(), ModelError> {
    if h.is_finite() && h > 0.0 {
        Ok(())
    } else {
        Err(ModelError::BadInterval { interval: h })
    }
}

pub(super) fn all_finite(values: &[f64]) -> bool {
    values.iter().all(|v| v.is_finite())
}

// --- what the stepper names, couples and saves ----------------------------------------------

/// The FMI names of the per-bogie-point quantities, for the messages that name a refused value
/// (`wheel[i].suspensionForce` for the half coach, `wheelset[i].left.suspensionForce` … for the
/// whole coach).
#[derive(Debug)]
pub struct PointNames<const W: usize> {
    /// The suspension-force inputs P_k [N].
    pub suspension_force: [&'static str; W],
    /// The interface Jacobian's stiffness k_c,k [N/m].
    pub coupling_stiffness: [&'static str; W],
    /// The interface Jacobian's damping c_c,k [N·s/m].
    pub coupling_damping: [&'static str; W],
}

/// The interface Jacobian of SPEC §10 at the W bogie points: ∂P_k/∂z_bp,k and ∂P_k/∂ż_bp,k of
/// the wheel model's suspension forces (FMI `wheel[i].couplingStiffness` /
/// `wheel[i].couplingDamping` of the half coach, `wheelset[i].left.coupling*` … of the whole
/// coach). 0 (the default) is plain Jacobi coupling; the paper's primary suspension k_r, c_r is
/// what the track FMUs report (`fmi2GetDirectionalDerivative`).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "camelCase", default, bound(serialize = "[f64; W]: Serialize", deserialize = "[f64; W]: Deserialize<'de>"))]
pub struct Couplings<const W: usize = WHEELS> {
    /// k_c,k [N/m], bogie point 1 … W.
    pub stiffness: [f64; W],
    /// c_c,k [N·s/m], bogie point 1 … W.
    pub damping: [f64; W],
}

impl<const W: usize> Default for Couplings<W> {
    fn default() -> Self {
        Self { stiffness: [0.0; W], damping: [0.0; W] }
    }
}

impl<const W: usize> Couplings<W> {
    /// Refuses a negative or non-finite value, naming it by `names`.
    pub fn validate_named(&self, names: &PointNames<W>) -> Result<(), ParameterError> {
        for k in 0..W {
            non_negative(names.coupling_stiffness[k], self.stiffness[k])?;
            non_negative(names.coupling_damping[k], self.damping[k])?;
        }
        Ok(())
    }

    /// Whether every value is 0 (plain Jacobi).
    pub fn is_zero(&self) -> bool {
        self.stiffness.iter().chain(&self.damping).all(|&v| v == 0.0)
    }
}

/// Where a coupled communication step starts: the bogie points' displacement z_bp,n [m] and
/// velocity ż_bp,n [m/s].
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "camelCase", bound(serialize = "[f64; W]: Serialize", deserialize = "[f64; W]: Deserialize<'de>"))]
pub struct Anchor<const W: usize = WHEELS> {
    /// z_bp,n [m].
    pub displacement: [f64; W],
    /// ż_bp,n [m/s].
    pub velocity: [f64; W],
}

impl<const W: usize> Default for Anchor<W> {
    fn default() -> Self {
        Self { displacement: [0.0; W], velocity: [0.0; W] }
    }
}

/// The saved motion of N body DOFs (FMU state), from static equilibrium.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "camelCase", bound(serialize = "[f64; N]: Serialize", deserialize = "[f64; N]: Deserialize<'de>"))]
pub struct BodiesState<const N: usize = BODY_DOFS> {
    /// x [m, rad], in the body DOF order of the coach (the half coach: [z_car, θ_car, z_bogie1,
    /// θ_bogie1, z_bogie2, θ_bogie2]; the whole coach: [`super::coach`]'s).
    pub displacement: [f64; N],
    /// ẋ [m/s, rad/s].
    pub velocity: [f64; N],
    /// ẍ [m/s², rad/s²].
    pub acceleration: [f64; N],
}

impl<const N: usize> Default for BodiesState<N> {
    fn default() -> Self {
        Self { displacement: [0.0; N], velocity: [0.0; N], acceleration: [0.0; N] }
    }
}

impl<const N: usize> BodiesState<N> {
    /// Whether every coordinate and rate is finite.
    pub fn is_finite(&self) -> bool {
        all_finite(&self.displacement) && all_finite(&self.velocity) && all_finite(&self.acceleration)
    }
}

// --- the stepper ----------------------------------------------------------------------------

/// The bodies driven by the W suspension forces: each [`step`](Self::step) integrates
/// M ẍ + C ẋ + K x = B (Q − P) over h with Newmark, the suspension forces P_k [N] held over the
/// step (taken as the end-of-step load); [`step_coupled`](Self::step_coupled) adds the
/// interface Jacobian.
#[derive(Debug, Clone)]
pub struct BodyStepper<const N: usize, const W: usize> {
    bodies: BodyMatrices<N, W>,
    names: &'static PointNames<W>,
    /// The interface Jacobian at the bogie points, or None for plain Jacobi (held forces).
    coupling: Option<Couplings<W>>,
    /// K + B K_c Bᵀ and C + B C_c Bᵀ: the matrices a coupled step integrates (the bodies' own
    /// without coupling).
    step_stiffness: SMatrix<f64, N, N>,
    step_damping: SMatrix<f64, N, N>,
    scheme: Newmark,
    static_loads: [f64; W],
    displacement: SVector<f64, N>,
    velocity: SVector<f64, N>,
    acceleration: SVector<f64, N>,
    steps: StepCache<Gains<N, W>>,
    current: Option<usize>,
}

impl<const N: usize, const W: usize> BodyStepper<N, W> {
    /// The bodies of `bodies` at rest in static equilibrium, the static wheel loads Q_k [N]
    /// `static_loads`, integrated with `scheme`; `names` name the per-point values in messages.
    pub fn from_matrices(bodies: BodyMatrices<N, W>, static_loads: [f64; W], scheme: Newmark, names: &'static PointNames<W>) -> Self {
        Self {
            coupling: None,
            step_stiffness: bodies.stiffness,
            step_damping: bodies.damping,
            bodies,
            names,
            scheme,
            static_loads,
            displacement: SVector::zeros(),
            velocity: SVector::zeros(),
            acceleration: SVector::zeros(),
            steps: StepCache::default(),
            current: None,
        }
    }

    /// The same bodies with the interface Jacobian `couplings` at the bogie points (SPEC §10):
    /// inside a coupled step ([`Self::step_coupled`]) the suspension force at point k is
    /// P_k(t) = P_k,n + k_c,k (z_bp,k(t) − z_bp,k,a) + c_c,k (ż_bp,k(t) − ż_bp,k,a), with
    /// (z_bp,a, ż_bp,a) the bogie motion P_n was computed from (the anchor), integrated
    /// implicitly: K + B K_c Bᵀ and C + B C_c Bᵀ enter the step's matrices. All zeros leave the
    /// bodies as they are (plain Jacobi, bit for bit). A negative or non-finite value is refused
    /// by name.
    pub fn with_coupling(mut self, couplings: &Couplings<W>) -> Result<Self, ParameterError> {
        couplings.validate_named(self.names)?;
        if couplings.is_zero() {
            return Ok(self);
        }
        let points = &self.bodies.wheel_points;
        let diagonal = |values: [f64; W]| SMatrix::<f64, W, W>::from_diagonal(&SVector::from(values));
        self.step_stiffness = self.bodies.stiffness + points * diagonal(couplings.stiffness) * points.transpose();
        self.step_damping = self.bodies.damping + points * diagonal(couplings.damping) * points.transpose();
        self.coupling = Some(*couplings);
        self.steps = StepCache::default();
        self.current = None;
        Ok(self)
    }

    /// The interface Jacobian, if any.
    pub fn coupling(&self) -> Option<&Couplings<W>> {
        self.coupling.as_ref()
    }

    /// Makes h [s] the current step size, factorising M + γhC + βh²K the first time h is seen
    /// (the last [`crate::integrators::newmark::STEP_CACHE_SIZE`] step sizes are kept).
    pub fn prepare(&mut self, h: f64) -> Result<(), ModelError> {
        check_step(h)?;
        if self.current.is_some_and(|i| self.steps.get(i).h.to_bits() == h.to_bits()) {
            return Ok(());
        }
        let (bodies, scheme) = (&self.bodies, self.scheme);
        let (damping, stiffness) = (&self.step_damping, &self.step_stiffness);
        let index = self.steps.get_or_build(h, || Gains::new(&bodies.mass, damping, stiffness, &bodies.wheel_points, h, scheme))?;
        self.current = Some(index);
        Ok(())
    }

    /// One Newmark step of h [s] under the suspension forces P_k [N] (the wheel model's
    /// `suspensionForce`, downward on the wheel); the bogie frames feel Q_k − P_k downward at the
    /// bogie points. A non-finite force or step is refused and the state left as it was.
    pub fn step(&mut self, h: f64, suspension_forces: &[f64; W]) -> Result<(), ModelError> {
        self.step_with(h, suspension_forces, None)
    }

    /// One Newmark step of h [s] inside a communication step that began at the bogie points'
    /// `anchor` (their displacement and velocity then, [`Self::anchor`]): the suspension force
    /// is `suspension_forces` (P_n, or its ramp at the step's end) plus the interface Jacobian's
    /// k_c (z_bp − z_bp,n) + c_c (ż_bp − ż_bp,n), integrated implicitly. Without coupling, [`Self::step`].
    pub fn step_coupled(&mut self, h: f64, suspension_forces: &[f64; W], anchor: &Anchor<W>) -> Result<(), ModelError> {
        self.step_with(h, suspension_forces, Some(anchor))
    }

    /// The bogie points' displacement [m] and velocity [m/s] now, where a coupled
    /// communication step starts from.
    pub fn anchor(&self) -> Anchor<W> {
        Anchor { displacement: self.bogie_point_displacements(), velocity: self.bogie_point_velocities() }
    }

    fn step_with(&mut self, h: f64, suspension_forces: &[f64; W], anchor: Option<&Anchor<W>>) -> Result<(), ModelError> {
        if let Some(k) = suspension_forces.iter().position(|p| !p.is_finite()) {
            let name = self.names.suspension_force[k];
            return Err(InputError::OutOfRange { name: name.to_string(), value: suspension_forces[k], range: "finite" }.into());
        }
        self.prepare(h)?;
        let step = self.steps.get(self.current.expect("prepared"));
        let mut primary = SVector::<f64, W>::from_fn(|k, _| self.static_loads[k] - suspension_forces[k]);
        if let (Some(c), Some(anchor)) = (&self.coupling, anchor) {
            // Q − P_n − k_c (z − z_n) − c_c (ż − ż_n): the z and ż parts sit in the step's matrices.
            for k in 0..W {
                primary[k] += c.stiffness[k] * anchor.displacement[k] + c.damping[k] * anchor.velocity[k];
            }
        }
        let (x, v) = predictors(&self.displacement, &self.velocity, &self.acceleration, h, self.scheme);
        let acceleration = step.acceleration(&primary, &x, &v);
        (self.displacement, self.velocity) = corrected((x, v), &acceleration, h, self.scheme);
        self.acceleration = acceleration;
        Ok(())
    }

    /// The body matrices.
    pub fn bodies(&self) -> &BodyMatrices<N, W> {
        &self.bodies
    }

    /// Static wheel loads Q_k [N] (the wheel models' `staticLoad`).
    pub fn static_loads(&self) -> [f64; W] {
        self.static_loads
    }

    /// Displacement of each bogie point z_bp,k [m] (the wheel models' `bogieDisplacement`).
    pub fn bogie_point_displacements(&self) -> [f64; W] {
        self.bodies.bogie_points(&self.displacement)
    }

    /// Velocity of each bogie point ż_bp,k [m/s] (the wheel models' `bogieVelocity`).
    pub fn bogie_point_velocities(&self) -> [f64; W] {
        self.bodies.bogie_points(&self.velocity)
    }

    /// Acceleration of each bogie point z̈_bp,k [m/s²].
    pub fn bogie_point_accelerations(&self) -> [f64; W] {
        self.bodies.bogie_points(&self.acceleration)
    }

    /// The bodies' displacement x [m, rad].
    pub fn displacement(&self) -> &SVector<f64, N> {
        &self.displacement
    }

    /// The bodies' velocity ẋ [m/s, rad/s].
    pub fn velocity(&self) -> &SVector<f64, N> {
        &self.velocity
    }

    /// The bodies' acceleration ẍ [m/s², rad/s²].
    pub fn acceleration(&self) -> &SVector<f64, N> {
        &self.acceleration
    }

    /// The bodies' jerk x⃛ [m/s³, rad/s³] now under held suspension forces: differentiating
    /// M ẍ + C ẋ + K x = B (Q − P) with P held (plus the interface Jacobian's k_c ż_bp + c_c z̈_bp
    /// when coupled) gives M x⃛ = −C' ẍ − K' ẋ with the step's matrices C', K' (M diagonal).
    pub fn jerk(&self) -> SVector<f64, N> {
        let rhs = -(self.step_damping * self.acceleration) - self.step_stiffness * self.velocity;
        SVector::from_fn(|k, _| rhs[k] / self.bodies.mass[(k, k)])
    }

    /// Number of factorisations made so far (one per distinct step size while it stays cached).
    pub fn factorisations(&self) -> usize {
        self.steps.builds
    }

    /// The bodies' motion, to save (FMU state).
    pub fn state(&self) -> BodiesState<N> {
        BodiesState { displacement: self.displacement.into(), velocity: self.velocity.into(), acceleration: self.acceleration.into() }
    }

    /// Restores a saved motion; a non-finite one is refused and the state left as it was.
    pub fn set_state(&mut self, state: &BodiesState<N>) -> Result<(), ModelError> {
        if !state.is_finite() {
            return Err(ModelError::State { reason: "vehicle body state is not finite".into() });
        }
        self.displacement = state.displacement.into();
        self.velocity = state.velocity.into();
        self.acceleration = state.acceleration.into();
        Ok(())
    }

    /// Back to rest in static equilibrium (the factorisations are kept).
    pub fn reset(&mut self) {
        self.displacement = SVector::zeros();
        self.velocity = SVector::zeros();
        self.acceleration = SVector::zeros();
    }
}

// --- a co-simulated run -----------------------------------------------------------------------

/// Largest magnitude of a suspension force input the co-simulated coaches accept [N].
pub const MAX_SUSPENSION_FORCE: f64 = 1.0e8;

/// Inputs of co-simulated bodies, held (or ramped) over a communication step.
///
/// **Convention**: `suspension_forces[k]` is the wheel model's `suspensionForce` itself, the
/// *total* force P_k of static load and primary suspension on wheel k, downward positive
/// (P_k = Q_k at rest), not its dynamic part. The bodies feel Q_k − P_k downward at bogie point
/// k; gravity and the preloads cancel inside (the bodies move from static equilibrium). So a
/// wheel model fed the coach's `staticLoad` Q_k and bogie motion, and feeding back its P_k, is
/// at rest exactly where the monolithic coach is.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(
    rename_all = "camelCase",
    default,
    bound(serialize = "[f64; W]: Serialize", deserialize = "[f64; W]: Deserialize<'de>, SuspensionForces<W>: Default")
)]
pub struct SuspensionForces<const W: usize = WHEELS> {
    /// P_k [N], bogie point 1 … W.
    pub suspension_forces: [f64; W],
}

impl<const W: usize> SuspensionForces<W> {
    /// Refuses a non-finite force or one beyond ±[`MAX_SUSPENSION_FORCE`], naming it by `names`.
    pub fn validate_named(&self, names: &PointNames<W>) -> Result<(), InputError> {
        for (k, &p) in self.suspension_forces.iter().enumerate() {
            if !p.is_finite() || p.abs() > MAX_SUSPENSION_FORCE {
                return Err(InputError::OutOfRange { name: names.suspension_force[k].to_string(), value: p, range: "[-1e8, 1e8] N" });
            }
        }
        Ok(())
    }
}

/// The saved run of co-simulated bodies.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(
    rename_all = "camelCase",
    bound(
        serialize = "BodiesState<N>: Serialize, SuspensionForces<W>: Serialize, Anchor<W>: Serialize",
        deserialize = "BodiesState<N>: Deserialize<'de>, SuspensionForces<W>: Deserialize<'de>, Anchor<W>: Deserialize<'de>"
    )
)]
pub struct RunState<const N: usize, const W: usize> {
    pub clock: Clock,
    pub bodies: BodiesState<N>,
    pub inputs: SuspensionForces<W>,
    /// The bogie points' motion at the previous communication point (the interface
    /// Jacobian's anchor, see [`BodiesRun::advance`]).
    pub given: Anchor<W>,
}

/// One run of co-simulated bodies under parameters `P`: a [`BodyStepper`] stepped with a fixed
/// internal step (the communication step split as the track model splits it), the suspension
/// forces held, or ramped, over each communication step, the interface Jacobian anchored at the
/// previous communication point. The coaches' runs ([`super::CoachRun`],
/// [`super::coach::WholeCoachRun`]) are this at their sizes: each adds its constructor and names
/// its outputs.
#[derive(Debug, Clone)]
pub struct BodiesRun<P, const N: usize, const W: usize> {
    /// The parameters the run was built with.
    params: P,
    pub(super) bodies: BodyStepper<N, W>,
    /// The bogie points' motion at the previous communication point.
    pub(super) given: Anchor<W>,
    clock: Clock,
    /// The inputs last held.
    inputs: SuspensionForces<W>,
    /// The largest internal step Δt [s].
    time_step: f64,
}

impl<P, const N: usize, const W: usize> BodiesRun<P, N, W> {
    /// The run of `bodies` under `params` at rest at t = 0, internal steps of `time_step` Δt [s]
    /// at most (validated by the caller); the inputs are only checked and kept.
    pub fn from_parts(params: P, bodies: BodyStepper<N, W>, time_step: f64, inputs: &SuspensionForces<W>) -> Result<Self, ModelError> {
        inputs.validate_named(bodies.names)?;
        let clock = Clock { origin: 0.0, step: 0.0, steps: 0, total_steps: 0 };
        Ok(Self { params, given: bodies.anchor(), bodies, clock, inputs: *inputs, time_step })
    }

    /// The parameters of this run.
    pub fn parameters(&self) -> &P {
        &self.params
    }

    /// The stepper.
    pub fn bodies(&self) -> &BodyStepper<N, W> {
        &self.bodies
    }

    /// Current time [s].
    pub fn time(&self) -> f64 {
        self.clock.time()
    }

    /// Advances by `interval` [s] with `inputs` held; a bad input or interval is refused
    /// before anything changes.
    ///
    /// With the interface Jacobian ([`Couplings`]) the forces are not held but
    /// P(t) = P_n + k_c (z_bp(t) − z_bp,n−1) + c_c (ż_bp(t) − ż_bp,n−1): anchored at the bogie
    /// motion of the *previous* communication point, the motion the wheel model was driven by
    /// over the step that produced P_n. That is what every Jacobi master (libcosim's and ecos'
    /// fixed step, the fmpy loop of `examples/cosim.py`) does: it reads P_n before it sets the
    /// bogie motion of t_n. Measured (the half coach at 30 m/s on German high track, 1 s, fmpy
    /// master): anchored at t_n instead, the coupling goes unstable at H = 5 ms (74 % of Q rms
    /// off), anchored at t_{n−1} it stays within 8 % up to 10 ms.
    pub fn advance(&mut self, interval: f64, inputs: &SuspensionForces<W>) -> Result<(), ModelError> {
        self.advance_between(interval, inputs, None)
    }

    /// Advances by `interval` [s] with the suspension forces ramping linearly from `start` to
    /// `end` (FMI input derivatives, order 1: P_n + Ṗ τ). With the interface Jacobian the ramp
    /// is taken without the part the bogie points' own motion explains, Ṗ − k_c ż_bp,n − c_c z̈_bp,n,
    /// since that part is integrated implicitly: a host that passes the total rate Ṗ of the
    /// wheel model's force gets P(t) = P_n + Ṗ τ to first order either way.
    pub fn advance_ramped(&mut self, interval: f64, start: &SuspensionForces<W>, end: &SuspensionForces<W>) -> Result<(), ModelError> {
        self.advance_between(interval, start, Some(end).filter(|end| *end != start))
    }

    fn advance_between(
        &mut self,
        interval: f64,
        inputs: &SuspensionForces<W>,
        ramp: Option<&SuspensionForces<W>>,
    ) -> Result<(), ModelError> {
        inputs.validate_named(self.bodies.names)?;
        if let Some(end) = ramp {
            end.validate_named(self.bodies.names)?;
        }
        let (steps, h) = substeps(self.time(), interval, self.time_step)?;
        self.bodies.prepare(h)?;
        // A Jacobi host reads the wheel model's forces P_n before it sets the bogie motion of
        // t_n: P_n was computed with the motion given at the previous point, so the coupling
        // is anchored there.
        let now = self.bodies.anchor();
        let anchor = self.given;
        let forces = &inputs.suspension_forces;
        // The rate of each force through the step [N/s]: the host's, less the coupled part.
        let coupling = self.bodies.coupling().copied().unwrap_or_default();
        let rates: Option<[f64; W]> = ramp.map(|end| {
            let acceleration = self.bodies.bogie_point_accelerations();
            std::array::from_fn(|k| {
                let own = (end.suspension_forces[k] - forces[k]) / interval;
                own - coupling.stiffness[k] * now.velocity[k] - coupling.damping[k] * acceleration[k]
            })
        });
        let coupled = self.bodies.coupling().is_some();
        for n in 1..=steps {
            let held = match &rates {
                None => *forces,
                Some(rates) => std::array::from_fn(|k| forces[k] + rates[k] * (h * n as f64)),
            };
            if coupled {
                self.bodies.step_coupled(h, &held, &anchor)?;
            } else {
                self.bodies.step(h, &held)?;
            }
        }
        self.clock.advance(h, steps);
        self.given = now;
        self.inputs = *inputs;
        if !self.bodies.state().is_finite() {
            return Err(ModelError::NonFinite { time: self.time(), contact_force: f64::NAN });
        }
        Ok(())
    }

    /// The rates of the bodies' motion now, for exact output rates: the velocity ẋ [m/s, rad/s]
    /// and the jerk x⃛ [m/s³, rad/s³] ([`BodyStepper::jerk`]).
    pub fn rates(&self) -> (SVector<f64, N>, SVector<f64, N>) {
        (*self.bodies.velocity(), self.bodies.jerk())
    }

    /// A copy of everything that changes during the run.
    pub fn save_state(&self) -> RunState<N, W> {
        RunState { clock: self.clock, bodies: self.bodies.state(), inputs: self.inputs, given: self.given }
    }

    /// Continues from a saved state; one that does not fit is refused and nothing changes.
    pub fn restore_state(&mut self, state: &RunState<N, W>) -> Result<(), ModelError> {
        let c = &state.clock;
        if ![c.origin, c.step].iter().all(|x| x.is_finite()) || state.inputs.validate_named(self.bodies.names).is_err() {
            return Err(ModelError::State { reason: "non-finite or out-of-range values".into() });
        }
        let given = &state.given;
        if !(all_finite(&given.displacement) && all_finite(&given.velocity)) {
            return Err(ModelError::State { reason: "the bogie motion last given is not finite".into() });
        }
        self.bodies.set_state(&state.bodies)?;
        self.clock = state.clock;
        self.inputs = state.inputs;
        self.given = state.given;
        Ok(())
    }
}
