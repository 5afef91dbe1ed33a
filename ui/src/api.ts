// The only module that talks to Rust: one typed async wrapper per command, plus its events.
// In the app Rust answers through Tauri; in the web build (`vite --mode web`) the same commands
// go to the core compiled to WebAssembly (web/backend.ts, loaded on first use, and left out of
// the desktop bundle). Nothing outside this module knows which one it runs on.
import { Channel, invoke as tauriInvoke } from "@tauri-apps/api/core";
import { listen as tauriListen, type UnlistenFn } from "@tauri-apps/api/event";
import { mark, record } from "./marks";
import type {
  AppError,
  ArcSampling,
  Checked,
  Chosen,
  Commands,
  Comparison,
  Construction,
  Converted,
  CsvPreset,
  CurveDto,
  CurveFamily,
  CurveKind,
  CurveMarks,
  CurveSettings,
  Elevated,
  ErrorKind,
  Evaluation,
  Events,
  ExerciseDto,
  Extreme,
  Frame,
  Join,
  KeyInfo,
  KindInfo,
  ListProgress,
  Mark,
  OpenedExercise,
  OpenedProject,
  Profile,
  ReviewDrop,
  OpenFailed as ShellOpenFailed,
  Submission,
  SummaryRow,
  Tooth,
} from "./protocol.gen";

/** True in the web build: the browser's backend answers the commands. */
const IN_BROWSER = import.meta.env.MODE === "web";

async function invoke<T>(cmd: string, args?: Record<string, unknown>): Promise<T> {
  if (IN_BROWSER) return (await import("./web/backend")).invoke<T>(cmd, args);
  return tauriInvoke<T>(cmd, args);
}

/** Calls `cb` with the payload of every `event` the shell (or the browser's page) sends. */
async function listen<E extends keyof Heard>(
  event: E,
  cb: (payload: Heard[E]) => void,
): Promise<UnlistenFn> {
  if (IN_BROWSER) return (await import("./web/backend")).listen(event, cb);
  return tauriListen<Heard[E]>(event, (e) => cb(e.payload));
}

/** A point of the logical plane: x to the right, y up, default view 0..1000 × 0..700. */
export type Xy = [number, number];

export type { Setting, SettingInfo } from "./protocol.gen";
// The shapes of the requests and replies are the Rust side's, generated (protocol.gen.ts); these
// are the names the rest of the UI knows them by.
export type {
  ArcSampling,
  Checked,
  Chosen,
  Comparison,
  Construction,
  Converted,
  CsvPreset,
  CurveFamily,
  CurveMarks,
  CurveSettings,
  Elevated,
  ErrorKind,
  Evaluation,
  ExerciseDto,
  Extreme,
  Frame,
  Join,
  KindInfo,
  ListProgress,
  Mark,
  OpenedExercise,
  OpenedProject,
  Profile,
  ReviewDrop,
  Submission,
  SummaryRow,
  Tooth,
};

/** The key file of a review. */
export type ReviewKey = KeyInfo;

/** The curve types. */
export type CurveId = CurveKind;

/**
 * The error every command rejects with (the protocol's `AppError`); the errors the UI makes
 * itself have no `code` and `args`. The UI shows the catalog's wording of `code`
 * (i18n/errors.ts), else the English `message`.
 */
export type ApiError = Omit<AppError, "code" | "args"> & Partial<Pick<AppError, "code" | "args">>;

/** How close an answer's curve is to the solution's, in canvas units. */
export type Verdict = Comparison;

/** The project as the core needs it for export and images. */
export type ProjectDto = Omit<CurveDto, "moved">;

/** Why a dropped file was not opened: the shell's reason, or the browser page's own. */
export type OpenFailed = Omit<ShellOpenFailed, "error"> & { error: ApiError };

/** The events as the page hears them (the generated table, with the page's own errors too). */
export type Heard = Omit<Events, "curvelab://open-failed"> & {
  "curvelab://open-failed": OpenFailed;
};

/** True when a value has the shape of an ApiError. */
export function isApiError(e: unknown): e is ApiError {
  return (
    typeof e === "object" &&
    e !== null &&
    typeof (e as { message?: unknown }).message === "string" &&
    typeof (e as { kind?: unknown }).kind === "string"
  );
}

/** Turns anything a command rejected with into an ApiError. */
export function toApiError(e: unknown): ApiError {
  if (isApiError(e)) return e;
  if (e instanceof Error) return { kind: "internal", message: e.message };
  return { kind: "internal", message: String(e) };
}

