//! Kochanek–Bartels (TCB) splines: cubic arcs through the placed points whose tangents at
//! each point are shaped by a tension T, a bias B and a continuity C.
//!
//! A curve of `n + 1 ≥ 2` points `P_0 … P_n` has `n` arcs and runs through every point.
//! Arc i is the Hermite cubic from `P_i` to `P_(i+1)` in its own `t ∈ [0, 1]`:
//! `C_i(t) = F1(t)·P_i + F2(t)·P_(i+1) + F3(t)·d_i^out + F4(t)·d_(i+1)^in`
//! (`F1 … F4` as in [`crate::hermite`]), with the outgoing (source) tangent of `P_i`
//!
//! `d_i^out = (1−T)(1+B)(1+C)/2 · (P_i − P_(i−1)) + (1−T)(1−B)(1−C)/2 · (P_(i+1) − P_i)`
//!
//! and the incoming (destination) tangent of `P_i`
//!
//! `d_i^in = (1−T)(1+B)(1−C)/2 · (P_i − P_(i−1)) + (1−T)(1−B)(1+C)/2 · (P_(i+1) − P_i)`
//!
//! (Kochanek and Bartels, "Interpolating splines with local tension, continuity, and bias
//! control", SIGGRAPH 1984, eqs. 9 and 10, uniform parameter: no adjustment for uneven
//! key spacing). T, B, C are each in [−1, 1] and hold for the whole curve.
//!
//! - **T = B = C = 0** is the uniform Catmull-Rom curve: both tangents are
//!   `(P_(i+1) − P_(i−1))/2`. B = C = 0 is the cardinal spline of tension τ = T, so T is
//!   the same number as Catmull-Rom's τ (and has the same key in a file).
//! - **Ends**: as for Catmull-Rom (see `catmull_rom`), the missing neighbour is a phantom
//!   point mirrored through the end, `P_(−1) = 2P_0 − P_1` and `P_(n+1) = 2P_n − P_(n−1)`;
//!   then `P_0 − P_(−1) = P_1 − P_0` and the end tangents are `(1−T)(1+B·C)` times the
//!   end chord. A moved point reshapes at most four arcs.
//! - **Joins**: `d_i^out − d_i^in = (1−T)·C·[(1+B)(P_i − P_(i−1)) − (1−B)(P_(i+1) − P_i)]`,
//!   so for C ≠ 0 the arcs meet with different tangents (C⁰, a corner, or G¹ where the two
//!   happen to point the same way); C = 0 makes them equal, C¹.
//! - **Repeated points**: nothing is divided by, so two consecutive points at the same
//!   place are accepted (the arc between them is a small loop, or a point where its tangents
//!   vanish), unlike Catmull-Rom, whose knot intervals would divide by their distance.

use crate::catmull_rom::{parse_setting, CatmullRomArc};
use crate::checked::signed_unit;
use crate::{Error, Point, Quoted, Result, Tension};

signed_unit! {
    /// The bias B of a Kochanek–Bartels curve: a number from −1 to 1. B > 0 tilts each tangent
    /// toward the chord from the previous point ("overshoot"), B < 0 toward the next
    /// ("undershoot").
    Bias, BadBias, "bias",
    "The least bias, −1.",
    "The most bias, 1.",
    "The default, 0: both chords weigh the same."
}

signed_unit! {
    /// The continuity C of a Kochanek–Bartels curve (not the measured
    /// [`Continuity`](crate::Continuity) of a join): a number from −1 to 1. C = 0 keeps the
    /// incoming and outgoing tangents equal (C¹ joins); C ≠ 0 makes them differ, a corner at
    /// each point (C < 0 sharp corners pointing inward, C > 0 outward).
    KbContinuity, BadContinuity, "continuity",
    "The least continuity, −1.",
    "The most continuity, 1.",
    "The default, 0: C¹ joins."
}

/// The settings of a Kochanek–Bartels curve: tension, bias and continuity, for the whole
/// curve. The default (all 0) is the uniform Catmull-Rom curve.
#[derive(Debug, Clone, Copy, PartialEq, Default, serde::Serialize, serde::Deserialize)]
pub struct KochanekBartels {
    /// T: 0 Catmull-Rom (the default), 1 zero tangents; the same as Catmull-Rom's τ.
    pub tension: Tension,
    /// B: 0 (the default) weighs both chords alike.
    pub bias: Bias,
    /// C: 0 (the default) smooth joins, ≠ 0 corners.
    pub continuity: KbContinuity,
}

