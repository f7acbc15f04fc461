"""Fuzz every public entry point: a clear error or a finite, correctly shaped result -- never anything else.

Every name of ``rotorlib.__all__`` (constructors, functions and their main methods) and the public
functions and objective methods of ``rotorlib.paper`` is called with valid arguments of which one
(sometimes two) is replaced by an adversarial value of a family of rotorlib/checks.py: NaN and +-inf,
zero, negative, denormal and huge magnitudes (overflow), complex where real is meant, arrays
where scalars are meant (and scalars where arrays are), wrong shapes, empty, unsorted and
duplicated grids, text, None, booleans, foreign objects, absurd counts, corrupt CSV files --
or by a random rescaling of the valid value (which is often still valid).

The call must then either

* raise ``ValueError`` / ``TypeError`` whose message is in the house style of
  :mod:`rotorlib.checks` (``... must ...``) and names the replaced parameter, or
* return a result whose numbers are all finite and whose shape follows the arguments.

Anything else fails: a raw IndexError / KeyError / LinAlgError, a RuntimeWarning (overflow,
invalid value) or ComplexWarning on the way, a NaN or inf in the result, a wrong shape.
The calls are drawn by a seeded generator per entry point (``random.Random(entry name)``: the same calls
every run, on every machine), the first call of each entry is its valid base call, and no call is made twice.
(The draws were Hypothesis's until the fast tier's time was cut: its engine took about two thirds of the
file's time; a failing call is printed with its replaced parameters and all its arguments, so there is
nothing to shrink.) Calls that break the contract and are known are listed in KNOWN_FINDINGS: left out of
the sweep, each is run by test_known_finding as a strict xfail until the library is fixed.
``ROTORLIB_PROBE_REPORT=path.json pytest tests/test_fuzz.py`` writes the count of calls by entry
point and outcome; ``ROTORLIB_FUZZ_SCALE=10`` runs ten times as many calls.
"""
import collections
import json
import math
import os
import random
import tempfile
import warnings
from functools import lru_cache
from pathlib import Path

import numpy as np
import pytest

import rotorlib as rl
from rotorlib import journal, paper
from rotorlib.viscoelastic import DATA_DIR

OMEGA = np.array([20.0, 150.0, 600.0, 2000.0])      # a short speed grid [rad/s]
SCALE = float(os.environ.get("ROTORLIB_FUZZ_SCALE", "1"))   #: multiplies every entry's example count
N_EXAMPLES = 40
OUTCOMES = collections.Counter()                    # (entry, outcome) -> calls
HOUSE_STYLE = ("must", "needs", "is needed", "give ", "cannot")


# ====================================================================== small models (built once)
@lru_cache(maxsize=None)
def rotor():
    """0.5 m, 20 mm shaft, 100 mm disc at 0.25 m, 4 elements, nodes at 0.05 and 0.45 m (36 DOFs)."""
    return rl.Rotor([rl.ShaftSection(0.5, 0.02)], [rl.Disc(0.25, 0.1, 0.02)], n_elements=4, nodes_at=[0.05, 0.45])


MAT = rl.material_example("Butylic")


PRITZ = rl.PritzMaterial(**{**MAT.__dict__, "name": "p"}, stress_order=0.3)


def _dma():
    """A small DMA-like table from Butylic: 4 frequencies x 3 isotherms (f [Hz], T [degC], E', E'' [Pa])."""
    f = np.tile([0.1, 1.0, 10.0, 100.0], 3)
    t = np.repeat([0.0, 20.0, 40.0], 4)
    G = np.concatenate([MAT.shear_modulus(2 * np.pi * f[:4], tc + 273.15) for tc in (0.0, 20.0, 40.0)])
    return f, t, 2.8 * G.real, 2.8 * G.imag


DMA = _dma()


def _dma_summary(df):
    return df[["frequency_hz", "temperature_k", "storage_pa", "loss_pa", "isotherm"]].to_numpy()


def _fit_summary(fit):
    return fit.rms_log10, fit.parameters, fit.confidence, fit.residuals


def sheet(thickness=5e-3):
    return rl.ShearSheet(MAT, 0.01, thickness)


@lru_cache(maxsize=None)
def roller_system():
    b = rl.LinearBearing(2e7, cxx=2e3)
    return rl.RotorSystem(rotor(), [(0.05, b), (0.45, b)], [rl.Unbalance(0.25, 1e-5)])


@lru_cache(maxsize=None)
def ve_system():
    s = rl.support_example("ve")
    return rl.RotorSystem(rotor(), [(0.05, s), (0.45, s)], [rl.Unbalance(0.25, 1e-5)])


def _time_shape(q, kw):
    assert q.shape == (len(np.atleast_1d(kw["t"])), 2), q.shape


@lru_cache(maxsize=None)
def _time_run():
    return rl.time_response(roller_system(), np.linspace(0.0, 0.01, 4), 300.0, 0.25, rtol=1e-4)


@lru_cache(maxsize=None)
def lowrank():
    return rl.LowRankGEP(ve_system(), OMEGA, probe=0.25)


@lru_cache(maxsize=None)
def _complex_modes():
    return rl.complex_modes(ve_system(), 100.0, 300.0)


@lru_cache(maxsize=None)
def objective():
    return paper.SupportObjective("didactic", omega=paper.speed_grid("didactic", 40))


def _write(name, text):
    p = Path(tempfile.mkdtemp(prefix="rotorlib-fuzz-")) / name
    p.write_text(text)
    return str(p)


GOOD_TABLE = (DATA_DIR / "table4_vem.csv").read_text()
HEADER = GOOD_TABLE.splitlines()[0]
ROWS = GOOD_TABLE.splitlines()[1:]
CORRUPT_TABLES = [
    _write("header_only.csv", HEADER + "\n"),
    _write("duplicated.csv", "\n".join([HEADER, ROWS[0], ROWS[1], ROWS[1]]) + "\n"),
    _write("missing_column.csv", "\n".join(",".join(r.split(",")[:3]) for r in [HEADER] + ROWS) + "\n"),
    _write("nan.csv", "\n".join([HEADER, ROWS[0].replace("5.32", "nan"), ROWS[1]]) + "\n"),
    _write("text.csv", "\n".join([HEADER, ROWS[0].replace("5.32", "five"), ROWS[1]]) + "\n"),
    _write("empty.csv", ""),
    _write("garbage.csv", "\x00\x01\x02 not a table ,,,\n\"unterminated"),
    _write("negative.csv", "\n".join([HEADER, ROWS[0].replace("5.32", "-5.32")]) + "\n"),
    str(Path(tempfile.gettempdir()) / "rotorlib-no-such-file.csv"),
    tempfile.gettempdir(),                                       # a directory
]


