"""The fast Campbell surface (rotorlib.modal.campbell_surface) equals a dense modal analysis at every point.

campbell_surface splits an isotropic system on the eigenspaces of a quarter turn about the shaft axis
(backward and forward circular orbits), solves each half densely at every SURFACE_ANCHOR_STEP-th trial
frequency and follows the lowest modes by Newton's method in between. The reference here is what the
surface was before: modal_analysis(method="dense") at every grid point (numpy eig of the full 2 N state
matrix, whirl from the orbit of each mode, degenerate eigenspaces given a basis by whirl_basis).

Cost: the reference is ~20 ms a point; the grids here are small (a 13-point trial grid still has two
continued intervals between three anchors) and the Fig. 5 rows themselves are checked against the stored
surface in tests/test_stored_results.py.
"""
import numpy as np
import pytest
from threadpoolctl import threadpool_limits

import rotorlib.modal as modal
from rotorlib.paper import cases, stored
from rotorlib.paper.figures.campbell import FIG5_TRIAL_HZ
from rotorlib.threads import set_limit
from rotorlib.units import hz_to_rad_s, rpm_to_rad_s
from tests.conftest import scrambling

# one xdist worker runs this module's tests one after another (`--dist loadgroup`), so that the module's shared
# fixtures and caches are computed once in the full run rather than once per worker or per interleaving
pytestmark = pytest.mark.xdist_group("test_campbell_surface")

TRIAL = hz_to_rad_s(FIG5_TRIAL_HZ[:13])   #: Fig. 5's spacing, 2-42 Hz: anchors at points 0, 6, 12, two continued intervals


@pytest.fixture(scope="module")
def ve():
    """The didactic rotor on the Fig. 5 VE supports (the paper-style optimum)."""
    return cases.system("didactic", "ve", design=tuple(stored.get("optimum.didactic.Butylic").x))


def reference(system, spins, trial, n_modes=8):
    """(frequencies, whirl) of modal_analysis(method='dense') at every grid point."""
    f = np.full((len(spins), len(trial), n_modes), np.nan)
    w = np.full(f.shape, "", dtype=object)
    for i, s in enumerate(spins):
        for j, om in enumerate(trial):
            m = modal.modal_analysis(system, s, trial_omega=om, n_modes=n_modes, method="dense")
            f[i, j, :len(m.eigenvalues)], w[i, j, :len(m.eigenvalues)] = m.damped_frequency, m.whirl
    return f, w


@pytest.fixture(scope="module")
def ref(ve):
    spins = rpm_to_rad_s([0.0, 6000.0])
    return spins, reference(ve, spins, TRIAL)


def test_fast_surface_equals_dense_modal_analysis(ve, ref):
    """At rest (every pair double) and at 6000 rpm (pairs split), on anchors and continued points."""
    spins, (f, w) = ref
    modal._LAST_SURFACE["fallbacks"] = 0
    surf = modal.campbell_surface(ve, spins, TRIAL)
    np.testing.assert_allclose(surf.frequencies, f, rtol=1e-9)
    assert (surf.whirl == w).all()
    assert modal._LAST_SURFACE["fallbacks"] == 0          # the continuation carried every interval
    assert list(surf.whirl[0, 5]) == ["backward", "forward"] * 4     # at rest: one of each per pair
    assert len(set(surf.whirl[1].ravel())) == 2


def test_labels_do_not_depend_on_the_reference_basis(ve, ref, monkeypatch):
    """The dense reference with a scrambled (random, nearly parallel) basis in every degenerate eigenspace
    still gives the fast surface's labels at rest: both are fixed by the eigenspace, not by LAPACK's basis."""
    monkeypatch.setattr(modal, "_modes_dense", scrambling(modal._modes_dense, np.random.default_rng(5)))
    f, w = reference(ve, [0.0], TRIAL[::4])
    surf = modal.campbell_surface(ve, [0.0], TRIAL[::4])
    np.testing.assert_allclose(surf.frequencies, f, rtol=1e-9)
    assert (surf.whirl == w).all() and (ref[1][1][0, ::4] == w[0]).all()


