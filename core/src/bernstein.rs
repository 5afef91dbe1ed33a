//! Bernstein polynomials of any degree, evaluated in O(n) without overflow.
//!
//! The Bernstein form `Σ C(n,i) (1−t)^(n−i) t^i P_i` is evaluated as
//! `(1 − t)^n · Σ C(n,i) s^i P_i` with `s = t/(1 − t)`, by Horner's rule in `s`
//! (W. Schumaker and W. Volk, "Efficient evaluation of multivariate polynomials",
//! CAGD 3 (1986)). For `t > 1/2` the mirrored form is used (points reversed,
//! `s = (1 − t)/t`), so that always `s ≤ 1`.
//!
//! Three details make it accurate at degree 2000 and beyond:
//!
//! - The binomials never appear: the Horner step is `q ← P_i + s·r_i·q` with
//!   the ratio `r_i = (n − i)/(i + 1) = C(n,i+1)/C(n,i)`. The rounding of
//!   the ratios is undone once per curve by adjusting the coefficients.
//! - The partial sums grow like `(1 + s)^n` (2^2000 at `t = 1/2`), so they are
//!   rescaled by an exact power of two whenever they get large, and the factor
//!   `(1 − t)^n` is a double-double with its own exponent ([`ScaledDd`]).
//! - Forming `1 − t` and `s` in floating point rounds, and a relative error δ in
//!   `s` becomes `n·δ` in `s^n` (and in `(1 − t)^n`), which at degree 2000
//!   alone would exceed 1e-13. So `s` is formed as a double-double
//!   `s_hi + s_lo` with error-free transformations, Horner runs in `s_hi` and
//!   carries the first-order term of `s_lo` alongside (in the spirit of the
//!   compensated Horner scheme of Graillat, Langlois and Louvet, "Algorithms
//!   for accurate, validated and fast polynomial evaluation", 2009, keeping
//!   only the term that matters here), and the factor is
//!   `(1/(1 + s_hi + s_lo))^n` in double-double. What remains is the rounding
//!   of Horner's rule with non-negative weights, a few ulps of the largest
//!   coordinate, growing like √n rather than n.

use crate::dd::{two_prod, ScaledDd};

/// How many `t` values one pass of the Horner kernel evaluates side by side.
pub(crate) const LANES: usize = 4;

/// Horner steps between two checks for growth. One step grows a partial
/// sum by at most `1 + s·n ≤ 2^14` (n < 10 000, s ≤ 1), so 16 steps stay
/// far from overflow after the last check.
const CHUNK: usize = 16;

/// The partial sums are rescaled once they exceed 2^`SHIFT`.
const SHIFT: i64 = 512;

/// How `t` is mapped to the Horner variable `s`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Split {
    /// Whether the mirrored form (reversed points, `s = (1 − t)/t`) is used.
    pub(crate) mirrored: bool,
    /// The Horner variable, in [0, 1]: `t/(1 − t)` (or `(1 − t)/t`) nudged up
    /// by a relative 2^-40 (see [`Split::new`]).
    pub(crate) s: f64,
    /// The rest: `s + s_lo` is `t/(1 − t)` (or `(1 − t)/t`) to about 2^-100.
    pub(crate) s_lo: f64,
}

impl Split {
    /// The split of a `t` in [0, 1].
    ///
    /// The Horner variable is nudged by a relative 2^-40, and the nudge goes
    /// into `s_lo`, which the kernel carries to first order (the second-order
    /// remainder is below (n·2^-40)², negligible). Without it, an `s` just
    /// off a short binary fraction (`t = 1/3` gives `s = 0.5 − 2^-54`) makes
    /// every product `s·r_i` round the same way, and that bias adds up to
    /// about `n·ε/3` at degree n; the nudged `s` rounds at random.
    pub(crate) fn new(t: f64) -> Self {
        let (mirrored, s, s_lo) = if t <= 0.5 {
            // u = 1 − t rounds; u_lo is its exact error (Fast2Sum, as 1 ≥ t).
            let u = 1.0 - t;
            let u_lo = -t - (u - 1.0);
            let s = t / u;
            // t − s·u exactly (t − p is exact: p is within an ulp of t), then − s·u_lo.
            let (p, e) = two_prod(s, u);
            (false, s, (((t - p) - e) - s * u_lo) / u)
        } else {
            // w = 1 − t is exact for t ≥ 1/2 (Sterbenz).
            let w = 1.0 - t;
            let s = w / t;
            let (p, e) = two_prod(s, t);
            (true, s, ((w - p) - e) / t)
        };
        let nudged = s + s * NUDGE;
        // s − nudged is exact (Sterbenz).
        Self {
            mirrored,
            s: nudged,
            s_lo: (s - nudged) + s_lo,
        }
    }

