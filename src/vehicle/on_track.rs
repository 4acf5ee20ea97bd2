//! The vehicles that ride inside a track model (`vehicle.model = 2`), stepped with it: the half
//! coach on one rail's four wheels ([`CarOnWheels`], SPEC §7.3) and the whole coach on the
//! complete track's four wheelsets ([`CoachOnWheelsets`], SPEC §9). [`VehicleOnWheels`] is what
//! the run holds, either of them: it gives the wheels' free displacements and their flexibility
//! through the bodies before the contacts are solved, and takes the solved contact forces.
//!
//! # The whole coach in halves
//!
//! The coach is laterally symmetric, as the complete track is, so its motion splits exactly as
//! the track's and the wheelsets' do ([`crate::params::complete`], [`super::wheelset`]) into
//! two halves that move on their own, each half carrying half of the coach's kinetic and strain
//! energy in its own coordinates:
//! - **symmetric**: the bounces and pitches, on the wheelsets' symmetric halves (m/2 on k_r,
//!   c_r): the half coach [`WholeCoachParameters::half_coach`] on four wheels, the half track's
//!   own [`CarOnWheels`], loaded by (F_L + F_R)/2 and the static loads Q;
//! - **antisymmetric**: the rolls, in the coordinates ψ = bφ [m] (a roll's displacement at the
//!   rail, b the half gauge), on the wheelsets' antisymmetric halves (I/(2b²) on ρ²k_r, ρ²c_r):
//!   [`OnWheels`] at three body DOFs ψ = [ψ_car, ψ_bogie1, ψ_bogie2] with masses
//!   I_c/(2b²), I_b/(2b²), I_b/(2b²) [kg], the secondary suspensions at ±s a spring k_s σ² and a
//!   damper c_s σ² (σ = s/b) between each bogie's ψ and the car's, and wheelset i's bogie point
//!   its bogie's ψ (its primary springs at ±a stretch by a(φ_w − φ_b) = ρ(w_a − ψ_b)); loaded by
//!   (F_L − F_R)/2, no static load.
//!
//! The sides are w_L = w_s + w_a, w_R = w_s − w_a; each side's suspension force is
//! P_s ± P_a/ρ, as a wheelset's. With the same inputs on both sides the antisymmetric half stays
//! at rest and each side is the half track's car exactly.

use nalgebra::{SMatrix, SVector};
use serde::{Deserialize, Serialize};

use super::bodies::BodyMatrices;
use super::coach::{static_wheel_loads as coach_wheel_loads, WholeCoachParameters, COACH_WHEELS};
use super::wheel::WheelState;
use super::wheelset::{halves, Wheelset};
use super::{CarOnWheels, CarOnWheelsState, OnWheels, OnWheelsState, BOGIES, BOGIE_OF_WHEEL, WHEELS};
use crate::error::{ModelError, ParameterError};
use crate::integrators::newmark::Newmark;
use crate::io::{BogieOutputs, CarBodyOutputs};
use crate::params::MAX_WHEELS;

/// Number of roll DOFs of the whole coach: the car body's and the two bogie frames'.
pub const ROLL_DOFS: usize = 3;
/// The rolls on the four wheelsets' antisymmetric halves: seven DOFs.
pub type RollOnWheels = OnWheels<ROLL_DOFS, { ROLL_DOFS + WHEELS }>;
/// The saved motion of [`RollOnWheels`].
pub type RollOnWheelsState = OnWheelsState<{ ROLL_DOFS + WHEELS }>;

