"""The paper's cases, objectives and results (Ribeiro, Pereira & Bavastri 2015).

``python -m rotorlib.paper --out DIR`` regenerates every figure, ``claims.md`` and
``summary.json``.

The names below (the cases' functions of :mod:`~rotorlib.paper.cases` and the objectives of
:mod:`~rotorlib.paper.objective`) load on first use, like the submodules (``rotorlib.paper.results``):
``from rotorlib.paper import stored`` imports neither pandas nor the response code.
"""
import importlib as _importlib
from typing import TYPE_CHECKING as _TYPE_CHECKING

if _TYPE_CHECKING:      # what type checkers read; at run time the names load on first use (__getattr__)
    from .cases import (assumption, design_bounds, probe, rotor, speed_grid, support_positions, system,  # noqa: F401
                        unbalances, ve_support)
    from .objective import SupportObjective, commercial_objective, didactic_objective  # noqa: F401

#: the submodule that defines each name (``__getattr__`` imports it on the name's first use)
_HOME = {name: module for module, names in {
    "cases": ("assumption", "design_bounds", "probe", "rotor", "speed_grid", "support_positions", "system",
              "unbalances", "ve_support"),
    "objective": ("SupportObjective", "commercial_objective", "didactic_objective"),
}.items() for name in names}

if not _TYPE_CHECKING:      # hidden from mypy, which would otherwise type every unknown attribute as Any
    def __getattr__(name):
        """PEP 562: a name of :data:`_HOME` imports its submodule on first use; another public name that is a
        submodule (``rotorlib.paper.results``) is imported as one."""
        home = _HOME.get(name)
        if home is not None:
            value = getattr(_importlib.import_module(f"{__name__}.{home}"), name)
            globals()[name] = value
            return value
        if not name.startswith("_"):
            try:
                return _importlib.import_module(f"{__name__}.{name}")
            except ModuleNotFoundError as e:
                if e.name != f"{__name__}.{name}":
                    raise
        raise AttributeError(f"module {__name__!r} has no attribute {name!r}")

    def __dir__():
        return sorted(set(globals()) | set(_HOME))