impl KochanekBartels {
    /// The metadata key of T in a project file (`# tension: 0`), the same as Catmull-Rom's τ.
    pub const TENSION_KEY: &'static str = crate::CatmullRom::TENSION_KEY;
    /// The metadata key of B in a project file (`# bias: 0`).
    pub const BIAS_KEY: &'static str = "bias";
    /// The metadata key of C in a project file (`# continuity: 0`).
    pub const CONTINUITY_KEY: &'static str = "continuity";

    /// The settings named by a project's metadata (`tension`, `bias`, `continuity`, keys in
    /// any case); what is not named takes its default. The first line of each key counts.
    ///
    /// # Errors
    /// [`Error::BadTension`], [`Error::BadBias`], [`Error::BadContinuity`] for a value that
    /// is not a number from −1 to 1.
    pub fn from_metadata(metadata: &[(String, String)]) -> Result<Self> {
        let mut settings = Self::default();
        let find = |key: &str| {
            metadata
                .iter()
                .find(|(k, _)| k.eq_ignore_ascii_case(key))
                .map(|(_, v)| v.as_str())
        };
        if let Some(value) = find(Self::TENSION_KEY) {
            settings.tension = parse_setting(value)
                .and_then(|t| Tension::new(t).ok())
                .ok_or_else(|| Error::BadTension(Quoted::new(value)))?;
        }
        if let Some(value) = find(Self::BIAS_KEY) {
            settings.bias = parse_setting(value)
                .and_then(|b| Bias::new(b).ok())
                .ok_or_else(|| Error::BadBias(Quoted::new(value)))?;
        }
        if let Some(value) = find(Self::CONTINUITY_KEY) {
            settings.continuity = parse_setting(value)
                .and_then(|c| KbContinuity::new(c).ok())
                .ok_or_else(|| Error::BadContinuity(Quoted::new(value)))?;
        }
        Ok(settings)
    }

    /// The metadata lines of these settings, as a project file writes them: `tension`,
    /// `bias` then `continuity`, numbers in the shortest form that reads back.
    pub fn metadata(self) -> [(String, String); 3] {
        [
            (Self::TENSION_KEY.to_owned(), self.tension.get().to_string()),
            (Self::BIAS_KEY.to_owned(), self.bias.get().to_string()),
            (
                Self::CONTINUITY_KEY.to_owned(),
                self.continuity.get().to_string(),
            ),
        ]
    }

    /// The factors of the two chords in the tangents at a point: `[out, in]`, each
    /// `[a, b]` with `d = a·(P_i − P_(i−1)) + b·(P_(i+1) − P_i)`.
    fn factors(self) -> [[f64; 2]; 2] {
        let s = (1.0 - self.tension.get()) * 0.5;
        let (b, c) = (self.bias.get(), self.continuity.get());
        [
            [s * (1.0 + b) * (1.0 + c), s * (1.0 - b) * (1.0 - c)],
            [s * (1.0 + b) * (1.0 - c), s * (1.0 - b) * (1.0 + c)],
        ]
    }
}

