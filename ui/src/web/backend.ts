// The browser's backend: the desktop shell's commands and events, answered by the core compiled
// to WebAssembly and by the browser's file pickers. api.ts loads this module (lazily, only in the
// web build) and calls it exactly as it calls Tauri's `invoke` and `listen`.

import init, * as core from "curvelab-wasm";
import type { ApiError, Chosen, Heard, OpenedExercise, OpenedProject } from "../api";
import { t } from "../i18n";
import type {
  Commands,
  CoreCommand,
  DesktopCommand,
  ExportRequest,
  ImageRequest,
  PageCommand,
} from "../protocol.gen";
import { type FileType, pickFile, saveFile } from "./files";

type Handler = (payload: never) => void;

const win = window;
const listeners = new Map<keyof Heard, Set<Handler>>();
const ready = init().then(() => {
  mountDrop(win.document);
  mountCloseGuard();
  registerServiceWorker();
});

/**
 * The files the user chose or saved to, by the handle the page knows each by: as in the desktop
 * app, the page's model keeps the project's file and sends its handle with each Export; this
 * backend keeps no file of its own. A file has a File System Access handle where the browser
 * gives one (Chromium's pickers), which Export writes back to; else Export downloads it.
 */
const chosen = new Map<string, { name: string; handle: FileSystemFileHandle | null }>();
let issued = 0;
let dirty = false;

/** A handle for the file `name` that the user chose, with its File System Access handle. */
function choose(name: string, handle: FileSystemFileHandle | null): Chosen {
  const id = `file-${++issued}`;
  chosen.set(id, { name, handle });
  return { handle: id, name, shown: name };
}

/** Runs the command `cmd` with Tauri's argument shape (`{ request: … }`). */
export async function invoke<T>(cmd: string, args: Record<string, unknown> = {}): Promise<T> {
  await ready;
  return (await run(cmd, args.request, args)) as T;
}

/** Calls `handler` with the payload of every `event` (here the drops: "curvelab://opened" and "…/open-failed"). */
export async function listen<E extends keyof Heard>(
  event: E,
  handler: (payload: Heard[E]) => void,
): Promise<() => void> {
  const set = listeners.get(event) ?? new Set<Handler>();
  listeners.set(event, set);
  set.add(handler);
  return () => set.delete(handler);
}

function emit<E extends keyof Heard>(event: E, payload: Heard[E]): void {
  // Each set holds only the handlers of its own event (see `listen`).
  for (const h of listeners.get(event) ?? []) (h as (payload: Heard[E]) => void)(payload);
}

/** What the browser answers a command with: its reply, or a promise of it. */
type Answer<C extends keyof Commands> = (
  request: Commands[C]["request"],
  args: Record<string, unknown>,
) => Commands[C]["reply"] | Promise<Commands[C]["reply"]>;

/** The JSON text of a request, for the core's functions. */
const text = (request: unknown) => JSON.stringify(request ?? null);

/**
 * Every command the browser serves, by the generated table (protocol.gen.ts): a command added,
 * renamed or retyped there fails to compile here until it is answered. The desktop's alone
 * (`DesktopCommand`: the teacher's review, reading a file by its handle) are refused in `run`.
 */
