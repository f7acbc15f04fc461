"""The stored heavy results (data/stored_results.json, read by notebooks 11 and 14) equal the model's.

Recomputing every entry from scratch (a global optimisation, a 12-speed stability map with its onset
refined by Brent's method) took 10-30 s per entry. These tests verify the stored numbers at the stored
points instead, with a few model evaluations each:

* an optimum (a robust optimum, a bounds-sensitivity re-run, the stability-optimised journal-in-VE
  support): the objective re-evaluated at the stored x equals the stored value (1e-6 relative), and a
  short Nelder-Mead search started at x (in the optimiser's own unit-cube coordinates, inside the same
  box, with the same penalty) finds nothing better by 0.1 %: x is a local minimum of the current model;
* a stability map: every stored eigenvalue is an eigenvalue of the current model (the smallest singular
  value of the DOF-added T_c(s) = s^2 M_c + s spin G_c + K_c(s), relative to its norm, is at rounding
  level), the table is consistent with itself (log decrement from the damping ratio, the region, the
  least log decrement, the speeds), a few rows -- the top speed, the least log decrement and the two
  speeds around the onset -- are recomputed in full by complex_modes (count, whirl, completeness), and
  the stored onset is a root of the least log decrement to the refinement's tolerance.

A stale or hand-edited file fails. What is not redone is the global search: a model change that moved a
global optimum to another basin while the stored point stays a local minimum would pass (the stored
values would still be exact for that point); ``python -m rotorlib.paper.stored`` recomputes everything.
"""
import warnings

import numpy as np
import pytest
from scipy.linalg import LinAlgWarning, lu_factor, lu_solve
from scipy.optimize import minimize

from rotorlib.optimize import check_bounds
from rotorlib.paper import design, results, stability_maps as sm, stored
from rotorlib.units import rpm_to_rad_s

RTOL = 1e-6          #: stored numbers against the model at the stored point
LOCAL_RTOL = 1e-3    #: improvement a short local search may find before x counts as not a local minimum
LOCAL_MAXFEV = 40    #: objective evaluations of that search
RESIDUAL_TOL = 1e-12  #: scaled sigma_min(T_c(s)) at a stored eigenvalue (eigen_residuals): at most 8e-14 on the stored
#: maps, 6e-12 or more (1e-10 typically) when an eigenvalue is off by 1e-6 relative


def check_local_minimum(fun, x, bounds, penalty=None, maxfev=LOCAL_MAXFEV, rtol=LOCAL_RTOL):
    """x is a local minimum of f (1 + 100 g) inside ``bounds`` (the objective hybrid_minimize minimises):
    Nelder-Mead from x, in unit-cube coordinates, finds no value below f(x) (1 - rtol). Returns f(x)."""
    b = np.asarray(bounds, dtype=float)
    lo, span = b[:, 0], b[:, 1] - b[:, 0]

    def F(z):
        xx = lo + span * np.clip(z, 0.0, 1.0)
        v = float(fun(xx))
        return v * (1.0 + 100.0 * float(penalty(xx))) if penalty is not None else v
    z0 = np.clip((np.asarray(x, dtype=float) - lo) / span, 0.0, 1.0)
    f0 = F(z0)
    # a simplex of 1 % steps, pointing into the box on a bound
    simplex = [z0] + [z0 + np.eye(len(z0))[i] * (0.01 if z0[i] < 0.5 else -0.01) for i in range(len(z0))]
    r = minimize(F, z0, method="Nelder-Mead", bounds=[(0.0, 1.0)] * len(z0),
                 options=dict(maxfev=maxfev, initial_simplex=np.array(simplex), xatol=1e-6, fatol=0.0))
    assert r.fun >= f0 * (1.0 - rtol), f"not a local minimum: {r.fun!r} < {f0!r} at x = {lo + span * r.x}"
    return f0


