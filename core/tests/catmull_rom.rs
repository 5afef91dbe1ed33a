//! Catmull-Rom and cardinal curves: against independent implementations
//! (`core/tests/data/catmull_rom_reference.json`, written by
//! `scripts/catmull_rom_reference.py` from SciPy's `CubicHermiteSpline` and an
//! mpmath Barry–Goldman pyramid, both with the phantom end points), and their
//! properties: through every point P0 … Pn, C¹ at the joins, local, no loop when
//! centripetal on the example where uniform loops, no zero-length segment.

use std::path::Path;

use curvelab_core::{
    read_csv, write_csv, Alpha, CatmullRom, Construction, CsvPreset, Curve, CurveKind, Point,
    Project, Tension, Vec2,
};
use serde_json::Value;

fn settings(alpha: f64, tension: f64) -> CatmullRom {
    CatmullRom {
        alpha: Alpha::new(alpha).expect("α in range"),
        tension: Tension::new(tension).expect("τ in range"),
    }
}

fn curve(points: &[Point], alpha: f64, tension: f64) -> Curve {
    Curve::with_settings(CurveKind::CatmullRomN, points, settings(alpha, tension))
        .expect("a Catmull-Rom curve")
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
fn arcs_agree_with_scipy_and_the_barry_goldman_pyramid() {
    let data: Value =
        serde_json::from_str(&repository("core/tests/data/catmull_rom_reference.json"))
            .expect("the reference JSON");
    let cases = data["cases"].as_array().expect("cases");
    assert!(cases.len() >= 10, "{} cases", cases.len());
    let mut checked = 0;
    for case in cases {
        let name = case["name"].as_str().expect("a name");
        let points: Vec<Point> = case["points"]
            .as_array()
            .expect("points")
            .iter()
            .map(|p| Point::new(number(&p[0]), number(&p[1])))
            .collect();
        let c = curve(&points, number(&case["alpha"]), number(&case["tension"]));
        let tolerance = 1e-12 * scale(&points);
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
            assert_eq!(c.point(arc, u), Ok(e.point), "{name}: point = eval");
            checked += 1;
        }
    }
    assert!(checked > 300, "{checked} samples");
}

fn example_points() -> Vec<Point> {
    let project = read_csv(repository("examples/catmull-rom-uniform.csv").as_bytes())
        .expect("the uniform example");
    project.placed()
}

fn zigzag() -> Vec<Point> {
    [
        (0.0, 0.0),
        (1.5, 2.25),
        (2.0, -1.0),
        (7.125, 0.5),
        (7.5, 3.0),
        (3.0, 4.0),
        (-2.0, 1.75),
        (-3.5, 0.25),
        (5.0, -3.0),
    ]
    .iter()
    .map(|&(x, y)| Point::new(x, y))
    .collect()
}

#[test]
fn the_curve_passes_through_every_point_the_ends_too() {
    let two = [Point::new(10.0, 20.0), Point::new(250.0, -70.5)];
    for points in [zigzag(), two[..].to_vec(), zigzag()[..3].to_vec()] {
        for (alpha, tension) in [(0.0, 0.0), (0.5, 0.0), (1.0, 0.3), (0.25, -1.0), (0.5, 1.0)] {
            let c = curve(&points, alpha, tension);
            assert_eq!(c.arc_count(), points.len() - 1, "n + 1 points, n arcs");
            for arc in 0..c.arc_count() {
                assert_eq!(
                    c.point(arc, 0.0),
                    Ok(points[arc]),
                    "α {alpha}: arc {arc} starts at P{arc}"
                );
                assert_eq!(
                    c.point(arc, 1.0),
                    Ok(points[arc + 1]),
                    "α {alpha}: arc {arc} ends at P{}",
                    arc + 1
                );
            }
        }
    }
    // Two points: the phantom points lie on their line, so the one arc is the segment.
    let c = curve(&two, 0.5, 0.0);
    for u in [0.2, 0.5, 0.9] {
        let p = c.point(0, u).unwrap();
        let (a, b) = (p - two[0], two[1] - two[0]);
        assert!(
            (a.x * b.y - a.y * b.x).abs() < 1e-9,
            "u = {u}: {p:?} off the segment"
        );
    }
    assert_eq!(
        CurveKind::CatmullRomN.min_points(),
        2,
        "two points are the least"
    );
    assert!(
        Curve::new(CurveKind::CatmullRomN, &two[..1]).is_err(),
        "one point is no curve"
    );
}

