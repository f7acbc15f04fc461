"""Bad input -> ValueError naming the parameter, its unit and the valid range.

Every public constructor and function of rotorlib (rotorlib/__init__.py, rotorlib/paper) is
fed wrong values: non-positive sizes, masses and stiffnesses, NaN / inf, inverted diameters,
Poisson's ratio outside (-1, 0.5), positions off the shaft or between nodes, negative speeds,
zero speed for a journal bearing, temperatures at the WLF singularity, fractional
parameters outside their ranges, unordered bounds, bad design vectors for the paper
objectives. Each case asserts the exact parameter name and unit in the message
(``pytest.raises(ValueError, match=...)``) and that no raw numpy repr leaks into it.
"""
import math
import re
from functools import lru_cache

import numpy as np
import pytest

from rotorlib import (ChainSupport, Disc, FractionalMaterial, JournalBearing, LinearBearing, LinearSpring,
                      LowRankGEP, PrimarySystem, Rotor, RotorSystem, ShaftSection, ShearSheet, SleeveBearing,
                      Unbalance, VESupport, auxiliary_campbell, campbell, crossings, gep_stiffness,
                      hybrid_minimize, load_table4, material_example, modal_analysis, natural_frequencies_fd,
                      response_direct, response_gep_modal, response_modal_dof, support_example, transmissibility)
from rotorlib import paper
from rotorlib.element import cowper_shear_coefficient, disc_matrices, timoshenko_element
from rotorlib.journal import short_bearing
from rotorlib.optimize import check_bounds

NAN, INF = math.nan, math.inf
MAT = material_example("Butylic")
T_MIN = MAT.T0 - MAT.phi2          # WLF singularity of Butylic rubber [K]
BUTYL = dict(name="b", G0=MAT.G0, G1=MAT.G1, b1=MAT.b1, beta=MAT.beta, phi1=MAT.phi1, phi2=MAT.phi2, T0=MAT.T0)
JOURNAL = dict(load=500.0, diameter=0.1, length=0.03, clearance=1e-4, viscosity=0.1)


# ---------------------------------------------------------------------- small models
@lru_cache(maxsize=None)
def small_rotor():
    """0.5 m, 20 mm shaft, one disc at 0.25 m, 4 elements; nodes at 0, .025, .05, .15, .25, .35, .45, .475, .5 m."""
    return Rotor([ShaftSection(0.5, 0.02)], [Disc(0.25, 0.1, 0.02)], n_elements=4, nodes_at=[0.05, 0.45])


@lru_cache(maxsize=None)
def small_system():
    return RotorSystem(small_rotor(), [(0.05, support_example("ve")), (0.45, support_example("roller"))],
                       [Unbalance(0.25, 1e-5)])


@lru_cache(maxsize=None)
def roller_system():
    return RotorSystem(small_rotor(), [(0.05, support_example("roller")), (0.45, support_example("roller"))],
                       [Unbalance(0.25, 1e-5)])


@lru_cache(maxsize=None)
def small_lowrank():
    return LowRankGEP(small_system(), [10.0, 20.0], probe=0.25)


@lru_cache(maxsize=None)
def journal_system():
    return paper.system("commercial", "journal")


@lru_cache(maxsize=None)
def objective(case):
    return paper.didactic_objective() if case == "didactic" else paper.commercial_objective()


def sheet(**kw):
    return ShearSheet(**{**dict(material=MAT, area=0.01, thickness=5e-3), **kw})


def ve(**kw):
    args = dict(bearing=LinearSpring(2e7, cxx=2e3), shell_mass=1.0, sheet1=sheet(), tuning_mass=5.0, sheet2=sheet())
    return VESupport(**{**args, **kw})


def check(fn, pattern):
    with pytest.raises(ValueError, match=pattern) as ei:
        fn()
    msg = str(ei.value)
    assert "np.float64" not in msg and "np.int64" not in msg, msg   # clean numbers in messages
    return msg


# ---------------------------------------------------------------------- per-parameter sweeps
# (factory(**kw), valid kwargs, parameter, unit)
POSITIVE = [
    (ShaftSection, dict(length=0.5, outer_diameter=0.02), "length", "m"),
    (ShaftSection, dict(length=0.5, outer_diameter=0.02), "outer_diameter", "m"),
    (ShaftSection, dict(length=0.5, outer_diameter=0.02), "E", "Pa"),
    (ShaftSection, dict(length=0.5, outer_diameter=0.02), "density", "kg/m^3"),
    (Disc, dict(position=0.25, outer_diameter=0.1, thickness=0.02), "outer_diameter", "m"),
    (Disc, dict(position=0.25, outer_diameter=0.1, thickness=0.02), "thickness", "m"),
    (Disc, dict(position=0.25, outer_diameter=0.1, thickness=0.02), "density", "kg/m^3"),
    (FractionalMaterial, BUTYL, "G0", "Pa"),
    (FractionalMaterial, BUTYL, "G1", "Pa"),
    (FractionalMaterial, BUTYL, "b1", "s^beta"),
    (FractionalMaterial, BUTYL, "phi1", "-"),
    (FractionalMaterial, BUTYL, "phi2", "K"),
    (FractionalMaterial, BUTYL, "T0", "K"),
    (LinearSpring, dict(kxx=1e7), "kxx", "N/m"),
    (LinearSpring, dict(kxx=1e7, kzz=1e7), "kzz", "N/m"),
    (LinearBearing, dict(kxx=1e7), "kxx", "N/m"),
    (sheet, {}, "area", "m^2"),
    (sheet, {}, "thickness", "m"),
    (lambda **kw: SleeveBearing(LinearSpring(1e7), kw["shell_mass"], sheet()), dict(shell_mass=1.0),
     "shell_mass", "kg"),
    (lambda **kw: ChainSupport([LinearSpring(1e7), sheet()], [kw["masses[0]"]]), {"masses[0]": 1.0},
     "masses\\[0\\]", "kg"),
    (ve, {}, "tuning_mass", "kg"),
    (ve, {}, "shell_mass", "kg"),
    (Unbalance, dict(position=0.25, magnitude=1e-5), "magnitude", "kg m"),
    (JournalBearing, JOURNAL, "load", "N"),
    (JournalBearing, JOURNAL, "diameter", "m"),
    (JournalBearing, JOURNAL, "length", "m"),
    (JournalBearing, JOURNAL, "clearance", "m"),
    (JournalBearing, JOURNAL, "viscosity", "Pa s"),
    (lambda **kw: short_bearing(spin=100.0, **kw), JOURNAL, "load", "N"),
    (timoshenko_element, dict(length=0.1, E=2e11, G=8e10, rho=7850, area=3e-4, inertia=7e-9, kappa=0.88),
     "length", "m"),
    *[(timoshenko_element, dict(length=0.1, E=2e11, G=8e10, rho=7850, area=3e-4, inertia=7e-9, kappa=0.88), p, u)
      for p, u in (("E", "Pa"), ("G", "Pa"), ("rho", "kg/m^3"), ("area", "m^2"), ("inertia", "m^4"),
                   ("kappa", "-"))],
    (disc_matrices, dict(mass=1.0, Id=1e-3, Ip=2e-3), "mass", "kg"),
    (lambda **kw: gep_stiffness(1e7, 1e6, 1e6, kw["m_bs"], 5.0, np.array([10.0])), dict(m_bs=1.0), "m_bs", "kg"),
    (lambda **kw: gep_stiffness(1e7, 1e6, 1e6, 1.0, kw["m"], np.array([10.0])), dict(m=1.0), "m", "kg"),
    (lambda **kw: objective("didactic").sag_penalty(kw["limit"]), dict(limit=1e-3), "limit", "m"),
    (lambda **kw: natural_frequencies_fd(small_system(), 0.0, kw["max_frequency"]), dict(max_frequency=1e3),
     "max_frequency", "rad/s"),
    (lambda **kw: response_gep_modal(small_system(), [10.0], max_frequency=kw["max_frequency"]),
     dict(max_frequency=1e3), "max_frequency", "rad/s"),
]


