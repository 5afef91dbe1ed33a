//! Catmull-Rom and cardinal splines: cubic arcs through the placed points, each
//! shaped by its two neighbours.
//!
//! A curve of `n + 1 ≥ 2` points `P_0 … P_n` has `n` arcs and runs through every
//! point: arc i goes from `P_i` to `P_(i+1)` and depends on `P_(i−1) … P_(i+2)`.
//! At the ends the missing neighbour is a phantom point mirrored through the end,
//! `P_(−1) = 2P_0 − P_1` and `P_(n+1) = 2P_n − P_(n−1)`, made of points the arc
//! already uses. So a moved point reshapes at most four arcs: the locality a
//! natural spline lacks.
//!
//! Each arc is a Hermite cubic in its own parameter `t ∈ [0, 1]`:
//! `C_i(t) = F1(t)·P_i + F2(t)·P_(i+1) + F3(t)·(1 − τ)·h_i·m_i + F4(t)·(1 − τ)·h_i·m_(i+1)`
//! (`F1 … F4` as in [`crate::hermite`]), with the tangents below.
//!
//! **Parametrisation α** (Barry and Goldman 1988; Yuksel, Schaefer and Keyser
//! 2011). The knots are `u_(i+1) = u_i + h_i`, `h_i = |P_(i+1) − P_i|^α`:
//! α = 0 uniform (every `h_i = 1`), α = ½ centripetal, α = 1 chordal. The tangent
//! in the knot parameter is
//!
//! `m_i = (P_i − P_(i−1))/h_(i−1) − (P_(i+1) − P_(i−1))/(h_(i−1) + h_i) + (P_(i+1) − P_i)/h_i`,
//!
//! the derivative of the Barry–Goldman pyramid at `u_i`; arc i uses the vectors
//! `h_i·m_i` and `h_i·m_(i+1)` (the derivative with respect to its own t). For
//! α = 0 this is `m_i = (P_(i+1) − P_(i−1))/2`, the classic Catmull-Rom tangent.
//! At an end the phantom point makes `h_(−1) = h_0`, and `h_0·m_0 = P_1 − P_0`:
//! the end tangent is the first chord, for every α.
//!
//! **A zero-length segment** (two consecutive points at the same place) is refused
//! with [`Error::ZeroSegment`], for every α: its knot interval would be divided
//! by (and for α = 0 the arc would be a point). Distinct consecutive points make
//! every `h_i > 0`, the phantom ones included.
//!
//! **Tension τ** (the cardinal spline) scales both tangent vectors by `1 − τ`:
//! τ = 0 is Catmull-Rom, τ = 1 gives zero tangents (the arcs are straight
//! segments traced with ease-in and ease-out), τ < 0 gives longer tangents and
//! a looser curve. The tangent at a point is the same for the arc that ends
//! there and the one that starts there (for α > 0 up to the ratio of the knot
//! intervals `h_(i−1)` and `h_i`, which is the derivative with respect to each
//! arc's own t): the curve is C¹ in the knot parameter for any α and τ, and G¹
//! as drawn.
//!
//! Centripetal (α = ½) arcs have no cusp and no self-intersection (Yuksel et
//! al. 2011); uniform arcs can form both where points are unevenly spaced.

use crate::checked::{checked_number, signed_unit};
use crate::cubic::PowerCubic;
use crate::hermite::HermiteArc;
use crate::{Error, Point, Quoted, Result, Vec2};

/// The parametrisation α of a Catmull-Rom curve: a number from 0 to 1.
///
/// In JSON it is a plain number; deserializing checks it like [`Alpha::new`].
#[derive(Debug, Clone, Copy, PartialEq, PartialOrd, serde::Serialize, serde::Deserialize)]
#[serde(try_from = "f64", into = "f64")]
pub struct Alpha(f64);

impl Alpha {
    /// Uniform, α = 0: every knot interval is 1.
    pub const UNIFORM: Self = Self(0.0);
    /// Centripetal, α = ½: no cusps and no loops within an arc.
    pub const CENTRIPETAL: Self = Self(0.5);
    /// Chordal, α = 1: knot intervals are the distances between the points.
    pub const CHORDAL: Self = Self(1.0);
    /// The default, centripetal.
    pub const DEFAULT: Self = Self::CENTRIPETAL;

