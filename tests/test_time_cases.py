"""The cached runs of rotorlib.paper.time_cases (data/time_runs.npz) are what the model gives."""
import numpy as np
import pytest

from rotorlib import time_response
from rotorlib.paper import time_cases
from rotorlib.units import rad_s_to_rpm, rpm_to_rad_s


def test_cached_didactic_runup_is_the_model():
    """The VE optimum's whole run-up at 1000 rad/s^2 (300 -> 6000 rpm) recomputed: every output of the cache, and
    the peak at the first critical that summary.json reports (amplitude and speed)."""
    d = time_cases.cached()
    r = time_cases.runup("didactic", "ve", 1000.0, time_cases.DIDACTIC_RPM)
    np.testing.assert_allclose(r.q, d["didactic/ve/up/1000/q"], rtol=0, atol=1e-6 * np.abs(r.q).max())
    i = int(np.argmax(r.amplitude))
    assert d["didactic/ve/up/1000/peak"][0] == pytest.approx(r.amplitude[i], rel=1e-9)
    assert d["didactic/ve/up/1000/peak"][1] == pytest.approx(rad_s_to_rpm(r.spin[i]), rel=1e-9)


def test_cached_commercial_runup_start_is_the_model():
    """The first 0.1 s (100 steps, five revolutions at 3000 rpm) of the journal-bearing run-up, recomputed
    (the integrator's outputs depend only on the past, so a shorter run reproduces the start of the long one)."""
    d = time_cases.cached()
    sp = d["commercial/journal/up/spin"].astype(float)
    n = len(sp)
    t = np.arange(n) * time_cases.DT_OUT
    w0, w1 = rpm_to_rad_s(np.array(time_cases.COMMERCIAL_RPM))
    spin = w0 + (w1 - w0) / time_cases.COMMERCIAL_RUNUP_S * t
    s = time_cases.case_system("commercial", "journal")
    # the long run's journal table spans the whole speed range: interpolated coefficients differ from a
    # short run's by the table's interpolation error only
    r = time_response(s, t[:101], spin[:101], 0.86)
    q = d["commercial/journal/up/q"][:101].astype(float)
    assert np.abs(r.q - q).max() < 2e-4 * np.abs(q).max()


def test_cached_growth_rate_is_the_model():
    d = time_cases.cached()
    rpm, sigma, f = d["commercial/whip/evaluations"][0]
    r = time_cases.whip_run(rpm_to_rad_s(rpm), time_cases.WHIP_RUN_S)
    s2, f2 = time_cases.growth_rate(r.t, r.q)
    assert s2 == pytest.approx(sigma, rel=1e-6, abs=1e-9)
    assert f2 == pytest.approx(f, rel=1e-9)


def test_summary_keys_and_onsets():
    """The linear onset in the cache is the commercial journal map's; the map is read from
    data/stored_results.json (tests/test_stored_results.py checks that its onset is a root of the model's
    least log decrement) instead of recomputed here (a 12-speed map and a Brent search)."""
    from rotorlib.paper import stored
    s = time_cases.summary()
    for kind in time_cases.DIDACTIC_KINDS:
        for a in time_cases.ALPHAS:
            v = s["didactic"]["runup"][kind][f"{a:g}"]
            assert set(v) == {"peak_m", "peak_rpm", "steady_peak_m"}
            assert 0 < v["peak_m"] < 2 * v["steady_peak_m"]
    w = s["commercial"]["whip"]
    assert w["linear_onset_rpm"] == pytest.approx(stored.get("stability_map.commercial.journal").onset_rpm, rel=1e-9)
    assert w["nonlinear_onset_rpm"] == pytest.approx(w["linear_onset_rpm"], rel=0.02)


def test_growth_rate_needs_periods():
    t = np.linspace(0, 0.01, 11)
    with pytest.raises(ValueError, match="periods"):
        time_cases.growth_rate(t, np.zeros((11, 2)))


# ------------------------------------------------------------------ the limit cycle and the whip in a run-up
def _cycle_keys():
    return [f"commercial/cycle/{a * 1e6:g}um" for a in time_cases.CYCLE_STARTS]


