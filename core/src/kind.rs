//! The curve types: the ten of the paper (see the crate docs), the families
//! that follow them, and the rules for reading placed points.

use std::fmt;
use std::ops::Range;
use std::str::FromStr;

use crate::{Error, Quoted};

/// Interpolation (Hermite, Catmull-Rom, natural spline) or approximation (Bézier, Coons).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, serde::Serialize, serde::Deserialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
#[serde(rename_all = "lowercase")]
pub enum CurveFamily {
    /// Hermite (Ferguson) cubic arcs through points with tangent vectors.
    Hermite,
    /// One Bézier curve of degree n through the first and last point.
    Bezier,
    /// Coons cubics (uniform cubic B-spline), one arc per four consecutive points.
    Coons,
    /// Catmull-Rom (cardinal) cubics through every point, one arc per two
    /// consecutive points.
    #[serde(rename = "catmull-rom")]
    CatmullRom,
    /// Kochanek–Bartels (TCB) cubics through every point, one arc per two consecutive
    /// points, with a tension, bias and continuity.
    #[serde(rename = "kochanek-bartels")]
    KochanekBartels,
    /// The natural cubic spline: C² cubics through every point, one arc per two consecutive
    /// points, each shaped by all of them.
    Natural,
}

/// How many arcs a kind's control points make, once there are enough of them.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, serde::Serialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
#[serde(rename_all = "camelCase")]
pub enum ArcRule {
    /// One arc through all the points (a Bézier of degree points − 1).
    One,
    /// An arc fewer than points by this many: 1 for Hermite (an arc between two points), 3 for
    /// Coons (an arc per four consecutive points).
    PointsLess(usize),
}

/// The letters a kind's parts are named by, in the list, on the canvas and in the formulas.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, serde::Serialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
#[serde(rename_all = "camelCase")]
pub struct PartNames {
    /// The control points: `P0`, `P1`, …
    pub point: &'static str,
    /// The tangent vectors placed after each point (Hermite: `V0`, `V1`, …), if the kind has any.
    pub vector: Option<&'static str>,
    /// The points where the arcs join, when they are not control points and the canvas shows
    /// them (Coons: `R(0)`, `R(1)`, …; see [`Curve::r_points`](crate::Curve::r_points)).
    pub joint: Option<&'static str>,
}

/// One of the curve types: the ten of the paper, named as it names them, and
/// the families after them.
///
/// "Degree" counts arcs for Hermite (each arc is a cubic) and the polynomial
/// degree for Bézier.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, serde::Serialize, serde::Deserialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub enum CurveKind {
    /// One Hermite arc: P0 V0 P1 V1.
    #[serde(rename = "hermite-1")]
    Hermite1,
    /// Two Hermite arcs: three points, three vectors.
    #[serde(rename = "hermite-2")]
    Hermite2,
    /// Three Hermite arcs: four points, four vectors.
    #[serde(rename = "hermite-3")]
    Hermite3,
    /// n Hermite arcs: n + 1 points with their vectors.
    #[serde(rename = "hermite-n")]
    HermiteN,
    /// A line segment: two points.
    #[serde(rename = "bezier-1")]
    Bezier1,
    /// A quadratic Bézier: three points.
    #[serde(rename = "bezier-2")]
    Bezier2,
    /// A cubic Bézier: four points.
    #[serde(rename = "bezier-3")]
    Bezier3,
    /// A Bézier of degree n: n + 1 points.
    #[serde(rename = "bezier-n")]
    BezierN,
    /// One Coons arc: four points.
    #[serde(rename = "coons-4")]
    Coons4,
    /// n − 3 Coons arcs: n ≥ 4 points.
    #[serde(rename = "coons-n")]
    CoonsN,
    /// n − 1 Catmull-Rom arcs through all n points: n ≥ 2 points.
    #[serde(rename = "catmull-rom-n")]
    CatmullRomN,
    /// n − 1 Kochanek–Bartels arcs through all n points: n ≥ 2 points.
    #[serde(rename = "kochanek-bartels-n")]
    KochanekBartelsN,
    /// n − 1 arcs of the natural cubic spline through all n points: n ≥ 2 points.
    #[serde(rename = "natural-n")]
    NaturalN,
}

