//! The whole coach's parameters (SPEC §9): its bodies, secondary and primary suspensions and
//! wheelsets, the geometry of its eight bogie points ([`crate::vehicle::coach`] for the bodies
//! they build and the conventions).

use serde::{Deserialize, Serialize};

use super::vehicle::{VehicleParameters, BOGIE_OF_WHEEL};
use super::{non_negative, positive};
use crate::error::ParameterError;

/// Number of wheelsets.
pub const WHEELSETS: usize = 4;
/// Number of wheels (bogie points): two per wheelset, index 2i + side (0 left, 1 right).
pub const COACH_WHEELS: usize = 2 * WHEELSETS;
/// Index of the left side (y = +a) in a wheelset's pair of wheels.
pub const LEFT: usize = 0;
/// Index of the right side (y = −a).
pub const RIGHT: usize = 1;

/// The whole coach's parameters (SPEC §9 defaults; FMI names `vehicle.*`, `suspension.*`,
/// `wheelset.mass`; serde keys the camelCase field names).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "camelCase", default)]
pub struct WholeCoachParameters {
    /// Car body mass m_c [kg]. `vehicle.carBodyMass`, default 41 762 kg.
    pub car_body_mass: f64,
    /// Car body pitch inertia J_c [kg·m²]. `vehicle.carBodyPitchInertia`, default 2.0 × 10⁶.
    pub car_body_pitch_inertia: f64,
    /// Car body roll inertia I_c [kg·m²]. `vehicle.carBodyRollInertia`, default 74 130 (see
    /// the module doc: scaled from the Manchester benchmark, unconfirmed).
    pub car_body_roll_inertia: f64,
    /// Bogie frame mass m_b [kg], each. `vehicle.bogieMass`, default 2 800 kg.
    pub bogie_mass: f64,
    /// Bogie frame pitch inertia J_b [kg·m²]. `vehicle.bogiePitchInertia`, default 2 800.
    pub bogie_pitch_inertia: f64,
    /// Bogie frame roll inertia I_b [kg·m²]. `vehicle.bogieRollInertia`, default 1 844.
    pub bogie_roll_inertia: f64,
    /// Secondary stiffness k_s [N/m] at each bogie side. `vehicle.secondaryStiffness`,
    /// default 0.41 MN/m.
    pub secondary_stiffness: f64,
    /// Secondary damping c_s [N·s/m] at each bogie side. `vehicle.secondaryDamping`,
    /// default 26 kN·s/m.
    pub secondary_damping: f64,
    /// Lateral semi-spacing s [m] of the secondary suspensions. `vehicle.secondaryLateralSemiSpacing`,
    /// default 1.0 m.
    pub secondary_lateral_semi_spacing: f64,
    /// Bogie centre spacing L [m]. `vehicle.bogieSpacing`, default 19 m.
    pub bogie_spacing: f64,
    /// Wheelbase b [m]. `vehicle.wheelbase`, default 2.5 m.
    pub wheelbase: f64,
    /// Gravitational acceleration g [m/s²]. `vehicle.gravity`, default 9.81.
    pub gravity: f64,
    /// Lateral semi-spacing a [m] of the primary suspensions. `suspension.lateralSemiSpacing`,
    /// default 1.0 m.
    pub primary_lateral_semi_spacing: f64,
    /// Primary stiffness k_r [N/m] per side (the paper's). `suspension.stiffness`, default 2.21 MN/m.
    pub primary_stiffness: f64,
    /// Primary damping c_r [N·s/m] per side (the paper's). `suspension.damping`, default 165.96 kN·s/m.
    pub primary_damping: f64,
    /// Wheelset mass [kg] (both wheels). `wheelset.mass`, default 2 × 311 kg.
    pub wheelset_mass: f64,
}

impl Default for WholeCoachParameters {
    fn default() -> Self {
        Self {
            car_body_mass: 41_762.0,
            car_body_pitch_inertia: 2.0e6,
            car_body_roll_inertia: 74_130.0,
            bogie_mass: 2_800.0,
            bogie_pitch_inertia: 2_800.0,
            bogie_roll_inertia: 1_844.0,
            secondary_stiffness: 0.41e6,
            secondary_damping: 26.0e3,
            secondary_lateral_semi_spacing: 1.0,
            bogie_spacing: 19.0,
            wheelbase: 2.5,
            gravity: 9.81,
            primary_lateral_semi_spacing: 1.0,
            primary_stiffness: 2.21e6,
            primary_damping: 165.96e3,
            wheelset_mass: 2.0 * 311.0,
        }
    }
}

impl WholeCoachParameters {
    /// The half coach (one rail's share, SPEC §7.3) of this coach: masses, inertias and the
    /// secondary per bogie halved (exactly, in floating point), the geometry the same.
    pub fn half_coach(&self) -> VehicleParameters {
        VehicleParameters {
            car_body_mass: 0.5 * self.car_body_mass,
            car_body_pitch_inertia: 0.5 * self.car_body_pitch_inertia,
            bogie_mass: 0.5 * self.bogie_mass,
            bogie_pitch_inertia: 0.5 * self.bogie_pitch_inertia,
            secondary_stiffness: self.secondary_stiffness,
            secondary_damping: self.secondary_damping,
            bogie_spacing: self.bogie_spacing,
            wheelbase: self.wheelbase,
            gravity: self.gravity,
        }
    }

    /// Refuses a parameter set the coach cannot compute, naming the first bad value: those of
    /// the half coach ([`VehicleParameters::validate`], the same names), then
    /// `vehicle.carBodyRollInertia`, `vehicle.bogieRollInertia`,
    /// `vehicle.secondaryLateralSemiSpacing`, `suspension.lateralSemiSpacing` (positive),
    /// `suspension.stiffness` (positive), `suspension.damping` (non-negative), `wheelset.mass`
    /// (positive).
    pub fn validate(&self) -> Result<(), ParameterError> {
        positive("vehicle.carBodyMass", self.car_body_mass)?;
        positive("vehicle.carBodyPitchInertia", self.car_body_pitch_inertia)?;
        positive("vehicle.carBodyRollInertia", self.car_body_roll_inertia)?;
        positive("vehicle.bogieMass", self.bogie_mass)?;
        positive("vehicle.bogiePitchInertia", self.bogie_pitch_inertia)?;
        positive("vehicle.bogieRollInertia", self.bogie_roll_inertia)?;
        self.half_coach().validate()?;
        positive("vehicle.secondaryLateralSemiSpacing", self.secondary_lateral_semi_spacing)?;
        positive("suspension.lateralSemiSpacing", self.primary_lateral_semi_spacing)?;
        positive("suspension.stiffness", self.primary_stiffness)?;
        non_negative("suspension.damping", self.primary_damping)?;
        positive("wheelset.mass", self.wheelset_mass)?;
        Ok(())
    }

    /// Lateral position y [m] of each bogie point, k = 2i + side: +a left, −a right.
    pub fn wheel_lateral_positions(&self) -> [f64; COACH_WHEELS] {
        let a = self.primary_lateral_semi_spacing;
        std::array::from_fn(|k| if k % 2 == LEFT { a } else { -a })
    }

    /// Distance λ [m] of each bogie point behind its bogie's centre (the half coach's wheels').
    pub fn wheel_longitudinal_positions(&self) -> [f64; COACH_WHEELS] {
        let half = self.half_coach().wheel_positions();
        std::array::from_fn(|k| half[k / 2])
    }

    /// The bogie (0, 1) carrying bogie point k.
    pub fn bogie_of_wheel(k: usize) -> usize {
        BOGIE_OF_WHEEL[k / 2]
    }
}
