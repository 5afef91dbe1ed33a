//! The shared CSV fixtures in `tests/fixtures/`: what each good file reads as, the
//! exact message of each bad one, and the canonical export pair.

use std::path::PathBuf;

use curvelab_core::{read_csv, write_csv, CsvPreset, CurveKind, EntryKind, Point, Project, Sample};

fn fixture(name: &str) -> Vec<u8> {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../tests/fixtures")
        .join(name);
    std::fs::read(&path).unwrap_or_else(|e| panic!("cannot read {}: {e}", path.display()))
}

fn read(name: &str) -> Project {
    read_csv(&fixture(name)).unwrap_or_else(|e| panic!("{name}: {e}"))
}

fn points(project: &Project) -> Vec<(f64, f64)> {
    project.placed().iter().map(|p| (p.x, p.y)).collect()
}

#[test]
fn excel_semicolon_decimal_comma_bom_crlf() {
    let project = read("excel-semicolon-comma.csv");
    assert_eq!(project.curve, Some(CurveKind::Bezier3), "{project:?}");
    assert_eq!(
        points(&project),
        [
            (120.0, 80.0),
            (260.5, 540.25),
            (610.0, 560.0),
            (780.75, 110.0)
        ],
        "{project:?}"
    );
    assert_eq!(
        project.recorded_ts,
        [vec![0.0, 0.25, 0.5, 0.75, 1.0]],
        "{project:?}"
    );
    assert_eq!(
        project.meta("exercise"),
        Some("2"),
        "{:?}",
        project.metadata
    );
    assert_eq!(
        project.meta("student"),
        Some("Ján Novák"),
        "{:?}",
        project.metadata
    );
}

#[test]
fn excel_sep_line_and_lowercase_kinds() {
    let project = read("excel-sep-line.csv");
    assert_eq!(project.curve, None, "no # curve: line");
    let kinds: Vec<EntryKind> = project.entries.iter().map(|e| e.kind).collect();
    assert_eq!(
        kinds,
        [EntryKind::P, EntryKind::V, EntryKind::P, EntryKind::V],
        "{project:?}"
    );
    assert_eq!(
        points(&project),
        [
            (120.5, 80.0),
            (180.0, 160.25),
            (400.0, 300.0),
            (420.0, 380.0)
        ],
        "{project:?}"
    );
}

#[test]
fn excel_unicode_text_is_utf16_with_tabs() {
    let project = read("excel-unicode-text.csv");
    assert_eq!(project.entries.len(), 12, "{project:?}");
    assert_eq!(
        points(&project)[..2],
        [(100.0, 350.0), (160.0, 480.0)],
        "{project:?}"
    );
}

#[test]
fn libreoffice_quoted_cells_and_empty_rows() {
    let project = read("libreoffice-quoted.csv");
    assert_eq!(project.curve, Some(CurveKind::CoonsN), "{project:?}");
    assert_eq!(project.entries.len(), 6, "{project:?}");
    assert_eq!(points(&project)[1], (250.5, 600.0), "{project:?}");
}

#[test]
fn tab_separated_with_capital_header() {
    let project = read("tab-separated.csv");
    assert_eq!(
        points(&project),
        [
            (120.5, 80.0),
            (180.0, 160.0),
            (400.0, 300.75),
            (420.0, 380.0)
        ],
        "{project:?}"
    );
}

#[test]
fn plain_xy_lists_are_control_points_in_order() {
    for name in ["xy-headerless.csv", "xy-with-header.csv"] {
        let project = read(name);
        assert!(
            project.entries.iter().all(|e| e.kind == EntryKind::P),
            "{name}: {project:?}"
        );
        let got = points(&project);
        assert_eq!(got.len(), 4, "{name}: {got:?}");
        assert_eq!(got[3], (800.0, 420.0), "{name}: {got:?}");
    }
    assert_eq!(
        points(&read("xy-with-header.csv"))[..2],
        [(120.5, 80.0), (400.0, 300.25)],
        "spaces around fields"
    );
}