/// The antisymmetric half's body matrices: ψ = bφ of the car body and the two bogie frames
/// [m], M = diag(I_c, I_b, I_b)/(2b²) [kg], the secondary's k_s σ², c_s σ² (σ = s/b) between
/// each bogie and the car [N/m, N·s/m], bogie point i its bogie's ψ.
pub fn roll_bodies(coach: &WholeCoachParameters, half_gauge: f64) -> BodyMatrices<ROLL_DOFS, WHEELS> {
    let scale = 1.0 / (2.0 * half_gauge * half_gauge);
    let mass = SMatrix::<f64, ROLL_DOFS, ROLL_DOFS>::from_diagonal(&SVector::from([
        coach.car_body_roll_inertia * scale,
        coach.bogie_roll_inertia * scale,
        coach.bogie_roll_inertia * scale,
    ]));
    let mut secondary = SMatrix::<f64, ROLL_DOFS, ROLL_DOFS>::zeros();
    for j in 0..BOGIES {
        let mut a = SVector::<f64, ROLL_DOFS>::zeros();
        a[0] = -1.0;
        a[1 + j] = 1.0;
        secondary += a * a.transpose();
    }
    let sigma = coach.secondary_lateral_semi_spacing / half_gauge;
    let sigma2 = sigma * sigma;
    let mut wheel_points = SMatrix::<f64, ROLL_DOFS, WHEELS>::zeros();
    for i in 0..WHEELS {
        wheel_points[(1 + BOGIE_OF_WHEEL[i], i)] = 1.0;
    }
    BodyMatrices {
        mass,
        damping: secondary * (coach.secondary_damping * sigma2),
        stiffness: secondary * (coach.secondary_stiffness * sigma2),
        wheel_points,
    }
}

/// The whole coach on its four wheelsets, in halves (see the module doc). Wheel k = 2i + side
/// (side 0 left, 1 right) is wheelset i's, as on the complete track.
#[derive(Debug, Clone)]
pub struct CoachOnWheelsets {
    symmetric: CarOnWheels,
    roll: RollOnWheels,
    /// ρ = a/b [1].
    lever: f64,
    /// b [m].
    half_gauge: f64,
}

/// The saved motion of the whole coach on its wheelsets (FMU state).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "camelCase")]
pub struct CoachOnWheelsetsState {
    pub symmetric: CarOnWheelsState,
    pub roll: RollOnWheelsState,
}

impl CoachOnWheelsets {
    /// The coach `coach` (its primary suspension, wheelset mass and lateral spacings as given
    /// there) on the four `wheelsets` (their halves, [`Wheelset`]) with the rails at ±b
    /// (`half_gauge` [m]), at rest until [`place`](Self::place) puts it in static equilibrium.
    pub fn new(
        coach: &WholeCoachParameters,
        wheelsets: [Wheelset; WHEELS],
        half_gauge: f64,
        scheme: Newmark,
    ) -> Result<Self, ParameterError> {
        coach.validate()?;
        let loads = coach_wheel_loads(coach);
        let symmetric =
            CarOnWheels::new(&coach.half_coach(), wheelsets.map(|w| w.symmetric), std::array::from_fn(|i| loads[2 * i]), scheme)?;
        let roll = RollOnWheels::from_bodies(roll_bodies(coach, half_gauge), wheelsets.map(|w| w.antisymmetric), [0.0; WHEELS], scheme)?;
        Ok(Self { symmetric, roll, lever: wheelsets[0].lever, half_gauge })
    }

    /// Static wheel loads Q_k [N], k = 2i + side (the same on both sides).
    pub fn static_loads(&self) -> [f64; COACH_WHEELS] {
        let q = self.symmetric.static_loads();
        std::array::from_fn(|k| q[k / 2])
    }
}

/// A vehicle stepped with the track: the half coach on one rail, the whole coach on two.
#[derive(Debug, Clone)]
pub enum VehicleOnWheels {
    /// The half coach on one rail's four wheels.
    Car(Box<CarOnWheels>),
    /// The whole coach on the complete track's four wheelsets (eight wheels).
    Coach(Box<CoachOnWheelsets>),
}

/// The saved motion of a [`VehicleOnWheels`].
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "camelCase")]
pub enum VehicleOnWheelsState {
    Car(CarOnWheelsState),
    Coach(CoachOnWheelsetsState),
}

impl VehicleOnWheelsState {
    /// Whether every value is finite.
    pub fn is_finite(&self) -> bool {
        match self {
            Self::Car(car) => car.is_finite(),
            Self::Coach(coach) => coach.symmetric.is_finite() && coach.roll.is_finite(),
        }
    }
}

/// Side k's value of halves (s, a) of a wheelset: s + a left, s − a right.
fn side(k: usize, symmetric: f64, antisymmetric: f64) -> f64 {
    if k.is_multiple_of(2) {
        symmetric + antisymmetric
    } else {
        symmetric - antisymmetric
    }
}

impl VehicleOnWheels {
    /// Number of wheels it rides on.
    pub fn wheel_count(&self) -> usize {
        match self {
            Self::Car(_) => WHEELS,
            Self::Coach(_) => COACH_WHEELS,
        }
    }

