"""pytest hooks for the notebooks run by nbmake.

* Every notebook is marked ``slow`` and ``notebook``: ``pytest -m "not slow"`` skips them,
  ``pytest -m notebook`` runs only them (CONTRIBUTING.md, *Test tiers*).
* A notebook that takes longer than the per-cell timeout (``--nbmake-timeout`` in pyproject.toml)
  fails, also under pytest-xdist (``tests/test_tiers.py`` checks this with a notebook that does).

Why: when nbclient misses the wake-up for a cell's ``execute_reply`` (see
``rotorlib/paper/explorer.py``: its Output-widget mimic sends on the shell channel while it
waits there), it sleeps until the cell timeout and then finds the reply -- the cell *passes*
after a full timeout. Every notebook runs in well under the timeout, so a run that lasts longer
has stalled (or has become too slow for CI); either way it must not pass silently.
"""
import time

import pytest


def pytest_collection_modifyitems(config, items):
    """Mark every notebook item ``slow`` and ``notebook``."""
    for item in items:
        if getattr(item, "nbmake", False) or str(item.fspath).endswith(".ipynb"):
            item.add_marker(pytest.mark.slow)
            item.add_marker(pytest.mark.notebook)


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
