// Puts the pieces together: model, scene, list, panels, input and the animation loop.

// The panels' styles load with the page; their code follows the first frame (see `start`).
import "./formula/formula.css";
import "./help/guidance.css";
import type { Evaluation, Xy } from "./api";
import * as api from "./api";
import { setText } from "./dom";
import { mountMakeExercise } from "./exercise/make";
import { ExerciseMode } from "./exercise/mode";
import { mountHintsToggle, mountLanguage } from "./help/hints";
import { onLanguage, t } from "./i18n";
import { type Message, msg, wordMessage } from "./i18n/message";
import { mountCanvasKeys, mountShortcuts } from "./input/keyboard";
import { mountPointer } from "./input/pointer";
import { mark, timed } from "./marks";
import { errorText } from "./model/edit";
import { Model } from "./model/project";
import { mountChooser, req } from "./panels/chooser";
import { mountCollapse } from "./panels/collapse";
import { type Controls, mountControls } from "./panels/controls";
import { type Conversions, mountConversions } from "./panels/conversions";
import { type CoordEditor, mountCoordEditor } from "./panels/coords";
import { fmtT, ListView } from "./panels/list";
import { arcReadout } from "./panels/readout";
import { mountSettings, type SettingsPanel } from "./panels/settings";
import { mountToolbar } from "./panels/toolbar";
import { showWeights } from "./panels/weights";
import type { MarksShown } from "./render/features";
import { Scene } from "./render/scene";
import { mountReview } from "./review/review";
import { type FrameSink, Loop } from "./sim/loop";
import { mountTitle } from "./title";

/** Starts the app in `doc`. */
export async function start(doc: Document): Promise<void> {
  const win = doc.defaultView ?? window;
  let kinds: api.KindInfo[];
  mark("start");
  // When the fonts the first frame uses are there (`npm run bench:app` reads it).
  void doc.fonts?.ready.then(() => mark("fonts"));
  // The language first, so that the first frame already speaks it.
  const storage = storageOf(win);
  mountLanguage(doc, storage, win.navigator.language);
  mountHintsToggle(doc, storage);
  mountCollapse(doc, storage);
  try {
    kinds = await api.curveKinds();
    mark("kinds");
  } catch (e) {
    req(doc, "message").textContent = t("msg.kindsFailed", { error: errorText(e) });
    return;
  }
  const model = new Model(
    {
      sampleCurve: api.sampleCurve,
      sampleCurveNow: api.sampleCurveNow,
      stepTs: api.stepTs,
      elevateCurve: api.elevateCurve,
      splitCurve: api.splitCurve,
      convertCurve: api.convertCurve,
      evalCurve: api.evalCurve,
    },
    kinds,
    kinds.some((k) => k.id === "hermite-1") ? "hermite-1" : undefined,
  );
  const ui = new Ui(doc, win, model);
  mountTitle(doc, model);
  // Exercise mode takes the window: the project is no longer what Export would write from it
  // to a file, so the next Export asks where.
  const exercises = new ExerciseMode(
    doc,
    win,
    (message, level) => model.say(message, level),
    () => model.forgetFile(),
  );
  ui.openExercise = (p) => {
    if (p.exercise)
      void exercises.enter(p.exercise).then(() => model.say(msg("msg.opened", { name: p.name })));
  };
  ui.mount();
  exercises.mount();
  mountReview(doc, win, model);
  mountMakeExercise(doc, model, exercises);
  mark("mounted");
  // The formula panel (with its typesetting), the tour and the examples are loaded after the
  // first frame is on screen: start-up is what a student waits for.
  win.requestAnimationFrame(() => {
    win.setTimeout(async () => {
      const { mountGuidance } = await import("./help/guide");
      mountGuidance(doc, win, model, storage, exercises);
      mark("guidance");
      doc.body.dataset.ready = "true";
    }, 0);
    // The core for a drag's re-plots, once start-up is over: compiling it competes with the
    // first frames on a small machine. Until then a drag re-plots through the app's command.
    win.setTimeout(async () => {
      // Where a drag re-plots (`api.sampleCurveNow`), for the end-to-end tests to check.
      doc.body.dataset.liveCore = (await api.loadLiveCore()) ? "page" : "app";
    }, LIVE_CORE_DELAY_MS);
  });
}

/** The margin around the hint and the message in the band above the plane (CSS pixels). */
const BAND_GAP = 6;

/** How long after the first frame the core for live re-plots is loaded. */
const LIVE_CORE_DELAY_MS = 1500;

