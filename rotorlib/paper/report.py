"""summary.json and claims.md of ``python -m rotorlib.paper``: every number from the model.

Notebook: 00_index.ipynb
"""
import json

import numpy as np

from .. import checks
from ..bench.timing import median_time
from ..response import response_modal_dof
from ..threads import single_threaded
from ..units import m_to_um, rpm_to_rad_s
from . import cases, results, stability_maps

SIG = 10  #: significant digits kept in summary.json (byte-identical across runs)

# FIGURES -- the figure names the main job draws, in the paper's order -- is the registry's list
# (rotorlib/paper/figures/registry.py): a figure function decorated with @figure is in it. It is read
# lazily (module __getattr__ below), so that importing this module does not import matplotlib.


def __getattr__(name):
    if name == "FIGURES":
        from .figures import registry
        return registry.FIGURES
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")


PAPER_CLAIMS = {
    "reduction_vs_ball_pct": 97.5,        # Sec. 6: "97.5% reduction in vibration amplitude ... ball bearings"
    "reduction_vs_journal_pct": 86.4,     # Sec. 6: "up to an 86.4% reduction ... hydrodynamic bearings"
    "gep_objective_s": 4.0,               # Sec. 6: "approximately four seconds"
    "dof_objective_s": 20 * 60.0,         # Sec. 6: "about 20 min"
}


def _round(x):
    if isinstance(x, dict):
        return {k: _round(v) for k, v in x.items()}
    if isinstance(x, (list, tuple, np.ndarray)):
        return [_round(v) for v in x]
    if isinstance(x, (float, np.floating)):
        return float(f"{float(x):.{SIG}g}")
    if isinstance(x, (np.integer,)):
        return int(x)
    return x


def _design(x):
    return {"h1_m": float(x[0]), "h2_m": float(x[1]), "m_kg": float(x[2])}


@single_threaded
def summary(stability=True):
    """All headline numbers of the workbook as a nested dict (SI units; speeds in rpm).

    Deterministic: a second call (or run) gives the same JSON bytes.

    Parameters
    ----------
    stability : bool
        False: leave out the stability entries (:func:`stability_part`), which the main job computes
        in another process and puts in with :func:`merge`; ``merge(summary(False), stability_part())``
        is ``summary()``.
    """
    out = _summary_without_stability()
    return merge(out, stability_part()) if stability else out


@single_threaded
def stability_part():
    """The entries of :func:`summary` that come from the stability maps (notebook 11): ``<case>.stability``
    and the commercial journal bearings' onset of instability, as a nested dict in summary's layout."""
    mj = stability_maps.stability_map("commercial", "journal")
    ms = stability_maps.stability_map("commercial", "journal_sensitivity")
    return _round({"didactic": {"stability": stability_maps.summary("didactic")},
                   "commercial": {"stability": stability_maps.summary("commercial"),
                                  "journal": {"instability_onset_rpm": mj.onset_rpm,
                                              "instability_mode_hz": mj.onset_frequency_hz},
                                  "journal_sensitivity": {"instability_onset_rpm": ms.onset_rpm,
                                                          "instability_mode_hz": ms.onset_frequency_hz}}})


def merge(out, part):
    """``part``'s entries put into the nested dict ``out`` (in place, dicts merged key by key); returns ``out``.

    Examples
    --------
    >>> merge({"a": {"x": 1}, "b": 2}, {"a": {"y": 3}})
    {'a': {'x': 1, 'y': 3}, 'b': 2}
    """
    for k, v in part.items():
        if isinstance(v, dict) and isinstance(out.get(k), dict):
            merge(out[k], v)
        else:
            out[k] = v
    return out


