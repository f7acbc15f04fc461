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
from types import SimpleNamespace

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


def _collected(*args):
    """The node ids `pytest --collect-only` picks from tests/test_book.py with the repository's configuration."""
    env = {**os.environ, "PYTHONPATH": str(ROOT)}
    cmd = [sys.executable, "-m", "pytest", "--collect-only", "-q", "-n", "0", *args]
    r = subprocess.run(cmd, cwd=ROOT, env=env, capture_output=True, text=True, timeout=240)
    assert r.returncode in (0, 5), r.stdout + r.stderr            # 5: nothing collected
    return {line.split("::", 1)[1] for line in r.stdout.splitlines() if line.startswith("tests/test_book.py::")}


class _Item:
    def __init__(self, nodeid, book):
        self.nodeid, self._book = nodeid, book

    def get_closest_marker(self, name):
        return object() if name == "book" and self._book else None


def _kept(markexpr="", args=()):
    """The node ids tests/conftest.py's book hook keeps of two book tests and one other test."""
    from tests.conftest import _leave_out_the_book
    gone = []
    config = SimpleNamespace(option=SimpleNamespace(markexpr=markexpr), args=list(args),
                             hook=SimpleNamespace(pytest_deselected=lambda items: gone.extend(items)))
    items = [_Item("tests/test_book.py::test_a", True), _Item("tests/test_book.py::test_b[x]", True),
             _Item("tests/test_book.py::test_fast", False)]
    _leave_out_the_book(config, items)
    assert len(items) + len(gone) == 3
    return {i.nodeid.split("::")[1] for i in items}


def test_book_hook_keeps_the_book_only_when_asked():
    assert _kept() == {"test_fast"}                                   # the default run
    assert _kept("not slow") == {"test_fast"}                         # (the book is also marked slow)
    assert _kept("browser or slow") == {"test_fast"}
    assert _kept("book") == {"test_a", "test_b[x]", "test_fast"}      # -m then selects
    assert _kept("not book") == {"test_a", "test_b[x]", "test_fast"}  # ... and here excludes them
    assert _kept("notebook") == {"test_fast"}                         # a word, not a substring
    assert _kept(args=["tests/test_book.py::test_b"]) == {"test_b[x]", "test_fast"}


@pytest.mark.slow
def test_the_book_runs_only_when_asked():
    """With the repository's configuration: the book's tests are out of the default `pytest`, `-m book` runs them."""
    from tests import test_book as tb
    book_tests = {name for name in dir(tb) if name.startswith("test_")
                  and any(m.name == "book" for m in getattr(getattr(tb, name), "pytestmark", []))}
    assert len(book_tests) >= 4, book_tests          # the four build-reading tests of tests/test_book.py
    default = _collected("tests/test_book.py")
    assert default and not default & book_tests, default                 # the fast checks stay
    assert _collected("-m", "book", "tests/test_book.py") == book_tests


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
