#!/usr/bin/python3
"""auvview: one self-contained, interactive page per auvsim run or auvcampaign folder.

  auvview [--out FILE] [--quiet] DIR...

For each DIR writes DIR/view.html (or FILE, for one DIR): a single HTML file that opens
offline from disk, with no network request and no server. A run folder (log.csv, summary.json,
scenario.json) gets a 3-D view of the track against the path flown, a time slider moving a
vehicle marker and a cursor through linked time plots, the waypoint table and the summary. A
campaign folder (campaign.json, kpi.csv, summary.json, tracks.csv) gets every run's track
overlaid, KPI histograms, a scatter of any two KPIs and each run's figures.

The JavaScript libraries are Debian's, inlined when the page is made: three.js (libjs-three)
and dygraphs (libjs-dygraphs), from /usr/share/javascript (AUVLOS_JAVASCRIPT_DIR overrides it);
nothing is fetched. Python's standard library only.

Exit codes (docs/exit-codes.md): 0 written; 2 missing or garbled input (one message naming
the file); 3 the page could not be written; 4 a library is missing (nothing written; with
--skip-missing-libraries a note and 0). Also a module: view(result) for auvlos.view (the Python module).
"""

import argparse
import html
import json
import math
import os
import sys

sys.dont_write_bytecode = True  # no __pycache__ in the source tree
_HERE = os.path.dirname(os.path.abspath(__file__))
# Where this file's companions are: beside it (a build tree, share/auvlos, the Python package),
# ../share/auvlos (the command installed in bin/), apps/common (the source tree).
_SEARCH = [_HERE, os.path.join(_HERE, os.pardir, "share", "auvlos"), os.path.join(_HERE, os.pardir, "common")]
if __package__:
    from . import run_files  # noqa: E402  (the Python module's copy, python/site/auvlos_view/)
else:
    sys.path[:0] = _SEARCH
    import run_files  # noqa: E402
InputError = run_files.InputError

EXIT_WRITTEN = 0
EXIT_BAD_INPUT = 2
EXIT_OUTPUT = 3
EXIT_NO_LIBRARY = 4

PAGE_NAME = "view.html"
# Most log rows a run's page holds: a longer log is shown decimated (every k-th row, the
# segment switches and the row of the largest |y_e| kept), which the page states. 10,000 rows
# of the columns below are about 2.3 MB of JSON, the libraries 1.0 MB.
MAX_ROWS = 10_000
# Most rows of tracks.csv a campaign page reads: auvcampaign keeps at most 2,000 runs of at
# most 201 samples (tracks.hpp); 1,000 runs of three_wp at one sample per 5 s are 96,000.
MAX_TRACK_ROWS = 450_000
MAX_CAMPAIGN_RUNS = 100_000   # kpi.csv rows a campaign page takes
V_E_FLOOR_M2 = 1e-6           # V_e below this is drawn at this value on the log axis [m^2]

RAD_TO_DEG = 180.0 / math.pi

# The JavaScript and CSS inlined into every page, in this order: (what, Debian package, path
# under the JavaScript folder).
LIBRARY_SCRIPTS = (
    ("three.js r111", "libjs-three", "three/three.min.js"),
    ("three.js OrbitControls", "libjs-three", "three/examples/js/controls/OrbitControls.js"),
) + tuple((f"three.js {name}", "libjs-three", f"three/examples/js/lines/{name}.js")  # lines wider than 1 px
          for name in ("LineSegmentsGeometry", "LineGeometry", "LineMaterial", "LineSegments2", "Line2")) + (
    ("dygraphs", "libjs-dygraphs", "dygraphs/dygraph.min.js"),
    ("dygraphs synchronizer", "libjs-dygraphs", "dygraphs/extras/synchronizer.js"),
)
LIBRARY_STYLES = (("dygraphs", "libjs-dygraphs", "dygraphs/dygraph.min.css"),)
PAGE_STYLE = "auvview.css"
PAGE_SCRIPTS = {"run": ("auvview_common.js", "auvview_run.js"),
                "campaign": ("auvview_common.js", "auvview_campaign.js")}
COMPANIONS = ("run_files.py", PAGE_STYLE, "auvview_common.js", "auvview_run.js", "auvview_campaign.js")

