//! The curve operations: the kinds, sampling and evaluation.

use curvelab_core::{
    basis, step_ts_from, ArcRule, Construction, Continuity, Conversion, CurveFamily, CurveKind,
    Frame, Join, PartNames, Setting, Step, Vec2,
};
use serde::{Deserialize, Serialize};
use ts_rs::TS;

use crate::dto::{xy, CurveDto, CurveSettings, Xy};
use crate::error::CmdResult;

/// What the UI needs to know about a curve type to let the user place its points.
#[derive(Debug, Clone, Serialize, TS)]
#[serde(rename_all = "camelCase")]
pub struct KindInfo {
    #[ts(as = "CurveKind")]
    id: &'static str,
    label: &'static str,
    family: CurveFamily,
    has_vectors: bool,
    fixed_points: Option<usize>,
    min_points: usize,
    /// The most control points P the core takes for this kind: the interface's limit too.
    max_points: usize,
    // The rest of the kind's rules, so that the interface keeps none of its own.
    /// Entries of the placed list per control point (a Hermite point and its vector tip: 2).
    entries_per_point: usize,
    /// How many arcs the points make.
    arcs: ArcRule,
    /// Listed under interpolation (the curve passes through its points), else approximation.
    interpolates: bool,
    /// The n-point kind of the same family, which a file of another point count is read as.
    n_kind: CurveKind,
    /// The letters of the list's and the canvas's labels.
    parts: PartNames,
    /// The settings of the whole curve besides its points, as the controls offer them.
    settings: Vec<SettingInfo>,
    /// The exact conversions to other types, each for curves of so many points.
    conversions: &'static [Conversion],
}

/// One setting of a kind (see [`curvelab_core::Setting`]): its key, range, default and the
/// values with names of their own, for a slider with marks.
#[derive(Debug, Clone, Serialize, TS)]
pub struct SettingInfo {
    key: Setting,
    min: f64,
    max: f64,
    default: f64,
    named: &'static [f64],
}

impl From<Setting> for SettingInfo {
    fn from(key: Setting) -> Self {
        let (min, max) = key.range();
        Self {
            key,
            min,
            max,
            default: key.default_value(),
            named: key.named_values(),
        }
    }
}

/// The app's version.
pub const fn app_version() -> &'static str {
    env!("CARGO_PKG_VERSION")
}

/// The curve types with their placement rules and settings.
pub fn curve_kinds() -> Vec<KindInfo> {
    CurveKind::ALL
        .into_iter()
        .map(|k| KindInfo {
            id: k.id(),
            label: k.label(),
            family: k.family(),
            has_vectors: k.has_vectors(),
            fixed_points: k.fixed_points(),
            min_points: k.min_points(),
            max_points: k.max_points(),
            entries_per_point: k.entries_per_point(),
            arcs: k.arc_rule(),
            interpolates: k.interpolates(),
            n_kind: k.n_kind(),
            parts: k.part_names(),
            settings: k
                .settings()
                .iter()
                .copied()
                .map(SettingInfo::from)
                .collect(),
            conversions: k.conversions(),
        })
        .collect()
}

/// Every sample of the curve as flat quadruples `[arc, t, x, y]`; with `moved`, only those of
/// the arcs that entry shapes.
pub fn sample_flat(request: &CurveDto) -> CmdResult<Vec<f64>> {
    let curve = request.curve()?;
    let mut flat = Vec::new();
    match request.moved {
        Some(entry) => {
            let kind = request.kind()?;
            let per = kind.entries_per_point();
            let arcs = kind.arcs_shaped_by(entry / per, request.points.len() / per);
            curvelab_core::sample_arcs_into(&curve, &request.arcs, arcs, &mut flat)?;
        }
        None => {
            curvelab_core::sample_into(&curve, &request.arcs, &mut flat)?;
        }
    }
    Ok(flat)
}

/// A change of Δt in the middle of an arc.
#[derive(Debug, Clone, Copy, Deserialize, TS)]
pub struct StepFrom {
    from: f64,
    step: f64,
}