/**
 * Invokes `cmd` with its `request` (null for none) and any `extra` arguments beside it; rejects
 * with an ApiError.
 */
async function call<C extends keyof Commands>(
  cmd: C,
  request: Commands[C]["request"],
  extra?: Record<string, unknown>,
): Promise<Commands[C]["reply"]> {
  const t0 = performance.now();
  const args = request === null ? extra : { request, ...extra };
  try {
    return await invoke<Commands[C]["reply"]>(cmd, args);
  } catch (e) {
    throw toApiError(e);
  } finally {
    record(`ipc.${cmd}`, performance.now() - t0);
  }
}

/** The app's version, as the Rust shell reports it. */
export function appVersion(): Promise<string> {
  return call("app_version", null);
}

/** The curve types with their placement rules and settings. */
export function curveKinds(): Promise<KindInfo[]> {
  return call("curve_kinds", null);
}

/** Samples a curve: flat little-endian f64 quadruples [arc, t, x, y]. */
export async function sampleCurve(
  curve: CurveId,
  points: Xy[],
  arcs: ArcSampling[],
  moved?: number,
  settings?: CurveSettings,
): Promise<Float64Array> {
  const raw = await call("sample_curve", curveRequest(curve, points, arcs, moved, settings));
  return toFloat64(raw);
}

/** The `sample_curve` request, of both cores; `moved` and `settings` only when given. */
function curveRequest(
  curve: CurveId,
  points: Xy[],
  arcs: ArcSampling[],
  moved?: number,
  settings?: CurveSettings,
): CurveDto {
  return {
    curve,
    points,
    arcs,
    ...(moved === undefined ? {} : { moved }),
    ...(settings === undefined ? {} : { settings }),
  };
}

/** What the live re-plot uses of the core compiled to WebAssembly (wasm/src/lib.rs). */
interface LiveCore {
  sample_curve(request: string): Float64Array;
}

let liveCore: LiveCore | null = null;
let liveLoad: Promise<boolean> | null = null;

/**
 * Loads the core compiled to WebAssembly into the page, for `sampleCurveNow`. Called once the
 * main screen is drawn; until it has loaded, and wherever it cannot load, live re-plots go
 * through the app's command as every other request does. True when it loaded.
 */
export function loadLiveCore(): Promise<boolean> {
  liveLoad ??= (async () => {
    try {
      const core = await import("curvelab-wasm");
      await core.default();
      liveCore = core;
      mark("live-core");
      return true;
    } catch (e) {
      console.warn("CurveLab: live re-plots go through the app, the page cannot run its core:", e);
      return false;
    }
  })();
  return liveLoad;
}

/**
 * `sampleCurve` answered at once, for a point being dragged: the same samples, computed in the
 * page by the same core compiled to WebAssembly, so that each frame shows the curve of the
 * latest pointer move without waiting for the app's reply (tests/web checks that both cores
 * give bit-identical samples). Null until `loadLiveCore` is done, and for any request the
 * page's core refuses: then `sampleCurve` answers, and its errors read as they always do.
 */
export function sampleCurveNow(
  curve: CurveId,
  points: Xy[],
  arcs: ArcSampling[],
  moved?: number,
  settings?: CurveSettings,
): Float64Array | null {
  const core = liveCore;
  if (core === null || liveViaApp()) return null;
  const t0 = performance.now();
  try {
    return core.sample_curve(JSON.stringify(curveRequest(curve, points, arcs, moved, settings)));
  } catch {
    return null;
  } finally {
    record("live.sample_curve", performance.now() - t0);
  }
}

/** For `npm run bench:ui`: live re-plots through the app's command, to compare the two. */
function liveViaApp(): boolean {
  return (globalThis as { curvelabLiveViaApp?: boolean }).curvelabLiveViaApp === true;
}

function toFloat64(raw: ArrayBuffer | number[] | Uint8Array | Float64Array): Float64Array {
  if (raw instanceof Float64Array) return raw;
  if (raw instanceof ArrayBuffer)
    return new Float64Array(raw.slice(0, raw.byteLength - (raw.byteLength % 8)));
  if (raw instanceof Uint8Array) {
    const copy = raw.slice(0, raw.byteLength - (raw.byteLength % 8));
    return new Float64Array(copy.buffer, copy.byteOffset, copy.byteLength / 8);
  }
  // A plain array of bytes (how some IPC paths deliver raw responses).
  const bytes = Uint8Array.from(raw);
  return new Float64Array(bytes.buffer, 0, Math.floor(bytes.byteLength / 8));
}

