//! The contact force's error against the time step and the speed, for picking a
//! `solver.timeStep` (SPEC §10, docs/time-step.md): the paper case (one wheel, the paper's
//! 0.2 mm × 25 mm rounded flat, stationary contact at mid-span) at 10 … 40 m/s, each step
//! against a reference at Δt = 6.25 µs, over the first impact window: from 1 ms (rounded down
//! to the coarsest step) before the flat's leading edge reaches the contact, 50 ms long (the
//! impact and its ringing; the flat comes round again 61 ms later at 40 m/s). The errors are
//! taken at every step of the coarse run. Prints a markdown table.
//! `cargo run --release --example time_step`
use std::time::Instant;

use wheelrail::flat::{check_flat_time_step, WheelFlat, MIN_STEPS_ACROSS_FLAT};
use wheelrail::{Inputs, Parameters, Simulation};

/// Speeds v [m/s].
const SPEEDS: [f64; 5] = [10.0, 18.0, 24.0, 30.0, 40.0];
/// Time steps Δt compared [s], coarsest first: each a whole multiple of the reference's.
const TIME_STEPS: [f64; 4] = [2e-4, 1e-4, 5e-5, 2.5e-5];
/// Time step of the reference [s].
const REFERENCE_STEP: f64 = 6.25e-6;
/// Twice the reference's step [s]: its difference from the reference says how converged it is.
const CHECK_STEP: f64 = 1.25e-5;
/// The window starts this long before the flat's leading edge reaches the contact [s].
const LEAD: f64 = 1e-3;
/// Length of the window [s].
const WINDOW: f64 = 50e-3;

/// Contact force [N] at every step k Δt, k = 0 … `steps`, at speed v [m/s], from static
/// equilibrium. `sim` is built once with the coarsest step as `solver.timeStep` and reset for
/// each run: an interval Δt no longer than that is one step of Δt, and the modal integrator
/// only prepares its coefficients for each new Δt (its set-up, 0.4 s, would otherwise take
/// longer than a whole run at 6.25 µs).
fn run(sim: &mut Simulation, speed: f64, time_step: f64, steps: usize) -> Vec<f64> {
    let inputs = Inputs::at_speed(speed);
    sim.reset(&inputs).unwrap();
    let mut force = Vec::with_capacity(steps + 1);
    force.push(sim.outputs().contact_force);
    for _ in 0..steps {
        sim.advance(time_step, &inputs).unwrap();
        force.push(sim.outputs().contact_force);
    }
    force
}

/// Error of `coarse` (every `ratio`-th step of `fine`) over the window's steps `first ..= last`
/// of the coarse run: rms [N] and the peak's relative error [1] (each run's own peak).
fn error(coarse: &[f64], fine: &[f64], ratio: usize, first: usize, last: usize) -> (f64, f64) {
    let squares: f64 = (first..=last).map(|k| (coarse[k] - fine[k * ratio]).powi(2)).sum();
    let rms = (squares / (last - first + 1) as f64).sqrt();
    let peak = |f: &[f64]| f.iter().copied().fold(f64::MIN, f64::max);
    let fine_peak = peak(&fine[first * ratio..=last * ratio]);
    (rms, peak(&coarse[first..=last]) / fine_peak - 1.0)
}

/// One speed's rows: (Δt [s], steps across [1], rms error / Q [1], peak error [1]) for each
/// Δt, and the check step's (rms error / Q, peak error) against the reference.
type Rows = (Vec<(f64, f64, f64, f64)>, (f64, f64));

fn study(speed: f64, flat: &WheelFlat, load: f64) -> Rows {
    let coarsest = TIME_STEPS[0];
    let mut p = Parameters::default();
    p.solver.time_step = coarsest;
    let mut sim = Simulation::new(&p, &Inputs::at_speed(speed)).unwrap();
    // The window on the coarsest grid, which every other grid contains.
    let arrival = p.flat.start_distance / speed;
    let start = ((arrival - LEAD) / coarsest).floor().max(0.0) * coarsest;
    let end = start + WINDOW;
    let steps_to = |t: f64, dt: f64| (t / dt).round() as usize;
    let reference = run(&mut sim, speed, REFERENCE_STEP, steps_to(end, REFERENCE_STEP));
    let mut compare = |dt: f64| {
        let force = run(&mut sim, speed, dt, steps_to(end, dt));
        let ratio = (dt / REFERENCE_STEP).round() as usize;
        error(&force, &reference, ratio, steps_to(start, dt), steps_to(end, dt))
    };
    let rows = TIME_STEPS
        .iter()
        .map(|&dt| {
            let (rms, peak) = compare(dt);
            (dt, flat.steps_across(speed, dt), rms / load, peak)
        })
        .collect();
    let (rms, peak) = compare(CHECK_STEP);
    (rows, (rms / load, peak))
}

fn main() {
    let clock = Instant::now();
    let p = Parameters::default();
    let load = Inputs::default().wheels[0].static_load;
    let flat = &WheelFlat::new(&p);
    // One thread per speed.
    let results: Vec<Rows> = std::thread::scope(|scope| {
        let handles: Vec<_> = SPEEDS.iter().map(|&v| scope.spawn(move || study(v, flat, load))).collect();
        handles.into_iter().map(|h| h.join().unwrap()).collect()
    });

    println!(
        "Paper case (one wheel, {:.1} mm × {:.0} mm rounded flat, stationary contact), Q = {load} N; \
         window: {:.0} ms from {:.0} ms before the flat reaches the contact; reference Δt = {:.2} µs.\n",
        p.flat.depth * 1e3,
        p.flat.length * 1e3,
        WINDOW * 1e3,
        LEAD * 1e3,
        REFERENCE_STEP * 1e6
    );
    println!("| v [m/s] | Δt [ms] | steps across the flat | rms error [% of Q] | peak error [%] |");
    println!("|---|---|---|---|---|");
    for (&speed, (rows, _)) in SPEEDS.iter().zip(&results) {
        for &(dt, across, rms, peak) in rows {
            // What `wheelrail simulate` and the FMUs warn of.
            let mark = match check_flat_time_step(flat, speed, dt) {
                Some(_) => format!(" (< {MIN_STEPS_ACROSS_FLAT})"),
                None => String::new(),
            };
            println!("| {speed:.0} | {:.3} | {across:.1}{mark} | {:.2} | {:+.2} |", dt * 1e3, rms * 100.0, peak * 100.0);
        }
    }
    // Newmark is second order: the reference is off by about a third of these.
    println!("\nThe reference converged: Δt = {:.1} µs against {:.2} µs,", CHECK_STEP * 1e6, REFERENCE_STEP * 1e6);
    for (&speed, (_, (rms, peak))) in SPEEDS.iter().zip(&results) {
        println!("- {speed:.0} m/s: rms {:.3} % of Q, peak {:+.3} %", rms * 100.0, peak * 100.0);
    }
    eprintln!("time_step: {:.1} s", clock.elapsed().as_secs_f64());
}
