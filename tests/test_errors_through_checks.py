"""Every error of rotorlib is raised through rotorlib/checks.py (one message style: parameter, unit,
valid range): no bare ``raise ValueError(...)`` in any module but checks.py itself, so drift fails here.

MODULES is every ``.py`` file of the package found on disk, so a new module is covered the day it is added.
"""
import ast
import pathlib

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[1]

MODULES = sorted(str(p.relative_to(ROOT)) for p in (ROOT / "rotorlib").rglob("*.py") if p.name != "checks.py")


def bare_raises(path):
    """Line numbers of ``raise ValueError(...)`` / ``raise ValueError`` in the file at ``path``."""
    tree = ast.parse(path.read_text(), filename=str(path))
    out = []
    for node in ast.walk(tree):
        if isinstance(node, ast.Raise) and node.exc is not None:
            exc = node.exc.func if isinstance(node.exc, ast.Call) else node.exc
            if isinstance(exc, ast.Name) and exc.id == "ValueError":
                out.append(node.lineno)
    return sorted(out)


def test_the_counter_finds_a_bare_raise(tmp_path):
    f = tmp_path / "m.py"
    f.write_text("def f(x):\n    if x:\n        raise ValueError('x must be ...')\n    raise ValueError\n")
    assert bare_raises(f) == [3, 4]
    f.write_text("from rotorlib import checks\n\ndef f(x):\n    checks.fail('x', 'm', 'be > 0', repr(x))\n")
    assert bare_raises(f) == []


def test_every_module_is_covered():
    assert len(MODULES) > 60 and "rotorlib/response.py" in MODULES and "rotorlib/paper/design.py" in MODULES


@pytest.mark.parametrize("module", MODULES)
def test_no_bare_value_error(module):
    path = ROOT / module
    assert bare_raises(path) == [], f"{module}: raise ValueError at lines {bare_raises(path)}; use rotorlib/checks.py"
