//! A validated curve of one of the kinds, read from the user's ordered list of placed points.

use crate::bezier::Bezier;
use crate::catmull_rom::{self, CatmullRom, CatmullRomArc};
use crate::continuity::{self, Join};
use crate::coons::{self, CoonsArc};
use crate::cubic::PowerCubic;
use crate::frame::{self, Frame};
use crate::hermite::{self, HermiteArc};
use crate::kochanek_bartels::{self, KochanekBartels};
use crate::{bernstein, CurveFamily, CurveKind, Error, Point, Result, Sample, Vec2, MAX_POINTS};
use crate::{length, natural};

/// The largest absolute coordinate accepted (far outside any view, and small
/// enough that differences and derivatives stay finite and accurate).
pub const MAX_COORDINATE: f64 = 1e15;

/// The most control points for which [`Curve::construction`] builds the
/// de Casteljau levels (they hold about n²/2 points).
pub const MAX_CONSTRUCTION_POINTS: usize = 1_000;

/// A validated curve: its kind and its control points (and, for Hermite,
/// the tangent vectors), ready to be evaluated.
///
/// The placed list is the user's ordered list of entries:
///
/// - Bézier and Coons read every entry in order as a control point `P_i`.
/// - Hermite reads it as alternating `P_0, tip_0, P_1, tip_1, …`, where the
///   tangent is `V_j = tip_j − P_j`.
///
/// Arcs: Hermite has one per pair of neighbouring points (`n` for `n + 1`
/// points), Bézier one of degree `n` for `n + 1` points, Coons one per four
/// consecutive points (`n − 3` for `n` points). See [`Curve::new`] for the
/// counts each kind accepts. Every arc runs over t ∈ [0, 1]:
///
/// - Hermite (Ferguson) arc j:
///   `H(t) = (2t³−3t²+1)·P_j + (−2t³+3t²)·P_(j+1) + (t³−2t²+t)·V_j + (t³−t²)·V_(j+1)`
///   (the paper, see the crate docs: eq. (6); its eqs. (1) and (2) are misprinted).
/// - Bézier of degree n: `B(t) = Σ_{i=0..n} C(n,i)(1−t)^(n−i) t^i P_i`
///   (the paper, see the crate docs: eq. (3) misprints B1 = 3t(1−t)², eq. (9) drops the Σ),
///   evaluated in O(n) by a Volk–Schumaker Horner scheme with compensation,
///   within a few ulps of the largest coordinate even at degree 2000.
/// - Coons cubic (uniform cubic B-spline) arc j, from `P_j..P_(j+3)`:
///   `C(t) = 1/6·[(1−t)³P_j + (3t³−6t²+4)P_(j+1) + (−3t³+3t²+3t+1)P_(j+2) + t³P_(j+3)]`,
///   from `R(j) = (P_j + 4P_(j+1) + P_(j+2))/6` to `R(j+1)` (the paper, see
///   the crate docs: eq. (5) misprints c1; eq. (12) is right). `R(j)` lies on the median from
///   `P_(j+1)`, halfway between `P_(j+1)` and the triangle's centroid.
///
/// - Catmull-Rom (cardinal) arc j, from `P_(j−1)..P_(j+2)`: the Hermite arc from
///   `P_j` to `P_(j+1)` whose tangents come from the neighbours, with the
///   parametrisation α and tension τ of its [`CatmullRom`] settings (see
///   [`CatmullRom`] and the module `catmull_rom`): the curve passes through
///   every point `P_0 … P_n`; at the ends a phantom point mirrored through the
///   end (`2P_0 − P_1`, `2P_n − P_(n−1)`) stands in for the missing neighbour.
///
/// - Kochanek–Bartels arc j, from `P_(j−1)..P_(j+2)`: the Hermite arc from `P_j` to
///   `P_(j+1)` with the outgoing tangent of `P_j` and the incoming one of `P_(j+1)` made by
///   the tension, bias and continuity of its [`KochanekBartels`] settings (see the module
///   `kochanek_bartels`), the same phantom end points as Catmull-Rom.
///
/// - Natural spline arc j: the Hermite arc from `P_j` to `P_(j+1)` with the
///   tangents `D_j`, `D_(j+1)` that make the whole curve C² with a zero second
///   derivative at both ends (see the module `natural`): every tangent depends on
///   every point.
///
/// Hermite, Coons, Catmull-Rom and natural spline arcs are evaluated by Horner's rule in power form about
/// the nearer end: each end is hit exactly, neighbouring arcs meet bit for
/// bit, and the error stays within 1e-15 of the largest coordinate.
#[derive(Debug, Clone, PartialEq)]
pub struct Curve {
    kind: CurveKind,
    placed: Vec<Point>,
    shape: Shape,
    /// The larger side of the box around the placed points: how large the curve is, for telling
    /// a stop or a straight piece from rounding (see `frame` and `continuity`).
    size: f64,
}

