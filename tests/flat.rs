//! Wheel flats: the rounded profile, the new (chord) flat and the wheel-centre trajectory; the
//! time step that fits a flat (SPEC §10).

mod common;

use std::f64::consts::PI;

use common::force_extremes;
use wheelrail::flat::{check_flat_time_step, check_time_step, CoarseTimeStep, WheelFlat, MIN_STEPS_ACROSS_FLAT};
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

// A time step that fits the flat (SPEC §10): the flat must span MIN_STEPS_ACROSS_FLAT steps.

/// The paper's flat (25 mm, rounded) at speed v [m/s] and the paper's Δt = 0.1 ms.
fn paper_check(speed: f64) -> Option<CoarseTimeStep> {
    let p = Parameters::default();
    check_time_step(&p, speed, p.solver.time_step)
}

#[test]
fn the_paper_flat_spans_14_steps_at_18_m_s_and_8_at_30() {
    let p = Parameters::default();
    let (l, dt) = (p.flat.length, p.solver.time_step);
    let flat = WheelFlat::new(&p);
    for speed in [18.0, 30.0] {
        let closed_form = l / (speed * dt);
        assert!((flat.steps_across(speed, dt) - closed_form).abs() < 1e-12, "{speed} m/s");
    }
    assert!((flat.steps_across(18.0, dt) - 13.889).abs() < 1e-3);
    assert_eq!(MIN_STEPS_ACROSS_FLAT, 12.0);
    // The paper case is resolved; 30 m/s is not, and the step that fits is l / (12 v).
    assert_eq!(paper_check(18.0), None);
    let coarse = paper_check(30.0).expect("8.3 steps at 30 m/s");
    assert_eq!(coarse.wheel, None);
    assert_eq!((coarse.speed, coarse.time_step), (30.0, dt));
    assert!((coarse.steps_across - 25.0 / 3.0).abs() < 1e-12, "{}", coarse.steps_across);
    assert!((coarse.fitting_step - l / (12.0 * 30.0)).abs() < 1e-18, "{}", coarse.fitting_step);
    assert_eq!(coarse.to_string(), "wheel flat spans 8.3 time steps at 30 m/s (fewer than 12): set solver.timeStep ≤ 6.94e-5 s");
    // The flat's own check is the parameter set's for one wheel.
    assert_eq!(check_flat_time_step(&flat, 30.0, dt), Some(coarse));
}

#[test]
fn the_warning_starts_below_12_steps_and_its_step_fits() {
    let p = Parameters::default();
    let l = p.flat.length;
    for speed in [10.0, 18.0, 27.5, 30.0, 40.0, 150.0] {
        let fitting = l / (MIN_STEPS_ACROSS_FLAT * speed);
        assert_eq!(check_time_step(&p, speed, fitting * 0.999), None, "{speed} m/s, just inside");
        let coarse = check_time_step(&p, speed, fitting * 1.001).unwrap_or_else(|| panic!("{speed} m/s, just outside"));
        assert!((coarse.fitting_step - fitting).abs() <= 1e-15 * fitting);
        assert!(coarse.steps_across < MIN_STEPS_ACROSS_FLAT && coarse.steps_across > 11.98);
        // The step the warning advises (rounded down to three digits) is not warned of.
        let text = coarse.to_string();
        let advised: f64 = text.rsplit("≤ ").next().unwrap().trim_end_matches(" s").parse().unwrap();
        assert!(advised <= fitting && advised > 0.99 * fitting, "{text}");
        assert_eq!(check_time_step(&p, speed, advised), None, "{text}");
    }
    // The threshold in speed at the paper's Δt: l / (12 Δt) = 20.83 m/s.
    let threshold = l / (MIN_STEPS_ACROSS_FLAT * p.solver.time_step);
    assert_eq!(paper_check(threshold * 0.999), None);
    assert!(paper_check(threshold * 1.001).is_some());
}

#[test]
fn no_flat_or_no_speed_is_no_warning() {
    let mut p = Parameters::default();
    assert_eq!(check_time_step(&p, 0.0, 1e-4), None, "standing still");
    assert_eq!(check_time_step(&p, f64::NAN, 1e-4), None);
    assert_eq!(check_time_step(&p, 30.0, 0.0), None);
    p.flat.depth = 0.0;
    assert_eq!(check_time_step(&p, 30.0, 1e-4), None, "a round wheel");
    assert_eq!(check_flat_time_step(&WheelFlat::new(&p), 30.0, 1e-4), None);
    // The new flat's depth follows from its length (flat.depth unused), and it takes the arc
    // 2Rα, a little more than its chord.
    p.flat.shape = FlatShape::New;
    let flat = WheelFlat::new(&p);
    let coarse = check_time_step(&p, 30.0, 1e-4).expect("the new flat is a flat");
    assert!((coarse.steps_across - flat.extent() / (30.0 * 1e-4)).abs() < 1e-12);
    assert!(coarse.steps_across > 25.0 / 3.0);
}

#[test]
fn every_wheel_s_own_flat_is_checked() {
    let mut p = Parameters::with_wheels(4);
    // The paper's flat on wheel 1 only (the coach side's defaults).
    let coarse = check_time_step(&p, 30.0, 1e-4).expect("wheel 1's flat");
    assert_eq!(coarse.wheel, Some(1));
    assert!(coarse.to_string().starts_with("the flat of wheel[1] spans 8.3 time steps at 30 m/s"), "{coarse}");
    assert_eq!(check_time_step(&p, 18.0, 1e-4), None);
    // A flat on wheel 3 alone, of its own depth.
    p.wheels.sites[0].flat_depth = Some(0.0);
    assert_eq!(check_time_step(&p, 30.0, 1e-4), None, "every wheel round");
    p.wheels.sites[2].flat_depth = Some(0.1e-3);
    assert_eq!(check_time_step(&p, 30.0, 1e-4).map(|c| c.wheel), Some(Some(3)));
    // Flats on wheels 2 and 3 (one length, so the same steps): the first is named.
    p.wheels.sites[1].flat_depth = Some(0.3e-3);
    assert_eq!(check_time_step(&p, 30.0, 1e-4).map(|c| c.wheel), Some(Some(2)));
    // A wheel without its own depth has the shared flat.depth.
    let mut p = Parameters::with_wheels(2);
    p.wheels.sites[0].flat_depth = Some(0.0);
    p.wheels.sites[1].flat_depth = None;
    assert_eq!(check_time_step(&p, 30.0, 1e-4).map(|c| c.wheel), Some(Some(2)));
}
