//! The half coach of SPEC §7.3 over one rail, in the vertical plane: the car body and the two
//! bogie frames (bounce and pitch each) on the secondary suspension and, for the monolithic
//! model, the four wheels on their primary suspensions.
//!
//! Pure physics: nothing in here knows of FMI. Two users share one set of body matrices
//! ([`Bodies`]):
//! - [`VehicleBodies`], the six bodies alone, driven by the four wheels' suspension forces
//!   (the co-simulated `Vehicle.fmu`): the one body stepper of [`bodies`] (which also steps the
//!   whole coach of [`coach`]) at the half coach's size, run by [`CoachRun`];
//! - [`CarOnWheels`], the same bodies with the four wheels, ten DOFs, stepped together with the
//!   track in the monolithic model (the caller solves the contacts in between
//!   [`CarOnWheels::predict`] and [`CarOnWheels::correct`]).
//!
//! # Conventions (the contract with the track model and the FMUs)
//!
//! - **Vertical displacements are positive downward** (SPEC §2). Body displacements are measured
//!   from **static equilibrium**: at rest on a perfect track every body coordinate is 0.
//!   Gravity and the suspension preloads cancel in this deviation form and appear nowhere in the
//!   body equations; they live only in the static wheel loads Q_i.
//! - **Pitch** θ [rad] is positive when the rear goes down. A point a distance ℓ [m] *behind* a
//!   body's centre (along the direction of travel) moves z + ℓθ.
//! - **Wheels** i = 0…3 (FMI `wheel[1]`…`wheel[4]`) sit `offset_i` behind wheel 0:
//!   offsets 0, b, L, L + b, with b = `vehicle.wheelbase`, L = `vehicle.bogieSpacing`
//!   (defaults 0, 2.5, 19, 21.5 m). Bogie 1 carries wheels 0 and 1, bogie 2 wheels 2 and 3.
//!   The bogie centres are midway between their wheels, the car body centre midway between the
//!   bogie centres: bogie j's centre is ℓ_j = ∓L/2 behind the car centre, wheel i is
//!   λ_i = ∓b/2 behind its bogie's centre.
//! - **Secondary suspension**: one spring k_s and damper c_s per bogie, vertical, between the
//!   bogie frame's centre and the car body point above it.
//! - **Bogie point** above wheel i: z_bp,i = z_bogie + λ_i θ_bogie, the primary suspension's
//!   upper end. These are the `wheel[i].bogieDisplacement` / `wheel[i].bogieVelocity` that drive
//!   the wheel model.
//! - **Primary suspension force** (the wheel model's `suspensionForce`, SPEC §2.2): the force of
//!   load and suspension on wheel i, downward positive,
//!   P_i = Q_i − k_r (z_w,i − z_bp,i − z̄_i) − c_r (ż_w,i − ż_bp,i) [N].
//!   The primary suspension then pushes the bogie frame at the bogie point with Q_i − P_i [N]
//!   downward (the deviation of the spring-damper force from its static preload).
//! - **Static wheel load** Q_i [N]: the wheel's static vertical load on the rail, its own weight
//!   included, from the statics of the coach ([`static_wheel_loads`]). For the symmetric coach
//!   Q_i = g (m_w + m_bogie/2 + m_car/4).
//! - **Wheel displacement** in [`CarOnWheels`] is absolute (SPEC §2: from the unloaded position
//!   in which the wheel just touches the undeformed rail); its static value z̄_i (rail deflection
//!   plus Hertz compression under all the loads) is the primary suspension's reference.
//!
//! - **Rest**: with the defaults and m_w = 311 kg, Q_i = 9.81 × 6 231.25 = 61 128.5625 N
//!   (SPEC §7.3 prints it rounded, 61 128.6 N). A wheel model driven by `Vehicle.fmu` must take
//!   its static load from the `wheel[i].staticLoad` output, not from the rounded figure, for the
//!   coupled system at rest to be exactly the monolithic one at rest: P_i = Q_i, every body
//!   coordinate 0, every contact force Q_i.
//!
//! # Time integration
//!
//! Both integrators are Newmark's method (γ, β given, average acceleration
//! [`AVERAGE_ACCELERATION`] by default) in acceleration form, with the loads taken at the end of
//! each step as in the track model (SPEC §2.6): S ẍ_{n+1} = L g_{n+1} − C ṽ − K x̃ with
//! S = M + γhC + βh²K and the predictors x̃, ṽ. Per distinct h, S is factorised once and
//! S⁻¹L, S⁻¹C, S⁻¹K are kept, so a step is three small mat-vecs and allocates nothing.
//! A load held over a step that differs from the previous step's is therefore spread linearly
//! over that one step: [`VehicleBodies`] fed the suspension forces of a co-simulation's
//! communication points sees each jump ramped over its first internal step, which costs
//! first order in the internal step h (not in the communication step); a load present from the
//! start (consistent initial acceleration) converges at second order.

use nalgebra::{Matrix4, Matrix6, Matrix6x4, SMatrix, SVector, Vector4, Vector6};
use serde::{Deserialize, Serialize};

use crate::error::{InputError, ModelError, ParameterError};
use crate::integrators::newmark::{Newmark, StepCache};
use crate::io::{BogieOutputs, CarBodyOutputs};
pub use crate::params::vehicle::{static_wheel_loads, VehicleParameters, BOGIE_OF_WHEEL, WHEELS};
use crate::params::{non_negative, positive};

pub mod bodies;
pub mod coach;
pub mod on_track;
pub mod wheel;
pub mod wheelset;

use bodies::{all_finite, check_step, predictors, Gains};
pub use bodies::{
    Anchor, BodiesRun, BodiesState, BodyMatrices, BodyStepper, Couplings, PointNames, RunState, SuspensionForces, MAX_SUSPENSION_FORCE,
};
use wheel::Wheel;

/// Newmark's average-acceleration rule γ = ½, β = ¼ (the default scheme, SPEC §2.6).
pub const AVERAGE_ACCELERATION: Newmark = Newmark { gamma: 0.5, beta: 0.25 };

/// Number of body DOFs: car body and two bogie frames, bounce and pitch each.
pub const BODY_DOFS: usize = 6;
/// Number of DOFs of the car on its wheels: the six body DOFs, then the four wheels.
pub const CAR_ON_WHEELS_DOFS: usize = BODY_DOFS + WHEELS;

