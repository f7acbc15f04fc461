"""The declared extension points, used the way a new contributor would (CONTRIBUTING.md, "Adding things"):

* a support element: a subclass of rotorlib.Spring (rotorlib/supports/base.py);
* a shaft element: a subclass of rotorlib.element.ShaftElement passed to Rotor(element=...);
* a paper support kind: @register_kind (rotorlib/paper/kinds.py);
* a figure: @figure (rotorlib/paper/figures/registry.py).

Each toy goes in through the public extension point only, is checked end to end against something
independent (an equivalent built-in object, a closed form), and the registries are cleaned up afterwards.
"""
import numpy as np
import pytest

import rotorlib
from rotorlib import (ChainSupport, Disc, LinearBearing, Rotor, RotorSystem, ShaftSection, Spring, Unbalance,
                      modal_analysis, response_direct)
from rotorlib.element import ShaftElement, TimoshenkoElement


# ====================================================================== a support element
class ToyViscousSpring(Spring):
    """K + i omega C with isotropic constant k [N/m], c [N s/m], written from scratch."""

    viscous = True
    isotropic = True

    def __init__(self, k, c):
        self.K, self.C = k * np.eye(2), c * np.eye(2)

    def dynamic(self, omega, spin=None):
        w = np.atleast_1d(np.asarray(omega, dtype=float))
        return self.K + 1j * w[:, None, None] * self.C

    def static(self):
        return self.K

    def laplace(self, s, spin=None):
        s = np.asarray(s, dtype=complex)
        return self.K + s[..., None, None] * self.C

    def kc(self, spin=None):
        return self.K, self.C


def _rotor():
    return Rotor([ShaftSection(length=1.0, outer_diameter=0.05)],
                 [Disc(position=0.5, outer_diameter=0.2, thickness=0.03)], n_elements=6)


def _systems(k=2e7, c=800.0):
    toy = ChainSupport([ToyViscousSpring(k, c)], (), name="toy bearing")
    ref = LinearBearing(kxx=k, cxx=c)
    ub = [Unbalance(position=0.5, magnitude=1e-4)]
    return (RotorSystem(_rotor(), [(0.1, toy), (0.9, toy)], ub, probes=[0.3]),
            RotorSystem(_rotor(), [(0.1, ref), (0.9, ref)], ub, probes=[0.3]))


def test_a_toy_spring_gives_the_response_of_the_equivalent_linear_bearing():
    toy, ref = _systems()
    omega = np.linspace(10.0, 2000.0, 200)
    a = response_direct(toy, omega, probe=0.3).q
    b = response_direct(ref, omega, probe=0.3).q
    assert np.max(np.abs(a - b)) <= 1e-12 * np.max(np.abs(b))
    ma, mb = modal_analysis(toy, spin=300.0, n_modes=4), modal_analysis(ref, spin=300.0, n_modes=4)
    assert np.allclose(ma.eigenvalues, mb.eigenvalues, rtol=1e-12, atol=0.0)


def test_a_toy_spring_gives_the_exact_complex_modes_of_the_equivalent_linear_bearing():
    toy, ref = _systems()
    a = rotorlib.complex_modes(toy, 300.0, 150.0)
    b = rotorlib.complex_modes(ref, 300.0, 150.0)
    assert a.complete and len(a) == len(b) >= 2
    assert np.allclose(a.eigenvalues, b.eigenvalues, rtol=1e-9, atol=0.0)


class OnlyDynamicAndStatic(Spring):
    def dynamic(self, omega, spin=None):
        return np.broadcast_to(1e7 * np.eye(2), (np.size(omega), 2, 2)).astype(complex)

    def static(self):
        return 1e7 * np.eye(2)


def test_a_spring_with_only_dynamic_and_static_gets_the_documented_defaults():
    sp = OnlyDynamicAndStatic()
    assert sp.viscous is False and sp.isotropic is False
    system = RotorSystem(_rotor(), [(0.1, ChainSupport([sp])), (0.9, ChainSupport([sp]))])
    # not viscous: the modal analysis asks for a trial frequency instead of failing on a missing attribute
    with pytest.raises(ValueError, match=r"trial_omega \[rad/s\] is needed"):
        modal_analysis(system, spin=0.0, n_modes=2)
    m = modal_analysis(system, spin=0.0, n_modes=2, trial_omega=100.0)
    assert np.all(np.isfinite(m.eigenvalues))
    with pytest.raises(TypeError, match=r"OnlyDynamicAndStatic\.kc\(spin\).*not defined"):
        sp.kc(0.0)
    with pytest.raises(ValueError, match=r"scalar\(\) needs an isotropic spring"):
        sp.scalar([1.0])


