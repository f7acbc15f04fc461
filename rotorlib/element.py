"""Three-node quadratic Timoshenko beam element with four DOFs per node.

Per node: u (along x), w (along z), theta (about x), psi (about z); the shaft axis is y.
All four fields are interpolated independently with C0 quadratic shape functions (Fig. 4).
Stiffness from the strain energy, with reduced (2-point Gauss) integration of the shear
term to avoid locking; the bending term is integrated exactly. Mass (translational and
rotary) and gyroscopic matrices come from the kinetic energy, consistent, exact (3-point
Gauss). Element DOF order: node-major, [u1, w1, th1, ps1, u2, ..., ps3] (node 2 is the
midpoint).

Energies (Lalanne & Ferraris convention, theta = dw/dy and psi = -du/dy in the EB limit):
    U = 1/2 int EI (th'^2 + ps'^2) + kappa G A ((w' - th)^2 + (u' + ps)^2) dy
    T = 1/2 int rho A (u.^2 + w.^2) + rho I (th.^2 + ps.^2) dy + Omega int rho Ip ps. th dy

The element is a parameter of :class:`rotorlib.Rotor`: :class:`ShaftElement` declares what an
element gives (nodes per element and where they sit, DOFs per node, ``matrices(length, section)``
-> M, K, G); :class:`TimoshenkoElement` -- this module's 3-node element -- is the default.

Notebook: 02_timoshenko_element.ipynb
"""
from __future__ import annotations

import abc
from typing import Any

import numpy as np
import numpy.typing as npt

from . import checks

U, W, TH, PS = 0, 1, 2, 3  #: DOF offsets within a node
NDOF_NODE = 4


def shape_functions(xi):
    """Quadratic Lagrange shape functions N(xi) and dN/dxi on xi in [-1, 1] (nodes -1, 0, 1).

    Returns arrays of shape (..., 3).

    Notebook: 02_timoshenko_element.ipynb
    """
    xi = np.asarray(xi, dtype=float)[..., None]
    n = np.concatenate([xi * (xi - 1) / 2, 1 - xi ** 2, xi * (xi + 1) / 2], axis=-1)
    dn = np.concatenate([xi - 0.5, -2 * xi, xi + 0.5], axis=-1)
    return n, dn


def _field(vec3, k):
    """Row vector of length 12 putting the 3 nodal values on DOF offset k."""
    out = np.zeros(vec3.shape[:-1] + (12,))
    out[..., k::4] = vec3
    return out


def cowper_shear_coefficient(poisson, inner_ratio=0.0):
    """Cowper's shear coefficient of a circular (tube) section [-].

    kappa = 6 (1+nu)(1+m^2)^2 / ((7+6nu)(1+m^2)^2 + (20+12nu) m^2), m = d_i/d_o;
    m = 0 gives the solid-circle value 6(1+nu)/(7+6nu) (the workbook's choice, data/README.md).

    Notebook: 02_timoshenko_element.ipynb
    """
    nu = checks.in_range("poisson", poisson, "-", -1.0, 0.5)
    m2 = checks.in_range("inner_ratio", inner_ratio, "-", 0.0, 1.0, low_open=False) ** 2
    return 6 * (1 + nu) * (1 + m2) ** 2 / ((7 + 6 * nu) * (1 + m2) ** 2 + (20 + 12 * nu) * m2)


