//! CurveLab's desktop entry point.
#![cfg_attr(not(debug_assertions), windows_subsystem = "windows")]

fn main() {
    curvelab_app::run();
}
