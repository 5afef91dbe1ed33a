import { describe, expect, it } from "vitest";
import { setLanguage } from "../i18n";
import { FakeBackend, flush, KINDS } from "../model/fake.test-support";
import { Model } from "../model/project";
import { fmtT, fmtXy, ListView } from "./list";

function mount() {
  document.body.innerHTML =
    '<section id="list" data-rows="0" data-samples="0"><div class="list-spacer"></div><ol class="list-rows"></ol></section>';
  const box = document.getElementById("list") as HTMLElement;
  Object.defineProperty(box, "clientHeight", { value: 280, configurable: true });
  return box;
}

describe("list", () => {
  it("counts every row but keeps only the visible ones in the DOM", async () => {
    const box = mount();
    const m = new Model(new FakeBackend(), KINDS, "bezier-1");
    const list = new ListView(document, m);
    await m.setStep(0.001);
    m.place("P", [0, 0]);
    m.place("P", [100, 50]);
    await flush();
    m.advance(100_000);
    list.frame();
    expect(box.dataset.samples).toBe("1001");
    expect(box.dataset.rows).toBe("1003");
    const lis = box.querySelectorAll("li");
    expect(lis.length, `rows in DOM ${lis.length}`).toBeLessThan(40);
    box.scrollTop = 0;
    box.dispatchEvent(new Event("scroll"));
    const cells = (i: number) =>
      [...(box.querySelectorAll("li")[i]?.children ?? [])].map((c) => c.textContent);
    expect(cells(0)).toEqual(["P", "0", "", "0", "0", ""]);
    expect(cells(3)).toEqual(["C", "0", "0.001", "0.10", "0.05", ""]);
    setLanguage("sk");
    list.frame();
    expect(cells(3), "a language change re-renders the rows").toEqual([
      "C",
      "0",
      "0,001",
      "0,10",
      "0,05",
      "",
    ]);
    setLanguage("en");
  });

  it("shows the core's length at each sample on its switch, and an opened file's column", async () => {
    document.body.innerHTML =
      '<section id="listpane" class="listpane"><input id="show-lengths" type="checkbox" />' +
      '<section id="list"><div class="list-spacer"></div><ol class="list-rows"></ol></section></section>';
    const box = document.getElementById("list") as HTMLElement;
    Object.defineProperty(box, "clientHeight", { value: 280, configurable: true });
    const pane = document.getElementById("listpane") as HTMLElement;
    const toggle = document.getElementById("show-lengths") as HTMLInputElement;
    const m = new Model(new FakeBackend(), KINDS, "bezier-1");
    const asked: number[] = [];
    // Stands in for the core: s = 5·k at sample k, as on a line 500 long at Δt = 0.01.
    const list = new ListView(document, m, (p) => {
      asked.push(p.points.length);
      return Promise.resolve(Array.from({ length: m.total }, (_, k) => 5 * k));
    });
    m.place("P", [100, 100]);
    m.place("P", [400, 500]);
    await flush();
    m.advance(100_000);
    list.frame();
    expect(pane.dataset.lengths, "off at first").toBe("false");
    expect(asked, "nothing measured while the column is hidden").toEqual([]);
    toggle.checked = true;
    toggle.dispatchEvent(new Event("change"));
    await flush();
    list.frame();
    expect(pane.dataset.lengths).toBe("true");
    expect(m.lengthColumn, "the model knows, for Export").toBe(true);
    const rows = [...box.querySelectorAll("li")].map((li) =>
      [...li.children].map((c) => c.textContent),
    );
    expect(rows[0], "a point has no s").toEqual(["P", "0", "", "100", "100", ""]);
    expect(rows.find((r) => r[2] === "0.15")).toEqual([
      "C",
      "0",
      "0.15",
      "145.00",
      "160.00",
      "75.00",
    ]);
    toggle.checked = false;
    toggle.dispatchEvent(new Event("change"));
    expect(m.lengthColumn).toBe(false);
    // A file with the s column opens with the column shown.
    const opened = { file: null, name: "s.csv", curve: "bezier-1" as const, replay: [] };
    m.load({
      ...opened,
      points: [
        [0, 0],
        [30, 40],
      ],
      lengths: true,
    });
    await flush();
    expect([toggle.checked, pane.dataset.lengths]).toEqual([true, "true"]);
    m.load({
      ...opened,
      points: [
        [0, 0],
        [30, 40],
      ],
    });
    expect(toggle.checked, "a file without it hides it").toBe(false);
  });

  it("formats t without trailing zeros", () => {
    expect(fmtT(0.1)).toBe("0.1");
    expect(fmtT(1)).toBe("1");
    expect(fmtT(0.30000000000000004)).toBe("0.3");
    expect(fmtT(0.25, "hu")).toBe("0,25");
    expect(fmtXy(12.5, "sk")).toBe("12,50");
    expect(fmtXy(-3, "sk")).toBe("-3");
    expect(fmtXy(12.5, "en")).toBe("12.50");
  });
});
