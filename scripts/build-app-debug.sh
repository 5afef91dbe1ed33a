#!/usr/bin/env bash
# Builds the debug app with its interface embedded (what the end-to-end tests drive, and what
# `npm run app` opens): the interface first, then every program and test of the workspace with
# the packages and features `npm test`'s clippy and cargo test use (scripts/cargo-args.sh), so
# that after them it only links the programs.
set -euo pipefail
cd "$(dirname "$0")/.."
export PATH="$HOME/.cargo/bin:$PATH"
# shellcheck source=scripts/cargo-args.sh
source scripts/cargo-args.sh
npm run build:ui --silent
cargo build "${debug_cargo_args[@]}" --tests --bins
