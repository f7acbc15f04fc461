"""The test tiers work together: notebooks are marked ``slow`` (so ``pytest -m "not slow"`` leaves them
out), and notebooks/conftest.py's timeout guard still fails a notebook that outlasts
``--nbmake-timeout`` when the notebooks run in parallel under pytest-xdist.

The guard's case is a notebook whose cells each finish inside the per-cell timeout but whose total
does not (what a stalled cell looks like to nbclient: it passes after waiting out the timeout).
"""
import json
import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent


def _notebook(path, sleeps):
    cells = [{"cell_type": "code", "id": f"c{i}", "metadata": {}, "outputs": [], "execution_count": None,
              "source": f"import time\ntime.sleep({s})"} for i, s in enumerate(sleeps)]
    path.write_text(json.dumps({"cells": cells, "metadata": {"kernelspec": {"name": "python3",
                    "display_name": "Python 3", "language": "python"}}, "nbformat": 4, "nbformat_minor": 5}))


def _pytest(tmp_path, *args):
    env = {**os.environ, "PYTHONPATH": str(ROOT)}
    cmd = [sys.executable, "-m", "pytest", "-p", "no:cacheprovider", "--import-mode=importlib",
           "--nbmake", "-q", "-c", os.devnull, "--rootdir", str(tmp_path), *args, str(tmp_path / "notebooks")]
    return subprocess.run(cmd, cwd=tmp_path, env=env, capture_output=True, text=True, timeout=240)


@pytest.fixture
def nbdir(tmp_path):
    (tmp_path / "notebooks").mkdir()
    shutil.copy(ROOT / "notebooks" / "conftest.py", tmp_path / "notebooks" / "conftest.py")
    _notebook(tmp_path / "notebooks" / "quick.ipynb", [0])
    _notebook(tmp_path / "notebooks" / "stalls.ipynb", [12, 12, 12])   # each cell < 30 s, total > 30 s
    return tmp_path


def test_timeout_guard_fails_a_slow_notebook_under_xdist(nbdir):
    pytest.importorskip("xdist")
    # a generous limit: the quick notebook (kernel start included) must pass even on a loaded machine
    r = _pytest(nbdir, "-n", "2", "--nbmake-timeout=30")
    out = r.stdout + r.stderr
    assert r.returncode == 1, out
    assert "1 failed, 1 passed" in out, out
    assert "stalls.ipynb took" in out and "longer than the per-cell timeout" in out, out


def test_not_slow_leaves_the_notebooks_out(nbdir):
    r = _pytest(nbdir, "-n", "0", "-m", "not slow", "--collect-only")
    out = r.stdout + r.stderr
    assert "2 deselected" in out, out
    r = _pytest(nbdir, "-n", "0", "-m", "notebook", "--collect-only")
    assert "2 tests collected" in r.stdout + r.stderr, r.stdout + r.stderr


def test_every_slow_test_entry_names_a_test_function():
    """Each ``SLOW_TESTS`` entry (tests/conftest.py) is ``file::name`` of a test function that exists, so a renamed
    test cannot drop out of the slow tier unnoticed (collection only warns, and only when the file is collected)."""
    import ast
    import importlib.util
    spec = importlib.util.spec_from_file_location("_tiers_conftest", ROOT / "tests" / "conftest.py")
    conf = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(conf)
    assert conf.SLOW_TESTS, "SLOW_TESTS is empty"
    for entry in sorted(conf.SLOW_TESTS):
        file, name = entry.split("::")
        path = ROOT / "tests" / file
        assert path.is_file(), entry
        defs = {n.name for n in ast.walk(ast.parse(path.read_text(encoding="utf-8")))
                if isinstance(n, (ast.FunctionDef, ast.AsyncFunctionDef))}
        assert name in defs and name.startswith("test_"), entry
