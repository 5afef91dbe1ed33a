//! The review's work on the bytes of its files: a submission's summary and its distance to the
//! key, the key itself, a submission's thumbnail, and the summary of a class as CSV. The shell
//! reads the files the user chose and hands their bytes here.

use curvelab_core::{
    Comparison, CurveKind, EntryKind, Project, RenderOptions, Scale, Scene, SummaryLine, Theme,
    Tolerance, DEFAULT_TOLERANCE,
};
use serde::{Deserialize, Serialize};
use ts_rs::TS;

use crate::error::{AppError, CmdResult, ErrorKind, ShellCode};

/// The most files `review_inspect` reads in one call (the UI asks in batches, to stay responsive).
pub const MAX_BATCH: usize = 200;

/// Thumbnails are pictures of the 1000 × 700 plane at 0.25 … 0.5 pixels per unit.
const THUMBNAIL_SCALES: std::ops::RangeInclusive<f32> = 0.25..=0.5;

/// Lines and dots of a thumbnail are this many times as thick as in a picture of the same size,
/// so that a curve shrunk to a quarter still reads at a glance.
const THUMBNAIL_WEIGHT: f32 = 2.5;

/// What the gallery shows of one submission.
#[derive(Debug, Clone, Serialize, TS)]
#[serde(rename_all = "camelCase")]
pub struct Submission {
    /// The handle it was asked for by.
    pub file: String,
    /// The file name.
    pub name: String,
    /// The curve type the file names, if it names one.
    #[ts(as = "Option<CurveKind>")]
    pub curve: Option<&'static str>,
    /// How many control points P it has.
    pub points: usize,
    /// How many Hermite vectors V it has.
    pub vectors: usize,
    /// Why it cannot be shown or scored: the import error (with line and column) or the curve's.
    #[serde(skip_serializing_if = "Option::is_none")]
    #[ts(optional)]
    pub error: Option<AppError>,
    /// Its distance to the key, when a key is chosen and both make a curve.
    #[serde(skip_serializing_if = "Option::is_none")]
    #[ts(optional)]
    pub comparison: Option<Comparison>,
}

impl Submission {
    /// The entry of a file named `name` that could not be read.
    #[must_use]
    pub fn unreadable(name: String, error: AppError) -> Self {
        Self {
            file: String::new(),
            name,
            curve: None,
            points: 0,
            vectors: 0,
            error: Some(error),
            comparison: None,
        }
    }
}

/// The request of `review_list`.
#[derive(Debug, Clone, Deserialize, TS)]
pub struct ListRequest {
    /// Handles of chosen or dropped files and folders.
    pub items: Vec<String>,
}

/// How far the listing of a review's folders is: what `review_list` tells on its way.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize, TS)]
pub struct ListProgress {
    /// Entries of the folders looked at so far.
    pub looked: usize,
    /// CSV files found so far.
    pub found: usize,
}

/// The request of `review_set_key`.
#[derive(Debug, Clone, Deserialize, TS)]
pub struct SetKeyRequest {
    /// The handle of a chosen file, or null for no key.
    pub file: Option<String>,
}

/// The request of `review_inspect`.
#[derive(Debug, Clone, Deserialize, TS)]
pub struct InspectRequest {
    /// Handles of the files, as `review_list` gave them.
    pub files: Vec<String>,
    tolerance: f64,
}

impl InspectRequest {
    /// The tolerance to score the batch with, once the batch is known to be small enough.
    ///
    /// # Errors
    /// `review.batch` for more than [`MAX_BATCH`] files; `check.bad-tolerance` for a tolerance
    /// that is not a finite number ≥ 0.
    pub fn tolerance(&self) -> CmdResult<Tolerance> {
        if self.files.len() > MAX_BATCH {
            return Err(AppError::shell(
                ErrorKind::InvalidInput,
                ShellCode::ReviewBatch,
                [("limit", MAX_BATCH.into())],
                format!("At most {MAX_BATCH} files are read at a time."),
            ));
        }
        Ok(Tolerance::new(self.tolerance)?)
    }
}