# ====================================================================== adversarial values
def mutations(v):
    """Adversarial replacements (family, value) for a valid argument value ``v`` (a fresh list each call)."""
    nan, inf = math.nan, math.inf
    T, N, O, Z, C, A, S, E, U, K, W = ("wrong type", "NaN/inf", "overflow/underflow", "zero/negative",  # noqa: E741
                                       "complex for real", "array for scalar", "wrong shape", "empty",
                                       "unsorted/duplicated", "absurd count", "near-valid")
    typ = [(T, None), (T, "1.0"), (T, True), (T, object())]
    if v is None:
        return [(Z, 0.0), (Z, -1.0), (N, nan), (T, "x"), (A, [1.0]), (E, []), (O, 1e300), (C, 1j), (T, object())]
    if isinstance(v, (bool, np.bool_)):
        return [(T, None), (T, 0), (T, 1), (T, "True"), (T, 2.5), (A, [True])]
    if isinstance(v, str):
        return ([(T, ""), (T, "nonsense"), (T, v.upper()), (T, 1.0), (T, None), (A, [v]), (T, b"x")] +
                [("corrupt CSV", c) for c in (CORRUPT_TABLES if v.endswith(".csv") else [])])
    if isinstance(v, (int, np.integer)):
        return [(Z, 0), (Z, -1), (Z, -10 ** 6), (K, 10 ** 7), (K, 10 ** 20), (K, 1e20), (T, 2.5), (N, nan), (N, inf),
                (K, 10 ** 400), (C, v + 1j), (A, [v, v]), (A, np.array([v])), (W, np.int64(v)), (W, float(v)),
                (T, "3"), (T, None), (T, True), (T, object())]
    if isinstance(v, (float, np.floating)):
        a = abs(float(v)) or 1.0
        return [(N, nan), (N, inf), (N, -inf), (Z, 0.0), (Z, -0.0), (Z, -a), (Z, -1.0), (O, 1e-300), (O, 5e-324),
                (O, 1e300), (O, 1.7e308), (O, 1e20), (O, -1e20), (O, 10 ** 400), (C, complex(v, a)),
                (C, np.complex128(v + 1e-3j * a)), (A, [v, v]), (A, np.array([v])), (A, [[v]]), (E, []),
                (W, np.float32(v)), (W, v * (1 + 1e-12))] + typ
    if isinstance(v, complex):
        return [(N, complex(nan, 0)), (N, complex(inf, 0)), (Z, 0j), (Z, -v), (O, 1e300 + 1e300j), (W, v.real),
                (A, [v, v]), (T, "1j"), (T, None)]
    if isinstance(v, (np.ndarray, list, tuple)) and np.asarray(v).dtype.kind in "iufc" and np.asarray(v).size:
        arr = np.array(v, dtype=float if np.asarray(v).dtype.kind != "c" else complex)
        flat = arr.ravel()
        with_nan = arr.copy()
        with_nan.flat[0] = nan
        return [(U, flat[::-1].reshape(arr.shape).copy()), (U, np.concatenate([flat, flat[-1:]])), (E, np.array([])),
                (S, arr[None]), (N, with_nan), (Z, -arr), (O, arr * 1e300), (O, arr * 1e-300), (C, arr + 1j),
                (W, arr.tolist()), ("scalar for array", flat[0]), (Z, np.zeros_like(arr)), (T, arr.astype(object)),
                (S, np.tile(flat, 3)), (S, flat[:1]), (S, flat.reshape(-1, 1)), (T, "abc"), (T, None), (T, [["a"]])]
    # an object (system, support, material, callable, list of objects)
    return [(T, None), (T, "x"), (T, 1.0), (E, []), (T, [None]), (T, object()), (S, (1, 2)), (T, np.zeros(3))]


def _key(v):
    """A hashable key of an argument value: equal keys, the same value (objects other than numbers, strings and
    arrays by their type: the replacements of :func:`mutations` are None, object(), a list of None, ...)."""
    if isinstance(v, np.ndarray):
        return ("array", v.dtype.str, v.shape, repr(v.tolist()) if v.dtype.kind == "O" else v.tobytes())
    if isinstance(v, (list, tuple)):
        return (type(v).__name__, tuple(_key(x) for x in v))
    if v is None or isinstance(v, (bool, int, float, complex, str, bytes, np.generic)):
        return (type(v).__name__, repr(v))
    return (type(v).__name__,)


def calls(entry, n):
    """``n`` distinct calls of ``entry``: (replaced parameter names, keyword arguments, family of the replacement).

    The first is the valid base call; each other replaces one parameter (four in five) or two by a value drawn
    from :func:`mutations` of its valid value or, for a float half the time, by a random rescaling
    (x 10^U(-8, 8), a third of them negated). Deterministic: ``random.Random(entry.name)``.

    The replacements of a parameter are listed once per call of this function and a draw picks one by index; a call
    that is kept gets fresh copies (a new :func:`mutations` list), so no two calls share a mutable argument. (A new
    list for every draw, most of them duplicates that are dropped, took ~0.3 s of the sweep's set-up; the calls are
    the same, draw for draw.)
    """
    rng = random.Random(entry.name)
    names = sorted(entry.base)
    out, seen = [((), dict(entry.base), "valid")], {()}
    if not names:
        return out
    options = {}                                  # parameter -> its replacements, listed once (for the draws)
    for _ in range(20 * n):                       # distinct draws; a small entry may have fewer than n
        if len(out) >= n:
            break
        kw, replaced, families, picked = dict(entry.base), [], [], {}
        for _ in range(1 if rng.randrange(5) else 2):
            p = rng.choice(names)
            v = entry.base[p]
            if isinstance(v, (float, np.floating)) and not isinstance(v, bool) and rng.random() < 0.5:
                e, sign = rng.uniform(-8.0, 8.0), rng.choice([1.0, 1.0, -1.0])
                kw[p] = float(v) * 10.0 ** e * sign
                families.append("rescaled")
                picked.pop(p, None)
            else:
                if p not in options:
                    options[p] = mutations(v)
                i = rng.randrange(len(options[p]))
                family, kw[p] = options[p][i]
                families.append(family)
                picked[p] = i
            replaced.append(p)
        key = tuple(sorted((p, _key(kw[p])) for p in set(replaced)))
        if key in seen:
            continue
        seen.add(key)
        for p, i in picked.items():               # the kept call's own copies
            kw[p] = mutations(entry.base[p])[i][1]
        out.append((tuple(replaced), kw, families[0] if len(families) == 1 else "two replaced at once"))
    return out


