//! Parameters of the complete track (SPEC §9): two rails, the sleepers that tie them,
//! wheelsets with bounce and roll, the cross-level.
//!
//! # How two rails are computed: symmetric and antisymmetric halves
//!
//! The track is the same under both rails (one design, mirrored), so its motion splits exactly
//! into a symmetric half u_s = (u_L + u_R)/2 and an antisymmetric half u_a = (u_L − u_R)/2,
//! each a half track of the same mesh that moves on its own under its own loads
//! F_s = (F_L + F_R)/2 and F_a = (F_L − F_R)/2. The symmetric half is today's half track; the
//! antisymmetric one differs only where the two rails are tied together:
//! - **bi-block**: a tie bar of stiffness k_t between the blocks pulls on u_L − u_R = 2u_a: in
//!   the antisymmetric half each block has a spring 2k_t to the ground;
//! - **monoblock**: a rigid sleeper of mass m_s and roll inertia I_s with its rail seats at ±b
//!   has the kinetic energy ½m_s ż² + ½I_s φ̇², z = u_s, φ = u_a/b: each rail seat carries
//!   m_s/2 in the symmetric half and I_s/(2b²) in the antisymmetric one;
//! - **slab**: a slab of width B under both rails, each rail's half slab m'_s, E_sI_s, rolls
//!   as a plate w(x, y) = y φ(x): its roll inertia m'_s B²/12·2 and its bending in roll
//!   E (t³/12)(B³/12) φ''² give the antisymmetric half's slab m'_s r and E_sI_s r,
//!   r = B²/(12 b²), and its torsion G J φ'² a string of tension G J/(2b²) on it.
//!
//! The wheelset splits the same way ([`WheelsetParameters`], [`crate::vehicle::wheelset`]): its
//! wheels at ±b, its primary suspensions at ±a, the lever ρ = a/b. Only the Hertz contacts,
//! which are nonlinear per wheel, couple the halves; they are solved together, all 2N at once,
//! in physical coordinates. The decomposition is exact (no approximation beyond the half
//! track's own), and it keeps every integrator of the half track serving both halves: the
//! antisymmetric modes are the antisymmetric half's modes.

use serde::{Deserialize, Serialize};

use super::coach::{WholeCoachParameters, WHEELSETS as COACH_WHEELSETS};
use super::{non_negative, positive, Parameters, TrackSupport, VehicleModel, MAX_WHEELS};
use crate::error::ParameterError;
use crate::irregularity::HALF_GAUGE;

/// Largest number of wheelsets on the complete track (two wheels each: the contact solve
/// takes at most [`MAX_WHEELS`] contacts).
pub const MAX_WHEELSETS: usize = MAX_WHEELS / 2;

/// What joins the two rail seats of a support (`sleeper.type`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum SleeperType {
    /// Two blocks, each on its own layers, tied by a bar (the paper's sleeper).
    BiBlock = 1,
    /// One rigid sleeper with bounce and roll, the layers under each rail seat.
    Monoblock = 2,
}

/// What ties a half track to the other rail's mirror image: the terms the antisymmetric half
/// of the complete track adds ([`CompleteParameters::antisymmetric_half`]).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct RailTies {
    /// A spring from every rail seat's block to the ground [N/m]: a bi-block's tie bar, 2k_t.
    pub seat_grounding: f64,
    /// A string on the slab's deflection [N]: the slab's torsion G J/(2b²) (slab track).
    pub slab_tension: f64,
}

