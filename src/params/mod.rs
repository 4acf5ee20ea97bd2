//! Parameter set of the wheel–rail model (SPEC §3 defaults, SPEC §5 names).
//!
//! The struct nests exactly as the structured FMI names read: `wheel.mass` is
//! `Parameters::wheel.mass`, and the serde form uses the same camelCase keys, so a
//! JSON parameter file reads `{"wheel": {"mass": 311.0}, "track": {"supportCount": 20}}`.

use serde::{Deserialize, Serialize};

use crate::error::ParameterError;
use crate::irregularity::IrregularityParameters;
use vehicle::{VehicleParameters, WHEELS as CAR_WHEELS};

pub mod coach;
pub mod complete;
pub mod vehicle;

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

/// Under-block layer (block pad and ballast) between block and ground, or between block and
/// the ballast mass when there is one (SPEC §8.1); on slab track, the bearing under the slab at
/// each rail seat.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "camelCase", default)]
pub struct Ballast {
    /// Under-block stiffness k_b [N/m], per rail seat.
    pub stiffness: f64,
    /// Under-block viscous damping c_b [N·s/m], per rail seat.
    pub damping: f64,
    /// Ballast mass under each rail seat m_bl [kg] (0: no such layer, the block sits on the
    /// ground through k_b, c_b — the paper's track).
    pub mass: f64,
    /// Shear spring between neighbouring ballast masses k_w [N/m] (Zhai's model; 0: none).
    pub shear_stiffness: f64,
    /// Shear damper between neighbouring ballast masses c_w [N·s/m].
    pub shear_damping: f64,
}

/// Subgrade under the ballast mass (SPEC §8.1; used only with `ballast.mass` > 0).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "camelCase", default)]
pub struct Subgrade {
    /// Subgrade stiffness under each ballast mass k_f [N/m].
    pub stiffness: f64,
    /// Subgrade viscous damping under each ballast mass c_f [N·s/m].
    pub damping: f64,
}

/// What the rail pads sit on.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum TrackSupport {
    /// A block (a bi-block's block, a monoblock's half sleeper) at every rail seat (the paper's).
    Discrete = 1,
    /// A slab: a second Euler–Bernoulli beam under the rail on a bearing at every rail seat.
    Slab = 2,
}

/// The slab of slab track (`track.support` = slab).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "camelCase", default)]
pub struct Slab {
    /// Slab mass per length under one rail m'_s [kg/m].
    pub mass_per_length: f64,
    /// Slab bending stiffness under one rail E_s I_s [N·m²].
    pub bending_stiffness: f64,
    /// Length of one slab L_s [m], a whole number of bays, joints free (0: continuous slab).
    pub length: f64,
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
    /// What the pads sit on (`track.support`).
    pub support: TrackSupport,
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

/// What carries the wheels' primary suspensions (SPEC §7.3, `vehicle.model`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum VehicleModel {
    /// No vehicle: the `wheel[i].bogieDisplacement` / `bogieVelocity` inputs drive the
    /// suspensions and the `wheel[i].staticLoad` inputs load them.
    None = 1,
    /// The half coach of SPEC §7.3 (car body and two bogie frames) on the four wheels,
    /// integrated with the track; the static loads come from its statics.
    Car = 2,
}

/// The vehicle above the wheels (`vehicle.*`): which model, and the half coach's parameters
/// (used when `model` is [`VehicleModel::Car`]). The FMI name `vehicle.carBodyMass` is
/// `vehicle.car.car_body_mass` here, serde `{"model": "Car", "car": {"carBodyMass": 20881.0}}`
/// (not flattened: the FMU state's bincode encoding needs every struct's length known).
///
/// In the car, each wheel's mass and primary suspension are its own (`wheel[i].mass` …,
/// else `wheel.mass`, `suspension.*`), its static load is the coach's share plus its own
/// weight, Q_i = [`crate::vehicle::static_wheel_loads`] with m_w = 0, + m_w,i g, and the
/// wheels sit where the coach puts them: offsets 0, b, L, L + b.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "camelCase", default)]
pub struct Vehicle {
    /// Vehicle model.
    pub model: VehicleModel,
    /// The half coach (SPEC §7.3 defaults).
    pub car: VehicleParameters,
}

