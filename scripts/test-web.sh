#!/usr/bin/env bash
# `npm run test:web`: the web build in headless Chromium (tests/web/page.test.ts), its
# WebAssembly core against the native one (tests/web/wasm-core.test.ts), and every screen at the
# lab machines' sizes in three languages (tests/web/layout.test.ts, screenshots in
# test-results/layout/). Builds dist-web first, the app's own interface (ui/dist, for the
# screens only the app has), and the native `curvelab` command the samples are compared with.
set -euo pipefail
cd "$(dirname "$0")/.."
export PATH="$HOME/.cargo/bin:$PATH"
CHROMIUM=$(bash scripts/find-chromium.sh) || {
  echo "test:web: Chromium is missing: run scripts/setup.sh --test" >&2
  exit 1
}
export CHROMIUM
bash scripts/build-web.sh
npx vite build --config ui/vite.config.ts --logLevel warn
# The `curvelab` command, built with the packages and features of npm test's other debug builds
# (scripts/cargo-args.sh), which then has it already.
# shellcheck source=scripts/cargo-args.sh
source scripts/cargo-args.sh
"${debug_cargo[@]}" build "${debug_cargo_args[@]}" --tests --bins --quiet
npx vitest run --config tests/web/vitest.config.ts "$@"