/// `from, from + Δt, from + 2Δt, …` ending at exactly 1.
pub fn step_ts(request: StepFrom) -> CmdResult<Vec<f64>> {
    Ok(step_ts_from(request.from, Step::new(request.step)?)?)
}

/// One arc at one t, as the UI asks for it.
#[derive(Debug, Clone, Deserialize, TS)]
pub struct EvalRequest {
    #[ts(as = "CurveKind")]
    curve: String,
    points: Vec<Xy>,
    arc: usize,
    t: f64,
    /// Whether to build the whole construction; without it a Bézier's has only its control
    /// points (level 0), which is all the formula panel needs: the full de Casteljau scheme of
    /// a 200-point curve is 20 000 points on every drag step.
    #[serde(default)]
    #[ts(optional)]
    construction: Option<bool>,
    /// The curve's settings besides its points (see [`CurveDto::settings`]).
    #[serde(default)]
    #[ts(optional)]
    settings: Option<CurveSettings>,
}

/// Everything about one point of the curve: where, which way, who pulls how much, how it is built.
#[derive(Debug, Clone, Serialize, TS)]
#[serde(rename_all = "camelCase")]
pub struct Evaluation {
    point: Xy,
    derivative: Xy,
    weights: Vec<f64>,
    weighted: Vec<usize>,
    basis: Vec<f64>,
    construction: ConstructionDto,
    r_points: Vec<Xy>,
    /// The length of the curve from its start (arc 0, t = 0) to this point, in canvas units.
    length: f64,
    /// The length of the whole curve.
    total_length: f64,
    /// The tangent, normal, curvature and osculating circle here; null where the curve stops.
    frame: Option<FrameDto>,
}

/// The moving frame at one point of the curve (`curvelab_core::Frame`), as the UI draws it.
#[derive(Debug, Clone, Serialize, TS)]
#[serde(rename_all = "camelCase")]
#[ts(rename = "Frame")]
pub struct FrameDto {
    /// The unit tangent, the direction of increasing t.
    tangent: Xy,
    /// The unit normal, the tangent turned a quarter to the left.
    normal: Xy,
    /// The signed curvature κ (1 / canvas units), positive turning left (counter-clockwise).
    curvature: f64,
    /// The radius of curvature 1/|κ|; null where the curve is straight.
    radius: Option<f64>,
    /// The centre of the osculating circle; null where the curve is straight.
    centre: Option<Xy>,
}

impl From<Frame> for FrameDto {
    fn from(f: Frame) -> Self {
        Self {
            tangent: [f.tangent.x, f.tangent.y],
            normal: [f.normal.x, f.normal.y],
            curvature: f.curvature,
            radius: f.circle.map(|c| c.radius),
            centre: f.circle.map(|c| xy(c.centre)),
        }
    }
}

/// The point, derivative, basis weights and construction of one arc at t.
pub fn eval_curve(request: EvalRequest) -> CmdResult<Evaluation> {
    let curve = CurveDto::unsampled(request.curve, request.points, request.settings).curve()?;
    let eval = curve.eval(request.arc, request.t)?;
    Ok(Evaluation {
        point: xy(eval.point),
        derivative: [eval.derivative.x, eval.derivative.y],
        weights: eval.weights,
        weighted: eval.weighted,
        basis: eval.basis,
        construction: if request.construction.unwrap_or(true)
            || curve.kind().family() != CurveFamily::Bezier
        {
            curve.construction(request.arc, request.t)?.into()
        } else {
            ConstructionDto::Bezier {
                levels: vec![curve.points().into_iter().map(xy).collect()],
            }
        },
        r_points: curve.r_points().into_iter().map(xy).collect(),
        length: curve.length_to(request.arc, request.t)?,
        total_length: curve.length(),
        frame: curve.frame(request.arc, request.t)?.map(FrameDto::from),
    })
}

