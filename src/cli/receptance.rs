//! `wheelrail receptance`: the track's point receptance, or its transfer to the ground, at the
//! contact as CSV.

use std::path::PathBuf;

use wheelrail::analysis::receptance;
use wheelrail::fmus::wheelrail::VARIABLES;
use wheelrail::{Inputs, Parameters};

use crate::output::{self, Destination};
use crate::set::{self, Assignment};
use crate::{numbers, Failure};

/// Write the track's point receptance at the contact as CSV `frequency,magnitude,phase`.
///
/// Columns in Hz, m/N and degrees: the rail displacement per unit harmonic contact force, time
/// dependence e^{iωt} (a negative phase is a lag), for the chosen track.model: the FE track's
/// from the harmonic solve (K + iωC − ω²M)u = φ of the same matrices the time stepping uses,
/// the continuous track's from its closed form. With --quantity ground, the total force into
/// the ground per unit harmonic force on the rail (magnitude in 1). N frequencies evenly spaced
/// from F1 to F2, both included.
#[derive(clap::Args, Debug)]
pub struct Args {
    /// Load a track design file (tracks/*.toml) before every --set, as for simulate.
    #[arg(long, value_name = "FILE")]
    track: Option<PathBuf>,

    /// Set a parameter (repeatable), as for simulate; inputs have no effect here.
    #[arg(long = "set", value_name = "NAME=VALUE", value_parser = set::assignment)]
    set: Vec<Assignment>,

    /// First frequency F1 [Hz], ≥ 0.
    #[arg(long, allow_hyphen_values = true, value_name = "F1", default_value_t = 0.0, value_parser = numbers::frequency)]
    from: f64,

    /// Last frequency F2 [Hz], ≥ F1.
    #[arg(long, allow_hyphen_values = true, value_name = "F2", default_value_t = 2000.0, value_parser = numbers::frequency)]
    to: f64,

    /// Number of frequencies N, 1 … 1000000.
    #[arg(long, allow_hyphen_values = true, value_name = "N", default_value_t = 2001)]
    points: usize,

    /// What per unit harmonic contact force: `rail` (the rail displacement at the contact, m/N)
    /// or `ground` (the total force into the ground, 1).
    #[arg(long, value_enum, value_name = "QUANTITY", default_value_t = Quantity::Rail)]
    quantity: Quantity,

    #[command(flatten)]
    destination: Destination,
}

/// `--quantity`.
#[derive(clap::ValueEnum, Debug, Clone, Copy, PartialEq, Eq)]
enum Quantity {
    Rail,
    Ground,
}

pub fn run(args: &Args) -> Result<(), Failure> {
    let (mut parameters, mut inputs) = (Parameters::default(), Inputs::default());
    set::configure(set::LISTING, VARIABLES, &mut parameters, &mut inputs, args.track.as_deref(), &args.set)?;
    let quantity = match args.quantity {
        Quantity::Rail => receptance::Quantity::Rail,
        Quantity::Ground => receptance::Quantity::Ground,
    };
    let rows =
        receptance::response_rows(&parameters, quantity, args.from, args.to, args.points).map_err(|e| Failure::Refused(e.to_string()))?;
    output::write(&args.destination, |mut out| Ok(receptance::write_csv(&rows, &mut out)?))
}