    /// The parametrisation `alpha`.
    ///
    /// # Errors
    /// [`Error::BadAlpha`] unless `alpha` is a number from 0 to 1.
    pub fn new(alpha: f64) -> Result<Self> {
        if (0.0..=1.0).contains(&alpha) {
            // -0 is 0.
            Ok(Self(alpha + 0.0))
        } else {
            Err(Error::BadAlpha(Quoted::new(&alpha.to_string())))
        }
    }

    /// α as a number.
    pub const fn get(self) -> f64 {
        self.0
    }

    /// The knot interval `|b − a|^α` between two neighbouring points.
    fn interval(self, a: Point, b: Point) -> f64 {
        let d = b - a;
        let length = d.x.hypot(d.y);
        if self.0 == 0.0 {
            1.0
        } else if self.0 == 0.5 {
            length.sqrt()
        } else if self.0 == 1.0 {
            length
        } else {
            length.powf(self.0)
        }
    }
}

checked_number!(Alpha(f64), default Alpha::DEFAULT);

signed_unit! {
    /// The tension τ of a cardinal spline: a number from −1 to 1; the tangents are
    /// scaled by `1 − τ`.
    Tension, BadTension, "tension",
    "The least tension, −1 (tangents twice as long as Catmull-Rom's).",
    "The most tension, 1 (zero tangents).",
    "The default, 0: the Catmull-Rom tangents."
}

/// The settings of a Catmull-Rom curve: its parametrisation and its tension.
#[derive(Debug, Clone, Copy, PartialEq, Default, serde::Serialize, serde::Deserialize)]
pub struct CatmullRom {
    /// α: 0 uniform, ½ centripetal (the default), 1 chordal.
    pub alpha: Alpha,
    /// τ: 0 Catmull-Rom (the default), 1 zero tangents.
    pub tension: Tension,
}

impl CatmullRom {
    /// The metadata key of α in a project file (`# alpha: 0.5`).
    pub const ALPHA_KEY: &'static str = "alpha";
    /// The metadata key of τ in a project file (`# tension: 0`).
    pub const TENSION_KEY: &'static str = "tension";

    /// The settings named by a project's metadata (`alpha`, `tension`, keys in any
    /// case); what is not named takes its default. The first line of each key counts.
    ///
    /// # Errors
    /// [`Error::BadAlpha`], [`Error::BadTension`] for a value that is not a
    /// number in its range.
    pub fn from_metadata(metadata: &[(String, String)]) -> Result<Self> {
        let mut settings = Self::default();
        let find = |key: &str| {
            metadata
                .iter()
                .find(|(k, _)| k.eq_ignore_ascii_case(key))
                .map(|(_, v)| v.as_str())
        };
        if let Some(value) = find(Self::ALPHA_KEY) {
            settings.alpha = parse_setting(value)
                .and_then(|a| Alpha::new(a).ok())
                .ok_or_else(|| Error::BadAlpha(Quoted::new(value)))?;
        }
        if let Some(value) = find(Self::TENSION_KEY) {
            settings.tension = parse_setting(value)
                .and_then(|t| Tension::new(t).ok())
                .ok_or_else(|| Error::BadTension(Quoted::new(value)))?;
        }
        Ok(settings)
    }

    /// The metadata lines of these settings, as a project file writes them:
    /// `alpha` then `tension`, numbers in the shortest form that reads back.
    pub fn metadata(self) -> [(String, String); 2] {
        [
            (Self::ALPHA_KEY.to_owned(), self.alpha.get().to_string()),
            (Self::TENSION_KEY.to_owned(), self.tension.get().to_string()),
        ]
    }

    /// The knot intervals `d_0, d_1, d_2` of the arc of `p`.
    fn intervals(self, p: &[Point; 4]) -> [f64; 3] {
        [
            self.alpha.interval(p[0], p[1]),
            self.alpha.interval(p[1], p[2]),
            self.alpha.interval(p[2], p[3]),
        ]
    }
}

