"""Heavy paper results kept in a file, so that the notebooks stay within their 20 s budget.

The stability maps of notebook 11, its stability-optimised journal-in-VE support (an optimisation of
complex-mode evaluations), the bounds-sensitivity table of notebook 14 (fourteen re-runs of the
hybrid optimiser), the robust optima and the nominal and sag-limited optima of notebook 12 (and the
commercial rotor's sag-limited Neoprene optimum of notebook 09), the
Pareto fronts of notebook 13 (40 optimisations each), the Fig. 5 Campbell surface of notebook 05
(468 modal analyses; about 2 s since :func:`rotorlib.modal.campbell_surface` splits the isotropic
system into its whirl halves, 13 s before) and the exact complex modes of Fig. 14a in notebook 11 (13
``complex_modes`` calls, about 1.3 s; kept without their mode shapes, which the figure does not use) take
minutes together. They are computed by the model, written to
``data/stored_results.json`` by :func:`refresh` (``python -m rotorlib.paper.stored``), and read back
by :func:`get` (:func:`optimum` reads a case's paper-style optimum, which the explorer's reference state
and the Pareto figure's marker use instead of a hybrid search in every process). Each entry carries a
fingerprint of the inputs it depends on (the data tables and the settings named in :data:`ENTRIES`); when
the fingerprint does not match -- a data table was edited -- :func:`get` recomputes the entry instead of
returning a stale value.
``tests/test_stored_results.py`` checks every entry against the model at its stored point (an optimum
re-evaluated and shown to be a local minimum, a stored eigenvalue shown to be one of the current model, a
front's designs re-evaluated, rows of the Campbell surface recomputed), so the file cannot drift from the
model; :func:`refresh` recomputes everything, global searches included.

Notebooks: 05_campbell.ipynb, 09_commercial_rotor.ipynb, 10_explorer.ipynb, 11_stability.ipynb,
12_design_for_service.ipynb, 13_pareto_and_area.ipynb, 14_bounds_sensitivity.ipynb
"""
import dataclasses
import hashlib
import importlib
import json
import math

import numpy as np

from .. import _filecache, checks
from ..viscoelastic import DATA_DIR

def _store_dir():
    """data/ of the checkout this module sits in (a repository or worktree), else the installed rotorlib.data."""
    from pathlib import Path
    here = Path(__file__).resolve().parents[2] / "data"
    return here if (here / "table4_vem.csv").is_file() else DATA_DIR


STORE_FILE = _store_dir() / "stored_results.json"   #: where :func:`refresh` writes and :func:`get` reads


TABLES = ("assumptions.csv", "table1_shaft_didactic.csv", "table2_disc_didactic.csv", "table3_loads_didactic.csv",
          "table4_vem.csv", "table5_shaft_commercial.csv", "table6_discs_commercial.csv",
          "table7_loads_commercial.csv")   #: the data tables the stored results depend on (their fingerprint)


def _bounds_table(case):
    from . import design
    return design.bounds_table(case)


def _robust(case, mat):
    from . import design
    return design.robust_optimum(case, mat)


def _map(case, kind):
    from . import stability_maps as sm
    return sm.stability_map(case, kind)


def _journal_ve():
    from . import stability_maps as sm
    return sm.journal_ve_stability_optimum()


def _optimum(case, mat, sag_limited):
    from . import results
    return results.optimum(case, mat, sag_limit=results.SAG_LIMIT if sag_limited else None)


def _front(case, area):
    from . import design
    return design.front(case, None, area)


def _front_check(case, area):
    from . import design
    return design.front_check(design.front(case, None, area))


def _area_for_sag(case):
    from . import design
    return design.area_for_sag_summary(case)


def _campbell_surface():
    from .figures import campbell
    return campbell._default_surface()


def _campbell_damping_modes():
    from .figures import stability
    return [dataclasses.replace(m, shapes=None) for m in stability.campbell_damping_modes()]


