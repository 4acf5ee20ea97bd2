//! The discretely supported track: rail beam elements, and at every rail seat a chain of
//! layers (SPEC §8.1) — rail pad, block (or a slab beam under the rail), ballast layer, and an
//! optional ballast mass on the subgrade with shear coupling to its neighbours — assembled
//! into sparse symmetric matrices by one assembly from the parameters.
//!
//! Layout: the rail is N·a long (N = `track.supportCount`, a = `track.supportSpacing`); support j
//! sits at x = (j + ½)·a, so half a bay of free rail overhangs each end support. Every bay has
//! `track.elementsPerBay` (even) equal elements, so a support falls on a node. The contact is in
//! the central bay, between supports N/2 − 1 and N/2 (for even N that bay is centred on the
//! track's middle).
//!
//! DOF numbering: rail node i has deflection 2i [m] and rotation 2i + 1 [rad]; then the seats
//! under the pads: block j is 2·(nodes) + j [m] (discrete supports), or slab node s has
//! deflection 2·(nodes) + 2s and rotation 2·(nodes) + 2s + 1 (slab track; one slab node per rail
//! node, two at a joint); then, with a ballast mass, ballast mass j. All displacements
//! positive downward. With the paper's layers this is the numbering (and the assembly order)
//! the model always had, so its results stay bit for bit.

pub mod banded;
pub mod element;

use nalgebra::Vector4;

pub use crate::params::complete::RailTies;
use crate::params::{BeamTheory, Parameters, TrackSupport};
use element::ElementMatrices;

/// Extra pad and ballast damping at the very end of an absorbing layer, as a multiple of their
/// own (quadratic ramp over the layer).
pub const ABSORBING_STRENGTH: f64 = 5.0;
/// Rail-to-ground dashpots of an absorbing layer: at the very end, this many times the rail
/// node's mass times [`RAIL_DAMPER_FREQUENCY`] (quadratic ramp over the layer) [1].
pub const RAIL_DAMPER_STRENGTH: f64 = 2.0;
/// Reference angular frequency of the rail dashpots, 2π·300 Hz: the impact's bending waves
/// that come back from free ends are mostly above the rail-on-pad resonance [rad/s].
pub const RAIL_DAMPER_FREQUENCY: f64 = 2.0 * std::f64::consts::PI * 300.0;

/// One nonzero of a sparse symmetric matrix (both triangles stored).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Entry {
    pub row: usize,
    pub col: usize,
    pub value: f64,
}

/// A load or observation vector with four nonzeros: the shape functions of the element
/// holding a point (fixed size, so that a moving contact allocates nothing per step).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PointVector {
    /// (DOF, weight) pairs: w₁, θ₁, w₂, θ₂ of the element.
    pub entries: [(usize, f64); 4],
}

impl PointVector {
    /// φᵀx.
    pub fn dot(&self, x: &[f64]) -> f64 {
        self.entries.iter().map(|&(i, w)| w * x[i]).sum()
    }

    /// x ← x + f·φ.
    pub fn add_to(&self, x: &mut [f64], f: f64) {
        for &(i, w) in &self.entries {
            x[i] += w * f;
        }
    }
}

/// Assembled track: geometry, stiffness K, damping C and mass M.
#[derive(Debug, Clone)]
pub struct Track {
    /// Support spacing a [m].
    pub support_spacing: f64,
    /// Number of supports in all: `track.supportCount` plus 2·`track.absorbingBays`.
    pub support_count: usize,
    /// Absorbing supports added at each end (`track.absorbingBays`).
    pub absorbing_bays: usize,
    /// Elements per bay.
    pub elements_per_bay: usize,
    /// Element length a / elements_per_bay [m].
    pub element_length: f64,
    /// Shear parameter Φ = 12EI/(κGAL²) of the rail elements (0 for Euler–Bernoulli) [1].
    pub shear_parameter: f64,
    /// Stiffness K [N/m and consistent units].
    pub stiffness: Vec<Entry>,
    /// Viscous damping C [N·s/m and consistent units].
    pub damping: Vec<Entry>,
    /// Consistent mass M [kg and consistent units].
    pub mass: Vec<Entry>,
    /// What the pads sit on.
    pub support: TrackSupport,
    /// Slab track: each rail node's slab nodes (left end, right end; equal but at a joint).
    slab_nodes: Vec<(usize, usize)>,
    /// Number of slab nodes (0 on discrete supports).
    slab_node_count: usize,
    /// Whether every rail seat has a ballast mass.
    ballast_masses: bool,
    /// Stiffness of the lowest layer, from the lowest body of each rail seat to the ground
    /// (the subgrade's with a ballast mass, else the ballast layer's) [N/m].
    pub ground_stiffness: f64,
    /// Viscous damping of the lowest layer, without the absorbing supports' extra [N·s/m].
    pub ground_damping: f64,
}

