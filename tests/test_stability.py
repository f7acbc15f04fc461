"""rotorlib.stability.complex_modes: exact complex modes, validated against routes we did not write.

* beta = 1: the fractional sheet is a standard linear solid, linearised exactly by internal
  variables; the state-space eigenvalues of that augmented linear system (numpy/LAPACK) are the
  reference (<= 1e-8 relative), for the didactic VE support at 0 and 6000 rpm;
* frequency-independent supports (roller, journal bearing): equal to modal_analysis;
* undamped frequency-dependent support: the frequencies are the auxiliary-Campbell crossings
  (the scan of natural_frequencies_fd, each frequency a root of w_i(W) = W) and zeta = 0;
* energy: sign(zeta) = sign(net energy flowing into the supports per cycle), from q^H T(s) q = 0;
* perturbation (hypothesis): a small change of a support parameter moves every eigenvalue a
  little, and none appears or vanishes away from the region's edges;
* the continuation s -> i Omega of every spring equals its dynamic stiffness; bad input.
"""
import doctest
import warnings

import numpy as np
import pytest
import scipy.linalg as sla
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.optimize import linear_sum_assignment

import rotorlib
import rotorlib.paper as paper
from rotorlib import (ChainSupport, ComplexModes, FractionalMaterial, JournalBearing, LinearSpring, RotorSystem,
                      ShearSheet, Spring, complex_modes, energy_balance, material_example, modal_analysis,
                      stability)
from rotorlib.modal import auxiliary_campbell, crossings
from rotorlib.units import RPM

OPT = (0.020, 0.020, 15.09)          #: the paper-style didactic optimum (h1 [m], h2 [m], m [kg])
ZETA = 0.5
T_ZETA = ZETA / np.sqrt(1 - ZETA ** 2)


def in_region(lam, f_max, f_min=1.0, zeta_max=ZETA):
    t = zeta_max / np.sqrt(1 - zeta_max ** 2)
    lam = np.asarray(lam)
    sel = lam[(lam.imag >= 2 * np.pi * f_min) & (lam.imag <= 2 * np.pi * f_max) & (np.abs(lam.real) <= t * lam.imag)]
    return sel[np.argsort(sel.imag)]


def rel(a, b):
    return float(np.max(np.abs(np.asarray(a) - np.asarray(b)) / np.abs(np.asarray(b))))


@pytest.fixture(scope="module")
def ve_opt():
    return paper.system("didactic", "ve", design=OPT)


def whirling_journal():
    """The commercial rotor on the workbook's first assumed plain bearings (D 100 mm, L 50 mm,
    c 75 um, ISO VG 32 at 50 degC: oil whip from ~4300 rpm), pinned here so that a recalibrated
    default bearing does not change these tests."""
    base = paper.system("commercial", "journal")
    sups = [(base.rotor.nodes[node], JournalBearing(sup.springs[0].params["load"], 0.100, 0.050, 75e-6, 0.0208))
            for node, sup in base.supports]
    return RotorSystem(base.rotor, sups, base.unbalances)


def journal_in_ve(design=(0.010, 0.010, 50.0)):
    """Commercial rotor: journal film -> shell -> sheet -> tuning mass -> sheet -> frame."""
    sj, sv = paper.system("commercial", "journal"), paper.system("commercial", "ve", design=design)
    sups = [(sj.rotor.nodes[node], ChainSupport([j.springs[0], v.springs[1], v.springs[2]], list(v.masses),
                                                name="journal in VE support"))
            for (node, j), (_, v) in zip(sj.supports, sv.supports)]
    return RotorSystem(sj.rotor, sups, sj.unbalances)


# ====================================================================== the continuation to complex s
def test_material_laplace_continues_eq5():
    mat = material_example("Butylic")
    w = np.geomspace(1.0, 1e5, 30)
    for T in (260.0, 298.15, 340.0):
        g = mat.shear_modulus(w, T)
        assert np.allclose(mat.shear_modulus_laplace(1j * w, T), g, rtol=1e-13, atol=0)
    s = np.array([-50 + 300j, 10 + 2000j, -1e3 + 1e3j])
    g = mat.shear_modulus_laplace(s, 298.15)
    assert np.allclose(mat.shear_modulus_laplace(np.conj(s), 298.15), np.conj(g), rtol=1e-14)   # real system
    assert mat.shear_modulus_laplace(0.0, 298.15) == pytest.approx(mat.G0, rel=1e-15)            # rubbery limit


