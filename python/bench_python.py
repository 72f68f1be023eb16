#!/usr/bin/env python3
"""What one Python call costs: the three_wp mission (477 s simulated) through auvlos.run() vs
through the auvsim executable, and the per-call cost of the step-by-step core objects.
CPU times (process_time / getrusage), best of N, so that other load on the machine counts
less. Usage (from the source tree, after building auvlos_python and auvsim):

  PYTHONPATH=build/release/python/site /usr/bin/python3 python/bench_python.py build/release/apps/auvsim/auvsim
"""
import resource
import subprocess
import sys
import time

import auvlos

SCENARIO = "scenarios/three_wp.yaml"


def best_cpu(fn, repeats):
    best = float("inf")
    for _ in range(repeats):
        t = time.process_time()
        fn()
        best = min(best, time.process_time() - t)
    return best


def child_cpu(args, repeats):
    best = float("inf")
    for _ in range(repeats):
        before = resource.getrusage(resource.RUSAGE_CHILDREN)
        subprocess.run(args, check=True)
        after = resource.getrusage(resource.RUSAGE_CHILDREN)
        best = min(best, after.ru_utime - before.ru_utime + after.ru_stime - before.ru_stime)
    return best


def per_call(fn, n=200_000):
    t = time.process_time()
    for _ in range(n):
        fn()
    return (time.process_time() - t) / n


def fly_in_python(s):
    plant, follower, dt = auvlos.Plant(s), auvlos.Mission(s), s.dt_s
    ticks = 0
    while True:
        out = follower.update(auvlos.NavState.from_plant(plant.eta, plant.nu), dt)
        ticks += 1
        if out.guidance.finished:
            return ticks
        c = out.command
        plant.step(c.rudder_rad, c.stern_plane_rad, c.rpm, dt)


def main():
    s = auvlos.load_scenario(SCENARIO)
    rows = []
    if len(sys.argv) > 1:
        auvsim = [sys.argv[1], SCENARIO, "--no-csv", "--no-summary", "--no-plots", "--quiet"]
        rows.append(("auvsim process (load, run, exit; no files)", child_cpu(auvsim, 20)))
    rows.append(("auvlos.load_scenario", best_cpu(lambda: auvlos.load_scenario(SCENARIO), 20)))
    rows.append(("auvlos.run(s), log as NumPy columns", best_cpu(lambda: auvlos.run(s), 20)))
    rows.append(("auvlos.run(s, log=False)", best_cpu(lambda: auvlos.run(s, log=False), 20)))
    inner = min(auvlos.run(s, log=False).summary["wall_time_s"] for _ in range(20))
    rows.append(("  of which the C++ loop (summary wall_time_s, best)", inner))
    ticks = fly_in_python(s)
    rows.append((f"Python loop: Mission + Plant, {ticks} ticks", best_cpu(lambda: fly_in_python(s), 5)))
    for label, seconds in rows:
        print(f"{label:58} {seconds * 1e3:8.1f} ms")
    f = auvlos.Mission(s)
    nav = auvlos.NavState(pos_ned=[0, 0, 5], surge_mps=1.3)
    p = auvlos.Plant(s)
    for label, fn in (("Mission.update(nav, dt)", lambda: f.update(nav, 0.02)),
                      ("Plant.step(rudder, stern, rpm, dt)", lambda: p.step(0.0, 0.0, 800.0, 0.02)),
                      ("NavState.from_plant(plant.eta, plant.nu)", lambda: auvlos.NavState.from_plant(p.eta, p.nu))):
        print(f"{label:58} {per_call(fn) * 1e9:8.0f} ns/call")


if __name__ == "__main__":
    main()
