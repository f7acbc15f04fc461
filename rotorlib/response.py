"""Unbalance response under the simplified Campbell (spin = excitation frequency).

Four routes to the same answer:

* :func:`response_direct` -- the DOF-addition system (Eq. (25)) solved directly per speed;
* :func:`response_modal_dof` -- the paper's modal route for DOF addition, Eq. (26)-(28):
  new left/right modes of the composed system at every frequency;
* :func:`response_gep_modal` -- GEP in the primary system's modal basis, Eq. (33)-(36),
  optionally truncated;
* :class:`LowRankGEP` -- exact GEP: the primary system is solved once per speed and a
  support design changes only an r x r system per speed (Woodbury identity), r = 2 x supports.

Notebooks: 06_modal_response.ipynb, 07_gep_response.ipynb
"""
import weakref
from dataclasses import dataclass
from typing import NamedTuple

import numpy as np
import scipy.linalg as sla
from numpy.typing import ArrayLike

from . import _bits, checks
from .system import RotorSystem
from .threads import single_threaded

DEFAULT_REFERENCE = 1e7 * (1 + 0.2j)  #: N/m, reference spring of the primary system
DIRECT_CHUNK = 100  #: speeds per batched solve in response_direct(method="dense")
BANDED_CHUNK = 32  #: speeds whose band storage response_direct(method="banded") holds at once


@dataclass
class Response:
    """Unbalance response at some DOFs.

    Attributes
    ----------
    omega : ndarray (nf,)
        Speeds [rad/s] (spin = excitation).
    q : ndarray (nf, n_out)
        Complex displacement phasors [m] at the requested DOFs.
    dofs : ndarray (n_out,)
        Their global indices.

    Notebook: 06_modal_response.ipynb
    """

    omega: np.ndarray
    q: np.ndarray
    dofs: np.ndarray

    @property
    def amplitude(self) -> np.ndarray:
        return np.abs(self.q)

    @property
    def phase(self) -> np.ndarray:
        return np.angle(self.q)


def _dynamic_matrix(M, G1, K, omega):
    """Z(Omega) = K(Omega) - Omega^2 (M - i G1)  (Eq. (25)), batched over omega."""
    Mhat = M - 1j * G1
    return K - (omega ** 2)[:, None, None] * Mhat


def _check_system(system):
    return checks.instance("system", system, RotorSystem)


def _compatible(a, b):
    """True when systems a and b share the rotor, the support nodes and the unbalances."""
    ra, rb = a.rotor, b.rotor
    same_rotor = ra is rb or (ra.n_dof == rb.n_dof and all(np.array_equal(x, y) for x, y in
                                                           ((ra.M, rb.M), (ra.K, rb.K), (ra.G, rb.G))))
    return same_rotor and np.array_equal(a.support_dofs, b.support_dofs) and a.unbalances == b.unbalances


def _outputs(system, probe, dofs, n_max=None):
    n_max = system.n if n_max is None else n_max
    if dofs is not None:
        d = np.atleast_1d(checks.finite("dofs", dofs, "-"))
        if d.ndim != 1 or d.size == 0 or np.any(d != np.round(d)) or np.any(d < 0) or np.any(d >= n_max):
            checks.fail("dofs", "-", f"be a 1-D list of integer DOF indices in [0, {n_max - 1}]", repr(dofs))
        return d.astype(int)
    if probe is None:
        return np.arange(system.n)
    return system.probe_dofs(probe)


