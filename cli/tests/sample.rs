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
fn a_kochanek_bartels_file_is_sampled_with_its_tension_bias_and_continuity() {
    let path = "../../examples/kochanek-bartels.csv";
    let out = curvelab(&["sample", path, "--step", "0.25"]);
    assert!(out.status.success(), "stderr {}", text(&out.stderr));
    let bytes = std::fs::read(fixtures().join(path)).expect("the example");
    let project = curvelab_core::read_csv(&bytes).expect("the example reads");
    let curve = project.to_curve(None).expect("a curve");
    let plain =
        curvelab_core::Curve::new(curvelab_core::CurveKind::KochanekBartelsN, &curve.points())
            .expect("the same points with T = B = C = 0");
    let rows: Vec<Vec<f64>> = text(&out.stdout)
        .lines()
        .skip(1)
        .map(|l| l.split(',').map(|v| v.parse().expect("number")).collect())
        .collect();
    assert_eq!(
        rows.len(),
        5 * 5,
        "six points, five arcs at t = 0, ¼, ½, ¾, 1"
    );
    let mut differs = false;
    for row in &rows {
        let p = curve.point(row[0] as usize, row[1]).expect("on the curve");
        assert_eq!((row[2], row[3]), (p.x, p.y), "{row:?}");
        differs |= plain.point(row[0] as usize, row[1]).expect("plain") != p;
    }
    assert!(differs, "the file's T, B, C shape the samples");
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

/// Writes a project file of `kind` through `points` to a temporary file and returns its path.
fn temporary_project(name: &str, kind: &str, points: &[(f64, f64)]) -> std::path::PathBuf {
    let mut text = format!("# curvelab 1\n# curve: {kind}\nkind,index,x,y,arc,t\n");
    for (i, (x, y)) in points.iter().enumerate() {
        text.push_str(&format!("P,{i},{x},{y},,\n"));
    }
    let path = std::env::temp_dir().join(format!("curvelab-{}-{name}.csv", std::process::id()));
    std::fs::write(&path, text).expect("a temporary file");
    path
}

/// The rows of `curvelab sample` as numbers, an empty field as `None`, and the header.
fn measured(args: &[&str]) -> (String, Vec<Vec<Option<f64>>>) {
    let out = curvelab(args);
    assert!(
        out.status.success(),
        "{args:?}: stderr {}",
        text(&out.stderr)
    );
    let stdout = text(&out.stdout);
    let mut lines = stdout.lines();
    let header = lines.next().unwrap_or_default().to_owned();
    let rows = lines
        .map(|l| {
            l.split(',')
                .map(|v| (!v.is_empty()).then(|| v.parse().expect("number")))
                .collect()
        })
        .collect();
    (header, rows)
}

#[test]
fn with_measures_a_line_its_constant_speed_its_length_and_no_curvature() {
    // Bézier-1 from (100, 100) to (400, 500): |P1 − P0| = 500, s = 500·t, κ = 0.
    let path = temporary_project("line", "bezier-1", &[(100.0, 100.0), (400.0, 500.0)]);
    let file = path.to_str().expect("a UTF-8 path");
    let (header, rows) = measured(&[
        "sample",
        file,
        "--step",
        "0.1",
        "--with",
        "speed,length,curvature",
    ]);
    assert_eq!(header, "arc,t,x,y,speed,length,curvature");
    assert_eq!(rows.len(), 11, "{rows:?}");
    for row in &rows {
        let t = row[1].expect("t");
        let (speed, length, kappa) = (row[4].expect("speed"), row[5].expect("s"), row[6]);
        assert!((speed - 500.0).abs() < 1e-9, "speed at {t}: {speed}");
        assert!((length - 500.0 * t).abs() < 1e-9, "s at {t}: {length}");
        assert_eq!(kappa.map(f64::abs), Some(0.0), "κ at {t}: {kappa:?}");
    }
    // Any subset, in the order given; and with samples spaced along the length.
    let (header, rows) = measured(&["sample", file, "--by-length", "100", "--with", "length"]);
    assert_eq!(header, "arc,t,x,y,length");
    let lengths: Vec<f64> = rows.iter().map(|r| r[4].expect("s")).collect();
    for (k, s) in lengths.iter().enumerate() {
        assert!((s - 100.0 * k as f64).abs() < 1e-9, "{lengths:?}");
    }
    let _ = std::fs::remove_file(path);
}

#[test]
fn with_measures_a_quadratic_bezier_by_its_closed_form() {
    // B(t) = (200t, 100t²): |B′| = 200·√(1 + t²), κ = 1/(200·(1 + t²)^{3/2}),
    // s(t) = 100·(t·√(1 + t²) + asinh t).
    let path = temporary_project(
        "quadratic",
        "bezier-2",
        &[(0.0, 0.0), (100.0, 0.0), (200.0, 100.0)],
    );
    let file = path.to_str().expect("a UTF-8 path");
    let (header, rows) = measured(&["sample", file, "--with", "curvature,speed,length"]);
    assert_eq!(header, "arc,t,x,y,curvature,speed,length");
    assert_eq!(rows.len(), 101, "Δt = 0.01");
    for row in &rows {
        let t = row[1].expect("t");
        let root = (1.0 + t * t).sqrt();
        let (kappa, speed, s) = (
            row[4].expect("κ"),
            row[5].expect("speed"),
            row[6].expect("s"),
        );
        let want_kappa = 1.0 / (200.0 * root.powi(3));
        assert!(
            (kappa - want_kappa).abs() < 1e-12 * want_kappa.max(1e-3),
            "κ at {t}: {kappa} vs {want_kappa}"
        );
        assert!((speed - 200.0 * root).abs() < 1e-9, "speed at {t}: {speed}");
        let want_s = 100.0 * (t * root + t.asinh());
        assert!(
            (s - want_s).abs() < 1e-9 * want_s.max(1.0),
            "s at {t}: {s} vs {want_s}"
        );
    }
    let _ = std::fs::remove_file(path);
}

#[test]
fn with_ends_at_the_curves_length_and_leaves_a_stop_without_curvature() {
    // Figure 8's five Hermite arcs: the last s is the curve's length, as the core measures it.
    let (_, rows) = measured(&["sample", "figure8-hermite-n.csv", "--with", "length"]);
    let bytes = std::fs::read(fixtures().join("figure8-hermite-n.csv")).expect("fixture");
    let curve = curvelab_core::read_csv(&bytes)
        .and_then(|p| p.to_curve(None))
        .expect("a curve");
    let last = rows.last().and_then(|r| r[4]).expect("s");
    assert!(
        (last - curve.length()).abs() < 1e-9 * curve.length(),
        "{last} vs {}",
        curve.length()
    );
    assert!(
        rows.windows(2).all(|w| w[0][4] <= w[1][4]),
        "s never goes down"
    );

    // A Bézier whose first two points coincide stops at t = 0: no curvature there.
    let path = temporary_project(
        "stop",
        "bezier-2",
        &[(0.0, 0.0), (0.0, 0.0), (200.0, 100.0)],
    );
    let file = path.to_str().expect("a UTF-8 path");
    let (_, rows) = measured(&["sample", file, "--step", "0.5", "--with", "speed,curvature"]);
    assert_eq!((rows[0][4], rows[0][5]), (Some(0.0), None), "{rows:?}");
    assert!(rows[1][5].is_some(), "{rows:?}");
    let _ = std::fs::remove_file(path);
}

#[test]
fn with_refuses_an_unknown_column_naming_it_and_the_allowed_ones() {
    let out = curvelab(&["sample", "figure8-hermite-n.csv", "--with", "speed,torsion"]);
    assert_eq!(out.status.code(), Some(2), "{}", text(&out.stderr));
    let err = text(&out.stderr);
    assert!(
        err.contains("\"torsion\" is not a column") && err.contains("speed, length, curvature"),
        "{err}"
    );
}
