"""The engineer-facing API, validated against closed forms we did not write.

* :class:`rotorlib.Material`: G, nu and E consistent; a shaft of any material scales its natural
  frequencies exactly as sqrt(E / rho) (all of K is proportional to E at fixed nu, all of M to rho);
* :class:`rotorlib.LossFactorSpring`: a rigid rotor on two loss-factor bearings has the
  eigenvalues s = i w0 sqrt(1 + i eta) of m s^2 + k (1 + i eta) = 0 and the unbalance response
  m_u e Omega^2 / (k (1 + i eta) - m Omega^2);
* :func:`rotorlib.orbit`: circles, lines and ellipses built from their axes, and random phasors
  against a brute-force sampling of the orbit; the unbalance response of an isotropic rotor is
  a forward circle at every node;
* :class:`rotorlib.RotorSystem` adds the nodes it needs, leaves complete meshes (the paper's) alone;
* ``rotorlib.__all__`` is sorted, complete and exports ``Modes``; :func:`rotorlib.rotor_example`.
"""
import math
import types

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import rotorlib as rl
from rotorlib import paper

SETTINGS = dict(deadline=None, derandomize=True, database=None, max_examples=60)


# ====================================================================== Material
def test_material_constants_are_consistent():
    m = rl.Material(E=70e9, G=26e9, density=2700.0)
    assert m.poisson == pytest.approx(70 / 52 - 1, rel=1e-15)
    n = rl.Material(E=70e9, poisson=m.poisson, density=2700.0)
    assert n.G == pytest.approx(26e9, rel=1e-14)
    assert (rl.STEEL.E, rl.STEEL.poisson, rl.STEEL.density) == (210e9, 0.3, 7850.0)
    assert rl.STEEL.G == pytest.approx(210e9 / 2.6, rel=1e-15)


def test_sections_and_discs_take_a_material_or_the_old_keywords():
    alu = rl.Material(E=70e9, poisson=0.33, density=2700.0, name="aluminium")
    a = rl.ShaftSection(0.5, 0.05, material=alu)
    b = rl.ShaftSection(0.5, 0.05, E=70e9, poisson=0.33, density=2700.0)
    assert (a.E, a.poisson, a.density) == (b.E, b.poisson, b.density)
    assert rl.ShaftSection(0.5, 0.05, 0.0, 200e9).E == 200e9                 # positional E still works
    steel = rl.ShaftSection(0.5, 0.05)
    assert (steel.E, steel.poisson, steel.density) == (210e9, 0.3, 7850.0)  # today's defaults
    d = rl.Disc(0.25, 0.2, 0.02, material=alu)
    assert d.mass == pytest.approx(2700.0 * math.pi * 0.1 ** 2 * 0.02, rel=1e-14)
    ra = rl.Rotor([a], [d], n_elements=4)
    rb = rl.Rotor([b], [rl.Disc(0.25, 0.2, 0.02, density=2700.0)], n_elements=4)
    for x, y in ((ra.M, rb.M), (ra.K, rb.K), (ra.G, rb.G)):
        np.testing.assert_array_equal(x, y)
    with pytest.raises(ValueError, match=r"give material or E, poisson, density, not both"):
        rl.ShaftSection(0.5, 0.05, E=70e9, material=alu)
    with pytest.raises(ValueError, match=r"Disc: give material or density, not both"):
        rl.Disc(0.25, 0.2, 0.02, density=2700.0, material=alu)
    with pytest.raises(TypeError, match=r"material must be a rotorlib.Material"):
        rl.ShaftSection(0.5, 0.05, material="steel")


def _stepped_system(material, k_scale=1.0):
    shaft = [rl.ShaftSection(0.3, 0.04, material=material), rl.ShaftSection(0.6, 0.06, material=material)]
    discs = [rl.Disc(0.45, 0.25, 0.04, material=material)]
    bearing = rl.LinearBearing(5e7 * k_scale, 8e7 * k_scale)
    return rl.RotorSystem(rl.Rotor(shaft, discs, n_elements=10), [(0.05, bearing), (0.85, bearing)])


