#!/usr/bin/python3
"""The floor under CurveLab's drag benchmark: the same pointer moves over a bare WebKitGTK page.

No CurveLab, no Tauri: a GTK 3 window with one WebKitGTK view and a page that only marks each
pointer move and asks for the next animation frame (where it draws a dot). And beneath it, the
same moves over a plain GTK 3 drawing area, idle and redrawn every frame: how long GTK itself
takes to hand a pointer move to its window. Timed as
tests/bench/drag.bench.ts times the app: from the middle of each xdotool run that moves the
pointer, to the page's pointer handler and to the first animation frame after it, on the same
wall clock. Run by `npm run bench:ui` after the app's benchmarks; writes its rows into
docs/performance.md. Needs Xvfb, xdotool, PyGObject and WebKitGTK's introspection data
(`scripts/setup.sh --bench`).

  /usr/bin/python3 scripts/bench-webkit.py            three launches, rows into the document
  /usr/bin/python3 scripts/bench-webkit.py --page F   one launch on $DISPLAY, raw times into F
  /usr/bin/python3 scripts/bench-webkit.py --gtk F [--animate]   the same for the drawing area
"""

import glob
import json
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

REPO = Path(__file__).resolve().parent.parent
DOC = REPO / "docs" / "performance.md"
BEGIN, END = "<!-- webkit-floor:begin -->", "<!-- webkit-floor:end -->"
LAUNCHES = 3

PAGE = """<!doctype html><html><body style="margin:0;overflow:hidden;background:#fafafa">
<canvas id="c" width="1280" height="800"></canvas><script>
const handled = [], frames = [];
const ctx = document.getElementById("c").getContext("2d");
addEventListener("pointermove", (e) => {
  handled.push([performance.timeOrigin + performance.now(), e.screenX, e.screenY]);
  requestAnimationFrame(() => {
    frames.push(performance.timeOrigin + performance.now());
    ctx.fillRect(e.clientX, e.clientY, 2, 2);
  });
});
window.report = () => JSON.stringify({ handled, frames });
</script></body></html>"""


def wall_ms() -> float:
    return time.time() * 1000.0


def send_moves(sent: list, then) -> None:
    """The 150 moves of tests/bench/drag.bench.ts, each timed as the middle of xdotool's run."""
    time.sleep(2.0)  # the window is mapped and drawn
    for i in range(1, 151):
        x, y = 500 + i % 50, 400 - i // 3
        t0 = wall_ms()
        subprocess.run(["xdotool", "mousemove", str(x), str(y)], check=True)
        sent.append([(t0 + wall_ms()) / 2, x, y])
        time.sleep(0.008)
    time.sleep(0.5)
    then()


def gtk_area(out: str, animate: bool) -> None:
    """One launch of a plain GTK drawing area (redrawn every frame when `animate`)."""
    import threading

    import gi

    gi.require_version("Gtk", "3.0")
    gi.require_version("Gdk", "3.0")
    from gi.repository import Gdk, GLib, Gtk

    sent, handled = [], []

    def motion(_widget, event) -> bool:
        handled.append([wall_ms(), int(event.x_root), int(event.y_root)])
        return False

    def finish() -> bool:
        Path(out).write_text(json.dumps({"sent": sent, "handled": handled, "frames": []}))
        Gtk.main_quit()
        return False

    win = Gtk.Window()
    win.set_default_size(1280, 800)
    win.move(0, 0)
    area = Gtk.DrawingArea()
    area.add_events(Gdk.EventMask.POINTER_MOTION_MASK)
    area.connect("motion-notify-event", motion)
    win.add(area)
    win.show_all()
    if animate:
        area.add_tick_callback(lambda widget, _clock: widget.queue_draw() or True)
    threading.Thread(
        target=send_moves, args=(sent, lambda: GLib.idle_add(finish)), daemon=True
    ).start()
    Gtk.main()


def page(out: str) -> None:
    """One launch: the window, 150 moves over it, the page's times written to `out`."""
    import threading

    import gi

    gi.require_version("Gtk", "3.0")
    gi.require_version("WebKit2", "4.1")
    from gi.repository import GLib, Gtk, WebKit2

    sent = []

    def finish() -> bool:
        def done(view, result) -> None:
            value = view.evaluate_javascript_finish(result)
            Path(out).write_text(json.dumps({"sent": sent, **json.loads(value.to_string())}))
            Gtk.main_quit()

        view.evaluate_javascript("report()", -1, None, None, None, done)
        return False

    win = Gtk.Window()
    win.set_default_size(1280, 800)
    win.move(0, 0)
    view = WebKit2.WebView()
    view.load_html(PAGE, "http://localhost/")
    win.add(view)
    win.show_all()
    threading.Thread(
        target=send_moves, args=(sent, lambda: GLib.idle_add(finish)), daemon=True
    ).start()
    Gtk.main()


def percentile(values: list, p: float) -> float:
    return values[min(len(values) - 1, int(p / 100 * len(values)))]


def answered(raw: dict) -> list:
    """For each sent move that reached the window: (when it was sent, when it was handled), the
    handled move being the first one at or after it (matched by position), as drag.bench.ts."""
    sent = raw["sent"]
    index = {(x, y): i for i, (_, x, y) in enumerate(sent)}
    handled = [(at, index[(x, y)]) for at, x, y in raw["handled"] if (x, y) in index]
    out = []
    for i, (at, _, _) in enumerate(sent):
        h = next((h for h in handled if h[1] >= i), None)
        if h is not None:
            out.append((at, h[0]))
    return out


