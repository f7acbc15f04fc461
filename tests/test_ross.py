"""rotorlib.interop.ross against ROSS 2.3 itself (an independent implementation).

* ROSS's rotor_example() and compressor_example() after from_ross: rotorlib's natural
  frequencies agree with ROSS's eigenvalues to <= 1e-3, each side's mesh refined until its
  own step is small (ROSS through refine_ross, rotorlib through elements_per_ross_element).
* The didactic VE optimum and the commercial rotor on journal bearings after to_ross: ROSS's
  unbalance response agrees with rotorlib's to <= 2e-3 (of the peak) over 0-6000 rpm.
* A ROSS model rotorlib cannot represent is refused with the element named.

Skipped, with a one-line reason, where ROSS is not installed; .ci/run installs it.
Notebook: 18_ross_bridge.ipynb
"""
import sys

import numpy as np
import pytest

import rotorlib as rl
from rotorlib.interop import ross as bridge
from rotorlib.units import rpm_to_rad_s

needs_ross = pytest.mark.skipif(not bridge.ross_available(),
                                reason="ROSS not installed (pip install 'rotorlib[ross]')")


@pytest.fixture(scope="module")
def rs():
    return bridge.import_ross()


def _rel(a, b):
    return float(np.max(np.abs(np.asarray(a) / np.asarray(b) - 1)))


# ---------------------------------------------------------------------- from_ross: natural frequencies
@needs_ross
@pytest.mark.parametrize("speed", [0.0, 500.0])
def test_rotor_example_natural_frequencies(rs, speed):
    rotor = rs.rotor_example()
    n = 8
    ross2, ross4 = (bridge.ross_modes(bridge.refine_ross(rotor, k), speed, n) for k in (2, 4))
    rl2, rl4 = (rl.modal_analysis(bridge.from_ross(rotor, k), speed, n_modes=n).eigenvalues for k in (2, 4))
    assert _rel(ross4, ross2) < 2e-4          # ROSS's mesh converged (its step 2 -> 4)
    assert _rel(rl4, rl2) < 2e-4              # rotorlib's mesh converged
    assert _rel(rl4, ross4) <= 1e-3           # the target
    assert _rel(rl4, ross4) < 1e-4            # what is achieved (measured ~6e-6)
    # ROSS's own 6-element mesh is NOT converged: its 8th frequency is ~7e-4 high
    assert _rel(bridge.ross_modes(rotor, speed, n), ross4) > 3e-4


@needs_ross
@pytest.mark.filterwarnings("ignore:File was created with ROSS")
def test_compressor_example_natural_frequencies(rs):
    rotor = rs.compressor_example()           # layered shaft, 7 discs (one without inertia), 2 bearings, 12 seals
    system = bridge.from_ross(rotor, 2)
    assert len(system.rotor.layers) > 0 and len(system.rotor.lumped) == 7 and len(system.supports) == 14
    assert abs(system.rotor.mass / rotor.m - 1) < 1e-9      # ROSS's own shaft + disc mass
    speed, n = 900.0, 8                       # seal and bearing tables evaluated at the speed
    ross1, ross2 = (bridge.ross_modes(bridge.refine_ross(rotor, k), speed, n) for k in (1, 2))
    lam = rl.modal_analysis(system, speed, n_modes=n).eigenvalues
    assert _rel(ross2, ross1) < 1e-3
    assert _rel(lam, ross2) <= 1e-3           # measured ~6e-5
    assert np.allclose(lam.real, ross2.real, rtol=1e-3)


# ---------------------------------------------------------------------- to_ross: unbalance responses
def _compare(system, probe, speeds_rpm, **kw):
    w = rpm_to_rad_s(speeds_rpm)
    system = rl.RotorSystem(system.rotor, [(system.rotor.nodes[i], s) for i, s in system.supports],
                            system.unbalances, probes=[probe])
    q = rl.response_direct(system, w, probe=probe).q
    qr = bridge.ross_unbalance_response(bridge.to_ross(system, w, **kw), system, w, probe)
    return np.max(np.abs(qr - q), axis=0) / np.max(np.abs(q), axis=0)


@needs_ross
def test_didactic_ve_optimum_unbalance_response(rs):
    from rotorlib.paper import cases, stored
    # the paper-style optimum (results.optimum's, from data/stored_results.json: tests/test_stored_results.py)
    system = cases.system("didactic", "ve", design=tuple(stored.optimum("didactic").x))
    speeds = np.linspace(60.0, 6000.0, 100)
    err = _compare(system, cases.probe("didactic"), speeds)
    assert np.all(err <= 2e-3), err           # measured ~9e-5 (u and w)
    err_fit = _compare(system, cases.probe("didactic"), speeds, interpolation="ross")
    assert np.all(err_fit <= 2e-3), err_fit   # ROSS's smoothing fit of the tables: ~3e-4


@needs_ross
def test_commercial_journal_unbalance_response(rs):
    from rotorlib.paper import cases
    system = cases.system("commercial", "journal")
    err = _compare(system, cases.probe("commercial"), np.linspace(60.0, 6000.0, 40))
    assert np.all(err <= 2e-3), err           # measured ~6e-5: cross-coupled film, frame map u = -x


