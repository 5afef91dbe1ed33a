// The functions of wasm/src/lib.rs as wasm-bindgen exports them (the web build aliases
// "curvelab-wasm" to its output, wasm/pkg). A failing function throws the JSON of an ApiError.
declare module "curvelab-wasm" {
  /** Loads the module; `module_or_path` defaults to the .wasm next to the script. */
  export default function init(options?: {
    module_or_path?: RequestInfo | URL | BufferSource | WebAssembly.Module;
  }): Promise<unknown>;
  /** Loads the module from its bytes, synchronously (Node tests). */
  export function initSync(options: { module: BufferSource | WebAssembly.Module }): unknown;
  export function app_version(): string;
  export function curve_kinds(): string;
  export function sample_curve(request: string): Float64Array;
  export function step_ts(request: string): string;
  export function eval_curve(request: string): string;
  export function basis_table(request: string): string;
  export function import_text(request: string): string;
  export function max_csv_bytes(): number;
  export function open_bytes(name: string, bytes: Uint8Array): string;
  export function export_csv(request: string): string;
  export function render_png(request: string): Uint8Array<ArrayBuffer>;
  export function generate_exercise(request: string): string;
  export function check_answer(request: string): string;
  export function make_exercise(request: string): string;
  export function exercise_file(request: string): string;
  export function open_exercise_bytes(name: string, bytes: Uint8Array): string;
}
