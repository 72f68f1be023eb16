#!/usr/bin/python3
"""Checks of the interactive pages (apps/view/auvview.py), run by ctest (tests/view/CMakeLists.txt).

  check_view.py data SOURCE_DIR AUVSIM AUVVIEW
      no browser: the page of a real run holds the path flown (a scenario from another folder
      and a --set override), a long log is decimated and says so, the three_wp page's size,
      hostile inputs (one message, exit 2, nothing written), missing libraries (exit 4, or a
      note with --skip-missing-libraries), the data cannot end its <script> element.
  check_view.py run SOURCE_DIR AUVSIM ARTEFACTS
      a real run's page (written by auvsim itself) in headless Chromium with every request
      refused: no console error and no request; the 3-D canvas and every plot drawn; the slider
      moved to the time of the largest |y_e| puts the marker at that logged position and each
      plot's cursor at that time; a --set override's waypoints in the page's table; markup in
      the scenario's name shown as text. Screenshot: ARTEFACTS/view_run.png.
  check_view.py campaign SOURCE_DIR AUVCAMPAIGN ARTEFACTS
      a campaign with failed runs: tracks drawn, histograms and scatter drawn, a failed run
      picked from its row and a run picked by clicking its scatter point. Screenshot:
      ARTEFACTS/view_campaign.png.
  check_view.py size SOURCE_DIR AUVCAMPAIGN AUVVIEW ARTEFACTS
      the page of a 1,000-run campaign of three_wp, with its tracks, under 10 MB.
  check_view.py docs SOURCE_DIR ARTEFACTS
      the screenshots and figures above into docs/img/ and docs/figures.md (the target
      view_docs_screenshots), each PNG carrying the hash of the page sources that drew it.
  check_view.py docs-check SOURCE_DIR
      the screenshots in docs/ were drawn by the page sources as they are now.

Exit 0 pass, 1 fail (the reasons printed), 77 skip (no chromium: the browser modes only).
Page sizes and the time to interactive go to ARTEFACTS/view_figures.json (measured, not checked).
"""

import csv
import json
import math
import os
import re
import shutil
import subprocess
import sys
import tempfile

sys.dont_write_bytecode = True
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import cdp  # noqa: E402

SKIP = 77
failures = []
WIDTH = 1400


def check(cond, what):
    if not cond:
        failures.append(what)
        print("FAIL:", what)
    return cond


def run(cmd, cwd=None, env=None, timeout=600):
    return subprocess.run([str(c) for c in cmd], capture_output=True, text=True, timeout=timeout, cwd=cwd, env=env)


def read_log(path):
    """log.csv as {column: [float]} by name (the text columns as text)."""
    with open(path, newline="", encoding="utf-8") as f:
        rows = list(csv.DictReader(f))
    out = {}
    for k in rows[0]:
        try:
            out[k] = [float(r[k]) for r in rows]
        except ValueError:
            out[k] = [r[k] for r in rows]
    return out


def page_data(path):
    """The JSON the page draws from (its data element)."""
    with open(path, encoding="utf-8") as f:
        text = f.read()
    m = re.search(r'<script type="application/json" id="auvview-data">(.*?)</script>', text, re.S)
    return json.loads(m.group(1)) if m else None


def fly(auvsim, scenario, out, *sets, cwd=None, extra=()):
    r = run([auvsim, scenario, "--out", out, "--quiet", "--no-plots", *extra,
             *[a for s in sets for a in ("--set", s)]], cwd=cwd)
    check(r.returncode in (0, 1), f"auvsim {os.path.basename(scenario)} {sets}: exit {r.returncode}: {r.stderr.strip()}")
    return r


def record_figures(artefacts, **figures):
    path = os.path.join(artefacts, "view_figures.json")
    doc = {}
    if os.path.exists(path):
        with open(path, encoding="utf-8") as f:
            doc = json.load(f)
    doc.update(figures)
    with open(path, "w", encoding="utf-8") as f:
        json.dump(doc, f, indent=1, sort_keys=True)


# ---------------------------------------------------------------------------------------------
# Pixels of a screenshot (Pillow, which Debian's matplotlib depends on)


def load_png(path):
    from PIL import Image

    return Image.open(path).convert("RGB")


def png_of_data_url(url):
    import base64
    import io

    from PIL import Image

    return Image.open(io.BytesIO(base64.b64decode(url.split(",", 1)[1]))).convert("RGB")


def near(c, ref, tol):
    return abs(c[0] - ref[0]) + abs(c[1] - ref[1]) + abs(c[2] - ref[2]) <= tol


def drawn_in(c, ref, min_alpha=0.35, tol=45):
    """Whether pixel c is colour `ref` drawn over white with an opacity of at least min_alpha
    (a line a pixel wide is spread over two by antialiasing): the least-squares alpha of
    c = 255 - alpha (255 - ref), each channel within tol of that blend."""
    d = [255 - r for r in ref]
    norm = sum(x * x for x in d)
    if norm == 0:
        return False
    alpha = sum((255 - p) * x for p, x in zip(c, d)) / norm
    return alpha >= min_alpha and all(abs(p - (255 - alpha * x)) <= tol for p, x in zip(c, d))


