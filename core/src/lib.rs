//! CurveLab's core: Hermite, Bézier, Coons and Catmull-Rom curves, their sampling, the
//! project model and its CSV file format, and PNG rendering.
//!
//! Everything here works on values, strings and bytes: no file paths, no UI,
//! no Tauri, so the same code runs in the desktop app, the `curvelab` command
//! and, compiled to WebAssembly (`wasm/`), in the web build and in the app's
//! page while a point is dragged.
//!
//! # The paper
//!
//! CurveLab follows one article, and "the paper" in this crate's docs (and
//! across the project) always means it:
//!
//! > Norbert Annuš and Ondrej Takáč (J. Selye University, Komárno),
//! > *Teaching of Interpolation and Approximation Curves through Computer
//! > Simulation*, Information Technologies and Learning Tools, 2024.
//!
//! It gives the ten curve types ([`CurveKind`]), the formulas, the default
//! Δt of 0.01, its Figure 8 (arcs plotted with different Δt) and the four exam
//! tasks of its section 6 ([`Task`]). The docs elsewhere cite it by number
//! with a pointer back here ("the paper (see the crate docs), eq. (6)"); where
//! a printed formula is wrong, the doc of the code that implements it says
//! which term and gives the correct form.

#![warn(missing_docs)]

mod bernstein;
mod bezier;
mod catmull_rom;
mod checked;
mod compare;
mod continuity;
mod convert;
mod coons;
mod csv_io;
mod cubic;
mod curve;
mod dd;
mod document;
mod error;
mod error_code;
mod exercise;
mod features;
mod frame;
mod hermite;
mod key;
mod kind;
mod kochanek_bartels;
mod length;
mod limits;
mod natural;
mod point;
mod project;
mod quoted;
#[cfg(feature = "render")]
mod render;
mod sample;
mod summary;

pub use catmull_rom::{cardinal_basis, Alpha, CatmullRom, Tension};
pub use compare::{compare, Comparison, Tolerance, DEFAULT_TOLERANCE};
pub use continuity::{Continuity, Join};
pub use convert::Conversion;
pub use csv_io::{
    read_csv, write_csv, write_csv_with_lengths, write_samples_csv, write_samples_csv_with,
    CsvPreset,
};
pub use curve::{
    basis, ArcEval, Construction, Curve, FamilySettings, MAX_CONSTRUCTION_POINTS, MAX_COORDINATE,
};
pub use document::{export_csv, export_csv_with_lengths};
pub use error::{Error, ParseValueError, Result};
pub use error_code::{Arg, Args, Code};
pub use exercise::{
    generate, is_exercise, read_exercise, score, write_exercise, Exercise, Task, Verdict,
    SKETCH_TOLERANCE,
};
pub use features::{Axis, Comb, Extreme, Features, Mark, Tooth};
pub use frame::{Frame, Osculating};
pub use key::{read_key, Key, KeyError};
pub use kind::{ArcRule, CurveFamily, CurveKind, PartNames, Setting};
pub use kochanek_bartels::{Bias, KbContinuity, KochanekBartels};
pub use limits::{MAX_CSV_BYTES, MAX_CSV_ENTRIES, MAX_CSV_LINES, MAX_POINTS, MAX_SAMPLES};
pub use point::{Point, Vec2};
pub use project::{Entry, EntryKind, Project};
pub use quoted::{shown, Quoted, QUOTE_CHARS};
#[cfg(feature = "render")]
pub use render::{
    render_pixmap, render_png, Measures, Palette, RenderOptions, Rgb, Scale, Scene, SceneKind,
    Theme, MAX_RENDER_COORDINATE, MAX_SCALE, MIN_SCALE,
};
pub use render::{UiRole, UI_ROLES};
pub use sample::{
    sample, sample_arcs_into, sample_by_length, sample_into, step_ts, step_ts_from, ArcSampling,
    Sample, Spacing, Step,
};
pub use summary::{summary_csv, SummaryLine, SUMMARY_HEADER};
