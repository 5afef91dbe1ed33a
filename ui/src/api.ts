// The only module that talks to Rust.
import { invoke } from "@tauri-apps/api/core";

/** The app's version, as the Rust shell reports it. */
export function appVersion(): Promise<string> {
  return invoke<string>("app_version");
}
