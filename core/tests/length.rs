//! Arc length and curvature against independent references (`core/tests/data/arc_length_reference.json`,
//! written by `scripts/arc_length_reference.py`, which turns every example into Bézier arcs by the
//! textbook conversions, measures them with a 50-digit quadrature and takes the curvature from the
//! `bezier` package).

use std::path::Path;

use curvelab_core::read_csv;
use serde_json::Value;

fn repository(path: &str) -> String {
    let file = Path::new(env!("CARGO_MANIFEST_DIR")).join("..").join(path);
    std::fs::read_to_string(&file).unwrap_or_else(|e| panic!("{}: {e}", file.display()))
}

#[test]
fn every_example_is_as_long_and_as_bent_as_the_references_say() {
    let data: Value =
        serde_json::from_str(&repository("core/tests/data/arc_length_reference.json"))
            .expect("the reference JSON");
    let cases = data["cases"].as_array().expect("cases");
    assert!(cases.len() >= 10, "{} cases", cases.len());
    for case in cases {
        let name = case["example"].as_str().expect("a name");
        let curve = read_csv(repository(&format!("examples/{name}")).as_bytes())
            .and_then(|p| p.to_curve(None))
            .unwrap_or_else(|e| panic!("{name}: {e}"));
        // The reference is exact to 50 digits; the core's quadrature stops at 1e-12 per interval.
        let close = |a: f64, b: f64| (a - b).abs() <= 1e-10 * b.abs().max(1.0);
        let total = case["total"].as_f64().expect("a total");
        assert!(
            close(curve.length(), total),
            "{name}: {} vs {total}",
            curve.length()
        );
        for row in case["to"].as_array().expect("partial lengths") {
            let arc = row[0].as_u64().expect("an arc") as usize;
            let t = row[1].as_f64().expect("t");
            let want = row[2].as_f64().expect("a length");
            let got = curve.length_to(arc, t).expect("a valid arc and t");
            assert!(
                close(got, want),
                "{name}: arc {arc}, t = {t}: {got} vs {want}"
            );
            // The signed curvature, or none where the curve stops.
            let frame = curve.frame(arc, t).expect("a valid arc and t");
            match (row[3].as_f64(), frame) {
                (Some(k), Some(f)) => assert!(
                    (f.curvature - k).abs() <= 1e-12 * k.abs().max(1e-3),
                    "{name}: arc {arc}, t = {t}: curvature {} vs {k}",
                    f.curvature
                ),
                (None, None) => {}
                (k, f) => panic!("{name}: arc {arc}, t = {t}: curvature {f:?} vs {k:?}"),
            }
        }
    }
}