def _entries():
    from . import cases, design, results, stability_maps as sm
    from .figures import campbell
    out = {}
    settings = {"seed": results.SEED, "bounds_tol": design.BOUNDS_TOL, "band_step": design.BAND_STEP}
    optimum = {"seed": results.SEED, "sag_limit": results.SAG_LIMIT}
    fronts = {"seed": results.SEED, "pareto_de": repr(sorted(design.PARETO_DE.items())), "n_points": 40,
              "check_points": repr(design.FRONT_CHECK_POINTS), "sag_limit": results.SAG_LIMIT}
    for case in cases.CASES:
        for mat in design.MATERIALS:
            out[f"optimum.{case}.{mat}"] = (lambda c=case, m=mat: _optimum(c, m, False), optimum)
        out[f"optimum.{case}.sag_limited"] = (lambda c=case: _optimum(c, None, True), optimum)
    out["optimum.commercial.Neoprene.sag_limited"] = (lambda: _optimum("commercial", "Neoprene", True), optimum)
    for case, area in (("didactic", False), ("commercial", False), ("commercial", True)):
        tail = f"{case}.area" if area else case
        out[f"pareto_front.{tail}"] = (lambda c=case, a=area: _front(c, a), fronts)
        out[f"front_check.{tail}"] = (lambda c=case, a=area: _front_check(c, a), fronts)
    out["area_for_sag.commercial"] = (lambda: _area_for_sag("commercial"), fronts)
    out["campbell_surface.fig05"] = (_campbell_surface, {"seed": results.SEED, "spins_rpm": repr(
        campbell.FIG5_SPINS_RPM.tolist()), "trial_hz": repr(campbell.FIG5_TRIAL_HZ.tolist())})
    out["campbell_damping_modes.fig14a"] = (_campbell_damping_modes, {"seed": results.SEED, "spins_rpm": repr(
        campbell.FIG5_SPINS_RPM.tolist()), "max_hz": 100.0, "zeta_max": 0.9})
    for case in cases.CASES:
        out[f"bounds_table.{case}"] = (lambda c=case: _bounds_table(c), settings)
        for mat in design.MATERIALS:
            out[f"robust_optimum.{case}.{mat}"] = (lambda c=case, m=mat: _robust(c, m), settings)
        for kind in sm.SUMMARY_KINDS[case]:
            out[f"stability_map.{case}.{kind}"] = (lambda c=case, k=kind: _map(c, k), {"seed": results.SEED})
    out["journal_ve_stability_optimum"] = (_journal_ve, {"seed": results.SEED, "opt": repr(sm.OPT_SETTINGS),
                                                         "speeds": repr(sm.OPT_SPEEDS_RPM)})
    return out


def names():
    """Names of the stored entries.

    Returns
    -------
    list of str

    Examples
    --------
    >>> "bounds_table.didactic" in names()
    True

    Notebooks: 11_stability.ipynb, 14_bounds_sensitivity.ipynb
    """
    return list(_entries())


def fingerprint(name):
    """SHA-256 (hex, 16 characters) of the data tables :data:`TABLES` (next to the store) and the
    settings entry ``name`` depends on.

    Parameters
    ----------
    name : str
        One of :func:`names`.

    Returns
    -------
    str

    Examples
    --------
    >>> len(fingerprint("bounds_table.didactic"))
    16

    Notebooks: 11_stability.ipynb, 14_bounds_sensitivity.ipynb
    """
    entries = _entries()
    if name not in entries:
        checks.error(f"name must be one of the stored entries {sorted(entries)}; got {name!r}")
    h = hashlib.sha256()
    for p in sorted(p for p in _store_dir().glob("*.csv") if p.name in TABLES):
        h.update(p.name.encode())
        h.update(p.read_bytes().replace(b"\r\n", b"\n"))
    h.update(json.dumps(entries[name][1], sort_keys=True).encode())
    return h.hexdigest()[:16]


# ---------------------------------------------------------------------------------------- encoding
def _encode(v):
    if dataclasses.is_dataclass(v) and not isinstance(v, type):
        cls = type(v)
        return {"__dataclass__": f"{cls.__module__}:{cls.__qualname__}",
                "fields": {f.name: _encode(getattr(v, f.name)) for f in dataclasses.fields(v)}}
    if isinstance(v, np.ndarray) and v.dtype.kind == "c":      # complex: the real and imaginary parts, last axis
        return {"__ndarray__": _encode(np.stack([v.real, v.imag], axis=-1).tolist()), "dtype": str(v.dtype),
                "complex": True}
    if isinstance(v, np.ndarray):
        return {"__ndarray__": _encode(v.tolist()), "dtype": "object" if v.dtype.kind in "OU" else str(v.dtype)}
    if isinstance(v, (complex, np.complexfloating)):
        return {"__complex__": [_encode(float(v.real)), _encode(float(v.imag))]}
    if isinstance(v, tuple):
        return {"__tuple__": [_encode(x) for x in v]}
    if isinstance(v, list):
        return [_encode(x) for x in v]
    if isinstance(v, dict):
        return {str(k): _encode(x) for k, x in v.items()}
    if isinstance(v, (np.floating, float)):
        v = float(v)
        return v if math.isfinite(v) else {"__float__": repr(v)}
    if isinstance(v, (np.integer,)):
        return int(v)
    if isinstance(v, (np.bool_,)):
        return bool(v)
    return v


def _decode(v):
    if isinstance(v, list):
        return [_decode(x) for x in v]
    if not isinstance(v, dict):
        return v
    if "__float__" in v:
        return float(v["__float__"])
    if "__tuple__" in v:
        return tuple(_decode(x) for x in v["__tuple__"])
    if "__complex__" in v:
        return complex(*(_decode(x) for x in v["__complex__"]))
    if v.get("complex") and "__ndarray__" in v:
        a = np.array(_decode(v["__ndarray__"]), dtype=float)
        if not a.size:
            return np.zeros(0, dtype=v["dtype"])
        z = np.empty(a.shape[:-1], dtype=v["dtype"])
        z.real, z.imag = a[..., 0], a[..., 1]          # not a + 1j b: 1j * inf has a NaN real part
        return z
    if "__ndarray__" in v:
        return np.array(_decode(v["__ndarray__"]), dtype=object if v["dtype"] == "object" else v["dtype"])
    if "__dataclass__" in v:
        mod, qual = v["__dataclass__"].split(":")
        if not mod.startswith("rotorlib."):
            checks.error(f"stored results: class {v['__dataclass__']!r} is not a rotorlib class")
        cls = getattr(importlib.import_module(mod), qual)
        return cls(**{k: _decode(x) for k, x in v["fields"].items()})
    return {k: _decode(x) for k, x in v.items()}


