"""Design for service (notebook 12): a support that survives its temperature band and carries its own weight.

* :class:`BandObjective` -- the worst peak over a temperature band [T_lo, T_hi] (max over T of the
  peak over speed), evaluated exactly: a coarse temperature grid (spacing <= ``band_step``,
  data/assumptions.csv) with G(Omega, T) A precomputed once, then exact parabolic refinement
  of the two highest coarse local maxima; :func:`band_validation` measures the worst miss
  against a dense sweep.
* :func:`robust_optimum` -- the same hybrid optimiser (Eq. 37-39) on the band objective, per
  material; :func:`best_robust` the better of the two Table 4 materials.
* :class:`AreaObjective` -- the sheet area A as an optional fourth design variable.
* :func:`pareto_front` -- peak vs static sag by epsilon-constraint; :func:`area_for_sag` the
  least sheet area for a sag limit.
* :func:`on_bound`, :func:`bounds_sensitivity` -- which optima sit on a bound, and how far they
  move when that bound is widened 2x.
* :func:`sheet_strain` -- dynamic shear strain of each sheet under the unbalance load, against a
  stated linear-viscoelastic limit (``STRAIN_LIMIT``).

Notebooks: 12_design_for_service.ipynb (sag, band, robust optima, strain), 13_pareto_and_area.ipynb,
14_bounds_sensitivity.ipynb
"""
import warnings
from dataclasses import dataclass, field
from functools import lru_cache

import numpy as np

from .. import checks
from ..viscoelastic import TABLE4_MATERIALS, FractionalMaterial
from ..optimize import check_bounds, hybrid_minimize
from ..units import celsius_to_kelvin
from . import cases, results
from .objective import AreaObjective, SupportObjective, check_area_bounds, default_area_bounds  # noqa: F401

MATERIALS = TABLE4_MATERIALS  #: the Table 4 materials
STRAIN_LIMIT = float(cases.assumption("common", "strain_limit"))  #: [-] linear-viscoelastic shear-strain limit
BAND_STEP = float(cases.assumption("common", "band_step"))        #: [K] largest coarse-grid spacing
REFINE_STEPS = 6       #: exact parabolic refinement steps per candidate maximum
HUMP_MARGIN = 0.05     #: a second coarse maximum is refined if within this fraction of the best
MAX_BAND_TEMPERATURES = 1001   #: most temperatures of a band objective's coarse grid [-] (memory: n_T x n_speeds x 16 B)
VARIABLES = ("h1", "h2", "m", "A")
UNITS = ("m", "m", "kg", "m^2")


# ============================================================================ temperature band
def service_band(case):
    """The case's default service band (T_lo, T_hi) [K] (data/assumptions.csv, 0-50 degC).

    Notebook: 12_design_for_service.ipynb
    """
    if case not in cases.CASES:
        checks.error(f"case must be one of {cases.CASES}; got {case!r}")
    lo, hi = cases.assumption(case, "service_band")
    return float(celsius_to_kelvin(lo)), float(celsius_to_kelvin(hi))


def check_band(band_K, material, name="band_K"):
    """A temperature band (T_lo, T_hi) [K] checked against a material.

    ValueError for anything but two finite temperatures with T_lo < T_hi (an empty or reversed
    band), a band reaching the WLF singularity T0 - phi2, or one leaving the material's stated
    validity range (:meth:`rotorlib.viscoelastic.FractionalMaterial.validity_range`).

    Returns
    -------
    (float, float) [K]

    Notebook: 12_design_for_service.ipynb
    """
    if not isinstance(material, FractionalMaterial):
        checks.error(f"material must be a FractionalMaterial; got {type(material).__name__}")
    b = checks.finite(name, band_K, "K")
    if b.shape != (2,):
        checks.error(f"{name} [K] must be a pair (T_lo, T_hi); got shape {b.shape}")
    lo, hi = float(b[0]), float(b[1])
    if not lo < hi:
        kind = "empty" if lo == hi else "reversed"
        checks.error(f"{name} [K] must be (T_lo, T_hi) with T_lo < T_hi (the band is {kind}); got ({lo!r}, {hi!r})")
    if lo <= material.T_min:
        checks.error(f"{name} [K] must lie above T0 - phi2 = {material.T_min:.2f} K (WLF singularity of "
                     f"{material.name}); got ({lo!r}, {hi!r})")
    vlo, vhi = material.validity_range()
    if lo < vlo or hi > vhi:
        checks.error(f"{name} [K] must lie within [{vlo:g}, {vhi:g}] K, the validity range of the {material.name} "
                     f"fit ({vlo - 273.15:.0f} to {vhi - 273.15:.0f} degC); got ({lo!r}, {hi!r})")
    return lo, hi