function storageOf(win: Window): Storage | undefined {
  try {
    return win.localStorage;
  } catch {
    return undefined;
  }
}

/** The view-side state (toggles, cursor, construction) and the wiring. */
class Ui {
  private readonly canvas: HTMLCanvasElement;
  private readonly scene: Scene;
  private readonly list: ListView;
  private readonly loop: Loop;
  private indices = true;
  private construction = false;
  /** The moving frame and osculating circle at the current sample are drawn. */
  private curvature = false;
  private snapGrid = false;
  /** Which marks of the whole curve are drawn (the formula panel's "On the canvas" boxes). */
  private readonly shownMarks: MarksShown = { comb: false, features: false, joins: false };
  /** The core's marks of the samples `marksFor`, and whether they are being asked for. */
  private marks: api.CurveMarks | null = null;
  private marksFor: Float64Array | null = null;
  private marksBusy = false;
  private hovered: number | null = null;
  private evaluation: Evaluation | null = null;
  private evalKey = "";
  private evalBusy = false;
  private refusedUntil = 0;
  private refusedText: Message | null = null;
  private messageTimer: number | undefined;
  private readoutKey = "";
  /** The core's R(j) (`Curve::r_points`) of the samples `rFor`, and whether it is being asked. */
  private rPointsOfCore: Xy[] = [];
  private rFor: Float64Array | null = null;
  private rBusy = false;
  private controls: Controls | null = null;
  private conversions: Conversions | null = null;
  private settings: SettingsPanel | null = null;
  private coords: CoordEditor | null = null;
  /** Opens an exercise file that was opened or dropped (set by `start`). */
  openExercise: ((p: api.OpenedProject) => void) | null = null;

  constructor(
    private readonly doc: Document,
    private readonly win: Window,
    private readonly model: Model,
  ) {
    this.canvas = req(doc, "canvas") as HTMLCanvasElement;
    const m = model;
    this.scene = new Scene(this.canvas, {
      points: () => ({
        kind: m.kind,
        points: m.points,
        used: m.required,
        selected: m.selected,
        hovered: this.hovered,
        indices: this.indices,
        label: (i) => m.label(i),
        rPoints: m.kind.parts.joint !== null ? this.rPoints() : [],
        moving: m.dragging ? m.selected : null,
      }),
      samples: () => ({
        samples: m.samples,
        plotted: m.plotted,
        ofMove: m.samplesOfMove,
        replaced: m.replaced,
        shaped: m.dragging ? m.shaped : null,
      }),
      overlay: () => {
        const c = m.current();
        return {
          current: c && (m.simState !== "done" || this.construction || this.curvature) ? c : null,
          construction: this.construction ? this.evaluation : null,
          frame: this.curvature ? this.evaluation : null,
          marks: this.curveMarks(),
        };
      },
    });
    this.list = new ListView(doc, model, api.sampleLengths);
    const scene = this.scene;
    const list = this.list;
    const app = this;
    const sink: FrameSink = {
      frame: () => {
        timed("frame.live", () => model.flushLive());
        timed("frame.scene", () => scene.frame());
        timed("frame.list", () => list.frame());
        timed("frame.readouts", () => this.readouts());
        if (this.cursorDirty) timed("frame.cursor", () => this.placeCursor());
      },
      get needsFrame() {
        return scene.needsFrame || list.needsFrame || app.cursorDirty || model.liveIsDue;
      },
    };
    this.loop = new Loop(model, sink);
  }

  /**
   * The points where the arcs join (Coons R(j)), as the core computes them for the current
   * samples; asked for once per sampling, one request at a time, the last one kept until then.
   */
  private rPoints(): Xy[] {
    const m = this.model;
    const s = m.samples;
    if (this.rFor === s || this.rBusy) return this.rPointsOfCore;
    this.rFor = s;
    if (m.total === 0) {
      this.rPointsOfCore = [];
      return this.rPointsOfCore;
    }
    this.rBusy = true;
    api
      .evalPoint(m.curve, m.curvePoints, 0, 0, m.curveSettings)
      .then(
        (ev) => {
          if (this.rFor === s) this.rPointsOfCore = ev.rPoints;
        },
        () => {
          if (this.rFor === s) this.rPointsOfCore = [];
        },
      )
      .finally(() => {
        this.rBusy = false;
        this.scene.invalidatePoints();
        this.loop.wake();
      });
    return this.rPointsOfCore;
  }

