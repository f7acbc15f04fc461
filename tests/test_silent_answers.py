"""Inputs that used to return a result with no error now raise a clear ValueError naming the parameter.

One test per family of the "silent wrong answers": temperatures outside a material's fit, arguments
accepted and ignored, optimiser penalties and NaN objectives, overflowing orbits, degenerate bounds,
corrupt material tables, modes of another system, unbounded work.
"""
import numpy as np
import pytest

import rotorlib as rl
from rotorlib import paper
from rotorlib.viscoelastic import DATA_DIR, FractionalMaterial, load_table4, material_example
from rotorlib.optimize import hybrid_minimize
from rotorlib.orbit import orbit
from rotorlib.paper import design
from rotorlib.units import celsius_to_kelvin, kelvin_to_celsius

BUT = material_example()


def raises(fun, pattern):
    with pytest.raises(ValueError, match=pattern):
        fun()


# ------------------------------------------------------------------ temperatures
@pytest.mark.parametrize("T", [5000.0, 200.0, 360.0])
def test_temperature_outside_the_fit_is_refused_everywhere(T):
    pat = r"T \[K\] must be in \[253.15, 353.15\] K, the validity range of the Butylic fit"
    raises(lambda: BUT.shear_modulus(100.0, T), pat)
    raises(lambda: rl.ShearSheet(BUT, 0.01, 5e-3, T), pat)
    raises(lambda: paper.system("didactic", "ve", design=(5e-3, 5e-3, 5.0), temperature_K=T), pat)
    raises(lambda: paper.results.objective("didactic").at(temperature_K=T), pat)


def test_absolute_zero():
    raises(lambda: celsius_to_kelvin(-300.0), r"t_c \[degC\] must be above absolute zero")
    raises(lambda: kelvin_to_celsius([10.0, -1.0]), r"t_k \[K\] must be above absolute zero")
    assert float(celsius_to_kelvin(-273.0)) == pytest.approx(0.15)
    m = FractionalMaterial("cold", G0=1e6, G1=1e8, b1=1e-3, beta=0.5, phi1=10.0, phi2=400.0, T0=300.0)   # T0 - phi2 < 0
    raises(lambda: m.shear_modulus(10.0, 0.0), r"T \[K\] must be > 0 K \(absolute zero")
    assert np.isfinite(m.shear_modulus(10.0, 1.0))


# ------------------------------------------------------------------ arguments accepted and ignored
def test_paper_system_refuses_arguments_it_would_ignore():
    raises(lambda: paper.system("didactic", "roller", design="garbage"), r"design .* applies to kinds 've' and 'journal_ve' only")
    raises(lambda: paper.system("didactic", "roller", material=BUT), r"material applies to the kinds with viscoelastic sheets")
    raises(lambda: paper.system("didactic", "ve", design=(5e-3, 5e-3, 5.0), material="x"),
           r"material must be a FractionalMaterial")
    raises(lambda: paper.system("didactic", "ve", design=(5e-3, 5e-3, 5.0), temperature_K=[298.0, 300.0]),
           r"temperature_K \[K\] must be a single")
    raises(lambda: paper.system("commercial", "roller_sheet"), r"kind 'roller_sheet' exists for case 'didactic' only")
    raises(lambda: paper.system("didactic", "garbage"), r"kind must be one of")


# ------------------------------------------------------------------ optimiser
def test_optimiser_penalty_and_nan():
    b = [(0.0, 1.0), (0.0, 1.0)]
    raises(lambda: hybrid_minimize(lambda x: float(np.sum(x ** 2)) + 1.0, b, penalty=lambda x: -1.0, maxiter=2, popsize=2),
           r"penalty\(x\) \[-\] must return a value >= 0")
    raises(lambda: hybrid_minimize(lambda x: np.nan, b, maxiter=2, popsize=2), r"fun\(x\) .* must return a number, not NaN")


