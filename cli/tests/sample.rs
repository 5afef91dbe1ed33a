//! `curvelab sample` as a user runs it: on the shared fixtures, good and bad.

mod common;

use common::{curvelab, fixtures};

fn text(bytes: &[u8]) -> String {
    String::from_utf8_lossy(bytes).into_owned()
}

#[test]
fn replays_the_recorded_sampling_of_figure_8() {
    let out = curvelab(&["sample", "figure8-hermite-n.csv"]);
    assert!(
        out.status.success(),
        "status {:?}, stderr {}",
        out.status,
        text(&out.stderr)
    );
    let stdout = text(&out.stdout);
    let file = std::fs::read_to_string(fixtures().join("figure8-hermite-n.csv")).expect("fixture");
    // Every C row of the file (x, y, arc, t) comes back as a sample row (arc, t, x, y).
    let expected: Vec<String> = file
        .lines()
        .filter(|l| l.starts_with("C,"))
        .map(|l| {
            let f: Vec<&str> = l.split(',').collect();
            format!("{},{},{},{}", f[4], f[5], f[2], f[3])
        })
        .collect();
    let got: Vec<&str> = stdout.lines().skip(1).collect();
    assert_eq!(
        stdout.lines().next(),
        Some("arc,t,x,y"),
        "header of {stdout}"
    );
    assert_eq!(got.len(), expected.len(), "sample count");
    for (g, e) in got.iter().zip(&expected) {
        let g: Vec<f64> = g.split(',').map(|v| v.parse().expect("number")).collect();
        let e: Vec<f64> = e.split(',').map(|v| v.parse().expect("number")).collect();
        assert_eq!(g[..2], e[..2], "arc and t replayed exactly: {g:?} vs {e:?}");
        // The file's x, y come from an independent evaluation of the same formula.
        let close = |a: f64, b: f64| (a - b).abs() <= 1e-9 * b.abs().max(1.0);
        assert!(
            close(g[2], e[2]) && close(g[3], e[3]),
            "point {g:?} vs the file's {e:?}"
        );
    }
    let arcs: std::collections::BTreeSet<&str> =
        got.iter().filter_map(|l| l.split(',').next()).collect();
    assert_eq!(arcs.len(), 5, "five arcs: {arcs:?}");
}

#[test]
fn a_plain_xy_list_needs_a_curve_type_and_takes_a_step() {
    let out = curvelab(&["sample", "xy-headerless.csv"]);
    assert_eq!(out.status.code(), Some(2), "exit status");
    let err = text(&out.stderr);
    assert!(
        err.starts_with("xy-headerless.csv: "),
        "FILE: prefix: {err}"
    );
    assert!(err.contains("--curve"), "says how to fix it: {err}");
    assert_eq!(err.lines().count(), 1, "one line: {err}");

    let out = curvelab(&[
        "sample",
        "xy-headerless.csv",
        "--curve",
        "bezier",
        "--step",
        "0.5",
    ]);
    assert!(out.status.success(), "stderr {}", text(&out.stderr));
    let rows: Vec<String> = text(&out.stdout).lines().map(str::to_owned).collect();
    assert_eq!(rows.len(), 4, "header and t = 0, 0.5, 1: {rows:?}");
    assert_eq!(
        rows[1].split(',').take(2).collect::<Vec<_>>(),
        ["0", "0"],
        "first row {rows:?}"
    );
    assert_eq!(
        rows[3].split(',').take(2).collect::<Vec<_>>(),
        ["0", "1"],
        "last row {rows:?}"
    );
}

