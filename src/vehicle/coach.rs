//! The whole coach of SPEC §9 over both rails: the car body and the two bogie frames, bounce,
//! pitch and roll each (nine DOFs), on a secondary suspension at each bogie side, driven by the
//! eight primary suspension forces of four wheelsets (left and right).
//!
//! Pure physics, no FMI: the foundation of the `vehicle.model = 2` coach of SPEC §9 (issue 21).
//!
//! # Conventions (those of the half coach in [`crate::vehicle`], plus roll)
//!
//! - Vertical displacements positive **downward**, from **static equilibrium**.
//! - **Pitch** θ [rad] positive when the rear goes down: a point ℓ [m] behind a body's centre
//!   moves z + ℓθ.
//! - **Roll** φ [rad] positive when the **left** side goes down. Left is +y: a point at lateral
//!   position y [m] (left +, right −) moves z + yφ, so the left point at y = +b moves z + bφ.
//! - DOF order x = [z_car, θ_car, φ_car, z_bogie1, θ_bogie1, φ_bogie1, z_bogie2, θ_bogie2,
//!   φ_bogie2] ([`CAR`], [`BOGIE`]; each body's bounce, pitch, roll at offsets
//!   [`BOUNCE`], [`PITCH`], [`ROLL`]).
//! - **Secondary suspension**: a spring k_s and damper c_s at each side of each bogie, at
//!   lateral ±s (`vehicle.secondaryLateralSemiSpacing`, default 1.0 m), longitudinally at the
//!   bogie centre; it stretches by z_bogie + yφ_bogie − (z_car + ℓ_j θ_car + yφ_car).
//! - **Bogie points** (the primary suspensions' upper ends), eight of them, index
//!   k = 2i + side for wheelset i = 0…3 (side 0 left, 1 right), at λ_i behind their bogie's
//!   centre (as the half coach's wheels) and lateral ±a (`suspension.lateralSemiSpacing`,
//!   default 1.0 m): z_bp,k = z_bogie + λ_i θ_bogie + y_k φ_bogie.
//! - **Primary suspension force** P_k [N], downward on wheel k, as the half coach's; the
//!   bogie frame feels Q_k − P_k downward at bogie point k.
//!
//! # Inertias
//!
//! Masses and pitch inertias are twice the half coach's (SPEC §7.3). The roll inertias
//! (74 130 kg·m² car body, 1 844 kg·m² bogie frame) are the Manchester benchmark vehicle's
//! (Iwnicki 1998), scaled by mass, **as SPEC §9 recalls them**: body 56 800 kg·m² for
//! 32 000 kg, bogie 1 722 kg·m² for 2 615 kg. They could not be confirmed against Iwnicki 1998
//! here (no internet); check them against the source and correct them if it differs.
//!
//! # Time integration and co-simulation
//!
//! [`WholeCoachBodies`] is the half coach's [`super::VehicleBodies`] at nine DOFs and eight
//! bogie points: the one [`BodyStepper`] of [`super::bodies`] (Newmark in acceleration form,
//! the loads at the end of the step, the interface Jacobian of SPEC §10), and
//! [`WholeCoachRun`] (behind `Coach.fmu`) the half coach's [`super::CoachRun`] at that size:
//! the one [`BodiesRun`], with ramped inputs and exact output rates.

use nalgebra::{Cholesky, SMatrix, SVector};
use serde::{Deserialize, Serialize};

use super::bodies::{BodiesRun, BodiesState, BodyMatrices, BodyStepper, Couplings, PointNames, RunState, SuspensionForces};
use super::AVERAGE_ACCELERATION;
use crate::error::{InputError, ModelError, ParameterError};
use crate::integrators::newmark::Newmark;
pub use crate::params::coach::{WholeCoachParameters, COACH_WHEELS, LEFT, RIGHT, WHEELSETS};
use crate::params::vehicle::static_wheel_loads as half_coach_wheel_loads;

/// Number of body DOFs of the whole coach: car body and two bogie frames, bounce, pitch, roll.
pub const COACH_DOFS: usize = 9;
/// First DOF of the car body in x.
pub const CAR: usize = 0;
/// First DOF of each bogie frame in x (bogie 1, bogie 2).
pub const BOGIE: [usize; 2] = [3, 6];
/// Offset of a body's bounce z [m] from its first DOF.
pub const BOUNCE: usize = 0;
/// Offset of a body's pitch θ [rad] from its first DOF.
pub const PITCH: usize = 1;
/// Offset of a body's roll φ [rad] (left side down positive) from its first DOF.
pub const ROLL: usize = 2;

