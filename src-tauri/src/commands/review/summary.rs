//! The summary of a review as CSV, in the columns `curvelab check --summary` writes too
//! (`curvelab_core::summary_csv`).

use curvelab_core::{Comparison, SummaryLine};
use serde::Deserialize;

/// One line of the summary, as the gallery knows it.
#[derive(Debug, Clone, Deserialize)]
pub(crate) struct SummaryRow {
    file: String,
    curve: Option<String>,
    /// `None` when the file could not be read.
    points: Option<usize>,
    /// The key's tolerance, when a key is chosen.
    tolerance: Option<f64>,
    comparison: Option<Comparison>,
    error: Option<String>,
    line: Option<usize>,
}

/// The summary as CSV: `curvelab_core::SUMMARY_HEADER` and one line per row, in their order.
pub(super) fn summary_csv(rows: &[SummaryRow]) -> String {
    let lines: Vec<SummaryLine> = rows
        .iter()
        .map(|r| SummaryLine {
            file: r.file.clone(),
            curve: r.curve.clone(),
            points: r.points,
            tolerance: r.comparison.map(|c| c.tolerance).or(r.tolerance),
            score: r.comparison,
            error: r.error.clone(),
            line: r.line,
        })
        .collect();
    curvelab_core::summary_csv(&lines)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_gallery_rows_become_the_cores_summary() {
        let rows: Vec<SummaryRow> = serde_json::from_str(
            r#"[
              {"file": "anna.csv", "curve": "bezier-2", "points": 3, "tolerance": 10,
               "comparison": {"max": 1.23456, "mean": 0.5, "tolerance": 10, "pass": true},
               "error": null, "line": null},
              {"file": "=bob, \"2\".csv", "curve": null, "points": null, "tolerance": 10,
               "comparison": null,
               "error": "bad.csv: line 4, column 3: \"1.234,5\" is not a number", "line": 4},
              {"file": "cyril.csv", "curve": "coons-n", "points": 6, "tolerance": null,
               "comparison": null, "error": null, "line": null}
            ]"#,
        )
        .expect("rows as the page sends them");
        let text = summary_csv(&rows);
        assert_eq!(
            text.lines().collect::<Vec<_>>(),
            [
                curvelab_core::SUMMARY_HEADER,
                "anna.csv,bezier-2,3,pass,1.235,0.500,10,,",
                "\"'=bob, \"\"2\"\".csv\",,,error,,,10,4,\"bad.csv: line 4, column 3: \"\"1.234,5\"\" is not a number\"",
                "cyril.csv,coons-n,6,,,,,,",
            ],
            "{text}"
        );
    }
}