def _read():
    try:
        return json.loads(STORE_FILE.read_text())
    except (OSError, ValueError):
        return {}


def _read_kept():
    """:func:`_read`, parsed once per content of the file (rotorlib/_filecache.py) and shared: read only (get decodes
    new objects from it)."""
    try:
        return _filecache.parsed(STORE_FILE, json.loads, "stored_results")
    except (OSError, ValueError):
        return {}


def get(name):
    """The stored value of entry ``name`` if its fingerprint matches the inputs, else computed now.

    Parameters
    ----------
    name : str
        One of :func:`names` (e.g. ``'bounds_table.didactic'``).

    Returns
    -------
    The entry's value, of the type the computing function returns (e.g. a list of dict for
    ``bounds_table.*``, a :class:`rotorlib.paper.stability_maps.StabilityMap` for
    ``stability_map.*``).

    Examples
    --------
    >>> rows = get("bounds_table.didactic")
    >>> sorted(rows[0])[:3]
    ['bound', 'max_move_pct', 'new_bound']

    Notebooks: 11_stability.ipynb, 14_bounds_sensitivity.ipynb
    """
    entries = _entries()
    if name not in entries:
        checks.error(f"name must be one of the stored entries {sorted(entries)}; got {name!r}")
    item = _read_kept().get(name)
    if item is not None and item.get("fingerprint") == fingerprint(name):
        return _decode(item["value"])
    return entries[name][0]()


def optimum(case, material_name=None):
    """The stored paper-style optimum of ``case`` (entry ``optimum.<case>.<material>``): what
    ``results.optimum(case, material_name)`` computes by the hybrid search (Eq. 37-39), read from the store
    (recomputed if its fingerprint does not match, as :func:`get` does).

    Parameters
    ----------
    case : {'didactic', 'commercial'}
    material_name : str, optional
        Sheet material (a Table 4 name); default the case's own (Butylic).

    Returns
    -------
    rotorlib.paper.results.DesignResult
        ``x`` = (h1 [m], h2 [m], m [kg]), ``fun`` = peak probe amplitude [m], ``sag_m`` [m].

    Examples
    --------
    >>> from rotorlib.paper import results
    >>> o = optimum("didactic")                      # (h1, h2, m); its peak is the live objective's there
    >>> o.x.shape, bool(abs(results.objective("didactic")(o.x) / o.fun - 1) < 1e-9)
    ((3,), True)

    Notebooks: 10_explorer.ipynb, 13_pareto_and_area.ipynb
    """
    from . import cases
    if case not in cases.CASES:
        checks.error(f"case must be one of {list(cases.CASES)}; got {case!r}")
    name = f"optimum.{case}.{material_name or cases.assumption(case, 'sheet_material')}"
    if name not in _entries():
        checks.error(f"material_name must be a Table 4 material with a stored optimum; got {material_name!r}")
    return get(name)


def compute(name):
    """Entry ``name`` computed by the model now (what :func:`refresh` stores).

    Parameters
    ----------
    name : str
        One of :func:`names`.

    Returns
    -------
    The entry's value.

    Notebooks: 11_stability.ipynb, 14_bounds_sensitivity.ipynb
    """
    entries = _entries()
    if name not in entries:
        checks.error(f"name must be one of the stored entries {sorted(entries)}; got {name!r}")
    return entries[name][0]()


def refresh(which=None, progress=True):
    """Recompute entries (default all) and write them to :data:`STORE_FILE`.

    Parameters
    ----------
    which : sequence of str, optional
        Entry names (default :func:`names`).
    progress : bool
        Show a progress bar on stderr.

    Returns
    -------
    dict
        {name: fingerprint} of the entries written.

    Notebooks: 11_stability.ipynb, 14_bounds_sensitivity.ipynb
    """
    from ..progress import progress_bar
    store = _read()
    done = {}
    for name in progress_bar(list(names() if which is None else which), progress, "stored results"):
        store[name] = {"fingerprint": fingerprint(name), "value": _encode(compute(name))}
        done[name] = store[name]["fingerprint"]
    STORE_FILE.write_text(json.dumps(store, indent=1, sort_keys=True) + "\n")
    return done


if __name__ == "__main__":  # pragma: no cover - maintenance: python -m rotorlib.paper.stored [names...]
    import sys
    print(refresh(sys.argv[1:] or None))
