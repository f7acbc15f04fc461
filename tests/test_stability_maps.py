"""Stability maps of the paper's cases (notebook 11): rotorlib.paper.stability_maps.

Validated against what the maps do not compute themselves:

* viscous supports (journal bearings): every eigenvalue of the map equals the state-space
  eigenvalues of :func:`rotorlib.modal_analysis` (a different, linear route) inside the region;
* the onset is a root: modal_analysis' least log decrement changes sign across it, and the
  sensitivity-case onset equals the value the workbook had from modal_analysis (4298 rpm);
* an isotropic, damped, gyroscopic system (roller bearings) is stable at every speed (Re s <= 0
  for M > 0, K > 0, G skew, C >= 0): the map must say so;
* the journal bearing mounted in a VE chain: with rigid links instead of the sheets its modes are
  the journal bearing's own (limit), its unbalance response by the exact low-rank GEP equals the
  DOF-added direct solve, and the sign of each mode's damping is that of its energy balance.

Notebook: 11_stability.ipynb
"""
import doctest
import warnings

import matplotlib
import numpy as np
import pytest

matplotlib.use("Agg")

import rotorlib.paper as paper  # noqa: E402
from rotorlib import complex_modes, energy_balance, modal_analysis  # noqa: E402
from rotorlib.paper import cases, results, stored  # noqa: E402
from rotorlib.paper import stability_maps as sm  # noqa: E402
from rotorlib.response import LowRankGEP, response_direct  # noqa: E402
from rotorlib.supports import ChainSupport, JournalSpring, LinearSpring  # noqa: E402
from rotorlib.system import RotorSystem  # noqa: E402
from rotorlib.units import rpm_to_rad_s  # noqa: E402


# one xdist worker runs this module's tests one after another (`--dist loadgroup`), so that the module's shared
# fixtures and caches are computed once in the full run rather than once per worker or per interleaving
pytestmark = pytest.mark.xdist_group("test_stability_maps")


def _region(m, f_max_hz, zeta_max=sm.ZETA_MAX, f_min_hz=sm.F_MIN_HZ):
    """Eigenvalues of a Modes object inside the map region, sorted by frequency."""
    lam = m.eigenvalues
    z = -lam.real / np.abs(lam)
    f = lam.imag / (2 * np.pi)
    keep = (f >= f_min_hz) & (f <= f_max_hz) & (np.abs(z) <= zeta_max)
    lam = lam[keep]
    return lam[np.argsort(lam.imag)]


def _least_modal(system, rpm, f_max_hz):
    m = modal_analysis(system, float(rpm_to_rad_s(rpm)))
    lam = _region(m, f_max_hz)
    return float(np.min(-2 * np.pi * lam.real / lam.imag))


# ------------------------------------------------------------------------------ viscous supports
def test_journal_map_equals_modal_analysis():
    """At 10000, 20000 and 30000 rpm every mode of the journal-bearing map (complex_modes) is a
    state-space eigenvalue of modal_analysis in the region, and none is missing."""
    m = sm.stability_map("commercial", "journal", n_speeds=3)
    s = sm.map_system("commercial", "journal")
    assert bool(m.complete.all())
    for i, v in enumerate(m.speeds_rpm):
        ref = _region(modal_analysis(s, float(rpm_to_rad_s(v))), m.f_max_hz)
        ok = np.isfinite(m.frequency_hz[i])
        assert ok.sum() == len(ref), (v, m.frequency_hz[i], ref.imag / (2 * np.pi))
        np.testing.assert_allclose(m.frequency_hz[i, ok], ref.imag / (2 * np.pi), rtol=1e-8)
        np.testing.assert_allclose(m.log_dec[i, ok], -2 * np.pi * ref.real / ref.imag, rtol=1e-6, atol=1e-9)


def test_journal_onsets_are_roots_and_match_the_previous_route():
    """The calibrated onset is within 500 rpm of the paper's 10000 rpm and is a sign change of
    modal_analysis' least log decrement; the sensitivity case reproduces the onset the workbook had
    from modal_analysis + Brent (4298 rpm). On the default maps as stored (what notebook 11 shows;
    tests/test_stored_results.py shows each stored map to be the model's, its onset a root of the
    complex-mode route's least log decrement): here the onset is checked on the other route."""
    for kind, lo, hi in (("journal", 9500.0, 10500.0), ("journal_sensitivity", 4290.0, 4306.0)):
        m = stored.get(f"stability_map.commercial.{kind}")
        assert m.onset_rpm is not None and lo < m.onset_rpm < hi, (kind, m.onset_rpm)
        assert m.onset_whirl == "forward" and 30.0 < m.onset_frequency_hz < 40.0
        s = sm.map_system("commercial", kind)
        assert _least_modal(s, m.onset_rpm - 5.0, m.f_max_hz) > 0 > _least_modal(s, m.onset_rpm + 5.0, m.f_max_hz)
        assert m.min_log_decrement < 0
    assert stored.get("stability_map.commercial.journal_sensitivity").onset_rpm == pytest.approx(4298.4, abs=2.0)


