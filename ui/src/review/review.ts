// The teacher's review: many submissions in a gallery, each opened in the editor on request,
// scored against an optional key, and summed up in a CSV file.
import "./review.css";
import * as api from "../api";
import { fmtNumber, onLanguage, t, tn } from "../i18n";
import { msg } from "../i18n/message";
import { parseNumber } from "../input/keyboard";
import { errorText } from "../model/edit";
import type { Model } from "../model/project";
import { errorDetail, Gallery, isUnreadable } from "./gallery";
import { canOpen, type Entry, ReviewState, type SortMode } from "./state";
import { Thumbnails } from "./thumbs";
import { buildReview, type ReviewElements } from "./view";

/** How many files one read asks for: small enough that the gallery fills in steadily. */
const BATCH = 16;
/** How many reads run at once (the machines have two cores or more). */
const READERS = 2;

/** What the rest of the app can ask of the review. */
export interface Review {
  /** Shows the gallery (empty, with its explanation, when nothing was opened yet). */
  show(): void;
  /** Starts a review of these CSV files. */
  load(files: api.Chosen[]): void;
}

/** Mounts the review screen: its toolbar button, the gallery, the strip above the canvas. */
export function mountReview(doc: Document, win: Window, model: Model): Review {
  const { els, relabel } = buildReview(doc);
  return new ReviewScreen(doc, win, model, els, relabel).mount();
}

class ReviewScreen implements Review {
  private readonly state = new ReviewState();
  private readonly thumbs: Thumbnails;
  private readonly gallery: Gallery;
  private key: api.ReviewKey | null = null;
  private tolerance = 0;
  private generation = 0;
  private reading: { done: number; total: number } | null = null;
  /** How far the listing of chosen folders is, while one runs. */
  private listing: api.ListProgress | null = null;
  /** Bumped by each listing and each Cancel: an older listing's answer is then dropped. */
  private listings = 0;
  private messageTimer: number | undefined;
  private scoreTimer: number | undefined;
  /** The submission open in the editor, while its strip is shown. */
  private opened: Entry | null = null;

  constructor(
    private readonly doc: Document,
    private readonly win: Window,
    private readonly model: Model,
    private readonly els: ReviewElements,
    private readonly relabelStatic: () => void,
  ) {
    const dark = () => win.matchMedia?.("(prefers-color-scheme: dark)").matches ?? false;
    const scale = () => ((win.devicePixelRatio || 1) >= 1.5 ? 0.5 : 0.25);
    this.thumbs = new Thumbnails(
      (file) => api.reviewThumbnail(file, scale(), dark()),
      (file, url) => this.gallery.thumbReady(file, url),
      { create: (b) => URL.createObjectURL(b), revoke: (u) => URL.revokeObjectURL(u) },
    );
    this.gallery = new Gallery(doc, els.gallery, this.state, this.thumbs, {
      open: (entry) => void this.open(entry),
    });
  }

