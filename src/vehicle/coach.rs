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
//! # Time integration
//!
//! [`WholeCoachBodies`] is the half coach's [`super::VehicleBodies`] for nine DOFs: Newmark in
//! acceleration form with the loads at the end of the step, the same `Gains` and `StepCache`
//! (shared with `super`, nothing there made public).

use nalgebra::{Cholesky, SMatrix, SVector};
use serde::{Deserialize, Serialize};

use super::{check_step, corrected, predictors, Gains, AVERAGE_ACCELERATION};
use crate::error::{InputError, ModelError, ParameterError};
use crate::integrators::newmark::{Newmark, StepCache};
use crate::params::vehicle::{static_wheel_loads as half_coach_wheel_loads, VehicleParameters, BOGIE_OF_WHEEL};
use crate::params::{non_negative, positive};

/// Number of body DOFs of the whole coach: car body and two bogie frames, bounce, pitch, roll.
pub const COACH_DOFS: usize = 9;
/// Number of wheelsets.
pub const WHEELSETS: usize = 4;
/// Number of wheels (bogie points): two per wheelset, index 2i + side (0 left, 1 right).
pub const COACH_WHEELS: usize = 2 * WHEELSETS;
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
/// Index of the left side (y = +a) in a wheelset's pair of wheels.
pub const LEFT: usize = 0;
/// Index of the right side (y = −a).
pub const RIGHT: usize = 1;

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

/// The whole coach's parameters (SPEC §9 defaults; FMI names `vehicle.*`, `suspension.*`,
/// `wheelset.mass`; serde keys the camelCase field names).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "camelCase", default)]
pub struct WholeCoachParameters {
    /// Car body mass m_c [kg]. `vehicle.carBodyMass`, default 41 762 kg.
    pub car_body_mass: f64,
    /// Car body pitch inertia J_c [kg·m²]. `vehicle.carBodyPitchInertia`, default 2.0 × 10⁶.
    pub car_body_pitch_inertia: f64,
    /// Car body roll inertia I_c [kg·m²]. `vehicle.carBodyRollInertia`, default 74 130 (see
    /// the module doc: scaled from the Manchester benchmark, unconfirmed).
    pub car_body_roll_inertia: f64,
    /// Bogie frame mass m_b [kg], each. `vehicle.bogieMass`, default 2 800 kg.
    pub bogie_mass: f64,
    /// Bogie frame pitch inertia J_b [kg·m²]. `vehicle.bogiePitchInertia`, default 2 800.
    pub bogie_pitch_inertia: f64,
    /// Bogie frame roll inertia I_b [kg·m²]. `vehicle.bogieRollInertia`, default 1 844.
    pub bogie_roll_inertia: f64,
    /// Secondary stiffness k_s [N/m] at each bogie side. `vehicle.secondaryStiffness`,
    /// default 0.41 MN/m.
    pub secondary_stiffness: f64,
    /// Secondary damping c_s [N·s/m] at each bogie side. `vehicle.secondaryDamping`,
    /// default 26 kN·s/m.
    pub secondary_damping: f64,
    /// Lateral semi-spacing s [m] of the secondary suspensions. `vehicle.secondaryLateralSemiSpacing`,
    /// default 1.0 m.
    pub secondary_lateral_semi_spacing: f64,
    /// Bogie centre spacing L [m]. `vehicle.bogieSpacing`, default 19 m.
    pub bogie_spacing: f64,
    /// Wheelbase b [m]. `vehicle.wheelbase`, default 2.5 m.
    pub wheelbase: f64,
    /// Gravitational acceleration g [m/s²]. `vehicle.gravity`, default 9.81.
    pub gravity: f64,
    /// Lateral semi-spacing a [m] of the primary suspensions. `suspension.lateralSemiSpacing`,
    /// default 1.0 m.
    pub primary_lateral_semi_spacing: f64,
    /// Primary stiffness k_r [N/m] per side (the paper's). `suspension.stiffness`, default 2.21 MN/m.
    pub primary_stiffness: f64,
    /// Primary damping c_r [N·s/m] per side (the paper's). `suspension.damping`, default 165.96 kN·s/m.
    pub primary_damping: f64,
    /// Wheelset mass [kg] (both wheels). `wheelset.mass`, default 2 × 311 kg.
    pub wheelset_mass: f64,
}

impl Default for WholeCoachParameters {
    fn default() -> Self {
        Self {
            car_body_mass: 41_762.0,
            car_body_pitch_inertia: 2.0e6,
            car_body_roll_inertia: 74_130.0,
            bogie_mass: 2_800.0,
            bogie_pitch_inertia: 2_800.0,
            bogie_roll_inertia: 1_844.0,
            secondary_stiffness: 0.41e6,
            secondary_damping: 26.0e3,
            secondary_lateral_semi_spacing: 1.0,
            bogie_spacing: 19.0,
            wheelbase: 2.5,
            gravity: 9.81,
            primary_lateral_semi_spacing: 1.0,
            primary_stiffness: 2.21e6,
            primary_damping: 165.96e3,
            wheelset_mass: 2.0 * 311.0,
        }
    }
}

