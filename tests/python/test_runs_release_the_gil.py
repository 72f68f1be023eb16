"""run() releases the GIL while it flies, and fills its log without a Python object per row."""
import sys
import threading
import time

import auvlos


def test_another_thread_runs_python_while_run_flies(three_wp_path):
    """With a switch interval far longer than the test, the thread calling run() gives the GIL
    up only by releasing it. The main thread, waiting to run from the moment run() is called,
    must then run while the simulation loop flies (within the first half of the loop's
    duration, summary wall_time_s; it runs within microseconds), not once the loop is over,
    which is when it would run if run() held the GIL."""
    scenario = auvlos.load_scenario(three_wp_path, overrides=["sim.dt_s=0.005", "sim.log_rate_hz=1"])
    entered, result, t_called = threading.Event(), [], []

    def fly():
        entered.set()
        t_called.append(time.perf_counter())
        result.append(auvlos.run(scenario))

    old = sys.getswitchinterval()
    sys.setswitchinterval(1000.0)
    try:
        t = threading.Thread(target=fly)
        t.start()
        entered.wait()
        t_main = time.perf_counter()
        t.join()
    finally:
        sys.setswitchinterval(old)
    loop_s = result[0].summary["wall_time_s"]
    assert result[0].status == "completed" and loop_s > 0.02
    assert t_main - t_called[0] < 0.5 * loop_s, (t_main - t_called[0], loop_s)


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
