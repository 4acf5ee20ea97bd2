//! Inputs the host drives during a run, and the outputs computed at every step.

use serde::{Deserialize, Serialize};

use crate::error::InputError;

/// Inputs, held constant over one communication interval.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "camelCase", default)]
pub struct Inputs {
    /// Train speed v [m/s], 0…150.
    pub speed: f64,
    /// Static wheel load Q on the rail, wheel weight included [N], ≥ 0.
    pub static_load: f64,
    /// Bogie vertical displacement z_b, downward positive [m].
    pub bogie_displacement: f64,
    /// Bogie vertical velocity ż_b, downward positive [m/s].
    pub bogie_velocity: f64,
    /// External irregularity r at the contact, positive = dip (material missing) [m].
    pub rail_irregularity: f64,
}

impl Default for Inputs {
    fn default() -> Self {
        Self { speed: 18.0, static_load: 61_128.6, bogie_displacement: 0.0, bogie_velocity: 0.0, rail_irregularity: 0.0 }
    }
}

/// Largest speed the model accepts [m/s].
pub const MAX_SPEED: f64 = 150.0;
/// Largest static load the model accepts [N] (far above any wheel load).
pub const MAX_STATIC_LOAD: f64 = 1.0e7;
/// Largest bogie displacement or irregularity magnitude accepted [m].
pub const MAX_DISPLACEMENT: f64 = 1.0;
/// Largest bogie velocity magnitude accepted [m/s].
pub const MAX_VELOCITY: f64 = 100.0;

impl Inputs {
    /// Refuses a non-finite or out-of-range input, naming it.
    pub fn validate(&self) -> Result<(), InputError> {
        let checks: [(&'static str, f64, f64, f64, &'static str); 5] = [
            ("speed", self.speed, 0.0, MAX_SPEED, "[0, 150] m/s"),
            ("staticLoad", self.static_load, 0.0, MAX_STATIC_LOAD, "[0, 1e7] N"),
            ("bogieDisplacement", self.bogie_displacement, -MAX_DISPLACEMENT, MAX_DISPLACEMENT, "[-1, 1] m"),
            ("bogieVelocity", self.bogie_velocity, -MAX_VELOCITY, MAX_VELOCITY, "[-100, 100] m/s"),
            ("railIrregularity", self.rail_irregularity, -MAX_DISPLACEMENT, MAX_DISPLACEMENT, "[-1, 1] m"),
        ];
        for (name, value, min, max, range) in checks {
            if !value.is_finite() || value < min || value > max {
                return Err(InputError::OutOfRange { name, value, range });
            }
        }
        Ok(())
    }
}

/// Everything the model reports after a step.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
#[serde(rename_all = "camelCase")]
pub struct Outputs {
    /// Vertical wheel–rail contact force F_c, compressive positive [N].
    pub contact_force: f64,
    /// Wheel displacement z_w, downward positive from the unloaded touching position [m].
    pub wheel_displacement: f64,
    /// Rail displacement under the wheel w_r(x_c), downward positive [m].
    pub rail_displacement: f64,
    /// Hertz deflection δ (negative while the wheel is in the air) [m].
    pub contact_deflection: f64,
    /// Wheel velocity ż_w, downward positive [m/s].
    pub wheel_velocity: f64,
    /// Force of suspension and static load on the wheel, P, downward positive [N].
    pub suspension_force: f64,
    /// Displacement of the block nearest the contact, downward positive [m].
    pub block_displacement: f64,
    /// Force from that block into the ground, k_b u_b + c_b u̇_b, compressive positive [N].
    pub ballast_force: f64,
    /// Irregularity seen at the contact now, ε + r [m].
    pub irregularity: f64,
    /// Rolled distance s = ∫ v dt [m].
    pub distance: f64,
    /// Whether the wheel has lost contact (F_c = 0).
    pub contact_lost: bool,
}
