//! Sampling arcs at `t_k = k·Δt`, ending at exactly t = 1, or as many samples spaced evenly
//! along the arc's length.

use std::ops::Range;

use crate::checked::checked_number;
use crate::curve::check_t;
use crate::{length, Curve, Error, Point, Result, MAX_SAMPLES};

/// One computed point of the curve: which arc, at which t, and where.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Sample {
    /// Index of the arc, from 0.
    pub arc: usize,
    /// Parameter in [0, 1].
    pub t: f64,
    /// The point of the curve at `t`.
    pub point: Point,
}

/// A validated sampling step Δt, in [`Step::MIN`, `Step::MAX`].
///
/// In JSON it is a plain number; deserializing validates it like [`Step::new`].
#[derive(Debug, Clone, Copy, PartialEq, PartialOrd, serde::Serialize, serde::Deserialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
#[cfg_attr(feature = "ts", ts(type = "number"))]
#[serde(try_from = "f64", into = "f64")]
pub struct Step(f64);

impl Step {
    /// The smallest step, 0.0001 (10 001 samples per arc).
    pub const MIN: f64 = 1e-4;
    /// The largest step, 1 (just both ends of the arc).
    pub const MAX: f64 = 1.0;
    /// The paper's default step (see the crate docs), 0.01.
    pub const DEFAULT: Self = Self(0.01);

    /// The step `dt`.
    ///
    /// # Errors
    /// [`Error::BadStep`] unless `dt` is a number in [0.0001, 1].
    pub fn new(dt: f64) -> Result<Self> {
        if (Self::MIN..=Self::MAX).contains(&dt) {
            Ok(Self(dt))
        } else {
            Err(Error::BadStep(dt))
        }
    }

    /// The step as a number.
    pub fn get(self) -> f64 {
        self.0
    }

    /// `dt = m / 10^d` exactly (as the nearest double), when `dt` is a short decimal.
    fn decimal(self) -> Option<(u64, i32)> {
        (0..=12).find_map(|d| {
            let p = 10f64.powi(d);
            let m = (self.0 * p).round();
            (m >= 1.0 && m / p == self.0).then_some((m as u64, d))
        })
    }

    /// How many values [`step_ts`] gives (at most 10 001).
    pub fn count(self) -> usize {
        match self.decimal() {
            Some((m, d)) => 10u64.pow(d as u32).div_ceil(m) as usize + 1,
            None => {
                let mut k = (1.0 / self.0).floor() as usize;
                // Drop a last k·dt that is 1 but for rounding, so that t = 1 is not doubled.
                while k > 0 && k as f64 * self.0 >= 1.0 - 1e-9 * self.0 {
                    k -= 1;
                }
                k + 2
            }
        }
    }
}

checked_number!(Step(f64), default Step::DEFAULT);

/// A validated spacing Δs along the curve, in canvas units: a positive finite length.
#[derive(Debug, Clone, Copy, PartialEq, PartialOrd, serde::Serialize, serde::Deserialize)]
#[serde(try_from = "f64", into = "f64")]
pub struct Spacing(f64);

impl Spacing {
    /// The spacing `ds`.
    ///
    /// # Errors
    /// [`Error::BadSpacing`] unless `ds` is a finite number above 0.
    pub fn new(ds: f64) -> Result<Self> {
        if ds.is_finite() && ds > 0.0 {
            Ok(Self(ds))
        } else {
            Err(Error::BadSpacing(ds))
        }
    }

    /// The spacing as a number.
    pub fn get(self) -> f64 {
        self.0
    }
}

checked_number!(Spacing(f64), default Spacing(10.0));

