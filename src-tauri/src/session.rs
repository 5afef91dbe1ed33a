//! What the shell remembers about the open project: where it was saved, and whether it has unsaved changes.

use std::path::PathBuf;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::Mutex;

/// Per-app state shared by the commands and the window events.
#[derive(Debug, Default)]
pub(crate) struct Session {
    last_path: Mutex<Option<PathBuf>>,
    dirty: AtomicBool,
}

impl Session {
    /// The file last opened or saved, where "Export" (without "as") writes.
    pub(crate) fn last_path(&self) -> Option<PathBuf> {
        self.last_path.lock().map(|p| p.clone()).unwrap_or_default()
    }

    /// Remembers `path` as the project's file.
    pub(crate) fn set_last_path(&self, path: PathBuf) {
        if let Ok(mut slot) = self.last_path.lock() {
            *slot = Some(path);
        }
    }

    /// Whether the project has changes that are not in a file.
    pub(crate) fn is_dirty(&self) -> bool {
        self.dirty.load(Ordering::Relaxed)
    }

    /// Marks the project as changed (or saved).
    pub(crate) fn set_dirty(&self, dirty: bool) {
        self.dirty.store(dirty, Ordering::Relaxed);
    }
}