def test_on_bound_needs_proper_bounds():
    raises(lambda: design.on_bound([1.0, 1.0, 1.0], [(2.0, 1.0), (0.0, 2.0), (0.0, 2.0)]), r"bounds\[0\] .* must be ordered")
    raises(lambda: design.on_bound([1.0, 1.0, 1.0], [(1.0, 1.0), (0.0, 2.0), (0.0, 2.0)]), r"bounds\[0\] .* must be ordered")
    raises(lambda: design.on_bound([1.0, 1.0], [(0.0, 2.0)] * 3), r"x .* must have one value per bound")
    assert design.on_bound([2.0, 1.0, 0.0], [(0.0, 2.0)] * 3) == "h1 max, m min"


# ------------------------------------------------------------------ orbits
def test_orbit_overflow_and_semi_major_shape():
    o = orbit(1e308, 1e308j)                       # used to give an inf axis, a NaN phase, 'linear'
    assert np.isfinite(o.semi_major) and np.isfinite(o.phase) and str(o.whirl) != "linear"
    assert float(o.semi_major) == pytest.approx(1e308, rel=1e-12)
    raises(lambda: orbit(1.5e308, 1.5e308), r"u, w \[m\] must be small enough")
    raises(lambda: design.orbit_semi_major(np.ones(3)), r"d \[m\] must have a last axis of 2")
    d = np.array([1e-5 + 2e-5j, -3e-5j])
    e = np.exp(1j * np.linspace(0, 2 * np.pi, 20001))       # the orbit sampled at 20001 phases, as arrays
    ref = float(np.max(np.hypot(np.real(d[0] * e), np.real(d[1] * e))))
    assert float(design.orbit_semi_major(d)) == pytest.approx(ref, rel=1e-6)    # against sampling the orbit


# ------------------------------------------------------------------ material table
def test_load_table4_corrupt_columns(tmp_path):
    header, *rows = (DATA_DIR / "table4_vem.csv").read_text().splitlines()
    p = tmp_path / "novalid.csv"
    p.write_text("\n".join([",".join(header.split(",")[:-1])] + [",".join(r.split(",")[:-1]) for r in rows]) + "\n")
    raises(lambda: load_table4(p), r"without \['T_valid_max_K'\]")
    p = tmp_path / "dup.csv"
    p.write_text("\n".join([header + ",G0_MPa"] + [r + ",1.0" for r in rows]) + "\n")
    raises(lambda: load_table4(p), r"with the column\(s\) \['G0_MPa'\] twice")
    p = tmp_path / "num.csv"
    p.write_text("\n".join([header, rows[0].replace("Neoprene", "123", 1)]) + "\n")
    t = load_table4(p)
    assert list(t) == ["123"] and type(list(t)[0]) is str and t["123"].name == "123"


# ------------------------------------------------------------------ design helpers
def test_band_objective_inputs():
    raises(lambda: design.band_objective("didactic", ["Butylic"]), r"material_name must be None or one of")
    raises(lambda: design.BandObjective(paper.results.objective("didactic"), band_step=1e-6), r"band_step \[K\] must be >=")
    F = design.band_objective("didactic")
    raises(lambda: F.sweep([0.01, 0.01, 5.0], []), r"T_K \[K\] must hold at least one temperature")
    raises(lambda: design.area_for_sag("commercial", np.array([1e-3, 2e-3])), r"sag_limit \[m\] must be a single")


# ------------------------------------------------------------------ eigen-solvers
def test_energy_balance_refuses_modes_of_another_system():
    a = paper.system("didactic", "ve", design=(5e-3, 5e-3, 5.0))
    b = paper.system("didactic", "ve", design=(1e-2, 2e-3, 9.0))
    m = rl.complex_modes(a, 0.0, 60.0)
    eb = rl.energy_balance(a, m)
    np.testing.assert_allclose(eb["zeta_energy"], m.damping_ratio, rtol=1e-6)
    raises(lambda: rl.energy_balance(b, m), r"modes must be complex_modes of this system")
    raises(lambda: rl.energy_balance(paper.system("didactic", "roller"), m), r"their shapes have")


def test_bounded_work_is_refused_up_front():
    s = rl.rotor_example()
    raises(lambda: rl.complex_modes(s, 0.0, 500.0, zeta_max=1e-5), r"zeta_max \[-\] must be large enough")
    raises(lambda: rl.campbell(s, np.linspace(0, 100, __import__("rotorlib.modal").modal.MAX_SPINS + 1), n_modes=2),
           r"spins \[rad/s\] must hold at most")
