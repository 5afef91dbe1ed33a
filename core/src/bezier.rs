//! Bézier curves of any degree: accurate O(n) evaluation and the de Casteljau construction.

use std::sync::OnceLock;

use crate::bernstein::{self, Split, LANES};
use crate::cubic::PowerCubic;
use crate::{Point, Vec2};

/// A Bézier curve of degree `n ≥ 1` through its first and last control point:
///
/// `B(t) = Σ_{i=0..n} C(n,i) (1−t)^(n−i) t^i P_i`, t ∈ [0, 1].
///
/// (The paper (see the crate docs) misprints the cubic's `B1` in eq. (3),
/// which is `3t(1−t)²`, and drops the Σ in eq. (9).) The textbook sum overflows past degree ~1030
/// and plain de Casteljau costs O(n²) per point, so points are computed by
/// the Volk–Schumaker Horner scheme of [`crate::bernstein`], which is O(n)
/// and within a few ulps of the largest coordinate at degree 2000.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct Bezier {
    /// The control points.
    points: Vec<Point>,
    /// Horner coefficients: x and y of `P_0..P_n` times `1 + η_i`, then of
    /// the reversed points, for the mirrored form.
    xs: Vec<f64>,
    ys: Vec<f64>,
    rxs: Vec<f64>,
    rys: Vec<f64>,
    /// `r_i = (n − i)/(i + 1)`.
    ratios: Vec<f64>,
    /// For degree ≤ 3, the power form, which is faster at the same accuracy.
    low: Option<PowerCubic>,
    /// The curves of the derivatives, built on first use.
    differences: Differences,
}

/// The Bézier curves of the control points' first and second differences, whose points are
/// `B′/n` and `B″/(n(n − 1))`. Each is built the first time a derivative is asked for and then
/// kept: building one costs more than evaluating it, and the speed, length, curvature and marks
/// ask for thousands of derivatives of one curve. They follow from the control points, which never
/// change, so they take no part in comparing two curves.
#[derive(Debug, Clone, Default)]
struct Differences {
    first: OnceLock<Box<Bezier>>,
    second: OnceLock<Box<Bezier>>,
}

impl PartialEq for Differences {
    fn eq(&self, _: &Self) -> bool {
        true
    }
}

impl Bezier {
    /// The curve with these control points (at least two).
    pub(crate) fn new(points: &[Point]) -> Self {
        debug_assert!(points.len() >= 2, "a Bézier needs two points");
        let n = points.len() - 1;
        let eta = bernstein::binomial_fix(n);
        // Horner coefficients: P_i · (1 + η_i), in index order and reversed.
        let fix = |v: f64, i: usize| v + v * eta[i];
        let xs = points
            .iter()
            .enumerate()
            .map(|(i, p)| fix(p.x, i))
            .collect();
        let ys = points
            .iter()
            .enumerate()
            .map(|(i, p)| fix(p.y, i))
            .collect();
        let rxs = points
            .iter()
            .rev()
            .enumerate()
            .map(|(i, p)| fix(p.x, i))
            .collect();
        let rys = points
            .iter()
            .rev()
            .enumerate()
            .map(|(i, p)| fix(p.y, i))
            .collect();
        Self {
            points: points.to_vec(),
            low: low_degree(points),
            ratios: bernstein::ratios(points.len() - 1),
            xs,
            ys,
            rxs,
            rys,
            differences: Differences::default(),
        }
    }

    /// The polynomial degree n (one less than the number of control points).
    pub(crate) fn degree(&self) -> usize {
        self.points.len() - 1
    }

    /// The control point `P_i`.
    pub(crate) fn point(&self, i: usize) -> Point {
        self.points[i]
    }

    /// The point at `t` in [0, 1].
    pub(crate) fn eval(&self, t: f64) -> Point {
        let mut out = [Point::default()];
        self.eval_many(&[t], &mut out);
        out[0]
    }

