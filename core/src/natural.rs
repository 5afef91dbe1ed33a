//! Natural cubic splines: the C² curve of cubic arcs through every placed point.
//!
//! A curve of `n + 1 ≥ 2` points `P_0 … P_n` has `n` arcs; arc j runs from `P_j` to `P_(j+1)` in
//! its own parameter `t ∈ [0, 1]` (uniform knots), in Hermite form
//!
//! `S_j(t) = F1(t)·P_j + F2(t)·P_(j+1) + F3(t)·D_j + F4(t)·D_(j+1)`
//!
//! (`F1 … F4` as in [`crate::hermite`]). The tangents `D_0 … D_n` are not chosen per point, as
//! Hermite's V or Catmull-Rom's T are: they are what makes the second derivative continuous at
//! every inner point, with a zero second derivative at both ends (the *natural* end, the shape a
//! thin elastic strip takes when it is held only at the points). That is the tridiagonal system
//!
//! - `2·D_0 + D_1 = 3·(P_1 − P_0)`
//! - `D_(i−1) + 4·D_i + D_(i+1) = 3·(P_(i+1) − P_(i−1))` for `0 < i < n`
//! - `D_(n−1) + 2·D_n = 3·(P_n − P_(n−1))`
//!
//! solved by the Thomas algorithm (the matrix is strictly diagonally dominant, so it is regular
//! and needs no pivoting). Each `D_i` depends on every point: a moved point reshapes every arc,
//! the locality a Catmull-Rom curve has and a natural spline lacks. Two points give the line
//! between them (`D_0 = D_1 = P_1 − P_0`).

use crate::cubic::PowerCubic;
use crate::hermite::{hermite_basis, HermiteArc};
use crate::{Point, Vec2};

/// The diagonal of the system's matrix for `count` points (the off-diagonals are all 1).
fn diagonal(count: usize) -> impl Fn(usize) -> f64 {
    move |i| if i == 0 || i + 1 == count { 2.0 } else { 4.0 }
}

/// Solves the system's matrix for `count ≥ 2` unknowns times `x` = `rhs`, in place.
fn solve<T>(rhs: &mut [T])
where
    T: Copy + std::ops::Sub<Output = T> + std::ops::Mul<f64, Output = T>,
{
    let count = rhs.len();
    let d = diagonal(count);
    // Forward sweep: c'_i = 1 / (d_i − c'_(i−1)), r'_i = (r_i − r'_(i−1)) · c'_i … with the
    // off-diagonals 1, the modified upper diagonal is c'_i and the pivot d_i − c'_(i−1).
    let mut upper = vec![0.0; count];
    let mut pivot = d(0);
    upper[0] = 1.0 / pivot;
    rhs[0] = rhs[0] * (1.0 / pivot);
    for i in 1..count {
        pivot = d(i) - upper[i - 1];
        upper[i] = 1.0 / pivot;
        rhs[i] = (rhs[i] - rhs[i - 1]) * (1.0 / pivot);
    }
    for i in (0..count - 1).rev() {
        rhs[i] = rhs[i] - rhs[i + 1] * upper[i];
    }
}

/// The right-hand side's terms for row `k` of `count` points: `(point, coefficient)` pairs.
fn rhs_terms(k: usize, count: usize) -> [(usize, f64); 2] {
    let n = count - 1;
    if k == 0 {
        [(1, 3.0), (0, -3.0)]
    } else if k == n {
        [(n, 3.0), (n - 1, -3.0)]
    } else {
        [(k + 1, 3.0), (k - 1, -3.0)]
    }
}

/// The tangents `D_0 … D_n` of the natural spline through `points` (at least two).
pub(crate) fn tangents(points: &[Point]) -> Vec<Vec2> {
    let count = points.len();
    // Each right-hand side is 3·(P_a − P_b), as `rhs_terms` gives it.
    let mut d: Vec<Vec2> = (0..count)
        .map(|k| {
            let [(a, _), (b, _)] = rhs_terms(k, count);
            (points[a] - points[b]) * 3.0
        })
        .collect();
    solve(&mut d);
    d
}

/// The arcs of the natural spline through `points` (at least two): each in Hermite form, and its
/// power form for evaluation.
pub(crate) fn arcs(points: &[Point]) -> Vec<(HermiteArc, PowerCubic)> {
    let d = tangents(points);
    points
        .windows(2)
        .enumerate()
        .map(|(j, w)| {
            let arc = HermiteArc {
                p0: w[0],
                p1: w[1],
                v0: d[j],
                v1: d[j + 1],
            };
            (arc, arc.power())
        })
        .collect()
}

