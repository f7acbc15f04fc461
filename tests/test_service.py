"""Design for service (notebook 12): the sag with the support's own weight, the temperature-band objective,
the robust optimum, the sheet-area variable, infeasible sag limits, the Pareto front, bounds flags and
the sheet strain. Validated against hand formulas, an independent static FE solve, dense temperature
sweeps, direct DOF addition and analytic limits."""
import numpy as np
import pytest

from rotorlib import paper
from rotorlib.viscoelastic import load_table4
from rotorlib.paper import cases, design, results
from rotorlib.paper.objective import AreaObjective, check_area_bounds
from rotorlib.response import response_direct
from rotorlib.supports import LinearSpring, ShearSheet, VESupport
from rotorlib.units import GRAVITY

BUT = load_table4()["Butylic"]


# ---------------------------------------------------------------------------- static sag with own weight
def test_static_deflection_is_the_hand_formula():
    """W / k_b + (W + m_bs g) h1 / (G0 A) + (W + (m_bs + m) g) h2 / (G0 A) (the definition of notebook 12)."""
    kb, mbs, m, A, h1, h2, W = 2e7, 1.3, 7.0, 0.01, 4e-3, 9e-3, 250.0
    s = VESupport(LinearSpring(kb), mbs, ShearSheet(BUT, A, h1), m, ShearSheet(BUT, A, h2))
    g = GRAVITY
    hand = W / kb + (W + mbs * g) * h1 / (BUT.G0 * A) + (W + (mbs + m) * g) * h2 / (BUT.G0 * A)
    assert s.static_deflection(W) == pytest.approx(hand, rel=1e-13)
    np.testing.assert_allclose(s.spring_loads(W), [W, W + mbs * g, W + (mbs + m) * g], rtol=1e-15)
    # g = 0: the old springs-in-series sag, load / k_static
    assert s.static_deflection(W, g=0.0) == pytest.approx(W / s.static_stiffness()[1, 1], rel=1e-13)
    with pytest.raises(ValueError, match=r"load \[N\] must be >= 0"):
        s.static_deflection(-1.0)


@pytest.mark.parametrize("case", cases.CASES)
def test_system_sag_equals_static_fe_solve_of_the_composed_system(case):
    """Independent route: K_c(0) q = rotor weight + the weight of every support mass (DOF addition at
    Omega = 0, rubbery G0); the support node's vertical displacement is the sag. Two supports make
    the rotor statically determinate, so the shares do not depend on the support stiffness."""
    x = results.optimum(case).x
    s = paper.system(case, "ve", design=tuple(x))
    Mc, _, Kc = s.composed_matrices(np.array([0.0]))
    K = np.real(Kc[0])
    f = np.zeros(s.n_composed)
    f[:s.n] = s.rotor.gravity_load()
    for (_, sup), idof in zip(s.supports, s.internal_dofs):
        for j, mj in enumerate(sup.masses):
            f[idof[j, 1]] -= mj * GRAVITY
    q = np.linalg.solve(K, f)
    fe = np.array([-q[4 * node + 1] for node, _ in s.supports])
    np.testing.assert_allclose(s.static_sag(), fe, rtol=1e-9)
    # the objective's closed form gives the larger of the two
    assert results.objective(case).static_sag(x) == pytest.approx(fe.max(), rel=1e-9)


def test_optima_sag_with_weight_matches_the_issue():
    """Notebook 12: with the support's weight the didactic optimum sags about 6 mm (not 4.16 mm), the
    commercial one about 35 mm."""
    d = results.objective("didactic").static_sag(results.optimum("didactic").x)
    c = results.objective("commercial").static_sag(results.optimum("commercial").x)
    assert d * 1e3 == pytest.approx(6.0, abs=0.1) and d * 1e3 == pytest.approx(6.020150, rel=1e-4)
    assert c * 1e3 == pytest.approx(35.0, abs=0.5) and c * 1e3 == pytest.approx(34.82029, rel=1e-4)


def test_sag_now_depends_on_the_tuning_mass():
    f = results.objective("didactic")
    x = np.array([5e-3, 8e-3, 3.0])
    dm = 2.0
    slope = (f.static_sag(x + [0, 0, dm]) - f.static_sag(x)) / dm
    assert slope == pytest.approx(GRAVITY * x[1] / (f.material.G0 * f.area), rel=1e-9)