class BandObjective:
    """F(x): the worst peak probe amplitude [m] over a temperature band, max over T in [T_lo, T_hi]
    of the peak over speed (:class:`rotorlib.paper.objective.SupportObjective` at T).

    Evaluated exactly, not interpolated: the peak is computed on a coarse grid of ``n``
    temperatures (spacing <= ``band_step`` [K]; G(Omega, T) A on the speed grid precomputed once
    per temperature), then the two highest local maxima of the coarse sequence (the second only
    if within ``HUMP_MARGIN`` of the first) are refined by ``refine_steps`` steps of parabolic
    interpolation, each an exact evaluation at a new temperature (Eq. 2-5 at that T, Eq. 10,
    the exact low-rank GEP). The result is the largest value evaluated; :func:`band_validation`
    compares it with a dense sweep.

    Parameters
    ----------
    objective : SupportObjective
        Case, material and speed grid (its own temperature is the nominal one, e.g. 298.15 K).
    band_K : (float, float), optional
        (T_lo, T_hi) [K]; default :func:`service_band` (0-50 degC). Checked by :func:`check_band`.
    band_step : float, optional
        Largest coarse-grid spacing [K], > 0 (default ``BAND_STEP``, 5 K).
    refine_steps : int, optional
        Refinement steps per candidate, >= 0 (default ``REFINE_STEPS``; 0: coarse grid only).

    Examples
    --------
    >>> from rotorlib.paper import results
    >>> F = BandObjective(results.objective("didactic"))
    >>> F.band, len(F.temperatures)
    ((273.15, 323.15), 11)
    >>> x = [0.02, 0.02, 15.0]
    >>> bool(F(x) >= max(F.sweep(x, [273.15, 298.15, 323.15])))
    True

    Notebook: 12_design_for_service.ipynb
    """

    def __init__(self, objective, band_K=None, band_step=None, refine_steps=None):
        if not isinstance(objective, SupportObjective):
            checks.error(f"objective must be a SupportObjective; got {type(objective).__name__}")
        f = self.base = objective
        if f._fast is None:
            checks.error("objective: BandObjective needs the exact closed-form (forward-whirl) objective of two "
                         "isotropic supports; this objective's solver has no forward_coefficients")
        self.case, self.material, self.bounds = f.case, f.material, f.bounds
        self.band = check_band(service_band(f.case) if band_K is None else band_K, f.material)
        step = BAND_STEP if band_step is None else checks.positive("band_step", band_step, "K")
        self.refine_steps = REFINE_STEPS if refine_steps is None else checks.integer("refine_steps", refine_steps, 0, 50)
        lo, hi = self.band
        n_est = (hi - lo) / step
        if not n_est <= MAX_BAND_TEMPERATURES - 1:
            nbytes = 16.0 * (n_est + 1) * len(f.omega)
            checks.fail("band_step", "K", f"be >= {(hi - lo) / (MAX_BAND_TEMPERATURES - 1):.4g} K: the coarse grid "
                        f"may hold at most {MAX_BAND_TEMPERATURES} temperatures over the {hi - lo:g} K band "
                        f"(G A on the speed grid costs 16 bytes x n_T x {len(f.omega)} speeds; this step would need "
                        f"{n_est + 1:.3g} temperatures, {nbytes / 2 ** 30:.3g} GiB)", repr(float(step)))
        n = max(3, int(np.ceil(n_est - 1e-9)) + 1)
        self.temperatures = np.linspace(lo, hi, n)                                   # (nT,) K
        mat = f.material
        self._x0 = mat.b1 * (1j * f.omega) ** mat.beta                               # b1 (i Omega)^beta
        self.GA = np.stack([mat.shear_modulus(f.omega, T) for T in self.temperatures]) * f.area   # (nT, nf) N
        self.ncalls = 0

    # ---------------------------------------------------------------- exact pieces
    def GA_at(self, T_K):
        """G(Omega, T) A [N] on the speed grid at temperatures T_K [K] (inside the band), (nT, nf):
        Eq. (5) with the WLF shift of Eq. (2) factored out, (i Omega alpha)^beta = (i Omega)^beta alpha^beta."""
        T = np.atleast_1d(np.asarray(T_K, dtype=float))
        mat = self.material
        if type(mat) is not FractionalMaterial:     # another model (e.g. the five-parameter PritzMaterial)
            return np.stack([mat.shear_modulus(self.base.omega, t) for t in T]) * self.base.area
        a = 10.0 ** (mat.beta * (-mat.phi1 * (T - mat.T0) / (T - mat.T0 + mat.phi2)))
        x = self._x0[None, :] * a[:, None]
        return (mat.G0 + mat.G1 * x) / (1.0 + x) * self.base.area

    def _peaks(self, X, GA, stride=None, arg=False, skip=False):
        """Peak [m] of designs X (3, P) at the sheet moduli GA: (nT, nf) -> (P, nT), (P, nf) -> (P,)
        (``stride``: over every stride-th grid speed only, a lower bound; ``arg``: also the index of
        each peak's speed on the (strided) grid)."""
        if GA.ndim == 3:                                  # (1, nT, nf): every design at every temperature
            h = (X[0][:, None, None], X[1][:, None, None], X[2][:, None, None])
        else:
            h = (X[0][:, None], X[1][:, None], X[2][:, None])
        out = self.base._peak_fast(*h, GA, stride=stride, arg=arg, skip=skip)
        if np.isfinite(out[0] if arg else out).all():
            return out
        checks.error("BandObjective: the peak [m] is not finite for a design (an undamped internal resonance "
                     "on a grid speed omega [rad/s]); check the design and the speed grid")

    def _coarse(self, X, chunk=2, edges=None, strided=None):
        """Peak [m] of designs X (3, P) at each coarse-grid temperature, (P, nT). ``edges`` (P, 2): the
        peaks at the band's edges T_lo, T_hi if already at hand (from :meth:`_edge_peaks`); ``strided``
        (P, nT - 2), with ``edges``: the peaks at the other temperatures over every ``SCREEN_STRIDE``-th
        grid speed (the screen's fourth stage), so that only the other speeds are computed. The same
        numbers bit for bit: each (design, temperature, speed) value is computed alone, and the peak
        over the grid is the larger of the peaks over two sets of speeds that cover it."""
        from .objective import SCREEN_STRIDE
        out = np.empty((X.shape[1], len(self.temperatures)))
        GA, kw = self.GA[None], {}
        if edges is not None:
            GA = self.GA[None, 1:-1]
            if strided is not None:
                kw = dict(stride=SCREEN_STRIDE, skip=True)
                GA = self._skip_GA()
        cols = slice(None) if edges is None else slice(1, -1)
        for a in range(0, X.shape[1], chunk):           # chunks keep the (P, nT, nf) temporaries in cache
            out[a:a + chunk, cols] = self._peaks(X[:, a:a + chunk], GA, **kw)
        if edges is not None:
            out[:, 0], out[:, -1] = edges[:, 0], edges[:, 1]
            if strided is not None:
                np.maximum(out[:, 1:-1], strided, out=out[:, 1:-1])
        return out

    def _skip_GA(self):
        """G A [N] at the inner coarse temperatures on the speeds :meth:`_coarse` computes beside the
        strided ones, (1, nT - 2, n) (cached)."""
        if "_GA_skip" not in self.__dict__:
            from .objective import SCREEN_STRIDE
            i = self.base._grid_arrays(SCREEN_STRIDE, skip=True)[-1]
            self._GA_skip = np.ascontiguousarray(self.GA[1:-1][:, i])[None]
        return self._GA_skip

    def _edge_peaks(self, X, chunk=6):
        """Peak [m] of designs X (3, P) over every grid speed at the band's edges T_lo and T_hi, (P, 2)."""
        out = np.empty((X.shape[1], 2))
        GA = self.GA[None, [0, -1]]
        for a in range(0, X.shape[1], chunk):
            out[a:a + chunk] = self._peaks(X[:, a:a + chunk], GA)
        return out

    def _design(self, X):
        return self.base._design(X)

    def sweep(self, x, T_K):
        """Exact peak [m] of design(s) x at each temperature T_K [K] (inside the band):
        (nT,) for one design, (P, nT) for (3, P).

        Notebook: 12_design_for_service.ipynb
        """
        X = self._design(x)
        T = checks.finite("T_K", T_K, "K")
        if T.ndim > 1:
            checks.fail("T_K", "K", "be a temperature or a 1-D sequence of them", f"shape {T.shape}")
        T = np.atleast_1d(T)
        if T.size == 0:
            checks.fail("T_K", "K", "hold at least one temperature", "an empty sequence")
        lo, hi = self.band
        if np.any(T < lo - 1e-9) or np.any(T > hi + 1e-9):
            checks.error(f"T_K [K] must lie in the band [{lo:g}, {hi:g}] K; got {float(T.min())!r}..{float(T.max())!r}")
        one = X.ndim == 1
        X2 = X[:, None] if one else X
        GA = self.GA_at(T)
        out = np.stack([self._peaks(X2, GA[k][None].repeat(X2.shape[1], 0)) for k in range(len(T))], axis=1)
        return out[0] if one else out

    def worst(self, x):
        """(worst peak [m], temperature of the worst peak [K]) of design(s) x: floats, or (P,) arrays for (3, P).

        Notebook: 12_design_for_service.ipynb
        """
        X = self._design(x)
        one = X.ndim == 1
        X2 = X[:, None] if one else X
        v, T = self._worst(X2)
        self.ncalls += X2.shape[1]
        return (float(v[0]), float(T[0])) if one else (v, T)

    def _worst(self, X, edges=None, strided=None):
        Tg = self.temperatures
        n, P = len(Tg), X.shape[1]
        Fc = self._coarse(X, edges=edges, strided=strided)                       # (P, nT)
        idx = np.arange(P)
        up = np.concatenate([np.ones((P, 1), bool), Fc[:, 1:] >= Fc[:, :-1]], axis=1)
        down = np.concatenate([Fc[:, :-1] >= Fc[:, 1:], np.ones((P, 1), bool)], axis=1)
        score = np.where(up & down, Fc, -np.inf)                                 # coarse local maxima
        order = np.argsort(-score, axis=1, kind="stable")
        best = Fc[idx, order[:, 0]].copy()
        Tb = Tg[order[:, 0]].copy()
        if self.refine_steps == 0:
            return best, Tb
        for c in range(min(2, n)):
            k = order[:, c]
            sel = np.isfinite(score[idx, k]) & (Fc[idx, k] >= (1.0 - HUMP_MARGIN) * best)
            if c == 0:
                sel[:] = True
            if sel.any():
                s = np.flatnonzero(sel)
                b, t = self._refine(X[:, s], Fc[s], k[s], best[s], Tb[s])
                best[s], Tb[s] = b, t
        return best, Tb

    def _refine(self, X, Fc, k, best, Tb):
        """Parabolic interpolation on the bracket [T_{k-1}, T_{k+1}] of a coarse maximum k, exact evaluations."""
        Tg = self.temperatures
        n, P = len(Tg), X.shape[1]
        idx = np.arange(P)
        k3 = np.clip(k, 1, n - 2)
        xs = np.stack([Tg[k3 - 1], Tg[k3], Tg[k3 + 1]], axis=1)
        fs = np.stack([Fc[idx, k3 - 1], Fc[idx, k3], Fc[idx, k3 + 1]], axis=1)
        lo_b, hi_b = Tg[np.maximum(k - 1, 0)], Tg[np.minimum(k + 1, n - 1)]
        active = np.ones(P, bool)
        for _ in range(self.refine_steps):
            x0, x1, x2 = xs.T
            f0, f1, f2 = fs.T
            num = (x1 - x0) ** 2 * (f1 - f2) - (x1 - x2) ** 2 * (f1 - f0)
            den = (x1 - x0) * (f1 - f2) - (x1 - x2) * (f1 - f0)
            with np.errstate(all="ignore"):
                v = x1 - 0.5 * num / den
            v = np.clip(np.where(np.isfinite(v), v, x1), lo_b, hi_b)
            # converged (the vertex is a point already evaluated): stop that design
            active &= np.min(np.abs(xs - v[:, None]), axis=1) > 1e-6
            if not active.any():
                break
            a = np.flatnonzero(active)
            fv = np.full(P, -np.inf)
            fv[a] = self._peaks(X[:, a], self.GA_at(v[a]))
            upd = fv > best
            best, Tb = np.where(upd, fv, best), np.where(upd, v, Tb)
            allx = np.concatenate([xs, v[:, None]], axis=1)
            allf = np.concatenate([fs, fv[:, None]], axis=1)
            o = np.argsort(allx, axis=1, kind="stable")
            allx, allf = np.take_along_axis(allx, o, 1), np.take_along_axis(allf, o, 1)
            j = np.clip(np.argmax(allf, axis=1), 1, 2)
            new_x = np.stack([allx[idx, j - 1], allx[idx, j], allx[idx, j + 1]], axis=1)
            new_f = np.stack([allf[idx, j - 1], allf[idx, j], allf[idx, j + 1]], axis=1)
            xs = np.where(active[:, None], new_x, xs)
            fs = np.where(active[:, None], new_f, fs)
        return best, Tb

    def __call__(self, x):
        """Worst peak [m] over the band of one design x = (h1 [m], h2 [m], m [kg])."""
        X = self._design(x)
        if X.ndim != 1:
            checks.error(f"x must be one design (h1 [m], h2 [m], m [kg]), shape (3,); got shape {X.shape}; "
                         "use batch() for (3, P)")
        return self.worst(X)[0]

    def batch(self, X):
        """Worst peak [m] over the band for a population X (3, P): (P,)."""
        X = self._design(X)
        if X.ndim != 2:
            checks.error(f"X must be a population (h1 [m], h2 [m], m [kg]) of shape (3, P); got shape {X.shape}")
        return self.worst(X)[0]

    def nominal(self, x):
        """Peak [m] at the objective's own (nominal) temperature."""
        return self.base(x)

    def screen(self, X, ceiling):
        """(values, exact) for a population X (3, P) against ceilings [m] (P,), for
        :func:`rotorlib.optimize.hybrid_minimize`. The worst peak over the band is at least the peak at
        either band edge (both are coarse-grid temperatures), so each stage below is a lower bound, and
        a design goes on to the next only while its bound does not exceed its ceiling:

        1. the peak at both edges over every ``rotorlib.paper.objective.SCREEN_STRIDE``-th grid speed;
        2. at both edges over every grid speed within ``SCREEN_STRIDE`` steps of those strided peaks;
        3. at both edges over every grid speed (where a rejected trial's worst case almost always lies);
        4. at every coarse-grid temperature over the strided speeds, and at the highest of them over
           every grid speed around its peak (a worst case inside the band).

        A design whose bound exceeds its ceiling keeps that bound (``exact`` False), the others get
        :meth:`batch`'s exact worst peak (stage 3's edge peaks are its coarse grid's edge columns and
        stage 4's strided peaks a part of its other columns, bit for bit, so they are not computed twice).

        Examples
        --------
        >>> from rotorlib.paper import results
        >>> F = BandObjective(results.objective("didactic"))
        >>> X = np.array([[5e-3, 0.02], [5e-3, 0.02], [5.0, 15.0]])
        >>> v, exact = F.screen(X, np.array([0.0, np.inf]))
        >>> exact.tolist(), bool(v[0] > 0.0), bool(v[1] == F.batch(X)[1])
        ([False, True], True, True)

        Notebook: 12_design_for_service.ipynb
        """
        from .objective import SCREEN_STRIDE as S
        X = self._design(X)
        c = np.asarray(ceiling, dtype=float).reshape(X.shape[1])
        f = self.base
        pe, j = self._peaks(X, self.GA[[0, -1]][None], stride=S, arg=True)        # stage 1: (P, 2) each
        lb = pe.max(axis=1)
        s = np.flatnonzero(~(lb > c))
        if s.size:                                                                  # stage 2
            n = s.size
            with np.errstate(invalid="ignore"):
                w = f._window_peak(np.concatenate([X[:, s], X[:, s]], axis=1), np.concatenate([j[s, 0], j[s, 1]]) * S,
                                   S, GA=self.GA[np.repeat([0, -1], n)])
                lb[s] = np.maximum(lb[s], np.maximum(w[:n], w[n:]))
            s = s[~(lb[s] > c[s])]
        e = self._edge_peaks(X[:, s])                                               # stage 3: (n, 2)
        if s.size:
            lb[s] = np.maximum(lb[s], e.max(axis=1))
            keep = ~(lb[s] > c[s])
            s, e = s[keep], e[keep]
        vi = None
        if s.size:                                    # stage 4 (the edges' strided peaks are stage 1's)
            Xr = X[:, s]
            vi, ji = (np.concatenate(u) for u in zip(*[        # (n, nT - 2); blocks that stay in cache
                f._peak_fast(Xr[0][a:a + 8, None, None], Xr[1][a:a + 8, None, None], Xr[2][a:a + 8, None, None],
                             self.GA[None, 1:-1], stride=S, arg=True) for a in range(0, s.size, 8)]))
            v = np.concatenate([pe[s, :1], vi, pe[s, 1:]], axis=1)                 # (n, nT)
            jt = np.concatenate([j[s, :1], ji, j[s, 1:]], axis=1)
            k = np.argmax(v, axis=1)
            i = np.arange(s.size)
            with np.errstate(invalid="ignore"):
                w = f._window_peak(Xr, jt[i, k] * S, S, GA=self.GA[k])
                lb[s] = np.maximum(lb[s], np.maximum(v[i, k], w))
            keep = ~(lb[s] > c[s])
            s, e, vi = s[keep], e[keep], vi[keep]
        exact = np.zeros(X.shape[1], bool)
        exact[s] = True
        v = lb.copy()
        if s.size:
            v[s] = self._worst(X[:, s], edges=e, strided=vi)[0]
            self.ncalls += s.size
        return v, exact


