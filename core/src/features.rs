//! Where a curve does something worth marking, found on the curve itself: the extremes in x and
//! y (and the tight box they make), the inflections, the cusps, and the curvature comb.
//!
//! - An **extreme in x** is a t inside an arc where `x′(t)` changes sign: the curve turns back
//!   in x there, and a vertical line touches it. Likewise in y. The tight bounding box is the
//!   box around the arcs' end points and these extremes; unlike the box around the control
//!   points it touches the curve on every side.
//! - An **inflection** is where the curve changes the way it turns: `x′y″ − y′x″` (the
//!   numerator of the signed curvature) changes sign, inside an arc or across a join.
//! - A **cusp** is where the curve stops, `C′(t) = 0`, and goes on: inside an arc, or at a join
//!   where an arc ends or starts with zero speed (the two ends of the whole curve are not
//!   cusps: the curve only starts or ends there).
//!
//! Each is found by tabulating the function on a grid of each arc (finer for a higher degree,
//! so that a polynomial of degree d, with at most d − 1 roots in its derivative, cannot hide
//! two of them in one cell unless they are too close to see) and narrowing every sign change
//! by bisection to the last bit of t. A function that is zero all along (the x′ of a vertical
//! line) marks nothing.
//!
//! The **comb** draws the curvature along the curve: at evenly spaced t of each arc, a tooth
//! from the curve along the normal, away from the centre of curvature, of length `|κ|·scale`.
//! The scale makes the teeth of all but the sharpest 3 % of the points at most a sixth of the
//! curve's size, so that a near-cusp does not flatten the rest.

use crate::{Curve, Point};

/// Which coordinate an extreme is an extreme of.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
#[serde(rename_all = "lowercase")]
pub enum Axis {
    /// The curve turns back in x: a vertical tangent.
    X,
    /// The curve turns back in y: a horizontal tangent.
    Y,
}

/// A marked place of the curve: arc `arc` at `t`.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct Mark {
    /// The arc.
    pub arc: usize,
    /// Its parameter, in [0, 1].
    pub t: f64,
    /// The point of the curve there.
    pub point: Point,
}

/// An extreme of the curve in x or y.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct Extreme {
    /// Where it is.
    pub at: Mark,
    /// In which coordinate.
    pub axis: Axis,
}

/// What [`Curve::features`] finds.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct Features {
    /// The extremes in x and y, arc after arc, in order of t.
    pub extremes: Vec<Extreme>,
    /// The inflections, in order along the curve.
    pub inflections: Vec<Mark>,
    /// The cusps (the curve stops and goes on), in order along the curve.
    pub cusps: Vec<Mark>,
    /// The tight bounding box: the lowest and the highest x and y of the curve.
    pub bounds: [Point; 2],
}

/// One tooth of the comb: from the curve at `base` to `tip`.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct Tooth {
    /// Its t on its arc.
    pub t: f64,
    /// The point of the curve.
    pub base: Point,
    /// The end of the tooth: `base − N·κ·scale`, away from the centre of curvature.
    pub tip: Point,
}

/// The curvature comb of a curve, arc after arc.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct Comb {
    /// Canvas units of tooth per unit of curvature (1 / canvas unit).
    pub scale: f64,
    /// Each arc's teeth in order of t; `None` where the curve stops (no normal there), which
    /// breaks the line through the tips.
    pub arcs: Vec<Vec<Option<Tooth>>>,
}

/// The curve at one tooth of the comb, before the comb's scale is known.
struct Bend {
    t: f64,
    base: Point,
    normal: crate::Vec2,
    curvature: f64,
}

/// How many cells of the grid an arc of degree `degree` is tabulated on.
fn cells(degree: usize) -> usize {
    (8 * degree).clamp(32, 4096)
}

/// The `t` of each sign change of `f` on arc `arc`'s grid, narrowed by bisection; `zero` is the
/// size below which a value counts as zero. A node where `f` is zero counts when its neighbours
/// have opposite signs; a function zero at every node has no sign change.
fn sign_changes(n: usize, zero: f64, f: impl Fn(f64) -> f64) -> Vec<f64> {
    let ts: Vec<f64> = (0..=n).map(|i| i as f64 / n as f64).collect();
    let values: Vec<f64> = ts
        .iter()
        .map(|&t| {
            let v = f(t);
            if v.abs() <= zero {
                0.0
            } else {
                v
            }
        })
        .collect();
    let mut roots = Vec::new();
    let mut i = 0;
    while i < n {
        let (a, b) = (values[i], values[i + 1]);
        if a != 0.0 && b != 0.0 && a.signum() != b.signum() {
            roots.push(bisect(&f, ts[i], ts[i + 1], a));
        } else if a != 0.0 && b == 0.0 {
            // A run of zeros from node i + 1: a sign change across it counts once, at its middle.
            let mut j = i + 1;
            while j < n && values[j] == 0.0 {
                j += 1;
            }
            if values[j] != 0.0 && values[j].signum() != a.signum() {
                roots.push(f64::midpoint(ts[i + 1], ts[j - 1].max(ts[i + 1])));
            }
            i = j;
            continue;
        }
        i += 1;
    }
    roots
}

