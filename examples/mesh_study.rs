//! Mesh study for the default mesh: paper-case peak contact force (Δt = 0.1 ms, 20 ms) for
//! several support counts and elements per bay, against a long, fine mesh.
//!
//! `cargo run --release --example mesh_study`
use wheelrail::{Inputs, Integrator, Parameters, Simulation};

/// Largest contact force of the first and of the second flat impact [N], and the static rail
/// deflection under the wheel [m].
fn peak(supports: i32, elements: i32) -> (f64, f64, f64, f64, usize) {
    let mut p = Parameters::default();
    p.track.support_count = supports;
    p.track.elements_per_bay = elements;
    let inputs = Inputs::default();
    let mut sim = Simulation::with_integrator(&p, &inputs, Integrator::Sparse).unwrap();
    let dofs = sim.dof_count();
    let deflection = sim.outputs().rail_displacement;
    // The flat comes round every 2πR/v = 136 ms: run over two impacts.
    let (mut first, mut second, mut least): (f64, f64, f64) = (0.0, 0.0, f64::MAX);
    for step in 0..1600 {
        sim.advance(1e-4, &inputs).unwrap();
        let f = sim.outputs().contact_force;
        if step < 800 {
            first = first.max(f);
            least = least.min(f);
        } else {
            second = second.max(f);
        }
    }
    (first, second, deflection, least, dofs)
}

fn main() {
    let reference = peak(100, 10);
    println!(
        "reference 100 supports x 10 elements ({} DOF, with the absorbing end layers): first impact {:.2} N (minimum {:.1} N), second {:.2} N",
        reference.4, reference.0, reference.3, reference.1
    );
    println!("supports,elementsPerBay,dof,first_peak_N,first_diff_percent,second_peak_N,second_diff_percent,static_mm,static_diff_percent,first_minimum_N");
    for supports in [6, 8, 10, 12, 14, 16, 20, 30] {
        for elements in [2, 4, 6] {
            let f = peak(supports, elements);
            println!(
                "{supports},{elements},{},{:.2},{:+.4},{:.2},{:+.4},{:.4},{:+.4},{:.1}",
                f.4,
                f.0,
                100.0 * (f.0 / reference.0 - 1.0),
                f.1,
                100.0 * (f.1 / reference.1 - 1.0),
                f.2 * 1e3,
                100.0 * (f.2 / reference.2 - 1.0),
                f.3
            );
        }
    }
}