/// The settings of a curve besides its points, of every family that has some: each kind
/// reads its own (see [`Curve::with_settings`]).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct FamilySettings {
    /// α and τ of a Catmull-Rom curve.
    pub catmull_rom: CatmullRom,
    /// T, B and C of a Kochanek–Bartels curve.
    pub kochanek_bartels: KochanekBartels,
}

impl From<CatmullRom> for FamilySettings {
    fn from(catmull_rom: CatmullRom) -> Self {
        Self {
            catmull_rom,
            ..Self::default()
        }
    }
}

impl From<KochanekBartels> for FamilySettings {
    fn from(kochanek_bartels: KochanekBartels) -> Self {
        Self {
            kochanek_bartels,
            ..Self::default()
        }
    }
}

#[derive(Debug, Clone, PartialEq)]
enum Shape {
    Hermite(Vec<(HermiteArc, PowerCubic)>),
    Bezier(Box<Bezier>),
    Coons(Vec<(CoonsArc, PowerCubic)>),
    CatmullRom(CatmullRom, Vec<(CatmullRomArc, PowerCubic)>),
    /// Arcs of the same four-control form as Catmull-Rom's, with the TCB tangents.
    KochanekBartels(KochanekBartels, Vec<(CatmullRomArc, PowerCubic)>),
    Natural(Vec<(HermiteArc, PowerCubic)>),
}

/// The value of one arc at one `t`: the point, its derivative and the weights
/// of the placed entries that make it.
///
/// `point = Σ weights[i] · placed[weighted[i]]` (as position vectors), and the
/// weights sum to 1:
///
/// - Bézier: `weighted = 0..=n`, `weights[i] = b_(n,i)(t)`, the Bernstein
///   polynomials (non-negative).
/// - Coons arc j: `weighted = [j, j+1, j+2, j+3]`, `weights` the four Coons
///   functions (non-negative), as in [`basis`].
/// - Catmull-Rom arc j: `weighted = [j−1, j, j+1, j+2]` (without the indices
///   before P0 or after Pn: the first and last arcs weigh three points, a lone
///   arc two), `weights` this arc's functions (some negative): for an inner arc
///   with α = 0 the cardinal functions of [`cardinal_basis`](crate::cardinal_basis),
///   for α > 0 functions that depend on the distances between the points; a
///   phantom end point's weight w is given to the points it is made of
///   (`2P_0 − P_1`: 2w to P0, −w to P1).
/// - Natural spline arc j: `weighted = 0..=n`, every point, with the weights
///   `F1·[i = j] + F2·[i = j+1] + F3·∂D_j/∂P_i + F4·∂D_(j+1)/∂P_i` (some
///   negative): each point's natural-spline basis function at `t`.
/// - Hermite arc j: `weighted = [2j, 2j+1, 2j+2, 2j+3]`, the entries
///   `P_j, tip_j, P_(j+1), tip_(j+1)`. The tangents `V = tip − P` carry the
///   functions F3 and F4, so the tips weigh `F3` and `F4` and the points weigh
///   `F1 − F3` and `F2 − F4`. The plain `[F1, F2, F3, F4]` (multiplying
///   `P_j, P_(j+1), V_j, V_(j+1)`) are in `basis`.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct ArcEval {
    /// The point of the arc at `t`.
    pub point: Point,
    /// The first derivative with respect to `t` (for Bézier, of the whole curve).
    pub derivative: Vec2,
    /// The weight of each entry of the placed list named in `weighted`.
    pub weights: Vec<f64>,
    /// Indices into the placed list, one per weight.
    pub weighted: Vec<usize>,
    /// The kind's basis functions at `t`, in the order of its formula: the
    /// Bernstein `b_(n,0..=n)`, the Hermite `[F1, F2, F3, F4]`, or the four
    /// Coons functions; for the natural spline, Catmull-Rom and Kochanek–Bartels,
    /// which the formula writes in Hermite form `F1·P_j + F2·P_(j+1) + F3·D_j + F4·D_(j+1)`
    /// (with their own tangents), the Hermite functions. Equal to `weights` for Bézier
    /// and Coons; a Catmull-Rom arc's functions of its four points are its `weights`.
    pub basis: Vec<f64>,
}

/// What the construction of a curve point looks like at one `t`, for drawing.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
#[serde(tag = "type", rename_all = "lowercase")]
pub enum Construction {
    /// The de Casteljau levels: `levels[0]` are the control points, level k
    /// holds the `n + 1 − k` points `(1 − t)·a + t·b` of neighbours of level
    /// k − 1, and the last level is the single point at `t`.
    Bezier {
        /// Levels of the de Casteljau scheme.
        levels: Vec<Vec<Point>>,
    },
    /// The arc's two points and their tangent vectors (not the tips). A
    /// Catmull-Rom arc j is shown in this Hermite form too: from `P_j` to
    /// `P_(j+1)` with the tangents its neighbours make (scaled by `1 − τ`); a
    /// natural spline's arc with the tangents `D_j`, `D_(j+1)` of its system.
    Hermite {
        /// Start point `P_j`.
        p0: Point,
        /// End point `P_(j+1)`.
        p1: Point,
        /// Tangent at the start, `V_j = tip_j − P_j`.
        v0: Vec2,
        /// Tangent at the end, `V_(j+1)`.
        v1: Vec2,
    },
    /// The arc's four control points and its start and end `R(j)`, `R(j+1)`.
    Coons {
        /// `P_j..P_(j+3)`.
        controls: [Point; 4],
        /// `R(j) = (P_j + 4P_(j+1) + P_(j+2))/6`.
        r0: Point,
        /// `R(j+1)`.
        r1: Point,
    },
}

