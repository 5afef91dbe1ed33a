// Thumbnails on demand: at most a few drawn at a time, the ones still wanted first, each once.

/** Draws the picture of a file; rejects when it cannot be drawn. */
export type Draw = (path: string) => Promise<Blob>;

/** Where a thumbnail is: its object URL, or null when it could not be drawn. */
export type Ready = (path: string, url: string | null) => void;

/** How blobs become URLs (the browser's, or a test's). */
export interface Urls {
  create(blob: Blob): string;
  revoke(url: string): void;
}

/**
 * A queue of thumbnails: `want` asks for one (when its card scrolls into view), `unwant` takes
 * back a request not yet started (it scrolled out again). Drawn pictures are kept until `clear`.
 */
export class Thumbnails {
  private readonly done = new Map<string, string | null>();
  private readonly queue: string[] = [];
  private readonly running = new Set<string>();
  private generation = 0;

  constructor(
    private readonly draw: Draw,
    private readonly ready: Ready,
    private readonly urls: Urls,
    private readonly concurrency = 2,
  ) {}

  /** The URL of a drawn thumbnail; null when it failed; undefined when not drawn yet. */
  get(path: string): string | null | undefined {
    return this.done.get(path);
  }

  /** Asks for the thumbnail of `path`; `ready` is called when it is there (at once if it is). */
  want(path: string): void {
    const have = this.done.get(path);
    if (have !== undefined) {
      this.ready(path, have);
      return;
    }
    if (this.running.has(path) || this.queue.includes(path)) return;
    this.queue.push(path);
    this.pump();
  }

  /** Takes back a request that has not started. */
  unwant(path: string): void {
    const i = this.queue.indexOf(path);
    if (i >= 0) this.queue.splice(i, 1);
  }

  /** How many are waiting or being drawn. */
  get pending(): number {
    return this.queue.length + this.running.size;
  }

  /** Forgets every picture (the theme changed, or a new review began). */
  clear(): void {
    this.generation++;
    this.queue.length = 0;
    this.running.clear();
    for (const url of this.done.values()) if (url) this.urls.revoke(url);
    this.done.clear();
  }

  private pump(): void {
    while (this.running.size < this.concurrency && this.queue.length > 0) {
      const path = this.queue.shift() as string;
      this.running.add(path);
      const gen = this.generation;
      this.draw(path)
        .then((blob) => this.urls.create(blob))
        .then(
          (url) => this.finish(gen, path, url),
          () => this.finish(gen, path, null),
        );
    }
  }

  private finish(gen: number, path: string, url: string | null): void {
    if (gen !== this.generation) {
      if (url) this.urls.revoke(url);
      return;
    }
    this.running.delete(path);
    this.done.set(path, url);
    this.ready(path, url);
    this.pump();
  }
}