def _band_key(band_K):
    """band_K as a hashable (T_lo, T_hi) tuple of floats (None stays None); checked later."""
    if band_K is None:
        return None
    return tuple(float(v) for v in np.ravel(checks.finite("band_K", band_K, "K")))


def _keys(case, material_name):
    """(case, material_name) checked before they key a cache: a case name and None or a Table 4 name."""
    if not isinstance(case, str) or case not in cases.CASES:
        checks.error(f"case must be one of {cases.CASES}; got {case!r}")
    if material_name is not None and (not isinstance(material_name, str) or material_name not in MATERIALS):
        checks.error(f"material_name must be None or one of the Table 4 materials {list(MATERIALS)}; "
                     f"got {material_name!r}")
    return case, results.default_material_as_none(case, material_name)


def band_objective(case, material_name=None, band_K=None):
    """Cached :class:`BandObjective` of a case and Table 4 material over a band (default 0-50 degC).

    Notebook: 12_design_for_service.ipynb
    """
    return _band_objective(*_keys(case, material_name), _band_key(band_K))


@lru_cache(maxsize=64)
def _band_objective(case, material_name, band_K):
    return BandObjective(results.objective(case, material_name), band_K)


def band_worst(case, x, material_name=None, band_K=None):
    """(worst peak [m], its temperature [K]) over the band for one design x = (h1 [m], h2 [m], m [kg]):
    the explorer's band readout (~1 ms for the didactic rotor).

    Notebook: 12_design_for_service.ipynb
    """
    return band_objective(case, material_name, band_K).worst(np.asarray(x, dtype=float))


