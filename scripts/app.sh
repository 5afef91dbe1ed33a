#!/usr/bin/env bash
# `npm run app`: set up what is missing, build CurveLab, and open it.
# It opens a debug build, as the end-to-end tests do (scripts/build-app-debug.sh): the core is
# optimised there too (opt-level 2, Cargo.toml), the rest lightly and without the release's
# whole-program LTO, so a first build takes minutes less, and after `npm test` it compiles only
# CurveLab's own crates again. The downloads are release builds (`npm run build`,
# .github/workflows/release.yml).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
bash scripts/build-app-debug.sh --app
exec ./target/debug/curvelab-app "$@"