/// A 9-vector of body coordinates [m, rad].
pub type CoachVector = SVector<f64, COACH_DOFS>;
/// A 9×9 body matrix.
pub type CoachMatrix = SMatrix<f64, COACH_DOFS, COACH_DOFS>;
/// The 9×8 bogie-point matrix.
pub type CoachPoints = SMatrix<f64, COACH_DOFS, COACH_WHEELS>;

const SUSPENSION_FORCE_NAMES: [&str; COACH_WHEELS] = [
    "wheelset[1].left.suspensionForce",
    "wheelset[1].right.suspensionForce",
    "wheelset[2].left.suspensionForce",
    "wheelset[2].right.suspensionForce",
    "wheelset[3].left.suspensionForce",
    "wheelset[3].right.suspensionForce",
    "wheelset[4].left.suspensionForce",
    "wheelset[4].right.suspensionForce",
];

/// Static vertical load Q_k [N] of each of the eight wheels on its rail (k = 2i + side), the
/// wheel's own weight (half the wheelset's) included, for the laterally symmetric coach: each
/// side carries the half coach's load ([`crate::params::vehicle::static_wheel_loads`] of
/// [`WholeCoachParameters::half_coach`]), so with the defaults
/// Q = g (311 + 2 800/4 + 41 762/8) = 61 128.5625 N, bit for bit the half coach's.
pub fn static_wheel_loads(params: &WholeCoachParameters) -> [f64; COACH_WHEELS] {
    let half = half_coach_wheel_loads(&params.half_coach(), 0.5 * params.wheelset_mass);
    std::array::from_fn(|k| half[k / 2])
}

/// The nine-DOF body system M ẍ + C ẋ + K x = B f (f [N]: downward forces at the eight bogie
/// points), M = diag(m_c, J_c, I_c, m_b, J_b, I_b, m_b, J_b, I_b) [kg, kg·m²], C and K of the
/// secondary suspension, B (9×8) [1 or m]. Rows and columns carry the units of x (m or rad).
pub type CoachBodies = BodyMatrices<COACH_DOFS, COACH_WHEELS>;

impl BodyMatrices<COACH_DOFS, COACH_WHEELS> {
    /// Builds M, C, K and B from validated parameters.
    pub fn new(params: &WholeCoachParameters) -> Result<Self, ParameterError> {
        params.validate()?;
        let p = params;
        let mass = CoachMatrix::from_diagonal(&CoachVector::from([
            p.car_body_mass,
            p.car_body_pitch_inertia,
            p.car_body_roll_inertia,
            p.bogie_mass,
            p.bogie_pitch_inertia,
            p.bogie_roll_inertia,
            p.bogie_mass,
            p.bogie_pitch_inertia,
            p.bogie_roll_inertia,
        ]));
        // Each secondary spring stretches by aᵀx = z_b + yφ_b − (z_c + ℓ_j θ_c + yφ_c).
        let s = p.secondary_lateral_semi_spacing;
        let mut secondary = CoachMatrix::zeros();
        for (j, position) in p.half_coach().bogie_positions().into_iter().enumerate() {
            for y in [s, -s] {
                let mut a = CoachVector::zeros();
                a[CAR + BOUNCE] = -1.0;
                a[CAR + PITCH] = -position;
                a[CAR + ROLL] = -y;
                a[BOGIE[j] + BOUNCE] = 1.0;
                a[BOGIE[j] + ROLL] = y;
                secondary += a * a.transpose();
            }
        }
        let mut wheel_points = CoachPoints::zeros();
        let (lateral, longitudinal) = (p.wheel_lateral_positions(), p.wheel_longitudinal_positions());
        for k in 0..COACH_WHEELS {
            let bogie = BOGIE[WholeCoachParameters::bogie_of_wheel(k)];
            wheel_points[(bogie + BOUNCE, k)] = 1.0;
            wheel_points[(bogie + PITCH, k)] = longitudinal[k];
            wheel_points[(bogie + ROLL, k)] = lateral[k];
        }
        Ok(Self { mass, damping: secondary * p.secondary_damping, stiffness: secondary * p.secondary_stiffness, wheel_points })
    }

    /// The static response x [m, rad] of the bodies on primary springs k_r [N/m] at every bogie
    /// point, wheels held: (K + k_r B Bᵀ) x = generalized load [N, N·m]. None if singular.
    pub fn static_response(&self, primary_stiffness: f64, load: &CoachVector) -> Option<CoachVector> {
        let matrix = self.stiffness + self.wheel_points * self.wheel_points.transpose() * primary_stiffness;
        Cholesky::new(matrix).map(|c| c.solve(load))
    }

