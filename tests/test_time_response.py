"""time_response against what it did not compute: response_direct's steady state, the classical
single-degree-of-freedom run-up (Lewis 1932), the energy balance, and bad input."""
import math

import numpy as np
import pytest
from scipy.integrate import solve_ivp

import rotorlib as rl
from rotorlib import response_direct, time_response
from rotorlib.paper import cases
from rotorlib.units import rpm_to_rad_s

DIDACTIC_VE = (0.02, 0.02, 15.09)   #: m, m, kg: the didactic VE optimum (README Results), rounded


def _steady_error(s, spin, probe, q0, t, skip=0.0, n_modes=None):
    r = time_response(s, t, spin, probe, q0=q0, n_modes=n_modes)
    ss = response_direct(s, [spin], probe=probe).q[0]
    ref = (ss[None, :] * np.exp(1j * r.theta)[:, None]).real
    keep = r.t >= skip
    return np.abs(r.q[keep] - ref[keep]).max() / np.abs(ss).max()


@pytest.mark.parametrize("case, kind, rpm, T", [("didactic", "ve", 3600.0, 0.1), ("didactic", "roller", 3000.0, 0.1),
                                                ("commercial", "journal", 3000.0, 0.05)])
def test_constant_speed_from_the_steady_state_is_the_steady_state(case, kind, rpm, T):
    """T [s] at the spin from the steady state stays on it (six and five revolutions on the didactic rotor, 2.5 on
    the commercial one, whose 100 steps cost as much as the didactic runs together)."""
    design = DIDACTIC_VE if kind == "ve" else None
    s = cases.system(case, kind, design=design)
    n = int(round(T / 1e-3)) + 1
    err = _steady_error(s, rpm_to_rad_s(rpm), cases.probe(case), "steady", np.linspace(0, T, n))
    assert err < 1e-3


def test_from_rest_the_transient_decays_to_the_steady_state():
    """A Jeffcott-like rotor on damped bearings (first modes zeta ~ 0.05) at 2500 rpm: after 0.5 s the
    response started from rest is response_direct's to <= 1e-3."""
    s = _jeffcott(k=1e6, c=5e3)
    err = _steady_error(s, rpm_to_rad_s(2500.0), 0.3, "rest", np.linspace(0, 0.6, 601), skip=0.5)
    assert err < 1e-3
    early = _steady_error(s, rpm_to_rad_s(2500.0), 0.3, "rest", np.linspace(0, 0.05, 51))
    assert early > 0.1                       # the start really is a transient


def _jeffcott(k=2e6, c=1e4):
    """A central disc on a thin shaft, soft damped bearings: one forward mode dominates at the disc."""
    rotor = rl.Rotor([rl.ShaftSection(length=0.6, outer_diameter=0.02)],
                     [rl.Disc(position=0.3, outer_diameter=0.15, thickness=0.02)], n_elements=4)
    b = rl.LinearBearing(kxx=k, cxx=c)
    return rl.RotorSystem(rotor, [(0.0, b), (0.6, b)], [rl.Unbalance(0.3, 1e-4)], probes=[0.3])


def _sdof_runup(zeta, eta, r0, r1):
    """Classical SDOF run-up, non-dimensional: z'' + 2 zeta z' + z = (W^2 - i eta) e^{i th}, W = r0 + eta tau,
    from its steady state at W = r0. Returns (peak |z|, W at the peak). (Real and imaginary parts written out,
    (W^2 - i eta) e^{i th} = W^2 cos th + eta sin th + i (W^2 sin th - eta cos th): the same ODE as in complex
    arithmetic, the same steps, about half the time per evaluation.) The steps are DOP853's own at rtol 1e-10 (no
    max_step: a cap of 0.2 forced 2503 steps where the error control takes 1501, and moved the peak by 7e-11 of it
    on the three runs of this file)."""
    cos, sin = math.cos, math.sin

    def f(tau, y):
        zr, zi, vr, vi = y
        W2 = (r0 + eta * tau) ** 2
        th = r0 * tau + 0.5 * eta * tau * tau
        c, s = cos(th), sin(th)
        return np.array([vr, vi, W2 * c + eta * s - 2 * zeta * vr - zr, W2 * s - eta * c - 2 * zeta * vi - zi])
    z0 = r0 ** 2 / (1 - r0 ** 2 + 2j * zeta * r0)
    v0 = 1j * r0 * z0
    T = (r1 - r0) / eta
    sol = solve_ivp(f, (0, T), [z0.real, z0.imag, v0.real, v0.imag], method="DOP853", rtol=1e-10, atol=1e-12,
                    dense_output=True)
    tau = np.linspace(0, T, 20001)
    y = sol.sol(tau)
    amp = np.hypot(y[0], y[1])
    i = int(np.argmax(amp))
    return amp[i], r0 + eta * tau[i]


