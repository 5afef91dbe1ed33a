//! Exact conversions between curve types: the same curve, other control points.
//!
//! Every arc of the ten types and their families is a polynomial of degree at most 3 in its own
//! t ∈ [0, 1], and a cubic has one set of control points in each cubic basis (Hermite, Bézier,
//! uniform B-spline). So one cubic arc goes exactly from any of these forms to any other; a
//! curve of several arcs goes to Hermite-n when its tangent is one vector at every join (a
//! Hermite curve stores one vector per point). The conversions here are those, nothing
//! approximate:
//!
//! - **Hermite-1 → Bézier-3** (`H(0) = P_0`, `H′(0) = V_0 = tip_0 − P_0`, the core's eq. (6),
//!   and `B′(0) = 3(B_1 − B_0)`): `B_0 = P_0`, `B_1 = P_0 + V_0/3`, `B_2 = P_1 − V_1/3`,
//!   `B_3 = P_1`. Back: `P_0 = B_0`, `tip_0 = B_0 + 3(B_1 − B_0)`, `P_1 = B_3`,
//!   `tip_1 = B_3 + 3(B_3 − B_2)`.
//! - **Coons-4 → Bézier-3**: `B_0 = (P_0 + 4P_1 + P_2)/6`, `B_1 = (2P_1 + P_2)/3`,
//!   `B_2 = (P_1 + 2P_2)/3`, `B_3 = (P_1 + 4P_2 + P_3)/6`. Back: `P_1 = 2B_1 − B_2`,
//!   `P_2 = 2B_2 − B_1`, `P_0 = 6B_0 − 4P_1 − P_2 = B_0 + 5(B_0 − B_1) − 2(B_1 − B_2)`,
//!   `P_3 = B_3 + 5(B_3 − B_2) − 2(B_2 − B_1)`.
//! - Bézier-1 and -2 are cubics too (degree-elevated), so they go to Hermite-1 and Coons-4;
//!   Hermite-1 and Coons-4 go to each other through the cubic Bézier.
//! - **Coons-n → Hermite-n**: the uniform B-spline is C², so `P_j = R(j)` and
//!   `V_j = (P_(j+2) − P_j)/2` (its derivative where arc j starts, and where arc j − 1 ends).
//! - **Natural spline → Hermite-n**: its arcs already are Hermite arcs with one tangent `D_j`
//!   per point.
//! - **Catmull-Rom → Hermite-n**: the Hermite vectors are the Catmull-Rom tangents (scaled by
//!   `1 − τ`). For α = 0 both arcs meeting at a point have the same tangent there, for any τ.
//!   For α > 0 the two differ by the ratio of the knot intervals `h_(i−1)`, `h_i` (the curve
//!   is only G¹ in its arcs' own t), so the conversion is refused unless they agree (the
//!   chords meeting there have the same length).
//!
//! Hermite-2, -3 and -n of several arcs and Bézier curves of degree above 3 have no exact form
//! in another type and offer none.

use crate::{Curve, CurveKind, Error, Point, Result, MAX_POINTS};

/// An exact conversion a curve type offers: to which type, for curves of how many control
/// points P (the vector tips of Hermite not counted).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, serde::Serialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
#[serde(rename_all = "camelCase")]
pub struct Conversion {
    /// The type the curve becomes.
    pub to: CurveKind,
    /// The fewest control points of a curve this conversion takes.
    pub min_points: usize,
    /// The most.
    pub max_points: usize,
}

const fn to(to: CurveKind, min_points: usize, max_points: usize) -> Conversion {
    Conversion {
        to,
        min_points,
        max_points,
    }
}

/// How far apart (relative to the curve's size) the tangents of two arcs meeting at a point
/// may be and still count as one: far above rounding, far below anything visible.
const SAME_TANGENT: f64 = 1e-12;

