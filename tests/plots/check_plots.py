#!/usr/bin/python3
"""Checks of the figure scripts, run by ctest (tests/plots/CMakeLists.txt).

  check_plots.py fields SOURCE_DIR AUVFIELDS   field grids against hand-worked facts, 4 PNGs
  check_plots.py run SOURCE_DIR                plot_run.py on a synthetic log, 7 PNGs (8 with the
                                               firmware-in-the-loop columns)
  check_plots.py bad SOURCE_DIR AUVFIELDS      garbled inputs: exit code 2, one clear message
  check_plots.py flown SOURCE_DIR AUVSIM        the figures of real runs draw the path flown: a
                                               scenario outside the tree, a --set override, a
                                               planner run (from scenario.json and the log only)

Exit 0 pass, 1 fail (the reasons printed), 77 skip (no matplotlib/numpy for this python).
"""

import json
import math
import os
import re
import struct
import subprocess
import sys
import tempfile

SKIP = 77
PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"
MIN_PNG_BYTES = 10_000  # a drawn figure with axes and text is far larger than an empty canvas
MIN_PNG_SIDE_PX = 300

try:
    import numpy as np
    import matplotlib  # noqa: F401  (the scripts under test need it)
except ImportError as exc:
    print(f"skipped: {sys.executable} lacks {exc.name} (Debian python3-matplotlib python3-numpy)")
    sys.exit(SKIP)

failures = []


def check(cond, what):
    if not cond:
        failures.append(what)
        print("FAIL:", what)


def run(cmd, cwd=None):
    return subprocess.run([str(c) for c in cmd], capture_output=True, text=True, timeout=100, cwd=cwd)


def check_png(path):
    name = os.path.basename(path)
    if not os.path.exists(path):
        check(False, f"{name} was not written")
        return
    with open(path, "rb") as f:
        head = f.read(24)
    check(head[:8] == PNG_SIGNATURE, f"{name}: not a PNG (signature {head[:8]!r})")
    check(head[12:16] == b"IHDR", f"{name}: no IHDR chunk first")
    width, height = struct.unpack(">II", head[16:24])
    check(min(width, height) >= MIN_PNG_SIDE_PX, f"{name}: only {width} x {height} px")
    size = os.path.getsize(path)
    check(size >= MIN_PNG_BYTES, f"{name}: only {size} bytes")


def read_csv(path):
    with open(path, encoding="utf-8") as f:
        header = f.readline().strip().split(",")
    data = np.loadtxt(path, delimiter=",", skiprows=1, ndmin=2)
    return {c: data[:, k] for k, c in enumerate(header)}


# ---------------------------------------------------------------------------------------------


