"""Supports: dynamic stiffnesses acting on the translations (u, w) of one rotor node.

Every support is a chain  rotor node -- spring 0 -- mass 0 -- spring 1 -- ... -- frame.
A spring is a 2x2 complex dynamic stiffness on (x, z) at each frequency. The chain enters
the rotor either by adding its masses as DOFs (Eq. (6)-(9)) or condensed into one
equivalent dynamic stiffness at the node (GEP, Eq. (10)); back-substitution recovers the
internal motion and the force into the frame.

Notebook: 04_support_models.ipynb
"""
from __future__ import annotations

from typing import Any, Optional, Sequence

import numpy as np
import numpy.typing as npt

from .. import checks
from .base import (EYE2, ArrayLike, ComplexArray, FloatArray, Spring, _laplace_spin, _laplace_variable, _node_motion,
                   _omega, _spin, check_spring)


class ChainSupport:
    """Support made of springs and masses in series from the rotor node to the rigid frame.

    Parameters
    ----------
    springs : sequence
        ``len(masses) + 1`` springs (LinearSpring, ShearSheet, JournalSpring, ...) from the
        node outward; the last one connects to the frame.
    masses : sequence of float
        Internal masses [kg], > 0, each moving in x and z (2 DOFs).
    name : str
        Label for plots.

    Notebook: 04_support_models.ipynb
    """

    def __init__(self, springs: Sequence[Spring], masses: Sequence[float] = (), name: str = "support") -> None:
        self.springs = checks.sequence("springs", springs, "springs")
        for i, sp in enumerate(self.springs):
            check_spring(f"springs[{i}]", sp)
        self.masses = tuple(checks.positive_scalar(f"masses[{i}]", m, "kg")
                            for i, m in enumerate(checks.sequence("masses", masses, "masses [kg]")))
        if len(self.springs) != len(self.masses) + 1:
            checks.error(f"a chain with {len(self.masses)} masses needs {len(self.masses) + 1} springs; "
                             f"got {len(self.springs)}")
        if not isinstance(name, str):
            checks.fail("name", None, "be a str (a label)", type(name).__name__, kind=checks.InputTypeError)
        self.name = name

    @property
    def n_internal(self) -> int:
        """Number of internal masses (each adds 2 DOFs: x and z)."""
        return len(self.masses)

    @property
    def viscous(self) -> bool:
        """True when the dynamic stiffness is exactly K(spin) + i omega C(spin)."""
        # Spring.viscous defaults to False: a user spring that does not say it is viscous is not treated as one
        return self.n_internal == 0 and all(s.viscous is True for s in self.springs)

    @property
    def isotropic(self) -> bool:
        """True when every spring is isotropic (``Spring.isotropic``, default False)."""
        return all(bool(s.isotropic) for s in self.springs)

    def kc(self, spin: float) -> tuple[npt.NDArray[Any], npt.NDArray[Any]]:
        """(K, C) at a spin speed, for a viscous support without internal masses."""
        if not self.viscous:
            checks.error(f"{self.name}: kc() needs a viscous support without internal masses")
        spin = checks.nonnegative_scalar("spin", spin, "rad/s", bounds=(None, checks.MAX_SPEED))
        return self.springs[0].kc(spin)

    def spring_values(self, omega: ArrayLike, spin: Optional[ArrayLike] = None) -> list[ComplexArray]:
        """Each spring's (nf, 2, 2) dynamic stiffness [N/m]."""
        omega = _omega(omega)
        spin = _spin(spin, omega)
        return [s.dynamic(omega, spin) for s in self.springs]

    def _recursion(self, omega, spin):
        """Condense from the frame inward. Returns k_eq and the T_j = S_{j+1} - Omega^2 m_j I."""
        ks = self.spring_values(omega, spin)
        w2 = (omega ** 2)[:, None, None]
        S = ks[-1]
        Ts = [None] * self.n_internal
        for j in reversed(range(self.n_internal)):
            T = S - w2 * self.masses[j] * EYE2
            Ts[j] = T
            k = ks[j]
            S = k - k @ np.linalg.solve(k + T, k)
        return S, Ts, ks

    def dynamic_stiffness(self, omega: ArrayLike, spin: Optional[ArrayLike] = None) -> ComplexArray:
        """Equivalent dynamic stiffness at the rotor node, (nf, 2, 2) [N/m] (GEP, Eq. (10)).

        Parameters
        ----------
        omega : array_like
            Excitation frequencies [rad/s], >= 0.
        spin : array_like, optional
            Spin speeds [rad/s]; default ``omega`` (simplified Campbell).

        Notebook: 04_support_models.ipynb
        """
        omega = _omega(omega)
        return self._recursion(omega, spin)[0]

    def internal_motion(self, omega: ArrayLike, q_node: ArrayLike, spin: Optional[ArrayLike] = None) -> ComplexArray:
        """Back-substitution: motion of the internal masses, (nf, n_internal, 2) [m].

        x_j = (k_j + T_j)^-1 k_j x_{j-1}, x_{-1} = node motion ``q_node`` (nf, 2).
        """
        omega = _omega(omega)
        x = _node_motion(q_node, len(omega))
        _, Ts, ks = self._recursion(omega, spin)
        out = np.zeros((len(omega), self.n_internal, 2), dtype=complex)
        for j in range(self.n_internal):
            x = np.linalg.solve(ks[j] + Ts[j], (ks[j] @ x[..., None]))[..., 0]
            out[:, j] = x
        return out

    def frame_force(self, omega: ArrayLike, q_node: ArrayLike, spin: Optional[ArrayLike] = None) -> ComplexArray:
        """Force transmitted into the frame by the last spring, (nf, 2) [N]."""
        omega = _omega(omega)
        q_node = _node_motion(q_node, len(omega))
        last = q_node if self.n_internal == 0 else self.internal_motion(omega, q_node, spin)[:, -1]
        k_last = self.springs[-1].dynamic(omega, _spin(spin, omega))
        return (k_last @ last[..., None])[..., 0]

    def spring_laplace(self, s: ArrayLike, spin: Optional[float] = None) -> list[ComplexArray]:
        """Each spring's 2x2 stiffness at complex Laplace variable(s) s [1/s], shape s.shape + (2, 2) [N/m].

        Calls ``laplace(s, spin)`` on every spring; a spring that keeps :meth:`Spring.laplace`'s
        default (no continuation) raises a TypeError naming this support and the spring.

        Notebook: 11_stability.ipynb
        """
        s = _laplace_variable(s)
        spin = _laplace_spin(spin)
        out = []
        for i, sp in enumerate(self.springs):
            f = sp.laplace
            if type(sp).laplace is Spring.laplace:
                checks.error(
                    f"support {self.name!r}: springs[{i}] ({type(sp).__name__}) cannot be continued to complex s; "
                    f"implement laplace(s, spin=None) returning its 2x2 dynamic stiffness [N/m] at the Laplace "
                    f"variable s [1/s] (an array of shape s.shape + (2, 2), equal to dynamic(omega) at s = i omega)",
                    kind=TypeError)
            k = np.asarray(f(s, spin))
            if k.shape != s.shape + (2, 2):
                checks.error(f"support {self.name!r}: springs[{i}].laplace(s, spin) [N/m] must return shape "
                                 f"{s.shape + (2, 2)}; got {k.shape}")
            out.append(k)
        return out

    def laplace_stiffness(self, s: ArrayLike, spin: Optional[float] = None) -> ComplexArray:
        """Condensed (GEP) stiffness at the rotor node continued to complex s, s.shape + (2, 2) [N/m].

        The recursion of :meth:`dynamic_stiffness` with -Omega^2 replaced by s^2:
        S_n = k_n, S_j = k_j - k_j (k_j + S_{j+1} + s^2 m_j I)^-1 k_j (Eq. (10) at complex s).
        It has poles where an internal block k_j + S_{j+1} + s^2 m_j I is singular (the
        support's own resonances with the rotor node held).

        Parameters
        ----------
        s : complex or array_like
            Laplace variable [1/s].
        spin : float, optional
            Spin speed [rad/s] (needed by speed-dependent springs such as JournalSpring).

        Notebook: 11_stability.ipynb
        """
        s = _laplace_variable(s)
        ks = self.spring_laplace(s, spin)
        s2 = (s ** 2)[..., None, None]
        S = ks[-1]
        for j in reversed(range(self.n_internal)):
            k = ks[j]
            S = k - k @ np.linalg.solve(k + S + s2 * self.masses[j] * EYE2, k)
        return S

    def static_stiffness(self) -> FloatArray:
        """Real static (Omega -> 0) stiffness at the node, 2x2 [N/m] (springs in series)."""
        flex = sum(np.linalg.inv(np.real(s.static())) for s in self.springs)
        return np.linalg.inv(flex)

    def spring_loads(self, load: float, g: Optional[float] = None) -> FloatArray:
        """Static vertical load [N] each spring carries (gravity along -z), node outward.

        Spring j carries the load at the node plus the weight of the masses between it and the
        rotor: F_j = load + g (m_0 + ... + m_{j-1}) (the frame reacts the total).

        Parameters
        ----------
        load : float
            Static load the rotor puts on the support node [N], >= 0.
        g : float, optional
            Gravitational acceleration [m/s^2], >= 0 (default standard gravity).

        Returns
        -------
        ndarray (len(springs),) [N]

        Notebook: 12_design_for_service.ipynb
        """
        from ..units import GRAVITY
        load = checks.nonnegative("load", load, "N")
        if np.ndim(load) != 0:
            checks.error(f"load [N] must be a single load; got shape {np.shape(load)}")
        g = GRAVITY if g is None else checks.nonnegative("g", g, "m/s^2")
        carried = np.cumsum((0.0,) + self.masses)              # mass between spring j and the rotor
        return float(load) + float(g) * carried

    def static_deflection(self, load: float, g: Optional[float] = None) -> float:
        """Static deflection [m] of the node relative to the frame under its load and the
        support's own weight (positive downward, gravity along -z).

        Each spring j deflects by its real static compliance times the load it carries
        (:meth:`spring_loads`: the node load plus the weight of the masses between it and the
        rotor); the deflections add. For the VE support (Fig. 1): W / k_b + (W + m_bs g) h1 / (G0 A)
        + (W + (m_bs + m) g) h2 / (G0 A).

        Parameters
        ----------
        load : float
            Static load on the node [N], >= 0 (the rotor's weight share).
        g : float, optional
            Gravitational acceleration [m/s^2], >= 0 (default standard gravity; 0 ignores the
            support's own weight).

        Returns
        -------
        float [m]

        Notebook: 12_design_for_service.ipynb
        """
        loads = self.spring_loads(load, g)
        d = np.zeros(2)
        for F, s in zip(loads, self.springs):
            d += np.linalg.solve(np.real(s.static()), np.array([0.0, F]))
        return float(d[1])

    def __repr__(self) -> str:
        return f"{type(self).__name__}({self.name!r}, {len(self.springs)} springs, masses={self.masses})"
