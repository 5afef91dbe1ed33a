//! File commands: open (dialog, handle, drop), export CSV, save PNG. Only these and the review
//! touch the disk, each on a thread for blocking work (`work.rs`), and only through the files
//! the user chose (`chosen.rs`).

use std::path::{Path, PathBuf};

use curvelab_protocol::dto::{Chosen, CurveDto, OpenedProject};
use curvelab_protocol::error::CmdResult;
use curvelab_protocol::ops::{self, ImageRequest, ImportText, Preset};
use serde::Deserialize;
use tauri::{AppHandle, Manager, Runtime, State};
use tauri_plugin_dialog::DialogExt;

use crate::chosen::{Access, Grants, Kind};
use crate::save::{read_bounded, write_atomically};
use crate::session::Session;
use crate::work::blocking;

/// Reads the CSV project at `path`; the core decides whether it is one. The project has no
/// file yet: the caller gives it one when the user opened it as theirs.
pub(crate) fn read_project(path: &Path) -> CmdResult<OpenedProject> {
    let bytes = read_bounded(path)?;
    ops::parse_project(&bytes, &file_name(path))
}

/// Reads a CSV project given as text (the built-in examples); nothing is read from disk.
#[tauri::command]
pub(crate) async fn import_text(request: ImportText) -> CmdResult<OpenedProject> {
    ops::import_text(request)
}

pub(crate) fn file_name(path: &Path) -> String {
    path.file_name().map_or_else(
        || path.display().to_string(),
        |n| n.to_string_lossy().into_owned(),
    )
}

/// Reads the file the user opened as their project (a dialog, a drop): it becomes the project's
/// file, which a later Export writes to without asking.
pub(crate) fn open_as_project<R: Runtime>(
    app: &AppHandle<R>,
    path: &Path,
) -> CmdResult<OpenedProject> {
    let mut opened = read_project(path)?;
    opened.file = Some(app.state::<Grants>().grant(path, Kind::File, Access::Write));
    Ok(opened)
}

/// Shows the native open dialog and reads the chosen CSV; `None` when cancelled.
#[tauri::command]
pub(crate) async fn open_project<R: Runtime>(
    app: AppHandle<R>,
) -> CmdResult<Option<OpenedProject>> {
    blocking(move || {
        let picked = app
            .dialog()
            .file()
            .set_title("Open a CurveLab CSV file")
            .add_filter("CSV files", &["csv", "txt"])
            .blocking_pick_file();
        let Some(path) = picked.and_then(|p| p.into_path().ok()) else {
            return Ok(None);
        };
        open_as_project(&app, &path).map(Some)
    })
    .await
}

/// The request of `open_file`.
#[derive(Debug, Clone, Deserialize)]
pub(crate) struct OpenFile {
    /// The handle of a file the user chose.
    file: String,
}

/// Reads the CSV file of a handle (a submission of the review). The project keeps the file
/// only when the handle may write it: a student's submission is read, never written back.
#[tauri::command]
pub(crate) async fn open_file<R: Runtime>(
    app: AppHandle<R>,
    request: OpenFile,
) -> CmdResult<OpenedProject> {
    blocking(move || {
        let grants = app.state::<Grants>();
        let path = grants.file(&request.file, Access::Read)?;
        let mut opened = read_project(&path)?;
        if grants.file(&request.file, Access::Write).is_ok() {
            opened.file = Some(grants.grant(&path, Kind::File, Access::Write));
        }
        Ok(opened)
    })
    .await
}

/// The request of `export_project`.
#[derive(Debug, Clone, Deserialize)]
#[serde(rename_all = "camelCase")]
pub(crate) struct ExportRequest {
    project: CurveDto,
    preset: Preset,
    /// The project's file, to write without asking; `None` asks where (Save As).
    file: Option<String>,
    /// The name the Save As dialog suggests.
    #[serde(default)]
    name: Option<String>,
    /// Whether to write the `s` column.
    #[serde(default)]
    lengths: bool,
}

/// Writes the project as CSV: to its file, or where the user chooses; the file written (the
/// project's file from now on), `None` when cancelled.
#[tauri::command]
pub(crate) async fn export_project<R: Runtime>(
    app: AppHandle<R>,
    request: ExportRequest,
) -> CmdResult<Option<Chosen>> {
    let text = ops::csv_text(&request.project, request.preset, request.lengths)?;
    blocking(move || {
        let grants = app.state::<Grants>();
        let target = match &request.file {
            Some(handle) => grants.file(handle, Access::Write)?,
            None => {
                let suggested = suggested_name(request.name.as_deref(), "curve.csv");
                let title = "Export the project as CSV";
                match ask_save_path(&app, title, &suggested, "CSV files", "csv") {
                    Some(path) => path,
                    None => return Ok(None),
                }
            }
        };
        write_atomically(&target, text.as_bytes())?;
        app.state::<Session>().set_dirty(false);
        Ok(Some(grants.grant(&target, Kind::File, Access::Write)))
    })
    .await
}

