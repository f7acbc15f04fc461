"""Modal analysis: gyroscopic splitting and whirl labels; journal-bearing destabilisation.

* Overhung disc (Friswell et al. 2010, Example 5.9.9, the rotor of test_benchmark_rotor):
  the disc's gyroscopic moment stiffens forward whirl and softens backward whirl, so the
  forward frequency of each pair rises with speed and the backward one falls. The labels
  of ``modal_analysis`` must agree with that physics.
* Commercial rotor on short journal bearings (``rotorlib.paper.system('commercial',
  'journal_sensitivity')``, the first assumed bearing): the film's cross-coupled stiffness
  feeds forward whirl, so the forward first-bending mode loses damping (log decrement falls)
  as speed rises, while the backward one gains it; removing the cross-coupled stiffness
  removes the effect. The calibrated bearing (kind 'journal') loses stability within
  10000 +- 500 rpm, the paper's limit (Sec. 5.3), and for the same reason.
* Auxiliary Campbell (Fig. 5b) crossings: exact for frequency-independent undamped supports,
  an approximation (damping as i W c at the trial frequency W) for viscous ones.

Notebooks: 05_campbell.ipynb, 09_commercial_rotor.ipynb
"""
import numpy as np
import pytest

import rotorlib.paper as paper
from rotorlib.modal import campbell, modal_analysis, natural_frequencies_fd
from rotorlib.rotor import Disc, Rotor, ShaftSection
from rotorlib.supports import LinearBearing
from rotorlib.system import RotorSystem
from rotorlib.units import rad_s_to_rpm, rpm_to_rad_s


@pytest.fixture(scope="module")
def overhung():
    E, G, rho = 211e9, 81.2e9, 7810.0
    shaft = ShaftSection(1.5, 0.05, E=E, poisson=E / (2 * G) - 1, density=rho)
    r = Rotor([shaft], [Disc(1.5, 0.35, 0.07, rho, inner_diameter=0.05)], n_elements=12, nodes_at=[1.0])
    return RotorSystem(r, [(0.0, LinearBearing(1e7)), (1.0, LinearBearing(1e7))])


def test_forward_rises_backward_falls(overhung):
    """First two pairs, 500..4000 rpm: labelled forward -> increasing, backward -> decreasing."""
    spins = rpm_to_rad_s(np.linspace(500, 4000, 8))
    freqs, whirl = campbell(overhung, spins, n_modes=4)
    for pair in (slice(0, 2), slice(2, 4)):
        f, wl = freqs[:, pair], whirl[:, pair]
        # within each pair, at every speed, one forward and one backward, backward below
        assert np.all(wl[:, 0] == "backward") and np.all(wl[:, 1] == "forward"), wl
        assert np.all(np.diff(f[:, 1]) > 0)       # forward rises
        assert np.all(np.diff(f[:, 0]) < 0)       # backward falls
    # the splitting is large for the overhung disc: > 20 % at 4000 rpm for the first pair
    assert freqs[-1, 1] / freqs[-1, 0] > 1.2


def test_forward_mode_shape_is_forward_whirl(overhung):
    """At speed the forward mode's orbit is circular in the spin sense: u = -i w at every node."""
    m = modal_analysis(overhung, rpm_to_rad_s(3000), n_modes=2)
    i = m.whirl.index("forward")
    n = overhung.rotor.n_dof
    u, w = m.shapes[0:n:4, i], m.shapes[1:n:4, i]
    assert np.abs(u + 1j * w).max() <= 1e-8 * np.abs(w).max()
    j = m.whirl.index("backward")
    u, w = m.shapes[0:n:4, j], m.shapes[1:n:4, j]
    assert np.abs(u - 1j * w).max() <= 1e-8 * np.abs(w).max()


# ------------------------------------------------------------------------- journal bearings
JOURNAL_RPM = (1000, 2000, 3000, 4000, 6000)


@pytest.fixture(scope="module")
def commercial_journal():
    """The sensitivity-case bearing (c = 75 um, mu = 0.0208 Pa s): onset ~4300 rpm."""
    return paper.system("commercial", "journal_sensitivity")


@pytest.fixture(scope="module")
def commercial_journal_calibrated():
    """The default, calibrated bearing (c/R = 3 per mille, ISO VG 32 at 55 degC)."""
    return paper.system("commercial", "journal")


@pytest.fixture(scope="module")
def first_bending_reference(commercial_journal):
    """First bending shape of the commercial rotor on near-rigid supports (zero spin), planar."""
    r = commercial_journal.rotor
    rigid = RotorSystem(r, [(y, LinearBearing(1e11)) for y in paper.support_positions("commercial")])
    m = modal_analysis(rigid, 0.0, n_modes=1)
    u, w = m.shapes[0:r.n_dof:4, 0], m.shapes[1:r.n_dof:4, 0]
    return w if np.linalg.norm(w) >= np.linalg.norm(u) else u


def mac(ref, modes, n_dof):
    """Modal assurance criterion of each mode's w-components with the planar reference."""
    W = modes.shapes[1:n_dof:4]
    return np.abs(ref.conj() @ W) ** 2 / (np.vdot(ref, ref).real * np.sum(np.abs(W) ** 2, axis=0))


def first_bending(modes, ref, n_dof, whirl):
    c = mac(ref, modes, n_dof)
    idx = [i for i, wl in enumerate(modes.whirl) if wl == whirl]
    i = max(idx, key=lambda k: c[k])
    assert c[i] > 0.6, "no mode resembles the first bending mode"
    return i


