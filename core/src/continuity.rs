//! How smoothly the arcs of a curve meet: at each join, which of C⁰, G¹, C¹ and C² hold, from
//! the measured jumps of the point and of the first and second derivatives (each arc in its own
//! t ∈ [0, 1], as the formulas and the simulation use them).
//!
//! At the join of arc j and arc j + 1, with `C_j(1)`, `C′_j(1)`, `C″_j(1)` the end of one and
//! `C_(j+1)(0)`, … the start of the next:
//! - C⁰: the points agree: the arcs meet;
//! - G¹: C⁰, and the first derivatives point the same way (their lengths may differ): no kink;
//! - C¹: C⁰, and the first derivatives are equal: the same velocity on both sides;
//! - C²: C¹, and the second derivatives are equal too.
//!
//! These are parametric: where the derivatives vanish on both sides the curve stops at the join,
//! and can turn a corner there while being C² in t (a uniform cubic B-spline through a triple
//! control point): [`Join::stops`] says so.
//!
//! "Agree" is to within 1e-9 of the curve's size (for points) or of the larger derivative, so
//! that rounding is not taken for a jump and a jump a student can see is never taken for none.

use crate::{Curve, Point, Vec2};

/// The best continuity that holds at a join.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, serde::Serialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub enum Continuity {
    /// The arcs do not meet.
    None,
    /// They meet, at an angle (a kink).
    C0,
    /// They meet without a kink, but at different speeds.
    G1,
    /// The same velocity on both sides.
    C1,
    /// The same velocity and the same acceleration.
    C2,
}

/// What was measured at the join of arc `arc` and arc `arc + 1`.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct Join {
    /// The arc that ends here; the next one starts here.
    pub arc: usize,
    /// The point of the join (the end of arc `arc`).
    pub point: Point,
    /// The best continuity that holds.
    pub continuity: Continuity,
    /// How far apart the end of one arc and the start of the next are.
    pub gap: f64,
    /// `C′_j(1)` and `C′_(j+1)(0)`.
    pub d1: [Vec2; 2],
    /// `C″_j(1)` and `C″_(j+1)(0)`.
    pub d2: [Vec2; 2],
    /// The angle between the two first derivatives, in degrees (0 when one of them is zero).
    pub angle: f64,
    /// The curve stops at the join (a first derivative is zero): its direction there is not
    /// given by the derivatives, and it may turn a corner whatever the continuity in t.
    pub stops: bool,
}