    /// The points at each `ts[k]` (all in [0, 1]), written to `out[k]`.
    ///
    /// Values of `t` on the same side of 1/2 share one pass over the control
    /// points, `LANES` at a time, which keeps both FPU pipes busy.
    pub(crate) fn eval_many(&self, ts: &[f64], out: &mut [Point]) {
        debug_assert_eq!(ts.len(), out.len(), "one output per t");
        if let Some(c) = &self.low {
            for (o, &t) in out.iter_mut().zip(ts) {
                *o = c.eval(t);
            }
            return;
        }
        let n = self.degree();
        for mirrored in [false, true] {
            let (xs, ys) = if mirrored {
                (&self.rxs, &self.rys)
            } else {
                (&self.xs, &self.ys)
            };
            let mut idx = [0usize; LANES];
            let mut splits = [Split::new(0.0); LANES];
            let mut filled = 0;
            let mut flush = |idx: &[usize; LANES], splits: &[Split; LANES], filled: usize| {
                let mut lanes = *splits;
                for lane in lanes.iter_mut().skip(filled) {
                    *lane = Split::new(0.0);
                }
                let sums = bernstein::horner_lanes(xs, ys, &self.ratios, &lanes);
                for l in 0..filled {
                    let f = splits[l].factor(n);
                    let (x, y, e) = sums[l];
                    out[idx[l]] = Point::new(f.scale(x, e), f.scale(y, e));
                }
            };
            for (k, &t) in ts.iter().enumerate() {
                let split = Split::new(t);
                if split.mirrored != mirrored {
                    continue;
                }
                idx[filled] = k;
                splits[filled] = split;
                filled += 1;
                if filled == LANES {
                    flush(&idx, &splits, filled);
                    filled = 0;
                }
            }
            if filled > 0 {
                flush(&idx, &splits, filled);
            }
        }
    }

    /// The derivative `B'(t) = n Σ_{i<n} b_(n−1,i)(t) (P_(i+1) − P_i)`.
    pub(crate) fn derivative(&self, t: f64) -> Vec2 {
        let n = self.degree();
        let d = if n == 1 {
            (self.point(1) - self.point(0)).to_point()
        } else {
            let first = self.differences.first.get_or_init(|| {
                let diffs: Vec<Point> = (0..n)
                    .map(|i| (self.point(i + 1) - self.point(i)).to_point())
                    .collect();
                Box::new(Self::new(&diffs))
            });
            first.eval(t)
        };
        Vec2::new(d.x * n as f64, d.y * n as f64)
    }

    /// The second derivative `B''(t) = n(n − 1) Σ_{i<n−1} b_(n−2,i)(t) (P_(i+2) − 2P_(i+1) + P_i)`,
    /// zero for a line.
    pub(crate) fn second_derivative(&self, t: f64) -> Vec2 {
        let n = self.degree();
        if n < 2 {
            return Vec2::new(0.0, 0.0);
        }
        let second = |i: usize| {
            let (a, b, c) = (self.point(i), self.point(i + 1), self.point(i + 2));
            Point::new(c.x - 2.0 * b.x + a.x, c.y - 2.0 * b.y + a.y)
        };
        let d = if n == 2 {
            second(0)
        } else {
            let curve = self
                .differences
                .second
                .get_or_init(|| Box::new(Self::new(&(0..n - 1).map(second).collect::<Vec<_>>())));
            curve.eval(t)
        };
        let k = (n * (n - 1)) as f64;
        Vec2::new(d.x * k, d.y * k)
    }

    /// The control points of the same curve one degree higher: `Q_0 = P_0`, `Q_(n+1) = P_n` and
    /// `Q_i = (i/(n+1))·P_(i−1) + (1 − i/(n+1))·P_i` between (Farin, *Curves and Surfaces for
    /// CAGD*, 5.1). Repeated, the control polygon converges to the curve.
    pub(crate) fn elevated(&self) -> Vec<Point> {
        let n = self.degree();
        let m = (n + 1) as f64;
        (0..=n + 1)
            .map(|i| {
                if i == 0 {
                    self.point(0)
                } else if i == n + 1 {
                    self.point(n)
                } else {
                    let (a, b) = (self.point(i - 1), self.point(i));
                    let w = i as f64 / m;
                    Point::new(w * a.x + (1.0 - w) * b.x, w * a.y + (1.0 - w) * b.y)
                }
            })
            .collect()
    }

    /// The Bernstein weights `b_(n,i)(t)` of each control point.
    pub(crate) fn weights(&self, t: f64) -> Vec<f64> {
        bernstein::bernstein_weights(self.degree(), t)
    }