/// A run of DOFs that repeats bay by bay: a window shift by one bay moves DOF d + `stride` to
/// d within `start..end`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct DofGroup {
    pub start: usize,
    pub end: usize,
    pub stride: usize,
}

impl Track {
    /// Assembles the track of a (validated) parameter set.
    pub fn new(p: &Parameters) -> Self {
        Self::with_ties(p, RailTies::default())
    }

    /// The track of `p` with what ties it to the other rail's mirror image `ties` (the
    /// antisymmetric half of the complete track, [`crate::params::complete`]); none:
    /// [`Self::new`] bit for bit.
    pub fn with_ties(p: &Parameters, ties: RailTies) -> Self {
        let absorbing_bays = p.track.absorbing_bays as usize;
        let support_count = p.track.support_count as usize + 2 * absorbing_bays;
        let elements_per_bay = p.track.elements_per_bay as usize;
        let element_length = p.track.support_spacing / elements_per_bay as f64;
        let bending = p.rail.youngs_modulus * p.rail.second_moment_of_area;
        let (element, shear_parameter) = match p.rail.beam {
            BeamTheory::Euler => (element::euler_bernoulli(element_length, bending, p.rail.mass_per_length), 0.0),
            BeamTheory::Timoshenko => {
                let shear_modulus = p.rail.youngs_modulus / (2.0 * (1.0 + p.rail.poisson_ratio));
                let area = p.rail.mass_per_length / p.rail.density;
                let shear = p.rail.shear_factor * shear_modulus * area;
                let rotary = p.rail.density * p.rail.second_moment_of_area;
                let phi = 12.0 * bending / (shear * element_length * element_length);
                (element::timoshenko(element_length, bending, shear, p.rail.mass_per_length, rotary), phi)
            }
        };
        let ballast_masses = p.ballast.mass > 0.0;
        let (ground_stiffness, ground_damping) =
            if ballast_masses { (p.subgrade.stiffness, p.subgrade.damping) } else { (p.ballast.stiffness, p.ballast.damping) };
        let mut track = Self {
            support_spacing: p.track.support_spacing,
            support_count,
            absorbing_bays,
            elements_per_bay,
            element_length,
            shear_parameter,
            stiffness: Vec::new(),
            damping: Vec::new(),
            mass: Vec::new(),
            support: p.track.support,
            slab_nodes: Vec::new(),
            slab_node_count: 0,
            ballast_masses,
            ground_stiffness,
            ground_damping,
        };
        track.assemble_rail(&element);
        // Absorbing layers: dashpots from the rail to the ground, ramping up towards each end.
        for i in 0..track.node_count() {
            if let Some(value) = track.end_dashpot(i, p.rail.mass_per_length) {
                track.damping.push(Entry { row: 2 * i, col: 2 * i, value });
            }
        }
        if track.support == TrackSupport::Slab {
            track.assemble_slab(p, ties.slab_tension);
        }
        for j in 0..support_count {
            let rail = 2 * track.support_node(j);
            let seat = track.block_dof(j);
            let sponge = track.absorbing_factor(j);
            spring(&mut track.stiffness, rail, seat, p.pad.stiffness);
            spring(&mut track.damping, rail, seat, p.pad.damping * sponge);
            if ballast_masses {
                let ballast = track.ballast_dof(j);
                spring(&mut track.stiffness, seat, ballast, p.ballast.stiffness);
                spring(&mut track.damping, seat, ballast, p.ballast.damping * sponge);
                track.stiffness.push(Entry { row: ballast, col: ballast, value: p.subgrade.stiffness });
                track.damping.push(Entry { row: ballast, col: ballast, value: p.subgrade.damping * sponge });
                track.mass.push(Entry { row: ballast, col: ballast, value: p.ballast.mass });
            } else {
                track.stiffness.push(Entry { row: seat, col: seat, value: p.ballast.stiffness });
                track.damping.push(Entry { row: seat, col: seat, value: p.ballast.damping * sponge });
            }
            if track.support == TrackSupport::Discrete {
                track.mass.push(Entry { row: seat, col: seat, value: p.block.mass });
            }
            if ties.seat_grounding > 0.0 {
                track.stiffness.push(Entry { row: seat, col: seat, value: ties.seat_grounding });
            }
        }
        if ballast_masses {
            // Shear coupling of neighbouring ballast masses (Zhai), damped as their seats are.
            for j in 0..support_count - 1 {
                let (a, b) = (track.ballast_dof(j), track.ballast_dof(j + 1));
                let sponge = 0.5 * (track.absorbing_factor(j) + track.absorbing_factor(j + 1));
                if p.ballast.shear_stiffness > 0.0 {
                    spring(&mut track.stiffness, a, b, p.ballast.shear_stiffness);
                }
                if p.ballast.shear_damping > 0.0 {
                    spring(&mut track.damping, a, b, p.ballast.shear_damping * sponge);
                }
            }
        }
        track
    }

