//! The optional `s` column of the project file: written from the curve, read back, kept.

use curvelab_core::{
    export_csv, export_csv_with_lengths, read_csv, ArcSampling, CsvPreset, Curve, CurveKind, Error,
    Point, Step,
};

fn curve(kind: CurveKind, coords: &[(f64, f64)]) -> Curve {
    let placed: Vec<Point> = coords.iter().map(|&(x, y)| Point::new(x, y)).collect();
    Curve::new(kind, &placed).expect("a curve")
}

fn line() -> Curve {
    curve(CurveKind::Bezier1, &[(100.0, 100.0), (400.0, 500.0)])
}

fn step(dt: f64) -> Vec<ArcSampling> {
    vec![ArcSampling::Step(Step::new(dt).expect("a step"))]
}

/// The last field of each `C` row, as a number.
fn s_values(text: &str, delimiter: char) -> Vec<f64> {
    text.lines()
        .filter(|l| l.starts_with('C'))
        .map(|l| {
            let field = l.trim_end().rsplit(delimiter).next().expect("a field");
            field.replace(',', ".").parse().expect("a number")
        })
        .collect()
}

#[test]
fn a_line_gets_its_lengths_on_the_c_rows_only() {
    let text = export_csv_with_lengths(&line(), &step(0.25), CsvPreset::Canonical).expect("export");
    assert!(
        text.contains(
            "\nkind,index,x,y,arc,t,s\nP,0,100,100,,,\nP,1,400,500,,,\nC,0,100,100,0,0,0\n"
        ),
        "{text}"
    );
    let s = s_values(&text, ',');
    assert_eq!(s.len(), 5, "{text}");
    for (k, v) in s.iter().enumerate() {
        assert!(
            (v - 125.0 * k as f64).abs() < 1e-9,
            "sample {k}: {v} in {text}"
        );
    }
}

#[test]
fn export_import_export_keeps_the_column_in_both_presets() {
    let hermite = curve(
        CurveKind::HermiteN,
        &[
            (120.0, 80.0),
            (180.0, 160.0),
            (400.0, 300.0),
            (420.0, 380.0),
            (600.0, 100.0),
            (700.0, 50.0),
        ],
    );
    for preset in [CsvPreset::Canonical, CsvPreset::Spreadsheet] {
        for (curve, sampling) in [
            (line(), step(0.1)),
            (hermite.clone(), step(0.01)),
            (
                hermite.clone(),
                vec![ArcSampling::Even(Step::new(0.02).expect("a step"))],
            ),
        ] {
            let first = export_csv_with_lengths(&curve, &sampling, preset).expect("export");
            let project = read_csv(first.as_bytes()).expect("read back");
            assert!(
                project.length_column,
                "{preset:?}: the file had s: {project:?}"
            );
            let again = export_csv_with_lengths(
                &project.to_curve(None).expect("a curve"),
                &project.recorded_sampling(),
                preset,
            )
            .expect("export again");
            assert_eq!(again, first, "{preset:?}: export → import → export");
            // The last sample's length is the curve's.
            let delimiter = if preset == CsvPreset::Canonical {
                ','
            } else {
                ';'
            };
            let last = *s_values(&first, delimiter).last().expect("samples");
            assert!(
                (last - curve.length()).abs() < 1e-9 * curve.length(),
                "{last} vs {}",
                curve.length()
            );
        }
    }
}

#[test]
fn a_file_without_the_column_reads_and_writes_without_it() {
    let text = export_csv(&line(), &step(0.5), CsvPreset::Canonical).expect("export");
    let project = read_csv(text.as_bytes()).expect("read");
    assert!(!project.length_column, "{project:?}");
    assert!(!text.contains(",s\n"), "{text}");
}

#[test]
fn the_column_is_read_from_a_spreadsheet_with_decimal_commas_and_not_used() {
    // Excel's way: BOM, `;`, decimal commas, CRLF, rows padded; the s values are wrong on
    // purpose and change nothing: they are checked to be numbers and dropped.
    let text = "\u{FEFF}# curvelab 1\r\n# curve: bezier-1\r\nkind;index;x;y;arc;t;s\r\n\
                P;0;100;100;;;\r\nP;1;400;500;;;\r\nC;0;100;100;0;0;0\r\n\
                C;1;250;300;0;0,5;17,5\r\nC;2;400;500;0;1;\r\n";
    let project = read_csv(text.as_bytes()).expect("read");
    assert!(project.length_column, "{project:?}");
    assert_eq!(
        project.recorded_ts,
        vec![vec![0.0, 0.5, 1.0]],
        "{project:?}"
    );
    let without = read_csv(
        text.replace(";s\r\n", "\r\n")
            .replace(";;;\r\n", ";;\r\n")
            .replace(";0;0;0\r\n", ";0;0\r\n")
            .replace(";0,5;17,5", ";0,5")
            .replace(";1;\r\n", ";1\r\n")
            .as_bytes(),
    )
    .expect("the same file without s");
    assert_eq!(
        (&without.entries, &without.recorded_ts),
        (&project.entries, &project.recorded_ts),
        "the same project but for the column"
    );
}

#[test]
fn a_bad_length_is_refused_with_its_line_and_column() {
    for (value, message) in [
        ("abc", "\"abc\" is not a number"),
        (
            "NaN",
            "\"NaN\" is not a number: coordinates must be finite numbers",
        ),
        (
            "1e400",
            "\"1e400\" is too large: numbers must be finite (at most about 1.8e308)",
        ),
    ] {
        let text = format!(
            "# curvelab 1\n# curve: bezier-1\nkind,index,x,y,arc,t,s\nP,0,100,100,,,\nP,1,400,500,,,\n\
             C,0,100,100,0,0,0\nC,1,400,500,0,1,{value}\n"
        );
        match read_csv(text.as_bytes()) {
            Err(err @ Error::Csv { .. }) => {
                assert_eq!(
                    (err.line(), err.column()),
                    (Some(7), Some(7)),
                    "{value}: {err}"
                );
                assert!(err.to_string().contains(message), "{value}: {err}");
            }
            other => panic!("{value}: {other:?}"),
        }
    }
}