/// Index of the car body's bounce z_car [m] in the body vector x.
pub const CAR_BOUNCE: usize = 0;
/// Index of the car body's pitch θ_car [rad] in x.
pub const CAR_PITCH: usize = 1;
/// Indices of the bogie frames' bounce z_bogie [m] in x (bogie 1, bogie 2).
pub const BOGIE_BOUNCE: [usize; 2] = [2, 4];
/// Indices of the bogie frames' pitch θ_bogie [rad] in x (bogie 1, bogie 2).
pub const BOGIE_PITCH: [usize; 2] = [3, 5];
/// Number of bogie frames.
pub const BOGIES: usize = 2;

/// FMI names of the suspension-force inputs, wheel by wheel (for error messages).
const SUSPENSION_FORCE_NAMES: [&str; WHEELS] =
    ["wheel[1].suspensionForce", "wheel[2].suspensionForce", "wheel[3].suspensionForce", "wheel[4].suspensionForce"];
const WHEEL_MASS_NAMES: [&str; WHEELS] = ["wheel[1].mass", "wheel[2].mass", "wheel[3].mass", "wheel[4].mass"];
const WHEEL_STIFFNESS_NAMES: [&str; WHEELS] =
    ["wheel[1].suspension.stiffness", "wheel[2].suspension.stiffness", "wheel[3].suspension.stiffness", "wheel[4].suspension.stiffness"];
const WHEEL_DAMPING_NAMES: [&str; WHEELS] =
    ["wheel[1].suspension.damping", "wheel[2].suspension.damping", "wheel[3].suspension.damping", "wheel[4].suspension.damping"];
const STATIC_LOAD_NAMES: [&str; WHEELS] = ["wheel[1].staticLoad", "wheel[2].staticLoad", "wheel[3].staticLoad", "wheel[4].staticLoad"];

// --- the body matrices and the stepper (shared with the whole coach: [`bodies`]) -----------

/// The six-DOF body system x = [z_car, θ_car, z_bogie1, θ_bogie1, z_bogie2, θ_bogie2]
/// (displacements [m], pitch angles [rad], from static equilibrium):
/// M ẍ + C ẋ + K x = B f, with f_i [N] the downward forces at the four bogie points above
/// the wheels; M = diag(m_c, J_c, m_b, J_b, m_b, J_b) [kg, kg·m²], B (6×4) [1 or m].
pub type Bodies = BodyMatrices<BODY_DOFS, WHEELS>;

/// The six bodies driven by the four wheels' suspension forces (the co-simulated
/// `Vehicle.fmu`): the one [`BodyStepper`] at the half coach's size.
///
/// Each [`step`](BodyStepper::step) integrates M ẍ + C ẋ + K x = B (Q − P) over h with
/// Newmark, the suspension forces P_i [N] held constant over the step (taken as the end-of-step
/// load).
pub type VehicleBodies = BodyStepper<BODY_DOFS, WHEELS>;

/// The saved motion of the six bodies (FMU state), from static equilibrium:
/// x = [z_car [m], θ_car [rad], z_bogie1 [m], θ_bogie1 [rad], z_bogie2 [m], θ_bogie2 [rad]],
/// ẋ [m/s, rad/s], ẍ [m/s², rad/s²].
pub type VehicleBodiesState = BodiesState<BODY_DOFS>;

/// The FMI names of the half coach's per-wheel values (for error messages).
static WHEEL_POINT_NAMES: PointNames<WHEELS> = PointNames {
    suspension_force: SUSPENSION_FORCE_NAMES,
    coupling_stiffness: [
        "wheel[1].couplingStiffness",
        "wheel[2].couplingStiffness",
        "wheel[3].couplingStiffness",
        "wheel[4].couplingStiffness",
    ],
    coupling_damping: ["wheel[1].couplingDamping", "wheel[2].couplingDamping", "wheel[3].couplingDamping", "wheel[4].couplingDamping"],
};

impl BodyMatrices<BODY_DOFS, WHEELS> {
    /// Builds M, C, K and B from validated parameters.
    pub fn new(params: &VehicleParameters) -> Result<Self, ParameterError> {
        params.validate()?;
        let (car, bogie) = (params.car_body_mass, params.bogie_mass);
        let (car_inertia, bogie_inertia) = (params.car_body_pitch_inertia, params.bogie_pitch_inertia);
        let mass = Matrix6::from_diagonal(&Vector6::new(car, car_inertia, bogie, bogie_inertia, bogie, bogie_inertia));
        // Each secondary suspension stretches by e_j = aⱼᵀx = z_bogie,j − (z_car + ℓ_j θ_car).
        let mut secondary = Matrix6::zeros();
        for (j, position) in params.bogie_positions().into_iter().enumerate() {
            let mut a = Vector6::zeros();
            a[CAR_BOUNCE] = -1.0;
            a[CAR_PITCH] = -position;
            a[BOGIE_BOUNCE[j]] = 1.0;
            secondary += a * a.transpose();
        }
        let mut wheel_points = Matrix6x4::zeros();
        for (i, position) in params.wheel_positions().into_iter().enumerate() {
            let bogie = BOGIE_OF_WHEEL[i];
            wheel_points[(BOGIE_BOUNCE[bogie], i)] = 1.0;
            wheel_points[(BOGIE_PITCH[bogie], i)] = position;
        }
        Ok(Self { mass, damping: secondary * params.secondary_damping, stiffness: secondary * params.secondary_stiffness, wheel_points })
    }
}

impl BodyStepper<BODY_DOFS, WHEELS> {
    /// The coach at rest in static equilibrium; `wheel_mass` m_w [kg] (each wheel) only enters
    /// the static wheel loads. The scheme is the caller's (validated as `solver.newmark*`).
    pub fn new(params: &VehicleParameters, wheel_mass: f64, scheme: Newmark) -> Result<Self, ParameterError> {
        let bodies = Bodies::new(params)?;
        positive("wheel.mass", wheel_mass)?;
        Ok(Self::from_matrices(bodies, static_wheel_loads(params, wheel_mass), scheme, &WHEEL_POINT_NAMES))
    }

    /// The car body's and the bogie frames' motion as outputs (`carBody.*`, `bogie[j].*`).
    pub fn body_outputs(&self) -> (CarBodyOutputs, [BogieOutputs; BOGIES]) {
        body_outputs(self.displacement().as_slice(), self.acceleration().as_slice())
    }
}

