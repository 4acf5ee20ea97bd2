//! `Coach.fmu` (SPEC §9, §10; `src/fmus/coach.rs` around `WholeCoachRun`): at rest nothing
//! moves, the static loads are the coach's statics, zero couplings are plain Jacobi bit for
//! bit, identical sides are the half coach (`Vehicle.fmu`'s run), a one-sided load rolls the
//! bogie and the car body by the closed form of the bogie's roll stiffness, the interface
//! Jacobian makes a linear coupling exact, and the output rates are the outputs' derivatives.
//! The first and the one-sided checks also run through the C interface, as a host drives it.
//!
//! The measured figures print with `cargo test --release --test coach_fmu -- --nocapture`.

mod fmi_host;

use fmi_host::fmus::case;
use fmi_host::Host;
use wheelrail::fmi::raw::fmi2Status::fmi2OK;
use wheelrail::params::Solver;
use wheelrail::vehicle::coach::{
    bogie_roll_stiffness, static_wheel_loads, CoachBodies, WholeCoachBodies, WholeCoachInputs, WholeCoachOutputs, WholeCoachParameters,
    WholeCoachRun, WholeCoachRunParameters, BOGIE, CAR, COACH_WHEELS, LEFT, RIGHT, ROLL,
};
use wheelrail::vehicle::{CoachInputs, CoachParameters, CoachRun, Couplings, AVERAGE_ACCELERATION, WHEELS};

/// The paper's primary suspension k_r [N/m], c_r [N·s/m].
const K_R: f64 = 2.21e6;
const C_R: f64 = 165.96e3;

/// Every output of a run, in one list (for comparisons).
fn all(o: &WholeCoachOutputs) -> Vec<f64> {
    let c = &o.car_body;
    let mut v = [o.bogie_displacement, o.bogie_velocity, o.static_load].concat();
    v.extend([c.displacement, c.acceleration, c.pitch, c.pitch_acceleration, c.roll, c.roll_acceleration]);
    for b in &o.bogies {
        v.extend([b.displacement, b.pitch, b.roll]);
    }
    v
}

/// The forces of wheels held still on a rigid rail, exactly linear in the bogie points' motion
/// they were given: P_k = Q_k + k_r z_bp,k + c_r ż_bp,k + extra_k [N].
fn held_wheels(q: &[f64; COACH_WHEELS], given: &WholeCoachOutputs, extra: &[f64; COACH_WHEELS]) -> WholeCoachInputs {
    WholeCoachInputs {
        suspension_forces: std::array::from_fn(|k| q[k] + K_R * given.bogie_displacement[k] + C_R * given.bogie_velocity[k] + extra[k]),
    }
}

/// A Jacobi host of the held wheels, communication step `step` [s] to `stop` [s]: the wheels'
/// forces at t_n come from the bogie motion they were given at the previous point.
fn run_on_held_wheels(params: &WholeCoachRunParameters, extra: &[f64; COACH_WHEELS], step: f64, stop: f64) -> WholeCoachRun {
    let mut run = WholeCoachRun::new(params, &WholeCoachInputs::default()).unwrap();
    let q = static_wheel_loads(&params.coach);
    let mut given = run.outputs();
    for _ in 0..(stop / step).round() as usize {
        let forces = held_wheels(&q, &given, extra);
        given = run.outputs();
        run.advance(step, &forces).unwrap();
    }
    run
}

fn coupled() -> WholeCoachRunParameters {
    WholeCoachRunParameters { coupling: Couplings { stiffness: [K_R; COACH_WHEELS], damping: [C_R; COACH_WHEELS] }, ..Default::default() }
}

#[test]
fn at_rest_every_output_stays_where_it_starts() {
    for params in [WholeCoachRunParameters::default(), coupled()] {
        let mut run = WholeCoachRun::new(&params, &WholeCoachInputs::default()).unwrap();
        let start = all(&run.outputs());
        for _ in 0..1000 {
            run.advance(1e-3, &WholeCoachInputs::default()).unwrap();
        }
        let end = all(&run.outputs());
        let largest = start.iter().zip(&end).map(|(a, b)| (a - b).abs()).fold(0.0, f64::max);
        println!("at rest, 1 s (coupling {}): largest change of any output {largest:e}", !params.coupling.is_zero());
        assert_eq!(largest, 0.0);
        let o = run.outputs();
        assert_eq!(o.bogie_displacement, [0.0; COACH_WHEELS]);
        assert_eq!(o.static_load, WholeCoachInputs::default().suspension_forces);
        assert!((run.time() - 1.0).abs() < 1e-12);
    }
}

