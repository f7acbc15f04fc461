"""The viscoelastic sheet in shear and the paper's chains made with it: the sleeve and the
two-sheet support of Fig. 1, with the closed form of Eq. (10).

Notebook: 04_support_models.ipynb
"""
from __future__ import annotations

from typing import Any, Optional

import numpy as np

from .. import _bits, checks
from ..viscoelastic import FractionalMaterial
from .base import EYE2, ArrayLike, ComplexArray, FloatArray, Spring, _laplace_spin, _laplace_variable, _omega, check_spring
from .chain import ChainSupport
from .linear import LinearBearing, LinearSpring


_LAST_MODULUS: list = [None]   #: ((material, T, s), G(s, T)) of the last ShearSheet.laplace


def _sheet_modulus(material: FractionalMaterial, s: Any, T: float) -> Any:
    """``material.shear_modulus_laplace(s, T)``, or the last result if (material, T, s) are the same, s bit for
    bit: the two sheets of a support (one material, one temperature) are continued at the same points one
    after the other (notebook 11's stability maps). The result is only read (times A / h)."""
    key = (material, float(T)) + _bits.key(s)
    last = _LAST_MODULUS[0]
    if last is not None and last[0] == key:
        return last[1]
    G = material.shear_modulus_laplace(s, T)
    _LAST_MODULUS[0] = (key, G)
    return G


class ShearSheet(Spring):
    """Viscoelastic sheet in shear: k(Omega, T) = G(Omega, T) A / h, isotropic in (x, z).

    Parameters
    ----------
    material : FractionalMaterial
    area : float
        Sheared area A [m^2], > 0.
    thickness : float
        Sheet thickness h [m], > 0.
    temperature : float
        [K], above the material's WLF singularity.

    Notebook: 04_support_models.ipynb
    """

    viscous = False

    def __init__(self, material: FractionalMaterial, area: float, thickness: float, temperature: float = 298.15) -> None:
        if not isinstance(material, FractionalMaterial):
            checks.error(f"material must be a FractionalMaterial; got {type(material).__name__}")
        self.material = material
        self.area = checks.positive_scalar("area", area, "m^2")
        self.thickness = checks.positive_scalar("thickness", thickness, "m")
        self.temperature = material.check_temperature(temperature)
        self.isotropic = True

    def scalar(self, omega: ArrayLike) -> ComplexArray:
        """G(Omega, T) A / h, shape (nf,) [N/m]."""
        omega = _omega(omega)
        return np.asarray(self.material.shear_modulus(omega, self.temperature) * self.area / self.thickness,
                          dtype=complex)

    def dynamic(self, omega: ArrayLike, spin: Optional[ArrayLike] = None) -> ComplexArray:
        omega = _omega(omega)
        return self.scalar(omega)[:, None, None] * EYE2

    def static(self) -> FloatArray:
        return self.material.G0 * self.area / self.thickness * EYE2

    def laplace(self, s: ArrayLike, spin: Optional[float] = None) -> ComplexArray:
        """Dynamic stiffness continued to complex s: G(s, T) A / h I, shape s.shape + (2, 2) [N/m].

        G(s, T) is :meth:`FractionalMaterial.shear_modulus_laplace` (principal branch of
        (s alpha)^beta, cut on the negative real axis); s = i Omega gives :meth:`dynamic`.

        Parameters
        ----------
        s : complex or array_like
            Laplace variable [1/s].
        spin : float, optional
            Spin speed [rad/s] (unused).

        Notebook: 11_stability.ipynb
        """
        s = _laplace_variable(s)
        _laplace_spin(spin)
        k = _sheet_modulus(self.material, s, self.temperature) * (self.area / self.thickness)
        return np.asarray(k)[..., None, None] * EYE2


class SleeveBearing(ChainSupport):
    """Roller bearing in a viscoelastic sleeve: bearing -> shell (m_bs) -> one sheet -> frame.

    Parameters
    ----------
    bearing : LinearSpring
    shell_mass : float
        Bearing shell mass m_bs [kg], > 0.
    sheet : ShearSheet

    Notebook: 08_optimization.ipynb
    """

    def __init__(self, bearing: Spring, shell_mass: float, sheet: Spring, name: str = "bearing + VE sheet") -> None:
        check_spring("bearing", bearing)
        check_spring("sheet", sheet)
        checks.positive_scalar("shell_mass", shell_mass, "kg")
        super().__init__([bearing, sheet], [shell_mass], name)