impl WholeCoachParameters {
    /// The half coach (one rail's share, SPEC §7.3) of this coach: masses, inertias and the
    /// secondary per bogie halved (exactly, in floating point), the geometry the same.
    pub fn half_coach(&self) -> VehicleParameters {
        VehicleParameters {
            car_body_mass: 0.5 * self.car_body_mass,
            car_body_pitch_inertia: 0.5 * self.car_body_pitch_inertia,
            bogie_mass: 0.5 * self.bogie_mass,
            bogie_pitch_inertia: 0.5 * self.bogie_pitch_inertia,
            secondary_stiffness: self.secondary_stiffness,
            secondary_damping: self.secondary_damping,
            bogie_spacing: self.bogie_spacing,
            wheelbase: self.wheelbase,
            gravity: self.gravity,
        }
    }

    /// Refuses a parameter set the coach cannot compute, naming the first bad value: those of
    /// the half coach ([`VehicleParameters::validate`], the same names), then
    /// `vehicle.carBodyRollInertia`, `vehicle.bogieRollInertia`,
    /// `vehicle.secondaryLateralSemiSpacing`, `suspension.lateralSemiSpacing` (positive),
    /// `suspension.stiffness` (positive), `suspension.damping` (non-negative), `wheelset.mass`
    /// (positive).
    pub fn validate(&self) -> Result<(), ParameterError> {
        positive("vehicle.carBodyMass", self.car_body_mass)?;
        positive("vehicle.carBodyPitchInertia", self.car_body_pitch_inertia)?;
        positive("vehicle.carBodyRollInertia", self.car_body_roll_inertia)?;
        positive("vehicle.bogieMass", self.bogie_mass)?;
        positive("vehicle.bogiePitchInertia", self.bogie_pitch_inertia)?;
        positive("vehicle.bogieRollInertia", self.bogie_roll_inertia)?;
        self.half_coach().validate()?;
        positive("vehicle.secondaryLateralSemiSpacing", self.secondary_lateral_semi_spacing)?;
        positive("suspension.lateralSemiSpacing", self.primary_lateral_semi_spacing)?;
        positive("suspension.stiffness", self.primary_stiffness)?;
        non_negative("suspension.damping", self.primary_damping)?;
        positive("wheelset.mass", self.wheelset_mass)?;
        Ok(())
    }

    /// Lateral position y [m] of each bogie point, k = 2i + side: +a left, −a right.
    pub fn wheel_lateral_positions(&self) -> [f64; COACH_WHEELS] {
        let a = self.primary_lateral_semi_spacing;
        std::array::from_fn(|k| if k % 2 == LEFT { a } else { -a })
    }

    /// Distance λ [m] of each bogie point behind its bogie's centre (the half coach's wheels').
    pub fn wheel_longitudinal_positions(&self) -> [f64; COACH_WHEELS] {
        let half = self.half_coach().wheel_positions();
        std::array::from_fn(|k| half[k / 2])
    }

    /// The bogie (0, 1) carrying bogie point k.
    pub fn bogie_of_wheel(k: usize) -> usize {
        BOGIE_OF_WHEEL[k / 2]
    }
}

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
/// points). Rows and columns carry the units of x (m or rad).
#[derive(Debug, Clone, PartialEq)]
pub struct CoachBodies {
    /// M = diag(m_c, J_c, I_c, m_b, J_b, I_b, m_b, J_b, I_b) [kg, kg·m²].
    pub mass: CoachMatrix,
    /// C of the secondary suspension [N·s/m, N·s/rad, N·m·s/rad].
    pub damping: CoachMatrix,
    /// K of the secondary suspension [N/m, N/rad, N·m/rad].
    pub stiffness: CoachMatrix,
    /// Bogie-point matrix B (9×8) [1 or m]: B f the generalized forces [N, N·m] of downward
    /// forces f at the bogie points, Bᵀx their displacements [m].
    pub wheel_points: CoachPoints,
}

impl CoachBodies {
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

