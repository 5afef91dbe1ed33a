import { describe, expect, it } from "vitest";
import { type Message, msg } from "../i18n/message";
import { FakeBackend, flush, KINDS } from "../model/fake.test-support";
import { Model } from "../model/project";
import { mountControls } from "./controls";

const BUTTONS = [
  "reset",
  "play",
  "step-back",
  "step-forward",
  "undo",
  "redo",
  "delete-point",
  "insert-point",
  "export",
  "export-list",
  "save-image",
];

function mount(curve: "bezier-1" | "bezier-n" = "bezier-1") {
  document.body.innerHTML = `
    ${BUTTONS.map((id) => `<button id="${id}"></button>`).join("")}
    <input id="indices" type="checkbox" checked /><input id="construction" type="checkbox" /><input id="curvature" type="checkbox" /><input id="by-length" type="checkbox" /><button id="elevate" hidden></button><button id="split-first" hidden></button><button id="split-second" hidden></button>
    <input id="snap-grid" type="checkbox" />
    <input id="show-comb" type="checkbox" /><input id="show-features" type="checkbox" checked /><input id="show-joins" type="checkbox" />
    <input id="speed" type="range" min="0" max="100" value="44" /><output id="speed-readout"></output>
    <input id="dt" type="range" min="0.001" max="0.1" step="0.001" /><output id="dt-readout"></output>
    <input id="t-scrub" type="range" min="0" max="1" step="0.001" />`;
  const m = new Model(new FakeBackend(), KINDS, curve);
  const said: Message[] = [];
  m.events.on("message", (n) => said.push(n.message));
  const seen: Record<string, unknown> = {};
  const controls = mountControls(document, m, {
    indices: (v) => {
      seen.indices = v;
    },
    construction: (v) => {
      seen.construction = v;
    },
    curvature: (v) => {
      seen.curvature = v;
    },
    marks: (which, v) => {
      seen[which] = v;
    },
    snapGrid: (v) => {
      seen.snapGrid = v;
    },
    speed: (pps) => {
      seen.speed = pps;
    },
  });
  const button = (id: string) => document.getElementById(id) as HTMLButtonElement;
  return { m, said, seen, controls, button };
}

describe("controls", () => {
  it("tell the view the state of each check box and the speed at once", () => {
    const { seen } = mount();
    expect(seen).toMatchObject({
      indices: true,
      construction: false,
      curvature: false,
      comb: false,
      features: true,
      joins: false,
      snapGrid: false,
    });
    expect(typeof seen.speed).toBe("number");
    expect(document.getElementById("dt-readout")?.textContent).toBe("0.010");
  });

  it("can be used only when there is something to do", async () => {
    const { m, controls, button } = mount();
    controls.update();
    expect(BUTTONS.filter((id) => !button(id).disabled)).toEqual([]);
    m.place("P", [0, 0]);
    m.place("P", [100, 0]);
    await flush();
    controls.update();
    expect(button("play").disabled).toBe(false);
    expect(button("play").textContent).toBe("Pause");
    expect(button("undo").disabled).toBe(false);
    expect(button("delete-point").disabled, "nothing selected").toBe(true);
    button("undo").click();
    await flush();
    expect(m.points.length).toBe(1);
  });

  it("say why a point cannot be inserted", async () => {
    const { m, said, button } = mount();
    m.place("P", [0, 0]);
    m.place("P", [100, 0]);
    m.select(0);
    button("insert-point").click();
    await flush();
    expect(said.at(-1)).toEqual(msg("msg.insertFixed", { kind: "bezier-1" }));
  });
});