def band_validation(case, material_name=None, band_K=None, n_designs=128, n_dense=501, seed=0, extra=()):
    """How well :class:`BandObjective` finds the worst case: against a dense exact sweep.

    For ``n_designs`` designs spread over the bounds (scrambled Sobol, seeded) plus ``extra``,
    the peak is computed exactly at ``n_dense`` equally spaced temperatures over the band and
    its maximum compared with the band objective.

    Returns
    -------
    dict
        ``max_rel_miss`` (max over designs of (dense - band) / dense; negative: the band objective
        found a higher value between the dense points), ``max_rel_miss_coarse`` (the same for the
        coarse grid alone, no refinement), ``n_designs``, ``n_dense``, ``dense_step_K``,
        ``worst_at_edge_fraction`` (designs whose worst case is at T_lo or T_hi).

    Notebook: 12_design_for_service.ipynb
    """
    from scipy.stats import qmc
    F = band_objective(case, material_name, band_K)
    n_designs = checks.integer("n_designs", n_designs, 1, 10 ** 5)
    n_dense = checks.integer("n_dense", n_dense, 3, 10 ** 5)
    b = F.bounds
    with warnings.catch_warnings():      # any n is fine here (the balance of 2^k points is not needed)
        warnings.simplefilter("ignore", UserWarning)
        S = qmc.Sobol(3, scramble=True, rng=np.random.default_rng(seed)).random(n_designs).T
    X = b[:, :1] + (b[:, 1:] - b[:, :1]) * S
    if len(extra):
        X = np.concatenate([X, np.asarray(extra, dtype=float).reshape(-1, 3).T], axis=1)
    Td = np.linspace(*F.band, n_dense)
    GA = F.GA_at(Td)                                               # (n_dense, nf)
    dense = np.empty((X.shape[1], n_dense))
    for a in range(0, X.shape[1], 2):          # blocks of designs x temperatures that stay in cache
        for k in range(0, n_dense, 16):
            dense[a:a + 2, k:k + 16] = F._peaks(X[:, a:a + 2], GA[None, k:k + 16])
    ref = dense.max(axis=1)
    got, _ = F.worst(X)
    coarse = F._coarse(X).max(axis=1)
    kmax = dense.argmax(axis=1)
    return {"max_rel_miss": float(np.max((ref - got) / ref)),
            "max_rel_miss_coarse": float(np.max((ref - coarse) / ref)),
            "n_designs": int(X.shape[1]), "n_dense": n_dense, "dense_step_K": float(Td[1] - Td[0]),
            "n_temperatures": len(F.temperatures), "refine_steps": F.refine_steps,
            "worst_at_edge_fraction": float(np.mean((kmax == 0) | (kmax == n_dense - 1)))}