  mount(): this {
    const { els, doc, win } = this;
    const on = (el: HTMLElement, fn: () => void) => el.addEventListener("click", fn);
    const pickFiles = () => void this.pick(api.reviewPickFiles);
    const pickFolder = () => void this.pick(api.reviewPickFolder);
    on(els.files, pickFiles);
    on(els.emptyFiles, pickFiles);
    on(els.folder, pickFolder);
    on(els.emptyFolder, pickFolder);
    on(els.close, () => this.hide());
    on(els.keyPick, () => void this.pickKey());
    on(els.keyClear, () => void this.clearKey());
    on(els.exportSummary, () => void this.exportSummary());
    on(els.listingCancel, () => this.cancelListing());
    on(els.prev, () => this.step(-1));
    on(els.next, () => this.step(1));
    on(els.backToGallery, () => this.show());
    doc.getElementById("review-show")?.addEventListener("click", () => {
      if (api.reviewAvailable()) this.show();
      else this.model.say(msg("web.reviewDesktop"), "error");
    });

    els.sort.addEventListener("change", () => {
      this.state.sort = els.sort.value as SortMode;
      this.gallery.arrange();
      this.gallery.focusCurrent();
    });
    els.tolerance.addEventListener("input", () => {
      this.win.clearTimeout(this.scoreTimer);
      this.scoreTimer = this.win.setTimeout(() => this.toleranceChanged(), 400);
    });
    els.tolerance.addEventListener("change", () => {
      this.win.clearTimeout(this.scoreTimer);
      this.toleranceChanged();
    });
    // The review has its own keys: the editor's shortcuts must not act on the hidden editor.
    els.root.addEventListener("keydown", (e) => {
      if (e.key === "Escape" && !els.root.hidden) {
        e.preventDefault();
        this.hide();
      }
      e.stopPropagation();
    });

    // Opening anything else in the editor ends the strip of the submission shown there.
    const leave = () => this.hideBanner();
    for (const id of ["open", "import", "examples-menu"])
      doc.getElementById(id)?.addEventListener("click", leave);
    win.addEventListener("keydown", (e) => {
      if ((e.ctrlKey || e.metaKey) && e.key.toLowerCase() === "o") leave();
    });
    api.onReview((d) => void this.list(d.items.map((i) => i.handle))).catch(() => undefined);
    api
      .onOpened(() => {
        leave();
        if (!els.root.hidden) this.hide();
      })
      .catch(() => undefined);
    api
      .onOpenFailed((f) => {
        if (!els.root.hidden) this.say(f.error.message, "error");
      })
      .catch(() => undefined);

    // A native dialog that closes gives the focus back to the page, not to the card it was on.
    win.addEventListener("focus", () => {
      if (!els.root.hidden && this.state.size > 0 && doc.activeElement === doc.body)
        this.gallery.focusCurrent();
    });
    win.matchMedia?.("(prefers-color-scheme: dark)").addEventListener("change", () => {
      this.thumbs.clear();
      this.gallery.redrawThumbs();
    });
    onLanguage(() => {
      this.relabelStatic();
      this.showKey();
      this.gallery.relabel();
      this.showStatus();
      this.showBanner();
      this.showListing();
    });
    this.showKey();
    this.showStatus();
    return this;
  }

  // ---- showing -------------------------------------------------------------------------------

  show(): void {
    const { els } = this;
    const app = this.doc.getElementById("app");
    if (app) app.inert = true;
    els.root.hidden = false;
    this.doc.body.dataset.review = "gallery";
    els.banner.hidden = true;
    this.showEmpty();
    if (this.listing) els.listingCancel.focus();
    else if (this.state.size > 0) this.gallery.focusCurrent();
    else els.emptyFiles.focus();
  }

  private hide(): void {
    const app = this.doc.getElementById("app");
    if (app) app.inert = false;
    this.els.root.hidden = true;
    delete this.doc.body.dataset.review;
    this.showBanner();
  }

  private showEmpty(): void {
    const none = this.state.size === 0;
    const listing = this.listing !== null;
    this.els.listing.hidden = !listing;
    this.els.empty.hidden = !none || listing;
    this.els.gallery.hidden = none || listing;
    this.els.exportSummary.disabled = none || listing;
  }

  /** The listing's words: what it found so far. */
  private showListing(): void {
    const p = this.listing;
    if (!p) return;
    this.els.listingText.textContent = t("review.listing", {
      found: fmtNumber(p.found),
      looked: fmtNumber(p.looked),
    });
  }

  private say(text: string, level: "info" | "error" = "info"): void {
    const el = this.els.message;
    el.textContent = text;
    el.className = `review-message ${level}`;
    this.win.clearTimeout(this.messageTimer);
    this.messageTimer = this.win.setTimeout(
      () => {
        el.textContent = "";
        el.className = "review-message";
      },
      level === "error" ? 12000 : 6000,
    );
  }

  private showStatus(): void {
    const c = this.state.counts();
    if (c.total === 0) {
      this.els.status.textContent = "";
      return;
    }
    const parts = [tn("review.count.files", c.total)];
    if (c.errors > 0) parts.push(tn("review.count.problems", c.errors));
    if (this.key) {
      parts.push(t("review.count.pass", { n: fmtNumber(c.pass) }));
      parts.push(t("review.count.fail", { n: fmtNumber(c.fail) }));
    }
    if (this.reading)
      parts.push(
        t("review.reading", {
          read: fmtNumber(this.reading.done),
          total: fmtNumber(this.reading.total),
        }),
      );
    this.els.status.textContent = parts.join(" · ");
    this.els.root.dataset.busy = this.reading ? "1" : "0";
  }

