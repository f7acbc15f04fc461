"""fit_fractional_material against what it did not write: round trips from Table 4, an independent
Eq. (5) recomputation of the rms, the real public DMA data set and its model-free shifts, the
five-parameter model (rotorlib/material_fit.py, rotorlib/pritz.py; notebook 17_your_material)."""
import csv

import numpy as np
import pytest

import rotorlib as rl
from rotorlib.dma import example_path, read_dma_csv
from rotorlib.material_fit import POOR_FIT_RMS, WLF_SHIFT_TOL, fit_fractional_material
from rotorlib.bench.fit import PARAMETERS, dma_like, round_trip
from rotorlib.pritz import PritzMaterial

N_SEEDS = 10   # per material here (20 trials a parameter); the 200-seed figure is measured by rotorlib.bench.fit.coverage

# one xdist worker runs the whole module, so its module fixtures (the four fits of the real data set: several
# seconds) are built once, not once per worker that happens to receive one of their tests
pytestmark = pytest.mark.xdist_group("material_fit")


@pytest.fixture(scope="module")
def trips():
    return {name: [round_trip(name, (0.01, 0.02, 0.03)[s % 3], seed=s) for s in range(N_SEEDS)]
            for name in ("Butylic", "Neoprene")}


def test_round_trip_modulus_within_noise(trips):
    """The fitted G', G'' agree with the true ones within the noise over the data's range (every trial:
    the largest error over the data's points and a denser grid stays inside 2.5 sigma of the noise -- 2.08 at worst
    over the 400 trials of rotorlib.bench.fit.coverage(200);
    the median trial inside 1 sigma), and the rms residual is the noise's standard deviation."""
    ratios = []
    for name, rs in trips.items():
        for r in rs:
            ratios.append(r["max_log10_error"] / r["noise_log10"])
            assert r["max_log10_error"] < 2.5 * r["noise_log10"], (name, r["max_log10_error"], r["noise_log10"])
            assert r["rms_log10"] == pytest.approx(r["noise_log10"], rel=0.2)
    assert np.median(ratios) < 1.0


def test_round_trip_interval_coverage(trips):
    """The true parameters fall inside the reported 95 % intervals in most trials (>= 75 % of 20 here)."""
    for k in PARAMETERS:
        hits = sum(r["inside"][k] for rs in trips.values() for r in rs)
        assert hits >= 0.75 * 2 * N_SEEDS, (k, hits)
    assert all(not r["fit"].warnings for rs in trips.values() for r in rs)


def _eq5(p, f_hz, T_K):
    """Eq. (2)-(5) written out here from the fitted parameters (not through FractionalMaterial)."""
    la = -p["phi1"] * (T_K - p["T0"]) / (T_K - p["T0"] + p["phi2"])
    x = p["b1"] * (1j * 2 * np.pi * f_hz * 10.0 ** la) ** p["beta"]
    return (p["G0"] + p["G1"] * x) / (1 + x)


def test_rms_equals_independent_recomputation():
    true = rl.material_example("Neoprene")
    f, t, gs, gl = dma_like(true, 0.02, seed=5)
    fit = fit_fractional_material(f, t, gs, gl, name="n")
    G = _eq5(fit.parameters, f, t + 273.15)
    r = np.c_[np.log10(G.real / gs), np.log10(G.imag / gl)]
    assert fit.rms_log10 == pytest.approx(np.sqrt(np.mean(r ** 2)), rel=1e-9)
    iso = np.unique(t, return_inverse=True)[1]
    per = [np.sqrt(np.mean(r[iso == k] ** 2)) for k in range(iso.max() + 1)]
    assert np.allclose(fit.isotherms["rms_log10"], per, rtol=1e-9)
    assert isinstance(fit.material, type(rl.load_table4()["Butylic"]))          # one FractionalMaterial type
    assert fit.material.T_valid == (pytest.approx(t.min() + 273.15), pytest.approx(t.max() + 273.15))
    assert fit.material.f_valid == (pytest.approx(0.1), pytest.approx(100.0))


