//! Wheel flats: the rounded profile, the new (chord) flat and the wheel-centre trajectory.

mod common;

use std::f64::consts::PI;

use common::force_extremes;
use wheelrail::flat::WheelFlat;
use wheelrail::params::{FlatInput, FlatShape};
use wheelrail::{Integrator, Parameters};

fn flat(shape: FlatShape, input: FlatInput) -> (Parameters, WheelFlat) {
    let mut p = Parameters::default();
    p.flat.shape = shape;
    p.flat.input = input;
    let f = WheelFlat::new(&p);
    (p, f)
}

#[test]
fn rounded_flat_profile_and_recurrence() {
    let (p, f) = flat(FlatShape::Rounded, FlatInput::Profile);
    let (d, l, s0) = (p.flat.depth, p.flat.length, p.flat.start_distance);
    assert_eq!(f.profile(0.0), 0.0);
    assert!((f.profile(l / 2.0) - d).abs() < 1e-15);
    assert!(f.profile(l).abs() < 1e-15);
    assert!((f.profile(l / 4.0) - d / 2.0).abs() < 1e-15);
    let c = 2.0 * PI * p.wheel.radius;
    assert_eq!(f.irregularity(s0 - 1e-6), 0.0);
    for revolution in 0..3 {
        let s = s0 + revolution as f64 * c + l / 2.0;
        assert!((f.irregularity(s) - d).abs() < 1e-12, "revolution {revolution}");
        assert_eq!(f.irregularity(s + l), 0.0);
    }
}

#[test]
fn new_flat_is_the_chord_of_the_tread() {
    let (p, f) = flat(FlatShape::New, FlatInput::Profile);
    let (r, l) = (p.wheel.radius, p.flat.length);
    let alpha = (l / (2.0 * r)).asin();
    let depth = r * (1.0 - alpha.cos());
    assert!((f.depth() - depth).abs() < 1e-15 && (depth * 1e3 - 0.2004).abs() < 1e-4, "{depth}");
    // The chord l spans the arc 2Rα of the tread.
    let arc = f.extent();
    assert!((arc - 2.0 * r * alpha).abs() < 1e-15 && arc > l);
    assert!((f.profile(arc / 2.0) - depth).abs() < 1e-12);
    assert!(f.profile(0.0).abs() < 1e-15 && f.profile(arc).abs() < 1e-15);
    // Every tread point of the flat lies on one straight line: the chord at distance R cos α
    // from the centre.
    for i in 0..=20 {
        let u = arc * i as f64 / 20.0;
        let theta = (u - arc / 2.0) / r;
        let radius = r - f.profile(u);
        assert!((radius * theta.cos() - r * alpha.cos()).abs() < 1e-12, "u = {u}");
    }
}

#[test]
fn the_trajectory_bridges_the_flat() {
    let (p, f) = flat(FlatShape::Rounded, FlatInput::Trajectory);
    let l = p.flat.length;
    let deepest = (0..=1000).map(|i| f.trajectory_drop(l * i as f64 / 1000.0)).fold(0.0, f64::max);
    // Issue figure: 0.139 mm, not the flat's 0.2 mm.
    assert!((deepest * 1e3 - 0.139).abs() < 0.0015, "largest drop {} mm", deepest * 1e3);
    // The trajectory never goes below the profile's own depth and vanishes off the flat.
    for i in 0..=100 {
        let u = l * i as f64 / 100.0;
        assert!(f.trajectory_drop(u) <= f.profile(u) + 1e-12, "u = {u}");
    }
    assert_eq!(f.trajectory_drop(-1e-3), 0.0);
    assert_eq!(f.trajectory_drop(l + 1e-3), 0.0);
    // What the contact sees is the sampled trajectory.
    let s = p.flat.start_distance + l / 2.0;
    assert!((f.irregularity(s) - f.trajectory_drop(l / 2.0)).abs() < 1e-9);
}

fn peak(shape: FlatShape, input: FlatInput, dt: f64) -> f64 {
    let mut p = Parameters::default();
    p.flat.shape = shape;
    p.flat.input = input;
    p.solver.time_step = dt;
    force_extremes(&p, 0.02, Integrator::Auto).0
}

#[test]
fn trajectory_input_gives_a_smaller_impact_than_the_profile() {
    let profile = peak(FlatShape::Rounded, FlatInput::Profile, 1e-5);
    let trajectory = peak(FlatShape::Rounded, FlatInput::Trajectory, 1e-5);
    let new_flat = peak(FlatShape::New, FlatInput::Trajectory, 1e-5);
    eprintln!("peak at Δt = 10 µs: profile {profile:.0} N, trajectory {trajectory:.0} N, new flat (trajectory) {new_flat:.0} N");
    assert!(trajectory < profile, "{trajectory} vs {profile}");
    assert!(trajectory > 61_128.6, "the flat still loads the rail: {trajectory}");
    assert!(new_flat > 61_128.6);
}
