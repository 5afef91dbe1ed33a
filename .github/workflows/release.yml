name: Release

on:
  push:
    tags: ["v*"]
  workflow_dispatch:

permissions:
  contents: write

jobs:
  release:
    name: release (${{ matrix.name }})
    strategy:
      fail-fast: false
      matrix:
        include:
          - name: windows
            os: windows-latest
            args: "--bundles msi"
          - name: macos
            os: macos-latest
            args: "--target universal-apple-darwin --bundles app"
          - name: linux
            os: ubuntu-22.04
            args: "--bundles appimage,deb"
    runs-on: ${{ matrix.os }}
    timeout-minutes: 90
    steps:
      - uses: actions/checkout@v4
      - uses: actions/setup-node@v4
        with:
          node-version: 20
      - uses: dtolnay/rust-toolchain@stable
        with:
          targets: ${{ matrix.name == 'macos' && 'aarch64-apple-darwin,x86_64-apple-darwin' || '' }}
      - uses: Swatinem/rust-cache@v2
      - name: System packages (Linux)
        if: matrix.name == 'linux'
        run: |
          sudo apt-get update
          sudo apt-get install -y libwebkit2gtk-4.1-dev build-essential curl wget file libxdo-dev libssl-dev libayatana-appindicator3-dev librsvg2-dev
      - run: npm ci
      - name: Build and upload to a draft release
        uses: tauri-apps/tauri-action@v0
        env:
          GITHUB_TOKEN: ${{ secrets.GITHUB_TOKEN }}
        with:
          tagName: ${{ github.ref_name }}
          releaseName: CurveLab ${{ github.ref_name }}
          releaseDraft: true
          prerelease: false
          args: ${{ matrix.args }}
      - name: Portable Windows executable
        if: matrix.name == 'windows'
        shell: pwsh
        env:
          GH_TOKEN: ${{ secrets.GITHUB_TOKEN }}
        run: |
          $exe = "target/release/curvelab-app.exe"
          # The MSVC build links WebView2Loader statically: the exe must not import the DLL.
          $dumpbin = Get-ChildItem "C:/Program Files/Microsoft Visual Studio" -Recurse -Filter dumpbin.exe | Where-Object { $_.FullName -match "Hostx64\\x64" } | Select-Object -First 1
          $imports = & $dumpbin.FullName /dependents $exe
          $imports
          if ($imports -match "WebView2Loader.dll") { throw "curvelab-app.exe imports WebView2Loader.dll; the portable exe must link it statically" }
          Copy-Item $exe "CurveLab-${{ github.ref_name }}-windows-x64.exe"
          gh release upload "${{ github.ref_name }}" "CurveLab-${{ github.ref_name }}-windows-x64.exe" --clobber
      - name: Zip and ad-hoc sign the macOS app
        if: matrix.name == 'macos'
        env:
          GH_TOKEN: ${{ secrets.GITHUB_TOKEN }}
        run: |
          app="target/universal-apple-darwin/release/bundle/macos/CurveLab.app"
          codesign --force --deep --sign - "$app"
          ditto -c -k --keepParent "$app" "CurveLab-${{ github.ref_name }}-macos-universal.zip"
          gh release upload "${{ github.ref_name }}" "CurveLab-${{ github.ref_name }}-macos-universal.zip" --clobber
