"""The paper's rotors in time: run-ups through the first critical, the commercial rotor's oil whip.

Heavy runs (tens of thousands of implicit steps) are computed once by :func:`build_cache` into
``data/time_runs.npz`` (``python -m rotorlib.paper.time_cases``); ``tests/test_time_cases.py``
recomputes runs and checks that the file holds what the model gives. The notebooks and
summary.json read the file.

* Didactic rotor, roller bearing and VE optimum: run-ups 300 -> 6000 rpm at constant angular
  acceleration ``ALPHAS`` and one run-down, from the steady state at the first speed.
* Commercial rotor: run-up 3000 -> 12 000 rpm in ``COMMERCIAL_RUNUP_S`` on the calibrated journal
  bearing (coefficients at the instantaneous speed), on the VE optimum and on the journal bearing
  mounted in the VE optimum.
* Oil whip: the commercial rotor without unbalance on the nonlinear (Ocvirk) journal bearings at
  constant speed, started on its least damped mode; the growth rate of the whirl against speed and
  the threshold where it changes sign (bracketing root search, :func:`nonlinear_onset_rpm`).
* The limit cycle: the same at CYCLE_FACTOR x the linear onset from CYCLE_STARTS below and above
  the cycle (:func:`cycle_run`, :func:`cycle_measures`, :func:`limit_cycle`).
* The whip in a run-up: the commercial run-up on the nonlinear film, then a dwell at the top speed
  (:func:`whip_runup`, in pieces restarted exactly by :func:`restart`), on the journal bearing, the
  VE optimum and the journal bearing in the VE support; the growth exp(int sigma dt) a run-up gives
  the whirl (:func:`growth_integral`).

``build_cache(parts=...)`` rebuilds groups of runs (PARTS) and keeps the others in the file.

Notebooks: 15_run_up.ipynb, 16_oil_whip.ipynb
"""
import os
from functools import lru_cache
from pathlib import Path

import numpy as np
import scipy.linalg as sla

from .. import checks
from ..viscoelastic import DATA_DIR
from ..stability import complex_modes
from ..system import RotorSystem
from ..time_response import time_response
from ..units import rad_s_to_rpm, rpm_to_rad_s
from . import cases, results

_CHECKOUT = Path(__file__).resolve().parents[2] / "data"      # a checkout's data/, beside this package
_DIR = _CHECKOUT if (_CHECKOUT / "table4_vem.csv").is_file() else DATA_DIR
CACHE = Path(os.environ.get("ROTORLIB_TIME_CACHE") or _DIR / "time_runs.npz")
#: the cached runs: $ROTORLIB_TIME_CACHE, else data/time_runs.npz of the checkout this module is in, else rotorlib.data's
ALPHAS = (100.0, 300.0, 1000.0)           #: rad/s^2, the didactic run-up accelerations
DIDACTIC_RPM = (300.0, 6000.0)            #: rpm, the didactic run-up range
DIDACTIC_KINDS = ("roller", "ve")         #: supports run up
RUNDOWN_ALPHA = 300.0                     #: rad/s^2, the run-down
COMMERCIAL_RPM = (3000.0, 12000.0)        #: rpm
COMMERCIAL_RUNUP_S = 4.0                  #: s, the commercial run-up's duration
COMMERCIAL_KINDS = ("journal", "ve", "journal_ve")
DT_OUT = 1e-3                             #: s, output step of the cached runs
WHIP_AMPLITUDE = 5e-6                     #: m, the starting whirl at the probe (3 % of the clearance)
WHIP_RUN_S = 0.3                          #: s, a growth-rate run
WHIP_FACTORS = (0.95, 1.05)               #: x linear onset, the two constant-speed whip runs
WHIP_LONG_S = 2.0                         #: s, the two constant-speed whip runs
ONSET_RTOL = 2e-3                         #: relative bracket width that ends the onset search


def design(case, kind):
    """(h1, h2, m) of the paper-style optimum for VE kinds, else None."""
    return results.optimum(case).x if kind in ("ve", "journal_ve") else None


def case_system(case, kind):
    """The paper's RotorSystem (its mesh has nodes at the probe)."""
    return cases.system(case, kind, design=design(case, kind))


def runup(case, kind, alpha, rpm_range, down=False, journal="linear", rtol=1e-6, f_max_hz=None):
    """Run-up (or run-down) at constant angular acceleration alpha [rad/s^2] over rpm_range [rpm],
    from the steady state at the first speed; outputs every DT_OUT; ``rtol`` [-] and ``f_max_hz``
    [Hz] as in time_response. Returns a TimeResponse.

    Notebook: 15_run_up.ipynb
    """
    alpha = checks.positive_scalar("alpha", alpha, "rad/s^2")
    w0, w1 = rpm_to_rad_s(np.asarray(rpm_range, dtype=float))
    if down:
        w0, w1 = w1, w0
    T = abs(w1 - w0) / alpha
    n = int(round(T / DT_OUT))
    t = np.linspace(0.0, T, n + 1)
    spin = w0 + np.sign(w1 - w0) * alpha * t
    return time_response(case_system(case, kind), t, spin, cases.probe(case), journal=journal, rtol=rtol,
                         f_max_hz=f_max_hz)


