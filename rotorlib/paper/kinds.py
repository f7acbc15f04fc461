"""The registry of the paper's support kinds: one entry per kind (builder, label, colour, where it applies).

:func:`rotorlib.paper.cases.system` builds a case's rotor on the supports of a kind by looking the
kind up here; the figures take its label and colour from here. The paper's six kinds are
registered in :mod:`rotorlib.paper.cases` (next to the builders they call); a new kind is one
decorated function::

    @register_kind("stiff", label="Stiff bearing", color="tab:brown")
    def _stiff(case, design, temperature_K, material):
        return LinearBearing(1e9, cxx=1e3, name="stiff bearing")

Notebooks: 08_optimization.ipynb, 09_commercial_rotor.ipynb
"""
from __future__ import annotations

import sys
from dataclasses import dataclass
from typing import Any, Callable, Optional, Sequence, Union

from .. import checks

CASES = ("didactic", "commercial")   #: the paper's two rotors (as in :mod:`rotorlib.paper.cases`)

#: builder(case, design, temperature_K, material) -> one ChainSupport (used at every support position)
#: or a sequence of them, one per position of ``cases.support_positions(case)``
Builder = Callable[[str, Optional[tuple], float, Any], Union[Any, Sequence[Any]]]


@dataclass(frozen=True)
class SupportKind:
    """One support kind of the paper's cases.

    Parameters
    ----------
    key : str
        The name ``cases.system(case, key)`` takes.
    build : callable
        ``build(case, design, temperature_K, material)`` -> a :class:`rotorlib.ChainSupport` (the
        same at every support position) or a sequence of them (one per position). ``design`` is
        (h1 [m], h2 [m], m [kg]) or None, ``temperature_K`` the sheet temperature [K],
        ``material`` a FractionalMaterial or None (the case's own).
    label : str
        Legend text of the figures.
    color : str
        Matplotlib colour of its curves.
    cases : tuple of str
        The cases it exists for.
    design : bool
        True when it takes ``design`` (h1, h2, m) -- and needs it.
    sheets : bool
        True when it has viscoelastic sheets (``temperature_K`` and ``material`` apply).
    note : str
        Why it exists for those cases only (for the error message).

    Examples
    --------
    >>> from rotorlib.paper.kinds import kind
    >>> k = kind("ve")
    >>> k.label, k.design, k.cases
    ('VE support', True, ('didactic', 'commercial'))

    Notebook: 08_optimization.ipynb
    """

    key: str
    build: Builder
    label: str
    color: str
    cases: tuple = CASES
    design: bool = False
    sheets: bool = False
    note: str = ""


def _shared(name: str, empty: Any) -> Any:
    """State kept on the ``rotorlib.paper`` package, so that a second execution of this file (pytest's
    ``--import-mode=importlib`` may run a module's doctests from a fresh copy of it) shares it."""
    package = sys.modules.get(__name__.rpartition(".")[0])
    return empty if package is None else package.__dict__.setdefault(name, empty)


REGISTRY: dict = _shared("_support_kinds", {})   #: {key: SupportKind}, in registration order


def register_kind(key: str, *, label: str, color: str, cases: Sequence[str] = CASES, design: bool = False,
                  sheets: bool = False, note: str = "") -> Callable[[Builder], Builder]:
    """Decorator registering ``build`` as the builder of support kind ``key`` (see :class:`SupportKind`).

    Returns the builder unchanged. A key already registered is refused (:func:`unregister_kind` it first).

    Examples
    --------
    >>> from rotorlib import LinearBearing
    >>> from rotorlib.paper.kinds import kinds, register_kind, unregister_kind
    >>> @register_kind("doc_stiff", label="Stiff bearing", color="tab:brown")
    ... def _stiff(case, design, temperature_K, material):
    ...     return LinearBearing(1e9, cxx=1e3, name="stiff bearing")
    >>> "doc_stiff" in kinds()
    True
    >>> unregister_kind("doc_stiff")
    >>> "doc_stiff" in kinds()
    False

    Notebook: 08_optimization.ipynb
    """
    if not isinstance(key, str) or not key.isidentifier():
        checks.fail("key", None, "be a str usable as a name (letters, digits, underscores)", checks.describe(key),
                    kind=checks.InputTypeError)
    if key in REGISTRY:
        checks.error(f"support kind {key!r} is already registered; unregister_kind({key!r}) first")
    for name, v in (("label", label), ("color", color), ("note", note)):
        if not isinstance(v, str):
            checks.fail(name, None, "be a str", type(v).__name__, kind=checks.InputTypeError)
    cs = tuple(checks.sequence("cases", cases, "case names"))
    for c in cs:
        checks.one_of("cases", c, CASES)

    def deco(build: Builder) -> Builder:
        checks.callable_("build", build)
        REGISTRY[key] = SupportKind(key, build, label, color, cs, bool(design), bool(sheets), note)
        return build
    return deco


def unregister_kind(key: str) -> None:
    """Remove support kind ``key`` from the registry (e.g. a test's toy kind); a ValueError if it is not registered.

    Examples
    --------
    >>> from rotorlib.paper.kinds import unregister_kind
    >>> try:
    ...     unregister_kind("no_such_kind")
    ... except ValueError as e:
    ...     print(str(e).split(" (")[0], "...", str(e).split("; ")[-1])
    kind must be one of ... got 'no_such_kind'

    Notebook: 08_optimization.ipynb
    """
    kind(key)
    del REGISTRY[key]


def kinds() -> tuple:
    """The registered support kinds' keys, in registration order.

    Examples
    --------
    >>> from rotorlib.paper.kinds import kinds      # the paper's kinds are registered by rotorlib.paper.cases
    >>> kinds()[:3]
    ('roller', 'roller_sheet', 've')

    Notebook: 08_optimization.ipynb
    """
    return tuple(REGISTRY)


def kind(key: str) -> SupportKind:
    """The :class:`SupportKind` of ``key``; a ValueError listing the registered kinds otherwise.

    Examples
    --------
    >>> from rotorlib.paper.kinds import kind
    >>> kind("journal").cases
    ('commercial',)

    Notebook: 08_optimization.ipynb
    """
    if not isinstance(key, str) or key not in REGISTRY:
        checks.fail("kind", None, f"be one of {kinds()}", repr(key))
    return REGISTRY[key]


def label(key: str) -> str:
    """Legend label of a support kind (:attr:`SupportKind.label`).

    >>> from rotorlib.paper.kinds import label
    >>> label("roller")
    'Roller bearing'
    """
    return kind(key).label


def color(key: str) -> str:
    """Matplotlib colour of a support kind (:attr:`SupportKind.color`).

    >>> from rotorlib.paper.kinds import color
    >>> color("ve")
    'tab:green'
    """
    return kind(key).color