def check_fields(src, auvfields):
    with tempfile.TemporaryDirectory(prefix="auvlos_fields_") as d:
        r = run([auvfields, d])
        check(r.returncode == 0, f"auvfields exit {r.returncode}: {r.stderr.strip()}")
        with open(os.path.join(d, "fields.json"), encoding="utf-8") as f:
            meta = json.load(f)

        # Fig. 1: U_att = 1/2 zeta d^2 within d*, d* zeta d - 1/2 zeta d*^2 beyond (Choset et al.
        # 2005, sec. 4.1): minimum 0 at the goal, and the value at hand-picked distances.
        a = read_csv(os.path.join(d, "grid_attractive.csv"))
        zeta, ds = meta["attractive"]["attractive_gain"], meta["attractive"]["switch_distance_m"]
        goal = meta["attractive"]["goal_ned_m"]
        k = int(np.argmin(a["U_att"]))
        check(abs(a["x_m"][k] - goal[0]) < 1e-9 and abs(a["y_m"][k] - goal[1]) < 1e-9,
              f"attractive minimum at ({a['x_m'][k]}, {a['y_m'][k]}), not at the goal {goal}")
        check(a["U_att"][k] == 0.0, f"attractive minimum {a['U_att'][k]} is not 0")
        for x, y in ((6.0, 8.0), (12.0, 16.0), (30.0, 40.0), (-48.0, 14.0)):
            dist = math.hypot(x - goal[0], y - goal[1])
            want = 0.5 * zeta * dist ** 2 if dist <= ds else ds * zeta * dist - 0.5 * zeta * ds ** 2
            m = (a["x_m"] == x) & (a["y_m"] == y)
            check(m.sum() == 1 and abs(a["U_att"][m][0] - want) <= 1e-6 * max(1.0, want),
                  f"U_att at ({x}, {y}) is {a['U_att'][m]}, expected {want}")

        # Fig. 2: U_rep is 0 beyond the influence distance, positive and decreasing inside it.
        rp = read_csv(os.path.join(d, "grid_repulsive.csv"))
        rho0 = meta["repulsive"]["influence_distance_m"]
        radius = meta["repulsive"]["radius_m"]
        hand_clearance = np.hypot(rp["x_m"], rp["y_m"]) - radius
        check(np.allclose(rp["clearance_m"], hand_clearance, atol=1e-6), "repulsive clearance is not |q| - r")
        outside = rp["clearance_m"] > rho0
        check(outside.sum() > 100 and np.all(rp["U_rep"][outside] == 0.0), "U_rep is not 0 beyond rho0")
        inside = (rp["clearance_m"] > 0) & (rp["clearance_m"] < rho0 - 1e-6)
        check(inside.sum() > 100 and np.all(rp["U_rep"][inside] > 0), "U_rep is not > 0 within rho0")
        order = np.argsort(rp["clearance_m"][inside])
        check(np.all(np.diff(rp["U_rep"][inside][order]) <= 1e-9), "U_rep does not decrease away from the obstacle")

        # Fig. 3: the streamline is trapped; the minimum lies on the symmetry axis, short of the
        # two obstacles, away from the goal, where |F| is tiny against the attraction d* zeta.
        lm = meta["local_minimum"]
        check(lm["streamline_status"] == "local_minimum", f"streamline status {lm['streamline_status']}")
        mx, my = lm["minimum_ned_m"]
        obst_x = lm["obstacles"][0]["center_ned_m"][0]
        check(abs(my) < 0.5, f"minimum off the symmetry axis y = 0: {my}")
        check(lm["start_ned_m"][0] < mx < obst_x, f"minimum x = {mx} not between the start and the obstacles")
        check(lm["minimum_distance_to_goal_m"] > 10, "the minimum is the goal")
        pull = lm["switch_distance_m"] * lm["attractive_gain"]
        check(lm["minimum_force"] < 0.01 * pull, f"|F| = {lm['minimum_force']} at the minimum is not ~0")
        g = read_csv(os.path.join(d, "grid_local_minimum.csv"))
        near = np.hypot(g["x_m"] - mx, g["y_m"] - my) < 6
        check(near.sum() >= 9 and np.all(g["U"][near] >= lm["minimum_potential"] - 1e-6),
              "a grid node near the minimum has a lower U")
        s = read_csv(os.path.join(d, "streamline_local_minimum.csv"))
        check(math.hypot(s["x_m"][-1] - mx, s["y_m"][-1] - my) < 3, "the streamline does not end at the minimum")

        # Fig. 4 (Nelson line field): e_y by hand; on both sides the course has a component
        # towards the line; on the line it is the line's course; far off, about chi_inf off it.
        ln = meta["line"]
        chi_q, chi_inf = ln["course_rad"], ln["approach_angle_rad"]
        f = read_csv(os.path.join(d, "grid_line_field.csv"))
        e_y = -math.sin(chi_q) * f["x_m"] + math.cos(chi_q) * f["y_m"]
        check(np.allclose(f["e_y_m"], e_y, atol=1e-6), "line-field e_y is not the hand-computed cross-track")
        towards = -np.sign(e_y) * (-math.sin(chi_q) * np.cos(f["chi_d_rad"]) + math.cos(chi_q) * np.sin(f["chi_d_rad"]))
        off = np.abs(e_y) > 1
        check(np.sum(off & (e_y > 0)) > 20 and np.sum(off & (e_y < 0)) > 20, "the grid does not cover both sides")
        check(np.all(towards[off] > 0), "the line field does not point towards the line on both sides")
        on = np.abs(e_y) < 1e-6
        check(on.sum() >= 5 and np.allclose(f["chi_d_rad"][on], chi_q, atol=1e-9), "on the line chi_d != chi_q")
        # |chi_d - chi_q| = chi_inf (2/pi) atan(k |e_y|): below chi_inf, growing with |e_y|.
        dev = np.abs((f["chi_d_rad"] - chi_q + math.pi) % (2 * math.pi) - math.pi)
        order = np.argsort(np.abs(e_y))
        check(np.all(dev < chi_inf) and np.all(np.diff(dev[order]) >= -1e-7),
              "|chi_d - chi_q| is not below chi_inf and growing with the distance from the line")
        far = np.abs(e_y) * ln["gain_per_m"] > 5  # (2/pi) atan(5) = 0.874
        check(far.sum() > 0 and np.all(dev[far] > 0.87 * chi_inf), "far from the line chi_d is not about chi_inf off")
        st = read_csv(os.path.join(d, "streamlines_line_field.csv"))
        for sid in np.unique(st["id"]):
            m = st["id"] == sid
            e = -math.sin(chi_q) * st["x_m"][m] + math.cos(chi_q) * st["y_m"][m]
            check(abs(e[-1]) < 2.0 < abs(e[0]), f"streamline {int(sid)} does not converge to the line ({e[0]:.1f} -> {e[-1]:.1f} m)")

        # Fig. 4 (landmark field, seed eq. 5): unit directions, each with a component towards the
        # line of landmarks (a sum of unit vectors to points on the line has one).
        lf = read_csv(os.path.join(d, "grid_landmark_field.csv"))
        norm = np.hypot(lf["dir_x"], lf["dir_y"])
        check(np.allclose(norm, 1.0, atol=1e-9), "landmark directions are not unit vectors")
        e_l = -math.sin(chi_q) * lf["x_m"] + math.cos(chi_q) * lf["y_m"]
        t_l = -np.sign(e_l) * (-math.sin(chi_q) * lf["dir_x"] + math.cos(chi_q) * lf["dir_y"])
        check(np.all(t_l[np.abs(e_l) > 1] > 0), "the landmark field does not point towards the line")

        r = run([sys.executable, os.path.join(src, "apps", "fields", "plot_fields.py"), d, "--out", os.path.join(d, "png")])
        check(r.returncode == 0, f"plot_fields.py exit {r.returncode}: {r.stderr.strip()}")
        for name in ("fig1_attractive.png", "fig2_repulsive.png", "fig3_local_minimum.png", "fig4_line_field.png"):
            check_png(os.path.join(d, "png", name))


