#!/usr/bin/env bash
# `npm test`: set up what is missing, then run every check CurveLab has.
# Each step says when it starts, keeps its output in target/test-logs/, and the run ends with a
# table of the steps and how long each took. A failed step is named, with its log, and ends the
# run.
#   scripts/test.sh              every step (`npm test`)
#   scripts/test.sh GROUP...     the setup, then only the steps of these groups, as CI's jobs run
#                                them side by side: lint, rust, unit, web, windows, e2e
# Two steps that are all compiling and fuzzing (the Windows check, the fuzz pass) run beside the
# later ones, at the lowest CPU priority: those mostly wait on a browser or on the app, and leave
# a 2-core machine half idle (docs/performance.md, "`npm test`, step by step").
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
    printf '%-4s %-68s %8s  %s\n' "$((i + 1))." "${names[$i]}" "${times[$i]:--}" "${results[$i]}"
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

# log_of N NAME: the log file of step N.
log_of() {
  local slug
  slug=$(printf '%s' "$2" | tr -cs 'A-Za-z0-9' '-' | sed 's/^-*//; s/-*$//' | cut -c1-40)
  printf '%s/%02d-%s.log' "$logs" "$1" "$slug"
}

# failed N STATUS: ends the run for step N, which failed with STATUS: the table, what failed,
# and where its whole output is. What still runs beside is stopped.
failed() {
  local n=$1 status=$2
  results[n - 1]="FAILED (exit $status)"
  stop_beside
  table
  failure_lines "$(log_of "$n" "${names[n - 1]}")"
  printf '\nFAILED at step %d, "%s" (exit %d).\nIts output: %s\n' \
    "$n" "${names[n - 1]}" "$status" "$(log_of "$n" "${names[n - 1]}")" >&2
  exit "$status"
}

# step NAME COMMAND...: runs COMMAND with its output on the terminal and in a log of its own.
step() {
  local name=$1
  shift
  collect_beside
  local n=$((${#names[@]} + 1))
  local log
  log=$(log_of "$n" "$name")
  names+=("$name")
  times+=("")
  results+=("running")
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
  times[n - 1]=$(clock "$took")
  if [ "$status" -eq 0 ]; then
    results[n - 1]="ok"
    printf '==> [%d] %s: ok in %s\n' "$n" "$name" "$(clock "$took")"
  else
    failed "$n" "$status"
  fi
}

# beside NAME COMMAND...: starts COMMAND as step NAME beside the steps that follow, at the lowest
# CPU priority, with its output in its log only. Its result is taken at the start of each later
# step and at the end (collect_beside), so a failure ends the run at the next step.
beside_pids=()
beside_steps=()
beside() {
  local name=$1
  shift
  local n=$((${#names[@]} + 1))
  local log
  log=$(log_of "$n" "$name")
  names+=("$name")
  times+=("")
  results+=("running")
  printf '\n==> [%d] %s: runs beside the next steps; its output: %s\n' "$n" "$name" "$log"
  (
    renice -n 19 -p "$BASHPID" >/dev/null 2>&1 || true
    started=$(date +%s)
    set +e
    (
      set -e
      "$@"
    ) >"$log" 2>&1 </dev/null
    status=$?
    echo "$(($(date +%s) - started))" >"$log.took"
    exit "$status"
  ) &
  beside_pids+=($!)
  beside_steps+=("$n")
}

# collect_beside [wait]: takes the result of each step running beside that has ended (with
# `wait`, waits for all of them); ends the run when one failed.
collect_beside() {
  local i pid n status
  for i in "${!beside_pids[@]}"; do
    pid=${beside_pids[$i]}
    n=${beside_steps[$i]}
    if [ "${1:-}" != wait ] && kill -0 "$pid" 2>/dev/null; then continue; fi
    [ "${1:-}" = wait ] && printf '\n==> waiting for step %d, %s\n' "$n" "${names[n - 1]}"
    set +e
    wait "$pid"
    status=$?
    set -e
    unset 'beside_pids[i]' 'beside_steps[i]'
    local log took
    log=$(log_of "$n" "${names[n - 1]}")
    took=$(cat "$log.took" 2>/dev/null || echo 0)
    rm -f "$log.took"
    times[n - 1]=$(clock "$took")
    if [ "$status" -eq 0 ]; then
      results[n - 1]="ok"
      printf '==> [%d] %s: ok in %s (beside)\n' "$n" "${names[n - 1]}" "$(clock "$took")"
    else
      failed "$n" "$status"
    fi
  done
}

# kill_tree PID: stops PID and every process under it (cargo, its compilers, a fuzzer).
kill_tree() {
  local child
  for child in $(pgrep -P "$1" 2>/dev/null); do kill_tree "$child"; done
  kill "$1" 2>/dev/null || true
}

# stop_beside: stops what still runs beside (a step failed).
stop_beside() {
  local i
  for i in "${!beside_pids[@]}"; do
    kill_tree "${beside_pids[$i]}"
    results[${beside_steps[$i]} - 1]="stopped"
  done
  beside_pids=()
  beside_steps=()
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

# How clippy, cargo test and the end-to-end tests' app are built: one compile of the
# dependencies for all of them.
# shellcheck source=scripts/cargo-args.sh
source scripts/cargo-args.sh

# Clippy with -D warnings on every target (lib, programs, tests, benches), as
# `cargo clippy --all-targets -- -D warnings`, compiling them for the tests at the same time.
clippy() {
  msrv_matches
  # The app crate embeds the interface it serves.
  need_ui_dist
  "${debug_cargo[@]}" build "${debug_cargo_args[@]}" --all-targets
}

cargo_test() {
  need_ui_dist
  "${debug_cargo[@]}" test "${debug_cargo_args[@]}"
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
  step "cargo clippy (compiling every target for the tests too)" clippy
  step "TypeScript typecheck" npm run typecheck --silent
  step "Biome" npx biome ci ui tests scripts
  step "actionlint (.github/workflows)" bash scripts/actionlint.sh
  step "files and npm scripts named in comments and docs exist" refs
fi
want rust && step "cargo test" cargo_test
# Beside the rest: compiling for Windows and fuzzing, where the browser and app tests leave
# the CPU idle.
want windows && beside "Windows cross-compile check" bash scripts/check-windows.sh
want rust && beside "fuzz pass (when a nightly toolchain is present)" fuzz
want unit && step "Vitest (UI unit tests)" npm run test:unit --silent
want web && step "the web build in Chromium; the WebAssembly core against the native" bash scripts/test-web.sh
want e2e && step "end-to-end tests of the real app" bash scripts/e2e.sh
collect_beside wait

table
printf '\nAll passed. The output of each step: %s/\n' "$logs"