def steady_peak(case, kind, rpm_range, n=1200):
    """(peak amplitude [m], speed [rpm]) of response_direct over rpm_range at the probe (max of |u|, |w|)."""
    from ..response import response_direct
    w = rpm_to_rad_s(np.linspace(*rpm_range, n))
    a = response_direct(case_system(case, kind), w, probe=cases.probe(case)).amplitude.max(axis=1)
    i = int(np.argmax(a))
    return float(a[i]), float(rad_s_to_rpm(w[i]))


# ------------------------------------------------------------------ oil whip
def whip_system():
    """The commercial rotor on the calibrated journal bearings, no unbalance, probe at 0.86 m."""
    s = case_system("commercial", "journal")
    return RotorSystem(s.rotor, [(y, sup) for (_, sup), y in zip(s.supports, cases.support_positions("commercial"))],
                       [], probes=[cases.probe("commercial")])


def least_damped_mode(spin):
    """(eigenvalue [rad/s], shape) of the least damped mode of the linearised whip system at spin."""
    cm = complex_modes(whip_system(), spin, f_max_hz=200.0)
    i = int(np.argmin(cm.damping_ratio))
    return cm.eigenvalues[i], cm.shapes[:, i]


def whip_start(spin, amplitude=WHIP_AMPLITUDE):
    """Initial state (displacement, velocity) along the least damped mode, largest probe motion = amplitude."""
    s = whip_system()
    lam, v = least_damped_mode(spin)
    v = v / np.abs(v[s.probe_dofs(cases.probe("commercial"))]).max() * amplitude
    return np.concatenate([v.real, (lam * v).real])


def whip_run(spin, T, amplitude=WHIP_AMPLITUDE, journal="nonlinear", rtol=1e-5, f_max_hz=None):
    """Constant-speed run of the whip system from its least damped mode (``rtol`` [-], ``f_max_hz``
    [Hz] as in time_response). Returns a TimeResponse.

    Notebook: 16_oil_whip.ipynb
    """
    t = np.linspace(0.0, T, int(round(T / DT_OUT)) + 1)
    return time_response(whip_system(), t, spin, cases.probe("commercial"), q0=whip_start(spin, amplitude),
                         journal=journal, rtol=rtol, f_max_hz=f_max_hz)


def growth_rate(t, q):
    """Growth rate [1/s] and frequency [Hz] of a decaying or growing whirl q (nt, 2) [m]: a straight-line
    fit of log w at the successive maxima of the vertical displacement w (each located to a fraction of
    the output step by a parabola through three samples), and the inverse of their mean spacing.

    Examples
    --------
    >>> t = np.linspace(0, 1, 1001)
    >>> q = np.c_[np.zeros_like(t), np.exp(0.5 * t) * np.cos(2 * np.pi * 20 * t)]
    >>> [round(v, 3) for v in growth_rate(t, q)]        # 1/s, Hz
    [0.5, 20.0]

    Notebook: 16_oil_whip.ipynb
    """
    u = q[:, 1]
    i = np.flatnonzero((u[1:-1] > u[:-2]) & (u[1:-1] >= u[2:])) + 1        # maxima of w
    i = i[u[i] > 0]
    if len(i) < 4:
        checks.error("growth_rate: fewer than 4 whirl periods in the run; lengthen it")
    # sub-sample peak times by a parabola through the three samples
    y0, y1, y2 = u[i - 1], u[i], u[i + 1]
    dt = t[1] - t[0]
    off = 0.5 * (y0 - y2) / (y0 - 2 * y1 + y2)
    tp = t[i] + off * dt
    amp = y1 - 0.25 * (y0 - y2) * off
    sigma = np.polyfit(tp, np.log(amp), 1)[0]
    return float(sigma), float(1.0 / np.mean(np.diff(tp)))


