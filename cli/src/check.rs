//! `curvelab check`: score a class's submissions against a key (a project or an exercise file).

use std::path::{Path, PathBuf};

use clap::Args;
use curvelab_core::{
    Comparison, EntryKind, KeyError, Project, SummaryLine, Tolerance, DEFAULT_TOLERANCE,
};

use crate::expand::expand;
use crate::input::{self, shown_path, Failure, InputError};
use crate::output::{check_output, say, write_file, Inputs, Stdout};
use crate::progress::Progress;

/// Compare the curve of each SUBMISSION with the curve of KEY and say pass or fail.
#[derive(Debug, Args)]
#[command(after_help = AFTER_HELP)]
pub(crate) struct CheckArgs {
    /// The solution: a project file, or an exercise file (its tolerance is then the default).
    #[arg(value_name = "KEY.csv")]
    key: PathBuf,
    /// The students' files.
    #[arg(required = true, value_name = "SUBMISSION.csv")]
    submissions: Vec<PathBuf>,
    /// The largest distance (canvas units) a submission's curve may have from the key's:
    /// the exercise's own, else 10.
    #[arg(long, value_name = "D", value_parser = parse_tolerance)]
    tolerance: Option<Tolerance>,
    /// Also write the results as CSV, as the app's review does
    /// (file,type,points,verdict,max,mean,tolerance,line,error).
    #[arg(long, value_name = "OUT.csv")]
    summary: Option<PathBuf>,
}

