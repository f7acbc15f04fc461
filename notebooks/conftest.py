"""pytest hook for the notebooks run by nbmake: a notebook that takes longer than the per-cell
timeout (``--nbmake-timeout`` in pyproject.toml) fails.

Why: when nbclient misses the wake-up for a cell's ``execute_reply`` (see
``rotorlib/paper/explorer.py``: its Output-widget mimic sends on the shell channel while it
waits there), it sleeps until the cell timeout and then finds the reply -- the cell *passes*
after a full timeout. Every notebook runs in well under the timeout, so a run that lasts longer
has stalled (or has become too slow for CI); either way it must not pass silently.
"""
import time

import pytest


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
