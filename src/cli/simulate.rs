//! `wheelrail simulate`: the model from static equilibrium, its outputs as CSV.

use std::io::Write;
use std::path::PathBuf;

use wheelrail::flat::{check_time_step, CoarseTimeStep};
use wheelrail::fmi::adapter::FmuModel;
use wheelrail::fmi::docs::format_value;
use wheelrail::fmi::table::{Access, Row, Value};
use wheelrail::fmus::wheelrail::WheelRail;
use wheelrail::fmus::wheelrail4::WheelRailN;
use wheelrail::fmus::wheelset_track::WheelsetTrack;
use wheelrail::params::complete::{CompleteParameters, MAX_WHEELSETS};
use wheelrail::params::MAX_WHEELS;
use wheelrail::{Inputs, ModelError, Options, Outputs, Parameters, Simulation};

use crate::output::{self, Destination, WriteError};
use crate::set::{self, Assignment};
use crate::{numbers, Failure};

/// Default stop time [s] (SPEC §5 DefaultExperiment).
const DEFAULT_STOP_TIME: f64 = 0.02;
/// Default output interval [s].
const DEFAULT_OUTPUT_INTERVAL: f64 = 1e-4;

/// Largest number of CSV rows one command writes (a guard against a typo such as
/// `--output-interval 1e-12`).
pub const MAX_ROWS: f64 = 1e8;

/// Run the model from static equilibrium and write its outputs as CSV.
///
/// The CSV has a header `time,` followed by every output name (table order), a first row at
/// t = 0 (the static state), then one row per output interval H: the model advances by H, one
/// communication step split internally into ceil(H / solver.timeStep) Newmark steps, exactly as
/// an FMI host's doStep(H). The last row is at the stop time (a shorter last interval if T is
/// not a multiple of H). Booleans are written as 0/1, reals in shortest round-trip form (exact
/// when parsed back).
#[derive(clap::Args, Debug)]
pub struct Args {
    /// N wheels on one rail, 1 … 8.
    ///
    /// With N > 1 the variables are those of WheelRailN.fmu (wheel[i].offset,
    /// wheel[i].flat.depth, wheel[i].staticLoad, …, wheel[i].contactForce, …; SPEC §7.1), its
    /// defaults the N-wheel coach side; `--wheels 4 --set vehicle.model=2` runs the coach with
    /// the car inside.
    #[arg(long, allow_hyphen_values = true, value_name = "N", default_value_t = 1, value_parser = wheel_count)]
    wheels: usize,

    /// N wheelsets on the complete track (both rails), 1 … 4; not with --wheels or --supports.
    ///
    /// The variables are those of WheelsetTrack.fmu with N wheelsets (`wheelrail variables --fmu
    /// WheelsetTrack` lists N = 4): the shared parameters of WheelRail.fmu, sleeper.*,
    /// wheelset.*, suspension.lateralSemiSpacing, irregularity.crossLevel, wheelset[i].offset,
    /// wheelset[i].left.flat.depth, …, wheelset[i].right.contactForce, …, wheelset[i].roll
    /// (SPEC §9), its defaults N wheelsets with the flat on wheelset 1's left wheel.
    #[arg(long, allow_hyphen_values = true, value_name = "N", value_parser = wheelset_count,
          conflicts_with_all = ["wheels", "supports"])]
    wheelsets: Option<usize>,

    /// Load a track design file (tracks/*.toml) before every --set.
    ///
    /// Each value of the file is applied under its FMI name (pad.stiffness, block.mass, …)
    /// through the variables table, like a --set; a later --set overrides it. Refused, naming
    /// the file, the name and the reason: a name that is no design name or that the table
    /// lacks, a value that is not a number or out of its range, a TOML syntax error, a design
    /// name missing by the rule of tracks/README.md.
    #[arg(long, value_name = "FILE")]
    track: Option<PathBuf>,

    /// Set a parameter or input (repeatable; see `wheelrail variables`).
    ///
    /// NAME is the FMI name, as `wheelrail variables` lists them (`--fmu WheelRailN` for
    /// --wheels N). Real as a number, Integer as an integer, Boolean as true/false/1/0,
    /// Enumeration as its number or item name, e.g. `--set staticLoad=80000 --set
    /// flat.depth=0.5e-3 --set rail.beam=timoshenko`. Inputs are held constant for the run.
    #[arg(long = "set", value_name = "NAME=VALUE", value_parser = set::assignment)]
    set: Vec<Assignment>,

    /// Stop time T [s], > 0.
    #[arg(long, allow_hyphen_values = true, value_name = "T", default_value_t = DEFAULT_STOP_TIME, value_parser = numbers::positive_time)]
    stop_time: f64,

    /// Output (communication) interval H [s], > 0.
    #[arg(long, allow_hyphen_values = true, value_name = "H", default_value_t = DEFAULT_OUTPUT_INTERVAL, value_parser = numbers::positive_time)]
    output_interval: f64,

    /// Add every rail seat's force into the ground, `support[k].groundForce` [N], k = 1 … from
    /// the first support of the track proper (the absorbing supports left out), after the
    /// outputs: for spatial and per-support spectra. One rail only (not with --wheelsets).
    #[arg(long)]
    supports: bool,

    #[command(flatten)]
    destination: Destination,
}