    /// Static wheel loads [N] (k = 2i + side) of the bodies on primary springs k_r under any
    /// generalized body load `weights` [N, N·m] (the bodies' weights plus, e.g., an off-centre
    /// payload), each wheel's own weight `wheel_mass` g [N] added: the primary forces
    /// k_r Bᵀx of the static response. The stiffness-weighted answer of a statically
    /// indeterminate support (eight wheels under nine DOFs' worth of body).
    pub fn wheel_loads_under(&self, primary_stiffness: f64, weights: &CoachVector, wheel_weight: f64) -> Option<[f64; COACH_WHEELS]> {
        let x = self.static_response(primary_stiffness, weights)?;
        let points = self.bogie_points(&x);
        Some(std::array::from_fn(|k| primary_stiffness * points[k] + wheel_weight))
    }

    /// The bodies' weights as a generalized load [N]: m g on each bounce DOF.
    pub fn weights(params: &WholeCoachParameters) -> CoachVector {
        let mut w = CoachVector::zeros();
        w[CAR + BOUNCE] = params.car_body_mass * params.gravity;
        for b in BOGIE {
            w[b + BOUNCE] = params.bogie_mass * params.gravity;
        }
        w
    }
}

/// Roll stiffness k_φ [N·m/rad] that the bogie frame under a cross-level opposes, in closed
/// form for the laterally symmetric coach with held wheels (derivation: a cross-level w = ±d
/// at one wheelset of bogie 1 pushes that bogie with f = ±k_r d at y = ±a, a pure roll moment
/// M = 2 a k_r d; net force and pitch moment are zero, so only the three rolls move). With
/// k_p = 4 k_r a² (the bogie's four primaries) and k_s' = 2 k_s s² (a bogie's two secondaries):
///
/// - bogie 1: (k_p + k_s') φ₁ − k_s' φ_c = M,
/// - bogie 2: (k_p + k_s') φ₂ − k_s' φ_c = 0,
/// - car body: 2 k_s' φ_c − k_s' (φ₁ + φ₂) = 0, so φ_c = (φ₁ + φ₂)/2,
///
/// whence φ₂ = k_s' φ₁ / (2k_p + k_s') and M = k_φ φ₁ with
/// k_φ = 2 k_p (k_p + k_s') / (2 k_p + k_s').
/// The wheel-load changes (contact force = primary force, quasi-static) are then
/// ΔP = ∓k_r (d − a φ₁) at the twisted wheelset (left −, right +: left unloaded when its rail
/// drops) and ±k_r a φ₁ at the other wheelset of the bogie: the diagonally opposite wheels
/// unload. Without the secondary (k_s' = 0) k_φ = k_p and ΔP = k_r d / 2 at each wheel.
pub fn bogie_roll_stiffness(params: &WholeCoachParameters) -> f64 {
    let a = params.primary_lateral_semi_spacing;
    let s = params.secondary_lateral_semi_spacing;
    let primary = 4.0 * params.primary_stiffness * a * a;
    let secondary = 2.0 * params.secondary_stiffness * s * s;
    2.0 * primary * (primary + secondary) / (2.0 * primary + secondary)
}

// --- the stepper and the co-simulated run (the one of [`super::bodies`]) --------------------

/// The FMI names of the whole coach's per-side values, k = 2i + side (for error messages).
static SIDE_POINT_NAMES: PointNames<COACH_WHEELS> = PointNames {
    suspension_force: SUSPENSION_FORCE_NAMES,
    coupling_stiffness: [
        "wheelset[1].left.couplingStiffness",
        "wheelset[1].right.couplingStiffness",
        "wheelset[2].left.couplingStiffness",
        "wheelset[2].right.couplingStiffness",
        "wheelset[3].left.couplingStiffness",
        "wheelset[3].right.couplingStiffness",
        "wheelset[4].left.couplingStiffness",
        "wheelset[4].right.couplingStiffness",
    ],
    coupling_damping: [
        "wheelset[1].left.couplingDamping",
        "wheelset[1].right.couplingDamping",
        "wheelset[2].left.couplingDamping",
        "wheelset[2].right.couplingDamping",
        "wheelset[3].left.couplingDamping",
        "wheelset[3].right.couplingDamping",
        "wheelset[4].left.couplingDamping",
        "wheelset[4].right.couplingDamping",
    ],
};

