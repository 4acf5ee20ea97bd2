//! Parameter set of the wheel–rail model (SPEC §3 defaults, SPEC §5 names).
//!
//! The struct nests exactly as the structured FMI names read: `wheel.mass` is
//! `Parameters::wheel.mass`, and the serde form uses the same camelCase keys, so a
//! JSON parameter file reads `{"wheel": {"mass": 311.0}, "track": {"supportCount": 20}}`.

use serde::{Deserialize, Serialize};

use crate::error::ParameterError;
use crate::irregularity::IrregularityParameters;

/// Wheel (rigid mass on the primary suspension).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "camelCase", default)]
pub struct Wheel {
    /// Unsprung wheel mass m_w [kg].
    pub mass: f64,
    /// Rolling radius R_w [m]; sets the flat's recurrence 2πR_w (it does not change
    /// `contact.hertzConstant`).
    pub radius: f64,
}

/// Primary suspension between wheel and bogie.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "camelCase", default)]
pub struct Suspension {
    /// Primary suspension stiffness k_r [N/m].
    pub stiffness: f64,
    /// Primary suspension viscous damping c_r [N·s/m].
    pub damping: f64,
}

/// Which beam theory the rail elements use.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum BeamTheory {
    /// Euler–Bernoulli (the paper's model).
    Euler = 1,
    /// Timoshenko: shear deformation and rotary inertia.
    Timoshenko = 2,
}

/// UIC 54 rail.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "camelCase", default)]
pub struct Rail {
    /// Rail mass per length m [kg/m].
    pub mass_per_length: f64,
    /// Young's modulus E [Pa].
    pub youngs_modulus: f64,
    /// Poisson's ratio ν [1].
    pub poisson_ratio: f64,
    /// Second moment of area for vertical bending I [m⁴].
    pub second_moment_of_area: f64,
    /// Density ρ [kg/m³] (gives the shear area A = m/ρ for the Timoshenko rail).
    pub density: f64,
    /// Beam theory of the rail elements.
    pub beam: BeamTheory,
    /// Timoshenko shear factor κ [1].
    pub shear_factor: f64,
}

/// Rail pad between rail and block.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "camelCase", default)]
pub struct Pad {
    /// Rail pad stiffness k_p [N/m].
    pub stiffness: f64,
    /// Rail pad viscous damping c_p [N·s/m].
    pub damping: f64,
}

/// Concrete block of the bi-block sleeper (one per support, half track).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "camelCase", default)]
pub struct Block {
    /// Block mass m_b [kg].
    pub mass: f64,
}

/// Under-block layer (block pad and ballast) between block and ground.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "camelCase", default)]
pub struct Ballast {
    /// Under-block stiffness k_b [N/m].
    pub stiffness: f64,
    /// Under-block viscous damping c_b [N·s/m].
    pub damping: f64,
}

/// Which track model computes the rail response.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum TrackModel {
    /// Finite-element rail on discrete supports (the paper's FE model).
    Discrete = 1,
    /// Infinite Euler beam on continuous layers (the paper's analytical model).
    Continuous = 2,
}

/// Track layout and mesh.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "camelCase", default)]
pub struct Track {
    /// Support (sleeper) spacing a [m].
    pub support_spacing: f64,
    /// Number of supports N [1]; the rail is N·a long with half a bay beyond the end supports.
    pub support_count: i32,
    /// Rail elements per bay [1]; even, so that each support sits on a node.
    pub elements_per_bay: i32,
    /// Absorbing supports added beyond each end [1]: their pad, ballast and rail damping ramps
    /// up so that waves leaving the track are not reflected back to the wheel (0: plain free
    /// ends, as in the paper's finite model).
    pub absorbing_bays: i32,
    /// Track model.
    pub model: TrackModel,
}

/// Wheel–rail contact.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "camelCase", default)]
pub struct Contact {
    /// Hertz constant k_H in F = k_H δ^1.5 [N/m^1.5].
    pub hertz_constant: f64,
    /// Contact point in the central bay, as a fraction of the bay from its left support [1]:
    /// 0 above a support, 0.5 mid-span.
    pub position: f64,
    /// Whether the contact point travels along the rail at the wheel's speed.
    pub moving: bool,
}

/// Shape of the wheel flat.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum FlatShape {
    /// Rounded (worn) flat, ε = d/2 (1 − cos 2πu/l).
    Rounded = 1,
    /// New flat: the straight chord of length l across the tread.
    New = 2,
}

/// How the flat enters the contact.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum FlatInput {
    /// The flat's profile ε directly in the Hertz spring.
    Profile = 1,
    /// The wheel-centre trajectory over the flat on a rigid rail.
    Trajectory = 2,
}

