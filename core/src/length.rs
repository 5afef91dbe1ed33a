//! Arc length: how long a curve is up to a point, `s(t) = ∫ |C′(u)| du`.
//!
//! Each arc's integral is computed by adaptive Gauss–Legendre quadrature (five nodes, exact for
//! polynomials up to degree 9): an interval is halved until the two halves agree with the whole
//! to a relative 1e-12, or 30 halvings deep. The speed `|C′|` of a polynomial arc is smooth except
//! where the arc stops (a cusp, `C′ = 0`), so most intervals need no halving; at a cusp the
//! halving gathers there.

use crate::Curve;

/// Nodes and weights of the five-point Gauss–Legendre rule on [−1, 1].
const NODES: [(f64, f64); 5] = [
    (0.0, 0.568_888_888_888_888_9),
    (-0.538_469_310_105_683_1, 0.478_628_670_499_366_47),
    (0.538_469_310_105_683_1, 0.478_628_670_499_366_47),
    (-0.906_179_845_938_664, 0.236_926_885_056_189_08),
    (0.906_179_845_938_664, 0.236_926_885_056_189_08),
];

/// How deep an interval may be halved.
const MAX_DEPTH: u32 = 30;

/// ∫ f over [a, b] by the five-point rule.
fn gauss(f: &impl Fn(f64) -> f64, a: f64, b: f64) -> f64 {
    let (mid, half) = ((a + b) / 2.0, (b - a) / 2.0);
    NODES
        .iter()
        .map(|&(x, w)| w * f(mid + half * x))
        .sum::<f64>()
        * half
}

/// ∫ f over [a, b], halving until the halves agree with the whole (`whole` is the rule on [a, b]).
fn adaptive(f: &impl Fn(f64) -> f64, a: f64, b: f64, whole: f64, depth: u32) -> f64 {
    let m = (a + b) / 2.0;
    let (left, right) = (gauss(f, a, m), gauss(f, m, b));
    let halves = left + right;
    if depth >= MAX_DEPTH || (halves - whole).abs() <= 1e-12 * halves.abs().max(f64::MIN_POSITIVE) {
        return halves;
    }
    adaptive(f, a, m, left, depth + 1) + adaptive(f, m, b, right, depth + 1)
}

/// The length of a valid `arc` of `curve` from `t = 0` to `t` (in [0, 1]).
pub(crate) fn arc_length(curve: &Curve, arc: usize, t: f64) -> f64 {
    if t <= 0.0 {
        return 0.0;
    }
    let speed = |u: f64| curve.derivative_unchecked(arc, u).length();
    adaptive(&speed, 0.0, t, gauss(&speed, 0.0, t), 0)
}

#[cfg(test)]
mod tests {
    use crate::{Curve, CurveKind, Point};

    fn curve(kind: CurveKind, coords: &[(f64, f64)]) -> Curve {
        let placed: Vec<Point> = coords.iter().map(|&(x, y)| Point::new(x, y)).collect();
        Curve::new(kind, &placed).expect("a curve")
    }

    #[test]
    fn a_line_is_as_long_as_its_points_are_apart() {
        let c = curve(CurveKind::Bezier1, &[(100.0, 100.0), (400.0, 500.0)]);
        assert!((c.length() - 500.0).abs() < 1e-9);
        assert!((c.length_to(0, 0.25).unwrap() - 125.0).abs() < 1e-9);
    }

    #[test]
    fn a_quadratic_bezier_has_its_closed_form_length() {
        // B(t) = (2t, t²)·100 from (0, 0) over (100, 0) to (200, 100): |B′| = 200·√(1 + t²),
        // ∫₀¹ = 100·(√2 + asinh 1).
        let c = curve(
            CurveKind::Bezier2,
            &[(0.0, 0.0), (100.0, 0.0), (200.0, 100.0)],
        );
        let want = 100.0 * (2f64.sqrt() + 1f64.asinh());
        assert!(
            (c.length() - want).abs() < 1e-9 * want,
            "{} vs {want}",
            c.length()
        );
    }

    #[test]
    fn a_cusp_does_not_spoil_the_length() {
        // The middle control points of this cubic Bézier cross over: B′(½) = 3·[¼(300, 300) +
        // ½(−300, 0) + ¼(300, −300)] = 0, a cusp. Compared with a fine sum of chords.
        let c = curve(
            CurveKind::Bezier3,
            &[(0.0, 0.0), (300.0, 300.0), (0.0, 300.0), (300.0, 0.0)],
        );
        let n = 200_000;
        let mut chords = 0.0;
        let mut last = c.point(0, 0.0).unwrap();
        for k in 1..=n {
            let p = c.point(0, f64::from(k) / f64::from(n)).unwrap();
            chords += (p - last).length();
            last = p;
        }
        assert!(
            (c.length() - chords).abs() < 1e-6 * chords,
            "{} vs {chords}",
            c.length()
        );
    }
}
