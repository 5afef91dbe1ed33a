// Playback: the simulation that plots the samples one by one, its play/pause/step controls, the
// scrubber, and Δt: a change queues behind the one before it and takes effect from the next sample.

import type { ArcSampling } from "../api";
import type { Backend } from "./backend";
import type { Editing } from "./editing";
import type { Emitter } from "./emitter";
import type { ModelEvents, SimState } from "./events";
import type { Replot } from "./replot";
import { arcsAfterStepChange, continueFrom, fitArcs, sampleAt, uniformArc } from "./sampling";

/** The default Δt of a new simulation. */
export const DEFAULT_STEP = 0.01;
/** The smallest and largest Δt the slider offers. */
export const MIN_STEP = 0.001;
export const MAX_STEP = 0.1;

/** The simulation of the current samples. */
export class Playback {
  /** The Δt the slider is at. */
  step = DEFAULT_STEP;
  /** True when the samples are spaced evenly along the length (as many as Δt gives), not in t. */
  byLength = false;
  /** How many of the samples are plotted. */
  plotted = 0;
  simState: SimState = "idle";
  /** True while a Δt change is re-sampling: the simulation waits for it. */
  private resampling = false;
  private stepChain: Promise<void> = Promise.resolve();

  constructor(
    private readonly backend: Backend,
    private readonly edit: Editing,
    private readonly plot: Replot,
    private readonly events: Emitter<ModelEvents>,
  ) {}

  private get total(): number {
    return this.plot.total;
  }

  /** How a new arc is sampled: the slider's Δt, in t or along the length. */
  get fill(): ArcSampling {
    return uniformArc(this.step, this.byLength);
  }

  /** New samples arrived: animated from the first sample, or all at once. */
  show(instant: boolean): void {
    this.plotted = instant ? this.total : 0;
    this.events.emit("samples", undefined);
    this.setSim(instant || this.total === 0 ? "done" : "running");
  }

  /** Spliced samples arrived while the whole curve is shown: it stays whole. */
  showAll(): void {
    this.plotted = this.total;
    this.events.emit("samples", undefined);
  }

  /** The samples are gone: nothing to play. */
  idle(): void {
    this.plotted = 0;
    this.events.emit("samples", undefined);
    this.setSim("idle");
  }

  /** A newer request made the running Δt change stale: the simulation no longer waits for it. */
  stepSettled(): void {
    this.resampling = false;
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
    return { ...sampleAt(this.plot.samples, this.plotted - 1), index: this.plotted - 1 };
  }

  /** Moves within the current arc to the last sample with t ≤ `t`; pauses. */
  scrub(t: number): void {
    if (this.simState === "idle" || this.total === 0) return;
    const samples = this.plot.samples;
    const cur = this.current() ?? { ...sampleAt(samples, 0), index: 0 };
    let first = cur.index;
    while (first > 0 && samples[(first - 1) * 4] === cur.arc) first--;
    let i = first;
    while (
      i + 1 < this.total &&
      samples[(i + 1) * 4] === cur.arc &&
      (samples[(i + 1) * 4 + 1] ?? 2) <= t + 1e-12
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

  /**
   * Spaces the samples evenly along the length (`byLength`) or in t, as many as Δt gives either
   * way: every arc is sampled again at once and as many samples stay plotted, so the same dots
   * move to their new places.
   */
  setSpacing(byLength: boolean): Promise<void> {
    this.byLength = byLength;
    this.stepChain = this.stepChain.then(() => this.applySpacing(byLength));
    return this.stepChain;
  }

  private async applySpacing(byLength: boolean): Promise<void> {
    if (byLength !== this.byLength || this.simState === "idle") return;
    const edit = this.edit;
    edit.arcs = fitArcs([], edit.arcTotal, this.fill);
    edit.markDirty();
    if (this.simState === "done") {
      await this.plot.startWith(edit.arcs, true);
      return;
    }
    const gen = this.plot.generation;
    this.resampling = true;
    try {
      // Every sample moves (none is kept), and as many stay plotted.
      const ok = await this.plot.fetch(gen);
      if (!ok) return;
      this.plotted = Math.min(this.plotted, this.total);
      this.events.emit("samples", undefined);
    } catch (e) {
      edit.say({ error: e }, "error");
    } finally {
      if (gen === this.plot.generation) this.resampling = false;
    }
  }

  private async applyStep(step: number): Promise<void> {
    if (step !== this.step) return; // a later change is queued
    if (this.simState === "idle") return;
    const edit = this.edit;
    if (this.simState === "done") {
      edit.arcs = fitArcs([], edit.arcTotal, this.fill);
      edit.markDirty();
      await this.plot.startWith(edit.arcs, true);
      return;
    }
    const gen = this.plot.generation;
    this.resampling = true;
    try {
      const samples = this.plot.samples;
      // Spaced along the length, the current arc finishes with the spacing it has.
      const from = this.byLength ? null : continueFrom(samples, this.plotted);
      const tail = from === null ? null : await this.backend.stepTs(from, step);
      if (gen !== this.plot.generation) return;
      const arcs = arcsAfterStepChange(edit.arcs, samples, this.plotted, this.fill, tail);
      edit.arcs = fitArcs(arcs, edit.arcTotal, this.fill);
      edit.markDirty();
      const ok = await this.plot.fetch(gen, this.plotted);
      if (ok) this.events.emit("samples", undefined);
    } catch (e) {
      edit.say({ error: e }, "error");
    } finally {
      if (gen === this.plot.generation) this.resampling = false;
    }
  }
}