/// The nine bodies driven by the eight primary suspension forces: the one [`BodyStepper`] of
/// the half coach at the whole coach's size. Each [`step`](BodyStepper::step) integrates
/// M ẍ + C ẋ + K x = B (Q − P) over h with Newmark, P held;
/// [`with_coupling`](BodyStepper::with_coupling) adds the interface Jacobian of SPEC §10.
pub type WholeCoachBodies = BodyStepper<COACH_DOFS, COACH_WHEELS>;

/// The saved motion of the nine bodies, from static equilibrium, x [m, rad] in the DOF order
/// of the module doc, ẋ [m/s, rad/s], ẍ [m/s², rad/s²].
pub type WholeCoachBodiesState = BodiesState<COACH_DOFS>;

impl BodyStepper<COACH_DOFS, COACH_WHEELS> {
    /// The coach at rest in static equilibrium, integrated with `scheme`.
    pub fn new(params: &WholeCoachParameters, scheme: Newmark) -> Result<Self, ParameterError> {
        let bodies = CoachBodies::new(params)?;
        Ok(Self::from_matrices(bodies, static_wheel_loads(params), scheme, &SIDE_POINT_NAMES))
    }

    /// The same with Newmark's average acceleration.
    pub fn with_defaults(params: &WholeCoachParameters) -> Result<Self, ParameterError> {
        Self::new(params, AVERAGE_ACCELERATION)
    }

    /// The car body's and the bogie frames' motion as outputs (`carBody.*`, `bogie[j].*`).
    pub fn body_outputs(&self) -> (CarBodyMotion, [BogieMotion; 2]) {
        body_outputs(self.displacement(), self.acceleration())
    }
}

impl Couplings<COACH_WHEELS> {
    /// Refuses a negative or non-finite value, naming it (`wheelset[i].left.couplingStiffness`, …).
    pub fn validate(&self) -> Result<(), ParameterError> {
        self.validate_named(&SIDE_POINT_NAMES)
    }
}

/// The car body's motion (`carBody.*`), from static equilibrium, downward positive.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
#[serde(rename_all = "camelCase")]
pub struct CarBodyMotion {
    /// Bounce z_car of the body centre [m].
    pub displacement: f64,
    /// Its acceleration z̈_car [m/s²].
    pub acceleration: f64,
    /// Pitch θ_car, positive when the rear goes down [rad].
    pub pitch: f64,
    /// Its acceleration θ̈_car [rad/s²].
    pub pitch_acceleration: f64,
    /// Roll φ_car, positive when the left side goes down [rad].
    pub roll: f64,
    /// Its acceleration φ̈_car [rad/s²].
    pub roll_acceleration: f64,
}

/// A bogie frame's motion (`bogie[j].*`), from static equilibrium, downward positive.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
#[serde(rename_all = "camelCase")]
pub struct BogieMotion {
    /// Bounce z_bogie of the frame's centre [m].
    pub displacement: f64,
    /// Pitch θ_bogie, positive when the rear goes down [rad].
    pub pitch: f64,
    /// Roll φ_bogie, positive when the left side goes down [rad].
    pub roll: f64,
}

/// The car body's and the bogie frames' motion from a displacement and an acceleration vector
/// of the nine body coordinates (or, for their rates, a velocity and a jerk vector).
fn body_outputs(displacement: &CoachVector, acceleration: &CoachVector) -> (CarBodyMotion, [BogieMotion; 2]) {
    let car_body = CarBodyMotion {
        displacement: displacement[CAR + BOUNCE],
        acceleration: acceleration[CAR + BOUNCE],
        pitch: displacement[CAR + PITCH],
        pitch_acceleration: acceleration[CAR + PITCH],
        roll: displacement[CAR + ROLL],
        roll_acceleration: acceleration[CAR + ROLL],
    };
    let bogies =
        BOGIE.map(|b| BogieMotion { displacement: displacement[b + BOUNCE], pitch: displacement[b + PITCH], roll: displacement[b + ROLL] });
    (car_body, bogies)
}

/// Parameters of the co-simulated whole coach (`Coach.fmu`): the bodies' ([`WholeCoachParameters`],
/// FMI `vehicle.*`, `suspension.lateralSemiSpacing`, `wheelset.mass`), the solver's (`solver.*`:
/// the internal step and the Newmark pair) and the interface Jacobian
/// (`wheelset[i].left.coupling*`, `…right.coupling*`). The primary stiffness and damping of
/// [`WholeCoachParameters`] do not enter the bodies (the static loads follow from the lever
/// rule, [`static_wheel_loads`]); they stay at their defaults.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, Default)]
#[serde(rename_all = "camelCase", default)]
pub struct WholeCoachRunParameters {
    pub coach: WholeCoachParameters,
    pub solver: crate::params::Solver,
    /// The interface Jacobian at the eight bogie points, k = 2i + side.
    pub coupling: Couplings<COACH_WHEELS>,
}

