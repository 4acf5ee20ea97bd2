use wheelrail::{Inputs, Parameters, Simulation};
fn force_at(dt: f64, t: f64, moving_edge: bool) -> f64 {
    let mut p = Parameters::default();
    p.solver.time_step = dt;
    if moving_edge {
        p.flat.start_distance = 18.0 * 5.6e-3;
    }
    let inputs = Inputs::default();
    let mut sim = Simulation::new(&p, &inputs).unwrap();
    sim.advance(t, &inputs).unwrap();
    sim.outputs().contact_force
}
fn main() {
    for &t in &[6.4e-3, 7.2e-3, 8.0e-3, 10e-3] {
        let dts = [4e-5, 2e-5, 1e-5, 5e-6, 2.5e-6, 1.25e-6];
        let f: Vec<f64> = dts.iter().map(|&dt| force_at(dt, t, true)).collect();
        let r: Vec<f64> = (0..dts.len() - 2).map(|i| (f[i] - f[i + 1]).abs() / (f[i + 1] - f[i + 2]).abs()).collect();
        println!("t={t}: ratios {r:.3?}");
    }
}