/// The summary of the file `name` holding `bytes`, scored against `key` when there is one.
#[must_use]
pub fn inspect(
    name: String,
    bytes: &[u8],
    key: Option<&ChosenKey>,
    tolerance: Tolerance,
) -> Submission {
    let project = match read(bytes, &name) {
        Ok(project) => project,
        Err(error) => return Submission::unreadable(name, error),
    };
    let mut out = Submission {
        file: String::new(),
        name: name.clone(),
        curve: project.curve.map(CurveKind::id),
        points: project.count(EntryKind::P),
        vectors: project.count(EntryKind::V),
        error: None,
        comparison: None,
    };
    let scored = match key {
        Some(key) => curvelab_core::compare(&key.project, &project, tolerance).map(Some),
        None => project
            .curve
            .map_or(Ok(None), |_| project.to_curve(None).map(|_| None)),
    };
    match scored {
        Ok(comparison) => out.comparison = comparison,
        Err(err) => out.error = Some(AppError::from_file(&name, &err)),
    }
    out
}

/// The project in the file `name` holding `bytes`; errors name the file (and its line and column).
fn read(bytes: &[u8], name: &str) -> CmdResult<Project> {
    curvelab_core::read_csv(bytes).map_err(|err| AppError::from_file(name, &err))
}

/// The request of `review_thumbnail`.
#[derive(Debug, Clone, Deserialize, TS)]
pub struct ThumbnailRequest {
    /// The handle of the file.
    pub file: String,
    /// Pixels per unit of the plane, 0.25 … 0.5 (more on a high-density screen).
    scale: f32,
    /// Draw on the dark background.
    #[serde(default)]
    dark: bool,
}

/// A small PNG picture of the submission `name` holding `bytes`, drawn by the core as "Save
/// image" draws it (without labels and caption). A file without a curve type (a sketch) is drawn
/// as its line.
///
/// # Errors
/// The file's import error, or its curve's, naming the file.
pub fn thumbnail_png(name: &str, bytes: &[u8], request: &ThumbnailRequest) -> CmdResult<Vec<u8>> {
    let project = read(bytes, name)?;
    let scale = request
        .scale
        .clamp(*THUMBNAIL_SCALES.start(), *THUMBNAIL_SCALES.end());
    let options = RenderOptions {
        scale: Scale::new(scale).unwrap_or(Scale::MIN),
        grid: true,
        indices: false,
        caption: false,
        construction: false,
        theme: if request.dark {
            Theme::Dark
        } else {
            Theme::Light
        },
        weight: THUMBNAIL_WEIGHT,
    };
    thumbnail_scene(&project)
        .and_then(|scene| curvelab_core::render_png(&scene, &options))
        .map_err(|err| AppError::from_file(name, &err))
}

/// The picture of a project: its curve with the recorded sampling, or (without a curve type)
/// the line through its points, which is how a sketch is compared with a key.
fn thumbnail_scene(project: &Project) -> curvelab_core::Result<Scene> {
    if project.curve.is_some() {
        let curve = project.to_curve(None)?;
        return Scene::from_curve(&curve, &project.recorded_sampling());
    }
    Ok(Scene::sketch(&project.placed()))
}

/// The key file as the review shows it.
#[derive(Debug, Clone, Serialize, TS)]
#[serde(rename_all = "camelCase")]
pub struct KeyInfo {
    name: String,
    /// Where it is, for the tooltip.
    shown: String,
    #[ts(as = "Option<CurveKind>")]
    curve: Option<&'static str>,
    points: usize,
    vectors: usize,
    /// The tolerance to check against, in canvas units.
    tolerance: f64,
}

/// The key the submissions are compared with, as the review holds it.
#[derive(Debug, Clone)]
pub struct ChosenKey {
    /// What the review shows of it.
    pub info: KeyInfo,
    project: Project,
}

