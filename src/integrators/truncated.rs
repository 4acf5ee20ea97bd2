//! Average-acceleration Newmark of the track in a truncated complex modal basis with a
//! residual-flexibility (static) correction, for N stationary or moving contacts.
//!
//! Why this integrator: moving contacts and several wheels need a track integrator whose
//! step costs about as little as the exact modal one's with a stationary wheel. Measured
//! (`cargo run --release --example timing`, one run, see docs/performance.md for the figures): the
//! sparse Newmark step costs 11× this one for one moving wheel and 5.2× for four, and the
//! exact modal integrator of four stationary wheels keeps every mode (≈ 650) and needs the
//! whole track's dense eigenproblem at set-up (seconds). Keeping only the modes below
//! [`CUTOFF`]/Δt = 5/Δt and treating the rest as static (their residual flexibility) keeps 143
//! modes for one wheel and 240 for four, changes the contact force by at most 4.4e-4 Q on the
//! paper case and 9.4e-4 Q in any of the six cases of `cargo run --release --example
//! truncation` against the sparse reference (tests/truncated.rs), and converges to it as the
//! cutoff rises (3.5 N on the paper case at 20/Δt). The cutoff is where Newmark's own period
//! error per step is already large: the modes above it are not resolved by the time step
//! anyway.
//!
//! # The method
//!
//! 1. The undamped modes K φ = ω² M φ below ω_c = [`CUTOFF`]/Δt are found from Sturm counts
//!    and inverse iteration on the banded K − σM ([`crate::track::banded::lowest_modes`]); no dense
//!    eigenproblem of the whole track is solved.
//! 2. The damped track reduced to them, η̈ + D η̇ + Ω² η = Φᵀf with D = ΦᵀCΦ, is diagonalised
//!    (the 2m × 2m first-order matrix in energy coordinates). The system is symmetric, so its
//!    complex modes ψ_k (physical shapes Φψ̃_k) are their own left eigenvectors:
//!    u = Σ_k Re(w_k ψ_k y_k), ẏ_k = μ_k y_k + ψ_kᵀf / a_k with a_k = ψ̃_kᵀ(2μ_k I + D)ψ̃_k
//!    (w_k = 2 for a conjugate pair kept once, 1 for a real mode). The trapezoidal rule, which
//!    is Newmark's average acceleration, advances every mode on its own:
//!    y_k ← λ_k y_k + β_k (p_k,n + p_k,n+1), p_k = ψ_kᵀ f, with
//!    λ_k = (1 + hμ_k/2)/(1 − hμ_k/2) and β_k = (h/2)(w_k/a_k)/(1 − hμ_k/2).
//! 3. The modes above ω_c are taken as static: the rail displacement adds R f with the
//!    residual flexibility R = K⁻¹ − Σ_k Re(w_k ψ_k ψ_kᵀ/(−a_k μ_k)), which is K⁻¹ minus
//!    the kept modes' static part. The static deflection is therefore exactly K⁻¹f.
//! 4. A contact at x loads (and sees) the rail through the beam's shape functions φ(x) at the
//!    four DOFs of its element, so ψ_kᵀφ(x) = Σ_a φ_a(x) ψ_k,a: the mode shapes are kept at
//!    the DOFs the moving contacts can touch, and every step projects each contact onto the
//!    modes with four multiply-adds per mode.
//! 5. The window shift of moving contacts (see [`crate::integrators::sparse::SparseNewmark`]) is a fixed
//!    linear map of the modal state, precomputed: the dynamic part of the state (the state
//!    less the quasi-static field of the contact forces) is shifted by one bay in physical
//!    space and projected back onto the kept modes (Φᵀ M P Φ), and the quasi-static field is
//!    laid anew for the forces one bay behind.

use faer::{c64, Mat};
use serde::{Deserialize, Serialize};

use crate::error::ModelError;
use crate::integrators::newmark::StepCache;
use crate::integrators::{dof as dof_observation, Integrator, Observation, TrackIntegrator, TrackState};
use crate::track::banded::{lowest_modes, Banded, Fold, Ordering};
use crate::track::ContactWindow;
use crate::track::{PointVector, Track};

/// Modes are kept up to ω_c = CUTOFF/Δt [rad/s], Δt the design step (`solver.timeStep`):
/// ω_c·Δt = 5 is 8.0 kHz at Δt = 0.1 ms, where Newmark's phase error per step is already
/// large and the mode responds quasi-statically to a contact force that changes over
/// milliseconds. Measured (`cargo run --release --example truncation -- 4,4.5,5,5.5,6`, the
/// largest force difference to the sparse reference over the six cases of one and four
/// wheels): 1.5e-3 Q at 4, 1.2e-3 Q at 4.5, 9.4e-4 Q at 5, 8.1e-4 Q at 5.5, 8.7e-4 Q at 6;
/// 5 keeps 143 modes for one wheel and 240 for four (6 kept 152 and 255) for the same error.
pub const CUTOFF: f64 = 5.0;

/// Evaluates `$call` with the number of contacts `$count` (1 … 8) as the constant `$c`, so that
/// the loops over the contacts unroll; nothing for another number.
macro_rules! with_contact_count {
    ($count:expr, $c:ident => $call:expr) => {
        match $count {
            1 => with_contact_count!(@ 1, $c, $call),
            2 => with_contact_count!(@ 2, $c, $call),
            3 => with_contact_count!(@ 3, $c, $call),
            4 => with_contact_count!(@ 4, $c, $call),
            5 => with_contact_count!(@ 5, $c, $call),
            6 => with_contact_count!(@ 6, $c, $call),
            7 => with_contact_count!(@ 7, $c, $call),
            8 => with_contact_count!(@ 8, $c, $call),
            _ => {}
        }
    };
    (@ $n:literal, $c:ident, $call:expr) => {{
        const $c: usize = $n;
        $call
    }};
}

/// Modes are padded to a multiple of this, so that every loop runs in whole SIMD blocks.
const LANES: usize = 8;

/// The storage of the vectors the kernels stream through that are not vectors of blocks (the
/// blocks, [`ModeBlock`] and the rest, are 64-byte aligned by their type): aligned to
/// aligned-vec's cache line (128 bytes on x86-64), so that no 64-byte AVX-512 load straddles two
/// lines (every vector's length is a multiple of [`LANES`], so every SIMD block of it is aligned
/// too). Measured (four moving wheels, the
/// library's step, best of 6 runs of 6 rounds of 1 s each, one run): 2.10 µs a step with the
/// heap's 16-byte alignment, 1.96 µs with these buffers (and 1.86 µs with every allocation of
/// the process 64-byte aligned, a test allocator); the run-to-run spread, which followed where
/// the allocator happened to place the vectors, narrowed too.
type Buffer<T> = aligned_vec::AVec<T>;

/// A zeroed [`Buffer`] of `n` values.
fn zeros(n: usize) -> Buffer<f64> {
    Buffer::from_iter(0, std::iter::repeat_n(0.0, n))
}

/// The saved state: the kept modes' coordinates and the contact forces at the end of the last
/// step (whose quasi-static residual field belongs to the rail displacement).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct TruncatedState {
    pub re: Vec<f64>,
    pub im: Vec<f64>,
    pub forces: Vec<f64>,
    /// The rail displacement under each contact as the last step left it [m] (kept, not
    /// recomputed from the modes, so that a restored run reports the same bits).
    pub rail: Vec<f64>,
}

/// One real value for each of [`LANES`] modes.
type Lanes = [f64; LANES];

/// The modal state of [`LANES`] modes and the coefficients that advance it, side by side
/// (real parts, imaginary parts): a step reads and writes them together, so they are one
/// stream through the cache rather than ten. Measured (a stand-alone model of the step's
/// passes, four contacts, m_p = 240, best of 8 rounds of 200 000 steps, four runs):
/// 1007–1059 ns a step with ten separate vectors, separate projections and the window
/// columns read in place; 847–885 ns with these blocks, [`ProjectionBlock`]s and each
/// contact's element columns gathered ([`NarrowBlock`]); 1149–1180 ns with the blocks but
/// the columns read in place, and 1003–1076 ns with the columns gathered but the vectors
/// separate: the gain needs both.
#[derive(Debug, Clone, Copy, Default)]
#[repr(C, align(64))]
struct ModeBlock {
    /// λ_k = (1 + hμ_k/2)/(1 − hμ_k/2) of the current step size h [1].
    lambda: [Lanes; 2],
    /// β_k = (h/2)(w_k/a_k)/(1 − hμ_k/2) of the current step size: y_k per unit of
    /// p_k,n + p_k,n+1 (see the module docs).
    beta: [Lanes; 2],
    /// The modal coordinates y_k.
    y: [Lanes; 2],
    /// p_k = Σ_i F_i π_ik of the last step's forces, where the predict sums it (when z is not
    /// formed ahead, see `z_current`; the correction forms it in registers only).
    p: [Lanes; 2],
    /// z_k = λ_k y_k + β_k p_k, the step's free state: formed by the predict, or already by
    /// the correction before it (see `z_current`).
    z: [Lanes; 2],
}

/// π_ik = ψ_kᵀφ_i of one contact over [`LANES`] modes (real parts, imaginary parts).
#[derive(Debug, Clone, Copy, Default)]
#[repr(C, align(64))]
struct ProjectionBlock([Lanes; 2]);

/// ψ_k at the four DOFs of one contact's element over [`LANES`] modes, per DOF the real parts
/// then the imaginary ones, in single precision: what the moving contacts' projection reads
/// where the CPU widens eight values in one instruction (AVX-512).
#[derive(Debug, Clone, Copy, Default)]
#[repr(C, align(64))]
struct NarrowBlock([[[f32; LANES]; 2]; 4]);

/// The same values in double precision, read elsewhere.
#[derive(Debug, Clone, Copy, Default)]
#[repr(C, align(64))]
struct WideBlock([[Lanes; 2]; 4]);

/// Per-step-size coefficients.
#[derive(Debug, Clone)]
struct Step {
    lambda_re: Vec<f64>,
    lambda_im: Vec<f64>,
    beta_re: Vec<f64>,
    beta_im: Vec<f64>,
    /// One step's flexibility between the window DOFs, Σ_k Re(ψ_ka β_k ψ_kb) + R_ab (W × W)
    /// [m/N].
    coupling: Vec<f64>,
}