/// One cubic Hermite arc (two points) to its Bézier and Coons forms.
const FROM_HERMITE: &[Conversion] = &[to(CurveKind::Bezier3, 2, 2), to(CurveKind::Coons4, 2, 2)];
/// A Bézier curve of degree 1 to 3 (`min..=max` points) to its Hermite and Coons forms.
const fn from_bezier(min: usize, max: usize) -> [Conversion; 2] {
    [
        to(CurveKind::Hermite1, min, max),
        to(CurveKind::Coons4, min, max),
    ]
}
const FROM_BEZIER_1: &[Conversion] = &from_bezier(2, 2);
const FROM_BEZIER_2: &[Conversion] = &from_bezier(3, 3);
const FROM_BEZIER_3: &[Conversion] = &from_bezier(4, 4);
const FROM_BEZIER_N: &[Conversion] = &from_bezier(2, 4);
/// One Coons arc to its Bézier and Hermite forms; several to Hermite-n.
const FROM_COONS_4: &[Conversion] = &[to(CurveKind::Bezier3, 4, 4), to(CurveKind::Hermite1, 4, 4)];
const FROM_COONS_N: &[Conversion] = &[
    to(CurveKind::Bezier3, 4, 4),
    to(CurveKind::Hermite1, 4, 4),
    to(CurveKind::HermiteN, 5, MAX_POINTS),
];
/// The interpolating splines to Hermite-n, one tangent per point.
const TO_HERMITE_N: &[Conversion] = &[to(CurveKind::HermiteN, 2, MAX_POINTS)];

impl CurveKind {
    /// The exact conversions a curve of this type offers (see the module `convert`).
    pub const fn conversions(self) -> &'static [Conversion] {
        match self {
            Self::Hermite1 | Self::HermiteN => FROM_HERMITE,
            Self::Hermite2 | Self::Hermite3 => &[],
            Self::Bezier1 => FROM_BEZIER_1,
            Self::Bezier2 => FROM_BEZIER_2,
            Self::Bezier3 => FROM_BEZIER_3,
            Self::BezierN => FROM_BEZIER_N,
            Self::Coons4 => FROM_COONS_4,
            Self::CoonsN => FROM_COONS_N,
            Self::CatmullRomN | Self::NaturalN => TO_HERMITE_N,
            // Its arcs meet with two tangents wherever C ≠ 0, which one Hermite V cannot hold.
            Self::KochanekBartelsN => &[],
        }
    }
}

impl Curve {
    /// The types this curve converts to exactly, for its number of control points.
    pub fn conversions(&self) -> Vec<CurveKind> {
        let points = self.points().len();
        self.kind()
            .conversions()
            .iter()
            .filter(|c| (c.min_points..=c.max_points).contains(&points))
            .map(|c| c.to)
            .collect()
    }

    /// The same curve as a curve of type `to`: its placed list (for Hermite `P_0, tip_0, P_1,
    /// tip_1, …`), which traces the same points at the same t on every arc (see the module
    /// `convert` for the formulas).
    ///
    /// # Errors
    /// - [`Error::NoExactForm`] when `to` is not among [`Curve::conversions`],
    /// - [`Error::NotUniform`] for a Catmull-Rom curve with α > 0 whose two arcs meeting at a
    ///   point have different tangents there,
    /// - [`Error::CoordinateTooLarge`] when a new control point would lie beyond the limit.
    pub fn converted(&self, to: CurveKind) -> Result<Vec<Point>> {
        if !self.conversions().contains(&to) {
            return Err(Error::NoExactForm {
                kind: self.kind(),
                to,
                points: self.points().len(),
            });
        }
        let placed = match to {
            CurveKind::Bezier3 => self.arc_bezier(0)?.to_vec(),
            CurveKind::Hermite1 => hermite_of_bezier(self.arc_bezier(0)?).to_vec(),
            CurveKind::Coons4 => coons_of_bezier(self.arc_bezier(0)?).to_vec(),
            _ => self.hermite_n()?,
        };
        // The new points are checked as every placed list is (coordinates within the limit).
        Self::new(to, &placed)?;
        Ok(placed)
    }