def nonlinear_onset_rpm(lo_factor=0.97, hi_factor=1.03, T=WHIP_RUN_S, linear_onset_rpm=None):
    """Threshold speed [rpm] of the oil whip with the nonlinear film: the speed where the growth rate
    of a small whirl (WHIP_AMPLITUDE) changes sign, by a bracketing (Illinois regula falsi) search
    between lo_factor and hi_factor x the linear onset, to ONSET_RTOL.

    Returns (onset_rpm, evaluations [(rpm, growth rate [1/s], frequency [Hz])]).

    Notebook: 16_oil_whip.ipynb
    """
    from .stability_maps import onset_rpm
    lin = onset_rpm("commercial", "journal") if linear_onset_rpm is None else linear_onset_rpm
    ev = []

    def g(rpm):
        r = whip_run(rpm_to_rad_s(rpm), T)
        s, f = growth_rate(r.t, r.q)
        ev.append((float(rpm), s, f))
        return s

    a, b = lo_factor * lin, hi_factor * lin
    fa, fb = g(a), g(b)
    if not fa < 0 < fb:
        checks.error(f"nonlinear_onset_rpm: the bracket [{a:.0f}, {b:.0f}] rpm does not hold the threshold "
                     f"(growth rates {fa:.3g}, {fb:.3g} 1/s)")
    side = 0
    while (b - a) > ONSET_RTOL * lin:
        c = b - fb * (b - a) / (fb - fa)
        fc = g(c)
        if fc < 0:
            a, fa = c, fc
            if side == -1:
                fb *= 0.5
            side = -1
        else:
            b, fb = c, fc
            if side == 1:
                fa *= 0.5
            side = 1
        if len(ev) > 8:
            break
    return float(b - fb * (b - a) / (fb - fa)), ev


SEEDED_RPM = (9000.0, 12000.0)            #: rpm, the seeded journal-bearing run-up
SEEDED_S = 3.0                            #: s, its duration
SEED_AMPLITUDE = 1e-6                     #: m, the whirl added along the least damped mode at the start


def seeded_journal_runup():
    """Run-up of the commercial rotor (with its unbalance) on the linear(ised) journal bearings,
    SEEDED_RPM in SEEDED_S, from the steady state plus a SEED_AMPLITUDE whirl along the least damped
    mode: the unstable mode needs a seed, and a run through the onset gives it little of its own.

    Notebook: 16_oil_whip.ipynb
    """
    s = case_system("commercial", "journal")
    w0, w1 = rpm_to_rad_s(np.asarray(SEEDED_RPM))
    t = np.linspace(0.0, SEEDED_S, int(round(SEEDED_S / DT_OUT)) + 1)
    spin = w0 + (w1 - w0) / SEEDED_S * t
    y = time_response(s, t[:2], spin[:2], cases.probe("commercial")).y[0]         # the steady state at w0
    y[:2 * s.n_composed] += whip_start(w0, SEED_AMPLITUDE)
    return time_response(s, t, spin, cases.probe("commercial"), q0=y)


# ------------------------------------------------------------------ the limit cycle
CYCLE_FACTOR = 1.05                       #: x linear onset, the limit-cycle runs
CYCLE_STARTS = (50e-6, 100e-6)            #: m at the probe, along the least damped mode: below and above the cycle
CYCLE_S = 4.0                             #: s, each limit-cycle run
CYCLE_LAST_S = 1.0                        #: s, the end of a run over which the cycle is measured
CHECK_S = 0.05                            #: s, the piece tests/test_time_cases.py recomputes from a cached state
CHECK_AT_S = 3.5                          #: s, where that piece starts in the limit-cycle runs
CYCLE_F_MAX_HZ = 50.0                     #: Hz, resolved by the limit-cycle runs (the whirl: 36 Hz; no unbalance)


@lru_cache(maxsize=1)
def linear_onset_rpm():
    """Linear onset of the oil whip [rpm]: complex modes of the commercial rotor on the calibrated
    journal bearings (rotorlib.paper.stability_maps.onset_rpm).

    Examples
    --------
    >>> round(float(cached("commercial/whip/onset")[1]))          # rpm, the cached value (tests check it)
    9996
    """
    from .stability_maps import onset_rpm
    return float(onset_rpm("commercial", "journal"))


def cycle_run(amplitude, T=CYCLE_S):
    """Constant-speed run at CYCLE_FACTOR x the linear onset on the nonlinear film, no unbalance,
    started along the least damped mode with ``amplitude`` [m] at the probe. Returns a TimeResponse.

    Examples
    --------
    >>> CYCLE_FACTOR, [round(a * 1e6) for a in CYCLE_STARTS], CYCLE_S      # -, um, s: the cached runs
    (1.05, [50, 100], 4.0)

    Notebook: 16_oil_whip.ipynb
    """
    return whip_run(rpm_to_rad_s(CYCLE_FACTOR * linear_onset_rpm()), T, amplitude=amplitude,
                    f_max_hz=CYCLE_F_MAX_HZ)


def whirl_maxima(t, x):
    """Times [s] and values [m] of the successive positive maxima of x (nt,), each located to a
    fraction of the output step by a parabola through three samples.

    Examples
    --------
    >>> t = np.linspace(0, 1, 1001)
    >>> tp, a = whirl_maxima(t, 2.0 * np.cos(2 * np.pi * 10.3 * t))
    >>> round(float(np.diff(tp).mean()), 5), round(float(a.min()), 4)       # s, m
    (0.09709, 2.0)

    Notebook: 16_oil_whip.ipynb
    """
    x = np.asarray(x, dtype=float)
    i = np.flatnonzero((x[1:-1] > x[:-2]) & (x[1:-1] >= x[2:])) + 1
    i = i[x[i] > 0]
    y0, y1, y2 = x[i - 1], x[i], x[i + 1]
    off = 0.5 * (y0 - y2) / (y0 - 2 * y1 + y2)
    return t[i] + off * (t[1] - t[0]), y1 - 0.25 * (y0 - y2) * off


