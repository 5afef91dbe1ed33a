// The project a student works on (curve type, placed points, per-arc sampling) and its simulation.
import type { ArcSampling, Chosen, CurveId, KindInfo, OpenedProject, ProjectDto, Xy } from "../api";
import { type Message, msg } from "../i18n/message";
import type { Backend } from "./backend";
import { midwayEntries, sameXyList } from "./edit";
import { Emitter } from "./emitter";
import { History } from "./history";
import {
  arcCount,
  type EntryKind,
  entriesPerPoint,
  entryKind,
  entryLabel,
  isVariable,
  kindById,
  maxEntries,
  requiredEntries,
  requiredPoints,
  targetFor,
} from "./kinds";
import {
  arcsAfterStepChange,
  continueFrom,
  copyArc,
  fitArcs,
  sampleAt,
  sampleCount,
  spliceArcs,
} from "./sampling";

/** Where the simulation is. */
export type SimState = "idle" | "running" | "paused" | "done";

/** The part of the project that undo/redo restores. */
export interface Snapshot {
  curve: CurveId;
  target: number;
  points: Xy[];
  arcs: ArcSampling[];
}

export type { Message } from "../i18n/message";

/** A message for the user; `level` picks its colour. */
export interface Notice {
  message: Message;
  level: "info" | "error";
}

/** The events views listen to. */
export interface ModelEvents {
  /** Curve type, points or count changed. */
  project: undefined;
  /** A new sample buffer replaced the old one (redraw the curve). */
  samples: undefined;
  /** The number of plotted samples changed. */
  plotted: undefined;
  /** The simulation state changed. */
  sim: SimState;
  /** Something to tell the user. */
  message: Notice;
  /** The selected entry changed. */
  selection: number | null;
  /** Unsaved changes appeared or were saved. */
  dirty: boolean;
  /** The project's file changed (null: it has none). */
  file: Chosen | null;
  /** A drag started (true) or ended and its last re-plot is on screen (false). */
  drag: boolean;
  /** A placement was refused; the payload says why. */
  refused: Message;
}

/** The default Δt of a new simulation. */
export const DEFAULT_STEP = 0.01;
/** The smallest and largest Δt the slider offers. */
export const MIN_STEP = 0.001;
export const MAX_STEP = 0.1;

/** The project and its simulation; independent of how the core is reached. */
export class Model {
  readonly events = new Emitter<ModelEvents>();
  readonly kinds: readonly KindInfo[];

  curve: CurveId;
  /** The chosen number of control points for the n-point kinds. */
  target = 5;
  /** The ordered placed list (Hermite: P0, V0 tip, P1, V1 tip, …). */
  points: Xy[] = [];
  /** The sampling of each arc, as plotted (exported with the project). */
  arcs: ArcSampling[] = [];
  /** The Δt the slider is at. */
  step = DEFAULT_STEP;

  /** Flat [arc, t, x, y] samples of the current curve. */
  samples: Float64Array = new Float64Array(0);
  /** How many of `samples` are plotted. */
  plotted = 0;
  simState: SimState = "idle";
  selected: number | null = null;
  dirty = false;
  /**
   * The file the project belongs to, where Export writes without asking (the backends keep no
   * file of their own). Only a project opened from a file the user chose as theirs, or saved to
   * one, has it: an example, Reset, a submission of the review and exercise mode leave it null,
   * so that the next Export asks where.
   */
  file: Chosen | null = null;
  /** The name the project came under (a file, an example, a submission), for Save As. */
  private origin: string | null = null;

  private readonly history = new History<Snapshot>();
  /** Bumped whenever an in-flight sample request becomes stale. */
  private generation = 0;
  /** True while a Δt change is re-sampling: the simulation waits for it. */
  private resampling = false;
  private dragBefore: Snapshot | null = null;
  private livePending = false;
  /** The entry moved since the live re-plot last asked the core, or "many". */
  private liveMoved: number | "many" | null = null;
  /** How many live moves there were (`moveLive`), so that a drawn curve can say which it shows. */
  moves = 0;
  /** The value of `moves` when the current samples were asked for: they show every move up to it. */
  samplesOfMove = 0;
  private liveInFlight: Promise<void> | null = null;
  /** A drag moved a point since the last re-plot, which `flushLive` makes at the next frame. */
  private liveDue = false;
  /** False once `sampleCurveNow` could not answer during this drag: then each move asks at once. */
  private liveNow = true;
  private stepChain: Promise<void> = Promise.resolve();

