"""Hybrid optimisation, Eq. (37)-(39): a seeded evolutionary global search, then Nelder-Mead.

The global stage is ``scipy.optimize.differential_evolution`` (evolutionary, GA family),
the local stage ``scipy.optimize.minimize(method="Nelder-Mead")`` inside the same bounds,
both on coordinates scaled to the unit cube so that thicknesses (mm) and masses (kg) are
searched alike.

Notebook: 08_optimization.ipynb
"""
import time
from dataclasses import dataclass

from collections.abc import Callable
from typing import Any

import numpy as np
from numpy.typing import ArrayLike
from scipy.optimize import minimize
from scipy.optimize._differentialevolution import DifferentialEvolutionSolver   # what differential_evolution runs

from . import checks
from .threads import single_threaded

SEED = 20150508  #: the workbook's one seed (the paper's publication date): every optimisation, rotorlib.stability's start vectors

MAX_POPSIZE = 1000   #: largest population multiplier of the global stage [-]
MAX_ITER = 100000    #: largest iteration / evaluation budget of either stage [-]
MAX_DIM = 1000       #: largest number of design variables [-]


def _values(name: str, v: Any, shape: tuple[int, ...]) -> Any:
    """The value(s) an objective returned: real, of the expected shape (NaN/inf allowed: DE discards them)."""
    if type(v) is float and shape == ():
        return v
    a = np.asarray(v)
    if a.dtype.kind not in "iuf" or a.shape != shape:
        want = "a real number" if shape == () else f"a real array of shape {shape}"
        # a ValueError: scipy's map wrapper turns a TypeError raised by the objective into its own message
        checks.fail(f"{name}(x)", "objective units", f"return {want}", checks.describe(v))
    return a.astype(float) if shape else float(a)


def _no_nan(name: str, v: Any, x: Any, lo: np.ndarray, span: np.ndarray) -> None:
    """An objective or penalty value must not be NaN (inf is allowed: it marks a design to discard)."""
    a = np.asarray(v)
    if np.isnan(a).any():
        k = int(np.flatnonzero(np.isnan(a.ravel()))[0])
        xk = x if np.ndim(x) == 1 else np.asarray(x)[:, k]
        checks.fail(f"{name}(x)", "objective units", "return a number, not NaN (return inf to discard a design)",
                    f"NaN at x = {np.asarray(xk).tolist()!r}")


@dataclass
class OptimizationResult:
    """Outcome of :func:`hybrid_minimize`.

    Attributes
    ----------
    x : ndarray
        Optimum design (SI units).
    fun : float
        Objective at the optimum.
    x_global, fun_global : ndarray, float
        Result of the global stage alone.
    nfev_global, nfev_local : int
        Objective evaluations of each stage (a vectorised population counts each member).
    time_s : float
        Wall time [s].

    Notebook: 08_optimization.ipynb
    """

    x: np.ndarray
    fun: float
    x_global: np.ndarray
    fun_global: float
    nfev_global: int
    nfev_local: int
    time_s: float


def check_bounds(bounds: ArrayLike) -> np.ndarray:
    """Bounds as an (n, 2) float array with lo < hi, finite.

    Notebook: 08_optimization.ipynb
    """
    b = checks.finite("bounds", bounds, "SI units of x")
    if b.ndim != 2 or b.shape[1] != 2 or b.shape[0] == 0:
        checks.fail("bounds", "SI units of x", "be a sequence of (low, high) pairs", f"shape {b.shape}")
    if b.shape[0] > MAX_DIM:
        checks.fail("bounds", "SI units of x", f"hold at most {MAX_DIM} (low, high) pairs", f"{b.shape[0]}")
    for i, (lo, hi) in enumerate(b):
        if not lo < hi:
            checks.fail(f"bounds[{i}]", f"SI units of x[{i}]", "be ordered, low < high", f"({float(lo)!r}, {float(hi)!r})")
        with np.errstate(over="ignore"):
            span = hi - lo
        if not np.isfinite(span):
            checks.fail(f"bounds[{i}]", f"SI units of x[{i}]", "span a finite interval, high - low < 1.8e308",
                        f"({float(lo)!r}, {float(hi)!r})")
    return b


