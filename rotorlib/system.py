"""A rotor on supports with unbalance loads: DOF maps, composed matrices, forces.

Notebook: 04_support_models.ipynb
"""
from dataclasses import dataclass

import numpy as np

from . import checks
from .rotor import Rotor
from .supports import ChainSupport

RESTRAINT_RTOL = 1e-10   #: least rigid-block dynamic stiffness, relative to ||K||_1 / ||M||_1 [-] (check_restrained)


@dataclass(frozen=True)
class Unbalance:
    """Unbalance m_u e at an axial position, with phase.

    Parameters
    ----------
    position : float
        Axial position [m] (RotorSystem puts a node there).
    magnitude : float
        m_u e [kg m], in (0, 1e3].
    phase : float
        [rad].

    Force: F_u = m_u e Omega^2 sin(Omega t + phase), F_w = m_u e Omega^2 cos(Omega t + phase);
    phasors F_u = -i m_u e Omega^2 e^{i phase}, F_w = m_u e Omega^2 e^{i phase}.

    Examples
    --------
    >>> Unbalance(position=0.25, magnitude=1e-4, phase=0.5)
    Unbalance(position=0.25, magnitude=0.0001, phase=0.5)

    Notebook: 06_modal_response.ipynb
    """

    position: float
    magnitude: float
    phase: float = 0.0

    def __post_init__(self):
        object.__setattr__(self, "position", checks.real_scalar("position", self.position, "m"))
        object.__setattr__(self, "magnitude", checks.positive_scalar("magnitude", self.magnitude, "kg m"))
        object.__setattr__(self, "phase", checks.real_scalar("phase", self.phase, "rad"))


def _support_pair(item):
    """A (position [m], ChainSupport) pair -> (float, ChainSupport)."""
    if isinstance(item, ChainSupport) or isinstance(item, (str, bytes)):
        checks.fail("supports", None, "be (position [m], ChainSupport) pairs", type(item).__name__,
                    kind=checks.InputTypeError)
    try:
        y, s = item
    except (TypeError, ValueError):
        checks.fail("supports", None, "be (position [m], ChainSupport) pairs", checks.describe(item),
                    kind=checks.InputTypeError)
    checks.instance("supports", s, ChainSupport, "(position, ChainSupport) pairs")
    return checks.real_scalar("support position", y, "m"), s


