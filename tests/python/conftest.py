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


def _app(name, variable):
    exe = _env(variable)
    if exe is None or not exe.is_file():
        pytest.skip(f"{name} is not built (AUVLOS_BUILD_APPS off)")
    return exe


@pytest.fixture(scope="session")
def auvsim():
    return _app("auvsim", "AUVLOS_AUVSIM")


@pytest.fixture(scope="session")
def auvcampaign():
    return _app("auvcampaign", "AUVLOS_AUVCAMPAIGN")
