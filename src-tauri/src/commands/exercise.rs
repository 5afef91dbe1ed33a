//! Exercise commands: generate a task, check an answer, make an exercise from a curve, save and
//! open exercise files (the work is in `protocol/src/ops/exercise.rs`).

use std::path::Path;

use curvelab_protocol::error::CmdResult;
use curvelab_protocol::ops::{
    self, CheckRequest, Checked, ExerciseDto, GenerateRequest, MakeRequest, OpenedExercise,
    SaveExerciseRequest,
};
use tauri::{AppHandle, Runtime};
use tauri_plugin_dialog::DialogExt;

use super::files::{ask_save_path, file_name};
use crate::save::{read_bounded, write_atomically};
use crate::work::blocking;

/// The paper's task `task` (1 … 4; the paper: see `curvelab-core`'s crate docs) for `seed`:
/// the same on every machine.
#[tauri::command]
pub(crate) fn generate_exercise(request: GenerateRequest) -> CmdResult<ExerciseDto> {
    ops::generate_exercise(request)
}

/// Scores an answer: pass when its curve is nowhere farther than the tolerance from the key's.
#[tauri::command]
pub(crate) fn check_answer(request: CheckRequest) -> CmdResult<Checked> {
    ops::check_answer(request)
}

/// An exercise from the user's curve, hiding the chosen points and vectors (or the curve, for a sketch).
#[tauri::command]
pub(crate) fn make_exercise(request: MakeRequest) -> CmdResult<ExerciseDto> {
    ops::make_exercise(request)
}

/// Writes the exercise file where the user chooses; `None` when cancelled.
#[tauri::command]
pub(crate) async fn save_exercise<R: Runtime>(
    app: AppHandle<R>,
    request: SaveExerciseRequest,
) -> CmdResult<Option<String>> {
    let file = ops::exercise_file(&request)?;
    blocking(move || {
        let title = "Save the exercise";
        let Some(target) = ask_save_path(&app, title, &file.name, "CSV files", "csv") else {
            return Ok(None);
        };
        write_atomically(&target, file.text.as_bytes())?;
        Ok(Some(target.display().to_string()))
    })
    .await
}

/// Reads the exercise file at `path`.
fn read_exercise_file(path: &Path) -> CmdResult<OpenedExercise> {
    let bytes = read_bounded(path)?;
    ops::parse_exercise(&bytes, &file_name(path))
}

/// Shows the open dialog and reads the chosen exercise file; `None` when cancelled.
#[tauri::command]
pub(crate) async fn open_exercise<R: Runtime>(
    app: AppHandle<R>,
) -> CmdResult<Option<OpenedExercise>> {
    blocking(move || {
        let picked = app
            .dialog()
            .file()
            .set_title("Open a CurveLab exercise")
            .add_filter("CSV files", &["csv", "txt"])
            .blocking_pick_file();
        let Some(path) = picked.and_then(|p| p.into_path().ok()) else {
            return Ok(None);
        };
        read_exercise_file(&path).map(Some)
    })
    .await
}
