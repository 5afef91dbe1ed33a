//! Exercises: the paper's four exam tasks (see the crate docs; its section 6,
//! Figures 9–12), made from a seed or from a project, and the scoring of a
//! student's answer.
//!
//! An exercise is a solution (a [`Project`], the *key*) together with what the
//! student must supply: some of its entries (hidden in the task, placed by the
//! student) or, for a sketch, the whole curve drawn freehand. The answer is
//! scored by [`compare`](crate::compare) between the curve it makes and the
//! key's curve, against the exercise's tolerance.

mod file;
mod generate;
mod random;

pub use file::{is_exercise, read_exercise, write_exercise};
pub use generate::{generate, SKETCH_TOLERANCE};

use crate::compare::{compare_polylines, curve_polyline, polyline, sketch_polyline};
use crate::{
    Comparison, CurveKind, Entry, EntryKind, Error, Point, Project, Quoted, Result, Tolerance,
};

/// The result of checking an answer: pass or not, with the maximum and mean
/// distance against the tolerance (see [`compare`](crate::compare)).
pub type Verdict = Comparison;

/// The four task types of the paper's exam (see the crate docs; section 6).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, serde::Serialize, serde::Deserialize)]
#[serde(into = "u8", try_from = "u8")]
pub enum Task {
    /// Task 1 (Figure 9): a Hermite arc is shown without its vectors; place V0 and V1.
    HermiteVectors,
    /// Task 2 (Figure 10): P0, P1, V0 and V1 are shown; sketch the arc freehand.
    HermiteSketch,
    /// Task 3 (Figure 11): a Bézier curve is shown without its points; place P0 … P4.
    BezierPoints,
    /// Task 4 (Figure 12): a Coons curve is shown with R(0) and R(1); place P0 … P3.
    CoonsPoints,
}

impl Task {
    /// All four, in the paper's order.
    pub const ALL: [Self; 4] = [
        Self::HermiteVectors,
        Self::HermiteSketch,
        Self::BezierPoints,
        Self::CoonsPoints,
    ];

    /// The task's number in the paper, 1 … 4.
    pub const fn number(self) -> u8 {
        match self {
            Self::HermiteVectors => 1,
            Self::HermiteSketch => 2,
            Self::BezierPoints => 3,
            Self::CoonsPoints => 4,
        }
    }

    /// The task with the paper's number `n`.
    ///
    /// # Errors
    /// [`Error::UnknownTask`] unless `n` is 1, 2, 3 or 4.
    pub fn from_number(n: u8) -> Result<Self> {
        Self::ALL
            .into_iter()
            .find(|t| t.number() == n)
            .ok_or_else(|| Error::UnknownTask(Quoted::new(&n.to_string())))
    }

    /// The curve type of the task's solution.
    pub const fn kind(self) -> CurveKind {
        match self {
            Self::HermiteVectors | Self::HermiteSketch => CurveKind::Hermite1,
            Self::BezierPoints => CurveKind::BezierN,
            Self::CoonsPoints => CurveKind::Coons4,
        }
    }

    /// How many entries the solution has: 4 (P0 V0 P1 V1), 5 (P0 … P4) or 4 (P0 … P3).
    pub const fn entries(self) -> usize {
        match self {
            Self::HermiteVectors | Self::HermiteSketch | Self::CoonsPoints => 4,
            Self::BezierPoints => 5,
        }
    }

    /// What the student supplies: the indices of the hidden entries, or `None`
    /// for a sketch.
    fn answer(self) -> Option<Vec<usize>> {
        match self {
            Self::HermiteVectors => Some(vec![1, 3]),
            Self::HermiteSketch => None,
            Self::BezierPoints => Some((0..5).collect()),
            Self::CoonsPoints => Some((0..4).collect()),
        }
    }
}

impl From<Task> for u8 {
    fn from(task: Task) -> Self {
        task.number()
    }
}

impl TryFrom<u8> for Task {
    type Error = Error;
    fn try_from(n: u8) -> Result<Self> {
        Self::from_number(n)
    }
}

/// An exercise: the solution and what of it the student must supply.
///
/// What the student sees: the entries not in `hidden`, and the key's curve
/// unless the answer is a sketch (for a Coons curve also its points R). What
/// the student supplies: the points of the `hidden` entries, in their order,
/// or (`sketch`) the curve itself as a freehand polyline.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Exercise {
    /// Which of the paper's tasks this is; `None` for one made from a curve
    /// that is not one of them.
    pub task: Option<Task>,
    /// The seed it was generated from, if it was generated.
    pub seed: Option<u64>,
    /// The solution: curve type and every entry (the `# exercise` metadata is
    /// not in it).
    pub key: Project,
    /// Indices into `key.entries` of what the student places, in placing order;
    /// empty for a sketch.
    pub hidden: Vec<usize>,
    /// Whether the curve is hidden and the answer is a freehand sketch of it.
    pub sketch: bool,
    /// The largest distance (canvas units) an answer's curve may have from the key's.
    pub tolerance: Tolerance,
}