class BandedLayout:
    """A DOF order that keeps the composed (DOF-addition) system banded, and its band storage.

    ``RotorSystem.composed_matrices`` appends the supports' internal DOFs after the rotor
    DOFs, which couples the last rows to the support nodes and breaks the band. Here each
    support's internal DOFs are placed right after the 4 DOFs of its node, so every
    coupling (shaft elements, the spring chain node -- mass 0 -- mass 1 ...) stays within
    ``bandwidth`` of the diagonal: 11 for the bare rotor (3-node elements), 11 + 2 x
    (internal masses of a support) with supports. The permutation is exact (a relabelling
    of the same DOF-addition system, Eq. (6)-(9)).

    Parameters
    ----------
    system : RotorSystem

    Attributes
    ----------
    order : ndarray (N,)
        Composed-system DOF held at each banded position.
    position : ndarray (N,)
        Banded position of each composed-system DOF (inverse of ``order``).
    bandwidth : int
        Half bandwidth kl = ku [-].

    Examples
    --------
    >>> from rotorlib.paper import cases
    >>> lay = BandedLayout(cases.system("didactic", "ve", design=(5e-3, 5e-3, 5.0)))
    >>> lay.bandwidth, len(lay.order) == lay.n
    (15, True)

    Notebook: 06_modal_response.ipynb
    """

    def __init__(self, system):
        _check_system(system)
        self.system = system
        r = system.rotor
        self.n = system.n_composed
        internal = {node: idof.reshape(-1) for (node, _), idof in zip(system.supports, system.internal_dofs)}
        order = []
        for node in range(r.n_nodes):
            order.extend(r.node_dofs(node))
            order.extend(internal.get(node, ()))
        self.order = np.asarray(order, dtype=int)
        self.position = np.empty_like(self.order)
        self.position[self.order] = np.arange(self.n)
        # rotor band pattern (shaft elements, discs) in composed numbering
        ri, rj = np.nonzero((r.M != 0) | (r.K != 0) | (r.G != 0))
        # support chains: node (u, w) -- internal 0 (x, z) -- internal 1 ... full 2x2 couplings
        ci, cj = [], []
        for (node, s), idof in zip(system.supports, system.internal_dofs):
            chain = [r.translation_dofs(node)] + [idof[j] for j in range(s.n_internal)]
            for a in range(len(chain)):
                for b in range(max(a - 1, 0), min(a + 2, len(chain))):
                    ii, jj = np.meshgrid(chain[a], chain[b], indexing="ij")
                    ci.append(ii.ravel())
                    cj.append(jj.ravel())
        self._rotor_ij = (ri, rj)
        self._const = None
        allp = self.position[np.concatenate([ri] + ci)] - self.position[np.concatenate([rj] + cj)]
        self.bandwidth = int(np.max(np.abs(allp))) if allp.size else 0
        self.rows = 2 * self.bandwidth + self.bandwidth + 1   # LAPACK gbsv storage (kl extra rows)

    def band_index(self, i, j):
        """(row, column) in LAPACK gbsv band storage of composed entries (i, j)."""
        pi, pj = self.position[np.asarray(i)], self.position[np.asarray(j)]
        b = self.bandwidth
        if np.any(np.abs(pi - pj) > b):
            checks.error("i, j must index entries inside the band of the composed system (|position i - position j| "
                         f"<= bandwidth {b}); got a distance {int(np.max(np.abs(pi - pj)))}")
        return 2 * b + pi - pj, pj

    def to_band(self, A):
        """Band storage (rows, N) of a composed (N, N) matrix (entries outside the band must be zero)."""
        A = np.asarray(A)
        b, N = self.bandwidth, self.n
        P = A[np.ix_(self.order, self.order)]
        ab = np.zeros((self.rows, N), dtype=np.result_type(A.dtype, complex))
        for k in range(-b, b + 1):          # diagonal k: P[i, i + k] -> ab[2b - k, i + k]
            d = np.diagonal(P, k)
            if k >= 0:
                ab[2 * b - k, k:] = d
            else:
                ab[2 * b - k, :N + k] = d
        return ab

    def _constant_band(self):
        """Rotor K and M - i G in transposed band storage (N, rows), computed once."""
        if self._const is None:
            r = self.system.rotor
            ri, rj = self._rotor_ij
            rows, cols = self.band_index(ri, rj)
            kt = np.zeros((self.n, self.rows), dtype=complex)
            mt = np.zeros((self.n, self.rows), dtype=complex)
            kt[cols, rows] = r.K[ri, rj]
            mt[cols, rows] = r.M[ri, rj] - 1j * r.G[ri, rj]
            springs = []
            for (node, s), idof in zip(self.system.supports, self.system.internal_dofs):
                chain = [r.translation_dofs(node)] + [idof[j] for j in range(s.n_internal)]
                for j in range(len(s.springs)):
                    a = chain[j]
                    pairs = [(a, a, 1.0)]
                    if j + 1 < len(chain):
                        b = chain[j + 1]
                        pairs += [(b, b, 1.0), (a, b, -1.0), (b, a, -1.0)]
                    for p, q, sign in pairs:
                        ii, jj = np.meshgrid(p, q, indexing="ij")
                        br, bc = self.band_index(ii.ravel(), jj.ravel())
                        springs.append((s, j, bc, br, sign))
                for j, m in enumerate(s.masses):
                    br, bc = self.band_index(idof[j], idof[j])
                    mt[bc, br] += m
            self._const = kt, mt, springs
        return self._const

    def dynamic_band(self, omega):
        """Z_c(Omega) = K_c(Omega) - Omega^2 (M_c - i G_c) in band storage, (nf, N, rows) complex.

        Eq. (25) on the DOF-addition system, assembled without the dense (nf, N, N) matrices:
        the rotor part once, the support springs per speed (spin = excitation). Stored
        transposed per speed: ``out[f].T`` is the Fortran-ordered (rows, N) array of LAPACK's
        band storage, entry (i, j) of the permuted matrix at row 2 b + i - j, column j.
        """
        omega = checks.speeds("omega", omega)
        kt, mt, springs = self._constant_band()
        Z = (omega ** 2)[:, None, None] * mt[None]
        np.subtract(kt[None], Z, out=Z)
        values = {}
        for s, j, bc, br, sign in springs:
            if id(s) not in values:
                values[id(s)] = s.spring_values(omega)
            k = values[id(s)][j].reshape(len(omega), 4)
            Z[:, bc, br] += k if sign > 0 else -k
        return Z


_LAYOUTS: "weakref.WeakKeyDictionary[RotorSystem, BandedLayout]" = weakref.WeakKeyDictionary()


def banded_layout(system: RotorSystem) -> "BandedLayout":
    """The :class:`BandedLayout` of a system, built once per RotorSystem object and cached.

    Notebook: 06_modal_response.ipynb
    """
    lay = _LAYOUTS.get(system)
    if lay is None:
        lay = _LAYOUTS[system] = BandedLayout(system)
    return lay


