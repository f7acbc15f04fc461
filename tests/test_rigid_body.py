"""Rigid-body modes: counted by a scale-aware test, never reported as modes with a random damping ratio.

Independent reference: the undamped, non-spinning problem K x = w^2 M x solved by scipy's symmetric
generalised eigensolver (eigh), whose zero eigenvalues are the rigid-body motions.
"""
import numpy as np
import pytest
import scipy.linalg as sla

import rotorlib as rl
from rotorlib import modal


def _variants():
    s = rl.rotor_example()
    return {"free-free": (rl.RotorSystem(s.rotor, [], s.unbalances), 4),
            "LinearBearing(1e-300)": (rl.RotorSystem(s.rotor, [(0.1, rl.LinearBearing(1e-300)),
                                                                (1.1, rl.LinearBearing(1e-300))], s.unbalances), 4),
            "one bearing (pivoting)": (rl.RotorSystem(s.rotor, [(0.1, rl.LinearBearing(5e7))], s.unbalances), 2),
            "two bearings": (s, 0)}


@pytest.mark.parametrize("name", list(_variants()))
@pytest.mark.parametrize("method", ["dense", "shift-invert"])
def test_rigid_body_modes_are_counted_not_reported(name, method):
    system, n_rigid = _variants()[name]
    m = modal.modal_analysis(system, 0.0, n_modes=6, method=method)
    assert m.n_rigid == n_rigid
    # the flexible modes: the non-zero w of K x = w^2 M x (undamped supports here except the example's)
    K, M = system.rotor.K.copy(), system.rotor.M
    for node, sup in system.supports:
        Ks, _ = sup.kc(0.0)
        K[4 * node:4 * node + 2, 4 * node:4 * node + 2] += Ks.real
    w2 = sla.eigh(K, M, eigvals_only=True)
    w = np.sqrt(np.clip(w2, 0, None))
    assert np.sum(w < 1e-4 * w[-1]) == n_rigid                # the reference sees the same rigid-body count
    flexible = np.sort(w)[n_rigid:n_rigid + 6]                # each rigid-body motion is one zero of (K, M)
    if n_rigid:
        np.testing.assert_allclose(m.natural_frequency, flexible, rtol=1e-7)
        assert np.all(np.abs(m.damping_ratio) < 1e-6)          # undamped: no spurious zeta = +-0.71
    assert np.all(m.natural_frequency > 1.0)                   # no rounding-noise "mode" near 1e-3 rad/s


def test_free_rotor_spinning_keeps_its_nutation_mode():
    """Spinning, the free rotor's tilting pair becomes a gyroscopic nutation mode (a real one) plus one zero pair."""
    system, _ = _variants()["free-free"]
    m = modal.modal_analysis(system, 300.0, n_modes=4, method="dense")
    assert m.n_rigid == 3
    assert m.frequency_hz[0] > 1.0 and m.whirl[0] == "forward"
    assert np.all(np.abs(m.damping_ratio) < 1e-6)


def test_rigid_tolerance_is_relative():
    """Scaling M and K together (same spectrum in other units) leaves the rigid-body count unchanged."""
    system, _ = _variants()["free-free"]
    M, C, K = modal.system_matrices(system, 0.0)
    for f in (1e-6, 1.0, 1e6):
        lam, _, n_rigid = modal._modes_dense(f * M, f * C, f * K, 1e-3)
        assert n_rigid == 4
