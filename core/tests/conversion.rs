//! Exact conversions between curve types: the converted curve traces the same points at the
//! same t on every arc (to 1e-9 of the curve's size), on the examples and on random points;
//! round trips give the points back; what is not exact is refused and says why.

use std::path::Path;

use curvelab_core::{read_csv, Alpha, CatmullRom, Curve, CurveKind, Error, Point, Tension};

fn repository(path: &str) -> String {
    let file = Path::new(env!("CARGO_MANIFEST_DIR")).join("..").join(path);
    std::fs::read_to_string(&file).unwrap_or_else(|e| panic!("{}: {e}", file.display()))
}

fn pts(coords: &[(f64, f64)]) -> Vec<Point> {
    coords.iter().map(|&(x, y)| Point::new(x, y)).collect()
}

/// The larger side of the box around the curve's placed entries.
fn size(c: &Curve) -> f64 {
    let p = c.placed();
    let span = |f: fn(&Point) -> f64| {
        let lo = p.iter().map(f).fold(f64::INFINITY, f64::min);
        let hi = p.iter().map(f).fold(f64::NEG_INFINITY, f64::max);
        hi - lo
    };
    span(|p| p.x).max(span(|p| p.y)).max(1.0)
}

/// Converts `curve` to `to` and checks that the new curve is the same curve: every arc at 201
/// values of t, to 1e-9 of the size.
fn converts_exactly(curve: &Curve, to: CurveKind, what: &str) -> Curve {
    let placed = curve
        .converted(to)
        .unwrap_or_else(|e| panic!("{what}: {:?} → {to:?}: {e}", curve.kind()));
    let new = Curve::new(to, &placed).unwrap_or_else(|e| panic!("{what}: the new curve: {e}"));
    assert_eq!(
        new.arc_count(),
        curve.arc_count(),
        "{what}: {:?} → {to:?}",
        curve.kind()
    );
    let tolerance = 1e-9 * size(curve);
    for arc in 0..curve.arc_count() {
        for k in 0..=200 {
            let t = f64::from(k) / 200.0;
            let (a, b) = (
                curve.eval(arc, t).expect("the old curve").point,
                new.eval(arc, t).expect("the new curve").point,
            );
            assert!(
                (a - b).length() <= tolerance,
                "{what}: {:?} → {to:?}, arc {arc}, t = {t}: {a:?} vs {b:?}",
                curve.kind()
            );
        }
    }
    new
}

fn same_points(a: &[Point], b: &[Point], scale: f64, what: &str) {
    assert_eq!(a.len(), b.len(), "{what}");
    for (i, (p, q)) in a.iter().zip(b).enumerate() {
        assert!(
            (*p - *q).length() <= 1e-9 * scale,
            "{what}: entry {i}: {p:?} vs {q:?}"
        );
    }
}

/// A small deterministic generator (xorshift), so that a failure can be run again.
struct Random(u64);

impl Random {
    fn next(&mut self) -> f64 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        (self.0 >> 11) as f64 / (1u64 << 53) as f64
    }
    fn points(&mut self, n: usize) -> Vec<Point> {
        (0..n)
            .map(|_| Point::new(40.0 + 920.0 * self.next(), 40.0 + 620.0 * self.next()))
            .collect()
    }
}

#[test]
fn the_examples_convert_to_the_same_curve() {
    let mut converted = 0;
    let mut refused = Vec::new();
    for entry in std::fs::read_dir(Path::new(env!("CARGO_MANIFEST_DIR")).join("../examples"))
        .expect("the examples")
    {
        let path = entry.expect("an example").path();
        let name = path.file_name().unwrap().to_string_lossy().into_owned();
        let curve = read_csv(repository(&format!("examples/{name}")).as_bytes())
            .and_then(|p| p.to_curve(None))
            .unwrap_or_else(|e| panic!("{name}: {e}"));
        for to in curve.conversions() {
            match curve.converted(to) {
                Err(Error::NotUniform { alpha, point }) => {
                    assert!(alpha > 0.0, "{name}: refused at α = {alpha}, P{point}");
                    refused.push(name.clone());
                }
                _ => {
                    converts_exactly(&curve, to, &name);
                    converted += 1;
                }
            }
        }
    }
    assert!(converted >= 12, "{converted} conversions of the examples");
    refused.sort();
    assert_eq!(
        refused,
        ["catmull-rom-centripetal.csv", "measure-join-g1.csv"],
        "the centripetal and the chordal Catmull-Rom examples are refused"
    );
}

