//! Two rails from two half tracks: the symmetric and the antisymmetric half of the complete
//! track ([`crate::params::complete`]), each advanced by any integrator of its own, seen as
//! one integrator with 2N contacts (wheelset i's left wheel is contact 2i, its right wheel
//! 2i + 1).
//!
//! With u_L = u_s + u_a, u_R = u_s − u_a and the halves loaded by F_s = (F_L + F_R)/2,
//! F_a = (F_L − F_R)/2, a half's step w = w_free + G F gives the rails'
//! w_L = w_free,s + w_free,a + ½(G_s + G_a) F_L + ½(G_s − G_a) F_R (and mirrored), the 2N × 2N
//! flexibility the contact solve takes. Both halves have the same mesh, so the same contacts,
//! windows, observations and shifts serve both.
//!
//! A DOF d of the half track's numbering is the left rail's d here and the right rail's
//! d + [`TwoRails::dofs`] ([`TrackIntegrator::dof_motion`]).

use serde::{Deserialize, Serialize};

use crate::error::ModelError;
use crate::integrators::{Integrator, TrackIntegrator, TrackState};
use crate::params::MAX_WHEELS;
use crate::track::PointVector;

/// What an observation of the two rails reads: `symmetric` × the symmetric half's observation
/// `index` plus `antisymmetric` × the antisymmetric half's (1, 1 the left rail; 1, −1 the
/// right; 2, 0 both rails together).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Combination {
    pub index: usize,
    pub symmetric: f64,
    pub antisymmetric: f64,
}

/// The two halves as one integrator of the two rails.
#[derive(Debug)]
pub struct TwoRails {
    symmetric: Box<dyn TrackIntegrator>,
    antisymmetric: Box<dyn TrackIntegrator>,
    /// Number of wheelsets N (contacts per half).
    wheelsets: usize,
    /// DOFs of one half track.
    dofs: usize,
    observations: Vec<Combination>,
}

/// The saved state: both halves'.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
struct TwoRailsState {
    symmetric: TrackState,
    antisymmetric: TrackState,
}

impl TwoRails {
    /// The two rails from their halves (each with N contacts, at the same places, and the same
    /// observations), `dofs` DOFs each, observed as `observations` say.
    pub fn new(
        symmetric: Box<dyn TrackIntegrator>,
        antisymmetric: Box<dyn TrackIntegrator>,
        wheelsets: usize,
        dofs: usize,
        observations: Vec<Combination>,
    ) -> Self {
        Self { symmetric, antisymmetric, wheelsets, dofs, observations }
    }

    /// DOFs of one half track (the right rail's DOFs follow the left's).
    pub fn dofs(&self) -> usize {
        self.dofs
    }

    /// The halves' loads for the rails' forces `forces` (2N) [N].
    fn split(&self, forces: &[f64]) -> ([f64; MAX_WHEELS], [f64; MAX_WHEELS]) {
        let mut s = [0.0; MAX_WHEELS];
        let mut a = [0.0; MAX_WHEELS];
        for i in 0..self.wheelsets {
            let (left, right) = (forces[2 * i], forces[2 * i + 1]);
            s[i] = 0.5 * (left + right);
            a[i] = 0.5 * (left - right);
        }
        (s, a)
    }

    /// The rails' 2N × 2N matrix (row-major, into `out`) of the halves' N × N ones.
    fn combine(n: usize, symmetric: &[f64], antisymmetric: &[f64], out: &mut [f64]) {
        let m = 2 * n;
        for i in 0..n {
            for j in 0..n {
                let (s, a) = (symmetric[i * n + j], antisymmetric[i * n + j]);
                let same = 0.5 * (s + a);
                let other = 0.5 * (s - a);
                out[2 * i * m + 2 * j] = same;
                out[(2 * i + 1) * m + 2 * j + 1] = same;
                out[2 * i * m + 2 * j + 1] = other;
                out[(2 * i + 1) * m + 2 * j] = other;
            }
        }
    }

    /// Every other contact: the wheelsets' positions.
    fn halves(contacts: &[PointVector]) -> [PointVector; MAX_WHEELS] {
        let unit = PointVector { entries: [(0, 0.0); 4] };
        std::array::from_fn(|i| contacts.get(2 * i).copied().unwrap_or(unit))
    }
}

impl TrackIntegrator for TwoRails {
    fn prepare(&mut self, h: f64) -> Result<(), ModelError> {
        self.symmetric.prepare(h)?;
        self.antisymmetric.prepare(h)
    }

