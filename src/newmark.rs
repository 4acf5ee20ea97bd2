//! Newmark time integration of the linear track, M ü + C u̇ + K u = φ F_c, with the contact
//! force condensed to the contact point.
//!
//! Each step is split in two so that the contact can be solved exactly in between:
//! [`SparseNewmark::predict`] returns the rail displacement at the contact that the step would
//! give with no contact force (w_free) and the step's condensed flexibility g, so that
//! w_c = w_free + g·F_c for the unknown F_c; [`SparseNewmark::correct`] then completes the step
//! with the solved F_c.
//!
//! This is the reference integrator: sparse Cholesky (faer) of the effective matrix
//! K + γ/(βh) C + 1/(βh²) M, factorised once per distinct step size h and cached. The modal
//! integrator in [`crate::modal`] reproduces it to round-off for average acceleration.

use faer::dyn_stack::{MemBuffer, MemStack};
use faer::linalg::cholesky::llt::factor::LltParams;
use faer::sparse::linalg::cholesky::{factorize_symbolic_cholesky, LltRef, SymbolicCholesky};
use faer::sparse::{SparseColMat, Triplet};
use faer::reborrow::Reborrow;
use faer::{Conj, MatMut, Par, Side};
use serde::{Deserialize, Serialize};

use crate::error::ModelError;
use crate::track::{multiply_add, Entry, PointVector, Track};

/// Newmark's parameters.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Newmark {
    /// γ [1].
    pub gamma: f64,
    /// β [1].
    pub beta: f64,
}

impl Newmark {
    /// Whether this is the average-acceleration (trapezoidal) rule, γ = ½, β = ¼.
    pub fn is_average_acceleration(&self) -> bool {
        self.gamma == 0.5 && self.beta == 0.25
    }
}

/// How many distinct step sizes keep their factorisation at once (oldest evicted first).
pub const STEP_CACHE_SIZE: usize = 8;

/// A small cache keyed by step size: factorisations are made once per distinct h and reused.
#[derive(Debug, Clone)]
pub struct StepCache<T> {
    entries: Vec<(u64, T)>,
    /// Number of entries ever built (each one is a factorisation).
    pub builds: usize,
}

impl<T> Default for StepCache<T> {
    fn default() -> Self {
        Self { entries: Vec::new(), builds: 0 }
    }
}

impl<T> StepCache<T> {
    /// Index of the entry for h, building it with `make` when it is new.
    pub fn get_or_build(&mut self, h: f64, make: impl FnOnce() -> Result<T, ModelError>) -> Result<usize, ModelError> {
        let key = h.to_bits();
        if let Some(i) = self.entries.iter().position(|(k, _)| *k == key) {
            return Ok(i);
        }
        let entry = make()?;
        self.builds += 1;
        if self.entries.len() == STEP_CACHE_SIZE {
            self.entries.remove(0);
        }
        self.entries.push((key, entry));
        Ok(self.entries.len() - 1)
    }

    /// The entry at index i.
    pub fn get(&self, i: usize) -> &T {
        &self.entries[i].1
    }
}

/// Physical Newmark state: displacement u [m, rad], velocity u̇, acceleration ü.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct PhysicalState {
    pub displacement: Vec<f64>,
    pub velocity: Vec<f64>,
    pub acceleration: Vec<f64>,
}

/// Factorisation and condensed contact data for one step size.
#[derive(Debug)]
pub struct SparseStep {
    h: f64,
    values: Vec<f64>,
    /// ψ = K_eff⁻¹ φ [m/N].
    psi: Vec<f64>,
    /// g = φᵀψ [m/N].
    flexibility: f64,
}

/// Sparse-Cholesky Newmark integrator of the track.
pub struct SparseNewmark {
    scheme: Newmark,
    n: usize,
    stiffness: SparseColMat<usize, f64>,
    damping: SparseColMat<usize, f64>,
    mass: SparseColMat<usize, f64>,
    /// Triplets of K, C and M together: the effective matrix's pattern.
    pattern: Vec<(usize, usize, [f64; 3])>,
    symbolic: SymbolicCholesky<usize>,
    contact: PointVector,
    steps: StepCache<SparseStep>,
    current: usize,
    solve_buffer: MemBuffer,
    state: PhysicalState,
    predicted: Vec<f64>,
    scratch_p: Vec<f64>,
    scratch_q: Vec<f64>,
    /// Static flexibility f₀ = φᵀK⁻¹φ at the contact [m/N].
    static_flexibility: f64,
    /// K⁻¹φ [m/N].
    static_shape: Vec<f64>,
}

fn to_sparse(n: usize, entries: &[Entry]) -> SparseColMat<usize, f64> {
    let triplets: Vec<Triplet<usize, usize, f64>> =
        entries.iter().map(|e| Triplet { row: e.row, col: e.col, val: e.value }).collect();
    SparseColMat::try_new_from_triplets(n, n, &triplets).expect("track matrix indices are in range")
}