impl Default for Vehicle {
    fn default() -> Self {
        Self { model: VehicleModel::None, car: VehicleParameters::default() }
    }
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

/// Largest number of wheels on one rail.
pub const MAX_WHEELS: usize = 8;

/// Bays kept clear between a wheel's contact and each end of the track proper, so that every
/// wheel runs well inside it (the absorbing layers lie beyond).
pub const WHEEL_MARGIN_BAYS: usize = 2;

/// One wheel of several on the rail (SPEC §7.1): where it runs, and what it has of its own.
/// A value left `None` is the shared parameter's (`wheel.mass`, `suspension.*`, `flat.*`).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, Default)]
#[serde(rename_all = "camelCase", default)]
pub struct WheelSite {
    /// Distance behind wheel 1 along the direction of travel [m] (wheel 1: 0).
    pub offset: f64,
    /// Own wheel mass m_w [kg].
    pub mass: Option<f64>,
    /// Own primary suspension stiffness k_r [N/m].
    pub suspension_stiffness: Option<f64>,
    /// Own primary suspension damping c_r [N·s/m].
    pub suspension_damping: Option<f64>,
    /// Own flat depth d [m] (0: a round wheel).
    pub flat_depth: Option<f64>,
    /// Own rolled distance s₀ at which its flat first reaches its contact [m], counted on the
    /// wheel's own rolled distance s − offset.
    pub flat_start_distance: Option<f64>,
}

/// The wheels on the rail.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "camelCase", default)]
pub struct Wheels {
    /// Number of wheels N, 1 … [`MAX_WHEELS`] [1].
    pub count: i32,
    /// The wheels, the first `count` used; wheel 1 (index 0) leads.
    pub sites: [WheelSite; MAX_WHEELS],
}

impl Default for Wheels {
    fn default() -> Self {
        Self { count: 1, sites: [WheelSite::default(); MAX_WHEELS] }
    }
}

/// `wheel[i].offset` … names by wheel index, for errors that name the parameter.
const OFFSET_NAMES: [&str; MAX_WHEELS] = [
    "wheel[1].offset",
    "wheel[2].offset",
    "wheel[3].offset",
    "wheel[4].offset",
    "wheel[5].offset",
    "wheel[6].offset",
    "wheel[7].offset",
    "wheel[8].offset",
];
const FLAT_DEPTH_NAMES: [&str; MAX_WHEELS] = [
    "wheel[1].flat.depth",
    "wheel[2].flat.depth",
    "wheel[3].flat.depth",
    "wheel[4].flat.depth",
    "wheel[5].flat.depth",
    "wheel[6].flat.depth",
    "wheel[7].flat.depth",
    "wheel[8].flat.depth",
];

/// Default offsets behind wheel 1 [m] (SPEC §7.1): a coach side (bogie wheelbase 2.5 m, bogie
/// centres 19 m apart), then the next coach's, 26.4 m behind (coaches 26.4 m over buffers).
pub const DEFAULT_OFFSETS: [f64; MAX_WHEELS] = [0.0, 2.5, 19.0, 21.5, 26.4, 28.9, 45.4, 47.9];

/// One wheel's values, shared ones filled in.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WheelValues {
    /// Offset behind wheel 1 [m].
    pub offset: f64,
    /// Wheel mass [kg].
    pub mass: f64,
    /// Primary suspension stiffness [N/m].
    pub suspension_stiffness: f64,
    /// Primary suspension damping [N·s/m].
    pub suspension_damping: f64,
    /// The wheel's flat (shape, length and input shared).
    pub flat: Flat,
}

/// The whole parameter set (fixed during a run).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, Default)]
#[serde(rename_all = "camelCase", default)]
pub struct Parameters {
    pub wheels: Wheels,
    pub wheel: Wheel,
    pub suspension: Suspension,
    pub rail: Rail,
    pub pad: Pad,
    pub block: Block,
    pub ballast: Ballast,
    pub subgrade: Subgrade,
    pub slab: Slab,
    pub track: Track,
    pub contact: Contact,
    pub flat: Flat,
    pub solver: Solver,
    /// Random vertical track irregularity (SPEC §7.2; `irregularity.*`).
    pub irregularity: IrregularityParameters,
    /// The vehicle above the wheels (SPEC §7.3; `vehicle.*`).
    pub vehicle: Vehicle,
}

