import { emit } from "@tauri-apps/api/event";
import { clearMocks, mockIPC } from "@tauri-apps/api/mocks";
import { afterEach, describe, expect, it } from "vitest";
import { wordMessage } from "../i18n/message";
import { FakeBackend, flush, KINDS } from "../model/fake.test-support";
import { Model } from "../model/project";
import { mountToolbar } from "./toolbar";

const IDS = ["open", "import", "export", "export-list", "save-image", "indices"];

function mount(calls: { cmd: string; payload: unknown }[]) {
  mockIPC(
    (cmd, payload) => {
      calls.push({ cmd, payload });
      if (cmd === "export_project")
        return { handle: "h-saved", name: "curve.csv", shown: "/home/s/curve.csv" };
      if (cmd === "open_project") return null;
      return null;
    },
    { shouldMockEvents: true },
  );
  document.body.innerHTML = `${IDS.map((id) => `<button id="${id}"></button>`).join("")}
    <select id="csv-preset"><option value="canonical"></option><option value="spreadsheet"></option></select>`;
  const m = new Model(new FakeBackend(), KINDS, "bezier-1");
  const msgs: { text: string; level: string }[] = [];
  m.events.on("message", (x) => msgs.push({ text: wordMessage(x.message), level: x.level }));
  const actions = mountToolbar(document, m);
  return { m, msgs, actions };
}

afterEach(() => clearMocks());

describe("file actions", () => {
  it("an opened drop replaces the project; a failed one says why and keeps the work", async () => {
    const { m, msgs } = mount([]);
    m.place("P", [1, 1]);
    await flush();
    await emit("curvelab://open-failed", {
      file: "bad.csv",
      error: { kind: "csv", message: "Line 4: expected a number for y." },
    });
    await flush();
    expect(msgs.at(-1)).toEqual({ text: "Line 4: expected a number for y.", level: "error" });
    expect(m.points).toEqual([[1, 1]]);
    await emit("curvelab://opened", {
      file: { handle: "h-a", name: "a.csv", shown: "/t/a.csv" },
      name: "a.csv",
      curve: "bezier-2",
      points: [
        [0, 0],
        [5, 5],
        [9, 0],
      ],
      replay: [],
    });
    await flush();
    expect(m.curve).toBe("bezier-2");
    expect(m.points.length).toBe(3);
    expect(m.dirty, "a freshly opened file has no unsaved changes").toBe(false);
  });

  it("export sends the project with the chosen preset and marks it saved", async () => {
    const calls: { cmd: string; payload: unknown }[] = [];
    const { m, actions } = mount(calls);
    m.place("P", [0, 0]);
    m.place("P", [10, 0]);
    await flush();
    (document.getElementById("csv-preset") as HTMLSelectElement).value = "spreadsheet";
    actions.exportCsv(true);
    await flush();
    const exp = calls.find((c) => c.cmd === "export_project");
    expect(exp?.payload).toEqual({
      request: {
        project: {
          curve: "bezier-1",
          points: [
            [0, 0],
            [10, 0],
          ],
          arcs: [{ step: 0.01 }],
        },
        preset: "spreadsheet",
        file: null,
        name: "curve.csv",
        lengths: false,
      },
    });
    expect(m.dirty).toBe(false);
    // With the list's s column shown, the file gets it too.
    m.lengthColumn = true;
    actions.exportCsv(true);
    await flush();
    const withS = calls.filter((c) => c.cmd === "export_project").at(-1)?.payload as {
      request: { lengths: boolean };
    };
    expect(withS.request.lengths).toBe(true);
    expect(m.file?.handle, "the file written is the project's from now on").toBe("h-saved");
  });

  it("Export writes to the opened file, and asks where once the project was replaced", async () => {
    const calls: { cmd: string; payload: unknown }[] = [];
    const { m, actions } = mount(calls);
    const exported = () => {
      const all = calls.filter((c) => c.cmd === "export_project");
      const last = all.at(-1)?.payload as { request: { file: string | null; name: string } };
      return last.request;
    };
    await emit("curvelab://opened", {
      file: { handle: "h-task1", name: "task1.csv", shown: "/home/s/task1.csv" },
      name: "task1.csv",
      curve: "bezier-1",
      points: [
        [0, 0],
        [9, 9],
      ],
      replay: [],
    });
    await flush();
    actions.exportCsv(false);
    await flush();
    expect(exported().file, "the project's own file").toBe("h-task1");
    // Another project takes its place: an example, read from text, has no file.
    m.load({
      file: null,
      name: "shape-heart.csv",
      curve: "bezier-1",
      points: [
        [1, 1],
        [2, 2],
      ],
      replay: [],
    });
    actions.exportCsv(false);
    await flush();
    expect(exported()).toMatchObject({ file: null, name: "shape-heart.csv" });
    m.reset();
    m.place("P", [0, 0]);
    m.place("P", [10, 0]);
    await flush();
    actions.exportCsv(false);
    await flush();
    expect(exported()).toMatchObject({ file: null, name: "curve.csv" });
  });
});
