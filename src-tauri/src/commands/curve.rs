//! Curve commands: the kinds, sampling and evaluation (the work is in
//! `protocol/src/ops/curve.rs`).
//!
//! The commands that compute are `async`: Tauri runs those on its worker threads, while a plain
//! command runs on the main thread, where the window's input events wait for it. A dragged point
//! re-samples the curve on every pointer move.

use curvelab_protocol::dto::CurveDto;
use curvelab_protocol::error::CmdResult;
use curvelab_protocol::ops::{
    self, BasisRequest, BasisTable, ConvertRequest, Converted, CurveMarks, ElevateRequest,
    Elevated, EvalRequest, Evaluation, KindInfo, Profile, ProfileRequest, SplitRequest, StepFrom,
};
use tauri::ipc::Response;

/// The app's version.
#[tauri::command]
pub(crate) fn app_version() -> &'static str {
    ops::app_version()
}

/// The ten curve types with their placement rules.
#[tauri::command]
pub(crate) fn curve_kinds() -> Vec<KindInfo> {
    ops::curve_kinds()
}

/// Every sample of the curve as raw little-endian f64 quadruples `[arc, t, x, y]`; with
/// `moved`, only those of the arcs that entry shapes.
#[tauri::command]
pub(crate) async fn sample_curve(request: CurveDto) -> CmdResult<Response> {
    let flat = ops::sample_flat(&request)?;
    let mut bytes = Vec::with_capacity(8 * flat.len());
    for v in &flat {
        bytes.extend_from_slice(&v.to_le_bytes());
    }
    Ok(Response::new(bytes))
}

/// The length from the curve's start to each of its samples, in their order.
#[tauri::command]
pub(crate) async fn sample_lengths(request: CurveDto) -> CmdResult<Vec<f64>> {
    ops::sample_lengths(&request)
}

/// `from, from + Δt, from + 2Δt, …` ending at exactly 1.
#[tauri::command]
pub(crate) async fn step_ts(request: StepFrom) -> CmdResult<Vec<f64>> {
    ops::step_ts(request)
}

/// The point, derivative, basis weights and construction of one arc at t.
#[tauri::command]
pub(crate) async fn eval_curve(request: EvalRequest) -> CmdResult<Evaluation> {
    ops::eval_curve(request)
}

/// The speed and curvature of every arc, for the formula panel's plots.
#[tauri::command]
pub(crate) async fn profile_curve(request: ProfileRequest) -> CmdResult<Profile> {
    ops::profile_curve(request)
}

/// A piece of a Bézier curve cut at t, as a Bézier curve of its own.
#[tauri::command]
pub(crate) async fn split_curve(request: SplitRequest) -> CmdResult<Elevated> {
    ops::split_curve(request)
}

/// The extremes, inflections, cusps, tight box, comb and joins of a whole curve, for the canvas.
#[tauri::command]
pub(crate) async fn mark_curve(request: ProfileRequest) -> CmdResult<CurveMarks> {
    ops::mark_curve(request)
}

/// The same curve in another type, where that is exact.
#[tauri::command]
pub(crate) async fn convert_curve(request: ConvertRequest) -> CmdResult<Converted> {
    ops::convert_curve(request)
}

/// The same Bézier curve one degree higher.
#[tauri::command]
pub(crate) async fn elevate_curve(request: ElevateRequest) -> CmdResult<Elevated> {
    ops::elevate_curve(request)
}

/// Tabulates the basis functions of a curve type at `samples` evenly spaced t (2 ..= 1001).
#[tauri::command]
pub(crate) async fn basis_table(request: BasisRequest) -> CmdResult<BasisTable> {
    ops::basis_table(request)
}
