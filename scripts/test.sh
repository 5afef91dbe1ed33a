#!/usr/bin/env bash
# `npm test`: set up what is missing, then run every check CurveLab has.
# Each step says when it starts, keeps its output in target/test-logs/, and the run ends with a
# table of the steps and how long each took. A failed step is named, with its log, and ends the
# run.
#   scripts/test.sh              every step (`npm test`)
#   scripts/test.sh GROUP...     the setup, then only the steps of these groups, as CI's jobs run
#                                them side by side: lint, rust, unit, web, windows, e2e
set -euo pipefail
cd "$(dirname "$0")/.."
export PATH="$HOME/.cargo/bin:$PATH"

known_groups=(lint rust unit web windows e2e)
groups=("$@")
for g in "${groups[@]}"; do
  case " ${known_groups[*]} " in
    *" $g "*) ;;
    *)
      echo "scripts/test.sh: there is no group \"$g\"; the groups are: ${known_groups[*]}" >&2
      exit 2
      ;;
  esac
done

# want GROUP: whether this run includes the steps of GROUP.
want() {
  [ ${#groups[@]} -eq 0 ] && return 0
  local g
  for g in "${groups[@]}"; do [ "$g" = "$1" ] && return 0; done
  return 1
}

logs=target/test-logs
mkdir -p "$logs"
rm -f "$logs"/*.log

names=()
times=()
results=()
run_started=$SECONDS

# `mm:ss` of a number of seconds.
clock() { printf '%d:%02d' $(($1 / 60)) $(($1 % 60)); }

table() {
  printf '\n%-4s %-68s %8s  %s\n' "" "step" "time" "result"
  local i
  for i in "${!names[@]}"; do
    printf '%-4s %-68s %8s  %s\n' "$((i + 1))." "${names[$i]}" "${times[$i]}" "${results[$i]}"
  done
  printf '%-4s %-68s %8s\n' "" "in all" "$(clock $((SECONDS - run_started)))"
}

# failure_lines LOG: the lines of a failed step's log that say what failed (a failed test and its
# assertion, a compiler error, a panic), so that the end of the run, which is all a CI page may
# show, names the cause and not only the step.
failure_lines() {
  local found
  found=$(sed 's/\x1b\[[0-9;]*[A-Za-z]//g' "$1" |
    grep -E -A3 '(^| )(FAIL|FAILED|Error|error(\[E[0-9]+\])?:|AssertionError|TypeError|panicked at|Timed out|timed out|test result: FAILED)' |
    grep -v -E '^--$' | tail -n 40 || true)
  if [ -n "$found" ]; then
    printf '\nWhat failed (from the log):\n%s\n' "$found"
  else
    printf '\nThe end of its log:\n'
    tail -n 25 "$1"
  fi
}

# step NAME COMMAND...: runs COMMAND with its output on the terminal and in a log of its own.
step() {
  local name=$1
  shift
  local n=$((${#names[@]} + 1))
  local slug
  slug=$(printf '%s' "$name" | tr -cs 'A-Za-z0-9' '-' | sed 's/^-*//; s/-*$//' | cut -c1-40)
  local log
  log=$(printf '%s/%02d-%s.log' "$logs" "$n" "$slug")
  printf '\n==> [%d] %s\n' "$n" "$name"
  local started=$SECONDS status
  # Not `cmd | tee || …`: in that position bash ignores `set -e` inside the steps' functions.
  set +e
  (
    set -e
    "$@"
  ) 2>&1 | tee "$log"
  status=${PIPESTATUS[0]}
  set -e
  local took=$((SECONDS - started))
  names+=("$name")
  times+=("$(clock "$took")")
  if [ "$status" -eq 0 ]; then
    results+=("ok")
    printf '==> [%d] %s: ok in %s\n' "$n" "$name" "$(clock "$took")"
  else
    results+=("FAILED (exit $status)")
    table
    failure_lines "$log"
    printf '\nFAILED at step %d, "%s" (exit %d).\nIts output: %s\n' \
      "$n" "$name" "$status" "$log" >&2
    exit "$status"
  fi
}

msrv_matches() {
  # clippy.toml's msrv (for the MSRV-aware lints) must be Cargo.toml's rust-version: when they
  # differ clippy only warns, and uses clippy.toml's.
  local msrv clippy_msrv
  msrv=$(sed -n 's/^rust-version = "\(.*\)"$/\1/p' Cargo.toml)
  clippy_msrv=$(sed -n 's/^msrv = "\(.*\)"$/\1/p' clippy.toml)
  if [ "$msrv" != "$clippy_msrv" ]; then
    echo "clippy.toml says msrv = \"$clippy_msrv\" but Cargo.toml says rust-version = \"$msrv\""
    return 1
  fi
}

clippy() {
  msrv_matches
  # clippy of the app crate needs the UI bundle that tauri embeds.
  [ -f ui/dist/index.html ] || npm run build:ui --silent
  cargo clippy --workspace --all-targets --locked -- -D warnings
}

refs() {
  node --test --test-reporter=dot scripts/check-refs.test.mjs
  node scripts/check-refs.mjs
}

fuzz() {
  if [ -f scripts/fuzz.sh ]; then bash scripts/fuzz.sh; fi
}

step "set up what is missing (scripts/setup.sh --test)" bash scripts/setup.sh --test
if want lint; then
  step "cargo fmt --check" cargo fmt --all -- --check
  step "cargo clippy" clippy
  step "TypeScript typecheck" npm run typecheck --silent
  step "Biome" npx biome ci ui tests scripts
  step "actionlint (.github/workflows)" bash scripts/actionlint.sh
  step "files and npm scripts named in comments and docs exist" refs
fi
if want rust; then
  step "cargo test" cargo test --workspace --locked
  step "fuzz pass (when a nightly toolchain is present)" fuzz
fi
want unit && step "Vitest (UI unit tests)" npm run test:unit --silent
want web && step "the web build in Chromium; the WebAssembly core against the native" bash scripts/test-web.sh
want windows && step "Windows cross-compile check" bash scripts/check-windows.sh
want e2e && step "end-to-end tests of the real app" bash scripts/e2e.sh

table
printf '\nAll passed. The output of each step: %s/\n' "$logs"