def test_sdof_reference_reproduces_lewis_asymptote():
    """The undamped peak A_max / e -> 1.47 / sqrt(eta) (Lewis 1932) as eta -> 0. Started on the steady state at
    0.8 omega_n (as notebook 15's SDOF): the peak at 1.07 omega_n is the run's largest amplitude by 1.3 omega_n, and
    A_max sqrt(eta) is 1.4893 from 0.8 to 1.3 against 1.4912 from 0.5 to 1.6, at less than half the cost."""
    a, w = _sdof_runup(0.0, 1e-3, 0.8, 1.3)
    assert a * np.sqrt(1e-3) == pytest.approx(1.47, rel=0.02) and 1.0 < w < 1.2
    a2, _ = _sdof_runup(0.0, 1e-2, 0.8, 2.0)
    assert abs(a2 * 0.1 - 1.47) > abs(a * np.sqrt(1e-3) - 1.47)    # the approach is from above


def test_runup_through_a_critical_matches_the_sdof_theory():
    """Peak ratio A_max / A_ss,max and the speed of the peak, rotor against the SDOF with the rotor's
    own omega_n and zeta (complex_modes), eta = alpha / omega_n^2 = 4e-3, to a few percent."""
    s = _jeffcott()
    cm = rl.complex_modes(s, 300.0, f_max_hz=100.0)
    fw = [i for i, w in enumerate(cm.whirl) if w == "forward"][0]
    wn, zeta = abs(cm.eigenvalues[fw]), float(cm.damping_ratio[fw])
    eta = 4e-3
    alpha = eta * wn ** 2
    r0, r1 = 0.6, 1.5
    T = (r1 - r0) * wn / alpha
    t = np.linspace(0, T, 2001)
    r = time_response(s, t, r0 * wn + alpha * t, 0.3)
    ws = np.linspace(0.8, 1.2, 801) * wn
    ss = response_direct(s, ws, probe=0.3).amplitude.max(axis=1)
    ratio_rotor = r.amplitude.max() / ss.max()
    peak_rotor = r.spin[np.argmax(r.amplitude)] / ws[np.argmax(ss)]
    a, wpk = _sdof_runup(zeta, eta, r0, r1)
    rr = np.linspace(0.8, 1.2, 8001)
    ass = rr ** 2 / np.abs(1 - rr ** 2 + 2j * zeta * rr)
    ratio_sdof = a / ass.max()
    peak_sdof = wpk / rr[np.argmax(ass)]
    assert ratio_rotor == pytest.approx(ratio_sdof, rel=0.03)
    assert ratio_rotor < 0.9                              # a real attenuation: the test can fail
    assert peak_rotor - 1 == pytest.approx(peak_sdof - 1, rel=0.05)     # the delay of the peak


@pytest.mark.parametrize("n_modes", [None, 20])
def test_energy_balance(n_modes):
    """Work of the unbalance (+ the drive's work through the angular-acceleration term) equals the
    dissipated energy plus the change of stored energy, didactic VE optimum, 1000 -> 1750 rpm in 0.05 s,
    on every DOF and in the reduced basis (whose outputs, mapped back, keep the balance). The balance holds
    to 3e-7 of the unbalance work (the trapezoid rule over 0.05 ms outputs; 1.3e-7 over 0.1 s to 2500 rpm),
    so 1e-5 resolves the drive's work (2.7e-4 of it): a dropped term fails."""
    s = cases.system("didactic", "ve", design=DIDACTIC_VE)
    t = np.linspace(0, 0.05, 1001)
    r = time_response(s, t, rpm_to_rad_s(1000 + 15000 * t), 0.4, n_modes=n_modes)
    e = r.energy()
    lhs = e["unbalance"] + e["drive"]
    rhs = e["dissipated"] + e["stored"]
    scale = np.abs(e["unbalance"]).max()
    assert np.abs(lhs - rhs).max() < 1e-5 * scale
    assert np.abs(e["drive"]).max() > 10 * 1e-5 * scale        # the drive's work is resolved by the tolerance
    assert e["dissipated"][-1] > 0.5 * scale                   # the sheets do dissipate


