//! Teacher review: many submissions at once. Lists the CSV files of a selection or a folder,
//! reads each one's summary (and its distance to a key), draws its thumbnail, and writes the
//! summary of a whole class as CSV. What is done with the bytes of the files is the protocol's
//! (`curvelab_protocol::ops::review`); here are the dialogs, the handles and the disk.

mod listing;

pub(crate) use listing::{submissions, Listings};

use std::path::Path;
use std::sync::Mutex;
use std::time::{Duration, Instant};

use curvelab_core::Tolerance;
use curvelab_protocol::dto::Chosen;
use curvelab_protocol::error::CmdResult;
use curvelab_protocol::ops::review::{
    self, ChosenKey, InspectRequest, KeyInfo, ListProgress, ListRequest, SetKeyRequest, Submission,
    SummaryRequest, ThumbnailRequest,
};
use tauri::ipc::{Channel, Response};
use tauri::{AppHandle, Manager, Runtime, State};
use tauri_plugin_dialog::DialogExt;

use crate::chosen::{Access, Grants, Kind};
use crate::save::{read_bounded, write_atomically};
use crate::work::blocking;

use super::files::{ask_save_path, file_name};

/// How often a listing tells the page how far it is.
const PROGRESS_EVERY: Duration = Duration::from_millis(100);

/// The key the submissions are compared with, while a review is open.
#[derive(Debug, Default)]
pub(crate) struct ReviewKey(Mutex<Option<ChosenKey>>);

impl ReviewKey {
    fn get(&self) -> Option<ChosenKey> {
        self.0.lock().map(|k| k.clone()).unwrap_or_default()
    }

    fn set(&self, key: Option<ChosenKey>) {
        if let Ok(mut slot) = self.0.lock() {
            *slot = key;
        }
    }
}

/// Shows the native open dialog for several files; the chosen files, `None` when cancelled.
/// They are listed next (`review_list`), as a drop is.
#[tauri::command]
pub(crate) async fn review_pick_files<R: Runtime>(
    app: AppHandle<R>,
) -> CmdResult<Option<Vec<Chosen>>> {
    blocking(move || {
        let picked = app
            .dialog()
            .file()
            .set_title("Choose the submissions to review")
            .add_filter("CSV files", &["csv", "txt"])
            .blocking_pick_files();
        let Some(picked) = picked else {
            return Ok(None);
        };
        let grants = app.state::<Grants>();
        Ok(Some(
            picked
                .into_iter()
                .filter_map(|p| p.into_path().ok())
                .map(|path| grants.grant(&path, Kind::File, Access::Read))
                .collect(),
        ))
    })
    .await
}

/// Shows the native folder dialog; the chosen folder, `None` when cancelled. Its CSV files are
/// listed next (`review_list`), with progress.
#[tauri::command]
pub(crate) async fn review_pick_folder<R: Runtime>(
    app: AppHandle<R>,
) -> CmdResult<Option<Vec<Chosen>>> {
    blocking(move || {
        let picked = app
            .dialog()
            .file()
            .set_title("Choose the folder of submissions to review")
            .blocking_pick_folder();
        let Some(folder) = picked.and_then(|p| p.into_path().ok()) else {
            return Ok(None);
        };
        let grants = app.state::<Grants>();
        Ok(Some(vec![grants.grant(
            &folder,
            Kind::Folder,
            Access::Read,
        )]))
    })
    .await
}

/// The CSV files of some chosen or dropped files and folders; `progress` hears how far the
/// listing is, about ten times a second. `None` when it was cancelled (`review_stop_listing`) or
/// a newer listing began.
#[tauri::command]
pub(crate) async fn review_list<R: Runtime>(
    app: AppHandle<R>,
    request: ListRequest,
    progress: Channel<ListProgress>,
) -> CmdResult<Option<Vec<Chosen>>> {
    blocking(move || {
        let grants = app.state::<Grants>();
        let items = request
            .items
            .iter()
            .map(|handle| grants.item(handle))
            .collect::<CmdResult<Vec<_>>>()?;
        let listings = app.state::<Listings>();
        let listing = listings.start();
        let mut told = Instant::now();
        let mut keep_going = |p: ListProgress| {
            if told.elapsed() >= PROGRESS_EVERY {
                told = Instant::now();
                let _ = progress.send(p);
            }
            listings.is_current(listing)
        };
        let Some(files) = submissions(&items, &mut keep_going)? else {
            return Ok(None);
        };
        Ok(Some(
            files
                .iter()
                .map(|path| grants.grant(path, Kind::File, Access::Read))
                .collect(),
        ))
    })
    .await
}

