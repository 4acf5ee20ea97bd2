//! Criterion benchmarks of the track irregularity: the cost of one `TrackIrregularity::at(x)`
//! as a time-stepping run calls it (x moving on by v·Δt per call), over the whole table (x
//! jumping, so most look-ups miss the cache), for the perfect rail, and the one-off cost of
//! building a realisation.
//!
//! `cargo bench --bench irregularity` (ns per call: criterion's "time" per iteration).

use std::hint::black_box;

use criterion::{criterion_group, criterion_main, Criterion};
use wheelrail::irregularity::{IrregularityParameters, Spectrum, TrackIrregularity};

fn german_high() -> IrregularityParameters {
    IrregularityParameters { spectrum: Spectrum::GermanHigh, ..Default::default() }
}

fn evaluation(c: &mut Criterion) {
    let mut group = c.benchmark_group("irregularity_at");
    let rail = TrackIrregularity::new(&german_high()).unwrap();
    // 30 m/s at Δt = 0.1 ms: 3 mm per call, the time stepping's pattern.
    let mut x = 0.0;
    group.bench_function("moving x (3 mm per call)", |b| {
        b.iter(|| {
            x += 3e-3;
            black_box(rail.at(black_box(x)))
        })
    });
    // A jump of 0.618 period per call: the table's cache lines are not reused.
    let jump = 0.618_034 * rail.period().unwrap();
    let mut y = 0.0;
    group.bench_function("jumping x (cache misses)", |b| {
        b.iter(|| {
            y += jump;
            black_box(rail.at(black_box(y)))
        })
    });
    let none = TrackIrregularity::new(&IrregularityParameters::default()).unwrap();
    let mut z = 0.0;
    group.bench_function("spectrum none", |b| {
        b.iter(|| {
            z += 3e-3;
            black_box(none.at(black_box(z)))
        })
    });
    group.finish();
}

fn generation(c: &mut Criterion) {
    let mut group = c.benchmark_group("irregularity_new");
    group.sample_size(10);
    let p = german_high();
    group.bench_function("default band (65536 points, 4062 cosines)", |b| b.iter(|| TrackIrregularity::new(black_box(&p)).unwrap()));
    group.finish();
}

criterion_group!(benches, evaluation, generation);
criterion_main!(benches);
