//! The whole coach's bodies (SPEC §9, `src/vehicle/coach.rs`): symmetry, rigid motions, the
//! bogie points, statics, rest, the left–right symmetric case against the half coach, and the
//! static twist against the closed form of the bogie's roll stiffness.
//!
//! The measured figures print with `cargo test --release --test coach_bodies -- --nocapture`.

use wheelrail::error::ParameterError;
use wheelrail::vehicle::coach::{
    bogie_roll_stiffness, static_wheel_loads, CoachBodies, CoachVector, WholeCoachBodies, WholeCoachParameters, BOGIE, BOUNCE, CAR,
    COACH_DOFS, COACH_WHEELS, LEFT, PITCH, RIGHT, ROLL,
};
use wheelrail::vehicle::{VehicleBodies, VehicleParameters, AVERAGE_ACCELERATION, BODY_DOFS, BOGIE_PITCH, CAR_BOUNCE, CAR_PITCH};

fn bodies() -> CoachBodies {
    CoachBodies::new(&WholeCoachParameters::default()).unwrap()
}

#[test]
fn mass_damping_and_stiffness_are_symmetric() {
    let b = bodies();
    for (name, m) in [("M", &b.mass), ("C", &b.damping), ("K", &b.stiffness)] {
        assert_eq!(*m, m.transpose(), "{name} not symmetric");
        assert!(m.iter().any(|v| *v != 0.0), "{name} empty");
    }
    // The roll DOFs are coupled by the secondary: K's car roll – bogie roll entry is −2 k_s s².
    assert_eq!(b.stiffness[(CAR + ROLL, BOGIE[0] + ROLL)], -2.0 * 0.41e6);
}

#[test]
fn rigid_motions_stretch_no_secondary_spring() {
    let p = WholeCoachParameters::default();
    let b = bodies();
    let half_spacing = 0.5 * p.bogie_spacing;
    // Whole-coach bounce.
    let mut bounce = CoachVector::zeros();
    for body in [CAR, BOGIE[0], BOGIE[1]] {
        bounce[body + BOUNCE] = 1e-3;
    }
    // Pitch as one body: the bogie centres at ∓L/2 move ∓(L/2)θ and pitch with it.
    let theta = 1e-3;
    let mut pitch = CoachVector::zeros();
    pitch[CAR + PITCH] = theta;
    for (j, body) in BOGIE.into_iter().enumerate() {
        pitch[body + BOUNCE] = [-half_spacing, half_spacing][j] * theta;
        pitch[body + PITCH] = theta;
    }
    // Roll as one body (about the axis through the body centres).
    let mut roll = CoachVector::zeros();
    for body in [CAR, BOGIE[0], BOGIE[1]] {
        roll[body + ROLL] = 1e-3;
    }
    for (name, x) in [("bounce", bounce), ("pitch", pitch), ("roll", roll)] {
        let force = b.stiffness * x;
        let damping = b.damping * x;
        assert!(force.amax() <= 1e-9, "{name}: K x = {force}");
        assert!(damping.amax() <= 1e-9, "{name}: C x = {damping}");
    }
    // A relative motion does stretch them: the car roll alone.
    let mut car_roll = CoachVector::zeros();
    car_roll[CAR + ROLL] = 1e-3;
    assert!((b.stiffness * car_roll).amax() > 100.0);
}

#[test]
fn the_transpose_of_b_gives_the_bogie_points() {
    let p = WholeCoachParameters { primary_lateral_semi_spacing: 0.95, ..Default::default() };
    let b = CoachBodies::new(&p).unwrap();
    // Bogie 1 rolls 1 mrad: its left points go down a mrad, its right points up; bogie 2 still.
    let mut x = CoachVector::zeros();
    x[BOGIE[0] + ROLL] = 1e-3;
    let z = b.bogie_points(&x);
    for i in 0..2 {
        assert!((z[2 * i + LEFT] - 0.95e-3).abs() < 1e-18, "{z:?}");
        assert!((z[2 * i + RIGHT] + 0.95e-3).abs() < 1e-18, "{z:?}");
    }
    assert_eq!(&z[4..], &[0.0; 4]);
    // Bogie 2 pitches 1 mrad: its rear wheelset (4) goes down b/2 mrad on both sides.
    let mut x = CoachVector::zeros();
    x[BOGIE[1] + PITCH] = 1e-3;
    let z = b.bogie_points(&x);
    assert_eq!(&z[..4], &[0.0; 4]);
    for (k, expected) in [(4, -1.25e-3), (5, -1.25e-3), (6, 1.25e-3), (7, 1.25e-3)] {
        assert!((z[k] - expected).abs() < 1e-18, "{z:?}");
    }
    // The car body's motion reaches no bogie point directly.
    let mut x = CoachVector::zeros();
    x[CAR + BOUNCE] = 1.0;
    x[CAR + ROLL] = 1.0;
    assert_eq!(b.bogie_points(&x), [0.0; COACH_WHEELS]);
}

