//! `curvelab check` on a generated class of 200 submissions: right, nearly right,
//! wrong and broken files, each verdict and each broken file's line asserted.

use std::collections::HashMap;
use std::path::{Path, PathBuf};
use std::process::{Command, Output};

use curvelab_core::{
    export_csv, generate, write_csv, write_exercise, ArcSampling, CsvPreset, Curve, CurveKind,
    Point, Project, Step, Task,
};

fn scratch(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("curvelab-check-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).expect("scratch dir");
    dir
}

fn run(dir: &Path, args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_curvelab"))
        .args(args)
        .current_dir(dir)
        .output()
        .expect("the curvelab binary runs")
}

/// The key: a cubic Bézier whose curve lies within y = 100 … 420 (its control points do).
const KEY: [(f64, f64); 4] = [
    (100.0, 100.0),
    (300.0, 420.0),
    (650.0, 380.0),
    (900.0, 150.0),
];

fn bezier(points: &[(f64, f64)]) -> Curve {
    let placed: Vec<Point> = points.iter().map(|&(x, y)| Point::new(x, y)).collect();
    Curve::new(CurveKind::Bezier3, &placed).expect("a cubic Bézier")
}

fn shifted(dx: f64, dy: f64) -> Vec<(f64, f64)> {
    KEY.iter().map(|&(x, y)| (x + dx, y + dy)).collect()
}

/// What the report must say about one file.
#[derive(Debug, Clone, PartialEq)]
enum Expect {
    Pass,
    Fail,
    /// The whole report line.
    Broken(String),
}

/// Writes the 200 submissions and returns each file name with its expected verdict.
fn class(dir: &Path) -> Vec<(String, Expect)> {
    let mut files = Vec::new();
    let mut put = |name: String, bytes: Vec<u8>, expect: Expect| {
        std::fs::write(dir.join(&name), bytes).expect("write a submission");
        files.push((name, expect));
    };
    let canonical = |points: &[(f64, f64)]| {
        export_csv(&bezier(points), &[], CsvPreset::Canonical).expect("export")
    };
    for i in 0..60 {
        // Right: the key itself, written in different ways.
        let bytes = match i % 4 {
            0 => canonical(&KEY),
            1 => {
                let mut reversed = KEY.to_vec();
                reversed.reverse();
                canonical(&reversed)
            }
            2 => export_csv(&bezier(&KEY), &[], CsvPreset::Spreadsheet).expect("export"),
            _ => {
                let step = Step::new(0.05 + 0.01 * f64::from(i % 5)).expect("a step");
                export_csv(
                    &bezier(&KEY),
                    &[ArcSampling::Step(step)],
                    CsvPreset::Canonical,
                )
                .expect("export")
            }
        };
        put(
            format!("right-{i:03}.csv"),
            bytes.into_bytes(),
            Expect::Pass,
        );
    }
    for i in 0..50 {
        // Nearly right: the whole curve moved by at most 6 units, so no part of
        // it is farther than 6 from the key (tolerance 10).
        let a = f64::from(i) * 0.7;
        let (dx, dy) = (6.0 * a.cos(), 6.0 * a.sin());
        put(
            format!("near-{i:03}.csv"),
            canonical(&shifted(dx, dy)).into_bytes(),
            Expect::Pass,
        );
    }
    for i in 0..50 {
        // Wrong: moved up past the key's top (y 420) by 30 or more: every point
        // of it is at least 30 from every point of the key. Half of them are
        // Coons curves of the same points, which lie even higher.
        let dy = 350.0 + f64::from(i);
        let points = shifted(f64::from(i % 7), dy);
        let text = if i % 2 == 0 {
            canonical(&points)
        } else {
            let placed: Vec<Point> = points.iter().map(|&(x, y)| Point::new(x, y)).collect();
            let coons = Curve::new(CurveKind::Coons4, &placed).expect("a Coons curve");
            write_csv(&Project::from_curve(&coons), &[], CsvPreset::Canonical)
        };
        put(format!("wrong-{i:03}.csv"), text.into_bytes(), Expect::Fail);
    }
    let broken: [(&str, &[u8], &str); 8] = [
        ("empty", b"", ":1: the file is empty; expected a CurveLab project (kind,index,x,y,arc,t) or a list of x,y points"),
        ("nan", b"# curve: bezier-3\nkind,index,x,y,arc,t\nP,0,NaN,1,,\n", ":3: column 3: \"NaN\" is not a number: coordinates must be finite numbers"),
        ("too-few", b"# curve: bezier-3\nP,0,1,2\nP,1,3,4\n", ": a \"Bézier, third degree\" curve needs at least 4 points, but 2 were given"),
        ("unknown-curve", b"# curve: spline\nP,0,1,2\n", ":1: column 1: \"spline\" is not a curve type; expected one of hermite-1, hermite-2, hermite-3, hermite-n, bezier-1, bezier-2, bezier-3, bezier-n, coons-4, coons-n, catmull-rom-n, natural-n, kochanek-bartels-n"),
        ("windows-1250", b"# student: \x8aimon\nP,0,1,2\n", ":1: "),
        ("one-point-sketch", b"x,y\n5,5\n", ": a sketched curve needs at least 2 points, but 1 was given"),
        ("hermite-no-vector", b"# curve: hermite-1\nP,0,1,2\nV,0,3,4\nP,1,5,6\n", ": P1 has no vector yet: a Hermite curve needs each point followed by the tip of its vector"),
        ("bad-number", b"P,0,12;5,3\n", ":1: "),
    ];
    for i in 0..40 {
        let (what, bytes, message) = broken[i % broken.len()];
        let name = format!("broken-{i:03}-{what}.csv");
        let expect = Expect::Broken(format!("{name}{message}"));
        put(name, bytes.to_vec(), expect);
    }
    files
}

fn report(stdout: &[u8]) -> Vec<String> {
    String::from_utf8_lossy(stdout)
        .lines()
        .map(str::to_owned)
        .collect()
}

#[test]
fn a_class_of_200_is_scored_and_every_broken_file_reported() {
    let dir = scratch("class");
    std::fs::write(
        dir.join("key.csv"),
        export_csv(&bezier(&KEY), &[], CsvPreset::Canonical).unwrap(),
    )
    .unwrap();
    let files = class(&dir);
    assert_eq!(files.len(), 200, "the class");
    let mut args = vec!["check", "key.csv"];
    args.extend(files.iter().map(|(n, _)| n.as_str()));
    args.extend(["--summary", "summary.csv"]);
    let out = run(&dir, &args);
    let err = String::from_utf8_lossy(&out.stderr).into_owned();
    assert_eq!(out.status.code(), Some(1), "some fail: {err}");
    assert_eq!(
        err.trim(),
        "200 files: 110 pass, 50 fail, 40 could not be read (tolerance 10)",
        "the count"
    );
    let lines = report(&out.stdout);
    assert_eq!(lines.len(), 200, "one line per file: {lines:#?}");
    for ((name, expect), line) in files.iter().zip(&lines) {
        match expect {
            Expect::Pass => assert!(line.starts_with(&format!("{name}: pass (max ")), "{line}"),
            Expect::Fail => assert!(line.starts_with(&format!("{name}: fail (max ")), "{line}"),
            Expect::Broken(message) => {
                assert!(line.starts_with(message.as_str()), "{line} / {message}")
            }
        }
    }
    // Right answers are exact, nearly right ones within 6, wrong ones at least 30 away.
    for ((name, _), line) in files.iter().zip(&lines) {
        let max = line
            .split("(max ")
            .nth(1)
            .and_then(|rest| rest.split(',').next())
            .and_then(|m| m.parse::<f64>().ok());
        match (name.split('-').next(), max) {
            (Some("right"), Some(max)) => assert!(max < 0.01, "{line}"),
            (Some("near"), Some(max)) => assert!(max <= 6.0 && max > 0.0, "{line}"),
            (Some("wrong"), Some(max)) => assert!(max >= 30.0, "{line}"),
            (Some("broken"), None) => {}
            _ => panic!("unexpected line {line}"),
        }
    }
    // The summary has the same verdicts.
    let summary = std::fs::read_to_string(dir.join("summary.csv")).expect("the summary");
    let mut rows = summary.lines();
    assert_eq!(
        rows.next(),
        Some(curvelab_core::SUMMARY_HEADER),
        "{summary}"
    );
    let verdicts: HashMap<&str, &str> = rows
        .map(|r| {
            let f: Vec<&str> = r.splitn(5, ',').collect();
            (f[0], f.get(3).copied().unwrap_or(""))
        })
        .collect();
    assert_eq!(verdicts.len(), 200, "{summary}");
    for (name, expect) in &files {
        let want = match expect {
            Expect::Pass => "pass",
            Expect::Fail => "fail",
            Expect::Broken(_) => "error",
        };
        assert_eq!(verdicts.get(name.as_str()), Some(&want), "{name}");
    }
    // Files that could be read say their type and point count, as the app's summary does.
    for row in summary.lines().skip(1) {
        let f: Vec<&str> = row.splitn(5, ',').collect();
        if f[3] != "error" {
            assert!(
                !f[2].is_empty() && f[2].parse::<usize>().is_ok(),
                "points: {row}"
            );
        }
    }
    assert!(summary.contains("broken-001-nan.csv,,,error,,,10,3,\"column 3: \"\"NaN\"\" is not a number: coordinates must be finite numbers\"\n"), "{summary}");
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn all_passing_exits_0_and_an_exercise_key_brings_its_tolerance() {
    let dir = scratch("exercise");
    let exercise = generate(Task::BezierPoints, 17);
    std::fs::write(
        dir.join("task3.csv"),
        write_exercise(&exercise, CsvPreset::Canonical),
    )
    .unwrap();
    let right = write_csv(&exercise.key, &[], CsvPreset::Canonical);
    std::fs::write(dir.join("right.csv"), &right).unwrap();
    let out = run(&dir, &["check", "task3.csv", "right.csv"]);
    assert_eq!(
        out.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert_eq!(
        report(&out.stdout),
        ["right.csv: pass (max 0.00, mean 0.00)"],
        "report"
    );
    // A sketch task's key has tolerance 25; --tolerance overrides it.
    let sketch = generate(Task::HermiteSketch, 4);
    std::fs::write(
        dir.join("task2.csv"),
        write_exercise(&sketch, CsvPreset::Canonical),
    )
    .unwrap();
    let curve = sketch.key.to_curve(None).unwrap();
    let mut drawn = String::from("x,y\n");
    for k in 0..=50 {
        let p = curve.point(0, f64::from(k) / 50.0).unwrap();
        drawn.push_str(&format!("{},{}\n", p.x.round(), p.y.round() + 15.0));
    }
    std::fs::write(dir.join("drawn.csv"), drawn).unwrap();
    let out = run(&dir, &["check", "task2.csv", "drawn.csv"]);
    assert_eq!(out.status.code(), Some(0), "{:?}", report(&out.stdout));
    let out = run(
        &dir,
        &["check", "task2.csv", "drawn.csv", "--tolerance", "10"],
    );
    assert_eq!(out.status.code(), Some(1), "{:?}", report(&out.stdout));
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn a_bad_key_or_tolerance_exits_2() {
    let dir = scratch("bad-key");
    std::fs::write(dir.join("key.csv"), "# curve: coons-4\nP,0,1,2\n").unwrap();
    std::fs::write(dir.join("a.csv"), "x,y\n1,2\n3,4\n").unwrap();
    let out = run(&dir, &["check", "key.csv", "a.csv"]);
    assert_eq!(out.status.code(), Some(2), "key error");
    assert_eq!(
        String::from_utf8_lossy(&out.stderr).trim(),
        "key.csv: the key is not a curve: a \"Coons cubic, 4 points\" curve needs at least 4 points, but 1 was given",
        "message"
    );
    assert!(out.stdout.is_empty(), "no report");
    let out = run(&dir, &["check", "missing.csv", "a.csv"]);
    assert_eq!(out.status.code(), Some(2), "missing key");
    assert_eq!(
        String::from_utf8_lossy(&out.stderr).trim(),
        "missing.csv: no such file",
        "message"
    );
    let out = run(&dir, &["check", "key.csv", "a.csv", "--tolerance", "-3"]);
    assert_eq!(out.status.code(), Some(2), "usage");
    let _ = std::fs::remove_dir_all(&dir);
}
