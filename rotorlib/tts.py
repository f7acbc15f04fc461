"""Model-free time-temperature shifting: the shift factor of each isotherm found by overlapping
neighbouring isotherms, without any model of the modulus or of its temperature dependence.

For two neighbouring isotherms (colder a, warmer b) the horizontal shift d [decades] is the one
that best overlaps the curves log10 G'(log10 f) and log10 G''(log10 f) of b, moved by d, with those
of a: the mean squared difference (linear interpolation, both ways, over the overlap only) is
minimised on a 0.01-decade grid and refined by a bounded scalar search. d = log10 a_b - log10 a_a
in the convention of Eq. (3) (reduced frequency f a(T)); the shifts add up along the chain from
the reference isotherm (log10 a = 0 there). A check of the WLF law (Eq. 2) that the fit never sees.

Notebook: 17_your_material.ipynb
"""
import numpy as np
from scipy.optimize import minimize_scalar

from . import checks

MAX_SHIFT = 12.0        #: largest shift between neighbouring isotherms searched [decades]
MIN_OVERLAP = 3         #: least number of points of each isotherm inside the other's range


def _cost(d, la, ya, lb, yb):
    """Mean squared mismatch of curve b moved by d onto curve a (both ways), for an array of shifts d;
    inf where either overlap has fewer than MIN_OVERLAP points."""
    d = np.atleast_1d(np.asarray(d, dtype=float))[:, None]
    tot = np.zeros(d.shape[0])
    n = np.zeros(d.shape[0])
    ok = np.ones(d.shape[0], dtype=bool)
    for lx, y, lref, yref, sgn in ((lb, yb, la, ya, 1.0), (la, ya, lb, yb, -1.0)):
        x = lx[None, :] + sgn * d                               # (G, n)
        inside = (x >= lref[0]) & (x <= lref[-1])
        cnt = inside.sum(axis=1)
        ok &= cnt >= MIN_OVERLAP
        for k in range(y.shape[1]):
            diff = y[None, :, k] - np.interp(x, lref, yref[:, k])
            tot += np.sum(np.where(inside, diff * diff, 0.0), axis=1)
        n += cnt
    with np.errstate(invalid="ignore", divide="ignore"):
        return np.where(ok, tot / np.maximum(n, 1), np.inf)


def overlap_shift(log10_f_a, y_a, log10_f_b, y_b):
    """Shift d [decades] that overlaps isotherm b, moved to log10 f + d, with isotherm a.

    Parameters
    ----------
    log10_f_a, log10_f_b : array_like
        log10 of the frequencies [Hz] of each isotherm's points.
    y_a, y_b : array_like
        (n, k) curves at those points, e.g. columns log10 G' and log10 G'' [log10 Pa].

    Returns
    -------
    (float, float)
        d [decades] (NaN where no shift gives an overlap of :data:`MIN_OVERLAP` points each way)
        and the rms mismatch there [decades].

    Examples
    --------
    >>> lf = np.linspace(-1, 2, 10)
    >>> d, rms = overlap_shift(lf, np.c_[np.tanh(lf)], lf, np.c_[np.tanh(lf - 0.7)])
    >>> round(d, 3), rms < 1e-2
    (-0.7, True)

    Notebook: 17_your_material.ipynb
    """
    la, lb = (checks.finite(n, v, "-") for n, v in (("log10_f_a", log10_f_a), ("log10_f_b", log10_f_b)))
    ya, yb = (np.atleast_2d(checks.finite(n, v, "-").T).T for n, v in (("y_a", y_a), ("y_b", y_b)))
    ia, ib = np.argsort(la), np.argsort(lb)
    la, ya, lb, yb = la[ia], ya[ia], lb[ib], yb[ib]
    grid = np.arange(-MAX_SHIFT, MAX_SHIFT + 1e-9, 0.01)
    c = _cost(grid, la, ya, lb, yb)
    if not np.isfinite(c).any():
        return float("nan"), float("nan")
    d0 = grid[int(np.argmin(c))]
    def refine(v):          # finite everywhere (an edge of the overlap would give inf, and golden search NaN)
        c1 = float(_cost(v, la, ya, lb, yb)[0])
        return c1 if np.isfinite(c1) else 1e300

    r = minimize_scalar(refine, bounds=(d0 - 0.01, d0 + 0.01), method="bounded",
                        options=dict(xatol=1e-5))
    d, cost = (float(r.x), float(r.fun)) if r.fun <= c.min() else (float(d0), float(c.min()))
    return d, float(np.sqrt(cost / ya.shape[1]))


def shift_isotherms(frequency_hz, storage_pa, loss_pa, isotherm, reference):
    """Model-free log10 shift factor of every isotherm, by overlapping neighbours (module docstring).

    Parameters
    ----------
    frequency_hz, storage_pa, loss_pa : array_like
        Points [Hz], [Pa], [Pa], all > 0.
    isotherm : array_like of int
        Isotherm index of each point, 0, 1, ... in increasing temperature.
    reference : int
        Isotherm whose log10 a is 0.

    Returns
    -------
    (ndarray, ndarray)
        log10 a [-] per isotherm (Eq. 3 convention: reduced frequency f a; warmer: a < 1), and the
        rms mismatch [decades] of each neighbour pair (isotherm k with k + 1; length n_iso - 1).

    Examples
    --------
    >>> from rotorlib.viscoelastic import material_example
    >>> m = material_example()
    >>> f = np.tile(np.logspace(-1, 2, 10), 3); T = np.repeat([273.15, 283.15, 293.15], 10)
    >>> G = np.concatenate([m.shear_modulus(2 * np.pi * f[:10], t) for t in (273.15, 283.15, 293.15)])
    >>> la, _ = shift_isotherms(f, G.real, G.imag, np.repeat([0, 1, 2], 10), reference=0)
    >>> exact = [m.log10_shift_factor(t) - m.log10_shift_factor(273.15) for t in (273.15, 283.15, 293.15)]
    >>> bool(np.allclose(la, exact, atol=0.02))
    True

    Notebook: 17_your_material.ipynb
    """
    f = checks.positive("frequency_hz", frequency_hz, "Hz")
    gs = checks.positive("storage_pa", storage_pa, "Pa")
    gl = checks.positive("loss_pa", loss_pa, "Pa")
    iso = np.asarray(isotherm)
    n = int(iso.max()) + 1
    ref = checks.integer("reference", reference, 0, n - 1, count=False)
    curves = []
    for k in range(n):
        sel = iso == k
        curves.append((np.log10(f[sel]), np.c_[np.log10(gs[sel]), np.log10(gl[sel])]))
    d = np.empty(n - 1)
    rms = np.empty(n - 1)
    for k in range(n - 1):
        d[k], rms[k] = overlap_shift(curves[k][0], curves[k][1], curves[k + 1][0], curves[k + 1][1])
    la = np.concatenate([[0.0], np.cumsum(d)])
    return la - la[ref], rms
