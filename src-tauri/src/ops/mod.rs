//! What the commands compute, without Tauri: the desktop shell wraps these in commands, and the
//! WebAssembly build (`wasm/`, which includes this folder with `dto.rs` and `error.rs`) exports
//! the same functions to the browser, so both speak exactly the same request and reply shapes.

mod curve;
mod exercise;
mod files;

pub(crate) use curve::*;
pub(crate) use exercise::*;
pub(crate) use files::*;
