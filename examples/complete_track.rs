//! The complete track's figure (docs/complete-track.md): the paper's flat (0.2 mm deep, 25 mm
//! long) on wheelset 1's left wheel only, its right wheel round, one wheelset at 18 m/s,
//! stationary contact, Δt = 0.1 ms for 30 ms, on four tracks:
//! - `biblock`: the defaults (tie bar k_t = 1.5 MN/m, wheelset roll inertia I = 384 kg·m²,
//!   suspensions at ±a = ±1.0 m);
//! - `no_tie_bar`: the same with k_t = 0 (the sides coupled through the axle only);
//! - `decoupled`: k_t = 0, I = m b², a = b (the two halves are the same system: the sides
//!   decouple exactly);
//! - `monoblock`: tracks/monoblock.toml's layers under a monoblock of twice its half sleeper,
//!   I_s = m_s L²/12 (L = 2.6 m), the wheelset's defaults.
//!
//! Prints, per case, the flat wheel's peak and swing and the other wheel's largest |F − Q| and
//! its time; then the half track of the paper (`Simulation::new` with the defaults) for the
//! flat wheel's peak; then runs that isolate each coupling, everything else decoupled: the
//! wheelset's roll inertia, its suspensions' lever (and the same without the suspension's
//! dashpot, which shows the lever acts through it), the tie bar, the monoblock's roll (and, to
//! show what it would do, a quarter of it). Writes every step's contact forces to
//! results/complete-track-flat.csv, which examples/complete_track_plot.py draws.
//!
//! `cargo run --release --example complete_track`

use std::fmt::Write as _;
use std::path::Path;

use wheelrail::fmi::adapter::FmuModel;
use wheelrail::fmus::design::Design;
use wheelrail::fmus::wheelrail4::WHEELRAIL4;
use wheelrail::params::complete::{CompleteParameters, SleeperType};
use wheelrail::{Inputs, Options, Parameters, Simulation};

/// Time step and output interval Δt [s].
const STEP: f64 = 1e-4;
/// Recorded duration [s].
const DURATION: f64 = 0.030;
/// Length of the uniform monoblock sleeper whose roll inertia is m_s L²/12 [m].
const SLEEPER_LENGTH: f64 = 2.6;

/// The complete track with one wheelset on tracks/monoblock.toml's layers (pad, block, ballast,
/// subgrade, as tests/complete_track.rs reads a design), as a monoblock of twice its half
/// sleeper with the roll inertia of a uniform sleeper.
fn monoblock() -> CompleteParameters {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("tracks/monoblock.toml");
    let design = Design::read(&path).expect("tracks/monoblock.toml");
    let table = WHEELRAIL4.model().variables();
    let (mut layers, mut inputs) = (table.start_parameters(), table.start_inputs());
    design.apply(table.rows(), &mut layers, &mut inputs).expect("tracks/monoblock.toml applies");
    let mut c = CompleteParameters::with_wheelsets(1);
    let p = &mut c.rail;
    (p.pad, p.block, p.ballast, p.subgrade, p.slab, p.track.support) =
        (layers.pad, layers.block, layers.ballast, layers.subgrade, layers.slab, layers.track.support);
    c.sleeper.kind = SleeperType::Monoblock;
    c.sleeper.mass = 2.0 * layers.block.mass;
    c.sleeper.roll_inertia = c.sleeper.mass * SLEEPER_LENGTH * SLEEPER_LENGTH / 12.0;
    c
}

/// A wheelset whose halves are the same system: roll inertia m b², suspensions at the wheels.
fn decoupled_wheelset(mut c: CompleteParameters) -> CompleteParameters {
    let b = c.half_gauge();
    c.wheelset.roll_inertia = c.wheelset.mass * b * b;
    c.lateral_semi_spacing = b;
    c
}

/// Both wheels' contact forces [N] (flat wheel, other wheel) after each step.
fn run(c: &CompleteParameters, inputs: &Inputs, steps: usize) -> Vec<[f64; 2]> {
    let mut sim = Simulation::complete(c, inputs, Options::default()).expect("a valid complete track");
    (0..steps)
        .map(|_| {
            sim.advance(STEP, inputs).expect("a step");
            let o = sim.outputs();
            [o.wheels[0].contact_force, o.wheels[1].contact_force]
        })
        .collect()
}

/// What the table reports of one run: the flat wheel's peak [N] and its time [s], its swing
/// max |F − Q| [N], the other wheel's F − Q where |F − Q| is largest [N] and its time [s].
struct Summary {
    peak: f64,
    peak_time: f64,
    flat_swing: f64,
    other_change: f64,
    other_time: f64,
}

fn summary(forces: &[[f64; 2]], q: f64) -> Summary {
    let time = |i: usize| (i + 1) as f64 * STEP;
    let mut s = Summary { peak: 0.0, peak_time: 0.0, flat_swing: 0.0, other_change: 0.0, other_time: 0.0 };
    for (i, [flat, other]) in forces.iter().enumerate() {
        if *flat > s.peak {
            (s.peak, s.peak_time) = (*flat, time(i));
        }
        s.flat_swing = s.flat_swing.max((flat - q).abs());
        if (other - q).abs() > s.other_change.abs() {
            (s.other_change, s.other_time) = (other - q, time(i));
        }
    }
    s
}

fn print_row(name: &str, s: &Summary) {
    let swing = s.other_change.abs();
    let other = if swing >= 1.0 { format!("{swing:.1}") } else { format!("{swing:.2e}") };
    let share = 100.0 * swing / s.flat_swing;
    let share = if share >= 1e-3 { format!("{share:.3}") } else { format!("{share:.1e}") };
    let sign = if s.other_change < 0.0 { "below Q" } else { "above Q" };
    println!(
        "{name:<34} {:>9.2} kN {:>7.2} ms {:>10.2} kN {other:>10} N {share:>8} % {:>7.2} ms ({sign})",
        s.peak / 1e3,
        s.peak_time * 1e3,
        s.flat_swing / 1e3,
        s.other_time * 1e3
    );
}