/// The car body's and the bogie frames' motion from a displacement and an acceleration vector
/// whose first [`BODY_DOFS`] entries are the body coordinates x (as [`VehicleBodies`] and
/// [`CarOnWheels`] hold them).
fn body_outputs(displacement: &[f64], acceleration: &[f64]) -> (CarBodyOutputs, [BogieOutputs; BOGIES]) {
    let car_body = CarBodyOutputs {
        displacement: displacement[CAR_BOUNCE],
        acceleration: acceleration[CAR_BOUNCE],
        pitch: displacement[CAR_PITCH],
        ..Default::default()
    };
    let bogies = std::array::from_fn(|j| BogieOutputs {
        displacement: displacement[BOGIE_BOUNCE[j]],
        pitch: displacement[BOGIE_PITCH[j]],
        roll: 0.0,
    });
    (car_body, bogies)
}

// --- the car on its wheels -----------------------------------------------------------------

/// The half coach's six bodies on its four wheels (the monolithic model), ten DOFs.
pub type CarOnWheels = OnWheels<BODY_DOFS, CAR_ON_WHEELS_DOFS>;
/// The saved motion of the car on its wheels (FMU state).
pub type CarOnWheelsState = OnWheelsState<CAR_ON_WHEELS_DOFS>;

/// The saved motion of bodies on the four wheels (FMU state), N coordinates.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "camelCase", bound(serialize = "[f64; N]: Serialize", deserialize = "[f64; N]: Deserialize<'de>"))]
pub struct OnWheelsState<const N: usize> {
    /// The six body coordinates (as [`VehicleBodiesState::displacement`], from static
    /// equilibrium), then the four absolute wheel displacements z_w,i [m].
    pub displacement: [f64; N],
    /// Velocities [m/s, rad/s].
    pub velocity: [f64; N],
    /// Accelerations [m/s², rad/s²].
    pub acceleration: [f64; N],
    /// Primary suspension references z̄_i [m] (the wheels' static displacements).
    pub references: [f64; WHEELS],
}

impl<const N: usize> OnWheelsState<N> {
    /// Whether every coordinate, rate and reference is finite (what
    /// [`CarOnWheels::set_state`] takes).
    pub fn is_finite(&self) -> bool {
        all_finite(&self.displacement) && all_finite(&self.velocity) && all_finite(&self.acceleration) && all_finite(&self.references)
    }
}

/// One step size's Newmark map of the car on its wheels (loads: the four wheel forces Q − F).
#[derive(Debug, Clone)]
struct OnWheelsStep<const N: usize> {
    gains: Gains<N, WHEELS>,
    /// S⁻¹EQ: the end-of-step acceleration of the static loads alone [m/s², rad/s²].
    static_acceleration: SVector<f64, N>,
    /// βh² EᵀS⁻¹E: the wheels' displacement per unit upward contact force [m/N].
    flexibility: Matrix4<f64>,
}

/// A step prepared up to the unknown contact forces.
#[derive(Debug, Clone, Copy)]
struct OnWheelsPrediction<const N: usize> {
    step: usize,
    displacement: SVector<f64, N>,
    velocity: SVector<f64, N>,
    /// End-of-step acceleration without the contact forces [m/s², rad/s²].
    acceleration: SVector<f64, N>,
}

/// The six bodies with the four wheels on their primary suspensions (the monolithic model):
/// y = [x (six body DOFs from static equilibrium), z_w,0…z_w,3 (absolute, m)], ten DOFs,
///
///   M_y ÿ + C_y ẏ + K_y y = f − E F,
///
/// with the wheel equations m_w z̈_w,i = P_i − F_i, the body equations M ẍ + C ẋ + K x = B (Q − P),
/// F_i [N] the contact forces (upward on wheel i) and E = [0; I] picking the wheels.
///
/// A step of h: [`prepare`](Self::prepare), [`predict`](Self::predict) (the wheels' end-of-step
/// displacements as an affine function of F), the caller solves the contacts, then
/// [`correct`](Self::correct) with the solved F.
#[derive(Debug, Clone)]
pub struct OnWheels<const B: usize, const N: usize> {
    bodies: BodyMatrices<B, WHEELS>,
    wheels: [Wheel; WHEELS],
    loads: [f64; WHEELS],
    references: [f64; WHEELS],
    scheme: Newmark,
    mass: SMatrix<f64, N, N>,
    damping: SMatrix<f64, N, N>,
    stiffness: SMatrix<f64, N, N>,
    displacement: SVector<f64, N>,
    velocity: SVector<f64, N>,
    acceleration: SVector<f64, N>,
    steps: StepCache<OnWheelsStep<N>>,
    current: Option<usize>,
    prediction: Option<OnWheelsPrediction<N>>,
}

/// The 10×10 matrix of the bodies' `body` matrix plus the primary suspensions' `primary_i`
/// (k_r or c_r of each wheel) between the bogie points and the wheels.
fn with_primary<const B: usize, const N: usize>(
    body: &SMatrix<f64, B, B>,
    points: &SMatrix<f64, B, WHEELS>,
    primary: [f64; WHEELS],
) -> SMatrix<f64, N, N> {
    let diagonal = Matrix4::from_diagonal(&Vector4::from(primary));
    let mut full = SMatrix::<f64, N, N>::zeros();
    full.fixed_view_mut::<B, B>(0, 0).copy_from(&(body + points * diagonal * points.transpose()));
    full.fixed_view_mut::<B, WHEELS>(0, B).copy_from(&(-points * diagonal));
    full.fixed_view_mut::<WHEELS, B>(B, 0).copy_from(&(-diagonal * points.transpose()));
    full.fixed_view_mut::<WHEELS, WHEELS>(B, B).copy_from(&diagonal);
    full
}

impl CarOnWheels {
    /// The coach on its four wheels (mass m_w, primary k_r, c_r each, wheel i = `wheels[i]`) with
    /// static wheel loads `loads` Q_i [N] (normally [`static_wheel_loads`]), at rest with every
    /// wheel at displacement 0 until [`set_static`](Self::set_static) places it.
    pub fn new(params: &VehicleParameters, wheels: [Wheel; WHEELS], loads: [f64; WHEELS], scheme: Newmark) -> Result<Self, ParameterError> {
        Self::from_bodies(Bodies::new(params)?, wheels, loads, scheme)
    }

    /// The car body's and the bogie frames' motion as outputs (`carBody.*`, `bogie[j].*`).
    pub fn body_outputs(&self) -> (CarBodyOutputs, [BogieOutputs; BOGIES]) {
        body_outputs(self.displacement.as_slice(), self.acceleration.as_slice())
    }

    /// The six bodies' motion alone (as [`BodyStepper::state`] holds it).
    pub fn bodies_state(&self) -> VehicleBodiesState {
        VehicleBodiesState {
            displacement: self.bodies_vector(&self.displacement).into(),
            velocity: self.bodies_vector(&self.velocity).into(),
            acceleration: self.bodies_vector(&self.acceleration).into(),
        }
    }
}

