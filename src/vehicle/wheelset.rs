//! The rigid wheelset on two primary suspensions: bounce z and roll φ, its wheels at ±b on the
//! rails, its suspensions at ±a (SPEC §9), split as the track is into a symmetric and an
//! antisymmetric half ([`crate::params::complete`]).
//!
//! With the wheels at z_L = z + bφ, z_R = z − bφ, the halves w_s = (z_L + z_R)/2 = z and
//! w_a = (z_L − z_R)/2 = bφ move on their own, each as one wheel of the half track
//! ([`Wheel`]):
//! - symmetric: mass m/2 on k_r, c_r, loaded by Q_s = (Q_L + Q_R)/2 and driven by the bogie
//!   points' mean;
//! - antisymmetric: mass I/(2b²) on ρ²k_r, ρ²c_r (ρ = a/b, a suspension's deflection at ±a is
//!   ρ w_a), loaded by Q_a = (Q_L − Q_R)/2 and driven by (z_b,L − z_b,R)/(2ρ).
//!
//! Each side's suspension force on the wheelset, `…suspensionForce`, is then P_L = P_s + P_a/ρ,
//! P_R = P_s − P_a/ρ (the force in the spring at ±a, static load included). A wheel's static
//! load Q is the load its rail carries at rest, as on the half track. With I = m b² and a = b
//! the halves are the same wheel and each side is a half-track wheel of mass m/2 on its own.

use crate::integrators::newmark::Newmark;
use crate::vehicle::wheel::{SuspensionInput, Wheel, WheelPrediction, WheelState};

/// A wheelset's two halves.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Wheelset {
    /// The symmetric half: m/2 on k_r, c_r.
    pub symmetric: Wheel,
    /// The antisymmetric half: I/(2b²) on ρ²k_r, ρ²c_r.
    pub antisymmetric: Wheel,
    /// The lever ρ = a/b [1].
    pub lever: f64,
}

/// A wheelset step prepared up to its two contact forces.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WheelsetPrediction {
    symmetric: WheelPrediction,
    antisymmetric: WheelPrediction,
}

impl WheelsetPrediction {
    /// The wheels' displacements at the end of the step with no contact force [m] (left, right).
    pub fn free(&self) -> [f64; 2] {
        [self.symmetric.free + self.antisymmetric.free, self.symmetric.free - self.antisymmetric.free]
    }

    /// The wheels' flexibility of one step [m/N]: z = free − S F, S = [[same, other], [other, same]];
    /// returns (same, other).
    pub fn flexibility(&self) -> (f64, f64) {
        let (s, a) = (self.symmetric.flexibility, self.antisymmetric.flexibility);
        (0.5 * (s + a), 0.5 * (s - a))
    }
}

/// The halves (symmetric, antisymmetric) of a pair of left and right values.
#[inline]
pub fn halves(left: f64, right: f64) -> (f64, f64) {
    (0.5 * (left + right), 0.5 * (left - right))
}

/// The halves of the wheels' states.
fn state_halves(left: &WheelState, right: &WheelState) -> (WheelState, WheelState) {
    let (zs, za) = halves(left.displacement, right.displacement);
    let (vs, va) = halves(left.velocity, right.velocity);
    let (as_, aa) = halves(left.acceleration, right.acceleration);
    (WheelState { displacement: zs, velocity: vs, acceleration: as_ }, WheelState { displacement: za, velocity: va, acceleration: aa })
}

impl Wheelset {
    /// The wheelset of mass m [kg], roll inertia I [kg·m²], half gauge b [m], suspensions of
    /// k_r [N/m], c_r [N·s/m] per side at ±a [m].
    pub fn new(mass: f64, roll_inertia: f64, half_gauge: f64, stiffness: f64, damping: f64, lateral_semi_spacing: f64) -> Self {
        let lever = lateral_semi_spacing / half_gauge;
        let lever2 = lever * lever;
        Self {
            symmetric: Wheel { mass: 0.5 * mass, stiffness, damping },
            antisymmetric: Wheel {
                mass: roll_inertia / (2.0 * half_gauge * half_gauge),
                stiffness: lever2 * stiffness,
                damping: lever2 * damping,
            },
            lever,
        }
    }

    /// The halves' suspension inputs of the sides' (each side's load Q, reference z̄ — the
    /// wheel's static displacement —, bogie point displacement and velocity at ±a).
    pub fn input_halves(&self, left: &SuspensionInput, right: &SuspensionInput) -> (SuspensionInput, SuspensionInput) {
        let (qs, qa) = halves(left.load, right.load);
        let (rs, ra) = halves(left.reference, right.reference);
        let (zs, za) = halves(left.bogie_displacement, right.bogie_displacement);
        let (vs, va) = halves(left.bogie_velocity, right.bogie_velocity);
        (
            SuspensionInput { load: qs, reference: rs, bogie_displacement: zs, bogie_velocity: vs },
            SuspensionInput { load: qa, reference: ra, bogie_displacement: za / self.lever, bogie_velocity: va / self.lever },
        )
    }

    /// The suspension forces on the wheelset, each side's spring at ±a with its static load
    /// [N] (left, right): P_s ± P_a/ρ.
    pub fn suspension_forces(&self, left: &WheelState, right: &WheelState, inputs: (&SuspensionInput, &SuspensionInput)) -> [f64; 2] {
        let (s, a) = state_halves(left, right);
        let (is, ia) = self.input_halves(inputs.0, inputs.1);
        let ps = self.symmetric.suspension_force(&s, &is);
        let pa = self.antisymmetric.suspension_force(&a, &ia) / self.lever;
        [ps + pa, ps - pa]
    }

