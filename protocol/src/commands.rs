//! The one list of the app's commands: each with its request, its reply and the front ends that
//! serve it. The WebAssembly build checks its exports against it (`wasm/src/lib.rs`), and the UI's `Commands` type (`ui/src/protocol.gen.ts`) is
//! written from it, which types `api.ts`'s calls and the browser's dispatch (`web/backend.ts`).
//! So a command renamed here, or a request or reply changed, fails to compile on each side.
//!
//! Each line is `serves name: Request => Reply;`, where `serves` is one of
//! - `core`: both front ends; the WebAssembly build exports a function of the same name;
//! - `page`: both front ends; in the browser the page answers it with its own file pickers and
//!   downloads, over the WebAssembly build's functions;
//! - `desktop`: only the desktop app (the teacher's review, reading a file by its handle); the
//!   browser's backend refuses it with a message saying so.
//!
//! The request is what the page sends as `request` (`()` for none). [`Samples`] and [`Png`]
//! stand for the binary replies that skip JSON.

use ts_rs::{Config, TS};

/// Calls the macro `$then` with the command table: `$( $serves:ident $name:ident: $request:ty =>
/// $reply:ty; )*`. The types are written with `$crate` paths, so they resolve anywhere.
#[macro_export]
macro_rules! with_commands {
    ($then:ident) => {
        $then! {
            core app_version: () => ::std::string::String;
            core curve_kinds: () => ::std::vec::Vec<$crate::ops::KindInfo>;
            core sample_curve: $crate::dto::CurveDto => $crate::commands::Samples;
            core sample_lengths: $crate::dto::CurveDto => ::std::vec::Vec<f64>;
            core step_ts: $crate::ops::StepFrom => ::std::vec::Vec<f64>;
            core eval_curve: $crate::ops::EvalRequest => $crate::ops::Evaluation;
            core basis_table: $crate::ops::BasisRequest => $crate::ops::BasisTable;
            core profile_curve: $crate::ops::ProfileRequest => $crate::ops::Profile;
            core split_curve: $crate::ops::SplitRequest => $crate::ops::Elevated;
            core mark_curve: $crate::ops::ProfileRequest => $crate::ops::CurveMarks;
            core elevate_curve: $crate::ops::ElevateRequest => $crate::ops::Elevated;
            core convert_curve: $crate::ops::ConvertRequest => $crate::ops::Converted;
            page open_project: () => ::std::option::Option<$crate::dto::OpenedProject>;
            desktop open_file: $crate::dto::OpenFileRequest => $crate::dto::OpenedProject;
            core import_text: $crate::ops::ImportText => $crate::dto::OpenedProject;
            page export_project: $crate::dto::ExportRequest
                => ::std::option::Option<$crate::dto::Chosen>;
            page save_image: $crate::ops::ImageRequest => ::std::option::Option<::std::string::String>;
            page set_dirty: $crate::dto::DirtyRequest => ();
            desktop review_pick_files: () => ::std::option::Option<::std::vec::Vec<$crate::dto::Chosen>>;
            desktop review_pick_folder: () => ::std::option::Option<::std::vec::Vec<$crate::dto::Chosen>>;
            desktop review_list: $crate::ops::review::ListRequest
                => ::std::option::Option<::std::vec::Vec<$crate::dto::Chosen>>;
            desktop review_stop_listing: () => ();
            desktop review_inspect: $crate::ops::review::InspectRequest
                => ::std::vec::Vec<$crate::ops::review::Submission>;
            desktop review_thumbnail: $crate::ops::review::ThumbnailRequest => $crate::commands::Png;
            desktop review_pick_key: () => ::std::option::Option<$crate::ops::review::KeyInfo>;
            desktop review_set_key: $crate::ops::review::SetKeyRequest
                => ::std::option::Option<$crate::ops::review::KeyInfo>;
            desktop review_export_summary: $crate::ops::review::SummaryRequest
                => ::std::option::Option<::std::string::String>;
            core generate_exercise: $crate::ops::GenerateRequest => $crate::ops::ExerciseDto;
            core check_answer: $crate::ops::CheckRequest => $crate::ops::Checked;
            core make_exercise: $crate::ops::MakeRequest => $crate::ops::ExerciseDto;
            page save_exercise: $crate::ops::SaveExerciseRequest
                => ::std::option::Option<::std::string::String>;
            page open_exercise: () => ::std::option::Option<$crate::ops::OpenedExercise>;
        }
    };
}

/// The samples of `sample_curve`: little-endian f64s, `[arc, t, x, y]` per sample, as bytes
/// from the shell and as a `Float64Array` from the browser's core; never JSON.
#[derive(Debug, Clone, Copy)]
pub struct Samples;

/// The bytes of a PNG file, never JSON.
#[derive(Debug, Clone, Copy)]
pub struct Png;

/// [`TS`] of a marker type: a TypeScript type written out.
macro_rules! ts_as {
    ($($ty:ty = $ts:literal;)*) => {$(
        impl TS for $ty {
            type WithoutGenerics = Self;
            type OptionInnerType = Self;
            fn name(_: &Config) -> String {
                $ts.to_owned()
            }
            fn inline(cfg: &Config) -> String {
                Self::name(cfg)
            }
        }
    )*};
}

ts_as! {
    Samples = "ArrayBuffer | number[] | Uint8Array | Float64Array";
    Png = "ArrayBuffer | number[] | Uint8Array";
}

/// Who serves a command; see the module docs.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Serves {
    /// Both front ends; the WebAssembly build exports a function of the command's name.
    Core,
    /// Both front ends; the browser's page answers with its pickers and downloads.
    Page,
    /// Only the desktop app.
    Desktop,
}

/// One command of the table, as values.
#[derive(Debug, Clone, Copy)]
pub struct Command {
    /// Its name, as the page invokes it.
    pub name: &'static str,
    /// Who serves it.
    pub serves: Serves,
}

macro_rules! serves {
    (core) => {
        Serves::Core
    };
    (page) => {
        Serves::Page
    };
    (desktop) => {
        Serves::Desktop
    };
}

macro_rules! list {
    ($($serves:ident $name:ident: $request:ty => $reply:ty;)*) => {
        /// Every command of the table, in its order.
        pub const ALL: &[Command] = &[$(Command { name: stringify!($name), serves: serves!($serves) },)*];

        /// The names of every command, in the table's order: what the desktop shell registers
        /// and grants.
        pub const NAMES: &[&str] = &[$(stringify!($name),)*];

        /// The TypeScript map of every command to its request and reply.
        pub(crate) fn typescript_map(cfg: &Config) -> String {
            let mut out = String::new();
            $(
                out += &format!(
                    "  {}: {{ request: {}; reply: {} }};\n",
                    stringify!($name),
                    <$request as TS>::name(cfg),
                    <$reply as TS>::name(cfg),
                );
            )*
            out
        }
    };
}

with_commands!(list);

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_command_is_named_once() {
        let mut names = NAMES.to_vec();
        names.sort_unstable();
        names.dedup();
        assert_eq!(
            names.len(),
            NAMES.len(),
            "a command appears twice: {NAMES:?}"
        );
        assert_eq!(ALL.len(), NAMES.len(), "{ALL:?}");
    }
}
