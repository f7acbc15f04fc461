"""Linear bearing springs: constant K + i Omega C, and the bearing made of one.

Notebook: 04_support_models.ipynb
"""
from __future__ import annotations

from typing import Optional

import numpy as np

from .. import checks
from .base import ArrayLike, ComplexArray, FloatArray, Spring, _laplace_spin, _laplace_variable, _omega
from .chain import ChainSupport


class LinearSpring(Spring):
    """Linear bearing spring: K + i Omega C with constant 2x2 K [N/m] and C [N s/m].

    Parameters
    ----------
    kxx, kzz : float
        Direct stiffness [N/m], > 0.
    kxz, kzx : float
        Cross-coupled stiffness [N/m] (default 0).
    cxx, czz : float
        Direct damping [N s/m], >= 0 (default 0).
    cxz, czx : float
        Cross-coupled damping [N s/m] (default 0).


    Notebook: 04_support_models.ipynb
    """

    viscous = True

    def __init__(self, kxx: float, kzz: Optional[float] = None, kxz: float = 0.0, kzx: float = 0.0, cxx: float = 0.0,
                 czz: Optional[float] = None, cxz: float = 0.0, czx: float = 0.0) -> None:
        kxx = checks.positive_scalar("kxx", kxx, "N/m")
        kzz = kxx if kzz is None else checks.positive_scalar("kzz", kzz, "N/m")
        cxx = checks.nonnegative_scalar("cxx", cxx, "N s/m")
        czz = cxx if czz is None else checks.nonnegative_scalar("czz", czz, "N s/m")
        for n, v, u in (("kxz", kxz, "N/m"), ("kzx", kzx, "N/m"), ("cxz", cxz, "N s/m"), ("czx", czx, "N s/m")):
            checks.real_scalar(n, v, u, -checks.LIMITS[u][1], checks.LIMITS[u][1])
        self.Kmat = np.array([[kxx, kxz], [kzx, kzz]], dtype=float)
        self.Cmat = np.array([[cxx, cxz], [czx, czz]], dtype=float)

    @property
    def isotropic(self) -> bool:  # type: ignore[override]  # computed from K, C: read-only here
        return (self.Kmat[0, 1] == 0 and self.Kmat[1, 0] == 0 and self.Kmat[0, 0] == self.Kmat[1, 1]
                and self.Cmat[0, 1] == 0 and self.Cmat[1, 0] == 0 and self.Cmat[0, 0] == self.Cmat[1, 1])

    def kc(self, spin: Optional[float] = None) -> tuple[FloatArray, FloatArray]:
        """(K, C) 2x2 [N/m], [N s/m] (independent of spin)."""
        return self.Kmat, self.Cmat

    def scalar(self, omega: ArrayLike) -> ComplexArray:
        """k + i Omega c for an isotropic spring, shape (nf,)."""
        if not self.isotropic:
            checks.error("scalar() needs an isotropic spring (kxx = kzz, cxx = czz, no cross terms); "
                         "use dynamic() for the 2x2 form")
        omega = _omega(omega)
        return self.Kmat[0, 0] + 1j * omega * self.Cmat[0, 0]

    def dynamic(self, omega: ArrayLike, spin: Optional[ArrayLike] = None) -> ComplexArray:
        """Dynamic stiffness (nf, 2, 2) [N/m] at frequencies omega [rad/s]."""
        omega = _omega(omega)
        return self.Kmat + 1j * omega[:, None, None] * self.Cmat

    def static(self) -> FloatArray:
        return self.Kmat

    def laplace(self, s: ArrayLike, spin: Optional[float] = None) -> ComplexArray:
        """Dynamic stiffness continued to complex s: K + s C, shape s.shape + (2, 2) [N/m].

        Parameters
        ----------
        s : complex or array_like
            Laplace variable [1/s]; s = i Omega gives :meth:`dynamic`.
        spin : float, optional
            Spin speed [rad/s] (unused: K and C do not depend on it).

        Notebook: 11_stability.ipynb
        """
        s = _laplace_variable(s)
        _laplace_spin(spin)
        return self.Kmat + s[..., None, None] * self.Cmat


class LinearBearing(ChainSupport):
    """A bearing with stiffness and damping only (no added DOFs). Arguments of LinearSpring.

    Notebook: 04_support_models.ipynb
    """

    def __init__(self, kxx: float, kzz: Optional[float] = None, kxz: float = 0.0, kzx: float = 0.0, cxx: float = 0.0,
                 czz: Optional[float] = None, cxz: float = 0.0, czx: float = 0.0, name: str = "bearing") -> None:
        super().__init__([LinearSpring(kxx, kzz, kxz, kzx, cxx, czz, cxz, czx)], (), name)