    /// First half of a Newmark step of size h [s].
    pub fn predict(
        &self,
        left: &WheelState,
        right: &WheelState,
        inputs: (&SuspensionInput, &SuspensionInput),
        h: f64,
        scheme: Newmark,
    ) -> WheelsetPrediction {
        let (s, a) = state_halves(left, right);
        let (is, ia) = self.input_halves(inputs.0, inputs.1);
        WheelsetPrediction {
            symmetric: self.symmetric.predict(&s, &is, h, scheme),
            antisymmetric: self.antisymmetric.predict(&a, &ia, h, scheme),
        }
    }

    /// Completes the step with the contact forces (left, right) [N]: the wheels' states.
    pub fn correct(prediction: &WheelsetPrediction, forces: [f64; 2], h: f64, scheme: Newmark) -> [WheelState; 2] {
        let (fs, fa) = halves(forces[0], forces[1]);
        let s = Wheel::correct(&prediction.symmetric, fs, h, scheme);
        let a = Wheel::correct(&prediction.antisymmetric, fa, h, scheme);
        [
            WheelState {
                displacement: s.displacement + a.displacement,
                velocity: s.velocity + a.velocity,
                acceleration: s.acceleration + a.acceleration,
            },
            WheelState {
                displacement: s.displacement - a.displacement,
                velocity: s.velocity - a.velocity,
                acceleration: s.acceleration - a.acceleration,
            },
        ]
    }

    /// The wheels' static compliance to a change of their contact forces [m/N] (same wheel,
    /// other wheel): z_L = … + W_LL (Q_L − F_L) + W_LR (Q_R − F_R) through the suspensions.
    pub fn static_compliance(&self) -> (f64, f64) {
        let (s, a) = (1.0 / self.symmetric.stiffness, 1.0 / self.antisymmetric.stiffness);
        (0.5 * (s + a), 0.5 * (s - a))
    }

    /// The bogie points' displacement [m] (left, right) as the wheels feel them at rest: the
    /// mean plus half the difference over ρ, mirrored.
    pub fn bogie_offsets(&self, left: f64, right: f64) -> [f64; 2] {
        let (s, a) = halves(left, right);
        [s + a / self.lever, s - a / self.lever]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const SCHEME: Newmark = Newmark { gamma: 0.5, beta: 0.25 };

    #[test]
    fn with_its_inertia_m_b2_and_the_suspensions_at_the_wheels_each_side_is_a_half_track_wheel() {
        let w = Wheelset::new(622.0, 622.0 * 0.5625, 0.75, 2.21e6, 165.96e3, 0.75);
        let wheel = Wheel { mass: 311.0, stiffness: 2.21e6, damping: 165.96e3 };
        let left = WheelState { displacement: 1e-3, velocity: 0.01, acceleration: 1.0 };
        let right = WheelState { displacement: -2e-4, velocity: -0.03, acceleration: 0.5 };
        let il = SuspensionInput { load: 6e4, reference: 1e-3, bogie_displacement: 2e-4, bogie_velocity: 0.001 };
        let ir = SuspensionInput { load: 5e4, reference: 0.9e-3, bogie_displacement: -1e-4, bogie_velocity: 0.002 };
        let p = w.predict(&left, &right, (&il, &ir), 1e-4, SCHEME);
        let (pl, pr) = (wheel.predict(&left, &il, 1e-4, SCHEME), wheel.predict(&right, &ir, 1e-4, SCHEME));
        let close = |a: f64, b: f64| (a - b).abs() <= 1e-12 * a.abs().max(b.abs()).max(1e-9);
        assert!(close(p.free()[0], pl.free) && close(p.free()[1], pr.free));
        let (same, other) = p.flexibility();
        assert!(close(same, pl.flexibility) && other.abs() < 1e-15 * same);
        let forces = w.suspension_forces(&left, &right, (&il, &ir));
        assert!(close(forces[0], wheel.suspension_force(&left, &il)) && close(forces[1], wheel.suspension_force(&right, &ir)));
        let [zl, zr] = Wheelset::correct(&p, [6.1e4, 4.9e4], 1e-4, SCHEME);
        let (cl, cr) = (Wheel::correct(&pl, 6.1e4, 1e-4, SCHEME), Wheel::correct(&pr, 4.9e4, 1e-4, SCHEME));
        assert!(close(zl.displacement, cl.displacement) && close(zr.acceleration, cr.acceleration));
    }

    #[test]
    fn a_side_spring_sees_only_its_own_bogie_point() {
        let w = Wheelset::new(622.0, 384.0, 0.75, 2.21e6, 165.96e3, 1.0);
        let rest = WheelState::default();
        let input = SuspensionInput { load: 6e4, reference: 0.0, bogie_displacement: 0.0, bogie_velocity: 0.0 };
        let lifted = SuspensionInput { bogie_displacement: 1e-3, ..input };
        let before = w.suspension_forces(&rest, &rest, (&input, &input));
        let after = w.suspension_forces(&rest, &rest, (&lifted, &input));
        assert!((after[0] - before[0] - 2.21e3).abs() < 1e-6);
        assert!((after[1] - before[1]).abs() < 1e-6);
    }
}