  constructor(
    private readonly backend: Backend,
    kinds: readonly KindInfo[],
    curve?: CurveId,
  ) {
    if (kinds.length === 0) throw new Error("The core reported no curve types.");
    this.kinds = kinds;
    this.curve = curve ?? (kinds[0] as KindInfo).id;
  }

  // ---- derived state -------------------------------------------------------------------------

  /** The current curve type's rules. */
  get kind(): KindInfo {
    return kindById(this.kinds, this.curve);
  }

  /** How many entries the curve needs. */
  get required(): number {
    return requiredEntries(this.kind, this.target);
  }

  /** True when every entry the curve needs is placed. */
  get complete(): boolean {
    return this.points.length >= this.required;
  }

  /** The entries the curve is made from (extra ones stay in the list, unused). */
  get curvePoints(): Xy[] {
    return this.points.slice(0, this.required);
  }

  /** The number of arcs of the current curve. */
  get arcTotal(): number {
    return arcCount(this.kind, requiredPoints(this.kind, this.target));
  }

  /** What the next click must place, or null when all is placed. */
  get next(): EntryKind | null {
    return this.complete ? null : entryKind(this.kind, this.points.length);
  }

  /** The number of samples of the current curve. */
  get total(): number {
    return sampleCount(this.samples);
  }

  /** The label of entry `i` (P0, V0, …). */
  label(i: number): string {
    return entryLabel(this.kind, i);
  }

  /** The hint at the cursor: what to place next, or null when all is placed. */
  hint(): Message | null {
    const k = this.kind;
    const n = this.points.length;
    if (this.complete) return null;
    const per = entriesPerPoint(k);
    const idx = Math.floor(n / per);
    const need = requiredPoints(k, this.target);
    if (entryKind(k, n) === "V") return msg("hint.placeV", { i: idx });
    return msg("hint.placeP", { i: idx, k: idx + 1, n: need });
  }

  /** The project as the core needs it for export and images. */
  dto(): ProjectDto {
    return { curve: this.curve, points: this.curvePoints, arcs: this.arcs.map(copyArc) };
  }

  // ---- placing -------------------------------------------------------------------------------

  /** Places the next entry; returns null, or the message saying why the click was refused. */
  place(what: EntryKind, xy: Xy): Message | null {
    const refusal = this.placementRefusal(what);
    if (refusal !== null) {
      this.events.emit("refused", refusal);
      return refusal;
    }
    this.checkpoint();
    this.points.push([xy[0], xy[1]]);
    this.changed();
    if (this.complete) this.startFresh();
    return null;
  }

  private placementRefusal(what: EntryKind): Message | null {
    const k = this.kind;
    if (this.complete) return msg("hint.allPlaced");
    if (this.points.length >= maxEntries(k)) return msg("msg.maxProject", { n: k.maxPoints });
    const next = entryKind(k, this.points.length);
    if (what === next) return null;
    const idx = Math.floor(this.points.length / entriesPerPoint(k));
    if (what === "V" && !k.hasVectors) return msg("hint.noVectors", { kind: k.id });
    if (what === "V") return msg("hint.placePFirst", { i: idx });
    return msg("hint.placeV", { i: idx });
  }

  // ---- curve type and count ------------------------------------------------------------------

  /** Switches the curve type, keeping the placed points; re-plots when enough are placed. */
  setCurve(id: CurveId): void {
    if (id === this.curve) return;
    const k = kindById(this.kinds, id);
    this.checkpoint();
    this.curve = id;
    if (isVariable(k)) this.target = targetFor(k, this.points.length, this.target);
    this.selected = null;
    this.changed();
    this.afterStructureChange(true);
  }

  /** Sets how many points an n-point curve has; returns the message saying why when refused. */
  setTarget(n: number): Message | null {
    const k = this.kind;
    if (!isVariable(k)) return msg("msg.fixedCount", { kind: k.id, n: k.fixedPoints ?? 0 });
    if (!Number.isInteger(n)) return msg("msg.wholeNumber");
    if (n < k.minPoints) return msg("msg.minPoints", { family: k.family, n: k.minPoints });
    if (n > k.maxPoints) return msg("msg.maxPoints", { family: k.family, n: k.maxPoints });
    if (n === this.target) return null;
    this.checkpoint();
    this.target = n;
    this.changed();
    this.afterStructureChange(true);
    return null;
  }