/// A DOF whose motion is reported: its modal rows and its residual flexibility against the
/// window DOFs.
#[derive(Debug, Clone)]
struct Row {
    /// ψ_k at the DOF: m_p real parts, then m_p imaginary ones.
    displacement: Buffer<f64>,
    /// μ_k ψ_k at the DOF, the same way.
    velocity: Buffer<f64>,
    /// R between the DOF and each window DOF [m/N].
    residual: Vec<f64>,
}

/// The precomputed window shift.
#[derive(Debug, Clone)]
struct Shift {
    /// (2m_p × 2m_p, row-major) on (Re y, Im y), its entries rounded to single precision
    /// (see [`MatVec`]).
    matrix: Buffer<f64>,
    /// The same values in single precision, which the shift reads where the CPU converts
    /// them fast (AVX-512).
    narrow: Buffer<f32>,
    scratch: Buffer<f64>,
    projection: Vec<ProjectionBlock>,
}

/// The truncated modal integrator (see the module docs).
#[derive(Clone)]
pub struct TruncatedModal {
    arch: pulp::Arch,
    /// Kept complex modes m_c and their padded count m_p.
    modes: usize,
    padded: usize,
    /// Undamped modes the basis was built from.
    undamped: usize,
    mu: Vec<c64>,
    /// w_k / a_k.
    gain: Vec<c64>,
    /// g_k = −(w_k/a_k)/μ_k, the static response of mode k to a unit modal load (y_k per
    /// unit p_k), divided once at set-up rather than at every window shift.
    static_gain: Vec<c64>,
    /// Window DOFs, ascending, and the column of each DOF (usize::MAX outside the window).
    window: Vec<usize>,
    column_of: Vec<usize>,
    /// ψ_k at each window DOF: per DOF m_p real parts then m_p imaginary ones. The shapes are
    /// rounded to single precision (see [`project_simd`]), and every window quantity is built
    /// from the rounded ones, so the method stays consistent (the static deflection exact).
    columns: Buffer<f64>,
    /// The same values in single precision (exactly), which the moving contacts' projection
    /// reads where the CPU converts them fast (AVX-512).
    narrow: Buffer<f32>,
    /// Residual flexibility between the window DOFs (W × W) [m/N].
    residual: Vec<f64>,
    /// K⁻¹ between the window DOFs (W × W) [m/N].
    static_window: Vec<f64>,
    /// Reported DOFs: the construction's observed ones first, then the extra ones.
    rows: Vec<Row>,
    row_of: Vec<usize>,
    moving: bool,
    shift: Option<Shift>,
    contacts: Vec<PointVector>,
    /// The projections π_ik = ψ_kᵀφ_i of the contacts (N × 2m_p). When the contacts have
    /// moved (`stale`), they are still those of the previous step's contacts, where the last
    /// forces act, until the next predict has summed what it needs of them and overwritten
    /// them. One buffer, not two swapped: measured (four moving wheels, the library's step
    /// with WheelRail4.fmu's outputs, best of 6 runs of 10 rounds of 1 s each), writing the
    /// new projections over the ones the last correction has just read, rather than into the
    /// buffer of two steps before, took the step from 2.36 to 2.29 µs. N × m_p / LANES
    /// blocks, contact after contact.
    projections: Vec<ProjectionBlock>,
    /// Whether `projections` is out of date with `contacts`.
    stale: bool,
    steps: StepCache<Step>,
    current: usize,
    /// The modal state, [`LANES`] modes a block (m_p / LANES blocks).
    modal: Vec<ModeBlock>,
    /// The element columns (see [`NarrowBlock`]; m_p / LANES blocks each) of every window
    /// element a contact has been in, gathered from the window columns the first time: in
    /// single precision where the CPU has AVX-512, in double elsewhere (the other one empty).
    narrow_elements: Vec<NarrowBlock>,
    wide_elements: Vec<WideBlock>,
    /// The gathered elements' four window columns, in the order they were gathered.
    gathered: Vec<[usize; 4]>,
    /// Which gathered element starts at each window column (usize::MAX: none yet).
    element_at: Vec<usize>,
    /// Where each contact's element's first block is among the element columns.
    contact_elements: Vec<usize>,
    /// Whether the blocks' `z` is already the next step's free state λy + βp of the current y,
    /// the step size and p = Σ_i F_i π_i of `forces` where they act (the previous projections),
    /// as [`TrackIntegrator::correct`] leaves it: it forms z in its pass over the modes, where
    /// y and p are in registers. The next predict with those forces then reads z alone instead
    /// of λ, β, y and p (the same sums, so the same bits; measured: see [`Predict`]); otherwise
    /// it sums p again from the previous projections and forms z (the same sums again). A
    /// change of the step size, a window shift, a restored state or a static start clear it.
    z_current: bool,
    /// Contact forces of the last step [N] and the rail displacement under each contact [m].
    forces: Vec<f64>,
    rail: Vec<f64>,
    free: Vec<f64>,
    flexibility: Vec<f64>,
    /// Whether `flexibility` holds the current contacts' step flexibility.
    flexibility_valid: bool,
    /// The step's coupling [m/N] between the window columns of every pair of contacts, 4 × 4
    /// each (see [`gather_blocks`]), for the columns in `block_columns` and the step size
    /// `block_step`.
    blocks: Vec<f64>,
    block_columns: Vec<[usize; 4]>,
    block_step: usize,
    static_flexibility: Vec<f64>,
}

impl std::fmt::Debug for TruncatedModal {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("TruncatedModal")
            .field("modes", &self.modes)
            .field("undamped", &self.undamped)
            .field("window", &self.window.len())
            .field("moving", &self.moving)
            .finish()
    }
}

fn pad(m: usize) -> usize {
    m.div_ceil(LANES) * LANES
}

/// One element's columns, block after block (see [`NarrowBlock`]), from the window columns
/// `source` (per window column m_p real parts, then m_p imaginary ones), `columns` the
/// element's four window columns.
fn gather_element<T: Copy + Default>(source: &[T], mp: usize, columns: [usize; 4]) -> impl Iterator<Item = [[[T; LANES]; 2]; 4]> + '_ {
    (0..mp / LANES).map(move |k| {
        let mut block = [[[T::default(); LANES]; 2]; 4];
        for (a, &c) in columns.iter().enumerate() {
            for (part, lanes) in block[a].iter_mut().enumerate() {
                let at = c * 2 * mp + part * mp + k * LANES;
                lanes.copy_from_slice(&source[at..at + LANES]);
            }
        }
        block
    })
}

/// Whether the kernels read single-precision columns on this CPU (AVX-512).
fn narrow_arch(arch: pulp::Arch) -> bool {
    #[cfg(target_arch = "x86_64")]
    if matches!(arch, pulp::Arch::V4(_)) {
        return true;
    }
    let _ = arch;
    false
}

