//! Wheel irregularities: the wheel flat, as the depth ε(u) [m] of material missing from the
//! tread at arc length u [m] past the flat's leading edge; and whether a time step is short
//! enough to follow it ([`check_time_step`], SPEC §10).

use std::f64::consts::PI;
use std::fmt;

use crate::params::{Flat, FlatInput, FlatShape, Parameters};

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
        let mut flat = Self {
            shape: p.flat.shape,
            depth: depth_of(&p.flat, radius),
            length: extent_of(&p.flat, radius),
            chord: p.flat.length,
            radius,
            start_distance: p.flat.start_distance,
            trajectory: None,
        };
        if p.flat.input == FlatInput::Trajectory && flat.depth > 0.0 {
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

    /// Time steps Δt [s] the flat takes to pass the contact at speed v [m/s]: extent / (v Δt)
    /// [1] (infinite at v = 0).
    pub fn steps_across(&self, speed: f64, time_step: f64) -> f64 {
        self.length / (speed * time_step)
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

/// Depth d of a wheel flat on a wheel of radius R [m]: `flat.depth` for the rounded flat,
/// R(1 − cos α) with sin α = l/(2R) for the new flat (its depth follows from its length).
fn depth_of(flat: &Flat, radius: f64) -> f64 {
    match flat.shape {
        FlatShape::Rounded => flat.depth,
        FlatShape::New => radius * (1.0 - (flat.length / (2.0 * radius)).asin().cos()),
    }
}

/// Arc length of tread a wheel flat takes on a wheel of radius R [m]: l for the rounded flat,
/// 2Rα with sin α = l/(2R) for the new flat.
fn extent_of(flat: &Flat, radius: f64) -> f64 {
    match flat.shape {
        FlatShape::Rounded => flat.length,
        FlatShape::New => 2.0 * radius * (flat.length / (2.0 * radius)).asin(),
    }
}

/// Fewest time steps a wheel flat may take to pass the contact [1] (SPEC §10): Δt ≤ l / (12 v).
/// With 12 or more, the paper case's contact force stays within 3.1 % of Q rms of the Δt → 0
/// solution over the impact and its ringing, its peak within 3.5 %; with fewer, 4.7 to 10.5 %
/// of Q rms and the peak up to 34 % off (10 … 40 m/s, `cargo run --release --example
/// time_step`, docs/time-step.md). The paper's Δt = 0.1 ms gives 13.9 at 18 m/s, 8.3 at 30 m/s.
pub const MIN_STEPS_ACROSS_FLAT: f64 = 12.0;

/// A time step too long for a wheel flat at the current speed: the flat passes the contact in
/// fewer than [`MIN_STEPS_ACROSS_FLAT`] steps. Its `Display` is the warning for users.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CoarseTimeStep {
    /// The wheel whose flat it is, from 1 as in `wheel[i].flat.depth`; None for one wheel.
    pub wheel: Option<usize>,
    /// Speed v [m/s].
    pub speed: f64,
    /// The time step Δt checked [s].
    pub time_step: f64,
    /// Time steps the flat spans, extent / (v Δt) [1], fewer than [`MIN_STEPS_ACROSS_FLAT`].
    pub steps_across: f64,
    /// Largest time step that fits, extent / (12 v) [s].
    pub fitting_step: f64,
}

impl fmt::Display for CoarseTimeStep {
    /// "wheel flat spans 8.3 time steps at 30 m/s (fewer than 12): set solver.timeStep ≤
    /// 6.94e-5 s". The step is rounded down to three digits, so that the value written fits.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let flat = match self.wheel {
            Some(i) => format!("the flat of wheel[{i}]"),
            None => "wheel flat".to_string(),
        };
        let speed = (self.speed * 100.0).round() / 100.0;
        let exponent = self.fitting_step.log10().floor();
        let scale = 10f64.powf(exponent - 2.0);
        let fitting = (self.fitting_step / scale).floor() * scale;
        write!(
            f,
            "{flat} spans {:.1} time steps at {speed} m/s (fewer than {MIN_STEPS_ACROSS_FLAT}): set solver.timeStep ≤ {fitting:.2e} s",
            self.steps_across
        )
    }
}

/// Whether time step Δt [s] is too long for `flat` at speed v [m/s]: the shortfall when the
/// flat spans fewer than [`MIN_STEPS_ACROSS_FLAT`] steps, None when it spans enough, when
/// there is no flat (depth 0) or the wheel stands (v = 0).
pub fn check_flat_time_step(flat: &WheelFlat, speed: f64, time_step: f64) -> Option<CoarseTimeStep> {
    shortfall(flat.depth, flat.length, speed, time_step, None)
}

/// Whether time step Δt [s] is too long for any wheel's flat of `params` at speed v [m/s]
/// (every wheel runs at v): the worst shortfall (fewest steps; the first such wheel on a tie),
/// None when every flat spans [`MIN_STEPS_ACROSS_FLAT`] steps or more, when no wheel has a flat
/// or at v = 0. Each wheel's flat is its own (`wheel[i].flat.depth`, else `flat.depth`; the new
/// flat's depth follows from its length).
///
/// Δt is the internal step the run takes: `solver.timeStep`, or less when the communication
/// step is shorter ([`crate::Simulation::substeps`]). Cheap (no allocation, a few flops per
/// wheel): for a host after initialization and after every step whose speed changed.
pub fn check_time_step(params: &Parameters, speed: f64, time_step: f64) -> Option<CoarseTimeStep> {
    let radius = params.wheel.radius;
    let several = params.wheel_count() > 1;
    let mut worst: Option<CoarseTimeStep> = None;
    for i in 0..params.wheel_count() {
        let flat = params.wheel_values(i).flat;
        let wheel = several.then_some(i + 1);
        if let Some(found) = shortfall(depth_of(&flat, radius), extent_of(&flat, radius), speed, time_step, wheel) {
            if worst.is_none_or(|w| found.steps_across < w.steps_across) {
                worst = Some(found);
            }
        }
    }
    worst
}

/// The shortfall of a flat of depth d [m] and extent [m] at v [m/s] and Δt [s].
fn shortfall(depth: f64, extent: f64, speed: f64, time_step: f64, wheel: Option<usize>) -> Option<CoarseTimeStep> {
    // (Written so that NaN and non-positive values give None.)
    if !(depth > 0.0 && extent > 0.0 && speed > 0.0 && time_step > 0.0) {
        return None;
    }
    let steps_across = extent / (speed * time_step);
    (steps_across < MIN_STEPS_ACROSS_FLAT).then(|| CoarseTimeStep {
        wheel,
        speed,
        time_step,
        steps_across,
        fitting_step: extent / (MIN_STEPS_ACROSS_FLAT * speed),
    })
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