def robust_optimum(case, material_name=None, band_K=None, seed=results.SEED):
    """The robust optimum: the same hybrid optimiser (Eq. 37-39, :func:`rotorlib.optimize.hybrid_minimize`)
    on the worst peak over the band (:class:`BandObjective`).

    Parameters
    ----------
    case : {'didactic', 'commercial'}
    material_name : str, optional
        Table 4 material (default the case's, Butylic).
    band_K : (float, float), optional
        Band [K] (default 0-50 degC).
    seed : int

    Returns
    -------
    OptimizationResult (``fun`` the worst peak over the band [m])

    Notebook: 12_design_for_service.ipynb
    """
    seed = checks.integer("seed", seed, low=0, count=False)
    return _robust_optimum(*_keys(case, material_name), _band_key(band_K), seed)


@lru_cache(maxsize=None)
def _robust_optimum(case, material_name, band_K, seed):
    F = band_objective(case, material_name, band_K)
    return hybrid_minimize(F, F.bounds, seed=seed, batch=F.batch, screen=F.screen)


def robust_summary(case, material_name=None, band_K=None, robust=None, nominal=None):
    """The robust optimum of one material with its worst and nominal (25 degC) peaks, and the
    nominal (25 degC) optimum's peaks for comparison.

    Parameters
    ----------
    case : {'didactic', 'commercial'}
    material_name : str, optional
        Table 4 material (default the case's, Butylic).
    band_K : (float, float), optional
        Band [K] (default 0-50 degC).
    robust, nominal : OptimizationResult, optional
        The robust optimum (:func:`robust_optimum`) and the nominal one
        (:func:`rotorlib.paper.results.optimum`) if already at hand (e.g. the stored ones of
        :mod:`rotorlib.paper.stored`); default computed (cached per process). Only their ``x`` is used.

    Returns
    -------
    dict with ``design`` (h1_m, h2_m, m_kg), ``worst_peak_m``, ``worst_T_K``, ``nominal_peak_m``
    (at 298.15 K), ``band_K``, and ``nominal_design``, ``nominal_design_worst_peak_m``,
    ``nominal_design_worst_T_K``, ``nominal_design_peak_m`` for the 25 degC optimum.

    Notebook: 12_design_for_service.ipynb
    """
    F = band_objective(case, material_name, band_K)
    r = robust_optimum(case, material_name, band_K) if robust is None else robust
    n = results.optimum(case, material_name) if nominal is None else nominal
    w, Tw = F.worst(r.x)
    wn, Twn = F.worst(n.x)
    return {"design": _design_dict(r.x), "worst_peak_m": w, "worst_T_K": Tw, "nominal_peak_m": float(F.base(r.x)),
            "band_K": [float(F.band[0]), float(F.band[1])], "on_bound": on_bound(r.x, F.bounds),
            "nominal_design": _design_dict(n.x), "nominal_design_worst_peak_m": wn, "nominal_design_worst_T_K": Twn,
            "nominal_design_peak_m": float(F.base(n.x)), "nominal_on_bound": on_bound(n.x, F.bounds)}


def best_robust(case, band_K=None, rows=None):
    """(material name, its :func:`robust_summary`) of the Table 4 material with the lower worst peak.

    ``rows`` ({material: robust_summary}, optional): summaries already at hand (default computed).

    Notebook: 12_design_for_service.ipynb
    """
    rows = {m: robust_summary(case, m, band_K) for m in MATERIALS} if rows is None else rows
    name = min(rows, key=lambda m: rows[m]["worst_peak_m"])
    return name, rows[name]


def band_sweep(case, material_name=None, band_K=None, n_temperatures=51, robust=None, nominal=None):
    """Peak vs temperature over the band for the nominal (25 degC) and the robust optimum of one material.

    ``robust``, ``nominal`` (OptimizationResult, optional): the two optima if already at hand, as in
    :func:`robust_summary`; default computed.

    Returns
    -------
    dict with ``T_K`` (n,), ``nominal_peak_m`` (n,), ``robust_peak_m`` (n,), ``nominal_x``,
    ``robust_x`` (3,), ``nominal_worst`` and ``robust_worst`` ((peak [m], T [K])), ``material``, ``case``.

    Notebook: 12_design_for_service.ipynb
    """
    F = band_objective(case, material_name, band_K)
    n = checks.integer("n_temperatures", n_temperatures, 2, 10 ** 4)
    T = np.linspace(*F.band, n)
    xn = (results.optimum(case, material_name) if nominal is None else nominal).x
    xr = (robust_optimum(case, material_name, band_K) if robust is None else robust).x
    return {"T_K": T, "nominal_peak_m": F.sweep(xn, T), "robust_peak_m": F.sweep(xr, T), "nominal_x": xn,
            "robust_x": xr, "nominal_worst": F.worst(xn), "robust_worst": F.worst(xr), "material": F.material.name,
            "case": case, "band_K": F.band, "nominal_T_K": F.base.temperature}


def _design_dict(x):
    return {"h1_m": float(x[0]), "h2_m": float(x[1]), "m_kg": float(x[2])}


