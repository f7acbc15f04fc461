"""Supports: GEP condensation (Eq. 10) against the 3-node chain of Fig. 3 solved directly,
back-substitution against the DOF-addition solution, static stiffness against springs in
series.

The references are built here by hand (the chain's dynamic matrix of Eq. (6)-(9) for one
direction), not with the package's recursion.

Notebook: 04_support_models.ipynb
"""
import numpy as np
import pytest

import rotorlib.paper as paper
from rotorlib.viscoelastic import load_table4
from rotorlib.response import response_direct, transmissibility
from rotorlib.supports import (ChainSupport, LinearBearing, LinearSpring, ShearSheet, SleeveBearing, VESupport,
                               gep_stiffness)

OMEGA = np.linspace(1.0, 1600.0, 400)   # rad/s, ~0-15000 rpm
T = 298.15
KB, CB, MBS, A = 2e7, 2000.0, 1.0, 0.01


@pytest.fixture(scope="module")
def butylic():
    return load_table4()["Butylic"]


def ve(butylic, h1=5e-3, h2=8e-3, m=5.0):
    return VESupport(LinearSpring(KB, cxx=CB), MBS, ShearSheet(butylic, A, h1, T), m, ShearSheet(butylic, A, h2, T))


def chain_matrix(omega, kb, k1, k2, m_bs, m):
    """Dynamic matrix of Fig. 3 on [x_node, x_shell, x_mass], frame fixed (Eq. (6)-(9))."""
    w2 = omega ** 2
    Z = np.zeros((len(omega), 3, 3), dtype=complex)
    Z[:, 0, 0], Z[:, 0, 1], Z[:, 1, 0] = kb, -kb, -kb
    Z[:, 1, 1] = kb + k1 - w2 * m_bs
    Z[:, 1, 2] = Z[:, 2, 1] = -k1
    Z[:, 2, 2] = k1 + k2 - w2 * m
    return Z


def spring_values(butylic, h1, h2, omega):
    kb = KB + 1j * omega * CB
    k1 = butylic.shear_modulus(omega, T) * A / h1
    k2 = butylic.shear_modulus(omega, T) * A / h2
    return kb, k1, k2


def test_dynamic_stiffness_equals_eq10(butylic):
    s = ve(butylic)
    K = s.dynamic_stiffness(OMEGA)
    assert K.shape == (len(OMEGA), 2, 2)
    k10 = s.k_eq_eq10(OMEGA)
    np.testing.assert_allclose(K[:, 0, 0], k10, rtol=1e-12)
    np.testing.assert_allclose(K[:, 1, 1], k10, rtol=1e-12)
    assert np.all(K[:, 0, 1] == 0) and np.all(K[:, 1, 0] == 0)
    # Eq. (10) written out here
    kb, k1, k2 = spring_values(butylic, 5e-3, 8e-3, OMEGA)
    w2 = OMEGA ** 2
    by_hand = kb - kb ** 2 / (kb + k1 - w2 * MBS - k1 ** 2 / (k1 + k2 - w2 * 5.0))
    np.testing.assert_allclose(k10, by_hand, rtol=1e-12)
    np.testing.assert_allclose(gep_stiffness(kb, k1, k2, MBS, 5.0, OMEGA), by_hand, rtol=1e-12)