/// [`Construction`] with every point and vector as `[x, y]`, as the UI draws it.
#[derive(Debug, Clone, Serialize, TS)]
#[serde(tag = "type", rename_all = "lowercase")]
#[ts(rename = "Construction")]
pub enum ConstructionDto {
    /// The de Casteljau levels at t: `levels[0]` are the control points, the last level is the
    /// single point at t.
    Bezier {
        /// Levels of the de Casteljau scheme.
        levels: Vec<Vec<Xy>>,
    },
    /// The arc's two points and their tangent vectors (not the tips).
    Hermite {
        /// Start point `P_j`.
        p0: Xy,
        /// End point `P_(j+1)`.
        p1: Xy,
        /// Tangent at the start, `V_j = tip_j − P_j`.
        v0: Xy,
        /// Tangent at the end, `V_(j+1)`.
        v1: Xy,
    },
    /// The arc's four control points and its start and end `R(j)`, `R(j+1)`.
    Coons {
        /// `P_j..P_(j+3)`.
        controls: Vec<Xy>,
        /// `R(j)`.
        r0: Xy,
        /// `R(j+1)`.
        r1: Xy,
    },
}

impl From<Construction> for ConstructionDto {
    fn from(c: Construction) -> Self {
        match c {
            Construction::Bezier { levels } => Self::Bezier {
                levels: levels
                    .into_iter()
                    .map(|l| l.into_iter().map(xy).collect())
                    .collect(),
            },
            Construction::Hermite { p0, p1, v0, v1 } => Self::Hermite {
                p0: xy(p0),
                p1: xy(p1),
                v0: [v0.x, v0.y],
                v1: [v1.x, v1.y],
            },
            Construction::Coons { controls, r0, r1 } => Self::Coons {
                controls: controls.into_iter().map(xy).collect(),
                r0: xy(r0),
                r1: xy(r1),
            },
        }
    }
}

/// A whole curve, for its speed and curvature over every arc.
#[derive(Debug, Clone, Deserialize, TS)]
pub struct ProfileRequest {
    #[ts(as = "CurveKind")]
    curve: String,
    points: Vec<Xy>,
    /// The curve's settings besides its points (see [`CurveDto::settings`]).
    #[serde(default)]
    #[ts(optional)]
    settings: Option<CurveSettings>,
}

impl ProfileRequest {
    /// The curve the request describes.
    pub(crate) fn to_curve(&self) -> CmdResult<curvelab_core::Curve> {
        CurveDto::unsampled(self.curve.clone(), self.points.clone(), self.settings).curve()
    }
}

/// How fast the curve runs and how much it bends, arc by arc, for the formula panel's plots.
#[derive(Debug, Clone, Serialize, TS)]
#[serde(rename_all = "camelCase")]
pub struct Profile {
    /// One entry per arc, in order.
    arcs: Vec<ArcProfile>,
    /// The largest speed of all arcs.
    max_speed: f64,
    /// How each pair of neighbouring arcs meets, in order (none for one arc).
    joins: Vec<JoinDto>,
}

/// What the core measured where arc `arc` ends and the next begins (`curvelab_core::Join`).
#[derive(Debug, Clone, Serialize, TS)]
#[ts(rename = "Join")]
pub struct JoinDto {
    arc: usize,
    point: Xy,
    continuity: Continuity,
    gap: f64,
    /// The first derivatives: the end of arc `arc`, the start of the next.
    d1: [Xy; 2],
    /// The second derivatives, likewise.
    d2: [Xy; 2],
    /// The angle between the first derivatives, in degrees.
    angle: f64,
    /// The curve stops at the join (a first derivative is zero).
    stops: bool,
}

impl From<Join> for JoinDto {
    fn from(j: Join) -> Self {
        let v = |v: Vec2| [v.x, v.y];
        Self {
            arc: j.arc,
            point: xy(j.point),
            continuity: j.continuity,
            gap: j.gap,
            d1: [v(j.d1[0]), v(j.d1[1])],
            d2: [v(j.d2[0]), v(j.d2[1])],
            angle: j.angle,
            stops: j.stops,
        }
    }
}