/// The joins of `curve`, one per pair of neighbouring arcs (none for a curve of one arc).
pub(crate) fn joins(curve: &Curve, size: f64) -> Vec<Join> {
    let size = if size.is_finite() && size > 0.0 {
        size
    } else {
        1.0
    };
    (0..curve.arc_count().saturating_sub(1))
        .map(|arc| {
            let point = curve.point_unchecked(arc, 1.0);
            let next = curve.point_unchecked(arc + 1, 0.0);
            let d1 = [
                curve.derivative_unchecked(arc, 1.0),
                curve.derivative_unchecked(arc + 1, 0.0),
            ];
            let d2 = [
                curve.second_derivative_unchecked(arc, 1.0),
                curve.second_derivative_unchecked(arc + 1, 0.0),
            ];
            let gap = (next - point).length();
            let (a, b) = (d1[0].length(), d1[1].length());
            let cross = d1[0].x * d1[1].y - d1[0].y * d1[1].x;
            let dot = d1[0].x * d1[1].x + d1[0].y * d1[1].y;
            let angle = if a > 0.0 && b > 0.0 {
                cross.atan2(dot).abs().to_degrees()
            } else {
                0.0
            };
            let close = |u: Vec2, v: Vec2, scale: f64| (u - v).length() <= 1e-9 * scale;
            let continuity = if gap > 1e-9 * size {
                Continuity::None
            } else if !close(d1[0], d1[1], a.max(b).max(size * 1e-6)) {
                // Same direction: the angle is rounding, and neither derivative vanishes.
                if a > 0.0 && b > 0.0 && angle <= 1e-6 {
                    Continuity::G1
                } else {
                    Continuity::C0
                }
            } else if close(
                d2[0],
                d2[1],
                d2[0].length().max(d2[1].length()).max(a).max(size * 1e-6),
            ) {
                Continuity::C2
            } else {
                Continuity::C1
            };
            Join {
                arc,
                point,
                continuity,
                gap,
                d1,
                d2,
                angle,
                stops: a <= 1e-12 * size || b <= 1e-12 * size,
            }
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::Continuity;
    use crate::{Alpha, CatmullRom, Curve, CurveKind, Point, Tension};

    fn curve(kind: CurveKind, coords: &[(f64, f64)]) -> Curve {
        let placed: Vec<Point> = coords.iter().map(|&(x, y)| Point::new(x, y)).collect();
        Curve::new(kind, &placed).expect("a curve")
    }

    fn verdicts(c: &Curve) -> Vec<Continuity> {
        c.joins().iter().map(|j| j.continuity).collect()
    }

    #[test]
    fn a_hermite_join_is_c1_where_its_vector_is_shared() {
        // P0, tip0, P1, tip1, P2, tip2: each point's vector serves both arcs it joins.
        let c = curve(
            CurveKind::HermiteN,
            &[
                (100.0, 100.0),
                (200.0, 300.0),
                (400.0, 300.0),
                (500.0, 200.0),
                (700.0, 100.0),
                (800.0, 300.0),
            ],
        );
        assert_eq!(verdicts(&c), vec![Continuity::C1]);
        let j = c.joins()[0];
        assert_eq!(j.d1[0], j.d1[1]);
        assert!(j.d2[0] != j.d2[1], "not C² in general");
    }

    #[test]
    fn coons_and_natural_splines_are_c2_and_a_catmull_rom_is_c1() {
        let pts = [
            (100.0, 100.0),
            (250.0, 500.0),
            (400.0, 150.0),
            (600.0, 520.0),
            (800.0, 200.0),
            (900.0, 400.0),
        ];
        assert_eq!(
            verdicts(&curve(CurveKind::CoonsN, &pts)),
            vec![Continuity::C2; 2]
        );
        assert_eq!(
            verdicts(&curve(CurveKind::NaturalN, &pts)),
            vec![Continuity::C2; 4]
        );
        // Centripetal Catmull-Rom, each arc in its own t: the tangents keep their direction across
        // a join but not their length (G¹); uniform, they are one vector (C¹).
        assert_eq!(
            verdicts(&curve(CurveKind::CatmullRomN, &pts)),
            vec![Continuity::G1; 4]
        );
        let placed: Vec<Point> = pts.iter().map(|&(x, y)| Point::new(x, y)).collect();
        let uniform = CatmullRom {
            alpha: Alpha::UNIFORM,
            tension: Tension::DEFAULT,
        };
        let c = Curve::with_settings(CurveKind::CatmullRomN, &placed, uniform).expect("a curve");
        assert_eq!(verdicts(&c), vec![Continuity::C1; 4]);
    }

    #[test]
    fn a_triple_point_of_a_coons_curve_is_c2_in_t_but_stops_the_curve() {
        // Three equal control points: the curve passes through them with a corner.
        let c = curve(
            CurveKind::CoonsN,
            &[
                (100.0, 100.0),
                (300.0, 500.0),
                (500.0, 200.0),
                (500.0, 200.0),
                (500.0, 200.0),
                (800.0, 600.0),
                (900.0, 100.0),
            ],
        );
        let joins = c.joins();
        let at = joins
            .iter()
            .find(|j| (j.point - Point::new(500.0, 200.0)).length() < 1e-9)
            .expect("a join at the triple point");
        // C² in t (both derivatives vanish there), and yet a corner: the curve stops to turn it.
        assert_eq!(at.continuity, Continuity::C2, "{at:?}");
        assert!(at.stops);
        assert!(c
            .joins()
            .iter()
            .filter(|j| j.arc != at.arc)
            .all(|j| !j.stops));
    }

    #[test]
    fn one_arc_has_no_joins() {
        let c = curve(
            CurveKind::Bezier3,
            &[(0.0, 0.0), (1.0, 2.0), (3.0, 2.0), (4.0, 0.0)],
        );
        assert!(c.joins().is_empty());
    }
}