/// The t values the Figure 8 file was made with: `k·Δt` below 1, then 1.
fn figure8_ts(step: f64) -> Vec<f64> {
    let mut ts: Vec<f64> = (0..)
        .map(|k| f64::from(k) * step)
        .take_while(|&t| t < 1.0 - 1e-9)
        .collect();
    ts.push(1.0);
    ts
}

/// The `C` rows of a canonical file, as the samples that wrote them.
fn samples_of(text: &str) -> Vec<Sample> {
    text.lines()
        .filter(|l| l.starts_with("C,"))
        .map(|l| {
            let f: Vec<&str> = l.split(',').collect();
            Sample {
                arc: f[4].parse().unwrap(),
                t: f[5].parse().unwrap(),
                point: Point::new(f[2].parse().unwrap(), f[3].parse().unwrap()),
            }
        })
        .collect()
}

#[test]
fn figure8_keeps_each_arcs_step() {
    let project = read("figure8-hermite-n.csv");
    assert_eq!(project.curve, Some(CurveKind::HermiteN), "{project:?}");
    assert_eq!(project.entries.len(), 12, "six points with vectors");
    let lengths: Vec<usize> = project.recorded_ts.iter().map(Vec::len).collect();
    assert_eq!(lengths, [101, 51, 35, 26, 21], "samples per arc");
    for (arc, step) in [0.01, 0.02, 0.03, 0.04, 0.05].into_iter().enumerate() {
        assert_eq!(
            project.recorded_ts[arc],
            figure8_ts(step),
            "arc {arc}, Δt = {step}"
        );
    }
}

#[test]
fn figure8_c_rows_are_the_hermite_values() {
    let text = String::from_utf8(fixture("figure8-hermite-n.csv")).unwrap();
    let project = read_csv(text.as_bytes()).unwrap();
    let placed = project.placed();
    for s in samples_of(&text) {
        let (p0, v0, p1, v1) = (
            placed[2 * s.arc],
            placed[2 * s.arc + 1] - placed[2 * s.arc],
            placed[2 * s.arc + 2],
            placed[2 * s.arc + 3] - placed[2 * s.arc + 2],
        );
        let t = s.t;
        let f = [
            2.0 * t * t * t - 3.0 * t * t + 1.0,
            -2.0 * t * t * t + 3.0 * t * t,
            t * t * t - 2.0 * t * t + t,
            t * t * t - t * t,
        ];
        let x = f[0] * p0.x + f[1] * p1.x + f[2] * v0.x + f[3] * v1.x;
        let y = f[0] * p0.y + f[1] * p1.y + f[2] * v0.y + f[3] * v1.y;
        assert!(
            (x - s.point.x).abs() < 1e-9 && (y - s.point.y).abs() < 1e-9,
            "arc {} t {t}: file ({}, {}), formula ({x}, {y})",
            s.arc,
            s.point.x,
            s.point.y
        );
    }
}

#[test]
fn figure8_writes_back_byte_for_byte_in_both_presets() {
    let canonical = String::from_utf8(fixture("figure8-hermite-n.csv")).unwrap();
    let project = read_csv(canonical.as_bytes()).unwrap();
    let samples = samples_of(&canonical);
    assert_eq!(
        write_csv(&project, &samples, CsvPreset::Canonical),
        canonical,
        "canonical export"
    );
    let spreadsheet = String::from_utf8(fixture("figure8-spreadsheet.csv")).unwrap();
    assert_eq!(
        write_csv(&project, &samples, CsvPreset::Spreadsheet),
        spreadsheet,
        "spreadsheet export"
    );
    let again = read("figure8-spreadsheet.csv");
    assert_eq!(
        again, project,
        "the spreadsheet preset reads back the same project"
    );
}

#[test]
fn canonical_pair_end_to_end() {
    let project = read("roundtrip-input.csv");
    let expected = String::from_utf8(fixture("roundtrip-expected.csv")).unwrap();
    let written = write_csv(&project, &[], CsvPreset::Canonical);
    assert_eq!(written, expected, "export of the messy input");
    let again = read_csv(written.as_bytes()).unwrap();
    assert_eq!(again, project, "the export reads back the same project");
    assert_eq!(
        write_csv(&again, &[], CsvPreset::Canonical),
        expected,
        "export → import → export"
    );
}