# ============================================================================ sheet area, sag
def design_objective(case, material_name=None, temperature_K=None, area_bounds=None):
    """The nominal objective of a case (:func:`rotorlib.paper.results.objective`), or its
    :class:`AreaObjective` when ``area_bounds`` [m^2] is given (A as a fourth variable).

    Notebook: 12_design_for_service.ipynb
    """
    f = results.objective(case, material_name, temperature_K)
    return f if area_bounds is None else AreaObjective(f, area_bounds)


def area_for_sag(case, sag_limit, material_name=None):
    """Least sheet area A [m^2] at which a static sag <= ``sag_limit`` [m] is reachable inside the
    (h1, h2, m) bounds: at the least-sag corner (h_lo, h_lo, m_lo), solve
    W / k_b + ((W + m_bs g) h_lo + (W + (m_bs + m_lo) g) h_lo) / (G0 A) = sag_limit for A.

    Returns
    -------
    float [m^2] (ValueError if the bearing alone sags more than the limit)

    Notebook: 13_pareto_and_area.ipynb
    """
    sag_limit = checks.positive_scalar("sag_limit", sag_limit, "m")
    f = results.objective(*_keys(case, material_name))
    c0, w1, g = f.sag_terms()
    h1, h2, m = f.bounds[:, 0]
    if not sag_limit > c0:
        checks.error(f"sag_limit [m] must be > {c0:.4g} m, the bearing's own sag W / k_b; got {sag_limit!r}")
    return float((w1 * h1 + (w1 + g * m) * h2) / (f.material.G0 * (sag_limit - c0)))


# ============================================================================ Pareto front
@dataclass
class ParetoFront:
    """Peak vs static sag of the optimum at each sag limit (epsilon-constraint).

    Attributes
    ----------
    sag_limit_m : ndarray (n,)
        Limits [m], increasing.
    sag_m, peak_m : ndarray (n,)
        Static sag [m] and peak [m] of each constrained optimum.
    X : ndarray (nvar, n)
        The designs (SI; 4 rows when the area is a variable).
    case, material : str
    area : bool
        True when the sheet area was a fourth variable.
    time_s : float
        Wall time [s].
    nfev : int
        Objective evaluations of the constrained optimisations.

    Examples
    --------
    >>> pf = ParetoFront(np.array([1e-3, 2e-3]), np.array([1e-3, 1.5e-3]), np.array([2e-5, 1.5e-5]),
    ...                  np.zeros((3, 2)), "didactic", "Butylic", False)
    >>> bool(np.all(pf.sag_m <= pf.sag_limit_m)), len(pf.peak_m)
    (True, 2)

    Notebook: 13_pareto_and_area.ipynb
    """

    sag_limit_m: np.ndarray
    sag_m: np.ndarray
    peak_m: np.ndarray
    X: np.ndarray
    case: str
    material: str
    area: bool
    time_s: float = 0.0
    nfev: int = 0
    extra: dict = field(default_factory=dict)


PARETO_DE = dict(popsize=8, maxiter=60, tol=1e-4)   #: reduced global stage per front point (checked in notebook 13)


def pareto_front(case, material_name=None, n_points=40, area_bounds=None, sag_range=None, seed=results.SEED,
                 de_options=None):
    """Pareto front peak vs static sag by the hybrid optimiser with an epsilon-constraint on the sag.

    The sag limits are ``n_points`` log-spaced values from the least sag inside the bounds to the
    sag of the unconstrained optimum (or ``sag_range`` [m]). Each point minimises the peak with
    sag <= limit (the penalty of :func:`rotorlib.optimize.hybrid_minimize`, with a reduced global
    stage ``PARETO_DE``), is made exactly feasible (:func:`rotorlib.paper.results.make_feasible`),
    and is compared with the next looser point's design pulled inside the limit. Last, each point
    takes the best design feasible for its limit found anywhere on the front (a front never rises
    as the limit loosens).

    Parameters
    ----------
    case : {'didactic', 'commercial'}
    material_name : str, optional
    n_points : int
        >= 2.
    area_bounds : (float, float), optional
        [m^2]: the sheet area as a fourth design variable with these bounds (default off).
    sag_range : (float, float), optional
        (lowest, highest) sag limits [m]; default (least sag, unconstrained optimum's sag).
    seed : int
    de_options : dict, optional
        Global-stage settings (default ``PARETO_DE``).

    Returns
    -------
    ParetoFront

    Notebook: 13_pareto_and_area.ipynb
    """
    import time
    n_points = checks.integer("n_points", n_points, 2, 10 ** 4)
    t0 = time.perf_counter()
    f = design_objective(case, material_name, None, area_bounds)
    b = f.bounds
    least, xl = f.least_sag()
    free = results.optimum(case, material_name, seed=seed, area_bounds=area_bounds)
    top = float(f.static_sag(free.x))
    if sag_range is None:
        lo, hi = least, top
    else:
        lo, hi = (float(v) for v in np.ravel(checks.positive("sag_range", sag_range, "m")))
        if not lo < hi:
            checks.error(f"sag_range [m] must be ordered, low < high; got ({lo!r}, {hi!r})")
        lo = max(lo, least)
    limits = np.geomspace(lo, hi, n_points)
    opts = dict(PARETO_DE if de_options is None else de_options)
    X = np.empty((len(b), n_points))
    nfev = 0
    prev = free.x
    for i in range(n_points - 1, -1, -1):            # from the loosest limit down
        lim = limits[i]
        if lim >= top:
            x = free.x.copy()
        elif lim <= least:
            x = xl.copy()
        else:
            r = hybrid_minimize(f, b, seed=seed + i, batch=f.batch, penalty=f.sag_penalty(lim), screen=f.screen,
                                **opts)
            nfev += r.nfev_global + r.nfev_local
            x = results.make_feasible(f, r.x, lim, xl)
            xp = results.make_feasible(f, prev, lim, xl)
            if f(xp) < f(x):
                x = xp
        X[:, i] = x
        prev = x
    sag = np.asarray(f.static_sag(X), dtype=float)
    peak = f.batch(X)
    for i in range(n_points):                         # the front is non-increasing in the limit
        ok = np.flatnonzero(sag <= limits[i] * (1 + 1e-12))
        j = ok[np.argmin(peak[ok])]
        X[:, i], sag[i], peak[i] = X[:, j], sag[j], peak[j]
    return ParetoFront(limits, sag, peak, X, case, f.base.material.name if area_bounds is not None else f.material.name,
                       area_bounds is not None, time.perf_counter() - t0, nfev)


