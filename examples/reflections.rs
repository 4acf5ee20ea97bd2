//! How much a finite track's ends change the paper case's force history (Δt = 0.1 ms, 0.16 s):
//! the default 16 supports with and without the absorbing end layers (`track.absorbingBays`),
//! against a 200-support track whose ends are too far for anything to come back in that time.
//! `cargo run --release --example reflections`
use wheelrail::{Inputs, Integrator, Parameters, Simulation};

const STEPS: usize = 1600;

fn history(supports: i32, absorbing_bays: i32) -> Vec<f64> {
    let mut p = Parameters::default();
    p.track.support_count = supports;
    p.track.absorbing_bays = absorbing_bays;
    let inputs = Inputs::default();
    let mut sim = Simulation::with_integrator(&p, &inputs, Integrator::Sparse).unwrap();
    (0..STEPS)
        .map(|_| {
            sim.advance(1e-4, &inputs).unwrap();
            sim.outputs().contact_force
        })
        .collect()
}

fn main() {
    let reference = history(200, 12);
    println!("reference: 200 supports + 2·12 absorbing, {STEPS} steps of 0.1 ms");
    for (supports, absorbing) in [(8, 12), (16, 0), (16, 4), (16, 8), (16, 12), (16, 20), (30, 0), (30, 12)] {
        let f = history(supports, absorbing);
        let (worst, at) =
            f.iter().zip(&reference).enumerate().map(|(i, (a, b))| ((a - b).abs(), i)).fold((0.0, 0), |m, x| if x.0 > m.0 { x } else { m });
        println!("{supports:>3} supports + 2·{absorbing:<2} absorbing: max |ΔF| {worst:8.1} N at {:6.1} ms", (at + 1) as f64 * 0.1);
    }
}
