#!/usr/bin/python3
"""Draw the seed's field figures (Fig. 1-4) from the CSV grids written by auvfields.

Usage: /usr/bin/python3 apps/fields/plot_fields.py DIR [--out OUT_DIR]

DIR holds what `auvfields DIR` writes (grid_*.csv, streamline*.csv, fields.json). Writes
fig1_attractive.png, fig2_repulsive.png, fig3_local_minimum.png and fig4_line_field.png into
OUT_DIR (default DIR). Plane NED: x north (drawn upwards), y east (drawn to the right) [m].
Exit codes: 0 written; 2 missing or garbled input (one message, no traceback); 3 matplotlib
or numpy missing (use Debian's /usr/bin/python3 with python3-matplotlib).
Shares its input error and matplotlib loading with apps/auvsim/plot_run.py.
"""

import argparse
import json
import math
import os
import sys

# The input error, the exit codes, numpy and the lazy matplotlib import are plot_run.py's.
sys.dont_write_bytecode = True  # no __pycache__ in the source tree
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), os.pardir, "auvsim"))
from plot_run import EXIT_BAD_INPUT, InputError, load_matplotlib, np  # noqa: E402

plt = None     # matplotlib.pyplot, set in main() once the inputs are read
Circle = None  # matplotlib.patches.Circle


def read_csv(path, columns):
    """The named columns of a numeric CSV file as a dict of 1-D arrays."""
    try:
        with open(path, encoding="utf-8") as f:
            header = f.readline().strip().split(",")
            missing = [c for c in columns if c not in header]
            if missing:
                raise InputError(f"{path}: missing column(s) {', '.join(missing)}")
            rows = []
            for lineno, line in enumerate(f, start=2):
                if not line.strip():
                    continue
                cells = line.strip().split(",")
                if len(cells) != len(header):
                    raise InputError(f"{path}:{lineno}: {len(cells)} fields, the header has {len(header)}")
                try:
                    rows.append([float(cells[header.index(c)]) for c in columns])
                except ValueError:
                    raise InputError(f"{path}:{lineno}: not a number") from None
    except OSError as exc:
        raise InputError(f"cannot read {path}: {exc.strerror}") from None
    if not rows:
        raise InputError(f"{path}: no data rows")
    data = np.array(rows)
    return {c: data[:, k] for k, c in enumerate(columns)}


def read_grid(path, values):
    """A grid CSV (x outer, y inner) as 2-D arrays indexed [i_x, j_y], plus x and y."""
    cols = read_csv(path, ["x_m", "y_m"] + values)
    xs = np.unique(cols["x_m"])
    ys = np.unique(cols["y_m"])
    if xs.size * ys.size != cols["x_m"].size or xs.size < 2 or ys.size < 2:
        raise InputError(f"{path}: not a full rectangular grid ({xs.size} x {ys.size} nodes, "
                         f"{cols['x_m'].size} rows)")
    shape = (xs.size, ys.size)
    order = np.lexsort((cols["y_m"], cols["x_m"]))
    grid = {k: v[order].reshape(shape) for k, v in cols.items()}
    return grid


def read_meta(path):
    try:
        with open(path, encoding="utf-8") as f:
            meta = json.load(f)
    except OSError as exc:
        raise InputError(f"cannot read {path}: {exc.strerror}") from None
    except json.JSONDecodeError as exc:
        raise InputError(f"{path}:{exc.lineno}: not JSON ({exc.msg})") from None
    for key in ("attractive", "repulsive", "local_minimum", "line"):
        if key not in meta:
            raise InputError(f"{path}: missing key '{key}'")
    return meta


def save(fig, out_dir, name):
    path = os.path.join(out_dir, name)
    fig.savefig(path, dpi=120)
    plt.close(fig)
    return path


def base_circle(ax, centre_ne, radius, z, **style):
    """A circle in the plane z = const of a 3-D axis (x east, y north)."""
    a = np.linspace(0, 2 * math.pi, 120)
    ax.plot(centre_ne[1] + radius * np.sin(a), centre_ne[0] + radius * np.cos(a), z, zorder=5, **style)


