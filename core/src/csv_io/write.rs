//! Writing a project file in the canonical form or the spreadsheet preset.

use std::fmt::Write as _;

use super::number::format_number;
use super::rules::clean_metadata;
use super::CsvPreset;
use crate::{EntryKind, Project, Sample};

/// Writes `project` with `samples` as its `C` rows; with the `s` column when the project has it
/// ([`Project::length_column`]), `lengths[k]` in sample k's row (an empty field past its end).
pub(super) fn write(
    project: &Project,
    samples: &[Sample],
    lengths: &[f64],
    preset: CsvPreset,
) -> String {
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
    let header = ["kind", "index", "x", "y", "arc", "t", "s"];
    let columns = if project.length_column { 7 } else { 6 };
    out.push_str(&header[..columns].join(&delimiter.to_string()));
    out.push_str(newline);
    let num = |v: f64| format_number(v, comma);
    let d = delimiter;
    let s_empty = if project.length_column {
        d.to_string()
    } else {
        String::new()
    };
    let (mut p, mut v) = (0, 0);
    for entry in &project.entries {
        let (kind, index) = match entry.kind {
            EntryKind::P => ("P", &mut p),
            EntryKind::V => ("V", &mut v),
        };
        let (x, y) = (num(entry.point.x), num(entry.point.y));
        let _ = write!(out, "{kind}{d}{index}{d}{x}{d}{y}{d}{d}{s_empty}{newline}");
        *index += 1;
    }
    for (i, sample) in samples.iter().enumerate() {
        let (x, y, t) = (num(sample.point.x), num(sample.point.y), num(sample.t));
        let arc = sample.arc;
        let _ = write!(out, "C{d}{i}{d}{x}{d}{y}{d}{arc}{d}{t}");
        if project.length_column {
            out.push(d);
            if let Some(&length) = lengths.get(i) {
                out.push_str(&num(length));
            }
        }
        out.push_str(newline);
    }
    out
}

/// `arc,t,x,y` rows of `samples`, then one column per entry of `extra` (its name and a value
/// per sample, `None` written as an empty field), canonical numbers, LF.
pub(super) fn samples_only(samples: &[Sample], extra: &[(&str, &[Option<f64>])]) -> String {
    let mut out = String::with_capacity(16 + (40 + 20 * extra.len()) * samples.len());
    out.push_str("arc,t,x,y");
    for (name, _) in extra {
        out.push(',');
        out.push_str(name);
    }
    out.push('\n');
    for (i, s) in samples.iter().enumerate() {
        let (t, x, y) = (
            format_number(s.t, false),
            format_number(s.point.x, false),
            format_number(s.point.y, false),
        );
        let _ = write!(out, "{},{t},{x},{y}", s.arc);
        for (_, values) in extra {
            out.push(',');
            if let Some(v) = values.get(i).copied().flatten() {
                out.push_str(&format_number(v, false));
            }
        }
        out.push('\n');
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{CurveKind, Entry, Point};

    fn design_example() -> (Project, Vec<Sample>) {
        let project = Project {
            curve: Some(CurveKind::HermiteN),
            entries: vec![
                Entry::p(0, Point::new(120.0, 80.0)),
                Entry::v(0, Point::new(180.0, 160.0)),
            ],
            ..Project::default()
        };
        let samples = vec![
            Sample {
                arc: 0,
                t: 0.0,
                point: Point::new(120.0, 80.0),
            },
            Sample {
                arc: 0,
                t: 0.01,
                point: Point::new(123.51, -0.0),
            },
        ];
        (project, samples)
    }

    #[test]
    fn canonical_form_as_the_design_shows_it() {
        let (project, samples) = design_example();
        let text = write(&project, &samples, &[], CsvPreset::Canonical);
        assert_eq!(
            text,
            "# curvelab 1\n# curve: hermite-n\nkind,index,x,y,arc,t\nP,0,120,80,,\nV,0,180,160,,\n\
             C,0,120,80,0,0\nC,1,123.51,0,0,0.01\n",
            "canonical"
        );
    }

    #[test]
    fn spreadsheet_preset_uses_semicolons_commas_bom_and_crlf() {
        let (project, samples) = design_example();
        let text = write(&project, &samples, &[], CsvPreset::Spreadsheet);
        assert_eq!(
            text,
            "\u{FEFF}# curvelab 1\r\n# curve: hermite-n\r\nkind;index;x;y;arc;t\r\nP;0;120;80;;\r\n\
             V;0;180;160;;\r\nC;0;120;80;0;0\r\nC;1;123,51;0;0;0,01\r\n",
            "spreadsheet"
        );
    }

    #[test]
    fn the_length_column_is_filled_on_c_rows_and_empty_on_the_others() {
        let (mut project, samples) = design_example();
        project.length_column = true;
        let text = write(&project, &samples, &[0.0, 4.25], CsvPreset::Canonical);
        assert_eq!(
            text,
            "# curvelab 1\n# curve: hermite-n\nkind,index,x,y,arc,t,s\nP,0,120,80,,,\n\
             V,0,180,160,,,\nC,0,120,80,0,0,0\nC,1,123.51,0,0,0.01,4.25\n",
            "canonical"
        );
        let text = write(&project, &samples, &[0.0], CsvPreset::Spreadsheet);
        assert!(
            text.ends_with(
                "kind;index;x;y;arc;t;s\r\nP;0;120;80;;;\r\nV;0;180;160;;;\r\n\
                            C;0;120;80;0;0;0\r\nC;1;123,51;0;0;0,01;\r\n"
            ),
            "spreadsheet, a sample without its length: {text}"
        );
    }
}
