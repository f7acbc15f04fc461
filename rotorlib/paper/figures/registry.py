"""Figures registered where they are defined: the :func:`figure` decorator.

Decorating a figure function adds its name to the list ``python -m rotorlib.paper`` draws
(:data:`FIGURES`, the report's list -- ``rotorlib.paper.report.FIGURES`` is this list -- or
:data:`SERVICE_FIGURES`) and makes it an attribute of :mod:`rotorlib.paper.figures`, where the
main job looks it up (``rotorlib/paper/jobs.py``). A new figure in an existing module of this
package is therefore one edit; a new module also needs its import line in ``__init__.py`` (a module
that is never imported registers nothing).

Notebook: 00_index.ipynb
"""
from __future__ import annotations

import bisect
import sys
from typing import Any, Callable, Optional, TypeVar

from ... import checks

F = TypeVar("F", bound=Callable)

PACKAGE = "rotorlib.paper.figures"


def _shared(name: str, empty: Any) -> Any:
    """State kept on the ``rotorlib.paper.figures`` package, so that a second execution of this file
    (pytest's ``--import-mode=importlib`` may run a module's doctests from a fresh copy of it) shares it."""
    package = sys.modules.get(PACKAGE)
    return empty if package is None else package.__dict__.setdefault(name, empty)


#: The paper's figures and the workbook's own (Figs. 13-14) -- kept in name order, which the
#: ``figNN[a-c]_`` prefixes make the paper's order.
FIGURES: list = _shared("_registered_figures", [])
#: The design-for-service figures (notebook 12), in the order they were registered (defined).
SERVICE_FIGURES: list = _shared("_registered_service_figures", [])

GROUPS = {"paper": FIGURES, "service": SERVICE_FIGURES}   #: group name -> its list
_FUNCTIONS: dict = _shared("_registered_functions", {})   #: name -> function, every group


def figure(func: Optional[F] = None, *, group: str = "paper") -> Any:
    """Register a figure function (``@figure`` or ``@figure(group="service")``); returns it unchanged.

    The function must return ``(fig, ax)`` and never show; its ``__name__`` is the output file
    stem (``figures/NAME.png``). A name registered twice is refused.

    Parameters
    ----------
    func : callable
        The figure function.
    group : {'paper', 'service'}
        Which list it joins: :data:`FIGURES` (kept in name order) or :data:`SERVICE_FIGURES`
        (in registration order).

    Examples
    --------
    >>> import matplotlib.pyplot as plt
    >>> from rotorlib.paper.figures.registry import figure, unregister_figure
    >>> @figure
    ... def fig99_doc_example():
    ...     fig, ax = plt.subplots()
    ...     return fig, ax
    >>> from rotorlib.paper import report
    >>> report.FIGURES[-1]
    'fig99_doc_example'
    >>> import rotorlib.paper.figures as figures
    >>> figures.fig99_doc_example is fig99_doc_example
    True
    >>> unregister_figure("fig99_doc_example")
    >>> "fig99_doc_example" in report.FIGURES, hasattr(figures, "fig99_doc_example")
    (False, False)

    Notebook: 00_index.ipynb
    """
    checks.one_of("group", group, tuple(GROUPS))

    def deco(f: F) -> F:
        checks.callable_("figure", f)
        name = f.__name__
        if name in _FUNCTIONS:
            checks.error(f"figure {name!r} is already registered; unregister_figure({name!r}) first or rename it")
        names = GROUPS[group]
        if group == "paper":
            bisect.insort(names, name)
        else:
            names.append(name)
        _FUNCTIONS[name] = f
        package = sys.modules.get(PACKAGE)
        if package is not None:
            setattr(package, name, f)
        return f
    return deco if func is None else deco(func)


def unregister_figure(name: str) -> None:
    """Remove figure ``name`` from its list and from :mod:`rotorlib.paper.figures` (e.g. a test's toy figure).

    Examples
    --------
    >>> from rotorlib.paper.figures.registry import unregister_figure
    >>> try:
    ...     unregister_figure("fig00_not_registered")
    ... except ValueError as e:
    ...     print(str(e).split(" (")[0], "...", str(e).split("; ")[-1])
    name must be a registered figure ... got 'fig00_not_registered'

    Notebook: 00_index.ipynb
    """
    if not isinstance(name, str) or name not in _FUNCTIONS:
        checks.fail("name", None, f"be a registered figure ({len(_FUNCTIONS)} are)", repr(name))
    for names in GROUPS.values():
        if name in names:
            names.remove(name)
    f = _FUNCTIONS.pop(name)
    package = sys.modules.get(PACKAGE)
    if package is not None and getattr(package, name, None) is f:
        delattr(package, name)


def registered(name: str) -> Callable:
    """The function registered as figure ``name``.

    Examples
    --------
    >>> import rotorlib.paper.figures as figures
    >>> from rotorlib.paper.figures.registry import registered
    >>> registered("fig09_bearing_comparison") is figures.fig09_bearing_comparison
    True

    Notebook: 00_index.ipynb
    """
    if not isinstance(name, str) or name not in _FUNCTIONS:
        checks.fail("name", None, "be a registered figure", repr(name))
    return _FUNCTIONS[name]
