"""run() releases the GIL while it flies, and fills its log without a Python object per row."""
import os
import signal
import sys
import threading

import pytest

import auvlos


# One 1000 km leg at 1.3 m/s: 770,000 s to fly, 3.9e7 ticks of 0.02 s (tens of seconds of CPU at
# about 1 us a tick): far longer than the test takes when run() releases the GIL.
LONG_LEG = """
name: long_leg
waypoints: [[0, 0, 5], [1000000, 0, 5]]
sim: {t_max_s: 800000, log_rate_hz: 1}
"""


def test_another_thread_runs_python_while_run_flies():
    """With a switch interval far longer than the test, the interpreter hands the GIL from the
    thread that calls run() to another only if run() releases it. The other thread, waiting
    for run() to be entered, needs the GIL to note whether run() is still flying and then to
    send the SIGINT that stops it (run() sees the signal within about 50 ms and raises
    KeyboardInterrupt). Released: it runs during the flight, sees it flying and stops it. Held:
    it could run only once run() had flown its whole leg, and would see it over. No wall-clock
    time is compared: the flight only has to outlast the other thread's wait to be scheduled,
    by tens of seconds."""
    scenario = auvlos.scenario_from_yaml(LONG_LEG, "long_leg.yaml")
    entered = threading.Event()
    state = {"returned": False}
    seen_flying = []

    def watch():
        entered.wait()
        flying = not state["returned"]
        seen_flying.append(flying)
        if flying:
            os.kill(os.getpid(), signal.SIGINT)

    old = sys.getswitchinterval()
    sys.setswitchinterval(1000.0)
    watcher = threading.Thread(target=watch)
    interrupted = False
    try:
        watcher.start()
        entered.set()
        try:
            auvlos.run(scenario, log=False)
        except KeyboardInterrupt:
            interrupted = True
        state["returned"] = True
    finally:
        sys.setswitchinterval(old)
        watcher.join()
    assert seen_flying == [True], "the other thread ran only after run() had returned: run() held the GIL"
    assert interrupted


def test_log_rows_are_not_python_objects(source_dir):
    """Python's allocated blocks grow with the number of columns, not with the number of rows."""
    path = source_dir / "scenarios" / "cross_current_los.yaml"
    short = auvlos.load_scenario(path, overrides=["sim.t_max_s=50"])
    long = auvlos.load_scenario(path, overrides=["sim.t_max_s=400"])
    auvlos.run(short)  # warm up caches of the interpreter
    kept = []

    def blocks_for(s):
        before = sys.getallocatedblocks()
        kept.append(auvlos.run(s))
        return sys.getallocatedblocks() - before

    small, large = blocks_for(short), blocks_for(long)
    rows_small, rows_large = (len(r.log["t_s"]) for r in kept)
    assert rows_large - rows_small > 3000
    assert abs(large - small) < 100, (small, large)
