//! The four-wheel coach side of SPEC §7.1 on the default four-wheel track: static deflection
//! under each wheel, the paper case with the flat on wheel 1 (stationary contacts), and the
//! moving coach without flats (sleeper passing at v/a).
//!
//! `cargo run --release --example coach`

use std::time::Instant;

use wheelrail::{Inputs, Parameters, Simulation};

fn run(p: &Parameters, time: f64) -> (Vec<f64>, Vec<f64>, f64) {
    let inputs = Inputs::default();
    let mut sim = Simulation::new(p, &inputs).unwrap();
    let n = p.wheel_count();
    let (mut peak, mut low) = (vec![f64::MIN; n], vec![f64::MAX; n]);
    let steps = (time / 1e-4).round() as usize;
    let start = Instant::now();
    for _ in 0..steps {
        sim.advance(1e-4, &inputs).unwrap();
        let o = sim.outputs();
        for i in 0..n {
            peak[i] = peak[i].max(o.wheels[i].contact_force);
            low[i] = low[i].min(o.wheels[i].contact_force);
        }
    }
    (peak, low, start.elapsed().as_secs_f64() / steps as f64)
}

fn main() {
    let p = Parameters::with_wheels(4);
    let sim = Simulation::new(&p, &Inputs::default()).unwrap();
    let o = sim.outputs();
    println!(
        "four-wheel default track: {} supports + 2 x {} absorbing, {} DOF, integrator {:?}",
        p.track.support_count,
        p.track.absorbing_bays,
        sim.dof_count(),
        sim.integrator()
    );
    for i in 0..4 {
        println!(
            "wheel {}: static rail deflection {:.4} mm, contact force {:.3} N",
            i + 1,
            o.wheels[i].rail_displacement * 1e3,
            o.wheels[i].contact_force
        );
    }
    let (peak, low, per_step) = run(&p, 0.02);
    for i in 0..4 {
        println!("paper case, stationary: wheel {} force {:.2} .. {:.2} kN", i + 1, low[i] / 1e3, peak[i] / 1e3);
    }
    println!("  {:.2} us per step", per_step * 1e6);
    let mut moving = p;
    moving.contact.moving = true;
    for i in 0..4 {
        moving.wheels.sites[i].flat_depth = Some(0.0);
    }
    let (peak, low, per_step) = run(&moving, 0.3);
    for i in 0..4 {
        println!("moving coach, no flat: wheel {} swing {:.1} N", i + 1, peak[i] - low[i]);
    }
    println!("  {:.2} us per step", per_step * 1e6);
}
