"""The log's arrays have the documented names, dtypes and units (auvlos.LOG_COLUMNS,
docs/python.md), and hold what their units say."""
import math
import re

import numpy as np
import pytest

import auvlos

# The unit each column-name suffix stands for (the CSV's naming rule).
SUFFIX_UNITS = {"_s": "s", "_m": "m", "_rad": "rad", "_mps": "m/s", "_radps": "rad/s", "_rpm": "rpm", "_m2": "m^2"}


@pytest.fixture(scope="module")
def run(three_wp_path):
    return auvlos.run(auvlos.load_scenario(three_wp_path))


def test_columns_are_the_csv_header_in_order(run):
    names = [c[0] for c in auvlos.LOG_COLUMNS]
    assert list(run.log) == names
    assert names[:4] == ["t_s", "x_m", "y_m", "z_m"] and len(names) == 52
    assert names[-21:-11] == ["nav_x_m", "nav_y_m", "nav_z_m", "nav_phi_rad", "nav_theta_rad", "nav_psi_rad",
                              "nav_u_mps", "nav_v_mps", "nav_q_radps", "nav_r_radps"]
    assert names[-11:-8] == ["rudder_saturated", "stern_plane_saturated", "propeller_saturated"]
    assert names[-8:] == [f"delta_{k}_rad" for k in range(1, 5)] + [f"delta_{k}_cmd_rad" for k in range(1, 5)]


def test_dtypes_are_the_documented_ones(run):
    for name, dtype, unit, meaning in auvlos.LOG_COLUMNS:
        col = run.log[name]
        assert col.ndim == 1 and col.flags.c_contiguous, name
        if dtype == "<U":
            assert col.dtype.kind == "U", name
        else:
            assert col.dtype == np.dtype(dtype), (name, col.dtype)
        assert meaning, name
    assert run.log["segment"].dtype == np.int32
    assert run.log["status"].dtype.kind == "U"


def test_units_follow_the_name_suffixes():
    for name, dtype, unit, _ in auvlos.LOG_COLUMNS:
        suffix = max((s for s in SUFFIX_UNITS if name.endswith(s)), key=len, default=None)
        if suffix is None:
            assert unit == "-", name  # segment, status, nav_health, nav_action, the saturation flags
        else:
            assert unit == SUFFIX_UNITS[suffix], (name, unit)


def test_values_are_in_their_units(run, three_wp_path):
    log, s = run.log, auvlos.load_scenario(three_wp_path)
    t = log["t_s"]
    assert t[0] == 0.0 and math.isclose(t[-1], run.summary["sim_time_s"])
    assert np.allclose(np.diff(t[:-1]), 1.0 / s.log_rate_hz)  # seconds at the log rate
    assert np.all(np.abs(log["psi_rad"]) <= math.pi)  # radians, wrapped
    assert np.all(np.abs(log["delta_r_rad"]) < math.radians(30))
    assert 1.2 < np.median(log["u_mps"]) < 1.4  # the 1.3 m/s mission in m/s
    assert 500 < np.median(log["n_rpm"]) < 1500  # propeller in rpm
    assert np.allclose(log["V_e_m2"], 0.5 * (log["y_e_m"] ** 2 + log["z_e_m"] ** 2), rtol=1e-12, atol=1e-12)
    assert set(np.unique(log["segment"])) == {0, 1, 2}
    # The REMUS 100's fin pairs in the per-fin columns: (delta_r, -delta_r, -delta_s, delta_s).
    for k, (col, sign) in enumerate((("delta_r", 1), ("delta_r", -1), ("delta_s", -1), ("delta_s", 1)), start=1):
        assert np.array_equal(log[f"delta_{k}_rad"], sign * log[f"{col}_rad"])
        assert np.array_equal(log[f"delta_{k}_cmd_rad"], sign * log[f"{col}_cmd_rad"])
    assert log["status"][-1] == "finished" and set(log["status"][:-1]) == {"ok"}
    assert set(log["nav_health"]) == {"ok"} and set(log["nav_action"]) == {"use"}
    assert np.array_equal(log["nav_x_m"], log["x_m"]) and np.array_equal(log["nav_v_mps"], log["v_mps"])  # no noise
    # A saturation flag is 1 exactly where the logged command sits at its limit (15 deg rudder,
    # 1525 rpm propeller: the REMUS 100's, remus100.hpp).
    for flag, cmd, limit in (("rudder_saturated", "delta_r_cmd_rad", math.radians(15)),
                             ("propeller_saturated", "n_cmd_rpm", 1525.0)):
        assert set(np.unique(log[flag])) <= {0, 1}
        assert np.array_equal(log[flag] == 1, np.abs(log[cmd]) >= limit * (1 - 1e-12)), flag
    end = s.waypoints_ned_m[-1]
    assert math.hypot(log["x_m"][-1] - end[0], log["y_m"][-1] - end[1]) < 1.0


def test_summary_has_auvsims_keys_and_types(run):
    s = run.summary
    assert s["status"] == run.status == "completed" and s["reached"] is True
    for key in ("sim_time_s", "path_length_m", "cross_track_rms_m", "final_position_error_m"):
        assert isinstance(s[key], float), key
    for key in ("waypoints_reached", "waypoints_total", "exit_code", "nav_held_ticks"):
        assert isinstance(s[key], int), key
    assert run.path_ned_m.shape == (4, 3) and run.path_ned_m.dtype == np.float64


def test_arrays_own_their_memory_after_the_run(three_wp_path):
    log = auvlos.run(auvlos.load_scenario(three_wp_path)).log
    x = log["x_m"]
    del log
    assert x[-1] > 500.0  # the buffer lives with the array
    x[0] = 1.0  # and is writable


def test_torpedo_fins_follow_the_allocation(source_dir):
    """The torpedo's four fins are commanded (delta_r, -delta_r, -delta_s, delta_s) from the
    autopilot's rudder and stern-plane commands (docs/simulator.md, Vehicles)."""
    run = auvlos.run(auvlos.load_scenario(source_dir / "scenarios" / "three_wp_torpedo.yaml"))
    assert run.status == "completed"
    assert run.summary["vehicle"] == "torpedo"  # the summary says which vehicle flew
    log = run.log
    for k, (col, sign) in enumerate((("delta_r", 1), ("delta_r", -1), ("delta_s", -1), ("delta_s", 1)), start=1):
        assert np.array_equal(log[f"delta_{k}_cmd_rad"], sign * log[f"{col}_cmd_rad"])
        assert np.all(np.abs(log[f"delta_{k}_rad"]) <= math.radians(15) + 1e-12)  # held within the fin limit
    # The fins realise the generalised deflections: delta_r = (delta_1 - delta_2) / 2.
    assert np.allclose(log["delta_r_rad"], 0.5 * (log["delta_1_rad"] - log["delta_2_rad"]), rtol=0, atol=1e-8)
    assert np.max(np.abs(log["delta_1_rad"])) > math.radians(10)  # the corners use the rudders


def test_the_python_plant_refuses_a_torpedo_scenario(source_dir):
    with pytest.raises(ValueError, match="remus100"):
        auvlos.Plant(auvlos.load_scenario(source_dir / "scenarios" / "three_wp_torpedo.yaml"))