impl Curve {
    /// Reads the user's ordered list of placed points as a curve of `kind`.
    ///
    /// Accepted counts, in control points P (Hermite places two entries per
    /// point): `hermite-1/2/3` exactly 2/3/4, `hermite-n` at least 2;
    /// `bezier-1/2/3` exactly 2/3/4, `bezier-n` at least 2; `coons-4` exactly
    /// 4, `coons-n` at least 4; never more than [`MAX_POINTS`].
    ///
    /// # Errors
    /// - [`Error::TooFewPoints`] / [`Error::TooManyPoints`] for a count the kind does not take,
    /// - [`Error::MissingVector`] when a Hermite list ends with a point without its vector,
    /// - [`Error::NonFinite`] for a NaN or infinite coordinate,
    /// - [`Error::CoordinateTooLarge`] beyond ±[`MAX_COORDINATE`].
    pub fn new(kind: CurveKind, placed: &[Point]) -> Result<Self> {
        Self::with_settings(kind, placed, FamilySettings::default())
    }

    /// As [`Curve::new`], with the settings of a Catmull-Rom curve (α, τ) or of a
    /// Kochanek–Bartels one (T, B, C): a [`CatmullRom`], a [`KochanekBartels`] or both as
    /// [`FamilySettings`]; each kind reads its own and the others ignore them.
    /// `catmull-rom-n` and `kochanek-bartels-n` take at least 2 points.
    ///
    /// # Errors
    /// As [`Curve::new`]; for Catmull-Rom also [`Error::ZeroSegment`] for two
    /// consecutive points at the same place.
    pub fn with_settings(
        kind: CurveKind,
        placed: &[Point],
        settings: impl Into<FamilySettings>,
    ) -> Result<Self> {
        let FamilySettings {
            catmull_rom: settings,
            kochanek_bartels: tcb,
        } = settings.into();
        let per = kind.entries_per_point();
        let points = placed.len().div_ceil(per);
        let (min, max) = (kind.min_points(), kind.max_points());
        if points < min {
            return Err(Error::TooFewPoints {
                kind,
                needed: min,
                got: points,
            });
        }
        if points > max {
            return Err(Error::TooManyPoints {
                kind,
                allowed: max,
                got: points,
            });
        }
        if !placed.len().is_multiple_of(per) {
            return Err(Error::MissingVector { point: points - 1 });
        }
        check_points(placed)?;
        let shape = match kind.family() {
            CurveFamily::Hermite => Shape::Hermite(
                placed
                    .chunks_exact(2)
                    .collect::<Vec<_>>()
                    .windows(2)
                    .map(|w| {
                        let arc = HermiteArc {
                            p0: w[0][0],
                            p1: w[1][0],
                            v0: w[0][1] - w[0][0],
                            v1: w[1][1] - w[1][0],
                        };
                        (arc, arc.power())
                    })
                    .collect(),
            ),
            CurveFamily::Bezier => Shape::Bezier(Box::new(Bezier::new(placed))),
            CurveFamily::Coons => Shape::Coons(
                placed
                    .windows(4)
                    .map(|w| {
                        let arc = CoonsArc([w[0], w[1], w[2], w[3]]);
                        (arc, arc.power())
                    })
                    .collect(),
            ),
            CurveFamily::CatmullRom => Shape::CatmullRom(
                settings,
                catmull_rom::arcs(placed, settings)?
                    .into_iter()
                    .map(|arc| {
                        let power = arc.power();
                        (arc, power)
                    })
                    .collect(),
            ),
            CurveFamily::KochanekBartels => Shape::KochanekBartels(
                tcb,
                kochanek_bartels::arcs(placed, tcb)
                    .into_iter()
                    .map(|arc| {
                        let power = arc.power();
                        (arc, power)
                    })
                    .collect(),
            ),
            CurveFamily::Natural => Shape::Natural(natural::arcs(placed)),
        };
        Ok(Self {
            kind,
            placed: placed.to_vec(),
            shape,
            size: extent(placed),
        })
    }

    /// The curve type.
    pub fn kind(&self) -> CurveKind {
        self.kind
    }