# ====================================================================== the oracle
def _finite(obj, allow_nan=False, allow_inf=False, depth=0, seen=None):
    """(True, '') if every number reachable in obj (arrays, tuples, dicts, dataclass/object fields) is finite."""
    seen = set() if seen is None else seen
    if id(obj) in seen or depth > 4:
        return True, ""
    seen.add(id(obj))
    if obj is None or isinstance(obj, (str, bytes, bool, np.bool_)) or callable(obj) and not hasattr(obj, "__dict__"):
        return True, ""
    if isinstance(obj, (int, float, complex, np.number, np.ndarray)):
        a = np.asarray(obj)
        if a.dtype.kind not in "iufc":
            return True, ""
        bad = ~np.isfinite(a)
        if allow_nan:
            bad &= ~np.isnan(a)
        if allow_inf:
            bad &= ~np.isinf(a)
        return (not bad.any(), f"non-finite value in an array of shape {a.shape}")
    if isinstance(obj, dict):
        items = list(obj.values())
    elif isinstance(obj, (list, tuple)):
        items = list(obj)
    elif hasattr(obj, "__dict__"):
        items = [v for k, v in vars(obj).items() if not k.startswith("__")]
    else:
        return True, ""
    for it in items:
        ok, why = _finite(it, allow_nan, allow_inf, depth + 1, seen)
        if not ok:
            return ok, why
    return True, ""


def _n(omega):
    return int(np.atleast_1d(np.asarray(omega)).size)


class Entry:
    """A public entry point: ``fn(**base)`` is a valid call; ``shape(result, kw)`` asserts the result's shape."""

    def __init__(self, name, fn, base=None, shape=None, aliases=None, allow_nan=False, allow_inf=False,
                 examples=N_EXAMPLES):
        self.name, self.fn, self.base = name, fn, dict(base or {})
        self.shape, self.aliases = shape, dict(aliases or {})
        self.allow_nan, self.allow_inf, self.examples = allow_nan, allow_inf, examples

    def __repr__(self):
        return self.name


def run(entry, replaced, kw, family="valid"):
    with warnings.catch_warnings():
        warnings.simplefilter("error", RuntimeWarning)
        warnings.simplefilter("error", np.exceptions.ComplexWarning)
        warnings.simplefilter("ignore", UserWarning)         # e.g. the short journal bearing's L/D > 1 note
        try:
            res = entry.fn(**kw)
            if callable(res) and not isinstance(res, type) and hasattr(res, "__code__"):
                res = res(paper_x())                          # sag_penalty returns g(x)
        except (ValueError, TypeError) as exc:
            msg = str(exc)
            names = [n for p in replaced for n in entry.aliases.get(p, [p])]
            clear = (any(w in msg for w in HOUSE_STYLE) and "np.float64(" not in msg
                     and (not replaced or any(n in msg for n in names)))
            OUTCOMES[(entry.name, family, "clear error" if clear else "unclear error")] += 1
            assert clear, f"{entry.name}({replaced} replaced): unclear {type(exc).__name__}: {msg}"
            return
        except Exception as exc:   # noqa: BLE001 - anything else is a finding
            OUTCOMES[(entry.name, family, f"raw {type(exc).__name__}")] += 1
            raise AssertionError(f"{entry.name}({replaced} replaced): raw {type(exc).__name__}: {exc}") from exc
    ok, why = _finite(res, entry.allow_nan, entry.allow_inf)
    if not ok:
        OUTCOMES[(entry.name, family, "non-finite result")] += 1
        raise AssertionError(f"{entry.name}({replaced} replaced -> {kw}): {why}")
    if entry.shape is not None:
        try:
            entry.shape(res, kw)
        except AssertionError:
            OUTCOMES[(entry.name, family, "wrong shape")] += 1
            raise
    OUTCOMES[(entry.name, family, "finite result")] += 1


def paper_x():
    return np.array([5e-3, 5e-3, 5.0])


# ====================================================================== the entry points
def _shape(expected):
    def check(res, kw):
        got = np.shape(res)
        want = expected(kw)
        assert got == want, f"shape {got}, expected {want}"
    return check


def _q_shape(n_out):
    def check(res, kw):
        assert res.q.shape == (_n(kw["omega"]), n_out(kw)), res.q.shape
        assert res.omega.shape == (_n(kw["omega"]),)
    return check


def _outs(system):
    return lambda kw: 2 if kw.get("probe") is not None and kw.get("dofs") is None else (
        _n(kw["dofs"]) if kw.get("dofs") is not None else system.n)


def _quadratic(x):
    """A user objective; it may overflow to inf on huge bounds (the optimiser must then say so)."""
    with np.errstate(all="ignore"):
        return float(np.sum((x - 0.3) ** 2))


class _IsotropicUserSpring(rl.Spring):
    """A user spring with only the two required methods and isotropic = True (Spring's default scalar())."""

    isotropic = True

    def dynamic(self, omega, spin=None):
        w = rl.checks.speeds("omega", omega)
        return (1e6 + 1j * w)[:, None, None] * np.eye(2)

    def static(self):
        return 1e6 * np.eye(2)


def _dyn(obj, omega=OMEGA):
    """A constructed spring or support, evaluated on the short grid (the result must be finite)."""
    f = getattr(obj, "dynamic_stiffness", None) or obj.dynamic
    k = f(omega)
    assert k.shape == (len(omega), 2, 2)
    return obj, k