const AFTER_HELP: &str = "\
Examples:
  curvelab check key.csv submissions/*.csv
  curvelab check task3-seed17.csv submissions/*.csv --tolerance 15 --summary results.csv

Each SUBMISSION is one line on stdout, in the order given:
  FILE: pass (max 2.31, mean 0.84)
  FILE: fail (max 48.12, mean 20.57)
  FILE:LINE: message          (a file that could not be read or is not a curve)
then a count on stderr. Both curves are sampled densely, whatever the files'
own steps; max is the largest distance between them, mean the average, in
units of the 1000 x 700 plane. A submission passes when max <= tolerance.
The direction of a curve and its type do not matter, only its shape; a file
without a \"# curve:\" line is taken as the polyline through its points.

A SUBMISSION that is a folder, a FIFO or a device is refused at once, and the
check goes on with the next. --summary is written whole or not at all, and
never over the key or a submission. Text quoted from a file is cut to about 40
characters, with control characters shown as \\u{1b}.

Exit status: 0 when every submission passes, 1 when any fails or could not be
read, 2 when the key or the arguments cannot be used or the output cannot be
written.";

/// One submission's result.
#[derive(Debug)]
enum Outcome {
    Scored(Comparison),
    Broken(InputError),
}

/// One submission: its result, and its curve type and point count when it could be read.
#[derive(Debug)]
struct Checked {
    curve: Option<String>,
    points: Option<usize>,
    outcome: Outcome,
}

/// Runs `curvelab check`.
pub(crate) fn run(args: &CheckArgs) -> Result<bool, Failure> {
    let submissions = expand(&args.submissions);
    if let Some(summary) = &args.summary {
        let inputs = Inputs::new(
            std::iter::once(args.key.as_path()).chain(submissions.iter().map(PathBuf::as_path)),
        );
        check_output(summary, &inputs).map_err(|message| {
            say(format!("curvelab check: {message}"));
            Failure::Reported
        })?;
    }
    let (key, own_tolerance) = load_key(&args.key).map_err(|err| {
        say(err);
        Failure::Reported
    })?;
    let tolerance = args
        .tolerance
        .or(own_tolerance)
        .unwrap_or(DEFAULT_TOLERANCE);
    let mut progress = Progress::new(submissions.len());
    let mut results = Vec::with_capacity(submissions.len());
    let mut out = Stdout::new();
    for file in &submissions {
        let checked = check_one(&key, file, tolerance);
        progress.clear();
        let written = out.line(&line(file, &checked.outcome));
        if written.is_err() {
            progress.finish();
            return Err(Failure::Reported);
        }
        results.push((file.clone(), checked));
        progress.advance();
    }
    progress.finish();
    let passed = results
        .iter()
        .filter(|(_, c)| matches!(c.outcome, Outcome::Scored(c) if c.pass))
        .count();
    let broken = results
        .iter()
        .filter(|(_, c)| matches!(c.outcome, Outcome::Broken(_)))
        .count();
    let failed = results.len() - passed - broken;
    say(format!(
        "{} files: {passed} pass, {failed} fail, {broken} could not be read (tolerance {tolerance})",
        results.len()
    ));
    if let Some(path) = &args.summary {
        write_file(path, summary_csv(&results, tolerance).as_bytes()).map_err(|message| {
            say(format!("curvelab check: {message}"));
            Failure::Reported
        })?;
    }
    Ok(passed == results.len())
}

/// The key's project, and its own tolerance when it is an exercise.
fn load_key(path: &Path) -> Result<(Project, Option<Tolerance>), InputError> {
    let bytes = input::read_bounded(path)?;
    match curvelab_core::read_key(&bytes) {
        Ok(key) => Ok((key.project, key.tolerance)),
        Err(KeyError::Unreadable(e)) => Err(input::core_error(path, &e)),
        // The key must make a curve of its own.
        Err(KeyError::NoCurve(e)) => {
            let mut err = input::core_error(path, &e);
            err.prefix("the key is not a curve: ");
            Err(err)
        }
    }
}

fn check_one(key: &Project, file: &Path, tolerance: Tolerance) -> Checked {
    let broken = |e| Checked {
        curve: None,
        points: None,
        outcome: Outcome::Broken(e),
    };
    let bytes = match input::read_bounded(file) {
        Ok(bytes) => bytes,
        Err(e) => return broken(e),
    };
    let submission = match curvelab_core::read_csv(&bytes) {
        Ok(p) => p,
        Err(e) => return broken(input::core_error(file, &e)),
    };
    Checked {
        curve: submission.curve.map(|k| k.id().to_owned()),
        points: Some(submission.count(EntryKind::P)),
        outcome: match curvelab_core::compare(key, &submission, tolerance) {
            Ok(c) => Outcome::Scored(c),
            Err(e) => Outcome::Broken(input::core_error(file, &e)),
        },
    }
}

/// The report line of one file.
fn line(file: &Path, outcome: &Outcome) -> String {
    match outcome {
        Outcome::Scored(c) => format!(
            "{}: {} (max {:.2}, mean {:.2})",
            shown_path(file),
            if c.pass { "pass" } else { "fail" },
            c.max,
            c.mean
        ),
        Outcome::Broken(err) => err.to_string(),
    }
}

/// The summary CSV (`curvelab_core::summary_csv`), one line per submission in the order given.
fn summary_csv(results: &[(PathBuf, Checked)], tolerance: Tolerance) -> String {
    let lines: Vec<SummaryLine> = results
        .iter()
        .map(|(file, c)| {
            let (score, error, line) = match &c.outcome {
                Outcome::Scored(s) => (Some(*s), None, None),
                Outcome::Broken(e) => (None, Some(e.message().to_owned()), e.line()),
            };
            SummaryLine {
                file: file.display().to_string(),
                curve: c.curve.clone(),
                points: c.points,
                tolerance: Some(tolerance.get()),
                score,
                error,
                line,
            }
        })
        .collect();
    curvelab_core::summary_csv(&lines)
}

/// Parses `--tolerance`: a number of canvas units, 0 or more.
fn parse_tolerance(text: &str) -> Result<Tolerance, String> {
    text.parse()
        .map_err(|e: curvelab_core::ParseValueError| e.to_string())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn tolerances_are_numbers_of_zero_or_more() {
        assert_eq!(
            parse_tolerance("12.5").map(Tolerance::get),
            Ok(12.5),
            "a number"
        );
        for bad in ["-1", "NaN", "inf", "ten"] {
            assert!(parse_tolerance(bad).is_err(), "{bad}");
        }
    }
}
