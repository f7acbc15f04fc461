"""PEP 562 names that load on first use, for rotorlib's packages (``rotorlib/__init__.py``,
``rotorlib/paper/__init__.py``): ``import rotorlib`` then costs no SciPy, pandas or matplotlib
(``tests/test_import_cost.py``)."""
import importlib


def module_getattr(package, home, namespace):
    """A module ``__getattr__`` for the package named ``package``: a name of ``home`` (name -> the submodule that
    defines it) imports its submodule on first use and is then a plain attribute (kept in ``namespace``, the
    package's globals); another public name that is a submodule (``rotorlib.units``) is imported as one; any
    other name is an AttributeError."""
    def __getattr__(name):
        sub = home.get(name)
        if sub is not None:
            value = getattr(importlib.import_module(f"{package}.{sub}"), name)
            namespace[name] = value
            return value
        if not name.startswith("_"):
            try:
                return importlib.import_module(f"{package}.{name}")
            except ModuleNotFoundError as e:
                if e.name != f"{package}.{name}":
                    raise           # the submodule exists but needs a package that is missing: say so
        raise AttributeError(f"module {package!r} has no attribute {name!r}")
    return __getattr__
