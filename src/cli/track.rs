//! `--track FILE`: a track design file (tracks/README.md, SPEC §8.1) as start values.
//!
//! The file is read and checked by the library's reader, [`wheelrail::fmus::design`] (the same
//! the FMU tests and examples use, so every tool refuses the same files), and applied through
//! the command's variables table like a `--set`: the table's type and range checks apply, and the
//! model's own parameter checks follow when the run is built. Refused, naming the file, the name
//! and the reason: a name that is no design name or that the table lacks, a value that is not a
//! number, a TOML syntax error, a design name missing by the rule of tracks/README.md (exit 2); a
//! file that cannot be read is an I/O error (exit 1).

use std::path::Path;

use wheelrail::fmi::adapter::FmuModel;
use wheelrail::fmi::table::Row;
use wheelrail::fmus::design::{Design, DesignError};

use crate::Failure;

/// Reads the design file at `path` and writes its values through `table` (any FMU's).
pub fn apply<M: FmuModel>(path: &Path, table: &[Row<M>], parameters: &mut M::Parameters, inputs: &mut M::Inputs) -> Result<(), Failure> {
    Design::read(path).and_then(|design| design.apply(table, parameters, inputs)).map_err(|e| {
        // One line on stderr, whatever the TOML parser's message holds.
        let message = e.to_string().lines().map(str::trim).filter(|l| !l.is_empty()).collect::<Vec<_>>().join("; ");
        match e {
            DesignError::Read { .. } => Failure::Io(message),
            _ => Failure::Refused(message),
        }
    })
}
