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
        lengths: project.length_column,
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

/// The project as the text of a CSV file in the dialect `preset`; with `lengths`, the optional
/// `s` column, each sample's length from the curve's start as the core measures it.
pub fn csv_text(project: &CurveDto, preset: Preset, lengths: bool) -> CmdResult<String> {
    let curve = project.curve()?;
    let export = if lengths {
        curvelab_core::export_csv_with_lengths
    } else {
        curvelab_core::export_csv
    };
    Ok(export(&curve, &project.arcs, preset.into())?)
}

/// The request of `save_image`.
#[derive(Debug, Clone, Deserialize, TS)]
pub struct ImageRequest {
    project: CurveDto,
    scale: f32,
    grid: bool,
    indices: bool,
    /// The curvature comb over the whole curve, as the canvas shows it.
    #[serde(default)]
    #[ts(optional, as = "Option<bool>")]
    comb: bool,
    /// The moving frame and osculating circle at this point of the curve, as the canvas shows it.
    #[serde(default)]
    #[ts(optional)]
    frame: Option<CurvePoint>,
}

/// A point of a curve: arc `arc` at `t`.
#[derive(Debug, Clone, Copy, Deserialize, TS)]
pub struct CurvePoint {
    arc: usize,
    t: f64,
}

/// How many comb teeth a picture's curve gets in all, shared by its arcs (8 to 48 steps each),
/// as on the canvas.
const IMAGE_COMB_TEETH: usize = 480;

/// The project drawn as a PNG file (by the core, not a screenshot).
pub fn png_bytes(request: &ImageRequest) -> CmdResult<Vec<u8>> {
    let curve = request.project.curve()?;
    let mut scene = Scene::from_curve(&curve, &request.project.arcs)?;
    if request.comb {
        let steps = (IMAGE_COMB_TEETH / curve.arc_count().max(1)).clamp(8, 48);
        scene.measures.comb = Some(curve.comb(steps + 1));
    }
    if let Some(at) = request.frame {
        let point = curve.point(at.arc, at.t)?;
        scene.measures.frame = curve.frame(at.arc, at.t)?.map(|f| (point, f));
    }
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
