#!/bin/sh
# Fuzzes each reader a user's file reaches (fuzz/fuzz_targets/: the project file, the exercise
# file) for FUZZ_SECONDS each (30 unless told), when a nightly toolchain with cargo-fuzz is
# present (scripts/setup.sh --test installs cargo-fuzz where a nightly toolchain is); skips
# otherwise. The seeds are the test fixtures; what a run finds is kept in fuzz/corpus/<target>/.
set -eu
cd "$(dirname "$0")/.."
if ! command -v rustup >/dev/null 2>&1 || ! rustup run nightly cargo --version >/dev/null 2>&1; then
    echo "skipped: no nightly toolchain"
    exit 0
fi
if ! cargo +nightly fuzz --version >/dev/null 2>&1; then
    echo "skipped: no nightly toolchain with cargo-fuzz (install it with: cargo install cargo-fuzz)"
    exit 0
fi
seconds="${FUZZ_SECONDS:-30}"
# One build of every target, then a run of each; a crash stops here and names its input
# (fuzz/artifacts/<target>/).
cargo +nightly fuzz build
run() {
    target=$1
    shift
    mkdir -p "fuzz/corpus/$target"
    log="fuzz/target/$target.log"
    echo "fuzz: $target for ${seconds} s (its output: $log)"
    if cargo +nightly fuzz run "$target" "fuzz/corpus/$target" "$@" -- \
        -max_total_time="$seconds" -max_len=65536 >"$log" 2>&1; then
        tail -n 1 "$log"
    else
        tail -n 60 "$log"
        echo "fuzz: $target failed; the input that did it is in fuzz/artifacts/$target/" >&2
        exit 1
    fi
}
run read_csv fuzz/corpus/seeds tests/fixtures
run read_exercise tests/fixtures/exercise