def test_beta_one_is_the_standard_linear_solid():
    b = material_example("Butylic")
    sls = FractionalMaterial("SLS", b.G0, b.G1, 2.3e-3, 1.0, b.phi1, b.phi2, b.T0)
    tau = sls.b1 * sls.shift_factor(298.15)
    s = np.array([-100 + 500j, 3 + 50j, 1e4j])
    assert np.allclose(sls.shear_modulus_laplace(s, 298.15), (b.G0 + b.G1 * tau * s) / (1 + tau * s), rtol=1e-13)


def test_springs_laplace_equal_dynamic_at_i_omega():
    w = np.array([10.0, 300.0, 4000.0])
    mat = material_example("Butylic")
    springs = [LinearSpring(2e7, kzz=3e7, kxz=1e6, kzx=-2e6, cxx=500.0, czz=800.0),
               ShearSheet(mat, 0.01, 5e-3, 310.0),
               paper.system("commercial", "journal").supports[0][1].springs[0]]
    for sp in springs:
        assert np.allclose(sp.laplace(1j * w, 700.0), sp.dynamic(w, np.full(3, 700.0)), rtol=1e-13, atol=0)
        assert sp.laplace(1j * w[0], 700.0).shape == (2, 2)
    for sup in (paper.system("didactic", "ve", design=OPT).supports[0][1], journal_in_ve().supports[1][1]):
        assert np.allclose(sup.laplace_stiffness(1j * w, 700.0), sup.dynamic_stiffness(w, np.full(3, 700.0)),
                           rtol=1e-11, atol=0)


def test_composed_laplace_equals_composed_matrices(ve_opt):
    w = np.array([20.0, 900.0])
    Mc, Gc, Kc = ve_opt.composed_matrices(w, spin=np.full(2, 300.0))
    M2, G2, K2 = ve_opt.composed_laplace(1j * w, 300.0)
    assert np.array_equal(Mc, M2) and np.array_equal(Gc, G2)
    assert np.allclose(K2, Kc, rtol=1e-12, atol=1e-9 * np.abs(Kc).max())


# ====================================================================== beta = 1: exact linearisation
def sls_material():
    """Butylic rubber's G0, G1 and WLF constants with beta = 1 (loss peak near 100 Hz at 25 degC)."""
    b = material_example("Butylic")
    return FractionalMaterial("SLS", b.G0, b.G1, 2.3e-3, 1.0, b.phi1, b.phi2, b.T0)