impl TruncatedModal {
    /// Builds the integrator of `track` with contacts `contacts`, keeping the modes up to
    /// `cutoff` [rad/s]. With `window` the contacts may move inside it (and the track
    /// shifts); `observed` are the observations [`TrackIntegrator::observed_motion`] reports and
    /// `extra` further DOFs [`TrackIntegrator::dof_motion`] reports.
    pub fn new(
        track: &Track,
        contacts: &[PointVector],
        window: Option<&ContactWindow>,
        observed: &[Observation],
        extra: &[usize],
        cutoff: f64,
    ) -> Result<Self, ModelError> {
        let failure = || ModelError::Factorisation { time_step: 0.0 };
        let n = track.dof_count();
        let ordering = Ordering::along_rail(track);
        let stiffness = Banded::combination(n, &ordering, &[(&track.stiffness, 1.0)]);
        // The symmetric and the antisymmetric modes apart (see [`Fold`]): two half-size
        // problems, and the damped one splits too, since C is mirror-symmetric as well.
        let mut classes = Vec::new();
        for sign in [1.0, -1.0] {
            let fold = Fold::new(track, sign);
            let k_f = fold.banded(&[(&track.stiffness, 1.0)]);
            let m_f = fold.banded(&[(&track.mass, 1.0)]);
            let (omega2, folded) = lowest_modes(&k_f, &m_f, cutoff * cutoff)?;
            let mut phi = Mat::<f64>::zeros(n, omega2.len());
            let mut column = vec![0.0; fold.len];
            let mut physical = vec![0.0; n];
            for j in 0..omega2.len() {
                for i in 0..fold.len {
                    column[i] = folded[(i, j)];
                }
                fold.unfold(&column, &mut physical);
                for dof in 0..n {
                    phi[(dof, j)] = physical[dof];
                }
            }
            classes.push((omega2, phi));
        }
        // Global undamped basis Φ = [Φ_sym, Φ_anti] (n × m); D = ΦᵀCΦ is block diagonal.
        let m = classes.iter().map(|c| c.0.len()).sum::<usize>();
        let mut phi = Mat::<f64>::zeros(n, m);
        let mut omega2 = Vec::with_capacity(m);
        {
            let mut j0 = 0;
            for (w2, p) in &classes {
                for j in 0..w2.len() {
                    for dof in 0..n {
                        phi[(dof, j0 + j)] = p[(dof, j)];
                    }
                }
                omega2.extend_from_slice(w2);
                j0 += w2.len();
            }
        }
        let omega: Vec<f64> = omega2.iter().map(|w| w.max(0.0).sqrt()).collect();
        let mut c_phi = Mat::<f64>::zeros(n, m);
        for e in &track.damping {
            for j in 0..m {
                c_phi[(e.row, j)] += e.value * phi[(e.col, j)];
            }
        }
        let mut d = phi.transpose() * &c_phi;
        // Symmetrise, and drop the round-off coupling between the classes.
        let m_sym = classes[0].0.len();
        for i in 0..m {
            for j in 0..i {
                let same = (i < m_sym) == (j < m_sym);
                let v = if same { 0.5 * (d[(i, j)] + d[(j, i)]) } else { 0.0 };
                d[(i, j)] = v;
                d[(j, i)] = v;
            }
        }
        // Each class: the first-order matrix in energy coordinates (Ωη, η̇), diagonalised.
        let mut mu = Vec::new();
        let mut gain: Vec<c64> = Vec::new();
        // ψ̃ of each kept mode, over the global undamped modes (zero outside its class).
        let mut shapes: Vec<Vec<c64>> = Vec::new();
        for (first, size) in [(0, m_sym), (m_sym, m - m_sym)] {
            if size == 0 {
                continue;
            }
            let mut s = Mat::<f64>::zeros(2 * size, 2 * size);
            for i in 0..size {
                s[(i, size + i)] = omega[first + i];
                s[(size + i, i)] = -omega[first + i];
                for j in 0..size {
                    s[(size + i, size + j)] = -d[(first + i, first + j)];
                }
            }
            let eigen = s.eigen().map_err(|_| failure())?;
            let values = eigen.S().column_vector();
            let u = eigen.U();
            // D ψ̃ for all the class's eigenvectors at once (top half / Ω).
            let block = d.as_ref().submatrix(first, first, size, size);
            let top_re = Mat::<f64>::from_fn(size, 2 * size, |j, k| u[(j, k)].re / omega[first + j]);
            let top_im = Mat::<f64>::from_fn(size, 2 * size, |j, k| u[(j, k)].im / omega[first + j]);
            let d_re = block * &top_re;
            let d_im = block * &top_im;
            for k in 0..2 * size {
                let value = values[k];
                let tol = 1e-12 * value.norm();
                // Keep one of each conjugate pair (weight 2) and the real modes (weight 1).
                let weight = if value.im > tol {
                    2.0
                } else if value.im < -tol {
                    continue;
                } else {
                    1.0
                };
                // a = ψ̃ᵀ(2μ I + D)ψ̃ (no conjugation).
                let mut a = c64::new(0.0, 0.0);
                for j in 0..size {
                    let psi = c64::new(top_re[(j, k)], top_im[(j, k)]);
                    a += psi * (psi * value * 2.0 + c64::new(d_re[(j, k)], d_im[(j, k)]));
                }
                if !(a.norm() > 0.0 && a.norm().is_finite()) {
                    return Err(failure());
                }
                let mut shape = vec![c64::new(0.0, 0.0); m];
                for j in 0..size {
                    shape[first + j] = c64::new(top_re[(j, k)], top_im[(j, k)]);
                }
                mu.push(value);
                gain.push(c64::new(weight, 0.0) / a);
                shapes.push(shape);
            }
        }
        let modes = mu.len();
        let padded = pad(modes);
        // Physical mode shapes Ψ = Φ Ψ̃ (n × m_c), real and imaginary parts.
        let shapes_re = Mat::<f64>::from_fn(m, modes, |j, k| shapes[k][j].re);
        let shapes_im = Mat::<f64>::from_fn(m, modes, |j, k| shapes[k][j].im);
        let psi_re = &phi * &shapes_re;
        let psi_im = &phi * &shapes_im;
        let k_factor = stiffness.factorise();
        if k_factor.negative_pivots() > 0 {
            return Err(failure());
        }
        let shape_at = |dof: usize| -> Vec<c64> { (0..modes).map(|k| c64::new(psi_re[(dof, k)], psi_im[(dof, k)])).collect() };
        let split = |values: &[c64]| -> Vec<f64> {
            let mut out = vec![0.0; 2 * padded];
            for (k, v) in values.iter().enumerate() {
                out[k] = v.re;
                out[padded + k] = v.im;
            }
            out
        };
        // Window DOFs: the moving window, or the stationary contacts' own.
        let window_dofs: Vec<usize> = match window {
            Some(w) => w.dofs.clone(),
            None => {
                let mut dofs: Vec<usize> = contacts.iter().flat_map(|c| c.entries.iter().map(|&(d, _)| d)).collect();
                dofs.sort_unstable();
                dofs.dedup();
                dofs
            }
        };
        let width = window_dofs.len();
        let mut column_of = vec![usize::MAX; n];
        for (c, &d) in window_dofs.iter().enumerate() {
            column_of[d] = c;
        }
        let single = |v: f64| f64::from(v as f32);
        let window_shapes: Vec<Vec<c64>> =
            window_dofs.iter().map(|&d| shape_at(d).iter().map(|v| c64::new(single(v.re), single(v.im))).collect()).collect();
        let columns: Buffer<f64> = Buffer::from_iter(0, window_shapes.iter().flat_map(|s| split(s)));
        let narrow: Buffer<f32> = Buffer::from_iter(0, columns.iter().map(|&v| v as f32));
        // Static: g_k = −(w_k/a_k)/μ_k, modal static flexibility Σ Re(ψ_a g ψ_b).
        let static_gain: Vec<c64> = mu.iter().zip(&gain).map(|(m, g)| -g / m).collect();
        let modal_static = |a: &[c64], b: &[c64]| -> f64 { (0..modes).map(|k| (a[k] * b[k] * static_gain[k]).re).sum() };
        // K⁻¹ columns at the window and reported DOFs.
        let inverse_column = |dof: usize| -> Vec<f64> {
            let mut x = vec![0.0; n];
            x[ordering.position[dof]] = 1.0;
            k_factor.solve(&mut x);
            (0..n).map(|d| x[ordering.position[d]]).collect()
        };
        let mut static_window = vec![0.0; width * width];
        let mut residual = vec![0.0; width * width];
        for (a, &da) in window_dofs.iter().enumerate() {
            let column = inverse_column(da);
            for (b, &db) in window_dofs.iter().enumerate() {
                static_window[a * width + b] = column[db];
                residual[a * width + b] = column[db] - modal_static(&window_shapes[a], &window_shapes[b]);
            }
        }
        // Reported rows.
        let mut row_of = vec![usize::MAX; n];
        let mut rows = Vec::new();
        let extra: Vec<Observation> = extra.iter().map(|&d| dof_observation(d)).collect();
        for observation in observed.iter().chain(&extra) {
            // One DOF: its own shape and K⁻¹ column; a weighted sum: theirs, summed.
            let (shape, column) = match observation[..] {
                [(dof, 1.0)] => (shape_at(dof), inverse_column(dof)),
                _ => {
                    let mut shape = vec![c64::new(0.0, 0.0); modes];
                    let mut column = vec![0.0; n];
                    for &(dof, weight) in observation {
                        shape.iter_mut().zip(shape_at(dof)).for_each(|(s, v)| *s += v * weight);
                        column.iter_mut().zip(inverse_column(dof)).for_each(|(c, v)| *c += v * weight);
                    }
                    (shape, column)
                }
            };
            let velocity: Vec<c64> = shape.iter().zip(&mu).map(|(s, m)| s * m).collect();
            let residual = window_dofs.iter().zip(&window_shapes).map(|(&db, sb)| column[db] - modal_static(&shape, sb)).collect();
            if let [(dof, weight)] = observation[..] {
                if weight == 1.0 && row_of[dof] == usize::MAX {
                    row_of[dof] = rows.len();
                }
            }
            rows.push(Row {
                displacement: Buffer::from_slice(0, &split(&shape)),
                velocity: Buffer::from_slice(0, &split(&velocity)),
                residual,
            });
        }
        let shift = match window {
            Some(w) => Some(shift_map(track, w, &phi, &d, &omega, &mu, &gain, &shapes, padded, pulp::Arch::new())?),
            None => None,
        };
        let count = contacts.len();
        let mut this = Self {
            arch: pulp::Arch::new(),
            modes,
            padded,
            undamped: m,
            static_gain,
            mu,
            gain,
            window: window_dofs,
            column_of,
            columns,
            narrow,
            residual,
            static_window,
            rows,
            row_of,
            moving: window.is_some(),
            shift,
            contacts: contacts.to_vec(),
            projections: vec![ProjectionBlock::default(); count * padded / LANES],
            stale: true,
            steps: StepCache::default(),
            current: usize::MAX,
            modal: vec![ModeBlock::default(); padded / LANES],
            narrow_elements: Vec::new(),
            wide_elements: Vec::new(),
            gathered: Vec::new(),
            element_at: vec![usize::MAX; width],
            contact_elements: vec![0; count],
            z_current: false,
            forces: vec![0.0; count],
            rail: vec![0.0; count],
            free: vec![0.0; count],
            flexibility: vec![0.0; count * count],
            flexibility_valid: false,
            blocks: vec![0.0; count * count * 16],
            block_columns: vec![[usize::MAX; 4]; count],
            block_step: usize::MAX,
            static_flexibility: Vec::new(),
        };
        if this.moving {
            // Room for every element the contacts can enter (each starts at its own window
            // column), so that gathering one in a step allocates nothing.
            let blocks = width * padded / LANES;
            if narrow_arch(this.arch) {
                this.narrow_elements.reserve_exact(blocks);
            } else {
                this.wide_elements.reserve_exact(blocks);
            }
            this.gathered.reserve_exact(width);
        }
        this.refresh_projections();
        this.static_flexibility = this.window_form(&this.static_window);
        Ok(this)
    }

    /// Number of complex modes advanced per step.
    pub fn mode_count(&self) -> usize {
        self.modes
    }

    /// Number of undamped modes below the cutoff the basis was built from.
    pub fn undamped_modes(&self) -> usize {
        self.undamped
    }

    /// The DOFs the contacts may touch.
    pub fn window(&self) -> &[usize] {
        &self.window
    }

    /// N × N form φ_iᵀ A φ_j of a W × W window matrix A at the current contacts.
    fn window_form(&self, matrix: &[f64]) -> Vec<f64> {
        let count = self.contacts.len();
        let columns: Vec<[usize; 4]> = self.contacts.iter().map(|c| c.entries.map(|(d, _)| self.column_of[d])).collect();
        let weights: Vec<[f64; 4]> = self.contacts.iter().map(|c| c.entries.map(|(_, w)| w)).collect();
        let mut blocks = vec![0.0; count * count * 16];
        gather_blocks(matrix, self.window.len(), &columns, &mut blocks);
        let mut out = vec![0.0; count * count];
        form_blocks(&weights, &blocks, &mut out);
        out
    }