# ---------------------------------------------------------------------------------------------

WAYPOINTS = [[0.0, 0.0, 5.0], [100.0, 0.0, 5.0], [100.0, -80.0, 15.0]]


def csv_columns(src):
    """The simulator's column list, read from its header (so the synthetic log matches it)."""
    with open(os.path.join(src, "include", "auvlos", "sim", "log", "csv_log.hpp"), encoding="utf-8") as f:
        text = f.read()
    block = re.search(r"kCsvColumns\{(.*?)\};", text, re.S)
    return re.findall(r'"([^"]+)"', block.group(1))


def write_synthetic_run(src, d):
    """A kinematic run along the waypoints: leg 0 north at 5 m, leg 1 west (heading through
    -90 deg) diving to 15 m; decaying cross-track and heading errors; one segment switch."""
    cols = csv_columns(src)
    wp = np.array(WAYPOINTS)
    rows = []
    speed, dt = 1.5, 0.5
    legs = [np.linalg.norm(wp[k + 1] - wp[k]) for k in range(len(wp) - 1)]
    t, s_total = 0.0, 0.0
    while s_total < sum(legs):
        seg = 0 if s_total < legs[0] else 1
        s = s_total - (legs[0] if seg else 0.0)
        a, b = wp[seg], wp[seg + 1]
        tang = (b - a) / legs[seg]
        chi = math.atan2(tang[1], tang[0])
        y_e = 4.0 * math.exp(-s / 25.0) * (1 if seg == 0 else -1)
        z_e = 0.3 * math.exp(-s / 20.0)
        normal = np.array([-math.sin(chi), math.cos(chi), 0.0])
        p = a + s * tang + y_e * normal + np.array([0, 0, z_e])
        psi = chi - 0.3 * math.exp(-s / 25.0)
        theta = -math.atan2(b[2] - a[2], legs[seg])
        v = {c: 0.0 for c in cols}
        v.update(t_s=t, x_m=p[0], y_m=p[1], z_m=p[2], psi_rad=(psi + math.pi) % (2 * math.pi) - math.pi,
                 theta_rad=theta + 0.01, u_mps=speed - 0.05 * math.exp(-t / 10), psi_d_rad=chi, theta_d_rad=theta,
                 u_d_mps=speed, segment=seg, x_e_m=-5.0, y_e_m=y_e, z_e_m=z_e, V_e_m2=0.5 * (y_e ** 2 + z_e ** 2),
                 delta_r_rad=math.radians(14) * math.exp(-s / 10), delta_s_rad=math.radians(3),
                 delta_r_cmd_rad=math.radians(15) * math.exp(-s / 10), delta_s_cmd_rad=math.radians(3),
                 n_rpm=900.0, n_cmd_rpm=900.0, phi_rad=0.0)
        rows.append(",".join("ok" if c == "status" else (str(int(v[c])) if c == "segment" else f"{v[c]:.9g}")
                             for c in cols))
        t += dt
        s_total += speed * dt
    with open(os.path.join(d, "log.csv"), "w", encoding="utf-8") as f:
        f.write(",".join(cols) + "\n" + "\n".join(rows) + "\n")
    with open(os.path.join(d, "summary.json"), "w", encoding="utf-8") as f:
        json.dump({"scenario": "synthetic", "status": "completed", "capture_time_s": 12.5,
                   "cross_track_rms_m": 1.2, "vertical_track_rms_m": None}, f)