def check_optimization_result(fun, r, bounds, penalty=None):
    """A stored OptimizationResult: fun and fun_global re-evaluated, x a local minimum inside bounds."""
    np.testing.assert_allclose(float(fun(np.asarray(r.x))), r.fun, rtol=RTOL, err_msg="fun at x")
    g = float(fun(np.asarray(r.x_global)))
    if penalty is not None:
        g *= 1.0 + 100.0 * float(penalty(np.asarray(r.x_global)))
    np.testing.assert_allclose(g, r.fun_global, rtol=RTOL, err_msg="fun_global at x_global")
    assert r.fun <= r.fun_global * (1 + RTOL) or penalty is not None
    check_local_minimum(fun, r.x, bounds, penalty)


def _modes(system, rpm, f_max_hz):
    return sm._modes(system, rpm, f_max_hz)


def sigma_min(A, iterations=3):
    """The smallest singular value of a square matrix A, from above: 1 / |A^-1 x| after ``iterations`` steps of
    inverse iteration x <- (A^H A)^-1 x on one LU of A (|A^-1 x| <= 1 / sigma_min for a unit x, so the estimate
    is never below sigma_min; it converges fast when sigma_min is well below the next singular value, as at an
    eigenvalue). A fifth of the cost of the SVD; agrees with it to 1e-4 on the stored maps' eigenvalues moved by
    1e-6 (test_the_checks_fail_on_an_edited_value compares the two)."""
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", LinAlgWarning)             # an exactly singular A: sigma_min = 0
        lu = lu_factor(A, check_finite=False)
        x = np.random.default_rng(0).standard_normal(A.shape[0]).astype(complex)
        x /= np.linalg.norm(x)
        for _ in range(iterations):
            z = lu_solve(lu, lu_solve(lu, x, check_finite=False), trans=2, check_finite=False)
            nz = np.linalg.norm(z)
            if not np.isfinite(nz):
                return 0.0
            x = z / nz
        y = np.linalg.norm(lu_solve(lu, x, check_finite=False))
    return 1.0 / y if np.isfinite(y) else 0.0


def eigen_residuals(system, rpm, eigenvalues, smallest=sigma_min):
    """sigma_min(D^-1/2 T_c(s) D^-1/2), D = diag |T_c(s)| (each DOF scaled to one), of each eigenvalue s
    [1/s] at ``rpm`` [rpm]: rounding level at an eigenvalue of the model, ~1e-6 when s is off by 1e-6.
    ``smallest(A)``: how sigma_min is computed (default :func:`sigma_min`)."""
    spin = float(rpm_to_rad_s(rpm))
    lam = np.asarray(eigenvalues, dtype=complex)
    Mc, Gc, Kc = system.composed_laplace(lam, spin)
    out = []
    for s, K in zip(lam, Kc):
        T = s * s * Mc + s * spin * Gc + K
        d = 1.0 / np.sqrt(np.abs(np.diagonal(T)))
        out.append(smallest(d[:, None] * T * d[None, :]))
    return np.array(out)


def _svd_min(A):
    return np.linalg.svd(A, compute_uv=False)[-1]


def _row(m, i):
    k = int(np.sum(np.isfinite(m.frequency_hz[i])))
    return k, m.frequency_hz[i, :k], m.damping_ratio[i, :k], m.log_dec[i, :k], list(m.whirl[i, :k])