impl WholeCoachRunParameters {
    /// Refuses a set the coach cannot compute, naming the parameter.
    pub fn validate(&self) -> Result<(), ParameterError> {
        self.coach.validate()?;
        self.coupling.validate()?;
        self.solver.validate()
    }

    fn scheme(&self) -> Newmark {
        Newmark { gamma: self.solver.newmark_gamma, beta: self.solver.newmark_beta }
    }
}

/// Inputs of the co-simulated whole coach: P_k [N], k = 2i + side, the wheel models'
/// `wheelset[i].left.suspensionForce` / `…right.suspensionForce` themselves (the convention of
/// [`SuspensionForces`]: the total force on the wheel, P_k = Q_k at rest).
pub type WholeCoachInputs = SuspensionForces<COACH_WHEELS>;

impl Default for SuspensionForces<COACH_WHEELS> {
    /// At rest under the default coach: P_k = Q_k = 61 128.5625 N.
    fn default() -> Self {
        Self { suspension_forces: static_wheel_loads(&WholeCoachParameters::default()) }
    }
}

impl SuspensionForces<COACH_WHEELS> {
    /// Refuses a non-finite force or one beyond ±[`super::MAX_SUSPENSION_FORCE`], naming it.
    pub fn validate(&self) -> Result<(), InputError> {
        self.validate_named(&SIDE_POINT_NAMES)
    }
}

/// What the co-simulated whole coach reports (k = 2i + side).
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
#[serde(rename_all = "camelCase")]
pub struct WholeCoachOutputs {
    /// Displacement of each bogie point z_bp,k [m] (`wheelset[i].left.bogieDisplacement`, …).
    pub bogie_displacement: [f64; COACH_WHEELS],
    /// Its velocity ż_bp,k [m/s] (`…bogieVelocity`).
    pub bogie_velocity: [f64; COACH_WHEELS],
    /// Static wheel loads Q_k [N] (`…staticLoad`), constant.
    pub static_load: [f64; COACH_WHEELS],
    /// The car body (`carBody.*`).
    pub car_body: CarBodyMotion,
    /// The bogie frames (`bogie[j].*`).
    pub bogies: [BogieMotion; 2],
}

/// The saved run of the co-simulated whole coach.
pub type WholeCoachState = RunState<COACH_DOFS, COACH_WHEELS>;

/// One run of the co-simulated whole coach (`Coach.fmu`): [`WholeCoachBodies`] stepped with a
/// fixed internal step (`solver.timeStep`), the eight suspension forces held (or ramped) over
/// each communication step, the interface Jacobian anchored at the previous communication
/// point: the one [`BodiesRun`] of the half coach's [`super::CoachRun`] at the whole coach's
/// size.
pub type WholeCoachRun = BodiesRun<WholeCoachRunParameters, COACH_DOFS, COACH_WHEELS>;

impl BodiesRun<WholeCoachRunParameters, COACH_DOFS, COACH_WHEELS> {
    /// The coach at rest in static equilibrium (the inputs are only checked and kept).
    pub fn new(params: &WholeCoachRunParameters, inputs: &WholeCoachInputs) -> Result<Self, ModelError> {
        params.validate()?;
        let bodies = WholeCoachBodies::new(&params.coach, params.scheme())?.with_coupling(&params.coupling)?;
        Self::from_parts(*params, bodies, params.solver.time_step, inputs)
    }

    /// The outputs now.
    pub fn outputs(&self) -> WholeCoachOutputs {
        let b = self.bodies();
        let (car_body, bogies) = b.body_outputs();
        WholeCoachOutputs {
            bogie_displacement: b.bogie_point_displacements(),
            bogie_velocity: b.bogie_point_velocities(),
            static_load: b.static_loads(),
            car_body,
            bogies,
        }
    }

    /// The rate of every output now [unit/s], in the outputs' own layout: the bogie points'
    /// velocity and acceleration, 0 for the static loads, the bodies' velocities and, for the
    /// accelerations, the jerks; exact for the bodies' equations with the forces held.
    pub fn output_rates(&self) -> WholeCoachOutputs {
        let b = self.bodies();
        let (velocity, jerk) = self.rates();
        let (car_body, bogies) = body_outputs(&velocity, &jerk);
        WholeCoachOutputs {
            bogie_displacement: b.bogie_point_velocities(),
            bogie_velocity: b.bogie_point_accelerations(),
            static_load: [0.0; COACH_WHEELS],
            car_body,
            bogies,
        }
    }
}
