"""The paper's two cases as built by ``rotorlib.paper`` (Ribeiro, Pereira & Bavastri 2015).

Part 1 -- published/analytic pins: rotor masses computed by hand from Tables 1-2 and 5-6
(the numbers are typed here from the paper, not read from data/), the mesh facts stated in
the paper (8 / 24 quadratic elements, the 0.4 m probe as "node 4" of Fig. 7 and the 0.86 m
probe as node 10 of Fig. 12), supports and unbalances where Sections 5.2-5.3 and Tables 3, 7
put them, the speed grid of data/assumptions.csv, and static weight shares against rigid-body
statics (lever rule).

Part 2 -- ``test_golden_*``: regression values of the current model (computed with this
code, not published; tight tolerances). If a deliberate model change moves them, update
the numbers together with the notebooks' claims.

Notebooks: 03_rotor_model.ipynb, 08_optimization.ipynb, 09_commercial_rotor.ipynb
"""
import numpy as np
import pytest

import rotorlib.paper as paper
from rotorlib.paper import results
from rotorlib.units import GRAVITY, rad_s_to_rpm

RHO = 7850.0  # kg/m^3, Tables 1, 2, 5, 6

# Table 1 / Table 2 (mm)
DIDACTIC_SHAFT = [(1000.0, 50.0)]
DIDACTIC_DISC = [(500.0, 350.0, 30.0)]
# Table 5 / Table 6 (mm); disc bore 190 mm assumed in data/assumptions.csv (the shaft under the discs)
COMMERCIAL_SHAFT = [(170, 80), (310, 100), (115, 160), (1305, 190), (214, 200), (139, 160), (365, 100), (60, 85)]
COMMERCIAL_DISCS = [(982.5, 482.6, 245.0), (1227.5, 482.6, 245.0), (1472.5, 482.6, 245.0), (1717.5, 482.6, 245.0)]
COMMERCIAL_BORE = 190.0
# Tables 3 and 7: (position mm, unbalance g mm, phase deg)
UNBALANCES = {"didactic": [(350, 200, 0), (650, 200, 90)], "commercial": [(860, 313, 0), (1840, 182, 0)]}
SUPPORTS = {"didactic": (0.1, 0.9), "commercial": (0.36, 2.38)}   # m, Sections 5.2 and 5.3


def shaft_pieces(sections):
    """(mass [kg], centroid [m]) of each section, end to end from y = 0."""
    out, y = [], 0.0
    for L, d in sections:
        L, d = L * 1e-3, d * 1e-3
        out.append((RHO * np.pi * d ** 2 / 4 * L, y + L / 2))
        y += L
    return out


def disc_pieces(discs, bore_mm=0.0):
    return [(RHO * np.pi * ((od * 1e-3) ** 2 - (bore_mm * 1e-3) ** 2) / 4 * t * 1e-3, y * 1e-3)
            for y, od, t in discs]


PIECES = {
    "didactic": shaft_pieces(DIDACTIC_SHAFT) + disc_pieces(DIDACTIC_DISC),
    "commercial": shaft_pieces(COMMERCIAL_SHAFT) + disc_pieces(COMMERCIAL_DISCS, COMMERCIAL_BORE),
}


# =============================================================================== Part 1
@pytest.mark.parametrize("case", ["didactic", "commercial"])
def test_rotor_mass_by_hand(case):
    expected = sum(m for m, _ in PIECES[case])
    assert paper.rotor(case).mass == pytest.approx(expected, rel=1e-12)
    # and the consistent mass matrix carries the same mass in a rigid translation
    r = paper.rotor(case)
    e = np.zeros(r.n_dof)
    e[1::4] = 1.0
    assert e @ r.M @ e == pytest.approx(expected, rel=1e-12)


def test_didactic_mass_values():
    """Shaft 15.41 kg + disc 22.66 kg (hand arithmetic: 7850 pi 0.025^2 1.0; 7850 pi 0.175^2 0.03)."""
    (ms, _), (md, _) = PIECES["didactic"]
    assert ms == pytest.approx(15.4134, abs=1e-4) and md == pytest.approx(22.6578, abs=1e-4)


def test_shaft_length_and_sections():
    assert paper.rotor("didactic").length == pytest.approx(1.0)
    assert paper.rotor("commercial").length == pytest.approx(sum(L for L, _ in COMMERCIAL_SHAFT) * 1e-3)
    secs = paper.rotor("commercial").sections
    assert [(round(s.length * 1e3, 6), round(s.outer_diameter * 1e3, 6)) for s in secs] == \
        [(float(L), float(d)) for L, d in COMMERCIAL_SHAFT]


def test_meshes_and_probe_nodes():
    """Fig. 8: 8 elements, probe 0.4 m = element end 4 ('node 4'); Fig. 11: 24 elements,
    probe 0.86 m = node 10 counting every node from 0 (midpoints included)."""
    rd, rc = paper.rotor("didactic"), paper.rotor("commercial")
    assert rd.n_elements == 8 and rc.n_elements == 24
    assert paper.probe("didactic") == pytest.approx(0.4) and paper.probe("commercial") == pytest.approx(0.86)
    assert rd.element_ends[4] == pytest.approx(0.4)
    assert rd.node_at(0.4) == 8                 # 2 nodes per element end -> global node 8
    assert rc.node_at(0.86) == 10
    assert rc.n_nodes == 49
    with pytest.raises(ValueError):
        rd.node_at(0.41)


