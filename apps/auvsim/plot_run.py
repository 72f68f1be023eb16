#!/usr/bin/python3
"""Draw the PNG figures of one auvsim run from its CSV log, summary and resolved scenario.

Usage (Debian's interpreter, it has matplotlib):
  /usr/bin/python3 apps/auvsim/plot_run.py OUT_DIR
  /usr/bin/python3 apps/auvsim/plot_run.py --csv LOG.csv [--summary SUMMARY.json]
                                           [--scenario SCENARIO.json] --out DIR

See --help for the inputs and how they default. Frames and units: NED, x north, y east,
z down = depth [m]; angles are drawn in degrees. Exit codes: 0 written; 2 missing or garbled
input (one message naming the file, no traceback); 3 matplotlib or numpy missing.
"""

import argparse
import csv
import math
import os
import sys

sys.dont_write_bytecode = True  # no __pycache__ in the source tree
_HERE = os.path.dirname(os.path.abspath(__file__))
# run_files.py lies beside this script where it is built or installed, in apps/common in the source tree.
sys.path[:0] = [_HERE, os.path.join(_HERE, "..", "common")]
import run_files  # noqa: E402
from run_files import (DEFAULT_RPM_LIMIT, DEFAULT_RUDDER_LIMIT_DEG, DEFAULT_STERN_LIMIT_DEG,  # noqa: E402
                       InputError, read_scenario, read_summary)

EXIT_BAD_INPUT = 2
EXIT_NO_MATPLOTLIB = 3

HELP_EPILOG = """inputs:
  OUT_DIR           a run's output folder: --csv defaults to OUT_DIR/log.csv, --summary to
                    OUT_DIR/summary.json (optional), --scenario to OUT_DIR/scenario.json,
                    --out to OUT_DIR.
  --csv             the log written by auvsim (columns as in auvlos/sim/log/csv_log.hpp:
                    t_s, x_m, y_m, z_m, ..., segment, x_e_m, y_e_m, z_e_m, V_e_m2, status).
  --summary         summary.json (scenario name, status, capture time, track RMS).
  --scenario        the resolved scenario auvsim wrote when the run started
                    (scenario.json: every key as flown, after --set and with the
                    defaults, and path_ned_m, the waypoints flown -- the planned ones
                    for a planner scenario). Nothing else is read: no scenario YAML.
                    Without one the figures are drawn without the path (a note says so).

figures (in --out): plan.png, depth.png, track_errors.png, attitude.png, actuators.png,
lyapunov.png, overview.png; and firmware.png for a firmware-in-the-loop run (a log with
the column fw_instructions: auvsim --firmware).

exit codes: 0 written; 2 missing or garbled input; 3 matplotlib/numpy missing
(install python3-matplotlib python3-numpy: cmake/deps.sh plots)."""

REQUIRED_COLUMNS = (
    "t_s", "x_m", "y_m", "z_m", "theta_rad", "psi_rad", "u_mps", "delta_r_rad", "delta_s_rad", "n_rpm",
    "delta_r_cmd_rad", "delta_s_cmd_rad", "n_cmd_rpm", "psi_d_rad", "theta_d_rad", "u_d_mps", "segment",
    "y_e_m", "z_e_m", "V_e_m2")
# Each tail fin's state and command (logs before the per-fin columns lack them).
FIN_COLUMNS = tuple(f"delta_{k}_rad" for k in range(1, 5)) + tuple(f"delta_{k}_cmd_rad" for k in range(1, 5))
# The firmware-in-the-loop columns (auvsim --firmware; docs/firmware-in-the-loop.md): firmware.png.
FIRMWARE_COLUMNS = ("fw_instructions", "fw_over_budget", "link_event")
V_E_FLOOR_M2 = 1e-6              # V_e below this is drawn at this value on the log axis [m^2]


NO_MATPLOTLIB_HINT = ("run it with Debian's /usr/bin/python3 "
                      "(packages python3-matplotlib python3-numpy, see cmake/deps.sh plots)")

try:
    import numpy as np
