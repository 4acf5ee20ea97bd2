//! The track model's side of co-simulation at coarse steps (SPEC §10): the suspension force's
//! direct feedthrough of the bogie inputs and its exact partial derivatives (what
//! `fmi2GetDirectionalDerivative` reports), and inputs that ramp through a step (what
//! `fmi2SetRealInputDerivatives` asks for).

use wheelrail::irregularity::Spectrum;
use wheelrail::params::VehicleModel;
use wheelrail::{Inputs, Parameters, Simulation};

/// Moves one input by a step h.
type Nudge<'a> = dyn Fn(&mut Inputs, f64) + 'a;

/// Four moving wheels at 30 m/s on the random track, 0.2 s on: a state where every wheel
/// moves.
fn running(wheels: usize) -> (Simulation, Inputs) {
    let mut p = Parameters::with_wheels(wheels);
    p.contact.moving = true;
    p.irregularity.spectrum = Spectrum::GermanHigh;
    let mut inputs = Inputs::at_speed(30.0);
    for (i, w) in inputs.wheels.iter_mut().enumerate().take(wheels) {
        w.bogie_displacement = 1e-4 * (i as f64 + 1.0);
        w.bogie_velocity = -2e-3 * i as f64;
    }
    let mut sim = Simulation::new(&p, &inputs).unwrap();
    sim.advance(0.2, &inputs).unwrap();
    (sim, inputs)
}

#[test]
fn the_suspension_force_follows_the_inputs_set_now_and_its_partials_are_exact() {
    let (sim, inputs) = running(4);
    let outputs = sim.outputs();
    for i in 0..4 {
        // With the inputs the last step used: the step's own force.
        assert_eq!(sim.suspension_force_with(i, &inputs), outputs.wheels[i].suspension_force);
        for j in 0..4 {
            let partials = sim.suspension_force_partials(i, j, &inputs);
            // Central differences of the force in each input of wheel j.
            let central = |h: f64, set: &dyn Fn(&mut Inputs, f64)| {
                let (mut plus, mut minus) = (inputs, inputs);
                set(&mut plus, h);
                set(&mut minus, -h);
                (sim.suspension_force_with(i, &plus) - sim.suspension_force_with(i, &minus)) / (2.0 * h)
            };
            // (input, exact, difference step, the largest partial of its kind: k_r, c_r, ~1)
            let cases: [(&str, f64, f64, f64, &Nudge<'_>); 3] = [
                ("bogieDisplacement", partials.bogie_displacement, 1e-7, 2.21e6, &|x: &mut Inputs, h| x.wheels[j].bogie_displacement += h),
                ("bogieVelocity", partials.bogie_velocity, 1e-5, 165.96e3, &|x: &mut Inputs, h| x.wheels[j].bogie_velocity += h),
                ("staticLoad", partials.static_load, 1.0, 1.0, &|x: &mut Inputs, h| x.wheels[j].static_load += h),
            ];
            for (name, exact, h, largest, set) in cases {
                let difference = central(h, set);
                // 1e-6 of the entry, or of the largest of its kind for the tiny couplings of
                // wheels 19 m apart (whose differences are round-off of P ≈ 6e4 N).
                let scale = exact.abs().max(largest);
                assert!((difference - exact).abs() <= 1e-6 * scale, "dP{i}/d{name}{j}: exact {exact}, central difference {difference}");
            }
            if i == j {
                assert_eq!(partials.bogie_displacement, 2.21e6);
                assert_eq!(partials.bogie_velocity, 165.96e3);
            } else {
                assert_eq!((partials.bogie_displacement, partials.bogie_velocity), (0.0, 0.0));
                // Wheel j's load moves wheel i's suspension reference through the rail (down, or
                // up for the neighbour 2.5 m away, which the load lifts).
                assert!(partials.static_load != 0.0, "dP{i}/dQ{j} = {}", partials.static_load);
            }
        }
    }
}

#[test]
fn with_the_car_the_bogie_inputs_do_not_reach_the_suspension_force() {
    let mut p = Parameters::with_wheels(4);
    p.vehicle.model = VehicleModel::Car;
    let inputs = Inputs::default();
    let mut sim = Simulation::new(&p, &inputs).unwrap();
    sim.advance(0.01, &inputs).unwrap();
    let mut moved = inputs;
    moved.wheels[0].bogie_displacement = 1e-3;
    assert_eq!(sim.suspension_force_with(0, &moved), sim.outputs().wheels[0].suspension_force);
    let partials = sim.suspension_force_partials(0, 0, &moved);
    assert_eq!((partials.bogie_displacement, partials.bogie_velocity, partials.static_load), (0.0, 0.0, 0.0));
}

#[test]
fn a_ramp_with_equal_ends_is_the_held_step_bit_for_bit() {
    let ((mut held, inputs), (mut ramped, _)) = (running(4), running(4));
    for _ in 0..20 {
        held.advance(1e-3, &inputs).unwrap();
        ramped.advance_ramped(1e-3, &inputs, &inputs).unwrap();
    }
    assert_eq!(held.save_state(), ramped.save_state());
}

#[test]
fn a_ramped_step_is_the_fine_steps_of_its_ramp() {
    // One step of 1 ms with the inputs ramping, against ten held steps of 0.1 ms, each at the
    // ramp's value at its end: the same internal steps, the same inputs.
    let ((mut ramped, start), (mut fine, _)) = (running(4), running(4));
    let mut end = start;
    end.speed = 31.0;
    for (i, w) in end.wheels.iter_mut().enumerate().take(4) {
        w.bogie_displacement += 2e-5 * (i as f64 + 1.0);
        w.bogie_velocity += 1e-2;
        w.static_load += 500.0;
        w.rail_irregularity += 1e-5;
    }
    ramped.advance_ramped(1e-3, &start, &end).unwrap();
    let origin = fine.outputs().distance;
    for k in 1..=10 {
        let mut at = start.lerp(&end, k as f64 / 10.0);
        // The fine steps hold each speed over 0.1 ms; the ramp integrates it: give the fine
        // steps the mean speed of each 0.1 ms so that both roll the same distance.
        at.speed = start.lerp(&end, (k as f64 - 0.5) / 10.0).speed;
        fine.advance(1e-4, &at).unwrap();
    }
    let (a, b) = (ramped.outputs(), fine.outputs());
    // The rolled distance: the integral of the ramped speed, (v0 + v1)/2 · H.
    assert!((a.distance - origin - 30.5e-3).abs() <= 1e-12, "{}", a.distance - origin);
    assert!((a.distance - b.distance).abs() <= 1e-12, "{} {}", a.distance, b.distance);
    for i in 0..4 {
        let (fa, fb) = (a.wheels[i].contact_force, b.wheels[i].contact_force);
        // Not bit for bit: the fine steps see the mean speed of each internal step where the
        // ramp sees the speed at its end (in the irregularity's place only: round-off).
        assert!((fa - fb).abs() <= 1e-6 * fb, "wheel {i}: {fa} against {fb}");
        assert!((a.wheels[i].suspension_force - b.wheels[i].suspension_force).abs() <= 1e-6 * fb);
    }
}
