//! Which files a review holds: the chosen or dropped files, and the `*.csv` files of folders,
//! listed with progress and stopped when the user cancels (a folder on a network drive can
//! take a long while).

use std::collections::HashSet;
use std::fs;
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicU64, Ordering};

use curvelab_protocol::error::{AppError, CmdResult, ErrorKind, ShellCode};
use curvelab_protocol::ops::review::ListProgress;

use crate::chosen::Kind;
use crate::save::io_error;

/// The most files one review holds: a large course's hand-ins, several times over.
pub(crate) const MAX_REVIEW_FILES: usize = 5000;

/// The listing under way: a newer listing, or the user's Cancel, ends the older one.
#[derive(Debug, Default)]
pub(crate) struct Listings(AtomicU64);

impl Listings {
    /// Starts a listing (ending any other); its number, for [`Self::is_current`].
    pub(crate) fn start(&self) -> u64 {
        self.0.fetch_add(1, Ordering::SeqCst) + 1
    }

    /// Ends the listing under way, if any.
    pub(crate) fn stop(&self) {
        self.0.fetch_add(1, Ordering::SeqCst);
    }

    /// Whether listing `number` should go on.
    pub(crate) fn is_current(&self, number: u64) -> bool {
        self.0.load(Ordering::SeqCst) == number
    }
}

/// The CSV files to review, given as dropped or chosen files and folders: each folder becomes the
/// `*.csv` files directly in it (sorted by name), each file stays itself; duplicates are dropped.
/// `keep_going` hears the progress after each entry of a folder; when it says `false` the
/// listing stops there and gives `None`.
///
/// A `*.csv` entry that is a named pipe, a device or a socket stays in the list: the review then
/// shows it as a file that cannot be read, with what it is (it is never opened).
///
/// # Errors
/// An [`ErrorKind::Io`] error when a folder cannot be listed; [`ErrorKind::InvalidInput`] when
/// nothing is left to review, or more than [`MAX_REVIEW_FILES`] files.
pub(crate) fn submissions(
    items: &[(PathBuf, Kind)],
    keep_going: &mut dyn FnMut(ListProgress) -> bool,
) -> CmdResult<Option<Vec<PathBuf>>> {
    let mut out = Vec::new();
    let mut progress = ListProgress::default();
    for (path, kind) in items {
        match kind {
            Kind::Folder => {
                if !csv_files_in(path, &mut out, &mut progress, keep_going)? {
                    return Ok(None);
                }
            }
            Kind::File => {
                out.push(path.clone());
                progress.found += 1;
            }
        }
    }
    let mut seen = HashSet::new();
    out.retain(|p| seen.insert(p.clone()));
    match (out.len(), items) {
        (0, [(folder, Kind::Folder)]) => Err(AppError::shell(
            ErrorKind::InvalidInput,
            ShellCode::ReviewNoCsvIn,
            [("folder", folder.display().to_string().into())],
            format!(
                "There are no CSV files in {}: choose the folder that holds the submissions.",
                folder.display()
            ),
        )),
        (0, _) => Err(AppError::shell(
            ErrorKind::InvalidInput,
            ShellCode::ReviewNoCsv,
            [],
            "There are no CSV files to review.",
        )),
        (n, _) if n > MAX_REVIEW_FILES => Err(AppError::shell(
            ErrorKind::InvalidInput,
            ShellCode::ReviewTooMany,
            [("count", n.into()), ("limit", MAX_REVIEW_FILES.into())],
            format!(
                "{n} files were chosen, but a review holds at most {MAX_REVIEW_FILES}: review them folder by folder."
            ),
        )),
        _ => Ok(Some(out)),
    }
}

/// Adds the `*.csv` entries directly in `dir` that are not folders (any case of the extension),
/// sorted by name, to `out`; false when `keep_going` stopped it.
fn csv_files_in(
    dir: &Path,
    out: &mut Vec<PathBuf>,
    progress: &mut ListProgress,
    keep_going: &mut dyn FnMut(ListProgress) -> bool,
) -> CmdResult<bool> {
    let entries = fs::read_dir(dir).map_err(|e| io_error("open", dir, &e))?;
    let mut files = Vec::new();
    for entry in entries.filter_map(Result::ok) {
        progress.looked += 1;
        let path = entry.path();
        // The entry's type comes with the listing on most systems: no file is opened or stat'ed,
        // except a symbolic link, which is followed to see whether it leads to a folder.
        let is_folder = entry.file_type().is_ok_and(|t| {
            t.is_dir() || (t.is_symlink() && fs::metadata(&path).is_ok_and(|m| m.is_dir()))
        });
        if has_csv_extension(&path) && !is_folder {
            files.push(path);
            progress.found += 1;
        }
        if !keep_going(*progress) {
            return Ok(false);
        }
    }
    files.sort();
    out.extend(files);
    Ok(true)
}

