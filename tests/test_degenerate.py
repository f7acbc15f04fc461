"""Degenerate eigenspaces: results must not depend on the basis the eigensolver returns inside them.

At zero spin an isotropic rotor's modes come in equal-frequency pairs; inside such a pair LAPACK
may return any basis (which one depends on the BLAS build, the CPU kernel and the thread count).
These tests force the worst case -- a random, non-orthogonal mix of every degenerate eigenspace --
and check the Campbell diagram, the whirl labels and the tracked branches against an independent
dense solve sorted per row (numpy eig of the state matrix, whirl from the orbit of each mode).

Cost: the dense reference (one eig of the 2N state matrix per system and spin) is computed once per
test process and shared by the parametrized tests (``_reference``); a scrambled basis exists only where
the spectrum is degenerate, and ``test_the_old_tracking_fails_on_the_scramble`` shows that the scramble
used here still catches the per-vector tracking campbell had before it tracked eigenspaces.
"""
import functools

import numpy as np
import pytest
import scipy.linalg as sla
from threadpoolctl import threadpool_limits

import rotorlib.modal as modal
from rotorlib import rotor_example
from rotorlib.threads import set_limit
from rotorlib.paper import cases
from rotorlib.units import rpm_to_rad_s
from tests.conftest import scramble_degenerate as _mix, scrambling

# one xdist worker runs this module's tests one after another (`--dist loadgroup`), so that the module's shared
# fixtures and caches are computed once in the full run rather than once per worker or per interleaving
pytestmark = pytest.mark.xdist_group("test_degenerate")

SPINS = rpm_to_rad_s(np.linspace(0.0, 15000.0, 31))     # notebook 05's grid
COARSE = SPINS[::3]          # the property tests' grid, every 1500 rpm (0 rpm, where pairs are double, first)


@pytest.fixture
def scrambled_solver(monkeypatch):
    """The dense and shift-invert solvers return a scrambled basis inside every degenerate eigenspace."""
    rng = np.random.default_rng(7)
    monkeypatch.setattr(modal, "_modes_dense", scrambling(modal._modes_dense, rng))
    monkeypatch.setattr(modal, "_modes_shift_invert", scrambling(modal._modes_shift_invert, rng))


def scramble_modal_analysis(monkeypatch, seed=11):
    """Make modal_analysis itself return a scrambled basis inside every degenerate eigenspace (campbell's input)."""
    rng = np.random.default_rng(seed)
    orig = modal.modal_analysis

    def mixed(system, *a, **k):
        m = orig(system, *a, **k)
        shapes = _mix(m.eigenvalues, m.shapes, rng)
        return modal.Modes(m.spin, m.eigenvalues, shapes, modal._whirl(system, shapes))
    monkeypatch.setattr(modal, "modal_analysis", mixed)


@pytest.fixture
def scrambled_modes(monkeypatch):
    """modal_analysis itself returns a scrambled basis inside every degenerate eigenspace (campbell's input)."""
    scramble_modal_analysis(monkeypatch)


def dense_reference(system, spin, n):
    """The n lowest positive-frequency modes from numpy eig of the state matrix: (wd [rad/s], whirl)."""
    return _dense_modes(system, spin, n)


def _dense_modes(system, spin, n):
    M, C, K = modal.system_matrices(system, spin)
    if not (np.any(C.imag) or np.any(K.imag)):      # viscous supports: a real state matrix (LAPACK's real solver)
        C, K = C.real, K.real
    N = M.shape[0]
    A = np.block([[np.zeros((N, N)), np.eye(N)], [-np.linalg.solve(M, K), -np.linalg.solve(M, C)]])
    lam, V = sla.eig(A)
    keep = lam.imag > 1e-3
    lam, V = lam[keep], V[:N, keep]
    o = np.argsort(lam.imag)[:n]
    nr = system.rotor.n_dof
    U, W = V[0:nr:4, o], V[1:nr:4, o]
    fwd = np.sum(np.abs(W + 1j * U) ** 2, axis=0) >= np.sum(np.abs(W - 1j * U) ** 2, axis=0)
    return lam[o].imag, np.where(fwd, "forward", "backward")


N_REF = 10   #: modes of the cached dense reference: n_modes + 4 for the largest n_modes used here (6)


@functools.lru_cache(maxsize=None)
def _reference_system(name):
    """SYSTEMS[name](), built once per process for the reference (the tests build their own)."""
    return SYSTEMS[name]()


@functools.lru_cache(maxsize=None)
def _reference(name, spin):
    """The N_REF lowest dense modes of SYSTEMS[name] at ``spin`` [rad/s], computed once per process."""
    return _dense_modes(_reference_system(name), spin, N_REF)


def dense_rows(name, spins, n):
    """The n lowest dense frequencies [rad/s] of SYSTEMS[name] at each spin (cached)."""
    return [_reference(name, float(s))[0][:n] for s in spins]


