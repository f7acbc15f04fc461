"""pytest start-up for this repository's suite (``-p rotorlib._pytest_startup`` in pyproject.toml's addopts).

It defers one third-party cost until it is needed: ``rfc3987_syntax`` (an optional extra of jsonschema,
installed with the Jupyter stack through jupyter-events) compiles its Lark grammar when it is imported,
about 1.5 CPU-s, and nbmake imports nbformat -> jsonschema -> rfc3987_syntax in every pytest process (the
controller, each xdist worker, the suite's own pytest subprocesses). Loaded by ``-p`` before the plugins
of the environment, this module puts a stand-in for ``rfc3987_syntax`` into ``sys.modules`` whose functions
import the real module on their first call, so jsonschema's "iri" formats behave exactly as before and
only a process that checks an IRI pays for the grammar (none of the suite's does).
``tests/test_tiers.py`` checks both halves. Nothing else in rotorlib imports this module.
"""
import importlib
import importlib.util
import sys
import types

NAME = "rfc3987_syntax"


def _real():
    return importlib.import_module(f"{NAME}.syntax_helpers")


def is_valid_syntax(rule_name, value):
    """rfc3987_syntax.is_valid_syntax, imported on the first call."""
    return _real().is_valid_syntax(rule_name, value)


def _getattr(name):
    """Any other public name: the real module's. A dunder the stand-in lacks (``__wrapped__``, ``__loader__``, ...)
    is an AttributeError, as for a plain module: tools that probe every module in ``sys.modules`` for such
    attributes (hypothesis scans them when pytest collects) must not pay for the grammar."""
    if name.startswith("__") and name.endswith("__"):
        raise AttributeError(name)
    return getattr(_real(), name)


def install():
    """Put the stand-in into ``sys.modules`` unless the real module is loaded already or absent. Returns it or None."""
    if NAME in sys.modules:
        return None
    spec = importlib.util.find_spec(NAME)
    if spec is None or not spec.submodule_search_locations:
        return None
    stub = types.ModuleType(NAME, "stand-in: the real module is imported on first use (rotorlib._pytest_startup)")
    stub.__path__ = list(spec.submodule_search_locations)       # so that its submodules import from the package
    setattr(stub, "is_valid_syntax", is_valid_syntax)
    stub.__file__ = spec.origin      # what tools that scan sys.modules read (hypothesis's collection hook), not a trigger
    setattr(stub, "__getattr__", _getattr)
    sys.modules[NAME] = stub
    return stub


install()