RUN_PNGS = ("plan.png", "depth.png", "track_errors.png", "attitude.png", "actuators.png", "lyapunov.png",
            "overview.png")


def check_run(src):
    script = os.path.join(src, "apps", "auvsim", "plot_run.py")
    with tempfile.TemporaryDirectory(prefix="auvlos_run_") as d:
        write_synthetic_run(src, d)
        resolved = os.path.join(d, "resolved.json")
        with open(resolved, "w", encoding="utf-8") as f:
            json.dump({"auvlos_version": "test", "path_ned_m": WAYPOINTS,
                       "scenario": {"guidance": {"switching": "sphere", "acceptance_radius_m": 5}}}, f)
        # The explicit form.
        out = os.path.join(d, "explicit")
        r = run([sys.executable, script, "--csv", os.path.join(d, "log.csv"), "--summary",
                 os.path.join(d, "summary.json"), "--scenario", resolved, "--out", out])
        check(r.returncode == 0, f"plot_run.py (explicit) exit {r.returncode}: {r.stderr.strip()}")
        for name in RUN_PNGS:
            check_png(os.path.join(out, name))
        # The form auvsim uses: one folder, with the resolved scenario.json in it.
        with open(os.path.join(d, "scenario.json"), "w", encoding="utf-8") as f:
            json.dump({"auvlos_version": "test", "path_ned_m": WAYPOINTS,
                       "scenario": {"guidance": {"switching": "radius", "acceptance_radius_m": 4}}}, f)
        r = run([sys.executable, script, d])
        check(r.returncode == 0, f"plot_run.py OUT_DIR exit {r.returncode}: {r.stderr.strip()}")
        check("note" not in r.stderr, f"unexpected note with scenario.json present: {r.stderr.strip()}")
        for name in RUN_PNGS:
            check_png(os.path.join(d, name))
        check(not os.path.exists(os.path.join(d, "firmware.png")), "firmware.png drawn for a host run")
        # A firmware-in-the-loop log: its five columns after the host's, an event, a tick the
        # image did not run (empty cost), and the summary's firmware object.
        fw_dir = os.path.join(d, "firmware")
        os.makedirs(fw_dir)
        with open(os.path.join(d, "log.csv"), encoding="utf-8") as f:
            lines = f.read().splitlines()
        out_lines = [lines[0] + ",fw_instructions,fw_over_budget,fw_command_ulps,fw_nav_age_ticks,link_event"]
        for k, line in enumerate(lines[1:]):
            event, cost = ("dropped", "1480") if k == 10 else (("reset", "") if k == 20 else ("", "1440"))
            out_lines.append(line + f",{cost},{1 if k == 30 else 0},0,0,{event}")
        with open(os.path.join(fw_dir, "log.csv"), "w", encoding="utf-8") as f:
            f.write("\n".join(out_lines) + "\n")
        with open(os.path.join(fw_dir, "summary.json"), "w", encoding="utf-8") as f:
            json.dump({"scenario": "synthetic", "status": "completed",
                       "firmware": {"name": "fil M4F float", "machine": "mps2-an386", "budget_instructions": 1460}}, f)
        with open(os.path.join(fw_dir, "scenario.json"), "w", encoding="utf-8") as f:
            json.dump({"auvlos_version": "test", "path_ned_m": WAYPOINTS, "scenario": {}}, f)
        r = run([sys.executable, script, fw_dir])
        check(r.returncode == 0, f"plot_run.py on a firmware log exit {r.returncode}: {r.stderr.strip()}")
        for name in RUN_PNGS + ("firmware.png",):
            check_png(os.path.join(fw_dir, name))
        # --help names the interface.
        r = run([sys.executable, script, "--help"])
        check(r.returncode == 0 and "--scenario" in r.stdout and "scenario.json" in r.stdout, "--help is incomplete")


