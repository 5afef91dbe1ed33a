//! The exercise fixtures in `tests/fixtures/exercise/`: a generated task as its
//! file (the same on every machine), a spreadsheet-saved custom exercise, and
//! the exact message of each bad file.

use std::path::PathBuf;

use curvelab_core::{
    generate, read_exercise, score, write_exercise, CsvPreset, CurveKind, Point, Task,
};

fn fixture(name: &str) -> Vec<u8> {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../tests/fixtures/exercise")
        .join(name);
    std::fs::read(&path).unwrap_or_else(|e| panic!("cannot read {}: {e}", path.display()))
}

#[test]
fn task_1_seed_17_is_the_same_file_everywhere() {
    let text = write_exercise(&generate(Task::HermiteVectors, 17), CsvPreset::Canonical);
    let expected = String::from_utf8(fixture("task1-seed17.csv")).unwrap();
    assert_eq!(text, expected, "the generator changed");
    let back = read_exercise(expected.as_bytes()).unwrap();
    assert_eq!(back.seed, Some(17), "{back:?}");
    assert_eq!(back.asked(), ["V0", "V1"], "{back:?}");
}

#[test]
fn a_custom_exercise_saved_by_a_spreadsheet() {
    let ex = read_exercise(&fixture("custom-spreadsheet.csv")).unwrap();
    assert_eq!(
        (ex.task, ex.key.curve),
        (None, Some(CurveKind::CoonsN)),
        "{ex:?}"
    );
    assert_eq!(ex.tolerance.get(), 12.5, "{ex:?}");
    assert_eq!(ex.hidden, [2, 3], "{ex:?}");
    assert_eq!(ex.key.meta("title"), Some("Coons, two arcs"), "{ex:?}");
    assert_eq!(ex.key.entries[1].point, Point::new(300.5, 560.0), "{ex:?}");
    let right = [Point::new(500.0, 150.0), Point::new(700.0, 560.0)];
    let v = score(&ex, &right).unwrap();
    assert!(v.pass && v.max < 1e-9, "{v:?}");
    let wrong = [Point::new(500.0, 150.0), Point::new(700.0, 460.0)];
    let v = score(&ex, &wrong).unwrap();
    assert!(!v.pass && v.max > 12.5, "{v:?}");
}

#[test]
fn bad_exercise_files_say_what_is_wrong_and_where() {
    let cases = [
        ("not-an-exercise.csv", "line 1: this file is not an exercise: it has no \"# exercise-answer:\" line saying what the student places (such as V0 V1, or sketch)"),
        ("unknown-task.csv", "line 3: \"7\" is not an exercise task; expected 1, 2, 3 or 4 (or custom for an exercise made from a curve)"),
        ("bad-tolerance.csv", "line 4: \"ten\" is not a tolerance; expected a number of canvas units, 0 or more (such as 10)"),
        ("negative-tolerance.csv", "line 4: \"-5\" is not a tolerance; expected a number of canvas units, 0 or more (such as 10)"),
        ("bad-seed.csv", "line 4: \"-1\" is not a seed; expected a whole number 0 … 18446744073709551615"),
        ("bad-answer-name.csv", "line 4: \"Q3\" is not a point or vector name; expected names such as P0 or V1, or sketch"),
        ("answer-not-in-curve.csv", "line 4: \"V2\" is not in this curve; it has P0 … P1 and V0 … V1"),
        ("answer-twice.csv", "line 4: V0 is hidden twice"),
        ("empty-answer.csv", "line 4: choose what the student places (some points or vectors), or ask for a sketch of the curve"),
        ("wrong-task.csv", "line 3: this file does not hold task 1: task 1 is a hermite-1 arc whose vectors the student places (# exercise-answer: V0 V1)"),
        ("no-curve-line.csv", "line 2: an exercise needs the curve type of its solution: add a \"# curve:\" line"),
        ("solution-too-short.csv", "line 3: the solution is not a curve: a \"Hermite, first degree\" curve needs at least 2 points, but 1 was given"),
        ("second-answer-line.csv", "line 5: a second \"# exercise-answer:\" line; it is already set on line 4"),
    ];
    for (name, message) in cases {
        let err = read_exercise(&fixture(&format!("bad/{name}"))).unwrap_err();
        assert_eq!(err.to_string(), message, "{name}");
    }
}