/// Each bad file, the line and column of its error, and the whole message.
const BAD: &[(&str, usize, Option<usize>, &str)] = &[
    ("arc-ends-before-1.csv", 7, Some(6), "line 7, column 6: arc 0 ends at t = 0.5; each arc's samples end at t = 1"),
    ("arc-gap.csv", 9, Some(5), "line 9, column 5: expected arc 0 or 1 here, found arc 2: C rows go arc by arc, from arc 0"),
    ("catmull-rom-bad-alpha.csv", 3, Some(1), "line 3, column 1: \"1.5\" is not a parametrisation α; expected a number from 0 to 1 (0 uniform, 0.5 centripetal, 1 chordal)"),
    ("catmull-rom-bad-tension.csv", 4, Some(1), "line 4, column 1: \"tight\" is not a tension τ; expected a number from -1 to 1 (0 Catmull-Rom, 1 no tangents)"),
    ("catmull-rom-second-tension.csv", 5, Some(1), "line 5, column 1: a second \"# tension:\" line; it is already set on line 3"),
    ("kochanek-bartels-bad-bias.csv", 4, Some(1), "line 4, column 1: \"1.5\" is not a bias B; expected a number from -1 to 1 (0 both chords alike)"),
    ("kochanek-bartels-bad-continuity.csv", 3, Some(1), "line 3, column 1: \"smooth\" is not a continuity C; expected a number from -1 to 1 (0 smooth joins)"),
    ("both-decimal-marks.csv", 7, Some(3), "line 7, column 3: \"12,5.3\" is not a number: it has both a decimal point and a decimal comma (thousands separators are not allowed)"),
    ("decimal-comma-in-comma-file.csv", 3, Some(1), "line 3, column 1: \"400,5\" is not a number: in a comma-separated file the decimal mark is a point (write 400.5)"),
    ("duplicate-p.csv", 4, Some(2), "line 4, column 2: P 1 is already on line 3; expected P 2 here (P rows are numbered 0, 1, 2, … in order)"),
    ("empty.csv", 1, None, "line 1: the file is empty; expected a CurveLab project (kind,index,x,y,arc,t) or a list of x,y points"),
    ("missing-vector.csv", 7, Some(1), "line 7, column 1: P 2 has no V row: the file has 4 P rows but only 2 V rows; in a Hermite file every point has the V row of its vector (only the last point may be without one)"),
    ("missing-y.csv", 3, Some(4), "line 3, column 4: y is missing; expected a number"),
    ("mixed-decimal-marks.csv", 4, Some(3), "line 4, column 3: this number has a decimal point but line 2 has a decimal comma; use one decimal mark in the whole file"),
    ("nan.csv", 3, Some(1), "line 3, column 1: \"NaN\" is not a number: coordinates must be finite numbers"),
    ("newer-version.csv", 1, Some(1), "line 1, column 1: this file is in CurveLab file format 2, made by a newer CurveLab; this version reads format 1"),
    ("p-index-gap.csv", 6, Some(2), "line 6, column 2: expected P 1 here, found P 2: P rows are numbered 0, 1, 2, … in order, without gaps"),
    ("p-row-with-t.csv", 2, Some(5), "line 2, column 5: \"0\" is not expected here: a P row leaves arc and t empty"),
    ("s-in-point-row.csv", 4, Some(7), "line 4, column 7: \"0\" is not expected here: a P row leaves s empty (s is the length of the curve to a C row's sample)"),
    ("s-not-a-number.csv", 7, Some(7), "line 7, column 7: \"half\" is not a number"),
    ("second-curve-line.csv", 3, Some(1), "line 3, column 1: a second \"# curve:\" line; the curve type is already set on line 2"),
    ("t-not-increasing.csv", 8, Some(6), "line 8, column 6: t = 0.4 does not come after the previous t = 0.5; the samples of an arc go up in t"),
    ("t-out-of-range.csv", 7, Some(6), "line 7, column 6: t = 1.5 is outside 0 … 1"),
    ("thousands-separator.csv", 4, Some(3), "line 4, column 3: \"1.234,5\" is not a number: it has both a decimal point and a decimal comma (thousands separators are not allowed)"),
    ("too-large-1e400.csv", 3, Some(2), "line 3, column 2: \"1e400\" is too large: numbers must be finite (at most about 1.8e308)"),
    ("too-many-fields-with-s.csv", 6, Some(8), "line 6, column 8: unexpected value \"note\": a row has at most 7 fields (kind,index,x,y,arc,t,s)"),
    ("too-many-fields.csv", 2, Some(7), "line 2, column 7: unexpected value \"note\": a row has at most 6 fields (kind,index,x,y,arc,t)"),
    ("unclosed-quote.csv", 3, Some(3), "line 3, column 3: the quote that opens this field is not closed on this line; expected a closing \""),
    ("unknown-curve.csv", 2, Some(1), "line 2, column 1: \"spline\" is not a curve type; expected one of hermite-1, hermite-2, hermite-3, hermite-n, bezier-1, bezier-2, bezier-3, bezier-n, coons-4, coons-n, catmull-rom-n, natural-n, kochanek-bartels-n"),
    ("unknown-header.csv", 2, None, "line 2: expected the header kind,index,x,y,arc,t (or x,y for a plain list of points) or a first row such as P,0,120,80; found \"Point;X coordinate;Y coordinate\""),
    ("unknown-kind.csv", 3, Some(1), "line 3, column 1: \"Q\" is not a row kind; expected P (point), V (vector) or C (curve sample)"),
    ("v-before-its-p.csv", 6, Some(1), "line 6, column 1: V 1 comes before its point P 1; put each V row after the P row with the same index"),
    ("windows-1250.csv", 3, None, "line 3: the file is not UTF-8 text (byte 0x9A cannot be read). It was probably saved in a regional encoding such as Windows-1250 (Central European: Slovak, Czech, Polish, Hungarian) or Windows-1252 (Western European). Save it again as UTF-8: in Excel choose \"CSV UTF-8 (Comma delimited)\"; in LibreOffice tick \"Edit filter settings\" and choose the character set \"Unicode (UTF-8)\""),
    ("xy-three-columns.csv", 2, Some(3), "line 2, column 3: unexpected value \"7\": a plain list of points has two columns, x and y"),
];