const ANSWERS: { [C in CoreCommand | PageCommand]: Answer<C> } = {
  app_version: () => core.app_version(),
  curve_kinds: () => JSON.parse(call(() => core.curve_kinds())),
  sample_curve: (request) => call(() => core.sample_curve(text(request))),
  step_ts: (request) => JSON.parse(call(() => core.step_ts(text(request)))),
  eval_curve: (request) => JSON.parse(call(() => core.eval_curve(text(request)))),
  basis_table: (request) => JSON.parse(call(() => core.basis_table(text(request)))),
  profile_curve: (request) => JSON.parse(call(() => core.profile_curve(text(request)))),
  sample_lengths: (request) => JSON.parse(call(() => core.sample_lengths(text(request)))),
  split_curve: (request) => JSON.parse(call(() => core.split_curve(text(request)))),
  mark_curve: (request) => JSON.parse(call(() => core.mark_curve(text(request)))),
  elevate_curve: (request) => JSON.parse(call(() => core.elevate_curve(text(request)))),
  convert_curve: (request) => JSON.parse(call(() => core.convert_curve(text(request)))),
  import_text: (request) => JSON.parse(call(() => core.import_text(text(request)))),
  open_project: () => openProject(),
  export_project: (request) => exportProject(request),
  save_image: (request, args) => saveImage(request, String(args.name ?? "curve.png")),
  set_dirty: (request) => {
    dirty = request.dirty;
    return null;
  },
  generate_exercise: (request) => JSON.parse(call(() => core.generate_exercise(text(request)))),
  check_answer: (request) => JSON.parse(call(() => core.check_answer(text(request)))),
  make_exercise: (request) => JSON.parse(call(() => core.make_exercise(text(request)))),
  save_exercise: (request) => saveExercise(text(request)),
  open_exercise: () => openExercise(),
};

/** The desktop's commands, which the browser refuses. */
const DESKTOP: { [C in DesktopCommand]: true } = {
  open_file: true,
  review_pick_files: true,
  review_pick_folder: true,
  review_list: true,
  review_stop_listing: true,
  review_inspect: true,
  review_thumbnail: true,
  review_pick_key: true,
  review_set_key: true,
  review_export_summary: true,
};

async function run(cmd: string, request: unknown, args: Record<string, unknown>): Promise<unknown> {
  if (Object.hasOwn(ANSWERS, cmd)) {
    const answer = ANSWERS[cmd as keyof typeof ANSWERS] as Answer<keyof typeof ANSWERS>;
    return answer(request as never, args);
  }
  if (cmd === "open_file") throw fail("io", t("web.openPath"));
  // The teacher's review reads many files and whole folders again and again: the desktop's.
  if (Object.hasOwn(DESKTOP, cmd)) throw fail("invalid-input", t("web.reviewDesktop"));
  throw fail("internal", t("web.unknownCommand", { name: cmd }));
}

/** Runs a core function; its thrown JSON becomes the ApiError, a crash an internal error. */
function call<T>(f: () => T): T {
  try {
    return f();
  } catch (e) {
    if (typeof e === "string") throw JSON.parse(e) as ApiError;
    throw fail(
      "internal",
      t("web.coreFailed", { error: e instanceof Error ? e.message : String(e) }),
    );
  }
}

function fail(kind: ApiError["kind"], message: string): ApiError {
  return { kind, message };
}

/** A chosen or dropped file's bytes as the desktop reads them: at most one byte over the limit. */
async function readBytes(file: File): Promise<Uint8Array> {
  try {
    return new Uint8Array(await file.slice(0, core.max_csv_bytes() + 1).arrayBuffer());
  } catch (e) {
    throw fail("io", t("web.readFailed", { name: file.name, error: String(e) }));
  }
}

/**
 * Reads a CSV file the user chose or dropped (a project, or an exercise with its solution); it
 * becomes the project's file, written back through `handle` when the browser gave one.
 */
async function readProject(
  file: File,
  handle: FileSystemFileHandle | null,
): Promise<OpenedProject> {
  const bytes = await readBytes(file);
  const opened = JSON.parse(call(() => core.open_bytes(file.name, bytes))) as OpenedProject;
  return { ...opened, file: choose(file.name, handle) };
}

async function openProject(): Promise<OpenedProject | null> {
  const picked = await guarded("csv", () => pickFile(win, "csv"));
  if (!picked) return null;
  return readProject(picked.file, picked.handle);
}

async function openExercise(): Promise<OpenedExercise | null> {
  const picked = await guarded("csv", () => pickFile(win, "csv"));
  if (!picked) return null;
  const bytes = await readBytes(picked.file);
  return JSON.parse(
    call(() => core.open_exercise_bytes(picked.file.name, bytes)),
  ) as OpenedExercise;
}

