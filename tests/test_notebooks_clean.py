"""The notebooks are committed without outputs, execution counts or widget state, and with cell ids
(scripts/check_notebooks.py, also the pre-commit hook); the checker itself catches each fault."""
import copy
import importlib.util
import json
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
_spec = importlib.util.spec_from_file_location("check_notebooks", ROOT / "scripts" / "check_notebooks.py")
check = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(check)

CLEAN = {"cells": [{"cell_type": "code", "id": "a1", "metadata": {}, "source": "1 + 1",
                    "outputs": [], "execution_count": None},
                   {"cell_type": "markdown", "id": "a2", "metadata": {}, "source": "# t"}],
         "metadata": {}, "nbformat": 4, "nbformat_minor": 5}


def test_committed_notebooks_are_clean():
    notebooks = sorted((ROOT / "notebooks").glob("*.ipynb"))
    assert len(notebooks) >= 15
    found = {p.name: check.problems(p) for p in notebooks}
    assert not any(found.values()), {k: v for k, v in found.items() if v}


def _faulty(edit):
    nb = copy.deepcopy(CLEAN)
    edit(nb)
    return nb


@pytest.mark.parametrize("edit, words", [
    (lambda nb: nb["cells"][0].update(outputs=[{"output_type": "stream", "name": "stdout", "text": "2"}]),
     "has outputs"),
    (lambda nb: nb["cells"][0].update(execution_count=3), "execution count"),
    (lambda nb: nb["metadata"].update(widgets={"state": {}}), "metadata.widgets"),
    (lambda nb: nb["cells"][1].pop("id"), "no cell id"),
])
def test_checker_catches_each_fault(tmp_path, edit, words):
    good, bad = tmp_path / "good.ipynb", tmp_path / "bad.ipynb"
    good.write_text(json.dumps(CLEAN))
    bad.write_text(json.dumps(_faulty(edit)))
    assert check.problems(good) == []
    assert any(words in p for p in check.problems(bad))
    assert check.main([str(good)]) == 0 and check.main([str(bad)]) == 1


def test_whitespace_checker(tmp_path):
    spec = importlib.util.spec_from_file_location("check_whitespace", ROOT / "scripts" / "check_whitespace.py")
    ws = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(ws)
    assert ws.offending_lines("a\nb  \nc\t\nd\n") == [2, 3]
    f = tmp_path / "x.md"
    f.write_text("ok\nbad \n")
    assert ws.main([str(f)]) == 1
    assert ws.main(["--fix", str(f)]) == 0 and f.read_text() == "ok\nbad\n"
    assert ws.main([str(f)]) == 0