#[test]
fn at_rest_through_the_c_interface() {
    let host = Host::new(case("Coach"), "at rest");
    host.initialize();
    let names: Vec<&str> =
        host.case.real_outputs().iter().map(|&vr| host.case.variables().iter().find(|v| v.value_reference == vr).unwrap().name).collect();
    let read = |host: &Host| names.iter().map(|n| host.real(n)).collect::<Vec<f64>>();
    let start = read(&host);
    for n in 0..200 {
        assert_eq!(host.do_step(n as f64 * 5e-3, 5e-3), fmi2OK, "{:?}", host.messages());
    }
    let end = read(&host);
    for ((name, a), b) in names.iter().zip(&start).zip(&end) {
        assert!((a - b).abs() <= 1e-12 * a.abs().max(1e-9), "{name}: {a} then {b}");
    }
    for k in 0..COACH_WHEELS {
        let name = format!("wheelset[{}].{}.staticLoad", k / 2 + 1, ["left", "right"][k % 2]);
        assert_eq!(host.real(&name), static_wheel_loads(&WholeCoachParameters::default())[k], "{name}");
    }
}

#[test]
fn the_static_loads_are_the_coachs_statics() {
    let p = WholeCoachParameters { wheelbase: 2.9, bogie_spacing: 17.5, wheelset_mass: 1400.0, car_body_mass: 39e3, ..Default::default() };
    let params = WholeCoachRunParameters { coach: p, ..Default::default() };
    let inputs = WholeCoachInputs { suspension_forces: static_wheel_loads(&p) };
    let run = WholeCoachRun::new(&params, &inputs).unwrap();
    let q = run.outputs().static_load;
    assert_eq!(q, static_wheel_loads(&p));
    // Every wheel carries an eighth of the weight (the symmetric coach): Σ Q = g (m_c + 2 m_b + 4 m_ws).
    let weight = p.gravity * (p.car_body_mass + 2.0 * p.bogie_mass + 4.0 * p.wheelset_mass);
    let total: f64 = q.iter().sum();
    println!("static loads {q:?} N, Σ = {total} N against the weight {weight} N");
    assert!((total - weight).abs() <= 1e-12 * weight);
    // And the defaults are the half coach's, bit for bit.
    let half = CoachRun::new(&CoachParameters::default(), &CoachInputs::default()).unwrap();
    let whole = WholeCoachRun::new(&WholeCoachRunParameters::default(), &WholeCoachInputs::default()).unwrap();
    for k in 0..COACH_WHEELS {
        assert_eq!(whole.outputs().static_load[k].to_bits(), half.outputs().static_load[k / 2].to_bits());
    }
}

#[test]
fn zero_coupling_is_plain_jacobi_bit_for_bit() {
    let params = WholeCoachRunParameters::default();
    let mut run = WholeCoachRun::new(&params, &WholeCoachInputs::default()).unwrap();
    let explicit =
        WholeCoachRunParameters { coupling: Couplings { stiffness: [0.0; COACH_WHEELS], damping: [0.0; COACH_WHEELS] }, ..params };
    let mut zero = WholeCoachRun::new(&explicit, &WholeCoachInputs::default()).unwrap();
    let mut bodies = WholeCoachBodies::new(&params.coach, AVERAGE_ACCELERATION).unwrap();
    let q = bodies.static_loads();
    for n in 0..200 {
        let mut forces = q;
        forces[LEFT] += 1e3 * (n as f64 * 0.1).sin();
        forces[4 + RIGHT] -= 500.0;
        let inputs = WholeCoachInputs { suspension_forces: forces };
        run.advance(1e-3, &inputs).unwrap();
        zero.advance(1e-3, &inputs).unwrap();
        for _ in 0..10 {
            bodies.step(1e-4, &forces).unwrap();
        }
    }
    assert_eq!(run.save_state().bodies, bodies.state());
    assert_eq!(zero.save_state(), run.save_state());
    assert!(bodies.state().displacement[CAR + ROLL] != 0.0, "the car body rolled");
}