#[test]
fn random_curves_convert_to_the_same_curve() {
    use CurveKind::*;
    let mut random = Random(0x9e37_79b9_7f4a_7c15);
    for round in 0..200 {
        let what = format!("round {round}");
        let cases: Vec<(CurveKind, usize)> = vec![
            (Hermite1, 4),
            (HermiteN, 4),
            (Bezier1, 2),
            (Bezier2, 3),
            (Bezier3, 4),
            (BezierN, 2 + round % 3),
            (Coons4, 4),
            (CoonsN, 4 + round % 9),
            (NaturalN, 2 + round % 12),
        ];
        for (kind, n) in cases {
            let curve = Curve::new(kind, &random.points(n)).expect("a random curve");
            let targets = curve.conversions();
            assert!(
                !targets.is_empty(),
                "{what}: {kind:?} of {n} offers nothing"
            );
            for to in targets {
                converts_exactly(&curve, to, &what);
            }
        }
        // Uniform Catmull-Rom with any tension.
        let settings = CatmullRom {
            alpha: Alpha::UNIFORM,
            tension: Tension::new(2.0 * random.next() - 1.0).expect("a tension"),
        };
        let placed = random.points(2 + round % 15);
        let curve = Curve::with_settings(CatmullRomN, &placed, settings).expect("a Catmull-Rom");
        let hermite = converts_exactly(&curve, HermiteN, &what);
        same_points(&hermite.points(), &placed, 1000.0, &what);
    }
}

#[test]
fn round_trips_give_the_points_back() {
    use CurveKind::*;
    let mut random = Random(0x2545_f491_4f6c_dd1d);
    for round in 0..100 {
        for (kind, via, n) in [
            (Hermite1, Bezier3, 4),
            (Hermite1, Coons4, 4),
            (Bezier3, Hermite1, 4),
            (Bezier3, Coons4, 4),
            (Coons4, Bezier3, 4),
            (Coons4, Hermite1, 4),
        ] {
            let what = format!("round {round}: {kind:?} → {via:?} → {kind:?}");
            let placed = random.points(n);
            let curve = Curve::new(kind, &placed).expect("a random curve");
            let there = Curve::new(via, &curve.converted(via).expect("there")).expect("there");
            let back = there.converted(kind).expect("back");
            // Coons points lie up to about 7 times the curve's size away from it.
            same_points(&back, &placed, 10.0 * size(&curve), &what);
        }
    }
}

#[test]
fn the_formulas_are_the_textbook_ones() {
    // Hermite-1: P0 (0, 0) with V0 = (300, 0), P1 (600, 0) with V1 = (0, -300).
    let hermite = Curve::new(
        CurveKind::Hermite1,
        &pts(&[(0.0, 0.0), (300.0, 0.0), (600.0, 0.0), (600.0, -300.0)]),
    )
    .expect("a Hermite arc");
    let bezier = hermite.converted(CurveKind::Bezier3).expect("a cubic");
    same_points(
        &bezier,
        &pts(&[(0.0, 0.0), (100.0, 0.0), (600.0, 100.0), (600.0, 0.0)]),
        1.0,
        "B1 = P0 + V0/3, B2 = P1 − V1/3",
    );
    // Coons-4: B0 = (P0 + 4P1 + P2)/6, B1 = (2P1 + P2)/3, B2 = (P1 + 2P2)/3, B3 = (P1 + 4P2 + P3)/6.
    let coons = Curve::new(
        CurveKind::Coons4,
        &pts(&[(0.0, 0.0), (60.0, 120.0), (240.0, 120.0), (300.0, 0.0)]),
    )
    .expect("a Coons arc");
    let bezier = coons.converted(CurveKind::Bezier3).expect("a cubic");
    same_points(
        &bezier,
        &pts(&[
            (80.0, 100.0),
            (120.0, 120.0),
            (180.0, 120.0),
            (220.0, 100.0),
        ]),
        1.0,
        "Coons-4 as Bézier-3",
    );
    // Coons-n: P_j = R(j), V_j = (P_(j+2) − P_j)/2.
    let coons = Curve::new(
        CurveKind::CoonsN,
        &pts(&[
            (0.0, 0.0),
            (60.0, 120.0),
            (240.0, 120.0),
            (300.0, 0.0),
            (420.0, 60.0),
        ]),
    )
    .expect("two Coons arcs");
    let hermite = coons.converted(CurveKind::HermiteN).expect("Hermite-n");
    same_points(
        &hermite,
        &pts(&[
            (80.0, 100.0),
            (200.0, 160.0),
            (220.0, 100.0),
            (340.0, 40.0),
            (310.0, 30.0),
            (400.0, 0.0),
        ]),
        1.0,
        "Coons-n as Hermite-n",
    );
}

