// The only module that talks to Rust: one typed async wrapper per command, plus the two events.
// In the app Rust answers through Tauri; in the web build (`vite --mode web`) the same commands
// go to the core compiled to WebAssembly (web/backend.ts, loaded on first use, and left out of
// the desktop bundle). Nothing outside this module knows which one it runs on.
import { Channel, invoke as tauriInvoke } from "@tauri-apps/api/core";
import { listen as tauriListen, type UnlistenFn } from "@tauri-apps/api/event";
import { record } from "./marks";

/** True in the web build: the browser's backend answers the commands. */
const IN_BROWSER = import.meta.env.MODE === "web";

async function invoke<T>(cmd: string, args?: Record<string, unknown>): Promise<T> {
  if (IN_BROWSER) return (await import("./web/backend")).invoke<T>(cmd, args);
  return tauriInvoke<T>(cmd, args);
}

async function listen<T>(event: string, cb: (e: { payload: T }) => void): Promise<UnlistenFn> {
  if (IN_BROWSER) return (await import("./web/backend")).listen<T>(event, cb);
  return tauriListen<T>(event, cb);
}

/** A point of the logical plane: x to the right, y up, default view 0..1000 × 0..700. */
export type Xy = [number, number];

/** The ten curve types. */
export type CurveId =
  | "hermite-1"
  | "hermite-2"
  | "hermite-3"
  | "hermite-n"
  | "bezier-1"
  | "bezier-2"
  | "bezier-3"
  | "bezier-n"
  | "coons-4"
  | "coons-n";

/** The three curve families. */
export type CurveFamily = "hermite" | "bezier" | "coons";

/** How one arc is sampled: a uniform Δt, or explicit t values (a replay). */
export type ArcSampling = { step: number } | { ts: number[] };

/** What the core says about one curve type. */
export interface KindInfo {
  id: CurveId;
  label: string;
  family: CurveFamily;
  hasVectors: boolean;
  /** Control points P for fixed kinds; null for the n-point kinds. */
  fixedPoints: number | null;
  /** The least number of control points P. */
  minPoints: number;
  /** The most control points P (the core's limit, for the n-point kinds too). */
  maxPoints: number;
  /** Entries of the placed list per control point (a point and its vector tip: 2). */
  entriesPerPoint: number;
  /** How many arcs the points make: one, or an arc fewer than points by `pointsLess`. */
  arcs: ArcRule;
  /** Listed under interpolation (the curve passes through its points), else approximation. */
  interpolates: boolean;
  /** The n-point kind of the same family, which a file of another point count is read as. */
  nKind: CurveId;
  /** The letters of the labels: points, vectors (if any), the points where arcs join (if shown). */
  parts: PartNames;
}

/** How many arcs a curve type's points make (the core's `ArcRule`). */
export type ArcRule = "one" | { pointsLess: number };

/** The letters a curve type's parts are named by (the core's `PartNames`). */
export interface PartNames {
  point: string;
  vector: string | null;
  joint: string | null;
}

/** What went wrong, in a sentence a student can read. */
export type ErrorKind = "invalid-input" | "csv" | "io" | "internal";

/** The error every command rejects with. */
export interface ApiError {
  kind: ErrorKind;
  /** The English sentence; the UI shows the catalog's wording of `code` (i18n/errors.ts). */
  message: string;
  /** A stable code such as "csv.bad-number"; absent for errors the UI made itself. */
  code?: string;
  /** The arguments of the code's wording, by name. */
  args?: Record<string, string | number | null>;
  line?: number;
  column?: number;
}

/** The construction behind one evaluated point. */
export type Construction =
  | { type: "bezier"; levels: Xy[][] }
  | { type: "hermite"; p0: Xy; p1: Xy; v0: Xy; v1: Xy }
  | { type: "coons"; controls: Xy[]; r0: Xy; r1: Xy };

/** One point of a curve with its basis weights and construction. */
export interface Evaluation {
  point: Xy;
  derivative: Xy;
  /** weights[i] multiplies points[weighted[i]]. */
  weights: number[];
  weighted: number[];
  /** The kind's basis functions at t in formula order (Bernstein, Hermite F1..F4, Coons). */
  basis: number[];
  construction: Construction;
  rPoints: Xy[];
}

