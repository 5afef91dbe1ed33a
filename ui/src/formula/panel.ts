// The formula panel (F): the general form, the same formula with the numbers at t, the basis plot.
import type { CurveId, CurveSettings, Evaluation, Profile, Xy } from "../api";
import { decimalComma, fmtNumber, language, type MessageKey, t as tr } from "../i18n";
import { timed } from "../marks";
import { BasisSampler, type Evaluate } from "./basis";
import { showJoins } from "./joins";
import { setMath, setSubscriptedText } from "./math";
import { drawBasis, type PlotTheme, plotCache } from "./plot";
import { drawProfile } from "./profile";
import {
  arcRangeTex,
  basisNames,
  familyOf,
  generalLinesTex,
  hasArcIndex,
  type NumberStyle,
  substitutedTex,
} from "./tex";

/** What the panel reads of the project (the Model satisfies it). */
export interface FormulaSource {
  readonly curve: CurveId;
  readonly complete: boolean;
  readonly curvePoints: Xy[];
  /** The settings besides the points the kind reads (α, τ), if it has any. */
  readonly curveSettings?: CurveSettings | undefined;
  /** How many entries the curve takes: for Bézier-n, the chosen n + 1 points, placed or not. */
  readonly required: number;
  readonly arcTotal: number;
  /** True while a point is dragged: the panel waits for the release (it would only flicker). */
  readonly dragging?: boolean;
  /** "running" while the simulation plays: the live numbers then follow a few times a second. */
  readonly simState?: string;
  current(): { arc: number; t: number } | null;
}

/** The number style of the current language. */
export function numberStyle(): NumberStyle {
  const lang = language();
  return { num: (x) => fmtNumber(x, 4, lang), comma: decimalComma(lang) };
}

/** Asks the core for the speed and curvature of every arc (`api.profileCurve`). */
export type ProfileOf = (
  curve: CurveId,
  points: Xy[],
  settings?: CurveSettings,
) => Promise<Profile>;

/** How often the live numbers follow a playing simulation. */
const RUNNING_UPDATE_MS = 250;

/** Keeps the formula panel in step with the project and the current t. */
export class FormulaPanel {
  private readonly general: HTMLElement;
  private readonly degreeNote: HTMLElement;
  private readonly liveLabel: HTMLElement;
  private readonly live: HTMLElement;
  /** How long the curve is up to the current point, and in all. */
  private readonly lengthNote: HTMLElement;
  /** How the curve bends at the current point: κ and the osculating circle. */
  private readonly curvatureNote: HTMLElement;
  private readonly plot: HTMLCanvasElement;
  private readonly about: HTMLElement;
  private readonly sampler: BasisSampler;
  private shownCurve = "";
  private evalKey = "";
  private busy = false;
  private evaluation: { key: string; ev: Evaluation; arc: number; t: number } | null = null;
  private table: { key: string; rows: number[][] } | null = null;
  private readonly plotCache = plotCache();
  private lastUpdate = Number.NEGATIVE_INFINITY;
  private timer: ReturnType<typeof setTimeout> | undefined;
  private plotted = "";
  private readonly profilePlot: HTMLCanvasElement | null;
  /** The speed and curvature of the curve `key`, once the core has answered. */
  private profile: { key: string; profile: Profile | null } | null = null;
  private profileBusy = false;

  constructor(
    private readonly doc: Document,
    private readonly src: FormulaSource,
    private readonly evaluate: Evaluate,
    private readonly profileOf?: ProfileOf,
  ) {
    const get = (id: string) => {
      const el = doc.getElementById(id);
      if (!el) throw new Error(`the page has no #${id}`);
      return el;
    };
    this.general = get("formula-general");
    this.degreeNote = get("formula-degree");
    this.liveLabel = get("formula-live-label");
    this.live = get("formula-live");
    this.lengthNote = get("formula-length");
    this.curvatureNote = get("formula-curvature");
    this.plot = get("basis-plot") as HTMLCanvasElement;
    this.about = get("formula-about");
    this.sampler = new BasisSampler(evaluate);
    this.profilePlot = doc.getElementById("profile-plot") as HTMLCanvasElement | null;
  }

  /** Redraws everything (after a language change). */
  relabel(): void {
    this.shownCurve = "";
    this.plotted = "";
    this.evalKey = "";
    this.profile = this.profile && { ...this.profile, key: "" };
    this.update();
  }

