#!/usr/bin/env bash
# End-to-end tests of the real app: builds it, starts Xvfb when there is no display,
# and runs tests/e2e through tauri-driver and WebKitWebDriver.
set -euo pipefail
cd "$(dirname "$0")/.."
export PATH="$HOME/.cargo/bin:$PATH"

# The debug build, unless another program is under test (CURVELAB_APP, see tests/e2e/app.ts).
if [ -z "${CURVELAB_APP:-}" ]; then
  bash scripts/build-app-debug.sh
fi

xvfb_pid=""
# Each run is a first start by a new user: the app's storage (the tour, the language, the hints)
# and GTK's recent files live in a folder of this run, so that a run neither depends on what an
# earlier one left nor resets the storage of the CurveLab its developer uses.
user_dirs=$(mktemp -d "${TMPDIR:-/tmp}/curvelab-e2e.XXXXXX")
mkdir -p "$user_dirs/data" "$user_dirs/config" "$user_dirs/cache"
export XDG_DATA_HOME="$user_dirs/data" XDG_CONFIG_HOME="$user_dirs/config" XDG_CACHE_HOME="$user_dirs/cache"
cleanup() {
  [ -n "$xvfb_pid" ] && kill "$xvfb_pid" 2>/dev/null
  rm -rf "$user_dirs"
}
trap cleanup EXIT

if [ -z "${DISPLAY:-}" ]; then
  for n in $(seq 90 120); do
    if [ ! -e "/tmp/.X11-unix/X$n" ] && [ ! -e "/tmp/.X$n-lock" ]; then
      Xvfb ":$n" -screen 0 1280x800x24 -nolisten tcp >/dev/null 2>&1 &
      xvfb_pid=$!
      export DISPLAY=":$n"
      break
    fi
  done
  for _ in $(seq 50); do
    [ -e "/tmp/.X11-unix/X${DISPLAY#:}" ] && break
    sleep 0.1
  done
  echo "e2e: started Xvfb on $DISPLAY"
fi

# Two free TCP ports for tauri-driver and WebKitWebDriver, unless given.
if [ -z "${CURVELAB_E2E_PORT:-}" ]; then
  read -r CURVELAB_E2E_PORT CURVELAB_E2E_NATIVE_PORT < <(node -e '
    const net = require("node:net");
    const free = () => new Promise((res) => { const s = net.createServer(); s.listen(0, "127.0.0.1", () => { const p = s.address().port; s.close(() => res(p)); }); });
    Promise.all([free(), free()]).then((p) => console.log(p.join(" ")));')
  export CURVELAB_E2E_PORT CURVELAB_E2E_NATIVE_PORT
fi

npx vitest run --config "${E2E_CONFIG:-tests/e2e/vitest.config.ts}" "$@"