def spectral_peak_hz(t, x, pad=16):
    """Frequency [Hz] of the largest line of the spectrum of x (nt,) (Hann window, zero-padded
    ``pad`` times, refined by a parabola through the three largest bins of log amplitude).

    Examples
    --------
    >>> t = np.arange(0, 1.0, 1e-3)
    >>> round(spectral_peak_hz(t, np.sin(2 * np.pi * 36.2 * t)), 2)
    36.2

    Notebook: 16_oil_whip.ipynb
    """
    x = np.asarray(x, dtype=float)
    x = (x - x.mean()) * np.hanning(len(x))
    n = pad * len(x)
    a = np.abs(np.fft.rfft(x, n))
    f = np.fft.rfftfreq(n, t[1] - t[0])
    k = int(np.argmax(a[1:-1])) + 1
    y0, y1, y2 = np.log(a[k - 1:k + 2])
    return float(f[k] + 0.5 * (y0 - y2) / (y0 - 2 * y1 + y2) * (f[1] - f[0]))


def cycle_measures(t, q, last_s=CYCLE_LAST_S):
    """The whirl over the last ``last_s`` [s] of a run q (nt, 2) [m] at times t [s], about its mean
    there (over whole periods): dict of ``amplitude_m`` (mean of the maxima of the vertical
    displacement w at the probe), ``flatness`` ((max - min) / mean of those maxima),
    ``drift`` (relative change of the mean maximum from the first to the second half of the window),
    ``frequency_hz`` (spectral peak of w) and ``growth_rate`` [1/s] (:func:`growth_rate` over the window).

    Examples
    --------
    >>> t = np.arange(0, 2.0, 1e-3)
    >>> q = np.c_[0 * t, 3e-6 + 8e-5 * np.cos(2 * np.pi * 35.8 * t)]      # a cycle of 80 um about a 3 um offset
    >>> m = cycle_measures(t, q)
    >>> round(m["amplitude_m"] * 1e6, 1), round(m["flatness"], 3), round(m["frequency_hz"], 2)
    (80.0, 0.0, 35.8)

    Notebook: 16_oil_whip.ipynb
    """
    t = np.asarray(t, dtype=float)
    q = np.asarray(q, dtype=float)
    k = t >= t[-1] - last_s
    t, q = t[k], q[k]
    tp, _ = whirl_maxima(t, q[:, 1] - q[:, 1].mean())
    whole = (t >= tp[0]) & (t < tp[-1])                           # a whole number of whirl periods
    q = q - q[whole].mean(axis=0)
    tp, a = whirl_maxima(t, q[:, 1])
    h = tp < tp.mean()
    return dict(amplitude_m=float(a.mean()), flatness=float(np.ptp(a) / a.mean()),
                drift=float(a[~h].mean() / a[h].mean() - 1), frequency_hz=spectral_peak_hz(t, q[:, 1]),
                growth_rate=growth_rate(t, q)[0])


def journal_positions(r):
    """Journal centres in their bearings (nt, J, 2) [m] along a journal="nonlinear" TimeResponse r:
    the static position at the run's first spin plus the relative motion of the film's DOFs.

    Examples
    --------
    >>> r = whip_run(1100.0, 0.004, f_max_hz=50.0)                  # 4 ms at 1100 rad/s
    >>> p = journal_positions(r)
    >>> p.shape, bool(np.all(np.hypot(p[..., 0], p[..., 1]) < cases.journal_data()["clearance"]))
    ((5, 2, 2), True)

    Notebook: 16_oil_whip.ipynb
    """
    m = r.model
    if not getattr(m, "journals", None) or m.journal != "nonlinear":
        checks.error("r must be a journal='nonlinear' run of a system with journal bearings")
    d = (r.y[:, :m.N] @ m.Pj.T).reshape(len(r.t), -1, 2)
    return m.e0 + d


# ------------------------------------------------------------------ restarting a run
def _rigid_shift(system, delta):
    """Composed displacements (N,) [m]: a rigid translation and tilt of the rotor alone (support
    masses fixed) that moves the journals (in their bearings) by ``delta`` (J, 2) [m]; K q is unchanged."""
    from ..time_response import _Model
    m = _Model(system, "linear", (0.5, 5000.0), (1.0, 1.0))
    n = system.n
    null = sla.null_space(system.rotor.K, rcond=1e-9)           # the rotor's rigid-body motions
    if null.shape[1] != 4:
        checks.error(f"the rotor's stiffness has {null.shape[1]} rigid-body motions; expected 4")
    Z = np.zeros((m.N, 4))
    Z[:n] = null
    c, *_ = np.linalg.lstsq(m.Pj @ Z, np.ravel(delta), rcond=None)
    d = Z @ c
    if not np.allclose(m.Pj @ d, np.ravel(delta), rtol=1e-9, atol=1e-12 * max(np.abs(delta).max(), 1e-9)):
        checks.error("the journals' shift cannot be made by a rigid motion of the rotor")
    return d