def _summary_without_stability():
    out = {"units": "SI (m, kg, s, Hz for natural frequencies); speeds in rpm", "didactic": {}, "commercial": {}}
    d = out["didactic"]
    for kind in ("roller", "roller_sheet"):
        pk, rpm = results.peak(results.probe_response("didactic", kind))
        d[kind] = {"peak_m": pk, "peak_rpm": rpm,
                   "transmissibility_peak": float(results.case_transmissibility("didactic", kind).max())}
    opt = results.optimum("didactic")
    f = results.objective("didactic")
    pk, rpm = results.peak(results.probe_response("didactic", "ve", tuple(opt.x)))
    d["ve"] = {"design": _design(opt.x), "peak_m": pk, "peak_rpm": rpm, "static_sag_m": float(f.static_sag(opt.x)),
               "transmissibility_peak": float(results.case_transmissibility("didactic", "ve", tuple(opt.x)).max()),
               "nfev": opt.nfev_global + opt.nfev_local}
    con = results.optimum("didactic", sag_limit=results.SAG_LIMIT)
    pkc, rpmc = results.peak(results.probe_response("didactic", "ve", tuple(con.x)))
    d["ve_sag_limited"] = {"sag_limit_m": results.SAG_LIMIT, "design": _design(con.x), "peak_m": pkc,
                           "peak_rpm": rpmc, "static_sag_m": float(f.static_sag(con.x)),
                           "feasible": bool(con.feasible), "least_sag_m": con.least_sag_m}
    d["reduction_vs_roller_pct"] = 100.0 * (1.0 - pk / d["roller"]["peak_m"])
    d["reduction_vs_roller_sag_limited_pct"] = 100.0 * (1.0 - pkc / d["roller"]["peak_m"])
    d["gep_vs_dof_max_rel_diff"] = results.gep_vs_dof_max_rel_diff("didactic", tuple(opt.x))
    d["natural_frequencies_hz"] = [float(v) for v in results.natural_frequencies_hz("didactic", "roller", 0.0)]
    d["natural_frequencies_6000rpm_hz"] = [float(v) for v in
                                           results.natural_frequencies_hz("didactic", "roller", rpm_to_rad_s(6000.0))]
    c = out["commercial"]
    rj = results.probe_response("commercial", "journal")
    px, rx = results.peak(rj, 0)
    pz, rz = results.peak(rj, 1)
    sj = cases.system("commercial", "journal")
    c["journal"] = {"peak_x_m": px, "peak_x_rpm": rx, "peak_z_m": pz, "peak_z_rpm": rz,
                    "load_per_bearing_N": [float(v) for v in sj.weight_shares()]}
    c["journal"]["bearing"] = {k: float(v) for k, v in cases.journal_data("commercial", "calibrated").items()}
    rs = results.probe_response("commercial", "journal_sensitivity")
    c["journal_sensitivity"] = {"peak_x_m": results.peak(rs, 0)[0], "peak_z_m": results.peak(rs, 1)[0],
                                "bearing": {k: float(v) for k, v in
                                            cases.journal_data("commercial", "sensitivity").items()}}
    optc = results.optimum("commercial")
    fc = results.objective("commercial")
    rv = results.probe_response("commercial", "ve", tuple(optc.x))
    pv, rvpm = results.peak(rv)
    c["ve"] = {"design": _design(optc.x), "peak_m": pv, "peak_rpm": rvpm, "static_sag_m": float(fc.static_sag(optc.x)),
               "peak_x_m": results.peak(rv, 0)[0], "peak_z_m": results.peak(rv, 1)[0]}
    conc = results.optimum("commercial", sag_limit=results.SAG_LIMIT)
    pvc, rvc = results.peak(results.probe_response("commercial", "ve", tuple(conc.x)))
    c["ve_sag_limited"] = {"sag_limit_m": results.SAG_LIMIT, "design": _design(conc.x), "peak_m": pvc,
                           "peak_rpm": rvc, "static_sag_m": float(fc.static_sag(conc.x)),
                           "feasible": bool(conc.feasible), "least_sag_m": conc.least_sag_m,
                           "min_sag_within_bounds_m": float(fc.least_sag()[0])}
    jpk = max(px, pz)
    c["reduction_vs_journal_pct"] = 100.0 * (1.0 - pv / jpk)
    c["reduction_vs_journal_sag_limited_pct"] = 100.0 * (1.0 - pvc / jpk)
    jspk = max(c["journal_sensitivity"]["peak_x_m"], c["journal_sensitivity"]["peak_z_m"])
    c["reduction_vs_journal_sensitivity_pct"] = 100.0 * (1.0 - pv / jspk)
    rjv = results.probe_response("commercial", "journal_ve", tuple(optc.x))
    c["journal_ve"] = {"design": _design(optc.x), "peak_m": results.peak(rjv)[0], "peak_rpm": results.peak(rjv)[1],
                       "peak_x_m": results.peak(rjv, 0)[0], "peak_z_m": results.peak(rjv, 1)[0]}
    c["reduction_journal_ve_vs_journal_pct"] = 100.0 * (1.0 - c["journal_ve"]["peak_m"] / jpk)
    c["rotor_mass_kg"] = float(cases.rotor("commercial").mass)
    d["rotor_mass_kg"] = float(cases.rotor("didactic").mass)
    _service_summary(out)
    _time_summary(out)
    return _round(out)