# Log columns a run's page shows: (CSV column, key in the page, factor, decimals). Angles go
# to degrees; positions to the millimetre, angles to 0.001 deg, speeds to 0.1 mm/s.
NUMBER_COLUMNS = (
    ("t_s", "t_s", 1.0, 4), ("x_m", "x_m", 1.0, 3), ("y_m", "y_m", 1.0, 3), ("z_m", "z_m", 1.0, 3),
    ("phi_rad", "phi_deg", RAD_TO_DEG, 3), ("theta_rad", "theta_deg", RAD_TO_DEG, 3),
    ("psi_rad", "psi_deg", RAD_TO_DEG, 3), ("u_mps", "u_mps", 1.0, 4),
    ("psi_d_rad", "psi_d_deg", RAD_TO_DEG, 3), ("theta_d_rad", "theta_d_deg", RAD_TO_DEG, 3),
    ("u_d_mps", "u_d_mps", 1.0, 4),
    ("delta_r_rad", "delta_r_deg", RAD_TO_DEG, 3), ("delta_s_rad", "delta_s_deg", RAD_TO_DEG, 3),
    ("delta_r_cmd_rad", "delta_r_cmd_deg", RAD_TO_DEG, 3), ("delta_s_cmd_rad", "delta_s_cmd_deg", RAD_TO_DEG, 3),
    ("n_rpm", "n_rpm", 1.0, 1), ("n_cmd_rpm", "n_cmd_rpm", 1.0, 1), ("segment", "segment", 1.0, 0),
    ("y_e_m", "y_e_m", 1.0, 3), ("z_e_m", "z_e_m", 1.0, 3), ("nav_fix_age_s", "nav_fix_age_s", 1.0, 2),
) + tuple((f"delta_{k}{c}_rad", f"delta_{k}{c}_deg", RAD_TO_DEG, 3) for k in range(1, 5) for c in ("", "_cmd"))
FLAG_COLUMNS = ("rudder_saturated", "stern_plane_saturated", "propeller_saturated")  # OR over a decimated bucket
TEXT_COLUMNS = ("status", "nav_health", "nav_action")
NAV_COLUMNS = ("nav_x_m", "nav_y_m", "nav_z_m")  # for the navigation error |nav - true|
REQUIRED = ("t_s", "x_m", "y_m", "z_m")

# KPI columns of kpi.csv a campaign page offers (histograms, scatter), with their labels.
KPI_LABELS = {
    "time_s": "mission time [s]", "cross_track_rms_m": "cross-track RMS after capture [m]",
    "cross_track_max_m": "max |cross-track| after capture [m]",
    "final_position_error_m": "final position error [m]", "worst_miss_m": "worst waypoint miss [m]",
    "rudder_saturated_s": "rudder saturated [s]", "stern_plane_saturated_s": "stern plane saturated [s]",
    "propeller_saturated_s": "propeller saturated [s]", "waypoints_reached": "waypoints reached",
    "waypoints_passed": "waypoints passed", "north_offset_m": "start offset north [m]",
    "east_offset_m": "start offset east [m]", "depth_offset_m": "start offset down [m]",
    "heading_offset_deg": "start heading offset [deg]", "current_speed_mps": "current speed [m/s]",
    "current_direction_deg": "current direction [deg]"}
TRACK_COLUMNS = ("run", "t_s", "x_m", "y_m", "z_m", "y_e_m")


class LibraryMissing(RuntimeError):
    """A JavaScript library (or a companion file of this script) is not installed."""


# ---------------------------------------------------------------------------------------------
# Small helpers


def rounded(v, decimals):
    """A finite number to `decimals` places (an int for 0), None (JSON null) otherwise."""
    if v is None or not math.isfinite(v):
        return None
    if decimals == 0:
        return int(round(v))
    r = round(v, decimals)
    return int(r) if r == int(r) and abs(r) < 1e15 else r


def significant(v, digits=4):
    if v is None or not math.isfinite(v):
        return None
    return float(f"{v:.{digits}g}")


