// Exercise mode: the paper's four tasks (the paper: see README.md) or an exercise file, the
// student's answer on a canvas of its own, and the core's verdict. Leaving it shows the normal canvas again, untouched.
import type { Checked, ExerciseDto, KindInfo, Xy } from "../api";
import * as api from "../api";
import { fmtNumber, onLanguage, t } from "../i18n";
import { type Message, msg } from "../i18n/message";
import { entryKind, entryLabel, kindById } from "../model/kinds";
import { req } from "../panels/chooser";
import { readTheme } from "../render/theme";
import { clampToPlane, snap, View } from "../render/view";
import { drawExercise, type ExerciseFrame, polylineOf } from "./draw";

/** The largest seed the seed field takes (and a task sheet would print). */
export const MAX_SEED = 999_999_999;

/** How close (CSS pixels) a press must be to an answer point to drag it. */
const GRAB_PX = 12;

/** Exercise mode over the stage: its bar, canvas and verdict. */
export class ExerciseMode {
  private ex: ExerciseDto | null = null;
  /** The curve type of `ex`, as the core describes it. */
  private kind: KindInfo | null = null;
  private answer: Xy[] = [];
  private sketch: Xy[] = [];
  private checked: Checked | null = null;
  private answerCurve: Xy[] | null = null;
  private keyCurve: Xy[] = [];
  private rPoints: Xy[] = [];
  private solution = false;
  private dragging: number | "sketch" | null = null;
  private readonly view = new View();
  private readonly canvas: HTMLCanvasElement;
  private readonly section: HTMLElement;
  private busy = false;

  constructor(
    private readonly doc: Document,
    private readonly win: Window,
    private readonly say: (message: Message, level?: "info" | "error") => void,
    /** Called each time exercise mode shows an exercise. */
    private readonly entered: () => void = () => undefined,
  ) {
    this.canvas = req(doc, "exercise-canvas") as HTMLCanvasElement;
    this.section = req(doc, "exercise-mode");
  }

  /** Whether exercise mode is showing. */
  get active(): boolean {
    return !this.section.hidden;
  }

  mount(): void {
    const { doc } = this;
    const on = (id: string, fn: () => void) => req(doc, id).addEventListener("click", fn);
    on("exercise-enter", () => void this.newTask());
    on("ex-new", () => void this.newTask());
    on("ex-open", () => void this.openFile());
    on("ex-check", () => void this.check());
    on("ex-solution", () => {
      this.solution = !this.solution;
      this.update();
    });
    on("ex-clear", () => {
      this.answer = [];
      this.sketch = [];
      this.clearVerdict();
      this.update();
    });
    on("ex-save", () => void this.save());
    on("ex-leave", () => this.leave());
    req(doc, "ex-task").addEventListener("change", () => void this.newTask());
    this.mountPointer();
    new ResizeObserver(() => this.draw()).observe(this.section);
    onLanguage(() => this.update());
  }

  /** Shows exercise mode with `ex`. */
  async enter(ex: ExerciseDto): Promise<void> {
    const samples = await api.sampleCurve(
      ex.curve,
      ex.points,
      [{ step: 0.005 }],
      undefined,
      ex.settings,
    );
    this.kind = kindById(await api.curveKinds(), ex.curve);
    this.ex = ex;
    this.keyCurve = polylineOf(samples);
    // The points where the arcs join, as the core computes them (Coons R(j); none for others).
    this.rPoints =
      this.kind.parts.joint === null
        ? []
        : (await api.evalPoint(ex.curve, ex.points, 0, 0)).rPoints;
    this.answer = [];
    this.sketch = [];
    this.solution = false;
    this.clearVerdict();
    this.section.hidden = false;
    this.doc.body.dataset.exercise = "on";
    this.entered();
    if (ex.task !== null) (req(this.doc, "ex-task") as HTMLSelectElement).value = String(ex.task);
    if (ex.seed !== null) (req(this.doc, "ex-seed") as HTMLInputElement).value = String(ex.seed);
    this.update();
  }

  /** Back to the normal canvas. */
  leave(): void {
    this.section.hidden = true;
    delete this.doc.body.dataset.exercise;
    this.ex = null;
  }