fn main() {
    let steps = (DURATION / STEP).round() as usize;
    let inputs = Inputs::default();
    let q = inputs.wheels[0].static_load;

    let biblock = CompleteParameters::with_wheelsets(1);
    let mut no_tie_bar = biblock;
    no_tie_bar.sleeper.tie_bar_stiffness = 0.0;
    let decoupled = decoupled_wheelset(no_tie_bar);
    let monoblock = monoblock();
    for c in [&biblock, &no_tie_bar, &decoupled, &monoblock] {
        assert_eq!(c.rail.solver.time_step, STEP);
        assert!(!c.rail.contact.moving);
    }
    let cases = [
        ("biblock", "(a) bi-block, defaults", biblock),
        ("no_tie_bar", "(b) bi-block, no tie bar", no_tie_bar),
        ("decoupled", "(c) decoupled reference", decoupled),
        ("monoblock", "(d) monoblock", monoblock),
    ];

    println!("flat 0.2 mm × 25 mm on wheelset 1's left wheel, 18 m/s, stationary contact, Δt = 0.1 ms, 30 ms, Q = {:.1} kN", q / 1e3);
    println!("{:<34} {:>12} {:>10} {:>13} {:>12} {:>10} {:>10}", "case", "flat peak", "at", "flat swing", "other |F−Q|", "of swing", "at");
    let runs: Vec<Vec<[f64; 2]>> = cases.iter().map(|(_, _, c)| run(c, &inputs, steps)).collect();
    for ((_, name, _), forces) in cases.iter().zip(&runs) {
        print_row(name, &summary(forces, q));
    }

    // The paper's half track: one wheel of 311 kg on one rail.
    let paper = Parameters::default();
    let mut half = Simulation::new(&paper, &inputs).expect("the paper case");
    let half_forces: Vec<f64> = (0..steps)
        .map(|_| {
            half.advance(STEP, &inputs).expect("a step");
            half.outputs().contact_force
        })
        .collect();
    let (half_peak, half_at) =
        half_forces.iter().enumerate().fold((0.0f64, 0usize), |(p, at), (i, &f)| if f > p { (f, i) } else { (p, at) });
    println!("half track (paper case)            {:>9.2} kN {:>7.2} ms", half_peak / 1e3, (half_at + 1) as f64 * STEP * 1e3);
    let worst = half_forces.iter().zip(&runs[2]).map(|(h, [f, _])| (h - f).abs()).fold(0.0, f64::max);
    println!("decoupled flat wheel against the half track, every step: largest difference {worst:.2e} N");
    for ((_, name, _), forces) in cases.iter().zip(&runs) {
        let peak = summary(forces, q).peak;
        println!(
            "  {name:<32} flat wheel's peak {:+.2} kN ({:+.3} %) against the half track",
            (peak - half_peak) / 1e3,
            100.0 * (peak / half_peak - 1.0)
        );
    }

    // Each coupling on its own, everything else decoupled: the wheelset's roll inertia, its
    // suspensions' lever, the tie bar, the monoblock's roll (and a quarter of it).
    println!("each coupling alone (the rest decoupled: k_t = 0, I = m b², a = b):");
    let tie_bar_only = decoupled_wheelset(biblock);
    let sleeper_only = decoupled_wheelset(monoblock);
    let mut quarter_roll = sleeper_only;
    quarter_roll.sleeper.roll_inertia *= 0.25;
    let mut inertia_only = decoupled_wheelset(no_tie_bar);
    inertia_only.wheelset.roll_inertia = no_tie_bar.wheelset.roll_inertia;
    let mut lever_only = decoupled_wheelset(no_tie_bar);
    lever_only.lateral_semi_spacing = no_tie_bar.lateral_semi_spacing;
    let mut undamped_lever = lever_only;
    undamped_lever.rail.suspension.damping = 0.0;
    let mut alone = Vec::new();
    for (name, c) in [
        ("roll inertia 384 kg·m² only", inertia_only),
        ("suspensions at ±1.0 m only", lever_only),
        ("  the same with c_r = 0", undamped_lever),
        ("tie bar 1.5 MN/m only", tie_bar_only),
        ("monoblock I_s = m_s L²/12 only", sleeper_only),
        ("monoblock I_s / 4 only", quarter_roll),
    ] {
        let s = summary(&run(&c, &inputs, steps), q);
        print_row(name, &s);
        alone.push(s);
    }
    let (coupled, own) = (summary(&runs[3], q).peak, alone[4].peak);
    println!(
        "(d) monoblock's flat wheel against the same track with the decoupled wheelset: {:+.2} kN ({:+.3} %)",
        (coupled - own) / 1e3,
        100.0 * (coupled / own - 1.0)
    );

    let mut csv = String::from("time_s,half_track_N");
    for (key, _, _) in &cases {
        write!(csv, ",{key}_flat_N,{key}_other_N").unwrap();
    }
    csv.push('\n');
    for (i, h) in half_forces.iter().enumerate() {
        write!(csv, "{:.4},{h:.3}", (i + 1) as f64 * STEP).unwrap();
        for forces in &runs {
            write!(csv, ",{:.3},{:.6}", forces[i][0], forces[i][1]).unwrap();
        }
        csv.push('\n');
    }
    let out = Path::new(env!("CARGO_MANIFEST_DIR")).join("results/complete-track-flat.csv");
    std::fs::create_dir_all(out.parent().unwrap()).unwrap();
    std::fs::write(&out, csv).unwrap();
    println!("wrote {}", out.display());
}
