#!/usr/bin/env bash
# `npm run build:web`: CurveLab as a static web site in dist-web/: the UI, the core compiled to
# WebAssembly, and a service worker that keeps it working offline. Serve the folder from any
# static file server (all paths are relative).
set -euo pipefail
cd "$(dirname "$0")/.."
export PATH="$HOME/.cargo/bin:$PATH"

say() { printf 'build:web: %s\n' "$*"; }

# wasm-bindgen-cli must be exactly the version of the wasm-bindgen crate in Cargo.lock.
version=$(awk '$0 == "name = \"wasm-bindgen\"" { getline; gsub(/version = |"/, ""); print; exit }' Cargo.lock)
[ -n "$version" ] || { say "wasm-bindgen is missing from Cargo.lock"; exit 1; }
if command -v rustup >/dev/null 2>&1 && ! rustup target list --installed | grep -qx wasm32-unknown-unknown; then
  say "adding the Rust target wasm32-unknown-unknown"
  rustup target add wasm32-unknown-unknown
fi
if [ "$(wasm-bindgen --version 2>/dev/null | awk '{ print $2 }')" != "$version" ]; then
  say "installing wasm-bindgen-cli $version (a few minutes, once)"
  cargo install wasm-bindgen-cli --version "$version" --quiet
fi

say "compiling the core to WebAssembly"
cargo build --locked --quiet -p curvelab-wasm --target wasm32-unknown-unknown --profile wasm
rm -rf wasm/pkg
wasm-bindgen --target web --no-typescript --out-dir wasm/pkg \
  target/wasm32-unknown-unknown/wasm/curvelab_wasm.wasm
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