def test_not_a_spring_is_refused_where_it_is_passed_in():
    class Duck:                      # has the methods but does not derive from Spring
        def dynamic(self, omega, spin=None):
            return np.zeros((np.size(omega), 2, 2))

        def static(self):
            return np.eye(2)

    with pytest.raises(TypeError, match=r"springs\[1\] must be a spring: a rotorlib\.Spring .*derive it from rotorlib\.Spring"):
        ChainSupport([ToyViscousSpring(1e7, 0.0), Duck()], [1.0])
    with pytest.raises(ValueError, match=r"springs\[0\] must be a spring"):
        ChainSupport([2e7])

    class NoStatic(Spring):
        def dynamic(self, omega, spin=None):
            return np.zeros((np.size(omega), 2, 2))

    with pytest.raises(TypeError, match=r"NoStatic must implement static\(\) to be a rotorlib Spring"):
        NoStatic()


def test_every_spring_class_of_rotorlib_is_a_spring():
    from rotorlib.interop.ross import RossBearingSpring
    for cls in (rotorlib.LinearSpring, rotorlib.ShearSheet, rotorlib.LossFactorSpring, rotorlib.JournalSpring,
                RossBearingSpring):
        assert issubclass(cls, Spring), cls
    from rotorlib import supports
    from rotorlib.supports import hysteretic
    assert hysteretic.LossFactorSpring is supports.LossFactorSpring is rotorlib.LossFactorSpring


# ====================================================================== a shaft element
class EulerBernoulli2(ShaftElement):
    """2-node Euler-Bernoulli element (cubic Hermite, consistent mass, no rotary inertia, no
    gyroscopic term), (u, w, theta, psi) per node with theta = w' and psi = -u'."""

    node_fractions = (0.0, 1.0)

    def matrices(self, length, section):
        L, EI, rA = length, section.E * section.inertia, section.density * section.area
        k = EI / L ** 3 * np.array([[12, 6 * L, -12, 6 * L], [6 * L, 4 * L * L, -6 * L, 2 * L * L],
                                    [-12, -6 * L, 12, -6 * L], [6 * L, 2 * L * L, -6 * L, 4 * L * L]])
        m = rA * L / 420 * np.array([[156, 22 * L, 54, -13 * L], [22 * L, 4 * L * L, 13 * L, -3 * L * L],
                                     [54, 13 * L, 156, -22 * L], [-13 * L, -3 * L * L, -22 * L, 4 * L * L]])
        M, K = np.zeros((8, 8)), np.zeros((8, 8))
        w_plane, u_plane = [1, 2, 5, 6], [0, 3, 4, 7]
        T = np.diag([1.0, -1.0, 1.0, -1.0])          # psi = -u'
        for idx, t in ((w_plane, np.eye(4)), (u_plane, T)):
            K[np.ix_(idx, idx)] += t @ k @ t
            M[np.ix_(idx, idx)] += t @ m @ t
        return M, K, np.zeros((8, 8))


def _beam(n_elements=20, element=None):
    sec = ShaftSection(length=1.2, outer_diameter=0.03)
    return sec, Rotor([sec], n_elements=n_elements, element=element)


def _pinned_pinned(n_elements):
    import scipy.linalg as sla
    sec, r = _beam(n_elements, element=EulerBernoulli2())
    held = np.concatenate([r.translation_dofs(0), r.translation_dofs(r.n_nodes - 1)])
    free = np.setdiff1d(np.arange(r.n_dof), held)
    w = np.sqrt(sla.eigh(r.K[np.ix_(free, free)], r.M[np.ix_(free, free)], eigvals_only=True)[:6])
    exact = (np.arange(1, 4) * np.pi / sec.length) ** 2 * np.sqrt(sec.E * sec.inertia / (sec.density * sec.area))
    return r, w, np.repeat(exact, 2)                       # each mode in the u and the w plane


