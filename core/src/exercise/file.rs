//! Exercise files: a project file (CSV) of the solution with `# exercise` metadata lines.
//!
//! ```text
//! # curvelab 1
//! # curve: hermite-1
//! # exercise: 1
//! # exercise-seed: 17
//! # exercise-tolerance: 10
//! # exercise-answer: V0 V1
//! kind,index,x,y,arc,t
//! P,0,120,80,,
//! …
//! ```
//!
//! The `# exercise-answer:` line makes a file an exercise; without it a
//! `# exercise:` line only names the exercise a submission answers. Every
//! reader of project files reads an exercise file as the solution's project
//! (the lines are ordinary metadata). The format is in `docs/csv-format.md`.

use super::{Exercise, Task};
use crate::csv_io::read_csv_located;
use crate::error_code::Code;
use crate::{
    write_csv, CsvPreset, EntryKind, Error, Project, Quoted, Result, Tolerance, DEFAULT_TOLERANCE,
};

/// The task number, or `custom`.
const EXERCISE: &str = "exercise";
/// The seed of a generated exercise.
const SEED: &str = "exercise-seed";
/// The tolerance, in canvas units.
const TOLERANCE: &str = "exercise-tolerance";
/// What the student supplies: entry names such as `V0 V1`, or `sketch`.
const ANSWER: &str = "exercise-answer";

const KEYS: [&str; 4] = [EXERCISE, SEED, TOLERANCE, ANSWER];

/// Whether a project read from a file is an exercise (it has an
/// `# exercise-answer:` line).
pub fn is_exercise(project: &Project) -> bool {
    project.meta(ANSWER).is_some()
}

/// Reads an exercise file.
///
/// # Errors
/// Every error of [`read_csv`](crate::read_csv); and [`Error::Csv`] naming
/// the line for a file that is not an exercise, a bad `# exercise` line, a
/// solution whose points do not make its curve, or a file that says it is one
/// of the paper's tasks (see the crate docs) but does not hold it.
pub fn read_exercise(bytes: &[u8]) -> Result<Exercise> {
    let (mut project, lines) = read_csv_located(bytes)?;
    let mut found: [Option<(String, usize)>; 4] = Default::default();
    let mut metadata = Vec::new();
    for ((key, value), line) in project.metadata.drain(..).zip(lines) {
        let Some(slot) = KEYS.iter().position(|k| k.eq_ignore_ascii_case(&key)) else {
            metadata.push((key, value));
            continue;
        };
        if let Some((_, first)) = &found[slot] {
            return Err(located(
                line,
                format!(
                    "a second \"# {}:\" line; it is already set on line {first}",
                    KEYS[slot]
                ),
            ));
        }
        found[slot] = Some((value, line));
    }
    project.metadata = metadata;
    let [id, seed, tolerance, answer] = found;
    let Some((answer, answer_line)) = answer else {
        return Err(located(
            1,
            "this file is not an exercise: it has no \"# exercise-answer:\" line \
             saying what the student places (such as V0 V1, or sketch)",
        ));
    };
    let task = match &id {
        None => None,
        Some((id, _)) if id.eq_ignore_ascii_case("custom") => None,
        Some((id, line)) => Some(
            id.parse::<u8>()
                .map_err(|_| Error::UnknownTask(Quoted::new(id)))
                .and_then(Task::from_number)
                .map_err(|e| located(*line, e.to_string()))?,
        ),
    };
    let head_line = id.as_ref().map_or(answer_line, |(_, line)| *line);
    let Some(kind) = project.curve else {
        return Err(located(
            head_line,
            "an exercise needs the curve type of its solution: add a \"# curve:\" line",
        ));
    };
    project
        .to_curve(Some(kind))
        .map_err(|e| located(head_line, format!("the solution is not a curve: {e}")))?;
    let seed = match seed {
        None => None,
        Some((text, line)) => Some(text.parse::<u64>().map_err(|_| {
            located(
                line,
                format!(
                    "\"{}\" is not a seed; expected a whole number 0 … {}",
                    Quoted::new(&text),
                    u64::MAX
                ),
            )
        })?),
    };
    let (hidden, sketch) = parse_answer(&answer, &project).map_err(|m| located(answer_line, m))?;
    let tolerance = match tolerance {
        None if sketch => super::SKETCH_TOLERANCE,
        None => DEFAULT_TOLERANCE,
        Some((text, line)) => parse_tolerance(&text).ok_or_else(|| {
            located(
                line,
                format!(
                    "\"{}\" is not a tolerance; expected a number of canvas units, 0 or more (such as 10)",
                    Quoted::new(&text)
                ),
            )
        })?,
    };
    let mut exercise = Exercise::new(project, hidden, sketch, tolerance)
        .map_err(|e| located(answer_line, e.to_string()))?;
    if let Some(task) = task {
        if exercise.task != Some(task) {
            return Err(located(
                head_line,
                format!(
                    "this file does not hold task {n}: task {n} is {what}",
                    n = task.number(),
                    what = describe(task)
                ),
            ));
        }
    }
    exercise.task = task;
    exercise.seed = seed;
    Ok(exercise)
}

