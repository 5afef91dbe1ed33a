import { fileURLToPath } from "node:url";
import { defineConfig } from "vitest/config";

const root = fileURLToPath(new URL(".", import.meta.url));

// Benchmarks of the real app: run by `npm run bench:ui`, never by `npm test`.
export default defineConfig({
  test: {
    root,
    include: ["**/*.bench.ts"],
    globalSetup: ["../e2e/driver.ts"],
    fileParallelism: false,
    testTimeout: 300_000,
    hookTimeout: 120_000,
  },
});
