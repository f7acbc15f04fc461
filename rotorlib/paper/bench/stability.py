"""Speed of :func:`rotorlib.complex_modes`: all modes in the region at one spin, paper rotors.

Targets (notebook 11): <= 50 ms for the didactic rotor on the VE optimum (0-500 Hz), <= 200 ms for
the commercial rotor (0-200 Hz). Each case is timed ``runs`` times (wall time,
:func:`time.perf_counter`, and process CPU time, :func:`time.process_time`) after one untimed
warm-up call; the medians are reported with the number of modes found, the argument-principle
count and the completeness flag. As a machine-independent yardstick each run also times one
point of the auxiliary Campbell diagram, :func:`rotorlib.modal.modal_analysis` of the same
system at one trial frequency (a dense state-space eigenproblem of the DOF-added system), in the
same process: ``ratio_to_baseline`` = complex_modes / that.

``python -m rotorlib.bench --sections stability [--runs N] [--json FILE]`` prints the table;
:func:`bench_complex_modes` returns the numbers (SI, times in s), with the BLAS thread variables of
the process. The problems are small (n <= 400): on a shared, oversubscribed machine run with
``OPENBLAS_NUM_THREADS=1``, since multi-threaded BLAS then only adds contention (measured 5-20 x
slower at a load of ~10 on 2 cores).

Notebook: 11_stability.ipynb
"""
import os
import time

import numpy as np

from ... import checks
from ...modal import modal_analysis
from ...stability import complex_modes
from ...units import RPM
from .. import cases

DIDACTIC_OPTIMUM = (0.020, 0.020, 15.09)   #: paper-style didactic VE optimum (h1 [m], h2 [m], m [kg]), about
COMMERCIAL_VE = (0.010, 0.010, 50.0)       #: a commercial VE design (h1 [m], h2 [m], m [kg]) inside the bounds
TARGETS_S = {"didactic": 0.050, "commercial": 0.200}


def _journal_in_ve(design):
    """Commercial rotor with the journal bearing mounted in the VE support (film -> shell -> sheets)."""
    from ...supports import ChainSupport
    from ...system import RotorSystem
    sj, sv = cases.system("commercial", "journal"), cases.system("commercial", "ve", design=design)
    sups = [(sj.rotor.nodes[node], ChainSupport([j.springs[0], v.springs[1], v.springs[2]], list(v.masses),
                                                name="journal in VE support"))
            for (node, j), (_, v) in zip(sj.supports, sv.supports)]
    return RotorSystem(sj.rotor, sups, sj.unbalances)


def bench_cases(didactic_design=DIDACTIC_OPTIMUM, commercial_design=COMMERCIAL_VE):
    """The timed cases: name -> (rotor name, RotorSystem, spin [rad/s], f_max [Hz]).

    Parameters
    ----------
    didactic_design, commercial_design : tuple
        VE designs (h1 [m], h2 [m], m [kg]).

    Notebook: 11_stability.ipynb
    """
    d = cases.system("didactic", "ve", design=didactic_design)
    return {
        "didactic_ve_0rpm": ("didactic", d, 0.0, 500.0),
        "didactic_ve_6000rpm": ("didactic", d, 6000 * RPM, 500.0),
        "commercial_journal_6000rpm": ("commercial", cases.system("commercial", "journal"), 6000 * RPM, 200.0),
        "commercial_ve_6000rpm": ("commercial", cases.system("commercial", "ve", design=commercial_design),
                                  6000 * RPM, 200.0),
        "commercial_journal_in_ve_6000rpm": ("commercial", _journal_in_ve(commercial_design), 6000 * RPM, 200.0),
    }


def bench_complex_modes(runs=5, didactic_design=DIDACTIC_OPTIMUM, commercial_design=COMMERCIAL_VE):
    """Median time of :func:`rotorlib.complex_modes` per case (one spin, all modes in the region).

    Parameters
    ----------
    runs : int
        Timed runs per case (>= 1), after one warm-up call.
    didactic_design, commercial_design : tuple
        VE designs (h1 [m], h2 [m], m [kg]).

    Returns
    -------
    dict
        Per case: ``median_s``, ``min_s`` (wall), ``cpu_median_s``, ``baseline_modal_s``,
        ``ratio_to_baseline``, ``runs``, ``spin_rad_s``, ``f_max_hz``, ``n_modes``, ``count``,
        ``complete``, ``target_s``, ``met`` and ``threads`` (the BLAS thread variables).

    Notebook: 11_stability.ipynb
    """
    runs = checks.integer("runs", runs, low=1)
    out = {}
    threads = {k: os.environ.get(k) for k in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS")}
    for name, (rotor, system, spin, f_max) in bench_cases(didactic_design, commercial_design).items():
        m = complex_modes(system, spin, f_max)          # warm-up (imports, caches)
        trial = 2 * np.pi * f_max / 2
        modal_analysis(system, spin, trial_omega=trial)
        wall, cpu, base = [], [], []
        for _ in range(runs):
            t0, c0 = time.perf_counter(), time.process_time()
            m = complex_modes(system, spin, f_max)
            wall.append(time.perf_counter() - t0)
            cpu.append(time.process_time() - c0)
            t0 = time.perf_counter()
            modal_analysis(system, spin, trial_omega=trial)
            base.append(time.perf_counter() - t0)
        med = float(np.median(wall))
        out[name] = {"median_s": med, "min_s": float(np.min(wall)), "cpu_median_s": float(np.median(cpu)),
                     "baseline_modal_s": float(np.median(base)),
                     "ratio_to_baseline": med / float(np.median(base)),
                     "runs": runs, "spin_rad_s": float(spin), "f_max_hz": float(f_max), "n_modes": len(m),
                     "count": int(m.count), "complete": bool(m.complete), "target_s": TARGETS_S[rotor],
                     "met": bool(med <= TARGETS_S[rotor]), "threads": threads}
    return out


def format_table(results):
    """Markdown table of :func:`bench_complex_modes` results (times in ms).

    Notebook: 11_stability.ipynb
    """
    lines = ["| case | modes (count) | complete | median wall | min wall | median CPU | x one modal_analysis | "
             "target |", "|---|---|---|---|---|---|---|---|"]
    for k, v in results.items():
        lines.append(f"| {k} | {v['n_modes']} ({v['count']}) | {v['complete']} | {v['median_s'] * 1e3:.1f} ms | "
                     f"{v['min_s'] * 1e3:.1f} ms | {v['cpu_median_s'] * 1e3:.1f} ms | {v['ratio_to_baseline']:.1f} | "
                     f"{v['target_s'] * 1e3:.0f} ms {'met' if v['met'] else 'MISSED'} |")
    return "\n".join(lines)