@lru_cache(maxsize=None)
def front(case, material_name=None, area=False, n_points=40):
    """Cached :func:`pareto_front` of a case (``area=True``: the sheet area as a fourth variable
    with the case's default bounds).

    Notebook: 13_pareto_and_area.ipynb
    """
    return pareto_front(case, material_name, n_points, default_area_bounds(case) if area else None)


FRONT_CHECK_POINTS = (10, 30)   #: interior points of each front re-run with the full hybrid optimiser (notebook 13)


def front_check(pf, points=FRONT_CHECK_POINTS):
    """Quality of a Pareto front: interior points against the full hybrid optimum
    (:func:`rotorlib.paper.results.optimum`, the optimiser's default global stage instead of the
    reduced ``PARETO_DE``) with the same sag limit (and the case's default area bounds if the front
    has the sheet area as a fourth variable).

    Parameters
    ----------
    pf : ParetoFront
        E.g. :func:`front` (``pf.material`` must be the case's default).
    points : sequence of int
        Indices of the front's sag limits to re-run (0 .. n - 1).

    Returns
    -------
    list of dict, one per point: ``point``, ``sag_limit_m`` [m], ``front_peak_m`` [m], ``full_peak_m`` [m]
    and ``rel_diff`` (front / full - 1) [-]

    Examples
    --------
    >>> pf = pareto_front("didactic", n_points=2)         # the least-sag corner and the free optimum
    >>> rows = front_check(pf, points=(1,))
    >>> rows[0]["point"], abs(rows[0]["rel_diff"]) < 1e-3
    (1, True)

    Notebook: 13_pareto_and_area.ipynb
    """
    if not isinstance(pf, ParetoFront):
        checks.error(f"pf must be a ParetoFront; got {type(pf).__name__}")
    bounds = default_area_bounds(pf.case) if pf.area else None
    rows = []
    for i in points:
        i = checks.integer("points", i, 0, len(pf.sag_limit_m) - 1)
        full = results.optimum(pf.case, sag_limit=float(pf.sag_limit_m[i]), area_bounds=bounds)
        rows.append({"point": i, "sag_limit_m": float(pf.sag_limit_m[i]), "front_peak_m": float(pf.peak_m[i]),
                     "full_peak_m": float(full.fun), "rel_diff": float(pf.peak_m[i] / full.fun - 1.0)})
    return rows


def area_for_sag_summary(case="commercial", sag_limit=None, material_name=None):
    """What sheet area makes a sag limit reachable (default 1 mm, the workbook's SAG_LIMIT) and at what peak.

    Returns
    -------
    dict with ``sag_limit_m``, ``area_m2`` (:func:`area_for_sag`), ``area_ratio`` (to the assumed
    sheet area), ``design`` (the only design meeting the limit at that area: thinnest sheets,
    lightest mass, (h1, h2, m, A)), ``peak_m`` (its peak), and ``free_area`` -- the sag-limited
    optimum with A free inside the case's area bounds (``design``, ``peak_m``, ``sag_m``,
    ``feasible``).

    Notebook: 13_pareto_and_area.ipynb
    """
    limit = results.SAG_LIMIT if sag_limit is None else checks.positive("sag_limit", sag_limit, "m")
    f = results.objective(case, material_name)
    A = area_for_sag(case, limit, material_name)
    x = np.append(f.bounds[:, 0], A)
    f4 = f.with_area((min(A, default_area_bounds(case)[0]), max(A, default_area_bounds(case)[1])))
    r = results.optimum(case, material_name, sag_limit=limit, area_bounds=default_area_bounds(case))
    return {"sag_limit_m": limit, "area_m2": A, "area_ratio": A / f.area, "design": [float(v) for v in x],
            "peak_m": float(f4(x)), "sag_m": float(f4.static_sag(x)),
            "free_area": {"area_bounds_m2": list(default_area_bounds(case)), "design": [float(v) for v in r.x],
                          "peak_m": float(r.fun), "sag_m": float(r.sag_m), "feasible": bool(r.feasible)}}


# ============================================================================ bounds
def on_bound(x, bounds, rtol=1e-3):
    """Which design variables sit on a bound: e.g. 'h1 max, m min', or '-' for none.

    A variable is on a bound when it is within ``rtol`` of the bound, relative to the bound's span.

    Notebooks: 12_design_for_service.ipynb, 14_bounds_sensitivity.ipynb
    """
    b = check_bounds(bounds)                  # ordered, non-empty spans: a zero or reversed span has no "on"
    x = checks.finite("x", x, "SI units of the design")
    if x.shape != (len(b),):
        checks.fail("x", "SI units of the design", f"have one value per bound, shape ({len(b)},)", f"shape {x.shape}")
    if len(b) > len(VARIABLES):
        checks.fail("bounds", "SI units of x", f"hold at most {len(VARIABLES)} pairs {VARIABLES}", f"{len(b)}")
    rtol = checks.real_scalar("rtol", rtol, "-", low=0.0, high=0.5, high_open=True)
    z = (x - b[:, 0]) / (b[:, 1] - b[:, 0])
    out = [f"{VARIABLES[i]} {'min' if z[i] < rtol else 'max'}" for i in range(len(x)) if z[i] < rtol or z[i] > 1 - rtol]
    return ", ".join(out) if out else "-"


BOUNDS_TOL = 1e-4   #: DE tolerance of the bounds-sensitivity re-runs (the optima's own: 1e-6)