/// A number as a setting line gives it: a decimal point or a decimal comma.
pub(crate) fn parse_setting(text: &str) -> Option<f64> {
    let text = text.trim();
    let valid = !text.is_empty()
        && text
            .chars()
            .all(|c| c.is_ascii_digit() || matches!(c, '.' | ',' | '-' | '+' | 'e' | 'E'))
        && text.matches([',', '.']).count() <= 1;
    if !valid {
        return None;
    }
    text.replace(',', ".")
        .parse::<f64>()
        .ok()
        .filter(|x| x.is_finite())
}

/// `v / d` (`d > 0`), coordinate by coordinate: no reciprocal that could overflow.
fn quotient(v: Vec2, d: f64) -> Vec2 {
    Vec2::new(v.x / d, v.y / d)
}

/// The arcs of the placed points `P_0 … P_n` with `settings`: arc i from `P_i` to
/// `P_(i+1)`, the end tangents from the phantom points `2P_0 − P_1` and
/// `2P_n − P_(n−1)`. Needs at least two points.
///
/// # Errors
/// [`Error::ZeroSegment`] for two consecutive points at the same place (a
/// zero-length segment, whose knot interval would be divided by).
pub(crate) fn arcs(placed: &[Point], settings: CatmullRom) -> Result<Vec<CatmullRomArc>> {
    if let Some(first) = placed.windows(2).position(|w| w[0] == w[1]) {
        return Err(Error::ZeroSegment {
            first,
            second: first + 1,
        });
    }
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
    Ok((0..n)
        .map(|i| {
            let j = i as isize;
            let controls = [point(j - 1), point(j), point(j + 1), point(j + 2)];
            CatmullRomArc::new(controls, [i == 0, i + 1 == n], settings)
        })
        .collect())
}

/// One Catmull-Rom arc i, from its four control points `P_(i−1) … P_(i+2)`,
/// the first or the last of them a phantom point at an end of the curve.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct CatmullRomArc {
    /// `P_(i−1) … P_(i+2)`, phantom points included.
    pub(crate) controls: [Point; 4],
    /// Whether `controls[0]` is the phantom `2P_0 − P_1` and `controls[3]` the
    /// phantom `2P_n − P_(n−1)`.
    phantom: [bool; 2],
    /// The Hermite form: from `P_i` to `P_(i+1)` with the scaled tangents.
    pub(crate) hermite: HermiteArc,
    /// The weights of the four controls in the two tangent vectors:
    /// `h_i·m_i = Σ m[0][k]·controls[k]`, `h_i·m_(i+1) = Σ m[1][k]·controls[k]`
    /// (each row sums to 0), scaled by `1 − τ`.
    tangent_weights: [[f64; 4]; 2],
}

impl CatmullRomArc {
    /// The arc of `controls` (four points, no two consecutive ones equal) with
    /// `settings`; `phantom` says which end control is a phantom point.
    fn new(controls: [Point; 4], phantom: [bool; 2], settings: CatmullRom) -> Self {
        let [p0, p1, p2, p3] = controls;
        let [d0, d1, d2] = settings.intervals(&controls);
        let scale = 1.0 - settings.tension.get();
        let chord = p2 - p1;
        // h·m = h·[(P1 − P0)/h0 − (P2 − P0)/(h0 + h)] + (P2 − P1), likewise at P2.
        let m0 = chord + (quotient(p1 - p0, d0) - quotient(p2 - p0, d0 + d1)) * d1;
        let m1 = chord + (quotient(p3 - p2, d2) - quotient(p3 - p1, d1 + d2)) * d1;
        // The same tangents as weights of the four points (for the basis plot and
        // the live formula): M = a·P0 + b·P1 + c·P2 with a + b + c = 0, likewise M'.
        let (q01, q02) = (d1 / d0, d1 / (d0 + d1));
        let (q23, q13) = (d1 / d2, d1 / (d1 + d2));
        let w0 = [q02 - q01, q01 - 1.0, 1.0 - q02, 0.0];
        let w1 = [0.0, q13 - 1.0, 1.0 - q23, q23 - q13];
        Self {
            controls,
            phantom,
            hermite: HermiteArc {
                p0: p1,
                p1: p2,
                v0: m0 * scale,
                v1: m1 * scale,
            },
            tangent_weights: [w0.map(|w| w * scale), w1.map(|w| w * scale)],
        }
    }