    /// The step flexibility φ_iᵀ G φ_j [m/N] at the current contacts into `flexibility`, G the
    /// step's coupling of the window DOFs, from the 4 × 4 blocks of G between the contacts'
    /// elements: gathered from G when a contact enters another element or the step size
    /// changes, read contiguously at the other steps (the same sums as [`Self::window_form`],
    /// so the same bits). The number of contacts is made a constant, so that the small loops
    /// unroll. Measured (four moving wheels, the library's step, time stamp counter around
    /// the form): 400 cycles a step gathering from G with the number of contacts known at run
    /// time, 310 with it a constant (best of 5 rounds of 1 s), and 263–273 against 220–233
    /// without and with the blocks kept (best of 8 rounds, three runs each).
    fn step_flexibility(&mut self) {
        with_contact_count!(self.contacts.len(), C => self.step_flexibility_of::<C>());
    }

    #[inline(always)]
    fn step_flexibility_of<const C: usize>(&mut self) {
        // (Plain loops: `array::from_fn` and `map` here were 30 % of the function, not inlined.)
        let (mut columns, mut weights) = ([[0; 4]; C], [[0.0; 4]; C]);
        for (i, contact) in self.contacts[..C].iter().enumerate() {
            for (a, &(d, w)) in contact.entries.iter().enumerate() {
                (columns[i][a], weights[i][a]) = (self.column_of[d], w);
            }
        }
        if self.block_step != self.current || self.block_columns[..] != columns[..] {
            gather_blocks(&self.steps.get(self.current).coupling, self.window.len(), &columns, &mut self.blocks);
            self.block_columns.copy_from_slice(&columns);
            self.block_step = self.current;
        }
        form_blocks(&weights, &self.blocks, &mut self.flexibility[..C * C]);
    }

    /// π_i = Σ_a φ_ia ψ_a for the current contacts.
    fn refresh_projections(&mut self) {
        let mut out = std::mem::take(&mut self.projections);
        self.project_into(&self.contacts, &mut out);
        self.projections = out;
        self.stale = false;
    }

    /// The projections of `contacts`, one after another (m_p / LANES blocks each), read from
    /// the window columns in place.
    fn project_into(&self, contacts: &[PointVector], out: &mut [ProjectionBlock]) {
        self.arch.dispatch(Simd(Project { columns: (&self.columns, &self.narrow), column_of: &self.column_of, contacts, out }));
    }

    /// Finds each contact's element columns, gathering those of an element no contact has
    /// been in before (see [`NarrowBlock`]).
    fn find_elements(&mut self) {
        let (mp, count) = (self.padded, self.padded / LANES);
        for (i, contact) in self.contacts.iter().enumerate() {
            let columns = contact.entries.map(|(d, _)| self.column_of[d]);
            let known = self.element_at[columns[0]];
            if known != usize::MAX && self.gathered[known] == columns {
                self.contact_elements[i] = known * count;
                continue;
            }
            if narrow_arch(self.arch) {
                self.narrow_elements.extend(gather_element(&self.narrow, mp, columns).map(NarrowBlock));
            } else {
                self.wide_elements.extend(gather_element(&self.columns, mp, columns).map(WideBlock));
            }
            self.element_at[columns[0]] = self.gathered.len();
            self.contact_elements[i] = self.gathered.len() * count;
            self.gathered.push(columns);
        }
    }

    /// The modal coordinate y_k.
    fn y(&self, k: usize) -> c64 {
        let block = &self.modal[k / LANES];
        c64::new(block.y[0][k % LANES], block.y[1][k % LANES])
    }

    fn set_y(&mut self, k: usize, y: c64) {
        let block = &mut self.modal[k / LANES];
        (block.y[0][k % LANES], block.y[1][k % LANES]) = (y.re, y.im);
    }

    /// Puts the current step size's λ_k and β_k into the blocks.
    fn load_coefficients(&mut self) {
        let step = self.steps.get(self.current);
        for (k, block) in self.modal.iter_mut().enumerate() {
            let modes = k * LANES..(k + 1) * LANES;
            block.lambda[0].copy_from_slice(&step.lambda_re[modes.clone()]);
            block.lambda[1].copy_from_slice(&step.lambda_im[modes.clone()]);
            block.beta[0].copy_from_slice(&step.beta_re[modes.clone()]);
            block.beta[1].copy_from_slice(&step.beta_im[modes]);
        }
    }

    /// The residual displacement at row r from the current forces at the current contacts.
    fn row_residual(&self, row: &Row) -> f64 {
        let mut sum = 0.0;
        for (force, contact) in self.forces.iter().zip(&self.contacts) {
            for &(a, w) in &contact.entries {
                sum += force * w * row.residual[self.column_of[a]];
            }
        }
        sum
    }

    fn row_motion(&self, row: &Row) -> (f64, f64) {
        let mp = self.padded;
        let (displacement, velocity) = self.arch.dispatch(Simd(RowMotion { row, blocks: &self.modal, mp }));
        (displacement + self.row_residual(row), velocity)
    }

    fn build_step(&self, h: f64) -> Step {
        let mp = self.padded;
        let mut step = Step {
            lambda_re: vec![0.0; mp],
            lambda_im: vec![0.0; mp],
            beta_re: vec![0.0; mp],
            beta_im: vec![0.0; mp],
            coupling: self.residual.clone(),
        };
        let one = c64::new(1.0, 0.0);
        for k in 0..self.modes {
            let half = self.mu[k] * (0.5 * h);
            let denominator = one - half;
            let lambda = (one + half) / denominator;
            let beta = self.gain[k] * (0.5 * h) / denominator;
            step.lambda_re[k] = lambda.re;
            step.lambda_im[k] = lambda.im;
            step.beta_re[k] = beta.re;
            step.beta_im[k] = beta.im;
        }
        let width = self.window.len();
        for a in 0..width {
            let ca = &self.columns[a * 2 * mp..(a + 1) * 2 * mp];
            for b in a..width {
                let cb = &self.columns[b * 2 * mp..(b + 1) * 2 * mp];
                let mut g = 0.0;
                for k in 0..self.modes {
                    // Re(ψ_a β ψ_b).
                    let (pr, pi) = (ca[k] * cb[k] - ca[mp + k] * cb[mp + k], ca[k] * cb[mp + k] + ca[mp + k] * cb[k]);
                    g += pr * step.beta_re[k] - pi * step.beta_im[k];
                }
                step.coupling[a * width + b] += g;
                if b != a {
                    step.coupling[b * width + a] += g;
                }
            }
        }
        step
    }
}

/// The 4 × 4 blocks A[columns_i, columns_j] (i ≤ j, block (i, j) at (i·N + j)·16) of a W × W
/// window matrix A, `columns` each contact's four window columns.
#[inline(always)]
fn gather_blocks(matrix: &[f64], width: usize, columns: &[[usize; 4]], blocks: &mut [f64]) {
    let count = columns.len();
    for i in 0..count {
        for j in i..count {
            let block = &mut blocks[(i * count + j) * 16..(i * count + j + 1) * 16];
            for (a, &ca) in columns[i].iter().enumerate() {
                for (b, &cb) in columns[j].iter().enumerate() {
                    block[a * 4 + b] = matrix[ca * width + cb];
                }
            }
        }
    }
}

/// The symmetric N × N form Σ_a w_ia Σ_b w_jb B_ij[a][b] of the blocks of [`gather_blocks`],
/// `weights` each contact's four shape-function weights (the window matrices are symmetric).
#[inline(always)]
fn form_blocks(weights: &[[f64; 4]], blocks: &[f64], out: &mut [f64]) {
    let count = weights.len();
    for i in 0..count {
        for j in i..count {
            let block: &[f64; 16] = blocks[(i * count + j) * 16..(i * count + j + 1) * 16].try_into().expect("4 × 4");
            let (wi, wj) = (&weights[i], &weights[j]);
            // h = B w_j, then g = w_i · h, each sum as two pairs (short chains).
            let mut h = [0.0; 4];
            for (h, r) in h.iter_mut().zip(block.chunks_exact(4)) {
                *h = (r[0] * wj[0] + r[1] * wj[1]) + (r[2] * wj[2] + r[3] * wj[3]);
            }
            let g = (wi[0] * h[0] + wi[1] * h[1]) + (wi[2] * h[2] + wi[3] * h[3]);
            out[i * count + j] = g;
            out[j * count + i] = g;
        }
    }
}

/// p = Σ_i F_i π_i, in plain arithmetic (static starts).
fn accumulate(blocks: &mut [ModeBlock], forces: &[f64], projections: &[ProjectionBlock]) {
    let count = blocks.len();
    blocks.iter_mut().for_each(|block| block.p = [[0.0; LANES]; 2]);
    for (i, &f) in forces.iter().enumerate() {
        if f == 0.0 {
            continue;
        }
        for (block, q) in blocks.iter_mut().zip(&projections[i * count..(i + 1) * count]) {
            for (p, q) in block.p.iter_mut().zip(&q.0) {
                for (p, q) in p.iter_mut().zip(q) {
                    *p += f * q;
                }
            }
        }
    }
}

/// A kernel compiled for the best SIMD instruction set of the CPU (AVX2 and FMA on x86-64,
/// chosen at run time): its body is inlined into [`pulp`]'s dispatched function. The loops
/// run over whole SIMD vectors only, since the modes are padded to [`LANES`].
trait Kernel {
    type Output;
    fn run<S: pulp::Simd>(self, simd: S) -> Self::Output;
}

struct Simd<K>(K);

impl<K: Kernel> pulp::WithSimd for Simd<K> {
    type Output = K::Output;
    #[inline(always)]
    fn with_simd<S: pulp::Simd>(self, simd: S) -> K::Output {
        self.0.run(simd)
    }
}

/// The SIMD vectors of a slice (its length a multiple of [`LANES`]).
#[inline(always)]
fn vectors<S: pulp::Simd>(x: &[f64]) -> &[S::f64s] {
    S::as_simd_f64s(x).0
}

/// The SIMD vectors of [`LANES`] values: one with AVX-512, two with AVX2.
#[inline(always)]
fn lanes<S: pulp::Simd>(x: &Lanes) -> &[S::f64s] {
    S::as_simd_f64s(x).0
}

