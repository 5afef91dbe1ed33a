import type { Channel } from "@tauri-apps/api/core";
import { emit } from "@tauri-apps/api/event";
import { clearMocks, mockIPC } from "@tauri-apps/api/mocks";
import { afterEach, beforeEach, describe, expect, it } from "vitest";
import type { Chosen, ListProgress, ReviewKey, Submission } from "../api";
import { FakeBackend, flush, KINDS } from "../model/fake.test-support";
import { Model } from "../model/project";
import { mountReview } from "./review";

type Call = { cmd: string; payload: unknown };

/** The files of a class: good ones, one broken; distances as a key would give them. */
const FILES = [
  "/class/s1.csv",
  "/class/s2.csv",
  "/class/s3.csv",
  "/class/s10.csv",
  "/class/bad.csv",
];
const MAX: Record<string, number> = { s1: 4, s2: 25, s3: 0.5, s10: 12 };

/** The file name of a path. */
const baseName = (path: string) => path.slice(path.lastIndexOf("/") + 1);
/** The handle the shell would give a file: nothing the page could read a path from. */
const handleOf = (path: string) => `h-${baseName(path)}`;
const nameOf = (handle: string) => handle.slice(2);
/** The files as `review_list` gives them. */
const LISTED: Chosen[] = FILES.map((p) => ({ handle: handleOf(p), name: baseName(p), shown: p }));
/** A dropped folder, as the drop event carries it. */
const DROP = { items: [{ handle: "h-folder", name: "class", shown: "/class" }] };

function summary(file: string, tolerance: number, keyed: boolean): Submission {
  const name = nameOf(file);
  if (name === "bad.csv")
    return {
      file,
      name,
      curve: null,
      points: 0,
      vectors: 0,
      error: {
        kind: "csv",
        message: 'bad.csv: line 4, column 3: "1.234,5" is not a number',
        code: "csv.not-a-number",
        args: { value: "1.234,5", source: "bad.csv" },
        line: 4,
        column: 3,
      },
    };
  const max = MAX[name.replace(".csv", "")] ?? 0;
  return {
    file,
    name,
    curve: "bezier-2",
    points: 3,
    vectors: 0,
    ...(keyed ? { comparison: { max, mean: max / 2, tolerance, pass: max <= tolerance } } : {}),
  };
}

const KEY: ReviewKey = {
  shown: "/class/key.csv",
  name: "key.csv",
  curve: "bezier-2",
  points: 3,
  vectors: 0,
  tolerance: 10,
};

/** A listing the test lets finish: its progress channel, and how to answer it. */
interface HeldListing {
  progress: Channel<ListProgress>;
  finish(files: Chosen[] | null): void;
}

function mount(options: { holdListing?: boolean } = {}) {
  const calls: Call[] = [];
  const held: HeldListing[] = [];
  let keyed = false;
  mockIPC(
    (cmd, payload) => {
      calls.push({ cmd, payload });
      const req = (payload as { request?: Record<string, unknown> } | undefined)?.request ?? {};
      if (cmd === "review_list") {
        const progress = (payload as { progress: Channel<ListProgress> }).progress;
        if (!options.holdListing) return LISTED;
        return new Promise((finish) => held.push({ progress, finish }));
      }
      if (cmd === "review_inspect") {
        const tol = req.tolerance as number;
        return (req.files as string[]).map((f) => summary(f, tol, keyed));
      }
      if (cmd === "review_pick_key") {
        keyed = true;
        return KEY;
      }
      if (cmd === "review_set_key") {
        keyed = req.file !== null;
        return null;
      }
      if (cmd === "review_thumbnail") return new Uint8Array([137, 80, 78, 71]).buffer;
      if (cmd === "review_export_summary") return "/home/t/summary.csv";
      if (cmd === "open_file")
        return {
          file: null,
          name: nameOf(req.file as string),
          curve: "bezier-2",
          points: [
            [0, 0],
            [5, 5],
            [9, 0],
          ],
          replay: [],
        };
      return null;
    },
    { shouldMockEvents: true },
  );
  document.body.innerHTML = `<div id="app"><header><button id="open"></button>
    <button id="review-show"></button></header>
    <main class="stage"><div id="canvas-wrap"><canvas id="canvas" tabindex="0"></canvas></div></main></div>`;
  const m = new Model(new FakeBackend(), KINDS, "bezier-1");
  const review = mountReview(document, window, m);
  return { calls, m, review, held };
}

const $ = (id: string) => document.getElementById(id) as HTMLElement;
const cards = () => [...document.querySelectorAll<HTMLLIElement>("#review-gallery li.card")];
const cardNames = () => cards().map((c) => c.querySelector(".card-name")?.textContent);
const focused = () => (document.activeElement as HTMLElement | null)?.dataset.file;
const press = (key: string) =>
  (document.activeElement as HTMLElement).dispatchEvent(
    new KeyboardEvent("keydown", { key, bubbles: true }),
  );

