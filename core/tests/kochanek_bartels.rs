//! Kochanek–Bartels (TCB) curves: against an independent implementation
//! (`core/tests/data/kochanek_bartels_reference.json`, written by
//! `scripts/kochanek_bartels_reference.py` from the paper's tangent formulas in numpy and
//! SciPy's `CubicHermiteSpline`, with the phantom end points), and their properties: T = B =
//! C = 0 is the uniform Catmull-Rom curve, C ≠ 0 breaks the joins to C⁰, the settings are
//! refused outside [−1, 1], and a file keeps them.

use std::path::Path;

use curvelab_core::{
    read_csv, write_csv, Alpha, Bias, CatmullRom, Continuity, CsvPreset, Curve, CurveKind, Error,
    KbContinuity, KochanekBartels, Point, Project, Quoted, Tension, Vec2,
};
use serde_json::Value;

fn settings(t: f64, b: f64, c: f64) -> KochanekBartels {
    KochanekBartels {
        tension: Tension::new(t).expect("T in range"),
        bias: Bias::new(b).expect("B in range"),
        continuity: KbContinuity::new(c).expect("C in range"),
    }
}

fn curve(points: &[Point], t: f64, b: f64, c: f64) -> Curve {
    Curve::with_settings(CurveKind::KochanekBartelsN, points, settings(t, b, c))
        .expect("a Kochanek–Bartels curve")
}

fn repository(path: &str) -> String {
    let file = Path::new(env!("CARGO_MANIFEST_DIR")).join("..").join(path);
    std::fs::read_to_string(&file).unwrap_or_else(|e| panic!("{}: {e}", file.display()))
}

fn number(v: &Value) -> f64 {
    v.as_f64().expect("a number")
}

fn points(xy: &[(f64, f64)]) -> Vec<Point> {
    xy.iter().map(|&(x, y)| Point::new(x, y)).collect()
}

/// The largest absolute coordinate of `points`: the scale of "relative to the coordinates".
fn scale(points: &[Point]) -> f64 {
    points
        .iter()
        .map(|p| p.x.abs().max(p.y.abs()))
        .fold(1.0, f64::max)
}

#[test]
fn arcs_agree_with_the_numpy_and_scipy_reference() {
    let data: Value = serde_json::from_str(&repository(
        "core/tests/data/kochanek_bartels_reference.json",
    ))
    .expect("the reference JSON");
    let cases = data["cases"].as_array().expect("cases");
    assert!(cases.len() >= 10, "{} cases", cases.len());
    let mut checked = 0;
    for case in cases {
        let name = case["name"].as_str().expect("a name");
        let placed: Vec<Point> = case["points"]
            .as_array()
            .expect("points")
            .iter()
            .map(|p| Point::new(number(&p[0]), number(&p[1])))
            .collect();
        let c = curve(
            &placed,
            number(&case["tension"]),
            number(&case["bias"]),
            number(&case["continuity"]),
        );
        let tolerance = 1e-12 * scale(&placed);
        for s in case["samples"].as_array().expect("samples") {
            let arc = s[0].as_u64().expect("an arc") as usize;
            let u = number(&s[1]);
            let want = Point::new(number(&s[2]), number(&s[3]));
            let dwant = Vec2::new(number(&s[4]), number(&s[5]));
            let e = c.eval(arc, u).expect("a valid arc and u");
            let (dx, dy) = (e.point.x - want.x, e.point.y - want.y);
            assert!(
                dx.abs() <= tolerance && dy.abs() <= tolerance,
                "{name}: arc {arc}, u = {u}: {:?}, reference {want:?}",
                e.point
            );
            let d = e.derivative - dwant;
            assert!(
                d.x.abs() <= tolerance && d.y.abs() <= tolerance,
                "{name}: arc {arc}, u = {u}: derivative {:?}, reference {dwant:?}",
                e.derivative
            );
            // The weights of the placed points make the same point.
            let (mut x, mut y) = (0.0, 0.0);
            for (w, &k) in e.weights.iter().zip(&e.weighted) {
                x += w * placed[k].x;
                y += w * placed[k].y;
            }
            assert!(
                (x - e.point.x).abs() <= tolerance && (y - e.point.y).abs() <= tolerance,
                "{name}: arc {arc}, u = {u}: weights give ({x}, {y}), the arc {:?}",
                e.point
            );
            checked += 1;
        }
    }
    assert!(checked > 400, "{checked} samples");
}

