// The project a student works on, as the app sees it: one façade over its three parts, editing
// and undo (`editing.ts`), re-plotting (`replot.ts`) and playback (`playback.ts`).
import type {
  Chosen,
  CurveId,
  CurveSettings,
  KindInfo,
  OpenedProject,
  ProjectDto,
  Setting,
  Xy,
} from "../api";
import { type Message, msg } from "../i18n/message";
import type { Backend } from "./backend";
import { Editing, type Plotting } from "./editing";
import { Emitter } from "./emitter";
import type { ModelEvents, Notice, SimState } from "./events";
import type { EntryKind } from "./kinds";
import { Playback } from "./playback";
import { Replot } from "./replot";
import type { ArcSpan, Replaced } from "./sampling";

export type { Message } from "../i18n/message";
export type { ModelEvents, Notice, SimState, Snapshot } from "./events";
export { DEFAULT_STEP, MAX_STEP, MIN_STEP } from "./playback";

/** The project and its simulation; independent of how the core is reached. */
export class Model {
  readonly events = new Emitter<ModelEvents>();
  private readonly edit: Editing;
  private readonly plot: Replot;
  private readonly play: Playback;

  constructor(
    private readonly backend: Backend,
    kinds: readonly KindInfo[],
    curve?: CurveId,
  ) {
    this.edit = new Editing(kinds, this.events, curve);
    this.plot = new Replot(backend, this.edit, this.events);
    this.play = new Playback(backend, this.edit, this.plot, this.events);
    this.plot.play = this.play;
    const play = this.play;
    const plot = this.plot;
    const plotting: Plotting = {
      get simState() {
        return play.simState;
      },
      get fill() {
        return play.fill;
      },
      startFresh: () => plot.startFresh(),
      startWith: (arcs, instant) => plot.startWith(arcs, instant),
      replot: () => plot.replot(),
      clear: () => plot.clear(),
    };
    this.edit.plot = plotting;
  }

  // ---- editing and undo ----------------------------------------------------------------------

  get kinds(): readonly KindInfo[] {
    return this.edit.kinds;
  }
  get curve(): CurveId {
    return this.edit.curve;
  }
  /** The chosen number of control points for the n-point kinds. */
  get target(): number {
    return this.edit.target;
  }
  /** The ordered placed list (Hermite: P0, V0 tip, P1, V1 tip, …). */
  get points(): Xy[] {
    return this.edit.points;
  }
  /** The sampling of each arc, as plotted (exported with the project). */
  get arcs() {
    return this.edit.arcs;
  }
  get selected(): number | null {
    return this.edit.selected;
  }
  get dirty(): boolean {
    return this.edit.dirty;
  }
  /** The file the project belongs to, where Export writes without asking (see `Editing.file`). */
  get file(): Chosen | null {
    return this.edit.file;
  }
  get kind(): KindInfo {
    return this.edit.kind;
  }
  get required(): number {
    return this.edit.required;
  }
  /** Nothing for Reset to clear (see `Editing.blank`). */
  get blank(): boolean {
    return this.edit.blank;
  }
  get complete(): boolean {
    return this.edit.complete;
  }
  get curvePoints(): Xy[] {
    return this.edit.curvePoints;
  }
  get arcTotal(): number {
    return this.edit.arcTotal;
  }
  get next(): EntryKind | null {
    return this.edit.next;
  }
  get canUndo(): boolean {
    return this.edit.canUndo;
  }
  get canRedo(): boolean {
    return this.edit.canRedo;
  }
  get suggestedName(): string {
    return this.edit.suggestedName;
  }
  label(i: number): string {
    return this.edit.label(i);
  }
  /** What the hint by the pointer says: what to place next, or while a point is dragged, what it moves. */
  hint(): Message | null {
    const shaped = this.dragging ? this.shaped : null;
    const i = this.selected;
    if (shaped === null || i === null) return this.edit.hint();
    const entry = this.edit.label(i);
    const end = this.arcTotal - 1;
    if (shaped.first === 0 && shaped.last === end) return msg("hint.shapesAll", { entry });
    return msg("hint.shapesSome", { entry, first: shaped.first, last: shaped.last, end });
  }
  dto(): ProjectDto {
    return this.edit.dto();
  }
  place(what: EntryKind, xy: Xy): Message | null {
    return this.edit.place(what, xy);
  }
  setCurve(id: CurveId): void {
    this.edit.setCurve(id);
  }
  get curveSettings(): CurveSettings | undefined {
    return this.edit.curveSettings;
  }
  setting(key: Setting): number {
    return this.edit.setting(key);
  }
  setSetting(key: Setting, value: number, final: boolean): Promise<void> {
    return this.edit.setSetting(key, value, final);
  }
  /**
   * Raises the degree of a complete Bézier curve by one: the same curve with one more control
   * point (the core's rule), undoable; says what it did, or why it could not.
   */
  async elevate(): Promise<void> {
    const e = this.edit;
    if (!this.complete || this.kind.family !== "bezier") return;
    try {
      const r = await this.backend.elevateCurve(e.curve, this.curvePoints);
      e.replaceCurve(r.curve, r.points);
      e.say(msg("msg.elevated", { degree: r.points.length - 1, count: r.points.length }));
    } catch (err) {
      e.say({ error: err }, "error");
    }
  }