#[test]
fn identical_sides_are_the_half_coach() {
    // Coupled or not, the whole coach fed the same forces on both sides moves as the half coach
    // (Vehicle.fmu's run) fed them once: twice the masses on twice the springs.
    for coupling in [0.0, 1.0] {
        let whole_params = WholeCoachRunParameters {
            coupling: Couplings { stiffness: [coupling * K_R; COACH_WHEELS], damping: [coupling * C_R; COACH_WHEELS] },
            ..Default::default()
        };
        let half_params = CoachParameters {
            coupling: Couplings { stiffness: [coupling * K_R; WHEELS], damping: [coupling * C_R; WHEELS] },
            ..Default::default()
        };
        let mut whole = WholeCoachRun::new(&whole_params, &WholeCoachInputs::default()).unwrap();
        let mut half = CoachRun::new(&half_params, &CoachInputs::default()).unwrap();
        let q = CoachInputs::default().suspension_forces;
        let (mut worst, mut largest): (f64, f64) = (0.0, 0.0);
        for n in 0..300 {
            let t = n as f64 * 1e-3;
            let forces = [q[0] - 4e3 * (40.0 * t).sin(), q[1] + 1e3, q[2] - 2e3 * (90.0 * t).cos(), q[3]];
            half.advance(1e-3, &CoachInputs { suspension_forces: forces }).unwrap();
            whole.advance(1e-3, &WholeCoachInputs { suspension_forces: std::array::from_fn(|k| forces[k / 2]) }).unwrap();
            let (a, b) = (whole.outputs(), half.outputs());
            for k in 0..COACH_WHEELS {
                let scale = b.bogie_displacement[k / 2].abs().max(1e-9);
                worst = worst.max((a.bogie_displacement[k] - b.bogie_displacement[k / 2]).abs() / scale);
            }
            largest = largest.max(b.car_body.displacement.abs());
            assert!((a.car_body.displacement - b.car_body.displacement).abs() <= 1e-12 * largest, "step {n}");
            assert_eq!(a.car_body.roll, 0.0);
        }
        println!("identical sides (coupling {coupling}): largest relative difference of a bogie point from the half coach {worst:e}");
        assert!(worst <= 1e-9, "{worst}");
    }
}

/// Wheelset 1's and 2's left forces up by ΔP (held wheels on their primaries, k_r at every bogie
/// point): after settling, bogie 1 rolls by φ₁ = M / k_φ with M = −2 a ΔP (the roll part of
/// ±ΔP/2 at the four wheels of bogie 1; the rest bounces and pitches, decoupled from roll in
/// the laterally symmetric coach), bogie 2 by k_s' φ₁ / (2 k_p + k_s'), the car body by their
/// mean (`bogie_roll_stiffness`).
fn closed_form_rolls(p: &WholeCoachParameters, delta: f64) -> [f64; 3] {
    let (a, s) = (p.primary_lateral_semi_spacing, p.secondary_lateral_semi_spacing);
    let (k_p, k_s) = (4.0 * p.primary_stiffness * a * a, 2.0 * p.secondary_stiffness * s * s);
    let bogie1 = -2.0 * a * delta / bogie_roll_stiffness(p);
    let bogie2 = k_s * bogie1 / (2.0 * k_p + k_s);
    [bogie1, bogie2, 0.5 * (bogie1 + bogie2)]
}