/// Writes an exercise file: the solution's project with the `# exercise` lines
/// first among its metadata, and no `C` rows.
pub fn write_exercise(exercise: &Exercise, preset: CsvPreset) -> String {
    let mut metadata = vec![(
        EXERCISE.to_owned(),
        exercise
            .task
            .map_or_else(|| "custom".to_owned(), |t| t.number().to_string()),
    )];
    if let Some(seed) = exercise.seed {
        metadata.push((SEED.to_owned(), seed.to_string()));
    }
    metadata.push((TOLERANCE.to_owned(), exercise.tolerance.to_string()));
    let answer = if exercise.sketch {
        "sketch".to_owned()
    } else {
        exercise.asked().join(" ")
    };
    metadata.push((ANSWER.to_owned(), answer));
    metadata.extend(
        exercise
            .key
            .metadata
            .iter()
            .filter(|(k, _)| !KEYS.iter().any(|x| x.eq_ignore_ascii_case(k)))
            .cloned(),
    );
    let project = Project {
        curve: exercise.key.curve,
        entries: exercise.key.entries.clone(),
        recorded_ts: Vec::new(),
        metadata,
        length_column: false,
    };
    write_csv(&project, &[], preset)
}

/// `sketch`, or names such as `V0 V1` / `P0, P1` (any case) of the project's entries.
fn parse_answer(text: &str, project: &Project) -> Result<(Vec<usize>, bool), String> {
    if text.trim().eq_ignore_ascii_case("sketch") {
        return Ok((Vec::new(), true));
    }
    let mut hidden = Vec::new();
    for name in text
        .split(|c: char| c == ',' || c == ';' || c.is_whitespace())
        .filter(|s| !s.is_empty())
    {
        let (kind, number) = match name.split_at_checked(1) {
            Some((k, n)) if k.eq_ignore_ascii_case("p") => (EntryKind::P, n),
            Some((k, n)) if k.eq_ignore_ascii_case("v") => (EntryKind::V, n),
            _ => (EntryKind::P, ""),
        };
        let Some(index) = number
            .parse::<usize>()
            .ok()
            .filter(|_| number.bytes().all(|b| b.is_ascii_digit()))
        else {
            return Err(format!(
                "\"{}\" is not a point or vector name; expected names such as P0 or V1, or sketch",
                Quoted::new(name)
            ));
        };
        let Some(at) = project
            .entries
            .iter()
            .position(|e| e.kind == kind && e.index == index)
        else {
            let points = project.count(EntryKind::P);
            let has = match (points, project.entries.len() > points) {
                (0, _) => "none".to_owned(),
                (n, false) => format!("P0 … P{}", n - 1),
                (n, true) => format!("P0 … P{m} and V0 … V{m}", m = n - 1),
            };
            return Err(format!(
                "\"{}\" is not in this curve; it has {has}",
                Quoted::new(name)
            ));
        };
        hidden.push(at);
    }
    Ok((hidden, false))
}

