import { describe, expect, it } from "vitest";
import { en } from "./en";
import {
  CATALOGS,
  fmtNumber,
  initialLanguage,
  LANGS,
  langFor,
  setLanguage,
  t,
  translateSentence,
} from "./index";

const placeholders = (s: string) => [...s.matchAll(/\{\{?(\w+)\}\}?/g)].map((m) => m[0]).sort();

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

  it("translate the model's sentences, and leave unknown ones as they are", () => {
    setLanguage("sk");
    expect(translateSentence("Place P3 with a left click (4 of 6)")).toBe(
      "Umiestnite P3 ľavým kliknutím (4 z 6)",
    );
    expect(translateSentence("Now place the vector of P1 with a right click")).toBe(
      "Teraz umiestnite vektor bodu P1 pravým kliknutím",
    );
    expect(
      translateSentence("Bézier, first degree has no vectors: place points with a left click"),
    ).toBe("Bézierova, stupeň 1 nemá vektory: body umiestňujte ľavým kliknutím");
    expect(translateSentence("Line 3: expected a number")).toBe("Line 3: expected a number");
    setLanguage("en");
    expect(translateSentence("Place P0 with a left click (1 of 2)")).toBe(
      "Place P0 with a left click (1 of 2)",
    );
  });
});
