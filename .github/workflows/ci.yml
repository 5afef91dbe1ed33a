name: CI

on:
  push:
    branches: [main]
  pull_request:
  workflow_dispatch:

permissions:
  contents: read

concurrency:
  group: ci-${{ github.ref }}
  cancel-in-progress: true

jobs:
  test:
    name: npm test (Ubuntu)
    runs-on: ubuntu-24.04
    timeout-minutes: 75
    steps:
      - uses: actions/checkout@v5
      - uses: actions/setup-node@v5
        with:
          node-version: 20
      - uses: dtolnay/rust-toolchain@stable
        with:
          components: rustfmt, clippy
          # Both UIs bundle the core compiled to WebAssembly (scripts/build-wasm.mjs).
          targets: wasm32-unknown-unknown
      - uses: Swatinem/rust-cache@v2
        with:
          # The Windows cross-compile check keeps its own target dir.
          workspaces: |
            . -> target
            . -> target/windows-check
      # Everything, exactly as on a developer's machine: setup, lints, unit, fuzz, Windows
      # cross-compile, workflow lint and end-to-end tests of the real app under Xvfb.
      - name: npm test
        run: npm test
      - name: Screenshots of failed end-to-end tests
        if: failure()
        uses: actions/upload-artifact@v6
        with:
          name: e2e-screenshots
          path: tests/e2e/screenshots/
          if-no-files-found: ignore

  build:
    name: build (${{ matrix.os }})
    strategy:
      fail-fast: false
      matrix:
        os: [windows-latest, macos-latest]
    runs-on: ${{ matrix.os }}
    timeout-minutes: 60
    steps:
      - uses: actions/checkout@v5
      - uses: actions/setup-node@v5
        with:
          node-version: 20
      - uses: dtolnay/rust-toolchain@stable
        with:
          targets: wasm32-unknown-unknown
      - uses: Swatinem/rust-cache@v2
      - run: npm ci
      # The app crate embeds the built UI, so it must exist before cargo compiles it.
      - run: npm run build:ui
      - name: Rust tests
        run: cargo test --workspace --locked
      - name: Release build (the bare program, no installer)
        run: npx tauri build --no-bundle
      - name: The Windows program runs without WebView2Loader.dll
        if: runner.os == 'Windows'
        shell: pwsh
        run: ./scripts/check-windows-imports.ps1 target/release/curvelab-app.exe
      - name: Program size
        shell: bash
        run: ls -l target/release/curvelab-app*
