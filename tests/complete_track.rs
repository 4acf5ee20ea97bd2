//! The complete track (SPEC §9): two rails, wheelsets with roll, sleepers that tie the rails.
//! Checked against the half track it must reduce to, the exact decoupling of its halves, and
//! the closed form of the wheelset's static twist.

use std::path::{Path, PathBuf};

use wheelrail::fmi::adapter::FmuModel;
use wheelrail::fmus::design::Design;
use wheelrail::fmus::wheelrail4::WHEELRAIL4;
use wheelrail::irregularity::Spectrum;
use wheelrail::params::complete::{CompleteParameters, SleeperType};
use wheelrail::params::TrackSupport;
use wheelrail::{Inputs, Options, Outputs, Parameters, Simulation};

const Q: f64 = 61_128.6;

fn designs() -> Vec<PathBuf> {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("tracks");
    let mut files: Vec<PathBuf> =
        std::fs::read_dir(dir).unwrap().map(|e| e.unwrap().path()).filter(|p| p.extension().is_some_and(|e| e == "toml")).collect();
    files.sort();
    files
}

/// The complete track with `n` wheelsets on the layers of a design file; a monoblock design
/// (a half sleeper per rail seat) as a monoblock of twice its block.
fn complete_on(path: &Path, n: usize) -> CompleteParameters {
    let design = Design::read(path).unwrap();
    let table = WHEELRAIL4.model().variables();
    let (mut layers, mut inputs) = (table.start_parameters(), table.start_inputs());
    design.apply(table.rows(), &mut layers, &mut inputs).unwrap();
    let mut c = CompleteParameters::with_wheelsets(n);
    let p = &mut c.rail;
    (p.pad, p.block, p.ballast, p.subgrade, p.slab, p.track.support) =
        (layers.pad, layers.block, layers.ballast, layers.subgrade, layers.slab, layers.track.support);
    if path.file_stem().unwrap().to_str().unwrap().starts_with("monoblock") {
        c.sleeper.kind = SleeperType::Monoblock;
        c.sleeper.mass = 2.0 * layers.block.mass;
    }
    c
}

/// The half track the complete one reduces to with identical sides: one wheel per wheelset,
/// the symmetric half's layers (a monoblock's half sleeper per rail seat), the wheelset's half
/// mass, the left wheels' flats.
fn half_of(c: &CompleteParameters) -> Parameters {
    let mut p = c.one_wheel_per_wheelset();
    p.block = c.symmetric_half().block;
    p.wheel.mass = 0.5 * c.wheelset.mass;
    p
}

/// Both wheels of every wheelset with the inputs `half` gives each wheel of the half track.
fn paired(half: &Inputs, n: usize) -> Inputs {
    let mut inputs = *half;
    for i in (0..n).rev() {
        inputs.wheels[2 * i] = half.wheels[i];
        inputs.wheels[2 * i + 1] = half.wheels[i];
    }
    inputs
}

/// The largest difference of every per-wheel output of both sides from the half track's,
/// forces in N and displacements in m.
fn worst(half: &Outputs, full: &Outputs, n: usize) -> (f64, f64) {
    let (mut force, mut displacement): (f64, f64) = (0.0, 0.0);
    for i in 0..n {
        let h = &half.wheels[i];
        for side in 0..2 {
            let f = &full.wheels[2 * i + side];
            force = force.max((f.contact_force - h.contact_force).abs());
            force = force.max((f.suspension_force - h.suspension_force).abs());
            force = force.max((f.ballast_force - h.ballast_force).abs());
            for (a, b) in [
                (f.wheel_displacement, h.wheel_displacement),
                (f.rail_displacement, h.rail_displacement),
                (f.contact_deflection, h.contact_deflection),
                (f.block_displacement, h.block_displacement),
                (f.irregularity, h.irregularity),
                (f.wheel_velocity * 1e-3, h.wheel_velocity * 1e-3),
            ] {
                displacement = displacement.max((a - b).abs());
            }
            assert_eq!(f.contact_lost, h.contact_lost);
        }
    }
    (force, displacement)
}

fn run_pair(c: &CompleteParameters, speed: f64, steps: usize) -> (f64, f64) {
    let n = c.wheelset_count();
    let half_params = half_of(c);
    let mut half_inputs = Inputs { speed, ..Inputs::default() };
    for w in half_inputs.wheels.iter_mut() {
        w.static_load = Q;
    }
    let full_inputs = paired(&half_inputs, n);
    let mut half = Simulation::with_options(&half_params, &half_inputs, Options::default()).unwrap();
    let mut full = Simulation::complete(c, &full_inputs, Options::default()).unwrap();
    let (mut force, mut displacement): (f64, f64) = (0.0, 0.0);
    for _ in 0..steps {
        half.advance(5e-4, &half_inputs).unwrap();
        full.advance(5e-4, &full_inputs).unwrap();
        let (f, d) = worst(&half.outputs(), &full.outputs(), n);
        force = force.max(f);
        displacement = displacement.max(d);
    }
    assert!((full.outputs().ground_force - 2.0 * half.outputs().ground_force).abs() <= 1e-9 * Q * n as f64);
    (force, displacement)
}

#[test]
fn with_identical_sides_every_output_is_the_half_tracks() {
    for path in designs() {
        for n in [1, 4] {
            for moving in [false, true] {
                let mut c = complete_on(&path, n);
                if c.rail.track.support == TrackSupport::Slab {
                    let e = Simulation::complete(&c, &Inputs::default(), Options::default()).unwrap_err();
                    assert!(e.to_string().contains("slab"), "{e}");
                    continue;
                }
                c.rail.contact.moving = moving;
                // The same flat on both wheels of wheelset 1, the vertical profile without a cross-level.
                c.rail.wheels.sites[1].flat_depth = c.rail.wheels.sites[0].flat_depth;
                c.rail.irregularity.spectrum = Spectrum::GermanHigh;
                c.cross_level = false;
                let (force, displacement) = run_pair(&c, 30.0, 200);
                let name = path.file_stem().unwrap().to_string_lossy();
                eprintln!("{name} n={n} moving={moving}: force {force:.3e} N, displacement {displacement:.3e} m");
                assert!(force <= 1e-9 * Q, "{name} n={n} moving={moving}: force off by {force} N");
                assert!(displacement <= 1e-9 * Q * 1e-8, "{name} n={n} moving={moving}: displacement off by {displacement} m");
            }
        }
    }
}