  /**
   * The comb, extremes and joins of the whole curve, when one of them is switched on: asked for
   * once per sampling like the R points, one request at a time, the last answer drawn until then.
   */
  private curveMarks(): { data: api.CurveMarks; shown: MarksShown } | null {
    const shown = this.shownMarks;
    const m = this.model;
    if (!(shown.comb || shown.features || shown.joins) || !m.complete || m.total === 0) {
      this.marksFor = null;
      this.canvas.dataset.marks = "";
      return null;
    }
    const s = m.samples;
    if (this.marksFor !== s && !this.marksBusy) {
      this.marksFor = s;
      this.marksBusy = true;
      api
        .markCurve(m.curve, m.curvePoints, m.curveSettings)
        .then(
          (marks) => {
            if (this.marksFor === s) this.marks = marks;
          },
          () => {
            if (this.marksFor === s) this.marks = null;
          },
        )
        .finally(() => {
          this.marksBusy = false;
          this.scene.invalidateOverlay();
          this.loop.wake();
        });
    }
    const data = this.marks;
    this.canvas.dataset.marks = data
      ? `${data.extremes.length},${data.inflections.length},${data.cusps.length},${data.joins.length}`
      : "";
    return data && { data, shown };
  }

  mount(): void {
    const { doc, model } = this;
    mountChooser(doc, model);
    const files = mountToolbar(doc, model, (p) => this.openExercise?.(p));
    mountPointer(this.canvas, model, {
      view: this.scene.view,
      snapUnit: () => (this.snapGrid ? 10 : 1),
      cursor: (p, px, py) => this.cursor(p, px, py),
      hover: (i) => {
        if (i === this.hovered) return;
        this.hovered = i;
        this.scene.invalidatePoints();
        this.loop.wake();
      },
    });
    const actions = {
      open: files.open,
      exportCsv: files.exportCsv,
      saveImage: files.saveImage,
      editCoordinates: (i: number) => this.coords?.open(i),
    };
    mountShortcuts(this.win, model, actions);
    mountCanvasKeys(this.canvas, model, actions);
    this.mountControls();
    this.settings = mountSettings(doc, model);
    this.coords = mountCoordEditor(doc, model, () => this.canvas.focus());

    const redrawPoints = () => {
      this.scene.invalidatePoints();
      this.loop.wake();
    };
    model.events.on("project", () => {
      this.refusedUntil = 0;
      redrawPoints();
      this.updateHint();
      this.updateControls();
    });
    model.events.on("drag", () => {
      redrawPoints();
      this.updateHint();
    });
    // The hints' wording follows the last input: a screen that is touched, or a mouse.
    // What the last press was made with, also on body[data-input]: the tour (help/tour.ts)
    // speaks of taps after a touch.
    const inputIs = (touch: boolean) => {
      this.touchInput = touch;
      this.doc.body.dataset.input = touch ? "touch" : "mouse";
    };
    inputIs(this.win.matchMedia?.("(pointer: coarse)").matches ?? false);
    this.canvas.addEventListener("pointerdown", (e) => {
      const touch = e.pointerType === "touch";
      if (touch === this.touchInput) return;
      inputIs(touch);
      this.updateHint();
    });
    model.events.on("selection", () => {
      redrawPoints();
      this.updateControls();
    });
    model.events.on("samples", () => {
      this.scene.invalidateCurve();
      this.scene.invalidatePoints();
      this.scene.invalidateOverlay();
      this.evaluation = null;
      this.evalKey = "";
      this.requestEval();
      // While a point is dragged, the hint says which arcs it moves (see `Model.hint`).
      if (model.dragging) this.updateHint();
      this.loop.wake();
    });
    model.events.on("plotted", () => {
      this.scene.invalidateCurve();
      this.scene.invalidateOverlay();
      this.requestEval();
      this.loop.wake();
    });
    model.events.on("sim", (s) => {
      this.doc.body.dataset.simState = s;
      this.scene.invalidateOverlay();
      this.updateControls();
      this.updateHint();
      this.loop.wake();
    });
    model.events.on("message", (n) => this.message(n.message, n.level));
    model.events.on("refused", (m) => this.refused(m));
    model.events.on("dirty", (d) => {
      api.setDirty(d).catch(() => undefined);
    });

    const wrap = req(doc, "canvas-wrap");
    const fitCanvas = () => this.fitCanvas();
    new ResizeObserver(fitCanvas).observe(wrap);
    // The band above the plane follows the hint's and the message's height.
    const band = new ResizeObserver(() => this.updateBand());
    band.observe(req(doc, "hint"));
    band.observe(req(doc, "message"));
    this.win.addEventListener("resize", fitCanvas);
    this.win.matchMedia("(prefers-color-scheme: dark)").addEventListener("change", () => {
      this.scene.themeChanged();
      this.loop.wake();
    });
    fitCanvas();
    this.doc.body.dataset.simState = model.simState;
    this.updateHint();
    this.updateControls();
    this.cursor(null, 0, 0);
    // The canvas is drawn now, not at the next animation frame: it is there at the first paint.
    this.scene.frame();
  }

