#!/usr/bin/env bash
# `npm run build:web`: CurveLab as a static web site in dist-web/: the UI, the core compiled to
# WebAssembly, and a service worker that keeps it working offline. Serve the folder from any
# static file server (all paths are relative).
set -euo pipefail
cd "$(dirname "$0")/.."
export PATH="$HOME/.cargo/bin:$PATH"

say() { printf 'build:web: %s\n' "$*"; }

# The wasm32 target and wasm-bindgen-cli of the wasm-bindgen crate's version, when missing.
bash scripts/wasm-tools.sh

say "compiling the core to WebAssembly"
cargo build --locked --quiet -p curvelab-wasm --target wasm32-unknown-unknown --profile wasm
rm -rf wasm/pkg
wasm-bindgen --target web --no-typescript --out-dir wasm/pkg \
  "${CARGO_TARGET_DIR:-target}/wasm32-unknown-unknown/wasm/curvelab_wasm.wasm"
if [ -x node_modules/.bin/wasm-opt ]; then
  say "optimizing the WebAssembly for size (wasm-opt -Oz)"
  node_modules/.bin/wasm-opt -Oz --enable-bulk-memory --enable-nontrapping-float-to-int \
    --enable-sign-ext --enable-mutable-globals --enable-reference-types --enable-multivalue \
    wasm/pkg/curvelab_wasm_bg.wasm -o wasm/pkg/curvelab_wasm_bg.wasm
fi

say "bundling the page"
npx vite build --config ui/vite.config.ts --mode web --logLevel warn
node scripts/web-sw.mjs dist-web
say "done: dist-web/ ($(du -sh dist-web | cut -f1))"
