//! Properties every curve must have, checked on random inputs (proptest).

use curvelab_core::{Curve, CurveKind, Point, Vec2};
use proptest::prelude::*;

fn point(r: f64) -> impl Strategy<Value = Point> {
    (-r..=r, -r..=r).prop_map(|(x, y)| Point::new(x, y))
}

fn points(r: f64, n: std::ops::RangeInclusive<usize>) -> impl Strategy<Value = Vec<Point>> {
    prop::collection::vec(point(r), n)
}

/// Largest absolute coordinate, at least 1.
fn scale(pts: &[Point]) -> f64 {
    pts.iter()
        .fold(1.0f64, |m, p| m.max(p.x.abs()).max(p.y.abs()))
}

fn dist(a: Point, b: Point) -> f64 {
    (a - b).length()
}

/// Whether `p` is inside the convex hull of `hull` (up to `tol`), by the
/// support function in 64 directions (a necessary condition, tight enough).
fn in_hull(p: Point, hull: &[Point], tol: f64) -> bool {
    (0..64).all(|k| {
        let a = k as f64 * std::f64::consts::TAU / 64.0;
        let d = Vec2::new(a.cos(), a.sin());
        let dot = |q: Point| q.x * d.x + q.y * d.y;
        let max = hull
            .iter()
            .map(|&q| dot(q))
            .fold(f64::NEG_INFINITY, f64::max);
        dot(p) <= max + tol
    })
}