def test_isotropic_damped_roller_bearings_are_stable_at_every_speed():
    """M > 0, K > 0, G skew and C >= 0 give Re s <= 0: no onset up to 45000 rpm; the least log
    decrement is the lightly damped first bending pair, as modal_analysis gives it."""
    m = sm.stability_map("didactic", "roller", n_speeds=4)
    assert m.onset_rpm is None and m.min_log_decrement > 0 and bool(m.complete.all())
    s = sm.map_system("didactic", "roller")
    assert m.min_log_decrement == pytest.approx(min(_least_modal(s, v, m.f_max_hz) for v in m.speeds_rpm), rel=1e-6)


# ------------------------------------------------------------------------------ journal in a VE chain
@pytest.fixture(scope="module")
def journal_ve():
    return paper.system("commercial", "journal_ve", design=sm.design("commercial", "journal_ve"))


def test_journal_ve_is_the_chain_of_the_issue(journal_ve):
    """film -> shell (m_bs) -> sheet 1 -> tuning mass (m) -> sheet 2 -> frame, the film loaded with
    the rotor's weight share."""
    x = sm.design("commercial", "journal_ve")
    loads = cases.journal_loads("commercial")
    for (_, sup), load in zip(journal_ve.supports, loads):
        assert isinstance(sup.springs[0], JournalSpring) and sup.springs[0].params["load"] == pytest.approx(load)
        assert [type(k).__name__ for k in sup.springs[1:]] == ["ShearSheet", "ShearSheet"]
        assert sup.masses == pytest.approx((cases.assumption("commercial", "shell_mass"), x[2]))
        assert (sup.springs[1].thickness, sup.springs[2].thickness) == pytest.approx(x[:2])


def test_journal_ve_response_gep_equals_dof_addition(journal_ve):
    """The exact low-rank GEP (general path: the film is anisotropic and cross-coupled) equals the
    direct DOF-addition solve on every 10th speed of the grid."""
    w = cases.speed_grid("commercial")[::10]
    d = journal_ve.probe_dofs(cases.probe("commercial"))
    gep = LowRankGEP(journal_ve, w, dofs=d).response(journal_ve)
    ref = response_direct(journal_ve, w, dofs=d)
    assert np.max(np.abs(gep.q - ref.q)) <= 1e-9 * np.max(np.abs(ref.q))


def test_journal_in_rigid_chain_has_the_journal_modes():
    """Limit: the VE sheets replaced by rigid links (1e13 N/m) leave the journal bearing's own modes
    in the region (the internal masses' modes are far above it)."""
    spin = float(rpm_to_rad_s(15000.0))
    plain = paper.system("commercial", "journal")
    sup = []
    for (node, b), y in zip(plain.supports, cases.support_positions("commercial")):
        j = b.springs[0]
        sup.append((y, ChainSupport([JournalSpring(**j.params), LinearSpring(1e13), LinearSpring(1e13)], [10.0, 50.0])))
    rigid = RotorSystem(plain.rotor, sup, plain.unbalances)
    a = complex_modes(plain, spin, 200.0)
    b = complex_modes(rigid, spin, 200.0)
    assert a.complete and b.complete and len(a) == len(b)
    np.testing.assert_allclose(b.eigenvalues, a.eigenvalues, rtol=1e-4)


def test_journal_ve_damping_sign_is_the_energy_balance(journal_ve):
    m = complex_modes(journal_ve, float(rpm_to_rad_s(20000.0)), 200.0)
    e = energy_balance(journal_ve, m)
    assert m.complete and np.all(np.sign(e["power"]) == np.sign(m.damping_ratio))
    np.testing.assert_allclose(e["zeta_energy"], m.damping_ratio, rtol=1e-6)


def test_journal_ve_is_stable_where_the_journal_alone_is_not():
    m = sm.stability_map("commercial", "journal_ve", n_speeds=3)
    j = sm.stability_map("commercial", "journal", n_speeds=3)
    assert m.onset_rpm is None and m.min_log_decrement > 0.1 and bool(m.complete.all())
    assert j.onset_rpm is not None