    /// The de Casteljau construction at `t`: level 0 is the control polygon,
    /// level k has `n + 1 − k` points `(1 − t)·a + t·b` of consecutive points
    /// of level k − 1, and the last level is the single point of the curve.
    /// O(n²) points: the caller bounds n.
    pub(crate) fn levels(&self, t: f64) -> Vec<Vec<Point>> {
        let n = self.degree();
        let mut levels = Vec::with_capacity(n + 1);
        let first: Vec<Point> = (0..=n).map(|i| self.point(i)).collect();
        levels.push(first);
        for k in 1..=n {
            let prev = &levels[k - 1];
            let next: Vec<Point> = prev.windows(2).map(|w| lerp(w[0], w[1], t)).collect();
            levels.push(next);
        }
        levels
    }
}

/// The power form of a Bézier of degree 1 to 3 about each end:
/// `B(t) = P0 + 3(P1 − P0)t + 3(P2 − 2P1 + P0)t² + (P3 − 3P2 + 3P1 − P0)t³`
/// for a cubic (and the reversed points about `t = 1`), with the analogous
/// shorter forms for degrees 1 and 2.
fn low_degree(points: &[Point]) -> Option<PowerCubic> {
    fn expand(p: &[Point]) -> (Point, [Vec2; 3]) {
        let zero = Vec2::default();
        let d1 = p[1] - p[0];
        match p.len() {
            2 => (p[0], [d1, zero, zero]),
            3 => {
                let d2 = p[2] - p[1];
                (p[0], [d1 * 2.0, d2 - d1, zero])
            }
            _ => {
                let d2 = p[2] - p[1];
                let d3 = p[3] - p[2];
                let dd1 = d2 - d1;
                let dd2 = d3 - d2;
                (p[0], [d1 * 3.0, dd1 * 3.0, dd2 - dd1])
            }
        }
    }
    if points.len() > 4 {
        return None;
    }
    let rev: Vec<Point> = points.iter().rev().copied().collect();
    Some(PowerCubic {
        start: expand(points),
        end: expand(&rev),
    })
}

/// `a + t·(b − a)`, exact at both ends.
pub(crate) fn lerp(a: Point, b: Point, t: f64) -> Point {
    if t == 1.0 {
        return b;
    }
    a + (b - a) * t
}

#[cfg(test)]
mod tests {
    use super::*;

    fn cubic() -> Bezier {
        Bezier::new(&[
            Point::new(0.0, 0.0),
            Point::new(1.0, 2.0),
            Point::new(3.0, 3.0),
            Point::new(4.0, 0.0),
        ])
    }

    #[test]
    fn cubic_matches_the_closed_form() {
        let b = cubic();
        for k in 0..=20 {
            let t = k as f64 / 20.0;
            let u = 1.0 - t;
            let w = [u * u * u, 3.0 * t * u * u, 3.0 * t * t * u, t * t * t];
            let want = (0..4).fold(Vec2::default(), |acc, i| acc + b.point(i).to_vec2() * w[i]);
            let got = b.eval(t);
            assert!(
                (got - want.to_point()).length() < 1e-14,
                "t = {t}: got {got:?}, want {want:?}"
            );
        }
    }

    #[test]
    fn bezier_hits_both_endpoints_exactly() {
        let b = cubic();
        assert_eq!(b.eval(0.0), Point::new(0.0, 0.0), "t = 0");
        assert_eq!(b.eval(1.0), Point::new(4.0, 0.0), "t = 1");
    }

    #[test]
    fn de_casteljau_ends_at_the_curve_point() {
        let b = cubic();
        let levels = b.levels(0.3);
        assert_eq!(levels.len(), 4, "n + 1 levels");
        let last = levels[3][0];
        let p = b.eval(0.3);
        assert!(
            (last - p).length() < 1e-14,
            "construction {last:?}, curve {p:?}"
        );
    }

    #[test]
    fn derivative_of_a_line_is_its_direction() {
        let b = Bezier::new(&[Point::new(1.0, 1.0), Point::new(4.0, 5.0)]);
        assert_eq!(b.derivative(0.4), Vec2::new(3.0, 4.0), "line derivative");
    }

    #[test]
    fn many_and_one_agree() {
        let pts: Vec<Point> = (0..50)
            .map(|i| Point::new(i as f64, ((i * 7) % 13) as f64))
            .collect();
        let b = Bezier::new(&pts);
        let ts: Vec<f64> = (0..=37).map(|k| k as f64 / 37.0).collect();
        let mut out = vec![Point::default(); ts.len()];
        b.eval_many(&ts, &mut out);
        for (t, p) in ts.iter().zip(&out) {
            assert_eq!(*p, b.eval(*t), "t = {t}");
        }
    }
}