impl SparseNewmark {
    /// Builds the integrator for `track`, contact vector `contact`, in the unloaded state.
    pub fn new(track: &Track, contact: PointVector, scheme: Newmark) -> Result<Self, ModelError> {
        let n = track.dof_count();
        let mut pattern = Vec::with_capacity(track.stiffness.len() + track.damping.len() + track.mass.len());
        pattern.extend(track.stiffness.iter().map(|e| (e.row, e.col, [e.value, 0.0, 0.0])));
        pattern.extend(track.damping.iter().map(|e| (e.row, e.col, [0.0, e.value, 0.0])));
        pattern.extend(track.mass.iter().map(|e| (e.row, e.col, [0.0, 0.0, e.value])));
        let stiffness = to_sparse(n, &track.stiffness);
        let all: Vec<Entry> = pattern.iter().map(|&(row, col, _)| Entry { row, col, value: 1.0 }).collect();
        let symbolic_matrix = to_sparse(n, &all);
        let symbolic = factorize_symbolic_cholesky(symbolic_matrix.symbolic(), Side::Lower, Default::default(), Default::default())
            .map_err(|_| ModelError::Factorisation { time_step: 0.0 })?;
        let solve_buffer = MemBuffer::new(symbolic.solve_in_place_scratch::<f64>(1, Par::Seq));
        let zero = vec![0.0; n];
        let mut this = Self {
            scheme,
            n,
            damping: to_sparse(n, &track.damping),
            mass: to_sparse(n, &track.mass),
            stiffness,
            pattern,
            symbolic,
            contact,
            steps: StepCache::default(),
            current: usize::MAX,
            solve_buffer,
            state: PhysicalState { displacement: zero.clone(), velocity: zero.clone(), acceleration: zero.clone() },
            predicted: zero.clone(),
            scratch_p: zero.clone(),
            scratch_q: zero.clone(),
            static_flexibility: 0.0,
            static_shape: zero,
        };
        // Static: K⁻¹φ through the same factorisation code with the K-only combination.
        let values = this.factorise([1.0, 0.0, 0.0], 0.0)?;
        let mut shape = vec![0.0; n];
        this.contact.add_to(&mut shape, 1.0);
        this.solve(&values, &mut shape);
        this.static_flexibility = this.contact.dot(&shape);
        this.static_shape = shape;
        Ok(this)
    }

    /// Static flexibility of the track at the contact, f₀ = φᵀK⁻¹φ [m/N].
    pub fn static_flexibility(&self) -> f64 {
        self.static_flexibility
    }

    /// Puts the track in static equilibrium under a contact load `load` [N] at rest.
    pub fn set_static(&mut self, load: f64) {
        for (u, s) in self.state.displacement.iter_mut().zip(&self.static_shape) {
            *u = s * load;
        }
        self.state.velocity.iter_mut().for_each(|v| *v = 0.0);
        self.state.acceleration.iter_mut().for_each(|a| *a = 0.0);
    }

    /// Numeric factorisation of c₀K + c₁C + c₂M; returns the factor's values.
    fn factorise(&self, combination: [f64; 3], h: f64) -> Result<Vec<f64>, ModelError> {
        let entries: Vec<Entry> = self
            .pattern
            .iter()
            .map(|&(row, col, v)| Entry { row, col, value: combination[0] * v[0] + combination[1] * v[1] + combination[2] * v[2] })
            .collect();
        let matrix = to_sparse(self.n, &entries);
        let mut values = vec![0.0; self.symbolic.len_val()];
        let mut buffer = MemBuffer::new(self.symbolic.factorize_numeric_llt_scratch::<f64>(Par::Seq, Default::default()));
        self.symbolic
            .factorize_numeric_llt::<f64>(
                &mut values,
                matrix.rb(),
                Side::Lower,
                Default::default(),
                Par::Seq,
                MemStack::new(&mut buffer),
                <faer::Spec<LltParams, f64>>::default(),
            )
            .map_err(|_| ModelError::Factorisation { time_step: h })?;
        Ok(values)
    }

    fn solve(&mut self, values: &[f64], rhs: &mut [f64]) {
        let n = rhs.len();
        let llt = LltRef::new(&self.symbolic, values);
        llt.solve_in_place_with_conj(
            Conj::No,
            MatMut::from_column_major_slice_mut(rhs, n, 1),
            Par::Seq,
            MemStack::new(&mut self.solve_buffer),
        );
    }

    /// Makes h the current step size, factorising K_eff(h) when h is new.
    pub fn prepare(&mut self, h: f64) -> Result<(), ModelError> {
        let Newmark { gamma, beta } = self.scheme;
        let combination = [1.0, gamma / (beta * h), 1.0 / (beta * h * h)];
        let mut steps = std::mem::take(&mut self.steps);
        let index = steps.get_or_build(h, || {
            let mut values = self.factorise(combination, h)?;
            let mut psi = vec![0.0; self.n];
            self.contact.add_to(&mut psi, 1.0);
            let mut values_copy = std::mem::take(&mut values);
            self.solve(&values_copy, &mut psi);
            values = std::mem::take(&mut values_copy);
            let flexibility = self.contact.dot(&psi);
            Ok(SparseStep { h, values, psi, flexibility })
        });
        self.steps = steps;
        self.current = index?;
        Ok(())
    }