    /// The parametrisation and tension of a Catmull-Rom curve; `None` for the other kinds.
    pub fn catmull_rom(&self) -> Option<CatmullRom> {
        match &self.shape {
            Shape::CatmullRom(settings, _) => Some(*settings),
            Shape::Hermite(_)
            | Shape::Bezier(_)
            | Shape::Coons(_)
            | Shape::KochanekBartels(..)
            | Shape::Natural(_) => None,
        }
    }

    /// The tension, bias and continuity of a Kochanek–Bartels curve; `None` for the other kinds.
    pub fn kochanek_bartels(&self) -> Option<KochanekBartels> {
        match &self.shape {
            Shape::KochanekBartels(settings, _) => Some(*settings),
            Shape::Hermite(_)
            | Shape::Bezier(_)
            | Shape::Coons(_)
            | Shape::CatmullRom(..)
            | Shape::Natural(_) => None,
        }
    }

    /// The placed list the curve was made from.
    pub fn placed(&self) -> &[Point] {
        &self.placed
    }

    /// The control points P (for Hermite every other entry, the tips left out).
    pub fn points(&self) -> Vec<Point> {
        self.placed
            .iter()
            .step_by(self.kind.entries_per_point())
            .copied()
            .collect()
    }

    /// The Hermite tangents `V_j = tip_j − P_j`; empty for Bézier and Coons.
    pub fn tangents(&self) -> Vec<Vec2> {
        if !self.kind.has_vectors() {
            return Vec::new();
        }
        self.placed.chunks_exact(2).map(|c| c[1] - c[0]).collect()
    }

    /// How many arcs the curve has (at least one).
    pub fn arc_count(&self) -> usize {
        match &self.shape {
            Shape::Hermite(arcs) => arcs.len(),
            Shape::Bezier(_) => 1,
            Shape::Coons(arcs) => arcs.len(),
            Shape::CatmullRom(_, arcs) | Shape::KochanekBartels(_, arcs) => arcs.len(),
            Shape::Natural(arcs) => arcs.len(),
        }
    }

    /// The polynomial degree of each arc: n for Bézier, 3 for the others.
    pub fn degree(&self) -> usize {
        match &self.shape {
            Shape::Bezier(b) => b.degree(),
            Shape::Hermite(_)
            | Shape::Coons(_)
            | Shape::CatmullRom(..)
            | Shape::KochanekBartels(..)
            | Shape::Natural(_) => 3,
        }
    }

    /// The point, derivative and weights of `arc` at `t`.
    ///
    /// # Errors
    /// [`Error::NoSuchArc`] for an arc past the last, [`Error::BadParameter`]
    /// for a `t` that is not a number in [0, 1].
    pub fn eval(&self, arc: usize, t: f64) -> Result<ArcEval> {
        self.check(arc, t)?;
        let e = match &self.shape {
            Shape::Hermite(arcs) => {
                let (_, c) = &arcs[arc];
                ArcEval {
                    point: c.eval(t),
                    derivative: c.derivative(t),
                    weights: hermite::hermite_entry_weights(t).to_vec(),
                    weighted: (2 * arc..2 * arc + 4).collect(),
                    basis: hermite::hermite_basis(t).to_vec(),
                }
            }
            Shape::Bezier(b) => {
                let w = b.weights(t);
                ArcEval {
                    point: b.eval(t),
                    derivative: b.derivative(t),
                    weighted: (0..w.len()).collect(),
                    basis: w.clone(),
                    weights: w,
                }
            }
            Shape::Coons(arcs) => {
                let (_, c) = &arcs[arc];
                let w = coons::coons_basis(t).to_vec();
                ArcEval {
                    point: c.eval(t),
                    derivative: c.derivative(t),
                    weighted: (arc..arc + 4).collect(),
                    basis: w.clone(),
                    weights: w,
                }
            }
            Shape::CatmullRom(_, arcs) | Shape::KochanekBartels(_, arcs) => {
                let (a, c) = &arcs[arc];
                ArcEval {
                    point: c.eval(t),
                    derivative: c.derivative(t),
                    weighted: a.weighted(arc).collect(),
                    // The formula writes the arc in Hermite form, F1·P_j + … + F4·T_(j+1).
                    basis: hermite::hermite_basis(t).to_vec(),
                    weights: a.placed_weights(t),
                }
            }
            Shape::Natural(arcs) => {
                let (_, c) = &arcs[arc];
                let w = natural::weights(self.placed.len(), arc, t);
                ArcEval {
                    point: c.eval(t),
                    derivative: c.derivative(t),
                    weighted: (0..w.len()).collect(),
                    basis: hermite::hermite_basis(t).to_vec(),
                    weights: w,
                }
            }
        };
        Ok(e)
    }

    /// Just the point of `arc` at `t`.
    ///
    /// # Errors
    /// As [`Curve::eval`].
    pub fn point(&self, arc: usize, t: f64) -> Result<Point> {
        self.check(arc, t)?;
        Ok(self.point_unchecked(arc, t))
    }

