#!/usr/bin/env bash
# What the web build needs beside Rust and Node: the wasm32-unknown-unknown target and
# wasm-bindgen-cli of exactly the wasm-bindgen crate's version in Cargo.lock. Installs what is
# missing; quick when nothing is. Called by scripts/setup.sh --test and scripts/build-web.sh.
set -euo pipefail
cd "$(dirname "$0")/.."
export PATH="$HOME/.cargo/bin:$PATH"

say() { printf 'wasm-tools: %s\n' "$*"; }

version=$(awk '$0 == "name = \"wasm-bindgen\"" { getline; gsub(/version = |"/, ""); print; exit }' Cargo.lock)
[ -n "$version" ] || { say "wasm-bindgen is missing from Cargo.lock"; exit 1; }

if command -v rustup >/dev/null 2>&1; then
  if ! rustup target list --installed | grep -qx wasm32-unknown-unknown; then
    say "adding the Rust target wasm32-unknown-unknown (the web build)"
    rustup target add wasm32-unknown-unknown
  fi
elif ! rustc --print target-list 2>/dev/null | grep -qx wasm32-unknown-unknown; then
  say "this Rust cannot build for wasm32-unknown-unknown: install Rust with rustup (https://rustup.rs)"
  exit 1
fi

if [ "$(wasm-bindgen --version 2>/dev/null | awk '{ print $2 }')" != "$version" ]; then
  say "installing wasm-bindgen-cli $version (a few minutes, once)"
  cargo install wasm-bindgen-cli --version "$version" --quiet
fi
