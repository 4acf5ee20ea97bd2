//! Average-acceleration Newmark of the track in its complex modal basis.
//!
//! For γ = ½, β = ¼ Newmark's recursion on (u, u̇) is exactly the trapezoidal rule applied to
//! the first-order form ẋ = S x + G F_c, x = (u, u̇). The trapezoidal map is a rational function
//! of S, (I − hS/2)⁻¹(I + hS/2), so it shares S's eigenvectors for every step size h: in the
//! basis y = V⁻¹x every component advances on its own,
//!
//! ```text
//! y_k ← λ_k y_k + ρ_k (F_n + F_{n+1}),  λ_k = (1 + hμ_k/2)/(1 − hμ_k/2),  ρ_k = (h/2) g̃_k/(1 − hμ_k/2)
//! ```
//!
//! and the rail displacement at the contact is Σ Re(c_k y_k). One step costs a few flops per
//! mode instead of two sparse mat-vecs and a sparse solve, and gives Newmark's results to
//! round-off (measured against [`crate::newmark::SparseNewmark`] in the tests).
//!
//! The eigenproblem is posed in energy coordinates x̂ = (L_Kᵀu, L_Mᵀu̇) with K = L_K L_Kᵀ,
//! M = L_M L_Mᵀ, where the undamped S is skew-symmetric: its eigenvectors are then close to
//! orthogonal and V is well conditioned. Complex-conjugate pairs are kept once with weight 2.
//! Modes the contact neither excites nor sees (antisymmetric ones for a symmetric layout) are
//! dropped: they start at zero and stay there.

use faer::linalg::solvers::Solve;
use faer::{c64, Mat, Side};
use serde::{Deserialize, Serialize};

use crate::error::ModelError;
use crate::newmark::StepCache;
use crate::track::{Entry, PointVector, Track};

/// Per-step-size coefficients, scaled so that the contact displacement is Σ Re q_k.
#[derive(Debug, Clone)]
pub struct ModalStep {
    lambda_re: Vec<f64>,
    lambda_im: Vec<f64>,
    rho_re: Vec<f64>,
    rho_im: Vec<f64>,
    /// Condensed flexibility of one step at the contact, g = Σ Re ρ_k [m/N].
    flexibility: f64,
}

/// Modal state q_k = c_k y_k (real and imaginary parts) and the last contact force [N].
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ModalState {
    pub re: Vec<f64>,
    pub im: Vec<f64>,
}

/// A real output of the track, as modal weights: value = Σ Re(r_k q_k).
#[derive(Debug, Clone)]
struct ModalRow {
    re: Vec<f64>,
    im: Vec<f64>,
}

impl ModalRow {
    fn apply(&self, q: &ModalState) -> f64 {
        let (re, im, qr, qi) = (&self.re[..], &self.im[..self.re.len()], &q.re[..self.re.len()], &q.im[..self.re.len()]);
        lane_sum(re.len(), |k| re[k] * qr[k] - im[k] * qi[k])
    }
}

/// Σ_{k<n} term(k) in four interleaved partial sums, so that the additions do not wait on one
/// another (a single running sum is bound by the add latency: ≈ 0.25 µs over 180 modes).
#[inline]
fn lane_sum(n: usize, term: impl Fn(usize) -> f64) -> f64 {
    let mut sums = [0.0f64; 4];
    let chunks = n / 4 * 4;
    let mut k = 0;
    while k < chunks {
        for (lane, sum) in sums.iter_mut().enumerate() {
            *sum += term(k + lane);
        }
        k += 4;
    }
    for j in chunks..n {
        sums[0] += term(j);
    }
    (sums[0] + sums[1]) + (sums[2] + sums[3])
}

/// The modal integrator.
#[derive(Debug, Clone)]
pub struct ModalNewmark {
    /// Eigenvalues μ_k of S [1/s] of the kept modes.
    mu: Vec<c64>,
    /// Scaled input vector c_k g̃_k of the kept modes.
    input: Vec<c64>,
    steps: StepCache<ModalStep>,
    current: usize,
    state: ModalState,
    /// Static flexibility at the contact from the modal model, f₀ = Σ Re(−c_k g̃_k/μ_k) [m/N].
    static_flexibility: f64,
    observed: Vec<(ModalRow, ModalRow)>,
    /// Number of modes of the track (2 × DOFs) and of those kept.
    pub total_modes: usize,
}

fn dense(n: usize, entries: &[Entry]) -> Mat<f64> {
    let mut m = Mat::<f64>::zeros(n, n);
    for e in entries {
        m[(e.row, e.col)] += e.value;
    }
    m
}

/// Relative size below which a mode's contact residue |c_k g̃_k| counts as zero.
const RESIDUE_CUTOFF: f64 = 1e-13;

