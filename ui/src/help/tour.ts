// The 13-step walkthrough (J) over the real screen, with driver.js; it remembers where it stopped.
import "driver.js/dist/driver.css";
import { type Driver, type DriveStep, driver } from "driver.js";
import { type MessageKey, t } from "../i18n";

/** One step: the element it points at and the catalog keys of its title and text. */
export interface TourStep {
  element: string;
  topic: string;
  side: "top" | "bottom" | "left" | "right";
  /** Whether its text has a variant for a touch screen (`tour.<topic>.body.touch`). */
  touch?: boolean;
}

/** The thirteen steps, in order. */
export const TOUR: readonly TourStep[] = [
  { element: "#curve-chooser", topic: "type", side: "right" },
  { element: ".count-row", topic: "n", side: "right" },
  { element: "#canvas-wrap", topic: "points", side: "left", touch: true },
  { element: "#play", topic: "play", side: "top" },
  { element: "#speed", topic: "speed", side: "top" },
  { element: "#dt", topic: "dt", side: "top" },
  { element: "#t-scrub", topic: "t", side: "top" },
  { element: "#formula-panel", topic: "formula", side: "left" },
  { element: ".check-pair", topic: "bending", side: "right" },
  { element: "#indices", topic: "indices", side: "right" },
  { element: "#list", topic: "list", side: "left" },
  { element: "#save-image", topic: "image", side: "bottom" },
  { element: "#reset", topic: "reset", side: "bottom" },
];

/** The catalog key of a step's text: its touch variant after a touch, where it has one. */
export function bodyKey(s: TourStep, touch: boolean): MessageKey {
  return (touch && s.touch ? `tour.${s.topic}.body.touch` : `tour.${s.topic}.body`) as MessageKey;
}

/** Where the tour's progress is remembered. */
export const KEYS = {
  offered: "curvelab.tour.offered",
  finished: "curvelab.tour.finished",
  step: "curvelab.tour.step",
} as const;

/** The remembered state of the tour. */
export interface TourMemory {
  offered: boolean;
  finished: boolean;
  /** The step it was left at, or null when it was never left mid-way. */
  step: number | null;
}

/** Reads the tour's memory from `storage` (all false when there is none). */
export function readMemory(storage: Storage | undefined): TourMemory {
  const get = (k: string): string | null => {
    try {
      return storage?.getItem(k) ?? null;
    } catch {
      return null;
    }
  };
  const step = Number(get(KEYS.step));
  return {
    offered: get(KEYS.offered) === "1",
    finished: get(KEYS.finished) === "1",
    step:
      get(KEYS.step) !== null && Number.isInteger(step) && step >= 0 && step < TOUR.length
        ? step
        : null,
  };
}

function put(storage: Storage | undefined, k: string, v: string | null): void {
  try {
    if (v === null) storage?.removeItem(k);
    else storage?.setItem(k, v);
  } catch {
    // no storage: the tour simply does not remember
  }
}

/**
 * driver.js marks the element it points at as opening its popover (aria-haspopup, -expanded,
 * -controls); only a button may say so: a panel or a slider must not (axe-core: critical).
 */
function allowedAria(el: Element): void {
  if (el.tagName === "BUTTON") return;
  for (const name of ["aria-haspopup", "aria-expanded", "aria-controls"]) el.removeAttribute(name);
}

/** Runs the walkthrough; one per window. */
export class Tour {
  private active: Driver | null = null;

  constructor(
    private readonly doc: Document,
    private readonly storage: Storage | undefined,
  ) {}

  /** True while the walkthrough is on screen. */
  get running(): boolean {
    return this.active?.isActive() ?? false;
  }

  /** The step on screen (0-based), or null. */
  get index(): number | null {
    return this.active?.getActiveIndex() ?? null;
  }

  /** Starts at `from` (default: where it was left, else the first step). */
  start(from?: number): void {
    this.active?.destroy();
    put(this.storage, KEYS.offered, "1");
    const start = from ?? readMemory(this.storage).step ?? 0;
    // Set by the app from the last press (app.ts): a tap speaks of fingers, a click of buttons.
    const touch = this.doc.body.dataset.input === "touch";
    const steps: DriveStep[] = TOUR.map((s) => ({
      element: s.element,
      popover: {
        title: t(`tour.${s.topic}.title` as MessageKey),
        description: t(bodyKey(s, touch)),
        side: s.side,
        align: "center",
      },
    }));
    const d = driver({
      steps,
      animate: false,
      smoothScroll: false,
      allowKeyboardControl: true,
      showProgress: true,
      progressText: t("help.progress"),
      nextBtnText: t("help.next"),
      prevBtnText: t("help.prev"),
      doneBtnText: t("help.done"),
      closeBtnLabel: t("help.close"),
      popoverClass: "curvelab-tour",
      overlayOpacity: 0.45,
      stagePadding: 6,
      stageRadius: 8,
      onHighlighted: (el, _step, opts) => {
        if (el) allowedAria(el);
        if (opts.index !== undefined) {
          put(this.storage, KEYS.step, String(opts.index));
          this.doc.body.dataset.tourStep = String(opts.index + 1);
        }
      },
      onDestroyed: (_el, _step, opts) => {
        const done = opts.reason === "done";
        if (done) {
          put(this.storage, KEYS.finished, "1");
          put(this.storage, KEYS.step, null);
        }
        this.doc.body.dataset.tour = done ? "finished" : "left";
        delete this.doc.body.dataset.tourStep;
        this.active = null;
        this.doc.getElementById("help")?.focus();
      },
    });
    this.active = d;
    this.doc.body.dataset.tour = "running";
    d.drive(Math.min(Math.max(start, 0), TOUR.length - 1));
  }

  /** Closes the walkthrough, remembering the step. */
  stop(): void {
    this.active?.destroy();
  }
}
