"""Invariants as property-based tests (hypothesis, derandomised so CI is deterministic).

* GEP (all-mode modal route and the exact low-rank solver) = DOF addition, for random
  supports and materials;
* the viscoelastic material is passive (Im G >= 0) and its loss factor peaks at the
  closed-form reduced frequency;
* energy balance: the power the unbalance forces inject equals the power dissipated in the
  supports (the shaft is undamped and the gyroscopic forces do no work);
* uniform mesh refinement moves the first natural frequency monotonically, by less each time;
* extreme but valid inputs give finite answers or a clear ValueError, never NaN.
"""
import dataclasses
import math
from functools import lru_cache

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from rotorlib import (Disc, FractionalMaterial, LinearBearing, LinearSpring, LowRankGEP, Rotor, RotorSystem,
                      ShaftSection, ShearSheet, Unbalance, VESupport, load_table4, modal_analysis,
                      response_direct, response_gep_modal)
from rotorlib import paper

SETTINGS = dict(deadline=None, derandomize=True, database=None, suppress_health_check=[HealthCheck.too_slow])
TABLE4 = load_table4()
OMEGA = np.geomspace(5.0, 5000.0, 16)          # short speed grid [rad/s]
SUPPORT_Y = (0.05, 0.55)                        # support positions [m] on the small rotor
PROBE = 0.3


def rel_err(a, b):
    return float(np.max(np.abs(a - b)) / np.max(np.abs(b)))


def scaled_condition(system, omega):
    """2-norm condition number of the DOF-addition dynamic matrix Z(Omega) (Eq. 25) at each speed,
    after symmetric diagonal scaling (so that mixing m and rad DOFs does not count)."""
    Mc, Gc, Kc = system.composed_matrices(omega)
    Z = Kc - (omega ** 2)[:, None, None] * (Mc - 1j * Gc)
    s = 1.0 / np.sqrt(np.abs(np.diagonal(Z, axis1=1, axis2=2)))
    return np.linalg.cond(Z * s[:, :, None] * s[:, None, :])


@lru_cache(maxsize=None)
def small_rotor():
    """0.6 m, 25 mm shaft with a 120 mm disc at mid-span, 6 quadratic elements."""
    return Rotor([ShaftSection(0.6, 0.025)], [Disc(PROBE, 0.12, 0.02)], n_elements=6, nodes_at=[*SUPPORT_Y, 0.15])


UNBALANCES = (Unbalance(PROBE, 2e-5), Unbalance(0.15, 1e-5, 1.0))


# ---------------------------------------------------------------------- strategies
def log_uniform(lo, hi):
    return st.floats(math.log10(lo), math.log10(hi)).map(lambda e: 10.0 ** e)


@st.composite
def fractional_materials(draw):
    """A Table 4 material or a random valid four-parameter fractional model."""
    if draw(st.booleans()):
        return TABLE4[draw(st.sampled_from(sorted(TABLE4)))]
    G0 = draw(log_uniform(1e4, 1e7))
    return FractionalMaterial(name="random", G0=G0, G1=G0 * draw(log_uniform(1.5, 1e4)), b1=draw(log_uniform(1e-5, 1.0)),
                              beta=draw(st.floats(0.05, 0.95)), phi1=draw(st.floats(1.0, 20.0)),
                              phi2=draw(st.floats(30.0, 250.0)), T0=draw(st.floats(220.0, 330.0)))


@st.composite
def material_and_temperature(draw, representable=False):
    """A material and a valid temperature 5 .. 300 K above its WLF pole T0 - phi2 (with
    ``representable``: far enough above it that the shift factor alpha <= 1e200 is a float)."""
    mat = draw(fractional_materials())
    if mat.T_valid is not None:          # a Table 4 fit: only inside its stated validity range
        return mat, draw(st.floats(*mat.T_valid))
    lo = max(5.0, mat.phi1 * mat.phi2 / 200.0) if representable else 5.0
    T = mat.T_min + draw(st.floats(lo, lo + 300.0))
    return mat, T