  /** After a change of type or count: plot again, or say how many points are missing. */
  private afterStructureChange(animate: boolean): void {
    const extra = this.points.length - this.required;
    if (extra > 0) {
      const per = entriesPerPoint(this.kind);
      const used = this.required / per;
      this.say(msg("msg.usesFirst", { kind: this.curve, n: used, extra }));
    }
    if (this.complete) {
      if (animate) this.startFresh();
      else void this.replot();
      return;
    }
    this.clearSimulation();
    const missing = this.required - this.points.length;
    if (this.points.length > 0) {
      const kind = this.curve;
      if (missing === 1) this.say(msg("msg.needsOne", { kind }));
      else if (this.kind.hasVectors) this.say(msg("msg.needsPointsVectors", { kind, n: missing }));
      else this.say(msg("msg.needsPoints", { kind, n: missing }));
    }
  }

  // ---- editing -------------------------------------------------------------------------------

  /** Selects entry `i` (or nothing). */
  select(i: number | null): void {
    const s = i !== null && i >= 0 && i < this.points.length ? i : null;
    if (s === this.selected) return;
    this.selected = s;
    this.events.emit("selection", s);
  }

  /** True when a drag's re-plot waits for the next frame (`flushLive`). */
  get liveIsDue(): boolean {
    return this.liveDue;
  }

  /** True while an entry is being dragged. */
  get dragging(): boolean {
    return this.dragBefore !== null;
  }

  /** Starts dragging entry `i`: the whole drag is one undo step. */
  beginMove(i: number): void {
    if (i < 0 || i >= this.points.length) return;
    this.dragBefore = this.snapshot();
    this.liveNow = true;
    this.select(i);
    this.events.emit("drag", true);
  }

  /**
   * Moves entry `i` while dragging. The curve re-plots at the next frame (`flushLive`), in the
   * page when its core has loaded; else the core is asked at once, one request in flight.
   */
  moveLive(i: number, xy: Xy): void {
    const p = this.points[i];
    if (!p || (p[0] === xy[0] && p[1] === xy[1])) return;
    this.points[i] = [xy[0], xy[1]];
    this.moves++;
    this.liveMoved = this.liveMoved === null || this.liveMoved === i ? i : "many";
    this.changed();
    if (this.liveNow) this.liveDue = true;
    else this.requestLive();
  }

  /**
   * Called at the start of each frame: re-plots the dragged curve at once with the page's core
   * (`Backend.sampleCurveNow`), so that the frame draws the curve of the latest move. Pointer
   * events come faster than frames, and only the last one before a frame is seen. Where the
   * page cannot answer, or the curve is not simply re-plotted, the core is asked as always.
   */
  flushLive(): void {
    if (!this.liveDue) return;
    this.liveDue = false;
    const i = this.liveMoved;
    if (typeof i === "number" && !this.liveInFlight && this.canSpliceMoved) {
      const part = this.backend.sampleCurveNow(
        this.curve,
        this.curvePoints,
        this.arcs.map(copyArc),
        i,
      );
      if (part !== null) {
        this.liveMoved = null;
        this.generation++;
        this.resampling = false;
        this.putMoved(this.samples, part, this.moves);
        return;
      }
      this.liveNow = false;
    }
    this.requestLive();
  }

  /** Ends a drag, recording it for undo when something moved. */
  async endMove(): Promise<void> {
    const before = this.dragBefore;
    this.dragBefore = null;
    this.flushLive();
    if (before && !sameXyList(before.points, this.points)) this.history.push(before);
    await this.settleLive();
    if (before) this.events.emit("drag", false);
  }

  /** Moves entry `i` to `xy` as one undoable step (keyboard, typed coordinates). */
  async moveTo(i: number, xy: Xy): Promise<void> {
    const p = this.points[i];
    if (!p || !Number.isFinite(xy[0]) || !Number.isFinite(xy[1])) return;
    if (p[0] === xy[0] && p[1] === xy[1]) return;
    this.checkpoint();
    this.points[i] = [xy[0], xy[1]];
    this.changed();
    if (this.complete) await this.replot();
  }

  /** Deletes entry `i` (Hermite: the point together with its vector). */
  async deleteEntry(i: number): Promise<void> {
    if (i < 0 || i >= this.points.length) return;
    const k = this.kind;
    const per = entriesPerPoint(k);
    const first = Math.floor(i / per) * per;
    this.checkpoint();
    this.points.splice(first, per);
    if (isVariable(k) && this.target > k.minPoints) this.target -= 1;
    this.selected = null;
    this.events.emit("selection", null);
    this.changed();
    this.arcs = fitArcs(this.arcs, this.arcTotal, this.step);
    this.afterStructureChange(false);
  }