def timoshenko_element(length, E, G, rho, area, inertia, kappa, shear_points=2):
    """Element matrices (M, K, G1) of the 3-node quadratic Timoshenko shaft element.

    Parameters
    ----------
    length : float
        Element length [m].
    E, G : float
        Young's and shear moduli [Pa].
    rho : float
        Density [kg/m^3].
    area : float
        Cross-section area A [m^2].
    inertia : float
        Diametral second moment of area I [m^4]; the polar one is 2I.
    kappa : float
        Shear coefficient [-].
    shear_points : int
        Gauss points for the shear energy: 2 (reduced, default, locking-free) or 3 (full,
        exact, locks for slender elements).

    Returns
    -------
    M, K, G1 : ndarray, shape (12, 12)
        Mass [kg, kg m^2], stiffness [N/m, N, N m] and gyroscopic matrix per unit spin
        (G = Omega G1) [kg m^2]. M, K symmetric, G1 skew-symmetric.

    Notebook: 02_timoshenko_element.ipynb
    """
    L = checks.positive("length", length, "m")
    E = checks.positive("E", E, "Pa")
    G = checks.positive("G", G, "Pa")
    rho = checks.positive("rho", rho, "kg/m^3")
    area = checks.positive("area", area, "m^2")
    inertia = checks.positive("inertia", inertia, "m^4")
    kappa = checks.positive("kappa", kappa, "-")
    if not isinstance(shear_points, (int, np.integer)) or isinstance(shear_points, (bool, np.bool_)) \
            or shear_points not in (1, 2, 3):
        checks.fail("shear_points", "-", "be 1, 2 or 3", checks.describe(shear_points))
    jac = L / 2.0

    def gauss(npts):
        x, wts = np.polynomial.legendre.leggauss(npts)
        n, dn = shape_functions(x)
        return n, dn / jac, wts * jac

    # bending (2-point exact for the linear derivatives)
    n, b, wts = gauss(2)
    Bth, Bps = _field(b, TH), _field(b, PS)
    K = E * inertia * (np.einsum("g,gi,gj->ij", wts, Bth, Bth) + np.einsum("g,gi,gj->ij", wts, Bps, Bps))
    # shear, reduced integration
    n, b, wts = gauss(shear_points)
    gz = _field(b, W) - _field(n, TH)       # w' - theta
    gx = _field(b, U) + _field(n, PS)       # u' + psi
    K = K + kappa * G * area * (np.einsum("g,gi,gj->ij", wts, gz, gz) + np.einsum("g,gi,gj->ij", wts, gx, gx))
    # mass and gyroscopic, exact
    n, b, wts = gauss(3)
    Nu, Nw, Nth, Nps = (_field(n, k) for k in (U, W, TH, PS))
    mm = lambda a, c: np.einsum("g,gi,gj->ij", wts, a, c)  # noqa: E731
    M = rho * area * (mm(Nu, Nu) + mm(Nw, Nw)) + rho * inertia * (mm(Nth, Nth) + mm(Nps, Nps))
    Ip = 2.0 * inertia
    G1 = rho * Ip * (mm(Nps, Nth) - mm(Nth, Nps))
    return M, K, G1


def disc_matrices(mass, Id, Ip):
    """Rigid disc on one node: (M, G1) 4x4 on [u, w, theta, psi].

    Kinetic energy 1/2 m (u.^2 + w.^2) + 1/2 Id (th.^2 + ps.^2) + Omega Ip ps. th, giving
    G1[theta, psi] = -Ip, G1[psi, theta] = +Ip.

    Notebook: 03_rotor_model.ipynb
    """
    mass = checks.positive("mass", mass, "kg")
    Id = checks.nonnegative("Id", Id, "kg m^2")
    Ip = checks.nonnegative("Ip", Ip, "kg m^2")
    M = np.diag([mass, mass, Id, Id])
    G1 = np.zeros((4, 4))
    G1[TH, PS], G1[PS, TH] = -Ip, Ip
    return M, G1


