//! The file operations on bytes and text: reading a project (or an exercise), writing CSV and
//! PNG. Where the bytes come from and go to (dialogs, paths, the browser's pickers) is the
//! caller's business.

use curvelab_core::{CsvPreset, RenderOptions, Scale, Scene, MAX_CSV_BYTES};
use serde::Deserialize;
use ts_rs::TS;

use super::ExerciseDto;
use crate::dto::{xy, CurveDto, CurveSettings, OpenedProject};
use crate::error::{AppError, CmdResult, ErrorKind, ShellCode};

/// Reads the CSV project in `bytes`, named `name` in messages; an exercise file also fills in
/// its exercise (its solution is the project). The project has no file yet: the caller gives it
/// the one it came from, when it may be written.
pub fn parse_project(bytes: &[u8], name: &str) -> CmdResult<OpenedProject> {
    let project = curvelab_core::read_csv(bytes).map_err(|err| AppError::from_file(name, &err))?;
    let exercise = if curvelab_core::is_exercise(&project) {
        let exercise =
            curvelab_core::read_exercise(bytes).map_err(|err| AppError::from_file(name, &err))?;
        Some(ExerciseDto::from_core(&exercise))
    } else {
        None
    };
    let settings =
        CurveSettings::of_project(&project).map_err(|err| AppError::from_file(name, &err))?;
    Ok(OpenedProject {
        settings,
        exercise,
        file: None,
        name: name.to_owned(),
        curve: project.curve.map(|k| k.id()),
        points: project.placed().into_iter().map(xy).collect(),
        replay: project.recorded_ts,
    })
}

/// The request of `import_text`.
#[derive(Debug, Clone, Deserialize, TS)]
pub struct ImportText {
    name: String,
    text: String,
}

/// Reads a CSV project given as text; nothing is read from disk.
pub fn import_text(request: ImportText) -> CmdResult<OpenedProject> {
    if request.text.len() > MAX_CSV_BYTES {
        return Err(AppError::shell(
            ErrorKind::InvalidInput,
            ShellCode::ImportTooLarge,
            [("file", request.name.as_str().into())],
            format!("{} is too large to import.", request.name),
        ));
    }
    parse_project(request.text.as_bytes(), &request.name)
}

/// The CSV dialects the UI offers.
#[derive(Debug, Clone, Copy, Deserialize, TS)]
#[serde(rename_all = "lowercase")]
#[ts(rename = "CsvPreset")]
pub enum Preset {
    /// [`CsvPreset::Canonical`]: `,`, decimal point, LF.
    Canonical,
    /// [`CsvPreset::Spreadsheet`]: `;`, decimal comma, BOM, CRLF.
    Spreadsheet,
}

impl From<Preset> for CsvPreset {
    fn from(preset: Preset) -> Self {
        match preset {
            Preset::Canonical => Self::Canonical,
            Preset::Spreadsheet => Self::Spreadsheet,
        }
    }
}

/// The project as the text of a CSV file in the dialect `preset`.
pub fn csv_text(project: &CurveDto, preset: Preset) -> CmdResult<String> {
    let curve = project.curve()?;
    Ok(curvelab_core::export_csv(
        &curve,
        &project.arcs,
        preset.into(),
    )?)
}

/// The request of `save_image`.
#[derive(Debug, Clone, Deserialize, TS)]
pub struct ImageRequest {
    project: CurveDto,
    scale: f32,
    grid: bool,
    indices: bool,
}

/// The project drawn as a PNG file (by the core, not a screenshot).
pub fn png_bytes(request: &ImageRequest) -> CmdResult<Vec<u8>> {
    let curve = request.project.curve()?;
    let scene = Scene::from_curve(&curve, &request.project.arcs)?;
    let options = RenderOptions {
        scale: Scale::new(request.scale)?,
        grid: request.grid,
        indices: request.indices,
        ..RenderOptions::default()
    };
    Ok(curvelab_core::render_png(&scene, &options)?)
}

impl AppError {
    /// A core error about the file `name`, with the file's line and column when there are.
    pub fn from_file(name: &str, err: &curvelab_core::Error) -> Self {
        let kind = match err {
            curvelab_core::Error::FileTooLarge { .. } => ErrorKind::Io,
            _ => ErrorKind::Csv,
        };
        let mut args: std::collections::BTreeMap<_, _> = err.args().into_iter().collect();
        args.insert("source", name.into());
        Self {
            kind,
            code: err.code().as_str(),
            args,
            message: format!("{name}: {err}"),
            line: err.line(),
            column: err.column(),
        }
    }
}