impl<const B: usize, const N: usize> OnWheels<B, N> {
    /// B body DOFs (`bodies`, N = B + 4) on the four wheels (wheel i = `wheels[i]` under bogie
    /// point i) with static wheel loads `loads` Q_i [N], at rest with every wheel at
    /// displacement 0 until [`set_static`](Self::set_static) places it.
    pub fn from_bodies(
        bodies: BodyMatrices<B, WHEELS>,
        wheels: [Wheel; WHEELS],
        loads: [f64; WHEELS],
        scheme: Newmark,
    ) -> Result<Self, ParameterError> {
        assert_eq!(N, B + WHEELS, "the bodies' DOFs and the four wheels'");
        for (i, wheel) in wheels.iter().enumerate() {
            positive(WHEEL_MASS_NAMES[i], wheel.mass)?;
            non_negative(WHEEL_STIFFNESS_NAMES[i], wheel.stiffness)?;
            non_negative(WHEEL_DAMPING_NAMES[i], wheel.damping)?;
            non_negative(STATIC_LOAD_NAMES[i], loads[i])?;
        }
        let mut mass = SMatrix::<f64, N, N>::zeros();
        mass.fixed_view_mut::<B, B>(0, 0).copy_from(&bodies.mass);
        for (i, wheel) in wheels.iter().enumerate() {
            mass[(B + i, B + i)] = wheel.mass;
        }
        let damping = with_primary(&bodies.damping, &bodies.wheel_points, wheels.map(|w| w.damping));
        let stiffness = with_primary(&bodies.stiffness, &bodies.wheel_points, wheels.map(|w| w.stiffness));
        Ok(Self {
            bodies,
            wheels,
            loads,
            references: [0.0; WHEELS],
            scheme,
            mass,
            damping,
            stiffness,
            displacement: SVector::<f64, N>::zeros(),
            velocity: SVector::<f64, N>::zeros(),
            acceleration: SVector::<f64, N>::zeros(),
            steps: StepCache::default(),
            current: None,
            prediction: None,
        })
    }

    /// Places the coach at rest in static equilibrium with wheel i at `wheel_displacements[i]`
    /// [m] (absolute: rail deflection plus Hertz compression under the static loads), which also
    /// becomes its primary suspension's reference z̄_i. With contact forces F_i = Q_i the coach
    /// then stays exactly at rest.
    pub fn set_static(&mut self, wheel_displacements: [f64; WHEELS]) {
        self.references = wheel_displacements;
        self.reset();
    }

    /// Makes h [s] the current step size, factorising the effective matrix the first time h is
    /// seen (the last [`crate::integrators::newmark::STEP_CACHE_SIZE`] step sizes are kept).
    pub fn prepare(&mut self, h: f64) -> Result<(), ModelError> {
        check_step(h)?;
        if self.current.is_some_and(|i| self.steps.get(i).gains.h.to_bits() == h.to_bits()) {
            return Ok(());
        }
        let (mass, damping, stiffness, scheme) = (&self.mass, &self.damping, &self.stiffness, self.scheme);
        let loads = Vector4::from(self.loads);
        let index = self.steps.get_or_build(h, || {
            let mut wheels = SMatrix::<f64, N, WHEELS>::zeros();
            wheels.fixed_view_mut::<WHEELS, WHEELS>(B, 0).fill_with_identity();
            let gains = Gains::new(mass, damping, stiffness, &wheels, h, scheme)?;
            let flexibility = gains.load.fixed_view::<WHEELS, WHEELS>(B, 0) * (scheme.beta * h * h);
            Ok(OnWheelsStep { static_acceleration: gains.load * loads, flexibility, gains })
        })?;
        self.current = Some(index);
        Ok(())
    }

    /// First half of a step of the prepared size h: returns `free` [m] and `flexibility` [m/N]
    /// such that the wheels' displacements at the end of the step are z_w = free − flexibility · F
    /// for the contact forces F [N] (upward on the wheels) that the caller then solves.
    ///
    /// # Panics
    /// When no step size was prepared.
    pub fn predict(&mut self) -> ([f64; WHEELS], Matrix4<f64>) {
        let index = self.current.expect("CarOnWheels::prepare(h) must be called before predict()");
        let step = self.steps.get(index);
        let h = step.gains.h;
        let (y, v) = predictors(&self.displacement, &self.velocity, &self.acceleration, h, self.scheme);
        // In deviation u = y − [0; z̄] from static equilibrium, where the static loads balance
        // gravity and the preloads exactly: at rest u = 0 and only S⁻¹EQ remains.
        let mut deviation = y;
        for i in 0..WHEELS {
            deviation[B + i] -= self.references[i];
        }
        let acceleration = step.static_acceleration - step.gains.damping * v - step.gains.stiffness * deviation;
        let beta_h2 = self.scheme.beta * h * h;
        let free = std::array::from_fn(|i| y[B + i] + beta_h2 * acceleration[B + i]);
        self.prediction = Some(OnWheelsPrediction { step: index, displacement: y, velocity: v, acceleration });
        (free, step.flexibility)
    }

    /// Completes the predicted step with the solved contact forces F_i [N] (upward on wheel i).
    ///
    /// # Panics
    /// When [`predict`](Self::predict) was not called first.
    pub fn correct(&mut self, forces: &[f64; WHEELS]) {
        let prediction = self.prediction.take().expect("CarOnWheels::predict() must be called before correct()");
        let step = self.steps.get(prediction.step);
        let h = step.gains.h;
        let acceleration = prediction.acceleration - step.gains.load * Vector4::from(*forces);
        self.displacement = prediction.displacement + acceleration * (self.scheme.beta * h * h);
        self.velocity = prediction.velocity + acceleration * (self.scheme.gamma * h);
        self.acceleration = acceleration;
    }

    fn bodies_vector(&self, y: &SVector<f64, N>) -> SVector<f64, B> {
        y.fixed_rows::<B>(0).into_owned()
    }

    /// The primary suspension forces P_i [N] (downward on wheel i, the wheel model's
    /// `suspensionForce`): P_i = Q_i − k_r (z_w − z_bp − z̄_i) − c_r (ż_w − ż_bp).
    pub fn suspension_forces(&self) -> [f64; WHEELS] {
        let points = self.bodies.bogie_points(&self.bodies_vector(&self.displacement));
        let point_velocities = self.bodies.bogie_points(&self.bodies_vector(&self.velocity));
        std::array::from_fn(|i| {
            let Wheel { stiffness, damping, .. } = self.wheels[i];
            let j = B + i;
            self.loads[i]
                - (stiffness * (self.displacement[j] - points[i] - self.references[i]) + damping * (self.velocity[j] - point_velocities[i]))
        })
    }