def test_natural_frequencies_scale_as_sqrt_of_E_over_rho():
    """K is proportional to E at fixed nu (bending E I, shear kappa G A) and M to rho: frequencies ~ sqrt(E/rho)."""
    steel = rl.STEEL
    other = rl.Material(E=70e9, poisson=steel.poisson, density=2700.0)
    f_s = rl.modal_analysis(_stepped_system(steel), 0.0, n_modes=6).natural_frequency
    f_o = rl.modal_analysis(_stepped_system(other, other.E / steel.E), 0.0, n_modes=6).natural_frequency
    ratio = math.sqrt((other.E / other.density) / (steel.E / steel.density))
    np.testing.assert_allclose(f_o / f_s, ratio, rtol=1e-9)


# ====================================================================== loss-factor spring
ETA, KB = 0.2, 1e4          # loss factor [-], bearing storage stiffness [N/m]


def _rigid_rotor_on_loss_factor_bearings():
    """A short thick steel cylinder (0.2 m x 0.2 m, rigid against 1e4 N/m bearings) on two bearings."""
    rotor = rl.Rotor([rl.ShaftSection(0.2, 0.2)], n_elements=2)
    b = rl.LossFactorBearing(KB, ETA)
    return rl.RotorSystem(rotor, [(0.0, b), (0.2, b)], [rl.Unbalance(0.1, 1e-4)], probes=[0.1])


def test_loss_factor_bearings_give_the_hysteretic_eigenvalues():
    system = _rigid_rotor_on_loss_factor_bearings()
    m, L, R = system.rotor.mass, 0.2, 0.1
    Id = m * (3 * R ** 2 + L ** 2) / 12                 # cylinder about a diameter through its centre
    w_bounce = math.sqrt(2 * KB / m)
    w_tilt = math.sqrt(2 * KB * (L / 2) ** 2 / Id)
    root = np.sqrt(1 + 1j * ETA)                        # s = i w0 sqrt(1 + i eta), Im s > 0
    expect = np.array([1j * w_bounce * root] * 2 + [1j * w_tilt * root] * 2)
    modes = rl.modal_analysis(system, spin=0.0, n_modes=4)   # no trial frequency needed
    np.testing.assert_allclose(modes.eigenvalues, expect, rtol=1e-5)
    np.testing.assert_allclose(modes.damping_ratio, -expect.real / abs(expect), rtol=1e-4)


def test_loss_factor_bearings_give_the_hysteretic_unbalance_response():
    system = _rigid_rotor_on_loss_factor_bearings()
    omega = np.linspace(2.0, 60.0, 40)           # through both resonances (14 and 19 rad/s)
    q = rl.response_direct(system, omega, probe=0.1).q
    m = system.rotor.mass
    w = 1e-4 * omega ** 2 / (2 * KB * (1 + 1j * ETA) - m * omega ** 2)
    np.testing.assert_allclose(q[:, 1], w, rtol=1e-5)
    np.testing.assert_allclose(q[:, 0], -1j * w, rtol=1e-5)


def test_loss_factor_bearings_agree_on_every_modal_route():
    """Dense state space, shift-invert on the banded pencil and complex_modes (the laplace continuation)."""
    rotor = rl.Rotor([rl.ShaftSection(1.0, 0.05)], [rl.Disc(0.5, 0.2, 0.03)], n_elements=30)
    b = rl.LossFactorBearing(1e6, 0.3)
    system = rl.RotorSystem(rotor, [(0.0, b), (1.0, b)])
    dense = rl.modal_analysis(system, 300.0, n_modes=4, method="dense")
    si = rl.modal_analysis(system, 300.0, n_modes=4, method="shift-invert")
    cm = rl.complex_modes(system, 300.0, f_max_hz=dense.frequency_hz[-1] * 1.05)
    np.testing.assert_allclose(si.eigenvalues, dense.eigenvalues, rtol=1e-8)
    np.testing.assert_allclose(cm.eigenvalues[:4], dense.eigenvalues, rtol=1e-7)
    assert si.whirl == dense.whirl


def test_loss_factor_spring_in_a_chain():
    """Spring -- mass -- loss-factor spring: k_eq = k1 - k1^2 / (k1 + k2 (1 + i eta) - Omega^2 m)."""
    k1, k2, m = 2e7, 3e6, 4.0
    chain = rl.ChainSupport([rl.LinearSpring(k1), rl.LossFactorSpring(k2, ETA)], [m])
    omega = np.array([0.0, 500.0, 1500.0, 3000.0])
    expect = k1 - k1 ** 2 / (k1 + k2 * (1 + 1j * ETA) - omega ** 2 * m)
    np.testing.assert_allclose(chain.dynamic_stiffness(omega)[:, 1, 1], expect, rtol=1e-12)
    np.testing.assert_allclose(chain.static_stiffness(), np.eye(2) / (1 / k1 + 1 / k2), rtol=1e-12)
    s = rl.LossFactorSpring(k2, ETA, kzz=2 * k2)
    np.testing.assert_allclose(s.laplace(np.array([1j, 2 + 3j])), [s.Kmat, s.Kmat])
    assert not s.isotropic