  /** Inserts a point (Hermite: with a vector) halfway between entry `i`'s point and the next. */
  async insertAfter(i: number): Promise<Message | null> {
    const k = this.kind;
    if (!isVariable(k)) return msg("msg.insertFixed", { kind: k.id });
    const per = entriesPerPoint(k);
    const p = Math.floor(i / per);
    const a = this.points[p * per];
    const b = this.points[(p + 1) * per];
    if (!a || !b) return msg("msg.insertSelect");
    if (this.points.length + per > maxEntries(k)) return msg("msg.maxProject", { n: k.maxPoints });
    const inserted = midwayEntries(this.points, per, p);
    this.checkpoint();
    this.points.splice((p + 1) * per, 0, ...inserted);
    if (this.points.length > this.required) this.target += 1;
    this.changed();
    this.select((p + 1) * per);
    this.arcs = fitArcs(this.arcs, this.arcTotal, this.step);
    this.afterStructureChange(false);
    return null;
  }

  /** Clears canvas and simulation, at any moment; undoable. The project no longer has a file. */
  reset(): void {
    this.forgetFile();
    this.origin = null;
    if (this.points.length === 0 && this.simState === "idle") return;
    this.checkpoint();
    this.points = [];
    this.arcs = [];
    this.selected = null;
    this.events.emit("selection", null);
    this.changed();
    this.clearSimulation();
  }

  /**
   * Replaces the project with one read from a file, and starts its simulation at once. Its file
   * is the one the backend gave with it (none for an example or a student's submission).
   */
  load(opened: OpenedProject): void {
    this.checkpoint();
    this.setFile(opened.file);
    this.origin = opened.name;
    let curve = opened.curve ?? this.curve;
    const current = kindById(this.kinds, curve);
    if (opened.curve === null && !isVariable(current)) {
      const wanted = requiredEntries(current, this.target);
      if (opened.points.length !== wanted) {
        const n = this.kinds.find((k) => k.family === current.family && isVariable(k));
        if (n) curve = n.id;
      }
    }
    this.curve = curve;
    const k = this.kind;
    // The reader refuses larger files; a file of more points than its own type takes keeps them,
    // so that the core says how many that type takes.
    const most = Math.max(...this.kinds.map(maxEntries));
    this.points = opened.points.slice(0, most).map((p) => [p[0], p[1]] as Xy);
    if (isVariable(k)) this.target = targetFor(k, this.points.length, this.target);
    this.selected = null;
    this.events.emit("selection", null);
    this.changed();
    const replay: ArcSampling[] = opened.replay
      .filter((ts) => ts.length > 0)
      .map((ts) => ({ ts: [...ts] }));
    if (this.complete) {
      this.startWith(fitArcs(replay, this.arcTotal, this.step), false);
    } else {
      this.clearSimulation();
      this.say(msg("msg.tooFew", { name: opened.name, kind: k.id }));
    }
  }

  // ---- undo / redo ---------------------------------------------------------------------------

  /** True when there is something to undo. */
  get canUndo(): boolean {
    return this.history.canUndo;
  }

  /** True when there is something to redo. */
  get canRedo(): boolean {
    return this.history.canRedo;
  }

  /** Goes back one step; the curve re-plots instantly. */
  async undo(): Promise<boolean> {
    const s = this.history.undo(this.snapshot());
    if (!s) return false;
    await this.restore(s);
    return true;
  }

  /** Goes forward one step; the curve re-plots instantly. */
  async redo(): Promise<boolean> {
    const s = this.history.redo(this.snapshot());
    if (!s) return false;
    await this.restore(s);
    return true;
  }

  private snapshot(): Snapshot {
    return {
      curve: this.curve,
      target: this.target,
      points: this.points.map((p) => [p[0], p[1]] as Xy),
      arcs: this.arcs.map(copyArc),
    };
  }

  private checkpoint(): void {
    this.history.push(this.snapshot());
  }

  private async restore(s: Snapshot): Promise<void> {
    this.curve = s.curve;
    this.target = s.target;
    this.points = s.points.map((p) => [p[0], p[1]] as Xy);
    this.arcs = s.arcs.map(copyArc);
    if (this.selected !== null && this.selected >= this.points.length) {
      this.selected = null;
      this.events.emit("selection", null);
    }
    this.changed();
    if (this.complete) await this.replot();
    else this.clearSimulation();
  }