def _pid(spec):
    f, _, p, _ = spec
    return f"{getattr(f, '__name__', 'f')}-{p.replace(chr(92), '')}"


@pytest.mark.parametrize("spec", POSITIVE, ids=_pid)
@pytest.mark.parametrize("value", [0.0, -1.0, NAN, INF, -INF])
def test_positive_parameters(spec, value):
    factory, kw, param, unit = spec
    name = param.replace("\\", "")
    expect = "must be finite" if not math.isfinite(value) else "must be > 0"
    check(lambda: factory(**{**kw, name: value}), rf"^{param} \[{re.escape(unit)}\] {expect}")


NONNEGATIVE = [
    (ShaftSection, dict(length=0.5, outer_diameter=0.02), "inner_diameter", "m"),
    (Disc, dict(position=0.25, outer_diameter=0.1, thickness=0.02), "inner_diameter", "m"),
    (LinearSpring, dict(kxx=1e7), "cxx", "N s/m"),
    (LinearSpring, dict(kxx=1e7, cxx=1.0), "czz", "N s/m"),
    (disc_matrices, dict(mass=1.0, Id=1e-3, Ip=2e-3), "Id", "kg m^2"),
    (disc_matrices, dict(mass=1.0, Id=1e-3, Ip=2e-3), "Ip", "kg m^2"),
    (lambda **kw: small_rotor().gravity_load(kw["g"]), dict(g=9.81), "g", "m/s^2"),
    (lambda **kw: roller_system().weight_shares(kw["g"]), dict(g=9.81), "g", "m/s^2"),
    (lambda **kw: modal_analysis(roller_system(), min_frequency=kw["mf"]), dict(mf=1e-3), "min_frequency",
     "rad/s"),
]


@pytest.mark.parametrize("spec", NONNEGATIVE, ids=_pid)
@pytest.mark.parametrize("value", [-1e-9, -1.0, NAN, INF])
def test_nonnegative_parameters(spec, value):
    factory, kw, param, unit = spec
    key = {"min_frequency": "mf"}.get(param, param)
    expect = "must be finite" if not math.isfinite(value) else "must be >= 0"
    check(lambda: factory(**{**kw, key: value}), rf"^{param} \[{re.escape(unit)}\] {expect}")


FINITE = [
    (LinearSpring, dict(kxx=1e7), "kxz", "N/m"),
    (LinearSpring, dict(kxx=1e7), "kzx", "N/m"),
    (LinearSpring, dict(kxx=1e7), "cxz", "N s/m"),
    (LinearSpring, dict(kxx=1e7), "czx", "N s/m"),
    (Disc, dict(position=0.25, outer_diameter=0.1, thickness=0.02), "position", "m"),
    (Unbalance, dict(position=0.25, magnitude=1e-5), "position", "m"),
    (Unbalance, dict(position=0.25, magnitude=1e-5), "phase", "rad"),
]


@pytest.mark.parametrize("spec", FINITE, ids=_pid)
@pytest.mark.parametrize("value", [NAN, INF, -INF])
def test_finite_parameters(spec, value):
    factory, kw, param, unit = spec
    check(lambda: factory(**{**kw, param: value}), rf"^{param} \[{re.escape(unit)}\] must be finite")


@pytest.mark.parametrize("value", [-1.0, -2.0, 0.5, 0.7, NAN])
def test_poisson_range(value):
    pat = r"poisson \[-\] must be (in \(-1\.0, 0\.5\)|finite)"
    check(lambda: ShaftSection(0.5, 0.02, poisson=value), pat)
    check(lambda: cowper_shear_coefficient(value), pat)


@pytest.mark.parametrize("value", [0.0, -0.1, 1.5, NAN])
def test_fractional_order_range(value):
    check(lambda: FractionalMaterial(**{**BUTYL, "beta": value}), r"beta \[-\] must be (in \(0\.0, 1\.0\]|finite)")


@pytest.mark.parametrize("G1", [MAT.G0, 0.5 * MAT.G0])
def test_glassy_modulus_above_rubbery(G1):
    check(lambda: FractionalMaterial(**{**BUTYL, "G1": G1}), r"G1 \[Pa\] must be > G0")


@pytest.mark.parametrize("string", ["0.5", True, None])
def test_strings_and_bools_are_not_numbers(string):
    check(lambda: ShaftSection(string, 0.02), r"length \[m\] must be a real number")
    check(lambda: LinearSpring(string), r"kxx \[N/m\] must be a real number")


# ---------------------------------------------------------------------- speeds
SPEED_FUNCTIONS = {
    "response_direct": lambda w: response_direct(small_system(), w),
    "response_modal_dof": lambda w: response_modal_dof(small_system(), w),
    "response_gep_modal": lambda w: response_gep_modal(small_system(), w),
    "LowRankGEP": lambda w: LowRankGEP(small_system(), w),
    "unbalance_force": lambda w: small_system().unbalance_force(w),
    "applied_force_magnitude": lambda w: small_system().applied_force_magnitude(w),
    "k_eq_matrix": lambda w: small_system().k_eq_matrix(w),
    "composed_matrices": lambda w: small_system().composed_matrices(w),
    "dynamic_stiffness": lambda w: support_example("ve").dynamic_stiffness(w),
    "k_eq_eq10": lambda w: support_example("ve").k_eq_eq10(w),
    "internal_motion": lambda w: support_example("ve").internal_motion(w, np.ones((np.size(w), 2))),
    "frame_force": lambda w: support_example("ve").frame_force(w, np.ones((np.size(w), 2))),
    "LinearSpring.dynamic": lambda w: LinearSpring(1e7, cxx=1.0).dynamic(w),
    "ShearSheet.dynamic": lambda w: sheet().dynamic(w),
    "shear_modulus": lambda w: MAT.shear_modulus(w, 298.15),
    "loss_factor": lambda w: MAT.loss_factor(w, 298.15),
    "gep_stiffness": lambda w: gep_stiffness(1e7, 1e6, 1e6, 1.0, 5.0, np.asarray(w)),
    "SupportObjective(omega)": lambda w: paper.SupportObjective("didactic", omega=w),
}


@pytest.mark.parametrize("fn", list(SPEED_FUNCTIONS), ids=str)
@pytest.mark.parametrize("omega", [[-1.0], [10.0, -1e-9], [NAN], [10.0, INF]])
def test_speeds(fn, omega):
    expect = "must be finite" if not np.all(np.isfinite(omega)) else "must be >= 0|must be > 0"
    check(lambda: SPEED_FUNCTIONS[fn](np.array(omega)), rf"^omega \[rad/s\] ({expect})")


