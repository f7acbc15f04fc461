"""The paper's cases, objectives and results (Ribeiro, Pereira & Bavastri 2015).

``python -m rotorlib.paper --out DIR`` regenerates every figure, ``claims.md`` and
``summary.json``.

The names below (the cases' functions of :mod:`~rotorlib.paper.cases` and the objectives of
:mod:`~rotorlib.paper.objective`) load on first use, like the submodules (``rotorlib.paper.results``):
``from rotorlib.paper import stored`` imports neither pandas nor the response code.
"""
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
    from rotorlib._lazy import module_getattr as _module_getattr
    __getattr__ = _module_getattr(__name__, _HOME, globals())

    def __dir__():
        return sorted(set(globals()) | set(_HOME))