class RotorSystem:
    """Rotor + supports (at nodes) + unbalances, with the DOF maps both support models need.

    The mesh gains a node wherever a support, an unbalance or a probe needs one
    (:meth:`Rotor.with_nodes_at`: the elements there are split, the others kept), so the rotor
    need not be built with ``nodes_at``; ``system.rotor`` is then that refined copy. A rotor
    that already has all the nodes (the paper's) is used as given.

    Parameters
    ----------
    rotor : Rotor
    supports : sequence of (position [m], ChainSupport)
        At most one support per position.
    unbalances : sequence of Unbalance
    probes : sequence of float, optional
        Positions [m] where responses will be read (``probe=`` of the response functions).
    add_nodes : bool
        Add the missing nodes (default True); False raises an error naming the position instead.

    Examples
    --------
    >>> from rotorlib import Disc, LinearBearing, Rotor, ShaftSection, Unbalance
    >>> rotor = Rotor([ShaftSection(length=1.0, outer_diameter=0.05)],
    ...               [Disc(position=0.5, outer_diameter=0.2, thickness=0.03)], n_elements=4)
    >>> bearing = LinearBearing(kxx=1e7, cxx=100.0)
    >>> system = RotorSystem(rotor, [(0.1, bearing), (0.9, bearing)], [Unbalance(0.5, 1e-4)], probes=[0.3])
    >>> rotor.n_elements, system.rotor.n_elements        # elements split at 0.1, 0.3 and 0.9 m
    (4, 7)
    >>> system.n, system.n_composed                      # rotor DOFs, DOFs with the supports' masses
    (60, 60)

    Notebook: 04_support_models.ipynb
    """

    def __init__(self, rotor, supports, unbalances=(), probes=(), add_nodes=True):
        checks.instance("rotor", rotor, Rotor)
        pairs = [_support_pair(item) for item in checks.sequence("supports", supports, "(position [m], "
                                                                                       "ChainSupport) pairs")]
        self.unbalances = checks.sequence("unbalances", unbalances, "Unbalance objects")
        for ub in self.unbalances:
            checks.instance("unbalances", ub, Unbalance, "Unbalance objects")
        from .rotor import _positions
        self.probes = tuple(float(p) for p in _positions("probes", probes))
        if not isinstance(add_nodes, (bool, np.bool_)):
            checks.fail("add_nodes", None, "be True or False", checks.describe(add_nodes), kind=checks.InputTypeError)
        named = ([("support position", y) for y, _ in pairs] + [("unbalance position", ub.position)
                                                                  for ub in self.unbalances]
                 + [("probe position", p) for p in self.probes])
        needed = [rotor._check_on_shaft(what, y) for what, y in named]
        if add_nodes and needed:
            rotor = rotor.with_nodes_at(needed, names=[what for what, _ in named])
        self.rotor = rotor
        self.supports = [(rotor.node_at(y, what="support position"), s) for y, s in pairs]
        nodes = [n for n, _ in self.supports]
        if len(set(nodes)) != len(nodes):
            checks.error("two supports on the same node; combine them into one")
        for ub in self.unbalances:
            rotor.node_at(ub.position, what="unbalance position")
        for p in self.probes:
            rotor.node_at(p, what="probe position")
        n = rotor.n_dof
        self.n = n
        # support DOFs on the rotor (u, w of each support node): the columns of U
        self.support_dofs = np.array([rotor.translation_dofs(node) for node, _ in self.supports],
                                     dtype=int).reshape(-1)
        # internal DOFs appended after the rotor DOFs (x, z of each internal mass)
        self.internal_dofs = []
        nxt = n
        for _, s in self.supports:
            self.internal_dofs.append(np.arange(nxt, nxt + 2 * s.n_internal).reshape(-1, 2) if s.n_internal else
                                      np.zeros((0, 2), dtype=int))
            nxt += 2 * s.n_internal
        self.n_composed = nxt

    # ------------------------------------------------------------------ rigid-body freedom
    def rigid_body_basis(self):
        """The rotor's four rigid-body motions (two translations, two tilts), M-orthonormal, (n, 4).

        The eigenvectors of the free shaft's (K, M) with the four least eigenvalues (zero up to
        rounding); computed once per system.

        Notebook: 05_campbell.ipynb
        """
        if getattr(self, "_rigid_basis", None) is None:
            import scipy.linalg
            M, K = self.rotor.M, self.rotor.K
            _, vec = scipy.linalg.eigh(K, M, subset_by_index=[0, 3])
            self._rigid_basis = vec
        return self._rigid_basis

    def check_restrained(self, omega, what="the response"):
        """Refuse speeds at which the supports leave a rigid-body motion unrestrained to rounding.

        A free rotor, one on a single support (it pivots) or one on supports of negligible
        stiffness has rigid-body motions that only its inertia resists. With R the rotor's
        rigid-body basis (:meth:`rigid_body_basis`, R^T M R = I), the rigid block of the dynamic
        stiffness is D(Omega) = R^T K_eq(Omega) R - Omega^2 R^T (M - i G1) R [rad^2/s^2]; when its
        least singular value is below ``RESTRAINT_RTOL`` x ||K||_1 / ||M||_1 the composed system is
        singular to rounding at that speed (a condition number above ~1e10), and the solution would
        be noise, so a ValueError names the speed and the least speed that can be computed.

        Parameters
        ----------
        omega : array_like
            Speeds [rad/s].
        what : str
            What is being computed (for the message).

        Examples
        --------
        >>> import numpy as np
        >>> from rotorlib import rotor_example, RotorSystem
        >>> s = rotor_example()
        >>> s.check_restrained(np.array([10.0, 100.0]))       # two bearings: restrained
        >>> free = RotorSystem(s.rotor, [])
        >>> try:
        ...     free.check_restrained(np.array([1e-3]))
        ... except ValueError as e:
        ...     print(str(e).split(" for ")[0])
        omega [rad/s] must be >= 0.403 rad/s

        Notebook: 05_campbell.ipynb
        """
        omega = checks.speeds("omega", omega)
        R = self.rigid_body_basis()
        M, K, G = self.rotor.M, self.rotor.K, self.rotor.G
        scale = float(np.abs(K).sum(axis=0).max()) / float(np.abs(M).sum(axis=0).max())
        tol = RESTRAINT_RTOL * scale
        D = np.zeros((len(omega), 4, 4), dtype=complex)
        if self.supports:
            blocks = self.support_stiffness_blocks(omega)
            for j, (node, _) in enumerate(self.supports):
                r = R[self.rotor.translation_dofs(node)]
                D += np.einsum("ia,fij,jb->fab", r, blocks[:, j], r)
        D -= (omega ** 2)[:, None, None] * (np.eye(4) - 1j * (R.T @ G @ R))[None]
        smin = np.linalg.svd(D, compute_uv=False)[:, -1]
        bad = np.flatnonzero(smin <= tol)
        if bad.size:
            i = int(bad[0])
            free = int(np.sum(np.linalg.svd(D[i] + (omega[i] ** 2) * np.eye(4), compute_uv=False) <= tol))
            checks.error(f"omega [rad/s] must be >= {np.sqrt(tol):.3g} rad/s for {what} of a rotor whose supports "
                         f"leave {free} of its 4 rigid-body motions unrestrained (a free rotor, or one pivoting on a "
                         f"single support): below that speed its dynamic stiffness is singular to rounding "
                         f"(rigid block {smin[i]:.3g} rad^2/s^2 against the tolerance {tol:.3g}); got {omega[i]!r} "
                         f"(at index {i}). Support the rotor at two or more places, or ask for higher speeds")

    def __repr__(self):
        return (f"RotorSystem({self.rotor!r}, {len(self.supports)} supports, {len(self.unbalances)} unbalances, "
                f"{self.n_composed} DOFs)")

    # ------------------------------------------------------------------ loads
    def unbalance_force(self, omega):
        """Unbalance force phasors on the rotor DOFs, (nf, n) complex [N].

        Notebook: 06_modal_response.ipynb
        """
        omega = checks.speeds("omega", omega)
        F = np.zeros((len(omega), self.n), dtype=complex)
        w2 = omega ** 2
        for ub in self.unbalances:
            node = self.rotor.node_at(ub.position)
            a = ub.magnitude * np.exp(1j * ub.phase) * w2
            u, w = self.rotor.translation_dofs(node)
            F[:, u] += -1j * a
            F[:, w] += a
        return F

    def applied_force_magnitude(self, omega):
        """|sum_k m_k e_k Omega^2 e^{i phi_k}| [N]: the denominator of the transmissibility."""
        omega = checks.speeds("omega", omega)
        s = sum(ub.magnitude * np.exp(1j * ub.phase) for ub in self.unbalances)
        return np.abs(s) * omega ** 2

    def check_net_unbalance(self, what="transmissibility"):
        """Raise ValueError unless the unbalances have a non-zero resultant |sum m_k e_k e^{i phi_k}|
        (the denominator of the transmissibility: without it the ratio is infinite)."""
        if not self.unbalances:
            checks.error(f"{what} needs an unbalance load: the system has none (unbalances [kg m] is empty), "
                         "so the ratio to the applied force would be infinite")
        s = abs(sum(ub.magnitude * np.exp(1j * ub.phase) for ub in self.unbalances))
        if s <= 1e-12 * sum(ub.magnitude for ub in self.unbalances):
            checks.error(f"{what} needs a net unbalance: |sum m_k e_k e^(i phi_k)| [kg m] must be > 0; got {float(s)!r} "
                         "(the unbalances cancel, so the ratio to the applied force would be infinite)")

    # ------------------------------------------------------------------ composed matrices
    def support_stiffness_blocks(self, omega, spin=None):
        """Condensed support stiffnesses (nf, s, 2, 2) [N/m] (GEP, Eq. (10))."""
        if not self.supports:
            return np.zeros((len(checks.speeds("omega", omega)), 0, 2, 2), dtype=complex)
        return np.stack([s.dynamic_stiffness(omega, spin) for _, s in self.supports], axis=1)

    def k_eq_matrix(self, omega, spin=None):
        """K_eq(Omega) on the rotor DOFs, (nf, n, n) [N/m] (Eq. (29))."""
        omega = checks.speeds("omega", omega)
        Ke = np.zeros((len(omega), self.n, self.n), dtype=complex)
        blocks = self.support_stiffness_blocks(omega, spin)
        for j, (node, _) in enumerate(self.supports):
            d = self.rotor.translation_dofs(node)
            Ke[:, d[:, None], d] += blocks[:, j]
        return Ke

    def composed_matrices(self, omega, spin=None):
        """DOF-addition system, Eq. (6)-(9), (11): (M_c, G1_c, K_c(omega)).

        M_c, G1_c: (N, N) real; K_c: (nf, N, N) complex, N = n + 2 * (internal masses).

        Notebook: 04_support_models.ipynb
        """
        omega = checks.speeds("omega", omega)
        return self._compose(omega.shape, lambda sup: sup.spring_values(omega, spin))

    def composed_laplace(self, s, spin=0.0):
        """DOF-addition matrices continued to complex s: (M_c, G_c, K_c(s)).

        The free vibration q(t) = q e^{s t} of the composed system (Eq. (6)-(9)) obeys
        T_c(s) q = [s^2 M_c + s spin G_c + K_c(s)] q = 0, where K_c(s) holds the rotor
        stiffness and every spring's ``laplace(s, spin)`` (viscous damping included as s C);
        K_c(i Omega) is the K_c of :meth:`composed_matrices`.

        Parameters
        ----------
        s : complex or array_like
            Laplace variable(s) [1/s].
        spin : float
            Spin speed [rad/s], >= 0.

        Returns
        -------
        M_c, G_c : ndarray (N, N)
            Real mass [kg] and gyroscopic-per-unit-spin [kg m^2] matrices.
        K_c : ndarray, shape s.shape + (N, N)
            Complex stiffness [N/m].

        Notebook: 11_stability.ipynb
        """
        s = checks.finite_complex("s", s, "1/s")
        return self._compose(s.shape, lambda sup: sup.spring_laplace(s, spin))

    def chain_dofs(self, j: int) -> list:
        """The DOFs support ``j``'s springs join, node outward: [(u, w) of its rotor node, (x, z) of
        each internal mass]; spring i joins entry i to entry i + 1 (the last one to the frame).

        Examples
        --------
        >>> s = rotor_example()
        >>> [d.tolist() for d in s.chain_dofs(0)]             # a bearing on node 2: no internal mass
        [[8, 9]]

        Notebook: 04_support_models.ipynb
        """
        j = checks.integer("j", j, 0, len(self.supports) - 1)
        node, sup = self.supports[j]
        idof = self.internal_dofs[j]
        return [self.rotor.translation_dofs(node)] + [idof[i] for i in range(sup.n_internal)]

    def _compose(self, batch, spring_values):
        """The DOF-addition matrices (M_c, G_c, K_c) with K_c of shape batch + (N, N): the one assembly
        of the supports' chains behind :meth:`composed_matrices` (real frequencies) and
        :meth:`composed_laplace` (complex s). ``spring_values(support)`` gives that support's springs,
        each of shape batch + (2, 2) [N/m]."""
        N, n = self.n_composed, self.n
        Mc, Gc = np.zeros((N, N)), np.zeros((N, N))
        Mc[:n, :n], Gc[:n, :n] = self.rotor.M, self.rotor.G
        Kc = np.zeros(tuple(batch) + (N, N), dtype=complex)
        Kc[..., :n, :n] = self.rotor.K
        for j, (_, sup) in enumerate(self.supports):
            chain = self.chain_dofs(j)
            for i, k in enumerate(spring_values(sup)):
                a = chain[i]
                Kc[..., a[:, None], a] += k
                if i + 1 < len(chain):
                    b = chain[i + 1]
                    Kc[..., b[:, None], b] += k
                    Kc[..., a[:, None], b] -= k
                    Kc[..., b[:, None], a] -= k
            for i, m in enumerate(sup.masses):
                b = chain[i + 1]
                Mc[b, b] += m
        return Mc, Gc, Kc

    def probe_dofs(self, position):
        """(u, w) DOF indices of the node at ``position`` [m] (give it in ``probes=`` if the mesh has no node there)."""
        node = self.rotor.node_at(position, what="probe position")
        return self.rotor.translation_dofs(node)

    def weight_shares(self, g=None):
        """Static load [N] each support carries (gravity along -z), from a static FE solution on
        stiff supports. Returns an array in support order.

        Notebook: 08_optimization.ipynb
        """
        if not self.supports:
            return np.zeros(0)
        K = self.rotor.K.copy()
        kstiff = 1e4 * np.max(np.abs(np.diag(K)))
        for node, _ in self.supports:
            d = self.rotor.translation_dofs(node)
            K[d, d] += kstiff
        f = self.rotor.gravity_load(g)
        q = np.linalg.solve(K, f)
        return np.array([-kstiff * q[self.rotor.translation_dofs(node)[1]] for node, _ in self.supports])

    def static_sag(self, g=None):
        """Static sag [m] of each support under its weight share and its own weight (rubbery limit
        G -> G0): :meth:`rotorlib.supports.ChainSupport.static_deflection` -- spring j carries the
        share plus the weight of the support's masses between it and the rotor.

        Notebook: 12_design_for_service.ipynb
        """
        shares = self.weight_shares(g)
        return np.array([s.static_deflection(sh, g) for sh, (_, s) in zip(shares, self.supports)])