#[inline(always)]
fn lanes_mut<S: pulp::Simd>(x: &mut Lanes) -> &mut [S::f64s] {
    S::as_mut_simd_f64s(x).0
}

/// How many SIMD vectors [`LANES`] values make.
#[inline(always)]
fn per_block<S: pulp::Simd>() -> usize {
    size_of::<Lanes>() / size_of::<S::f64s>()
}

/// Σ_a w_a c_a over a contact's four DOFs. Every projection goes through this one sum, in
/// this one order, so that every path (and a restored state) gives the same bits.
#[inline(always)]
fn combine<S: pulp::Simd>(simd: S, w: &[S::f64s; 4], c: [S::f64s; 4]) -> S::f64s {
    let v = simd.mul_add_e_f64s(w[0], c[0], simd.mul_f64s(w[1], c[1]));
    simd.mul_add_e_f64s(w[2], c[2], simd.mul_add_e_f64s(w[3], c[3], v))
}

/// Eight single-precision values widened in one instruction (exactly).
#[cfg(target_arch = "x86_64")]
#[inline(always)]
fn widen(v4: pulp::x86::V4, x: &[f32; LANES]) -> pulp::f64x8 {
    v4.convert_f32x8_to_f64x8(pulp::cast(*x))
}

/// The projections of several contacts from the window columns in place (a static start, a
/// window shift): π = Σ_a φ_a ψ_a over each contact's four DOFs, into m_p / LANES blocks per
/// contact.
///
/// The columns are read in single precision where the CPU has AVX-512 (one instruction
/// widens eight values), in double precision elsewhere: the values are the same (the shapes
/// are rounded to single precision at set-up) and so is the arithmetic, lane by lane, so both
/// give the same bits. Measured (four moving wheels, the library's step with the outputs
/// WheelRail4.fmu reports, best of 15 rounds of 1 s): the projection was 0.8 of 2.6 µs per
/// step, bound by the 64 KB of columns it reads per step; reading half the bytes took the step
/// from 2.63 to 2.31 µs.
struct Project<'a> {
    columns: (&'a [f64], &'a [f32]),
    column_of: &'a [usize],
    contacts: &'a [PointVector],
    out: &'a mut [ProjectionBlock],
}

impl Kernel for Project<'_> {
    type Output = ();
    #[inline(always)]
    fn run<S: pulp::Simd>(self, simd: S) {
        let count = self.out.len() / self.contacts.len().max(1);
        let mp = count * LANES;
        for (contact, out) in self.contacts.iter().zip(self.out.chunks_exact_mut(count.max(1))) {
            let e = &contact.entries;
            let offsets = [e[0].0, e[1].0, e[2].0, e[3].0].map(|d| self.column_of[d] * 2 * mp);
            #[cfg(target_arch = "x86_64")]
            if let Some(&v4) = (&simd as &dyn std::any::Any).downcast_ref::<pulp::x86::V4>() {
                use pulp::Simd as _;
                let w = [v4.splat_f64s(e[0].1), v4.splat_f64s(e[1].1), v4.splat_f64s(e[2].1), v4.splat_f64s(e[3].1)];
                for (k, out) in out.iter_mut().enumerate() {
                    for (part, out) in out.0.iter_mut().enumerate() {
                        let at = part * mp + k * LANES;
                        let c = |a: usize| widen(v4, self.columns.1[offsets[a] + at..][..LANES].try_into().expect("LANES values"));
                        *out = pulp::cast(combine(v4, &w, [c(0), c(1), c(2), c(3)]));
                    }
                }
                continue;
            }
            let w = [simd.splat_f64s(e[0].1), simd.splat_f64s(e[1].1), simd.splat_f64s(e[2].1), simd.splat_f64s(e[3].1)];
            for (k, out) in out.iter_mut().enumerate() {
                for (part, out) in out.0.iter_mut().enumerate() {
                    let at = part * mp + k * LANES;
                    let c = |a: usize, j: usize| vectors::<S>(&self.columns.0[offsets[a] + at..][..LANES])[j];
                    for (j, out) in lanes_mut::<S>(out).iter_mut().enumerate() {
                        *out = combine(simd, &w, [c(0, j), c(1, j), c(2, j), c(3, j)]);
                    }
                }
            }
        }
    }
}

/// Where the moving contacts' new projections come from: their gathered element columns, in
/// double precision ([`Wide`]) or single ([`Narrow`], AVX-512).
trait Elements<S: pulp::Simd> {
    type Block;
    /// π over SIMD vector j of one block of a contact's element columns, `w` the contact's
    /// four shape-function weights (real parts, imaginary parts).
    fn project(simd: S, columns: &Self::Block, j: usize, w: &[S::f64s; 4]) -> [S::f64s; 2];
}

struct Wide;

impl<S: pulp::Simd> Elements<S> for Wide {
    type Block = WideBlock;
    #[inline(always)]
    fn project(simd: S, columns: &WideBlock, j: usize, w: &[S::f64s; 4]) -> [S::f64s; 2] {
        let c = |a: usize, part: usize| lanes::<S>(&columns.0[a][part])[j];
        [combine(simd, w, [c(0, 0), c(1, 0), c(2, 0), c(3, 0)]), combine(simd, w, [c(0, 1), c(1, 1), c(2, 1), c(3, 1)])]
    }
}

#[cfg(target_arch = "x86_64")]
struct Narrow;

#[cfg(target_arch = "x86_64")]
impl Elements<pulp::x86::V4> for Narrow {
    type Block = NarrowBlock;
    #[inline(always)]
    fn project(v4: pulp::x86::V4, columns: &NarrowBlock, _: usize, w: &[pulp::f64x8; 4]) -> [pulp::f64x8; 2] {
        let c = |a: usize, part: usize| widen(v4, &columns.0[a][part]);
        [combine(v4, w, [c(0, 0), c(1, 0), c(2, 0), c(3, 0)]), combine(v4, w, [c(0, 1), c(1, 1), c(2, 1), c(3, 1)])]
    }
}

/// p = Σ_i F_i π_i over SIMD vector j of block k (real parts, imaginary parts): the one sum,
/// in one order, of the correction and of a predict that sums p again (the same bits).
#[inline(always)]
fn modal_load<S: pulp::Simd, const C: usize>(
    simd: S,
    forces: &[S::f64s; C],
    projections: &[&[ProjectionBlock]; C],
    k: usize,
    j: usize,
) -> [S::f64s; 2] {
    let q = |i: usize, part: usize| lanes::<S>(&projections[i][k].0[part])[j];
    let (mut p_re, mut p_im) = (simd.mul_f64s(forces[0], q(0, 0)), simd.mul_f64s(forces[0], q(0, 1)));
    for (i, &force) in forces.iter().enumerate().skip(1) {
        p_re = simd.mul_add_e_f64s(force, q(i, 0), p_re);
        p_im = simd.mul_add_e_f64s(force, q(i, 1), p_im);
    }
    [p_re, p_im]
}

/// Each contact's m_p / LANES projection blocks.
#[inline(always)]
fn per_contact<const C: usize>(projections: &[ProjectionBlock], count: usize) -> [&[ProjectionBlock]; C] {
    std::array::from_fn(|i| &projections[i * count..(i + 1) * count])
}

/// p = Σ_i F_i π_i into the blocks.
#[inline(always)]
fn accumulate_simd<S: pulp::Simd, const C: usize>(simd: S, blocks: &mut [ModeBlock], forces: &[f64], projections: &[ProjectionBlock]) {
    let forces: [S::f64s; C] = std::array::from_fn(|i| simd.splat_f64s(forces[i]));
    let projections = per_contact::<C>(projections, blocks.len());
    for (k, block) in blocks.iter_mut().enumerate() {
        for j in 0..per_block::<S>() {
            let [p_re, p_im] = modal_load(simd, &forces, &projections, k, j);
            lanes_mut::<S>(&mut block.p[0])[j] = p_re;
            lanes_mut::<S>(&mut block.p[1])[j] = p_im;
        }
    }
}

/// The moving contacts' projections π_i from their element columns, `first` where each
/// contact's element starts among `elements`.
#[inline(always)]
fn project_elements<S: pulp::Simd, E: Elements<S>, const C: usize>(
    simd: S,
    points: &[PointVector],
    first: &[usize],
    elements: &[E::Block],
    projections: &mut [ProjectionBlock],
) {
    let count = projections.len() / C;
    for (i, out) in projections.chunks_exact_mut(count).enumerate() {
        let e = &points[i].entries;
        let w = [simd.splat_f64s(e[0].1), simd.splat_f64s(e[1].1), simd.splat_f64s(e[2].1), simd.splat_f64s(e[3].1)];
        for (out, columns) in out.iter_mut().zip(&elements[first[i]..first[i] + count]) {
            for j in 0..per_block::<S>() {
                let [q_re, q_im] = E::project(simd, columns, j, &w);
                lanes_mut::<S>(&mut out.0[0])[j] = q_re;
                lanes_mut::<S>(&mut out.0[1])[j] = q_im;
            }
        }
    }
}

/// The moving contacts: their points, where each one's element starts among the gathered
/// element columns, and those (single precision, double precision: one of them empty).
type Moving<'a> = (&'a [PointVector], &'a [usize], &'a [NarrowBlock], &'a [WideBlock]);