@pytest.mark.parametrize("start", range(len(time_cases.CYCLE_STARTS)))
def test_cached_limit_cycle_piece_is_the_model(start):
    """CHECK_S of each limit-cycle run recomputed from its cached state at CHECK_AT_S (on the cycle):
    a constant-speed run restarts exactly from its state."""
    d = time_cases.cached()
    key = _cycle_keys()[start]
    w = rpm_to_rad_s(float(d["commercial/cycle/rpm"]))
    assert float(d["commercial/cycle/rpm"]) == pytest.approx(time_cases.CYCLE_FACTOR * d["commercial/whip/onset"][1], rel=1e-9)
    t = np.linspace(0.0, time_cases.CHECK_S, int(round(time_cases.CHECK_S / time_cases.DT_OUT)) + 1)
    q = d[key + "/check_q"]
    r = time_response(time_cases.whip_system(), t, w, 0.86, q0=d[key + "/check_state"], journal="nonlinear", rtol=1e-5,
                      f_max_hz=time_cases.CYCLE_F_MAX_HZ)
    assert np.abs(r.q - q).max() < 1e-6 * np.abs(q).max()
    # the runs' step (resolving CYCLE_F_MAX_HZ) against time_response's default step (1.25 x the spin frequency),
    # on the first piece (both pieces lie on the same cycle at the same speed: the second would repeat it)
    if start == 0:
        r = time_response(time_cases.whip_system(), t, w, 0.86, q0=d[key + "/check_state"], journal="nonlinear",
                          rtol=1e-5)
        assert r.step < 0.3 * (t[1] - t[0]) and np.abs(r.q - q).max() < 1e-3 * np.abs(q).max()
    # and the cached long run passes through the same points
    i = int(round(time_cases.CHECK_AT_S / time_cases.DT_OUT))
    np.testing.assert_allclose(d[key + "/q"][i:i + len(t)], q, rtol=0, atol=1e-6 * np.abs(q).max())


def test_limit_cycle_is_one_cycle_at_the_unstable_mode():
    """Started below and above it, the whirl ends on the same cycle: equal amplitudes, a flat envelope,
    the frequency of the unstable mode (complex modes, recomputed here)."""
    lc = time_cases.limit_cycle()
    assert lc["limit_cycle_amplitude_m"] == pytest.approx(lc["limit_cycle_amplitude_from_above_m"], rel=0.03)
    assert lc["limit_cycle_flatness"] < 0.05
    lam, _ = time_cases.least_damped_mode(rpm_to_rad_s(lc["limit_cycle_rpm"]))
    assert lam.real > 0                                          # the linearised mode is unstable there
    assert lc["unstable_mode_frequency_hz"] == pytest.approx(lam.imag / (2 * np.pi), rel=1e-9)
    assert lc["limit_cycle_frequency_hz"] == pytest.approx(lc["unstable_mode_frequency_hz"], rel=0.05)
    assert 0 < lc["limit_cycle_journal_whirl_over_clearance"] < 1 and lc["limit_cycle_max_eccentricity"] < 1
    for key in _cycle_keys():                                    # the envelope no longer grows nor decays
        d = time_cases.cached()
        m = time_cases.cycle_measures(d[key + "/t"], d[key + "/q"])
        assert abs(m["drift"]) < 0.02 and abs(m["growth_rate"]) < 0.1 * lam.real


def test_restart_is_the_same_equations():
    """The right-hand side of the restarted system at the shifted state equals the first run's:
    the rigid shift moves the journals by the change of the static positions, the shaft's elastic
    forces do not change, and the advanced unbalance phase gives the same forces."""
    from rotorlib.time_response import _Model
    s = time_cases.case_system("commercial", "journal_ve")
    w0, w1 = rpm_to_rad_s(np.array(time_cases.COMMERCIAL_RPM))
    a = _Model(s, "nonlinear", (0.5, 5000.0), (w0, w1))
    rng = np.random.default_rng(1)
    y = np.zeros(a.n_state)
    y[:a.N] = 2e-6 * rng.standard_normal(a.N)
    y[a.N:2 * a.N] = 2e-6 * w1 * rng.standard_normal(a.N)
    y[2 * a.N:] = a.Pz @ y[:a.N]
    theta = 7.3
    sk, y0, shift = time_cases.restart(s, y, theta, w0, w1)
    b = _Model(sk, "nonlinear", (0.5, 5000.0), (w1, w1))
    assert np.abs(b.e0 - a.e0).max() > 1e-5                      # the static positions do move (m)
    one = np.array([w1])
    fa = a.rhs(y[None], one, 0 * one, a.unbalance(one, 0 * one, np.array([theta])))
    fb = b.rhs(y0[None], one, 0 * one, b.unbalance(one, 0 * one, np.array([0.0])))
    np.testing.assert_allclose(fb, fa, rtol=0, atol=1e-7 * np.abs(fa).max())