/// The sleepers of the complete track (`sleeper.*`).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "camelCase", default)]
pub struct Sleeper {
    /// Bi-block or monoblock (`sleeper.type`).
    #[serde(rename = "type")]
    pub kind: SleeperType,
    /// Bi-block tie bar as a shear spring between the two blocks k_t [N/m] (`sleeper.tieBarStiffness`;
    /// default 1.5e6, an estimate for a 60×60×6 angle over 0.73 m; 0: independent blocks).
    pub tie_bar_stiffness: f64,
    /// Monoblock sleeper mass m_s [kg] (`sleeper.mass`; default 251 kg, twice Zhai, Wang & Lin's
    /// half sleeper of tracks/monoblock.toml). Each rail seat carries m_s/2 (it replaces
    /// `block.mass`, the bi-block's block).
    pub mass: f64,
    /// Monoblock sleeper roll inertia about its centre I_s [kg·m²] (`sleeper.rollInertia`;
    /// default 141.4 kg·m², a uniform 2.6 m sleeper of 251 kg, m_s L²/12).
    pub roll_inertia: f64,
}

impl Default for Sleeper {
    fn default() -> Self {
        Self { kind: SleeperType::BiBlock, tie_bar_stiffness: 1.5e6, mass: 251.0, roll_inertia: 251.0 * 2.6 * 2.6 / 12.0 }
    }
}

/// The rigid wheelset (`wheelset.*`): bounce and roll.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "camelCase", default)]
pub struct WheelsetParameters {
    /// Wheelset mass m [kg], both wheels and the axle (`wheelset.mass`; default 2 × 311 kg).
    pub mass: f64,
    /// Roll inertia about the wheelset's centre I [kg·m²] (`wheelset.rollInertia`; default
    /// 384 kg·m², the Manchester benchmark wheelset's ratio I/m ≈ 0.62 m²).
    pub roll_inertia: f64,
}

impl Default for WheelsetParameters {
    fn default() -> Self {
        Self { mass: 2.0 * 311.0, roll_inertia: 384.0 }
    }
}

/// The complete track's parameter set: the rail, its supports and layers, contact, flats,
/// solver, irregularity as on one rail (`rail`, with one wheel site per wheel: wheelset i's
/// left wheel at index 2i, its right wheel at 2i + 1, both at the wheelset's offset), plus
/// what only two rails have.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "camelCase", default)]
pub struct CompleteParameters {
    /// Everything one rail has; `rail.wheels.count` is twice the number of wheelsets.
    pub rail: Parameters,
    pub sleeper: Sleeper,
    pub wheelset: WheelsetParameters,
    /// Lateral semi-spacing a of the primary suspensions [m] (`suspension.lateralSemiSpacing`;
    /// default 1.0 m).
    pub lateral_semi_spacing: f64,
    /// Whether the rails carry the cross-level of SPEC §9 besides the vertical profile
    /// (`irregularity.crossLevel`; default true; nothing without a random irregularity).
    pub cross_level: bool,
    /// Slab track: the slab under both rails (`slab.width`, `slab.torsionalStiffness`).
    pub slab: SlabRoll,
    /// The whole coach on the four wheelsets when `rail.vehicle.model` is
    /// [`VehicleModel::Car`] (`vehicle.*`, SPEC §9): its bodies and secondary suspension. Its
    /// primary suspension, wheelset mass and primary lateral spacing are the complete track's
    /// own (`suspension.*`, `wheelset.mass`, `suspension.lateralSemiSpacing`; see
    /// [`Self::whole_coach`]), whatever this holds for them.
    pub coach: WholeCoachParameters,
}

/// What the slab under both rails adds to each rail's half slab (`slab.*`): its width and
/// torsion, which its roll needs.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "camelCase", default)]
pub struct SlabRoll {
    /// Slab width B [m] (`slab.width`; default 2.8 m, tracks/slab.toml's slab).
    pub width: f64,
    /// Slab torsional stiffness G J [N·m²] (`slab.torsionalStiffness`; default 3.33e8: the
    /// 2.8 m × 0.3 m slab of E = 34 GPa that gives tracks/slab.toml's bending stiffness, ν = 0.2,
    /// J = B t³/3 (1 − 0.63 t/B)).
    pub torsional_stiffness: f64,
}

impl Default for SlabRoll {
    fn default() -> Self {
        Self { width: 2.8, torsional_stiffness: 3.33e8 }
    }
}

impl Default for CompleteParameters {
    fn default() -> Self {
        Self::with_wheelsets(1)
    }
}