@pytest.mark.parametrize("fn,name", [
    (lambda v: modal_analysis(roller_system(), spin=v), "spin"),
    (lambda v: modal_analysis(small_system(), spin=10.0, trial_omega=v), "trial_omega"),
    (lambda v: campbell(roller_system(), [10.0, v]), "spins"),
    (lambda v: auxiliary_campbell(small_system(), 0.0, [10.0, v]), "trial_omegas"),
    (lambda v: support_example("ve").dynamic_stiffness([10.0], spin=v), "spin"),
])
@pytest.mark.parametrize("value", [-1.0, NAN])
def test_spin_speeds(fn, name, value):
    check(lambda: fn(value), rf"^{name} \[rad/s\] must be")


def test_zero_excitation_rejected_where_it_divides():
    check(lambda: transmissibility(small_system(), [0.0, 10.0], np.zeros((2, 36))), r"omega \[rad/s\] must be > 0")
    check(lambda: auxiliary_campbell(small_system(), 0.0, [0.0, 10.0]), r"trial_omegas \[rad/s\] must be > 0")
    check(lambda: paper.SupportObjective("didactic", omega=[0.0, 10.0]), r"omega \[rad/s\] must be > 0")


def test_speed_shapes():
    check(lambda: modal_analysis(roller_system(), spin=[1.0, 2.0]), r"spin \[rad/s\] must be a single speed")
    check(lambda: support_example("ve").dynamic_stiffness([1.0, 2.0, 3.0], spin=[1.0, 2.0]),
          r"spin \[rad/s\] must be a scalar or have omega's shape")
    check(lambda: response_direct(small_system(), np.ones((2, 2))), r"omega \[rad/s\] must be a scalar or 1-D")


# ---------------------------------------------------------------------- journal bearing at zero speed
ZERO_SPIN = r"^spin \[rad/s\] must be > 0"


def test_journal_zero_speed():
    sysj = journal_system()
    check(lambda: short_bearing(spin=0.0, **JOURNAL), ZERO_SPIN)
    check(lambda: response_direct(sysj, [0.0, 10.0]), ZERO_SPIN)
    check(lambda: response_gep_modal(sysj, [0.0, 10.0]), ZERO_SPIN)
    check(lambda: LowRankGEP(sysj, [0.0, 10.0]).response(), ZERO_SPIN)
    check(lambda: modal_analysis(sysj), ZERO_SPIN)                       # default spin 0
    check(lambda: modal_analysis(sysj, spin=0.0, trial_omega=10.0), ZERO_SPIN)
    check(lambda: sysj.supports[0][1].kc(0.0), ZERO_SPIN)
    check(lambda: sysj.static_sag(), ZERO_SPIN)                          # no static stiffness
    check(lambda: sysj.supports[0][1].dynamic_stiffness([10.0], spin=0.0), ZERO_SPIN)


def test_journal_messages_follow_checks_style():
    assert check(lambda: short_bearing(spin=100.0, **{**JOURNAL, "load": 0}), "load") == "load [N] must be > 0; got 0.0"
    assert check(lambda: short_bearing(spin=0, **JOURNAL), "spin") == \
        "spin [rad/s] must be > 0 (a journal bearing has no film at zero speed); got 0.0"
    check(lambda: JournalBearing(**{**JOURNAL, "clearance": 0.05}), r"^clearance \[m\] must be > 0 and smaller than")


# ---------------------------------------------------------------------- temperature (WLF singularity)
@pytest.mark.parametrize("T", [T_MIN, T_MIN - 1.0, 0.0, -300.0])
def test_temperature_at_or_below_wlf_singularity(T):
    pat = r"T \[K\] must be > T0 - phi2 = 154\.00 K"
    check(lambda: MAT.shear_modulus(10.0, T), pat)
    check(lambda: MAT.shift_factor(T), pat)
    check(lambda: MAT.loss_factor(10.0, T), pat)
    check(lambda: sheet(temperature=T), pat)
    check(lambda: paper.system("didactic", "ve", design=(5e-3, 5e-3, 5.0), temperature_K=T),
          r"(T|temperature_K) \[K\] must be")
    check(lambda: paper.didactic_objective(temperature_K=T), pat)
    check(lambda: objective("didactic").at(temperature_K=T), pat)


def test_temperature_not_finite_or_not_scalar():
    check(lambda: MAT.shear_modulus(10.0, NAN), r"T \[K\] must be finite")
    check(lambda: MAT.shear_modulus(10.0, [300.0, 310.0]), r"T \[K\] must be a single temperature")
    check(lambda: paper.didactic_objective(temperature_K=NAN), r"temperature_K \[K\] must be finite")
    check(lambda: paper.system("didactic", "roller", temperature_K=INF), r"temperature_K \[K\] must be finite")


# ---------------------------------------------------------------------- geometry, mesh and positions
def test_inner_diameter_not_below_outer():
    for inner in (0.02, 0.03):
        check(lambda: ShaftSection(0.5, 0.02, inner_diameter=inner), r"inner_diameter \[m\] must be < outer_diameter")
        check(lambda: Disc(0.25, 0.02, 0.01, inner_diameter=inner), r"inner_diameter \[m\] of the disc must be <")
    check(lambda: cowper_shear_coefficient(0.3, 1.0), r"inner_ratio \[-\] must be in \[0\.0, 1\.0\)")