@st.composite
def ve_supports(draw, mat, T):
    """Paper-style VE support (bearing -> shell -> sheet 1 -> tuning mass -> sheet 2 -> frame)."""
    kb = draw(log_uniform(1e5, 1e9))
    bearing = LinearSpring(kb, kb * draw(log_uniform(0.5, 2.0)) if draw(st.booleans()) else kb,
                           cxx=draw(st.floats(0.0, 5e3)))
    area = draw(log_uniform(1e-4, 0.1))
    s1 = ShearSheet(mat, area, draw(log_uniform(5e-4, 3e-2)), T)
    s2 = ShearSheet(mat, area, draw(log_uniform(5e-4, 3e-2)), T)
    return VESupport(bearing, draw(log_uniform(0.1, 20.0)), s1, draw(log_uniform(0.1, 50.0)), s2)


@st.composite
def linear_bearings(draw):
    k = draw(log_uniform(1e5, 1e9))
    return LinearBearing(k, k * draw(log_uniform(0.5, 2.0)), cxx=draw(st.floats(10.0, 5e3)), czz=draw(st.floats(10.0, 5e3)))


@st.composite
def symmetric_systems(draw):
    """Small rotor on two supports with a symmetric dynamic stiffness (VE or linear bearing)."""
    mat, T = draw(material_and_temperature())
    sups = [draw(ve_supports(mat, T)) if draw(st.booleans()) else draw(linear_bearings()) for _ in SUPPORT_Y]
    return RotorSystem(small_rotor(), list(zip(SUPPORT_Y, sups)), UNBALANCES)


@st.composite
def ve_systems(draw):
    mat, T = draw(material_and_temperature())
    sups = [draw(ve_supports(mat, T)) for _ in SUPPORT_Y]
    return RotorSystem(small_rotor(), list(zip(SUPPORT_Y, sups)), UNBALANCES)


# ---------------------------------------------------------------------- GEP == DOF addition
@settings(max_examples=20, **SETTINGS)
@given(ve_systems())
def test_gep_equals_dof_addition(system):
    """GEP (all modes, Eq. 33-36; exact Woodbury) and DOF addition (Eq. 6-9, 25) agree.

    Error at each speed, relative to the largest response on the grid: <= 1e-8 wherever the
    (diagonally scaled) dynamic matrix has condition number kappa <= 1e5, and <= 1e-13 kappa
    where it is worse (a lightly damped resonance on a grid point: every route then carries
    a rounding error ~ eps kappa; measured max error / kappa ~ 6e-15).
    """
    n = system.n
    direct = response_direct(system, OMEGA, dofs=np.arange(n)).q
    modal = response_gep_modal(system, OMEGA).q
    lowrank = LowRankGEP(system, OMEGA).response().q
    assert np.all(np.isfinite(direct))
    kappa = scaled_condition(system, OMEGA)
    budget = np.maximum(1e-8, 1e-13 * kappa)
    scale = np.max(np.abs(direct))
    for other in (modal, lowrank):
        err = np.max(np.abs(other - direct), axis=1) / scale
        assert np.all(err <= budget), (err.max(), kappa[np.argmax(err / budget)])


# ---------------------------------------------------------------------- passive material
@settings(max_examples=20, **SETTINGS)
@given(material_and_temperature(), st.floats(-1.0, 1.0))
def test_material_is_passive(mt, shift):
    """Im G(Omega, T) >= 0 at every frequency (reduced frequency 1e-12 .. 1e12 rad/s) and Re G > 0."""
    mat, T = mt
    alpha = mat.shift_factor(T)
    omega = np.concatenate([[0.0], np.geomspace(1e-12, 1e12, 400) * 10.0 ** shift / alpha])
    G = mat.shear_modulus(omega, T)
    assert np.all(np.isfinite(G))
    assert np.all(G.imag >= 0.0)
    assert np.all(G.real > 0.0)
    # bounded by the rubbery and glassy limits
    assert np.all(np.abs(G) <= mat.G1 * (1 + 1e-12)) and np.all(G.real >= mat.G0 * (1 - 1e-12))