    /// The construction of the point of `arc` at `t`, for drawing.
    ///
    /// # Errors
    /// As [`Curve::eval`], and [`Error::ConstructionTooLarge`] for a Bézier
    /// of more than [`MAX_CONSTRUCTION_POINTS`] control points.
    pub fn construction(&self, arc: usize, t: f64) -> Result<Construction> {
        self.check(arc, t)?;
        Ok(match &self.shape {
            Shape::Hermite(arcs) => {
                let (a, _) = arcs[arc];
                Construction::Hermite {
                    p0: a.p0,
                    p1: a.p1,
                    v0: a.v0,
                    v1: a.v1,
                }
            }
            Shape::Bezier(b) => {
                let points = b.degree() + 1;
                if points > MAX_CONSTRUCTION_POINTS {
                    return Err(Error::ConstructionTooLarge {
                        points,
                        limit: MAX_CONSTRUCTION_POINTS,
                    });
                }
                Construction::Bezier {
                    levels: b.levels(t),
                }
            }
            Shape::Coons(arcs) => {
                let (a, _) = arcs[arc];
                Construction::Coons {
                    controls: a.0,
                    r0: a.start(),
                    r1: a.end(),
                }
            }
            Shape::CatmullRom(_, arcs) | Shape::KochanekBartels(_, arcs) => {
                let h = arcs[arc].0.hermite;
                Construction::Hermite {
                    p0: h.p0,
                    p1: h.p1,
                    v0: h.v0,
                    v1: h.v1,
                }
            }
            Shape::Natural(arcs) => {
                let h = arcs[arc].0;
                Construction::Hermite {
                    p0: h.p0,
                    p1: h.p1,
                    v0: h.v0,
                    v1: h.v1,
                }
            }
        })
    }

    /// The arc as a cubic Bézier `[B0, B1, B2, B3]` tracing the same points.
    ///
    /// Hermite: `[P_j, P_j + V_j/3, P_(j+1) − V_(j+1)/3, P_(j+1)]`. Coons:
    /// `[R(j), (2P_(j+1) + P_(j+2))/3, (P_(j+1) + 2P_(j+2))/3, R(j+1)]`.
    /// Bézier of degree 3: its points; of degree 1 or 2: degree-elevated.
    ///
    /// # Errors
    /// [`Error::NoSuchArc`], or [`Error::NotCubic`] for a Bézier of degree above 3.
    pub fn arc_bezier(&self, arc: usize) -> Result<[Point; 4]> {
        self.check(arc, 0.0)?;
        match &self.shape {
            Shape::Hermite(arcs) => Ok(arcs[arc].0.to_bezier()),
            Shape::Coons(arcs) => Ok(arcs[arc].0.to_bezier()),
            Shape::CatmullRom(_, arcs) | Shape::KochanekBartels(_, arcs) => {
                Ok(arcs[arc].0.hermite.to_bezier())
            }
            Shape::Natural(arcs) => Ok(arcs[arc].0.to_bezier()),
            Shape::Bezier(b) => {
                let p = |i| b.point(i);
                let third = 1.0 / 3.0;
                match b.degree() {
                    1 => Ok([
                        p(0),
                        p(0) + (p(1) - p(0)) * third,
                        p(1) + (p(0) - p(1)) * third,
                        p(1),
                    ]),
                    2 => Ok([
                        p(0),
                        p(1) + (p(0) - p(1)) * third,
                        p(1) + (p(2) - p(1)) * third,
                        p(2),
                    ]),
                    3 => Ok([p(0), p(1), p(2), p(3)]),
                    n => Err(Error::NotCubic(n)),
                }
            }
        }
    }

    /// The Coons points `R(0..=arcs)`, where arc j starts at `R(j)` and ends
    /// at `R(j+1)`; empty for Hermite and Bézier.
    pub fn r_points(&self) -> Vec<Point> {
        match &self.shape {
            Shape::Coons(arcs) => {
                let mut r: Vec<Point> = arcs.iter().map(|(a, _)| a.start()).collect();
                if let Some((last, _)) = arcs.last() {
                    r.push(last.end());
                }
                r
            }
            Shape::Hermite(_)
            | Shape::Bezier(_)
            | Shape::CatmullRom(..)
            | Shape::KochanekBartels(..)
            | Shape::Natural(_) => Vec::new(),
        }
    }

    fn check(&self, arc: usize, t: f64) -> Result<()> {
        let arcs = self.arc_count();
        if arc >= arcs {
            return Err(Error::NoSuchArc { arc, arcs });
        }
        check_t(t)
    }

    /// The length of the curve from its start (arc 0 at t = 0) to `arc` at `t`: the arcs before
    /// it whole, and this one up to `t` (see the module `length`).
    ///
    /// # Errors
    /// As [`Curve::eval`].
    pub fn length_to(&self, arc: usize, t: f64) -> Result<f64> {
        self.check(arc, t)?;
        let before: f64 = (0..arc).map(|a| length::arc_length(self, a, 1.0)).sum();
        Ok(before + length::arc_length(self, arc, t))
    }

