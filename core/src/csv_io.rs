//! The CurveLab project file (CSV): reading what people and spreadsheets make of it, writing the canonical form.
//!
//! The format is specified in `docs/csv-format.md`. Everything here works on
//! bytes and strings; the app does the file I/O.

mod decode;
mod fields;
mod number;
mod read;
mod rules;
mod write;

use crate::{Project, Result, Sample};

use crate::limits::{MAX_CSV_BYTES, MAX_CSV_ENTRIES, MAX_CSV_LINES};

/// How [`write_csv`] lays out the file.
#[derive(
    Debug, Clone, Copy, PartialEq, Eq, Hash, Default, serde::Serialize, serde::Deserialize,
)]
pub enum CsvPreset {
    /// The canonical form: UTF-8 without BOM, `,` delimiter, decimal point, LF.
    #[default]
    Canonical,
    /// For spreadsheets in comma-decimal locales (Slovak, Czech, German, …):
    /// `;` delimiter, decimal comma, UTF-8 BOM, CRLF.
    Spreadsheet,
}

/// Reads a project file.
///
/// Takes the canonical form and what spreadsheets and people make of it (see
/// `docs/csv-format.md`). The `C` rows' t values are kept per arc in
/// [`Project::recorded_ts`]; their x and y are checked to be numbers but not kept.
/// The reader does not check that the number of points fits the curve type:
/// that happens when the curve is built.
///
/// # Errors
/// [`Error::FileTooLarge`](crate::Error::FileTooLarge) over [`MAX_CSV_BYTES`];
/// [`Error::Encoding`](crate::Error::Encoding) for text that is not UTF-8 or
/// UTF-16; [`Error::Csv`](crate::Error::Csv) naming the line (and column) of
/// the first problem and what was expected there.
pub fn read_csv(bytes: &[u8]) -> Result<Project> {
    let text = decode::decode(bytes)?;
    read::read(&text)
}

/// As [`read_csv`], with the line (from 1) of each entry of [`Project::metadata`].
pub(crate) fn read_csv_located(bytes: &[u8]) -> Result<(Project, Vec<usize>)> {
    let text = decode::decode(bytes)?;
    read::read_located(&text)
}

/// Writes a project file, with `samples` as its `C` rows (in the given order).
///
/// `P` and `V` rows are written in the order of [`Project::entries`] and
/// numbered by that order. Numbers are written in the shortest form that
/// reads back to the same `f64` (`120`, not `120.0`; `-0` as `0`), so
/// writing what [`read_csv`] read gives the same file again. Non-finite
/// coordinates are written as `NaN`/`inf`, which [`read_csv`] refuses.
///
/// A project with [`Project::length_column`] set gets the `s` column, left empty: use
/// [`write_csv_with_lengths`] to fill it.
pub fn write_csv(project: &Project, samples: &[Sample], preset: CsvPreset) -> String {
    write::write(project, samples, &[], preset)
}

/// As [`write_csv`], with the optional `s` column (header `kind,index,x,y,arc,t,s`) when the
/// project has [`Project::length_column`] set: `lengths[k]` in the row of `samples[k]`, the
/// length of the curve from its start to that sample ([`Curve::lengths_at`](crate::Curve::lengths_at)
/// measures them), empty on `P` and `V` rows. Without the flag, `lengths` is not used.
pub fn write_csv_with_lengths(
    project: &Project,
    samples: &[Sample],
    lengths: &[f64],
    preset: CsvPreset,
) -> String {
    write::write(project, samples, lengths, preset)
}

/// The samples alone as CSV: the header `arc,t,x,y`, then one row per sample,
/// numbers in the shortest form that reads back to the same f64 (what
/// `curvelab sample` prints).
pub fn write_samples_csv(samples: &[Sample]) -> String {
    write::samples_only(samples, &[])
}

/// As [`write_samples_csv`], with more columns after `arc,t,x,y`: each entry of `extra` is a
/// column's name and its value at each sample (`None`, or a missing value, is an empty field),
/// such as the speed, length and curvature that `curvelab sample --with` prints.
pub fn write_samples_csv_with(samples: &[Sample], extra: &[(&str, &[Option<f64>])]) -> String {
    write::samples_only(samples, extra)
}
