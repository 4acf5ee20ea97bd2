//! Runs the paper case and prints the peak and minimum contact force.
use wheelrail::{Inputs, Integrator, Parameters, Simulation};

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let dt: f64 = args.get(1).map(|s| s.parse().unwrap()).unwrap_or(1e-4);
    let integrator = match args.get(2).map(String::as_str) {
        Some("sparse") => Integrator::Sparse,
        Some("modal") => Integrator::Modal,
        _ => Integrator::Auto,
    };
    let mut p = Parameters::default();
    p.solver.time_step = dt;
    if let Some(n) = args.get(3) {
        p.track.support_count = n.parse().unwrap();
    }
    if let Some(e) = args.get(4) {
        p.track.elements_per_bay = e.parse().unwrap();
    }
    let inputs = Inputs::default();
    let t0 = std::time::Instant::now();
    let mut sim = Simulation::with_integrator(&p, &inputs, integrator).unwrap();
    let setup = t0.elapsed();
    let o = sim.outputs();
    println!(
        "static rail {:.4} mm, f0 {:.4e} m/N, stiffness {:.3} MN/m, integrator {:?}",
        o.rail_displacement * 1e3,
        sim.static_flexibility(),
        1e-6 / sim.static_flexibility(),
        sim.integrator()
    );
    let (mut peak, mut min, mut tpeak) = (0.0f64, f64::MAX, 0.0);
    let t1 = std::time::Instant::now();
    let steps = (0.02 / dt).round() as usize;
    for _ in 0..steps {
        sim.advance(dt, &inputs).unwrap();
        let o = sim.outputs();
        if o.contact_force > peak {
            peak = o.contact_force;
            tpeak = sim.time();
        }
        min = min.min(o.contact_force);
    }
    println!("peak {:.2} kN at {:.3} ms, min {:.3} kN; setup {:?}, run {:?}", peak / 1e3, tpeak * 1e3, min / 1e3, setup, t1.elapsed());
}
