"""Speed benchmark: the paper's objective (peak probe amplitude over the speed grid) four ways.

For one support design on each paper rotor ('didactic', 'commercial') the same question --
the peak unbalance-response amplitude at the probe over the 1000-speed grid -- is answered by

1. the paper's DOF-addition modal route, modes recomputed at every speed, Eq. (26)-(28)
   (:func:`rotorlib.response.response_modal_dof`);
2. the DOF-addition system solved directly at every speed, Eq. (25)
   (:func:`rotorlib.response.response_direct`) -- the accuracy reference;
3. the paper's GEP route in the primary system's truncated modal basis, Eq. (33)-(36)
   (:func:`rotorlib.response.response_gep_modal`), keeping the modes with
   sqrt|lambda| <= 2 x the top speed; the primary modes are design-independent, computed
   once (setup) and only the per-design part is timed. The same route with every mode kept
   (exact, "3b") is timed too, to separate the truncation error from the method, and so is
   the truncated route with the static residual flexibility of the dropped modes added
   ("3r", beyond the paper);
4. the exact low-rank GEP (:class:`rotorlib.response.LowRankGEP` through
   :func:`rotorlib.paper.didactic_objective` / :func:`rotorlib.paper.commercial_objective`).

Each time is wall time from :func:`time.perf_counter` in this process (route 4: per call,
:func:`timeit.timeit` with many calls per run). A run of routes 1-3 includes building the
:class:`~rotorlib.system.RotorSystem` for the design and taking the peak, as route 4 does.
The hybrid optimisation of the didactic rotor (Eq. 37-39, global + local) is timed as well.

``python -m rotorlib.bench --sections paper [--json FILE] [--runs N] [--quick]`` prints the table;
:func:`run_benchmark` returns every number (SI, times in seconds) and :func:`format_table`
renders it as markdown.

Notebook: 07_gep_response.ipynb
"""
import time
import timeit

import numpy as np

from ... import checks
from ...bench.environment import environment
from ...bench.timing import format_seconds, stats, timed
from ...optimize import hybrid_minimize
from ...response import (
    PrimarySystem,
    response_direct,
    response_gep_modal,
    response_modal_dof,
)
from .. import cases
from ..objective import (
    REFERENCE_STIFFNESS,
    SupportObjective,
    commercial_objective,
    didactic_objective,
)
from ..results import SEED

TRUNCATION = 2.0  #: route (3) keeps the primary modes with sqrt|lambda| <= TRUNCATION x top speed
QUICK_STRIDE = 10  #: with quick=True, route (1) runs on every QUICK_STRIDE-th speed
TIMEIT_NUMBER = 200  #: calls of route (4) per timed run
TARGET_CALL_S = 0.5e-3  #: s, target time of one objective call (route 4)
TARGET_OPT_S = 5.0  #: s, target time of the didactic hybrid optimisation

METHODS = {
    "modal_dof": ("(1) DOF addition, modes at every speed", "Eq. (26)-(28)"),
    "direct": ("(2) DOF addition, direct solve", "Eq. (25)"),
    "gep_modal": ("(3) GEP, truncated primary modes", "Eq. (33)-(36)"),
    "gep_modal_residual": ("(3r) GEP, truncated + static residual (beyond the paper)", "Eq. (33)-(36)"),
    "gep_modal_all": ("(3b) GEP, all primary modes", "Eq. (33)-(36)"),
    "lowrank": ("(4) exact low-rank GEP (objective call)", "Eq. (33), (39)"),
}


# ---------------------------------------------------------------------------- helpers
def _accuracy(q, q_ref):
    """max|q - q_ref| / max|q_ref| over the grid and both probe components, and the peak's relative error."""
    a, a_ref = np.max(np.abs(q)), np.max(np.abs(q_ref))
    return {"max_rel_diff": float(np.max(np.abs(q - q_ref)) / a_ref), "peak_rel_diff": float(abs(a - a_ref) / a_ref),
            "peak_m": float(a)}


def _objective(case, omega, n_speeds):
    if n_speeds is None:
        return didactic_objective() if case == "didactic" else commercial_objective()
    return SupportObjective(case, omega=omega)


