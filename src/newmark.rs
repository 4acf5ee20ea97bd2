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
use faer::reborrow::Reborrow;
use faer::sparse::linalg::cholesky::{factorize_symbolic_cholesky, LltRef, SymbolicCholesky};
use faer::sparse::{SparseColMat, Triplet};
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
    /// Moving contact: K_eff⁻¹ e_i for every rail DOF i of the contact bay (column-major,
    /// `window.count` columns of length n) [m/N].
    columns: Vec<f64>,
    /// Moving contact: e_iᵀ K_eff⁻¹ e_j for the bay's DOFs [m/N].
    coupling: Vec<f64>,
}

/// The rail DOFs a moving contact can touch while it crosses the central bay.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct ContactBay {
    /// First DOF (deflection of the bay's left node).
    pub first_dof: usize,
    /// Number of DOFs (2 per node of the bay).
    pub count: usize,
    /// Rail DOFs one bay shifts by.
    pub shift_dofs: usize,
    /// First block DOF.
    pub first_block: usize,
}

/// What a window shift needs, built once: static shapes of a unit load at the end of the
/// contact range and one bay before it [m/N], and the mass matrix's factor.
struct ShiftData {
    static_at_end: Vec<f64>,
    static_one_bay_back: Vec<f64>,
    mass_factor: Vec<f64>,
    scratch: Vec<f64>,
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
    bay: Option<ContactBay>,
    shift: Option<ShiftData>,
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
    let triplets: Vec<Triplet<usize, usize, f64>> = entries.iter().map(|e| Triplet { row: e.row, col: e.col, val: e.value }).collect();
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
            bay: None,
            shift: None,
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

    /// Lets the contact move within `bay` (see [`SparseNewmark::set_contact`]); call before
    /// the first [`SparseNewmark::prepare`].
    pub fn allow_moving_contact(&mut self, bay: ContactBay) -> Result<(), ModelError> {
        self.bay = Some(bay);
        let stiffness = self.factorise([1.0, 0.0, 0.0], 0.0)?;
        let unit_static = |this: &mut Self, dof: usize| {
            let mut x = vec![0.0; this.n];
            x[dof] = 1.0;
            this.solve(&stiffness, &mut x);
            x
        };
        let end = bay.first_dof + bay.count - 2;
        let static_at_end = unit_static(self, end);
        let static_one_bay_back = unit_static(self, end - bay.shift_dofs);
        let mass_factor = self.factorise([0.0, 0.0, 1.0], 0.0)?;
        self.shift = Some(ShiftData { static_at_end, static_one_bay_back, mass_factor, scratch: vec![0.0; self.n] });
        Ok(())
    }

    /// Moves the contact to a new shape-function vector inside the contact bay.
    pub fn set_contact(&mut self, contact: PointVector) {
        debug_assert!(self.bay.is_some_and(|b| contact.entries.iter().all(|&(i, _)| i >= b.first_dof && i < b.first_dof + b.count)));
        self.contact = contact;
    }

    /// The current contact vector.
    pub fn contact(&self) -> &PointVector {
        &self.contact
    }

