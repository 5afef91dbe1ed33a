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
    # The steps of `npm test` in groups that run side by side and fail separately; `npm test`
    # runs them all, in this order, on a developer's machine.
    name: npm test — ${{ matrix.group }} (Ubuntu)
    strategy:
      fail-fast: false
      matrix:
        group: [lint, rust, unit, web, windows, e2e]
    runs-on: ubuntu-24.04
    timeout-minutes: 60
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
          key: ${{ matrix.group }}
          # The Windows cross-compile check keeps its own target dir.
          workspaces: |
            . -> target
            . -> target/windows-check
      # The setup, then this group's steps, exactly as on a developer's machine.
      - name: scripts/test.sh ${{ matrix.group }}
        run: bash scripts/test.sh ${{ matrix.group }}
      - name: Screenshots of failed end-to-end tests
        if: failure() && matrix.group == 'e2e'
        uses: actions/upload-artifact@v6
        with:
          name: e2e-screenshots
          path: tests/e2e/screenshots/
          if-no-files-found: ignore
      - name: The output of each step
        if: failure()
        uses: actions/upload-artifact@v6
        with:
          name: test-logs-${{ matrix.group }}
          path: target/test-logs/
          if-no-files-found: ignore

  msrv:
    # The oldest Rust the workspace says it builds with (`rust-version` in Cargo.toml, which
    # clippy.toml's msrv repeats for the MSRV-aware lints): installed and used for a check.
    name: cargo check on the declared rust-version
    runs-on: ubuntu-24.04
    timeout-minutes: 45
    steps:
      - uses: actions/checkout@v5
      - uses: actions/setup-node@v5
        with:
          node-version: 20
      # Stable builds the UI (and the core compiled to WebAssembly in it), which the shell embeds.
      - uses: dtolnay/rust-toolchain@stable
        with:
          targets: wasm32-unknown-unknown
      - name: Install the declared toolchain
        id: msrv
        run: |
          msrv=$(sed -n 's/^rust-version = "\(.*\)"$/\1/p' Cargo.toml)
          if [ -z "$msrv" ]; then
            echo "Cargo.toml declares no rust-version"
            exit 1
          fi
          rustup toolchain install "$msrv" --profile minimal
          echo "version=$msrv" >>"$GITHUB_OUTPUT"
      - uses: Swatinem/rust-cache@v2
        with:
          key: msrv-${{ steps.msrv.outputs.version }}
      # System libraries, npm packages and the WebAssembly tools, as on a developer's machine.
      - run: bash scripts/setup.sh
      - run: npm run build:ui
      - name: cargo check with Rust ${{ steps.msrv.outputs.version }}
        env:
          MSRV: ${{ steps.msrv.outputs.version }}
        run: cargo +"$MSRV" check --workspace --locked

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