    /// Displacements (velocities, accelerations) of the eight bogie points Bᵀx [m].
    pub fn bogie_points(&self, x: &CoachVector) -> [f64; COACH_WHEELS] {
        (self.wheel_points.transpose() * x).into()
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

/// The saved motion of the nine bodies, from static equilibrium.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
#[serde(rename_all = "camelCase")]
pub struct WholeCoachBodiesState {
    /// x [m, rad] in the DOF order of the module doc.
    pub displacement: [f64; COACH_DOFS],
    /// ẋ [m/s, rad/s].
    pub velocity: [f64; COACH_DOFS],
    /// ẍ [m/s², rad/s²].
    pub acceleration: [f64; COACH_DOFS],
}

type CoachStep = Gains<COACH_DOFS, COACH_WHEELS>;

/// The nine bodies driven by the eight primary suspension forces (the whole coach's analogue
/// of [`super::VehicleBodies`], without the interface Jacobian yet): each
/// [`step`](Self::step) integrates M ẍ + C ẋ + K x = B (Q − P) over h with Newmark, P held.
#[derive(Debug, Clone)]
pub struct WholeCoachBodies {
    bodies: CoachBodies,
    scheme: Newmark,
    static_loads: [f64; COACH_WHEELS],
    displacement: CoachVector,
    velocity: CoachVector,
    acceleration: CoachVector,
    steps: StepCache<CoachStep>,
    current: Option<usize>,
}

impl WholeCoachBodies {
    /// The coach at rest in static equilibrium, integrated with `scheme`.
    pub fn new(params: &WholeCoachParameters, scheme: Newmark) -> Result<Self, ParameterError> {
        let bodies = CoachBodies::new(params)?;
        Ok(Self {
            bodies,
            scheme,
            static_loads: static_wheel_loads(params),
            displacement: CoachVector::zeros(),
            velocity: CoachVector::zeros(),
            acceleration: CoachVector::zeros(),
            steps: StepCache::default(),
            current: None,
        })
    }

    /// The same with Newmark's average acceleration.
    pub fn with_defaults(params: &WholeCoachParameters) -> Result<Self, ParameterError> {
        Self::new(params, AVERAGE_ACCELERATION)
    }

    fn prepare(&mut self, h: f64) -> Result<(), ModelError> {
        check_step(h)?;
        if self.current.is_some_and(|i| self.steps.get(i).h.to_bits() == h.to_bits()) {
            return Ok(());
        }
        let (b, scheme) = (&self.bodies, self.scheme);
        let index = self.steps.get_or_build(h, || CoachStep::new(&b.mass, &b.damping, &b.stiffness, &b.wheel_points, h, scheme))?;
        self.current = Some(index);
        Ok(())
    }

    /// One Newmark step of h [s] under the eight suspension forces P_k [N] (downward on the
    /// wheels, k = 2i + side); the bogie frames feel Q_k − P_k. A non-finite force or step is
    /// refused and the state left as it was.
    pub fn step(&mut self, h: f64, suspension_forces: &[f64; COACH_WHEELS]) -> Result<(), ModelError> {
        if let Some(k) = suspension_forces.iter().position(|p| !p.is_finite()) {
            let name = SUSPENSION_FORCE_NAMES[k];
            return Err(InputError::OutOfRange { name: name.to_string(), value: suspension_forces[k], range: "finite" }.into());
        }
        self.prepare(h)?;
        let step = self.steps.get(self.current.expect("prepared"));
        let primary = SVector::<f64, COACH_WHEELS>::from_fn(|k, _| self.static_loads[k] - suspension_forces[k]);
        let (x, v) = predictors(&self.displacement, &self.velocity, &self.acceleration, h, self.scheme);
        let acceleration = step.acceleration(&primary, &x, &v);
        (self.displacement, self.velocity) = corrected((x, v), &acceleration, h, self.scheme);
        self.acceleration = acceleration;
        Ok(())
    }

    /// The body matrices.
    pub fn bodies(&self) -> &CoachBodies {
        &self.bodies
    }

    /// Static wheel loads Q_k [N] (`wheelset[i].left/right.staticLoad`).
    pub fn static_loads(&self) -> [f64; COACH_WHEELS] {
        self.static_loads
    }

    /// Body displacements x [m, rad].
    pub fn displacement(&self) -> &CoachVector {
        &self.displacement
    }

    /// Body velocities ẋ [m/s, rad/s].
    pub fn velocity(&self) -> &CoachVector {
        &self.velocity
    }

    /// Body accelerations ẍ [m/s², rad/s²].
    pub fn acceleration(&self) -> &CoachVector {
        &self.acceleration
    }

    /// Bogie-point displacements z_bp,k [m] (`wheelset[i].left/right.bogieDisplacement`).
    pub fn bogie_point_displacements(&self) -> [f64; COACH_WHEELS] {
        self.bodies.bogie_points(&self.displacement)
    }

    /// Bogie-point velocities ż_bp,k [m/s] (`wheelset[i].left/right.bogieVelocity`).
    pub fn bogie_point_velocities(&self) -> [f64; COACH_WHEELS] {
        self.bodies.bogie_points(&self.velocity)
    }

    /// The motion to save (FMU state).
    pub fn state(&self) -> WholeCoachBodiesState {
        WholeCoachBodiesState {
            displacement: self.displacement.into(),
            velocity: self.velocity.into(),
            acceleration: self.acceleration.into(),
        }
    }

    /// Restores a saved motion (non-finite entries refused, the state unchanged).
    pub fn restore(&mut self, state: &WholeCoachBodiesState) -> Result<(), ModelError> {
        let all = state.displacement.iter().chain(&state.velocity).chain(&state.acceleration);
        if let Some(&value) = all.clone().find(|v| !v.is_finite()) {
            return Err(InputError::OutOfRange { name: "coach state".to_string(), value, range: "finite" }.into());
        }
        self.displacement = CoachVector::from(state.displacement);
        self.velocity = CoachVector::from(state.velocity);
        self.acceleration = CoachVector::from(state.acceleration);
        Ok(())
    }
}