@single_threaded
def hybrid_minimize(fun: Callable[[np.ndarray], float], bounds: ArrayLike, seed: int = 0,
                    batch: Callable[[np.ndarray], np.ndarray] | None = None,
                    penalty: Callable[[np.ndarray], Any] | None = None, popsize: int = 15, maxiter: int = 300,
                    tol: float = 1e-6, local_xatol: float = 1e-5, local_fatol: float = 1e-5,
                    local_maxfev: int = 400,
                    screen: Callable[[np.ndarray, np.ndarray], Any] | None = None) -> OptimizationResult:
    """Minimise ``fun`` inside ``bounds``: differential evolution, then Nelder-Mead.

    Parameters
    ----------
    fun : callable
        f(x) -> float, x in SI units. NaN raises ValueError naming x; inf discards the design
        (an all-inf search raises ValueError).
    bounds : sequence of (low, high)
        Box bounds in SI units, low < high.
    seed : int
        Seed of the global stage (the result is bit-reproducible for a given seed).
    batch : callable, optional
        F(X) -> (P,) for X of shape (n, P): the objective over a population at once, used
        by the global stage (``vectorized=True``).
    penalty : callable, optional
        g(x) -> float >= 0, zero where the design is feasible; the optimiser minimises
        f (1 + 100 g). With ``batch``, g must accept (n, P) arrays too. A negative or NaN g
        raises ValueError.
    popsize, maxiter, tol : DE settings.
    local_xatol, local_fatol, local_maxfev : Nelder-Mead settings (x in unit-cube coordinates,
        f relative).
    screen : callable, optional
        S(X, ceiling) -> (values (P,), exact (P,) bool), with ``batch``: a cheaper population objective
        for the global stage's trials. ``ceiling`` (P,) is the objective value each trial must not
        exceed to replace its parent (the parent's value over the trial's penalty factor). Where
        ``exact`` is False the value must be a lower bound of the objective above the ceiling (e.g.
        the peak over a subset of the speeds): that trial is rejected without its exact value. Each
        such rejection is re-checked with the penalty applied as the acceptance test applies it, and
        a trial it does not confirm is evaluated by ``batch``; the differential evolution only ever
        keeps exact values, so the result is the same as without ``screen``, bit for bit.

    Returns
    -------
    OptimizationResult

    Notebook: 08_optimization.ipynb
    """
    b = check_bounds(bounds)
    checks.callable_("fun", fun)
    for name, f in (("batch", batch), ("penalty", penalty), ("screen", screen)):
        if f is not None:
            checks.callable_(name, f)
    seed = checks.integer("seed", seed, low=0, count=False)
    popsize = checks.integer("popsize", popsize, low=1, high=MAX_POPSIZE)
    maxiter = checks.integer("maxiter", maxiter, low=1, high=MAX_ITER)
    local_maxfev = checks.integer("local_maxfev", local_maxfev, low=1, high=MAX_ITER)
    tol, local_xatol, local_fatol = (checks.nonnegative_scalar(name, v, "-") for name, v in
                                     (("tol", tol), ("local_xatol", local_xatol), ("local_fatol", local_fatol)))
    lo, span = b[:, 0], b[:, 1] - b[:, 0]
    t0 = time.perf_counter()
    scale = [1.0]
    count = [0]

    def pen(v: Any, x: np.ndarray) -> Any:
        _no_nan("fun" if batch is None or np.ndim(v) == 0 else "batch", v, x, lo, span)
        if penalty is None:
            return v
        g = _values("penalty", penalty(x), np.shape(v))
        _no_nan("penalty", g, x, lo, span)
        if np.any(np.asarray(g) < 0):
            k = int(np.argmin(np.ravel(g)))
            xk = x if np.ndim(x) == 1 else x[:, k]
            checks.fail("penalty(x)", "-", "return a value >= 0 (zero where the design is feasible; the optimiser "
                        "minimises f (1 + 100 g), so a negative g would reward infeasibility)",
                        f"{float(np.ravel(g)[k])!r} at x = {np.asarray(xk).tolist()!r}")
        return v * (1.0 + 100.0 * g)

    raised: list[BaseException] = []     # scipy's DE re-raises an objective's ValueError / TypeError as a RuntimeError: keep ours

    def keep(f: Callable[[np.ndarray], Any]) -> Callable[[np.ndarray], Any]:
        def wrapped(z: np.ndarray) -> Any:
            try:
                return f(z)
            except (ValueError, TypeError) as exc:
                raised.append(exc)
                raise
        return wrapped

    @keep
    def fz(z: np.ndarray) -> Any:
        count[0] += 1
        x = lo + span * np.clip(z, 0.0, 1.0)
        return pen(_values("fun", fun(x), ()), x) / scale[0]

    de_kw: dict[str, Any] = dict(bounds=[(0.0, 1.0)] * len(lo), rng=np.random.default_rng(seed), popsize=popsize,
                 maxiter=maxiter, tol=tol, polish=False, init="sobol", updating="deferred")
    # the solver (screen): while it evaluates a generation's trials, its population_energies are the
    # parents' (trial k replaces parent k if its energy is lower), from the first generation on
    solver: list[Any] = [None]

    if batch is not None:
        @keep
        def fzb(Z: np.ndarray) -> Any:
            count[0] += Z.shape[1]
            X = lo[:, None] + span[:, None] * np.clip(Z, 0.0, 1.0)
            E = None if solver[0] is None else np.array(solver[0].population_energies, dtype=float)
            if (screen is None or E is None or len(E) != X.shape[1] or scale[0] != 1.0
                    or not np.isfinite(E).any()):     # the initial population (no parents yet)
                return pen(_values("batch", batch(X), (X.shape[1],)), X) / scale[0]
            return _screened(X, E)

        def _screened(X: np.ndarray, E: np.ndarray) -> np.ndarray:
            """Energies of a trial population against its parents' energies E: exact, or > E (rejected)."""
            factor = 1.0
            if penalty is not None:
                g = _values("penalty", penalty(X), (X.shape[1],))
                _no_nan("penalty", g, X, lo, span)
                factor = 1.0 + 100.0 * np.maximum(g, 0.0)
            assert screen is not None and batch is not None
            out = screen(X, E / factor)
            if not (isinstance(out, tuple) and len(out) == 2):
                checks.fail("screen(X, ceiling)", "objective units", "return a pair (values (P,), exact (P,) bool)",
                            checks.describe(out))
            v = _values("screen", out[0], (X.shape[1],))
            exact = np.asarray(out[1], dtype=bool).reshape(X.shape[1])
            e = pen(v, X)
            redo = ~exact & ~(e > E)         # a lower bound that does not prove the rejection: evaluate exactly
            if redo.any():
                Xr = X[:, redo]
                e[redo] = pen(_values("batch", batch(Xr), (Xr.shape[1],)), Xr)
            return e

    try:
        # scipy's differential_evolution is this solver's solve() (run here so that fzb sees its energies)
        with DifferentialEvolutionSolver(fzb, vectorized=True, **de_kw) if batch is not None else \
                DifferentialEvolutionSolver(fz, **de_kw) as de:
            solver[0] = de if screen is not None else None
            g = de.solve()
    except RuntimeError:
        if raised:
            raise raised[0] from None
        raise
    fun_global = float(g.fun) * scale[0]
    if not np.isfinite(fun_global):
        checks.error(f"fun returned a non-finite value ({fun_global!r}) at the best design found, "
                     f"x = {(lo + span * g.x).tolist()!r}; the objective must be finite inside bounds")
    nfev_global = count[0]
    scale[0] = fun_global if fun_global > 0 else 1.0
    loc = minimize(fz, g.x, method="Nelder-Mead", bounds=[(0.0, 1.0)] * len(lo),
                   options=dict(xatol=local_xatol, fatol=local_fatol, maxfev=local_maxfev,
                                initial_simplex=None))
    zbest, fbest = (loc.x, float(loc.fun) * scale[0]) if loc.fun * scale[0] <= fun_global else (g.x, fun_global)
    x = lo + span * np.clip(zbest, 0.0, 1.0)
    return OptimizationResult(x=x, fun=float(pen(fun(x), x)) if penalty is None else float(fun(x)),
                              x_global=lo + span * g.x, fun_global=fun_global,
                              nfev_global=int(nfev_global), nfev_local=int(count[0] - nfev_global),
                              time_s=time.perf_counter() - t0)
