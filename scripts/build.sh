#!/usr/bin/env bash
# `npm run build`: the release build of CurveLab for this machine.
#   target/release/curvelab-app                        the bare program (stripped; runs from anywhere)
#   target/release/bundle/deb/CurveLab_<version>_amd64.deb   the Debian/Ubuntu package
# The AppImage needs tools that `tauri build` downloads, so the release workflow builds it instead.
# Size settings live in the root Cargo.toml, [profile.release].
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
export PATH="$HOME/.cargo/bin:$PATH"

# One cargo build: `--bundles deb` builds the program first, then packages it.
npx tauri build --bundles deb "$@"

exe=target/release/curvelab-app
printf '\nbuild: %s (%s bytes)\n' "$exe" "$(stat -c %s "$exe")"
for deb in target/release/bundle/deb/*.deb; do
  [ -e "$deb" ] && printf 'build: %s (%s bytes)\n' "$deb" "$(stat -c %s "$deb")"
done