impl ModalNewmark {
    /// Builds the modal integrator of `track` seen at `contact`; `observed` lists DOFs whose
    /// displacement and velocity are wanted as outputs.
    pub fn new(track: &Track, contact: &PointVector, observed: &[usize]) -> Result<Self, ModelError> {
        let n = track.dof_count();
        let k = dense(n, &track.stiffness);
        let c = dense(n, &track.damping);
        let m = dense(n, &track.mass);
        let factor_error = |_| ModelError::Factorisation { time_step: 0.0 };
        let lk = k.llt(Side::Lower).map_err(factor_error)?.L().to_owned();
        let lm = m.llt(Side::Lower).map_err(factor_error)?.L().to_owned();
        // B = L_M⁻¹ L_K, D = L_M⁻¹ C L_M⁻ᵀ.
        let mut b = lk.clone();
        lm.solve_lower_triangular_in_place(&mut b);
        let mut y = c.clone();
        lm.solve_lower_triangular_in_place(&mut y);
        let mut d = y.transpose().to_owned();
        lm.solve_lower_triangular_in_place(&mut d);
        let mut s = Mat::<f64>::zeros(2 * n, 2 * n);
        for i in 0..n {
            for j in 0..n {
                s[(i, n + j)] = b[(j, i)];
                s[(n + i, j)] = -b[(i, j)];
                s[(n + i, n + j)] = -d[(i, j)];
            }
        }
        let eigen = s.eigen().map_err(|_| ModelError::Factorisation { time_step: 0.0 })?;
        let vectors = eigen.U();
        let values = eigen.S().column_vector();

        // Input ĝ = (0, L_M⁻¹φ) and observation rows (L_K⁻¹ e)ᵀ for displacements, (L_M⁻¹ e)ᵀ
        // for velocities, all in x̂.
        let mut phi = Mat::<f64>::zeros(n, 1);
        for &(i, w) in &contact.entries {
            phi[(i, 0)] += w;
        }
        let mut g_hat = phi.clone();
        lm.solve_lower_triangular_in_place(&mut g_hat);
        let mut contact_row = phi.clone();
        lk.solve_lower_triangular_in_place(&mut contact_row);

        let mut rhs = Mat::<c64>::zeros(2 * n, 1);
        for i in 0..n {
            rhs[(n + i, 0)] = c64::new(g_hat[(i, 0)], 0.0);
        }
        let lu = vectors.partial_piv_lu();
        let g_tilde = lu.solve(&rhs);

        let row_of = |row: &Mat<f64>, offset: usize| -> Vec<c64> {
            (0..2 * n)
                .map(|kk| {
                    let mut sum = c64::new(0.0, 0.0);
                    for i in 0..n {
                        sum += vectors[(offset + i, kk)] * row[(i, 0)];
                    }
                    sum
                })
                .collect()
        };
        let contact_modal = row_of(&contact_row, 0);
        let mut observed_modal = Vec::new();
        for &dof in observed {
            let mut e = Mat::<f64>::zeros(n, 1);
            e[(dof, 0)] = 1.0;
            let mut disp = e.clone();
            lk.solve_lower_triangular_in_place(&mut disp);
            let mut vel = e;
            lm.solve_lower_triangular_in_place(&mut vel);
            observed_modal.push((row_of(&disp, 0), row_of(&vel, n)));
        }

        // Keep one of each conjugate pair (weight 2) and real modes (weight 1), drop modes with
        // a negligible contact residue.
        let residue = |kk: usize| (contact_modal[kk] * g_tilde[(kk, 0)]).norm();
        let largest = (0..2 * n).map(residue).fold(0.0, f64::max);
        let mut mu = Vec::new();
        let mut input = Vec::new();
        let mut kept = Vec::new();
        for kk in 0..2 * n {
            let value = values[kk];
            let tol = 1e-12 * value.norm();
            let weight = if value.im > tol {
                2.0
            } else if value.im < -tol {
                continue;
            } else {
                1.0
            };
            if residue(kk) <= RESIDUE_CUTOFF * largest {
                continue;
            }
            let ck = contact_modal[kk] * weight;
            mu.push(value);
            input.push(ck * g_tilde[(kk, 0)]);
            kept.push(kk);
        }
        let observed = observed_modal
            .iter()
            .map(|(disp, vel)| {
                let make = |row: &Vec<c64>| {
                    let (re, im): (Vec<f64>, Vec<f64>) = kept
                        .iter()
                        .map(|&kk| {
                            // value = Σ w Re(r_k y_k) with q_k = w c_k y_k: Σ Re((r_k / c_k) q_k).
                            let r = row[kk] / contact_modal[kk];
                            (r.re, r.im)
                        })
                        .unzip();
                    ModalRow { re, im }
                };
                (make(disp), make(vel))
            })
            .collect();
        let static_flexibility = mu.iter().zip(&input).map(|(m, g)| (-g / m).re).sum();
        let modes = mu.len();
        Ok(Self {
            mu,
            input,
            steps: StepCache::default(),
            current: usize::MAX,
            state: ModalState { re: vec![0.0; modes], im: vec![0.0; modes] },
            static_flexibility,
            observed,
            total_modes: 2 * n,
        })
    }