#[test]
fn a_one_sided_load_rolls_by_the_closed_form() {
    let delta = 5e3;
    let mut extra = [0.0; COACH_WHEELS];
    extra[LEFT] = delta;
    extra[2 + LEFT] = delta;
    let params = WholeCoachRunParameters { solver: Solver { time_step: 1e-3, ..Default::default() }, ..coupled() };
    let run = run_on_held_wheels(&params, &extra, 1e-2, 40.0);
    let x = run.bodies().displacement();
    let computed = [x[BOGIE[0] + ROLL], x[BOGIE[1] + ROLL], x[CAR + ROLL]];
    let closed = closed_form_rolls(&params.coach, delta);
    println!(
        "left forces of wheelsets 1, 2 up by {delta} N: rolls (bogie 1, bogie 2, car body) {computed:?} rad, closed form {closed:?} rad"
    );
    // Left up: negative roll (left down is positive), bogie 1 most, then the car body, bogie 2 least.
    assert!(computed[0] < computed[2] && computed[2] < computed[1] && computed[1] < 0.0, "{computed:?}");
    for (c, e) in computed.iter().zip(closed) {
        assert!((c - e).abs() <= 1e-6 * e.abs(), "{c} against {e}");
    }
    let o = run.outputs();
    assert_eq!(o.car_body.roll, computed[2]);
    assert_eq!([o.bogies[0].roll, o.bogies[1].roll], [computed[0], computed[1]]);
    // The primaries under bogie 1: the left bogie points rise, the right ones sink.
    assert!(o.bogie_displacement[LEFT] < o.bogie_displacement[RIGHT]);
    // The statics checked independently: the held wheels' static response of the bodies.
    let bodies = CoachBodies::new(&params.coach).unwrap();
    let load = bodies.wheel_points * nalgebra::SVector::<f64, COACH_WHEELS>::from_fn(|k, _| -extra[k]);
    let statics = bodies.static_response(K_R, &load).unwrap();
    assert!((statics - x).amax() <= 1e-6 * statics.amax(), "{statics} against {x}");
}

#[test]
fn a_one_sided_load_through_the_c_interface_rolls_left_up() {
    let host = Host::new(case("Coach"), "one-sided");
    host.initialize();
    let q = host.real("wheelset[1].left.staticLoad");
    host.set_real(&[("wheelset[1].left.suspensionForce", q + 5e3)]);
    for n in 0..20 {
        assert_eq!(host.do_step(n as f64 * 1e-3, 1e-3), fmi2OK, "{:?}", host.messages());
    }
    let (car, bogie) = (host.real("carBody.roll"), host.real("bogie[1].roll"));
    println!("wheelset[1].left.suspensionForce Q + 5 kN for 20 ms: bogie[1].roll {bogie:e} rad, carBody.roll {car:e} rad");
    assert!(bogie < 0.0 && car < 0.0 && bogie < car, "{bogie} {car}");
    assert!(host.real("wheelset[1].left.bogieDisplacement") < 0.0);
}

#[test]
fn the_interface_jacobian_makes_a_linear_coupling_exact_at_any_step() {
    let mut extra = [0.0; COACH_WHEELS];
    extra[LEFT] = -2e4;
    extra[6 + RIGHT] = 1e4;
    let reference = run_on_held_wheels(&coupled(), &extra, 1e-4, 0.06).outputs();
    for step in [2e-3, 5e-3, 1e-2] {
        let o = run_on_held_wheels(&coupled(), &extra, step, 0.06).outputs();
        for k in 0..COACH_WHEELS {
            let (a, b) = (o.bogie_displacement[k], reference.bogie_displacement[k]);
            assert!((a - b).abs() <= 1e-9 * reference.bogie_displacement[LEFT].abs(), "H = {step}: point {k}: {a} against {b}");
        }
    }
    assert!(reference.bogie_displacement[LEFT] > 1e-4, "{:?}", reference.bogie_displacement);
    let plain = run_on_held_wheels(&WholeCoachRunParameters::default(), &extra, 5e-3, 0.06).outputs();
    let plain_reference = run_on_held_wheels(&WholeCoachRunParameters::default(), &extra, 1e-4, 0.06).outputs();
    let error = (plain.bogie_displacement[LEFT] - plain_reference.bogie_displacement[LEFT]).abs();
    println!("H = 5 ms: plain Jacobi off by {error:e} m at wheelset 1 left; coupled exact to 1e-9");
    assert!(error > 1e-4 * reference.bogie_displacement[LEFT], "plain Jacobi at 5 ms: {error}");
}