def test_a_toy_element_gives_the_pinned_pinned_beam_frequencies():
    """Euler-Bernoulli pinned-pinned beam: omega_n = (n pi / L)^2 sqrt(E I / (rho A)) (Timoshenko & Gere),
    approached from above at the h^4 rate of the cubic Hermite element."""
    r, w, exact = _pinned_pinned(20)
    assert r.n_nodes == r.n_elements + 1 == 21 and r.n_dof == 84
    err = w / exact - 1.0
    assert np.all(err > 0) and err[0] < 1e-6 and np.max(err) < 1e-4
    _, w10, _ = _pinned_pinned(10)
    ratio = (w10 / exact - 1.0) / err                      # halving h divides the error by ~2^4
    assert np.all((ratio > 14.0) & (ratio < 18.0)), ratio


def test_a_toy_element_works_through_rotor_system_and_modal_analysis():
    sec, r = _beam(element=EulerBernoulli2())
    stiff = LinearBearing(1e12)
    system = RotorSystem(r, [(0.0, stiff), (sec.length, stiff)])
    assert system.rotor.element is r.element
    exact = (np.pi / sec.length) ** 2 * np.sqrt(sec.E * sec.inertia / (sec.density * sec.area))
    f = modal_analysis(system, spin=0.0, n_modes=2).eigenvalues.imag
    assert np.allclose(f, exact, rtol=1e-6)
    refined = system.rotor.with_nodes_at([0.5])           # a refined copy keeps the element
    assert isinstance(refined.element, EulerBernoulli2) and refined.n_nodes == refined.n_elements + 1


def test_the_default_element_is_the_three_node_timoshenko_element():
    _, a = _beam(8)
    _, b = _beam(8, TimoshenkoElement(shear_points=2))
    assert isinstance(a.element, TimoshenkoElement) and a.n_nodes == 2 * a.n_elements + 1
    for X, Y in ((a.M, b.M), (a.K, b.K), (a.G, b.G), (a.nodes, b.nodes)):
        assert np.array_equal(X, Y)


def test_element_layouts_a_rotor_cannot_use_are_refused():
    class FiveDofs(EulerBernoulli2):
        n_dofs_per_node = 5

    class BadFractions(EulerBernoulli2):
        node_fractions = (0.0, 0.7, 0.5, 1.0)

    with pytest.raises(ValueError, match=r"n_dofs_per_node \[-\] must be 4"):
        _beam(element=FiveDofs())
    with pytest.raises(ValueError, match=r"node_fractions \[-\] must increase strictly from 0.0 to 1.0"):
        _beam(element=BadFractions())
    with pytest.raises(ValueError, match=r"element must be a rotorlib.element.ShaftElement"):
        _beam(element="euler")
    with pytest.raises(ValueError, match=r"shear_points applies to the default element only"):
        Rotor([ShaftSection(1.0, 0.05)], n_elements=2, shear_points=3, element=EulerBernoulli2())


def test_node_dofs_agree_with_dof_by_direction():
    r = _rotor()
    for node in range(r.n_nodes):
        assert r.node_dofs(node).tolist() == [r.dof(node, d) for d in ("u", "w", "theta", "psi")]
        assert r.translation_dofs(node).tolist() == [r.dof(node, "u"), r.dof(node, "w")]
    assert r.n_dofs_per_node * r.n_nodes == r.n_dof


# ====================================================================== a paper support kind
@pytest.fixture
def toy_kind():
    from rotorlib.paper import kinds

    @kinds.register_kind("toy_stiff", label="Toy stiff bearing", color="tab:cyan", cases=("didactic",),
                         note=" (a test kind)")
    def _toy(case, design, temperature_K, material):
        return LinearBearing(3e8, cxx=500.0, name="toy stiff bearing")

    yield "toy_stiff"
    kinds.unregister_kind("toy_stiff")


def test_a_toy_kind_builds_its_system_end_to_end(toy_kind):
    from rotorlib.paper import cases, kinds
    assert toy_kind in cases.KINDS and kinds.label(toy_kind) == "Toy stiff bearing"
    s = cases.system("didactic", toy_kind)
    pos = cases.support_positions("didactic")
    ref = RotorSystem(cases.rotor("didactic"), [(p, LinearBearing(3e8, cxx=500.0)) for p in pos],
                      cases.unbalances("didactic"))
    omega = np.array([100.0, 700.0])
    for X, Y in zip(s.composed_matrices(omega), ref.composed_matrices(omega)):
        assert np.array_equal(X, Y)
    with pytest.raises(ValueError, match=r"kind 'toy_stiff' exists for case 'didactic' only \(a test kind\)"):
        cases.system("commercial", toy_kind)
    with pytest.raises(ValueError, match=r"design .* applies to kinds 've' and 'journal_ve' only"):
        cases.system("didactic", toy_kind, design=(0.01, 0.01, 1.0))