def count_drawn(img, rect, colours):
    """Pixels within `rect` drawn in one of `colours` (over a white background)."""
    x0, y0 = max(0, int(rect[0])), max(0, int(rect[1]))
    x1, y1 = min(img.width, int(rect[0] + rect[2])), min(img.height, int(rect[1] + rect[3]))
    if x1 <= x0 or y1 <= y0:
        return 0
    return sum(1 for c in img.crop((x0, y0, x1, y1)).getdata() if any(drawn_in(c, ref) for ref in colours))


def count_near(img, rect, colours, tol=90):
    """Pixels within `rect` (x, y, w, h) whose colour is within `tol` (sum of channel
    differences) of one of `colours`."""
    x0, y0 = max(0, int(rect[0])), max(0, int(rect[1]))
    x1, y1 = min(img.width, int(rect[0] + rect[2])), min(img.height, int(rect[1] + rect[3]))
    if x1 <= x0 or y1 <= y0:
        return 0
    n = 0
    for c in img.crop((x0, y0, x1, y1)).getdata():
        if any(near(c, ref, tol) for ref in colours):
            n += 1
    return n


def distinct_colours(img, rect):
    crop = img.crop((int(rect[0]), int(rect[1]), int(rect[0] + rect[2]), int(rect[1] + rect[3])))
    return len(set(crop.getdata()))


def hexrgb(h):
    h = h.lstrip("#")
    return tuple(int(h[i:i + 2], 16) for i in (0, 2, 4))


BLUE = hexrgb("#1f6feb")      # the actual value of each time plot (auvview_run.js)
RED = hexrgb("#cf222e")       # V_e, failed runs, limits
CURSOR = hexrgb("#d63384")    # the time cursor (auvview.css --cursor)
MARKER = hexrgb("#ff8c00")    # the vehicle marker, the run picked


# ---------------------------------------------------------------------------------------------
# Browser pages


def open_page(browser, page):
    """Load the page and wait until it is interactive; also sets browser.page_cpu_s, the CPU
    time the browser spent from the navigation until then (polling included, a few ms)."""
    url = "file://" + os.path.abspath(page)
    browser.events.clear()
    cpu0 = browser.cpu_seconds()
    browser.navigate(url)
    ready = browser.wait_for("window.auvview && window.auvview.ready === true", timeout_s=120)
    browser.page_cpu_s = browser.cpu_spent(cpu0, browser.cpu_seconds())
    check(ready, f"{os.path.basename(os.path.dirname(page))}: the page did not become interactive within 120 s")
    browser.pump(0.5)
    return url, ready


def full_screenshot(browser, path):
    h = browser.evaluate("document.documentElement.scrollHeight")
    browser.screenshot(path, WIDTH, h)
    browser.pump(0.3)
    return load_png(path)


def check_no_problems(browser, url, what):
    problems = browser.problems(url)
    check(not problems, f"{what}: {len(problems)} console errors or requests: " + "; ".join(problems[:5]))


def chromium_version(exe):
    r = run([exe, "--version"])
    m = re.search(r"Chromium ([0-9.]+)", r.stdout)
    return m.group(1) if m else ""


def chromium_or_skip():
    """The browser; without one the test says so and reports itself skipped."""
    exe = cdp.find_chromium()
    if not exe:
        print("skipped: no chromium (Debian package chromium: cmake/deps.sh test)")
    return exe