    /// Rail-to-ground (or slab-to-ground) dashpot of the absorbing layer at node i, for a beam
    /// of `mass_per_length` [kg/m]; None outside the layer [N·s/m].
    fn end_dashpot(&self, i: usize, mass_per_length: f64) -> Option<f64> {
        let layer = self.absorbing_bays * self.elements_per_bay;
        let nodes = self.node_count();
        let from_end = i.min(nodes - 1 - i);
        (from_end < layer).then(|| {
            let depth = (layer - from_end) as f64 / layer as f64;
            RAIL_DAMPER_STRENGTH * depth * depth * mass_per_length * self.element_length * RAIL_DAMPER_FREQUENCY
        })
    }

    /// The slab beam under the rail: Euler–Bernoulli elements on the rail's mesh, cut at the
    /// joints into slabs of `slab.length` (free ends: a joint node is two slab nodes), with the
    /// rail's absorbing dashpots at its ends.
    /// `tension` [N] adds a string of that tension on the slab's deflection (the slab's torsion
    /// in the antisymmetric half; 0: none).
    fn assemble_slab(&mut self, p: &Parameters, tension: f64) {
        let nodes = self.node_count();
        let joints = self.slab_joints(p.slab.length);
        let mut next = 0;
        for i in 0..nodes {
            if joints.contains(&i) {
                self.slab_nodes.push((next, next + 1));
                next += 2;
            } else {
                self.slab_nodes.push((next, next));
                next += 1;
            }
        }
        self.slab_node_count = next;
        let element = element::euler_bernoulli(self.element_length, p.slab.bending_stiffness, p.slab.mass_per_length);
        for e in 0..self.element_count() {
            let (a, b) = (self.slab_dof(self.slab_nodes[e].1), self.slab_dof(self.slab_nodes[e + 1].0));
            let dofs = [a, a + 1, b, b + 1];
            for (r, &row) in dofs.iter().enumerate() {
                for (c, &col) in dofs.iter().enumerate() {
                    self.stiffness.push(Entry { row, col, value: element.stiffness[(r, c)] });
                    self.mass.push(Entry { row, col, value: element.mass[(r, c)] });
                }
            }
            if tension > 0.0 {
                let k = tension / self.element_length;
                spring(&mut self.stiffness, a, b, k);
            }
        }
        for i in 0..nodes {
            if let Some(value) = self.end_dashpot(i, p.slab.mass_per_length) {
                let (left, right) = self.slab_nodes[i];
                for s in if left == right { vec![left] } else { vec![left, right] } {
                    let d = self.slab_dof(s);
                    self.damping.push(Entry { row: d, col: d, value });
                }
            }
        }
    }

