"""The example script runs and draws its two figures (Agg backend), and its numbers say what
the figures are for: three_wp completes, ALOS and ILOS remove the cross-current offset."""
import os
import pathlib
import re
import subprocess
import sys

import pytest


def test_the_example_draws_fig5_and_the_cross_current_comparison(tmp_path, source_dir):
    pytest.importorskip("matplotlib")
    script = source_dir / "python" / "examples" / "fig5_cross_current.py"
    env = dict(os.environ, MPLBACKEND="Agg")
    proc = subprocess.run([sys.executable, str(script), "--out", str(tmp_path)], capture_output=True, text=True,
                          env=env, cwd=tmp_path)
    assert proc.returncode == 0, proc.stderr
    for name in ("fig5_three_wp.png", "cross_current_laws.png"):
        png = tmp_path / name
        assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n", name
        assert png.stat().st_size > 20_000, name
    assert sorted(p.name for p in tmp_path.iterdir()) == ["cross_current_laws.png", "fig5_three_wp.png"]
    assert "three_wp: completed, 3/3 waypoints" in proc.stdout
    offsets = {m[0]: abs(float(m[1])) for m in re.findall(r"^(LOS|ILOS|ALOS) +completed +(-?[\d.]+)", proc.stdout, re.M)}
    assert set(offsets) == {"LOS", "ILOS", "ALOS"}, proc.stdout
    assert offsets["LOS"] > 2.0 and offsets["ALOS"] < 0.2 * offsets["LOS"] and offsets["ILOS"] < 0.2 * offsets["LOS"]