#[test]
fn every_bad_fixture_names_its_line_and_problem() {
    for &(name, line, column, message) in BAD {
        let err = read_csv(&fixture(&format!("bad/{name}"))).unwrap_err();
        assert_eq!(err.to_string(), message, "{name}");
        assert_eq!(err.line(), Some(line), "{name}: line of {err}");
        assert_eq!(err.column(), column, "{name}: column of {err}");
    }
}

#[test]
fn files_that_are_no_text_say_what_they_are() {
    let err = read_csv(&fixture("bad/workbook.xlsx.csv")).unwrap_err();
    assert_eq!(
        err.to_string(),
        "this is a spreadsheet workbook (.xlsx or .ods) or another zip archive, not a CSV file. \
         Save the points as CSV (in the spreadsheet: File, Save As, \"CSV UTF-8\") and import that file",
        "workbook"
    );
    let err = read_csv(&fixture("bad/utf16-odd-length.csv")).unwrap_err();
    assert!(
        err.to_string()
            .starts_with("the file looks like UTF-16 text but has an odd number of bytes"),
        "{err}"
    );
    assert_eq!(err.line(), None, "{err}");
}

#[test]
fn every_bad_fixture_is_tested() {
    let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../tests/fixtures/bad");
    let mut names: Vec<String> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    names.sort();
    let tested: Vec<&str> = BAD
        .iter()
        .map(|b| b.0)
        .chain(["utf16-odd-length.csv", "workbook.xlsx.csv"])
        .collect();
    for name in &names {
        assert!(tested.contains(&name.as_str()), "{name} has no test");
    }
    assert!(names.len() >= 15, "{} bad fixtures", names.len());
}
