//! Writing a project file in the canonical form or the spreadsheet preset.

use std::fmt::Write as _;

use super::number::format_number;
use super::read::strip_padding;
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
        if let Some((key, value)) = metadata_line(key, value) {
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

/// A metadata entry as it can be written and read back unchanged: the key
/// without `:` and control characters (line breaks), the value on one line
/// without trailing delimiters; `None` for an empty key or the reserved `curve`.
fn metadata_line(key: &str, value: &str) -> Option<(String, String)> {
    let key: String = key
        .chars()
        .map(|c| if c == ':' || c.is_control() { ' ' } else { c })
        .collect();
    let key = key.trim();
    if key.is_empty() || key.eq_ignore_ascii_case("curve") {
        return None;
    }
    let value: String = value
        .chars()
        .map(|c| if c.is_control() { ' ' } else { c })
        .collect();
    let value = strip_padding(value.trim()).trim();
    Some((key.to_owned(), value.to_owned()))
}