/// clap's value parser of `--wheels`.
fn wheel_count(text: &str) -> Result<usize, String> {
    count(text, MAX_WHEELS, "wheels")
}

/// clap's value parser of `--wheelsets`.
fn wheelset_count(text: &str) -> Result<usize, String> {
    count(text, MAX_WHEELSETS, "wheelsets")
}

/// A whole number of `what` from 1 to `most`.
fn count(text: &str, most: usize, what: &str) -> Result<usize, String> {
    match text.trim().parse::<usize>() {
        Ok(n) if (1..=most).contains(&n) => Ok(n),
        _ => Err(format!("not a number of {what} from 1 to {most}")),
    }
}

pub fn run(args: &Args) -> Result<(), Failure> {
    // The FMU whose table the command reads: WheelRail.fmu's for one wheel, WheelRailN.fmu's
    // for N, WheelsetTrack.fmu's with N wheelsets for the complete track.
    match (args.wheelsets, args.wheels) {
        (Some(wheelsets), _) => simulate(&WheelsetTrack { wheelsets }, args),
        (None, 1) => simulate(&WheelRail, args),
        (None, wheels) => simulate(&WheelRailN { wheels }, args),
    }
}

/// An FMU that `simulate` runs: its run is the library's [`Simulation`] (one rail or the
/// complete track), its variables table gives the command's names, defaults and columns.
trait Model: FmuModel<Inputs = Inputs, Outputs = Outputs, Simulation = Simulation> {
    /// The run from static equilibrium with the command's `options` (the FMU's own `build`
    /// takes the default ones).
    fn start(&self, parameters: &Self::Parameters, inputs: &Inputs, options: Options) -> Result<Simulation, ModelError>;

    /// The command that lists the table's names.
    fn listing(&self) -> &'static str {
        set::LISTING
    }

    /// The warning for a time step too long for a flat, naming the wheel as the table does.
    fn coarse_step_warning(&self, coarse: CoarseTimeStep) -> String {
        coarse.to_string()
    }
}

impl Model for WheelRail {
    fn start(&self, parameters: &Parameters, inputs: &Inputs, options: Options) -> Result<Simulation, ModelError> {
        Simulation::with_options(parameters, inputs, options)
    }
}

impl Model for WheelRailN {
    fn start(&self, parameters: &Parameters, inputs: &Inputs, options: Options) -> Result<Simulation, ModelError> {
        WheelRail.start(parameters, inputs, options)
    }
}

impl Model for WheelsetTrack {
    fn start(&self, parameters: &CompleteParameters, inputs: &Inputs, options: Options) -> Result<Simulation, ModelError> {
        Simulation::complete(parameters, inputs, options)
    }

    fn listing(&self) -> &'static str {
        "wheelrail variables --fmu WheelsetTrack"
    }

    /// The run's wheel k (from 1) is wheelset (k + 1)/2's left wheel when k is odd, its right
    /// wheel when k is even.
    fn coarse_step_warning(&self, coarse: CoarseTimeStep) -> String {
        match coarse.wheel {
            Some(k) => {
                let side = if k % 2 == 1 { "left" } else { "right" };
                let unnamed = CoarseTimeStep { wheel: None, ..coarse }.to_string();
                let rest = unnamed.strip_prefix("wheel flat").unwrap_or(&unnamed);
                format!("the flat of wheelset[{}].{side}{rest}", k.div_ceil(2))
            }
            None => coarse.to_string(),
        }
    }
}

