"""The cached runs of rotorlib.paper.time_cases (data/time_runs.npz) are what the model gives."""
import numpy as np
import pytest

from rotorlib import time_response
from rotorlib.paper import time_cases
from rotorlib.units import rpm_to_rad_s


def test_cached_didactic_runup_is_the_model():
    d = time_cases.cached()
    r = time_cases.runup("didactic", "ve", 1000.0, time_cases.DIDACTIC_RPM)
    np.testing.assert_allclose(r.q, d["didactic/ve/up/1000/q"], rtol=0, atol=1e-6 * np.abs(r.q).max())
    i = int(np.argmax(r.amplitude))
    assert d["didactic/ve/up/1000/peak"][0] == pytest.approx(r.amplitude[i], rel=1e-9)


def test_cached_commercial_runup_start_is_the_model():
    """The first 0.2 s of the journal-bearing run-up, recomputed (the integrator's outputs depend only
    on the past, so a shorter run reproduces the start of the long one)."""
    d = time_cases.cached()
    sp = d["commercial/journal/up/spin"].astype(float)
    n = len(sp)
    t = np.arange(n) * time_cases.DT_OUT
    w0, w1 = rpm_to_rad_s(np.array(time_cases.COMMERCIAL_RPM))
    spin = w0 + (w1 - w0) / time_cases.COMMERCIAL_RUNUP_S * t
    s = time_cases.case_system("commercial", "journal")
    # the long run's journal table spans the whole speed range: interpolated coefficients differ from a
    # short run's by the table's interpolation error only
    r = time_response(s, t[:201], spin[:201], 0.86)
    q = d["commercial/journal/up/q"][:201].astype(float)
    assert np.abs(r.q - q).max() < 2e-4 * np.abs(q).max()


def test_cached_growth_rate_is_the_model():
    d = time_cases.cached()
    rpm, sigma, f = d["commercial/whip/evaluations"][0]
    r = time_cases.whip_run(rpm_to_rad_s(rpm), time_cases.WHIP_RUN_S)
    s2, f2 = time_cases.growth_rate(r.t, r.q)
    assert s2 == pytest.approx(sigma, rel=1e-6, abs=1e-9)
    assert f2 == pytest.approx(f, rel=1e-9)


def test_summary_keys_and_onsets():
    from rotorlib.paper.stability_maps import onset_rpm
    s = time_cases.summary()
    for kind in time_cases.DIDACTIC_KINDS:
        for a in time_cases.ALPHAS:
            v = s["didactic"]["runup"][kind][f"{a:g}"]
            assert set(v) == {"peak_m", "peak_rpm", "steady_peak_m"}
            assert 0 < v["peak_m"] < 2 * v["steady_peak_m"]
    w = s["commercial"]["whip"]
    assert w["linear_onset_rpm"] == pytest.approx(onset_rpm("commercial", "journal"), rel=1e-9)
    assert w["nonlinear_onset_rpm"] == pytest.approx(w["linear_onset_rpm"], rel=0.02)


def test_growth_rate_needs_periods():
    t = np.linspace(0, 0.01, 11)
    with pytest.raises(ValueError, match="periods"):
        time_cases.growth_rate(t, np.zeros((11, 2)))
