//! CurveLab's core: Hermite, Bézier and Coons curves, their sampling, the
//! project model and its CSV file format, and PNG rendering.
//!
//! Everything here works on values, strings and bytes: no file paths, no UI,
//! no Tauri, so the same code runs in the desktop app, the `curvelab` command
//! and (later) WebAssembly.

#![warn(missing_docs)]

mod error;
mod kind;
mod point;
#[cfg(feature = "render")]
mod render;
mod sample;

pub use error::{Error, Result};
pub use kind::{CurveFamily, CurveKind};
pub use point::{Point, Vec2};
#[cfg(feature = "render")]
pub use render::{
    render_pixmap, render_png, Palette, RenderOptions, Rgb, Scene, Theme, MAX_COORDINATE,
    MAX_SCALE, MIN_SCALE,
};
pub use sample::Sample;