def check_stability_map(m, system, n_speeds):
    """A stored StabilityMap of ``system`` against the model (see the module docstring)."""
    speeds = m.max_rpm * np.arange(1, n_speeds + 1) / n_speeds
    np.testing.assert_allclose(m.speeds_rpm, speeds, rtol=1e-12)
    assert m.zeta_max == sm.ZETA_MAX and m.n_evaluations >= n_speeds
    ok = np.isfinite(m.frequency_hz)
    assert (ok == np.isfinite(m.damping_ratio)).all() and (ok == np.isfinite(m.log_dec)).all()
    assert (ok == (m.whirl != "")).all() and set(m.whirl[ok]) <= {"forward", "backward"}
    z = m.damping_ratio[ok]
    np.testing.assert_allclose(m.log_dec[ok], 2 * np.pi * z / np.sqrt(1 - z ** 2), rtol=1e-9, atol=1e-12)
    assert np.all(m.frequency_hz[ok] >= sm.F_MIN_HZ) and np.all(m.frequency_hz[ok] <= m.f_max_hz)
    assert np.all(np.abs(z) <= m.zeta_max)
    least = np.array([np.nanmin(m.log_dec[i]) if ok[i].any() else np.inf for i in range(len(speeds))])
    assert m.min_log_decrement <= least.min() + 1e-12
    # every stored eigenvalue is an eigenvalue of the current model
    lam = m.eigenvalues
    for i, v in enumerate(speeds):
        res = eigen_residuals(system, v, lam[i, ok[i]])
        assert np.all(res <= RESIDUAL_TOL), (v, res.max())
    # rows recomputed in full: the top speed, the least log decrement, the onset's bracket
    rows = {len(speeds) - 1, int(np.argmin(least))}
    if m.onset_rpm is not None and m.onset_rpm > speeds[0]:
        i = int(np.searchsorted(speeds, m.onset_rpm))
        rows |= {i - 1, i}
        assert least[i - 1] > 0 >= least[i], (m.onset_rpm, least)
        assert np.all(least[:i - 1] > 0)            # the first sign change on the grid
        lo_on, f_on, w_on = sm._least(_modes(system, m.onset_rpm, m.f_max_hz))
        slope = abs(least[i] - least[i - 1]) / (speeds[i] - speeds[i - 1])
        assert abs(lo_on) <= 2 * sm.ONSET_XTOL_RPM * slope + 1e-9, (lo_on, slope)
        np.testing.assert_allclose(f_on, m.onset_frequency_hz, rtol=RTOL)
        assert w_on == m.onset_whirl
        assert m.min_log_decrement <= lo_on + 1e-12
    elif m.onset_rpm is None:
        assert np.all(least > 0) and m.onset_frequency_hz is None
    else:
        assert least[0] <= 0 and m.onset_rpm == speeds[0]
    for i in sorted(rows):
        got = _modes(system, speeds[i], m.f_max_hz)
        k, f, zt, ld, wh = _row(m, i)
        assert len(got) == k and bool(got.complete) == bool(m.complete[i]), (speeds[i], len(got), k)
        np.testing.assert_allclose(got.frequency_hz, f, rtol=RTOL)
        np.testing.assert_allclose(got.damping_ratio, zt, rtol=RTOL, atol=1e-12)
        assert list(got.whirl) == wh, speeds[i]
    return sorted(rows)


def _value(name):
    data = stored._read()
    assert name in data, f"{name} missing: run python -m rotorlib.paper.stored"
    return stored._decode(data[name]["value"])


def _names(prefix):
    return [n for n in stored.names() if n.startswith(prefix)]


def test_every_entry_is_checked_below():
    checked = set()
    for prefix in ("stability_map.", "robust_optimum.", "bounds_table.", "optimum.", "pareto_front.", "front_check."):
        checked |= set(_names(prefix))
    checked |= {"journal_ve_stability_optimum", "area_for_sag.commercial", "campbell_surface.fig05",
                "campbell_damping_modes.fig14a"}
    assert checked == set(stored.names())


def test_every_entry_is_stored_with_the_current_fingerprint():
    data = stored._read()
    for name in stored.names():
        assert name in data, f"{name} missing: run python -m rotorlib.paper.stored"
        assert data[name]["fingerprint"] == stored.fingerprint(name), f"{name} is stale: run python -m rotorlib.paper.stored"


@pytest.mark.parametrize("name", _names("stability_map."))
def test_stored_stability_map_is_the_models(name):
    m = _value(name)
    _, case, kind = name.split(".")
    assert (m.case, m.kind, m.max_rpm, m.f_max_hz) == (case, kind, sm.MAP_RPM[case], sm.MAP_HZ[case])
    check_stability_map(m, sm.map_system(case, kind), sm.N_SPEEDS_KIND.get(kind, sm.N_SPEEDS))


