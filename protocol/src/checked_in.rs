//! The JSON files the UI's tests read, written from the Rust side and checked against it:
//! `ui/src/i18n/error-codes.json` (every code an [`AppError`] can carry) and
//! `ui/src/i18n/error-samples.json` (one error of every sort, with the English the catalogs must
//! reproduce). This crate makes the samples of its operations and of the core; the shell adds
//! those of its file system and writes the samples file (its `commands/files.rs`).
//!
//! Only for tests: built with this crate's tests and with the `test-support` feature.

use std::path::{Path, PathBuf};

use curvelab_core::{CurveKind, Error, MAX_CSV_BYTES};
use serde_json::{json, Value};

use crate::error::AppError;
use crate::ops;

/// The environment variable that makes [`assert_checked_in`] write the files instead.
const WRITE: &str = "CURVELAB_WRITE_JSON";

/// Whether this run writes the checked-in files instead of comparing them.
#[must_use]
pub fn writing() -> bool {
    std::env::var_os(WRITE).is_some()
}

/// The file `path`, given from the repository root.
fn in_repository(path: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("..").join(path)
}

/// Compares `value` with the JSON file `path` (from the repository root) that the UI's tests
/// read; with `CURVELAB_WRITE_JSON=1` in the environment it writes the file instead.
///
/// # Panics
/// When the file is not `value` written out, or cannot be written.
pub fn assert_checked_in(path: &str, value: &Value) {
    let expected = serde_json::to_string_pretty(value).expect("JSON") + "\n";
    assert_text_checked_in(path, &expected);
}

/// Compares `expected` with the file `path` (from the repository root) that the UI reads; with
/// `CURVELAB_WRITE_JSON=1` in the environment it writes the file instead.
///
/// # Panics
/// When the file is not `expected`, or cannot be written.
pub fn assert_text_checked_in(path: &str, expected: &str) {
    let file = in_repository(path);
    if writing() {
        std::fs::write(&file, expected).expect("write the checked-in file");
        return;
    }
    let found = std::fs::read_to_string(&file).unwrap_or_default();
    assert!(
        found == expected,
        "{path} is out of date: run `CURVELAB_WRITE_JSON=1 cargo test -p curvelab-protocol -p \
         curvelab-app` and give every new code its text in ui/src/i18n/errors-*.ts; \
         expected:\n{expected}"
    );
}

/// The checked-in error samples: one error of every sort the UI words.
pub const ERROR_SAMPLES: &str = "ui/src/i18n/error-samples.json";

/// The first of the [`ERROR_SAMPLES`]: the errors this crate and the core make, as
/// `{ sample, error }`. Every file in `tests/fixtures/bad` read as a project, then one of each
/// error of the core that no file makes.
///
/// # Panics
/// When a fixture cannot be read, or reads without an error.
#[must_use]
pub fn error_samples() -> Vec<Value> {
    let dir = in_repository("tests/fixtures/bad");
    let mut names: Vec<String> = std::fs::read_dir(&dir)
        .expect("the bad fixtures")
        .map(|e| e.expect("entry").file_name().to_string_lossy().into_owned())
        .collect();
    names.sort();
    let mut samples = Vec::new();
    for name in names {
        let bytes = std::fs::read(dir.join(&name)).expect("fixture");
        let err = ops::parse_project(&bytes, &name).expect_err(&name);
        samples.push(json!({ "sample": name, "error": err }));
    }
    let core = [
        Error::UnknownCurve("spline".into()),
        Error::TooFewPoints {
            kind: CurveKind::Bezier3,
            needed: 4,
            got: 2,
        },
        Error::TooManyPoints {
            kind: CurveKind::Coons4,
            allowed: 4,
            got: 5,
        },
        Error::NonFinite { index: 3 },
        Error::BadStep(1.5),
        Error::BadSpacing(-2.0),
        Error::TooManySamples {
            requested: 2_000_000,
            limit: 1_000_000,
        },
        Error::NoCurveType,
        Error::MissingVector { point: 2 },
        Error::CoordinateTooLarge {
            index: 1,
            limit: 1e12,
        },
        Error::BadParameter(1.25),
        Error::BadAlpha("2".into()),
        Error::BadTension("tight".into()),
        Error::BadBias("1.5".into()),
        Error::BadContinuity("smooth".into()),
        Error::ZeroSegment {
            first: 2,
            second: 3,
        },
        Error::NoSuchArc { arc: 3, arcs: 2 },
        Error::NotCubic(5),
        Error::NotBezier(CurveKind::HermiteN),
        Error::NoExactForm {
            kind: CurveKind::Hermite3,
            to: CurveKind::Bezier3,
            points: 4,
        },
        Error::NotUniform {
            alpha: 0.5,
            point: 2,
        },
        Error::ConstructionTooLarge {
            points: 40,
            limit: 32,
        },
        Error::FileTooLarge {
            size: 40_000_000,
            limit: MAX_CSV_BYTES,
        },
        Error::BadScale(0.1),
    ];
    for err in core {
        let code = err.code().as_str();
        samples.push(json!({ "sample": code, "error": AppError::from(err) }));
    }
    samples
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::error::all_codes;

    #[test]
    fn the_error_samples_of_the_operations_are_the_first_checked_in() {
        let samples = error_samples();
        for sample in &samples {
            let code = sample["error"]["code"].as_str().unwrap_or_default();
            assert!(
                all_codes().contains(&code),
                "{code} is not in the list of codes: {sample}"
            );
        }
        if writing() {
            // The shell's test writes the whole file, these samples first.
            return;
        }
        let text = std::fs::read_to_string(in_repository(ERROR_SAMPLES)).unwrap_or_default();
        let checked_in: Vec<Value> = serde_json::from_str(&text).unwrap_or_default();
        assert!(
            checked_in.get(..samples.len()) == Some(samples.as_slice()),
            "{ERROR_SAMPLES} is out of date: run `CURVELAB_WRITE_JSON=1 cargo test -p \
             curvelab-protocol -p curvelab-app`; its first samples should be:\n{}",
            serde_json::to_string_pretty(&samples).unwrap_or_default()
        );
    }
}