/// Wheel flat.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "camelCase", default)]
pub struct Flat {
    /// Flat depth d [m] (rounded flat; 0 means no flat).
    pub depth: f64,
    /// Flat length l along the tread [m].
    pub length: f64,
    /// Rolled distance s₀ at which the flat's leading edge first reaches the contact [m].
    pub start_distance: f64,
    /// Flat shape.
    pub shape: FlatShape,
    /// How the flat enters the contact.
    pub input: FlatInput,
}

/// Time integration.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "camelCase", default)]
pub struct Solver {
    /// Largest internal (Newmark) time step Δt [s].
    pub time_step: f64,
    /// Newmark γ [1].
    pub newmark_gamma: f64,
    /// Newmark β [1].
    pub newmark_beta: f64,
}

/// The whole parameter set (fixed during a run).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, Default)]
#[serde(rename_all = "camelCase", default)]
pub struct Parameters {
    pub wheel: Wheel,
    pub suspension: Suspension,
    pub rail: Rail,
    pub pad: Pad,
    pub block: Block,
    pub ballast: Ballast,
    pub track: Track,
    pub contact: Contact,
    pub flat: Flat,
    pub solver: Solver,
    /// Random vertical track irregularity (SPEC §7.2; `irregularity.*`).
    pub irregularity: IrregularityParameters,
}

/// Hertz constant of a wheel of rolling radius `wheel_radius` on a rail head of transverse
/// radius `rail_head_radius`, both steel (E, ν): k_H = 4/3 · E/(2(1−ν²)) · √√(R_w R_r)
/// [N/m^1.5]. For 0.39 m on 0.30 m it gives 8.997 × 10¹⁰; SPEC rounds it to 9.0 × 10¹⁰.
pub fn hertz_constant(youngs_modulus: f64, poisson_ratio: f64, wheel_radius: f64, rail_head_radius: f64) -> f64 {
    let e_star = youngs_modulus / (2.0 * (1.0 - poisson_ratio * poisson_ratio));
    let equivalent_radius = (wheel_radius * rail_head_radius).sqrt();
    4.0 / 3.0 * e_star * equivalent_radius.sqrt()
}

impl Default for Wheel {
    fn default() -> Self {
        Self { mass: 311.0, radius: 0.39 }
    }
}
impl Default for Suspension {
    fn default() -> Self {
        Self { stiffness: 2.21e6, damping: 165.96e3 }
    }
}
impl Default for Rail {
    fn default() -> Self {
        Self {
            mass_per_length: 54.4,
            youngs_modulus: 210e9,
            poisson_ratio: 0.3,
            second_moment_of_area: 2.346e-5,
            density: 7850.0,
            beam: BeamTheory::Euler,
            shear_factor: 0.4,
        }
    }
}
impl Default for Pad {
    fn default() -> Self {
        Self { stiffness: 115.2e6, damping: 9e3 }
    }
}
impl Default for Block {
    fn default() -> Self {
        Self { mass: 94.8 }
    }
}
impl Default for Ballast {
    fn default() -> Self {
        Self { stiffness: 17.58e6, damping: 8e3 }
    }
}
impl Default for Track {
    fn default() -> Self {
        Self { support_spacing: 0.6, support_count: 16, elements_per_bay: 4, absorbing_bays: 12, model: TrackModel::Discrete }
    }
}
impl Default for Contact {
    fn default() -> Self {
        Self { hertz_constant: 9.0e10, position: 0.5, moving: false }
    }
}
impl Default for Flat {
    fn default() -> Self {
        Self { depth: 0.2e-3, length: 25e-3, start_distance: 0.1, shape: FlatShape::Rounded, input: FlatInput::Profile }
    }
}
impl Default for Solver {
    fn default() -> Self {
        Self { time_step: 1e-4, newmark_gamma: 0.5, newmark_beta: 0.25 }
    }
}

/// Checks that `value` is finite and inside `[min, max]` (bounds inclusive unless `open`).
fn check(name: &'static str, value: f64, min: f64, max: f64, open_min: bool) -> Result<(), ParameterError> {
    let below = if open_min { value <= min } else { value < min };
    if !value.is_finite() || below || value > max {
        let lo = if open_min { "(" } else { "[" };
        let range = if max == f64::MAX { format!("{lo}{min}, ∞)") } else { format!("{lo}{min}, {max}]") };
        return Err(ParameterError::OutOfRange { name, value, range });
    }
    Ok(())
}

/// Largest accepted Hertz constant k_H [N/m^1.5].
pub const MAX_HERTZ_CONSTANT: f64 = 1.0e14;

fn positive(name: &'static str, value: f64) -> Result<(), ParameterError> {
    check(name, value, 0.0, f64::MAX, true)
}