/// The arcs of the placed points `P_0 … P_n` (at least two) with `settings`: arc i from
/// `P_i` to `P_(i+1)`, the end tangents from the phantom points `2P_0 − P_1` and
/// `2P_n − P_(n−1)`. Each is a [`CatmullRomArc`]: the same Hermite arc of four controls,
/// with other tangent weights.
pub(crate) fn arcs(placed: &[Point], settings: KochanekBartels) -> Vec<CatmullRomArc> {
    let n = placed.len() - 1;
    let point = |i: isize| -> Point {
        if i < 0 {
            placed[0] + (placed[0] - placed[1])
        } else if i as usize > n {
            placed[n] + (placed[n] - placed[n - 1])
        } else {
            placed[i as usize]
        }
    };
    let [[ao, bo], [ai, bi]] = settings.factors();
    // d_out(P1) = ao·(P1 − P0) + bo·(P2 − P1), d_in(P2) = ai·(P2 − P1) + bi·(P3 − P2), as
    // weights of P0 … P3 (each row sums to 0).
    let weights = [[-ao, ao - bo, bo, 0.0], [0.0, -ai, ai - bi, bi]];
    (0..n)
        .map(|i| {
            let j = i as isize;
            let controls = [point(j - 1), point(j), point(j + 1), point(j + 2)];
            let [p0, p1, p2, p3] = controls;
            let out = (p1 - p0) * ao + (p2 - p1) * bo;
            let inc = (p2 - p1) * ai + (p3 - p2) * bi;
            CatmullRomArc::from_tangents(controls, [i == 0, i + 1 == n], [out, inc], weights)
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn p(x: f64, y: f64) -> Point {
        Point::new(x, y)
    }

    fn kb(t: f64, b: f64, c: f64) -> KochanekBartels {
        KochanekBartels {
            tension: Tension::new(t).unwrap(),
            bias: Bias::new(b).unwrap(),
            continuity: KbContinuity::new(c).unwrap(),
        }
    }

    #[test]
    fn settings_are_checked_from_minus_one_to_one() {
        assert!(Bias::new(-1.0).is_ok(), "−1");
        assert!(Bias::new(1.0).is_ok(), "1");
        assert_eq!(
            Bias::new(1.5),
            Err(Error::BadBias(Quoted::new("1.5"))),
            "1.5"
        );
        assert!(Bias::new(f64::NAN).is_err(), "NaN");
        assert_eq!(
            KbContinuity::new(-1.01),
            Err(Error::BadContinuity(Quoted::new("-1.01"))),
            "−1.01"
        );
        assert!(KbContinuity::new(f64::INFINITY).is_err(), "inf");
        assert_eq!(
            KbContinuity::new(-0.0).map(|c| c.get().to_bits()),
            Ok(0),
            "−0 is 0"
        );
        let json = serde_json::to_string(&KochanekBartels::default()).unwrap();
        assert_eq!(
            json, r#"{"tension":0.0,"bias":0.0,"continuity":0.0}"#,
            "defaults"
        );
        assert!(
            serde_json::from_str::<KbContinuity>("2").is_err(),
            "JSON is checked"
        );
    }

    #[test]
    fn metadata_reads_what_it_writes() {
        let settings = kb(0.25, -0.5, 0.75);
        let metadata = settings.metadata().to_vec();
        assert_eq!(
            KochanekBartels::from_metadata(&metadata),
            Ok(settings),
            "{metadata:?}"
        );
        let comma = vec![("Bias".to_owned(), "-0,5".to_owned())];
        assert_eq!(
            KochanekBartels::from_metadata(&comma).map(|s| s.bias.get()),
            Ok(-0.5),
            "decimal comma, key in any case"
        );
        let bad = vec![("continuity".to_owned(), "2".to_owned())];
        assert_eq!(
            KochanekBartels::from_metadata(&bad),
            Err(Error::BadContinuity(Quoted::new("2"))),
            "out of range"
        );
        let text = vec![("bias".to_owned(), "left".to_owned())];
        assert_eq!(
            KochanekBartels::from_metadata(&text),
            Err(Error::BadBias(Quoted::new("left"))),
            "text"
        );
        assert_eq!(
            KochanekBartels::from_metadata(&[]),
            Ok(KochanekBartels::default()),
            "none"
        );
    }

    #[test]
    fn zero_settings_give_the_catmull_rom_tangents() {
        let placed = [p(0.0, 0.0), p(1.0, 2.0), p(4.0, 2.0), p(5.0, -1.0)];
        let arcs = arcs(&placed, KochanekBartels::default());
        assert_eq!(arcs.len(), 3, "n + 1 points, n arcs");
        let inner = arcs[1].hermite;
        assert_eq!(inner.v0, (placed[2] - placed[0]) * 0.5, "T1");
        assert_eq!(inner.v1, (placed[3] - placed[1]) * 0.5, "T2");
        assert_eq!(arcs[0].hermite.v0, placed[1] - placed[0], "the first chord");
    }

    #[test]
    fn continuity_splits_the_tangents_at_a_point() {
        let placed = [p(0.0, 0.0), p(1.0, 2.0), p(4.0, 2.0), p(5.0, -1.0)];
        let arcs = arcs(&placed, kb(0.2, 0.3, -0.6));
        // At P1: d_in ends arc 0, d_out starts arc 1.
        let (d_in, d_out) = (arcs[0].hermite.v1, arcs[1].hermite.v0);
        let (a, b) = (placed[1] - placed[0], placed[2] - placed[1]);
        let jump = (a * 1.3 - b * 0.7) * (0.8 * -0.6);
        let got = d_out - d_in;
        assert!(
            (got.x - jump.x).abs() < 1e-14 && (got.y - jump.y).abs() < 1e-14,
            "{got:?} vs {jump:?}"
        );
        for (i, arc) in arcs.iter().enumerate() {
            for u in [0.0, 0.4, 1.0] {
                let w = arc.placed_weights(u);
                let q = arc.power().eval(u);
                let (mut x, mut y) = (0.0, 0.0);
                for (wk, k) in w.iter().zip(arc.weighted(i)) {
                    x += wk * placed[k].x;
                    y += wk * placed[k].y;
                }
                assert!(
                    (q.x - x).abs() < 1e-13 && (q.y - y).abs() < 1e-13,
                    "arc {i} u {u}: {q:?} vs ({x}, {y})"
                );
                let sum: f64 = w.iter().sum();
                assert!((sum - 1.0).abs() < 1e-14, "arc {i} u {u}: {w:?}");
            }
        }
    }
}
