//! `curvelab render`: PNG pictures of one file or of a whole folder of submissions.

use std::collections::{HashMap, HashSet};
use std::fs;
use std::path::{Path, PathBuf};

use clap::Args;
use curvelab_core::{CurveKind, RenderOptions, Scale, Scene, Step};
use curvelab_files::FileId;

use crate::expand::expand;
use crate::input::{self, shown_path, CurveChoice, Failure, InputError};
use crate::output::{check_output, say, write_file, Inputs};
use crate::progress::Progress;

/// Draw the curve of each FILE as a PNG picture, as the app's "Save image" does.
#[derive(Debug, Args)]
#[command(
    after_help = "Examples:\n  curvelab render task1.csv -o task1.png --scale 2 --indices\n  curvelab render submissions/*.csv --out-dir pictures\n\nWith --out-dir each FILE becomes DIR/NAME.png; two FILEs of one NAME are refused.\nNo picture is written over one of the FILEs, a folder, a device or a read-only\nfile, and each is written whole or not at all. A file that cannot be read is one\nline on stderr (FILE:LINE: message); the others are still drawn, and the exit\nstatus is 2 when any failed."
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
    /// Pixels per unit of the 1000 × 700 plane, 0.25 … 8: 1 gives 1000 × 700, 4 gives 4000 × 2800.
    #[arg(long, value_name = "S", default_value = "1", value_parser = parse_scale)]
    scale: Scale,
    /// Label the points P0, P1, …, V0, …, R0, ….
    #[arg(long)]
    indices: bool,
    /// Leave out the grid and axes.
    #[arg(long)]
    no_grid: bool,
}

/// Runs `curvelab render`.
pub(crate) fn run(args: &RenderArgs) -> Result<(), Failure> {
    let files = expand(&args.files);
    let targets = plan(args, &files).map_err(|message| {
        say(format!("curvelab render: {message}"));
        Failure::Reported
    })?;
    // Only now that every argument is known to be good.
    if let Some(dir) = &args.out_dir {
        fs::create_dir_all(dir).map_err(|e| {
            say(format!(
                "curvelab render: cannot create the folder {}: {}",
                shown_path(dir),
                input::io_message(&e)
            ));
            Failure::Reported
        })?;
    }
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
            say(err);
            failed += 1;
        }
        progress.advance();
    }
    progress.finish();
    if failed == 0 {
        Ok(())
    } else {
        if targets.len() > 1 {
            say(format!(
                "{failed} of {} files could not be drawn",
                targets.len()
            ));
        }
        Err(Failure::Reported)
    }
}

/// Each input with the picture it becomes, once every output is known to be safe to write:
/// none is an input or a folder, a device or a read-only file, and no two inputs become the
/// same picture. Nothing is written or created here.
fn plan(args: &RenderArgs, files: &[PathBuf]) -> Result<Vec<(PathBuf, PathBuf)>, String> {
    let targets = match (&args.out, &args.out_dir) {
        (Some(out), None) => match files {
            [file] => vec![(file.clone(), out.clone())],
            _ => return Err("-o takes one FILE; use --out-dir DIR for several".into()),
        },
        (None, Some(dir)) => {
            if fs::metadata(dir).is_ok_and(|m| !m.is_dir()) {
                return Err(format!("{} is not a folder", shown_path(dir)));
            }
            in_folder(files, dir)?
        }
        _ => return Err("say where the picture goes: -o OUT.png, or --out-dir DIR".into()),
    };
    let inputs = Inputs::new(files.iter().map(PathBuf::as_path));
    for (_, out) in &targets {
        check_output(out, &inputs)?;
    }
    Ok(targets)
}

/// `DIR/NAME.png` for each input `…/NAME.csv`; the same file named twice is drawn once, and
/// two files that would give one name are refused, naming both. Names that differ only in
/// letter case count as one, as they are one file on Windows and macOS.
fn in_folder(files: &[PathBuf], dir: &Path) -> Result<Vec<(PathBuf, PathBuf)>, String> {
    let mut seen_inputs = HashSet::new();
    let mut by_name: HashMap<String, &Path> = HashMap::new();
    let mut targets = Vec::with_capacity(files.len());
    for file in files {
        let id = FileId::of(file).map_or_else(|| Err(file.clone()), Ok);
        if !seen_inputs.insert(id) {
            continue;
        }
        let name = png_name(file);
        let key = name.to_string_lossy().to_lowercase();
        if let Some(first) = by_name.insert(key, file) {
            return Err(format!(
                "{} and {} would both be drawn as {}: render them into different folders, or rename one",
                shown_path(first),
                shown_path(file),
                shown_path(&dir.join(&name))
            ));
        }
        targets.push((file.clone(), dir.join(name)));
    }
    Ok(targets)
}

fn png_name(file: &Path) -> PathBuf {
    let stem = file
        .file_stem()
        .map_or_else(|| "curve".into(), |s| s.to_string_lossy().into_owned());
    PathBuf::from(format!("{stem}.png"))
}

/// Parses `--scale`: pixels per unit, from 0.25 to 8.
fn parse_scale(text: &str) -> Result<Scale, String> {
    text.parse()
        .map_err(|e: curvelab_core::ParseValueError| e.to_string())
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
    write_file(out, &png).map_err(|message| InputError::new(file, None, message))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn scales_are_checked_as_arguments() {
        assert_eq!(parse_scale("2").map(Scale::get), Ok(2.0), "a scale");
        for bad in ["0.1", "100", "NaN", "inf", "two"] {
            assert!(parse_scale(bad).is_err(), "{bad}");
        }
    }

    #[test]
    fn two_inputs_of_one_name_are_refused_naming_both() {
        let files = [PathBuf::from("a/x.csv"), PathBuf::from("b/X.csv")];
        let err = in_folder(&files, Path::new("out")).expect_err("one picture for two files");
        assert!(
            err.starts_with("a/x.csv and b/X.csv would both be drawn as out"),
            "{err}"
        );
    }
}
