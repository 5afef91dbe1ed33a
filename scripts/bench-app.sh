#!/usr/bin/env bash
# `npm run bench:app`: builds the release program and .deb (scripts/build.sh) and the bare Tauri
# window it is timed against (tools/bare-window), starts Xvfb on a free display, and runs
# scripts/bench-app.mjs, which measures size, start-up (and its ratio to the bare window's), memory and a soak
# and writes the numbers into docs/performance.md ("App"). Takes minutes even when the builds are
# warm: eight start-ups, then a soak of up to 5 minutes (BENCH_SOAK_SECONDS).
#   BENCH_SKIP_BUILD=1 npm run bench:app    measure the binaries that are already built
# See scripts/bench-app.mjs for the other settings. Not part of `npm test`.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh --test
export PATH="$HOME/.cargo/bin:$PATH"
# Screenshots: xwd (x11-apps) is quick; ImageMagick's import is the fallback.
if ! command -v xwd >/dev/null 2>&1; then
  if [ "$(id -u)" -eq 0 ]; then
    echo "bench: installing x11-apps (xwd, for screenshots)"
    DEBIAN_FRONTEND=noninteractive apt-get install -y -qq x11-apps >/dev/null
  elif ! command -v import >/dev/null 2>&1; then
    echo "bench: xwd (for screenshots) is missing: sudo apt-get install -y x11-apps"
    exit 1
  fi
fi

if [ "${BENCH_SKIP_BUILD:-}" != "1" ]; then
  bash scripts/build.sh
  # The bare window the start-up is compared with (tools/bare-window): in one build with the app,
  # whose dependencies and features it shares, so that only it is compiled and linked.
  cargo build --release --locked -p curvelab-app -p curvelab-bare-window \
    --features curvelab-app/custom-protocol
fi

# Always a display of our own: screenshots must show nothing but the app. On a machine shared
# with other test runs an X server can be stopped under us, so a small loop restarts it.
xvfb_loop=""
cleanup() {
  [ -n "$xvfb_loop" ] && kill "$xvfb_loop" 2>/dev/null
  [ -n "${DISPLAY:-}" ] && [ -f "/tmp/.X${DISPLAY#:}-lock" ] && kill "$(tr -d ' ' <"/tmp/.X${DISPLAY#:}-lock")" 2>/dev/null
  true
}
trap cleanup EXIT
for n in $(seq 130 170); do
  if [ ! -e "/tmp/.X11-unix/X$n" ] && [ ! -e "/tmp/.X$n-lock" ]; then
    export DISPLAY=":$n"
    (while true; do
      Xvfb "$DISPLAY" -screen 0 1280x800x24 -nolisten tcp >>"${TMPDIR:-/tmp}/curvelab-bench-xvfb.log" 2>&1
      sleep 0.2
    done) &
    xvfb_loop=$!
    break
  fi
done
[ -n "$xvfb_loop" ] || { echo "bench: no free X display number"; exit 1; }
for _ in $(seq 50); do
  [ -e "/tmp/.X11-unix/X${DISPLAY#:}" ] && break
  sleep 0.1
done
[ -e "/tmp/.X11-unix/X${DISPLAY#:}" ] || { echo "bench: Xvfb did not start on $DISPLAY"; exit 1; }
export BENCH_SCREEN=1280x800

node scripts/bench-app.mjs
