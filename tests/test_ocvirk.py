"""The nonlinear short-bearing (Ocvirk) film force against the closed-form linearised coefficients.

rotorlib.journal.short_bearing implements Friswell et al. (2010) Sec. 5.5 (checked there against
their Example 5.5.1); here the nonlinear force of rotorlib.journal.ocvirk_force must carry the
static load at the closed-form equilibrium and its derivatives must be those coefficients.
"""
import math

import numpy as np
import pytest

from rotorlib.journal import ocvirk_force, short_bearing, static_journal_position

EX = dict(diameter=0.100, length=0.030, clearance=0.1e-3, viscosity=0.1)   # Friswell Example 5.5.1
W = 525.0


@pytest.mark.parametrize("spin", [30.0, 157.08, 1000.0])
def test_static_force_carries_the_load(spin):
    q0 = static_journal_position(W, spin, **EX)
    f = ocvirk_force(q0, np.zeros(2), spin, **EX)
    assert f == pytest.approx([0.0, W], abs=1e-7 * W)


@pytest.mark.parametrize("spin", [30.0, 157.08, 1000.0])
def test_derivatives_are_the_closed_form_coefficients(spin):
    st = short_bearing(load=W, spin=spin, **EX)
    q0 = static_journal_position(W, spin, **EX)
    c = EX["clearance"]
    K = np.zeros((2, 2))
    C = np.zeros((2, 2))
    for k in range(2):
        dx = 1e-6 * c * np.eye(2)[k]
        K[:, k] = -(ocvirk_force(q0 + dx, np.zeros(2), spin, **EX) - ocvirk_force(q0 - dx, np.zeros(2), spin, **EX)) / (2e-6 * c)
        dv = 1e-6 * c * spin * np.eye(2)[k]
        C[:, k] = -(ocvirk_force(q0, dv, spin, **EX) - ocvirk_force(q0, -dv, spin, **EX)) / (2e-6 * c * spin)
    scale_k = np.abs(st.K).max()
    scale_c = np.abs(st.C).max()
    assert np.abs(K - st.K).max() < 1e-6 * scale_k
    assert np.abs(C - st.C).max() < 1e-6 * scale_c


def test_small_amplitude_nonlinear_equals_linearised_force():
    """At 0.1 % of the clearance the nonlinear deviation equals -K dq - C dqdot to ~1e-3 (the
    quadratic terms), at 10 % it does not (the test can fail)."""
    spin = 157.08
    st = short_bearing(load=W, spin=spin, **EX)
    q0 = static_journal_position(W, spin, **EX)
    c = EX["clearance"]
    rng = np.random.default_rng(1)
    for amp, ok in ((1e-3, True), (1e-1, False)):
        errs = []
        for _ in range(5):
            dq = amp * c * rng.standard_normal(2)
            dv = amp * c * spin * rng.standard_normal(2)
            nl = ocvirk_force(q0 + dq, dv, spin, **EX) - np.array([0.0, W])
            lin = -st.K @ dq - st.C @ dv
            errs.append(np.linalg.norm(nl - lin) / np.linalg.norm(lin))
        assert bool(max(errs) < 5e-3) is ok


def test_quadrature_converged_at_high_eccentricity():
    c = EX["clearance"]
    q = np.array([-0.3 * c, -0.85 * c])                  # eccentricity ratio 0.9
    v = np.array([1e-3, -2e-3])
    a = ocvirk_force(q, v, 157.08, **EX)
    b = ocvirk_force(q, v, 157.08, **EX, n_points=400)
    assert np.abs(a - b).max() < 1e-9 * np.abs(b).max()


def test_pure_squeeze_is_radial_and_opposes_the_motion():
    """No spin, journal at the centre moving along +z: the squeeze film pushes back along -z,
    with the closed form F = -mu R L^3 pi v / (2 c^3) (half of the full-film pi-film integral)."""
    R, L, c, mu = 0.05, EX["length"], EX["clearance"], EX["viscosity"]
    v = 1e-3
    f = ocvirk_force(np.zeros(2), np.array([0.0, v]), 0.0, **EX)
    assert f[0] == pytest.approx(0.0, abs=1e-9 * abs(f[1]))
    # g = -v cos(theta) < 0 on |theta| < pi/2; F_z = R mu L^3 int g cos / c^3 = -R mu L^3 v (pi/2) / c^3
    assert f[1] == pytest.approx(-R * mu * L ** 3 * v * (math.pi / 2) / c ** 3, rel=1e-10)


def test_bad_input():
    c = EX["clearance"]
    with pytest.raises(ValueError, match="clearance"):
        ocvirk_force(np.array([c, 0.0]), np.zeros(2), 100.0, **EX)
    with pytest.raises(ValueError, match="same shape"):
        ocvirk_force(np.zeros(2), np.zeros(3), 100.0, **EX)
    with pytest.raises(ValueError, match="spin"):
        ocvirk_force(np.zeros(2), np.zeros(2), -1.0, **EX)
    with pytest.raises(ValueError, match="viscosity"):
        ocvirk_force(np.zeros(2), np.zeros(2), 1.0, **{**EX, "viscosity": 0.0})
