//! CurveLab's core for the browser: the desktop app's commands, as WebAssembly functions.
//!
//! The request and reply shapes, the error and the work behind each function are
//! `curvelab-protocol`'s, as in the desktop shell, so the UI's `api.ts` sends the same JSON to
//! either backend. Requests and replies cross as JSON text (`serde_json` with `float_roundtrip`:
//! every f64 arrives exactly as sent); samples and PNG files cross as typed arrays. A failure is
//! thrown as the JSON of the protocol's `AppError` `{ kind, code, args, message, line?, column? }`.
//! The handles of files chosen on the desktop are the shell's; the browser's backend makes its
//! own, and its pickers report their own errors.

use curvelab_protocol::dto::CurveDto;
use curvelab_protocol::error::{AppError, CmdResult, ErrorKind, ShellCode};
use curvelab_protocol::ops::{self, ImageRequest, Preset};
use serde::de::DeserializeOwned;
use serde::{Deserialize, Serialize};
use wasm_bindgen::prelude::wasm_bindgen;

/// Every `core` command of the protocol's table (`curvelab_protocol::commands`) is exported here
/// under its own name, taking the request's JSON text: one missing or renamed fails to compile.
/// The `page` commands the browser's page answers itself, over the functions after them here
/// (`open_bytes`, `export_csv`, `render_png`, `exercise_file`, `open_exercise_bytes`).
macro_rules! exported {
    ($($serves:ident $name:ident: $request:ty => $reply:ty;)*) => {
        $(exported!(@one $serves $name);)*
    };
    (@one core $name:ident) => {
        const _: () = {
            let _ = $name;
        };
    };
    (@one $serves:ident $name:ident) => {};
}

curvelab_protocol::with_commands!(exported);

/// A reply, or the JSON text of the error the UI receives.
type Reply<T> = Result<T, String>;

/// The version of CurveLab this core belongs to.
#[wasm_bindgen]
#[must_use]
pub fn app_version() -> String {
    ops::app_version().to_owned()
}

/// The ten curve types with their placement rules, as JSON.
///
/// # Errors
/// None in practice: the list always serializes.
#[wasm_bindgen]
pub fn curve_kinds() -> Reply<String> {
    reply(Ok(ops::curve_kinds()))
}

/// Every sample of the curve `{ curve, points, arcs }` as flat `[arc, t, x, y]` quadruples.
///
/// # Errors
/// The `AppError` JSON when the request is malformed or the curve is not valid.
#[wasm_bindgen]
pub fn sample_curve(request: &str) -> Reply<Vec<f64>> {
    parse::<CurveDto>(request)
        .and_then(|r| ops::sample_flat(&r))
        .map_err(|e| error_json(&e))
}

/// The length from the curve's start to each sample of `{ curve, points, arcs }`, as JSON.
///
/// # Errors
/// The `AppError` JSON when the request is malformed or the curve is not valid.
#[wasm_bindgen]
pub fn sample_lengths(request: &str) -> Reply<String> {
    reply(parse::<CurveDto>(request).and_then(|r| ops::sample_lengths(&r)))
}

/// `from, from + Δt, …` ending at exactly 1, for `{ from, step }`, as JSON.
///
/// # Errors
/// The `AppError` JSON when the request is malformed or Δt is out of range.
#[wasm_bindgen]
pub fn step_ts(request: &str) -> Reply<String> {
    reply(parse(request).and_then(ops::step_ts))
}

/// One arc at one t (`{ curve, points, arc, t, construction? }`), as the JSON `Evaluation`.
///
/// # Errors
/// The `AppError` JSON when the request is malformed, the curve invalid or t out of range.
#[wasm_bindgen]
pub fn eval_curve(request: &str) -> Reply<String> {
    reply(parse(request).and_then(ops::eval_curve))
}

/// The basis functions of `{ curve, degree, samples }` over t in [0, 1], as JSON.
///
/// # Errors
/// The `AppError` JSON when the request is malformed.
#[wasm_bindgen]
pub fn basis_table(request: &str) -> Reply<String> {
    reply(parse(request).and_then(ops::basis_table))
}

/// The speed and curvature of every arc of `{ curve, points, settings? }`, as JSON.
///
/// # Errors
/// The `AppError` JSON when the request is malformed or the curve invalid.
#[wasm_bindgen]
pub fn profile_curve(request: &str) -> Reply<String> {
    reply(parse(request).and_then(ops::profile_curve))
}

