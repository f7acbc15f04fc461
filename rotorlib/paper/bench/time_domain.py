"""Speed of the time integration (notebooks 15, 16), for ``python -m rotorlib.bench --sections time``.

Timed in this process with :func:`time.perf_counter`, medians over ``runs``:

* didactic VE optimum, run-up 0 -> 6000 rpm in 3 s of simulated time, output every 1 ms (target <= 5 s);
* commercial rotor on the nonlinear (Ocvirk) journal bearings, 2 s at constant speed (1.05 x the
  linear onset, from its least damped mode; target <= 20 s);
* how the cost grows: the roller-bearing didactic rotor with 8, 16 and 32 elements (0.2 s at
  constant speed), and the VE run-up for 1.5 s and 3 s (the step is fixed, so the cost is linear in
  the run's length);
* a baseline: a fixed dense-matrix workload timed alongside, so that a loaded machine shows as a
  larger baseline (report ratios, not only seconds).

:func:`run_time` returns every number (SI, seconds), :func:`format_time` renders it. Nothing here
is asserted on time.

Notebook: 15_run_up.ipynb
"""
import statistics
import time

import numpy as np

from ...bench.timing import timed as _timed
from ...rotor import Rotor
from ...system import RotorSystem
from ...time_response import time_response
from ...units import rpm_to_rad_s
from .. import cases, results, time_cases

TARGETS_S = {"didactic_ve_runup_3s": 5.0, "commercial_nonlinear_2s": 20.0}


def _median(fun, runs):
    times, out = _timed(fun, runs)      # the bench's one timer (rotorlib/paper/bench.py)
    return float(statistics.median(times)), out


def _baseline():
    from ...threads import single_threaded
    with single_threaded():
        return _baseline_run()


def _baseline_run():
    a = np.random.default_rng(0).standard_normal((200, 200))
    t0 = time.perf_counter()
    for _ in range(20):
        np.linalg.solve(a, a)
    return time.perf_counter() - t0


def run_time(runs=1, quick=False):
    """Time the time-domain runs (see the module docstring). ``quick``: shorter runs (for tests)."""
    out = {"targets_s": TARGETS_S, "baseline_s": _baseline()}
    s = cases.system("didactic", "ve", design=results.optimum("didactic").x)
    T = 0.3 if quick else 3.0
    t = np.linspace(0.0, T, int(round(T / 1e-3)) + 1)
    spin = rpm_to_rad_s(6000.0) * t / T
    tt, r = _median(lambda: time_response(s, t, spin, 0.4), runs)
    out["didactic_ve_runup_3s"] = dict(seconds=tt, steps=r.n_steps, step_s=r.step, factorisations=r.n_factor,
                                       n_state=r.model.n_state)
    half = t[: len(t) // 2 + 1]
    th, r2 = _median(lambda: time_response(s, half, spin[: len(half)], 0.4), runs)
    out["didactic_ve_runup_half"] = dict(seconds=th, steps=r2.n_steps)
    Tn = 0.2 if quick else 2.0
    from ..stability_maps import onset_rpm
    w = rpm_to_rad_s(1.05 * onset_rpm("commercial", "journal"))
    tn, rn = _median(lambda: time_cases.whip_run(w, Tn, rtol=1e-6), 1)
    out["commercial_nonlinear_2s"] = dict(seconds=tn, steps=rn.n_steps, step_s=rn.step, factorisations=rn.n_factor,
                                          n_state=rn.model.n_state)
    base = cases.system("didactic", "roller")
    scal = {}
    for ne in (8, 16, 32):
        r0 = base.rotor
        rot = Rotor(r0.sections, r0.discs, n_elements=ne)
        sy = RotorSystem(rot, [(y, sup) for (_, sup), y in zip(base.supports, cases.support_positions("didactic"))],
                         base.unbalances, probes=[0.4])
        tq = np.linspace(0.0, 0.2, 201)
        ts, rs = _median(lambda: time_response(sy, tq, rpm_to_rad_s(3000.0), 0.4), runs)
        scal[str(ne)] = dict(seconds=ts, n_state=rs.model.n_state, per_step_s=ts / rs.n_steps)
    out["elements"] = scal
    return out


def format_time(res):
    """Markdown table of :func:`run_time`'s numbers."""
    b = res["baseline_s"]
    lines = ["| run | time | steps | state size | target |", "|---|---|---|---|---|"]
    for k, lab in (("didactic_ve_runup_3s", "didactic VE optimum, run-up 0-6000 rpm, 3 s simulated, 1 ms output"),
                   ("commercial_nonlinear_2s", "commercial, nonlinear journal bearings, 2 s at 1.05 x onset")):
        v = res[k]
        lines.append(f"| {lab} | {v['seconds']:.2f} s | {v['steps']} (h = {v['step_s'] * 1e3:.3g} ms) | "
                     f"{v['n_state']} | {res['targets_s'][k]:g} s |")
    h = res["didactic_ve_runup_half"]
    w = res["didactic_ve_runup_3s"]
    lines += ["", f"Run length: the first half of the run-up {h['steps']} steps in {h['seconds']:.2f} s "
              f"({h['seconds'] / h['steps'] * 1e3:.2f} ms a step; its lower top speed allows a longer step), the whole "
              f"{w['steps']} steps in {w['seconds']:.2f} s ({w['seconds'] / w['steps'] * 1e3:.2f} ms a step): the cost is "
              "the number of steps times a cost per step that does not depend on the length.",
              "", "| elements (roller-bearing didactic rotor, 0.2 s) | state size | time | per step |", "|---|---|---|---|"]
    for ne, v in res["elements"].items():
        lines.append(f"| {ne} | {v['n_state']} | {v['seconds']:.3f} s | {v['per_step_s'] * 1e6:.0f} us |")
    lines += ["", f"Baseline (20 dense 200 x 200 solves, one BLAS thread): {b * 1e3:.1f} ms -- compare it between runs and "
              "machines: a larger baseline means a slower or busier machine."]
    return "\n".join(lines)
