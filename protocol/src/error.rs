//! The error every command returns: `{ kind, code, args, message }` (`AppError` in the generated
//! `ui/src/protocol.gen.ts`).
//! The desktop shell and the WebAssembly build both return it, with the same codes.

use std::collections::BTreeMap;

use curvelab_core::Arg;
use serde::Serialize;
use ts_rs::TS;

/// What sort of failure a command reports; the UI picks its wording and hint by it.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, TS)]
#[serde(rename_all = "kebab-case")]
pub enum ErrorKind {
    /// The request itself was wrong (too few points, a bad Δt, …).
    InvalidInput,
    /// A CSV file could not be read.
    Csv,
    /// The file system refused (missing file, no permission, disk full).
    Io,
    /// A bug: it should not happen.
    Internal,
}

/// The errors made outside the core (by the shell's file system, drops and review, and by the
/// operations of this crate and the WebAssembly build), beside the core's
/// [`curvelab_core::Code`]s; declared with their list so that none is left out.
macro_rules! shell_codes {
    ($($(#[$doc:meta])* $name:ident = $code:literal,)*) => {
        /// A stable code of an error made outside the core.
        #[derive(Debug, Clone, Copy, PartialEq, Eq)]
        pub enum ShellCode {
            $($(#[$doc])* $name,)*
        }

        impl ShellCode {
            /// Every shell code.
            pub const ALL: &'static [Self] = &[$(Self::$name,)*];

            /// The code as a string, e.g. `"io.not-found"`.
            pub const fn as_str(self) -> &'static str {
                match self {
                    $(Self::$name => $code,)*
                }
            }
        }
    };
}

shell_codes! {
    /// No such file or folder.
    NotFound = "io.not-found",
    /// The system refused access.
    PermissionDenied = "io.permission-denied",
    /// The disk is full.
    DiskFull = "io.disk-full",
    /// Another program (Excel) holds the file open.
    Locked = "io.locked",
    /// Any other failure of the file system; `reason` is the system's own words.
    OtherIo = "io.other",
    /// A save to a file marked read-only.
    ReadOnly = "io.read-only",
    /// A folder where a file is expected.
    Folder = "io.folder",
    /// A file or folder the user did not choose: a made-up handle, or a path sent by the page.
    NotChosen = "io.not-chosen",
    /// A named pipe, a device or a socket where a file is expected; `what` says which.
    NotAFile = "io.not-a-file",
    /// Text handed to import that is over the size limit.
    ImportTooLarge = "import.too-large",
    /// More files asked for in one review batch than it reads at a time.
    ReviewBatch = "review.batch",
    /// A folder chosen for review without CSV files.
    ReviewNoCsvIn = "review.no-csv-in",
    /// Files chosen for review, none of them CSV.
    ReviewNoCsv = "review.no-csv",
    /// More files chosen for review than one review holds.
    ReviewTooMany = "review.too-many",
    /// Work on a worker thread that stopped (a bug); `reason` says how.
    Stopped = "internal.stopped",
    /// A request the browser's core could not read (a bug of the page); `reason` says why.
    /// Only the WebAssembly build makes it: in the app, Tauri reads the requests.
    BadRequest = "internal.bad-request",
}

/// Every code an [`AppError`] can carry: the core's, then the [`ShellCode`]s.
#[must_use]
pub fn all_codes() -> Vec<&'static str> {
    curvelab_core::Code::ALL
        .iter()
        .map(|c| c.as_str())
        .chain(ShellCode::ALL.iter().map(|c| c.as_str()))
        .collect()
}

/// A command's error, as the UI receives it.
#[derive(Debug, Clone, PartialEq, Serialize, TS, thiserror::Error)]
#[error("{message}")]
pub struct AppError {
    /// The sort of failure.
    pub kind: ErrorKind,
    /// What went wrong, as a stable code (`csv.bad-number`): the UI words it in its language.
    pub code: &'static str,
    /// The arguments of that wording, by name (`value`, `line`, `file`, …).
    pub args: BTreeMap<&'static str, Arg>,
    /// The same in English, a sentence a student can read as it is.
    pub message: String,
    /// The line of a file the error is about, when there is one.
    #[serde(skip_serializing_if = "Option::is_none")]
    #[ts(optional)]
    pub line: Option<usize>,
    /// The column of that line, when there is one.
    #[serde(skip_serializing_if = "Option::is_none")]
    #[ts(optional)]
    pub column: Option<usize>,
}

impl AppError {
    /// A shell error of `kind` with its `code`, `args` and English `message`, and no file position.
    pub fn shell(
        kind: ErrorKind,
        code: ShellCode,
        args: impl IntoIterator<Item = (&'static str, Arg)>,
        message: impl Into<String>,
    ) -> Self {
        Self {
            kind,
            code: code.as_str(),
            args: args.into_iter().collect(),
            message: message.into(),
            line: None,
            column: None,
        }
    }
}

impl From<curvelab_core::Error> for AppError {
    fn from(err: curvelab_core::Error) -> Self {
        let kind = match err {
            curvelab_core::Error::ImageEncoding(_) => ErrorKind::Internal,
            _ => ErrorKind::InvalidInput,
        };
        Self {
            kind,
            code: err.code().as_str(),
            args: err.args().into_iter().collect(),
            message: sentence(&err.to_string()),
            line: err.line(),
            column: err.column(),
        }
    }
}

/// The core's messages start in lower case so they can follow a file name;
/// shown on their own they start with a capital.
pub fn sentence(message: &str) -> String {
    let mut chars = message.chars();
    chars.next().map_or_else(String::new, |first| {
        first.to_uppercase().chain(chars).collect()
    })
}

/// The result of every command.
pub type CmdResult<T> = Result<T, AppError>;

#[cfg(test)]
mod tests {
    use super::*;
    use crate::checked_in::assert_checked_in;

    #[test]
    fn the_list_of_codes_for_the_catalogs_is_current() {
        let codes = all_codes();
        let mut unique = codes.clone();
        unique.sort_unstable();
        unique.dedup();
        assert_eq!(unique.len(), codes.len(), "a code appears twice: {codes:?}");
        assert_checked_in("ui/src/i18n/error-codes.json", &serde_json::json!(codes));
    }

    #[test]
    fn core_errors_keep_their_english_and_gain_a_code() {
        let err = AppError::from(curvelab_core::Error::BadStep(2.0));
        assert_eq!(err.code, "sample.bad-step", "{err:?}");
        assert_eq!(
            err.message, "The step Δt = 2 is outside the allowed range 0.0001 … 1",
            "{err:?}"
        );
        let json = serde_json::to_value(&err).expect("JSON");
        assert_eq!(json["args"]["dt"], 2.0, "{json}");
    }
}