/// The piece `keep` ("first" or "second") of the Bézier curve `{ curve, points }` cut at `t`,
/// as the JSON `{ curve, points }`.
///
/// # Errors
/// The `AppError` JSON when the request is malformed or the curve is not a Bézier curve.
#[wasm_bindgen]
pub fn split_curve(request: &str) -> Reply<String> {
    reply(parse(request).and_then(ops::split_curve))
}

/// The extremes, inflections, cusps, tight box, curvature comb and joins of the curve
/// `{ curve, points, settings? }`, as JSON.
///
/// # Errors
/// The `AppError` JSON when the request is malformed or the curve invalid.
#[wasm_bindgen]
pub fn mark_curve(request: &str) -> Reply<String> {
    reply(parse(request).and_then(ops::mark_curve))
}

/// The Bézier curve `{ curve, points }` one degree higher, as the JSON `{ curve, points }`.
///
/// # Errors
/// The `AppError` JSON when the request is malformed or the curve is not a Bézier curve.
#[wasm_bindgen]
pub fn elevate_curve(request: &str) -> Reply<String> {
    reply(parse(request).and_then(ops::elevate_curve))
}

/// The curve `{ curve, points, settings, to }` in the type `to`, as the JSON `{ curve, points }`.
///
/// # Errors
/// The `AppError` JSON when the request is malformed or the conversion is not exact.
#[wasm_bindgen]
pub fn convert_curve(request: &str) -> Reply<String> {
    reply(parse(request).and_then(ops::convert_curve))
}

/// Reads the CSV project `{ name, text }` as the JSON `OpenedProject` (it has no `file`).
///
/// # Errors
/// The `AppError` JSON naming the file, line and column of what could not be read.
#[wasm_bindgen]
pub fn import_text(request: &str) -> Reply<String> {
    reply(parse(request).and_then(ops::import_text))
}

/// The most bytes a CSV file may have; the page reads at most one more before asking the core.
#[wasm_bindgen]
#[must_use]
pub fn max_csv_bytes() -> usize {
    curvelab_core::MAX_CSV_BYTES
}

/// Reads the bytes of the CSV file `name` (chosen or dropped by the user) as the JSON
/// `OpenedProject`; as the desktop reads a file, so the same files fail with the same message.
///
/// # Errors
/// The `AppError` JSON naming the file, line and column of what could not be read.
#[wasm_bindgen]
pub fn open_bytes(name: &str, bytes: &[u8]) -> Reply<String> {
    reply(ops::parse_project(bytes, name))
}

/// The request of [`export_csv`]: the desktop `export_project` without its file choice.
#[derive(Debug, Clone, Deserialize)]
struct ExportRequest {
    project: CurveDto,
    preset: Preset,
    /// Whether to write the `s` column.
    #[serde(default)]
    lengths: bool,
}

/// The text of the CSV file of `{ project, preset }`.
///
/// # Errors
/// The `AppError` JSON when the request is malformed or the curve is not valid.
#[wasm_bindgen]
pub fn export_csv(request: &str) -> Reply<String> {
    parse::<ExportRequest>(request)
        .and_then(|r| ops::csv_text(&r.project, r.preset, r.lengths))
        .map_err(|e| error_json(&e))
}

/// The PNG file of `{ project, scale, grid, indices }`, drawn by the core.
///
/// # Errors
/// The `AppError` JSON when the request is malformed, the curve invalid or the scale out of range.
#[wasm_bindgen]
pub fn render_png(request: &str) -> Reply<Vec<u8>> {
    parse::<ImageRequest>(request)
        .and_then(|r| ops::png_bytes(&r))
        .map_err(|e| error_json(&e))
}

/// The paper's task `{ task, seed }` (1 … 4; the paper: see `curvelab-core`'s crate docs), as the
/// JSON `ExerciseDto`: the same on every machine.
///
/// # Errors
/// The `AppError` JSON when the request is malformed or the task unknown.
#[wasm_bindgen]
pub fn generate_exercise(request: &str) -> Reply<String> {
    reply(parse(request).and_then(ops::generate_exercise))
}

/// Scores the answer of `{ exercise, answer }`, as the JSON `Checked`.
///
/// # Errors
/// The `AppError` JSON when the request is malformed or the answer cannot be scored.
#[wasm_bindgen]
pub fn check_answer(request: &str) -> Reply<String> {
    reply(parse(request).and_then(ops::check_answer))
}

