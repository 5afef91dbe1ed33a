# shellcheck shell=bash
# Sourced by scripts/test.sh, scripts/build-app-debug.sh and scripts/test-web.sh: the packages and
# features of every debug build `npm test` makes (clippy, cargo test, the app the end-to-end tests
# drive, the `curvelab` command the web tests compare with), so that cargo compiles the
# dependency tree once for all of them. One package alone (`-p`, as `tauri build` builds), or the
# workspace without the dev-dependencies (`--tests`), resolves other features (of syn, getrandom,
# the protocol's test support) and compiles most of the tree a second time: 4 min 35 s in a cold
# `npm test` before (docs/performance.md, "`npm test`, step by step").
# `curvelab-app/custom-protocol` is the app with its interface embedded (ui/dist), which is what
# `tauri build` turns on; without it the program would load the dev server's page.
# shellcheck disable=SC2034 # used by the scripts that source this file
debug_cargo_args=(--workspace --locked --features curvelab-app/custom-protocol)

# need_ui_dist: builds the interface the app embeds, when it is not there.
need_ui_dist() {
  [ -f ui/dist/index.html ] || npm run build:ui --silent
}