    /// Shifts the whole track state one bay back (towards the rear of the wheel): what was
    /// under bay k + 1 is now under bay k, and the bay leaving at the rear is dropped. The
    /// matrices do not change (the track is periodic), so neither does any factorisation.
    ///
    /// The displacement is split into the quasi-static field of the contact force `force` [N]
    /// and the rest: the rest is shifted (the entering bay starts with none of it), the
    /// quasi-static field is laid anew for the load one bay back, so the entering bay continues
    /// the rail's deflection instead of starting from a step (which would ring the whole rail).
    /// The acceleration is then recomputed from the equation of motion with the load at
    /// `contact` (its new position), keeping Newmark's state consistent at the window's ends.
    pub fn shift_one_bay(&mut self, force: f64, contact: &PointVector) {
        let (Some(bay), Some(mut shift)) = (self.bay, self.shift.take()) else { return };
        let blocks = bay.first_block;
        let d = bay.shift_dofs;
        let shift_vector = |v: &mut [f64]| {
            v.copy_within(d..blocks, 0);
            v[blocks - d..blocks].iter_mut().for_each(|x| *x = 0.0);
            v.copy_within(blocks + 1.., blocks);
            let last = v.len() - 1;
            v[last] = 0.0;
        };
        let u = &mut self.state.displacement;
        for (u, s) in u.iter_mut().zip(&shift.static_at_end) {
            *u -= force * s;
        }
        shift_vector(u);
        for (u, s) in u.iter_mut().zip(&shift.static_one_bay_back) {
            *u += force * s;
        }
        shift_vector(&mut self.state.velocity);
        // M a = φF − C v − K u.
        let rhs = &mut shift.scratch;
        rhs.iter_mut().for_each(|r| *r = 0.0);
        contact.add_to(rhs, force);
        sparse_multiply_add_scaled(&self.damping, &self.state.velocity, rhs, -1.0);
        sparse_multiply_add_scaled(&self.stiffness, &self.state.displacement, rhs, -1.0);
        self.solve(&shift.mass_factor, rhs);
        self.state.acceleration.copy_from_slice(rhs);
        self.shift = Some(shift);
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
            let (mut columns, mut coupling) = (Vec::new(), Vec::new());
            if let Some(bay) = self.bay {
                columns = vec![0.0; bay.count * self.n];
                for (i, column) in columns.chunks_exact_mut(self.n).enumerate() {
                    column[bay.first_dof + i] = 1.0;
                    self.solve(&values, column);
                }
                coupling =
                    (0..bay.count * bay.count).map(|ij| columns[(ij / bay.count) * self.n + bay.first_dof + ij % bay.count]).collect();
            }
            Ok(SparseStep { h, values, psi, flexibility, columns, coupling })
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
        let flexibility = match self.bay {
            None => step.flexibility,
            Some(bay) => {
                let mut g = 0.0;
                for &(i, wi) in &self.contact.entries {
                    for &(j, wj) in &self.contact.entries {
                        g += wi * wj * step.coupling[(i - bay.first_dof) * bay.count + (j - bay.first_dof)];
                    }
                }
                g
            }
        };
        (self.contact.dot(&self.predicted), flexibility)
    }

    /// Second half of the step: completes it with the solved contact force `force` [N].
    pub fn correct(&mut self, force: f64) {
        let step = &self.steps.entries[self.current].1;
        let h = step.h;
        let Newmark { gamma, beta } = self.scheme;
        let a0 = 1.0 / (beta * h * h);
        let a2 = 1.0 / (beta * h);
        let a3 = 1.0 / (2.0 * beta) - 1.0;
        let predicted = &self.predicted;
        let s = &mut self.state;
        let update = |i: usize, psi: f64, s: &mut PhysicalState| {
            let u_new = predicted[i] + psi * force;
            let a_new = a0 * (u_new - s.displacement[i]) - a2 * s.velocity[i] - a3 * s.acceleration[i];
            s.velocity[i] += h * ((1.0 - gamma) * s.acceleration[i] + gamma * a_new);
            s.acceleration[i] = a_new;
            s.displacement[i] = u_new;
        };
        match self.bay {
            None => {
                for i in 0..self.n {
                    update(i, step.psi[i], s);
                }
            }
            Some(bay) => {
                // ψ(x) = Σ_a φ_a K_eff⁻¹ e_a over the contact element's four DOFs.
                let n = self.n;
                let [(d0, w0), (d1, w1), (d2, w2), (d3, w3)] = self.contact.entries;
                let column = |d: usize| &step.columns[(d - bay.first_dof) * n..][..n];
                let (c0, c1, c2, c3) = (column(d0), column(d1), column(d2), column(d3));
                for i in 0..n {
                    update(i, w0 * c0[i] + w1 * c1[i] + w2 * c2[i] + w3 * c3[i], s);
                }
            }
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
    sparse_multiply_add_scaled(a, x, y, 1.0);
}

/// y ← y + c·A x for a faer sparse matrix A.
fn sparse_multiply_add_scaled(a: &SparseColMat<usize, f64>, x: &[f64], y: &mut [f64], c: f64) {
    let a = a.rb();
    let col_ptr = a.col_ptr();
    let row_idx = a.row_idx();
    let values = a.val();
    for (j, &xj) in x.iter().enumerate() {
        if xj == 0.0 {
            continue;
        }
        let xj = c * xj;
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
