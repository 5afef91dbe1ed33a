#!/usr/bin/env bash
# `npm run test:web`: the web build in headless Chromium (tests/web/page.test.ts) and its
# WebAssembly core against the native one (tests/web/wasm-core.test.ts). Builds dist-web first,
# and the native `curvelab` command the samples are compared with.
set -euo pipefail
cd "$(dirname "$0")/.."
export PATH="$HOME/.cargo/bin:$PATH"
CHROMIUM=$(bash scripts/find-chromium.sh) || {
  echo "test:web: Chromium is missing: run scripts/setup.sh --test" >&2
  exit 1
}
export CHROMIUM
bash scripts/build-web.sh
cargo build --locked --quiet -p curvelab-cli
npx vitest run --config tests/web/vitest.config.ts "$@"