    /// The length from the curve's start to each of `samples` (as [`Curve::length_to`] of its
    /// arc and t), in one walk: the samples in order, each arc integrated from one sample's t to
    /// the next, so n samples cost about one pass over the curve, not n. The samples may be in
    /// any order (a step back in arc or t starts that arc again from 0).
    ///
    /// # Errors
    /// As [`Curve::eval`], for the first sample of an arc past the last or a t outside [0, 1].
    pub fn lengths_at(&self, samples: &[Sample]) -> Result<Vec<f64>> {
        for s in samples {
            self.check(s.arc, s.t)?;
        }
        Ok(length::lengths_at(self, samples))
    }

    /// The `count` values of t (at least 2: 0 and 1) at which `arc` is cut into pieces of equal
    /// length: where evenly spaced samples lie (see the module `length`).
    ///
    /// # Errors
    /// [`Error::NoSuchArc`] for an arc past the last.
    pub fn even_ts(&self, arc: usize, count: usize) -> Result<Vec<f64>> {
        self.check(arc, 0.0)?;
        Ok(length::even_ts(self, arc, count))
    }

    /// The length of the whole curve, every arc from t = 0 to 1.
    pub fn length(&self) -> f64 {
        (0..self.arc_count())
            .map(|a| length::arc_length(self, a, 1.0))
            .sum()
    }

    /// How smoothly each pair of neighbouring arcs meets: C⁰, G¹, C¹ or C², with what was
    /// measured (see the module `continuity`). Empty for a curve of one arc.
    pub fn joins(&self) -> Vec<Join> {
        continuity::joins(self, self.size)
    }

    /// The same Bézier curve one degree higher: its kind (Bézier-1 and -2 become the next fixed
    /// degree, Bézier-3 and Bézier-n become Bézier-n) and its `n + 2` control points.
    ///
    /// # Errors
    /// [`Error::NotBezier`] for a curve of another family, [`Error::TooManyPoints`] when the
    /// curve has [`MAX_POINTS`] control points already.
    pub fn elevated(&self) -> Result<(CurveKind, Vec<Point>)> {
        let Shape::Bezier(b) = &self.shape else {
            return Err(Error::NotBezier(self.kind));
        };
        let count = b.degree() + 2;
        if count > MAX_POINTS {
            return Err(Error::TooManyPoints {
                kind: CurveKind::BezierN,
                allowed: MAX_POINTS,
                got: count,
            });
        }
        let kind = match count {
            3 => CurveKind::Bezier2,
            4 => CurveKind::Bezier3,
            _ => CurveKind::BezierN,
        };
        Ok((kind, b.elevated()))
    }

    /// The Bézier curve cut at `t` (de Casteljau): the control points of the piece from its start
    /// to `t` and of the piece from `t` to its end, each a Bézier curve of the same degree that
    /// is exactly that piece (`first(u) = B(t·u)`, `second(u) = B(t + (1 − t)·u)`). They are the
    /// two outer edges of the construction at `t`: the first point of each level, and the last
    /// point of each level from the bottom up.
    ///
    /// # Errors
    /// [`Error::NotBezier`] for a curve of another family, [`Error::BadParameter`] for a `t`
    /// that is not a number in [0, 1].
    pub fn split_at(&self, t: f64) -> Result<[Vec<Point>; 2]> {
        let Shape::Bezier(b) = &self.shape else {
            return Err(Error::NotBezier(self.kind));
        };
        check_t(t)?;
        let levels = b.levels(t);
        let first = levels.iter().map(|level| level[0]).collect();
        let second = levels
            .iter()
            .rev()
            .map(|level| level[level.len() - 1])
            .collect();
        Ok([first, second])
    }

    /// The first derivative `C′(t)` of `arc` at `t`; its length is the speed `ds/dt`.
    ///
    /// # Errors
    /// As [`Curve::eval`].
    pub fn derivative(&self, arc: usize, t: f64) -> Result<Vec2> {
        self.check(arc, t)?;
        Ok(self.derivative_unchecked(arc, t))
    }

    /// The tangent, normal, signed curvature and osculating circle of `arc` at `t` (see the
    /// module `frame`); `None` where the curve stops (`C′(t) = 0`).
    ///
    /// # Errors
    /// As [`Curve::eval`].
    pub fn frame(&self, arc: usize, t: f64) -> Result<Option<Frame>> {
        self.check(arc, t)?;
        Ok(frame::frame(
            self.point_unchecked(arc, t),
            self.derivative_unchecked(arc, t),
            self.second_derivative_unchecked(arc, t),
            self.size,
        ))
    }

    /// How large the curve is: the larger side of the box around its placed points, the
    /// yardstick below which a speed counts as a stop and a jump as rounding.
    pub(crate) fn size(&self) -> f64 {
        self.size
    }