def test_tensile_data_converted_with_poisson():
    true = rl.material_example("Butylic")
    f, t, gs, gl = dma_like(true, 0.01, seed=2)
    nu = 0.45
    a = fit_fractional_material(f, t, gs, gl, T_ref_c=0.0)
    b = fit_fractional_material(f, t, gs * 2 * (1 + nu), gl * 2 * (1 + nu), modulus="tensile", poisson=nu, T_ref_c=0.0)
    for k in PARAMETERS:
        assert b.parameters[k] == pytest.approx(a.parameters[k], rel=1e-5)


@pytest.fixture(scope="module")
def real():
    return read_dma_csv(example_path())


@pytest.fixture(scope="module")
def real_fits(real):
    return {(m, r): fit_fractional_material(real, model=m, temperature_range_c=r, name=f"{m} {r}")
            for m in ("four", "five") for r in (None, (20.0, 100.0))}


def test_real_data_four_parameter_model_fails_and_says_so(real_fits):
    full = real_fits[("four", None)]
    assert full.rms_log10 > POOR_FIT_RMS
    assert any(w.startswith("poor fit") and "model='five'" in w for w in full.warnings)
    assert any("glass transition" in w for w in full.warnings)
    assert real_fits[("four", (20.0, 100.0))].rms_log10 > POOR_FIT_RMS


def test_real_data_five_parameter_model_above_tg(real_fits):
    five = real_fits[("five", (20.0, 100.0))]
    assert five.rms_log10 < 0.03 < real_fits[("four", (20.0, 100.0))].rms_log10
    assert isinstance(five.material, PritzMaterial)
    assert 0 < five.material.stress_order < five.material.beta
    assert not any(w.startswith(("poor fit", "parameter")) for w in five.warnings)


def test_glass_transition_from_the_raw_file(real_fits):
    """Tg = the isotherm of the largest loss modulus at 1 Hz, found here from the file with the csv module."""
    with open(example_path(), encoding="utf-8-sig") as fh:
        rows = [r for r in csv.reader(fh)][2:]
    at1 = [(float(r[2]), float(r[3])) for r in rows if float(r[0]) == 1.0]
    t_peak = max(at1)[1]
    assert real_fits[("four", None)].tg_k - 273.15 == pytest.approx(t_peak, abs=0.5)


def test_model_free_shifts_agree_with_wlf_above_tg(real_fits):
    """Where WLF applies (isotherms at or above Tg), the five-parameter fit's WLF shifts agree with the
    shifts found by overlapping isotherms within WLF_SHIFT_TOL decades (relative to the first such isotherm)."""
    fit = real_fits[("five", (20.0, 100.0))]
    s = fit.shift_factors
    above = s["temperature_k"].to_numpy() >= fit.tg_k
    fitted, data = s["log10_aT_fit"].to_numpy()[above], s["log10_aT_data"].to_numpy()[above]
    dev = np.abs((fitted - fitted[0]) - (data - data[0]))
    assert above.sum() >= 6 and dev.max() < WLF_SHIFT_TOL
    # and the shifts are real: they span several decades (warmer = smaller a_T)
    assert np.all(np.diff(data) < 0) and data[0] - data[-1] > 4.0


def test_same_answer_from_any_seed(real, real_fits):
    a = real_fits[("five", (20.0, 100.0))]          # the default seed, 0
    b = fit_fractional_material(real, model="five", temperature_range_c=(20.0, 100.0), seed=7)
    for k in a.parameters:
        assert b.parameters[k] == pytest.approx(a.parameters[k], rel=1e-5)


def test_pritz_reduces_to_four_parameters_and_continues_analytically():
    m4 = rl.material_example("Butylic")
    m5 = PritzMaterial(**{**m4.__dict__, "name": "p"}, stress_order=m4.beta)
    s = np.array([1.0 + 2.0j, -3.0 + 50.0j, 0.5 - 7.0j, 1e4j])
    assert np.allclose(m5.shear_modulus_laplace(s, 300.0), m4.shear_modulus_laplace(s, 300.0), rtol=1e-12)
    m = PritzMaterial(**{**m4.__dict__, "name": "p"}, stress_order=0.3)
    w = np.logspace(-2, 4, 7)
    assert np.allclose(m.shear_modulus_laplace(1j * w, 290.0), m.shear_modulus(w, 290.0), rtol=1e-13)
    # Cauchy: the integral of G(s) around a closed circle off the cut vanishes (analytic there)
    th = np.linspace(0, 2 * np.pi, 4001)[:-1]
    z = -20.0 + 60.0j + 50.0 * np.exp(1j * th)
    integral = np.sum(m.shear_modulus_laplace(z, 290.0) * 1j * 50.0 * np.exp(1j * th)) * (th[1] - th[0])
    assert abs(integral) < 1e-9 * np.max(np.abs(m.shear_modulus_laplace(z, 290.0))) * 2 * np.pi * 50
    # high frequency: loss factor tends to tan((beta - alpha) pi / 2) (Pritz 2003)
    g = m.shear_modulus(1e40, m.T0)
    assert g.imag / g.real == pytest.approx(np.tan((m.beta - 0.3) * np.pi / 2), rel=1e-3)
    with pytest.raises(ValueError, match="stress_order"):
        PritzMaterial(**{**m4.__dict__, "name": "p"}, stress_order=0.9)


