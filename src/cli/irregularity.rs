//! `wheelrail irregularity`: the generated random track irregularity as CSV.

use std::io::Write;

use wheelrail::fmi::docs::format_value;
use wheelrail::fmus::wheelrail::{Value, VARIABLES};
use wheelrail::irregularity::TrackIrregularity;
use wheelrail::{Inputs, Parameters};

use crate::output::{self, Destination};
use crate::set::{self, Assignment};
use crate::simulate::{intervals, MAX_ROWS};
use crate::{numbers, Failure};

/// Default last distance [m].
const DEFAULT_LENGTH: f64 = 1000.0;
/// Default distance between rows [m].
const DEFAULT_STEP: f64 = 0.25;

/// Write the random vertical track irregularity as CSV `distance,irregularity`.
///
/// Columns in m and m (positive = dip): the irregularity that the irregularity.* parameters
/// generate (SPEC §7.2) at the distances 0, DX, 2 DX, … up to L (and at L itself if L is not a
/// multiple of DX), the same values, bit for bit, as the library's TrackIrregularity::at. The
/// realisation repeats after its period (4096 m for the default band); with
/// irregularity.spectrum = none every value is 0.
#[derive(clap::Args, Debug)]
pub struct Args {
    /// Set a parameter (repeatable), as for simulate.
    ///
    /// irregularity.spectrum as 1…4 or none, germanLow, germanHigh, fra; every parameter is
    /// checked, inputs have no effect.
    #[arg(long = "set", value_name = "NAME=VALUE", value_parser = set::assignment)]
    set: Vec<Assignment>,

    /// Last distance L [m], > 0.
    #[arg(long, allow_hyphen_values = true, value_name = "L", default_value_t = DEFAULT_LENGTH, value_parser = numbers::positive_length)]
    length: f64,

    /// Distance between rows DX [m], > 0.
    #[arg(long, allow_hyphen_values = true, value_name = "DX", default_value_t = DEFAULT_STEP, value_parser = numbers::positive_length)]
    step: f64,

    #[command(flatten)]
    destination: Destination,
}

pub fn run(args: &Args) -> Result<(), Failure> {
    let (mut parameters, mut inputs) = (Parameters::default(), Inputs::default());
    set::configure(set::LISTING, VARIABLES, &mut parameters, &mut inputs, None, &args.set)?;
    parameters.validate().map_err(|e| Failure::Refused(e.to_string()))?;
    let (length, step) = (args.length, args.step);
    let (full, last) = intervals(length, step);
    if full as f64 + 1.0 > MAX_ROWS {
        return Err(Failure::Refused(format!("--length {length} at --step {step} would write more than {MAX_ROWS:e} rows")));
    }
    let rail = TrackIrregularity::new(&parameters.irregularity).map_err(|e| Failure::Refused(e.to_string()))?;
    output::write(&args.destination, |out| {
        let row = |out: &mut dyn Write, x: f64| -> std::io::Result<()> {
            writeln!(out, "{},{}", format_value(Value::Real(x)), format_value(Value::Real(rail.at(x))))
        };
        writeln!(out, "distance,irregularity")?;
        for j in 0..=full {
            row(out, j as f64 * step)?;
        }
        if last.is_some() {
            row(out, length)?;
        }
        Ok(())
    })
}