def clean(value):
    """A JSON tree with NaN and infinities as null (JSON has neither)."""
    if isinstance(value, float):
        return value if math.isfinite(value) else None
    if isinstance(value, dict):
        return {str(k): clean(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [clean(v) for v in value]
    return value


def read_json(path, what):
    """A JSON object from a file (summary.json, campaign.json), size-bounded."""
    return run_files.read_summary(path, required=True)


def count_lines(path):
    """Newlines in a file, counted in 1 MiB blocks (memory does not grow with a line's length)."""
    try:
        with open(path, "rb") as f:
            return sum(block.count(b"\n") for block in iter(lambda: f.read(1 << 20), b""))
    except OSError as exc:
        raise InputError(f"cannot read {path}: {exc.strerror}") from None


def javascript_dir():
    return os.environ.get("AUVLOS_JAVASCRIPT_DIR") or "/usr/share/javascript"


def read_library(rel, what, package):
    path = os.path.join(javascript_dir(), rel)
    try:
        with open(path, encoding="utf-8") as f:
            text = f.read()
    except OSError:
        raise LibraryMissing(f"no {what} ({path}): install {package} (cmake/deps.sh plots)") from None
    # A source map comment would point the browser's tools at a file beside the library.
    lines = [line for line in text.split("\n") if not line.startswith("//# sourceMappingURL=")]
    lines = [line.replace("/*# sourceMappingURL=", "/* map: ") for line in lines]
    return script_safe("\n".join(lines))


def companion(name):
    for d in _SEARCH:
        path = os.path.join(d, name)
        if os.path.isfile(path):
            with open(path, encoding="utf-8") as f:
                return f.read()
    raise LibraryMissing(f"no {name} beside {os.path.basename(__file__)} or in ../share/auvlos")


def script_safe(text):
    """Text that cannot end the <script> or <style> element it is inlined into."""
    return text.replace("</script", "<\\/script").replace("</style", "<\\/style").replace("</SCRIPT", "<\\/SCRIPT")


def page(kind, title, data):
    """The whole HTML page: the libraries, the page's own style and scripts, and the data."""
    scripts = [read_library(rel, what, pkg) for what, pkg, rel in LIBRARY_SCRIPTS]
    styles = [read_library(rel, what, pkg) for what, pkg, rel in LIBRARY_STYLES] + [companion(PAGE_STYLE)]
    scripts += [companion(name) for name in PAGE_SCRIPTS[kind]]
    payload = json.dumps(clean(data), separators=(",", ":"), allow_nan=False)
    payload = payload.replace("<", "\\u003c")  # no "</script>" or "<!--" inside the data element
    # Nothing may be fetched: the policy blocks every request the page could make.
    csp = "default-src 'none'; script-src 'unsafe-inline'; style-src 'unsafe-inline'; img-src data: blob:"
    parts = ["<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n",
             f"<meta http-equiv=\"Content-Security-Policy\" content=\"{csp}\">\n",
             "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n",
             f"<title>{html.escape(title)}</title>\n"]
    parts += [f"<style>\n{script_safe(s)}\n</style>\n" for s in styles]
    parts.append(f"</head>\n<body>\n<div id=\"auvview\" data-kind=\"{kind}\"><p class=\"loading\">loading…</p></div>\n")
    parts.append(f"<script type=\"application/json\" id=\"auvview-data\">{payload}</script>\n")
    parts += [f"<script>\n{s}\n</script>\n" for s in scripts]
    parts.append("</body>\n</html>\n")
    return "".join(parts)


def write_page(path, text):
    """Write atomically: a page already there is replaced whole or not at all."""
    tmp = f"{path}.tmp{os.getpid()}"
    try:
        with open(tmp, "w", encoding="utf-8") as f:
            f.write(text)
        os.replace(tmp, path)
    except OSError as exc:
        try:
            os.unlink(tmp)
        except OSError:
            pass
        raise OSError(exc.errno, f"cannot write {path}: {exc.strerror}") from None


# ---------------------------------------------------------------------------------------------
# A run


def decimate_log(path):
    """Read log.csv by column name, keeping every k-th row (k the smallest stride that keeps
    MAX_ROWS or fewer), the rows either side of each segment switch, the row of the largest
    |y_e| and the last row. Saturation flags are OR-ed over the rows a kept row stands for, and
    the navigation health keeps the first value other than ok. @return (columns, rows, total, stride)"""
    total = max(0, count_lines(path) - 1)
    stride = max(1, math.ceil(total / MAX_ROWS))
    optional = tuple(c for c, *_ in NUMBER_COLUMNS if c not in REQUIRED) + FLAG_COLUMNS + NAV_COLUMNS + ("V_e_m2",)
    it = run_files.iter_rows(path, REQUIRED, optional, TEXT_COLUMNS)
    columns, _ = next(it)
    at = {c: k for k, c in enumerate(columns)}
    flags = [at[c] for c in FLAG_COLUMNS if c in at]
    seg = at.get("segment")
    ye = at.get("y_e_m")
    health = at.get("nav_health")
    kept = []
    best = (-1.0, None)  # (|y_e|, row) of the largest cross-track error
    pending = None       # flags (OR) and first unhealthy navigation of the rows since the last kept one
    prev = None
    n = 0

    def keep(values):
        row = list(values)
        if pending:
            for k in flags:
                row[k] = max(row[k], pending[k]) if math.isfinite(row[k]) else pending[k]
            if health is not None and row[health] == "ok" and pending.get("health", "ok") != "ok":
                row[health] = pending["health"]
        kept.append(row)

    for line, values in it:
        if prev is not None and not values[0] > prev[0]:
            raise InputError(f"{path}:{line}: t_s is not increasing")
        switch = seg is not None and prev is not None and values[seg] != prev[seg]
        if switch and kept[-1][0] != prev[0]:
            kept.append(list(prev))  # the last row of the leg before the switch
        if n % stride == 0 or switch:
            keep(values)
            pending = None
        else:
            if pending is None:
                pending = {k: 0.0 for k in flags}
            for k in flags:
                if math.isfinite(values[k]):
                    pending[k] = max(pending[k], values[k])
            if health is not None and pending.get("health", "ok") == "ok":
                pending["health"] = values[health]
        if ye is not None and math.isfinite(values[ye]) and abs(values[ye]) > best[0]:
            best = (abs(values[ye]), values)
        prev = values
        n += 1
    if n < 2:
        raise InputError(f"{path}: needs at least two data rows, has {n}")
    if kept[-1][0] != prev[0]:
        keep(prev)
    if best[1] is not None and all(r[0] != best[1][0] for r in kept):
        kept.append(list(best[1]))
        kept.sort(key=lambda r: r[0])
    return columns, kept, n, stride


def log_payload(columns, rows):
    """Columnar page data from the kept rows: {key: [values]} and the categorical columns."""
    at = {c: k for k, c in enumerate(columns)}
    out = {}
    for col, key, factor, decimals in NUMBER_COLUMNS:
        if col in at:
            k = at[col]
            out[key] = [rounded(r[k] * factor, decimals) for r in rows]
    if "V_e_m2" in at:
        k = at["V_e_m2"]
        out["V_e_m2"] = [significant(max(r[k], V_E_FLOOR_M2)) if math.isfinite(r[k]) else None for r in rows]
    for col in FLAG_COLUMNS:
        if col in at:
            k = at[col]
            out[col] = [1 if r[k] > 0 else 0 for r in rows]
    if all(c in at for c in NAV_COLUMNS):
        kx, ky, kz = (at[c] for c in NAV_COLUMNS)
        out["nav_error_h_m"] = [rounded(math.hypot(r[kx] - r[at["x_m"]], r[ky] - r[at["y_m"]]), 3) for r in rows]
        out["nav_error_z_m"] = [rounded(r[kz] - r[at["z_m"]], 3) for r in rows]
    categories = {}
    for col in TEXT_COLUMNS:
        if col in at:
            k = at[col]
            names = []
            codes = []
            for r in rows:
                v = r[k][:40]
                if v not in names:
                    names.append(v)
                codes.append(names.index(v))
            categories[col] = {"names": names, "codes": codes}
    return out, categories


def run_data(columns, rows, total, stride, summary, sc, source):
    """Everything a run's page draws, as one JSON-able dict."""
    log, categories = log_payload(columns, rows)
    waypoints = []
    records = {}
    for rec in summary.get("waypoints") or []:
        if isinstance(rec, dict) and isinstance(rec.get("index"), int):
            records[rec["index"]] = rec
    for k, p in enumerate(sc["waypoints"]):
        rec = records.get(k, {})
        waypoints.append({"index": k, "ned_m": p, "result": str(rec.get("result", "start" if k == 0 else "not reached")),
                          "time_s": rec.get("time_s"), "closest_m": rec.get("closest_m")})
    dt = [b - a for a, b in zip(log["t_s"], log["t_s"][1:])] if stride == 1 else []
    return {
        "kind": "run",
        "name": summary.get("scenario") or sc["name"] or os.path.basename(os.path.normpath(source)),
        "source": source,
        "summary": summary,
        "scenario": {k: sc[k] for k in ("switching", "radius_m", "obstacles", "goal", "path_field", "model",
                                        "tail_roll_deg", "rudder_limit_deg", "stern_limit_deg", "rpm_limit",
                                        "seabed_depth_m", "source")},
        "has_scenario": sc["source"] is not None,
        "fin_mounts": run_files.fin_mounts(sc["tail_roll_deg"]),
        "waypoints": waypoints,
        "log": log,
        "categories": categories,
        "decimation": {"rows_logged": total, "rows_shown": len(rows), "stride": stride,
                       "log_interval_s": rounded(sorted(dt)[len(dt) // 2], 4) if dt else None},
    }


def run_page(run_dir):
    """The page of one run folder (log.csv, summary.json, scenario.json)."""
    csv_path = os.path.join(run_dir, "log.csv")
    columns, rows, total, stride = decimate_log(csv_path)
    summary_path = os.path.join(run_dir, "summary.json")
    summary = read_json(summary_path, "summary") if os.path.exists(summary_path) else {}
    scenario_path = os.path.join(run_dir, "scenario.json")
    sc = run_files.read_scenario(scenario_path if os.path.exists(scenario_path) else None)
    data = run_data(columns, rows, total, stride, summary, sc, run_dir)
    return page("run", f"{data['name']} — auvlos run", data)


def run_page_from_result(result):
    """The page of an auvlos.RunResult (the Python module): its log columns, summary and
    resolved scenario, in memory."""
    log = getattr(result, "log", None)
    if log is None:
        raise InputError("the result has no log (run it with log=True)")
    names = [c for c in REQUIRED + tuple(c for c, *_ in NUMBER_COLUMNS) + FLAG_COLUMNS + NAV_COLUMNS + ("V_e_m2",)
             if c in log]
    names = list(dict.fromkeys(names))
    texts = [c for c in TEXT_COLUMNS if c in log]
    series = [[float(v) for v in log[c]] for c in names] + [[str(v) for v in log[c]] for c in texts]
    all_rows = [list(r) for r in zip(*series)]
    n = len(all_rows)
    stride = max(1, math.ceil(n / MAX_ROWS))
    rows = all_rows[::stride]
    if all_rows and rows[-1] is not all_rows[-1]:
        rows.append(all_rows[-1])
    if "y_e_m" in names and all_rows:
        k = names.index("y_e_m")
        best = max(all_rows, key=lambda r: abs(r[k]) if math.isfinite(r[k]) else -1.0)
        if all(r[0] != best[0] for r in rows):
            rows.append(best)
            rows.sort(key=lambda r: r[0])
    summary = dict(getattr(result, "summary", {}) or {})
    resolved = getattr(result, "resolved_scenario", None)
    doc = json.loads(resolved) if isinstance(resolved, str) and resolved else None
    sc = run_files.read_scenario("<result>" if doc else None, doc)
    data = run_data(names + texts, rows, n, stride, summary, sc, "auvlos.run()")
    return page("run", f"{data['name']} — auvlos run", data)


# ---------------------------------------------------------------------------------------------
# A campaign


def read_kpi(path):
    """kpi.csv as a list of dicts (numbers as floats, status as text)."""
    total = count_lines(path) - 1
    if total > MAX_CAMPAIGN_RUNS:
        raise InputError(f"{path}: {total} runs, a page takes at most {MAX_CAMPAIGN_RUNS}")
    numeric = ("run", "reached") + tuple(c for c in KPI_LABELS if c not in ("heading_offset_deg", "current_direction_deg"))
    numeric += ("heading_offset_rad", "current_direction_rad")
    # the run seed is a 64-bit integer: kept as its text (a double holds 53 bits)
    it = run_files.iter_rows(path, ("run", "reached"), tuple(c for c in numeric if c not in ("run", "reached")),
                             ("status", "seed"))
    columns, _ = next(it)
    rows = []
    for line, values in it:
        r = dict(zip(columns, values))
        for rad, deg in (("heading_offset_rad", "heading_offset_deg"), ("current_direction_rad", "current_direction_deg")):
            if rad in r:
                r[deg] = r.pop(rad) * RAD_TO_DEG
        if not math.isfinite(r["run"]) or r["run"] < 0 or r["run"] != int(r["run"]):
            raise InputError(f"{path}:{line}: run must be a whole number >= 0")
        rows.append(r)
    if not rows:
        raise InputError(f"{path}: no runs")
    return rows


def read_tracks(path, runs):
    """tracks.csv of a campaign: {run: {"t_s": [...], "x_m": [...], ...}}, runs of kpi.csv only."""
    tracks = {}
    if not os.path.exists(path):
        return None
    if count_lines(path) - 1 > MAX_TRACK_ROWS:
        raise InputError(f"{path}: more than {MAX_TRACK_ROWS} rows, more than a page shows")
    it = run_files.iter_rows(path, TRACK_COLUMNS[:5], TRACK_COLUMNS[5:])
    columns, _ = next(it)
    for line, values in it:
        r = dict(zip(columns, values))
        run = r["run"]
        if not math.isfinite(run) or run != int(run):
            raise InputError(f"{path}:{line}: run must be a whole number")
        run = int(run)
        if run not in runs:
            raise InputError(f"{path}:{line}: run {run} is not in kpi.csv")
        tr = tracks.setdefault(run, {c: [] for c in columns if c != "run"})
        if tr["t_s"] and not r["t_s"] > tr["t_s"][-1]:
            raise InputError(f"{path}:{line}: t_s of run {run} is not increasing")
        for c in tr:
            tr[c].append(rounded(r[c], 1 if c == "t_s" else 2))
    return tracks


def campaign_data(folder):
    manifest = read_json(os.path.join(folder, "campaign.json"), "campaign manifest")
    kpi_path = os.path.join(folder, "kpi.csv")
    rows = read_kpi(kpi_path)
    summary_path = os.path.join(folder, "summary.json")
    summary = read_json(summary_path, "summary") if os.path.exists(summary_path) else {}
    runs = {int(r["run"]) for r in rows}
    tracks_path = os.path.join(folder, "tracks.csv")
    tracks = read_tracks(tracks_path, runs)
    scenario_path = os.path.join(folder, "scenario.json")
    sc = run_files.read_scenario(scenario_path if os.path.exists(scenario_path) else None)
    columns = [c for c in rows[0] if c not in ("status", "seed")]
    kpi = {c: [rounded(r.get(c, math.nan), 6) for r in rows] for c in columns}
    kpi["status"] = [str(r.get("status", ""))[:40] for r in rows]
    if "seed" in rows[0]:
        kpi["seed"] = [str(r["seed"])[:24] for r in rows]
    run_pages = {}
    for r in rows:  # the run folders a campaign kept (runs/<i>/view.html), linked from the page
        rel = os.path.join("runs", str(int(r["run"])), PAGE_NAME)
        if os.path.exists(os.path.join(folder, rel)):
            run_pages[int(r["run"])] = rel
    interval = None
    if tracks:
        steps = sorted(b - a for tr in list(tracks.values())[:50] for a, b in zip(tr["t_s"], tr["t_s"][1:]))
        interval = steps[len(steps) // 2] if steps else None
    name = str(manifest.get("scenario", "")) or sc["name"]
    return {
        "kind": "campaign",
        "name": name,
        "source": folder,
        "manifest": manifest,
        "summary": summary,
        "kpi": kpi,
        "kpi_labels": KPI_LABELS,
        "tracks": {str(k): v for k, v in (tracks or {}).items()},
        "has_tracks": tracks is not None,
        "track_interval_s": interval,
        "scenario": {k: sc[k] for k in ("obstacles", "goal", "path_field", "seabed_depth_m", "source")},
        "path": sc["waypoints"],
        "run_pages": {str(k): v for k, v in run_pages.items()},
    }


def campaign_page(folder):
    data = campaign_data(folder)
    return page("campaign", f"{data['name']} — auvlos campaign", data)


# ---------------------------------------------------------------------------------------------
# Entry points


def kind_of(folder):
    if os.path.isfile(os.path.join(folder, "campaign.json")) and os.path.isfile(os.path.join(folder, "kpi.csv")):
        return "campaign"
    if os.path.isfile(os.path.join(folder, "log.csv")):
        return "run"
    if not os.path.isdir(folder):
        raise InputError(f"{folder}: no such folder")
    raise InputError(f"{folder}: neither a run folder (log.csv) nor a campaign folder (campaign.json, kpi.csv)")


def make_page(folder):
    """The page of a run or campaign folder, as text."""
    return campaign_page(folder) if kind_of(folder) == "campaign" else run_page(folder)


def view(result, path=None):
    """auvlos.view: write the page of a RunResult or CampaignResult (or a folder) and return its
    path; in Jupyter it is also shown inline. `path` defaults to view.html in the result's
    out_dir, else in the current folder."""
    out_dir = getattr(result, "out_dir", None)
    if isinstance(result, (str, os.PathLike)):
        out_dir = os.fspath(result)
        text = make_page(out_dir)
    elif hasattr(result, "kpi"):
        if not out_dir:
            raise InputError("a campaign's page is made from its folder: run_campaign(..., out_dir=DIR)")
        text = campaign_page(out_dir)
    else:
        text = run_page_from_result(result)
    target = os.fspath(path) if path is not None else os.path.join(out_dir or ".", PAGE_NAME)
    write_page(target, text)
    show_inline(text)
    return target


def show_inline(text):
    """Show the page in a Jupyter notebook's output (an iframe holding it), where one runs."""
    try:
        from IPython import get_ipython
        from IPython.display import HTML, display
    except ImportError:
        return
    shell = get_ipython()
    if shell is None or "IPKernelApp" not in getattr(shell, "config", {}):
        return
    display(HTML(f"<iframe srcdoc=\"{html.escape(text, quote=True)}\" style=\"width:100%;height:900px;border:0\">"
                 "</iframe>"))


HELP_EPILOG = """folders:
  a run        log.csv (columns read by name), summary.json (optional),
               scenario.json (the resolved scenario auvsim wrote: the path flown)
  a campaign   campaign.json, kpi.csv, summary.json, tracks.csv (decimated tracks;
               without it the page has no tracks)

libraries: three.js (libjs-three) and dygraphs (libjs-dygraphs) from /usr/share/javascript
(or $AUVLOS_JAVASCRIPT_DIR), inlined into the page.

exit codes: 0 written; 2 missing or garbled input; 3 a page could not be written;
4 a library is missing (nothing written; 0 with --skip-missing-libraries)."""


def main(argv):
    parser = argparse.ArgumentParser(
        prog="auvview", formatter_class=argparse.RawDescriptionHelpFormatter, epilog=HELP_EPILOG,
        description="Write the interactive page view.html of auvsim run folders and auvcampaign folders.")
    parser.add_argument("folders", nargs="+", metavar="DIR", help="a run or campaign folder")
    parser.add_argument("--out", metavar="FILE", help="the page's file (one DIR only; default DIR/view.html)")
    parser.add_argument("--quiet", action="store_true", help="print nothing but errors")
    parser.add_argument("--skip-missing-libraries", action="store_true",
                        help="a missing library is a note and exit 0 (what auvsim asks for)")
    args = parser.parse_args(argv)
    if args.out and len(args.folders) != 1:
        parser.error("--out takes one DIR")
    code = EXIT_WRITTEN
    for folder in args.folders:  # each folder on its own: one that fails does not stop the others
        target = args.out or os.path.join(folder, PAGE_NAME)
        try:
            text = make_page(folder)
            write_page(target, text)
        except InputError as exc:
            print(f"auvview: {exc}", file=sys.stderr)
            code = max(code, EXIT_BAD_INPUT)
            continue
        except LibraryMissing as exc:
            if args.skip_missing_libraries:
                if not args.quiet:
                    print(f"view            skipped ({exc})")
                return EXIT_WRITTEN
            print(f"auvview: {exc}; {PAGE_NAME} not written", file=sys.stderr)
            return EXIT_NO_LIBRARY
        except OSError as exc:
            print(f"auvview: {exc.strerror}", file=sys.stderr)
            code = max(code, EXIT_OUTPUT)
            continue
        if not args.quiet:
            print(f"view            {target} ({len(text.encode('utf-8')) / 1e6:.1f} MB)")
    return code


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