#[test]
fn the_symmetric_static_loads_are_the_half_coachs() {
    // Q = g (311 + 2 800/4 + 41 762/8) = 9.81 × 6 231.25 = 61 128.5625 N; the lever rule's
    // round-off leaves it within an ulp or two, the same bits as the half coach's.
    let q = static_wheel_loads(&WholeCoachParameters::default());
    for load in q {
        assert!((load - 61_128.562_5).abs() <= 2.0 * f64::EPSILON * 61_128.562_5, "{load}");
    }
    let half = wheelrail::vehicle::static_wheel_loads(&VehicleParameters::default(), 311.0);
    for k in 0..COACH_WHEELS {
        assert_eq!(q[k].to_bits(), half[k / 2].to_bits());
    }
}

#[test]
fn static_loads_balance_force_and_moments_for_an_asymmetric_coach() {
    let p = WholeCoachParameters {
        primary_lateral_semi_spacing: 0.9,
        secondary_lateral_semi_spacing: 1.2,
        car_body_mass: 39_000.0,
        ..Default::default()
    };
    let b = CoachBodies::new(&p).unwrap();
    // An off-centre payload: 30 kN 4 m ahead of the car centre and 0.4 m to the left.
    let (payload, behind, left) = (30e3, -4.0, 0.4);
    let mut w = CoachBodies::weights(&p);
    w[CAR + BOUNCE] += payload;
    w[CAR + PITCH] += behind * payload;
    w[CAR + ROLL] += left * payload;
    let wheel_weight = 0.5 * p.wheelset_mass * p.gravity;
    let r = b.wheel_loads_under(p.primary_stiffness, &w, wheel_weight).unwrap();
    let total = w[CAR + BOUNCE] + w[BOGIE[0] + BOUNCE] + w[BOGIE[1] + BOUNCE] + 8.0 * wheel_weight;
    let (lateral, along) = (p.wheel_lateral_positions(), p.wheel_longitudinal_positions());
    let bogie_centres = p.half_coach().bogie_positions();
    let behind_car = |k: usize| bogie_centres[WholeCoachParameters::bogie_of_wheel(k)] + along[k];
    let force: f64 = r.iter().sum();
    let pitch: f64 = (0..COACH_WHEELS).map(|k| r[k] * behind_car(k)).sum();
    let roll: f64 = (0..COACH_WHEELS).map(|k| r[k] * lateral[k]).sum();
    println!("asymmetric coach: wheel loads {r:?} N; Σ = {force} N against {total} N");
    assert!((force - total).abs() <= 1e-9 * total, "force {force} against {total}");
    // The moments of the loads about the car centre are the payload's (the bodies' weights sit
    // at their centres, the bogies symmetric about the car centre, the wheels at their points).
    let wheel_pitch: f64 = (0..COACH_WHEELS).map(|k| wheel_weight * behind_car(k)).sum();
    assert!((pitch - wheel_pitch - behind * payload).abs() <= 1e-9 * total, "pitch {pitch}");
    assert!((roll - left * payload).abs() <= 1e-9 * total, "roll {roll}");
    // The loads are really asymmetric: left front the most loaded.
    let max = r.iter().cloned().fold(f64::MIN, f64::max);
    assert_eq!(max, r[0]);
    assert!(r[0] - r[7] > 1e3, "{r:?}");
}

#[test]
fn at_rest_with_p_equal_q_nothing_moves_over_one_second() {
    let mut coach = WholeCoachBodies::with_defaults(&WholeCoachParameters::default()).unwrap();
    let q = coach.static_loads();
    for _ in 0..10_000 {
        coach.step(1e-4, &q).unwrap();
    }
    assert_eq!(*coach.displacement(), CoachVector::zeros());
    assert_eq!(*coach.velocity(), CoachVector::zeros());
    assert_eq!(coach.bogie_point_displacements(), [0.0; COACH_WHEELS]);
}