@needs_ross
def test_round_trip_keeps_the_ve_chain(rs):
    """to_ross then from_ross: the VE support comes back as a two-mass n_link chain with the same response."""
    from rotorlib.paper import cases, stored
    # the paper-style optimum (results.optimum's, from data/stored_results.json: tests/test_stored_results.py)
    system = cases.system("didactic", "ve", design=tuple(stored.optimum("didactic").x))
    w = rpm_to_rad_s(np.linspace(100.0, 6000.0, 30))
    probe = cases.probe("didactic")
    rr = bridge.to_ross(system, w)
    nodes, mags, phases = bridge.ross_unbalance(system, rr)
    back = bridge.from_ross(rr, 2, unbalances=list(zip(nodes, mags, phases)), probes=[bridge.ross_node(rr, probe)])
    assert [s.n_internal for _, s in back.supports] == [2, 2]
    assert [s.masses for _, s in back.supports] == [s.masses for _, s in system.supports]
    s0 = rl.RotorSystem(system.rotor, [(system.rotor.nodes[i], s) for i, s in system.supports], system.unbalances,
                        probes=[probe])
    q0 = rl.response_direct(s0, w, probe=probe).q
    q1 = rl.response_direct(back, w, probe=probe).q
    assert np.max(np.abs(q1 - q0)) <= 1e-3 * np.max(np.abs(q0))


@needs_ross
def test_ross_round_trip_is_exact(rs):
    """from_ross then to_ross with the same elements gives ROSS's own refined rotor back (frame map applied twice)."""
    r0 = rs.rotor_example()
    b = r0.bearing_elements
    r1 = rs.Rotor(r0.shaft_elements, r0.disk_elements,
                  [rs.BearingElement(x.n, kxx=1e6, kyy=8e5, kxy=3e5, kyx=-2e5, cxx=50.0, cyy=80.0, cxy=10.0, cyx=-5.0)
                   for x in b])                                     # cross-coupled: a sign error would show
    back = bridge.to_ross(bridge.from_ross(r1, 1), np.linspace(10.0, 1000.0, 8), ross_per_element=2)
    for speed in (0.0, 300.0):
        a = bridge.ross_modes(bridge.refine_ross(r1, 2), speed, 8)
        assert np.allclose(bridge.ross_modes(back, speed, 8), a, rtol=1e-9)


# ---------------------------------------------------------------------- bad input
@needs_ross
def test_unrepresentable_elements_are_named(rs):
    with pytest.raises(ValueError, match=r"ShaftElement .*shear_effects=False"):
        bridge.from_ross(rs.rotor_example_6dof())
    with pytest.raises(ValueError, match=r"ShaftElement .*proportional damping"):
        bridge.from_ross(rs.rotor_example_with_damping())
    r = rs.rotor_example()
    steel = r.shaft_elements[0].material
    cone = [rs.ShaftElement(0.25, 0.0, 0.05, odr=0.06, material=steel)] + \
        [rs.ShaftElement(0.25, 0.0, 0.05, material=steel) for _ in range(5)]
    with pytest.raises(ValueError, match=r"ShaftElement .*conical"):
        bridge.from_ross(rs.Rotor(cone, r.disk_elements, r.bearing_elements))
    coupling = rs.CouplingElement(m_l=1.0, m_r=1.0, Ip_l=0.01, Ip_r=0.01, kt_x=1e6, kt_y=1e6, kr_x=1e4, kr_y=1e4,
                                  o_d=0.05, L=0.25)
    shaft = [rs.ShaftElement(0.25, 0.0, 0.05, material=steel) for _ in range(5)] + [coupling]
    with pytest.raises(ValueError, match=r"ROSS element CouplingElement .* no rotorlib counterpart"):
        bridge.from_ross(rs.Rotor(shaft, [], r.bearing_elements))
    with pytest.raises(ValueError, match=r"ross.Rotor"):
        bridge.from_ross("rotor")
    b = [rs.BearingElement(0, kxx=1e6, cxx=0.0, n_link=7), rs.BearingElement(7, kxx=1e6, cxx=0.0),
         rs.BearingElement(6, kxx=1e6, cxx=0.0)]
    with pytest.raises(ValueError, match=r"PointMass .*anisotropic"):
        bridge.from_ross(rs.Rotor(r.shaft_elements, r.disk_elements, b, [rs.PointMass(7, mx=1.0, my=2.0)]))
    bm = [rs.BearingElement(0, kxx=1e6, cxx=0.0, mxx=1.0), rs.BearingElement(6, kxx=1e6, cxx=0.0)]
    with pytest.raises(ValueError, match=r"BearingElement .*mass coefficients"):
        bridge.from_ross(rs.Rotor(r.shaft_elements, r.disk_elements, bm))
    with pytest.raises(ValueError, match=r"elements_per_ross_element"):
        bridge.from_ross(r, 0)


@needs_ross
def test_to_ross_bad_input(rs):
    s = rl.rotor_example()
    with pytest.raises(ValueError, match=r"frequency \[rad/s\]"):
        bridge.to_ross(s, [10.0, 20.0, 30.0])
    with pytest.raises(ValueError, match=r"frequency \[rad/s\]"):
        bridge.to_ross(s, [10.0, 30.0, 20.0, 40.0])
    with pytest.raises(ValueError, match=r"frequency \[rad/s\]"):
        bridge.to_ross(s, [0.0, 10.0, 20.0, 30.0])
    with pytest.raises(ValueError, match=r"ross_per_element"):
        bridge.to_ross(s, [10.0, 20.0, 30.0, 40.0], ross_per_element=3)
    with pytest.raises(ValueError, match=r"interpolation"):
        bridge.to_ross(s, [10.0, 20.0, 30.0, 40.0], interpolation="linear")


def test_without_ross_the_error_says_how_to_install(monkeypatch):
    monkeypatch.setattr(bridge, "ross_available", lambda: False)
    monkeypatch.delitem(sys.modules, "ross", raising=False)
    with pytest.raises(ImportError, match=r"rotorlib\[ross\]"):
        bridge.import_ross()
