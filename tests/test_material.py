"""Viscoelastic material, Eq. (1)-(5): limits, temperature shift, loss-factor peak, Table 4.

Pins come from the paper (Table 4 as printed, Eq. (2) and (5) with the minus sign of Eq. (2)
restored, notebooks/00_index.ipynb, Model specification) and from numerical maximisation done here, not from the package's own
closed forms.

Notebook: 01_viscoelastic_material.ipynb
"""
import numpy as np
import pytest
from scipy.optimize import minimize_scalar

from rotorlib.viscoelastic import FractionalMaterial, load_table4
from rotorlib.units import MPA, celsius_to_kelvin

# Ribeiro, Pereira & Bavastri (2015), Table 4 "VEM's characteristics", as printed:
# G0 [MPa], G1 [MPa], b1 [s^beta], beta, phi1, phi2 [K], T0 [K]
TABLE4_PAPER = {
    "Neoprene": (5.32, 148.0, 0.0054, 0.359, 10.1, 137.0, 277.7),
    "Butylic": (0.18, 241.0, 0.0045, 0.424, 9.91, 119.0, 273.0),
}


@pytest.fixture(scope="module")
def table4():
    return load_table4()


def test_table4_has_the_papers_numbers(table4):
    assert set(table4) == set(TABLE4_PAPER)
    for name, (g0, g1, b1, beta, phi1, phi2, t0) in TABLE4_PAPER.items():
        m = table4[name]
        assert isinstance(m, FractionalMaterial)
        assert m.G0 == pytest.approx(g0 * MPA, rel=1e-12)      # stored in Pa
        assert m.G1 == pytest.approx(g1 * MPA, rel=1e-12)
        assert (m.b1, m.beta, m.phi1, m.phi2, m.T0) == pytest.approx((b1, beta, phi1, phi2, t0), rel=1e-12)


def eq5_by_hand(m, omega, T):
    """Eq. (2) and (5) written out by hand (independent of rotorlib.viscoelastic)."""
    log_alpha = -m.phi1 * (T - m.T0) / (T - m.T0 + m.phi2)
    x = m.b1 * (1j * omega * 10.0 ** log_alpha) ** m.beta
    return (m.G0 + m.G1 * x) / (1 + x)


@pytest.mark.parametrize("name", sorted(TABLE4_PAPER))
def test_shear_modulus_is_eq5(table4, name):
    m = table4[name]
    omega = np.logspace(-2, 5, 29)
    for T in (273.15, 298.15, 320.0):
        np.testing.assert_allclose(m.shear_modulus(omega, T), eq5_by_hand(m, omega, T), rtol=1e-12)


@pytest.mark.parametrize("name", sorted(TABLE4_PAPER))
def test_rubbery_and_glassy_limits(table4, name):
    """G -> G0 as omega -> 0 (real), G -> G1 as omega -> infinity (real); G0 < |G| < G1 between."""
    m = table4[name]
    T = 298.15
    lo = m.shear_modulus(np.array([0.0, 1e-20]), T)
    hi = m.shear_modulus(np.array([1e30]), T)
    np.testing.assert_allclose(lo.real, m.G0, rtol=1e-6)
    assert np.all(np.abs(lo.imag) <= 1e-6 * m.G0)
    np.testing.assert_allclose(hi.real, m.G1, rtol=1e-6)
    assert abs(hi.imag[0]) <= 1e-6 * m.G1
    mid = m.shear_modulus(np.logspace(-1, 6, 50), T)
    assert np.all((mid.real > m.G0) & (mid.real < m.G1))
    assert np.all(np.diff(mid.real) > 0)           # storage modulus rises with frequency
    assert np.all(mid.imag > 0)                     # dissipative at every frequency


def test_warmer_is_softer(table4):
    """Butylic at 100 rad/s: the storage modulus at 25 degC is below the one at 0 degC."""
    m = table4["Butylic"]
    g25 = m.storage_modulus(100.0, float(celsius_to_kelvin(25.0)))
    g0 = m.storage_modulus(100.0, float(celsius_to_kelvin(0.0)))
    assert g25 < g0
    assert g25 < 0.5 * g0   # a large effect: WLF shifts by about a decade per ~9 K here
    # the shift factor is 1 at T0, < 1 above it (warmer acts as a lower frequency)
    assert m.shift_factor(m.T0) == pytest.approx(1.0, rel=1e-15)
    assert m.shift_factor(m.T0 + 10) < 1 < m.shift_factor(m.T0 - 10)


@pytest.mark.parametrize("name", sorted(TABLE4_PAPER))
def test_loss_factor_peak_matches_numerical_maximum(table4, name):
    """Maximise eta(omega) numerically at T0 (alpha = 1, so omega is the reduced frequency)."""
    m = table4[name]
    res = minimize_scalar(lambda lw: -m.loss_factor(10.0 ** lw, m.T0), bounds=(-6, 12), method="bounded",
                          options=dict(xatol=1e-10))
    w_peak, eta_peak = 10.0 ** res.x, -res.fun
    # a coarse scan brackets the same single peak (the bounded search found the global one)
    scan = np.logspace(-6, 12, 2001)
    eta = m.loss_factor(scan, m.T0)
    assert scan[np.argmax(eta)] == pytest.approx(w_peak, rel=0.03)
    assert m.peak_loss_reduced_frequency() == pytest.approx(w_peak, rel=1e-4)
    assert m.peak_loss_factor() == pytest.approx(eta_peak, rel=1e-9)
    # and at another temperature the peak moves to omega_r / alpha(T)
    T = 298.15
    res_t = minimize_scalar(lambda lw: -m.loss_factor(10.0 ** lw, T), bounds=(-6, 14), method="bounded",
                            options=dict(xatol=1e-10))
    assert 10.0 ** res_t.x == pytest.approx(m.peak_loss_reduced_frequency() / m.shift_factor(T), rel=1e-4)


def test_butylic_dissipates_more_than_neoprene_at_room_temperature(table4):
    """data/README.md picks Butylic as 'highest loss factor of Table 4 at 25 degC' over the
    didactic speed range (15..15000 rpm)."""
    omega = np.linspace(15, 15000, 200) * 2 * np.pi / 60
    T = 298.15
    assert np.all(table4["Butylic"].loss_factor(omega, T) > table4["Neoprene"].loss_factor(omega, T))