MESH_CASES = {
    "no sections": (lambda: Rotor([], n_elements=2), r"sections must hold at least one ShaftSection"),
    "not a section": (lambda: Rotor([0.5], n_elements=2), r"sections must be ShaftSection objects"),
    "not a disc": (lambda: Rotor([ShaftSection(0.5, 0.02)], [0.25], n_elements=2), r"discs must be Disc objects"),
    "disc off shaft": (lambda: Rotor([ShaftSection(0.5, 0.02)], [Disc(0.7, 0.1, 0.02)], n_elements=2),
                       r"disc position \[m\] must be on the shaft, in \[0, 0\.5\]; got 0\.7"),
    "disc before shaft": (lambda: Rotor([ShaftSection(0.5, 0.02)], [Disc(-0.1, 0.1, 0.02)], n_elements=2),
                          r"disc position \[m\] must be on the shaft"),
    "disc between nodes": (lambda: Rotor([ShaftSection(0.5, 0.02)], [Disc(0.1, 0.1, 0.02)], element_ends=[0, 0.5]),
                           r"disc position \[m\] must be at a node of the mesh .*got 0\.1"),
    "nodes_at off shaft": (lambda: Rotor([ShaftSection(0.5, 0.02)], n_elements=2, nodes_at=[0.6]),
                           r"nodes_at \[m\] must be on the shaft"),
    "nodes_at nan": (lambda: Rotor([ShaftSection(0.5, 0.02)], n_elements=2, nodes_at=[NAN]),
                     r"nodes_at \[m\] must be finite"),
    "n_elements 0": (lambda: Rotor([ShaftSection(0.5, 0.02)], n_elements=0),
                     r"n_elements \[-\] must be an integer in \[1, 500\]"),
    "n_elements huge": (lambda: Rotor([ShaftSection(0.5, 0.02)], n_elements=1e20),
                        r"n_elements \[-\] must be an integer in \[1, 500\]; got 100000000000000000000"),
    "element_ends too many": (lambda: Rotor([ShaftSection(0.5, 0.02)], element_ends=np.linspace(0, 0.5, 600)),
                              r"element_ends \[m\] must define at most 500 elements"),
    "forced nodes too close": (lambda: Rotor([ShaftSection(0.5, 0.02)], n_elements=4, nodes_at=[0.2, 0.2 + 1e-8]),
                               r"element_ends \[m\] must give elements at least 1e-06 m long"),
    "nodes_at string": (lambda: Rotor([ShaftSection(0.5, 0.02)], n_elements=2, nodes_at="0.2"),
                        r"nodes_at \[m\] must be a position or a sequence"),
    "nodes_at 2-D": (lambda: Rotor([ShaftSection(0.5, 0.02)], n_elements=2, nodes_at=[[0.1, 0.2]]),
                     r"nodes_at \[m\] must be a position or a 1-D sequence"),
    "sections not a sequence": (lambda: Rotor(ShaftSection(0.5, 0.02), n_elements=2),
                                r"sections must be a sequence of ShaftSection objects"),
    "with_nodes_at off shaft": (lambda: small_rotor().with_nodes_at([0.1, 0.9]), r"positions\[1\] \[m\] must be on the shaft"),
    "dof direction list": (lambda: small_rotor().dof(0, ["u"]), r"direction must be 'u', 'w', 'theta', 'psi' or 0\.\.3"),
    "n_elements fractional": (lambda: Rotor([ShaftSection(0.5, 0.02)], n_elements=2.5),
                              r"n_elements \[-\] must be an integer"),
    "n_elements nan": (lambda: Rotor([ShaftSection(0.5, 0.02)], n_elements=NAN), r"n_elements \[-\] must be an integer"),
    "n_elements below forced": (lambda: Rotor([ShaftSection(0.5, 0.02)], n_elements=1, nodes_at=[0.2]),
                                r"n_elements \[-\] must be >= 2"),
    "element_ends decreasing": (lambda: Rotor([ShaftSection(0.5, 0.02)], element_ends=[0, 0.3, 0.2, 0.5]),
                                r"element_ends \[m\] must be a strictly increasing"),
    "element_ends short": (lambda: Rotor([ShaftSection(0.5, 0.02)], element_ends=[0, 0.4]),
                           r"element_ends \[m\] must run from 0 to the shaft length"),
    "element_ends nan": (lambda: Rotor([ShaftSection(0.5, 0.02)], element_ends=[0, NAN, 0.5]),
                         r"element_ends \[m\] must be finite"),
    "mesh twice": (lambda: Rotor([ShaftSection(0.5, 0.02)], element_ends=[0, 0.5], n_elements=2),
                   r"give element_ends or n_elements, not both"),
    "no mesh": (lambda: Rotor([ShaftSection(0.5, 0.02)]), r"give element_ends \[m\] or n_elements \[-\]"),
    "shear points": (lambda: Rotor([ShaftSection(0.5, 0.02)], n_elements=2, shear_points=4),
                     r"shear_points \[-\] must be 1, 2 or 3"),
    "element shear points": (lambda: timoshenko_element(0.1, 2e11, 8e10, 7850, 3e-4, 7e-9, 0.88, shear_points=0),
                             r"shear_points \[-\] must be 1, 2 or 3"),
    "node_at off shaft": (lambda: small_rotor().node_at(0.6), r"position \[m\] must be on the shaft"),
    "dof node": (lambda: small_rotor().dof(9, "u"), r"node \[-\] must be an integer in \[0, 8\]; got 9"),
    "dof direction": (lambda: small_rotor().dof(0, "z"), r"direction must be 'u', 'w', 'theta', 'psi' or 0\.\.3"),
    "node_at between nodes": (lambda: small_rotor().node_at(0.11),
                              r"position \[m\] must be at a node of the mesh \(nearest node 3 at 0\.15 m.*got 0\.11"),
}


@pytest.mark.parametrize("case", list(MESH_CASES), ids=str)
def test_mesh_and_positions(case):
    fn, pattern = MESH_CASES[case]
    check(fn, pattern)


SYSTEM_CASES = {
    "rotor type": (lambda: RotorSystem("rotor", []), r"rotor must be a Rotor"),
    "support type": (lambda: RotorSystem(small_rotor(), [(0.05, LinearSpring(1e7))]),
                     r"supports must be \(position, ChainSupport\) pairs"),
    "support not a pair": (lambda: RotorSystem(small_rotor(), [support_example("roller")]),
                           r"supports must be \(position \[m\], ChainSupport\) pairs"),
    "support off shaft": (lambda: RotorSystem(small_rotor(), [(0.6, support_example("roller"))]),
                          r"support position \[m\] must be on the shaft, in \[0, 0\.5\]"),
    "support between nodes": (lambda: RotorSystem(small_rotor(), [(0.11, support_example("roller"))], add_nodes=False),
                              r"support position \[m\] must be at a node of the mesh .*got 0\.11"),
    "support position array": (lambda: RotorSystem(small_rotor(), [([0.05, 0.45], support_example("roller"))]),
                               r"support position \[m\] must be a single number"),
    "supports not a sequence": (lambda: RotorSystem(small_rotor(), support_example("roller")),
                                r"supports must be a sequence of \(position \[m\], ChainSupport\) pairs"),
    "add_nodes type": (lambda: RotorSystem(small_rotor(), [], add_nodes="yes"), r"add_nodes must be True or False"),
    "probes off shaft": (lambda: RotorSystem(small_rotor(), [], probes=[0.7]), r"probe position \[m\] must be on the shaft"),
    "two supports one node": (lambda: RotorSystem(small_rotor(), [(0.05, support_example("roller")),
                                                                  (0.05, support_example("roller"))]),
                              r"two supports on the same node"),
    "unbalance off shaft": (lambda: RotorSystem(small_rotor(), [], [Unbalance(-0.1, 1e-5)]),
                            r"unbalance position \[m\] must be on the shaft"),
    "unbalance between nodes": (lambda: RotorSystem(small_rotor(), [], [Unbalance(0.2, 1e-5)], add_nodes=False),
                                r"unbalance position \[m\] must be at a node of the mesh .*got 0\.2"),
    "unbalance not in a list": (lambda: RotorSystem(small_rotor(), [], Unbalance(0.25, 1e-5)),
                                r"unbalances must be a sequence of Unbalance objects"),
    "unbalance type": (lambda: RotorSystem(small_rotor(), [], [(0.25, 1e-5)]), r"unbalances must be Unbalance objects"),
    "probe between nodes": (lambda: response_direct(small_system(), [10.0], probe=0.3),
                            r"probe position \[m\] must be at a node of the mesh .*got 0\.3"),
    "probe off shaft": (lambda: response_direct(small_system(), [10.0], probe=2.0),
                        r"probe position \[m\] must be on the shaft"),
    "probe nan": (lambda: response_gep_modal(small_system(), [10.0], probe=NAN), r"probe position \[m\] must be finite"),
    "LowRankGEP probe": (lambda: LowRankGEP(small_system(), [10.0], probe=0.3),
                         r"probe position \[m\] must be at a node of the mesh .*got 0\.3"),
    "probe_dofs": (lambda: small_system().probe_dofs(0.3), r"probe position \[m\] must be at a node of the mesh .*got 0\.3"),
    "objective probe-free case": (lambda: paper.SupportObjective("foo"), r"case must be one of"),
}