def restart(system, y, theta, spin_from, spin_to, journal="nonlinear"):
    """Restart a run of ``system`` from its state ``y`` (n_state,) at unbalance angle ``theta`` [rad]
    at a constant spin ``spin_to`` [rad/s]: the system with every unbalance phase advanced by theta
    and the state expressed about the static journal positions at spin_to instead of those at the
    run's first spin ``spin_from`` (time_response measures the nonlinear film's DOFs from the static
    position at the first spin). Returns (system, y0, shift): shift (N,) [m] is added to the
    composed displacements (subtract it from the restarted run's to return to the first run's frame).

    Examples
    --------
    >>> s = case_system("commercial", "journal")
    >>> s2, y0, shift = restart(s, np.zeros(2 * s.n_composed), 0.5, 314.0, 1257.0)
    >>> K = s.rotor.K
    >>> round(s2.unbalances[0].phase, 2), bool(np.abs(K @ shift[:s.n]).max() < 1e-9 * np.abs(K).max() * np.abs(shift).max())
    (0.5, True)

    Notebook: 16_oil_whip.ipynb
    """
    from ..journal import static_journal_position
    from ..supports import JournalSpring
    ubs = [type(u)(u.position, u.magnitude, float((u.phase + theta) % (2 * np.pi))) for u in system.unbalances]
    s = RotorSystem(system.rotor, [(yy, sup) for (_, sup), yy in zip(system.supports, _positions(system))], ubs,
                    probes=list(system.probes))
    N = system.n_composed
    shift = np.zeros(N)
    if journal == "nonlinear":
        sps = [sp for _, sup in system.supports for sp in sup.springs if isinstance(sp, JournalSpring)]
        if sps:
            delta = np.array([static_journal_position(spin=spin_from, **sp.params)
                              - static_journal_position(spin=spin_to, **sp.params) for sp in sps])
            shift = _rigid_shift(system, delta)
    y0 = np.array(y, dtype=float)
    y0[:N] += shift
    return s, y0, shift


def _positions(system):
    return [float(system.rotor.nodes[node]) for node, _ in system.supports]


# ------------------------------------------------------------------ the whip in a run-up
DWELL_S = {"journal": 6.0, "ve": 2.0, "journal_ve": 2.0}     #: s, the dwell at the top speed after the run-up
WHIPUP_RTOL = 1e-4                        #: -, the run-ups with a dwell: error per period at WHIPUP_F_MAX_HZ
WHIPUP_F_MAX_HZ = 200.0                   #: Hz, the 1x line at the top speed
DWELL_PIECE_S = 2.0                       #: s, the dwell is run (and cached) in pieces of this length
STATE_EVERY_S = 1.0                       #: s, full states cached this often along the long runs


def growth_integral(rpm_range=COMMERCIAL_RPM, duration=COMMERCIAL_RUNUP_S, n=13):
    """How much the unstable whirl can grow in a run-up at constant angular acceleration:
    exp(int sigma dt) from the linear onset to the top speed, sigma(Omega) = Re(lambda) of the least
    damped mode (complex modes at n speeds from the onset to the top, trapezoid in time).

    Returns (factor [-], seconds above the onset [s], (rpm (n,), sigma [1/s] (n,))).

    Examples
    --------
    >>> f, secs = cached("commercial/whipup/growth_integral")     # the cached result (tests recompute it)
    >>> bool(1 < f < 10 and secs < 1)
    True

    Notebook: 16_oil_whip.ipynb
    """
    lo, hi = rpm_range
    on = linear_onset_rpm()
    rate = (hi - lo) / duration                                   # rpm/s
    rpm = np.linspace(on, hi, n)
    sig = np.array([least_damped_mode(rpm_to_rad_s(r))[0].real for r in rpm])
    tt = (rpm - on) / rate
    return float(np.exp(np.trapezoid(sig, tt))), float(tt[-1]), (rpm, sig)


