"""The sections of ``python -m rotorlib.bench``: where each one is registered and how it is found.

A section is a function ``run(options) -> (result, text)``: ``result`` is JSON-ready (SI units,
times in s), ``text`` the markdown it prints. A module registers its section with :func:`register`
when it is imported; :func:`sections` imports the modules named in :data:`PROVIDERS` first, so the
general benches (this package: :mod:`rotorlib.bench.general`, :mod:`rotorlib.bench.fit`) and the
paper's (registered by :mod:`rotorlib.paper.bench`) appear without the core library importing the
paper's code anywhere else.

Notebook: 07_gep_response.ipynb
"""
import importlib
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

from .. import checks

#: modules that register sections when imported (the core's general benches, then the paper's)
PROVIDERS = ("rotorlib.bench.general", "rotorlib.bench.fit", "rotorlib.paper.bench")


@dataclass(frozen=True)
class Options:
    """What the command line passes to every section.

    Parameters
    ----------
    runs : int
        Timed runs per method [-], >= 1 (some sections cap it, e.g. 3 for the general rotor).
    quick : bool
        Shorter workloads where a section has them (the paper's route (1) on every 10th speed).
    n_speeds : int, optional
        Speeds in the paper's grids [-] (default the paper's 1000); for tests.

    Examples
    --------
    >>> Options(runs=3).runs
    3

    Notebook: 07_gep_response.ipynb
    """

    runs: int = 5
    quick: bool = False
    n_speeds: int | None = None

    def __post_init__(self) -> None:
        checks.integer("runs", self.runs, low=1)
        if self.n_speeds is not None:
            checks.integer("n_speeds", self.n_speeds, low=2)


SectionRun = Callable[[Options], tuple[Any, str]]


@dataclass(frozen=True)
class Section:
    """One registered section: its ``name``, its place ``order`` in the output, a one-line ``help``
    and the ``run`` function (``Options`` -> (JSON-ready result, markdown text)).

    Examples
    --------
    >>> [s.name for s in sections()][:2]
    ['paper', 'general']

    Notebook: 07_gep_response.ipynb
    """

    name: str
    order: int
    help: str
    run: SectionRun


_REGISTRY: dict[str, Section] = {}


def register(name: str, order: int, help: str) -> Callable[[SectionRun], SectionRun]:
    """Decorator: register ``run(options) -> (result, text)`` as the section ``name``.

    Parameters
    ----------
    name : str
        Section name on the command line (``--sections name``): letters, digits, ``_``.
    order : int
        Place in the output [-] (smaller first).
    help : str
        One line for ``--help``.

    Registering a name again replaces the section (a reloaded module).

    Examples
    --------
    >>> @register("demo", order=1000, help="a demonstration")
    ... def _demo(options):
    ...     return {"runs": options.runs}, "demo ran"
    >>> "demo" in section_names()
    True
    >>> _ = _REGISTRY.pop("demo")          # (keep the example out of the command line)

    Notebook: 07_gep_response.ipynb
    """
    if not isinstance(name, str) or not name.replace("_", "").isalnum():
        checks.fail("name", None, "be a section name of letters, digits and _", repr(name))
    order = checks.integer("order", order, count=False)

    def deco(run: SectionRun) -> SectionRun:
        _REGISTRY[name] = Section(name, order, str(help), checks.callable_("run", run))
        return run
    return deco


def sections() -> tuple[Section, ...]:
    """Every registered section in output order, after importing the :data:`PROVIDERS`.

    Examples
    --------
    >>> "general" in [s.name for s in sections()]
    True

    Notebook: 07_gep_response.ipynb
    """
    for module in PROVIDERS:
        importlib.import_module(module)
    return tuple(sorted(_REGISTRY.values(), key=lambda s: (s.order, s.name)))


def section_names() -> tuple[str, ...]:
    """The section names in output order (what ``--sections`` accepts).

    Examples
    --------
    >>> section_names()
    ('paper', 'general', 'stability', 'service', 'fit', 'time', 'browser')

    Notebook: 07_gep_response.ipynb
    """
    return tuple(s.name for s in sections())
