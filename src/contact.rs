//! Hertz contact with loss of contact, and its exact solve inside one time step.

/// Hertz law F = k_H δ^{3/2} for δ > 0, F = 0 otherwise [N], δ [m], k_H [N/m^1.5].
pub fn hertz_force(hertz_constant: f64, deflection: f64) -> f64 {
    if deflection > 0.0 {
        hertz_constant * deflection * deflection.sqrt()
    } else {
        0.0
    }
}

/// Static Hertz compression under a load Q [N]: (Q/k_H)^{2/3} [m].
pub fn hertz_compression(hertz_constant: f64, load: f64) -> f64 {
    (load / hertz_constant).powf(2.0 / 3.0)
}

/// Solves the step's contact exactly: with everything linear condensed to the contact point,
/// δ = δ_free − s·F and F = k_H max(δ, 0)^{3/2}. Returns (F [N], δ [m]).
///
/// `free_deflection` δ_free [m] is the deflection the step would end with at F = 0,
/// `flexibility` s [m/N] > 0 the step's condensed flexibility of wheel and rail together, and
/// `guess` a starting deflection (the previous step's). The residual
/// r(δ) = δ + s k_H δ^{3/2} − δ_free is increasing and convex for δ ≥ 0, so Newton's iterates
/// from any δ ≥ 0 land at or above the root after one step and then decrease monotonically to
/// it: the iteration cannot stall or cycle. It stops when an iterate no longer decreases.
pub fn solve_contact(hertz_constant: f64, free_deflection: f64, flexibility: f64, guess: f64) -> (f64, f64) {
    // A NaN δ_free (a run gone non-finite) would make the clamp below panic; the caller
    // detects the non-finite result.
    if free_deflection.is_nan() || free_deflection <= 0.0 {
        return (0.0, free_deflection);
    }
    let stiffness = flexibility * hertz_constant;
    let newton = |delta: f64| {
        let root = delta.sqrt();
        let residual = delta + stiffness * delta * root - free_deflection;
        let slope = 1.0 + 1.5 * stiffness * root;
        (delta - residual / slope).max(0.0)
    };
    // One step from anywhere lands at or above the root (convexity) ...
    let mut delta = newton(guess.clamp(0.0, free_deflection));
    // ... and from there the iterates decrease to it; stop when they no longer do.
    for _ in 0..100 {
        let next = newton(delta);
        if next >= delta {
            break;
        }
        delta = next;
    }
    (hertz_force(hertz_constant, delta), delta)
}

/// Largest number of Gauss–Seidel sweeps of [`solve_contacts`] (two or three suffice: the rail
/// couples contacts a bogie wheelbase apart only weakly within one step).
pub const MAX_CONTACT_SWEEPS: usize = 100;

