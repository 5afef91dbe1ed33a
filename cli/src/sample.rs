//! `curvelab sample FILE`: the curve's samples as CSV on stdout.

use std::path::PathBuf;

use clap::Args;
use curvelab_core::{CurveKind, Spacing, Step};

use crate::input::{self, CurveChoice, Failure};
use crate::output::{say, Stdout};

/// Print every sample of the curve in FILE as CSV (arc,t,x,y).
#[derive(Debug, Args)]
#[command(
    after_help = "Example:\n  curvelab sample task1.csv --curve hermite-n --step 0.02\n\nFILE is a CurveLab CSV file, a spreadsheet export of one, or a plain list of x,y\nrows. Without --curve the file's \"# curve:\" line names the curve type. Without\n--step the file's recorded sampling (its C rows) is used, else Δt = 0.01.\n--by-length DS places the samples DS units apart along the curve instead."
)]
pub(crate) struct SampleArgs {
    /// The CSV file to read.
    file: PathBuf,
    /// The curve type: hermite-1..3, hermite-n, bezier-1..3, bezier-n, coons-4, coons-n, catmull-rom-n,
    /// natural-n
    /// (hermite, bezier, coons, catmull-rom, natural mean the n-variants).
    #[arg(long, value_name = "ID", value_parser = input::parse_curve)]
    curve: Option<CurveKind>,
    /// Δt for every arc, from 0.0001 to 1.
    #[arg(long, value_name = "DT", value_parser = input::parse_step, conflicts_with = "by_length")]
    step: Option<Step>,
    /// Sample at equal steps in length instead of in t: every DS canvas units along each arc, and
    /// at its end.
    #[arg(long, value_name = "DS", value_parser = input::parse_spacing)]
    by_length: Option<Spacing>,
}

/// Runs `curvelab sample`.
pub(crate) fn run(args: &SampleArgs) -> Result<(), Failure> {
    let choice = CurveChoice {
        kind: args.curve,
        step: args.step,
    };
    let loaded = input::load(&args.file, choice).map_err(|e| {
        say(e);
        Failure::Reported
    })?;
    let samples = match args.by_length {
        Some(ds) => curvelab_core::sample_by_length(&loaded.curve, ds),
        None => curvelab_core::sample(&loaded.curve, &loaded.sampling),
    }
    .map_err(|e| {
        say(input::core_error(&args.file, &e));
        Failure::Reported
    })?;
    let text = curvelab_core::write_samples_csv(&samples);
    // A closed pipe (`| head`) ends the output quietly; a full disk is an error.
    Stdout::new().write(&text)
}
