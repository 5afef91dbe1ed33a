// Re-plotting: asking the core for the samples of the curve (each answer tagged with a generation,
// so that a stale one is dropped), the live re-plot of a drag, and the splice of a moved point's
// arcs into the curve, which says which samples it replaced so that the painter redraws only those.
import type { ArcSampling, Xy } from "../api";
import type { Backend } from "./backend";
import { sameXyList } from "./edit";
import type { Editing } from "./editing";
import type { Emitter } from "./emitter";
import type { ModelEvents, Snapshot } from "./events";
import type { Playback } from "./playback";
import {
  type ArcSpan,
  arcSpan,
  copyArc,
  fitArcs,
  type Replaced,
  sampleCount,
  splice,
} from "./sampling";

/** The samples of the curve, and how they are brought up to date after each edit. */
export class Replot {
  /** Flat [arc, t, x, y] samples of the current curve. */
  samples: Float64Array = new Float64Array(0);
  /** How `samples` came from the buffer before them, when only part of it changed; else null. */
  replaced: Replaced | null = null;
  /**
   * The arcs the last moved entry shapes, first to last (the core's answer for it), while the
   * samples are its splice; null after any other re-plot. What the canvas lights during a drag.
   */
  shaped: ArcSpan | null = null;
  /** How many live moves there were (`moveLive`), so that a drawn curve can say which it shows. */
  moves = 0;
  /** The value of `moves` when the current samples were asked for: they show every move up to it. */
  samplesOfMove = 0;
  /** Bumped whenever an in-flight sample request becomes stale. */
  generation = 0;
  /** Playback, set once it exists. */
  play!: Playback;
  private dragBefore: Snapshot | null = null;
  private livePending = false;
  /** The entry moved since the live re-plot last asked the core, or "many". */
  private liveMoved: number | "many" | null = null;
  private liveInFlight: Promise<void> | null = null;
  /** A drag moved a point since the last re-plot, which `flushLive` makes at the next frame. */
  private liveDue = false;
  /** False once `sampleCurveNow` could not answer during this drag: then each move asks at once. */
  private liveNow = true;

  constructor(
    private readonly backend: Backend,
    private readonly edit: Editing,
    private readonly events: Emitter<ModelEvents>,
  ) {}

  /** The number of samples of the current curve. */
  get total(): number {
    return sampleCount(this.samples);
  }

  /** Makes every request in flight stale; returns the new generation. */
  private nextGeneration(): number {
    this.play.stepSettled();
    return ++this.generation;
  }

  // ---- the whole curve -----------------------------------------------------------------------

  /** Starts a new animated simulation with the slider's Δt on every arc. */
  startFresh(): void {
    void this.startWith(fitArcs([], this.edit.arcTotal, this.play.fill), false);
  }

  /** Samples with `arcs` and starts: animated from the first sample, or all at once. */
  startWith(arcs: ArcSampling[], instant: boolean): Promise<void> {
    this.edit.arcs = arcs;
    const gen = this.nextGeneration();
    return this.fetch(gen).then((ok) => {
      if (ok) this.play.show(instant);
    });
  }

  /** Samples the curve as recorded and shows it whole at once (after an edit, undo, …). */
  replot(): Promise<void> {
    if (!this.edit.complete) return Promise.resolve();
    return this.startWith(fitArcs(this.edit.arcs, this.edit.arcTotal, this.play.fill), true);
  }

  /**
   * Asks the core for samples of the whole curve; false when the answer is stale or an error
   * (then said). `kept`: the new samples keep the first `kept` of the old ones (a Δt change).
   */
  async fetch(gen: number, kept = 0): Promise<boolean> {
    const ofMove = this.moves;
    const base = this.samples;
    try {
      const s = await this.backend.sampleCurve(
        this.edit.curve,
        this.edit.curvePoints,
        this.edit.arcs.map(copyArc),
        undefined,
        this.edit.curveSettings,
      );
      if (gen !== this.generation) return false;
      this.samples = s;
      this.replaced = kept > 0 ? { base, from: kept, to: sampleCount(base) } : null;
      this.shaped = null;
      this.samplesOfMove = ofMove;
      return true;
    } catch (e) {
      if (gen !== this.generation) return false;
      this.edit.say({ error: e }, "error");
      this.clear();
      return false;
    }
  }

  /** Drops the samples and the simulation. */
  clear(): void {
    this.nextGeneration();
    this.samples = new Float64Array(0);
    this.replaced = null;
    this.shaped = null;
    this.play.idle();
  }

  // ---- the live drag -------------------------------------------------------------------------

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
    if (i < 0 || i >= this.edit.points.length) return;
    this.dragBefore = this.edit.snapshot();
    this.shaped = null;
    this.liveNow = true;
    this.edit.select(i);
    this.events.emit("drag", true);
  }

  /**
   * Moves entry `i` while dragging. The curve re-plots at the next frame (`flushLive`), in the
   * page when its core has loaded; else the core is asked at once, one request in flight.
   */
  moveLive(i: number, xy: Xy): void {
    const p = this.edit.points[i];
    if (!p || (p[0] === xy[0] && p[1] === xy[1])) return;
    this.moves++;
    this.liveMoved = this.liveMoved === null || this.liveMoved === i ? i : "many";
    this.edit.setPoint(i, xy);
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
        this.edit.curve,
        this.edit.curvePoints,
        this.edit.arcs.map(copyArc),
        i,
        this.edit.curveSettings,
      );
      if (part !== null) {
        this.liveMoved = null;
        this.nextGeneration();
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
    if (before && !sameXyList(before.points, this.edit.points)) this.edit.record(before);
    await this.settleLive();
    if (before) this.events.emit("drag", false);
  }

  /** Waits until the latest live re-plot has finished. */
  async settleLive(): Promise<void> {
    while (this.liveInFlight) await this.liveInFlight;
  }

  private requestLive(): void {
    if (!this.edit.complete) return;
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

  // ---- the splice ----------------------------------------------------------------------------

  /**
   * After only entry `i` moved: asks the core for the arcs it shapes and puts them in place of
   * the old ones (a 200-point Coons curve has 197 arcs; one point shapes four).
   */
  private async replotMoved(i: number): Promise<void> {
    const old = this.samples;
    if (!this.canSpliceMoved) return this.replot();
    const gen = this.nextGeneration();
    const ofMove = this.moves;
    let part: Float64Array;
    try {
      part = await this.backend.sampleCurve(
        this.edit.curve,
        this.edit.curvePoints,
        this.edit.arcs.map(copyArc),
        i,
        this.edit.curveSettings,
      );
    } catch (e) {
      if (gen !== this.generation) return;
      this.edit.say({ error: e }, "error");
      this.clear();
      return;
    }
    if (gen !== this.generation) return;
    this.putMoved(old, part, ofMove);
  }

  /** True when a moved entry's arcs can replace the old ones: the whole curve is shown. */
  private get canSpliceMoved(): boolean {
    return this.edit.complete && this.play.simState === "done" && this.samples.length > 0;
  }

  /** Shows `old` with the arcs of `part` in place, sampled for move number `ofMove`. */
  private putMoved(old: Float64Array, part: Float64Array, ofMove: number): void {
    const s = splice(old, part);
    this.samples = s.samples;
    this.replaced = s.replaced;
    this.shaped = arcSpan(part);
    this.samplesOfMove = ofMove;
    this.play.showAll();
  }
}
