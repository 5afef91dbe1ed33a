//! Curve commands: the kinds, sampling and evaluation (the work is in `ops.rs`).

use tauri::ipc::Response;

use crate::dto::CurveDto;
use crate::error::CmdResult;
use crate::ops::{self, BasisRequest, BasisTable, EvalRequest, Evaluation, KindInfo, StepFrom};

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

/// Every sample of the curve as raw little-endian f64 quadruples `[arc, t, x, y]`.
#[tauri::command]
pub(crate) fn sample_curve(request: CurveDto) -> CmdResult<Response> {
    let flat = ops::sample_flat(&request)?;
    let bytes: Vec<u8> = flat.iter().flat_map(|v| v.to_le_bytes()).collect();
    Ok(Response::new(bytes))
}

/// `from, from + Δt, from + 2Δt, …` ending at exactly 1.
#[tauri::command]
pub(crate) fn step_ts(request: StepFrom) -> CmdResult<Vec<f64>> {
    ops::step_ts(request)
}

/// The point, derivative, basis weights and construction of one arc at t.
#[tauri::command]
pub(crate) fn eval_curve(request: EvalRequest) -> CmdResult<Evaluation> {
    ops::eval_curve(request)
}

/// Tabulates the basis functions of a curve type at `samples` evenly spaced t (2 ..= 1001).
#[tauri::command]
pub(crate) fn basis_table(request: BasisRequest) -> CmdResult<BasisTable> {
    ops::basis_table(request)
}
