"""Hybrid optimiser (Eq. 37-39): the didactic optimum against a brute-force grid, seed
reproducibility, the objective against the direct DOF-addition response, and the optimiser
on functions with known minima.

Notebook: 08_optimization.ipynb
"""
import numpy as np
import pytest

import rotorlib.paper as paper
from rotorlib.optimize import hybrid_minimize
from rotorlib.paper import results


@pytest.fixture(scope="module")
def objective():
    return results.objective("didactic")


def test_optimum_beats_every_point_of_a_coarse_grid(objective, didactic_optimum):
    """6 x 6 x 6 designs spanning the bounds (corners included), evaluated with .batch."""
    b = objective.bounds
    axes = [np.linspace(lo, hi, 6) for lo, hi in b]
    X = np.array(np.meshgrid(*axes, indexing="ij")).reshape(3, -1)
    F = objective.batch(X)
    assert F.shape == (216,) and np.all(np.isfinite(F))
    assert didactic_optimum.fun <= F.min()
    assert np.all((didactic_optimum.x >= b[:, 0]) & (didactic_optimum.x <= b[:, 1]))
    # batch and single calls agree (the grid minimum is a real objective value)
    i = int(np.argmin(F))
    assert objective(X[:, i]) == pytest.approx(F[i], rel=1e-12)
    assert objective(didactic_optimum.x) == didactic_optimum.fun
    assert didactic_optimum.fun <= didactic_optimum.fun_global


def test_seed_reproduces_the_optimum_bit_for_bit(didactic_optimum):
    """A fresh SupportObjective and the same seed give the identical design and value."""
    f = paper.didactic_objective()
    r = hybrid_minimize(f, f.bounds, seed=results.SEED, batch=f.batch)
    assert np.array_equal(r.x, didactic_optimum.x)
    assert r.fun == didactic_optimum.fun
    assert r.nfev_global == didactic_optimum.nfev_global and r.nfev_local == didactic_optimum.nfev_local


def test_objective_is_the_direct_dof_addition_peak(didactic_optimum, didactic_direct):
    """f(x) = max over the grid of max(|u|, |w|) at the probe, here from the DOF-addition
    system solved directly (conftest: didactic_direct['ve_opt'] uses the optimum design)."""
    peak = np.max(didactic_direct["ve_opt"].amplitude)
    assert didactic_optimum.fun == pytest.approx(peak, rel=1e-8)


def test_nfev_counts_population_members():
    """With a vectorised batch, nfev_global counts designs evaluated, not batch calls."""
    f = paper.didactic_objective()
    seen = [0]

    def batch(X):
        seen[0] += X.shape[1]
        return f.batch(X)

    r = hybrid_minimize(f, f.bounds, seed=1, batch=batch, maxiter=5)
    assert r.nfev_global == seen[0]
    assert r.nfev_local > 0


def test_sag_constrained_optimum_respects_the_limit(objective):
    """Penalty route (data/assumptions.csv: sag <= 1 mm): the constrained optimum is feasible, costs
    amplitude against the unconstrained one, and objective.static_sag agrees with the
    RotorSystem's own static sag (weight share / springs-in-series stiffness)."""
    limit = 1e-3
    con = results.optimum("didactic", sag_limit=limit)
    free = results.optimum("didactic")
    assert objective.static_sag(con.x) <= limit * (1 + 1e-6)
    assert objective.static_sag(free.x) > limit          # the paper-style optimum sags more
    assert con.fun >= free.fun
    s = paper.system("didactic", "ve", design=tuple(con.x))
    assert np.max(s.static_sag()) == pytest.approx(objective.static_sag(con.x), rel=1e-9)


def test_hybrid_minimize_finds_known_minima():
    """Interior minimum of a shifted, badly scaled quadratic, and a minimum on a bound."""
    c = np.array([3e-3, 0.7, 12.0])
    scale = np.array([1e-3, 1.0, 10.0])
    bounds = [(1e-3, 2e-2), (0.0, 1.0), (0.5, 20.0)]
    f = lambda x: 1.0 + float(np.sum(((np.asarray(x) - c) / scale) ** 2))  # noqa: E731
    r = hybrid_minimize(f, bounds, seed=3)
    np.testing.assert_allclose(r.x, c, rtol=1e-3)
    assert r.fun == pytest.approx(1.0, abs=1e-5)
    g = lambda x: float(x[0] + (x[1] - 0.2) ** 2)  # noqa: E731  minimum at x0 = lower bound
    r = hybrid_minimize(g, [(2.0, 5.0), (-1.0, 1.0)], seed=3)
    assert r.x[0] == pytest.approx(2.0, abs=1e-4) and r.x[1] == pytest.approx(0.2, abs=1e-3)
