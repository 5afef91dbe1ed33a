//! The TypeScript side of the boundary, generated from the Rust types by `ts-rs`, which reads
//! their serde attributes (renames, tags, skipped fields), so the declarations say what the JSON
//! on the wire is. Written to the one checked-in file [`GENERATED`]; the test below compares it
//! with a fresh generation and, with `CURVELAB_WRITE_JSON=1`, rewrites it.

use curvelab_core::{
    ArcRule, ArcSampling, Arg, Axis, Comparison, Continuity, Conversion, CurveFamily, CurveKind,
    PartNames, Quoted, Setting, Step,
};
use ts_rs::{Config, TS};

use crate::dto::{
    Chosen, CurveDto, CurveSettings, DirtyRequest, ExportRequest, OpenFileRequest, OpenedProject,
};
use crate::error::{AppError, ErrorKind};
use crate::events::{OpenFailed, ReviewDrop};
use crate::ops::review::{
    InspectRequest, KeyInfo, ListProgress, ListRequest, SetKeyRequest, Submission, SummaryRequest,
    SummaryRow, ThumbnailRequest,
};
use crate::ops::{
    ArcProfile, BasisRequest, BasisTable, CheckRequest, Checked, ConstructionDto, ConvertRequest,
    Converted, CurveMarks, CurvePoint, ElevateRequest, Elevated, EvalRequest, Evaluation,
    ExerciseDto, ExerciseFile, ExtremeDto, FrameDto, GenerateRequest, ImageRequest, ImportText,
    JoinDto, KindInfo, MakeRequest, MarkDto, OpenedExercise, Piece, Preset, Profile,
    ProfileRequest, SaveExerciseRequest, SettingInfo, SplitRequest, StepFrom, ToothDto,
};

/// The checked-in file, from the repository root.
pub const GENERATED: &str = "ui/src/protocol.gen.ts";

/// The declaration of each type, in the order of the file.
macro_rules! declarations {
    ($cfg:expr; $($ty:ty),* $(,)?) => {
        vec![$(export::<$ty>($cfg)),*]
    };
}

/// `export type T = …;`, with the type's doc comment above it.
fn export<T: TS + 'static>(cfg: &Config) -> String {
    let docs = T::docs().unwrap_or_default();
    format!("{docs}export {}", T::decl(cfg))
}

/// The whole text of [`GENERATED`].
#[must_use]
pub fn typescript() -> String {
    // JSON has one kind of number: a u64 (an exercise's seed) crosses as a number too.
    let cfg = Config::new().with_large_int("number");
    let types: Vec<String> = declarations![&cfg;
        CurveKind, CurveFamily, ArcRule, PartNames, Conversion, Setting, Step, ArcSampling, Comparison, Quoted, Arg,
        ErrorKind, AppError,
        CurveSettings, CurveDto, Chosen, OpenedProject, OpenFileRequest, ExportRequest, DirtyRequest,
        SettingInfo, KindInfo, StepFrom, EvalRequest, Evaluation, FrameDto, ConstructionDto, BasisRequest, BasisTable,
        ProfileRequest, Profile, ArcProfile, JoinDto, Continuity, ElevateRequest, Elevated, ConvertRequest, Converted, SplitRequest, Piece,
        CurveMarks, MarkDto, ExtremeDto, Axis, ToothDto,
        ImportText, Preset, ImageRequest, CurvePoint,
        ExerciseDto, GenerateRequest, CheckRequest, Checked, MakeRequest, SaveExerciseRequest,
        ExerciseFile, OpenedExercise,
        ListRequest, ListProgress, InspectRequest, Submission, ThumbnailRequest, KeyInfo, SetKeyRequest,
        SummaryRow, SummaryRequest,
        OpenFailed, ReviewDrop,
    ];
    let mut out = String::from(
        "// Generated from the Rust types of curvelab-protocol and curvelab-core by ts-rs (see\n\
         // protocol/src/ts.rs): do not edit. After changing those types or the command table\n\
         // (protocol/src/commands.rs), regenerate: CURVELAB_WRITE_JSON=1 cargo test -p curvelab-protocol\n\n",
    );
    for t in types {
        out += &t;
        out += "\n\n";
    }
    out += "/** Every command the page invokes, with its request (sent as `request`) and its reply. */\n";
    out += "export type Commands = {\n";
    out += &crate::commands::typescript_map(&cfg);
    out += "};\n\n";
    out += "/** Every event the desktop shell sends the page, by its name, with its payload. */\n";
    out += "export type Events = {\n";
    out += &crate::events::typescript_map(&cfg);
    out += "};\n\n";
    out += &names(
        "The commands whose work both front ends share, the WebAssembly build exporting each by its name.",
        "CoreCommand",
        crate::commands::Serves::Core,
    );
    out += &names(
        "The commands the browser's page answers with its own pickers and downloads.",
        "PageCommand",
        crate::commands::Serves::Page,
    );
    out += &names(
        "The commands only the desktop app serves; the browser's backend refuses them.",
        "DesktopCommand",
        crate::commands::Serves::Desktop,
    );
    out
}

/// `export type Name = "a" | "b";` for the commands that `serves` serves.
fn names(doc: &str, name: &str, serves: crate::commands::Serves) -> String {
    let list: Vec<String> = crate::commands::ALL
        .iter()
        .filter(|c| c.serves == serves)
        .map(|c| format!("\"{}\"", c.name))
        .collect();
    format!("/** {doc} */\nexport type {name} = {};\n", list.join(" | "))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::checked_in::assert_text_checked_in;

    #[test]
    fn the_typescript_of_the_boundary_is_current() {
        assert_text_checked_in(GENERATED, &typescript());
    }
}
