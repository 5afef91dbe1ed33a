#!/usr/bin/env bash
# `npm run check:windows`: proves the app, the command line and their tests still compile for
# Windows, without a Windows machine: clippy (with -D warnings, as on the host) for
# x86_64-pc-windows-gnu with mingw-w64, so the Windows-only code (`#[cfg(windows)]` in files/ and
# wherever else) is type-checked and linted, and build scripts (the app's resources) run.
# It does not link an .exe: what only linking catches (the WebView2 loader, the import table) is
# checked where the program is really built and run, by the Windows job of .github/workflows/ci.yml
# and by .github/workflows/release.yml (scripts/check-windows-imports.ps1). Linking a release .exe
# here took minutes of codegen for no check that the Windows job does not make.
# It builds into target/windows-check/ so it never invalidates the host build.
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

cargo clippy --locked --target "$target" --target-dir target/windows-check \
  -p curvelab-app -p curvelab-cli -p curvelab-files --all-targets -- -D warnings
say "the app, the command line and their tests compile for Windows, with no clippy warning"
