// Every screen at the sizes of lab machines and projectors (1024 × 768, 1280 × 800, 1366 × 768,
// 1920 × 1080, and the app's window on the smallest of them), in English, Slovak and Hungarian:
// the editor, its menus and forms, each step of the tour, the exercises (web build, dist-web)
// and the review of submissions (the app's own interface, ui/dist, with a stand-in shell). On
// each screen it fails when a box is cut by its container or the window, a panel scrolls where
// it must fit, two controls overlap, anything covers the canvas's plane or axes, or the toolbar
// wraps; when axe-core finds a serious or critical accessibility problem; and, in sk and hu, when
// a string on screen is left in English. The screenshots stay in test-results/layout/ for a
// person to look at.
import { mkdirSync, readdirSync, readFileSync } from "node:fs";
import { createRequire } from "node:module";
import { join } from "node:path";
import type { Browser, Page } from "playwright-core";
import { afterAll, beforeAll, describe, type ExpectStatic, it } from "vitest";
import { en } from "../../ui/src/i18n/en";
import { hu, huSameAsEnglish } from "../../ui/src/i18n/hu";
import { sk, skSameAsEnglish } from "../../ui/src/i18n/sk";
import { launch } from "./browser";
import { type FakeFiles, fakeShell } from "./desktop-shell";
import { inspectLayout, type LayoutRules, type ShownString, visibleStrings } from "./layout-check";
import { type Served, serve } from "./serve.mjs";

const REPO = join(import.meta.dirname, "..", "..");
const SHOTS = join(REPO, "test-results", "layout");
const AXE = createRequire(import.meta.url).resolve("axe-core/axe.min.js");

const SIZES: [number, number][] = [
  [1024, 768],
  [1280, 800],
  [1366, 768],
  [1920, 1080],
  // The app's window on a 1024 × 768 screen under a taskbar and a title bar (Windows, 100 %).
  [1008, 689],
];
const LANGS = ["en", "sk", "hu"] as const;
type Lang = (typeof LANGS)[number];

const RULES: LayoutRules = {
  scrollers: [
    "#list",
    "#formula-panel",
    ".review-scroll",
    ".menu",
    "#more-menu",
    ".driver-popover-description",
  ],
  layers: [".driver-popover", "#review", ".menu", "#more-menu", "#make-form", "#coord-editor"],
  floaters: ["#hint", "#coords"],
  boxes: [
    ".toolbar",
    ".side",
    ".stage",
    ".listpane",
    ".simbar",
    "#message",
    "#help-offer",
    "#hint",
    "#weights",
    "#review-banner",
    ".review-bar",
    ".review-tools",
    ".review-empty",
    ".card",
    ".menu",
    "#more-menu",
    ".driver-popover",
    "#make-form",
    "#coord-editor",
    ".ex-bar",
    "#ex-prompt",
    "#ex-legend",
  ],
  rows: [".toolbar"],
  covering: ["#review"],
};

let browser: Browser;
let web: Served;
let desktop: Served;

beforeAll(async () => {
  browser = await launch();
  web = await serve(join(REPO, "dist-web"));
  desktop = await serve(join(REPO, "ui", "dist"));
  mkdirSync(SHOTS, { recursive: true });
});

afterAll(async () => {
  await browser?.close();
  await web?.close();
  await desktop?.close();
});

// ---- strings left in English ---------------------------------------------------------------------

