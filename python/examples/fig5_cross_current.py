#!/usr/bin/env python3
"""auvlos from Python: the seed's Fig. 5 and a LOS / ILOS / ALOS cross-current comparison.

1. fig5_three_wp.png: the seed's mission (scenarios/three_wp.yaml): a REMUS 100 follows three
   waypoints at 1.3 m/s with LOS guidance and sliding-mode control. Plan view with the
   waypoints, depth, and the cross-track error y_e.
2. cross_current_laws.png: one northbound 600 m leg in a 0.4 m/s current flowing east, flown
   with plain LOS, integral LOS and adaptive LOS (the scenario is a Python dict here). Plain
   LOS settles with a steady offset; ILOS and ALOS remove it.

Usage: python3 fig5_cross_current.py [--out DIR] [--scenarios DIR]
(needs the auvlos module on PYTHONPATH, NumPy and matplotlib; writes only the two PNGs).
"""
import argparse
import pathlib

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402  (after the backend choice)
import numpy as np  # noqa: E402

import auvlos  # noqa: E402

HERE = pathlib.Path(__file__).resolve().parent

# The cross-current leg of scenarios/cross_current_*.yaml, as a dict; the law varies.
CROSS_CURRENT = {
    "initial": {"position_ned_m": [0, 0, 5], "speed_mps": 1.3},
    "waypoints": [[0, 0, 5], [600, 0, 5]],
    "current": {"speed_mps": 0.4, "direction_deg": 90},
    "guidance": {"law": "los", "lookahead_m": 15},
    "sim": {"t_max_s": 800},
}
LAWS = {
    "LOS": {"law": "los"},
    "ILOS": {"law": "ilos", "integral_gain_mps": 0.1},
    "ALOS": {"law": "alos", "adaptive_gain_h": 0.002, "adaptive_gain_v": 0.002},
}


def fig5(scenarios, out):
    scenario = auvlos.load_scenario(scenarios / "three_wp.yaml")
    result = auvlos.run(scenario)
    log, s = result.log, result.summary
    wp = scenario.waypoints_ned_m
    fig, (plan, depth, track) = plt.subplots(1, 3, figsize=(15, 4.5))
    plan.plot(wp[:, 1], wp[:, 0], "k--o", label="waypoints")
    plan.plot(log["y_m"], log["x_m"], "C0", label="REMUS 100")
    plan.set(xlabel="east y [m]", ylabel="north x [m]", title="three waypoints at 1.3 m/s (seed Fig. 5)")
    plan.axis("equal")
    plan.legend()
    depth.plot(log["t_s"], log["z_m"], "C0")
    depth.invert_yaxis()
    depth.set(xlabel="t [s]", ylabel="depth z [m]", title="depth and pitch command")
    pitch = depth.twinx()
    pitch.plot(log["t_s"], np.degrees(log["theta_d_rad"]), "C1", lw=0.8)
    pitch.set_ylabel("theta_d [deg] (> 0 nose up)", color="C1")
    track.plot(log["t_s"], log["y_e_m"], "C0", label="cross-track y_e")
    track.plot(log["t_s"], log["z_e_m"], "C2", label="vertical-track z_e")
    for t_switch in log["t_s"][1:][np.diff(log["segment"]) != 0]:
        track.axvline(t_switch, color="0.6", lw=0.8)
    track.set(xlabel="t [s]", ylabel="[m]",
              title=f"{s['status']} in {s['sim_time_s']:.1f} s, y_e RMS {s['cross_track_rms_m']:.2f} m")
    track.legend()
    fig.tight_layout()
    fig.savefig(out / "fig5_three_wp.png", dpi=120)
    plt.close(fig)
    return s


def cross_current(out):
    fig, (plan, track) = plt.subplots(1, 2, figsize=(12, 4.5))
    rows = []
    for i, (label, keys) in enumerate(LAWS.items()):
        data = {**CROSS_CURRENT, "guidance": {**CROSS_CURRENT["guidance"], **keys}}
        result = auvlos.run(auvlos.scenario_from_dict(data, origin=f"cross_current_{label.lower()}"))
        log = result.log
        plan.plot(log["y_m"], log["x_m"], f"C{i}", label=label)
        track.plot(log["t_s"], log["y_e_m"], f"C{i}", label=label)
        steady = log["y_e_m"][log["t_s"] > 0.75 * log["t_s"][-1]]
        rows.append((label, result.status, float(np.mean(steady)), result.summary["cross_track_rms_m"]))
    plan.plot([0, 0], [0, 600], "k--", lw=0.8, label="path")
    plan.set(xlabel="east y [m]", ylabel="north x [m]", title="0.4 m/s current flowing east")
    plan.legend()
    track.axhline(0.0, color="k", lw=0.8)
    track.set(xlabel="t [s]", ylabel="y_e [m] (> 0 starboard)", title="cross-track error")
    track.legend()
    fig.tight_layout()
    fig.savefig(out / "cross_current_laws.png", dpi=120)
    plt.close(fig)
    return rows


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", type=pathlib.Path, default=pathlib.Path("."), help="folder for the PNGs")
    parser.add_argument("--scenarios", type=pathlib.Path, default=HERE.parents[1] / "scenarios",
                        help="the scenarios folder of auvlos")
    args = parser.parse_args()
    args.out.mkdir(parents=True, exist_ok=True)
    s = fig5(args.scenarios, args.out)
    print(f"three_wp: {s['status']}, {s['waypoints_reached']}/{s['waypoints_total']} waypoints, "
          f"{s['sim_time_s']:.1f} s, cross-track RMS {s['cross_track_rms_m']:.2f} m")
    print("law   status     mean y_e, last quarter [m]   y_e RMS after capture [m]")
    for label, status, mean_ye, rms in cross_current(args.out):
        print(f"{label:5} {status:10} {mean_ye:28.3f} {rms:27.3f}")
    print(f"wrote {args.out / 'fig5_three_wp.png'} and {args.out / 'cross_current_laws.png'}")


if __name__ == "__main__":
    main()