  private async newTask(): Promise<void> {
    const task = Number((req(this.doc, "ex-task") as HTMLSelectElement).value);
    const seedField = req(this.doc, "ex-seed") as HTMLInputElement;
    const seed = Number(seedField.value.trim());
    if (!Number.isInteger(seed) || seed < 0 || seed > MAX_SEED || seedField.value.trim() === "") {
      this.say(msg("ex.seedBad", { max: MAX_SEED }), "error");
      return;
    }
    await this.guard(async () => this.enter(await api.generateExercise(task, seed)));
  }

  private async openFile(): Promise<void> {
    await this.guard(async () => {
      const opened = await api.openExercise();
      if (!opened) return;
      await this.enter(opened.exercise);
      this.say(msg("ex.opened", { name: opened.name }));
    });
  }

  private async save(): Promise<void> {
    const ex = this.ex;
    if (!ex) return;
    await this.guard(async () => {
      const preset = (req(this.doc, "csv-preset") as HTMLSelectElement).value as api.CsvPreset;
      const path = await api.saveExercise(ex, preset);
      if (path) this.say(msg("ex.saved", { path }));
    });
  }

  private async check(): Promise<void> {
    const ex = this.ex;
    if (!ex) return;
    if (ex.sketch ? this.sketch.length < 2 : this.answer.length < ex.hidden.length) {
      this.showVerdict(ex.sketch ? t("ex.noSketch") : t("ex.incomplete", { names: names(ex) }));
      return;
    }
    await this.guard(async () => {
      const checked = await api.checkAnswer(ex, ex.sketch ? this.sketch : this.answer);
      this.checked = checked;
      this.answerCurve =
        checked.curve === null
          ? null
          : polylineOf(
              await api.sampleCurve(
                checked.curve,
                checked.points,
                [{ step: 0.005 }],
                undefined,
                ex.settings,
              ),
            );
      this.update();
    });
  }

  private async guard(what: () => Promise<void>): Promise<void> {
    if (this.busy) return;
    this.busy = true;
    try {
      await what();
    } catch (e) {
      this.say({ error: e }, "error");
    } finally {
      this.busy = false;
    }
  }

  private clearVerdict(): void {
    this.checked = null;
    this.answerCurve = null;
  }

  // ---- text ----------------------------------------------------------------------------------

  private update(): void {
    const ex = this.ex;
    const prompt = req(this.doc, "ex-prompt");
    const progress = req(this.doc, "ex-progress");
    const solution = req(this.doc, "ex-solution");
    solution.textContent = t(this.solution ? "ex.hideSolution" : "ex.solution");
    solution.setAttribute("aria-pressed", String(this.solution));
    if (!ex) return;
    prompt.textContent =
      ex.task !== null
        ? t(`ex.prompt${ex.task}`)
        : ex.sketch
          ? t("ex.promptCustomSketch")
          : t("ex.promptCustom", { names: names(ex) });
    progress.textContent = ex.sketch
      ? ""
      : t("ex.progress", { done: this.answer.length, total: ex.hidden.length });
    const c = this.checked;
    if (c) {
      const v = c.verdict;
      const vars = { max: fmt(v.max), mean: fmt(v.mean), tol: fmt(v.tolerance) };
      this.showVerdict(t(v.pass ? "ex.pass" : "ex.fail", vars), v.pass);
    } else {
      this.showVerdict("");
    }
    this.draw();
  }

  private showVerdict(text: string, pass?: boolean): void {
    const el = req(this.doc, "ex-verdict");
    el.textContent = text;
    if (pass === undefined) delete el.dataset.pass;
    else el.dataset.pass = String(pass);
    if (pass !== undefined && this.checked) {
      el.dataset.max = String(this.checked.verdict.max);
    } else {
      delete el.dataset.max;
    }
  }

  // ---- canvas --------------------------------------------------------------------------------