    /// The arc from `controls[1]` to `controls[2]` with the tangent vectors `[v0, v1]`, which
    /// are `tangent_weights` (rows summing to 0) of the four controls: how a
    /// Kochanek–Bartels arc is made (see `kochanek_bartels`).
    pub(crate) fn from_tangents(
        controls: [Point; 4],
        phantom: [bool; 2],
        [v0, v1]: [Vec2; 2],
        tangent_weights: [[f64; 4]; 2],
    ) -> Self {
        Self {
            controls,
            phantom,
            hermite: HermiteArc {
                p0: controls[1],
                p1: controls[2],
                v0,
                v1,
            },
            tangent_weights,
        }
    }

    /// The power form of the Hermite arc.
    pub(crate) fn power(&self) -> PowerCubic {
        self.hermite.power()
    }

    /// The weights of the four controls at `u` (phantom points included):
    /// `C(u) = Σ w_k·controls[k]`, summing to 1.
    pub(crate) fn weights(&self, u: f64) -> [f64; 4] {
        let [f1, f2, f3, f4] = crate::hermite::hermite_basis(u);
        let [m0, m1] = self.tangent_weights;
        let mut w = [0.0; 4];
        for i in 0..4 {
            w[i] = f3 * m0[i] + f4 * m1[i];
        }
        w[1] += f1;
        w[2] += f2;
        w
    }

    /// The placed points arc `arc` is made of: `P_(arc−1) … P_(arc+2)` without
    /// the phantom ones.
    pub(crate) fn weighted(&self, arc: usize) -> std::ops::Range<usize> {
        let first = if self.phantom[0] { arc } else { arc - 1 };
        let last = if self.phantom[1] { arc + 1 } else { arc + 2 };
        first..last + 1
    }

    /// The weights of the placed points of [`Self::weighted`] at `u`: a phantom
    /// point's weight w goes to the points it is made of (`2P_0 − P_1`: 2w to
    /// `P_0`, −w to `P_1`). They sum to 1.
    pub(crate) fn placed_weights(&self, u: f64) -> Vec<f64> {
        let [a, mut b, mut c, d] = self.weights(u);
        if self.phantom[0] {
            b += 2.0 * a;
            c -= a;
        }
        if self.phantom[1] {
            c += 2.0 * d;
            b -= d;
        }
        let mut w = Vec::with_capacity(4);
        if !self.phantom[0] {
            w.push(a);
        }
        w.push(b);
        w.push(c);
        if !self.phantom[1] {
            w.push(d);
        }
        w
    }
}

/// The four basis functions of the uniform (α = 0) cardinal spline of tension
/// `tension` at `u`, the weights of `P_(i−1) … P_(i+2)` in an inner arc i (in an
/// end arc a phantom point's weight goes to the points it is made of); with
/// `s = (1 − τ)/2`:
///
/// `[−s·u + 2s·u² − s·u³, 1 + (s − 3)·u² + (2 − s)·u³, s·u + (3 − 2s)·u² + (s − 2)·u³, −s·u² + s·u³]`.
///
/// For τ = 0 (s = ½) these are the Catmull-Rom functions
/// `½·[−u + 2u² − u³, 2 − 5u² + 3u³, u + 4u² − 3u³, −u² + u³]`. For α > 0 the
/// weights depend on the distances between the points, so they differ from arc
/// to arc: [`Curve::eval`](crate::Curve::eval) gives each arc's own.
pub fn cardinal_basis(tension: Tension, u: f64) -> [f64; 4] {
    let s = (1.0 - tension.get()) * 0.5;
    let u2 = u * u;
    let u3 = u2 * u;
    [
        s * (-u + 2.0 * u2 - u3),
        1.0 + (s - 3.0) * u2 + (2.0 - s) * u3,
        s * u + (3.0 - 2.0 * s) * u2 + (s - 2.0) * u3,
        s * (u3 - u2),
    ]
}

#[cfg(test)]
mod tests {
    use super::*;

    fn p(x: f64, y: f64) -> Point {
        Point::new(x, y)
    }