def _time_summary(out):
    """The rotor in time (notebooks 15, 16): run-up peaks and the nonlinear oil-whip threshold, from
    the cached runs of :mod:`rotorlib.paper.time_cases` (tests/test_time_cases.py checks the cache)."""
    from . import time_cases
    t = time_cases.summary()
    out["didactic"]["runup"] = t["didactic"]["runup"]
    out["commercial"]["whip"] = t["commercial"]["whip"]


def _service_summary(out):
    """Design for service (notebook 12): robust optima over the temperature band, the
    nominal optimum's band-worst peak, bounds flags, sheet strain and the commercial area for 1 mm sag."""
    from . import design
    for case in cases.CASES:
        o = out[case]
        o["robust"] = {}
        for mat in design.MATERIALS:
            r = design.robust_summary(case, mat)
            o["robust"][mat] = {"design": r["design"], "worst_peak_m": r["worst_peak_m"], "worst_T_K": r["worst_T_K"],
                                "nominal_peak_m": r["nominal_peak_m"], "band_K": r["band_K"], "on_bound": r["on_bound"],
                                "nominal_optimum_worst_peak_m": r["nominal_design_worst_peak_m"],
                                "nominal_optimum_peak_m": r["nominal_design_peak_m"]}
        best, _ = design.best_robust(case)
        o["robust_best"] = {"material": best, "worst_peak_m": o["robust"][best]["worst_peak_m"]}
        x = results.optimum(case).x
        w, tw = design.band_objective(case).worst(x)
        o["ve"]["band_worst_peak_m"] = w
        o["ve"]["band_worst_T_K"] = tw
        o["ve"]["band_K"] = list(design.service_band(case))
        o["ve"]["on_bound"] = design.on_bound(x, results.objective(case).bounds)
        st = design.sheet_strain(case, x)
        o["ve"]["max_sheet_strain"] = st["max_strain"]
        o["ve"]["strain_limit"] = st["limit"]
        o["ve"]["strain_exceeds_limit"] = st["exceeds"]
    a = design.area_for_sag_summary("commercial")
    out["commercial"]["area_for_sag_limit"] = {"sag_limit_m": a["sag_limit_m"], "area_m2": a["area_m2"],
                                               "area_ratio": a["area_ratio"], "peak_m": a["peak_m"],
                                               "free_area_peak_m": a["free_area"]["peak_m"],
                                               "free_area_design": a["free_area"]["design"],
                                               "free_area_bounds_m2": a["free_area"]["area_bounds_m2"]}


def summary_json(s=None):
    """summary() as canonical JSON text (sorted keys, 2-space indent)."""
    return json.dumps(summary() if s is None else s, indent=2, sort_keys=True) + "\n"


TIMING_RUNS = 5          #: timed runs per route in :func:`timings` (the median is reported)
SETUP_RUNS = 3           #: timed runs of each one-off set-up
DOF_STRIDE = 20          #: the DOF-addition modal route is timed on every DOF_STRIDE-th speed, x DOF_STRIDE


def _median_time(fun, runs):
    """Median and all wall times [s] of ``runs`` calls of fun() (the bench's one timer)."""
    med, times, _ = median_time(fun, runs)
    return med, times