/// A finite number ≥ 0, with a decimal point or (as a person in a
/// comma-decimal locale writes it) a decimal comma.
fn parse_tolerance(text: &str) -> Option<Tolerance> {
    let text = &text.replacen(',', ".", 1);
    let simple = !text.is_empty()
        && text.bytes().all(|b| {
            b.is_ascii_digit() || b == b'.' || b == b'e' || b == b'E' || b == b'+' || b == b'-'
        });
    text.parse::<Tolerance>().ok().filter(|_| simple)
}

/// What each of the paper's tasks is, as a file holds it.
fn describe(task: Task) -> &'static str {
    match task {
        Task::HermiteVectors => {
            "a hermite-1 arc whose vectors the student places (# exercise-answer: V0 V1)"
        }
        Task::HermiteSketch => "a hermite-1 arc the student sketches (# exercise-answer: sketch)",
        Task::BezierPoints => {
            "a bezier-n curve of 5 points, all placed by the student (# exercise-answer: P0 P1 P2 P3 P4)"
        }
        Task::CoonsPoints => {
            "a coons-4 curve whose 4 points the student places (# exercise-answer: P0 P1 P2 P3)"
        }
    }
}

fn located(line: usize, message: impl Into<String>) -> Error {
    let message = message.into();
    Error::Csv {
        line,
        column: None,
        args: vec![("message", message.as_str().into())],
        message,
        code: Code::ExerciseFile,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::exercise::generate;

    #[test]
    fn generated_exercises_round_trip_in_both_presets() {
        for task in Task::ALL {
            for seed in [0, 17, u64::MAX] {
                let ex = generate(task, seed);
                for preset in [CsvPreset::Canonical, CsvPreset::Spreadsheet] {
                    let text = write_exercise(&ex, preset);
                    let back =
                        read_exercise(text.as_bytes()).unwrap_or_else(|e| panic!("{e}\n{text}"));
                    assert_eq!(back, ex, "{text}");
                    assert_eq!(write_exercise(&back, preset), text, "{task:?} {seed}");
                }
            }
        }
    }

    #[test]
    fn an_exercise_file_reads_as_its_solution() {
        let ex = generate(Task::CoonsPoints, 3);
        let text = write_exercise(&ex, CsvPreset::Canonical);
        let project = crate::read_csv(text.as_bytes()).unwrap();
        assert!(is_exercise(&project), "{project:?}");
        assert_eq!(project.entries, ex.key.entries, "{text}");
        assert_eq!(
            project.meta("exercise-answer"),
            Some("P0 P1 P2 P3"),
            "{text}"
        );
    }

    #[test]
    fn a_custom_exercise_keeps_other_metadata() {
        let mut key = generate(Task::BezierPoints, 2).key;
        key.metadata
            .push(("title".into(), "Bézier practice".into()));
        let ex = Exercise::new(key, vec![1, 3], false, Tolerance::new(7.5).unwrap()).unwrap();
        let text = write_exercise(&ex, CsvPreset::Canonical);
        assert!(text.contains("# exercise: custom\n# exercise-tolerance: 7.5\n# exercise-answer: P1 P3\n# title: Bézier practice\n"), "{text}");
        assert_eq!(read_exercise(text.as_bytes()).unwrap(), ex, "{text}");
    }

    #[test]
    fn a_submission_that_names_its_exercise_is_not_an_exercise() {
        let text = "# curve: bezier-1\n# exercise: 2\nP,0,1,2\nP,1,3,4\n";
        let project = crate::read_csv(text.as_bytes()).unwrap();
        assert!(!is_exercise(&project), "{project:?}");
        let err = read_exercise(text.as_bytes()).unwrap_err();
        assert_eq!(err.line(), Some(1), "{err}");
    }
}