def check_run_browser(src, auvsim, artefacts):
    exe = chromium_or_skip()
    if not exe:
        return SKIP
    with tempfile.TemporaryDirectory(prefix="auvlos_view_") as d:
        out = os.path.join(d, "three_wp")
        fly(auvsim, os.path.join(src, "scenarios", "three_wp.yaml"), out)
        page = os.path.join(out, "view.html")
        if not check(os.path.exists(page), "auvsim did not write view.html"):
            return 1
        log = read_log(os.path.join(out, "log.csv"))
        k = max(range(len(log["t_s"])), key=lambda i: abs(log["y_e_m"][i]))
        t_peak, pos = log["t_s"][k], (log["x_m"][k], log["y_m"][k], log["z_m"][k])
        with cdp.Browser(exe) as b:
            b.open_page(WIDTH, 1000)
            url, ready = open_page(b, page)
            if not ready:
                return 1
            check_no_problems(b, url, "run page")
            ready_ms = b.evaluate("window.auvview.readyMs")
            ready_cpu_s = b.page_cpu_s
            charts = b.evaluate("auvview.charts().map(c => c.id)")
            want = ["errors", "lyapunov", "depth", "heading", "pitch", "speed", "roll", "rudder", "stern",
                    "propeller", "nav"]
            check(charts == want, f"run page charts {charts}, expected {want}")
            # Move the slider (as a person does: its value, then its input event).
            b.evaluate(f"(() => {{ const s = document.getElementById('time-slider'); s.value = '{t_peak!r}';"
                       "s.dispatchEvent(new Event('input', {bubbles: true})); })()")
            b.pump(0.5)
            check(abs(b.evaluate("auvview.time()") - t_peak) < 1e-9,
                  f"slider at {t_peak} s: the page's time is {b.evaluate('auvview.time()')}")
            frame = b.evaluate("auvview.frame")
            world = b.evaluate("auvview.marker().world")
            # The page's world is east-north-up about (n0, e0), depth times its exaggeration.
            ned = (world[1] + frame["n0"], world[0] + frame["e0"], -world[2] / frame["vertical"])
            err = max(abs(a - b_) for a, b_ in zip(ned, pos))
            check(err <= 1e-3, f"marker at {ned}, the log has {pos} at t = {t_peak} s (off by {err:.4f} m)")
            cursors = b.evaluate("auvview.charts()")
            for c in cursors:
                x0, x1 = c["xRange"]
                area = c["area"]
                t_px = x0 + (c["cursorLeft"] - area["x"]) / area["w"] * (x1 - x0)
                px = (x1 - x0) / area["w"]
                check(c["cursorShown"], f"{c['id']}: no cursor shown")
                check(abs(t_px - t_peak) <= px, f"{c['id']}: cursor at {t_px:.2f} s, the slider at {t_peak} s")
            img = full_screenshot(b, os.path.join(artefacts, "view_run.png"))
            canvas = b.evaluate("auvview.canvas()")
            rect = (canvas["x"], canvas["y"], canvas["width"], canvas["height"])
            check(distinct_colours(img, rect) > 300, "the 3-D canvas looks blank")
            # The marker in the 3-D drawing itself (the canvas, without the labels over it).
            sx, sy = b.evaluate(f"auvview.sceneScreen({pos[0]}, {pos[1]}, {pos[2]})")
            drawing = png_of_data_url(b.evaluate("auvview.canvasPng()"))
            n = count_near(drawing, (sx - 6, sy - 6, 13, 13), [MARKER], 120)
            check(n >= 8, f"no vehicle marker drawn at the logged position ({sx:.0f}, {sy:.0f} px in the canvas): "
                          f"{n} of its pixels")
            # Each time plot: its series drawn, and its cursor line in the picture at t_peak.
            for c in cursors:
                r = c["rect"]
                plot = (r["x"] + c["area"]["x"], r["y"] + c["area"]["y"], c["area"]["w"], c["area"]["h"])
                colours = [hexrgb(x) for x in c["colors"] if hexrgb(x) != hexrgb("#1d2733")]  # not the commands' black
                n = count_drawn(img, plot, colours)
                check(n >= 100, f"{c['id']}: only {n} pixels of its series drawn")
                cx = r["x"] + c["cursorLeft"]
                line = count_drawn(img, (cx - 1, plot[1], 3, plot[3]), [CURSOR])
                check(line >= 0.8 * plot[3], f"{c['id']}: the cursor line is not drawn at x = {cx:.0f} px ({line} px)")
            # A --set override from another folder: its waypoints are the page's.
            moved = [[0, 0, 5], [120, 60, 5], [240, 0, 8]]
            elsewhere = os.path.join(d, "cwd")
            os.makedirs(elsewhere)
            out2 = os.path.join(d, "override")
            fly(auvsim, os.path.join(src, "scenarios", "three_wp.yaml"), out2, "waypoints=" + json.dumps(moved),
                "sim.t_max_s=300", cwd=elsewhere)
            url2, ready = open_page(b, os.path.join(out2, "view.html"))
            check_no_problems(b, url2, "override page")
            cells = b.evaluate("[...document.querySelectorAll('.side table.grid tr')].slice(1).map("
                               "r => [...r.children].slice(1, 4).map(td => Number(td.textContent)))")
            check(cells == moved, f"--set waypoints: the page's waypoint table {cells}, flown {moved}")
            # Markup in the name is text, not markup, and fetches nothing.
            out3 = os.path.join(d, "markup")
            shutil.copytree(out, out3)
            name = "</script><img src=x onerror=\"console.error('injected')\"><b>x"
            with open(os.path.join(out3, "summary.json"), encoding="utf-8") as f:
                summary = json.load(f)
            summary["scenario"] = name
            with open(os.path.join(out3, "summary.json"), "w", encoding="utf-8") as f:
                json.dump(summary, f)
            r = run([sys.executable, os.path.join(src, "apps", "view", "auvview.py"), "--quiet", out3])
            check(r.returncode == 0, f"auvview of the markup folder: exit {r.returncode}: {r.stderr.strip()}")
            url3, ready = open_page(b, os.path.join(out3, "view.html"))
            check_no_problems(b, url3, "page with markup in its name")
            check(b.evaluate("document.querySelector('h1').textContent") == name, "the name is not shown as text")
        size = os.path.getsize(page)
        record_figures(artefacts, chromium=chromium_version(exe), run_page_bytes=size, run_page_ready_ms=ready_ms, run_page_ready_cpu_s=ready_cpu_s,
                       load_average=os.getloadavg()[0])
        print(f"three_wp page: {size / 1e6:.2f} MB, interactive {ready_ms:.0f} ms after navigation start, "
              f"CPU {ready_cpu_s} s (load average {os.getloadavg()[0]:.1f})")
    return 0