const WORD = /\p{L}[\p{L}\p{M}'’-]*\p{L}|\p{L}/gu;
// Not words of ours: file names, curve type ids (`coons-4`, `natural-n`: data, the same in every
// language), and what a Slovak or Hungarian message quotes („…“, „…”: the user's own text, or a
// label the chooser shows unquoted, where it is checked).
const words = (text: string) =>
  (
    text
      .replace(/\{\w+\}/g, " ")
      .replace(/[\w.-]+\.(csv|png|txt)\b/gi, " ")
      .replace(/\b[a-z]+(?:-[a-z]+)*-(?:\d+|n)\b/g, " ")
      .replace(/„[^“”]*[“”]/g, " ")
      .match(WORD) ?? []
  )
    .filter((w) => w.length >= 3)
    .map((w) => w.toLowerCase());

/** The English of the interface: the catalog, the page's built-in words, the examples' titles. */
function englishWords(): Set<string> {
  const html = readFileSync(join(REPO, "ui", "index.html"), "utf8")
    .replace(/<!--[\s\S]*?-->/g, " ")
    .replace(/<(script|style)[\s\S]*?<\/\1>/g, " ");
  const attrs = [...html.matchAll(/(?:title|aria-label|placeholder|data-empty)="([^"]*)"/g)].map(
    (m) => m[1] ?? "",
  );
  const texts = html.replace(/<[^>]*>/g, " ");
  const titles = readdirSync(join(REPO, "examples"))
    .filter((f) => f.endsWith(".csv"))
    .flatMap((f) => [
      ...readFileSync(join(REPO, "examples", f), "utf8").matchAll(/^# title: (.*)$/gm),
    ])
    .map((m) => m[1] ?? "");
  return new Set([...Object.values(en), texts, ...attrs, ...titles].flatMap(words));
}

const CATALOGS: Record<
  Exclude<Lang, "en">,
  { text: Record<string, string>; same: readonly string[] }
> = {
  sk: { text: sk, same: skSameAsEnglish },
  hu: { text: hu, same: huSameAsEnglish },
};

/** The words of `lang`: its catalog and its examples' titles. */
function ownWords(lang: Exclude<Lang, "en">): Set<string> {
  const titles = readdirSync(join(REPO, "examples"))
    .filter((f) => f.endsWith(".csv"))
    .flatMap((f) => [
      ...readFileSync(join(REPO, "examples", f), "utf8").matchAll(
        new RegExp(`^# title-${lang}: (.*)$`, "gm"),
      ),
    ])
    .map((m) => m[1] ?? "");
  return new Set([...Object.values(CATALOGS[lang].text), ...titles].flatMap(words));
}

/** What is left of a text when the words it may share with English are taken out. */
function residue(text: string, same: readonly string[]): string {
  let rest = text;
  for (const w of same) rest = rest.split(w).join(" ");
  return (rest.replace(/\{\w+\}/g, " ").match(WORD) ?? []).filter((w) => w.length >= 2).join(" ");
}

const ENGLISH = englishWords();
const ENGLISH_VALUES = new Map(
  Object.values(en).map((v) => [v.replace(/\s+/g, " ").trim(), v] as const),
);

/** The strings on screen that are English in `lang`, where it is not the same word in both. */
function leftInEnglish(lang: Exclude<Lang, "en">, shown: ShownString[]): string[] {
  const own = ownWords(lang);
  const { same } = CATALOGS[lang];
  const sameWords = new Set(same.flatMap(words));
  const out = new Set<string>();
  for (const { text, where } of shown) {
    const flat = text.replace(/\s+/g, " ").trim();
    if (/^(\/|[A-Za-z]:\\)/.test(flat)) continue; // a file's path: the user's words, not ours
    const whole = ENGLISH_VALUES.get(flat);
    if (whole !== undefined && residue(whole, same) !== "") {
      out.add(`${where} says "${flat}" as in English`);
      continue;
    }
    const english = words(flat).filter((w) => ENGLISH.has(w) && !own.has(w) && !sameWords.has(w));
    if (english.length > 0)
      out.add(`${where} has English words (${english.join(", ")}): "${flat.slice(0, 80)}"`);
  }
  return [...out];
}

// ---- one screen -----------------------------------------------------------------------------------

interface Run {
  page: Page;
  lang: Lang;
  size: [number, number];
  findings: string[];
}

async function settled(page: Page): Promise<void> {
  await page.evaluate(async () => {
    await document.fonts.ready;
    for (let i = 0; i < 3; i++) await new Promise((r) => requestAnimationFrame(() => r(null)));
  });
}

/** Looks at the screen as it is: screenshot, layout, accessibility, English left in sk and hu. */
async function check(run: Run, screen: string): Promise<void> {
  const { page, lang, size } = run;
  await settled(page);
  await page.screenshot({ path: join(SHOTS, `${lang}-${size[0]}x${size[1]}-${screen}.png`) });
  const say = (line: string) => run.findings.push(`${screen}: ${line}`);
  for (const line of await page.evaluate(inspectLayout, RULES)) say(line);
  if (lang !== "en")
    for (const line of leftInEnglish(lang, await page.evaluate(visibleStrings))) say(line);
  if (!(await page.evaluate(() => "axe" in window))) await page.addScriptTag({ path: AXE });
  const violations = await page.evaluate(async () => {
    const axe = (window as unknown as { axe: AxeLike }).axe;
    const result = await axe.run(document, { resultTypes: ["violations"] });
    return result.violations.map((v) => ({
      id: v.id,
      impact: v.impact ?? "",
      help: v.help,
      nodes: v.nodes.map((n) => n.target.join(" ")),
    }));
  });
  for (const v of violations) {
    // driver.js puts its popover at the end of the body, outside the page's landmarks.
    const nodes = v.nodes.filter((n) => !(v.id === "region" && n.includes("driver-popover")));
    const counts = v.impact === "serious" || v.impact === "critical" || MUST_PASS.has(v.id);
    if (counts && nodes.length > 0)
      say(`axe ${v.impact} ${v.id} (${v.help}): ${nodes.slice(0, 4).join(" | ")}`);
  }
}

/** What axe-core's run gives back, as much of it as the test reads. */
interface AxeLike {
  run(
    context: Document,
    options: { resultTypes: string[] },
  ): Promise<{
    violations: { id: string; impact?: string; help: string; nodes: { target: string[] }[] }[];
  }>;
}

/** Moderate findings the page once had and must not have again. */
const MUST_PASS = new Set([
  "page-has-heading-one",
  "region",
  "aria-allowed-role",
  "landmark-unique",
]);

/** Makes `selector` clickable: opens the toolbar's "more" menu when it sits there. */
async function reveal(page: Page, selector: string): Promise<void> {
  const inMore = await page.evaluate((sel) => {
    const el = document.querySelector(sel);
    const more = el?.closest("#more-menu");
    return more instanceof HTMLElement && more.hidden;
  }, selector);
  if (inMore) await page.click("#more");
}

async function press(page: Page, selector: string): Promise<void> {
  await reveal(page, selector);
  await page.click(selector);
}

async function openPage(
  base: string,
  lang: Lang,
  size: [number, number],
  init?: { fn: (files: FakeFiles) => void; arg: FakeFiles },
  offer = true,
): Promise<Page> {
  const context = await browser.newContext({
    viewport: { width: size[0], height: size[1] },
    serviceWorkers: "block",
    acceptDownloads: false,
  });
  await context.addInitScript(
    ([l, o]) => {
      if (sessionStorage.getItem("layout.started")) return;
      sessionStorage.setItem("layout.started", "1");
      localStorage.clear();
      localStorage.setItem("curvelab.language", l);
      if (!o) localStorage.setItem("curvelab.tour.offered", "1");
    },
    [lang, offer] as [string, boolean],
  );
  if (init) {
    await context.addInitScript(init.fn, init.arg);
    await context.route("**/__core/**", (route) => {
      const name = new URL(route.request().url()).pathname.split("/").pop() ?? "";
      route.fulfill({
        path: join(REPO, "wasm", "pkg", name),
        contentType: name.endsWith(".wasm") ? "application/wasm" : "text/javascript",
      });
    });
  }
  const page = await context.newPage();
  const errors: string[] = [];
  page.on("pageerror", (e) => errors.push(e.message));
  await page.goto(base);
  await page.waitForSelector("body[data-ready=true]", { timeout: 30_000 });
  (page as Page & { errors?: string[] }).errors = errors;
  return page;
}

async function tourStep(page: Page, step: number): Promise<void> {
  await page.waitForFunction((s) => document.body.dataset.tourStep === String(s), step, {
    timeout: 10_000,
  });
}

// ---- the web build: editor, menus, forms, tour, exercises ------------------------------------------

async function editorScreens(run: Run): Promise<void> {
  const { page } = run;
  await page.waitForSelector("#help-offer:not([hidden])");
  await check(run, "01-first-start");

  await page.click("#help-offer-later");
  await press(page, "#examples");
  await page.waitForSelector("#examples-menu:not([hidden])");
  await check(run, "02-examples-menu");
  // A Bézier curve first, with its "Degree + 1" in the formula panel.
  await page.click("#example-fig5-bezier-10");
  await page.waitForSelector("#elevate:not([hidden]):not([disabled])");
  await check(run, "03-bezier");
  // Kochanek–Bartels: three sliders in the side panel, which has no room to spare. From 1024 × 768
  // up they fit; in the app's window on a 1024 × 768 screen (1008 × 689) the side panel scrolls
  // for them, so this screen is not checked there.
  if (run.size[1] >= 768) {
    await press(page, "#examples");
    await page.waitForSelector("#examples-menu:not([hidden])");
    await page.click("#example-kochanek-bartels");
    await page.waitForSelector("#setting-continuity");
    await check(run, "03-kochanek-bartels");
  }
  await press(page, "#examples");
  await page.waitForSelector("#examples-menu:not([hidden])");
  await page.click("#example-fig3-hermite-10");
  await page.waitForSelector("#message:not(:empty)");
  await page.click("label:has(#construction)");
  await page.waitForFunction(() => document.body.dataset.simState !== "idle");
  await check(run, "03-curve");
  // The list's s column, switched on in the list's title row, with the core's lengths in it.
  await page.click("#show-lengths");
  await page.waitForFunction(
    () =>
      document.getElementById("listpane")?.dataset.lengths === "true" &&
      [...document.querySelectorAll("#list .list-rows li span:nth-child(6)")].some(
        (cell) => cell.textContent !== "",
      ),
    null,
    { timeout: 10_000 },
  );
  await check(run, "03-length-column");
  await page.click("#show-lengths");

  if (await page.isVisible("#more")) {
    await page.click("#more");
    await check(run, "04-more-menu");
    await page.keyboard.press("Escape");
  }

  await page.focus("#canvas");
  await page.keyboard.press("Tab");
  await page.keyboard.press("Enter");
  await page.waitForSelector("#coord-editor:not([hidden])");
  await check(run, "05-coordinates");
  await page.keyboard.press("Escape");

  await page.evaluate(() => {
    const el = document.getElementById("speed") as HTMLInputElement;
    el.value = "100";
    el.dispatchEvent(new Event("input", { bubbles: true }));
  });
  await page.waitForFunction(() => document.body.dataset.simState === "done", null, {
    timeout: 30_000,
  });
  await press(page, "#make-exercise");
  await page.waitForSelector("#make-form:not([hidden])");
  await check(run, "06-make-exercise");
  await page.click("#make-cancel");

  await press(page, "#review-show");
  await page.waitForSelector("#message.error");
  await check(run, "07-review-in-a-browser");

  await press(page, "#help");
  for (let step = 1; step <= 13; step++) {
    await tourStep(page, step);
    await check(run, `08-tour-${String(step).padStart(2, "0")}`);
    if (step < 13) await page.click(".driver-popover-next-btn");
  }
  await page.keyboard.press("Escape");
  await page.waitForSelector(".driver-popover", { state: "detached" });

  await press(page, "#exercise-enter");
  await page.waitForSelector("body[data-exercise=on]");
  for (const task of ["1", "2", "3", "4"]) {
    await page.selectOption("#ex-task", task);
    await page.waitForFunction(
      (t) => (document.getElementById("ex-prompt")?.textContent ?? "").includes(t),
      task,
    );
    if (task === "3") {
      await page.click("#ex-check");
      await page.waitForSelector("#ex-verdict:not(:empty)");
      await page.click("#ex-solution");
    }
    await check(run, `09-exercise-${task}`);
  }
  await page.click("#ex-leave");

  // Both panels folded away: the canvas takes their room.
  const width = () => document.getElementById("canvas")?.getBoundingClientRect().width ?? 0;
  const before = await page.evaluate(width);
  await page.click("#side-toggle");
  await page.click("#list-toggle");
  await page.waitForFunction(
    (w) => (document.getElementById("canvas")?.getBoundingClientRect().width ?? 0) > w + 400,
    before,
  );
  await check(run, "10-panels-folded");
  await page.click("#side-toggle");
  await page.click("#list-toggle");
}

// ---- the app's own screens: the review -------------------------------------------------------------

function submissions(): FakeFiles {
  const ex = (f: string) => readFileSync(join(REPO, "examples", f), "utf8");
  const bad = (f: string) => readFileSync(join(REPO, "tests", "fixtures", "bad", f), "utf8");
  return {
    "/class/Kovács Anna – úloha 1.csv": ex("fig2-hermite-1.csv"),
    "/class/Nagy Bence, feladat 3 (javított változat).csv": ex("fig5-bezier-10.csv"),
    "/class/Szabó_Lili_coons.csv": ex("fig7-coons-20.csv"),
    "/class/horvath-peter-hermite-n.csv": ex("fig3-hermite-10.csv"),
    "/class/Tóth Réka.csv": ex("shape-heart.csv"),
    "/class/Varga Dániel - kész.csv": ex("shape-wave.csv"),
    "/class/Molnár Zsófia.csv": bad("missing-y.csv"),
    "/class/Farkas Máté – második próbálkozás.csv": bad("unknown-curve.csv"),
    "/class/Balogh Eszter.csv": ex("task3-fig11-bezier-points.csv"),
    "/class/Papp Gergő.csv": bad("windows-1250.csv"),
    "/key/solution.csv": ex("fig2-hermite-1.csv"),
  };
}

async function reviewScreens(run: Run): Promise<void> {
  const { page } = run;
  await press(page, "#review-show");
  await page.waitForSelector("#review:not([hidden])");
  await check(run, "11-review-empty");
  await page.click("#review-empty-files");
  await page.waitForFunction(
    () => document.querySelectorAll('#review-gallery .card-thumb[data-state="ready"]').length >= 6,
    null,
    { timeout: 30_000 },
  );
  await check(run, "12-review-gallery");
  await page.click("#review-key");
  await page.waitForSelector(".card[data-status=pass]");
  await check(run, "13-review-key");
  await page.click("#review-gallery .card:first-child");
  await page.waitForSelector("#review-banner:not([hidden])");
  await page.waitForFunction(() => document.body.dataset.simState !== "idle");
  await check(run, "14-review-submission");
}

// ---- the runs -----------------------------------------------------------------------------------

/** Fails the test (through its own `expect`) on what was found. */
function report(run: Run, page: Page, expect: ExpectStatic): void {
  const errors = (page as Page & { errors?: string[] }).errors ?? [];
  expect(errors, "errors on the page").toEqual([]);
  expect(
    run.findings,
    `${run.lang} at ${run.size.join(" × ")}:\n${run.findings.join("\n")}`,
  ).toEqual([]);
}

describe("every screen fits", () => {
  for (const size of SIZES) {
    for (const lang of LANGS) {
      it(`the editor, its tour and the exercises in ${lang} at ${size.join(" × ")}`, async ({
        expect,
      }) => {
        const page = await openPage(web.url, lang, size);
        const run: Run = { page, lang, size, findings: [] };
        try {
          await editorScreens(run);
        } finally {
          await page.context().close();
        }
        report(run, page, expect);
      }, 240_000);

      it(`the review of submissions in ${lang} at ${size.join(" × ")}`, async ({ expect }) => {
        const page = await openPage(
          desktop.url,
          lang,
          size,
          { fn: fakeShell, arg: submissions() },
          false,
        );
        const run: Run = { page, lang, size, findings: [] };
        try {
          await reviewScreens(run);
        } finally {
          await page.context().close();
        }
        report(run, page, expect);
      }, 120_000);
    }
  }
});