/// The predict pass: p = Σ_i F_i π_i of the previous projections (unless the blocks hold it
/// already), the moving contacts' new projections π_i over those, then in one pass over the
/// modes z = λy + βp and w_free,i = Σ_k Re(π_ik z_k).
///
/// Measured (four moving wheels, the library's step with WheelRail4.fmu's outputs, median of
/// 10 alternating runs of the best of 4 rounds of 1 s): 1.920 µs a step projecting in this
/// separate pass, 1.948 µs projecting inside the pass over the modes (which then holds 16
/// weights and 8 sums in registers).
///
/// When the correction has already formed z (`z_ready`, see `TruncatedModal::z_current`), the
/// pass reads z alone, and the moving contacts are projected inside it: it then holds no λ, β,
/// y or p, and π is written once and read by the correction only. Measured (four moving
/// wheelsets on the complete track, the library's step with the contact outputs, 16 alternating
/// runs of 1 s each, thread CPU time, twice): best 4.72 and 4.49 µs a step forming z in the
/// predict, 4.33 and 4.26 µs forming it ahead; medians 5.23 and 4.80 against 4.81 and 4.48 µs.
/// The passes stream their vectors from the L2 cache: reading the element columns in double
/// precision (twice the bytes, no conversion) made the step slower, 7.21 against 6.40 µs (best
/// of 6 alternating runs of 2 s, a loaded machine).
struct Predict<'a> {
    blocks: &'a mut [ModeBlock],
    projections: &'a mut [ProjectionBlock],
    /// The last step's forces, when p must be summed again.
    previous: Option<&'a [f64]>,
    /// Whether the blocks' z is already this step's free state.
    z_ready: bool,
    moving: Option<Moving<'a>>,
    free: &'a mut [f64],
}

impl Kernel for Predict<'_> {
    type Output = ();
    #[inline(always)]
    fn run<S: pulp::Simd>(self, simd: S) {
        with_contact_count!(self.free.len(), C => self.pass::<S, C>(simd));
    }
}

/// z = λy + βp (complex) over SIMD vector j of a block: the one expression of the predict and
/// of the correction that forms it ahead (the same bits).
#[inline(always)]
fn free_state<S: pulp::Simd>(simd: S, lambda: [S::f64s; 2], beta: [S::f64s; 2], y: [S::f64s; 2], p: [S::f64s; 2]) -> [S::f64s; 2] {
    let ([lr, li], [br, bi], [yr, yi], [pr, pi]) = (lambda, beta, y, p);
    let re = simd.mul_add_e_f64s(lr, yr, simd.mul_f64s(br, pr));
    let re_minus = simd.mul_add_e_f64s(li, yi, simd.mul_f64s(bi, pi));
    let im = simd.mul_add_e_f64s(lr, yi, simd.mul_f64s(li, yr));
    [simd.sub_f64s(re, re_minus), simd.mul_add_e_f64s(br, pi, simd.mul_add_e_f64s(bi, pr, im))]
}

impl Predict<'_> {
    /// The pass for C contacts (a constant, so that the loops over them unroll).
    #[inline(always)]
    fn pass<S: pulp::Simd, const C: usize>(self, simd: S) {
        if self.z_ready && self.previous.is_none() {
            return self.pass_on_z::<S, C>(simd);
        }
        let count = self.blocks.len();
        if let Some(forces) = self.previous {
            accumulate_simd::<S, C>(simd, self.blocks, forces, self.projections);
        }
        if let Some((points, first, narrow, wide)) = self.moving {
            let mut projected = false;
            #[cfg(target_arch = "x86_64")]
            if let (Some(&v4), false) = ((&simd as &dyn std::any::Any).downcast_ref::<pulp::x86::V4>(), narrow.is_empty()) {
                project_elements::<_, Narrow, C>(v4, points, first, narrow, self.projections);
                projected = true;
            }
            if !projected {
                project_elements::<S, Wide, C>(simd, points, first, wide, self.projections);
            }
        }
        let zero = simd.splat_f64s(0.0);
        // Two sums per contact (the real and the imaginary products), so that the loop is not
        // one chain of dependent multiply-adds.
        let (mut sums, mut sums_im) = ([zero; C], [zero; C]);
        let projections = per_contact::<C>(self.projections, count);
        for (k, block) in self.blocks.iter_mut().enumerate() {
            for j in 0..per_block::<S>() {
                let v = |x: &[Lanes; 2]| [lanes::<S>(&x[0])[j], lanes::<S>(&x[1])[j]];
                let [z_re, z_im] = free_state(simd, v(&block.lambda), v(&block.beta), v(&block.y), v(&block.p));
                lanes_mut::<S>(&mut block.z[0])[j] = z_re;
                lanes_mut::<S>(&mut block.z[1])[j] = z_im;
                // Re(π z) = π_re z_re − π_im z_im, for every contact.
                for i in 0..C {
                    let q = &projections[i][k].0;
                    sums[i] = simd.mul_add_e_f64s(lanes::<S>(&q[0])[j], z_re, sums[i]);
                    sums_im[i] = simd.mul_add_e_f64s(lanes::<S>(&q[1])[j], z_im, sums_im[i]);
                }
            }
        }
        for i in 0..C {
            self.free[i] = simd.reduce_sum_f64s(simd.sub_f64s(sums[i], sums_im[i]));
        }
    }

    /// The pass when z is formed already: w_free,i = Σ_k Re(π_ik z_k), the moving contacts'
    /// new projections formed inside it (the same sums in the same order as [`Self::pass`]).
    #[inline(always)]
    fn pass_on_z<S: pulp::Simd, const C: usize>(self, simd: S) {
        match self.moving {
            #[cfg(target_arch = "x86_64")]
            Some((points, first, narrow, _)) if !narrow.is_empty() => {
                if let Some(&v4) = (&simd as &dyn std::any::Any).downcast_ref::<pulp::x86::V4>() {
                    return sum_projecting::<_, Narrow, C>(v4, self.blocks, Some((points, first, narrow)), self.projections, self.free);
                }
                unreachable!("single-precision element columns are gathered on AVX-512 only")
            }
            Some((points, first, _, wide)) => {
                sum_projecting::<S, Wide, C>(simd, self.blocks, Some((points, first, wide)), self.projections, self.free)
            }
            None => sum_projecting::<S, Wide, C>(simd, self.blocks, None, self.projections, self.free),
        }
    }
}

/// The moving contacts' points, where each one's element starts among the gathered element
/// columns, and those.
type Gathered<'a, B> = (&'a [PointVector], &'a [usize], &'a [B]);

/// w_free,i = Σ_k Re(π_ik z_k) over the blocks' z, projecting the moving contacts (their points,
/// where each one's element starts among `elements`, and those) into `projections` on the way.
#[inline(always)]
fn sum_projecting<S: pulp::Simd, E: Elements<S>, const C: usize>(
    simd: S,
    blocks: &[ModeBlock],
    moving: Option<Gathered<'_, E::Block>>,
    projections: &mut [ProjectionBlock],
    free: &mut [f64],
) {
    let count = blocks.len();
    let zero = simd.splat_f64s(0.0);
    let (mut sums, mut sums_im) = ([zero; C], [zero; C]);
    match moving {
        Some((points, first, elements)) => {
            let w: [[S::f64s; 4]; C] = std::array::from_fn(|i| points[i].entries.map(|(_, w)| simd.splat_f64s(w)));
            for (k, block) in blocks.iter().enumerate() {
                for j in 0..per_block::<S>() {
                    let (z_re, z_im) = (lanes::<S>(&block.z[0])[j], lanes::<S>(&block.z[1])[j]);
                    for i in 0..C {
                        let [q_re, q_im] = E::project(simd, &elements[first[i] + k], j, &w[i]);
                        let out = &mut projections[i * count + k].0;
                        lanes_mut::<S>(&mut out[0])[j] = q_re;
                        lanes_mut::<S>(&mut out[1])[j] = q_im;
                        sums[i] = simd.mul_add_e_f64s(q_re, z_re, sums[i]);
                        sums_im[i] = simd.mul_add_e_f64s(q_im, z_im, sums_im[i]);
                    }
                }
            }
        }
        None => {
            let projections = per_contact::<C>(projections, count);
            for (k, block) in blocks.iter().enumerate() {
                for j in 0..per_block::<S>() {
                    let (z_re, z_im) = (lanes::<S>(&block.z[0])[j], lanes::<S>(&block.z[1])[j]);
                    for i in 0..C {
                        let q = &projections[i][k].0;
                        sums[i] = simd.mul_add_e_f64s(lanes::<S>(&q[0])[j], z_re, sums[i]);
                        sums_im[i] = simd.mul_add_e_f64s(lanes::<S>(&q[1])[j], z_im, sums_im[i]);
                    }
                }
            }
        }
    }
    for i in 0..C {
        free[i] = simd.reduce_sum_f64s(simd.sub_f64s(sums[i], sums_im[i]));
    }
}

/// p = Σ_i F_i π_i, y = z + βp, then the next step's free state z = λy + βp (see
/// `TruncatedModal::z_current`; p is not stored: a predict that needs it sums it again).
struct Correct<'a> {
    blocks: &'a mut [ModeBlock],
    forces: &'a [f64],
    projections: &'a [ProjectionBlock],
}

impl Kernel for Correct<'_> {
    type Output = ();
    #[inline(always)]
    fn run<S: pulp::Simd>(self, simd: S) {
        with_contact_count!(self.forces.len(), C => self.pass::<S, C>(simd));
    }
}

impl Correct<'_> {
    /// The pass for C contacts (a constant, so that the loop over them unrolls). Measured (four
    /// moving wheels, the library's step, best of 32 rounds of 1 s, time stamp counter around
    /// the correction): 649 cycles a step with the number known at run time, 558 with it a
    /// constant.
    #[inline(always)]
    fn pass<S: pulp::Simd, const C: usize>(self, simd: S) {
        let forces: [S::f64s; C] = std::array::from_fn(|i| simd.splat_f64s(self.forces[i]));
        let projections = per_contact::<C>(self.projections, self.blocks.len());
        for (k, block) in self.blocks.iter_mut().enumerate() {
            for j in 0..per_block::<S>() {
                let p = modal_load(simd, &forces, &projections, k, j);
                let [p_re, p_im] = p;
                let v = |x: &[Lanes; 2]| [lanes::<S>(&x[0])[j], lanes::<S>(&x[1])[j]];
                let ([br, bi], [zr, zi]) = (v(&block.beta), v(&block.z));
                let y = [
                    simd.mul_add_e_f64s(br, p_re, simd.sub_f64s(zr, simd.mul_f64s(bi, p_im))),
                    simd.mul_add_e_f64s(br, p_im, simd.mul_add_e_f64s(bi, p_re, zi)),
                ];
                lanes_mut::<S>(&mut block.y[0])[j] = y[0];
                lanes_mut::<S>(&mut block.y[1])[j] = y[1];
                let [z_re, z_im] = free_state(simd, v(&block.lambda), [br, bi], y, p);
                lanes_mut::<S>(&mut block.z[0])[j] = z_re;
                lanes_mut::<S>(&mut block.z[1])[j] = z_im;
            }
        }
    }
}

