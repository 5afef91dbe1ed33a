import { afterEach, describe, expect, it } from "vitest";
import { en, type MessageKey } from "./en";
import { CATALOGS, format, LANGS, setLanguage, t } from "./index";
import { keyOf, type MessageArgs, msg, wordMessage } from "./message";

afterEach(() => setLanguage("en"));

/** Every message the model and the panels send, with arguments of the kind they send. */
const SENT: [MessageKey, MessageArgs][] = [
  ["hint.placeP", { i: 2, k: 3, n: 4 }],
  ["hint.placeV", { i: 2 }],
  ["hint.placePFirst", { i: 2 }],
  ["hint.allPlaced", {}],
  ["hint.noVectors", { kind: "bezier-2" }],
  ["msg.opened", { name: "task.csv" }],
  ["msg.typeCount", {}],
  ["msg.maxProject", { n: 4 }],
  ["msg.fixedCount", { kind: "bezier-2", n: 3 }],
  ["msg.wholeNumber", {}],
  ["msg.minPoints", { family: "coons", n: 4 }],
  ["msg.maxPoints", { family: "coons", n: 4 }],
  ["msg.usesFirst", { kind: "bezier-2", n: 3, extra: 2 }],
  ["msg.needsOne", { kind: "bezier-2" }],
  ["msg.needsPoints", { kind: "bezier-2", n: 4 }],
  ["msg.needsPointsVectors", { kind: "hermite-3", n: 4 }],
  ["msg.insertFixed", { kind: "bezier-2" }],
  ["msg.insertSelect", {}],
  ["msg.tooFew", { name: "task.csv", kind: "bezier-2" }],
  ["msg.noCurveExport", {}],
  ["msg.noCurveImage", {}],
  ["msg.exported", { path: "/home/a/curve.csv" }],
  ["msg.imageSaved", { path: "/home/a/curve.png" }],
  ["msg.twoNumbers", {}],
];

describe("a message", () => {
  it("has its text in every language, not the English one", () => {
    for (const [key] of SENT) {
      for (const lang of LANGS) expect(CATALOGS[lang][key], `${lang} ${key}`).toBeTruthy();
      expect(CATALOGS.sk[key], `sk ${key}`).not.toBe(en[key]);
      expect(CATALOGS.hu[key], `hu ${key}`).not.toBe(en[key]);
    }
  });

  it("is worded by the current language's catalog, the kind and the family too", () => {
    for (const lang of LANGS) {
      setLanguage(lang);
      for (const [key, args] of SENT) {
        const local = { ...args };
        if (args.kind !== undefined) local.kind = t(`kind.${args.kind}` as MessageKey);
        if (args.family !== undefined) local.family = t(`family.${args.family}` as MessageKey);
        const shown = wordMessage(msg(key, args));
        expect(shown, `${lang} ${key}`).toBe(format(CATALOGS[lang][key], local, lang));
        expect(shown, `${lang} ${key}: every placeholder filled`).not.toMatch(/\{\w+\}/);
      }
    }
  });

  it("names the curve type and the family in the language", () => {
    setLanguage("sk");
    expect(wordMessage(msg("msg.minPoints", { family: "coons", n: 4 }))).toBe(
      "Coonsova krivka musí mať aspoň 4 body",
    );
    expect(wordMessage(msg("hint.noVectors", { kind: "bezier-1" }))).toBe(
      "Typ „Bézierova, stupeň 1“ nemá vektory: body umiestňujte ľavým kliknutím",
    );
    expect(wordMessage(msg("hint.placeP", { i: 3, k: 4, n: 6 }))).toBe(
      "Umiestnite P3 ľavým kliknutím (4 z 6)",
    );
    setLanguage("en");
    expect(wordMessage(msg("msg.minPoints", { family: "coons", n: 4 }))).toBe(
      "A Coons curve needs at least 4 points",
    );
    expect(wordMessage(msg("hint.noVectors", { kind: "bezier-1" }))).toBe(
      'A "Bézier, first degree" curve has no vectors: place points with a left click',
    );
    expect(wordMessage(msg("msg.usesFirst", { kind: "bezier-2", n: 3, extra: 1 }))).toBe(
      'A "Bézier, second degree" curve uses the first 3 points; the other entry stays in the list, dimmed',
    );
  });

  it("about mouse buttons is worded for a finger on a touch screen", () => {
    expect(wordMessage(msg("hint.placeP", { i: 3, k: 4, n: 6 }), true)).toBe(
      "Tap to place P3 (4 of 6)",
    );
    expect(wordMessage(msg("hint.placeV", { i: 1 }), true)).toBe(
      "Now place the vector of P1: hold a finger where its tip goes",
    );
    expect(wordMessage(msg("msg.opened", { name: "a.csv" }), true), "no touch wording").toBe(
      "Opened a.csv",
    );
    setLanguage("sk");
    expect(wordMessage(msg("hint.placePFirst", { i: 1 }), true)).toBe(
      "Najprv ťuknutím umiestnite P1",
    );
    setLanguage("hu");
    expect(wordMessage(msg("hint.placeV", { i: 0 }), true)).toBe(
      "Most helyezze el a P0 pont vektorát: tartsa az ujját ott, ahol a vége lesz",
    );
  });

  it("of an error is worded by the error catalogs, or shown as the error says", () => {
    expect(wordMessage({ error: { message: "Line 3: expected a number" } })).toBe(
      "Line 3: expected a number",
    );
    expect(wordMessage({ error: "plain" })).toBe("plain");
    expect(keyOf({ error: "plain" })).toBeNull();
    expect(keyOf(msg("msg.typeCount"))).toBe("msg.typeCount");
  });
});