def campaign_with_failures(auvcampaign, src, out, runs=40):
    """A campaign of three_wp with a time limit near its mission time, so that some runs fail
    (time_limit) and some complete."""
    r = run([auvcampaign, os.path.join(src, "scenarios", "three_wp.yaml"), "--runs", runs, "--seed", 3,
             "--set", "sim.t_max_s=478", "--quiet", "--out", out])
    check(r.returncode == 0, f"auvcampaign: exit {r.returncode}: {r.stderr.strip()}")
    return r


def check_campaign_browser(src, auvcampaign, artefacts):
    exe = chromium_or_skip()
    if not exe:
        return SKIP
    with tempfile.TemporaryDirectory(prefix="auvlos_view_") as d:
        out = os.path.join(d, "campaign")
        campaign_with_failures(auvcampaign, src, out)
        page = os.path.join(out, "view.html")
        if not check(os.path.exists(page), "auvcampaign did not write view.html"):
            return 1
        check(os.path.exists(os.path.join(out, "tracks.csv")), "the campaign kept no tracks.csv")
        with open(os.path.join(out, "kpi.csv"), newline="", encoding="utf-8") as f:
            kpi = list(csv.DictReader(f))
        failed = [int(r["run"]) for r in kpi if r["reached"] != "1"]
        completed = [int(r["run"]) for r in kpi if r["reached"] == "1"]
        if not check(failed and completed, f"the campaign should have failed and completed runs: {len(failed)} failed"):
            return 1
        with cdp.Browser(exe) as b:
            b.open_page(WIDTH, 1000)
            url, ready = open_page(b, page)
            if not ready:
                return 1
            check_no_problems(b, url, "campaign page")
            ready_ms = b.evaluate("window.auvview.readyMs")
            ready_cpu_s = b.page_cpu_s
            check(b.evaluate("auvview.failed") == failed, "the page's failed runs differ from kpi.csv's")
            # Pick a failed run from its row in the table.
            pick = failed[-1]
            b.evaluate(f"document.querySelector('tr[data-run=\"{pick}\"]').click()")
            b.pump(0.3)
            check(b.evaluate("auvview.selected") == pick, f"clicking the row of run {pick} did not pick it")
            card = b.evaluate("document.querySelector('.side .card').textContent")
            status = next(r["status"] for r in kpi if int(r["run"]) == pick)
            check(f"Run {pick}" in card and status in card, f"the picked run's card: {card[:80]}")
            # Pick a completed run by clicking its point in the scatter (a real mouse click, in a
            # window as tall as the page).
            b.call("Emulation.setDeviceMetricsOverride", {"width": WIDTH, "height": b.evaluate(
                "document.documentElement.scrollHeight"), "deviceScaleFactor": 1, "mobile": False})
            b.pump(0.5)
            target = completed[0]
            xy = b.evaluate(f"""(() => {{ const c = auvview.charts().find(c => c.id === 'scatter');
                const k = auvview.kpiOf({target}); return [c.rect.x + k.px[0], c.rect.y + k.px[1]]; }})()""")
            for kind in ("mouseMoved", "mousePressed", "mouseReleased"):
                b.call("Input.dispatchMouseEvent", {"type": kind, "x": xy[0], "y": xy[1], "button": "left",
                                                    "clickCount": 1})
            b.pump(0.4)
            check(b.evaluate("auvview.selected") == target, f"clicking the scatter point of run {target} picked "
                                                            f"{b.evaluate('auvview.selected')}")
            img = full_screenshot(b, os.path.join(artefacts, "view_campaign.png"))
            canvas = b.evaluate("auvview.canvas()")
            rect = (canvas["x"], canvas["y"], canvas["width"], canvas["height"])
            check(count_near(img, rect, [BLUE], 150) >= 200, "the completed runs' tracks are not drawn")
            check(count_near(img, rect, [RED], 120) >= 100, "the failed runs' tracks are not drawn")
            check(count_near(img, rect, [MARKER], 100) >= 100, "the picked run's track is not drawn")
            for c in b.evaluate("auvview.charts()"):
                r = c["rect"]
                plot = (r["x"] + c["area"]["x"], r["y"] + c["area"]["y"], c["area"]["w"], c["area"]["h"])
                colours = [MARKER] if c["id"].startswith("run-") else [BLUE, RED, hexrgb("#9dbdf4"), hexrgb("#e9969b")]
                n = count_near(img, plot, colours, 60)
                check(n >= 30, f"{c['id']}: only {n} pixels drawn")
        record_figures(artefacts, campaign_page_bytes=os.path.getsize(page), campaign_page_ready_ms=ready_ms,
                       campaign_page_ready_cpu_s=ready_cpu_s, campaign_runs=len(kpi))
        print(f"campaign page ({len(kpi)} runs): {os.path.getsize(page) / 1e6:.2f} MB, interactive {ready_ms:.0f} ms, "
              f"CPU {ready_cpu_s} s")
    return 0