/// `simulate` on `fmu`'s table: its start values, the design file and every `--set` through
/// its rows, its outputs as the CSV's columns in table order.
fn simulate<M: Model>(fmu: &M, args: &Args) -> Result<(), Failure> {
    let variables = fmu.variables();
    let table = variables.rows();
    let (mut parameters, mut inputs) = (variables.start_parameters(), variables.start_inputs());
    set::configure(fmu.listing(), table, &mut parameters, &mut inputs, args.track.as_deref(), &args.set)?;

    let options = Options { support_forces: args.supports, ..Options::default() };
    let mut simulation = fmu.start(&parameters, &inputs, options).map_err(|e| Failure::Refused(e.to_string()))?;
    let (stop_time, interval) = (args.stop_time, args.output_interval);
    let (full, last) = intervals(stop_time, interval);
    if full as f64 + 1.0 > MAX_ROWS {
        return Err(Failure::Refused(format!(
            "--stop-time {stop_time} at --output-interval {interval} would write more than {MAX_ROWS:e} rows"
        )));
    }
    // Refuse an interval the model cannot take before anything is written, and find the
    // run's longest internal step h (≤ solver.timeStep), which the flat must span.
    let mut longest_step = 0.0f64;
    if full > 0 {
        let (_, h) = simulation.substeps(interval).map_err(|e| Failure::Refused(format!("--output-interval: {e}")))?;
        longest_step = h;
    }
    if let Some(last) = last {
        let (_, h) = simulation.substeps(last).map_err(|e| Failure::Refused(format!("--stop-time: last interval: {e}")))?;
        longest_step = longest_step.max(h);
    }
    // SPEC §10: a time step too long for a wheel flat at the speed is worth a warning, once
    // (the worst of every wheel's flat, on either rail).
    if let Some(coarse) = check_time_step(simulation.parameters(), inputs.speed, longest_step) {
        eprintln!("wheelrail: warning: {}", fmu.coarse_step_warning(coarse));
    }

    let outputs: Vec<&Row<M>> = variables.outputs().collect();
    output::write(&args.destination, |out| {
        let mut names: Vec<String> = outputs.iter().map(|v| v.name.to_string()).collect();
        names.extend((1..=simulation.support_ground_forces().len()).map(|k| format!("support[{k}].groundForce")));
        writeln!(out, "time,{}", names.join(","))?;
        write_row(out, &simulation, &outputs)?;
        for _ in 0..full {
            simulation.advance(interval, &inputs)?;
            write_row(out, &simulation, &outputs)?;
        }
        if let Some(last) = last {
            simulation.advance(last, &inputs)?;
            write_row(out, &simulation, &outputs)?;
        }
        Ok::<(), WriteError>(())
    })
}

/// The intervals of a run to `stop` at `interval` (a time or a distance): full intervals, and
/// the shorter last one if `stop` is not a whole multiple (within round-off) of `interval`.
pub fn intervals(stop: f64, interval: f64) -> (u64, Option<f64>) {
    let ratio = stop / interval;
    let nearest = ratio.round();
    if nearest >= 1.0 && (ratio - nearest).abs() <= 1e-9 * nearest {
        return (nearest as u64, None);
    }
    let full = ratio.floor();
    let remainder = stop - full * interval;
    (full as u64, (remainder > 0.0).then_some(remainder))
}

fn write_row<M: Model>(out: &mut dyn Write, simulation: &Simulation, outputs: &[&Row<M>]) -> std::io::Result<()> {
    let values = simulation.outputs();
    let mut line = format_value(Value::Real(simulation.time()));
    for variable in outputs {
        let Access::Output { get } = variable.access else { unreachable!("outputs() yields outputs only") };
        line.push(',');
        line.push_str(&format_value(get(&values, variable.index)));
    }
    for force in simulation.support_ground_forces() {
        line.push(',');
        line.push_str(&format_value(Value::Real(force)));
    }
    line.push('\n');
    out.write_all(line.as_bytes())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn whole_multiples_need_no_short_last_interval() {
        assert_eq!(intervals(0.02, 1e-4), (200, None));
        assert_eq!(intervals(0.3, 0.1), (3, None));
        assert_eq!(intervals(1.0, 1.0), (1, None));
    }

    #[test]
    fn a_remainder_becomes_a_last_interval() {
        let (full, last) = intervals(0.025, 0.01);
        assert_eq!(full, 2);
        assert!((last.unwrap() - 0.005).abs() < 1e-15);
        assert_eq!(intervals(0.5, 1.0), (0, Some(0.5)));
    }

    #[test]
    fn wheel_counts_are_one_to_eight() {
        assert_eq!(wheel_count("4"), Ok(4));
        for bad in ["0", "9", "two", "-1", "2.5"] {
            assert!(wheel_count(bad).unwrap_err().contains("from 1 to 8"), "{bad}");
        }
    }

    #[test]
    fn wheelset_counts_are_one_to_four() {
        assert_eq!(wheelset_count("4"), Ok(4));
        for bad in ["0", "5", "two", "-1", "2.5"] {
            assert!(wheelset_count(bad).unwrap_err().contains("from 1 to 4"), "{bad}");
        }
    }
}
