//! What the command-line tests share: running `curvelab` in the fixtures folder.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

/// The shared CSV fixtures, `tests/fixtures` at the repository root.
pub(crate) fn fixtures() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../tests/fixtures")
}

/// Runs `curvelab ARGS…` in the fixtures folder.
pub(crate) fn curvelab(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_curvelab"))
        .args(args)
        .current_dir(fixtures())
        .output()
        .expect("the curvelab binary runs")
}