# ---------------------------------------------------------------------------------------------


def expect_clear_failure(cmd, what, must_name):
    r = run(cmd)
    check(r.returncode == 2, f"{what}: exit {r.returncode}, expected 2")
    check("Traceback" not in r.stderr, f"{what}: a traceback instead of a message:\n{r.stderr}")
    lines = [line for line in r.stderr.splitlines() if line.strip()]
    check(len(lines) == 1, f"{what}: expected one message line, got {len(lines)}: {r.stderr.strip()}")
    check(must_name in r.stderr, f"{what}: the message does not name {must_name}: {r.stderr.strip()}")


def check_bad(src, auvfields):
    script = os.path.join(src, "apps", "auvsim", "plot_run.py")
    with tempfile.TemporaryDirectory(prefix="auvlos_bad_") as d:
        write_synthetic_run(src, d)
        good = os.path.join(d, "log.csv")
        with open(good, encoding="utf-8") as f:
            lines = f.read().splitlines()
        out = os.path.join(d, "out")

        def variant(name, text):
            path = os.path.join(d, name)
            with open(path, "w", encoding="utf-8") as f:
                f.write(text)
            return path

        expect_clear_failure([sys.executable, script, os.path.join(d, "missing")], "missing log", "log.csv")
        p = variant("cols.csv", "t_s,x_m,y_m\n0,0,0\n1,1,1\n")
        expect_clear_failure([sys.executable, script, "--csv", p, "--out", out], "missing columns", "cols.csv")
        p = variant("nan.csv", "\n".join(lines[:5] + [lines[5].replace(lines[5].split(",")[1], "abc", 1)] + lines[6:]))
        expect_clear_failure([sys.executable, script, "--csv", p, "--out", out], "a word in a number column", "nan.csv:6")
        p = variant("short.csv", "\n".join(lines[:5] + [",".join(lines[5].split(",")[:10])]))
        expect_clear_failure([sys.executable, script, "--csv", p, "--out", out], "a short row", "short.csv:6")
        p = variant("binary.csv", "\x00\x01garbage")
        expect_clear_failure([sys.executable, script, "--csv", p, "--out", out], "garbage", "binary.csv")
        p = variant("summary.json", "{not json")
        expect_clear_failure([sys.executable, script, "--csv", good, "--summary", p, "--out", out], "bad summary",
                             "summary.json")
        p = variant("bad.json", '{"scenario": {"waypoints": [[0, 0, 5], [1, 2\n')
        expect_clear_failure([sys.executable, script, "--csv", good, "--scenario", p, "--out", out], "bad JSON",
                             "bad.json")
        p = variant("scenario.yaml", "waypoints: [[0, 0, 5], [1, 2, 3]]\n")
        expect_clear_failure([sys.executable, script, "--csv", good, "--scenario", p, "--out", out],
                             "a scenario YAML instead of the resolved scenario", "scenario.yaml")
        p = variant("shape.json", json.dumps({"scenario": {}, "path_ned_m": [[0, 0, 5], "north"]}))
        expect_clear_failure([sys.executable, script, "--csv", good, "--scenario", p, "--out", out],
                             "a waypoint that is not [x, y, z]", "path_ned_m[1]")

        fields = os.path.join(d, "fields")
        r = run([auvfields, fields])
        check(r.returncode == 0, f"auvfields exit {r.returncode}")
        fscript = os.path.join(src, "apps", "fields", "plot_fields.py")
        variant(os.path.join("fields", "fields.json"), "{\"attractive\": ")
        expect_clear_failure([sys.executable, fscript, fields], "garbled fields.json", "fields.json")
        expect_clear_failure([sys.executable, fscript, os.path.join(d, "nowhere")], "missing field folder", "nowhere")
        r = run([auvfields])
        check(r.returncode == 2 and "OUT_DIR" in r.stderr, "auvfields without OUT_DIR is not a clear usage error")