/// Samples every arc of `curve` at equal steps in length: at the lengths `0, Δs, 2Δs, …` along
/// each arc and at its end (the last piece of an arc is shorter, as the last step of
/// [`step_ts`] is), each sample with its arc and t. The dots lie `Δs` apart along the curve
/// where sampling at equal steps in t bunches them up and spreads them out.
///
/// # Errors
/// [`Error::TooManySamples`] when the arcs are so long for `ds` that the samples would exceed
/// [`MAX_SAMPLES`] (checked from the arcs' lengths before any sample is placed).
pub fn sample_by_length(curve: &Curve, ds: Spacing) -> Result<Vec<Sample>> {
    let counts: Vec<f64> = (0..curve.arc_count())
        .map(|arc| (length::arc_length(curve, arc, 1.0) / ds.0).ceil() + 1.0)
        .collect();
    let total: f64 = counts.iter().sum();
    if total.is_nan() || total > MAX_SAMPLES as f64 {
        return Err(Error::TooManySamples {
            requested: if total.is_finite() {
                total as usize
            } else {
                usize::MAX
            },
            limit: MAX_SAMPLES,
        });
    }
    let sampling: Vec<ArcSampling> = counts
        .iter()
        .enumerate()
        .map(|(arc, &count)| {
            // A bracket for each few samples: enough to start each search close by.
            let grid = ((count as usize) / 4).clamp(8, 4096);
            ArcSampling::Ts(length::length_step_ts(curve, arc, ds.0, grid))
        })
        .collect();
    sample(curve, &sampling)
}

/// The parameters `0, Δt, 2Δt, …` below 1, then exactly 1.
///
/// Each `t_k` is computed from `k`, never accumulated. When Δt is a short
/// decimal (as the slider's and the files' are), `Δt = m/10^d`, and
/// `t_k = (k·m)/10^d` is the double nearest the exact `k·Δt`: with Δt = 0.01,
/// `t_57` is 0.57 rather than `57 × 0.01 = 0.5700000000000001`. Otherwise
/// `t_k = k·Δt` in floating point. Δt = 0.03 gives 0, 0.03, …, 0.99, 1.
pub fn step_ts(step: Step) -> Vec<f64> {
    let count = step.count();
    let mut ts = Vec::with_capacity(count);
    match step.decimal() {
        Some((m, d)) => {
            let p = 10f64.powi(d);
            ts.extend((0..count as u64 - 1).map(|k| (k * m) as f64 / p));
        }
        None => ts.extend((0..count - 1).map(|k| k as f64 * step.0)),
    }
    ts.push(1.0);
    ts
}

/// The rest of an arc whose Δt changed at `from` while it was being plotted:
/// `from, from + Δt, from + 2Δt, …` below 1, then exactly 1.
///
/// Each value is `from + t_k` with `t_k` from [`step_ts`], so nothing is
/// accumulated. `from = 1` gives just `[1]`.
///
/// # Errors
/// [`Error::BadParameter`] unless `from` is a number in [0, 1].
pub fn step_ts_from(from: f64, step: Step) -> Result<Vec<f64>> {
    check_t(from)?;
    let below_one = 1.0 - 1e-9 * step.get();
    let mut ts: Vec<f64> = step_ts(step)
        .into_iter()
        .map(|t| from + t)
        .take_while(|&t| t < below_one)
        .collect();
    ts.push(1.0);
    Ok(ts)
}

/// How one arc is sampled. In JSON: `{"step": 0.01}`, `{"even": 0.01}` or `{"ts": [0, 0.5, 1]}`.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
#[serde(rename_all = "lowercase")]
pub enum ArcSampling {
    /// At `0, Δt, 2Δt, …, 1`, see [`step_ts`].
    Step(Step),
    /// As many samples as [`ArcSampling::Step`] with this Δt takes, spaced evenly along the arc:
    /// equal steps Δs in length instead of equal steps in t (see [`Curve::even_ts`]), so that
    /// the same number of dots shows where the curve runs fast and where slowly.
    Even(Step),
    /// At these values of t, in this order (replaying a file's `C` rows);
    /// each must be a number in [0, 1].
    Ts(Vec<f64>),
}

impl Default for ArcSampling {
    fn default() -> Self {
        Self::Step(Step::DEFAULT)
    }
}

