//! `curvelab sample FILE`: the curve's samples as CSV on stdout.

use std::path::PathBuf;

use clap::Args;
use curvelab_core::{Curve, CurveKind, Sample, Spacing, Step};

use crate::input::{self, CurveChoice, Failure};
use crate::output::{say, Stdout};

/// Print every sample of the curve in FILE as CSV (arc,t,x,y).
#[derive(Debug, Args)]
#[command(
    after_help = "Example:\n  curvelab sample task1.csv --curve hermite-n --step 0.02\n\nFILE is a CurveLab CSV file, a spreadsheet export of one, or a plain list of x,y\nrows. Without --curve the file's \"# curve:\" line names the curve type. Without\n--step the file's recorded sampling (its C rows) is used, else Δt = 0.01.\n--by-length DS places the samples DS units apart along the curve instead.\n--with speed,length,curvature adds those columns, in the order given: the speed\n|C'(t)| of the arc in its own t, the length s from the curve's start, and the\nsigned curvature (empty where the curve stops)."
)]
pub(crate) struct SampleArgs {
    /// The CSV file to read.
    file: PathBuf,
    /// The curve type: hermite-1..3, hermite-n, bezier-1..3, bezier-n, coons-4, coons-n, catmull-rom-n,
    /// natural-n, kochanek-bartels-n
    /// (hermite, bezier, coons, catmull-rom, natural, kochanek-bartels mean the n-variants).
    #[arg(long, value_name = "ID", value_parser = input::parse_curve)]
    curve: Option<CurveKind>,
    /// Δt for every arc, from 0.0001 to 1.
    #[arg(long, value_name = "DT", value_parser = input::parse_step, conflicts_with = "by_length")]
    step: Option<Step>,
    /// Sample at equal steps in length instead of in t: every DS canvas units along each arc, and
    /// at its end.
    #[arg(long, value_name = "DS", value_parser = input::parse_spacing)]
    by_length: Option<Spacing>,
    /// More columns after arc,t,x,y, comma separated, in this order: any of speed, length,
    /// curvature.
    #[arg(long, value_name = "NAMES", value_parser = parse_columns)]
    with: Option<Columns>,
}

/// A quantity `--with` can add to each sample's row.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Column {
    /// `|C′(t)|`, in the arc's own t.
    Speed,
    /// The length from the curve's start (`Curve::lengths_at`).
    Length,
    /// The signed curvature κ, empty where the curve stops.
    Curvature,
}

/// The columns of `--with`, in the order given.
#[derive(Debug, Clone, PartialEq, Eq)]
struct Columns(Vec<Column>);

const COLUMN_NAMES: [(&str, Column); 3] = [
    ("speed", Column::Speed),
    ("length", Column::Length),
    ("curvature", Column::Curvature),
];

/// Reads `--with`: names from [`COLUMN_NAMES`], separated by commas.
fn parse_columns(text: &str) -> Result<Columns, String> {
    let allowed = COLUMN_NAMES.map(|(name, _)| name).join(", ");
    text.split(',')
        .map(|name| {
            let name = name.trim();
            COLUMN_NAMES
                .iter()
                .find(|(id, _)| id.eq_ignore_ascii_case(name))
                .map(|&(_, column)| column)
                .ok_or_else(|| {
                    let shown = curvelab_core::shown(name);
                    format!("\"{shown}\" is not a column; expected any of {allowed}, separated by commas")
                })
        })
        .collect::<Result<_, _>>()
        .map(Columns)
}

impl Column {
    fn name(self) -> &'static str {
        COLUMN_NAMES
            .iter()
            .find(|(_, c)| *c == self)
            .map_or("", |(name, _)| name)
    }

    /// This quantity at each of `samples` of `curve`, all measured by the core.
    fn values(self, curve: &Curve, samples: &[Sample]) -> curvelab_core::Result<Vec<Option<f64>>> {
        match self {
            Self::Speed => samples
                .iter()
                .map(|s| curve.derivative(s.arc, s.t).map(|d| Some(d.length())))
                .collect(),
            Self::Length => Ok(curve.lengths_at(samples)?.into_iter().map(Some).collect()),
            Self::Curvature => samples
                .iter()
                .map(|s| curve.frame(s.arc, s.t).map(|f| f.map(|f| f.curvature)))
                .collect(),
        }
    }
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
    let columns = args.with.as_ref().map_or(&[][..], |c| &c.0[..]);
    let values = columns
        .iter()
        .map(|c| c.values(&loaded.curve, &samples))
        .collect::<curvelab_core::Result<Vec<_>>>()
        .map_err(|e| {
            say(input::core_error(&args.file, &e));
            Failure::Reported
        })?;
    let extra: Vec<(&str, &[Option<f64>])> = columns
        .iter()
        .zip(&values)
        .map(|(c, v)| (c.name(), &v[..]))
        .collect();
    let text = curvelab_core::write_samples_csv_with(&samples, &extra);
    // A closed pipe (`| head`) ends the output quietly; a full disk is an error.
    Stdout::new().write(&text)
}