impl CompleteParameters {
    /// The defaults with `count` wheelsets (1 … 4) at the half track's default offsets of
    /// `count` wheels (0, 2.5, 19, 21.5 m), the paper's flat on wheelset 1's left wheel only,
    /// and a track proper long enough for them.
    pub fn with_wheelsets(count: usize) -> Self {
        let count = count.clamp(1, MAX_WHEELSETS);
        let mut rail = Parameters::with_wheels(count);
        let mut sites = rail.wheels.sites;
        let depth = Parameters::default().flat.depth;
        for i in 0..MAX_WHEELSETS {
            let site = if i < count { rail.wheels.sites[i] } else { Default::default() };
            sites[2 * i] = site;
            sites[2 * i + 1] = site;
            let flat = |left: bool| if i == 0 && left { depth } else { 0.0 };
            if i < count {
                sites[2 * i].flat_depth = Some(flat(true));
                sites[2 * i + 1].flat_depth = Some(flat(false));
            }
        }
        rail.wheels.sites = sites;
        rail.wheels.count = 2 * count as i32;
        Self {
            rail,
            sleeper: Sleeper::default(),
            wheelset: WheelsetParameters::default(),
            lateral_semi_spacing: 1.0,
            cross_level: true,
            slab: SlabRoll::default(),
            coach: WholeCoachParameters::default(),
        }
    }

    /// The whole coach as it rides on these wheelsets: [`Self::coach`]'s bodies and secondary
    /// suspension on the complete track's primary suspension (wheelset 1's left wheel's
    /// `suspension.*`), wheelset mass and primary lateral spacing.
    pub fn whole_coach(&self) -> WholeCoachParameters {
        let wheel = self.rail.wheel_values(0);
        WholeCoachParameters {
            primary_lateral_semi_spacing: self.lateral_semi_spacing,
            primary_stiffness: wheel.suspension_stiffness,
            primary_damping: wheel.suspension_damping,
            wheelset_mass: self.wheelset.mass,
            ..self.coach
        }
    }

    /// Number of wheelsets N.
    pub fn wheelset_count(&self) -> usize {
        (self.rail.wheel_count() / 2).max(1)
    }

    /// Half the distance between the rolling circles b [m].
    pub fn half_gauge(&self) -> f64 {
        HALF_GAUGE
    }

    /// The lever ρ = a/b of the primary suspensions on the wheelset [1].
    pub fn lever(&self) -> f64 {
        self.lateral_semi_spacing / HALF_GAUGE
    }

    /// The parameter set of one wheel per wheelset on one rail (the left wheels' sites), which
    /// the half track's checks and geometry take.
    pub fn one_wheel_per_wheelset(&self) -> Parameters {
        let mut p = self.rail;
        let n = self.wheelset_count();
        let mut sites = p.wheels.sites;
        for (i, site) in sites.iter_mut().enumerate() {
            *site = if i < n { self.rail.wheels.sites[2 * i] } else { Default::default() };
        }
        p.wheels.sites = sites;
        p.wheels.count = n as i32;
        // The whole coach's half on one rail: its geometry places the wheels.
        p.vehicle.car = self.coach.half_coach();
        p
    }

    /// The symmetric half's track: the rail's own, with a monoblock's half sleeper m_s/2 on each
    /// rail seat.
    pub fn symmetric_half(&self) -> Parameters {
        let mut p = self.rail;
        if self.sleeper.kind == SleeperType::Monoblock && p.track.support == TrackSupport::Discrete {
            p.block.mass = 0.5 * self.sleeper.mass;
        }
        p
    }