    /// Each wheel's static load Q [N] (the wheels beyond [`Self::wheel_count`] 0).
    pub fn static_loads(&self) -> [f64; MAX_WHEELS] {
        let mut loads = [0.0; MAX_WHEELS];
        match self {
            Self::Car(car) => loads[..WHEELS].copy_from_slice(&car.static_loads()),
            Self::Coach(coach) => loads[..COACH_WHEELS].copy_from_slice(&coach.static_loads()),
        }
        loads
    }

    /// Places the vehicle at rest with wheel k at `displacements[k]` [m] (absolute) and its
    /// primary suspension's reference at `references[k]` [m] (the wheel's static displacement
    /// under the static loads, without the irregularity under it): with contact forces Q and
    /// references = displacements it stays at rest.
    pub fn place(&mut self, references: &[f64], displacements: &[f64]) {
        match self {
            Self::Car(car) => place(car, std::array::from_fn(|i| references[i]), std::array::from_fn(|i| displacements[i])),
            Self::Coach(coach) => {
                let pairs = |values: &[f64]| -> ([f64; WHEELS], [f64; WHEELS]) {
                    let split: [(f64, f64); WHEELS] = std::array::from_fn(|i| halves(values[2 * i], values[2 * i + 1]));
                    (split.map(|h| h.0), split.map(|h| h.1))
                };
                let (rs, ra) = pairs(references);
                let (zs, za) = pairs(displacements);
                place(&mut coach.symmetric, rs, zs);
                place(&mut coach.roll, ra, za);
            }
        }
    }

    /// Makes h [s] the current step size.
    pub fn prepare(&mut self, h: f64) -> Result<(), ModelError> {
        match self {
            Self::Car(car) => car.prepare(h),
            Self::Coach(coach) => {
                coach.symmetric.prepare(h)?;
                coach.roll.prepare(h)
            }
        }
    }

    /// First half of a step: each wheel's end-of-step displacement without contact forces into
    /// `free` [m], and the wheels' flexibility through the vehicle added to `flexibility`
    /// (n × n row-major, n = [`Self::wheel_count`]) [m/N]: z = free − flexibility · F.
    pub fn predict(&mut self, free: &mut [f64; MAX_WHEELS], flexibility: &mut [f64]) {
        match self {
            Self::Car(car) => {
                let (wheels, matrix) = car.predict();
                for i in 0..WHEELS {
                    free[i] = wheels[i];
                    for j in 0..WHEELS {
                        flexibility[i * WHEELS + j] += matrix[(i, j)];
                    }
                }
            }
            Self::Coach(coach) => {
                let (fs, ms) = coach.symmetric.predict();
                let (fa, ma) = coach.roll.predict();
                let n = COACH_WHEELS;
                for k in 0..n {
                    free[k] = side(k, fs[k / 2], fa[k / 2]);
                    for l in 0..n {
                        let (i, j) = (k / 2, l / 2);
                        let same_side = k % 2 == l % 2;
                        let a = if same_side { ma[(i, j)] } else { -ma[(i, j)] };
                        flexibility[k * n + l] += 0.5 * (ms[(i, j)] + a);
                    }
                }
            }
        }
    }

    /// Completes the step with the solved contact forces F [N] (upward on the wheels).
    pub fn correct(&mut self, forces: &[f64]) {
        match self {
            Self::Car(car) => car.correct(&std::array::from_fn(|i| forces[i])),
            Self::Coach(coach) => {
                let split: [(f64, f64); WHEELS] = std::array::from_fn(|i| halves(forces[2 * i], forces[2 * i + 1]));
                coach.symmetric.correct(&split.map(|h| h.0));
                coach.roll.correct(&split.map(|h| h.1));
            }
        }
    }