fn weighted_sum(curve: &Curve, arc: usize, t: f64) -> (Point, f64) {
    let e = curve.eval(arc, t).expect("valid arc and t");
    let placed = curve.placed();
    let mut x = 0.0;
    let mut y = 0.0;
    for (w, &i) in e.weights.iter().zip(&e.weighted) {
        x += w * placed[i].x;
        y += w * placed[i].y;
    }
    (Point::new(x, y), e.weights.iter().sum())
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(200))]

    #[test]
    fn bezier_hits_both_endpoints(pts in points(1e6, 2..=40)) {
        let c = Curve::new(CurveKind::BezierN, &pts).unwrap();
        prop_assert_eq!(c.point(0, 0.0).unwrap(), pts[0], "B(0)");
        prop_assert_eq!(c.point(0, 1.0).unwrap(), *pts.last().unwrap(), "B(1)");
    }

    #[test]
    fn hermite_hits_points_with_their_tangents(placed in points(1e4, 2..=8).prop_flat_map(|p| {
        let n = p.len();
        (Just(p), points(1e4, n..=n))
    }).prop_map(|(ps, tips)| ps.into_iter().zip(tips).flat_map(|(p, t)| [p, t]).collect::<Vec<_>>())) {
        let c = Curve::new(CurveKind::HermiteN, &placed).unwrap();
        let ps = c.points();
        let vs = c.tangents();
        for j in 0..c.arc_count() {
            let start = c.eval(j, 0.0).unwrap();
            let end = c.eval(j, 1.0).unwrap();
            prop_assert_eq!(start.point, ps[j], "H_{}(0)", j);
            prop_assert_eq!(end.point, ps[j + 1], "H_{}(1)", j);
            prop_assert_eq!(start.derivative, vs[j], "H_{}'(0)", j);
            prop_assert_eq!(end.derivative, vs[j + 1], "H_{}'(1)", j);
        }
    }

    #[test]
    fn coons_arcs_start_at_r_and_join_with_c2(pts in points(1e4, 4..=12)) {
        let c = Curve::new(CurveKind::CoonsN, &pts).unwrap();
        let r = c.r_points();
        prop_assert_eq!(r.len(), c.arc_count() + 1, "R(0..=arcs)");
        let tol = 1e-11 * scale(&pts);
        for j in 0..c.arc_count() {
            prop_assert_eq!(c.point(j, 0.0).unwrap(), r[j], "C_{}(0) = R({})", j, j);
            prop_assert_eq!(c.point(j, 1.0).unwrap(), r[j + 1], "C_{}(1) = R({})", j, j + 1);
        }
        for j in 1..c.arc_count() {
            let [_, _, a2, a3] = c.arc_bezier(j - 1).unwrap();
            let a1 = c.arc_bezier(j - 1).unwrap()[1];
            let [b0, b1, b2, _] = c.arc_bezier(j).unwrap();
            // C¹: the end tangent of arc j−1 is the start tangent of arc j.
            let d_end = c.eval(j - 1, 1.0).unwrap().derivative;
            let d_start = c.eval(j, 0.0).unwrap().derivative;
            prop_assert!((d_end - d_start).length() <= tol, "C¹ at R({}): {:?} vs {:?}", j, d_end, d_start);
            // C²: 6(B1 − 2B2 + B3) of arc j−1 equals 6(B0 − 2B1 + B2) of arc j.
            let dd_end = (a1 - a2) + (a3 - a2);
            let dd_start = (b0 - b1) + (b2 - b1);
            prop_assert!((dd_end - dd_start).length() <= tol, "C² at R({}): {:?} vs {:?}", j, dd_end, dd_start);
        }
    }

    #[test]
    fn weights_sum_to_one_and_make_the_point(
        pts in points(1e3, 4..=30),
        t in 0.0f64..=1.0,
        family in 0usize..3,
    ) {
        let (kind, placed) = match family {
            0 => (CurveKind::BezierN, pts.clone()),
            1 => (CurveKind::CoonsN, pts.clone()),
            _ => (CurveKind::HermiteN, pts[..pts.len() / 2 * 2].to_vec()),
        };
        let c = Curve::new(kind, &placed).unwrap();
        for arc in 0..c.arc_count() {
            let (p, sum) = weighted_sum(&c, arc, t);
            prop_assert!((sum - 1.0).abs() < 1e-13, "{}: weights sum to {}", kind, sum);
            let q = c.point(arc, t).unwrap();
            prop_assert!(dist(p, q) < 1e-11 * scale(&placed), "{}: Σ w·P = {:?}, point {:?}", kind, p, q);
            let e = c.eval(arc, t).unwrap();
            if kind != CurveKind::HermiteN {
                prop_assert!(e.weights.iter().all(|&w| w >= 0.0), "{}: negative weight in {:?}", kind, e.weights);
                prop_assert_eq!(&e.weights, &e.basis, "weights are the basis");
            }
        }
    }

    #[test]
    fn curves_are_affine_invariant(
        pts in points(1e3, 4..=16),
        t in 0.0f64..=1.0,
        (a, b, c, d) in (-2.0f64..2.0, -2.0f64..2.0, -2.0f64..2.0, -2.0f64..2.0),
        shift in point(1e3),
        family in 0usize..3,
    ) {
        let map = |p: Point| Point::new(a * p.x + b * p.y + shift.x, c * p.x + d * p.y + shift.y);
        let kind = [CurveKind::BezierN, CurveKind::CoonsN, CurveKind::HermiteN][family];
        let placed = if family == 2 { pts[..pts.len() / 2 * 2].to_vec() } else { pts.clone() };
        let moved: Vec<Point> = placed.iter().map(|&p| map(p)).collect();
        let c1 = Curve::new(kind, &placed).unwrap();
        let c2 = Curve::new(kind, &moved).unwrap();
        let tol = 1e-11 * scale(&moved).max(scale(&placed));
        for arc in 0..c1.arc_count() {
            let p = map(c1.point(arc, t).unwrap());
            let q = c2.point(arc, t).unwrap();
            prop_assert!(dist(p, q) <= tol, "{} arc {}: mapped {:?}, curve of mapped {:?}", kind, arc, p, q);
        }
    }

    #[test]
    fn bezier_and_coons_stay_in_the_convex_hull(pts in points(1e4, 4..=30), t in 0.0f64..=1.0) {
        let tol = 1e-10 * scale(&pts);
        let b = Curve::new(CurveKind::BezierN, &pts).unwrap();
        let p = b.point(0, t).unwrap();
        prop_assert!(in_hull(p, &pts, tol), "Bézier point {:?} outside the hull", p);
        let c = Curve::new(CurveKind::CoonsN, &pts).unwrap();
        for j in 0..c.arc_count() {
            let p = c.point(j, t).unwrap();
            prop_assert!(in_hull(p, &pts[j..j + 4], tol), "Coons arc {} point {:?} outside its hull", j, p);
        }
    }

    #[test]
    fn reversing_the_points_reverses_a_bezier(pts in points(1e6, 2..=60), t in 0.0f64..=1.0) {
        let rev: Vec<Point> = pts.iter().rev().copied().collect();
        let a = Curve::new(CurveKind::BezierN, &pts).unwrap().point(0, t).unwrap();
        let b = Curve::new(CurveKind::BezierN, &rev).unwrap().point(0, 1.0 - t).unwrap();
        prop_assert!(dist(a, b) <= 1e-13 * scale(&pts), "B(t) = {:?}, reversed at 1 − t = {:?}", a, b);
    }

    #[test]
    fn derivative_agrees_with_finite_differences(
        pts in points(1e3, 4..=20),
        t in 0.01f64..=0.99,
        family in 0usize..3,
    ) {
        let kind = [CurveKind::BezierN, CurveKind::CoonsN, CurveKind::HermiteN][family];
        let placed = if family == 2 { pts[..pts.len() / 2 * 2].to_vec() } else { pts.clone() };
        let c = Curve::new(kind, &placed).unwrap();
        let h = 1e-6;
        for arc in 0..c.arc_count() {
            let d = c.eval(arc, t).unwrap().derivative;
            let fwd = c.point(arc, t + h).unwrap();
            let back = c.point(arc, t - h).unwrap();
            let fd = (fwd - back) * (0.5 / h);
            // Central differences: error h²/6·|B'''| ≤ h²/6·8n³·scale, plus rounding ~ε·scale/h.
            let n = c.degree() as f64;
            let tol = (3e-12 * n * n * n + 1e-9) * scale(&placed);
            prop_assert!((d - fd).length() <= tol, "{} arc {} t = {}: derivative {:?}, finite difference {:?}", kind, arc, t, d, fd);
        }
    }

    #[test]
    fn cubic_forms_reproduce_the_arcs(
        pts in points(1e4, 4..=10),
        t in 0.0f64..=1.0,
        family in 0usize..3,
    ) {
        let (kind, placed) = match family {
            0 => (CurveKind::HermiteN, pts[..pts.len() / 2 * 2].to_vec()),
            1 => (CurveKind::CoonsN, pts.clone()),
            _ => ([CurveKind::Bezier1, CurveKind::Bezier2, CurveKind::Bezier3][pts.len() % 3],
                  pts[..pts.len() % 3 + 2].to_vec()),
        };
        let c = Curve::new(kind, &placed).unwrap();
        for arc in 0..c.arc_count() {
            let cubic = c.arc_bezier(arc).unwrap();
            let as_bezier = Curve::new(CurveKind::Bezier3, &cubic).unwrap();
            let p = c.point(arc, t).unwrap();
            let q = as_bezier.point(0, t).unwrap();
            prop_assert!(dist(p, q) <= 1e-12 * scale(&placed), "{} arc {}: {:?} vs cubic form {:?}", kind, arc, p, q);
        }
    }
}