    /// Rail nodes at the slab joints: bay boundaries (mid-way between two supports) every
    /// `length` [m], laid symmetrically about the track's middle with a slab centred there
    /// (so the default contact, mid-span of the central bay, is mid-slab), none within two
    /// bays of an end. None for 0.
    fn slab_joints(&self, length: f64) -> Vec<usize> {
        if length <= 0.0 {
            return Vec::new();
        }
        let per_slab = (length / self.support_spacing).round() as usize;
        let bays = self.support_count;
        // Bay boundary m (between supports m − 1 and m) is rail node m·elements_per_bay; the
        // joints m ≡ (S + n)/2 (mod n) are symmetric under m ↔ S − m when S + n is even, and
        // otherwise as near it as the parity allows (half a bay off).
        let first = ((bays + per_slab) / 2) % per_slab;
        // No joint within two bays of a track end: a slab piece of one bay would stand on one
        // bearing, free to rock (K singular); the end pieces are longer instead.
        (2..bays - 1).filter(|m| m % per_slab == first).map(|m| m * self.elements_per_bay).collect()
    }

    fn assemble_rail(&mut self, element: &ElementMatrices) {
        for e in 0..self.element_count() {
            let dofs = [2 * e, 2 * e + 1, 2 * e + 2, 2 * e + 3];
            for (a, &row) in dofs.iter().enumerate() {
                for (b, &col) in dofs.iter().enumerate() {
                    self.stiffness.push(Entry { row, col, value: element.stiffness[(a, b)] });
                    self.mass.push(Entry { row, col, value: element.mass[(a, b)] });
                }
            }
        }
    }

    /// Damping multiplier of support j's pad and ballast: the absorbing supports added at each
    /// end damp more and more towards the end (a quadratic ramp up to 1 + [`ABSORBING_STRENGTH`]),
    /// and with the rail dashpots they absorb the waves that would come back from the free
    /// ends and change the contact force (an infinite track sends nothing back). A moving
    /// contact's window is the same after every shift, so the matrices never change. 1 on the
    /// `track.supportCount` supports of the track proper.
    pub fn absorbing_factor(&self, j: usize) -> f64 {
        let layer = self.absorbing_bays;
        let from_end = j.min(self.support_count - 1 - j);
        if from_end >= layer {
            return 1.0;
        }
        let depth = (layer - from_end) as f64 / layer as f64;
        1.0 + ABSORBING_STRENGTH * depth * depth
    }

    /// Number of rail elements.
    #[inline]
    pub fn element_count(&self) -> usize {
        self.support_count * self.elements_per_bay
    }

    /// Number of rail nodes.
    pub fn node_count(&self) -> usize {
        self.element_count() + 1
    }

    /// Total number of DOFs (rail deflections and rotations, the seats, the ballast masses).
    pub fn dof_count(&self) -> usize {
        self.ballast_base() + if self.ballast_masses { self.support_count } else { 0 }
    }

    /// First DOF of the seats (blocks or slab).
    fn seat_base(&self) -> usize {
        2 * self.node_count()
    }

    /// Number of seat DOFs: a block per support, or the slab nodes' deflections and rotations.
    fn seat_dofs(&self) -> usize {
        match self.support {
            TrackSupport::Discrete => self.support_count,
            TrackSupport::Slab => 2 * self.slab_node_count,
        }
    }

    /// First DOF of the ballast masses.
    fn ballast_base(&self) -> usize {
        self.seat_base() + self.seat_dofs()
    }

    /// Deflection DOF of slab node s.
    fn slab_dof(&self, s: usize) -> usize {
        self.seat_base() + 2 * s
    }

    /// Ballast mass j's DOF (with `ballast.mass` > 0).
    pub fn ballast_dof(&self, j: usize) -> usize {
        debug_assert!(self.ballast_masses);
        self.ballast_base() + j
    }

    /// Whether every rail seat has a ballast mass.
    pub fn has_ballast_masses(&self) -> bool {
        self.ballast_masses
    }

