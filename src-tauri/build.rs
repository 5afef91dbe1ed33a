//! Generates the app's permissions: each command needs an explicit grant in a capability.

fn main() {
    tauri_build::try_build(
        tauri_build::Attributes::new()
            .app_manifest(tauri_build::AppManifest::new().commands(curvelab_commands())),
    )
    .expect("failed to run the Tauri build script");
}

/// Every command the shell registers: the protocol's command table (`generate_handler!` in
/// `lib.rs` is written from it), which a test of `lib.rs` compares this list with.
const fn curvelab_commands() -> &'static [&'static str] {
    &[
        "app_version",
        "curve_kinds",
        "sample_curve",
        "sample_lengths",
        "step_ts",
        "eval_curve",
        "basis_table",
        "profile_curve",
        "split_curve",
        "mark_curve",
        "elevate_curve",
        "convert_curve",
        "open_project",
        "open_file",
        "import_text",
        "export_project",
        "save_image",
        "set_dirty",
        "review_pick_files",
        "review_pick_folder",
        "review_list",
        "review_stop_listing",
        "review_inspect",
        "review_thumbnail",
        "review_pick_key",
        "review_set_key",
        "review_export_summary",
        "generate_exercise",
        "check_answer",
        "make_exercise",
        "save_exercise",
        "open_exercise",
    ]
}
