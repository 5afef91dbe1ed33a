//! The exercise operations: generate a task, check an answer, make an exercise from a curve,
//! write and read exercise files (as text and bytes).

use curvelab_core::{CurveKind, Exercise, Project, Task, Tolerance, Verdict, DEFAULT_TOLERANCE};
use serde::{Deserialize, Serialize};
use ts_rs::TS;

use super::Preset;
use crate::dto::{to_points, xy, CurveDto, CurveSettings, Xy};
use crate::error::{AppError, CmdResult};

/// An exercise as the UI holds it. `points` is the whole solution (the UI hides
/// the `hidden` entries, or the curve for a sketch, until asked to show it).
#[derive(Debug, Clone, Serialize, Deserialize, TS)]
#[serde(rename_all = "camelCase")]
pub struct ExerciseDto {
    /// The paper's task 1 … 4 (the paper: see `curvelab-core`'s crate docs), or `None` for one
    /// made from a curve.
    #[ts(type = "1 | 2 | 3 | 4 | null")]
    task: Option<u8>,
    /// The seed of a generated task. Read leniently: a seed beyond 2^53 comes back from
    /// JavaScript rounded, and is then dropped rather than refused.
    #[serde(default, deserialize_with = "lenient_seed")]
    #[ts(type = "number | null")]
    seed: Option<u64>,
    /// The solution's curve id.
    #[ts(as = "CurveKind")]
    curve: String,
    /// The solution's placed points (Hermite: P0, V0 tip, P1, V1 tip).
    points: Vec<Xy>,
    /// Indices into `points` of what the student places, in order.
    hidden: Vec<usize>,
    /// Whether the answer is a freehand sketch of the (hidden) curve.
    sketch: bool,
    /// The largest distance (canvas units) an answer may have.
    tolerance: f64,
    /// The names of what is asked, e.g. `["V0", "V1"]` (filled in from the core's exercise).
    #[serde(default)]
    asked: Vec<String>,
    /// The solution's settings besides its points (α and τ of Catmull-Rom), if its kind has any.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[ts(optional)]
    settings: Option<CurveSettings>,
}

impl ExerciseDto {
    /// The exercise as the UI holds it, with the names of what is asked.
    #[must_use]
    pub fn from_core(exercise: &Exercise) -> Self {
        Self {
            task: exercise.task.map(Task::number),
            seed: exercise.seed,
            curve: exercise
                .key
                .curve
                .map_or_else(String::new, |k| k.id().to_owned()),
            points: exercise.key.placed().into_iter().map(xy).collect(),
            hidden: exercise.hidden.clone(),
            sketch: exercise.sketch,
            tolerance: exercise.tolerance.get(),
            asked: exercise.asked(),
            // The key was read (or made) with these settings: they are valid.
            settings: CurveSettings::of_project(&exercise.key).unwrap_or_default(),
        }
    }

    fn to_core(&self) -> CmdResult<Exercise> {
        let curve = CurveDto {
            curve: self.curve.clone(),
            points: self.points.clone(),
            arcs: Vec::new(),
            moved: None,
            settings: self.settings,
        }
        .curve()?;
        let key = Project::from_curve(&curve);
        let tolerance = Tolerance::new(self.tolerance)?;
        let mut exercise = Exercise::new(key, self.hidden.clone(), self.sketch, tolerance)?;
        exercise.task = self.task.map(Task::from_number).transpose()?;
        exercise.seed = self.seed;
        Ok(exercise)
    }
}

fn lenient_seed<'de, D: serde::Deserializer<'de>>(d: D) -> Result<Option<u64>, D::Error> {
    let n: Option<serde_json::Number> = Option::deserialize(d)?;
    Ok(n.and_then(|n| n.as_u64()))
}

/// The request of `generate_exercise`.
#[derive(Debug, Clone, Copy, Deserialize, TS)]
pub struct GenerateRequest {
    task: u8,
    seed: u64,
}

/// The paper's task `task` (1 … 4) for `seed`: the same on every machine.
pub fn generate_exercise(request: GenerateRequest) -> CmdResult<ExerciseDto> {
    let task = Task::from_number(request.task)?;
    Ok(ExerciseDto::from_core(&curvelab_core::generate(
        task,
        request.seed,
    )))
}

/// The request of `check_answer`.
#[derive(Debug, Clone, Deserialize, TS)]
pub struct CheckRequest {
    exercise: ExerciseDto,
    /// The points of the hidden entries in order, or the sketch's polyline.
    answer: Vec<Xy>,
}

/// The verdict on an answer, with the answer's own curve for drawing it over the key's.
#[derive(Debug, Clone, Serialize, TS)]
#[serde(rename_all = "camelCase")]
pub struct Checked {
    verdict: Verdict,
    /// The curve id of the answer's curve; `None` for a sketch.
    #[ts(as = "Option<CurveKind>")]
    curve: Option<&'static str>,
    /// The answer's placed points (the solution's with the answer in place), or the sketch.
    points: Vec<Xy>,
}

/// Scores an answer: pass when its curve is nowhere farther than the tolerance from the key's.
pub fn check_answer(request: CheckRequest) -> CmdResult<Checked> {
    let exercise = request.exercise.to_core()?;
    let answer = to_points(&request.answer);
    let verdict = curvelab_core::score(&exercise, &answer)?;
    let project = exercise.answer_project(&answer)?;
    Ok(Checked {
        verdict,
        curve: project.curve.map(|k| k.id()),
        points: project.placed().into_iter().map(xy).collect(),
    })
}

/// The request of `make_exercise`.
#[derive(Debug, Clone, Deserialize, TS)]
pub struct MakeRequest {
    project: CurveDto,
    hidden: Vec<usize>,
    sketch: bool,
    tolerance: Option<f64>,
}