def branch_reference(name, spins, n):
    """Per row, the k-th lowest forward and k-th lowest backward frequency of the dense reference
    (the n + 4 lowest modes, so that a tracked branch that leaves the lowest n is still there)."""
    assert n + 4 <= N_REF
    out = []
    for s in spins:
        f, w = (a[:n + 4] for a in _reference(name, float(s)))
        out.append({"forward": np.sort(f[w == "forward"]), "backward": np.sort(f[w == "backward"])})
    return out


def _isotropic_example():
    from rotorlib import LinearBearing, RotorSystem
    s = rotor_example()
    b = LinearBearing(kxx=6e7, cxx=0.0)
    return RotorSystem(s.rotor, [(0.1, b), (1.1, b)], s.unbalances, probes=s.probes)


SYSTEMS = {"didactic roller": lambda: cases.system("didactic", "roller"),
           "isotropic example (undamped)": _isotropic_example,
           "anisotropic example": rotor_example}


@pytest.mark.parametrize("name", list(SYSTEMS))
@pytest.mark.parametrize("method", ["dense", "shift-invert"])
def test_campbell_ignores_the_basis_of_degenerate_eigenspaces(name, method, scrambled_solver):
    s = SYSTEMS[name]()
    f, w = modal.campbell(s, COARSE, n_modes=6, method=method)
    ref = branch_reference(name, COARSE, 6)
    for i in range(1, len(COARSE)):
        for j in range(6):
            # each column keeps one whirl direction and is the k-th branch of that direction
            fr = ref[i][w[i, j]]
            assert np.min(np.abs(fr - f[i, j])) <= 1e-9 * f[i, j], (name, i, j)
    for j in range(6):
        assert len(set(w[1:, j])) == 1, (name, j, w[:, j])       # a column never changes whirl
    # row by row the tracked set is the dense set (no mode five times higher slips in)
    for i, fd in enumerate(dense_rows(name, COARSE, 6)):
        np.testing.assert_allclose(np.sort(f[i]), fd, rtol=1e-9)


@pytest.mark.parametrize("name", list(SYSTEMS))
def test_campbell_tracking_is_basis_free(name, scrambled_modes):
    s = SYSTEMS[name]()
    f, w = modal.campbell(s, COARSE, n_modes=6, method="dense")
    for i, fd in enumerate(dense_rows(name, COARSE, 6)):
        np.testing.assert_allclose(np.sort(f[i]), fd, rtol=1e-9)
    for j in range(6):
        assert len(set(w[1:, j])) == 1, (name, j, w[:, j])


def _per_vector_campbell(system, spins, n_modes):
    """campbell as it was before it tracked eigenspaces: column j follows one eigenvector by MAC
    (Hungarian assignment against the previous spin's vectors) and takes that vector's whirl."""
    from scipy.optimize import linear_sum_assignment
    nr = system.rotor.n_dof
    f = np.full((len(spins), n_modes), np.nan)
    w = np.full((len(spins), n_modes), "", dtype=object)
    prev = None
    for i, sp in enumerate(spins):
        m = modal.modal_analysis(system, sp, n_modes=n_modes + 4, method="dense")
        c = np.arange(n_modes)
        if prev is not None:
            r, c = linear_sum_assignment(-modal.mac(prev, m.shapes[:nr]))
            c = c[np.argsort(r)]
        f[i], w[i] = m.damped_frequency[c], np.asarray(m.whirl, dtype=object)[c]
        prev = m.shapes[:nr, c]
    return f, w


def _failures(name, f, w, spins):
    """What the property tests above check, as a list of failures (empty: they would pass)."""
    out = [f"row {i}: wrong set" for i, fd in enumerate(dense_rows(name, spins, 6))
           if not np.allclose(np.sort(f[i]), fd, rtol=1e-9)]
    out += [f"column {j} changes whirl" for j in range(6) if len(set(w[1:, j])) != 1]
    out += [f"rest pair {k} labelled {w[0, k]} twice" for k in range(0, 6, 2) if w[0, k] == w[0, k + 1]]
    return out


@pytest.mark.parametrize("name", ["didactic roller", "isotropic example (undamped)"])
def test_the_old_tracking_fails_on_the_scramble(name, monkeypatch):
    """The scramble can catch the bug: per-vector tracking passes on LAPACK's basis, fails on the scrambled one
    (on the first three spins of the property tests' grid: rest, where the pairs are double, and two after)."""
    s = SYSTEMS[name]()
    spins = COARSE[:3]
    assert _failures(name, *_per_vector_campbell(s, spins, 6), spins) == []
    scramble_modal_analysis(monkeypatch)          # the scrambled_modes fixture's scramble
    assert _failures(name, *_per_vector_campbell(s, spins, 6), spins) != []
    f, w = modal.campbell(s, spins, n_modes=6, method="dense")      # the eigenspace tracking passes
    assert _failures(name, f, w, spins) == []