    /// Each wheel's motion now.
    pub fn wheel_states(&self) -> [WheelState; MAX_WHEELS] {
        let of = |on: (&[f64; WHEELS], &[f64; WHEELS], &[f64; WHEELS]), i: usize| WheelState {
            displacement: on.0[i],
            velocity: on.1[i],
            acceleration: on.2[i],
        };
        let mut states = [WheelState::default(); MAX_WHEELS];
        match self {
            Self::Car(car) => {
                let (z, v, a) = (car.wheel_displacements(), car.wheel_velocities(), car.wheel_accelerations());
                for (i, state) in states.iter_mut().enumerate().take(WHEELS) {
                    *state = of((&z, &v, &a), i);
                }
            }
            Self::Coach(coach) => {
                let s = &coach.symmetric;
                let r = &coach.roll;
                let (zs, vs, as_) = (s.wheel_displacements(), s.wheel_velocities(), s.wheel_accelerations());
                let (za, va, aa) = (r.wheel_displacements(), r.wheel_velocities(), r.wheel_accelerations());
                for (k, state) in states.iter_mut().enumerate().take(COACH_WHEELS) {
                    let i = k / 2;
                    *state = WheelState {
                        displacement: side(k, zs[i], za[i]),
                        velocity: side(k, vs[i], va[i]),
                        acceleration: side(k, as_[i], aa[i]),
                    };
                }
            }
        }
        states
    }

    /// Each wheel's primary suspension force P [N] (downward on the wheel, static load
    /// included): the car's own; on a wheelset P_s ± P_a/ρ.
    pub fn suspension_forces(&self) -> [f64; MAX_WHEELS] {
        let mut forces = [0.0; MAX_WHEELS];
        match self {
            Self::Car(car) => forces[..WHEELS].copy_from_slice(&car.suspension_forces()),
            Self::Coach(coach) => {
                let (ps, pa) = (coach.symmetric.suspension_forces(), coach.roll.suspension_forces());
                for (k, force) in forces.iter_mut().enumerate().take(COACH_WHEELS) {
                    *force = side(k, ps[k / 2], pa[k / 2] / coach.lever);
                }
            }
        }
        forces
    }

    /// The car body's and the bogie frames' motion (`carBody.*`, `bogie[j].*`), with their rolls
    /// on two rails (0 on one).
    pub fn body_outputs(&self) -> (CarBodyOutputs, [BogieOutputs; BOGIES]) {
        match self {
            Self::Car(car) => car.body_outputs(),
            Self::Coach(coach) => {
                let (mut body, mut bogies) = coach.symmetric.body_outputs();
                let (psi, _, psi_acceleration) = coach.roll.bodies_motion();
                let b = coach.half_gauge;
                body.roll = psi[0] / b;
                body.roll_acceleration = psi_acceleration[0] / b;
                for (j, bogie) in bogies.iter_mut().enumerate() {
                    bogie.roll = psi[1 + j] / b;
                }
                (body, bogies)
            }
        }
    }

    /// The motion to save.
    pub fn state(&self) -> VehicleOnWheelsState {
        match self {
            Self::Car(car) => VehicleOnWheelsState::Car(car.state()),
            Self::Coach(coach) => {
                VehicleOnWheelsState::Coach(CoachOnWheelsetsState { symmetric: coach.symmetric.state(), roll: coach.roll.state() })
            }
        }
    }

    /// Restores a saved motion; one of the other vehicle, or not finite, is refused and nothing
    /// changes.
    pub fn set_state(&mut self, state: &VehicleOnWheelsState) -> Result<(), ModelError> {
        if !state.is_finite() {
            return Err(ModelError::State { reason: "the vehicle's state is not finite".into() });
        }
        match (self, state) {
            (Self::Car(car), VehicleOnWheelsState::Car(saved)) => car.set_state(saved),
            (Self::Coach(coach), VehicleOnWheelsState::Coach(saved)) => {
                coach.symmetric.set_state(&saved.symmetric)?;
                coach.roll.set_state(&saved.roll)
            }
            _ => Err(ModelError::State { reason: "the state is of the other vehicle (half coach or whole coach)".into() }),
        }
    }
}