ENTRIES = [
    # ---------------------------------------------------------------- materials, rotor model
    Entry("ShaftSection", lambda **kw: rl.ShaftSection(**kw),
          dict(length=0.5, outer_diameter=0.02, inner_diameter=0.005, E=2.1e11, poisson=0.3, density=7850.0)),
    Entry("ShaftSection(material)", lambda material, **kw: rl.ShaftSection(0.5, 0.02, material=material),
          dict(material=rl.STEEL)),
    Entry("Material", lambda **kw: rl.Material(**kw), dict(E=7e10, density=2700.0, poisson=0.33, name="alu")),
    Entry("Material(G)", lambda **kw: rl.Material(**kw), dict(E=7e10, density=2700.0, G=2.6e10)),
    Entry("Material.steel", lambda: rl.Material.steel()),
    Entry("Disc", lambda **kw: rl.Disc(**kw),
          dict(position=0.25, outer_diameter=0.1, thickness=0.02, density=7850.0, inner_diameter=0.01)),
    Entry("Rotor", lambda length, diameter, disc_position, n_elements, nodes_at, shear_points:
          rl.Rotor([rl.ShaftSection(length, diameter)], [rl.Disc(disc_position, 0.1, 0.02)], n_elements=n_elements,
                   nodes_at=nodes_at, shear_points=shear_points),
          dict(length=0.5, diameter=0.02, disc_position=0.25, n_elements=4, nodes_at=[0.05, 0.45], shear_points=2),
          aliases=dict(diameter=["outer_diameter"], disc_position=["disc position", "position"],
                       length=["length", "on the shaft"]),
          shape=lambda r, kw: r.M.shape == r.K.shape == (r.n_dof, r.n_dof) or pytest.fail("M, K shapes")),
    Entry("Rotor(element_ends)", lambda element_ends, sections, discs: rl.Rotor(sections, discs,
                                                                                  element_ends=element_ends),
          dict(element_ends=np.linspace(0.0, 0.5, 5), sections=[rl.ShaftSection(0.5, 0.02)],
               discs=[rl.Disc(0.25, 0.1, 0.02)]),
          aliases=dict(discs=["discs", "disc position"])),
    Entry("Rotor.node_at", lambda y: rotor().node_at(y), dict(y=0.25), aliases=dict(y=["position"])),
    Entry("Rotor.has_node_at", lambda y: rotor().has_node_at(y), dict(y=0.3), aliases=dict(y=["position"])),
    Entry("Rotor.dof", lambda node, direction: rotor().dof(node, direction), dict(node=3, direction="w")),
    Entry("Rotor.with_nodes_at", lambda positions: rotor().with_nodes_at(positions), dict(positions=[0.1, 0.33])),
    Entry("Rotor.gravity_load", lambda g: rotor().gravity_load(g), dict(g=9.81),
          shape=_shape(lambda kw: (rotor().n_dof,))),
    Entry("Unbalance", lambda **kw: rl.Unbalance(**kw), dict(position=0.25, magnitude=1e-5, phase=0.3)),
    Entry("RotorSystem", lambda support_position, unbalance_position, magnitude, probes, add_nodes:
          rl.RotorSystem(rotor(), [(support_position, rl.LinearBearing(1e7)), (0.45, rl.LinearBearing(1e7))],
                         [rl.Unbalance(unbalance_position, magnitude)], probes=probes, add_nodes=add_nodes),
          dict(support_position=0.05, unbalance_position=0.2, magnitude=1e-5, probes=[0.3], add_nodes=True),
          aliases=dict(support_position=["support position", "supports"],
                       unbalance_position=["position"], probes=["probe", "probes"])),
    Entry("RotorSystem(objects)", lambda rotor_, supports, unbalances: rl.RotorSystem(rotor_, supports, unbalances),
          dict(rotor_=rotor(), supports=[(0.05, rl.LinearBearing(1e7))], unbalances=[rl.Unbalance(0.25, 1e-5)]),
          aliases=dict(rotor_=["rotor"])),
    Entry("rotor_example", lambda: rl.rotor_example()),
    Entry("RotorSystem.unbalance_force", lambda omega: ve_system().unbalance_force(omega), dict(omega=OMEGA),
          shape=_shape(lambda kw: (_n(kw["omega"]), ve_system().n))),
    Entry("RotorSystem.applied_force_magnitude", lambda omega: ve_system().applied_force_magnitude(omega),
          dict(omega=OMEGA), shape=_shape(lambda kw: (_n(kw["omega"]),))),
    Entry("RotorSystem.k_eq_matrix", lambda omega, spin: ve_system().k_eq_matrix(omega, spin),
          dict(omega=OMEGA, spin=100.0), shape=_shape(lambda kw: (_n(kw["omega"]), ve_system().n, ve_system().n))),
    Entry("RotorSystem.composed_matrices", lambda omega, spin: ve_system().composed_matrices(omega, spin)[2],
          dict(omega=OMEGA, spin=100.0),
          shape=_shape(lambda kw: (_n(kw["omega"]), ve_system().n_composed, ve_system().n_composed))),
    Entry("RotorSystem.support_stiffness_blocks", lambda omega: ve_system().support_stiffness_blocks(omega),
          dict(omega=OMEGA), shape=_shape(lambda kw: (_n(kw["omega"]), 2, 2, 2))),
    Entry("RotorSystem.probe_dofs", lambda position: ve_system().probe_dofs(position), dict(position=0.25),
          shape=_shape(lambda kw: (2,))),
    Entry("RotorSystem.weight_shares", lambda g: roller_system().weight_shares(g), dict(g=9.81),
          shape=_shape(lambda kw: (2,))),
    Entry("RotorSystem.static_sag", lambda g: ve_system().static_sag(g), dict(g=9.81),
          shape=_shape(lambda kw: (2,))),
    # ---------------------------------------------------------------- springs and supports
    Entry("LinearSpring", lambda **kw: _dyn(rl.LinearSpring(**kw)),
          dict(kxx=1e7, kzz=2e7, kxz=1e5, kzx=-1e5, cxx=100.0, czz=200.0, cxz=1.0, czx=-1.0)),
    Entry("LinearSpring.dynamic", lambda omega: rl.LinearSpring(1e7, cxx=10.0).dynamic(omega), dict(omega=OMEGA),
          shape=_shape(lambda kw: (_n(kw["omega"]), 2, 2))),
    Entry("LinearSpring.scalar", lambda omega: rl.LinearSpring(1e7, cxx=10.0).scalar(omega), dict(omega=OMEGA)),
    Entry("LinearBearing", lambda **kw: _dyn(rl.LinearBearing(**kw)), dict(kxx=1e7, kzz=3e7, cxx=10.0, czz=20.0)),
    Entry("Spring.scalar", lambda omega: _IsotropicUserSpring().scalar(omega), dict(omega=OMEGA),
          shape=_shape(lambda kw: (_n(kw["omega"]),))),
    Entry("TimoshenkoElement", lambda shear_points, length: rl.TimoshenkoElement(shear_points).matrices(
        length, rl.ShaftSection(length, 0.02))[1], dict(shear_points=2, length=0.1), shape=_shape(lambda kw: (12, 12))),
    Entry("ShaftElement", lambda n_elements: rl.Rotor([rl.ShaftSection(0.5, 0.02)], n_elements=n_elements,
                                                     element=rl.TimoshenkoElement(3)).K, dict(n_elements=3)),
    Entry("LossFactorSpring", lambda **kw: _dyn(rl.LossFactorSpring(**kw)), dict(kxx=1e6, eta=0.2, kzz=2e6)),
    Entry("LossFactorSpring.laplace", lambda s: rl.LossFactorSpring(1e6, 0.2).laplace(s),
          dict(s=np.array([1j, -2.0 + 30j]))),
    Entry("LossFactorBearing", lambda **kw: _dyn(rl.LossFactorBearing(**kw)), dict(kxx=1e6, eta=0.2)),
    Entry("ShearSheet", lambda material, **kw: _dyn(rl.ShearSheet(material, **kw)),
          dict(material=MAT, area=0.01, thickness=5e-3, temperature=300.0), aliases=dict(temperature=["T"])),
    Entry("FractionalMaterial", lambda **kw: rl.FractionalMaterial(**kw).shear_modulus(OMEGA, 298.15),
          dict(name="m", G0=MAT.G0, G1=MAT.G1, b1=MAT.b1, beta=MAT.beta, phi1=MAT.phi1, phi2=MAT.phi2, T0=MAT.T0,
               T_valid=(253.15, 353.15))),
    Entry("FractionalMaterial.shear_modulus", lambda omega, T: MAT.shear_modulus(omega, T),
          dict(omega=OMEGA, T=298.15), shape=_shape(lambda kw: np.shape(kw["omega"]))),
    Entry("FractionalMaterial.loss_factor", lambda omega, T: MAT.loss_factor(omega, T), dict(omega=OMEGA, T=298.15)),
    Entry("FractionalMaterial.storage_modulus", lambda omega, T: MAT.storage_modulus(omega, T),
          dict(omega=OMEGA, T=298.15)),
    # alpha > 1.8e308 near the WLF pole is inf by IEEE rounding (documented; log10_shift_factor stays finite)
    Entry("FractionalMaterial.shift_factor", lambda T: MAT.shift_factor(T), dict(T=298.15), allow_inf=True),
    Entry("FractionalMaterial.log10_shift_factor", lambda T: MAT.log10_shift_factor(T), dict(T=298.15)),
    Entry("FractionalMaterial.reduced_frequency", lambda omega, T: MAT.reduced_frequency(omega, T),
          dict(omega=OMEGA, T=298.15), allow_inf=True),
    Entry("FractionalMaterial.check_service_temperature", lambda T: MAT.check_service_temperature(T), dict(T=300.0)),
    Entry("PritzMaterial", lambda **kw: rl.PritzMaterial(**kw).shear_modulus(OMEGA, 298.15),
          dict(name="p", G0=MAT.G0, G1=MAT.G1, b1=MAT.b1, beta=MAT.beta, phi1=MAT.phi1, phi2=MAT.phi2, T0=MAT.T0,
               stress_order=0.3),
          # a tiny beta refuses stress_order = 0.3 > beta: "stress_order [-] must be in (0.0, beta]" (the pair's rule)
          aliases=dict(beta=["beta", "stress_order"])),
    Entry("PritzMaterial.shear_modulus_laplace", lambda s, T: PRITZ.shear_modulus_laplace(s, T),
          dict(s=np.array([1.0 + 10.0j, -5.0 + 300.0j]), T=298.15)),
    Entry("read_dma_csv", lambda path, temperature_tolerance: _dma_summary(rl.read_dma_csv(
          path, temperature_tolerance=temperature_tolerance)),
          dict(path=str(rl.dma.example_path()), temperature_tolerance=2.0), examples=20),
    Entry("fit_fractional_material", lambda frequency_hz, temperature_c, storage_pa, loss_pa, poisson, model:
          _fit_summary(rl.fit_fractional_material(frequency_hz, temperature_c, storage_pa, loss_pa, modulus="tensile",
                                                  poisson=poisson, model=model)),
          dict(frequency_hz=DMA[0], temperature_c=DMA[1], storage_pa=DMA[2], loss_pa=DMA[3], poisson=0.4,
               model="four"), examples=15),
    Entry("MaterialFit.summary", lambda T_ref_c: rl.fit_fractional_material(*DMA, T_ref_c=T_ref_c).summary(),
          dict(T_ref_c=10.0), examples=8),
    Entry("load_table4", lambda path: rl.load_table4(path), dict(path=str(DATA_DIR / "table4_vem.csv"))),
    Entry("material_example", lambda name: rl.material_example(name), dict(name="Neoprene")),
    Entry("support_example", lambda kind: rl.support_example(kind), dict(kind="sleeve")),
    Entry("ChainSupport", lambda springs, masses, name: _dyn(rl.ChainSupport(springs, masses, name)),
          dict(springs=[rl.LinearSpring(2e7), sheet()], masses=[1.0], name="chain")),
    Entry("ChainSupport.dynamic_stiffness", lambda omega, spin: rl.support_example("ve").dynamic_stiffness(omega, spin),
          dict(omega=OMEGA, spin=100.0), shape=_shape(lambda kw: (_n(kw["omega"]), 2, 2))),
    Entry("ChainSupport.internal_motion", lambda omega, q_node: rl.support_example("ve").internal_motion(omega, q_node),
          dict(omega=OMEGA, q_node=np.ones((4, 2)) * (1 + 1j)), shape=_shape(lambda kw: (_n(kw["omega"]), 2, 2)),
          aliases=dict(omega=["omega", "q_node"])),
    Entry("ChainSupport.frame_force", lambda omega, q_node: rl.support_example("ve").frame_force(omega, q_node),
          dict(omega=OMEGA, q_node=np.ones((4, 2)) * (1 + 1j)), shape=_shape(lambda kw: (_n(kw["omega"]), 2)),
          aliases=dict(omega=["omega", "q_node"])),
    Entry("ChainSupport.kc", lambda spin: rl.LinearBearing(1e7, cxx=1.0).kc(spin), dict(spin=10.0)),
    Entry("SleeveBearing", lambda bearing, shell_mass, sheet_: _dyn(rl.SleeveBearing(bearing, shell_mass, sheet_)),
          dict(bearing=rl.LinearSpring(2e7), shell_mass=1.0, sheet_=sheet()), aliases=dict(sheet_=["sheet"])),
    Entry("VESupport", lambda bearing, shell_mass, sheet1, tuning_mass, sheet2:
          _dyn(rl.VESupport(bearing, shell_mass, sheet1, tuning_mass, sheet2)),
          dict(bearing=rl.LinearSpring(2e7, cxx=2e3), shell_mass=1.0, sheet1=sheet(), tuning_mass=5.0,
               sheet2=sheet(2e-3))),
    Entry("VESupport.k_eq_eq10", lambda omega: rl.support_example("ve").k_eq_eq10(omega), dict(omega=OMEGA),
          shape=_shape(lambda kw: (_n(kw["omega"]),))),
    Entry("gep_stiffness", lambda **kw: rl.gep_stiffness(**kw),
          dict(kb=2e7 + 1e5j, k1=1e6 + 2e5j, k2=1e6 + 3e5j, m_bs=1.0, m=5.0, omega=OMEGA),
          shape=_shape(lambda kw: np.broadcast_shapes(*(np.shape(kw[k]) for k in ("kb", "k1", "k2", "omega"))))),
    Entry("JournalBearing", lambda **kw: _dyn(rl.JournalBearing(**kw), omega=np.array([100.0, 300.0])),
          dict(load=500.0, diameter=0.1, length=0.03, clearance=1e-4, viscosity=0.1)),
    Entry("JournalSpring.state", lambda spin: rl.JournalSpring(500.0, 0.1, 0.03, 1e-4, 0.1).state(spin),
          dict(spin=157.0)),
    Entry("short_bearing", lambda **kw: journal.short_bearing(**kw),
          dict(load=525.0, spin=157.0, diameter=0.1, length=0.03, clearance=1e-4, viscosity=0.1)),
    # ---------------------------------------------------------------- analyses
    Entry("modal_analysis", lambda system, spin, n_modes, min_frequency:
          rl.modal_analysis(system, spin, n_modes=n_modes, min_frequency=min_frequency),
          dict(system=roller_system(), spin=100.0, n_modes=4, min_frequency=1e-3),
          shape=lambda m, kw: m.shapes.shape[1] == len(m.eigenvalues) == len(m.whirl) or pytest.fail("modes")),
    Entry("modal_analysis(trial)", lambda spin, trial_omega: rl.modal_analysis(ve_system(), spin, trial_omega, 4),
          dict(spin=100.0, trial_omega=300.0), examples=20),
    Entry("campbell", lambda system, spins, n_modes: rl.campbell(system, spins, n_modes=n_modes),
          dict(system=roller_system(), spins=np.array([0.0, 200.0, 500.0]), n_modes=3), allow_nan=True, examples=20,
          shape=lambda r, kw: r[0].shape == (_n(kw["spins"]), kw["n_modes"]) or pytest.fail(f"{r[0].shape}")),
    Entry("auxiliary_campbell", lambda spin, trial_omegas, n_modes:
          rl.auxiliary_campbell(ve_system(), spin, trial_omegas, n_modes), allow_nan=True,
          base=dict(spin=50.0, trial_omegas=np.array([100.0, 400.0, 900.0]), n_modes=3), examples=15,
          shape=_shape(lambda kw: (_n(kw["trial_omegas"]), kw["n_modes"]))),
    Entry("crossings", lambda trial_omegas, aux: rl.crossings(trial_omegas, aux),
          dict(trial_omegas=np.array([100.0, 200.0, 300.0, 400.0]),
               aux=np.array([[150.0, 500.0], [180.0, 420.0], [220.0, 380.0], [260.0, 350.0]])),
          aliases=dict(trial_omegas=["trial_omegas", "n_trial"])),
    Entry("natural_frequencies_fd", lambda spin, max_frequency, n_modes, n_trial:
          rl.natural_frequencies_fd(ve_system(), spin, max_frequency, n_modes, n_trial),
          dict(spin=0.0, max_frequency=3000.0, n_modes=3, n_trial=5), examples=6),
    Entry("time_response", lambda t, spin, probe, q0, rtol: rl.time_response(roller_system(), t, spin, probe, q0=q0,
                                                                             rtol=rtol).q,
          dict(t=np.linspace(0.0, 0.01, 4), spin=300.0, probe=0.25, q0="steady", rtol=1e-4), examples=12,
          shape=_time_shape),
    Entry("TimeResponse.state", lambda i: _time_run().state(i), dict(i=2), examples=10),
    Entry("response_direct", lambda system, omega, probe, dofs: rl.response_direct(system, omega, probe, dofs),
          dict(system=ve_system(), omega=OMEGA, probe=0.25, dofs=None),
          shape=_q_shape(_outs(ve_system())), aliases=dict(probe=["probe position"])),
    Entry("response_modal_dof", lambda omega, probe: rl.response_modal_dof(ve_system(), omega, probe),
          dict(omega=OMEGA, probe=0.25), shape=_q_shape(lambda kw: 2), aliases=dict(probe=["probe position"]),
          examples=20),
    Entry("response_gep_modal", lambda omega, probe, n_modes, max_frequency, reference_stiffness, residual:
          rl.response_gep_modal(ve_system(), omega, probe, n_modes=n_modes, max_frequency=max_frequency,
                                reference_stiffness=reference_stiffness, residual=residual),
          dict(omega=OMEGA, probe=0.25, n_modes=12, max_frequency=None, reference_stiffness=1e7 + 2e6j,
               residual=True), shape=_q_shape(lambda kw: 2 if kw.get("probe") is not None else ve_system().n),
          aliases=dict(probe=["probe position"])),
    Entry("LowRankGEP", lambda omega, probe, reference_stiffness:
          rl.LowRankGEP(ve_system(), omega, probe, reference_stiffness=reference_stiffness).response(),
          dict(omega=OMEGA, probe=0.25, reference_stiffness=1e7 + 2e6j), shape=_q_shape(_outs(ve_system())),
          aliases=dict(probe=["probe position"])),
    Entry("LowRankGEP.solve_isotropic", lambda k: lowrank().solve_isotropic(k),
          dict(k=np.full((4, 2), 1e7 + 1e6j)), shape=lambda r, kw: r[0].shape == (4, 2) or pytest.fail("q")),
    Entry("LowRankGEP.solve_blocks", lambda S: lowrank().solve_blocks(S),
          dict(S=np.tile(np.eye(2) * (1e7 + 1e6j), (4, 2, 1, 1)))),
    Entry("LowRankGEP.peak_isotropic", lambda k: lowrank().peak_isotropic(k), dict(k=np.full((4, 2), 1e7 + 1e6j))),
    Entry("LowRankGEP.forward_two_supports", lambda s0, s1: lowrank().forward_two_supports(s0, s1),
          dict(s0=np.full(4, 1e6 + 1e5j), s1=np.full(4, 2e6 + 1e5j))),
    Entry("PrimarySystem", lambda reference_stiffness: rl.PrimarySystem(ve_system(), reference_stiffness).modes(),
          dict(reference_stiffness=1e7 + 2e6j)),
    Entry("transmissibility", lambda system, omega, q_rotor, direction:
          rl.transmissibility(system, omega, q_rotor, direction),
          dict(system=ve_system(), omega=OMEGA, q_rotor=np.full((4, 4), 1e-6 + 1e-7j), direction="z"),
          shape=_shape(lambda kw: (_n(kw["omega"]), 2)),
          aliases=dict(system=["system", "unbalance"], omega=["omega", "q_rotor"])),
    Entry("hybrid_minimize", lambda bounds, seed, popsize, maxiter, tol, local_maxfev:
          rl.hybrid_minimize(_quadratic, bounds, seed=seed, popsize=popsize,
                             maxiter=maxiter, tol=tol, local_maxfev=local_maxfev),
          dict(bounds=[(0.0, 1.0), (-1.0, 2.0)], seed=1, popsize=5, maxiter=20, tol=1e-3, local_maxfev=50),
          aliases=dict(bounds=["bounds"]), examples=20),
    Entry("hybrid_minimize(fun)", lambda fun: rl.hybrid_minimize(fun, [(0.0, 1.0)], popsize=3, maxiter=3,
                                                                   local_maxfev=10),
          dict(fun=lambda x: float(x[0] ** 2))),
    Entry("complex_modes", lambda system, spin, f_max_hz, zeta_max, f_min_hz:
          rl.complex_modes(system, spin, f_max_hz, zeta_max, f_min_hz),
          dict(system=ve_system(), spin=100.0, f_max_hz=300.0, zeta_max=0.5, f_min_hz=1.0), examples=25,
          aliases=dict(f_min_hz=["f_min_hz", "f_max_hz"], f_max_hz=["f_max_hz", "f_min_hz"])),
    Entry("energy_balance", lambda system, modes: rl.energy_balance(system, modes),
          dict(system=ve_system(), modes=_complex_modes())),
    Entry("orbit", lambda u, w: rl.orbit(u, w), dict(u=np.array([1e-5j, 2e-6 + 1e-6j]), w=np.array([1e-5, 3e-6])),
          shape=lambda o, kw: o.semi_major.shape == np.shape(kw["u"]) or pytest.fail("orbit shape")),
    Entry("orbit_points", lambda u, w, n_points: rl.orbit_points(u, w, n_points),
          dict(u=1e-5j, w=2e-5 + 0j, n_points=16)),
    # ---------------------------------------------------------------- the paper's cases and objectives
    Entry("paper.assumption", lambda case, item: paper.assumption(case, item),
          dict(case="didactic", item="probe_position")),
    Entry("paper.design_bounds", lambda case: paper.design_bounds(case), dict(case="commercial")),
    Entry("paper.probe", lambda case: paper.probe(case), dict(case="didactic")),
    Entry("paper.rotor", lambda case: paper.rotor(case), dict(case="didactic")),
    Entry("paper.speed_grid", lambda case, n_speeds: paper.speed_grid(case, n_speeds),
          dict(case="didactic", n_speeds=100), shape=_shape(lambda kw: (kw["n_speeds"] or 1000,))),
    Entry("paper.support_positions", lambda case: paper.support_positions(case), dict(case="commercial")),
    Entry("paper.unbalances", lambda case: paper.unbalances(case), dict(case="commercial")),
    Entry("paper.system", lambda case, kind, design, temperature_K: paper.system(case, kind, design, temperature_K),
          dict(case="didactic", kind="ve", design=(5e-3, 4e-3, 6.0), temperature_K=300.0),
          aliases=dict(design=["design", "h1", "h2", "m"], temperature_K=["temperature_K", "T"])),
    Entry("paper.ve_support", lambda case, h1, h2, m, temperature_K: _dyn(paper.ve_support(case, h1, h2, m,
                                                                                           temperature_K)),
          dict(case="didactic", h1=5e-3, h2=4e-3, m=6.0, temperature_K=300.0),
          aliases=dict(h1=["thickness"], h2=["thickness"], m=["tuning_mass"], temperature_K=["T"])),
    Entry("paper.SupportObjective", lambda case, temperature_K, omega:
          paper.SupportObjective(case, temperature_K, omega=omega)(paper_x()),
          dict(case="didactic", temperature_K=300.0, omega=paper.speed_grid("didactic", 30)),
          aliases=dict(temperature_K=["temperature_K", "T"]), examples=15),
    Entry("paper.didactic_objective", lambda temperature_K: paper.didactic_objective(temperature_K)(paper_x()),
          dict(temperature_K=300.0), aliases=dict(temperature_K=["temperature_K", "T"]), examples=4),
    Entry("objective()", lambda x: objective()(x), dict(x=paper_x()),
          aliases=dict(x=["x", "h1", "h2", "m"])),
    Entry("objective.batch", lambda X: objective().batch(X), dict(X=np.tile(paper_x()[:, None], (1, 3))),
          aliases=dict(X=["x", "h1", "h2", "m"]), shape=_shape(lambda kw: (np.shape(kw["X"])[1],))),
    Entry("objective.k_eq", lambda x: objective().k_eq(x), dict(x=paper_x()), aliases=dict(x=["x", "h1", "h2", "m"])),
    Entry("objective.response", lambda x: objective().response(x), dict(x=paper_x()),
          aliases=dict(x=["x", "h1", "h2", "m"])),
    Entry("objective.static_sag", lambda x: objective().static_sag(x), dict(x=paper_x()),
          aliases=dict(x=["x", "h1", "h2", "m"])),
    Entry("objective.sag_penalty", lambda limit: objective().sag_penalty(limit), dict(limit=1e-3)),
    Entry("objective.support", lambda x: _dyn(objective().support(x)), dict(x=paper_x()),
          aliases=dict(x=["x", "h1", "h2", "m"])),
    Entry("objective.transmissibility", lambda x, direction: objective().transmissibility(x, direction),
          dict(x=paper_x(), direction="x"), aliases=dict(x=["x", "h1", "h2", "m"])),
    Entry("objective.at", lambda temperature_K: objective().at(temperature_K)(paper_x()),
          dict(temperature_K=320.0), aliases=dict(temperature_K=["temperature_K", "T"])),
]