@settings(max_examples=20, **SETTINGS)
@given(material_and_temperature(representable=True))
def test_loss_factor_peaks_at_closed_form_frequency(mt):
    """eta(Omega) is largest at Omega_r = (sqrt(G0/G1)/b1)^(1/beta), where it equals peak_loss_factor()."""
    mat, T = mt
    w_peak = mat.peak_loss_reduced_frequency() / mat.shift_factor(T)     # excitation frequency [rad/s]
    eta_peak = mat.loss_factor(w_peak, T)
    assert eta_peak == pytest.approx(mat.peak_loss_factor(), rel=1e-10)
    grid = w_peak * np.geomspace(1e-4, 1e4, 801)
    eta = mat.loss_factor(grid, T)
    assert np.all(eta <= eta_peak * (1 + 1e-12))
    assert abs(np.log10(grid[np.argmax(eta)] / w_peak)) <= 0.005 + 1e-12     # the grid point at the peak
    for f in (1 - 1e-3, 1 + 1e-3):                                           # strict local maximum
        assert mat.loss_factor(w_peak * f, T) < eta_peak


# ---------------------------------------------------------------------- energy balance
@settings(max_examples=20, **SETTINGS)
@given(symmetric_systems())
def test_injected_power_equals_dissipated_power(system):
    """<f . q'> = 1/2 Omega Im(Q^H F) equals 1/2 Omega sum_j Q_j^H Im(K_eq,j) Q_j over the supports.

    With q = Re(Q e^{i Omega t}), q' = Re(i Omega Q e^{i Omega t}), the time average of f . q'
    is 1/2 Re((i Omega Q)^H F) = 1/2 Omega Im(Q^H F). From Z Q = F, Z = K - Omega^2 M +
    i Omega^2 G1 + K_supports: Q^H K Q and Q^H M Q are real (real symmetric), Q^H (i G1) Q is
    real (i G1 is Hermitian: gyroscopic forces do no work), so Im(Q^H F) = Im(Q^H K_s Q) =
    Q^H Im(K_s) Q for complex-symmetric support stiffnesses.
    """
    omega = OMEGA
    nc = system.n_composed
    Q = response_direct(system, omega, dofs=np.arange(nc)).q          # rotor + internal DOFs
    F = system.unbalance_force(omega)
    Qr = Q[:, :system.n]
    p_in = 0.5 * omega * np.imag(np.einsum("fi,fi->f", Qr.conj(), F))
    # dissipated: condensed supports (GEP, Eq. 10) on the rotor's support DOFs
    p_gep = np.zeros_like(omega)
    # ... and spring by spring (DOF addition): relative motion across every spring
    p_springs = np.zeros_like(omega)
    for j, (node, sup) in enumerate(system.supports):
        qs = Qr[:, 4 * node:4 * node + 2]
        Ke = sup.dynamic_stiffness(omega)
        assert np.allclose(Ke, np.swapaxes(Ke, 1, 2), rtol=1e-12, atol=0)     # symmetric K_eq
        p_gep += 0.5 * omega * np.real(np.einsum("fi,fij,fj->f", qs.conj(), Ke.imag, qs))
        chain = [qs] + [Q[:, d] for d in system.internal_dofs[j]] + [np.zeros_like(qs)]
        for a, b, k in zip(chain[:-1], chain[1:], sup.spring_values(omega)):
            d = a - b
            p_springs += 0.5 * omega * np.real(np.einsum("fi,fij,fj->f", d.conj(), k.imag, d))
    # Im(Q^H F) is the small difference of large reactive terms where the supports barely
    # dissipate (quasi-static speeds): its rounding floor is ~eps kappa of the Cauchy-Schwarz
    # bound 1/2 Omega |Q| |F| (measured <= 3e-12 of it). Tolerance: 1e-8 relative to the
    # dissipated power, or 1e-11 of that bound, whichever is larger.
    floor = 1e-11 * 0.5 * omega * np.linalg.norm(Qr, axis=1) * np.linalg.norm(F, axis=1)
    assert np.all(p_gep >= -floor) and np.all(p_in >= -floor)
    for p_out in (p_gep, p_springs):
        assert np.all(np.abs(p_out - p_in) <= np.maximum(1e-8 * np.abs(p_out), floor))
    well_resolved = p_gep > 1e-3 * 0.5 * omega * np.linalg.norm(Qr, axis=1) * np.linalg.norm(F, axis=1)
    np.testing.assert_allclose(p_in[well_resolved], p_gep[well_resolved], rtol=1e-8, atol=0)
    # the gyroscopic term alone does no work: Q^H (i Omega^2 G1) Q is real
    g = np.einsum("fi,ij,fj->f", Qr.conj(), 1j * system.rotor.G, Qr) * omega ** 2
    assert np.max(np.abs(g.imag)) <= 1e-12 * np.max(np.abs(g))