# ---------------------------------------------------------------------------------------------
# Without a browser


def expect_failure(cmd, code, must_name, what, env=None):
    r = run(cmd, env=env)
    check(r.returncode == code, f"{what}: exit {r.returncode}, expected {code} ({r.stderr.strip()})")
    check("Traceback" not in r.stderr, f"{what}: a traceback:\n{r.stderr}")
    lines = [line for line in r.stderr.splitlines() if line.strip()]
    check(len(lines) == 1, f"{what}: expected one message line, got {len(lines)}: {r.stderr.strip()}")
    check(must_name in r.stderr, f"{what}: the message does not name {must_name!r}: {r.stderr.strip()}")
    return r


def write(path, text, mode="w"):
    with open(path, mode) as f:
        f.write(text)


def check_data(src, auvsim, auvview):
    view = [sys.executable, auvview]
    with tempfile.TemporaryDirectory(prefix="auvlos_view_") as d:
        # The three_wp page: its size, the path flown, every log row.
        out = os.path.join(d, "three_wp")
        fly(auvsim, os.path.join(src, "scenarios", "three_wp.yaml"), out)
        page = os.path.join(out, "view.html")
        size = os.path.getsize(page)
        check(size < 3_000_000, f"the three_wp page is {size} bytes, the goal is under 3 MB")
        data = page_data(page)
        with open(os.path.join(out, "scenario.json"), encoding="utf-8") as f:
            flown = json.load(f)["path_ned_m"]
        check([w["ned_m"] for w in data["waypoints"]] == flown, "the page's waypoints are not scenario.json's")
        log = read_log(os.path.join(out, "log.csv"))
        check(data["decimation"]["stride"] == 1 and len(data["log"]["t_s"]) == len(log["t_s"]),
              "a three_wp log is not shown whole")
        check(all(abs(a - b) <= 5e-4 for a, b in zip(data["log"]["y_m"], log["y_m"])), "y_m differs from the log")

        # A user's scenario in another folder, with a --set override: its own path is the page's.
        elsewhere = os.path.join(d, "cwd")
        os.makedirs(elsewhere)
        user = os.path.join(d, "survey.yaml")
        write(user, "initial: {position_ned_m: [0, 0, 4], speed_mps: 1.3}\nwaypoints:\n"
                    "  - [0, 0, 4]\n  - [80, 30, 4]\n  - [140, -20, 6]\nsim: {t_max_s: 300}\n")
        out2 = os.path.join(d, "survey")
        fly(auvsim, user, out2, "waypoints=[[0, 0, 4], [90, 30, 4], [150, -20, 6]]", cwd=elsewhere)
        data = page_data(os.path.join(out2, "view.html"))
        check([w["ned_m"] for w in data["waypoints"]] == [[0, 0, 4], [90, 30, 4], [150, -20, 6]],
              f"--set waypoints of a user scenario: the page has {[w['ned_m'] for w in data['waypoints']]}")
        check(data["name"] == "survey", f"page name {data['name']!r}")

        # A long log: decimated to at most 10,000 rows, the decimation stated, the peak kept.
        long_dir = os.path.join(d, "long")
        os.makedirs(long_dir)
        with open(os.path.join(out, "log.csv"), encoding="utf-8") as f:
            header = f.readline()
            body = f.readlines()
        cols = header.strip().split(",")
        it, iy = cols.index("t_s"), cols.index("y_e_m")
        rows = []
        n_long = 53_017  # not a multiple of the stride, an odd count of rows
        for i in range(n_long):
            r = body[i % len(body)].rstrip("\n").split(",")
            r[it] = f"{0.1 * i:.1f}"
            r[iy] = "0.5" if i != 40_001 else "-12.75"  # the peak, on a row a stride would skip
            rows.append(",".join(r))
        write(os.path.join(long_dir, "log.csv"), header + "\n".join(rows) + "\n")
        shutil.copy(os.path.join(out, "scenario.json"), long_dir)
        r = run(view + ["--quiet", long_dir])
        check(r.returncode == 0, f"auvview of a long log: exit {r.returncode}: {r.stderr.strip()}")
        data = page_data(os.path.join(long_dir, "view.html"))
        dec = data["decimation"]
        stride = math.ceil(n_long / 10_000)
        check(dec == {**dec, "rows_logged": n_long, "stride": stride}, f"decimation {dec}, stride {stride} expected")
        shown = len(data["log"]["t_s"])
        check(shown <= 10_000 + 20, f"{shown} rows shown of a decimated log")
        check(-12.75 in data["log"]["y_e_m"], "the row of the largest |y_e| was dropped by the decimation")
        check(data["log"]["t_s"][-1] == round(0.1 * (n_long - 1), 1), "the last row was dropped")
        check(os.path.getsize(os.path.join(long_dir, "view.html")) < 4_000_000, "a decimated page over 4 MB")

        # Hostile and garbled inputs: one message, exit 2, nothing written.
        bad = os.path.join(d, "bad")
        os.makedirs(bad)
        keep = os.path.join(bad, "view.html")
        write(keep, "an earlier page")
        cases = [
            ("binary log", "\x00\x01\x02garbage\n", "log.csv"),
            ("no columns", "t_s,x_m\n0,0\n1,1\n", "missing column"),
            ("one row", header + body[0], "two data rows"),
            ("time back", header + body[1] + body[0], "not increasing"),
            ("nan time", header + body[0] + body[1].replace(body[1].split(",")[0], "nan", 1), "not increasing"),
            ("short row", header + body[0] + ",".join(body[1].split(",")[:5]) + "\n", "fields"),
            ("word in a number", header + body[0].replace(body[0].split(",")[1], "abc", 1, ) + body[1], "not a number"),
        ]
        for what, text, name in cases:
            write(os.path.join(bad, "log.csv"), text)
            expect_failure(view + [bad], 2, name, what)
        write(os.path.join(bad, "log.csv"), header + "," * (3 << 20) + "\n")  # one endless line of fields
        expect_failure(view + [bad], 2, "longer than", "a 3 MB line")
        write(os.path.join(bad, "log.csv"), header + "".join(body[:50]))
        for what, text, name in [("summary not JSON", "{nope", "summary.json"),
                                 ("summary nested deeply", "[" * 100000 + "]" * 100000, "summary.json"),
                                 ("summary a list", "[1, 2]", "not a JSON object")]:
            write(os.path.join(bad, "summary.json"), text)
            expect_failure(view + [bad], 2, name, what)
        os.unlink(os.path.join(bad, "summary.json"))
        for what, doc, name in [("waypoint not a point", {"scenario": {}, "path_ned_m": [[0, 0, 0], "north"]}, "path_ned_m[1]"),
                                ("limit not a number", {"scenario": {"vehicle": {"rudder_limit_deg": "15"}}}, "rudder_limit_deg"),
                                ("obstacles not a list", {"scenario": {"planner": {"obstacles": 5}}}, "obstacles"),
                                ("not a resolved scenario", [1], "not a resolved scenario")]:
            write(os.path.join(bad, "scenario.json"), json.dumps(doc))
            expect_failure(view + [bad], 2, name, what)
        with open(os.path.join(bad, "scenario.json"), "wb") as f:
            f.truncate(65 << 20)  # sparse: a huge file costs nothing to make
        expect_failure(view + [bad], 2, "MiB", "huge scenario.json")
        os.unlink(os.path.join(bad, "scenario.json"))
        with open(keep, encoding="utf-8") as f:
            check(f.read() == "an earlier page", "a failed page overwrote the page already there")
        expect_failure(view + [os.path.join(d, "nowhere")], 2, "nowhere", "missing folder")
        os.makedirs(os.path.join(d, "empty"))
        expect_failure(view + [os.path.join(d, "empty")], 2, "neither a run folder", "empty folder")
        # A campaign folder with a garbled table.
        camp = os.path.join(d, "camp")
        os.makedirs(camp)
        write(os.path.join(camp, "campaign.json"), json.dumps({"scenario": "x"}))
        write(os.path.join(camp, "kpi.csv"), "run,reached,status\n0.5,1,completed\n")
        expect_failure(view + [camp], 2, "whole number", "fractional run number")
        write(os.path.join(camp, "kpi.csv"), "run,reached,status\n0,1,completed\n")
        write(os.path.join(camp, "tracks.csv"), "run,t_s,x_m,y_m,z_m\n7,0,0,0,0\n")
        expect_failure(view + [camp], 2, "not in kpi.csv", "a track of another run")
        write(os.path.join(camp, "tracks.csv"), "run,t_s,x_m,y_m,z_m\n0,5,0,0,0\n0,5,1,0,0\n")
        expect_failure(view + [camp], 2, "not increasing", "a track going back in time")
        # Output that cannot be written.
        expect_failure(view + ["--out", os.path.join(d, "no", "such", "dir", "v.html"), out], 3, "cannot write",
                       "unwritable --out")

        # Missing libraries: exit 4 naming the package, nothing written; a note with
        # --skip-missing-libraries (what auvsim asks for).
        env = dict(os.environ, AUVLOS_JAVASCRIPT_DIR=os.path.join(d, "empty"))
        os.unlink(os.path.join(out, "view.html"))
        expect_failure(view + [out], 4, "libjs-three", "no three.js", env=env)
        check(not os.path.exists(os.path.join(out, "view.html")), "a page was written without its libraries")
        r = run(view + ["--skip-missing-libraries", out], env=env)
        check(r.returncode == 0 and "skipped" in r.stdout and "libjs-three" in r.stdout,
              f"--skip-missing-libraries: exit {r.returncode}, {r.stdout.strip()} {r.stderr.strip()}")
        r = run([auvsim, os.path.join(src, "scenarios", "three_wp.yaml"), "--out", out, "--no-plots"], env=env)
        check(r.returncode == 0 and "view            skipped" in r.stdout and "error" not in r.stderr,
              f"auvsim without the libraries: exit {r.returncode}, {r.stderr.strip()}")
        r = run([auvsim, os.path.join(src, "scenarios", "three_wp.yaml"), "--out", out, "--no-plots", "--no-view",
                 "--quiet"])
        check(r.returncode == 0 and not os.path.exists(os.path.join(out, "view.html")), "--no-view wrote a page")

        # The data cannot close its element: "</script>" in a name is escaped.
        write(os.path.join(out, "summary.json"), json.dumps({"scenario": "</script><script>alert(1)</script>"}))
        r = run(view + ["--quiet", out])
        with open(os.path.join(out, "view.html"), encoding="utf-8") as f:
            text = f.read()
        opened = len(re.findall(r"<script\b", text, re.I))
        closed = len(re.findall(r"</script", text, re.I))
        check(opened == closed, f"{opened} <script> elements opened, {closed} closed: the data broke out")
    return 0