impl Exercise {
    /// An exercise made from `key`: the student places the entries `hidden`
    /// (indices into `key.entries`, in placing order), or, when `sketch` is
    /// set, sketches the curve with every entry shown. It is named as the
    /// paper's task it matches, if any (a `hermite-1` arc with V0 V1 hidden is
    /// task 1, …).
    ///
    /// # Errors
    /// - [`Error::NoCurveType`] when `key` has no curve type, and every error
    ///   of [`Curve::new`] when its entries do not make its curve;
    /// - [`Error::BadExercise`] when nothing or everything is asked (no hidden
    ///   entry and no sketch; a sketch with hidden entries), or for an index
    ///   past the last entry or named twice.
    pub fn new(
        key: Project,
        hidden: Vec<usize>,
        sketch: bool,
        tolerance: Tolerance,
    ) -> Result<Self> {
        let kind = key.curve.ok_or(Error::NoCurveType)?;
        key.to_curve(Some(kind))?;
        if sketch && !hidden.is_empty() {
            return Err(Error::BadExercise(
                "a sketch exercise shows every point and vector; hide nothing, or do not ask for a sketch".into(),
            ));
        }
        if !sketch && hidden.is_empty() {
            return Err(Error::BadExercise(
                "choose what the student places (some points or vectors), or ask for a sketch of the curve".into(),
            ));
        }
        for (i, &h) in hidden.iter().enumerate() {
            let Some(entry) = key.entries.get(h) else {
                return Err(Error::BadExercise(format!(
                    "entry {h} does not exist: the curve has {} points and vectors, numbered from 0",
                    key.entries.len()
                )));
            };
            if hidden[..i].contains(&h) {
                return Err(Error::BadExercise(format!(
                    "{} is hidden twice",
                    entry_name(entry)
                )));
            }
        }
        let answer = (!sketch).then(|| hidden.clone());
        let task = Task::ALL
            .into_iter()
            .find(|t| t.kind() == kind && t.entries() == key.entries.len() && t.answer() == answer);
        Ok(Self {
            task,
            seed: None,
            key,
            hidden,
            sketch,
            tolerance,
        })
    }

    /// What the student is shown: the key's entries with the hidden ones left out.
    pub fn shown(&self) -> Vec<Entry> {
        self.key
            .entries
            .iter()
            .enumerate()
            .filter(|(i, _)| !self.hidden.contains(i))
            .map(|(_, e)| *e)
            .collect()
    }

    /// The names of what the student places, such as `["V0", "V1"]` (empty for a sketch).
    pub fn asked(&self) -> Vec<String> {
        self.hidden
            .iter()
            .map(|&i| entry_name(&self.key.entries[i]))
            .collect()
    }

    /// The project an answer makes: the key with the hidden entries moved to
    /// the answer's points, or for a sketch a project without a curve type
    /// holding the sketch's points.
    ///
    /// # Errors
    /// [`Error::AnswerCount`] when the answer has not one point per hidden
    /// entry; for a sketch, [`Error::TooFewSketchPoints`] below two points.
    pub fn answer_project(&self, answer: &[Point]) -> Result<Project> {
        if self.sketch {
            sketch_polyline(answer)?;
            return Ok(Project {
                curve: None,
                entries: answer
                    .iter()
                    .enumerate()
                    .map(|(i, &p)| Entry::p(i, p))
                    .collect(),
                ..Project::default()
            });
        }
        if answer.len() != self.hidden.len() {
            return Err(Error::AnswerCount {
                expected: self.hidden.len(),
                got: answer.len(),
            });
        }
        let mut project = Project {
            metadata: Vec::new(),
            recorded_ts: Vec::new(),
            ..self.key.clone()
        };
        for (&h, &p) in self.hidden.iter().zip(answer) {
            project.entries[h].point = p;
        }
        Ok(project)
    }
}

/// Scores an answer to `exercise`: the points of its hidden entries in order,
/// or for a sketch the polyline drawn. Passes when the answer's curve is
/// nowhere farther than the exercise's tolerance from the key's (see
/// [`compare`](crate::compare): the direction of a curve does not matter, so
/// Bézier points placed from P4 back to P0 trace the same curve and pass).
///
/// # Errors
/// As [`Exercise::answer_project`], and every error of
/// [`Curve::new`] for answer points that do not make a curve (not finite).
pub fn score(exercise: &Exercise, answer: &[Point]) -> Result<Verdict> {
    let submission = exercise.answer_project(answer)?;
    let key = polyline(&exercise.key)?;
    let got = match submission.curve {
        Some(kind) => curve_polyline(&submission.to_curve(Some(kind))?)?,
        None => sketch_polyline(answer)?,
    };
    Ok(compare_polylines(&key, &got, exercise.tolerance))
}

