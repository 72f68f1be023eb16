"""Ctrl-C stops a single run() while it flies, as it stops auvsim: the run is abandoned, the
KeyboardInterrupt is raised from run(), and nothing is written into out_dir."""
import os
import signal
import threading

import pytest

import auvlos

# One 200 km leg at 1.3 m/s: about 154,000 s to fly, 7.7e6 steps of 0.02 s (several seconds of
# CPU at about 1 us a step). The signal comes 0.2 s after run() is called, far from the end.
LONG_LEG = """
name: long_leg
waypoints: [[0, 0, 5], [200000, 0, 5]]
sim: {t_max_s: 160000, log_rate_hz: 1}
"""


def test_ctrl_c_stops_run_and_writes_nothing(tmp_path):
    scenario = auvlos.scenario_from_yaml(LONG_LEG, "long_leg.yaml")
    out = tmp_path / "out"
    timer = threading.Timer(0.2, lambda: os.kill(os.getpid(), signal.SIGINT))
    timer.start()
    try:
        with pytest.raises(KeyboardInterrupt):
            auvlos.run(scenario, log=False, out_dir=out)
    finally:
        timer.cancel()
    # Had run() ignored the signal until it returned, it would have written the finished
    # run's files (and taken tens of seconds).
    written = sorted(p.name for p in out.iterdir()) if out.exists() else []
    assert written == [], written
