#!/bin/sh
# Fuzzes the CSV project-file reader for 60 seconds (FUZZ_SECONDS to change)
# when a nightly toolchain with cargo-fuzz is present; skips otherwise.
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
mkdir -p fuzz/corpus/read_csv
exec cargo +nightly fuzz run read_csv fuzz/corpus/read_csv fuzz/corpus/seeds -- \
    -max_total_time="${FUZZ_SECONDS:-60}" -max_len=65536
