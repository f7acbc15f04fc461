"""Tests for rotorlib.journal (short / Ocvirk plain journal bearing).

Reference: Friswell, Penny, Garvey & Lees, *Dynamics of Rotating Machines*
(CUP 2010), Section 5.5, Example 5.5.1 (short bearing):
D = 100 mm, L = 30 mm, c = 0.1 mm, mu = 0.1 Pa s, W = 525 N, 1500 rev/min,
printed result (Friswell's (u, v) frame, v up, spin from +u to +v)
    K = [[12.81, 16.39], [-25.06, 8.815]] MN/m,
    C = [[232.9, -81.92], [-81.92, 294.9]] kN s/m.
(Numbers as transcribed in github.com/TuubaLord/UJO, test_compute_K_C.py,
"Matrixes from page 200 example 5.5.1".)  The same formula set is in ROSS
(petrobras/ross, ross/fluid_flow/fluid_flow_coefficients.py).

Because the printed numbers reach us second-hand, the coefficients are also
checked against an independent derivation: the Ocvirk short-bearing film
force, written directly in rotorlib's (x, z) frame, is integrated numerically
and differentiated with respect to journal displacement and velocity
(``_ocvirk_force`` below).  That check also pins down the frame.
"""

import math
import time
import warnings

import numpy as np
import pytest

from rotorlib.journal import ShortBearingState, short_bearing

# Friswell Example 5.5.1
EX = dict(load=525.0, diameter=0.100, length=0.030, clearance=0.1e-3, viscosity=0.1)
EX_SPIN = 1500.0 * 2.0 * math.pi / 60.0
T = np.diag([-1.0, 1.0])  # Friswell (u, v) = (-x, z)
K_FRISWELL = np.array([[12.81, 16.39], [-25.06, 8.815]]) * 1e6  # N/m
C_FRISWELL = np.array([[232.9, -81.92], [-81.92, 294.9]]) * 1e3  # N s/m


# --------------------------------------------------------------------------
# Independent reference: Ocvirk short-bearing force in rotorlib's (x, z) frame
# --------------------------------------------------------------------------
_GL_X, _GL_W = np.polynomial.legendre.leggauss(400)


def _ocvirk_force(q, qdot, spin, diameter, length, clearance, viscosity):
    """Film force on the journal [N] in (x, z), journal centre at q, velocity qdot.

    theta is measured on the bearing from +z toward +x (the spin direction),
    outward normal n = (sin theta, cos theta), film h = c - q.n.  Short-bearing
    Reynolds equation (Ocvirk), surface speed R*Omega along +theta:
        d/dy (h^3/(12 mu) dp/dy) = (Omega/2) dh/dtheta + dh/dt =: g(theta)
    with p = 0 at y = +-L/2  ->  p = 6 mu g (y^2 - L^2/4) / h^3.
    Half-Sommerfeld (Guembel) condition: p kept only where p > 0, i.e. g < 0.
    g = A sin(theta) + B cos(theta) is a pure sinusoid, so g < 0 is exactly a
    half circle; its ends move with q, qdot but g vanishes there, so they do
    not contribute to the first derivatives.  Force on journal
        F = -int p n R dtheta dy = R mu L^3 int_{g<0} g/h^3 n dtheta.
    """
    R = 0.5 * diameter
    x, z = q
    xd, zd = qdot
    A = 0.5 * spin * z - xd
    B = -0.5 * spin * x - zd
    beta = math.atan2(B, A)
    t0, t1 = math.pi - beta, 2.0 * math.pi - beta
    th = 0.5 * (t1 - t0) * _GL_X + 0.5 * (t1 + t0)
    w = 0.5 * (t1 - t0) * _GL_W
    s, c_ = np.sin(th), np.cos(th)
    h = clearance - x * s - z * c_
    g = A * s + B * c_
    f = R * viscosity * length**3 * g / h**3
    return np.array([np.sum(w * f * s), np.sum(w * f * c_)])


