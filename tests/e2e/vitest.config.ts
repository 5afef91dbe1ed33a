import { fileURLToPath } from "node:url";
import { defineConfig } from "vitest/config";

const root = fileURLToPath(new URL(".", import.meta.url));

// One app at a time: the tests share one display and one tauri-driver.
export default defineConfig({
  test: {
    root,
    include: ["**/*.e2e.ts"],
    globalSetup: ["./driver.ts"],
    fileParallelism: false,
    testTimeout: 60_000,
    hookTimeout: 120_000,
    reporters: ["default"],
  },
});