except ImportError as exc:  # pragma: no cover - depends on the interpreter
    print(f"{os.path.basename(sys.argv[0])}: {exc}; {NO_MATPLOTLIB_HINT}", file=sys.stderr)
    sys.exit(EXIT_NO_MATPLOTLIB)

plt = None     # matplotlib.pyplot, set by main() once the inputs are read
Circle = None  # matplotlib.patches.Circle


def load_matplotlib():
    """Import matplotlib (Agg backend) only when there is something to draw (it is slow).
    Also used by apps/fields/plot_fields.py. @return (pyplot, patches.Circle)"""
    try:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot
        import matplotlib.patches
    except ImportError as exc:  # pragma: no cover - depends on the interpreter
        print(f"{os.path.basename(sys.argv[0])}: {exc}; {NO_MATPLOTLIB_HINT}", file=sys.stderr)
        sys.exit(EXIT_NO_MATPLOTLIB)
    return matplotlib.pyplot, matplotlib.patches.Circle


# ---------------------------------------------------------------------------------------------
# Inputs


def read_log(path):
    """The numeric columns of the CSV log as arrays (the text column `status` is skipped)."""
    log = {c: np.array(v) for c, v in run_files.read_columns(path, REQUIRED_COLUMNS, FIN_COLUMNS).items()}
    if not all(c in log for c in FIN_COLUMNS):  # all four fins or none
        for c in FIN_COLUMNS:
            log.pop(c, None)
    log["segment"] = log["segment"].astype(int)
    log.update(read_firmware_columns(path))
    return log


def read_firmware_columns(path):
    """The firmware-in-the-loop columns of a log read by read_log, or {} when it has none: the
    image's cost per tick (an empty cell where it did not run the tick), its over-budget flag and
    the link's event names."""
    cost, over, events = [], [], []
    try:
        with open(path, newline="", encoding="utf-8") as f:
            reader = csv.reader(f)
            header = next(reader, None) or []
            if not all(c in header for c in FIRMWARE_COLUMNS):
                return {}
            idx = [header.index(c) for c in FIRMWARE_COLUMNS]
            for row in reader:
                if not row:
                    continue
                try:
                    cost.append(float(row[idx[0]]) if row[idx[0]] else math.nan)
                    over.append(float(row[idx[1]]))
                except ValueError:
                    raise InputError(f"{path}:{reader.line_num}: not a number in a firmware column") from None
                events.append(row[idx[2]])
    except OSError as exc:
        raise InputError(f"cannot read {path}: {exc.strerror}") from None
    return {"fw_instructions": np.array(cost), "fw_over_budget": np.array(over), "link_event": events}


def find_scenario(args, run_dir):
    """The resolved scenario to use, and a note when there is none."""
    if args.scenario:
        return args.scenario, None
    if run_dir:
        candidate = os.path.join(run_dir, "scenario.json")
        if os.path.exists(candidate):
            return candidate, None
    return None, "no scenario.json in the run folder: figures without the path (pass --scenario)"


# ---------------------------------------------------------------------------------------------
# Derived series


def segment_switches(log):
    """(time, new segment) at every change of the active segment."""
    seg = log["segment"]
    at = np.nonzero(np.diff(seg) != 0)[0] + 1
    return [(log["t_s"][i], int(seg[i])) for i in at]


def path_depth(log, waypoints):
    """Depth of the path below the vehicle: the active leg's depth at the vehicle's horizontal
    projection onto it (clamped to the leg), per tick [m]; None without waypoints."""
    if len(waypoints) < 2:
        return None
    wp = np.array(waypoints)
    seg = np.clip(log["segment"], 0, len(wp) - 2)
    a, b = wp[seg], wp[seg + 1]
    ab = b[:, :2] - a[:, :2]
    ap = np.stack([log["x_m"], log["y_m"]], axis=1) - a[:, :2]
    len2 = np.maximum(np.sum(ab * ab, axis=1), 1e-12)
    s = np.clip(np.sum(ap * ab, axis=1) / len2, 0.0, 1.0)
    return a[:, 2] + s * (b[:, 2] - a[:, 2])