def test_cached_whip_runup_start_is_the_model():
    """The first 0.05 s (2.5 revolutions at 3000 rpm) of the nonlinear-film run-up on the journal bearings, recomputed."""
    d = time_cases.cached()
    key = "commercial/whipup/journal"
    w0, w1 = rpm_to_rad_s(np.array(time_cases.COMMERCIAL_RPM))
    t = np.linspace(0.0, 0.05, 51)
    spin = w0 + (w1 - w0) / time_cases.COMMERCIAL_RUNUP_S * t
    r = time_response(time_cases.case_system("commercial", "journal"), t, spin, 0.86, journal="nonlinear",
                      f_max_hz=1.25 * w1 / (2 * np.pi))
    q = d[key + "/q"][:51].astype(float)
    assert np.abs(r.q - q).max() < 1e-5 * np.abs(q).max()


@pytest.mark.parametrize("kind", ["journal", "journal_ve"])
def test_cached_whip_dwell_piece_is_the_model(kind):
    """CHECK_S of the dwell at the top speed recomputed from the cached state one second into it."""
    d = time_cases.cached()
    key = f"commercial/whipup/{kind}"
    st_t = d[key + "/state_t"]
    i = int(np.flatnonzero(st_t > time_cases.COMMERCIAL_RUNUP_S + 0.5)[0])
    w0, w1 = rpm_to_rad_s(np.array(time_cases.COMMERCIAL_RPM))
    s = time_cases.case_system("commercial", kind)
    sk, y0, shift = time_cases.restart(s, d[key + "/states"][i], float(d[key + "/state_theta"][i]), w0, w1)
    t = np.linspace(0.0, time_cases.CHECK_S, int(round(time_cases.CHECK_S / time_cases.DT_OUT)) + 1)
    r = time_response(sk, t, w1, 0.86, q0=y0, journal="nonlinear", f_max_hz=1.25 * w1 / (2 * np.pi))
    j = int(round(st_t[i] / time_cases.DT_OUT))
    q = d[key + "/q"][j:j + len(t)].astype(float)
    assert np.abs(r.q - shift[s.probe_dofs(0.86)] - q).max() < 1e-5 * np.abs(q).max()


def test_growth_integral_is_the_model():
    """The cached growth rates along the run-up are complex modes' (one speed recomputed), the rate
    changes sign at the onset, and the factor is the exponential of their time integral."""
    d = time_cases.cached()
    rpm, sig = d["commercial/whipup/growth_rpm"], d["commercial/whipup/growth_sigma"]
    k = len(rpm) // 2
    lam = time_cases.least_damped_mode(rpm_to_rad_s(rpm[k]))[0]
    # the real part is a small difference of large numbers: it is known to rounding relative to |lambda|, not to itself
    assert lam.real == pytest.approx(sig[k], abs=1e-9 * abs(lam))
    assert abs(sig[0]) < 1e-2 and np.all(sig[1:] > 0)
    rate = np.diff(time_cases.COMMERCIAL_RPM)[0] / time_cases.COMMERCIAL_RUNUP_S
    f, secs = d["commercial/whipup/growth_integral"]
    assert secs == pytest.approx((rpm[-1] - rpm[0]) / rate, rel=1e-12)
    assert f == pytest.approx(np.exp(np.trapezoid(sig, (rpm - rpm[0]) / rate)), rel=1e-12)