@pytest.mark.parametrize("case", list(SYSTEM_CASES), ids=str)
def test_system_and_placement(case):
    fn, pattern = SYSTEM_CASES[case]
    check(fn, pattern)


# ---------------------------------------------------------------------- supports
SUPPORT_CASES = {
    "sheet material": (lambda: ShearSheet("Butylic", 0.01, 5e-3), r"material must be a FractionalMaterial"),
    "chain spring": (lambda: ChainSupport([1e7]), r"springs\[0\] must be a spring"),
    "chain count": (lambda: ChainSupport([LinearSpring(1e7)], [1.0]), r"a chain with 1 masses needs 2 springs"),
    "VE sheet": (lambda: ve(sheet2=5e-3), r"sheet2 must be a spring"),
    "eq10 anisotropic": (lambda: ve(bearing=LinearSpring(1e7, 2e7)).k_eq_eq10([10.0]), r"needs isotropic springs"),
    "kc of VE": (lambda: support_example("ve").kc(10.0), r"kc\(\) needs a viscous support"),
    "q_node shape": (lambda: support_example("ve").internal_motion([1.0, 2.0], np.ones(3)),
                     r"q_node \[m\] must hold \(u, w\) at each of the 2 frequencies"),
    "q_node nan": (lambda: support_example("ve").frame_force([1.0], [NAN, 0.0]), r"q_node \[m\] must be finite"),
    "gep kb nan": (lambda: gep_stiffness(NAN, 1e6, 1e6, 1.0, 5.0, np.array([10.0])), r"kb \[N/m\] must be finite"),
    "gep k2 inf": (lambda: gep_stiffness(1e7, 1e6, INF, 1.0, 5.0, np.array([10.0])), r"k2 \[N/m\] must be finite"),
    "gep omega": (lambda: gep_stiffness(1e7, 1e6, 1e6, 1.0, 5.0, np.array([-10.0])), r"omega \[rad/s\] must be >= 0"),
    # kb + k1 - w^2 m_bs - k1^2 / (k1 + k2 - w^2 m) = 1 + 3 - 3 - 9 / 9 = 0 exactly
    "gep exact resonance": (lambda: gep_stiffness(1.0, 3.0, 7.0, 3.0, 1.0, np.array([1.0])),
                            r"k_eq \[N/m\] must be finite: an undamped internal resonance"),
    "scalar anisotropic": (lambda: LinearSpring(1e7, 2e7).scalar(np.array([10.0])), r"scalar\(\) needs an isotropic"),
    "scalar omega": (lambda: LinearSpring(1e7).scalar(np.array([-10.0])), r"omega \[rad/s\] must be >= 0"),
    "support_example": (lambda: support_example("foo"), r"kind must be 'roller', 'sleeve' or 've'"),
    "material_example": (lambda: material_example("Rubber"), r"name must be one of the Table 4 materials"),
    "journal clearance": (lambda: short_bearing(spin=100.0, **{**JOURNAL, "clearance": 0.06}),
                          r"clearance \[m\] must be > 0 and smaller than the journal radius diameter/2 = 0\.05 m"),
    "journal spin type": (lambda: short_bearing(spin="fast", **JOURNAL), r"spin \[rad/s\] must be a real number"),
    "journal spin nan": (lambda: short_bearing(spin=[10.0, NAN], **JOURNAL),
                         r"spin \[rad/s\] must be finite \(no NaN or inf\); got nan at index 1"),
    "journal spin empty": (lambda: short_bearing(spin=[], **JOURNAL), r"spin \[rad/s\] must hold at least one value"),
    "journal unrepresentable": (lambda: short_bearing(spin=1e-300, **JOURNAL),
                                r"must be in \(1e-150, 1e150\); got .* \(spin 1e-300 rad/s"),
}


@pytest.mark.parametrize("case", list(SUPPORT_CASES), ids=str)
def test_supports(case):
    fn, pattern = SUPPORT_CASES[case]
    check(fn, pattern)