@pytest.mark.parametrize("name", _names("robust_optimum."))
def test_stored_robust_optimum_is_the_models(name):
    _, case, mat = name.split(".")
    F = design.band_objective(case, mat)
    check_optimization_result(F, _value(name), F.bounds)


@pytest.mark.parametrize("name", [n for n in _names("optimum.") if not n.endswith(".sag_limited")])
def test_stored_nominal_optimum_is_the_models(name):
    _, case, mat = name.split(".")
    f = results.objective(case, mat)
    check_optimization_result(f, _value(name), f.bounds)


@pytest.mark.parametrize("name", [n for n in _names("optimum.") if n.endswith(".sag_limited")])
def test_stored_sag_limited_optimum_is_the_models(name):
    """optimum.<case>.sag_limited (the case's material, Butylic) and optimum.<case>.<material>.sag_limited."""
    case, *mat = name.split(".")[1:-1]
    mat = mat[0] if mat else None
    r, f = _value(name), results.objective(case, mat)
    np.testing.assert_allclose(float(f.static_sag(np.asarray(r.x))), r.sag_m, rtol=RTOL)
    if r.feasible:                      # an optimisation with the sag penalty (didactic; commercial, Neoprene)
        assert r.sag_m <= results.SAG_LIMIT * (1 + 1e-9)
        check_optimization_result(f, r, f.bounds, f.sag_penalty(results.SAG_LIMIT))
    else:                               # commercial, Butylic: no design meets the limit; the least-sag corner
        live = results.optimum(case, mat, sag_limit=results.SAG_LIMIT)
        assert not live.feasible and r.nfev_global == 0
        np.testing.assert_allclose([*r.x, r.fun, r.least_sag_m], [*live.x, live.fun, live.least_sag_m], rtol=RTOL)


def _front_objective(name):
    case = name.split(".")[1]
    area = name.endswith(".area")
    return design.design_objective(case, area_bounds=design.default_area_bounds(case) if area else None)


