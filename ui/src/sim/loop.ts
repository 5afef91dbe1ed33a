// The one requestAnimationFrame loop: advances the simulation by the speed and draws the frame.
import type { Model } from "../model/project";

/** Something drawn each frame that says whether it needs more frames. */
export interface FrameSink {
  /** Draws; returns nothing. Called once per animation frame while the loop is awake. */
  frame(): void;
  /** True while there is still something to draw. */
  readonly needsFrame: boolean;
}

/** Runs frames only while the simulation runs or something needs drawing. */
export class Loop {
  /** Points per second; Infinity plots everything at once. */
  speed = 60;
  private handle: number | null = null;
  private last = 0;
  private carry = 0;

  constructor(
    private readonly model: Model,
    private readonly sink: FrameSink,
    private readonly raf: (cb: (t: number) => void) => number = (cb) => requestAnimationFrame(cb),
  ) {
    model.events.on("sim", (s) => {
      if (s === "running") {
        // The first sample appears at once; the next ones follow the speed.
        this.carry = 1;
        this.last = 0;
      }
      this.wake();
    });
  }

  /** Makes sure a frame is coming. */
  wake(): void {
    if (this.handle !== null) return;
    this.handle = this.raf((t) => this.tick(t));
  }

  private tick(now: number): void {
    this.handle = null;
    const m = this.model;
    if (m.simState === "running") {
      if (!Number.isFinite(this.speed)) {
        m.advance(m.total);
      } else {
        const dt = this.last === 0 ? 0 : Math.min(0.25, (now - this.last) / 1000);
        this.carry += dt * this.speed;
        const n = Math.floor(this.carry);
        if (n > 0) {
          this.carry -= n;
          m.advance(n);
        }
      }
      this.last = now;
    } else {
      this.last = 0;
    }
    this.sink.frame();
    if (m.simState === "running" || this.sink.needsFrame) this.wake();
  }
}
