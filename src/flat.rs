//! Wheel irregularities: the wheel flat, as the depth ε(u) [m] of material missing from the
//! tread at arc length u [m] past the flat's leading edge.

use std::f64::consts::PI;

use crate::params::{FlatInput, FlatShape, Parameters};

/// A wheel flat that comes round once per revolution.
#[derive(Debug, Clone)]
pub struct WheelFlat {
    shape: FlatShape,
    /// Depth d [m] (for the new flat, R(1 − cos α) with sin α = l/(2R)).
    depth: f64,
    /// Arc length of tread the flat takes [m]: l for the rounded flat, 2Rα (a little more
    /// than its chord l) for the new flat.
    length: f64,
    /// Chord length l of the flat (its `flat.length`) [m].
    chord: f64,
    /// Wheel radius R [m].
    radius: f64,
    /// Rolled distance s₀ of the first passage [m].
    start_distance: f64,
    /// Wheel-centre trajectory over the flat, when `flat.input` asks for it.
    trajectory: Option<Trajectory>,
}

#[derive(Debug, Clone)]
struct Trajectory {
    /// Sample spacing [m] from u = 0.
    step: f64,
    /// Drop of the wheel centre at each sample [m].
    drop: Vec<f64>,
}

impl WheelFlat {
    /// The flat of a (validated) parameter set.
    pub fn new(p: &Parameters) -> Self {
        let radius = p.wheel.radius;
        let length = p.flat.length;
        let depth = match p.flat.shape {
            FlatShape::Rounded => p.flat.depth,
            FlatShape::New => {
                let alpha = (length / (2.0 * radius)).asin();
                radius * (1.0 - alpha.cos())
            }
        };
        let extent = match p.flat.shape {
            FlatShape::Rounded => length,
            FlatShape::New => 2.0 * radius * (length / (2.0 * radius)).asin(),
        };
        let mut flat = Self {
            shape: p.flat.shape,
            depth,
            length: extent,
            chord: length,
            radius,
            start_distance: p.flat.start_distance,
            trajectory: None,
        };
        if p.flat.input == FlatInput::Trajectory && depth > 0.0 {
            flat.trajectory = Some(flat.build_trajectory());
        }
        flat
    }

    /// Depth d of the flat [m].
    pub fn depth(&self) -> f64 {
        self.depth
    }

    /// Wheel circumference 2πR [m].
    #[inline]
    pub fn circumference(&self) -> f64 {
        2.0 * PI * self.radius
    }

    /// Arc length of tread the flat takes [m].
    pub fn extent(&self) -> f64 {
        self.length
    }

    /// Profile depth ε(u) [m] at arc length u past the leading edge, inside the flat's extent;
    /// 0 outside.
    #[inline]
    pub fn profile(&self, u: f64) -> f64 {
        if !(0.0..=self.length).contains(&u) || self.depth == 0.0 {
            return 0.0;
        }
        match self.shape {
            FlatShape::Rounded => 0.5 * self.depth * (1.0 - (2.0 * PI * u / self.length).cos()),
            FlatShape::New => {
                // Chord across the circle: the tread point at angle θ from the flat's middle
                // lies at radius R cos α / cos θ on the chord; depth is R minus that.
                let alpha = (self.chord / (2.0 * self.radius)).asin();
                let theta = (u - 0.5 * self.length) / self.radius;
                let theta = theta.clamp(-alpha, alpha);
                self.radius - self.radius * alpha.cos() / theta.cos()
            }
        }
    }

    /// Arc length past the leading edge at rolled distance s [m]: (s − s₀) mod 2πR, or None
    /// before the first passage.
    #[inline]
    pub fn phase(&self, distance: f64) -> Option<f64> {
        if distance < self.start_distance {
            return None;
        }
        Some((distance - self.start_distance).rem_euclid(self.circumference()))
    }

    /// What the contact sees at rolled distance s [m]: the profile or the trajectory drop [m].
    #[inline]
    pub fn irregularity(&self, distance: f64) -> f64 {
        // (A round wheel: the phase's remainder, a software division, is not needed.)
        if self.depth == 0.0 {
            return 0.0;
        }
        let Some(u) = self.phase(distance) else { return 0.0 };
        match &self.trajectory {
            None => self.profile(u),
            Some(t) => t.sample(u),
        }
    }

    /// Wheel-centre drop when rolling on a rigid rail with the contact at arc length u:
    /// ε_traj(u) = R − max_{u'} (R − ε(u'))·cos((u' − u)/R) [m]. Off the flat the round tread
    /// at u' = u gives the maximum R, so the drop is 0 there; on it the candidates are the two
    /// round edges u' = 0 and u' = l and the flat's own points (sampled finely).
    pub fn trajectory_drop(&self, u: f64) -> f64 {
        if u <= 0.0 || u >= self.length || self.depth == 0.0 {
            return 0.0;
        }
        let r = self.radius;
        let mut best = (r * (u / r).cos()).max(r * ((self.length - u) / r).cos());
        for i in 0..=TRAJECTORY_SEARCH_POINTS {
            let up = self.length * i as f64 / TRAJECTORY_SEARCH_POINTS as f64;
            best = best.max((r - self.profile(up)) * ((up - u) / r).cos());
        }
        r - best
    }

    fn build_trajectory(&self) -> Trajectory {
        let step = self.length / TRAJECTORY_SAMPLES as f64;
        let drop = (0..=TRAJECTORY_SAMPLES).map(|i| self.trajectory_drop(i as f64 * step)).collect();
        Trajectory { step, drop }
    }
}

/// Points of the search over u' in the trajectory's maximum (spacing l/4000: for the paper's
/// flat 6 µm, an error in the drop of order 1e-10 m).
const TRAJECTORY_SEARCH_POINTS: usize = 4000;
/// Samples of the precomputed trajectory over the flat (linear interpolation in between).
const TRAJECTORY_SAMPLES: usize = 1000;

impl Trajectory {
    fn sample(&self, u: f64) -> f64 {
        let x = u / self.step;
        if x <= 0.0 || x >= (self.drop.len() - 1) as f64 {
            return 0.0;
        }
        let i = x.floor() as usize;
        let t = x - i as f64;
        self.drop[i] * (1.0 - t) + self.drop[i + 1] * t
    }
}