# ---------------------------------------------------------------------------- temperature band
@pytest.mark.parametrize("band, match", [
    ((300.0, 300.0), r"band_K \[K\] must be \(T_lo, T_hi\) with T_lo < T_hi \(the band is empty\)"),
    ((310.0, 290.0), r"band_K \[K\].*reversed"),
    ((100.0, 300.0), r"band_K \[K\] must lie above T0 - phi2 = 154.00 K"),
    ((240.0, 300.0), r"band_K \[K\] must lie within \[253.15, 353.15\] K.*-20 to 80 degC"),
    ((280.0, 360.0), r"band_K \[K\] must lie within \[253.15, 353.15\] K"),
    ((280.0, float("nan")), r"band_K \[K\] must be finite"),
    ((280.0,), r"band_K \[K\] must be a pair"),
])
def test_bad_bands_are_refused(band, match):
    with pytest.raises(ValueError, match=match):
        design.check_band(band, BUT)
    with pytest.raises(ValueError, match=match):
        design.BandObjective(results.objective("didactic"), band)


def test_band_readout_for_the_explorer():
    """design.band_worst: (worst peak [m], its temperature [K]) of one design; bands as lists work."""
    x = [10e-3, 10e-3, 5.0]
    w, T = design.band_worst("didactic", x)
    F = design.band_objective("didactic")
    assert (w, T) == F.worst(np.array(x)) and 273.15 <= T <= 323.15
    w2, T2 = design.band_worst("didactic", x, "Butylic", [283.15, 303.15])
    assert w2 <= w and 283.15 <= T2 <= 303.15
    with pytest.raises(ValueError, match=r"band_K \[K\].*reversed"):
        design.band_worst("didactic", x, band_K=[303.15, 283.15])
    with pytest.raises(ValueError, match=r"band_K \[K\].*reversed"):
        design.robust_optimum("didactic", band_K=[303.15, 283.15])


def test_band_moduli_are_eq5_at_each_temperature():
    F = design.band_objective("didactic")
    f = F.base
    T = np.array([273.15, 281.7, 323.15])
    ref = np.stack([BUT.shear_modulus(f.omega, t) * f.area for t in T])
    np.testing.assert_allclose(F.GA_at(T), ref, rtol=1e-13)
    np.testing.assert_allclose(F.GA, np.stack([BUT.shear_modulus(f.omega, t) * f.area for t in F.temperatures]),
                               rtol=1e-15)
    # the band sweep at the nominal temperature is the nominal objective
    x = np.array([8e-3, 12e-3, 6.0])
    assert F.sweep(x, [298.15])[0] == pytest.approx(f(x), rel=1e-12)
    assert F.sweep(x, [281.7])[0] == pytest.approx(results.objective("didactic", None, 281.7)(x), rel=1e-12)


@pytest.mark.parametrize("case, material, n_designs", [("didactic", "Butylic", 128), ("commercial", "Butylic", 128),
                                                       ("didactic", "Neoprene", 32)])
def test_band_worst_is_not_missed_against_a_dense_sweep(case, material, n_designs):
    """The coarse grid + exact refinement finds the max of a dense exact sweep: 128 designs per case at 0.2 K,
    25 points per 5 K coarse interval (notebook 12 shows a smaller sample, 32 designs at 0.2 K). The refinement's
    maximum is exact to 1e-9, a missed hump is a miss of 1e-5 and more (the coarse grid's own miss: 7e-5 and
    3e-3 with Butylic): 0.1 K found the same misses at twice the cost. With Neoprene every one of 128 designs has
    its worst case at a band edge (the coarse grid's own value, refined or not), the branch of 99 % of the
    Butylic designs: 32 designs check it for that material."""
    v = design.band_validation(case, material, n_designs=n_designs, n_dense=251, seed=3,
                               extra=[results.optimum(case, material).x])
    assert v["max_rel_miss"] <= 1e-9, v
    assert v["max_rel_miss_coarse"] >= v["max_rel_miss"]


def test_band_objective_limits_and_consistency():
    f = results.objective("didactic")
    F = design.BandObjective(f)
    x = np.array([0.02, 0.02, 15.0])
    X = np.array([[0.02, 5e-3, 1e-3], [0.02, 15e-3, 9e-3], [15.0, 3.0, 19.0]])
    np.testing.assert_allclose(F.batch(X), [F(X[:, p]) for p in range(3)], rtol=1e-14)
    assert F(x) >= f(x) and F(x) >= F.sweep(x, F.temperatures).max()
    # the worst case of the 25 degC optimum is at 0 degC (the sheets stiffen when cold)
    w, T = F.worst(results.optimum("didactic").x)
    assert T == pytest.approx(273.15) and w / results.optimum("didactic").fun > 1.5
    # a band shrunk to a point is the nominal objective
    narrow = design.BandObjective(f, (298.15, 298.15 + 1e-6))
    assert narrow(x) == pytest.approx(f(x), rel=1e-6)
    # no refinement: the max over the coarse grid
    coarse = design.BandObjective(f, refine_steps=0)
    assert coarse(x) == pytest.approx(F.sweep(x, F.temperatures).max(), rel=1e-14)
    with pytest.raises(ValueError, match=r"band_step \[K\] must be > 0"):
        design.BandObjective(f, band_step=0.0)