def unwrap_pair_deg(actual_rad, command_rad):
    """Heading in degrees, unwrapped; the command drawn within +-180 deg of the actual heading."""
    actual = np.unwrap(actual_rad)
    command = actual + (np.asarray(command_rad) - actual + math.pi) % (2 * math.pi) - math.pi
    return np.degrees(actual), np.degrees(command)


# ---------------------------------------------------------------------------------------------
# Drawing


def mark_switches(ax, switches, label=True):
    for k, (t, seg) in enumerate(switches):
        ax.axvline(t, color="0.45", ls=":", lw=1.0, label="segment switch (WPk reached)" if (label and k == 0) else None)


def label_switches(ax, switches):
    """Name the waypoint reached at each switch at the top of the axis."""
    for t, seg in switches:
        ax.annotate(f"WP{seg}", (t, 1.0), xycoords=("data", "axes fraction"), xytext=(2, -10),
                    textcoords="offset points", fontsize=8, color="0.3")


def draw_plan(ax, log, sc):
    x, y = log["x_m"], log["y_m"]
    wps = sc["waypoints"]
    for k, (c, r) in enumerate(sc["obstacles"]):
        ax.add_patch(Circle((c[1], c[0]), r, facecolor="0.7", edgecolor="black", zorder=1,
                            label="obstacle" if k == 0 else None))
    if sc["goal"] is not None:
        ax.plot(sc["goal"][1], sc["goal"][0], "*", color="gold", mec="black", ms=15, zorder=5, label="planner goal")
    pf = sc["path_field"]
    if pf is not None and pf["shape"] == "line":
        s = np.array([0.0, pf["length_m"]])
        ax.plot(pf["origin"][1] + s * math.sin(pf["course_rad"]), pf["origin"][0] + s * math.cos(pf["course_rad"]),
                "k--", lw=1.2, label="path (line field)")
    elif pf is not None and pf["shape"] == "orbit":
        ax.add_patch(Circle((pf["origin"][1], pf["origin"][0]), pf["radius_m"], fill=False, ls="--", color="black",
                            label="path (orbit field)"))
    if wps:
        w = np.array(wps)
        ax.plot(w[:, 1], w[:, 0], "k--", lw=1.2, label="path (waypoint legs)", zorder=2)
        ax.plot(w[:, 1], w[:, 0], "o", color="white", mec="black", ms=7, zorder=4, label="waypoint WPk")
        for k, p in enumerate(w):
            ax.annotate(f"WP{k}", (p[1], p[0]), xytext=(6, 6), textcoords="offset points", fontsize=9,
                        fontweight="bold")
        draw_acceptance(ax, w, sc)
    ax.plot(y, x, color="tab:blue", lw=1.8, label="vehicle track", zorder=3)
    ax.plot(y[0], x[0], "^", color="tab:green", mec="black", ms=9, zorder=6, label="start")
    ax.plot(y[-1], x[-1], "s", color="tab:red", mec="black", ms=7, zorder=6, label="end")
    ax.set_aspect("equal", adjustable="datalim")
    ax.set_xlabel("y east [m]")
    ax.set_ylabel("x north [m]")
    ax.grid(True, alpha=0.3)


def draw_acceptance(ax, w, sc):
    """Acceptance circles (sphere rule: its horizontal section) or switching lines (radius rule:
    remaining along-track distance R before the waypoint)."""
    r = sc["radius_m"]
    if r is None:
        return
    for k in range(1, len(w)):
        if sc["switching"] == "sphere":
            ax.add_patch(Circle((w[k][1], w[k][0]), r, fill=False, color="tab:purple", lw=1.2, zorder=4,
                                label=f"acceptance sphere R = {r:g} m" if k == 1 else None))
        else:
            d = w[k][:2] - w[k - 1][:2]
            n = np.linalg.norm(d)
            if n <= 0:
                continue
            t, perp = d / n, np.array([-d[1], d[0]]) / n
            c = w[k][:2] - r * t
            ends = np.array([c - r * perp, c + r * perp])
            ax.plot(ends[:, 1], ends[:, 0], color="tab:purple", lw=2, zorder=4,
                    label=f"switch line: {r:g} m along-track before WPk" if k == 1 else None)


