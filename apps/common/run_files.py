"""Reading the files of an auvsim run folder: log.csv (by column name), summary.json and the
resolved scenario.json. Shared by the figures (apps/auvsim/plot_run.py) and the page
(apps/view/auvview.py); Python's standard library only.

Every problem with an input is an InputError whose message names the file (and the line),
one line, fit to print after the tool's name.
"""

import csv
import json
import math
import os

DEFAULT_RUDDER_LIMIT_DEG = 15.0  # REMUS 100 model default (vehicle.rudder_limit_deg)
DEFAULT_STERN_LIMIT_DEG = 15.0   # REMUS 100 model default (vehicle.stern_plane_limit_deg)
DEFAULT_RPM_LIMIT = 1525.0       # REMUS 100 model default (vehicle.rpm_limit)
# summary.json and scenario.json are a few kB; a larger file is refused before it is read.
MAX_JSON_BYTES = 64 << 20


class InputError(ValueError):
    """A missing or garbled input; the message names the file (and line)."""


def open_json(path, what):
    """The JSON file `path` parsed, refused unread when it is larger than MAX_JSON_BYTES."""
    try:
        if os.path.getsize(path) > MAX_JSON_BYTES:
            raise InputError(f"{path}: larger than {MAX_JSON_BYTES >> 20} MiB, not {what}")
        with open(path, encoding="utf-8") as f:
            return json.load(f)
    except OSError as exc:
        raise InputError(f"cannot read {path}: {exc.strerror}") from None
    except RecursionError:
        raise InputError(f"{path}: nested too deeply") from None


def iter_rows(path, required, optional=(), text=()):
    """The rows of a CSV log, one list per row holding the columns asked for, in this order:
    `required` (each must be in the header), then those of `optional` the header has (numbers),
    then those of `text` it has (strings, unparsed). Looked up by name, never by position.
    Yields (columns, values) first -- the list of column names actually read -- then
    (line number, values) per data row."""
    try:
        with open(path, newline="", encoding="utf-8") as f:
            reader = csv.reader(bounded_lines(f, path))
            header = next(reader, None)
            if not header:
                raise InputError(f"{path}: empty file (no header)")
            missing = [c for c in required if c not in header]
            if missing:
                raise InputError(f"{path}: not an auvsim log, missing column(s) {', '.join(missing)}")
            numeric = list(required) + [c for c in optional if c in header]
            strings = [c for c in text if c in header]
            idx = [header.index(c) for c in numeric]
            sidx = [header.index(c) for c in strings]
            yield numeric + strings, None
            for row in reader:
                if not row:
                    continue
                if len(row) != len(header):
                    raise InputError(f"{path}:{reader.line_num}: {len(row)} fields, the header has {len(header)}")
                try:
                    values = [float(row[i]) for i in idx]
                except ValueError:
                    raise InputError(f"{path}:{reader.line_num}: not a number in a numeric column") from None
                yield reader.line_num, values + [row[i] for i in sidx]
    except OSError as exc:
        raise InputError(f"cannot read {path}: {exc.strerror}") from None
    except (UnicodeDecodeError, csv.Error) as exc:
        raise InputError(f"{path}: not a CSV text file ({exc})") from None


MAX_LINE_CHARS = 1 << 20  # a log line is about 700 characters; a longer one is refused unread


def bounded_lines(f, path):
    """The lines of a text file, each read only up to MAX_LINE_CHARS: an endless line is an
    error, not a whole file in memory."""
    n = 0
    while True:
        line = f.readline(MAX_LINE_CHARS + 1)
        if not line:
            return
        n += 1
        if len(line) > MAX_LINE_CHARS:
            raise InputError(f"{path}:{n}: a line longer than {MAX_LINE_CHARS} characters")
        yield line


def check_times(path, t):
    """A log needs two rows and a strictly increasing t_s."""
    if len(t) < 2:
        raise InputError(f"{path}: needs at least two data rows, has {len(t)}")
    if any(not (b > a) for a, b in zip(t, t[1:])):
        raise InputError(f"{path}: t_s is not increasing")


def read_columns(path, required, optional=()):
    """The numeric columns `required` (and those of `optional` the log has) of a whole CSV log,
    as {name: list of floats}, with t_s (which must be among them) checked."""
    rows = iter_rows(path, required, optional)
    columns, _ = next(rows)
    data = [values for _, values in rows]
    log = {c: [r[k] for r in data] for k, c in enumerate(columns)}
    check_times(path, log["t_s"])
    return log


def read_summary(path, required):
    """summary.json as a dict; {} when it is not `required` and absent (or `path` is None)."""
    if path is None or (not required and not os.path.exists(path)):
        return {}
    try:
        summary = open_json(path, "a summary")
    except (json.JSONDecodeError, UnicodeDecodeError) as exc:
        raise InputError(f"{path}: not JSON ({exc})") from None
    if not isinstance(summary, dict):
        raise InputError(f"{path}: not a JSON object")
    return summary


def load_resolved(path):
    """scenario.json of a run (auvsim writes it): {"auvlos_version", "scenario": {...}, "path_ned_m"}."""
    try:
        doc = open_json(path, "a resolved scenario")
    except UnicodeDecodeError:
        raise InputError(f"{path}: not a text file") from None
    except json.JSONDecodeError as exc:
        raise InputError(f"{path}:{exc.lineno}: not JSON ({exc.msg})") from None
    return check_resolved(doc, path)