    /// The lowest body of rail seat j, which the lowest layer joins to the ground.
    pub fn lowest_dof(&self, j: usize) -> usize {
        if self.ballast_masses {
            self.ballast_dof(j)
        } else {
            self.block_dof(j)
        }
    }

    /// The total force into the ground per unit displacement and velocity: g with
    /// groundForce = k_g·gᵀu + c_g·gᵀu̇ ([`Track::ground_stiffness`], [`Track::ground_damping`]),
    /// g the sum of every rail seat's lowest body (absorbing supports included).
    pub fn ground_observation(&self) -> Vec<(usize, f64)> {
        (0..self.support_count).map(|j| (self.lowest_dof(j), 1.0)).collect()
    }

    /// The DOFs in the order along the rail: rail node i's deflection and rotation, then its
    /// slab node(s), then at a support node its block and its ballast mass. K, C and M are
    /// banded in this order.
    pub fn along_rail(&self) -> Vec<usize> {
        let mut dof = Vec::with_capacity(self.dof_count());
        let mut support = 0;
        for node in 0..self.node_count() {
            dof.push(2 * node);
            dof.push(2 * node + 1);
            if let Some(&(left, right)) = self.slab_nodes.get(node) {
                for s in if left == right { vec![left] } else { vec![left, right] } {
                    dof.push(self.slab_dof(s));
                    dof.push(self.slab_dof(s) + 1);
                }
            }
            while support < self.support_count && self.support_node(support) == node {
                if self.support == TrackSupport::Discrete {
                    dof.push(self.block_dof(support));
                }
                if self.ballast_masses {
                    dof.push(self.ballast_dof(support));
                }
                support += 1;
            }
        }
        dof
    }

    /// The track's mirror image about its middle, DOF by DOF: (image, sign). Rail node i ↔
    /// node N − 1 − i (deflection kept, rotation reversed), slab nodes likewise (a joint's left
    /// end ↔ the mirrored joint's right end), block and ballast mass j ↔ S − 1 − j.
    pub fn mirror(&self, d: usize) -> (usize, f64) {
        let nodes = self.node_count();
        let supports = self.support_count;
        let sign = |rotation: usize| if rotation == 1 { -1.0 } else { 1.0 };
        if d < self.seat_base() {
            let (node, rotation) = (d / 2, d % 2);
            return (2 * (nodes - 1 - node) + rotation, sign(rotation));
        }
        if d < self.ballast_base() {
            let local = d - self.seat_base();
            return match self.support {
                TrackSupport::Discrete => (self.seat_base() + supports - 1 - local, 1.0),
                TrackSupport::Slab => {
                    let (s, rotation) = (local / 2, local % 2);
                    let node = self.slab_nodes.iter().position(|&(l, r)| l == s || r == s).expect("a slab node of a rail node");
                    let (left, right) = self.slab_nodes[node];
                    let (image_left, image_right) = self.slab_nodes[nodes - 1 - node];
                    // A joint's left end is the mirrored joint's right end.
                    let image = if left != right && s == left { image_right } else { image_left };
                    (self.slab_dof(image) + rotation, sign(rotation))
                }
            };
        }
        let j = d - self.ballast_base();
        (self.ballast_base() + supports - 1 - j, 1.0)
    }

    /// The runs of DOFs that repeat bay by bay, for shifting a moving contact's window: the
    /// rail (and a continuous slab) by the DOFs of one bay, the blocks and ballast masses by one.
    pub fn bay_groups(&self) -> Vec<DofGroup> {
        let bay = 2 * self.elements_per_bay;
        let mut groups = vec![DofGroup { start: 0, end: self.seat_base(), stride: bay }];
        let seat_stride = match self.support {
            TrackSupport::Discrete => 1,
            TrackSupport::Slab => bay,
        };
        groups.push(DofGroup { start: self.seat_base(), end: self.ballast_base(), stride: seat_stride });
        if self.ballast_masses {
            groups.push(DofGroup { start: self.ballast_base(), end: self.dof_count(), stride: 1 });
        }
        groups
    }