/** from, from+step, … ending at exactly 1 (k·step computed, not accumulated). */
export function stepTs(from: number, step: number): Promise<number[]> {
  return call("step_ts", { from, step });
}

/** Evaluates one arc at t with its basis weights and construction. */
export function evalCurve(
  curve: CurveId,
  points: Xy[],
  arc: number,
  t: number,
  settings?: CurveSettings,
): Promise<Evaluation> {
  return call("eval_curve", { curve, points, arc, t, ...(settings ? { settings } : {}) });
}

/**
 * As `evalCurve`, without building the whole construction: a Bézier's construction then holds
 * only its control points (level 0). What the formula panel needs, cheaply on every drag step.
 */
export function evalPoint(
  curve: CurveId,
  points: Xy[],
  arc: number,
  t: number,
  settings?: CurveSettings,
): Promise<Evaluation> {
  return call("eval_curve", {
    curve,
    points,
    arc,
    t,
    construction: false,
    ...(settings ? { settings } : {}),
  });
}

/** The length of the curve from its start to each of its samples, in their order (the list's s). */
export function sampleLengths(project: ProjectDto): Promise<number[]> {
  return call("sample_lengths", project);
}

/** The speed and signed curvature of every arc at equal steps of t, for the formula panel's plot. */
export function profileCurve(
  curve: CurveId,
  points: Xy[],
  settings?: CurveSettings,
): Promise<Profile> {
  return call("profile_curve", { curve, points, ...(settings ? { settings } : {}) });
}

/** The piece `keep` of the Bézier curve cut at `t`: the same type, its own control points. */
export function splitCurve(
  curve: CurveId,
  points: Xy[],
  t: number,
  keep: "first" | "second",
): Promise<Elevated> {
  return call("split_curve", { curve, points, t, keep });
}

/** What the canvas can mark on the whole curve: extremes, inflections, cusps, box, comb, joins. */
export function markCurve(
  curve: CurveId,
  points: Xy[],
  settings?: CurveSettings,
): Promise<CurveMarks> {
  return call("mark_curve", { curve, points, ...(settings ? { settings } : {}) });
}

/** The same curve in type `to`, where that is exact: its type and placed points. */
export function convertCurve(
  curve: CurveId,
  points: Xy[],
  to: CurveId,
  settings?: CurveSettings,
): Promise<Converted> {
  return call("convert_curve", { curve, points, to, ...(settings ? { settings } : {}) });
}

/** The same Bézier curve one degree higher: its type and control points. */
export function elevateCurve(curve: CurveId, points: Xy[]): Promise<Elevated> {
  return call("elevate_curve", { curve, points });
}

/** Shows the native open dialog; null when cancelled. */
export function openProject(): Promise<OpenedProject | null> {
  return call("open_project", null);
}

/** Opens the CSV project of a chosen file (a submission of the review). */
export function openFile(file: string): Promise<OpenedProject> {
  return call("open_file", { file });
}

/** Reads a CSV project from its text (a built-in example); `name` is shown in messages. */
export function importText(name: string, text: string): Promise<OpenedProject> {
  return call("import_text", { name, text });
}

/**
 * Writes the project as CSV to its file (the handle `file`), or, when `file` is null, where the
 * user chooses in the save dialog, which suggests `name`; with `lengths`, with the `s` column
 * (each sample's length, measured by the core). The file written, from now on the project's; null
 * when cancelled.
 */
export function exportProject(
  project: ProjectDto,
  preset: CsvPreset,
  file: string | null,
  name: string,
  lengths = false,
): Promise<Chosen | null> {
  return call("export_project", { project, preset, file, name, lengths });
}

/** Saves a PNG of the project, suggesting the file name `name`; the path written, or null when cancelled. */
export function saveImage(
  project: ProjectDto,
  scale: number,
  grid: boolean,
  indices: boolean,
  name: string,
  measures: { comb: boolean; frame: { arc: number; t: number } | null } = {
    comb: false,
    frame: null,
  },
): Promise<string | null> {
  const { comb, frame } = measures;
  return call(
    "save_image",
    { project, scale, grid, indices, comb, ...(frame ? { frame } : {}) },
    { name },
  );
}

