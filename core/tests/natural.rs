//! Natural cubic splines: against SciPy's `CubicSpline` with natural ends
//! (`core/tests/data/natural_spline_reference.json`, written by
//! `scripts/natural_spline_reference.py`, curvature included), and their properties: through every point, C² at the
//! joins, a point that moves every arc, and the file.

use std::path::Path;

use curvelab_core::{read_csv, write_csv, CsvPreset, Curve, CurveKind, Point, Project, Vec2};
use serde_json::Value;

fn curve(points: &[Point]) -> Curve {
    Curve::new(CurveKind::NaturalN, points).expect("a natural spline")
}

fn repository(path: &str) -> String {
    let file = Path::new(env!("CARGO_MANIFEST_DIR")).join("..").join(path);
    std::fs::read_to_string(&file).unwrap_or_else(|e| panic!("{}: {e}", file.display()))
}

fn number(v: &Value) -> f64 {
    v.as_f64().expect("a number")
}

/// The largest absolute coordinate of `points`: the scale of "relative to the coordinates".
fn scale(points: &[Point]) -> f64 {
    points
        .iter()
        .map(|p| p.x.abs().max(p.y.abs()))
        .fold(1.0, f64::max)
}

#[test]
fn arcs_agree_with_scipy() {
    let data: Value =
        serde_json::from_str(&repository("core/tests/data/natural_spline_reference.json"))
            .expect("the reference JSON");
    let cases = data["cases"].as_array().expect("cases");
    assert!(cases.len() >= 6, "{} cases", cases.len());
    let mut checked = 0;
    for case in cases {
        let name = case["name"].as_str().expect("a name");
        let points: Vec<Point> = case["points"]
            .as_array()
            .expect("points")
            .iter()
            .map(|p| Point::new(number(&p[0]), number(&p[1])))
            .collect();
        let c = curve(&points);
        assert_eq!(c.arc_count(), points.len() - 1, "{name}");
        let tolerance = 1e-11 * scale(&points);
        for s in case["samples"].as_array().expect("samples") {
            let arc = s[0].as_u64().expect("an arc") as usize;
            let u = number(&s[1]);
            let want = Point::new(number(&s[2]), number(&s[3]));
            let dwant = Vec2::new(number(&s[4]), number(&s[5]));
            let e = c.eval(arc, u).expect("a valid arc and u");
            let d = e.point - want;
            assert!(
                d.x.abs() <= tolerance && d.y.abs() <= tolerance,
                "{name}: arc {arc}, u = {u}: {:?}, SciPy {want:?}",
                e.point
            );
            let dd = e.derivative - dwant;
            assert!(
                dd.x.abs() <= tolerance && dd.y.abs() <= tolerance,
                "{name}: arc {arc}, u = {u}: derivative {:?}, SciPy {dwant:?}",
                e.derivative
            );
            // The curvature from SciPy's first and second derivatives: the core's frame.
            let kwant = number(&s[6]);
            let k = c
                .frame(arc, u)
                .expect("a valid arc and u")
                .expect("a moving point")
                .curvature;
            assert!(
                (k - kwant).abs() <= 1e-9 * kwant.abs().max(1e-6),
                "{name}: arc {arc}, u = {u}: curvature {k}, SciPy {kwant}"
            );
            // The weights of every point make the same point.
            let (x, y) = e
                .weighted
                .iter()
                .zip(&e.weights)
                .fold((0.0, 0.0), |(x, y), (&i, w)| {
                    (x + w * points[i].x, y + w * points[i].y)
                });
            let dw = Point::new(x, y) - e.point;
            assert!(
                dw.x.abs() <= tolerance && dw.y.abs() <= tolerance,
                "{name}: arc {arc}, u = {u}: the weights give {x}, {y}"
            );
            checked += 1;
        }
    }
    assert!(checked > 500, "{checked} samples");
}

fn wave() -> Vec<Point> {
    (0..8)
        .map(|i| {
            Point::new(
                100.0 + 110.0 * f64::from(i),
                if i % 2 == 0 { 200.0 } else { 500.0 },
            )
        })
        .collect()
}

#[test]
fn a_moved_point_changes_every_arc() {
    let points = wave();
    let before = curve(&points);
    let mut moved = points.clone();
    moved[1].y += 40.0;
    let after = curve(&moved);
    for arc in 0..before.arc_count() {
        let a = before.point(arc, 0.5).unwrap();
        let b = after.point(arc, 0.5).unwrap();
        assert!((a - b).length() > 1e-6, "arc {arc} did not move");
    }
    assert_eq!(
        CurveKind::NaturalN.arcs_shaped_by(1, points.len()),
        0..points.len() - 1,
        "the core re-samples every arc for a moved point"
    );
}

#[test]
fn the_file_names_the_kind_and_reads_back_the_same_curve() {
    let c = curve(&wave());
    let project = Project::from_curve(&c);
    let text = write_csv(&project, &[], CsvPreset::Canonical);
    assert!(
        text.starts_with("# curvelab 1\n# curve: natural-n\n"),
        "{text}"
    );
    let back = read_csv(text.as_bytes()).expect("reads back");
    assert_eq!(back.to_curve(None), Ok(c));
    let short = read_csv(b"# curve: natural\nx,y\n0,0\n100,0\n200,100\n").unwrap();
    assert_eq!(
        short.to_curve(None).unwrap().kind(),
        CurveKind::NaturalN,
        "the family name"
    );
}
