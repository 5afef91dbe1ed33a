#!/usr/bin/env bash
# `npm run build:web`: CurveLab as a static web site in dist-web/: the UI, the core compiled to
# WebAssembly, and a service worker that keeps it working offline. Serve the folder from any
# static file server (all paths are relative).
set -euo pipefail
cd "$(dirname "$0")/.."
export PATH="$HOME/.cargo/bin:$PATH"

say() { printf 'build:web: %s\n' "$*"; }

node scripts/build-wasm.mjs

say "bundling the page"
npx vite build --config ui/vite.config.ts --mode web --logLevel warn
node scripts/web-sw.mjs dist-web
say "done: dist-web/ ($(du -sh dist-web | cut -f1))"
