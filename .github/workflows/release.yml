name: Release

# A pushed tag v* builds CurveLab on Windows, macOS and Linux and uploads everything to a draft
# release named after the tag. Started by hand (workflow_dispatch) it builds the same files and
# keeps them as workflow artifacts instead, without touching any release.
on:
  push:
    tags: ["v*"]
  workflow_dispatch:

permissions:
  contents: write

concurrency:
  group: release-${{ github.ref }}
  cancel-in-progress: false

env:
  # Release name and file names: the tag, or "dev-<commit>" for a run by hand.
  VERSION_LABEL: ${{ github.ref_type == 'tag' && github.ref_name || format('dev-{0}', github.sha) }}

jobs:
  release:
    name: release (${{ matrix.name }})
    strategy:
      fail-fast: false
      matrix:
        include:
          - name: windows
            os: windows-latest
            # The .msi; the bare .exe it is made from is uploaded as the portable program below.
            args: "--bundles msi"
          - name: macos
            os: macos-latest
            # One .app for Apple silicon and Intel; ad-hoc signed (bundle.macOS.signingIdentity "-").
            args: "--target universal-apple-darwin --bundles app"
          - name: linux
            # The oldest supported Ubuntu: the AppImage and .deb then run on newer systems too.
            os: ubuntu-22.04
            args: "--bundles appimage,deb"
    runs-on: ${{ matrix.os }}
    timeout-minutes: 90
    steps:
      - uses: actions/checkout@v5
      - uses: actions/setup-node@v5
        with:
          node-version: 20
      - uses: dtolnay/rust-toolchain@stable
        with:
          # The UI bundles the core compiled to WebAssembly (scripts/build-wasm.mjs).
          targets: ${{ matrix.name == 'macos' && 'wasm32-unknown-unknown,aarch64-apple-darwin,x86_64-apple-darwin' || 'wasm32-unknown-unknown' }}
      - uses: Swatinem/rust-cache@v2
        with:
          key: release-${{ matrix.name }}
      - name: System packages (Linux)
        if: matrix.name == 'linux'
        run: |
          sudo apt-get update
          sudo apt-get install -y libwebkit2gtk-4.1-dev build-essential curl wget file libxdo-dev libssl-dev libayatana-appindicator3-dev librsvg2-dev
      - run: npm ci

      - name: Build (and upload to the draft release on a tag)
        uses: tauri-apps/tauri-action@v0
        env:
          GITHUB_TOKEN: ${{ secrets.GITHUB_TOKEN }}
        with:
          tagName: ${{ github.ref_type == 'tag' && github.ref_name || '' }}
          releaseName: CurveLab ${{ env.VERSION_LABEL }}
          releaseBody: "Downloads for Windows, macOS and Linux. See README.md, \"Download and run\", for what to do the first time you open an unsigned program."
          releaseDraft: true
          prerelease: false
          args: ${{ matrix.args }}

      - name: Portable Windows program (must not need WebView2Loader.dll)
        if: matrix.name == 'windows'
        shell: pwsh
        run: |
          ./scripts/check-windows-imports.ps1 target/release/curvelab-app.exe
          New-Item -ItemType Directory -Force dist | Out-Null
          Copy-Item target/release/curvelab-app.exe "dist/CurveLab-${env:VERSION_LABEL}-windows-x64-portable.exe"

      - name: Zip the macOS app
        if: matrix.name == 'macos'
        run: |
          app="target/universal-apple-darwin/release/bundle/macos/CurveLab.app"
          codesign --verify --verbose=2 "$app"
          lipo -archs "$app/Contents/MacOS/curvelab-app"
          mkdir -p dist
          # ditto keeps the signature and extended attributes that a plain zip would lose.
          ditto -c -k --keepParent "$app" "dist/CurveLab-${VERSION_LABEL}-macos-universal.zip"

      - name: Upload the extra files to the draft release
        if: github.ref_type == 'tag' && matrix.name != 'linux'
        shell: bash
        env:
          GH_TOKEN: ${{ secrets.GITHUB_TOKEN }}
        run: gh release upload "$GITHUB_REF_NAME" dist/* --clobber

      - name: Keep the files of a run by hand
        if: github.ref_type != 'tag'
        uses: actions/upload-artifact@v6
        with:
          name: curvelab-${{ matrix.name }}
          path: |
            dist/*
            target/release/bundle/msi/*.msi
            target/release/bundle/deb/*.deb
            target/release/bundle/appimage/*.AppImage
          if-no-files-found: error