def _numerical_coefficients(spin, load, diameter, length, clearance, viscosity,
                            q0):
    """K = -dF/dq, C = -dF/dqdot by central differences at q0."""
    geo = (diameter, length, clearance, viscosity)
    dq = 1e-6 * clearance
    dv = dq * spin
    K = np.zeros((2, 2))
    C = np.zeros((2, 2))
    for j in range(2):
        e = np.zeros(2)
        e[j] = dq
        K[:, j] = -(_ocvirk_force(q0 + e, (0, 0), spin, *geo)
                    - _ocvirk_force(q0 - e, (0, 0), spin, *geo)) / (2 * dq)
        e = np.zeros(2)
        e[j] = dv
        C[:, j] = -(_ocvirk_force(q0, e, spin, *geo)
                    - _ocvirk_force(q0, -e, spin, *geo)) / (2 * dv)
    return K, C


# --------------------------------------------------------------------------
# Published example
# --------------------------------------------------------------------------
def test_friswell_example_5_5_1():
    st = short_bearing(spin=EX_SPIN, **EX)
    assert isinstance(st, ShortBearingState)
    assert st.K.shape == (2, 2) and st.C.shape == (2, 2)
    # Ss = 0.1*157.08*0.1*0.03^3/(8*525*1e-8) = 1.0098
    assert st.sommerfeld == pytest.approx(1.009798, rel=1e-5)
    # back to Friswell's frame: K_F = T K T
    KF = T @ st.K @ T
    CF = T @ st.C @ T
    # printed to 4 significant figures -> 0.1 % tolerance (ours:
    # K_F = [[12.808, 16.394], [-25.060, 8.8153]] MN/m,
    # C_F = [[232.90, -81.924], [-81.924, 294.91]] kN s/m)
    np.testing.assert_allclose(KF, K_FRISWELL, rtol=1e-3)
    np.testing.assert_allclose(CF, C_FRISWELL, rtol=1e-3)
    # in rotorlib's (x, z) frame the cross terms change sign
    np.testing.assert_allclose(st.K, [[12.81e6, -16.39e6], [25.06e6, 8.815e6]], rtol=1e-3)
    np.testing.assert_allclose(st.C, [[232.9e3, 81.92e3], [81.92e3, 294.9e3]], rtol=1e-3)
    # eps and phi (not printed in our transcription; from the closed form)
    assert st.eccentricity_ratio == pytest.approx(0.266298, rel=1e-5)
    assert math.degrees(st.attitude_angle) == pytest.approx(70.620, abs=1e-3)


def test_eccentricity_solves_friswell_quartic():
    spins = np.geomspace(1e-6, 1e7, 300)
    st = short_bearing(spin=spins, **EX)
    e2 = st.eccentricity_ratio**2
    Ss = st.sommerfeld
    # residual in the well-conditioned form (1-x)^4 = Ss^2 x (pi^2 + (16-pi^2) x)
    lhs = (1 - e2) ** 4
    rhs = Ss**2 * e2 * (math.pi**2 + (16 - math.pi**2) * e2)
    np.testing.assert_allclose(lhs, rhs, rtol=1e-9)
    # and the polynomial as printed (moderate range, where it is well scaled)
    m = (Ss > 1e-2) & (Ss < 1e2)
    x = e2[m]
    p = (x**4 - 4 * x**3 + (6 - Ss[m] ** 2 * (16 - math.pi**2)) * x**2
         - (4 + math.pi**2 * Ss[m] ** 2) * x + 1)
    assert np.max(np.abs(p) / (1 + Ss[m] ** 2)) < 1e-12