    /// The Hermite-n form of a Coons, natural spline or Catmull-Rom curve: each point with the
    /// tip of the tangent the arcs have there.
    fn hermite_n(&self) -> Result<Vec<Point>> {
        let mut placed = Vec::new();
        if self.kind() == CurveKind::CoonsN {
            let p = self.points();
            for (j, r) in self.r_points().into_iter().enumerate() {
                placed.extend([r, r + (p[j + 2] - p[j]) * 0.5]);
            }
            return Ok(placed);
        }
        let arcs = self.arc_count();
        let tolerance = SAME_TANGENT * size(self.placed());
        for (j, p) in self.points().into_iter().enumerate() {
            let v = if j == arcs {
                self.derivative_unchecked(arcs - 1, 1.0)
            } else {
                self.derivative_unchecked(j, 0.0)
            };
            if j > 0 && j < arcs {
                let before = self.derivative_unchecked(j - 1, 1.0);
                if (before - v).length() > tolerance {
                    let alpha = self.catmull_rom().map_or(0.0, |s| s.alpha.get());
                    return Err(Error::NotUniform { alpha, point: j });
                }
            }
            placed.extend([p, p + v]);
        }
        Ok(placed)
    }
}

/// The larger side of the box around `points`.
fn size(points: &[Point]) -> f64 {
    let (lo, hi) = points.iter().fold(
        (
            Point::new(f64::INFINITY, f64::INFINITY),
            Point::new(f64::NEG_INFINITY, f64::NEG_INFINITY),
        ),
        |(lo, hi), p| {
            (
                Point::new(lo.x.min(p.x), lo.y.min(p.y)),
                Point::new(hi.x.max(p.x), hi.y.max(p.y)),
            )
        },
    );
    (hi.x - lo.x).max(hi.y - lo.y)
}

/// `[P_0, tip_0, P_1, tip_1]` of the Hermite arc that is the cubic Bézier `b`.
fn hermite_of_bezier(b: [Point; 4]) -> [Point; 4] {
    [
        b[0],
        b[0] + (b[1] - b[0]) * 3.0,
        b[3],
        b[3] + (b[3] - b[2]) * 3.0,
    ]
}

/// The four Coons control points of the arc that is the cubic Bézier `b`.
fn coons_of_bezier(b: [Point; 4]) -> [Point; 4] {
    let (d0, d1, d2) = (b[0] - b[1], b[1] - b[2], b[3] - b[2]);
    [
        b[0] + d0 * 5.0 - d1 * 2.0,
        b[1] + d1,
        b[2] - d1,
        b[3] + d2 * 5.0 + d1 * 2.0,
    ]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_offered_conversion_starts_from_a_count_the_kind_takes() {
        for kind in CurveKind::ALL {
            for c in kind.conversions() {
                assert!(
                    c.min_points >= kind.min_points() && c.max_points <= kind.max_points(),
                    "{kind:?} → {:?}: {}..={}",
                    c.to,
                    c.min_points,
                    c.max_points
                );
                assert_ne!(c.to.family(), kind.family(), "{kind:?} → {:?}", c.to);
            }
        }
    }

    #[test]
    fn coons_of_bezier_inverts_the_coons_bezier_form() {
        let p = [
            Point::new(100.0, 100.0),
            Point::new(200.0, 400.0),
            Point::new(500.0, 450.0),
            Point::new(650.0, 120.0),
        ];
        let b = Curve::new(CurveKind::Coons4, &p)
            .and_then(|c| c.arc_bezier(0))
            .expect("a Coons arc");
        for (got, want) in coons_of_bezier(b).iter().zip(&p) {
            assert!((*got - *want).length() < 1e-12, "{got:?} vs {want:?}");
        }
    }
}