# ---------------------------------------------------------------------- response and modal routes
ANALYSIS_CASES = {
    "system type direct": (lambda: response_direct("sys", [10.0]), r"system must be a RotorSystem"),
    "system type modal dof": (lambda: response_modal_dof(None, [10.0]), r"system must be a RotorSystem"),
    "system type gep": (lambda: response_gep_modal(small_rotor(), [10.0]), r"system must be a RotorSystem"),
    "system type lowrank": (lambda: LowRankGEP(small_rotor(), [10.0]), r"system must be a RotorSystem"),
    "system type modal": (lambda: modal_analysis(small_rotor()), r"system must be a RotorSystem"),
    "system type transmissibility": (lambda: transmissibility(None, [10.0], np.zeros((1, 4))),
                                     r"system must be a RotorSystem"),
    "dofs negative": (lambda: response_direct(small_system(), [10.0], dofs=[-1]),
                      r"dofs \[-\] must be a 1-D list of integer DOF indices in \[0, 39\]"),
    "dofs fractional": (lambda: response_direct(small_system(), [10.0], dofs=[1.5]), r"dofs \[-\] must be"),
    "dofs too large": (lambda: response_direct(small_system(), [10.0], dofs=[40]), r"dofs \[-\] .* in \[0, 39\]"),
    "dofs internal on gep": (lambda: response_gep_modal(small_system(), [10.0], dofs=[37]),
                             r"dofs \[-\] .* in \[0, 35\]"),
    "dofs nan": (lambda: LowRankGEP(small_system(), [10.0], dofs=[NAN]), r"dofs \[-\] must be finite"),
    "n_modes 0": (lambda: response_gep_modal(small_system(), [10.0], n_modes=0),
                  r"n_modes \[-\] must be an integer in \[1, 36\]"),
    "n_modes too many": (lambda: response_gep_modal(small_system(), [10.0], n_modes=37), r"n_modes \[-\] .* \[1, 36\]"),
    "n_modes fractional": (lambda: response_gep_modal(small_system(), [10.0], n_modes=2.5), r"n_modes \[-\] must be an integer"),
    "max_frequency keeps none": (lambda: response_gep_modal(small_system(), [10.0], max_frequency=1e-3),
                                 r"max_frequency \[rad/s\] keeps no mode"),
    "primary type": (lambda: response_gep_modal(small_system(), [10.0], primary="p"), r"primary must be a PrimarySystem"),
    "primary other system": (lambda: response_gep_modal(small_system(), [10.0],
                                                        primary=PrimarySystem(paper.system("didactic", "roller"))),
                             r"primary must be a PrimarySystem built on the same rotor"),
    "reference zero": (lambda: PrimarySystem(small_system(), 0.0),
                       r"reference_stiffness \[N/m\] must be finite with a positive real part"),
    "reference negative": (lambda: LowRankGEP(small_system(), [10.0], reference_stiffness=-1e7 + 1j),
                           r"reference_stiffness \[N/m\]"),
    "reference string": (lambda: PrimarySystem(small_system(), "stiff"), r"reference_stiffness \[N/m\] must be a complex"),
    "reference nan": (lambda: response_gep_modal(small_system(), [10.0], reference_stiffness=complex(NAN, 0)),
                      r"reference_stiffness \[N/m\]"),
    "free-free GEP": (lambda: response_gep_modal(RotorSystem(small_rotor(), [], [Unbalance(0.25, 1e-5)]), [10.0]),
                      r"system must have at least one support"),
    "free-free LowRankGEP": (lambda: LowRankGEP(RotorSystem(small_rotor(), [], [Unbalance(0.25, 1e-5)]), [10.0]),
                             r"system must have at least one support"),
    "isotropic k nan": (lambda: small_lowrank().solve_isotropic(np.full((2, 2), NAN + 0j)), r"k \[N/m\] must be finite"),
    "isotropic k shape": (lambda: small_lowrank().solve_isotropic(np.ones((3, 2))),
                          r"k \[N/m\] must have shape \(n_speeds, n_supports\) = \(2, 2\)"),
    "peak k shape": (lambda: small_lowrank().peak_isotropic(np.ones(2)), r"k \[N/m\] must have shape"),
    "blocks shape": (lambda: small_lowrank().solve_blocks(np.ones((2, 1, 2, 2))), r"S \[N/m\] must have shape"),
    "blocks nan": (lambda: small_lowrank().solve_blocks(np.full((2, 2, 2, 2), NAN)), r"S \[N/m\] must be finite"),
    "lowrank other unbalance": (lambda: small_lowrank().response(RotorSystem(
        small_rotor(), [(0.05, support_example("ve")), (0.45, support_example("roller"))], [Unbalance(0.25, 2e-5)])),
        r"system must share the rotor, support nodes and unbalances"),
    "lowrank other nodes": (lambda: small_lowrank().response(RotorSystem(
        small_rotor(), [(0.0, support_example("ve")), (0.45, support_example("roller"))], [Unbalance(0.25, 1e-5)])),
        r"system must share the rotor, support nodes and unbalances"),
    "transmissibility direction": (lambda: transmissibility(small_system(), [10.0], np.zeros((1, 36)), "y"),
                                   r"direction must be 'x' or 'z'"),
    "transmissibility shape": (lambda: transmissibility(small_system(), [10.0], np.zeros((1, 3))),
                               r"q_rotor \[m\] must have shape \(1, 36\) \(all rotor DOFs\) or \(1, 4\)"),
    "transmissibility nan": (lambda: transmissibility(small_system(), [10.0], np.full((1, 4), NAN)),
                             r"q_rotor \[m\] must be finite"),
    "trial_omega needed": (lambda: modal_analysis(small_system(), 10.0), r"trial_omega \[rad/s\] is needed"),
    "modal n_modes": (lambda: modal_analysis(roller_system(), n_modes=0), r"n_modes \[-\] must be an integer >= 1"),
    "campbell n_modes": (lambda: campbell(roller_system(), [1.0], n_modes=-1), r"n_modes \[-\] must be an integer >= 1"),
    "aux n_modes": (lambda: auxiliary_campbell(small_system(), 0.0, [10.0], n_modes=1.5),
                    r"n_modes \[-\] must be an integer"),
    "crossings shape": (lambda: crossings([10.0, 20.0], np.zeros((3, 2))), r"aux \[rad/s\] must have shape \(n_trial, n_modes\)"),
    "crossings trial": (lambda: crossings([-10.0, 20.0], np.zeros((2, 2))), r"trial_omegas \[rad/s\] must be > 0"),
    "fd n_trial": (lambda: natural_frequencies_fd(small_system(), 0.0, 1e3, n_trial=1), r"n_trial \[-\] must be an integer >= 2"),
    "fd n_modes": (lambda: natural_frequencies_fd(small_system(), 0.0, 1e3, n_modes=0), r"n_modes \[-\] must be an integer >= 1"),
}


@pytest.mark.parametrize("case", list(ANALYSIS_CASES), ids=str)
def test_analyses(case):
    fn, pattern = ANALYSIS_CASES[case]
    check(fn, pattern)


# ---------------------------------------------------------------------- optimisation
OPT_CASES = {
    "unordered": (lambda: hybrid_minimize(lambda x: 0.0, [(0.0, 1.0), (2.0, 1.0)]),
                  r"bounds\[1\] \[SI units of x\[1\]\] must be ordered, low < high; got \(2\.0, 1\.0\)"),
    "empty interval": (lambda: check_bounds([(1.0, 1.0)]), r"bounds\[0\] \[SI units of x\[0\]\] must be ordered"),
    "nan bound": (lambda: hybrid_minimize(lambda x: 0.0, [(0.0, NAN)]), r"bounds \[SI units of x\] must be finite"),
    "inf bound": (lambda: check_bounds([(-INF, 1.0)]), r"bounds \[SI units of x\] must be finite"),
    "bounds shape": (lambda: check_bounds([0.0, 1.0]), r"bounds \[SI units of x\] must be a sequence of \(low, high\)"),
    "no bounds": (lambda: check_bounds(np.zeros((0, 2))), r"bounds \[SI units of x\] must be a sequence"),
    "fun not callable": (lambda: hybrid_minimize(1.0, [(0.0, 1.0)]), r"fun must be callable"),
    "batch not callable": (lambda: hybrid_minimize(lambda x: 0.0, [(0.0, 1.0)], batch=1.0), r"batch must be callable"),
    "penalty not callable": (lambda: hybrid_minimize(lambda x: 0.0, [(0.0, 1.0)], penalty=1.0),
                             r"penalty must be callable"),
    "popsize": (lambda: hybrid_minimize(lambda x: 0.0, [(0.0, 1.0)], popsize=0),
                r"popsize \[-\] must be an integer in \[1, 1000\]"),
    "maxiter": (lambda: hybrid_minimize(lambda x: 0.0, [(0.0, 1.0)], maxiter=2.5), r"maxiter \[-\] must be an integer"),
    "tol": (lambda: hybrid_minimize(lambda x: 0.0, [(0.0, 1.0)], tol=-1.0), r"tol \[-\] must be >= 0"),
    "local_xatol": (lambda: hybrid_minimize(lambda x: 0.0, [(0.0, 1.0)], local_xatol=NAN), r"local_xatol \[-\] must be finite"),
    "local_maxfev": (lambda: hybrid_minimize(lambda x: 0.0, [(0.0, 1.0)], local_maxfev=0),
                     r"local_maxfev \[-\] must be an integer in \[1, 100000\]"),
    "nan objective": (lambda: hybrid_minimize(lambda x: NAN, [(0.0, 1.0)], maxiter=2),
                      r"fun\(x\) \[objective units\] must return a number, not NaN .* got NaN at x = "),
}


@pytest.mark.parametrize("case", list(OPT_CASES), ids=str)
def test_optimisation(case):
    fn, pattern = OPT_CASES[case]
    check(fn, pattern)


def test_paper_design_bounds_are_ordered():
    for case in paper.cases.CASES:
        b = check_bounds(paper.design_bounds(case))
        assert np.all(b[:, 0] > 0)


