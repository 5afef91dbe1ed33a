# Lists the DLLs a Windows build of CurveLab imports and fails when WebView2Loader.dll is one of
# them: the portable program must run alone (from a USB stick, with no DLL next to it), so the
# MSVC build links the WebView2 loader statically. Used by .github/workflows/{ci,release}.yml.
#   pwsh scripts/check-windows-imports.ps1 [path\to\curvelab-app.exe]
param([string]$Exe = "target/release/curvelab-app.exe")
$ErrorActionPreference = "Stop"

if (-not (Test-Path $Exe)) { throw "$Exe does not exist: build it first (npx tauri build --no-bundle)" }
$vswhere = "${env:ProgramFiles(x86)}/Microsoft Visual Studio/Installer/vswhere.exe"
$dumpbin = & $vswhere -latest -products * -find "VC/Tools/MSVC/**/bin/Hostx64/x64/dumpbin.exe" | Select-Object -First 1
if (-not $dumpbin) { throw "dumpbin.exe (part of the MSVC build tools) was not found" }

$imports = & $dumpbin /nologo /dependents $Exe | Where-Object { $_ -match '\.dll\s*$' } | ForEach-Object { $_.Trim() }
Write-Output "$Exe ($((Get-Item $Exe).Length) bytes) imports:"
$imports | ForEach-Object { Write-Output "  $_" }
if ($imports -contains "WebView2Loader.dll") {
  throw "$Exe imports WebView2Loader.dll, so it would not start without that DLL next to it: link the WebView2 loader statically (the MSVC toolchain does this by default)"
}
Write-Output "ok: WebView2Loader.dll is not imported"