_zgbsv = sla.get_lapack_funcs("gbsv", dtype=complex)


def _solve_band(lay, zt, rhs):
    """Solve one banded system; zt (N, rows) C-ordered (its .T is the Fortran band storage), rhs (N,) or (N, k)."""
    b = lay.bandwidth
    _, _, x, info = _zgbsv(b, b, zt.T, rhs, overwrite_ab=True, overwrite_b=True)
    if info > 0:
        checks.error("the dynamic stiffness is singular at a speed omega [rad/s] of the grid (an undamped "
                     "resonance falls exactly on it); add damping or move the grid")
    return x


@single_threaded
def response_direct(system: RotorSystem, omega: ArrayLike, probe: float | None = None, dofs: ArrayLike | None = None,
                    method: str = "banded") -> "Response":
    """Route (2): DOF addition (Eq. (6)-(9), (25)) solved directly at each speed.

    Parameters
    ----------
    system : RotorSystem
    omega : array_like
        Speeds [rad/s], >= 0.
    probe : float, optional
        Position [m] of the output node (u, w); default all rotor DOFs.
    dofs : array_like of int, optional
        Explicit composed-system DOFs to return (overrides ``probe``).
    method : {'banded', 'dense'}
        'banded' (default): the composed system with each support's internal DOFs next to its
        node (:class:`BandedLayout`) is banded; one banded LU per speed, memory
        O(N x bandwidth) per speed. 'dense': the dense batched LU of the (N, N) matrices
        (the reference; ~30x slower and O(N^2) memory per speed).

    Returns
    -------
    Response

    Examples
    --------
    >>> import numpy as np
    >>> from rotorlib.paper import cases
    >>> s = cases.system("didactic", "ve", design=(5e-3, 5e-3, 5.0))
    >>> w = np.linspace(100.0, 1500.0, 50)
    >>> a = response_direct(s, w, probe=0.4)
    >>> b = response_direct(s, w, probe=0.4, method="dense")
    >>> bool(np.max(np.abs(a.q - b.q)) < 1e-10 * np.max(np.abs(b.q)))
    True
    >>> from rotorlib import rotor_example
    >>> resp = response_direct(rotor_example(), np.linspace(100.0, 1000.0, 10), probe=0.6)
    >>> resp.q.shape                                      # speeds x (u, w) at the probe
    (10, 2)
    >>> round(float(resp.amplitude.max()) * 1e6, 2)       # um
    12.05

    Notebook: 06_modal_response.ipynb
    """
    _check_system(system)
    omega = checks.speeds("omega", omega)
    system.check_restrained(omega, "the response")
    checks.one_of("method", method, ("banded", "dense"))
    out = _outputs(system, probe, dofs, n_max=system.n_composed)
    q = np.empty((len(omega), len(out)), dtype=complex)
    if method == "dense":
        for a in range(0, len(omega), DIRECT_CHUNK):       # chunks bound the memory of the batched solve
            w = omega[a:a + DIRECT_CHUNK]
            Mc, Gc, Kc = system.composed_matrices(w)
            F = np.zeros((len(w), system.n_composed), dtype=complex)
            F[:, :system.n] = system.unbalance_force(w)
            q[a:a + DIRECT_CHUNK] = np.linalg.solve(_dynamic_matrix(Mc, Gc, Kc, w), F[..., None])[..., 0][:, out]
    else:
        lay = banded_layout(system)
        pos_out = lay.position[out]
        pos_rotor = lay.position[:system.n]
        for a in range(0, len(omega), BANDED_CHUNK):      # chunks bound the memory of the band storage
            w = omega[a:a + BANDED_CHUNK]
            Z = lay.dynamic_band(w)
            F = np.zeros((len(w), system.n_composed), dtype=complex)
            F[:, pos_rotor] = system.unbalance_force(w)
            for i in range(len(w)):
                q[a + i] = _solve_band(lay, Z[i], F[i])[pos_out]
    if not np.all(np.isfinite(q)):
        checks.fail("omega", "rad/s", "stay in a physical range", f"up to {float(np.max(omega))!r}",
                    note=" (response_direct: the response overflowed, non-finite)")
    return Response(omega, q, out)


def _normalised_modes(K, Mhat):
    """Right/left eigenvectors of Lambda Mhat Theta = K Theta, scaled so Psi^T Mhat Theta = I."""
    lam, Psi, Theta = sla.eig(K, Mhat, left=True, right=True)
    Psi = Psi.conj()  # scipy returns vl with vl^H A = lam vl^H B; we want Psi^T A = lam Psi^T B
    scale = np.einsum("ij,ik,kj->j", Psi, Mhat, Theta)
    Psi = Psi / scale
    return lam, Theta, Psi


