"""`cmake --install` puts the module and its stub into <prefix>/<AUVLOS_PYTHON_INSTALL_DIR>,
from where the interpreter imports it (docs/python.md, "Install")."""
import os
import subprocess
import sys

import pytest


def test_install_component_python_into_a_prefix(tmp_path):
    build, cmake = os.environ.get("AUVLOS_BUILD_DIR"), os.environ.get("AUVLOS_CMAKE")
    rel = os.environ.get("AUVLOS_PYTHON_INSTALL_DIR")
    if not (build and cmake and rel):
        pytest.skip("run from ctest (AUVLOS_BUILD_DIR, AUVLOS_CMAKE, AUVLOS_PYTHON_INSTALL_DIR)")
    proc = subprocess.run([cmake, "--install", build, "--component", "python", "--prefix", str(tmp_path)],
                          capture_output=True, text=True)
    assert proc.returncode == 0, proc.stderr
    site = tmp_path / rel
    assert (site / "auvlos.pyi").is_file()
    assert len(list(site.glob("auvlos.cpython-*.so"))) == 1
    assert sorted(p.name for p in tmp_path.rglob("*") if p.is_file()) == sorted(p.name for p in site.iterdir())
    if "dist-packages" in rel:  # Debian: the default prefix /usr/local is on the interpreter's path
        assert any(p == f"/usr/local/{rel}" for p in sys.path), (rel, sys.path)
    env = dict(os.environ, PYTHONPATH=str(site))
    check = ("import auvlos, pathlib, sys; p = pathlib.Path(auvlos.__file__); "
             "assert p.parent == pathlib.Path(sys.argv[1]), p; "
             "print(auvlos.run(auvlos.load_scenario(sys.argv[2]), log=False).status)")
    scenario = os.path.join(os.environ["AUVLOS_SOURCE_DIR"], "scenarios", "three_wp.yaml")
    out = subprocess.run([sys.executable, "-c", check, str(site), scenario], capture_output=True, text=True,
                         env=env, cwd=tmp_path)
    assert out.returncode == 0, out.stderr
    assert out.stdout.strip() == "completed"
