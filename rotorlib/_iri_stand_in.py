"""A stand-in for ``rfc3987_syntax`` that imports the real module on first use.

``rfc3987_syntax`` (an optional extra of jsonschema, installed with the Jupyter stack through jupyter-events)
compiles its Lark grammar when it is imported, about 1.5 CPU-s, and ``import nbformat`` imports jsonschema ->
rfc3987_syntax. :func:`install` puts a stand-in into ``sys.modules`` whose functions import the real module on
their first call, so jsonschema's "iri" formats behave exactly as before and only a process that checks an IRI
pays for the grammar. Used by the suite's pytest start-up (:mod:`rotorlib._pytest_startup`) and by the book's
notebook runs (:func:`rotorlib.book.execute_notebooks`, whose worker processes import nbformat and jupyter-cache);
``tests/test_tiers.py`` checks both halves.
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
    stub = types.ModuleType(NAME, "stand-in: the real module is imported on first use (rotorlib._iri_stand_in)")
    stub.__path__ = list(spec.submodule_search_locations)       # so that its submodules import from the package
    setattr(stub, "is_valid_syntax", is_valid_syntax)
    stub.__file__ = spec.origin      # what tools that scan sys.modules read (hypothesis's collection hook), not a trigger
    setattr(stub, "__getattr__", _getattr)
    sys.modules[NAME] = stub
    return stub