#[test]
fn a_zero_length_segment_is_refused_with_the_two_points() {
    let mut points = zigzag();
    points[5] = points[4];
    for alpha in [0.0, 0.5, 1.0] {
        let e = Curve::with_settings(CurveKind::CatmullRomN, &points, settings(alpha, 0.0))
            .expect_err("a zero-length segment");
        assert_eq!(
            e.to_string(),
            "P4 and P5 are at the same place: a Catmull-Rom segment needs two different points",
            "α {alpha}"
        );
        assert_eq!(e.code().as_str(), "curve.zero-segment", "α {alpha}");
    }
    let text = "# curve: catmull-rom-n\n# alpha: 0\nx,y\n0,0\n100,0\n100,0\n300,100\n";
    let e = read_csv(text.as_bytes())
        .expect("the file itself reads")
        .to_curve(None)
        .expect_err("the curve is refused");
    assert!(
        e.to_string().starts_with("P1 and P2 are at the same place"),
        "{e}"
    );
    let ends = [Point::new(5.0, 5.0), Point::new(5.0, 5.0)];
    assert!(
        Curve::new(CurveKind::CatmullRomN, &ends).is_err(),
        "P0 = P1 would make the phantom point P0 too"
    );
    let back = [
        Point::new(0.0, 0.0),
        Point::new(100.0, 0.0),
        Point::new(50.0, 80.0),
        Point::new(0.0, 0.0),
    ];
    for alpha in [0.0, 0.5, 1.0] {
        let c = curve(&back, alpha, 0.0);
        assert_eq!(c.point(2, 1.0), Ok(back[0]), "α {alpha}: back at the start");
        assert!(c.point(1, 0.5).unwrap().is_finite(), "α {alpha}");
    }
}

/// The knot interval `|b − a|^α`.
fn interval(a: Point, b: Point, alpha: f64) -> f64 {
    (b - a).length().powf(alpha)
}

#[test]
fn neighbouring_arcs_join_with_one_tangent() {
    let points = zigzag();
    for (alpha, tension) in [(0.0, 0.0), (0.0, 0.6), (0.5, 0.0), (1.0, -0.5), (0.75, 0.2)] {
        let c = curve(&points, alpha, tension);
        for arc in 0..c.arc_count() - 1 {
            let end = c.eval(arc, 1.0).unwrap().derivative;
            let start = c.eval(arc + 1, 0.0).unwrap().derivative;
            // d/du of each arc is its knot interval times d/dt, and d/dt is continuous.
            let (d1, d2) = (
                interval(points[arc], points[arc + 1], alpha),
                interval(points[arc + 1], points[arc + 2], alpha),
            );
            let gap = end * (1.0 / d1) - start * (1.0 / d2);
            assert!(
                gap.length() <= 1e-12 * scale(&points) * (1.0 / d1).max(1.0 / d2),
                "α {alpha} τ {tension}: join of arcs {arc} and {}: {end:?} / {d1} vs {start:?} / {d2}",
                arc + 1
            );
        }
    }
}

#[test]
fn a_moved_point_changes_only_the_arcs_it_shapes() {
    let all: Vec<Point> = (0..12)
        .map(|i| Point::new(f64::from(i) * 70.0, if i % 2 == 0 { 100.0 } else { 300.0 }))
        .collect();
    // Every count from the least (two points, both ends phantom) up, so that the
    // phantom ends are checked on short curves and on long ones.
    for n in 2..=all.len() {
        let points = &all[..n];
        for (alpha, tension) in [(0.0, 0.0), (0.5, 0.0), (1.0, 0.0), (0.3, -0.5)] {
            let before = curve(points, alpha, tension);
            for moved in 0..n {
                let mut after_points = points.to_vec();
                after_points[moved] = after_points[moved] + Vec2::new(13.0, -29.0);
                let after = curve(&after_points, alpha, tension);
                let shaped = CurveKind::CatmullRomN.arcs_shaped_by(moved, n);
                assert!(shaped.len() <= 4, "at most four arcs: {shaped:?}");
                for arc in 0..before.arc_count() {
                    let changed = [0.25, 0.5, 0.75]
                        .iter()
                        .any(|&u| before.point(arc, u) != after.point(arc, u));
                    assert_eq!(
                        changed,
                        shaped.contains(&arc),
                        "{n} points, α {alpha}: P{moved} moved, arc {arc} (shaped: {shaped:?})"
                    );
                }
            }
        }
    }
}