def test_robust_optimum_trades_nominal_peak_for_the_worst_case():
    """The robust optimum is no worse over the band than the 25 degC optimum, which in turn is no
    worse at 25 degC (each optimiser minimises its own objective)."""
    r = design.robust_summary("didactic", "Butylic")
    assert r["worst_peak_m"] <= r["nominal_design_worst_peak_m"] * (1 + 1e-9)
    assert r["nominal_design_peak_m"] <= r["nominal_peak_m"] * (1 + 1e-9)
    assert r["band_K"] == [273.15, 323.15]
    assert r["worst_peak_m"] * 1e6 == pytest.approx(18.0636, rel=1e-4)


# ---------------------------------------------------------------------------- area variable, infeasible limits
def test_area_variable_is_a_thickness_scaling():
    f = results.objective("didactic")
    f4 = AreaObjective(f)
    x = np.array([6e-3, 9e-3, 4.0])
    assert f4(np.append(x, f.area)) == f(x)
    y = np.array([2 * x[0], 2 * x[1], x[2], 2 * f.area])            # twice the area, twice as thick
    assert f4(y) == pytest.approx(f(x), rel=1e-12)
    assert f4.static_sag(y) == pytest.approx(f.static_sag(x), rel=1e-12)
    # the sag with area A through the chain route
    sup = VESupport(cases.bearing_spring("didactic"), f.shell_mass, ShearSheet(BUT, 0.02, 4e-3), 5.0,
                    ShearSheet(BUT, 0.02, 7e-3))
    W = float(np.max(f.system.weight_shares()))
    assert f4.static_sag([4e-3, 7e-3, 5.0, 0.02]) == pytest.approx(sup.static_deflection(W), rel=1e-12)


@pytest.mark.parametrize("bounds, match", [((-0.01, 0.05), r"area_bounds \[m\^2\] must be > 0"),
                                           ((0.05, 0.01), r"area_bounds \[m\^2\] must be ordered"),
                                           ((0.0, 0.01), r"area_bounds \[m\^2\] must be > 0"),
                                           ((0.01,), r"area_bounds \[m\^2\] must be a pair")])
def test_bad_area_bounds(bounds, match):
    with pytest.raises(ValueError, match=match):
        check_area_bounds(bounds)
    with pytest.raises(ValueError, match=match):
        results.optimum("didactic", area_bounds=bounds)


def test_area_for_sag_reaches_the_limit_exactly():
    A = design.area_for_sag("commercial", 1e-3)
    f = results.objective("commercial")
    x = np.append(f.bounds[:, 0], A)
    assert AreaObjective(f, (0.01, 1.0)).static_sag(x) == pytest.approx(1e-3, rel=1e-12)
    assert A > f.area                                  # 1 mm is out of reach at the assumed area
    with pytest.raises(ValueError, match=r"sag_limit \[m\] must be >"):
        design.area_for_sag("commercial", 1e-7)        # below the bearing's own sag


def test_infeasible_sag_limit_says_so():
    """The commercial Butylic support cannot sag <= 1 mm inside its bounds: the result is flagged,
    with the least sag reachable (the lower corner of the box), never a silent best effort."""
    r = results.optimum("commercial", sag_limit=1e-3)
    f = results.objective("commercial")
    assert r.feasible is False and r.nfev_global == 0
    assert r.least_sag_m == pytest.approx(f.least_sag()[0]) and r.least_sag_m > 1e-3
    np.testing.assert_array_equal(r.x, f.bounds[:, 0])
    assert r.sag_m == r.least_sag_m and r.fun == f(r.x)
    ok = results.optimum("didactic", sag_limit=1e-3)
    assert ok.feasible is True and ok.sag_m <= 1e-3 and ok.least_sag_m < 1e-3


# ---------------------------------------------------------------------------- Pareto front
def test_pareto_front_is_monotone_feasible_and_spans_the_trade_off():
    pf = design.pareto_front("didactic", n_points=6)
    f = results.objective("didactic")
    assert np.all(pf.sag_m <= pf.sag_limit_m * (1 + 1e-12))
    assert np.all(np.diff(pf.peak_m) <= 0)                    # looser sag, never a higher peak
    assert pf.sag_limit_m[0] == pytest.approx(f.least_sag()[0])
    assert pf.peak_m[-1] == pytest.approx(results.optimum("didactic").fun, rel=1e-12)
    # an interior point against the full hybrid optimum with the same limit (notebook 13: two interior points per front)
    full = results.optimum("didactic", sag_limit=float(pf.sag_limit_m[3]))
    assert pf.peak_m[3] == pytest.approx(full.fun, rel=2e-3)
    np.testing.assert_allclose(f.batch(pf.X), pf.peak_m, rtol=1e-14)


