import { readFileSync } from "node:fs";
import { resolve } from "node:path";
import { describe, expect, it } from "vitest";
import { en } from "./en";
import {
  applyStatic,
  CATALOGS,
  fmtNumber,
  initialLanguage,
  LANGS,
  langFor,
  playAria,
  setLanguage,
  t,
  tn,
} from "./index";

/** The placeholders of a text, each once: `{name}`, `{{name}}`, and `{name, plural, …}` as `{name}`. */
const placeholders = (s: string) =>
  [
    ...new Set(
      [...s.matchAll(/\{\{(\w+)\}\}|\{(\w+)(?:\}|, plural,)/g)].map((m) =>
        m[1] ? `{{${m[1]}}}` : `{${m[2]}}`,
      ),
    ),
  ].sort();

describe("the catalogs", () => {
  it("have every key of English, none empty, with the same placeholders", () => {
    for (const lang of LANGS) {
      const cat = CATALOGS[lang];
      for (const key of Object.keys(en) as (keyof typeof en)[]) {
        expect(cat[key], `${lang} ${key}`).toBeTruthy();
        expect(placeholders(cat[key]), `${lang} ${key}`).toEqual(placeholders(en[key]));
      }
    }
  });

  it("write Slovak and Hungarian with their diacritics", () => {
    expect(CATALOGS.sk["ui.saveImage"]).toBe("Uložiť obrázok");
    expect(CATALOGS.hu["ui.saveImage"]).toBe("Kép mentése");
  });
});

describe("language choice", () => {
  it("follows the system tag, English for anything else", () => {
    expect(langFor("sk-SK")).toBe("sk");
    expect(langFor("hu")).toBe("hu");
    expect(langFor("cs-CZ")).toBe("en");
    expect(langFor(undefined)).toBe("en");
  });

  it("prefers the remembered choice", () => {
    const store = new Map<string, string>();
    const storage = {
      getItem: (k: string) => store.get(k) ?? null,
      setItem: (k: string, v: string) => void store.set(k, v),
    } as unknown as Storage;
    expect(initialLanguage(storage, "hu-HU")).toBe("hu");
    setLanguage("sk", storage);
    expect(initialLanguage(storage, "hu-HU")).toBe("sk");
    setLanguage("en");
  });
});

describe("messages", () => {
  it("fill placeholders and format numbers in the locale", () => {
    setLanguage("hu");
    expect(t("msg.example", { count: 12, name: "task3.csv" })).toBe(
      "12 pont beolvasva innen: task3.csv; a szimuláció elindult",
    );
    expect(fmtNumber(0.125)).toBe("0,125");
    expect(fmtNumber(-2.5)).toBe("−2,5");
    setLanguage("en");
    expect(fmtNumber(0.125)).toBe("0.125");
    expect(fmtNumber(-0.00001)).toBe("0");
  });
});

describe("the texts outside the guidance", () => {
  it("have their keys in every catalog", () => {
    const keys = [
      "ui.listEmpty",
      "ui.listLabel",
      "ui.canvasLabel",
      "ui.arcNone",
      "count.degree",
      "speed.instant",
      "family.coons",
      "msg.minPoints",
      "msg.typeCount",
      "msg.twoNumbers",
    ] as const;
    for (const base of ["count.pointsVectors", "count.points", "count.arcs", "speed.pps"]) {
      for (const form of ["one", "few", "other"]) {
        for (const lang of LANGS) {
          const key = `${base}.${form}` as keyof typeof en;
          expect(CATALOGS[lang][key], `${lang} ${key}`).toMatch(/\{n\}/);
        }
      }
    }
    for (const lang of LANGS) {
      for (const key of keys) expect(CATALOGS[lang][key], `${lang} ${key}`).toBeTruthy();
    }
  });

  it("write the empty-list text and the list's name from the catalog", () => {
    document.body.innerHTML = '<section id="list" aria-label="Points" data-rows="0"></section>';
    const list = document.getElementById("list") as HTMLElement;
    setLanguage("sk");
    applyStatic(document);
    expect(list.dataset.empty).toBe("Tu sa zobrazia umiestnené body, vektory a vykreslené vzorky.");
    expect(list.getAttribute("aria-label")).toBe("Body, vektory a vykreslené vzorky");
    setLanguage("en");
    applyStatic(document);
    expect(list.dataset.empty).toBe("Placed points, vectors and plotted samples appear here.");
  });

  it("name the canvas for a screen reader in the chosen language, with touch too", () => {
    const html = readFileSync(resolve(__dirname, "../../index.html"), "utf8");
    document.body.innerHTML = '<canvas id="canvas" aria-label="Canvas"></canvas>';
    const canvas = document.getElementById("canvas") as HTMLElement;
    setLanguage("hu");
    applyStatic(document);
    expect(canvas.getAttribute("aria-label")).toMatch(/^Vászon\. .*koppintás/);
    setLanguage("en");
    applyStatic(document);
    expect(canvas.getAttribute("aria-label")).toContain("a tap places a point");
    // The page's own text, read before the catalog is applied, is the English one.
    expect(html).toContain(`aria-label="${en["ui.canvasLabel"]}"`);
  });

  it("name the Play button for each state", () => {
    expect(playAria("running")).toBe("Pause the simulation");
    setLanguage("hu");
    expect(playAria("done")).toBe("A szimuláció újrajátszása");
    expect(t("msg.kindsFailed", { error: "x" })).toBe("A görbetípusokat nem sikerült betölteni: x");
    setLanguage("en");
  });

  it("pick the plural form the language needs", () => {
    setLanguage("sk");
    expect([1, 3, 5].map((n) => tn("count.arcs", n))).toEqual(["1 oblúk", "3 oblúky", "5 oblúkov"]);
    setLanguage("hu");
    expect([1, 3, 5].map((n) => tn("count.arcs", n))).toEqual(["1 ív", "3 ív", "5 ív"]);
    setLanguage("en");
    expect([1, 3].map((n) => tn("count.arcs", n))).toEqual(["1 arc", "3 arcs"]);
  });

  it("never use a curve type's label as a bare subject: it is always named in quotes", () => {
    for (const lang of LANGS) {
      for (const [key, text] of Object.entries(CATALOGS[lang])) {
        expect(text, `${lang} ${key} begins with a bare {kind}`).not.toMatch(/^\{kind\}/);
        for (const m of text.matchAll(/\{kind\}/g)) {
          const at = m.index ?? 0;
          const around = `${text[at - 1] ?? ""}${text[at + 6] ?? ""}`;
          expect(["„“", "„”", '""'], `${lang} ${key}: {kind} in quotes`).toContain(around);
        }
      }
    }
  });
});
