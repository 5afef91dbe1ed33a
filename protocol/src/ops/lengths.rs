//! The length of the curve from its start to each of its samples: the point list's `s` column.

use crate::dto::CurveDto;
use crate::error::CmdResult;

/// The length from the curve's start to each sample of `project` sampled as its `arcs` say, in
/// the order of the samples (the order of `sample_curve`'s reply and of the file's `C` rows),
/// measured in one walk along them ([`curvelab_core::Curve::lengths_at`]).
///
/// # Errors
/// An invalid curve or sampling, as `sample_curve`.
pub fn sample_lengths(project: &CurveDto) -> CmdResult<Vec<f64>> {
    let curve = project.curve()?;
    let samples = curvelab_core::sample(&curve, &project.arcs)?;
    Ok(curve.lengths_at(&samples)?)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_straight_bezier_is_500_long_at_its_last_sample() {
        // From (100, 100) to (400, 500), Δt = 0.01: s = 500·t.
        let line = CurveDto {
            curve: "bezier-1".to_owned(),
            points: vec![[100.0, 100.0], [400.0, 500.0]],
            arcs: Vec::new(),
            moved: None,
            settings: None,
        };
        let s = sample_lengths(&line).expect("lengths");
        assert_eq!(s.len(), 101, "{s:?}");
        for (k, v) in s.iter().enumerate() {
            assert!((v - 5.0 * k as f64).abs() < 1e-9, "sample {k}: {v}");
        }
        let bad = CurveDto {
            points: vec![[100.0, 100.0]],
            ..line
        };
        assert!(sample_lengths(&bad).is_err(), "one point is no line");
    }
}
