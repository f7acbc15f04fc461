"""The screened global stage (``hybrid_minimize(..., screen=...)``) changes the cost, never the result.

``screen`` lets the differential evolution reject a trial from a cheap lower bound of its objective
(the peak over a subset of the speeds, or over the band's edge temperatures, then over every speed
around that peak) instead of its exact
value. Since DE only keeps exact values, the optimum, its value and the evaluation counts must be the
same bit for bit as without ``screen`` -- checked here against the unscreened run on the paper's
objectives (nominal, sag-penalised, four-variable and band), and the lower bounds checked against the
exact values they bound.
"""
import numpy as np
import pytest

from rotorlib.optimize import hybrid_minimize
from rotorlib.paper import design, results
from rotorlib.paper.objective import SCREEN_STRIDE

SMALL = dict(popsize=6, maxiter=25, tol=1e-4)     # a short global stage: the comparison, not the optimum


def _same(a, b):
    assert np.array_equal(a.x, b.x) and a.fun == b.fun
    assert np.array_equal(a.x_global, b.x_global) and a.fun_global == b.fun_global
    assert (a.nfev_global, a.nfev_local) == (b.nfev_global, b.nfev_local)


@pytest.mark.parametrize("case", ["didactic", "commercial"])
def test_screened_optimum_is_bit_identical(case):
    f = results.objective(case)
    plain = hybrid_minimize(f, f.bounds, seed=3, batch=f.batch, **SMALL)
    screened = hybrid_minimize(f, f.bounds, seed=3, batch=f.batch, screen=f.screen, **SMALL)
    _same(plain, screened)


def test_screened_sag_limited_and_area_optimum_are_bit_identical():
    f = results.objective("didactic")
    g = f.sag_penalty(2e-3)
    _same(hybrid_minimize(f, f.bounds, seed=5, batch=f.batch, penalty=g, **SMALL),
          hybrid_minimize(f, f.bounds, seed=5, batch=f.batch, penalty=g, screen=f.screen, **SMALL))
    f4 = design.design_objective("commercial", area_bounds=design.default_area_bounds("commercial"))
    g4 = f4.sag_penalty(1e-3)
    _same(hybrid_minimize(f4, f4.bounds, seed=7, batch=f4.batch, penalty=g4, **SMALL),
          hybrid_minimize(f4, f4.bounds, seed=7, batch=f4.batch, penalty=g4, screen=f4.screen, **SMALL))


def test_screened_robust_optimum_is_bit_identical():
    F = design.band_objective("didactic", "Neoprene")
    _same(hybrid_minimize(F, F.bounds, seed=11, batch=F.batch, **SMALL),
          hybrid_minimize(F, F.bounds, seed=11, batch=F.batch, screen=F.screen, **SMALL))


@pytest.mark.parametrize("band", [False, True])
def test_screen_bounds_are_lower_bounds(band):
    f = design.band_objective("commercial") if band else results.objective("commercial")
    rng = np.random.default_rng(0)
    b = f.bounds
    X = b[:, :1] + (b[:, 1:] - b[:, :1]) * rng.random((3, 200))
    exact = f.batch(X)
    ceiling = exact * rng.uniform(0.5, 1.2, 200)           # some trials beat their ceiling, most do not
    v, ok = f.screen(X, ceiling)
    assert np.array_equal(v[ok], exact[ok])                 # exact where flagged
    assert np.all(v[~ok] > ceiling[~ok]) and np.all(v[~ok] <= exact[~ok])   # else a lower bound above the ceiling
    assert (~ok).sum() > 20                                  # ... and the screen does reject cheaply


@pytest.mark.parametrize("band", [False, True])
def test_second_stage_proves_rejections_a_hair_above_the_ceiling(band):
    """The screens' second stage (every grid speed around the coarse peak, at the band's highest coarse
    temperature) finds the exact peak of almost every design: a trial 1e-9 above its ceiling -- a late
    generation of the differential evolution -- is rejected without its exact value, by a bound that is
    that value bit for bit and never above it."""
    f = design.band_objective("commercial") if band else results.objective("commercial")
    rng = np.random.default_rng(1)
    b = f.bounds
    X = b[:, :1] + (b[:, 1:] - b[:, :1]) * rng.random((3, 200))
    exact = f.batch(X)
    ceiling = exact * (1.0 - 1e-9)
    v, ok = f.screen(X, ceiling)
    assert np.array_equal(v[ok], exact[ok])
    assert np.all(v[~ok] > ceiling[~ok]) and np.all(v[~ok] <= exact[~ok])
    assert (~ok).mean() > 0.9                # the strided first stage alone mostly lies below such a ceiling
    assert np.mean(v[~ok] == exact[~ok]) > 0.9


def test_a_screen_that_cannot_prove_a_rejection_is_overruled():
    """A screen that returns a non-proving bound (value <= ceiling flagged inexact) is re-evaluated exactly."""
    f = results.objective("didactic")

    def lazy(X, ceiling):
        return np.zeros(X.shape[1]), np.zeros(X.shape[1], bool)     # 'bounds' of 0 m prove nothing

    _same(hybrid_minimize(f, f.bounds, seed=3, batch=f.batch, **SMALL),
          hybrid_minimize(f, f.bounds, seed=3, batch=f.batch, screen=lazy, **SMALL))


def test_a_bad_screen_is_named():
    f = results.objective("didactic")
    with pytest.raises(ValueError, match="screen"):
        hybrid_minimize(f, f.bounds, seed=3, batch=f.batch, screen=lambda X, c: X[0], **SMALL)
    with pytest.raises(TypeError, match="screen"):
        hybrid_minimize(f, f.bounds, seed=3, batch=f.batch, screen=3, **SMALL)


def test_band_screen_edge_peaks_are_the_coarse_grid_edge_columns():
    """The band screen's fourth stage computes the exact peaks at the band's edges first and hands them to
    the worst-case evaluation: the coarse grid built around them is the one computed whole, bit for bit."""
    F = design.band_objective("commercial", "Neoprene")
    rng = np.random.default_rng(2)
    b = F.bounds
    X = b[:, :1] + (b[:, 1:] - b[:, :1]) * rng.random((3, 9))
    whole = F._coarse(X)
    edges = F._edge_peaks(X)
    assert np.array_equal(edges, whole[:, [0, -1]])
    assert np.array_equal(F._coarse(X, edges=edges), whole)
    assert np.array_equal(F._worst(X, edges=edges)[0], F._worst(X)[0])
    # ... and with the inner temperatures' strided peaks (the fourth stage's), only the other speeds computed
    h = (X[0][:, None, None], X[1][:, None, None], X[2][:, None, None])
    strided = F.base._peak_fast(*h, F.GA[None, 1:-1], stride=SCREEN_STRIDE)
    rest = F.base._peak_fast(*h, F.GA[None, 1:-1], stride=SCREEN_STRIDE, skip=True)
    assert np.all(rest <= whole[:, 1:-1]) and np.all(strided <= whole[:, 1:-1])
    assert np.array_equal(np.maximum(strided, rest), whole[:, 1:-1])
    assert np.array_equal(F._coarse(X, edges=edges, strided=strided), whole)