def check_size(src, auvcampaign, auvview, artefacts):
    with tempfile.TemporaryDirectory(prefix="auvlos_view_") as d:
        out = os.path.join(d, "c1000")
        r = run([auvcampaign, os.path.join(src, "scenarios", "three_wp.yaml"), "--runs", 1000, "--seed", 1, "--quiet",
                 "--no-plots", "--out", out], timeout=1800)
        check(r.returncode == 0, f"auvcampaign --runs 1000: exit {r.returncode}: {r.stderr.strip()}")
        r = run([sys.executable, auvview, "--quiet", out])
        check(r.returncode == 0, f"auvview: exit {r.returncode}: {r.stderr.strip()}")
        page = os.path.join(out, "view.html")
        size = os.path.getsize(page)
        data = page_data(page)
        check(len(data["tracks"]) == 1000, f"{len(data['tracks'])} tracks in the page of 1000 runs")
        check(size < 10_000_000, f"the 1,000-run campaign page is {size} bytes, the goal is under 10 MB")
        tracks = os.path.getsize(os.path.join(out, "tracks.csv"))
        record_figures(artefacts, campaign_1000_page_bytes=size, campaign_1000_tracks_bytes=tracks)
        print(f"1,000-run campaign page: {size / 1e6:.2f} MB (tracks.csv {tracks / 1e6:.2f} MB)")
    return 0


