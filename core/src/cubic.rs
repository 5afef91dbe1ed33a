//! A cubic arc in power form about each of its ends, for fast and accurate Horner evaluation.

use crate::{Point, Vec2};

/// Power-basis coefficients of one cubic arc, once about `t = 0` and once
/// about `t = 1`:
///
/// `C(t) = a + t·(b + t·(c + t·d))` for t ≤ 1/2, and
/// `C(t) = a' + w·(b' + w·(c' + w·d'))` with `w = 1 − t` for t > 1/2.
///
/// Expanding about the nearer end keeps `|t|, |w| ≤ 1/2`, so the rounding
/// errors of the higher coefficients are damped by 1/4 and 1/8, and each end
/// is reproduced exactly (`C(0) = a`, `C(1) = a'`). The coefficients are
/// built from differences of the control points, so their size (and error)
/// does not depend on where the arc lies in the plane. `1 − t` is exact for
/// `t ≥ 1/2` (Sterbenz), so the two halves cost the same.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct PowerCubic {
    /// Expansion about `t = 0`: the start point, then the coefficients of t, t², t³.
    pub(crate) start: (Point, [Vec2; 3]),
    /// Expansion about `t = 1` in `w = 1 − t`.
    pub(crate) end: (Point, [Vec2; 3]),
}

impl PowerCubic {
    /// The point at `t` in [0, 1].
    #[inline]
    pub(crate) fn eval(&self, t: f64) -> Point {
        let ((a, [b, c, d]), w) = if t <= 0.5 {
            (self.start, t)
        } else {
            (self.end, 1.0 - t)
        };
        let x = a.x + w * (b.x + w * (c.x + w * d.x));
        let y = a.y + w * (b.y + w * (c.y + w * d.y));
        Point::new(x, y)
    }

    /// The first derivative `dC/dt` at `t`.
    pub(crate) fn derivative(&self, t: f64) -> Vec2 {
        if t <= 0.5 {
            let (_, [b, c, d]) = self.start;
            b + (c * 2.0 + d * (3.0 * t)) * t
        } else {
            let (_, [b, c, d]) = self.end;
            let w = 1.0 - t;
            -(b + (c * 2.0 + d * (3.0 * w)) * w)
        }
    }

    /// The second derivative `d²C/dt²` at `t` (about `t = 1`, `d²/dt² = d²/dw²`).
    pub(crate) fn second_derivative(&self, t: f64) -> Vec2 {
        let ((_, [_, c, d]), w) = if t <= 0.5 {
            (self.start, t)
        } else {
            (self.end, 1.0 - t)
        };
        c * 2.0 + d * (6.0 * w)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn both_expansions_describe_one_cubic() {
        // C(t) = (t³, t²): about 1, with w = 1 − t, x = 1 − 3w + 3w² − w³, y = 1 − 2w + w².
        let c = PowerCubic {
            start: (
                Point::new(0.0, 0.0),
                [
                    Vec2::new(0.0, 0.0),
                    Vec2::new(0.0, 1.0),
                    Vec2::new(1.0, 0.0),
                ],
            ),
            end: (
                Point::new(1.0, 1.0),
                [
                    Vec2::new(-3.0, -2.0),
                    Vec2::new(3.0, 1.0),
                    Vec2::new(-1.0, 0.0),
                ],
            ),
        };
        for &t in &[0.0, 0.25, 0.5, 0.5000001, 0.75, 1.0] {
            let p = c.eval(t);
            let want = Point::new(t * t * t, t * t);
            assert!((p - want).length() < 1e-15, "t = {t}: {p:?} vs {want:?}");
            let d = c.derivative(t);
            let dwant = Vec2::new(3.0 * t * t, 2.0 * t);
            assert!((d - dwant).length() < 1e-14, "t = {t}: {d:?} vs {dwant:?}");
            let dd = c.second_derivative(t);
            let ddwant = Vec2::new(6.0 * t, 2.0);
            assert!(
                (dd - ddwant).length() < 1e-14,
                "t = {t}: {dd:?} vs {ddwant:?}"
            );
        }
    }
}