    /// Wheel displacements z_w,i [m] (absolute, SPEC §2).
    pub fn wheel_displacements(&self) -> [f64; WHEELS] {
        std::array::from_fn(|i| self.displacement[B + i])
    }

    /// Wheel velocities ż_w,i [m/s].
    pub fn wheel_velocities(&self) -> [f64; WHEELS] {
        std::array::from_fn(|i| self.velocity[B + i])
    }

    /// Wheel accelerations z̈_w,i [m/s²].
    pub fn wheel_accelerations(&self) -> [f64; WHEELS] {
        std::array::from_fn(|i| self.acceleration[B + i])
    }

    /// Static wheel loads Q_i [N].
    pub fn static_loads(&self) -> [f64; WHEELS] {
        self.loads
    }

    /// Primary suspension references z̄_i [m] (the wheels' static displacements).
    pub fn references(&self) -> [f64; WHEELS] {
        self.references
    }

    /// Displacement of the bogie point above each wheel z_bp,i [m].
    pub fn bogie_point_displacements(&self) -> [f64; WHEELS] {
        self.bodies.bogie_points(&self.bodies_vector(&self.displacement))
    }

    /// Velocity of the bogie point above each wheel ż_bp,i [m/s].
    pub fn bogie_point_velocities(&self) -> [f64; WHEELS] {
        self.bodies.bogie_points(&self.bodies_vector(&self.velocity))
    }

    /// The body coordinates x of the state now [m, rad] (from static equilibrium), their
    /// velocities and accelerations.
    pub fn bodies_motion(&self) -> (SVector<f64, B>, SVector<f64, B>, SVector<f64, B>) {
        (self.bodies_vector(&self.displacement), self.bodies_vector(&self.velocity), self.bodies_vector(&self.acceleration))
    }

    /// The body matrices.
    pub fn bodies(&self) -> &BodyMatrices<B, WHEELS> {
        &self.bodies
    }

    /// The ten-DOF mass M_y [kg, kg·m²], damping C_y and stiffness K_y matrices.
    pub fn matrices(&self) -> (&SMatrix<f64, N, N>, &SMatrix<f64, N, N>, &SMatrix<f64, N, N>) {
        (&self.mass, &self.damping, &self.stiffness)
    }

    /// Number of factorisations made so far (one per distinct step size while it stays cached).
    pub fn factorisations(&self) -> usize {
        self.steps.builds
    }

    /// The motion and the references, to save (FMU state; saved between steps).
    pub fn state(&self) -> OnWheelsState<N> {
        OnWheelsState {
            displacement: self.displacement.into(),
            velocity: self.velocity.into(),
            acceleration: self.acceleration.into(),
            references: self.references,
        }
    }

    /// Restores a saved state (dropping a pending prediction); a non-finite one is refused and
    /// the state left as it was.
    pub fn set_state(&mut self, state: &OnWheelsState<N>) -> Result<(), ModelError> {
        if !state.is_finite() {
            return Err(ModelError::State { reason: "car-on-wheels state is not finite".into() });
        }
        self.displacement = state.displacement.into();
        self.velocity = state.velocity.into();
        self.acceleration = state.acceleration.into();
        self.references = state.references;
        self.prediction = None;
        Ok(())
    }

    /// Back to rest in static equilibrium at the references of the last
    /// [`set_static`](Self::set_static) (the factorisations are kept).
    pub fn reset(&mut self) {
        self.displacement = SVector::<f64, N>::zeros();
        for i in 0..WHEELS {
            self.displacement[B + i] = self.references[i];
        }
        self.velocity = SVector::<f64, N>::zeros();
        self.acceleration = SVector::<f64, N>::zeros();
        self.prediction = None;
    }
}

// --- the co-simulated coach (Vehicle.fmu) ----------------------------------------------------

impl Couplings<WHEELS> {
    /// Refuses a negative or non-finite value, naming it (`wheel[i].couplingStiffness`,
    /// `wheel[i].couplingDamping`).
    pub fn validate(&self) -> Result<(), ParameterError> {
        self.validate_named(&WHEEL_POINT_NAMES)
    }
}

/// The wheel's mass, the one wheel parameter the bodies need (for the static loads):
/// FMI `wheel.mass`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "camelCase", default)]
pub struct WheelMass {
    /// Wheel mass m_w [kg], each wheel.
    pub mass: f64,
}

impl Default for WheelMass {
    fn default() -> Self {
        Self { mass: crate::params::Wheel::default().mass }
    }
}

/// Parameters of the co-simulated coach (`Vehicle.fmu`), nested as their FMI names read:
/// `vehicle.*`, `wheel.mass`, `solver.*` (the internal step and the Newmark pair).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, Default)]
#[serde(rename_all = "camelCase", default)]
pub struct CoachParameters {
    pub vehicle: VehicleParameters,
    pub wheel: WheelMass,
    pub solver: crate::params::Solver,
    /// The interface Jacobian (`wheel[i].coupling*`).
    pub coupling: Couplings,
}

impl CoachParameters {
    /// Refuses a set the coach cannot compute, naming the parameter.
    pub fn validate(&self) -> Result<(), ParameterError> {
        self.vehicle.validate()?;
        positive("wheel.mass", self.wheel.mass)?;
        self.coupling.validate()?;
        self.solver.validate()
    }

    fn scheme(&self) -> Newmark {
        Newmark { gamma: self.solver.newmark_gamma, beta: self.solver.newmark_beta }
    }
}

/// Inputs of the co-simulated coach, held over a communication step: P_i [N], wheel 1 … 4,
/// the wheel model's `wheel[i].suspensionForce` itself (the convention of
/// [`SuspensionForces`]: the total force on the wheel, P_i = Q_i at rest).
pub type CoachInputs = SuspensionForces<WHEELS>;

impl Default for SuspensionForces<WHEELS> {
    /// At rest under the default coach: P_i = Q_i = 61 128.5625 N.
    fn default() -> Self {
        Self { suspension_forces: static_wheel_loads(&VehicleParameters::default(), WheelMass::default().mass) }
    }
}

impl SuspensionForces<WHEELS> {
    /// Refuses a non-finite force or one beyond ±[`MAX_SUSPENSION_FORCE`], naming it.
    pub fn validate(&self) -> Result<(), InputError> {
        self.validate_named(&WHEEL_POINT_NAMES)
    }
}