  // ---- simulation ----------------------------------------------------------------------------

  /** Starts a new animated simulation with the slider's Δt on every arc. */
  private startFresh(): void {
    this.startWith(fitArcs([], this.arcTotal, this.step), false);
  }

  /** Samples with `arcs` and starts: animated from the first sample, or all at once. */
  private startWith(arcs: ArcSampling[], instant: boolean): Promise<void> {
    this.arcs = arcs;
    const gen = ++this.generation;
    this.resampling = false;
    return this.fetch(gen).then((ok) => {
      if (!ok) return;
      this.plotted = instant ? this.total : 0;
      this.events.emit("samples", undefined);
      this.setSim(instant || this.total === 0 ? "done" : "running");
    });
  }

  /** Samples the curve as recorded and shows it whole at once (after an edit, undo, …). */
  replot(): Promise<void> {
    if (!this.complete) return Promise.resolve();
    return this.startWith(fitArcs(this.arcs, this.arcTotal, this.step), true);
  }

  /**
   * After only entry `i` moved: asks the core for the arcs it shapes and puts them in place of
   * the old ones (a 200-point Coons curve has 197 arcs; one point shapes four).
   */
  private async replotMoved(i: number): Promise<void> {
    const old = this.samples;
    if (!this.canSpliceMoved) return this.replot();
    const gen = ++this.generation;
    this.resampling = false;
    const ofMove = this.moves;
    let part: Float64Array;
    try {
      part = await this.backend.sampleCurve(
        this.curve,
        this.curvePoints,
        this.arcs.map(copyArc),
        i,
      );
    } catch (e) {
      if (gen !== this.generation) return;
      this.say({ error: e }, "error");
      this.clearSimulation();
      return;
    }
    if (gen !== this.generation) return;
    this.putMoved(old, part, ofMove);
  }

  /** True when a moved entry's arcs can replace the old ones: the whole curve is shown. */
  private get canSpliceMoved(): boolean {
    return this.complete && this.simState === "done" && this.samples.length > 0;
  }

  /** Shows `old` with the arcs of `part` in place, sampled for move number `ofMove`. */
  private putMoved(old: Float64Array, part: Float64Array, ofMove: number): void {
    this.samples = spliceArcs(old, part);
    this.samplesOfMove = ofMove;
    this.plotted = this.total;
    this.events.emit("samples", undefined);
  }

  /** Asks the core for samples; false when the answer is stale or an error (then said). */
  private async fetch(gen: number): Promise<boolean> {
    const ofMove = this.moves;
    try {
      const s = await this.backend.sampleCurve(
        this.curve,
        this.curvePoints,
        this.arcs.map(copyArc),
      );
      if (gen !== this.generation) return false;
      this.samples = s;
      this.samplesOfMove = ofMove;
      return true;
    } catch (e) {
      if (gen !== this.generation) return false;
      this.say({ error: e }, "error");
      this.clearSimulation();
      return false;
    }
  }

  private requestLive(): void {
    if (!this.complete) return;
    this.livePending = true;
    if (this.liveInFlight) return;
    this.liveInFlight = (async () => {
      while (this.livePending) {
        this.livePending = false;
        const moved = this.liveMoved;
        this.liveMoved = null;
        await (typeof moved === "number" ? this.replotMoved(moved) : this.replot());
      }
      this.liveInFlight = null;
    })();
  }

  /** Waits until the latest live re-plot has finished. */
  async settleLive(): Promise<void> {
    while (this.liveInFlight) await this.liveInFlight;
  }

  private clearSimulation(): void {
    this.generation++;
    this.resampling = false;
    this.samples = new Float64Array(0);
    this.plotted = 0;
    this.events.emit("samples", undefined);
    this.setSim("idle");
  }

  private setSim(s: SimState): void {
    if (s === this.simState) return;
    this.simState = s;
    this.events.emit("sim", s);
  }

  /** Plots `n` more samples (called by the animation loop). */
  advance(n: number): void {
    if (this.simState !== "running" || this.resampling || n <= 0) return;
    this.setPlotted(this.plotted + n);
  }

  private setPlotted(n: number): void {
    const v = Math.max(0, Math.min(this.total, Math.floor(n)));
    if (v !== this.plotted) {
      this.plotted = v;
      this.events.emit("plotted", undefined);
    }
    if (this.simState === "running" && v >= this.total) this.setSim("done");
  }

