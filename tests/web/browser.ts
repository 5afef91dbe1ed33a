// Headless Chromium (Debian's package, never a downloaded browser) for the web build's tests.
import { type Browser, chromium } from "playwright-core";

/** The browser: `CHROMIUM` (scripts/test-web.sh sets it), else where Debian's package puts it. */
export const CHROMIUM = process.env.CHROMIUM ?? "/usr/bin/chromium";

/** Starts headless Chromium with nothing running in the background. */
export function launch(): Promise<Browser> {
  return chromium.launch({
    executablePath: CHROMIUM,
    headless: true,
    args: [
      "--no-sandbox",
      "--disable-gpu",
      "--disable-background-networking",
      "--disable-component-update",
      "--disable-sync",
      "--no-first-run",
    ],
  });
}
