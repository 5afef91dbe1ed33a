#!/usr/bin/env bash
# Installs whatever CurveLab needs that this machine lacks; quick when nothing is missing.
#   scripts/setup.sh          what the app needs (system libraries, npm packages)
#   scripts/setup.sh --test   the same, plus what the test suite needs (Xvfb, WebKitWebDriver,
#                             tauri-driver, Chromium; cargo-fuzz where a nightly toolchain is)
#   scripts/setup.sh --bench  the same as --test, plus PyGObject and WebKitGTK's introspection
#                             data, for the bare WebKitGTK page of `npm run bench:ui`
# Both add the wasm32 target and wasm-bindgen-cli, for the core compiled to WebAssembly.
set -euo pipefail
cd "$(dirname "$0")/.."

want_test=false
want_bench=false
case "${1:-}" in
  --test) want_test=true ;;
  --bench) want_test=true want_bench=true ;;
esac

say() { printf 'setup: %s\n' "$*"; }

app_packages=(libwebkit2gtk-4.1-dev build-essential curl wget file libxdo-dev libssl-dev
  libayatana-appindicator3-dev librsvg2-dev)
test_packages=(xvfb xauth webkit2gtk-driver xdotool imagemagick)
# The web build's tests (tests/web) drive a headless Chromium: one already installed
# (scripts/find-chromium.sh), else Debian's chromium package (Ubuntu's is chromium-browser).
if ! bash scripts/find-chromium.sh >/dev/null; then
  if grep -qsx 'ID=ubuntu' /etc/os-release; then test_packages+=(chromium-browser); else test_packages+=(chromium); fi
fi

packages=("${app_packages[@]}")
$want_test && packages+=("${test_packages[@]}")
$want_bench && packages+=(python3-gi gir1.2-webkit2-4.1)

if command -v dpkg-query >/dev/null 2>&1; then
  missing=()
  for p in "${packages[@]}"; do
    status=$(dpkg-query -W -f='${db:Status-Status}' "$p" 2>/dev/null || true)
    [ "$status" = "installed" ] || missing+=("$p")
  done
  if [ ${#missing[@]} -gt 0 ]; then
    cmd="apt-get update && apt-get install -y ${missing[*]}"
    if [ "$(id -u)" -eq 0 ]; then
      say "installing system packages: ${missing[*]}"
      apt-get update -qq
      DEBIAN_FRONTEND=noninteractive apt-get install -y -qq "${missing[@]}"
    elif command -v sudo >/dev/null 2>&1 && sudo -n true 2>/dev/null; then
      say "installing system packages with sudo: ${missing[*]}"
      sudo apt-get update -qq
      sudo DEBIAN_FRONTEND=noninteractive apt-get install -y -qq "${missing[@]}"
    else
      say "these system packages are missing: ${missing[*]}"
      say "install them, then run this again:"
      printf '\n    sudo sh -c "%s"\n\n' "$cmd"
      exit 1
    fi
  fi
else
  say "not a Debian/Ubuntu system: install the Tauri prerequisites for your OS (see README.md, 'Building on Windows and macOS')"
fi

if ! command -v cargo >/dev/null 2>&1; then
  [ -x "$HOME/.cargo/bin/cargo" ] && export PATH="$HOME/.cargo/bin:$PATH"
fi
if ! command -v cargo >/dev/null 2>&1; then
  say "Rust is missing: install it with rustup (https://rustup.rs), then run this again"
  exit 1
fi

if ! command -v node >/dev/null 2>&1 || ! command -v npm >/dev/null 2>&1; then
  say "Node.js 20 or newer (with npm) is missing: install it, then run this again"
  exit 1
fi

# npm packages: reinstall only when the lockfile changed since the last install.
if [ ! -f node_modules/.package-lock.json ] || [ package-lock.json -nt node_modules/.package-lock.json ]; then
  say "installing npm packages (npm ci)"
  npm ci --no-audit --no-fund --loglevel=error
fi

# The tools compiled from source install side by side: each is a small crate graph with a long
# one-core tail, so together they keep both cores of a lab machine busy (docs/performance.md,
# "`npm test`, step by step").
tool_pids=()
tool_names=()
# install NAME COMMAND...: starts installing NAME (saying so, unless the command says it itself:
# NAME in parentheses); wait_tools waits for all of them.
install() {
  local name=$1
  shift
  case $name in "("*) ;; *) say "installing $name ($*)" ;; esac
  "$@" &
  tool_pids+=($!)
  tool_names+=("$name")
}
wait_tools() {
  local i
  for i in "${!tool_pids[@]}"; do
    if ! wait "${tool_pids[$i]}"; then
      say "installing ${tool_names[$i]} failed (its output is above)"
      exit 1
    fi
  done
}

if $want_test; then
  if ! command -v tauri-driver >/dev/null 2>&1 && [ ! -x "$HOME/.cargo/bin/tauri-driver" ]; then
    install tauri-driver cargo install tauri-driver --locked --quiet
  fi
  # The fuzz pass of `npm test` (scripts/fuzz.sh) needs cargo-fuzz, and runs only where a nightly
  # toolchain is; the setup installs no nightly toolchain of its own.
  if command -v rustup >/dev/null 2>&1 && rustup run nightly cargo --version >/dev/null 2>&1 &&
    ! cargo +nightly fuzz --version >/dev/null 2>&1; then
    install "cargo-fuzz, for the fuzz pass," cargo install cargo-fuzz --locked --quiet
  fi
fi

# The core compiled to WebAssembly, which both UIs bundle: the wasm32 target and wasm-bindgen-cli
# (scripts/build-wasm.mjs).
install "(the WebAssembly tools)" node scripts/build-wasm.mjs --tools
wait_tools

# `npm test` builds about 5 GB into target/ from a fresh clone (the app and its tests in debug,
# the Windows check, the web build). Without the room it fails late, at a link, so say it first.
if $want_test && [ ! -d target/debug ]; then
  mkdir -p target
  free_kb=$(df -Pk target | awk 'NR == 2 { print $4 }')
  if [ -n "$free_kb" ] && [ "$free_kb" -lt $((6 * 1024 * 1024)) ]; then
    say "warning: only $((free_kb / 1024)) MB free for target/; a first 'npm test' needs about 5 GB."
    say "warning: free some space, or set CARGO_TARGET_DIR to a folder on a bigger disk."
  fi
fi
