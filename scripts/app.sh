#!/usr/bin/env bash
# `npm run app`: set up what is missing, build CurveLab, and open it.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
export PATH="$HOME/.cargo/bin:$PATH"
npx tauri build --no-bundle
exec ./target/release/curvelab-app "$@"
