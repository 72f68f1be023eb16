"""Shared fixtures of the auvlos Python tests: the source tree, the apps, a fresh folder."""
import os
import pathlib

import pytest


def _env(name):
    value = os.environ.get(name, "")
    return pathlib.Path(value) if value else None


@pytest.fixture(scope="session")
def source_dir():
    d = _env("AUVLOS_SOURCE_DIR") or pathlib.Path(__file__).resolve().parents[2]
    assert (d / "scenarios" / "three_wp.yaml").is_file(), d
    return d


@pytest.fixture(scope="session")
def three_wp_path(source_dir):
    return source_dir / "scenarios" / "three_wp.yaml"


@pytest.fixture(scope="session")
def auvsim():
    exe = _env("AUVLOS_AUVSIM")
    if exe is None or not exe.is_file():
        pytest.skip("auvsim is not built (AUVLOS_BUILD_APPS off)")
    return exe


@pytest.fixture(scope="session")
def auvcampaign():
    exe = _env("AUVLOS_AUVCAMPAIGN")
    if exe is None or not exe.is_file():
        pytest.skip("auvcampaign is not built (AUVLOS_BUILD_APPS off)")
    return exe
