//! Moving contact: sleeper-passing force at 18 m/s and the window shift against a long track.
//! `cargo run --release --example moving`
use wheelrail::{Inputs, Integrator, Options, Parameters, Simulation};

fn run(supports: i32, bays: usize, stop: f64) -> Vec<f64> {
    let mut p = Parameters::default();
    p.contact.moving = true;
    p.flat.depth = 0.0;
    p.track.support_count = supports;
    let inputs = Inputs::default();
    let mut sim = Simulation::with_options(&p, &inputs, Options { integrator: Integrator::Sparse, contact_bays: bays }).unwrap();
    let mut f = Vec::new();
    for _ in 0..(stop / 1e-4).round() as usize {
        sim.advance(1e-4, &inputs).unwrap();
        f.push(sim.outputs().contact_force);
    }
    f
}

fn main() {
    if std::env::args().nth(1).as_deref() == Some("debug") { debug(); return; }
    if std::env::args().nth(1).as_deref() == Some("states") { states(); return; }
    if std::env::args().nth(1).as_deref() == Some("isolate") { isolate(); return; }
    let reference = run(200, 60, 1.0);
    for n in [14, 20, 30, 40, 60] {
        let f = run(n, 1, 1.0);
        let worst = f.iter().zip(&reference).map(|(a, b)| (a - b).abs()).fold(0.0, f64::max);
        println!("window {n} supports: max |F - F_long| = {worst:.3e} N ({:.2e} of Q)", worst / 61128.6);
    }
    let tail = &reference[3000..];
    let (lo, hi) = tail.iter().fold((f64::MAX, f64::MIN), |(l, h), &x| (l.min(x), h.max(x)));
    println!("sleeper-passing swing {:.1} N ({:.1} .. {:.1})", hi - lo, lo, hi);
}

#[allow(dead_code)]
pub fn debug() {
    let reference = run(200, 60, 0.1);
    let f = run(14, 1, 0.1);
    for i in (0..1000).step_by(20) {
        println!("t={:.4} long {:.2} window {:.2}", (i + 1) as f64 * 1e-4, reference[i], f[i]);
    }
}

#[allow(dead_code)]
pub fn isolate() {
    for n in [30, 60] {
        let no_shift = run(n, 100, 0.4);
        let shifting = run(n, 1, 0.4);
        let worst = no_shift.iter().zip(&shifting).map(|(a, b)| (a - b).abs()).fold(0.0, f64::max);
        let first = no_shift.iter().zip(&shifting).position(|(a, b)| (a - b).abs() > 1e-6 * 61128.6);
        println!("window {n}: shifting vs not: max {worst:.3e} N, first > 1e-6 Q at step {first:?}");
    }
}

#[allow(dead_code)]
pub fn states() {
    use wheelrail::model::TrackState;
    let mut p = Parameters::default();
    p.contact.moving = true;
    p.flat.depth = 0.0;
    p.track.support_count = 60;
    let inputs = Inputs::default();
    let mut a = Simulation::with_options(&p, &inputs, Options { integrator: Integrator::Sparse, contact_bays: 1 }).unwrap();
    let mut b = Simulation::with_options(&p, &inputs, Options { integrator: Integrator::Sparse, contact_bays: 100 }).unwrap();
    for step in 0..200 {
        a.advance(1e-4, &inputs).unwrap();
        b.advance(1e-4, &inputs).unwrap();
        let (sa, sb) = (a.save_state(), b.save_state());
        if sa.shifts == 1 && step % 4 == 0 {
            let (TrackState::Physical(ua), TrackState::Physical(ub)) = (&sa.track, &sb.track) else { panic!() };
            let nodes = 60 * 4 + 1;
            let mut worst = (0.0f64, 0usize);
            let mut worst_v = (0.0f64, 0usize);
            for i in 0..(2 * nodes - 8) {
                let d = (ua.displacement[i] - ub.displacement[i + 8]).abs();
                if d > worst.0 { worst = (d, i); }
                let dv = (ua.velocity[i] - ub.velocity[i + 8]).abs();
                if dv > worst_v.0 { worst_v = (dv, i); }
            }
            println!("step {step}: F {:.3} vs {:.3}; worst du {:.3e} at dof {} ; worst dv {:.3e} at dof {}", sa.contact_force, sb.contact_force, worst.0, worst.1, worst_v.0, worst_v.1);
        }
    }
}