# ---------------------------------------------------------------------------------------------
# The screenshots in docs/figures.md


PAGE_SOURCES = ("apps/view/auvview.py", "apps/view/auvview.css", "apps/view/auvview_common.js",
                "apps/view/auvview_run.js", "apps/view/auvview_campaign.js", "apps/common/run_files.py")
DOCS_SHOTS = {"view_run.png": "docs/img/view_run.png", "view_campaign.png": "docs/img/view_campaign.png"}
SOURCES_KEY = "auvlos-page-sources"  # the PNG text chunk naming what drew the screenshot
DOCS_WIDTH_PX = 1000


def sources_hash(src):
    """16 hex digits of SHA-256 over the page's own files (the libraries are Debian 12's)."""
    import hashlib

    h = hashlib.sha256()
    for rel in PAGE_SOURCES:
        with open(os.path.join(src, rel), "rb") as f:
            h.update(rel.encode() + b"\0" + f.read() + b"\0")
    return h.hexdigest()[:16]


def write_docs(src, artefacts):
    """Copy the browser tests' screenshots into docs/img (1000 px wide, 256 colours), each
    carrying the hash of the page sources that drew it, and the measured figures into the
    table of docs/figures.md."""
    from PIL import Image
    from PIL.PngImagePlugin import PngInfo

    info = PngInfo()
    info.add_text(SOURCES_KEY, sources_hash(src))
    for shot, rel in DOCS_SHOTS.items():
        path = os.path.join(artefacts, shot)
        if not check(os.path.exists(path), f"no {path}: run ctest -R view_ first"):
            continue
        img = Image.open(path).convert("RGB")
        small = img.resize((DOCS_WIDTH_PX, round(img.height * DOCS_WIDTH_PX / img.width)), Image.LANCZOS)
        small = small.quantize(colors=256, method=Image.Quantize.FASTOCTREE, dither=Image.Dither.NONE)
        os.makedirs(os.path.dirname(os.path.join(src, rel)), exist_ok=True)
        small.save(os.path.join(src, rel), optimize=True, pnginfo=info)
        print(f"wrote {rel}")
    with open(os.path.join(artefacts, "view_figures.json"), encoding="utf-8") as f:
        fig = json.load(f)
    def cpu(c):
        return f"{c.get('renderer', 0.0):.1f} s, {c.get('gpu-process', 0.0):.1f} s"
    table = "\n".join([
        "| page | size (goal) | interactive after (wall time) | CPU time until then: the page's renderer, the software WebGL (GPU process) |",
        "|---|---|---|---|",
        f"| three_wp run (`auvsim scenarios/three_wp.yaml`) | {fig['run_page_bytes'] / 1e6:.2f} MB (< 3 MB) | "
        f"{fig['run_page_ready_ms'] / 1000:.1f} s (goal: 2 s) | {cpu(fig['run_page_ready_cpu_s'])} |",
        f"| campaign of {fig['campaign_runs']} runs (the browser test's) | {fig['campaign_page_bytes'] / 1e6:.2f} MB | "
        f"{fig['campaign_page_ready_ms'] / 1000:.1f} s | {cpu(fig['campaign_page_ready_cpu_s'])} |",
    ] + ([f"| campaign of 1,000 runs of three_wp (`--runs 1000 --seed 1`) | "
          f"{fig['campaign_1000_page_bytes'] / 1e6:.2f} MB (< 10 MB) | | |"] if "campaign_1000_page_bytes" in fig else []))
    table += (f"\n\nMeasured with the screenshots: headless Chromium {fig.get('chromium', '')}, 2 vCPUs at a load "
              f"average of {fig['load_average']:.1f}. Wall time: from navigation start to every plot drawn and the "
              "3-D view rendered (`window.auvview.readyMs`), stretched by the load. CPU time, user + system over the "
              "same span: of the page's renderer process, and of the GPU process, where SwiftShader draws the WebGL "
              "in software (a machine with a GPU spends next to nothing there); the load inflates these far less. "
              "The sizes are checked by the tests (`view_page_data_path_flown_decimation_and_bad_input`, "
              "`view_1000_run_campaign_page_under_10_MB`), the times are not (speed is measured, never asserted).")
    doc = os.path.join(src, "docs", "figures.md")
    with open(doc, encoding="utf-8") as f:
        text = f.read()
    block = re.compile(r"(<!-- figures:view [^\n]*-->\n)(.*?)(<!-- /figures:view -->)", re.S)
    if check(block.search(text), "docs/figures.md has no block figures:view"):
        with open(doc, "w", encoding="utf-8") as f:
            f.write(block.sub(lambda m: m.group(1) + table + "\n" + m.group(3), text))
        print("wrote the table figures:view of docs/figures.md")
    return 0