  /**
   * Cuts the complete Bézier curve at the current t (de Casteljau) and keeps piece `keep`: the
   * same piece of curve as a Bézier curve of its own, undoable. At t = 0 or 1 one piece would be
   * a single point: it says so and changes nothing.
   */
  async split(keep: "first" | "second"): Promise<void> {
    const e = this.edit;
    if (!this.complete || this.kind.family !== "bezier") return;
    const at = this.current();
    if (!at || at.t <= 0 || at.t >= 1) {
      e.say(msg("msg.splitEnd"), "error");
      return;
    }
    try {
      const r = await this.backend.splitCurve(e.curve, this.curvePoints, at.t, keep);
      e.replaceCurve(r.curve, r.points);
      const [from, to] = keep === "first" ? [0, at.t] : [at.t, 1];
      const r3 = (x: number) => Math.round(x * 1000) / 1000;
      e.say(msg("msg.split", { from: r3(from), to: r3(to) }));
    } catch (err) {
      e.say({ error: err }, "error");
    }
  }

  /**
   * Puts the complete curve into type `to` where the core says that is exact (the same curve,
   * other control points), undoable; says what it did, or why it could not.
   */
  async convert(to: CurveId): Promise<void> {
    const e = this.edit;
    if (!this.complete) return;
    try {
      const r = await this.backend.convertCurve(e.curve, this.curvePoints, to, e.curveSettings);
      e.replaceCurve(r.curve, r.points);
      e.say(msg("msg.converted", { kind: r.curve }));
    } catch (err) {
      e.say({ error: err }, "error");
    }
  }

  setTarget(n: number): Message | null {
    return this.edit.setTarget(n);
  }
  select(i: number | null): void {
    this.edit.select(i);
  }
  moveTo(i: number, xy: Xy): Promise<void> {
    return this.edit.moveTo(i, xy);
  }
  deleteEntry(i: number): Promise<void> {
    return this.edit.deleteEntry(i);
  }
  insertAfter(i: number): Promise<Message | null> {
    return this.edit.insertAfter(i);
  }
  reset(): void {
    this.edit.reset();
  }
  load(opened: OpenedProject): void {
    this.edit.load(opened);
  }
  /** Whether the list shows each sample's length s, and Export writes the file's `s` column. */
  get lengthColumn(): boolean {
    return this.edit.lengthColumn;
  }
  set lengthColumn(on: boolean) {
    this.edit.lengthColumn = on;
  }
  undo(): Promise<boolean> {
    return this.edit.undo();
  }
  redo(): Promise<boolean> {
    return this.edit.redo();
  }
  markSaved(file?: Chosen): void {
    this.edit.markSaved(file);
  }
  forgetFile(): void {
    this.edit.forgetFile();
  }
  say(message: Message, level: Notice["level"] = "info"): void {
    this.edit.say(message, level);
  }

  // ---- re-plotting ---------------------------------------------------------------------------

  /** Flat [arc, t, x, y] samples of the current curve. */
  get samples(): Float64Array {
    return this.plot.samples;
  }
  /** How `samples` came from the buffer before them, when only part of it changed. */
  get replaced(): Replaced | null {
    return this.plot.replaced;
  }
  /** The arcs the entry being dragged shapes, as the core answered (see `Replot.shaped`). */
  get shaped(): ArcSpan | null {
    return this.plot.shaped;
  }
  /** The number of samples of the current curve. */
  get total(): number {
    return this.plot.total;
  }
  get moves(): number {
    return this.plot.moves;
  }
  get samplesOfMove(): number {
    return this.plot.samplesOfMove;
  }
  get liveIsDue(): boolean {
    return this.plot.liveIsDue;
  }
  get dragging(): boolean {
    return this.plot.dragging;
  }
  beginMove(i: number): void {
    this.plot.beginMove(i);
  }
  moveLive(i: number, xy: Xy): void {
    this.plot.moveLive(i, xy);
  }
  flushLive(): void {
    this.plot.flushLive();
  }
  endMove(): Promise<void> {
    return this.plot.endMove();
  }
  settleLive(): Promise<void> {
    return this.plot.settleLive();
  }
  replot(): Promise<void> {
    return this.plot.replot();
  }

  // ---- playback ------------------------------------------------------------------------------

  /** The Δt the slider is at. */
  get step(): number {
    return this.play.step;
  }
  /** True when the samples are spaced evenly along the length, not in t. */
  get byLength(): boolean {
    return this.play.byLength;
  }
  /** How many of `samples` are plotted. */
  get plotted(): number {
    return this.play.plotted;
  }
  get simState(): SimState {
    return this.play.simState;
  }
  advance(n: number): void {
    this.play.advance(n);
  }
  togglePlay(): void {
    this.play.togglePlay();
  }
  stepForward(): void {
    this.play.stepForward();
  }
  stepBack(): void {
    this.play.stepBack();
  }
  current(): { arc: number; t: number; x: number; y: number; index: number } | null {
    return this.play.current();
  }
  scrub(t: number): void {
    this.play.scrub(t);
  }
  setStep(step: number): Promise<void> {
    return this.play.setStep(step);
  }
  /** Spaces the samples evenly along the length or in t (see `Playback.setSpacing`). */
  setSpacing(byLength: boolean): Promise<void> {
    return this.play.setSpacing(byLength);
  }
}
