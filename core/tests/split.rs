//! Cutting a Bézier curve at t (de Casteljau): against the `bezier` package's `specialize`
//! (`core/tests/data/split_reference.json`, written by `scripts/split_reference.py`), and each
//! piece traced as the part of the curve it stands for.

use std::path::Path;

use curvelab_core::{read_csv, Curve, CurveKind, Error, Point};
use serde_json::Value;

fn repository(path: &str) -> String {
    let file = Path::new(env!("CARGO_MANIFEST_DIR")).join("..").join(path);
    std::fs::read_to_string(&file).unwrap_or_else(|e| panic!("{}: {e}", file.display()))
}

fn example(name: &str) -> Curve {
    read_csv(repository(&format!("examples/{name}")).as_bytes())
        .and_then(|p| p.to_curve(None))
        .unwrap_or_else(|e| panic!("{name}: {e}"))
}

#[test]
fn the_pieces_agree_with_the_bezier_package() {
    let data: Value = serde_json::from_str(&repository("core/tests/data/split_reference.json"))
        .expect("the reference JSON");
    let cases = data["cases"].as_array().expect("cases");
    assert!(cases.len() >= 9, "{} cases", cases.len());
    for case in cases {
        let name = case["example"].as_str().expect("a name");
        let t = case["t"].as_f64().expect("t");
        let pieces = example(name).split_at(t).expect("a Bézier curve");
        for (got, key) in pieces.iter().zip(["first", "second"]) {
            let want = case[key].as_array().expect("points");
            assert_eq!(got.len(), want.len(), "{name} at {t}: {key}");
            for (g, w) in got.iter().zip(want) {
                let w = Point::new(w[0].as_f64().expect("x"), w[1].as_f64().expect("y"));
                assert!(
                    (*g - w).length() <= 1e-9,
                    "{name} at {t}: {key}: {g:?} vs {w:?}"
                );
            }
        }
    }
}

#[test]
fn each_piece_is_its_part_of_the_curve() {
    for name in ["fig5-bezier-10.csv", "shape-s.csv"] {
        let curve = example(name);
        let t = 0.37;
        let [first, second] = curve.split_at(t).expect("a Bézier curve");
        let (a, b) = (
            Curve::new(curve.kind(), &first).expect("the first piece"),
            Curve::new(curve.kind(), &second).expect("the second piece"),
        );
        for i in 0..=50 {
            let u = f64::from(i) / 50.0;
            let on = |s: f64| curve.point(0, s).expect("a point");
            assert!(
                (a.point(0, u).expect("a point") - on(t * u)).length() < 1e-9,
                "{name}"
            );
            assert!(
                (b.point(0, u).expect("a point") - on(t + (1.0 - t) * u)).length() < 1e-9,
                "{name}"
            );
        }
    }
}

#[test]
fn only_a_bezier_curve_is_cut_and_only_at_a_t_in_range() {
    let hermite = example("fig2-hermite-1.csv");
    assert!(matches!(
        hermite.split_at(0.5),
        Err(Error::NotBezier(CurveKind::Hermite1))
    ));
    let s = example("shape-s.csv");
    assert!(matches!(s.split_at(1.5), Err(Error::BadParameter(_))));
    // At t = 0 the first piece is the start point, repeated, and the second the curve itself.
    let [point, whole] = s.split_at(0.0).expect("in range");
    assert_eq!(whole, s.points());
    assert!(point.iter().all(|p| *p == s.points()[0]), "{point:?}");
}