  /** Brings the panel up to date; cheap when nothing changed. */
  update(): void {
    const s = this.src;
    if (s.dragging) return;
    // While the simulation plays fast, typesetting every sample would cost more than a frame
    // and nobody can read numbers that change 60 times a second: a few updates a second.
    if (s.simState === "running") {
      const wait = this.lastUpdate + RUNNING_UPDATE_MS - performance.now();
      if (wait > 0) {
        if (this.timer === undefined)
          this.timer = setTimeout(() => {
            this.timer = undefined;
            this.update();
          }, wait);
        return;
      }
    }
    this.lastUpdate = performance.now();
    const settings = s.curveSettings ? JSON.stringify(s.curveSettings) : "";
    const shapeKey = `${s.curve}:${s.curvePoints.length}:${s.required}:${s.arcTotal}:${settings}`;
    if (shapeKey !== this.shownCurve) {
      this.shownCurve = shapeKey;
      this.showGeneral();
    }
    const c = s.complete ? s.current() : null;
    if (!c) {
      this.evaluation = null;
      this.evalKey = "";
      this.live.replaceChildren();
      delete this.live.dataset.x;
      delete this.live.dataset.y;
      this.liveLabel.textContent = tr("formula.none");
      this.lengthNote.textContent = "";
      this.curvatureNote.textContent = "";
      this.fetchTable();
      this.drawPlot(null);
      this.showProfile(null, null);
      return;
    }
    const pointsKey = s.curvePoints.map((p) => p.join(",")).join(";");
    const key = `${shapeKey}:${c.arc}:${c.t}:${pointsKey}`;
    if (key !== this.evalKey) this.fetch(key, c.arc, c.t);
    this.fetchTable();
    this.showProfile(`${shapeKey}:${pointsKey}`, c);
  }

  /** The speed and curvature plot of curve `key` (null: none) with its marker at `at`. */
  private showProfile(key: string | null, at: { arc: number; t: number } | null): void {
    const plot = this.profilePlot;
    const cap = this.doc.getElementById("profile-caption");
    if (!plot || !this.profileOf) return;
    const shown = key !== null && this.profile?.key === key ? this.profile.profile : null;
    plot.hidden = shown === null;
    if (cap) cap.textContent = shown ? tr("formula.profile") : "";
    const joins = this.doc.getElementById("formula-joins");
    const joinsKey = shown ? `${key}:${language()}` : "";
    if (joins && joins.dataset.shownFor !== joinsKey) {
      joins.dataset.shownFor = joinsKey;
      showJoins(joins, shown?.joins ?? []);
    }
    if (shown) {
      plot.setAttribute("aria-label", tr("formula.profileLabel"));
      try {
        drawProfile(
          plot,
          shown,
          at,
          { speed: tr("formula.profile.speed"), curvature: tr("formula.profile.curvature") },
          this.plotTheme(),
        );
      } catch {
        // a canvas without a 2D context (tests): nothing to draw
      }
    }
    if (key === null || this.profile?.key === key || this.profileBusy) return;
    // One request at a time; its answer asks again if the curve changed meanwhile.
    this.profileBusy = true;
    const s = this.src;
    this.profileOf(s.curve, s.curvePoints, s.curveSettings)
      .then((profile) => {
        this.profile = { key, profile };
      })
      .catch(() => {
        this.profile = { key, profile: null };
      })
      .finally(() => {
        this.profileBusy = false;
        this.update();
      });
  }

  private plotTheme(): PlotTheme {
    const cs = this.doc.defaultView?.getComputedStyle(this.doc.documentElement);
    const v = (n: string, d: string) => cs?.getPropertyValue(n).trim() || d;
    return {
      text: v("--muted", "#57606a"),
      grid: v("--border", "#d0d7de"),
      marker: v("--text", "#1f2328"),
    };
  }

  private showGeneral(): void {
    const s = this.src;
    const range = arcRangeTex(s.curve, s.arcTotal);
    setMath(this.general, generalLinesTex(s.curve));
    const rangeEl = this.doc.getElementById("formula-range");
    if (rangeEl) {
      rangeEl.replaceChildren();
      if (range) setMath(rangeEl, range, false);
    }
    const f = familyOf(s.curve);
    if (s.curve === "hermite-1" || s.curve === "coons-4" || (f === "bezier" && this.degree() < 1))
      this.degreeNote.replaceChildren();
    else {
      // Each family's note is its own catalog text (formula.degree.<family>), with the numbers
      // any of them may name.
      const degree = Math.max(this.degree(), 1);
      const args = { arcs: s.arcTotal, degree, count: this.degree() + 1 };
      setSubscriptedText(this.degreeNote, tr(`formula.degree.${f}` as MessageKey, args));
    }
    setSubscriptedText(this.about, tr(`about.${f}` as MessageKey));
    this.plot.setAttribute("aria-label", tr("formula.plotLabel"));
    const cap = this.doc.getElementById("basis-caption");
    if (cap) cap.textContent = tr("formula.basis");
    this.table = null;
  }

