import { describe, expect, it } from "vitest";
import { Thumbnails } from "./thumbs";

/** A drawer whose pictures finish when the test says so. */
function drawer() {
  const started: string[] = [];
  const finish = new Map<string, (ok: boolean) => void>();
  const draw = (path: string) =>
    new Promise<Blob>((resolve, reject) => {
      started.push(path);
      finish.set(path, (ok) => (ok ? resolve(new Blob([path])) : reject(new Error("bad"))));
    });
  return { started, finish, draw };
}

const flush = () => new Promise((r) => setTimeout(r, 0));

function setup(concurrency = 2) {
  const d = drawer();
  const ready: [string, string | null][] = [];
  const revoked: string[] = [];
  let n = 0;
  const thumbs = new Thumbnails(
    d.draw,
    (path, url) => ready.push([path, url]),
    { create: () => `blob:${n++}`, revoke: (u) => revoked.push(u) },
    concurrency,
  );
  return { ...d, ready, revoked, thumbs };
}

describe("thumbnails", () => {
  it("draws at most `concurrency` at a time, in the order asked", async () => {
    const { thumbs, started, finish, ready } = setup(2);
    for (const p of ["a", "b", "c", "d"]) thumbs.want(p);
    expect(started).toEqual(["a", "b"]);
    expect(thumbs.pending).toBe(4);
    finish.get("a")?.(true);
    await flush();
    expect(started).toEqual(["a", "b", "c"]);
    expect(ready).toEqual([["a", "blob:0"]]);
    finish.get("b")?.(false);
    await flush();
    expect(ready).toEqual([
      ["a", "blob:0"],
      ["b", null],
    ]);
    expect(started).toEqual(["a", "b", "c", "d"]);
  });

  it("skips requests taken back before they start, and draws each picture once", async () => {
    const { thumbs, started, finish, ready } = setup(1);
    thumbs.want("a");
    thumbs.want("b");
    thumbs.want("c");
    thumbs.unwant("b");
    thumbs.want("a");
    finish.get("a")?.(true);
    await flush();
    expect(started).toEqual(["a", "c"]);
    thumbs.want("a");
    expect(ready).toEqual([
      ["a", "blob:0"],
      ["a", "blob:0"],
    ]);
    expect(thumbs.get("a")).toBe("blob:0");
    expect(started).toEqual(["a", "c"]);
  });

  it("forgets every picture on clear, and drops one that was drawing", async () => {
    const { thumbs, finish, ready, revoked } = setup(2);
    thumbs.want("a");
    finish.get("a")?.(true);
    await flush();
    thumbs.want("b");
    thumbs.clear();
    expect(revoked).toEqual(["blob:0"]);
    finish.get("b")?.(true);
    await flush();
    expect(revoked).toEqual(["blob:0", "blob:1"]);
    expect(ready).toEqual([["a", "blob:0"]]);
    expect(thumbs.get("a")).toBeUndefined();
    expect(thumbs.pending).toBe(0);
  });
});
