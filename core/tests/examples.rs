//! The app's built-in examples (`examples/*.csv`) teach nothing the app could not
//! make: every point and vector tip lies in the plane a click can reach, every
//! recorded sample is what the core computes at `t_k = k·Δt`, and the four task
//! examples are exercise files of the paper's tasks.

use std::path::{Path, PathBuf};

use curvelab_core::{
    read_csv, read_exercise, sample, write_csv, write_exercise, ArcSampling, CsvPreset, Step, Task,
};

fn examples() -> Vec<(String, String)> {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("../examples");
    let mut files: Vec<PathBuf> = std::fs::read_dir(&dir)
        .unwrap_or_else(|e| panic!("cannot list {}: {e}", dir.display()))
        .map(|e| e.expect("an entry").path())
        .filter(|p| p.extension().is_some_and(|x| x == "csv"))
        .collect();
    files.sort();
    assert!(
        files.len() >= 15,
        "figures 2–8, four tasks, four shapes: {files:?}"
    );
    files
        .into_iter()
        .map(|p| {
            let name = p.file_name().unwrap().to_string_lossy().into_owned();
            let text = std::fs::read_to_string(&p)
                .unwrap_or_else(|e| panic!("cannot read {}: {e}", p.display()));
            (name, text)
        })
        .collect()
}

#[test]
fn every_point_and_vector_tip_lies_in_the_plane() {
    for (name, text) in examples() {
        let project = read_csv(text.as_bytes()).unwrap_or_else(|e| panic!("{name}: {e}"));
        for e in &project.entries {
            let p = e.point;
            assert!(
                (0.0..=1000.0).contains(&p.x) && (0.0..=700.0).contains(&p.y),
                "{name}: {:?}{} at ({}, {}) is outside the plane 0..1000 × 0..700",
                e.kind,
                e.index,
                p.x,
                p.y
            );
        }
    }
}

/// Δt of each arc as the file's `C` rows record it (its second t), `None` for no rows.
fn recorded_steps(name: &str, ts: &[Vec<f64>]) -> Vec<ArcSampling> {
    ts.iter()
        .enumerate()
        .map(|(arc, ts)| {
            let dt = *ts
                .get(1)
                .unwrap_or_else(|| panic!("{name}: arc {arc} has fewer than two samples"));
            ArcSampling::Step(Step::new(dt).unwrap_or_else(|e| panic!("{name}: arc {arc}: {e}")))
        })
        .collect()
}

#[test]
fn recorded_samples_are_exactly_what_the_core_samples() {
    let mut with_samples = 0;
    for (name, text) in examples() {
        let project = read_csv(text.as_bytes()).unwrap_or_else(|e| panic!("{name}: {e}"));
        if project.recorded_ts.is_empty() {
            continue;
        }
        with_samples += 1;
        // With its settings (a Catmull-Rom's α and τ from its metadata), as the app reads it.
        let curve = project
            .to_curve(None)
            .unwrap_or_else(|e| panic!("{name}: {e}"));
        let sampling = recorded_steps(&name, &project.recorded_ts);
        assert_eq!(sampling.len(), curve.arc_count(), "{name}: one Δt per arc");
        let samples = sample(&curve, &sampling).unwrap_or_else(|e| panic!("{name}: {e}"));
        // The whole file as the app would export it: the same t values, the same numbers.
        let written = write_csv(&project, &samples, CsvPreset::Canonical);
        if written != text {
            let first = written
                .lines()
                .zip(text.lines())
                .enumerate()
                .find(|(_, (w, t))| w != t)
                .map(|(i, (w, t))| {
                    format!("line {}: the core gives {w:?}, the file has {t:?}", i + 1)
                });
            panic!(
                "{name}: the C rows are not the core's samples at t = k·Δt; {}",
                first.unwrap_or_else(|| "the files differ in length".to_owned())
            );
        }
    }
    assert!(with_samples >= 1, "figure 8 records its samples");
}

#[test]
fn the_figure_8_example_keeps_one_step_per_arc() {
    let (name, text) = examples()
        .into_iter()
        .find(|(n, _)| n.starts_with("fig8-"))
        .expect("figure 8");
    let project = read_csv(text.as_bytes()).unwrap();
    let steps: Vec<ArcSampling> = recorded_steps(&name, &project.recorded_ts);
    let expected: Vec<ArcSampling> = [0.01, 0.02, 0.03, 0.04, 0.05]
        .into_iter()
        .map(|dt| ArcSampling::Step(Step::new(dt).unwrap()))
        .collect();
    assert_eq!(steps, expected, "{name}: Δt 0.01 … 0.05, one per arc");
}

#[test]
fn the_task_examples_are_exercise_files_of_their_tasks() {
    let tasks: Vec<(String, String)> = examples()
        .into_iter()
        .filter(|(n, _)| n.starts_with("task"))
        .collect();
    assert_eq!(
        tasks.len(),
        4,
        "{:?}",
        tasks.iter().map(|t| &t.0).collect::<Vec<_>>()
    );
    for (name, text) in tasks {
        let number: u8 = name[4..5].parse().unwrap_or_else(|e| panic!("{name}: {e}"));
        let ex = read_exercise(text.as_bytes()).unwrap_or_else(|e| panic!("{name}: {e}"));
        assert_eq!(
            ex.task,
            Some(Task::from_number(number).unwrap()),
            "{name}: {ex:?}"
        );
        assert!(
            ex.key.recorded_ts.is_empty(),
            "{name}: an exercise records no samples"
        );
        assert_eq!(
            write_exercise(&ex, CsvPreset::Canonical),
            text,
            "{name} is not in the form the app saves exercises in"
        );
    }
}