@single_threaded
def response_modal_dof(system: RotorSystem, omega: ArrayLike, probe: float | None = None,
                       dofs: ArrayLike | None = None) -> "Response":
    """Route (1): the paper's DOF-addition modal route, Eq. (26)-(28).

    At every speed the composed system's modes are recomputed (K_c depends on Omega),
    then Q_c = Theta D^-1 Psi^T F_c with D = -Omega^2 Psi^T Mhat Theta + Psi^T K_c Theta.
    Slow by design: this is what the paper's GEP avoids.

    Notebook: 06_modal_response.ipynb
    """
    _check_system(system)
    omega = checks.speeds("omega", omega)
    system.check_restrained(omega, "the response")
    out = _outputs(system, probe, dofs, n_max=system.n_composed)
    Mc, Gc, Kc = system.composed_matrices(omega)
    Mhat = Mc - 1j * Gc
    Minv = np.linalg.inv(Mhat)
    F = np.zeros((len(omega), system.n_composed), dtype=complex)
    F[:, :system.n] = system.unbalance_force(omega)
    q = np.zeros((len(omega), len(out)), dtype=complex)
    for i, w in enumerate(omega):
        # right eigenvectors of Lambda Mhat Theta = K_c Theta; the left ones, normalised so
        # that Psi^T Mhat Theta = I, are Psi^T = Theta^-1 Mhat^-1 (then Psi^T K_c Theta = Lambda)
        lam, Theta = np.linalg.eig(Minv @ Kc[i])
        PsiT = np.linalg.solve(Theta, Minv)
        d = lam - w ** 2                      # D(Omega) = -Omega^2 I + Lambda, Eq. (28)
        q[i] = Theta[out] @ ((PsiT @ F[i]) / d)
    return Response(omega, q, out)