/// Solves the step's N contacts together, exactly: with everything linear condensed to the
/// contacts, δ = δ_free − S F and F_i = k_H max(δ_i, 0)^{3/2}, S (N × N, row-major) [m/N] the
/// step's flexibility of wheels and rail together (symmetric positive definite). `forces`
/// [N] and `deflections` [m] hold the previous step's values on entry (the starting guess) and
/// the solution on return; returns the number of sweeps.
///
/// The solution minimises the strictly convex ½FᵀSF + Σ (3/5) k_H^{-2/3} F_i^{5/3} − δ_freeᵀF
/// over F ≥ 0, so Gauss–Seidel over the contacts, each solved exactly by [`solve_contact`]
/// with the others held, decreases it at every update and converges (exact coordinate descent
/// on a strictly convex function with separable constraints): it cannot stall, whichever
/// wheels are in the air. It stops when no force changes by more than 1e-13 of the largest.
/// One contact is one call of [`solve_contact`], exactly as before several existed.
pub fn solve_contacts(hertz_constant: f64, free: &[f64], flexibility: &[f64], forces: &mut [f64], deflections: &mut [f64]) -> usize {
    let n = free.len();
    if n == 1 {
        (forces[0], deflections[0]) = solve_contact(hertz_constant, free[0], flexibility[0], deflections[0]);
        return 1;
    }
    for sweep in 1..=MAX_CONTACT_SWEEPS {
        let mut change: f64 = 0.0;
        let mut largest: f64 = 0.0;
        for i in 0..n {
            let row = &flexibility[i * n..(i + 1) * n];
            let mut coupled = 0.0;
            for (j, (s, f)) in row.iter().zip(forces.iter()).enumerate() {
                if j != i {
                    coupled += s * f;
                }
            }
            let (force, deflection) = solve_contact(hertz_constant, free[i] - coupled, row[i], deflections[i]);
            change = change.max((force - forces[i]).abs());
            largest = largest.max(force);
            forces[i] = force;
            deflections[i] = deflection;
        }
        if change <= 1e-13 * largest || change.is_nan() {
            return sweep;
        }
    }
    MAX_CONTACT_SWEEPS
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn solve_matches_the_residual_from_any_guess() {
        let k = 9.0e10;
        for &(free, s, guess) in &[(1e-4, 1e-8, 0.0), (1e-4, 1e-8, 1e-3), (3e-5, 2e-9, 2e-5), (1e-6, 1e-7, 0.5e-6), (5e-4, 1e-10, 0.0)] {
            let (f, d) = solve_contact(k, free, s, guess);
            let residual = d + s * f - free;
            assert!(residual.abs() <= 1e-14 * free, "free {free} s {s} guess {guess}: residual {residual}");
            assert!((f - hertz_force(k, d)).abs() <= 1e-12 * f.max(1.0));
        }
    }

    #[test]
    fn no_force_when_the_wheel_is_in_the_air() {
        assert_eq!(solve_contact(9e10, -1e-6, 1e-8, 1e-5), (0.0, -1e-6));
    }

    #[test]
    fn a_nan_free_deflection_does_not_panic() {
        let (force, deflection) = solve_contact(9e10, f64::NAN, 1e-8, 1e-5);
        assert_eq!(force, 0.0);
        assert!(deflection.is_nan());
    }

    #[test]
    fn static_compression_inverts_the_law() {
        let d = hertz_compression(9e10, 61_128.6);
        assert!((hertz_force(9e10, d) - 61_128.6).abs() < 1e-6);
        // SPEC §4: 77.3 µm.
        assert!((d * 1e6 - 77.3).abs() < 0.05, "{d}");
    }

    #[test]
    fn joint_solve_meets_every_hertz_law_and_complementarity() {
        let k = 9.0e10;
        // A flexibility matrix of two wheels on one rail (diagonal: wheel + rail, off-diagonal:
        // rail coupling), and four cases: both in contact, one lifted, both lifted, strong coupling.
        for &(free, coupling) in &[([1e-4, 8e-5], 2e-10), ([1e-4, -1e-5], 2e-10), ([-1e-6, -2e-6], 2e-10), ([5e-5, 6e-5], 9e-10)] {
            let s = [1e-9, coupling, coupling, 1.2e-9];
            let (mut forces, mut deflections) = ([0.0; 2], [0.0; 2]);
            let sweeps = solve_contacts(k, &free, &s, &mut forces, &mut deflections);
            assert!(sweeps < MAX_CONTACT_SWEEPS, "{sweeps}");
            for i in 0..2 {
                let delta = free[i] - s[2 * i] * forces[0] - s[2 * i + 1] * forces[1];
                assert!((delta - deflections[i]).abs() <= 1e-12 * free[i].abs(), "{free:?} {i}: {delta} vs {}", deflections[i]);
                assert!((forces[i] - hertz_force(k, delta)).abs() <= 1e-9 * forces[i].max(1.0));
                assert!(forces[i] >= 0.0 && (forces[i] == 0.0) == (delta <= 0.0));
            }
        }
    }
}