fn has_csv_extension(path: &Path) -> bool {
    path.extension()
        .is_some_and(|e| e.eq_ignore_ascii_case("csv"))
}

#[cfg(test)]
mod tests {
    use super::super::fixtures::{scratch, write, BEZIER};
    use super::*;
    use crate::commands::file_name;

    fn all(items: &[(PathBuf, Kind)]) -> CmdResult<Vec<PathBuf>> {
        submissions(items, &mut |_| true).map(|listed| listed.expect("not stopped"))
    }

    fn folder(dir: &Path) -> (PathBuf, Kind) {
        (dir.to_path_buf(), Kind::Folder)
    }

    #[test]
    fn a_folder_becomes_its_csv_files_sorted_and_nothing_else() {
        let dir = scratch("folder");
        write(&dir, "b.csv", BEZIER);
        write(&dir, "a.CSV", BEZIER);
        write(&dir, "notes.txt", "not a submission");
        fs::create_dir_all(dir.join("sub.csv")).expect("a folder named like a file");
        let got = all(&[folder(&dir)]).expect("two files");
        let names: Vec<String> = got.iter().map(|p| file_name(p)).collect();
        assert_eq!(names, ["a.CSV", "b.csv"], "{got:?}");
    }

    #[test]
    fn files_and_folders_together_are_listed_once_each() {
        let dir = scratch("mixed");
        let a = write(&dir, "a.csv", BEZIER);
        let inner = dir.join("class");
        fs::create_dir_all(&inner).expect("inner folder");
        write(&inner, "c.csv", BEZIER);
        let file = (a.clone(), Kind::File);
        let got = all(&[file.clone(), folder(&inner), file]).expect("files");
        assert_eq!(got, vec![a, inner.join("c.csv")], "{got:?}");
    }

    #[test]
    fn an_empty_folder_is_an_error_that_names_it() {
        let dir = scratch("empty");
        let err = all(&[folder(&dir)]).expect_err("nothing to review");
        assert_eq!(err.kind, ErrorKind::InvalidInput, "{err:?}");
        assert!(
            err.message.contains(&dir.display().to_string()),
            "{}",
            err.message
        );
    }

    #[test]
    fn progress_is_told_and_a_cancelled_listing_stops_there() {
        let dir = scratch("cancel");
        for i in 0..50 {
            write(&dir, &format!("s{i:02}.csv"), BEZIER);
        }
        let mut heard = Vec::new();
        let whole = submissions(&[folder(&dir)], &mut |p| {
            heard.push(p);
            true
        })
        .expect("listed");
        assert_eq!(whole.map(|f| f.len()), Some(50), "every file");
        assert_eq!(
            heard.last(),
            Some(&ListProgress {
                looked: 50,
                found: 50
            }),
            "{heard:?}"
        );
        let mut calls = 0;
        let stopped = submissions(&[folder(&dir)], &mut |_| {
            calls += 1;
            calls < 3
        })
        .expect("no error");
        assert_eq!(stopped, None, "cancelled");
        assert_eq!(calls, 3, "nothing more was looked at after the cancel");
    }

    #[test]
    fn a_newer_listing_or_a_cancel_ends_the_one_under_way() {
        let listings = Listings::default();
        let first = listings.start();
        assert!(listings.is_current(first), "under way");
        let second = listings.start();
        assert!(
            !listings.is_current(first) && listings.is_current(second),
            "replaced"
        );
        listings.stop();
        assert!(!listings.is_current(second), "cancelled");
    }

    #[cfg(unix)]
    #[test]
    fn a_fifo_in_a_folder_is_listed_without_being_opened() {
        let dir = scratch("fifo");
        write(&dir, "a.csv", BEZIER);
        let fifo = dir.join("pipe.csv");
        let made = std::process::Command::new("mkfifo")
            .arg(&fifo)
            .status()
            .expect("mkfifo runs");
        assert!(made.success(), "mkfifo");
        let got = all(&[folder(&dir)]).expect("listed");
        assert_eq!(
            got,
            vec![dir.join("a.csv"), fifo],
            "the review says what it is"
        );
    }
}
