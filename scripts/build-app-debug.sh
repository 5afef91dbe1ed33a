#!/usr/bin/env bash
# Builds the debug app with the UI embedded (what the end-to-end tests drive).
# `tauri build --debug --no-bundle`, not `cargo build`: a plain cargo build points at the dev server.
set -euo pipefail
cd "$(dirname "$0")/.."
export PATH="$HOME/.cargo/bin:$PATH"
npx tauri build --debug --no-bundle