def row(what: str, raw: dict) -> str:
    """A row of the drag table for one launch (the columns of tests/bench/drag.bench.ts)."""
    frames = raw["frames"]
    ms, to_handler, first = [], [], 0
    for at, handled in answered(raw):
        frame = next((f for f in frames if f >= handled), None)
        if frame is None:
            continue
        ms.append(frame - at)
        to_handler.append(handled - at)
        if next((f for f in frames if f >= at), None) == frame:
            first += 1
    if len(ms) < 5:
        sys.exit(f"bench-webkit: only {len(ms)} moves reached the page")
    ms.sort()
    to_handler.sort()
    return (
        f"| {what} | — | {len(ms)} | {percentile(to_handler, 50):.1f} | {percentile(ms, 50):.1f} "
        f"| {percentile(ms, 95):.1f} | {ms[-1]:.1f} | {100 * first / len(ms):.0f} % | ±0 |"
    )


def gtk_row(what: str, raws: list) -> str:
    """A row of the drawing-area table: all launches of one kind together."""
    ms = sorted(handled - at for raw in raws for at, handled in answered(raw))
    if len(ms) < 5:
        sys.exit(f"bench-webkit: only {len(ms)} moves reached the drawing area")
    return (
        f"| {what} | {len(ms)} | {percentile(ms, 50):.1f} | {percentile(ms, 95):.1f} "
        f"| {ms[-1]:.1f} |"
    )


def launches() -> list:
    """Runs the page LAUNCHES times on a display of its own; the raw times of each."""
    read, write = os.pipe()
    xvfb = subprocess.Popen(
        ["Xvfb", "-displayfd", str(write), "-screen", "0", "1280x800x24", "-nolisten", "tcp"],
        pass_fds=(write,),
        stderr=subprocess.DEVNULL,
    )
    os.close(write)
    with os.fdopen(read) as f:
        display = ":" + f.readline().strip()
    env = dict(os.environ, DISPLAY=display)
    # As the app does on a machine without a GPU render node (src-tauri/src/lib.rs).
    if not glob.glob("/dev/dri/renderD*"):
        env.setdefault("WEBKIT_DISABLE_DMABUF_RENDERER", "1")
    out = {"page": [], "idle": [], "animate": []}

    def run(kind: str, args: list) -> None:
        with tempfile.TemporaryDirectory() as tmp:
            file = os.path.join(tmp, "times.json")
            subprocess.run([sys.executable, __file__, *args[:1], file, *args[1:]], env=env,
                           check=True, timeout=120)
            out[kind].append(json.loads(Path(file).read_text()))

    try:
        for _ in range(LAUNCHES):
            run("page", ["--page"])
            run("idle", ["--gtk"])
            run("animate", ["--gtk", "--animate"])
    finally:
        xvfb.terminate()
    return out


def main() -> None:
    if sys.argv[1:2] == ["--page"]:
        page(sys.argv[2])
        return
    if sys.argv[1:2] == ["--gtk"]:
        gtk_area(sys.argv[2], "--animate" in sys.argv[3:])
        return
    times = launches()
    rows = [row(f"a bare WebKitGTK page, no CurveLab (launch {k + 1})", raw)
            for k, raw in enumerate(times["page"])]
    gtk_rows = [
        gtk_row("a plain GTK 3 drawing area, idle", times["idle"]),
        gtk_row("the same, redrawn every frame", times["animate"]),
    ]
    print("\n".join(rows + gtk_rows))
    webkit = subprocess.run(["dpkg-query", "-W", "-f=${Version}", "libwebkit2gtk-4.1-0"],
                            capture_output=True, text=True).stdout.strip() or "unknown"
    section = "\n".join([
        BEGIN,
        "### The same moves over a bare WebKitGTK page",
        "",
        "`scripts/bench-webkit.py` (run by `npm run bench:ui` after the app): a GTK 3 window with",
        "one WebKitGTK view and a page that only marks each pointer move and draws a dot at the",
        "next animation frame. No CurveLab, no Tauri. Timed as the table above, to that frame;",
        f"WebKitGTK {webkit}, its own Xvfb display, one row per launch.",
        f"Measured on {time.strftime('%Y-%m-%d', time.gmtime())}, load average"
        f" {os.getloadavg()[0]:.1f} at the end.",
        "",
        "| page | re-plotted | moves | to the handler, median ms | median ms | p95 ms | max ms"
        " | shown at the next redraw | clocks within |",
        "| --- | --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: |",
        *rows,
        "",
        "Beneath it, the same moves over a plain GTK 3 drawing area (no WebKit): from the move",
        "sent to its `motion-notify-event`, all launches together. Redrawn every frame, GTK holds",
        "a pointer move until its next frame, as it does for the page above: a WebKitGTK view",
        "redraws its window whenever the page draws.",
        "",
        "| window | moves | to the handler, median ms | p95 ms | max ms |",
        "| --- | ---: | ---: | ---: | ---: |",
        *gtk_rows,
        END,
    ])
    text = DOC.read_text()
    if BEGIN in text:
        text = text[: text.index(BEGIN)] + section + text[text.index(END) + len(END):]
    else:
        anchor = "<!-- drag:end -->"
        at = text.index(anchor) + len(anchor)
        text = text[:at] + "\n\n" + section + text[at:]
    DOC.write_text(text)


if __name__ == "__main__":
    main()