# ====================================================================== the element as a parameter of Rotor
class ShaftElement(abc.ABC):
    """Base of the shaft elements a :class:`rotorlib.Rotor` can be meshed with.

    A subclass declares

    * ``node_fractions`` -- where its nodes sit along the element, as fractions of its length,
      increasing from 0.0 to 1.0 (``(0.0, 0.5, 1.0)`` for the 3-node element; ``(0.0, 1.0)``
      for a 2-node one). ``n_nodes`` is its length. Neighbouring elements share their end nodes,
      so the rotor has ``n_elements (n_nodes - 1) + 1`` nodes, numbered along the shaft;
    * ``n_dofs_per_node`` -- 4, the layout every analysis of rotorlib reads: (u, w, theta, psi)
      per node (:meth:`rotorlib.Rotor.node_dofs`); the rotor refuses any other value;
    * :meth:`matrices` -- the element's (M, K, G) for one element of a shaft section, node-major
      DOF order ([u1, w1, th1, ps1, u2, ...]), each (n_nodes * 4, n_nodes * 4).

    Examples
    --------
    >>> el = TimoshenkoElement()
    >>> el.n_nodes, el.n_dofs_per_node, el.node_fractions
    (3, 4, (0.0, 0.5, 1.0))

    Notebook: 02_timoshenko_element.ipynb
    """

    node_fractions: tuple[float, ...] = (0.0, 1.0)
    n_dofs_per_node: int = NDOF_NODE

    @property
    def n_nodes(self) -> int:
        """Nodes per element [-] (``len(node_fractions)``)."""
        return len(self.node_fractions)

    @abc.abstractmethod
    def matrices(self, length: float, section: Any) -> tuple[npt.NDArray[np.float64], npt.NDArray[np.float64],
                                                             npt.NDArray[np.float64]]:
        """(M [kg, kg m^2], K [N/m, N, N m], G [kg m^2] per unit spin) of one element.

        Parameters
        ----------
        length : float
            Element length [m], > 0.
        section : rotorlib.ShaftSection
            Its section: ``E``, ``shear_modulus`` [Pa], ``density`` [kg/m^3], ``area`` [m^2],
            ``inertia`` [m^4] (diametral), ``kappa`` [-].
        """

    def check(self) -> "ShaftElement":
        """Raise a ValueError unless the declared layout is one a Rotor can use; returns the element.

        Examples
        --------
        >>> TimoshenkoElement().check().n_nodes
        3
        """
        f = tuple(float(v) for v in self.node_fractions)
        if len(f) < 2 or f[0] != 0.0 or f[-1] != 1.0 or any(b <= a for a, b in zip(f[:-1], f[1:])):
            checks.fail(f"{type(self).__name__}.node_fractions", "-", "increase strictly from 0.0 to 1.0 (at least "
                        "the two end nodes)", repr(self.node_fractions))
        if self.n_dofs_per_node != NDOF_NODE:
            checks.fail(f"{type(self).__name__}.n_dofs_per_node", "-", f"be {NDOF_NODE} (u, w, theta, psi: the layout "
                        "every analysis of rotorlib reads)", repr(self.n_dofs_per_node))
        return self


class TimoshenkoElement(ShaftElement):
    """The 3-node quadratic Timoshenko element of :func:`timoshenko_element` (Fig. 4): the default
    element of :class:`rotorlib.Rotor`.

    Parameters
    ----------
    shear_points : int
        Gauss points for the shear energy: 2 (reduced, default) or 3 (full); 1 for studies.

    Examples
    --------
    >>> from rotorlib import ShaftSection
    >>> M, K, G = TimoshenkoElement().matrices(0.1, ShaftSection(length=0.1, outer_diameter=0.05))
    >>> M.shape, round(float(M[0::4, 0::4].sum()), 4)        # kg: rho A L, the element's mass in u
    ((12, 12), 1.5413)

    Notebook: 02_timoshenko_element.ipynb
    """

    node_fractions = (0.0, 0.5, 1.0)

    def __init__(self, shear_points: int = 2):
        if not isinstance(shear_points, (int, np.integer)) or isinstance(shear_points, (bool, np.bool_)) \
                or shear_points not in (1, 2, 3):
            checks.fail("shear_points", "-", "be 1, 2 or 3", checks.describe(shear_points))
        self.shear_points = int(shear_points)

    def matrices(self, length: float, section: Any) -> tuple[npt.NDArray[np.float64], npt.NDArray[np.float64],
                                                             npt.NDArray[np.float64]]:
        """(M, K, G1) of :func:`timoshenko_element` for a section, each (12, 12)."""
        return timoshenko_element(length, section.E, section.shear_modulus, section.density, section.area,
                                  section.inertia, section.kappa, self.shear_points)

    def __repr__(self) -> str:
        return f"TimoshenkoElement(shear_points={self.shear_points})"