@pytest.mark.parametrize("name", _names("pareto_front."))
def test_stored_pareto_front_is_the_models(name):
    """Every front point's peak and sag are the model's at its design; the front is monotone and meets its
    limits; two interior points (a quarter and three quarters along) are local minima under their sag limit."""
    pf, f = _value(name), _front_objective(name)
    np.testing.assert_allclose(f.batch(pf.X), pf.peak_m, rtol=RTOL)
    np.testing.assert_allclose(f.static_sag(pf.X), pf.sag_m, rtol=RTOL)
    assert len(pf.sag_m) >= 40 and np.all(np.diff(pf.peak_m) <= 0)
    assert np.all(pf.sag_m <= pf.sag_limit_m * (1 + 1e-9))
    n = len(pf.sag_m)
    for k in (n // 4, 3 * n // 4):
        check_local_minimum(f, pf.X[:, k], f.bounds, f.sag_penalty(pf.sag_limit_m[k]))


@pytest.mark.parametrize("name", _names("front_check."))
def test_stored_front_check_is_consistent(name):
    """The stored comparison rows refer to the stored front and agree with it to 0.5 % (the full hybrid
    optimisations behind ``full_peak_m`` are not redone here; ``python -m rotorlib.paper.stored`` does)."""
    rows, pf = _value(name), _value("pareto_front." + name.split(".", 1)[1])
    assert rows
    for row in rows:
        k = row["point"]
        assert row["front_peak_m"] == pf.peak_m[k] and row["sag_limit_m"] == pf.sag_limit_m[k]
        np.testing.assert_allclose(row["rel_diff"], row["front_peak_m"] / row["full_peak_m"] - 1, rtol=1e-9, atol=1e-15)
        assert abs(row["rel_diff"]) < 5e-3


def test_stored_area_for_sag_is_the_models():
    """The least sheet area from the sag formula in a few lines (notebook 13), the stored designs' peaks."""
    a = _value("area_for_sag.commercial")
    f = results.objective("commercial")
    c0, w1, g = f.sag_terms()
    h_lo, m_lo = f.bounds[0, 0], f.bounds[2, 0]
    A_min = (w1 * h_lo + (w1 + g * m_lo) * h_lo) / (f.material.G0 * (results.SAG_LIMIT - c0))
    np.testing.assert_allclose([a["area_m2"], design.area_for_sag("commercial", results.SAG_LIMIT)], A_min, rtol=1e-9)
    fa = a["free_area"]
    f4 = design.design_objective("commercial", area_bounds=fa["area_bounds_m2"])
    np.testing.assert_allclose([f4(np.array(a["design"])), f4(np.array(fa["design"]))], [a["peak_m"], fa["peak_m"]],
                               rtol=RTOL)
    assert fa["sag_m"] <= results.SAG_LIMIT * (1 + 1e-9)


def test_stored_campbell_surface_is_the_models():
    """Fig. 5's surface: its grids are the figure's, and two rows (0 and 3000 rpm) recomputed at every third trial
    frequency (12 of 36, both ends of the grid among them) equal the stored ones. Each point is an independent
    modal analysis at its (spin, trial frequency), so a subset of columns is recomputed exactly as in the full row."""
    from rotorlib.modal import campbell_surface
    from rotorlib.paper import cases
    from rotorlib.paper.figures.campbell import FIG5_SPINS_RPM, FIG5_TRIAL_HZ
    from rotorlib.units import hz_to_rad_s
    surf = _value("campbell_surface.fig05")
    np.testing.assert_allclose(surf.spins, rpm_to_rad_s(FIG5_SPINS_RPM), rtol=1e-12)
    np.testing.assert_allclose(surf.trial_omegas, hz_to_rad_s(FIG5_TRIAL_HZ), rtol=1e-12)
    s_ve = cases.system("didactic", "ve", design=tuple(_value("optimum.didactic.Butylic").x))
    cols = np.unique(np.r_[np.arange(0, len(surf.trial_omegas), 3), len(surf.trial_omegas) - 1])
    for rpm in (0.0, 3000.0):
        i = int(np.argmin(np.abs(FIG5_SPINS_RPM - rpm)))
        row = campbell_surface(s_ve, surf.spins[i:i + 1], surf.trial_omegas[cols])
        np.testing.assert_allclose(row.frequencies[0], surf.frequencies[i][cols], rtol=1e-9)
        assert list(row.whirl[0].ravel()) == list(np.asarray(surf.whirl[i])[cols].ravel())


def test_stored_campbell_damping_modes_are_the_models():
    """Fig. 14a's exact complex modes (notebook 11): one ComplexModes per Fig. 5a speed, complete by its own count;
    every stored eigenvalue is an eigenvalue of the current model (eigen_residuals at rounding level), and two
    speeds -- 0 rpm (the double pairs at rest) and 3000 rpm, where the number of modes in the region differs from
    6000 rpm (notebook 11 recomputes 6000 rpm live) -- are recomputed in full by complex_modes: count, whirl,
    completeness, frequencies, damping ratios."""
    from rotorlib import complex_modes
    from rotorlib.paper import cases
    from rotorlib.paper.figures.campbell import FIG5_SPINS_RPM
    modes = _value("campbell_damping_modes.fig14a")
    s_ve = cases.system("didactic", "ve", design=tuple(_value("optimum.didactic.Butylic").x))
    assert len(modes) == len(FIG5_SPINS_RPM)
    for m, rpm in zip(modes, FIG5_SPINS_RPM):
        assert m.spin == float(rpm_to_rad_s(rpm)) and m.shapes is None
        assert m.region == {"f_min_hz": 1.0, "f_max_hz": 100.0, "zeta_max": 0.9}, m.region
        assert m.complete and m.count == len(m) >= 7 and np.all(np.diff(m.eigenvalues.imag) >= 0)
        res = eigen_residuals(s_ve, rpm, m.eigenvalues)
        assert np.all(res <= RESIDUAL_TOL), (rpm, res.max())
    for rpm in (0.0, 3000.0):
        i = int(np.argmin(np.abs(FIG5_SPINS_RPM - rpm)))
        got = complex_modes(s_ve, float(rpm_to_rad_s(rpm)), 100.0, zeta_max=0.9)
        assert got.count == modes[i].count and got.complete and list(got.whirl) == list(modes[i].whirl), rpm
        np.testing.assert_allclose(got.frequency_hz, modes[i].frequency_hz, rtol=RTOL)
        np.testing.assert_allclose(got.damping_ratio, modes[i].damping_ratio, rtol=RTOL, atol=1e-12)


@pytest.mark.parametrize("case", ["didactic", "commercial"])
def test_stored_bounds_table_is_the_models(case):
    rows = _value(f"bounds_table.{case}")
    f = results.objective(case)
    optima = {"25 °C optimum (Butylic)": (f, results.optimum(case), None)}
    con = results.optimum(case, sag_limit=results.SAG_LIMIT)
    if con.feasible:
        optima["sag ≤ 1 mm (Butylic)"] = (f, con, f.sag_penalty(results.SAG_LIMIT))
    for mat in design.MATERIALS:
        optima[f"robust ({mat})"] = (design.band_objective(case, mat), _value(f"robust_optimum.{case}.{mat}"), None)
    expected = [(label, item) for label, (F, r, _) in optima.items()
                for item in design.on_bound(r.x, F.bounds).split(", ") if item != "-"]
    assert [(row["optimum"], row["bound"]) for row in rows] == expected
    for row in rows:
        F, r, pen = optima[row["optimum"]]
        b = check_bounds(F.bounds)
        var, side = row["bound"].split()
        i, j = design.VARIABLES.index(var), (1 if side == "max" else 0)
        wide = b.copy()
        wide[i, j] = 2.0 * b[i, j] if side == "max" else 0.5 * b[i, j]
        assert (row["old_bound"], row["new_bound"]) == (b[i, j], wide[i, j])
        np.testing.assert_allclose(row["x_old"], r.x, rtol=1e-9)
        np.testing.assert_allclose(row["peak_old_m"], r.fun, rtol=RTOL)
        x_new = np.asarray(row["x_new"])
        np.testing.assert_allclose(float(F(x_new)), row["peak_new_m"], rtol=RTOL)
        check_local_minimum(F, x_new, wide, pen)
        np.testing.assert_allclose(row["peak_change_pct"], 100.0 * (row["peak_new_m"] / row["peak_old_m"] - 1.0),
                                   rtol=1e-9, atol=1e-12)
        np.testing.assert_allclose(row["max_move_pct"], 100.0 * np.max(np.abs(x_new - r.x) / np.abs(r.x)), rtol=1e-9)
        assert row["on_bound_new"] == design.on_bound(x_new, wide)


def test_stored_journal_ve_optimum_is_the_models():
    o = _value("journal_ve_stability_optimum")
    y = np.asarray(o.result.x)
    np.testing.assert_allclose(o.design, (1.0 / y[0], 1.0 / y[1], y[2]), rtol=1e-12)
    margin, peak = sm.journal_ve_margin(o.design), sm.journal_ve_peak(o.design)
    rj = results.probe_response("commercial", "journal")
    limit = max(results.peak(rj, 0)[0], results.peak(rj, 1)[0])
    np.testing.assert_allclose([margin, peak, limit], [o.margin, o.peak_m, o.peak_limit_m], rtol=RTOL)
    np.testing.assert_allclose(o.result.fun, np.exp(-margin), rtol=RTOL)      # fun: f at x (the penalty apart)
    ref = sm.design("commercial", "journal_ve")
    np.testing.assert_allclose(o.reference["design"], ref, rtol=1e-9)
    np.testing.assert_allclose([o.reference["margin"], o.reference["peak_m"]],
                               [sm.journal_ve_margin(ref), sm.journal_ve_peak(ref)], rtol=RTOL)
    assert o.margin > o.reference["margin"] and o.peak_m <= o.peak_limit_m * (1 + 1e-6)
    assert (o.map.case, o.map.kind) == ("commercial", "journal_ve")
    check_stability_map(o.map, sm.map_system("commercial", "journal_ve", o.design), sm.N_SPEEDS)


def test_the_checks_fail_on_an_edited_value():
    """Each check can fail: a stored eigenvalue moved by 1e-6, a design off its optimum, a changed fun."""
    m = _value("stability_map.didactic.roller")
    s = sm.map_system("didactic", "roller")
    lam = m.eigenvalues[0, np.isfinite(m.frequency_hz[0])]
    assert eigen_residuals(s, m.speeds_rpm[0], lam).max() <= RESIDUAL_TOL
    moved = eigen_residuals(s, m.speeds_rpm[0], lam * (1 + 1e-6))
    assert moved.min() > RESIDUAL_TOL
    # the inverse-iteration estimate against the SVD: at the stored eigenvalues both at rounding level, off them equal
    assert eigen_residuals(s, m.speeds_rpm[0], lam, smallest=_svd_min).max() <= RESIDUAL_TOL
    np.testing.assert_allclose(moved, eigen_residuals(s, m.speeds_rpm[0], lam * (1 + 1e-6), smallest=_svd_min),
                               rtol=1e-3)

    def bowl(x):
        return float(np.sum((np.asarray(x) - 0.3) ** 2) + 1.0)
    check_local_minimum(bowl, [0.3, 0.3], [(0.0, 1.0)] * 2)
    with pytest.raises(AssertionError, match="not a local minimum"):
        check_local_minimum(bowl, [0.36, 0.3], [(0.0, 1.0)] * 2)
    r = _value("robust_optimum.didactic.Butylic")
    F = design.band_objective("didactic", "Butylic")
    r.fun *= 1 + 1e-5
    with pytest.raises(AssertionError, match="fun at x"):
        check_optimization_result(F, r, F.bounds)


def test_a_changed_input_is_recomputed(monkeypatch):
    """A fingerprint that does not match (an edited data table) makes get() compute instead of reading."""
    calls = []
    monkeypatch.setattr(stored, "fingerprint", lambda name: "changed")
    monkeypatch.setattr(stored, "compute", lambda name: calls.append(name) or "computed")
    entries = stored._entries()
    monkeypatch.setattr(stored, "_entries", lambda: {k: ((lambda k=k: calls.append(k) or "computed"), v[1])
                                                     for k, v in entries.items()})
    assert stored.get("bounds_table.didactic") == "computed" and calls == ["bounds_table.didactic"]


def test_encoding_round_trip():
    from rotorlib.optimize import OptimizationResult
    r = OptimizationResult(x=np.array([1.0, 2.0]), fun=float("inf"), x_global=np.array([1.0, np.nan]), fun_global=1.0,
                           nfev_global=3, nfev_local=4, time_s=0.5)
    z = np.array([[1.5 - 2j, complex(np.nan, 1.0)], [0j, complex(-3e-300, np.inf)]])
    back = stored._decode(stored._encode({"r": r, "t": (1, "a"), "w": np.array(["forward", ""], dtype=object), "z": z,
                                          "c": 2 - 1j, "e": np.zeros(0, complex)}))
    assert back["t"] == (1, "a") and back["w"].tolist() == ["forward", ""]
    assert back["z"].dtype == complex and back["z"].shape == (2, 2) and back["c"] == 2 - 1j
    np.testing.assert_array_equal(back["z"].real, z.real)
    np.testing.assert_array_equal(back["z"].imag, z.imag)
    assert back["e"].dtype == complex and back["e"].shape == (0,)
    assert np.isinf(back["r"].fun) and np.isnan(back["r"].x_global[1]) and back["r"].nfev_local == 4