def test_reported_failure_row_one():
    """Notebook 05's grid: row 1 (500 rpm) of the didactic rotor is 67.2, 67.2, 272.0, 280.6 Hz."""
    s = cases.system("didactic", "roller")
    f, w = modal.campbell(s, SPINS, n_modes=4)
    np.testing.assert_allclose(f[1] / (2 * np.pi), [67.17, 67.28, 272.0, 280.6], atol=0.06)
    assert list(w[1]) == ["backward", "forward", "backward", "forward"]


def test_notebook05_branch_asserts_against_dense():
    """Notebook 05 reads column 1 as the first forward branch and columns 2 / 3 as the conical pair.

    campbell runs on notebook 05's whole grid (31 spins: tracking is sequential); the dense reference is
    checked on the spins that matter: 500 rpm (the first spin after rest, where the double pairs split and
    the tracking of a degenerate pair is decided), every 1500 rpm (shared with the property tests), and
    the two spins around the first forward critical speed, which notebook 05 locates on the grid."""
    s = cases.system("didactic", "roller")
    f, w = modal.campbell(s, SPINS, n_modes=4)
    d1 = f[1:, 1] - SPINS[1:]
    j = int(np.nonzero(np.sign(d1[:-1]) != np.sign(d1[1:]))[0][0])     # crossing between SPINS[j + 1] and SPINS[j + 2]
    rows = sorted({1, j + 1, j + 2} | set(range(0, len(SPINS), 3)) - {0})
    ref = branch_reference("didactic roller", SPINS[rows], 4)
    for i, r in zip(rows, ref):
        np.testing.assert_allclose(f[i, 1], r["forward"][0], rtol=1e-9)
        np.testing.assert_allclose(f[i, 0], r["backward"][0], rtol=1e-9)
        np.testing.assert_allclose(f[i, 3], r["forward"][1], rtol=1e-9)
        np.testing.assert_allclose(f[i, 2], r["backward"][1], rtol=1e-9)
    # the first forward critical speed from the dense reference: the 1x line crosses between the same two
    # spins, and not before (the dense first forward branch lies above 1x on every checked spin below it)
    d = {i: r["forward"][0] - SPINS[i] for i, r in zip(rows, ref)}
    assert d[j + 1] > 0 > d[j + 2], (j, d)
    assert all(d[i] > 0 for i in rows if i <= j + 1), d


@pytest.mark.parametrize("threads", [1, 2])
def test_same_campbell_with_one_and_two_blas_threads(threads):
    s = cases.system("didactic", "roller")
    ref, wref = modal.campbell(s, COARSE, n_modes=6)
    old = set_limit(threads)
    try:
        with threadpool_limits(threads):
            f, w = modal.campbell(s, COARSE, n_modes=6)
    finally:
        set_limit(old)
    np.testing.assert_allclose(f, ref, rtol=1e-9)
    assert (w == wref).all()


@pytest.mark.parametrize("seed", range(3))
def test_modal_analysis_whirl_at_rest_is_basis_free(seed, monkeypatch):
    """Whirl labels and shapes of a double mode at rest are fixed by the eigenspace, not the basis."""
    s = cases.system("didactic", "roller")
    ref = modal.modal_analysis(s, 0.0, n_modes=6, method="dense")
    monkeypatch.setattr(modal, "_modes_dense", scrambling(modal._modes_dense, np.random.default_rng(seed)))
    got = modal.modal_analysis(s, 0.0, n_modes=6, method="dense")
    assert got.whirl == ref.whirl == ["backward", "forward"] * 3
    assert np.all(np.diag(modal.mac(ref.shapes, got.shapes)) > 1 - 1e-8)


def test_odd_n_modes_keeps_the_whole_pair():
    """n_modes cutting a double eigenvalue still returns a vector of the pair's fixed basis."""
    s = cases.system("didactic", "roller")
    one = modal.modal_analysis(s, 0.0, n_modes=1, method="dense")
    two = modal.modal_analysis(s, 0.0, n_modes=2, method="dense")
    assert one.whirl == ["backward"]
    assert modal.mac(one.shapes, two.shapes[:, :1])[0, 0] > 1 - 1e-8


def test_unsorted_spins_give_the_sorted_rows():
    s = cases.system("didactic", "roller")
    rng = np.random.default_rng(3)
    perm = rng.permutation(len(COARSE))
    f, w = modal.campbell(s, COARSE, n_modes=4)
    fp, wp = modal.campbell(s, COARSE[perm], n_modes=4)
    np.testing.assert_allclose(fp, f[perm], rtol=1e-12)
    assert (wp == w[perm]).all()
