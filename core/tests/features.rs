//! Extremes, inflections and the tight box of the examples, against exact polynomial roots
//! (`core/tests/data/features_reference.json`, written by `scripts/features_reference.py` with
//! SymPy), and the comb's scale and sides.

use std::path::Path;

use curvelab_core::{read_csv, Axis, Curve, CurveKind, Point};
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
fn extremes_inflections_and_box_agree_with_exact_roots() {
    let data: Value = serde_json::from_str(&repository("core/tests/data/features_reference.json"))
        .expect("the reference JSON");
    let cases = data["cases"].as_array().expect("cases");
    assert!(cases.len() >= 6, "{} cases", cases.len());
    for case in cases {
        let name = case["example"].as_str().expect("a name");
        let f = example(name).features();
        let want = case["extremes"].as_array().expect("extremes");
        assert_eq!(f.extremes.len(), want.len(), "{name}: {:?}", f.extremes);
        for (got, want) in f.extremes.iter().zip(want) {
            let axis = if want["axis"] == "x" {
                Axis::X
            } else {
                Axis::Y
            };
            assert_eq!(
                got.at.arc as u64,
                want["arc"].as_u64().expect("arc"),
                "{name}"
            );
            assert_eq!(got.axis, axis, "{name}: {got:?}");
            let t = want["t"].as_f64().expect("t");
            assert!((got.at.t - t).abs() <= 1e-12, "{name}: {} vs {t}", got.at.t);
        }
        let want = case["inflections"].as_array().expect("inflections");
        assert_eq!(
            f.inflections.len(),
            want.len(),
            "{name}: {:?}",
            f.inflections
        );
        for (got, want) in f.inflections.iter().zip(want) {
            let t = want["t"].as_f64().expect("t");
            assert_eq!(got.arc as u64, want["arc"].as_u64().expect("arc"), "{name}");
            assert!((got.t - t).abs() <= 1e-12, "{name}: {} vs {t}", got.t);
        }
        let b = &case["bounds"];
        for (corner, want) in f.bounds.iter().zip(b.as_array().expect("bounds")) {
            let (x, y) = (want[0].as_f64().expect("x"), want[1].as_f64().expect("y"));
            assert!(
                (corner.x - x).abs() <= 1e-9 && (corner.y - y).abs() <= 1e-9,
                "{name}: {corner:?} vs ({x}, {y})"
            );
        }
        assert!(f.cusps.is_empty(), "{name}: {:?}", f.cusps);
    }
}

#[test]
fn the_tight_box_lies_inside_the_box_of_the_samples_grown_by_rounding_and_holds_every_sample() {
    for name in [
        "shape-heart.csv",
        "shape-loop.csv",
        "fig3-hermite-10.csv",
        "natural-wave.csv",
    ] {
        let curve = example(name);
        let f = curve.features();
        let [lo, hi] = f.bounds;
        for arc in 0..curve.arc_count() {
            for i in 0..=1000 {
                let p = curve.point(arc, f64::from(i) / 1000.0).expect("a point");
                assert!(
                    p.x >= lo.x - 1e-9
                        && p.x <= hi.x + 1e-9
                        && p.y >= lo.y - 1e-9
                        && p.y <= hi.y + 1e-9,
                    "{name}: {p:?} outside {:?}",
                    f.bounds
                );
            }
        }
        // Every side of the box touches the curve: an extreme or an arc's end lies on it.
        let on = |p: Point| {
            [
                (p.x - lo.x).abs(),
                (p.x - hi.x).abs(),
                (p.y - lo.y).abs(),
                (p.y - hi.y).abs(),
            ]
            .map(|d| d <= 1e-9)
        };
        let mut touched = [false; 4];
        let ends = (0..curve.arc_count()).flat_map(|a| {
            [
                curve.point(a, 0.0).expect("start"),
                curve.point(a, 1.0).expect("end"),
            ]
        });
        for p in f.extremes.iter().map(|e| e.at.point).chain(ends) {
            for (t, o) in touched.iter_mut().zip(on(p)) {
                *t |= o;
            }
        }
        assert_eq!(touched, [true; 4], "{name}");
    }
}

#[test]
fn a_coons_curve_through_a_triple_point_has_a_cusp_at_the_join() {
    // P1 = P2 = P3: the arc from the triple point starts with zero speed and the curve turns a
    // corner there (C² in t, yet a cusp).
    let placed: Vec<Point> = [
        (0.0, 0.0),
        (100.0, 0.0),
        (100.0, 0.0),
        (100.0, 0.0),
        (100.0, 100.0),
    ]
    .iter()
    .map(|&(x, y)| Point::new(x, y))
    .collect();
    let curve = Curve::new(CurveKind::CoonsN, &placed).expect("a curve");
    let f = curve.features();
    assert_eq!(f.cusps.len(), 1, "{f:?}");
    assert_eq!((f.cusps[0].arc, f.cusps[0].t), (1, 0.0), "{f:?}");
    assert_eq!(f.cusps[0].point, Point::new(100.0, 0.0));
}

#[test]
fn the_comb_is_scaled_to_the_curve_and_breaks_where_the_curve_stops() {
    let curve = example("shape-s.csv");
    let comb = curve.comb(33);
    assert!(comb.scale > 0.0);
    let size = 1000.0;
    for tooth in comb.arcs.iter().flatten().flatten() {
        assert!((tooth.tip - tooth.base).length() < size, "{tooth:?}");
        // The tooth is on the normal: at right angles to the tangent.
        let arc = 0;
        let d = curve.derivative(arc, tooth.t).expect("a derivative");
        let along = (tooth.tip - tooth.base).x * d.x + (tooth.tip - tooth.base).y * d.y;
        assert!(along.abs() <= 1e-6 * d.length() * size, "{tooth:?}");
    }
    let placed: Vec<Point> = [(0.0, 0.0), (0.0, 0.0), (50.0, 90.0), (90.0, 0.0)]
        .iter()
        .map(|&(x, y)| Point::new(x, y))
        .collect();
    let stops = Curve::new(CurveKind::Bezier3, &placed)
        .expect("a curve")
        .comb(9);
    assert!(
        stops.arcs[0][0].is_none(),
        "no normal where the curve stops"
    );
    assert!(stops.arcs[0][1..].iter().all(Option::is_some));
}