    /// Number of factorisations made so far (one per distinct step size).
    pub fn factorisations(&self) -> usize {
        self.steps.builds
    }

    /// First half of a step of the current size: returns (w_free [m], g [m/N]).
    pub fn predict(&mut self) -> (f64, f64) {
        let step = self.steps.get(self.current);
        let h = step.h;
        let Newmark { gamma, beta } = self.scheme;
        let a0 = 1.0 / (beta * h * h);
        let a1 = gamma / (beta * h);
        let a2 = 1.0 / (beta * h);
        let a3 = 1.0 / (2.0 * beta) - 1.0;
        let a4 = gamma / beta - 1.0;
        let a5 = h * (gamma / (2.0 * beta) - 1.0);
        let s = &self.state;
        for i in 0..self.n {
            self.scratch_p[i] = a0 * s.displacement[i] + a2 * s.velocity[i] + a3 * s.acceleration[i];
            self.scratch_q[i] = a1 * s.displacement[i] + a4 * s.velocity[i] + a5 * s.acceleration[i];
        }
        let mut rhs = std::mem::take(&mut self.predicted);
        rhs.iter_mut().for_each(|r| *r = 0.0);
        sparse_multiply_add(&self.mass, &self.scratch_p, &mut rhs);
        sparse_multiply_add(&self.damping, &self.scratch_q, &mut rhs);
        let values = std::mem::take(&mut self.steps.entries[self.current].1.values);
        self.solve(&values, &mut rhs);
        self.steps.entries[self.current].1.values = values;
        self.predicted = rhs;
        let step = self.steps.get(self.current);
        (self.contact.dot(&self.predicted), step.flexibility)
    }

    /// Second half of the step: completes it with the solved contact force `force` [N].
    pub fn correct(&mut self, force: f64) {
        let step = &self.steps.entries[self.current].1;
        let h = step.h;
        let Newmark { gamma, beta } = self.scheme;
        let a0 = 1.0 / (beta * h * h);
        let a2 = 1.0 / (beta * h);
        let a3 = 1.0 / (2.0 * beta) - 1.0;
        let s = &mut self.state;
        for i in 0..self.n {
            let u_new = self.predicted[i] + step.psi[i] * force;
            let a_new = a0 * (u_new - s.displacement[i]) - a2 * s.velocity[i] - a3 * s.acceleration[i];
            s.velocity[i] += h * ((1.0 - gamma) * s.acceleration[i] + gamma * a_new);
            s.acceleration[i] = a_new;
            s.displacement[i] = u_new;
        }
    }

    /// The physical state.
    pub fn state(&self) -> &PhysicalState {
        &self.state
    }

    /// Replaces the physical state (lengths checked).
    pub fn set_state(&mut self, state: &PhysicalState) -> Result<(), ModelError> {
        let ok = [&state.displacement, &state.velocity, &state.acceleration].iter().all(|v| v.len() == self.n);
        if !ok {
            return Err(ModelError::State { reason: format!("track state has the wrong size (expected {} DOFs)", self.n) });
        }
        self.state.clone_from(state);
        Ok(())
    }

    /// Strain energy ½uᵀKu [J] plus kinetic energy ½u̇ᵀMu̇ [J] of the track.
    pub fn energy(&self) -> f64 {
        let mut ku = vec![0.0; self.n];
        let mut mv = vec![0.0; self.n];
        sparse_multiply_add(&self.stiffness, &self.state.displacement, &mut ku);
        sparse_multiply_add(&self.mass, &self.state.velocity, &mut mv);
        let strain: f64 = ku.iter().zip(&self.state.displacement).map(|(a, b)| a * b).sum();
        let kinetic: f64 = mv.iter().zip(&self.state.velocity).map(|(a, b)| a * b).sum();
        0.5 * (strain + kinetic)
    }
}

/// y ← y + A x for a faer sparse matrix A.
fn sparse_multiply_add(a: &SparseColMat<usize, f64>, x: &[f64], y: &mut [f64]) {
    let a = a.rb();
    let col_ptr = a.col_ptr();
    let row_idx = a.row_idx();
    let values = a.val();
    for (j, &xj) in x.iter().enumerate() {
        if xj == 0.0 {
            continue;
        }
        for k in col_ptr[j]..col_ptr[j + 1] {
            y[row_idx[k]] += values[k] * xj;
        }
    }
}

#[allow(dead_code)]
fn entries_multiply_add(entries: &[Entry], x: &[f64], y: &mut [f64]) {
    multiply_add(entries, x, y, 1.0);
}

impl std::fmt::Debug for SparseNewmark {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("SparseNewmark").field("dofs", &self.n).field("factorisations", &self.steps.builds).finish()
    }
}
