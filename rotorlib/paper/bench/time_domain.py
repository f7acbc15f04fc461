"""Speed of the time integration (notebooks 15, 16), for ``python -m rotorlib.bench --sections time``.

Timed in this process with the bench's one timer (:func:`rotorlib.bench.timing.timed`, wall
time; each call's process CPU time is recorded alongside -- on a busy machine the wall time is
mostly waiting for a core), medians over ``runs``:

* didactic VE optimum, run-up 0 -> 6000 rpm in 3 s of simulated time, output every 1 ms (target
  <= 5 s), on every composed DOF and in the Craig-Bampton basis of ``N_MODES_DIDACTIC`` shaft
  modes (``time_response(..., n_modes=)``); the reduced run's largest difference from the full
  one, relative to the full run's largest amplitude;
* commercial rotor on the nonlinear (Ocvirk) journal bearings, 2 s at constant speed (1.05 x the
  linear onset, from its least damped mode; target <= 20 s), full and with ``N_MODES_COMMERCIAL``
  modes; the starting state (a complex-mode computation, :func:`time_cases.whip_start`) is timed
  apart, as setup;
* how the cost grows: the roller-bearing didactic rotor with 8, 16 and 32 elements (0.2 s at
  constant speed, full and reduced), and constant-speed runs of the VE optimum 0.25, 0.5 and
  1 s long; the exponents of time against state size and against run length (least squares in
  log-log);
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
N_MODES_DIDACTIC = 20     #: shaft modes of the reduced didactic runs
N_MODES_COMMERCIAL = 40   #: shaft modes of the reduced commercial runs


_CPU: list[float] = []   #: process CPU times [s] of the calls timed by _median, in order (see _run_info)


def _median(fun, runs):
    """Median wall time [s] of ``runs`` calls through the bench's one timer (rotorlib/paper/bench.py),
    and the last result; the calls' process CPU times go to ``_CPU`` (on a busy machine the wall
    time is mostly waiting for a core, the CPU time is the work)."""
    cpu = []

    def call():
        c0 = time.process_time()
        r = fun()
        cpu.append(time.process_time() - c0)
        return r

    times, out = _timed(call, runs)
    _CPU.append(float(statistics.median(cpu)))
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


def _diff(r, ref):
    """Largest |q - q_ref| over the run and both probe components, relative to max |q_ref| [-]."""
    return float(np.max(np.abs(r.q - ref.q)) / np.max(np.abs(ref.q)))


def _exponent(x, y):
    """Least-squares slope of log y against log x."""
    return float(np.polyfit(np.log(np.asarray(x, float)), np.log(np.asarray(y, float)), 1)[0])


def _run_info(seconds, r):
    return dict(seconds=seconds, cpu_seconds=_CPU[-1], steps=r.n_steps, step_s=r.step, factorisations=r.n_factor,
                n_state=r.model.n_state, n_integrated=r.model.n_int)


def run_time(runs: int = 1, quick: bool = False) -> dict:
    """Time the time-domain runs (see the module docstring). ``quick``: shorter runs (for tests)."""
    out = {"targets_s": TARGETS_S, "baseline_s": _baseline(),
           "n_modes": {"didactic": N_MODES_DIDACTIC, "commercial": N_MODES_COMMERCIAL}}
    s = cases.system("didactic", "ve", design=results.optimum("didactic").x)
    T = 0.3 if quick else 3.0
    t = np.linspace(0.0, T, int(round(T / 1e-3)) + 1)
    spin = rpm_to_rad_s(6000.0) * t / T
    tt, r = _median(lambda: time_response(s, t, spin, 0.4), runs)
    full = _run_info(tt, r)
    tr, rr = _median(lambda: time_response(s, t, spin, 0.4, n_modes=N_MODES_DIDACTIC), runs)
    out["didactic_ve_runup_3s"] = dict(full=full, reduced=_run_info(tr, rr), reduced_diff=_diff(rr, r))
    Tn = 0.2 if quick else 2.0
    from ..stability_maps import onset_rpm
    w = rpm_to_rad_s(1.05 * onset_rpm("commercial", "journal"))
    tq0, q0 = _median(lambda: time_cases.whip_start(w), 1)
    sw = time_cases.whip_system()
    tw = np.linspace(0.0, Tn, int(round(Tn / time_cases.DT_OUT)) + 1)
    probe = cases.probe("commercial")

    def whip(n_modes):
        return time_response(sw, tw, w, probe, q0=q0, journal="nonlinear", rtol=1e-6, n_modes=n_modes)

    tn, rn = _median(lambda: whip(None), 1)
    full = _run_info(tn, rn)
    tnr, rnr = _median(lambda: whip(N_MODES_COMMERCIAL), runs)
    out["commercial_nonlinear_2s"] = dict(full=full, reduced=_run_info(tnr, rnr),
                                          reduced_diff=_diff(rnr, rn), setup_s=tq0)
    base = cases.system("didactic", "roller")
    scal = {}
    for ne in (8, 16, 32):
        r0 = base.rotor
        rot = Rotor(r0.sections, r0.discs, n_elements=ne)
        sy = RotorSystem(rot, [(y, sup) for (_, sup), y in zip(base.supports, cases.support_positions("didactic"))],
                         base.unbalances, probes=[0.4])
        tq = np.linspace(0.0, 0.2, 201)
        ts, rs = _median(lambda: time_response(sy, tq, rpm_to_rad_s(3000.0), 0.4), runs)
        tsr, rsr = _median(lambda: time_response(sy, tq, rpm_to_rad_s(3000.0), 0.4, n_modes=N_MODES_DIDACTIC),
                           runs)
        scal[str(ne)] = dict(seconds=ts, n_state=rs.model.n_state, per_step_s=ts / rs.n_steps,
                             reduced_seconds=tsr, reduced_n_integrated=rsr.model.n_int, reduced_diff=_diff(rsr, rs))
    out["elements"] = scal
    v = list(scal.values())
    out["elements_exponent"] = _exponent([x["n_state"] for x in v], [x["seconds"] for x in v])
    out["elements_exponent_reduced"] = _exponent([x["n_state"] for x in v], [x["reduced_seconds"] for x in v])
    lengths = {}
    for L in ((0.05, 0.1, 0.2) if quick else (0.25, 0.5, 1.0)):
        tl = np.linspace(0.0, L, int(round(L / 1e-3)) + 1)
        ts, rs = _median(lambda: time_response(s, tl, rpm_to_rad_s(3000.0), 0.4, n_modes=N_MODES_DIDACTIC), runs)
        lengths[f"{L:g}"] = dict(seconds=ts, steps=rs.n_steps)
    out["lengths"] = lengths
    out["length_exponent"] = _exponent([float(k) for k in lengths], [x["seconds"] for x in lengths.values()])
    return out


def format_time(res: dict) -> str:
    """Markdown table of :func:`run_time`'s numbers."""
    b = res["baseline_s"]
    lines = ["| run | basis | time | steps | integrated states | difference from full | target |",
             "|---|---|---|---|---|---|---|"]
    for k, lab in (("didactic_ve_runup_3s", "didactic VE optimum, run-up 0-6000 rpm, 3 s simulated, 1 ms output"),
                   ("commercial_nonlinear_2s", "commercial, nonlinear journal bearings, 2 s at 1.05 x onset")):
        v = res[k]
        nm = res["n_modes"]["didactic" if k.startswith("didactic") else "commercial"]
        for basis, lab2, diff in (("full", "every DOF", "-"), ("reduced", f"{nm} modes", f"{v['reduced_diff']:.1e}")):
            x = v[basis]
            lines.append(f"| {lab} | {lab2} | {x['seconds']:.2f} s ({x['cpu_seconds']:.2f} s CPU) | {x['steps']} "
                         f"(h <= {x['step_s'] * 1e3:.3g} ms) | "
                         f"{x['n_integrated']} of {x['n_state']} | {diff} | {res['targets_s'][k]:g} s |")
    lines += ["", f"The commercial run's starting state (its least damped mode, complex_modes) took "
              f"{res['commercial_nonlinear_2s']['setup_s']:.2f} s more, outside these times.",
              "", "| elements (roller-bearing didactic rotor, 0.2 s) | state size | time | per step | reduced time | "
              "reduced states | difference |", "|---|---|---|---|---|---|---|"]
    for ne, v in res["elements"].items():
        lines.append(f"| {ne} | {v['n_state']} | {v['seconds']:.3f} s | {v['per_step_s'] * 1e6:.0f} us | "
                     f"{v['reduced_seconds']:.3f} s | {v['reduced_n_integrated']} | {v['reduced_diff']:.1e} |")
    lines += ["", f"Time ~ state size^{res['elements_exponent']:.2f} on every DOF, "
              f"^{res['elements_exponent_reduced']:.2f} reduced (the reduced size hardly grows with the mesh).",
              "", "| run length (VE optimum, 3000 rpm, reduced) | steps | time |", "|---|---|---|"]
    for L, v in res["lengths"].items():
        lines.append(f"| {L} s | {v['steps']} | {v['seconds']:.3f} s |")
    lines += ["", f"Time ~ length^{res['length_exponent']:.2f} (a fixed step: the cost is the number of steps times a "
              "cost per step).",
              "", f"Baseline (20 dense 200 x 200 solves, one BLAS thread): {b * 1e3:.1f} ms -- compare it between runs and "
              "machines: a larger baseline means a slower or busier machine."]
    return "\n".join(lines)