# ------------------------------------------------------------------------------ summary, figures, bad input
def _stored_maps(case):
    """The default maps of ``case`` as stored (data/stored_results.json; tests/test_stored_results.py checks each against
    the model: every eigenvalue, the recomputed rows, the onset as a root)."""
    return {k: stored.get(f"stability_map.{case}.{k}") for k in sm.SUMMARY_KINDS[case]}


def test_summary_entries():
    """summary() on the default maps, given as summary's ``maps`` (what the main job does with stored maps): the
    stored ones, so this checks the entries and their consistency without recomputing four 12-speed maps (the
    summary computed from the model is checked against the README by tests/test_readme.py)."""
    s = sm.summary("commercial", maps=_stored_maps("commercial"))
    assert set(s) == {"journal", "ve", "journal_ve", "journal_sensitivity"}
    for k, v in s.items():
        assert set(v) >= {"onset_rpm", "min_log_decrement"}
        assert (v["onset_rpm"] is None) == (v["min_log_decrement"] > 0), k
    assert s["ve"]["onset_rpm"] is None and s["journal"]["onset_rpm"] is not None


def test_figures_return_fig_and_axes():
    from rotorlib.paper.figures import fig13a_stability_didactic, fig13c_campbell_commercial
    # the stored default maps (what notebook 11 draws): the figures' own work, not the maps', is tested here
    maps = _stored_maps("didactic")
    fig, axes = fig13a_stability_didactic(maps=maps)
    assert axes.shape == (2, 2)
    cmaps = {k: m for k, m in _stored_maps("commercial").items() if k in sm.MAP_KINDS["commercial"]}
    fig, axes = fig13c_campbell_commercial(maps=cmaps)
    assert axes.size == 3
    # the journal panel marks the onset (a vertical line) and the VE panels do not
    assert any(ln.get_linestyle() == ":" for ln in axes.ravel()[0].get_lines())
    assert not any(ln.get_linestyle() == ":" for ln in axes.ravel()[1].get_lines())


def test_fig12_journal_curve_dashed_beyond_the_onset():
    from rotorlib.paper.figures import fig12a_commercial_z
    rj = results.probe_response("commercial", "journal")
    x = tuple(results.optimum("commercial").x)
    rv = results.probe_response("commercial", "ve", x)
    fig, (a, p) = fig12a_commercial_z(responses={"journal": rj, "ve": rv}, design=x, onset_rpm=5000.0)
    dashed = [ln for ln in a.get_lines() if ln.get_linestyle() == "--"]
    solid = [ln for ln in a.get_lines() if ln.get_linestyle() == "-" and len(ln.get_xdata()) > 2]
    assert len(dashed) == 1 and dashed[0].get_xdata()[0] == pytest.approx(5000.0)
    assert any(ln.get_xdata()[-1] == pytest.approx(5000.0) for ln in solid)
    assert any(ln.get_linestyle() == ":" for ln in a.get_lines())
    fig, (a, p) = fig12a_commercial_z(responses={"journal": rj, "ve": rv}, design=x, onset_rpm=False)
    assert not any(ln.get_linestyle() in ("--", ":") for ln in a.get_lines())


@pytest.mark.parametrize("call, match", [
    (lambda: sm.stability_map("didactic", "journal"), r"kind must be one of .* for case 'didactic'"),
    (lambda: sm.stability_map("turbine", "ve"), r"case must be one of"),
    (lambda: sm.stability_map("didactic", "roller", n_speeds=1), r"n_speeds"),
    (lambda: sm.stability_map("didactic", "roller", max_rpm=-1.0), r"max_rpm \[rpm\] must be > 0"),
    (lambda: sm.stability_map("didactic", "roller", f_max_hz=0.5), r"f_max_hz \[Hz\] must be > f_min"),
    (lambda: sm.stability_map("didactic", "ve", design=(0.01, 0.01)), r"design \[m, m, kg\] must be \(h1"),
    (lambda: sm.map_system("didactic", "roller", design_override=(0.01, 0.01, 5.0)),
     r"design_override must be None unless kind is a VE kind"),
    (lambda: paper.system("didactic", "journal_ve", design=(0.01, 0.01, 5.0)), r"exists for case 'commercial' only"),
    (lambda: paper.system("commercial", "journal_ve"), r"design .* is needed for kind='journal_ve'"),
])
def test_bad_input(call, match):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        with pytest.raises(ValueError, match=match):
            call()


def test_docstring_examples():
    assert doctest.testmod(sm, raise_on_error=False).failed == 0
