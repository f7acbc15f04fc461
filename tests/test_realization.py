"""The sheets' generalised-Maxwell realisation: its error, passivity, beta = 1, the augmented
eigenvalues against complex_modes, and a run-up against a Gruenwald-Letnikov fractional scheme."""
import math

import numpy as np
import pytest

import rotorlib as rl
from rotorlib import FractionalMaterial, load_table4
from rotorlib.paper import cases
from rotorlib.realization import DEFAULT_BAND_HZ, realize_modulus
from rotorlib.time_response import _Model, time_response


@pytest.mark.parametrize("name", ["Butylic", "Neoprene"])
@pytest.mark.parametrize("T", [273.15, 298.15, 323.15])
def test_error_over_the_band_and_passivity(name, T):
    mat = load_table4()[name]
    r = realize_modulus(mat, T)
    w = 2 * np.pi * np.logspace(np.log10(DEFAULT_BAND_HZ[0]), np.log10(DEFAULT_BAND_HZ[1]), 3001)
    err = np.abs(r.modulus(w) / mat.shear_modulus(w, T) - 1)
    assert err.max() < 5e-4
    assert err.max() == pytest.approx(r.max_error, rel=0.2)      # the stated error is the error
    assert np.all(r.weights > 0) and np.all(r.tau > 0)
    wide = 2 * np.pi * np.logspace(-6, 9, 2000)                 # far outside the band too
    assert np.all(np.imag(r.modulus(wide)) >= 0)                # passive: the loss modulus never negative
    assert r.modulus(0.0) == r.G0 == mat.G0                     # the static modulus is exact
    assert mat.G0 < r.G_inf <= mat.G1


def test_outside_the_band_the_error_grows():
    """The band is where the fit holds: two decades above it the realisation is visibly softer."""
    mat = load_table4()["Butylic"]
    r = realize_modulus(mat, 298.15)
    w = 2 * np.pi * 5e5
    assert abs(r.modulus(w)) < 0.99 * abs(mat.shear_modulus(w, 298.15))


def test_beta_one_is_exact():
    sls = FractionalMaterial("SLS", G0=2e5, G1=3e7, b1=2e-3, beta=1.0, phi1=9.0, phi2=120.0, T0=280.0)
    T = 300.0
    r = realize_modulus(sls, T)
    assert r.n_branches == 1
    w = np.logspace(-3, 7, 50)
    np.testing.assert_allclose(r.modulus(w), sls.shear_modulus(w, T), rtol=1e-13)
    s = np.array([-5.0 + 30j, -100 + 1e3j])
    np.testing.assert_allclose(r.laplace(s), sls.shear_modulus_laplace(s, T), rtol=1e-13)


def test_bad_band():
    mat = load_table4()["Butylic"]
    with pytest.raises(ValueError, match="band_hz"):
        realize_modulus(mat, 298.15, band_hz=(10.0, 1.0))
    with pytest.raises(ValueError, match="band_hz"):
        realize_modulus(mat, 298.15, band_hz=(1e-6, 1e6))


def test_augmented_eigenvalues_equal_complex_modes():
    """The eigenvalues of the realised (augmented, first-order) system are those of the exact
    fractional eigenproblem of complex_modes, in the band, to <= 1e-3 relative."""
    s = cases.system("didactic", "ve", design=(0.02, 0.02, 15.09))   # the optimum (README Results), rounded
    spin = 3000 * np.pi / 30
    cm = rl.complex_modes(s, spin, f_max_hz=500.0)
    assert cm.complete and len(cm.eigenvalues) >= 4
    m = _Model(s, "linear", DEFAULT_BAND_HZ, (spin, spin))
    lam = np.linalg.eigvals(m.jacobian(spin, 0.0))
    for z in cm.eigenvalues:
        assert np.min(np.abs(lam - z)) / abs(z) < 1e-3


def _gl_weights(beta, n):
    w = np.empty(n)
    w[0] = 1.0
    for j in range(1, n):
        w[j] = w[j - 1] * (1 - (beta + 1) / j)
    return w


def _gl_runup(m, sheet, me, alpha, T, h):
    """A rigid mass m on two sheets (Zener fractional law, Gruenwald-Letnikov, first order) driven by
    an unbalance m_e at spin alpha t; Newmark average acceleration for the mass. Returns (t, w(t))."""
    mat = sheet.material
    a = mat.b1 * mat.shift_factor(sheet.temperature) ** mat.beta
    k0 = 2 * mat.G0 * sheet.area / sheet.thickness
    k1 = 2 * mat.G1 * sheet.area / sheet.thickness
    n = int(round(T / h)) + 1
    t = np.arange(n) * h
    wgl = _gl_weights(mat.beta, n)
    c = a * h ** -mat.beta
    kap = (k0 + k1 * c) / (1 + c)
    # the history x_j, f_j kept newest first (column n - 1 - j): both Gruenwald-Letnikov sums of a step are one
    # product with contiguous columns (the same sums as w[1:i+1] @ x[i-1::-1], to rounding, at half the cost)
    H = np.zeros((2, n))
    v = acc = x_prev = 0.0
    for i in range(1, n):
        Hx, Hf = H[:, n - i:] @ wgl[1:i + 1]
        r = c * (k1 * Hx - Hf) / (1 + c)
        ti = float(t[i])
        W, dW, th = alpha * ti, alpha, 0.5 * alpha * ti * ti
        F = me * (W * W * math.cos(th) + dW * math.sin(th))
        xp = x_prev + h * v + h * h / 4 * acc
        a_new = (F - kap * xp - r) / (m + kap * h * h / 4)
        x_i = xp + h * h / 4 * a_new
        H[0, n - 1 - i] = x_i
        H[1, n - 1 - i] = kap * x_i + r
        v = v + h / 2 * (acc + a_new)
        acc, x_prev = a_new, x_i
    return t, H[0, ::-1].copy()


def test_runup_realisation_equals_gruenwald_letnikov():
    """A short stiff rotor (a rigid body in its translation mode) on two butyl sheets, run up from
    rest through its sheet resonance: time_response (realised sheets, Radau IIA) against a direct
    Gruenwald-Letnikov integration of the fractional law, Richardson-extrapolated in the step."""
    sheet = rl.ShearSheet(load_table4()["Butylic"], area=2e-3, thickness=5e-3)
    rotor = rl.Rotor([rl.ShaftSection(length=0.1, outer_diameter=0.08)],
                     [rl.Disc(position=0.05, outer_diameter=0.2, thickness=0.05)], n_elements=2)
    sup = rl.ChainSupport([sheet], (), name="sheet")
    me = 1e-4
    s = rl.RotorSystem(rotor, [(0.0, sup), (0.1, sup)], [rl.Unbalance(0.05, me)], probes=[0.05])
    alpha, T = 600.0, 0.4                       # rad/s^2, s: 0 -> 240 rad/s through ~ 25-40 Hz
    t = np.linspace(0, T, 801)
    r = time_response(s, t, alpha * t, 0.05, q0="rest")
    h = 4e-5
    t1, x1 = _gl_runup(rotor.mass, sheet, me, alpha, T, h)
    t2, x2 = _gl_runup(rotor.mass, sheet, me, alpha, T, h / 2)
    xr = 2 * x2[::2] - x1                       # first-order GL: Richardson
    ref = np.interp(t, t1, xr)
    err = np.abs(r.q[:, 1] - ref).max() / np.abs(ref).max()
    assert err < 3e-3
    assert np.abs(x2[::2] - x1).max() / np.abs(ref).max() > 3 * err or err < 1e-3   # resolved beyond GL's own error