    /// The antisymmetric half's track and what it adds ([`RailTies`]): a bi-block's tie bar as a
    /// spring 2k_t from each block to the ground; a monoblock's roll as I_s/(2b²) on each rail
    /// seat; a slab's roll as its mass and bending times B²/(12b²) and its torsion as a string.
    pub fn antisymmetric_half(&self) -> (Parameters, RailTies) {
        let mut p = self.rail;
        let mut ties = RailTies::default();
        if p.track.support == TrackSupport::Slab {
            let r = self.slab.width * self.slab.width / (12.0 * HALF_GAUGE * HALF_GAUGE);
            p.slab.mass_per_length *= r;
            p.slab.bending_stiffness *= r;
            ties.slab_tension = self.slab.torsional_stiffness / (2.0 * HALF_GAUGE * HALF_GAUGE);
            return (p, ties);
        }
        match self.sleeper.kind {
            SleeperType::BiBlock => ties.seat_grounding = 2.0 * self.sleeper.tie_bar_stiffness,
            SleeperType::Monoblock => p.block.mass = self.sleeper.roll_inertia / (2.0 * HALF_GAUGE * HALF_GAUGE),
        }
        (p, ties)
    }

    /// Refuses a parameter set the complete track cannot compute, naming the parameter.
    pub fn validate(&self) -> Result<(), ParameterError> {
        let count = self.rail.wheels.count;
        if !(2..=MAX_WHEELS as i32).contains(&count) || count % 2 != 0 {
            return Err(ParameterError::OutOfRange {
                name: "wheelsets.count",
                value: f64::from(count) / 2.0,
                range: format!("[1, {MAX_WHEELSETS}]"),
            });
        }
        if self.rail.vehicle.model == VehicleModel::Car {
            self.whole_coach().validate()?;
            if self.wheelset_count() != COACH_WHEELSETS {
                return Err(ParameterError::Unsupported {
                    name: "vehicle.model",
                    value: 2.0,
                    reason: format!("the whole coach runs on {COACH_WHEELSETS} wheelsets; the parameter set has {}", self.wheelset_count()),
                });
            }
        }
        // The half track's checks on one wheel per wheelset: offsets, track length, flats (and
        // with the coach, the wheelsets where its bogies put them).
        self.one_wheel_per_wheelset().validate().map_err(|e| renamed(e, LEFT_FLAT_DEPTH_NAMES))?;
        let mut right = self.one_wheel_per_wheelset();
        for (i, name) in WHEELSET_OFFSET_NAMES.iter().enumerate().take(self.wheelset_count()) {
            right.wheels.sites[i] = self.rail.wheels.sites[2 * i + 1];
            if self.rail.wheels.sites[2 * i + 1].offset != self.rail.wheels.sites[2 * i].offset {
                return Err(ParameterError::Unsupported {
                    name,
                    value: self.rail.wheels.sites[2 * i + 1].offset,
                    reason: format!("wheelset {}'s right wheel runs beside its left one, at its offset", i + 1),
                });
            }
        }
        right.validate().map_err(|e| renamed(e, RIGHT_FLAT_DEPTH_NAMES))?;
        if self.rail.track.model != super::TrackModel::Discrete {
            return Err(ParameterError::Unsupported {
                name: "track.model",
                value: 2.0,
                reason: "the complete track is the discrete FE track (track.model = 1)".into(),
            });
        }
        non_negative("sleeper.tieBarStiffness", self.sleeper.tie_bar_stiffness)?;
        positive("sleeper.mass", self.sleeper.mass)?;
        positive("sleeper.rollInertia", self.sleeper.roll_inertia)?;
        positive("wheelset.mass", self.wheelset.mass)?;
        positive("wheelset.rollInertia", self.wheelset.roll_inertia)?;
        super::check("suspension.lateralSemiSpacing", self.lateral_semi_spacing, 0.05, 5.0, false)?;
        super::check("slab.width", self.slab.width, 2.0 * HALF_GAUGE, 20.0, false)?;
        non_negative("slab.torsionalStiffness", self.slab.torsional_stiffness)?;
        Ok(())
    }
}

const WHEELSET_OFFSET_NAMES: [&str; MAX_WHEELSETS] =
    ["wheelset[1].offset", "wheelset[2].offset", "wheelset[3].offset", "wheelset[4].offset"];