def check_docs(src):
    """The screenshots in docs/ were drawn by the page sources as they are now."""
    from PIL import Image

    want = sources_hash(src)
    with open(os.path.join(src, "docs", "figures.md"), encoding="utf-8") as f:
        doc = f.read()
    for rel in DOCS_SHOTS.values():
        path = os.path.join(src, rel)
        if not check(os.path.exists(path), f"no {rel}"):
            continue
        got = Image.open(path).text.get(SOURCES_KEY)
        check(got == want, f"{rel} was drawn by other page sources ({got}, now {want}): "
                           "cmake --build build/release --target view_docs_screenshots")
        check(os.path.relpath(path, os.path.join(src, "docs")) in doc, f"docs/figures.md does not show {rel}")
    return 0


def main(argv):
    if len(argv) >= 2 and argv[0] in ("docs", "docs-check"):
        code = write_docs(argv[1], argv[2]) if argv[0] == "docs" else check_docs(argv[1])
        print(f"{argv[0]}: {'FAILED ' + str(len(failures)) if failures else 'all passed'}")
        return 1 if failures or code else 0
    if len(argv) < 3 or argv[0] not in ("data", "run", "campaign", "size"):
        print(__doc__, file=sys.stderr)
        return 2
    mode, src = argv[0], argv[1]
    if mode == "data":
        code = check_data(src, argv[2], argv[3])
    elif mode == "run":
        code = check_run_browser(src, argv[2], argv[3])
    elif mode == "campaign":
        code = check_campaign_browser(src, argv[2], argv[3])
    else:
        code = check_size(src, argv[2], argv[3], argv[4])
    if code == SKIP:
        return SKIP
    print(f"{mode}: {'FAILED ' + str(len(failures)) if failures else 'all passed'}")
    return 1 if failures or code else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
