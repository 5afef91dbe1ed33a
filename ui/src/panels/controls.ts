// The controls under the canvas: Reset, Play, the steps, Undo/Redo, Insert/Delete, the view's
// check boxes, the speed and Δt sliders and the t scrubber, and which of them can be used now.
import { setAttr, setDisabled, setText } from "../dom";
import { decimalComma, onLanguage, playAria, playLabel } from "../i18n";
import { isVariable } from "../model/kinds";
import type { Model } from "../model/project";
import { pointsPerSecond, speedText } from "../sim/speed";
import { req } from "./chooser";

/** What the controls change outside the model: the view, the animation loop. */
export interface ControlHooks {
  /** The entry labels are shown (P0, V0, …). */
  indices(on: boolean): void;
  /** The construction of the current sample is shown. */
  construction(on: boolean): void;
  /** The tangent, normal and osculating circle at the current sample are shown. */
  curvature(on: boolean): void;
  /** One of the marks of the whole curve (the comb, the extremes with the box, the joins) is shown. */
  marks(which: "comb" | "features" | "joins", on: boolean): void;
  /** Placed and dragged points snap to the 10-unit grid. */
  snapGrid(on: boolean): void;
  /** The simulation plots this many points per second. */
  speed(pointsPerSecond: number): void;
}

/** The controls; `update` makes each usable or not as the project now is. */
export interface Controls {
  update(): void;
}

/** Wires the controls to `model`; each check box's hook is called once with its state. */
export function mountControls(doc: Document, model: Model, hooks: ControlHooks): Controls {
  const on = (id: string, fn: () => void) => req(doc, id).addEventListener("click", fn);
  on("reset", () => model.reset());
  on("play", () => model.togglePlay());
  on("step-back", () => model.stepBack());
  on("step-forward", () => model.stepForward());
  on("undo", () => void model.undo());
  on("redo", () => void model.redo());
  on("delete-point", () => {
    if (model.selected !== null) void model.deleteEntry(model.selected);
  });
  on("elevate", () => void model.elevate());
  on("split-first", () => void model.split("first"));
  on("split-second", () => void model.split("second"));
  on("insert-point", async () => {
    if (model.selected === null) return;
    const err = await model.insertAfter(model.selected);
    if (err) model.say(err, "error");
  });

  const check = (id: string, fn: (v: boolean) => void) => {
    const el = req(doc, id) as HTMLInputElement;
    el.addEventListener("change", () => fn(el.checked));
    fn(el.checked);
  };
  check("indices", hooks.indices);
  check("construction", hooks.construction);
  check("curvature", hooks.curvature);
  check("snap-grid", hooks.snapGrid);
  check("show-comb", (v) => hooks.marks("comb", v));
  check("show-features", (v) => hooks.marks("features", v));
  check("show-joins", (v) => hooks.marks("joins", v));
  // Equal steps in t or in length: the model's sampling, like Δt.
  const byLength = req(doc, "by-length") as HTMLInputElement;
  byLength.checked = model.byLength;
  byLength.addEventListener("change", () => void model.setSpacing(byLength.checked));

  const speed = req(doc, "speed") as HTMLInputElement;
  const speedOut = req(doc, "speed-readout");
  const applySpeed = () => {
    const v = Number(speed.value);
    hooks.speed(pointsPerSecond(v));
    speedOut.textContent = speedText(v);
    speed.setAttribute("aria-valuetext", speedText(v));
  };
  speed.addEventListener("input", applySpeed);
  applySpeed();

  const dt = req(doc, "dt") as HTMLInputElement;
  const dtOut = req(doc, "dt-readout");
  // The slider's value is Δt itself, rounded to its 0.001 grid.
  const dtValue = () => Math.round(Number(dt.value) * 1000) / 1000;
  const showDt = () => {
    const text = dtValue()
      .toFixed(3)
      .replace(".", decimalComma() ? "," : ".");
    dtOut.textContent = text;
    dt.setAttribute("aria-valuetext", `Δt ${text}`);
  };
  dt.addEventListener("input", () => {
    showDt();
    void model.setStep(dtValue());
  });
  dt.value = String(model.step);
  showDt();

  const scrub = req(doc, "t-scrub") as HTMLInputElement;
  scrub.addEventListener("input", () => model.scrub(Number(scrub.value)));

  const update = () => {
    const s = model.simState;
    const dis = (id: string, v: boolean) =>
      setDisabled(req(doc, id) as HTMLButtonElement | HTMLInputElement, v);
    const idle = s === "idle";
    dis("reset", model.blank && idle);
    dis("play", idle);
    dis("step-back", idle);
    dis("step-forward", idle);
    dis("t-scrub", idle);
    dis("export", !model.complete);
    dis("export-list", !model.complete);
    dis("save-image", !model.complete);
    dis("undo", !model.canUndo);
    dis("redo", !model.canRedo);
    dis("delete-point", model.selected === null);
    dis("insert-point", model.selected === null || !isVariable(model.kind));
    // Degree elevation: a Bézier curve's own action, once the curve is there to raise.
    const elevate = req(doc, "elevate") as HTMLButtonElement;
    if (elevate.hidden !== (model.kind.family !== "bezier"))
      elevate.hidden = model.kind.family !== "bezier";
    dis("elevate", !model.complete);
    // Cutting it at t (de Casteljau): the same two buttons, for the same curves.
    for (const id of ["split-first", "split-second"]) {
      const b = req(doc, id) as HTMLButtonElement;
      if (b.hidden !== elevate.hidden) b.hidden = elevate.hidden;
      dis(id, !model.complete);
    }
    const play = req(doc, "play");
    setText(play, playLabel(s));
    // Its name is the word it shows (a name must hold the visible label); the title says more.
    setAttr(play, "title", playAria(s));
  };
  onLanguage(() => {
    applySpeed();
    showDt();
    update();
  });
  return { update };
}
