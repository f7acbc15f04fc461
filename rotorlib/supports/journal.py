"""Plain short journal bearings as springs: K(spin) + i Omega C(spin) from the Ocvirk
coefficients of :mod:`rotorlib.journal` (which holds the film physics; these classes wrap it).

Notebook: 09_commercial_rotor.ipynb
"""
from __future__ import annotations

from typing import Any, Optional

import numpy as np

from .. import checks
from .base import ArrayLike, ComplexArray, FloatArray, Spring, _laplace_spin, _laplace_variable, _omega, _spin
from .chain import ChainSupport


class JournalSpring(Spring):
    """Short (Ocvirk) plain journal bearing: K(spin) + i Omega C(spin), recomputed at every speed.

    Parameters
    ----------
    load : float
        Static load carried [N], > 0 (gravity along -z).
    diameter, length, clearance : float
        Journal diameter, bearing length and radial clearance [m], > 0.
    viscosity : float
        Oil viscosity [Pa s], > 0.

    Coefficients from :func:`rotorlib.journal.short_bearing` (Friswell et al. 2010, Sec. 5.5),
    written in rotorlib's (x, z) frame. Not isotropic; zero spin is rejected.

    Notebook: 09_commercial_rotor.ipynb
    """

    viscous = True
    isotropic = False

    def __init__(self, load: float, diameter: float, length: float, clearance: float, viscosity: float) -> None:
        from ..journal import short_bearing
        self._short = short_bearing
        self.params = dict(load=load, diameter=diameter, length=length, clearance=clearance, viscosity=viscosity)
        short_bearing(spin=100.0, **self.params)  # validates the parameters

    def state(self, spin: ArrayLike) -> Any:
        """ShortBearingState at spin speed(s) [rad/s], > 0."""
        return self._short(spin=spin, **self.params)

    def kc(self, spin: Optional[float] = None) -> tuple[FloatArray, FloatArray]:
        """(K [N/m], C [N s/m]) 2x2 at a spin speed [rad/s], > 0 (required)."""
        if spin is None:
            return checks.error("spin [rad/s] is needed for a journal bearing's (K, C): they depend on it; got None")
        st = self.state(float(spin))
        return st.K, st.C

    def dynamic(self, omega: ArrayLike, spin: Optional[ArrayLike] = None) -> ComplexArray:
        omega = _omega(omega)
        spin = _spin(spin, omega)
        st = self.state(np.asarray(spin, dtype=float))
        return st.K + 1j * omega[:, None, None] * st.C

    def static(self) -> FloatArray:
        """No static stiffness: a ValueError (the film has none at zero speed)."""
        return checks.error("spin [rad/s] must be > 0 for a journal bearing: it has no static stiffness at zero "
                            "speed")

    def laplace(self, s: ArrayLike, spin: Optional[float] = None) -> ComplexArray:
        """Dynamic stiffness continued to complex s: K(spin) + s C(spin), shape s.shape + (2, 2) [N/m].

        Parameters
        ----------
        s : complex or array_like
            Laplace variable [1/s].
        spin : float
            Spin speed [rad/s], > 0 (required: the coefficients depend on it).

        Notebook: 11_stability.ipynb
        """
        s = _laplace_variable(s)
        spin = _laplace_spin(spin)
        if spin is None:
            checks.error("spin [rad/s] is needed for a journal bearing's Laplace-domain stiffness (K and C "
                         "depend on it); got None")
        cache: Any = getattr(self, "_laplace_kc", None)   # (spin, K, C) of the last call: solvers call at one spin
        if cache is None or cache[0] != spin:
            cache = (spin,) + tuple(self.kc(spin))
            self._laplace_kc = cache
        return cache[1] + s[..., None, None] * cache[2]


class JournalBearing(ChainSupport):
    """Plain short journal bearing as a support (no added DOFs); see :class:`JournalSpring`.

    Notebook: 09_commercial_rotor.ipynb
    """

    def __init__(self, load: float, diameter: float, length: float, clearance: float, viscosity: float,
                 name: str = "journal bearing") -> None:
        super().__init__([JournalSpring(load, diameter, length, clearance, viscosity)], (), name)