/**
 * A file or folder the user chose (in a dialog, by a drop, or inside a chosen folder), as the
 * backend gave it: the page names it only by its handle, never by a path. `shown` (where it is)
 * is for messages and tooltips, and no command takes it.
 */
export interface Chosen {
  handle: string;
  name: string;
  shown: string;
}

/** A project read from a CSV file. */
export interface OpenedProject {
  /**
   * The file the project belongs to, where Export writes without asking: set only for a file the
   * user opened as theirs (a dialog, a drop); null for an example or a student's submission.
   */
  file: Chosen | null;
  /** The name it was read under, for messages ("Opened task1.csv"). */
  name: string;
  curve: CurveId | null;
  points: Xy[];
  /** Per arc t values, [] when the file had no C rows. */
  replay: number[][];
  /** Set when the file is an exercise file (its solution is the project above). */
  exercise?: ExerciseDto;
}

/** An exercise: the whole solution and what of it the student supplies. */
export interface ExerciseDto {
  /** The paper's task 1..4 (the paper: see README.md), or null for one made from a curve. */
  task: 1 | 2 | 3 | 4 | null;
  seed: number | null;
  /** The solution's curve type. */
  curve: CurveId;
  /** The solution's placed points (Hermite: P0, V0 tip, P1, V1 tip). */
  points: Xy[];
  /** Indices into points of what the student places, in order ([] for a sketch). */
  hidden: number[];
  /** Whether the curve is hidden and the answer is a freehand sketch. */
  sketch: boolean;
  /** The largest distance (canvas units) an answer's curve may have from the solution's. */
  tolerance: number;
  /** The names of what is asked, e.g. ["V0", "V1"]. */
  asked: string[];
}

/** How close an answer's curve is to the solution's, in canvas units. */
export interface Verdict {
  pass: boolean;
  max: number;
  mean: number;
  tolerance: number;
}

/** The verdict with the answer's own curve, to draw it over the solution. */
export interface Checked {
  verdict: Verdict;
  /** The answer's curve type; null for a sketch (a polyline). */
  curve: CurveId | null;
  /** The answer's placed points (the solution's with the answer in place), or the sketch. */
  points: Xy[];
}

/** An exercise file that was read. */
export interface OpenedExercise {
  name: string;
  exercise: ExerciseDto;
}

/** The project as the core needs it for export and images. */
export interface ProjectDto {
  curve: CurveId;
  points: Xy[];
  arcs: ArcSampling[];
}

/** Which CSV dialect to write. */
export type CsvPreset = "canonical" | "spreadsheet";

/** The payload of "curvelab://open-failed". */
export interface OpenFailed {
  file: string;
  error: ApiError;
}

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

async function call<T>(cmd: string, args?: Record<string, unknown>): Promise<T> {
  const t0 = performance.now();
  try {
    return await invoke<T>(cmd, args);
  } catch (e) {
    throw toApiError(e);
  } finally {
    record(`ipc.${cmd}`, performance.now() - t0);
  }
}

/** The app's version, as the Rust shell reports it. */
export function appVersion(): Promise<string> {
  return call<string>("app_version");
}

/** The ten curve types with their placement rules. */
export function curveKinds(): Promise<KindInfo[]> {
  return call<KindInfo[]>("curve_kinds");
}

/** Samples a curve: flat little-endian f64 quadruples [arc, t, x, y]. */
export async function sampleCurve(
  curve: CurveId,
  points: Xy[],
  arcs: ArcSampling[],
  moved?: number,
): Promise<Float64Array> {
  const raw = await call<ArrayBuffer | number[] | Uint8Array | Float64Array>("sample_curve", {
    request: curveRequest(curve, points, arcs, moved),
  });
  return toFloat64(raw);
}