def rotor_example():
    """A general rotor for examples and tests: the README's stepped steel shaft on two bearings.

    A 1.2 m shaft (40 / 60 / 40 mm sections, 0.3 + 0.6 + 0.3 m), discs of 250 mm x 40 mm at
    0.45 m and 300 mm x 30 mm at 0.75 m, 12 elements; two anisotropic bearings at 0.1 and
    1.1 m (k_xx = 5e7, k_zz = 8e7 N/m, c_xx = 500, c_zz = 800 N s/m); an unbalance of
    1e-4 kg m at 0.45 m; a probe at 0.6 m. The nodes of the bearings, the unbalance and the
    probe are added by :class:`RotorSystem`.

    Returns
    -------
    RotorSystem

    Examples
    --------
    >>> system = rotor_example()
    >>> system.rotor.n_elements, len(system.supports), system.probes
    (12, 2, (0.6,))

    Notebook: 03_rotor_model.ipynb
    """
    from .supports import LinearBearing
    from .rotor import Disc, ShaftSection
    shaft = [ShaftSection(length=0.3, outer_diameter=0.04), ShaftSection(length=0.6, outer_diameter=0.06),
             ShaftSection(length=0.3, outer_diameter=0.04)]
    discs = [Disc(position=0.45, outer_diameter=0.25, thickness=0.04),
             Disc(position=0.75, outer_diameter=0.30, thickness=0.03)]
    bearing = LinearBearing(kxx=5e7, kzz=8e7, cxx=500.0, czz=800.0)
    return RotorSystem(Rotor(shaft, discs, n_elements=12), [(0.1, bearing), (1.1, bearing)],
                       [Unbalance(position=0.45, magnitude=1e-4, phase=0.0)], probes=[0.6])