impl CurveKind {
    /// Every kind: the ten of the paper, in the order of its chooser, then the
    /// families that follow them (Catmull-Rom, the natural spline, Kochanek–Bartels).
    pub const ALL: [Self; 13] = [
        Self::Hermite1,
        Self::Hermite2,
        Self::Hermite3,
        Self::HermiteN,
        Self::Bezier1,
        Self::Bezier2,
        Self::Bezier3,
        Self::BezierN,
        Self::Coons4,
        Self::CoonsN,
        Self::CatmullRomN,
        Self::NaturalN,
        Self::KochanekBartelsN,
    ];

    /// The id used in files and on the command line, e.g. `hermite-n`.
    pub const fn id(self) -> &'static str {
        match self {
            Self::Hermite1 => "hermite-1",
            Self::Hermite2 => "hermite-2",
            Self::Hermite3 => "hermite-3",
            Self::HermiteN => "hermite-n",
            Self::Bezier1 => "bezier-1",
            Self::Bezier2 => "bezier-2",
            Self::Bezier3 => "bezier-3",
            Self::BezierN => "bezier-n",
            Self::Coons4 => "coons-4",
            Self::CoonsN => "coons-n",
            Self::CatmullRomN => "catmull-rom-n",
            Self::KochanekBartelsN => "kochanek-bartels-n",
            Self::NaturalN => "natural-n",
        }
    }

    /// Every kind's id, in order, as a list to read: `hermite-1, hermite-2, …`.
    pub fn ids() -> String {
        Self::ALL.map(Self::id).join(", ")
    }

    /// The English label, as in the paper ("Hermite, first degree").
    pub const fn label(self) -> &'static str {
        match self {
            Self::Hermite1 => "Hermite, first degree",
            Self::Hermite2 => "Hermite, second degree",
            Self::Hermite3 => "Hermite, third degree",
            Self::HermiteN => "Hermite, n-th degree",
            Self::Bezier1 => "Bézier, first degree",
            Self::Bezier2 => "Bézier, second degree",
            Self::Bezier3 => "Bézier, third degree",
            Self::BezierN => "Bézier, n-th degree",
            Self::Coons4 => "Coons cubic, 4 points",
            Self::CoonsN => "Coons cubic, n points",
            Self::CatmullRomN => "Catmull-Rom, n points",
            Self::KochanekBartelsN => "Kochanek–Bartels, n points",
            Self::NaturalN => "Natural spline, n points",
        }
    }

    /// Hermite, Bézier, Coons or Catmull-Rom.
    pub const fn family(self) -> CurveFamily {
        match self {
            Self::Hermite1 | Self::Hermite2 | Self::Hermite3 | Self::HermiteN => {
                CurveFamily::Hermite
            }
            Self::Bezier1 | Self::Bezier2 | Self::Bezier3 | Self::BezierN => CurveFamily::Bezier,
            Self::Coons4 | Self::CoonsN => CurveFamily::Coons,
            Self::CatmullRomN => CurveFamily::CatmullRom,
            Self::KochanekBartelsN => CurveFamily::KochanekBartels,
            Self::NaturalN => CurveFamily::Natural,
        }
    }

    /// Whether the curve passes through its control points (Hermite, Catmull-Rom, the natural
    /// spline), and so is listed under interpolation; else it approximates them (Bézier, Coons).
    pub const fn interpolates(self) -> bool {
        matches!(
            self.family(),
            CurveFamily::Hermite
                | CurveFamily::CatmullRom
                | CurveFamily::KochanekBartels
                | CurveFamily::Natural
        )
    }

    /// The n-point kind of the same family: the kind a file of another point count than this
    /// fixed kind takes is read as. An n-point kind is its own.
    pub const fn n_kind(self) -> Self {
        match self.family() {
            CurveFamily::Hermite => Self::HermiteN,
            CurveFamily::Bezier => Self::BezierN,
            CurveFamily::Coons => Self::CoonsN,
            CurveFamily::CatmullRom => Self::CatmullRomN,
            CurveFamily::KochanekBartels => Self::KochanekBartelsN,
            CurveFamily::Natural => Self::NaturalN,
        }
    }

    /// How many arcs the control points make (see [`arcs_for`](Self::arcs_for)).
    pub const fn arc_rule(self) -> ArcRule {
        match self.family() {
            CurveFamily::Hermite
            | CurveFamily::CatmullRom
            | CurveFamily::KochanekBartels
            | CurveFamily::Natural => ArcRule::PointsLess(1),
            CurveFamily::Bezier => ArcRule::One,
            CurveFamily::Coons => ArcRule::PointsLess(3),
        }
    }

    /// The letters of the kind's parts.
    pub const fn part_names(self) -> PartNames {
        PartNames {
            point: "P",
            vector: if self.has_vectors() { Some("V") } else { None },
            joint: match self.family() {
                CurveFamily::Coons => Some("R"),
                CurveFamily::Hermite
                | CurveFamily::Bezier
                | CurveFamily::CatmullRom
                | CurveFamily::KochanekBartels
                | CurveFamily::Natural => None,
            },
        }
    }

    /// The settings of the whole curve that the user can change, besides its points: for
    /// Catmull-Rom the parametrisation α and the tension τ, for Kochanek–Bartels the tension,
    /// bias and continuity; none for the ten of the paper.
    pub const fn settings(self) -> &'static [Setting] {
        match self.family() {
            CurveFamily::CatmullRom => &[Setting::Alpha, Setting::Tension],
            CurveFamily::KochanekBartels => &[Setting::Tension, Setting::Bias, Setting::Continuity],
            CurveFamily::Hermite
            | CurveFamily::Bezier
            | CurveFamily::Coons
            | CurveFamily::Natural => &[],
        }
    }

    /// Whether the user places a vector tip after each point (Hermite).
    pub const fn has_vectors(self) -> bool {
        matches!(self.family(), CurveFamily::Hermite)
    }

    /// The fixed number of control points (P) of the fixed-degree kinds, or
    /// `None` for the n-variants.
    pub const fn fixed_points(self) -> Option<usize> {
        match self {
            Self::Hermite1 | Self::Bezier1 => Some(2),
            Self::Hermite2 | Self::Bezier2 => Some(3),
            Self::Hermite3 | Self::Bezier3 => Some(4),
            Self::Coons4 => Some(4),
            Self::HermiteN
            | Self::BezierN
            | Self::CoonsN
            | Self::CatmullRomN
            | Self::KochanekBartelsN
            | Self::NaturalN => None,
        }
    }

    /// The smallest number of control points (P): 2 for Hermite, Bézier,
    /// Catmull-Rom and the natural spline, 4 for Coons.
    pub const fn min_points(self) -> usize {
        match self.fixed_points() {
            Some(n) => n,
            None => match self.family() {
                CurveFamily::Coons => 4,
                CurveFamily::Hermite
                | CurveFamily::Bezier
                | CurveFamily::CatmullRom
                | CurveFamily::KochanekBartels
                | CurveFamily::Natural => 2,
            },
        }
    }

    /// The most control points P: the fixed count, else [`MAX_POINTS`](crate::MAX_POINTS).
    pub const fn max_points(self) -> usize {
        match self.fixed_points() {
            Some(n) => n,
            None => crate::MAX_POINTS,
        }
    }

    /// How many entries of the placed list one control point uses: 2 for
    /// Hermite (P then V), 1 otherwise.
    pub const fn entries_per_point(self) -> usize {
        if self.has_vectors() {
            2
        } else {
            1
        }
    }

    /// How many arcs `points` control points make (0 if too few).
    pub const fn arcs_for(self, points: usize) -> usize {
        if points < self.min_points() {
            return 0;
        }
        match self.arc_rule() {
            ArcRule::One => 1,
            ArcRule::PointsLess(k) => points.saturating_sub(k),
        }
    }

    /// The arcs whose shape depends on control point `point` of a curve of
    /// `points` control points (empty if it has no arcs): a Hermite arc j joins
    /// P(j) and P(j+1), a Coons arc j is shaped by P(j) … P(j+3), a Catmull-Rom
    /// arc j (from P(j) to P(j+1)) by P(j−1) … P(j+2) (the phantom end points
    /// `2P0 − P1` and `2Pn − P(n−1)` add no others), and the one Bézier arc by
    /// all of them: moving that point changes only these arcs, at most four. A
    /// natural spline's tangents depend on every point, so each point shapes
    /// every arc.
    pub fn arcs_shaped_by(self, point: usize, points: usize) -> Range<usize> {
        let arcs = self.arcs_for(points);
        let (first, last) = match self.family() {
            CurveFamily::Hermite => (point.saturating_sub(1), point),
            CurveFamily::Bezier => (0, 0),
            CurveFamily::Natural => (0, arcs.saturating_sub(1)),
            CurveFamily::Coons => (point.saturating_sub(3), point),
            CurveFamily::CatmullRom | CurveFamily::KochanekBartels => {
                (point.saturating_sub(2), point + 1)
            }
        };
        first.min(arcs)..(last + 1).min(arcs)
    }

    /// Parses an id; `hermite`, `bezier`, `coons`, `catmull-rom`, `natural` and
    /// `kochanek-bartels` (any case) are taken as the n-variants.
    ///
    /// # Errors
    /// [`Error::UnknownCurve`] for anything else.
    pub fn parse(id: &str) -> Result<Self, Error> {
        let id = id.trim();
        let is = |name: &str| id.eq_ignore_ascii_case(name);
        let kind = if is("hermite") {
            Self::HermiteN
        } else if is("bezier") || is("bézier") {
            Self::BezierN
        } else if is("coons") {
            Self::CoonsN
        } else if is("catmull-rom") {
            Self::CatmullRomN
        } else if is("natural") {
            Self::NaturalN
        } else if is("kochanek-bartels") {
            Self::KochanekBartelsN
        } else {
            Self::ALL
                .into_iter()
                .find(|k| is(k.id()))
                .ok_or_else(|| Error::UnknownCurve(Quoted::new(id)))?
        };
        Ok(kind)
    }
}