def draw_depth(ax, log, sc, switches):
    t = log["t_s"]
    ref = path_depth(log, sc["waypoints"])
    if ref is not None:
        ax.plot(t, ref, "k--", lw=1.2, label="path depth (active leg, at the vehicle)")
        for tt, seg in switches:
            if seg < len(sc["waypoints"]):
                ax.plot(tt, sc["waypoints"][seg][2], "o", color="white", mec="black", ms=6, zorder=4)
        wps = sc["waypoints"]
        if len(wps) >= 2:
            ax.plot(t[0], wps[0][2], "o", color="white", mec="black", ms=6, zorder=4, label="waypoint depth (when reached)")
    elif sc["path_field"] is not None:
        ax.axhline(sc["path_field"]["depth_m"], color="k", ls="--", lw=1.2, label="held depth")
    ax.plot(t, log["z_m"], color="tab:blue", lw=1.6, label="vehicle depth z")
    mark_switches(ax, switches)
    label_switches(ax, switches)
    ax.invert_yaxis()
    ax.set_xlabel("time t [s]")
    ax.set_ylabel("depth z [m] (down)")
    ax.grid(True, alpha=0.3)


def draw_errors(axes, log, summary, switches):
    t = log["t_s"]
    for ax, col, name, rms_key in ((axes[0], "y_e_m", "cross-track error y_e", "cross_track_rms_m"),
                                   (axes[1], "z_e_m", "vertical-track error z_e", "vertical_track_rms_m")):
        rms = summary.get(rms_key)
        extra = f" (RMS after capture {rms:.2f} m)" if isinstance(rms, (int, float)) else ""
        ax.plot(t, log[col], color="tab:blue", lw=1.4, label=name + extra)
        ax.axhline(0, color="black", lw=0.8)
        capture = summary.get("capture_time_s")
        if isinstance(capture, (int, float)):
            ax.axvline(capture, color="tab:green", ls="--", lw=1.2, label=f"captured at {capture:.1f} s")
        mark_switches(ax, switches)
        ax.grid(True, alpha=0.3)
        ax.legend(loc="best", fontsize=8)
    axes[0].set_ylabel("y_e [m] (> 0 starboard of the leg)")
    axes[1].set_ylabel("z_e [m] (> 0 below the leg)")
    label_switches(axes[0], switches)
    axes[1].set_xlabel("time t [s]")


def draw_lyapunov(ax, log, switches):
    v = np.maximum(log["V_e_m2"], V_E_FLOOR_M2)
    ax.semilogy(log["t_s"], v, color="tab:red", lw=1.4, label="V_e = (y_e² + z_e²)/2")
    mark_switches(ax, switches)
    label_switches(ax, switches)
    ax.set_xlabel("time t [s]")
    ax.set_ylabel(f"V_e [m²] (log; < {V_E_FLOOR_M2:g} drawn at {V_E_FLOOR_M2:g})")
    ax.grid(True, which="both", alpha=0.3)


def run_title(summary, what):
    name = summary.get("scenario", "")
    status = summary.get("status")
    tail = f" — {name}" if name else ""
    if status:
        tail += f" ({status})"
    return what + tail


def save(fig, out_dir, name):
    path = os.path.join(out_dir, name)
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def fig_plan(log, sc, summary, out_dir):
    fig, ax = plt.subplots(figsize=(8, 8))
    draw_plan(ax, log, sc)
    extra = ""
    if sc["waypoints"]:
        rule = {"along_track": "along-track (switch when the leg is passed)",
                "radius": "remaining along-track distance <= R", "sphere": "sphere of radius R"}
        extra = f"\nwaypoint switching: {rule.get(sc['switching'], sc['switching'])}"
    elif sc["goal"] is not None:
        extra = "\nno planned waypoints (the planner failed before the run)"
    ax.set_title(run_title(summary, "Plan view, north up") + extra)
    ax.legend(loc="best", fontsize=8, framealpha=0.9)
    fig.tight_layout()
    return save(fig, out_dir, "plan.png")


