//! How far apart two curves are: the distance between the curve a key project
//! produces and the one a submission produces, for checking answers.
//!
//! Each project is turned into its curve, sampled densely and independently
//! of any Δt the file recorded (the shape is compared, not the sampling), as a
//! polyline in canvas units. Then each curve is resampled at [`QUERY_POINTS`]
//! points evenly spaced along its length, and every such point is measured to
//! the *other* polyline (the distance to the nearest point of any segment).
//!
//! - `max` is the discrete Hausdorff distance: the larger of the two one-way
//!   maxima, so a missing piece of either curve shows.
//! - `mean` is the average of the two one-way means; since the query points are
//!   evenly spaced along each curve, it is a mean over arc length, not over t.
//!
//! Both are symmetric: `compare(a, b)` and `compare(b, a)` give the same
//! numbers. The comparison is of point sets, so:
//!
//! - the curve types need not match (a Bézier that traces the key's Hermite arc
//!   is a right answer: what matters is the shape);
//! - a curve traced in the opposite direction (its points in reverse order)
//!   counts as the same curve, as on paper, where no direction is seen;
//! - a project without a curve type (a freehand sketch, a plain list of
//!   `x,y`) is taken as the polyline through its points in order.

use std::fmt;
use std::str::FromStr;

use crate::checked::checked_number;
use crate::{ArcSampling, Curve, Error, ParseValueError, Point, Project, Result, Step};

/// The tolerance used when none is given: 10 canvas units, 1% of the width of
/// the 1000 × 700 plane. A point placed a few units off by eye stays within
/// it; a vector of the wrong length or a mirrored curve does not.
pub const DEFAULT_TOLERANCE: Tolerance = Tolerance(10.0);

/// A validated tolerance of a check: the largest distance, in canvas units, an
/// answer's curve may have from the key's; a finite number ≥ 0.
///
/// In JSON it is a plain number; deserializing validates it like [`Tolerance::new`].
#[derive(Debug, Clone, Copy, PartialEq, PartialOrd, serde::Serialize, serde::Deserialize)]
#[serde(try_from = "f64", into = "f64")]
pub struct Tolerance(f64);

impl Tolerance {
    /// The tolerance of a sketch task, 25 (see [`crate::SKETCH_TOLERANCE`]).
    pub(crate) const SKETCH: Self = Self(25.0);

    /// The tolerance `d` canvas units.
    ///
    /// # Errors
    /// [`Error::BadTolerance`] unless `d` is a finite number ≥ 0.
    pub fn new(d: f64) -> Result<Self> {
        if d.is_finite() && d >= 0.0 {
            Ok(Self(d))
        } else {
            Err(Error::BadTolerance(d))
        }
    }

    /// The tolerance as a number of canvas units.
    pub fn get(self) -> f64 {
        self.0
    }
}

checked_number!(Tolerance(f64), default DEFAULT_TOLERANCE);

impl fmt::Display for Tolerance {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        self.0.fmt(f)
    }
}

/// A number as a person types it (surrounding spaces allowed, a decimal point).
impl FromStr for Tolerance {
    type Err = ParseValueError;
    fn from_str(text: &str) -> Result<Self, ParseValueError> {
        text.trim()
            .parse::<f64>()
            .ok()
            .and_then(|d| Self::new(d).ok())
            .ok_or_else(|| {
                ParseValueError(format!(
                    "\"{text}\" is not a tolerance; expected a number of canvas units, 0 or more (such as 10)"
                ))
            })
    }
}

/// How many segments a curve's polyline has in all (spread over its arcs, at
/// least one per arc and at most 512 per arc).
const CURVE_SEGMENTS: usize = 1024;

/// How many evenly spaced points along each curve are measured to the other.
const QUERY_POINTS: usize = 512;

