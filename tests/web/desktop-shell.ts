// The desktop app's interface (ui/dist, the bundle the app embeds) in headless Chromium, for the
// screens only the app has: the review of many submissions. `fakeShell` stands in for the Rust
// shell: the curve commands go to the same core compiled to WebAssembly (served at /__core/),
// the file dialogs "choose" the files given to it (each file's handle is its made-up path), and
// scores against a key are made up (the layout test looks at the cards, not at the numbers;
// core/tests check those).

/** The CSV files the fake dialogs offer, by path. */
export type FakeFiles = Record<string, string>;

/** Installs the shell's IPC in the page, before the app's scripts run (an init script). */
export function fakeShell(files: FakeFiles): void {
  interface Core {
    default(o: { module_or_path: string }): Promise<unknown>;
    [name: string]: unknown;
  }
  type Callback = (data: unknown) => void;
  const callbacks = new Map<number, Callback>();
  const listeners = new Map<string, number[]>();
  let nextId = 1;
  let keyPath: string | null = null;
  // The test module is transformed for Node: a plain import() here would not survive that.
  const load = new Function("u", "return import(u)") as (url: string) => Promise<Core>;
  let core: Promise<Core> | null = null;
  const loaded = () => {
    const at = (file: string) => new URL(`/__core/${file}`, location.href).href;
    core ??= load(at("curvelab_wasm.js")).then(async (m) => {
      await m.default({ module_or_path: at("curvelab_wasm_bg.wasm") });
      return m;
    });
    return core;
  };
  const fn = async (name: string, ...args: unknown[]) => {
    const f = (await loaded())[name] as (...a: unknown[]) => unknown;
    try {
      return f(...args);
    } catch (e) {
      throw typeof e === "string" ? JSON.parse(e) : e;
    }
  };
  const json = async (name: string, request: unknown) =>
    JSON.parse((await fn(name, JSON.stringify(request ?? null))) as string);
  const baseName = (path: string) => path.slice(path.lastIndexOf("/") + 1);
  const open = async (path: string) => {
    const text = files[path];
    if (text === undefined) throw { kind: "io", message: `${baseName(path)}: no such file` };
    const bytes = new TextEncoder().encode(text);
    const opened = JSON.parse((await fn("open_bytes", baseName(path), bytes)) as string);
    return { ...opened, file: null };
  };
  const chosen = (path: string) => ({ handle: path, name: baseName(path), shown: path });
  const students = () =>
    Object.keys(files)
      .filter((p) => p.startsWith("/class/"))
      .map(chosen);
  const keyInfo = async (path: string) => {
    const p = await open(path);
    const hermite = String(p.curve ?? "").startsWith("hermite");
    const n = p.points.length as number;
    return {
      name: baseName(path),
      shown: path,
      curve: p.curve,
      points: hermite ? Math.ceil(n / 2) : n,
      vectors: hermite ? Math.floor(n / 2) : 0,
      tolerance: 10,
    };
  };
  const inspect = async (path: string, i: number, tolerance: number) => {
    try {
      const info = await keyInfo(path);
      const max = 2.5 + ((i * 7.3) % 30);
      const comparison = keyPath
        ? { max, mean: max / 3, tolerance, pass: max <= tolerance }
        : undefined;
      const { shown: _, ...rest } = info;
      return { ...rest, file: path, comparison };
    } catch (error) {
      return { file: path, name: baseName(path), curve: null, points: 0, vectors: 0, error };
    }
  };
  const commands: Record<string, (r: Record<string, unknown>) => unknown> = {
    app_version: () => fn("app_version"),
    curve_kinds: async () => JSON.parse((await fn("curve_kinds")) as string),
    sample_curve: async (r) =>
      ((await fn("sample_curve", JSON.stringify(r))) as Float64Array).buffer,
    step_ts: (r) => json("step_ts", r),
    eval_curve: (r) => json("eval_curve", r),
    basis_table: (r) => json("basis_table", r),
    profile_curve: (r) => json("profile_curve", r),
    sample_lengths: (r) => json("sample_lengths", r),
    elevate_curve: (r) => json("elevate_curve", r),
    convert_curve: (r) => json("convert_curve", r),
    split_curve: (r) => json("split_curve", r),
    mark_curve: (r) => json("mark_curve", r),
    import_text: (r) => json("import_text", r),
    set_dirty: () => null,
    open_file: (r) => open(String(r.file)),
    review_pick_files: students,
    review_pick_folder: students,
    review_list: (r) => (r.items as string[]).map(chosen),
    review_stop_listing: () => null,
    review_inspect: (r) =>
      Promise.all(
        (r.files as string[]).map((p) =>
          inspect(p, Object.keys(files).indexOf(p), Number(r.tolerance)),
        ),
      ),
    review_thumbnail: async (r) => {
      const p = await open(String(r.file));
      const request = { project: { curve: p.curve, points: p.points, arcs: [] }, scale: r.scale };
      return fn("render_png", JSON.stringify({ ...request, grid: true, indices: false }));
    },
    review_pick_key: async () => {
      keyPath = "/key/solution.csv";
      return keyInfo(keyPath);
    },
    review_set_key: async (r) => {
      keyPath = (r.file as string | null) ?? null;
      return keyPath ? keyInfo(keyPath) : null;
    },
    review_export_summary: () => null,
  };
  const invoke = async (cmd: string, args: Record<string, unknown> = {}) => {
    if (cmd === "plugin:event|listen") {
      const event = String(args.event);
      listeners.set(event, [...(listeners.get(event) ?? []), args.handler as number]);
      return args.handler;
    }
    if (cmd.startsWith("plugin:event|")) return null;
    const run = commands[cmd];
    if (!run) throw { kind: "internal", message: `the test's shell has no command ${cmd}` };
    return run((args.request as Record<string, unknown>) ?? {});
  };
  const w = window as unknown as Record<string, unknown>;
  w.__TAURI_INTERNALS__ = {
    invoke,
    transformCallback: (cb: Callback, once = false) => {
      const id = nextId++;
      callbacks.set(id, (data) => {
        if (once) callbacks.delete(id);
        cb(data);
      });
      return id;
    },
    unregisterCallback: (id: number) => callbacks.delete(id),
    convertFileSrc: (path: string) => path,
    metadata: {
      currentWindow: { label: "main" },
      currentWebview: { windowLabel: "main", label: "main" },
    },
  };
  w.__TAURI_EVENT_PLUGIN_INTERNALS__ = {
    unregisterListener: (_event: string, id: number) => callbacks.delete(id),
  };
}
