// What "curvelab-wasm" resolves to in the desktop build, where the browser backend is dead code
// (api.ts only loads it in the web build): the bundler needs a module, and this one is never run.
export default function init(): Promise<unknown> {
  return Promise.reject(new Error("The desktop build has no WebAssembly core"));
}
