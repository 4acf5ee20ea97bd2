//! Inputs the host drives during a run, and the outputs computed at every step.

use serde::{Deserialize, Serialize};

use crate::error::InputError;
use crate::params::MAX_WHEELS;

/// One wheel's inputs.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "camelCase", default)]
pub struct WheelInputs {
    /// Static wheel load Q on the rail, wheel weight included [N], ≥ 0.
    pub static_load: f64,
    /// Bogie vertical displacement z_b above this wheel, downward positive [m].
    pub bogie_displacement: f64,
    /// Bogie vertical velocity ż_b above this wheel, downward positive [m/s].
    pub bogie_velocity: f64,
    /// External irregularity r at this wheel's contact, positive = dip (material missing) [m].
    pub rail_irregularity: f64,
}

impl Default for WheelInputs {
    fn default() -> Self {
        Self { static_load: 61_128.6, bogie_displacement: 0.0, bogie_velocity: 0.0, rail_irregularity: 0.0 }
    }
}

/// Inputs, held constant over one communication interval.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "camelCase", default)]
pub struct Inputs {
    /// Train speed v [m/s], 0…150 (shared by every wheel).
    pub speed: f64,
    /// Each wheel's inputs (the first `wheels.count` are used).
    pub wheels: [WheelInputs; MAX_WHEELS],
}

impl Default for Inputs {
    fn default() -> Self {
        Self { speed: 18.0, wheels: [WheelInputs::default(); MAX_WHEELS] }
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
    /// The inputs a `fraction` (0 … 1) of the way from `self` to `end`, each linearly.
    pub fn lerp(&self, end: &Inputs, fraction: f64) -> Inputs {
        let at = |a: f64, b: f64| a + (b - a) * fraction;
        Inputs {
            speed: at(self.speed, end.speed),
            wheels: std::array::from_fn(|i| {
                let (a, b) = (&self.wheels[i], &end.wheels[i]);
                WheelInputs {
                    static_load: at(a.static_load, b.static_load),
                    bogie_displacement: at(a.bogie_displacement, b.bogie_displacement),
                    bogie_velocity: at(a.bogie_velocity, b.bogie_velocity),
                    rail_irregularity: at(a.rail_irregularity, b.rail_irregularity),
                }
            }),
        }
    }

    /// The default inputs at speed v [m/s].
    pub fn at_speed(speed: f64) -> Self {
        Self { speed, ..Self::default() }
    }

    /// Refuses a non-finite or out-of-range input of the first `count` wheels, naming it.
    pub fn validate(&self, count: usize) -> Result<(), InputError> {
        let speed = self.speed;
        if !speed.is_finite() || !(0.0..=MAX_SPEED).contains(&speed) {
            return Err(InputError::OutOfRange { name: "speed".into(), value: speed, range: "[0, 150] m/s" });
        }
        for (i, w) in self.wheels.iter().take(count.clamp(1, MAX_WHEELS)).enumerate() {
            let checks: [(&'static str, f64, f64, f64, &'static str); 4] = [
                ("staticLoad", w.static_load, 0.0, MAX_STATIC_LOAD, "[0, 1e7] N"),
                ("bogieDisplacement", w.bogie_displacement, -MAX_DISPLACEMENT, MAX_DISPLACEMENT, "[-1, 1] m"),
                ("bogieVelocity", w.bogie_velocity, -MAX_VELOCITY, MAX_VELOCITY, "[-100, 100] m/s"),
                ("railIrregularity", w.rail_irregularity, -MAX_DISPLACEMENT, MAX_DISPLACEMENT, "[-1, 1] m"),
            ];
            for (name, value, min, max, range) in checks {
                if !value.is_finite() || value < min || value > max {
                    let name = if count > 1 { format!("wheel[{}].{name}", i + 1) } else { name.to_string() };
                    return Err(InputError::OutOfRange { name, value, range });
                }
            }
        }
        Ok(())
    }
}

/// What the model reports of one wheel after a step.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
#[serde(rename_all = "camelCase")]
pub struct WheelOutputs {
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
    /// Whether the wheel has lost contact (F_c = 0).
    pub contact_lost: bool,
}

/// The car body's motion (SPEC §7.3; FMI `carBody.*`), from static equilibrium, downward
/// positive; 0 without a car (`vehicle.model = 1`).
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
#[serde(rename_all = "camelCase")]
pub struct CarBodyOutputs {
    /// Displacement z_car of the body centre [m].
    pub displacement: f64,
    /// Acceleration z̈_car of the body centre [m/s²].
    pub acceleration: f64,
    /// Pitch θ_car, positive when the rear goes down [rad].
    pub pitch: f64,
    /// Roll φ_car, positive when the left side goes down [rad] (the whole coach on two rails;
    /// 0 on one).
    #[serde(default)]
    pub roll: f64,
    /// Roll acceleration φ̈_car [rad/s²] (the whole coach on two rails; 0 on one).
    #[serde(default)]
    pub roll_acceleration: f64,
}

/// A bogie frame's motion (FMI `bogie[j].*`), from static equilibrium, downward positive;
/// 0 without a car.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
#[serde(rename_all = "camelCase")]
pub struct BogieOutputs {
    /// Bounce z_bogie of the frame's centre [m].
    pub displacement: f64,
    /// Pitch θ_bogie, positive when the rear goes down [rad].
    pub pitch: f64,
    /// Roll φ_bogie, positive when the left side goes down [rad] (the whole coach on two rails;
    /// 0 on one).
    #[serde(default)]
    pub roll: f64,
}

/// Everything the model reports after a step.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
#[serde(rename_all = "camelCase")]
pub struct Outputs {
    /// Rolled distance of wheel 1, s = ∫ v dt [m].
    pub distance: f64,
    /// Each wheel's outputs (the first `wheels.count` are meaningful).
    pub wheels: [WheelOutputs; MAX_WHEELS],
    /// The car body (0 unless `vehicle.model = 2`).
    pub car_body: CarBodyOutputs,
    /// The two bogie frames, bogie 1 (wheels 1, 2) first (0 unless `vehicle.model = 2`).
    pub bogies: [BogieOutputs; 2],
    /// The total force the track passes into the ground (SPEC §8.2) [N].
    #[serde(default)]
    pub ground_force: f64,
}

/// A one-wheel run reads and writes its wheel's inputs directly (`inputs.static_load`):
/// [`Inputs`] dereferences to wheel 1's.
impl std::ops::Deref for Inputs {
    type Target = WheelInputs;
    fn deref(&self) -> &WheelInputs {
        &self.wheels[0]
    }
}

impl std::ops::DerefMut for Inputs {
    fn deref_mut(&mut self) -> &mut WheelInputs {
        &mut self.wheels[0]
    }
}

/// A one-wheel run reads its wheel's outputs directly (`outputs.contact_force`): [`Outputs`]
/// dereferences to wheel 1's.
impl std::ops::Deref for Outputs {
    type Target = WheelOutputs;
    fn deref(&self) -> &WheelOutputs {
        &self.wheels[0]
    }
}