const LEFT_FLAT_DEPTH_NAMES: [&str; MAX_WHEELSETS] =
    ["wheelset[1].left.flat.depth", "wheelset[2].left.flat.depth", "wheelset[3].left.flat.depth", "wheelset[4].left.flat.depth"];
const RIGHT_FLAT_DEPTH_NAMES: [&str; MAX_WHEELSETS] =
    ["wheelset[1].right.flat.depth", "wheelset[2].right.flat.depth", "wheelset[3].right.flat.depth", "wheelset[4].right.flat.depth"];

/// A half-track check's error on one wheel per wheelset, in the complete track's names:
/// `wheel[i].offset` is `wheelset[i].offset`, `wheel[i].flat.depth` the side's `flat_depths[i]`.
fn renamed(e: ParameterError, flat_depths: [&'static str; MAX_WHEELSETS]) -> ParameterError {
    let rename = |name: &'static str| -> &'static str {
        let Some(rest) = name.strip_prefix("wheel[") else { return name };
        let Some((index, member)) = rest.split_once("].") else { return name };
        let Some(i) = index.parse::<usize>().ok().filter(|i| (1..=MAX_WHEELSETS).contains(i)) else { return name };
        match member {
            "offset" => WHEELSET_OFFSET_NAMES[i - 1],
            "flat.depth" => flat_depths[i - 1],
            _ => name,
        }
    };
    match e {
        ParameterError::OutOfRange { name, value, range } => {
            ParameterError::OutOfRange { name: rename(name), value, range: range.replace("wheel ", "wheelset ") }
        }
        ParameterError::Mesh { name, value, reason } => ParameterError::Mesh { name: rename(name), value, reason },
        ParameterError::Unsupported { name, value, reason } => {
            ParameterError::Unsupported { name: rename(name), value, reason: reason.replace("wheel ", "wheelset ") }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_defaults_are_valid_and_pair_the_wheels() {
        for n in 1..=MAX_WHEELSETS {
            let p = CompleteParameters::with_wheelsets(n);
            p.validate().unwrap();
            assert_eq!(p.wheelset_count(), n);
            assert_eq!(p.rail.wheel_values(0).flat.depth, 0.2e-3);
            assert_eq!(p.rail.wheel_values(1).flat.depth, 0.0);
            for i in 0..n {
                assert_eq!(p.rail.wheel_values(2 * i).offset, p.rail.wheel_values(2 * i + 1).offset);
            }
        }
    }

    #[test]
    fn a_monoblock_puts_half_its_mass_and_its_roll_on_the_rail_seats() {
        let mut p = CompleteParameters::default();
        p.sleeper.kind = SleeperType::Monoblock;
        p.sleeper.mass = 300.0;
        p.sleeper.roll_inertia = 90.0;
        assert_eq!(p.symmetric_half().block.mass, 150.0);
        let (a, ties) = p.antisymmetric_half();
        assert_eq!(a.block.mass, 90.0 / (2.0 * 0.75 * 0.75));
        assert_eq!(ties, RailTies::default());
        p.sleeper.kind = SleeperType::BiBlock;
        assert_eq!(p.antisymmetric_half().1.seat_grounding, 3.0e6);
        p.rail.track.support = TrackSupport::Slab;
        let (a, ties) = p.antisymmetric_half();
        let r = 2.8 * 2.8 / (12.0 * 0.5625);
        assert_eq!((a.slab.mass_per_length, ties.seat_grounding), (p.rail.slab.mass_per_length * r, 0.0));
        assert_eq!(ties.slab_tension, 3.33e8 / 1.125);
        assert_eq!(p.symmetric_half().block.mass, p.rail.block.mass);
    }

    #[test]
    fn unequal_offsets_in_a_wheelset_are_refused() {
        let mut p = CompleteParameters::with_wheelsets(2);
        p.rail.wheels.sites[3].offset += 0.1;
        assert!(p.validate().is_err());
        p = CompleteParameters::with_wheelsets(2);
        p.sleeper.roll_inertia = -1.0;
        assert!(p.validate().is_err());
    }
}