/// The t in `[lo, hi]` where `f` changes sign, `f(lo)` having the sign of `at_lo`.
fn bisect(f: &impl Fn(f64) -> f64, mut lo: f64, mut hi: f64, at_lo: f64) -> f64 {
    for _ in 0..80 {
        let mid = f64::midpoint(lo, hi);
        if mid <= lo || mid >= hi {
            break;
        }
        let v = f(mid);
        if v == 0.0 {
            return mid;
        }
        if v.signum() == at_lo.signum() {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    f64::midpoint(lo, hi)
}

/// The t in `[lo, hi]` where the unimodal `f` is least (golden-section search).
fn minimum(f: &impl Fn(f64) -> f64, mut lo: f64, mut hi: f64) -> f64 {
    let g = (5f64.sqrt() - 1.0) / 2.0;
    let mut a = hi - g * (hi - lo);
    let mut b = lo + g * (hi - lo);
    let (mut fa, mut fb) = (f(a), f(b));
    for _ in 0..200 {
        if hi - lo <= 1e-15 {
            break;
        }
        if fa < fb {
            hi = b;
            b = a;
            fb = fa;
            a = hi - g * (hi - lo);
            fa = f(a);
        } else {
            lo = a;
            a = b;
            fa = fb;
            b = lo + g * (hi - lo);
            fb = f(b);
        }
    }
    if fa < fb {
        a
    } else {
        b
    }
}

impl Curve {
    /// The extremes, inflections and cusps of the curve and its tight bounding box (see the
    /// module `features`).
    pub fn features(&self) -> Features {
        let size = self.size();
        let n = cells(self.degree());
        if !(size > 0.0 && size.is_finite()) {
            // Every point in one place: a curve that never moves has nothing to mark.
            let p = self.point_unchecked(0, 0.0);
            return Features {
                extremes: Vec::new(),
                inflections: Vec::new(),
                cusps: Vec::new(),
                bounds: [p, p],
            };
        }
        let arcs = self.arc_count();
        let mark = |arc: usize, t: f64| Mark {
            arc,
            t,
            point: self.point_unchecked(arc, t),
        };
        let cross = |arc: usize, t: f64| {
            let (d1, d2) = (
                self.derivative_unchecked(arc, t),
                self.second_derivative_unchecked(arc, t),
            );
            d1.x * d2.y - d1.y * d2.x
        };
        let speed = |arc: usize, t: f64| self.derivative_unchecked(arc, t).length();
        let stopped = size * 1e-7;
        let mut extremes = Vec::new();
        let mut inflections = Vec::new();
        let mut cusps = Vec::new();
        let mut bounds = [
            Point::new(f64::INFINITY, f64::INFINITY),
            Point::new(f64::NEG_INFINITY, f64::NEG_INFINITY),
        ];
        let mut grow = |p: Point| {
            bounds[0] = Point::new(bounds[0].x.min(p.x), bounds[0].y.min(p.y));
            bounds[1] = Point::new(bounds[1].x.max(p.x), bounds[1].y.max(p.y));
        };
        for arc in 0..arcs {
            grow(self.point_unchecked(arc, 0.0));
            grow(self.point_unchecked(arc, 1.0));
            let xs = sign_changes(n, 1e-12 * size, |t| self.derivative_unchecked(arc, t).x);
            let ys = sign_changes(n, 1e-12 * size, |t| self.derivative_unchecked(arc, t).y);
            let mut here: Vec<Extreme> = xs
                .into_iter()
                .map(|t| (t, Axis::X))
                .chain(ys.into_iter().map(|t| (t, Axis::Y)))
                .filter(|&(t, _)| t > 0.0 && t < 1.0)
                .map(|(t, axis)| Extreme {
                    at: mark(arc, t),
                    axis,
                })
                .collect();
            here.sort_by(|a, b| a.at.t.total_cmp(&b.at.t));
            for e in &here {
                grow(e.at.point);
            }
            extremes.extend(here);

            // Stops: the speed's local minima on the grid, narrowed, that reach zero.
            let f = |t: f64| speed(arc, t);
            let values: Vec<f64> = (0..=n).map(|i| f(i as f64 / n as f64)).collect();
            let mut stops: Vec<f64> = Vec::new();
            for i in 0..=n {
                let left = if i == 0 { f64::INFINITY } else { values[i - 1] };
                let right = if i == n { f64::INFINITY } else { values[i + 1] };
                if values[i] <= left && values[i] <= right {
                    let lo = i.saturating_sub(1) as f64 / n as f64;
                    let hi = (i + 1).min(n) as f64 / n as f64;
                    let t = minimum(&f, lo, hi);
                    let t = if values[i] <= f(t) {
                        i as f64 / n as f64
                    } else {
                        t
                    };
                    if f(t) <= stopped && stops.last().is_none_or(|&s| t - s > 1.0 / n as f64) {
                        stops.push(t);
                    }
                }
            }
            let first = arc == 0;
            let last = arc + 1 == arcs;
            for t in stops {
                let at_start = t <= 1e-9;
                let at_end = t >= 1.0 - 1e-9;
                if (at_start && first) || (at_end && last) {
                    continue;
                }
                // A stop at a join is one cusp, marked on the arc that starts there.
                if at_end && !last {
                    continue;
                }
                if at_start
                    && !first
                    && cusps
                        .last()
                        .is_some_and(|m: &Mark| m.arc + 1 == arc && m.t >= 1.0 - 1e-9)
                {
                    continue;
                }
                let t = if at_start {
                    0.0
                } else if at_end {
                    1.0
                } else {
                    t
                };
                cusps.push(mark(arc, t));
            }
            // The stop that ends this arc where the next one starts moving is still a cusp.
            if !last && speed(arc, 1.0) <= stopped && speed(arc + 1, 0.0) > stopped {
                cusps.push(mark(arc + 1, 0.0));
            }

            // Inflections inside the arc, away from its stops.
            let zero = 1e-12 * size * size;
            for t in sign_changes(n, zero, |t| cross(arc, t)) {
                if t > 0.0 && t < 1.0 && speed(arc, t) > stopped {
                    inflections.push(mark(arc, t));
                }
            }
            // And across the join with the next arc: the turn flips from one arc to the next.
            if !last {
                let (a, b) = (cross(arc, 1.0), cross(arc + 1, 0.0));
                if a.abs() > zero
                    && b.abs() > zero
                    && a.signum() != b.signum()
                    && speed(arc, 1.0) > stopped
                {
                    inflections.push(mark(arc + 1, 0.0));
                }
            }
        }
        Features {
            extremes,
            inflections,
            cusps,
            bounds,
        }
    }

    /// The curvature comb with `teeth` teeth on each arc, at t = 0, 1/(teeth − 1), …, 1 (at
    /// least 2; see the module `features`).
    pub fn comb(&self, teeth: usize) -> Comb {
        let teeth = teeth.max(2);
        let mut raw: Vec<Vec<Option<Bend>>> = Vec::new();
        let mut magnitudes = Vec::new();
        for arc in 0..self.arc_count() {
            let row = (0..teeth)
                .map(|i| {
                    let t = i as f64 / (teeth - 1) as f64;
                    let f = crate::frame::frame(
                        self.point_unchecked(arc, t),
                        self.derivative_unchecked(arc, t),
                        self.second_derivative_unchecked(arc, t),
                        self.size(),
                    )?;
                    magnitudes.push(f.curvature.abs());
                    Some(Bend {
                        t,
                        base: self.point_unchecked(arc, t),
                        normal: f.normal,
                        curvature: f.curvature,
                    })
                })
                .collect();
            raw.push(row);
        }
        magnitudes.sort_by(f64::total_cmp);
        let typical = magnitudes
            .get((magnitudes.len() as f64 * 0.97) as usize)
            .or(magnitudes.last())
            .copied()
            .unwrap_or(0.0);
        let size = self.size();
        let scale = if typical * size > 1e-12 {
            size / 6.0 / typical
        } else {
            0.0
        };
        let arcs = raw
            .into_iter()
            .map(|row| {
                row.into_iter()
                    .map(|tooth| {
                        tooth.map(|b| Tooth {
                            t: b.t,
                            base: b.base,
                            tip: b.base - b.normal * (b.curvature * scale),
                        })
                    })
                    .collect()
            })
            .collect();
        Comb { scale, arcs }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::CurveKind;

    fn curve(kind: CurveKind, coords: &[(f64, f64)]) -> Curve {
        let placed: Vec<Point> = coords.iter().map(|&(x, y)| Point::new(x, y)).collect();
        Curve::new(kind, &placed).expect("a curve")
    }

    #[test]
    fn a_parabola_has_one_extreme_and_a_box_that_touches_it() {
        // B(t) = (2t − 1, (2t − 1)²) on y = x²: lowest at t = ½, (0, 0).
        let c = curve(CurveKind::Bezier2, &[(-1.0, 1.0), (0.0, -1.0), (1.0, 1.0)]);
        let f = c.features();
        assert_eq!(f.extremes.len(), 1, "{f:?}");
        let e = f.extremes[0];
        assert_eq!(e.axis, Axis::Y);
        assert!((e.at.t - 0.5).abs() < 1e-15, "{e:?}");
        assert!(e.at.point.y.abs() < 1e-15);
        assert_eq!(f.bounds, [Point::new(-1.0, 0.0), Point::new(1.0, 1.0)]);
        assert!(f.inflections.is_empty() && f.cusps.is_empty(), "{f:?}");
    }

    #[test]
    fn an_s_curve_inflects_once_where_its_closed_form_says() {
        // Symmetric S: B(t) with P = (0,0), (1,1), (2,−1), (3,0): odd about t = ½, so it inflects
        // at t = ½, at (1.5, 0).
        let c = curve(
            CurveKind::Bezier3,
            &[(0.0, 0.0), (1.0, 1.0), (2.0, -1.0), (3.0, 0.0)],
        );
        let f = c.features();
        assert_eq!(f.inflections.len(), 1, "{f:?}");
        let m = f.inflections[0];
        assert!((m.t - 0.5).abs() < 1e-14, "{m:?}");
        assert!((m.point.x - 1.5).abs() < 1e-14 && m.point.y.abs() < 1e-14);
        // y(t) = 3t(1−t)(1 − 2t)·… : y′ = 3(1 − 6t + 6t²) = 0 at t = ½ ± √3/6.
        let ys: Vec<f64> = f
            .extremes
            .iter()
            .filter(|e| e.axis == Axis::Y)
            .map(|e| e.at.t)
            .collect();
        let r = 3f64.sqrt() / 6.0;
        assert_eq!(ys.len(), 2, "{f:?}");
        assert!((ys[0] - (0.5 - r)).abs() < 1e-14 && (ys[1] - (0.5 + r)).abs() < 1e-14);
        // y at t = ½ − √3/6 is √3/6 · …: the box's top is the curve's y there.
        let top = c.point(0, 0.5 - r).expect("a point").y;
        assert!((f.bounds[1].y - top).abs() < 1e-14, "{:?}", f.bounds);
        assert!((f.bounds[0].y + top).abs() < 1e-14, "{:?}", f.bounds);
    }

    #[test]
    fn a_cubic_with_a_cusp_stops_there() {
        // P = (0,0), (3,3), (0,3), (3,0): B′(t) = 0 at t = ½, a cusp at (1.5, 2.25).
        let c = curve(
            CurveKind::Bezier3,
            &[(0.0, 0.0), (3.0, 3.0), (0.0, 3.0), (3.0, 0.0)],
        );
        let f = c.features();
        assert_eq!(f.cusps.len(), 1, "{f:?}");
        assert!((f.cusps[0].t - 0.5).abs() < 1e-7, "{:?}", f.cusps);
        assert!(
            f.inflections.is_empty(),
            "a cusp is not an inflection: {f:?}"
        );
    }

    #[test]
    fn a_line_has_no_marks_and_its_ends_are_not_cusps() {
        let c = curve(
            CurveKind::Bezier3,
            &[(0.0, 0.0), (0.0, 0.0), (3.0, 0.0), (3.0, 0.0)],
        );
        let f = c.features();
        assert!(f.extremes.is_empty() && f.inflections.is_empty() && f.cusps.is_empty());
        assert_eq!(f.bounds, [Point::new(0.0, 0.0), Point::new(3.0, 0.0)]);
    }

    #[test]
    fn the_comb_points_away_from_the_centre_and_its_longest_tooth_is_a_sixth_of_the_size() {
        let c = curve(CurveKind::Bezier2, &[(-1.0, 1.0), (0.0, -1.0), (1.0, 1.0)]);
        let comb = c.comb(21);
        assert_eq!(comb.arcs.len(), 1);
        let mid = comb.arcs[0][10].expect("a tooth at the vertex");
        // The centre of curvature at the vertex is above; the tooth points down.
        assert!(mid.tip.y < mid.base.y, "{mid:?}");
        let longest = comb.arcs[0]
            .iter()
            .flatten()
            .map(|t| (t.tip - t.base).length())
            .fold(0.0, f64::max);
        assert!(longest <= 2.0 / 6.0 + 1e-12, "{longest}");
        assert!(longest > 0.3, "{longest}");
    }
}