/// An exercise from `{ project, hidden, sketch, tolerance }`, as the JSON `ExerciseDto`.
///
/// # Errors
/// The `AppError` JSON when the request is malformed or the exercise not valid.
#[wasm_bindgen]
pub fn make_exercise(request: &str) -> Reply<String> {
    reply(parse(request).and_then(ops::make_exercise))
}

/// The exercise file of `{ exercise, preset }`: `{ name, text }`, the name to suggest and the text.
///
/// # Errors
/// The `AppError` JSON when the request is malformed or the exercise not valid.
#[wasm_bindgen]
pub fn exercise_file(request: &str) -> Reply<String> {
    reply(parse(request).and_then(|r| ops::exercise_file(&r)))
}

/// Reads the bytes of the exercise file `name` as the JSON `OpenedExercise`.
///
/// # Errors
/// The `AppError` JSON naming the file, line and column of what could not be read.
#[wasm_bindgen]
pub fn open_exercise_bytes(name: &str, bytes: &[u8]) -> Reply<String> {
    reply(ops::parse_exercise(bytes, name))
}

/// Reads a request; a malformed one is a bug of the caller, reported as such.
fn parse<T: DeserializeOwned>(json: &str) -> CmdResult<T> {
    serde_json::from_str(json).map_err(|e| {
        AppError::shell(
            ErrorKind::Internal,
            ShellCode::BadRequest,
            [("reason", e.to_string().into())],
            format!("The request could not be read: {e}."),
        )
    })
}

fn reply<T: Serialize>(result: CmdResult<T>) -> Reply<String> {
    let value = result.map_err(|e| error_json(&e))?;
    serde_json::to_string(&value).map_err(|e| {
        error_json(&AppError::shell(
            ErrorKind::Internal,
            ShellCode::Stopped,
            [(
                "reason",
                format!("the reply could not be written: {e}").into(),
            )],
            format!("The work stopped: the reply could not be written: {e}."),
        ))
    })
}

