//! Error-free transformations and double-double numbers with a separate exponent.
//!
//! Only a handful of operations per evaluated `t` use these (the Bézier
//! factor `(1 − t)^n`), so they are written for clarity, without FMA: the
//! build does not assume a CPU with fused multiply-add, and software FMA is slow.
//!
//! Sources: T. J. Dekker, "A floating-point technique for extending the
//! available precision", Numer. Math. 18 (1971); D. E. Knuth, TAOCP vol. 2,
//! §4.2.2 (`Fast2Sum`).

/// 2^27 + 1, Dekker's splitting constant for binary64.
const SPLITTER: f64 = 134_217_729.0;

/// `a + b = s + e` exactly, when `|a| ≥ |b|` or `a == 0` (`Fast2Sum`).
fn fast_two_sum(a: f64, b: f64) -> (f64, f64) {
    let s = a + b;
    (s, b - (s - a))
}

/// Splits `a` into two halves of 26 bits each (valid for |a| < 2^996).
fn split(a: f64) -> (f64, f64) {
    let c = SPLITTER * a;
    let hi = c - (c - a);
    (hi, a - hi)
}

/// `a · b = p + e` exactly, barring underflow (Dekker's `TwoProduct`).
pub(crate) fn two_prod(a: f64, b: f64) -> (f64, f64) {
    let p = a * b;
    let (ah, al) = split(a);
    let (bh, bl) = split(b);
    let e = ((ah * bh - p) + ah * bl + al * bh) + al * bl;
    (p, e)
}

/// `2^e` for `e` in the normal range [−1022, 1023].
fn pow2(e: i64) -> f64 {
    debug_assert!((-1022..=1023).contains(&e), "pow2 exponent {e}");
    f64::from_bits(((e + 1023) as u64) << 52)
}

/// `x · 2^e`, in steps that are exact except for a final underflow or overflow.
pub(crate) fn ldexp(mut x: f64, mut e: i64) -> f64 {
    while e > 1000 {
        x *= pow2(1000);
        e -= 1000;
        if x.is_infinite() {
            return x;
        }
    }
    while e < -1000 {
        x *= pow2(-1000);
        e += 1000;
        if x == 0.0 {
            return x;
        }
    }
    x * pow2(e)
}

/// The exponent `k` with `x = m · 2^k`, `m` in [0.5, 1); 0 for zero or non-finite `x`.
pub(crate) fn exponent(x: f64) -> i64 {
    if x == 0.0 || !x.is_finite() {
        return 0;
    }
    let bits = x.to_bits();
    let field = ((bits >> 52) & 0x7ff) as i64;
    if field == 0 {
        // Subnormal: scale into the normal range first (exact).
        return exponent(x * pow2(64)) - 64;
    }
    field - 1022
}

/// A number `(hi + lo) · 2^exp` with `|lo| ≤ ulp(hi)/2` and `hi` in [0.5, 1)
/// (or zero): about 106 bits of precision and an exponent range that does
/// not underflow, as `(1 − t)^2000` needs.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct ScaledDd {
    pub(crate) hi: f64,
    pub(crate) lo: f64,
    pub(crate) exp: i64,
}

impl ScaledDd {
    /// The value one.
    pub(crate) const ONE: Self = Self {
        hi: 0.5,
        lo: 0.0,
        exp: 1,
    };

    /// `hi + lo`, normalised (requires `|lo| ≤ ulp(hi)`-ish, as produced by a `two_*`).
    fn normalized(hi: f64, lo: f64, exp: i64) -> Self {
        // Fast paths: products of two normalised numbers land in [0.25, 1).
        if (0.5..1.0).contains(&hi) {
            return Self { hi, lo, exp };
        }
        if (0.25..0.5).contains(&hi) {
            return Self {
                hi: hi * 2.0,
                lo: lo * 2.0,
                exp: exp - 1,
            };
        }
        if hi == 0.0 {
            return Self {
                hi: 0.0,
                lo: 0.0,
                exp: 0,
            };
        }
        let k = exponent(hi);
        Self {
            hi: ldexp(hi, -k),
            lo: ldexp(lo, -k),
            exp: exp + k,
        }
    }