# ====================================================================== orbits
def _ellipse_phasors(a, b, theta, tau0, sigma):
    """Phasors of zeta(t) = e^{i theta} (a cos t' + i sigma b sin t'), t' = Omega t - tau0, zeta = z + i x."""
    e = np.exp(-1j * tau0)
    # cos t' = Re(e^{i Omega t} e^{-i tau0}), sin t' = Re(-i e^{i Omega t} e^{-i tau0})
    z = a * np.cos(theta) * e - sigma * b * np.sin(theta) * (-1j) * e
    x = a * np.sin(theta) * e + sigma * b * np.cos(theta) * (-1j) * e
    return x, z


@pytest.mark.parametrize("sigma,whirl", [(1, "forward"), (-1, "backward")])
def test_orbit_of_an_ellipse_built_from_its_axes(sigma, whirl):
    a, b, theta, tau0 = 3e-5, 1e-5, 0.6, 2.0
    u, w = _ellipse_phasors(a, b, theta, tau0, sigma)
    o = rl.orbit(u, w)
    assert (o.semi_major, o.semi_minor) == (pytest.approx(a, rel=1e-12), pytest.approx(b, rel=1e-12))
    assert o.whirl == whirl
    assert o.inclination == pytest.approx(theta, abs=1e-12)
    assert o.phase == pytest.approx(tau0, abs=1e-12)


def test_orbit_circles_and_lines():
    r = 2e-6
    o = rl.orbit(-1j * r, r)                         # x = r sin, z = r cos: +z toward +x
    assert (o.semi_major, o.semi_minor, o.whirl) == (pytest.approx(r), pytest.approx(r), "forward")
    assert o.ellipticity == pytest.approx(1.0)
    o = rl.orbit(1j * r, r)
    assert (o.whirl, o.ellipticity) == ("backward", pytest.approx(-1.0))
    for phi in (0.0, 0.3, math.pi / 2, -1.2):        # a line at angle phi from +z toward +x
        o = rl.orbit(r * math.sin(phi) * np.exp(0.7j), r * math.cos(phi) * np.exp(0.7j))
        assert o.whirl == "linear" and o.semi_minor == pytest.approx(0.0, abs=1e-20)
        assert o.semi_major == pytest.approx(r, rel=1e-12)
        folded = (phi + math.pi / 2) % math.pi - math.pi / 2
        assert o.inclination == pytest.approx(folded if folded > -math.pi / 2 + 1e-9 else math.pi / 2, abs=1e-12)
    o = rl.orbit(0.0, 0.0)
    assert (o.semi_major, o.whirl) == (0.0, "linear")


phasor = st.complex_numbers(max_magnitude=1e-3, allow_nan=False, allow_infinity=False)


@settings(**SETTINGS)
@given(u=phasor, w=phasor)
def test_orbit_matches_a_sampled_orbit(u, w):
    o = rl.orbit(u, w)
    t = np.linspace(0.0, 2 * np.pi, 20001)
    x, z = np.real(u * np.exp(1j * t)), np.real(w * np.exp(1j * t))
    r = np.hypot(x, z)
    scale = max(r.max(), 1e-300)
    assert abs(o.semi_major - r.max()) <= 1e-6 * scale
    assert abs(o.semi_minor - r.min()) <= 1e-6 * scale + 1e-3 * (o.semi_major - o.semi_minor)
    area = 0.5 * np.sum(z[:-1] * x[1:] - x[:-1] * z[1:])   # > 0: turning from +z toward +x
    # polygon area: O(N^-2)
    assert area == pytest.approx(math.pi * (o.forward_radius ** 2 - o.backward_radius ** 2), abs=1e-7 * scale ** 2)
    if o.semi_major > 0 and o.semi_major - o.semi_minor > 1e-6 * o.semi_major:   # a defined major axis
        at = np.exp(1j * o.phase)
        point = np.array([np.real(u * at), np.real(w * at)])
        np.testing.assert_allclose(point, o.semi_major * np.array([math.sin(o.inclination), math.cos(o.inclination)]),
                                   atol=1e-9 * scale)