    /// `t/(1 − t)` (or `(1 − t)/t`) rounded to one double.
    fn plain(self) -> f64 {
        self.s + self.s_lo
    }

    /// The factor `(1/(1 + s + s_lo))^n`, which is `(1 − t)^n` (or `t^n` mirrored).
    pub(crate) fn factor(self, n: usize) -> ScaledDd {
        ScaledDd::recip_one_plus(self.s, self.s_lo).powi(n as u64)
    }
}

/// The relative nudge of the Horner variable, 2^-40.
const NUDGE: f64 = 1.0 / (1u64 << 40) as f64;

/// The ratios `r_i = (n − i)/(i + 1)` for `i = 0..n`, rounded.
pub(crate) fn ratios(n: usize) -> Vec<f64> {
    (0..n).map(|i| (n - i) as f64 / (i + 1) as f64).collect()
}

/// The relative errors `η_i` that the rounded ratios leave in the binomials:
/// Horner with rounded `r_k` forms `Π_{k<i} r_k = C(n,i)·(1 − η_i)` to first
/// order, so coefficients multiplied by `1 + η_i` (once per curve) come out
/// right. Each `r_k`'s error is exact: `(n − k) − r_k·(k + 1)` by Dekker's
/// product (`n − k − p` is exact, `p` being within an ulp of `n − k`).
pub(crate) fn binomial_fix(n: usize) -> Vec<f64> {
    let mut eta = Vec::with_capacity(n + 1);
    let mut acc = 0.0;
    eta.push(acc);
    for (k, r) in ratios(n).into_iter().enumerate() {
        let (num, den) = ((n - k) as f64, (k + 1) as f64);
        let (p, e) = two_prod(r, den);
        let err = ((num - p) - e) / den;
        acc += err / r;
        eta.push(acc);
    }
    eta
}

/// Horner sums `Σ C(n,i) s^i (x_i, y_i)` for `LANES` splits at once.
///
/// `xs`, `ys` hold the `n + 1` coefficients in index order, already
/// multiplied by `1 + η_i` of [`binomial_fix`], and `r` the ratios of
/// [`ratios`]. Each lane's result is `(x, y) · 2^exp`.
///
/// The step is `q ← P_j + c·q` with `c = s·r_j`, and alongside it
/// `d ← c·(d + q)`, which sums `s·dq/ds`; the final `q + (s_lo/s)·d` is the
/// sum at `s + s_lo` to first order. That costs two flops per coordinate
/// and step and restores the precision that the nudge of [`Split::new`] and
/// the rounding of `s` took.
pub(crate) fn horner_lanes(
    xs: &[f64],
    ys: &[f64],
    r: &[f64],
    splits: &[Split; LANES],
) -> [(f64, f64, i64); LANES] {
    let n = xs.len() - 1;
    debug_assert!(ys.len() == n + 1 && r.len() == n, "horner sizes");
    let s = splits.map(|sp| sp.s);
    let mut qx = [xs[n]; LANES];
    let mut qy = [ys[n]; LANES];
    let mut dx = [0.0; LANES];
    let mut dy = [0.0; LANES];
    // Scale of the coefficients still to be added, 2^-exp.
    let mut sc = [1.0; LANES];
    let mut exp = [0i64; LANES];
    let big = 2f64.powi(SHIFT as i32);
    let small = 2f64.powi(-SHIFT as i32);
    let mut end = n;
    while end > 0 {
        let start = end.saturating_sub(CHUNK);
        for j in (start..end).rev() {
            let (px, py, rj) = (xs[j], ys[j], r[j]);
            for l in 0..LANES {
                let c = s[l] * rj;
                dx[l] = c * (dx[l] + qx[l]);
                dy[l] = c * (dy[l] + qy[l]);
                qx[l] = px * sc[l] + c * qx[l];
                qy[l] = py * sc[l] + c * qy[l];
            }
        }
        end = start;
        for l in 0..LANES {
            if qx[l].abs().max(qy[l].abs()) > big {
                qx[l] *= small;
                qy[l] *= small;
                dx[l] *= small;
                dy[l] *= small;
                exp[l] += SHIFT;
                // After two rescales the sums exceed 2^1024 while coordinates
                // stay below 2^50 (MAX_COORDINATE), and they only grow from
                // here (the c_i increase along the loop): the remaining
                // coefficients no longer change a bit, and dropping them
                // avoids slow subnormal arithmetic.
                sc[l] = if exp[l] >= 2 * SHIFT {
                    0.0
                } else {
                    sc[l] * small
                };
            }
        }
    }
    let mut out = [(0.0, 0.0, 0); LANES];
    for l in 0..LANES {
        let delta = if s[l] == 0.0 {
            0.0
        } else {
            splits[l].s_lo / s[l]
        };
        out[l] = (qx[l] + delta * dx[l], qy[l] + delta * dy[l], exp[l]);
    }
    out
}

