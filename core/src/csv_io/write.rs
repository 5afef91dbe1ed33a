//! Writing a project file in the canonical form or the spreadsheet preset.

use std::fmt::Write as _;

use super::number::format_number;
use super::read::clean_metadata;
use super::CsvPreset;
use crate::{EntryKind, Project, Sample};

/// Writes `project` with `samples` as its `C` rows.
pub(super) fn write(project: &Project, samples: &[Sample], preset: CsvPreset) -> String {
    let (delimiter, comma, newline) = match preset {
        CsvPreset::Canonical => (',', false, "\n"),
        CsvPreset::Spreadsheet => (';', true, "\r\n"),
    };
    let mut out = String::with_capacity(64 + 48 * (project.entries.len() + samples.len()));
    if preset == CsvPreset::Spreadsheet {
        out.push('\u{FEFF}');
    }
    let comment = |out: &mut String, text: String| {
        if preset == CsvPreset::Spreadsheet && text.contains([';', '"']) {
            out.push('"');
            out.push_str(&text.replace('"', "\"\""));
            out.push('"');
        } else {
            out.push_str(&text);
        }
        out.push_str(newline);
    };
    comment(&mut out, "# curvelab 1".to_owned());
    if let Some(kind) = project.curve {
        comment(&mut out, format!("# curve: {}", kind.id()));
    }
    for (key, value) in &project.metadata {
        if key.trim().eq_ignore_ascii_case("curve") {
            continue;
        }
        if let Some((key, value)) = clean_metadata(key, value) {
            comment(&mut out, format!("# {key}: {value}"));
        }
    }
    let header = ["kind", "index", "x", "y", "arc", "t"];
    out.push_str(&header.join(&delimiter.to_string()));
    out.push_str(newline);
    let num = |v: f64| format_number(v, comma);
    let d = delimiter;
    let (mut p, mut v) = (0, 0);
    for entry in &project.entries {
        let (kind, index) = match entry.kind {
            EntryKind::P => ("P", &mut p),
            EntryKind::V => ("V", &mut v),
        };
        let (x, y) = (num(entry.point.x), num(entry.point.y));
        let _ = write!(out, "{kind}{d}{index}{d}{x}{d}{y}{d}{d}{newline}");
        *index += 1;
    }
    for (i, sample) in samples.iter().enumerate() {
        let (x, y, t) = (num(sample.point.x), num(sample.point.y), num(sample.t));
        let arc = sample.arc;
        let _ = write!(out, "C{d}{i}{d}{x}{d}{y}{d}{arc}{d}{t}{newline}");
    }
    out
}
