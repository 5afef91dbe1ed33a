// What the project's parts tell the views: the events, and the state of the simulation.
import type { ArcSampling, Chosen, CurveId, CurveSettings, Xy } from "../api";
import type { Message } from "../i18n/message";

/** Where the simulation is. */
export type SimState = "idle" | "running" | "paused" | "done";

/** The part of the project that undo/redo restores. */
export interface Snapshot {
  curve: CurveId;
  target: number;
  points: Xy[];
  arcs: ArcSampling[];
  /** The settings besides the points (α, τ), by key; a missing one is at its default. */
  settings: CurveSettings;
}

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