#[test]
fn output_rates_are_the_time_derivatives_of_the_outputs() {
    for params in [WholeCoachRunParameters::default(), coupled()] {
        let params = WholeCoachRunParameters { solver: Solver { time_step: 1e-7, ..Default::default() }, ..params };
        let (k, c) = (params.coupling.stiffness[0], params.coupling.damping[0]);
        let q = WholeCoachInputs::default().suspension_forces;
        let extra = [-2e4, 5e3, 0.0, -1e4, 3e3, 0.0, 0.0, 7e3];
        // The force of held wheels (for plain Jacobi: held), which the coupling continues.
        let push = |o: &WholeCoachOutputs| WholeCoachInputs {
            suspension_forces: std::array::from_fn(|i| q[i] + extra[i] + k * o.bogie_displacement[i] + c * o.bogie_velocity[i]),
        };
        let mut run = WholeCoachRun::new(&params, &WholeCoachInputs::default()).unwrap();
        // The outputs at the last two communication points before now (t_{n−1}, t_{n−2}).
        let (mut previous, mut earlier) = (run.outputs(), run.outputs());
        for _ in 0..50 {
            (earlier, previous) = (previous, run.outputs());
            run.advance(1e-3, &push(&previous)).unwrap();
        }
        let (before, rates) = (run.outputs(), run.output_rates());
        // The force on the bodies goes on continuously through t_n: the last step's force
        // P_{n−1} + k (z_n − z_{n−2}) + c (ż_n − ż_{n−2}) at its end is the next step's
        // P_n + k (z_n − z_{n−1}) + c (ż_n − ż_{n−1}) at its start.
        let next = WholeCoachInputs {
            suspension_forces: std::array::from_fn(|i| {
                push(&previous).suspension_forces[i]
                    + k * (previous.bogie_displacement[i] - earlier.bogie_displacement[i])
                    + c * (previous.bogie_velocity[i] - earlier.bogie_velocity[i])
            }),
        };
        // The outputs dt and 2 dt on, and the second-order forward difference
        // (4 (f(dt) − f(0)) − (f(2 dt) − f(0))) / (2 dt).
        let dt = 1e-6;
        let on = |dt: f64| {
            let mut after = run.clone();
            after.advance(dt, &next).unwrap();
            all(&after.outputs())
        };
        let (once, twice) = (on(dt), on(2.0 * dt));
        let (before, rates) = (all(&before), all(&rates));
        for (n, ((a, (b, c)), rate)) in before.iter().zip(once.iter().zip(&twice)).zip(&rates).enumerate() {
            let difference = (4.0 * (b - a) - (c - a)) / (2.0 * dt);
            assert!((difference - rate).abs() <= 1e-3 * rate.abs().max(1e-9), "output {n} (k_c {k}): rate {rate} against {difference}");
        }
        assert!(rates[2 * COACH_WHEELS..3 * COACH_WHEELS].iter().all(|&r| r == 0.0));
    }
}

#[test]
fn a_ramped_step_with_equal_ends_is_the_held_step_and_states_round_trip() {
    let params = coupled();
    let mut forces = WholeCoachInputs::default();
    forces.suspension_forces[3] += 4e3;
    let mut held = WholeCoachRun::new(&params, &WholeCoachInputs::default()).unwrap();
    let mut ramped = held.clone();
    held.advance(1e-3, &forces).unwrap();
    ramped.advance_ramped(1e-3, &forces, &forces).unwrap();
    assert_eq!(held.save_state(), ramped.save_state());
    // A ramp moves the bodies differently, and a saved state continues bit for bit.
    let mut end = forces;
    end.suspension_forces[3] += 2e3;
    let saved = held.save_state();
    held.advance_ramped(2e-3, &forces, &end).unwrap();
    let mut again = WholeCoachRun::new(&params, &WholeCoachInputs::default()).unwrap();
    again.restore_state(&saved).unwrap();
    again.advance_ramped(2e-3, &forces, &end).unwrap();
    assert_eq!(again.save_state(), held.save_state());
    assert_ne!(held.save_state().bodies, ramped.save_state().bodies);
}

#[test]
fn bad_values_are_refused_by_name() {
    let mut run = WholeCoachRun::new(&WholeCoachRunParameters::default(), &WholeCoachInputs::default()).unwrap();
    let saved = run.save_state();
    let mut bad = WholeCoachInputs::default();
    bad.suspension_forces[5] = f64::NAN;
    let error = run.advance(1e-3, &bad).unwrap_err().to_string();
    assert!(error.contains("wheelset[3].right.suspensionForce"), "{error}");
    assert_eq!(run.save_state(), saved);
    let mut params = WholeCoachRunParameters::default();
    params.coupling.damping[6] = -1.0;
    let error = WholeCoachRun::new(&params, &WholeCoachInputs::default()).unwrap_err().to_string();
    assert!(error.contains("wheelset[4].left.couplingDamping"), "{error}");
}