/// How close a submission's curve is to the key's, in canvas units.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct Comparison {
    /// The largest distance between the curves (discrete Hausdorff).
    pub max: f64,
    /// The mean distance between the curves (over arc length, both ways).
    pub mean: f64,
    /// The tolerance the answer was checked against.
    pub tolerance: f64,
    /// Whether `max ≤ tolerance`.
    pub pass: bool,
}

/// Compares the curve of `submission` with the curve of `key`, and passes it
/// when no part of either is farther than `tolerance` from the other.
///
/// See the module documentation for how the distance is measured.
///
/// # Errors
/// - every error of [`Curve::new`] for a project whose points do not make its
///   curve (too few points, a point without its vector, a coordinate that is
///   not finite),
/// - [`Error::TooFewSketchPoints`] for a project without a curve type and
///   fewer than two points.
pub fn compare(key: &Project, submission: &Project, tolerance: Tolerance) -> Result<Comparison> {
    let a = polyline(key)?;
    let b = polyline(submission)?;
    Ok(compare_polylines(&a, &b, tolerance))
}

/// Compares two polylines of at least two points each (see [`compare`]).
pub(crate) fn compare_polylines(a: &[Point], b: &[Point], tolerance: Tolerance) -> Comparison {
    let tolerance = tolerance.get();
    let (max_ab, mean_ab) = directed(&resample(a, QUERY_POINTS), b);
    let (max_ba, mean_ba) = directed(&resample(b, QUERY_POINTS), a);
    let max = max_ab.max(max_ba);
    Comparison {
        max,
        mean: 0.5 * (mean_ab + mean_ba),
        tolerance,
        pass: max <= tolerance,
    }
}

/// The curve a project produces, as a dense polyline: the sampled curve when the
/// project names its type, else the polyline through its points.
///
/// # Errors
/// As [`compare`].
pub(crate) fn polyline(project: &Project) -> Result<Vec<Point>> {
    match project.curve {
        Some(kind) => curve_polyline(&project.to_curve(Some(kind))?),
        None => sketch_polyline(&project.placed()),
    }
}

/// The curve sampled at evenly spaced t on each arc.
///
/// # Errors
/// None in practice: the step is always in range and the sample count small.
pub(crate) fn curve_polyline(curve: &Curve) -> Result<Vec<Point>> {
    let arcs = curve.arc_count();
    let per_arc = (CURVE_SEGMENTS / arcs).clamp(1, 512);
    let step = Step::new(1.0 / per_arc as f64)?;
    let samples = crate::sample(curve, &[ArcSampling::Step(step)])?;
    let mut points: Vec<Point> = Vec::with_capacity(samples.len());
    for s in samples {
        // Neighbouring arcs share their end points: keep one of each.
        if points.last() != Some(&s.point) {
            points.push(s.point);
        }
    }
    if points.len() == 1 {
        points.push(points[0]);
    }
    Ok(points)
}

/// A sketch (or a list of points without a curve type) as the polyline through
/// its points.
///
/// # Errors
/// [`Error::TooFewSketchPoints`] below two points, [`Error::NonFinite`] and
/// [`Error::CoordinateTooLarge`] as for a curve.
pub(crate) fn sketch_polyline(points: &[Point]) -> Result<Vec<Point>> {
    if points.len() < 2 {
        return Err(Error::TooFewSketchPoints { got: points.len() });
    }
    crate::curve::check_points(points)?;
    Ok(points.to_vec())
}

/// `count` points evenly spaced along the polyline, both ends included.
/// A polyline of length zero gives its one point `count` times.
fn resample(poly: &[Point], count: usize) -> Vec<Point> {
    let mut cumulative = Vec::with_capacity(poly.len());
    let mut length = 0.0;
    cumulative.push(0.0);
    for w in poly.windows(2) {
        length += (w[1] - w[0]).length();
        cumulative.push(length);
    }
    if length == 0.0 {
        return vec![poly[0]; count];
    }
    let mut out = Vec::with_capacity(count);
    let mut seg = 0;
    for k in 0..count {
        let s = length * k as f64 / (count - 1) as f64;
        while seg + 2 < poly.len() && cumulative[seg + 1] < s {
            seg += 1;
        }
        let (s0, s1) = (cumulative[seg], cumulative[seg + 1]);
        let u = if s1 > s0 {
            ((s - s0) / (s1 - s0)).clamp(0.0, 1.0)
        } else {
            0.0
        };
        out.push(poly[seg] + (poly[seg + 1] - poly[seg]) * u);
    }
    out
}

