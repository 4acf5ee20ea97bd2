//! Helpers shared by the physics test binaries.

use wheelrail::{Inputs, Integrator, Parameters, Simulation};

/// Peak and minimum contact force [N] over `stop` seconds of the default inputs, sampled at
/// every internal step.
pub fn force_extremes(p: &Parameters, stop: f64, integrator: Integrator) -> (f64, f64) {
    let inputs = Inputs::default();
    let mut sim = Simulation::with_integrator(p, &inputs, integrator).unwrap();
    let dt = p.solver.time_step;
    let (mut peak, mut min) = (f64::MIN, f64::MAX);
    for _ in 0..(stop / dt).round() as usize {
        sim.advance(dt, &inputs).unwrap();
        let f = sim.outputs().contact_force;
        peak = peak.max(f);
        min = min.min(f);
    }
    (peak, min)
}