# --------------------------------------------------------------------------
# Independent derivation (frame + coefficients)
# --------------------------------------------------------------------------
@pytest.mark.parametrize("spin", [EX_SPIN, 20.0, 2000.0, 20000.0])
def test_closed_form_matches_numerical_ocvirk_derivative(spin):
    st = short_bearing(spin=spin, **EX)
    e = st.eccentricity_ratio * EX["clearance"]
    phi = st.attitude_angle
    # static journal position in (x, z): displaced from the load line (-z) by
    # phi in the spin direction (-z rotates toward -x)
    q0 = np.array([-e * math.sin(phi), -e * math.cos(phi)])
    geo = (EX["diameter"], EX["length"], EX["clearance"], EX["viscosity"])
    F0 = _ocvirk_force(q0, (0, 0), spin, *geo)
    # static equilibrium: film carries the load upward (+z), no side force
    np.testing.assert_allclose(F0, [0.0, EX["load"]], atol=1e-8 * EX["load"])
    K, C = _numerical_coefficients(spin, q0=q0, **EX)
    scale_k = np.max(np.abs(st.K))
    scale_c = np.max(np.abs(st.C))
    np.testing.assert_allclose(st.K, K, rtol=1e-6, atol=1e-7 * scale_k)
    np.testing.assert_allclose(st.C, C, rtol=1e-6, atol=1e-7 * scale_c)


# --------------------------------------------------------------------------
# Limits
# --------------------------------------------------------------------------
def test_limits_eccentricity_and_attitude():
    spins = np.geomspace(1e-4, 1e6, 200)
    st = short_bearing(spin=spins, **EX)
    eps = st.eccentricity_ratio
    assert np.all(np.diff(st.sommerfeld) > 0)
    assert np.all(np.diff(eps) < 0)           # eps decreases with speed
    assert np.all((eps > 0) & (eps < 1))
    assert eps[0] > 0.99                        # eps -> 1 as speed -> 0
    assert eps[-1] < 1e-3                       # eps -> 0 as Ss -> inf
    assert math.degrees(st.attitude_angle[-1]) == pytest.approx(90.0, abs=0.1)
    assert math.degrees(st.attitude_angle[0]) < 10.0   # phi -> 0 as eps -> 1
    # high-Ss asymptote eps ~ 1/(pi Ss)
    assert eps[-1] * math.pi * st.sommerfeld[-1] == pytest.approx(1.0, rel=1e-5)
    # extreme low speed: still finite, 1 - eps^2 ~ 2 sqrt(Ss)
    lo = short_bearing(spin=1e-9, **EX)
    assert 0 < lo.eccentricity_ratio < 1
    assert np.all(np.isfinite(lo.K)) and np.all(np.isfinite(lo.C))
    assert (1 - lo.eccentricity_ratio**2) / (2 * math.sqrt(lo.sommerfeld)) == pytest.approx(1.0, rel=1e-3, abs=0)


def test_small_eccentricity_limit():
    # Derivation: for eps -> 0 the short-bearing force is purely tangential,
    # F_t = pi mu R L^3 Omega e / (4 c^3) (F_r ~ e^2), so K -> skew with
    # |K_cross| = pi mu R L^3 Omega / (4 c^3); the squeeze-film damping of the
    # centred pi-film is C -> pi mu R L^3 / (2 c^3) * I.  (Consistent with the
    # closed form: a_uv -> 1/eps, a_vu -> -1/eps, b_uu, b_vv -> 2/eps,
    # W ~ pi mu R L^3 Omega eps / (4 c^2).)
    spin = 1e5
    st = short_bearing(spin=spin, **EX)
    assert st.eccentricity_ratio < 1e-2
    R, L, c, mu = EX["diameter"] / 2, EX["length"], EX["clearance"], EX["viscosity"]
    k0 = math.pi * mu * R * L**3 * spin / (4 * c**3)
    c0 = math.pi * mu * R * L**3 / (2 * c**3)
    eps = st.eccentricity_ratio
    # rotorlib frame: K_xz = -k0, K_zx = +k0
    assert st.K[0, 1] == pytest.approx(-k0, rel=5 * eps)
    assert st.K[1, 0] == pytest.approx(+k0, rel=5 * eps)
    assert abs(st.K[0, 0]) < 5 * eps * k0 and abs(st.K[1, 1]) < 5 * eps * k0
    np.testing.assert_allclose(st.C, c0 * np.eye(2), rtol=0, atol=5 * eps * c0)
    assert k0 == pytest.approx(0.5 * spin * c0)  # classic K_cross = Omega C / 2


