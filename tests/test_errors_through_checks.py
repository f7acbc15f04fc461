"""Every error of the converted modules is raised through rotorlib/checks.py (one message style:
parameter, unit, valid range): no bare ``raise ValueError(...)`` in them, so drift fails here.

CONVERTED lists the modules whose errors all go through checks; a module joins it once its bare
raises are converted (the rest of rotorlib: their owners convert them, then add them here).
"""
import ast
import pathlib

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[1]

CONVERTED = (
    "rotorlib/bench/__init__.py", "rotorlib/bench/cli.py", "rotorlib/bench/environment.py",
    "rotorlib/bench/fit.py", "rotorlib/bench/general.py", "rotorlib/bench/registry.py", "rotorlib/bench/timing.py",
    "rotorlib/derivations.py", "rotorlib/viscoelastic.py", "rotorlib/modal.py", "rotorlib/optimize.py",
    "rotorlib/pritz.py", "rotorlib/response.py", "rotorlib/spectra.py", "rotorlib/stability.py",
    "rotorlib/threads.py", "rotorlib/units.py",
    "rotorlib/paper/bench/__init__.py", "rotorlib/paper/bench/browser.py", "rotorlib/paper/bench/routes.py",
    "rotorlib/paper/bench/service.py", "rotorlib/paper/bench/stability.py",
    "rotorlib/paper/explorer.py", "rotorlib/paper/report.py", "rotorlib/paper/stability_maps.py",
    "rotorlib/paper/figures/explorer.py", "rotorlib/paper/figures/stability.py",
    "rotorlib/plots/common.py", "rotorlib/plots/response.py",
)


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


@pytest.mark.parametrize("module", CONVERTED)
def test_no_bare_value_error(module):
    path = ROOT / module
    assert path.is_file(), f"{module} is listed in CONVERTED but does not exist"
    assert bare_raises(path) == [], f"{module}: raise ValueError at lines {bare_raises(path)}; use rotorlib/checks.py"