/// Cancels the listing under way; it stops after the entry it is at.
#[tauri::command]
pub(crate) fn review_stop_listing(listings: State<'_, Listings>) {
    listings.stop();
}

/// Reads each file of a batch: its summary, and its distance to the key when one is chosen.
/// A file that cannot be read is one entry with its error, never the end of the batch.
#[tauri::command]
pub(crate) async fn review_inspect<R: Runtime>(
    app: AppHandle<R>,
    request: InspectRequest,
) -> CmdResult<Vec<Submission>> {
    let tolerance = request.tolerance()?;
    blocking(move || {
        let key = app.state::<ReviewKey>().get();
        let grants = app.state::<Grants>();
        Ok(request
            .files
            .into_iter()
            .map(|handle| {
                let mut s = match grants.file(&handle, Access::Read) {
                    Ok(path) => inspect(&path, key.as_ref(), tolerance),
                    Err(error) => Submission::unreadable(String::new(), error),
                };
                s.file = handle;
                s
            })
            .collect())
    })
    .await
}

/// The summary of the file at `path`, scored against `key` when there is one.
fn inspect(path: &Path, key: Option<&ChosenKey>, tolerance: Tolerance) -> Submission {
    let name = file_name(path);
    match read_bounded(path) {
        Ok(bytes) => review::inspect(name, &bytes, key, tolerance),
        Err(error) => Submission::unreadable(name, error),
    }
}

/// A small PNG picture of a submission, drawn by the core as "Save image" draws it (without
/// labels and caption). A file without a curve type (a sketch) is drawn as its line.
#[tauri::command]
pub(crate) async fn review_thumbnail<R: Runtime>(
    app: AppHandle<R>,
    request: ThumbnailRequest,
) -> CmdResult<Response> {
    blocking(move || {
        let path = app.state::<Grants>().file(&request.file, Access::Read)?;
        let bytes = read_bounded(&path)?;
        let png = review::thumbnail_png(&file_name(&path), &bytes, &request)?;
        Ok(Response::new(png))
    })
    .await
}

/// Reads `path` as a key: a project whose curve the submissions are measured to, or an exercise
/// (its solution is the key, its tolerance the one to check against).
fn read_key(path: &Path) -> CmdResult<ChosenKey> {
    let name = file_name(path);
    let bytes = read_bounded(path)?;
    review::read_key(name, path.display().to_string(), &bytes)
}

/// Shows the native open dialog for the key file; `None` when cancelled (the key stays).
#[tauri::command]
pub(crate) async fn review_pick_key<R: Runtime>(app: AppHandle<R>) -> CmdResult<Option<KeyInfo>> {
    blocking(move || {
        let picked = app
            .dialog()
            .file()
            .set_title("Choose the key: the right answer (a project or an exercise)")
            .add_filter("CSV files", &["csv", "txt"])
            .blocking_pick_file();
        let Some(path) = picked.and_then(|p| p.into_path().ok()) else {
            return Ok(None);
        };
        let chosen = read_key(&path)?;
        let info = chosen.info.clone();
        app.state::<ReviewKey>().set(Some(chosen));
        Ok(Some(info))
    })
    .await
}

/// Uses the file of a handle as the key, or no key when it is null.
#[tauri::command]
pub(crate) async fn review_set_key<R: Runtime>(
    app: AppHandle<R>,
    request: SetKeyRequest,
) -> CmdResult<Option<KeyInfo>> {
    blocking(move || {
        let key = app.state::<ReviewKey>();
        let Some(handle) = request.file else {
            key.set(None);
            return Ok(None);
        };
        let path = app.state::<Grants>().file(&handle, Access::Read)?;
        let chosen = read_key(&path)?;
        let info = chosen.info.clone();
        key.set(Some(chosen));
        Ok(Some(info))
    })
    .await
}

