//! The error every command returns: `{ kind, message }`, mirrored by `ApiError` in `ui/src/api.ts`.

use serde::Serialize;

/// What sort of failure a command reports; the UI picks its wording and hint by it.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub(crate) enum ErrorKind {
    /// The request itself was wrong (too few points, a bad Δt, …).
    InvalidInput,
    /// A CSV file could not be read.
    Csv,
    /// The file system refused (missing file, no permission, disk full).
    Io,
    /// A bug: it should not happen.
    Internal,
}

/// A command's error, as the UI receives it.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, thiserror::Error)]
#[error("{message}")]
pub(crate) struct AppError {
    /// The sort of failure.
    pub(crate) kind: ErrorKind,
    /// A sentence a student can read as it is.
    pub(crate) message: String,
    /// The line of a file the error is about, when there is one.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub(crate) line: Option<usize>,
    /// The column of that line, when there is one.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub(crate) column: Option<usize>,
}

impl AppError {
    /// An error of `kind` with `message` and no file position.
    pub(crate) fn new(kind: ErrorKind, message: impl Into<String>) -> Self {
        Self {
            kind,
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
        Self::new(kind, sentence(&err.to_string()))
    }
}

/// The core's messages start in lower case so they can follow a file name;
/// shown on their own they start with a capital.
pub(crate) fn sentence(message: &str) -> String {
    let mut chars = message.chars();
    chars.next().map_or_else(String::new, |first| {
        first.to_uppercase().chain(chars).collect()
    })
}

/// The result of every command.
pub(crate) type CmdResult<T> = Result<T, AppError>;