/// Track proper (supports) that holds wheels spanning `span` [m] with
/// [`WHEEL_MARGIN_BAYS`] bays to spare at each end, and one more for luck at the rear.
pub fn default_support_count(span: f64, spacing: f64) -> i32 {
    let bays = (span / spacing).ceil() as i32;
    (bays + 2 * WHEEL_MARGIN_BAYS as i32 + 4).max(16)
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
        Self { stiffness: 17.58e6, damping: 8e3, mass: 0.0, shear_stiffness: 0.0, shear_damping: 0.0 }
    }
}
/// None (the paper's track has no ballast mass to stand on a subgrade).
impl Default for Subgrade {
    fn default() -> Self {
        Self { stiffness: 0.0, damping: 0.0 }
    }
}
/// A continuous concrete slab 2.8 m × 0.3 m shared by two rails (tracks/slab.toml).
impl Default for Slab {
    fn default() -> Self {
        Self { mass_per_length: 1050.0, bending_stiffness: 1.071e8, length: 0.0 }
    }
}
impl Default for Track {
    fn default() -> Self {
        Self {
            support_spacing: 0.6,
            support_count: 16,
            elements_per_bay: 4,
            absorbing_bays: 12,
            model: TrackModel::Discrete,
            support: TrackSupport::Discrete,
        }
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
impl Solver {
    /// Refuses a time step outside [1e-8, 1e-2] s or a Newmark pair that is not
    /// unconditionally stable, naming the parameter.
    pub fn validate(&self) -> Result<(), ParameterError> {
        check("solver.timeStep", self.time_step, 1e-8, 1e-2, false)?;
        check("solver.newmarkGamma", self.newmark_gamma, 0.5, 1.0, false)?;
        let gamma = self.newmark_gamma;
        let beta_min = 0.25 * (gamma + 0.5) * (gamma + 0.5);
        if !self.newmark_beta.is_finite() || self.newmark_beta < beta_min - 1e-12 || self.newmark_beta > 0.5 {
            return Err(ParameterError::OutOfRange {
                name: "solver.newmarkBeta",
                value: self.newmark_beta,
                range: format!("[{beta_min}, 0.5] (unconditional stability needs β ≥ (γ + 1/2)²/4)"),
            });
        }
        Ok(())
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
/// Smallest accepted Hertz constant k_H [N/m^1.5].
pub const MIN_HERTZ_CONSTANT: f64 = 1.0e6;

pub(crate) fn positive(name: &'static str, value: f64) -> Result<(), ParameterError> {
    check(name, value, 0.0, f64::MAX, true)
}

pub(crate) fn non_negative(name: &'static str, value: f64) -> Result<(), ParameterError> {
    check(name, value, 0.0, f64::MAX, false)
}

impl Parameters {
    /// The default parameter set with `count` wheels (1 … 8) at the default offsets, the
    /// paper's flat on wheel 1 only, and a track proper long enough for all of them (every
    /// wheel [`WHEEL_MARGIN_BAYS`] bays or more inside it; one wheel: the stage-one track).
    pub fn with_wheels(count: usize) -> Self {
        let mut p = Self::default();
        p.set_wheel_count(count);
        p
    }

    /// Sets the number of wheels (clamped to 1 … 8) with the default offsets, no flat on the
    /// wheels behind the first, and the default track proper for that many wheels.
    pub fn set_wheel_count(&mut self, count: usize) {
        let count = count.clamp(1, MAX_WHEELS);
        self.wheels.count = count as i32;
        // One wheel keeps the shared `flat.depth`; several get their own, the paper's on wheel 1.
        let depth = self.flat.depth;
        for (i, site) in self.wheels.sites.iter_mut().enumerate() {
            *site = if i < count && count > 1 {
                WheelSite { offset: DEFAULT_OFFSETS[i], flat_depth: Some(if i == 0 { depth } else { 0.0 }), ..WheelSite::default() }
            } else {
                WheelSite::default()
            };
        }
        if count > 1 {
            self.track.support_count = default_support_count(DEFAULT_OFFSETS[count - 1], self.track.support_spacing);
        }
    }

    /// Number of wheels N.
    pub fn wheel_count(&self) -> usize {
        self.wheels.count.clamp(1, MAX_WHEELS as i32) as usize
    }

    /// Wheel i's values (index from 0), shared ones filled in.
    pub fn wheel_values(&self, i: usize) -> WheelValues {
        let site = &self.wheels.sites[i];
        let mut flat = self.flat;
        flat.depth = site.flat_depth.unwrap_or(flat.depth);
        flat.start_distance = site.flat_start_distance.unwrap_or(flat.start_distance);
        WheelValues {
            offset: site.offset,
            mass: site.mass.unwrap_or(self.wheel.mass),
            suspension_stiffness: site.suspension_stiffness.unwrap_or(self.suspension.stiffness),
            suspension_damping: site.suspension_damping.unwrap_or(self.suspension.damping),
            flat,
        }
    }

    /// Support of the track (absorbing ones counted) at the left end of wheel 1's bay: the
    /// central one for one wheel; for several, the group is centred on the track proper.
    pub fn leading_support(&self) -> usize {
        let total = self.track.support_count.max(1) as usize + 2 * self.track.absorbing_bays.max(0) as usize;
        let central = total / 2 - 1;
        let span = self.wheel_values(self.wheel_count() - 1).offset;
        central + (span / (2.0 * self.track.support_spacing)).round() as usize
    }

    /// Checks that every wheel runs at least [`WHEEL_MARGIN_BAYS`] bays inside the track proper
    /// (its contact bay included, which a moving contact crosses before the window shifts).
    fn check_wheels_fit(&self) -> Result<(), ParameterError> {
        let count = self.wheel_count();
        let a = self.track.support_spacing;
        let absorbing = self.track.absorbing_bays as usize;
        let proper = self.track.support_count as usize;
        let first = self.leading_support();
        // Wheel 1's bay ends at support first + 1; it must leave WHEEL_MARGIN_BAYS before the end.
        let last_allowed = absorbing + proper - 1 - WHEEL_MARGIN_BAYS;
        let span = self.wheel_values(count - 1).offset;
        // The last wheel's contact starts at least `span` behind the left support of the bay.
        let rear = (first as f64 + 0.5) * a - span;
        let rear_allowed = (absorbing + WHEEL_MARGIN_BAYS) as f64 * a + 0.5 * a;
        if first + 1 > last_allowed || rear < rear_allowed - 1e-9 * a {
            let needed = default_support_count(span, a);
            return Err(ParameterError::Unsupported {
                name: OFFSET_NAMES[count - 1],
                value: span,
                reason: format!(
                    "the wheels span {span} m, which does not fit the track proper of {proper} supports with {WHEEL_MARGIN_BAYS} bays to spare at each end: raise track.supportCount to {needed} or more"
                ),
            });
        }
        Ok(())
    }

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
        non_negative("ballast.mass", self.ballast.mass)?;
        non_negative("ballast.shearStiffness", self.ballast.shear_stiffness)?;
        non_negative("ballast.shearDamping", self.ballast.shear_damping)?;
        non_negative("subgrade.stiffness", self.subgrade.stiffness)?;
        non_negative("subgrade.damping", self.subgrade.damping)?;
        if self.ballast.mass > 0.0 && self.subgrade.stiffness <= 0.0 {
            return Err(ParameterError::OutOfRange {
                name: "subgrade.stiffness",
                value: self.subgrade.stiffness,
                range: "(0, ∞) (a ballast mass, ballast.mass > 0, needs a subgrade to stand on)".into(),
            });
        }
        positive("slab.massPerLength", self.slab.mass_per_length)?;
        positive("slab.bendingStiffness", self.slab.bending_stiffness)?;
        non_negative("slab.length", self.slab.length)?;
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
        self.validate_support()?;
        // Above ~1e14 N/m^1.5 (1000× a steel wheel on a steel rail) the static compression
        // falls below the round-off of the displacements it is the difference of, and the
        // contact force becomes noise.
        // Below 1e6 N/m^1.5 (1e-5 of a steel wheel on a steel rail) the static compression
        // (Q/k_H)^(2/3) of any load the model takes is metres or more, and a denormal k_H makes it
        // infinite.
        check("contact.hertzConstant", self.contact.hertz_constant, MIN_HERTZ_CONSTANT, MAX_HERTZ_CONSTANT, false)?;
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
        self.validate_wheels()?;
        self.solver.validate()?;
        self.irregularity.validate()?;
        self.validate_vehicle()?;
        Ok(())
    }

    /// The slab's joints fall at mid-bay rail nodes, so a jointed slab is a whole number of bays
    /// long; the continuous analytical track has neither ballast masses nor a slab; a jointed
    /// slab is not periodic bay by bay, so moving contacts need a continuous one.
    fn validate_support(&self) -> Result<(), ParameterError> {
        let slab = self.track.support == TrackSupport::Slab;
        if slab && self.slab.length > 0.0 {
            let bays = self.slab.length / self.track.support_spacing;
            if bays.round() < 2.0 || (bays - bays.round()).abs() > 1e-9 * bays {
                return Err(ParameterError::OutOfRange {
                    name: "slab.length",
                    value: self.slab.length,
                    range: format!("0 or a whole number ≥ 2 of bays of track.supportSpacing = {} m", self.track.support_spacing),
                });
            }
            if self.contact.moving {
                return Err(ParameterError::Unsupported {
                    name: "slab.length",
                    value: self.slab.length,
                    reason: "moving contacts need a continuous slab (slab.length = 0): a jointed slab does not repeat bay by bay".into(),
                });
            }
        }
        if self.track.model == TrackModel::Continuous && (slab || self.ballast.mass > 0.0) {
            return Err(ParameterError::Unsupported {
                name: if slab { "track.support" } else { "ballast.mass" },
                value: if slab { 2.0 } else { self.ballast.mass },
                reason: "the continuous analytical track (track.model = 2) has the paper's two layers only; use track.model = 1".into(),
            });
        }
        Ok(())
    }

    /// The car (`vehicle.model = 2`) needs exactly four wheels at the coach's offsets on the
    /// discrete track, and valid `vehicle.*` parameters.
    fn validate_vehicle(&self) -> Result<(), ParameterError> {
        if self.vehicle.model != VehicleModel::Car {
            return Ok(());
        }
        self.vehicle.car.validate()?;
        let count = self.wheel_count();
        if count != CAR_WHEELS {
            return Err(ParameterError::Unsupported {
                name: "vehicle.model",
                value: 2.0,
                reason: format!("the car runs on {CAR_WHEELS} wheels; the parameter set has wheels.count = {count}"),
            });
        }
        if self.track.model != TrackModel::Discrete {
            return Err(ParameterError::Unsupported {
                name: "vehicle.model",
                value: 2.0,
                reason: "the car runs on the discrete FE track (track.model = 1)".into(),
            });
        }
        let car = &self.vehicle.car;
        for (i, expected) in car.wheel_offsets().into_iter().enumerate() {
            let offset = self.wheel_values(i).offset;
            if (offset - expected).abs() > 1e-9 * car.bogie_spacing {
                return Err(ParameterError::Unsupported {
                    name: OFFSET_NAMES[i],
                    value: offset,
                    reason: format!(
                        "the car puts wheel {} at {expected} m behind wheel 1 (offsets 0, b, L, L + b with b = vehicle.wheelbase = {}, L = vehicle.bogieSpacing = {})",
                        i + 1,
                        car.wheelbase,
                        car.bogie_spacing
                    ),
                });
            }
        }
        Ok(())
    }

    fn validate_wheels(&self) -> Result<(), ParameterError> {
        let count = self.wheels.count;
        if !(1..=MAX_WHEELS as i32).contains(&count) {
            return Err(ParameterError::OutOfRange { name: "wheels.count", value: count as f64, range: "[1, 8]".into() });
        }
        let count = count as usize;
        if self.wheels.sites[0].offset != 0.0 {
            return Err(ParameterError::Unsupported {
                name: "wheel[1].offset",
                value: self.wheels.sites[0].offset,
                reason: "wheel 1 leads and the offsets are measured from it: its offset is 0".into(),
            });
        }
        let mut previous = 0.0;
        for i in 0..count {
            let w = self.wheel_values(i);
            let site = &self.wheels.sites[i];
            if i > 0 && !(w.offset.is_finite() && w.offset > previous) {
                return Err(ParameterError::OutOfRange {
                    name: OFFSET_NAMES[i],
                    value: w.offset,
                    range: format!("({previous}, ∞): wheel {} must run behind wheel {}", i + 1, i),
                });
            }
            previous = w.offset;
            if site.mass.is_some() {
                positive("wheel[i].mass", w.mass)?;
            }
            if site.suspension_stiffness.is_some() {
                non_negative("wheel[i].suspension.stiffness", w.suspension_stiffness)?;
            }
            if site.suspension_damping.is_some() {
                non_negative("wheel[i].suspension.damping", w.suspension_damping)?;
            }
            if site.flat_depth.is_some() {
                non_negative(FLAT_DEPTH_NAMES[i], w.flat.depth)?;
                if w.flat.shape == FlatShape::Rounded && w.flat.depth >= self.wheel.radius {
                    return Err(ParameterError::OutOfRange {
                        name: FLAT_DEPTH_NAMES[i],
                        value: w.flat.depth,
                        range: format!("[0, {}) (less than wheel.radius)", self.wheel.radius),
                    });
                }
            }
            if site.flat_start_distance.is_some() {
                non_negative("wheel[i].flat.startDistance", w.flat.start_distance)?;
            }
        }
        if count > 1 && self.track.model == TrackModel::Continuous {
            return Err(ParameterError::Unsupported {
                name: "track.model",
                value: 2.0,
                reason: "the continuous (analytical) track carries one wheel; several wheels need the discrete FE track (1)".into(),
            });
        }
        if count > 1 && self.track.model == TrackModel::Discrete {
            self.check_wheels_fit()?;
        }
        Ok(())
    }
}