#[test]
fn every_bad_fixture_is_one_line_with_its_line_number_and_status_2() {
    let bad = fixtures().join("bad");
    let mut names: Vec<_> = std::fs::read_dir(&bad)
        .expect("bad fixtures")
        .map(|e| e.expect("entry").file_name().to_string_lossy().into_owned())
        .collect();
    names.sort();
    assert!(names.len() >= 15, "at least 15 bad files: {names:?}");
    for name in names {
        let rel = format!("bad/{name}");
        let out = curvelab(&["sample", &rel, "--curve", "hermite-n"]);
        let err = text(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{name}: status, stderr {err}");
        assert!(
            err.starts_with(&format!("{rel}:")),
            "{name}: FILE: prefix: {err}"
        );
        assert_eq!(err.lines().count(), 1, "{name}: one line: {err}");
        assert!(!err.contains("panicked"), "{name}: {err}");
    }
}

#[test]
fn a_bad_line_is_named_in_the_prefix() {
    let out = curvelab(&["sample", "bad/arc-ends-before-1.csv"]);
    let err = text(&out.stderr);
    assert!(
        err.starts_with("bad/arc-ends-before-1.csv:7: column 6: "),
        "line and column: {err}"
    );
}

#[test]
fn help_explains_with_an_example() {
    let out = curvelab(&["sample", "--help"]);
    let help = text(&out.stdout);
    assert!(out.status.success(), "status {:?}", out.status);
    assert!(
        help.contains("curvelab sample task1.csv"),
        "example in {help}"
    );
    assert!(help.contains("--step"), "options in {help}");
    let top = text(&curvelab(&["--help"]).stdout);
    assert!(top.contains("sample"), "subcommands in {top}");
}

#[test]
fn a_step_outside_the_range_is_refused() {
    let out = curvelab(&["sample", "figure8-hermite-n.csv", "--step", "3"]);
    assert_eq!(out.status.code(), Some(2), "usage errors exit 2 too");
    assert!(
        text(&out.stderr).contains("0.0001"),
        "says the range: {}",
        text(&out.stderr)
    );
}

#[test]
fn a_catmull_rom_file_is_sampled_with_its_own_alpha() {
    let mut outputs = Vec::new();
    for name in ["catmull-rom-uniform.csv", "catmull-rom-centripetal.csv"] {
        let path = format!("../../examples/{name}");
        let out = curvelab(&["sample", &path, "--step", "0.5"]);
        assert!(out.status.success(), "{name}: stderr {}", text(&out.stderr));
        let bytes = std::fs::read(fixtures().join(&path)).expect("the example");
        let curve = curvelab_core::read_csv(&bytes)
            .and_then(|p| p.to_curve(None))
            .expect("a curve");
        let rows: Vec<Vec<f64>> = text(&out.stdout)
            .lines()
            .skip(1)
            .map(|l| l.split(',').map(|v| v.parse().expect("number")).collect())
            .collect();
        assert_eq!(
            rows.len(),
            6 * 3,
            "{name}: seven points, six arcs at t = 0, 0.5, 1"
        );
        for row in &rows {
            let p = curve.point(row[0] as usize, row[1]).expect("on the curve");
            assert_eq!((row[2], row[3]), (p.x, p.y), "{name}: {row:?}");
        }
        outputs.push(rows);
    }
    assert_ne!(
        outputs[0], outputs[1],
        "α = 0 and α = ½ make different curves"
    );
}

#[test]
fn by_length_places_the_samples_one_spacing_apart_along_the_curve() {
    let path = "../../examples/fig4-bezier-1.csv";
    let out = curvelab(&["sample", path, "--by-length", "50"]);
    assert!(out.status.success(), "stderr {}", text(&out.stderr));
    let rows: Vec<Vec<f64>> = text(&out.stdout)
        .lines()
        .skip(1)
        .map(|l| l.split(',').map(|v| v.parse().expect("number")).collect())
        .collect();
    // A line 781 units long: a sample every 50 units and one at its end.
    let (first, last) = (&rows[0], &rows[rows.len() - 1]);
    let length = ((last[2] - first[2]).powi(2) + (last[3] - first[3]).powi(2)).sqrt();
    assert_eq!(rows.len(), (length / 50.0).ceil() as usize + 1, "{length}");
    for pair in rows.windows(2).take(rows.len() - 2) {
        let gap = ((pair[1][2] - pair[0][2]).powi(2) + (pair[1][3] - pair[0][3]).powi(2)).sqrt();
        assert!((gap - 50.0).abs() < 1e-9, "{pair:?}: {gap}");
    }
    assert_eq!(last[1], 1.0);
}

#[test]
fn by_length_refuses_a_spacing_that_is_no_length_and_a_step_beside_it() {
    let out = curvelab(&["sample", "figure8-hermite-n.csv", "--by-length=0"]);
    assert_eq!(out.status.code(), Some(2), "{}", text(&out.stderr));
    assert!(
        text(&out.stderr).contains("not a positive length"),
        "{}",
        text(&out.stderr)
    );
    let out = curvelab(&[
        "sample",
        "figure8-hermite-n.csv",
        "--by-length",
        "5",
        "--step",
        "0.1",
    ]);
    assert_eq!(out.status.code(), Some(2), "{}", text(&out.stderr));
    // Too fine for the sample limit: said before anything is computed.
    let out = curvelab(&["sample", "figure8-hermite-n.csv", "--by-length", "1e-6"]);
    assert!(!out.status.success());
    assert!(
        text(&out.stderr).contains("at most"),
        "{}",
        text(&out.stderr)
    );
}