/// The file name a save dialog suggests: the last part of `name` (the page's words, never a
/// place to write), else `fallback`.
fn suggested_name(name: Option<&str>, fallback: &str) -> String {
    name.map(Path::new)
        .and_then(Path::file_name)
        .map(|n| n.to_string_lossy().into_owned())
        .filter(|n| !n.trim().is_empty())
        .unwrap_or_else(|| fallback.to_owned())
}

/// Renders the project as PNG (in Rust, not a screenshot) and saves it where the user chooses;
/// the dialog suggests the file name `name`.
#[tauri::command]
pub(crate) async fn save_image<R: Runtime>(
    app: AppHandle<R>,
    request: ImageRequest,
    name: Option<String>,
) -> CmdResult<Option<String>> {
    let png = ops::png_bytes(&request)?;
    blocking(move || {
        let title = "Save the picture as PNG";
        let suggested = suggested_name(name.as_deref(), "curve.png");
        let Some(target) = ask_save_path(&app, title, &suggested, "PNG images", "png") else {
            return Ok(None);
        };
        write_atomically(&target, &png)?;
        Ok(Some(target.display().to_string()))
    })
    .await
}

/// Asks where to save with the native save dialog; `None` when cancelled. Blocks until the
/// dialog closes: call it on a thread for blocking work.
pub(crate) fn ask_save_path<R: Runtime>(
    app: &AppHandle<R>,
    title: &str,
    default_name: &str,
    filter: &str,
    ext: &'static str,
) -> Option<PathBuf> {
    let mut path = app
        .dialog()
        .file()
        .set_title(title)
        .set_file_name(default_name)
        .add_filter(filter, &[ext])
        .blocking_save_file()?
        .into_path()
        .ok()?;
    if path.extension().is_none() {
        path.set_extension(ext);
    }
    Some(path)
}

/// The request of `set_dirty`.
#[derive(Debug, Clone, Copy, Deserialize)]
pub(crate) struct Dirty {
    dirty: bool,
}

/// The UI says whether the project has unsaved changes; closing the window then asks first.
#[tauri::command]
pub(crate) fn set_dirty(request: Dirty, session: State<'_, Session>) {
    session.set_dirty(request.dirty);
}

/// Whether `app`'s session has unsaved changes.
pub(crate) fn is_dirty<R: Runtime>(app: &AppHandle<R>) -> bool {
    app.state::<Session>().is_dirty()
}

#[cfg(test)]
mod tests {
    use std::io;

    use curvelab_protocol::checked_in::{self, assert_checked_in};
    use curvelab_protocol::error::all_codes;
    use serde_json::{json, Value};

    use super::*;

    /// One error of every sort the UI words, with the English it must reproduce: those of the
    /// operations and the core, then the shell's own.
    fn samples() -> Vec<Value> {
        let mut samples = checked_in::error_samples();
        let path = Path::new("curve.csv");
        samples.push(json!({ "sample": "io.not-chosen", "error": crate::chosen::not_chosen() }));
        for (verb, err) in [
            ("open", io::Error::from(io::ErrorKind::NotFound)),
            ("save", io::Error::from(io::ErrorKind::PermissionDenied)),
            ("save", io::Error::from(io::ErrorKind::StorageFull)),
        ] {
            let err = crate::save::io_error(verb, path, &err);
            samples.push(json!({ "sample": err.code, "error": err }));
        }
        for (verb, err) in [
            ("save", curvelab_files::Error::ReadOnly),
            ("open", curvelab_files::Error::Folder),
        ] {
            let err = crate::save::file_error(verb, path, err);
            samples.push(json!({ "sample": err.code, "error": err }));
        }
        for (special, what) in [
            (curvelab_files::Special::Fifo, "fifo"),
            (curvelab_files::Special::Device, "device"),
            (curvelab_files::Special::Socket, "socket"),
            (curvelab_files::Special::Other, "special"),
        ] {
            let err =
                crate::save::file_error("open", path, curvelab_files::Error::NotAFile(special));
            samples.push(json!({ "sample": format!("io.not-a-file.{what}"), "error": err }));
        }
        samples
    }

    #[test]
    fn error_samples_for_the_catalogs_are_current() {
        let samples = samples();
        for sample in &samples {
            let code = sample["error"]["code"].as_str().unwrap_or_default();
            assert!(
                all_codes().contains(&code),
                "{code} is not in the list of codes: {sample}"
            );
        }
        assert_checked_in(checked_in::ERROR_SAMPLES, &Value::Array(samples));
    }
}
