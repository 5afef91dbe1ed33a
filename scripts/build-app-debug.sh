#!/usr/bin/env bash
# Builds the debug app with its interface embedded: the interface first (ui/dist), then the
# programs of the workspace with the packages and features of every debug build
# (scripts/cargo-args.sh).
#   scripts/build-app-debug.sh        as `npm test` builds it, for the end-to-end tests: clippy's
#                                     compiler and every test target too, so that after the
#                                     tests' build it only links the programs
#   scripts/build-app-debug.sh --app  for `npm run app`: the programs only, with the plain
#                                     compiler, so that a newer Rust's new lint cannot stop it
set -euo pipefail
cd "$(dirname "$0")/.."
export PATH="$HOME/.cargo/bin:$PATH"
# shellcheck source=scripts/cargo-args.sh
source scripts/cargo-args.sh
npm run build:ui --silent
if [ "${1:-}" = --app ]; then
  cargo build "${debug_cargo_args[@]}" --bins
else
  "${debug_cargo[@]}" build "${debug_cargo_args[@]}" --tests --bins
fi