# --------------------------------------------------------------------------
# Frame / sign of the cross-coupling
# --------------------------------------------------------------------------
def test_stiffness_cross_coupling_feeds_forward_whirl():
    st = short_bearing(spin=EX_SPIN, **EX)
    K = st.K
    # In rotorlib's (x, z) frame K is not symmetric.
    assert abs(K[0, 1] - K[1, 0]) > 0.5 * np.max(np.abs(K))
    # Forward circular orbit (turning +z -> +x like the spin):
    #   q(t) = r (sin wt, cos wt),  qdot = r w (cos wt, -sin wt).
    # Work done on the shaft per cycle by f = -K q:
    #   W = int_0^{2pi/w} f . qdot dt = -int qdot^T K q dt.
    # The symmetric part of K gives an exact differential -> zero work.  With
    # the skew part [[0, k], [-k, 0]], k = (K_xz - K_zx)/2:
    #   qdot^T Ka q = k (qdot_x q_z - qdot_z q_x) = k r^2 w (cos^2 + sin^2)
    # so W = -2 pi r^2 k = -pi r^2 (K_xz - K_zx).
    # Energy is fed into forward whirl (W > 0) iff K_zx > K_xz.  (Friswell's
    # (u, v) matrix used unchanged in (x, z) would give the opposite sign.)
    r, w = 1e-6, 2 * math.pi * 10.0
    t = np.linspace(0, 2 * math.pi / w, 2001)[:-1]
    dt = t[1] - t[0]
    q = r * np.stack([np.sin(w * t), np.cos(w * t)])
    qd = r * w * np.stack([np.cos(w * t), -np.sin(w * t)])
    f = -K @ q
    work_fwd = np.sum(np.einsum("it,it->t", f, qd)) * dt  # periodic: rectangle rule is exact-ish
    assert work_fwd > 0
    assert work_fwd == pytest.approx(-math.pi * r**2 * (K[0, 1] - K[1, 0]), rel=1e-9, abs=0)
    # backward orbit: energy removed
    qb = q * np.array([[-1.0], [1.0]])
    qdb = qd * np.array([[-1.0], [1.0]])
    work_bwd = np.sum(np.einsum("it,it->t", -K @ qb, qdb)) * dt
    assert work_bwd == pytest.approx(-work_fwd, rel=1e-9, abs=0)
    # same conclusion for all speeds
    stv = short_bearing(spin=np.geomspace(1, 1e5, 50), **EX)
    assert np.all(stv.K[:, 1, 0] > stv.K[:, 0, 1])


def test_damping_symmetric_positive_definite_and_direct_terms_positive():
    st = short_bearing(spin=np.geomspace(1e-2, 1e5, 100), **EX)
    np.testing.assert_array_equal(st.C, np.swapaxes(st.C, -1, -2))
    assert np.all(np.linalg.eigvalsh(st.C) > 0)
    assert np.all(st.K[:, 0, 0] > 0) and np.all(st.K[:, 1, 1] > 0)
    assert not np.allclose(st.K, np.swapaxes(st.K, -1, -2))


def test_static_load_scaling():
    # doubling viscosity and load keeps Ss, eps; K scales with W, C with W too
    a = short_bearing(spin=EX_SPIN, **EX)
    b = short_bearing(spin=EX_SPIN, **{**EX, "load": 2 * EX["load"], "viscosity": 2 * EX["viscosity"]})
    assert b.eccentricity_ratio == pytest.approx(a.eccentricity_ratio, rel=1e-12)
    np.testing.assert_allclose(b.K, 2 * a.K, rtol=1e-12)
    np.testing.assert_allclose(b.C, 2 * a.C, rtol=1e-12)


