//! What CurveLab's page and its Rust side say to each other, in one place: the shapes of the
//! requests and replies ([`dto`] and those of [`ops`]), the error every command returns
//! ([`error::AppError`]), and the work behind each command ([`ops`]).
//!
//! Nothing here opens a file, a dialog or a window: it works on values, text and bytes over
//! `curvelab-core`. The desktop shell (`src-tauri/`) wraps these operations in Tauri commands
//! and adds what needs the system (dialogs, drops, the handles of chosen files, saving); the
//! WebAssembly build (`wasm/`) exports the same operations to the browser. So the UI's
//! `api.ts` sends the same JSON to either, and gets the same replies and errors back.

#![warn(missing_docs)]

#[cfg(any(test, feature = "test-support"))]
pub mod checked_in;
pub mod commands;
pub mod dto;
pub mod error;
pub mod events;
pub mod ops;
pub mod ts;