/// What the co-simulated coach reports.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
#[serde(rename_all = "camelCase")]
pub struct CoachOutputs {
    /// Displacement of the bogie point above each wheel z_bp,i [m] (`wheel[i].bogieDisplacement`).
    pub bogie_displacement: [f64; WHEELS],
    /// Its velocity [m/s] (`wheel[i].bogieVelocity`).
    pub bogie_velocity: [f64; WHEELS],
    /// Static wheel loads Q_i [N] (`wheel[i].staticLoad`), constant.
    pub static_load: [f64; WHEELS],
    /// The car body (`carBody.*`).
    pub car_body: CarBodyOutputs,
    /// The bogie frames (`bogie[j].*`).
    pub bogies: [BogieOutputs; BOGIES],
}

/// The saved run of the co-simulated coach.
pub type CoachState = RunState<BODY_DOFS, WHEELS>;

/// One run of the co-simulated coach (`Vehicle.fmu`): [`VehicleBodies`] stepped with a fixed
/// internal step (`solver.timeStep`, the communication step split as the track model splits
/// it), the suspension forces held (or ramped) over each communication step, the interface
/// Jacobian anchored at the previous communication point ([`BodiesRun::advance`]): the one
/// [`BodiesRun`] at the half coach's size.
pub type CoachRun = BodiesRun<CoachParameters, BODY_DOFS, WHEELS>;

impl BodiesRun<CoachParameters, BODY_DOFS, WHEELS> {
    /// The coach at rest in static equilibrium (the inputs are only checked and kept).
    pub fn new(params: &CoachParameters, inputs: &CoachInputs) -> Result<Self, ModelError> {
        params.validate()?;
        let bodies = VehicleBodies::new(&params.vehicle, params.wheel.mass, params.scheme())?.with_coupling(&params.coupling)?;
        Self::from_parts(*params, bodies, params.solver.time_step, inputs)
    }

    /// The outputs now.
    pub fn outputs(&self) -> CoachOutputs {
        let b = self.bodies();
        let (car_body, bogies) = b.body_outputs();
        CoachOutputs {
            bogie_displacement: b.bogie_point_displacements(),
            bogie_velocity: b.bogie_point_velocities(),
            static_load: b.static_loads(),
            car_body,
            bogies,
        }
    }