def bounds_sensitivity(objective, result, seed=results.SEED, label="", penalty=None, tol=BOUNDS_TOL):
    """For an optimum on bounds: widen each active bound 2x (upper x2, lower /2), re-run the same
    hybrid optimiser and report how far the optimum and its peak move.

    The re-runs stop the global stage at ``tol`` (default 1e-4, the optima's own runs use 1e-6;
    Nelder-Mead then polishes as usual): on the didactic table this halves the time and changes
    the new peaks by at most 1.2e-5 relative and the new designs by at most 1.2 % (measured
    against ``tol=1e-6``), well below the moves the table reports.

    Parameters
    ----------
    objective : callable with ``.bounds`` and ``.batch`` (SupportObjective, BandObjective, AreaObjective)
    result : OptimizationResult
        The optimum found inside ``objective.bounds``.
    seed : int
    label : str
        Name of the optimum, copied into the rows.
    penalty : callable, optional
        The constraint penalty the optimum was found with (e.g. ``objective.sag_penalty(limit)``).
    tol : float
        Tolerance of the re-runs' global stage (differential evolution), > 0.

    Returns
    -------
    list of dict, one per active bound: ``optimum``, ``bound`` (e.g. 'h1 max'), ``old_bound``,
    ``new_bound`` (SI), ``x_old``, ``x_new``, ``peak_old_m``, ``peak_new_m``, ``peak_change_pct``,
    ``max_move_pct`` (largest change of a variable, % of its old value), ``on_bound_new``.

    Notebook: 14_bounds_sensitivity.ipynb
    """
    b = check_bounds(objective.bounds)
    rows = []
    active = on_bound(result.x, b)
    if active == "-":
        return rows
    for item in active.split(", "):
        name, side = item.split()
        i = VARIABLES.index(name)
        wide = b.copy()
        if side == "max":
            wide[i, 1] = 2.0 * b[i, 1]
        else:
            wide[i, 0] = 0.5 * b[i, 0]
        r = hybrid_minimize(objective, wide, seed=seed, batch=objective.batch, penalty=penalty, tol=tol,
                            screen=getattr(objective, "screen", None))
        move = np.abs(r.x - result.x) / np.abs(result.x)
        rows.append({"optimum": label, "bound": item, "old_bound": float(b[i, 1 if side == "max" else 0]),
                     "new_bound": float(wide[i, 1 if side == "max" else 0]), "x_old": [float(v) for v in result.x],
                     "x_new": [float(v) for v in r.x], "peak_old_m": float(result.fun), "peak_new_m": float(r.fun),
                     "peak_change_pct": 100.0 * (r.fun / result.fun - 1.0), "max_move_pct": 100.0 * float(move.max()),
                     "on_bound_new": on_bound(r.x, wide)})
    return rows


@lru_cache(maxsize=None)
def bounds_table(case):
    """:func:`bounds_sensitivity` of every optimum of a case that sits on a bound: the paper-style
    (25 degC, Butylic) optimum, the 1 mm sag-limited one (if feasible) and the robust optimum of
    each material over the band.

    Returns
    -------
    list of dict (rows of :func:`bounds_sensitivity`, ``optimum`` naming the optimum)

    Notebook: 14_bounds_sensitivity.ipynb
    """
    rows = []
    f = results.objective(case)
    rows += bounds_sensitivity(f, results.optimum(case), label="25 °C optimum (Butylic)")
    con = results.optimum(case, sag_limit=results.SAG_LIMIT)
    if con.feasible:
        rows += bounds_sensitivity(f, con, label="sag ≤ 1 mm (Butylic)", penalty=f.sag_penalty(results.SAG_LIMIT))
    for mat in MATERIALS:
        rows += bounds_sensitivity(band_objective(case, mat), robust_optimum(case, mat), label=f"robust ({mat})")
    return rows


# ============================================================================ sheet strain
def sheet_strain(case, x, material_name=None, temperature_K=None):
    """Dynamic shear strain amplitude of each sheet under the unbalance load: the relative
    displacement across the sheet (the semi-major axis of its orbit) divided by its thickness,
    on the speed grid, from the exact low-rank GEP response and the supports' back-substitution
    (:meth:`rotorlib.supports.ChainSupport.internal_motion`).

    Parameters
    ----------
    case : {'didactic', 'commercial'}
    x : (h1 [m], h2 [m], m [kg]) or (h1, h2, m, A [m^2])
    material_name : str, optional
    temperature_K : float, optional

    Returns
    -------
    dict with ``strain`` (nf, n_supports, 2) [-] (sheet 1, sheet 2), ``max_strain`` [-],
    ``max_strain_rpm``, ``max_sheet`` ((support, sheet) indices), ``strain_at_peak`` (n_supports, 2) at
    the speed of the peak probe amplitude, ``peak_rpm``, ``limit`` (``STRAIN_LIMIT``) and
    ``exceeds`` (bool).

    Notebook: 12_design_for_service.ipynb
    """
    from ..units import rad_s_to_rpm
    f = results.objective(case, material_name, temperature_K)
    x = np.asarray(x, dtype=float)
    if x.shape == (4,):
        area = checks.positive("x: A", x[3], "m^2")
        h = x[:2]
        x3 = np.array([x[0] * f.area / area, x[1] * f.area / area, x[2]])   # same dynamics (AreaObjective)
        f.check_design(x3)
    else:
        x3 = f.check_design(x)
        if x3.ndim != 1:
            checks.error(f"x must be one design, shape (3,) or (4,); got shape {x3.shape}")
        h = x3[:2]
    q, xU = f.response(x3)
    sup = f.support(x3)
    out = np.empty((len(f.omega), f.n_supports, 2))
    for j in range(f.n_supports):
        inner = sup.internal_motion(f.omega, xU[:, 2 * j:2 * j + 2])          # (nf, 2 masses, 2)
        rel = (inner[:, 0] - inner[:, 1], inner[:, 1])                        # across sheet 1, sheet 2
        for s in range(2):
            out[:, j, s] = orbit_semi_major(rel[s]) / h[s]
    i, j, s = np.unravel_index(np.argmax(out), out.shape)
    amp = np.max(np.abs(q), axis=1)
    ip = int(np.argmax(amp))
    mx = float(out[i, j, s])
    return {"strain": out, "max_strain": mx, "max_strain_rpm": float(rad_s_to_rpm(f.omega[i])),
            "max_sheet": (int(j), int(s)), "strain_at_peak": out[ip], "peak_rpm": float(rad_s_to_rpm(f.omega[ip])),
            "limit": STRAIN_LIMIT, "exceeds": bool(mx > STRAIN_LIMIT)}


def orbit_semi_major(d):
    """Semi-major axis [m] of the elliptical orbit of the phasors d (..., 2) = (x, z):
    max over t of |Re(d e^{i Omega t})| = sqrt((|dx|^2 + |dz|^2 + |dx^2 + dz^2|) / 2).

    Notebook: 12_design_for_service.ipynb
    """
    d = checks.finite_complex("d", d, "m")
    if d.ndim == 0 or d.shape[-1] != 2:
        checks.fail("d", "m", "have a last axis of 2 phasors (x, z)", f"shape {d.shape}")
    a, b = d[..., 0], d[..., 1]
    # scaled by the larger amplitude so that squares of huge phasors do not overflow
    s = np.maximum(np.maximum(np.abs(a), np.abs(b)), np.finfo(float).tiny)
    a, b = a / s, b / s
    return s * np.sqrt(0.5 * (np.abs(a) ** 2 + np.abs(b) ** 2 + np.abs(a * a + b * b)))

