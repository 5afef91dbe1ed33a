# shellcheck shell=bash
# Sourced by scripts/test.sh, scripts/build-app-debug.sh and scripts/test-web.sh: how every debug
# build `npm test` makes is run (clippy, cargo test, the app the end-to-end tests drive, the
# `curvelab` command the web tests compare with), so that cargo compiles the dependency tree once
# for all of them (docs/performance.md, "`npm test`, step by step").
#
# The packages and features: one package alone (`-p`, as `tauri build` builds), or the workspace
# without the dev-dependencies (no test targets), resolves other features (of syn, getrandom, the
# protocol's test support) and compiles most of the tree a second time: 4 min 35 s in a cold
# `npm test` before. `curvelab-app/custom-protocol` is the app with its interface embedded
# (ui/dist), what `tauri build` turns on; without it the program loads the dev server's page.
# shellcheck disable=SC2034 # used by the scripts that source this file
debug_cargo_args=(--workspace --locked --features curvelab-app/custom-protocol)
#
# The compiler: clippy lints the workspace's own crates while they are compiled (clippy-driver as
# cargo's RUSTC_WORKSPACE_WRAPPER, which is how `cargo clippy` runs it for its check build, with
# the lints of `cargo clippy -- -D warnings`), so the dependencies are compiled once for the tests
# and never checked a second time for clippy alone: 5 min 46 s of a cold `npm test` before. The
# same wrapper in every one of these builds keeps their fingerprints equal.
# shellcheck disable=SC2034 # used by the scripts that source this file
debug_cargo=(env "RUSTC_WORKSPACE_WRAPPER=$(rustc --print sysroot)/bin/clippy-driver"
  "CLIPPY_ARGS=-D__CLIPPY_HACKERY__warnings__CLIPPY_HACKERY__" cargo)

# need_ui_dist: builds the interface the app embeds, when it is not there.
need_ui_dist() {
  [ -f ui/dist/index.html ] || npm run build:ui --silent
}