/// Writes the summary CSV (one line per submission, in the gallery's order) where the user
/// chooses; the path written, `None` when cancelled.
#[tauri::command]
pub(crate) async fn review_export_summary<R: Runtime>(
    app: AppHandle<R>,
    request: SummaryRequest,
) -> CmdResult<Option<String>> {
    let text = review::summary_csv(&request);
    blocking(move || {
        let title = "Export the review summary as CSV";
        let suggested = "review-summary.csv";
        let Some(target) = ask_save_path(&app, title, suggested, "CSV files", "csv") else {
            return Ok(None);
        };
        write_atomically(&target, text.as_bytes())?;
        Ok(Some(target.display().to_string()))
    })
    .await
}

#[cfg(test)]
pub(super) mod fixtures {
    //! Files for the tests: a fresh folder, and small projects to write into it.

    use std::fs;
    use std::path::{Path, PathBuf};

    /// A fresh folder under the system's temporary folder.
    pub(crate) fn scratch(name: &str) -> PathBuf {
        let dir =
            std::env::temp_dir().join(format!("curvelab-review-{name}-{}", std::process::id()));
        let _ = fs::remove_dir_all(&dir);
        fs::create_dir_all(&dir).expect("scratch dir");
        dir
    }

    /// Writes `text` to `dir/name`.
    pub(crate) fn write(dir: &Path, name: &str, text: &str) -> PathBuf {
        let path = dir.join(name);
        fs::write(&path, text).expect("write fixture");
        path
    }

    /// A quadratic Bézier curve.
    pub(crate) const BEZIER: &str = "# curvelab 1\n# curve: bezier-2\nkind,index,x,y,arc,t\nP,0,100,100,,\nP,1,500,600,,\nP,2,900,100,,\n";
}

#[cfg(test)]
mod tests {
    use super::fixtures::{scratch, write, BEZIER};
    use super::*;
    use curvelab_protocol::error::ErrorKind;

    fn tol(d: f64) -> Tolerance {
        Tolerance::new(d).expect("a valid tolerance")
    }

    #[test]
    fn a_file_on_the_disk_is_inspected_by_its_name() {
        let dir = scratch("good");
        let key = read_key(&write(&dir, "key.csv", BEZIER)).expect("a valid key");
        let info = serde_json::to_value(&key.info).expect("json");
        assert_eq!(info["name"], "key.csv", "{info}");
        let s = inspect(&write(&dir, "anna.csv", BEZIER), Some(&key), tol(10.0));
        assert_eq!(
            (s.name.as_str(), s.curve),
            ("anna.csv", Some("bezier-2")),
            "{s:?}"
        );
        assert!(s.comparison.expect("scored").pass, "the same curve passes");
    }

    #[test]
    fn a_missing_file_is_an_io_error() {
        let dir = scratch("missing");
        let s = inspect(&dir.join("gone.csv"), None, tol(10.0));
        let err = s.error.expect("cannot open");
        assert_eq!(err.kind, ErrorKind::Io, "{err:?}");
    }

    #[cfg(unix)]
    #[test]
    fn a_fifo_named_like_a_submission_is_an_entry_that_says_what_it_is() {
        let dir = scratch("fifo");
        let fifo = dir.join("pipe.csv");
        let made = std::process::Command::new("mkfifo")
            .arg(&fifo)
            .status()
            .expect("mkfifo runs");
        assert!(made.success(), "mkfifo");
        // Reading a FIFO waits for a writer: this returns because the FIFO is never opened.
        let s = inspect(&fifo, None, tol(10.0));
        let err = s.error.expect("not a file");
        assert_eq!(
            (err.kind, err.code),
            (ErrorKind::Io, "io.not-a-file"),
            "{err:?}"
        );
        assert_eq!(s.name, "pipe.csv", "{:?}", s.name);
        let key = read_key(&fifo).expect_err("a FIFO is no key either");
        assert_eq!(key.code, "io.not-a-file", "{key:?}");
    }
}