def finish_surface(fig, ax, zlabel, title, elevation_deg, out_dir, name):
    """Axis labels, title, legend and view of a 3-D surface figure, then save it."""
    ax.set_xlabel("y east [m]")
    ax.set_ylabel("x north [m]")
    ax.set_zlabel(zlabel)
    ax.set_title(title)
    ax.legend(loc="upper left", fontsize=8)
    ax.view_init(elev=elevation_deg, azim=-60)
    fig.tight_layout()
    return save(fig, out_dir, name)


def fig_attractive(d, meta, out_dir):
    g = read_grid(os.path.join(d, "grid_attractive.csv"), ["U_att"])
    p = meta["attractive"]
    fig = plt.figure(figsize=(8, 6.5))
    ax = fig.add_subplot(projection="3d", computed_zorder=False)
    ax.plot_surface(g["y_m"], g["x_m"], g["U_att"], cmap="viridis", linewidth=0, antialiased=True, alpha=0.95, zorder=1)
    d_star = p["switch_distance_m"]
    base_circle(ax, p["goal_ned_m"], d_star, 0.5 * p["attractive_gain"] * d_star ** 2 * 1.02, color="red", lw=2,
                label=f"|q - goal| = d* = {d_star:g} m: quadratic inside, conic outside")
    ax.scatter([p["goal_ned_m"][1]], [p["goal_ned_m"][0]], [0], color="red", marker="*", s=120,
               depthshade=False, label="goal: minimum, U = 0", zorder=10)
    title = (f"Attractive potential U_att (seed Fig. 1)\nzeta = {p['attractive_gain']:g} 1/m², "
             f"d* = {p['switch_distance_m']:g} m")
    return finish_surface(fig, ax, "U_att [-]", title, 28, out_dir, "fig1_attractive.png")


def fig_repulsive(d, meta, out_dir):
    g = read_grid(os.path.join(d, "grid_repulsive.csv"), ["U_rep", "clearance_m"])
    p = meta["repulsive"]
    eta, rho0 = p["repulsive_gain"], p["influence_distance_m"]
    cap_rho = 2.0  # cap the display at the value 2 m from the surface (U is infinite on it)
    cap = 0.5 * eta * (1.0 / cap_rho - 1.0 / rho0) ** 2
    u = np.minimum(g["U_rep"], cap)
    fig = plt.figure(figsize=(8, 6.5))
    ax = fig.add_subplot(projection="3d", computed_zorder=False)
    ax.plot_surface(g["y_m"], g["x_m"], u, cmap="plasma", linewidth=0, antialiased=True, rcount=120, ccount=120, zorder=1)
    c = p["center_ned_m"]
    base_circle(ax, c, p["radius_m"], cap * 1.01, color="black", lw=1.5,
                label=f"obstacle surface, r = {p['radius_m']:g} m (U infinite)")
    base_circle(ax, c, p["radius_m"] + rho0, cap * 0.01, color="cyan", lw=2,
                label=f"influence limit rho0 = {rho0:g} m from the surface (U = 0 beyond)")
    title = (f"Repulsive potential U_rep of one obstacle (seed Fig. 2)\neta = {eta:g} m², "
             f"display capped at U_rep({cap_rho:g} m from the surface) = {cap:.1f}")
    return finish_surface(fig, ax, "U_rep [-]", title, 35, out_dir, "fig2_repulsive.png")


def draw_obstacles(ax, obstacles, label="obstacle"):
    for k, o in enumerate(obstacles):
        c = o["center_ned_m"]
        ax.add_patch(Circle((c[1], c[0]), o["radius_m"], facecolor="0.55", edgecolor="black", zorder=3,
                            label=label if k == 0 else None))