fn non_negative(name: &'static str, value: f64) -> Result<(), ParameterError> {
    check(name, value, 0.0, f64::MAX, false)
}

impl Parameters {
    /// Refuses a parameter set the model cannot compute, naming the first bad parameter,
    /// its value and the allowed range.
    pub fn validate(&self) -> Result<(), ParameterError> {
        positive("wheel.mass", self.wheel.mass)?;
        positive("wheel.radius", self.wheel.radius)?;
        non_negative("suspension.stiffness", self.suspension.stiffness)?;
        non_negative("suspension.damping", self.suspension.damping)?;
        positive("rail.massPerLength", self.rail.mass_per_length)?;
        positive("rail.youngsModulus", self.rail.youngs_modulus)?;
        check("rail.poissonRatio", self.rail.poisson_ratio, -1.0, 0.5, true)?;
        if self.rail.poisson_ratio >= 0.5 {
            return Err(ParameterError::OutOfRange {
                name: "rail.poissonRatio",
                value: self.rail.poisson_ratio,
                range: "(-1, 0.5)".into(),
            });
        }
        positive("rail.secondMomentOfArea", self.rail.second_moment_of_area)?;
        positive("rail.density", self.rail.density)?;
        check("rail.shearFactor", self.rail.shear_factor, 0.0, 1.0, true)?;
        positive("pad.stiffness", self.pad.stiffness)?;
        non_negative("pad.damping", self.pad.damping)?;
        positive("block.mass", self.block.mass)?;
        positive("ballast.stiffness", self.ballast.stiffness)?;
        non_negative("ballast.damping", self.ballast.damping)?;
        check("track.supportSpacing", self.track.support_spacing, 0.05, 5.0, false)?;
        let supports = self.track.support_count;
        if !(4..=2000).contains(&supports) {
            return Err(ParameterError::OutOfRange { name: "track.supportCount", value: supports as f64, range: "[4, 2000]".into() });
        }
        let absorbing = self.track.absorbing_bays;
        if !(0..=200).contains(&absorbing) {
            return Err(ParameterError::OutOfRange { name: "track.absorbingBays", value: absorbing as f64, range: "[0, 200]".into() });
        }
        let elements = self.track.elements_per_bay;
        if !(2..=64).contains(&elements) || elements % 2 != 0 {
            return Err(ParameterError::Mesh {
                name: "track.elementsPerBay",
                value: elements as f64,
                reason: "must be even and in [2, 64], so that every support sits on a rail node".into(),
            });
        }
        // Above ~1e14 N/m^1.5 (1000× a steel wheel on a steel rail) the static compression
        // falls below the round-off of the displacements it is the difference of, and the
        // contact force becomes noise.
        check("contact.hertzConstant", self.contact.hertz_constant, 0.0, MAX_HERTZ_CONSTANT, true)?;
        check("contact.position", self.contact.position, 0.0, 1.0, false)?;
        non_negative("flat.depth", self.flat.depth)?;
        positive("flat.length", self.flat.length)?;
        let circumference = 2.0 * std::f64::consts::PI * self.wheel.radius;
        if self.flat.length >= circumference.min(2.0 * self.wheel.radius) {
            return Err(ParameterError::OutOfRange {
                name: "flat.length",
                value: self.flat.length,
                range: format!("(0, {}) (shorter than the wheel's diameter 2·wheel.radius)", 2.0 * self.wheel.radius),
            });
        }
        if self.flat.shape == FlatShape::Rounded && self.flat.depth >= self.wheel.radius {
            return Err(ParameterError::OutOfRange {
                name: "flat.depth",
                value: self.flat.depth,
                range: format!("[0, {}) (less than wheel.radius)", self.wheel.radius),
            });
        }
        non_negative("flat.startDistance", self.flat.start_distance)?;
        check("solver.timeStep", self.solver.time_step, 1e-8, 1e-2, false)?;
        check("solver.newmarkGamma", self.solver.newmark_gamma, 0.5, 1.0, false)?;
        let gamma = self.solver.newmark_gamma;
        let beta_min = 0.25 * (gamma + 0.5) * (gamma + 0.5);
        if !self.solver.newmark_beta.is_finite() || self.solver.newmark_beta < beta_min - 1e-12 || self.solver.newmark_beta > 0.5 {
            return Err(ParameterError::OutOfRange {
                name: "solver.newmarkBeta",
                value: self.solver.newmark_beta,
                range: format!("[{beta_min}, 0.5] (unconditional stability needs β ≥ (γ + 1/2)²/4)"),
            });
        }
        self.irregularity.validate()?;
        Ok(())
    }
}