# ---------------------------------------------------------------------- mesh refinement
@st.composite
def shafts(draw):
    length = draw(st.floats(0.3, 2.0))
    d = draw(st.floats(0.01, 0.1))
    bore = d * draw(st.sampled_from([0.0, 0.3, 0.7]))
    k = 1e12 if draw(st.booleans()) else draw(log_uniform(1e6, 1e10))     # simply supported or on bearings
    return length, d, bore, k


@settings(max_examples=12, **SETTINGS)
@given(shafts())
def test_mesh_refinement_converges_monotonically(shaft):
    """First natural frequency on 1, 2, 4, 8, 16 uniform elements: monotonic, smaller steps each time."""
    length, d, bore, k = shaft
    freqs = []
    for n in (1, 2, 4, 8, 16):
        r = Rotor([ShaftSection(length, d, inner_diameter=bore)], n_elements=n)
        sys_ = RotorSystem(r, [(0.0, LinearBearing(k)), (length, LinearBearing(k))])
        freqs.append(modal_analysis(sys_, spin=0.0, n_modes=1).frequency_hz[0])
    f = np.array(freqs)
    assert np.all(np.isfinite(f)) and np.all(f > 0)
    steps = np.diff(f) / f[-1]
    resolved = np.abs(steps) > 1e-9                       # below that: converged to round-off
    s = np.sign(steps[resolved])
    assert np.all(s == s[0]) if len(s) else True
    for a, b in zip(steps[:-1], steps[1:]):
        assert abs(b) < abs(a) or abs(b) <= 1e-9


# ---------------------------------------------------------------------- extreme but valid inputs
def _finite_or_valueerror(fn):
    try:
        out = fn()
    except ValueError as e:          # a clear message naming what to change
        assert "[" in str(e) and "]" in str(e), str(e)
        return None
    arr = np.asarray(out.q if hasattr(out, "q") else out)
    assert np.all(np.isfinite(arr)), arr
    return arr


EXTREME_OMEGA = np.array([1e-6, 1e-3, 1.0, 1e3, 1e5])


@st.composite
def extreme_systems(draw):
    mat, _ = draw(material_and_temperature())
    mat = dataclasses.replace(mat, T_valid=None)          # the pole's neighbourhood, outside any stated fit range
    T = mat.T_min + draw(st.sampled_from([1e-6, 1.0, 5.0, 50.0, 500.0]))     # down to the edge of the pole
    kb = draw(st.sampled_from([1e3, 1e7, 1e12]))
    h = draw(st.sampled_from([1e-6, 1e-3, 1.0]))                            # very thin .. very thick sheets
    m = draw(st.sampled_from([1e-6, 1.0, 1e4]))                             # tiny .. huge tuning masses
    shell = draw(st.sampled_from([1e-6, 1.0]))
    area = draw(st.sampled_from([1e-6, 1e-2, 1.0]))
    kind = draw(st.sampled_from(["ve", "bearing"]))
    if kind == "ve":
        s = VESupport(LinearSpring(kb, cxx=draw(st.sampled_from([0.0, 1e3]))), shell, ShearSheet(mat, area, h, T), m,
                      ShearSheet(mat, area, h, T))
    else:
        s = LinearBearing(kb, cxx=draw(st.sampled_from([0.0, 1e3])))
    return RotorSystem(small_rotor(), [(y, s) for y in SUPPORT_Y], UNBALANCES)


