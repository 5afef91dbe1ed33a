import { describe, expect, it } from "vitest";
import { setLanguage } from "../i18n";
import { wordMessage } from "../i18n/message";
import { FakeBackend, KINDS } from "../model/fake.test-support";
import { Model } from "../model/project";
import { mountChooser } from "./chooser";

function mount() {
  document.body.innerHTML = `
    <fieldset id="curve-chooser"><legend>Curve</legend></fieldset>
    <p id="degree-note"></p>
    <input id="point-count" type="number" /><button id="set-count">Set</button>
    <p id="count-note"></p>`;
  const m = new Model(new FakeBackend(), KINDS, "hermite-1");
  const msgs: string[] = [];
  m.events.on("message", (x) => msgs.push(wordMessage(x.message)));
  mountChooser(document, m);
  return { m, msgs };
}

describe("curve chooser", () => {
  it("groups the kinds and offers one radio per CurveId", () => {
    mount();
    const groups = [...document.querySelectorAll(".chooser-group")].map((g) => ({
      title: g.querySelector(".chooser-title")?.textContent,
      ids: [...g.querySelectorAll("input")].map((i) => i.value),
    }));
    expect(groups).toEqual([
      {
        title: "Interpolation",
        ids: [
          "hermite-1",
          "hermite-2",
          "hermite-3",
          "hermite-n",
          "catmull-rom-n",
          "natural-n",
          "kochanek-bartels-n",
        ],
      },
      {
        title: "Approximation",
        ids: ["bezier-1", "bezier-2", "bezier-3", "bezier-n", "coons-4", "coons-n"],
      },
    ]);
    expect(document.getElementById("degree-note")?.textContent).toMatch(/arcs for Hermite/);
  });

  it("is built in the language already chosen, not in English first", () => {
    setLanguage("sk");
    try {
      mount();
      const label = (id: string) =>
        document.querySelector(`input[value="${id}"]`)?.parentElement?.textContent?.trim();
      expect(label("bezier-3")).toBe("Bézierova, stupeň 3");
      expect(label("coons-n")).toBe("Coonsova, n bodov");
      expect(document.getElementById("chooser-interpolation")?.textContent).toBe("Interpolácia");
      expect(document.getElementById("degree-note")?.textContent).toMatch(/^Stupeň: /);
    } finally {
      setLanguage("en");
    }
  });

  it("is built in the reader's language: titles, type names and the degree note", () => {
    setLanguage("hu");
    try {
      mount();
      const titles = [...document.querySelectorAll(".chooser-title")].map((t) => t.textContent);
      expect(titles).toEqual(["Interpoláció", "Approximáció"]);
      const label = document.getElementById("curve-bezier-3")?.parentElement?.textContent?.trim();
      expect(label).toBe("Bézier, harmadfokú");
      expect(document.getElementById("degree-note")?.textContent).toMatch(/^Fokszám/);
    } finally {
      setLanguage("en");
    }
  });

  it("switches type and enforces the minimum count with a message", () => {
    const { m, msgs } = mount();
    const radio = document.querySelector<HTMLInputElement>(
      'input[value="coons-n"]',
    ) as HTMLInputElement;
    radio.checked = true;
    radio.dispatchEvent(new Event("change"));
    expect(m.curve).toBe("coons-n");
    const count = document.getElementById("point-count") as HTMLInputElement;
    expect(count.disabled).toBe(false);
    count.value = "3";
    document.getElementById("set-count")?.click();
    expect(msgs.at(-1)).toBe("A Coons curve needs at least 4 points");
    expect(count.value, "the field shows the count in force").toBe("5");
    count.value = "7";
    document.getElementById("set-count")?.click();
    expect(m.target).toBe(7);
    expect(document.getElementById("count-note")?.textContent).toBe("7 points, 4 arcs");
    m.setCurve("bezier-3");
    expect(count.disabled, "fixed kinds have no count to set").toBe(true);
  });

  it("writes the count note and the refusals in the current language, again on a change", () => {
    const { m, msgs } = mount();
    const note = () => document.getElementById("count-note")?.textContent;
    expect(note()).toBe("2 points and vectors, 1 arc");
    setLanguage("sk");
    expect(note()).toBe("2 body a vektory, 1 oblúk");
    m.setCurve("coons-n");
    expect(note()).toBe("5 bodov, 2 oblúky");
    setLanguage("hu");
    expect(note()).toBe("5 pont, 2 ív");
    m.setCurve("bezier-2");
    expect(note()).toBe("3 pont, fokszám: 2");
    setLanguage("en");
    expect(note()).toBe("3 points, degree 2");
    m.setCurve("coons-n");
    const count = document.getElementById("point-count") as HTMLInputElement;
    count.value = "";
    document.getElementById("set-count")?.click();
    expect(msgs.at(-1), "worded by the catalog").toBe("Type how many points the curve has");
  });
});
