//! Arc length: how long a curve is up to a point, `s(t) = ∫ |C′(u)| du`.
//!
//! Each arc's integral is computed by adaptive Gauss–Legendre quadrature (five nodes, exact for
//! polynomials up to degree 9): an interval is halved until the two halves agree with the whole
//! to a relative 1e-12, or 30 halvings deep. The speed `|C′|` of a polynomial arc is smooth except
//! where the arc stops (a cusp, `C′ = 0`), so most intervals need no halving; at a cusp the
//! halving gathers there.

use crate::{Curve, Sample};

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
    piece(curve, arc, 0.0, t)
}

/// The length of a valid `arc` of `curve` from `t = a` to `t = b` (a ≤ b, both in [0, 1]).
fn piece(curve: &Curve, arc: usize, a: f64, b: f64) -> f64 {
    if b <= a {
        return 0.0;
    }
    let speed = |u: f64| curve.derivative_unchecked(arc, u).length();
    adaptive(&speed, a, b, gauss(&speed, a, b), 0)
}

/// The length from the curve's start to each of the valid `samples`: walking them in order and
/// integrating only from one sample's t to the next on the same arc (the rest of an arc and the
/// arcs between when the next sample is on a later one), so the work is that of measuring the
/// curve once, however many samples there are. A sample behind the one before it (an earlier
/// arc, or a smaller t) is measured again from the curve's start.
pub(crate) fn lengths_at(curve: &Curve, samples: &[Sample]) -> Vec<f64> {
    // Where the walk is: the arc, its t, and the length from the curve's start to there.
    let (mut arc, mut t, mut s) = (0, 0.0, 0.0);
    samples
        .iter()
        .map(|sample| {
            if sample.arc < arc || (sample.arc == arc && sample.t < t) {
                (arc, t) = (sample.arc, 0.0);
                s = (0..arc).map(|a| arc_length(curve, a, 1.0)).sum();
            }
            if sample.arc > arc {
                s += piece(curve, arc, t, 1.0);
                s += (arc + 1..sample.arc)
                    .map(|a| arc_length(curve, a, 1.0))
                    .sum::<f64>();
                (arc, t) = (sample.arc, 0.0);
            }
            s += piece(curve, arc, t, sample.t);
            t = sample.t;
            s
        })
        .collect()
}

/// The `count` values of t (≥ 2) that cut a valid `arc` into `count − 1` pieces of equal length,
/// from exactly 0 to exactly 1, in order: where samples spaced evenly along the curve lie. An arc
/// of no length (all its points in one place) gets equal steps in t.
pub(crate) fn even_ts(curve: &Curve, arc: usize, count: usize) -> Vec<f64> {
    let m = count.max(2) - 1;
    let table = Table::new(curve, arc, m);
    if table.total().is_nan() || table.total() <= 0.0 || !table.total().is_finite() {
        return (0..=m).map(|i| table.grid(i)).collect();
    }
    let total = table.total();
    let mut out = table.ts_at((1..m).map(|k| total * (k as f64 / m as f64)));
    out.insert(0, 0.0);
    out.push(1.0);
    out
}

/// The values of t of a valid `arc` at the lengths `0, Δs, 2Δs, …` along it, and 1 at its end
/// (the last piece is shorter, as the last step of [`step_ts`](crate::step_ts) is): samples `ds`
/// apart along the curve. `grid` steps of t bracket the search (see [`Table`]).
pub(crate) fn length_step_ts(curve: &Curve, arc: usize, ds: f64, grid: usize) -> Vec<f64> {
    let table = Table::new(curve, arc, grid.max(1));
    let total = table.total();
    // The last multiple of Δs that is not the end itself (within rounding).
    let steps = if total > 0.0 && total.is_finite() {
        ((total / ds) * (1.0 - 1e-12)).ceil() as usize
    } else {
        1
    };
    let mut out = table.ts_at((1..steps).map(|k| k as f64 * ds));
    out.insert(0, 0.0);
    out.push(1.0);
    out
}

/// An arc's length measured on a grid of equal steps in t, for finding the t at a length.
struct Table<'a> {
    curve: &'a Curve,
    arc: usize,
    /// How many equal steps in t the grid has.
    steps: usize,
    /// `cum[i]` = `s(t_i)`, the length up to the grid's i-th t.
    cum: Vec<f64>,
}

impl<'a> Table<'a> {
    fn new(curve: &'a Curve, arc: usize, steps: usize) -> Self {
        let mut t = Table {
            curve,
            arc,
            steps,
            cum: Vec::with_capacity(steps + 1),
        };
        t.cum.push(0.0);
        for i in 0..steps {
            let piece = t.integral(t.grid(i), t.grid(i + 1));
            t.cum.push(t.cum[i] + piece);
        }
        t
    }

    fn steps(&self) -> usize {
        self.steps
    }

    fn grid(&self, i: usize) -> f64 {
        if i >= self.steps() {
            1.0
        } else {
            i as f64 / self.steps() as f64
        }
    }

    fn total(&self) -> f64 {
        self.cum[self.steps()]
    }

    fn speed(&self, u: f64) -> f64 {
        self.curve.derivative_unchecked(self.arc, u).length()
    }