    /// The double-double product (relative error below 2^-100).
    pub(crate) fn mul(self, rhs: Self) -> Self {
        let (p, e) = two_prod(self.hi, rhs.hi);
        let e = e + (self.hi * rhs.lo + self.lo * rhs.hi);
        let (hi, lo) = fast_two_sum(p, e);
        Self::normalized(hi, lo, self.exp + rhs.exp)
    }

    /// `self^n` by binary powering.
    pub(crate) fn powi(self, mut n: u64) -> Self {
        let mut base = self;
        let mut acc = Self::ONE;
        while n > 0 {
            if n & 1 == 1 {
                acc = acc.mul(base);
            }
            n >>= 1;
            if n > 0 {
                base = base.mul(base);
            }
        }
        acc
    }

    /// `1 / (1 + s + s_lo)` for `s` in [0, 1] and a tiny `s_lo`, to double-double accuracy.
    pub(crate) fn recip_one_plus(s: f64, s_lo: f64) -> Self {
        let (a_hi, a_lo) = fast_two_sum(1.0, s);
        let (a_hi, a_lo) = fast_two_sum(a_hi, a_lo + s_lo);
        let y0 = 1.0 / a_hi;
        // Residual r = 1 − y0·a; 1 − p is exact because p is within an ulp of 1.
        let (p, e) = two_prod(y0, a_hi);
        let r = ((1.0 - p) - e) - y0 * a_lo;
        let (hi, lo) = fast_two_sum(y0, r * y0);
        Self::normalized(hi, lo, 0)
    }

    /// `self · x` rounded to one double and scaled by `2^extra`.
    pub(crate) fn scale(self, x: f64, extra: i64) -> f64 {
        ldexp(x * self.hi + x * self.lo, self.exp + extra)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fast_two_sum_and_two_prod_are_exact_on_known_cases() {
        let (s, e) = fast_two_sum(1.0, 1e-20);
        assert_eq!((s, e), (1.0, 1e-20), "1 + 1e-20 splits into {s} and {e}");
        let a = 1.0 + f64::EPSILON;
        let (p, e) = two_prod(a, a);
        // (1 + ε)² = 1 + 2ε + ε²: the product rounds off ε², which is the error.
        assert_eq!(p, 1.0 + 2.0 * f64::EPSILON, "product {p}");
        assert_eq!(e, f64::EPSILON * f64::EPSILON, "error term {e}");
    }

    #[test]
    fn ldexp_and_exponent_cover_the_whole_range() {
        assert_eq!(ldexp(1.0, -1074), f64::from_bits(1), "smallest subnormal");
        assert_eq!(ldexp(0.75, 1024), 1.5 * 2f64.powi(1023), "0.75 · 2^1024");
        assert_eq!(ldexp(1.0, -2000), 0.0, "2^-2000 underflows to zero");
        assert_eq!(
            exponent(f64::from_bits(1)),
            -1073,
            "2^-1074 = 0.5 · 2^-1073"
        );
        assert_eq!(exponent(0.75), 0, "0.75 = 0.75 · 2^0");
        assert_eq!(exponent(3.0), 2, "3 = 0.75 · 2^2");
    }

    #[test]
    fn powers_of_one_half_do_not_underflow() {
        let half = ScaledDd::recip_one_plus(1.0, 0.0);
        let p = half.powi(2000);
        assert_eq!((p.hi, p.lo, p.exp), (0.5, 0.0, -1999), "2^-2000 is {p:?}");
    }

    #[test]
    fn recip_one_plus_is_accurate_to_double_double() {
        // 1 + 0.375 is exact, so the residual of 8/11 can be checked directly.
        let r = ScaledDd::recip_one_plus(0.375, 0.0);
        let (y, ylo) = (ldexp(r.hi, r.exp), ldexp(r.lo, r.exp));
        let (p, e) = two_prod(1.375, y);
        let res = (p - 1.0) + e + 1.375 * ylo;
        assert!(res.abs() < 1e-30, "residual {res:e}");
        // 1 + 1e-17 is not a double; the low part must still carry it.
        let r = ScaledDd::recip_one_plus(1e-17, 0.0);
        let (y, ylo) = (ldexp(r.hi, r.exp), ldexp(r.lo, r.exp));
        let diff = (y - 1.0) + ylo;
        assert!((diff + 1e-17).abs() < 1e-32, "1/(1 + 1e-17) - 1 = {diff:e}");
    }
}