/// Whether the polyline of `arc` sampled at 400 steps crosses itself.
fn loops(c: &Curve, arc: usize) -> bool {
    let n = 400;
    let p: Vec<Point> = (0..=n)
        .map(|k| c.point(arc, f64::from(k) / f64::from(n)).unwrap())
        .collect();
    let cross = |a: Vec2, b: Vec2| a.x * b.y - a.y * b.x;
    for i in 0..n as usize {
        for j in i + 2..n as usize {
            let (r, s) = (p[i + 1] - p[i], p[j + 1] - p[j]);
            let den = cross(r, s);
            if den == 0.0 {
                continue;
            }
            let t = cross(p[j] - p[i], s) / den;
            let u = cross(p[j] - p[i], r) / den;
            if t > 0.0 && t < 1.0 && u > 0.0 && u < 1.0 {
                return true;
            }
        }
    }
    false
}

#[test]
fn the_example_loops_when_uniform_and_not_when_centripetal() {
    let points = example_points();
    let uniform = curve(&points, 0.0, 0.0);
    let looping: Vec<usize> = (0..uniform.arc_count())
        .filter(|&a| loops(&uniform, a))
        .collect();
    assert_eq!(
        looping,
        [2, 4],
        "the uniform arcs over the short gaps P2–P3 and P4–P5 loop"
    );
    for alpha in [0.5, 1.0] {
        let c = curve(&points, alpha, 0.0);
        for arc in 0..c.arc_count() {
            assert!(!loops(&c, arc), "α {alpha}: arc {arc} loops");
        }
    }
    // The two example files hold the same points, one uniform and one centripetal.
    let centripetal = read_csv(repository("examples/catmull-rom-centripetal.csv").as_bytes())
        .expect("the centripetal example");
    assert_eq!(centripetal.placed(), points, "the same points");
    let c = centripetal.to_curve(None).expect("a curve");
    assert_eq!(c.catmull_rom(), Some(settings(0.5, 0.0)), "centripetal");
    let u = read_csv(repository("examples/catmull-rom-uniform.csv").as_bytes())
        .expect("the uniform example")
        .to_curve(None)
        .expect("a curve");
    assert_eq!(u.catmull_rom(), Some(settings(0.0, 0.0)), "uniform");
}

#[test]
fn full_tension_draws_the_chords() {
    let points = zigzag();
    let c = curve(&points, 0.5, 1.0);
    for arc in 0..c.arc_count() {
        let (a, b) = (points[arc], points[arc + 1]);
        for u in [0.1, 0.5, 0.8] {
            let p = c.point(arc, u).unwrap();
            let off = (p - a).x * (b - a).y - (p - a).y * (b - a).x;
            assert!(
                off.abs() < 1e-12 * scale(&points) * (b - a).length().max(1.0),
                "arc {arc}, u = {u}: {p:?}"
            );
        }
    }
}

#[test]
fn weights_basis_and_construction_describe_the_same_arc() {
    let points = zigzag();
    for alpha in [0.0, 0.5, 1.0] {
        let c = curve(&points, alpha, 0.2);
        for arc in 0..c.arc_count() {
            let e = c.eval(arc, 0.3).unwrap();
            let last = points.len() - 1;
            assert_eq!(
                e.weighted,
                (arc.saturating_sub(1)..=(arc + 2).min(last)).collect::<Vec<_>>(),
                "P_(j−1) … P_(j+2), the placed ones"
            );
            let sum: f64 = e.weights.iter().sum();
            assert!((sum - 1.0).abs() < 1e-14, "weights sum to 1: {sum}");
            let x: f64 = e
                .weights
                .iter()
                .zip(&e.weighted)
                .map(|(w, &i)| w * points[i].x)
                .sum();
            let y: f64 = e
                .weights
                .iter()
                .zip(&e.weighted)
                .map(|(w, &i)| w * points[i].y)
                .sum();
            assert!(
                (x - e.point.x).abs() < 1e-12 * scale(&points),
                "x: {x} vs {:?}",
                e.point
            );
            assert!(
                (y - e.point.y).abs() < 1e-12 * scale(&points),
                "y: {y} vs {:?}",
                e.point
            );
            let Ok(Construction::Hermite { p0, p1, v0, v1 }) = c.construction(arc, 0.3) else {
                panic!("a Hermite construction");
            };
            assert_eq!(
                (p0, p1),
                (points[arc], points[arc + 1]),
                "arc {arc}: its ends"
            );
            assert_eq!(
                v0,
                c.eval(arc, 0.0).unwrap().derivative,
                "the start tangent"
            );
            assert_eq!(v1, c.eval(arc, 1.0).unwrap().derivative, "the end tangent");
            // The basis weighs the formula's Hermite form: F1·P_j + F2·P_(j+1) + F3·T_j + F4·T_(j+1)
            // is the point too (the live formula's terms add up to what it shows).
            let [f1, f2, f3, f4] = e.basis[..] else {
                panic!("four Hermite functions: {:?}", e.basis);
            };
            let hx = f1 * p0.x + f2 * p1.x + f3 * v0.x + f4 * v1.x;
            let hy = f1 * p0.y + f2 * p1.y + f3 * v0.y + f4 * v1.y;
            assert!(
                (hx - e.point.x).abs() < 1e-12 * scale(&points)
                    && (hy - e.point.y).abs() < 1e-12 * scale(&points),
                "arc {arc}: the Hermite form gives ({hx}, {hy}), the point is {:?}",
                e.point
            );
        }
    }
    let uniform = curve(&points, 0.0, 0.0);
    let basis = curvelab_core::basis(curvelab_core::CurveFamily::CatmullRom, 3, 0.3).unwrap();
    let own = uniform.eval(2, 0.3).unwrap().weights;
    for (a, b) in own.iter().zip(&basis) {
        assert!(
            (a - b).abs() < 1e-15,
            "uniform: the family's basis: {own:?} vs {basis:?}"
        );
    }
}

