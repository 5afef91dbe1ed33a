import { describe, expect, it } from "vitest";
import { type Message, msg } from "../i18n/message";
import { FakeBackend, flush, KINDS } from "../model/fake.test-support";
import { Model } from "../model/project";
import { mountCoordEditor } from "./coords";

function mount() {
  document.body.innerHTML = `
    <form id="coord-editor" hidden>
      <span id="coord-editor-title"></span>
      <input id="edit-x" /><input id="edit-y" />
      <button id="edit-ok" type="submit">OK</button><button id="edit-cancel" type="button">Cancel</button>
    </form>`;
  const m = new Model(new FakeBackend(), KINDS, "bezier-1");
  const said: Message[] = [];
  m.events.on("message", (n) => said.push(n.message));
  let closed = 0;
  const editor = mountCoordEditor(document, m, () => closed++);
  const el = (id: string) => document.getElementById(id) as HTMLInputElement;
  return { m, said, editor, el, closed: () => closed };
}

describe("coordinate editor", () => {
  it("shows an entry's coordinates and moves it to the typed ones as one undo step", async () => {
    const { m, editor, el, closed } = mount();
    m.place("P", [10, 20]);
    m.place("P", [100, 0]);
    await flush();
    editor.open(1);
    expect((el("coord-editor") as unknown as HTMLFormElement).hidden).toBe(false);
    expect(el("coord-editor-title").textContent).toBe("P1");
    expect([el("edit-x").value, el("edit-y").value]).toEqual(["100", "0"]);
    el("edit-x").value = "120,5";
    el("edit-y").value = "30";
    el("edit-ok").click();
    await flush();
    expect(m.points[1]).toEqual([120.5, 30]);
    expect((el("coord-editor") as unknown as HTMLFormElement).hidden).toBe(true);
    expect(closed()).toBe(1);
    await m.undo();
    expect(m.points[1]).toEqual([100, 0]);
  });

  it("says what to type when a field is not a number, and stays open", () => {
    const { m, said, editor, el, closed } = mount();
    m.place("P", [10, 20]);
    editor.open(0);
    el("edit-x").value = "ten";
    el("edit-ok").click();
    expect(said.at(-1)).toEqual(msg("msg.twoNumbers"));
    expect((el("coord-editor") as unknown as HTMLFormElement).hidden).toBe(false);
    expect(m.points[0]).toEqual([10, 20]);
    el("coord-editor").dispatchEvent(new KeyboardEvent("keydown", { key: "Escape" }));
    expect((el("coord-editor") as unknown as HTMLFormElement).hidden).toBe(true);
    expect(closed()).toBe(1);
  });
});