# ---------------------------------------------------------------------------- one design
def _bench_design(case, x, omega, runs, stride, lowrank_f, primary, keep_all_modes=True, time_it=True):
    """Routes (1)-(4) for design x on grid omega, route (1) on every stride-th speed. Returns {method: {...}}."""
    probe = cases.probe(case)
    top = float(omega[-1])
    idx = np.arange(0, len(omega), stride)
    w1 = omega[idx]
    nrun = runs if time_it else 1
    out = {}

    def direct():
        s = cases.system(case, "ve", design=x)
        r = response_direct(s, omega, probe=probe)
        return r.q, float(np.max(r.amplitude))

    def modal_dof():
        s = cases.system(case, "ve", design=x)
        r = response_modal_dof(s, w1, probe=probe)
        return r.q, float(np.max(r.amplitude))

    def gep(max_frequency, residual=False):
        def run():
            s = cases.system(case, "ve", design=x)
            r = response_gep_modal(s, omega, probe=probe, max_frequency=max_frequency, primary=primary,
                                   residual=residual)
            return r.q, float(np.max(r.amplitude))
        return run

    t2, (q_ref, _) = timed(direct, nrun)
    t1, (q1, _) = timed(modal_dof, nrun)
    lam = primary.modes()[0]
    wmax3 = TRUNCATION * top
    gep_modal = gep(wmax3)
    gep_modal()  # warm-up (sub-second)
    t3, (q3, _) = timed(gep_modal, nrun)
    gep_res = gep(wmax3, residual=True)
    gep_res()  # warm-up (the residual flexibility K_p^-1 is computed inside each run)
    t3r, (q3r, _) = timed(gep_res, nrun)
    # 'all modes': max_frequency above the highest mode keeps every mode (exact)
    w_all = 2.0 * float(np.sqrt(np.max(np.abs(lam))))
    if keep_all_modes:
        t3b, (q3b, _) = timed(gep(w_all), nrun)

    # route (4): the objective call; the response for the accuracy from the same solver
    lowrank_f(x)  # warm-up
    if time_it:
        per_call = [timeit.timeit(lambda: lowrank_f(x), number=TIMEIT_NUMBER) / TIMEIT_NUMBER for _ in range(runs)]
    else:
        per_call = [timeit.timeit(lambda: lowrank_f(x), number=10) / 10]
    q4, _ = lowrank_f.response(x)
    peak4 = float(lowrank_f(x))

    out["direct"] = {**stats(t2), "n_speeds_timed": len(omega), **_accuracy(q_ref, q_ref)}
    out["modal_dof"] = {**stats(t1), "n_speeds_timed": len(w1), "speed_stride": stride,
                        **_accuracy(q1, q_ref[idx])}
    n_kept = int(np.sum(np.sqrt(np.abs(lam)) <= wmax3))
    out["gep_modal"] = {**stats(t3), "n_speeds_timed": len(omega), "n_modes": n_kept,
                        "n_modes_total": int(len(lam)), "max_frequency_rad_s": wmax3,
                        "truncation_rule": f"sqrt|lambda| <= {TRUNCATION:g} x top speed",
                        **_accuracy(q3, q_ref)}
    out["gep_modal_residual"] = {**stats(t3r), "n_speeds_timed": len(omega), "n_modes": n_kept,
                                 "n_modes_total": int(len(lam)), "max_frequency_rad_s": wmax3,
                                 "truncation_rule": f"sqrt|lambda| <= {TRUNCATION:g} x top speed + residual",
                                 **_accuracy(q3r, q_ref)}
    if keep_all_modes:
        out["gep_modal_all"] = {**stats(t3b), "n_speeds_timed": len(omega), "n_modes": int(len(lam)),
                                "n_modes_total": int(len(lam)), "max_frequency_rad_s": w_all,
                                "truncation_rule": "all modes", **_accuracy(q3b, q_ref)}
    out["lowrank"] = {**stats(per_call), "n_speeds_timed": len(omega),
                      "calls_per_run": TIMEIT_NUMBER if time_it else 10, **_accuracy(q4, q_ref),
                      "objective_value_m": peak4}
    # full-grid time of every route (route 1 extrapolated per speed in quick mode)
    for k, v in out.items():
        v["full_grid_s"] = v["median_s"] * len(omega) / v["n_speeds_timed"]
        v["per_speed_s"] = v["median_s"] / v["n_speeds_timed"]
        v["extrapolated"] = bool(v["n_speeds_timed"] != len(omega))
    ref = out["modal_dof"]["full_grid_s"]
    for k, v in out.items():
        v["ratio_to_modal_dof"] = v["full_grid_s"] / ref
    return out


