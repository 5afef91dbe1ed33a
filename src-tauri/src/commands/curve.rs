//! Curve commands: the kinds, sampling and evaluation.

use curvelab_core::{CurveFamily, CurveKind};
use serde::Serialize;

/// What the UI needs to know about a curve type to let the user place its points.
#[derive(Debug, Clone, Serialize)]
#[serde(rename_all = "camelCase")]
pub(crate) struct KindInfo {
    id: &'static str,
    label: &'static str,
    family: CurveFamily,
    has_vectors: bool,
    fixed_points: Option<usize>,
    min_points: usize,
}

/// The app's version.
#[tauri::command]
pub(crate) fn app_version() -> &'static str {
    env!("CARGO_PKG_VERSION")
}

/// The ten curve types with their placement rules.
#[tauri::command]
pub(crate) fn curve_kinds() -> Vec<KindInfo> {
    CurveKind::ALL
        .into_iter()
        .map(|k| KindInfo {
            id: k.id(),
            label: k.label(),
            family: k.family(),
            has_vectors: k.has_vectors(),
            fixed_points: k.fixed_points(),
            min_points: k.min_points(),
        })
        .collect()
}