  private fetch(key: string, arc: number, t: number): void {
    if (this.busy) return; // the answer's handler asks again with the latest
    this.busy = true;
    this.evalKey = key;
    const s = this.src;
    this.evaluate(s.curve, s.curvePoints, arc, t, s.curveSettings)
      .then((ev) => {
        if (this.evalKey !== key) return;
        this.evaluation = { key, ev, arc, t };
        timed("formula.live", () => this.showLive());
      })
      .catch(() => {
        // No numbers for a state the core refused, and no new request for it until it changes:
        // asking again at once would repeat the refusal without end.
        if (this.evalKey !== key) return;
        this.evaluation = null;
        this.live.replaceChildren();
        this.liveLabel.textContent = "";
        this.lengthNote.textContent = "";
        this.curvatureNote.textContent = "";
      })
      .finally(() => {
        this.busy = false;
        this.update();
      });
  }

  /**
   * The Bézier degree the note and the plot show: fixed for bezier-1..3, else the chosen n (the
   * points the curve takes − 1), as the chooser says it, however many are placed yet.
   */
  private degree(): number {
    const c = this.src.curve;
    const fixed = Number(c.split("-")[1]);
    return c.startsWith("bezier") && Number.isInteger(fixed) ? fixed : this.src.required - 1;
  }

  private fetchTable(): void {
    const s = this.src;
    const key = BasisSampler.key(s.curve, this.degree() + 1, s.curveSettings);
    if (this.table?.key === key) {
      this.drawPlot(this.evaluation?.t ?? null);
      return;
    }
    const pending = this.sampler.tableFor(s.curve, this.degree(), s.curveSettings);
    this.plot.hidden = pending === null;
    pending
      ?.then((rows) => {
        if (BasisSampler.key(this.src.curve, this.degree() + 1, this.src.curveSettings) !== key)
          return;
        this.table = { key, rows };
        this.drawPlot(this.evaluation?.t ?? null);
      })
      .catch(() => undefined);
  }

  private showLive(): void {
    const e = this.evaluation;
    if (!e) return;
    const st = numberStyle();
    // Arcs are counted from 0, as j is; a curve of one arc has no j in its formula.
    const t = fmtNumber(e.t, 4);
    this.liveLabel.textContent = hasArcIndex(this.src.curve)
      ? tr("formula.at", { t, j: e.arc })
      : tr("formula.atOne", { t });
    setMath(this.live, substitutedTex(this.src.curve, e.arc, e.t, e.ev, st));
    this.live.dataset.x = String(e.ev.point[0]);
    this.live.dataset.y = String(e.ev.point[1]);
    this.live.dataset.t = String(e.t);
    this.lengthNote.textContent = tr("formula.length", {
      s: fmtNumber(e.ev.length, 1),
      total: fmtNumber(e.ev.totalLength, 1),
    });
    this.lengthNote.dataset.length = String(e.ev.length);
    this.curvatureNote.textContent = curvatureText(e.ev);
    this.curvatureNote.dataset.curvature = e.ev.frame ? String(e.ev.frame.curvature) : "";
    this.drawPlot(e.t);
  }

  private drawPlot(t: number | null): void {
    if (!this.table) return;
    const dpr = this.doc.defaultView?.devicePixelRatio || 1;
    const shown = `${this.table.key}:${t}:${this.plot.clientWidth}x${this.plot.clientHeight}@${dpr}`;
    if (shown === this.plotted && this.plotCache.table === this.table.rows) return;
    this.plotted = shown;
    const s = this.src;
    const names = basisNames(s.curve, Math.max(this.degree(), 1)).map((n) =>
      n.replace(/[{}]/g, "").replace("(t)", "").replace("_", ""),
    );
    try {
      drawBasis(
        this.plot,
        this.table.rows,
        familyOf(s.curve),
        names,
        t,
        this.plotTheme(),
        this.plotCache,
      );
    } catch {
      // a canvas without a 2D context (tests): nothing to draw
    }
  }
}

/** What the curvature line says of `ev`: κ with the way the curve turns and its osculating circle. */
export function curvatureText(ev: Evaluation): string {
  const f = ev.frame;
  if (!f) return tr("formula.stopped");
  if (f.radius === null || f.centre === null) return tr("formula.straight");
  const sep = decimalComma() ? "; " : ", ";
  // κ is small in canvas units (1/r, r in the hundreds): significant digits, not decimals.
  return tr("formula.curvature", {
    k: fmtNumber(Number(f.curvature.toPrecision(4)), 8),
    turn: tr(f.curvature > 0 ? "formula.turn.left" : "formula.turn.right"),
    r: fmtNumber(f.radius, 1),
    centre: `(${fmtNumber(f.centre[0], 1)}${sep}${fmtNumber(f.centre[1], 1)})`,
  });
}
