#!/usr/bin/env bash
# `npm run bench:ui`: benchmarks of the real app (tests/bench), run against the release program,
# the one students run (WebDriver can drive it: tauri-driver enables the webview's automation).
# Writes the "Dragging a point" section of docs/performance.md, and after a full run the rows of
# a bare WebKitGTK page under the same moves (scripts/bench-webkit.py). Not part of `npm test`.
#   BENCH_SKIP_BUILD=1 npm run bench:ui    use the release program that is already built
#   npm run bench:ui -- drag               only the benchmarks whose file name matches
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh --bench
if [ "${BENCH_SKIP_BUILD:-}" != "1" ]; then
  bash scripts/build.sh
fi
export CURVELAB_APP="${CURVELAB_APP:-target/release/curvelab-app}"
E2E_CONFIG=tests/bench/vitest.config.ts bash scripts/e2e.sh "$@"
# The floor under the drag's numbers, without CurveLab: only with the whole benchmark.
if [ $# -eq 0 ]; then
  /usr/bin/python3 scripts/bench-webkit.py
fi