def test_fitted_material_designs_everywhere(real_fits):
    """paper.system, the paper's objective with hybrid_minimize, the band objective and complex_modes
    take a fitted (five-parameter) material."""
    from rotorlib import paper
    from rotorlib.paper import design
    from rotorlib.paper.objective import SupportObjective
    mat = real_fits[("five", (20.0, 100.0))].material
    x = (0.01, 0.01, 10.0)
    sysm = paper.system("didactic", "ve", design=x, material=mat)
    F = SupportObjective("didactic", 298.15, mat)
    resp = rl.response_direct(sysm, F.omega[::50], probe=paper.cases.probe("didactic"))
    assert F(np.array(x)) == pytest.approx(F(np.array(x)))
    assert np.isfinite(resp.amplitude).all()
    B = design.BandObjective(F, band_K=(298.15, 323.15))
    assert np.allclose(B.GA_at([310.0])[0], mat.shear_modulus(F.omega, 310.0) * F.area, rtol=1e-12)
    assert B(np.array(x)) >= F(np.array(x)) * (1 - 1e-9)
    assert paper.system("didactic", "ve", design=x, material=real_fits[("five", (20.0, 100.0))]) is not None
    with pytest.raises(ValueError, match="material"):
        paper.system("didactic", "ve", design=x, material=42)


def test_bad_fit_input():
    f = np.tile([1.0, 10.0, 100.0], 2)
    t = np.repeat([20.0, 30.0], 3)
    g = np.ones(6) * 1e6
    with pytest.raises(ValueError, match="model"):
        fit_fractional_material(f, t, g, 0.1 * g, model="six")
    with pytest.raises(ValueError, match="poisson"):
        fit_fractional_material(f, t, g, 0.1 * g, modulus="tensile", poisson=0.6)
    with pytest.raises(ValueError, match="two isotherms"):
        fit_fractional_material(f, np.full(6, 20.0), g, 0.1 * g)
    with pytest.raises(ValueError, match="loss_pa"):
        fit_fractional_material(f, t, g, 10 * g)
    with pytest.raises(ValueError, match="storage_pa"):
        fit_fractional_material(f, t, g[:5], 0.1 * g)
    with pytest.raises(ValueError, match="storage_pa"):
        fit_fractional_material(f, t, -g, 0.1 * g)


def test_complex_modes_with_a_five_parameter_sheet():
    """Stability works on the five-parameter model's Laplace continuation: with alpha = beta it gives the
    four-parameter eigenvalues, and with alpha < beta the argument-principle count is complete."""
    from rotorlib.units import celsius_to_kelvin, rpm_to_rad_s
    m4 = rl.material_example("Butylic")
    shaft = [rl.ShaftSection(length=0.3, outer_diameter=0.04), rl.ShaftSection(length=0.6, outer_diameter=0.06),
             rl.ShaftSection(length=0.3, outer_diameter=0.04)]
    rotor = rl.Rotor(shaft, [rl.Disc(position=0.45, outer_diameter=0.25, thickness=0.04)], n_elements=6)

    def modes(m):
        sheet = rl.ShearSheet(m, area=0.01, thickness=5e-3, temperature=celsius_to_kelvin(25))
        ve = rl.VESupport(rl.LinearSpring(5e7, cxx=500.0), 1.0, sheet, 5.0, sheet)
        return rl.complex_modes(rl.RotorSystem(rotor, [(0.1, ve), (1.1, ve)]), spin=rpm_to_rad_s(3000), f_max_hz=200)

    a = modes(m4)
    b = modes(PritzMaterial(**{**m4.__dict__, "name": "p"}, stress_order=m4.beta))
    c = modes(PritzMaterial(**{**m4.__dict__, "name": "p"}, stress_order=0.3))
    assert np.allclose(np.sort_complex(a.eigenvalues), np.sort_complex(b.eigenvalues), rtol=1e-8)
    assert c.complete and len(c.eigenvalues) == len(a.eigenvalues)
    assert np.all(c.damping_ratio > 0)


