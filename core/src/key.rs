//! The key of a check: the right answer that submissions are measured to (see
//! [`compare`](crate::compare)), read from a project file or an exercise file.

use crate::{compare, is_exercise, read_csv, read_exercise, Error, Project, Tolerance};

/// A key as read from its file.
#[derive(Debug, Clone, PartialEq)]
pub struct Key {
    /// The project whose curve the submissions are measured to: the file's
    /// own, or an exercise's solution.
    pub project: Project,
    /// The exercise's tolerance, `None` for a plain project.
    pub tolerance: Option<Tolerance>,
}

/// Why a file cannot be a key.
#[derive(Debug, Clone, PartialEq)]
pub enum KeyError {
    /// The file is not a project or an exercise: the error of its text.
    Unreadable(Error),
    /// It is one, but makes no curve to measure to (too few points, …): what
    /// fails here would fail for every submission.
    NoCurve(Error),
}

impl KeyError {
    /// The core's error, whichever it is.
    pub fn error(&self) -> &Error {
        match self {
            Self::Unreadable(err) | Self::NoCurve(err) => err,
        }
    }
}

/// Reads the bytes of a key file: a project, or an exercise (its solution is
/// the key, its tolerance the one to check against).
///
/// # Errors
/// [`KeyError::Unreadable`] with every error of [`read_csv`] and
/// [`read_exercise`]; [`KeyError::NoCurve`] with every error of [`compare`]
/// for a key that makes no curve.
pub fn read_key(bytes: &[u8]) -> Result<Key, KeyError> {
    let project = read_csv(bytes).map_err(KeyError::Unreadable)?;
    let (project, tolerance) = if is_exercise(&project) {
        let exercise = read_exercise(bytes).map_err(KeyError::Unreadable)?;
        (exercise.key, Some(exercise.tolerance))
    } else {
        (project, None)
    };
    // The key compared with itself: what fails here would fail for every submission.
    compare(&project, &project, Tolerance::default()).map_err(KeyError::NoCurve)?;
    Ok(Key { project, tolerance })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{write_exercise, CsvPreset, CurveKind, Exercise};

    const BEZIER: &str = "# curvelab 1\n# curve: bezier-2\nkind,index,x,y,arc,t\nP,0,100,100,,\nP,1,500,600,,\nP,2,900,100,,\n";

    #[test]
    fn a_project_is_a_key_without_a_tolerance_of_its_own() {
        let key = read_key(BEZIER.as_bytes()).expect("a key");
        assert_eq!(key.project.curve, Some(CurveKind::Bezier2), "{key:?}");
        assert_eq!(key.tolerance, None, "{key:?}");
    }

    #[test]
    fn an_exercise_gives_its_solution_and_its_tolerance() {
        let project = read_csv(BEZIER.as_bytes()).expect("project");
        let tolerance = Tolerance::new(7.5).expect("a tolerance");
        let exercise = Exercise::new(project.clone(), vec![1], false, tolerance).expect("exercise");
        let text = write_exercise(&exercise, CsvPreset::Canonical);
        let key = read_key(text.as_bytes()).expect("a key");
        assert_eq!(key.tolerance, Some(tolerance), "{key:?}");
        assert_eq!(
            key.project.placed(),
            project.placed(),
            "the solution's points"
        );
    }

    #[test]
    fn a_broken_file_and_a_key_without_a_curve_are_told_apart() {
        let err = read_key(b"kind,index\nQ,0\n").expect_err("no project");
        assert!(
            matches!(err, KeyError::Unreadable(Error::Csv { .. })),
            "{err:?}"
        );
        let err = read_key(b"# curve: bezier-3\nkind,index,x,y,arc,t\nP,0,1,1,,\n")
            .expect_err("too few points");
        assert!(
            matches!(err, KeyError::NoCurve(Error::TooFewPoints { .. })),
            "{err:?}"
        );
        assert_eq!(
            err.error().to_string(),
            "a \"Bézier, third degree\" curve needs at least 4 points, but 1 was given",
            "the core's message"
        );
    }
}