/// One arc's speed and curvature at equal steps of t from 0 to 1.
#[derive(Debug, Clone, Serialize, TS)]
pub struct ArcProfile {
    ts: Vec<f64>,
    /// `|C′(t)|`, the speed, in canvas units per unit of t.
    speed: Vec<f64>,
    /// The signed curvature κ(t); null where the curve stops (`C′ = 0`).
    curvature: Vec<Option<f64>>,
}

/// About how many values the profile of a whole curve holds: the arcs share them, 4 to 64 each.
const PROFILE_SAMPLES: usize = 2048;

/// The speed and curvature of every arc, at `PROFILE_SAMPLES / arcs` (4 … 64) steps of t each.
pub fn profile_curve(request: ProfileRequest) -> CmdResult<Profile> {
    let curve = request.to_curve()?;
    let arcs = curve.arc_count();
    let steps = (PROFILE_SAMPLES / arcs.max(1)).clamp(4, 64);
    let ts = curvelab_core::step_ts(Step::new(1.0 / steps as f64)?);
    let mut max_speed: f64 = 0.0;
    let mut out = Vec::with_capacity(arcs);
    for arc in 0..arcs {
        let mut speed = Vec::with_capacity(ts.len());
        let mut curvature = Vec::with_capacity(ts.len());
        for &t in &ts {
            let v = curve.derivative(arc, t)?.length();
            max_speed = max_speed.max(v);
            speed.push(v);
            curvature.push(curve.frame(arc, t)?.map(|f| f.curvature));
        }
        out.push(ArcProfile {
            ts: ts.clone(),
            speed,
            curvature,
        });
    }
    Ok(Profile {
        arcs: out,
        max_speed,
        joins: curve.joins().into_iter().map(JoinDto::from).collect(),
    })
}

/// A Bézier curve whose degree is to be raised by one.
#[derive(Debug, Clone, Deserialize, TS)]
pub struct ElevateRequest {
    #[ts(as = "CurveKind")]
    curve: String,
    points: Vec<Xy>,
}

/// The same curve one degree higher: its type and control points.
#[derive(Debug, Clone, Serialize, TS)]
pub struct Elevated {
    curve: CurveKind,
    points: Vec<Xy>,
}

/// Raises the degree of a Bézier curve by one (see `curvelab_core::Curve::elevated`).
pub fn elevate_curve(request: ElevateRequest) -> CmdResult<Elevated> {
    let (curve, points) = CurveDto::unsampled(request.curve, request.points, None)
        .curve()?
        .elevated()?;
    Ok(Elevated {
        curve,
        points: points.into_iter().map(xy).collect(),
    })
}

/// A curve to put into another type, exactly: the curve and the type it is to become.
#[derive(Debug, Clone, Deserialize, TS)]
pub struct ConvertRequest {
    #[ts(as = "CurveKind")]
    curve: String,
    points: Vec<Xy>,
    /// The curve's settings besides its points (a Catmull-Rom curve's α and τ).
    #[serde(default)]
    #[ts(optional)]
    settings: Option<CurveSettings>,
    /// The type it is to become.
    to: CurveKind,
}

/// The same curve in the other type: its type and placed points (Hermite: each point then the
/// tip of its vector).
#[derive(Debug, Clone, Serialize, TS)]
pub struct Converted {
    curve: CurveKind,
    points: Vec<Xy>,
}

/// Puts a curve into another type where that is exact (see `curvelab_core::Curve::converted`).
pub fn convert_curve(request: ConvertRequest) -> CmdResult<Converted> {
    let points = CurveDto::unsampled(request.curve, request.points, request.settings)
        .curve()?
        .converted(request.to)?;
    Ok(Converted {
        curve: request.to,
        points: points.into_iter().map(xy).collect(),
    })
}

/// Which piece of a Bézier curve cut at t to keep.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize, TS)]
#[serde(rename_all = "lowercase")]
pub enum Piece {
    /// From the start to t.
    First,
    /// From t to the end.
    Second,
}