async function saveExercise(json: string): Promise<string | null> {
  const file = JSON.parse(call(() => core.exercise_file(json))) as { name: string; text: string };
  const saved = await guarded("csv", () => saveFile(win, "csv", file.text, file.name, null, true));
  return saved ? saved.name : null;
}

async function exportProject(request: ExportRequest): Promise<Chosen | null> {
  const text = call(() =>
    core.export_csv(
      JSON.stringify({
        project: request.project,
        preset: request.preset,
        lengths: request.lengths ?? false,
      }),
    ),
  );
  const target = request.file === null ? null : chosen.get(request.file);
  if (target === undefined) throw fail("invalid-input", t("error.io.not-chosen"));
  // Written back only through the handle of a file the user opened as theirs; else asked.
  const handle = target?.handle ?? null;
  const saved = await guarded("csv", () =>
    saveFile(
      win,
      "csv",
      text,
      target?.name ?? request.name ?? "curve.csv",
      handle,
      handle === null,
    ),
  );
  if (!saved) return null;
  dirty = false;
  return choose(saved.name, saved.handle);
}

async function saveImage(request: ImageRequest, name: string): Promise<string | null> {
  // wasm-bindgen copies the bytes out of the module's memory into an ArrayBuffer of their own
  // (never a shared one), which is what a Blob takes.
  const png = call(() => core.render_png(JSON.stringify(request))) as Uint8Array<ArrayBuffer>;
  const saved = await guarded("png", () => saveFile(win, "png", png, name, null, true));
  return saved ? saved.name : null;
}

/** A picker or write that the browser refused (permission, disk) as an ApiError. */
async function guarded<T>(type: FileType, f: () => Promise<T>): Promise<T> {
  try {
    return await f();
  } catch (e) {
    const error = e instanceof Error ? e.message : String(e);
    throw fail("io", t("web.fileFailed", { type: type.toUpperCase(), error }));
  }
}

/** Drops of CSV files on the page: one file at a time, as in the desktop window. */
function mountDrop(doc: Document): void {
  const hasFiles = (e: DragEvent) => e.dataTransfer?.types.includes("Files") ?? false;
  doc.addEventListener("dragover", (e) => {
    if (!hasFiles(e)) return;
    e.preventDefault();
    if (e.dataTransfer) e.dataTransfer.dropEffect = "copy";
  });
  doc.addEventListener("drop", (e) => {
    if (!hasFiles(e) || !e.dataTransfer) return;
    e.preventDefault();
    const files = [...e.dataTransfer.files];
    const entry = e.dataTransfer.items[0]?.webkitGetAsEntry?.();
    const refuse = (file: string, message: string) =>
      emit("curvelab://open-failed", { file, error: fail("invalid-input", message) });
    const [file] = files;
    if (files.length !== 1 || !file) {
      refuse("", t("web.dropMany", { n: files.length }));
      return;
    }
    if (entry?.isDirectory) {
      refuse(file.name, t("web.dropFolder"));
      return;
    }
    readProject(file, null).then(
      (opened) => emit("curvelab://opened", opened),
      // readProject rejects only with an ApiError (`call`, `readBytes`).
      (error: ApiError) => emit("curvelab://open-failed", { file: file.name, error }),
    );
  });
}

/** The desktop asks before closing with unsaved changes; a page asks through the browser. */
function mountCloseGuard(): void {
  win.addEventListener("beforeunload", (e) => {
    if (!dirty) return;
    e.preventDefault();
    e.returnValue = "";
  });
}

/** Caches the page's files so it opens offline after the first visit. */
function registerServiceWorker(): void {
  // The development server (`npm run dev:web`) has no sw.js, and serves every change fresh.
  if (!("serviceWorker" in navigator) || win.location.protocol === "file:" || import.meta.env.DEV)
    return;
  navigator.serviceWorker.register("./sw.js").catch(() => undefined);
}