def whip_runup(kind, journal="nonlinear", dwell_s=None, verbose=False, checkpoint=None):
    """The commercial run-up of COMMERCIAL_RPM in COMMERCIAL_RUNUP_S (with its unbalance, from the
    steady state at the first speed), then a dwell of ``dwell_s`` [s] (default DWELL_S[kind]) at the
    top speed, run in pieces of DWELL_PIECE_S (each restarted exactly, :func:`restart`).

    Returns dict: ``t`` [s], ``spin`` [rad/s], ``q`` (nt, 2) [m] at the probe in the first piece's
    frame (the nonlinear film's DOFs about the static journal position at the first speed),
    ``states`` (k, n_state) every STATE_EVERY_S with ``state_t`` [s] and ``state_theta`` [rad]
    (the unbalance angle there), ``wall_s`` (k,) each piece's run time [s], ``stopped`` (why the
    dwell ended early -- time_response's error when a journal nears its clearance: the implicit step
    no longer converges or the journal touches -- or ''); the piece that failed is left out.
    ``checkpoint``: a path the result so far is written to (np.savez) after each piece.

    Examples
    --------
    >>> DWELL_S["journal"], DWELL_PIECE_S, WHIPUP_F_MAX_HZ               # s, s, Hz
    (6.0, 2.0, 200.0)

    Notebook: 16_oil_whip.ipynb
    """
    import time
    dwell_s = DWELL_S[kind] if dwell_s is None else checks.nonnegative_scalar("dwell_s", dwell_s, "s")
    T = COMMERCIAL_RUNUP_S
    w0, w1 = rpm_to_rad_s(np.asarray(COMMERCIAL_RPM, dtype=float))
    p = cases.probe("commercial")
    s = case_system("commercial", kind)
    t0 = time.time()
    r = runup("commercial", kind, (w1 - w0) / T, COMMERCIAL_RPM, journal=journal, rtol=WHIPUP_RTOL,
              f_max_hz=WHIPUP_F_MAX_HZ)
    walls = [time.time() - t0]
    if verbose:
        print(kind, "run-up", f"{walls[-1]:.0f} s", flush=True)
    ts, spins, qs = [r.t], [r.spin], [r.q]
    every = int(round(STATE_EVERY_S / DT_OUT))
    states, st_t, st_th = [r.y[::every]], [r.t[::every]], [r.theta[::every]]
    y, th, tend = r.y[-1], float(r.theta[-1]), float(r.t[-1])
    n_pieces = int(np.ceil(dwell_s / DWELL_PIECE_S - 1e-9))
    stopped = ""

    def result():
        return dict(t=np.concatenate(ts), spin=np.concatenate(spins), q=np.concatenate(qs),
                    states=np.concatenate(states), state_t=np.concatenate(st_t), state_theta=np.concatenate(st_th),
                    wall_s=np.array(walls), stopped=np.array(stopped))

    if checkpoint:
        np.savez(checkpoint, **result())
    for k in range(n_pieces):
        Tk = min(DWELL_PIECE_S, dwell_s - k * DWELL_PIECE_S)
        sk, y0, shift = restart(s, y, th, w0, w1, journal)
        tk = np.linspace(0.0, Tk, int(round(Tk / DT_OUT)) + 1)
        t0 = time.time()
        try:
            rk = time_response(sk, tk, w1, p, q0=y0, journal=journal, rtol=WHIPUP_RTOL, f_max_hz=WHIPUP_F_MAX_HZ)
        except ValueError as e:                    # the journal reached its clearance: the run ends there
            stopped = f"dwell piece {k} (from t = {tend:g} s): {e}"
            break
        walls.append(time.time() - t0)
        if verbose:
            print(kind, "dwell piece", k, f"{walls[-1]:.0f} s", flush=True)
        Y = rk.y.copy()
        Y[:, :s.n_composed] -= shift
        pd = s.probe_dofs(p)
        ts.append(tend + tk[1:])
        spins.append(rk.spin[1:])
        qs.append(Y[1:, pd])
        states.append(Y[every::every])
        st_t.append(tend + tk[every::every])
        st_th.append(th + rk.theta[every::every])
        y, th, tend = Y[-1], th + float(rk.theta[-1]), tend + Tk
        if checkpoint:
            np.savez(checkpoint, **result())
    return result()


# ------------------------------------------------------------------ the cache
def _build_didactic(out, verbose):
    """The didactic run-ups and run-down."""
    import time
    for kind in DIDACTIC_KINDS:
        pk, pr = steady_peak("didactic", kind, DIDACTIC_RPM)
        out[f"didactic/{kind}/steady_peak"] = np.array([pk, pr])
        runs = [(a, False) for a in ALPHAS] + [(RUNDOWN_ALPHA, True)]
        for a, down in runs:
            t0 = time.time()
            r = runup("didactic", kind, a, DIDACTIC_RPM, down=down)
            key = f"didactic/{kind}/{'down' if down else 'up'}/{a:g}"
            out[key + "/spin"] = r.spin.astype(np.float32)
            out[key + "/q"] = r.q.astype(np.float32)
            i = int(np.argmax(r.amplitude))
            out[key + "/peak"] = np.array([r.amplitude[i], rad_s_to_rpm(r.spin[i])])
            if verbose:
                print(key, f"{time.time() - t0:.1f} s", out[key + "/peak"], flush=True)