  // ---- the canvas and the band above its plane ------------------------------------------------

  /** The height kept free above the plane for the hint and the message (CSS pixels). */
  private band = 0;
  /** The part of it the hint needs, measured while the hint stands in it. */
  private hintBand = 0;

  private fitCanvas(): void {
    const r = req(this.doc, "canvas-wrap").getBoundingClientRect();
    this.canvas.style.width = `${r.width}px`;
    this.canvas.style.height = `${r.height}px`;
    this.scene.resize(r.width, r.height, this.win.devicePixelRatio || 1, this.band);
    this.cursor(...this.lastCursor);
    this.loop.wake();
  }

  /**
   * The hint (while the pointer is elsewhere) and the messages sit in a band above the plane,
   * never on it: the band is as tall as the taller of the two, plus a margin.
   */
  private updateBand(): void {
    const hint = req(this.doc, "hint");
    const message = req(this.doc, "message");
    const need = (el: HTMLElement) => (el.offsetHeight > 0 ? el.offsetHeight + 2 * BAND_GAP : 0);
    // The hint as it stands in the band: by the pointer it is another size, and the plane must
    // not move with the pointer.
    if (hint.classList.contains("away") || hint.offsetHeight === 0) this.hintBand = need(hint);
    const band = Math.max(this.hintBand, need(message));
    if (band === this.band) return;
    this.band = band;
    this.fitCanvas();
  }

  // ---- hint and cursor -----------------------------------------------------------------------

  private lastCursor: [Xy | null, number, number] = [null, 0, 0];
  /** The canvas is used with a finger: the hints speak of taps. */
  private touchInput = false;
  /** The cursor's readout and the hint wait for the next frame to follow the pointer. */
  private cursorDirty = false;

  /**
   * The pointer is at plane point `p` (null: it left the canvas), `px`, `py` in the canvas.
   * The readout follows at the next frame: the pointer can move twice per frame, and each
   * placement makes WebKit lay out the page again.
   */
  private cursor(p: Xy | null, px: number, py: number): void {
    this.lastCursor = [p, px, py];
    this.cursorDirty = true;
    this.loop.wake();
  }

  private placeCursor(): void {
    this.cursorDirty = false;
    const [p, px, py] = this.lastCursor;
    const coords = req(this.doc, "coords");
    const hint = req(this.doc, "hint");
    const wrap = req(this.doc, "canvas-wrap");
    const w = wrap.clientWidth;
    const h = wrap.clientHeight;
    if (p === null) {
      // In the band above the plane, where the plane begins.
      coords.hidden = true;
      if (!hint.classList.contains("away")) hint.classList.add("away");
      place(hint, this.scene.view.sx(0), BAND_GAP, w, h);
      return;
    }
    // Only a change is written: a drag moves the pointer every few milliseconds.
    if (hint.classList.contains("away")) hint.classList.remove("away");
    if (coords.hidden) coords.hidden = false;
    setText(coords, `x ${p[0]}   y ${p[1]}`);
    place(coords, px + 16, py + 16, w, h, px, py);
    place(hint, px + 16, py - 16 - hint.offsetHeight, w, h, px, py);
  }

  private refused(m: Message): void {
    this.refusedText = m;
    this.refusedUntil = performance.now() + 2500;
    this.updateHint();
    this.win.setTimeout(() => this.updateHint(), 2600);
  }

  private updateHint(): void {
    const hint = req(this.doc, "hint");
    const refused = performance.now() < this.refusedUntil;
    const said = refused ? this.refusedText : this.model.hint();
    const shown = said === null ? "" : wordMessage(said, this.touchInput);
    if (hint.textContent === shown && hint.classList.contains("refused") === refused) return;
    hint.textContent = shown;
    hint.classList.toggle("refused", refused);
    hint.classList.toggle("empty", shown === "");
    this.cursor(...this.lastCursor); // its size changed: place it again
  }

  // ---- messages ------------------------------------------------------------------------------