    #[test]
    fn settings_are_checked() {
        assert!(Alpha::new(0.5).is_ok(), "½");
        assert!(Alpha::new(1.5).is_err(), "1.5");
        assert!(Alpha::new(-0.1).is_err(), "−0.1");
        assert!(Alpha::new(f64::NAN).is_err(), "NaN");
        assert_eq!(
            Alpha::new(-0.0).map(|a| a.get().to_bits()),
            Ok(0),
            "−0 is 0"
        );
        assert!(Tension::new(-1.0).is_ok(), "−1");
        assert!(Tension::new(1.01).is_err(), "1.01");
        assert!(Tension::new(f64::INFINITY).is_err(), "inf");
        let json = serde_json::to_string(&CatmullRom::default()).unwrap();
        assert_eq!(json, r#"{"alpha":0.5,"tension":0.0}"#, "defaults");
        assert!(
            serde_json::from_str::<Alpha>("2").is_err(),
            "JSON is checked"
        );
    }

    #[test]
    fn metadata_reads_what_it_writes() {
        let settings = CatmullRom {
            alpha: Alpha::new(0.25).unwrap(),
            tension: Tension::new(-0.5).unwrap(),
        };
        let metadata = settings.metadata().to_vec();
        assert_eq!(
            CatmullRom::from_metadata(&metadata),
            Ok(settings),
            "{metadata:?}"
        );
        let comma = vec![("Alpha".to_owned(), "0,75".to_owned())];
        assert_eq!(
            CatmullRom::from_metadata(&comma).map(|s| s.alpha.get()),
            Ok(0.75),
            "decimal comma, key in any case"
        );
        let bad = vec![("tension".to_owned(), "high".to_owned())];
        assert_eq!(
            CatmullRom::from_metadata(&bad),
            Err(Error::BadTension(Quoted::new("high"))),
            "text"
        );
        let far = vec![("alpha".to_owned(), "2".to_owned())];
        assert!(CatmullRom::from_metadata(&far).is_err(), "out of range");
        assert_eq!(
            CatmullRom::from_metadata(&[]),
            Ok(CatmullRom::default()),
            "none"
        );
    }

    #[test]
    fn uniform_tangents_are_half_the_chord_of_the_neighbours() {
        let controls = [p(0.0, 0.0), p(1.0, 2.0), p(4.0, 2.0), p(5.0, -1.0)];
        let settings = CatmullRom {
            alpha: Alpha::UNIFORM,
            tension: Tension::DEFAULT,
        };
        let arc = CatmullRomArc::new(controls, [false, false], settings);
        assert_eq!(arc.hermite.v0, (controls[2] - controls[0]) * 0.5, "M1");
        assert_eq!(arc.hermite.v1, (controls[3] - controls[1]) * 0.5, "M2");
        for u in [0.0, 0.3, 0.5, 0.9, 1.0] {
            let w = arc.weights(u);
            let b = cardinal_basis(Tension::DEFAULT, u);
            for i in 0..4 {
                assert!((w[i] - b[i]).abs() < 1e-15, "u = {u}, w{i}: {w:?} vs {b:?}");
            }
        }
    }

    #[test]
    fn weights_sum_to_one_and_make_the_point() {
        let controls = [p(0.0, 0.0), p(0.5, 3.0), p(4.0, 2.0), p(4.1, 2.1)];
        for alpha in [0.0, 0.5, 1.0, 0.3] {
            for tension in [-1.0, 0.0, 0.4, 1.0] {
                let settings = CatmullRom {
                    alpha: Alpha::new(alpha).unwrap(),
                    tension: Tension::new(tension).unwrap(),
                };
                let arc = CatmullRomArc::new(controls, [false, false], settings);
                let power = arc.power();
                for u in [0.0, 0.2, 0.5, 0.7, 1.0] {
                    let w = arc.weights(u);
                    let sum: f64 = w.iter().sum();
                    assert!(
                        (sum - 1.0).abs() < 1e-14,
                        "α {alpha} τ {tension} u {u}: {w:?}"
                    );
                    let mut x = 0.0;
                    let mut y = 0.0;
                    for (wi, c) in w.iter().zip(controls) {
                        x += wi * c.x;
                        y += wi * c.y;
                    }
                    let q = power.eval(u);
                    assert!(
                        (q.x - x).abs() < 1e-13 && (q.y - y).abs() < 1e-13,
                        "α {alpha} τ {tension} u {u}: {q:?} vs ({x}, {y})"
                    );
                }
            }
        }
    }

    #[test]
    fn a_repeated_point_is_refused_and_never_divided_by() {
        let placed = [
            p(0.0, 0.0),
            p(1.0, 1.0),
            p(3.0, 0.0),
            p(3.0, 0.0),
            p(5.0, 1.0),
        ];
        for alpha in [Alpha::UNIFORM, Alpha::CENTRIPETAL, Alpha::CHORDAL] {
            let settings = CatmullRom {
                alpha,
                tension: Tension::DEFAULT,
            };
            assert_eq!(
                arcs(&placed, settings),
                Err(Error::ZeroSegment {
                    first: 2,
                    second: 3
                }),
                "{alpha:?}"
            );
            assert_eq!(
                arcs(&[p(1.0, 1.0), p(1.0, 1.0)], settings),
                Err(Error::ZeroSegment {
                    first: 0,
                    second: 1
                }),
                "{alpha:?}: two points at one place"
            );
        }
        let message = Error::ZeroSegment {
            first: 2,
            second: 3,
        }
        .to_string();
        assert_eq!(
            message,
            "P2 and P3 are at the same place: a Catmull-Rom segment needs two different points"
        );
    }

    #[test]
    fn the_end_tangents_come_from_mirrored_phantom_points() {
        let placed = [p(0.0, 0.0), p(1.0, 2.0), p(4.0, 2.0), p(5.0, -1.0)];
        for alpha in [0.0, 0.5, 1.0, 0.3] {
            let settings = CatmullRom {
                alpha: Alpha::new(alpha).unwrap(),
                tension: Tension::new(0.25).unwrap(),
            };
            let arcs = arcs(&placed, settings).unwrap();
            assert_eq!(arcs.len(), 3, "n + 1 points, n arcs");
            let first = arcs[0];
            assert_eq!(first.controls[0], p(-1.0, -2.0), "2P0 − P1");
            assert_eq!(arcs[2].controls[3], p(6.0, -4.0), "2P3 − P2");
            // The phantom makes h_(−1) = h_0 and the end tangent the chord: h_0·m_0 = P1 − P0.
            let v = first.hermite.v0;
            assert!(
                (v.x - 0.75).abs() < 1e-14 && (v.y - 1.5).abs() < 1e-14,
                "α {alpha}: {v:?}"
            );
            assert_eq!(first.weighted(0), 0..3, "arc 0 is made of P0, P1, P2");
            assert_eq!(arcs[1].weighted(1), 0..4, "arc 1 of P0 … P3");
            assert_eq!(arcs[2].weighted(2), 1..4, "arc 2 of P1, P2, P3");
            for (i, arc) in arcs.iter().enumerate() {
                for u in [0.0, 0.3, 1.0] {
                    let w = arc.placed_weights(u);
                    let q = arc.power().eval(u);
                    let (mut x, mut y) = (0.0, 0.0);
                    for (wk, k) in w.iter().zip(arc.weighted(i)) {
                        x += wk * placed[k].x;
                        y += wk * placed[k].y;
                    }
                    assert!(
                        (q.x - x).abs() < 1e-13 && (q.y - y).abs() < 1e-13,
                        "α {alpha} arc {i} u {u}: {q:?} vs ({x}, {y})"
                    );
                    let sum: f64 = w.iter().sum();
                    assert!((sum - 1.0).abs() < 1e-14, "{w:?}");
                }
            }
        }
        let two = arcs(&[p(0.0, 0.0), p(3.0, 4.0)], CatmullRom::default()).unwrap();
        assert_eq!(two.len(), 1, "two points, one arc");
        assert_eq!(two[0].weighted(0), 0..2, "of both points");
        assert_eq!(two[0].hermite.v0, Vec2::new(3.0, 4.0), "the chord");
        assert_eq!(two[0].hermite.v1, Vec2::new(3.0, 4.0), "the chord");
    }
}
