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
//!   m_s/2 in the symmetric half and I_s/(2b²) in the antisymmetric one.
//!
//! The wheelset splits the same way ([`WheelsetParameters`], [`crate::vehicle::wheelset`]): its
//! wheels at ±b, its primary suspensions at ±a, the lever ρ = a/b. Only the Hertz contacts,
//! which are nonlinear per wheel, couple the halves; they are solved together, all 2N at once,
//! in physical coordinates. The decomposition is exact (no approximation beyond the half
//! track's own), and it keeps every integrator of the half track serving both halves: the
//! antisymmetric modes are the antisymmetric half's modes.

use serde::{Deserialize, Serialize};

use super::{non_negative, positive, Parameters, TrackSupport, MAX_WHEELS};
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
        Self { rail, sleeper: Sleeper::default(), wheelset: WheelsetParameters::default(), lateral_semi_spacing: 1.0, cross_level: true }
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
        for i in 0..MAX_WHEELS {
            sites[i] = if i < n { self.rail.wheels.sites[2 * i] } else { Default::default() };
        }
        p.wheels.sites = sites;
        p.wheels.count = n as i32;
        p
    }

    /// The symmetric half's track: the rail's own, with a monoblock's half sleeper m_s/2 on each
    /// rail seat.
    pub fn symmetric_half(&self) -> Parameters {
        let mut p = self.rail;
        if self.sleeper.kind == SleeperType::Monoblock {
            p.block.mass = 0.5 * self.sleeper.mass;
        }
        p
    }

    /// The antisymmetric half's track and the spring from each block to the ground it adds
    /// [N/m]: a bi-block's tie bar as 2k_t; a monoblock's roll as I_s/(2b²) on each rail seat.
    pub fn antisymmetric_half(&self) -> (Parameters, f64) {
        let mut p = self.rail;
        match self.sleeper.kind {
            SleeperType::BiBlock => (p, 2.0 * self.sleeper.tie_bar_stiffness),
            SleeperType::Monoblock => {
                p.block.mass = self.sleeper.roll_inertia / (2.0 * HALF_GAUGE * HALF_GAUGE);
                (p, 0.0)
            }
        }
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
        // The half track's checks on one wheel per wheelset: offsets, track length, flats.
        self.one_wheel_per_wheelset().validate()?;
        let mut right = self.one_wheel_per_wheelset();
        for i in 0..self.wheelset_count() {
            right.wheels.sites[i] = self.rail.wheels.sites[2 * i + 1];
            if self.rail.wheels.sites[2 * i + 1].offset != self.rail.wheels.sites[2 * i].offset {
                return Err(ParameterError::Unsupported {
                    name: "wheelset[i].offset",
                    value: self.rail.wheels.sites[2 * i + 1].offset,
                    reason: format!("wheelset {}'s right wheel runs beside its left one, at its offset", i + 1),
                });
            }
        }
        right.validate()?;
        if self.rail.track.support == TrackSupport::Slab {
            return Err(ParameterError::Unsupported {
                name: "track.support",
                value: 2.0,
                reason:
                    "the complete track is built on discrete supports (bi-block or monoblock); slab track under two rails is not built yet"
                        .into(),
            });
        }
        if self.rail.track.model != super::TrackModel::Discrete {
            return Err(ParameterError::Unsupported {
                name: "track.model",
                value: 2.0,
                reason: "the complete track is the discrete FE track (track.model = 1)".into(),
            });
        }
        if self.rail.vehicle.model != super::VehicleModel::None {
            return Err(ParameterError::Unsupported {
                name: "vehicle.model",
                value: 2.0,
                reason: "the whole coach on the complete track runs as Coach.fmu co-simulated with WheelsetTrack.fmu; the built-in coach is not built yet".into(),
            });
        }
        non_negative("sleeper.tieBarStiffness", self.sleeper.tie_bar_stiffness)?;
        positive("sleeper.mass", self.sleeper.mass)?;
        positive("sleeper.rollInertia", self.sleeper.roll_inertia)?;
        positive("wheelset.mass", self.wheelset.mass)?;
        positive("wheelset.rollInertia", self.wheelset.roll_inertia)?;
        super::check("suspension.lateralSemiSpacing", self.lateral_semi_spacing, 0.05, 5.0, false)?;
        Ok(())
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
        let (a, k) = p.antisymmetric_half();
        assert_eq!(a.block.mass, 90.0 / (2.0 * 0.75 * 0.75));
        assert_eq!(k, 0.0);
        p.sleeper.kind = SleeperType::BiBlock;
        assert_eq!(p.antisymmetric_half().1, 3.0e6);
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
