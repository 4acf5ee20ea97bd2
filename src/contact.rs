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

/// Largest number of Gauss–Seidel sweeps of [`solve_contacts`]: a bound far above what the
/// weak coupling of contacts a wheelbase apart needs within one step.
pub const MAX_CONTACT_SWEEPS: usize = 100;

/// Largest number of Newton iterations [`solve_contacts`] tries before it falls back to
/// Gauss–Seidel (from the previous step's deflections it takes 2.4 on average with four
/// moving wheels, measured over 1 s with the stop test at 1e-8).
const MAX_NEWTON_ITERATIONS: usize = 8;

/// Solves the step's N contacts together, exactly: with everything linear condensed to the
/// contacts, δ = δ_free − S F and F_i = k_H max(δ_i, 0)^{3/2}, S (N × N, row-major) [m/N] the
/// step's flexibility of wheels and rail together (symmetric positive definite). `forces`
/// [N] and `deflections` [m] hold the previous step's values on entry (the starting guess) and
/// the solution on return; returns the number of iterations (Newton's, or Gauss–Seidel's
/// sweeps when it had to fall back).
///
/// The solution minimises the strictly convex ½FᵀSF + Σ (3/5) k_H^{-2/3} F_i^{5/3} − δ_freeᵀF
/// over F ≥ 0, so it is unique. First Newton's method on the contacts that were closed at
/// the previous step ([`newton_on_closed_contacts`]): quadratic, and the usual step's answer.
/// Its result is taken only when it converged with every closed contact still compressed
/// and every open one still open (the solution's conditions, checked); otherwise, e.g. in the
/// step a wheel lands or lifts, Gauss–Seidel over the contacts, each solved exactly by
/// [`solve_contact`] with the others held, decreases the function at every update and
/// converges (exact coordinate descent on a strictly convex function with separable
/// constraints): it cannot stall, whichever wheels are in the air. It stops when no force
/// changes by more than 1e-13 of the largest. One contact is one call of [`solve_contact`],
/// exactly as before several existed.
///
/// Measured (four moving wheels, the library's step, best of 15 rounds of 1 s; `perf` for the
/// share): Gauss–Seidel alone took 10 % of the step, its sweeps chained through one square
/// root after another; Newton, 2.5 iterations a step on average with the N square roots of an
/// iteration side by side, took the step from 3.57 to 3.34 µs.
pub fn solve_contacts(hertz_constant: f64, free: &[f64], flexibility: &[f64], forces: &mut [f64], deflections: &mut [f64]) -> usize {
    let n = free.len();
    if n == 1 {
        (forces[0], deflections[0]) = solve_contact(hertz_constant, free[0], flexibility[0], deflections[0]);
        return 1;
    }
    // The number of contacts made a constant, so that Newton's small loops unroll. Measured
    // (four moving wheels, the library's step, best of 5 rounds of 1 s, time stamp counter
    // around the solve): 612 cycles a step with the number known at run time, 500 with it a
    // constant.
    let newton = match n {
        2 => newton_on_closed_contacts::<2>,
        3 => newton_on_closed_contacts::<3>,
        4 => newton_on_closed_contacts::<4>,
        5 => newton_on_closed_contacts::<5>,
        6 => newton_on_closed_contacts::<6>,
        7 => newton_on_closed_contacts::<7>,
        _ => newton_on_closed_contacts::<8>,
    };
    if let Some(iterations) = newton(hertz_constant, free, flexibility, forces, deflections) {
        return iterations;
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

/// Newton's method on g(δ) = δ + S k_H δ^{3/2} − δ_free = 0 over the N contacts (N the slices'
/// length, else `None`) closed on entry
/// (δ_i > 0; the open ones carry no force), from the entry deflections. Writes the solution
/// and returns the iterations when it converged (every closed contact's last update below
/// 1e-8 of its deflection, after which the error left is round-off) to a solution of the
/// whole problem: every closed contact compressed and every open one at
/// δ_i = δ_free,i − Σ_j S_ij F_j ≤ 0. Otherwise returns `None` and leaves `forces` and
/// `deflections` as they were.
fn newton_on_closed_contacts<const N: usize>(
    hertz_constant: f64,
    free: &[f64],
    flexibility: &[f64],
    forces: &mut [f64],
    deflections: &mut [f64],
) -> Option<usize> {
    let n = N;
    if free.len() != n || flexibility.len() != n * n || forces.len() != n || deflections.len() != n {
        return None;
    }
    if !free.iter().chain(deflections.iter()).all(|x| x.is_finite()) {
        return None;
    }
    let closed: [bool; N] = std::array::from_fn(|i| deflections[i] > 0.0);
    if !closed.iter().any(|&c| c) {
        return None;
    }
    let mut delta: [f64; N] = std::array::from_fn(|i| if closed[i] { deflections[i] } else { 0.0 });
    let mut force = [0.0; N];
    let mut slope = [0.0; N];
    for iteration in 1..=MAX_NEWTON_ITERATIONS {
        for i in 0..n {
            let root = delta[i].sqrt();
            (force[i], slope[i]) = if closed[i] { (hertz_constant * delta[i] * root, 1.5 * hertz_constant * root) } else { (0.0, 0.0) };
        }
        // J Δ = −g, J = I + S diag(dF/dδ) on the closed contacts (the identity elsewhere).
        let mut jacobian = [[0.0; N]; N];
        let mut update = [0.0; N];
        for i in 0..n {
            if closed[i] {
                let row = &flexibility[i * n..(i + 1) * n];
                let coupled: f64 = (0..n).map(|j| row[j] * force[j]).sum();
                update[i] = free[i] - delta[i] - coupled;
                for j in 0..n {
                    jacobian[i][j] = row[j] * slope[j];
                }
            }
            jacobian[i][i] += 1.0;
        }
        solve_in_place(&mut jacobian, &mut update);
        // Every closed contact's update against 1e-8 of its deflection.
        let mut converged = true;
        for i in (0..n).filter(|&i| closed[i]) {
            delta[i] += update[i];
            converged &= update[i].abs() <= 1e-8 * delta[i];
        }
        if !(0..n).all(|i| !closed[i] || (delta[i] > 0.0 && delta[i].is_finite())) {
            return None;
        }
        // Quadratic convergence: the relative error after an update ε is at most ε²/4 for the
        // Hertz law (g''/2g' · δ ≤ 1/4), so after updates of 1e-8 what is left is round-off.
        if converged {
            // The solution's conditions: the open contacts stay open under the closed ones' forces.
            let mut solved_forces = [0.0; N];
            let mut solved_deflections = [0.0; N];
            for i in 0..n {
                solved_forces[i] = if closed[i] { hertz_force(hertz_constant, delta[i]) } else { 0.0 };
            }
            for i in 0..n {
                if closed[i] {
                    solved_deflections[i] = delta[i];
                } else {
                    let row = &flexibility[i * n..(i + 1) * n];
                    solved_deflections[i] = free[i] - (0..n).map(|j| row[j] * solved_forces[j]).sum::<f64>();
                    if solved_deflections[i] > 0.0 {
                        return None;
                    }
                }
            }
            forces.copy_from_slice(&solved_forces[..n]);
            deflections.copy_from_slice(&solved_deflections[..n]);
            return Some(iteration);
        }
    }
    None
}

/// Solves A x = b in place (b becomes x), N × N, by Gaussian elimination
/// without pivoting: A = I + S D on the closed contacts and the identity elsewhere, S
/// symmetric positive definite and D ≥ 0 diagonal, whose leading blocks are all regular (the
/// determinant of I + S_k D_k is that of I + D_k^½ S_k D_k^½ > 0). Hand-written for N ≤ 8:
/// with nalgebra's LU of a fixed 8 × 8 matrix the four-wheel step took 4.05 µs instead of the
/// 3.57 µs of Gauss–Seidel (measured as above), with this one 3.34 µs.
fn solve_in_place<const N: usize>(a: &mut [[f64; N]; N], b: &mut [f64; N]) {
    let n = N;
    let mut inverse = [0.0; N];
    for k in 0..n {
        let (pivot_rows, rows) = a.split_at_mut(k + 1);
        let pivot = &pivot_rows[k];
        inverse[k] = 1.0 / pivot[k];
        for (offset, row) in rows[..n - k - 1].iter_mut().enumerate() {
            let factor = row[k] * inverse[k];
            for (x, p) in row[k + 1..n].iter_mut().zip(&pivot[k + 1..n]) {
                *x -= factor * p;
            }
            b[k + 1 + offset] -= factor * b[k];
        }
    }
    for k in (0..n).rev() {
        let mut x = b[k];
        for j in k + 1..n {
            x -= a[k][j] * b[j];
        }
        b[k] = x * inverse[k];
    }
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

    /// Four wheels on one rail: the flexibility of a coach side (diagonal wheel + rail,
    /// neighbours 2.5 m apart coupled, the bogies 16.5 m apart barely).
    fn coach_flexibility() -> [f64; 16] {
        let (own, near, far) = (1.0e-9, 1.5e-10, 1e-12);
        [own, near, far, far, near, own * 1.1, far, far, far, far, own * 0.9, near, far, far, near, own]
    }

    #[test]
    fn newton_and_gauss_seidel_find_the_same_solution() {
        let k = 9.0e10;
        let s = coach_flexibility();
        // All closed; one open; a wheel landing (open on entry, closed at the solution) and
        // one lifting (the reverse): the last two make Newton's check fail and fall back.
        let cases: [([f64; 4], [f64; 4]); 4] = [
            ([1.0e-4, 8.0e-5, 9.0e-5, 1.1e-4], [7.0e-5, 6.0e-5, 6.5e-5, 8.0e-5]),
            ([1.0e-4, -2.0e-5, 9.0e-5, 1.1e-4], [7.0e-5, -1.0e-5, 6.5e-5, 8.0e-5]),
            ([1.0e-4, 3.0e-5, 9.0e-5, 1.1e-4], [7.0e-5, -1.0e-6, 6.5e-5, 8.0e-5]),
            ([1.0e-4, -3.0e-5, 9.0e-5, 1.1e-4], [7.0e-5, 1.0e-6, 6.5e-5, 8.0e-5]),
        ];
        for (free, guess) in cases {
            // Warm (Newton first) against cold (every contact open on entry: Gauss–Seidel).
            let (mut warm_f, mut warm_d) = ([0.0; 4], guess);
            let (mut cold_f, mut cold_d) = ([0.0; 4], [0.0; 4]);
            solve_contacts(k, &free, &s, &mut warm_f, &mut warm_d);
            solve_contacts(k, &free, &s, &mut cold_f, &mut cold_d);
            for i in 0..4 {
                let delta = free[i] - (0..4).map(|j| s[4 * i + j] * warm_f[j]).sum::<f64>();
                assert!((delta - warm_d[i]).abs() <= 1e-12 * free[i].abs(), "{free:?} {i}: {delta} vs {}", warm_d[i]);
                assert!((warm_f[i] - hertz_force(k, delta)).abs() <= 1e-9 * warm_f[i].max(1.0));
                assert!((warm_f[i] - cold_f[i]).abs() <= 1e-10 * cold_f[i].max(1.0), "{free:?} {i}: {} vs {}", warm_f[i], cold_f[i]);
            }
        }
    }

    #[test]
    fn newton_is_used_when_the_contacts_stay_as_they_were_and_converges_quadratically() {
        let k = 9.0e10;
        let s = coach_flexibility();
        let free = [1.0e-4, 8.0e-5, 9.0e-5, 1.1e-4];
        let (mut forces, mut deflections) = ([0.0; 4], [7.0e-5, 6.0e-5, 6.5e-5, 8.0e-5]);
        let iterations = newton_on_closed_contacts::<4>(k, &free, &s, &mut forces, &mut deflections);
        assert!(matches!(iterations, Some(2..=5)), "{iterations:?}");
        // From the solution itself: one iteration.
        let mut again = forces;
        assert_eq!(newton_on_closed_contacts::<4>(k, &free, &s, &mut again, &mut deflections), Some(1));
        // A contact that would have to open is refused, and nothing is written.
        let (mut f, mut d) = ([0.0; 4], [7.0e-5, 1.0e-6, 6.5e-5, 8.0e-5]);
        assert_eq!(newton_on_closed_contacts::<4>(k, &[1.0e-4, -3.0e-5, 9.0e-5, 1.1e-4], &s, &mut f, &mut d), None);
        assert_eq!((f, d), ([0.0; 4], [7.0e-5, 1.0e-6, 6.5e-5, 8.0e-5]));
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