# ---------------------------------------------------------------------- the paper's cases and objectives
PAPER_CASES = {
    "rotor case": (lambda: paper.rotor("big"), r"case must be one of \('didactic', 'commercial'\)"),
    "system case": (lambda: paper.system("big", "roller"), r"case must be one of"),
    "system kind": (lambda: paper.system("didactic", "magnetic"),
                    r"kind must be one of \('roller', 'roller_sheet', 've', 'journal'"),
    "system no design": (lambda: paper.system("didactic", "ve"), r"design \(h1 \[m\], h2 \[m\], m \[kg\]\) is needed"),
    "system design length": (lambda: paper.system("didactic", "ve", design=(5e-3, 5e-3)),
                             r"design must be \(h1 \[m\], h2 \[m\], m \[kg\]\), shape \(3,\)"),
    "system design nan": (lambda: paper.system("didactic", "ve", design=(NAN, 5e-3, 5.0)),
                          r"design \[m, m, kg\] must be finite"),
    "system design h2": (lambda: paper.system("didactic", "ve", design=(5e-3, 0.0, 5.0)),
                         r"design: h2 \[m\] must be > 0"),
    "system design m": (lambda: paper.system("commercial", "ve", design=(5e-3, 5e-3, -1.0)),
                        r"design: m \[kg\] must be > 0"),
    "system material": (lambda: paper.system("didactic", "roller_sheet", material="Butylic"),
                        r"material must be a FractionalMaterial"),
    "speed_grid": (lambda: paper.speed_grid("big"), r"case must be one of"),
    "probe": (lambda: paper.probe("big"), r"case must be one of"),
    "support_positions": (lambda: paper.support_positions("big"), r"case must be one of"),
    "design_bounds": (lambda: paper.design_bounds("big"), r"case must be one of"),
    "unbalances": (lambda: paper.unbalances("big"), r"case must be one of"),
    "assumption case": (lambda: paper.assumption("big", "probe_position"), r"case must be one of"),
    "assumption item": (lambda: paper.assumption("didactic", "probe"), r"item must be one of the 'didactic' assumptions"),
    "ve_support h1": (lambda: paper.ve_support("didactic", 0.0, 5e-3, 5.0), r"thickness \[m\] must be > 0"),
    "ve_support m": (lambda: paper.ve_support("didactic", 5e-3, 5e-3, NAN), r"tuning_mass \[kg\] must be finite"),
    "objective material": (lambda: paper.didactic_objective(material="Butylic"), r"material must be a FractionalMaterial"),
    "objective case": (lambda: paper.SupportObjective("big"), r"case must be one of"),
    "objective transmissibility direction": (lambda: objective("didactic").transmissibility(GOOD, direction="y"),
                                             r"direction must be 'x' or 'z'"),
    "objective at material": (lambda: objective("didactic").at(material=3), r"material must be a FractionalMaterial"),
}


@pytest.mark.parametrize("case", list(PAPER_CASES), ids=str)
def test_paper(case):
    fn, pattern = PAPER_CASES[case]
    check(fn, pattern)


DESIGN_METHODS = {
    "call": lambda f, x: f(x),
    "batch": lambda f, x: f.batch(np.stack([[5e-3, 5e-3, 5.0], x], axis=1)),
    "response": lambda f, x: f.response(x),
    "k_eq": lambda f, x: f.k_eq(x),
    "static_sag": lambda f, x: f.static_sag(x),
    "sag_penalty": lambda f, x: f.sag_penalty(1e-3)(x),
    "support": lambda f, x: f.support(x),
    "transmissibility": lambda f, x: f.transmissibility(x),
}
GOOD = np.array([5e-3, 5e-3, 5.0])


@pytest.mark.parametrize("case", ["didactic", "commercial"])
@pytest.mark.parametrize("method", list(DESIGN_METHODS), ids=str)
@pytest.mark.parametrize("entry,name,unit", [(0, "h1", "m"), (1, "h2", "m"), (2, "m", "kg")])
@pytest.mark.parametrize("value", [NAN, INF, -INF, 0.0, -1e-3])
def test_objective_design_vector(case, method, entry, name, unit, value):
    """The design vector given to the paper objectives: NaN, inf and non-positive entries."""
    x = GOOD.copy()
    x[entry] = value
    expect = "must be finite" if not math.isfinite(value) else "must be > 0"
    msg = check(lambda: DESIGN_METHODS[method](objective(case), x), rf"^x: {name} \[{unit}\] {expect}")
    assert f"got {value!r}" in msg


@pytest.mark.parametrize("x,pattern", [
    (1.0, r"x must be \(h1 \[m\], h2 \[m\], m \[kg\]\), shape \(3,\) or \(3, P\); got shape \(\)"),
    ([5e-3, 5e-3], r"x must be \(h1 \[m\], h2 \[m\], m \[kg\]\), shape \(3,\) or \(3, P\); got shape \(2,\)"),
    (np.ones((3, 2, 2)), r"x must be .* got shape \(3, 2, 2\)"),
    (["5e-3", "5e-3", "5"], r"x must be real numbers \(h1 \[m\], h2 \[m\], m \[kg\]\)"),
    ([5e-3, None, 5.0], r"x must be real numbers"),
    ([5e-3, 5e-3, 5.0 + 1j], r"x must be real numbers"),
])
@pytest.mark.parametrize("case", ["didactic", "commercial"])
def test_objective_design_shape(case, x, pattern):
    f = objective(case)
    check(lambda: f(x), pattern)
    check(lambda: f.batch(x), pattern)


def test_objective_batch_reports_the_bad_member():
    X = np.tile(GOOD[:, None], (1, 5))
    X[1, 3] = NAN
    msg = check(lambda: objective("didactic").batch(X), r"^x: h2 \[m\] must be finite")
    assert msg.endswith("got nan")


