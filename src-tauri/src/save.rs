//! Writing a file so that a crash or a full disk never leaves it half-written.

use std::fs::{self, File};
use std::io::{self, Write};
use std::path::{Path, PathBuf};

use crate::error::{AppError, ErrorKind, ShellCode};

/// Writes `bytes` to `target` through a temporary file beside it: write, sync, rename.
///
/// # Errors
/// An [`ErrorKind::Io`] error naming the file and what to do; the target is untouched then.
pub(crate) fn write_atomically(target: &Path, bytes: &[u8]) -> Result<(), AppError> {
    let temp = temp_path(target);
    let result = write_and_sync(&temp, bytes).and_then(|()| fs::rename(&temp, target));
    result.map_err(|err| {
        let _ = fs::remove_file(&temp);
        io_error("save", target, &err)
    })
}

fn write_and_sync(path: &Path, bytes: &[u8]) -> io::Result<()> {
    let mut file = File::create(path)?;
    file.write_all(bytes)?;
    file.sync_all()
}

fn temp_path(target: &Path) -> PathBuf {
    let name = target
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_default();
    target.with_file_name(format!(".{name}.{}.tmp", std::process::id()))
}

/// An I/O failure on `path` while doing `verb` ("open", "save"), in words a student can act on.
pub(crate) fn io_error(verb: &str, path: &Path, err: &io::Error) -> AppError {
    let shown = path.display();
    let (code, message) = if is_locked_by_other_program(err) {
        (ShellCode::Locked, format!("Could not {verb} {shown}: it is open in another program. Close it in the other program and try again."))
    } else {
        match err.kind() {
            io::ErrorKind::NotFound => (
                ShellCode::NotFound,
                format!("Could not {verb} {shown}: there is no such file or folder."),
            ),
            io::ErrorKind::PermissionDenied => (
                ShellCode::PermissionDenied,
                format!("Could not {verb} {shown}: permission denied. Choose another folder."),
            ),
            io::ErrorKind::StorageFull => (
                ShellCode::DiskFull,
                format!(
                    "Could not {verb} {shown}: the disk is full. Free some space and try again."
                ),
            ),
            _ => (
                ShellCode::OtherIo,
                format!("Could not {verb} {shown}: {err}."),
            ),
        }
    };
    let args = [
        ("action", verb.into()),
        ("file", shown.to_string().into()),
        ("reason", err.to_string().into()),
    ];
    AppError::shell(ErrorKind::Io, code, args, message)
}

/// Windows reports a file that Excel holds open as a sharing or lock violation.
fn is_locked_by_other_program(err: &io::Error) -> bool {
    const ERROR_SHARING_VIOLATION: i32 = 32;
    const ERROR_LOCK_VIOLATION: i32 = 33;
    cfg!(windows)
        && matches!(
            err.raw_os_error(),
            Some(ERROR_SHARING_VIOLATION | ERROR_LOCK_VIOLATION)
        )
}

#[cfg(test)]
mod tests {
    use super::*;

    fn scratch_dir(name: &str) -> PathBuf {
        let dir = std::env::temp_dir().join(format!("curvelab-save-{name}-{}", std::process::id()));
        let _ = fs::remove_dir_all(&dir);
        fs::create_dir_all(&dir).expect("scratch dir");
        dir
    }

    #[test]
    fn replaces_the_target_and_leaves_no_temporary_file() {
        let dir = scratch_dir("replace");
        let target = dir.join("curve.csv");
        fs::write(&target, "old").expect("seed file");
        write_atomically(&target, b"new").expect("save");
        assert_eq!(
            fs::read_to_string(&target).expect("read back"),
            "new",
            "target content"
        );
        let names: Vec<_> = fs::read_dir(&dir)
            .expect("list")
            .map(|e| e.expect("entry").file_name())
            .collect();
        assert_eq!(names.len(), 1, "only the target remains: {names:?}");
    }

    #[test]
    fn a_missing_folder_is_an_error_that_names_the_file() {
        let dir = scratch_dir("missing");
        let target = dir.join("no-such-folder").join("curve.csv");
        let err = write_atomically(&target, b"x").expect_err("cannot save into a missing folder");
        assert_eq!(err.kind, ErrorKind::Io, "{err:?}");
        assert!(
            err.message.contains("curve.csv"),
            "message names the file: {}",
            err.message
        );
    }
}
