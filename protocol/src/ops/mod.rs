//! What the commands compute, without Tauri: the desktop shell wraps these in commands, and the
//! WebAssembly build (`wasm/`) exports the same functions to the browser, so both speak exactly
//! the same request and reply shapes.

mod curve;
mod exercise;
mod files;
mod lengths;
mod marks;
pub mod review;

pub use curve::*;
pub use exercise::*;
pub use files::*;
pub use lengths::*;
pub use marks::*;