def sls_state_space(system, spin):
    """Eigenvalues of the rotor + supports with every sheet as a standard linear solid.

    Each sheet (k0 = G0 A/h, k1 = G1 A/h, tau = b1 alpha(T)) is a spring k0 in parallel with a
    Maxwell arm: a spring (k1 - k0) in series with a dashpot (k1 - k0) tau, whose junction
    displacement y (x and z) is an internal variable with (k1 - k0) tau y' = (k1 - k0) (B q - y).
    State [q, q', y]; E x' = A x; eigenvalues of E^-1 A (LAPACK geev, balanced), each then refined
    by two-sided Rayleigh-quotient iteration on the same pencil (A, E).
    """
    r = system.rotor
    n = r.n_dof
    nm = sum(2 * len(s.masses) for _, s in system.supports)
    ny = sum(2 * sum(isinstance(k, ShearSheet) for k in s.springs) for _, s in system.supports)
    N = n + nm
    M, K, C = np.zeros((N, N)), np.zeros((N, N)), np.zeros((N, N))
    M[:n, :n], K[:n, :n], C[:n, :n] = r.M, r.K, spin * r.G
    Kqy, Kyq, kyy, cy = np.zeros((N, ny)), np.zeros((ny, N)), np.zeros(ny), np.zeros(ny)
    nxt, iy = n, 0
    for node, s in system.supports:
        ends = [[4 * node, 4 * node + 1]]
        for mass in s.masses:
            ends.append([nxt, nxt + 1])
            M[nxt, nxt] = M[nxt + 1, nxt + 1] = mass
            nxt += 2
        ends.append(None)                                    # the frame
        for j, k in enumerate(s.springs):
            B = np.zeros((2, N))
            B[:, ends[j]] = np.eye(2)
            if ends[j + 1] is not None:
                B[:, ends[j + 1]] = -np.eye(2)
            if isinstance(k, LinearSpring):
                K += B.T @ k.Kmat @ B
                C += B.T @ k.Cmat @ B
            else:
                g = k.area / k.thickness
                k0, k1 = k.material.G0 * g, k.material.G1 * g
                tau = k.material.b1 * k.material.shift_factor(k.temperature)
                K += k1 * B.T @ B
                Kqy[:, iy:iy + 2] += (k1 - k0) * B.T
                Kyq[iy:iy + 2] += (k1 - k0) * B
                kyy[iy:iy + 2], cy[iy:iy + 2] = k1 - k0, (k1 - k0) * tau
                iy += 2
    Z = np.zeros
    A = np.block([[Z((N, N)), np.eye(N), Z((N, ny))], [-K, -C, Kqy], [Kyq, Z((ny, N)), -np.diag(kyy)]])
    E = sla.block_diag(np.eye(N), M, np.diag(cy))
    lam = np.linalg.eigvals(np.linalg.solve(E, A))
    out = []
    for z in in_region(lam, 500.0):
        x = np.linalg.solve(A - z * E, E @ np.ones(len(A)))
        y = np.linalg.solve((A - z * E).conj().T, E.T @ np.ones(len(A)))
        for _ in range(2):
            x, y = x / np.linalg.norm(x), y / np.linalg.norm(y)
            z = (y.conj() @ A @ x) / (y.conj() @ E @ x)
            x, y = np.linalg.solve(A - z * E, E @ x), np.linalg.solve((A - z * E).conj().T, E.T @ y)
        out.append(z)
    return np.array(out)


@pytest.mark.parametrize("rpm", [0.0, 6000.0])
def test_beta_one_matches_the_linear_state_space(rpm):
    system = paper.system("didactic", "ve", design=OPT, material=sls_material())
    ref = sls_state_space(system, rpm * RPM)
    m = complex_modes(system, rpm * RPM, 500.0)
    assert m.complete and m.count == len(ref) == len(m) >= 4
    assert rel(m.eigenvalues, ref) <= 1e-8


# ====================================================================== frequency-independent supports
@pytest.mark.parametrize("case, kind, rpm, f_max", [("didactic", "roller", 0.0, 500.0),
                                                    ("didactic", "roller", 6000.0, 500.0),
                                                    ("commercial", "journal", 3000.0, 200.0),
                                                    ("commercial", "journal", 6000.0, 200.0)])
def test_viscous_supports_equal_modal_analysis(case, kind, rpm, f_max):
    system = whirling_journal() if kind == "journal" else paper.system(case, kind)
    modes = modal_analysis(system, rpm * RPM)
    ref = in_region(modes.eigenvalues, f_max)
    m = complex_modes(system, rpm * RPM, f_max)
    assert m.complete and len(m) == len(ref) == m.count >= 4
    assert rel(m.eigenvalues, ref) <= 1e-9
    assert np.all(m.residuals <= stability.TOL) and np.all(m.converged)
    whirl = dict(zip(modes.eigenvalues, modes.whirl))
    if rpm > 0:   # (at zero spin a double eigenvalue has no definite whirl)
        assert list(m.whirl) == [whirl[z] for z in ref]


def test_journal_above_the_onset_has_an_unstable_forward_mode():
    # this bearing goes unstable at ~4300 rpm (notebook 09); at 6000 rpm one mode has zeta < 0
    m = complex_modes(whirling_journal(), 6000 * RPM, 200.0)
    neg = m.damping_ratio < 0
    assert neg.sum() == 1 and m.whirl[int(np.argmax(neg))] == "forward"
    s = m.eigenvalues[neg][0]
    assert m.log_decrement[neg][0] == pytest.approx(-2 * np.pi * s.real / s.imag)


