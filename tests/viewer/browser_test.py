#!/usr/bin/env python3
"""The viewer page in a real browser (headless Chromium, DevTools protocol over a pipe; no network).

  browser_test.py ARMTRAJ_CLI CHROMIUM

Plans the paper task into a temporary folder and opens its viewer.html: zero console errors, zero network requests
besides the page itself, a canvas that is not blank, screenshots at t = 0 and t = T/2 that differ where the arm is,
the drawn TCP of every result equal to `armtraj fk` of its trajectory (the CSV's exact samples) within 1e-6 m, a plot
cursor that follows playback, a click on a plot that moves the scene to that instant, the page at most 2 MB. Then a
URDF robot with odd names (quotes, </script>, unicode) and visual geometry: nothing injected, the names shown as given.
Last the experiment's report.html (3 seeds): its charts hold the numbers of the CSV tables of the same run.
The UR5e in the foundry cell: its objects drawn, the casting held from pick to place only. Prints the opening time
(measured, not asserted). With ARMTRAJ_VIEWER_SCREENSHOT=PATH it saves the cell page's screenshot there
(docs/images/viewer.png is made so: make viewer-screenshot)."""
import csv
import io
import json
import os
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path
from xml.sax.saxutils import quoteattr

import numpy as np
from PIL import Image

sys.path.insert(0, str(Path(__file__).resolve().parent))
from cdp import Browser  # noqa: E402

CLI, CHROMIUM = sys.argv[1], sys.argv[2]
MAX_PAGE_BYTES = 2 * 1024 * 1024
failures = []


def check(condition, what):
    print(("ok   " if condition else "FAIL ") + what)
    if not condition:
        failures.append(what)


def run(*args):
    p = subprocess.run([CLI, *args], capture_output=True, text=True, timeout=600)
    if p.returncode != 0:
        raise RuntimeError(f"armtraj {' '.join(args)}: exit {p.returncode}: {p.stderr}")
    return p.stdout


def image(png):
    return np.asarray(Image.open(io.BytesIO(png)).convert("RGB")).astype(np.int16)


def crop(img, box, scale=1.0):
    x0, y0 = max(0, int(box["left"] * scale)), max(0, int(box["top"] * scale))
    x1, y1 = min(img.shape[1], int(box["right"] * scale)), min(img.shape[0], int(box["bottom"] * scale))
    return img[y0:y1, x0:x1]


def union(a, b):
    return {"left": min(a["left"], b["left"]), "top": min(a["top"], b["top"]),
            "right": max(a["right"], b["right"]), "bottom": max(a["bottom"], b["bottom"])}


def trajectory_rows(path):
    """The CSV's samples: t and q per joint (exact doubles: the CSV prints shortest round-trip forms)."""
    with open(path, newline="") as f:
        rows = [r for r in csv.reader(line for line in f if not line.startswith("#"))]
    header, body = rows[0], rows[1:]
    n = sum(1 for h in header if h.startswith("q_"))
    return [(float(r[0]), [float(x) for x in r[1:1 + n]]) for r in body]


def open_page(browser, page):
    start = time.monotonic()
    browser.navigate(page.as_uri())
    while not browser.evaluate("!!(window.armtrajViewer && window.armtrajViewer.ready)"):
        time.sleep(0.01)
        if time.monotonic() - start > 300:  # a loaded machine (ctest -j) can be slow; the time is reported
            raise TimeoutError("the viewer did not become ready")
    return time.monotonic() - start


