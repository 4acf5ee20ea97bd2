//! Criterion benchmarks: one internal step, and a whole 1 s paper-case run, for the modal
//! (default) and sparse (reference) integrators and three track sizes.
//!
//! `cargo bench --bench step` prints the figures the README quotes.

use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion};
use wheelrail::{Inputs, Integrator, Parameters, Simulation};

fn parameters(supports: i32) -> Parameters {
    let mut p = Parameters::default();
    p.track.support_count = supports;
    p
}

fn one_step(c: &mut Criterion) {
    let mut group = c.benchmark_group("step");
    let inputs = Inputs::default();
    // 16, 32 and 64 supports (plus the 2 × 12 absorbing ones the default adds).
    for supports in [16, 32, 64] {
        for (name, integrator) in [("modal", Integrator::Modal), ("sparse", Integrator::Sparse)] {
            let p = parameters(supports);
            let mut sim = Simulation::with_integrator(&p, &inputs, integrator).unwrap();
            let dofs = sim.dof_count();
            // Past the flat's first passage, so every step solves a live contact.
            sim.advance(6e-3, &inputs).unwrap();
            group.bench_with_input(BenchmarkId::new(name, format!("{supports}x4 ({dofs} DOF)")), &(), |b, _| {
                b.iter(|| sim.advance(1e-4, &inputs).unwrap())
            });
        }
    }
    group.finish();
}

fn moving_step(c: &mut Criterion) {
    let mut group = c.benchmark_group("moving");
    let inputs = Inputs::default();
    // Both carry the same absorbing end layers (`track.absorbingBays`), so the same
    // supportCount gives the same DOF count moving or not.
    for (moving, supports) in [(false, 16), (true, 16)] {
        let mut p = Parameters::default();
        p.contact.moving = moving;
        p.track.support_count = supports;
        let mut sim = Simulation::with_integrator(&p, &inputs, Integrator::Sparse).unwrap();
        let dofs = sim.dof_count();
        sim.advance(6e-3, &inputs).unwrap();
        let name = if moving { "sparse-moving" } else { "sparse-stationary" };
        group.bench_function(format!("{name} ({dofs} DOF)"), |b| b.iter(|| sim.advance(1e-4, &inputs).unwrap()));
    }
    group.finish();
}

fn whole_run(c: &mut Criterion) {
    let mut group = c.benchmark_group("paper_case_1s");
    group.sample_size(20);
    let inputs = Inputs::default();
    for (name, integrator) in [("modal", Integrator::Modal), ("sparse", Integrator::Sparse)] {
        // Built once (the modal basis takes longer to build than the run); each iteration
        // restores the static start, as a sweep restoring an FMU state does.
        let mut sim = Simulation::with_integrator(&Parameters::default(), &inputs, integrator).unwrap();
        let start = sim.save_state();
        group.bench_function(name, |b| {
            b.iter(|| {
                sim.restore_state(&start).unwrap();
                // 1 s of simulated time in 0.1 ms communication steps, outputs read each step.
                let mut peak: f64 = 0.0;
                for _ in 0..10_000 {
                    sim.advance(1e-4, &inputs).unwrap();
                    peak = peak.max(sim.outputs().contact_force);
                }
                peak
            })
        });
    }
    group.finish();
}

criterion_group!(benches, one_step, moving_step, whole_run);
criterion_main!(benches);