@single_threaded
def timings(n_calls=200, runs=TIMING_RUNS, setup_runs=SETUP_RUNS):
    """Cost of one objective evaluation (Eq. 39, didactic rotor, paper-style optimum) by the
    paper's two routes and by the exact low-rank GEP [s], each the median of several runs.

    Routes (the same question: peak probe amplitude over the 1000-speed grid for one design):

    * ``dof_modal_s``: DOF addition, modal route with modes at every speed (Eq. 26-28; the
      paper's "about 20 min"), timed on every ``DOF_STRIDE``-th speed and scaled up (its cost
      is linear in the number of speeds); median of ``setup_runs`` runs (each ~1 s; their spread
      is a few per cent of a figure that is compared with the others to one significant digit).
    * ``gep_modal_s``: the paper's GEP route, Eq. (33)-(36) in the primary system's modal basis
      truncated at ``sqrt|lambda| <= TRUNCATION x top speed`` (as :mod:`rotorlib.paper.bench.routes`),
      per design; ``gep_modal_setup_s`` the one-off primary modes (Eq. 30-32).
    * ``gep_lowrank_s``: the exact low-rank GEP per call (``timeit``-style, ``n_calls`` calls per
      run); ``gep_lowrank_setup_s`` its one-off set-up (the primary receptances on the grid,
      :class:`~rotorlib.paper.objective.SupportObjective`).

    The ``*_runs_s`` lists hold every run. Wall times in this process; they depend on the
    machine and its load, which is why medians are reported.

    Parameters
    ----------
    n_calls : int
        Calls of the low-rank objective per timed run [-].
    runs, setup_runs : int
        Timed runs of each fast route / of each one-off set-up and of the slow DOF-addition route [-];
        the medians are reported.

    Returns
    -------
    dict of float / list, seconds (and the settings used).

    Notebook: 00_index.ipynb (run time of ``python -m rotorlib.paper``); the full benchmark of
    the routes is :mod:`rotorlib.paper.bench.routes` (notebook 07).
    """
    from ..response import PrimarySystem, response_gep_modal
    from .bench.routes import TRUNCATION
    from .objective import REFERENCE_STIFFNESS, SupportObjective

    n_calls = checks.integer("n_calls", n_calls, low=1)
    runs = checks.integer("runs", runs, low=1)
    setup_runs = checks.integer("setup_runs", setup_runs, low=1)
    case = "didactic"
    x = results.optimum(case).x
    design = tuple(float(v) for v in x)
    w = cases.speed_grid(case)
    probe = cases.probe(case)
    out = {"runs": int(runs), "setup_runs": int(setup_runs), "n_calls": int(n_calls), "dof_stride": DOF_STRIDE,
           "n_speeds": int(len(w))}

    # exact low-rank GEP: one-off set-up, then per call
    out["gep_lowrank_setup_s"], out["gep_lowrank_setup_runs_s"] = _median_time(lambda: SupportObjective(case),
                                                                                 setup_runs)
    f = results.objective(case)
    f(x)   # warm-up

    def calls():
        for _ in range(int(n_calls)):
            f(x)
    med, t = _median_time(calls, runs)
    out["gep_lowrank_s"], out["gep_lowrank_runs_s"] = med / n_calls, [v / n_calls for v in t]

    # the paper's GEP route: primary modes once, then per design on the full grid (truncated basis)
    def primary():
        p = PrimarySystem(f.system, REFERENCE_STIFFNESS[case])
        p.modes()
        return p
    out["gep_modal_setup_s"], out["gep_modal_setup_runs_s"] = _median_time(primary, setup_runs)
    prim = primary()

    def gep_modal():
        s = cases.system(case, "ve", design=design)
        r = response_gep_modal(s, w, probe=probe, max_frequency=TRUNCATION * float(w[-1]), primary=prim)
        return float(np.max(r.amplitude))
    gep_modal()   # warm-up
    out["gep_modal_s"], out["gep_modal_runs_s"] = _median_time(gep_modal, runs)

    # DOF addition, modal route: modes at every speed, on every DOF_STRIDE-th speed, scaled up
    def dof_modal():
        s = cases.system(case, "ve", design=design)
        r = response_modal_dof(s, w[::DOF_STRIDE], probe=probe)
        return float(np.max(r.amplitude))
    med, t = _median_time(dof_modal, setup_runs)
    scale = len(w) / len(w[::DOF_STRIDE])
    out["dof_modal_s"], out["dof_modal_runs_s"] = med * scale, [v * scale for v in t]
    return out


