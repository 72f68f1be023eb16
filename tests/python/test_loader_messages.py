"""A scenario dict is validated by the loader itself: a bad key or value gives the loader's
message, the same words as for a file; only the location differs (a dict has no lines)."""
import pytest

import auvlos

BASE = {
    "waypoints": [[0, 0, 5], [200, 0, 5], [350, 150, 15]],
    "guidance": {"law": "los", "lookahead_m": 15},
    "sim": {"dt_s": 0.02, "t_max_s": 100},
}

YAML_BASE = """waypoints:
  - [0, 0, 5]
  - [200, 0, 5]
  - [350, 150, 15]
guidance:
  law: los
  lookahead_m: 15
sim:
  dt_s: 0.02
  t_max_s: 100
"""


def with_(base, section, key, value):
    d = {k: (dict(v) if isinstance(v, dict) else v) for k, v in base.items()}
    d.setdefault(section, {})[key] = value
    return d


def yaml_with(section, key, value_text):
    return YAML_BASE.replace(f"{section}:\n", f"{section}:\n  {key}: {value_text}\n", 1)


def message(fn, *args, **kwargs):
    with pytest.raises(auvlos.ScenarioError) as info:
        fn(*args, **kwargs)
    return str(info.value)


def after_location(msg):
    """The loader's words after 'ORIGIN:LINE: ' (or 'ORIGIN: ')."""
    head, sep, rest = msg.partition(": ")
    assert sep, msg
    return rest


# (section, key, value in the dict, the same value in YAML, the loader's words)
CASES = [
    ("guidance", "lookahed_m", 15, "15", "key 'guidance.lookahed_m': unknown key"),
    ("guidance", "lookahead_m", -3, "-3", "key 'guidance.lookahead_m': must be > 0 (got -3)"),
    ("guidance", "law", "pid", "pid", "key 'guidance.law': must be one of "),
    ("sim", "dt_s", "fast", "fast", "key 'sim.dt_s': must be a number (got 'fast')"),
    ("sim", "dt_s", float("inf"), ".inf", "key 'sim.dt_s': must be finite (got .inf)"),
    ("sim", "integrator", [1, 2], "[1, 2]", "key 'sim.integrator': "),
]


@pytest.mark.parametrize("section,key,value,yaml_value,words", CASES)
def test_dict_message_is_the_loaders(section, key, value, yaml_value, words):
    from_dict = message(auvlos.scenario_from_dict, with_(BASE, section, key, value))
    from_yaml = message(auvlos.scenario_from_yaml, yaml_with(section, key, yaml_value), origin="s.yaml")
    assert from_dict.startswith("<dict>: "), from_dict
    assert from_yaml.startswith("s.yaml:"), from_yaml
    assert words in from_dict
    assert after_location(from_dict) == after_location(from_yaml)


def test_the_exact_message_of_an_unknown_key():
    bad = with_(BASE, "guidance", "lookahed_m", 15)
    assert message(auvlos.scenario_from_dict, bad) == "<dict>: key 'guidance.lookahed_m': unknown key"
    assert message(auvlos.scenario_from_dict, bad, origin="mine") == "mine: key 'guidance.lookahed_m': unknown key"


def test_file_messages_name_file_and_line(three_wp_path, tmp_path):
    bad = tmp_path / "bad.yaml"
    bad.write_text(three_wp_path.read_text().replace("lookahead_m: 15", "lookahead_m: -15"))
    msg = message(auvlos.load_scenario, bad)
    line = next(i for i, ln in enumerate(bad.read_text().splitlines(), 1) if "lookahead_m: -15" in ln)
    assert msg == f"{bad}:{line}: key 'guidance.lookahead_m': must be > 0 (got -15)"
    assert message(auvlos.load_scenario, tmp_path / "none.yaml") == f"{tmp_path / 'none.yaml'}: cannot open the scenario file: No such file or directory"


def test_override_messages_are_auvsims(three_wp_path):
    msg = message(auvlos.load_scenario, three_wp_path, overrides=["guidance.nope=1"])
    assert msg == f"{three_wp_path}: --set guidance.nope=1: key 'guidance.nope': unknown key"
    msg = message(auvlos.load_scenario, three_wp_path, overrides={"guidance.lookahead_m": 0})
    assert msg == f"{three_wp_path}: --set guidance.lookahead_m=0: key 'guidance.lookahead_m': must be > 0 (got 0)"
    msg = message(auvlos.scenario_from_dict, BASE, overrides=["sim.dt_s"])
    assert msg == "<dict>: --set sim.dt_s: expected KEY=VALUE"


def test_cross_key_checks_apply_to_dicts():
    msg = message(auvlos.scenario_from_dict, {"waypoints": [[0, 0, 5], [0.5, 0, 5]]})
    assert msg.startswith("<dict>: key 'waypoints"), msg


def test_scenario_error_is_a_value_error():
    assert issubclass(auvlos.ScenarioError, ValueError)
    assert issubclass(auvlos.ScenarioError, auvlos.Error)


def test_values_without_a_scenario_form_are_type_errors():
    with pytest.raises(TypeError, match="key 'guidance.lookahead_m'"):
        auvlos.scenario_from_dict(with_(BASE, "guidance", "lookahead_m", object()))
    with pytest.raises(TypeError, match="keys must be strings"):
        auvlos.scenario_from_dict({1: 2})


def test_numpy_values_are_taken_as_numbers():
    np = pytest.importorskip("numpy")
    d = dict(BASE, waypoints=np.array([[0, 0, 5], [200, 0, 5], [350, 150, 15]], dtype=np.float32))
    d["guidance"] = {"law": "los", "lookahead_m": np.int64(15), "lookahead_vertical_m": np.float64(1.3)}
    d["outputs"] = {"plots": np.bool_(False)}
    s = auvlos.scenario_from_dict(d)
    assert s.waypoints_ned_m.shape == (3, 3)
    assert s.waypoints_ned_m[2, 1] == 150.0
    same = auvlos.scenario_from_dict(dict(BASE, guidance={"law": "los", "lookahead_m": 15, "lookahead_vertical_m": 1.3}))
    assert auvlos.run(s, log=False).summary["path_length_m"] == auvlos.run(same, log=False).summary["path_length_m"]
    msg = message(auvlos.scenario_from_dict, dict(BASE, sim={"dt_s": np.float32(-0.5)}))
    assert msg == "<dict>: key 'sim.dt_s': must be [0.0001, 1] (got -0.5)"
