"""Campaigns from Python: the rows and files of auvcampaign, threads and shards that do not
change them, the GIL released while the runs fly."""
import csv
import subprocess
import threading

import numpy as np
import pytest

import auvlos

SETS = ["sim.t_max_s=120"]
RUNS, SEED = 6, 7


@pytest.fixture(scope="module")
def scenario(three_wp_path):
    return auvlos.load_scenario(three_wp_path, overrides=SETS)


def test_files_are_auvcampaigns_byte_for_byte(tmp_path, auvcampaign, three_wp_path, scenario):
    args = [str(auvcampaign), str(three_wp_path), "--runs", str(RUNS), "--seed", str(SEED), "--threads", "2",
            "--out", str(tmp_path / "app"), "--no-plots", "--quiet"]
    for s in SETS:
        args += ["--set", s]
    proc = subprocess.run(args, capture_output=True, text=True)
    assert proc.returncode in (0, 1), proc.stderr
    result = auvlos.run_campaign(scenario, runs=RUNS, seed=SEED, threads=2, out_dir=tmp_path / "py")
    for name in ("kpi.csv", "summary.json", "campaign.json"):
        assert (tmp_path / "py" / name).read_bytes() == (tmp_path / "app" / name).read_bytes(), name
    with open(tmp_path / "app" / "kpi.csv", newline="") as f:
        rows = list(csv.reader(f))
    assert list(result.kpi) == rows[0]
    assert result.runs == RUNS == len(rows) - 1
    assert [str(v) for v in result.kpi["run"]] == [r[0] for r in rows[1:]]
    assert [str(v) for v in result.kpi["status"]] == [r[9] for r in rows[1:]]
    col = rows[0].index("time_s")
    assert [float(r[col]) for r in rows[1:]] == list(result.kpi["time_s"])  # already at the CSV's digits
    assert result.summary["runs"] == RUNS


def test_kpi_dtypes(scenario):
    kpi = auvlos.run_campaign(scenario, runs=2, seed=SEED, threads=1).kpi
    assert kpi["run"].dtype == np.uint64 and kpi["seed"].dtype == np.uint64
    assert kpi["reached"].dtype == np.bool_ and kpi["waypoints_reached"].dtype == np.int32
    assert kpi["status"].dtype.kind == "U" and kpi["time_s"].dtype == np.float64


def test_threads_and_shards_do_not_change_the_rows(scenario):
    one = auvlos.run_campaign(scenario, runs=RUNS, seed=SEED, threads=1)
    two = auvlos.run_campaign(scenario, runs=RUNS, seed=SEED, threads=2)
    parts = [auvlos.run_campaign(scenario, runs=RUNS, seed=SEED, threads=1, shard=s) for s in ("0/2", (1, 2))]
    assert parts[0].summary is None and parts[0].runs + parts[1].runs == RUNS
    for name in one.kpi:
        assert np.array_equal(one.kpi[name], two.kpi[name], equal_nan=name not in ("status", "reached")), name
        merged = np.concatenate([p.kpi[name] for p in parts])
        assert np.array_equal(one.kpi[name], merged, equal_nan=name not in ("status", "reached")), name
    other_seed = auvlos.run_campaign(scenario, runs=RUNS, seed=SEED + 1, threads=1)
    assert not np.array_equal(one.kpi["north_offset_m"], other_seed.kpi["north_offset_m"])


def test_runs_fly_without_the_gil(scenario):
    """The second worker thread calls progress(), which takes the GIL, while the calling thread
    is inside run_campaign: possible only because the call released it (holding it would
    deadlock the two threads on the campaign's lock: ctest's timeout fails the test)."""
    calls = []
    main = threading.get_ident()
    auvlos.run_campaign(scenario, runs=8, seed=SEED, threads=2,
                        progress=lambda done, total: calls.append((done, total, threading.get_ident())))
    assert [c[:2] for c in calls] == [(k, 8) for k in range(1, 9)]
    assert any(c[2] != main for c in calls)


def test_an_exception_in_progress_stops_and_is_raised(scenario):
    def stop(done, total):
        raise KeyboardInterrupt("enough")

    with pytest.raises(KeyboardInterrupt, match="enough"):
        auvlos.run_campaign(scenario, runs=50, seed=SEED, threads=1, progress=stop)


def test_bad_campaign_input_raises_campaign_error(scenario):
    with pytest.raises(auvlos.CampaignError):
        auvlos.run_campaign(scenario, runs=4, shard="2/2")
    with pytest.raises(auvlos.CampaignError):
        auvlos.run_campaign(scenario, runs=0)
    with pytest.raises(KeyError, match="unknown key 'position'"):
        auvlos.run_campaign(scenario, runs=1, variation={"position": 3.0})