  private frame(): ExerciseFrame {
    const ex = this.ex;
    const f: ExerciseFrame = {
      given: [],
      givenVectors: [],
      keyCurve: null,
      joints: [],
      answer: [],
      sketch: this.sketch,
      answerCurve: this.answerCurve,
      solution: [],
    };
    const kind = this.kind;
    if (!ex || !kind) return f;
    f.joints = this.rPoints.map((p, j) => ({ p, label: `${kind.parts.joint}(${j})` }));
    const isVector = (i: number) => entryKind(kind, i) === "V";
    const pointOf = (i: number): Xy | undefined => {
      // Where entry i is for the student: the key's when shown, the answer's when placed.
      const h = ex.hidden.indexOf(i);
      return h < 0 ? ex.points[i] : this.answer[h];
    };
    const labelOf = (i: number) => entryLabel(kind, i);
    ex.points.forEach((p, i) => {
      if (ex.hidden.includes(i)) return;
      const from = isVector(i) ? pointOf(i - 1) : undefined;
      if (from) f.givenVectors.push({ from, to: p, label: labelOf(i) });
      else f.given.push({ p, label: labelOf(i) });
    });
    this.answer.forEach((p, h) => {
      const i = ex.hidden[h] as number;
      const from = isVector(i) ? pointOf(i - 1) : undefined;
      f.answer.push(from ? { p, label: labelOf(i), from } : { p, label: labelOf(i) });
    });
    if (this.solution) {
      for (const i of ex.hidden) {
        const p = ex.points[i] as Xy;
        const from = isVector(i) ? ex.points[i - 1] : undefined;
        f.solution.push(from ? { p, label: labelOf(i), from } : { p, label: labelOf(i) });
      }
    }
    f.keyCurve = !ex.sketch || this.solution || this.checked ? this.keyCurve : null;
    return f;
  }

  private draw(): void {
    if (this.section.hidden) return;
    const wrap = this.canvas.parentElement ?? this.section;
    const r = wrap.getBoundingClientRect();
    const dpr = this.win.devicePixelRatio || 1;
    this.canvas.style.width = `${r.width}px`;
    this.canvas.style.height = `${r.height}px`;
    this.canvas.width = Math.max(1, Math.round(r.width * dpr));
    this.canvas.height = Math.max(1, Math.round(r.height * dpr));
    this.view.resize(r.width, r.height, dpr);
    // Where the plane sits, for tests that click on it (as the main canvas does).
    this.canvas.dataset.ox = String(this.view.ox);
    this.canvas.dataset.oy = String(this.view.oy);
    this.canvas.dataset.scale = String(this.view.scale);
    const ctx = this.canvas.getContext("2d");
    if (!ctx) return;
    ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
    drawExercise(ctx, this.view, readTheme(this.doc), this.frame());
  }

  private planeAt(e: PointerEvent): Xy {
    const r = this.canvas.getBoundingClientRect();
    return this.view.toPlane(e.clientX - r.left, e.clientY - r.top);
  }

  private mountPointer(): void {
    const c = this.canvas;
    c.addEventListener("pointerdown", (e) => {
      const ex = this.ex;
      if (!ex || e.button !== 0) return;
      const p = clampToPlane(this.planeAt(e));
      c.setPointerCapture(e.pointerId);
      this.clearVerdict();
      if (ex.sketch) {
        this.sketch = [snap(p, 1)];
        this.dragging = "sketch";
      } else {
        const near = this.nearest(e);
        if (near !== null) this.dragging = near;
        else if (this.answer.length < ex.hidden.length) {
          this.answer.push(snap(p, 1));
          this.dragging = this.answer.length - 1;
        }
      }
      this.update();
    });
    c.addEventListener("pointermove", (e) => {
      if (this.dragging === null) return;
      const p = snap(clampToPlane(this.planeAt(e)), 1);
      if (this.dragging === "sketch") {
        const last = this.sketch[this.sketch.length - 1];
        if (!last || last[0] !== p[0] || last[1] !== p[1]) this.sketch.push(p);
      } else {
        this.answer[this.dragging] = p;
      }
      this.update();
    });
    const end = () => {
      this.dragging = null;
    };
    c.addEventListener("pointerup", end);
    c.addEventListener("pointercancel", end);
  }

  /** The answer point under the pointer, if any. */
  private nearest(e: PointerEvent): number | null {
    const r = this.canvas.getBoundingClientRect();
    const [px, py] = [e.clientX - r.left, e.clientY - r.top];
    let best: number | null = null;
    let bestD = GRAB_PX;
    this.answer.forEach(([x, y], i) => {
      const d = Math.hypot(this.view.sx(x) - px, this.view.sy(y) - py);
      if (d <= bestD) {
        best = i;
        bestD = d;
      }
    });
    return best;
  }
}

/** "V0 V1" */
function names(ex: ExerciseDto): string {
  return ex.asked.join(" ");
}

function fmt(v: number): string {
  return fmtNumber(Math.round(v * 10) / 10);
}