beforeEach(() => {
  URL.createObjectURL = () => "blob:thumb";
  URL.revokeObjectURL = () => undefined;
});
afterEach(() => clearMocks());

describe("the review gallery", () => {
  it("shows its explanation and the two ways in before anything is opened", () => {
    mount();
    $("review-show").click();
    expect($("review").hidden).toBe(false);
    expect($("review-empty").hidden).toBe(false);
    expect($("review-gallery").hidden).toBe(true);
    expect($("review-empty").textContent).toMatch(/drop them on this window/);
    expect(($("review-export") as HTMLButtonElement).disabled).toBe(true);
  });

  it("opens a dropped folder's files as cards, with type, points and the import error", async () => {
    const { calls } = mount();
    await emit("curvelab://review", DROP);
    await flush();
    await flush();
    const listed = calls.find((c) => c.cmd === "review_list")?.payload as { request: unknown };
    expect(listed.request, "the folder is listed by its handle").toEqual({ items: ["h-folder"] });
    expect($("review").hidden).toBe(false);
    expect(cardNames()).toEqual(["bad.csv", "s1.csv", "s2.csv", "s3.csv", "s10.csv"]);
    const inspected = calls.filter((c) => c.cmd === "review_inspect");
    expect(inspected.length).toBeGreaterThan(0);
    const bad = cards()[0] as HTMLLIElement;
    expect(bad.dataset.status).toBe("unreadable");
    expect(bad.querySelector(".card-error")?.textContent).toBe(
      'Cannot be read: line 4, column 3: "1.234,5" is not a number',
    );
    const good = cards()[1] as HTMLLIElement;
    expect(good.querySelector(".card-meta")?.textContent).toBe("Bézier, second degree · 3 points");
    expect(good.getAttribute("aria-label")).toBe("s1.csv, Bézier, second degree, 3 points");
    expect($("review-status").textContent).toBe("5 submissions · 1 with a problem");
    expect(calls.some((c) => c.cmd === "review_thumbnail")).toBe(true);
    expect(
      calls.some(
        (c) => c.cmd === "review_thumbnail" && JSON.stringify(c.payload).includes("bad.csv"),
      ),
    ).toBe(false);
  });

  it("steps through the cards with the arrow keys and opens one with Enter, then comes back", async () => {
    const { calls, m } = mount();
    await emit("curvelab://review", DROP);
    await flush();
    await flush();
    expect(focused()).toBe("h-bad.csv");
    press("ArrowRight");
    expect(focused()).toBe("h-s1.csv");
    press("ArrowRight");
    press("ArrowLeft");
    press("End");
    expect(focused()).toBe("h-s10.csv");
    press("Home");
    press("ArrowRight");
    expect(cards()[1]?.getAttribute("aria-selected")).toBe("true");
    expect(cards()[1]?.tabIndex).toBe(0);
    expect(cards()[0]?.tabIndex).toBe(-1);
    press("Enter");
    await flush();
    expect(calls.find((c) => c.cmd === "open_file")?.payload).toEqual({
      request: { file: "h-s1.csv" },
    });
    expect(m.file, "a student's file is never the project's: Export asks").toBeNull();
    expect(m.curve).toBe("bezier-2");
    expect(m.points).toEqual([
      [0, 0],
      [5, 5],
      [9, 0],
    ]);
    expect($("review").hidden).toBe(true);
    expect($("review-banner").hidden).toBe(false);
    expect($("review-banner-text").textContent).toBe("Submission 2 of 5: s1.csv");
    expect(($("review-prev") as HTMLButtonElement).disabled, "bad.csv cannot be opened").toBe(true);
    $("review-next").click();
    await flush();
    expect($("review-banner-text").textContent).toBe("Submission 3 of 5: s2.csv");
    $("review-back").click();
    expect($("review").hidden).toBe(false);
    expect(cardNames().length).toBe(5);
    expect(focused()).toBe("h-s2.csv");
  });

  it("a click on a broken file says why instead of opening it", async () => {
    const { calls } = mount();
    await emit("curvelab://review", DROP);
    await flush();
    await flush();
    cards()[0]?.click();
    await flush();
    expect(calls.some((c) => c.cmd === "open_file")).toBe(false);
    expect($("review-message").textContent).toMatch(/line 4, column 3/);
    expect($("review").hidden).toBe(false);
  });

  it("with a key shows pass or fail, sorts closest first, and rescores at a new tolerance", async () => {
    const { calls } = mount();
    await emit("curvelab://review", DROP);
    await flush();
    await flush();
    $("review-key").click();
    await flush();
    await flush();
    expect(($("review-tolerance") as HTMLInputElement).value).toBe("10");
    expect(($("review-sort") as HTMLSelectElement).value).toBe("best");
    expect(cardNames()).toEqual(["s3.csv", "s1.csv", "s10.csv", "s2.csv", "bad.csv"]);
    const verdicts = cards().map((c) => c.dataset.status);
    expect(verdicts).toEqual(["pass", "pass", "fail", "fail", "unreadable"]);
    expect(cards()[0]?.querySelector(".card-verdict")?.textContent).toBe(
      "Pass · max 0.5 · mean 0.25",
    );
    expect($("review-status").textContent).toBe(
      "5 submissions · 1 with a problem · 2 pass · 2 fail",
    );
    const tol = $("review-tolerance") as HTMLInputElement;
    tol.value = "12,5";
    tol.dispatchEvent(new Event("change"));
    await flush();
    await flush();
    const last = calls.filter((c) => c.cmd === "review_inspect").at(-1);
    if (!last) throw new Error("no new read");
    expect((last.payload as { request: { tolerance: number } }).request.tolerance).toBe(12.5);
    expect(cards().map((c) => c.dataset.status)).toEqual([
      "pass",
      "pass",
      "pass",
      "fail",
      "unreadable",
    ]);
    tol.value = "-1";
    tol.dispatchEvent(new Event("change"));
    expect(tol.getAttribute("aria-invalid")).toBe("true");
    expect($("review-message").textContent).toMatch(/0 or more/);
  });

  it("exports the summary in the gallery's order", async () => {
    const { calls } = mount();
    await emit("curvelab://review", DROP);
    await flush();
    await flush();
    $("review-key").click();
    await flush();
    await flush();
    $("review-export").click();
    await flush();
    const sent = calls.find((c) => c.cmd === "review_export_summary");
    if (!sent) throw new Error("no summary was exported");
    const rows = (sent.payload as { request: { rows: Record<string, unknown>[] } }).request.rows;
    expect(rows.map((r) => r.file)).toEqual(["s3.csv", "s1.csv", "s10.csv", "s2.csv", "bad.csv"]);
    expect(rows[0]).toEqual({
      file: "s3.csv",
      curve: "bezier-2",
      points: 3,
      tolerance: 10,
      comparison: { max: 0.5, mean: 0.25, tolerance: 10, pass: true },
      error: null,
      line: null,
    });
    expect(rows[4]).toMatchObject({ file: "bad.csv", points: null, comparison: null, line: 4 });
    expect(rows[4]?.error).toBe('line 4, column 3: "1.234,5" is not a number');
    expect($("review-message").textContent).toBe("Summary written to /home/t/summary.csv");
  });

  it("keeps the editor's shortcuts away while the gallery is shown, and Escape goes back", async () => {
    mount();
    await emit("curvelab://review", DROP);
    await flush();
    await flush();
    let reached = false;
    window.addEventListener("keydown", () => {
      reached = true;
    });
    press("ArrowRight");
    expect(reached).toBe(false);
    press("Escape");
    expect($("review").hidden).toBe(true);
  });

  it("shows how far a listing is, and Cancel stops it and keeps the review as it was", async () => {
    const { calls, held } = mount({ holdListing: true });
    await emit("curvelab://review", DROP);
    await flush();
    expect($("review").hidden).toBe(false);
    expect($("review-listing").hidden, "the listing is shown").toBe(false);
    expect($("review-empty").hidden).toBe(true);
    expect(document.activeElement?.id, "Cancel has the keyboard").toBe("review-listing-cancel");
    const first = held[0] as HeldListing;
    first.progress.onmessage({ looked: 1200, found: 340 });
    expect($("review-listing-text").textContent).toBe(
      "Looking for CSV files… found: 340, entries looked at: 1200",
    );
    $("review-listing-cancel").click();
    await flush();
    expect(calls.some((c) => c.cmd === "review_stop_listing")).toBe(true);
    expect($("review-listing").hidden, "the listing is gone").toBe(true);
    expect($("review-empty").hidden, "the review is as it was: empty").toBe(false);
    expect($("review-message").textContent).toMatch(/cancelled/);
    // The shell's answer to the cancelled listing changes nothing.
    first.finish(null);
    await flush();
    expect(cards().length).toBe(0);

    // A listing that finishes starts the review of what it found.
    await emit("curvelab://review", DROP);
    await flush();
    (held[1] as HeldListing).finish(LISTED);
    await flush();
    await flush();
    expect($("review-listing").hidden).toBe(true);
    expect(cardNames().length).toBe(5);
  });

  it("a cancelled listing keeps the gallery that was shown", async () => {
    const { held } = mount({ holdListing: true });
    await emit("curvelab://review", DROP);
    await flush();
    (held[0] as HeldListing).finish(LISTED);
    await flush();
    await flush();
    await emit("curvelab://review", DROP);
    await flush();
    expect($("review-gallery").hidden, "the gallery waits under the listing").toBe(true);
    $("review-listing-cancel").click();
    await flush();
    expect($("review-gallery").hidden).toBe(false);
    expect(cardNames()).toEqual(["bad.csv", "s1.csv", "s2.csv", "s3.csv", "s10.csv"]);
  });
});
