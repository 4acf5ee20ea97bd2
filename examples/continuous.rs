//! The paper case on the FE and on the continuous (analytical) track: peak and minimum contact
//! force, and the continuous track's cost per step for a short and a long run.
//!
//! `cargo run --release --example continuous [DT]` (DT the internal step [s], default 1e-4).
use std::time::Instant;

use wheelrail::params::TrackModel;
use wheelrail::{Inputs, Parameters, Simulation};

fn extremes(p: &Parameters, stop: f64) -> (f64, f64, f64) {
    let inputs = Inputs::default();
    let mut sim = Simulation::new(p, &inputs).unwrap();
    let dt = p.solver.time_step;
    let (mut peak, mut min, mut at) = (f64::MIN, f64::MAX, 0.0);
    for _ in 0..(stop / dt).round() as usize {
        sim.advance(dt, &inputs).unwrap();
        let f = sim.outputs().contact_force;
        if f > peak {
            peak = f;
            at = sim.time();
        }
        min = min.min(f);
    }
    (peak, min, at)
}

fn main() {
    let dt: f64 = std::env::args().nth(1).map(|s| s.parse().expect("DT in seconds")).unwrap_or(1e-4);
    let mut fe = Parameters::default();
    fe.track.support_count = 20;
    fe.track.elements_per_bay = 4;
    fe.solver.time_step = dt;
    let mut cont = fe;
    cont.track.model = TrackModel::Continuous;
    let inputs = Inputs::default();

    let t0 = Instant::now();
    let sim = Simulation::new(&cont, &inputs).unwrap();
    let setup = t0.elapsed();
    let o = sim.outputs();
    println!(
        "continuous: static rail {:.4} mm, f0 {:.6e} m/N, block {:.4} mm, ballast force {:.1} N, {:?} taps, setup {:?}",
        o.rail_displacement * 1e3,
        sim.static_flexibility(),
        o.block_displacement * 1e3,
        o.ballast_force,
        sim.integrator(),
        setup
    );
    for (name, p) in [("FE 20x4", &fe), ("continuous", &cont)] {
        let (peak, min, at) = extremes(p, 0.02);
        println!("{name:>10} dt {dt:e}: peak {:.2} kN at {:.2} ms, min {:.2} kN", peak / 1e3, at * 1e3, min / 1e3);
    }
    for stop in [0.1, 10.0] {
        let mut sim = Simulation::new(&cont, &inputs).unwrap();
        let t = Instant::now();
        sim.advance(stop, &inputs).unwrap();
        let elapsed = t.elapsed();
        println!(
            "continuous run of {stop} s: {} steps, {:.3} µs per step ({:.1}x real time)",
            sim.total_steps(),
            elapsed.as_secs_f64() * 1e6 / sim.total_steps() as f64,
            stop / elapsed.as_secs_f64()
        );
    }
}