def test_callable_spin_equals_array_spin():
    """On the small Jeffcott-like rotor (36 DOFs; what is checked -- the spin schedule from a callable, the phase
    integral, the state's parts -- does not depend on the size: rotorlib.rotor_example's 100 DOFs took 8x as long)."""
    s = _jeffcott()
    t = np.linspace(0, 0.03, 31)
    a = time_response(s, t, 100 + 2000 * t, 0.3)
    b = time_response(s, t, lambda x: 100 + 2000 * x, 0.3)
    np.testing.assert_allclose(a.q, b.q, rtol=0, atol=1e-9 * np.abs(a.q).max())
    np.testing.assert_allclose(a.theta, 100 * t + 1000 * t ** 2, rtol=1e-12)
    q, v, z = a.state(-1)
    assert q.shape == (s.n_composed,) and v.shape == (s.n_composed,) and z.shape == (0,)


def test_loss_factor_support_reproduces_its_steady_state():
    """A hysteretic bearing in time: the equivalent viscous damper eta k / Omega at the spin gives
    the synchronous steady state exactly."""
    s0 = rl.rotor_example()
    b = rl.LossFactorBearing(kxx=5e7, eta=0.1)
    s = rl.RotorSystem(s0.rotor, [(0.1, b), (1.1, b)], s0.unbalances, probes=[0.6])
    err = _steady_error(s, 400.0, 0.6, "steady", np.linspace(0, 0.05, 51))
    assert err < 1e-3


def test_bad_input():
    s = rl.rotor_example()
    t = np.linspace(0, 0.01, 11)
    with pytest.raises(ValueError, match="t \\[s\\] must be strictly increasing"):
        time_response(s, t[::-1], 100.0, 0.6)
    with pytest.raises(ValueError, match="spin \\[rad/s\\]"):
        time_response(s, t, np.full(11, np.nan), 0.6)
    with pytest.raises(ValueError, match="spin \\[rad/s\\]"):
        time_response(s, t, -np.ones(11), 0.6)
    with pytest.raises(ValueError, match="spin \\[rad/s\\]"):
        time_response(s, t, np.ones(5), 0.6)
    with pytest.raises(ValueError, match="probe"):
        time_response(s, t, 100.0, 5.0)
    with pytest.raises(ValueError, match="q0"):
        time_response(s, t, 100.0, 0.6, q0=np.zeros(7))
    with pytest.raises(ValueError, match="q0"):
        time_response(s, t, 100.0, 0.6, q0="moving")
    with pytest.raises(ValueError, match="MAX_STEPS"):
        time_response(s, np.array([0.0, 1e4]), 100.0, 0.6)
    with pytest.raises(ValueError, match="journal"):
        time_response(s, t, 100.0, 0.6, journal="cubic")
    with pytest.raises(ValueError, match="rtol"):
        time_response(s, t, 100.0, 0.6, rtol=0.5)
    with pytest.raises(ValueError, match="n_modes"):
        time_response(s, t, 100.0, 0.6, n_modes=-1)
    with pytest.raises(ValueError, match="n_modes"):
        time_response(s, t, 100.0, 0.6, n_modes=10 ** 6)
    sj = cases.system("commercial", "journal")
    with pytest.raises(ValueError, match="journal bearing"):
        time_response(sj, t, 0.0, 0.86)


@pytest.mark.parametrize("kind, n_modes", [("journal", None), ("journal_ve", None), ("journal", 40)])
def test_nonlinear_film_at_small_amplitude_is_the_linear_steady_state(kind, n_modes):
    """The nonlinear Ocvirk film, mounted directly or inside the VE chain, on every DOF or in the
    reduced basis: at the unbalance response's few micrometres (a few % of the 150 um clearance) the
    run stays on the linear steady state to 1e-3."""
    design = (2e-3, 2.93e-2, 200.0) if kind == "journal_ve" else None     # the commercial optimum, rounded
    s = cases.system("commercial", kind, design=design)
    w = rpm_to_rad_s(3000.0)
    t = np.linspace(0, 0.05, 51)
    r = time_response(s, t, w, 0.86, journal="nonlinear", n_modes=n_modes)
    ss = response_direct(s, [w], probe=0.86).q[0]
    ref = (ss[None, :] * np.exp(1j * r.theta)[:, None]).real
    err = np.abs(r.q - ref).max() / np.abs(ss).max()
    assert 1e-6 < err < 1e-3            # close, and not identical: the film really is nonlinear


# ---------------------------------------------------------------- the reduced (Craig-Bampton) basis
@pytest.mark.parametrize("case, kind, rpm, n_modes", [("didactic", "ve", 3600.0, 20), ("didactic", "roller", 3000.0, 20),
                                                      ("commercial", "journal", 3000.0, 40)])
