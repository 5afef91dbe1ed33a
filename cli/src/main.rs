//! The `curvelab` command: sample and render CurveLab CSV files without opening the app.

mod input;
mod progress;
mod render;
mod sample;

use std::process::ExitCode;

use clap::{Parser, Subcommand};

use crate::input::Failure;

/// Sample and render CurveLab CSV files (the files the app exports).
#[derive(Debug, Parser)]
#[command(
    name = "curvelab",
    version,
    after_help = "Examples:\n  curvelab sample task1.csv\n  curvelab sample points.csv --curve bezier --step 0.05 > samples.csv\n  curvelab render submissions/*.csv --out-dir pictures\n\nExit status: 0 on success, 2 when an input could not be used (one line on stderr:\nFILE:LINE: message)."
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Debug, Subcommand)]
enum Command {
    Sample(sample::SampleArgs),
    Render(render::RenderArgs),
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    let result = match cli.command {
        Command::Sample(args) => sample::run(&args),
        Command::Render(args) => render::run(&args),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(Failure::Reported) => ExitCode::from(2),
    }
}