#[test]
fn identical_sides_roll_nothing_and_bounce_and_pitch_as_the_half_coach() {
    let params = WholeCoachParameters::default();
    let mut coach = WholeCoachBodies::with_defaults(&params).unwrap();
    let mut half = VehicleBodies::new(&params.half_coach(), 311.0, AVERAGE_ACCELERATION).unwrap();
    assert_eq!(params.half_coach(), VehicleParameters::default());
    let q = half.static_loads();
    // Per DOF: the largest magnitude so far, the scale of the relative check.
    let mut largest = [0.0_f64; BODY_DOFS];
    let mut worst: f64 = 0.0;
    for n in 0..3000 {
        let t = n as f64 * 1e-4;
        let per_side = [q[0] - 4e3 * (40.0 * t).sin(), q[1] + 1e3, q[2] - 2e3 * (90.0 * t).cos(), q[3]];
        half.step(1e-4, &per_side).unwrap();
        let both: [f64; COACH_WHEELS] = std::array::from_fn(|k| per_side[k / 2]);
        coach.step(1e-4, &both).unwrap();
        let (x, y) = (coach.displacement(), half.state().displacement);
        for body in [CAR, BOGIE[0], BOGIE[1]] {
            assert_eq!(x[body + ROLL], 0.0, "roll at step {n}");
        }
        let pairs = [
            (x[CAR + BOUNCE], y[CAR_BOUNCE]),
            (x[CAR + PITCH], y[CAR_PITCH]),
            (x[BOGIE[0] + BOUNCE], y[2]),
            (x[BOGIE[0] + PITCH], y[BOGIE_PITCH[0]]),
            (x[BOGIE[1] + BOUNCE], y[4]),
            (x[BOGIE[1] + PITCH], y[BOGIE_PITCH[1]]),
        ];
        assert_eq!(pairs.len(), BODY_DOFS);
        for (k, (a, b)) in pairs.into_iter().enumerate() {
            largest[k] = largest[k].max(b.abs());
            worst = worst.max((a - b).abs() / largest[k].max(f64::MIN_POSITIVE));
            assert!((a - b).abs() <= 1e-12 * largest[k], "step {n}, DOF {k}: {a} against {b}");
        }
    }
    println!("identical sides: largest |x| per DOF {largest:?}, largest relative difference from the half coach {worst:e}");
    assert!(largest[0] > 1e-5 && largest[1] > 1e-7, "the bodies moved: {largest:?}");
}

#[test]
fn a_static_twist_unloads_the_diagonal_by_the_closed_form() {
    let p = WholeCoachParameters::default();
    let b = CoachBodies::new(&p).unwrap();
    let (k_r, a, d) = (p.primary_stiffness, p.primary_lateral_semi_spacing, 1e-3);
    // Cross-level at wheelset 1: its left rail down d, its right rail up d (wheels held there).
    // The primary springs push the bogie by Q − P = k_r (z_w − z_bp): k_r d left, −k_r d right.
    let mut twist = [0.0; COACH_WHEELS];
    twist[LEFT] = d;
    twist[RIGHT] = -d;
    let f = nalgebra::SVector::<f64, COACH_WHEELS>::from_fn(|k, _| k_r * twist[k]);
    let x = b.static_response(k_r, &(b.wheel_points * f)).unwrap();
    let z = b.bogie_points(&x);
    // Wheel-load change (contact force = primary force at rest): ΔP = −k_r (z_w − z_bp).
    let dp: [f64; COACH_WHEELS] = std::array::from_fn(|k| -k_r * (twist[k] - z[k]));
    // Closed form.
    let phi = 2.0 * a * k_r * d / bogie_roll_stiffness(&p);
    let closed = [-k_r * (d - a * phi), k_r * (d - a * phi), k_r * a * phi, -k_r * a * phi];
    println!(
        "twist d = {d} m: k_phi = {:.6e} N·m/rad (primaries alone 4 k_r a² = {:.6e}); φ_bogie1 computed {:.6e} rad, closed form {phi:.6e}",
        bogie_roll_stiffness(&p),
        4.0 * k_r * a * a,
        x[BOGIE[0] + ROLL]
    );
    println!("ΔP computed {dp:?} N; closed form (wheelsets 1, 2) {closed:?} N; primaries alone ±k_r d/2 = {} N", 0.5 * k_r * d);
    for k in 0..4 {
        let error = (dp[k] - closed[k]).abs() / closed[k].abs();
        assert!(error < 0.01, "wheel {k}: {} against {}", dp[k], closed[k]);
        assert!(error < 1e-9, "wheel {k}: relative error {error}");
    }
    // Diagonally opposite wheels unload: wheelset 1 left and wheelset 2 right.
    assert!(dp[LEFT] < 0.0 && dp[2 + RIGHT] < 0.0 && dp[RIGHT] > 0.0 && dp[2 + LEFT] > 0.0);
    // No bounce or pitch anywhere; bogie 2 and the car roll a little, the car at the mean.
    for body in [CAR, BOGIE[0], BOGIE[1]] {
        assert!(x[body + BOUNCE].abs() < 1e-15 && x[body + PITCH].abs() < 1e-15, "{x}");
    }
    assert!((x[CAR + ROLL] - 0.5 * (x[BOGIE[0] + ROLL] + x[BOGIE[1] + ROLL])).abs() < 1e-12 * phi);
    // The secondary matters at the 4 % level here: the primaries alone would be 5 % off.
    let alone = 0.5 * k_r * d;
    assert!((dp[LEFT].abs() - alone).abs() > 0.02 * alone);
    assert_eq!(x.len(), COACH_DOFS);
}