    fn integral(&self, a: f64, b: f64) -> f64 {
        let f = |u: f64| self.speed(u);
        adaptive(&f, a, b, gauss(&f, a, b), 0)
    }

    /// The t at each of the increasing `targets` (lengths in (0, total)): in the grid step that
    /// holds it, Newton's method on `s(t) − target` (its derivative is the speed), bracketed by
    /// the step and bisecting where the speed vanishes, to a relative 1e-12 of the arc's length.
    fn ts_at(&self, targets: impl Iterator<Item = f64>) -> Vec<f64> {
        let tolerance = 1e-12 * self.total();
        let mut out = Vec::new();
        let mut i = 0;
        for target in targets {
            while i + 1 < self.steps() && self.cum[i + 1] < target {
                i += 1;
            }
            let a = self.grid(i);
            let (mut lo, mut hi) = (a, self.grid(i + 1));
            let (base, span) = (self.cum[i], self.cum[i + 1] - self.cum[i]);
            // Start where the length would be if the speed were constant over the step.
            let mut t = if span > 0.0 {
                lo + (hi - lo) * ((target - base) / span).clamp(0.0, 1.0)
            } else {
                lo
            };
            for step in 0..MAX_SEARCH {
                let miss = base + if t > a { self.integral(a, t) } else { 0.0 } - target;
                if miss.abs() <= tolerance || hi - lo <= 4.0 * f64::EPSILON {
                    break;
                }
                if miss > 0.0 {
                    hi = t;
                } else {
                    lo = t;
                }
                let v = self.speed(t);
                let newton = t - miss / v;
                t = if step < NEWTON_STEPS && v > 0.0 && newton > lo && newton < hi {
                    newton
                } else {
                    0.5 * (lo + hi)
                };
            }
            out.push(t);
        }
        out
    }
}

/// How many Newton steps find one t before bisection takes over, and how many steps in all.
const NEWTON_STEPS: u32 = 8;
const MAX_SEARCH: u32 = 200;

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

    #[test]
    fn lengths_at_agree_with_length_to_sample_by_sample() {
        // Three Hermite arcs: samples arc after arc, then a step back to an earlier arc.
        let c = curve(
            CurveKind::HermiteN,
            &[
                (100.0, 100.0),
                (300.0, 400.0),
                (400.0, 200.0),
                (700.0, 100.0),
                (600.0, 500.0),
                (500.0, 800.0),
                (200.0, 600.0),
                (100.0, 500.0),
            ],
        );
        let mut samples = crate::sample(&c, &[]).expect("samples");
        samples.push(samples[150]);
        samples.push(samples[3]);
        let got = c.lengths_at(&samples).expect("lengths");
        assert_eq!(got.len(), samples.len());
        let total = c.length();
        for (s, &g) in samples.iter().zip(&got) {
            let want = c.length_to(s.arc, s.t).unwrap();
            assert!(
                (g - want).abs() <= 1e-11 * total,
                "arc {} t {}: {g} vs {want}",
                s.arc,
                s.t
            );
        }
        assert!(
            (got[samples.len() - 3] - total).abs() <= 1e-11 * total,
            "{got:?}"
        );
        // A sample past the last arc is refused, as length_to refuses it.
        let past = crate::Sample {
            arc: 3,
            ..samples[0]
        };
        assert!(c.lengths_at(&[past]).is_err());
    }

    #[test]
    fn even_ts_cut_an_arc_into_pieces_of_one_length() {
        // A cubic Bézier that runs slowly at its start and fast at its end: uneven in t.
        let c = curve(
            CurveKind::Bezier3,
            &[(0.0, 0.0), (10.0, 5.0), (20.0, 300.0), (600.0, 400.0)],
        );
        for count in [2, 3, 11, 101] {
            let ts = super::even_ts(&c, 0, count);
            assert_eq!(ts.len(), count);
            assert_eq!((ts[0], ts[count - 1]), (0.0, 1.0));
            let total = c.length();
            for (k, &t) in ts.iter().enumerate() {
                let want = total * k as f64 / (count - 1) as f64;
                let got = c.length_to(0, t).unwrap();
                assert!(
                    (got - want).abs() <= 1e-11 * total,
                    "{count}: k = {k}, t = {t}: {got} vs {want}"
                );
            }
            assert!(ts.windows(2).all(|w| w[0] < w[1]), "{ts:?}");
        }
    }

    #[test]
    fn even_ts_pass_a_cusp_and_a_point_that_does_not_move() {
        let cusp = curve(
            CurveKind::Bezier3,
            &[(0.0, 0.0), (300.0, 300.0), (0.0, 300.0), (300.0, 0.0)],
        );
        let ts = super::even_ts(&cusp, 0, 5);
        // Symmetric: the middle one is the cusp at ½.
        assert!((ts[2] - 0.5).abs() < 1e-9, "{ts:?}");
        let still = curve(CurveKind::Bezier2, &[(5.0, 5.0), (5.0, 5.0), (5.0, 5.0)]);
        assert_eq!(
            super::even_ts(&still, 0, 5),
            vec![0.0, 0.25, 0.5, 0.75, 1.0]
        );
    }
}
