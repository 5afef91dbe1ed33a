//! What the canvas marks on a whole curve: its extremes, inflections, cusps and tight box, the
//! curvature comb, and the continuity of each join (`curvelab_core::Curve::features`, `comb`,
//! `joins`).

use curvelab_core::{Axis, Mark};
use serde::Serialize;
use ts_rs::TS;

use super::{JoinDto, ProfileRequest};
use crate::dto::{xy, Xy};
use crate::error::CmdResult;

/// A marked place of the curve: arc `arc` at `t`, at `point`.
#[derive(Debug, Clone, Serialize, TS)]
#[ts(rename = "Mark")]
pub struct MarkDto {
    arc: usize,
    t: f64,
    point: Xy,
}

impl From<Mark> for MarkDto {
    fn from(m: Mark) -> Self {
        Self {
            arc: m.arc,
            t: m.t,
            point: xy(m.point),
        }
    }
}

/// An extreme in x (a vertical tangent) or in y (a horizontal one).
#[derive(Debug, Clone, Serialize, TS)]
#[ts(rename = "Extreme")]
pub struct ExtremeDto {
    at: MarkDto,
    axis: Axis,
}

/// One tooth of the curvature comb: from the curve at `base` to `tip`, away from the centre of
/// curvature, `|κ|·scale` long.
#[derive(Debug, Clone, Serialize, TS)]
#[ts(rename = "Tooth")]
pub struct ToothDto {
    t: f64,
    base: Xy,
    tip: Xy,
}

/// Everything the canvas can mark on a whole curve.
#[derive(Debug, Clone, Serialize, TS)]
#[serde(rename_all = "camelCase")]
pub struct CurveMarks {
    /// The extremes in x and y, arc after arc.
    extremes: Vec<ExtremeDto>,
    /// Where the curve changes the way it turns.
    inflections: Vec<MarkDto>,
    /// Where it stops and goes on.
    cusps: Vec<MarkDto>,
    /// The tight bounding box: lowest and highest corner.
    bounds: [Xy; 2],
    /// Each arc's comb teeth in order of t; null where the curve stops.
    comb: Vec<Vec<Option<ToothDto>>>,
    /// Canvas units of tooth per unit of curvature.
    comb_scale: f64,
    /// How each pair of neighbouring arcs meets.
    joins: Vec<JoinDto>,
}

/// About how many comb teeth a whole curve gets: the arcs share them, 8 to 48 steps each.
const COMB_TEETH: usize = 480;

/// The marks of the curve of `request` (see [`CurveMarks`]).
pub fn mark_curve(request: ProfileRequest) -> CmdResult<CurveMarks> {
    let curve = request.to_curve()?;
    let f = curve.features();
    let steps = (COMB_TEETH / curve.arc_count().max(1)).clamp(8, 48);
    let comb = curve.comb(steps + 1);
    Ok(CurveMarks {
        extremes: f
            .extremes
            .into_iter()
            .map(|e| ExtremeDto {
                at: e.at.into(),
                axis: e.axis,
            })
            .collect(),
        inflections: f.inflections.into_iter().map(MarkDto::from).collect(),
        cusps: f.cusps.into_iter().map(MarkDto::from).collect(),
        bounds: [xy(f.bounds[0]), xy(f.bounds[1])],
        comb: comb
            .arcs
            .into_iter()
            .map(|arc| {
                arc.into_iter()
                    .map(|tooth| {
                        tooth.map(|t| ToothDto {
                            t: t.t,
                            base: xy(t.base),
                            tip: xy(t.tip),
                        })
                    })
                    .collect()
            })
            .collect(),
        comb_scale: comb.scale,
        joins: curve.joins().into_iter().map(JoinDto::from).collect(),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn an_s_curve_is_marked_with_its_inflection_box_and_comb() {
        let request: ProfileRequest = serde_json::from_str(
            r#"{"curve":"bezier-3","points":[[0,0],[100,100],[200,-100],[300,0]]}"#,
        )
        .expect("a request");
        let marks = mark_curve(request).expect("marks");
        let json = serde_json::to_value(&marks).expect("JSON");
        assert_eq!(
            json["inflections"].as_array().map(Vec::len),
            Some(1),
            "{json}"
        );
        assert_eq!(json["extremes"].as_array().map(Vec::len), Some(2), "{json}");
        assert_eq!(json["extremes"][0]["axis"], "y");
        assert_eq!(json["comb"][0].as_array().map(Vec::len), Some(49));
        assert!(json["combScale"].as_f64().is_some_and(|s| s > 0.0));
        assert_eq!(json["bounds"][0][0], 0.0);
        assert_eq!(json["joins"].as_array().map(Vec::len), Some(0));
    }
}