/// The largest and the mean distance from the `queries` to the polyline `poly`.
fn directed(queries: &[Point], poly: &[Point]) -> (f64, f64) {
    let chunks = Chunks::new(poly);
    let mut max: f64 = 0.0;
    let mut sum = 0.0;
    let mut hint = 0;
    for &q in queries {
        let (d2, chunk) = chunks.nearest(q, hint);
        hint = chunk;
        let d = d2.sqrt();
        max = max.max(d);
        sum += d;
    }
    (max, sum / queries.len() as f64)
}

/// How many segments share one bounding box in [`Chunks`].
const CHUNK: usize = 16;

/// A polyline's segments in runs of [`CHUNK`], each with its bounding box, so
/// that a nearest-segment search skips every run whose box is farther than
/// the best distance found so far. The result is the same as checking every
/// segment; only the work is less.
struct Chunks<'a> {
    poly: &'a [Point],
    boxes: Vec<(Point, Point)>,
}

impl<'a> Chunks<'a> {
    fn new(poly: &'a [Point]) -> Self {
        let segments = poly.len() - 1;
        let boxes = (0..segments.div_ceil(CHUNK))
            .map(|c| {
                let run = &poly[c * CHUNK..=((c + 1) * CHUNK).min(segments)];
                let mut lo = run[0];
                let mut hi = run[0];
                for p in run {
                    lo = Point::new(lo.x.min(p.x), lo.y.min(p.y));
                    hi = Point::new(hi.x.max(p.x), hi.y.max(p.y));
                }
                (lo, hi)
            })
            .collect();
        Self { poly, boxes }
    }

    /// The squared distance from `q` to the polyline, and the run that holds
    /// the nearest segment (start the next search there: neighbouring queries
    /// are near each other).
    fn nearest(&self, q: Point, hint: usize) -> (f64, usize) {
        let mut best = (self.run_distance(q, hint), hint);
        for (c, &(lo, hi)) in self.boxes.iter().enumerate() {
            if c == hint {
                continue;
            }
            let dx = (lo.x - q.x).max(q.x - hi.x).max(0.0);
            let dy = (lo.y - q.y).max(q.y - hi.y).max(0.0);
            if dx * dx + dy * dy >= best.0 {
                continue;
            }
            let d = self.run_distance(q, c);
            if d < best.0 {
                best = (d, c);
            }
        }
        best
    }

    /// The squared distance from `q` to the segments of run `c`.
    fn run_distance(&self, q: Point, c: usize) -> f64 {
        let segments = self.poly.len() - 1;
        self.poly[c * CHUNK..=((c + 1) * CHUNK).min(segments)]
            .windows(2)
            .map(|w| squared_distance_to_segment(q, w[0], w[1]))
            .fold(f64::INFINITY, f64::min)
    }
}