    /// The rate of every output now [unit/s], in the outputs' own layout (see
    /// [`CoachOutputs`]): the bogie points' velocity and acceleration, 0 for the static loads,
    /// the car body's velocity, jerk and pitch rate, the bogie frames' velocity and pitch rate;
    /// exact for the bodies' equations with the forces held (the derivatives a host sets hold
    /// for one step only).
    pub fn output_rates(&self) -> CoachOutputs {
        let b = self.bodies();
        let (velocity, jerk) = self.rates();
        let (car_body, bogies) = body_outputs(velocity.as_slice(), jerk.as_slice());
        CoachOutputs {
            bogie_displacement: b.bogie_point_velocities(),
            bogie_velocity: b.bogie_point_accelerations(),
            static_load: [0.0; WHEELS],
            car_body,
            bogies,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn defaults_validate_and_each_bad_value_is_named() {
        assert_eq!(VehicleParameters::default().validate(), Ok(()));
        type Spoil = fn(&mut VehicleParameters);
        let cases: [(&str, Spoil); 10] = [
            ("vehicle.carBodyMass", |p| p.car_body_mass = 0.0),
            ("vehicle.carBodyPitchInertia", |p| p.car_body_pitch_inertia = f64::NAN),
            ("vehicle.bogieMass", |p| p.bogie_mass = -1.0),
            ("vehicle.bogiePitchInertia", |p| p.bogie_pitch_inertia = f64::INFINITY),
            ("vehicle.secondaryStiffness", |p| p.secondary_stiffness = 0.0),
            ("vehicle.secondaryDamping", |p| p.secondary_damping = -1.0),
            ("vehicle.bogieSpacing", |p| p.bogie_spacing = 0.0),
            ("vehicle.wheelbase", |p| p.wheelbase = 19.0),
            ("vehicle.wheelbase", |p| p.wheelbase = -2.5),
            ("vehicle.gravity", |p| p.gravity = 0.0),
        ];
        for (expected, spoil) in cases {
            let mut p = VehicleParameters::default();
            spoil(&mut p);
            match p.validate() {
                Err(ParameterError::OutOfRange { name, .. }) => assert_eq!(name, expected),
                other => panic!("{expected}: {other:?}"),
            }
        }
        let zero_damping = VehicleParameters { secondary_damping: 0.0, ..Default::default() };
        assert_eq!(zero_damping.validate(), Ok(()));
    }

    #[test]
    fn serde_uses_the_fmi_names_and_fills_defaults() {
        let p: VehicleParameters = serde_json::from_str(r#"{"carBodyMass": 30000.0, "wheelbase": 2.0}"#).unwrap();
        assert_eq!(p.car_body_mass, 30_000.0);
        assert_eq!(p.wheelbase, 2.0);
        assert_eq!(p.bogie_spacing, 19.0);
        let json = serde_json::to_value(VehicleParameters::default()).unwrap();
        let keys: Vec<&str> = json.as_object().unwrap().keys().map(String::as_str).collect();
        for key in [
            "carBodyMass",
            "carBodyPitchInertia",
            "bogieMass",
            "bogiePitchInertia",
            "secondaryStiffness",
            "secondaryDamping",
            "bogieSpacing",
            "wheelbase",
            "gravity",
        ] {
            assert!(keys.contains(&key), "{key} missing from {keys:?}");
        }
        assert_eq!(keys.len(), 9);
    }

    #[test]
    fn static_loads_balance_every_body_for_an_unequal_coach() {
        // Statics by hand: total weight and the moments about the car centre and each bogie centre.
        let p = VehicleParameters { wheelbase: 3.1, bogie_spacing: 17.3, ..Default::default() };
        let wheel_mass = 500.0;
        let q = static_wheel_loads(&p, wheel_mass);
        let g = p.gravity;
        let total: f64 = q.iter().sum();
        let weight = (p.car_body_mass + 2.0 * p.bogie_mass + 4.0 * wheel_mass) * g;
        assert!((total - weight).abs() <= 1e-12 * weight);
        let centre = 0.5 * (p.bogie_spacing + p.wheelbase);
        let moment: f64 = q.iter().zip(p.wheel_offsets()).map(|(q, x)| q * (x - centre)).sum();
        assert!(moment.abs() <= 1e-12 * weight * centre, "moment {moment}");
        for bogie in 0..2 {
            let (a, b) = (q[2 * bogie], q[2 * bogie + 1]);
            assert!((a - b).abs() <= 1e-12 * a, "bogie {bogie}: {a} {b}");
        }
    }

    #[test]
    fn matrices_are_symmetric_and_rigid_motion_strains_nothing() {
        let bodies = Bodies::new(&VehicleParameters::default()).unwrap();
        assert_eq!(bodies.stiffness, bodies.stiffness.transpose());
        assert_eq!(bodies.damping, bodies.damping.transpose());
        // The whole coach bouncing, or pitching as one rigid body (bogies following the car's
        // line and pitching with it), stretches no secondary spring.
        let [front, rear] = VehicleParameters::default().bogie_positions();
        let bounce = Vector6::new(1.0, 0.0, 1.0, 0.0, 1.0, 0.0);
        let pitch = Vector6::new(0.0, 1.0, front, 1.0, rear, 1.0);
        assert!((bodies.stiffness * bounce).norm() <= 1e-9);
        assert!((bodies.stiffness * pitch).norm() <= 1e-9);
        // B's transpose gives the bogie points: pitching bogie 2 by 1 mrad lifts wheel 2's point
        // (ahead of the centre) by b/2 mrad and lowers wheel 3's.
        let mut x = Vector6::zeros();
        x[BOGIE_PITCH[1]] = 1e-3;
        let points = bodies.bogie_points(&x);
        assert_eq!(points, [0.0, 0.0, -1.25e-3, 1.25e-3]);
    }

    #[test]
    fn refused_inputs_leave_the_state_alone() {
        let mut v = VehicleBodies::new(&VehicleParameters::default(), 311.0, AVERAGE_ACCELERATION).unwrap();
        let q = v.static_loads();
        v.step(1e-3, &[q[0] - 1e4, q[1], q[2], q[3]]).unwrap();
        let saved = v.state();
        assert!(matches!(v.step(1e-3, &[q[0], f64::NAN, q[2], q[3]]), Err(ModelError::Input(_))));
        assert!(matches!(v.step(0.0, &q), Err(ModelError::BadInterval { .. })));
        assert!(matches!(v.step(f64::INFINITY, &q), Err(ModelError::BadInterval { .. })));
        assert_eq!(v.state(), saved);
        let mut bad = saved;
        bad.velocity[2] = f64::NAN;
        assert!(v.set_state(&bad).is_err());
        assert_eq!(v.state(), saved);
    }

    #[test]
    fn one_factorisation_per_distinct_step_size() {
        let mut v = VehicleBodies::new(&VehicleParameters::default(), 311.0, AVERAGE_ACCELERATION).unwrap();
        let q = v.static_loads();
        for _ in 0..10 {
            v.step(1e-4, &q).unwrap();
            v.step(2e-4, &q).unwrap();
        }
        assert_eq!(v.factorisations(), 2);
        let wheel = Wheel { mass: 311.0, stiffness: 2.21e6, damping: 165.96e3 };
        let mut car = CarOnWheels::new(&VehicleParameters::default(), [wheel; 4], q, AVERAGE_ACCELERATION).unwrap();
        for h in [1e-4, 1e-4, 5e-5, 1e-4] {
            car.prepare(h).unwrap();
            car.predict();
            car.correct(&q);
        }
        assert_eq!(car.factorisations(), 2);
    }

    /// A wheel side whose force is exactly linear in the bogie point's motion,
    /// P_i = Q_i + k (z_bp,i) + c ż_bp,i + F_i (the wheels held still on a rigid rail, F_i a
    /// constant extra load): the interface Jacobian k_c = k, c_c = c then makes a coarse
    /// communication step exact, to round-off, whatever its length; plain Jacobi at the same
    /// step drifts far from it.
    fn linear_wheels(params: &CoachParameters, step: f64, stop: f64) -> CoachOutputs {
        let (k, c) = (2.21e6, 165.96e3);
        let mut run = CoachRun::new(params, &CoachInputs::default()).unwrap();
        let q = static_wheel_loads(&params.vehicle, params.wheel.mass);
        let extra = [-2.0e4, 0.0, 0.0, 0.0];
        let steps = (stop / step).round() as usize;
        // A Jacobi host: the wheels' forces at t_n come from the bogie motion they were given
        // at the previous point (held over their last step).
        let mut given = run.outputs();
        for _ in 0..steps {
            let forces = std::array::from_fn(|i| q[i] + k * given.bogie_displacement[i] + c * given.bogie_velocity[i] + extra[i]);
            given = run.outputs();
            run.advance(step, &CoachInputs { suspension_forces: forces }).unwrap();
        }
        run.outputs()
    }

    #[test]
    fn the_interface_jacobian_makes_a_linear_coupling_exact_at_any_step() {
        let coupled =
            CoachParameters { coupling: Couplings { stiffness: [2.21e6; WHEELS], damping: [165.96e3; WHEELS] }, ..Default::default() };
        let reference = linear_wheels(&coupled, 1e-4, 0.06);
        for step in [2e-3, 5e-3, 1e-2] {
            let o = linear_wheels(&coupled, step, 0.06);
            for i in 0..WHEELS {
                let (a, b) = (o.bogie_displacement[i], reference.bogie_displacement[i]);
                assert!((a - b).abs() <= 1e-9 * reference.bogie_displacement[0].abs(), "H = {step}: wheel {i}: {a} against {b}");
            }
        }
        // The bogie sinks under the extra 20 kN: the comparison is of a real motion.
        assert!(reference.bogie_displacement[0] > 1e-4, "{:?}", reference.bogie_displacement);
        // Plain Jacobi holds the force over the step: at 5 ms it is off by far more.
        let plain = linear_wheels(&CoachParameters::default(), 5e-3, 0.06);
        let plain_reference = linear_wheels(&CoachParameters::default(), 1e-4, 0.06);
        let error = (plain.bogie_displacement[0] - plain_reference.bogie_displacement[0]).abs();
        let coupled_error = (linear_wheels(&coupled, 5e-3, 0.06).bogie_displacement[0] - reference.bogie_displacement[0]).abs();
        assert!(
            error > 1e-4 * reference.bogie_displacement[0] && error > 1e3 * coupled_error,
            "plain Jacobi at 5 ms: {error}, coupled {coupled_error}"
        );
    }

    #[test]
    fn zero_coupling_is_plain_jacobi_bit_for_bit() {
        let params = CoachParameters::default();
        let mut run = CoachRun::new(&params, &CoachInputs::default()).unwrap();
        let mut bodies = VehicleBodies::new(&params.vehicle, params.wheel.mass, AVERAGE_ACCELERATION).unwrap();
        let q = bodies.static_loads();
        for k in 0..200 {
            let forces = [q[0] + 1e3 * (k as f64 * 0.1).sin(), q[1], q[2] - 500.0, q[3]];
            run.advance(1e-3, &CoachInputs { suspension_forces: forces }).unwrap();
            for _ in 0..10 {
                bodies.step(1e-4, &forces).unwrap();
            }
        }
        assert_eq!(run.save_state().bodies, bodies.state());
    }

    #[test]
    fn a_ramped_step_is_the_fine_steps_of_its_ramp() {
        for coupling in [Couplings::default(), Couplings { stiffness: [1e6; WHEELS], damping: [1e5; WHEELS] }] {
            let params = CoachParameters { coupling, ..Default::default() };
            let q = CoachInputs::default().suspension_forces;
            let (start, end) = ([q[0] - 3e3, q[1], q[2], q[3] + 1e3], [q[0] + 2e3, q[1] - 1e3, q[2], q[3]]);
            let mut ramped = CoachRun::new(&params, &CoachInputs::default()).unwrap();
            ramped.advance(2e-3, &CoachInputs { suspension_forces: start }).unwrap();
            let mut fine = ramped.clone();
            let anchor_rates: [f64; WHEELS] = {
                let (v, a) = (fine.bodies.bogie_point_velocities(), fine.bodies.bogie_point_accelerations());
                std::array::from_fn(|i| coupling.stiffness[i] * v[i] + coupling.damping[i] * a[i])
            };
            // The coupling is anchored at the previous communication point's bogie motion.
            let anchor = fine.given;
            fine.given = fine.bodies.anchor();
            ramped.advance_ramped(1e-3, &CoachInputs { suspension_forces: start }, &CoachInputs { suspension_forces: end }).unwrap();
            // By hand: ten internal steps, each under the force at its end, the coupled part
            // taken out of the ramp.
            for k in 1..=10 {
                let tau = 1e-4 * k as f64;
                let forces = std::array::from_fn(|i| start[i] + ((end[i] - start[i]) / 1e-3 - anchor_rates[i]) * tau);
                if coupling.is_zero() {
                    fine.bodies.step(1e-4, &forces).unwrap();
                } else {
                    fine.bodies.step_coupled(1e-4, &forces, &anchor).unwrap();
                }
            }
            let (a, b) = (ramped.save_state().bodies, fine.save_state().bodies);
            for k in 0..BODY_DOFS {
                assert!(
                    (a.displacement[k] - b.displacement[k]).abs() <= 1e-15 + 1e-12 * b.displacement[k].abs(),
                    "{coupling:?}: {a:?} {b:?}"
                );
            }
            // The same ramp with equal ends is the held step, bit for bit.
            let mut held = CoachRun::new(&params, &CoachInputs::default()).unwrap();
            let mut same = held.clone();
            held.advance(1e-3, &CoachInputs { suspension_forces: start }).unwrap();
            same.advance_ramped(1e-3, &CoachInputs { suspension_forces: start }, &CoachInputs { suspension_forces: start }).unwrap();
            assert_eq!(held.save_state(), same.save_state());
        }
    }

    #[test]
    fn output_rates_are_the_time_derivatives_of_the_outputs() {
        for coupling in [Couplings::default(), Couplings { stiffness: [2.21e6; WHEELS], damping: [165.96e3; WHEELS] }] {
            let params =
                CoachParameters { coupling, solver: crate::params::Solver { time_step: 1e-7, ..Default::default() }, ..Default::default() };
            let mut run = CoachRun::new(&params, &CoachInputs::default()).unwrap();
            let q = CoachInputs::default().suspension_forces;
            // The force on the bodies must go on smoothly through the next communication
            // point: held for plain Jacobi; for the coupled bodies, the force of wheels held
            // still, P = Q + k z_bp + c ż_bp + ΔP, exactly what the coupling continues.
            let (k, c) = (coupling.stiffness[0], coupling.damping[0]);
            let push = |o: &CoachOutputs| CoachInputs {
                suspension_forces: std::array::from_fn(|i| {
                    q[i] + [-2e4, 5e3, 0.0, -1e4][i] + k * o.bogie_displacement[i] + c * o.bogie_velocity[i]
                }),
            };
            for _ in 0..50 {
                let inputs = if coupling.is_zero() { push(&CoachOutputs::default()) } else { push(&run.outputs()) };
                run.advance(1e-3, &inputs).unwrap();
            }
            let (before, rates) = (run.outputs(), run.output_rates());
            // The outputs a short time on.
            let dt = 1e-6;
            let after = {
                let mut r = run.clone();
                let inputs = if coupling.is_zero() { push(&CoachOutputs::default()) } else { push(&before) };
                r.advance(dt, &inputs).unwrap();
                r.outputs()
            };
            let check = |name: &str, a: f64, b: f64, rate: f64| {
                let difference = (b - a) / dt;
                assert!(
                    (difference - rate).abs() <= 1e-3 * rate.abs().max(1e-9),
                    "{name} ({coupling:?}): rate {rate} against {difference}"
                );
            };
            for i in 0..WHEELS {
                check("bogieDisplacement", before.bogie_displacement[i], after.bogie_displacement[i], rates.bogie_displacement[i]);
                check("bogieVelocity", before.bogie_velocity[i], after.bogie_velocity[i], rates.bogie_velocity[i]);
            }
            check("carBody.displacement", before.car_body.displacement, after.car_body.displacement, rates.car_body.displacement);
            check("carBody.acceleration", before.car_body.acceleration, after.car_body.acceleration, rates.car_body.acceleration);
            check("carBody.pitch", before.car_body.pitch, after.car_body.pitch, rates.car_body.pitch);
            check("bogie[1].pitch", before.bogies[0].pitch, after.bogies[0].pitch, rates.bogies[0].pitch);
            assert_eq!(rates.static_load, [0.0; WHEELS]);
        }
    }

    #[test]
    fn a_negative_coupling_is_refused_by_name() {
        let mut params = CoachParameters::default();
        params.coupling.damping[2] = -1.0;
        match params.validate() {
            Err(ParameterError::OutOfRange { name, .. }) => assert_eq!(name, "wheel[3].couplingDamping"),
            other => panic!("{other:?}"),
        }
    }
}