def test_journal_cross_coupling_lowers_forward_log_dec(commercial_journal, first_bending_reference):
    """Log decrement of the forward first-bending mode falls monotonically with speed
    (1000 -> 6000 rpm); the backward one rises. With the sensitivity-case bearing data the
    forward mode crosses zero (instability) between 4000 and 6000 rpm."""
    n = commercial_journal.rotor.n_dof
    fwd, bwd = [], []
    for rpm in JOURNAL_RPM:
        m = modal_analysis(commercial_journal, rpm_to_rad_s(rpm), n_modes=10)
        fwd.append(m.log_dec[first_bending(m, first_bending_reference, n, "forward")])
        bwd.append(m.log_dec[first_bending(m, first_bending_reference, n, "backward")])
    fwd, bwd = np.array(fwd), np.array(bwd)
    print("\nforward log dec", {k: round(float(v), 4) for k, v in zip(JOURNAL_RPM, fwd)},
          "\nbackward log dec", {k: round(float(v), 4) for k, v in zip(JOURNAL_RPM, bwd)})
    assert np.all(np.diff(fwd) < 0), fwd
    assert np.all(np.diff(bwd) > 0), bwd
    assert fwd[0] > 0 and fwd[-1] < 0


def test_removing_cross_coupled_stiffness_restores_damping(commercial_journal, first_bending_reference):
    """Control at 6000 rpm: the same bearings with K_xz = K_zx = 0 (direct stiffness and full
    damping kept) leave every first-bending-like mode stable."""
    spin = rpm_to_rad_s(6000)
    r = commercial_journal.rotor
    sup = []
    for y, (_, s) in zip(paper.support_positions("commercial"), commercial_journal.supports):
        K, C = s.kc(spin)
        sup.append((y, LinearBearing(K[0, 0], K[1, 1], 0.0, 0.0, C[0, 0], C[1, 1], C[0, 1], C[1, 0])))
    m_full = modal_analysis(commercial_journal, spin, n_modes=10)
    m_direct = modal_analysis(RotorSystem(r, sup), spin, n_modes=10)
    like_full = mac(first_bending_reference, m_full, r.n_dof) > 0.6
    like_direct = mac(first_bending_reference, m_direct, r.n_dof) > 0.6
    assert like_full.any() and like_direct.any()
    assert m_full.log_dec[like_full].min() < 0
    assert m_direct.log_dec[like_direct].min() > 0


def test_calibrated_journal_onset_within_500_rpm_of_the_paper(commercial_journal_calibrated,
                                                             first_bending_reference):
    """The calibrated bearing (data/assumptions.csv): every mode is stable at 9500 rpm and a
    forward first-bending-like mode is unstable at 10500 rpm (the paper, Sec. 5.3: the oil film
    becomes unstable above 10000 rpm). Control at 10500 rpm: without the cross-coupled
    stiffness every first-bending-like mode is stable again."""
    s = commercial_journal_calibrated
    target = rad_s_to_rpm(paper.assumption("commercial", "journal_onset_target"))
    assert target == pytest.approx(10000.0)
    below = modal_analysis(s, rpm_to_rad_s(target - 500.0), n_modes=10)
    above = modal_analysis(s, rpm_to_rad_s(target + 500.0), n_modes=10)
    assert below.log_dec.min() > 0
    i = int(np.argmin(above.log_dec))
    assert above.log_dec[i] < 0 and above.whirl[i] == "forward"
    assert mac(first_bending_reference, above, s.rotor.n_dof)[i] > 0.6
    spin = rpm_to_rad_s(target + 500.0)
    sup = []
    for y, (_, b) in zip(paper.support_positions("commercial"), s.supports):
        K, C = b.kc(spin)
        sup.append((y, LinearBearing(K[0, 0], K[1, 1], 0.0, 0.0, C[0, 0], C[1, 1], C[0, 1], C[1, 0])))
    m_direct = modal_analysis(RotorSystem(s.rotor, sup), spin, n_modes=10)
    assert m_direct.log_dec.min() > 0


# ------------------------------------------------------------- auxiliary Campbell crossings
def _didactic_on(bearing):
    r = paper.rotor("didactic")
    return RotorSystem(r, [(y, bearing) for y in paper.support_positions("didactic")])


def test_auxiliary_campbell_crossings_equal_modes_for_undamped_supports():
    """Frequency-independent, undamped supports: every auxiliary-Campbell curve is flat, so the
    crossings found by natural_frequencies_fd are exactly the state-space natural frequencies (10 trial
    frequencies bracket them as 20 did: the crossings are refined by root finding, equal to 1e-10)."""
    s = _didactic_on(LinearBearing(2e7))
    fd = natural_frequencies_fd(s, 0.0, max_frequency=2 * np.pi * 300, n_modes=4, n_trial=10)
    ref = modal_analysis(s, 0.0, n_modes=4).damped_frequency
    np.testing.assert_allclose(fd, ref, rtol=1e-7)


def test_auxiliary_campbell_with_viscous_damping_is_an_approximation():
    """With the viscous roller bearing (c_b = 2000 N s/m) the trial-frequency method replaces
    c s by i W c: the lightly damped first pair still agrees to 1e-4, the second (support loss
    factor W c / k ~ 0.17) is shifted up by a few tenths of a percent. Measured bound, not a pin."""
    s = paper.system("didactic", "roller")
    fd = natural_frequencies_fd(s, 0.0, max_frequency=2 * np.pi * 300, n_modes=4, n_trial=10)
    ref = modal_analysis(s, 0.0, n_modes=4).damped_frequency
    err = fd / ref - 1
    assert np.all(np.abs(err[:2]) < 1e-4), err
    assert np.all((err[2:] > 0) & (err[2:] < 5e-3)), err