/// Values of the `n + 1` Bernstein polynomials of degree `n` at `t` in [0, 1].
///
/// `b_i(t) = C(n,i) (1 − t)^(n−i) t^i`, computed by the recurrence
/// `b_(i+1) = b_i · s · r_i` from `b_0 = (1 − t)^n` with the same split as
/// the curve evaluation, and an exponent kept aside, so that no weight
/// overflows and tiny ones underflow to zero only at the end.
pub(crate) fn bernstein_weights(n: usize, t: f64) -> Vec<f64> {
    let split = Split::new(t);
    let s = split.plain();
    let f = ScaledDd::recip_one_plus(s, 0.0).powi(n as u64);
    let mut w = Vec::with_capacity(n + 1);
    let mut m = f.hi + f.lo;
    let mut e = f.exp;
    let big = 2f64.powi(SHIFT as i32);
    let small = 2f64.powi(-SHIFT as i32);
    w.push(crate::dd::ldexp(m, e));
    for i in 0..n {
        m *= s * ((n - i) as f64 / (i + 1) as f64);
        if m > big {
            m *= small;
            e += SHIFT;
        } else if m != 0.0 && m < small {
            m *= big;
            e -= SHIFT;
        }
        w.push(crate::dd::ldexp(m, e));
    }
    if split.mirrored {
        w.reverse();
    }
    w
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn weights_of_degree_three_match_the_closed_form() {
        let t: f64 = 0.3;
        let u = 1.0 - t;
        let want = [u * u * u, 3.0 * t * u * u, 3.0 * t * t * u, t * t * t];
        let got = bernstein_weights(3, t);
        for (g, w) in got.iter().zip(want) {
            assert!((g - w).abs() < 4e-16, "weights {got:?} want {want:?}");
        }
    }

    #[test]
    fn weights_sum_to_one_at_high_degree() {
        for &t in &[0.0, 1e-300, 0.1, 0.5, 0.7, 1.0 - 1e-16, 1.0] {
            let w = bernstein_weights(2000, t);
            let sum: f64 = w.iter().sum();
            assert!((sum - 1.0).abs() < 1e-13, "t = {t}: sum {sum}");
            assert!(w.iter().all(|&x| x >= 0.0), "t = {t}: a negative weight");
        }
    }

    #[test]
    fn central_weight_of_degree_2000_is_right() {
        // C(2000, 1000) / 2^2000 ≈ 0.017839 (Stirling: 1/sqrt(π·1000) · (1 − 1/8000)).
        let w = bernstein_weights(2000, 0.5)[1000];
        let approx = (1.0 / (std::f64::consts::PI * 1000.0)).sqrt() * (1.0 - 1.0 / 8000.0);
        assert!(
            (w - approx).abs() < 1e-8,
            "b_1000(1/2) = {w}, about {approx}"
        );
    }

    #[test]
    fn horner_scales_instead_of_overflowing() {
        let n = 2000;
        let ones: Vec<f64> = binomial_fix(n).iter().map(|e| 1.0 + e).collect();
        let r = ratios(n);
        let splits = [0.5, 1.0 / 3.0, 0.0, 1e-310].map(Split::new);
        let out = horner_lanes(&ones, &ones, &r, &splits);
        // Σ C(n,i) = 2^n at s = 1.
        let (x, _, e) = out[0];
        let log2 = x.log2() + e as f64;
        assert!((log2 - 2000.0).abs() < 1e-9, "log2 of the sum is {log2}");
        assert_eq!(out[2], (1.0, 1.0, 0), "s = 0 leaves the first coefficient");
    }
}
