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


# A pytest file that skipped a test exits 77 instead of 0 (when nothing failed), which ctest
# reports as a skip (SKIP_RETURN_CODE, tests/python/CMakeLists.txt): a test skipped inside a
# suite is counted as skipped, not hidden in a pass (cmake/check.sh counts the skips).
SKIPPED_EXIT_CODE = 77


def pytest_sessionfinish(session, exitstatus):
    reporter = session.config.pluginmanager.get_plugin("terminalreporter")
    skipped = len(reporter.stats.get("skipped", [])) if reporter is not None else 0
    if exitstatus == 0 and skipped > 0:
        session.exitstatus = SKIPPED_EXIT_CODE