def plot_module(script):
    """plot_run.py imported, to read a run's inputs as its figures do."""
    import importlib.util
    spec = importlib.util.spec_from_file_location("plot_run", script)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def fly(auvsim, scenario, out, *sets, cwd):
    r = run([auvsim, scenario, "--out", out, "--quiet", *[a for s in sets for a in ("--set", s)]], cwd=cwd)
    check(r.returncode in (0, 1), f"auvsim {scenario} {sets}: exit {r.returncode}: {r.stderr.strip()}")
    check("plot" not in r.stderr, f"auvsim {scenario}: plot script complaint: {r.stderr.strip()}")
    with open(os.path.join(out, "scenario.json"), encoding="utf-8") as f:
        doc = json.load(f)
    for name in RUN_PNGS:
        check_png(os.path.join(out, name))
    return doc


def close(a, b, tol=1e-9):
    return len(a) == len(b) and all(abs(float(x) - float(y)) <= tol for p, q in zip(a, b) for x, y in zip(p, q))


def check_flown(src, auvsim):
    """What the figures of real runs draw is the path of that run, read from the run folder."""
    plot_run = plot_module(os.path.join(src, "apps", "auvsim", "plot_run.py"))
    with tempfile.TemporaryDirectory(prefix="auvlos_flown_") as d:
        elsewhere = os.path.join(d, "cwd")  # not the source tree, no scenarios/ folder
        os.makedirs(elsewhere)
        # 1. A user's own scenario, outside the repository.
        user = os.path.join(d, "my_survey.yaml")
        user_wps = [[0, 0, 4], [80, 30, 4], [140, -20, 6]]
        with open(user, "w", encoding="utf-8") as f:
            f.write("initial: {position_ned_m: [0, 0, 4], speed_mps: 1.3}\nwaypoints:\n" +
                    "".join(f"  - {w}\n" for w in user_wps) + "sim: {t_max_s: 300}\n")
        out = os.path.join(d, "user")
        doc = fly(auvsim, user, out, cwd=elsewhere)
        check(doc["scenario"]["name"] == "my_survey", f"resolved name {doc['scenario'].get('name')!r}")
        check(doc["scenario"]["guidance"]["lookahead_m"] > 0, "defaults not filled in scenario.json")
        check(isinstance(doc.get("auvlos_version"), str) and doc["auvlos_version"], "no tool version")
        check(close(doc["path_ned_m"], user_wps), f"user scenario: path_ned_m {doc['path_ned_m']}")
        check(close(plot_run.read_scenario(os.path.join(out, "scenario.json"))["waypoints"], user_wps),
              "user scenario: the figures do not read its waypoints")
        # 2. A --set override of the waypoints and a key.
        moved = [[0, 0, 5], [60, 40, 5], [120, 0, 5]]
        out = os.path.join(d, "override")
        doc = fly(auvsim, os.path.join(src, "scenarios", "three_wp.yaml"), out,
                  "waypoints=" + json.dumps(moved), "guidance.lookahead_m=21", "sim.t_max_s=300", cwd=elsewhere)
        check(close(doc["path_ned_m"], moved), f"--set waypoints: path_ned_m {doc['path_ned_m']}")
        check(doc["scenario"]["guidance"]["lookahead_m"] == 21, "--set guidance.lookahead_m not in scenario.json")
        check(close(plot_run.read_scenario(os.path.join(out, "scenario.json"))["waypoints"], moved),
              "--set waypoints: the figures draw another path")
        # The resolved scenario loads back and flies the same run.
        again = os.path.join(d, "again.json")
        with open(again, "w", encoding="utf-8") as f:
            json.dump(doc["scenario"], f)
        out2 = os.path.join(d, "again")
        doc2 = fly(auvsim, again, out2, cwd=elsewhere)
        check(doc2["scenario_hash"] == doc["scenario_hash"], "the resolved scenario does not load back alike")
        with open(os.path.join(out, "log.csv"), encoding="utf-8") as f1, \
                open(os.path.join(out2, "log.csv"), encoding="utf-8") as f2:
            check(f1.read() == f2.read(), "the resolved scenario flies another run")
        # 3. A planner run: its planned waypoints are drawn.
        out = os.path.join(d, "planner")
        doc = fly(auvsim, os.path.join(src, "scenarios", "obstacles_planner.yaml"), out, "sim.t_max_s=120",
                  cwd=elsewhere)
        goal = doc["scenario"]["planner"]["goal_ned_m"]
        path = doc["path_ned_m"]
        check("waypoints" not in doc["scenario"], "a planner scenario.json also holds waypoints")
        check(len(path) >= 2 and math.dist(path[-1], goal) <= doc["scenario"]["planner"]["goal_tolerance_m"] + 1e-6,
              f"planner: path_ned_m {path} does not end at the goal {goal}")
        check(close(plot_run.read_scenario(os.path.join(out, "scenario.json"))["waypoints"], path),
              "planner: the figures do not read the planned waypoints")


def main(argv):
    if len(argv) < 2 or argv[0] not in ("fields", "run", "bad", "flown"):
        print(__doc__, file=sys.stderr)
        return 2
    mode, src = argv[0], argv[1]
    if mode == "fields":
        check_fields(src, argv[2])
    elif mode == "run":
        check_run(src)
    elif mode == "flown":
        check_flown(src, argv[2])
    else:
        check_bad(src, argv[2])
    print(f"{mode}: {'FAILED ' + str(len(failures)) if failures else 'all passed'}")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