def _build_commercial(out, verbose):
    """The commercial run-ups (linear journal coefficients) and the seeded one."""
    import time
    T = COMMERCIAL_RUNUP_S
    alpha = (rpm_to_rad_s(COMMERCIAL_RPM[1]) - rpm_to_rad_s(COMMERCIAL_RPM[0])) / T
    for kind in COMMERCIAL_KINDS:
        t0 = time.time()
        r = runup("commercial", kind, alpha, COMMERCIAL_RPM)
        key = f"commercial/{kind}/up"
        out[key + "/spin"] = r.spin.astype(np.float32)
        out[key + "/q"] = r.q.astype(np.float32)
        if verbose:
            print(key, f"{time.time() - t0:.1f} s", flush=True)
    r = seeded_journal_runup()
    out["commercial/journal/seeded/q"] = r.q.astype(np.float32)
    out["commercial/journal/seeded/spin"] = r.spin.astype(np.float32)


def _build_whip(out, verbose):
    """The constant-speed whip runs and the nonlinear threshold."""
    import time
    lin = linear_onset_rpm()
    for f in WHIP_FACTORS:
        t0 = time.time()
        r = whip_run(rpm_to_rad_s(f * lin), WHIP_LONG_S)
        key = f"commercial/whip/{f:g}"
        out[key + "/q"] = r.q.astype(np.float32)
        out[key + "/t"] = r.t
        if verbose:
            print(key, f"{time.time() - t0:.1f} s", flush=True)
    t0 = time.time()
    onset, ev = nonlinear_onset_rpm(linear_onset_rpm=lin)
    out["commercial/whip/onset"] = np.array([onset, lin])
    out["commercial/whip/evaluations"] = np.array(ev)
    if verbose:
        print("onset", onset, lin, ev, f"{time.time() - t0:.1f} s", flush=True)


def _build_cycle(out, verbose):
    """The limit-cycle runs at CYCLE_FACTOR x the onset, from below and from above the cycle."""
    import time
    every = int(round(STATE_EVERY_S / DT_OUT))
    lam, _ = least_damped_mode(rpm_to_rad_s(CYCLE_FACTOR * linear_onset_rpm()))
    out["commercial/cycle/mode"] = np.array([lam.real, lam.imag])
    out["commercial/cycle/rpm"] = np.array(CYCLE_FACTOR * linear_onset_rpm())
    for a in CYCLE_STARTS:
        t0 = time.time()
        r = cycle_run(a)
        key = f"commercial/cycle/{a * 1e6:g}um"
        out[key + "/t"] = r.t
        out[key + "/q"] = r.q.astype(np.float32)
        out[key + "/states"] = r.y[::every]
        out[key + "/state_t"] = r.t[::every]
        i = int(round(CHECK_AT_S / DT_OUT))
        out[key + "/check_state"] = r.y[i]
        out[key + "/check_q"] = r.q[i:i + int(round(CHECK_S / DT_OUT)) + 1]
        out[key + "/journal"] = journal_positions(r)[r.t >= r.t[-1] - CYCLE_LAST_S].astype(np.float32)
        out[key + "/wall_s"] = np.array(time.time() - t0)
        if verbose:
            print(key, f"{time.time() - t0:.1f} s", cycle_measures(r.t, r.q), flush=True)


def _store_whipup(out, kind, res):
    key = f"commercial/whipup/{kind}"
    for k, v in res.items():
        out[f"{key}/{k}"] = v.astype(np.float32) if k == "q" else v


def _build_whipup(out, verbose):
    """The unseeded run-ups with a dwell at the top speed on the nonlinear film (journal, journal_ve)
    and on the VE support; the growth integral of the linear run-up."""
    for kind in COMMERCIAL_KINDS:
        _store_whipup(out, kind, whip_runup(kind, verbose=verbose))
    f, secs, (rpm, sig) = growth_integral()
    out["commercial/whipup/growth_integral"] = np.array([f, secs])
    out["commercial/whipup/growth_rpm"], out["commercial/whipup/growth_sigma"] = rpm, sig
    lam, _ = least_damped_mode(rpm_to_rad_s(COMMERCIAL_RPM[1]))
    out["commercial/whipup/mode_top"] = np.array([lam.real, lam.imag])


PARTS = ("didactic", "commercial", "whip", "cycle", "whipup")   #: the groups of cached runs


def build_cache(path=None, parts=PARTS, verbose=True):
    """Compute the cached runs of ``parts`` (a subset of PARTS) and write them to ``path`` (default
    data/time_runs.npz), keeping the runs of the other parts already in the file.

    ``python -m rotorlib.paper.time_cases [part ...]``. On the project's machine at a load of 10-20
    (2 CPUs shared): cycle 2 x 23 min, whipup 40-60 min per kind.

    Examples
    --------
    >>> PARTS
    ('didactic', 'commercial', 'whip', 'cycle', 'whipup')
    """
    path = CACHE if path is None else Path(path)
    bad = [p for p in parts if p not in PARTS]
    if bad:
        checks.error(f"parts must be among {PARTS}; got {bad}")
    out = dict(_load(str(path))) if path.is_file() else {}
    builders = dict(didactic=_build_didactic, commercial=_build_commercial, whip=_build_whip, cycle=_build_cycle,
                    whipup=_build_whipup)
    for p in parts:
        builders[p](out, verbose)
    store(out, path)
    return out


