//! Communication steps as FMI hosts compute them: H_k = t_{k+1} − t_k with t_k = k·H (fmpy's
//! `simulate_fmu`), which is off from H by the round-off of t, not of H. Such a run must be the
//! run at constant H, bit for bit, with one internal step of exactly Δt per communication step
//! and one factorisation.
use wheelrail::params::TrackModel;
use wheelrail::{Inputs, Parameters, Simulation};

/// Runs the paper case for `count` communication steps, H_k from `interval(k)`, and returns the
/// contact force after each step [N] and the simulation.
fn run(params: &Parameters, count: usize, interval: impl Fn(usize) -> f64) -> (Vec<f64>, Simulation) {
    let inputs = Inputs::default();
    let mut sim = Simulation::new(params, &inputs).unwrap();
    let forces = (0..count)
        .map(|k| {
            sim.advance(interval(k), &inputs).unwrap();
            sim.outputs().contact_force
        })
        .collect();
    (forces, sim)
}

/// Returns the peak contact force of the run [N].
fn host_differences_equal_constant_steps(params: &Parameters) -> f64 {
    let h = params.solver.time_step;
    let count = 200; // 20 ms: the flat's impact and its aftermath
    let uneven = (0..count).filter(|&k| (k + 1) as f64 * h - k as f64 * h != h).count();
    assert!(uneven > 50, "the host's differences should differ from H by round-off ({uneven} of {count} do)");
    let (constant, reference) = run(params, count, |_| h);
    let (host, sim) = run(params, count, |k| (k + 1) as f64 * h - k as f64 * h);
    assert_eq!(host, constant, "H_k = t_(k+1) - t_k must give the constant-H run bit for bit");
    assert_eq!(sim.total_steps(), count as u64, "one internal step per communication step");
    assert_eq!(sim.factorisations(), reference.factorisations());
    host.iter().cloned().fold(0.0, f64::max)
}

#[test]
fn fmpy_communication_points_are_whole_steps_discrete() {
    let peak = host_differences_equal_constant_steps(&Parameters::default());
    assert!((peak / 147.4e3 - 1.0).abs() < 0.005, "peak {peak} N, SPEC §4: 147.4 kN at Δt = 0.1 ms");
}

#[test]
fn fmpy_communication_points_are_whole_steps_continuous() {
    let mut params = Parameters::default();
    params.track.model = TrackModel::Continuous;
    host_differences_equal_constant_steps(&params);
}

#[test]
fn a_step_longer_than_round_off_is_still_split() {
    let params = Parameters::default();
    let sim = Simulation::new(&params, &Inputs::default()).unwrap();
    let h = params.solver.time_step;
    assert_eq!(sim.substeps(h).unwrap(), (1, h));
    assert_eq!(sim.substeps(3.0 * h).unwrap(), (3, h));
    assert_eq!(sim.substeps(h * (1.0 + 1e-9)).unwrap().0, 2);
    assert_eq!(sim.substeps(0.5 * h).unwrap(), (1, 0.5 * h));
}
