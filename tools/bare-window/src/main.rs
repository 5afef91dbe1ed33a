//! A bare Tauri 2 window with a static page: the same Tauri, profile, window size and renderer
//! choice as CurveLab, and nothing of CurveLab. `npm run bench:app` starts it beside the app and
//! reports the app's start-up as a ratio to this one's, measured in the same run.
#![cfg_attr(not(debug_assertions), windows_subsystem = "windows")]

fn main() {
    // As the app does on a Linux machine without a GPU render node (src-tauri/src/lib.rs), so
    // that both draw with the same renderer.
    #[cfg(target_os = "linux")]
    if std::env::var_os("WEBKIT_DISABLE_DMABUF_RENDERER").is_none()
        && !std::fs::read_dir("/dev/dri").is_ok_and(|entries| {
            entries
                .filter_map(Result::ok)
                .any(|entry| entry.file_name().to_string_lossy().starts_with("renderD"))
        })
    {
        std::env::set_var("WEBKIT_DISABLE_DMABUF_RENDERER", "1");
    }
    tauri::Builder::default()
        .run(tauri::generate_context!())
        .expect("the bare window could not start");
}