/** The `sample_curve` request, of both cores; `moved` only when given. */
function curveRequest(curve: CurveId, points: Xy[], arcs: ArcSampling[], moved?: number) {
  return moved === undefined ? { curve, points, arcs } : { curve, points, arcs, moved };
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
): Float64Array | null {
  const core = liveCore;
  if (core === null || liveViaApp()) return null;
  const t0 = performance.now();
  try {
    return core.sample_curve(JSON.stringify(curveRequest(curve, points, arcs, moved)));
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
  return call<number[]>("step_ts", { request: { from, step } });
}

/** Evaluates one arc at t with its basis weights and construction. */
export function evalCurve(
  curve: CurveId,
  points: Xy[],
  arc: number,
  t: number,
): Promise<Evaluation> {
  return call<Evaluation>("eval_curve", { request: { curve, points, arc, t } });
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
): Promise<Evaluation> {
  return call<Evaluation>("eval_curve", {
    request: { curve, points, arc, t, construction: false },
  });
}

/** Shows the native open dialog; null when cancelled. */
export function openProject(): Promise<OpenedProject | null> {
  return call<OpenedProject | null>("open_project");
}

/** Opens the CSV project of a chosen file (a submission of the review). */
export function openFile(file: string): Promise<OpenedProject> {
  return call<OpenedProject>("open_file", { request: { file } });
}

/** Reads a CSV project from its text (a built-in example); `name` is shown in messages. */
export function importText(name: string, text: string): Promise<OpenedProject> {
  return call<OpenedProject>("import_text", { request: { name, text } });
}

/**
 * Writes the project as CSV to its file (the handle `file`), or, when `file` is null, where the
 * user chooses in the save dialog, which suggests `name`. The file written, from now on the
 * project's; null when cancelled.
 */
export function exportProject(
  project: ProjectDto,
  preset: CsvPreset,
  file: string | null,
  name: string,
): Promise<Chosen | null> {
  return call<Chosen | null>("export_project", { request: { project, preset, file, name } });
}

/** Saves a PNG of the project, suggesting the file name `name`; the path written, or null when cancelled. */
export function saveImage(
  project: ProjectDto,
  scale: number,
  grid: boolean,
  indices: boolean,
  name: string,
): Promise<string | null> {
  return call<string | null>("save_image", { request: { project, scale, grid, indices }, name });
}

/** Tells the shell whether there are unsaved changes (closing then asks first). */
export async function setDirty(dirty: boolean): Promise<void> {
  await call<null>("set_dirty", { request: { dirty } });
}

/** The paper's task (1..4) for a seed: the same on every machine. */
export function generateExercise(task: number, seed: number): Promise<ExerciseDto> {
  return call<ExerciseDto>("generate_exercise", { request: { task, seed } });
}

/** Scores an answer: the hidden points in order, or the sketch's polyline. */
export function checkAnswer(exercise: ExerciseDto, answer: Xy[]): Promise<Checked> {
  return call<Checked>("check_answer", { request: { exercise, answer } });
}

/** An exercise from a curve, hiding the chosen entries (or the curve, for a sketch). */
export function makeExercise(
  project: ProjectDto,
  hidden: number[],
  sketch: boolean,
  tolerance: number | null,
): Promise<ExerciseDto> {
  return call<ExerciseDto>("make_exercise", { request: { project, hidden, sketch, tolerance } });
}

/** Saves an exercise file where the user chooses; the path, or null when cancelled. */
export function saveExercise(exercise: ExerciseDto, preset: CsvPreset): Promise<string | null> {
  return call<string | null>("save_exercise", { request: { exercise, preset } });
}

/** Shows the open dialog for an exercise file; null when cancelled. */
export function openExercise(): Promise<OpenedExercise | null> {
  return call<OpenedExercise | null>("open_exercise");
}

/** Calls back when a CSV dropped on the window was read. */
export function onOpened(cb: (p: OpenedProject) => void): Promise<UnlistenFn> {
  return listen<OpenedProject>("curvelab://opened", (e) => cb(e.payload));
}

/** Calls back when a dropped file could not be opened. */
export function onOpenFailed(cb: (p: OpenFailed) => void): Promise<UnlistenFn> {
  return listen<OpenFailed>("curvelab://open-failed", (e) => cb(e.payload));
}

// ---- teacher review ----------------------------------------------------------------------------

/** How close a submission's curve is to the key's, in canvas units. */
export interface Comparison {
  max: number;
  mean: number;
  tolerance: number;
  pass: boolean;
}

/** What the review knows of one submitted file. */
export interface Submission {
  /** The handle of its file. */
  file: string;
  name: string;
  curve: CurveId | null;
  /** Control points P. */
  points: number;
  /** Hermite vectors V. */
  vectors: number;
  /** Why it cannot be shown or scored (the import error, with line and column). */
  error?: ApiError;
  /** Its distance to the key, when a key is chosen. */
  comparison?: Comparison;
}

/** The key file of a review. */
export interface ReviewKey {
  name: string;
  /** Where it is, for the tooltip. */
  shown: string;
  curve: CurveId | null;
  points: number;
  vectors: number;
  /** The tolerance to check against: the one the key states, else the core's default. */
  tolerance: number;
}

/** One line of the review summary, in the gallery's order (the columns of `curvelab check`). */
export interface SummaryRow {
  file: string;
  curve: CurveId | null;
  /** Null when the file could not be read. */
  points: number | null;
  /** The key's tolerance, when a key is chosen. */
  tolerance: number | null;
  comparison: Comparison | null;
  error: string | null;
  /** The line of the file where reading it failed. */
  line: number | null;
}

/** The payload of "curvelab://review": the dropped files and folders, for the review to list. */
export interface ReviewDrop {
  items: Chosen[];
}

/** How far the listing of a review's folders is. */
export interface ListProgress {
  /** Entries of the folders looked at so far. */
  looked: number;
  /** CSV files found so far. */
  found: number;
}

/**
 * Whether the teacher's review of many files works here: it reads whole folders and keeps every
 * file to read again, which the app can and a web page cannot (there its commands refuse).
 */
export function reviewAvailable(): boolean {
  return !IN_BROWSER;
}

/** The native open dialog for several files; the chosen files, null when cancelled. */
export function reviewPickFiles(): Promise<Chosen[] | null> {
  return call<Chosen[] | null>("review_pick_files");
}

/** The native folder dialog; the chosen folder, null when cancelled. */
export function reviewPickFolder(): Promise<Chosen[] | null> {
  return call<Chosen[] | null>("review_pick_folder");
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
  return call<Chosen[] | null>("review_list", { request: { items }, progress });
}

/** Cancels the listing under way. */
export async function reviewStopListing(): Promise<void> {
  await call<null>("review_stop_listing");
}

/** Reads a batch of submissions (at most 200), scored against the key when there is one. */
export function reviewInspect(files: string[], tolerance: number): Promise<Submission[]> {
  return call<Submission[]>("review_inspect", { request: { files, tolerance } });
}

/** A small PNG picture of a submission, drawn by the core. */
export async function reviewThumbnail(file: string, scale: number, dark: boolean): Promise<Blob> {
  const raw = await call<ArrayBuffer | number[] | Uint8Array>("review_thumbnail", {
    request: { file, scale, dark },
  });
  const bytes = raw instanceof ArrayBuffer ? new Uint8Array(raw) : Uint8Array.from(raw);
  return new Blob([bytes], { type: "image/png" });
}

/** The native open dialog for the key; null when cancelled (the key stays as it was). */
export function reviewPickKey(): Promise<ReviewKey | null> {
  return call<ReviewKey | null>("review_pick_key");
}

/** Uses the chosen file `file` (a handle) as the key, or no key when null. */
export function reviewSetKey(file: string | null): Promise<ReviewKey | null> {
  return call<ReviewKey | null>("review_set_key", { request: { file } });
}

/** Writes the summary CSV through the save dialog; the path written, null when cancelled. */
export function reviewExportSummary(rows: SummaryRow[]): Promise<string | null> {
  return call<string | null>("review_export_summary", { request: { rows } });
}

/** Calls back when several files or a folder were dropped on the window. */
export function onReview(cb: (d: ReviewDrop) => void): Promise<UnlistenFn> {
  return listen<ReviewDrop>("curvelab://review", (e) => cb(e.payload));
}