def test_every_public_name_has_an_entry():
    """The fuzz covers rotorlib.__all__ (classes through their constructor or methods) and rotorlib.paper."""
    covered = {e.name.split("(")[0].split(".")[0] for e in ENTRIES}
    exempt = {"Modes", "ComplexModes", "Orbit", "Response", "OptimizationResult", "STEEL"}   # results, constants
    missing = sorted(set(rl.__all__) - covered - exempt)
    assert not missing, f"no fuzz entry for {missing}"
    paper_names = {n for n in paper.__all__} if hasattr(paper, "__all__") else {
        n for n in vars(paper) if not n.startswith("_") and callable(getattr(paper, n))}
    covered_paper = {e.name.split(".", 1)[1].split("(")[0] for e in ENTRIES if e.name.startswith("paper.")}
    assert not (paper_names - covered_paper - {"SupportObjective", "commercial_objective"}) - {"cases", "objective"}


def _increasing(t):
    a = np.asarray(t)
    return a.dtype.kind in "iuf" and a.ndim == 1 and bool(np.all(np.diff(a) > 0))


#: Calls the fuzz found to break the contract, kept out of the sweep and run by test_known_finding (xfail, strict:
#: once the library is fixed the test passes unexpectedly and fails, and the entry here must go).
#: (entry, predicate of (replaced, kw), what goes wrong)
KNOWN_FINDINGS: list = []   # none open (the last three, found when the fuzz left Hypothesis, were fixed)


