"""A scenario run from Python equals the same run through auvsim, bit for bit: the log.csv
values (every column at auvsim's 9 significant digits, and the file itself when the module
writes one) and the summary (every key but the wall-clock ones)."""
import csv
import json
import math
import os
import subprocess

import numpy as np
import pytest

import auvlos

WALL_CLOCK_KEYS = {"wall_time_s", "real_time_factor"}
# The navigation sample's columns: shortest round-trip text instead of 9 digits (csv_log.cpp).
EXACT_COLUMNS = {"nav_x_m", "nav_y_m", "nav_z_m", "nav_phi_rad", "nav_theta_rad", "nav_psi_rad", "nav_u_mps",
                 "nav_v_mps", "nav_q_radps", "nav_r_radps"}


def auvsim_run(auvsim, scenario_path, out_dir, *sets):
    args = [str(auvsim), str(scenario_path), "--out", str(out_dir), "--no-plots", "--quiet"]
    for s in sets:
        args += ["--set", s]
    proc = subprocess.run(args, capture_output=True, text=True)
    assert proc.returncode in (0, 1), proc.stderr
    with open(out_dir / "log.csv", newline="") as f:
        rows = list(csv.reader(f))
    with open(out_dir / "summary.json") as f:
        summary = json.load(f, parse_float=str, parse_int=str)  # numbers as written
    return rows[0], rows[1:], summary


def csv_cell(value, dtype):
    """A value as auvsim's CSV writes it: 9 significant digits, -0 as 0 (src/log/csv_log.cpp)."""
    if dtype.kind in "iu":
        return str(int(value))
    if dtype.kind == "U":
        return str(value)
    if value == 0.0:
        return "0"
    return "%.9g" % value


def assert_log_equals_csv(log, header, rows):
    assert list(log) == header
    assert all(len(col) == len(rows) for col in log.values())
    for c, name in enumerate(header):
        col = log[name]
        want = [r[c] for r in rows]
        if name in EXACT_COLUMNS:  # written to read back to the same double
            got, want = list(col), [float(x) for x in want]
        else:
            got = [csv_cell(v, col.dtype) for v in col]
        mismatch = [i for i, (a, b) in enumerate(zip(got, want)) if a != b]
        assert not mismatch, f"column {name}: row {mismatch[0]}: {got[mismatch[0]]} != {want[mismatch[0]]}"


def assert_summary_equals_json(summary, json_summary):
    """The dict holds full doubles; summary.json writes them rounded to 9 significant digits
    (JSON numbers, so 0 reads 0.0; null for NaN), integers and bools as they are."""
    assert set(summary) == set(json_summary)
    for key, want in json_summary.items():
        if key in WALL_CLOCK_KEYS:
            continue
        got = summary[key]
        if isinstance(want, list):  # the per-waypoint records: each a dict of the same kinds
            assert isinstance(got, list) and len(got) == len(want), key
            for g, w in zip(got, want):
                assert_summary_equals_json(g, w)
            continue
        if want is None:
            assert isinstance(got, float) and math.isnan(got), key
        elif isinstance(got, bool) or isinstance(got, str):
            assert got == want, (key, got, want)
        elif isinstance(got, int):
            assert str(got) == want, (key, got, want)
        else:
            assert isinstance(got, float) and float(csv_cell(got, np.dtype(float))) == float(want), (key, got, want)


def test_three_wp_log_and_summary_equal_auvsim(tmp_path, auvsim, three_wp_path):
    header, rows, json_summary = auvsim_run(auvsim, three_wp_path, tmp_path / "auvsim")
    result = auvlos.run(auvlos.load_scenario(three_wp_path))
    assert result.status == "completed" == json_summary["status"]
    assert_log_equals_csv(result.log, header, rows)
    assert_summary_equals_json(result.summary, json_summary)


def test_written_files_are_auvsims_byte_for_byte(tmp_path, auvsim, three_wp_path):
    auvsim_run(auvsim, three_wp_path, tmp_path / "auvsim")
    result = auvlos.run(auvlos.load_scenario(str(three_wp_path)), out_dir=tmp_path / "py")
    assert result.out_dir == str(tmp_path / "py")
    assert (tmp_path / "py" / "log.csv").read_bytes() == (tmp_path / "auvsim" / "log.csv").read_bytes()

    def without_wall_clock(p):
        return [ln for ln in p.read_text().splitlines() if not any(k in ln for k in WALL_CLOCK_KEYS)]

    assert without_wall_clock(tmp_path / "py" / "summary.json") == without_wall_clock(
        tmp_path / "auvsim" / "summary.json")


def test_overrides_and_dict_give_auvsims_run(tmp_path, auvsim, three_wp_path):
    """--set on the command line, overrides in Python, and the scenario as a dict: one run."""
    yaml = pytest.importorskip("yaml")
    sets = ["guidance.law=alos", "current.speed_mps=0.3", "current.direction_deg=90", "sim.t_max_s=300"]
    header, rows, json_summary = auvsim_run(auvsim, three_wp_path, tmp_path / "auvsim", *sets)
    from_list = auvlos.run(auvlos.load_scenario(three_wp_path, overrides=sets))
    as_dict = yaml.safe_load(three_wp_path.read_text())
    from_dict = auvlos.run(auvlos.scenario_from_dict(as_dict, overrides={
        "guidance.law": "alos", "current.speed_mps": 0.3, "current.direction_deg": 90, "sim.t_max_s": 300}))
    for result in (from_list, from_dict):
        assert result.status == json_summary["status"] == "time_limit"
        assert_log_equals_csv(result.log, header, rows)
        assert_summary_equals_json({**result.summary, "scenario": json_summary["scenario"]}, json_summary)
    assert np.array_equal(from_list.log["y_e_m"], from_dict.log["y_e_m"])


def test_yaml_text_equals_the_file(three_wp_path):
    a = auvlos.run(auvlos.load_scenario(three_wp_path))
    b = auvlos.run(auvlos.scenario_from_yaml(three_wp_path.read_text(), origin="three_wp.yaml"))
    assert b.summary["scenario"] == "three_wp"
    for name in a.log:
        assert np.array_equal(a.log[name], b.log[name]), name


def test_nothing_is_written_unless_asked(tmp_path, three_wp_path):
    cwd = os.getcwd()
    os.chdir(tmp_path)
    try:
        result = auvlos.run(auvlos.load_scenario(three_wp_path))
    finally:
        os.chdir(cwd)
    assert result.out_dir is None
    assert list(tmp_path.iterdir()) == []


def test_log_false_keeps_only_the_summary(tmp_path, three_wp_path):
    result = auvlos.run(auvlos.load_scenario(three_wp_path), log=False, out_dir=tmp_path, csv=False)
    assert result.log is None
    assert result.reached and result.summary["waypoints_reached"] == 3
    # No log; the summary and, as auvsim writes it with any output, the resolved scenario.
    assert sorted(p.name for p in tmp_path.iterdir()) == ["scenario.json", "summary.json"]