def test_bench_fit_section(real_fits, monkeypatch):
    """The bench's fit section is registered, times both models on the whole real data set and reports them.
    The fits themselves are this module's (the same calls: the whole file, default seed); run_fit's own
    docstring example runs the real fits inside run_fit."""
    from rotorlib import bench
    from rotorlib.bench import fit as bench_fit
    assert "fit" in bench.section_names()
    calls = []

    def fit_again(df, model="four", **kw):
        calls.append((len(df), model, kw))
        return real_fits[(model, None)]
    monkeypatch.setattr(bench_fit, "fit_fractional_material", fit_again)
    r = bench_fit.run_fit(runs=1)
    assert calls == [(210, "four", {}), (210, "five", {})]
    assert r["n_points"] == 210 and r["four_s"] > 0 and r["five_s"] > 0
    assert r["four_rms_log10"] == real_fits[("four", None)].rms_log10
    assert r["five_rms_log10"] == real_fits[("five", None)].rms_log10 < r["four_rms_log10"]
    assert "five-parameter" in bench_fit.format_fit(r)


def test_explorer_takes_a_fitted_material(real_fits):
    """The explorer's state, variant objective and band readout work for a registered (fitted) material; the
    band readout covers the part of 0-50 degC inside the material's validity range."""
    from rotorlib.paper import design, explorer
    mat = real_fits[("five", (20.0, 100.0))].material
    name = explorer.register_material(mat)
    try:
        assert name in explorer.material_names()
        lo, hi = explorer.temperature_range_c(name)
        assert lo == pytest.approx(mat.T_valid[0] - 273.15) and hi == pytest.approx(mat.T_valid[1] - 273.15)
        with pytest.raises(ValueError, match="T"):
            explorer.check_temperature_c(0.0, name)
        st = explorer.explorer_state(10.0, 10.0, 10.0, 60.0, material_name=name)
        peak_um, T_c = explorer.band_peak(st)
        assert lo - 1e-9 <= T_c <= 50.0 and np.isfinite(peak_um)
        F = design.BandObjective(rl.paper.results.objective("didactic").at(None, mat), (mat.T_valid[0], 323.15))
        assert peak_um == pytest.approx(F.worst(np.array([0.01, 0.01, 10.0]))[0] * 1e6, rel=1e-12)
        with pytest.raises(ValueError, match="Table 4 names"):
            explorer.register_material(rl.material_example("Butylic"))
    finally:
        explorer._USER_MATERIALS.pop(name, None)


def test_hybrid_minimize_on_the_paper_objective_with_a_fitted_material(real_fits):
    from rotorlib.paper import results
    mat = real_fits[("four", (20.0, 100.0))].material
    F = results.objective("didactic").at(None, mat)
    r = rl.hybrid_minimize(F, F.bounds, seed=0, batch=F.batch, maxiter=5)
    assert np.isfinite(r.fun) and r.fun == pytest.approx(F(r.x), rel=1e-12)


def test_explorer_ui_menu_offers_the_fitted_material(real_fits):
    from rotorlib.paper import explorer
    mat = real_fits[("four", (20.0, 100.0))].material
    try:
        ui = explorer.explorer("didactic", material=mat)
        ui.canvas.syncing_data_url = False            # as tests/test_widgets.py: an initialised browser view
        assert mat.name in ui.material.options
        ui.set("material", mat.name)
        assert ui.last_error is None, ui.last_traceback
        assert ui.state["material"] == mat.name
        assert (ui.T.min, ui.T.max) == explorer.temperature_range_c(mat.name)
        ui.set("T", "60")
        assert ui.last_error is None and ui.state["T_C"] == pytest.approx(60.0)
    finally:
        explorer._USER_MATERIALS.pop(mat.name, None)
