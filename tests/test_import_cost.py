"""``import rotorlib`` stays light: its names load on first use (PEP 562, rotorlib/__init__.py), so an
interpreter that imports the package -- every notebook kernel, xdist worker, spawned book worker and pytest
subprocess does -- pays only for the submodules it uses (the eager imports were ~0.95 CPU-s, scipy.optimize
through the material fit most of it).

In a fresh interpreter (one subprocess; this process has imported everything already): ``import rotorlib``,
``rotorlib.paper`` and ``rotorlib.plots`` import none of scipy, pandas, matplotlib or sympy, nor does
``from rotorlib.paper import stored``; a function named like its module (``rotorlib.orbit``) stays the function
when the submodule is imported first; submodules are attributes (``rotorlib.units``); an unknown name is an
AttributeError. In this process: every exported name is the object its home module defines and ``dir()`` lists
it. ``tests/test_api.py`` checks ``__all__`` itself (sorted, complete, ``from rotorlib import *``).
"""
import importlib
import json
import os
import subprocess
import sys
import types
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
HEAVY = ("scipy", "pandas", "matplotlib", "sympy")   # what the package's import must leave for the names' first use

_PROBE = """
import json, sys, types
HEAVY = %r
def heavy():
    return sorted({m.split(".")[0] for m in sys.modules} & set(HEAVY))
out = {}
import rotorlib, rotorlib.paper, rotorlib.plots
out["after_import"] = heavy()
from rotorlib.paper import stored
out["after_stored"] = heavy()
import rotorlib.orbit                         # the submodule first: the import system sets the package attribute
out["orbit"] = type(rotorlib.orbit).__name__
out["units"] = type(rotorlib.units).__name__
try:
    rotorlib.no_such_name
    out["unknown"] = "no error"
except AttributeError as e:
    out["unknown"] = str(e)
print(json.dumps(out))
"""


def test_import_rotorlib_is_light():
    """A fresh interpreter: the package's import leaves the heavy packages alone; a function named like its
    module stays the function when the submodule is imported first; submodules are attributes."""
    r = subprocess.run([sys.executable, "-c", _PROBE % (HEAVY,)], cwd=ROOT, capture_output=True, text=True,
                       timeout=300, env={**os.environ, "PYTHONPATH": str(ROOT)})
    assert r.returncode == 0, r.stdout + r.stderr
    out = json.loads(r.stdout.strip().splitlines()[-1])
    assert out["after_import"] == [], f"`import rotorlib` imported {out['after_import']}"
    assert out["after_stored"] == [], f"`from rotorlib.paper import stored` imported {out['after_stored']}"
    assert out["orbit"] == "function", out
    assert out["units"] == "module", out
    assert out["unknown"] == "module 'rotorlib' has no attribute 'no_such_name'", out


def test_every_name_is_its_home_modules_object():
    """In this process (everything imported): each exported name of rotorlib and rotorlib.paper is the object of the
    submodule that defines it, ``dir()`` lists every exported name, and ``rotorlib.time_response`` is the function
    although its submodule has been imported."""
    import rotorlib
    import rotorlib.paper
    import rotorlib.time_response  # noqa: F401
    assert sorted(rotorlib._HOME) == sorted(rotorlib.__all__)
    for pkg in (rotorlib, rotorlib.paper):
        wrong = [n for n, m in pkg._HOME.items()
                 if getattr(pkg, n) is not getattr(importlib.import_module(f"{pkg.__name__}.{m}"), n)]
        assert not wrong, (pkg.__name__, wrong)
        assert set(pkg._HOME) <= set(dir(pkg)), pkg.__name__
    assert isinstance(rotorlib.time_response, types.FunctionType)
    assert isinstance(rotorlib.orbit, types.FunctionType)