#[test]
fn settings_survive_the_file() {
    let c = curve(&zigzag(), 0.25, -0.125);
    let project = Project::from_curve(&c);
    for preset in [CsvPreset::Canonical, CsvPreset::Spreadsheet] {
        let text = write_csv(&project, &[], preset);
        let back = read_csv(text.as_bytes()).expect("reads back");
        assert_eq!(back, project, "{preset:?}");
        assert_eq!(
            write_csv(&back, &[], preset),
            text,
            "{preset:?}: byte for byte"
        );
        assert_eq!(
            back.to_curve(None),
            Ok(c.clone()),
            "{preset:?}: the same curve"
        );
    }
    let text = write_csv(&project, &[], CsvPreset::Canonical);
    assert!(
        text.starts_with(
            "# curvelab 1\n# curve: catmull-rom-n\n# alpha: 0.25\n# tension: -0.125\n"
        ),
        "{text}"
    );
}

#[test]
fn a_file_without_settings_is_centripetal_catmull_rom() {
    let text = "# curve: catmull-rom\nx,y\n0,0\n100,0\n200,100\n300,100\n";
    let c = read_csv(text.as_bytes()).unwrap().to_curve(None).unwrap();
    assert_eq!(
        c.kind(),
        CurveKind::CatmullRomN,
        "the family name means catmull-rom-n"
    );
    assert_eq!(c.catmull_rom(), Some(CatmullRom::default()), "α = ½, τ = 0");
    assert_eq!(CatmullRom::default(), settings(0.5, 0.0), "the defaults");
    let hermite = "# curve: hermite-1\n# alpha: far\nP,0,0,0\nV,0,1,0\nP,1,2,0\nV,1,3,0\n";
    let project = read_csv(hermite.as_bytes()).expect("other kinds keep such lines unread");
    assert_eq!(project.meta("alpha"), Some("far"), "kept as metadata");
    assert!(project.to_curve(None).is_ok(), "a Hermite arc");
    assert!(
        project.to_curve(Some(CurveKind::CatmullRomN)).is_err(),
        "read as Catmull-Rom, the bad α counts"
    );
}

#[test]
fn a_check_compares_the_curves_of_their_own_settings() {
    let uniform = read_csv(repository("examples/catmull-rom-uniform.csv").as_bytes()).unwrap();
    let centripetal =
        read_csv(repository("examples/catmull-rom-centripetal.csv").as_bytes()).unwrap();
    let same = curvelab_core::compare(&uniform, &uniform, one_unit()).expect("comparable");
    assert!(
        same.pass && same.max < 1e-9,
        "a curve matches itself: {same:?}"
    );
    let other = curvelab_core::compare(&uniform, &centripetal, one_unit()).expect("comparable");
    assert!(
        !other.pass && other.max > 10.0,
        "the loops of the uniform curve are not on the centripetal one: {other:?}"
    );
}

/// A tolerance of one canvas unit.
fn one_unit() -> curvelab_core::Tolerance {
    curvelab_core::Tolerance::new(1.0).expect("1 is a tolerance")
}