/// The weights of every point `P_0 … P_n` (`count` of them) in the point of arc `arc` at `t`:
/// `S_j(t) = Σ w_i·P_i`, summing to 1. Every point has a weight (most of them small): the
/// natural spline's basis functions reach over the whole curve.
pub(crate) fn weights(count: usize, arc: usize, t: f64) -> Vec<f64> {
    let [f1, f2, f3, f4] = hermite_basis(t);
    let mut w = vec![0.0; count];
    w[arc] += f1;
    w[arc + 1] += f2;
    for (row, f) in [(arc, f3), (arc + 1, f4)] {
        // Row `row` of the inverse matrix (it is symmetric: the solution for the unit vector).
        let mut inverse = vec![0.0; count];
        inverse[row] = 1.0;
        solve(&mut inverse);
        // D_row = Σ_k inverse[k]·r_k, and r_k is a sum of points with the coefficients above.
        for (k, m) in inverse.iter().enumerate() {
            for (i, c) in rhs_terms(k, count) {
                w[i] += f * m * c;
            }
        }
    }
    w
}

#[cfg(test)]
mod tests {
    use super::*;

    fn pts(coords: &[(f64, f64)]) -> Vec<Point> {
        coords.iter().map(|&(x, y)| Point::new(x, y)).collect()
    }

    /// `S''(t)` of a Hermite arc: `F1'' = 12t − 6`, `F2'' = 6 − 12t`, `F3'' = 6t − 4`, `F4'' = 6t − 2`.
    fn second(a: &HermiteArc, t: f64) -> Vec2 {
        (a.p1 - a.p0) * (6.0 - 12.0 * t) + a.v0 * (6.0 * t - 4.0) + a.v1 * (6.0 * t - 2.0)
    }

    const WAVE: &[(f64, f64)] = &[
        (100.0, 200.0),
        (250.0, 500.0),
        (300.0, 450.0),
        (700.0, 500.0),
        (900.0, 150.0),
    ];

    #[test]
    fn the_curve_is_c2_at_every_inner_point_and_straight_at_its_ends() {
        let arcs = arcs(&pts(WAVE));
        assert_eq!(arcs.len(), 4);
        for w in arcs.windows(2) {
            let (a, b) = (w[0].1, w[1].1);
            assert!((a.eval(1.0) - b.eval(0.0)).length() < 1e-9);
            let (da, db) = (a.derivative(1.0), b.derivative(0.0));
            assert!((da - db).length() < 1e-9, "{da:?} {db:?}");
            let (sa, sb) = (second(&w[0].0, 1.0), second(&w[1].0, 0.0));
            assert!((sa - sb).length() < 1e-9, "C² at the join: {sa:?} {sb:?}");
        }
        let first = second(&arcs[0].0, 0.0);
        let last = second(&arcs[3].0, 1.0);
        assert!(
            first.length() < 1e-9 && last.length() < 1e-9,
            "{first:?} {last:?}"
        );
    }

    #[test]
    fn two_points_give_the_line_between_them() {
        let d = tangents(&pts(&[(0.0, 0.0), (300.0, 600.0)]));
        for v in d {
            assert!((v - Vec2::new(300.0, 600.0)).length() < 1e-12, "{v:?}");
        }
    }

    #[test]
    fn the_weights_of_every_point_give_the_point_and_sum_to_one() {
        let p = pts(WAVE);
        let arcs = arcs(&p);
        for (arc, (_, c)) in arcs.iter().enumerate() {
            for t in [0.0, 0.3, 0.5, 1.0] {
                let w = weights(p.len(), arc, t);
                assert!((w.iter().sum::<f64>() - 1.0).abs() < 1e-12);
                let (x, y) = w
                    .iter()
                    .zip(&p)
                    .fold((0.0, 0.0), |(x, y), (w, q)| (x + w * q.x, y + w * q.y));
                let at = c.eval(t);
                assert!((at - Point::new(x, y)).length() < 1e-9, "arc {arc} t {t}");
            }
            // A point far away still has a weight, however small: the basis is global.
            let w = weights(p.len(), arc, 0.5);
            assert!(w.iter().all(|&w| w != 0.0), "{w:?}");
        }
    }
}