class PrimarySystem:
    """The primary system of GEP: rotor + reference springs k_ref at the support DOFs (Fig. 6a).

    A free-free rotor has rigid-body modes; reference springs (complex: lightly damped)
    remove them, keep the primary system regular at every real speed, and make modal
    truncation converge faster. K_eq is then applied as K_eq - k_ref (exact).

    Parameters
    ----------
    system : RotorSystem
    reference_stiffness : complex
        k_ref [N/m] on u and w of every support node (|k_ref| > 0).

    Notebook: 07_gep_response.ipynb
    """

    def __init__(self, system: RotorSystem, reference_stiffness: complex = DEFAULT_REFERENCE) -> None:
        checks.instance("system", system, RotorSystem)
        kr = checks.complex_scalar("reference_stiffness", reference_stiffness, "N/m")
        if not system.supports:
            checks.fail("system", None, "have at least one support", "a system without supports",
                        note=": the GEP primary system puts its reference springs on the support DOFs (use "
                             "response_direct for a free-free rotor)")
        if not np.isfinite(kr) or abs(kr) == 0 or kr.real <= 0 or abs(kr) > checks.LIMITS["N/m"][1]:
            checks.fail("reference_stiffness", "N/m", "be finite with a positive real part and a magnitude "
                        f"<= {checks.LIMITS['N/m'][1]!r}", repr(kr))
        self.system = system
        self.k_ref = kr
        r = system.rotor
        self.M, self.G1 = r.M, r.G
        self.K = r.K.astype(complex)
        sd = system.support_dofs
        self.K[sd, sd] += kr
        self.Mhat = self.M - 1j * self.G1
        self._modes: tuple[np.ndarray, np.ndarray, np.ndarray] | None = None

    @single_threaded
    def modes(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(lam, Theta, Psi) of Eq. (31)-(32), sorted by |lam|, Psi^T Mhat Theta = I."""
        if self._modes is None:
            lam, Theta, Psi = _normalised_modes(self.K, self.Mhat)
            order = np.argsort(np.abs(lam))
            self._modes = lam[order], Theta[:, order], Psi[:, order]
        return self._modes

    def biorthogonality_defect(self) -> tuple[float, float]:
        """max |Psi^T Mhat Theta - I| and max offdiag |Psi^T K Theta| / max |lam| (should be ~1e-12)."""
        lam, Theta, Psi = self.modes()
        A = Psi.T @ self.Mhat @ Theta
        B = Psi.T @ self.K @ Theta
        off = B - np.diag(np.diag(B))
        return float(np.max(np.abs(A - np.eye(len(lam))))), float(np.max(np.abs(off)) / np.max(np.abs(lam)))

    def banded(self, omega: ArrayLike) -> tuple[np.ndarray, np.ndarray, int]:
        """Z_p(Omega) = K_p - Omega^2 Mhat in LAPACK banded storage, (nf, 2*b+1, n)."""
        n = self.K.shape[0]
        b = 11  # 3-node elements, 4 DOFs per node: couplings within 12 consecutive DOFs
        Z0 = self.K
        ab_K = np.zeros((2 * b + 1, n), dtype=complex)
        ab_M = np.zeros((2 * b + 1, n), dtype=complex)
        for k in range(-b, b + 1):
            dK, dM = np.diagonal(Z0, k), np.diagonal(self.Mhat, k)
            if k >= 0:
                ab_K[b - k, k:] = dK
                ab_M[b - k, k:] = dM
            else:
                ab_K[b - k, :n + k] = dK
                ab_M[b - k, :n + k] = dM
        return ab_K, ab_M, b

    def solve(self, omega: np.ndarray, rhs: np.ndarray) -> np.ndarray:
        """Solve Z_p(Omega_i) X_i = rhs_i for every speed (banded LU). rhs: (nf, n, k)."""
        ab_K, ab_M, b = self.banded(omega)
        X = np.empty(rhs.shape, dtype=complex)
        for i, w in enumerate(omega):
            X[i] = sla.solve_banded((b, b), ab_K - w * w * ab_M, rhs[i], check_finite=False)
        return X


@single_threaded
def response_gep_modal(system: RotorSystem, omega: ArrayLike, probe: float | None = None, dofs: ArrayLike | None = None,
                       n_modes: int | None = None, max_frequency: float | None = None,
                       reference_stiffness: complex = DEFAULT_REFERENCE, primary: "PrimarySystem | None" = None,
                       residual: bool = False) -> "Response":
    """Route (3): GEP in the primary system's modal basis, Eq. (33)-(36).

    D(Omega) = -Omega^2 I + Lambda + Psi^T (K_eq(Omega) - K_ref) Theta, Q = Theta D^-1 Psi^T F.

    Parameters
    ----------
    system : RotorSystem
    omega : array_like
        Speeds [rad/s].
    probe, dofs : see :func:`response_direct` (rotor DOFs only).
    n_modes : int, optional
        Keep the n_modes lowest modes (by |lambda|). Default: all (exact).
    max_frequency : float, optional
        Keep the modes with sqrt|lambda| <= max_frequency [rad/s] (the paper keeps the modes
        in the band of interest). Ignored if n_modes is given.
    reference_stiffness : complex
        k_ref [N/m] of the primary system (see :class:`PrimarySystem`).
    residual : bool
        Beyond the paper: add the static residual flexibility of the dropped modes,
        R = K_p^-1 - Theta_k Lambda_k^-1 Psi_k^T, to the primary receptance
        H(Omega) ~ Theta_k (Lambda_k - Omega^2)^-1 Psi_k^T + R, and apply the supports by the
        Woodbury identity (as in :class:`LowRankGEP`). Much faster convergence under truncation.

    Notebook: 07_gep_response.ipynb
    """
    _check_system(system)
    omega = checks.speeds("omega", omega)
    system.check_restrained(omega, "the response")
    out = _outputs(system, probe, dofs)
    if primary is not None and not (isinstance(primary, PrimarySystem) and _compatible(primary.system, system)):
        checks.fail("primary", None, "be a PrimarySystem built on the same rotor and support nodes as system",
                    type(primary).__name__ if not isinstance(primary, PrimarySystem) else "one built on another system")
    prim = primary if primary is not None else PrimarySystem(system, reference_stiffness)
    if max_frequency is not None:
        max_frequency = checks.positive_scalar("max_frequency", max_frequency, "rad/s")
    if not isinstance(residual, (bool, np.bool_)):
        checks.fail("residual", None, "be True or False", checks.describe(residual), kind=checks.InputTypeError)
    lam, Theta, Psi = prim.modes()
    if n_modes is not None:
        keep = np.arange(checks.integer("n_modes", n_modes, 1, len(lam)))
    elif max_frequency is not None:
        keep = np.nonzero(np.sqrt(np.abs(lam)) <= max_frequency)[0]
        if len(keep) == 0:
            checks.error(f"max_frequency [rad/s] keeps no mode (the lowest primary mode is at "
                         f"{float(np.sqrt(np.min(np.abs(lam)))):.6g} rad/s); raise it; got {max_frequency!r}")
    else:
        keep = np.arange(len(lam))
    lam, Theta, Psi = lam[keep], Theta[:, keep], Psi[:, keep]
    sd = system.support_dofs
    S = system.support_stiffness_blocks(omega)  # (nf, s, 2, 2)
    s = len(system.supports)
    Sfull = np.zeros((len(omega), 2 * s, 2 * s), dtype=complex)
    for j in range(s):
        Sfull[:, 2 * j:2 * j + 2, 2 * j:2 * j + 2] = S[:, j] - prim.k_ref * np.eye(2)
    F = system.unbalance_force(omega)
    if residual:
        R = np.linalg.inv(prim.K) - (Theta / lam) @ Psi.T                # static residual flexibility
        inv = 1.0 / (lam[None, :] - (omega ** 2)[:, None])                # (nf, m)
        rows = np.concatenate([sd, out])
        TR, PU = Theta[rows], Psi[sd]
        Hcols = np.einsum("ra,fa,ua->fru", TR, inv, PU) + R[rows][:, sd]  # H[rows, U]  (nf, r+o, r)
        hF = np.einsum("ra,fa,fa->fr", TR, inv, F @ Psi) + F @ R[rows].T    # H[rows, :] F (nf, r+o)
        r = len(sd)
        A = np.eye(r) + Hcols[:, :r] @ Sfull
        xU = np.linalg.solve(A, hF[:, :r, None])[..., 0]
        q = hF[:, r:] - (Hcols[:, r:] @ (Sfull @ xU[..., None]))[..., 0]
        return Response(omega, q, out)
    PU, TU = Psi[sd], Theta[sd]                                  # (r, m)
    D = PU.T @ (Sfull @ TU)                                      # Psi_U^T S Theta_U (nf, m, m): two batched products
    D[:, np.arange(len(lam)), np.arange(len(lam))] += lam[None, :] - (omega ** 2)[:, None]
    p = np.linalg.solve(D, (F @ Psi)[..., None])[..., 0]
    return Response(omega, p @ Theta[out].T, out)


class ForwardCoefficients(NamedTuple):
    """Forward-whirl receptances of the primary system on a speed grid, two support nodes (0, 1).

    With the forward coordinate y_j = e_f^H (u_j, w_j), e_f = (-i, 1)/sqrt(2), of support node j:
    ``hjk`` (nf,) [m/N] is the forward receptance y_j / f_k, ``gj`` (nf,) [m] the unbalance response
    y_j of the primary system, ``oj`` (o, nf) [m/N] the output DOFs' response to a forward unit force
    at support j. A design with support stiffnesses s_j = k_eq,j - k_ref then gives
    (I + H diag(s)) y = g and q = h0 - sum_j oj s_j y_j (exact for an isotropic rotor).

    Notebook: 07_gep_response.ipynb
    """

    h00: np.ndarray
    h01: np.ndarray
    h10: np.ndarray
    h11: np.ndarray
    g0: np.ndarray
    g1: np.ndarray
    o0: np.ndarray
    o1: np.ndarray


LOWRANK_MAX_BYTES = 2 * 2 ** 30   #: most memory [bytes] a LowRankGEP set-up may allocate (2 GiB)
_SOLVES: list = []    #: the last few primary solves of LowRankGEP set-ups: (K_p, Mhat, omega, support DOFs, F, X), read-only
_SOLVES_KEPT = 2


def _primary_solve(primary: "PrimarySystem", omega: np.ndarray, sd: np.ndarray, F: np.ndarray) -> np.ndarray:
    """The primary solves of a LowRankGEP set-up, X_i = Z_p(Omega_i)^-1 [U, F_i] (nf, n, r + 1) for the unit
    columns U of the support DOFs ``sd`` and the unbalance forces F (nf, n), kept for the next set-up with the
    same inputs bit for bit (an objective's solver on the probe and the response solver on every DOF share the
    primary system, the grid and the loads: the same banded solves on the same numbers give the same numbers)."""
    cache = type(primary).solve is PrimarySystem.solve          # another solve: not this cache's business
    if cache:
        for K, Mhat, w, d, f, X in _SOLVES:
            if (_bits.same(w, omega) and _bits.same(d, sd) and _bits.same(K, primary.K)
                    and _bits.same(Mhat, primary.Mhat) and _bits.same(f, F)):
                return X
    nf, n, r = len(omega), primary.K.shape[0], len(sd)
    rhs = np.zeros((nf, n, r + 1), dtype=complex)
    rhs[:, sd, np.arange(r)] = 1.0
    rhs[:, :, r] = F
    X = primary.solve(omega, rhs)
    if cache:
        entry = tuple(np.array(a) for a in (primary.K, primary.Mhat, omega, sd, F)) + (X,)
        for a in entry:
            a.setflags(write=False)
        if len(_SOLVES) >= _SOLVES_KEPT:
            _SOLVES.pop(0)
        _SOLVES.append(entry)
    return X


class LowRankGEP:
    """Route (4): exact GEP by the Woodbury identity on a fixed speed grid.

    With Z_p(Omega) the primary system (rotor + k_ref at the support DOFs) and
    S(Omega) = K_eq(Omega) - k_ref on the r = 2 s support DOFs (U)::

        q = H F - H U S (I + U^T H U S)^-1 U^T H F,     H = Z_p^-1,

    which is the composed system's response with no truncation. Everything that does not
    depend on the supports -- H_UU = U^T H U, H_OU = O^T H U, g = U^T H F, h0 = O^T H F for the
    output DOFs O -- is computed once per speed in the constructor; a design then costs one
    batched r x r solve over the grid.

    Parameters
    ----------
    system : RotorSystem
        Its supports fix the support nodes (their values are not used).
    omega : array_like
        Speed grid [rad/s] (spin = excitation).
    probe : float, optional
        Output node position [m]; outputs are its (u, w). Default: every rotor DOF.
    dofs : array_like of int, optional
        Explicit output rotor DOFs.
    reference_stiffness : complex
        k_ref [N/m].

    Notebook: 07_gep_response.ipynb
    """

    @single_threaded
    def __init__(self, system: RotorSystem, omega: ArrayLike, probe: float | None = None, dofs: ArrayLike | None = None,
                 reference_stiffness: complex = DEFAULT_REFERENCE) -> None:
        self.system = system
        self.omega = checks.speeds("omega", omega)
        self.primary = PrimarySystem(system, reference_stiffness)
        self.k_ref = self.primary.k_ref
        self.out = _outputs(system, probe, dofs)
        sd = system.support_dofs
        n, r, nf = system.n, len(sd), len(self.omega)
        need = 16.0 * nf * (2 * n * (r + 1) + len(self.out) * (2 * r + 2))   # right-hand sides, solves, kept blocks
        if need > LOWRANK_MAX_BYTES:
            checks.error(f"LowRankGEP would need ~{need / 2 ** 30:.3g} GiB for {nf} speeds x {len(self.out)} output "
                         f"DOFs (limit LOWRANK_MAX_BYTES = {LOWRANK_MAX_BYTES / 2 ** 30:.3g} GiB): omega [rad/s] must "
                         f"have fewer speeds, or ask for fewer outputs (probe [m] or dofs)")
        system.check_restrained(self.omega, "the response")
        X = _primary_solve(self.primary, self.omega, np.asarray(sd), system.unbalance_force(self.omega))
        self.H_UU = np.ascontiguousarray(X[:, sd, :r])     # (nf, r, r)
        self.g = np.ascontiguousarray(X[:, sd, r])          # (nf, r)
        self.H_OU = np.ascontiguousarray(X[:, self.out, :r])  # (nf, o, r)
        self.h0 = np.ascontiguousarray(X[:, self.out, r])     # (nf, o)
        self.r = r
        self._eye = np.eye(r)
        self._setup_forward()

    def _setup_forward(self):
        """Forward-whirl reduction, valid when the rotor is isotropic (checked here).

        For an axisymmetric rotor, H_UU maps the forward-whirl vector e_f = (-i, 1)/sqrt(2)
        of each support node onto forward whirl, and the unbalance load is pure forward
        whirl (u = -i w). With isotropic supports the r x r system then reduces exactly to
        an s x s one in forward coordinates, solved in closed form over the grid.
        """
        s = self.r // 2
        E = np.zeros((self.r, s), dtype=complex)
        for j in range(s):
            E[2 * j:2 * j + 2, j] = np.array([-1j, 1.0]) / np.sqrt(2)
        Hf = np.einsum("ra,frs,sb->fab", E.conj(), self.H_UU, E)
        gf = self.g @ E.conj()
        res_H = np.max(np.abs(self.H_UU @ E - E @ Hf)) / max(np.max(np.abs(self.H_UU)), 1e-300)
        res_g = np.max(np.abs(self.g - gf @ E.T)) / max(np.max(np.abs(self.g)), 1e-300)
        self.forward_residual = float(max(res_H, res_g))
        self.forward_ok = self.forward_residual < 1e-10 and s in (1, 2)
        self._E, self._Hf, self._gf = E, Hf, gf
        self._HOf = self.H_OU @ E                                   # (nf, o, s)
        self._h = None
        if s == 2:
            self._h = ForwardCoefficients(Hf[:, 0, 0], Hf[:, 0, 1], Hf[:, 1, 0], Hf[:, 1, 1], gf[:, 0], gf[:, 1],
                                          self._HOf[:, :, 0].T.copy(), self._HOf[:, :, 1].T.copy())

    @property
    def forward_coefficients(self) -> tuple[np.ndarray, ...] | None:
        """The design-independent forward-whirl coefficients of two isotropic supports on the grid
        (:class:`ForwardCoefficients`), or None when the reduction does not apply
        (``forward_ok`` is False or the system does not have exactly two supports).

        Notebook: 07_gep_response.ipynb
        """
        return self._h if self.forward_ok else None

    @single_threaded
    def solve_blocks(self, S: ArrayLike) -> tuple[np.ndarray, np.ndarray]:
        """Response for support stiffness blocks S (nf, s, 2, 2) [N/m].

        Returns (q_out (nf, o), q_support (nf, r)).
        """
        S = checks.complex_bounded("S", S, "N/m")
        nf, s = len(self.omega), self.r // 2
        if S.shape != (nf, s, 2, 2):
            checks.fail("S", "N/m", f"have shape (n_speeds, n_supports, 2, 2) = {(nf, s, 2, 2)}", f"{S.shape}")
        Sp = np.zeros((nf, self.r, self.r), dtype=complex)
        for j in range(s):
            Sp[:, 2 * j:2 * j + 2, 2 * j:2 * j + 2] = S[:, j] - self.k_ref * np.eye(2)
        A = self._eye + self.H_UU @ Sp
        xU = np.linalg.solve(A, self.g[..., None])[..., 0]
        fU = (Sp @ xU[..., None])[..., 0]
        q = self.h0 - (self.H_OU @ fU[..., None])[..., 0]
        return q, xU

    @single_threaded
    def solve_isotropic(self, k: ArrayLike) -> tuple[np.ndarray, np.ndarray]:
        """Fast path for isotropic supports: k (nf, s) complex scalar stiffnesses [N/m].

        Returns (q_out (nf, o), q_support (nf, r)).
        """
        k = checks.complex_bounded("k", k, "N/m")
        if k.shape != (len(self.omega), self.r // 2):
            checks.fail("k", "N/m", f"have shape (n_speeds, n_supports) = {(len(self.omega), self.r // 2)}",
                        f"{k.shape}")
        if self.forward_ok:
            return self._solve_forward(k)
        sp = np.repeat(k - self.k_ref, 2, axis=1)                # (nf, r)
        A = self._eye + self.H_UU * sp[:, None, :]
        xU = np.linalg.solve(A, self.g[..., None])[..., 0]
        q = self.h0 - np.einsum("for,fr->fo", self.H_OU, sp * xU)
        return q, xU

    def _solve_forward(self, k):
        """Closed-form forward-whirl solve (see :meth:`_setup_forward`)."""
        sf = k - self.k_ref                                      # (nf, s)
        if sf.shape[1] == 1:
            y = self._gf[:, 0] / (1.0 + self._Hf[:, 0, 0] * sf[:, 0])
            f = (sf[:, 0] * y)[:, None]
        else:
            y0, y1, qt = self.forward_two_supports(sf[:, 0], sf[:, 1])
            xU = np.empty((len(y0), 4), dtype=complex)
            xU[:, 0::2] = np.stack([y0, y1], 1) * self._E[0, 0]
            xU[:, 1::2] = np.stack([y0, y1], 1) * self._E[1, 0]
            return qt.T, xU
        q = self.h0 - np.einsum("fos,fs->fo", self._HOf, f)
        xU = y[:, None] * self._E[:, 0][None, :]
        return q, xU

    def forward_two_supports(self, s0: ArrayLike, s1: ArrayLike) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Closed-form 2x2 forward-whirl solve for two isotropic supports.

        s0, s1 : (..., nf) support stiffness minus k_ref [N/m] (any leading batch shape).
        Returns the forward support coordinates y0, y1 (..., nf) and the outputs (..., o, nf).
        """
        if self._h is None:
            checks.error(f"forward_two_supports needs a system with exactly two supports; this one has {self.r // 2} "
                         "(use solve_blocks)")
        s0, s1 = checks.complex_bounded("s0", s0, "N/m"), checks.complex_bounded("s1", s1, "N/m")
        for name, v in (("s0", s0), ("s1", s1)):
            if v.ndim == 0 or v.shape[-1] != len(self.omega):
                checks.fail(name, "N/m", f"have shape (..., {len(self.omega)}) (a value per grid speed)",
                            f"shape {v.shape}")
        h00, h01, h10, h11, g0, g1, o0, o1 = self._h
        a00, a01, a10, a11 = 1.0 + h00 * s0, h01 * s1, h10 * s0, 1.0 + h11 * s1
        det = a00 * a11 - a01 * a10
        y0 = (a11 * g0 - a01 * g1) / det
        y1 = (a00 * g1 - a10 * g0) / det
        q = self.h0.T - (o0 * (s0 * y0)[..., None, :] + o1 * (s1 * y1)[..., None, :])
        return y0, y1, q

    def peak_isotropic(self, k: ArrayLike) -> float:
        """max over the grid and the outputs of |q| [m] for isotropic support stiffnesses k (nf, s)."""
        q, _ = self.solve_isotropic(k)
        return float(np.sqrt(np.max(q.real ** 2 + q.imag ** 2)))

    @single_threaded
    def response(self, system: RotorSystem | None = None) -> "Response":
        """Response of ``system`` (default: the one given) on the grid, as a :class:`Response`."""
        system = self.system if system is None else _check_system(system)
        if system is not self.system and not _compatible(system, self.system):
            checks.fail("system", None, "share the rotor, support nodes and unbalances of the LowRankGEP's system",
                        "another system", note=" (its receptances are precomputed); build a new LowRankGEP")
        S = system.support_stiffness_blocks(self.omega)
        q, _ = self.solve_blocks(S)
        return Response(self.omega, q, self.out)


def transmissibility(system: RotorSystem, omega: ArrayLike, q_rotor: ArrayLike, direction: str = "z") -> np.ndarray:
    """Transmissibility of each support: |F_T,j| / |sum m_k e_k Omega^2 e^{i phi_k}|, (nf, s).

    Parameters
    ----------
    system : RotorSystem
    omega : array_like
        Speeds [rad/s], > 0.
    q_rotor : ndarray (nf, n) or (nf, r)
        Rotor response on all rotor DOFs, or on the support DOFs only (u, w per support, in
        support order).
    direction : {'x', 'z'}
        Component of the transmitted force.

    Notebook: 08_optimization.ipynb
    """
    _check_system(system)
    omega = checks.speeds("omega", omega, allow_zero=False)
    checks.one_of("direction", direction, ("x", "z"))
    k = 0 if direction == "x" else 1
    q_rotor = checks.finite_complex("q_rotor", q_rotor, "m")
    r = len(system.support_dofs)
    if q_rotor.ndim != 2 or q_rotor.shape[0] != len(omega) or q_rotor.shape[1] not in (system.n, r):
        checks.fail("q_rotor", "m", f"have shape ({len(omega)}, {system.n}) (all rotor DOFs) or "
                    f"({len(omega)}, {r}) (support DOFs)", f"{q_rotor.shape}")
    if q_rotor.shape[1] == system.n:
        qs = q_rotor[:, system.support_dofs]
    else:
        qs = q_rotor
    system.check_net_unbalance("transmissibility")
    applied = system.applied_force_magnitude(omega)
    out = np.zeros((len(omega), len(system.supports)))
    for j, (_, s) in enumerate(system.supports):
        F = s.frame_force(omega, qs[:, 2 * j:2 * j + 2])
        out[:, j] = np.abs(F[:, k]) / applied
    return out