fn error_json(err: &AppError) -> String {
    serde_json::to_string(err).unwrap_or_else(|_| {
        r#"{"kind":"internal","code":"internal.stopped","args":{"reason":"an error could not be reported"},"message":"The work stopped: an error could not be reported."}"#.to_owned()
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn samples_are_flat_quadruples_ending_at_one() {
        let flat =
            sample_curve(r#"{"curve":"bezier-1","points":[[0,0],[10,20]],"arcs":[{"step":0.5}]}"#)
                .expect("a line samples");
        assert_eq!(
            flat,
            vec![0.0, 0.0, 0.0, 0.0, 0.0, 0.5, 5.0, 10.0, 0.0, 1.0, 10.0, 20.0],
            "samples: {flat:?}"
        );
    }

    #[test]
    fn an_invalid_curve_is_an_app_error_a_student_can_read() {
        let err = sample_curve(r#"{"curve":"coons-4","points":[[0,0]],"arcs":[]}"#)
            .expect_err("one point is no Coons curve");
        let value: serde_json::Value = serde_json::from_str(&err).expect("the error is JSON");
        assert_eq!(value["kind"], "invalid-input", "error: {err}");
        let message = value["message"].as_str().unwrap_or_default();
        assert!(
            message.starts_with(char::is_uppercase),
            "message: {message}"
        );
    }

    #[test]
    fn a_malformed_request_is_an_internal_error() {
        let err = step_ts("{\"from\":").expect_err("cut-off JSON");
        assert!(err.contains("\"kind\":\"internal\""), "error: {err}");
    }

    #[test]
    fn import_names_the_file_and_line_of_a_bad_row() {
        let request = serde_json::json!({ "name": "task.csv", "text": "x,y\n1,2\n3,zz\n" });
        let err = import_text(&request.to_string()).expect_err("zz is no number");
        let value: serde_json::Value = serde_json::from_str(&err).expect("the error is JSON");
        assert_eq!(value["kind"], "csv", "error: {err}");
        assert_eq!(value["line"], 3, "error: {err}");
        assert!(
            value["message"]
                .as_str()
                .unwrap_or_default()
                .starts_with("task.csv"),
            "error: {err}"
        );
    }

    #[test]
    fn export_then_import_gives_back_the_points_exactly() {
        let points = [[0.1, 0.2], [1.0 / 3.0, 2.0 / 3.0], [1e-300, 123_456.789]];
        let project =
            serde_json::json!({ "curve": "bezier-2", "points": points, "arcs": [{"step": 0.25}] });
        let text = export_csv(
            &serde_json::json!({ "project": project, "preset": "canonical" }).to_string(),
        )
        .expect("exports");
        let opened = import_text(&serde_json::json!({ "name": "a.csv", "text": text }).to_string())
            .expect("imports");
        let value: serde_json::Value = serde_json::from_str(&opened).expect("JSON");
        let back: Vec<[f64; 2]> = serde_json::from_value(value["points"].clone()).expect("points");
        assert_eq!(back, points, "opened: {opened}");
        assert_eq!(value["curve"], "bezier-2", "opened: {opened}");
    }

    #[test]
    fn the_png_starts_with_the_png_signature() {
        let request = serde_json::json!({
            "project": { "curve": "bezier-1", "points": [[0, 0], [100, 100]], "arcs": [] },
            "scale": 1.0, "grid": true, "indices": true,
        });
        let png = render_png(&request.to_string()).expect("renders");
        assert_eq!(
            &png[..8],
            b"\x89PNG\r\n\x1a\n",
            "first bytes: {:?}",
            &png[..8]
        );
    }

    #[test]
    fn a_malformed_request_has_a_code_the_ui_words() {
        let err = generate_exercise("[]").expect_err("no task");
        let value: serde_json::Value = serde_json::from_str(&err).expect("the error is JSON");
        assert_eq!(value["code"], "internal.bad-request", "error: {err}");
        assert!(value["args"]["reason"].is_string(), "error: {err}");
    }

    #[test]
    fn an_exercise_file_opens_as_a_project_with_its_exercise() {
        let exercise = generate_exercise(r#"{"task":4,"seed":9}"#).expect("generates");
        let request = format!(r#"{{"exercise":{exercise},"preset":"spreadsheet"}}"#);
        let file: serde_json::Value =
            serde_json::from_str(&exercise_file(&request).expect("writes")).expect("JSON");
        assert_eq!(file["name"], "task4-seed9.csv", "file: {file}");
        let text = file["text"].as_str().unwrap_or_default();
        let opened: serde_json::Value =
            serde_json::from_str(&open_bytes("task4-seed9.csv", text.as_bytes()).expect("opens"))
                .expect("JSON");
        let generated: serde_json::Value = serde_json::from_str(&exercise).expect("JSON");
        assert_eq!(opened["exercise"], generated, "opened: {opened}");
        let again: serde_json::Value = serde_json::from_str(
            &open_exercise_bytes("task4-seed9.csv", text.as_bytes()).expect("opens"),
        )
        .expect("JSON");
        assert_eq!(again["exercise"], generated, "opened: {again}");
    }

    #[test]
    fn checking_the_solution_of_a_made_exercise_passes() {
        let points = [[0, 0], [500, 600], [1000, 0]];
        let project = serde_json::json!({ "curve": "bezier-2", "points": points, "arcs": [] });
        let request = serde_json::json!({ "project": project, "hidden": [1], "sketch": false, "tolerance": null });
        let exercise = make_exercise(&request.to_string()).expect("makes");
        let check = format!(r#"{{"exercise":{exercise},"answer":[[500,600]]}}"#);
        let checked: serde_json::Value =
            serde_json::from_str(&check_answer(&check).expect("checks")).expect("JSON");
        assert_eq!(checked["verdict"]["pass"], true, "checked: {checked}");
        let wrong = format!(r#"{{"exercise":{exercise},"answer":[[500,0]]}}"#);
        let checked: serde_json::Value =
            serde_json::from_str(&check_answer(&wrong).expect("checks")).expect("JSON");
        assert_eq!(checked["verdict"]["pass"], false, "checked: {checked}");
    }

    #[test]
    fn kinds_list_every_kind_of_the_core() {
        let kinds = curve_kinds().expect("lists");
        let value: Vec<serde_json::Value> = serde_json::from_str(&kinds).expect("JSON");
        assert_eq!(
            value.len(),
            curvelab_core::CurveKind::ALL.len(),
            "kinds: {kinds}"
        );
        assert_eq!(value[0]["hasVectors"], true, "kinds: {kinds}");
    }
}
