//! Reading one input file as a curve, with errors in the `FILE:LINE: message` form.

use std::fmt;
use std::path::Path;

use curvelab_core::{ArcSampling, Curve, CurveKind, Spacing, Step, MAX_CSV_BYTES};

/// What a command needs from its arguments to turn a file into a curve.
#[derive(Debug, Clone, Copy, Default)]
pub(crate) struct CurveChoice {
    /// The curve type; the file's `# curve:` line when `None`.
    pub(crate) kind: Option<CurveKind>,
    /// Δt for every arc; the file's recorded sampling (else 0.01) when `None`.
    pub(crate) step: Option<Step>,
}

/// A file read as a curve with its sampling.
#[derive(Debug, Clone)]
pub(crate) struct Loaded {
    pub(crate) curve: Curve,
    pub(crate) sampling: Vec<ArcSampling>,
}

/// One input that could not be used: `FILE:LINE: message` or `FILE: message`.
#[derive(Debug, Clone, PartialEq, Eq)]
pub(crate) struct InputError {
    file: String,
    line: Option<usize>,
    message: String,
}

impl InputError {
    pub(crate) fn new(file: &Path, line: Option<usize>, message: impl Into<String>) -> Self {
        Self {
            file: shown_path(file),
            line,
            message: message.into(),
        }
    }

    /// The line of the file, when the problem is on one.
    pub(crate) fn line(&self) -> Option<usize> {
        self.line
    }

    /// What is wrong, without the file and line.
    pub(crate) fn message(&self) -> &str {
        &self.message
    }

    /// Puts `text` in front of the message.
    pub(crate) fn prefix(&mut self, text: &str) {
        self.message.insert_str(0, text);
    }
}

impl fmt::Display for InputError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self.line {
            Some(line) => write!(f, "{}:{line}: {}", self.file, self.message),
            None => write!(f, "{}: {}", self.file, self.message),
        }
    }
}

/// A command failed and has already said why on stderr.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Failure {
    Reported,
}

/// Reads `path` and makes its curve as `choice` says.
pub(crate) fn load(path: &Path, choice: CurveChoice) -> Result<Loaded, InputError> {
    let bytes = read_bounded(path)?;
    let project = curvelab_core::read_csv(&bytes).map_err(|e| core_error(path, &e))?;
    let curve = project
        .to_curve(choice.kind)
        .map_err(|e| core_error(path, &e))?;
    let sampling = match choice.step {
        Some(step) => vec![ArcSampling::Step(step)],
        None => project.recorded_sampling(),
    };
    Ok(Loaded { curve, sampling })
}

/// `path` as the report lines show it: whole, with its control characters escaped, so that a
/// file named with a terminal's escape sequence cannot rewrite the terminal.
pub(crate) fn shown_path(path: &Path) -> String {
    curvelab_core::shown(&path.display().to_string()).into_owned()
}

/// The bytes of the regular file `path`, of at most the size an import reads: a folder, a
/// FIFO or a device is refused at once, and a file too large by its size on the disk.
pub(crate) fn read_bounded(path: &Path) -> Result<Vec<u8>, InputError> {
    curvelab_files::read_bounded(path, MAX_CSV_BYTES as u64)
        .map_err(|err| InputError::new(path, None, file_message(&err)))
}

/// What went wrong with a file, after its name.
pub(crate) fn file_message(err: &curvelab_files::Error) -> String {
    match err {
        curvelab_files::Error::Io(err) => io_message(err),
        curvelab_files::Error::TooLarge { size, limit } => curvelab_core::Error::FileTooLarge {
            size: usize::try_from(*size).unwrap_or(usize::MAX),
            limit: usize::try_from(*limit).unwrap_or(usize::MAX),
        }
        .to_string(),
        other => other.to_string(),
    }
}

/// The system's words for a failure, shortened for the usual ones.
pub(crate) fn io_message(err: &std::io::Error) -> String {
    match err.kind() {
        std::io::ErrorKind::NotFound => "no such file".into(),
        std::io::ErrorKind::PermissionDenied => "permission denied".into(),
        std::io::ErrorKind::StorageFull => "the disk is full".into(),
        _ => err.to_string(),
    }
}

/// A core error about `path`: its line in the prefix, its message after it.
pub(crate) fn core_error(path: &Path, err: &curvelab_core::Error) -> InputError {
    let message = match err {
        curvelab_core::Error::Csv { message, column: Some(column), .. } => {
            format!("column {column}: {message}")
        }
        curvelab_core::Error::Csv { message, .. }
        | curvelab_core::Error::Encoding { message, .. } => message.clone(),
        curvelab_core::Error::NoCurveType => {
            "the file does not say which curve type it holds (it has no \"# curve:\" line): give one with --curve ID".into()
        }
        other => other.to_string(),
    };
    InputError::new(path, err.line(), message)
}

/// Parses `--curve`: any id of the ten, or `hermite`, `bezier`, `coons` for the n-variants.
pub(crate) fn parse_curve(text: &str) -> Result<CurveKind, String> {
    CurveKind::parse(text).map_err(|e| e.to_string())
}

/// Parses `--step`: a Δt in [0.0001, 1].
pub(crate) fn parse_step(text: &str) -> Result<Step, String> {
    let dt: f64 = text
        .trim()
        .parse()
        .map_err(|_| format!("\"{text}\" is not a number"))?;
    Step::new(dt).map_err(|e| e.to_string())
}

/// Reads `--by-length`'s spacing: a positive number of canvas units.
pub(crate) fn parse_spacing(text: &str) -> Result<Spacing, String> {
    let ds: f64 = text
        .trim()
        .parse()
        .map_err(|_| format!("\"{text}\" is not a number"))?;
    Spacing::new(ds).map_err(|e| e.to_string())
}