/// A Bézier curve to cut at `t`, and which piece of it to keep.
#[derive(Debug, Clone, Deserialize, TS)]
pub struct SplitRequest {
    #[ts(as = "CurveKind")]
    curve: String,
    points: Vec<Xy>,
    t: f64,
    keep: Piece,
}

/// Cuts a Bézier curve at t (de Casteljau) and gives the piece asked for: a Bézier curve of the
/// same type with its own control points (see `curvelab_core::Curve::split_at`).
pub fn split_curve(request: SplitRequest) -> CmdResult<Elevated> {
    let dto = CurveDto::unsampled(request.curve, request.points, None);
    let kind = dto.kind()?;
    let [first, second] = dto.curve()?.split_at(request.t)?;
    let points = match request.keep {
        Piece::First => first,
        Piece::Second => second,
    };
    Ok(Elevated {
        curve: kind,
        points: points.into_iter().map(xy).collect(),
    })
}

/// Which basis functions to tabulate: the curve type and, for Bézier, its degree.
#[derive(Debug, Clone, Copy, Deserialize, TS)]
pub struct BasisRequest {
    curve: CurveKind,
    degree: usize,
    samples: usize,
}

/// The basis functions over t in [0, 1], for the formula panel's plot.
#[derive(Debug, Clone, Serialize, TS)]
pub struct BasisTable {
    ts: Vec<f64>,
    /// `values[i][k]`: function i at `ts[k]`.
    values: Vec<Vec<f64>>,
}

/// Tabulates the basis functions of a curve type at `samples` evenly spaced t (2 ..= 1001).
pub fn basis_table(request: BasisRequest) -> CmdResult<BasisTable> {
    let samples = request.samples.clamp(2, 1001);
    let step = Step::new(1.0 / (samples - 1) as f64)?;
    let ts = curvelab_core::step_ts(step);
    let family = request.curve.family();
    let mut values: Vec<Vec<f64>> = Vec::new();
    for &t in &ts {
        for (i, v) in basis(family, request.degree, t)?.into_iter().enumerate() {
            if values.len() <= i {
                values.push(Vec::with_capacity(ts.len()));
            }
            values[i].push(v);
        }
    }
    Ok(BasisTable { ts, values })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::checked_in::assert_checked_in;

    #[test]
    fn the_profile_holds_each_arcs_speed_and_curvature() {
        // The parabola of 200 + 600t, 500 − 800t + 800t²: at t = ½ speed 600 and κ = 1/225.
        let request: ProfileRequest = serde_json::from_value(serde_json::json!({
            "curve": "bezier-2",
            "points": [[200, 500], [500, 100], [800, 500]],
        }))
        .expect("a request");
        let p = profile_curve(request).expect("a profile");
        assert_eq!(p.arcs.len(), 1);
        let a = &p.arcs[0];
        assert_eq!(a.ts.len(), 65, "64 steps for one arc");
        assert!((a.speed[32] - 600.0).abs() < 1e-9, "{}", a.speed[32]);
        let k = a.curvature[32].expect("a moving point");
        assert!((k - 1.0 / 225.0).abs() < 1e-15, "{k}");
        assert!(
            (p.max_speed - 1000.0).abs() < 1e-9,
            "at the ends: {}",
            p.max_speed
        );
        // A curve of many arcs shares the samples: at least 4 steps each.
        let many: ProfileRequest = serde_json::from_value(serde_json::json!({
            "curve": "coons-n",
            "points": (0..1000).map(|i| [i, (i * 7) % 13]).collect::<Vec<_>>(),
        }))
        .expect("a request");
        let p = profile_curve(many).expect("a profile");
        assert_eq!((p.arcs.len(), p.arcs[0].ts.len()), (997, 5));
    }

    /// The UI's tests build their fake core from this file, so that it cannot drift from the
    /// kinds the real one sends.
    #[test]
    fn the_kinds_the_ui_tests_read_are_the_cores() {
        let kinds = serde_json::to_value(curve_kinds()).expect("JSON");
        assert_checked_in("ui/src/model/curve-kinds.json", &kinds);
    }
}
