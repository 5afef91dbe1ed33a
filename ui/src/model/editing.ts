// Editing and undo: the placed points and the rules of placing them, the curve type and count,
// undo/redo, and whether the project has unsaved changes and which file it belongs to.
import type {
  ArcSampling,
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
import { midwayEntries } from "./edit";
import type { Emitter } from "./emitter";
import type { ModelEvents, Notice, SimState, Snapshot } from "./events";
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
import { copyArc, fitArcs } from "./sampling";

/** What an edit asks of re-plotting and playback (`Replot`, `Playback`). */
export interface Plotting {
  /** Where the simulation is. */
  readonly simState: SimState;
  /** How a new arc is sampled: the slider's Δt, in t or along the length. */
  readonly fill: ArcSampling;
  /** Starts a new animated simulation with the slider's Δt on every arc. */
  startFresh(): void;
  /** Samples with `arcs` and starts: animated from the first sample, or all at once. */
  startWith(arcs: ArcSampling[], instant: boolean): Promise<void>;
  /** Samples the curve as recorded and shows it whole at once. */
  replot(): Promise<void>;
  /** Drops the samples and the simulation. */
  clear(): void;
}

/** The placed points, the rules of placing them, undo/redo and the dirty flag. */
export class Editing {
  curve: CurveId;
  /** The chosen number of control points for the n-point kinds. */
  target = 5;
  /** The ordered placed list (Hermite: P0, V0 tip, P1, V1 tip, …). */
  points: Xy[] = [];
  /** The sampling of each arc, as plotted (exported with the project). */
  arcs: ArcSampling[] = [];
  /** The settings besides the points the user changed (α, τ), by key; the rest are at default. */
  settings: CurveSettings = {};
  /** The project before the setting being dragged on its slider changed, until it is let go. */
  private settingBefore: Snapshot | null = null;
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
  /**
   * Whether the list shows each sample's length s, and so Export writes the file's `s` column;
   * a project opened from a file takes it from the file (one with the column shows it).
   */
  lengthColumn = false;
  private readonly history = new History<Snapshot>();
  /** Re-plotting and playback, set once they exist. */
  plot!: Plotting;

  constructor(
    readonly kinds: readonly KindInfo[],
    private readonly events: Emitter<ModelEvents>,
    curve?: CurveId,
  ) {
    if (kinds.length === 0) throw new Error("The core reported no curve types.");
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
    const settings = this.curveSettings;
    return {
      curve: this.curve,
      points: this.curvePoints,
      arcs: this.arcs.map(copyArc),
      ...(settings ? { settings } : {}),
    };
  }

  // ---- settings ------------------------------------------------------------------------------

  /**
   * The settings the current kind reads, each at its value or default (the core's kind table
   * says which there are); undefined for a kind that has none, so its requests stay as they are.
   */
  get curveSettings(): CurveSettings | undefined {
    const infos = this.kind.settings;
    if (infos.length === 0) return undefined;
    const out: CurveSettings = {};
    for (const info of infos) out[info.key] = this.settings[info.key] ?? info.default;
    return out;
  }

  /**
   * Nothing for Reset to clear: no point placed and every setting at its default (α moved on an
   * empty canvas is still something to reset).
   */
  get blank(): boolean {
    const atDefault = ([key, v]: [string, number | undefined]) =>
      this.kinds.every((k) => k.settings.every((s) => s.key !== key || s.default === v));
    return this.points.length === 0 && Object.entries(this.settings).every(atDefault);
  }

  /** The value of setting `key` of the current kind (its default when unchanged). */
  setting(key: Setting): number {
    const info = this.kind.settings.find((s) => s.key === key);
    return this.settings[key] ?? info?.default ?? 0;
  }

  /**
   * Sets `key` to `value` (clamped to its range) and re-plots. A slider calls it while it moves
   * with `final` false and once more when let go: the whole move is one undo step.
   */
  async setSetting(key: Setting, value: number, final: boolean): Promise<void> {
    const info = this.kind.settings.find((s) => s.key === key);
    if (!info || !Number.isFinite(value)) return;
    const v = Math.min(info.max, Math.max(info.min, value));
    if (v !== this.setting(key)) {
      this.settingBefore ??= this.snapshot();
      this.settings = { ...this.settings, [key]: v };
      this.changed();
      if (this.complete) await this.plot.replot();
    }
    if (final && this.settingBefore) {
      this.history.push(this.settingBefore);
      this.settingBefore = null;
    }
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
    if (this.complete) this.plot.startFresh();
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
      if (animate) this.plot.startFresh();
      else void this.plot.replot();
      return;
    }
    this.plot.clear();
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

  /** Puts entry `i` at `xy` without an undo step (a drag records its own); false when unchanged. */
  setPoint(i: number, xy: Xy): boolean {
    const p = this.points[i];
    if (!p || (p[0] === xy[0] && p[1] === xy[1])) return false;
    this.points[i] = [xy[0], xy[1]];
    this.changed();
    return true;
  }

  /** Moves entry `i` to `xy` as one undoable step (keyboard, typed coordinates). */
  async moveTo(i: number, xy: Xy): Promise<void> {
    const p = this.points[i];
    if (!p || !Number.isFinite(xy[0]) || !Number.isFinite(xy[1])) return;
    if (p[0] === xy[0] && p[1] === xy[1]) return;
    this.checkpoint();
    this.points[i] = [xy[0], xy[1]];
    this.changed();
    if (this.complete) await this.plot.replot();
  }

  /**
   * Puts another curve of another type in place of this one, as one undoable step (degree
   * elevation, an exact conversion: the same curve, other control points); it re-plots at once.
   */
  replaceCurve(id: CurveId, points: Xy[]): void {
    const k = kindById(this.kinds, id);
    this.checkpoint();
    this.curve = id;
    this.points = points.map((p) => [p[0], p[1]] as Xy);
    if (isVariable(k)) this.target = targetFor(k, points.length, this.target);
    this.selected = null;
    this.events.emit("selection", null);
    this.changed();
    this.arcs = fitArcs([], this.arcTotal, this.plot.fill);
    this.afterStructureChange(false);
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
    this.arcs = fitArcs(this.arcs, this.arcTotal, this.plot.fill);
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
    this.arcs = fitArcs(this.arcs, this.arcTotal, this.plot.fill);
    this.afterStructureChange(false);
    return null;
  }

  /** Clears canvas and simulation, at any moment; undoable. The project no longer has a file. */
  reset(): void {
    this.forgetFile();
    this.origin = null;
    if (this.blank && this.plot.simState === "idle") return;
    this.checkpoint();
    this.points = [];
    this.arcs = [];
    this.settings = {};
    this.selected = null;
    this.events.emit("selection", null);
    this.changed();
    this.plot.clear();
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
        curve = current.nKind;
      }
    }
    this.curve = curve;
    this.settings = { ...(opened.settings ?? {}) };
    const k = this.kind;
    // The reader refuses larger files; a file of more points than its own type takes keeps them,
    // so that the core says how many that type takes.
    const most = Math.max(...this.kinds.map(maxEntries));
    this.points = opened.points.slice(0, most).map((p) => [p[0], p[1]] as Xy);
    if (isVariable(k)) this.target = targetFor(k, this.points.length, this.target);
    this.selected = null;
    this.lengthColumn = opened.lengths === true;
    this.events.emit("selection", null);
    this.changed();
    const replay: ArcSampling[] = opened.replay
      .filter((ts) => ts.length > 0)
      .map((ts) => ({ ts: [...ts] }));
    if (this.complete) {
      void this.plot.startWith(fitArcs(replay, this.arcTotal, this.plot.fill), false);
    } else {
      this.plot.clear();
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

  /** The project as undo/redo restores it. */
  snapshot(): Snapshot {
    return {
      curve: this.curve,
      target: this.target,
      points: this.points.map((p) => [p[0], p[1]] as Xy),
      arcs: this.arcs.map(copyArc),
      settings: { ...this.settings },
    };
  }

  /** Records `before` as one undo step (a drag, when something moved). */
  record(before: Snapshot): void {
    this.history.push(before);
  }

  private checkpoint(): void {
    this.history.push(this.snapshot());
  }

  private async restore(s: Snapshot): Promise<void> {
    this.curve = s.curve;
    this.target = s.target;
    this.points = s.points.map((p) => [p[0], p[1]] as Xy);
    this.arcs = s.arcs.map(copyArc);
    this.settings = { ...s.settings };
    if (this.selected !== null && this.selected >= this.points.length) {
      this.selected = null;
      this.events.emit("selection", null);
    }
    this.changed();
    if (this.complete) await this.plot.replot();
    else this.plot.clear();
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

  /** The project has unsaved changes now. */
  markDirty(): void {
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
