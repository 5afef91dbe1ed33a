//! The CurveLab desktop shell: thin Tauri commands over `curvelab-core`,
//! native dialogs, drag-and-drop of CSV files, and the window.

mod commands;
mod error;

/// Builds and runs the app; returns when the last window closes.
pub fn run() {
    tauri::Builder::default()
        .plugin(tauri_plugin_dialog::init())
        .invoke_handler(tauri::generate_handler![
            commands::app_version,
            commands::curve_kinds
        ])
        .run(tauri::generate_context!())
        .expect("CurveLab could not start its window");
}
