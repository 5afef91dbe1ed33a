//! The CurveLab desktop shell: thin Tauri commands over the operations of `curvelab-protocol`,
//! native dialogs, drag-and-drop of CSV files, the handles of chosen files, saving, and the window.

mod chosen;
mod commands;
mod save;
mod session;
mod window;
mod window_size;
mod work;

use std::path::{Path, PathBuf};

use curvelab_protocol::events::{self, Event, OpenFailed, ReviewDrop};
use serde::Serialize;
use tauri::{DragDropEvent, Emitter, Manager, Runtime, Window, WindowEvent};
use tauri_plugin_dialog::{DialogExt, MessageDialogButtons, MessageDialogKind};

use crate::chosen::{Access, Grants, Kind};
use crate::session::Session;

/// The handler of every command of the protocol's table (`curvelab_protocol::commands`), each by
/// the function of its name in `commands`: a command of the table without its function here fails
/// to compile, and a command function the table lacks is never registered (dead code, which the
/// lints refuse).
macro_rules! handler {
    ($($serves:ident $name:ident: $request:ty => $reply:ty;)*) => {
        tauri::generate_handler![$(commands::$name),*]
    };
}

/// Builds and runs the app; returns when the last window closes.
pub fn run() {
    #[cfg(target_os = "linux")]
    software_rendering_without_gpu();
    tauri::Builder::default()
        .plugin(tauri_plugin_dialog::init())
        .manage(Session::default())
        .manage(Grants::default())
        .manage(commands::ReviewKey::default())
        .manage(commands::Listings::default())
        .setup(|app| {
            window::build_main_window(app)?;
            window_size::setup(app)
        })
        .on_window_event(on_window_event)
        .invoke_handler(curvelab_protocol::with_commands!(handler))
        .run(tauri::generate_context!())
        .expect("CurveLab could not start its window");
}

/// On a Linux machine without a GPU render node (a virtual machine, a remote or headless
/// display), WebKitGTK's DMA-BUF renderer sets itself up for hardware it does not find before it
/// falls back to software, so the first frame comes later and every frame of the canvas takes
/// longer (measured under Xvfb, before and after: `docs/performance.md`). Such machines get
/// the plain software renderer instead. A machine with a GPU keeps the default, and a
/// `WEBKIT_DISABLE_DMABUF_RENDERER` set by the user is left as it is.
#[cfg(target_os = "linux")]
fn software_rendering_without_gpu() {
    const VARIABLE: &str = "WEBKIT_DISABLE_DMABUF_RENDERER";
    if std::env::var_os(VARIABLE).is_some() {
        return;
    }
    let has_render_node = std::fs::read_dir("/dev/dri").is_ok_and(|entries| {
        entries
            .filter_map(Result::ok)
            .any(|entry| entry.file_name().to_string_lossy().starts_with("renderD"))
    });
    if !has_render_node {
        // Called first thing in `run`, before any thread is started.
        std::env::set_var(VARIABLE, "1");
    }
}

fn on_window_event<R: Runtime>(window: &Window<R>, event: &WindowEvent) {
    match event {
        WindowEvent::DragDrop(DragDropEvent::Drop { paths, .. }) => on_drop(window, paths),
        WindowEvent::CloseRequested { api, .. } if commands::is_dirty(window.app_handle()) => {
            api.prevent_close();
            confirm_close(window);
        }
        _ => {}
    }
}

/// Sends the page `event` with its payload, whose type the protocol's event table gives.
fn emit<R: Runtime, T: Serialize + Clone>(window: &Window<R>, event: Event<T>, payload: T) {
    // A window that is gone hears nothing; there is no one to tell.
    let _ = window.emit(event.name, payload);
}

/// Opens one dropped CSV file; several files or a folder go to the review. The files are
/// looked at and read on a thread for blocking work, never on the window's.
fn on_drop<R: Runtime>(window: &Window<R>, paths: &[PathBuf]) {
    let window = window.clone();
    let paths = paths.to_vec();
    work::in_background(move || dropped(&window, &paths));
}

fn dropped<R: Runtime>(window: &Window<R>, paths: &[PathBuf]) {
    let app = window.app_handle();
    if let [path] = paths {
        if !is_folder(path) {
            match commands::open_as_project(app, path) {
                Ok(opened) => emit(window, events::OPENED, opened),
                Err(error) => {
                    let file = path.display().to_string();
                    emit(window, events::OPEN_FAILED, OpenFailed { file, error });
                }
            }
            return;
        }
    }
    let grants = app.state::<Grants>();
    let items = paths
        .iter()
        .map(|path| {
            let kind = if is_folder(path) {
                Kind::Folder
            } else {
                Kind::File
            };
            grants.grant(path, kind, Access::Read)
        })
        .collect();
    emit(window, events::REVIEW, ReviewDrop { items });
}

/// Whether `path` is a folder (or a link to one); reads only its metadata.
fn is_folder(path: &Path) -> bool {
    std::fs::metadata(path).is_ok_and(|m| m.is_dir())
}

/// Asks before a window with unsaved changes closes.
fn confirm_close<R: Runtime>(window: &Window<R>) {
    let window = window.clone();
    window
        .app_handle()
        .dialog()
        .message("Your curve has changes that are not exported yet. Close CurveLab anyway?")
        .title("Unsaved changes")
        .kind(MessageDialogKind::Warning)
        .buttons(MessageDialogButtons::OkCancelCustom(
            "Close without saving".into(),
            "Keep working".into(),
        ))
        .show(move |close| {
            if close {
                window.app_handle().state::<Session>().set_dirty(false);
                let _ = window.destroy();
            }
        });
}

#[cfg(test)]
mod command_table {
    use curvelab_protocol::commands::NAMES;

    /// The commands `build.rs` makes permissions for (its list, which a build script cannot take
    /// from the protocol crate without compiling it a second time for the build).
    fn permitted() -> Vec<&'static str> {
        let build = include_str!("../build.rs");
        let list = build
            .split_once("&[")
            .and_then(|(_, rest)| rest.split_once(']'))
            .map_or("", |(list, _)| list);
        list.split(',')
            .map(|s| s.trim().trim_matches('"'))
            .filter(|s| !s.is_empty())
            .collect()
    }

    #[test]
    fn build_rs_makes_a_permission_for_each_command_of_the_table() {
        assert_eq!(
            permitted(),
            NAMES,
            "build.rs's list is not the protocol's command table"
        );
    }

    #[test]
    fn the_main_window_is_granted_each_command_of_the_table_and_no_other() {
        let capability = include_str!("../capabilities/main.json");
        let granted: Vec<String> = capability
            .split('"')
            .filter(|s| s.starts_with("allow-"))
            .map(|s| s.trim_start_matches("allow-").replace('-', "_"))
            .collect();
        assert_eq!(
            granted, NAMES,
            "capabilities/main.json does not grant the command table"
        );
    }
}
