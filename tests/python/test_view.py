"""auvlos.view: the interactive page (apps/view/auvview.py) from Python."""
import json
import re
import sys
import types

import pytest

import auvlos


def page_data(path):
    with open(path, encoding="utf-8") as f:
        text = f.read()
    m = re.search(r'<script type="application/json" id="auvview-data">(.*?)</script>', text, re.S)
    assert m, "no data element in the page"
    return json.loads(m.group(1))


@pytest.fixture(scope="module")
def flown(three_wp_path, tmp_path_factory):
    out = tmp_path_factory.mktemp("run")
    return auvlos.run(auvlos.load_scenario(str(three_wp_path)), out_dir=str(out))


# Units of the last place each page column keeps (auvview.py NUMBER_COLUMNS): a value from the
# log's 9 significant digits and the same value in full may round one unit apart.
LAST_PLACE = {"t_s": 1e-4, "u_mps": 1e-4, "u_d_mps": 1e-4, "n_rpm": 0.1, "n_cmd_rpm": 0.1, "segment": 0,
              "nav_fix_age_s": 0.01}


def test_the_page_of_a_result_in_memory_is_the_page_of_its_folder(flown, tmp_path):
    mem = auvlos.view(flown, path=tmp_path / "mem.html")
    assert mem == str(tmp_path / "mem.html")
    folder = auvlos.view(flown.out_dir, path=tmp_path / "folder.html")
    a, b = page_data(mem), page_data(folder)
    for wa, wb in zip(a["waypoints"], b["waypoints"]):  # the summary file keeps 9 significant digits
        assert (wa["index"], wa["ned_m"], wa["result"]) == (wb["index"], wb["ned_m"], wb["result"])
        assert wa["closest_m"] == pytest.approx(wb["closest_m"], rel=1e-8, abs=1e-12)
    assert len(a["waypoints"]) == len(b["waypoints"]) == 4
    assert [w["ned_m"] for w in a["waypoints"]] == flown.path_ned_m.tolist()
    assert a["scenario"]["rudder_limit_deg"] == b["scenario"]["rudder_limit_deg"]
    assert a["decimation"]["rows_logged"] == b["decimation"]["rows_logged"] == len(flown.log["t_s"])
    assert set(a["log"]) == set(b["log"])
    for key, column in a["log"].items():
        unit = LAST_PLACE.get(key, 1e-3 if not key.startswith("V_e") else None)
        for x, y in zip(column, b["log"][key]):
            if unit is None:  # V_e: four significant digits
                assert x == pytest.approx(y, rel=2e-3), key
            elif x is not None or y is not None:
                assert abs(x - y) <= 2 * unit + 1e-12, (key, x, y)
    assert a["categories"] == b["categories"]
    for key in ("status", "waypoints_reached", "cross_track_rms_m"):
        assert a["summary"][key] == pytest.approx(b["summary"][key])


def test_the_page_goes_to_the_out_dir_by_default(flown):
    path = auvlos.view(flown)
    assert path.endswith("view.html") and path.startswith(flown.out_dir)
    assert page_data(path)["kind"] == "run"


def test_a_run_without_its_log_has_no_page(three_wp_path, tmp_path):
    r = auvlos.run(auvlos.load_scenario(str(three_wp_path)), log=False)
    with pytest.raises(ValueError, match="log=True"):
        auvlos.view(r, path=tmp_path / "x.html")


def test_the_page_of_a_campaign_is_made_from_its_folder(three_wp_path, tmp_path):
    s = auvlos.load_scenario(str(three_wp_path))
    c = auvlos.run_campaign(s, runs=4, seed=2, out_dir=str(tmp_path / "c"))
    data = page_data(auvlos.view(c))
    assert data["kind"] == "campaign" and data["kpi"]["run"] == [0, 1, 2, 3]
    with pytest.raises(ValueError, match="out_dir"):
        auvlos.view(auvlos.run_campaign(s, runs=2, seed=2), path=tmp_path / "y.html")


def test_missing_libraries_are_named(flown, tmp_path, monkeypatch):
    monkeypatch.setenv("AUVLOS_JAVASCRIPT_DIR", str(tmp_path))
    with pytest.raises(RuntimeError, match="libjs-three"):
        auvlos.view(flown, path=tmp_path / "z.html")
    assert not (tmp_path / "z.html").exists()


def test_in_a_notebook_the_page_is_shown_inline(flown, tmp_path, monkeypatch):
    shown = []
    shell = types.SimpleNamespace(config={"IPKernelApp": {}})
    ipython = types.ModuleType("IPython")
    ipython.get_ipython = lambda: shell
    display = types.ModuleType("IPython.display")
    display.HTML = lambda text: ("HTML", text)
    display.display = shown.append
    monkeypatch.setitem(sys.modules, "IPython", ipython)
    monkeypatch.setitem(sys.modules, "IPython.display", display)
    auvlos.view(flown, path=tmp_path / "nb.html")
    assert len(shown) == 1 and shown[0][0] == "HTML"
    assert shown[0][1].startswith("<iframe srcdoc=\"") and "auvview-data" in shown[0][1]
    # Outside a kernel (a terminal IPython, or none) nothing is displayed.
    shell.config = {}
    auvlos.view(flown, path=tmp_path / "nb2.html")
    assert len(shown) == 1