def fig_local_minimum(d, meta, out_dir):
    g = read_grid(os.path.join(d, "grid_local_minimum.csv"), ["U"])
    s = read_csv(os.path.join(d, "streamline_local_minimum.csv"), ["x_m", "y_m"])
    p = meta["local_minimum"]
    start, goal, mini = p["start_ned_m"], p["goal_ned_m"], p["minimum_ned_m"]
    u_min = p["minimum_potential"]
    u = g["U"]
    fig, (ax, zoom) = plt.subplots(1, 2, figsize=(13, 6.2), gridspec_kw={"width_ratios": [1.25, 1]})

    cap = float(np.percentile(u, 95))
    levels = np.linspace(0, cap, 31)
    cf = ax.contourf(g["y_m"], g["x_m"], np.minimum(u, cap), levels=levels, cmap="viridis")
    ax.contour(g["y_m"], g["x_m"], u, levels=levels[::2], colors="k", linewidths=0.4, alpha=0.6)
    fig.colorbar(cf, ax=ax, label=f"U = U_att + U_rep [-] (capped at {cap:.0f})", shrink=0.9)

    # Zoom on the well: contour lines spaced finely around the minimum's value.
    half = 45.0
    box = ((g["x_m"] > mini[0] - half) & (g["x_m"] < mini[0] + half) &
           (g["y_m"] > mini[1] - half) & (g["y_m"] < mini[1] + half))
    span = max(float(np.percentile(u[box], 60)) - u_min, 1.0)
    zl = u_min + span * np.linspace(0, 1, 25) ** 2
    cz = zoom.contour(g["y_m"], g["x_m"], u, levels=zl, cmap="viridis", linewidths=1.0)
    zoom.clabel(cz, cz.levels[1::4], fmt="%.0f", fontsize=7)
    zoom.set_xlim(mini[1] - half, mini[1] + half)
    zoom.set_ylim(mini[0] - half, mini[0] + half)

    for a in (ax, zoom):
        draw_obstacles(a, p["obstacles"])
        a.plot(s["y_m"], s["x_m"], color="red", lw=2, label="streamline of F/|F| (trapped)", zorder=4)
        a.plot(start[1], start[0], "o", color="white", mec="black", ms=8, label="start", zorder=5)
        a.plot(goal[1], goal[0], "*", color="gold", mec="black", ms=16, label="goal", zorder=5)
        a.plot(mini[1], mini[0], "X", color="red", mec="white", ms=12, zorder=6,
               label=f"local minimum ({mini[0]:.1f}, {mini[1]:.1f}) m, |F| = {p['minimum_force']:.2g}")
        a.set_aspect("equal")
        a.set_xlabel("y east [m]")
        a.set_ylabel("x north [m]")
        a.grid(True, alpha=0.3)
    ax.set_xlim(g["y_m"].min(), g["y_m"].max())
    ax.set_ylim(g["x_m"].min(), g["x_m"].max())
    ax.set_title("Total potential with two close obstacles (seed Fig. 3)")
    zoom.set_title(f"Zoom: the well {p['minimum_distance_to_goal_m']:.0f} m short of the goal\n"
                   "(contours finer near the minimum)")
    zoom.legend(loc="lower left", fontsize=8, framealpha=0.9)
    fig.suptitle(f"Local minimum: attraction and the two repulsions cancel; the planner stops with "
                 f"status {p['streamline_status']} (zeta = {p['attractive_gain']:g}, d* = "
                 f"{p['switch_distance_m']:g} m, eta = {p['repulsive_gain']:g} m², rho0 = "
                 f"{p['influence_distance_m']:g} m)", fontsize=10)
    fig.tight_layout(rect=(0, 0, 1, 0.95))
    return save(fig, out_dir, "fig3_local_minimum.png")