class VESupport(ChainSupport):
    """The paper's support: bearing -> shell -> sheet 1 -> tuning mass -> sheet 2 -> frame (Fig. 1).

    Parameters
    ----------
    bearing : LinearSpring
        Bearing spring k_b (+ i Omega c_b).
    shell_mass : float
        m_bs [kg], > 0.
    sheet1, sheet2 : ShearSheet
        Viscoelastic sheets k(Omega)_1, k(Omega)_2.
    tuning_mass : float
        m [kg], > 0.

    Examples
    --------
    >>> from rotorlib import load_table4
    >>> butyl = load_table4()["Butylic"]
    >>> support = VESupport(LinearSpring(2e7, cxx=2e3), 1.0, ShearSheet(butyl, area=0.01, thickness=5e-3),
    ...                     5.0, ShearSheet(butyl, area=0.01, thickness=5e-3))
    >>> support.n_internal                                  # shell mass and tuning mass: 4 extra DOFs
    2
    >>> k = support.k_eq_eq10([0.0, 1000.0])                # Eq. (10), N/m
    >>> round(float(k[0].real) / 1e3, 1)                    # kN/m; static: 1 / (1/k_b + 2 h / (G0 A))
    178.4

    Notebook: 04_support_models.ipynb
    """

    def __init__(self, bearing: Spring, shell_mass: float, sheet1: Spring, tuning_mass: float, sheet2: Spring,
                 name: str = "VE support") -> None:
        for n, sp in (("bearing", bearing), ("sheet1", sheet1), ("sheet2", sheet2)):
            check_spring(n, sp)
        checks.positive_scalar("shell_mass", shell_mass, "kg")
        checks.positive_scalar("tuning_mass", tuning_mass, "kg")
        super().__init__([bearing, sheet1, sheet2], [shell_mass, tuning_mass], name)

    def k_eq_eq10(self, omega: ArrayLike) -> ComplexArray:
        """Closed form of Eq. (10) for isotropic springs, shape (nf,) [N/m].

        k_eq = k_b - k_b^2 / (k_b + k1 - Omega^2 m_bs - k1^2 / (k1 + k2 - Omega^2 m))
        """
        omega = _omega(omega)
        if not self.isotropic:
            checks.error(f"{self.name}: k_eq_eq10 (Eq. (10)) needs isotropic springs (kxx = kzz, no cross "
                             "terms); use dynamic_stiffness for the 2x2 form")
        return gep_stiffness(self.springs[0].scalar(omega), self.springs[1].scalar(omega),
                             self.springs[2].scalar(omega), self.masses[0], self.masses[1], omega)


def gep_stiffness(kb: ArrayLike, k1: ArrayLike, k2: ArrayLike, m_bs: ArrayLike, m: ArrayLike,
                  omega: ArrayLike) -> ComplexArray:
    """Eq. (10): equivalent dynamic stiffness [N/m] of the two-sheet support (scalars/arrays).

    Notebook: 04_support_models.ipynb
    """
    mbs: Any = checks.positive("m_bs", m_bs, "kg")
    mt: Any = checks.positive("m", m, "kg")
    w2: Any = checks.nonnegative("omega", omega, "rad/s", bounds=(None, checks.MAX_SPEED)) ** 2
    if np.size(w2) == 0:
        checks.fail("omega", "rad/s", "hold at least one value", "an empty array")
    b, c1, c2 = (checks.complex_bounded(name, v, "N/m") for name, v in (("kb", kb), ("k1", k1), ("k2", k2)))
    try:
        np.broadcast_shapes(*(np.shape(v) for v in (b, c1, c2, mbs, mt, w2)))
    except ValueError:
        checks.fail("kb, k1, k2, m_bs, m, omega", None, "broadcast together (scalars, or arrays of compatible shapes)",
                    ", ".join(str(np.shape(v)) for v in (b, c1, c2, mbs, mt, w2)))
    with np.errstate(all="ignore"):
        out = b - b ** 2 / (b + c1 - w2 * mbs - c1 ** 2 / (c1 + c2 - w2 * mt))
    if not np.isfinite(out).all():
        checks.fail("k_eq", "N/m", "be finite: an undamped internal resonance falls exactly on a grid frequency omega "
                    "[rad/s] (add damping to k1 or k2, or move the grid)", "inf", note="")
    return out


def support_example(kind: str = "ve") -> ChainSupport:
    """Supports of the didactic rotor for doctests: 'roller', 'sleeve' or 've'.

    >>> s = support_example("ve")
    >>> s.n_internal
    2

    Notebook: 04_support_models.ipynb
    """
    from ..viscoelastic import material_example
    mat = material_example("Butylic")
    kb = LinearSpring(2e7, cxx=2000.0)
    if kind == "roller":
        return LinearBearing(2e7, cxx=2000.0, name="roller bearing")
    if kind == "sleeve":
        return SleeveBearing(kb, 1.0, ShearSheet(mat, 0.01, 5e-3))
    if kind == "ve":
        return VESupport(kb, 1.0, ShearSheet(mat, 0.01, 5e-3), 5.0, ShearSheet(mat, 0.01, 5e-3))
    return checks.error(f"kind must be 'roller', 'sleeve' or 've'; got {kind!r}")