# ====================================================================== undamped frequency-dependent support
class StiffeningSpring(Spring):
    """An undamped, frequency-dependent user spring: k(s) = k0 (2 - exp((s tau)^2)), entire in s,
    real on the imaginary axis: k(i Omega) = k0 (2 - exp(-(Omega tau)^2)) rises from k0 to 2 k0."""

    viscous = False
    isotropic = True

    def __init__(self, k0, tau):
        self.k0, self.tau = k0, tau

    def laplace(self, s, spin=None):
        s = np.asarray(s, dtype=complex)
        return (self.k0 * (2.0 - np.exp((s * self.tau) ** 2)))[..., None, None] * np.eye(2)

    def dynamic(self, omega, spin=None):
        w = np.atleast_1d(np.asarray(omega, dtype=float))
        return (self.k0 * (2.0 - np.exp(-(w * self.tau) ** 2)))[:, None, None] * np.eye(2)

    def static(self):
        return self.k0 * np.eye(2)


@pytest.mark.parametrize("rpm", [0.0, 6000.0])
def test_undamped_limit_equals_auxiliary_campbell_crossings(rpm):
    rotor = paper.rotor("didactic")
    sup = ChainSupport([LinearSpring(2e7), StiffeningSpring(5e6, 1 / (2 * np.pi * 150))], [1.0], name="stiffening")
    system = RotorSystem(rotor, [(0.1, sup), (0.9, sup)])
    f_max = 400.0
    m = complex_modes(system, rpm * RPM, f_max)
    assert m.complete and len(m) >= 6
    assert np.max(np.abs(m.damping_ratio)) <= 1e-10
    # the auxiliary-Campbell scan on 40 trial frequencies (natural_frequencies_fd's grid): its sign changes of
    # w_i(W) - W are the natural frequencies; the grid sets only which crossings are seen (a missed one fails the
    # count below; 120 trials found the same 8 / 7 frequencies to 1e-11 and cost three times as much)
    n_trial, top = 40, 2 * np.pi * 1.05 * f_max
    trial = np.linspace(top / n_trial, top, n_trial)
    aux = auxiliary_campbell(system, rpm * RPM, trial, n_modes=14)
    seen = sorted((x, i) for i, x in crossings(trial, aux, refine=False) if x <= 2 * np.pi * f_max)
    assert len(seen) == len(m)
    w = m.eigenvalues.imag
    step = trial[1] - trial[0]
    for (x, i), wk in zip(seen, w):
        # each crossing's interpolated location brackets complex_modes' frequency (same grid interval) ...
        assert abs(x - wk) <= step, (x, wk)
        # ... and that frequency is a root of the auxiliary Campbell: mode i of K_c(wk) has the frequency wk
        # (this replaces natural_frequencies_fd's Brent refinement, ~10 modal analyses a crossing, by one;
        # tests/test_modal.py checks the refined crossings themselves)
        fr = modal_analysis(system, rpm * RPM, trial_omega=wk, n_modes=i + 1).damped_frequency[i]
        j = min(int(np.searchsorted(trial, wk)), n_trial - 1)        # wk in (trial[j - 1], trial[j]]
        slope = np.diff(aux[j - 1:j + 1, i] - trial[j - 1:j + 1])[0] / step   # d(w_i(W) - W)/dW there
        assert abs(fr - wk) / abs(slope) <= 1e-7 * wk, (i, fr, wk, slope)     # Newton's estimate of wk's error


# ====================================================================== energy
@pytest.mark.parametrize("which, rpm", [("ve", 0.0), ("ve", 6000.0), ("journal", 6000.0), ("j_in_ve", 9000.0)])
def test_sign_of_zeta_is_the_sign_of_the_dissipation(which, rpm, ve_opt):
    system = {"ve": ve_opt, "journal": whirling_journal(), "j_in_ve": journal_in_ve()}[which]
    m = complex_modes(system, rpm * RPM, 500.0 if which == "ve" else 200.0)
    e = energy_balance(system, m)
    assert np.all(e["energy"] > 0)
    assert np.array_equal(np.sign(e["dissipation_per_cycle"]), np.sign(m.damping_ratio))
    assert np.allclose(e["zeta_energy"], m.damping_ratio, rtol=1e-8, atol=1e-12)
    if which == "journal":
        assert np.any(m.damping_ratio < 0)