# --------------------------------------------------------------------------
# Vectorisation and speed
# --------------------------------------------------------------------------
def test_vectorised_equals_loop():
    spins = np.linspace(5.0, 3000.0, 37)
    st = short_bearing(spin=spins, **EX)
    assert st.K.shape == (37, 2, 2) and st.C.shape == (37, 2, 2)
    assert st.eccentricity_ratio.shape == (37,)
    for i, s in enumerate(spins):
        si = short_bearing(spin=float(s), **EX)
        assert isinstance(si.eccentricity_ratio, float)
        assert si.eccentricity_ratio == pytest.approx(st.eccentricity_ratio[i], rel=1e-13)
        assert si.attitude_angle == pytest.approx(st.attitude_angle[i], rel=1e-13)
        assert si.sommerfeld == pytest.approx(st.sommerfeld[i], rel=1e-14)
        np.testing.assert_allclose(si.K, st.K[i], rtol=1e-12)
        np.testing.assert_allclose(si.C, st.C[i], rtol=1e-12)
    # list input, integer input
    st2 = short_bearing(spin=list(spins), **EX)
    np.testing.assert_array_equal(st2.K, st.K)
    st3 = short_bearing(spin=157, **EX)
    assert st3.K.shape == (2, 2)


def test_fast_for_1000_speeds():
    """One vectorised call for 1000 speeds against 100 scalar calls, timed in the same process (a ratio, not an
    absolute time: this VM's speed swings by half between hours, and an absolute 5 ms bound failed a loaded run)."""
    spins = np.linspace(1.0, 2000.0, 1000)
    short_bearing(spin=spins, **EX)
    vector = min(_timed(spins) for _ in range(7))
    scalar = min(_timed_each(spins[::10]) for _ in range(3)) * 10.0     # per 1000 speeds
    # requirement: the vectorised call >= 20x faster than a loop of scalar calls (measured ~360x)
    assert scalar / vector > 20.0, (scalar, vector)


def _timed(spins):
    t0 = time.perf_counter()
    short_bearing(spin=spins, **EX)
    return time.perf_counter() - t0


def _timed_each(spins):
    t0 = time.perf_counter()
    for s in spins:
        short_bearing(spin=float(s), **EX)
    return time.perf_counter() - t0


# --------------------------------------------------------------------------
# Input checking
# --------------------------------------------------------------------------
def test_spin_zero_message():
    with pytest.raises(ValueError) as ei:
        short_bearing(spin=0, **EX)
    assert str(ei.value) == (
        "spin [rad/s] must be > 0 (a journal bearing has no film at zero speed); got 0.0"
    )


@pytest.mark.parametrize("spin", [-1.0, math.nan, math.inf, [10.0, 0.0], [1.0, math.nan],
                                  np.ones((2, 2)), "fast", 1j])
def test_bad_spin(spin):
    with pytest.raises(ValueError, match="spin"):
        short_bearing(spin=spin, **EX)


@pytest.mark.parametrize("name,unit", [("load", "N"), ("diameter", "m"), ("length", "m"),
                                       ("clearance", "m"), ("viscosity", "Pa s")])
@pytest.mark.parametrize("value", [0.0, -1.0, math.nan, math.inf, -math.inf, None, "1",
                                   [1.0, 2.0], True])
def test_bad_scalar_parameters(name, unit, value):
    with pytest.raises(ValueError) as ei:
        short_bearing(spin=EX_SPIN, **{**EX, name: value})
    msg = str(ei.value)
    assert msg.startswith(name) and unit in msg and "> 0" in msg


def test_clearance_larger_than_radius():
    with pytest.raises(ValueError, match="clearance.*diameter/2"):
        short_bearing(spin=EX_SPIN, **{**EX, "clearance": 0.06})


def test_long_bearing_warns():
    with pytest.warns(UserWarning, match="length/diameter"):
        short_bearing(spin=EX_SPIN, **{**EX, "length": 0.2})
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        short_bearing(spin=EX_SPIN, **EX)  # L/D = 0.3: no warning