/// A change that makes one parameter bad.
type Spoil = fn(&mut WholeCoachParameters);

#[test]
fn bad_values_are_refused_by_name() {
    let cases: [(&str, Spoil); 6] = [
        ("vehicle.carBodyRollInertia", |p| p.car_body_roll_inertia = 0.0),
        ("vehicle.bogieRollInertia", |p| p.bogie_roll_inertia = -1.0),
        ("vehicle.secondaryLateralSemiSpacing", |p| p.secondary_lateral_semi_spacing = f64::NAN),
        ("suspension.lateralSemiSpacing", |p| p.primary_lateral_semi_spacing = 0.0),
        ("vehicle.wheelbase", |p| p.wheelbase = 30.0),
        ("suspension.damping", |p| p.primary_damping = -1.0),
    ];
    for (expected, spoil) in cases {
        let mut p = WholeCoachParameters::default();
        spoil(&mut p);
        match p.validate() {
            Err(ParameterError::OutOfRange { name, .. }) => assert_eq!(name, expected),
            other => panic!("{expected}: {other:?}"),
        }
        assert!(CoachBodies::new(&p).is_err());
    }
    let json: WholeCoachParameters = serde_json::from_str(r#"{"carBodyRollInertia": 7e4, "primaryLateralSemiSpacing": 0.9}"#).unwrap();
    assert_eq!((json.car_body_roll_inertia, json.primary_lateral_semi_spacing, json.bogie_mass), (7e4, 0.9, 2800.0));
}

#[test]
fn opposite_sides_roll_only_and_a_bad_force_is_refused_by_name() {
    let mut coach = WholeCoachBodies::with_defaults(&WholeCoachParameters::default()).unwrap();
    let q = coach.static_loads();
    // Left +1 kN, right −1 kN at wheelset 2: a pure roll moment on bogie 1.
    let mut forces = q;
    forces[2 + LEFT] -= 1e3;
    forces[2 + RIGHT] += 1e3;
    for _ in 0..500 {
        coach.step(1e-4, &forces).unwrap();
    }
    let x = *coach.displacement();
    for body in [CAR, BOGIE[0], BOGIE[1]] {
        assert!(x[body + BOUNCE].abs() < 1e-18 && x[body + PITCH].abs() < 1e-18, "{x}");
    }
    // Left down (positive roll) on bogie 1, the car body following, bogie 2 after it.
    assert!(x[BOGIE[0] + ROLL] > x[CAR + ROLL] && x[CAR + ROLL] > x[BOGIE[1] + ROLL] && x[BOGIE[1] + ROLL] > 0.0, "{x}");
    let saved = coach.state();
    forces[5] = f64::NAN;
    let error = coach.step(1e-4, &forces).unwrap_err().to_string();
    assert!(error.contains("wheelset[3].right.suspensionForce"), "{error}");
    assert_eq!(coach.state(), saved);
    let mut other = WholeCoachBodies::with_defaults(&WholeCoachParameters::default()).unwrap();
    other.set_state(&saved).unwrap();
    assert_eq!(other.state(), saved);
}