/// Samples every arc of `curve`: `sampling[j]` says how arc j is sampled;
/// when `sampling` is shorter than the number of arcs its last entry is used
/// for the remaining arcs, and an empty slice means [`Step::DEFAULT`]
/// everywhere. Samples come arc by arc, in the order of their t.
///
/// # Errors
/// [`Error::BadParameter`] for an explicit t outside [0, 1], and
/// [`Error::TooManySamples`] when the samples would exceed [`MAX_SAMPLES`]
/// (checked before anything is computed).
pub fn sample(curve: &Curve, sampling: &[ArcSampling]) -> Result<Vec<Sample>> {
    let sampling = resolve(sampling);
    let mut out = Vec::with_capacity(total(curve, sampling)?);
    for_each_arc(curve, sampling, |arc, ts, pts| {
        out.extend(
            ts.iter()
                .zip(pts)
                .map(|(&t, &point)| Sample { arc, t, point }),
        );
    });
    Ok(out)
}

/// As [`sample`], but writes the samples flat as `[arc, t, x, y, arc, t, x, y, …]`
/// into `out` (its old contents are replaced), for sending as bytes.
/// Returns the number of samples.
///
/// # Errors
/// As [`sample`]; `out` is left empty then.
pub fn sample_into(curve: &Curve, sampling: &[ArcSampling], out: &mut Vec<f64>) -> Result<usize> {
    out.clear();
    let sampling = resolve(sampling);
    let count = total(curve, sampling)?;
    out.reserve_exact(4 * count);
    for_each_arc(curve, sampling, |arc, ts, pts| {
        for (&t, p) in ts.iter().zip(pts) {
            out.extend_from_slice(&[arc as f64, t, p.x, p.y]);
        }
    });
    Ok(count)
}

/// Like [`sample_into`], but writes only the samples of the arcs in `arcs`
/// (clamped to the curve's arcs): after one point moved, the arcs
/// [`CurveKind::arcs_shaped_by`](crate::CurveKind::arcs_shaped_by) it are all
/// that need sampling again. The whole request is validated as for
/// [`sample_into`]. Returns the number of samples written.
///
/// # Errors
/// As [`sample_into`].
pub fn sample_arcs_into(
    curve: &Curve,
    sampling: &[ArcSampling],
    arcs: Range<usize>,
    out: &mut Vec<f64>,
) -> Result<usize> {
    out.clear();
    let sampling = resolve(sampling);
    total(curve, sampling)?;
    let arcs = arcs.start.min(curve.arc_count())..arcs.end.min(curve.arc_count());
    for_arcs(curve, sampling, arcs, |arc, ts, pts| {
        for (&t, p) in ts.iter().zip(pts) {
            out.extend_from_slice(&[arc as f64, t, p.x, p.y]);
        }
    });
    Ok(out.len() / 4)
}

const DEFAULT_SAMPLING: [ArcSampling; 1] = [ArcSampling::Step(Step::DEFAULT)];

/// The sampling list with the empty case replaced by the default.
fn resolve(sampling: &[ArcSampling]) -> &[ArcSampling] {
    if sampling.is_empty() {
        &DEFAULT_SAMPLING
    } else {
        sampling
    }
}

/// How `arc` is sampled: its own entry or the last one.
fn pick(sampling: &[ArcSampling], arc: usize) -> &ArcSampling {
    &sampling[arc.min(sampling.len() - 1)]
}

/// Validates a (non-empty) request and counts its samples.
fn total(curve: &Curve, sampling: &[ArcSampling]) -> Result<usize> {
    let arcs = curve.arc_count();
    for s in sampling.iter().take(arcs) {
        if let ArcSampling::Ts(ts) = s {
            ts.iter().try_for_each(|&t| check_t(t))?;
        }
    }
    let total = (0..arcs)
        .map(|arc| match pick(sampling, arc) {
            ArcSampling::Step(step) | ArcSampling::Even(step) => step.count(),
            ArcSampling::Ts(ts) => ts.len(),
        })
        .fold(0usize, usize::saturating_add);
    if total > MAX_SAMPLES {
        return Err(Error::TooManySamples {
            requested: total,
            limit: MAX_SAMPLES,
        });
    }
    Ok(total)
}

/// Hands each arc's t values and points to `emit`, for a request [`total`] accepted.
fn for_each_arc(
    curve: &Curve,
    sampling: &[ArcSampling],
    emit: impl FnMut(usize, &[f64], &[Point]),
) {
    for_arcs(curve, sampling, 0..curve.arc_count(), emit);
}