/// The modal parts of a reported DOF's displacement and velocity.
struct RowMotion<'a> {
    row: &'a Row,
    blocks: &'a [ModeBlock],
    mp: usize,
}

impl Kernel for RowMotion<'_> {
    type Output = (f64, f64);
    #[inline(always)]
    fn run<S: pulp::Simd>(self, simd: S) -> (f64, f64) {
        let mp = self.mp;
        let (d, v) = (&self.row.displacement, &self.row.velocity);
        let (dr, di, vr, vi) = (vectors::<S>(&d[..mp]), vectors::<S>(&d[mp..]), vectors::<S>(&v[..mp]), vectors::<S>(&v[mp..]));
        let zero = simd.splat_f64s(0.0);
        let (mut d0, mut d1, mut v0, mut v1) = (zero, zero, zero, zero);
        let g = per_block::<S>();
        for (k, block) in self.blocks.iter().enumerate() {
            for j in 0..g {
                let (yr, yi, at) = (lanes::<S>(&block.y[0])[j], lanes::<S>(&block.y[1])[j], k * g + j);
                d0 = simd.mul_add_e_f64s(dr[at], yr, d0);
                d1 = simd.mul_add_e_f64s(di[at], yi, d1);
                v0 = simd.mul_add_e_f64s(vr[at], yr, v0);
                v1 = simd.mul_add_e_f64s(vi[at], yi, v1);
            }
        }
        (simd.reduce_sum_f64s(simd.sub_f64s(d0, d1)), simd.reduce_sum_f64s(simd.sub_f64s(v0, v1)))
    }
}

/// (Re y, Im y) ← matrix · x, the matrix being the window shift's map, its entries rounded to
/// single precision and read so where the CPU widens eight values in one instruction
/// (AVX-512), in double precision elsewhere (the same values).
///
/// Measured (four moving wheels, the library's step, best of 6 rounds of 1 s, time stamp
/// counter around the shift): 500–570 cycles a step in double precision, 300–370 in single,
/// the 1.8 MB map no longer fitting the core's 2 MB L2 cache beside the rest. What the
/// rounding costs: the four moving wheels' contact forces change by at most 0.025 N in 2 s
/// (4e-7 Q; `wheelrail simulate --wheels 4 --set contact.moving=true --stop-time 2`, before
/// and after), against the 8.8e-4 Q of the truncation itself, and the six cases of `cargo run
/// --release --example truncation` print the same differences to the sparse reference.
struct MatVec<'a> {
    matrix: &'a [f64],
    narrow: &'a [f32],
    x: &'a [f64],
    /// Where the result goes (y of the blocks).
    blocks: &'a mut [ModeBlock],
    size: usize,
    mp: usize,
}

impl Kernel for MatVec<'_> {
    type Output = ();
    #[inline(always)]
    fn run<S: pulp::Simd>(self, simd: S) {
        let (size, mp) = (self.size, self.mp);
        let blocks = self.blocks;
        let mut store = |i: usize, v: f64| {
            let (part, k) = if i < mp { (0, i) } else { (1, i - mp) };
            blocks[k / LANES].y[part][k % LANES] = v;
        };
        #[cfg(target_arch = "x86_64")]
        if let (Some(&v4), false) = ((&simd as &dyn std::any::Any).downcast_ref::<pulp::x86::V4>(), self.narrow.is_empty()) {
            use pulp::{cast, f32x8, f64x8, Simd as _};
            let x = pulp::as_arrays::<8, f64>(self.x).0;
            let wide = |c: [f32; 8]| -> f64x8 { v4.convert_f32x8_to_f64x8(cast::<[f32; 8], f32x8>(c)) };
            for i in 0..size {
                let row = pulp::as_arrays::<8, f32>(&self.narrow[i * size..(i + 1) * size]).0;
                let (mut s0, mut s1) = (v4.splat_f64s(0.0), v4.splat_f64s(0.0));
                for k in 0..row.len() / 2 {
                    s0 = v4.mul_add_e_f64s(wide(row[2 * k]), cast(x[2 * k]), s0);
                    s1 = v4.mul_add_e_f64s(wide(row[2 * k + 1]), cast(x[2 * k + 1]), s1);
                }
                if row.len() % 2 == 1 {
                    s0 = v4.mul_add_e_f64s(wide(row[row.len() - 1]), cast(x[row.len() - 1]), s0);
                }
                store(i, v4.reduce_sum_f64s(v4.add_f64s(s0, s1)));
            }
            return;
        }
        let x = vectors::<S>(self.x);
        for i in 0..size {
            let row = vectors::<S>(&self.matrix[i * size..(i + 1) * size]);
            let (mut s0, mut s1) = (simd.splat_f64s(0.0), simd.splat_f64s(0.0));
            for k in 0..row.len() / 2 {
                s0 = simd.mul_add_e_f64s(row[2 * k], x[2 * k], s0);
                s1 = simd.mul_add_e_f64s(row[2 * k + 1], x[2 * k + 1], s1);
            }
            if row.len() % 2 == 1 {
                s0 = simd.mul_add_e_f64s(row[row.len() - 1], x[row.len() - 1], s0);
            }
            store(i, simd.reduce_sum_f64s(simd.add_f64s(s0, s1)));
        }
    }
}

/// The window shift as a map of (Re y, Im y) (see the module docs).
#[allow(clippy::too_many_arguments)]
fn shift_map(
    track: &Track,
    window: &ContactWindow,
    phi: &Mat<f64>,
    d: &Mat<f64>,
    omega: &[f64],
    mu: &[c64],
    gain: &[c64],
    shapes: &[Vec<c64>],
    padded: usize,
    arch: pulp::Arch,
) -> Result<Shift, ModelError> {
    let (n, m) = (phi.nrows(), phi.ncols());
    let _ = omega;
    let modes = mu.len();
    // P Φ: what was under DOF d + shift is now under d; entering DOFs start at zero.
    let mut shifted = Mat::<f64>::zeros(n, m);
    for dof in 0..n {
        if let Some(source) = window.source(dof) {
            for j in 0..m {
                shifted[(dof, j)] = phi[(source, j)];
            }
        }
    }
    let mut m_shifted = Mat::<f64>::zeros(n, m);
    for e in &track.mass {
        for j in 0..m {
            m_shifted[(e.row, j)] += e.value * shifted[(e.col, j)];
        }
    }
    let t = phi.transpose() * &m_shifted;
    // E: (η; η̇) from r = (Re y, Im y): η = Σ Re(ψ̃ y), η̇ = Σ Re(μψ̃ y).
    let mut e = Mat::<f64>::zeros(2 * m, 2 * padded);
    for k in 0..modes {
        for j in 0..m {
            let s = shapes[k][j];
            let v = s * mu[k];
            e[(j, k)] = s.re;
            e[(j, padded + k)] = -s.im;
            e[(m + j, k)] = v.re;
            e[(m + j, padded + k)] = -v.im;
        }
    }
    // F: y_k = (w/a) ψ̃ᵀ((D + μI)η + η̇), split into real and imaginary rows.
    let shapes_re = Mat::<f64>::from_fn(m, modes, |j, k| shapes[k][j].re);
    let shapes_im = Mat::<f64>::from_fn(m, modes, |j, k| shapes[k][j].im);
    let (d_re, d_im) = (d * &shapes_re, d * &shapes_im);
    let mut f = Mat::<f64>::zeros(2 * padded, 2 * m);
    for k in 0..modes {
        for j in 0..m {
            let dpsi = c64::new(d_re[(j, k)], d_im[(j, k)]);
            let on_eta = (dpsi + shapes[k][j] * mu[k]) * gain[k];
            let on_rate = shapes[k][j] * gain[k];
            f[(k, j)] = on_eta.re;
            f[(padded + k, j)] = on_eta.im;
            f[(k, m + j)] = on_rate.re;
            f[(padded + k, m + j)] = on_rate.im;
        }
    }
    // blkdiag(T, T) · E.
    let mut te = Mat::<f64>::zeros(2 * m, 2 * padded);
    let top = &t * e.as_ref().subrows(0, m);
    let bottom = &t * e.as_ref().subrows(m, m);
    for i in 0..m {
        for j in 0..2 * padded {
            te[(i, j)] = top[(i, j)];
            te[(m + i, j)] = bottom[(i, j)];
        }
    }
    let map = &f * &te;
    let size = 2 * padded;
    let matrix: Vec<f64> = (0..size * size).map(|ij| map[(ij / size, ij % size)]).collect();
    if matrix.iter().any(|v| !v.is_finite()) {
        return Err(ModelError::Factorisation { time_step: 0.0 });
    }
    // The map in single precision (see [`MatVec`]), kept in the one form the CPU reads.
    let narrow: Buffer<f32> = Buffer::from_iter(0, matrix.iter().map(|&v| v as f32));
    let projection = vec![ProjectionBlock::default(); padded / LANES];
    if narrow_arch(arch) {
        return Ok(Shift { matrix: Buffer::new(0), narrow, scratch: zeros(size), projection });
    }
    let matrix = Buffer::from_iter(0, narrow.iter().map(|&v| f64::from(v)));
    Ok(Shift { matrix, narrow: Buffer::new(0), scratch: zeros(size), projection })
}

impl TrackIntegrator for TruncatedModal {
    fn prepare(&mut self, h: f64) -> Result<(), ModelError> {
        let mut steps = std::mem::take(&mut self.steps);
        let builds = steps.builds;
        let index = steps.get_or_build(h, || Ok(self.build_step(h)));
        self.steps = steps;
        let index = index?;
        // A new entry can take the index of the one it evicted (a full cache drops its
        // oldest), so a build invalidates what was formed from the step, as a change does.
        let changed = index != self.current || self.steps.builds != builds;
        self.current = index;
        if changed {
            self.flexibility_valid = false;
            self.block_step = usize::MAX;
            self.z_current = false;
            self.load_coefficients();
        }
        Ok(())
    }