/// Puts bodies on wheels at rest: references z̄, the wheels at `displacements` [m].
fn place<const B: usize, const N: usize>(on: &mut OnWheels<B, N>, references: [f64; WHEELS], displacements: [f64; WHEELS]) {
    on.set_static(references);
    let mut state = on.state();
    for (i, z) in displacements.into_iter().enumerate() {
        state.displacement[B + i] = z;
    }
    on.set_state(&state).expect("a static state is finite");
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::vehicle::AVERAGE_ACCELERATION;

    fn coach() -> (WholeCoachParameters, [Wheelset; WHEELS]) {
        let p = WholeCoachParameters::default();
        let w = Wheelset::new(p.wheelset_mass, 384.0, 0.75, p.primary_stiffness, p.primary_damping, p.primary_lateral_semi_spacing);
        (p, [w; WHEELS])
    }

    #[test]
    fn the_roll_half_holds_half_the_coach_s_roll_energy() {
        // A pure car-body roll φ: kinetic ½ I_c φ̇², its half in ψ = bφ is ½ (I_c/(2b²)) ψ̇² = ¼ I_c φ̇².
        let (p, _) = coach();
        let b = 0.75;
        let bodies = roll_bodies(&p, b);
        let phi_rate = 0.01;
        let psi = SVector::from([b * phi_rate, 0.0, 0.0]);
        let kinetic = 0.5 * psi.dot(&(bodies.mass * psi));
        assert!((kinetic - 0.25 * p.car_body_roll_inertia * phi_rate * phi_rate).abs() < 1e-15);
        // The car rolled by φ against fixed bogies: 4 springs at ±s stretch by sφ, strain
        // energy 4 · ½ k_s s² φ², its half 1/2 of that.
        let phi = 1e-3;
        let x = SVector::from([b * phi, 0.0, 0.0]);
        let strain = 0.5 * x.dot(&(bodies.stiffness * x));
        let whole = 4.0 * 0.5 * p.secondary_stiffness * (p.secondary_lateral_semi_spacing * phi).powi(2);
        assert!((strain - 0.5 * whole).abs() < 1e-12 * whole);
    }

    #[test]
    fn at_rest_every_suspension_carries_its_static_load() {
        let (p, w) = coach();
        let mut v = VehicleOnWheels::Coach(Box::new(CoachOnWheelsets::new(&p, w, 0.75, AVERAGE_ACCELERATION).unwrap()));
        let z: [f64; COACH_WHEELS] = std::array::from_fn(|k| 1e-3 + 1e-5 * k as f64);
        v.place(&z, &z);
        v.prepare(1e-4).unwrap();
        let loads = v.static_loads();
        let (mut free, mut flexibility) = ([0.0; MAX_WHEELS], [0.0; COACH_WHEELS * COACH_WHEELS]);
        v.predict(&mut free, &mut flexibility);
        v.correct(&loads[..COACH_WHEELS]);
        let states = v.wheel_states();
        let forces = v.suspension_forces();
        for k in 0..COACH_WHEELS {
            assert!((states[k].displacement - z[k]).abs() < 1e-15, "wheel {k}");
            assert!((forces[k] - loads[k]).abs() < 1e-8, "wheel {k}: {} against {}", forces[k], loads[k]);
        }
    }

    #[test]
    fn a_one_sided_push_rolls_the_coach_and_the_flexibility_is_symmetric() {
        let (p, w) = coach();
        let mut v = VehicleOnWheels::Coach(Box::new(CoachOnWheelsets::new(&p, w, 0.75, AVERAGE_ACCELERATION).unwrap()));
        let z = [0.0; COACH_WHEELS];
        v.place(&z, &z);
        v.prepare(1e-4).unwrap();
        let mut loads = v.static_loads();
        let (mut free, mut flexibility) = ([0.0; MAX_WHEELS], [0.0; COACH_WHEELS * COACH_WHEELS]);
        v.predict(&mut free, &mut flexibility);
        for k in 0..COACH_WHEELS {
            for l in 0..COACH_WHEELS {
                let (a, b) = (flexibility[k * COACH_WHEELS + l], flexibility[l * COACH_WHEELS + k]);
                assert!((a - b).abs() <= 1e-12 * a.abs().max(1e-30));
            }
            assert!(flexibility[k * COACH_WHEELS + k] > 0.0);
        }
        loads[0] += 1e4;
        for _ in 0..2000 {
            v.prepare(1e-4).unwrap();
            v.predict(&mut free, &mut flexibility);
            v.correct(&loads[..COACH_WHEELS]);
        }
        let (body, _) = v.body_outputs();
        let states = v.wheel_states();
        // The left wheel of wheelset 1 pushed up: it rises more than its right partner, and the
        // car body rolls towards the right (left side up: negative roll).
        assert!(states[0].displacement < states[1].displacement);
        assert!(body.roll < 0.0, "roll {}", body.roll);
    }
}