def fig_line_field(d, meta, out_dir):
    lm = read_grid(os.path.join(d, "grid_landmark_field.csv"), ["dir_x", "dir_y"])
    nf = read_grid(os.path.join(d, "grid_line_field.csv"), ["chi_d_rad", "e_y_m"])
    st = read_csv(os.path.join(d, "streamlines_line_field.csv"), ["id", "x_m", "y_m"])
    p = meta["line"]
    chi_q, half = p["course_rad"], p["half_length_m"]
    s = np.array([-1.6 * half, 1.6 * half])
    line_x, line_y = s * math.cos(chi_q), s * math.sin(chi_q)
    marks = np.arange(-half, half + 1e-9, p["landmark_spacing_m"])

    fig, (a, b) = plt.subplots(1, 2, figsize=(13, 6.4))
    a.quiver(lm["y_m"], lm["x_m"], lm["dir_y"], lm["dir_x"], color="tab:blue", angles="xy", pivot="mid",
             scale=28, width=0.004)
    a.plot(marks * math.sin(chi_q), marks * math.cos(chi_q), "o", color="black", ms=4,
           label=f"landmarks q_i every {p['landmark_spacing_m']:g} m on the line")
    a.set_title("Landmark field -Q/|Q|, Q = -sum (q_i - q)/|q_i - q| (seed eq. 5, Fig. 4)")

    b.quiver(nf["y_m"], nf["x_m"], np.sin(nf["chi_d_rad"]), np.cos(nf["chi_d_rad"]), color="tab:blue",
             angles="xy", pivot="mid", scale=28, width=0.004)
    for k, sid in enumerate(np.unique(st["id"])):
        m = st["id"] == sid
        b.plot(st["y_m"][m], st["x_m"][m], color="tab:orange", lw=2,
               label="flown at the commanded course" if k == 0 else None)
        b.plot(st["y_m"][m][0], st["x_m"][m][0], "o", color="tab:orange", mec="black", ms=6)
    b.set_title(f"Straight-line field (Nelson et al. 2007): chi_d = chi_q - chi_inf (2/pi) atan(k e_y)\n"
                f"chi_q = {math.degrees(chi_q):.0f}°, chi_inf = {math.degrees(p['approach_angle_rad']):.0f}°, "
                f"k = {p['gain_per_m']:g} 1/m", fontsize=10)

    for ax in (a, b):
        ax.plot(line_y, line_x, color="black", lw=1.2, ls="--", label=f"path: straight line, course {math.degrees(chi_q):.0f}°")
        ax.set_aspect("equal")
        ax.set_xlim(-108, 108)
        ax.set_ylim(-108, 108)
        ax.set_xlabel("y east [m]")
        ax.set_ylabel("x north [m]")
        ax.grid(True, alpha=0.3)
    a.legend(loc="lower right", fontsize=8, framealpha=0.9)
    b.legend(loc="upper left", fontsize=8, framealpha=0.9)
    a.title.set_fontsize(10)
    fig.suptitle("Vector fields around a straight line (arrows: unit flow direction)", fontsize=11)
    fig.tight_layout(rect=(0, 0, 1, 0.96))
    return save(fig, out_dir, "fig4_line_field.png")


def main(argv):
    parser = argparse.ArgumentParser(
        prog="plot_fields.py",
        description="Draw fig1_attractive.png, fig2_repulsive.png, fig3_local_minimum.png and "
                    "fig4_line_field.png from the grids that `auvfields DIR` writes.",
        epilog="exit codes: 0 written; 2 missing or garbled input; 3 matplotlib/numpy missing")
    parser.add_argument("dir", metavar="DIR", help="folder written by auvfields")
    parser.add_argument("--out", metavar="OUT_DIR", help="where to write the PNGs (default DIR)")
    args = parser.parse_args(argv)
    out_dir = args.out or args.dir
    try:
        meta = read_meta(os.path.join(args.dir, "fields.json"))
        os.makedirs(out_dir, exist_ok=True)
        global plt, Circle
        plt, Circle = load_matplotlib()
        written = [f(args.dir, meta, out_dir) for f in (fig_attractive, fig_repulsive, fig_local_minimum, fig_line_field)]
    except InputError as exc:
        print(f"plot_fields.py: {exc}", file=sys.stderr)
        return EXIT_BAD_INPUT
    except (KeyError, TypeError, IndexError, ValueError) as exc:
        print(f"plot_fields.py: {os.path.join(args.dir, 'fields.json')}: unexpected content ({exc!r})", file=sys.stderr)
        return EXIT_BAD_INPUT
    except OSError as exc:
        print(f"plot_fields.py: cannot write into {out_dir}: {exc.strerror}", file=sys.stderr)
        return EXIT_BAD_INPUT
    print("plot_fields.py: wrote " + ", ".join(os.path.basename(w) for w in written) + f" into {out_dir}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