  private showKey(): void {
    const { els, key } = this;
    els.keyName.textContent = key ? key.name : t("review.keyNone");
    els.keyName.title = key ? key.shown : "";
    els.keyName.classList.toggle("none", !key);
    els.keyClear.hidden = !key;
    els.toleranceBox.hidden = !key;
  }

  // ---- loading -------------------------------------------------------------------------------

  private async pick(dialog: () => Promise<api.Chosen[] | null>): Promise<void> {
    let chosen: api.Chosen[] | null;
    try {
      chosen = await dialog();
    } catch (e) {
      this.say(errorText(e), "error");
      return;
    }
    if (chosen) await this.list(chosen.map((c) => c.handle));
    this.win.setTimeout(() => {
      if (this.state.size > 0 && !this.els.root.hidden && !this.listing)
        this.gallery.focusCurrent();
    }, 300);
  }

  /**
   * Lists the CSV files of chosen or dropped files and folders (by their handles), showing how
   * far it is with a Cancel button, then starts the review of what it found. The review shown
   * before stays until the listing is done, and stays as it was when it is cancelled.
   */
  private async list(items: string[]): Promise<void> {
    const listing = ++this.listings;
    this.listing = { looked: 0, found: 0 };
    this.showListing();
    this.show();
    let files: api.Chosen[] | null;
    try {
      files = await api.reviewList(items, (p) => {
        if (listing !== this.listings) return;
        this.listing = p;
        this.showListing();
      });
    } catch (e) {
      if (listing !== this.listings) return;
      this.endListing();
      this.say(errorText(e), "error");
      return;
    }
    if (listing !== this.listings) return;
    this.endListing();
    if (files) this.load(files);
  }

  /** Stops the listing under way: the shell stops looking, the review stays as it was. */
  private cancelListing(): void {
    if (!this.listing) return;
    this.listings++;
    this.endListing();
    api.reviewStopListing().catch(() => undefined);
    this.say(t("review.listingCancelled"));
  }

  private endListing(): void {
    this.listing = null;
    this.showEmpty();
    if (this.els.root.hidden) return;
    if (this.state.size > 0) this.gallery.focusCurrent();
    else this.els.emptyFiles.focus();
  }

  load(files: api.Chosen[]): void {
    this.thumbs.clear();
    this.state.setFiles(files);
    this.gallery.reset();
    this.show();
    void this.read(this.state.unread());
  }

  /** Reads (again) the files of `files` (handles), in batches, a few at a time; a newer read stops it. */
  private async read(files: string[]): Promise<void> {
    const gen = ++this.generation;
    const tolerance = this.tolerance;
    let next = 0;
    this.reading = { done: 0, total: files.length };
    this.showStatus();
    const worker = async () => {
      while (gen === this.generation && next < files.length) {
        const batch = files.slice(next, next + BATCH);
        next += batch.length;
        const got = await api.reviewInspect(batch, tolerance);
        if (gen !== this.generation) return;
        this.state.update(got);
        this.gallery.arrange();
        if (this.reading) this.reading.done += batch.length;
        this.showStatus();
      }
    };
    try {
      await Promise.all(Array.from({ length: READERS }, worker));
    } catch (e) {
      if (gen === this.generation) this.say(errorText(e), "error");
    }
    if (gen !== this.generation) return;
    this.reading = null;
    this.showStatus();
    this.showBanner();
  }

  /** Reads every file again: the key or the tolerance changed. */
  private rescore(): void {
    void this.read(this.state.items.map((e) => e.file));
  }

  // ---- key and tolerance ---------------------------------------------------------------------