    /// The second derivative of a valid `arc` at a `t` in [0, 1].
    pub(crate) fn second_derivative_unchecked(&self, arc: usize, t: f64) -> Vec2 {
        match &self.shape {
            Shape::Hermite(arcs) => arcs[arc].1.second_derivative(t),
            Shape::Bezier(b) => b.second_derivative(t),
            Shape::Coons(arcs) => arcs[arc].1.second_derivative(t),
            Shape::CatmullRom(_, arcs) | Shape::KochanekBartels(_, arcs) => {
                arcs[arc].1.second_derivative(t)
            }
            Shape::Natural(arcs) => arcs[arc].1.second_derivative(t),
        }
    }

    /// The derivative of a valid `arc` at a `t` in [0, 1].
    pub(crate) fn derivative_unchecked(&self, arc: usize, t: f64) -> Vec2 {
        match &self.shape {
            Shape::Hermite(arcs) => arcs[arc].1.derivative(t),
            Shape::Bezier(b) => b.derivative(t),
            Shape::Coons(arcs) => arcs[arc].1.derivative(t),
            Shape::CatmullRom(_, arcs) | Shape::KochanekBartels(_, arcs) => {
                arcs[arc].1.derivative(t)
            }
            Shape::Natural(arcs) => arcs[arc].1.derivative(t),
        }
    }

    /// The point of a valid `arc` at a `t` in [0, 1].
    pub(crate) fn point_unchecked(&self, arc: usize, t: f64) -> Point {
        match &self.shape {
            Shape::Hermite(arcs) => arcs[arc].1.eval(t),
            Shape::Bezier(b) => b.eval(t),
            Shape::Coons(arcs) => arcs[arc].1.eval(t),
            Shape::CatmullRom(_, arcs) | Shape::KochanekBartels(_, arcs) => arcs[arc].1.eval(t),
            Shape::Natural(arcs) => arcs[arc].1.eval(t),
        }
    }

    /// The points of a valid `arc` at each `t` of `ts` (all in [0, 1]).
    pub(crate) fn points_unchecked(&self, arc: usize, ts: &[f64], out: &mut [Point]) {
        match &self.shape {
            Shape::Hermite(arcs) => eval_cubic(&arcs[arc].1, ts, out),
            Shape::Bezier(b) => b.eval_many(ts, out),
            Shape::Coons(arcs) => eval_cubic(&arcs[arc].1, ts, out),
            Shape::CatmullRom(_, arcs) | Shape::KochanekBartels(_, arcs) => {
                eval_cubic(&arcs[arc].1, ts, out)
            }
            Shape::Natural(arcs) => eval_cubic(&arcs[arc].1, ts, out),
        }
    }
}

/// The larger side of the box around `points`: how large a curve is, for telling a stop or a
/// straight line from rounding.
fn extent(points: &[Point]) -> f64 {
    let (mut x0, mut y0, mut x1, mut y1) = (
        f64::INFINITY,
        f64::INFINITY,
        f64::NEG_INFINITY,
        f64::NEG_INFINITY,
    );
    for p in points {
        x0 = x0.min(p.x);
        y0 = y0.min(p.y);
        x1 = x1.max(p.x);
        y1 = y1.max(p.y);
    }
    (x1 - x0).max(y1 - y0)
}

fn eval_cubic(c: &PowerCubic, ts: &[f64], out: &mut [Point]) {
    for (o, &t) in out.iter_mut().zip(ts) {
        *o = c.eval(t);
    }
}

/// Checks that `t` is a number in [0, 1].
pub(crate) fn check_t(t: f64) -> Result<()> {
    if (0.0..=1.0).contains(&t) {
        Ok(())
    } else {
        Err(Error::BadParameter(t))
    }
}

/// The values at `t` of the basis functions of a curve family, for plotting them.
///
/// - Bézier of degree `degree` (≥ 1): the `degree + 1` Bernstein polynomials
///   `b_(n,i)(t) = C(n,i)(1 − t)^(n−i) t^i`.
/// - Hermite: `[F1, F2, F3, F4]` (see [`ArcEval`]); `degree` is ignored. The
///   natural spline too: each arc is a Hermite arc with the tangents `D_j`.
/// - Coons: `[(1−t)³, 3t³ − 6t² + 4, −3t³ + 3t² + 3t + 1, t³]/6`; `degree` is ignored.
/// - Catmull-Rom: the uniform (α = 0) Catmull-Rom functions (τ = 0),
///   `½·[−t + 2t² − t³, 2 − 5t² + 3t³, t + 4t² − 3t³, −t² + t³]`; `degree` is
///   ignored. Other tensions: [`cardinal_basis`](crate::cardinal_basis); for α > 0 the
///   functions differ per arc (they depend on the points), see [`ArcEval`].
/// - Kochanek–Bartels: the same functions, those of T = B = C = 0; other settings give
///   other functions (the weights of [`ArcEval`]).
///
/// # Errors
/// [`Error::BadParameter`] for `t` outside [0, 1]; for Bézier,
/// [`Error::TooFewPoints`] for degree 0 and [`Error::TooManyPoints`] for a
/// degree of [`MAX_POINTS`] or more.
pub fn basis(family: CurveFamily, degree: usize, t: f64) -> Result<Vec<f64>> {
    check_t(t)?;
    Ok(match family {
        CurveFamily::Hermite | CurveFamily::Natural => hermite::hermite_basis(t).to_vec(),
        CurveFamily::Coons => coons::coons_basis(t).to_vec(),
        CurveFamily::CatmullRom | CurveFamily::KochanekBartels => {
            catmull_rom::cardinal_basis(catmull_rom::Tension::DEFAULT, t).to_vec()
        }
        CurveFamily::Bezier => {
            let kind = CurveKind::BezierN;
            if degree < 1 {
                return Err(Error::TooFewPoints {
                    kind,
                    needed: 2,
                    got: degree + 1,
                });
            }
            if degree >= MAX_POINTS {
                return Err(Error::TooManyPoints {
                    kind,
                    allowed: MAX_POINTS,
                    got: degree.saturating_add(1),
                });
            }
            bernstein::bernstein_weights(degree, t)
        }
    })
}

