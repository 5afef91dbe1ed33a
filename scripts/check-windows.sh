#!/usr/bin/env bash
# `npm run check:windows`: proves the app still compiles for Windows, without a Windows machine,
# by cross-compiling it for x86_64-pc-windows-gnu with mingw-w64.
# This .exe is a check only, not what we ship: the MinGW build loads WebView2Loader.dll at run time,
# while the MSVC build made by the release workflow links the loader in (see .github/workflows/release.yml).
# It builds into target/windows-check/ so it never invalidates the host build, and with a lighter
# release profile (no LTO, parallel codegen) so a warm check takes seconds.
set -euo pipefail
cd "$(dirname "$0")/.."
export PATH="$HOME/.cargo/bin:$PATH"

say() { printf 'check:windows: %s\n' "$*"; }
target=x86_64-pc-windows-gnu

if ! command -v x86_64-w64-mingw32-gcc >/dev/null 2>&1; then
  if [ "$(id -u)" -eq 0 ]; then
    say "installing mingw-w64"
    apt-get update -qq
    DEBIAN_FRONTEND=noninteractive apt-get install -y -qq mingw-w64
  elif command -v sudo >/dev/null 2>&1 && sudo -n true 2>/dev/null; then
    say "installing mingw-w64 with sudo"
    sudo apt-get update -qq
    sudo DEBIAN_FRONTEND=noninteractive apt-get install -y -qq mingw-w64
  else
    say "the MinGW-w64 cross compiler is missing: install it, then run this again:"
    printf '\n    sudo sh -c "apt-get update && apt-get install -y mingw-w64"\n\n'
    exit 1
  fi
fi

if ! rustup target list --installed | grep -qx "$target"; then
  say "adding the Rust target $target"
  rustup target add "$target"
fi

# The app embeds the built UI.
[ -f ui/dist/index.html ] || npm run build:ui --silent

CARGO_PROFILE_RELEASE_LTO=false \
  CARGO_PROFILE_RELEASE_CODEGEN_UNITS=16 \
  CARGO_PROFILE_RELEASE_INCREMENTAL=true \
  cargo build --release --locked --target "$target" --target-dir target/windows-check \
  --features tauri/custom-protocol -p curvelab-app

exe="target/windows-check/$target/release/curvelab-app.exe"
[ -f "$exe" ] || { say "cargo finished but $exe is missing"; exit 1; }
say "built $exe ($(stat -c %s "$exe") bytes)"
# For the record: the MinGW build lists WebView2Loader.dll here; the MSVC release build must not.
x86_64-w64-mingw32-objdump -p "$exe" | sed -n 's/^\s*DLL Name: /  imports /p' | sort -uf