  /** Play/pause: pauses a run, resumes a paused one, plays a finished one again. */
  togglePlay(): void {
    switch (this.simState) {
      case "running":
        this.setSim("paused");
        break;
      case "paused":
        if (this.plotted >= this.total) this.plotted = 0;
        this.setSim("running");
        break;
      case "done":
        this.plotted = 0;
        this.events.emit("plotted", undefined);
        this.setSim("running");
        break;
      case "idle":
        break;
    }
  }

  /** Pauses and moves one sample forward. */
  stepForward(): void {
    if (this.simState === "idle") return;
    this.setSim("paused");
    this.setPlotted(this.plotted + 1);
  }

  /** Pauses and moves one sample back. */
  stepBack(): void {
    if (this.simState === "idle") return;
    this.setSim("paused");
    this.setPlotted(Math.max(1, this.plotted - 1));
  }

  /** The last plotted sample, or null before the first. */
  current(): { arc: number; t: number; x: number; y: number; index: number } | null {
    if (this.plotted <= 0) return null;
    return { ...sampleAt(this.samples, this.plotted - 1), index: this.plotted - 1 };
  }

  /** Moves within the current arc to the last sample with t ≤ `t`; pauses. */
  scrub(t: number): void {
    if (this.simState === "idle" || this.total === 0) return;
    const cur = this.current() ?? { ...sampleAt(this.samples, 0), index: 0 };
    let first = cur.index;
    while (first > 0 && this.samples[(first - 1) * 4] === cur.arc) first--;
    let i = first;
    while (
      i + 1 < this.total &&
      this.samples[(i + 1) * 4] === cur.arc &&
      (this.samples[(i + 1) * 4 + 1] ?? 2) <= t + 1e-12
    )
      i++;
    this.setSim("paused");
    this.setPlotted(i + 1);
  }

  /**
   * Sets Δt. While a simulation runs it takes effect from the next sample (the current arc goes
   * on with step_ts, what is plotted stays); a finished curve is sampled again with it at once.
   */
  setStep(step: number): Promise<void> {
    const s = Math.min(MAX_STEP, Math.max(MIN_STEP, step));
    this.step = s;
    this.stepChain = this.stepChain.then(() => this.applyStep(s));
    return this.stepChain;
  }

  private async applyStep(step: number): Promise<void> {
    if (step !== this.step) return; // a later change is queued
    if (this.simState === "idle") return;
    if (this.simState === "done") {
      this.arcs = fitArcs([], this.arcTotal, step);
      this.markDirty();
      await this.startWith(this.arcs, true);
      return;
    }
    const gen = this.generation;
    this.resampling = true;
    try {
      const from = continueFrom(this.samples, this.plotted);
      const tail = from === null ? null : await this.backend.stepTs(from, step);
      if (gen !== this.generation) return;
      const arcs = arcsAfterStepChange(this.arcs, this.samples, this.plotted, step, tail);
      this.arcs = fitArcs(arcs, this.arcTotal, step);
      this.markDirty();
      const ok = await this.fetch(gen);
      if (ok) this.events.emit("samples", undefined);
    } catch (e) {
      this.say({ error: e }, "error");
    } finally {
      if (gen === this.generation) this.resampling = false;
    }
  }

  // ---- bookkeeping ---------------------------------------------------------------------------

  /** Marks the project saved (after an export, to `file`, its file from now on). */
  markSaved(file?: Chosen): void {
    if (file) {
      this.setFile(file);
      this.origin = file.name;
    }
    if (!this.dirty) return;
    this.dirty = false;
    this.events.emit("dirty", false);
  }

  /** The project no longer belongs to a file (exercise mode took the window): Export asks. */
  forgetFile(): void {
    this.setFile(null);
  }

  /** The name Save As suggests: the project's file, else the name it came under. */
  get suggestedName(): string {
    return this.file?.name ?? this.origin ?? "curve.csv";
  }

  private setFile(file: Chosen | null): void {
    if (file === this.file) return;
    this.file = file;
    this.events.emit("file", file);
  }

  private markDirty(): void {
    if (this.dirty) return;
    this.dirty = true;
    this.events.emit("dirty", true);
  }

  private changed(): void {
    this.markDirty();
    this.events.emit("project", undefined);
  }

  /** Tells the user something. */
  say(message: Message, level: Notice["level"] = "info"): void {
    this.events.emit("message", { message, level });
  }
}
