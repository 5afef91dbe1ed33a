//! `curvelab render`: PNG pictures of one file or of a whole folder of submissions.

use std::fs;
use std::path::{Path, PathBuf};

use clap::Args;
use curvelab_core::{CurveKind, RenderOptions, Scene, Step};

use crate::input::{self, CurveChoice, Failure, InputError};
use crate::progress::Progress;

/// Draw the curve of each FILE as a PNG picture, as the app's "Save image" does.
#[derive(Debug, Args)]
#[command(
    after_help = "Examples:\n  curvelab render task1.csv -o task1.png --scale 2 --indices\n  curvelab render submissions/*.csv --out-dir pictures\n\nWith --out-dir each FILE becomes DIR/NAME.png. A file that cannot be read is one\nline on stderr (FILE:LINE: message); the others are still drawn, and the exit\nstatus is 2 when any failed."
)]
pub(crate) struct RenderArgs {
    /// The CSV file(s) to draw.
    #[arg(required = true, value_name = "FILE")]
    files: Vec<PathBuf>,
    /// The PNG to write (one FILE only).
    #[arg(
        short = 'o',
        long = "out",
        value_name = "OUT.png",
        conflicts_with = "out_dir"
    )]
    out: Option<PathBuf>,
    /// The folder to write NAME.png into, one per FILE (created if missing).
    #[arg(long, value_name = "DIR")]
    out_dir: Option<PathBuf>,
    /// The curve type, as for `curvelab sample`; the file's own when left out.
    #[arg(long, value_name = "ID", value_parser = input::parse_curve)]
    curve: Option<CurveKind>,
    /// Δt for every arc; the file's recorded sampling (else 0.01) when left out.
    #[arg(long, value_name = "DT", value_parser = input::parse_step)]
    step: Option<Step>,
    /// Pixels per unit of the 1000 × 700 plane: 1 gives 1000 × 700, 4 gives 4000 × 2800.
    #[arg(long, value_name = "S", default_value_t = 1.0)]
    scale: f32,
    /// Label the points P0, P1, …, V0, …, R0, ….
    #[arg(long)]
    indices: bool,
    /// Leave out the grid and axes.
    #[arg(long)]
    no_grid: bool,
}

/// Runs `curvelab render`.
pub(crate) fn run(args: &RenderArgs) -> Result<(), Failure> {
    let targets = targets(args).map_err(|message| {
        eprintln!("curvelab render: {message}");
        Failure::Reported
    })?;
    let choice = CurveChoice {
        kind: args.curve,
        step: args.step,
    };
    let options = RenderOptions {
        scale: args.scale,
        grid: !args.no_grid,
        indices: args.indices,
        ..RenderOptions::default()
    };
    let mut progress = Progress::new(targets.len());
    let mut failed = 0;
    for (file, out) in &targets {
        if let Err(err) = render_one(file, out, choice, &options) {
            progress.clear();
            eprintln!("{err}");
            failed += 1;
        }
        progress.advance();
    }
    progress.finish();
    if failed == 0 {
        Ok(())
    } else {
        if targets.len() > 1 {
            eprintln!("{failed} of {} files could not be drawn", targets.len());
        }
        Err(Failure::Reported)
    }
}

/// Each input with the picture it becomes.
fn targets(args: &RenderArgs) -> Result<Vec<(PathBuf, PathBuf)>, String> {
    match (&args.out, &args.out_dir) {
        (Some(out), None) => match args.files.as_slice() {
            [file] => Ok(vec![(file.clone(), out.clone())]),
            _ => Err("-o takes one FILE; use --out-dir DIR for several".into()),
        },
        (None, Some(dir)) => {
            fs::create_dir_all(dir)
                .map_err(|e| format!("cannot create the folder {}: {e}", dir.display()))?;
            Ok(args
                .files
                .iter()
                .map(|f| (f.clone(), dir.join(png_name(f))))
                .collect())
        }
        _ => Err("say where the picture goes: -o OUT.png, or --out-dir DIR".into()),
    }
}

fn png_name(file: &Path) -> PathBuf {
    let stem = file
        .file_stem()
        .map_or_else(|| "curve".into(), |s| s.to_string_lossy().into_owned());
    PathBuf::from(format!("{stem}.png"))
}

fn render_one(
    file: &Path,
    out: &Path,
    choice: CurveChoice,
    options: &RenderOptions,
) -> Result<(), InputError> {
    let loaded = input::load(file, choice)?;
    let png = Scene::from_curve(&loaded.curve, &loaded.sampling)
        .and_then(|scene| curvelab_core::render_png(&scene, options))
        .map_err(|e| input::core_error(file, &e))?;
    fs::write(out, png)
        .map_err(|e| InputError::new(file, None, format!("cannot write {}: {e}", out.display())))
}
