//! The complete track (SPEC §9): two rails, wheelsets with roll, sleepers that tie the rails.
//! Checked against the half track it must reduce to, the exact decoupling of its halves, and
//! the closed form of the wheelset's static twist.

use std::path::{Path, PathBuf};

use wheelrail::fmi::adapter::FmuModel;
use wheelrail::fmus::design::Design;
use wheelrail::fmus::wheelrail4::WHEELRAIL4;
use wheelrail::irregularity::Spectrum;
use wheelrail::params::complete::{CompleteParameters, SleeperType};
use wheelrail::params::{TrackSupport, VehicleModel};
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
    // The car's bodies (0 = 0 without one): bounce and pitch as the half coach's, no roll.
    let (hb, fb) = (&half.car_body, &full.car_body);
    for (a, b) in
        [(fb.displacement, hb.displacement), (fb.pitch, hb.pitch), (fb.acceleration * 1e-3, hb.acceleration * 1e-3), (fb.roll, 0.0)]
    {
        displacement = displacement.max((a - b).abs());
    }
    for (h, f) in half.bogies.iter().zip(&full.bogies) {
        for (a, b) in [(f.displacement, h.displacement), (f.pitch, h.pitch), (f.roll, 0.0)] {
            displacement = displacement.max((a - b).abs());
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
                if moving && c.rail.track.support == TrackSupport::Slab && c.rail.slab.length > 0.0 {
                    continue; // (a jointed slab does not repeat bay by bay: stationary contacts only)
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

#[test]
fn with_identical_sides_the_whole_coach_is_the_half_coach_on_each_rail() {
    for path in designs() {
        for moving in [false, true] {
            let mut c = complete_on(&path, 4);
            if moving && c.rail.track.support == TrackSupport::Slab && c.rail.slab.length > 0.0 {
                continue; // (as above)
            }
            c.rail.contact.moving = moving;
            c.rail.vehicle.model = VehicleModel::Car;
            c.rail.wheels.sites[1].flat_depth = c.rail.wheels.sites[0].flat_depth;
            c.rail.irregularity.spectrum = Spectrum::GermanHigh;
            c.cross_level = false;
            assert_eq!(half_of(&c).vehicle.car, c.coach.half_coach());
            let (force, displacement) = run_pair(&c, 30.0, 200);
            let name = path.file_stem().unwrap().to_string_lossy();
            eprintln!("{name} with the coach, moving={moving}: force {force:.3e} N, displacement {displacement:.3e} m");
            assert!(force <= 1e-9 * Q, "{name} moving={moving}: force off by {force} N");
            assert!(displacement <= 1e-9 * Q * 1e-8, "{name} moving={moving}: displacement off by {displacement} m");
        }
    }
}

/// Runs `c` at `speed` with every wheel loaded by Q for `steps` steps of 0.5 ms; returns each
/// wheel's largest |F − Q| [N].
fn swings(c: &CompleteParameters, speed: f64, steps: usize) -> Vec<f64> {
    let n = 2 * c.wheelset_count();
    let mut inputs = Inputs { speed, ..Inputs::default() };
    for w in inputs.wheels.iter_mut() {
        w.static_load = Q;
    }
    let mut run = Simulation::complete(c, &inputs, Options::default()).unwrap();
    let mut swing = vec![0.0f64; n];
    for _ in 0..steps {
        run.advance(5e-4, &inputs).unwrap();
        for (s, w) in swing.iter_mut().zip(&run.outputs().wheels[..n]) {
            *s = s.max((w.contact_force - Q).abs());
        }
    }
    swing
}

/// Every wheel's contact force [N] after each of `steps` steps of 0.5 ms at `speed`, every
/// wheel loaded by Q.
fn forces(c: &CompleteParameters, speed: f64, steps: usize) -> Vec<Vec<f64>> {
    let n = 2 * c.wheelset_count();
    let mut inputs = Inputs { speed, ..Inputs::default() };
    for w in inputs.wheels.iter_mut() {
        w.static_load = Q;
    }
    let mut run = Simulation::complete(c, &inputs, Options::default()).unwrap();
    (0..steps)
        .map(|_| {
            run.advance(5e-4, &inputs).unwrap();
            run.outputs().wheels[..n].iter().map(|w| w.contact_force).collect()
        })
        .collect()
}

/// Independent blocks, a wheelset of roll inertia m b² with its suspensions at its wheels:
/// the halves are the same system, the sides decouple, and a one-sided flat leaves the other
/// wheel at its static force.
#[test]
fn independent_blocks_and_a_wheelset_of_inertia_m_b2_decouple_the_sides() {
    for (n, moving) in [(1, false), (4, true)] {
        let mut c = CompleteParameters::with_wheelsets(n);
        c.rail.contact.moving = moving;
        c.sleeper.tie_bar_stiffness = 0.0;
        c.wheelset.roll_inertia = c.wheelset.mass * 0.75 * 0.75;
        c.lateral_semi_spacing = 0.75;
        // The other wheel against the same run without the flat (moving wheels feel the
        // sleepers pass whatever the flat does).
        let with_flat = forces(&c, 18.0, 120);
        let mut round = c;
        round.rail.wheels.sites[0].flat_depth = Some(0.0);
        let without = forces(&round, 18.0, 120);
        let impact = with_flat.iter().zip(&without).map(|(a, b)| (a[0] - b[0]).abs()).fold(0.0, f64::max);
        let other = with_flat.iter().zip(&without).map(|(a, b)| (a[1] - b[1]).abs()).fold(0.0, f64::max);
        eprintln!("decoupled n={n} moving={moving}: flat wheel {impact:.0} N, other wheel {other:.3e} N");
        assert!(impact > 0.5 * Q, "the flat's impact: {impact} N");
        assert!(other <= 1e-9 * Q, "the other wheel moved by {other} N");
    }
}

/// With the defaults (tie bar, the real roll inertia, suspensions at ±1 m) and on monoblock
/// track the other wheel feels the impact, through the axle and the sleeper; measured here
/// and quoted in docs/complete-track.md.
#[test]
fn with_the_defaults_the_other_wheel_feels_the_flat() {
    let biblock = CompleteParameters::with_wheelsets(1);
    let mut monoblock = complete_on(&Path::new(env!("CARGO_MANIFEST_DIR")).join("tracks/monoblock.toml"), 1);
    monoblock.sleeper.roll_inertia = monoblock.sleeper.mass * 2.6 * 2.6 / 12.0;
    let mut axle_only = biblock;
    axle_only.sleeper.tie_bar_stiffness = 0.0;
    for (name, c) in [("bi-block", biblock), ("bi-block without tie bar", axle_only), ("monoblock", monoblock)] {
        let swing = swings(&c, 18.0, 120);
        eprintln!("{name}: flat wheel {:.0} N, other wheel {:.1} N ({:.3} %)", swing[0], swing[1], 100.0 * swing[1] / swing[0]);
        assert!(swing[1] > 1e-6 * Q && swing[1] < 0.2 * swing[0], "{name}: {swing:?}");
    }
}

/// A static cross-level step ±e under a wheelset whose bogie points are held: the wheelset
/// rolls, and each wheel's load changes by the primary suspension's roll stiffness
/// k_φ = 2 k_r a² over the lever, ΔF = ∓ k_φ (e/b)/(2b) on a rigid track; exactly, with the
/// track's and the contacts' compliance in series.
#[test]
fn a_static_cross_level_step_changes_the_loads_by_the_roll_stiffness() {
    let e = 1e-3;
    for stiff in [false, true] {
        let mut c = CompleteParameters::with_wheelsets(2);
        c.rail.flat.depth = 0.0;
        for site in c.rail.wheels.sites.iter_mut() {
            site.flat_depth = Some(0.0);
        }
        if stiff {
            c.rail.pad.stiffness *= 100.0;
            c.rail.ballast.stiffness *= 100.0;
            c.rail.contact.hertz_constant *= 100.0;
        }
        let mut inputs = Inputs::default();
        for w in inputs.wheels.iter_mut() {
            w.static_load = Q;
        }
        inputs.wheels[0].rail_irregularity = e;
        inputs.wheels[1].rail_irregularity = -e;
        let mut run = Simulation::complete(&c, &inputs, Options::default()).unwrap();
        let start = run.outputs();
        let k = c.rail.suspension.stiffness;
        let (a, b) = (c.lateral_semi_spacing, 0.75);
        let roll_stiffness = 2.0 * k * a * a;
        let rigid = roll_stiffness * (e / b) / (2.0 * b);
        let change = start.wheels[0].contact_force - Q;
        eprintln!(
            "stiff={stiff}: ΔF_left {change:.2} N, ΔF_right {:.2} N, rigid-track closed form {:.2} N",
            start.wheels[1].contact_force - Q,
            -rigid
        );
        // A dip under the left wheel (irregularity +e) unloads it.
        assert!((change + rigid).abs() <= if stiff { 0.01 } else { 0.08 } * rigid, "stiff={stiff}: {change} against {}", -rigid);
        assert!((start.wheels[1].contact_force - Q - rigid).abs() <= 1e-6 * rigid + (change + rigid).abs());
        // On a stiff track the other wheelset of the bogie is untouched (its bogie points are
        // held; a soft rail carries a little of the twist 2.5 m along).
        if stiff {
            assert!((start.wheels[2].contact_force - Q).abs() < 1e-3 * rigid, "{}", start.wheels[2].contact_force - Q);
        }
        // And it is a static equilibrium: nothing moves.
        for _ in 0..200 {
            run.advance(1e-3, &inputs).unwrap();
        }
        let end = run.outputs();
        for i in 0..4 {
            assert!((end.wheels[i].contact_force - start.wheels[i].contact_force).abs() < 1e-6 * Q, "wheel {i} drifted");
        }
    }
}

/// Every integrator that serves one rail serves two: the modal one (one wheelset, stationary)
/// against the sparse reference to round-off, the truncated modal one (four wheelsets moving,
/// the antisymmetric modes its own) within its truncation's 10⁻³ Q of the half track.
#[test]
fn every_integrator_serves_two_rails() {
    use wheelrail::Integrator;
    let run = |c: &CompleteParameters, integrator: Integrator, speed: f64, steps: usize| {
        let n = 2 * c.wheelset_count();
        let mut inputs = Inputs { speed, ..Inputs::default() };
        for w in inputs.wheels.iter_mut() {
            w.static_load = Q;
        }
        let mut sim = Simulation::complete(c, &inputs, Options { integrator, ..Options::default() }).unwrap();
        assert_eq!(sim.integrator().0, if integrator == Integrator::Auto { sim.integrator().0 } else { integrator });
        (0..steps)
            .map(|_| {
                sim.advance(5e-4, &inputs).unwrap();
                sim.outputs().wheels[..n].iter().map(|w| w.contact_force).collect::<Vec<f64>>()
            })
            .collect::<Vec<_>>()
    };
    let worst =
        |a: &[Vec<f64>], b: &[Vec<f64>]| a.iter().zip(b).flat_map(|(x, y)| x.iter().zip(y).map(|(p, q)| (p - q).abs())).fold(0.0, f64::max);
    let one = CompleteParameters::with_wheelsets(1);
    let (modal, sparse) = (run(&one, Integrator::Modal, 18.0, 60), run(&one, Integrator::Sparse, 18.0, 60));
    let off = worst(&modal, &sparse);
    eprintln!("one wheelset, modal against sparse: {off:.3e} N");
    assert!(off <= 1e-6 * Q, "{off} N");
    let mut four = CompleteParameters::with_wheelsets(4);
    four.rail.contact.moving = true;
    let (truncated, sparse) = (run(&four, Integrator::Truncated, 30.0, 60), run(&four, Integrator::Sparse, 30.0, 60));
    let off = worst(&truncated, &sparse);
    // The half track's own truncation in the same run: four wheels moving at 30 m/s.
    let mut half = four.one_wheel_per_wheelset();
    half.wheel.mass = 0.5 * four.wheelset.mass;
    let half_run = |integrator: Integrator| {
        let mut inputs = Inputs { speed: 30.0, ..Inputs::default() };
        for w in inputs.wheels.iter_mut() {
            w.static_load = Q;
        }
        let mut sim = Simulation::with_options(&half, &inputs, Options { integrator, ..Options::default() }).unwrap();
        (0..60)
            .map(|_| {
                sim.advance(5e-4, &inputs).unwrap();
                sim.outputs().wheels[..4].iter().map(|w| w.contact_force).collect::<Vec<f64>>()
            })
            .collect::<Vec<_>>()
    };
    let half_off = worst(&half_run(Integrator::Truncated), &half_run(Integrator::Sparse));
    eprintln!(
        "four wheelsets moving, truncated against sparse: {off:.3e} N ({:.2e} Q); the half track's four wheels: {half_off:.3e} N",
        off / Q
    );
    assert!(off <= 1.5 * half_off + 1e-6 * Q, "{off} N against the half track's {half_off} N");
}

/// Each side's suspension force (WheelsetTrack.fmu's directional derivatives): its exact
/// partials in every wheel's bogie point and load against central differences, on a running
/// two-wheelset track with unequal loads and bogie points (both halves moving).
#[test]
fn the_sides_suspension_force_partials_are_exact() {
    let mut c = CompleteParameters::with_wheelsets(2);
    c.rail.contact.moving = true;
    c.rail.irregularity.spectrum = Spectrum::GermanHigh;
    let mut inputs = Inputs { speed: 30.0, ..Inputs::default() };
    for (k, w) in inputs.wheels.iter_mut().enumerate().take(4) {
        w.static_load = Q * (1.0 + 0.1 * k as f64);
        w.bogie_displacement = 1e-4 * (k as f64 + 1.0);
        w.bogie_velocity = -2e-3 * k as f64;
    }
    let mut sim = Simulation::complete(&c, &inputs, Options::default()).unwrap();
    sim.advance(0.1, &inputs).unwrap();
    for i in 0..4 {
        assert_eq!(sim.suspension_force_with(i, &inputs), sim.outputs().wheels[i].suspension_force);
        for j in 0..4 {
            let partials = sim.suspension_force_partials(i, j, &inputs);
            let central = |h: f64, set: &dyn Fn(&mut Inputs, f64)| {
                let (mut plus, mut minus) = (inputs, inputs);
                set(&mut plus, h);
                set(&mut minus, -h);
                (sim.suspension_force_with(i, &plus) - sim.suspension_force_with(i, &minus)) / (2.0 * h)
            };
            type Nudge<'a> = dyn Fn(&mut Inputs, f64) + 'a;
            let cases: [(&str, f64, f64, f64, &Nudge<'_>); 3] = [
                ("bogieDisplacement", partials.bogie_displacement, 1e-7, 2.21e6, &|x: &mut Inputs, h| x.wheels[j].bogie_displacement += h),
                ("bogieVelocity", partials.bogie_velocity, 1e-5, 165.96e3, &|x: &mut Inputs, h| x.wheels[j].bogie_velocity += h),
                ("staticLoad", partials.static_load, 1.0, 1.0, &|x: &mut Inputs, h| x.wheels[j].static_load += h),
            ];
            for (name, exact, h, largest, set) in cases {
                let difference = central(h, set);
                assert!(
                    (difference - exact).abs() <= 1e-6 * exact.abs().max(largest),
                    "dP{i}/d{name}{j}: exact {exact}, central difference {difference}"
                );
            }
            // A side's spring sees its own bogie point only.
            let own = i == j;
            assert_eq!(partials.bogie_displacement != 0.0, own, "dP{i}/dz_b{j}");
        }
    }
}

#[test]
fn with_the_coach_inside_a_cross_level_step_twists_the_bogie_by_the_closed_form() {
    // A cross-level step ±e under wheelset 1 only, on a stiff track, the whole coach inside:
    // the rigid bogie frame 1 rolls part way, its two wheelsets' primary suspensions take the
    // twist, and the diagonally opposite wheels are unloaded. Closed form (rigid track, roll
    // only): primary roll stiffness k_p = 2 k_r a² per wheelset, secondary k_s2 = 2 k_s s² per
    // bogie; the car body at the mean of the bogies' rolls, φ_c = (φ_1 + φ_2)/2;
    // bogie 2: 2 k_p φ_2 + k_s2 (φ_2 − φ_c) = 0; bogie 1: k_p (φ_1 − θ) + k_p φ_1 + k_s2 (φ_1 − φ_c) = 0,
    // θ = e/b. Wheelset 1's roll moment k_p (θ − φ_1) moves its left wheel's load by
    // −k_p (θ − φ_1)/(2b), wheelset 2's k_p (0 − φ_1) by +k_p φ_1/(2b), wheelsets 3 and 4 by
    // +k_p φ_2/(2b).
    let e = 1e-3;
    let mut c = CompleteParameters::with_wheelsets(4);
    c.rail.vehicle.model = VehicleModel::Car;
    for site in c.rail.wheels.sites.iter_mut() {
        site.flat_depth = Some(0.0);
    }
    c.rail.pad.stiffness *= 100.0;
    c.rail.ballast.stiffness *= 100.0;
    c.rail.contact.hertz_constant *= 100.0;
    let mut inputs = Inputs { speed: 0.0, ..Inputs::default() };
    inputs.wheels[0].rail_irregularity = e;
    inputs.wheels[1].rail_irregularity = -e;
    let mut run = Simulation::complete(&c, &inputs, Options::default()).unwrap();
    let q = run.outputs().wheels[7].contact_force;
    // The roll modes of the car body settle in a few seconds (its roll on the secondary:
    // 0.75 Hz, 15 % damped).
    for _ in 0..1500 {
        run.advance(1e-2, &inputs).unwrap();
    }
    let coach = c.whole_coach();
    let (b, a, s) = (0.75, coach.primary_lateral_semi_spacing, coach.secondary_lateral_semi_spacing);
    let kp = 2.0 * coach.primary_stiffness * a * a;
    let ks2 = 2.0 * coach.secondary_stiffness * s * s;
    let theta = e / b;
    let ratio2 = (0.5 * ks2) / (2.0 * kp + 0.5 * ks2); // φ_2 / φ_1
    let phi1 = kp * theta / (2.0 * kp + 0.5 * ks2 * (1.0 - ratio2));
    let phi2 = ratio2 * phi1;
    let expected = [-kp * (theta - phi1) / (2.0 * b), kp * phi1 / (2.0 * b), kp * phi2 / (2.0 * b), kp * phi2 / (2.0 * b)];
    let end = run.outputs();
    for (i, want) in expected.iter().enumerate() {
        let left = end.wheels[2 * i].contact_force - q;
        let right = end.wheels[2 * i + 1].contact_force - q;
        eprintln!("wheelset {}: ΔF_left {left:.2} N, ΔF_right {right:.2} N, closed form ±{want:.2} N", i + 1);
        assert!((left - want).abs() <= 0.01 * expected[0].abs(), "wheelset {}: {left} against {want}", i + 1);
        assert!((right + want).abs() <= 0.01 * expected[0].abs(), "wheelset {}: {right} against {}", i + 1, -want);
    }
    let roll = end.car_body.roll;
    let want = 0.5 * (phi1 + phi2);
    eprintln!("car body roll {roll:.4e} rad, closed form {want:.4e}; bogie 1 {:.4e} ({phi1:.4e})", end.bogies[0].roll);
    assert!((roll - want).abs() <= 0.01 * want);
    assert!((end.bogies[0].roll - phi1).abs() <= 0.01 * phi1);
}
