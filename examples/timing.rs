//! Whole-run timing: 1 s of simulated time at Δt = 0.1 ms (10 000 communication steps of
//! 0.1 ms, every output read each step) for each integrator, one to eight wheels, stationary
//! and moving contacts; and the set-up (instantiation) of each. Every case is run in turn,
//! round after round, and the best round is kept, so that the ratios printed at the end are
//! measured in one run under the same load.
//!
//! `cargo run --release --example timing` (or `scripts/bench.sh`, which also runs criterion).
//! `--quick` runs 3 rounds instead of 5 and leaves out the slow references.
use std::time::Instant;

use wheelrail::params::TrackModel;
use wheelrail::{Inputs, Integrator, Parameters, Simulation};

struct Case {
    name: String,
    params: Parameters,
    integrator: Integrator,
    setup: f64,
    run: f64,
    kind: (Integrator, usize),
    dofs: usize,
}

fn case(name: &str, params: Parameters, integrator: Integrator) -> Case {
    Case { name: name.into(), params, integrator, setup: f64::MAX, run: f64::MAX, kind: (integrator, 0), dofs: 0 }
}

fn wheels(count: usize, moving: bool) -> Parameters {
    let mut p = Parameters::with_wheels(count);
    p.contact.moving = moving;
    p
}

/// One round of a case: set-up, then 1 s of simulated time.
fn round(case: &mut Case) {
    let inputs = Inputs::default();
    let t0 = Instant::now();
    let mut sim = Simulation::with_integrator(&case.params, &inputs, case.integrator).unwrap();
    case.setup = case.setup.min(t0.elapsed().as_secs_f64());
    case.kind = sim.integrator();
    case.dofs = sim.dof_count();
    let t1 = Instant::now();
    let mut peak: f64 = 0.0;
    for _ in 0..10_000 {
        sim.advance(1e-4, &inputs).unwrap();
        let outputs = sim.outputs();
        peak = peak.max(outputs.contact_force);
        std::hint::black_box(&outputs);
    }
    std::hint::black_box(peak);
    case.run = case.run.min(t1.elapsed().as_secs_f64());
}

fn main() {
    let quick = std::env::args().any(|a| a == "--quick");
    let rounds = if quick { 3 } else { 5 };
    let mut cases = vec![
        case("1 wheel stationary (paper case)", wheels(1, false), Integrator::Auto),
        case("1 wheel moving", wheels(1, true), Integrator::Auto),
        case("4 wheels stationary", wheels(4, false), Integrator::Auto),
        case("4 wheels moving", wheels(4, true), Integrator::Auto),
        case("8 wheels stationary", wheels(8, false), Integrator::Auto),
        case("8 wheels moving", wheels(8, true), Integrator::Auto),
        case("1 wheel moving, sparse reference", wheels(1, true), Integrator::Sparse),
        case("4 wheels moving, sparse reference", wheels(4, true), Integrator::Sparse),
    ];
    let mut continuous = Parameters::default();
    continuous.track.model = TrackModel::Continuous;
    cases.push(case("continuous track (convolution)", continuous, Integrator::Auto));
    for supports in [16, 32, 64] {
        let mut p = Parameters::default();
        p.track.support_count = supports;
        let absorbing = p.track.absorbing_bays;
        cases.push(case(&format!("sparse {supports}+2x{absorbing} supports x4"), p, Integrator::Sparse));
    }
    for _ in 0..rounds {
        for c in cases.iter_mut() {
            round(c);
        }
    }
    // The exact modal integrator of four stationary wheels (every mode: the set-up before the
    // truncated one), once: its set-up is the slow part.
    let mut exact = case("4 wheels stationary, exact modal", wheels(4, false), Integrator::Modal);
    if !quick {
        round(&mut exact);
    }
    let load = std::fs::read_to_string("/proc/loadavg").unwrap_or_default();
    println!("# best of {rounds} rounds; load average {}", load.split_whitespace().take(3).collect::<Vec<_>>().join(" "));
    println!("case,integrator,modes_or_dofs,dof,setup_ms,run_ms_per_simulated_s,us_per_step,times_real_time");
    for c in cases.iter().chain((!quick).then_some(&exact)) {
        println!(
            "{},{:?},{},{},{:.1},{:.2},{:.3},{:.0}",
            c.name,
            c.kind.0,
            c.kind.1,
            c.dofs,
            c.setup * 1e3,
            c.run * 1e3,
            c.run * 1e6 / 1e4,
            1.0 / c.run
        );
    }
    let run = |i: usize| cases[i].run;
    println!("# ratios in this run:");
    println!("#   1 wheel moving / stationary: {:.2} (target <= 2.5)", run(1) / run(0));
    println!("#   1 wheel moving: {:.2} ms per simulated s (target <= 10)", run(1) * 1e3);
    println!("#   4 wheels moving: {:.2} ms per simulated s (target <= 20)", run(3) * 1e3);
    println!("#   4 wheels moving / stationary: {:.2}", run(3) / run(2));
    println!("#   sparse / truncated, 1 wheel moving: {:.1}; 4 wheels moving: {:.1}", run(6) / run(1), run(7) / run(3));
    println!("#   4 wheels set-up: {:.0} ms (target <= 300)", cases[3].setup.max(cases[2].setup) * 1e3);
    if !quick {
        println!("#   exact modal / truncated set-up, 4 stationary wheels: {:.1}", exact.setup / cases[2].setup);
    }
}
