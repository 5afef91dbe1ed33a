/// <reference types="vitest/config" />
import { fileURLToPath } from "node:url";
import { defineConfig } from "vite";

const root = fileURLToPath(new URL(".", import.meta.url));

// `--mode web` builds the static web site (scripts/build-web.sh): relative asset paths, the
// WebAssembly core from wasm/pkg, output in dist-web/. Any other mode builds the desktop UI.
export default defineConfig(({ mode }) => {
  const web = mode === "web";
  return {
    root,
    base: web ? "./" : "/",
    clearScreen: false,
    server: { port: 1420, strictPort: true },
    resolve: {
      alias: {
        "curvelab-wasm": fileURLToPath(new URL("../wasm/pkg/curvelab_wasm.js", import.meta.url)),
      },
    },
    build: {
      outDir: web ? "../dist-web" : "dist",
      emptyOutDir: true,
      target: "es2022",
      rollupOptions: web ? { input: `${root}index.html` } : {},
    },
    test: {
      root,
      environment: "jsdom",
      include: ["src/**/*.test.ts"],
    },
  };
});