def test_the_toy_kind_is_gone_after_unregistering():
    from rotorlib.paper import cases
    assert "toy_stiff" not in cases.KINDS
    with pytest.raises(ValueError, match=r"kind must be one of \('roller', 'roller_sheet', 've'"):
        cases.system("didactic", "toy_stiff")


def test_a_kind_cannot_be_registered_twice():
    from rotorlib.paper import kinds
    with pytest.raises(ValueError, match=r"support kind 've' is already registered"):
        kinds.register_kind("ve", label="x", color="k")


def test_the_paper_kinds_carry_the_labels_and_colours_of_the_plots_palette():
    """plots.common's LABELS / COLORS (the notebooks' palette) and the registry must not drift apart."""
    from rotorlib.paper import kinds
    from rotorlib.plots.common import COLORS, LABELS
    for k in kinds.kinds():
        if k in LABELS:
            assert kinds.label(k) == LABELS[k] and kinds.color(k) == COLORS[k], k


# ====================================================================== a figure
@pytest.fixture
def toy_figure():
    from rotorlib.paper.figures.registry import figure, unregister_figure

    @figure
    def fig99_toy(n=3):
        import matplotlib.pyplot as plt
        fig, ax = plt.subplots()
        ax.plot(np.arange(n), np.arange(n) ** 2)
        ax.set_title("Fig. 99 — toy")
        return fig, ax

    yield "fig99_toy"
    unregister_figure("fig99_toy")


def test_a_toy_figure_is_drawn_by_the_main_job(toy_figure, tmp_path):
    import rotorlib.paper.figures as figures
    from rotorlib.paper import jobs, report
    assert report.FIGURES[-1] == toy_figure and report.FIGURES == sorted(report.FIGURES)
    assert toy_figure in jobs.all_figures() and toy_figure in jobs.other_figures()
    assert callable(getattr(figures, toy_figure))
    name, seconds = jobs.draw(toy_figure, tmp_path, n=5)
    png = tmp_path / f"{toy_figure}.png"
    assert name == toy_figure and seconds >= 0 and png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_the_toy_figure_is_gone_after_unregistering():
    import rotorlib.paper.figures as figures
    from rotorlib.paper import report
    assert "fig99_toy" not in report.FIGURES and not hasattr(figures, "fig99_toy")
    assert report.FIGURES[0] == "fig01_viscoelastic_support" and len(report.FIGURES) == 20


# ====================================================================== the recipes of CONTRIBUTING.md run
def _recipe(title):
    """The first python block under the '### title' heading of CONTRIBUTING.md's extension-points section."""
    from pathlib import Path
    text = (Path(__file__).resolve().parents[1] / "CONTRIBUTING.md").read_text(encoding="utf-8")
    section = text.split("## Adding things: the extension points", 1)[1].split(f"### {title}\n", 1)[1]
    return section.split("```python\n", 1)[1].split("```", 1)[0]


def test_the_support_recipe_runs_and_its_spring_is_consistent():
    ns = {}
    exec(_recipe("A support element (a spring)"), ns)
    mount = ns["mount"]
    sp = mount.springs[0]
    w = np.array([0.0, 100.0, 2000.0])
    assert np.allclose(sp.laplace(1j * w), sp.dynamic(w), rtol=1e-13, atol=0.0)   # s = i Omega
    assert np.allclose(mount.static_stiffness(), 2e6 * np.eye(2))
    system = RotorSystem(_rotor(), [(0.1, mount), (0.9, mount)], [Unbalance(0.5, 1e-4)])
    assert np.all(np.isfinite(response_direct(system, w[1:]).q))


def test_the_kind_recipe_runs():
    from rotorlib.paper import cases, kinds
    try:
        exec(_recipe("A paper support kind"), {})
        s = cases.system("didactic", "stiff")
        assert kinds.label("stiff") == "Stiff bearing" and s.supports[0][1].name == "stiff bearing"
    finally:
        if "stiff" in kinds.kinds():
            kinds.unregister_kind("stiff")