    /// Rail length N·a [m].
    pub fn length(&self) -> f64 {
        self.support_count as f64 * self.support_spacing
    }

    /// Rail node under support j.
    pub fn support_node(&self, j: usize) -> usize {
        j * self.elements_per_bay + self.elements_per_bay / 2
    }

    /// Position of support j along the rail [m].
    pub fn support_position(&self, j: usize) -> f64 {
        (j as f64 + 0.5) * self.support_spacing
    }

    /// The seat under rail pad j: block j's DOF, or the slab's deflection under support j.
    pub fn block_dof(&self, j: usize) -> usize {
        match self.support {
            TrackSupport::Discrete => self.seat_base() + j,
            TrackSupport::Slab => self.slab_dof(self.slab_nodes[self.support_node(j)].0),
        }
    }

    /// Index of the support at the left end of the central bay.
    pub fn central_support(&self) -> usize {
        self.support_count / 2 - 1
    }

    /// Contact position x_c [m] for `position` ∈ [0, 1] within the central bay.
    pub fn contact_position(&self, position: f64) -> f64 {
        self.support_position(self.central_support()) + position * self.support_spacing
    }

    /// The support nearest to x [m] (the left one on a tie).
    pub fn nearest_support(&self, x: f64) -> usize {
        let j = (x / self.support_spacing - 0.5).round();
        let j = j.clamp(0.0, (self.support_count - 1) as f64) as usize;
        if j > 0 && (x - self.support_position(j - 1)).abs() <= (x - self.support_position(j)).abs() {
            j - 1
        } else {
            j
        }
    }

    /// Shape-function vector of the rail deflection at x [m]: w_r(x) = φᵀu, and a unit point
    /// load at x has the consistent nodal load φ.
    #[inline]
    pub fn point_vector(&self, x: f64) -> PointVector {
        let l = self.element_length;
        let e = ((x / l).floor() as isize).clamp(0, self.element_count() as isize - 1) as usize;
        let xi = ((x - e as f64 * l) / l).clamp(0.0, 1.0);
        let n: Vector4<f64> = element::timoshenko_shape(l, self.shear_parameter, xi).0;
        PointVector { entries: [(2 * e, n[0]), (2 * e + 1, n[1]), (2 * e + 2, n[2]), (2 * e + 3, n[3])] }
    }
}

/// The rail DOFs moving contacts can touch between two shifts of the track window, and how
/// the window shifts.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct ContactWindow {
    /// The DOFs, ascending, without repeats.
    pub dofs: Vec<usize>,
    /// The runs of DOFs a shift by one bay moves ([`Track::bay_groups`]).
    pub groups: Vec<DofGroup>,
}

impl ContactWindow {
    /// Shifts `v` (a vector over every DOF) one bay back: within each group what was at d +
    /// stride is now at d, and the entering DOFs at the group's end start at zero.
    pub fn shift(&self, v: &mut [f64]) {
        for g in &self.groups {
            v.copy_within(g.start + g.stride..g.end, g.start);
            v[g.end - g.stride..g.end].iter_mut().for_each(|x| *x = 0.0);
        }
    }

    /// The DOF whose value a shift moves to `dof`, if any (None: `dof` enters at zero).
    pub fn source(&self, dof: usize) -> Option<usize> {
        let g = self.groups.iter().find(|g| (g.start..g.end).contains(&dof))?;
        (dof + g.stride < g.end).then_some(dof + g.stride)
    }
}

/// Adds a two-node spring of value k between DOFs a and b.
fn spring(entries: &mut Vec<Entry>, a: usize, b: usize, k: f64) {
    entries.push(Entry { row: a, col: a, value: k });
    entries.push(Entry { row: b, col: b, value: k });
    entries.push(Entry { row: a, col: b, value: -k });
    entries.push(Entry { row: b, col: a, value: -k });
}

/// y ← y + Σ entries·x (duplicates summed), for an entry list.
pub fn multiply_add(entries: &[Entry], x: &[f64], y: &mut [f64], scale: f64) {
    for e in entries {
        y[e.row] += scale * e.value * x[e.col];
    }
}
