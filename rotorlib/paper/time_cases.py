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

Notebooks: 15_run_up.ipynb, 16_oil_whip.ipynb
"""
import os
from functools import lru_cache
from pathlib import Path

import numpy as np

from .. import checks
from ..material import DATA_DIR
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


def runup(case, kind, alpha, rpm_range, down=False, journal="linear"):
    """Run-up (or run-down) at constant angular acceleration alpha [rad/s^2] over rpm_range [rpm],
    from the steady state at the first speed; outputs every DT_OUT. Returns a TimeResponse.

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
    return time_response(case_system(case, kind), t, spin, cases.probe(case), journal=journal)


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


def whip_run(spin, T, amplitude=WHIP_AMPLITUDE, journal="nonlinear", rtol=1e-5):
    """Constant-speed run of the whip system from its least damped mode. Returns a TimeResponse.

    Notebook: 16_oil_whip.ipynb
    """
    t = np.linspace(0.0, T, int(round(T / DT_OUT)) + 1)
    return time_response(whip_system(), t, spin, cases.probe("commercial"), q0=whip_start(spin, amplitude),
                         journal=journal, rtol=rtol)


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
        raise ValueError("growth_rate: fewer than 4 whirl periods in the run; lengthen it")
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
        raise ValueError(f"nonlinear_onset_rpm: the bracket [{a:.0f}, {b:.0f}] rpm does not hold the threshold "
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


# ------------------------------------------------------------------ the cache
def build_cache(path=None, verbose=True):
    """Compute every cached run and write them to ``path`` (default data/time_runs.npz)."""
    import time
    out = {}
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
    from .stability_maps import onset_rpm
    lin = onset_rpm("commercial", "journal")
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
    np.savez_compressed(CACHE if path is None else path, **out)
    return out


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
        raise ValueError(f"key must be one of the cached runs {sorted(d)}; got {key!r}")
    return d[key]


def summary():
    """summary.json entries: didactic.runup.<kind>.<alpha>.{peak_m, peak_rpm, steady_peak_m} and
    commercial.whip.{nonlinear_onset_rpm, linear_onset_rpm} (from the cache)."""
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
    return out


if __name__ == "__main__":   # pragma: no cover
    build_cache()