/// An exercise from the user's curve, hiding the chosen points and vectors (or the curve, for a sketch).
pub fn make_exercise(request: MakeRequest) -> CmdResult<ExerciseDto> {
    let curve = request.project.curve()?;
    let tolerance = match request.tolerance {
        Some(d) => Tolerance::new(d)?,
        None if request.sketch => curvelab_core::SKETCH_TOLERANCE,
        None => DEFAULT_TOLERANCE,
    };
    let exercise = Exercise::new(
        Project::from_curve(&curve),
        request.hidden,
        request.sketch,
        tolerance,
    )?;
    Ok(ExerciseDto::from_core(&exercise))
}

/// The request of `save_exercise`.
#[derive(Debug, Clone, Deserialize, TS)]
pub struct SaveExerciseRequest {
    exercise: ExerciseDto,
    preset: Preset,
}

/// An exercise file to be written: the name to suggest and its text.
#[derive(Debug, Clone, Serialize, TS)]
pub struct ExerciseFile {
    /// `task1-seed17.csv` for a generated task, else `exercise.csv`.
    pub name: String,
    /// The file's text, in the dialect asked for.
    pub text: String,
}

/// The exercise file of `request`, in its dialect.
pub fn exercise_file(request: &SaveExerciseRequest) -> CmdResult<ExerciseFile> {
    let exercise = request.exercise.to_core()?;
    let text = curvelab_core::write_exercise(&exercise, request.preset.into());
    let name = match (exercise.task, exercise.seed) {
        (Some(task), Some(seed)) => format!("task{}-seed{seed}.csv", task.number()),
        _ => "exercise.csv".to_owned(),
    };
    Ok(ExerciseFile { name, text })
}

/// An exercise read from a file.
#[derive(Debug, Clone, Serialize, TS)]
#[serde(rename_all = "camelCase")]
pub struct OpenedExercise {
    name: String,
    exercise: ExerciseDto,
}

/// Reads the exercise file in `bytes`, named `name` in messages.
pub fn parse_exercise(bytes: &[u8], name: &str) -> CmdResult<OpenedExercise> {
    let exercise =
        curvelab_core::read_exercise(bytes).map_err(|err| AppError::from_file(name, &err))?;
    Ok(OpenedExercise {
        name: name.to_owned(),
        exercise: ExerciseDto::from_core(&exercise),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_generated_exercise_survives_the_trip_through_the_ui() {
        for task in 1..=4 {
            let dto = generate_exercise(GenerateRequest { task, seed: 17 }).unwrap();
            let json = serde_json::to_string(&dto).unwrap();
            let back: ExerciseDto = serde_json::from_str(&json).unwrap();
            let core = back.to_core().unwrap();
            let expected = curvelab_core::generate(Task::from_number(task).unwrap(), 17);
            assert_eq!(core, expected, "{json}");
        }
    }

    #[test]
    fn checking_the_solution_passes_and_a_wrong_answer_fails() {
        let dto = generate_exercise(GenerateRequest { task: 1, seed: 3 }).unwrap();
        let right: Vec<Xy> = dto.hidden.iter().map(|&h| dto.points[h]).collect();
        let checked = check_answer(CheckRequest {
            exercise: dto.clone(),
            answer: right,
        })
        .unwrap();
        assert!(checked.verdict.pass, "{checked:?}");
        assert_eq!(checked.points, dto.points, "{checked:?}");
        let wrong = vec![[500.0, 350.0], [500.0, 350.0]];
        let checked = check_answer(CheckRequest {
            exercise: dto,
            answer: wrong,
        })
        .unwrap();
        assert!(!checked.verdict.pass, "{checked:?}");
    }

    #[test]
    fn a_sketch_answer_of_one_point_is_a_readable_error() {
        let dto = generate_exercise(GenerateRequest { task: 2, seed: 3 }).unwrap();
        let err = check_answer(CheckRequest {
            exercise: dto,
            answer: vec![[1.0, 2.0]],
        })
        .unwrap_err();
        assert_eq!(
            err.message, "A sketched curve needs at least 2 points, but 1 was given",
            "{err:?}"
        );
    }

    #[test]
    fn a_seed_rounded_by_javascript_is_dropped() {
        let json = r#"{"task":1,"seed":18446744073709552000,"curve":"hermite-1","points":[[1,2],[3,4],[500,6],[7,8]],"hidden":[1,3],"sketch":false,"tolerance":10}"#;
        let dto: ExerciseDto = serde_json::from_str(json).unwrap();
        assert_eq!(dto.seed, None, "{dto:?}");
        assert_eq!(
            dto.to_core().unwrap().task,
            Some(Task::HermiteVectors),
            "{dto:?}"
        );
    }

    #[test]
    fn an_unknown_task_is_a_readable_error() {
        let err = generate_exercise(GenerateRequest { task: 9, seed: 1 }).unwrap_err();
        assert!(
            err.message.starts_with("\"9\" is not an exercise task"),
            "{err:?}"
        );
    }

    #[test]
    fn a_saved_exercise_reads_back_as_the_same_exercise() {
        let dto = generate_exercise(GenerateRequest { task: 3, seed: 5 }).unwrap();
        let file = exercise_file(&SaveExerciseRequest {
            exercise: dto.clone(),
            preset: Preset::Canonical,
        })
        .unwrap();
        assert_eq!(file.name, "task3-seed5.csv", "{file:?}");
        let opened = parse_exercise(file.text.as_bytes(), &file.name).unwrap();
        assert_eq!(
            opened.exercise.to_core().unwrap(),
            dto.to_core().unwrap(),
            "{}",
            file.text
        );
        let project = super::super::parse_project(file.text.as_bytes(), &file.name).unwrap();
        assert!(project.exercise.is_some(), "{}", file.text);
    }
}