/// The key file `name` (shown as `shown`) holding `bytes`: a project whose curve the submissions
/// are measured to, or an exercise (its solution is the key, its tolerance the one to check
/// against). See `curvelab_core::read_key`.
///
/// # Errors
/// The file's import error, or its curve's, naming the file.
pub fn read_key(name: String, shown: String, bytes: &[u8]) -> CmdResult<ChosenKey> {
    let key =
        curvelab_core::read_key(bytes).map_err(|err| AppError::from_file(&name, err.error()))?;
    let project = key.project;
    let info = KeyInfo {
        shown,
        name,
        curve: project.curve.map(CurveKind::id),
        points: project.count(EntryKind::P),
        vectors: project.count(EntryKind::V),
        tolerance: key.tolerance.unwrap_or(DEFAULT_TOLERANCE).get(),
    };
    Ok(ChosenKey { info, project })
}

/// One line of the summary, as the gallery knows it (the columns of `curvelab check --summary`).
#[derive(Debug, Clone, Deserialize, TS)]
pub struct SummaryRow {
    file: String,
    #[ts(as = "Option<CurveKind>")]
    curve: Option<String>,
    /// Null when the file could not be read.
    points: Option<usize>,
    /// The key's tolerance, when a key is chosen.
    tolerance: Option<f64>,
    comparison: Option<Comparison>,
    error: Option<String>,
    /// The line of the file where reading it failed.
    line: Option<usize>,
}

/// The request of `review_export_summary`.
#[derive(Debug, Clone, Deserialize, TS)]
pub struct SummaryRequest {
    rows: Vec<SummaryRow>,
}

/// The summary of a review as CSV, in the columns `curvelab check --summary` writes too
/// (`curvelab_core::summary_csv`): `curvelab_core::SUMMARY_HEADER` and one line per row, in the
/// gallery's order.
#[must_use]
pub fn summary_csv(request: &SummaryRequest) -> String {
    let lines: Vec<SummaryLine> = request
        .rows
        .iter()
        .map(|r| SummaryLine {
            file: r.file.clone(),
            curve: r.curve.clone(),
            points: r.points,
            tolerance: r.comparison.map(|c| c.tolerance).or(r.tolerance),
            score: r.comparison,
            error: r.error.clone(),
            line: r.line,
        })
        .collect();
    curvelab_core::summary_csv(&lines)
}

#[cfg(test)]
mod tests {
    use super::*;

    const BEZIER: &str = "# curvelab 1\n# curve: bezier-2\nkind,index,x,y,arc,t\nP,0,100,100,,\nP,1,500,600,,\nP,2,900,100,,\n";
    const HERMITE: &str = "# curvelab 1\n# curve: hermite-1\nkind,index,x,y,arc,t\nP,0,100,100,,\nV,0,200,300,,\nP,1,800,200,,\nV,1,900,100,,\n";

    fn tol(d: f64) -> Tolerance {
        Tolerance::new(d).expect("a valid tolerance")
    }

    fn key_of(name: &str, text: &str) -> ChosenKey {
        read_key(name.into(), format!("/class/{name}"), text.as_bytes()).expect("a valid key")
    }

    fn inspected(name: &str, text: &str, key: Option<&ChosenKey>, tolerance: f64) -> Submission {
        inspect(name.into(), text.as_bytes(), key, tol(tolerance))
    }

    #[test]
    fn a_good_file_gives_its_type_and_counts() {
        let s = inspected("anna.csv", HERMITE, None, 10.0);
        assert_eq!(
            (s.name.as_str(), s.curve, s.points, s.vectors),
            ("anna.csv", Some("hermite-1"), 2, 2),
            "{s:?}"
        );
        assert!(s.error.is_none() && s.comparison.is_none(), "{s:?}");
    }

    #[test]
    fn a_broken_file_gives_its_error_with_line_and_column() {
        let s = inspected(
            "bad.csv",
            "# curvelab 1\n# curve: bezier-2\nkind,index,x,y,arc,t\nP,0,1.234,5,100,,\n",
            None,
            10.0,
        );
        let err = s.error.expect("an import error");
        assert_eq!(err.kind, ErrorKind::Csv, "{err:?}");
        assert_eq!(err.line, Some(4), "{err:?}");
        assert!(
            err.message.starts_with("bad.csv: line 4"),
            "{}",
            err.message
        );
        assert_eq!((s.curve, s.points), (None, 0), "nothing else is known");
    }

