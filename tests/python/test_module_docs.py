"""The stub (auvlos.pyi) declares exactly what the module has, and help(auvlos) explains it."""
import ast
import pathlib
import pydoc

import auvlos


def stub_tree():
    path = pathlib.Path(auvlos.__file__).with_name("auvlos.pyi")
    assert path.is_file(), "auvlos.pyi sits next to the module"
    return ast.parse(path.read_text())


def declared(body):
    names = {}
    for node in body:
        if isinstance(node, (ast.FunctionDef, ast.ClassDef)):
            names[node.name] = node
        elif isinstance(node, ast.AnnAssign) and isinstance(node.target, ast.Name):
            names[node.target.id] = node
        elif isinstance(node, ast.Assign):
            for t in node.targets:
                names[t.id] = node
    return {k: v for k, v in names.items() if not k.startswith("_") or k == "__init__"}


def public(obj):
    return {n for n in dir(obj) if not n.startswith("_")}


def test_the_stub_declares_every_public_name_and_no_other():
    stub = declared(stub_tree().body)
    assert set(stub) - {"__init__"} == public(auvlos)


def test_the_stub_classes_match_the_module_classes():
    for name, node in declared(stub_tree().body).items():
        if not isinstance(node, ast.ClassDef):
            continue
        cls = getattr(auvlos, name)
        members = set(declared(node.body)) - {"__init__"}
        if issubclass(cls, BaseException):
            assert members <= public(cls) | {"status"}, name
            continue
        assert members == public(cls), (name, members ^ public(cls))


def test_every_public_function_and_class_has_a_docstring():
    for name in public(auvlos):
        obj = getattr(auvlos, name)
        if callable(obj):
            assert obj.__doc__ and len(obj.__doc__.strip()) > 10, name


def test_help_names_the_entry_points_and_the_units():
    text = pydoc.render_doc(auvlos, renderer=pydoc.plaintext)
    for word in ("load_scenario", "scenario_from_dict", "run_campaign", "Mission", "StatusError",
                 "LOG_COLUMNS", "radians", "NED", "GIL"):
        assert word in text, word
    assert "dict {CSV column" in auvlos.RunResult.log.__doc__


def test_scenario_keys_are_auvsims_table(auvsim):
    import subprocess

    table = subprocess.run([str(auvsim), "--print-keys"], capture_output=True, text=True, check=True).stdout
    keys_in_table = [line.split("`")[1] for line in table.splitlines() if line.startswith("| `")]
    assert [k["key"] for k in auvlos.scenario_keys()] == keys_in_table
    assert all(set(k) == {"key", "type", "unit", "default", "range", "meaning"} for k in auvlos.scenario_keys())