#[test]
fn zero_tension_bias_and_continuity_is_the_uniform_catmull_rom_curve() {
    let placed = points(&[
        (80.0, 200.0),
        (180.0, 150.0),
        (400.0, 520.0),
        (425.0, 505.0),
        (700.0, 160.0),
        (730.0, 175.0),
        (920.0, 560.0),
    ]);
    for tension in [0.0, 0.5, -0.75, 1.0] {
        let kb = curve(&placed, tension, 0.0, 0.0);
        let cr = Curve::with_settings(
            CurveKind::CatmullRomN,
            &placed,
            CatmullRom {
                alpha: Alpha::UNIFORM,
                tension: Tension::new(tension).expect("τ"),
            },
        )
        .expect("a Catmull-Rom curve");
        assert_eq!(kb.arc_count(), cr.arc_count(), "τ {tension}");
        // The core's two formulas round differently, so equal up to a few ulps of the
        // coordinates; the weights are the same functions.
        let tolerance = 1e-13 * scale(&placed);
        for arc in 0..kb.arc_count() {
            for k in 0..=20 {
                let u = f64::from(k) / 20.0;
                let (a, b) = (kb.eval(arc, u).unwrap(), cr.eval(arc, u).unwrap());
                let (dp, dd) = (a.point - b.point, a.derivative - b.derivative);
                assert!(
                    dp.x.abs().max(dp.y.abs()) <= tolerance
                        && dd.x.abs().max(dd.y.abs()) <= tolerance,
                    "τ {tension} arc {arc} u {u}: {:?} {:?} vs {:?} {:?}",
                    a.point,
                    a.derivative,
                    b.point,
                    b.derivative
                );
                assert_eq!(a.weighted, b.weighted, "arc {arc}");
                for (wa, wb) in a.weights.iter().zip(&b.weights) {
                    assert!(
                        (wa - wb).abs() < 1e-14,
                        "τ {tension} arc {arc} u {u}: {a:?} {b:?}"
                    );
                }
            }
        }
        let kb_joins: Vec<_> = kb.joins().iter().map(|j| j.continuity).collect();
        let cr_joins: Vec<_> = cr.joins().iter().map(|j| j.continuity).collect();
        assert_eq!(kb_joins, cr_joins, "τ {tension}");
    }
}

#[test]
fn continuity_breaks_the_joins_and_zero_keeps_them_c1() {
    let placed = points(&[
        (100.0, 420.0),
        (240.0, 180.0),
        (400.0, 420.0),
        (560.0, 180.0),
        (720.0, 420.0),
        (860.0, 220.0),
    ]);
    let verdicts = |c: &Curve| c.joins().iter().map(|j| j.continuity).collect::<Vec<_>>();
    assert_eq!(
        verdicts(&curve(&placed, 0.3, 0.6, 0.0)),
        vec![Continuity::C1; 4],
        "C = 0: one tangent per point, whatever T and B"
    );
    for c in [-0.5, 0.5, 1.0, -1.0] {
        let joins = curve(&placed, 0.0, 0.0, c).joins();
        for j in &joins {
            assert_eq!(
                j.continuity,
                Continuity::C0,
                "C = {c}, join {}: {:?} (angle {}°)",
                j.arc,
                j.d1,
                j.angle
            );
            assert!(j.angle > 1.0, "C = {c}, join {}: {}°", j.arc, j.angle);
        }
    }
    // On a straight line both tangents point along it: only their lengths differ (G¹).
    let line = points(&[(0.0, 0.0), (100.0, 0.0), (300.0, 0.0), (400.0, 0.0)]);
    assert_eq!(
        verdicts(&curve(&line, 0.0, 0.0, 0.5)),
        vec![Continuity::G1; 2],
        "collinear chords"
    );
}