    #[test]
    fn too_few_points_for_the_curve_type_is_an_error_of_the_submission() {
        let s = inspected(
            "short.csv",
            "# curve: bezier-3\nkind,index,x,y,arc,t\nP,0,1,1,,\nP,1,2,2,,\n",
            None,
            10.0,
        );
        assert_eq!((s.curve, s.points), (Some("bezier-3"), 2), "{s:?}");
        let err = s.error.expect("the curve cannot be made");
        assert!(
            err.message.starts_with("short.csv: ") && err.message.contains('4'),
            "{}",
            err.message
        );
    }

    #[test]
    fn with_a_key_the_same_curve_passes_and_another_fails() {
        let key = key_of("key.csv", BEZIER);
        let same = inspected("same.csv", BEZIER, Some(&key), 10.0);
        let c = same.comparison.expect("scored");
        assert!(c.pass && c.max < 1e-9, "{c:?}");
        let moved = BEZIER.replace("P,1,500,600", "P,1,500,400");
        let other = inspected("moved.csv", &moved, Some(&key), 10.0);
        let c = other.comparison.expect("scored");
        assert!(!c.pass && c.max > 10.0 && c.mean > 0.0, "{c:?}");
        assert!((c.tolerance - 10.0).abs() < 1e-12, "{c:?}");
        let loose = inspected("moved.csv", &moved, Some(&key), c.max + 1.0);
        assert!(loose.comparison.expect("scored").pass, "{loose:?}");
    }

    #[test]
    fn with_a_key_a_broken_file_is_still_one_entry_with_its_error() {
        let key = key_of("key.csv", BEZIER);
        let s = inspected("x.csv", "kind,index\nQ,0\n", Some(&key), 10.0);
        assert!(s.error.is_some() && s.comparison.is_none(), "{s:?}");
    }

    #[test]
    fn an_exercise_key_gives_its_solution_and_its_tolerance() {
        let key = curvelab_core::read_csv(BEZIER.as_bytes()).expect("project");
        let exercise =
            curvelab_core::Exercise::new(key, vec![1], false, tol(7.5)).expect("exercise");
        let text = curvelab_core::write_exercise(&exercise, curvelab_core::CsvPreset::Canonical);
        let key = key_of("task.csv", &text);
        assert_eq!(key.info.tolerance, 7.5, "{:?}", key.info);
        assert_eq!(
            (key.info.curve, key.info.points),
            (Some("bezier-2"), 3),
            "{:?}",
            key.info
        );
        let same = inspected("same.csv", BEZIER, Some(&key), 7.5);
        assert!(same.comparison.expect("scored").pass, "the solution passes");
    }

    #[test]
    fn a_project_key_is_checked_against_the_default_tolerance() {
        let key = key_of("key.csv", BEZIER);
        assert_eq!(
            (key.info.name.as_str(), key.info.shown.as_str()),
            ("key.csv", "/class/key.csv"),
            "{:?}",
            key.info
        );
        assert_eq!(
            key.info.tolerance,
            DEFAULT_TOLERANCE.get(),
            "{:?}",
            key.info
        );
    }

    #[test]
    fn a_key_that_makes_no_curve_is_refused() {
        let err = read_key(
            "key.csv".into(),
            "key.csv".into(),
            b"# curve: bezier-3\nkind,index,x,y,arc,t\nP,0,1,1,,\n",
        )
        .expect_err("not a key");
        assert_eq!(
            (err.code, err.message.as_str()),
            (
                "curve.too-few-points",
                "key.csv: a \"Bézier, third degree\" curve needs at least 4 points, but 1 was given"
            ),
            "the file is named and the core's code kept"
        );
    }

    #[test]
    fn a_bad_tolerance_or_too_large_a_batch_is_refused() {
        let request = |files: usize, tolerance: f64| InspectRequest {
            files: vec![String::new(); files],
            tolerance,
        };
        for t in [-1.0, f64::NAN, f64::INFINITY] {
            let err = request(1, t).tolerance().expect_err("a bad tolerance");
            assert_eq!(err.code, "check.bad-tolerance", "tolerance {t}: {err:?}");
        }
        assert!(request(1, 0.0).tolerance().is_ok(), "zero is a tolerance");
        let err = request(MAX_BATCH + 1, 10.0)
            .tolerance()
            .expect_err("too many");
        assert_eq!(err.code, "review.batch", "{err:?}");
        assert!(request(MAX_BATCH, 10.0).tolerance().is_ok(), "a full batch");
    }

