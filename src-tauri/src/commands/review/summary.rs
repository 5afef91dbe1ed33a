//! The summary of a review as CSV: one line per submission, for a spreadsheet or the course's records.

use serde::Deserialize;

/// One line of the summary, as the gallery shows it.
#[derive(Debug, Clone, Deserialize)]
pub(crate) struct SummaryRow {
    file: String,
    curve: Option<String>,
    points: usize,
    max: Option<f64>,
    mean: Option<f64>,
    pass: Option<bool>,
    error: Option<String>,
}

/// The summary as CSV: `file,type,points,max,mean,pass,error`, distances to 3 decimals.
pub(super) fn summary_csv(rows: &[SummaryRow]) -> String {
    let mut out = String::from("file,type,points,max,mean,pass,error\n");
    for row in rows {
        let distance = |d: Option<f64>| d.map_or_else(String::new, |d| format!("{d:.3}"));
        let fields = [
            field(&row.file),
            field(row.curve.as_deref().unwrap_or("")),
            if row.error.is_some() && row.points == 0 {
                String::new()
            } else {
                row.points.to_string()
            },
            distance(row.max),
            distance(row.mean),
            row.pass
                .map_or_else(String::new, |p| if p { "yes" } else { "no" }.to_owned()),
            field(row.error.as_deref().unwrap_or("")),
        ];
        out.push_str(&fields.join(","));
        out.push('\n');
    }
    out
}

/// A CSV field: quoted when it holds a delimiter, a quote or a line break; a leading `=`, `+`,
/// `-` or `@` is kept as text so that a spreadsheet does not run it as a formula.
fn field(text: &str) -> String {
    let guarded = if text.starts_with(['=', '+', '-', '@']) {
        format!("'{text}")
    } else {
        text.to_owned()
    };
    if guarded.contains([',', '"', '\n', '\r', ';']) {
        format!("\"{}\"", guarded.replace('"', "\"\""))
    } else {
        guarded
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_summary_quotes_what_needs_it_and_leaves_unknowns_empty() {
        let rows = [
            SummaryRow {
                file: "anna.csv".into(),
                curve: Some("bezier-2".into()),
                points: 3,
                max: Some(1.23456),
                mean: Some(0.5),
                pass: Some(true),
                error: None,
            },
            SummaryRow {
                file: "=bob, \"2\".csv".into(),
                curve: None,
                points: 0,
                max: None,
                mean: None,
                pass: None,
                error: Some("bad.csv: line 4, column 3: \"1.234,5\" is not a number".into()),
            },
        ];
        let text = summary_csv(&rows);
        let lines: Vec<&str> = text.lines().collect();
        assert_eq!(
            lines,
            [
                "file,type,points,max,mean,pass,error",
                "anna.csv,bezier-2,3,1.235,0.500,yes,",
                "\"'=bob, \"\"2\"\".csv\",,,,,,\"bad.csv: line 4, column 3: \"\"1.234,5\"\" is not a number\"",
            ],
            "{text}"
        );
    }
}