def store(out, path=None):
    """Write the dict of cached runs ``out`` to ``path`` (default data/time_runs.npz).

    Examples
    --------
    >>> import tempfile, os
    >>> f = os.path.join(tempfile.mkdtemp(), "runs.npz")
    >>> store({"a": np.arange(3.0)}, f); cached("a", path=f).tolist()
    [0.0, 1.0, 2.0]
    """
    path = CACHE if path is None else Path(path)
    np.savez_compressed(path, **out)
    _load.cache_clear()


@lru_cache(maxsize=None)
def _load(path):
    with np.load(path) as f:
        return {k: f[k] for k in f.files}


def cached(key=None, path=None):
    """The cached runs (dict of arrays), or one of them by key."""
    d = _load(str(CACHE if path is None else path))
    if key is None:
        return d
    if key not in d:
        checks.error(f"key must be one of the cached runs {sorted(d)}; got {key!r}")
    return d[key]


def summary():
    """summary.json entries: didactic.runup.<kind>.<alpha>.{peak_m, peak_rpm, steady_peak_m} and
    commercial.whip.{nonlinear_onset_rpm, linear_onset_rpm} and the limit cycle's (:func:`limit_cycle`)
    (from the cache)."""
    d = cached()
    out = {"didactic": {"runup": {}}, "commercial": {"whip": {}}}
    for kind in DIDACTIC_KINDS:
        pk = d[f"didactic/{kind}/steady_peak"]
        out["didactic"]["runup"][kind] = {
            f"{a:g}": dict(peak_m=float(d[f"didactic/{kind}/up/{a:g}/peak"][0]),
                           peak_rpm=float(d[f"didactic/{kind}/up/{a:g}/peak"][1]), steady_peak_m=float(pk[0]))
            for a in ALPHAS}
    on = d["commercial/whip/onset"]
    out["commercial"]["whip"] = dict(nonlinear_onset_rpm=float(on[0]), linear_onset_rpm=float(on[1]))
    if "commercial/cycle/mode" in d:
        out["commercial"]["whip"].update(limit_cycle())
    return out


def limit_cycle():
    """The limit cycle at CYCLE_FACTOR x the onset, from the cached runs: dict of ``limit_cycle_rpm``,
    ``limit_cycle_amplitude_m`` (the mean maximum of w at the probe over the last CYCLE_LAST_S, start
    below the cycle), ``limit_cycle_amplitude_from_above_m`` (the same, start above), ``limit_cycle_flatness``
    ((max - min) / mean of those maxima, start below), ``limit_cycle_journal_whirl_over_clearance``
    (largest distance of a journal centre from its mean position over the last CYCLE_LAST_S / c, start
    below), ``limit_cycle_max_eccentricity`` (largest |journal centre| / c), ``limit_cycle_frequency_hz``
    (spectral peak of w) and ``unstable_mode_frequency_hz`` (complex modes at the same speed).

    Examples
    --------
    >>> lc = limit_cycle()
    >>> bool(abs(lc["limit_cycle_frequency_hz"] / lc["unstable_mode_frequency_hz"] - 1) < 0.05)
    True

    Notebook: 16_oil_whip.ipynb
    """
    d = cached()
    lo, hi = (f"commercial/cycle/{a * 1e6:g}um" for a in CYCLE_STARTS)
    m_lo = cycle_measures(d[lo + "/t"], d[lo + "/q"])
    m_hi = cycle_measures(d[hi + "/t"], d[hi + "/q"])
    c = cases.journal_data()["clearance"]
    jp = d[lo + "/journal"].astype(float)
    whirl = np.hypot(*(jp - jp.mean(axis=0)).transpose(2, 0, 1)).max()
    return dict(limit_cycle_rpm=float(d["commercial/cycle/rpm"]),
                limit_cycle_amplitude_m=m_lo["amplitude_m"], limit_cycle_amplitude_from_above_m=m_hi["amplitude_m"],
                limit_cycle_flatness=m_lo["flatness"], limit_cycle_journal_whirl_over_clearance=float(whirl / c),
                limit_cycle_max_eccentricity=float(np.hypot(jp[..., 0], jp[..., 1]).max() / c),
                limit_cycle_frequency_hz=m_lo["frequency_hz"],
                unstable_mode_frequency_hz=float(d["commercial/cycle/mode"][1] / (2 * np.pi)))


if __name__ == "__main__":   # pragma: no cover
    import sys
    build_cache(parts=tuple(sys.argv[1:]) or PARTS)
