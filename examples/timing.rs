//! Whole-run timing: 1 s of the paper case at Δt = 0.1 ms (10 000 communication steps of
//! 0.1 ms, outputs read every step) for each integrator and track model; best of 5 runs.
//!
//! `cargo run --release --example timing` (or `scripts/bench.sh`, which also runs criterion).
use std::time::Instant;

use wheelrail::params::TrackModel;
use wheelrail::{Inputs, Integrator, Parameters, Simulation};

fn best_run(p: &Parameters, integrator: Integrator) -> (f64, f64, usize) {
    let inputs = Inputs::default();
    let mut best = f64::MAX;
    let mut setup = f64::MAX;
    let mut dofs = 0;
    for _ in 0..5 {
        let t0 = Instant::now();
        let mut sim = Simulation::with_integrator(p, &inputs, integrator).unwrap();
        setup = setup.min(t0.elapsed().as_secs_f64());
        dofs = sim.dof_count();
        let t1 = Instant::now();
        let mut peak: f64 = 0.0;
        for _ in 0..10_000 {
            sim.advance(1e-4, &inputs).unwrap();
            peak = peak.max(sim.outputs().contact_force);
        }
        std::hint::black_box(peak);
        best = best.min(t1.elapsed().as_secs_f64());
    }
    (best, setup, dofs)
}

fn main() {
    println!("case,dof,setup_ms,run_ms_per_simulated_s,us_per_step,times_real_time");
    let mut cases: Vec<(String, Parameters, Integrator)> = Vec::new();
    for supports in [16, 32, 64] {
        let mut p = Parameters::default();
        p.track.support_count = supports;
        let absorbing = p.track.absorbing_bays;
        cases.push((format!("modal {supports}+2x{absorbing} supports x4"), p, Integrator::Modal));
        cases.push((format!("sparse {supports}+2x{absorbing} supports x4"), p, Integrator::Sparse));
    }
    let mut moving = Parameters::default();
    moving.contact.moving = true;
    cases.push(("moving contact (sparse) 16+2x12 supports x4".into(), moving, Integrator::Auto));
    let mut continuous = Parameters::default();
    continuous.track.model = TrackModel::Continuous;
    cases.push(("continuous (convolution)".into(), continuous, Integrator::Auto));
    for (name, p, integrator) in cases {
        let (run, setup, dofs) = best_run(&p, integrator);
        println!("{name},{dofs},{:.1},{:.2},{:.3},{:.0}", setup * 1e3, run * 1e3, run * 1e6 / 1e4, 1.0 / run);
    }
}