#[test]
fn what_is_not_exact_is_refused() {
    let four = pts(&[(0.0, 0.0), (100.0, 300.0), (400.0, 300.0), (500.0, 0.0)]);
    // Three Hermite arcs are no one cubic.
    let eight: Vec<Point> = four
        .iter()
        .flat_map(|&p| [p, p + (four[1] - four[0])])
        .collect();
    let hermite = Curve::new(CurveKind::Hermite3, &eight).expect("three arcs");
    assert!(
        hermite.conversions().is_empty(),
        "{:?}",
        hermite.conversions()
    );
    assert_eq!(
        hermite.converted(CurveKind::Bezier3),
        Err(Error::NoExactForm {
            kind: CurveKind::Hermite3,
            to: CurveKind::Bezier3,
            points: 4
        })
    );
    // A quartic is no cubic.
    let mut five = four.clone();
    five.push(Point::new(700.0, 100.0));
    let quartic = Curve::new(CurveKind::BezierN, &five).expect("a quartic");
    assert!(
        quartic.conversions().is_empty(),
        "{:?}",
        quartic.conversions()
    );
    assert!(matches!(
        quartic.converted(CurveKind::Hermite1),
        Err(Error::NoExactForm { points: 5, .. })
    ));
    // Four Coons points are one arc: Hermite-1, not Hermite-n.
    let coons = Curve::new(CurveKind::CoonsN, &four).expect("one Coons arc");
    assert_eq!(
        coons.conversions(),
        vec![CurveKind::Bezier3, CurveKind::Hermite1]
    );
    assert!(coons.converted(CurveKind::HermiteN).is_err(), "Hermite-n");
    // Centripetal Catmull-Rom: the tangents at P1 differ by the ratio of the chords' √lengths.
    let centripetal = CatmullRom {
        alpha: Alpha::CENTRIPETAL,
        tension: Tension::DEFAULT,
    };
    let uneven = pts(&[(0.0, 0.0), (100.0, 0.0), (500.0, 300.0), (600.0, 300.0)]);
    let curve = Curve::with_settings(CurveKind::CatmullRomN, &uneven, centripetal).expect("CR");
    let refused = curve.converted(CurveKind::HermiteN);
    assert_eq!(
        refused,
        Err(Error::NotUniform {
            alpha: 0.5,
            point: 1
        })
    );
    assert_eq!(
        refused.unwrap_err().to_string(),
        "the Hermite form is exact only for uniform Catmull-Rom (α = 0): with α = 0.5 the two \
         arcs meeting at P1 have different tangent vectors there"
    );
    // Chords of one length make equal knot intervals, so the tangents agree for any α.
    let even = pts(&[(0.0, 0.0), (300.0, 0.0), (300.0, 300.0), (600.0, 300.0)]);
    for alpha in [Alpha::CENTRIPETAL, Alpha::CHORDAL] {
        let settings = CatmullRom {
            alpha,
            tension: Tension::new(0.25).expect("τ"),
        };
        let curve = Curve::with_settings(CurveKind::CatmullRomN, &even, settings).expect("CR");
        converts_exactly(&curve, CurveKind::HermiteN, "equal chords");
    }
}
