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


def _mp_solve(Z, f, dps=40):
    """Z q = f in mpmath at ``dps`` digits: an independent, rounding-free reference.

    Gaussian elimination with partial pivoting (the largest |entry| of the column, as mpmath.lu_solve), carried out
    on the nonzero entries only (each row a dict column -> value; fill-in is added as it appears): the FE matrix of
    these 36-DOF systems has 302 nonzeros, so this does a fraction of a dense LU's work. It is the same elimination
    at the same 40 digits -- on the three systems here it gave mpmath.lu_solve's solution to the last bit of the
    complex result (condition numbers 3e6 .. 5e11) -- at an eighth of the cost (0.011 s a solve instead of 0.085 s,
    which was most of this file's time)."""
    import mpmath
    n = len(f)
    with mpmath.workdps(dps):
        rows = [{int(j): mpmath.mpc(complex(Z[i, j])) for j in np.flatnonzero(Z[i])} for i in range(n)]
        rhs = [mpmath.mpc(complex(v)) for v in f]
        for k in range(n):
            p = max((i for i in range(k, n) if k in rows[i]), key=lambda i: abs(rows[i][k]))
            rows[k], rows[p] = rows[p], rows[k]
            rhs[k], rhs[p] = rhs[p], rhs[k]
            piv = rows[k]
            for i in range(k + 1, n):
                a = rows[i].pop(k, None)
                if a is None:
                    continue
                m = a / piv[k]
                r = rows[i]
                for j, v in piv.items():
                    if j > k:
                        r[j] = r.get(j, 0) - m * v
                rhs[i] -= m * rhs[k]
        x = [mpmath.mpc(0)] * n
        for k in range(n - 1, -1, -1):
            x[k] = (rhs[k] - mpmath.fsum(v * x[j] for j, v in rows[k].items() if j > k)) / rows[k][k]
        return np.array([complex(v) for v in x])


def _small(supports):
    rotor = rl.Rotor([rl.ShaftSection(0.5, 0.02)], [rl.Disc(0.25, 0.1, 0.02)], n_elements=4, nodes_at=[0.05, 0.45])
    return rl.RotorSystem(rotor, supports, [rl.Unbalance(0.25, 1e-5)], probes=[0.45])


@pytest.mark.parametrize("name,supports", [("free-free", []),
                                           ("one bearing (pivoting)", [(0.05, rl.LinearBearing(5e6))]),
                                           ("LinearBearing(1e-300)", [(0.05, rl.LinearBearing(1e-300)),
                                                                      (0.45, rl.LinearBearing(1e-300))])])
def test_unrestrained_rotor_response_is_right_or_refused(name, supports):
    """Above the stated least speed the response equals a 40-digit solve of the same equations (at 3 x the least
    speed, the worst conditioned, and at 300 rad/s); below it the call is refused with a message that names
    omega, the least speed and why (no noise returned)."""
    system = _small(supports)
    with pytest.raises(ValueError, match=r"omega \[rad/s\] must be >= .* rigid-body motions unrestrained"):
        rl.response_direct(system, np.array([1e-3, 10.0]), probe=0.45)
    msg = ""
    try:
        system.check_restrained(np.array([1e-6]))
    except ValueError as e:
        msg = str(e)
    least = float(msg.split(">= ")[1].split(" rad/s")[0])
    for w in (3 * least, 300.0):
        got = rl.response_direct(system, np.array([w]), probe=0.45).q[0]
        Mc, Gc, Kc = system.composed_matrices(np.array([w]))
        Z = Kc[0] - w ** 2 * (Mc - 1j * Gc)
        f = np.zeros(system.n_composed, dtype=complex)
        f[:system.n] = system.unbalance_force(np.array([w]))[0]
        ref = _mp_solve(Z, f)[system.probe_dofs(0.45)]
        np.testing.assert_allclose(got, ref, rtol=1e-5)


def test_restrained_rotor_is_never_refused():
    s = rl.rotor_example()
    s.check_restrained(np.array([0.0, 1e-9, 1.0, 1e4]))       # two bearings hold every rigid-body motion