  private async pickKey(): Promise<void> {
    try {
      const key = await api.reviewPickKey();
      if (!key) return;
      this.key = key;
      this.tolerance = key.tolerance;
      this.els.tolerance.value = fmtNumber(key.tolerance);
      this.els.tolerance.removeAttribute("aria-invalid");
      this.showKey();
      this.say(t("review.keyChosen", { name: key.name }));
      if (this.state.size > 0) this.rescore();
      if (this.state.sort === "name") {
        // With a key, the closest-first order is what a teacher grading wants first.
        this.state.sort = "best";
        this.els.sort.value = "best";
      }
    } catch (e) {
      this.say(errorText(e), "error");
    }
  }

  private async clearKey(): Promise<void> {
    try {
      await api.reviewSetKey(null);
      this.key = null;
      this.showKey();
      this.say(t("review.keyRemoved"));
      this.els.keyPick.focus();
      if (this.state.size > 0) this.rescore();
    } catch (e) {
      this.say(errorText(e), "error");
    }
  }

  private toleranceChanged(): void {
    const input = this.els.tolerance;
    const v = parseNumber(input.value);
    if (v === null || v < 0) {
      input.setAttribute("aria-invalid", "true");
      this.say(t("review.badTolerance"), "error");
      return;
    }
    input.removeAttribute("aria-invalid");
    if (v === this.tolerance) return;
    this.tolerance = v;
    if (this.key && this.state.size > 0) this.rescore();
  }

  // ---- summary -------------------------------------------------------------------------------

  private async exportSummary(): Promise<void> {
    const rows: api.SummaryRow[] = this.state.items.map((e) => {
      const s = e.summary;
      const unread = !s || isUnreadable(s);
      return {
        file: e.name,
        curve: s?.curve ?? null,
        points: unread ? null : s.points,
        tolerance: this.key ? this.tolerance : null,
        comparison: s?.comparison ?? null,
        // The file's name is the first column already.
        error: s?.error ? errorDetail(s) : null,
        line: s?.error?.line ?? null,
      };
    });
    try {
      const path = await api.reviewExportSummary(rows);
      if (path) this.say(t("review.exported", { path }));
    } catch (e) {
      this.say(errorText(e), "error");
    }
  }

  // ---- opening in the editor -----------------------------------------------------------------

  private async open(entry: Entry): Promise<void> {
    if (entry.summary && !canOpen(entry)) {
      this.say(errorText(entry.summary.error), "error");
      return;
    }
    try {
      // A student's file is read, never written back: it comes without a file for Export.
      const p = await api.openFile(entry.file);
      this.model.load(p);
      this.model.markSaved();
      this.model.say(msg("msg.opened", { name: p.name }));
    } catch (e) {
      this.say(errorText(e), "error");
      return;
    }
    this.state.focus = this.state.items.indexOf(entry);
    this.opened = entry;
    this.hide();
    this.doc.getElementById("canvas")?.focus();
  }

  /** Opens the previous or next submission that can be opened, from the strip. */
  private step(dir: 1 | -1): void {
    const entry = this.state.neighbour(dir);
    if (entry) void this.open(entry);
  }

  private showBanner(): void {
    const { els } = this;
    const entry = this.opened;
    if (!entry || !els.root.hidden) {
      els.banner.hidden = true;
      return;
    }
    const i = this.state.items.indexOf(entry);
    if (i < 0) {
      this.hideBanner();
      return;
    }
    const c = entry.summary?.comparison;
    const verdict = c
      ? ` · ${t(c.pass ? "review.pass" : "review.fail")} · ${t("review.distance", {
          max: fmtNumber(c.max, 2),
          mean: fmtNumber(c.mean, 2),
        })}`
      : "";
    els.bannerText.textContent = `${t("review.banner", {
      i: fmtNumber(i + 1),
      n: fmtNumber(this.state.size),
      name: entry.name,
    })}${verdict}`;
    els.banner.dataset.status = c ? (c.pass ? "pass" : "fail") : "read";
    els.prev.disabled = this.state.neighbour(-1) === null;
    els.next.disabled = this.state.neighbour(1) === null;
    els.banner.hidden = false;
  }

  private hideBanner(): void {
    this.opened = null;
    this.els.banner.hidden = true;
  }
}
