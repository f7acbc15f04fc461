"""Speed of the design-for-service computations (notebook 12), for ``python -m rotorlib.bench --sections service``.

Timed in this process with :func:`time.perf_counter`, medians over ``runs``:

* one robust objective call -- the worst peak over the 0-50 degC band of one didactic design
  (:class:`rotorlib.paper.design.BandObjective`), with the nominal objective (25 degC) timed
  alongside as the baseline (ratio robust / nominal);
* a robust optimum (didactic, Butylic, the workbook's hybrid optimiser and seed), with the
  nominal optimum timed alongside as the baseline;
* a 40-point Pareto front peak vs sag (didactic, :func:`rotorlib.paper.design.pareto_front`,
  including its unconstrained optimum).

Targets: robust objective <= 2 ms, robust optimum <= 10 s, 40-point front <= 60 s.
:func:`run_service` returns every number (SI, seconds), :func:`format_service` renders it.
Nothing here is asserted on time (tests only check the structure).

Notebook: 12_design_for_service.ipynb
"""
from ... import checks
from ...bench.timing import median_time
from ...optimize import hybrid_minimize
from .. import design, results

TARGETS_S = {"robust_objective": 2e-3, "robust_optimum": 10.0, "pareto_front_40": 60.0}  #: s, notebook 12


def run_service(runs=3, calls=50, quick=False, case="didactic"):
    """Time the service computations.

    Parameters
    ----------
    runs : int
        Repetitions of the optimum and Pareto timings (median reported), >= 1.
    calls : int
        Objective calls timed one by one (median reported), >= 1.
    quick : bool
        Tiny settings (DE with 2 generations, a 3-point front) to check the plumbing: the
        timings are then NOT the targets' workloads.
    case : {'didactic', 'commercial'}

    Returns
    -------
    dict with ``robust_objective_s``, ``nominal_objective_s``, ``robust_over_nominal``,
    ``robust_optimum_s``, ``nominal_optimum_s``, ``robust_optimum_over_nominal``,
    ``pareto_front_s``, ``pareto_points``, ``targets_s``, ``meets_targets`` (dict of bool, None in
    quick mode), ``runs``, ``calls``, ``quick``, ``case``, ``band_K``, ``n_temperatures``.

    Notebook: 12_design_for_service.ipynb
    """
    runs = checks.integer("runs", runs, 1, 1000)
    calls = checks.integer("calls", calls, 1, 10 ** 6)
    f = results.objective(case)
    F = design.BandObjective(f)
    x = results.optimum(case).x.copy()
    F(x), f(x)                                                       # warm up
    t_rob = median_time(lambda: F(x), calls)[0]
    t_nom = median_time(lambda: f(x), calls)[0]
    de = dict(maxiter=2, popsize=4) if quick else {}
    t_ropt, _, r = median_time(lambda: hybrid_minimize(F, F.bounds, seed=results.SEED, batch=F.batch, **de), runs)
    t_nopt, _, _ = median_time(lambda: hybrid_minimize(f, f.bounds, seed=results.SEED, batch=f.batch, **de), runs)
    n_points = 3 if quick else 40

    def front():
        results._optimum.cache_clear()                                   # time the front's unconstrained optimum too
        return design.pareto_front(case, n_points=n_points,
                                   de_options=dict(popsize=4, maxiter=2, tol=1e-2) if quick else None)
    t_front, _, pf = median_time(front, runs)
    out = {"case": case, "runs": runs, "calls": calls, "quick": bool(quick), "band_K": list(F.band),
           "n_temperatures": len(F.temperatures),
           "robust_objective_s": t_rob, "nominal_objective_s": t_nom, "robust_over_nominal": t_rob / t_nom,
           "robust_optimum_s": t_ropt, "nominal_optimum_s": t_nopt, "robust_optimum_over_nominal": t_ropt / t_nopt,
           "robust_optimum_nfev": int(r.nfev_global + r.nfev_local),
           "pareto_front_s": t_front, "pareto_points": int(len(pf.sag_m)), "targets_s": dict(TARGETS_S)}
    got = {"robust_objective": t_rob, "robust_optimum": t_ropt, "pareto_front_40": t_front}
    out["meets_targets"] = {k: (None if quick else bool(got[k] <= TARGETS_S[k])) for k in TARGETS_S}
    return out


def format_service(result):
    """:func:`run_service` as a markdown table (median times, ratios to the nominal baselines, targets).

    Notebook: 12_design_for_service.ipynb
    """
    r = result
    ok = {True: "yes", False: "**no**", None: "-"}
    m = r["meets_targets"]
    lines = [f"Design for service ({r['case']} rotor, band {r['band_K'][0] - 273.15:.0f}-{r['band_K'][1] - 273.15:.0f} degC, "
             f"{r['n_temperatures']} coarse temperatures; medians of {r['runs']} runs / {r['calls']} calls"
             f"{'; QUICK settings, not the targets workloads' if r['quick'] else ''})", "",
             "| computation | median | baseline (nominal, same process) | ratio | target | met |", "|---|---|---|---|---|---|",
             f"| one robust objective | {1e3 * r['robust_objective_s']:.3f} ms | {1e3 * r['nominal_objective_s']:.3f} ms | "
             f"{r['robust_over_nominal']:.1f} | 2 ms | {ok[m['robust_objective']]} |",
             f"| robust optimum ({r['robust_optimum_nfev']} evaluations) | {r['robust_optimum_s']:.2f} s | "
             f"{r['nominal_optimum_s']:.2f} s | {r['robust_optimum_over_nominal']:.1f} | 10 s | {ok[m['robust_optimum']]} |",
             f"| Pareto front, {r['pareto_points']} points | {r['pareto_front_s']:.1f} s | - | - | 60 s | "
             f"{ok[m['pareto_front_40']]} |"]
    return "\n".join(lines) + "\n"
