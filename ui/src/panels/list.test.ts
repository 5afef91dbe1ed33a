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
    expect(cells(0)).toEqual(["P", "0", "", "0", "0"]);
    expect(cells(3)).toEqual(["C", "0", "0.001", "0.10", "0.05"]);
    setLanguage("sk");
    list.frame();
    expect(cells(3), "a language change re-renders the rows").toEqual([
      "C",
      "0",
      "0,001",
      "0,10",
      "0,05",
    ]);
    setLanguage("en");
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