/** Tells the shell whether there are unsaved changes (closing then asks first). */
export async function setDirty(dirty: boolean): Promise<void> {
  await call("set_dirty", { dirty });
}

/** The paper's task (1..4) for a seed: the same on every machine. */
export function generateExercise(task: number, seed: number): Promise<ExerciseDto> {
  return call("generate_exercise", { task, seed });
}

/** Scores an answer: the hidden points in order, or the sketch's polyline. */
export function checkAnswer(exercise: ExerciseDto, answer: Xy[]): Promise<Checked> {
  return call("check_answer", { exercise, answer });
}

/** An exercise from a curve, hiding the chosen entries (or the curve, for a sketch). */
export function makeExercise(
  project: ProjectDto,
  hidden: number[],
  sketch: boolean,
  tolerance: number | null,
): Promise<ExerciseDto> {
  return call("make_exercise", { project, hidden, sketch, tolerance });
}

/** Saves an exercise file where the user chooses; the path, or null when cancelled. */
export function saveExercise(exercise: ExerciseDto, preset: CsvPreset): Promise<string | null> {
  return call("save_exercise", { exercise, preset });
}

/** Shows the open dialog for an exercise file; null when cancelled. */
export function openExercise(): Promise<OpenedExercise | null> {
  return call("open_exercise", null);
}

/** Calls back when a CSV dropped on the window was read. */
export function onOpened(cb: (p: OpenedProject) => void): Promise<UnlistenFn> {
  return listen("curvelab://opened", cb);
}

/** Calls back when a dropped file could not be opened. */
export function onOpenFailed(cb: (p: OpenFailed) => void): Promise<UnlistenFn> {
  return listen("curvelab://open-failed", cb);
}

// ---- teacher review ----------------------------------------------------------------------------

/**
 * Whether the teacher's review of many files works here: it reads whole folders and keeps every
 * file to read again, which the app can and a web page cannot (there its commands refuse).
 */
export function reviewAvailable(): boolean {
  return !IN_BROWSER;
}

/** The native open dialog for several files; the chosen files, null when cancelled. */
export function reviewPickFiles(): Promise<Chosen[] | null> {
  return call("review_pick_files", null);
}

/** The native folder dialog; the chosen folder, null when cancelled. */
export function reviewPickFolder(): Promise<Chosen[] | null> {
  return call("review_pick_folder", null);
}

/**
 * The CSV files of chosen or dropped files and folders (a folder gives its *.csv files), told
 * how far it is on the way; null when the listing was cancelled (`reviewStopListing`).
 */
export function reviewList(
  items: string[],
  onProgress: (p: ListProgress) => void,
): Promise<Chosen[] | null> {
  // The browser has no review (its backend refuses at once), and no channel to hear from.
  const progress = IN_BROWSER ? null : new Channel<ListProgress>(onProgress);
  return call("review_list", { items }, { progress });
}

/** Cancels the listing under way. */
export async function reviewStopListing(): Promise<void> {
  await call("review_stop_listing", null);
}

/** Reads a batch of submissions (at most 200), scored against the key when there is one. */
export function reviewInspect(files: string[], tolerance: number): Promise<Submission[]> {
  return call("review_inspect", { files, tolerance });
}

/** A small PNG picture of a submission, drawn by the core. */
export async function reviewThumbnail(file: string, scale: number, dark: boolean): Promise<Blob> {
  const raw = await call("review_thumbnail", { file, scale, dark });
  const bytes = raw instanceof ArrayBuffer ? new Uint8Array(raw) : Uint8Array.from(raw);
  return new Blob([bytes], { type: "image/png" });
}

/** The native open dialog for the key; null when cancelled (the key stays as it was). */
export function reviewPickKey(): Promise<ReviewKey | null> {
  return call("review_pick_key", null);
}

/** Uses the chosen file `file` (a handle) as the key, or no key when null. */
export function reviewSetKey(file: string | null): Promise<ReviewKey | null> {
  return call("review_set_key", { file });
}

/** Writes the summary CSV through the save dialog; the path written, null when cancelled. */
export function reviewExportSummary(rows: SummaryRow[]): Promise<string | null> {
  return call("review_export_summary", { rows });
}

/** Calls back when several files or a folder were dropped on the window. */
export function onReview(cb: (d: ReviewDrop) => void): Promise<UnlistenFn> {
  return listen("curvelab://review", cb);
}