# ---------------------------------------------------------------------------- bounds
def test_on_bound_flags():
    b = np.array([[1e-3, 2e-2], [1e-3, 2e-2], [0.5, 20.0]])
    assert design.on_bound([2e-2, 1e-2, 0.5], b) == "h1 max, m min"
    assert design.on_bound([1e-2, 1e-2, 5.0], b) == "-"
    assert design.on_bound(results.optimum("didactic").x, results.objective("didactic").bounds) == "h1 max, h2 max"


class _Quadratic:
    """f = |x - c|^2 with its minimum c outside the box on x0's upper and x1's lower bound."""

    def __init__(self):
        self.c = np.array([3.0, 0.3, 0.5])
        self.bounds = np.array([[0.0, 2.0], [0.5, 1.0], [0.0, 1.0]])

    def __call__(self, x):
        return float(np.sum((np.asarray(x) - self.c) ** 2)) + 1.0

    def batch(self, X):
        return np.sum((X - self.c[:, None]) ** 2, axis=0) + 1.0


def test_bounds_sensitivity_moves_to_the_analytic_optimum():
    q = _Quadratic()
    from rotorlib.optimize import hybrid_minimize
    r = hybrid_minimize(q, q.bounds, seed=1, batch=q.batch)
    rows = design.bounds_sensitivity(q, r)
    assert [row["bound"] for row in rows] == ["h1 max", "h2 min"]
    a, b = rows
    assert a["new_bound"] == 4.0 and a["x_new"][0] == pytest.approx(3.0, abs=1e-4) and a["on_bound_new"] == "h2 min"
    assert b["new_bound"] == 0.25 and b["x_new"][1] == pytest.approx(0.3, abs=1e-4)
    assert a["peak_new_m"] == pytest.approx(1.0 + 0.2 ** 2, rel=1e-6)


# ---------------------------------------------------------------------------- sheet strain
def test_orbit_semi_major_axis():
    assert design.orbit_semi_major(np.array([-1j * 2.0, 2.0])) == pytest.approx(2.0)     # circular whirl
    assert design.orbit_semi_major(np.array([3.0 + 0j, 0.0])) == pytest.approx(3.0)     # straight line
    d = np.array([1.0 + 0j, 0.5j])                                                       # ellipse 1 x 0.5
    t = np.linspace(0, 2 * np.pi, 20001)
    brute = np.max(np.hypot(np.real(d[0] * np.exp(1j * t)), np.real(d[1] * np.exp(1j * t))))
    assert design.orbit_semi_major(d) == pytest.approx(brute, rel=1e-8)


@pytest.mark.parametrize("case", cases.CASES)
def test_sheet_strain_matches_direct_dof_addition(case):
    """GEP + back-substitution against the composed system's internal DOFs solved directly."""
    x = results.optimum(case).x
    st = design.sheet_strain(case, x)
    s = paper.system(case, "ve", design=tuple(x))
    w = cases.speed_grid(case)
    k = sorted({0, 400, int(np.argmax(st["strain"].max(axis=(1, 2))))})
    dofs = np.concatenate([d.ravel() for d in s.internal_dofs])
    q = response_direct(s, w[k], dofs=dofs).q.reshape(len(k), 2, 2, 2)       # speed, support, mass, (x, z)
    ref = np.stack([design.orbit_semi_major(q[:, :, 0] - q[:, :, 1]) / x[0],
                    design.orbit_semi_major(q[:, :, 1]) / x[1]], axis=-1)
    np.testing.assert_allclose(st["strain"][k], ref, rtol=1e-9)
    assert st["limit"] == 1e-3 and st["exceeds"] == (st["max_strain"] > 1e-3)


def test_strain_with_area_scales_with_thickness():
    """Same dynamics (h/A fixed), twice the thickness: half the strain."""
    f = results.objective("didactic")
    x = np.array([6e-3, 9e-3, 4.0])
    a = design.sheet_strain("didactic", x)["strain"]
    b = design.sheet_strain("didactic", [2 * x[0], 2 * x[1], x[2], 2 * f.area])["strain"]
    np.testing.assert_allclose(b, a / 2, rtol=1e-12)


# ---------------------------------------------------------------------------- benchmark plumbing (not timed)
def test_bench_service_structure():
    from rotorlib.paper.bench import service as bench_service
    r = bench_service.run_service(runs=1, calls=2, quick=True)
    for k in ("robust_objective_s", "nominal_objective_s", "robust_optimum_s", "nominal_optimum_s", "pareto_front_s"):
        assert np.isfinite(r[k]) and r[k] > 0, k
    assert r["pareto_points"] == 3 and r["n_temperatures"] == 11 and r["meets_targets"]["robust_optimum"] is None
    assert "robust objective" in bench_service.format_service(r)
