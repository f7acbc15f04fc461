"""Five-parameter fractional-derivative model (Pritz 2003) with WLF shift.

Pritz, T. (2003), *Five-parameter fractional derivative model for polymeric damping materials*,
J. Sound Vib. 265, 935-952: the constitutive equation has derivatives of different orders on
stress and strain,

    sigma + tau^alpha D^alpha sigma = G0 eps + G1 tau^beta D^beta eps,    0 < alpha <= beta <= 1,

so that G(i Omega) = (G0 + G1 (i Omega tau)^beta) / (1 + (i Omega tau)^alpha). For alpha = beta it is the
four-parameter model of Eq. (5) (b1 = tau^beta); alpha < beta makes the loss peak asymmetric
(it falls off more slowly on the glassy side) and the loss factor tends to tan((beta - alpha) pi / 2)
at high frequency instead of zero. The temperature enters through the same WLF shift, Eq. (2)-(3).

Notebook: 17_your_material.ipynb
"""
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike

from . import checks
from .checks import ComplexOrArray
from .viscoelastic import FractionalMaterial


@dataclass(frozen=True)
class PritzMaterial(FractionalMaterial):
    """Five-parameter fractional shear modulus (Pritz 2003) with WLF temperature shift.

    G(Omega, T) = (G0 + G1 x) / (1 + x^(alpha/beta)),  x = b1 (i Omega a(T))^beta, with the WLF shift
    a(T) of Eq. (2). The fields are those of :class:`rotorlib.viscoelastic.FractionalMaterial` (same
    units and meaning, b1 = tau^beta [s^beta]) and ``stress_order``.

    Parameters
    ----------
    name, G0, G1, b1, beta, phi1, phi2, T0, T_valid, f_valid
        As :class:`rotorlib.viscoelastic.FractionalMaterial` (G0, G1 [Pa], b1 [s^beta], beta [-],
        phi1 [-], phi2 [K], T0 [K], T_valid [K], f_valid [Hz]). G1 is the coefficient of the
        high-frequency branch: for alpha < beta, |G| grows as Omega^(beta - alpha) past it.
    stress_order : float
        Order alpha [-] of the stress derivative, 0 < alpha <= beta (Pritz's thermodynamic
        constraint); alpha = beta gives the four-parameter model.

    Examples
    --------
    >>> from rotorlib.viscoelastic import material_example
    >>> m4 = material_example("Butylic")
    >>> m5 = PritzMaterial(**{**m4.__dict__, "name": "p"}, stress_order=m4.beta)   # alpha = beta
    >>> w = 2 * np.pi * np.array([1.0, 100.0])
    >>> bool(np.allclose(m5.shear_modulus(w, 298.15), m4.shear_modulus(w, 298.15), rtol=1e-12))
    True
    >>> m = PritzMaterial(**{**m4.__dict__, "name": "p"}, stress_order=0.3)
    >>> round(float(m.high_frequency_loss_factor()), 4)        # tan((beta - alpha) pi / 2)
    0.1973

    Notebook: 17_your_material.ipynb
    """

    stress_order: float = None  # type: ignore[assignment]  # required: __post_init__ refuses None (a default only because
    #                                   it follows FractionalMaterial's defaulted fields)

    def __post_init__(self):
        super().__post_init__()
        if self.stress_order is None:
            checks.fail("stress_order", "-", "be given (the order alpha of the stress derivative, 0 < alpha <= beta)",
                        "None")
        checks.in_range("stress_order", self.stress_order, "-", 0.0, float(self.beta), high_open=False)

    def shear_modulus_laplace(self, s: ArrayLike, T: float) -> ComplexOrArray:
        """G(s, T) [Pa] continued to the Laplace variable s [1/s] (i Omega -> s).

        Principal branches of (s a)^beta and (s a)^alpha, cut on the negative real axis; the
        denominator 1 + (s a tau)^alpha has no zero off the cut (it needs alpha |arg s| = pi), so G is
        analytic there and ``complex_modes`` can use it.

        Notebook: 17_your_material.ipynb
        """
        s = checks.finite_complex("s", s, "1/s")
        ln_alpha = np.log(10.0) * self.log10_shift_factor(T)
        zero = s == 0
        lb = np.log(self.b1) + self.beta * (np.log(np.where(zero, 1.0, s)) + ln_alpha)   # ln x
        la = (self.stress_order / self.beta) * lb                                          # ln x^(alpha/beta)
        big = la.real > 0
        # small |x|: (G0 + G1 x) / (1 + x^r); large: divide through by x^r (nothing overflows)
        e_a = np.exp(np.where(big, -la, np.minimum(la.real, 300.0) + 1j * la.imag))        # x^-r or x^r
        e_b = np.exp(np.minimum(np.where(big, lb - la, lb).real, 300.0) + 1j * np.where(big, lb - la, lb).imag)
        g_small = (self.G0 + self.G1 * e_b) / (1.0 + e_a)
        g_big = (self.G0 * e_a + self.G1 * e_b) / (e_a + 1.0)
        g = np.where(big, g_big, g_small)
        return np.where(zero, self.G0 + 0j, g)[()]

    def shear_modulus(self, omega: ArrayLike, T: float) -> ComplexOrArray:
        """Complex shear modulus G(Omega, T) [Pa] at frequency omega [rad/s] >= 0 and temperature T [K].

        Notebook: 17_your_material.ipynb
        """
        w = checks.nonnegative("omega", omega, "rad/s")
        self.check_temperature(T)
        return self.shear_modulus_laplace(1j * np.asarray(w, dtype=float), T)

    def high_frequency_loss_factor(self) -> float:
        """Limit of the loss factor as Omega -> infinity [-]: tan((beta - alpha) pi / 2) (Pritz 2003)."""
        return np.tan((self.beta - self.stress_order) * np.pi / 2.0)

    def _eta_grid(self):
        wr = np.logspace(-20, 20, 8001)
        g = self.shear_modulus(wr, self.T0)
        return wr, g.imag / g.real

    def peak_loss_reduced_frequency(self) -> float:
        """Reduced frequency [rad/s] of the loss-factor peak (numerical, 200 points a decade)."""
        wr, eta = self._eta_grid()
        return float(wr[np.argmax(eta)])

    def peak_loss_factor(self) -> float:
        """Largest loss factor of the model [-] (numerical, 200 points a decade of reduced frequency)."""
        return float(self._eta_grid()[1].max())