def test_condensation_equals_three_node_chain(butylic):
    """k_eq = force at the node per unit node motion with the internal DOFs free: the Schur
    complement of the 3x3 chain matrix (solved with numpy, independently of Eq. (10))."""
    s = ve(butylic, 3e-3, 12e-3, 9.0)
    kb, k1, k2 = spring_values(butylic, 3e-3, 12e-3, OMEGA)
    Z = chain_matrix(OMEGA, kb, k1, k2, MBS, 9.0)
    # impose x_node = 1: internal DOFs from rows 1, 2; node force from row 0
    xi = np.linalg.solve(Z[:, 1:, 1:], -Z[:, 1:, 0:1])[..., 0]          # (nf, 2)
    k_chain = Z[:, 0, 0] + np.einsum("fj,fj->f", Z[:, 0, 1:], xi)
    np.testing.assert_allclose(s.dynamic_stiffness(OMEGA)[:, 1, 1], k_chain, rtol=1e-10)
    # back-substitution: internal motion and frame force for an arbitrary node motion
    q = (1.0 + 0.3j) * np.exp(1j * OMEGA / 300.0)
    q_node = np.stack([-1j * q, q], axis=1)                                 # forward whirl (u = -i w)
    x = s.internal_motion(OMEGA, q_node)                                    # (nf, 2 masses, 2 dirs)
    np.testing.assert_allclose(x[:, 0, 1], xi[:, 0] * q, rtol=1e-10)
    np.testing.assert_allclose(x[:, 1, 1], xi[:, 1] * q, rtol=1e-10)
    np.testing.assert_allclose(x[:, :, 0], -1j * x[:, :, 1], rtol=1e-10)
    F = s.frame_force(OMEGA, q_node)
    np.testing.assert_allclose(F[:, 1], k2 * xi[:, 1] * q, rtol=1e-10)
    # back-substitution written out by hand from Newton's law on the three nodes of Fig. 3 (Eq. 10)
    w2 = OMEGA ** 2
    u_shell = kb / (kb + k1 - w2 * MBS - k1 ** 2 / (k1 + k2 - w2 * 9.0))
    u_mass = k1 * u_shell / (k1 + k2 - w2 * 9.0)
    np.testing.assert_allclose(xi[:, 0], u_shell, rtol=1e-10)
    np.testing.assert_allclose(xi[:, 1], u_mass, rtol=1e-10)


def test_anisotropic_chain_condensation():
    """2x2 (cross-coupled, anisotropic) springs: the recursion equals the 6x6 Schur complement."""
    sp = [LinearSpring(3e7, kzz=1e7, kxz=4e6, kzx=-2e6, cxx=500.0, czz=900.0, cxz=50.0, czx=50.0),
          LinearSpring(5e6, kzz=8e6, kxz=-1e6, kzx=1e6, cxx=100.0),
          LinearSpring(2e6, kzz=1e6, cxx=20.0)]
    masses = (2.0, 7.0)
    s = ChainSupport(sp, masses)
    omega = np.linspace(0.0, 3000.0, 120)
    K = s.dynamic_stiffness(omega)
    ks = [np.array(p.Kmat) + 1j * omega[:, None, None] * p.Cmat for p in sp]
    Z = np.zeros((len(omega), 6, 6), dtype=complex)
    blocks = [(0, 1), (1, 2), (2, None)]
    for k, (a, b) in zip(ks, blocks):
        ia = slice(2 * a, 2 * a + 2)
        Z[:, ia, ia] += k
        if b is not None:
            ib = slice(2 * b, 2 * b + 2)
            Z[:, ib, ib] += k
            Z[:, ia, ib] -= k
            Z[:, ib, ia] -= k
    for j, m in enumerate(masses):
        i = slice(2 * (j + 1), 2 * (j + 2))
        Z[:, i, i] -= (omega ** 2)[:, None, None] * m * np.eye(2)
    schur = Z[:, :2, :2] - Z[:, :2, 2:] @ np.linalg.solve(Z[:, 2:, 2:], Z[:, 2:, :2])
    np.testing.assert_allclose(K, schur, rtol=1e-10, atol=1e-6)