@pytest.mark.parametrize("case", ["didactic", "commercial"])
def test_supports_and_unbalances_where_the_paper_puts_them(case):
    kind = "roller" if case == "didactic" else "journal"
    s = paper.system(case, kind)
    r = s.rotor
    assert paper.support_positions(case) == pytest.approx(list(SUPPORTS[case]))
    assert [r.nodes[n] for n, _ in s.supports] == pytest.approx(list(SUPPORTS[case]), abs=1e-12)
    assert list(s.support_dofs) == [d for y in SUPPORTS[case] for d in (4 * r.node_at(y), 4 * r.node_at(y) + 1)]
    got = [(ub.position * 1e3, ub.magnitude * 1e6, np.rad2deg(ub.phase)) for ub in s.unbalances]
    assert np.allclose(got, UNBALANCES[case])


@pytest.mark.parametrize("case, top_rpm", [("didactic", 15000.0), ("commercial", 10000.0)])
def test_speed_grid(case, top_rpm):
    """1000 equally spaced speeds, excluding 0, up to the figure range (data/assumptions.csv)."""
    w = paper.speed_grid(case)
    rpm = rad_s_to_rpm(w)
    assert len(w) == 1000 and np.all(w > 0)
    assert rpm[-1] == pytest.approx(top_rpm, rel=1e-12)
    assert np.allclose(np.diff(rpm), top_rpm / 1000, rtol=1e-9)
    assert rpm[0] == pytest.approx(top_rpm / 1000, rel=1e-9)


@pytest.mark.parametrize("case", ["didactic", "commercial"])
def test_weight_shares_sum_to_the_weight_and_obey_the_lever_rule(case):
    kind = "roller" if case == "didactic" else "journal"
    s = paper.system(case, kind)
    shares = s.weight_shares()
    W = sum(m for m, _ in PIECES[case]) * GRAVITY
    assert shares.sum() == pytest.approx(W, rel=1e-9)
    y1, y2 = SUPPORTS[case]
    R2 = GRAVITY * sum(m * (y - y1) for m, y in PIECES[case]) / (y2 - y1)   # moments about support 1
    assert shares[1] == pytest.approx(R2, rel=1e-6)
    if case == "commercial":   # the journal bearings are loaded with exactly these shares
        loads = [sup.springs[0].params["load"] for _, sup in s.supports]
        assert loads == pytest.approx(list(shares), rel=1e-12)
    else:                      # symmetric didactic rotor: equal halves
        assert shares[0] == pytest.approx(shares[1], rel=1e-9)


def test_design_bounds():
    """data/assumptions.csv: h in [1, 20] mm, m in [0.5, 20] kg (didactic); [2, 30] mm, [5, 200] kg."""
    assert np.allclose(paper.design_bounds("didactic"), [(1e-3, 20e-3), (1e-3, 20e-3), (0.5, 20.0)])
    assert np.allclose(paper.design_bounds("commercial"), [(2e-3, 30e-3), (2e-3, 30e-3), (5.0, 200.0)])


# =============================================================================== Part 2
# Golden regression values: computed with this code on the paper grids (not published).
GOLDEN_PEAKS = [  # (case, kind, peak [um], speed [rpm])
    ("didactic", "roller", 1223.9204147, 4035.0),
    ("didactic", "roller_sheet", 31.748492862, 3315.0),
    ("commercial", "journal", 6.0115196658, 2300.0),
    ("commercial", "journal_sensitivity", 4.8730517358, 2320.0),
]


@pytest.mark.parametrize("case, kind, peak_um, rpm", GOLDEN_PEAKS)
def test_golden_peak_response(case, kind, peak_um, rpm):
    a, at = results.peak(results.probe_response(case, kind))
    assert a * 1e6 == pytest.approx(peak_um, rel=1e-7)
    assert at == pytest.approx(rpm, abs=1e-6)


def test_golden_didactic_ve_optimum(didactic_optimum):
    """Paper-style optimum: both sheets at (essentially) the 20 mm bound, m = 15.09 kg,
    11.888 um at 6315 rpm; static sag 6.02 mm with the support's own weight (4.16 mm without it)."""
    o = didactic_optimum
    assert o.fun * 1e6 == pytest.approx(11.887866605, rel=1e-7)
    np.testing.assert_allclose(o.x, [0.0199998483, 0.0199999935, 15.0929113851], rtol=1e-5)
    a, at = results.peak(results.probe_response("didactic", "ve"))
    assert a == pytest.approx(o.fun, rel=1e-9) and at == pytest.approx(6315.0, abs=1e-6)
    s = paper.system("didactic", "ve", design=tuple(o.x))
    assert np.max(s.static_sag()) * 1e3 == pytest.approx(6.0201502, rel=1e-5)


def test_golden_didactic_sag_constrained_optimum():
    o = results.optimum("didactic", sag_limit=1e-3)
    assert o.fun * 1e6 == pytest.approx(19.737705139, rel=1e-6)   # sag with the support's weight (notebook 12)
    assert o.feasible and o.sag_m <= 1e-3


def test_golden_commercial_ve_optimum():
    o = results.optimum("commercial")
    assert o.fun * 1e6 == pytest.approx(0.48261289253, rel=1e-7)
    np.testing.assert_allclose(o.x, [2.0000013964e-03, 2.9294426028e-02, 1.9999994608e+02], rtol=1e-5)


def test_golden_didactic_natural_frequencies():
    """Roller bearings, zero spin: 67.22, 276.30, 397.52 Hz (each a u/w pair)."""
    f = results.natural_frequencies_hz("didactic", "roller")
    np.testing.assert_allclose(f, [67.2234795474] * 2 + [276.2987406114] * 2 + [397.5200155702] * 2, rtol=1e-8)