    /// Number of modes advanced per step.
    pub fn mode_count(&self) -> usize {
        self.mu.len()
    }

    /// Static flexibility at the contact [m/N].
    pub fn static_flexibility(&self) -> f64 {
        self.static_flexibility
    }

    /// Static equilibrium under a contact load `load` [N]: q_k = −c_k g̃_k Q/μ_k.
    pub fn set_static(&mut self, load: f64) {
        for k in 0..self.mu.len() {
            let q = -self.input[k] / self.mu[k] * load;
            self.state.re[k] = q.re;
            self.state.im[k] = q.im;
        }
    }

    /// Makes h the current step size.
    pub fn prepare(&mut self, h: f64) -> Result<(), ModelError> {
        let mu = &self.mu;
        let input = &self.input;
        self.current = self.steps.get_or_build(h, || {
            let mut step = ModalStep {
                lambda_re: Vec::with_capacity(mu.len()),
                lambda_im: Vec::with_capacity(mu.len()),
                rho_re: Vec::with_capacity(mu.len()),
                rho_im: Vec::with_capacity(mu.len()),
                flexibility: 0.0,
            };
            for (m, g) in mu.iter().zip(input) {
                let half = m * (0.5 * h);
                let denominator = c64::new(1.0, 0.0) - half;
                let lambda = (c64::new(1.0, 0.0) + half) / denominator;
                let rho = g * (0.5 * h) / denominator;
                step.lambda_re.push(lambda.re);
                step.lambda_im.push(lambda.im);
                step.rho_re.push(rho.re);
                step.rho_im.push(rho.im);
                step.flexibility += rho.re;
            }
            Ok(step)
        })?;
        Ok(())
    }

    /// Number of step sizes prepared so far.
    pub fn factorisations(&self) -> usize {
        self.steps.builds
    }

    /// First half of a step with the previous contact force `force` [N]:
    /// returns (w_free [m], g [m/N]).
    #[inline]
    pub fn predict(&mut self, force: f64) -> (f64, f64) {
        let step = self.steps.get(self.current);
        let q = &mut self.state;
        let m = q.re.len();
        let mut sums = [0.0f64; 4];
        let (lr, li, rr, ri) = (&step.lambda_re[..m], &step.lambda_im[..m], &step.rho_re[..m], &step.rho_im[..m]);
        let (qr, qi) = (&mut q.re[..m], &mut q.im[..m]);
        let chunks = m / 4 * 4;
        let mut k = 0;
        while k < chunks {
            for (lane, sum) in sums.iter_mut().enumerate() {
                let j = k + lane;
                let (yr, yi) = (qr[j], qi[j]);
                let zr = lr[j] * yr - li[j] * yi + rr[j] * force;
                let zi = lr[j] * yi + li[j] * yr + ri[j] * force;
                qr[j] = zr;
                qi[j] = zi;
                *sum += zr;
            }
            k += 4;
        }
        for j in chunks..m {
            let (yr, yi) = (qr[j], qi[j]);
            let zr = lr[j] * yr - li[j] * yi + rr[j] * force;
            let zi = lr[j] * yi + li[j] * yr + ri[j] * force;
            qr[j] = zr;
            qi[j] = zi;
            sums[0] += zr;
        }
        ((sums[0] + sums[1]) + (sums[2] + sums[3]), step.flexibility)
    }

    /// Second half of the step with the solved contact force `force` [N].
    #[inline]
    pub fn correct(&mut self, force: f64) {
        let step = self.steps.get(self.current);
        let q = &mut self.state;
        for ((qr, qi), (rr, ri)) in q.re.iter_mut().zip(q.im.iter_mut()).zip(step.rho_re.iter().zip(&step.rho_im)) {
            *qr += rr * force;
            *qi += ri * force;
        }
    }

    /// Rail displacement at the contact [m].
    pub fn contact_displacement(&self) -> f64 {
        let re = &self.state.re[..];
        lane_sum(re.len(), |k| re[k])
    }

    /// Displacement and velocity of the i-th observed DOF.
    pub fn observed(&self, i: usize) -> (f64, f64) {
        let (disp, vel) = &self.observed[i];
        (disp.apply(&self.state), vel.apply(&self.state))
    }

    /// The modal state.
    pub fn state(&self) -> &ModalState {
        &self.state
    }

    /// Replaces the modal state (sizes checked).
    pub fn set_state(&mut self, state: &ModalState) -> Result<(), ModelError> {
        if state.re.len() != self.mu.len() || state.im.len() != self.mu.len() {
            return Err(ModelError::State { reason: format!("modal state has the wrong size (expected {} modes)", self.mu.len()) });
        }
        self.state.clone_from(state);
        Ok(())
    }
}