def check_resolved(doc, path):
    """A resolved scenario document already parsed (from a file or from memory)."""
    if not isinstance(doc, dict) or not isinstance(doc.get("scenario"), dict):
        raise InputError(f"{path}: not a resolved scenario of auvsim (no 'scenario' map)")
    if not isinstance(doc.get("path_ned_m", []), list):
        raise InputError(f"{path}: 'path_ned_m' must be a list")
    return doc


def xyz(value, path, key):
    """A [x, y, z] (or [x, y]) list of finite numbers."""
    if not isinstance(value, (list, tuple)) or len(value) not in (2, 3):
        raise InputError(f"{path}: '{key}' must be [x, y, z] (got {value!r})")
    try:
        out = [float(v) for v in value]
    except (TypeError, ValueError):
        raise InputError(f"{path}: '{key}' must hold numbers (got {value!r})") from None
    if not all(math.isfinite(v) for v in out):
        raise InputError(f"{path}: '{key}' must hold finite numbers (got {value!r})")
    return out + [0.0] * (3 - len(out))


def section(tree, name, path):
    value = tree.get(name) or {}
    if not isinstance(value, dict):
        raise InputError(f"{path}: '{name}' must be a map")
    return value


def number(sec, key, default, path, prefix):
    value = sec.get(key, default)
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
        raise InputError(f"{path}: '{prefix}.{key}' must be a number (got {value!r})")
    return float(value)


def fin_mounts(tail_roll_deg):
    """Where the torpedo's fins 1..4 sit on the tail: "mount 270° top rudder", ... (their roll
    angle about the body x axis, 0 = starboard; named only when the tail is not rolled)."""
    names = (" top rudder", " bottom rudder", " port stern plane", " starboard stern plane")
    if tail_roll_deg != 0:
        names = ("",) * 4
    return [f"mount {(base + tail_roll_deg) % 360:g}°{name}" for base, name in zip((270, 90, 180, 0), names)]


def read_scenario(path, doc=None):
    """What the figures and the page need from a resolved scenario (the file `path`, or the
    document `doc` already parsed, `path` then only naming it): waypoints flown, switching,
    obstacles, planner goal, path field, vehicle model and actuator limits, seabed, name.
    Without either, an empty description (no path)."""
    sc = {"waypoints": [], "switching": "along_track", "radius_m": None, "obstacles": [], "goal": None,
          "path_field": None, "source": path, "model": "remus100", "tail_roll_deg": 0.0,
          "rudder_limit_deg": DEFAULT_RUDDER_LIMIT_DEG, "stern_limit_deg": DEFAULT_STERN_LIMIT_DEG,
          "rpm_limit": DEFAULT_RPM_LIMIT, "seabed_depth_m": 0.0, "name": ""}
    if doc is None and path is None:
        return sc
    doc = load_resolved(path) if doc is None else check_resolved(doc, path)
    tree = doc["scenario"]
    for k, p in enumerate(doc.get("path_ned_m", [])):
        sc["waypoints"].append(xyz(p, path, f"path_ned_m[{k}]"))
    sc["name"] = str(tree.get("name", ""))
    guidance = section(tree, "guidance", path)
    sc["switching"] = str(guidance.get("switching", "along_track"))
    if sc["switching"] in ("radius", "sphere"):
        sc["radius_m"] = number(guidance, "acceptance_radius_m", 5.0, path, "guidance")
    planner = section(tree, "planner", path)
    if "goal_ned_m" in planner:
        sc["goal"] = xyz(planner["goal_ned_m"], path, "planner.goal_ned_m")
    obstacles = planner.get("obstacles") or []
    if not isinstance(obstacles, list):
        raise InputError(f"{path}: 'planner.obstacles' must be a list")
    for k, o in enumerate(obstacles):
        if not isinstance(o, dict) or "center" not in o:
            raise InputError(f"{path}: 'planner.obstacles[{k}]' must be {{center: [x, y, z], radius_m: r}}")
        sc["obstacles"].append((xyz(o["center"], path, f"planner.obstacles[{k}].center"),
                                number(o, "radius_m", 1.0, path, f"planner.obstacles[{k}]")))
    field = section(tree, "path_field", path)
    if field:
        sc["path_field"] = {
            "shape": str(field.get("shape", "line")),
            "origin": xyz(field.get("origin_ned_m", [0, 0, 0]), path, "path_field.origin_ned_m"),
            "course_rad": math.radians(number(field, "course_deg", 0.0, path, "path_field")),
            "radius_m": number(field, "radius_m", 50.0, path, "path_field"),
            "length_m": number(field, "length_m", 400.0, path, "path_field"),
            "depth_m": number(field, "depth_m", 0.0, path, "path_field")}
    vehicle = section(tree, "vehicle", path)
    sc["model"] = str(vehicle.get("model", "remus100"))
    sc["tail_roll_deg"] = number(section(vehicle, "torpedo", path), "tail_roll_deg", 0.0, path, "vehicle.torpedo")
    sc["rudder_limit_deg"] = number(vehicle, "rudder_limit_deg", DEFAULT_RUDDER_LIMIT_DEG, path, "vehicle")
    sc["stern_limit_deg"] = number(vehicle, "stern_plane_limit_deg", DEFAULT_STERN_LIMIT_DEG, path, "vehicle")
    sc["rpm_limit"] = number(vehicle, "rpm_limit", DEFAULT_RPM_LIMIT, path, "vehicle")
    sc["seabed_depth_m"] = number(section(tree, "environment", path), "seabed_depth_m", 0.0, path, "environment")
    return sc