def _known(entry, replaced, kw):
    for name, hit, why in KNOWN_FINDINGS:
        if name == entry.name and hit(replaced, kw):
            return why
    return None


@lru_cache(maxsize=None)
def drawn(entry):
    """The calls of ``entry`` the sweep makes (entry.examples x ROTORLIB_FUZZ_SCALE), drawn once per process."""
    return tuple(calls(entry, max(1, int(entry.examples * SCALE))))


@pytest.mark.parametrize("entry", ENTRIES, ids=repr)
def test_clear_error_or_finite_result(entry):
    for call in drawn(entry):
        if _known(entry, call[0], call[1]) is None:
            run(entry, *call)


def _known_calls():
    out = []
    for name, _, why in KNOWN_FINDINGS:
        e = next(x for x in ENTRIES if x.name == name)
        first = next(c for c in drawn(e) if _known(e, c[0], c[1]) is not None)
        out.append(pytest.param(e, first, id=name, marks=pytest.mark.xfail(strict=True, raises=AssertionError,
                                                                           reason=why)))
    return out


@pytest.mark.parametrize("entry, call", _known_calls())
def test_known_finding(entry, call):
    """The first drawn call of each known finding still breaks the contract (see KNOWN_FINDINGS)."""
    run(entry, *call)


def test_the_calls_are_distinct_reproducible_and_cover_the_families():
    """The generator gives the same calls every time, none twice, the valid call first, and across the
    entries every family of replacement (and two at once)."""
    e = next(x for x in ENTRIES if x.name == "gep_stiffness")
    a, b = calls(e, 40), calls(e, 40)
    def key(c):
        return c[0], c[2], tuple((p, _key(c[1][p])) for p in sorted(c[1]))
    assert [key(c) for c in a] == [key(c) for c in b]
    assert len(a) == 40 and key(a[0]) == key(((), dict(e.base), "valid"))
    assert len({key(c) for c in a}) == 40
    families = {f for x in ENTRIES for _, _, f in drawn(x)}
    assert families >= {"wrong type", "NaN/inf", "overflow/underflow", "zero/negative", "complex for real",
                        "array for scalar", "wrong shape", "empty", "unsorted/duplicated", "absurd count",
                        "near-valid", "rescaled", "two replaced at once", "valid", "corrupt CSV", "scalar for array"}


@pytest.fixture(scope="module", autouse=True)
def _probe_report():
    yield
    path = os.environ.get("ROTORLIB_PROBE_REPORT")
    if path:
        by_outcome, by_family = collections.Counter(), collections.Counter()
        for (_, family, outcome), n in OUTCOMES.items():
            by_outcome[outcome] += n
            by_family[f"{family} | {outcome}"] += n
        Path(path).write_text(json.dumps({
            "total": sum(OUTCOMES.values()), "entry_points": len({e for e, _, _ in OUTCOMES}),
            "by_outcome": dict(by_outcome), "by_family": dict(sorted(by_family.items())),
            "by_entry": {f"{e} | {f} | {o}": n for (e, f, o), n in sorted(OUTCOMES.items())}}, indent=1))