/// `P3` or `V0`.
fn entry_name(entry: &Entry) -> String {
    match entry.kind {
        EntryKind::P => format!("P{}", entry.index),
        EntryKind::V => format!("V{}", entry.index),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::DEFAULT_TOLERANCE;

    fn solved(task: Task, seed: u64) -> (Exercise, Vec<Point>) {
        let ex = generate(task, seed);
        let right: Vec<Point> = if ex.sketch {
            let curve = ex.key.to_curve(None).unwrap();
            (0..=60)
                .map(|k| curve.point(0, f64::from(k) / 60.0).unwrap())
                .collect()
        } else {
            ex.hidden.iter().map(|&h| ex.key.entries[h].point).collect()
        };
        (ex, right)
    }

    #[test]
    fn the_right_answer_passes_every_task() {
        for task in Task::ALL {
            for seed in 0..20 {
                let (ex, right) = solved(task, seed);
                let v = score(&ex, &right).unwrap();
                assert!(v.pass && v.max < 1.0, "task {task:?} seed {seed}: {v:?}");
            }
        }
    }

    #[test]
    fn a_nearly_right_answer_passes_and_a_wrong_one_fails() {
        for task in Task::ALL {
            let (ex, right) = solved(task, 5);
            let near: Vec<Point> = right
                .iter()
                .map(|&p| p + crate::Vec2::new(2.0, -2.0))
                .collect();
            let v = score(&ex, &near).unwrap();
            assert!(v.pass && v.max > 0.1, "{task:?} near: {v:?}");
            let wrong: Vec<Point> = right
                .iter()
                .enumerate()
                .map(|(i, &p)| p + crate::Vec2::new(0.0, if i % 2 == 0 { 120.0 } else { -120.0 }))
                .collect();
            let v = score(&ex, &wrong).unwrap();
            assert!(!v.pass && v.max > 20.0, "{task:?} wrong: {v:?}");
        }
    }

    #[test]
    fn a_mirrored_answer_fails() {
        for task in Task::ALL {
            let (ex, right) = solved(task, 9);
            // Mirror the answer in the horizontal middle line of the canvas.
            let mirrored: Vec<Point> = right.iter().map(|p| Point::new(p.x, 700.0 - p.y)).collect();
            let v = score(&ex, &mirrored).unwrap();
            assert!(!v.pass, "{task:?}: {v:?}");
        }
    }

    #[test]
    fn bezier_points_placed_in_reverse_pass() {
        let (ex, mut right) = solved(Task::BezierPoints, 3);
        right.reverse();
        let v = score(&ex, &right).unwrap();
        assert!(v.pass && v.max < 1e-6, "{v:?}");
    }

    #[test]
    fn an_answer_with_the_wrong_count_is_an_error() {
        let (ex, right) = solved(Task::CoonsPoints, 1);
        let err = score(&ex, &right[..3]).unwrap_err();
        assert_eq!(
            err.to_string(),
            "the answer has 3 points, but this exercise asks for 4",
            "{err:?}"
        );
    }

    #[test]
    fn a_made_exercise_is_named_as_the_task_it_matches() {
        let ex = generate(Task::HermiteVectors, 4);
        let made = Exercise::new(ex.key.clone(), vec![1, 3], false, DEFAULT_TOLERANCE).unwrap();
        assert_eq!(made.task, Some(Task::HermiteVectors), "{made:?}");
        assert_eq!(made.asked(), vec!["V0", "V1"], "{made:?}");
        let custom = Exercise::new(ex.key.clone(), vec![3], false, DEFAULT_TOLERANCE).unwrap();
        assert_eq!(custom.task, None, "{custom:?}");
        assert_eq!(custom.shown().len(), 3, "{custom:?}");
        let sketch = Exercise::new(ex.key, Vec::new(), true, crate::SKETCH_TOLERANCE).unwrap();
        assert_eq!(sketch.task, Some(Task::HermiteSketch), "{sketch:?}");
    }

    #[test]
    fn making_an_exercise_refuses_what_cannot_be_asked() {
        let key = generate(Task::CoonsPoints, 2).key;
        let cases: [(Vec<usize>, bool, &str); 4] = [
            (vec![], false, "choose what the student places (some points or vectors), or ask for a sketch of the curve"),
            (vec![1], true, "a sketch exercise shows every point and vector; hide nothing, or do not ask for a sketch"),
            (vec![4], false, "entry 4 does not exist: the curve has 4 points and vectors, numbered from 0"),
            (vec![2, 2], false, "P2 is hidden twice"),
        ];
        for (hidden, sketch, message) in cases {
            let err =
                Exercise::new(key.clone(), hidden.clone(), sketch, DEFAULT_TOLERANCE).unwrap_err();
            assert_eq!(err.to_string(), message, "{hidden:?} {sketch}");
        }
        let err = Exercise::new(Project::default(), vec![0], false, DEFAULT_TOLERANCE).unwrap_err();
        assert_eq!(err, Error::NoCurveType, "{err:?}");
    }

    #[test]
    fn task_numbers_round_trip() {
        for task in Task::ALL {
            assert_eq!(Task::from_number(task.number()), Ok(task), "{task:?}");
        }
        let err = Task::from_number(5).unwrap_err();
        assert_eq!(
            err.to_string(),
            "\"5\" is not an exercise task; expected 1, 2, 3 or 4 (or custom for an exercise made from a curve)",
            "{err:?}"
        );
    }
}
