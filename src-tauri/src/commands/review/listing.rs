//! Which files a review holds: the chosen or dropped files, and the `*.csv` files of folders.

use std::collections::HashSet;
use std::fs;
use std::path::{Path, PathBuf};

use crate::error::{AppError, CmdResult, ErrorKind, ShellCode};
use crate::save::io_error;

/// The most files one review holds: a large course's hand-ins, several times over.
pub(crate) const MAX_REVIEW_FILES: usize = 5000;

/// The CSV files to review, given as dropped or chosen paths: each folder becomes the `*.csv`
/// files directly in it (sorted by name), each file stays itself; duplicates are dropped.
///
/// # Errors
/// An [`ErrorKind::Io`] error when a folder cannot be listed; [`ErrorKind::InvalidInput`] when
/// nothing is left to review, or more than [`MAX_REVIEW_FILES`] files.
pub(crate) fn submissions(paths: &[PathBuf]) -> CmdResult<Vec<PathBuf>> {
    let mut out = Vec::new();
    for path in paths {
        if path.is_dir() {
            out.extend(csv_files_in(path)?);
        } else {
            out.push(path.clone());
        }
    }
    let mut seen = HashSet::new();
    out.retain(|p| seen.insert(p.clone()));
    match (out.len(), paths) {
        (0, [folder]) => Err(AppError::shell(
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
        _ => Ok(out),
    }
}

/// The `*.csv` files directly in `dir` (any case of the extension), sorted by name.
fn csv_files_in(dir: &Path) -> CmdResult<Vec<PathBuf>> {
    let entries = fs::read_dir(dir).map_err(|e| io_error("open", dir, &e))?;
    let mut files: Vec<PathBuf> = entries
        .filter_map(Result::ok)
        .map(|e| e.path())
        .filter(|p| p.is_file() && has_csv_extension(p))
        .collect();
    files.sort();
    Ok(files)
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

    #[test]
    fn a_folder_becomes_its_csv_files_sorted_and_nothing_else() {
        let dir = scratch("folder");
        write(&dir, "b.csv", BEZIER);
        write(&dir, "a.CSV", BEZIER);
        write(&dir, "notes.txt", "not a submission");
        fs::create_dir_all(dir.join("sub.csv")).expect("a folder named like a file");
        let got = submissions(std::slice::from_ref(&dir)).expect("two files");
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
        let got = submissions(&[a.clone(), inner.clone(), a.clone()]).expect("files");
        assert_eq!(got, vec![a, inner.join("c.csv")], "{got:?}");
    }

    #[test]
    fn an_empty_folder_is_an_error_that_names_it() {
        let dir = scratch("empty");
        let err = submissions(std::slice::from_ref(&dir)).expect_err("nothing to review");
        assert_eq!(err.kind, ErrorKind::InvalidInput, "{err:?}");
        assert!(
            err.message.contains(&dir.display().to_string()),
            "{}",
            err.message
        );
    }
}