def _fmt_s(t):
    """A time [s] for claims.md: s, ms or us with 3 significant digits."""
    if t >= 1.0:
        return f"{t:.3g} s"
    if t >= 1e-3:
        return f"{t * 1e3:.3g} ms"
    return f"{t * 1e6:.3g} us"


def _band(st):
    """'0-X rpm' (unstable above X) or 'stable to Y rpm' for one summary stability entry."""
    if st["onset_rpm"] is None:
        return f"stable to {st['max_rpm']:.0f} rpm (least log dec {st['min_log_decrement']:.3f})"
    return f"stable to {st['onset_rpm']:.0f} rpm (onset, {st['onset_frequency_hz']:.1f} Hz {st['onset_whirl']})"


def _widening(st, ref):
    """Stable band of ``st`` over that of ``ref`` [-] (a lower bound when ``st`` is stable throughout)."""
    if ref["onset_rpm"] is None:
        return float("nan"), ""
    top = st["max_rpm"] if st["onset_rpm"] is None else st["onset_rpm"]
    return top / ref["onset_rpm"], (">= " if st["onset_rpm"] is None else "")


def _stability_rows(d, c):
    """claims.md rows on the paper's stability hypothesis (Sec. 6), from summary.json."""
    ds, cs = d["stability"], c["stability"]
    rows = [("Stability (Sec. 6 hypothesis: 'a large rotational speed band in stable conditions'), didactic, "
             "every mode in 1-500 Hz up to 45000 rpm (3x Fig. 9): roller / roller + sheet / VE / VE sag <= 1 mm",
             "not studied", " / ".join(_band(ds[k]) for k in ("roller", "roller_sheet", "ve", "ve_sag_limited")),
             float("nan"))]
    for ref, what in (("journal", "calibrated journal bearing"), ("journal_sensitivity", "sensitivity-case bearing")):
        for k, lab in (("ve", "VE support"), ("journal_ve", "journal bearing in VE support")):
            w, pre = _widening(cs[k], cs[ref])
            rows.append((f"... commercial, 1-200 Hz up to 30000 rpm: stable band of the {lab} vs the {what} "
                         f"({_band(cs[ref])})", "not studied",
                         f"{_band(cs[k])}: band x {pre}{w:.2f}" if np.isfinite(w) else _band(cs[k]), float("nan")))
    return rows


def _time_rows(d, c):
    """claims.md rows on the rotor in time (notebooks 15, 16), from summary.json."""
    if "runup" not in d or "whip" not in c:
        return []
    w = c["whip"]
    rows = [("Oil whip (Sec. 6: journal bearing unstable 'above 10 000 rpm'): threshold of the nonlinear "
             "(Ocvirk) film in time, commercial rotor, calibrated bearing (not in the paper)", "10000 rpm",
             f"{w['nonlinear_onset_rpm']:.0f} rpm (linear onset, complex modes: {w['linear_onset_rpm']:.0f} rpm)",
             w["nonlinear_onset_rpm"] / 10000.0),
            ("... the linear onset itself, complex modes", "10000 rpm", f"{w['linear_onset_rpm']:.0f} rpm",
             w["linear_onset_rpm"] / 10000.0)]
    if "limit_cycle_amplitude_m" in w:
        rows.append((f"... above the threshold ({w['limit_cycle_rpm']:.0f} rpm, nonlinear film) the whirl saturates on a "
                     "limit cycle: amplitude at the probe from below / from above, journal whirl / clearance, frequency "
                     "vs the unstable mode (not in the paper)", "-",
                     f"{m_to_um(w['limit_cycle_amplitude_m']):.1f} / {m_to_um(w['limit_cycle_amplitude_from_above_m']):.1f} µm, "
                     f"{w['limit_cycle_journal_whirl_over_clearance']:.3f} c, {w['limit_cycle_frequency_hz']:.2f} Hz vs "
                     f"{w['unstable_mode_frequency_hz']:.2f} Hz", float("nan")))
    for kind, lab in (("roller", "roller bearing"), ("ve", "VE optimum")):
        ru = d["runup"][kind]
        txt = "; ".join(f"{a} rad/s^2: {v['peak_m'] / v['steady_peak_m']:.3f} at {v['peak_rpm']:.0f} rpm"
                        for a, v in ru.items())
        rows.append((f"Run-up through the first critical, {lab}, 300-6000 rpm: peak / steady-state peak "
                     "(not in the paper)", "-", txt, float("nan")))
    return rows