#[test]
fn a_moved_point_reshapes_at_most_four_arcs() {
    let mut placed = points(&[
        (0.0, 0.0),
        (1.0, 2.0),
        (3.0, 1.0),
        (4.0, 4.0),
        (6.0, 2.0),
        (8.0, 3.0),
        (9.0, 0.0),
    ]);
    let before = curve(&placed, 0.2, -0.4, 0.6);
    placed[3] = Point::new(4.5, 5.0);
    let after = curve(&placed, 0.2, -0.4, 0.6);
    let changed: Vec<usize> = (0..before.arc_count())
        .filter(|&a| before.eval(a, 0.5).unwrap().point != after.eval(a, 0.5).unwrap().point)
        .collect();
    assert_eq!(changed, vec![1, 2, 3, 4], "P3 shapes arcs 1 … 4");
    assert_eq!(
        CurveKind::KochanekBartelsN.arcs_shaped_by(3, 7),
        1..5,
        "the kind table says the same"
    );
}

#[test]
fn settings_outside_minus_one_to_one_are_refused_with_their_name() {
    assert_eq!(
        Bias::new(1.25),
        Err(Error::BadBias(Quoted::new("1.25"))),
        "B"
    );
    assert_eq!(
        KbContinuity::new(-3.0),
        Err(Error::BadContinuity(Quoted::new("-3"))),
        "C"
    );
    assert!(Tension::new(1.5).is_err(), "T");
    assert_eq!(
        Error::BadBias(Quoted::new("1.25")).to_string(),
        "\"1.25\" is not a bias B; expected a number from -1 to 1 (0 both chords alike)"
    );
    assert_eq!(
        Error::BadContinuity(Quoted::new("-3")).to_string(),
        "\"-3\" is not a continuity C; expected a number from -1 to 1 (0 smooth joins)"
    );
    let text = "# curve: kochanek-bartels-n\n# continuity: 1.5\nP,0,0,0\nP,1,1,1\n";
    let err = read_csv(text.as_bytes()).expect_err("out of range");
    assert!(err.to_string().contains("is not a continuity C"), "{err}");
}

#[test]
fn a_file_keeps_the_settings_and_reads_back_the_same() {
    let placed = points(&[(10.0, 20.0), (200.0, 80.0), (330.0, 10.0)]);
    let c = curve(&placed, 0.25, -0.5, 0.75);
    let project = Project::from_curve(&c);
    let text = write_csv(&project, &[], CsvPreset::Canonical);
    assert!(
        text.contains("# tension: 0.25\n# bias: -0.5\n# continuity: 0.75\n"),
        "{text}"
    );
    let read = read_csv(text.as_bytes()).expect("the file reads back");
    assert_eq!(read, project, "{text}");
    assert_eq!(
        write_csv(&read, &[], CsvPreset::Canonical),
        text,
        "export → import → export"
    );
    let again = read.to_curve(None).expect("a curve");
    assert_eq!(again.kochanek_bartels(), Some(settings(0.25, -0.5, 0.75)));
    assert_eq!(again.catmull_rom(), None, "not a Catmull-Rom curve");
}

#[test]
fn the_example_reads_with_its_settings() {
    let project =
        read_csv(repository("examples/kochanek-bartels.csv").as_bytes()).expect("the example");
    assert_eq!(project.curve, Some(CurveKind::KochanekBartelsN));
    let c = project.to_curve(None).expect("a curve");
    assert_eq!(c.kochanek_bartels(), Some(settings(0.25, 0.5, -0.5)));
    assert_eq!(c.arc_count(), 5, "six points, five arcs");
    assert!(
        c.joins().iter().all(|j| j.continuity == Continuity::C0),
        "C < 0: a corner at every inner point: {:?}",
        c.joins().iter().map(|j| j.continuity).collect::<Vec<_>>()
    );
}