# ====================================================================== the shapes and the condensed route
@pytest.mark.parametrize("which", ["ve", "j_in_ve"])
def test_shapes_solve_the_dense_composed_system_and_the_condensed_one(which, ve_opt):
    system = ve_opt if which == "ve" else journal_in_ve()
    spin = 6000 * RPM
    m = complex_modes(system, spin, 300.0)
    assert m.complete and len(m) >= 4
    Mc, Gc, Kc = system.composed_laplace(m.eigenvalues, spin)
    r = system.rotor
    for s, q, K in zip(m.eigenvalues, m.shapes.T, Kc):
        T = s ** 2 * Mc + s * spin * Gc + K
        assert np.linalg.norm(T @ q) <= 1e-12 * np.linalg.norm(T) * np.linalg.norm(q)
        # GEP (Eq. (10) at complex s): T_gep(s) is singular too
        Tg = s ** 2 * r.M + s * spin * r.G + r.K.astype(complex)
        for node, sup in system.supports:
            d = slice(4 * node, 4 * node + 2)
            Tg[d, d] += sup.laplace_stiffness(s, spin)
        sv = np.linalg.svd(Tg, compute_uv=False)
        assert sv[-1] <= 1e-11 * sv[0]


def test_double_eigenvalues_of_an_isotropic_rotor_at_zero_spin(ve_opt):
    m = complex_modes(ve_opt, 0.0, 500.0)
    assert m.complete and len(m) % 2 == 0
    lam = m.eigenvalues
    assert np.allclose(lam[0::2], lam[1::2], rtol=1e-9)
    for k in range(0, len(m), 2):   # two independent shapes per double eigenvalue
        sv = np.linalg.svd(m.shapes[:, k:k + 2], compute_uv=False)
        assert sv[1] > 1e-3 * sv[0]
    # chosen as the circular forward and backward whirl of the isotropic rotor
    assert list(m.whirl) == ["forward", "backward"] * (len(m) // 2)
    n = ve_opt.n
    q = m.shapes[:n]
    fwd, bwd = np.abs(q[1::4] + 1j * q[0::4]) ** 2, np.abs(q[1::4] - 1j * q[0::4]) ** 2
    purity = np.abs(fwd.sum(0) - bwd.sum(0)) / (fwd.sum(0) + bwd.sum(0))
    assert np.all(purity > 1 - 1e-6)


# ====================================================================== perturbation property
@pytest.fixture(scope="module")
def base_modes():
    system = paper.system("didactic", "ve", design=OPT)
    # the unperturbed modes on a slightly larger region, to match those near the edges
    return complex_modes(system, 6000 * RPM, 560.0, zeta_max=0.56, f_min_hz=0.9)


@settings(derandomize=True, max_examples=5, deadline=None)
@given(eps=st.floats(-2e-3, 2e-3), which=st.sampled_from(["m", "h1", "h2"]))
def test_perturbed_support_moves_eigenvalues_continuously(base_modes, eps, which):
    h1, h2, mass = OPT
    design = {"m": (h1, h2, mass * (1 + eps)), "h1": (h1 * (1 + eps), h2, mass), "h2": (h1, h2 * (1 + eps), mass)}
    m = complex_modes(paper.system("didactic", "ve", design=design[which]), 6000 * RPM, 500.0)
    assert m.complete
    base = base_modes.eigenvalues
    cost = np.abs(m.eigenvalues[:, None] - base[None, :]) / np.abs(base)[None, :]
    rows, cols = linear_sum_assignment(cost)
    tol = 10 * abs(eps) + 1e-9
    assert len(rows) == len(m) and np.all(cost[rows, cols] <= tol)   # every new eigenvalue is an old one moved
    inner = in_region(base, 480.0, f_min=1.05, zeta_max=0.48)          # away from the region's edges
    assert len(inner) and set(np.flatnonzero(np.isin(base, inner))) <= set(cols)


# ====================================================================== completeness information
def test_count_and_strips_are_consistent(ve_opt):
    m = complex_modes(ve_opt, 3000 * RPM, 500.0)
    assert isinstance(m, ComplexModes) and isinstance(m, rotorlib.modal.Modes)
    assert m.count == len(m) and m.count_contour == m.n_found_contour
    assert sum(s["count"] for s in m.strips) == m.count_contour
    assert m.region == dict(f_min_hz=1.0, f_max_hz=500.0, zeta_max=0.5)
    assert np.all(np.diff(m.eigenvalues.imag) >= 0) and np.all(m.eigenvalues.imag > 0)
    assert np.allclose(m.log_decrement, 2 * np.pi * m.damping_ratio / np.sqrt(1 - m.damping_ratio ** 2))


def test_unconverged_eigenvalues_are_reported_not_dropped(monkeypatch):
    system = paper.system("didactic", "roller")
    ref = complex_modes(system, 0.0, 300.0)
    monkeypatch.setattr(stability, "TOL", 0.0)       # a backward error no eigenpair can reach
    with pytest.warns(RuntimeWarning, match="did not converge"):
        m = complex_modes(system, 0.0, 300.0)
    assert not m.converged.any() and not m.complete
    assert len(m) == len(ref) == m.count
    assert rel(m.eigenvalues, ref.eigenvalues) <= 1e-10


# ====================================================================== bad input
class DynamicOnlySpring(Spring):
    viscous = False
    isotropic = True

    def dynamic(self, omega, spin=None):
        return np.broadcast_to(1e7 * np.eye(2), (len(np.atleast_1d(omega)), 2, 2))

    def static(self):
        return 1e7 * np.eye(2)


def test_a_support_that_cannot_be_continued_is_named():
    rotor = paper.rotor("didactic")
    system = RotorSystem(rotor, [(0.1, ChainSupport([LinearSpring(2e7), DynamicOnlySpring()], [1.0], name="my mount")),
                                 (0.9, paper.system("didactic", "roller").supports[1][1])])
    with pytest.raises(TypeError, match=r"support 'my mount': springs\[1\] \(DynamicOnlySpring\) cannot be continued "
                                        r"to complex s; implement laplace\(s, spin=None\)"):
        complex_modes(system, 0.0, 100.0)


@pytest.mark.parametrize("kw, pattern", [
    (dict(spin=-1.0), r"spin \[rad/s\] must be >= 0"),
    (dict(spin=[1.0, 2.0]), r"spin \[rad/s\] must be a single speed"),
    (dict(f_max_hz=1.0), r"f_max_hz \[Hz\] must be > f_min_hz = 1.0 Hz"),
    (dict(f_max_hz=0.5), r"f_max_hz \[Hz\] must be > f_min_hz"),
    (dict(f_max_hz=np.nan), r"f_max_hz \[Hz\] must be finite"),
    (dict(f_min_hz=0.0), r"f_min_hz \[Hz\] must be > 0"),
    (dict(zeta_max=0.0), r"zeta_max \[-\] must be in \(0.0, 1.0\)"),
    (dict(zeta_max=1.0), r"zeta_max \[-\] must be in \(0.0, 1.0\)"),
    (dict(zeta_max=-0.2), r"zeta_max \[-\] must be in \(0.0, 1.0\)"),
])
def test_bad_region_or_spin(kw, pattern):
    args = dict(spin=0.0, f_max_hz=100.0)
    args.update(kw)
    with pytest.raises(ValueError, match=pattern):
        complex_modes(paper.system("didactic", "roller"), **args)


def test_bad_system_and_spring_input():
    with pytest.raises(ValueError, match="system must be a RotorSystem"):
        complex_modes("rotor", 0.0, 100.0)
    with pytest.raises(ValueError, match=r"spin \[rad/s\] must be > 0"):      # the journal bearing's own check
        complex_modes(paper.system("commercial", "journal"), 0.0, 100.0)
    sheet = ShearSheet(material_example("Butylic"), 0.01, 5e-3)
    with pytest.raises(ValueError, match=r"s \[1/s\] must be finite"):
        sheet.laplace(np.array([1j, np.nan]))
    with pytest.raises(ValueError, match=r"spin \[rad/s\] is needed for a journal bearing"):
        paper.system("commercial", "journal").supports[0][1].springs[0].laplace(1j)
    with pytest.raises(ValueError, match="modes must be a ComplexModes"):
        energy_balance(paper.system("didactic", "roller"), modal_analysis(paper.system("didactic", "roller")))


def test_docstring_examples():
    assert doctest.testmod(stability, raise_on_error=False).failed == 0


def test_no_warning_on_the_paper_cases(ve_opt):
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        for rpm in (0.0, 15000.0, 45000.0):
            assert complex_modes(ve_opt, rpm * RPM, 500.0).complete
        assert complex_modes(paper.system("commercial", "ve", design=(0.010, 0.010, 50.0)), 30000 * RPM, 200.0).complete
        assert complex_modes(journal_in_ve(), 30000 * RPM, 200.0).complete
        assert complex_modes(paper.system("commercial", "journal"), 30000 * RPM, 200.0).complete


def test_bench_structure(monkeypatch):
    """The benchmark runs every case end to end and tabulates it (no timing asserted). Its warm-up call and its
    timed run solve the same problem; here the second is the first's result again (each case's complex_modes
    and modal_analysis computed once: the bench's five systems cost ~3 s for two passes)."""
    from rotorlib.paper.bench import stability as bench_stability
    for name in ("complex_modes", "modal_analysis"):
        solver, memo = getattr(bench_stability, name), {}

        def once(system, *a, _solver=solver, _memo=memo, **k):
            key = (id(system), a, tuple(sorted(k.items())))
            if key not in _memo:
                _memo[key] = (system, _solver(system, *a, **k))        # the system kept alive: its id stays its own
            return _memo[key][1]
        monkeypatch.setattr(bench_stability, name, once)
    res = bench_stability.bench_complex_modes(runs=1)
    assert set(res) == set(bench_stability.bench_cases())
    for v in res.values():
        assert v["complete"] and v["n_modes"] == v["count"] > 0
        assert v["median_s"] > 0 and v["baseline_modal_s"] > 0 and v["runs"] == 1
    assert "| didactic_ve_0rpm |" in bench_stability.format_table(res)


@pytest.mark.parametrize("side", [+1, -1])
def test_eigenvalue_on_the_region_edge(side, ve_opt):
    # an eigenvalue 1e-7 inside / outside the top edge f_max, and one 1e-7 inside / outside zeta_max
    ref = complex_modes(ve_opt, 6000 * RPM, 500.0)
    k = 5
    f_edge = ref.frequency_hz[k] * (1 - side * 1e-7)
    m = complex_modes(ve_opt, 6000 * RPM, f_edge)
    assert m.complete and m.count == len(m) == k + (side < 0)
    z_edge = ref.damping_ratio[k] * (1 + side * 1e-7)
    m = complex_modes(ve_opt, 6000 * RPM, 500.0, zeta_max=z_edge)
    inside = np.sum(ref.damping_ratio <= z_edge)
    assert m.complete and m.count == len(m) == inside


def test_factors_shared_between_speeds_change_no_bit(ve_opt):
    """The rotor's factorisations (L_M, L_M^-1 G L_M^-T, and L_K when K_ref does not depend on the spin) are
    kept between the solves of a stability map: a solve that finds them cached is the solve that computes
    them, bit for bit, and the kept arrays are read-only (no solve can alter another's)."""
    from rotorlib import stability
    stability._FACTORS.clear()
    first = complex_modes(ve_opt, 3000 * RPM, 300.0)           # computes the factors
    assert stability._FACTORS and all(not a.flags.writeable for v in stability._FACTORS.values() for a in v)
    again = complex_modes(ve_opt, 3000 * RPM, 300.0)           # finds them
    assert np.array_equal(first.eigenvalues, again.eigenvalues) and np.array_equal(first.shapes, again.shapes)