def test_reduced_basis_stays_on_the_full_steady_state(case, kind, rpm, n_modes):
    """In the Craig-Bampton basis (n_modes shaft modes; supports, support masses and unbalance nodes
    physical) a constant-speed run from the reduced steady state stays on response_direct's steady
    state of the full system to 1e-3 (measured: 1e-6 to 1e-5)."""
    design = DIDACTIC_VE if kind == "ve" else None
    s = cases.system(case, kind, design=design)
    err = _steady_error(s, rpm_to_rad_s(rpm), cases.probe(case), "steady", np.linspace(0, 0.1, 101), n_modes=n_modes)
    assert err < 1e-3


def test_reduced_run_up_converges_to_the_full_run():
    """The VE optimum run up from 1000 rpm at 15 000 rpm/s for 0.05 s: the reduced run's difference from the
    full run falls as modes are added (4 modes visibly off, 20 modes <= 1e-4: 5.8e-5 and 5.7e-7 here, 8.2e-5 and
    8.0e-7 over 0.1 s; measured 6e-6 on the 3 s run-up of rotorlib/paper/bench_time.py)."""
    s = cases.system("didactic", "ve", design=DIDACTIC_VE)
    t = np.linspace(0, 0.05, 51)
    spin = rpm_to_rad_s(1000 + 15000 * t)
    full = time_response(s, t, spin, 0.4)
    scale = np.abs(full.q).max()
    d = {m: np.abs(time_response(s, t, spin, 0.4, n_modes=m).q - full.q).max() / scale for m in (4, 20)}
    assert d[20] < 1e-4
    assert d[4] > 10 * d[20]                   # the truncation is real: the test can fail


def test_reduced_basis_with_every_mode_is_the_full_system():
    """Every fixed-interface mode kept: the basis spans the whole space and the run is the full one
    (to the Newton tolerance). On the small Jeffcott-like rotor: 30 interior DOFs in 30 modes (rotorlib.rotor_example's
    94 took 8x as long and check the same identity)."""
    s = _jeffcott()
    bnd = {4 * node + a for node, _ in s.supports for a in (0, 1)}
    bnd |= {4 * s.rotor.node_at(u.position) + a for u in s.unbalances for a in (0, 1)}
    n_all = s.n - len(bnd)
    t = np.linspace(0, 0.02, 21)
    full = time_response(s, t, 100 + 2000 * t, 0.3)
    red = time_response(s, t, 100 + 2000 * t, 0.3, n_modes=n_all)
    assert red.model.Nr == s.n_composed
    np.testing.assert_allclose(red.y, full.y, rtol=0, atol=1e-7 * np.abs(full.y).max(axis=0).max())


def test_ocvirk_force_against_direct_quadrature():
    """The film force (rotorlib.journal.ocvirk_force) against scipy's adaptive quadrature of the
    short-bearing pi-film integral written directly in theta, F = R mu L^3 int_{g<0} g n / h^3."""
    from scipy.integrate import quad
    from rotorlib.journal import ocvirk_force
    R, L, c, mu = 0.05, 0.03, 1e-4, 0.1
    rng = np.random.default_rng(3)
    for _ in range(6):
        eps, ang = rng.uniform(0.05, 0.85), rng.uniform(0, 2 * np.pi)
        q = eps * c * np.array([np.cos(ang), np.sin(ang)])
        qd = rng.standard_normal(2) * 1e-3
        spin = rng.uniform(50.0, 500.0)
        A = 0.5 * spin * q[1] - qd[0]
        B = -0.5 * spin * q[0] - qd[1]

        def integrand(th, k):
            g = A * np.sin(th) + B * np.cos(th)
            h = c - q[0] * np.sin(th) - q[1] * np.cos(th)
            return min(g, 0.0) * (np.sin(th), np.cos(th))[k] / h ** 3
        brk = [th for th in (np.arctan2(-B, A) % np.pi, np.arctan2(-B, A) % np.pi + np.pi)]
        ref = [R * mu * L ** 3 * quad(integrand, 0, 2 * np.pi, args=(k,), points=brk, epsabs=0, epsrel=1e-12,
                                      limit=200)[0] for k in (0, 1)]
        f = ocvirk_force(q, qd, spin, 2 * R, L, c, mu)
        np.testing.assert_allclose(f, ref, rtol=1e-8, atol=1e-10 * np.abs(ref).max())