def paper_page(tmp, browser):
    out = tmp / "paper"
    run("plan", "--out", str(out), "--quiet")
    page = out / "viewer.html"
    size = page.stat().st_size
    check(size <= MAX_PAGE_BYTES, f"paper task page {size} bytes <= 2 MB")
    seconds = open_page(browser, page)
    v = "window.armtrajViewer"
    print(f"opening time: {seconds * 1000:.0f} ms until ready ({browser.evaluate(v + '.loadMs'):.0f} ms in the "
          "viewer's script)")
    names = browser.evaluate(v + ".results")
    check(names == ["baseline", "gkso", "pso", "ipso"], f"every result offered: {names}")

    # Not blank, and the arm moves: t = 0 against t = T/2 where the arm is.
    dpr = browser.evaluate("window.devicePixelRatio")
    T = browser.evaluate(v + ".duration()")
    browser.evaluate(v + ".setTime(0)")
    box0 = browser.evaluate(v + ".armBox()")
    shot0 = image(browser.screenshot())
    canvas = browser.evaluate(v + ".canvas()")
    region = crop(shot0, canvas, dpr)
    colours = len(np.unique(region.reshape(-1, 3), axis=0))
    check(region.size > 0 and region.std() > 5 and colours > 50, f"canvas not blank ({colours} colours)")
    browser.evaluate(f"{v}.setTime({T / 2})")
    box1 = browser.evaluate(v + ".armBox()")
    shot1 = image(browser.screenshot())
    arm = union(box0, box1)
    moved = np.abs(crop(shot0, arm, dpr) - crop(shot1, arm, dpr)).max(axis=2) > 30
    check(moved.mean() > 0.01, f"t = 0 and t = T/2 differ where the arm is ({100 * moved.mean():.1f} % of its pixels)")

    # The drawn TCP of every result against armtraj fk of the trajectory at the same instants.
    worst = 0.0
    for i, name in enumerate(names):
        browser.evaluate(f"{v}.select({i}, -1)")
        rows = trajectory_rows(out / f"trajectory_{name}.csv")
        picks = [0, len(rows) // 4, len(rows) // 2, (3 * len(rows)) // 4, len(rows) - 1, 1234 % len(rows)]
        for k in picks:
            t, q = rows[k]
            drawn = browser.evaluate(f"{v}.tcp({json.dumps(t)})")
            fk = json.loads(run("fk", "--q", ",".join(repr(x) for x in q), "--json"))["position"]
            worst = max(worst, max(abs(a - b) for a, b in zip(drawn, fk)))
    check(worst <= 1e-6, f"drawn TCP = armtraj fk within 1e-6 m for every result (worst {worst:.2e} m)")

    # The cursor follows playback; a click on a plot jumps there.
    browser.evaluate(f"{v}.select(1, -1)")
    browser.evaluate(f"{v}.setTime(0)")
    before = browser.evaluate(v + ".cursor()")
    browser.evaluate(v + ".play(2)")
    waited = time.monotonic()
    while browser.evaluate(v + ".time()") < 0.3 and time.monotonic() - waited < 30:  # software WebGL: slow frames
        browser.pump(0.1)
    t_now = browser.evaluate(v + ".pause()")
    after = browser.evaluate(v + ".cursor()")
    px_per_s = (after[0]["px"] - before[0]["px"]) / t_now if t_now > 0 else 0
    check(t_now > 0.05 and all(a["px"] > b["px"] for a, b in zip(after, before)),
          f"cursors moved with playback (t = {t_now:.3f} s)")
    check(all(abs(a["t"] - t_now) < 2 / max(px_per_s, 1e-9) for a in after), "each cursor drawn at the scene time")
    target = 0.3 * browser.evaluate(v + ".duration()")
    point = browser.evaluate(f"{v}.plotPoint(1, {target})")
    browser.click(point["x"], point["y"])
    jumped = browser.evaluate(v + ".time()")
    check(abs(jumped - target) < 0.02 * T, f"click on the velocity plot at {target:.3f} s moved the scene to {jumped:.3f} s")

    # Two results side by side.
    browser.evaluate(f"{v}.select(1, 2)")
    browser.evaluate(f"{v}.setTime({T / 3})")
    captions = browser.evaluate("Array.from(document.querySelectorAll('#captions span')).map(s => s.textContent)")
    check(len(captions) == 2 and captions[0].startswith("gkso") and captions[1].startswith("pso"),
          f"side by side: {captions}")
    # The page regenerated from the folder is the same page.
    written = page.read_bytes()
    run("view", str(out))
    check(page.read_bytes() == written, "armtraj view DIR writes the same page again")


def cell_page(tmp, browser):
    """The UR5e in the foundry cell (examples/ur5e_cell_task.yaml): its objects drawn, the casting held only from the
    pick to the place, the drawn TCP = armtraj fk; the README's screenshot comes from here."""
    source = Path(os.environ.get("ARMTRAJ_SOURCE_DIR", Path(__file__).resolve().parents[2]))
    out = tmp / "cell"
    run("plan", "--task", str(source / "examples" / "ur5e_cell_task.yaml"), "--out", str(out), "--quiet")
    scene = json.loads((out / "viewer_scene.json").read_text(encoding="utf-8"))
    open_page(browser, out / "viewer.html")
    v = "window.armtrajViewer"
    counts = browser.evaluate(v + ".counts()")
    check(counts["objects"] == len(scene["cell"]["objects"]) > 0, f"cell: {counts['objects']} objects drawn")
    part = scene["cell"]["part"]
    browser.evaluate(f"{v}.select(0, -1)")
    instants = scene["results"][0]["passes"] or [max(a[k] for a in scene["results"][0]["arrivals"])
                                                 for k in range(len(scene["waypoints"]))]
    held_at = (instants[part["from"]] + instants[part["to"]]) / 2
    browser.evaluate(f"{v}.setTime({held_at})")
    held = browser.evaluate(v + ".counts()")["part"]
    browser.evaluate(f"{v}.setTime({instants[part['from']] / 2})")
    before = browser.evaluate(v + ".counts()")["part"]
    check(held is True and (part["from"] == 0 or before is False), "the casting drawn from the pick to the place only")
    rows = trajectory_rows(out / f"trajectory_{scene['results'][0]['name']}.csv")
    t, q = rows[len(rows) // 3]
    drawn = browser.evaluate(f"{v}.tcp({json.dumps(t)})")
    urdf = source / "examples" / "robots" / "ur5e.urdf"
    fk = json.loads(run("fk", "--robot", str(urdf), "--q", ",".join(repr(x) for x in q), "--json"))["position"]
    check(max(abs(a - b) for a, b in zip(drawn, fk)) <= 1e-6, "cell: drawn TCP = armtraj fk")
    if os.environ.get("ARMTRAJ_VIEWER_SCREENSHOT"):
        best = min((r["cycle_s"], i) for i, r in enumerate(scene["results"]) if r["within_limits"])[1]
        browser.evaluate(f"{v}.select({best}, -1)")
        browser.evaluate(f"{v}.setTime({0.45 * browser.evaluate(v + '.duration()')})")
        Path(os.environ["ARMTRAJ_VIEWER_SCREENSHOT"]).write_bytes(browser.screenshot())


ODD = '</script><script>window.injected=1</script> "q\'s" ✓ Grüße'
TASK_ODD = '<!--<script>window.injected=2 "q\'s" ✓ Grüße &amp; \\u003c'  # a task name holds no '/' (a folder name)


def odd_urdf(path):
    """A 2-joint URDF whose every name is odd, with visual geometry (box, cylinder, sphere)."""
    link = lambda i, geometry: (f'<link name={quoteattr(f"{ODD} link{i}")}><visual><geometry>{geometry}</geometry>'
                                "</visual></link>")
    joint = lambda i, parent, child: (
        f'<joint name={quoteattr(f"{ODD} joint{i}")} type="revolute"><parent link={quoteattr(f"{ODD} link{parent}")}/>'
        f'<child link={quoteattr(f"{ODD} link{child}")}/><origin xyz="0 0 0.3"/><axis xyz="0 1 0"/>'
        '<limit lower="-2" upper="2" velocity="1" effort="0"/></joint>')
    path.write_text(f'<robot name={quoteattr(ODD + " robot")}>' + link(0, '<box size="0.2 0.2 0.1"/>') +
                    link(1, '<cylinder radius="0.04" length="0.3"/>') + link(2, '<sphere radius="0.05"/>') +
                    joint(1, 0, 1) + joint(2, 1, 2) + "</robot>", encoding="utf-8")


def odd_page(tmp, browser):
    urdf = tmp / "odd.urdf"
    odd_urdf(urdf)
    task = tmp / "odd_task.yaml"
    task.write_text(json.dumps({"name": TASK_ODD, "robot": str(urdf), "waypoints": {"joint": [
        [0.0, 0.0], [1.0, -0.5], [-0.5, 0.8]]}, "limits": {"velocity": 1.0, "acceleration": 2.0}}), encoding="utf-8")
    out = tmp / "odd"
    run("plan", "--task", str(task), "--out", str(out), "--quiet")
    open_page(browser, out / "viewer.html")
    v = "window.armtrajViewer"
    check(browser.evaluate("window.injected === undefined"), "no name injected a script")
    check(browser.evaluate("document.scripts.length") == 5, "the page's five script elements, no more")
    check(browser.evaluate("document.title") == "armtraj · " + TASK_ODD, "task name shown as given")
    cells = browser.evaluate("Array.from(document.querySelectorAll('#state td')).map(c => c.textContent)")
    check(f"{ODD} joint1" in cells and f"{ODD} joint2" in cells, "joint names shown as given")
    check(browser.evaluate("document.getElementById('footer').textContent").find("visual geometry") >= 0,
          "the URDF's visual geometry drawn")
    T = browser.evaluate(v + ".duration()")
    drawn = browser.evaluate(f"{v}.tcp({T})")
    fk = json.loads(run("fk", "--robot", str(urdf), "--q", "-0.5,0.8", "--json"))["position"]
    check(max(abs(a - b) for a, b in zip(drawn, fk)) <= 1e-6, "odd robot: drawn TCP at the end = armtraj fk")


def experiment_page(tmp, browser):
    """The experiment's report.html: every cell's charted medians and boxes against the CSV tables the same run wrote."""
    out = tmp / "experiment"
    run("experiment", "--seeds", "3", "--out", str(out), "--quiet")
    browser.navigate((out / "report.html").as_uri())
    while not browser.evaluate("!!(window.armtrajReport && window.armtrajReport.ready)"):
        time.sleep(0.01)
    r = "window.armtrajReport"
    cells = browser.evaluate(r + ".cells")
    with open(out / "fig9_convergence_iterations.csv", newline="") as f:
        bands = list(csv.DictReader(f))
    with open(out / "table5_final_times.csv", newline="") as f:
        finals = [row for row in csv.DictReader(f) if row["config"] == "50x50"]
    worst = 0.0
    for i, cell in enumerate(cells):
        mode, group = cell.split(" · ")
        browser.evaluate(f"{r}.select({i})")
        medians, boxes = browser.evaluate(r + ".medians()"), browser.evaluate(r + ".boxes()")
        for algorithm, curve in medians.items():
            want = [(float(b["iteration"]), float(b["median"])) for b in bands
                    if b["mode"] == mode and b["group"] == group and b["algorithm"] == algorithm]
            check(len(want) == len(curve), f"{cell} {algorithm}: {len(curve)} convergence points charted")
            worst = max([worst] + [abs(a[1] - b[1]) for a, b in zip(curve, want)])
            row = next(x for x in finals if x["mode"] == mode and x["group"] == group and x["algorithm"] == algorithm)
            q1, median, q3 = boxes[algorithm]
            worst = max(worst, abs(q1 - float(row["q1"])), abs(median - float(row["median"])), abs(q3 - float(row["q3"])))
    check(len(cells) == 7 and worst <= 1e-12, f"experiment report: {len(cells)} cells, charts = CSV tables (worst {worst:.1e} s)")


def main():
    tmp = Path(tempfile.mkdtemp(prefix="armtraj_viewer_"))
    browser = None
    try:
        browser = Browser(CHROMIUM, str(tmp / "profile"))
        paper_page(tmp, browser)
        cell_page(tmp, browser)
        odd_page(tmp, browser)
        experiment_page(tmp, browser)
        errors, requests = browser.errors(), browser.requests()
        pages = {(tmp / d / f).as_uri() for d, f in (("paper", "viewer.html"), ("cell", "viewer.html"),
                                                      ("odd", "viewer.html"),
                                                      ("experiment", "report.html"))}
        others = [u for u in requests if u not in pages]
        check(not errors, f"no console errors ({errors[:3]})")
        check(not others, f"no network requests besides the pages ({others[:3]})")
    finally:
        if browser:
            browser.close()
        shutil.rmtree(tmp, ignore_errors=True)
    print(f"{len(failures)} failures")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