def test_the_split_is_exact_on_a_random_isotropic_pencil():
    """Algebra of the split, independent of the rotor: a random QEP that commutes with the quarter turn
    (X_aa = X_bb, X_ab = -X_ba on each pair) has the union of its halves' eigenvalues, and one that
    does not commute is refused."""
    rng = np.random.default_rng(1)
    n = 5
    a, b = np.arange(0, 2 * n, 2), np.arange(1, 2 * n, 2)

    def iso(P, Q):
        X = np.zeros((2 * n, 2 * n), dtype=complex)
        X[np.ix_(a, a)] = X[np.ix_(b, b)] = P
        X[np.ix_(a, b)], X[np.ix_(b, a)] = Q, -Q
        return X
    G = rng.standard_normal((n, n))
    M = iso(np.eye(n) * 2 + 0.1 * (G + G.T), 0.05 * (G - G.T))
    C = iso(0.1 * rng.standard_normal((n, n)), rng.standard_normal((n, n)))
    K = iso(rng.standard_normal((n, n)) + 1j * rng.standard_normal((n, n)), rng.standard_normal((n, n)))

    def eig(M, C, K):
        m = M.shape[0]
        A = np.block([[np.zeros((m, m)), np.eye(m)], [-np.linalg.solve(M, K), -np.linalg.solve(M, C)]])
        return np.sort_complex(np.linalg.eigvals(A))
    halves = [modal._split((a, b), X) for X in (M, C, K)]
    both = np.sort_complex(np.concatenate([eig(*(h[k] for h in halves)) for k in range(2)]))
    np.testing.assert_allclose(both, eig(M, C, K), rtol=1e-9, atol=1e-12)
    K2 = K.copy()
    K2[0, 0] += 1e-6 * abs(K).max()
    assert modal._split((a, b), K2) is None


def test_an_anisotropic_system_takes_the_dense_path():
    """The journal bearing in the VE support is anisotropic: no quarter turn commutes with it, and the
    surface is modal_analysis's at every point."""
    s = cases.system("commercial", "journal_ve", design=(0.01, 0.01, 20.0))
    spin, trial = rpm_to_rad_s([1500.0]), hz_to_rad_s([20.0, 40.0])
    M, C, K = modal.system_matrices(s, float(spin[0]), float(trial[0]))
    assert all(modal._split(p, K) is None or modal._split(p, C) is None for p in modal._quarter_turn_pairs(s))
    surf = modal.campbell_surface(s, spin, trial, n_modes=4)
    f, w = reference(s, spin, trial, n_modes=4)
    np.testing.assert_allclose(surf.frequencies, f, rtol=1e-9)
    assert (surf.whirl == w).all()


def test_a_failed_interval_is_solved_densely(ve, ref, monkeypatch):
    """The safety net catches a followed pool that misses a mode: a pool without its lowest mode fails the
    check at the next anchor, and those points are solved densely (same surface)."""
    spins, (f, w) = ref
    follow = modal._follow

    def lossy(half, order, lam0, X0, a, b, hist):
        got = follow(half, order, lam0[1:], X0[:, 1:], a, b, [])
        return got
    monkeypatch.setattr(modal, "_follow", lossy)
    modal._LAST_SURFACE["fallbacks"] = 0
    surf = modal.campbell_surface(ve, spins[1:], TRIAL)
    assert modal._LAST_SURFACE["fallbacks"] == 2 * 10      # both halves, every continued point (12 - 2 anchors)
    np.testing.assert_allclose(surf.frequencies, f[1:], rtol=1e-9)
    assert (surf.whirl == w[1:]).all()


@pytest.mark.parametrize("threads", [1, 2])
def test_same_surface_with_one_and_two_blas_threads(ve, ref, threads):
    """At 6000 rpm on the first seven trial frequencies (two anchors, five continued points)."""
    spins, (f, w) = ref
    old = set_limit(threads)
    try:
        with threadpool_limits(threads):
            surf = modal.campbell_surface(ve, spins[1:], TRIAL[:7])
    finally:
        set_limit(old)
    np.testing.assert_allclose(surf.frequencies, f[1:, :7], rtol=1e-9)
    assert (surf.whirl == w[1:, :7]).all()


def test_unsorted_and_repeated_trial_frequencies(ve, ref):
    spins, (f, w) = ref
    perm = np.random.default_rng(2).permutation(len(TRIAL))
    surf = modal.campbell_surface(ve, spins[1:], TRIAL[perm])
    np.testing.assert_allclose(surf.frequencies[0], f[1, perm], rtol=1e-9)
    assert (surf.whirl[0] == w[1, perm]).all()
    rep = modal.campbell_surface(ve, spins[1:], TRIAL[[3, 3, 4]])
    np.testing.assert_allclose(rep.frequencies[0], f[1, [3, 3, 4]], rtol=1e-9)


def test_bad_n_modes(ve):
    with pytest.raises(ValueError, match="n_modes"):
        modal.campbell_surface(ve, [0.0], TRIAL, n_modes=0)