@settings(max_examples=20, **SETTINGS)
@given(extreme_systems())
def test_extreme_inputs_give_finite_answers(system):
    """Bearing stiffness up to 1e12 N/m, speeds down to 1e-6 rad/s, 1e-6 kg masses, 1 um .. 1 m sheets."""
    _finite_or_valueerror(lambda: response_direct(system, EXTREME_OMEGA, probe=PROBE))
    _finite_or_valueerror(lambda: LowRankGEP(system, EXTREME_OMEGA, probe=PROBE).response())
    _finite_or_valueerror(lambda: response_gep_modal(system, EXTREME_OMEGA, probe=PROBE))
    for s in (1e-6, 1e3):
        modes = _finite_or_valueerror(lambda: modal_analysis(system, spin=s, trial_omega=s, n_modes=4).eigenvalues)
        assert modes is not None and len(modes) > 0


@pytest.mark.parametrize("k", [1e12, 1e-3])
def test_extreme_bearing_stiffness_agrees_across_routes(k):
    """A 1e12 N/m (or 1e-3 N/m) bearing: finite, and DOF addition and LowRankGEP still agree."""
    sys_ = RotorSystem(small_rotor(), [(y, LinearBearing(k, cxx=100.0)) for y in SUPPORT_Y], UNBALANCES)
    om = np.array([1e-6, 1.0, 300.0, 3000.0])
    if k < 1.0:
        # 1e-3 N/m leaves the rotor free to rounding at 1e-6 rad/s: both routes refuse that speed, naming why
        for route in (lambda: response_direct(sys_, om, probe=PROBE), lambda: LowRankGEP(sys_, om, probe=PROBE)):
            with pytest.raises(ValueError, match="rigid-body motions unrestrained"):
                route()
        om = np.array([300.0, 3000.0])
    a = response_direct(sys_, om, probe=PROBE).q
    b = LowRankGEP(sys_, om, probe=PROBE).response().q
    assert np.all(np.isfinite(a)) and np.all(np.isfinite(b))
    assert rel_err(b[1:], a[1:]) <= 1e-6
    assert np.all(np.isfinite(modal_analysis(sys_, spin=1e-6).eigenvalues))


@lru_cache(maxsize=None)
def _paper_objective(case):
    """The paper's objective of ``case``, built once per process (its construction costs more than the
    evaluations below; evaluating it leaves it unchanged)."""
    return paper.didactic_objective() if case == "didactic" else paper.commercial_objective()


@pytest.mark.parametrize("case", ["didactic", "commercial"])
@pytest.mark.parametrize("x", [
    (1e-9, 1e-9, 1e-6),       # 1 nm sheets, 1 ug tuning mass
    (10.0, 10.0, 1e6),        # 10 m sheets, 1000 t tuning mass
    (1e-9, 10.0, 1.0),
    (1e-3, 1e-3, 1e-9),
])
def test_extreme_designs_give_finite_objectives(case, x):
    f = _paper_objective(case)
    v = f(x)
    assert math.isfinite(v) and v > 0
    vb = f.batch(np.array(x)[:, None])
    assert np.isfinite(vb[0]) and vb[0] == pytest.approx(v, rel=1e-10)
    assert np.isfinite(f.static_sag(x))
    q, xu = f.response(x)
    assert np.all(np.isfinite(q)) and np.all(np.isfinite(xu))


@pytest.mark.parametrize("dT", [1e-9, 1e-3, 3.0, 10.0])
def test_temperature_next_to_wlf_pole_is_finite(dT):
    """Within a few K of T0 - phi2 the shift factor overflows; G must still be finite (glassy limit).
    (Butylic's constants without its stated validity range, which refuses temperatures so far below it.)"""
    import dataclasses
    mat = dataclasses.replace(TABLE4["Butylic"], T_valid=None)
    T = mat.T_min + dT
    G = mat.shear_modulus(np.array([0.0, 1e-6, 1.0, 1e4]), T)
    assert np.all(np.isfinite(G)) and np.all(G.imag >= 0)
    assert G[0] == mat.G0                                   # Omega = 0: rubbery, whatever alpha
    np.testing.assert_allclose(G[1:].real, mat.G1, rtol=1e-9)
    assert np.all(np.isfinite(mat.reduced_frequency([0.0], T)))
    with pytest.raises(ValueError, match=r"validity range of the Butylic fit"):   # the paper's material: refused
        paper.didactic_objective(temperature_K=T)