def fig_depth(log, sc, summary, switches, out_dir):
    fig, ax = plt.subplots(figsize=(10, 5))
    draw_depth(ax, log, sc, switches)
    ax.set_title(run_title(summary, "Depth profile (deeper is lower)"))
    ax.legend(loc="best", fontsize=8)
    fig.tight_layout()
    return save(fig, out_dir, "depth.png")


def fig_errors(log, summary, switches, out_dir):
    fig, axes = plt.subplots(2, 1, figsize=(10, 6.5), sharex=True)
    draw_errors(axes, log, summary, switches)
    axes[0].set_title(run_title(summary, "Path-frame track errors of the active leg"))
    fig.tight_layout()
    return save(fig, out_dir, "track_errors.png")


def fig_attitude(log, summary, switches, out_dir):
    t = log["t_s"]
    fig, axes = plt.subplots(3, 1, figsize=(10, 8.5), sharex=True)
    psi, psi_d = unwrap_pair_deg(log["psi_rad"], log["psi_d_rad"])
    rows = ((axes[0], psi, psi_d, "heading psi [deg] (unwrapped, 0 = north)", "psi", "psi_d"),
            (axes[1], np.degrees(log["theta_rad"]), np.degrees(log["theta_d_rad"]), "pitch theta [deg] (> 0 nose up)",
             "theta", "theta_d"),
            (axes[2], log["u_mps"], log["u_d_mps"], "surge speed u [m/s]", "u", "u_d"))
    for ax, actual, command, ylabel, a_name, c_name in rows:
        ax.plot(t, command, color="black", ls="--", lw=1.2, label=f"commanded {c_name}")
        ax.plot(t, actual, color="tab:blue", lw=1.4, label=f"actual {a_name}")
        mark_switches(ax, switches, label=False)
        ax.set_ylabel(ylabel)
        ax.grid(True, alpha=0.3)
        ax.legend(loc="best", fontsize=8)
    label_switches(axes[0], switches)
    axes[0].set_title(run_title(summary, "Commanded vs actual heading, pitch and speed"))
    axes[2].set_xlabel("time t [s] (dotted: segment switches)")
    fig.tight_layout()
    return save(fig, out_dir, "attitude.png")


def actuator_rows(log, sc):
    """The vehicle's actuators: (state, command, label, limit, unit, symmetric limit) per panel.
    The torpedo's four fins (vehicle.model: torpedo; fins 1 and 2 have the rudder limit, 3 and 4
    the stern-plane limit), else the REMUS 100's rudder and stern plane; then the propeller."""
    rudder = sc.get("rudder_limit_deg", DEFAULT_RUDDER_LIMIT_DEG)
    stern = sc.get("stern_limit_deg", DEFAULT_STERN_LIMIT_DEG)
    if sc.get("model") == "torpedo" and "delta_1_rad" in log:
        mounts = run_files.fin_mounts(sc.get("tail_roll_deg", 0.0))
        rows = [(np.degrees(log[f"delta_{k}_rad"]), np.degrees(log[f"delta_{k}_cmd_rad"]),
                 f"fin {k} delta_{k} [deg]\n({mounts[k - 1]})", rudder if k <= 2 else stern, "°", True)
                for k in range(1, 5)]
    else:
        rows = [(np.degrees(log["delta_r_rad"]), np.degrees(log["delta_r_cmd_rad"]), "rudder delta_r [deg]", rudder,
                 "°", True),
                (np.degrees(log["delta_s_rad"]), np.degrees(log["delta_s_cmd_rad"]), "stern plane delta_s [deg]", stern,
                 "°", True)]
    rows.append((log["n_rpm"], log["n_cmd_rpm"], "propeller n [rpm]", sc.get("rpm_limit", DEFAULT_RPM_LIMIT), " rpm",
                 False))
    return rows