def test_static_stiffness_is_springs_in_series(butylic):
    h1, h2 = 4e-3, 11e-3
    s = ve(butylic, h1, h2)
    series = 1.0 / (1.0 / KB + h1 / (butylic.G0 * A) + h2 / (butylic.G0 * A))
    np.testing.assert_allclose(s.static_stiffness(), series * np.eye(2), rtol=1e-12)
    # it is the omega -> 0 limit of the dynamic stiffness (rubbery modulus G0)
    assert s.dynamic_stiffness(np.array([1e-20]))[0, 1, 1].real == pytest.approx(series, rel=1e-6)
    sleeve = SleeveBearing(LinearSpring(KB), MBS, ShearSheet(butylic, A, h1, T))
    assert sleeve.static_stiffness()[0, 0] == pytest.approx(1 / (1 / KB + h1 / (butylic.G0 * A)), rel=1e-12)
    assert LinearBearing(KB).static_stiffness()[1, 1] == pytest.approx(KB, rel=1e-12)


def test_back_substitution_equals_dof_addition_internal_dofs():
    """On the didactic rotor with VE supports: the internal DOFs of the DOF-addition solution
    equal internal_motion() applied to its own support-node motion, and the frame force is
    k2 times the tuning-mass motion."""
    s = paper.system("didactic", "ve", design=(6e-3, 15e-3, 8.0))
    omega = paper.speed_grid("didactic")[::20]
    idofs = np.concatenate([d.reshape(-1) for d in s.internal_dofs])
    r = response_direct(s, omega, dofs=np.concatenate([s.support_dofs, idofs]))
    n_sup = len(s.support_dofs)
    q_sup, q_int = r.q[:, :n_sup], r.q[:, n_sup:]
    off = 0
    for j, (node, sup) in enumerate(s.supports):
        x = sup.internal_motion(omega, q_sup[:, 2 * j:2 * j + 2])           # (nf, 2, 2)
        want = q_int[:, off:off + 2 * sup.n_internal].reshape(len(omega), sup.n_internal, 2)
        np.testing.assert_allclose(x, want, rtol=1e-8, atol=1e-8 * np.abs(want).max())
        k2 = sup.springs[-1].dynamic(omega)
        F = sup.frame_force(omega, q_sup[:, 2 * j:2 * j + 2])
        np.testing.assert_allclose(F, (k2 @ want[:, -1, :, None])[..., 0], rtol=1e-8)
        off += 2 * sup.n_internal


@pytest.mark.parametrize("kind, design", [("roller", None), ("roller_sheet", None), ("ve", (5e-3, 8e-3, 5.0))])
def test_quasi_static_frame_forces_follow_the_lever_rule(kind, design):
    """At 0.5-2 rad/s inertia is negligible: the frame forces of the two supports (through the
    whole chain: frame_force / transmissibility) add up to the applied unbalance force, and
    each support carries its lever-rule share of each unbalance (didactic rotor, supports at
    0.1 and 0.9 m, 200 g mm at 0.35 m / 0 deg and at 0.65 m / 90 deg)."""
    s = paper.system("didactic", kind, design=design)
    omega = np.array([0.5, 1.0, 2.0])
    q = response_direct(s, omega).q
    F = [sup.frame_force(omega, q[:, s.support_dofs[2 * j:2 * j + 2]]) for j, (_, sup) in enumerate(s.supports)]
    applied = s.applied_force_magnitude(omega)
    np.testing.assert_allclose(np.abs(F[0] + F[1]) / applied[:, None], 1.0, rtol=1e-3)
    y1, y2 = 0.1, 0.9
    me = [ub.magnitude * np.exp(1j * ub.phase) for ub in s.unbalances]          # kg m phasors
    share1 = sum(a * (y2 - ub.position) / (y2 - y1) for a, ub in zip(me, s.unbalances))
    share2 = sum(a * (ub.position - y1) / (y2 - y1) for a, ub in zip(me, s.unbalances))
    total = abs(sum(me))
    T = transmissibility(s, omega, q)
    np.testing.assert_allclose(T[:, 0], abs(share1) / total, rtol=1e-3)
    np.testing.assert_allclose(T[:, 1], abs(share2) / total, rtol=1e-3)