def _bench_optimisation(case, omega, n_speeds, runs, warmup=True):
    """Hybrid optimisation (global + local) on a fresh objective per run (rotorlib.paper.results.optimum logic)."""
    setup, times, res, f = [], [], None, None
    for i in range(runs + (1 if warmup else 0)):
        t0 = time.perf_counter()
        f = _objective(case, omega, n_speeds)
        t1 = time.perf_counter()
        res = hybrid_minimize(f, f.bounds, seed=SEED, batch=f.batch)
        t2 = time.perf_counter()
        if warmup and i == 0:
            continue
        setup.append(t1 - t0)
        times.append(t2 - t1)
    return {**stats(times), "setup_median_s": float(np.median(setup)),
            "total_median_s": float(np.median(np.asarray(setup) + np.asarray(times))),
            "x": res.x.tolist(), "fun_m": float(res.fun), "nfev_global": int(res.nfev_global),
            "nfev_local": int(res.nfev_local), "objective_evaluations": int(f.ncalls), "seed": SEED,
            "warmup_run_discarded": bool(warmup)}


# ---------------------------------------------------------------------------- benchmark
def run_benchmark(runs=5, quick=False, n_speeds=None, case_names=cases.CASES, optimise=True,
                  quick_stride=QUICK_STRIDE):
    """Time the four routes (and the didactic optimisation) on both paper rotors.

    Routes: (1) Eq. (26)-(28), (2) Eq. (25), (3) Eq. (33)-(36) truncated (and all modes),
    (4) the exact low-rank GEP objective of Eq. (39); optimisation Eq. (37)-(39).

    Parameters
    ----------
    runs : int
        Timed runs per method (>= 1; >= 5 for the reported table).
    quick : bool
        Route (1) on every ``quick_stride``-th speed only (its full-grid time is then extrapolated per
        speed: its cost is one eigenproblem per speed, the same at every speed).
    n_speeds : int, optional
        Speeds in the grid [-] (same range as the paper's grid); default the paper's 1000.
        Meant for tests.
    case_names : sequence of {'didactic', 'commercial'}
    optimise : bool
        Also time the hybrid optimisation and check the routes at the optimum (route (1) there on every
        ``quick_stride``-th speed).
    quick_stride : int
        Speed stride [-] (>= 1) of route (1) with ``quick`` and at the optimum; default :data:`QUICK_STRIDE`.

    Returns
    -------
    dict
        JSON-ready: ``settings``, ``environment``, ``cases`` (per case: setup times, the
        mid-bounds ``design`` results per method, ``ratios``, ``optimum``),
        ``optimisation`` (didactic), ``targets``, ``wall_time_s``. SI units, times in s,
        amplitudes in m, speeds in rad/s.

    Notebook: 07_gep_response.ipynb
    """
    runs = checks.integer("runs", runs, low=1)
    quick_stride = checks.integer("quick_stride", quick_stride, low=1)
    t_start = time.perf_counter()
    results = {"settings": {"runs": runs, "quick": bool(quick), "quick_stride": quick_stride if quick else 1,
                            "n_speeds": None if n_speeds is None else int(n_speeds), "seed": SEED,
                            "timeit_number": TIMEIT_NUMBER, "truncation_factor": TRUNCATION,
                            "timer": "time.perf_counter, in process; route (4) timeit.timeit per call",
                            "route_1_3_run_includes": "RotorSystem for the design + response on the grid + peak",
                            "accuracy": "max|q - q_direct| / max|q_direct| at the probe (u, w) over the grid; "
                                        "|peak - peak_direct| / peak_direct"},
               "environment": environment(), "cases": {}, "methods": {k: {"label": v[0], "equations": v[1]}
                                                                      for k, v in METHODS.items()}}
    for case in case_names:
        omega = cases.speed_grid(case, n_speeds)
        c = {"n_speeds": int(len(omega)), "speed_range_rad_s": [float(omega[0]), float(omega[-1])],
             "probe_m": float(cases.probe(case)), "n_dof_rotor": None, "n_dof_composed": None}
        # setup of (4): the objective (primary receptances on the grid)
        t_set4, f = timed(lambda: _objective(case, omega, n_speeds), max(1, min(runs, 3)))
        x_mid = f.bounds.mean(axis=1)
        c["design_mid"] = x_mid.tolist()
        c["n_dof_rotor"], c["n_dof_composed"] = int(f.system.n), int(f.system.n_composed)
        # setup of (3): primary system and its modes, once per rotor (design-independent)

        def prim():
            p = PrimarySystem(f.system, REFERENCE_STIFFNESS[case])
            p.modes()
            return p
        t_set3, primary = timed(prim, max(1, min(runs, 3)))
        c["setup"] = {"gep_modal": stats(t_set3), "lowrank": stats(t_set4),
                      "reference_stiffness_N_m": [REFERENCE_STIFFNESS[case].real, REFERENCE_STIFFNESS[case].imag]}
        c["design"] = _bench_design(case, x_mid, omega, runs, quick_stride if quick else 1, f, primary)
        d = c["design"]
        c["ratios"] = {"modal_dof_over_lowrank": d["modal_dof"]["full_grid_s"] / d["lowrank"]["median_s"],
                       "direct_over_lowrank": d["direct"]["median_s"] / d["lowrank"]["median_s"],
                       "gep_modal_over_lowrank": d["gep_modal"]["median_s"] / d["lowrank"]["median_s"]}
        if optimise:
            if case == "didactic":
                opt = _bench_optimisation(case, omega, n_speeds, runs)
                results["optimisation"] = {"didactic": opt}
            else:
                opt = _bench_optimisation(case, omega, n_speeds, 1, warmup=False)
                results.setdefault("optimisation", {})[case] = opt
            x_opt = np.asarray(opt["x"])
            c["optimum"] = {"x": opt["x"],
                            "methods": _bench_design(case, x_opt, omega, 1, quick_stride, f, primary,
                                                     keep_all_modes=False, time_it=False)}
            for v in c["optimum"]["methods"].values():   # accuracy only: drop the single untimed run
                for k in ("times_s", "median_s", "min_s", "max_s", "runs", "full_grid_s", "per_speed_s",
                          "ratio_to_modal_dof", "extrapolated"):
                    v.pop(k, None)
            # extrapolated cost of the optimisation with the paper's route (1)
            opt["estimated_time_with_modal_dof_s"] = opt["objective_evaluations"] * d["modal_dof"]["full_grid_s"]
        results["cases"][case] = c
    t_call = {k: v["design"]["lowrank"]["median_s"] for k, v in results["cases"].items()}
    targets = {f"lowrank_call_{k}": {"value_s": t, "target_s": TARGET_CALL_S, "met": bool(t <= TARGET_CALL_S)}
               for k, t in t_call.items()}
    if "optimisation" in results and "didactic" in results["optimisation"]:
        t = results["optimisation"]["didactic"]["median_s"]
        targets["optimisation_didactic"] = {"value_s": t, "target_s": TARGET_OPT_S, "met": bool(t <= TARGET_OPT_S)}
    results["targets"] = targets
    results["wall_time_s"] = time.perf_counter() - t_start
    return results