def fig_actuators(log, sc, summary, switches, out_dir):
    t = log["t_s"]
    rows = actuator_rows(log, sc)
    fig, axes = plt.subplots(len(rows), 1, figsize=(10, 2.8 * len(rows) + 0.1), sharex=True)
    for ax, (actual, command, ylabel, limit, unit, symmetric) in zip(axes, rows):
        ax.plot(t, command, color="black", ls="--", lw=1.0, label="commanded")
        ax.plot(t, actual, color="tab:blue", lw=1.4, label="actual (actuator state)")
        if symmetric or np.max(np.abs(command)) > 0.8 * limit:
            for sgn in (1, -1) if symmetric else (1,):
                ax.axhline(sgn * limit, color="tab:red", lw=1.0, ls="-.",
                           label=f"limit ±{limit:g}{unit}" if sgn == 1 else None)
        if symmetric:
            ax.set_ylim(-1.15 * limit, 1.15 * limit)
        mark_switches(ax, switches, label=False)
        ax.set_ylabel(ylabel)
        ax.grid(True, alpha=0.3)
        ax.legend(loc="best", fontsize=8)
    label_switches(axes[0], switches)
    axes[0].set_title(run_title(summary, "Actuators: commanded vs actual"))
    axes[-1].set_xlabel("time t [s] (dotted: segment switches)")
    fig.tight_layout()
    return save(fig, out_dir, "actuators.png")


def fig_lyapunov(log, summary, switches, out_dir):
    fig, ax = plt.subplots(figsize=(10, 4.8))
    draw_lyapunov(ax, log, switches)
    ax.set_title(run_title(summary, "Lyapunov function of the track errors, log axis"))
    ax.legend(loc="best", fontsize=8)
    fig.tight_layout()
    return save(fig, out_dir, "lyapunov.png")


def fig_firmware(log, summary, switches, out_dir):
    """The image's instructions per logged tick, its budget, and the link's events."""
    fw = summary.get("firmware") or {}
    fig, ax = plt.subplots(figsize=(10, 4.5))
    t = log["t_s"]
    cost = log["fw_instructions"]
    ran = np.isfinite(cost)
    ax.plot(t[ran], cost[ran], ".", ms=2, color="tab:blue", label="instructions of the tick (logged ticks)")
    over = ran & (log["fw_over_budget"] > 0)
    if np.any(over):
        ax.plot(t[over], cost[over], "x", color="tab:red", label="over the budget")
    budget = fw.get("budget_instructions")
    top = np.nanmax(cost) if np.any(ran) else 1.0
    if isinstance(budget, (int, float)) and budget <= 2 * top:
        ax.axhline(budget, color="tab:red", lw=1, ls="--", label=f"budget {budget:.0f}")
    elif isinstance(budget, (int, float)):
        ax.plot([], [], " ", label=f"budget {budget:.0f} (off the scale)")
    events = [(ti, e) for ti, e in zip(t, log["link_event"]) if e]
    for k, (ti, e) in enumerate(events[:40]):
        ax.axvline(ti, color="tab:orange", lw=0.8, alpha=0.6, label="link event" if k == 0 else None)
    mark_switches(ax, switches, label=False)
    ax.set_ylim(0, 1.15 * top)
    ax.set_xlabel("t [s]")
    ax.set_ylabel("instructions per tick")
    name = fw.get("name", "")
    ax.set_title(run_title(summary, f"Firmware in the loop: {name} on {fw.get('machine', '?')}"), loc="left")
    ax.legend(loc="lower right", fontsize=8, framealpha=0.9)
    fig.tight_layout()
    return save(fig, out_dir, "firmware.png")


