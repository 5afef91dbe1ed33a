//! The Tauri context of the bare window: its configuration and its page.

fn main() {
    tauri_build::build();
}