    fn predict(&mut self, previous: &[f64], free: &mut [f64], flexibility: &mut [f64]) {
        let n = self.wheelsets;
        let (s, a) = self.split(previous);
        let mut free_s = [0.0; MAX_WHEELS];
        let mut free_a = [0.0; MAX_WHEELS];
        let mut g_s = [0.0; MAX_WHEELS * MAX_WHEELS];
        let mut g_a = [0.0; MAX_WHEELS * MAX_WHEELS];
        self.symmetric.predict(&s[..n], &mut free_s[..n], &mut g_s[..n * n]);
        self.antisymmetric.predict(&a[..n], &mut free_a[..n], &mut g_a[..n * n]);
        for i in 0..n {
            free[2 * i] = free_s[i] + free_a[i];
            free[2 * i + 1] = free_s[i] - free_a[i];
        }
        Self::combine(n, &g_s[..n * n], &g_a[..n * n], flexibility);
    }

    fn correct(&mut self, forces: &[f64]) {
        let n = self.wheelsets;
        let (s, a) = self.split(forces);
        self.symmetric.correct(&s[..n]);
        self.antisymmetric.correct(&a[..n]);
    }

    fn set_static(&mut self, loads: &[f64]) {
        let n = self.wheelsets;
        let (s, a) = self.split(loads);
        self.symmetric.set_static(&s[..n]);
        self.antisymmetric.set_static(&a[..n]);
    }

    fn static_flexibility(&self) -> Vec<f64> {
        let n = self.wheelsets;
        let mut out = vec![0.0; 4 * n * n];
        Self::combine(n, &self.symmetric.static_flexibility(), &self.antisymmetric.static_flexibility(), &mut out);
        out
    }

    fn rail_displacement(&self, contact: usize) -> f64 {
        let (s, a) = (self.symmetric.rail_displacement(contact / 2), self.antisymmetric.rail_displacement(contact / 2));
        if contact.is_multiple_of(2) {
            s + a
        } else {
            s - a
        }
    }

    fn observed_motion(&self, i: usize) -> (f64, f64) {
        let c = self.observations[i];
        let (us, vs) = self.symmetric.observed_motion(c.index);
        if c.antisymmetric == 0.0 {
            return (c.symmetric * us, c.symmetric * vs);
        }
        let (ua, va) = self.antisymmetric.observed_motion(c.index);
        (c.symmetric * us + c.antisymmetric * ua, c.symmetric * vs + c.antisymmetric * va)
    }

    fn dof_motion(&self, dof: usize) -> Option<(f64, f64)> {
        let (d, sign) = if dof < self.dofs { (dof, 1.0) } else { (dof - self.dofs, -1.0) };
        let (us, vs) = self.symmetric.dof_motion(d)?;
        let (ua, va) = self.antisymmetric.dof_motion(d)?;
        Some((us + sign * ua, vs + sign * va))
    }

    fn set_contacts(&mut self, contacts: &[PointVector]) -> bool {
        let n = self.wheelsets;
        let half = Self::halves(contacts);
        let moved = self.symmetric.set_contacts(&half[..n]);
        self.antisymmetric.set_contacts(&half[..n]) && moved
    }

    fn shift_one_bay(&mut self, forces: &[f64], at: &[PointVector], back: &[PointVector]) {
        let n = self.wheelsets;
        let (s, a) = self.split(forces);
        let (at, back) = (Self::halves(at), Self::halves(back));
        self.symmetric.shift_one_bay(&s[..n], &at[..n], &back[..n]);
        self.antisymmetric.shift_one_bay(&a[..n], &at[..n], &back[..n]);
    }

    fn state(&self) -> TrackState {
        let (kind, _) = self.symmetric.kind();
        TrackState::encode(kind, &TwoRailsState { symmetric: self.symmetric.state(), antisymmetric: self.antisymmetric.state() })
    }

    fn set_state(&mut self, state: &TrackState) -> Result<(), ModelError> {
        let (kind, _) = self.symmetric.kind();
        let state: TwoRailsState = state.decode(kind)?;
        let before = self.symmetric.state();
        self.symmetric.set_state(&state.symmetric)?;
        if let Err(e) = self.antisymmetric.set_state(&state.antisymmetric) {
            self.symmetric.set_state(&before).expect("its own state fits");
            return Err(e);
        }
        Ok(())
    }

    fn factorisations(&self) -> usize {
        self.symmetric.factorisations() + self.antisymmetric.factorisations()
    }

    fn kind(&self) -> (Integrator, usize) {
        let ((kind, s), (_, a)) = (self.symmetric.kind(), self.antisymmetric.kind());
        (kind, s + a)
    }
}