def claims_markdown(s, t=None):
    """claims.md: each claim of the paper, our value and the ratio ours / paper (only where the
    paper gives a number). ``t``: :func:`timings` (optional)."""
    d, c = s["didactic"], s["commercial"]
    rows = [
        ("VE support vs ball (roller) bearing: peak amplitude reduction at 0.4 m (Sec. 6)",
         f"{PAPER_CLAIMS['reduction_vs_ball_pct']:.1f} %", f"{d['reduction_vs_roller_pct']:.2f} %",
         d["reduction_vs_roller_pct"] / PAPER_CLAIMS["reduction_vs_ball_pct"]),
        ("... with the static sag limited to 1 mm (not in the paper)", "-",
         f"{d['reduction_vs_roller_sag_limited_pct']:.2f} %",
         d["reduction_vs_roller_sag_limited_pct"] / PAPER_CLAIMS["reduction_vs_ball_pct"]),
        ("VE support vs hydrodynamic (journal) bearing: peak reduction at 0.86 m (Sec. 6, 'up to')",
         f"{PAPER_CLAIMS['reduction_vs_journal_pct']:.1f} %", f"{c['reduction_vs_journal_pct']:.2f} %",
         c["reduction_vs_journal_pct"] / PAPER_CLAIMS["reduction_vs_journal_pct"]),
        ("... with the static sag as small as the bounds allow (1 mm is out of reach: "
         f"{c['ve_sag_limited']['min_sag_within_bounds_m'] * 1e3:.1f} mm at the thinnest sheets and lightest tuning mass; "
         "not in the paper)", "-",
         f"{c['reduction_vs_journal_sag_limited_pct']:.2f} %",
         c["reduction_vs_journal_sag_limited_pct"] / PAPER_CLAIMS["reduction_vs_journal_pct"]),
        ("... vs the sensitivity-case journal bearing (c = 75 um, mu = 0.0208 Pa s; not in the paper)", "-",
         f"{c['reduction_vs_journal_sensitivity_pct']:.2f} %",
         c["reduction_vs_journal_sensitivity_pct"] / PAPER_CLAIMS["reduction_vs_journal_pct"]),
        ("... journal bearing kept and mounted in that VE support (not in the paper)", "-",
         f"{c['reduction_journal_ve_vs_journal_pct']:.2f} %",
         c["reduction_journal_ve_vs_journal_pct"] / PAPER_CLAIMS["reduction_vs_journal_pct"]),
        ("The 25 °C optimum over the 0-50 °C service band (not in the paper): worst peak / peak at 25 °C, "
         "didactic; commercial", "-",
         f"{d['ve']['band_worst_peak_m'] / d['ve']['peak_m']:.3f} at {d['ve']['band_worst_T_K'] - 273.15:.0f} °C; "
         f"{c['ve']['band_worst_peak_m'] / c['ve']['peak_m']:.3f} at {c['ve']['band_worst_T_K'] - 273.15:.0f} °C",
         float("nan")),
        ("... the robust (worst-over-band) Butylic optimum: its worst peak / the 25 °C optimum's, didactic; commercial", "-",
         f"{d['robust']['Butylic']['worst_peak_m'] / d['ve']['band_worst_peak_m']:.3f}; "
         f"{c['robust']['Butylic']['worst_peak_m'] / c['ve']['band_worst_peak_m']:.3f}", float("nan")),
    ] + _stability_rows(d, c) + _time_rows(d, c) + [
        ("Transmissibility also reduced (Fig. 10): peak, roller bearing -> VE support (the paper gives no number)",
         "reduced",
         f"{d['roller']['transmissibility_peak']:.3g} -> {d['ve']['transmissibility_peak']:.3g} "
         f"({d['roller']['transmissibility_peak'] / d['ve']['transmissibility_peak']:.0f}x lower)", float("nan")),
        ("DOF addition and GEP are equivalent (Fig. 7): max relative difference", "equal",
         f"{d['gep_vs_dof_max_rel_diff']:.2e}", float("nan")),
    ]
    if t is not None:
        P = PAPER_CLAIMS
        paper_ratio = P["dof_objective_s"] / P["gep_objective_s"]
        med = f"median of {t['runs']} runs; set-up: median of {t['setup_runs']}"
        gep_total = t["gep_modal_setup_s"] + t["gep_modal_s"]
        low_total = t["gep_lowrank_setup_s"] + t["gep_lowrank_s"]
        dof = t["dof_modal_s"]
        rows += [
            ("Objective evaluation by DOF addition, modal route, Eq. (26)-(28) (Sec. 6: ~20 min; "
             f"median of {t['setup_runs']} runs, each on {t['n_speeds'] // t['dof_stride']} of the {t['n_speeds']} speeds, "
             f"x{t['dof_stride']})",
             f"{P['dof_objective_s']:.0f} s", _fmt_s(dof), dof / P["dof_objective_s"]),
            ("Objective evaluation by GEP, the paper's route: truncated primary modal basis, Eq. (33)-(36), "
             f"set-up (primary modes) included (Sec. 6: ~4 s; {med})", f"{P['gep_objective_s']:.0f} s",
             f"{_fmt_s(gep_total)} ({_fmt_s(t['gep_modal_setup_s'])} set-up + {_fmt_s(t['gep_modal_s'])})",
             gep_total / P["gep_objective_s"]),
            ("Objective evaluation by the exact low-rank GEP, set-up (receptances on the grid) included "
             f"(Sec. 6: ~4 s; {med})", f"{P['gep_objective_s']:.0f} s",
             f"{_fmt_s(low_total)} ({_fmt_s(t['gep_lowrank_setup_s'])} set-up + {_fmt_s(t['gep_lowrank_s'])})",
             low_total / P["gep_objective_s"]),
            ("... exact low-rank GEP per call, set-up excluded (paid once per optimisation; not in the paper; "
             f"median of {t['runs']} runs of {t['n_calls']} calls)", "-", _fmt_s(t["gep_lowrank_s"]), float("nan")),
            ("Speed-up DOF addition / GEP, the paper's two routes (set-up included)", f"{paper_ratio:.0f}",
             f"{dof / gep_total:.3g}", dof / gep_total / paper_ratio),
            ("Speed-up DOF addition / exact low-rank GEP, set-up included", f"{paper_ratio:.0f}",
             f"{dof / low_total:.3g}", dof / low_total / paper_ratio),
            ("... per call, set-up excluded (not in the paper)", "-", f"{dof / t['gep_lowrank_s']:.3g}", float("nan")),
        ]
    lines = ["# The paper's claims against this model", "",
             "Computed by `python -m rotorlib.paper`. Timings: wall time on this machine, each the median of "
             "several runs in one process, single-threaded, with the main job's other workers running alongside "
             "(they vary with the machine and its load and are not in summary.json). "
             "The last column is given only where the paper gives a number.", "",
             "| claim | paper | ours | ours / paper |", "|---|---|---|---|"]
    for claim, paper, ours, ratio in rows:
        r = "-" if (not np.isfinite(ratio) or not paper[:1].isdigit()) else f"{ratio:.3g}"
        lines.append(f"| {claim} | {paper} | {ours} | {r} |")
    return "\n".join(lines) + "\n"