def test_extreme_but_representable_sommerfeld():
    # 1 - eps^2 and eps^2 are solved for with full relative precision at both
    # ends (eps itself rounds to 1.0 in double precision for Ss < ~1e-32, but
    # K, C and phi are computed from 1 - eps^2 directly).
    lo = short_bearing(spin=1e-140, **EX)   # Ss ~ 6e-143, 1 - eps^2 ~ 2 sqrt(Ss)
    y = 2 * math.sqrt(lo.sommerfeld)
    assert lo.attitude_angle == pytest.approx(math.pi * math.sqrt(y) / 4, rel=1e-12, abs=0)
    assert np.all(np.isfinite(lo.K)) and np.all(np.isfinite(lo.C))
    hi = short_bearing(spin=1e140, **EX)    # Ss ~ 6e137, eps ~ 1/(pi Ss)
    assert hi.eccentricity_ratio * math.pi * hi.sommerfeld == pytest.approx(1.0, rel=1e-12)
    assert np.all(np.isfinite(hi.K)) and np.all(np.isfinite(hi.C))


def test_unrepresentable_operating_point():
    with pytest.raises(ValueError, match="representable"):
        short_bearing(spin=1e-300, **EX)
    with pytest.raises(ValueError, match="representable"):
        short_bearing(spin=1e300, **EX)


# --------------------------------------------------------------------------
# The calibrated bearing of data/assumptions.csv (notebook 09)
# --------------------------------------------------------------------------
def _walther_nu(nu40, nu100, T_degC):
    """Kinematic viscosity [mm^2/s] on the ASTM D341 (Walther) line through the 40 and 100 degC values."""
    z = [math.log10(math.log10(n + 0.7)) for n in (nu40, nu100)]
    x = [math.log10(t + 273.15) for t in (40.0, 100.0)]
    zt = z[0] + (z[1] - z[0]) * (math.log10(T_degC + 273.15) - x[0]) / (x[1] - x[0])
    return 10.0 ** 10.0 ** zt - 0.7


def test_calibrated_bearing_is_inside_the_issue_ranges_and_its_viscosity_follows_from_the_oil():
    """c/R in 1-3 per mille, L/D in 0.3-1.0 (and <= 0.5, where the short-bearing model is
    meant); mu = rho nu of ISO VG 32 (32 mm^2/s at 40 degC, 5.4 at 100 degC) at 55 degC with
    rho = 870 kg/m^3 (15 degC) and expansion 6.4e-4 1/K, as the source text of
    data/assumptions.csv states it."""
    from rotorlib.paper import cases
    d = cases.journal_data("commercial", "calibrated")
    cr, ld = d["clearance"] / (d["diameter"] / 2), d["length"] / d["diameter"]
    assert 1e-3 <= cr <= 3e-3 and 0.3 <= ld <= 0.5
    nu = _walther_nu(32.0, 5.4, 55.0)
    assert nu == pytest.approx(17.96, abs=0.005)
    assert _walther_nu(32.0, 5.4, 40.0) == pytest.approx(32.0, rel=1e-12)     # the line passes the grade point
    rho = 870.0 * (1.0 - 6.4e-4 * (55.0 - 15.0))
    assert d["viscosity"] == pytest.approx(rho * nu * 1e-6, rel=5e-4)
    # inside the envelope ISO VG 22 at 70 degC .. ISO VG 68 at 40 degC (typical nu100 4.3 and 8.7 mm^2/s)
    lo = _walther_nu(22.0, 4.3, 70.0) * 870.0 * (1.0 - 6.4e-4 * 55.0) * 1e-6
    assert lo < d["viscosity"] < 68.0 * 870.0 * (1.0 - 6.4e-4 * 25.0) * 1e-6
    s = cases.journal_data("commercial", "sensitivity")
    assert (s["clearance"], s["viscosity"]) == pytest.approx((75e-6, 0.0208))
    with pytest.raises(ValueError, match="bearing must be one of"):
        cases.journal_data("commercial", "tilting-pad")