def test_isotropic_rotor_whirls_forward_on_circles():
    """Unbalance on an axisymmetric rotor with isotropic bearings: a forward circle at every node."""
    rotor = rl.Rotor([rl.ShaftSection(1.0, 0.05)], [rl.Disc(0.5, 0.2, 0.03)], n_elements=6)
    b = rl.LinearBearing(2e7, cxx=300.0)
    system = rl.RotorSystem(rotor, [(0.0, b), (1.0, b)], [rl.Unbalance(0.5, 1e-4, 0.4)])
    q = rl.response_direct(system, [150.0, 400.0, 900.0]).q
    o = rl.orbit(q[:, 0::4], q[:, 1::4])
    assert np.all(o.whirl == "forward")
    np.testing.assert_allclose(o.semi_minor, o.semi_major, rtol=1e-9)


def test_orbit_points_sample_the_ellipse():
    u, w = _ellipse_phasors(2.0, 1.0, 0.3, 0.0, 1)
    x, z = rl.orbit_points(u, w, n_points=9)
    assert x.shape == (9,) and np.hypot(x, z).max() == pytest.approx(2.0)


# ====================================================================== RotorSystem adds nodes
def test_system_adds_the_nodes_it_needs():
    rotor = rl.Rotor([rl.ShaftSection(1.0, 0.05)], [rl.Disc(0.5, 0.2, 0.03)], n_elements=4)
    b = rl.LinearBearing(1e7)
    system = rl.RotorSystem(rotor, [(0.1, b), (0.9, b)], [rl.Unbalance(0.6, 1e-4)], probes=[0.3])
    new = sorted({0.1, 0.9, 0.6, 0.3} - set(np.round(rotor.nodes, 12)))
    assert system.rotor.n_elements == rotor.n_elements + len(new)
    ref = rl.Rotor(rotor.sections, rotor.discs, element_ends=np.union1d(rotor.element_ends, new))
    for a, c in ((system.rotor.M, ref.M), (system.rotor.K, ref.K), (system.rotor.G, ref.G)):
        np.testing.assert_array_equal(a, c)
    assert rotor.n_elements == 4                               # the caller's rotor is untouched
    resp = rl.response_direct(system, [100.0, 200.0], probe=0.3)
    assert resp.q.shape == (2, 2) and np.isfinite(resp.q).all()
    # positions already on nodes (element ends or midpoints) change nothing
    assert rotor.with_nodes_at([0.0, 0.125, 0.5]) is rotor
    with pytest.raises(ValueError, match=r"support position \[m\] must be at a node of the mesh .*got 0\.1"):
        rl.RotorSystem(rotor, [(0.1, b)], add_nodes=False)


@pytest.mark.parametrize("case,kinds", [("didactic", ("roller", "roller_sheet")), ("commercial", ("journal",))])
def test_paper_meshes_are_unchanged(case, kinds):
    for kind in kinds:
        assert paper.system(case, kind).rotor is paper.rotor(case)
    assert paper.system(case, "ve", design=(5e-3, 5e-3, 5.0)).rotor is paper.rotor(case)


# ====================================================================== namespace and example
def test_all_is_sorted_complete_and_exports_modes():
    names = rl.__all__
    assert names == sorted(names) and len(set(names)) == len(names)
    for n in names:
        assert hasattr(rl, n), n
    for n in ("Modes", "Material", "STEEL", "LossFactorSpring", "orbit", "rotor_example", "RotorSystem"):
        assert n in names
    public = {n for n, v in vars(rl).items() if not n.startswith("_") and not isinstance(v, types.ModuleType)}
    assert public - {"__version__"} <= set(names), sorted(public - set(names))
    ns = {}
    exec("from rotorlib import *", ns)
    assert set(names) <= set(ns)


def test_rotor_example_runs_every_analysis():
    system = rl.rotor_example()
    assert isinstance(system, rl.RotorSystem) and system.probes == (0.6,)
    modes = rl.modal_analysis(system, spin=300.0, n_modes=4)
    assert isinstance(modes, rl.Modes) and np.all(modes.damping_ratio > 0)
    resp = rl.response_direct(system, np.linspace(50.0, 1500.0, 30), probe=0.6)
    o = rl.orbit(resp.q[:, 0], resp.q[:, 1])
    assert o.semi_major.shape == (30,) and np.all(o.semi_major >= o.semi_minor)