/// The squared distance from `q` to the segment `a`–`b` (a point when `a = b`).
fn squared_distance_to_segment(q: Point, a: Point, b: Point) -> f64 {
    let ab = b - a;
    let aq = q - a;
    let len2 = ab.x * ab.x + ab.y * ab.y;
    let u = if len2 > 0.0 {
        ((aq.x * ab.x + aq.y * ab.y) / len2).clamp(0.0, 1.0)
    } else {
        0.0
    };
    let d = q - (a + ab * u);
    d.x * d.x + d.y * d.y
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{CurveKind, Entry};

    fn tol(d: f64) -> Tolerance {
        Tolerance::new(d).expect("a valid tolerance")
    }

    fn project(kind: Option<CurveKind>, placed: &[(f64, f64)]) -> Project {
        let per = kind.map_or(1, CurveKind::entries_per_point);
        Project {
            curve: kind,
            entries: placed
                .iter()
                .enumerate()
                .map(|(i, &(x, y))| {
                    let p = Point::new(x, y);
                    if per == 2 && i % 2 == 1 {
                        Entry::v(i / 2, p)
                    } else {
                        Entry::p(i / per, p)
                    }
                })
                .collect(),
            ..Project::default()
        }
    }

    /// A Hermite arc as in the paper's task 1 (see the crate docs): P0, tip of V0, P1, tip of V1.
    const HERMITE: [(f64, f64); 4] = [
        (200.0, 200.0),
        (350.0, 500.0),
        (800.0, 300.0),
        (900.0, 100.0),
    ];

    fn hermite(placed: &[(f64, f64)]) -> Project {
        project(Some(CurveKind::Hermite1), placed)
    }

    #[test]
    fn the_same_curve_is_at_distance_zero() {
        let key = hermite(&HERMITE);
        let c = compare(&key, &key, DEFAULT_TOLERANCE).unwrap();
        assert!(c.max < 1e-9 && c.mean < 1e-9 && c.pass, "{c:?}");
        assert_eq!(c.tolerance, DEFAULT_TOLERANCE.get(), "{c:?}");
    }

    #[test]
    fn recorded_sampling_of_the_submission_does_not_matter() {
        let key = hermite(&HERMITE);
        let mut coarse = key.clone();
        coarse.recorded_ts = vec![vec![0.0, 0.5, 1.0]];
        let c = compare(&key, &coarse, DEFAULT_TOLERANCE).unwrap();
        assert!(c.max < 1e-9, "{c:?}");
    }

    #[test]
    fn a_nearly_right_answer_passes_with_a_small_distance() {
        let key = hermite(&HERMITE);
        // Both vector tips a few units off, as when placed by eye.
        let near = hermite(&[HERMITE[0], (354.0, 497.0), HERMITE[2], (896.0, 104.0)]);
        let c = compare(&key, &near, DEFAULT_TOLERANCE).unwrap();
        assert!(c.pass && c.max > 0.1 && c.max < 5.0, "{c:?}");
        assert!(c.mean <= c.max, "{c:?}");
    }

    #[test]
    fn a_wrong_answer_fails() {
        let key = hermite(&HERMITE);
        // The right points with vectors twice as long.
        let wrong = hermite(&[HERMITE[0], (500.0, 800.0), HERMITE[2], (1000.0, -100.0)]);
        let c = compare(&key, &wrong, DEFAULT_TOLERANCE).unwrap();
        assert!(!c.pass && c.max > 30.0, "{c:?}");
    }

    #[test]
    fn a_mirrored_answer_fails() {
        let key = hermite(&HERMITE);
        // V0 mirrored in the horizontal line through P0: the arc bends the other way.
        let mirrored = hermite(&[HERMITE[0], (350.0, -100.0), HERMITE[2], (900.0, 100.0)]);
        let c = compare(&key, &mirrored, DEFAULT_TOLERANCE).unwrap();
        assert!(!c.pass && c.max > 50.0, "{c:?}");
    }

    #[test]
    fn a_curve_mirrored_in_an_axis_is_far_away() {
        let key = project(
            Some(CurveKind::Bezier3),
            &[
                (100.0, 100.0),
                (300.0, 600.0),
                (700.0, 600.0),
                (900.0, 100.0),
            ],
        );
        let mirrored = project(
            Some(CurveKind::Bezier3),
            &[
                (100.0, 600.0),
                (300.0, 100.0),
                (700.0, 100.0),
                (900.0, 600.0),
            ],
        );
        let c = compare(&key, &mirrored, DEFAULT_TOLERANCE).unwrap();
        assert!(!c.pass && c.max > 200.0 && c.mean > 100.0, "{c:?}");
    }

    #[test]
    fn reversed_point_order_is_the_same_curve() {
        let points = [
            (100.0, 100.0),
            (300.0, 600.0),
            (700.0, 600.0),
            (900.0, 100.0),
        ];
        let key = project(Some(CurveKind::Bezier3), &points);
        let mut reversed = points;
        reversed.reverse();
        let c = compare(
            &key,
            &project(Some(CurveKind::Bezier3), &reversed),
            tol(1e-6),
        )
        .unwrap();
        assert!(c.pass && c.max < 1e-6, "{c:?}");
    }

    #[test]
    fn the_distance_is_symmetric() {
        let key = hermite(&HERMITE);
        let other = project(
            Some(CurveKind::Coons4),
            &[
                (100.0, 100.0),
                (300.0, 600.0),
                (700.0, 600.0),
                (900.0, 100.0),
            ],
        );
        let ab = compare(&key, &other, tol(1.0)).unwrap();
        let ba = compare(&other, &key, tol(1.0)).unwrap();
        assert!((ab.max - ba.max).abs() < 1e-9, "{ab:?} {ba:?}");
        assert!((ab.mean - ba.mean).abs() < 1e-9, "{ab:?} {ba:?}");
    }

    #[test]
    fn a_different_curve_type_tracing_the_same_shape_passes() {
        // The Hermite arc as the cubic Bézier [P0, P0 + V0/3, P1 − V1/3, P1].
        let key = hermite(&HERMITE);
        let bezier = Curve::new(CurveKind::Hermite1, &key.placed())
            .unwrap()
            .arc_bezier(0)
            .unwrap();
        let as_bezier = project(Some(CurveKind::Bezier3), &bezier.map(|p| (p.x, p.y)));
        let c = compare(&key, &as_bezier, tol(1e-6)).unwrap();
        assert!(c.pass, "{c:?}");
    }

    #[test]
    fn a_sketch_is_compared_as_a_polyline() {
        let key = hermite(&HERMITE);
        let curve = Curve::new(CurveKind::Hermite1, &key.placed()).unwrap();
        let traced: Vec<(f64, f64)> = (0..=40)
            .map(|k| {
                let p = curve.point(0, f64::from(k) / 40.0).unwrap();
                (p.x.round(), p.y.round() + 2.0)
            })
            .collect();
        let c = compare(&key, &project(None, &traced), DEFAULT_TOLERANCE).unwrap();
        assert!(c.pass && c.max > 1.0 && c.max < 4.0, "{c:?}");
        // Only the first half drawn: the key's missing half is far from the sketch.
        let half = project(None, &traced[..21]);
        let c = compare(&key, &half, DEFAULT_TOLERANCE).unwrap();
        assert!(!c.pass && c.max > 100.0, "{c:?}");
    }

    #[test]
    fn a_straight_sketch_is_measured_along_its_segments() {
        // A two-point sketch of a line: the middle of the key is far from the
        // sketch's ends, but close to its segment.
        let key = project(Some(CurveKind::Bezier1), &[(0.0, 0.0), (1000.0, 0.0)]);
        let sketch = project(None, &[(0.0, 3.0), (1000.0, 3.0)]);
        let c = compare(&key, &sketch, DEFAULT_TOLERANCE).unwrap();
        assert!(
            (c.max - 3.0).abs() < 1e-9 && (c.mean - 3.0).abs() < 1e-9,
            "{c:?}"
        );
    }

    #[test]
    fn too_few_points_are_an_error_with_a_clear_message() {
        let key = hermite(&HERMITE);
        let short = hermite(&HERMITE[..2]);
        let err = compare(&key, &short, DEFAULT_TOLERANCE).unwrap_err();
        assert_eq!(
            err.to_string(),
            "a \"Hermite, first degree\" curve needs at least 2 points, but 1 was given",
            "{err:?}"
        );
        let dot = project(None, &[(1.0, 2.0)]);
        let err = compare(&dot, &key, DEFAULT_TOLERANCE).unwrap_err();
        assert_eq!(
            err.to_string(),
            "a sketched curve needs at least 2 points, but 1 was given",
            "{err:?}"
        );
    }

    #[test]
    fn a_bad_tolerance_is_an_error() {
        for t in [-1.0, f64::NAN, f64::INFINITY] {
            let err = Tolerance::new(t).unwrap_err();
            assert!(matches!(err, Error::BadTolerance(_)), "{t}: {err:?}");
        }
        assert_eq!(
            Tolerance::new(0.0).map(Tolerance::get),
            Ok(0.0),
            "zero is a tolerance"
        );
    }

    #[test]
    fn a_tolerance_is_parsed_from_a_number_of_zero_or_more() {
        assert_eq!(
            "12.5".parse::<Tolerance>().map(Tolerance::get),
            Ok(12.5),
            "a number"
        );
        for bad in ["-1", "NaN", "inf", "ten"] {
            let err = bad.parse::<Tolerance>().unwrap_err();
            assert_eq!(
                err.to_string(),
                format!("\"{bad}\" is not a tolerance; expected a number of canvas units, 0 or more (such as 10)"),
                "{bad}"
            );
        }
    }

    #[test]
    fn a_tolerance_in_json_is_a_checked_number() {
        let t: Tolerance = serde_json::from_str("7.5").expect("a number");
        assert_eq!(
            serde_json::to_string(&t).expect("json"),
            "7.5",
            "written as a number"
        );
        assert!(
            serde_json::from_str::<Tolerance>("-1").is_err(),
            "a negative tolerance"
        );
    }

    #[test]
    fn a_curve_of_length_zero_is_compared_as_a_point() {
        let dot = project(Some(CurveKind::Bezier2), &[(5.0, 5.0); 3]);
        let line = project(Some(CurveKind::Bezier1), &[(5.0, 9.0), (5.0, 9.0)]);
        let c = compare(&dot, &line, DEFAULT_TOLERANCE).unwrap();
        assert!(
            (c.max - 4.0).abs() < 1e-9 && (c.mean - 4.0).abs() < 1e-9,
            "{c:?}"
        );
    }

    #[test]
    fn the_pruned_search_finds_the_nearest_segment() {
        // A zigzag polyline and queries all over: the same as checking every segment.
        let poly: Vec<Point> = (0..300)
            .map(|i| {
                Point::new(
                    f64::from(i) * 3.0,
                    if i % 3 == 0 {
                        0.0
                    } else {
                        40.0 + f64::from(i % 7)
                    },
                )
            })
            .collect();
        let chunks = Chunks::new(&poly);
        for k in 0..500u32 {
            let q = Point::new(f64::from(k * 37 % 1000), f64::from(k * 53 % 300) - 100.0);
            let brute = poly
                .windows(2)
                .map(|w| squared_distance_to_segment(q, w[0], w[1]))
                .fold(f64::INFINITY, f64::min);
            let (got, _) = chunks.nearest(q, k as usize % chunks.boxes.len());
            assert_eq!(got, brute, "{q:?}");
        }
    }

    #[test]
    fn many_arcs_get_at_least_one_segment_each() {
        let points: Vec<(f64, f64)> = (0..3000)
            .map(|i| (f64::from(i) / 3.0, if i % 2 == 0 { 0.0 } else { 30.0 }))
            .collect();
        let key = project(Some(CurveKind::CoonsN), &points);
        let c = compare(&key, &key, DEFAULT_TOLERANCE).unwrap();
        assert!(c.max < 1e-9, "{c:?}");
    }
}
