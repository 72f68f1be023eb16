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
    # Only the module, its stub and the page generator auvlos.view uses (the package auvlos_view).
    installed = sorted(str(p.relative_to(site)) for p in tmp_path.rglob("*") if p.is_file())
    assert [p for p in installed if not p.startswith("auvlos_view/")] == sorted(
        p.name for p in site.iterdir() if p.is_file())
    assert "auvlos_view/__init__.py" in installed and "auvlos_view/auvview_run.js" in installed
    if "dist-packages" in rel:  # Debian: the default prefix /usr/local is on the interpreter's path
        assert any(p == f"/usr/local/{rel}" for p in sys.path), (rel, sys.path)
    env = dict(os.environ, PYTHONPATH=str(site))
    check = ("import auvlos, pathlib, sys; p = pathlib.Path(auvlos.__file__); "
             "assert p.parent == pathlib.Path(sys.argv[1]), p; "
             "r = auvlos.run(auvlos.load_scenario(sys.argv[2])); print(r.status); "
             "print(pathlib.Path(auvlos.view(r, path='v.html')).stat().st_size > 100000)")
    scenario = os.path.join(os.environ["AUVLOS_SOURCE_DIR"], "scenarios", "three_wp.yaml")
    out = subprocess.run([sys.executable, "-c", check, str(site), scenario], capture_output=True, text=True,
                         env=env, cwd=tmp_path)
    assert out.returncode == 0, out.stderr
    assert out.stdout.split() == ["completed", "True"]
