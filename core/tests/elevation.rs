//! Degree elevation of Bézier curves: against the `bezier` package's `Curve.elevate`
//! (`core/tests/data/elevation_reference.json`, written by `scripts/elevation_reference.py`),
//! and the same curve after it, however often it is repeated.

use std::path::Path;

use curvelab_core::{read_csv, Curve, CurveKind, Error, Point};
use serde_json::Value;

fn repository(path: &str) -> String {
    let file = Path::new(env!("CARGO_MANIFEST_DIR")).join("..").join(path);
    std::fs::read_to_string(&file).unwrap_or_else(|e| panic!("{}: {e}", file.display()))
}

fn points(v: &Value) -> Vec<Point> {
    v.as_array()
        .expect("points")
        .iter()
        .map(|p| Point::new(p[0].as_f64().expect("x"), p[1].as_f64().expect("y")))
        .collect()
}

#[test]
fn elevation_agrees_with_the_bezier_package() {
    let data: Value = serde_json::from_str(&repository("core/tests/data/elevation_reference.json"))
        .expect("the reference JSON");
    let cases = data["cases"].as_array().expect("cases");
    assert!(cases.len() >= 3, "{} cases", cases.len());
    for case in cases {
        let name = case["example"].as_str().expect("a name");
        let curve = read_csv(repository(&format!("examples/{name}")).as_bytes())
            .and_then(|p| p.to_curve(None))
            .unwrap_or_else(|e| panic!("{name}: {e}"));
        let (kind, once) = curve.elevated().expect("a Bézier curve");
        let raised = Curve::new(kind, &once).expect("the raised curve");
        let (_, twice) = raised.elevated().expect("a Bézier curve");
        for (got, want) in [(&once, &case["once"]), (&twice, &case["twice"])] {
            let want = points(want);
            assert_eq!(got.len(), want.len(), "{name}");
            for (g, w) in got.iter().zip(&want) {
                assert!(
                    (*g - *w).length() <= 1e-12 * 1000.0,
                    "{name}: {g:?} vs {w:?}"
                );
            }
        }
    }
}

#[test]
fn the_raised_curve_is_the_same_curve_and_its_polygon_closes_in() {
    let pts: Vec<Point> = [
        (100.0, 100.0),
        (150.0, 600.0),
        (700.0, 650.0),
        (900.0, 120.0),
    ]
    .iter()
    .map(|&(x, y)| Point::new(x, y))
    .collect();
    let mut curve = Curve::new(CurveKind::Bezier3, &pts).expect("a cubic");
    let original = curve.clone();
    let mut gap = f64::INFINITY;
    for step in 0..20 {
        let (kind, raised) = curve.elevated().expect("a Bézier curve");
        assert_eq!(kind, CurveKind::BezierN, "step {step}");
        curve = Curve::new(kind, &raised).expect("the raised curve");
        for k in 0..=50 {
            let t = f64::from(k) / 50.0;
            let d = curve.point(0, t).unwrap() - original.point(0, t).unwrap();
            assert!(d.length() < 1e-9, "step {step}, t = {t}: {d:?}");
        }
        // The control polygon's farthest vertex from the curve comes closer with each step.
        let far = raised
            .iter()
            .enumerate()
            .map(|(i, p)| {
                let t = i as f64 / (raised.len() - 1) as f64;
                (*p - original.point(0, t).unwrap()).length()
            })
            .fold(0.0, f64::max);
        assert!(far < gap, "step {step}: {far} after {gap}");
        gap = far;
    }
    // The fixed degrees step up one by one.
    let line = Curve::new(CurveKind::Bezier1, &pts[..2]).expect("a line");
    assert_eq!(line.elevated().expect("Bézier").0, CurveKind::Bezier2);
    let hermite = Curve::new(CurveKind::Hermite1, &pts).expect("a Hermite arc");
    assert!(matches!(
        hermite.elevated(),
        Err(Error::NotBezier(CurveKind::Hermite1))
    ));
}