    fn predict(&mut self, previous: &[f64], free: &mut [f64], flexibility: &mut [f64]) {
        let count = self.contacts.len();
        // (Stationary contacts: their projections never change, and are never stale.)
        let fresh = self.stale;
        if fresh {
            self.find_elements();
        }
        let ahead = self.z_current && previous[..count] == self.forces[..count];
        let arch = self.arch;
        let Self { modal, projections, narrow_elements, wide_elements, contacts, contact_elements, .. } = self;
        arch.dispatch(Simd(Predict {
            blocks: modal,
            projections,
            previous: (!ahead).then_some(&previous[..count]),
            z_ready: ahead,
            moving: fresh.then_some((&contacts[..], &contact_elements[..], &narrow_elements[..], &wide_elements[..])),
            free: &mut free[..count],
        }));
        self.stale = false;
        if !self.flexibility_valid || self.moving {
            self.step_flexibility();
            self.flexibility_valid = !self.moving;
        }
        flexibility[..count * count].copy_from_slice(&self.flexibility);
        self.free[..count].copy_from_slice(&free[..count]);
    }

    fn correct(&mut self, forces: &[f64]) {
        let count = self.contacts.len();
        let arch = self.arch;
        let Self { modal, projections, .. } = self;
        arch.dispatch(Simd(Correct { blocks: modal, forces, projections }));
        self.forces.copy_from_slice(forces);
        self.z_current = true;
        for i in 0..count {
            let coupled: f64 = (0..count).map(|j| self.flexibility[i * count + j] * forces[j]).sum();
            self.rail[i] = self.free[i] + coupled;
        }
    }

    /// Static equilibrium: y_k = −(w_k/a_k) p_k/μ_k, and the residual field of the loads.
    fn set_static(&mut self, loads: &[f64]) {
        if self.stale {
            self.refresh_projections();
        }
        accumulate(&mut self.modal, loads, &self.projections);
        for k in 0..self.padded {
            let block = &self.modal[k / LANES];
            let p = c64::new(block.p[0][k % LANES], block.p[1][k % LANES]);
            let y = if k < self.modes { c64::new(0.0, 0.0) + self.static_gain[k] * p } else { c64::new(0.0, 0.0) };
            self.set_y(k, y);
        }
        self.forces.copy_from_slice(loads);
        self.z_current = false;
        let f0 = self.window_form(&self.static_window);
        let count = loads.len();
        for i in 0..count {
            self.rail[i] = (0..count).map(|j| f0[i * count + j] * loads[j]).sum();
        }
    }

    fn static_flexibility(&self) -> Vec<f64> {
        self.static_flexibility.clone()
    }

    fn rail_displacement(&self, contact: usize) -> f64 {
        self.rail[contact]
    }

    fn observed_motion(&self, i: usize) -> (f64, f64) {
        self.row_motion(&self.rows[i])
    }

    fn dof_motion(&self, dof: usize) -> Option<(f64, f64)> {
        let r = *self.row_of.get(dof)?;
        (r != usize::MAX).then(|| self.row_motion(&self.rows[r]))
    }

    fn set_contacts(&mut self, contacts: &[PointVector]) -> bool {
        if !self.moving {
            return false;
        }
        debug_assert!(contacts.iter().all(|c| c.entries.iter().all(|&(d, _)| self.column_of[d] != usize::MAX)));
        // The forces of the last step act where the contacts are now: their projections stay
        // until the next predict.
        if self.stale {
            self.refresh_projections();
        }
        self.contacts.copy_from_slice(contacts);
        self.stale = true;
        true
    }

    fn shift_one_bay(&mut self, forces: &[f64], at: &[PointVector], back: &[PointVector]) {
        let Some(mut shift) = self.shift.take() else { return };
        let mp = self.padded;
        let mut projection = std::mem::take(&mut shift.projection);
        // The quasi-static state of the forces at `points`, added with sign `sign`.
        let add_static = |this: &mut Self, points: &[PointVector], sign: f64, projection: &mut [ProjectionBlock]| {
            for (force, point) in forces.iter().zip(points) {
                this.project_into(std::slice::from_ref(point), projection);
                for k in 0..this.modes {
                    let q = &projection[k / LANES].0;
                    let y = this.static_gain[k] * c64::new(q[0][k % LANES], q[1][k % LANES]) * (sign * force);
                    this.set_y(k, this.y(k) + y);
                }
            }
        };
        add_static(self, at, -1.0, &mut projection);
        let size = 2 * mp;
        for (k, block) in self.modal.iter().enumerate() {
            shift.scratch[k * LANES..(k + 1) * LANES].copy_from_slice(&block.y[0]);
            shift.scratch[mp + k * LANES..mp + (k + 1) * LANES].copy_from_slice(&block.y[1]);
        }
        let (matrix, narrow, x) = (&shift.matrix, &shift.narrow, &shift.scratch);
        self.arch.dispatch(Simd(MatVec { matrix, narrow, x, blocks: &mut self.modal, size, mp }));
        add_static(self, back, 1.0, &mut projection);
        shift.projection = projection;
        self.contacts.copy_from_slice(back);
        self.stale = true;
        self.z_current = false;
        self.shift = Some(shift);
    }

    fn state(&self) -> TrackState {
        let state = TruncatedState {
            re: (0..self.modes).map(|k| self.y(k).re).collect(),
            im: (0..self.modes).map(|k| self.y(k).im).collect(),
            forces: self.forces.clone(),
            rail: self.rail.clone(),
        };
        TrackState::encode(Integrator::Truncated, &state)
    }

    fn set_state(&mut self, state: &TrackState) -> Result<(), ModelError> {
        let state: TruncatedState = state.decode(Integrator::Truncated)?;
        if state.re.len() != self.modes
            || state.im.len() != self.modes
            || state.forces.len() != self.forces.len()
            || state.rail.len() != self.rail.len()
        {
            return Err(ModelError::State {
                reason: format!("truncated modal state has the wrong size (expected {} modes, {} contacts)", self.modes, self.forces.len()),
            });
        }
        for (k, (&re, &im)) in state.re.iter().zip(&state.im).enumerate() {
            self.set_y(k, c64::new(re, im));
        }
        self.forces.copy_from_slice(&state.forces);
        self.rail.copy_from_slice(&state.rail);
        self.z_current = false;
        Ok(())
    }

    fn factorisations(&self) -> usize {
        self.steps.builds
    }

    fn kind(&self) -> (Integrator, usize) {
        (Integrator::Truncated, self.modes)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The projection of one contact (real parts, then imaginary ones) by each instruction
    /// set the CPU has, from the window columns in place and from the gathered element.
    fn projections(columns: &[f64], narrow: &[f32], contact: &PointVector) -> Vec<(String, Vec<f64>)> {
        let column_of: Vec<usize> = (0..columns.len()).collect();
        let mp = columns.len() / 12;
        let flat =
            |blocks: &[ProjectionBlock]| -> Vec<f64> { (0..2).flat_map(|part| blocks.iter().flat_map(move |b| b.0[part])).collect() };
        let element = contact.entries.map(|(d, _)| d);
        let (narrow_element, wide_element): (Vec<NarrowBlock>, Vec<WideBlock>) =
            (gather_element(narrow, mp, element).map(NarrowBlock).collect(), gather_element(columns, mp, element).map(WideBlock).collect());
        let mut out = Vec::new();
        let mut run = |name: &str, arch: pulp::Arch| {
            let contacts = std::slice::from_ref(contact);
            let mut projection = vec![ProjectionBlock::default(); mp / LANES];
            arch.dispatch(Simd(Project { columns: (columns, narrow), column_of: &column_of, contacts, out: &mut projection }));
            out.push((format!("{name}, in place"), flat(&projection)));
            let narrow = if narrow_arch(arch) { &narrow_element[..] } else { &[] };
            let mut blocks = vec![ModeBlock::default(); mp / LANES];
            let mut free = [0.0];
            let moving = Some((contacts, &[0][..], narrow, &wide_element[..]));
            arch.dispatch(Simd(Predict {
                blocks: &mut blocks,
                projections: &mut projection,
                previous: None,
                z_ready: false,
                moving,
                free: &mut free,
            }));
            out.push((format!("{name}, gathered"), flat(&projection)));
            let mut fused = vec![ProjectionBlock::default(); mp / LANES];
            arch.dispatch(Simd(Predict {
                blocks: &mut blocks,
                projections: &mut fused,
                previous: None,
                z_ready: true,
                moving,
                free: &mut free,
            }));
            out.push((format!("{name}, gathered in the pass on z"), flat(&fused)));
        };
        #[cfg(target_arch = "x86_64")]
        {
            if let Some(v3) = pulp::x86::V3::try_new() {
                run("AVX2", pulp::Arch::V3(v3));
            }
            if let Some(v4) = pulp::x86::V4::try_new() {
                run("AVX-512", pulp::Arch::V4(v4));
            }
        }
        run("best", pulp::Arch::new());
        out
    }

    #[test]
    fn single_and_double_precision_columns_project_to_the_same_bits() {
        // Six window DOFs of 2 m_p = 48 values, rounded to single precision as at set-up.
        let columns: Vec<f64> = (0..6 * 48).map(|i| f64::from(((i as f64 * 0.739).sin() * 1e-3) as f32)).collect();
        assert_eq!(columns.len() / 12, 24);
        let narrow: Vec<f32> = columns.iter().map(|&v| v as f32).collect();
        let contact = PointVector { entries: [(1, 0.31), (2, 0.047), (3, 0.69), (4, -0.021)] };
        let all = projections(&columns, &narrow, &contact);
        // Against the plain sum, in the kernels' order (fused multiply-adds).
        let [(a, wa), (b, wb), (c, wc), (d, wd)] = contact.entries;
        let expected: Vec<f64> = (0..48)
            .map(|k| {
                wc.mul_add(columns[c * 48 + k], wd.mul_add(columns[d * 48 + k], wa.mul_add(columns[a * 48 + k], wb * columns[b * 48 + k])))
            })
            .collect();
        for (name, projection) in &all {
            assert_eq!(projection, &expected, "{name}");
        }
        assert!(all.len() >= 4 && expected.iter().any(|&v| v != 0.0));
    }
}