/// [`for_each_arc`] for the arcs in `arcs` only.
fn for_arcs(
    curve: &Curve,
    sampling: &[ArcSampling],
    arcs: Range<usize>,
    mut emit: impl FnMut(usize, &[f64], &[Point]),
) {
    let mut cached: Option<(Step, Vec<f64>)> = None;
    let mut even: Vec<f64>;
    let mut pts = Vec::new();
    for arc in arcs {
        let ts: &[f64] = match pick(sampling, arc) {
            ArcSampling::Even(step) => {
                even = length::even_ts(curve, arc, step.count());
                &even
            }
            ArcSampling::Step(step) => {
                if cached.as_ref().is_none_or(|(s, _)| s != step) {
                    cached = Some((*step, step_ts(*step)));
                }
                cached.as_ref().map_or(&[], |(_, ts)| ts.as_slice())
            }
            ArcSampling::Ts(ts) => ts,
        };
        pts.clear();
        pts.resize(ts.len(), Point::default());
        curve.points_unchecked(arc, ts, &mut pts);
        emit(arc, ts, &pts);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_changed_step_continues_from_the_current_t_to_exactly_one() {
        let ts = step_ts_from(0.37, Step::new(0.25).expect("valid step")).expect("valid from");
        assert_eq!(ts, vec![0.37, 0.62, 0.87, 1.0], "ts: {ts:?}");
        let end = step_ts_from(1.0, Step::DEFAULT).expect("t = 1 is valid");
        assert_eq!(end, vec![1.0], "from the end: {end:?}");
        assert!(
            step_ts_from(1.5, Step::DEFAULT).is_err(),
            "t beyond 1 is refused"
        );
    }
    use crate::{CurveKind, MAX_POINTS};

    #[test]
    fn samples_by_length_are_one_spacing_apart_along_each_arc() {
        let c = figure8();
        let samples = sample_by_length(&c, Spacing::new(7.5).unwrap()).unwrap();
        for arc in 0..c.arc_count() {
            let own: Vec<&Sample> = samples.iter().filter(|s| s.arc == arc).collect();
            assert_eq!((own[0].t, own[own.len() - 1].t), (0.0, 1.0), "arc {arc}");
            let lengths: Vec<f64> = own.iter().map(|s| c.length_to(arc, s.t).unwrap()).collect();
            let before = c.length_to(arc, 0.0).unwrap();
            for (k, s) in lengths[..lengths.len() - 1].iter().enumerate() {
                assert!(
                    (s - before - 7.5 * k as f64).abs() < 1e-9,
                    "arc {arc}, k = {k}: {s}"
                );
            }
            let last = lengths[lengths.len() - 1] - lengths[lengths.len() - 2];
            assert!(
                last > 0.0 && last <= 7.5 + 1e-9,
                "arc {arc}: last piece {last}"
            );
        }
        assert!(matches!(Spacing::new(0.0), Err(Error::BadSpacing(_))));
        assert!(matches!(Spacing::new(f64::NAN), Err(Error::BadSpacing(_))));
        assert!(matches!(
            sample_by_length(&c, Spacing::new(1e-9).unwrap()),
            Err(Error::TooManySamples { .. })
        ));
    }

    #[test]
    fn even_sampling_takes_as_many_samples_as_its_step() {
        let c = figure8();
        let step = Step::new(0.05).unwrap();
        let even = sample(&c, &[ArcSampling::Even(step)]).unwrap();
        let by_t = sample(&c, &[ArcSampling::Step(step)]).unwrap();
        assert_eq!(even.len(), by_t.len());
        // The gaps between neighbours of one arc are equal along the curve, not in t.
        let arc0: Vec<f64> = even
            .iter()
            .filter(|s| s.arc == 0)
            .map(|s| c.length_to(0, s.t).unwrap())
            .collect();
        let gap = arc0[1] - arc0[0];
        assert!(
            arc0.windows(2).all(|w| (w[1] - w[0] - gap).abs() < 1e-9),
            "{arc0:?}"
        );
        let mut flat = Vec::new();
        sample_into(&c, &[ArcSampling::Even(step)], &mut flat).unwrap();
        assert_eq!(flat.len(), 4 * even.len());
        assert_eq!(flat[1..4], [even[0].t, even[0].point.x, even[0].point.y]);
    }

    fn figure8() -> Curve {
        // Six points with their vectors: five Hermite arcs.
        let placed: Vec<Point> = (0..6)
            .flat_map(|i| {
                let p = Point::new(100.0 + 150.0 * i as f64, 200.0 + 50.0 * (i % 2) as f64);
                [p, Point::new(p.x + 60.0, p.y + 80.0)]
            })
            .collect();
        Curve::new(CurveKind::HermiteN, &placed).unwrap()
    }

    #[test]
    fn step_ts_end_at_exactly_one_and_are_not_accumulated() {
        let ts = step_ts(Step::DEFAULT);
        assert_eq!(ts.len(), 101, "0.00 … 1.00");
        assert_eq!((ts[0], ts[57], ts[100]), (0.0, 0.57, 1.0), "t_57 is 0.57");
        let ts = step_ts(Step::new(0.03).unwrap());
        assert_eq!(ts.len(), 35, "0, 0.03, …, 0.99, 1");
        assert_eq!((ts[33], ts[34]), (0.99, 1.0), "last two");
        assert_eq!(step_ts(Step::new(1.0).unwrap()), vec![0.0, 1.0], "Δt = 1");
        let fine = step_ts(Step::new(1e-4).unwrap());
        assert_eq!(
            (fine.len(), fine[1], fine[10000]),
            (10001, 1e-4, 1.0),
            "Δt = 1e-4"
        );
        // A step that is no short decimal: 1/7 rounded.
        let odd = Step::new(1.0 / 7.0).unwrap();
        let ts = step_ts(odd);
        assert_eq!(ts.len(), odd.count(), "count agrees");
        assert_eq!(ts.len(), 8, "0, 1/7, …, 6/7, 1: {ts:?}");
        assert_eq!(ts[3], 3.0 * (1.0 / 7.0), "k·Δt");
    }

    #[test]
    fn step_ts_are_increasing_and_within_range_for_many_steps() {
        for k in 1..=1000 {
            let dt = k as f64 / 1000.0;
            let ts = step_ts(Step::new(dt).unwrap());
            assert!(
                ts.windows(2).all(|w| w[0] < w[1]),
                "Δt = {dt}: not increasing"
            );
            assert_eq!(ts.last(), Some(&1.0), "Δt = {dt}: ends at 1");
            let gap = ts[ts.len() - 1] - ts[ts.len() - 2];
            assert!(gap > 1e-9 && gap <= dt + 1e-12, "Δt = {dt}: last gap {gap}");
        }
    }

    #[test]
    fn bad_steps_are_refused() {
        for dt in [0.0, 5e-5, 1.5, -0.01, f64::NAN, f64::INFINITY] {
            assert!(Step::new(dt).is_err(), "Δt = {dt} accepted");
        }
    }

    #[test]
    fn sampling_reads_from_json_with_validation() {
        let s: Vec<ArcSampling> =
            serde_json::from_str(r#"[{"step": 0.02}, {"ts": [0, 0.5, 1]}]"#).unwrap();
        assert_eq!(
            s,
            vec![
                ArcSampling::Step(Step::new(0.02).unwrap()),
                ArcSampling::Ts(vec![0.0, 0.5, 1.0])
            ],
            "parsed {s:?}"
        );
        let bad = serde_json::from_str::<ArcSampling>(r#"{"step": 3}"#);
        assert!(bad.is_err(), "Δt = 3 must not deserialize");
        assert_eq!(
            serde_json::to_string(&Step::DEFAULT).unwrap(),
            "0.01",
            "a plain number"
        );
    }

    #[test]
    fn figure8_samples_each_arc_with_its_own_step() {
        let c = figure8();
        let sampling: Vec<ArcSampling> = (1..=5)
            .map(|k| ArcSampling::Step(Step::new(0.01 * k as f64).unwrap()))
            .collect();
        let s = sample(&c, &sampling).unwrap();
        let per_arc: Vec<usize> = (0..5)
            .map(|a| s.iter().filter(|x| x.arc == a).count())
            .collect();
        assert_eq!(per_arc, vec![101, 51, 35, 26, 21], "samples per arc");
        for arc in 0..5 {
            let first = s.iter().find(|x| x.arc == arc).unwrap();
            let last = s.iter().rev().find(|x| x.arc == arc).unwrap();
            assert_eq!((first.t, last.t), (0.0, 1.0), "arc {arc} spans 0..1");
            assert_eq!(first.point, c.points()[arc], "arc {arc} starts at its P");
            assert_eq!(
                last.point,
                c.points()[arc + 1],
                "arc {arc} ends at the next P"
            );
        }
    }

    #[test]
    fn short_sampling_lists_repeat_their_last_entry() {
        let c = figure8();
        let s = sample(&c, &[ArcSampling::Step(Step::new(0.5).unwrap())]).unwrap();
        assert_eq!(s.len(), 15, "five arcs of three samples");
        let d = sample(&c, &[]).unwrap();
        assert_eq!(d.len(), 505, "default Δt = 0.01");
        let replay = vec![
            ArcSampling::Ts(vec![0.0, 0.37, 1.0]),
            ArcSampling::Ts(vec![0.5]),
        ];
        let s = sample(&c, &replay).unwrap();
        assert_eq!(s.len(), 7, "3 + 1 + 1 + 1 + 1");
        assert_eq!((s[1].arc, s[1].t), (0, 0.37), "replayed t");
        assert_eq!(s[1].point, c.point(0, 0.37).unwrap(), "same point as eval");
    }

    #[test]
    fn bad_replays_and_huge_requests_are_refused() {
        let c = figure8();
        assert_eq!(
            sample(&c, &[ArcSampling::Ts(vec![0.2, 1.2])]),
            Err(Error::BadParameter(1.2)),
            "t = 1.2"
        );
        let pts: Vec<Point> = (0..MAX_POINTS).map(|i| Point::new(i as f64, 0.0)).collect();
        let big = Curve::new(CurveKind::CoonsN, &pts).unwrap();
        let err = sample(&big, &[ArcSampling::Step(Step::new(1e-4).unwrap())]);
        assert_eq!(
            err,
            Err(Error::TooManySamples {
                requested: (MAX_POINTS - 3) * 10001,
                limit: MAX_SAMPLES
            }),
            "a hundred million samples"
        );
    }

    #[test]
    fn flat_samples_match_the_structured_ones() {
        let c = figure8();
        let sampling = [ArcSampling::Step(Step::new(0.1).unwrap())];
        let s = sample(&c, &sampling).unwrap();
        let mut flat = vec![42.0];
        let n = sample_into(&c, &sampling, &mut flat).unwrap();
        assert_eq!((n, flat.len()), (s.len(), 4 * s.len()), "sizes");
        for (k, x) in s.iter().enumerate() {
            let row = &flat[4 * k..4 * k + 4];
            assert_eq!(row, [x.arc as f64, x.t, x.point.x, x.point.y], "row {k}");
        }
    }

    #[test]
    fn sampling_some_arcs_gives_exactly_their_part_of_the_whole() {
        let curve = figure8();
        let sampling = [
            ArcSampling::Step(Step::new(0.05).unwrap()),
            ArcSampling::Ts(vec![0.0, 0.3, 1.0]),
            ArcSampling::Step(Step::DEFAULT),
        ];
        let mut whole = Vec::new();
        sample_into(&curve, &sampling, &mut whole).unwrap();
        for arcs in [0..1, 1..3, 2..5, 4..5, 3..3, 4..9] {
            let mut part = Vec::new();
            let n = sample_arcs_into(&curve, &sampling, arcs.clone(), &mut part).unwrap();
            let want: Vec<f64> = whole
                .chunks(4)
                .filter(|s| arcs.contains(&(s[0] as usize)))
                .flatten()
                .copied()
                .collect();
            assert_eq!(n * 4, part.len(), "count for arcs {arcs:?}");
            assert!(
                part == want,
                "arcs {arcs:?}: {} values, want {}",
                part.len(),
                want.len()
            );
        }
        let bad = [ArcSampling::Ts(vec![0.5, 2.0])];
        assert!(
            sample_arcs_into(&curve, &bad, 3..4, &mut Vec::new()).is_err(),
            "the whole request is validated, not only the arcs asked for"
        );
    }
}