# ---------------------------------------------------------------------- the reported silent-answer cases, one by one
ISSUE_CASES = {
    # complex where real is meant: a numpy complex stiffness used to lose its imaginary part (ComplexWarning)
    "complex stiffness": (lambda: LinearSpring(np.complex128(1e7 + 1e5j)), r"^kxx \[N/m\] must be real"),
    "complex length": (lambda: ShaftSection(0.5 + 0.1j, 0.02), r"^length \[m\] must be real"),
    "complex speed": (lambda: response_direct(small_system(), [10.0 + 1j]), r"^omega \[rad/s\] must be real"),
    # arrays where scalars are meant
    "two lengths": (lambda: ShaftSection([0.5, 0.6], 0.02), r"^length \[m\] must be a single number"),
    "two unbalances": (lambda: Unbalance(0.25, [1e-5, 2e-5]), r"^magnitude \[kg m\] must be a single number"),
    "two stiffnesses": (lambda: LinearSpring([1e7, 2e7]), r"^kxx \[N/m\] must be a single number"),
    "two masses": (lambda: ve(tuning_mass=[1.0, 2.0]), r"^tuning_mass \[kg\] must be a single number"),
    "two min_frequency": (lambda: modal_analysis(roller_system(), min_frequency=[1.0, 2.0]),
                          r"^min_frequency \[rad/s\] must be a single number"),
    # overflow
    "speed 1e160": (lambda: response_direct(small_system(), [1e160]), r"^omega \[rad/s\] must be <= 10000000\.0"),
    "sheet 1e-300 m": (lambda: sheet(thickness=1e-300), r"^thickness \[m\] must be in \[1e-09, 1000\.0\]"),
    "design 1e-300 m": (lambda: objective("didactic")([1e-300, 5e-3, 5.0]), r"^x: h1 \[m\] must be in \[1e-09, 1000\.0\]"),
    "huge stiffness": (lambda: LinearSpring(1e300), r"^kxx \[N/m\] must be in \(0, 1e\+15\]|^kxx \[N/m\] must be"),
    "tiny positive speed": (lambda: transmissibility(small_system(), [1e-300], np.zeros((1, 4))),
                            r"^omega \[rad/s\] must be >= 1e-06"),
    # empty and unsorted grids
    "empty speeds": (lambda: response_direct(small_system(), []), r"^omega \[rad/s\] must hold at least one value"),
    "empty spins": (lambda: campbell(roller_system(), []), r"^spins \[rad/s\] must hold at least one value"),
    "unsorted trial grid": (lambda: crossings([300.0, 100.0, 200.0], np.zeros((3, 2))),
                            r"^trial_omegas \[rad/s\] must be strictly increasing; got 300\.0 then 100\.0 at index 1"),
    "duplicated trial point": (lambda: crossings([100.0, 200.0, 200.0], np.zeros((3, 2))),
                               r"^trial_omegas \[rad/s\] must be strictly increasing"),
    # wrong shapes
    "(3, 1) design": (lambda: objective("didactic")(np.full((3, 1), 5e-3)),
                      r"^x must be one design \(h1 \[m\], h2 \[m\], m \[kg\]\) of shape \(3,\); got shape \(3, 1\)"),
    "1-D batch": (lambda: objective("didactic").batch(GOOD),
                  r"^x must be a population \(h1 \[m\], h2 \[m\], m \[kg\]\) of shape \(3, P\); got shape \(3,\)"),
    "empty batch": (lambda: objective("didactic").batch(np.zeros((3, 0))), r"^x must hold at least one design"),
    # no unbalance: the transmissibility's denominator is zero
    "transmissibility without unbalance": (
        lambda: transmissibility(RotorSystem(small_rotor(), [(0.05, support_example("roller"))]), [10.0],
                                 np.zeros((1, 2))), r"transmissibility needs an unbalance load"),
    "transmissibility cancelling unbalances": (
        lambda: transmissibility(RotorSystem(small_rotor(), [(0.05, support_example("roller"))],
                                             [Unbalance(0.25, 1e-5), Unbalance(0.25, 1e-5, math.pi)]), [10.0],
                                 np.zeros((1, 2))), r"transmissibility needs a net unbalance"),
    # absurd sizes (n_elements=1e20 used to hang)
    "n_elements 1e20": (lambda: Rotor([ShaftSection(0.5, 0.02)], n_elements=1e20),
                        r"^n_elements \[-\] must be an integer in \[1, 500\]"),
    "n_modes 1e20": (lambda: campbell(roller_system(), [0.0], n_modes=1e20), r"^n_modes \[-\] must be an integer <= 1000000"),
    "popsize 1e9": (lambda: hybrid_minimize(lambda x: 0.0, [(0.0, 1.0)], popsize=1e9), r"^popsize \[-\] must be an integer in"),
    # the optimiser's user functions
    "objective returns text": (lambda: hybrid_minimize(lambda x: "small", [(0.0, 1.0)], maxiter=2),
                               r"^fun\(x\) \[objective units\] must return a real number"),
    "unbounded interval": (lambda: check_bounds([(-1e308, 1e308)]), r"^bounds\[0\] .* must span a finite interval"),
}


@pytest.mark.parametrize("case", list(ISSUE_CASES), ids=str)
def test_issue_cases(case):
    fn, pattern = ISSUE_CASES[case]
    check(fn, pattern)


def _table(tmp_path, name, lines):
    p = tmp_path / name
    p.write_text("\n".join(lines) + "\n")
    return p


def test_load_table4_refuses_a_corrupt_csv(tmp_path):
    from rotorlib.viscoelastic import DATA_DIR
    header, *rows = (DATA_DIR / "table4_vem.csv").read_text().splitlines()
    check(lambda: load_table4(_table(tmp_path, "dup.csv", [header, rows[0], rows[1], rows[1]])),
          r"^path must be a CSV file with one row per material; got .*dup\.csv' with material 'Butylic' twice")
    check(lambda: load_table4(_table(tmp_path, "head.csv", [header])),
          r"^path must be a CSV file with at least one data row; got .*head\.csv' \(header only\)")
    check(lambda: load_table4(tmp_path / "missing.csv"), r"^path must be an existing CSV file; got .*missing\.csv'")
    check(lambda: load_table4(tmp_path), r"^path must be an existing CSV file")
    check(lambda: load_table4(_table(tmp_path, "cols.csv", ["material,G0_MPa", "x,1"])),
          r"^path must be a CSV file with the columns .* without \['G1_MPa'")
    check(lambda: load_table4(_table(tmp_path, "nan.csv", [header, rows[0].replace("5.32", "nan")])),
          r"^path must be a CSV file with finite numbers in column 'G0_MPa'; got nan in data row 1")
    check(lambda: load_table4(_table(tmp_path, "neg.csv", [header, rows[0].replace("5.32", "-5.32")])),
          r"^path must be a CSV file of valid materials \(row 'Neoprene': G0 \[Pa\] must be > 0")
    check(lambda: load_table4(3.0), r"^path must be a path to a CSV file; got float")
    assert sorted(load_table4(_table(tmp_path, "ok.csv", [header, *rows]))) == ["Butylic", "Neoprene"]


def test_batch_memory_is_bounded_by_chunking():
    """4000 designs on the 1000-speed grid: unchunked, the (P, 2, nf) complex temporaries need ~0.6 GB (576 MB by
    tracemalloc with BATCH_CHUNK out of the way; 1.4 GB for 1e4 designs), chunked ~40 MB (37 MB, as for 1e4 designs:
    the peak is one chunk's), so the 200 MB limit fails an unchunked batch by a factor of ~3 and passes a chunked one
    by ~5."""
    import tracemalloc

    from rotorlib.paper import objective as objective_module
    f = objective("didactic")
    rng = np.random.default_rng(0)
    b = np.array(paper.design_bounds("didactic"))
    X = b[:, :1] + (b[:, 1:] - b[:, :1]) * rng.random((3, 4000))
    f.batch(X[:, :10])                                     # warm up (imports, caches)
    tracemalloc.start()
    v = f.batch(X)
    peak = tracemalloc.get_traced_memory()[1]
    tracemalloc.stop()
    assert v.shape == (4000,) and np.isfinite(v).all()
    assert peak < 200e6, f"peak {peak / 1e6:.0f} MB"
    chunk = objective_module.BATCH_CHUNK
    np.testing.assert_allclose(v[:chunk + 5], np.concatenate([f.batch(X[:, :chunk]), f.batch(X[:, chunk:chunk + 5])]),
                               rtol=1e-12)
    np.testing.assert_allclose(v[[0, 2345, 3999]], [f(X[:, i]) for i in (0, 2345, 3999)], rtol=1e-12)