# ---------------------------------------------------------------------------- output
def format_table(results):
    """Markdown tables of :func:`run_benchmark` results: routes per rotor, optimum, optimisation, targets.

    Notebook: 07_gep_response.ipynb
    """
    s = results["settings"]
    lines = []
    for case, c in results["cases"].items():
        d = c["design"]
        lines.append(f"**{case} rotor** ({c['n_dof_rotor']} rotor DOFs, {c['n_dof_composed']} composed; "
                     f"{c['n_speeds']} speeds; mid-bounds design h1 = {c['design_mid'][0] * 1e3:.1f} mm, "
                     f"h2 = {c['design_mid'][1] * 1e3:.1f} mm, m = {c['design_mid'][2]:.2f} kg; "
                     f"peak {d['direct']['peak_m'] * 1e6:.4g} µm)")
        lines.append("")
        lines.append("| Method | Eq. | Setup | Median | Min | Max | Runs | Per speed | Time / (1) "
                     "| Max rel. diff. vs (2) | Peak rel. diff. vs (2) |")
        lines.append("|---|---|---|---|---|---|---|---|---|---|---|")
        for k in ("modal_dof", "direct", "gep_modal", "gep_modal_residual", "gep_modal_all", "lowrank"):
            if k not in d:
                continue
            v = d[k]
            label, eq = METHODS[k]
            if k in ("gep_modal", "gep_modal_residual", "gep_modal_all"):
                label += f" ({v['n_modes']}/{v['n_modes_total']} modes)"
            if k == "lowrank":
                label += f" [per call, {v['calls_per_run']} calls/run]"
            if k == "modal_dof" and v["extrapolated"]:
                label += f" [every {v['speed_stride']}th speed; full grid ≈ {format_seconds(v['full_grid_s'])}]"
            setup = {"gep_modal": c["setup"]["gep_modal"]["median_s"],
                     "gep_modal_all": c["setup"]["gep_modal"]["median_s"],
                     "gep_modal_residual": c["setup"]["gep_modal"]["median_s"],
                     "lowrank": c["setup"]["lowrank"]["median_s"]}.get(k)
            acc = (("reference", "reference") if k == "direct"
                   else (f"{v['max_rel_diff']:.1e}", f"{v['peak_rel_diff']:.1e}"))
            fs = format_seconds
            lines.append(f"| {label} | {eq} | {'-' if setup is None else fs(setup)} | {fs(v['median_s'])} "
                         f"| {fs(v['min_s'])} | {fs(v['max_s'])} | {v['runs']} | {fs(v['per_speed_s'])} "
                         f"| {v['ratio_to_modal_dof']:.2e} | {acc[0]} | {acc[1]} |")
        r = c["ratios"]
        lines.append("")
        lines.append(f"Speed-up of (4): (1)/(4) = {r['modal_dof_over_lowrank']:.3g}, "
                     f"(2)/(4) = {r['direct_over_lowrank']:.3g}, (3)/(4) = {r['gep_modal_over_lowrank']:.3g}.")
        if "optimum" in c:
            o = c["optimum"]
            x = o["x"]
            lines.append("")
            lines.append(f"At the optimum h1 = {x[0] * 1e3:.2f} mm, h2 = {x[1] * 1e3:.2f} mm, m = {x[2]:.2f} kg "
                         f"(peak {o['methods']['direct']['peak_m'] * 1e6:.4g} µm; route (1) on every "
                         f"{o['methods']['modal_dof']['speed_stride']}th speed):")
            lines.append("")
            lines.append("| Method | Max rel. diff. vs (2) | Peak rel. diff. vs (2) |")
            lines.append("|---|---|---|")
            for k in ("modal_dof", "gep_modal", "lowrank"):
                v = o["methods"][k]
                lines.append(f"| {METHODS[k][0]} | {v['max_rel_diff']:.1e} | {v['peak_rel_diff']:.1e} |")
        lines.append("")
    if "optimisation" in results:
        lines.append("**Hybrid optimisation** (differential evolution + Nelder-Mead, fresh objective per run, "
                     f"seed {s['seed']}):")
        lines.append("")
        lines.append("| Rotor | Median | Min | Max | Runs | Objective setup | Designs evaluated "
                     "| Optimum (h1, h2, m) | Peak | Same with route (1) (est.) |")
        lines.append("|---|---|---|---|---|---|---|---|---|---|")
        for case, o in results["optimisation"].items():
            x = o["x"]
            est = o.get("estimated_time_with_modal_dof_s")
            fs = format_seconds
            lines.append(f"| {case} | {fs(o['median_s'])} | {fs(o['min_s'])} | {fs(o['max_s'])} "
                         f"| {o['runs']} | {format_seconds(o['setup_median_s'])} | {o['objective_evaluations']} "
                         f"(DE {o['nfev_global']}, NM {o['nfev_local']}) "
                         f"| {x[0] * 1e3:.2f} mm, {x[1] * 1e3:.2f} mm, {x[2]:.2f} kg | {o['fun_m'] * 1e6:.4g} µm "
                         f"| {'-' if est is None else f'{est / 3600:.2f} h'} |")
        lines.append("")
    if results.get("targets"):
        lines.append("**Targets:** " + "; ".join(
            f"{k}: {format_seconds(v['value_s'])} ≤ {format_seconds(v['target_s'])} → {'met' if v['met'] else 'NOT met'}"
            for k, v in results["targets"].items()))
        lines.append("")
    notes = [f"Route (3) keeps the primary modes with sqrt|λ| ≤ {s['truncation_factor']:g} × top speed; "
             "(3r) adds the dropped modes' static residual flexibility; (3b) keeps all. "
             "Setup of (3): primary system + its modes; of (4): the objective "
             "(primary receptances on the grid). Runs of (1)-(3) include building the system and the peak."]
    if s["quick"]:
        notes.append(f"--quick: route (1) ran on every {s['quick_stride']}th speed; its full-grid time is "
                     "extrapolated per speed.")
    lines += notes
    return "\n".join(lines)
