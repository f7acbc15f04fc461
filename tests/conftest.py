"""Shared fixtures of the rotorlib validation suite, and the test tiers.

Expensive objects -- the paper systems, the direct (DOF-addition) responses on the 1000-speed
grid and the didactic optimum -- are built once per session (per xdist worker) and shared by
test_response, test_optimize and test_paper_cases.

One hook, ``pytest_collection_modifyitems``, sorts the tests into tiers without editing the test
files: every test of ``tests/test_browser.py`` (already marked ``browser``) and every test listed
in ``SLOW_TESTS`` is also marked ``slow``; notebooks/conftest.py marks the notebooks. So
``pytest -m "not slow"`` runs the unit tests and docstring examples only (CONTRIBUTING.md, *Test
tiers*).
"""
import sys
from pathlib import Path

import numpy as np
import pytest

ROOT = Path(__file__).resolve().parent.parent
if str(ROOT) not in sys.path:  # allow `pytest tests/` without PYTHONPATH or an install
    sys.path.insert(0, str(ROOT))

import rotorlib.paper as paper  # noqa: E402
from rotorlib.paper import results  # noqa: E402
from rotorlib.response import response_direct  # noqa: E402


@pytest.fixture(scope="session")
def didactic_grid():
    """The didactic speed grid [rad/s] (1000 speeds, 15..15000 rpm)."""
    return paper.speed_grid("didactic")


@pytest.fixture(scope="session")
def didactic_optimum():
    """The paper-style (unconstrained) hybrid optimum of the didactic VE support."""
    return results.optimum("didactic")


@pytest.fixture(scope="session")
def didactic_systems(didactic_optimum):
    """The didactic RotorSystems: roller bearing, roller + VE sheet, optimised VE support,
    and a mid-bounds VE support (h1 = h2 = 5 mm, m = 5 kg)."""
    return {
        "roller": paper.system("didactic", "roller"),
        "roller_sheet": paper.system("didactic", "roller_sheet"),
        "ve_opt": paper.system("didactic", "ve", design=tuple(didactic_optimum.x)),
        "ve_mid": paper.system("didactic", "ve", design=(5e-3, 5e-3, 5.0)),
    }


class _DirectCache:
    """Direct DOF-addition responses at the probe on the full grid, computed on demand."""

    def __init__(self, systems, omega):
        self.systems, self.omega, self._done = systems, omega, {}

    def __getitem__(self, kind):
        if kind not in self._done:
            self._done[kind] = response_direct(self.systems[kind], self.omega, probe=paper.probe("didactic"))
        return self._done[kind]


@pytest.fixture(scope="session")
def didactic_direct(didactic_systems, didactic_grid):
    """``didactic_direct[kind]`` -> Response (nf, 2) at the 0.4 m probe, DOF addition solved directly."""
    return _DirectCache(didactic_systems, didactic_grid)


# tests (file::name, without parameters) that take several seconds each on the reference machine;
# `pytest -m "not slow"` leaves them out. Measured with `pytest -m "not slow" --durations=40`.
SLOW_TESTS = frozenset()


def pytest_collection_modifyitems(config, items):
    """Mark the browser test and the tests in ``SLOW_TESTS`` as ``slow`` (the browser tests also share one
    xdist group)."""
    for item in items:
        path = Path(str(item.fspath))
        if path.parent.name != "tests":
            continue
        base = item.nodeid.split("[")[0].split("::", 1)[-1]
        if item.get_closest_marker("browser"):
            # one xdist worker runs both browser tests (`--dist loadgroup`): one JupyterLab/voila at a time
            item.add_marker(pytest.mark.xdist_group("browser"))
        if item.get_closest_marker("browser") or f"{path.name}::{base}" in SLOW_TESTS:
            item.add_marker(pytest.mark.slow)


def rel_err(a, b):
    """max |a - b| / max |b| (both complex arrays)."""
    a, b = np.asarray(a), np.asarray(b)
    return float(np.max(np.abs(a - b)) / np.max(np.abs(b)))


@pytest.fixture(scope="session")
def relerr():
    """The relative difference used throughout: max |a - b| / max |b|."""
    return rel_err