    #[test]
    fn thumbnails_are_small_pngs_of_curves_and_sketches() {
        let png_size = |scene: &Scene| {
            let options = RenderOptions {
                scale: Scale::MIN,
                indices: false,
                caption: false,
                ..RenderOptions::default()
            };
            let png = curvelab_core::render_png(scene, &options).expect("png");
            assert_eq!(&png[1..4], b"PNG", "a PNG signature");
            // The IHDR chunk: width and height, big-endian, at bytes 16..24.
            let w = u32::from_be_bytes(png[16..20].try_into().expect("4 bytes"));
            let h = u32::from_be_bytes(png[20..24].try_into().expect("4 bytes"));
            (w, h)
        };
        let curve = curvelab_core::read_csv(HERMITE.as_bytes()).expect("project");
        let scene = thumbnail_scene(&curve).expect("scene");
        assert!(scene.samples.len() > 50, "{} samples", scene.samples.len());
        assert_eq!(png_size(&scene), (250, 175), "250 × 175 pixels");
        let sketch = curvelab_core::read_csv(b"10,10\n200,300\n400,100\n").expect("x,y list");
        let scene = thumbnail_scene(&sketch).expect("scene");
        let ts: Vec<f64> = scene.samples.iter().map(|s| s.t).collect();
        assert_eq!(ts, [0.0, 0.5, 1.0], "the sketch's points in order");
        assert_eq!(png_size(&scene), (250, 175), "250 × 175 pixels");
    }

    #[test]
    fn a_thumbnail_is_drawn_at_a_thumbnails_scale() {
        let size = |scale: f32| {
            let request = ThumbnailRequest {
                file: String::new(),
                scale,
                dark: false,
            };
            let png = thumbnail_png("a.csv", HERMITE.as_bytes(), &request).expect("png");
            let w = u32::from_be_bytes(png[16..20].try_into().expect("4 bytes"));
            let h = u32::from_be_bytes(png[20..24].try_into().expect("4 bytes"));
            (w, h)
        };
        assert_eq!(size(0.25), (250, 175), "a quarter");
        assert_eq!(size(8.0), (500, 350), "at most a half");
        assert_eq!(size(f32::NAN), (250, 175), "not a number: a quarter");
        let err = thumbnail_png(
            "bad.csv",
            b"kind,index\nQ,0\n",
            &ThumbnailRequest {
                file: String::new(),
                scale: 0.25,
                dark: true,
            },
        )
        .expect_err("not a project");
        assert!(err.message.starts_with("bad.csv: "), "{}", err.message);
    }

    #[test]
    fn the_gallery_rows_become_the_cores_summary() {
        let request: SummaryRequest = serde_json::from_str(
            r#"{"rows": [
              {"file": "anna.csv", "curve": "bezier-2", "points": 3, "tolerance": 10,
               "comparison": {"max": 1.23456, "mean": 0.5, "tolerance": 10, "pass": true},
               "error": null, "line": null},
              {"file": "=bob, \"2\".csv", "curve": null, "points": null, "tolerance": 10,
               "comparison": null,
               "error": "bad.csv: line 4, column 3: \"1.234,5\" is not a number", "line": 4},
              {"file": "cyril.csv", "curve": "coons-n", "points": 6, "tolerance": null,
               "comparison": null, "error": null, "line": null}
            ]}"#,
        )
        .expect("rows as the page sends them");
        let text = summary_csv(&request);
        assert_eq!(
            text.lines().collect::<Vec<_>>(),
            [
                curvelab_core::SUMMARY_HEADER,
                "anna.csv,bezier-2,3,pass,1.235,0.500,10,,",
                "\"'=bob, \"\"2\"\".csv\",,,error,,,10,4,\"bad.csv: line 4, column 3: \"\"1.234,5\"\" is not a number\"",
                "cyril.csv,coons-n,6,,,,,,",
            ],
            "{text}"
        );
    }
}
