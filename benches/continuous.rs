//! Criterion benchmarks of the continuous (analytical) track: one internal step against the FE
//! track's, and whole runs of 0.1 s and 10 s, whose cost per step must be the same (the
//! convolution keeps a fixed number of past forces).
//!
//! `cargo bench --bench continuous`.

use criterion::{criterion_group, criterion_main, BatchSize, Criterion, Throughput};
use wheelrail::params::TrackModel;
use wheelrail::{Inputs, Parameters, Simulation};

fn continuous() -> Parameters {
    let mut p = Parameters::default();
    p.track.model = TrackModel::Continuous;
    p
}

fn one_step(c: &mut Criterion) {
    let mut group = c.benchmark_group("continuous_step");
    let inputs = Inputs::default();
    for (name, p) in [("fe-default", Parameters::default()), ("continuous", continuous())] {
        let mut sim = Simulation::new(&p, &inputs).unwrap();
        // Past the flat's first passage, so every step solves a live contact.
        sim.advance(6e-3, &inputs).unwrap();
        let (integrator, size) = sim.integrator();
        group.bench_function(format!("{name} ({integrator:?}, {size})"), |b| b.iter(|| sim.advance(1e-4, &inputs).unwrap()));
    }
    group.finish();
}

fn whole_runs(c: &mut Criterion) {
    let mut group = c.benchmark_group("continuous_run");
    group.sample_size(10);
    let inputs = Inputs::default();
    let p = continuous();
    for stop in [0.1, 10.0] {
        let steps = (stop / p.solver.time_step).round() as u64;
        group.throughput(Throughput::Elements(steps));
        group.bench_function(format!("{stop} s ({steps} steps)"), |b| {
            b.iter_batched(
                || Simulation::new(&p, &inputs).unwrap(),
                |mut sim| {
                    sim.advance(stop, &inputs).unwrap();
                    sim
                },
                BatchSize::PerIteration,
            )
        });
    }
    group.finish();
}

criterion_group!(benches, one_step, whole_runs);
criterion_main!(benches);
