//! The shapes the web view sends and receives, and their translation into core values.

use curvelab_core::{ArcSampling, Curve, CurveKind, Point};
use serde::{Deserialize, Serialize};
use ts_rs::TS;

use crate::error::CmdResult;

/// A point as the UI sends it: `[x, y]`.
pub type Xy = [f64; 2];

/// A curve as the UI holds it: type, placed points, per-arc sampling.
#[derive(Debug, Clone, Deserialize, TS)]
#[serde(rename_all = "camelCase")]
pub struct CurveDto {
    /// The curve id, e.g. `hermite-n`.
    #[ts(as = "CurveKind")]
    pub curve: String,
    /// The ordered placed points (Hermite: P0, V0 tip, P1, V1 tip, …).
    pub points: Vec<Xy>,
    /// One sampling per arc (`{"step": Δt}` or `{"ts": [...]}`); the last repeats; empty means Δt 0.01.
    #[serde(default)]
    pub arcs: Vec<ArcSampling>,
    /// The one entry that moved since the last sampling, if only one did: then only the arcs it
    /// shapes are sampled (a dragged point of a 200-point Coons curve reshapes four of 197).
    #[serde(default)]
    #[ts(optional)]
    pub moved: Option<usize>,
}

impl CurveDto {
    /// The curve type.
    pub fn kind(&self) -> CmdResult<CurveKind> {
        Ok(CurveKind::parse(&self.curve)?)
    }

    /// The placed points as core points.
    pub fn placed(&self) -> Vec<Point> {
        to_points(&self.points)
    }

    /// The validated curve.
    pub fn curve(&self) -> CmdResult<Curve> {
        Ok(Curve::new(self.kind()?, &self.placed())?)
    }
}

/// `[x, y]` pairs as points.
pub fn to_points(xy: &[Xy]) -> Vec<Point> {
    xy.iter().map(|&[x, y]| Point::new(x, y)).collect()
}

/// A point as `[x, y]`.
pub const fn xy(p: Point) -> Xy {
    [p.x, p.y]
}

/// A file or folder the user chose, as the page knows it: a handle to name it by in later
/// requests, and words to show. No request takes a path: `shown` is for the eyes only.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, TS)]
pub struct Chosen {
    /// The opaque handle the shell gave for it (see `chosen.rs` in the shell).
    pub handle: String,
    /// Its file name, e.g. `task1.csv`.
    pub name: String,
    /// Where it is, for messages and tooltips.
    pub shown: String,
}

/// A project read from a file, as the UI receives it.
#[derive(Debug, Clone, Serialize, TS)]
#[serde(rename_all = "camelCase")]
pub struct OpenedProject {
    /// The file the project belongs to, where Export writes without asking: only a file the user
    /// opened as their project has one (not an example, not a student's submission in the review).
    pub file: Option<Chosen>,
    /// The file name, for messages ("12 points read from task3.csv").
    pub name: String,
    /// The curve type the file names, if it names one.
    #[ts(as = "Option<CurveKind>")]
    pub curve: Option<&'static str>,
    /// The placed points in order.
    pub points: Vec<Xy>,
    /// Per arc, the t values of the file's C rows (empty when it had none).
    pub replay: Vec<Vec<f64>>,
    /// The exercise, when the file is an exercise file (its solution is the project above).
    #[serde(skip_serializing_if = "Option::is_none")]
    #[ts(optional)]
    pub exercise: Option<crate::ops::ExerciseDto>,
}

/// The request of `open_file` (the desktop's): a file by its handle.
#[derive(Debug, Clone, Deserialize, TS)]
pub struct OpenFileRequest {
    /// The handle of a file the user chose.
    pub file: String,
}

/// The request of `export_project`: the project as CSV, to its file or where the user chooses.
#[derive(Debug, Clone, Deserialize, TS)]
#[serde(rename_all = "camelCase")]
pub struct ExportRequest {
    /// The project.
    pub project: CurveDto,
    /// The CSV dialect to write.
    pub preset: crate::ops::Preset,
    /// The project's file (a handle), to write without asking; `None` asks where (Save As).
    pub file: Option<String>,
    /// The name the Save As dialog suggests.
    #[serde(default)]
    #[ts(optional)]
    pub name: Option<String>,
}

/// The request of `set_dirty`: whether the project has unsaved changes.
#[derive(Debug, Clone, Copy, Deserialize, TS)]
pub struct DirtyRequest {
    /// True when it has.
    pub dirty: bool,
}