  private message(m: Message, level: "info" | "error"): void {
    const el = req(this.doc, "message");
    el.textContent = wordMessage(m);
    el.className = level === "error" ? "error" : "info";
    this.doc.body.classList.add("has-message");
    if (this.messageTimer !== undefined) this.win.clearTimeout(this.messageTimer);
    this.messageTimer = this.win.setTimeout(
      () => {
        el.textContent = "";
        el.className = "";
        this.doc.body.classList.remove("has-message");
      },
      level === "error" ? 12000 : 6000,
    );
  }

  // ---- controls ------------------------------------------------------------------------------

  private mountControls(): void {
    this.conversions = mountConversions(this.doc, this.model);
    this.controls = mountControls(this.doc, this.model, {
      indices: (v) => {
        this.indices = v;
        this.scene.invalidatePoints();
        this.loop.wake();
      },
      construction: (v) => {
        this.construction = v;
        this.evaluationWanted();
      },
      curvature: (v) => {
        this.curvature = v;
        this.evaluationWanted();
      },
      marks: (which, v) => {
        this.shownMarks[which] = v;
        this.scene.invalidateOverlay();
        this.loop.wake();
      },
      snapGrid: (v) => {
        this.snapGrid = v;
      },
      speed: (pps) => {
        this.loop.speed = pps;
      },
    });
    onLanguage(() => {
      this.readoutKey = "";
      this.readouts();
      this.updateHint();
      this.updateWeights();
    });
  }

  private updateControls(): void {
    this.controls?.update();
    this.conversions?.update();
    this.settings?.update();
  }

  /** t, arc and scrubber readouts; cheap, runs each frame but touches the DOM only on change. */
  private readouts(): void {
    const m = this.model;
    const c = m.current();
    const key = c ? `${c.index}:${m.total}:${m.arcTotal}` : `none:${m.arcTotal}`;
    if (key === this.readoutKey) return;
    this.readoutKey = key;
    req(this.doc, "t-readout").textContent = c ? `t = ${fmtT(c.t)}` : "t = –";
    req(this.doc, "arc-readout").textContent = arcReadout(c ? c.arc : null, m.arcTotal);
    // No sample, no weighted sum: the last one would stay beside "arc –" (after Reset, say).
    if (!c) this.updateWeights();
    const scrub = req(this.doc, "t-scrub") as HTMLInputElement;
    if (c && this.doc.activeElement !== scrub) scrub.value = String(c.t);
  }

  // ---- construction --------------------------------------------------------------------------

  /** The construction or the frame was switched on or off: the evaluation is asked for again. */
  private evaluationWanted(): void {
    this.evaluation = null;
    this.evalKey = "";
    this.requestEval();
    this.scene.invalidateOverlay();
    this.updateWeights();
    this.loop.wake();
  }

  private requestEval(): void {
    if (!(this.construction || this.curvature) || this.evalBusy) return;
    const m = this.model;
    const c = m.current();
    if (!c || !m.complete) return;
    const key = `${m.curve}:${c.arc}:${c.t}:${m.samples.length}:${m.samples[2]}`;
    if (key === this.evalKey) return;
    this.evalBusy = true;
    this.evalKey = key;
    api
      .evalCurve(m.curve, m.curvePoints, c.arc, c.t, m.curveSettings)
      .then((ev) => {
        if (this.evalKey === key) {
          this.evaluation = ev;
          this.scene.invalidateOverlay();
          this.updateWeights();
          this.loop.wake();
        }
      })
      .catch((e) => this.message({ error: e }, "error"))
      .finally(() => {
        this.evalBusy = false;
        this.requestEval(); // finish with the latest
      });
  }

  private updateWeights(): void {
    const c = this.model.current();
    showWeights(
      req(this.doc, "weights"),
      this.construction ? this.evaluation : null,
      c ? { t: fmtT(c.t), arc: c.arc } : null,
      (i) => this.model.label(i),
      this.model.kind.hasVectors,
    );
  }
}

/** Positions a floating label near (x, y), flipped and clamped so it stays inside w × h. */
function place(
  el: HTMLElement,
  x: number,
  y: number,
  w: number,
  h: number,
  cx?: number,
  cy?: number,
): void {
  const ew = el.offsetWidth;
  const eh = el.offsetHeight;
  let left = x;
  let top = y;
  if (cx !== undefined && left + ew > w - 4) left = cx - 16 - ew;
  if (cy !== undefined && top < 4) top = cy + 16 + eh + 4;
  if (cy !== undefined && top + eh > h - 4) top = cy - 16 - eh;
  left = Math.max(4, Math.min(w - ew - 4, left));
  top = Math.max(4, Math.min(h - eh - 4, top));
  el.style.left = `${left}px`;
  el.style.top = `${top}px`;
}
