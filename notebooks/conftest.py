"""pytest hooks for the notebooks run by nbmake.

* Every notebook is marked ``slow`` and ``notebook``: ``pytest -m "not slow"`` skips them,
  ``pytest -m notebook`` runs only them (CONTRIBUTING.md, *Test tiers*).
* The notebooks run first, the slowest first (:data:`SLOW_FIRST`), so that no long notebook starts last and
  leaves one xdist worker busy while the other idles.
* Notebook 10 is left to the browser test when that runs in the same session (:func:`_explorer_in_the_browser`):
  ``tests/test_browser.py`` runs all of notebook 10's cells in JupyterLab and asserts its last cell's "all checks
  passed" and no error output -- what nbmake's run of it would show, with a live kernel and the widgets drawn.
* A notebook that takes longer than the per-cell timeout (``--nbmake-timeout`` in pyproject.toml)
  fails, also under pytest-xdist (``tests/test_tiers.py`` checks this with a notebook that does).

Why: when nbclient misses the wake-up for a cell's ``execute_reply`` (see
``rotorlib/paper/explorer.py``: its Output-widget mimic sends on the shell channel while it
waits there), it sleeps until the cell timeout and then finds the reply -- the cell *passes*
after a full timeout. Every notebook runs in well under the timeout, so a run that lasts longer
has stalled (or has become too slow for CI); either way it must not pass silently.
"""
import importlib.util
import shutil
import time
from pathlib import Path

import pytest


# The slowest notebooks, slowest first: their durations in a full `pytest` (2 xdist workers, quiet machine,
# 2026-12-21: 15 11.5 s, 11 11.5, 01 8.9, 07 8.6, 12 7.1, 17 7.0, 05 6.8, 16 6.0, 02 6.0, 09 5.8, 08 5.2; the others
# <= 5 s keep their file order; 10 runs in the browser test). pytest-xdist (`--dist loadgroup`) hands out first the
# xdist groups of several tests (tests/conftest.py: the browser tests, the summary's tests), then the single items in
# collection order, so a long notebook collected last would run alone on one core at the end of `pytest`; placed
# first, the ~1800 short items that follow fill both workers' tails. Re-sort from `pytest --durations=40` when a
# notebook changes.
SLOW_FIRST = ("15_run_up", "11_stability", "01_viscoelastic_material", "07_gep_response", "12_design_for_service",
              "17_your_material", "05_campbell", "16_oil_whip", "02_timoshenko_element", "09_commercial_rotor",
              "08_optimization", "10_explorer")


def _is_notebook(item):
    return getattr(item, "nbmake", False) or str(item.fspath).endswith(".ipynb")


def _rank(item):
    stem = Path(str(item.fspath)).stem
    return SLOW_FIRST.index(stem) if stem in SLOW_FIRST else len(SLOW_FIRST)


@pytest.hookimpl(wrapper=True)
def pytest_collection_modifyitems(config, items):
    """Mark every notebook item ``slow`` and ``notebook``, and move the notebooks to the front of the run, the
    slowest (:data:`SLOW_FIRST`) first, so that the longest items start first on the xdist workers -- before the
    other hooks (``-m`` selects by these marks); after them (selection done), :func:`_explorer_in_the_browser`."""
    nbs = [item for item in items if _is_notebook(item)]
    for item in nbs:
        item.add_marker(pytest.mark.slow)
        item.add_marker(pytest.mark.notebook)
    rest = [item for item in items if not _is_notebook(item)]
    items[:] = sorted(nbs, key=_rank) + rest      # sorted() is stable: the other notebooks keep their order
    result = yield
    _explorer_in_the_browser(config, items)
    return result


BROWSER_TEST = "tests/test_browser.py::test_explorer_live_in_jupyterlab"
EXPLORER = "10_explorer"


def _browser_available():
    """What tests/test_browser.py needs to run rather than skip: playwright and Debian's chromium."""
    return importlib.util.find_spec("playwright") is not None and bool(
        shutil.which("chromium") or shutil.which("chromium-browser"))


def _explorer_in_the_browser(config, items):
    """Deselect nbmake's run of notebook 10 when the JupyterLab test (which runs all of its cells and asserts its
    checks) is selected and can run: one execution of the notebook instead of two. ``pytest -m notebook`` or
    ``pytest notebooks/10_explorer.ipynb`` (no browser test selected), or a machine without the browser, still runs
    it with nbmake."""
    if not _browser_available() or not any(i.nodeid == BROWSER_TEST for i in items):
        return
    drop = [i for i in items if _is_notebook(i) and Path(str(i.fspath)).stem == EXPLORER]
    if drop:
        items[:] = [i for i in items if i not in drop]
        config.hook.pytest_deselected(items=drop)


@pytest.hookimpl(wrapper=True)
def pytest_runtest_call(item):
    t0 = time.monotonic()
    result = yield
    limit = getattr(item.config.option, "nbmake_timeout", None)
    elapsed = time.monotonic() - t0
    if getattr(item, "nbmake", False) and limit and elapsed > limit:
        pytest.fail(f"{item.name} took {elapsed:.0f} s, longer than the per-cell timeout "
                    f"(--nbmake-timeout={limit} s): a cell stalled (nbclient waited out its timeout) or "
                    "the notebook is too slow for CI", pytrace=False)
    return result