def fig_overview(log, sc, summary, switches, out_dir):
    fig = plt.figure(figsize=(15, 9))
    grid = fig.add_gridspec(3, 2, width_ratios=(1, 1.3))
    plan = fig.add_subplot(grid[:, 0])
    draw_plan(plan, log, sc)
    plan.legend(loc="best", fontsize=7, framealpha=0.9)
    plan.set_title("Plan view, north up")
    depth = fig.add_subplot(grid[0, 1])
    draw_depth(depth, log, sc, switches)
    depth.set_title("Depth")
    errors = fig.add_subplot(grid[1, 1], sharex=depth)
    t = log["t_s"]
    errors.plot(t, log["y_e_m"], color="tab:blue", lw=1.3, label="cross-track y_e")
    errors.plot(t, log["z_e_m"], color="tab:orange", lw=1.3, label="vertical-track z_e")
    errors.axhline(0, color="black", lw=0.8)
    mark_switches(errors, switches, label=False)
    errors.set_ylabel("track error [m]")
    errors.grid(True, alpha=0.3)
    errors.legend(loc="upper right", fontsize=7)
    errors.set_title("Track errors")
    lyap = fig.add_subplot(grid[2, 1], sharex=depth)
    draw_lyapunov(lyap, log, switches)
    lyap.set_title("V_e")
    text = [summary.get("scenario", ""), f"status {summary.get('status', '?')}"]
    if isinstance(summary.get("cross_track_rms_m"), (int, float)):
        text.append(f"cross-track RMS {summary['cross_track_rms_m']:.2f} m")
    fig.suptitle(" — ".join(s for s in text if s))
    fig.tight_layout()
    return save(fig, out_dir, "overview.png")


def main(argv):
    parser = argparse.ArgumentParser(
        prog="plot_run.py", formatter_class=argparse.RawDescriptionHelpFormatter,
        description="Draw the PNG figures of one auvsim run.", epilog=HELP_EPILOG)
    parser.add_argument("run_dir", nargs="?", metavar="OUT_DIR", help="the run's output folder")
    parser.add_argument("--csv", metavar="LOG.csv", help="the CSV log (default OUT_DIR/log.csv)")
    parser.add_argument("--summary", metavar="SUMMARY.json", help="the summary (default OUT_DIR/summary.json)")
    parser.add_argument("--scenario", metavar="FILE", help="the resolved scenario (default OUT_DIR/scenario.json)")
    parser.add_argument("--out", metavar="DIR", help="where to write the PNGs (default OUT_DIR)")
    args = parser.parse_args(argv)
    run_dir = args.run_dir
    csv_path = args.csv or (os.path.join(run_dir, "log.csv") if run_dir else None)
    out_dir = args.out or run_dir
    if not csv_path or not out_dir:
        parser.error("give OUT_DIR, or --csv and --out")
    summary_path = args.summary or (os.path.join(run_dir, "summary.json") if run_dir else None)
    try:
        log = read_log(csv_path)
        summary = read_summary(summary_path, required=args.summary is not None)
        scenario_path, note = find_scenario(args, run_dir)
        if note:
            print(f"plot_run.py: note: {note}", file=sys.stderr)
        sc = read_scenario(scenario_path)
        os.makedirs(out_dir, exist_ok=True)
        global plt, Circle
        plt, Circle = load_matplotlib()
        switches = segment_switches(log)
        written = [fig_plan(log, sc, summary, out_dir), fig_depth(log, sc, summary, switches, out_dir),
                   fig_errors(log, summary, switches, out_dir), fig_attitude(log, summary, switches, out_dir),
                   fig_actuators(log, sc, summary, switches, out_dir), fig_lyapunov(log, summary, switches, out_dir),
                   fig_overview(log, sc, summary, switches, out_dir)]
        if "fw_instructions" in log:
            written.append(fig_firmware(log, summary, switches, out_dir))
    except InputError as exc:
        print(f"plot_run.py: {exc}", file=sys.stderr)
        return EXIT_BAD_INPUT
    except OSError as exc:
        print(f"plot_run.py: cannot write into {out_dir}: {exc.strerror}", file=sys.stderr)
        return EXIT_BAD_INPUT
    print(f"plot_run.py: wrote {', '.join(os.path.basename(w) for w in written)} into {out_dir}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