/// Refuses a point that is not finite or lies beyond [`MAX_COORDINATE`], naming its index.
pub(crate) fn check_points(points: &[Point]) -> Result<()> {
    for (index, p) in points.iter().enumerate() {
        if !p.is_finite() {
            return Err(Error::NonFinite { index });
        }
        if p.x.abs() > MAX_COORDINATE || p.y.abs() > MAX_COORDINATE {
            return Err(Error::CoordinateTooLarge {
                index,
                limit: MAX_COORDINATE,
            });
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn pts(coords: &[(f64, f64)]) -> Vec<Point> {
        coords.iter().map(|&(x, y)| Point::new(x, y)).collect()
    }

    #[test]
    fn counts_follow_the_kind() {
        let four = pts(&[(0.0, 0.0), (1.0, 1.0), (2.0, 0.0), (3.0, 1.0)]);
        assert_eq!(
            Curve::new(CurveKind::Bezier3, &four).map(|c| c.arc_count()),
            Ok(1)
        );
        assert_eq!(
            Curve::new(CurveKind::Coons4, &four).map(|c| c.arc_count()),
            Ok(1)
        );
        assert_eq!(
            Curve::new(CurveKind::Hermite1, &four).map(|c| c.arc_count()),
            Ok(1)
        );
        assert_eq!(
            Curve::new(CurveKind::Bezier2, &four),
            Err(Error::TooManyPoints {
                kind: CurveKind::Bezier2,
                allowed: 3,
                got: 4
            }),
            "bezier-2 takes three"
        );
        assert_eq!(
            Curve::new(CurveKind::CoonsN, &four[..3]),
            Err(Error::TooFewPoints {
                kind: CurveKind::CoonsN,
                needed: 4,
                got: 3
            }),
            "coons needs four"
        );
        assert_eq!(
            Curve::new(CurveKind::HermiteN, &four[..3]),
            Err(Error::MissingVector { point: 1 }),
            "P1 without V1"
        );
    }

    #[test]
    fn bad_values_are_refused_with_their_index() {
        let mut p = pts(&[(0.0, 0.0), (1.0, 1.0), (2.0, 0.0)]);
        p[2].y = f64::NAN;
        assert_eq!(
            Curve::new(CurveKind::BezierN, &p),
            Err(Error::NonFinite { index: 2 }),
            "NaN"
        );
        p[2].y = 2e15;
        assert!(
            matches!(
                Curve::new(CurveKind::BezierN, &p),
                Err(Error::CoordinateTooLarge { index: 2, .. })
            ),
            "2e15 is too far out"
        );
    }

    #[test]
    fn eval_refuses_bad_arcs_and_t() {
        let c = Curve::new(CurveKind::Bezier1, &pts(&[(0.0, 0.0), (1.0, 1.0)])).unwrap();
        assert_eq!(
            c.eval(1, 0.5),
            Err(Error::NoSuchArc { arc: 1, arcs: 1 }),
            "arc 1"
        );
        assert!(c.eval(0, f64::NAN).is_err(), "NaN t");
        assert_eq!(c.eval(0, 1.5), Err(Error::BadParameter(1.5)), "t = 1.5");
        assert_eq!(
            c.eval(0, -0.0).map(|e| e.point),
            Ok(Point::new(0.0, 0.0)),
            "t = -0"
        );
    }

    #[test]
    fn construction_serializes_with_a_type_tag() {
        let c = Curve::new(
            CurveKind::Hermite1,
            &pts(&[(0.0, 0.0), (1.0, 0.0), (4.0, 0.0), (4.0, 1.0)]),
        )
        .unwrap();
        let json = serde_json::to_string(&c.construction(0, 0.5).unwrap()).unwrap();
        assert!(json.starts_with("{\"type\":\"hermite\""), "json {json}");
    }
}