impl fmt::Display for CurveKind {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.label())
    }
}

impl FromStr for CurveKind {
    type Err = Error;
    fn from_str(s: &str) -> Result<Self, Error> {
        Self::parse(s)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_id_parses_back_to_its_kind() {
        for kind in CurveKind::ALL {
            assert_eq!(CurveKind::parse(kind.id()), Ok(kind), "id {}", kind.id());
        }
    }

    #[test]
    fn family_names_mean_the_n_variants() {
        assert_eq!(CurveKind::parse("Bezier"), Ok(CurveKind::BezierN), "bezier");
        assert_eq!(
            CurveKind::parse("hermite"),
            Ok(CurveKind::HermiteN),
            "hermite"
        );
        assert_eq!(CurveKind::parse("coons"), Ok(CurveKind::CoonsN), "coons");
        assert_eq!(
            CurveKind::parse("Catmull-Rom"),
            Ok(CurveKind::CatmullRomN),
            "catmull-rom"
        );
        assert_eq!(
            CurveKind::parse("Natural"),
            Ok(CurveKind::NaturalN),
            "natural"
        );
        assert!(CurveKind::parse("spline").is_err(), "spline is no curve id");
    }

    #[test]
    fn arcs_follow_the_design_table() {
        assert_eq!(
            CurveKind::HermiteN.arcs_for(6),
            5,
            "Figure 8: six points, five arcs"
        );
        assert_eq!(CurveKind::BezierN.arcs_for(10), 1, "a Bézier is one arc");
        assert_eq!(CurveKind::CoonsN.arcs_for(20), 17, "Coons: n - 3 arcs");
        assert_eq!(CurveKind::CoonsN.arcs_for(3), 0, "too few for Coons");
        assert_eq!(
            CurveKind::CatmullRomN.arcs_for(6),
            5,
            "Catmull-Rom: through P0 … P5, five arcs"
        );
        assert_eq!(
            CurveKind::CatmullRomN.arcs_for(2),
            1,
            "two points make one Catmull-Rom arc"
        );
        assert_eq!(
            CurveKind::CatmullRomN.arcs_for(1),
            0,
            "too few for Catmull-Rom"
        );
    }

    #[test]
    fn every_kind_names_its_own_n_kind() {
        for kind in CurveKind::ALL {
            let n = kind.n_kind();
            assert_eq!(n.family(), kind.family(), "{kind:?}");
            assert_eq!(n.fixed_points(), None, "{kind:?}: {n:?} takes any count");
        }
    }

    #[test]
    fn a_moved_point_reshapes_only_its_arcs() {
        use CurveKind::*;
        let cases = [
            (HermiteN, 0, 5, 0..1),
            (HermiteN, 2, 5, 1..3),
            (HermiteN, 4, 5, 3..4),
            (Hermite1, 1, 2, 0..1),
            (CoonsN, 0, 8, 0..1),
            (CoonsN, 4, 8, 1..5),
            (CoonsN, 7, 8, 4..5),
            (Coons4, 2, 4, 0..1),
            (BezierN, 7, 9, 0..1),
            (CoonsN, 2, 3, 0..0),
            (HermiteN, 9, 5, 4..4),
            (CatmullRomN, 0, 8, 0..2),
            (CatmullRomN, 1, 8, 0..3),
            (CatmullRomN, 4, 8, 2..6),
            (CatmullRomN, 6, 8, 4..7),
            (CatmullRomN, 7, 8, 5..7),
            (CatmullRomN, 0, 2, 0..1),
            (CatmullRomN, 1, 2, 0..1),
            (CatmullRomN, 2, 3, 0..2),
            (CatmullRomN, 5, 200, 3..7),
            (NaturalN, 3, 8, 0..7),
            (NaturalN, 0, 2, 0..1),
        ];
        for (kind, point, points, want) in cases {
            let got = kind.arcs_shaped_by(point, points);
            assert_eq!(got, want, "{kind:?}, P{point} of {points}");
        }
    }
}

/// A number that shapes the whole curve besides its points, as the interface offers it: its
/// key (the metadata key of a project file too), its range, its default and the values with a
/// name of their own.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, serde::Serialize, serde::Deserialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
#[serde(rename_all = "kebab-case")]
pub enum Setting {
    /// The parametrisation α of Catmull-Rom (0 uniform, ½ centripetal, 1 chordal).
    Alpha,
    /// The tension τ of a cardinal spline (the tangents are scaled by 1 − τ), and the tension
    /// T of Kochanek–Bartels, the same number.
    Tension,
    /// The bias B of Kochanek–Bartels.
    Bias,
    /// The continuity C of Kochanek–Bartels.
    Continuity,
}

impl Setting {
    /// The key, as in a project file's metadata line (`# alpha: 0.5`).
    pub const fn key(self) -> &'static str {
        match self {
            Self::Alpha => crate::CatmullRom::ALPHA_KEY,
            Self::Tension => crate::CatmullRom::TENSION_KEY,
            Self::Bias => crate::KochanekBartels::BIAS_KEY,
            Self::Continuity => crate::KochanekBartels::CONTINUITY_KEY,
        }
    }

    /// The least and the most value.
    pub const fn range(self) -> (f64, f64) {
        match self {
            Self::Alpha => (0.0, 1.0),
            Self::Tension => (crate::Tension::MIN, crate::Tension::MAX),
            Self::Bias => (crate::Bias::MIN, crate::Bias::MAX),
            Self::Continuity => (crate::KbContinuity::MIN, crate::KbContinuity::MAX),
        }
    }

    /// The value a new curve starts with.
    pub const fn default_value(self) -> f64 {
        match self {
            Self::Alpha => crate::Alpha::DEFAULT.get(),
            Self::Tension => crate::Tension::DEFAULT.get(),
            Self::Bias => crate::Bias::DEFAULT.get(),
            Self::Continuity => crate::KbContinuity::DEFAULT.get(),
        }
    }

    /// The values with a name of their own (α: uniform, centripetal, chordal), in order.
    pub const fn named_values(self) -> &'static [f64] {
        match self {
            Self::Alpha => &[0.0, 0.5, 1.0],
            Self::Tension => &[0.0],
            Self::Bias | Self::Continuity => &[],
        }
    }
}
